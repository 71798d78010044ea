"""Static fallback of the quarter-circle figure: the engine's circle_figure at the page's kappa,
drawn with the live figure's classes, viewBox and constants (spec.json), and its error plot
(kit/fallback_plot.py)."""

from __future__ import annotations

import html

import numpy as np
from casteljau.curves import bezier


def _pts(a) -> str:
    return " ".join(f"{x:.6g},{y:.6g}" for x, y in np.asarray(a).reshape(-1, 2))


def render(ctx) -> str:
    view, s = ctx.spec["view"], ctx.state
    kappa = float(s["kappa"])
    f = bezier.circle_figure(kappa=kappa, samples=view["samples"])
    x0, y0, w, h = view["viewBox"]
    k = f"{kappa:.7f}"
    out = [
        f'<figure class="cj-fallback"><svg class="cj-svg2d cj-bcircle" viewBox="{x0} {y0} {w} {h}" style="aspect-ratio: {w} / {h}" '
        f'role="img" aria-label="{html.escape(ctx.t("fallback", kappa=k))}" xmlns="http://www.w3.org/2000/svg"><g transform="scale(1,-1)">',
        f'<polyline class="cj-arc" points="{_pts(f["arc"])}"/><polyline class="cj-polygon" points="{_pts(f["points"])}"/>',
        f'<polyline class="cj-cubic" points="{_pts(f["curve"])}"/><g class="cj-ctrls">',
    ]
    out += [f'<circle class="cj-ctrl" cx="{x:.6g}" cy="{y:.6g}" r="{view["pointRadius"]}"/>' for x, y in f["points"]]
    out.append("</g></g></svg>")
    ab, hi_, lo_, half = (f"{v:.3f}" for v in f["extremes_e4"])  # units of 1e-4, as the live figure prints them
    text = ctx.t("errors", abs=ab, hi=hi_, lo=lo_, half=half)
    out.append(f'<p class="cj-bc-errors">{html.escape(text)}</p>')
    lo, hi = (float(v) for v in f["range_e4"])
    step = round(hi / 2, 1)
    pv = view["plot"]
    out.append(
        ctx.kit("fallback_plot").line_plot(
            label=ctx.t("fallbackError", kappa=k), x_label="t", y_label=ctx.t("errorAxis"), x=f["ts"], ys=[f["error_e4"]], names=[ctx.t("error")],
            classes=["cj-bc-error"], x_range=(0, 1), y_range=(lo, hi), x_ticks=pv["xTicks"], y_ticks=[-2 * step, -step, 0.0, step, 2 * step],
            height=pv["height"], marker=(0.5, [float(f["extremes_e4"][3])]), decimals=pv["decimals"],
        )
    )  # fmt: skip
    out.append(f'<figcaption class="cj-hint">{html.escape(ctx.t("fallback.note"))}</figcaption></figure>')
    return "".join(out)
