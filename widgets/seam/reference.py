"""The UV-seam figure's scene, computed by the engine in CPython and drawn by the kit's moderngl renderer.

``scene(state)`` builds the same scene description as ``widgets/seam/index.ts`` (``draw``) from the
same engine call (``mesh.seam_figure`` through the registry's front end, like the page's) and the
same constants (``spec.json`` ``view``). The build uses it for the static fallback PNG and the
browser tests compare the live canvas with it.

Usage: ``python widgets/seam/reference.py STATES.json OUT_DIR`` (see widgets/kit/fallback3d.py).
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
    return call("mesh.seam_figure", {"x_size": s["x"], "y_size": s["y"], "weld": s["weld"], "frame_length": FIG.view["frameLength"],
                                     "yaw": s["yaw"], "pitch": s["pitch"], "distance": s["distance"]})


def scene(state: dict[str, Any]) -> dict[str, Any]:
    """The scene description of ``state`` (see widgets/kit/reference.py), from the engine."""
    s = {**FIG.defaults(), **state}
    m = answer(s)
    gl = FIG.view["gl"]
    lines = []
    if s["seam"]:
        lines.append({"positions": m["seam_lines"], "color": gl["seam"]})
    if s["frames"]:
        lines += [{"positions": m[f"{n}_lines"], "color": gl[n]} for n in ("tangent", "bitangent", "normal")]
    surface = {"positions": m["positions"], "normals": m["normals"], "uvs": m["uvs"], "indices": m["indices"],
               "lit": True, "texture": s["texture"], "albedo": gl["albedo"], "checker": gl["checker"]}
    return FIG.scene(m["view"], [surface], lines)


def sources() -> list[Path]:
    """Files whose content determines the picture (the build's cache key)."""
    return kit3d.sources(__file__, ["modeling/mesh.py", "raster/camera.py"])


if __name__ == "__main__":
    kit3d.main(sys.modules[__name__], sys.argv)
