"""Static fallback of the Bezier figure, rendered at build time with the engine in CPython.

Same classes, viewBox and drawing constants (spec.json) as the live figure (index.ts), so the
live figure replaces it without a jump; the basis plot is drawn as the live uPlot one is (axes,
ticks, legend with the weights at t, the marker at t). The toggles (convex hull, the split's
halves, the hodograph panel) are drawn when the state has them on.
"""

from __future__ import annotations

import html

import numpy as np
from casteljau.curves import bezier


def _pts(a) -> str:
    return " ".join(f"{x:.5g},{y:.5g}" for x, y in np.asarray(a)[:, :2])


def render(ctx) -> str:
    view = ctx.spec["view"]
    s = ctx.state
    t = float(s["t"])
    fig = bezier.figure(points=s["points"], t=t, samples=view["samples"])
    x0, y0, w, h = view["viewBox"]
    levels = fig["levels"]
    parts = [
        f'<figure class="cj-fallback"><svg class="cj-svg2d cj-bezier" viewBox="{x0} {y0} {w} {h}" style="aspect-ratio: {w} / {h}" '
        f'role="img" aria-label="{html.escape(ctx.t("fallback", t=t))}" xmlns="http://www.w3.org/2000/svg">',
        '<g transform="scale(1,-1)">',
    ]
    if s["hull"]:
        parts.append(f'<polygon class="cj-hull" points="{_pts(fig["hull"])}"/>')
    parts.append(f'<polyline class="cj-curve" points="{_pts(fig["curve"])}"/>')
    if s["halves"]:
        parts.append('<g class="cj-halves">')
        for cls, half in (("cj-half cj-half-left", fig["left"]), ("cj-half cj-half-right", fig["right"])):
            parts.append(f'<polyline class="{cls}" points="{_pts(half)}"/>')
            parts += [f'<circle class="{cls}" cx="{x:.5g}" cy="{y:.5g}" r="{view["pointRadius"]}"/>' for x, y in half[:, :2]]
        parts.append("</g>")
    parts.append('<g class="cj-levels">')
    for k, lv in enumerate(levels[:-1]):
        cls = f"cj-level cj-level-{min(k, view['levelClasses'] - 1)}"
        parts.append(f'<polyline class="{cls}" points="{_pts(lv)}"/>')
        if k > 0:
            parts += [f'<circle class="{cls}" cx="{x:.5g}" cy="{y:.5g}" r="{view["dotRadius"]}"/>' for x, y in lv[:, :2]]
    parts.append("</g>")
    parts.append(f'<polyline class="cj-trace" points="{_pts(fig["trace"])}"/>')
    px, py = fig["point"][:2]
    parts.append(f'<circle class="cj-point" r="{view["pointRadius"]}" cx="{px:.5g}" cy="{py:.5g}"/>')
    parts.append('<g class="cj-handles">')
    parts += [f'<circle class="cj-handle" r="{view["handleRadius"]}" cx="{x:.5g}" cy="{y:.5g}"/>' for x, y in levels[0][:, :2]]
    off = view["labelOffset"]
    parts.append('</g></g><g class="cj-labels">')
    parts += [f'<text class="cj-label" x="{x + off:.5g}" y="{-y - off:.5g}">P{i}</text>' for i, (x, y) in enumerate(levels[0][:, :2])]
    parts.append("</g></svg>")
    if s["hodograph"]:
        parts.append(_hodograph(ctx, fig, t))
    if s["basis"]:
        parts.append(_basis_plot(ctx, fig, t))
    parts.append(f'<figcaption class="cj-hint">{html.escape(ctx.t("fallback.note"))}</figcaption></figure>')
    return "".join(parts)


def _hodograph(ctx, fig, t: float) -> str:
    """The hodograph panel as the live figure draws it: axes, scaled control polygon and curve, B'(t)."""
    view = ctx.spec["view"]
    x0, y0, w, h = view["hodoViewBox"]
    hp, (px, py) = fig["hodograph_polygon"], fig["hodograph_point"][:2]
    out = [
        f'<svg class="cj-svg2d cj-hodo" viewBox="{x0} {y0} {w} {h}" style="aspect-ratio: {w} / {h}" role="img" '
        f'aria-label="{html.escape(ctx.t("fallbackHodo", t=t))}" xmlns="http://www.w3.org/2000/svg"><g transform="scale(1,-1)">',
        f'<line class="cj-hodo-axis" x1="{x0}" x2="{x0 + w}" y1="0" y2="0"/><line class="cj-hodo-axis" x1="0" x2="0" y1="{y0}" y2="{y0 + h}"/>',
        f'<polyline class="cj-hodo-polygon" points="{_pts(hp)}"/>',
        f'<polyline class="cj-hodo-curve" points="{_pts(fig["hodograph_curve"])}"/>',
        '<g class="cj-hodo-dots">',
    ]
    out += [f'<circle class="cj-hodo-dot" cx="{x:.5g}" cy="{y:.5g}" r="{view["hodoDotRadius"]}"/>' for x, y in hp[:, :2]]
    out.append(f'</g><line class="cj-hodo-arrow" x1="0" y1="0" x2="{px:.5g}" y2="{py:.5g}"/>')
    out.append(f'<circle class="cj-hodo-point" r="{view["hodoPointRadius"]}" cx="{px:.5g}" cy="{py:.5g}"/></g></svg>')
    tx, ty = fig["tangent"][:2]
    caption = ctx.t("hodoScale", s=f'{fig["hodograph_scale"]:.3g}', x=f"{tx:.3f}", y=f"{ty:.3f}")
    out.append(f'<p class="cj-hodo-caption">{html.escape(caption)}</p>')
    return "".join(out)


def _basis_plot(ctx, fig, t: float) -> str:
    """The basis plot in pixel-like units: plot box [left, right] x [top, bottom], axes below and left."""
    view = ctx.spec["view"]
    p = view["plot"]
    width, height = p["width"], p["height"]
    left, right, top, bottom = 52, width - 10, 10, height - 36
    sx = lambda v: left + (right - left) * v  # noqa: E731  (t in [0, 1] to the plot box)
    sy = lambda v: bottom - (bottom - top) * v  # noqa: E731
    out = [
        f'<svg class="cj-basis" viewBox="0 0 {width} {height}" style="aspect-ratio: {width} / {height}" role="img" '
        f'aria-label="{html.escape(ctx.t("fallbackBasis", t=t))}" xmlns="http://www.w3.org/2000/svg">'
    ]
    for v in p["ticks"]:
        out.append(f'<line class="cj-grid" x1="{sx(v):.2f}" x2="{sx(v):.2f}" y1="{top}" y2="{bottom}"/>')
        out.append(f'<line class="cj-grid" x1="{left}" x2="{right}" y1="{sy(v):.2f}" y2="{sy(v):.2f}"/>')
        out.append(f'<text x="{sx(v):.2f}" y="{bottom + 14}" text-anchor="middle">{v:g}</text>')
        out.append(f'<text x="{left - 6}" y="{sy(v) + 4:.2f}" text-anchor="end">{v:g}</text>')
    out.append(f'<text x="{(left + right) / 2}" y="{height - 4}" text-anchor="middle">t</text>')
    out.append(f'<text transform="translate(12 {(top + bottom) / 2}) rotate(-90)" text-anchor="middle">{html.escape(ctx.t("basisAxis"))}</text>')
    ts = fig["basis_ts"]
    classes = view["basisClasses"]
    for i, row in enumerate(fig["basis"]):
        pts = " ".join(f"{sx(a):.2f},{sy(b):.2f}" for a, b in zip(ts, row, strict=True))
        out.append(f'<polyline class="cj-basis-fn cj-basis-{i % classes}" points="{pts}"/>')
    out.append(f'<line class="cj-marker" x1="{sx(t):.2f}" x2="{sx(t):.2f}" y1="{top}" y2="{bottom}"/>')
    for i, w in enumerate(fig["basis_at_t"]):
        out.append(f'<circle class="cj-basis-dot cj-basis-{i % classes}" cx="{sx(t):.2f}" cy="{sy(w):.2f}" r="4"/>')
    out.append("</svg>")
    d = p["decimals"]
    items = [f"<span>t <b>{t:.{d}f}</b></span>"] + [
        f'<span class="cj-basis-{i % classes}"><i></i>B{i} <b>{w:.{d}f}</b></span>' for i, w in enumerate(fig["basis_at_t"])
    ]
    out.append(f'<p class="cj-legend">{"".join(items)}</p>')
    return "".join(out)
