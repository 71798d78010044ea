// The gimbal rig: three nested rings holding the aircraft, each turning about its axis in the
// hierarchy of the chosen convention (casteljau.rotation.gimbal.rig). At the lock the two
// aligned rings are highlighted, the lost axis n is drawn and the reduced matrix
// (euler.lock_reduction) is typeset; the alignment is plotted as the middle angle sweeps, and
// "turn about the lost axis" shows the Euler angles such a turn needs (they jump near the lock).
// Rings are dragged (the engine says which ring is under the pointer) or turned from the keyboard.
// The scene is drawn by the kit's 3D scene, as widgets/gimbal/reference.py draws it with moderngl.
import { el } from "../kit/dom";
import { createScene3D, type Scene } from "../kit/scene3d";
import { loadSpec, type NumberField } from "../kit/spec";
import { tex } from "../kit/tex";
import { defineWidget } from "../kit/widget";
import { call, type Result } from "../runtime/engine";
import specJson from "./spec.json";
import strings from "./strings.json";

const spec = loadSpec(specJson);
const view = specJson.view;
const [W, H] = view.canvas;
type State = { a: number; b: number; c: number; convention: string; turn: number; yaw: number; pitch: number; distance: number };
type Answer = Result<"gimbal.rig">;
const FIELDS = ["a", "b", "c"] as const;
const deg = (v: number) => `${v.toFixed(1)}°`;
const clamp = (v: number, [lo, hi]: [number, number]) => Math.min(hi, Math.max(lo, v));
const angleRange = (spec.fields.a as NumberField).range;

/** Scene layers of an answer (the same list widgets/gimbal/reference.py builds). */
export function layers(res: Answer, selected: number): Pick<Scene, "meshes" | "lines"> {
  const gl = view.gl;
  const mesh = (m: { positions: ArrayLike<number>; normals: ArrayLike<number>; uvs: ArrayLike<number>; indices: ArrayLike<number> }, albedo: number[]) => ({ ...m, lit: true, texture: false, albedo, checker: [albedo, albedo] });
  const parts = res.parts as unknown as Record<string, Parameters<typeof mesh>[0]>;
  const meshes = [
    ...res.rings.map((r, i) => mesh(r, res.aligned[i] ? gl.locked : gl.rings[i])),
    ...Object.entries(gl.parts).map(([name, albedo]) => mesh(parts[name], albedo)),
  ];
  const lines: Scene["lines"] = [0, 1, 2].map((i) => ({ positions: (res.axles as Float32Array).subarray(6 * i, 6 * i + 6), color: i === selected ? gl.locked : gl.axles }));
  if (res.show_lost) lines.push({ positions: res.lost_axis_line, color: gl.lost });
  return { meshes, lines };
}

export default defineWidget<State, Answer>({
  spec,
  strings,
  compute: (s) => call("gimbal.rig", { angles_deg: [s.a, s.b, s.c], convention: s.convention as never, turn_deg: s.turn, yaw: s.yaw, pitch: s.pitch, distance: s.distance }),
  build(k) {
    const set = k.state.set;
    k.select("convention");
    for (const f of FIELDS) {
      k.slider(f, deg);
      k.number(f);
    }
    k.slider("turn", deg);
    let last: Answer | null = null;
    k.button("lock", () => last && set({ b: last.lock_deg[0], turn: 0 }, { input: true }));
    const selectedText = k.text("cj-gimbal-selected");

    const scene = createScene3D(W, H);
    if (!scene) {
      k.frame.failed(k.t("nowebgl"));
      return { draw() {} };
    }
    const canvas = scene.canvas;
    canvas.setAttribute("role", "img");
    canvas.setAttribute("aria-label", `${k.t("label")}. ${k.t("ringHint")}`);
    canvas.tabIndex = 0;
    canvas.style.touchAction = "none";
    let selected = 2;
    const ringField = (ring: number) => FIELDS[last?.ring_angle[ring] ?? ring];
    const turnRing = (ring: number, delta: number) => {
      const f = ringField(ring);
      set({ [f]: clamp(Number((k.state.value[f] + delta).toFixed(1)), angleRange) } as Partial<State>, { input: true });
    };
    const showSelected = () => {
      if (last) selectedText.textContent = k.t("selected", { ring: k.t(`ring.${selected}`), name: nameOf(last.ring_names[selected]) });
    };
    const nameOf = (n: string) => k.t(`name.${n}`);

    // Pointer: the engine says which ring is under the pointer; a drag on a ring turns it, elsewhere it orbits.
    canvas.addEventListener("pointerdown", (ev) => {
      if (!last) return;
      ev.preventDefault();
      canvas.setPointerCapture(ev.pointerId);
      const box = canvas.getBoundingClientRect();
      const px = ((ev.clientX - box.left) / box.width) * W;
      const py = ((ev.clientY - box.top) / box.height) * H;
      const s0 = k.state.value;
      let mode: number | "orbit" | null = null;
      let pending = { dx: 0, dy: 0 };
      let lx = ev.clientX, ly = ev.clientY;
      const apply = () => {
        if (mode === null) return;
        const { dx, dy } = pending;
        pending = { dx: 0, dy: 0 };
        if (!dx && !dy) return;
        if (mode === "orbit") {
          const v = k.state.value;
          const p = last?.view.max_pitch ?? 1.4;
          set({ yaw: v.yaw - dx * view.orbit.dragRadiansPerPixel, pitch: clamp(v.pitch + dy * view.orbit.dragRadiansPerPixel, [-p, p]) }, { input: true });
        } else turnRing(mode, dx * view.ringDegPerPixel);
      };
      k.ask("gimbal.pick_ring", { angles_deg: [s0.a, s0.b, s0.c], convention: s0.convention as never, x: px, y: py, yaw: s0.yaw, pitch: s0.pitch, distance: s0.distance }).then(
        (hit) => {
          mode = hit.ring >= 0 ? hit.ring : "orbit";
          if (hit.ring >= 0) {
            selected = hit.ring;
            showSelected();
          }
          canvas.dataset.drag = String(mode);
          apply();
        },
        () => (mode = "orbit"),
      );
      const move = (e: PointerEvent) => {
        pending.dx += e.clientX - lx;
        pending.dy += e.clientY - ly;
        lx = e.clientX;
        ly = e.clientY;
        apply();
      };
      const up = () => {
        canvas.removeEventListener("pointermove", move);
        canvas.removeEventListener("pointerup", up);
        canvas.removeEventListener("pointercancel", up);
      };
      canvas.addEventListener("pointermove", move);
      canvas.addEventListener("pointerup", up);
      canvas.addEventListener("pointercancel", up);
    });
    canvas.addEventListener("keydown", (ev) => {
      if (!last) return;
      const v = k.state.value;
      const s = view.orbit.keyStep;
      const p = last.view.max_pitch;
      const dist = (spec.fields.distance as NumberField).range;
      if (["1", "2", "3"].includes(ev.key)) {
        selected = Number(ev.key) - 1;
        showSelected();
        draw();
      } else if (ev.key === "PageUp" || ev.key === "PageDown") {
        turnRing(selected, (ev.key === "PageUp" ? 1 : -1) * (ev.shiftKey ? view.ringBigStep : view.ringKeyStep));
      } else if (ev.key.startsWith("Arrow")) {
        const patch: Record<string, Partial<State>> = {
          ArrowLeft: { yaw: v.yaw + s }, ArrowRight: { yaw: v.yaw - s },
          ArrowUp: { pitch: clamp(v.pitch + s, [-p, p]) }, ArrowDown: { pitch: clamp(v.pitch - s, [-p, p]) },
        };
        set(patch[ev.key], { input: true });
      } else if (ev.key === "+" || ev.key === "=" || ev.key === "-") {
        set({ distance: clamp(v.distance + (ev.key === "-" ? 1 : -1) * view.orbit.zoomStep, dist as [number, number]) }, { input: true });
      } else return;
      ev.preventDefault();
    });

    const status = el("p", { class: "cj-gimbal-status", "aria-live": "polite" });
    const reducedNote = el("p", { class: "cj-euler-kind" }, k.t("reduced"));
    const reduced = el("div", { class: "cj-euler-tex" });
    const productNote = el("p", { class: "cj-euler-kind" }, k.t("product"));
    const product = el("div", { class: "cj-euler-tex" });
    const hint = el("p", { class: "cj-hint" }, k.t("ringHint"));
    k.frame.body.append(scene.element, hint, status, reducedNote, reduced, productNote, product);
    const alignPlot = k.plot({
      label: k.t("alignTitle"), xLabel: k.t("middleAxis"), yLabel: k.t("alignAxis"), xRange: [-180, 180], yRange: [0, 1],
      height: view.plot.height, decimals: view.plot.decimals,
      name: () => k.t("align"), colour: () => "--cj-alignment",
    });
    const turnNote = el("p", { class: "cj-euler-kind" });
    k.frame.body.append(turnNote);
    const turnPlot = k.plot({
      label: k.t("turnTitle"), xLabel: k.t("turnX"), yLabel: k.t("turnAxis"), xRange: [-30, 30], yRange: [-180, 180],
      height: view.plot.height, decimals: view.plot.decimals,
      name: (i) => (last ? nameOf(last.names[i]) : String(i)), colour: (i) => `--cj-angle-${i}`,
    });

    function draw() {
      if (!last) return;
      const res = last;
      scene!.draw({ width: W, height: H, clear: view.gl.clear, view_proj: res.view.view_proj_gl, light: res.view.light, ...layers(res, selected), labels: res.view.labels });
    }

    return {
      draw(res, s) {
        last = res;
        draw();
        showSelected();
        const outer = nameOf(res.ring_names[0]), inner = nameOf(res.ring_names[2]);
        status.textContent = res.gimbal_lock ? k.t("status.locked", { outer, inner, formula: res.reduction!.formula }) : k.t("status.free", { align: res.alignment.toFixed(3) });
        status.classList.toggle("cj-gimbal-locked", res.gimbal_lock);
        reducedNote.hidden = reduced.hidden = !res.reduction;
        if (res.reduction) tex(reduced, res.reduction.tex);
        tex(product, res.tex);
        alignPlot.setData(res.sweep_deg, [res.sweep_alignment]);
        alignPlot.setMarker(res.angles_deg[1], [res.alignment]);
        const t = res.turn;
        const n = t.turn_deg.length;
        const tracks = [0, 1, 2].map((i) => Float64Array.from({ length: n }, (_, j) => t.angles_deg[3 * j + i]));
        turnPlot.el.hidden = turnNote.hidden = s.turn === 0;
        if (s.turn !== 0) {
          turnPlot.setData(t.turn_deg, tracks);
          turnPlot.setMarker(s.turn, tracks.map((tr) => tr[n - 1]));
          turnNote.textContent = k.t("turnNote", { turn: s.turn.toFixed(1), d0: t.change_deg[0].toFixed(1), d1: t.change_deg[1].toFixed(1), d2: t.change_deg[2].toFixed(1), reach: t.reach.toFixed(3) });
        }
      },
      summary(res, s) {
        const rings = [0, 1, 2].map((i) => `${nameOf(res.ring_names[i])} ${deg(res.ring_angles_deg[i])}`).join(", ");
        const lock = res.gimbal_lock ? k.t("summaryLocked", { formula: res.reduction!.formula, phi: res.reduction!.combined_deg.toFixed(1) }) : k.t("summaryFree", { align: res.alignment.toFixed(3) });
        return {
          text: k.t("summary", { conv: s.convention, rings, lock }),
          values: {
            seq: res.seq, rig_seq: res.rig_seq, angles_deg: Array.from(res.angles_deg), gimbal_lock: res.gimbal_lock, aligned: res.aligned,
            alignment: res.alignment, lost_axis: Array.from(res.lost_axis), matrix: Array.from(res.matrix),
            reduction: res.reduction ? { formula: res.reduction.formula, combined_deg: res.reduction.combined_deg, matrix: Array.from(res.reduction.matrix) } : null,
            change_deg: Array.from(res.turn.change_deg), selected,
          },
        };
      },
    };
  },
});
