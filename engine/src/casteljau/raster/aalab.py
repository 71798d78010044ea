"""View models of the anti-aliasing lab's figures (docs/aalab.md): frames, the pixel loupe, sample
patterns with their filter taps, and the error map against the ground truth.

Conventions:

* Square frames of ``size`` x ``size`` pixels of the scenes of :data:`casteljau.raster.pipeline.SCENES`,
  frame ``n`` at scene time ``n`` (:func:`casteljau.raster.aa.render`); y down, origin top-left.
* Pictures go to the page as ``uint8`` RGBA (H, W, 4), alpha 255: ``round(255 * clip(v, 0, 1))`` of
  the engine's display-referred values (:func:`rgba8`), ready for a canvas ``ImageData``.
* Sample positions in pixels: the pattern figure measures them from the top-left corner of the
  middle pixel of a 3 x 3 block (so neighbours' samples lie in [-1, 2]); the loupe from the
  top-left corner of its crop.
* Error maps: the signed luma error ``e = (image - truth) . (0.299, 0.587, 0.114)`` against
  :func:`casteljau.raster.quality.ground_truth` (16 x 16 samples per pixel), drawn as
  :func:`error_rgba` (red where the mode is too bright, blue where too dark, white at 0; full
  colour at ``|e| >= ERROR_SCALE``).
* Bad input raises ``ValueError`` whose message starts with the argument's name.
"""

from __future__ import annotations

import functools
import hashlib
from typing import Annotated, Any, TypedDict

import numpy as np

from casteljau._validate import check_choice, check_int
from casteljau.api import NDArray, Range, cost, heavy
from casteljau.raster import aa, quality
from casteljau.raster import pipeline as raster
from casteljau.raster.aa.table import Mode
from casteljau.raster.pipeline import Scene

__all__ = [
    "ERROR_SCALE", "LUMA", "MOTION_FRAMES", "SCORE_FRAME", "axis_top", "error_rgba", "errors", "flicker_steps", "frame", "loupe",
    "motion", "pattern", "rgba8", "score", "split",
]  # fmt: skip

__browser__ = ["frame", "loupe", "pattern", "errors", "score", "split", "motion"]

#: Rec. 601 luma weights of the error map.
LUMA = np.array([0.299, 0.587, 0.114])
#: Luma error drawn at full colour in :func:`error_rgba`.
ERROR_SCALE = 0.5
#: Frames :func:`motion` measures (the lab's frame field runs over 0..15).
MOTION_FRAMES = 16
#: The frame :func:`score` measures by default: the eighth, so temporal modes have 7 frames of history.
SCORE_FRAME = 7

Size = Annotated[int, Range(16, 256)]
Frame = Annotated[int, Range(0, aa.MAX_FRAMES - 1)]


def rgba8(image: Any) -> np.ndarray:
    """(H, W, 3) values in [0, 1] to (H, W, 4) uint8 RGBA, alpha 255: ``round(255 * clip(v, 0, 1))``.

    Examples
    --------
    >>> rgba8(np.array([[[0.0, 0.5, 1.2]]])).tolist()
    [[[0, 128, 255, 255]]]
    """
    img = np.asarray(image, dtype=np.float64)
    out = np.full(img.shape[:-1] + (4,), 255, dtype=np.uint8)
    out[..., :3] = np.rint(np.clip(img, 0.0, 1.0) * 255.0)
    return out


def error_rgba(error: Any) -> np.ndarray:
    """Signed errors (H, W) to RGBA (H, W, 4) uint8: white at 0, towards red (255, 0, 0) for
    positive and blue (0, 0, 255) for negative errors, reached at ``|e| = ERROR_SCALE``.

    Examples
    --------
    >>> error_rgba(np.array([[0.0, 0.25, -0.5]])).tolist()
    [[[255, 255, 255, 255], [255, 128, 128, 255], [0, 0, 255, 255]]]
    """
    e = np.clip(np.asarray(error, dtype=np.float64) / ERROR_SCALE, -1.0, 1.0)
    fade = 1.0 - np.abs(e)
    rgb = np.stack([np.where(e > 0, 1.0, fade), fade, np.where(e < 0, 1.0, fade)], axis=-1)
    return rgba8(rgb)


class LabFrame(TypedDict):
    """A frame ``rgba`` (size, size, 4) uint8 of a mode, the first 16 hex digits of its bytes'
    SHA-256 (``digest``: the same frame in CPython and in the browser has the same digest), its
    measured shading invocations per pixel and the mode's card: numbers and ids only
    (:class:`casteljau.raster.aa.table.ModeInfo` fields; ``card`` names the card's words and
    ``cost`` itemises ``bytes_per_pixel`` as ``(buffer, count, bytes each)``, put into words by the
    figure's strings)."""

    rgba: NDArray
    digest: str
    shading_invocations: float
    samples: int
    color_samples: int
    bytes_per_pixel: float
    family: str
    shading: str
    temporal: bool
    card: str
    cost: tuple[tuple[str, int, float], ...]


def _frame_cost(scene: str, mode: str, size: int, frame: int, **_: object) -> float:
    """One frame's work, or for a temporal mode the frames of its sequence not yet rendered
    (:func:`casteljau.raster.aa.frames_to_render`: a player stepping forward asks for one)."""
    return aa.frame_cost(mode, scene, size, size) * aa.frames_to_render(scene, mode, size, size, frame)


@cost(_frame_cost, reduce="size, frame")
def frame(scene: Scene = "siemens_star", mode: Mode = "msaa4", size: Size = 256, frame: Frame = 0) -> LabFrame:
    """Browser entry: frame ``frame`` of ``mode`` on ``scene`` as RGBA, with the mode's card.

    The picture is :func:`casteljau.raster.aa.render`'s image through :func:`rgba8`.

    Examples
    --------
    >>> f = frame("siemens_star", "msaa4", 32)
    >>> f["rgba"].shape, f["rgba"].dtype.name, f["samples"], f["bytes_per_pixel"], f["family"], f["card"]
    ((32, 32, 4), 'uint8', 4, 36.0, 'msaa', 'msaa')
    >>> f["cost"]
    (('sample', 4, 8.0), ('resolve', 1, 4.0))
    """
    info = aa.lookup(mode)
    size = check_int("size", size, lo=16, hi=256)
    out = aa.render(scene, mode, size, size, frame)
    rgba = rgba8(out["image"])
    return {
        "rgba": rgba,
        "digest": hashlib.sha256(rgba.tobytes()).hexdigest()[:16],
        "shading_invocations": float(out["shading_invocations"]),
        "samples": info.samples,
        "color_samples": info.color_samples,
        "bytes_per_pixel": float(info.bytes_per_pixel),
        "family": info.family,
        "shading": info.shading,
        "temporal": info.temporal,
        "card": info.card,
        "cost": info.cost,
    }


class SplitView(TypedDict):
    """Where the comparison's divider falls: mode A shows frame columns ``[0, column)`` and mode B
    ``[column, size)``; ``percent`` is ``100 * column / size``, the divider's place across the frame."""

    column: int
    percent: float


def split(size: Size = 256, split: Annotated[int, Range(0, 100)] = 50) -> SplitView:
    """Browser entry: the frame column at ``split`` percent of a ``size``-pixel-wide frame,
    ``column = floor(size * split / 100)``, so the divider between two modes' frames always falls on
    a pixel boundary (both frames are whole engine frames; each side shows its own pixels).

    Examples
    --------
    >>> split(256, 50), split(128, 33), split(256, 0)["column"], split(256, 100)["column"]
    ({'column': 128, 'percent': 50.0}, {'column': 42, 'percent': 32.8125}, 0, 256)
    >>> split(256, 101)
    Traceback (most recent call last):
    ...
    ValueError: split: must be <= 100, got 101
    """
    size = check_int("size", size, lo=16, hi=256)
    pct = check_int("split", split, lo=0, hi=100)
    column = size * pct // 100
    return {"column": column, "percent": 100.0 * column / size}


class LabLoupe(TypedDict):
    """The loupe: the mode's pixels ``rgba`` and the ``truth``'s (n, n, 4) uint8, each pixel's
    coverage samples ``sample_xy`` (n, n, N, 2) in pixels from the crop's corner, their stored
    colours ``sample_rgba`` (n, n, N, 4), whether a primitive ``covered`` them (n, n, N), and how
    many of the ``sample_count`` samples it did (``covered_count``)."""

    rgba: NDArray
    truth: NDArray
    sample_xy: NDArray
    sample_rgba: NDArray
    covered: NDArray
    covered_count: int
    sample_count: int


def _loupe_cost(scene: str, mode: str, size: int, n: int, frame: int, **_: object) -> float:
    truth = quality.TRUTH_OVERHEAD[scene] + quality.TRUTH_COST[scene] * n * n
    return _frame_cost(scene, mode, size, frame) + truth


@cost(_loupe_cost, reduce="size, frame")
def loupe(
    scene: Scene = "siemens_star", mode: Mode = "msaa4", size: Size = 256,
    x: Annotated[int, Range(0, 255)] = 72, y: Annotated[int, Range(0, 255)] = 88,
    n: Annotated[int, Range(2, 16)] = 8, frame: Frame = 0,
) -> LabLoupe:  # fmt: skip
    """Browser entry: the ``n`` x ``n`` pixels from (x, y) of the frame, their samples, and the same
    pixels of the ground truth (:func:`casteljau.raster.quality.ground_truth` of that window, at the
    frame's scene time).

    The samples are :func:`casteljau.raster.aa.loupe`'s; the crop lies inside the frame.

    Examples
    --------
    >>> lp = loupe("siemens_star", "msaa4", 32, x=12, y=12, n=4)
    >>> lp["rgba"].shape, lp["sample_xy"].shape, lp["covered"].dtype.name
    ((4, 4, 4), (4, 4, 4, 2), 'bool')
    >>> bool(np.all((lp["sample_xy"] > 0) & (lp["sample_xy"] < 4)))
    True
    """
    size = check_int("size", size, lo=16, hi=256)
    n = check_int("n", n, lo=2, hi=16)
    x = check_int("x", x, lo=0, hi=size - n)
    y = check_int("y", y, lo=0, hi=size - n)
    out = aa.loupe(scene, mode, size, size, x=x, y=y, size=n, frame=frame)
    tris = raster.scene(scene, size, size, float(frame))
    truth, _ = quality.ground_truth(tris, n, n, origin=(x, y))
    return {
        "rgba": rgba8(out["image"]),
        "truth": rgba8(truth),
        "sample_xy": out["sample_xy"] - np.array([x, y], dtype=np.float64),
        "sample_rgba": rgba8(out["sample_color"]),
        "covered": out["covered"],
        "covered_count": int(np.count_nonzero(out["covered"])),
        "sample_count": int(out["covered"].size),
    }


class PatternView(TypedDict):
    """One pixel's samples and resolve taps, in pixels from the middle pixel's top-left corner of a
    3 x 3 block: ``color`` (S, 2) stored samples, ``coverage`` (N, 2) coverage samples, ``taps``
    (T, 2) every sample the resolve of the middle pixel reads with its ``weights`` (T,) (sum 1),
    and ``history`` (K, S, 2) the stored samples of the K previous frames (temporal modes)."""

    color: NDArray
    coverage: NDArray
    taps: NDArray
    weights: NDArray
    history: NDArray


def _taps(info: aa.ModeInfo, pat: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Positions and weights of the samples one pixel's resolve reads (see :class:`PatternView`)."""
    if info.family == "quincunx":  # centre 1/2, the four shared corners 1/8 each
        return np.array([[0.5, 0.5], [0, 0], [1, 0], [0, 1], [1, 1]], dtype=np.float64), np.array([0.5] + [0.125] * 4)
    if info.family == "cfaa":
        w = aa.tent_weights(pat, aa.CFAA_RADII[info.resolve])
        dy, dx, q = np.nonzero(w)
        return pat[q] + np.stack([dx - 1, dy - 1], axis=1), w[dy, dx, q]
    if info.family == "fsaa" and info.resolve == "tent":  # separable tent over 2k x 2k high-res centres
        k = int(round(np.sqrt(pat.shape[0])))
        d, w1 = aa.tent_taps(k)
        gx, gy = np.meshgrid(0.5 + d / k, 0.5 + d / k)
        return np.stack([gx.ravel(), gy.ravel()], axis=1), np.outer(w1, w1).ravel()
    if info.family == "post":  # the post filters read neighbourhoods of the 1 spp image (not a fixed tap set)
        return pat.copy(), np.ones(len(pat))
    return pat.copy(), np.full(len(pat), 1.0 / len(pat))


def pattern(mode: Mode = "msaa4", frame: Annotated[int, Range(0, 10**6)] = 0,
            history: Annotated[int, Range(0, 15)] = 3) -> PatternView:  # fmt: skip
    """Browser entry: ``mode``'s samples at ``frame`` (:func:`casteljau.raster.aa.sample_pattern`), the
    taps of its resolve filter with their weights, and the samples of up to ``history`` earlier frames.

    Taps: box resolves weigh the pixel's own colour samples equally; Quincunx reads its centre (1/2)
    and the four corner samples it shares with its neighbours (1/8 each); CFAA's tents also read
    neighbours' samples (:func:`casteljau.raster.aa.tent_weights`); the FSAA tent reads 2k x 2k
    high-resolution pixels (:func:`casteljau.raster.aa.tent_taps`, separable). Post-process modes
    list their one sample (weight 1); their filters read image neighbourhoods, not a tap set.

    Examples
    --------
    >>> p = pattern("quincunx")
    >>> p["color"].tolist(), p["weights"].tolist()
    ([[0.5, 0.5], [0.0, 0.0]], [0.5, 0.125, 0.125, 0.125, 0.125])
    >>> p = pattern("cfaa4_narrow")
    >>> len(p["taps"]), round(float(p["weights"].sum()), 12), pattern("taa", 5)["history"].shape
    (8, 1.0, (3, 1, 2))
    """
    info = aa.lookup(mode)
    frame = check_int("frame", frame, lo=0, hi=10**6)
    history = check_int("history", history, lo=0, hi=15)
    now = aa.sample_pattern(mode, frame)
    taps, weights = _taps(info, aa.frame_pattern(info, frame))
    taps = taps + aa.frame_jitter(mode, frame)
    k = min(frame, history) if info.temporal else 0
    past = [aa.sample_pattern(mode, f)["color"] for f in range(frame - k, frame)]
    hist = np.array(past) if past else np.zeros((0, len(now["color"]), 2))
    return {"color": now["color"], "coverage": now["coverage"], "taps": taps, "weights": weights, "history": hist}


@functools.lru_cache(maxsize=4)
def _truth(scene: str, size: int, t: float) -> tuple[np.ndarray, np.ndarray]:
    """Ground truth and edge mask of a scene (validated arguments); cached per scene, size and time."""
    img, edges = quality.ground_truth(raster.scene(scene, size, size, t), size, size)
    img.flags.writeable = False
    edges.flags.writeable = False
    return img, edges


class ErrorMap(TypedDict):
    """The mode's ``rgba``, the ``truth``'s, the error map ``error_rgba`` (all (size, size, 4) uint8),
    the signed luma error's largest magnitude ``max_error``, and RMSE, PSNR (dB), SSIM and edge RMSE
    of the mode's image against the truth."""

    rgba: NDArray
    truth: NDArray
    error_rgba: NDArray
    max_error: float
    rmse: float
    psnr: float
    ssim: float
    edge_rmse: float


def _errors_cost(scene: str, mode: str, size: int, frame: int, **_: object) -> float:
    truth = quality.TRUTH_OVERHEAD[scene] + quality.TRUTH_COST[scene] * size * size
    return truth + _frame_cost(scene, mode, size, frame) + quality.METRIC_COST * size * size


def _scored(scene: Scene, mode: Mode, size: int, frame: int) -> tuple[np.ndarray, np.ndarray, dict[str, float]]:
    """The mode's float64 image, the truth, and RMSE, PSNR, SSIM and edge RMSE between them (validated
    by the callers' front ends: :func:`errors` and :func:`score` share this kernel)."""
    check_choice("scene", scene, raster.SCENES)
    size = check_int("size", size, lo=16, hi=256)
    frame = check_int("frame", frame, lo=0, hi=aa.MAX_FRAMES - 1)
    img = aa.render(scene, mode, size, size, frame)["image"].astype(np.float64)
    gt, edges = _truth(scene, size, float(frame))
    metrics = {
        "rmse": quality.rmse(img, gt),
        "psnr": quality.psnr(img, gt),
        "ssim": quality.ssim(img, gt),
        "edge_rmse": quality.edge_rmse(img, gt, edges),
    }
    return img, gt, metrics


@cost(_errors_cost, reduce="size")
def errors(scene: Scene = "siemens_star", mode: Mode = "msaa4", size: Annotated[int, Range(16, 256)] = 128,
           frame: Frame = 0) -> ErrorMap:  # fmt: skip
    """Browser entry: the error map of ``mode`` on ``scene`` against the 16 x 16 ground truth, with the
    metrics of :mod:`casteljau.raster.quality` (computed in float64 from the float32 frame).

    The ground truth takes the longest (256 shaded samples per pixel); it is cached per scene, size
    and frame, so changing the mode renders only the mode's frame.

    Examples
    --------
    >>> e = errors("siemens_star", "none", 32)
    >>> e["error_rgba"].shape, e["max_error"] > 0.5, e["psnr"] < 30
    ((32, 32, 4), True, True)
    """
    img, gt, metrics = _scored(scene, mode, size, frame)
    err = (img - gt) @ LUMA
    return {
        "rgba": rgba8(img),
        "truth": rgba8(gt),
        "error_rgba": error_rgba(err),
        "max_error": float(np.abs(err).max()),
        "rmse": metrics["rmse"],
        "psnr": metrics["psnr"],
        "ssim": metrics["ssim"],
        "edge_rmse": metrics["edge_rmse"],
    }


class Score(TypedDict):
    """One point of the quality-against-cost plot: the ``mode``'s error against the ground truth
    (``rmse``, ``psnr`` in dB, ``ssim``, ``edge_rmse``, as :func:`errors` measures them) and its costs
    from the mode table (``samples``, ``shading_per_pixel`` nominal, ``bytes_per_pixel``)."""

    mode: str
    rmse: float
    psnr: float
    ssim: float
    edge_rmse: float
    samples: int
    shading_per_pixel: float
    bytes_per_pixel: float


@cost(_errors_cost, reduce="size")
def score(scene: Scene = "siemens_star", mode: Mode = "msaa4", size: Annotated[int, Range(16, 256)] = 64,
          frame: Frame = SCORE_FRAME) -> Score:  # fmt: skip
    """Browser entry: the quality and cost of ``mode`` on ``scene`` (one point per mode of the
    quality-against-cost plot): the metrics of :func:`errors` for the same arguments, without the
    pictures, and the costs of :class:`casteljau.raster.aa.table.ModeInfo`.

    Frame :data:`SCORE_FRAME` by default, for every mode alike (temporal modes have converged over
    7 earlier frames; the scene is at the same time for all). It declares the same work as
    :func:`errors`, so a point the budget refuses is refused alone (the truth is cached per scene,
    size and frame: the other modes' points reuse it).

    Examples
    --------
    >>> a, b = score("siemens_star", "none", 32), score("siemens_star", "ssaa_4x4", 32)
    >>> a["rmse"] > b["rmse"], (a["samples"], b["samples"]), (a["bytes_per_pixel"], b["bytes_per_pixel"])
    (True, (1, 16), (8.0, 132.0))
    >>> e = errors("siemens_star", "none", 32, frame=SCORE_FRAME)
    >>> (e["rmse"], e["ssim"]) == (a["rmse"], a["ssim"])
    True
    """
    info = aa.lookup(mode)
    _, _, metrics = _scored(scene, mode, size, frame)
    return {
        "mode": info.name,
        "rmse": metrics["rmse"],
        "psnr": metrics["psnr"],
        "ssim": metrics["ssim"],
        "edge_rmse": metrics["edge_rmse"],
        "samples": info.samples,
        "shading_per_pixel": float(info.shading_per_pixel),
        "bytes_per_pixel": float(info.bytes_per_pixel),
    }


def flicker_steps(frames: Any, truths: Any) -> np.ndarray:
    """Flicker of each frame after the first, (F - 1,): the mean over pixels of
    ``|(Y_k - Y_(k-1)) - (T_k - T_(k-1))|``, the frame-to-frame change of the image's luma ``Y``
    (:data:`LUMA`) that the ground truth's luma ``T`` does not also make. A still scene rendered
    the same way each frame scores 0; so does the truth itself (by definition); a jittered or
    alternating pattern over still edges scores the change it adds. ``truths`` is (F, H, W, 3), or
    (1, H, W, 3) for a still scene (then ``T_k - T_(k-1) = 0``).

    Examples
    --------
    One pixel that blinks 0, 1, 0 over a still truth of 1/2 changes by 1 each frame:

    >>> f = np.array([0.0, 1.0, 0.0]).reshape(3, 1, 1, 1) * np.ones(3)
    >>> flicker_steps(f, np.full((1, 1, 1, 3), 0.5)).round(12).tolist()
    [1.0, 1.0]
    >>> flicker_steps(f, f).tolist()
    [0.0, 0.0]
    """
    y = np.asarray(frames, dtype=np.float64) @ LUMA
    t = np.asarray(truths, dtype=np.float64) @ LUMA
    dt = np.diff(t, axis=0) if len(t) > 1 else np.zeros((1,) + t.shape[1:])
    return np.abs(np.diff(y, axis=0) - dt).mean(axis=(1, 2))


def _moves(scene: str) -> bool:
    """Whether the scene changes with its time (only then has each frame its own truth)."""
    return not np.array_equal(raster.scene(scene, 16, 16, 0.0).xy, raster.scene(scene, 16, 16, 1.0).xy)


@functools.lru_cache(maxsize=4)
def _motion_truths(scene: str, size: int) -> np.ndarray:
    """The ground truth of each of the :data:`MOTION_FRAMES` frames (one for a still scene), read-only."""
    times = range(MOTION_FRAMES) if _moves(scene) else range(1)
    out = np.stack([quality.ground_truth(raster.scene(scene, size, size, float(t)), size, size)[0] for t in times])
    out.flags.writeable = False
    return out


class Motion(TypedDict):
    """Error and flicker over the frames: ``rmse`` (F,) of frames 0..F-1 against each frame's ground
    truth, ``flicker`` (F - 1,) of frames 1..F-1 (:func:`flicker_steps`), their ``frames`` (F,) and
    ``flicker_frames`` (F - 1,) numbers, whether the scene ``moves``, and the tops of the plots'
    y axes (``rmse_top``, ``flicker_top``: :func:`axis_top` of each series' largest value)."""

    frames: NDArray
    rmse: NDArray
    flicker_frames: NDArray
    flicker: NDArray
    moves: bool
    rmse_top: float
    flicker_top: float


def axis_top(values: Any) -> float:
    """The smallest of 1, 2, 5 x 10^k at or above the largest of ``values`` (at least 0.01, so a
    series of zeros, a still scene's flicker, gets the ticks 0, 0.005, 0.01): the top of a plot's
    y axis from 0.

    Examples
    --------
    >>> axis_top([0.0, 0.0097]), axis_top([0.185, 0.05]), axis_top([0.0]), axis_top([0.02])
    (0.01, 0.2, 0.01, 0.02)
    """
    top = max(float(np.max(values)), 1e-2)
    k = int(np.floor(np.log10(top)))
    for m in (1, 2, 5, 10):
        cand = float(f"{m}e{k}")
        if cand >= top * (1 - 1e-12):
            return cand
    return float(f"1e{k + 1}")  # pragma: no cover


def _motion_cost(scene: str, mode: str, size: int, **_: object) -> float:
    truths = MOTION_FRAMES if _moves(scene) else 1
    per_truth = quality.TRUTH_OVERHEAD[scene] + quality.TRUTH_COST[scene] * size * size
    return MOTION_FRAMES * (aa.frame_cost(mode, scene, size, size) + quality.METRIC_COST * size * size) + truths * per_truth


@heavy(20)
@cost(_motion_cost, reduce="size")
def motion(scene: Scene = "rotating", mode: Mode = "taa", size: Annotated[int, Range(16, 48)] = 32) -> Motion:
    """Browser entry: the error and the flicker of ``mode`` on ``scene`` over :data:`MOTION_FRAMES`
    frames at ``size`` x ``size`` (smaller than the lab's frame: 16 ground truths of the turning fan
    at 256 x 256 would not fit one call's budget; at 32 x 32 they take about 2 s under Pyodide, once
    per scene: they are cached, so the other modes' curves cost their frames only).

    The frames are :func:`casteljau.raster.aa.render_sequence`'s (single-frame modes: each frame on
    its own), the RMSE is :func:`casteljau.raster.quality.rmse` of the float32 frame against frame
    k's 16 x 16 ground truth, the flicker :func:`flicker_steps`.

    Examples
    --------
    >>> m = motion("siemens_star", "msaa4", 16)
    >>> m["frames"].shape, m["flicker"].tolist() == [0.0] * 15, m["moves"]
    ((16,), True, False)
    >>> t = motion("siemens_star", "taa", 16)
    >>> bool(t["rmse"][15] < t["rmse"][0]), bool(t["flicker"].min() > 0)
    (True, True)
    """
    check_choice("scene", scene, raster.SCENES)
    info = aa.lookup(mode)
    size = check_int("size", size, lo=16, hi=48)
    seq = aa.render_sequence(lambda n: raster.scene(scene, size, size, float(n)), info.name, size, size, MOTION_FRAMES)
    seq = seq.astype(np.float32).astype(np.float64)
    truths = _motion_truths(scene, size)
    rmse = np.array([quality.rmse(seq[k], truths[k if len(truths) > 1 else 0]) for k in range(MOTION_FRAMES)])
    flicker = flicker_steps(seq, truths)
    return {
        "frames": np.arange(MOTION_FRAMES),
        "rmse": rmse,
        "flicker_frames": np.arange(1, MOTION_FRAMES),
        "flicker": flicker,
        "moves": len(truths) > 1,
        "rmse_top": axis_top(rmse),
        "flicker_top": axis_top(flicker),
    }
