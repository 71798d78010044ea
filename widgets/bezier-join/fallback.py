"""Static fallback of the joined-cubics figure: the engine's join_figure at the page's state, drawn
with the live figure's classes, viewBox and constants (spec.json), and its two linked plots (the
speed and the direction across the join, kit/fallback_plot.py)."""

from __future__ import annotations

import html

import numpy as np
from casteljau.curves import bezier


def _pts(a) -> str:
    return " ".join(f"{x:.5g},{y:.5g}" for x, y in np.asarray(a).reshape(-1, 2))


def _ticks(lo: float, hi: float) -> list[float]:
    """Round tick values inside [lo, hi] (layout, not mathematics of the figure)."""
    span = hi - lo
    step = next(s for s in (0.1, 0.2, 0.25, 0.5, 1, 2, 2.5, 5, 10, 15, 30, 45, 90, 180, 360, 1e9) if span / s <= 6)
    first = np.ceil(lo / step) * step
    return [round(float(v), 9) for v in np.arange(first, hi + 1e-12, step)]


def render(ctx) -> str:
    view, s = ctx.spec["view"], ctx.state
    p = s["points"]
    f = bezier.join_figure(points=p, intervals=[1.0, float(s["h1"])], samples=view["samples"])
    x0, y0, w, h = view["viewBox"]
    out = [
        f'<figure class="cj-fallback"><svg class="cj-svg2d cj-bjoin" viewBox="{x0} {y0} {w} {h}" style="aspect-ratio: {w} / {h}" '
        f'role="img" aria-label="{html.escape(ctx.t("fallback"))}" xmlns="http://www.w3.org/2000/svg"><g transform="scale(1,-1)">',
        f'<polyline class="cj-polygon" points="{_pts(p[:4])}"/><polyline class="cj-polygon" points="{_pts(p[3:])}"/>',
        f'<polyline class="cj-first" points="{_pts(f["first"])}"/><polyline class="cj-second" points="{_pts(f["second"])}"/><g class="cj-handles">',
    ]
    out += [f'<circle class="cj-handle" r="{view["handleRadius"]}" cx="{x:.5g}" cy="{y:.5g}"/>' for x, y in p]
    off = view["labelOffset"]
    out.append('</g></g><g class="cj-labels">')
    out += [f'<text class="cj-label" x="{x + off:.5g}" y="{-y - off:.5g}">{view["names"][i]}</text>' for i, (x, y) in enumerate(p)]
    out.append("</g></svg>")

    def flag(ok: bool) -> str:
        return f'<span class="{"cj-yes" if ok else "cj-no"}">{html.escape(ctx.t("yes" if ok else "no"))}</span>'

    sep = html.escape(ctx.t("sep"))
    detail = ctx.t("detail", ratio=f"{f['speed_ratio']:.2f}", angle=f"{f['angle_deg']:.1f}", zero=ctx.t("zero") if f["zero_handle"] else "")
    out.append(
        f'<p class="cj-join-status"><span>C0 {flag(f["c0"])}{sep}G1 {flag(f["g1"])}{sep}C1 {flag(f["c1"])}</span>'
        f"<span> · {html.escape(detail)}</span></p>"
    )
    plot = ctx.kit("fallback_plot").line_plot
    pv = view["plot"]
    m = len(f["u"]) // 2
    joint = float(f["u_fraction"][m])
    common = dict(x_label=ctx.t("uAxis"), x=f["u_fraction"], x_range=(0, 1), x_ticks=pv["xTicks"], height=pv["height"], decimals=pv["decimals"])
    for key, series, rng, cls in (("speed", f["speed"], f["speed_range"], "cj-bj-speed"), ("direction", f["direction_deg"], f["direction_range"], "cj-bj-direction")):
        label = ctx.t("fallbackSpeed" if key == "speed" else "fallbackDirection")
        out.append(plot(label=label, y_label=ctx.t(f"{key}Axis"), ys=[series], names=[ctx.t(key)], classes=[cls], y_range=rng, y_ticks=_ticks(*rng), marker=(joint, [float(series[m])]), **common))
    out.append(f'<figcaption class="cj-hint">{html.escape(ctx.t("fallback.note"))}</figcaption></figure>')
    return "".join(out)
