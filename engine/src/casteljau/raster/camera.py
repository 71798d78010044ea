"""Camera matrices shared by every 3D figure: look-at view, perspective projection, orbit camera,
and directions on the unit sphere (light directions, rotation axes).

Conventions:

* Right-handed world with **+z up**. Column vectors: a point ``p`` maps to ``M @ [p, 1]``.
  Matrices come in math (row-major) layout, ``M[row, col]``; ``view_proj_gl`` is the same
  matrix flattened column-major, for ``glUniformMatrix4fv(location, 1, false, view_proj_gl)``.
* View and clip space are OpenGL's: the camera looks down -z with +y up; after the divide by
  w, visible points have x, y, z in [-1, 1] (z = -1 on the near plane, +1 on the far plane).
* :func:`look_at` is ``gluLookAt``; :func:`perspective` is ``gluPerspective`` with ``fovy``
  in radians (GLU takes degrees; the argument names are GLU's).
* Angles on the sphere (:func:`orbit`'s eye, :func:`direction`):
  ``(cos(el) cos(az), cos(el) sin(az), sin(el))``: azimuth about +z counter-clockwise seen
  from above (0 on +x), elevation above the XY plane. The orbit camera keeps
  ``|pitch| <= MAX_PITCH`` (just under pi/2, where "up" would be undefined).
* Radians throughout. Bad input raises ``ValueError`` naming the argument: the public
  functions are ``casteljau.api.checked`` (the front end validates their annotated
  arguments, direct Python calls included) over kernels that trust their input; only the
  constraints between arguments are checked by hand. Coordinates are bounded by
  :data:`COORD_LIMIT` so that every product stays finite.
"""

from __future__ import annotations

import math
from typing import Annotated, TypedDict

import numpy as np

from casteljau.api import ArrayLike, MaxSize, NDArray, Range, Shape, checked

__all__ = [
    "ANGLE_LIMIT",
    "COORD_LIMIT",
    "MAX_PITCH",
    "MIN_FOVY",
    "Direction",
    "Orbit",
    "Ray",
    "direction",
    "look_at",
    "orbit",
    "perspective",
    "pick_direction",
    "pick_ray",
]

# What the page may call, through casteljau.registry (as "camera.<function>").
__browser__ = [
    "orbit",
    "direction",
    "pick_direction",
    "pick_ray",
]

#: Largest |pitch| accepted by :func:`orbit` (radians): 89.9 degrees.
MAX_PITCH = math.radians(89.9)
#: Smallest field of view (radians) and its distance from pi: ``cot(fovy/2)`` stays moderate.
MIN_FOVY = 1e-3
#: Largest |coordinate| of eyes, targets, points and clip distances.
COORD_LIMIT = 1e9
#: Largest |angle| (radians) accepted for yaw, azimuth and elevation.
ANGLE_LIMIT = 1e6
#: Most label points one :func:`orbit` call projects.
MAX_POINTS = 4096

def _constant(*values: float) -> np.ndarray:
    a = np.array(values, dtype=np.float64)
    a.setflags(write=False)
    return a


_ORIGIN = _constant(0.0, 0.0, 0.0)
_Z_UP = _constant(0.0, 0.0, 1.0)
_UNIT_VIEWPORT = _constant(1.0, 1.0)

Coord3 = Annotated[ArrayLike, Shape(3), Range(-COORD_LIMIT, COORD_LIMIT)]
Angle = Annotated[float, Range(-ANGLE_LIMIT, ANGLE_LIMIT)]
Pitch = Annotated[float, Range(-MAX_PITCH, MAX_PITCH)]
Fovy = Annotated[float, Range(MIN_FOVY, math.pi - MIN_FOVY)]
Aspect = Annotated[float, Range(1e-3, 1e3)]
Near = Annotated[float, Range(1e-6, COORD_LIMIT)]
Far = Annotated[float, Range(1e-6, COORD_LIMIT)]
Distance = Annotated[float, Range(1e-3, COORD_LIMIT)]


class Orbit(TypedDict):
    """Result of :func:`orbit`."""

    eye: NDArray  # (3,) float64
    view: NDArray  # (4, 4) float64
    proj: NDArray  # (4, 4) float64
    view_proj: NDArray  # (4, 4) float64
    view_proj_gl: NDArray  # (16,) float32, column-major
    max_pitch: float  # the pitch limit, for the page's orbit controller
    screen: NDArray  # (N, 2) float64: `points` in viewport units, (0, 0) top-left, y down
    visible: NDArray  # (N,) bool: in front of the camera and between the clip planes


class Ray(TypedDict):
    """Result of :func:`pick_ray`."""

    origin: NDArray  # (3,) float64: the orbit camera's eye
    direction: NDArray  # (3,) float64 unit vector, world space


class Direction(TypedDict):
    """Result of :func:`direction` and :func:`pick_direction`."""

    direction: NDArray  # (3,) float64 unit vector, world space
    azimuth: float  # radians in (-pi, pi]
    elevation: float  # radians in [-pi/2, pi/2]
    azimuth_deg: float
    elevation_deg: float
    screen: NDArray  # (2,) float64: the tip seen from the (yaw, pitch) orbit camera, x right, y up, in [-1, 1]
    front: bool  # the tip is on the viewer's side of the sphere


# --------------------------------------------------------------------------- kernels (trust their input)


def _look_at(eye: np.ndarray, target: np.ndarray, up: np.ndarray) -> np.ndarray:
    fwd = target - eye
    fwd = fwd / np.linalg.norm(fwd)
    side = np.cross(fwd, up)
    side = side / np.linalg.norm(side)
    view = np.eye(4)
    view[0, :3], view[1, :3], view[2, :3] = side, np.cross(side, fwd), -fwd
    view[:3, 3] = -view[:3, :3] @ eye
    return view


def _perspective(fovy: float, aspect: float, near: float, far: float) -> np.ndarray:
    f = 1.0 / math.tan(fovy / 2.0)
    proj = np.zeros((4, 4))
    proj[0, 0] = f / aspect
    proj[1, 1] = f
    proj[2, 2] = (far + near) / (near - far)
    proj[2, 3] = 2.0 * far * near / (near - far)
    proj[3, 2] = -1.0
    return proj


def _sphere(az: float, el: float) -> np.ndarray:
    return np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])


def _orbit_rotation(yaw: float, pitch: float) -> np.ndarray:
    """The (3, 3) rotation of the orbit camera's view (rows: side, up, back)."""
    return _look_at(_sphere(yaw, pitch), np.zeros(3), np.array([0.0, 0.0, 1.0]))[:3, :3]


def _direction_result(d: np.ndarray, az_hint: float, yaw: float, pitch: float) -> Direction:
    horizontal = math.hypot(d[0], d[1])
    el = math.atan2(d[2], horizontal)
    # at a pole the azimuth is undefined: keep the caller's, wrapped
    az = math.atan2(d[1], d[0]) if horizontal > 1e-12 else math.atan2(math.sin(az_hint), math.cos(az_hint))
    if az <= -math.pi:  # atan2(-0.0, x < 0): report the half-open range (-pi, pi]
        az = math.pi
    v = _orbit_rotation(yaw, pitch) @ d
    return {
        "direction": d,
        "azimuth": az,
        "elevation": el,
        "azimuth_deg": math.degrees(az),
        "elevation_deg": math.degrees(el),
        "screen": v[:2].copy(),
        "front": bool(v[2] > 0.0),
    }


# --------------------------------------------------------------------------- validated front end


@checked
def look_at(eye: Coord3, target: Coord3, up: Coord3 = _Z_UP) -> NDArray:
    """The view matrix (4, 4) of a camera at ``eye`` looking at ``target`` (gluLookAt).

    With ``f = normalize(target - eye)``, ``s = normalize(f x up)``, ``u = s x f``:
    ``V = [[s, -s.eye], [u, -u.eye], [-f, f.eye], [0, 0, 0, 1]]`` (rows), which maps ``eye``
    to the origin, ``target`` onto the -z axis and ``up`` into the view's upper half-plane.
    ``eye != target`` and ``up`` not parallel to the viewing direction, else ``ValueError``.

    Examples
    --------
    >>> from casteljau.raster import camera
    >>> view = camera.look_at([0, 0, 5], [0, 0, 0], [0, 1, 0])  # on +z, +y up: no rotation
    >>> (view + 0.0).tolist()  # + 0.0 turns -0.0 into 0.0
    [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, -5.0], [0.0, 0.0, 0.0, 1.0]]
    """
    e, t, up_v = eye, target, up
    fwd = t - e
    dist = np.linalg.norm(fwd)
    if dist <= 1e-12 * (1.0 + np.abs(e).max()):
        raise ValueError("target: must differ from eye")
    up_len = np.linalg.norm(up_v)
    if up_len == 0.0:
        raise ValueError("up: must be a non-zero vector")
    if np.linalg.norm(np.cross(fwd / dist, up_v / up_len)) <= 1e-12:
        raise ValueError("up: must not be parallel to the viewing direction target - eye")
    return _look_at(e, t, up_v / up_len)


@checked
def perspective(fovy: Fovy = 0.8, aspect: Aspect = 1.0, near: Near = 0.05, far: Far = 100.0) -> NDArray:
    """The perspective projection matrix (4, 4) of gluPerspective, with ``fovy`` in radians.

    ``f = 1 / tan(fovy / 2)``; ``P = [[f/aspect, 0, 0, 0], [0, f, 0, 0],
    [0, 0, (far+near)/(near-far), 2 far near/(near-far)], [0, 0, -1, 0]]``. A view-space
    point at depth ``z = -near`` lands on NDC z = -1 and one at ``z = -far`` on +1. Needs
    ``MIN_FOVY <= fovy <= pi - MIN_FOVY``, ``1e-3 <= aspect <= 1e3``, ``0 < near < far``.

    Examples
    --------
    >>> import math
    >>> from casteljau.raster import camera
    >>> camera.perspective(math.pi / 2, 2.0, 1.0, 3.0).round(12).tolist()
    [[0.5, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, -2.0, -3.0], [0.0, 0.0, -1.0, 0.0]]
    """
    _check_far(near, far)
    return _perspective(fovy, aspect, near, far)


def _check_far(near: float, far: float) -> None:
    if far <= near:
        raise ValueError(f"far: must be greater than near ({near}), got {far}")


@checked
def orbit(
    yaw: Angle,
    pitch: Pitch,
    distance: Distance,
    target: Coord3 = _ORIGIN,
    fovy: Fovy = 0.8,
    aspect: Aspect = 1.0,
    near: Near = 0.05,
    far: Far = 100.0,
    points: Annotated[ArrayLike, Shape(None, 3), MaxSize(3 * MAX_POINTS), Range(-COORD_LIMIT, COORD_LIMIT)]
    | None = None,
    viewport: Annotated[ArrayLike, Shape(2), Range(1e-3, 1e6)] = _UNIT_VIEWPORT,
) -> Orbit:
    """An orbit camera around ``target`` with +z up, and where ``points`` land on screen.

    ``eye = target + distance (cos(pitch) cos(yaw), cos(pitch) sin(yaw), sin(pitch))``;
    ``view = look_at(eye, target, +z)``, ``proj = perspective(fovy, aspect, near, far)``,
    ``view_proj = proj @ view``; ``view_proj_gl`` is ``view_proj`` column-major as float32.
    ``points`` (N, 3), e.g. the anchors of text labels, are projected to ``screen``, in the
    units of ``viewport = (width, height)`` from the top-left corner, y down (the default
    (1, 1) gives fractions of the canvas): ``((ndc_x + 1)/2 width, (1 - ndc_y)/2 height)``;
    ``visible`` says whether each lies in front of the camera between the clip planes
    (invisible points get ``screen = (0, 0)``). ``max_pitch`` is :data:`MAX_PITCH`, the limit
    the page's orbit controller clamps pitch to.

    Examples
    --------
    >>> from casteljau.raster import camera
    >>> cam = camera.orbit(0.0, 0.0, 5.0, points=[[0, 0, 0]], viewport=[640, 400])
    >>> cam["eye"].tolist(), cam["screen"].round(9).tolist(), cam["visible"].tolist()
    ([5.0, 0.0, 0.0], [[320.0, 200.0]], [True])
    """
    _check_far(near, far)
    pts = np.zeros((0, 3)) if points is None else points
    vp = viewport
    eye = target + distance * _sphere(yaw, pitch)
    view = _look_at(eye, target, np.array([0.0, 0.0, 1.0]))
    proj = _perspective(fovy, aspect, near, far)
    view_proj = proj @ view
    clip = np.concatenate([pts, np.ones((len(pts), 1))], axis=1) @ view_proj.T
    w = clip[:, 3]
    visible = (w > 0) & (np.abs(clip[:, 2]) <= w)
    safe_w = np.where(visible, w, 1.0)
    ndc = clip[:, :2] / safe_w[:, None]
    screen = np.stack([(ndc[:, 0] + 1.0) / 2.0 * vp[0], (1.0 - ndc[:, 1]) / 2.0 * vp[1]], axis=1)
    screen[~visible] = 0.0
    return {
        "eye": eye,
        "view": view,
        "proj": proj,
        "view_proj": view_proj,
        "view_proj_gl": view_proj.T.astype(np.float32).ravel(),
        "max_pitch": MAX_PITCH,
        "screen": screen,
        "visible": visible,
    }


@checked
def direction(azimuth: Angle, elevation: Angle, yaw: Angle = 0.0, pitch: Pitch = 0.0) -> Direction:
    """The unit vector at ``(azimuth, elevation)`` and where its tip shows on a sphere gizmo.

    ``d = (cos(el) cos(az), cos(el) sin(az), sin(el))`` (any finite angles: an elevation past a
    pole comes back over it). The result reports ``d`` with its canonical angles
    (``azimuth = atan2(d_y, d_x)`` in (-pi, pi], ``elevation = atan2(d_z, |d_xy|)`` in
    [-pi/2, pi/2]; at a pole the given azimuth is kept, wrapped), in degrees too, and the tip
    as seen by the :func:`orbit` camera at ``(yaw, pitch)`` in orthographic projection:
    ``screen`` = the view-space (x, y) of ``d`` (x right, y up, within the unit disk) and
    ``front`` = its view-space z > 0 (on the viewer's side).

    Examples
    --------
    >>> import math
    >>> from casteljau.raster import camera
    >>> r = camera.direction(0.0, math.pi / 2 + 0.5)  # past the north pole
    >>> round(r["azimuth_deg"], 9), round(r["elevation"], 9), r["direction"].round(9).tolist()[2]
    (180.0, 1.070796327, 0.877582562)
    >>> camera.direction(0.0, 0.0)["front"]  # +x, seen by a camera on +x
    True
    """
    return _direction_result(_sphere(azimuth, elevation), azimuth, yaw, pitch)


@checked
def pick_direction(
    x: Annotated[float, Range(-1e6, 1e6)],
    y: Annotated[float, Range(-1e6, 1e6)],
    yaw: Angle = 0.0,
    pitch: Pitch = 0.0,
) -> Direction:
    """The direction under a pointer at ``(x, y)`` on a sphere gizmo seen from the orbit camera.

    ``(x, y)``: the pointer in the gizmo's disk, x right, y up, the rim at radius 1. As in
    Shoemake's arcball (Graphics Interface 1992), a point inside the disk lifts onto the
    front hemisphere, ``p = (x, y, sqrt(1 - x^2 - y^2))``; a point outside lands on the
    rim, ``p = (x, y, 0) / r``. ``p`` is in the view space of the :func:`orbit` camera at
    ``(yaw, pitch)``; the world direction is ``R^T p`` (R the view's rotation). Returns the
    same fields as :func:`direction`, whose ``screen`` is then ``(x, y)`` (on the rim
    outside the disk).

    Examples
    --------
    >>> from casteljau.raster import camera
    >>> r = camera.pick_direction(0.0, 0.0)  # the gizmo's centre points at the camera, on +x
    >>> r["direction"].round(12).tolist(), r["front"]
    ([1.0, 0.0, 0.0], True)
    >>> camera.pick_direction(0.0, 2.0)["direction"].round(12).tolist()  # above the rim: +z
    [0.0, 0.0, 1.0]
    """
    r = math.hypot(x, y)
    local = np.array([x, y, math.sqrt(1.0 - r * r)]) if r <= 1.0 else np.array([x / r, y / r, 0.0])
    d = _orbit_rotation(yaw, pitch).T @ local
    return _direction_result(d / np.linalg.norm(d), 0.0, yaw, pitch)


@checked
def pick_ray(
    x: Annotated[float, Range(-1.0, 1.0)],
    y: Annotated[float, Range(-1.0, 1.0)],
    yaw: Angle,
    pitch: Pitch,
    distance: Distance,
    target: Coord3 = _ORIGIN,
    fovy: Fovy = 0.8,
    aspect: Aspect = 1.0,
) -> Ray:
    """The ray from the :func:`orbit` camera's eye through the point ``(x, y)`` of the picture.

    ``(x, y)``: normalized device coordinates, x right, y up, both in [-1, 1] (the canvas's left
    and right, bottom and top edges). With ``h = tan(fovy / 2)`` the view-space direction is
    ``(x h aspect, y h, -1)``, the inverse of :func:`perspective` for a point at any depth; the
    world direction is ``R^T`` of it (R the view's rotation), normalized. Every point
    ``origin + t direction`` (t > near) projects back to ``(x, y)`` under the same camera.

    Examples
    --------
    >>> from casteljau.raster import camera
    >>> r = camera.pick_ray(0.0, 0.0, 0.0, 0.0, 5.0)  # the centre of the picture: towards the target
    >>> r["origin"].tolist(), r["direction"].round(12).tolist()
    ([5.0, 0.0, 0.0], [-1.0, 0.0, 0.0])
    """
    eye = target + distance * _sphere(yaw, pitch)
    h = math.tan(fovy / 2.0)
    local = np.array([x * h * aspect, y * h, -1.0])
    d = _orbit_rotation(yaw, pitch).T @ local
    return {"origin": eye, "direction": d / np.linalg.norm(d)}
