// The 2D BVH figure: boxes the reader drags, their BVH (median or SAH, bvh.explorer) drawn as
// nested boxes down to a chosen depth and as a tree diagram, and a ray whose traversal (the
// nodes visited, the boxes tested exactly, the hit) comes from the engine's query kernel.
import { el, svgEl } from "../kit/dom";
import { loadSpec, type PointsField } from "../kit/spec";
import { defineWidget } from "../kit/widget";
import { call, type NDArray } from "../runtime/engine";
import specJson from "./spec.json";
import strings from "./strings.json";

const spec = loadSpec(specJson);
const view = specJson.view;
const centres = spec.fields.centres as PointsField;
const rayField = spec.fields.ray as PointsField;

type State = { centres: number[][]; ray: number[][]; method: string; leaf: number; depth: number };
interface Answer {
  lo: NDArray; hi: NDArray; node_lo: NDArray; node_hi: NDArray; node_depth: NDArray; node_leaf: NDArray;
  node_x: NDArray; node_y: NDArray; edges: NDArray; shown: NDArray; visited: NDArray; tested: NDArray;
  hit: boolean; hit_index: number; hit_t: number; ray_end: NDArray; depth_max: number; n_nodes: number; n_leaves: number;
  nodes_visited: number; bounds_tests: number; primitive_tests: number; brute_force_tests: number;
  sah_cost: number; sah_cost_sah: number; sah_cost_median: number;
}

const f2 = (v: number) => v.toFixed(2);
const f3 = (v: number) => v.toFixed(3);
/** An SVG rectangle from an engine box (lo, hi rows of a (k, 2) pair of arrays). */
const rect = (lo: NDArray, hi: NDArray, i: number, cls: string) =>
  svgEl("rect", { class: cls, x: lo[2 * i], y: lo[2 * i + 1], width: hi[2 * i] - lo[2 * i], height: hi[2 * i + 1] - lo[2 * i + 1] });

export default defineWidget<State, Answer>({
  spec,
  strings,
  compute: (s) =>
    call("bvh.explorer", { centres: s.centres, half: view.half, ray: s.ray, method: s.method as "sah" | "median", leaf_size: s.leaf, depth: s.depth, reach: view.reach }) as Promise<unknown> as Promise<Answer>,
  build(k) {
    const set = k.state.set;
    k.segmented("method");
    k.slider("leaf");
    k.slider("depth");
    for (const p of ["clusters", "row", "corner"] as const) k.button(p, () => set({ centres: view.presets[p] }));
    // A random scene of the current size from the engine; each press takes the next seed.
    let seed = 0;
    k.button("random", (s) =>
      void k.ask("bvh.scatter", { n: s.centres.length, seed: ++seed }).then((p) => set({ centres: Array.from({ length: p.length / 2 }, (_, i) => [p[2 * i], p[2 * i + 1]]) })),
    );
    k.button("add", (s) => set({ centres: [...s.centres, view.pool[s.centres.length % view.pool.length]] }), (s) => s.centres.length < centres.count[1]);
    k.button("remove", (s) => set({ centres: s.centres.slice(0, -1) }), (s) => s.centres.length > centres.count[0]);

    const scene = k.svg2d({ viewBox: view.viewBox as [number, number, number, number], className: "cj-bvh2d", label: k.t("scene") });
    const nodes = scene.layer("cj-nodes");
    const prims = scene.layer("cj-prims");
    const aim = scene.line(scene.plot, "cj-aim");
    const ray = scene.line(scene.plot, "cj-ray");
    const hit = scene.dot(scene.plot, "cj-hit-dot", view.hitRadius);
    const boxHandles = scene.handles({
      field: centres, radius: view.handleRadius, labelOffset: view.labelOffset, name: (i) => String(i),
      label: (i, [x, y]) => k.t("box", { i, x: f2(x), y: f2(y) }),
      onMove: (i, p) => set({ centres: k.state.value.centres.map((q, j) => (j === i ? p : q)) }, { input: true }),
    });
    const rayHandles = scene.handles({
      field: rayField, radius: view.rayHandleRadius, labelOffset: view.labelOffset, name: (i) => k.t(i === 0 ? "originName" : "throughName"),
      label: (i, [x, y]) => k.t(i === 0 ? "origin" : "through", { x: f2(x), y: f2(y) }),
      onMove: (i, p) => set({ ray: k.state.value.ray.map((q, j) => (j === i ? p : q)) }, { input: true }),
    });
    const tree = k.svg2d({ viewBox: view.treeBox as [number, number, number, number], className: "cj-bvh2d-tree", label: k.t("tree") });
    const counts = el("p", { class: "cj-bvh2d-counts", "aria-hidden": "true" });
    const costs = el("p", { class: "cj-bvh2d-counts", "aria-hidden": "true" });
    k.frame.body.append(counts, costs);

    return {
      preview(s) {
        boxHandles.update(s.centres);
        rayHandles.update(s.ray);
      },
      draw(res, s) {
        const n = s.centres.length;
        const level = (i: number) => `cj-d-${res.node_depth[i] % view.depthClasses}`;
        nodes.replaceChildren();
        for (let i = 0; i < res.n_nodes; i++)
          if (res.shown[i]) nodes.append(rect(res.node_lo, res.node_hi, i, `cj-node ${level(i)}${res.visited[i] ? " cj-visited" : ""}`));
        prims.replaceChildren();
        for (let i = 0; i < n; i++) prims.append(rect(res.lo, res.hi, i, `cj-prim${res.tested[i] ? " cj-tested" : ""}${i === res.hit_index ? " cj-hit" : ""}`));
        aim.setAttribute("points", `${s.ray[0][0]},${s.ray[0][1]} ${s.ray[1][0]},${s.ray[1][1]}`);
        ray.setAttribute("points", `${s.ray[0][0]},${s.ray[0][1]} ${res.ray_end[0]},${res.ray_end[1]}`);
        hit.setAttribute("cx", String(res.ray_end[0]));
        hit.setAttribute("cy", String(res.ray_end[1]));
        hit.style.display = res.hit ? "" : "none";
        // The diagram: y down from the root (the plot group has y up, so rows go negative).
        tree.plot.replaceChildren();
        const xy = (i: number) => [res.node_x[i], -res.node_y[i] * view.treeHeight];
        for (let e = 0; e < res.edges.length; e += 2) {
          const [a, b] = [res.edges[e], res.edges[e + 1]];
          const [[x1, y1], [x2, y2]] = [xy(a), xy(b)];
          tree.plot.append(svgEl("line", { class: `cj-edge${res.visited[b] ? " cj-visited" : ""}${res.shown[b] ? "" : " cj-faded"}`, x1, y1, x2, y2 }));
        }
        for (let i = 0; i < res.n_nodes; i++) {
          const [cx, cy] = xy(i);
          const cls = `cj-tnode ${level(i)}${res.node_leaf[i] ? " cj-leaf" : ""}${res.visited[i] ? " cj-visited" : ""}${res.shown[i] ? "" : " cj-faded"}`;
          tree.plot.append(svgEl("circle", { class: cls, cx, cy, r: view.nodeRadius }));
        }
        counts.textContent = k.t("counts", { nodes: res.nodes_visited, bounds: res.bounds_tests, prims: res.primitive_tests, brute: res.brute_force_tests });
        costs.textContent = k.t("costs", { cost: f2(res.sah_cost), sah: f2(res.sah_cost_sah), median: f2(res.sah_cost_median) });
      },
      summary(res, s) {
        const hitText = res.hit ? k.t("hit", { i: res.hit_index, t: f3(res.hit_t) }) : k.t("miss");
        return {
          text: k.t("summary", {
            method: k.t(`method.${s.method}`), n: s.centres.length, nodes: res.n_nodes, leaves: res.n_leaves, depth: res.depth_max, hit: hitText,
            visited: res.nodes_visited, bounds: res.bounds_tests, prims: res.primitive_tests, brute: res.brute_force_tests, cost: f3(res.sah_cost),
          }),
          values: {
            n: s.centres.length, method: s.method, leaf: s.leaf, depth: s.depth, n_nodes: res.n_nodes, n_leaves: res.n_leaves, depth_max: res.depth_max,
            shown: Array.from(res.shown).flatMap((v, i) => (v ? [i] : [])), visited: Array.from(res.visited).flatMap((v, i) => (v ? [i] : [])),
            tested: Array.from(res.tested).flatMap((v, i) => (v ? [i] : [])), hit: res.hit, hit_index: res.hit_index, hit_t: res.hit_t,
            nodes_visited: res.nodes_visited, bounds_tests: res.bounds_tests, primitive_tests: res.primitive_tests, brute_force_tests: res.brute_force_tests,
            sah_cost: res.sah_cost, sah_cost_sah: res.sah_cost_sah, sah_cost_median: res.sah_cost_median,
          },
        };
      },
    };
  },
});
