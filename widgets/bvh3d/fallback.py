"""Static fallback of "BVH in 3D", at build time: the moderngl render of the page's initial state
(widgets/bvh3d/reference.py) with its cursor label, and the counts line the live figure shows."""

from __future__ import annotations

import html
import sys
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "kit"))
from widget_loader import widget  # noqa: E402


def _reference() -> Any:
    return widget("bvh3d", "reference")


def render(ctx: Any) -> str:
    """The fallback's HTML (the docs hook's ``ctx``: spec, state, strings, asset writer)."""
    ref = _reference()
    res = ref.answer(ctx.state)
    s = {**ref.FIG.defaults(), **ctx.state}
    stats = ctx.t("stats", f=res["triangle_count"], n=res["n_nodes"], dmax=res["depth_max"], d=s["depth"],
                  s=res["shown_count"], vs=res["visited_shown"])
    p = res["hit_point"]
    hit = (ctx.t("hit", i=res["hit_index"], t=f"{res['hit_t']:.3f}", x=f"{p[0]:.3f}", y=f"{p[1]:.3f}", z=f"{p[2]:.3f}")
           if res["hit"] else ctx.t("miss"))
    counts = ctx.t("counts", v=res["nodes_visited"], b=res["bounds_tests"], p=res["primitive_tests"], f=res["brute_force_tests"], hit=hit)
    return (f'<figure class="cj-fallback">{ref.kit3d.image(ctx, ref)}'
            f'<p class="cj-bvh3d-stats">{html.escape(stats)}</p><p class="cj-bvh3d-stats">{html.escape(counts)}</p>'
            f'<figcaption class="cj-hint">{html.escape(ctx.t("fallback.note"))}</figcaption></figure>')
