// Two cubics joined at a shared point S: drag the handles beside S and see which continuity
// holds (C0 always, G1 when the handles are collinear on both sides, C1 when the velocities
// are also equal for the chosen parameter intervals). Everything shown comes from the engine
// (casteljau.curves.bezier.join_figure). Two linked views share the one state: the curves, and
// below them the velocity across the join over the global parameter (speed and direction, each a
// kit plot), so a drag in the curve view redraws the plots and a jump at the join shows as a step.
import { el } from "../kit/dom";
import { loadSpec, type PointsField } from "../kit/spec";
import { pointsAttr } from "../kit/svg2d";
import { defineWidget } from "../kit/widget";
import { call } from "../runtime/engine";
import type { BezierJoinFigure } from "../runtime/engine-api";
import specJson from "./spec.json";
import strings from "./strings.json";

const spec = loadSpec(specJson);
const view = specJson.view;
const points = spec.fields.points as PointsField;

type State = { points: number[][]; h1: number };
type Answer = BezierJoinFigure;
const f = (v: number, d = 3) => v.toFixed(d);

export default defineWidget<State, Answer>({
  spec,
  strings,
  compute: (s) => call("bezier.join_figure", { points: s.points, intervals: [1, s.h1], samples: view.samples }),
  build(k) {
    k.slider("h1");
    k.number("h1", "h1Exact");
    const fig = k.svg2d({ viewBox: view.viewBox as [number, number, number, number], className: "cj-bjoin", label: k.t("label") });
    const poly1 = fig.line(fig.plot, "cj-polygon");
    const poly2 = fig.line(fig.plot, "cj-polygon");
    const first = fig.line(fig.plot, "cj-first");
    const second = fig.line(fig.plot, "cj-second");
    const handles = fig.handles({
      field: points,
      radius: view.handleRadius,
      labelOffset: view.labelOffset,
      name: (i) => view.names[i],
      label: (i, [x, y]) => k.t("point", { name: view.names[i], x: x.toFixed(2), y: y.toFixed(2) }),
      onMove: (i, p) => k.state.set({ points: k.state.value.points.map((q, j) => (j === i ? p : q)) }, { input: true }),
    });
    const status = el("p", { class: "cj-join-status", "aria-live": "polite" });
    fig.svg.after(status);
    const common = { xLabel: k.t("uAxis"), xRange: [0, 1] as [number, number], height: view.plot.height, decimals: view.plot.decimals };
    const speed = k.plot({ ...common, label: k.t("speedTitle"), yLabel: k.t("speedAxis"), yRange: [0, 3], name: () => k.t("speed"), colour: () => "--cj-speed" });
    const direction = k.plot({ ...common, label: k.t("directionTitle"), yLabel: k.t("directionAxis"), yRange: [-180, 180], name: () => k.t("direction"), colour: () => "--cj-direction" });
    const flag = (ok: boolean) => el("span", { class: ok ? "cj-yes" : "cj-no" }, k.t(ok ? "yes" : "no"));
    return {
      preview(s) {
        handles.update(s.points);
      },
      draw(res, s) {
        poly1.setAttribute("points", pointsAttr(s.points.slice(0, 4).flat()));
        poly2.setAttribute("points", pointsAttr(s.points.slice(3).flat()));
        first.setAttribute("points", pointsAttr(res.first));
        second.setAttribute("points", pointsAttr(res.second));
        const line = el("span");
        line.append("C0 ", flag(res.c0), `${k.t("sep")}G1 `, flag(res.g1), `${k.t("sep")}C1 `, flag(res.c1));
        const detail = el("span", {}, " · " + k.t("detail", { ratio: f(res.speed_ratio, 2), angle: f(res.angle_deg, 1), zero: res.zero_handle ? k.t("zero") : "" }));
        status.replaceChildren(line, detail);
        // The marker at the join, at the leaving side's values (the first sample of the second piece).
        const m = res.u.length / 2;
        speed.setYRange(res.speed_range);
        speed.setData(res.u_fraction, [res.speed]);
        speed.setMarker(res.u_fraction[m], [res.speed[m]]);
        direction.setYRange(res.direction_range);
        direction.setData(res.u_fraction, [res.direction_deg]);
        direction.setMarker(res.u_fraction[m], [res.direction_deg[m]]);
      },
      summary(res) {
        const m = res.u.length / 2;
        const yn = (b: boolean) => k.t(b ? "yes" : "no");
        return {
          text: k.t("summary", { c0: yn(res.c0), g1: yn(res.g1), c1: yn(res.c1), ix: f(res.tangent_in[0]), iy: f(res.tangent_in[1]), ox: f(res.tangent_out[0]), oy: f(res.tangent_out[1]), ratio: f(res.speed_ratio, 3), angle: f(res.angle_deg, 2) }),
          values: { c0: res.c0, g1: res.g1, c1: res.c1, zero_handle: res.zero_handle, speed_ratio: res.speed_ratio, angle_deg: res.angle_deg, tangent_in: Array.from(res.tangent_in), tangent_out: Array.from(res.tangent_out), joint: res.joint, speed_step: [res.speed[m - 1], res.speed[m]], direction_step: [res.direction_deg[m - 1], res.direction_deg[m]] },
        };
      },
    };
  },
});
