// Line plots on uPlot (canvas): axes with ticks and labels, a legend naming each series, a
// cursor readout (the legend shows the values under the pointer, and the marker's values
// when the pointer is away), a vertical marker with a dot per series at engine-given values,
// both palettes (series colours are CSS custom properties, re-read when the theme changes)
// and resizing with its box. The plot draws what it is given: no mathematics here.
// uPlot is a separate chunk of the bundle, loaded when a page first makes a plot.
import type uPlot from "uplot";
import { el } from "./dom";

let library: Promise<typeof uPlot> | null = null;
const load = () => (library ??= import("uplot").then((m) => m.default));

export interface LinePlot {
  el: HTMLElement;
  /** x values and one y array per series (engine arrays); the series count may change. */
  setData(x: ArrayLike<number>, ys: ArrayLike<number>[]): void;
  /** The marker: a vertical line at x and a dot per series at ys[i]; exposed as data-marker. */
  setMarker(x: number, ys: ArrayLike<number>): void;
  /** A new y range (e.g. engine-computed from the data); the plot is rebuilt when it changes. */
  setYRange(range: ArrayLike<number>): void;
  dispose(): void;
}

export interface PlotOptions {
  label: string;
  xLabel: string;
  yLabel: string;
  xRange: [number, number];
  yRange: [number, number];
  /** Canvas height in CSS pixels (axes included; the legend comes below). */
  height: number;
  /** Legend name of series i. */
  name: (i: number) => string;
  /** CSS custom property holding series i's colour, e.g. "--cj-basis-0". */
  colour: (i: number) => string;
  decimals?: number;
  /** Tick values on both axes (default: uPlot's choice). */
  ticks?: number[];
  /**
   * Size the y axis to its widest tick label as drawn (`ySize`), so labels like "0.005" never
   * overlap the axis label; otherwise it is 34 px, which fits up to three characters.
   */
  fitTicks?: boolean;
}

const css = (node: Element, name: string) => getComputedStyle(node).getPropertyValue(name).trim();
export const FONT = "11px sans-serif";
export const TICK = 10; // uPlot's default tick length and gap, set explicitly: ySize adds them up
export const GAP = 5;
/** The y axis' width: its ticks, the gap and the widest tick label as drawn (so the axis label,
 * drawn in its own band outside this width, never overlaps the numbers). */
export function ySize(u: uPlot, values: string[] | null, axisIdx: number, cycleNum: number): number {
  const axis = u.axes[axisIdx] as uPlot.Axis & { _size?: number };
  if (cycleNum > 1 && axis._size) return axis._size; // uPlot re-asks while ticks settle: keep the first answer
  u.ctx.save();
  u.ctx.font = FONT;
  const widest = Math.max(0, ...(values ?? []).map((v) => u.ctx.measureText(v).width));
  u.ctx.restore();
  return Math.ceil(TICK + GAP + widest + 4);
}

export function linePlot(o: PlotOptions): LinePlot {
  const wrap = el("div", { class: "cj-plot", role: "figure", "aria-label": o.label });
  const decimals = o.decimals ?? 3;
  let U: typeof uPlot | null = null;
  let plot: uPlot | null = null;
  let data: uPlot.AlignedData = [[]];
  let marker: { x: number; ys: number[] } | null = null;
  let yRange: [number, number] = o.yRange;
  const width = () => Math.max(120, Math.floor(wrap.clientWidth || 460));

  function build() {
    if (!U) return;
    plot?.destroy();
    const fg = css(wrap, "--md-default-fg-color--light") || "#666";
    const grid = css(wrap, "--md-default-fg-color--lightest") || "#ddd";
    const axis = (label: string, fit = false): uPlot.Axis => ({
      label, stroke: fg, font: FONT, labelFont: FONT, labelSize: 18, size: fit ? ySize : 34,
      grid: { stroke: grid, width: 1 }, ticks: { stroke: grid, width: 1, size: TICK }, gap: GAP,
      ...(o.ticks ? { splits: () => o.ticks! } : {}),
    });
    const series: uPlot.Series[] = [{ label: o.xLabel, value: (_u, v) => (v == null ? (marker ? marker.x.toFixed(decimals) : "–") : v.toFixed(decimals)) }];
    for (let i = 1; i < data.length; i++) {
      series.push({
        label: o.name(i - 1),
        stroke: css(wrap, o.colour(i - 1)) || fg,
        width: 2,
        points: { show: false },
        value: (_u, v) => (v == null ? (marker?.ys[i - 1]?.toFixed(decimals) ?? "–") : v.toFixed(decimals)),
      });
    }
    plot = new U(
      {
        width: width(),
        height: o.height,
        series,
        scales: { x: { time: false, range: o.xRange }, y: { range: yRange } },
        axes: [axis(o.xLabel), axis(o.yLabel, o.fitTicks)],
        legend: { show: true, live: true },
        cursor: { points: { show: false }, drag: { x: false, y: false } },
        hooks: { draw: [drawMarker] },
      },
      data,
      wrap,
    );
  }

  function drawMarker(u: uPlot) {
    wrap.dataset.drawn = "true"; // painted at least once (tests wait for it)
    if (!marker) return;
    const ctx = u.ctx;
    const x = u.valToPos(marker.x, "x", true);
    ctx.save();
    ctx.strokeStyle = css(wrap, "--md-default-fg-color--light");
    const px = U!.pxRatio;
    ctx.setLineDash([3 * px, 3 * px]);
    ctx.lineWidth = px;
    ctx.beginPath();
    ctx.moveTo(x, u.bbox.top);
    ctx.lineTo(x, u.bbox.top + u.bbox.height);
    ctx.stroke();
    ctx.setLineDash([]);
    marker.ys.forEach((y, i) => {
      ctx.fillStyle = css(wrap, o.colour(i));
      ctx.beginPath();
      ctx.arc(x, u.valToPos(y, "y", true), 4 * px, 0, 2 * Math.PI);
      ctx.fill();
    });
    ctx.restore();
  }

  void load().then((lib) => {
    U = lib;
    if (data.length > 1) build();
  });
  const resize = new ResizeObserver(() => {
    if (plot && wrap.clientWidth && width() !== plot.width) plot.setSize({ width: width(), height: o.height });
  });
  resize.observe(wrap);
  // The theme palette lives on <body data-md-color-scheme>; colours are re-read when it changes.
  const theme = new MutationObserver(() => plot && build());
  theme.observe(document.body, { attributes: true, attributeFilter: ["data-md-color-scheme"] });

  // New data and marker are drawn once, in the next animation frame (before it paints).
  let rebuild = false;
  let frame = 0;
  const schedule = () => {
    frame ||= requestAnimationFrame(() => {
      frame = 0;
      if (rebuild || !plot) build();
      else plot.setData(data);
      rebuild = false;
      if (plot) plot.setLegend({ idx: plot.cursor.idx ?? undefined });
    });
  };

  return {
    el: wrap,
    setData(x, ys) {
      const next = [Array.from(x), ...ys.map((y) => Array.from(y))];
      // Unchanged data is not redrawn (dragging a Bezier handle leaves the basis plot as it is).
      if (sameRows(next, data)) return;
      rebuild ||= next.length !== data.length;
      data = next as uPlot.AlignedData;
      schedule();
    },
    setMarker(x, ys) {
      const next = { x, ys: Array.from(ys) };
      if (marker && marker.x === next.x && sameRows([marker.ys], [next.ys])) return;
      marker = next;
      wrap.dataset.marker = JSON.stringify(marker);
      schedule();
    },
    setYRange(range) {
      if (range[0] === yRange[0] && range[1] === yRange[1]) return;
      yRange = [range[0], range[1]];
      rebuild = true;
      schedule();
    },
    dispose() {
      cancelAnimationFrame(frame);
      resize.disconnect();
      theme.disconnect();
      plot?.destroy();
    },
  };
}

function sameRows(a: ArrayLike<ArrayLike<number | null | undefined>>, b: ArrayLike<ArrayLike<number | null | undefined>>): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) {
    if (a[i].length !== b[i].length) return false;
    for (let j = 0; j < a[i].length; j++) if (a[i][j] !== b[i][j]) return false;
  }
  return true;
}
