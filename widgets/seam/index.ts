// The grid rolled into a cylinder (casteljau.modeling.mesh.seam_figure): the seam column stored
// twice for its two UVs, smooth normals recomputed with or without welding the two copies, the
// seam line and the tangent frames (T, B, N) from the engine's tangents, seen by the engine's
// orbit camera in its light. The same scene widgets/seam/reference.py draws with moderngl.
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
type State = { x: number; y: number; weld: boolean; seam: boolean; texture: boolean; frames: boolean; yaw: number; pitch: number; distance: number };
type Answer = Result<"mesh.seam_figure">;

export default defineWidget<State, Answer>({
  spec,
  strings,
  compute: (s) => call("mesh.seam_figure", { x_size: s.x, y_size: s.y, weld: s.weld, frame_length: view.frameLength, yaw: s.yaw, pitch: s.pitch, distance: s.distance }),
  build(k) {
    k.number("x");
    k.number("y");
    for (const f of ["weld", "seam", "texture", "frames"] as const) k.checkbox(f);
    const stats = k.text("cj-stats");
    const scene = orbitScene(k, { canvas: view.canvas, orbit: view.orbit, hint: k.t("orbit") });
    if (!scene) return { draw() {} };
    k.frame.body.append(scene.element, el("p", { class: "cj-hint cj-seam-legend" }, `${k.t("legend")} ${k.t("orbit")}`));
    const degrees = (a: number) => a.toFixed(1);

    return {
      draw(m, s) {
        scene.limit(m.view.max_pitch);
        const gl = view.gl;
        const lines: Scene["lines"] = [];
        if (s.seam) lines.push({ positions: m.seam_lines, color: gl.seam });
        if (s.frames) lines.push({ positions: m.tangent_lines, color: gl.tangent }, { positions: m.bitangent_lines, color: gl.bitangent }, { positions: m.normal_lines, color: gl.normal });
        scene.draw({
          width: W, height: H, clear: gl.clear, view_proj: m.view.view_proj_gl, light: m.view.light,
          meshes: [{ positions: m.positions, normals: m.normals, uvs: m.uvs, indices: m.indices, lit: true, texture: s.texture, albedo: gl.albedo, checker: gl.checker }],
          lines,
          labels: m.view.labels,
        });
        stats.textContent = k.t("stats", { v: m.vertex_count, p: m.shared_vertex_count, t: m.triangle_count, a: degrees(m.seam_angle_deg) });
      },
      summary(m, s) {
        return {
          text: k.t("summary", { x: s.x, y: s.y, v: m.vertex_count, d: m.vertex_count - m.shared_vertex_count, a: degrees(m.seam_angle_deg), w: s.weld ? k.t("welded") : "" }),
          values: { vertex_count: m.vertex_count, shared_vertex_count: m.shared_vertex_count, triangle_count: m.triangle_count, seam_angle_deg: m.seam_angle_deg, seam_vertices: Array.from(m.seam_vertices), handedness: Array.from(m.handedness) },
        };
      },
    };
  },
});
