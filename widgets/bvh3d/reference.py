"""BVH in 3D's scene, computed by the engine in CPython and drawn by the kit's moderngl renderer.

``scene(state)`` builds the same scene description as ``widgets/bvh3d/index.ts`` (``draw``) from
the same engine call (``bvh3d.explorer`` through the registry's front end, like the page's) and the
same constants (``spec.json`` ``view``). The build uses it for the static fallback PNG and the
browser tests compare the live canvas with it.

Usage: ``python widgets/bvh3d/reference.py STATES.json OUT_DIR`` (see widgets/kit/fallback3d.py).
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "kit"))
from widget_loader import widget  # noqa: E402

kit3d = widget("kit", "fallback3d")
FIG = kit3d.figure(Path(__file__).resolve().parent.name)


def answer(state: dict[str, Any]) -> dict[str, Any]:
    """The engine's answer for ``state`` (missing fields take their defaults), as the page asks for it."""
    from casteljau.registry import call

    s = {**FIG.defaults(), **state}
    return call("bvh3d.explorer", {
        "origin": s["ray"][0], "direction": s["ray"][1], "mesh": s["mesh"], "method": s["method"],
        "leaf_size": s["leaf"], "depth": s["depth"], "cursor": [s["cx"], s["cy"]],
        "yaw": s["yaw"], "pitch": s["pitch"], "distance": s["distance"]})


def scene(state: dict[str, Any]) -> dict[str, Any]:
    """The scene description of ``state`` (see widgets/kit/reference.py), from the engine; empty layers left out."""
    res = answer(state)
    gl = FIG.view["gl"]
    part = {"positions": res["positions"], "normals": res["normals"], "uvs": res["uvs"]}
    meshes = [kit3d.solid({**part, "indices": res[k]}, gl[c])
              for k, c in (("indices_rest", "mesh"), ("indices_tested", "tested"), ("indices_hit", "hit")) if len(res[k])]
    lines = [{"positions": res[k], "color": gl[c]}
             for k, c in (("box_lines", "boxes"), ("visited_lines", "visited"), ("ray_line", "ray")) if len(res[k])]
    points = [{"positions": res["hit_points"], "color": gl["hitPoint"], "size": gl["hitPointSize"]}] if res["hit"] else []
    return FIG.scene(res["view"], meshes, lines, points)


def sources() -> list[Path]:
    """Files whose content determines the picture (the build's cache key)."""
    return kit3d.sources(__file__, ["spatial/bvh3d.py", "spatial/bvh.py", "spatial/geometry.py", "modeling/mesh.py",
                                    "raster/pipeline.py", "rotation/gimbal.py", "raster/camera.py"])


if __name__ == "__main__":
    kit3d.main(sys.modules[__name__], sys.argv)
