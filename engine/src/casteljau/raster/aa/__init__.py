"""Anti-aliasing modes of the lab: sample patterns, resolve filters, post-process and temporal filters.

Conventions:

* Screen space and images as in :mod:`casteljau.raster.pipeline`: pixels, ``y`` down, origin at
  the top-left; images (H, W, 3) float64 in [0, 1] (display-referred: every filter works on the
  stored values, as the real techniques do); sample positions are offsets in [0, 1] from the
  pixel's top-left corner, snapped to 1/256 px.
* Submodules: :mod:`~casteljau.raster.aa.patterns` (D3D11/Vulkan standard patterns, grids,
  Halton), :mod:`~casteljau.raster.aa.table` (every mode as a ``ModeInfo``: pattern, costs, and
  the id of its card, whose words live in the lab figure's strings),
  :mod:`~casteljau.raster.aa.resolve` (CFAA tents, Quincunx, CSAA), :mod:`~casteljau.raster.aa.post`
  (FXAA 3.11, MLAA), :mod:`~casteljau.raster.aa.temporal` (jitter, reprojection, history blend),
  :mod:`~casteljau.raster.aa.renderers` (the table from mode family to renderer) and
  :mod:`~casteljau.raster.aa.lab` (the browser entries). This package re-exports their public names.
* Bad input raises ``ValueError`` whose message starts with the argument's name; unknown modes
  list the valid ones.
"""

from __future__ import annotations

from casteljau.raster.aa.lab import (
    FRAME_OVERHEAD,
    MAX_LAB_SIZE,
    PIXEL_COST,
    frame_cost,
    frames_to_render,
    loupe,
    mode_info,
    modes,
    render,
    render_frames,
    sample_pattern,
)
from casteljau.raster.aa.patterns import STANDARD_PATTERNS, halton, ordered_grid, standard_pattern
from casteljau.raster.aa.post import FXAA_STEPS, bilinear, fxaa, mlaa
from casteljau.raster.aa.renderers import (
    DOWN_FILTERS,
    MAX_FRAMES,
    POST_FILTERS,
    RENDERERS,
    FrameResult,
    render_mode,
    render_sequence,
    temporal_step,
    tent_down,
    tent_taps,
)
from casteljau.raster.aa.resolve import cfaa_taps, csaa_resolve, quincunx_resolve, resolve_tent, tent_weights
from casteljau.raster.aa.table import (
    CARDS,
    CFAA_RADII,
    COST_ITEMS,
    MFAA_PATTERNS,
    MODE_INFO,
    MODES,
    TEMPORAL_MODES,
    Mode,
    ModeInfo,
    csaa_subset,
    frame_pattern,
    lookup,
)
from casteljau.raster.aa.temporal import frame_jitter, jittered, reproject, temporal_blend

__all__ = [
    "CARDS",
    "CFAA_RADII",
    "COST_ITEMS",
    "DOWN_FILTERS",
    "FRAME_OVERHEAD",
    "FXAA_STEPS",
    "MAX_FRAMES",
    "MAX_LAB_SIZE",
    "MFAA_PATTERNS",
    "MODES",
    "MODE_INFO",
    "PIXEL_COST",
    "POST_FILTERS",
    "RENDERERS",
    "STANDARD_PATTERNS",
    "TEMPORAL_MODES",
    "FrameResult",
    "Mode",
    "ModeInfo",
    "bilinear",
    "cfaa_taps",
    "csaa_resolve",
    "csaa_subset",
    "frame_cost",
    "frames_to_render",
    "frame_jitter",
    "frame_pattern",
    "fxaa",
    "halton",
    "jittered",
    "lookup",
    "loupe",
    "mlaa",
    "mode_info",
    "modes",
    "ordered_grid",
    "quincunx_resolve",
    "render",
    "render_frames",
    "render_mode",
    "render_sequence",
    "temporal_step",
    "reproject",
    "resolve_tent",
    "sample_pattern",
    "standard_pattern",
    "temporal_blend",
    "tent_down",
    "tent_taps",
    "tent_weights",
]

# What the page may call, through casteljau.registry (as "aa.<function>").
__browser__ = [
    "modes",
    "mode_info",
    "sample_pattern",
    "render",
    "render_frames",
    "loupe",
]
