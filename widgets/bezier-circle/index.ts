// The cubic quarter circle: a slider for the handle length κ, the cubic over the exact arc, and its
// radius error r(t) − 1 plotted over t, with two presets whose values come from the engine (the
// midpoint on the circle, and the κ with the smallest largest error). Everything drawn comes from
// the engine (casteljau.curves.bezier.circle_figure).
import { el, svgEl } from "../kit/dom";
import { loadSpec } from "../kit/spec";
import { pointsAttr } from "../kit/svg2d";
import { defineWidget } from "../kit/widget";
import { call } from "../runtime/engine";
import type { BezierCircleFigure } from "../runtime/engine-api";
import specJson from "./spec.json";
import strings from "./strings.json";

const spec = loadSpec(specJson);
const view = specJson.view;

type State = { kappa: number };
type Answer = BezierCircleFigure;
const e = (v: number) => v.toFixed(3); // values in units of 1e-4 (the engine's *_e4)

export default defineWidget<State, Answer>({
  spec,
  strings,
  compute: (s) => call("bezier.circle_figure", { kappa: s.kappa, samples: view.samples }),
  build(k) {
    k.slider("kappa", (v) => v.toFixed(4));
    k.number("kappa", "kappaExact");
    // The presets: the engine's constants (every answer carries them).
    let presets: Answer | null = null;
    k.button("midpoint", () => presets && k.state.set({ kappa: presets.kappa_midpoint }, { input: true }));
    k.button("minimax", () => presets && k.state.set({ kappa: presets.kappa_minimax }, { input: true }));
    const fig = k.svg2d({ viewBox: view.viewBox as [number, number, number, number], className: "cj-bcircle", label: k.t("label") });
    const arc = fig.line(fig.plot, "cj-arc");
    const polygon = fig.line(fig.plot, "cj-polygon");
    const cubic = fig.line(fig.plot, "cj-cubic");
    const ctrl = fig.layer("cj-ctrls");
    const errors = el("p", { class: "cj-bc-errors", "aria-live": "polite" });
    fig.svg.after(errors);
    const plot = k.plot({ label: k.t("errorTitle"), xLabel: "t", yLabel: k.t("errorAxis"), xRange: [0, 1], yRange: [-3, 3], height: view.plot.height, decimals: view.plot.decimals, name: () => k.t("error"), colour: () => "--cj-error" });
    return {
      draw(res) {
        presets = res;
        arc.setAttribute("points", pointsAttr(res.arc));
        polygon.setAttribute("points", pointsAttr(res.points));
        cubic.setAttribute("points", pointsAttr(res.curve));
        ctrl.replaceChildren();
        for (let j = 0; j < res.points.length; j += 2) ctrl.append(svgEl("circle", { class: "cj-ctrl", cx: res.points[j], cy: res.points[j + 1], r: view.pointRadius }));
        const [abs, hi, lo, half] = res.extremes_e4;
        errors.textContent = k.t("errors", { abs: e(abs), hi: e(hi), lo: e(lo), half: e(half) });
        plot.setYRange(res.range_e4);
        plot.setData(res.ts, [res.error_e4]);
        plot.setMarker(0.5, [half]);
      },
      summary(res, s) {
        return {
          text: k.t("summary", { kappa: s.kappa.toFixed(7), abs: e(res.extremes_e4[0]), hi: e(res.extremes_e4[1]), lo: e(res.extremes_e4[2]), half: e(res.extremes_e4[3]) }),
          values: { kappa: s.kappa, max_error: res.max_error, min_error: res.min_error, max_abs_error: res.max_abs_error, error_at_half: res.error_at_half, kappa_midpoint: res.kappa_midpoint, kappa_minimax: res.kappa_minimax },
        };
      },
    };
  },
});
