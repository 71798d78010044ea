"""Widget folders (widgets/<id>/): every spec loads, page attributes override its defaults as
kit/spec.ts does, the Bezier fallback draws what the engine computes in the spec's viewBox,
and no palette rule restyles an element (dark mode sets CSS custom properties only)."""

from __future__ import annotations

import importlib.util
import re
import sys
from pathlib import Path

import numpy as np
import pytest
from casteljau.curves import bezier

ROOT = Path(__file__).resolve().parents[2]
WIDGETS = ROOT / "widgets"
FOLDERS = sorted(p.parent.name for p in WIDGETS.glob("*/spec.json"))


def _load(path: Path, name: str):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


sys.path.insert(0, str(WIDGETS / "kit"))
from widget_loader import widget  # noqa: E402

widget_spec = widget("kit", "spec")
hooks = _load(ROOT / "docs" / "hooks" / "casteljau_hooks.py", "casteljau_hooks_under_test")


def test_every_widget_folder_is_complete():
    assert "bezier" in FOLDERS
    for name in FOLDERS:
        spec = widget_spec.load(name)
        for file in ("index.ts", "strings.json", "fallback.py"):
            assert (WIDGETS / name / file).is_file(), f"widgets/{name}/{file}"
        for lang in ("zh", "en"):
            assert widget_spec.strings(name, lang)["label"]
        assert set(spec["url"]) <= set(spec["fields"])


def test_page_attributes_override_the_defaults():
    spec = widget_spec.load("bezier")
    state = widget_spec.defaults(spec, {"data-points": "[[0,0],[1,1]]", "data-t": "0.25", "data-basis": "false", "data-hull": "true"})
    assert state == {"points": [[0, 0], [1, 1]], "t": 0.25, "basis": False, "hull": True, "halves": False, "hodograph": False}
    # Malformed attributes keep the spec's defaults (as kit/spec.ts does).
    state = widget_spec.defaults(spec, {"data-points": "[[0,0]]", "data-t": "x", "data-basis": "maybe"})
    assert state == {name: f["default"] for name, f in spec["fields"].items()}


class _Page:
    url = "bezier/"


@pytest.mark.parametrize("lang", ["zh", "en"])
def test_bezier_fallback_draws_the_engine_answer_in_the_spec_viewbox(lang, tmp_path):
    attrs = {"data-points": "[[0.08,0.15],[0.3,0.85],[0.7,0.85],[0.92,0.15]]", "data-t": "0.25", "data-basis": "true"}
    ctx = hooks.FallbackContext("bezier", attrs, lang, _Page(), tmp_path)
    out = hooks._fallback("bezier").render(ctx)
    x, y, w, h = ctx.spec["view"]["viewBox"]
    assert f'viewBox="{x} {y} {w} {h}" style="aspect-ratio: {w} / {h}"' in out
    fig = bezier.figure(points=ctx.state["points"], t=0.25, samples=ctx.spec["view"]["samples"])
    # The legend prints the engine's weights at t: b(i,3)(1/4) = 27/64, 27/64, 9/64, 1/64.
    shown = [float(v) for v in re.findall(r"B\d <b>([0-9.]+)</b>", out)]
    np.testing.assert_allclose(shown, np.round(fig["basis_at_t"], 3))
    np.testing.assert_allclose(fig["basis_at_t"], [27 / 64, 27 / 64, 9 / 64, 1 / 64], atol=1e-15)
    assert out.count('class="cj-handle"') == 4
    assert ctx.t("fallback.note") in out
    ctx_off = hooks.FallbackContext("bezier", {**attrs, "data-basis": "false"}, lang, _Page(), tmp_path)
    assert "cj-basis" not in hooks._fallback("bezier").render(ctx_off)


@pytest.mark.parametrize("lang", ["zh", "en"])
def test_bezier_fallback_draws_the_toggles_when_on(lang, tmp_path):
    attrs = {"data-points": "[[0.08,0.15],[0.3,0.85],[0.7,0.85],[0.92,0.15]]", "data-t": "0.5", "data-basis": "false"}
    render = hooks._fallback("bezier").render
    off = render(hooks.FallbackContext("bezier", attrs, lang, _Page(), tmp_path))
    assert "cj-hull" not in off and "cj-half" not in off and "cj-hodo" not in off
    on = {**attrs, "data-hull": "true", "data-halves": "true", "data-hodograph": "true"}
    ctx = hooks.FallbackContext("bezier", on, lang, _Page(), tmp_path)
    out = render(ctx)
    fig = bezier.figure(points=ctx.state["points"], t=0.5, samples=ctx.spec["view"]["samples"])
    # The hull polygon is the engine's, vertex for vertex; each half has its n+1 control points.
    hull = re.search(r'<polygon class="cj-hull" points="([^"]+)"', out).group(1)
    np.testing.assert_allclose([[float(v) for v in q.split(",")] for q in hull.split()], fig["hull"], atol=1e-5)
    assert out.count('<circle class="cj-half cj-half-left"') == 4 and out.count('<circle class="cj-half cj-half-right"') == 4
    assert out.count('class="cj-hodo-dot"') == 3
    x, y, w, h = ctx.spec["view"]["hodoViewBox"]
    assert f'class="cj-svg2d cj-hodo" viewBox="{x} {y} {w} {h}"' in out
    # The caption prints B'(0.5) = (0.930, 0.000) (tests/engine/test_bezier.py::test_chapter_toggles_of_figure_2).
    assert "(0.930, 0.000)" in out


@pytest.mark.parametrize("lang", ["zh", "en"])
def test_join_fallback_draws_the_linked_plots(lang, tmp_path):
    ctx = hooks.FallbackContext("bezier-join", {}, lang, _Page(), tmp_path)
    out = hooks._fallback("bezier-join").render(ctx)
    assert out.count('<svg class="cj-static-plot"') == 2
    assert 'class="cj-series cj-bj-speed"' in out and 'class="cj-series cj-bj-direction"' in out
    # The legends print the marker at the join: u = 0.5, the leaving speed 0.9 and direction 0
    # (tests/engine/test_bezier_shape_length.py::test_join_plots_show_the_chapter_cases).
    assert re.findall(r"<b>([-0-9.]+)</b>", out) == ["0.50", "0.90", "0.50", "0.00"]


@pytest.mark.parametrize("lang", ["zh", "en"])
def test_circle_fallback_prints_the_engine_errors(lang, tmp_path):
    ctx = hooks.FallbackContext("bezier-circle", {}, lang, _Page(), tmp_path)
    out = hooks._fallback("bezier-circle").render(ctx)
    f = bezier.circle_figure(kappa=ctx.state["kappa"], samples=ctx.spec["view"]["samples"])
    assert f"= {f['extremes_e4'][0]:.3f} × 10⁻⁴" in out and f["max_abs_error"] == pytest.approx(2.725e-4, abs=1e-7)
    assert out.count('<svg class="cj-static-plot"') == 1 and out.count('class="cj-ctrl"') == 4


def test_palette_rules_set_custom_properties_only():
    # A dark-mode rule that sets fill or stroke on an element is how the control polygon got
    # painted over: stroke on the level dots (no width: 1 user unit) and fill on polylines.
    for css in [WIDGETS / "casteljau.css", *WIDGETS.glob("*/*.css")]:
        for selector, body in re.findall(r"([^{}]+)\{([^}]*)\}", css.read_text(encoding="utf-8")):
            if "slate" in selector:
                props = [d.split(":")[0].strip() for d in body.split(";") if d.strip()]
                assert all(p.startswith("--") for p in props), f"{css.name}: {selector.strip()} sets {props}"
