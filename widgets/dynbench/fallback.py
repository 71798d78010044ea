"""Static fallback of the "BVH or octree?" figure, rendered at build time with the engine in CPython.

The live figure's state before a run: the scene's description (``dynamic.plan``), the table with the
CPython times from ``cpython.json`` (written by ``npm run bench``) and the live cells empty, and the bar
plot of the CPython times (``dynamic.compare``, live bars zero). Same classes and strings as index.ts.
"""

from __future__ import annotations

import html
import json
from pathlib import Path

from casteljau.spatial import dynamic

CPYTHON = json.loads((Path(__file__).with_name("cpython.json")).read_text())
COLS = ["structure", "update", "rebuild", "work", "cull", "depth", "splits", "sah"]


def render(ctx) -> str:
    view = ctx.spec["view"]
    s = ctx.state
    e = html.escape
    n, frames, seed = int(s["size"]), int(s["frames"]), int(s["seed"])
    plan = dynamic.plan(n, frames, seed, view["rays"])
    ref = [next(r for r in CPYTHON["runs"][s["size"]] if r["structure"] == st) for st in view["structures"]]
    times = [[r[b] for b in view["bars"]] for r in ref]
    cmp = dynamic.compare([[0.0] * len(view["bars"]) for _ in ref], times)
    none = e(ctx.t("none"))

    def time_cell(v: float) -> str:
        return f'<td class="cj-num"><span class="cj-live cj-time">{none}</span><span class="cj-ref cj-time">{e(ctx.t("cpython", v=f"{v:.2f}"))}</span></td>'

    head = "".join(f'<th scope="col">{e(ctx.t("col." + c))}</th>' for c in COLS)
    body = "".join(
        f'<tr data-structure="{st}"><th scope="row">{e(ctx.t("structure." + st))}</th>{time_cell(r["update_ms"])}{time_cell(r["rebuild_ms"])}'
        + f'<td class="cj-num">{none}</td>' * 5 + "</tr>"
        for st, r in zip(view["structures"], ref)
    )
    p, k = view["panel"], len(view["structures"])
    bars = []
    for j, b in enumerate(view["bars"]):
        x0 = p["x"][j]
        bars.append(f'<text class="cj-title" x="{x0}" y="{p["top"] - 0.06:.4g}">{e(ctx.t("bars." + b))}</text>')
        bars.append(f'<line class="cj-axis" x1="{x0}" x2="{x0}" y1="{p["top"] - 0.02:.4g}" y2="{p["top"] + k * p["row"]:.4g}"/>')
        for i, st in enumerate(view["structures"]):
            y = p["top"] + i * p["row"]
            bars.append(f'<text class="cj-row" x="{x0 + 0.01:.4g}" y="{y + 0.045:.4g}">{e(ctx.t("structure." + st))}</text>')
            for m, cls in ((0, "cj-bar-live"), (1, "cj-bar-ref")):
                w = float(cmp["bars"][m, i, j]) * p["width"]
                bars.append(f'<rect class="cj-bar {cls}" x="{x0}" y="{y + 0.06 + m * p["bar"]:.4g}" width="{w:.5g}" height="{p["bar"]}"/>')
    x0, y0, w, h = view["viewBox"]
    svg = (
        f'<svg class="cj-svg2d cj-dynbench-bars" viewBox="{x0} {y0} {w} {h}" style="aspect-ratio: {w} / {h}" role="img" '
        f'aria-label="{e(ctx.t("bars"))}" xmlns="http://www.w3.org/2000/svg"><g aria-hidden="true">{"".join(bars)}</g></svg>'
    )
    m = CPYTHON["machine"]
    ref_line = ctx.t("reference", date=CPYTHON["date"], machine=f'{m["processor"]}, {m["cpus"]} CPU', python=m["python"], numpy=m["numpy"],
                     frames=CPYTHON["frames"], seed=CPYTHON["seed"])
    plan_line = ctx.t("plan", n=plan["n"], frames=plan["frames"], seed=plan["seed"], half=f'{plan["mean_half"]:.4f}',
                      speed=f'{plan["mean_speed"]:.4f}', rays=plan["rays"])
    return (
        f'<figure class="cj-fallback"><p class="cj-dynbench-plan">{e(plan_line)}</p>'
        f'<div class="cj-dynbench-table-wrap"><table class="cj-dynbench-table" aria-label="{e(ctx.t("fallback"))}">'
        f"<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table></div>{svg}"
        f'<p class="cj-dynbench-ref">{e(ref_line)}</p>'
        f'<figcaption class="cj-hint">{e(ctx.t("fallback.note", date=CPYTHON["date"]))}</figcaption></figure>'
    )
