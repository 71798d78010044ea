"""The 3D BVH figure (widgets/bvh3d) and the numbers docs/spatial.md states about it, recomputed.

CPython only (the Pyodide run does not mount widgets/): these read the figure's spec.json, so the
chapter's numbers are those of the figure's default ray and camera. The engine side of the figure
(bvh3d.explorer, camera.pick_ray: oracles, properties, bad input) is tested in tests/engine/test_bvh3d_explorer.py.
"""

from __future__ import annotations

import json
from pathlib import Path

from casteljau.raster import camera
from casteljau.spatial import bvh3d

_SPEC = json.loads((Path(__file__).resolve().parents[2] / "widgets" / "bvh3d" / "spec.json").read_text())
_F = _SPEC["fields"]
_W, _H = _SPEC["view"]["canvas"]


def _explore(ray=None, **kw):
    o, d = _F["ray"]["default"] if ray is None else ray
    args = {"mesh": _F["mesh"]["default"], "method": _F["method"]["default"], "leaf_size": _F["leaf"]["default"],
            "depth": _F["depth"]["default"], "yaw": _F["yaw"]["default"], "pitch": _F["pitch"]["default"],
            "distance": _F["distance"]["default"]}
    return bvh3d.explorer(o, d, **{**args, **kw})


def _counts(f):
    return f["nodes_visited"], f["bounds_tests"], f["primitive_tests"]


def test_spec_and_engine_agree_on_the_canvas_and_camera():
    assert tuple(_SPEC["view"]["canvas"]) == bvh3d.CANVAS
    assert _SPEC["fields"]["mesh"]["options"] == list(bvh3d.MESHES)
    assert _SPEC["fields"]["depth"]["range"][1] == bvh3d.MAX_SHOWN_DEPTH


def test_chapter_default_ray_counts():
    # docs/spatial.md, the default state: the wave grid (288 triangles), SAH with leaves of 2: 303 nodes, 8 deep;
    # the ray visits 14 nodes, 27 box tests, 2 triangle tests, hits triangle 133 at 1.618. Median: same counts;
    # SAH costs 13.86 against 17.23.
    f = _explore()
    assert (f["triangle_count"], f["brute_force_tests"], f["n_nodes"], f["depth_max"]) == (288, 288, 303, 8)
    assert _counts(f) == (14, 27, 2)
    assert (f["hit_index"], round(f["hit_t"], 3)) == (133, 1.618)
    m = _explore(method="median")
    assert _counts(m) == (14, 27, 2) and m["hit_index"] == 133
    assert (round(f["sah_cost"], 2), round(m["sah_cost"], 2)) == (13.86, 17.23)


def test_chapter_torus_hole():
    # docs/spatial.md: from the opening camera, through the centre of the picture, the ray passes the torus's hole:
    # 11 nodes, 23 box tests, no triangle test, no hit.
    r = camera.pick_ray(0.0, 0.0, _F["yaw"]["default"], _F["pitch"]["default"], _F["distance"]["default"],
                        fovy=_SPEC["view"]["fovy"], aspect=_W / _H)
    f = _explore([r["origin"], r["direction"]], mesh="torus")
    assert not f["hit"] and _counts(f) == (11, 23, 0)


def test_chapter_torus_builders_and_leaves():
    # docs/spatial.md: the default ray on the torus: SAH 31, 53, 8; median 37, 65, 10; SAH with leaves of 8: 22, 37, 20.
    assert _counts(_explore(mesh="torus")) == (31, 53, 8)
    assert _counts(_explore(mesh="torus", method="median")) == (37, 65, 10)
    assert _counts(_explore(mesh="torus", leaf_size=8)) == (22, 37, 20)
    assert _explore(mesh="torus")["hit"]
