"""Renderers of the anti-aliasing modes: one per mode family, in the table :data:`RENDERERS`.

Conventions: a renderer takes ``(tris, info, width, height, pattern, background)`` and returns a
:class:`FrameResult`; the mode's ``resolve`` field picks the filter within its family
(:data:`DOWN_FILTERS`, :data:`POST_FILTERS`, :data:`casteljau.raster.aa.table.CFAA_RADII`).
Temporal modes are rendered as sequences (:func:`render_sequence`), frame ``n`` with the jitter
and pattern of frame ``n``; single-frame modes render each frame on its own. Screen space and
images as in :mod:`casteljau.raster.pipeline`.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.lib.stride_tricks import as_strided

from casteljau._validate import as_float_array, check_int
from casteljau.raster import pipeline as raster
from casteljau.raster.aa.post import fxaa, mlaa
from casteljau.raster.aa.resolve import csaa_resolve, quincunx_resolve, resolve_tent
from casteljau.raster.aa.table import CFAA_RADII, ModeInfo, csaa_subset, frame_pattern, lookup
from casteljau.raster.aa.temporal import frame_jitter, jittered, reproject, temporal_blend

__all__ = [
    "DOWN_FILTERS",
    "MAX_FRAMES",
    "POST_FILTERS",
    "RENDERERS",
    "FrameResult",
    "render_mode",
    "render_sequence",
    "temporal_step",
    "tent_down",
    "tent_taps",
]

#: Most frames a temporal sequence may have.
MAX_FRAMES = 64


@dataclasses.dataclass
class FrameResult:
    """One rendered frame: ``image`` (H, W, 3), ``shading_invocations`` per pixel (measured
    mean), ``motion`` (H, W, 2) or None."""

    image: np.ndarray
    shading_invocations: float
    motion: np.ndarray | None = None


Renderer = Callable[[raster.Triangles, ModeInfo, int, int, np.ndarray, np.ndarray], FrameResult]


def _target(tris: raster.Triangles, w: int, h: int, pos: np.ndarray, bg: np.ndarray) -> raster.RenderTarget:
    rt = raster.RenderTarget(w, h, pos, background=bg)
    rt.draw(tris)
    return rt


def _multisample(tris: raster.Triangles, info: ModeInfo, width: int, height: int, pat: np.ndarray,
                 bg: np.ndarray) -> FrameResult:  # fmt: skip
    """No AA, SSAA, MSAA and the raw frames of temporal modes: box resolve of the samples,
    shaded per sample (SSAA) or once per pixel per primitive."""
    shading = "sample" if info.shading == "sample" else "pixel"
    rt = _target(tris, width, height, pat, bg)
    img = rt.resolve(shading)
    inv = float(info.samples) * float((rt.ids >= 0).mean()) if shading == "sample" else rt.shading_invocations()
    return FrameResult(img, inv, rt.motion() if info.temporal else None)


#: Post-process filters by the mode's ``resolve``.
POST_FILTERS: dict[str, Callable[[np.ndarray], np.ndarray]] = {"mlaa": mlaa, "fxaa": fxaa}


def _post(tris: raster.Triangles, info: ModeInfo, width: int, height: int, pat: np.ndarray,
          bg: np.ndarray) -> FrameResult:  # fmt: skip
    """MLAA, FXAA: the 1-spp image, then the post-process filter."""
    res = _multisample(tris, info, width, height, pat, bg)
    return FrameResult(POST_FILTERS[info.resolve](res.image), res.shading_invocations)


def _fsaa_hi(tris: raster.Triangles, width: int, height: int, k: int, bg: np.ndarray) -> np.ndarray:
    """Render at k x resolution, 1 spp at the high-res pixel centres, per-pixel shading."""
    scale = np.array([k, k], dtype=np.float64)
    big = dataclasses.replace(tris, xy=tris.xy * scale, prev_xy=tris.prev_xy * scale)
    return raster.render(big, width * k, height * k, [[0.5, 0.5]], background=bg)


def tent_taps(k: int) -> tuple[np.ndarray, np.ndarray]:
    """The 2k taps of :func:`tent_down` along one axis: offsets ``d`` (high-res pixel centres, in
    high-res pixels from the output pixel's centre) and normalised weights ``1 - |d| / k``.

    Examples
    --------
    >>> d, w = tent_taps(2)
    >>> d.tolist(), (w * 8).tolist()
    ([-1.5, -0.5, 0.5, 1.5], [1.0, 3.0, 3.0, 1.0])
    """
    d = np.arange(-k + 0.5, k, 1.0)  # 2k taps
    wt = np.maximum(0, 1 - np.abs(d) / k)
    return d, wt / wt.sum()


def tent_down(big: np.ndarray, k: int) -> np.ndarray:
    """Down-filter a k x image (kH, kW, 3) with a separable tent of radius k high-res pixels (one
    output pixel) centred on each output pixel: weights ``1 - |d| / k`` at high-res centre
    offsets d, normalised (edges replicate the border).

    Examples
    --------
    A 2x image whose left 3 high-res columns are white: the 4 taps (1, 3, 3, 1) / 8 of output
    column 1 (high-res columns 1..4) see 1 + 3 white of 8:

    >>> big = np.zeros((4, 8, 3)); big[:, :3] = 1
    >>> tent_down(big, 2)[0, :, 0].tolist()
    [1.0, 0.5, 0.0, 0.0]
    """
    wt = tent_taps(k)[1]
    pad = k // 2
    p = np.pad(big, ((pad, pad), (pad, pad), (0, 0)), mode="edge")
    h, w = big.shape[0] // k, big.shape[1] // k
    # The 2k taps of each output row / column as a strided view (no gathered copy): tap j of output
    # row i is padded row k i + j. The products are the same tensordot over the same values, so the
    # result does not depend on how the taps are fetched.
    s0, s1, s2 = p.strides
    taps = as_strided(p, shape=(h, 2 * k, p.shape[1], 3), strides=(k * s0, s0, s1, s2), writeable=False)
    rows = np.tensordot(taps, wt, axes=([1], [0]))  # (h, W', 3)
    r0, r1, r2 = rows.strides
    taps = as_strided(rows, shape=(h, w, 2 * k, 3), strides=(r0, k * r1, r1, r2), writeable=False)
    return np.tensordot(taps, wt, axes=([2], [0]))


def _box_down(big: np.ndarray, k: int) -> np.ndarray:
    h, w = big.shape[0] // k, big.shape[1] // k
    return big.reshape(h, k, w, k, 3).mean(axis=(1, 3))


#: FSAA down-filters by the mode's ``resolve``.
DOWN_FILTERS: dict[str, Callable[[np.ndarray, int], np.ndarray]] = {"box": _box_down, "tent": tent_down}


def _fsaa(tris: raster.Triangles, info: ModeInfo, width: int, height: int, pat: np.ndarray,
          bg: np.ndarray) -> FrameResult:  # fmt: skip
    """FSAA: render at k x resolution (k x k = the mode's samples), then down-filter."""
    k = math.isqrt(info.samples)
    big = _fsaa_hi(tris, width, height, k, bg)
    img = DOWN_FILTERS[info.resolve](big, k)
    return FrameResult(img, float(k * k) * float(np.mean(np.any(big != bg, axis=2))))


def _csaa(tris: raster.Triangles, info: ModeInfo, width: int, height: int, pat: np.ndarray,
          bg: np.ndarray) -> FrameResult:  # fmt: skip
    """CSAA: coverage at every coverage sample, colour from the 4 stored ones (:func:`csaa_resolve`)."""
    rt = _target(tris, width, height, info.coverage_pattern, bg)
    eff = csaa_resolve(rt.ids, csaa_subset(info.samples), info.coverage_pattern)
    h, w = eff.shape[:2]
    x = np.arange(w)[None, :, None] + 0.5 + np.zeros((h, 1, info.samples))
    y = np.arange(h)[:, None, None] + 0.5 + np.zeros((1, w, info.samples))
    img = rt.shade(eff, x, y).mean(axis=2)
    return FrameResult(img, rt.shading_invocations())


def _quincunx(tris: raster.Triangles, info: ModeInfo, width: int, height: int, pat: np.ndarray,
              bg: np.ndarray) -> FrameResult:  # fmt: skip
    """Quincunx: centre and corner samples on a target one pixel larger, 5-tap resolve."""
    rt = _target(tris, width + 1, height + 1, pat, bg)
    sc = rt.sample_colors("pixel")
    return FrameResult(quincunx_resolve(sc[:-1, :-1, 0], sc[:, :, 1]), rt.shading_invocations())


def _cfaa(tris: raster.Triangles, info: ModeInfo, width: int, height: int, pat: np.ndarray,
          bg: np.ndarray) -> FrameResult:  # fmt: skip
    """CFAA: MSAA samples, radial tent resolve over the pixel and its neighbours."""
    rt = _target(tris, width, height, pat, bg)
    img = resolve_tent(rt.sample_colors("pixel"), pat, CFAA_RADII[info.resolve])
    return FrameResult(img, rt.shading_invocations())


#: The renderer of each mode family.
RENDERERS: dict[str, Renderer] = {
    "none": _multisample,
    "ssaa": _multisample,
    "msaa": _multisample,
    "temporal": _multisample,
    "post": _post,
    "fsaa": _fsaa,
    "csaa": _csaa,
    "quincunx": _quincunx,
    "cfaa": _cfaa,
}


def render_mode(
    tris: raster.Triangles, mode: str, width: int, height: int, *, frame: int = 0, background: Any = (0, 0, 0)
) -> FrameResult:
    """Render one frame of a single-frame ``mode`` (for temporal modes: frame ``frame``'s raw,
    unfiltered image with its jittered or alternating pattern) with its family's renderer.

    Examples
    --------
    A white half-plane x < 8 at 16 x 16: 4x MSAA and the box FSAA keep the hard edge, the
    2x tent blurs it to 7/8, 1/8 (taps (1, 3, 3, 1) / 8):

    >>> q = [[[-20, -20], [8, -20], [8, 36]], [[-20, -20], [8, 36], [-20, 36]]]
    >>> tris = raster.make_triangles(q, np.ones((2, 3)))
    >>> [render_mode(tris, m, 16, 16).image[0, 6:10, 0].tolist() for m in ("msaa4", "fsaa2_box", "fsaa2_tent")]
    [[1.0, 1.0, 0.0, 0.0], [1.0, 1.0, 0.0, 0.0], [1.0, 0.875, 0.125, 0.0]]
    """
    info = lookup(mode)
    width = check_int("width", width, lo=1, hi=raster.MAX_SIZE)
    height = check_int("height", height, lo=1, hi=raster.MAX_SIZE)
    bg = as_float_array("background", background, ndim=1, last=3)
    if width * height * info.samples > raster.MAX_TARGET_SAMPLES:
        raise ValueError(f"width: {width} x {height} x {info.samples} samples exceed {raster.MAX_TARGET_SAMPLES}")
    pat = frame_pattern(info, frame)
    if info.temporal:
        tris = jittered(tris, frame_jitter(mode, frame))
    return RENDERERS[info.family](tris, info, width, height, pat, bg)


def render_sequence(
    scene_fn: Any,
    mode: str,
    width: int,
    height: int,
    frames: int = 8,
    *,
    alpha: float = 0.1,
    background: Any = (0, 0, 0),
) -> np.ndarray:
    """Render ``frames`` frames (F, H, W, 3); ``scene_fn(n)`` returns the Triangles of frame n.

    Temporal modes filter across frames: TAA = 1 spp at the Halton(2, 3) jitter of frame n
    (:func:`frame_jitter`; a jittered projection, so shading moves with the sample),
    reprojected history through the rasterizer's motion vectors, 3x3 neighbourhood clamp,
    ``alpha`` blend (:func:`temporal_blend`); TXAA = the same over an MSAA 2x/4x resolve
    jittered by +-1/4 px; MFAA = 2x MSAA alternating two 2x patterns that together
    form the 4x pattern, averaged with the clamped reprojection of the previous frame's raw
    resolve (the temporal synthesis). Single-frame modes render each frame on its own.

    Examples
    --------
    TAA on a static half-plane x < 8.5: pixel 8's single jittered sample alternates outside
    (jitter x = 0, -1/4, 1/4, ... of Halton base 2: on the edge is outside) and inside, and the
    blend with ``alpha = 0.1`` climbs towards the true coverage 1/2:

    >>> q = [[[-20, -20], [8.5, -20], [8.5, 36]], [[-20, -20], [8.5, 36], [-20, 36]]]
    >>> tris = raster.make_triangles(q, np.ones((2, 3)))
    >>> seq = render_sequence(lambda n: tris, "taa", 16, 16, 16)
    >>> [round(float(v), 3) for v in seq[::3, 0, 8, 0]]
    [0.0, 0.181, 0.222, 0.343, 0.34, 0.429]
    """
    lookup(mode)  # validates the mode before any frame
    frames = check_int("frames", frames, lo=1, hi=MAX_FRAMES)
    out = []
    state = None
    for n in range(frames):
        img, state, _ = temporal_step(scene_fn(n), mode, width, height, n, state, alpha=alpha, background=background)
        out.append(img)
    return np.stack(out)


def temporal_step(
    tris: raster.Triangles,
    mode: str,
    width: int,
    height: int,
    frame: int,
    state: np.ndarray | None,
    *,
    alpha: float = 0.1,
    background: Any = (0, 0, 0),
) -> tuple[np.ndarray, np.ndarray | None, float]:
    """Frame ``frame`` of a sequence from the previous frame's ``state``: returns the frame's image
    (H, W, 3), the state the next frame needs and the frame's measured shading invocations per pixel.

    The state is the history a temporal mode carries (float64 (H, W, 3), ``None`` before frame 0):
    TAA and TXAA the blended output of the previous frame, MFAA the previous frame's raw resolve
    (see :func:`render_sequence`, which is this step applied for n = 0, 1, ...). Single-frame modes
    carry no state. A pure function: the caller keeps the state (a player renders frame n + 1 from
    frame n's state: one frame's work per step instead of n + 1).

    Examples
    --------
    Stepping a static half-plane with TAA gives :func:`render_sequence`'s frames exactly:

    >>> q = [[[-20, -20], [8.5, -20], [8.5, 36]], [[-20, -20], [8.5, 36], [-20, 36]]]
    >>> tris = raster.make_triangles(q, np.ones((2, 3)))
    >>> img0, st, _ = temporal_step(tris, "taa", 16, 16, 0, None)
    >>> img1, st, inv = temporal_step(tris, "taa", 16, 16, 1, st)
    >>> bool(np.array_equal(img1, render_sequence(lambda n: tris, "taa", 16, 16, 2)[1]))
    True
    """
    info = lookup(mode)
    res = render_mode(tris, mode, width, height, frame=frame, background=background)
    if not info.temporal:
        return res.image, None, res.shading_invocations
    assert res.motion is not None
    if info.history == "pair":
        img = res.image if state is None else temporal_blend(res.image, reproject(state, res.motion), alpha=0.5, clamp=True)
        return img, res.image, res.shading_invocations
    img = res.image if state is None else temporal_blend(res.image, reproject(state, res.motion), alpha=alpha)
    return img, img, res.shading_invocations
