// The coordinate-system converter: a source preset and a target, either a preset or a custom axis
// mapping (for each target axis, the signed source axis it takes), a vector and a rotation in the
// source's numbers; the engine (casteljau.rotation.handedness.converter_figure) returns T, det T, the
// converted vector, quaternion, axis-angle and matrix, the round trip, and both systems drawn side by
// side from their own numbers. The mapping menus are the one statement of T: choosing a preset fills
// them in from the engine's table, and a menu edit goes through handedness.assign_axis (a swap of two
// rows, so T stays a signed permutation) and makes the target custom. This file draws what the engine
// returns: the kit's 3D scene (the same scene widgets/converter/reference.py draws with moderngl) and
// the numbers as text.
import { el } from "../kit/dom";
import { orbitScene } from "../kit/orbit";
import type { Scene } from "../kit/scene3d";
import { loadSpec } from "../kit/spec";
import { defineWidget } from "../kit/widget";
import { call, type Result } from "../runtime/engine";
import specJson from "./spec.json";
import strings from "./strings.json";

const spec = loadSpec(specJson);
const view = specJson.view;
const [W, H] = view.canvas;
type Sys = "opengl" | "direct3d" | "unity" | "blender" | "unreal";
type Axis = "x" | "-x" | "y" | "-y" | "z" | "-z";
type State = {
  src: string; dst: string; vx: number; vy: number; vz: number; axis: string; angle: number; yaw: number; pitch: number; distance: number;
  tx: string; ty: string; tz: string;
};
type Answer = Result<"handedness.converter_figure">;
const deg = (v: number) => `${v.toFixed(1)}°`;
const vec = (a: ArrayLike<number>) => Array.from(a, (x) => (Math.abs(x) < 5e-4 ? 0 : x).toFixed(3)).join(", ");
const mat = (a: ArrayLike<number>) => [0, 1, 2].map((r) => vec(Array.from(a).slice(3 * r, 3 * r + 3))).join("; ");
const rowsOf = (r: readonly string[]) => ({ tx: r[0], ty: r[1], tz: r[2] });
const mapping = (s: State) => [s.tx, s.ty, s.tz] as [Axis, Axis, Axis];

export default defineWidget<State, Answer>({
  spec,
  strings,
  compute: (s) => call("handedness.converter_figure", { src: s.src as Sys, dst: s.dst as Sys | "custom", v: [s.vx, s.vy, s.vz], axis: s.axis as "x" | "y" | "z", angle_deg: s.angle, yaw: s.yaw, pitch: s.pitch, distance: s.distance, mapping: mapping(s) }),
  // a link from before the mapping menus (10 fields) names a preset target: its rows are that preset's
  upgrade: async (s) => (s.dst === "custom" ? {} : rowsOf((await call("handedness.converter_figure", { src: s.src as Sys, dst: s.dst as Sys })).conversion.rows)),
  build(k) {
    const set = (patch: Partial<State>) => k.state.set(patch, { input: true });
    let last: Answer | null = null;
    // a preset (source or target) brings its rows with it, from the engine's table of every preset pair
    const presetRows = (src: string, dst: string) => (dst !== "custom" && last ? rowsOf(last.preset_rows[src][dst]) : {});
    k.select("src", (v) => set({ src: v, ...presetRows(v, k.state.value.dst) }));
    k.select("dst", (v) => set({ dst: v, ...presetRows(k.state.value.src, v) }));
    const assign = k.latest("handedness.assign_axis", (r) => set({ ...rowsOf(r), dst: "custom" }));
    for (const [f, target] of [["tx", "x"], ["ty", "y"], ["tz", "z"]] as const) k.select(f, (v) => assign({ mapping: mapping(k.state.value), target, source: v as Axis }));
    for (const f of ["vx", "vy", "vz"] as const) k.number(f);
    k.segmented("axis");
    k.slider("angle", deg);

    const scene = orbitScene(k, { canvas: view.canvas, orbit: view.orbit, hint: k.t("orbit") });
    if (!scene) return { draw() {} };
    const lines = ["matrix", "rows", "vector", "rotation", "rmatrix", "same"].map(() => el("p", { class: "cj-conv-line" }));
    lines[0].setAttribute("aria-live", "polite");
    k.frame.body.append(scene.element, el("p", { class: "cj-hint" }, `${k.t("legend")} ${k.t("orbit")} ${k.t("mapHint")}`), ...lines);

    return {
      draw(res) {
        last = res;
        scene.limit(res.view.max_pitch);
        const gl = view.gl;
        const meshes: Scene["meshes"] = [];
        for (const side of [res.src_parts, res.dst_parts]) {
          const parts = side as unknown as Record<string, Scene["meshes"][number]>;
          for (const [n, albedo] of Object.entries(gl.parts)) meshes.push({ ...parts[n], lit: true, texture: false, albedo, checker: [albedo, albedo] });
        }
        const segs = res.segments as unknown as Record<string, Float32Array>;
        const ls: Scene["lines"] = Object.entries(gl.lines).map(([n, color]) => ({ positions: segs[n], color }));
        scene.draw({ width: W, height: H, clear: gl.clear, view_proj: res.view.view_proj_gl, light: res.view.light, meshes, lines: ls, labels: res.view.labels });
        const c = res.conversion;
        const others = res.matches.filter((n) => n !== res.dst.name).map((n) => k.t(`dst.${n}`));
        lines[0].textContent = k.t("matrix", { t: mat(c.matrix), d: c.determinant.toFixed(0), mx: c.mapping[0], my: c.mapping[1], mz: c.mapping[2], flip: k.t(c.flips_handedness ? "flip" : "keep") });
        lines[1].textContent = k.t("rows", { rx: c.rows[0], ry: c.rows[1], rz: c.rows[2], same: others.length ? k.t("sameAs", { names: others.join(", ") }) : "" });
        lines[2].textContent = k.t("vector", { a: vec(res.v_src), b: vec(res.v_dst), c: vec(res.round_trip) });
        lines[3].textContent = k.t("rotation", { ua: vec(res.axis_src), aa: res.angle_src_deg.toFixed(1), ub: vec(res.axis_dst), ab: res.angle_dst_deg.toFixed(1), qa: vec(res.q_src), qb: vec(res.q_dst) });
        lines[4].textContent = k.t("rmatrix", { ma: mat(res.m_src), mb: mat(res.m_dst) });
        lines[5].textContent = k.t("same", { g: res.picture_gap_text });
      },
      summary(res) {
        const c = res.conversion;
        return {
          text: k.t("summary", { s: res.src.name, d: res.dst.name, det: c.determinant.toFixed(0), a: vec(res.v_src), b: vec(res.v_dst), ub: vec(res.axis_dst), ab: res.angle_dst_deg.toFixed(1) }),
          values: {
            src: res.src.name, dst: res.dst.name, dst_handedness: res.dst.handedness, matrix: Array.from(c.matrix), determinant: c.determinant, mapping: c.mapping, rows: c.rows, matches: res.matches,
            flips: c.flips_handedness, v_src: Array.from(res.v_src), v_dst: Array.from(res.v_dst), round_trip: Array.from(res.round_trip), q_src: Array.from(res.q_src), q_dst: Array.from(res.q_dst),
            axis_dst: Array.from(res.axis_dst), angle_dst_deg: res.angle_dst_deg, m_dst: Array.from(res.m_dst), picture_gap: res.picture_gap,
          },
        };
      },
    };
  },
});
