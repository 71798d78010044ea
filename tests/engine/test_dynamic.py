"""casteljau.spatial.dynamic: the dynamic-scene measurement (known counts, properties, bad input).

The counts are exact and must not depend on the timings; the times are only checked for sign.
The figure's numbers (and the committed CPython JSON) are in tests/widgets/test_dynbench.py.
"""

from __future__ import annotations

import numpy as np
import pytest
from casteljau import registry
from casteljau.spatial import bvh, dynamic
from casteljau.spatial import geometry as g
from casteljau.spatial import octree as oc

TIMES = ("update_ms", "rebuild_ms", "ray_ms", "cull_ms")


def counts(m):
    return {k: v for k, v in m.items() if k not in TIMES}


@pytest.mark.parametrize("structure", dynamic.STRUCTURES)
def test_counts_repeat_exactly_and_times_are_positive(structure):
    a = dynamic.measure(structure, n=300, frames=3, seed=7, rays=50)
    b = dynamic.measure(structure, n=300, frames=3, seed=7, rays=50)
    assert counts(a) == counts(b)
    assert all(a[t] > 0 for t in TIMES)
    assert a["structure"] == structure and (a["n"], a["frames"], a["seed"], a["rays"]) == (300, 3, 7, 50)


def test_scene_stays_in_the_world_and_moves_by_the_velocities():
    start, path, o, d = dynamic.scene(400, 6, seed=1, rays=10)
    assert len(path) == 6 and o.shape == d.shape == (10, 3)
    for b in [start, *path]:
        assert np.all(b[:, 0] <= b[:, 1]) and np.all(b >= 0) and np.all(b <= 1)
        np.testing.assert_allclose(b[:, 1] - b[:, 0], start[:, 1] - start[:, 0])  # sizes never change
    step = np.abs((path[0] - start)[:, 0])
    assert 0 < step.mean() < 0.02


def test_queries_agree_with_brute_force_and_across_structures():
    # Every structure answers the same queries: the same rays hit, the same boxes survive the cull,
    # which is what brute force over the final frame's boxes gives.
    _, path, _, _ = dynamic.scene(800, 4, seed=3)
    planes = g.perspective_frustum([0.5, -0.6, 0.5], [0.5, 0.5, 0.5], fovy=1.05, near=0.05, far=1.5)
    ref = g.brute_force_cull(path[-1][:, 0], path[-1][:, 1], planes)
    ms = dynamic.run(800, 4, seed=3, rays=200)
    assert {m["visible"] for m in ms} == {int(np.size(ref))}
    assert len({m["ray_hits"] for m in ms}) == 1


def test_octree_counts_are_the_sums_of_move_stats():
    start, path, _, _ = dynamic.scene(300, 3, seed=5)
    tree = oc.build(start, world=dynamic.WORLD, max_depth=6, capacity=8)
    tot = 0
    for b in path:
        tree, s = oc.move(tree, np.arange(300), b)
        tot += s.depth_changes
    m = dynamic.measure("strict", 300, 3, seed=5, rays=10)
    assert m["depth_changes"] == tot and m["n_nodes"] == tree.node_key.shape[0]


def test_loose_octree_keeps_depths_and_never_splits():
    m = dynamic.measure("loose", 2000, 10, seed=11, rays=10)
    assert (m["depth_changes"], m["splits_merges"], m["relocated"]) == (0, 0, 0)
    assert m["search_visits"] == 2000 * 10  # one direct cell computation per object and frame
    assert m["node_changes"] > 0


def test_bvh_refit_keeps_the_topology_and_the_rebuild_is_the_final_frames_build():
    _, path, _, _ = dynamic.scene(500, 5, seed=2)
    fresh = bvh.build(boxes=path[-1])
    rb = dynamic.measure("rebuild", 500, 5, seed=2, rays=10)
    assert rb["sah_cost"] == pytest.approx(bvh.sah_cost(fresh), rel=1e-12) and rb["n_nodes"] == fresh.n_nodes
    rf = dynamic.measure("refit", 500, 5, seed=2, rays=10)
    start = dynamic.scene(500, 0, seed=2)[0]
    assert rf["n_nodes"] == bvh.build(boxes=start).n_nodes
    assert rf["sah_cost"] > rb["sah_cost"]


@pytest.mark.parametrize(
    ("args", "message"),
    [
        ({"structure": "kd"}, "structure: unknown value 'kd'"),
        ({"structure": "strict", "n": 99}, "n: must be in [100, 10000], got 99"),
        ({"structure": "strict", "n": 20_000}, "n: must be in [100, 10000]"),
        ({"structure": "strict", "frames": 0}, "frames: must be in [1, 10]"),
        ({"structure": "strict", "frames": 2.5}, "frames:"),
        ({"structure": "strict", "seed": -1}, "seed:"),
        ({"structure": "strict", "rays": 5000}, "rays: must be in [1, 2000]"),
    ],
)
def test_bad_input_is_refused_naming_the_argument(args, message):
    with pytest.raises(ValueError, match="^" + message.replace("[", r"\[").replace("]", r"\]").replace("(", r"\(").replace(")", r"\)")):
        dynamic.measure(**args)
    with pytest.raises(ValueError, match="^" + message.split(":")[0] + ":"):
        registry.call("dynamic.measure", args)


def test_plan_describes_the_scene_and_refuses_bad_sizes():
    p = dynamic.plan(2000, 10, 2)
    assert p["structures"] == list(dynamic.STRUCTURES) and p["n"] == 2000
    assert 0.002 <= p["mean_half"] <= 0.01 and 0 < p["mean_speed"] < 0.05 and 0 <= p["leaving"] <= 2000
    with pytest.raises(ValueError, match=r"^frames: must be in \[1, 10\]"):
        registry.call("dynamic.plan", {"frames": 11})


def test_compare_ratios_and_bars():
    c = dynamic.compare([[3.0, 1.0], [1.5, 2.0]], [[1.0, 4.0], [0.5, 1.0]])
    np.testing.assert_allclose(c["ratio"], [[3.0, 0.25], [3.0, 2.0]])
    np.testing.assert_allclose(c["bars"][0], [[1.0, 0.25], [0.5, 0.5]])
    np.testing.assert_allclose(c["bars"][1], [[1 / 3, 1.0], [1 / 6, 0.25]])
    with pytest.raises(ValueError, match="^live:"):
        dynamic.compare([[-1.0]], [[1.0]])
    with pytest.raises(ValueError, match="^reference: shape"):
        dynamic.compare([[1.0, 2.0]], [[1.0]])
