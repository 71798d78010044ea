"""The "BVH or octree?" figure (widgets/dynbench) and the numbers docs/spatial.md states about it, recomputed.

Counts are exact (the engine's, for the figure's scene: seed 2, 10 frames, 1,000 rays). Times are not:
the prose states them as ratios, qualitatively, citing widgets/dynbench/cpython.json; the tests on that
JSON check that the committed file still says what the prose says, and that its counts are the
kernel's (so the file is regenerated, by ``npm run bench``, whenever the kernel changes).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from casteljau.spatial import dynamic

ROOT = Path(__file__).resolve().parents[2]
SPEC = json.loads((ROOT / "widgets" / "dynbench" / "spec.json").read_text())
CPYTHON = json.loads((ROOT / "widgets" / "dynbench" / "cpython.json").read_text())
FIELDS, VIEW = SPEC["fields"], SPEC["view"]
TIMES = ("update_ms", "rebuild_ms", "ray_ms", "cull_ms")
SIZES = FIELDS["size"]["options"]


def _run(n):
    ms = dynamic.run(n, FIELDS["frames"]["default"], FIELDS["seed"]["default"], VIEW["rays"])
    return {m["structure"]: m for m in ms}


@pytest.fixture(scope="module")
def runs():
    return {int(n): _run(int(n)) for n in SIZES}


def test_spec_matches_the_engine_and_the_json():
    assert VIEW["structures"] == list(dynamic.STRUCTURES)
    assert (CPYTHON["frames"], CPYTHON["seed"], CPYTHON["rays"]) == (FIELDS["frames"]["default"], FIELDS["seed"]["default"], VIEW["rays"])
    assert sorted(CPYTHON["runs"], key=int) == SIZES
    assert {"date", "machine", "written_by"} <= set(CPYTHON) and {"platform", "processor", "cpus", "python", "numpy"} <= set(CPYTHON["machine"])


def test_committed_cpython_counts_are_the_kernels(runs):
    for n in SIZES:
        for row in CPYTHON["runs"][n]:
            live = runs[int(n)][row["structure"]]
            sah = row.pop("sah_cost"), live["sah_cost"]
            assert sah[0] == pytest.approx(sah[1], rel=1e-12)
            assert {k: v for k, v in row.items() if k not in TIMES} == {k: v for k, v in live.items() if k not in (*TIMES, "sah_cost")}


def test_chapter_strict_octree_changes_depths(runs):
    # docs/spatial.md: 10,000 boxes, 10 frames: the strict octree changes 40,441 depths (about 40 % of the
    # objects each frame), splits or merges 334 nodes, relocating 2,107 objects; at 2,000: 5,203 depths.
    s = runs[10_000]["strict"]
    assert (s["depth_changes"], s["splits_merges"], s["relocated"]) == (40_441, 334, 2_107)
    assert round(s["depth_changes"] / 10 / 10_000 * 100) == 40
    assert runs[2_000]["strict"]["depth_changes"] == 5_203
    assert round(s["search_visits"] / 10 / 10_000, 2) == 1.86


def test_chapter_loose_octree_keeps_depths(runs):
    # docs/spatial.md: the loose octree: 0 depth changes, 0 splits or merges, one visit per object and
    # frame, while 77,927 node changes (78 % of the objects each frame) happen at 10,000.
    lo = runs[10_000]["loose"]
    assert (lo["depth_changes"], lo["splits_merges"], lo["search_visits"]) == (0, 0, 100_000)
    assert lo["node_changes"] == 77_927 and round(lo["node_changes"] / 10 / 10_000 * 100) == 78


def test_chapter_refit_degrades(runs):
    # docs/spatial.md: after 10 frames of refits the SAH cost is 693.9 against 68.0 rebuilt (10 times),
    # and a ray costs 506.1 units of work against 34.6 (15 times); at 2,000: 156.8 vs 33.5.
    rf, rb = runs[10_000]["refit"], runs[10_000]["rebuild"]
    assert (round(rf["sah_cost"], 1), round(rb["sah_cost"], 1)) == (693.9, 68.0)
    assert round(rf["sah_cost"] / rb["sah_cost"]) == 10
    assert (round(rf["work_per_ray"], 1), round(rb["work_per_ray"], 1)) == (506.1, 34.6)
    assert round(rf["work_per_ray"] / rb["work_per_ray"]) == 15
    assert (round(runs[2_000]["refit"]["sah_cost"], 1), round(runs[2_000]["rebuild"]["sah_cost"], 1)) == (156.8, 33.5)


def test_chapter_queries_per_structure(runs):
    # docs/spatial.md, 10,000 boxes: work per ray 649.6 strict, 122.2 loose, 506.1 refitted, 34.6 rebuilt;
    # cull tests 4,666 / 6,333 / 6,651 / 2,197 (brute force 10,000); all four keep the same 8,882 boxes.
    r = runs[10_000]
    assert [round(r[s]["work_per_ray"], 1) for s in dynamic.STRUCTURES] == [649.6, 122.2, 506.1, 34.6]
    assert [r[s]["cull_tests"] for s in dynamic.STRUCTURES] == [4_666, 6_333, 6_651, 2_197]
    assert {r[s]["visible"] for s in dynamic.STRUCTURES} == {8_882}
    assert round(r["loose"]["cull_tests"] / r["rebuild"]["cull_tests"], 1) == 2.9


def test_chapter_cpython_time_ratios_hold_in_the_json():
    # docs/spatial.md states, from cpython.json: a refit is the cheapest update, over 5 times cheaper than
    # either octree's per frame at every size; one SAH build costs more than twice an octree's build, so the
    # BVH rebuilt every frame has the dearest update; the loose octree's update is not much cheaper than the
    # strict one's (more than half of it), for all its single visits.
    for n in SIZES:
        r = {m["structure"]: m for m in CPYTHON["runs"][n]}
        assert 5 * r["refit"]["update_ms"] < min(r["strict"]["update_ms"], r["loose"]["update_ms"])
        assert r["rebuild"]["rebuild_ms"] > 2 * max(r["strict"]["rebuild_ms"], r["loose"]["rebuild_ms"])
        assert r["refit"]["rebuild_ms"] > 2 * max(r["strict"]["rebuild_ms"], r["loose"]["rebuild_ms"])
        assert r["rebuild"]["update_ms"] > max(r[s]["update_ms"] for s in ("strict", "loose", "refit"))
        assert r["loose"]["update_ms"] > 0.5 * r["strict"]["update_ms"]


def test_fallback_renders_the_cpython_table():
    import importlib.util

    from casteljau.spatial import dynamic as _  # noqa: F401  (the fallback imports it)

    spec = importlib.util.spec_from_file_location("dynbench_fallback", ROOT / "widgets" / "dynbench" / "fallback.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)

    class Ctx:
        def __init__(self):
            strings = json.loads((ROOT / "widgets" / "dynbench" / "strings.json").read_text())["en"]
            self.spec, self.state, self.strings = SPEC, {k: f["default"] for k, f in FIELDS.items()}, strings

        def t(self, key, **values):
            text = self.strings[key]
            for k, v in values.items():
                text = text.replace("{" + k + "}", str(v))
            return text

    out = mod.render(Ctx())
    ref = {m["structure"]: m for m in CPYTHON["runs"]["2000"]}
    assert out.count('<tr data-structure="') == 4 and f"CPython {ref['refit']['update_ms']:.2f} ms" in out
    assert out.count('class="cj-bar cj-bar-ref"') == 8 and CPYTHON["date"] in out
