"""Static fallback of the UV-seam figure, at build time: the moderngl render of the page's initial
state (widgets/seam/reference.py, drawn by widgets/kit/reference.py) as a PNG, with the counts the
live figure prints under its controls."""

from __future__ import annotations

import html
import sys
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "kit"))
from widget_loader import widget  # noqa: E402


def _reference() -> Any:
    return widget("seam", "reference")


def render(ctx: Any) -> str:
    """The fallback's HTML (the docs hook's ``ctx``: spec, state, strings, asset writer)."""
    ref = _reference()
    m = ref.answer(ctx.state)
    stats = ctx.t("stats", v=m["vertex_count"], p=m["shared_vertex_count"], t=m["triangle_count"], a=f"{m['seam_angle_deg']:.1f}")
    return (f'<figure class="cj-fallback">{ref.kit3d.image(ctx, ref)}<p class="cj-stats">{html.escape(stats)}</p>'
            f'<p class="cj-hint cj-seam-legend">{html.escape(ctx.t("legend"))}</p>'
            f'<figcaption class="cj-hint">{html.escape(ctx.t("fallback.note"))}</figcaption></figure>')
