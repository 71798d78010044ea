// "BVH or octree?" measured live: the engine's dynamic-scene measurement (casteljau.spatial.dynamic)
// for the four structures, run in the engine worker one structure per call so the page stays
// responsive, shows progress and can stop between steps; a newer run (or a changed setting)
// supersedes an older one. The table gives the engine's counts and the measured times beside
// CPython's (widgets/dynbench/cpython.json, written by npm run bench); the engine computes the
// ratios and the bar lengths (dynamic.compare). No arithmetic here.
import { el, svgEl } from "../kit/dom";

/** An element with children (the kit's el takes text only). */
const box = <K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Record<string, string>, ...kids: Node[]) => {
  const e = el(tag, attrs);
  e.append(...kids);
  return e;
};
/** An SVG text element. */
const svgText = (attrs: Record<string, string | number>, text: string) => {
  const e = svgEl("text", attrs);
  e.textContent = text;
  return e;
};
import { loadSpec } from "../kit/spec";
import { defineWidget } from "../kit/widget";
import { call, type NDArray } from "../runtime/engine";
import cpython from "./cpython.json";
import specJson from "./spec.json";
import strings from "./strings.json";

const spec = loadSpec(specJson);
const view = specJson.view;
const STRUCTURES = view.structures;
const BARS = view.bars as ("update_ms" | "rebuild_ms")[];

type State = { size: string; frames: number; seed: number };
interface Plan { n: number; frames: number; seed: number; rays: number; structures: string[]; mean_half: number; mean_speed: number; leaving: number }
interface Row {
  structure: string; n: number; frames: number; seed: number; rays: number;
  update_ms: number; rebuild_ms: number; ray_ms: number; cull_ms: number;
  search_visits: number; depth_changes: number; splits_merges: number; relocated: number; node_changes: number;
  sah_cost: number; n_nodes: number; ray_work: number; work_per_ray: number; ray_hits: number; cull_tests: number; visible: number;
}
interface Comparison { ratio: NDArray; bars: NDArray }
interface Answer { plan: Plan; cmp: Comparison }
type Status = "idle" | "running" | "done" | "stopped";

const runs = cpython.runs as unknown as Record<string, Row[]>;
/** The CPython rows for a size, in STRUCTURES order, and their times as the (4, 2) array compare() takes. */
const reference = (size: string) => STRUCTURES.map((s) => runs[size].find((r) => r.structure === s)!);
const times = (rows: (Row | null)[]) => rows.map((r) => BARS.map((b) => (r ? r[b] : 0)));
const fix = (v: number, d: number) => v.toFixed(d);

export default defineWidget<State, Answer>({
  spec,
  strings,
  compute: async (s) => {
    const plan = (await call("dynamic.plan", { n: Number(s.size), frames: s.frames, seed: s.seed, rays: view.rays })) as unknown as Plan;
    const cmp = (await call("dynamic.compare", { live: times(STRUCTURES.map(() => null)), reference: times(reference(s.size)) })) as unknown as Comparison;
    return { plan, cmp };
  },
  build(k) {
    const t = k.t;
    const frame = k.frame;
    k.segmented("size");
    k.slider("frames");
    k.number("seed");
    // The run: one measure call per structure; `generation` makes a newer run (or a new state) win.
    let generation = 0;
    let status: Status = "idle";
    let rows: (Row | null)[] = STRUCTURES.map(() => null);
    let cmp: Comparison | null = null;
    let plan: Plan | null = null;
    let done = 0;
    const runButton = k.button("run", (s) => void run(s));
    const stopButton = k.button("stop", () => stop());
    stopButton.enable(false);

    const planLine = el("p", { class: "cj-dynbench-plan" });
    const progress = el("progress", { class: "cj-dynbench-progress", max: String(STRUCTURES.length), value: "0", "aria-hidden": "true" });
    const statusLine = el("p", { class: "cj-dynbench-status", role: "status" });
    const wrap = el("div", { class: "cj-dynbench-table-wrap" });
    const table = el("table", { class: "cj-dynbench-table", "aria-label": t("table") });
    wrap.append(table);
    const refLine = el("p", { class: "cj-dynbench-ref" });
    frame.body.append(planLine, box("div", { class: "cj-dynbench-progressline" }, progress, statusLine), wrap);
    const plot = k.svg2d({ viewBox: view.viewBox as [number, number, number, number], className: "cj-dynbench-bars", label: t("bars") });
    frame.body.append(refLine);

    const cols = ["structure", "update", "rebuild", "work", "cull", "depth", "splits", "sah"];
    // The table and the bars are made once; a step only rewrites texts and widths (a run's updates
    // then cost the page no new elements to style and lay out).
    const NUM_COLS = cols.length - 1;
    const cells: { live: HTMLElement[]; ref: HTMLElement[]; plain: HTMLElement[] }[] = [];
    const head = box("tr", {}, ...cols.map((c) => el("th", { scope: "col" }, t(`col.${c}`))));
    const body = STRUCTURES.map((s) => {
      const tr = box("tr", { "data-structure": s }, el("th", { scope: "row" }, t(`structure.${s}`)));
      const c = { live: [] as HTMLElement[], ref: [] as HTMLElement[], plain: [] as HTMLElement[] };
      for (let j = 0; j < NUM_COLS; j++) {
        const td = el("td", { class: "cj-num" });
        if (j < BARS.length) {
          const live = el("span", { class: "cj-live cj-time" });
          const ref = el("span", { class: "cj-ref cj-time" });
          td.append(live, ref);
          c.live.push(live);
          c.ref.push(ref);
        } else c.plain.push(td);
        tr.append(td);
      }
      cells.push(c);
      return tr;
    });
    table.append(box("thead", {}, head), box("tbody", {}, ...body));
    const setText = (e: Element, v: string) => {
      if (e.textContent !== v) e.textContent = v;
    };
    function drawTable(size: string) {
      const ref = reference(size);
      STRUCTURES.forEach((s, i) => {
        const r = rows[i];
        const c = cells[i];
        BARS.forEach((b, j) => {
          const ratio = r && cmp ? cmp.ratio[i * BARS.length + j] : null;
          setText(c.live[j], r ? fix(r[b], 2) : t("none"));
          setText(c.ref[j], t("cpython", { v: fix(ref[i][b], 2) }) + (ratio === null ? "" : ` ${t("ratio", { r: fix(ratio, 1) })}`));
        });
        const octree = s === "strict" || s === "loose";
        const plain = [
          r ? fix(r.work_per_ray, 1) : t("none"),
          r ? String(r.cull_tests) : t("none"),
          r && octree ? String(r.depth_changes) : t("none"),
          r && octree ? String(r.splits_merges) : t("none"),
          r && !octree ? fix(r.sah_cost, 1) : t("none"),
        ];
        plain.forEach((v, j) => setText(c.plain[j], v));
      });
    }
    const p = view.panel;
    const n = STRUCTURES.length;
    const rects: SVGRectElement[][] = [[], []]; // [live, reference][i * BARS.length + j]
    BARS.forEach((b, j) => {
      const x0 = p.x[j];
      const g = plot.overlay;
      g.append(svgText({ class: "cj-title", x: x0, y: p.top - 0.06 }, t(`bars.${b}`)));
      g.append(svgEl("line", { class: "cj-axis", x1: x0, x2: x0, y1: p.top - 0.02, y2: p.top + n * p.row }));
      STRUCTURES.forEach((s, i) => {
        const y = p.top + i * p.row;
        g.append(svgText({ class: "cj-row", x: x0 + 0.01, y: y + 0.045 }, t(`structure.${s}`)));
        ["cj-bar-live", "cj-bar-ref"].forEach((cls, m) => {
          const r = svgEl("rect", { class: `cj-bar ${cls}`, x: x0, y: y + 0.06 + m * p.bar, width: 0, height: p.bar });
          g.append(r);
          rects[m][i * BARS.length + j] = r;
        });
      });
    });
    function drawBars() {
      if (!cmp) return;
      for (let m = 0; m < 2; m++)
        for (let q = 0; q < n * BARS.length; q++) rects[m][q].setAttribute("width", String(cmp.bars[m * n * BARS.length + q] * p.width));
    }
    // The figure's own main-thread work in a run (an answer handled: table, bars, summary), as
    // user-timing measures "dynbench:work"; the browser test checks that no long task overlaps one.
    const work = (fn: () => void) => {
      const start = performance.now();
      fn();
      void frame.root.offsetHeight; // the layout it causes, here rather than in a later task
      performance.measure("dynbench:work", { start, end: performance.now() });
    };
    function report() {
      const s = k.state.value;
      const text = status === "running" ? t("running", { what: t(`structure.${STRUCTURES[done] ?? STRUCTURES[STRUCTURES.length - 1]}`), i: done + 1, total: STRUCTURES.length })
        : status === "stopped" ? t("stopped", { i: done, total: STRUCTURES.length }) : t(status);
      statusLine.textContent = text;
      progress.value = done;
      frame.root.dataset.run = status;
      frame.summarize(t("summary", { n: Number(s.size), frames: s.frames, seed: s.seed, status: text }), {
        n: Number(s.size), frames: s.frames, seed: s.seed, rays: view.rays, status, done, plan,
        rows: rows.filter((r): r is Row => r !== null),
        ratio: cmp && done ? Array.from(cmp.ratio) : null,
      });
    }
    function stop() {
      if (status !== "running") return;
      generation += 1;
      status = "stopped";
      runButton.enable(true);
      stopButton.enable(false);
      report();
    }
    async function run(s: State) {
      const mine = ++generation;
      rows = STRUCTURES.map(() => null);
      done = 0;
      status = "running";
      stopButton.enable(true);
      const ref = times(reference(s.size));
      work(() => (drawTable(s.size), report()));
      for (let i = 0; i < STRUCTURES.length; i++) {
        let row: Row;
        try {
          row = (await call("dynamic.measure", { structure: STRUCTURES[i] as "strict", n: Number(s.size), frames: s.frames, seed: s.seed, rays: view.rays })) as unknown as Row;
        } catch (err) {
          if (mine !== generation) return;
          frame.showError(String((err as Error).message ?? err));
          status = "stopped";
          stopButton.enable(false);
          report();
          return;
        }
        if (mine !== generation) return; // superseded or stopped while this step ran
        rows[i] = row;
        done = i + 1;
        cmp = (await call("dynamic.compare", { live: times(rows), reference: ref })) as unknown as Comparison;
        if (mine !== generation) return;
        work(() => {
          drawTable(s.size);
          drawBars();
          if (done < STRUCTURES.length) report();
        });
      }
      status = "done";
      work(() => (stopButton.enable(false), report()));
    }

    // A changed setting ends a run of the old one at once (before the engine has answered for it).
    let key = "";
    k.state.watch((s) => {
      const now = JSON.stringify([s.size, s.frames, s.seed]);
      if (now !== key && status === "running") {
        generation += 1;
        status = "idle";
        stopButton.enable(false);
      }
      key = now;
    });

    return {
      draw(res, s) {
        // A new state (size, frames, seed) ends a run of the old one and clears its rows.
        if (status === "running") generation += 1;
        plan = res.plan;
        rows = STRUCTURES.map(() => null);
        done = 0;
        status = "idle";
        cmp = res.cmp;
        stopButton.enable(false);
        runButton.enable(true);
        const p = res.plan;
        planLine.textContent = t("plan", { n: p.n, frames: p.frames, seed: p.seed, half: fix(p.mean_half, 4), speed: fix(p.mean_speed, 4), rays: p.rays });
        const m = cpython.machine;
        refLine.textContent = t("reference", { date: cpython.date, machine: `${m.processor}, ${m.cpus} CPU`, python: m.python, numpy: m.numpy, frames: cpython.frames, seed: cpython.seed })
          + (p.frames !== cpython.frames || p.seed !== cpython.seed ? " " + t("referenceDiffers", { frames: cpython.frames, seed: cpython.seed }) : "");
        drawTable(s.size);
        drawBars();
      },
      summary(res, s) {
        return {
          text: t("summary", { n: res.plan.n, frames: s.frames, seed: s.seed, status: t("idle") }),
          values: { n: res.plan.n, frames: s.frames, seed: s.seed, rays: view.rays, status: "idle", done: 0, plan: res.plan, rows: [], ratio: null },
        };
      },
    };
  },
});
