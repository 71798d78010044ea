// Keyframe editor: 4 to 8 key orientations (quaternions) at strictly increasing times. A key is
// selected in the list (its time typed there), turned by an arcball drag or the arrow keys on
// the small 3D view (casteljau.rotation.quatfig.arcball / key_view), added after, removed or
// moved earlier/later; the forward axis is traced through the keys by piecewise Slerp, Squad and
// spherical Bezier on a yaw-pitch map, with the object's place at the animation progress and
// the angular speed over the whole animation with the jumps at the keys. Every number is the
// engine's (casteljau.rotation.interp.keyframe_editor, keyframe_insert).
import { numberField } from "../kit/controls";
import { el, svgEl } from "../kit/dom";
import { createScene3D, type Scene } from "../kit/scene3d";
import { loadSpec, type PointsField } from "../kit/spec";
import { pointsAttr } from "../kit/svg2d";
import { defineWidget } from "../kit/widget";
import { call, type NDArray, type Result } from "../runtime/engine";
import specJson from "./spec.json";
import strings from "./strings.json";

const spec = loadSpec(specJson);
const view = specJson.view;
const kv = view.keyView;
const keysField = spec.fields.keys as PointsField;
const timesField = spec.fields.times as PointsField;
const METHODS = ["slerp", "squad", "bezier"] as const;

type State = { keys: number[][]; times: number[][]; key: number; s: number; slerp: boolean; squad: boolean; bezier: boolean };
type Answer = { fig: Result<"interp.keyframe_editor">; key: Result<"quatfig.key_view"> };
const rows = (a: NDArray, k: number) => Array.from({ length: k }, (_, i) => a.subarray((i * a.length) / k, ((i + 1) * a.length) / k));
const f1 = (v: number) => v.toFixed(1);
const sel = (s: State) => Math.min(s.key, s.keys.length - 1);
const swap = <T>(a: T[], i: number, j: number) => a.map((v, k) => (k === i ? a[j] : k === j ? a[i] : v));
const round4 = (q: ArrayLike<number>) => Array.from(q, (x) => Math.round(x * 10 ** keysField.decimals) / 10 ** keysField.decimals);

// The key view depends only on the selected key: moving s (a drag, or play) reuses its last answer
// instead of a second engine round trip per input (the engine is pure; a refused call is not kept).
let keyView: { q: string; answer: Promise<Answer["key"]> } | null = null;
const viewOf = (q: number[]) => {
  const id = JSON.stringify(q);
  if (keyView?.q !== id) {
    const answer = call("quatfig.key_view", { q, yaw: kv.yaw, pitch: kv.pitch, distance: kv.distance });
    keyView = { q: id, answer };
    answer.catch(() => keyView?.answer === answer && (keyView = null));
  }
  return keyView.answer;
};

export default defineWidget<State, Answer>({
  spec,
  strings,
  compute: async (s) => {
    const [fig, key] = await Promise.all([
      call("interp.keyframe_editor", { keys: s.keys, times: s.times.map((t) => t[0]), s: s.s, samples: view.samples }),
      viewOf(s.keys[sel(s)]),
    ]);
    return { fig, key };
  },
  build(k) {
    const set = k.state.set;
    k.slider("s");
    k.play((s, dt) => ({ s: s.s + dt * view.playSpeed > 1 ? 0 : s.s + dt * view.playSpeed }));
    for (const m of METHODS) k.checkbox(m);
    const insert = k.latest("interp.keyframe_insert", (r) => set({ keys: Array.from({ length: r.keys.length / 4 }, (_, i) => round4(r.keys.subarray(4 * i, 4 * i + 4))), times: Array.from(r.times, (t) => [t]), key: r.index }, { input: true }));
    k.button("add", (s) => insert({ keys: s.keys, times: s.times.map((t) => t[0]), index: sel(s) }), (s) => s.keys.length < keysField.count[1]);
    k.button("remove", (s) => set({ keys: s.keys.filter((_, i) => i !== sel(s)), times: s.times.filter((_, i) => i !== sel(s)), key: Math.max(0, sel(s) - 1) }, { input: true }), (s) => s.keys.length > keysField.count[0]);
    // Moving a key swaps its orientation with its neighbour's; the times stay where they are.
    k.button("up", (s) => set({ keys: swap(s.keys, sel(s), sel(s) - 1), key: sel(s) - 1 }, { input: true }), (s) => sel(s) > 0);
    k.button("down", (s) => set({ keys: swap(s.keys, sel(s), sel(s) + 1), key: sel(s) + 1 }, { input: true }), (s) => sel(s) < s.keys.length - 1);
    k.button("reverse", (s) => set({ keys: [...s.keys].reverse(), key: s.keys.length - 1 - sel(s) }, { input: true }));

    // The key list: select a key (a toggle button), type its time.
    const list = el("ol", { class: "cj-k-list", "aria-label": k.t("list") });
    type Row = { li: HTMLElement; pick: HTMLButtonElement; time: ReturnType<typeof numberField> };
    const items: Row[] = [];
    const addRow = (i: number) => {
      const li = el("li");
      const pick = el("button", { type: "button", class: "cj-k-pick", "aria-pressed": "false" }, k.t("keyDot", { i })) as HTMLButtonElement;
      pick.setAttribute("aria-label", k.t("keyName", { i }));
      pick.addEventListener("click", () => set({ key: i }, { input: true }));
      const time = numberField({
        label: k.t("time", { i }), min: timesField.range[0], max: timesField.range[1], step: timesField.step, bigStep: timesField.bigStep,
        onChange: (v) => set({ times: k.state.value.times.map((t, j) => (j === i ? [v] : t)) }, { input: true }),
      });
      li.append(pick, time.el);
      list.append(li);
      items.push({ li, pick, time });
    };

    // The key view: the selected key's aircraft, the arcball's rim over it.
    const [KW, KH] = kv.canvas;
    const scene = createScene3D(KW, KH);
    const side = el("div", { class: "cj-k-side" });
    side.append(list);
    let arc: SVGSVGElement | null = null;
    if (scene) {
      scene.element.classList.add("cj-k-view");
      const a = KW / KH;
      arc = svgEl("svg", { class: "cj-k-arcball", viewBox: `${-a} -1 ${2 * a} 2`, role: "slider", tabindex: "0" }) as SVGSVGElement;
      arc.append(svgEl("circle", { class: "cj-k-rim", r: String(kv.rim) }));
      scene.element.append(arc);
      side.append(scene.element);
      const disc = (e: PointerEvent): [number, number] => {
        const p = new DOMPoint(e.clientX, e.clientY).matrixTransform(arc!.getScreenCTM()!.inverse());
        return [p.x / kv.rim, -p.y / kv.rim]; // the rim at radius 1, y up (a layout conversion)
      };
      const turn = k.latest("quatfig.arcball", (r) => {
        const s = k.state.value;
        set({ keys: s.keys.map((q, j) => (j === sel(s) ? round4(r.q) : q)) }, { input: true });
      });
      const ball = { yaw: kv.yaw, pitch: kv.pitch };
      arc.addEventListener("pointerdown", (ev) => {
        ev.preventDefault();
        arc!.setPointerCapture(ev.pointerId);
        arc!.focus();
        const q0 = k.state.value.keys[sel(k.state.value)];
        const start = disc(ev);
        const move = (e: PointerEvent) => turn({ q: q0, start, end: disc(e), ...ball });
        const up = () => {
          arc!.removeEventListener("pointermove", move);
          arc!.removeEventListener("pointerup", up);
          arc!.removeEventListener("pointercancel", up);
        };
        arc!.addEventListener("pointermove", move);
        arc!.addEventListener("pointerup", up);
        arc!.addEventListener("pointercancel", up);
      });
      arc.addEventListener("keydown", (ev) => {
        const d = ev.shiftKey ? kv.bigStep : kv.keyStep;
        const end: Record<string, [number, number]> = { ArrowLeft: [-d, 0], ArrowRight: [d, 0], ArrowUp: [0, d], ArrowDown: [0, -d] };
        if (!end[ev.key]) return;
        ev.preventDefault();
        const s = k.state.value;
        turn({ q: s.keys[sel(s)], start: [0, 0], end: end[ev.key], ...ball });
      });
    } else {
      side.append(el("p", { class: "cj-hint" }, k.t("nowebgl")));
    }
    const hint = el("p", { class: "cj-hint cj-k-hint" });
    side.append(hint);

    const fig = k.svg2d({ viewBox: view.viewBox as [number, number, number, number], className: "cj-keys", label: k.t("label") });
    const [lo, hi] = [view.grid[0], view.grid[view.grid.length - 1]];
    for (const g of view.grid) {
      fig.plot.append(svgEl("line", { class: "cj-gridline", x1: g, y1: lo, x2: g, y2: hi }), svgEl("line", { class: "cj-gridline", x1: lo, y1: g, x2: hi, y2: g }));
    }
    fig.overlay.append(svgEl("text", { class: "cj-axis", x: hi, y: 8, "text-anchor": "end" }), svgEl("text", { class: "cj-axis", x: 2, y: -hi + 6 }));
    const [yawText, pitchText] = fig.overlay.querySelectorAll("text");
    yawText.textContent = k.t("yaw");
    pitchText.textContent = k.t("pitch");
    const trails = METHODS.map((m) => fig.line(fig.plot, `cj-trail cj-k-${m}`));
    const nows = METHODS.map((m) => fig.dot(fig.plot, `cj-now cj-k-${m}`, view.pointRadius));
    const dots = fig.layer("cj-handles");
    const labels = svgEl("g", { class: "cj-labels" });
    fig.overlay.append(labels);
    const top = el("div", { class: "cj-k-top" });
    fig.svg.replaceWith(top);
    top.append(side, fig.svg);
    const legend = el("p", { class: "cj-k-legend" });
    for (const m of METHODS) {
      const item = el("span", { class: `cj-k-${m}` });
      item.append(el("i"), k.t(m));
      legend.append(item);
    }
    top.after(legend);
    const jumps = el("p", { class: "cj-jumps", "aria-live": "polite" });
    k.frame.body.append(jumps);
    const plot = k.plot({ label: k.t("speedTitle"), xLabel: k.t("s"), yLabel: k.t("speedAxis"), xRange: [0, 1], yRange: [0, 100], height: view.plot.height, decimals: view.plot.decimals, name: (i) => k.t(METHODS[i]), colour: (i) => `--cj-${METHODS[i]}` });
    const jumpText = (j: number[]) => j.map((v) => v.toExponential(1)).join(", ");
    let drawnKey: Answer["key"] | null = null;
    return {
      preview(s) {
        while (items.length < s.keys.length) addRow(items.length);
        while (items.length > s.keys.length) items.pop()!.li.remove();
        items.forEach((r, i) => {
          r.pick.setAttribute("aria-pressed", String(i === sel(s)));
          r.time.set(s.times[i]?.[0] ?? NaN);
        });
        METHODS.forEach((m, i) => {
          trails[i].style.display = s[m] ? "" : "none";
          nows[i].style.display = s[m] ? "" : "none";
        });
        arc?.setAttribute("aria-label", k.t("ball", { i: sel(s) }));
        hint.textContent = k.t("ball", { i: sel(s) });
      },
      draw(res, s) {
        const f = res.fig;
        rows(f.trails, 3).forEach((tr, i) => trails[i].setAttribute("points", pointsAttr(tr)));
        METHODS.forEach((_, i) => {
          nows[i].setAttribute("cx", String(f.at_s[2 * i]));
          nows[i].setAttribute("cy", String(f.at_s[2 * i + 1]));
        });
        const dirs = rows(f.key_dirs, s.keys.length);
        dots.replaceChildren(...dirs.map((d, i) => svgEl("circle", { class: `cj-handle${i === sel(s) ? " cj-selected" : ""}`, r: view.handleRadius, cx: d[0], cy: d[1] })));
        labels.replaceChildren(...dirs.map((d, i) => {
          const t = svgEl("text", { class: "cj-label", x: d[0] + view.labelOffset, y: -d[1] - view.labelOffset });
          t.textContent = k.t("keyDot", { i });
          return t;
        }));
        const j = rows(f.jumps, 3).map((r) => Array.from(r));
        jumps.textContent = k.t("jumps", { j0: jumpText(j[0]), j1: jumpText(j[1]), j2: jumpText(j[2]) });
        plot.setYRange(f.speed_range);
        plot.setData(f.speed_s, rows(f.speeds, 3));
        plot.setMarker(s.s, f.speed_at_s);
        if (scene && res.key !== drawnKey) {
          // A reused key view answer (s moved) is already on the canvas, which keeps its pixels.
          const v = (drawnKey = res.key);
          const gl = view.gl;
          const parts = v.parts as unknown as Record<string, Scene["meshes"][number]>;
          const meshes = Object.entries(gl.parts).map(([name, albedo]) => ({ ...parts[name], lit: true, texture: false, albedo, checker: [albedo, albedo] }));
          scene.draw({ width: KW, height: KH, clear: gl.clear, view_proj: v.view.view_proj_gl, light: v.view.light, meshes, lines: [{ positions: (v.segments as Record<string, NDArray>).world, color: gl.world }], labels: v.view.labels });
        }
        const text = k.t("ballValue", { i: sel(s), a: f1(res.key.angle_deg), u: Array.from(res.key.axis, (x) => x.toFixed(2)).join(", ") });
        arc?.setAttribute("aria-valuetext", text);
      },
      summary(res, s) {
        const f = res.fig;
        const j = rows(f.jumps, 3).map((r) => Array.from(r));
        const at = Array.from(f.at_s);
        const pair = (i: number) => `${f1(at[2 * i])}°, ${f1(at[2 * i + 1])}°`;
        const max = j.map((r) => Math.max(...r));
        return {
          text: k.t("summary", { n: s.keys.length, times: Array.from(f.times).join(", "), k: sel(s), s: s.s.toFixed(3), u: f.t_at_s.toFixed(3), a0: pair(0), a1: pair(1), a2: pair(2), m0: max[0].toExponential(2), m1: max[1].toExponential(2), m2: max[2].toExponential(2) }),
          values: { keys: s.keys, times: Array.from(f.times), key: sel(s), s: s.s, t: f.t_at_s, at_s: at, key_dirs: Array.from(f.key_dirs), jumps: j, shown: METHODS.filter((m) => s[m]), key_q: Array.from(res.key.q), key_angle_deg: res.key.angle_deg },
        };
      },
    };
  },
});
