"""Tests of casteljau.modeling.mesh's cylinder, tangents and seam figure: the UV seam and tangent space.

Oracles: the analytic cylinder (normal (cos phi, sin phi, 0), tangent dP/du along (-sin phi, cos phi, 0),
bitangent dP/dv = +z, so w = +1), the flat grid (T = +x, w = +1; mirrored u gives T = -x, w = -1),
trimesh's vertex_normals of the welded tube (angle-weighted, so they agree with area weighting
wherever a vertex's triangles are symmetric about it) and Lengyel's per-triangle formula solved
independently (numpy.linalg.lstsq on the 2 x 2 system e = dP/du du + dP/dv dv).
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from casteljau.modeling import mesh
from casteljau.registry import call_json
from hypothesis import given, settings
from hypothesis import strategies as st

around = st.integers(3, 40)
along = st.integers(1, 12)


def _radial(positions: np.ndarray) -> np.ndarray:
    phi = np.arctan2(positions[:, 1], positions[:, 0])
    return np.stack([np.cos(phi), np.sin(phi), np.zeros_like(phi)], axis=1)


def _inner_rows(x: int, y: int) -> np.ndarray:
    """Vertex ids of the rows strictly between the two rims."""
    return np.arange((x + 1), y * (x + 1))


# --------------------------------------------------------------------------- the seam


@settings(max_examples=40, deadline=None)
@given(around, along)
def test_seam_copies_share_positions_not_uvs(x, y):
    c = mesh.cylinder(x, y)
    lo, hi = c["seam"]
    assert c["vertex_count"] == (x + 1) * (y + 1) and c["shared_vertex_count"] == x * (y + 1)
    assert c["triangle_count"] == 2 * x * y
    np.testing.assert_array_equal(c["positions"][lo], c["positions"][hi])  # exactly the same place
    np.testing.assert_array_equal(c["uvs"][lo, 0], 0.0)
    np.testing.assert_array_equal(c["uvs"][hi, 0], 1.0)
    np.testing.assert_array_equal(c["uvs"][lo, 1], c["uvs"][hi, 1])
    # only the seam is duplicated: x (y + 1) distinct positions
    assert len(np.unique(c["positions"], axis=0)) == c["shared_vertex_count"]


@settings(max_examples=40, deadline=None)
@given(around, along)
def test_unwelded_seam_copies_turn_by_half_a_quad_each_way(x, y):
    c = mesh.cylinder(x, y)
    lo, hi = c["seam"]
    half = math.pi / x
    # each copy gets its own column's face normal: at +-180/x degrees from the radial +x
    np.testing.assert_allclose(c["normals"][lo], np.tile([math.cos(half), math.sin(half), 0.0], (y + 1, 1)), atol=1e-12)
    np.testing.assert_allclose(c["normals"][hi], np.tile([math.cos(half), -math.sin(half), 0.0], (y + 1, 1)), atol=1e-12)
    assert c["seam_angle_deg"] == pytest.approx(360.0 / x, abs=1e-9)


@settings(max_examples=40, deadline=None)
@given(around, st.integers(2, 12), st.booleans())
def test_inner_rows_match_the_analytic_normal_when_welded(x, y, weld):
    c = mesh.cylinder(x, y, radius=1.3, length=2.0, weld=weld)
    inner = _inner_rows(x, y)
    off_seam = inner[inner % (x + 1) % x != 0] if not weld else inner
    np.testing.assert_allclose(c["normals"][off_seam], _radial(c["positions"][off_seam]), atol=1e-12)
    if weld:
        assert c["seam_angle_deg"] == pytest.approx(0.0, abs=1e-9)


@pytest.mark.parametrize("x", [3, 8, 17])
def test_welded_normals_against_trimesh(x):
    import trimesh

    y = 4
    c = mesh.cylinder(x, y, weld=True)
    remap = np.arange(c["vertex_count"])
    remap[x :: x + 1] = remap[0 :: x + 1]  # the welded tube: each u = 1 copy replaced by its u = 0 twin
    tm = trimesh.Trimesh(c["positions"], remap[c["indices"]], process=False)
    inner = _inner_rows(x, y)
    np.testing.assert_allclose(c["normals"][inner], tm.vertex_normals[remap[inner]], atol=1e-12)
    # the rims: trimesh weights by corner angle (radial there); area weighting counts the rim vertex's
    # two triangles of the quad before it and one of the quad after: turned by atan(tan(pi/x)/3)
    rim = np.arange(x)
    np.testing.assert_allclose(tm.vertex_normals[rim], _radial(c["positions"][rim]), atol=1e-12)
    cos = np.sum(c["normals"][rim] * tm.vertex_normals[rim], axis=1)
    np.testing.assert_allclose(np.arccos(np.clip(cos, -1, 1)), math.atan(math.tan(math.pi / x) / 3), atol=1e-9)


def test_chapter_seam_numbers_8_by_4():
    c, w = mesh.cylinder(8, 4), mesh.cylinder(8, 4, weld=True)
    assert (c["vertex_count"], c["shared_vertex_count"], c["triangle_count"]) == (45, 40, 64)
    assert c["seam_angle_deg"] == pytest.approx(45.0, abs=1e-12)
    assert w["seam_angle_deg"] == pytest.approx(0.0, abs=1e-9)
    # each unwelded copy is 22.5 degrees off the true normal; welded, the inner seam vertices are exact
    lo = c["seam"][0]
    assert math.degrees(math.acos(c["normals"][lo[2], 0])) == pytest.approx(22.5, abs=1e-9)
    assert math.degrees(math.acos(min(1.0, w["normals"][lo[2], 0]))) == pytest.approx(0.0, abs=1e-6)
    # the rim's tilt from area weighting
    assert math.degrees(math.atan(math.tan(math.pi / 8) / 3)) == pytest.approx(7.86, abs=0.005)
    rim_tilt = math.degrees(math.acos(w["normals"][0, 0]))
    assert rim_tilt == pytest.approx(7.86, abs=0.005)


# --------------------------------------------------------------------------- tangents


@settings(max_examples=30, deadline=None)
@given(st.integers(1, 12), st.integers(1, 12), st.sampled_from(mesh.WINDINGS), st.sampled_from(["wave", "bump", "saddle"]))
def test_tangents_of_grids_are_unit_perpendicular_and_right_handed(x, y, winding, preset):
    g = mesh.grid(x, y, winding=winding, height_fn=preset, amplitude=0.3)
    t = mesh.tangents(g.vertices, g.normals, g.uvs, g.faces)
    np.testing.assert_allclose(np.linalg.norm(t[:, :3], axis=1), 1.0, atol=1e-12)
    np.testing.assert_allclose(np.sum(t[:, :3] * g.normals, axis=1), 0.0, atol=1e-12)
    np.testing.assert_array_equal(t[:, 3], 1.0)  # u along +x, v along +y: never mirrored
    assert np.all(t[:, 0] > 0.0)  # T runs with +x, the direction u grows in


@pytest.mark.parametrize("winding", mesh.WINDINGS)
def test_flat_grid_tangent_is_plus_x_and_mirrored_u_flips_w(winding):
    g = mesh.grid(4, 3, winding=winding)
    t = mesh.tangents(g.vertices, g.normals, g.uvs, g.faces)
    np.testing.assert_allclose(t, np.tile([1.0, 0.0, 0.0, 1.0], (g.vertex_count, 1)), atol=1e-12)
    mirrored = g.uvs * [-1.0, 1.0] + [1.0, 0.0]
    m = mesh.tangents(g.vertices, g.normals, mirrored, g.faces)
    np.testing.assert_allclose(m, np.tile([-1.0, 0.0, 0.0, -1.0], (g.vertex_count, 1)), atol=1e-12)
    # B = w (N x T) is +y both times: the bitangent follows v, which was not mirrored
    for tt in (t, m):
        np.testing.assert_allclose(tt[:, 3:] * np.cross(g.normals, tt[:, :3]), np.tile([0.0, 1.0, 0.0], (g.vertex_count, 1)), atol=1e-12)


@settings(max_examples=30, deadline=None)
@given(st.integers(4, 40), st.integers(2, 10))
def test_cylinder_tangents_follow_d_du(x, y):
    w = mesh.cylinder(x, y, weld=True)
    t = w["tangents"]
    inner = _inner_rows(x, y)
    phi = np.arctan2(w["positions"][inner, 1], w["positions"][inner, 0])
    np.testing.assert_allclose(t[inner, :3], np.stack([-np.sin(phi), np.cos(phi), 0 * phi], axis=1), atol=1e-12)
    np.testing.assert_array_equal(t[:, 3], 1.0)  # N x T = +z = dP/dv: right-handed everywhere
    # welded, the two copies' frames coincide on every row, rims included (all chords are horizontal)
    lo, hi = w["seam"]
    np.testing.assert_allclose(t[lo], t[hi], atol=1e-12)
    # unwelded, a seam copy's tangent is its own column's chord direction (perpendicular to its face normal)
    c = mesh.cylinder(x, y)
    lo, hi = c["seam"]
    h = math.pi / x
    np.testing.assert_allclose(c["tangents"][lo, :3], np.tile([-math.sin(h), math.cos(h), 0.0], (y + 1, 1)), atol=1e-12)
    np.testing.assert_allclose(c["tangents"][hi, :3], np.tile([math.sin(h), math.cos(h), 0.0], (y + 1, 1)), atol=1e-12)


def test_the_prism_s_welded_top_corner_has_no_usable_tangent():
    # x = 3 is the one case where a welded rim normal, turned by atan(tan(60 deg)/3) = 30 deg, lies along
    # the last column's dP/du (at 90 - 60 = 30 deg): Gram-Schmidt leaves nothing, and the kernel falls
    # back to some unit vector perpendicular to N (w then means nothing); every other vertex is exact
    w = mesh.cylinder(3, 2, weld=True)
    corner = w["seam"][1, -1]
    last_column_du = np.array([math.sin(math.pi / 3), math.cos(math.pi / 3), 0.0])  # chord from 240 to 360 deg
    assert abs(w["normals"][corner] @ last_column_du) == pytest.approx(1.0, abs=1e-12)
    assert abs(w["tangents"][corner, :3] @ w["normals"][corner]) < 1e-12
    others = np.delete(np.arange(w["vertex_count"]), corner)
    np.testing.assert_array_equal(w["tangents"][others, 3], 1.0)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.floats(-2, 2), min_size=15, max_size=15))
def test_one_triangle_against_a_least_squares_solve(xs):
    p = np.array(xs[:9]).reshape(3, 3)
    uv = np.array(xs[9:]).reshape(3, 2)
    e = np.array([p[1] - p[0], p[2] - p[0]])
    d = np.array([uv[1] - uv[0], uv[2] - uv[0]])
    n = np.cross(e[0], e[1])
    if abs(np.linalg.det(d)) < 1e-3 or np.linalg.norm(n) < 1e-3:
        return  # degenerate draws are covered by the fallback test
    dpdu, dpdv = np.linalg.solve(d, e)  # e_k = du_k dP/du + dv_k dP/dv
    n = n / np.linalg.norm(n)
    want = dpdu - n * (n @ dpdu)
    if np.linalg.norm(want) < 1e-3:
        return
    t = mesh.tangents(p, np.tile(n, (3, 1)), uv, [[0, 1, 2]])
    np.testing.assert_allclose(t[:, :3], np.tile(want / np.linalg.norm(want), (3, 1)), atol=1e-8)
    np.testing.assert_array_equal(t[:, 3], 1.0 if np.cross(n, want) @ dpdv > 0 else -1.0)


def test_tangent_fallback_without_uv_area():
    p = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
    n = [[0, 0, 1]] * 3
    t = mesh.tangents(p, n, [[0.5, 0.5]] * 3, [[0, 1, 2]])  # every UV the same: no dP/du
    np.testing.assert_allclose(np.linalg.norm(t[:, :3], axis=1), 1.0)
    np.testing.assert_allclose(t[:, :3] @ [0, 0, 1], 0.0, atol=1e-15)
    np.testing.assert_array_equal(np.abs(t[:, 3]), 1.0)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"positions": np.zeros((3, 2))}, "positions: "),
        ({"normals": [[0, 0, 1]] * 2}, "normals, uvs: need one per position (3), got 2 and 3"),
        ({"normals": [[0, 0, 0]] * 3}, "normals: every normal must be finite and non-zero"),
        ({"uvs": [[0, np.nan]] * 3}, "uvs: contains NaN or inf"),
        ({"faces": [[0, 1, 3]]}, "faces: indices must lie in [0, 2]"),
        ({"faces": [[0.0, 1.0, 2.0]]}, "faces: expected integer indices"),
        ({"faces": [0, 1, 2]}, "faces: expected shape (F, 3)"),
    ],
)
def test_tangents_bad_input(kwargs, message):
    args = {"positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "normals": [[0, 0, 1]] * 3, "uvs": [[0, 0], [1, 0], [0, 1]], "faces": [[0, 1, 2]]}
    with pytest.raises(ValueError, match="^" + re.escape(message)):
        mesh.tangents(**(args | kwargs))


# --------------------------------------------------------------------------- the figure's entry


@pytest.mark.parametrize("weld", [False, True])
def test_seam_figure_buffers(weld):
    f = mesh.seam_figure(8, 4, weld=weld, frame_length=0.1)
    c = mesh.cylinder(8, 4, weld=weld)
    v = c["vertex_count"]
    assert f["positions"].dtype == np.float32 and f["indices"].dtype == np.uint32
    assert f["indices"].shape == (3 * c["triangle_count"],)
    np.testing.assert_allclose(f["normals"], c["normals"], atol=1e-7)
    for key, direction in [("tangent_lines", c["tangents"][:, :3]), ("normal_lines", c["normals"]),
                           ("bitangent_lines", c["tangents"][:, 3:] * np.cross(c["normals"], c["tangents"][:, :3]))]:
        lines = f[key]
        assert lines.shape == (2 * v, 3)
        np.testing.assert_allclose(lines[0::2], c["positions"], atol=1e-7)
        np.testing.assert_allclose(lines[1::2] - lines[0::2], 0.1 * direction, atol=1e-6)
    seam = f["seam_lines"].reshape(-1, 2, 3)
    assert seam.shape == (4, 2, 3)
    np.testing.assert_allclose(seam[:, :, 0], 0.404, atol=1e-6)  # at +x, just outside the radius 0.4
    np.testing.assert_allclose(seam[:, :, 1], 0.0, atol=1e-7)
    assert f["seam_vertices"].tolist() == [0, 9, 18, 27, 36, 8, 17, 26, 35, 44]
    assert f["seam_angle_deg"] == pytest.approx(0.0 if weld else 45.0, abs=1e-9)
    assert np.all(f["handedness"] == 1.0)
    assert f["view"]["view_proj_gl"].shape == (16,) and f["view"]["labels"] == []
    assert np.linalg.norm(f["view"]["light"]) == pytest.approx(1.0)


def test_registry_calls_and_bad_input():
    out = call_json("mesh.cylinder", '{"x_size": 8, "y_size": 4, "weld": true}')
    assert out["vertex_count"] == 45 and out["seam_angle_deg"] < 1e-9
    out = call_json("mesh.seam_figure", '{"x_size": 5, "y_size": 2}')
    assert out["indices"]["__ndarray__"] == "uint32" and out["vertex_count"] == 18
    for args, message in [
        ('{"x_size": 2, "y_size": 4}', "x_size: must be in [3, 256], got 2"),
        ('{"x_size": 8, "y_size": 4, "weld": 1}', "weld: "),
        ('{"x_size": 8, "y_size": 4, "radius": 0}', "radius: must be in [1e-06, 1e+09]"),
    ]:
        with pytest.raises(ValueError, match="^" + re.escape(message)):
            call_json("mesh.cylinder", args)
    for args, message in [('{"x_size": 65}', "x_size: must be in [3, 64], got 65"), ('{"y_size": 0}', "y_size: must be in [1, 32], got 0"),
                          ('{"frame_length": -1}', "frame_length: must be in [0, 1]")]:
        with pytest.raises(ValueError, match="^" + re.escape(message)):
            call_json("mesh.seam_figure", args)
