"""Tests of the arc-length and curve-shape functions of casteljau.curves.bezier (issue 17).

Known answers: a segment's length; the parabola arc (0,0),(1,2),(2,0), whose length is
sqrt(5) + asinh(2)/2 by the antiderivative of sqrt(4 + u^2) (worked in the test); the cubic
with x(t) = t^3 (constant direction), whose arc-length parameter is t = u^(1/3).
Oracles: scipy.integrate.quad for lengths; dense sampling for bounding boxes; the region
boundaries of Stone & DeRose (ACM TOG 8(3), 1989) in canonical coordinates, as stated
explicitly by R. J. Kinch ("Classification of non-degenerate Bezier curve morphology ... under
the canonical transform of Stone and DeRose", truetex.com/bezier2.htm, 2019) and by
Pomax, *A Primer on Bezier Curves*, "Canonical form" section.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from casteljau.curves import bezier
from casteljau.registry import call_json
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

coord = st.floats(-10.0, 10.0, allow_nan=False, allow_infinity=False, width=64)


@st.composite
def curves(draw, min_points=2, max_points=8):
    n1 = draw(st.integers(min_points, max_points))
    d = draw(st.sampled_from([2, 3]))
    p = draw(hnp.arrays(np.float64, (n1, d), elements=coord))
    # keep curves whose length is not tiny against their coordinates
    if np.abs(np.diff(p, axis=0)).max() < 1e-3:
        p[-1] += 1.0
    return p


# --------------------------------------------------------------------------- arc length: known answers


def test_segment_length_is_exact():
    assert bezier.arc_length([[0, 0], [3, 4]]) == pytest.approx(5.0, rel=1e-15)
    assert bezier.arc_length([[0, 0, 0], [1, 2, 2]], [0.0, 0.25, 1.0]).tolist() == pytest.approx([0.0, 0.75, 3.0], rel=1e-15)


def test_parabola_length_closed_form():
    # B(t) = (2t, 4t(1-t)), B'(t) = (2, 4 - 8t); with u = 4 - 8t the length is
    # (1/4) int_0^4 sqrt(4 + u^2) du = (1/4) [u/2 sqrt(4+u^2) + 2 asinh(u/2)]_0^4 = sqrt(5) + asinh(2)/2.
    want = math.sqrt(5.0) + math.asinh(2.0) / 2.0
    assert bezier.arc_length([[0, 0], [1, 2], [2, 0]]) == pytest.approx(want, rel=1e-14)


def test_constant_direction_cubic_inverse_closed_form():
    # P = (0,0),(0,0),(0,0),(1,0): B(t) = (t^3, 0), so L(t) = t^3 and t(u) = u^(1/3); the speed
    # 3t^2 vanishes at t = 0 (a zero-length handle), where Newton alone would divide by 0.
    u = np.array([0.0, 0.001, 0.125, 0.5, 1.0])
    t = bezier.arc_length_param([[0, 0], [0, 0], [0, 0], [1, 0]], u)
    assert t == pytest.approx(np.cbrt(u), abs=1e-12)


@pytest.mark.oracle
@settings(max_examples=40, deadline=None)
@given(curves())
def test_oracle_scipy_quad_length(p):
    from scipy.integrate import quad

    hodo = bezier.derivative(p)  # B'(t) = sum_i b_{i,n-1}(t) hodo_i (also for n = 1, one row)
    speed = lambda t: float(np.linalg.norm(bezier.bernstein(len(hodo) - 1, t) @ hodo))  # noqa: E731
    want, err = quad(speed, 0.0, 1.0, epsabs=0.0, epsrel=1e-13, limit=500)
    got = bezier.arc_length(p)
    assert got == pytest.approx(want, rel=1e-10, abs=1e-12 * max(1.0, np.abs(p).max()))
    half = bezier.arc_length(p, 0.37)
    want_half, _ = quad(speed, 0.0, 0.37, epsabs=0.0, epsrel=1e-13, limit=500)
    assert half == pytest.approx(want_half, rel=1e-10, abs=1e-12 * max(1.0, np.abs(p).max()))


@pytest.mark.oracle
def test_oracle_scipy_quad_length_through_a_cusp():
    from scipy.integrate import quad

    p = np.array([[0, 0], [1, 1], [0, 1], [1, 0]], dtype=float)  # a cusp at t = 1/2 (speed 0)
    hodo = bezier.derivative(p)
    speed = lambda t: float(np.linalg.norm(bezier.evaluate(hodo, t)))  # noqa: E731
    want = quad(speed, 0.0, 0.5, epsabs=0.0, epsrel=1e-13)[0] + quad(speed, 0.5, 1.0, epsabs=0.0, epsrel=1e-13)[0]
    assert bezier.arc_length(p) == pytest.approx(want, rel=1e-11)


@settings(max_examples=40, deadline=None)
@given(curves(), st.lists(st.floats(0.0, 1.0, allow_nan=False), min_size=1, max_size=8))
def test_inverse_inverts_the_length(p, u):
    u = np.sort(np.array(u))
    length = bezier.arc_length(p)
    t = bezier.arc_length_param(p, u)
    assert np.all(np.diff(t) >= -1e-12)  # monotone
    assert bezier.arc_length(p, t) == pytest.approx(u * length, abs=1e-9 * max(length, 1.0))


def test_length_zero_curve_is_refused_by_the_inverse():
    with pytest.raises(ValueError, match=r"^points: the curve has length 0"):
        bezier.arc_length_param([[1, 1], [1, 1]], 0.5)
    with pytest.raises(ValueError, match=r"^u: "):
        bezier.arc_length_param([[0, 0], [1, 1]], 1.5)


def test_speed_figure_equal_length_steps_and_the_chapter_numbers():
    # The chapter's figure (docs/bezier.md, "弧长与匀速"): its default control points.
    f = bezier.speed_figure([[0.1, 0.1], [0.3, 0.9], [0.7, 0.9], [0.9, 0.1]], u=0.5, marks=11, samples=128)
    assert f["steps_by_length"] == pytest.approx(np.full(10, 0.1), abs=1e-12)
    assert f["steps_by_t"].sum() == pytest.approx(1.0, abs=1e-12)
    assert round(f["length"], 3) == 1.527
    assert round(f["step_ratio"], 2) == 2.41
    assert round(f["speed_max"] / f["speed_min"], 2) == 2.75
    # symmetric curve: half the length is reached at t = 1/2
    assert f["t_of_u"] == pytest.approx(0.5, abs=1e-12)
    assert np.allclose(f["naive_point"], f["uniform_point"])
    f = bezier.speed_figure([[0.1, 0.1], [0.3, 0.9], [0.7, 0.9], [0.9, 0.1]], u=0.25, marks=11, samples=128)
    assert round(f["t_of_u"], 3) == 0.183
    assert bezier.arc_length([[0.1, 0.1], [0.3, 0.9], [0.7, 0.9], [0.9, 0.1]], f["t_of_u"]) == pytest.approx(0.25 * f["length"], rel=1e-12)


# --------------------------------------------------------------------------- shape: known answers and published regions


def _region(x: float, y: float) -> str:
    """Stone & DeRose's regions of the canonical fourth point (x, y), per Kinch's explicit boundaries."""
    if y > 1.0:
        return "inflection"
    cusp = (-x * x + 2.0 * x + 3.0) / 4.0
    if x <= 1.0 and y > cusp:
        return "two-inflections"
    if x <= 0.0 and y >= (-x * x + 3.0 * x) / 3.0:
        return "loop"
    if 0.0 < x <= 1.0 and y >= (math.sqrt(3.0 * (4.0 * x - x * x)) - x) / 2.0:
        return "loop"
    return "arch"


def _distance_to_boundaries(x: float, y: float) -> float:
    """Vertical distance to the nearest region boundary (to skip grid points on a boundary)."""
    d = [abs(y - 1.0), abs(y - (-x * x + 2.0 * x + 3.0) / 4.0)]
    if x <= 0.0:
        d.append(abs(y - (-x * x + 3.0 * x) / 3.0))
    if 0.0 <= x <= 1.0:
        d.append(abs(y - (math.sqrt(3.0 * (4.0 * x - x * x)) - x) / 2.0))
    d.append(abs(x) if y < 1 else 1.0)
    d.append(abs(x - 1.0))
    return min(d)


def test_stone_derose_regions_on_a_grid():
    checked = 0
    for x in np.linspace(-3.0, 3.0, 61):
        for y in np.linspace(-3.0, 3.0, 61):
            if _distance_to_boundaries(x, y) < 1e-3:
                continue
            pts = [[0, 0], [0, 1], [1, 1], [x, y]]
            got = bezier.cubic_shape(pts)
            assert got["kind"] == _region(x, y), (x, y, got)
            assert got["canonical"] == pytest.approx([x, y], abs=1e-12)
            checked += 1
    assert checked > 3000


@settings(max_examples=60, deadline=None)
@given(st.floats(-3, 3), st.floats(-3, 3), hnp.arrays(np.float64, (2, 2), elements=st.floats(-3, 3)), hnp.arrays(np.float64, 2, elements=st.floats(-5, 5)))
def test_kind_is_affine_invariant(x, y, m, shift):
    if abs(np.linalg.det(m)) < 0.1 or _distance_to_boundaries(x, y) < 1e-3:
        return
    canon = np.array([[0, 0], [0, 1], [1, 1], [x, y]], dtype=float)
    pts = canon @ m.T + shift
    assert bezier.cubic_shape(pts)["kind"] == _region(x, y)


def test_cusp_known_answer():
    # canonical (-1, 0) lies on the cusp curve y = (-x^2 + 2x + 3)/4; B'(1/2) = 0 there.
    s = bezier.cubic_shape([[0, 0], [1, 1], [0, 1], [1, 0]])
    assert s["kind"] == "cusp" and s["cusp"] == pytest.approx(0.5, abs=1e-12)
    assert np.allclose(bezier.evaluate(bezier.derivative([[0, 0], [1, 1], [0, 1], [1, 0]]), s["cusp"]), 0.0, atol=1e-12)
    # The figure's cusp link (docs: "尖点"): P = (0.4,0.2),(0.4,0.5),(0.7,0.5),(0.1,0.2) is canonical (-1, 0).
    s = bezier.cubic_shape([[0.4, 0.2], [0.4, 0.5], [0.7, 0.5], [0.1, 0.2]])
    assert s["kind"] == "cusp" and s["canonical"] == pytest.approx([-1.0, 0.0], abs=1e-12)


def test_loop_known_answer():
    # (0,0),(2,1),(-1,1),(1,0): a = (8, 0), b = (-9, 0) + (0, -3) ... the double point sits at
    # s, t = 1/2 -+ sqrt(15)/10 (the roots of z^2 - z + 1/10), canonical (-1/3, 0).
    p = [[0, 0], [2, 1], [-1, 1], [1, 0]]
    s = bezier.cubic_shape(p)
    assert s["kind"] == "loop"
    assert s["loop"] == pytest.approx([0.5 - math.sqrt(15) / 10, 0.5 + math.sqrt(15) / 10], abs=1e-12)
    a, b = bezier.evaluate(p, s["loop"])
    assert a == pytest.approx(b, abs=1e-12)


def test_inflections_are_sign_changes_of_the_curvature():
    # canonical (-1, 2): y > 1, one inflection; canonical (0.5, 0.95): two inflections
    for p, k in (([[0, 0], [0, 1], [1, 1], [-1, 2]], 1), ([[0, 0], [0, 1], [1, 1], [0.5, 0.95]], 2)):
        s = bezier.cubic_shape(p)
        assert s["inflections"].size == k
        h1 = bezier.derivative(p)
        h2 = bezier.derivative(h1)

        def cross(t, h1=h1, h2=h2):
            u, v = bezier.evaluate(h1, t), bezier.evaluate(h2, t)
            return u[0] * v[1] - u[1] * v[0]

        for t in s["inflections"]:
            assert abs(cross(t)) < 1e-12
            assert cross(t - 1e-4) * cross(t + 1e-4) < 0


def test_line_and_arch():
    assert bezier.cubic_shape([[0, 0], [1, 1], [2, 2], [5, 5]])["kind"] == "line"
    assert bezier.cubic_shape([[0, 0], [1, 1], [1, 1], [1, 1]])["kind"] == "line"
    assert bezier.cubic_shape([[0.1, 0.1], [0.3, 0.9], [0.7, 0.9], [0.9, 0.1]])["kind"] == "arch"


# --------------------------------------------------------------------------- shape figure: tight box vs dense sampling


@settings(max_examples=40, deadline=None)
@given(hnp.arrays(np.float64, (4, 2), elements=st.floats(-1, 1)))
def test_shape_figure_boxes_against_dense_sampling(p):
    f = bezier.shape_figure(p, samples=16)
    dense = bezier.evaluate(p, np.linspace(0.0, 1.0, 200_001))
    assert f["bbox"][0] == pytest.approx(dense.min(axis=0), abs=1e-9)
    assert f["bbox"][1] == pytest.approx(dense.max(axis=0), abs=1e-9)
    assert np.all(f["hull_box"][0] <= f["bbox"][0] + 1e-15) and np.all(f["bbox"][1] <= f["hull_box"][1] + 1e-15)
    assert f["bbox_area"] <= f["hull_box_area"] + 1e-15


def test_shape_figure_chapter_numbers():
    # docs/bezier.md "紧包围盒": the figure's default (a loop) and the arch of figure 2.
    f = bezier.shape_figure([[0.35, 0.15], [0.85, 0.85], [0.1, 0.85], [0.6, 0.15]])
    assert f["kind"] == "loop"
    assert round(f["bbox_area"] / f["hull_box_area"], 2) == 0.25
    g = bezier.shape_figure([[0.08, 0.15], [0.3, 0.85], [0.7, 0.85], [0.92, 0.15]])
    assert g["bbox"][1][1] == pytest.approx(0.675, abs=1e-12)
    assert round(g["bbox_area"] / g["hull_box_area"], 3) == 0.75


def test_registry_round_trip():
    out = call_json("bezier.shape_figure", '{"points": [[0, 0], [2, 1], [-1, 1], [1, 0]], "samples": 4}')
    assert out["kind"] == "loop"
    out = call_json("bezier.speed_figure", '{"points": [[0, 0], [3, 4]], "marks": 3, "samples": 3}')
    assert out["length"] == pytest.approx(5.0)


# --------------------------------------------------------------------------- the circle and kappa (chapter numbers)


def test_kappa_quarter_circle_error():
    # A quarter of the unit circle as a cubic with handles of length kappa = 4 (sqrt 2 - 1) / 3:
    # the midpoint lies on the circle exactly, the radius overshoots elsewhere by at most ~2.7e-4.
    kappa = 4.0 * (math.sqrt(2.0) - 1.0) / 3.0
    assert round(kappa, 4) == 0.5523
    p = [[1, 0], [1, kappa], [kappa, 1], [0, 1]]
    r = np.linalg.norm(bezier.evaluate(p, np.linspace(0, 1, 200_001)), axis=1)
    assert np.linalg.norm(bezier.evaluate(p, 0.5)) == pytest.approx(1.0, abs=1e-15)
    assert r.min() == pytest.approx(1.0, abs=1e-15)
    assert round(float(r.max() - 1.0), 6) == 0.000273


# --------------------------------------------------------------------------- rational curves


def test_rational_quarter_circle_is_exact():
    # Quadratic with weights (1, sqrt(2)/2, 1) on (1,0),(1,1),(0,1): every point at radius 1
    # (Farin, Curves and Surfaces for CAGD, sec. 12.6); the polynomial cubic with kappa is not.
    r = bezier.rational_evaluate([[1, 0], [1, 1], [0, 1]], [1, math.sqrt(0.5), 1], np.linspace(0, 1, 1001))
    assert np.abs(np.hypot(r[:, 0], r[:, 1]) - 1.0).max() < 1e-15


@settings(max_examples=30, deadline=None)
@given(curves(), st.floats(0.1, 10.0))
def test_equal_weights_give_the_polynomial_curve(p, w):
    ts = np.linspace(0, 1, 17)
    got = bezier.rational_evaluate(p, np.full(len(p), w), ts)
    assert np.allclose(got, bezier.evaluate(p, ts), rtol=1e-12, atol=1e-12 * max(1.0, np.abs(p).max()))


@pytest.mark.parametrize("w,kind", [(0.5, "ellipse"), (1.0, "parabola"), (2.0, "hyperbola")])
def test_rational_quadratic_conic_type(w, kind):
    # Fit the conic a x^2 + b xy + c y^2 + d x + e y + f = 0 through 6 points of the curve (null
    # space of the 6 x 6 design matrix), check 20 more points lie on it, and read the type from
    # the discriminant b^2 - 4ac (< 0 ellipse, = 0 parabola, > 0 hyperbola).
    pts = [[0, 0], [1, 2], [2, 0]]
    fit = bezier.rational_evaluate(pts, [1, w, 1], np.linspace(0.05, 0.95, 6))
    x, y = fit.T
    design = np.stack([x * x, x * y, y * y, x, y, np.ones_like(x)], axis=1)
    coef = np.linalg.svd(design)[2][-1]
    x, y = bezier.rational_evaluate(pts, [1, w, 1], np.linspace(0, 1, 20)).T
    assert np.abs(np.stack([x * x, x * y, y * y, x, y, np.ones_like(x)], axis=1) @ coef).max() < 1e-10
    disc = coef[1] ** 2 - 4 * coef[0] * coef[2]
    assert {"ellipse": disc < -1e-6, "parabola": abs(disc) < 1e-9, "hyperbola": disc > 1e-6}[kind]


@settings(max_examples=40, deadline=None)
@given(curves(min_points=2, max_points=6), hnp.arrays(np.float64, (3, 3), elements=st.floats(-1, 1)))
def test_perspective_image_is_the_rational_curve_of_the_projected_points(p, m):
    # A projective map x -> (M [x, 1])_xy / (M [x, 1])_z of a polynomial (or rational) curve is the
    # rational curve of the projected control points with weights w_i (M [P_i, 1])_z: the property
    # that affine invariance alone does not give (docs/bezier.md, "有理贝塞尔曲线").
    p = p[:, :2]
    m = m + np.diag([3.0, 3.0, 0.0])
    m[2] = [0.05 * m[2, 0], 0.05 * m[2, 1], 1.0]  # a mild perspective; denominators stay near 1
    scale = max(1.0, np.abs(p).max())
    m[2, :2] /= scale
    homog = np.concatenate([p, np.ones((len(p), 1))], axis=1) @ m.T
    ts = np.linspace(0, 1, 33)
    curve = bezier.evaluate(p, ts)
    image = np.concatenate([curve, np.ones((len(ts), 1))], axis=1) @ m.T
    want = image[:, :2] / image[:, 2:]
    got = bezier.rational_evaluate(homog[:, :2] / homog[:, 2:], homog[:, 2], ts)
    assert np.allclose(got, want, rtol=1e-10, atol=1e-10 * max(1.0, np.abs(want).max()))


def test_rational_weights_are_checked():
    with pytest.raises(ValueError, match=r"^weights: expected 3 weights"):
        bezier.rational_evaluate([[0, 0], [1, 1], [2, 0]], [1, 1], 0.5)
    with pytest.raises(ValueError, match=r"^weights: "):
        bezier.rational_evaluate([[0, 0], [1, 1], [2, 0]], [1, 0, 1], 0.5)


# --------------------------------------------------------------------------- joining two cubics


JOIN = [[0.05, 0.15], [0.12, 0.55], [0.35, 0.6], [0.5, 0.6], [0.8, 0.6], [0.95, 0.45], [0.75, 0.1]]


def _velocities(points, h0, h1):
    """Velocity at the join from each side, through bezier.derivative: B'(1)/h0 and C'(0)/h1."""
    p = np.asarray(points, dtype=float)
    return bezier.evaluate(bezier.derivative(p[:4]), 1.0) / h0, bezier.evaluate(bezier.derivative(p[3:]), 0.0) / h1


def test_join_chapter_cases():
    # docs/bezier.md "拼接与连续性": the figure's default is G1 with speed ratio 2, not C1; h1 = 2
    # makes it C1; Q1 at (0.65, 0.6) makes it C1 with equal intervals; P2 on S breaks G1.
    f = bezier.join_figure(JOIN)
    assert (f["c0"], f["g1"], f["c1"]) == (True, True, False)
    assert f["speed_ratio"] == pytest.approx(2.0, abs=1e-12)
    v_in, v_out = _velocities(JOIN, 1.0, 1.0)
    assert f["tangent_in"] == pytest.approx(v_in, abs=1e-12) and f["tangent_out"] == pytest.approx(v_out, abs=1e-12)
    f = bezier.join_figure(JOIN, [1.0, 2.0])
    assert f["c1"] and np.allclose(*_velocities(JOIN, 1.0, 2.0), atol=1e-12)
    moved = [q if i != 4 else [0.65, 0.6] for i, q in enumerate(JOIN)]
    assert bezier.join_figure(moved)["c1"]
    zero = [q if i != 2 else [0.5, 0.6] for i, q in enumerate(JOIN)]
    f = bezier.join_figure(zero)
    assert f["zero_handle"] and not f["g1"] and not f["c1"]
    bent = [q if i != 4 else [0.8, 0.61] for i, q in enumerate(JOIN)]
    f = bezier.join_figure(bent)
    assert not f["g1"] and f["angle_deg"] == pytest.approx(math.degrees(math.atan2(0.01, 0.3)), abs=1e-9)


@settings(max_examples=40, deadline=None)
@given(st.floats(0.1, 5.0), st.floats(0.25, 4.0))
def test_g1_survives_stretching_a_handle_c1_only_at_the_interval_ratio(k, h1):
    p = np.array(JOIN)
    p[4] = p[3] + k * (p[3] - p[2])  # Q1 on the line through P2 and S, beyond S
    f = bezier.join_figure(p, [1.0, h1])
    assert f["g1"]
    assert f["c1"] == (abs(k - h1) <= 1e-9 * max(k, h1))
    assert f["speed_ratio"] == pytest.approx(k / h1, rel=1e-12)


def _join_steps(f):
    """The steps at the join of the linked plots: (speed after - before, direction after - before)."""
    m = len(f["u"]) // 2
    assert f["u"][m - 1] == f["u"][m] == f["joint"]
    return f["speed"][m] - f["speed"][m - 1], f["direction_deg"][m] - f["direction_deg"][m - 1]


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(st.floats(0, 1), st.floats(0, 1)), min_size=7, max_size=7), st.floats(0.25, 4.0), st.floats(0.25, 4.0))
def test_join_velocity_samples_are_the_hodographs_over_the_global_parameter(p, h0, h1):
    p = np.array(p)
    f = bezier.join_figure(p, [h0, h1], samples=33)
    ts = np.linspace(0, 1, 33)
    np.testing.assert_allclose(f["u"], np.concatenate([h0 * ts, h0 + h1 * ts]), rtol=0, atol=1e-15)
    np.testing.assert_allclose(f["u_fraction"], f["u"] / (h0 + h1), rtol=1e-15, atol=0)
    vel = np.concatenate([bezier.evaluate(bezier.derivative(p[:4]), ts) / h0, bezier.evaluate(bezier.derivative(p[3:]), ts) / h1])
    np.testing.assert_allclose(f["speed"], np.linalg.norm(vel, axis=1), rtol=1e-12, atol=1e-12)
    # Where the velocity is clearly non-zero, the direction is its angle (mod 360).
    ok = np.linalg.norm(vel, axis=1) > 1e-6
    d = np.radians(f["direction_deg"][ok])
    np.testing.assert_allclose(np.c_[np.cos(d), np.sin(d)], vel[ok] / np.linalg.norm(vel[ok], axis=1)[:, None], atol=1e-9)
    assert f["speed_range"][0] == 0 and f["speed"].max() <= f["speed_range"][1]
    assert f["direction_range"][0] < f["direction_deg"].min() and f["direction_deg"].max() < f["direction_range"][1]


def test_join_velocity_against_finite_differences_of_the_positions():
    # An independent check: d/du of the sampled positions (central differences, step 1e-6 in u).
    p, h0, h1 = np.array(JOIN), 1.0, 2.0
    f = bezier.join_figure(p, [h0, h1], samples=9)
    du = 1e-6
    for k, u in enumerate(f["u"]):
        first = k < 9
        q, h, t = (p[:4], h0, u / h0) if first else (p[3:], h1, (u - h0) / h1)
        a, b = max(t - du / h, 0.0), min(t + du / h, 1.0)
        v = (bezier.evaluate(q, b) - bezier.evaluate(q, a)) / ((b - a) * h)
        assert np.linalg.norm(v) == pytest.approx(f["speed"][k], rel=1e-4)


def test_join_plots_show_the_chapter_cases():
    # G1 but not C1 (the default, ratio 2): the speed steps from 0.45 to 0.9, the direction does not.
    f = bezier.join_figure(JOIN)
    m = len(f["u"]) // 2
    assert f["speed"][m - 1] == pytest.approx(0.45, abs=1e-12) and f["speed"][m] == pytest.approx(0.9, abs=1e-12)
    ds, da = _join_steps(f)
    assert ds == pytest.approx(0.45, abs=1e-12) and da == pytest.approx(0.0, abs=1e-9)
    # C1 (h1 = 2): neither steps.
    ds, da = _join_steps(bezier.join_figure(JOIN, [1.0, 2.0]))
    assert ds == pytest.approx(0.0, abs=1e-12) and da == pytest.approx(0.0, abs=1e-9)
    # C0 but not G1 (Q1 lifted by 0.01): the direction steps by the engine's angle, counter-clockwise.
    bent = [q if i != 4 else [0.8, 0.61] for i, q in enumerate(JOIN)]
    f = bezier.join_figure(bent)
    assert _join_steps(f)[1] == pytest.approx(f["angle_deg"], abs=1e-9)
    assert f["angle_deg"] == pytest.approx(1.909152432996, abs=1e-9)
    # A zero-length handle (P2 = S): the speed falls to 0 at the join; the direction stays finite.
    zero = [q if i != 2 else [0.5, 0.6] for i, q in enumerate(JOIN)]
    f = bezier.join_figure(zero)
    m = len(f["u"]) // 2
    assert f["speed"][m - 1] == 0.0 and np.isfinite(f["direction_deg"]).all()


# --------------------------------------------------------------------------- the cubic quarter circle


def _dense_radial_error(kappa, n=400_001):
    """r(t) - 1 on a dense grid, through bezier.evaluate (an oracle independent of the root finding)."""
    xy = bezier.evaluate([[1, 0], [1, kappa], [kappa, 1], [0, 1]], np.linspace(0, 1, n))
    return np.hypot(xy[:, 0], xy[:, 1]) - 1


@pytest.mark.oracle  # sympy / scipy
def test_circle_midpoint_kappa_puts_the_midpoint_on_the_circle():
    # sympy: B(1/2) = ((4 + 3k) / 8)(1, 1) has length 1 exactly when k = 4 (sqrt 2 - 1) / 3.
    import sympy as sp

    k = sp.symbols("k", positive=True)
    sol = sp.solve(sp.Eq(2 * ((4 + 3 * k) / 8) ** 2, 1), k)
    assert sol == [sp.Rational(4, 3) * (sp.sqrt(2) - 1)]
    assert bezier.KAPPA_MIDPOINT == pytest.approx(float(sol[0]), abs=2 * np.finfo(float).eps)
    f = bezier.circle_figure()
    assert abs(f["error_at_half"]) < 1e-15
    # Every point is on or outside the circle; the largest error is 2.7253e-4.
    e = _dense_radial_error(bezier.KAPPA_MIDPOINT)
    assert e.min() > -1e-15 and f["min_error"] > -1e-15
    assert f["max_error"] == pytest.approx(e.max(), abs=1e-12)
    assert f["max_error"] == pytest.approx(2.7253e-4, abs=5e-9)


@pytest.mark.oracle  # sympy / scipy
def test_circle_minimax_kappa_is_the_smallest_max_error():
    # scipy: minimize the largest |r(t) - 1| on a dense grid over kappa; the engine's constant
    # agrees, its error equioscillates (+e, -e), and it beats the midpoint choice.
    from scipy.optimize import minimize_scalar

    t = np.linspace(0, 1, 20_001)
    basis = np.stack([(1 - t) ** 3, 3 * (1 - t) ** 2 * t, 3 * (1 - t) * t**2, t**3])

    def worst(k):
        xy = basis.T @ np.array([[1, 0], [1, k], [k, 1], [0, 1]])
        return np.abs(np.hypot(xy[:, 0], xy[:, 1]) - 1).max()

    best = minimize_scalar(worst, bounds=(0.55, 0.553), method="bounded", options={"xatol": 1e-12})
    assert bezier.KAPPA_MINIMAX == pytest.approx(best.x, abs=1e-7)
    f = bezier.circle_figure(bezier.KAPPA_MINIMAX)
    assert f["max_error"] == pytest.approx(-f["min_error"], rel=1e-9)
    assert f["max_abs_error"] == pytest.approx(1.9608e-4, abs=5e-9)
    e = _dense_radial_error(bezier.KAPPA_MINIMAX)
    assert f["max_error"] == pytest.approx(e.max(), abs=1e-12) and f["min_error"] == pytest.approx(e.min(), abs=1e-12)
    # The chapter: "about 28% less" than the midpoint choice's 2.725e-4; both well below a pixel
    # on a circle of radius 1000 px (0.27 px and 0.20 px).
    mid = bezier.circle_figure(bezier.KAPPA_MIDPOINT)["max_abs_error"]
    assert round(1 - f["max_abs_error"] / mid, 2) == 0.28
    assert round(1000 * mid, 2) == 0.27 and round(1000 * f["max_abs_error"], 2) == 0.2
    for k in (bezier.KAPPA_MINIMAX - 1e-6, bezier.KAPPA_MINIMAX + 1e-6, bezier.KAPPA_MIDPOINT):
        assert bezier.circle_figure(k)["max_abs_error"] > f["max_abs_error"]


@settings(max_examples=30, deadline=None)
@given(st.floats(0.5, 0.6))
def test_circle_figure_samples_and_extremes(k):
    f = bezier.circle_figure(k, samples=65)
    np.testing.assert_allclose(f["curve"], bezier.evaluate(f["points"], f["ts"]), rtol=0, atol=1e-15)
    np.testing.assert_allclose(f["error"], np.hypot(*f["curve"].T) - 1, rtol=0, atol=1e-15)
    np.testing.assert_allclose(np.hypot(*f["arc"].T), 1, atol=1e-15)
    # The exact extremes bound every sample and are reached on a dense grid.
    e = _dense_radial_error(k, 100_001)
    assert f["min_error"] - 1e-15 <= f["error"].min() and f["error"].max() <= f["max_error"] + 1e-15
    assert f["max_error"] == pytest.approx(e.max(), abs=1e-10) and f["min_error"] == pytest.approx(e.min(), abs=1e-10)
    lo, hi = f["error_range"]
    assert lo == -hi and hi >= f["max_abs_error"]
    np.testing.assert_allclose(f["error_e4"], 1e4 * f["error"], rtol=1e-15, atol=0)
    np.testing.assert_allclose(f["range_e4"], 1e4 * f["error_range"], rtol=1e-15, atol=0)
    np.testing.assert_allclose(f["extremes_e4"], 1e4 * np.array([f["max_abs_error"], f["max_error"], f["min_error"], f["error_at_half"]]), rtol=1e-15, atol=0)


@pytest.mark.parametrize(("args", "message"), [((0.4,), "kappa: must be in [0.5, 0.6]"), ((float("nan"),), "kappa: "), ((0.55, 1), "samples: must be in [2, 4096]")])
def test_circle_figure_refuses_bad_input(args, message):
    with pytest.raises(ValueError, match="^" + re.escape(message)):
        bezier.circle_figure(*args)
