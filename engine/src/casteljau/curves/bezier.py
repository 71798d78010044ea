"""Bezier curves of any degree n >= 1 in 2D or 3D: evaluation, de Casteljau, Bernstein basis and friends.

Conventions:

* A curve of degree ``n`` is given by ``points``, an array of shape ``(n+1, d)``
  with ``d`` in {2, 3}: the control points ``P_0 .. P_n`` in order. Lists of
  lists are accepted (JSON-friendly); everything is computed in float64.
* The parameter ``t`` runs over [0, 1]; ``B(0) = P_0`` and ``B(1) = P_n``.
  Values of ``t`` outside [0, 1] raise ``ValueError`` everywhere except in
  :func:`evaluate` with ``extrapolate=True``.
* The curve is (Bernstein form, Farin, *Curves and Surfaces for CAGD*, 5th ed., sec. 5.1)

      B(t) = sum_i C(n, i) (1 - t)^(n-i) t^i P_i,

  and de Casteljau's algorithm computes it by nested linear interpolation
  (lerp): ``P_i^0 = P_i``, ``P_i^k = (1 - t) P_i^(k-1) + t P_(i+1)^(k-1)``, and
  ``B(t) = P_0^n`` (Farin sec. 4.2). :func:`de_casteljau` returns those levels;
  :func:`evaluate` uses the Bernstein form as a matrix product (faster, and as
  stable on [0, 1] since every weight is non-negative).
* The derivative (hodograph) is the degree n-1 curve with control points
  ``n (P_(i+1) - P_i)`` (Farin sec. 5.3).
* Every public function states its arguments in the vocabulary of
  :mod:`casteljau.api` and is wrapped by :func:`casteljau.api.checked`: the one
  validation front end (:mod:`casteljau.frontend`) checks every call, from Python
  or from the page, before the body runs; the kernels (``_basis``, ``_eval``,
  ``_levels``, ``_split_many``, ...) trust their input.
* Bounds: at most :data:`MAX_CONTROL_POINTS` control points, coordinates within
  +-:data:`MAX_COORDINATE` (so that differences, squares and the hodograph stay
  finite), :data:`MAX_SAMPLES` samples per figure and :data:`MAX_EVALUATIONS`
  parameter values per call; :func:`evaluate`, :func:`bernstein` and :func:`flatten`
  also declare their work (:func:`casteljau.api.cost`) and refuse calls over the budget.
* Bad input (NaN/inf, wrong types or shapes, fewer than two control points, d not 2
  or 3, t outside [0, 1], unknown options, too much work) raises ``ValueError`` whose
  message starts with the argument's name. Results are always finite.

Browser entry points (see ``casteljau.registry``): ``figure``, ``evaluate``,
``de_casteljau``, ``bernstein``, ``split``, ``derivative``, ``elevate``,
``bounding_box``, ``flatten``, ``arc_length``, ``arc_length_param``, ``speed_figure``,
``cubic_shape``, ``shape_figure``, ``rational_evaluate``, ``join_figure``, ``circle_figure``.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, TypedDict

import numpy as np

from casteljau.api import ArrayLike, MaxSize, NDArray, Range, Shape, checked, cost

__all__ = [
    "BezierFigure",
    "CircleFigure",
    "KAPPA_MIDPOINT",
    "KAPPA_MINIMAX",
    "CubicShape",
    "Flattening",
    "JoinFigure",
    "SHAPE_KINDS",
    "ShapeFigure",
    "SpeedFigure",
    "MAX_CONTROL_POINTS",
    "MAX_COORDINATE",
    "MAX_EVALUATIONS",
    "MAX_FLATTEN_SEGMENTS",
    "MAX_SAMPLES",
    "arc_length",
    "arc_length_param",
    "bernstein",
    "bounding_box",
    "cubic_shape",
    "de_casteljau",
    "derivative",
    "elevate",
    "evaluate",
    "figure",
    "flatten",
    "join_figure",
    "circle_figure",
    "rational_evaluate",
    "shape_figure",
    "speed_figure",
    "split",
]

# What the page may call, through casteljau.registry (as "bezier.<function>").
__browser__ = [
    "figure",
    "evaluate",
    "de_casteljau",
    "bernstein",
    "split",
    "derivative",
    "elevate",
    "bounding_box",
    "flatten",
    "arc_length",
    "arc_length_param",
    "speed_figure",
    "cubic_shape",
    "shape_figure",
    "rational_evaluate",
    "join_figure",
    "circle_figure",
]

#: Most control points a curve may have (degree <= 63).
MAX_CONTROL_POINTS = 64
#: Largest coordinate magnitude of a control point (squares and sums of squares stay finite).
MAX_COORDINATE = 1e150
#: Most samples :func:`figure` draws of the curve and of the basis.
MAX_SAMPLES = 4096
#: Most parameter values one :func:`evaluate` or :func:`bernstein` call accepts.
MAX_EVALUATIONS = 1 << 22
#: Most line segments :func:`flatten` may produce before it reports the tolerance as too small.
MAX_FLATTEN_SEGMENTS = 1 << 16

# Parameter values are processed in chunks so the basis work arrays stay small (~16 MB).
_CHUNK_FLOATS = 1 << 20


# --------------------------------------------------------------------------- argument types

#: Control points ``P_0..P_n``: (n+1, d), 2 <= n+1 <= MAX_CONTROL_POINTS, d in {2, 3}.
Points = Annotated[
    ArrayLike, Shape((2, MAX_CONTROL_POINTS), (2, 3)), Range(-MAX_COORDINATE, MAX_COORDINATE)
]
#: One parameter value in [0, 1].
Param = Annotated[float, Range(0.0, 1.0)]
#: Parameter values: a scalar or an array of any shape, at most MAX_EVALUATIONS values.
Params = Annotated[ArrayLike, Shape(...), MaxSize(MAX_EVALUATIONS)]
#: Parameter values in [0, 1]: a scalar or a 1-D array.
Params01 = Param | Annotated[ArrayLike, Shape(None), Range(0.0, 1.0), MaxSize(MAX_EVALUATIONS)]
#: A degree for :func:`bernstein`.
Degree = Annotated[int, Range(0, MAX_CONTROL_POINTS - 1)]
#: Samples of a figure.
Samples = Annotated[int, Range(2, MAX_SAMPLES)]
#: A flattening tolerance (a distance, > 0).
Tolerance = Annotated[float, Range(0.0, None, lo_open=True)]


class BezierFigure(TypedDict):
    """What :func:`figure` returns (see there)."""

    degree: int
    levels: list[NDArray]
    point: NDArray
    tangent: NDArray
    curve: NDArray
    trace: NDArray
    basis_ts: NDArray
    basis: NDArray
    basis_at_t: NDArray
    bbox: NDArray
    hull: NDArray
    left: NDArray
    right: NDArray
    hodograph: NDArray
    hodograph_scale: float
    hodograph_polygon: NDArray
    hodograph_curve: NDArray
    hodograph_point: NDArray


class Flattening(TypedDict):
    """What :func:`flatten` returns (see there)."""

    polyline: NDArray
    ts: NDArray
    length: float
    length_lower: float
    length_upper: float
    segments: int


def _size(x: Any) -> int:
    return int(np.size(x))


def _eval_work(points: np.ndarray, ts: Any, **_: Any) -> float:
    """Work of :func:`evaluate`: per t and control point, the basis (3 ops) and the product (2 d)."""
    return float(points.shape[0]) * _size(ts) * (3 + 2 * points.shape[1])


def _bernstein_work(n: int, ts: Any, **_: Any) -> float:
    """Work of :func:`bernstein`: about 4 operations per basis value written."""
    return 4.0 * (n + 1) * _size(ts)


def _figure_work(points: np.ndarray, samples: int = 128, **_: Any) -> float:
    """Work of :func:`figure`: curve, trace, hodograph and basis at ``samples`` t, plus the
    bounding box (the split and the hull are O(m^2) and O(m log m), far below that)."""
    m, d = points.shape
    return float(samples) * m * (3 * (3 + 2 * d) + 4) + _bbox_work(points)


def _bbox_work(points: np.ndarray, **_: Any) -> float:
    """Work of the bounding box: 44 halvings of the intervals that may hold a root, each a de
    Casteljau split (m**2 / 2 lerps per component); measured: 64 random 3D points take 0.23 s
    under Pyodide, about 1.5e7 units at :data:`casteljau.api.WORK_BUDGET`'s rate."""
    m, d = points.shape
    return 1200.0 * m * m * d


def _flatten_segments(points: np.ndarray, tolerance: float) -> float:
    """A lower estimate of the segments :func:`flatten` needs: ``sqrt(n max|D2 P| / (8 tol))``.

    From the second differences ``D2 P_i = P_(i+2) - 2 P_(i+1) + P_i``: halving a piece
    divides its control polygon's distance from the chord by about 4, so the count grows
    like ``tol**-1/2`` (measured against the algorithm, the count is 1 to 2.5 times this).
    """
    n = points.shape[0] - 1
    if n < 2:
        return 1.0
    d2 = np.diff(points, 2, axis=0) / MAX_COORDINATE  # scaled: squares stay finite
    m2 = float(np.sqrt((d2 * d2).sum(axis=1)).max()) * MAX_COORDINATE
    return max(1.0, math.sqrt(n * m2 / (8.0 * tolerance)))


def _flatten_work(points: np.ndarray, tolerance: float = 1e-3, **_: Any) -> float:
    """Work of :func:`flatten`: pieces examined (about 2 x 2.5 x the estimate) x (n+1) d x ~25 operations."""
    segments = _flatten_segments(points, tolerance)
    if segments > MAX_FLATTEN_SEGMENTS:
        raise ValueError(
            f"tolerance: {tolerance} is too small for this curve (more than {MAX_FLATTEN_SEGMENTS} segments needed)"
        )
    return 5.0 * segments * points.shape[0] * points.shape[1] * 25


# --------------------------------------------------------------------------- kernels (no validation)


def _basis(m: int, t: np.ndarray) -> np.ndarray:
    """Bernstein basis of degree n = m - 1 at t (N,) -> (m, N): ``w[k] = C(n,k) t^k (1-t)^(n-k)``.

    Built from running products of t and 1 - t (no ``pow``), O(n) per t. At
    t = 0 and t = 1 the columns are exactly (1, 0, ..., 0) and (0, ..., 0, 1).
    """
    n = m - 1
    u = 1.0 - t
    w = np.empty((m, t.shape[0]))
    w[0] = 1.0
    for k in range(1, m):  # w[k] = t^k
        np.multiply(w[k - 1], t, out=w[k])
    upow = u.copy()
    for k in range(n - 1, -1, -1):  # w[k] *= (1-t)^(n-k)
        w[k] *= upow
        if k:
            upow *= u
    w *= np.array([math.comb(n, k) for k in range(m)], dtype=np.float64)[:, None]
    return w


def _eval(points: np.ndarray, ts: np.ndarray) -> np.ndarray:
    """B at many t: points (m, d) with m >= 1, ts (N,) -> (N, d). No validation.

    Bernstein form ``B(t) = sum_i b_{i,n}(t) P_i`` as a matrix product, chunked
    over t. On [0, 1] every weight is >= 0 and they sum to 1, so this is as
    stable as de Casteljau (error O(n eps max|P|)) and costs O(n) per t instead
    of O(n^2); B(0) = P_0 and B(1) = P_n exactly (see :func:`_basis`).
    """
    m, d = points.shape
    out = np.empty((ts.shape[0], d))
    if m == 1:
        out[:] = points[0]
        return out
    chunk = max(256, _CHUNK_FLOATS // (2 * m))
    block = max(64, (1 << 18) // (m * d))
    for start in range(0, ts.shape[0], chunk):
        w = _basis(m, ts[start : start + chunk])
        # sum_k P_k w_k as small matrix products: blocks of at most 2**18 multiply-adds stay under
        # OpenBLAS's threading threshold, since worker threads only add contention at this size
        for a in range(0, w.shape[1], block):
            b = min(a + block, w.shape[1])
            out[start + a : start + b] = (points.T @ w[:, a:b]).T
    return out


def _levels(points: np.ndarray, t: float) -> list[np.ndarray]:
    """All de Casteljau levels at one t: levels[k] has n+1-k rows. No validation."""
    levels = [points.copy()]
    cur = points
    for _ in range(points.shape[0] - 1):
        cur = (1.0 - t) * cur[:-1] + t * cur[1:]
        levels.append(cur)
    return levels


def _split_many(coef: np.ndarray, t: float) -> tuple[np.ndarray, np.ndarray]:
    """Split many Bernstein polynomials/curves at the same t.

    ``coef`` has shape (K, m, ...) (K curves of m coefficients). Returns (left, right),
    each (K, m, ...), by the de Casteljau triangle: left_j = P_0^j, right_j = P_j^(m-1-j).
    """
    m = coef.shape[1]
    left = np.empty_like(coef)
    right = np.empty_like(coef)
    cur = coef
    left[:, 0] = cur[:, 0]
    right[:, m - 1] = cur[:, m - 1]
    for k in range(1, m):
        cur = (1.0 - t) * cur[:, :-1] + t * cur[:, 1:]
        left[:, k] = cur[:, 0]
        right[:, m - 1 - k] = cur[:, -1]
    return left, right


def _hull(xy: np.ndarray) -> np.ndarray:
    """Convex hull of 2-D points (m, 2) -> (k, 2): Andrew's monotone chain (A. M. Andrew, "Another
    efficient algorithm for convex hulls in two dimensions", Inf. Process. Lett. 9, 1979).

    Counter-clockwise, starting at the smallest (x, y) point, without repeated or collinear
    points; all points equal -> that one point, all collinear -> the two extreme points.
    No validation.
    """
    pts = np.unique(xy, axis=0)  # sorted by x, then y; duplicates removed
    if len(pts) <= 2:
        return pts

    def cross(o: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
        return float((a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]))

    def chain(seq: np.ndarray) -> list[np.ndarray]:
        out: list[np.ndarray] = []
        for p in seq:
            while len(out) >= 2 and cross(out[-2], out[-1], p) <= 0.0:
                out.pop()
            out.append(p)
        return out

    lower, upper = chain(pts), chain(pts[::-1])
    return np.array(lower[:-1] + upper[:-1])


def _bernstein(n: int, ts: np.ndarray) -> np.ndarray:
    """Bernstein basis b_{i,n}(t) = C(n,i) (1-t)^(n-i) t^i: ts (N,) -> (n+1, N). No validation."""
    return _basis(n + 1, ts)


# --------------------------------------------------------------------------- public API


@checked
@cost(_eval_work, reduce="ts")
def evaluate(points: Points, ts: Params, *, extrapolate: bool = False) -> NDArray:
    """Evaluate the Bezier curve with control points ``points`` at parameters ``ts``.

    ``points``: (n+1, d), d in {2, 3}, n >= 1. ``ts``: a scalar or an array of any
    shape with values in [0, 1] (any finite value when ``extrapolate=True``; the
    polynomial is then continued outside [0, 1], which is exact algebra but no
    longer lies in the control polygon's convex hull, loses the stability of
    non-negative weights, and overflows to inf/NaN for huge |t|). Returns
    ``ts.shape + (d,)``.

    Computed in the Bernstein form as one matrix product per chunk of t (O(n)
    per t); on [0, 1] all basis weights are non-negative, so this agrees with de
    Casteljau's nested lerps (:func:`de_casteljau`) to rounding, O(n eps max|P|),
    and interpolates the end points exactly. When extrapolating, a ``t`` so far out
    that the result overflows raises ``ValueError`` (``ts: ...``).

    Examples
    --------
    >>> evaluate([[0, 0], [1, 2], [2, 0]], [0.0, 0.5, 1.0])
    array([[0., 0.],
           [1., 1.],
           [2., 0.]])
    >>> evaluate([[0, 0], [1, 2], [2, 0]], 2.0, extrapolate=True)
    array([ 4., -8.])
    >>> evaluate([[0, 0], [1, 2], [2, 0]], 2.0)
    Traceback (most recent call last):
    ...
    ValueError: ts: values must lie in [0, 1] unless extrapolate is true, got 2.0
    """
    if not extrapolate and ts.size and (ts.min() < 0.0 or ts.max() > 1.0):
        bad = ts[(ts < 0.0) | (ts > 1.0)].ravel()[0]
        raise ValueError(f"ts: values must lie in [0, 1] unless extrapolate is true, got {float(bad)!r}")
    out = _eval(points, ts.ravel())
    if extrapolate and not np.isfinite(out).all():
        raise ValueError("ts: too far outside [0, 1] for these control points (the result overflows)")
    return out.reshape(ts.shape + (points.shape[1],))


@checked
def de_casteljau(points: Points, t: Param) -> list[NDArray]:
    """Every level of de Casteljau's construction at one parameter ``t`` in [0, 1].

    Returns a list of ``n+1`` arrays: ``levels[0]`` is the control polygon
    (n+1, d); ``levels[k]`` has ``n+1-k`` rows ``P_i^k = (1-t) P_i^(k-1) + t P_(i+1)^(k-1)``;
    ``levels[n]`` is ``[[B(t)]]`` of shape (1, d). This is exactly what the figure
    draws (Farin, sec. 4.2).

    Examples
    --------
    >>> [level.tolist() for level in de_casteljau([[0, 0], [1, 2], [2, 0]], 0.5)]
    [[[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]], [[0.5, 1.0], [1.5, 1.0]], [[1.0, 1.0]]]
    """
    return _levels(points, t)


@checked
@cost(_bernstein_work, reduce="ts")
def bernstein(n: Degree, ts: Params01) -> NDArray:
    """Bernstein basis polynomials of degree ``n`` at ``ts``.

    ``b_{i,n}(t) = C(n, i) (1 - t)^(n-i) t^i`` for i = 0..n (Farin, sec. 5.1).
    ``n``: integer 0 <= n <= MAX_CONTROL_POINTS - 1. ``ts``: scalar or 1-D array in [0, 1].
    Returns (n+1, len(ts)) for a 1-D ``ts`` and (n+1,) for a scalar. The columns
    sum to 1 (partition of unity) and every value is >= 0 on [0, 1].

    Examples
    --------
    >>> bernstein(2, 0.5)
    array([0.25, 0.5 , 0.25])
    >>> bernstein(1, [0.0, 0.25])
    array([[1.  , 0.75],
           [0.  , 0.25]])
    """
    tarr = np.asarray(ts, dtype=np.float64)
    out = _bernstein(n, np.atleast_1d(tarr))
    return out[:, 0] if tarr.ndim == 0 else out


@checked
def split(points: Points, t: Param) -> tuple[NDArray, NDArray]:
    """Split the curve at ``t`` in [0, 1] into two curves of the same degree.

    Returns ``(left, right)``, each (n+1, d): ``left`` traces B over [0, t] and
    ``right`` traces B over [t, 1], both reparametrized to [0, 1]:
    ``left_j = P_0^j`` and ``right_j = P_j^(n-j)``, the two outer edges of the de
    Casteljau triangle (Farin, sec. 4.6 "subdivision"). At ``t = 0`` (or 1) the
    left (or right) curve degenerates to a point.

    Examples
    --------
    >>> left, right = split([[0, 0], [1, 2], [2, 0]], 0.5)
    >>> left.tolist(), right.tolist()
    ([[0.0, 0.0], [0.5, 1.0], [1.0, 1.0]], [[1.0, 1.0], [1.5, 1.0], [2.0, 0.0]])
    """
    left, right = _split_many(points[None], t)
    return left[0], right[0]


@checked
def derivative(points: Points) -> NDArray:
    """The hodograph: control points of B'(t), a curve of degree n-1.

    ``B'(t) = n sum_{i=0}^{n-1} (P_(i+1) - P_i) b_{i,n-1}(t)`` (Farin, sec. 5.3), so
    the result is ``n (P_(i+1) - P_i)``, shape (n, d). For n = 1 it has one row,
    the constant velocity ``P_1 - P_0``.

    Examples
    --------
    >>> derivative([[0, 0], [1, 2], [2, 0]])
    array([[ 2.,  4.],
           [ 2., -4.]])
    """
    n = points.shape[0] - 1
    return n * np.diff(points, axis=0)


@checked
def elevate(points: Annotated[ArrayLike, Shape((2, MAX_CONTROL_POINTS - 1), (2, 3)), Range(-MAX_COORDINATE, MAX_COORDINATE)]) -> NDArray:
    """Degree elevation: the same curve written with n+2 control points.

    ``Q_0 = P_0``, ``Q_i = (i/(n+1)) P_(i-1) + (1 - i/(n+1)) P_i`` for 1 <= i <= n,
    ``Q_(n+1) = P_n`` (Farin, sec. 5.1, "degree elevation"). ``points`` may have at
    most MAX_CONTROL_POINTS - 1 rows so that the result stays within the cap.

    Examples
    --------
    >>> elevate([[0, 0], [1, 2], [2, 0]])
    array([[0.        , 0.        ],
           [0.66666667, 1.33333333],
           [1.33333333, 1.33333333],
           [2.        , 0.        ]])
    """
    pts = points
    n = pts.shape[0] - 1
    a = (np.arange(1, n + 1, dtype=np.float64) / (n + 1))[:, None]
    inner = a * pts[:-1] + (1.0 - a) * pts[1:]
    return np.concatenate([pts[:1], inner, pts[-1:]], axis=0)


def _derivative_roots(coef: np.ndarray, *, depth: int = 44, max_intervals: int = 4096) -> np.ndarray:
    """Candidate parameters where the Bernstein polynomials ``coef`` (d, m) may vanish in [0, 1].

    Root isolation by recursive subdivision (Lane & Riesenfeld 1981; the
    variation-diminishing property, Farin sec. 5.5): on an interval where all
    Bernstein coefficients have one sign (zeros allowed) the polynomial has no
    sign change inside, so the interval is discarded; other intervals are halved.
    After ``depth`` halvings the survivors are shorter than 2**-depth and their
    midpoints approximate every sign change to that accuracy. Every split point
    is returned too, which catches roots that fall exactly on one. Returns a flat
    array of parameters in [0, 1] (a superset of the sign changes: extra
    candidates are harmless for a bounding box, they are points on the curve).
    """
    if coef.shape[1] == 1:
        return np.empty(0)
    cand = []
    c = coef.copy()
    lo = np.zeros(c.shape[0])
    width = 1.0
    for _ in range(depth):
        keep = (c.min(axis=1) < 0.0) & (c.max(axis=1) > 0.0)
        c, lo = c[keep], lo[keep]
        if c.shape[0] == 0:
            break
        if c.shape[0] > max_intervals:  # pathological clustering: keep the budget bounded
            c, lo = c[:max_intervals], lo[:max_intervals]
        width *= 0.5
        cand.append(lo + width)
        left, right = _split_many(c, 0.5)
        c = np.concatenate([left, right])
        lo = np.concatenate([lo, lo + width])
    keep = (c.min(axis=1) < 0.0) & (c.max(axis=1) > 0.0)
    cand.append(lo[keep] + 0.5 * width)
    return np.clip(np.concatenate(cand), 0.0, 1.0) if cand else np.empty(0)


@checked
@cost(_bbox_work, reduce="points")
def bounding_box(points: Points) -> NDArray:
    """The exact, tight axis-aligned bounding box of the curve over t in [0, 1].

    Each coordinate's extremes lie at t = 0, t = 1 or where that coordinate of
    B'(t) changes sign. The roots of each coordinate of the hodograph (a
    Bernstein polynomial of degree n-1) are isolated by subdivision (see
    ``_derivative_roots``) to within 2**-44 in t; since B' = 0 there, the
    extreme values are then exact to ~2**-88 times |B''|, i.e. to rounding.
    This box is in general much smaller than the control points' box (the
    convex-hull bound). Returns ``[[min_x, min_y(, min_z)], [max_x, ...]]``, shape (2, d).

    Examples
    --------
    >>> bounding_box([[0, 0], [1, 2], [2, 0]])  # the apex is B(1/2) = (1, 1), not the control point (1, 2)
    array([[0., 0.],
           [2., 1.]])
    """
    return _bbox(points)


def _bbox(pts: np.ndarray) -> np.ndarray:
    """Tight bounding box of validated control points (see :func:`bounding_box`)."""
    hodo = (pts.shape[0] - 1) * np.diff(pts, axis=0)  # (n, d)
    values = _eval(pts, np.concatenate([[0.0, 1.0], _derivative_roots(hodo.T)]))
    return np.stack([values.min(axis=0), values.max(axis=0)])


@checked
@cost(_flatten_work, reduce="tolerance")
def flatten(points: Points, tolerance: Tolerance = 1e-3) -> Flattening:
    """Adaptive flattening into a polyline, with an arc-length estimate.

    Flatness criterion (exact bound, any degree): on a piece with control points
    ``Q_0..Q_n``, ``B(t) - L(t) = sum_i b_{i,n}(t) (Q_i - L(i/n))`` where
    ``L(t) = (1-t) Q_0 + t Q_n`` is the chord, because the chord written as a
    degree-n curve has control points ``L(i/n)`` (linear precision, Farin sec. 5.1).
    So ``|B(t) - L(t)| <= max_i |Q_i - L(i/n)|``; a piece is accepted as a single
    segment when that maximum is <= ``tolerance``, otherwise it is split at t = 1/2
    and both halves are examined. Every point of the curve is then within
    ``tolerance`` of the returned polyline (whose vertices lie on the curve).

    Arc length: per accepted piece, Gravesen's estimate
    ``(2 L_chord + (n-1) L_polygon) / (n+1)`` (J. Gravesen, "Adaptive subdivision
    and the length and energy of Bezier curves", Comput. Geom. 8 (1997)); the
    chord lengths sum to a lower bound and the control polygon lengths to an
    upper bound of the true length, both returned.

    ``tolerance``: > 0, and not so small that more than MAX_FLATTEN_SEGMENTS
    segments are needed (``ValueError``). Returns a dict with
    ``"polyline"`` (m, d), ``"ts"`` (m,) the parameters of its vertices,
    ``"length"`` (float, Gravesen), ``"length_lower"``, ``"length_upper"`` and
    ``"segments"`` (m - 1). The work is estimated before the subdivision starts (from
    the second differences of the control points): a tolerance that would need more
    segments than the cap or the work budget allows is refused at once.

    Examples
    --------
    >>> out = flatten([[0, 0], [1, 1]])  # a straight segment is flat at once
    >>> out["polyline"].tolist(), out["segments"], round(out["length"], 12)
    ([[0.0, 0.0], [1.0, 1.0]], 1, 1.414213562373)
    >>> out = flatten([[0, 0], [1, 2], [2, 0]], 1e-4)
    >>> out["length_lower"] <= out["length"] <= out["length_upper"]
    True
    """
    pts, tol = points, tolerance
    n = pts.shape[0] - 1
    frac = (np.arange(n + 1, dtype=np.float64) / n)[None, :, None]

    pieces = pts[None]  # (K, n+1, d)
    lo = np.zeros(1)
    width = 1.0
    done_pieces, done_lo, done_w = [], [], []
    accepted = 0
    while pieces.shape[0]:
        chord = (1.0 - frac) * pieces[:, :1] + frac * pieces[:, -1:]
        dev = np.sqrt(((pieces - chord) ** 2).sum(axis=2)).max(axis=1)
        flat = dev <= tol
        accepted += int(flat.sum())
        if accepted + 2 * int((~flat).sum()) > MAX_FLATTEN_SEGMENTS:
            raise ValueError(
                f"tolerance: {tol} is too small for this curve (more than {MAX_FLATTEN_SEGMENTS} segments needed)"
            )
        done_pieces.append(pieces[flat])
        done_lo.append(lo[flat])
        done_w.append(np.full(int(flat.sum()), width))
        pieces, lo = pieces[~flat], lo[~flat]
        if not pieces.shape[0]:
            break
        width *= 0.5
        left, right = _split_many(pieces, 0.5)
        pieces = np.concatenate([left, right])
        lo = np.concatenate([lo, lo + width])

    segs = np.concatenate(done_pieces)
    starts = np.concatenate(done_lo)
    order = np.argsort(starts, kind="stable")
    segs, starts = segs[order], starts[order]
    polyline = np.concatenate([segs[:, 0], pts[-1:]], axis=0)
    ts = np.concatenate([starts, [1.0]])
    chord_len = np.sqrt(((segs[:, -1] - segs[:, 0]) ** 2).sum(axis=1))
    poly_len = np.sqrt((np.diff(segs, axis=1) ** 2).sum(axis=2)).sum(axis=1)
    gravesen = (2.0 * chord_len + (n - 1) * poly_len) / (n + 1)
    return {
        "polyline": polyline,
        "ts": ts,
        "length": float(gravesen.sum()),
        "length_lower": float(chord_len.sum()),
        "length_upper": float(poly_len.sum()),
        "segments": int(segs.shape[0]),
    }


@checked
@cost(_figure_work, reduce="samples")
def figure(points: Points, t: Param, samples: Samples = 128) -> BezierFigure:
    """Everything the Bezier figure draws, in one call.

    ``points``: (n+1, d) control points (d in {2, 3}, 2..MAX_CONTROL_POINTS rows);
    ``t``: the construction's parameter in [0, 1]; ``samples``: 2..MAX_SAMPLES.
    Returns a dict:

    * ``"degree"``: n;
    * ``"levels"``: the de Casteljau levels at t (see :func:`de_casteljau`);
    * ``"point"``: B(t), shape (d,); ``"tangent"``: B'(t), shape (d,);
    * ``"curve"``: (samples, d), B at ``samples`` evenly spaced t in [0, 1];
    * ``"trace"``: (samples, d), B at ``samples`` evenly spaced values in [0, t]
      (the part of the curve that B(t) has traced so far);
    * ``"basis_ts"``: (samples,), those t; ``"basis"``: (n+1, samples), the
      Bernstein basis there; ``"basis_at_t"``: (n+1,), the basis at t (the
      weights of the control points in B(t));
    * ``"bbox"``: (2, d), the tight bounding box (see :func:`bounding_box`);
    * ``"hull"``: (k, 2), the convex hull of the control points (of their x, y, the plane
      the figure draws; exact for d = 2), counter-clockwise from the smallest (x, y), no
      collinear vertices (Andrew's monotone chain; the curve lies inside it);
    * ``"left"``, ``"right"``: (n+1, d) each, the control points of the two halves of the
      split at t (see :func:`split`);
    * ``"hodograph"``: (n, d), the control points of B' (see :func:`derivative`);
      ``"hodograph_scale"``: s = 1 / max_i |n (P_(i+1) - P_i)| (1 if they are all zero), so
      the scaled hodograph lies in the unit disc (it lies in its control points' hull);
      ``"hodograph_polygon"`` (n, d), ``"hodograph_curve"`` (samples, d) and
      ``"hodograph_point"`` (d,): s times the hodograph's control points, B' at the
      ``samples`` t, and B'(t), for drawing in a panel of radius 1 around the origin.

    Examples
    --------
    >>> out = figure([[0, 0], [1, 2], [2, 0]], 0.5, samples=5)
    >>> out["degree"], out["point"].tolist(), out["tangent"].tolist()
    (2, [1.0, 1.0], [2.0, 0.0])
    >>> out["curve"].shape, out["basis"].shape, out["basis_at_t"].tolist()
    ((5, 2), (3, 5), [0.25, 0.5, 0.25])
    >>> out["hull"].tolist(), out["left"].tolist(), out["right"].tolist()
    ([[0.0, 0.0], [2.0, 0.0], [1.0, 2.0]], [[0.0, 0.0], [0.5, 1.0], [1.0, 1.0]], [[1.0, 1.0], [1.5, 1.0], [2.0, 0.0]])
    >>> out["hodograph"].tolist(), round(out["hodograph_scale"] * 20**0.5, 12), out["hodograph_point"].tolist()
    ([[2.0, 4.0], [2.0, -4.0]], 1.0, [0.4472135954999579, 0.0])
    """
    pts, tt, m = points, t, samples
    n = pts.shape[0] - 1
    levels = _levels(pts, tt)
    hodo = n * np.diff(pts, axis=0)
    ts = np.linspace(0.0, 1.0, m)
    tangent = _eval(hodo, np.array([tt]))[0]
    left, right = _split_many(pts[None], tt)
    top = float(np.max(np.linalg.norm(hodo, axis=1)))
    scale = 1.0 / top if top > 0.0 else 1.0
    return {
        "degree": int(n),
        "levels": levels,
        "point": levels[-1][0].copy(),
        "tangent": tangent,
        "curve": _eval(pts, ts),
        "trace": _eval(pts, ts * tt),
        "basis_ts": ts,
        "basis": _bernstein(n, ts),
        "basis_at_t": _bernstein(n, np.array([tt]))[:, 0],
        "bbox": _bbox(pts),
        "hull": _hull(pts[:, :2]),
        "left": left[0],
        "right": right[0],
        "hodograph": hodo,
        "hodograph_scale": scale,
        "hodograph_polygon": scale * hodo,
        "hodograph_curve": scale * _eval(hodo, ts),
        "hodograph_point": scale * tangent,
    }


# --------------------------------------------------------------------------- arc length and uniform speed

#: Gauss-Legendre nodes and weights on [0, 1] (16 points: exact for polynomials of degree <= 31).
_GL_X, _GL_W = np.polynomial.legendre.leggauss(16)
_GL_X = 0.5 * (_GL_X + 1.0)
_GL_W = 0.5 * _GL_W
#: Relative accuracy the adaptive length table aims at, and its most pieces.
_LENGTH_RTOL = 1e-13
_LENGTH_MAX_PIECES = 1 << 12
#: Safeguarded Newton steps :func:`arc_length_param` takes per value (each at least halves the bracket).
_INVERSE_STEPS = 60

#: Fractions of the arc length: a scalar or a 1-D array in [0, 1].
Fractions = Param | Annotated[ArrayLike, Shape(None), Range(0.0, 1.0), MaxSize(1 << 16)]
#: How many equally spaced marks a figure draws.
Marks = Annotated[int, Range(2, 101)]


class SpeedFigure(TypedDict):
    """What :func:`speed_figure` returns (see there)."""

    degree: int
    curve: NDArray
    length: float
    u: float
    t_of_u: float
    naive_point: NDArray
    uniform_point: NDArray
    by_t: NDArray
    by_length: NDArray
    ts_by_length: NDArray
    steps_by_t: NDArray
    steps_by_length: NDArray
    step_ratio: float
    speed_ts: NDArray
    speed: NDArray
    speed_min: float
    speed_max: float


def _speed(hodo: np.ndarray, ts: np.ndarray) -> np.ndarray:
    """|B'(t)| at ts (N,) from the hodograph's control points (n, d). No validation."""
    v = _eval(hodo, ts)
    return np.sqrt((v * v).sum(axis=1))


def _gl(hodo: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Gauss-Legendre (16 points) of |B'| over each [a_i, b_i]: (K,) -> (K,). No validation."""
    nodes = a[:, None] + (b - a)[:, None] * _GL_X[None, :]
    sp = _speed(hodo, nodes.ravel()).reshape(nodes.shape)
    return (b - a) * (sp @ _GL_W)


def _length_table(pts: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Breaks (K+1,), cumulative lengths (K+1,) over [0, 1], and the hodograph. No validation.

    Adaptive Gauss-Legendre: start from 8 equal pieces; a piece whose 16-point value differs
    from the sum over its two halves by more than ``_LENGTH_RTOL`` times the current total is
    halved, down to pieces of 2**-30 or ``_LENGTH_MAX_PIECES`` pieces. The speed is smooth
    except where it vanishes (a cusp or a zero-length end handle), where it has a kink: the
    refinement shrinks the piece that holds it.
    """
    hodo = (pts.shape[0] - 1) * np.diff(pts, axis=0)
    lo = np.linspace(0.0, 1.0, 9)[:-1]
    width = np.full(8, 0.125)
    done_lo: list[np.ndarray] = []
    done_len: list[np.ndarray] = []
    whole = _gl(hodo, lo, lo + width)
    total = float(whole.sum())
    for _ in range(30):
        mid = lo + 0.5 * width
        halves_a = _gl(hodo, lo, mid)
        halves_b = _gl(hodo, mid, lo + width)
        halves = halves_a + halves_b
        ok = np.abs(halves - whole) <= _LENGTH_RTOL * max(total, 1e-300)
        if sum(len(x) for x in done_lo) + 2 * int((~ok).sum()) > _LENGTH_MAX_PIECES:
            ok[:] = True
        done_lo += [lo[ok], mid[ok]]
        done_len += [halves_a[ok], halves_b[ok]]
        total = float(sum(x.sum() for x in done_len)) + float(halves[~ok].sum())
        if ok.all():
            break
        bad = ~ok
        lo = np.concatenate([lo[bad], mid[bad]])
        width = np.concatenate([0.5 * width[bad], 0.5 * width[bad]])
        whole = np.concatenate([halves_a[bad], halves_b[bad]])
    else:  # pieces of 2**-30 that still disagree: keep their halves' values
        done_lo.append(lo)
        done_len.append(whole)
    starts = np.concatenate(done_lo)
    order = np.argsort(starts, kind="stable")
    starts = starts[order]
    lengths = np.concatenate(done_len)[order]
    breaks = np.concatenate([starts, [1.0]])
    cum = np.concatenate([[0.0], np.cumsum(lengths)])
    return breaks, cum, hodo


def _length_at(breaks: np.ndarray, cum: np.ndarray, hodo: np.ndarray, ts: np.ndarray) -> np.ndarray:
    """Arc length from 0 to each t (N,): the table up to t's piece, then Gauss-Legendre inside it."""
    i = np.clip(np.searchsorted(breaks, ts, side="right") - 1, 0, breaks.shape[0] - 2)
    return cum[i] + _gl(hodo, breaks[i], ts)


def _inverse(breaks: np.ndarray, cum: np.ndarray, hodo: np.ndarray, s: np.ndarray) -> np.ndarray:
    """t with length(0, t) = s for lengths s (N,) in [0, L]: safeguarded Newton inside s's piece."""
    i = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, breaks.shape[0] - 2)
    a, b = breaks[i].copy(), breaks[i + 1].copy()
    piece = np.maximum(cum[i + 1] - cum[i], 1e-300)
    t = a + (b - a) * np.clip((s - cum[i]) / piece, 0.0, 1.0)  # linear guess within the piece
    tol = 32.0 * np.finfo(np.float64).eps * max(float(cum[-1]), 1e-300)
    for _ in range(_INVERSE_STEPS):
        f = cum[i] + _gl(hodo, breaks[i], t) - s
        if np.all(np.abs(f) <= tol):  # solved to rounding of the length
            break
        a = np.where(f <= 0.0, t, a)
        b = np.where(f > 0.0, t, b)
        sp = _speed(hodo, t)
        moving = sp > 0.0
        newton = t - f / np.where(moving, sp, 1.0)
        inside = moving & (newton >= a) & (newton <= b)
        t_next = np.where(inside, newton, 0.5 * (a + b))
        if np.all(np.abs(t_next - t) <= 4e-16 * np.maximum(1.0, np.abs(t))):
            t = t_next
            break
        t = t_next
    # The ends exactly: L is strictly increasing (the speed of a non-constant polynomial
    # curve vanishes at isolated t only), so L(t) = 0 at t = 0 alone and L(t) = L at t = 1 alone.
    t = np.where(s <= 0.0, 0.0, np.where(s >= cum[-1], 1.0, t))
    return np.clip(t, 0.0, 1.0)


def _length_work(points: np.ndarray, *_: Any, **__: Any) -> float:
    """Work of the length table: up to _LENGTH_MAX_PIECES x 3 x 16 speed evaluations of the hodograph."""
    m, d = points.shape
    return 3.0 * 16 * 64 * m * (3 + 2 * d) * 4


@checked
@cost(_length_work, reduce="points")
def arc_length(points: Points, t: Params01 = 1.0) -> float | NDArray:
    """Arc length of the curve from parameter 0 to ``t`` (a scalar or a 1-D array in [0, 1]).

    ``L(t) = integral_0^t |B'(u)| du``. The speed ``|B'|`` is the square root of a
    polynomial, so the integral has no closed form beyond degree 2; it is computed by
    adaptive 16-point Gauss-Legendre quadrature (pieces halved until the value agrees with
    the sum over the halves to about 1e-13 of the length; agreement with
    ``scipy.integrate.quad`` to 1e-10 relative is tested). Returns a float for a scalar
    ``t``, else an array of the same length.

    Examples
    --------
    >>> float(arc_length([[0, 0], [3, 4]]))  # a straight segment: its length
    5.0
    >>> round(float(arc_length([[0, 0], [1, 2], [2, 0]])), 12)  # a parabola arc (closed form in the tests)
    2.957885715089
    >>> arc_length([[0, 0], [3, 4]], [0.0, 0.5]).tolist()
    [0.0, 2.5]
    """
    tarr = np.asarray(t, dtype=np.float64)
    breaks, cum, hodo = _length_table(points)
    out = _length_at(breaks, cum, hodo, np.atleast_1d(tarr).ravel())
    return float(out[0]) if tarr.ndim == 0 else out


@checked
@cost(_length_work, reduce="points")
def arc_length_param(points: Points, u: Fractions) -> float | NDArray:
    """The parameter t at which a fraction ``u`` of the arc length has been travelled.

    Solves ``L(t) = u L(1)`` for each ``u`` in [0, 1] (the inverse of :func:`arc_length`,
    normalized): safeguarded Newton steps ``t <- t - (L(t) - s) / |B'(t)|`` inside the piece of
    the length table that holds ``s``, falling back to bisection where a step would leave the
    bracket (at a cusp the speed is 0). Moving ``u`` at a constant rate then moves the point
    ``B(t(u))`` along the curve at constant speed: that is arc-length reparametrization.
    A curve of length 0 (all control points equal) raises ``ValueError``.

    Examples
    --------
    >>> arc_length_param([[0, 0], [3, 4]], [0.0, 0.5, 1.0]).round(12).tolist()
    [0.0, 0.5, 1.0]
    >>> t = arc_length_param([[0, 0], [0, 0], [1, 0]], 0.25)  # x(t) = t**2: a quarter of the way at t = 1/2
    >>> round(t, 12)
    0.5
    """
    uarr = np.asarray(u, dtype=np.float64)
    breaks, cum, hodo = _length_table(points)
    if not cum[-1] > 0.0:
        raise ValueError("points: the curve has length 0 (all control points coincide)")
    out = _inverse(breaks, cum, hodo, np.atleast_1d(uarr).ravel() * cum[-1])
    return float(out[0]) if uarr.ndim == 0 else out


def _speed_figure_work(points: np.ndarray, marks: int = 11, samples: int = 128, **_: Any) -> float:
    m, d = points.shape
    return _length_work(points) + (marks + 1) * _INVERSE_STEPS * 17 * m * (3 + 2 * d) + 2 * samples * m * (3 + 2 * d)


@checked
@cost(_speed_figure_work, reduce="samples")
def speed_figure(points: Points, u: Param = 0.5, marks: Marks = 11, samples: Samples = 128) -> SpeedFigure:
    """Everything the arc-length figure draws: equal steps in t against equal steps along the curve.

    ``points``: control points (any degree); ``u``: a fraction of the arc length (the
    figure's moving point); ``marks``: how many equally spaced marks (2..101); ``samples``:
    curve and speed samples. Returns a dict:

    * ``"degree"``, ``"curve"`` (samples, d), ``"length"`` (the arc length L);
    * ``"u"``, ``"t_of_u"``: the parameter where the fraction u of L is reached, and the two
      points an animation would show at the same moment: ``"naive_point"`` = B(u) (t = u)
      and ``"uniform_point"`` = B(t(u));
    * ``"by_t"`` (marks, d): B at t = k/(marks-1); ``"by_length"`` (marks, d): B at the t that
      split L into equal parts, ``"ts_by_length"`` (marks,) those t;
    * ``"steps_by_t"``, ``"steps_by_length"`` (marks-1,): the arc length of each step, as a
      fraction of L (the second is 1/(marks-1) each, to the inverse's accuracy);
      ``"step_ratio"``: longest over shortest step in t (``inf`` is never returned: a step of
      length 0 gives ``0`` there);
    * ``"speed_ts"`` (samples,), ``"speed"`` (samples,): |B'(t)|, with ``"speed_min"`` and
      ``"speed_max"`` (the average speed over t in [0, 1] is L).

    Examples
    --------
    >>> f = speed_figure([[0, 0], [3, 4]], marks=3, samples=3)
    >>> f["length"], f["ts_by_length"].round(12).tolist(), f["step_ratio"]
    (5.0, [0.0, 0.5, 1.0], 1.0)
    """
    pts = points
    breaks, cum, hodo = _length_table(pts)
    length = float(cum[-1])
    if not length > 0.0:
        raise ValueError("points: the curve has length 0 (all control points coincide)")
    k = np.linspace(0.0, 1.0, marks)
    ts_len = _inverse(breaks, cum, hodo, k * length)
    ts_len[0], ts_len[-1] = 0.0, 1.0
    t_u = float(_inverse(breaks, cum, hodo, np.array([u * length]))[0])
    len_t = _length_at(breaks, cum, hodo, k)
    len_t[-1] = length
    steps_t = np.diff(len_t) / length
    steps_l = np.diff(_length_at(breaks, cum, hodo, ts_len)) / length
    shortest = float(steps_t.min())
    ratio = float(steps_t.max()) / shortest if shortest > 0.0 else 0.0
    ts = np.linspace(0.0, 1.0, samples)
    sp = _speed(hodo, ts)
    return {
        "degree": int(pts.shape[0] - 1),
        "curve": _eval(pts, ts),
        "length": length,
        "u": float(u),
        "t_of_u": t_u,
        "naive_point": _eval(pts, np.array([u]))[0],
        "uniform_point": _eval(pts, np.array([t_u]))[0],
        "by_t": _eval(pts, k),
        "by_length": _eval(pts, ts_len),
        "ts_by_length": ts_len,
        "steps_by_t": steps_t,
        "steps_by_length": steps_l,
        "step_ratio": ratio,
        "speed_ts": ts,
        "speed": sp,
        "speed_min": float(sp.min()),
        "speed_max": float(sp.max()),
    }


# --------------------------------------------------------------------------- inflections, cusps and loops of a cubic

#: The kinds :func:`cubic_shape` reports (Stone & DeRose 1989's arch, one and two inflections,
#: loop, cusp; and a curve on a straight line).
SHAPE_KINDS = ("arch", "inflection", "two-inflections", "loop", "cusp", "line")
#: Relative size (to the control polygon's scale) below which a quantity counts as zero:
#: a discriminant (scale**4) for a cusp, a cross product (scale**2) for a straight line.
_SHAPE_EPS = 1e-10

#: Control points of a planar cubic: (4, 2).
Cubic2 = Annotated[ArrayLike, Shape(4, 2), Range(-MAX_COORDINATE / 1e100, MAX_COORDINATE / 1e100)]


class CubicShape(TypedDict):
    """What :func:`cubic_shape` returns (see there)."""

    kind: str
    inflections: NDArray
    cusp: float | None
    loop: NDArray
    canonical: NDArray | None


class ShapeFigure(TypedDict):
    """What :func:`shape_figure` returns (see there)."""

    kind: str
    curve: NDArray
    inflections: NDArray
    inflection_points: NDArray
    cusp: float | None
    cusp_point: NDArray | None
    loop: NDArray
    loop_point: NDArray | None
    canonical: NDArray | None
    bbox: NDArray
    hull_box: NDArray
    bbox_area: float
    hull_box_area: float


def _cross(u: np.ndarray, v: np.ndarray) -> float:
    return float(u[0] * v[1] - u[1] * v[0])


def _shape(pts: np.ndarray) -> CubicShape:
    """Classify validated planar cubic control points (4, 2). See :func:`cubic_shape`."""
    p0, p1, p2, p3 = pts
    # Power basis B(t) = a t^3 + b t^2 + c t + p0.
    a = -p0 + 3 * p1 - 3 * p2 + p3
    b = 3 * p0 - 6 * p1 + 3 * p2
    c = 3 * (p1 - p0)
    scale = float(np.abs(pts - p0).max())
    if scale == 0.0:
        return {"kind": "line", "inflections": np.empty(0), "cusp": None, "loop": np.empty(0), "canonical": None}
    ab, ac, bc = _cross(a, b), _cross(a, c), _cross(b, c)
    s2 = scale * scale
    canonical = None
    m = np.column_stack([p1 - p0, p2 - p1])  # canonical frame: P0 -> (0,0), P1 -> (0,1), P2 -> (1,1)
    if abs(np.linalg.det(m)) > _SHAPE_EPS * s2:
        canonical = np.linalg.solve(np.column_stack([p2 - p1, p1 - p0]), p3 - p0)
    if _collinear(pts, scale):
        return {"kind": "line", "inflections": np.empty(0), "cusp": None, "loop": np.empty(0), "canonical": canonical}
    # Inflections: B' x B'' = 0, i.e. 3 (a x b) t^2 + 3 (a x c) t + (b x c) = 0.
    qa, qb, qc = 3.0 * ab, 3.0 * ac, bc
    disc = qb * qb - 4.0 * qa * qc
    roots: list[float] = []
    cusp = None
    if abs(qa) > _SHAPE_EPS * s2:
        if abs(disc) <= _SHAPE_EPS * s2 * s2:  # a double root: the speed vanishes there (a cusp)
            t0 = -qb / (2.0 * qa)
            if 0.0 <= t0 <= 1.0:
                cusp = float(t0)
        elif disc > 0.0:
            r = math.sqrt(disc)
            q = -0.5 * (qb + math.copysign(r, qb))  # stable pair of roots
            roots = sorted([q / qa, qc / q] if q != 0.0 else [0.0, -qb / qa])
    elif abs(qb) > _SHAPE_EPS * s2:
        roots = [-qc / qb]
    infl = np.array([r for r in roots if 0.0 < r < 1.0])
    # Double point: B(s) = B(t), s != t. With sigma = s + t and pi = s t, (B(s) - B(t)) / (s - t)
    # = a (sigma^2 - pi) + b sigma + c = 0; crossing with a gives sigma, the a-component pi.
    loop = np.empty(0)
    if abs(ab) > _SHAPE_EPS * s2 and cusp is None:
        sigma = -ac / ab
        pi = float(np.dot(a * sigma * sigma + b * sigma + c, a) / np.dot(a, a))
        d = sigma * sigma - 4.0 * pi
        if d > 0.0:
            r = math.sqrt(d)
            s_, t_ = 0.5 * (sigma - r), 0.5 * (sigma + r)
            if 0.0 <= s_ and t_ <= 1.0:
                loop = np.array([s_, t_])
    if loop.size:
        kind = "loop"
    elif cusp is not None:
        kind = "cusp"
    else:
        kind = ("arch", "inflection", "two-inflections")[infl.size]
    return {"kind": kind, "inflections": infl, "cusp": cusp, "loop": loop, "canonical": canonical}


def _collinear(pts: np.ndarray, scale: float) -> bool:
    """All control points on one line (to _SHAPE_EPS of the scale)."""
    d = pts - pts[0]
    far = d[np.argmax((d * d).sum(axis=1))]
    far = far / math.hypot(*far)
    return bool(np.abs(d[:, 0] * far[1] - d[:, 1] * far[0]).max() <= _SHAPE_EPS * scale)


@checked
def cubic_shape(points: Cubic2) -> CubicShape:
    """Inflections, cusp and loop of a planar cubic on t in [0, 1], and its Stone-DeRose kind.

    With the power form ``B(t) = a t^3 + b t^2 + c t + P0`` (``a = -P0 + 3P1 - 3P2 + P3``,
    ``b = 3P0 - 6P1 + 3P2``, ``c = 3(P1 - P0)``) and ``u x v`` the 2D cross product:

    * inflections are the roots in (0, 1) of ``B'(t) x B''(t) / 2 = -(3 (a x b) t^2 + 3 (a x c) t + b x c)``;
    * a cusp is a double root of that quadratic (the speed vanishes there) in [0, 1];
    * a loop is a double point ``B(s) = B(t)``, ``0 <= s < t <= 1``: dividing ``B(s) - B(t)`` by
      ``s - t`` gives ``a (sigma^2 - pi) + b sigma + c = 0`` for ``sigma = s + t``, ``pi = s t``;
      so ``sigma = -(a x c) / (a x b)`` and s, t are the roots of ``z^2 - sigma z + pi``.

    ``kind`` is ``"loop"``, ``"cusp"``, ``"two-inflections"``, ``"inflection"``, ``"arch"`` or
    ``"line"`` (all points on a line). These are the regions of M. C. Stone and T. D. DeRose,
    "A geometric characterization of parametric cubic curves", ACM TOG 8(3), 1989: the affine map
    taking P0, P1, P2 to (0, 0), (0, 1), (1, 1) takes P3 to ``canonical`` (None when P0, P1,
    P2 are collinear), whose region decides the kind; the tests compare with their boundaries.
    ``inflections`` (k,), ``loop`` (0 or 2,) hold parameters; ``cusp`` a parameter or None.

    Examples
    --------
    >>> cubic_shape([[0, 0], [0, 1], [1, 1], [1, 0]])["kind"]  # canonical (1, 0): an arch
    'arch'
    >>> s = cubic_shape([[0, 0], [2, 1], [-1, 1], [1, 0]])  # handles crossed far enough: a loop
    >>> s["kind"], s["loop"].round(6).tolist(), s["canonical"].round(6).tolist()
    ('loop', [0.112702, 0.887298], [-0.333333, 0.0])
    >>> cubic_shape([[0, 0], [1, 1], [0, 1], [1, 0]])["kind"]  # canonical (-1, 0): on the cusp curve
    'cusp'
    >>> round(cubic_shape([[0, 0], [1, 1], [0, 1], [1, 0]])["cusp"], 12)
    0.5
    """
    return _shape(points)


@checked
def shape_figure(points: Cubic2, samples: Samples = 160) -> ShapeFigure:
    """Everything the curve-shape figure draws: :func:`cubic_shape` with the points it names,
    the tight bounding box (:func:`bounding_box`) and the control points' box.

    Returns the fields of :func:`cubic_shape` and ``"curve"`` (samples, 2), ``"inflection_points"``
    (k, 2), ``"cusp_point"`` and ``"loop_point"`` ((2,) or None), ``"bbox"`` and ``"hull_box"``
    ((2, 2): min row, max row), and their areas ``"bbox_area"``, ``"hull_box_area"``.

    Examples
    --------
    >>> f = shape_figure([[0, 0], [2, 1], [-1, 1], [1, 0]], samples=5)
    >>> f["kind"], f["loop_point"].round(6).tolist(), f["bbox_area"], f["hull_box_area"]
    ('loop', [0.5, 0.3], 0.75, 3.0)
    """
    pts = points
    s = _shape(pts)
    box = _bbox(pts)
    hull = np.stack([pts.min(axis=0), pts.max(axis=0)])
    ev = lambda ts: _eval(pts, np.asarray(ts, dtype=np.float64))  # noqa: E731
    return {
        **s,
        "curve": ev(np.linspace(0.0, 1.0, samples)),
        "inflection_points": ev(s["inflections"]).reshape(-1, 2),
        "cusp_point": None if s["cusp"] is None else ev([s["cusp"]])[0],
        "loop_point": ev(s["loop"][:1])[0] if s["loop"].size else None,
        "bbox": box,
        "hull_box": hull,
        "bbox_area": float(np.prod(box[1] - box[0])),
        "hull_box_area": float(np.prod(hull[1] - hull[0])),
    }


# --------------------------------------------------------------------------- rational Bezier curves

#: Weights of a rational curve: one positive number per control point.
Weights = Annotated[ArrayLike, Shape((2, MAX_CONTROL_POINTS)), Range(0.0, 1e150, lo_open=True)]


def _rational_work(points: np.ndarray, weights: np.ndarray, ts: Any, **_: Any) -> float:
    return float(points.shape[0]) * _size(ts) * (3 + 2 * (points.shape[1] + 1)) + float(_size(ts)) * points.shape[1]


@checked
@cost(_rational_work, reduce="ts")
def rational_evaluate(points: Points, weights: Weights, ts: Params01) -> NDArray:
    """Evaluate the rational Bezier curve with control points ``points`` and positive ``weights``.

    ``R(t) = sum_i w_i b_{i,n}(t) P_i / sum_i w_i b_{i,n}(t)`` (Farin, sec. 13.1): the
    polynomial curve of the homogeneous points ``(w_i P_i, w_i)`` in one dimension more,
    divided by its last coordinate. Equal weights give the polynomial curve back; a
    quadratic with weights ``(1, w, 1)`` is an ellipse arc for ``w < 1``, a parabola for
    ``w = 1`` and a hyperbola for ``w > 1`` (Farin, sec. 12.6), e.g. the quarter circle
    ``(1, 0), (1, 1), (0, 1)`` with ``w = sqrt(2)/2``. ``weights``: (n+1,), all > 0 (so
    the denominator never vanishes on [0, 1]). ``ts``: scalar or 1-D in [0, 1]; returns
    (d,) or (len(ts), d).

    Examples
    --------
    >>> r = rational_evaluate([[1, 0], [1, 1], [0, 1]], [1, 2 ** -0.5, 1], [0.0, 0.5, 1.0])
    >>> np.round(np.hypot(r[:, 0], r[:, 1]), 15).tolist()  # on the unit circle
    [1.0, 1.0, 1.0]
    """
    if weights.shape[0] != points.shape[0]:
        raise ValueError(f"weights: expected {points.shape[0]} weights (one per control point), got {weights.shape[0]}")
    tarr = np.asarray(ts, dtype=np.float64)
    homog = np.concatenate([points * weights[:, None], weights[:, None]], axis=1)
    h = _eval(homog, np.atleast_1d(tarr).ravel())
    out = h[:, :-1] / h[:, -1:]
    return out[0] if tarr.ndim == 0 else out


# --------------------------------------------------------------------------- joining two cubics: C0, G1, C1

#: Relative size below which a handle counts as zero-length, and the sine of the angle below
#: which two tangents count as parallel (the figure's points are rounded to 1e-3).
_JOIN_EPS = 1e-9

#: Seven points: P0, P1, P2, the shared point S = P3 = Q0, then Q1, Q2, Q3.
JoinPoints = Annotated[ArrayLike, Shape(7, 2), Range(-1e6, 1e6)]
#: The parameter intervals of the two pieces (lengths of their time spans), > 0.
Intervals = Annotated[ArrayLike, Shape(2), Range(1e-3, 1e3)]


class JoinFigure(TypedDict):
    """What :func:`join_figure` returns (see there)."""

    first: NDArray
    second: NDArray
    tangent_in: NDArray
    tangent_out: NDArray
    speed_ratio: float
    angle_deg: float
    c0: bool
    g1: bool
    c1: bool
    zero_handle: bool
    u: NDArray
    u_fraction: NDArray
    speed: NDArray
    direction_deg: NDArray
    speed_range: NDArray
    direction_range: NDArray
    joint: float


def _directions(v: np.ndarray, tiny: float) -> np.ndarray:
    """Direction angles in degrees of velocities v (N, 2) along a path, unwrapped so that they
    change continuously (numpy.unwrap); where |v| <= tiny the direction is undefined and the
    nearest earlier defined sample's angle is kept (the first ones take the first defined one;
    all zero -> 0). No validation."""
    ok = np.hypot(v[:, 0], v[:, 1]) > tiny
    if not ok.any():
        return np.zeros(len(v))
    idx = np.where(ok, np.arange(len(v)), -1)
    idx = np.maximum.accumulate(idx)
    idx[idx < 0] = int(np.argmax(ok))
    ang = np.arctan2(v[:, 1], v[:, 0])[idx]
    return np.degrees(np.unwrap(ang))


@checked
def join_figure(points: JoinPoints, intervals: Intervals = (1.0, 1.0), samples: Samples = 96) -> JoinFigure:
    """Two cubics joined at a shared point, and which continuity holds there.

    ``points``: P0, P1, P2, S, Q1, Q2, Q3: the first cubic is (P0, P1, P2, S), the second
    (S, Q1, Q2, Q3), so C0 (position) holds by construction. With parameter intervals
    ``h0, h1`` (the time each piece takes; a piece on [0, 1] stretched to length h has
    velocity B'(t)/h), the velocity arriving at S is ``3 (S - P2) / h0`` and the one leaving
    it ``3 (Q1 - S) / h1`` (Farin, sec. 7.1):

    * G1 (a common tangent direction): both velocities non-zero and pointing the same way;
    * C1 (equal velocities): the two vectors equal, which needs the handle lengths in the
      ratio of the intervals, ``|Q1 - S| / |S - P2| = h1 / h0``;
    * a zero-length handle (P2 = S or Q1 = S) leaves no tangent direction at the join:
      ``zero_handle`` is true and G1 (hence C1 in the geometric sense) does not hold.

    Returns the two sampled curves ``"first"``, ``"second"`` (samples, 2), the velocities
    ``"tangent_in"``, ``"tangent_out"``, ``"speed_ratio"`` = |out| / |in| (0 when |in| = 0),
    ``"angle_deg"`` between them (0 when one is zero), and the flags. For the linked plots,
    the velocity across the join over the global parameter u in [0, h0 + h1] (the first piece
    on [0, h0], the second on [h0, h0 + h1]; ``"joint"`` = h0):

    * ``"u"`` (2 samples,): ``h0 t`` then ``h0 + h1 t`` at ``samples`` evenly spaced t, so u =
      h0 appears twice (the end of the first piece, then the start of the second): a jump at
      the join is drawn as a vertical step; ``"u_fraction"`` = u / (h0 + h1), the same in [0, 1];
    * ``"speed"`` (2 samples,): |B'(t)| / h0, then |C'(t)| / h1;
    * ``"direction_deg"`` (2 samples,): the velocity's angle atan2(vy, vx) in degrees, unwrapped
      along the whole path (so a G1 join shows no step; a corner shows a step by the signed
      turn, of magnitude ``angle_deg``); where the velocity is zero (a zero-length handle,
      a cusp) the angle of the sample before is kept;
    * ``"speed_range"`` = [0, 1.1 max speed] (1 if all zero) and ``"direction_range"`` = [min
      - 10, max + 10] degrees: y ranges for the two plots.

    Examples
    --------
    >>> f = join_figure([[0, 0], [0.2, 0.4], [0.35, 0.6], [0.5, 0.6], [0.8, 0.6], [0.9, 0.3], [1, 0]], samples=4)
    >>> f["g1"], f["c1"], round(f["speed_ratio"], 12)
    (True, False, 2.0)
    >>> join_figure([[0, 0], [0.2, 0.4], [0.35, 0.6], [0.5, 0.6], [0.8, 0.6], [0.9, 0.3], [1, 0]], [1, 2])["c1"]
    True
    >>> f["u"].tolist(), f["speed"][3:5].round(12).tolist(), f["direction_deg"][3:5].round(12).tolist()
    ([0.0, 0.3333333333333333, 0.6666666666666666, 1.0, 1.0, 1.3333333333333333, 1.6666666666666665, 2.0], [0.45, 0.9], [0.0, 0.0])
    """
    pts = points
    h0, h1 = float(intervals[0]), float(intervals[1])
    p2, s, q1 = pts[2], pts[3], pts[4]
    v_in = 3.0 * (s - p2) / h0
    v_out = 3.0 * (q1 - s) / h1
    scale = max(float(np.abs(pts - s).max()), 1e-300)
    n_in, n_out = math.hypot(*(s - p2)), math.hypot(*(q1 - s))
    zero = n_in <= _JOIN_EPS * scale or n_out <= _JOIN_EPS * scale
    if zero:
        g1, angle = False, 0.0
    else:
        cross = float(v_in[0] * v_out[1] - v_in[1] * v_out[0])
        dot = float(v_in @ v_out)
        angle = math.degrees(math.atan2(abs(cross), dot))
        g1 = dot > 0.0 and abs(cross) <= _JOIN_EPS * math.hypot(*v_in) * math.hypot(*v_out)
    sp_in, sp_out = math.hypot(*v_in), math.hypot(*v_out)
    c1 = g1 and abs(sp_out - sp_in) <= _JOIN_EPS * max(sp_in, sp_out)
    ts = np.linspace(0.0, 1.0, samples)
    vel = np.concatenate([_eval(3.0 * np.diff(pts[:4], axis=0), ts) / h0, _eval(3.0 * np.diff(pts[3:], axis=0), ts) / h1])
    speed = np.hypot(vel[:, 0], vel[:, 1])
    direction = _directions(vel, _JOIN_EPS * float(speed.max()))
    top = float(speed.max())
    return {
        "first": _eval(pts[:4], ts),
        "second": _eval(pts[3:], ts),
        "tangent_in": v_in,
        "tangent_out": v_out,
        "speed_ratio": sp_out / sp_in if sp_in > 0.0 else 0.0,
        "angle_deg": angle,
        "c0": True,
        "g1": bool(g1),
        "c1": bool(c1),
        "zero_handle": bool(zero),
        "u": np.concatenate([h0 * ts, h0 + h1 * ts]),
        "u_fraction": np.concatenate([h0 * ts, h0 + h1 * ts]) / (h0 + h1),
        "speed": speed,
        "direction_deg": direction,
        "speed_range": np.array([0.0, 1.1 * top if top > 0.0 else 1.0]),
        "direction_range": np.array([float(direction.min()) - 10.0, float(direction.max()) + 10.0]),
        "joint": h0,
    }


# --------------------------------------------------------------------------- the cubic quarter circle

#: kappa = 4 (sqrt 2 - 1) / 3: the cubic (1, 0), (1, kappa), (kappa, 1), (0, 1) passes through the
#: circle's point at 45 degrees at t = 1/2 (B(1/2) = ((4 + 3 kappa) / 8)(1, 1) = (1/sqrt 2)(1, 1)).
KAPPA_MIDPOINT = 4.0 * (math.sqrt(2.0) - 1.0) / 3.0
#: The kappa whose largest radial error |r(t) - 1| is smallest (the error equioscillates: +e, -e,
#: +e); tests/engine/test_bezier_shape_length.py recomputes it by minimizing that error.
KAPPA_MINIMAX = 0.5519150244935106

#: A circle-figure kappa.
Kappa = Annotated[float, Range(0.5, 0.6)]


class CircleFigure(TypedDict):
    """What :func:`circle_figure` returns (see there)."""

    points: NDArray
    curve: NDArray
    arc: NDArray
    ts: NDArray
    error: NDArray
    max_error: float
    min_error: float
    max_abs_error: float
    error_at_half: float
    error_range: NDArray
    error_e4: NDArray
    range_e4: NDArray
    extremes_e4: NDArray
    kappa_midpoint: float
    kappa_minimax: float


def _radius_extremes(pts: np.ndarray) -> tuple[float, float]:
    """Largest and smallest r(t) - 1 over [0, 1] for a planar cubic: |B(t)|^2 is a polynomial
    of degree 6, so its extremes lie at t = 0, 1 and the real roots in [0, 1] of its degree-5
    derivative (numpy.roots). No validation."""
    # Power-basis coefficients of x(t), y(t) (highest first): B = sum_k M_k t^k.
    m = np.array([[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 3, 0, 0], [1, 0, 0, 0]], dtype=float)
    cx, cy = m @ pts[:, 0], m @ pts[:, 1]
    r2 = np.polyadd(np.polymul(cx, cx), np.polymul(cy, cy))
    roots = np.roots(np.polyder(r2))
    real = roots[np.abs(roots.imag) <= 1e-9].real
    cand = np.concatenate([[0.0, 1.0], real[(real >= 0.0) & (real <= 1.0)]])
    err = np.sqrt(np.polyval(r2, cand)) - 1.0
    return float(err.max()), float(err.min())


@checked
def circle_figure(kappa: Kappa = KAPPA_MIDPOINT, samples: Samples = 129) -> CircleFigure:
    """The cubic approximation of the unit quarter circle and its radial error.

    ``kappa`` in [0.5, 0.6]: the handle length of the cubic (1, 0), (1, kappa), (kappa, 1), (0, 1)
    (tangent to the circle at both ends); ``samples``: 2..MAX_SAMPLES. Returns:

    * ``"points"`` (4, 2); ``"curve"`` (samples, 2): B at evenly spaced t; ``"arc"`` (samples, 2):
      the exact arc (cos, sin) at evenly spaced angles in [0, 90 deg];
    * ``"ts"`` (samples,) and ``"error"`` (samples,): r(t) - 1 = |B(t)| - 1 there;
    * ``"max_error"``, ``"min_error"``: the exact extremes of r(t) - 1 over [0, 1] (from the roots
      of d|B|^2/dt, a degree-5 polynomial), ``"max_abs_error"`` the larger magnitude, and
      ``"error_at_half"`` = r(1/2) - 1;
    * ``"error_range"``: [-m, m] with m = 1.15 max(max_abs_error, 1e-5), a y range for the plot;
    * the same in units of 1e-4 (the figure's display unit): ``"error_e4"`` (samples,),
      ``"range_e4"`` (2,) and ``"extremes_e4"`` = [max_abs_error, max_error, min_error,
      error_at_half] x 1e4;
    * ``"kappa_midpoint"`` = 4 (sqrt 2 - 1) / 3 (the midpoint on the circle, max error 2.7e-4,
      all outward) and ``"kappa_minimax"`` ~ 0.551915 (the smallest max error, +-1.96e-4).

    Examples
    --------
    >>> f = circle_figure(samples=3)
    >>> round(f["kappa_midpoint"], 9), abs(f["error_at_half"]) < 1e-15, f"{f['max_error']:.4e}"
    (0.55228475, True, '2.7253e-04')
    >>> f = circle_figure(KAPPA_MINIMAX, samples=3)
    >>> f"{f['max_error']:.4e}", f"{f['min_error']:.4e}"
    ('1.9608e-04', '-1.9608e-04')
    """
    k, m = kappa, samples
    pts = np.array([[1.0, 0.0], [1.0, k], [k, 1.0], [0.0, 1.0]])
    ts = np.linspace(0.0, 1.0, m)
    curve = _eval(pts, ts)
    ang = ts * (0.5 * math.pi)
    hi, lo = _radius_extremes(pts)
    top = max(abs(hi), abs(lo))
    half = float(np.hypot(*_eval(pts, np.array([0.5]))[0])) - 1.0
    bound = 1.15 * max(top, 1e-5)
    return {
        "points": pts,
        "curve": curve,
        "arc": np.stack([np.cos(ang), np.sin(ang)], axis=1),
        "ts": ts,
        "error": np.hypot(curve[:, 0], curve[:, 1]) - 1.0,
        "max_error": hi,
        "min_error": lo,
        "max_abs_error": top,
        "error_at_half": half,
        "error_range": np.array([-bound, bound]),
        "error_e4": 1e4 * (np.hypot(curve[:, 0], curve[:, 1]) - 1.0),
        "range_e4": np.array([-1e4 * bound, 1e4 * bound]),
        "extremes_e4": 1e4 * np.array([top, hi, lo, half]),
        "kappa_midpoint": KAPPA_MIDPOINT,
        "kappa_minimax": KAPPA_MINIMAX,
    }
