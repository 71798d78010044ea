"""The dynamic-scene measurement: strict octree, loose octree, refitted BVH and rebuilt BVH on moving boxes.

One kernel, called by the browser figure ``dynbench`` (one call per structure) and by
``tests/bench/bench_spatial.py`` (``npm run bench``), which writes the CPython figures
the page shows beside the live ones (``widgets/dynbench/cpython.json``).

Conventions:

* The scene (:func:`scene`): ``n`` boxes in the world cube ``[0, 1]^3``, drawn from
  ``numpy.random.default_rng(seed)`` in this order: centres uniform in ``[0.05, 0.95]^3``,
  half-sizes (cubes) uniform in ``[0.002, 0.01]``, velocities normal with scale 0.01 per
  frame. Each frame every centre moves by its velocity; a box that would leave the cube
  has its velocity reversed on that axis and is clamped inside. Then ``rays`` query rays:
  origins uniform in ``[0, 1]^3``, normal (isotropic) directions. The same seed gives the
  same scene bit for bit in CPython and in Pyodide (numpy's PCG64 and its samplers).
* Structures: ``"strict"`` (octree, capacity 8, max depth 6), ``"loose"`` (loose octree,
  ``k = 2``, max depth 6), ``"refit"`` (SAH BVH built on frame 0, refitted each frame),
  ``"rebuild"`` (SAH BVH built anew each frame).
* Counts are exact and deterministic; ``*_ms`` fields are wall times measured with
  ``time.perf_counter`` inside the call (measured values: they vary from run to run and
  machine to machine; the function is not pure in them).
* Queries on the final frame: the ``rays`` rays, closest box (``ray_work`` = nodes visited
  plus boxes tested, summed over the rays; brute force tests ``n`` boxes per ray), and one
  60-degree frustum (eye ``(0.5, -0.6, 0.5)`` looking at the cube's centre, near 0.05, far
  1.5): ``cull_tests`` = bounds tests plus box tests (brute force: ``n``).
"""

from __future__ import annotations

import time
from typing import Annotated, Any, Literal, TypedDict, cast

import numpy as np

from casteljau.api import ArrayLike, NDArray, Range, Shape, checked, heavy
from casteljau.spatial import bvh
from casteljau.spatial import geometry as g
from casteljau.spatial import octree as oc

__all__ = ["STRUCTURES", "Measurement", "Plan", "Comparison", "scene", "plan", "measure", "compare", "run"]

# What the page may call, through casteljau.registry (as "dynamic.<function>").
__browser__ = ["plan", "measure", "compare"]

STRUCTURES = ("strict", "loose", "refit", "rebuild")
MAX_DEPTH = 6
CAPACITY = 8
LOOSENESS = 2.0
WORLD = np.array([[0.0] * 3, [1.0] * 3])

Objects = Annotated[int, Range(100, 10_000)]
Frames = Annotated[int, Range(1, 10)]
Seed = Annotated[int, Range(0, 2**31 - 1)]
Rays = Annotated[int, Range(1, 2_000)]
Structure = Literal["strict", "loose", "refit", "rebuild"]


def scene(n: int, frames: int, seed: int, rays: int = 0) -> tuple[NDArray, list[NDArray], NDArray, NDArray]:
    """The start boxes ``(n, 2, 3)``, one ``(n, 2, 3)`` array per frame, and the ray origins and directions.

    Examples
    --------
    >>> start, path, o, d = scene(3, 2, seed=0, rays=4)
    >>> start.shape, len(path), path[-1].shape, o.shape
    ((3, 2, 3), 2, (3, 2, 3), (4, 3))
    >>> bool(np.all(path[-1] >= 0) and np.all(path[-1] <= 1))
    True
    """
    rng = np.random.default_rng(seed)
    c = rng.uniform(0.05, 0.95, (n, 3))
    h = rng.uniform(0.002, 0.01, (n, 1)) * np.ones((1, 3))
    v = rng.normal(scale=0.01, size=(n, 3))
    start = np.stack([c - h, c + h], axis=1)
    path = []
    for _ in range(frames):
        c = c + v
        bounce = (c - h < 0) | (c + h > 1)
        v = np.where(bounce, -v, v)
        c = np.clip(c, h, 1 - h)
        path.append(np.stack([c - h, c + h], axis=1))
    o = rng.uniform(0, 1, (rays, 3))
    d = rng.normal(size=(rays, 3))
    return start, path, o, d


def _frustum() -> NDArray:
    return g.perspective_frustum([0.5, -0.6, 0.5], [0.5, 0.5, 0.5], fovy=1.05, near=0.05, far=1.5)


class Plan(TypedDict):
    n: int  #: objects
    frames: int
    seed: int
    rays: int
    structures: list[str]  #: the order of the steps (one measure call each)
    mean_half: float  #: mean half-size of the boxes
    mean_speed: float  #: mean distance a box moves per frame (frame 0 to 1)
    leaving: int  #: boxes that bounce off a wall at least once during the frames


@checked
def plan(n: Objects = 2000, frames: Frames = 10, seed: Seed = 2, rays: Rays = 1000) -> Plan:
    """Browser entry point: the scene a run will measure, checked and described, before any timing.

    Examples
    --------
    >>> p = plan(500, 10, 2)
    >>> p["structures"], p["n"], round(p["mean_half"], 4)
    (['strict', 'loose', 'refit', 'rebuild'], 500, 0.0058)
    >>> plan(50)
    Traceback (most recent call last):
    ...
    ValueError: n: must be in [100, 10000], got 50
    """
    start, path, _, _ = scene(n, frames, seed)
    c = [(b[:, 0] + b[:, 1]) / 2 for b in [start, *path]]
    steps = np.diff(np.stack(c), axis=0)  # (frames, n, 3)
    flips = np.sign(steps[1:]) != np.sign(steps[:-1]) if frames > 1 else np.zeros((0, n, 3), bool)
    return {
        "n": n, "frames": frames, "seed": seed, "rays": rays, "structures": list(STRUCTURES),
        "mean_half": float(np.mean(start[:, 1, 0] - start[:, 0, 0]) / 2),
        "mean_speed": float(np.mean(np.linalg.norm(steps[0], axis=1))),
        "leaving": int(np.count_nonzero(flips.any(axis=(0, 2)))),
    }


class Measurement(TypedDict):
    structure: str
    n: int
    frames: int
    seed: int
    rays: int
    update_ms: float  #: mean wall time per frame to bring the structure up to date
    rebuild_ms: float  #: wall time of one full build on the final frame
    ray_ms: float  #: wall time of the ray queries on the final frame
    cull_ms: float  #: wall time of the frustum cull on the final frame
    search_visits: int  #: octrees: nodes looked at to find the moved objects' nodes, all frames
    depth_changes: int  #: octrees: objects whose depth changed, summed over frames
    splits_merges: int  #: octrees: node splits plus merges, all frames
    relocated: int  #: octrees: objects moved by splits and merges, all frames
    node_changes: int  #: octrees: objects whose node changed, summed over frames
    sah_cost: float  #: BVHs: SAH cost on the final frame (octrees: 0)
    n_nodes: int  #: nodes of the final structure
    ray_work: int  #: nodes visited plus boxes tested, over all rays
    work_per_ray: float  #: ray_work / rays (brute force: n)
    ray_hits: int  #: rays that hit a box
    cull_tests: int  #: bounds tests plus box tests of the cull
    visible: int  #: boxes the cull keeps


def _queries(intersect: Any, cull: Any, o: NDArray, d: NDArray) -> dict[str, Any]:
    """Time and count the final frame's queries; ``intersect`` and ``cull`` close over the tree."""
    t0 = time.perf_counter()
    hits = intersect(o, d)
    ray_t = time.perf_counter() - t0
    planes = _frustum()
    t0 = time.perf_counter()
    cu = cull(planes)
    cull_t = time.perf_counter() - t0
    sr, sc = hits.stats, cu.stats
    return {
        "ray_ms": ray_t * 1e3, "cull_ms": cull_t * 1e3,
        "ray_work": int(sr.nodes_visited + sr.primitive_tests), "work_per_ray": float(sr.nodes_visited + sr.primitive_tests) / o.shape[0],
        "ray_hits": int(np.count_nonzero(hits.hit)),
        "cull_tests": int(sc.bounds_tests + sc.primitive_tests), "visible": int(np.size(cu.visible)),
    }


def _measure(structure: str, n: int, frames: int, seed: int, rays: int) -> Measurement:
    start, path, o, d = scene(n, frames, seed, rays)
    last = path[-1]
    out: dict[str, Any] = {"structure": structure, "n": n, "frames": frames, "seed": seed, "rays": rays}
    counts = dict.fromkeys(("search_visits", "depth_changes", "splits_merges", "relocated", "node_changes"), 0)
    if structure in ("strict", "loose"):
        loose = structure == "loose"
        tree = oc.build(start, world=WORLD, loose=loose, capacity=CAPACITY, k=LOOSENESS, max_depth=MAX_DEPTH)
        ids = np.arange(n)
        t0 = time.perf_counter()
        for b in path:
            tree, s = oc.move(tree, ids, b)
            counts["search_visits"] += s.search_visits
            counts["depth_changes"] += s.depth_changes
            counts["splits_merges"] += s.splits + s.merges
            counts["relocated"] += s.relocated
            counts["node_changes"] += s.node_changes
        update = time.perf_counter() - t0
        t0 = time.perf_counter()
        oc.build(last, world=WORLD, loose=loose, capacity=CAPACITY, k=LOOSENESS, max_depth=MAX_DEPTH)
        rebuild = time.perf_counter() - t0
        final = tree
        out.update(sah_cost=0.0, n_nodes=int(tree.node_key.shape[0]))
        out.update(_queries(lambda o, d: oc.intersect(final, o, d), lambda p: oc.cull(final, p), o, d))
    else:
        if structure == "refit":
            b_tree = bvh.build(boxes=start)
            t0 = time.perf_counter()
            for b in path:
                b_tree = bvh.refit(b_tree, boxes=b)
            update = time.perf_counter() - t0
            t0 = time.perf_counter()
            bvh.build(boxes=last)
            rebuild = time.perf_counter() - t0
        else:
            t0 = time.perf_counter()
            for b in path:
                b_tree = bvh.build(boxes=b)
            update = time.perf_counter() - t0
            rebuild = update / frames
        fb = b_tree
        out.update(sah_cost=float(bvh.sah_cost(fb)), n_nodes=int(fb.n_nodes))
        out.update(_queries(lambda o, d: bvh.intersect(fb, o, d), lambda p: bvh.cull(fb, p), o, d))
    out.update(counts, update_ms=update / frames * 1e3, rebuild_ms=rebuild * 1e3)
    return {k: out[k] for k in Measurement.__annotations__}  # type: ignore[return-value]


@checked
@heavy(30)
def measure(structure: Structure, n: Objects = 2000, frames: Frames = 10, seed: Seed = 2, rays: Rays = 1000) -> Measurement:
    """Browser entry point: one structure's update, rebuild and query costs on the scene of ``(n, frames, seed)``.

    The octrees are built on frame 0 and every box moved each frame (:func:`octree.move`);
    the counts are summed over the frames. The refitted BVH is built on frame 0 and refitted
    each frame (:func:`bvh.refit`: its topology stays, its boxes grow); the rebuilt one is
    built anew each frame (its ``rebuild_ms`` is the mean of those builds). Queries run on
    the final frame. See the module docstring for the scene, the queries and what is timed.

    Examples
    --------
    Counts are exact; times are not (only their sign is known). The loose octree never
    changes an object's depth, never splits or merges, and finds each new node with one
    visit; rebuilding gives a cheaper SAH cost than refitting:

    >>> lo = measure("loose", n=500, frames=5, seed=2, rays=100)
    >>> lo["depth_changes"], lo["splits_merges"], lo["search_visits"] == 5 * 500, lo["update_ms"] > 0
    (0, 0, True, True)
    >>> measure("refit", 500, 5, rays=100)["sah_cost"] > measure("rebuild", 500, 5, rays=100)["sah_cost"]
    True
    >>> measure("kd", 500)
    Traceback (most recent call last):
    ...
    ValueError: structure: unknown value 'kd'; valid values are 'strict', 'loose', 'refit', 'rebuild'
    """
    return _measure(structure, n, frames, seed, rays)


def run(n: int = 2000, frames: int = 10, seed: int = 2, rays: int = 1000) -> list[Measurement]:
    """Every structure, in :data:`STRUCTURES` order (what the figure's four steps return together)."""
    return [measure(cast(Structure, s), n, frames, seed, rays) for s in STRUCTURES]


class Comparison(TypedDict):
    ratio: NDArray  #: live / reference, elementwise (0 where the reference is 0)
    bars: NDArray  #: live and reference scaled together per column: value / column maximum over both, in [0, 1]


@checked
def compare(
    live: Annotated[ArrayLike, Shape((1, 8), (1, 8)), Range(0, None)],
    reference: Annotated[ArrayLike, Shape((1, 8), (1, 8)), Range(0, None)],
) -> Comparison:
    """Browser entry point: ratios of live to reference timings, and both scaled for a bar plot.

    ``live`` and ``reference`` are (rows, columns) of non-negative times (e.g. structure x
    [update, rebuild]); ``bars`` has shape (2, rows, columns): ``bars[0]`` the live values,
    ``bars[1]`` the reference values, each divided by the largest value of its column over
    both (0 for a column of zeros).

    Examples
    --------
    >>> c = compare([[2.0, 1.0], [4.0, 0.0]], [[1.0, 2.0], [2.0, 0.0]])
    >>> c["ratio"].tolist(), c["bars"][0].tolist()
    ([[2.0, 0.5], [2.0, 0.0]], [[0.5, 0.5], [1.0, 0.0]])
    >>> compare([[1.0]], [[1.0, 2.0]])
    Traceback (most recent call last):
    ...
    ValueError: reference: shape (1, 2) differs from live's (1, 1)
    """
    if reference.shape != live.shape:
        raise ValueError(f"reference: shape {reference.shape} differs from live's {live.shape}")
    ratio = np.divide(live, reference, out=np.zeros_like(live), where=reference > 0)
    top = np.maximum(live.max(axis=0), reference.max(axis=0))
    both = np.stack([live, reference])
    bars = np.divide(both, top, out=np.zeros_like(both), where=top > 0)
    return {"ratio": ratio, "bars": bars}
