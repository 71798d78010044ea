"""The anti-aliasing lab's browser entry points: modes, patterns, frames and the pixel loupe.

Conventions: scenes are :data:`casteljau.raster.pipeline.SCENES`, frame ``n`` of a scene at scene
time ``n``; images are returned as float32 (H, W, 3) in [0, 1], y down; sample positions as offsets
in pixels from the pixel's top-left corner. Work estimates (:func:`frame_cost`) are in the units of
:data:`casteljau.api.WORK_BUDGET` (about 20 ns each under Pyodide), from per-pixel costs measured
under Pyodide 0.27.7 (Node.js), the worst scene of each class, with a 20 % margin.
"""

from __future__ import annotations

import collections
import dataclasses
import functools
import typing
from typing import Annotated, Any, TypedDict

import numpy as np

from casteljau._validate import check_choice, check_int
from casteljau.api import NDArray, Range, cost
from casteljau.raster import pipeline as raster
from casteljau.raster.aa.renderers import MAX_FRAMES, render_mode, render_sequence, temporal_step
from casteljau.raster.aa.table import MODE_INFO, Mode, ModeInfo, frame_pattern, lookup
from casteljau.raster.aa.temporal import frame_jitter, jittered

__all__ = [
    "FRAME_OVERHEAD",
    "MAX_LAB_SIZE",
    "PIXEL_COST",
    "frame_cost",
    "frames_to_render",
    "loupe",
    "mode_info",
    "modes",
    "render",
    "render_frames",
    "sample_pattern",
]

#: Largest width/height :func:`render`/:func:`render_frames` accept from the browser.
MAX_LAB_SIZE = 512

#: Work units per pixel of one frame of each mode (temporal modes: one frame with its reprojection
#: and blend), on the flat-coloured scenes (siemens_star, thin_edges, rotating) and on the heavy ones
#: (mesh: textured and perspective-shaded; random: 300 overlapping depth-tested triangles).
PIXEL_COST: dict[str, tuple[float, float]] = {
    "none": (17, 67),
    "ssaa_2x2": (20, 90),
    "ssaa_4x4": (55, 235),
    "ssaa_rgss4": (28, 85),
    "fsaa2_box": (48, 143),
    "fsaa2_tent": (56, 143),
    "fsaa4_tent": (170, 393),
    "msaa2": (10, 48),
    "msaa4": (14, 66),
    "msaa8": (17, 87),
    "csaa8": (45, 138),
    "csaa16": (88, 301),
    "quincunx": (17, 78),
    "cfaa4_narrow": (43, 117),
    "cfaa4_wide": (70, 125),
    "mlaa": (53, 112),
    "fxaa": (137, 237),
    "taa": (147, 165),
    "txaa2": (111, 179),
    "txaa4": (111, 202),
    "mfaa": (172, 187),
}
_HEAVY_SCENES = ("mesh", "random")
#: Work units of one frame of a scene besides its pixels (scene building, per-triangle setup and
#: strips): the mean over the modes at 16 x 16 with a 30 % margin, measured like :data:`PIXEL_COST`
#: (which, measured at 192 x 192, also covers the slowest modes' overheads).
FRAME_OVERHEAD = {"siemens_star": 2.5e5, "thin_edges": 1.9e5, "rotating": 1.4e5, "mesh": 5.5e5, "random": 5.8e5}

Scene = raster.Scene
Width = Annotated[int, Range(4, MAX_LAB_SIZE)]
Frame = Annotated[int, Range(0, MAX_FRAMES - 1)]


def frame_cost(mode: str, scene: str, width: int, height: int) -> float:
    """Work units of one frame of ``mode`` on ``scene`` at ``width`` x ``height`` (see the module notes).

    Examples
    --------
    One 4x SSAA frame of the Siemens star at 512 x 512 fits the budget of one call (5e7), one
    of the textured sphere does not:

    >>> frame_cost("ssaa_4x4", "siemens_star", 512, 512), frame_cost("ssaa_4x4", "mesh", 512, 512)
    (14667920.0, 62153840.0)
    """
    per = PIXEL_COST[lookup(mode).name][scene in _HEAVY_SCENES]
    return FRAME_OVERHEAD[scene] + float(per) * width * height


def frames_to_render(scene: str, mode: str, width: int, height: int, frame: int) -> int:
    """Frames :func:`render` renders for ``frame``: 1 for single-frame modes; for temporal modes the
    frames after the last one of the same sequence already kept (:func:`_sequence`), so a player
    stepping forward, or back to a frame it has seen, asks for one frame's work or none.

    Examples
    --------
    >>> frames_to_render("siemens_star", "msaa4", 16, 16, 9)
    1
    >>> frames_to_render("thin_edges", "taa", 20, 20, 3)  # a sequence not rendered yet: frames 0..3
    4
    >>> _ = render("thin_edges", "taa", 20, 20, 3)
    >>> frames_to_render("thin_edges", "taa", 20, 20, 3), frames_to_render("thin_edges", "taa", 20, 20, 5)
    (0, 2)
    """
    info = lookup(mode)
    if not info.temporal:
        return 1
    kept = _SEQUENCES.get((scene, info.name, width, height))
    return max(0, frame + 1 - (len(kept[0]) if kept else 0))


#: Sequences of temporal modes kept by :func:`_sequence`: (scene, mode, width, height) -> the
#: frames' images so far and the history state after the last one.
_SEQUENCES: collections.OrderedDict[tuple[str, str, int, int], tuple[list[tuple[np.ndarray, float]], list[np.ndarray | None]]] = (
    collections.OrderedDict()
)
#: How many sequences :data:`_SEQUENCES` keeps (the lab shows and compares two modes).
KEPT_SEQUENCES = 4


def _sequence(scene: str, mode: str, width: int, height: int, frame: int) -> tuple[np.ndarray, float]:
    """Frame ``frame`` of a temporal mode's sequence (validated arguments): the float32 image
    (read-only) and its shading count. The frames rendered so far are kept with the history state
    :func:`casteljau.raster.aa.temporal_step` passes on, so frame n + 1 after frame n costs one
    frame; the images equal :func:`casteljau.raster.aa.render_sequence`'s."""
    key = (scene, mode, width, height)
    frames, state = _SEQUENCES.pop(key, ([], [None]))
    _SEQUENCES[key] = (frames, state)
    while len(_SEQUENCES) > KEPT_SEQUENCES:
        _SEQUENCES.popitem(last=False)
    while len(frames) <= frame:
        n = len(frames)
        img, state[0], inv = temporal_step(raster.scene(scene, width, height, float(n)), mode, width, height, n, state[0])
        out = img.astype(np.float32)
        out.flags.writeable = False
        frames.append((out, inv))
    return frames[frame]


def _field_types() -> dict[str, Any]:
    hints = typing.get_type_hints(ModeInfo)
    return {k: NDArray if v is np.ndarray else v for k, v in hints.items()}


# The result types of modes() and mode_info(), derived from ModeInfo's fields (one statement of them).
_ROW_KEYS = ("name", "family", "samples", "color_samples", "shading", "shading_per_pixel", "bytes_per_pixel", "temporal")
ModeInfoDict = TypedDict("ModeInfoDict", _field_types())  # type: ignore[misc]
ModeInfoDict.__doc__ = "Every field of a :class:`casteljau.raster.aa.table.ModeInfo`, patterns as (S, 2) arrays."
ModeRow = TypedDict("ModeRow", {k: _field_types()[k] for k in _ROW_KEYS})  # type: ignore[misc]
ModeRow.__doc__ = "One row of :func:`modes`: a mode's name, family, samples and costs."


class SamplePattern(TypedDict):
    """Colour (S, 2) and coverage (N, 2) sample offsets in pixels from the pixel's top-left corner."""

    color: NDArray
    coverage: NDArray


class FrameImage(TypedDict):
    """One frame: ``image`` (H, W, 3) float32, measured ``shading_invocations`` per pixel, ``samples`` per pixel."""

    image: NDArray
    shading_invocations: float
    samples: int


class Loupe(TypedDict):
    """Per-sample ``sample_xy`` (n, n, N, 2), ``sample_color`` (n, n, N, 3), ``covered`` (n, n, N) and the ``image`` crop (n, n, 3)."""

    sample_xy: NDArray
    sample_color: NDArray
    covered: NDArray
    image: NDArray


def modes() -> list[ModeRow]:
    """Browser entry: every mode's name, family, samples, colour samples, shading, bytes per pixel.

    Examples
    --------
    >>> rows = modes()
    >>> len(rows), rows[0]["name"], [r["name"] for r in rows if r["temporal"]]
    (21, 'none', ['taa', 'txaa2', 'txaa4', 'mfaa'])
    """
    return [{k: getattr(v, k) for k in _ROW_KEYS} for v in MODE_INFO.values()]  # type: ignore[misc]


def mode_info(mode: Mode = "msaa4") -> ModeInfoDict:
    """Browser entry: :class:`casteljau.raster.aa.table.ModeInfo` of ``mode`` as a dict.

    Examples
    --------
    >>> info = mode_info("csaa8")
    >>> info["samples"], info["color_samples"], info["bytes_per_pixel"], info["card"]
    (8, 4, 38.0, 'csaa')
    >>> info["cost"]
    (('sample', 4, 8.0), ('coverage', 8, 0.25), ('resolve', 1, 4.0))
    """
    return dataclasses.asdict(lookup(mode))  # type: ignore[return-value]


def sample_pattern(mode: Mode = "msaa4", frame: Annotated[int, Range(0, 10**6)] = 0) -> SamplePattern:
    """Browser entry: the sample positions of ``mode`` at ``frame`` (temporal modes move them).

    Returns ``{"color": (S, 2), "coverage": (N, 2)}`` offsets from the top-left corner in
    pixels, y down: in [0, 1] except for jittered TXAA samples, which may fall up to 1/4 px into
    a neighbouring pixel's square, as with a jittered projection (Quincunx's corner sample sits
    at (0, 0) and is shared with 3 neighbours).

    Examples
    --------
    >>> sample_pattern("quincunx")["color"].tolist()
    [[0.5, 0.5], [0.0, 0.0]]
    >>> sample_pattern("taa", 1)["color"].tolist()  # the pixel centre moved by the Halton jitter
    [[0.25, 0.66796875]]
    """
    info = lookup(mode)
    frame = check_int("frame", frame, lo=0, hi=10**6)
    j = frame_jitter(mode, frame)
    pat = frame_pattern(info, frame) + j
    cov = info.coverage_pattern if info.family == "csaa" else pat
    return {"color": pat, "coverage": cov}


def _lab_scene(scene: str, width: int, height: int):
    width = check_int("width", width, lo=4, hi=MAX_LAB_SIZE)
    height = check_int("height", height, lo=4, hi=MAX_LAB_SIZE)
    check_choice("scene", scene, raster.SCENES)
    return width, height, (lambda n: raster.scene(scene, width, height, float(n)))


def _render_cost(scene: str, mode: str, width: int, height: int, frame: int, **_: object) -> float:
    return frames_to_render(scene, mode, width, height, frame) * frame_cost(mode, scene, width, height)


@cost(_render_cost, reduce="width, height, frame")
def render(scene: Scene = "siemens_star", mode: Mode = "msaa4", width: Width = 64, height: Width = 64,
           frame: Frame = 0) -> FrameImage:  # fmt: skip
    """Browser entry: one frame of ``mode`` on ``scene``; temporal modes run frames 0..frame.

    Returns ``{"image": (H, W, 3) float32, "shading_invocations": float, "samples": int}``.

    Examples
    --------
    >>> out = render("siemens_star", "msaa4", 16, 16)
    >>> out["image"].shape, out["image"].dtype.name, out["samples"]
    ((16, 16, 3), 'float32', 4)
    """
    info = lookup(mode)
    width, height, _ = _lab_scene(scene, width, height)
    frame = check_int("frame", frame, lo=0, hi=MAX_FRAMES - 1)
    img, inv = _rendered(scene, info.name, width, height, frame)
    return {"image": img.copy(), "shading_invocations": inv, "samples": info.samples}


@functools.lru_cache(maxsize=6)
def _rendered(scene: str, mode: str, width: int, height: int, frame: int) -> tuple[np.ndarray, float]:
    """The float32 frame (read-only) and shading count of :func:`render`, for validated arguments.

    Cached: a page asks for the same frame again for each loupe position and for the error map."""
    if lookup(mode).temporal:
        return _sequence(scene, mode, width, height, frame)
    res = render_mode(raster.scene(scene, width, height, float(frame)), mode, width, height)
    out = res.image.astype(np.float32)
    out.flags.writeable = False
    return out, res.shading_invocations


def _frames_cost(scene: str, mode: str, width: int, height: int, frames: int, **_: object) -> float:
    return frames * frame_cost(mode, scene, width, height)


@cost(_frames_cost, reduce="frames, width, height")
def render_frames(scene: Scene = "rotating", mode: Mode = "taa", width: Width = 64, height: Width = 64,
                  frames: Annotated[int, Range(1, MAX_FRAMES)] = 8) -> NDArray:  # fmt: skip
    """Browser entry: a sequence (F, H, W, 3) float32 of ``mode`` on ``scene``.

    Examples
    --------
    >>> render_frames("rotating", "taa", 16, 16, 3).shape
    (3, 16, 16, 3)
    """
    width, height, fn = _lab_scene(scene, width, height)
    return render_sequence(fn, mode, width, height, frames).astype(np.float32)


@cost(_render_cost, reduce="width, height, frame")
def loupe(
    scene: Scene = "siemens_star", mode: Mode = "msaa4", width: Width = 64, height: Width = 64,
    x: Annotated[int, Range(0, MAX_LAB_SIZE)] = 32, y: Annotated[int, Range(0, MAX_LAB_SIZE)] = 32,
    size: Annotated[int, Range(1, 32)] = 4, frame: Frame = 0,
) -> Loupe:  # fmt: skip
    """Browser entry: a zoomed pixel loupe of ``size`` x ``size`` pixels at (x, y).

    Returns screen-space ``sample_xy`` (size, size, N, 2) of the coverage samples, their
    ``sample_color`` (size, size, N, 3) as stored (colour of the covering primitive, shaded
    per ``mode``), ``covered`` (size, size, N) bool, and the mode's resolved ``image`` crop
    (size, size, 3).

    Examples
    --------
    The 4 coverage samples of pixel (14, 14) of a 16x CSAA Siemens star lie inside that pixel:

    >>> out = loupe("siemens_star", "csaa16", 32, 32, x=14, y=14, size=1)
    >>> out["sample_xy"].shape, out["covered"].shape, bool(np.all((out["sample_xy"] >= 14) & (out["sample_xy"] <= 15)))
    ((1, 1, 16, 2), (1, 1, 16), True)
    """
    info = lookup(mode)
    width, height, fn = _lab_scene(scene, width, height)
    size = check_int("size", size, lo=1, hi=32)
    x = check_int("x", x, lo=0, hi=width - size)  # the loupe lies inside the image
    y = check_int("y", y, lo=0, hi=height - size)
    frame = check_int("frame", frame, lo=0, hi=MAX_FRAMES - 1)
    j = frame_jitter(mode, frame)
    tris = jittered(fn(frame), j)
    pat = info.coverage_pattern if info.family == "csaa" else frame_pattern(info, frame)
    rt = raster.RenderTarget(size, size, pat, origin=(x, y))
    rt.draw(tris)
    sc = rt.sample_colors("sample" if info.shading == "sample" else "pixel")
    xy = np.stack(
        np.broadcast_arrays(
            (np.arange(size)[None, :, None] + x + pat[None, None, :, 0] + j[0]),
            (np.arange(size)[:, None, None] + y + pat[None, None, :, 1] + j[1]),
        ),
        axis=-1,
    )
    img = _rendered(scene, info.name, width, height, frame)[0][y : y + size, x : x + size].copy()
    return {"sample_xy": xy, "sample_color": sc.astype(np.float32), "covered": rt.ids >= 0, "image": img}
