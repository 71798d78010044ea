// BVH in 3D: a mesh's triangles, the BVH boxes of one depth (casteljau.spatial.bvh3d.explorer),
// and a ray the reader casts from the camera by clicking the picture (camera.pick_ray unprojects
// the pixel) or, from the keyboard, by moving a cursor and pressing Enter. The ray stays in the
// world while the camera orbits; the nodes it visited, the triangles it tested and the hit come
// from the engine's traversal. The scene is the one widgets/bvh3d/reference.py draws with moderngl.
import { orbitScene } from "../kit/orbit";
import type { Scene } from "../kit/scene3d";
import { loadSpec, quantize } from "../kit/spec";
import { defineWidget } from "../kit/widget";
import { call, type Result } from "../runtime/engine";
import specJson from "./spec.json";
import strings from "./strings.json";

const spec = loadSpec(specJson);
const view = specJson.view;
const [W, H] = view.canvas;
type Mesh = "wave" | "sphere" | "torus";
type State = { mesh: string; method: string; leaf: number; depth: number; ray: number[][]; cx: number; cy: number; yaw: number; pitch: number; distance: number };
type Answer = Result<"bvh3d.explorer">;
const f3 = (v: number) => v.toFixed(3);
const q = (field: "cx" | "cy", v: number) => quantize(spec.fields[field], Math.min(1, Math.max(-1, v))) as number;

export default defineWidget<State, Answer>({
  spec,
  strings,
  compute: (s) =>
    call("bvh3d.explorer", {
      origin: s.ray[0], direction: s.ray[1], mesh: s.mesh as Mesh, method: s.method as "sah" | "median",
      leaf_size: s.leaf, depth: s.depth, cursor: [s.cx, s.cy], yaw: s.yaw, pitch: s.pitch, distance: s.distance,
    }),
  build(k) {
    k.select("mesh");
    k.segmented("method");
    k.slider("leaf");
    k.slider("depth");
    k.slider("cx");
    k.slider("cy");
    // The ray through the cursor, from the camera as it is now (the engine unprojects the point).
    const pick = k.latest(
      "camera.pick_ray",
      (r) => k.state.set({ ray: quantize(spec.fields.ray, [Array.from(r.origin), Array.from(r.direction)]) as number[][] }, { input: true }),
    );
    const cast = (s: State) => pick({ x: s.cx, y: s.cy, yaw: s.yaw, pitch: s.pitch, distance: s.distance, fovy: view.fovy, aspect: W / H });
    k.button("cast", cast);
    const stats = k.text("cj-bvh3d-stats");
    const counts = k.text("cj-bvh3d-stats");

    const scene = orbitScene(k, { canvas: view.canvas, orbit: view.orbit, hint: k.t("orbit") });
    if (!scene) return { draw() {} };
    k.frame.body.append(scene.element);
    // A click or tap (not a drag) casts through the point clicked; Enter casts through the cursor.
    let down: [number, number] | null = null;
    scene.canvas.addEventListener("pointerdown", (ev) => { down = [ev.clientX, ev.clientY]; });
    scene.canvas.addEventListener("click", (ev) => {
      if (!down || Math.hypot(ev.clientX - down[0], ev.clientY - down[1]) > view.clickSlop) return;
      const box = scene.canvas.getBoundingClientRect();
      const cx = q("cx", ((ev.clientX - box.left) / box.width) * 2 - 1);
      const cy = q("cy", 1 - ((ev.clientY - box.top) / box.height) * 2);
      k.state.set({ cx, cy }, { input: true });
      cast({ ...k.state.value, cx, cy });
    });
    scene.canvas.addEventListener("keydown", (ev) => {
      if (ev.key !== "Enter") return;
      ev.preventDefault();
      cast(k.state.value);
    });
    const gl = view.gl;

    return {
      draw(res, s) {
        scene.limit(res.view.max_pitch);
        const mesh = (indices: ArrayLike<number>, albedo: number[]) => ({ positions: res.positions, normals: res.normals, uvs: res.uvs, indices, lit: true, texture: false, albedo, checker: [albedo, albedo] });
        // empty layers (no triangle tested, no visited box at this depth, a miss) are left out
        const meshes: Scene["meshes"] = [mesh(res.indices_rest, gl.mesh), mesh(res.indices_tested, gl.tested), mesh(res.indices_hit, gl.hit)].filter((m) => m.indices.length > 0);
        const lines: Scene["lines"] = [
          { positions: res.box_lines, color: gl.boxes },
          { positions: res.visited_lines, color: gl.visited },
          { positions: res.ray_line, color: gl.ray },
        ].filter((l) => l.positions.length > 0);
        const points = res.hit ? [{ positions: res.hit_points, color: gl.hitPoint, size: gl.hitPointSize }] : [];
        const labels = res.view.labels.map((l) => ({ ...l, className: "cj-bvh3d-cursor" }));
        scene.draw({ width: W, height: H, clear: gl.clear, view_proj: res.view.view_proj_gl, light: res.view.light, meshes, lines,
          points, labels });
        stats.textContent = k.t("stats", { f: res.triangle_count, n: res.n_nodes, dmax: res.depth_max, d: s.depth, s: res.shown_count, vs: res.visited_shown });
        counts.textContent = k.t("counts", { v: res.nodes_visited, b: res.bounds_tests, p: res.primitive_tests, f: res.brute_force_tests, hit: hitText(res) });
      },
      summary(res, s) {
        const indices = (a: ArrayLike<number | boolean>) => Array.from(a).flatMap((v, i) => (v ? [i] : []));
        return {
          text: k.t("summary", { mesh: k.t(`mesh.${s.mesh}`), method: k.t(`method.${s.method}`), leaf: s.leaf, n: res.n_nodes, v: res.nodes_visited, b: res.bounds_tests, p: res.primitive_tests, f: res.brute_force_tests, hit: hitText(res) }),
          values: {
            mesh: s.mesh, method: s.method, leaf: s.leaf, depth: s.depth, origin: s.ray[0], direction: s.ray[1], cursor: [s.cx, s.cy],
            triangle_count: res.triangle_count, n_nodes: res.n_nodes, n_leaves: res.n_leaves, depth_max: res.depth_max, shown_count: res.shown_count,
            visited_shown: res.visited_shown, nodes_visited: res.nodes_visited, bounds_tests: res.bounds_tests, primitive_tests: res.primitive_tests,
            brute_force_tests: res.brute_force_tests, hit: res.hit, hit_index: res.hit_index, hit_t: res.hit_t, hit_point: Array.from(res.hit_point),
            visited: indices(res.visited), tested: indices(res.tested), sah_cost: res.sah_cost,
          },
        };
      },
    };

    function hitText(res: Answer) {
      const p = res.hit_point;
      return res.hit ? k.t("hit", { i: res.hit_index, t: f3(res.hit_t), x: f3(p[0]), y: f3(p[1]), z: f3(p[2]) }) : k.t("miss");
    }
  },
});
