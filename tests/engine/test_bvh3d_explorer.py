"""Tests of the 3D BVH figure's engine side: casteljau.spatial.bvh3d.explorer and camera.pick_ray.

Oracles: an independent brute-force Möller–Trumbore over every triangle (written here, not the
engine's kernel), trimesh's ray query (``trimesh.ray.ray_triangle``) and trimesh's mesh checks
(watertight, outward winding) for the closed meshes; camera.orbit's projection for pick_ray.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from casteljau.raster import camera
from casteljau.registry import call
from casteljau.spatial import bvh, bvh3d
from hypothesis import given, settings
from hypothesis import strategies as st

ASPECT = bvh3d.CANVAS[0] / bvh3d.CANVAS[1]


def brute_force(tri: np.ndarray, o: np.ndarray, d: np.ndarray) -> tuple[int, float]:
    """Closest hit of one ray over every triangle (Möller–Trumbore, two-sided), ties to the smallest index."""
    e1, e2 = tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]
    p = np.cross(d, e2)
    det = np.einsum("ij,ij->i", e1, p)
    ok = np.abs(det) > 1e-15
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    s = o - tri[:, 0]
    u = np.einsum("ij,ij->i", s, p) * inv
    qv = np.cross(s, e1)
    v = (qv @ d) * inv
    t = np.einsum("ij,ij->i", e2, qv) * inv
    hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t >= 0)
    if not hit.any():
        return -1, -1.0
    tt = np.where(hit, t, np.inf)
    return int(np.argmin(tt)), float(tt.min())


def rays(rng: np.random.Generator, n: int) -> tuple[np.ndarray, np.ndarray]:
    o = rng.normal(size=(n, 3))
    o = 2.0 * o / np.linalg.norm(o, axis=1, keepdims=True)
    d = rng.uniform(-0.5, 0.5, (n, 3)) - o
    return o, d / np.linalg.norm(d, axis=1, keepdims=True)


@pytest.mark.parametrize("mesh", bvh3d.MESHES)
@pytest.mark.parametrize("method", ["sah", "median"])
def test_hit_and_counts_equal_brute_force(mesh, method):
    tri = bvh3d.mesh_triangles(mesh)
    o, d = rays(np.random.default_rng(len(mesh)), 40)
    hits = 0
    for leaf in (1, 3):
        for i in range(o.shape[0]):
            f = bvh3d.explorer(o[i], d[i], mesh=mesh, method=method, leaf_size=leaf, depth=2)
            idx, t = brute_force(tri, o[i], d[i])
            assert f["hit"] == (idx >= 0)
            if f["hit"]:
                hits += 1
                assert abs(f["hit_t"] - t) <= 1e-9
                # the same triangle, or another one at the same distance (an edge or a vertex)
                assert f["hit_index"] == idx or abs(brute_force(tri[[f["hit_index"]]], o[i], d[i])[1] - t) <= 1e-9
                assert np.allclose(f["hit_point"], o[i] + t * d[i], atol=1e-12)
                assert f["tested"][f["hit_index"]]
                assert len(f["indices_hit"]) == 3 and f["hit_points"].shape == (1, 3)
            else:
                assert f["hit_index"] == -1 and len(f["indices_hit"]) == 0 and f["hit_points"].shape == (0, 3)
            assert f["brute_force_tests"] == f["triangle_count"] == tri.shape[0]
            assert f["primitive_tests"] == int(f["tested"].sum()) <= tri.shape[0]
            assert f["nodes_visited"] == int(f["visited"].sum())
            # the three index buffers split the triangles
            idx_all = np.concatenate([f["indices_rest"], f["indices_tested"], f["indices_hit"]])
            assert np.array_equal(np.sort(idx_all), np.arange(3 * tri.shape[0]))
    assert hits > 10


def test_rays_aimed_at_vertices_can_slip_through():
    # docs/spatial.md, pitfalls in 3D: the wave grid is a height field, so a ray from above aimed at one of its
    # 121 interior vertices must stop at that vertex or before it. Straight down, all do; slanting, rounding in
    # Möller–Trumbore (not watertight) lets 6 of them through the crack at the vertex.
    tri = bvh3d.mesh_triangles("wave")
    verts = np.unique(tri.reshape(-1, 3), axis=0)
    inner = verts[(np.abs(verts[:, 0]) < 0.49) & (np.abs(verts[:, 1]) < 0.49)]
    assert len(inner) == 121
    down = [bvh3d.explorer(v + [0, 0, 1], [0, 0, -1], mesh="wave") for v in inner]
    assert all(f["hit"] and f["hit_t"] <= 1 + 1e-9 for f in down)
    slant = [bvh3d.explorer(v + [0.3, 0.2, 1.5], [-0.3, -0.2, -1.5], mesh="wave") for v in inner]
    reach = float(np.linalg.norm([0.3, 0.2, 1.5]))
    assert all(f["hit_t"] <= reach + 1e-9 for f in slant if f["hit"])
    assert sum(not f["hit"] for f in slant) == 6


@pytest.mark.oracle
@pytest.mark.parametrize("mesh", bvh3d.MESHES)
def test_hits_agree_with_trimesh_ray(mesh):
    import trimesh
    from trimesh.ray.ray_triangle import RayMeshIntersector

    tri = bvh3d.mesh_triangles(mesh)
    tm = trimesh.Trimesh(vertices=tri.reshape(-1, 3), faces=np.arange(3 * tri.shape[0]).reshape(-1, 3), process=False)
    o, d = rays(np.random.default_rng(7), 60)
    idx_tri, idx_ray, loc = RayMeshIntersector(tm).intersects_id(o, d, multiple_hits=False, return_locations=True)
    got = [bvh3d.explorer(o[i], d[i], mesh=mesh) for i in range(o.shape[0])]
    assert sorted(idx_ray.tolist()) == [i for i, f in enumerate(got) if f["hit"]]
    for t_idx, r, p in zip(idx_tri, idx_ray, loc, strict=True):
        f = got[r]
        assert np.allclose(f["hit_point"], p, atol=1e-9)
        assert f["hit_index"] == t_idx or np.isclose(brute_force(tri[[t_idx]], o[r], d[r])[1], f["hit_t"], atol=1e-9)


@pytest.mark.oracle
@pytest.mark.parametrize("mesh", ["sphere", "torus"])
def test_closed_meshes_are_watertight_and_wound_outward(mesh):
    import trimesh

    tri = bvh3d.mesh_triangles(mesh)
    tm = trimesh.Trimesh(vertices=tri.reshape(-1, 3), faces=np.arange(3 * tri.shape[0]).reshape(-1, 3))  # merges corners
    assert tm.is_watertight and tm.is_winding_consistent and tm.volume > 0
    want = {"sphere": 4 / 3 * math.pi * 0.45**3, "torus": 2 * math.pi**2 * 0.34 * 0.14**2}[mesh]
    assert 0.85 * want < tm.volume < want  # an inscribed polyhedron, a little smaller than the smooth solid


def test_wave_mesh_is_the_mesh_chapters_grid():
    from casteljau.modeling import mesh

    f = mesh.figure(12, 12, amplitude=0.25, height="wave")
    tri = bvh3d.mesh_triangles("wave")
    want = np.asarray(f["positions"], float)[np.asarray(f["indices"]).reshape(-1, 3)]
    assert np.array_equal(tri, want)  # already counter-clockwise from +z: nothing flipped
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    assert np.all(n[:, 2] > 0)


@pytest.mark.parametrize("mesh", bvh3d.MESHES)
@pytest.mark.parametrize("depth", [0, 1, 3, 9, 16])
def test_shown_boxes_cover_every_triangle_once(mesh, depth):
    # the boxes of depth d and the shallower leaves: each triangle lies in exactly one of them
    f = bvh3d.explorer([0, 0, 2], [0, 0, -1], mesh=mesh, leaf_size=2, depth=depth)
    tree = bvh.build(bvh3d.mesh_triangles(mesh), leaf_size=2)
    shown = np.flatnonzero(f["shown"])
    held = np.concatenate([tree.order[tree.first[i] : tree.first[i] + tree.count[i]] for i in shown])
    assert np.array_equal(np.sort(held), np.arange(f["triangle_count"]))
    assert f["shown_count"] == shown.size
    n_visited = int((f["shown"] & f["visited"]).sum())
    assert f["visited_shown"] == n_visited
    assert f["visited_lines"].shape == (24 * n_visited, 3)
    assert f["box_lines"].shape == (24 * (shown.size - n_visited), 3)
    # visited nodes form a path-closed set: every visited node's parent was visited
    v = np.flatnonzero(f["visited"])
    assert np.all(f["visited"][tree.parent[v[v > 0]]])


def test_box_lines_are_the_twelve_edges():
    lines = bvh3d._box_lines(np.array([[0.0, 0, 0]]), np.array([[1.0, 2, 3]])).reshape(12, 2, 3)
    length = np.linalg.norm(lines[:, 1] - lines[:, 0], axis=1)
    assert sorted(length.tolist()) == [1.0] * 4 + [2.0] * 4 + [3.0] * 4
    assert len({tuple(p) for p in lines.reshape(-1, 3).tolist()}) == 8


def test_known_answer_pole_of_the_sphere():
    # straight down onto the icosphere's north pole (a vertex of the twice-subdivided icosahedron, radius 0.45)
    f = bvh3d.explorer([0, 0, 1], [0, 0, -2], mesh="sphere")
    assert f["hit"] and math.isclose(f["hit_t"], 0.55, abs_tol=1e-12)
    assert np.allclose(f["hit_point"], [0, 0, 0.45], atol=1e-12)
    f = bvh3d.explorer([0, 0, 1], [0, 0, 1], mesh="sphere")  # away from it: a miss, the ray drawn REACH long
    assert not f["hit"] and f["hit_t"] == -1 and np.allclose(f["ray_line"][1], [0, 0, 1 + bvh3d.REACH])


def test_known_answer_torus_hole():
    # down through the torus's hole: nothing to hit; down onto the tube's top at (0.34, 0, 0.14), a vertex
    # (the 12 sides put one at the tube angle pi/2): the hit is 1 - 0.14 below the start
    assert not bvh3d.explorer([0, 0, 1], [0, 0, -1], mesh="torus")["hit"]
    f = bvh3d.explorer([0.34, 0, 1], [0, 0, -1], mesh="torus")
    assert f["hit"] and math.isclose(f["hit_t"], 0.86, abs_tol=1e-12)


@settings(max_examples=60, deadline=None)
@given(st.floats(-1, 1), st.floats(-1, 1), st.floats(-3, 3), st.floats(-1.5, 1.5), st.floats(0.8, 6), st.floats(0.3, 2.0))
def test_pick_ray_projects_back_to_the_picked_point(x, y, yaw, pitch, distance, fovy):
    r = camera.pick_ray(x, y, yaw, pitch, distance, fovy=fovy, aspect=ASPECT)
    cam = camera.orbit(yaw, pitch, distance, fovy=fovy, aspect=ASPECT)
    assert np.allclose(r["origin"], cam["eye"], atol=1e-12)
    assert math.isclose(np.linalg.norm(r["direction"]), 1.0, rel_tol=1e-12)
    for t in (0.5, 3.0):
        clip = cam["view_proj"] @ np.r_[r["origin"] + t * r["direction"], 1.0]
        assert clip[3] > 0
        assert np.allclose(clip[:2] / clip[3], [x, y], atol=1e-9)


def test_pick_ray_through_the_centre_hits_what_the_camera_looks_at():
    # the default camera's centre ray meets the wave grid near the origin, where the orbit camera looks
    r = camera.pick_ray(0, 0, -0.6, 0.75, 1.9, aspect=ASPECT)
    f = bvh3d.explorer(r["origin"], r["direction"], cursor=[0, 0])
    assert f["hit"] and np.linalg.norm(f["hit_point"][:2]) < 0.2


@pytest.mark.parametrize(
    ("args", "message"),
    [
        ({"direction": [0, 0, 0]}, "direction: must be a non-zero vector"),
        ({"direction": [0, 0]}, "direction: "),
        ({"origin": [0, 0, float("nan")]}, "origin: "),
        ({"origin": [0, 0, 1000]}, "origin: "),
        ({"mesh": "cube"}, "mesh: "),
        ({"method": "middle"}, "method: "),
        ({"leaf_size": 0}, "leaf_size: "),
        ({"leaf_size": 9}, "leaf_size: "),
        ({"depth": 17}, "depth: "),
        ({"depth": 1.5}, "depth: "),
        ({"cursor": [1.5, 0]}, "cursor: "),
        ({"pitch": 2.0}, "pitch: "),
        ({"distance": 0.1}, "distance: "),
    ],
)
def test_bad_input_names_the_argument(args, message):
    good = {"origin": [0, 0, 1], "direction": [0, 0, -1]}
    with pytest.raises(ValueError, match=f"^{message}"):
        call("bvh3d.explorer", {**good, **args})
    with pytest.raises(ValueError, match=f"^{message}"):
        bvh3d.explorer(**{**good, **args})


@pytest.mark.parametrize(("args", "message"), [({"x": 1.5}, "x: "), ({"pitch": 1.6}, "pitch: "), ({"distance": 0}, "distance: ")])
def test_pick_ray_bad_input(args, message):
    with pytest.raises(ValueError, match=f"^{message}"):
        call("camera.pick_ray", {"x": 0, "y": 0, "yaw": 0, "pitch": 0, "distance": 2, **args})
