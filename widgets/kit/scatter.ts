// Scatter plots on uPlot (the same chunk as plot.ts): labelled points at engine-given (x, y), one of
// them highlighted, axes with ticks and labels (x linear or logarithmic), both palettes (CSS custom
// properties, re-read when the theme changes), a readout naming the point under the pointer, and
// a click on a point that reports its key. The axes' extents are uPlot's own nice ranges around the
// points; no mathematics of the figure here: it draws what it is given.
import type uPlot from "uplot";
import { el } from "./dom";
import { FONT, GAP, TICK, ySize } from "./plot";

let library: Promise<typeof uPlot> | null = null;
const load = () => (library ??= import("uplot").then((m) => m.default));

export interface ScatterPoint {
  key: string;
  x: number;
  y: number;
  /** What the readout says of the point (its name and values). */
  label: string;
}

export interface ScatterPlot {
  el: HTMLElement;
  /** New points, axis labels and x scale; `current` is the highlighted point's key. Exposed as data-points. */
  setPoints(points: ScatterPoint[], current: string, axes: { x: string; y: string; logX?: boolean }): void;
  dispose(): void;
}

export interface ScatterOptions {
  label: string;
  /** Canvas height in CSS pixels (axes included; the readout comes below). */
  height: number;
  /** CSS custom properties of the points' and the highlighted point's colours. */
  colour: string;
  current: string;
  /** A click (or tap) near a point: its key. */
  onPick?: (key: string) => void;
}

const css = (node: Element, name: string) => getComputedStyle(node).getPropertyValue(name).trim();
const PICK_PX = 12;

export function scatterPlot(o: ScatterOptions): ScatterPlot {
  const wrap = el("div", { class: "cj-plot cj-scatter", role: "figure", "aria-label": o.label });
  const box = el("div");
  const readout = el("p", { class: "cj-scatter-readout", "aria-hidden": "true" });
  wrap.append(box, readout);
  let U: typeof uPlot | null = null;
  let plot: uPlot | null = null;
  let points: ScatterPoint[] = [];
  let current = "";
  let axes = { x: "", y: "", logX: false };
  const width = () => Math.max(160, Math.floor(wrap.clientWidth || 460));
  const currentLabel = () => points.find((p) => p.key === current)?.label ?? "";

  function build() {
    if (!U) return;
    plot?.destroy();
    plot = null;
    if (!points.length) {
      wrap.dataset.drawn = "true"; // nothing to draw is drawn
      return;
    }
    const lib = U;
    const fg = css(wrap, "--md-default-fg-color--light") || "#666";
    const grid = css(wrap, "--md-default-fg-color--lightest") || "#ddd";
    const axis = (label: string, size: uPlot.Axis["size"]): uPlot.Axis => ({
      label, stroke: fg, font: FONT, labelFont: FONT, labelSize: 18, size,
      grid: { stroke: grid, width: 1 }, ticks: { stroke: grid, width: 1, size: TICK }, gap: GAP,
    });
    const xs = points.map((p) => p.x);
    const ys = points.map((p) => p.y);
    const [x0, x1] = [Math.min(...xs), Math.max(...xs)];
    const [y0, y1] = [Math.min(...ys), Math.max(...ys)];
    const xRange = axes.logX ? lib.rangeLog(x0 / 1.5, x1 * 1.5, 10, false) : lib.rangeNum(x0, x1, 0.1, true);
    const yRange = lib.rangeNum(y0, y1, 0.1, true);
    plot = new lib(
      {
        width: width(),
        height: o.height,
        series: [{}, { label: axes.y, stroke: "transparent", paths: () => null, points: { show: false } }],
        scales: { x: { time: false, distr: axes.logX ? 3 : 1, log: 10, range: () => xRange }, y: { range: () => yRange } },
        axes: [axis(axes.x, 40), axis(axes.y, ySize)],
        legend: { show: false },
        cursor: { points: { show: false }, drag: { x: false, y: false }, x: false, y: false },
        hooks: { draw: [drawPoints] },
      },
      [[x0, x1], [null, null]],
      box,
    );
    plot.over.addEventListener("pointermove", (ev) => {
      const p = nearest(ev);
      readout.textContent = p ? p.label : currentLabel();
    });
    plot.over.addEventListener("pointerleave", () => (readout.textContent = currentLabel()));
    plot.over.addEventListener("click", (ev) => {
      const p = nearest(ev);
      if (p && o.onPick) o.onPick(p.key);
    });
    plot.over.style.cursor = o.onPick ? "pointer" : "";
  }

  /** The point within PICK_PX CSS pixels of the pointer (hit testing on the drawn positions). */
  function nearest(ev: PointerEvent | MouseEvent): ScatterPoint | null {
    if (!plot) return null;
    const r = plot.over.getBoundingClientRect();
    const [mx, my] = [ev.clientX - r.left, ev.clientY - r.top];
    let best: ScatterPoint | null = null;
    let bestD = PICK_PX;
    for (const p of points) {
      const d = Math.hypot(plot.valToPos(p.x, "x") - mx, plot.valToPos(p.y, "y") - my);
      if (d <= bestD) [best, bestD] = [p, d];
    }
    return best;
  }

  function drawPoints(u: uPlot) {
    wrap.dataset.drawn = "true"; // painted at least once (tests wait for it)
    const ctx = u.ctx;
    const px = U!.pxRatio;
    ctx.save();
    const dot = (p: ScatterPoint, r: number, fill: string, ring: string) => {
      ctx.beginPath();
      ctx.arc(u.valToPos(p.x, "x", true), u.valToPos(p.y, "y", true), r * px, 0, 2 * Math.PI);
      ctx.fillStyle = fill;
      ctx.fill();
      ctx.lineWidth = 1.5 * px;
      ctx.strokeStyle = ring;
      ctx.stroke();
    };
    const bg = css(wrap, "--md-default-bg-color") || "#fff";
    for (const p of points) if (p.key !== current) dot(p, 4, css(wrap, o.colour), bg);
    for (const p of points) if (p.key === current) dot(p, 6.5, css(wrap, o.current), css(wrap, "--md-default-fg-color"));
    ctx.restore();
    // Where each point is drawn, in CSS pixels from the plotting area's corner (tests click there).
    wrap.dataset.positions = JSON.stringify(Object.fromEntries(points.map((p) => [p.key, [u.valToPos(p.x, "x"), u.valToPos(p.y, "y")]])));
  }

  void load().then((lib) => {
    U = lib;
    if (points.length) build();
  });
  const resize = new ResizeObserver(() => {
    if (plot && wrap.clientWidth && width() !== plot.width) plot.setSize({ width: width(), height: o.height });
  });
  resize.observe(wrap);
  const theme = new MutationObserver(() => plot && build());
  theme.observe(document.body, { attributes: true, attributeFilter: ["data-md-color-scheme"] });

  let frame = 0;
  let rebuild = false;
  return {
    el: wrap,
    setPoints(next, key, a) {
      const nextAxes = { x: a.x, y: a.y, logX: a.logX ?? false };
      const data = JSON.stringify(next.map(({ key: k, x, y }) => ({ key: k, x, y })));
      // Only the highlight moved: repaint the same plot; otherwise build it anew (new extents).
      rebuild ||= plot === null || data !== wrap.dataset.points || JSON.stringify(nextAxes) !== JSON.stringify(axes);
      points = next.slice();
      current = key;
      axes = nextAxes;
      wrap.dataset.points = data;
      wrap.dataset.current = key;
      readout.textContent = currentLabel();
      frame ||= requestAnimationFrame(() => {
        frame = 0;
        if (rebuild || !plot) build();
        else plot.redraw(false, false);
        rebuild = false;
      });
    },
    dispose() {
      cancelAnimationFrame(frame);
      resize.disconnect();
      theme.disconnect();
      plot?.destroy();
    },
  };
}
