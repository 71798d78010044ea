"""Benchmark of the spatial structures: BVH rays vs trimesh (rtree) and embree, builds, octree updates.

Run: ``PYTHONPATH=engine/src .venv/bin/python tests/bench/bench_spatial.py`` (add ``dynamic`` for the
dynamic-scene section alone, which writes ``widgets/dynbench/cpython.json``)

Same data for every contender: trimesh's icosphere(subdivisions=5) (20,480
triangles), 1e5 camera rays (a 400 x 250 pinhole image, eye 2.7 from the unit sphere) and 1e4 random rays
(uniform origins in [-2, 2]^3, Gaussian directions). trimesh's rtree ray path
is far slower, so it runs (best of 2) on a random 2,000-ray sample of each set; rays/s is
comparable because its cost is per ray. Best of a few repeats
(time.perf_counter). Prints figures; asserts nothing about time.
"""

# ruff: noqa: B023  (the timed lambdas run inside their loop iteration)
from __future__ import annotations

import datetime
import json
import os
import platform
import time
from pathlib import Path

import numpy as np
from casteljau.spatial import bvh, dynamic

CPYTHON_JSON = Path(__file__).resolve().parents[2] / "widgets" / "dynbench" / "cpython.json"


def best(fn, repeat=3):
    out, times = None, []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), out


def camera_rays(n_x=400, n_y=250):
    eye = np.array([0.0, -2.6, 0.7])
    f = -eye / np.linalg.norm(eye)
    s = np.cross(f, [0, 0, 1.0])
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    x = np.linspace(-1, 1, n_x) * np.tan(0.45) * n_x / n_y
    y = np.linspace(-1, 1, n_y) * np.tan(0.45)
    xx, yy = np.meshgrid(x, y)
    d = f + xx.reshape(-1, 1) * s + yy.reshape(-1, 1) * u
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    return np.tile(eye, (d.shape[0], 1)), d


def row(name, n, secs, base=None):
    rate = n / secs
    ratio = f"{rate / base:10.1f}x" if base else " " * 11
    print(f"  {name:<44s} {n:>8d} rays {secs * 1e3:10.1f} ms {rate:14,.0f} rays/s {ratio}")
    return rate


def rays_section():
    import trimesh
    from trimesh.ray.ray_pyembree import RayMeshIntersector as EmbreeIntersector
    from trimesh.ray.ray_triangle import RayMeshIntersector as RtreeIntersector

    mesh = trimesh.creation.icosphere(subdivisions=5)
    tri = mesh.triangles
    rng = np.random.default_rng(0)
    sets = {"camera": camera_rays(), "random": (rng.uniform(-2, 2, (10_000, 3)), rng.normal(size=(10_000, 3)))}
    print(f"Rays against icosphere(5): {len(tri)} triangles (ratios vs trimesh rtree on the same ray set)")
    trees = {m: bvh.build(tri, method=m) for m in ("sah", "median")}
    rtree = RtreeIntersector(mesh)
    rtree.intersects_first(*[a[:10] for a in sets["random"]])  # build its rtree outside the timing
    embree = EmbreeIntersector(mesh)
    summary = {}
    for name, (o, d) in sets.items():
        n = o.shape[0]
        sub = np.random.default_rng(3).choice(n, size=min(n, 2000), replace=False)
        k = sub.size
        t_rt, rt = best(lambda: rtree.intersects_first(o[sub], d[sub]), repeat=2)
        print(f" {name} rays ({n}), hit by {int(bvh.intersect(trees['sah'], o, d).hit.sum())}:")
        base = row("trimesh rtree ray path (2000-ray sample)", k, t_rt)
        t_em, em = best(lambda: embree.intersects_first(o, d))
        row("embree via embreex (float32)", n, t_em, base)
        for m, tree in trees.items():
            t_us, res = best(lambda: bvh.intersect(tree, o, d))
            rate = row(f"casteljau.spatial.bvh {m} closest hit", n, t_us, base)
            agree = np.mean(res.index == em)
            agree_rt = np.mean(res.index[sub] == rt)
            st = res.stats
            print(
                f"    {'':<42s} same triangle as embree on {agree:.5f}, as rtree on {agree_rt:.5f} of rays; per ray {st.nodes_visited / n:.1f} "
                f"nodes, {st.primitive_tests / n:.2f} triangle tests (brute force {len(tri)})"
            )
            summary[(name, m)] = (rate / base, rate)
        t_any, _ = best(lambda: bvh.intersect(trees["sah"], o, d, any_hit=True))
        row("casteljau.spatial.bvh sah any hit", n, t_any, base)
    return summary


def build_section():
    import trimesh

    print("\nBuild times (trimesh icosphere(5), and random triangle soups of 2e4 and 2e5; best of 2)")
    rng = np.random.default_rng(1)
    scenes = [("icosphere(5)", trimesh.creation.icosphere(subdivisions=5).triangles)]
    for n in (20_000, 200_000):
        c = rng.uniform(-1, 1, (n, 1, 3))
        scenes.append(("soup", c + rng.normal(scale=0.5 * n ** (-1 / 3), size=(n, 3, 3))))
    for label, tri in scenes:
        n = tri.shape[0]
        for m in ("median", "sah"):
            t, tree = best(lambda: bvh.build(tri, method=m), repeat=2)
            print(
                f"  {label:<12s} {m:<7s} n = {n:>7d}: {t:7.3f} s  ({tree.n_nodes} nodes, depth {tree.depth.max()}, "
                f"SAH cost {bvh.sah_cost(tree):.1f})"
            )


def dynamic_section(sizes=(500, 2_000, 10_000), frames=10, seed=2, rays=1_000, out=CPYTHON_JSON):
    """casteljau.spatial.dynamic (the kernel the dynbench figure runs live) for each size; writes ``out``.

    The JSON records the machine, the versions and the date; the figure shows its times beside the
    browser's. Counts are exact (the browser's must equal them for the same seed); times are not.
    """
    print(f"\nDynamic scene (casteljau.spatial.dynamic): {frames} frames, seed {seed}, {rays} rays on the final frame")
    print("  per frame: update time; one full rebuild; totals over the frames: nodes searched, depth changes,")
    print("  splits + merges, objects relocated by them; queries on the final frame: ray work (nodes + boxes), cull tests")
    runs = {}
    for n in sizes:
        print(
            f"  n = {n}\n  {'structure':<10s} {'update/frame':>13s} {'rebuild':>10s} {'search':>8s} {'depth chg':>9s} "
            f"{'split+merge':>11s} {'relocated':>9s} {'SAH':>7s} {'rays':>9s} {'work/ray':>9s} {'cull tests':>10s}"
        )
        rows = dynamic.run(n, frames, seed, rays)
        for m in rows:
            print(
                f"  {m['structure']:<10s} {m['update_ms']:10.2f} ms {m['rebuild_ms']:7.2f} ms {m['search_visits']:8d} "
                f"{m['depth_changes']:9d} {m['splits_merges']:11d} {m['relocated']:9d} {m['sah_cost']:7.1f} "
                f"{m['ray_ms']:6.1f} ms {m['work_per_ray']:9.1f} {m['cull_tests']:10d}"
            )
        runs[str(n)] = rows
    record = {
        "written_by": "tests/bench/bench_spatial.py (npm run bench)",
        "date": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M UTC"),
        "machine": {
            "platform": platform.platform(), "processor": platform.processor() or platform.machine(),
            "cpus": os.cpu_count(), "python": platform.python_version(), "numpy": np.__version__,
        },
        "frames": frames, "seed": seed, "rays": rays, "runs": runs,
    }
    out.write_text(json.dumps(record, indent=1) + "\n")
    print(f"  wrote {out}")


def main():
    import sys

    t0 = time.perf_counter()
    if sys.argv[1:] == ["dynamic"]:  # only the dynamic scene (regenerates widgets/dynbench/cpython.json)
        dynamic_section()
        print(f"total {time.perf_counter() - t0:.1f} s")
        return
    summary = rays_section()
    build_section()
    dynamic_section()
    print(
        "\nSpeed-up of casteljau.spatial.bvh (sah) over trimesh's rtree path: "
        + ", ".join(f"{k[0]} {v[0]:.0f}x" for k, v in summary.items() if k[1] == "sah")
    )
    print(f"total {time.perf_counter() - t0:.1f} s")


if __name__ == "__main__":
    main()
