// The Bezier figure: draggable control points, the de Casteljau construction at t, the
// traced curve and the Bernstein basis plot; toggles add the control points' convex hull, the
// two halves of the split at t and the hodograph (in a panel of its own, scaled by the engine
// into the unit disc). Everything drawn comes from the engine
// (casteljau.curves.bezier.figure); this file only describes the figure.
import { el, svgEl } from "../kit/dom";
import { loadSpec, type PointsField } from "../kit/spec";
import { pointsAttr } from "../kit/svg2d";
import { defineWidget } from "../kit/widget";
import { call, type NDArray } from "../runtime/engine";
import type { BezierFigure } from "../runtime/engine-api";
import specJson from "./spec.json";
import strings from "./strings.json";

const spec = loadSpec(specJson);
const view = specJson.view;
const points = spec.fields.points as PointsField;

type State = { points: number[][]; t: number; basis: boolean; hull: boolean; halves: boolean; hodograph: boolean };
type Answer = BezierFigure;

/** The k rows of a (k, m) engine array (C order). */
const rows = (a: NDArray, k: number) => Array.from({ length: k }, (_, i) => a.subarray((i * a.length) / k, ((i + 1) * a.length) / k));
const fixed = (v: number) => v.toFixed(3);
/** A new control point just beyond the last one, inside the box; the reader then drags it. */
const beyond = (p: number[][]) => {
  const [[ax, ay], [bx, by]] = p.slice(-2);
  return [bx + (bx - ax) * 0.3, by + (by - ay) * 0.3 + 0.1].map((v) => Math.min(points.range[1], Math.max(points.range[0], Math.round(v * 10 ** points.decimals) / 10 ** points.decimals)));
};

export default defineWidget<State, Answer>({
  spec,
  strings,
  compute: (s) => call("bezier.figure", { points: s.points, t: s.t, samples: view.samples }),
  build(k) {
    const set = k.state.set;
    k.slider("t");
    k.number("t", "tExact");
    k.play((s, dt) => ({ t: s.t + dt * view.playSpeed > 1 ? 0 : s.t + dt * view.playSpeed }));
    k.button("add", (s) => set({ points: [...s.points, beyond(s.points)] }), (s) => s.points.length < points.count[1]);
    k.button("remove", (s) => set({ points: s.points.slice(0, -1) }), (s) => s.points.length > points.count[0]);
    k.checkbox("basis");
    k.checkbox("hull");
    k.checkbox("halves");
    k.checkbox("hodograph");
    const degree = k.text("cj-degree");
    degree.setAttribute("aria-live", "polite");

    const fig = k.svg2d({ viewBox: view.viewBox as [number, number, number, number], className: "cj-bezier", label: k.t("label") });
    const hull = svgEl("polygon", { class: "cj-hull" });
    fig.plot.append(hull);
    const curve = fig.line(fig.plot, "cj-curve");
    const halves = fig.layer("cj-halves");
    const levels = fig.layer("cj-levels");
    const trace = fig.line(fig.plot, "cj-trace");
    const point = fig.dot(fig.plot, "cj-point", view.pointRadius);
    const handles = fig.handles({
      field: points,
      radius: view.handleRadius,
      labelOffset: view.labelOffset,
      name: (i) => `P${i}`,
      label: (i, [x, y]) => k.t("point", { i, x: x.toFixed(2), y: y.toFixed(2) }),
      onMove: (i, p) => set({ points: k.state.value.points.map((q, j) => (j === i ? p : q)) }, { input: true }),
    });
    // The hodograph panel: its axes through the origin, the scaled control polygon and curve, B'(t) as an arrow from 0.
    const [hx, hy, hw, hh] = view.hodoViewBox;
    const hodo = k.svg2d({ viewBox: [hx, hy, hw, hh], className: "cj-hodo", label: k.t("hodoTitle") });
    hodo.plot.append(svgEl("line", { class: "cj-hodo-axis", x1: hx, x2: hx + hw, y1: 0, y2: 0 }), svgEl("line", { class: "cj-hodo-axis", x1: 0, x2: 0, y1: hy, y2: hy + hh }));
    const hodoPolygon = hodo.line(hodo.plot, "cj-hodo-polygon");
    const hodoCurve = hodo.line(hodo.plot, "cj-hodo-curve");
    const hodoDots = hodo.layer("cj-hodo-dots");
    const hodoArrow = svgEl("line", { class: "cj-hodo-arrow", x1: 0, y1: 0 });
    hodo.plot.append(hodoArrow);
    const hodoPoint = hodo.dot(hodo.plot, "cj-hodo-point", view.hodoPointRadius);
    const hodoCaption = el("p", { class: "cj-hodo-caption" });
    hodo.svg.after(hodoCaption);
    const plot = k.plot({
      label: k.t("basisTitle"),
      xLabel: "t",
      yLabel: k.t("basisAxis"),
      xRange: [0, 1],
      yRange: [0, 1],
      height: view.plot.height,
      decimals: view.plot.decimals,
      ticks: view.plot.ticks,
      name: (i) => `B${i}`,
      colour: (i) => `--cj-basis-${i % view.basisClasses}`,
    });

    return {
      preview(s) {
        handles.update(s.points);
        plot.el.hidden = !s.basis;
        hull.style.display = s.hull ? "" : "none";
        halves.style.display = s.halves ? "" : "none";
        hodo.svg.style.display = s.hodograph ? "" : "none";
        hodoCaption.hidden = !s.hodograph;
      },
      draw(res, s) {
        const d = res.point.length; // 2 here (the handles are 2-D); rows of the engine's (k, d) arrays
        degree.textContent = k.t("degree", { n: res.degree });
        curve.setAttribute("points", pointsAttr(res.curve));
        trace.setAttribute("points", pointsAttr(res.trace));
        point.setAttribute("cx", String(res.point[0]));
        point.setAttribute("cy", String(res.point[1]));
        levels.replaceChildren();
        res.levels.slice(0, -1).forEach((lv, i) => {
          // The last level is B(t) itself; level 0 is the control polygon (its points are the handles).
          const cls = `cj-level cj-level-${Math.min(i, view.levelClasses - 1)}`;
          levels.append(svgEl("polyline", { class: cls, points: pointsAttr(lv) }));
          if (i > 0) for (let j = 0; j < lv.length; j += 2) levels.append(svgEl("circle", { class: cls, cx: lv[j], cy: lv[j + 1], r: view.dotRadius }));
        });
        hull.setAttribute("points", pointsAttr(res.hull));
        halves.replaceChildren();
        for (const [cls, half] of [["cj-half cj-half-left", res.left], ["cj-half cj-half-right", res.right]] as const) {
          halves.append(svgEl("polyline", { class: cls, points: pointsAttr(half, d) }));
          for (let j = 0; j < half.length; j += d) halves.append(svgEl("circle", { class: cls, cx: half[j], cy: half[j + 1], r: view.pointRadius }));
        }
        hodoPolygon.setAttribute("points", pointsAttr(res.hodograph_polygon, d));
        hodoCurve.setAttribute("points", pointsAttr(res.hodograph_curve, d));
        hodoDots.replaceChildren();
        for (let j = 0; j < res.hodograph_polygon.length; j += d) hodoDots.append(svgEl("circle", { class: "cj-hodo-dot", cx: res.hodograph_polygon[j], cy: res.hodograph_polygon[j + 1], r: view.hodoDotRadius }));
        hodoArrow.setAttribute("x2", String(res.hodograph_point[0]));
        hodoArrow.setAttribute("y2", String(res.hodograph_point[1]));
        hodoPoint.setAttribute("cx", String(res.hodograph_point[0]));
        hodoPoint.setAttribute("cy", String(res.hodograph_point[1]));
        hodoCaption.textContent = k.t("hodoScale", { s: String(Number(res.hodograph_scale.toPrecision(3))), x: fixed(res.tangent[0]), y: fixed(res.tangent[1]) });
        plot.setData(res.basis_ts, rows(res.basis, res.degree + 1));
        plot.setMarker(s.t, res.basis_at_t);
      },
      summary(res, s) {
        const w = Array.from(res.basis_at_t);
        return {
          text: k.t("summary", { n: res.degree, t: fixed(s.t), x: fixed(res.point[0]), y: fixed(res.point[1]), w: w.map(fixed).join(", ") }),
          values: {
            degree: res.degree,
            t: s.t,
            point: Array.from(res.point),
            weights: w,
            tangent: Array.from(res.tangent),
            hull: Array.from(res.hull),
            left: Array.from(res.left),
            right: Array.from(res.right),
            hodograph: Array.from(res.hodograph),
            hodograph_scale: res.hodograph_scale,
          },
        };
      },
    };
  },
});
