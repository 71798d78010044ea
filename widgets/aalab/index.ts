// The anti-aliasing lab: a scene and a mode, the frame the engine renders
// (casteljau.raster.aalab.frame, uint8 RGBA on a canvas), a loupe over it (aalab.loupe: the
// mode's pixels with their samples beside the ground truth's pixels) and the mode's card. A second
// mode may be compared across a split: its own engine frame on a second canvas over the first,
// clipped at the column aalab.split names (a slider, the keyboard or the draggable divider move it);
// the loupe then shows both modes' pixels beside the truth's. Frames play (kit play/pause, paused
// while the figure is off screen) and step; a temporal mode's frame n is asked after frames 0..n-1
// of the same sequence, each call one frame's work (the engine keeps the sequence's history). Error
// and flicker over the frames (aalab.motion) are drawn on two kit plots with a marker at the frame.
// This file only describes the figure: every number and colour comes from the engine.
import { reducedMotion } from "../kit/controls";
import { el, svgEl } from "../kit/dom";
import { imageCanvas } from "../kit/image";
import { loadSpec, type NumberField } from "../kit/spec";
import { defineWidget } from "../kit/widget";
import { call, type Result } from "../runtime/engine";
import specJson from "./spec.json";
import strings from "./strings.json";

const spec = loadSpec(specJson);
const N = specJson.view.loupe;
type State = { scene: string; mode: string; size: string; frame: number; x: number; y: number; compare: string; split: number };
type Frame = Result<"aalab.frame">;
type Loupe = Result<"aalab.loupe">;
type Split = Result<"aalab.split">;
type Motion = Result<"aalab.motion">;
/** `other`: the compared mode's frame (right of the split) and loupe, null without a comparison;
 * `motion`: error and flicker over the frames of each mode shown (one or two). */
type Answer = { frame: Frame; loupe: Loupe; split: Split; other: Frame | null; otherLoupe: Loupe | null; motion: Motion[] };
const temporal = new Set<string>(specJson.view.temporal);
const lastFrame = (spec.fields.frame as NumberField).range[1];

const frameArgs = (s: State) => ({ scene: s.scene, mode: s.mode, size: Number(s.size), frame: s.frame }) as const;
/** One engine call's last answer, reused while its arguments stay (a loupe move asks only for the
 * loupe, a split move only for the split, neither renders a frame again). */
function memo<T>(name: string): (args: object) => Promise<T> {
  let last: { key: string; answer: Promise<T> } | null = null;
  return (args) => {
    const key = JSON.stringify(args);
    if (last?.key !== key) {
      const mine = { key, answer: call(name as never, args as never) as Promise<T> };
      last = mine;
      mine.answer.catch(() => last === mine && (last = null));
    }
    return last.answer;
  };
}
/** A temporal mode's frames asked so far in one sequence (scene, mode, size): frame n is asked only
 * after frames 0..n-1, so each call is one frame's work for the engine, which keeps the sequence's
 * history; going back to a frame asked before asks nothing. A refusal forgets the sequence (the
 * engine may have restarted and lost its history: the next ask walks from frame 0 again). */
function sequence(): (args: ReturnType<typeof frameArgs>) => Promise<Frame> {
  let key = "";
  let asked = new Map<number, Promise<Frame>>();
  return async (a) => {
    const k = JSON.stringify([a.scene, a.mode, a.size]);
    if (k !== key) [key, asked] = [k, new Map()];
    const mine = asked;
    for (let n = 0; n <= a.frame; n++) {
      let p = mine.get(n);
      if (!p) {
        p = call("aalab.frame" as never, { ...a, frame: n } as never) as Promise<Frame>;
        mine.set(n, p);
        p.catch(() => asked === mine && (asked = new Map()));
      }
      if (n === a.frame) return p;
      await p;
    }
    throw new Error("frame: out of range");
  };
}
const walkA = sequence();
const walkB = sequence();
const frameA = memo<Frame>("aalab.frame");
const frameB = memo<Frame>("aalab.frame");
const frameOf = (a: ReturnType<typeof frameArgs>) => (temporal.has(a.mode) ? walkA(a) : frameA(a));
const otherOf = (a: ReturnType<typeof frameArgs>) => (temporal.has(a.mode) ? walkB(a) : frameB(a));
const loupeOf = memo<Loupe>("aalab.loupe");
const otherLoupeOf = memo<Loupe>("aalab.loupe");
const splitOf = memo<Split>("aalab.split");
const motionOf = memo<Motion>("aalab.motion");
const otherMotionOf = memo<Motion>("aalab.motion");
const rgb = (a: ArrayLike<number>, i: number) => `rgb(${a[i]},${a[i + 1]},${a[i + 2]})`;

/** An n x n loupe as SVG: one square per pixel in the engine's colours, optionally its samples. */
function drawLoupe(g: SVGGElement, pixels: ArrayLike<number>, samples?: { xy: ArrayLike<number>; rgba: ArrayLike<number>; covered: ArrayLike<number> }) {
  g.replaceChildren();
  for (let i = 0; i < N * N; i++) g.append(svgEl("rect", { x: i % N, y: Math.floor(i / N), width: 1, height: 1, fill: rgb(pixels, 4 * i) }));
  if (!samples) return;
  const count = samples.covered.length;
  for (let q = 0; q < count; q++) {
    const on = samples.covered[q] !== 0;
    g.append(svgEl("circle", { class: on ? "cj-aa-covered" : "cj-aa-uncovered", cx: samples.xy[2 * q], cy: samples.xy[2 * q + 1], r: 0.09, style: on ? `fill:${rgb(samples.rgba, 4 * q)}` : "" }));
  }
}

export default defineWidget<State, Answer>({
  spec,
  strings,
  compute: async (s) => {
    const a = frameArgs(s);
    const b = s.compare === "off" ? null : { ...a, mode: s.compare };
    // The frames first: a loupe asked before its temporal frame would ask the engine for the sequence.
    const [frame, other] = await Promise.all([frameOf(a), b && otherOf(b)]);
    const lp = { x: s.x, y: s.y, n: N };
    const motionArgs = (mode: string) => ({ scene: s.scene, mode, size: specJson.view.motion });
    const [loupe, otherLoupe, split, motion, otherMotion] = await Promise.all([
      loupeOf({ ...a, ...lp }),
      b && otherLoupeOf({ ...b, ...lp }),
      splitOf({ size: a.size, split: s.split }), // asked even without a comparison: the engine judges the split
      motionOf(motionArgs(s.mode)),
      b && otherMotionOf(motionArgs(b.mode)),
    ]);
    return { frame, loupe, split, other, otherLoupe, motion: otherMotion ? [motion, otherMotion] : [motion] };
  },
  build(k) {
    k.select("scene");
    // Picking a temporal mode plays its frames (never under prefers-reduced-motion: the kit's rule).
    k.select("mode", (mode) => {
      k.state.set({ mode }, { input: true });
      if (temporal.has(mode) && !reducedMotion()) player.set(true);
    });
    k.segmented("size");
    // Playing steps one frame once the last one is drawn and at least view.period seconds have passed.
    let waited = 0;
    const player = k.play((s, dt) => {
      waited += dt;
      if (waited < specJson.view.period || k.frame.root.hasAttribute("aria-busy")) return {};
      waited = 0;
      return { frame: s.frame >= lastFrame ? 0 : s.frame + 1 };
    }, { offscreen: "pause" });
    k.button("prevFrame", (s) => k.state.set({ frame: s.frame - 1 }, { input: true }), (s) => s.frame > 0);
    k.button("nextFrame", (s) => k.state.set({ frame: s.frame + 1 }, { input: true }), (s) => s.frame < lastFrame);
    k.number("frame");
    k.number("x");
    k.number("y");
    k.select("compare");
    k.slider("split", (v) => `${v} %`);
    const view = imageCanvas({ className: "cj-aa-frame", label: k.t("frameLabel", { mode: k.t(`mode.${k.state.value.mode}`) }) });
    view.canvas.tabIndex = 0;
    const right = imageCanvas({ className: "cj-aa-frame-b", label: "" });
    const marker = el("div", { class: "cj-aa-marker", "aria-hidden": "true" });
    const split = spec.fields.split as NumberField;
    const divider = el("div", { class: "cj-aa-divider", role: "slider", tabindex: "0", "aria-valuemin": String(split.range[0]), "aria-valuemax": String(split.range[1]) });
    const stage = el("div", { class: "cj-aa-stage" });
    stage.append(view.canvas, right.canvas, marker, divider);
    const sides = el("p", { class: "cj-aa-sides" });
    const lens = (title: string) => {
      const svg = svgEl("svg", { class: "cj-aa-loupe", viewBox: `0 0 ${N} ${N}`, role: "img", "aria-label": title });
      const g = svgEl("g");
      svg.append(g);
      const fig = el("figure", { class: "cj-aa-lens" });
      fig.append(svg, el("figcaption", {}, title));
      return { fig, g, svg };
    };
    const mine = lens(k.t("loupeMode"));
    const theirs = lens(k.t("loupeMode"));
    const truth = lens(k.t("loupeTruth"));
    mine.fig.classList.add("cj-aa-lens-a");
    theirs.fig.classList.add("cj-aa-lens-b");
    truth.fig.classList.add("cj-aa-lens-truth");
    const loupeTitle = el("p", { class: "cj-aa-loupe-title" });
    const lenses = el("div", { class: "cj-aa-lenses" });
    lenses.append(mine.fig, theirs.fig, truth.fig);
    // Error and flicker over the frames: one series per mode shown, the marker at the current frame.
    const plotOf = (what: "rmse" | "flicker") => k.plot({
      label: k.t(`plot.${what}`), xLabel: k.t("plot.frame"), yLabel: k.t(`plot.${what}.y`),
      xRange: [0, lastFrame], yRange: [0, 1], height: 150, decimals: 4, fitTicks: true,
      name: (i) => k.t(i === 0 ? "plot.a" : "plot.b"),
      colour: (i) => `--cj-series-${i}`,
    });
    const rmsePlot = plotOf("rmse");
    const flickerPlot = plotOf("flicker");
    const plots = el("div", { class: "cj-aa-motion" });
    const motionNote = el("p", { class: "cj-hint" });
    plots.append(rmsePlot.el, flickerPlot.el, motionNote);
    const side = el("div", { class: "cj-aa-side" });
    side.append(sides, loupeTitle, lenses, el("p", { class: "cj-hint" }, k.t("legend")));
    const card = el("div", { class: "cj-aa-card" });
    const layout = el("div", { class: "cj-aa-layout" });
    layout.append(stage, side);
    k.frame.body.append(layout, plots, card);

    // Pointer and keyboard move the loupe; the engine says whether the position is valid.
    const x = spec.fields.x as NumberField;
    const toField = (v: number) => Math.max(x.range[0], Math.min(x.range[1], Math.round(v)));
    const aim = (ev: PointerEvent) => {
      const box = view.canvas.getBoundingClientRect();
      const size = Number(k.state.value.size);
      k.state.set({ x: toField(((ev.clientX - box.left) / box.width) * size - N / 2), y: toField(((ev.clientY - box.top) / box.height) * size - N / 2) }, { input: true });
    };
    view.canvas.addEventListener("pointermove", (ev) => ev.pointerType === "mouse" && aim(ev));
    view.canvas.addEventListener("pointerdown", aim);
    view.canvas.addEventListener("keydown", (ev) => {
      const step = (ev.shiftKey ? x.bigStep : x.step) ?? 1;
      const moves: Record<string, [number, number]> = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, -step], ArrowDown: [0, step] };
      const d = moves[ev.key];
      if (!d) return;
      ev.preventDefault();
      const s = k.state.value;
      k.state.set({ x: toField(s.x + d[0]), y: toField(s.y + d[1]) }, { input: true });
    });

    // The divider: a drag puts the split under the pointer, arrows step it (Shift: big steps), Home/End.
    const toSplit = (v: number) => Math.max(split.range[0], Math.min(split.range[1], Math.round(v)));
    const drag = (ev: PointerEvent) => {
      const box = stage.getBoundingClientRect();
      k.state.set({ split: toSplit((100 * (ev.clientX - box.left)) / box.width) }, { input: true });
    };
    divider.addEventListener("pointerdown", (ev) => {
      ev.preventDefault();
      divider.setPointerCapture(ev.pointerId);
      divider.focus();
      drag(ev);
      const up = () => {
        divider.removeEventListener("pointermove", drag);
        divider.removeEventListener("pointerup", up);
        divider.removeEventListener("pointercancel", up);
      };
      divider.addEventListener("pointermove", drag);
      divider.addEventListener("pointerup", up);
      divider.addEventListener("pointercancel", up);
    });
    divider.addEventListener("keydown", (ev) => {
      const step = (ev.shiftKey ? split.bigStep : split.step) ?? 1;
      const now = k.state.value.split;
      const to: Record<string, number> = { ArrowLeft: now - step, ArrowDown: now - step, ArrowRight: now + step, ArrowUp: now + step, Home: split.range[0], End: split.range[1] };
      if (!(ev.key in to)) return;
      ev.preventDefault();
      k.state.set({ split: toSplit(to[ev.key]) }, { input: true });
    });

    const line = (text: string) => el("p", {}, text);
    const costLines = (f: Frame) => [
      line(k.t("card.samples", { s: f.samples, c: f.color_samples })),
      line(k.t("card.bytes", { b: f.bytes_per_pixel, cost: f.cost.map(([item, n, b]) => k.t(`cost.${item}`, { n, b })).join(" + ") })),
      line(k.t("card.shading", { inv: f.shading_invocations.toFixed(3) })),
    ];
    return {
      preview(s) {
        const size = Number(s.size);
        stage.style.setProperty("--cj-n", `${size}px`); // the stage magnifies the frame by a whole number (aalab.css)
        Object.assign(marker.style, { left: `${(100 * s.x) / size}%`, top: `${(100 * s.y) / size}%`, width: `${(100 * N) / size}%`, height: `${(100 * N) / size}%` });
      },
      draw(res, s) {
        const size = Number(s.size);
        view.put(res.frame.rgba as Uint8Array, size, size);
        view.canvas.setAttribute("aria-label", k.t("frameLabel", { mode: k.t(`mode.${s.mode}`) }));
        // The comparison: the other mode's whole frame over this one, shown right of the engine's column.
        stage.dataset.compare = res.other ? s.compare : "off";
        const a = k.t(`mode.${s.mode}`);
        if (res.other) {
          const b = k.t(`mode.${s.compare}`);
          right.put(res.other.rgba as Uint8Array, size, size);
          right.canvas.setAttribute("aria-label", k.t("frameLabel", { mode: b }));
          right.canvas.style.clipPath = `inset(0 0 0 ${res.split.percent}%)`;
          divider.style.left = `${res.split.percent}%`;
          divider.setAttribute("aria-valuenow", String(s.split));
          divider.setAttribute("aria-valuetext", `${s.split} %`);
          divider.setAttribute("aria-label", k.t("divider", { a, b, split: s.split }));
          sides.textContent = k.t("sides", { a, b, column: res.split.column, last: size - 1 });
        } else sides.textContent = "";
        loupeTitle.textContent = k.t("loupeLabel", { n: N, x: s.x, y: s.y });
        const caption = (fig: HTMLElement, svg: SVGSVGElement, text: string) => {
          fig.querySelector("figcaption")!.textContent = text;
          svg.setAttribute("aria-label", text);
        };
        const ol = res.otherLoupe;
        caption(mine.fig, mine.svg, ol ? k.t("loupeSide", { mode: a }) : k.t("loupeMode"));
        drawLoupe(mine.g, res.loupe.rgba, { xy: res.loupe.sample_xy, rgba: res.loupe.sample_rgba, covered: res.loupe.covered });
        lenses.dataset.lenses = ol ? "3" : "2";
        if (ol) {
          caption(theirs.fig, theirs.svg, k.t("loupeSide", { mode: k.t(`mode.${s.compare}`) }));
          drawLoupe(theirs.g, ol.rgba, { xy: ol.sample_xy, rgba: ol.sample_rgba, covered: ol.covered });
        }
        drawLoupe(truth.g, res.loupe.truth);
        // Error and flicker over the frames, from the engine; the y ranges are the engine's maxima.
        const m = res.motion;
        rmsePlot.setYRange([0, Math.max(...m.map((v) => v.rmse_top))]);
        flickerPlot.setYRange([0, Math.max(...m.map((v) => v.flicker_top))]);
        rmsePlot.setData(m[0].frames, m.map((v) => v.rmse));
        flickerPlot.setData(m[0].flicker_frames, m.map((v) => v.flicker));
        rmsePlot.setMarker(s.frame, m.map((v) => v.rmse[s.frame]));
        flickerPlot.setMarker(s.frame, s.frame > 0 ? m.map((v) => v.flicker[s.frame - 1]) : []); // frame 0 has no change
        motionNote.textContent = k.t(m[0].moves ? "motion.moves" : "motion.still", { n: specJson.view.motion });
        // The engine names the card and itemises the bytes; the words are this figure's strings.
        const f = res.frame;
        const words = (part: string) => k.t(`card.${f.card}.${part}`);
        card.dataset.card = f.card;
        card.replaceChildren(
          el("h4", {}, res.other ? `${k.t("card.left")}: ${a}` : a),
          ...costLines(f),
          el("h5", {}, k.t("card.notes")),
          line(words("notes")),
          el("h5", {}, k.t("card.verdict")),
          line(words("verdict")),
          ...(words("sources") ? [el("h5", {}, k.t("card.sources")), line(words("sources"))] : []),
          ...(res.other ? [el("h4", { class: "cj-aa-card-right" }, k.t("card.right", { mode: k.t(`mode.${s.compare}`) })), ...costLines(res.other)] : []),
        );
      },
      summary(res, s) {
        const f = res.frame;
        const values = {
          scene: s.scene, mode: s.mode, size: Number(s.size), frame: s.frame, digest: f.digest, samples: f.samples,
          shading_invocations: f.shading_invocations, bytes_per_pixel: f.bytes_per_pixel,
          loupe: { x: s.x, y: s.y, covered: res.loupe.covered_count, samples: res.loupe.sample_count },
          loupeB: res.otherLoupe ? { covered: res.otherLoupe.covered_count, samples: res.otherLoupe.sample_count } : null,
          motion: res.motion.map((v) => ({ rmse: Array.from(v.rmse), flicker: Array.from(v.flicker) })),
          compare: res.other
            ? { mode: s.compare, split: s.split, column: res.split.column, digest: res.other.digest, samples: res.other.samples, shading_invocations: res.other.shading_invocations, bytes_per_pixel: res.other.bytes_per_pixel }
            : null,
        };
        const o = res.other;
        const text = k.t("summary", {
          scene: k.t(`scene.${s.scene}`), mode: k.t(`mode.${s.mode}`), size: s.size, frame: s.frame, s: f.samples,
          inv: f.shading_invocations.toFixed(3), b: f.bytes_per_pixel, x: s.x, y: s.y, cov: res.loupe.covered_count, all: res.loupe.sample_count,
        }) + (o ? k.t("summaryCompare", { b: k.t(`mode.${s.compare}`), column: res.split.column, split: s.split, s: o.samples, inv: o.shading_invocations.toFixed(3), bb: o.bytes_per_pixel }) : "");
        return { text, values };
      },
    };
  },
});
