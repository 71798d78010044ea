"""The 3D BVH figure: a BVH over the triangles of a mesh, the boxes of one depth, and one ray through it.

Conventions:

* World as in :mod:`casteljau.raster.camera`: right-handed, +z up; the meshes fit in the cube
  ``[-0.5, 0.5]^3`` around the origin, where the orbit camera looks.
* Meshes (:data:`MESHES`): ``"wave"``, the mesh chapter's unit grid (``mesh.figure``, 12 x 12
  cells, the ``wave`` height at amplitude 0.25, 288 triangles); ``"sphere"``, the icosphere of
  the rasterizer's demo (twice subdivided, radius 0.45, 320 triangles); ``"torus"``, the gimbal
  rig's torus (radii 0.34 and 0.14, 24 x 12 quads, 576 triangles). Every triangle is wound
  counter-clockwise seen from outside (from +z for the grid).
* The tree is :func:`casteljau.spatial.bvh.build` (SAH or median, ``leaf_size``); the ray's
  query is its traversal kernel (closest hit, Möller–Trumbore), whose own visits give the nodes
  the figure highlights and whose counters are the counts it reports. Brute force tests every
  triangle once.
* "The boxes of depth d": every node at depth ``d``, and every leaf above it, so that the boxes
  drawn always cover the whole mesh.
* The ray is any origin and direction (the page casts it from its camera through a clicked
  pixel with :func:`casteljau.raster.camera.pick_ray`); ``t`` is a distance (the direction is
  normalized).
"""

from __future__ import annotations

import functools
from typing import Annotated, Literal, TypedDict

import numpy as np

from casteljau.api import ArrayLike, NDArray, Range, Shape, checked
from casteljau.rotation.quatfig import Label, View  # the 3D figures' view answer (labels: here the cursor)
from casteljau.spatial import bvh as B
from casteljau.spatial import geometry as g

__all__ = ["CANVAS", "MESHES", "explorer", "mesh_triangles"]

__browser__ = ["explorer"]

#: The figure's canvas (width, height): the camera's aspect and the cursor label's pixels.
CANVAS = (640, 400)
MESHES = ("wave", "sphere", "torus")
#: How far the drawn ray goes when it hits nothing.
REACH = 4.0
#: Deepest depth the figure shows (the trees of these meshes are at most about 10 deep).
MAX_SHOWN_DEPTH = 16

_LIGHT = np.array([0.35, -0.45, 0.82]) / np.linalg.norm([0.35, -0.45, 0.82])
# the 12 edges of a box as pairs of corner numbers (corner k has x from bit 0, y from bit 1, z from bit 2)
_EDGES = np.array([[0, 1], [2, 3], [4, 5], [6, 7], [0, 2], [1, 3], [4, 6], [5, 7], [0, 4], [1, 5], [2, 6], [3, 7]])
_CORNER_BITS = (np.arange(8)[:, None] >> np.arange(3)[None, :]) & 1  # (8, 3)

Vec3 = Annotated[ArrayLike, Shape(3), Range(-100.0, 100.0)]
Cursor = Annotated[ArrayLike, Shape(2), Range(-1.0, 1.0)]


def _outward(tri: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """The triangles, each reordered so that its normal (e1 x e2) agrees with the reference direction ``ref``."""
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    flip = np.einsum("ij,ij->i", n, ref) < 0
    out = tri.copy()
    out[flip] = tri[flip][:, [0, 2, 1]]
    return out


def mesh_triangles(name: str) -> np.ndarray:
    """The ``(F, 3, 3)`` triangles of mesh ``name`` (see the module docstring), wound counter-clockwise from outside.

    Examples
    --------
    >>> [mesh_triangles(m).shape[0] for m in MESHES]
    [288, 320, 576]
    """
    if name == "wave":
        from casteljau.modeling import mesh

        grid = mesh.figure(12, 12, amplitude=0.25, height="wave")
        tri = np.asarray(grid["positions"], np.float64)[np.asarray(grid["indices"], np.intp).reshape(-1, 3)]
        return _outward(tri, np.tile([0.0, 0.0, 1.0], (tri.shape[0], 1)))
    if name == "sphere":
        from casteljau.raster.pipeline import _icosphere

        v, faces = _icosphere(2)
        tri = 0.45 * v[faces]
        return _outward(tri, tri.mean(axis=1))
    if name == "torus":
        from casteljau.rotation.gimbal import torus

        p, n, t = torus(2, 0.34, 0.14, 24, 12)
        return _outward(p[t], n[t].mean(axis=1))
    raise ValueError(f"mesh: expected one of {', '.join(MESHES)}, got {name!r}")


@functools.lru_cache(maxsize=16)
def _tree(mesh: str, method: str, leaf_size: int) -> tuple[np.ndarray, B.BVH]:
    """The mesh's triangles (read-only) and their BVH, kept for the next call: an orbit, a new cursor or a new ray
    reuses the tree (both are immutable, so the entry stays a pure function of its arguments)."""
    tri = mesh_triangles(mesh)
    tri.setflags(write=False)
    return tri, B.build(triangles=tri, method=method, leaf_size=leaf_size)


def _box_lines(lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """``(24 n, 3)`` float32: the 12 edges of each box ``lo[i], hi[i]`` as consecutive point pairs."""
    corners = np.where(_CORNER_BITS[None].astype(bool), hi[:, None, :], lo[:, None, :])  # (n, 8, 3)
    return corners[:, _EDGES.ravel()].reshape(-1, 3).astype(np.float32)


class Explorer3D(TypedDict):
    """:func:`explorer`'s answer: buffers to draw, the tree's boxes, the ray's path and its counts."""

    positions: NDArray  #: ``(3F, 3)`` float32, triangle ``i`` is rows ``3i, 3i + 1, 3i + 2``
    normals: NDArray  #: ``(3F, 3)`` float32, the face normal on each of its corners
    uvs: NDArray  #: ``(3F, 2)`` float32 zeros (the meshes are untextured)
    indices_rest: NDArray  #: ``(3k,)`` uint32, triangles the ray did not test
    indices_tested: NDArray  #: triangles tested exactly but not hit
    indices_hit: NDArray  #: the hit triangle (empty on a miss)
    box_lines: NDArray  #: ``(24 S, 3)`` float32, edges of the boxes at depth ``depth`` (and shallower leaves) not visited
    visited_lines: NDArray  #: edges of the boxes shown that the ray's traversal visited (drawn apart: no z-fight)
    ray_line: NDArray  #: ``(2, 3)`` float32, origin to the hit (or ``REACH`` along the ray)
    hit_points: NDArray  #: ``(1, 3)`` float32 the hit point, ``(0, 3)`` on a miss
    view: View
    visited: NDArray  #: ``(N,)`` bool, nodes the traversal processed
    tested: NDArray  #: ``(F,)`` bool, triangles tested exactly
    shown: NDArray  #: ``(N,)`` bool, the boxes drawn
    triangle_count: int
    n_nodes: int
    n_leaves: int
    depth_max: int
    shown_count: int
    visited_shown: int
    hit: bool
    hit_index: int  #: ``-1`` on a miss
    hit_t: float  #: ``-1`` on a miss
    hit_point: NDArray  #: ``(3,)``, the origin on a miss
    nodes_visited: int
    bounds_tests: int
    primitive_tests: int
    brute_force_tests: int
    sah_cost: float


@checked
def explorer(
    origin: Vec3,
    direction: Vec3,
    mesh: Literal["wave", "sphere", "torus"] = "wave",
    method: Literal["sah", "median"] = "sah",
    leaf_size: Annotated[int, Range(1, 8)] = 2,
    depth: Annotated[int, Range(0, MAX_SHOWN_DEPTH)] = 3,
    cursor: Cursor = (0.0, 0.0),
    yaw: Annotated[float, Range(-100.0, 100.0)] = -0.6,
    pitch: Annotated[float, Range(-1.5, 1.5)] = 0.75,
    distance: Annotated[float, Range(0.8, 6.0)] = 1.9,
) -> Explorer3D:
    """Browser entry point of the 3D BVH figure: a mesh's BVH, the boxes of one depth, one ray and its counts.

    The ray starts at ``origin`` along ``direction`` (normalized; not zero). ``cursor`` is the
    picture point (normalized device coordinates) the page would cast the next ray through,
    returned as a label at its canvas pixel; ``yaw, pitch, distance`` are the orbit camera of
    :func:`casteljau.raster.camera.orbit` (fovy 0.8, the aspect of :data:`CANVAS`).
    ``visited`` and ``tested`` come from the traversal itself (the nodes counted in
    ``nodes_visited``, the triangles of the leaves it processed); ``brute_force_tests`` is the
    triangle count.

    Examples
    --------
    A ray straight down onto the sphere's top hits it 0.55 after starting 1 above the centre
    (0.45 is the icosphere's vertex radius; a vertex sits on the pole), testing a few triangles
    of 320:

    >>> f = explorer([0, 0, 1], [0, 0, -1], mesh="sphere", leaf_size=2)
    >>> f["hit"], round(f["hit_t"], 6), f["triangle_count"], f["primitive_tests"] < 16
    (True, 0.55, 320, True)
    >>> f["shown_count"], f["view"]["labels"][0]["x"], f["view"]["labels"][0]["y"]  # depth 3: 8 boxes; cursor mid-canvas
    (8, 320.0, 200.0)
    """
    o = np.asarray(origin, np.float64)
    d = np.asarray(direction, np.float64)
    length = float(np.linalg.norm(d))
    if not length > 1e-9:
        raise ValueError("direction: must be a non-zero vector")
    d = d / length
    tri, tree = _tree(mesh, method, leaf_size)
    visits: list[tuple[np.ndarray, np.ndarray]] = []
    hits = g.page_hits(B._intersect(tree, o[None], d[None], False, np.inf, g.QUERY_TESTS, visits))
    visited = np.zeros(tree.n_nodes, dtype=bool)
    for _, nodes in visits:
        visited[nodes] = True
    leaf = tree.child < 0
    leaves = np.flatnonzero(visited & leaf)
    slots, _, _ = B._segments(tree.first[leaves], tree.count[leaves])
    f_count = tri.shape[0]
    tested = np.zeros(f_count, dtype=bool)
    tested[tree.order[slots]] = True
    hit = bool(hits.hit[0])
    hit_index = int(hits.index[0])
    t_hit = float(hits.t[0])
    shown = (tree.depth == depth) | (leaf & (tree.depth < depth))
    is_hit = np.zeros(f_count, dtype=bool)
    if hit:
        is_hit[hit_index] = True
    corner = np.arange(3 * f_count, dtype=np.uint32).reshape(-1, 3)
    normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    point = o + d * t_hit if hit else o
    end = point if hit else o + d * REACH
    s = hits.stats
    return {
        "positions": tri.reshape(-1, 3).astype(np.float32),
        "normals": np.repeat(normals, 3, axis=0).astype(np.float32),
        "uvs": np.zeros((3 * f_count, 2), np.float32),
        "indices_rest": corner[~tested].ravel(),
        "indices_tested": corner[tested & ~is_hit].ravel(),
        "indices_hit": corner[is_hit].ravel(),
        "box_lines": _box_lines(tree.node_lo[shown & ~visited], tree.node_hi[shown & ~visited]),
        "visited_lines": _box_lines(tree.node_lo[shown & visited], tree.node_hi[shown & visited]),
        "ray_line": np.stack([o, end]).astype(np.float32),
        "hit_points": point[None].astype(np.float32) if hit else np.zeros((0, 3), np.float32),
        "view": _view(yaw, pitch, distance, np.asarray(cursor, np.float64)),
        "visited": visited,
        "tested": tested,
        "shown": shown,
        "triangle_count": f_count,
        "n_nodes": tree.n_nodes,
        "n_leaves": int(np.count_nonzero(leaf)),
        "depth_max": int(tree.depth.max()),
        "shown_count": int(np.count_nonzero(shown)),
        "visited_shown": int(np.count_nonzero(shown & visited)),
        "hit": hit,
        "hit_index": hit_index,
        "hit_t": t_hit,
        "hit_point": point,
        "nodes_visited": int(s.nodes_visited),
        "bounds_tests": int(s.bounds_tests),
        "primitive_tests": int(s.primitive_tests),
        "brute_force_tests": int(s.brute_force_tests),
        "sah_cost": B.sah_cost(tree),
    }


def _view(yaw: float, pitch: float, distance: float, cursor: np.ndarray) -> View:
    from casteljau.raster import camera

    w, h = CANVAS
    cam = camera.orbit(yaw, pitch, distance, fovy=0.8, aspect=w / h)
    x, y = (cursor[0] + 1.0) / 2.0 * w, (1.0 - cursor[1]) / 2.0 * h  # camera.orbit's screen convention
    return View(view_proj_gl=cam["view_proj_gl"], max_pitch=cam["max_pitch"], light=_LIGHT.copy(),
                labels=[Label(text="+", x=float(x), y=float(y), visible=True)])

