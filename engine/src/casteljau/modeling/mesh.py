"""Procedural grid meshes: vertices, index buffers, winding, normals, UVs and export.

Conventions:

* Right-handed world, the grid in the XY plane (x right, y up), heights along
  +z. A grid of ``x_size`` by ``y_size`` quads has ``(x_size+1)(y_size+1)``
  vertices; lattice vertex ``(ix, iy)`` has index ``i = iy*(x_size+1) + ix`` and
  position ``(ix/x_size*width - width/2, iy/y_size*height - height/2, z)``: the
  grid is centred on the origin and ``z`` comes from the height function (0 for
  a flat grid).
* Two triangles per quad, ``2*x_size*y_size`` in all, quads in row-major order
  (iy outer, ix inner) like the course notes' Unity loop. With
  ``vi = iy*(x_size+1) + ix`` and ``r = x_size + 1``:

  - ``winding="cw"`` (the notes' Unity order): ``(vi, vi+r, vi+1)`` and
    ``(vi+1, vi+r, vi+r+1)``. Seen from +z (x right, y up) these run
    clockwise: signed area < 0. Unity culls counter-clockwise triangles, so they
    are front faces there; under OpenGL's default ``glFrontFace(GL_CCW)`` a camera
    on +z sees their back and culls them.
  - ``winding="ccw"``: the same triangles with their last two indices swapped,
    ``(vi, vi+1, vi+r)`` and ``(vi+1, vi+r+1, vi+r)``: counter-clockwise seen
    from +z, the front faces for OpenGL with the camera on +z (and what OBJ,
    glTF, STL and PLY files assume).

* Normals point to the side from which the triangles are meant to be seen, +z
  (the camera side in both conventions): for ``"ccw"`` that is the right-hand
  rule ``(b-a) x (c-a)``, for ``"cw"`` the left-hand rule ``(c-a) x (b-a)``
  (Unity's world is left-handed). On a flat grid every normal is (0, 0, 1).

  - ``normals="smooth"``: per-vertex normals, the area-weighted mean of the
    adjacent triangles' normals (sum of the unnormalized cross products),
    normalized; shading interpolates them and fakes a curved surface.
  - ``normals="flat"``: every triangle gets its own three vertices (vertices
    are not shared, ``3 * triangle_count`` of them) carrying the triangle's
    unit normal; ``Grid.source_index`` says which lattice vertex each came from.

* UVs: ``uv_division="float"`` gives ``u = ix/x_size, v = iy/y_size`` in [0, 1].
  ``uv_division="integer"`` reproduces the mistake the notes warn about
  (``x / xSize`` with two ints in C#): ``u = ix // x_size`` and
  ``v = iy // y_size``, which is 0 everywhere except 1 on the last column
  (and row): every quad away from the last column and row samples the one
  texel at (0, 0), and the whole texture is squeezed into that last strip.
* Height presets (for the browser, where callables cannot be sent), with
  ``(u, v) = (ix/x_size, iy/y_size)`` the lattice position in the unit square
  and ``A`` the amplitude:

  - ``"flat"``: ``z = 0``;
  - ``"wave"``: ``z = A sin(2 pi u) cos(2 pi v)``;
  - ``"bump"``: ``z = A exp(-((u - 1/2)^2 + (v - 1/2)^2) / (2 * 0.2^2))``, a Gaussian of sigma 0.2;
  - ``"saddle"``: ``z = A ((2u - 1)^2 - (2v - 1)^2)``.

* Caps: ``1 <= x_size, y_size <= MAX_GRID`` (256, i.e. at most 66 049 lattice
  vertices and 131 072 triangles); extents, amplitudes and heights within
  :data:`MAX_COORD` (so every cross product stays finite). Bad input raises
  ``ValueError`` naming the argument. Exports declare their work (``@cost``): trimesh's
  OBJ writer formats text per vertex and is about 20 times slower than the binary formats.
* trimesh is imported lazily, only by :func:`to_trimesh` and the exporters, so
  the Bezier page never loads it.

* The index figure (:func:`index_figure`) steps through the two generation loops of
  :func:`grid` on a small grid: step 0 is empty, steps ``1..V`` add the vertices in
  index order (the vertex loop), steps ``V+1..V+F`` add the triangles in index-buffer
  order (the triangle loop, two per quad), and step ``V+F+1`` is the finished grid.

* The cylinder (:func:`cylinder`) wraps the grid around the z axis, u around and v along: the
  seam column is stored twice (one UV each); :func:`tangents` gives per-vertex tangent frames
  (Lengyel 2001) for normal mapping; :func:`seam_figure` draws both.

Browser entry points (see ``casteljau.registry``): ``figure``, ``export``, ``budget``, ``index_figure``,
``cylinder``, ``seam_figure``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from typing import Annotated, Any, Literal, TypedDict

import numpy as np

from casteljau._validate import as_float_array, check_choice, check_float, check_int
from casteljau.api import Integral, NDArray, Range, checked, cost

__all__ = [
    "DIAGONALS",
    "EXPORT_FORMATS",
    "FIGURE_NORMALS",
    "HEIGHT_PRESETS",
    "MAX_AMPLITUDE",
    "MAX_COORD",
    "MAX_GRID",
    "MAX_UINT16_VERTICES",
    "NORMAL_MODES",
    "VERTEX_BYTES",
    "UV_DIVISIONS",
    "WINDINGS",
    "Grid",
    "MeshBudget",
    "MeshFigure",
    "budget",
    "export",
    "face_normals",
    "export_grid",
    "figure",
    "grid",
    "height_preset",
    "index_figure",
    "IndexFigure",
    "INDEX_MAX_X",
    "INDEX_MAX_Y",
    "INDEX_MAX_STEP",
    "signed_areas",
    "to_trimesh",
    "wire_edges",
    "Cylinder",
    "SeamFigure",
    "cylinder",
    "seam_figure",
    "tangents",
    "NormalError",
    "normal_error",
    "preset_normals",
]

# What the page may call, through casteljau.registry (as "mesh.<function>").
__browser__ = [
    "figure",
    "export",
    "budget",
    "index_figure",
    "cylinder",
    "seam_figure",
    "normal_error",
]

#: Largest x_size or y_size accepted: keeps memory bounded (66 049 vertices, 131 072 triangles).
MAX_GRID = 256
#: Most vertices a mesh with 16-bit indices may have: indices 0..65534, since the largest value,
#: 65 535 = 0xFFFF, is the primitive-restart index in WebGL 2 and is forbidden in glTF indices.
MAX_UINT16_VERTICES = 65_535
#: Bytes per vertex of the book's vertex layout: position (3), normal (3) and UV (2) as float32.
VERTEX_BYTES = 32
#: Largest |extent|, |amplitude| or |height| accepted by :func:`grid`.
MAX_COORD = 1e9
#: Largest |amplitude| of the browser figure's unit grid.
MAX_AMPLITUDE = 100.0
#: Largest grid of the index figure (:func:`index_figure`): x_size <= 6, y_size <= 4, so every label stays legible.
INDEX_MAX_X = 6
INDEX_MAX_Y = 4
#: Last step of the largest index figure, V + F + 1 = 35 + 48 + 1; any step from a grid's own last one up
#: to this shows that grid finished.
INDEX_MAX_STEP = (INDEX_MAX_X + 1) * (INDEX_MAX_Y + 1) + 2 * INDEX_MAX_X * INDEX_MAX_Y + 1
WINDINGS = ("cw", "ccw")
NORMAL_MODES = ("smooth", "flat")
#: The figure's normal modes: ``"none"`` draws the grid unlit (with smooth normals in the buffers).
FIGURE_NORMALS = ("smooth", "flat", "none")
UV_DIVISIONS = ("float", "integer")
HEIGHT_PRESETS = ("flat", "wave", "bump", "saddle")
DIAGONALS = ("fixed", "flipped", "alternate", "shorter")
EXPORT_FORMATS = ("obj", "glb", "stl", "ply")

# sigma of the "bump" preset, in unit-square coordinates
_BUMP_SIGMA = 0.2
# Work units per exported vertex (casteljau.api.cost; about 20 ns each under Pyodide), measured
# on the figure's grids: trimesh writes OBJ text at ~12 us per vertex in CPython, binaries at ~0.5 us.
_EXPORT_COST = {"obj": 2000.0, "glb": 100.0, "stl": 100.0, "ply": 100.0}

GridSize = Annotated[int, Integral(), Range(1, MAX_GRID)]
Amplitude = Annotated[float, Range(-MAX_AMPLITUDE, MAX_AMPLITUDE)]
Height = Literal["flat", "wave", "bump", "saddle"]
Winding = Literal["cw", "ccw"]
FigureNormals = Literal["smooth", "flat", "none"]
UVDivision = Literal["float", "integer"]
ExportFormat = Literal["obj", "glb", "stl", "ply"]


class MeshBudget(TypedDict):
    """Result of :func:`budget`: the sizes of a grid's buffers."""

    vertices: int
    triangles: int
    indices: int
    index_type: str  #: "uint16" or "uint32", the smallest that can address every vertex
    index_bytes: int
    vertex_bytes: int
    vertices_per_triangle: float


class MeshFigure(TypedDict):
    """Result of :func:`figure`: GPU-ready buffers."""

    positions: NDArray  # (V, 3) float32
    normals: NDArray  # (V, 3) float32
    uvs: NDArray  # (V, 2) float32
    indices: NDArray  # (3F,) uint32
    wire: NDArray  # (2E,) uint32
    normal_lines: NDArray  # (2V, 3) float32
    vertex_count: int
    triangle_count: int
    lit: bool  # false for normals="none": the surface is drawn with its albedo only


class IndexFigure(TypedDict):
    """Result of :func:`index_figure`: a small grid's labels and one step of its generation loops."""

    positions: NDArray  # (V, 2) float64: the vertices seen from +z (x right, y up), fitted into the drawing box
    cell: float  # the side of a cell in drawing units
    label_positions: NDArray  # (V, 2) float64: where each vertex's label goes
    lattice: NDArray  # (V, 2) int64: each vertex's (x, y) lattice coordinates
    labels: NDArray  # (V,) int64: each vertex's index y * (x_size + 1) + x
    faces: NDArray  # (F, 3) int64: grid()'s triangles in the requested winding
    centroids: NDArray  # (F, 2) float64: where each triangle's number goes
    arrows: NDArray  # (F, 3, 2) float64: each triangle's corners pulled towards its centroid, in index order
    signed_areas: NDArray  # (F,) float64: seen from +z, > 0 counter-clockwise, < 0 clockwise
    quad_base: NDArray  # (Q,) int64: each quad's lower-left vertex vi, quads in loop order
    indices: NDArray  # (3F,) int64: the whole index buffer
    vertex_count: int
    triangle_count: int
    steps: int  # the grid's last step, V + F + 1
    step: int  # the step shown: min(step, steps)
    phase: str  # "start", "vertices", "triangles" or "done"
    vertices_shown: int  # vertices 0 .. vertices_shown-1 are drawn
    faces_shown: int  # triangles 0 .. faces_shown-1 are drawn; indices[:3 * faces_shown] are written
    current_vertex: int  # the vertex this step added, or -1
    current_face: int  # the triangle this step added, or -1
    current_quad: int  # the quad of current_face, or -1
    loop_x: int  # the loop variables of this step (x, y), or -1 outside the loops
    loop_y: int
    quad_slice: list[int]  # [start, stop) of the current quad's six entries in indices, or [0, 0]
    face_slice: list[int]  # [start, stop) of the current triangle's three entries in indices, or [0, 0]
    quad_indices: NDArray  # the current quad's six indices (empty outside the triangle loop)
    vertex_state: NDArray  # (V,) int64: 0 not yet added, 1 added, 2 added by this step
    face_state: NDArray  # (F,) int64: 0 not yet added, 1 added, 2 the current quad's first triangle, 3 added by this step
    entry_state: NDArray  # (3F,) int64: the same for each entry of the index buffer (0 not yet written)


@dataclasses.dataclass(frozen=True, eq=False)
class Grid:
    """A triangulated grid (see the module docstring for every convention).

    ``vertices`` (V, 3) float64; ``faces`` (F, 3) int64 indices into vertices in
    the requested winding; ``normals`` (V, 3) unit float64; ``uvs`` (V, 2)
    float64; ``source_index`` (V,) int64, the lattice vertex each vertex comes
    from (``arange(V)`` for smooth normals). The arrays are read-only.
    """

    vertices: np.ndarray
    faces: np.ndarray
    normals: np.ndarray
    uvs: np.ndarray
    source_index: np.ndarray
    x_size: int
    y_size: int
    width: float
    height: float
    winding: str
    normal_mode: str
    uv_division: str
    diagonal: str = "fixed"

    @property
    def vertex_count(self) -> int:
        """Number of vertices V."""
        return int(self.vertices.shape[0])

    @property
    def triangle_count(self) -> int:
        """Number of triangles F (always 2 * x_size * y_size)."""
        return int(self.faces.shape[0])


def height_preset(name: str, u: np.ndarray, v: np.ndarray, amplitude: float) -> np.ndarray:
    """Evaluate the named height preset at unit-square coordinates ``(u, v)``.

    Formulas (``A = amplitude``): flat ``0``; wave ``A sin(2 pi u) cos(2 pi v)``;
    bump ``A exp(-((u-1/2)^2 + (v-1/2)^2) / (2 * 0.2^2))``; saddle
    ``A ((2u-1)^2 - (2v-1)^2)``. ``|amplitude| <= MAX_COORD``.

    Examples
    --------
    >>> from casteljau.modeling import mesh
    >>> mesh.height_preset("saddle", [0.0, 0.5], [0.5, 0.0], 0.25).tolist()  # ridge along u, valley along v
    [0.25, -0.25]
    >>> float(mesh.height_preset("bump", 0.5, 0.5, 2.0))  # the Gaussian's peak is A
    2.0
    """
    name = check_choice("height", name, HEIGHT_PRESETS)
    amp = check_float("amplitude", amplitude, lo=-MAX_COORD, hi=MAX_COORD)
    u = as_float_array("u", u)
    v = as_float_array("v", v)
    return _preset(name, u, v, amp)


def _preset(name: str, u: np.ndarray, v: np.ndarray, amp: float) -> np.ndarray:
    if name == "flat":
        return np.zeros(np.broadcast_shapes(u.shape, v.shape))
    if name == "wave":
        return amp * np.sin(2.0 * np.pi * u) * np.cos(2.0 * np.pi * v)
    if name == "bump":
        return amp * np.exp(-((u - 0.5) ** 2 + (v - 0.5) ** 2) / (2.0 * _BUMP_SIGMA**2))
    return amp * ((2.0 * u - 1.0) ** 2 - (2.0 * v - 1.0) ** 2)


def _lattice_faces(x_size: int, y_size: int, winding: str, flip: np.ndarray | None = None) -> np.ndarray:
    """Triangle indices of the lattice, (2*x_size*y_size, 3) int64, quads row-major.

    ``flip`` (y_size, x_size) bool: the quads cut along the other diagonal (lower-left to upper-right).
    """
    r = x_size + 1
    ix, iy = np.meshgrid(np.arange(x_size, dtype=np.int64), np.arange(y_size, dtype=np.int64))
    a = (iy * r + ix).ravel()  # lower-left; b lower-right, c upper-left, d upper-right
    b, c, d = a + 1, a + r, a + r + 1
    t1 = np.stack([a, b, c], axis=1)  # counter-clockwise seen from +z, diagonal b-c
    t2 = np.stack([b, d, c], axis=1)
    if flip is not None:  # diagonal a-d
        f = flip.ravel()[:, None]
        t1 = np.where(f, np.stack([a, b, d], axis=1), t1)
        t2 = np.where(f, np.stack([a, d, c], axis=1), t2)
    if winding == "cw":  # the notes' Unity order: the last two indices swapped
        t1, t2 = t1[:, [0, 2, 1]], t2[:, [0, 2, 1]]
    return np.stack([t1, t2], axis=1).reshape(-1, 3)


def _front_normals(vertices: np.ndarray, faces: np.ndarray, winding: str) -> np.ndarray:
    """Unnormalized front-side normals of each face (length = twice the area)."""
    a, b, c = (vertices[faces[:, k]] for k in range(3))
    n = np.cross(b - a, c - a)
    return -n if winding == "cw" else n


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def _bounded_heights(z: np.ndarray, what: str) -> np.ndarray:
    if not np.all(np.isfinite(z)):
        raise ValueError(f"height_fn: {what} NaN or inf")
    if z.size and np.abs(z).max() > MAX_COORD:
        raise ValueError(f"height_fn: {what} heights beyond +-{MAX_COORD:g}")
    return z


def _heights(height_fn: Any, amplitude: float, x: np.ndarray, y: np.ndarray, u: np.ndarray, v: np.ndarray) -> Any:
    """Resolve ``height_fn`` into a (y_size+1, x_size+1) array of z values."""
    shape = x.shape
    if height_fn is None:
        return np.zeros(shape)
    if isinstance(height_fn, str):
        return _preset(check_choice("height_fn", height_fn, HEIGHT_PRESETS), u, v, amplitude)
    if callable(height_fn):
        try:
            z = np.asarray(height_fn(x, y), dtype=np.float64)
        except (TypeError, ValueError, ArithmeticError) as exc:
            raise ValueError(f"height_fn: calling it on the vertex coordinates failed ({exc})") from None
        try:
            z = np.broadcast_to(z, shape)
        except ValueError:
            raise ValueError(f"height_fn: returned shape {z.shape}, expected {shape}") from None
        return _bounded_heights(z, "returned")
    z = as_float_array("height_fn", height_fn)
    if z.shape == (shape[0] * shape[1],):
        z = z.reshape(shape)
    if z.shape != shape:
        raise ValueError(
            f"height_fn: a heights array must have shape {shape} or ({shape[0] * shape[1]},), got {z.shape}"
        )
    return _bounded_heights(z, "holds")


def grid(
    x_size: Any,
    y_size: Any,
    *,
    width: Any = 1.0,
    height: Any = 1.0,
    winding: str = "cw",
    uv_division: str = "float",
    height_fn: Callable[[np.ndarray, np.ndarray], np.ndarray] | str | Any = None,
    amplitude: Any = 0.25,
    normals: str = "smooth",
    diagonal: str = "fixed",
) -> Grid:
    """Build the grid of ``x_size`` by ``y_size`` quads (conventions in the module docstring).

    ``width``, ``height``: the grid's extent along x and y (in [1e-6, MAX_COORD]).
    ``winding``: ``"cw"`` (the notes' Unity order, the default) or ``"ccw"`` (OpenGL).
    ``uv_division``: ``"float"`` or ``"integer"`` (the teaching switch).
    ``height_fn``: ``None`` (flat); a vectorized callable ``f(x, y) -> z`` called
    once with the (y_size+1, x_size+1) arrays of the vertices' world x and y; an
    array of heights, shape (y_size+1, x_size+1) or ((x_size+1)(y_size+1),) in
    vertex order; or a preset name from :data:`HEIGHT_PRESETS` scaled by
    ``amplitude`` (ignored otherwise). Heights lie within ``+-MAX_COORD``.
    ``normals``: ``"smooth"`` or ``"flat"`` (flat normals unshare the vertices: 3 per triangle).
    ``diagonal``: how each quad is cut (:data:`DIAGONALS`): ``"fixed"`` along lower-right to
    upper-left, the notes' triangles; ``"flipped"`` along lower-left to upper-right; ``"alternate"``
    flipped where ``ix + iy`` is odd (a checkerboard of the two); ``"shorter"`` along whichever
    diagonal is shorter in 3D (ties keep ``"fixed"``), which on a height field follows a valley
    rather than cutting across it.

    Returns a :class:`Grid`. Unity's tutorial equivalent: Catlike Coding,
    "Procedural Grid" (2015), which the course notes follow.

    Examples
    --------
    >>> from casteljau.modeling import mesh
    >>> g = mesh.grid(2, 1, width=2.0)  # 2 x 1 quads: 3 x 2 vertices, 4 triangles
    >>> g.vertex_count, g.triangle_count
    (6, 4)
    >>> g.vertices[:3].tolist()  # the first row, y = -height/2
    [[-1.0, -0.5, 0.0], [0.0, -0.5, 0.0], [1.0, -0.5, 0.0]]
    >>> g.faces[:2].tolist()  # the notes' Unity (clockwise) order: (vi, vi+r, vi+1), (vi+1, vi+r, vi+r+1)
    [[0, 3, 1], [1, 3, 4]]
    """
    xs = check_int("x_size", x_size, lo=1, hi=MAX_GRID)
    ys = check_int("y_size", y_size, lo=1, hi=MAX_GRID)
    w = check_float("width", width)
    h = check_float("height", height)
    if not 1e-6 <= w <= MAX_COORD:
        raise ValueError(f"width: must lie in [1e-06, {MAX_COORD:g}], got {w}")
    if not 1e-6 <= h <= MAX_COORD:
        raise ValueError(f"height: must lie in [1e-06, {MAX_COORD:g}], got {h}")
    winding = check_choice("winding", winding, WINDINGS)
    uv_division = check_choice("uv_division", uv_division, UV_DIVISIONS)
    normals = check_choice("normals", normals, NORMAL_MODES)
    diagonal = check_choice("diagonal", diagonal, DIAGONALS)
    amp = check_float("amplitude", amplitude, lo=-MAX_COORD, hi=MAX_COORD)
    return _grid(xs, ys, w, h, winding, uv_division, height_fn, amp, normals, diagonal)


def _flip_mask(diagonal: str, verts: np.ndarray, xs: int, ys: int) -> np.ndarray | None:
    """Which quads take the lower-left to upper-right diagonal, (ys, xs) bool, or None for none."""
    if diagonal == "fixed":
        return None
    iy, ix = np.meshgrid(np.arange(ys), np.arange(xs), indexing="ij")
    if diagonal == "flipped":
        return np.ones((ys, xs), dtype=bool)
    if diagonal == "alternate":
        return (ix + iy) % 2 == 1
    p = verts.reshape(ys + 1, xs + 1, 3)
    ad = np.linalg.norm(p[1:, 1:] - p[:-1, :-1], axis=-1)
    bc = np.linalg.norm(p[1:, :-1] - p[:-1, 1:], axis=-1)
    return ad < bc


def _grid(
    xs: int, ys: int, w: float, h: float, winding: str, uv_division: str, height_fn: Any, amp: float, normals: str,
    diagonal: str = "fixed",
) -> Grid:
    ix, iy = np.meshgrid(np.arange(xs + 1, dtype=np.int64), np.arange(ys + 1, dtype=np.int64))
    u, v = ix / xs, iy / ys
    x, y = u * w - w / 2.0, v * h - h / 2.0
    z = _heights(height_fn, amp, x, y, u, v)
    verts = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    if uv_division == "float":
        uvs = np.stack([u, v], axis=-1).reshape(-1, 2)
    else:  # the integer-division mistake: C# int / int truncates
        uvs = np.stack([ix // xs, iy // ys], axis=-1).reshape(-1, 2).astype(np.float64)
    faces = _lattice_faces(xs, ys, winding, _flip_mask(diagonal, verts, xs, ys))
    face_n = _front_normals(verts, faces, winding)

    if normals == "smooth":
        # area-weighted: add each face's unnormalized normal to its three vertices. Each
        # face's front normal has z = w h / (xs ys) > 0 (the lattice never folds in XY), so
        # no sum vanishes.
        vnorm = _smooth(verts, faces, face_n)
        source = np.arange(len(verts), dtype=np.int64)
    else:
        source = faces.ravel().copy()
        verts = verts[source]
        uvs = uvs[source]
        vnorm = np.repeat(_unit(face_n), 3, axis=0)
        faces = np.arange(len(source), dtype=np.int64).reshape(-1, 3)

    arrays = [verts, faces, vnorm, uvs, source]
    for arr in arrays:
        arr.setflags(write=False)
    return Grid(verts, faces, vnorm, uvs, source, xs, ys, w, h, winding, normals, uv_division, diagonal)


def _check_grid(grid_: Any) -> Grid:
    if not isinstance(grid_, Grid):
        # ValueError, not TypeError: the engine reports every bad argument the same way
        raise ValueError(f"grid_: expected a casteljau.modeling.mesh.Grid, got {type(grid_).__name__}")  # noqa: TRY004
    return grid_


def signed_areas(grid_: Grid) -> np.ndarray:
    """Signed area of each triangle projected on the XY plane, seen from +z (x right, y up).

    ``((b-a) x (c-a))_z / 2``: positive for counter-clockwise, negative for
    clockwise triangles.

    Examples
    --------
    >>> from casteljau.modeling import mesh
    >>> mesh.signed_areas(mesh.grid(1, 1, winding="ccw")).tolist()  # two halves of the unit quad
    [0.5, 0.5]
    >>> mesh.signed_areas(mesh.grid(1, 1, winding="cw")).tolist()
    [-0.5, -0.5]
    """
    v, f = _check_grid(grid_).vertices, grid_.faces
    a, b, c = v[f[:, 0], :2], v[f[:, 1], :2], v[f[:, 2], :2]
    return 0.5 * ((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1]))


def face_normals(vertices: Any, faces: Any, winding: str = "cw") -> np.ndarray:
    """Unit normal of each triangle on its front side, (F, 3) float64.

    ``vertices`` (V, 3) finite floats; ``faces`` (F, 3) vertex indices in [0, V);
    ``winding`` says which order faces the viewer (module docstring): ``"ccw"``
    takes the right-hand rule ``(b-a) x (c-a)``, ``"cw"`` (the notes' Unity
    order) its opposite ``(c-a) x (b-a)``. The same kernel gives :func:`grid`'s
    flat normals. A degenerate (zero-area) triangle is refused.

    Examples
    --------
    >>> from casteljau.modeling import mesh
    >>> quad = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]]
    >>> mesh.face_normals(quad, [[0, 1, 2]], "ccw").tolist()
    [[0.0, 0.0, 1.0]]
    >>> mesh.face_normals(quad, [[0, 2, 1]], "cw")[0, 2]  # clockwise seen from +z: front is +z too
    np.float64(1.0)
    >>> g = mesh.grid(2, 2, winding="ccw", height_fn="wave", normals="flat")
    >>> bool(np.allclose(mesh.face_normals(g.vertices, g.faces, "ccw"), g.normals[g.faces[:, 0]]))
    True
    """
    v = as_float_array("vertices", vertices, ndim=2, last=3, max_size=3 * (MAX_GRID + 1) ** 2 * 6)
    f = _check_faces(faces, len(v))
    winding = check_choice("winding", winding, WINDINGS)
    n = _front_normals(v, f, winding)
    if np.any(np.linalg.norm(n, axis=1) == 0.0):
        raise ValueError("faces: contains a degenerate (zero-area) triangle")
    return _unit(n)


def wire_edges(grid_: Grid) -> np.ndarray:
    """The unique triangle edges as (E, 2) vertex-index pairs, for a wireframe.

    Edges are identified by their lattice endpoints (``source_index``), so with
    flat normals a shared edge is still drawn once. For a grid,
    ``E = x_size (y_size+1) + y_size (x_size+1) + x_size y_size`` (horizontal,
    vertical and diagonal edges).

    Examples
    --------
    >>> from casteljau.modeling import mesh
    >>> mesh.wire_edges(mesh.grid(1, 1, winding="ccw")).tolist()  # 4 sides and the diagonal 1-2
    [[0, 1], [1, 2], [2, 0], [1, 3], [3, 2]]
    >>> len(mesh.wire_edges(mesh.grid(3, 2, normals="flat")))  # 3*3 + 2*4 + 3*2
    23
    """
    f = _check_grid(grid_).faces
    pairs = np.stack([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]], axis=1).reshape(-1, 2)
    src = grid_.source_index[pairs]
    key = np.sort(src, axis=1)
    n = np.int64(grid_.source_index.max() + 1)
    _, first = np.unique(key[:, 0] * n + key[:, 1], return_index=True)
    return pairs[np.sort(first)]


def to_trimesh(grid_: Grid) -> Any:
    """The grid as a ``trimesh.Trimesh`` (imported here, lazily), vertices kept as they are.

    ``process=False`` keeps the vertex order and the unshared vertices of flat
    normals; vertex normals and UVs are attached (UVs through a
    ``TextureVisuals`` with an image-less PBR material, which needs no Pillow).

    Examples
    --------
    >>> from casteljau.modeling import mesh
    >>> tm = mesh.to_trimesh(mesh.grid(2, 2, winding="ccw"))
    >>> tm.vertices.shape, tm.faces.shape, float(tm.area)  # the unit square
    ((9, 3), (8, 3), 1.0)
    """
    _check_grid(grid_)
    import trimesh

    material = trimesh.visual.material.PBRMaterial(name="casteljau_grid", baseColorFactor=[255, 255, 255, 255])
    visual = trimesh.visual.TextureVisuals(uv=np.array(grid_.uvs), material=material)
    return trimesh.Trimesh(
        vertices=np.array(grid_.vertices),
        faces=np.array(grid_.faces),
        vertex_normals=np.array(grid_.normals),
        visual=visual,
        process=False,
    )


def export_grid(grid_: Grid, format: str = "obj") -> bytes:
    """Export a :class:`Grid` through trimesh as the bytes of an OBJ, GLB, STL or PLY file.

    The triangles are written in the grid's winding as they are: these formats
    take counter-clockwise (right-hand rule) triangles as front faces, so a
    ``"cw"`` export shows its back from +z in other software (the teaching
    point). OBJ: one self-contained text file with ``v``/``vt``/``vn``/``f`` lines
    (the ``mtllib``/``usemtl`` lines, which would point to a file that is not
    part of the download, are dropped). STL stores no UVs, no vertex normals
    (only one facet normal per triangle, so smooth shading is lost) and no shared
    vertices (every triangle has its own three).

    Examples
    --------
    >>> from casteljau.modeling import mesh
    >>> obj = mesh.export_grid(mesh.grid(1, 1, winding="ccw"), "obj").decode()
    >>> [sum(line.startswith(k + " ") for line in obj.splitlines()) for k in ("v", "vt", "vn", "f")]
    [4, 4, 4, 2]
    >>> mesh.export_grid(mesh.grid(1, 1), "glb")[:4]  # binary glTF magic
    b'glTF'
    """
    fmt = check_choice("format", format, EXPORT_FORMATS)
    mesh = to_trimesh(grid_)
    data = mesh.export(file_type=fmt)
    if fmt == "obj":
        text = data if isinstance(data, str) else data.decode("utf-8")
        lines = [ln for ln in text.splitlines() if not ln.startswith(("mtllib", "usemtl"))]
        return ("\n".join(lines) + "\n").encode("utf-8")
    return bytes(data)


def _figure_grid(x_size: int, y_size: int, amplitude: float, height: str, winding: str, normals: str, uv: str) -> Grid:
    """The figure's unit grid (arguments validated by the front end)."""
    return _grid(x_size, y_size, 1.0, 1.0, winding, uv, height, amplitude, "smooth" if normals == "none" else normals)


@checked
def figure(
    x_size: GridSize,
    y_size: GridSize,
    amplitude: Amplitude = 0.25,
    height: Height = "wave",
    winding: Winding = "ccw",
    normals: FigureNormals = "smooth",
    uv_division: UVDivision = "float",
    normal_length: Annotated[float, Range(0.0, MAX_AMPLITUDE)] = 0.08,
) -> MeshFigure:
    """GPU-ready buffers of a unit grid (width = height = 1) for the mesh figure.

    ``height`` is a preset name (:data:`HEIGHT_PRESETS`) scaled by ``amplitude``
    (``|amplitude| <= MAX_AMPLITUDE``); ``normals`` is one of :data:`FIGURE_NORMALS`:
    ``"none"`` builds smooth normals for the buffers and reports ``lit = False`` (the
    figure then draws the albedo unlit); the other options are those of :func:`grid`.
    ``0 <= normal_length <= MAX_AMPLITUDE``. Returns a :class:`MeshFigure`:

    * ``"positions"`` (V, 3), ``"normals"`` (V, 3), ``"uvs"`` (V, 2): float32;
    * ``"indices"`` (3F,) uint32: the triangle index buffer in the requested winding;
    * ``"wire"`` (2E,) uint32: line-index pairs of the unique triangle edges;
    * ``"normal_lines"`` (2V, 3) float32: for every vertex the segment from it to
      ``vertex + normal_length * normal`` (consecutive rows are one segment);
    * ``"vertex_count"``, ``"triangle_count"``: ints; ``"lit"``: bool.

    Examples
    --------
    >>> from casteljau.modeling import mesh
    >>> f = mesh.figure(2, 1, height="flat")
    >>> f["vertex_count"], f["triangle_count"], f["indices"].tolist()  # counter-clockwise (OpenGL) by default
    (6, 4, [0, 1, 3, 1, 4, 3, 1, 2, 4, 2, 5, 4])
    >>> f["normals"][0].tolist(), f["lit"], mesh.figure(2, 1, normals="none")["lit"]
    ([0.0, 0.0, 1.0], True, False)
    """
    g = _figure_grid(x_size, y_size, amplitude, height, winding, normals, uv_division)
    lines = np.empty((2 * g.vertex_count, 3), dtype=np.float32)
    lines[0::2] = g.vertices
    lines[1::2] = g.vertices + normal_length * g.normals
    return {
        "positions": g.vertices.astype(np.float32),
        "normals": g.normals.astype(np.float32),
        "uvs": g.uvs.astype(np.float32),
        "indices": g.faces.astype(np.uint32).ravel(),
        "wire": wire_edges(g).astype(np.uint32).ravel(),
        "normal_lines": lines,
        "vertex_count": g.vertex_count,
        "triangle_count": g.triangle_count,
        "lit": normals != "none",
    }


def _export_cost(x_size: int, y_size: int, normals: str = "smooth", format: str = "obj", **_: Any) -> float:
    vertices = 6 * x_size * y_size if normals == "flat" else (x_size + 1) * (y_size + 1)
    return vertices * _EXPORT_COST.get(format, _EXPORT_COST["obj"])


@checked
@cost(_export_cost, reduce="x_size")
def export(
    x_size: GridSize,
    y_size: GridSize,
    amplitude: Amplitude = 0.25,
    height: Height = "wave",
    winding: Winding = "ccw",
    normals: FigureNormals = "smooth",
    uv_division: UVDivision = "float",
    format: ExportFormat = "obj",
) -> bytes:
    """The figure's mesh (same arguments as :func:`figure`) as the bytes of a mesh file.

    ``format``: one of :data:`EXPORT_FORMATS` (``"obj"``, ``"glb"``, ``"stl"``,
    ``"ply"``); see :func:`export_grid` for what each file holds. ``normals="none"``
    exports smooth normals (what the figure's buffers hold).

    Examples
    --------
    >>> from casteljau.modeling import mesh
    >>> stl = mesh.export(3, 2, format="stl")  # binary STL: 80-byte header, count, 50 bytes a triangle
    >>> int.from_bytes(stl[80:84], "little"), len(stl) == 84 + 50 * 12
    (12, True)
    """
    return export_grid(_figure_grid(x_size, y_size, amplitude, height, winding, normals, uv_division), format)


@checked
def budget(x_size: GridSize, y_size: GridSize, normals: Literal["smooth", "flat"] = "smooth") -> MeshBudget:
    """Buffer sizes of an ``x_size`` x ``y_size`` grid, shared (``"smooth"``) or split (``"flat"``) vertices.

    Shared vertices: ``(x_size + 1)(y_size + 1)``; flat normals stored per vertex give every
    triangle its own three, ``6 x_size y_size`` (as :func:`grid` builds them). Triangles
    ``2 x_size y_size``, indices three per triangle. ``index_type`` is ``"uint16"`` while the
    vertex count is at most :data:`MAX_UINT16_VERTICES` and ``"uint32"`` beyond (the
    grid's cap of 256 x 256 has 66 049 vertices); ``index_bytes`` and ``vertex_bytes``
    (:data:`VERTEX_BYTES` per vertex) are the buffer sizes in that layout;
    ``vertices_per_triangle`` is vertices / triangles, the fewest vertex-shader runs per
    triangle a perfect post-transform cache could reach (3 when nothing is shared).

    Examples
    --------
    >>> b = budget(8, 6)
    >>> b["vertices"], b["triangles"], b["indices"], b["index_type"], b["index_bytes"]
    (63, 96, 288, 'uint16', 576)
    >>> budget(8, 6, "flat")["vertices"], budget(256, 256)["vertices"], budget(256, 256)["index_type"]
    (288, 66049, 'uint32')
    """
    triangles = 2 * x_size * y_size
    vertices = 3 * triangles if normals == "flat" else (x_size + 1) * (y_size + 1)
    wide = vertices > MAX_UINT16_VERTICES
    return {
        "vertices": vertices,
        "triangles": triangles,
        "indices": 3 * triangles,
        "index_type": "uint32" if wide else "uint16",
        "index_bytes": 3 * triangles * (4 if wide else 2),
        "vertex_bytes": vertices * VERTEX_BYTES,
        "vertices_per_triangle": vertices / triangles,
    }


@checked
def index_figure(
    x_size: Annotated[int, Integral(), Range(1, INDEX_MAX_X)] = 3,
    y_size: Annotated[int, Integral(), Range(1, INDEX_MAX_Y)] = 2,
    winding: Winding = "cw",
    step: Annotated[int, Integral(), Range(0, INDEX_MAX_STEP)] = INDEX_MAX_STEP,
    box_width: Annotated[float, Range(1e-3, MAX_AMPLITUDE)] = 6.0,
    box_height: Annotated[float, Range(1e-3, MAX_AMPLITUDE)] = 4.0,
    shrink: Annotated[float, Range(0.0, 1.0)] = 0.55,
    label_dx: Annotated[float, Range(-1.0, 1.0)] = -0.12,
    label_dy: Annotated[float, Range(-1.0, 1.0)] = 0.12,
) -> IndexFigure:
    """A small flat grid seen from +z with every index labelled, at one step of its generation loops.

    The grid is :func:`grid`'s (same vertex order, same triangles in the same winding), with
    square cells fitted into a ``box_width`` x ``box_height`` drawing box centred on the origin
    (cell side ``min(box_width / x_size, box_height / y_size)``). Labels follow
    ``i = y * (x_size + 1) + x``. Steps (``V = (x_size+1)(y_size+1)``, ``F = 2 x_size y_size``):

    * ``0``: nothing yet (phase ``"start"``);
    * ``1 .. V``: the vertex loop (``y`` outer, ``x`` inner) has added vertex ``step - 1``;
    * ``V+1 .. V+F``: the triangle loop has added triangle ``j = step - V - 1``, the
      ``j % 2``-th of quad ``q = j // 2``, whose six indices are ``indices[6q : 6q+6]``;
    * ``V+F+1`` (and any larger step up to :data:`INDEX_MAX_STEP`): the finished grid (``"done"``).

    ``arrows[f]`` are triangle ``f``'s corners in index order pulled towards its centroid
    (``c + shrink (v - c)``): drawn as a polyline a -> b -> c they show the winding, clockwise
    on screen for ``"cw"`` (signed area < 0) and counter-clockwise for ``"ccw"``. Vertex labels
    go at ``positions + cell (label_dx, label_dy)`` (``label_positions``; the default, up and to
    the left, puts them on the quad diagonal through the vertex, clear of the triangle numbers).

    Examples
    --------
    >>> from casteljau.modeling import mesh
    >>> f = mesh.index_figure(3, 2, "cw", step=13)  # V = 12, so step 13 is the first triangle
    >>> f["phase"], f["current_face"], f["faces"][0].tolist(), f["quad_indices"].tolist()
    ('triangles', 0, [0, 4, 1], [0, 4, 1, 1, 4, 5])
    >>> f["labels"][5].tolist(), f["lattice"][5].tolist()  # i = y * (x_size + 1) + x = 1 * 4 + 1
    (5, [1, 1])
    >>> g = mesh.index_figure(3, 2, "ccw", step=5)  # the vertex loop: vertex 4 is (0, 1)
    >>> g["phase"], g["current_vertex"], g["loop_x"], g["loop_y"], g["steps"]
    ('vertices', 4, 0, 1, 25)
    """
    xs, ys = int(x_size), int(y_size)
    r = xs + 1
    cell = min(box_width / xs, box_height / ys)
    g = _grid(xs, ys, xs * cell, ys * cell, winding, "float", None, 0.0, "smooth")
    n_v, n_f = g.vertex_count, g.triangle_count
    lattice = np.stack([np.arange(n_v, dtype=np.int64) % r, np.arange(n_v, dtype=np.int64) // r], axis=1)
    labels = lattice[:, 1] * r + lattice[:, 0]
    pos = g.vertices[:, :2]
    corners = pos[g.faces]  # (F, 3, 2)
    centroids = corners.mean(axis=1)
    arrows = centroids[:, None, :] + shrink * (corners - centroids[:, None, :])
    indices = g.faces.ravel()
    quad_base = (np.arange(ys, dtype=np.int64)[:, None] * r + np.arange(xs, dtype=np.int64)[None, :]).ravel()

    steps = n_v + n_f + 1
    k = min(int(step), steps)
    cur_v = cur_f = cur_q = lx = ly = -1
    quad, tri = [0, 0], [0, 0]
    if k == 0:
        phase, shown_v, shown_f = "start", 0, 0
    elif k <= n_v:
        phase, shown_v, shown_f = "vertices", k, 0
        cur_v = k - 1
        lx, ly = int(lattice[cur_v, 0]), int(lattice[cur_v, 1])
    elif k < steps:
        phase, shown_v, shown_f = "triangles", n_v, k - n_v
        cur_f = k - n_v - 1
        cur_q = cur_f // 2
        lx, ly = cur_q % xs, cur_q // xs
        quad = [6 * cur_q, 6 * cur_q + 6]
        tri = [3 * cur_f, 3 * cur_f + 3]
    else:
        phase, shown_v, shown_f = "done", n_v, n_f
    vertex_state = (np.arange(n_v) < shown_v).astype(np.int64)
    face_state = (np.arange(n_f) < shown_f).astype(np.int64)
    if cur_v >= 0:
        vertex_state[cur_v] = 2
    if cur_f >= 0:
        face_state[2 * cur_q] = 2  # the quad's first triangle (the second is added after it)
        face_state[cur_f] = 3
    entry_state = np.repeat(face_state, 3)
    return {
        "positions": pos.copy(),
        "cell": float(cell),
        "label_positions": pos + cell * np.array([label_dx, label_dy]),
        "lattice": lattice,
        "labels": labels,
        "faces": np.array(g.faces),
        "centroids": centroids,
        "arrows": arrows,
        "signed_areas": signed_areas(g),
        "quad_base": quad_base,
        "indices": np.array(indices),
        "vertex_count": n_v,
        "triangle_count": n_f,
        "steps": steps,
        "step": k,
        "phase": phase,
        "vertices_shown": shown_v,
        "faces_shown": shown_f,
        "current_vertex": cur_v,
        "current_face": cur_f,
        "current_quad": cur_q,
        "loop_x": lx,
        "loop_y": ly,
        "quad_slice": quad,
        "face_slice": tri,
        "quad_indices": np.array(indices[quad[0] : quad[1]]),
        "vertex_state": vertex_state,
        "face_state": face_state,
        "entry_state": entry_state,
    }


# --- Wrapping the grid into a cylinder: the UV seam, welded normals, tangents -------------------------

#: Fewest quads around a cylinder (:func:`cylinder`): three make a prism, the coarsest closed tube.
CYLINDER_MIN_AROUND = 3
#: Largest quads around and along the seam figure's cylinder (:func:`seam_figure`).
SEAM_MAX_AROUND = 64
SEAM_MAX_ALONG = 32
# The seam figure's light: world direction towards the light, off the seam's side so that the two
# copies' normals (turned +-180/x_size degrees about the axis) get visibly different shading.
_SEAM_LIGHT = np.array([np.cos(-0.7) * np.cos(0.35), np.sin(-0.7) * np.cos(0.35), np.sin(0.35)])
# The seam line is drawn this much outside the surface (as a fraction of the radius), clear of it.
_SEAM_LIFT = 1.01
# Canvas of the seam figure (width, height), for the camera's aspect.
SEAM_CANVAS = (640, 400)

Around = Annotated[int, Integral(), Range(CYLINDER_MIN_AROUND, MAX_GRID)]
Extent = Annotated[float, Range(1e-6, MAX_COORD)]


class Cylinder(TypedDict):
    """Result of :func:`cylinder`: an open tube wrapped from an ``x_size`` x ``y_size`` grid."""

    positions: NDArray  # (V, 3) float64, V = (x_size + 1)(y_size + 1): the seam column is stored twice
    normals: NDArray  # (V, 3) float64 unit, area-weighted smooth normals (averaged over the seam copies if welded)
    uvs: NDArray  # (V, 2) float64: u = ix / x_size around, v = iy / y_size along
    tangents: NDArray  # (V, 4) float64: unit tangent T (xyz) and handedness w = +-1 (:func:`tangents`)
    indices: NDArray  # (F, 3) int64, counter-clockwise seen from outside (normals point outwards)
    seam: NDArray  # (2, y_size + 1) int64: the u = 0 copies (row 0) and the u = 1 copies (row 1), bottom to top
    vertex_count: int
    triangle_count: int
    shared_vertex_count: int  # x_size (y_size + 1): the vertices a tube needs when nothing but position is stored
    seam_angle_deg: float  # largest angle between the normals of two copies of one seam vertex


class SeamLabel(TypedDict):
    """A text label at canvas pixels (the seam figure has none; the kit's scene takes the list)."""

    text: str
    x: float
    y: float
    visible: bool


class SeamView(TypedDict):
    """The seam figure's camera (:func:`casteljau.raster.camera.orbit`) and light."""

    view_proj_gl: NDArray  # (16,) float32, column-major
    max_pitch: float
    light: NDArray  # (3,) unit direction towards the light
    labels: list[SeamLabel]  # empty: the figure names its parts in the legend


class SeamFigure(TypedDict):
    """Result of :func:`seam_figure`: GPU-ready buffers of the cylinder, its seam and its tangent frames."""

    positions: NDArray  # (V, 3) float32
    normals: NDArray  # (V, 3) float32
    uvs: NDArray  # (V, 2) float32
    indices: NDArray  # (3F,) uint32
    seam_lines: NDArray  # (2 y_size, 3) float32: the seam, as segment pairs, just outside the surface
    tangent_lines: NDArray  # (2V, 3) float32: from each vertex along T
    bitangent_lines: NDArray  # (2V, 3) float32: along B = w (N x T)
    normal_lines: NDArray  # (2V, 3) float32: along N
    seam_vertices: NDArray  # (2 (y_size + 1),) int64: the seam's u = 0 copies, then its u = 1 copies
    vertex_count: int
    triangle_count: int
    shared_vertex_count: int
    seam_angle_deg: float
    handedness: NDArray  # (V,) float32: each vertex's w
    view: SeamView


def _smooth(vertices: np.ndarray, faces: np.ndarray, face_n: np.ndarray, group: np.ndarray | None = None) -> np.ndarray:
    """Area-weighted smooth normals: each face's unnormalized normal added to its corners, normalized.

    With ``group`` (V,) the sums are pooled per group (``group[i]`` names vertex ``i``'s group, e.g. the
    one position that several copies share) and every member gets its group's normal.
    """
    corner = faces.ravel().astype(np.intp)  # bincount needs intp (int32 in Pyodide)
    if group is not None:
        corner = group.astype(np.intp)[corner]
    acc = np.stack([np.bincount(corner, weights=np.repeat(face_n[:, k], 3), minlength=len(vertices)) for k in range(3)], axis=1)
    if group is not None:
        acc = acc[group]
    return _unit(acc)


def _tangents(p: np.ndarray, n: np.ndarray, uv: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Kernel of :func:`tangents` (inputs validated; ``n`` unit)."""
    f0, f1, f2 = (faces[:, k].astype(np.intp) for k in range(3))
    e1, e2 = p[f1] - p[f0], p[f2] - p[f0]
    d1, d2 = uv[f1] - uv[f0], uv[f2] - uv[f0]
    det = d1[:, 0] * d2[:, 1] - d2[:, 0] * d1[:, 1]
    r = np.divide(1.0, det, out=np.zeros_like(det), where=det != 0.0)  # a face without UV area adds nothing
    sdir = (e1 * d2[:, 1:2] - e2 * d1[:, 1:2]) * r[:, None]  # dP/du
    tdir = (e2 * d1[:, 0:1] - e1 * d2[:, 0:1]) * r[:, None]  # dP/dv
    corner = faces.ravel().astype(np.intp)

    def gather(d: np.ndarray) -> np.ndarray:
        return np.stack([np.bincount(corner, weights=np.repeat(d[:, k], 3), minlength=len(p)) for k in range(3)], axis=1)

    s, t = gather(sdir), gather(tdir)
    ortho = s - n * np.sum(n * s, axis=1, keepdims=True)  # Gram-Schmidt against the normal
    length = np.linalg.norm(ortho, axis=1)
    scale = np.maximum(np.linalg.norm(s, axis=1), 1e-300)
    bad = length <= 1e-12 * scale
    if np.any(bad):  # no usable dP/du (no UV area, or dP/du along n): any unit vector perpendicular to n
        nb = n[bad]
        axis = np.where(np.abs(nb[:, 0:1]) < 0.9, np.array([[1.0, 0.0, 0.0]]), np.array([[0.0, 1.0, 0.0]]))
        ortho[bad] = axis - nb * np.sum(nb * axis, axis=1, keepdims=True)
        length[bad] = np.linalg.norm(ortho[bad], axis=1)
    tan = ortho / length[:, None]
    w = np.where(np.sum(np.cross(n, tan) * t, axis=1) < 0.0, -1.0, 1.0)
    return np.concatenate([tan, w[:, None]], axis=1)


def tangents(positions: Any, normals: Any, uvs: Any, faces: Any) -> np.ndarray:
    """Per-vertex tangents for normal mapping, (V, 4) float64: unit tangent ``T`` and handedness ``w``.

    ``positions`` (V, 3), ``normals`` (V, 3, not zero; normalized here), ``uvs`` (V, 2), all finite;
    ``faces`` (F, 3) integer indices in [0, V). Lengyel's method (E. Lengyel, "Computing Tangent
    Space Basis Vectors for an Arbitrary Mesh", 2001): for a triangle with edges
    ``e1 = p1 - p0``, ``e2 = p2 - p0`` and UV differences ``(du1, dv1)``, ``(du2, dv2)``,

    ``dP/du = (dv2 e1 - dv1 e2) / (du1 dv2 - du2 dv1)``, ``dP/dv = (du1 e2 - du2 e1) / (du1 dv2 - du2 dv1)``;

    each vertex sums them over its triangles (a triangle whose UVs have no area adds nothing),
    then ``T = normalize(s - N (N . s))`` (Gram-Schmidt against the normal ``N``) and
    ``w = sign((N x T) . t)`` with ``t`` the summed dP/dv: ``+1`` when ``B = N x T`` runs along
    +v, ``-1`` where the UVs are mirrored. A shader rebuilds ``B = w (N x T)`` and maps a
    tangent-space normal ``(x, y, z)`` to ``x T + y B + z N``. Where no usable dP/du exists,
    ``T`` is some unit vector perpendicular to ``N``. MikkTSpace (M. Mikkelsen, 2008), Unity's model-import default and
    what glTF 2.0 asks for when a file carries no tangents, refines the same construction with angle weights and splits
    vertices whose tangents disagree; on the book's grids both give the same directions.

    Examples
    --------
    >>> from casteljau.modeling import mesh
    >>> g = mesh.grid(2, 2, winding="ccw")  # u along +x, v along +y, normal +z
    >>> mesh.tangents(g.vertices, g.normals, g.uvs, g.faces)[0].tolist()
    [1.0, 0.0, 0.0, 1.0]
    >>> mirrored = g.uvs * [-1.0, 1.0] + [1.0, 0.0]  # u = 1 - x: the texture is mirrored
    >>> mesh.tangents(g.vertices, g.normals, mirrored, g.faces)[0].tolist()
    [-1.0, 0.0, 0.0, -1.0]
    """
    cap = 3 * (MAX_GRID + 1) ** 2 * 6
    p = as_float_array("positions", positions, ndim=2, last=3, max_size=cap)
    n = as_float_array("normals", normals, ndim=2, last=3, max_size=cap)
    uv = as_float_array("uvs", uvs, ndim=2, last=2, max_size=cap)
    if len(n) != len(p) or len(uv) != len(p):
        raise ValueError(f"normals, uvs: need one per position ({len(p)}), got {len(n)} and {len(uv)}")
    length = np.linalg.norm(n, axis=1)
    if np.any(length == 0.0) or not np.all(np.isfinite(length)):
        raise ValueError("normals: every normal must be finite and non-zero")
    f = _check_faces(faces, len(p))
    return _tangents(p, n / length[:, None], uv, f)


def _check_faces(faces: Any, n_vertices: int) -> np.ndarray:
    try:
        f = np.asarray(faces)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"faces: not an integer array ({exc})") from None
    if f.ndim != 2 or f.shape[1] != 3:
        raise ValueError(f"faces: expected shape (F, 3), got {f.shape}")
    if f.size and not np.issubdtype(f.dtype, np.integer):
        raise ValueError(f"faces: expected integer indices, got dtype {f.dtype}")
    f = f.astype(np.intp)
    if f.size and (f.min() < 0 or f.max() >= n_vertices):
        raise ValueError(f"faces: indices must lie in [0, {n_vertices - 1}]")
    return f


def _cylinder(xs: int, ys: int, radius: float, length: float, weld: bool) -> Cylinder:
    ix, iy = np.meshgrid(np.arange(xs + 1, dtype=np.int64), np.arange(ys + 1, dtype=np.int64))
    u, v = ix / xs, iy / ys
    angle = 2.0 * np.pi * u
    # the last column repeats the first exactly (cos 2 pi, sin 2 pi are not exactly 1, 0)
    angle[:, -1] = 0.0
    pos = np.stack([radius * np.cos(angle), radius * np.sin(angle), (v - 0.5) * length], axis=-1).reshape(-1, 3)
    uvs = np.stack([u, v], axis=-1).reshape(-1, 2)
    faces = _lattice_faces(xs, ys, "ccw")  # du x dv points outwards
    face_n = _front_normals(pos, faces, "ccw")
    group = None
    if weld:  # pool each u = 1 copy with its u = 0 twin: same position, different UVs
        group = (iy * (xs + 1) + ix % xs).ravel()
    normals = _smooth(pos, faces, face_n, group)
    seam = np.stack([np.arange(ys + 1, dtype=np.int64) * (xs + 1), np.arange(ys + 1, dtype=np.int64) * (xs + 1) + xs])
    a, b = normals[seam[0]], normals[seam[1]]
    angle_between = np.arctan2(np.linalg.norm(np.cross(a, b), axis=1), np.sum(a * b, axis=1))  # exact near 0
    return {
        "positions": pos,
        "normals": normals,
        "uvs": uvs,
        "tangents": _tangents(pos, normals, uvs, faces),
        "indices": faces,
        "seam": seam,
        "vertex_count": len(pos),
        "triangle_count": len(faces),
        "shared_vertex_count": xs * (ys + 1),
        "seam_angle_deg": float(np.degrees(angle_between).max()),
    }


@checked
def cylinder(x_size: Around, y_size: GridSize, radius: Extent = 0.4, length: Extent = 0.8, weld: bool = False) -> Cylinder:
    """The grid wrapped into an open cylinder: ``x_size`` quads around (u), ``y_size`` along the z axis (v).

    Lattice vertex ``(ix, iy)`` (index ``iy (x_size + 1) + ix``, as in :func:`grid`) sits at angle
    ``phi = 2 pi u`` with ``u = ix / x_size``: ``(radius cos phi, radius sin phi, (v - 1/2) length)``,
    ``v = iy / y_size``. The column ``ix = x_size`` (u = 1) lies exactly on the column ``ix = 0``
    (u = 0): the seam. Its vertices are stored twice because a vertex carries one UV, and the
    texture needs u = 1 on the last quad's side and u = 0 on the first's; so the tube has
    ``(x_size + 1)(y_size + 1)`` vertices, against ``x_size (y_size + 1)`` without UVs.
    Triangles are :func:`grid`'s counter-clockwise ones, which face outwards here
    (``dP/du x dP/dv`` is the outward radial direction).

    Normals are :func:`grid`'s area-weighted smooth normals (what Unity's ``RecalculateNormals``
    computes). Unwelded (``weld=False``), a seam copy only sees the triangles on its own side: it
    gets the normal of the first (u = 0) or last (u = 1) column of quads, turned by
    ``180 / x_size`` degrees from the radial direction, and the two copies differ by
    ``360 / x_size`` degrees, a crease in the shading. ``weld=True`` pools the sums of each pair
    of copies (UVs kept), which gives both the normal every other vertex of their row gets: the
    radial ``(cos phi, sin phi, 0)`` on inner rows. On the two rims it is turned towards -u by
    ``atan(tan(180 deg / x_size) / 3)`` (7.86 degrees for 8 quads), welded or not: a rim vertex
    has two triangles of the quad before it and one of the quad after (the diagonal's side),
    and area weighting counts them; angle weighting (trimesh) does not. ``seam_angle_deg`` is the largest angle between the two copies' normals;
    ``tangents`` are :func:`tangents` of the result (``T`` along ``dP/du``, ``w = +1``).
    ``3 <= x_size <= 256``, ``1 <= y_size <= 256``, ``radius`` and ``length`` in ``[1e-6, 1e9]``.

    Examples
    --------
    >>> from casteljau.modeling import mesh
    >>> c = mesh.cylinder(8, 4)
    >>> c["vertex_count"], c["shared_vertex_count"], c["triangle_count"], round(c["seam_angle_deg"], 9)
    (45, 40, 64, 45.0)
    >>> c["seam"][:, 0].tolist(), c["positions"][0].tolist() == c["positions"][8].tolist()  # same place, two UVs
    ([0, 8], True)
    >>> w = mesh.cylinder(8, 4, weld=True)
    >>> round(w["seam_angle_deg"], 9), (w["normals"][9].round(12) + 0.0).tolist(), w["uvs"][17].tolist()  # row 1, u = 0 and 1
    (0.0, [1.0, 0.0, 0.0], [1.0, 0.25])
    """
    return _cylinder(int(x_size), int(y_size), float(radius), float(length), bool(weld))


def _pairs(start: np.ndarray, end: np.ndarray) -> np.ndarray:
    """Segments from ``start[i]`` to ``end[i]`` as consecutive rows (a LINES buffer), float32."""
    out = np.empty((2 * len(start), 3), dtype=np.float32)
    out[0::2], out[1::2] = start, end
    return out


@checked
def seam_figure(
    x_size: Annotated[int, Integral(), Range(CYLINDER_MIN_AROUND, SEAM_MAX_AROUND)] = 8,
    y_size: Annotated[int, Integral(), Range(1, SEAM_MAX_ALONG)] = 4,
    weld: bool = False,
    frame_length: Annotated[float, Range(0.0, 1.0)] = 0.09,
    yaw: Annotated[float, Range(-100.0, 100.0)] = -0.3,
    pitch: Annotated[float, Range(-1.5, 1.5)] = 0.35,
    distance: Annotated[float, Range(1.0, 8.0)] = 1.6,
) -> SeamFigure:
    """The seam figure: :func:`cylinder` (radius 0.4, length 0.8) as GPU buffers, with its seam and tangent frames.

    ``seam_lines``: the seam column (u = 0, at +x) as segments, ``1.01 radius`` from the axis;
    ``tangent_lines``, ``bitangent_lines``, ``normal_lines``: from each vertex ``p`` to
    ``p + frame_length T``, ``p + frame_length B`` with ``B = w (N x T)``, and
    ``p + frame_length N``. ``view``: the :func:`casteljau.raster.camera.orbit` camera at
    ``(yaw, pitch, distance)`` (fovy 0.8, the 640 x 400 canvas) and a fixed light at azimuth
    -0.7 rad, elevation 0.35 rad, beside the seam so that a crease shows. Counts as in :func:`cylinder`.

    Examples
    --------
    >>> from casteljau.modeling import mesh
    >>> f = mesh.seam_figure()
    >>> f["vertex_count"], f["shared_vertex_count"], round(f["seam_angle_deg"], 6), f["seam_vertices"].tolist()[:3]
    (45, 40, 45.0, [0, 9, 18])
    >>> g = mesh.seam_figure(weld=True)  # welded, vertex 9 (row 1, u = 0): N = +x, T = d/du direction = +y
    >>> round(g["seam_angle_deg"], 6), (g["tangent_lines"][19].astype(float).round(6) + 0.0).tolist(), (g["normal_lines"][19].astype(float).round(6) + 0.0).tolist()
    (0.0, [0.4, 0.09, -0.2], [0.49, 0.0, -0.2])
    """
    from casteljau.raster import camera

    c = _cylinder(int(x_size), int(y_size), 0.4, 0.8, bool(weld))
    p, n, t4 = c["positions"], c["normals"], c["tangents"]
    tan, w = t4[:, :3], t4[:, 3]
    bit = w[:, None] * np.cross(n, tan)
    seam_pts = p[c["seam"][0]] * np.array([_SEAM_LIFT, _SEAM_LIFT, 1.0])
    width, height = SEAM_CANVAS
    cam = camera.orbit(yaw, pitch, distance, fovy=0.8, aspect=width / height, viewport=np.array([width, height], float))
    return {
        "positions": p.astype(np.float32),
        "normals": n.astype(np.float32),
        "uvs": c["uvs"].astype(np.float32),
        "indices": c["indices"].astype(np.uint32).ravel(),
        "seam_lines": _pairs(seam_pts[:-1], seam_pts[1:]),
        "tangent_lines": _pairs(p, p + frame_length * tan),
        "bitangent_lines": _pairs(p, p + frame_length * bit),
        "normal_lines": _pairs(p, p + frame_length * n),
        "seam_vertices": c["seam"].ravel(),
        "vertex_count": c["vertex_count"],
        "triangle_count": c["triangle_count"],
        "shared_vertex_count": c["shared_vertex_count"],
        "seam_angle_deg": c["seam_angle_deg"],
        "handedness": w.astype(np.float32),
        "view": {"view_proj_gl": cam["view_proj_gl"], "max_pitch": cam["max_pitch"], "light": _SEAM_LIGHT.copy(), "labels": []},
    }


# --- The diagonal choice: computed against analytic normals on the unit grid -----------------------------

Diagonal = Literal["fixed", "flipped", "alternate", "shorter"]


class NormalError(TypedDict):
    """Result of :func:`normal_error`: smooth normals against the height function's exact normals."""

    max_deg: float  # largest angle over every vertex
    interior_max_deg: float  # largest angle over the vertices off the border
    mean_deg: float
    argmax: int  # the vertex of max_deg
    flipped_quads: int  # quads cut along the lower-left to upper-right diagonal
    diagonal_gap: float  # largest |(z_a + z_d) - (z_b + z_c)| / 2 over the quads: the two cuts' heights at a quad's centre


def preset_normals(name: str, u: Any, v: Any, amplitude: float) -> np.ndarray:
    """Exact unit normals of the height preset on the unit grid (x = u - 1/2, y = v - 1/2), (..., 3).

    ``normalize(-dz/du, -dz/dv, 1)`` with (``A`` = amplitude): wave ``dz/du = 2 pi A cos(2 pi u) cos(2 pi v)``,
    ``dz/dv = -2 pi A sin(2 pi u) sin(2 pi v)``; bump ``dz/du = -z (u - 1/2) / 0.2^2`` (and v alike);
    saddle ``dz/du = 4 A (2u - 1)``, ``dz/dv = -4 A (2v - 1)``; flat ``0``.

    Examples
    --------
    >>> from casteljau.modeling import mesh
    >>> (mesh.preset_normals("saddle", 0.5, 0.5, 1.0) + 0.0).tolist()  # the saddle point is flat
    [0.0, 0.0, 1.0]
    >>> round(float(mesh.preset_normals("wave", 0.0, 0.0, 1 / (2 * np.pi))[0]), 12)  # slope 1 along u: 45 degrees
    -0.707106781187
    """
    name = check_choice("height", name, HEIGHT_PRESETS)
    amp = check_float("amplitude", amplitude, lo=-MAX_COORD, hi=MAX_COORD)
    return _preset_normals(name, as_float_array("u", u), as_float_array("v", v), amp)


def _preset_normals(name: str, u: np.ndarray, v: np.ndarray, amp: float) -> np.ndarray:
    u, v = np.broadcast_arrays(u, v)
    k = 2.0 * np.pi
    if name == "wave":
        zu, zv = amp * k * np.cos(k * u) * np.cos(k * v), -amp * k * np.sin(k * u) * np.sin(k * v)
    elif name == "bump":
        z = _preset("bump", u, v, amp)
        zu, zv = -z * (u - 0.5) / _BUMP_SIGMA**2, -z * (v - 0.5) / _BUMP_SIGMA**2
    elif name == "saddle":
        zu, zv = 4.0 * amp * (2.0 * u - 1.0), -4.0 * amp * (2.0 * v - 1.0)
    else:
        zu = zv = np.zeros(u.shape)
    return _unit(np.stack([-zu, -zv, np.ones(u.shape)], axis=-1))


@checked
def normal_error(
    x_size: GridSize,
    y_size: GridSize,
    height: Height = "wave",
    amplitude: Amplitude = 0.25,
    diagonal: Diagonal = "fixed",
) -> NormalError:
    """Angles between :func:`grid`'s smooth normals and the exact normals of the height preset (degrees).

    The unit grid of the figure (width = height = 1) with the quads cut as ``diagonal`` says
    (see :func:`grid`); the exact normals are :func:`preset_normals` at each vertex. Each angle is
    ``atan2(|a x b|, a . b)``. ``interior_max_deg`` leaves out the border, where a vertex sees
    triangles on one side only (0 when the grid has no interior vertex). ``diagonal_gap`` says how
    much the choice changes the shape: at a quad's centre the cut along b-c (lower-right to
    upper-left) has height ``(z_b + z_c) / 2`` and the cut along a-d ``(z_a + z_d) / 2``; one makes
    a ridge across the quad where the other makes a valley.

    Examples
    --------
    >>> from casteljau.modeling import mesh
    >>> round(mesh.normal_error(8, 8, "saddle", 0.25)["interior_max_deg"], 9)  # exact inside for a quadratic
    0.0
    >>> e = mesh.normal_error(8, 8)  # the wave, A = 0.25, the notes' diagonal
    >>> round(e["interior_max_deg"], 2), round(mesh.normal_error(8, 8, diagonal="alternate")["interior_max_deg"], 2)
    (9.18, 7.52)
    >>> round(mesh.normal_error(64, 64, diagonal="shorter")["interior_max_deg"], 2), round(e["diagonal_gap"], 4)
    (2.9, 0.0625)
    """
    xs, ys = int(x_size), int(y_size)
    g = _grid(xs, ys, 1.0, 1.0, "ccw", "float", height, float(amplitude), "smooth", diagonal)
    want = _preset_normals(height, g.uvs[:, 0], g.uvs[:, 1], float(amplitude))
    ang = np.degrees(np.arctan2(np.linalg.norm(np.cross(g.normals, want), axis=1), np.sum(g.normals * want, axis=1)))
    inner = ang.reshape(ys + 1, xs + 1)[1:-1, 1:-1]
    flip = _flip_mask(diagonal, g.vertices, xs, ys)
    z = g.vertices[:, 2].reshape(ys + 1, xs + 1)
    return {
        "max_deg": float(ang.max()),
        "interior_max_deg": float(inner.max()) if inner.size else 0.0,
        "mean_deg": float(ang.mean()),
        "argmax": int(ang.argmax()),
        "flipped_quads": 0 if flip is None else int(flip.sum()),
        "diagonal_gap": float(np.abs((z[1:, 1:] + z[:-1, :-1]) - (z[:-1, 1:] + z[1:, :-1])).max() / 2.0),
    }
