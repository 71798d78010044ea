"""Tests of casteljau.curves.bezier: known answers, properties, bad input, and oracles (bezier PyPI, sympy).

Sources of the known answers: the Bernstein form B(t) = sum_i C(n,i) (1-t)^(n-i) t^i P_i
(Farin, *Curves and Surfaces for CAGD*, 5th ed., sec. 5.1) evaluated by hand at
the stated t; each table row shows its arithmetic.
"""

from __future__ import annotations

import itertools
import math
import re

import numpy as np
import pytest
from casteljau.curves import bezier
from casteljau.registry import call_json
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

EPS = np.finfo(np.float64).eps

# --------------------------------------------------------------------------- strategies

coord = st.floats(-10.0, 10.0, allow_nan=False, allow_infinity=False, width=64)


@st.composite
def curves(draw, min_points=2, max_points=8):
    n1 = draw(st.integers(min_points, max_points))
    d = draw(st.sampled_from([2, 3]))
    return draw(hnp.arrays(np.float64, (n1, d), elements=coord))


unit = st.floats(0.0, 1.0, allow_nan=False, width=64)


def scale(p):
    """A magnitude for absolute tolerances: max |coordinate|, at least 1."""
    return max(1.0, float(np.abs(p).max()))


# --------------------------------------------------------------------------- known answers

S = [[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0]]  # an arch-shaped cubic


def test_cubic_midpoint_formula():
    # b_{i,3}(1/2) = C(3,i)/8, so B(1/2) = (P0 + 3 P1 + 3 P2 + P3) / 8.
    p = np.array([[1.0, -2.0], [4.0, 0.5], [-3.0, 7.0], [2.0, 2.0]])
    want = (p[0] + 3 * p[1] + 3 * p[2] + p[3]) / 8
    np.testing.assert_allclose(bezier.evaluate(p, 0.5), want, rtol=0, atol=4 * EPS * 8)


@pytest.mark.parametrize(
    ("n", "t", "want"),
    [
        (1, 0.25, [3 / 4, 1 / 4]),  # (1-t), t
        (2, 0.25, [9 / 16, 6 / 16, 1 / 16]),  # (3/4)^2, 2(3/4)(1/4), (1/4)^2
        (3, 0.5, [1 / 8, 3 / 8, 3 / 8, 1 / 8]),  # C(3,i)/8
        (4, 1 / 3, [16 / 81, 32 / 81, 24 / 81, 8 / 81, 1 / 81]),  # C(4,i) 2^(4-i) / 3^4
        (3, 0.0, [1, 0, 0, 0]),  # only b_0 is non-zero at t = 0 (0^0 = 1)
        (3, 1.0, [0, 0, 0, 1]),  # only b_n at t = 1
        (0, 0.7, [1.0]),  # degree 0: the constant 1
    ],
)
def test_bernstein_known_values(n, t, want):
    np.testing.assert_allclose(bezier.bernstein(n, t), want, rtol=0, atol=8 * EPS)
    np.testing.assert_allclose(bezier.bernstein(n, [t, t])[:, 1], want, rtol=0, atol=8 * EPS)


def test_quadratic_known_point_and_bbox():
    # B(t) = (1-t)^2 (0,0) + 2t(1-t) (1,2) + t^2 (2,0): x = 2t, y = 4t(1-t); max y = 1 at t = 1/2.
    p = [[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]
    np.testing.assert_allclose(bezier.evaluate(p, 0.5), [1.0, 1.0], atol=4 * EPS)
    np.testing.assert_allclose(bezier.evaluate(p, 0.25), [0.5, 0.75], atol=4 * EPS)
    # the tight box has y max 1, the control points' box would say 2
    np.testing.assert_allclose(bezier.bounding_box(p), [[0.0, 0.0], [2.0, 1.0]], atol=8 * EPS)


def test_de_casteljau_levels_known_answer():
    # Each level is the midpoint of consecutive points of the previous one at t = 1/2.
    levels = bezier.de_casteljau(S, 0.5)
    want = [
        S,
        [[0.0, 0.5], [0.5, 1.0], [1.0, 0.5]],
        [[0.25, 0.75], [0.75, 0.75]],
        [[0.5, 0.75]],
    ]
    assert len(levels) == 4
    for got, exp in zip(levels, want):
        np.testing.assert_allclose(got, exp, atol=4 * EPS)


def test_arch_bbox_known_answer():
    # x(t) = 3t^2 - 2t^3 is monotone on [0,1]; y(t) = 3t(1-t) peaks at 3/4 for t = 1/2.
    np.testing.assert_allclose(bezier.bounding_box(S), [[0.0, 0.0], [1.0, 0.75]], atol=8 * EPS)


def test_split_known_answer():
    # split at 1/2: left = outer-left edge of the triangle above, right = outer-right edge.
    left, right = bezier.split(S, 0.5)
    np.testing.assert_allclose(left, [[0, 0], [0, 0.5], [0.25, 0.75], [0.5, 0.75]], atol=4 * EPS)
    np.testing.assert_allclose(right, [[0.5, 0.75], [0.75, 0.75], [1, 0.5], [1, 0]], atol=4 * EPS)


def test_derivative_and_elevate_known_answer():
    # hodograph: 3 (P_{i+1} - P_i); elevation of a cubic: Q_i = i/4 P_{i-1} + (1 - i/4) P_i.
    np.testing.assert_allclose(bezier.derivative(S), [[0, 3], [3, 0], [0, -3]])
    np.testing.assert_allclose(bezier.elevate(S), [[0, 0], [0, 0.75], [0.5, 1], [1, 0.75], [1, 0]], atol=4 * EPS)
    # degree 1: the constant velocity
    np.testing.assert_allclose(bezier.derivative([[1, 2, 3], [4, 6, 8]]), [[3, 4, 5]])


def test_straight_line_length_is_exact():
    # collinear, evenly spaced control points: the curve is the segment, length |P3 - P0| = 5
    p = [[0.0, 0.0], [1.0, 4 / 3], [2.0, 8 / 3], [3.0, 4.0]]
    out = bezier.flatten(p, 1e-6)
    assert out["segments"] == 1
    assert out["length"] == pytest.approx(5.0, abs=1e-12)


def test_flatten_length_matches_quadrature():
    # reference: composite 20-point Gauss-Legendre quadrature of |B'(t)| on 64 panels (numpy only)
    p = np.array([[0.0, 0.0], [2.0, 3.0], [4.0, -2.0], [5.0, 1.0], [3.0, 4.0]])
    x, w = np.polynomial.legendre.leggauss(20)
    edges = np.linspace(0, 1, 65)
    a, b = edges[:-1, None], edges[1:, None]
    tq = (0.5 * (b - a) * x + 0.5 * (a + b)).ravel()
    wq = (0.5 * (b - a) * w).ravel()
    speed = np.linalg.norm(bezier.evaluate(bezier.derivative(p), tq), axis=1)
    ref = float(speed @ wq)
    out = bezier.flatten(p, 1e-4)
    assert out["length_lower"] <= ref <= out["length_upper"]
    assert abs(out["length"] - ref) <= out["length_upper"] - out["length_lower"]
    assert abs(out["length"] - ref) < 1e-6 * ref


# --------------------------------------------------------------------------- properties


@given(curves())
def test_endpoint_interpolation(p):
    np.testing.assert_array_equal(bezier.evaluate(p, [0.0, 1.0]), p[[0, -1]])


@given(curves(), unit)
def test_de_casteljau_levels_are_nested_lerps(p, t):
    levels = bezier.de_casteljau(p, t)
    n = len(p) - 1
    assert len(levels) == n + 1
    np.testing.assert_array_equal(levels[0], p)
    for k in range(1, n + 1):
        assert levels[k].shape == (n + 1 - k, p.shape[1])
        np.testing.assert_allclose(levels[k], (1 - t) * levels[k - 1][:-1] + t * levels[k - 1][1:], atol=0, rtol=0)
    # evaluate() uses the Bernstein form; both are convex combinations, equal to rounding
    np.testing.assert_allclose(levels[n][0], bezier.evaluate(p, t), rtol=0, atol=64 * n * EPS * scale(p))


@given(curves(), hnp.arrays(np.float64, st.integers(1, 20), elements=unit))
def test_evaluate_equals_bernstein_form(p, ts):
    n = len(p) - 1
    want = bezier.bernstein(n, ts).T @ p
    np.testing.assert_allclose(bezier.evaluate(p, ts), want, rtol=0, atol=64 * n * EPS * scale(p))


@given(st.integers(0, bezier.MAX_CONTROL_POINTS - 1), hnp.arrays(np.float64, st.integers(1, 30), elements=unit))
def test_bernstein_partition_of_unity_and_nonnegative(n, ts):
    b = bezier.bernstein(n, ts)
    assert b.shape == (n + 1, len(ts))
    assert np.all(b >= 0.0)
    np.testing.assert_allclose(b.sum(axis=0), 1.0, rtol=0, atol=4 * (n + 1) * EPS)


@given(curves(), st.floats(0.01, 0.99), hnp.arrays(np.float64, 9, elements=unit))
def test_split_reproduces_both_halves(p, t, s):
    left, right = bezier.split(p, t)
    atol = 64 * len(p) * EPS * scale(p)
    np.testing.assert_allclose(bezier.evaluate(left, s), bezier.evaluate(p, s * t), rtol=0, atol=atol)
    np.testing.assert_allclose(bezier.evaluate(right, s), bezier.evaluate(p, t + s * (1 - t)), rtol=0, atol=atol)
    np.testing.assert_array_equal(left[-1], right[0])


@given(curves(min_points=3), st.floats(0.01, 0.99))
def test_hodograph_equals_central_difference(p, t):
    n = len(p) - 1
    h = 1e-5
    fd = (bezier.evaluate(p, t + h) - bezier.evaluate(p, t - h)) / (2 * h)
    exact = bezier.evaluate(bezier.derivative(p), t)
    # Taylor remainder h^2/6 max|B'''| with |B'''| <= n(n-1)(n-2) max|third differences| <= 8 n^3 max|P|,
    # plus rounding: each evaluation is off by at most ~n eps max|P|, divided by 2h, twice over.
    m3 = 8 * n**3 * scale(p)
    tol = h**2 / 6 * m3 + 4 * n * EPS * scale(p) / h
    np.testing.assert_allclose(fd, exact, rtol=0, atol=tol)


@given(curves(max_points=12), hnp.arrays(np.float64, 15, elements=unit))
def test_elevation_preserves_the_curve(p, ts):
    q = bezier.elevate(p)
    assert q.shape == (len(p) + 1, p.shape[1])
    np.testing.assert_allclose(
        bezier.evaluate(q, ts), bezier.evaluate(p, ts), rtol=0, atol=128 * len(p) * EPS * scale(p)
    )


@settings(max_examples=40)
@given(curves())
def test_bounding_box_contains_samples_and_is_tight(p):
    box = bezier.bounding_box(p)
    m = 2001
    samples = bezier.evaluate(p, np.linspace(0, 1, m))
    slack = 64 * len(p) * EPS * scale(p)
    assert np.all(samples >= box[0] - slack) and np.all(samples <= box[1] + slack)
    # Tight: the true extreme lies within h/2 of a sample, where B' = 0, so a sample is within
    # max|B''| (h/2)^2 / 2 of it, and |B''| <= n(n-1) max|second differences| <= 4 n^2 max|P|.
    n = len(p) - 1
    h = 1 / (m - 1)
    gap = 4 * n**2 * scale(p) * (h / 2) ** 2 / 2 + slack
    np.testing.assert_allclose(box[0], samples.min(axis=0), rtol=0, atol=gap)
    np.testing.assert_allclose(box[1], samples.max(axis=0), rtol=0, atol=gap)
    # and never looser than the control points' box
    assert np.all(box[0] >= p.min(axis=0) - slack) and np.all(box[1] <= p.max(axis=0) + slack)


@st.composite
def integer_curves(draw):
    """Small integer control points: repeated points, symmetric shapes, derivatives with exact zeros."""
    n1 = draw(st.integers(2, 7))
    d = draw(st.sampled_from([2, 3]))
    return draw(hnp.arrays(np.float64, (n1, d), elements=st.integers(-3, 3).map(float)))


@settings(max_examples=60)
@given(integer_curves())
def test_bounding_box_degenerate_curves(p):
    box = bezier.bounding_box(p)
    m = 4001
    samples = bezier.evaluate(p, np.linspace(0, 1, m))
    n = len(p) - 1
    slack = 64 * len(p) * EPS * scale(p)
    gap = 4 * n**2 * scale(p) * (0.5 / (m - 1)) ** 2 / 2 + slack
    assert np.all(samples >= box[0] - slack) and np.all(samples <= box[1] + slack)
    np.testing.assert_allclose(box, [samples.min(axis=0), samples.max(axis=0)], rtol=0, atol=gap)


def test_symmetric_cubic_bbox_extreme_on_a_split_point():
    # y'(t) = 0 exactly at t = 1/2, the first subdivision point: the root must still be found
    np.testing.assert_allclose(bezier.bounding_box([[0, 0], [1, 2], [2, 2], [3, 0]]), [[0, 0], [3, 1.5]], atol=8 * EPS)
    # x(t) = (2t-1)^3 scaled: x' has a double root at 1/2 and no extremum; the box is the endpoints'
    np.testing.assert_allclose(bezier.bounding_box([[-1, 0], [1, 0], [-1, 0], [1, 0]]), [[-1, 0], [1, 0]], atol=8 * EPS)


def test_flatten_point_curve():
    out = bezier.flatten([[1.0, 2.0], [1.0, 2.0], [1.0, 2.0]], 1e-3)
    assert out["segments"] == 1 and out["length"] == 0.0
    np.testing.assert_array_equal(out["polyline"], [[1, 2], [1, 2]])


@settings(max_examples=30)
@given(st.one_of(curves(), integer_curves()), st.sampled_from([1e-1, 1e-2, 1e-3]))
def test_flatten_is_within_tolerance(p, tol):
    out = bezier.flatten(p, tol)
    poly, ts = out["polyline"], out["ts"]
    assert poly.shape == (out["segments"] + 1, p.shape[1])
    assert ts[0] == 0.0 and ts[-1] == 1.0 and np.all(np.diff(ts) > 0)
    np.testing.assert_allclose(poly, bezier.evaluate(p, ts), rtol=0, atol=64 * len(p) * EPS * scale(p))
    # the curve between consecutive vertices stays within tol of the chord joining them
    s = np.linspace(0, 1, 9)
    t_in = ts[:-1, None] + s * np.diff(ts)[:, None]
    on_curve = bezier.evaluate(p, t_in)
    a, b = poly[:-1, None], poly[1:, None]
    ab = b - a
    denom = np.maximum((ab**2).sum(-1, keepdims=True), 1e-300)
    lam = np.clip(((on_curve - a) * ab).sum(-1, keepdims=True) / denom, 0, 1)
    dist = np.linalg.norm(on_curve - (a + lam * ab), axis=-1)
    assert dist.max() <= tol * (1 + 1e-9) + 64 * EPS * scale(p)
    assert out["length_lower"] <= out["length"] * (1 + 1e-12) + 1e-12
    assert out["length"] <= out["length_upper"] * (1 + 1e-12) + 1e-12


@given(curves(), unit)
def test_figure_is_consistent(p, t):
    f = bezier.figure(p, t, samples=33)
    n, d = len(p) - 1, p.shape[1]
    assert f["degree"] == n
    assert [lv.shape for lv in f["levels"]] == [(n + 1 - k, d) for k in range(n + 1)]
    np.testing.assert_array_equal(f["point"], f["levels"][-1][0])
    np.testing.assert_allclose(f["point"], bezier.evaluate(p, t), rtol=0, atol=64 * n * EPS * scale(p))
    np.testing.assert_allclose(f["tangent"], bezier.evaluate(bezier.derivative(p), t) if n > 1 else (p[1] - p[0]))
    assert f["curve"].shape == (33, d) and f["basis_ts"].shape == (33,) and f["basis"].shape == (n + 1, 33)
    np.testing.assert_allclose(f["curve"], bezier.evaluate(p, f["basis_ts"]), rtol=0, atol=0)
    np.testing.assert_allclose(f["basis_at_t"], bezier.bernstein(n, t))
    np.testing.assert_array_equal(f["bbox"], bezier.bounding_box(p))


@given(curves(), unit)
def test_figure_hull_halves_and_hodograph(p, t):
    f = bezier.figure(p, t, samples=33)
    n = len(p) - 1
    left, right = bezier.split(p, t)
    np.testing.assert_array_equal(f["left"], left)
    np.testing.assert_array_equal(f["right"], right)
    np.testing.assert_array_equal(f["hodograph"], bezier.derivative(p))
    s = f["hodograph_scale"]
    assert s > 0
    np.testing.assert_allclose(f["hodograph_polygon"], s * bezier.derivative(p), rtol=1e-15, atol=0)
    np.testing.assert_allclose(f["hodograph_point"], s * f["tangent"], rtol=1e-15, atol=0)
    want = s * (bezier.evaluate(bezier.derivative(p), f["basis_ts"]) if n > 1 else np.repeat(p[1:] - p[:1], 33, axis=0))
    np.testing.assert_allclose(f["hodograph_curve"], want, rtol=1e-12, atol=1e-12)
    # The scaled hodograph lies in the unit disc (inside its control points' hull).
    assert np.linalg.norm(f["hodograph_curve"], axis=1).max() <= 1 + 1e-12
    # The curve (its x, y) lies in the hull of the control points: left of every CCW edge.
    h = f["hull"]
    if len(h) >= 3:
        a, b = h, np.roll(h, -1, axis=0)
        xy = f["curve"][:, :2]
        cross = (b[:, 0] - a[:, 0])[:, None] * (xy[None, :, 1] - a[:, 1, None]) - (b[:, 1] - a[:, 1])[:, None] * (xy[None, :, 0] - a[:, 0, None])
        assert cross.min() >= -1e-9 * scale(p) ** 2


generic = st.floats(-1.0, 1.0, allow_nan=False, width=64)


@pytest.mark.oracle
@settings(max_examples=200)
@given(hnp.arrays(np.float64, st.tuples(st.integers(3, 64), st.just(2)), elements=generic, unique=True))
def test_hull_against_scipy(p):
    from scipy.spatial import ConvexHull, QhullError

    try:
        ref = ConvexHull(p)
    except QhullError:  # (nearly) collinear: Qhull refuses a 2-D hull of zero area
        return
    # Qhull keeps a vertex whose turn is below its precision; compare where both are clear-cut.
    h = bezier.figure(p, 0.5, samples=2)["hull"]
    want = p[ref.vertices]  # counter-clockwise for 2-D input
    if len(h) != len(want):
        # Only where one of the two keeps a vertex whose turn is zero to rounding (Qhull's
        # precision and the chain's exact "<= 0" test differ there): the other hull is the same
        # polygon without it.
        big, small = (h, want) if len(h) > len(want) else (want, h)
        a, b, c = np.roll(big, 1, axis=0), big, np.roll(big, -1, axis=0)
        turn = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
        kept = np.array([any((q == r).all() for r in small) for q in big])
        assert kept.sum() == len(small) and np.abs(turn[~kept]).max() < 1e-12
        return
    start = int(np.lexsort((want[:, 1], want[:, 0]))[0])
    np.testing.assert_array_equal(h, np.roll(want, -start, axis=0))
    assert math.isclose(ref.volume, 0.5 * abs(np.sum(h[:, 0] * np.roll(h[:, 1], -1) - np.roll(h[:, 0], -1) * h[:, 1])), rel_tol=1e-12)


@pytest.mark.parametrize(
    ("pts", "want"),
    [
        ([[0, 0], [0, 0]], [[0, 0]]),  # all points equal: one point
        ([[0, 0], [1, 1], [2, 2], [3, 3]], [[0, 0], [3, 3]]),  # collinear: the two ends
        ([[0, 0], [1, 0], [2, 0], [2, 2], [0, 2], [1, 1]], [[0, 0], [2, 0], [2, 2], [0, 2]]),  # edge point and inner point dropped
        ([[0.1, 0.1], [0.3, 0.9], [0.7, 0.9], [0.9, 0.1]], [[0.1, 0.1], [0.9, 0.1], [0.7, 0.9], [0.3, 0.9]]),  # the default cubic
        ([[0.35, 0.15], [0.85, 0.85], [0.1, 0.85], [0.6, 0.15]], [[0.1, 0.85], [0.35, 0.15], [0.6, 0.15], [0.85, 0.85]]),  # crossed polygon
    ],
)
def test_hull_known_answers(pts, want):
    np.testing.assert_array_equal(bezier.figure(pts, 0.5, samples=2)["hull"], want)


def test_hull_of_3d_points_is_that_of_their_xy():
    f = bezier.figure([[0, 0, 5], [1, 0, -3], [0, 1, 2]], 0.5, samples=2)
    np.testing.assert_array_equal(f["hull"], [[0, 0], [1, 0], [0, 1]])


def test_hodograph_scale_of_a_constant_curve_is_one():
    f = bezier.figure([[0.5, 0.5], [0.5, 0.5], [0.5, 0.5]], 0.3, samples=3)
    assert f["hodograph_scale"] == 1.0
    np.testing.assert_array_equal(f["hodograph_curve"], np.zeros((3, 2)))


# --------------------------------------------------------------------------- shapes, caps, extrapolation


def test_evaluate_shapes():
    p3 = np.array([[0.0, 0, 0], [1, 2, 3], [4, 5, 6]])
    assert bezier.evaluate(p3, 0.3).shape == (3,)
    assert bezier.evaluate(p3, np.zeros((2, 5))).shape == (2, 5, 3)
    assert bezier.evaluate(p3, []).shape == (0, 3)


def test_evaluate_large_batch_crosses_chunks():
    # more t than one internal chunk holds: results must not depend on the chunking
    p = np.array([[0.0, 0.0], [1.0, 3.0], [2.0, -1.0], [4.0, 0.5]])
    ts = np.linspace(0, 1, 300_001)
    np.testing.assert_allclose(bezier.evaluate(p, ts), bezier.bernstein(3, ts).T @ p, rtol=0, atol=64 * EPS * 4)


def test_extrapolation_only_when_asked():
    p = [[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]
    with pytest.raises(ValueError, match="^ts: values must lie in"):
        bezier.evaluate(p, 1.5)
    # the polynomial x = 2t, y = 4t(1-t) continued to t = 2 and t = -1
    np.testing.assert_allclose(bezier.evaluate(p, [2.0, -1.0], extrapolate=True), [[4.0, -8.0], [-2.0, -8.0]])


def test_caps():
    p = np.zeros((bezier.MAX_CONTROL_POINTS, 2))
    assert bezier.evaluate(p, 0.5).shape == (2,)
    with pytest.raises(ValueError, match=r"^points: expected shape \(2\.\.64, 2\.\.3\), got \(65, 2\)"):
        bezier.evaluate(np.zeros((65, 2)), 0.5)
    with pytest.raises(ValueError, match=r"^points: expected shape \(2\.\.63, 2\.\.3\), got \(64, 2\)"):
        bezier.elevate(p)
    with pytest.raises(ValueError, match=r"^samples: must be in \[2, 4096\], got 4097"):
        bezier.figure([[0, 0], [1, 1]], 0.5, samples=4097)
    with pytest.raises(ValueError, match="^ts: too many values"):
        bezier.evaluate([[0, 0], [1, 1]], np.zeros(bezier.MAX_EVALUATIONS + 1))
    with pytest.raises(ValueError, match="^tolerance: .* too small"):
        bezier.flatten([[0, 0], [1, 5], [2, -5], [3, 0]], 1e-15)


def test_degree_63_is_stable():
    # de Casteljau stays accurate at the cap; compare with the Bernstein sum (each term >= 0, no cancellation)
    rng = np.random.default_rng(7)
    p = rng.uniform(-1, 1, (64, 2))
    ts = np.linspace(0, 1, 101)
    np.testing.assert_allclose(bezier.evaluate(p, ts), bezier.bernstein(63, ts).T @ p, rtol=0, atol=1e-12)
    box = bezier.bounding_box(p)
    samples = bezier.evaluate(p, np.linspace(0, 1, 4001))
    assert np.all(samples >= box[0] - 1e-13) and np.all(samples <= box[1] + 1e-13)


# --------------------------------------------------------------------------- bad input


GOOD = [[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]]

BAD_CASES = [
    (bezier.evaluate, ([[0.0, np.nan], [1, 1]], 0.5), "points: contains NaN or inf"),
    (bezier.evaluate, ([[0.0, np.inf], [1, 1]], 0.5), "points: contains NaN or inf"),
    (bezier.evaluate, (GOOD, [0.5, np.nan]), "ts: contains NaN or inf"),
    (bezier.evaluate, ([[0.0, 0.0]], 0.5), "points: expected shape (2..64, 2..3), got (1, 2)"),
    (bezier.evaluate, ([0.0, 1.0, 2.0], 0.5), "points: expected shape (2..64, 2..3), got (3,)"),
    (bezier.evaluate, ([[0.0], [1.0]], 0.5), "points: expected shape (2..64, 2..3), got (2, 1)"),
    (bezier.evaluate, ([[0, 0, 0, 0], [1, 1, 1, 1]], 0.5), "points: expected shape (2..64, 2..3), got (2, 4)"),
    (bezier.evaluate, ("abc", 0.5), "points: expected numbers, found a string"),
    (bezier.evaluate, (GOOD, -0.1), "ts: values must lie in [0, 1] unless extrapolate is true"),
    (bezier.de_casteljau, (GOOD, 1.1), "t: must be in [0, 1], got 1.1"),
    (bezier.de_casteljau, (GOOD, -0.5), "t: must be in [0, 1], got -0.5"),
    (bezier.de_casteljau, (GOOD, float("nan")), "t: contains NaN or inf"),
    (bezier.de_casteljau, (GOOD, [0.5]), "t: expected a number"),
    (bezier.split, (GOOD, 2.0), "t: must be in [0, 1]"),
    (bezier.figure, (GOOD, 1.5), "t: must be in [0, 1]"),
    (bezier.figure, (GOOD, 0.5, 1), "samples: must be in [2, 4096], got 1"),
    (bezier.figure, (GOOD, 0.5, 2.5), "samples: expected an integer"),
    (bezier.figure, ([[0, 0]], 0.5), "points: expected shape (2..64, 2..3), got (1, 2)"),
    (bezier.bernstein, (-1, 0.5), "n: must be in [0, 63], got -1"),
    (bezier.bernstein, (64, 0.5), "n: must be in [0, 63], got 64"),
    (bezier.bernstein, (3, [[0.5]]), "ts: expected shape (any,), got (1, 1)"),
    (bezier.bernstein, (3, 1.5), "ts: must be in [0, 1], got 1.5"),
    (bezier.derivative, ([[1.0, 2.0]],), "points: expected shape (2..64, 2..3), got (1, 2)"),
    (bezier.elevate, ([[1.0, 2.0, 3.0]],), "points: expected shape (2..63, 2..3), got (1, 3)"),
    (bezier.bounding_box, ([[1.0, np.nan], [0, 0]],), "points: contains NaN or inf"),
    (bezier.flatten, (GOOD, 0.0), "tolerance: must be > 0, got 0.0"),
    (bezier.flatten, (GOOD, float("inf")), "tolerance: contains NaN or inf"),
]


@pytest.mark.parametrize(("fn", "args", "message"), BAD_CASES)
def test_bad_input_names_the_argument(fn, args, message):
    with pytest.raises(ValueError, match="^" + re.escape(message)):
        fn(*args)


def test_extrapolate_flag_must_be_bool():
    with pytest.raises(ValueError, match="^extrapolate: expected true or false"):
        bezier.evaluate(GOOD, 0.5, extrapolate="yes")


def test_registry_round_trip():
    out = call_json("bezier.figure", '{"points": [[0, 0], [1, 2], [3, 1]], "t": 0.25, "samples": 16}')
    assert out["degree"] == 2
    assert out["curve"]["shape"] == [16, 2] and out["curve"]["__ndarray__"] == "float64"
    assert [lv["shape"] for lv in out["levels"]] == [[3, 2], [2, 2], [1, 2]]
    with pytest.raises(ValueError, match=r"^t: must be in \[0, 1\], got 3.0"):
        call_json("bezier.figure", '{"points": [[0, 0], [1, 2]], "t": 3}')
    out = call_json("bezier.flatten", '{"points": [[0, 0], [1, 2], [3, 1]], "tolerance": 0.01}')
    assert isinstance(out["length"], float)


# --------------------------------------------------------------------------- oracle: the bezier PyPI library


@pytest.mark.oracle
@settings(max_examples=40)
@given(curves(max_points=10), hnp.arrays(np.float64, 12, elements=unit))
def test_oracle_bezier_library_evaluate_and_hodograph(p, ts):
    import bezier as bz

    curve = bz.Curve(np.asfortranarray(p.T), degree=len(p) - 1)
    atol = 64 * len(p) * EPS * scale(p)
    np.testing.assert_allclose(bezier.evaluate(p, ts), curve.evaluate_multi(ts).T, rtol=0, atol=atol)
    for t in ts[:3]:
        np.testing.assert_allclose(
            bezier.evaluate(bezier.derivative(p), t) if len(p) > 2 else p[1] - p[0],
            curve.evaluate_hodograph(float(t))[:, 0],
            rtol=0,
            atol=atol * len(p),
        )


@pytest.mark.oracle
@settings(max_examples=30)
@given(curves(max_points=10), st.floats(0.05, 0.95))
def test_oracle_bezier_library_split_and_elevate(p, t):
    import bezier as bz

    curve = bz.Curve(np.asfortranarray(p.T), degree=len(p) - 1)
    left, right = bezier.split(p, t)
    atol = 64 * len(p) * EPS * scale(p)
    np.testing.assert_allclose(left, curve.specialize(0.0, t).nodes.T, rtol=0, atol=atol)
    np.testing.assert_allclose(right, curve.specialize(t, 1.0).nodes.T, rtol=0, atol=atol)
    np.testing.assert_allclose(bezier.elevate(p), curve.elevate().nodes.T, rtol=0, atol=atol)


@pytest.mark.oracle
@settings(max_examples=15)
@given(curves(max_points=6))
def test_oracle_bezier_library_length(p):
    import bezier as bz

    ref = bz.Curve(np.asfortranarray(p.T), degree=len(p) - 1).length  # scipy quad of |B'|
    out = bezier.flatten(p, 1e-4 * scale(p))
    slack = 1e-9 * scale(p)
    assert out["length_lower"] - slack <= ref <= out["length_upper"] + slack
    assert abs(out["length"] - ref) <= out["length_upper"] - out["length_lower"] + slack


# --------------------------------------------------------------------------- oracle: sympy derivations


@pytest.mark.oracle
@pytest.mark.parametrize("n", [1, 2, 3, 4])
def test_sympy_bernstein_form_equals_nested_lerps(n):
    import sympy as sp

    t = sp.symbols("t")
    pts = sp.symbols(f"P0:{n + 1}")
    level = list(pts)
    while len(level) > 1:  # de Casteljau: nested lerps
        level = [(1 - t) * a + t * b for a, b in itertools.pairwise(level)]
    bern = sum(sp.binomial(n, i) * (1 - t) ** (n - i) * t**i * pts[i] for i in range(n + 1))
    assert sp.expand(level[0] - bern) == 0


@pytest.mark.oracle
@pytest.mark.parametrize("n", [2, 3, 4, 5])
def test_sympy_degree_n_is_lerp_of_two_degree_n_minus_1_curves(n):
    # the notes' section 5: B[P0..Pn](t) = (1-t) B[P0..P(n-1)](t) + t B[P1..Pn](t)
    import sympy as sp

    t = sp.symbols("t")
    pts = sp.symbols(f"P0:{n + 1}")

    def bern(ps):
        m = len(ps) - 1
        return sum(sp.binomial(m, i) * (1 - t) ** (m - i) * t**i * ps[i] for i in range(m + 1))

    assert sp.expand(bern(pts) - ((1 - t) * bern(pts[:-1]) + t * bern(pts[1:]))) == 0


@pytest.mark.oracle
@pytest.mark.parametrize("n", [1, 2, 3, 4, 5])
def test_sympy_derivative_formula(n):
    import sympy as sp

    t = sp.symbols("t")
    pts = sp.symbols(f"P0:{n + 1}")
    curve = sum(sp.binomial(n, i) * (1 - t) ** (n - i) * t**i * pts[i] for i in range(n + 1))
    hodo = n * sum((pts[i + 1] - pts[i]) * sp.binomial(n - 1, i) * (1 - t) ** (n - 1 - i) * t**i for i in range(n))
    assert sp.expand(sp.diff(curve, t) - hodo) == 0


@pytest.mark.oracle
def test_sympy_notes_formulas_linear_quadratic_cubic():
    # the course notes' formulas (1), (2), (3), checked against nested lerps
    import sympy as sp

    t, p0, p1, p2, p3 = sp.symbols("t P0 P1 P2 P3")

    def lerp(a, b):
        return (1 - t) * a + t * b

    assert sp.expand(p0 + (p1 - p0) * t - lerp(p0, p1)) == 0  # (1), first form
    assert sp.expand((1 - t) * p0 + t * p1 - lerp(p0, p1)) == 0  # (1), second form
    quad = lerp(lerp(p0, p1), lerp(p1, p2))
    assert sp.expand(p0 * (1 - t) ** 2 + 2 * p1 * t * (1 - t) + p2 * t**2 - quad) == 0  # (2)
    cubic = lerp(lerp(lerp(p0, p1), lerp(p1, p2)), lerp(lerp(p1, p2), lerp(p2, p3)))
    notes3 = p0 * (1 - t) ** 3 + 3 * p1 * t * (1 - t) ** 2 + 3 * p2 * t**2 * (1 - t) + p3 * t**3
    assert sp.expand(notes3 - cubic) == 0  # (3)
    # power-basis (expanded) forms
    assert sp.expand(quad - (p0 + 2 * (p1 - p0) * t + (p0 - 2 * p1 + p2) * t**2)) == 0
    power3 = p0 + 3 * (p1 - p0) * t + 3 * (p0 - 2 * p1 + p2) * t**2 + (p3 - 3 * p2 + 3 * p1 - p0) * t**3
    assert sp.expand(cubic - power3) == 0


@pytest.mark.oracle
def test_sympy_exact_values_and_bbox():
    # rational control points and t: the engine must agree with exact arithmetic to rounding
    import sympy as sp

    t = sp.symbols("t")
    pr = [[0, 0], [3, 5], [-1, 4], [4, -2], [2, 1]]
    n = len(pr) - 1
    comps = [sum(sp.binomial(n, i) * (1 - t) ** (n - i) * t**i * pr[i][k] for i in range(n + 1)) for k in range(2)]
    for tv in [sp.Rational(1, 7), sp.Rational(1, 2), sp.Rational(5, 6)]:
        exact = [float(c.subs(t, tv)) for c in comps]
        np.testing.assert_allclose(bezier.evaluate(pr, float(tv)), exact, rtol=0, atol=64 * EPS * 5)
    lo, hi = [], []
    for c in comps:
        roots = [r for r in sp.Poly(sp.diff(c, t), t).nroots(n=30) if abs(sp.im(r)) < 1e-20 and 0 <= sp.re(r) <= 1]
        vals = [float(c.subs(t, tv)) for tv in [0, 1, *[sp.re(r) for r in roots]]]
        lo.append(min(vals))
        hi.append(max(vals))
    np.testing.assert_allclose(bezier.bounding_box(pr), [lo, hi], rtol=0, atol=1e-13)
    assert math.isclose(bezier.bounding_box(pr)[1][0], hi[0], abs_tol=1e-13)


# --- claims of the chapter (docs/bezier.md), each next to its sentence ---------------------


def test_chapter_quadratic_passes_its_middle_point_when_collinear():
    # "In general" the curve misses P1; with P1 on the segment P0P2 it does not: B(0.5) = P1.
    np.testing.assert_allclose(bezier.evaluate([[0, 0], [1, 0], [2, 0]], 0.5), [1, 0], rtol=0, atol=0)


def test_chapter_which_control_points_move_which_parts_of_the_curve():
    # B is linear in each P_i with weight b_{i,n}(t): an inner point moves every B(t) with
    # 0 < t < 1 and neither end; P0 also moves B(0) (and Pn moves B(1)).
    pts = np.array([[0.08, 0.15], [0.3, 0.85], [0.7, 0.85], [0.92, 0.15]])
    ts = np.linspace(0, 1, 101)
    base = bezier.evaluate(pts, ts)
    for i in range(4):
        moved = pts.copy()
        moved[i] += [0.1, -0.05]
        shift = np.linalg.norm(bezier.evaluate(moved, ts) - base, axis=1)
        assert np.all(shift[1:-1] > 0)
        assert (shift[0] > 0) == (i == 0) and (shift[-1] > 0) == (i == 3)


def test_chapter_toggles_of_figure_2():
    # Figure 2 (default cubic, t = 0.5) with its toggles on: the hull is all four control points
    # (a trapezoid); the split's halves are the table's first and last columns; the hodograph's
    # control points are 3 (P_{i+1} - P_i) and at t = 0.5 it is (0.93, 0): a horizontal tangent
    # at the top of the arch.
    f = bezier.figure([[0.08, 0.15], [0.3, 0.85], [0.7, 0.85], [0.92, 0.15]], 0.5, samples=8)
    np.testing.assert_allclose(f["hull"], [[0.08, 0.15], [0.92, 0.15], [0.7, 0.85], [0.3, 0.85]], rtol=0, atol=0)
    np.testing.assert_allclose(f["left"], [[0.08, 0.15], [0.19, 0.5], [0.345, 0.675], [0.5, 0.675]], rtol=0, atol=1e-15)
    np.testing.assert_allclose(f["right"], [[0.5, 0.675], [0.655, 0.675], [0.81, 0.5], [0.92, 0.15]], rtol=0, atol=1e-15)
    np.testing.assert_allclose(f["hodograph"], [[0.66, 2.1], [1.2, 0], [0.66, -2.1]], rtol=0, atol=1e-15)
    np.testing.assert_allclose(f["tangent"], [0.93, 0], rtol=0, atol=1e-15)
    # Dragging P1 into the triangle P0 P2 P3 takes it off the hull; the curve stays inside.
    moved = bezier.figure([[0.08, 0.15], [0.5, 0.5], [0.7, 0.85], [0.92, 0.15]], 0.5, samples=65)
    np.testing.assert_allclose(moved["hull"], [[0.08, 0.15], [0.92, 0.15], [0.7, 0.85]], rtol=0, atol=0)
    a, b = moved["hull"], np.roll(moved["hull"], -1, axis=0)
    xy = moved["curve"]
    cross = (b[:, 0] - a[:, 0])[:, None] * (xy[None, :, 1] - a[:, 1, None]) - (b[:, 1] - a[:, 1])[:, None] * (xy[None, :, 0] - a[:, 0, None])
    assert cross.min() >= 0
