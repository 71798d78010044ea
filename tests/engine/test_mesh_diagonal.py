"""Tests of the diagonal choice of casteljau.modeling.mesh.grid and of normal_error / preset_normals.

Oracles: the quad's four corners (which diagonal each triangle pair shares), signed areas, the flat
grid, sympy's derivatives of the presets, and the wave's exact normal computed here independently
(as test_mesh.py's convergence test does).
"""

from __future__ import annotations

import re

import numpy as np
import pytest
from casteljau.modeling import mesh
from hypothesis import given, settings
from hypothesis import strategies as st

sizes = st.integers(1, 16)


def test_flipped_faces_known_answer_both_windings():
    # 1 x 1 grid: a=0, b=1, c=2, d=3; fixed shares b-c, flipped shares a-d
    assert mesh.grid(1, 1, winding="ccw").faces.tolist() == [[0, 1, 2], [1, 3, 2]]
    assert mesh.grid(1, 1, winding="ccw", diagonal="flipped").faces.tolist() == [[0, 1, 3], [0, 3, 2]]
    assert mesh.grid(1, 1, winding="cw", diagonal="flipped").faces.tolist() == [[0, 3, 1], [0, 2, 3]]
    g = mesh.grid(2, 2, winding="ccw", diagonal="alternate")  # quads 1 and 2 ((1,0), (0,1)) are flipped
    shared = [sorted(set(g.faces[2 * q]) & set(g.faces[2 * q + 1])) for q in range(4)]
    assert shared == [[1, 3], [1, 5], [3, 7], [5, 7]]


@settings(max_examples=60, deadline=None)
@given(sizes, sizes, st.sampled_from(mesh.WINDINGS), st.sampled_from(mesh.DIAGONALS), st.sampled_from(mesh.HEIGHT_PRESETS))
def test_every_diagonal_keeps_the_winding_and_covers_each_quad(x, y, winding, diagonal, preset):
    g = mesh.grid(x, y, winding=winding, diagonal=diagonal, height_fn=preset, amplitude=0.4)
    ref = mesh.grid(x, y, winding=winding, height_fn=preset, amplitude=0.4)
    areas = mesh.signed_areas(g)
    np.testing.assert_allclose(np.abs(areas), 0.5 / (x * y), rtol=1e-12)
    assert np.all(areas < 0) if winding == "cw" else np.all(areas > 0)
    # each quad's two triangles use its four corners, as the fixed cut does
    quads = g.faces.reshape(-1, 6)
    ref_quads = ref.faces.reshape(-1, 6)
    assert all(set(q) == set(r) for q, r in zip(quads.tolist(), ref_quads.tolist(), strict=True))
    assert len(mesh.wire_edges(g)) == len(mesh.wire_edges(ref))
    assert np.all(np.sum(g.normals * [0, 0, 1], axis=1) > 0)


def test_shorter_takes_the_shorter_diagonal():
    # heights in vertex order a, b (row 0), c, d (row 1)
    ridge = np.array([[0.0, 1.0], [1.0, 0.0]])  # b and c raised: both diagonals level, a tie keeps b-c
    g = mesh.grid(1, 1, winding="ccw", height_fn=ridge, diagonal="shorter")
    assert sorted(set(g.faces[0]) & set(g.faces[1])) == [1, 2]
    tilted = np.array([[0.0, 1.0], [0.0, 0.0]])  # b raised: b-c climbs, a-d stays level and is shorter
    g = mesh.grid(1, 1, winding="ccw", height_fn=tilted, diagonal="shorter")
    assert sorted(set(g.faces[0]) & set(g.faces[1])) == [0, 3]
    tilted = np.array([[1.0, 0.0], [0.0, 0.0]])  # a raised: a-d climbs, b-c is cut
    g = mesh.grid(1, 1, winding="ccw", height_fn=tilted, diagonal="shorter")
    assert sorted(set(g.faces[0]) & set(g.faces[1])) == [1, 2]
    flat = mesh.grid(3, 3, diagonal="shorter")  # square cells: every tie keeps the notes' cut
    np.testing.assert_array_equal(flat.faces, mesh.grid(3, 3).faces)


@pytest.mark.oracle
@pytest.mark.parametrize("preset", mesh.HEIGHT_PRESETS)
def test_preset_normals_against_sympy(preset):
    import sympy as sp

    u, v, a = sp.symbols("u v A")
    z = {"flat": 0 * u, "wave": a * sp.sin(2 * sp.pi * u) * sp.cos(2 * sp.pi * v),
         "bump": a * sp.exp(-((u - sp.Rational(1, 2)) ** 2 + (v - sp.Rational(1, 2)) ** 2) / (2 * sp.Rational(1, 5) ** 2)),
         "saddle": a * ((2 * u - 1) ** 2 - (2 * v - 1) ** 2)}[preset]
    n = sp.Matrix([-sp.diff(z, u), -sp.diff(z, v), 1])
    f = sp.lambdify((u, v, a), list(n / n.norm()), "numpy")
    uu, vv = np.meshgrid(np.linspace(0, 1, 7), np.linspace(0, 1, 5))
    want = np.stack([np.broadcast_to(c, uu.shape) for c in f(uu, vv, 0.3)], axis=-1)
    np.testing.assert_allclose(mesh.preset_normals(preset, uu, vv, 0.3), want, atol=1e-12)
    # the grid's heights are the same function
    np.testing.assert_allclose(mesh.height_preset(preset, uu, vv, 0.3), sp.lambdify((u, v, a), z, "numpy")(uu, vv, 0.3) + 0 * uu, atol=1e-12)


@pytest.mark.parametrize("diagonal", mesh.DIAGONALS)
def test_normal_error_against_an_independent_count(diagonal):
    n, amp = 12, 0.25
    g = mesh.grid(n, n, winding="ccw", height_fn="wave", amplitude=amp, diagonal=diagonal)
    u, v = g.uvs[:, 0], g.uvs[:, 1]
    k = 2 * np.pi
    want = np.stack([-amp * k * np.cos(k * u) * np.cos(k * v), amp * k * np.sin(k * u) * np.sin(k * v), np.ones_like(u)], axis=1)
    want /= np.linalg.norm(want, axis=1, keepdims=True)
    ang = np.degrees(np.arccos(np.clip(np.sum(g.normals * want, axis=1), -1, 1)))
    e = mesh.normal_error(n, n, "wave", amp, diagonal)
    assert e["max_deg"] == pytest.approx(ang.max(), abs=1e-6)
    assert e["interior_max_deg"] == pytest.approx(ang.reshape(n + 1, n + 1)[1:-1, 1:-1].max(), abs=1e-6)
    assert e["mean_deg"] == pytest.approx(ang.mean(), abs=1e-6)
    assert ang[e["argmax"]] == pytest.approx(ang.max(), abs=1e-6)  # one of the (symmetric) worst vertices


def test_fixed_and_alternate_converge_at_second_order_shorter_at_first():
    def inner(n, d):
        return mesh.normal_error(n, n, diagonal=d)["interior_max_deg"]

    for d in ("fixed", "flipped", "alternate"):
        assert inner(32, d) < inner(16, d) / 3.5 and inner(64, d) < inner(32, d) / 3.5
    # the shorter diagonal follows the surface, so neighbouring quads are cut differently and a
    # vertex's triangles are no longer symmetric about it: the error only halves
    r1, r2 = inner(16, "shorter") / inner(32, "shorter"), inner(32, "shorter") / inner(64, "shorter")
    assert 1.5 < r1 < 2.5 and 1.5 < r2 < 2.5


def test_chapter_diagonal_numbers():
    fixed = {n: mesh.normal_error(n, n, diagonal="fixed") for n in (8, 16, 32, 64)}
    assert [round(fixed[n]["interior_max_deg"], 2) for n in (8, 16, 32, 64)] == [9.18, 2.23, 0.55, 0.14]
    assert [round(fixed[n]["max_deg"], 1) for n in (8, 16, 32, 64)] == [28.6, 17.3, 9.1, 4.6]  # the border: first order
    assert round(mesh.normal_error(8, 8, diagonal="flipped")["interior_max_deg"], 2) == 9.18  # the wave is symmetric
    assert round(mesh.normal_error(8, 8, diagonal="alternate")["interior_max_deg"], 2) == 7.52
    assert round(mesh.normal_error(64, 64, diagonal="shorter")["interior_max_deg"], 2) == 2.90
    # the cut changes the shape: at a quad's centre the two cuts differ by up to A / 4 on the 8 x 8 wave
    assert fixed[8]["diagonal_gap"] == pytest.approx(0.0625, abs=1e-12)


def test_diagonal_bad_input():
    with pytest.raises(ValueError, match="^" + re.escape("diagonal: unknown value 'x'; valid values are 'fixed', 'flipped', 'alternate', 'shorter'")):
        mesh.grid(2, 2, diagonal="x")
    with pytest.raises(ValueError, match="^diagonal: "):
        mesh.normal_error(2, 2, diagonal="both")
