"""Temporal modes in motion (docs/antialiasing.md, the temporal section): the lab's kept sequences
(one frame's work per step), the per-frame flicker and the error over frames (aalab.motion), and the
chapter's numbers about them."""

import numpy as np
import pytest
from casteljau.api import WORK_BUDGET
from casteljau.raster import aa, aalab, quality
from casteljau.raster import pipeline as R
from casteljau.raster.aa import lab
from casteljau.registry import call


@pytest.fixture(autouse=True)
def _cold():
    lab._SEQUENCES.clear()
    yield
    lab._SEQUENCES.clear()


@pytest.mark.parametrize("mode", aa.TEMPORAL_MODES)
def test_kept_sequence_equals_render_sequence_in_any_order(mode):
    seq = aa.render_sequence(lambda n: R.scene("rotating", 24, 24, float(n)), mode, 24, 24, 8).astype(np.float32)
    for n in (5, 2, 7, 0, 6):  # forward, back, forward past the kept frames, the first, back again
        assert np.array_equal(aa.render("rotating", mode, 24, 24, n)["image"], seq[n])
    # The shading count is that of the frame's own raw render.
    raw = aa.render_mode(R.scene("rotating", 24, 24, 3.0), mode, 24, 24, frame=3)
    assert aa.render("rotating", mode, 24, 24, 3)["shading_invocations"] == raw.shading_invocations


def test_step_costs_one_frame_and_the_declared_cost_follows():
    one = aa.frame_cost("taa", "rotating", 256, 256)
    assert aalab._frame_cost("rotating", "taa", 256, 12) == 13 * one > WORK_BUDGET  # cold: frames 0..12
    with pytest.raises(ValueError, match="size, frame: this call asks for"):
        call("aalab.frame", {"scene": "rotating", "mode": "taa", "size": 256, "frame": 12})
    for n in range(12):  # a player walks there one frame per call, each within the budget
        assert aalab._frame_cost("rotating", "taa", 256, n) == one <= WORK_BUDGET
        call("aalab.frame", {"scene": "rotating", "mode": "taa", "size": 256, "frame": n})
    assert aa.frames_to_render("rotating", "taa", 256, 256, 12) == 1
    f = call("aalab.frame", {"scene": "rotating", "mode": "taa", "size": 256, "frame": 12})
    assert aalab._frame_cost("rotating", "taa", 256, 4) == 0  # stepping back renders nothing
    seq = aa.render_sequence(lambda n: R.scene("rotating", 256, 256, float(n)), "taa", 256, 256, 13)
    assert np.array_equal(f["rgba"], aalab.rgba8(seq[12].astype(np.float32)))
    # Single-frame modes always cost one frame.
    assert aa.frames_to_render("rotating", "msaa4", 256, 256, 12) == 1


def test_kept_sequences_are_bounded():
    for mode in ("taa", "txaa2", "txaa4", "mfaa", "taa"):
        for size in (16, 20):
            aa.render("siemens_star", mode, size, size, 1)
    assert len(lab._SEQUENCES) == lab.KEPT_SEQUENCES
    assert list(lab._SEQUENCES)[-1] == ("siemens_star", "taa", 20, 20)


def test_flicker_steps_properties():
    rng = np.random.default_rng(3)
    truths = rng.random((5, 4, 4, 3))
    assert np.array_equal(aalab.flicker_steps(truths, truths), np.zeros(4))  # the truth: zero by definition
    still = np.broadcast_to(rng.random((4, 4, 3)), (5, 4, 4, 3))
    assert np.array_equal(aalab.flicker_steps(still, still[:1]), np.zeros(4))  # still frames of a still scene
    # An image that follows the truth plus a constant offset does not flicker either.
    assert np.allclose(aalab.flicker_steps(truths + 0.1, truths), 0.0)
    # Known answer: one of 4 pixels changes its luma by 0.5 in frame 1 only.
    f = np.zeros((3, 2, 2, 3))
    f[1, 0, 0] = 0.5
    assert np.allclose(aalab.flicker_steps(f, np.zeros((1, 2, 2, 3))), [0.125, 0.125])


@pytest.mark.parametrize("mode", ["none", "msaa4", "fxaa", "csaa8"])
def test_single_frame_modes_do_not_flicker_on_a_still_scene(mode):
    m = aalab.motion("siemens_star", mode, 24)
    assert not m["moves"] and np.array_equal(m["flicker"], np.zeros(15))
    assert np.all(m["rmse"] == m["rmse"][0])  # every frame the same image against the same truth


def test_motion_rmse_is_quality_rmse_per_frame():
    m = aalab.motion("rotating", "txaa2", 24)
    assert m["moves"] and m["frames"].tolist() == list(range(16)) and m["flicker_frames"].tolist() == list(range(1, 16))
    seq = aa.render_frames("rotating", "txaa2", 24, 24, 16).astype(np.float64)
    for k in (0, 7, 15):
        gt, _ = quality.ground_truth(R.scene("rotating", 24, 24, float(k)), 24, 24)
        assert m["rmse"][k] == quality.rmse(seq[k], gt)
    truths = np.stack([quality.ground_truth(R.scene("rotating", 24, 24, float(k)), 24, 24)[0] for k in range(16)])
    assert np.array_equal(m["flicker"], aalab.flicker_steps(seq, truths))


def test_motion_fits_the_budget_and_bad_input():
    for scene in R.SCENES:
        for mode in aa.MODES:
            assert aalab._motion_cost(scene, mode, 32) <= WORK_BUDGET
    with pytest.raises(ValueError, match="size: must be <= 48"):
        aalab.motion("rotating", "taa", 64)
    with pytest.raises(ValueError, match="mode: unknown value"):
        aalab.motion("rotating", "taa3")
    with pytest.raises(ValueError, match="scene: unknown value"):
        call("aalab.motion", {"scene": "teapot", "mode": "taa"})


def test_chapter_temporal_numbers():
    # The temporal section's numbers: aalab.motion at the figure's 32 x 32 (widgets/aalab/spec.json view.motion).
    r = lambda scene, mode: aalab.motion(scene, mode, 32)  # noqa: E731
    star_taa = r("siemens_star", "taa")
    assert [round(float(star_taa["rmse"][k]), 3) for k in (0, 7, 15)] == [0.205, 0.103, 0.053]
    assert round(float(r("siemens_star", "msaa4")["rmse"][0]), 3) == 0.069
    assert round(float(star_taa["flicker"].mean()), 4) == 0.0121
    mf = r("siemens_star", "mfaa")
    assert [round(float(mf["rmse"][k]), 3) for k in (0, 1)] == [0.118, 0.070]
    fan_txaa = r("rotating", "txaa4")
    assert [round(float(fan_txaa["rmse"][k]), 3) for k in (0, 15)] == [0.033, 0.068]
    assert round(float(r("rotating", "msaa4")["rmse"][15]), 3) == 0.029
    flick = {m: round(float(r("rotating", m)["flicker"].mean()), 4) for m in ("none", "msaa4", "taa", "txaa4")}
    assert flick == {"none": 0.0094, "msaa4": 0.0079, "taa": 0.0056, "txaa4": 0.0043}


@pytest.mark.build  # reads widgets/aalab/spec.json (not mounted in Pyodide)
def test_figure_motion_size_is_the_prose_size():
    import json
    from pathlib import Path

    spec = json.loads((Path(__file__).resolve().parents[2] / "widgets/aalab/spec.json").read_text())
    assert spec["view"]["motion"] == 32
    assert spec["view"]["temporal"] == list(aa.TEMPORAL_MODES)  # the figure walks exactly the temporal modes
