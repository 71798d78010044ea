// The Rodrigues figure: a unit axis u (set on the sphere gizmo or with sliders), a vector v (typed, or
// turned on a second sphere gizmo, its length kept) and
// an angle θ; the engine (casteljau.rotation.quatfig.rodrigues) splits v into v∥ and v⊥, builds
// w = u × v⊥, turns v⊥ on its circle and adds the pieces, and evaluates the three-term formula
// with the current numbers. This file draws what it returns: the kit's 3D scene (the same scene
// widgets/rodrigues/reference.py draws with moderngl), a table of the vectors and the formula.
import { directionControl } from "../kit/direction";
import { el } from "../kit/dom";
import { directionGizmo, orbitScene } from "../kit/orbit";
import type { Scene } from "../kit/scene3d";
import { loadSpec } from "../kit/spec";
import { tex } from "../kit/tex";
import { defineWidget } from "../kit/widget";
import { call, type Result } from "../runtime/engine";
import specJson from "./spec.json";
import strings from "./strings.json";

const spec = loadSpec(specJson);
const view = specJson.view;
const [W, H] = view.canvas;
type State = { az: number; el: number; vx: number; vy: number; vz: number; angle: number; yaw: number; pitch: number; distance: number };
type Answer = Result<"quatfig.rodrigues">;
const deg = (v: number) => `${v.toFixed(1)}°`;
const vec = (a: ArrayLike<number>) => Array.from(a, (x) => (Math.abs(x) < 5e-4 ? 0 : x).toFixed(3)).join(", ");

export default defineWidget<State, Answer>({
  spec,
  strings,
  compute: (s) => call("quatfig.rodrigues", { axis_azimuth: s.az, axis_elevation: s.el, v: [s.vx, s.vy, s.vz], angle_deg: s.angle, yaw: s.yaw, pitch: s.pitch, distance: s.distance }),
  build(k) {
    k.slider("angle", deg);
    k.number("angle");
    k.play((s, dt) => ({ angle: ((s.angle + view.playDegreesPerSecond * dt + 360) % 720) - 360 }));
    k.slider("az", deg);
    k.slider("el", deg);
    for (const f of ["vx", "vy", "vz"] as const) k.number(f);

    const set = k.state.set;
    let last: Answer | null = null;
    const scene = orbitScene(k, { canvas: view.canvas, orbit: view.orbit, hint: k.t("orbit") });
    if (!scene) return { draw() {} };
    const gizmo = directionGizmo(k, {
      az: "az", el: "el", degrees: true, label: k.t("axis"), hint: k.t("axisHint"), ...view.gizmo,
      valueText: (a) => k.t("axisValue", { az: Math.round(a.azimuth_deg), el: Math.round(a.elevation_deg) }),
    });
    // v on the kit's direction piece: the engine turns v to the picked direction, or by a step, keeping its length.
    const turnV = k.latest("quatfig.turn_vector", (r) => set({ vx: r.v[0], vy: r.v[1], vz: r.v[2] }, { input: true }));
    const vOf = () => {
      const s = k.state.value;
      return { v: [s.vx, s.vy, s.vz], yaw: s.yaw, pitch: s.pitch };
    };
    const vGizmo = directionControl({
      label: k.t("vDir"), hint: k.t("vHint"), ...view.gizmo,
      valueText: (a) => k.t("vValue", { az: Math.round(a.azimuth_deg), el: Math.round(a.elevation_deg), n: last ? last.rows.find((r) => r.name === "v")!.length.toFixed(3) : "" }),
      onPick: (x, y) => turnV({ ...vOf(), x, y }),
      onStep: (dAz, dEl) => turnV({ ...vOf(), d_azimuth_deg: dAz, d_elevation_deg: dEl }),
    });
    const below = el("div", { class: "cj-rodrigues-below" });
    below.append(gizmo.element, vGizmo.element, el("p", { class: "cj-hint" }, `${k.t("orbit")} ${k.t("axisHint")} ${k.t("vHint")}`));
    const body = el("tbody");
    const head = el("tr");
    for (const h of ["name", "value", "length"]) head.append(el("th", { scope: "col" }, k.t(h)));
    const table = el("table", { class: "cj-rodrigues-table" });
    table.append(el("thead"), body);
    table.firstChild!.appendChild(head);
    const formula = el("div", { class: "cj-quat-tex" });
    const note = el("p", { class: "cj-quat-note" });
    note.setAttribute("aria-live", "polite");
    k.frame.body.append(scene.element, below, note, formula, table);

    return {
      draw(res) {
        last = res;
        scene.limit(res.view.max_pitch);
        const gl = view.gl;
        const segs = res.segments as unknown as Record<string, Float32Array>;
        const lines: Scene["lines"] = Object.entries(gl.lines).filter(([n]) => segs[n].length > 0).map(([n, color]) => ({ positions: segs[n], color }));
        const tips = res.tips as unknown as Record<string, ArrayLike<number>>;
        const points: Scene["points"] = Object.entries(tips).map(([n, p]) => ({ positions: new Float32Array(Array.from(p)), color: (gl.lines as Record<string, number[]>)[n === "u" ? "axis" : n], size: gl.tipSize }));
        scene.draw({ width: W, height: H, clear: gl.clear, view_proj: res.view.view_proj_gl, light: res.view.light, meshes: [], lines, points, labels: res.view.labels });
        gizmo.show(res.gizmo);
        vGizmo.show(res.v_gizmo);
        body.replaceChildren(...res.rows.map((r) => {
          const tr = el("tr");
          tr.append(el("th", { scope: "row" }, k.t(`row.${r.name}`)), el("td", {}, `(${vec(r.value)})`), el("td", {}, r.length.toFixed(3)));
          return tr;
        }));
        tex(formula, res.tex);
        const notes = [res.parallel ? k.t("parallel") : "", res.identity ? k.t("identity") : "", res.half_turn ? k.t("half") : ""].filter(Boolean);
        note.textContent = [...notes, k.t("check", { d: res.agreement.toExponential(1) })].join(" ");
      },
      summary(res) {
        const row = (n: string) => res.rows.find((r) => r.name === n)!.value;
        return {
          text: k.t("summary", { u: vec(res.axis), v: vec(res.v), a: res.angle_deg.toFixed(1), par: vec(row("v_par")), perp: vec(row("v_perp")), rot: vec(res.v_rot) }),
          values: { axis: Array.from(res.axis), v: Array.from(res.v), angle_deg: res.angle_deg, v_par: Array.from(row("v_par")), v_perp: Array.from(row("v_perp")), w: Array.from(row("w")), v_rot: Array.from(res.v_rot), parallel: res.parallel, identity: res.identity, half_turn: res.half_turn },
        };
      },
    };
  },
});
