// Controls: slider, number field, select, checkbox, segmented toggle, play/pause and a
// plain button. Each is labelled, says its value as text (aria-valuetext or the control's
// own text) and steps with the keyboard: arrows by `step`, Shift+arrows by `bigStep`.
// A control only reports input (`on...`) and shows a value (`set`); binding one to a
// figure's state is done by kit/widget.ts.
import { el } from "./dom";
import { kt } from "./i18n";

export interface Control<T> {
  /** The element to place (usually in the figure's toolbar). */
  el: HTMLElement;
  /** Show a value (no event is fired). */
  set(value: T): void;
  /** Enable or disable. */
  enable(on: boolean): void;
}

interface Stepped {
  label: string;
  min: number;
  max: number;
  step: number;
  bigStep?: number;
  format?: (v: number) => string;
}

const ARROWS: Record<string, number> = { ArrowUp: 1, ArrowRight: 1, ArrowDown: -1, ArrowLeft: -1 };

/** Shift+arrow moves by bigStep (the browser's own arrows move by step). */
function bigSteps(input: HTMLInputElement, o: Stepped, commit: (v: number) => void) {
  input.addEventListener("keydown", (ev) => {
    const dir = ARROWS[ev.key];
    if (!dir || !ev.shiftKey || !o.bigStep) return;
    ev.preventDefault();
    const v = Math.min(o.max, Math.max(o.min, Number(input.value) + dir * o.bigStep));
    commit(Number(v.toFixed(12)));
  });
}

export function slider(o: Stepped & { onInput: (v: number) => void }): Control<number> {
  const wrap = el("label", { class: "cj-field" });
  const input = el("input", { type: "range", min: String(o.min), max: String(o.max), step: String(o.step), "aria-label": o.label });
  const out = el("output", { "aria-hidden": "true" });
  const fmt = o.format ?? String;
  wrap.append(el("span", { "aria-hidden": "true" }, o.label), input, out);
  const ctl: Control<number> = {
    el: wrap,
    set(v) {
      input.value = String(v);
      out.textContent = fmt(v);
      input.setAttribute("aria-valuetext", fmt(v));
    },
    enable: (on) => (input.disabled = !on),
  };
  input.addEventListener("input", () => o.onInput(Number(input.value)));
  bigSteps(input, o, (v) => (ctl.set(v), o.onInput(v)));
  return ctl;
}

/** A typed number. Out-of-range values are passed on, not clamped: the engine judges them. */
export function numberField(o: Stepped & { onChange: (v: number) => void }): Control<number> {
  const wrap = el("label", { class: "cj-field" });
  const input = el("input", { type: "number", min: String(o.min), max: String(o.max), step: String(o.step), inputmode: "decimal", class: "cj-number" });
  wrap.append(el("span", {}, o.label), input);
  input.addEventListener("change", () => {
    if (input.value.trim() !== "" && Number.isFinite(Number(input.value))) o.onChange(Number(input.value));
  });
  bigSteps(input, o, (v) => ((input.value = String(v)), o.onChange(v)));
  return { el: wrap, set: (v) => (input.value = String(v)), enable: (on) => (input.disabled = !on) };
}

export function select(o: { label: string; options: [string, string][]; onChange: (v: string) => void }): Control<string> {
  const wrap = el("label", { class: "cj-field" });
  const sel = el("select");
  for (const [value, text] of o.options) sel.append(el("option", { value }, text));
  sel.addEventListener("change", () => o.onChange(sel.value));
  wrap.append(el("span", {}, o.label), sel);
  return { el: wrap, set: (v) => (sel.value = v), enable: (on) => (sel.disabled = !on) };
}

export function checkbox(o: { label: string; onChange: (v: boolean) => void }): Control<boolean> {
  const wrap = el("label", { class: "cj-check" });
  const box = el("input", { type: "checkbox" });
  box.addEventListener("change", () => o.onChange(box.checked));
  wrap.append(box, document.createTextNode(o.label));
  return { el: wrap, set: (v) => (box.checked = v), enable: (on) => (box.disabled = !on) };
}

/** One of a few options as a row of buttons (a radio group: arrows move the choice). */
export function segmented(o: { label: string; options: [string, string][]; onChange: (v: string) => void }): Control<string> {
  const group = el("div", { class: "cj-segmented", role: "radiogroup", "aria-label": o.label });
  group.append(el("span", { class: "cj-segmented-label", "aria-hidden": "true" }, o.label));
  const buttons = o.options.map(([value, text]) => {
    const b = el("button", { type: "button", role: "radio", "data-value": value }, text);
    b.addEventListener("click", () => o.onChange(value));
    b.addEventListener("keydown", (ev) => {
      const dir = ARROWS[ev.key];
      if (!dir) return;
      ev.preventDefault();
      const i = (buttons.indexOf(b) + dir + buttons.length) % buttons.length;
      buttons[i].focus();
      o.onChange(o.options[i][0]);
    });
    group.append(b);
    return b;
  });
  return {
    el: group,
    set(v) {
      for (const b of buttons) {
        const on = b.dataset.value === v;
        b.setAttribute("aria-checked", String(on));
        b.tabIndex = on ? 0 : -1;
      }
    },
    enable: (on) => buttons.forEach((b) => (b.disabled = !on)),
  };
}

export function button(o: { label: string; onClick: () => void }): Control<string> {
  const b = el("button", { type: "button" }, o.label);
  b.addEventListener("click", o.onClick);
  return { el: b, set: (v) => (b.textContent = v), enable: (on) => (b.disabled = !on) };
}

export const reducedMotion = () => window.matchMedia?.("(prefers-reduced-motion: reduce)").matches ?? false;

/**
 * Play/pause: calls onFrame(seconds since the last frame) on every animation frame while
 * playing. Starts paused; `autoplay` is ignored when the reader prefers reduced motion.
 * With `watch` (the figure's root), playing is suspended while that element is out of the
 * viewport or the page is hidden (the button stays "pause"; `data-suspended="true"` on it
 * says so) and resumes when it is back.
 */
export function playPause(o: { onFrame: (dt: number) => void; autoplay?: boolean; watch?: Element }): Control<boolean> & { playing(): boolean; dispose(): void } {
  const b = el("button", { type: "button", "aria-pressed": "false", class: "cj-play" }, kt("play"));
  let raf = 0;
  let last = 0;
  let inView = !o.watch;
  const tick = (now: number) => {
    const dt = last ? (now - last) / 1000 : 0;
    last = now;
    o.onFrame(dt);
    raf = requestAnimationFrame(tick);
  };
  const running = () => ctl.playing() && inView && !document.hidden;
  const update = () => {
    const run = running();
    b.dataset.suspended = String(ctl.playing() && !run);
    if (run && !raf) {
      last = 0;
      raf = requestAnimationFrame(tick);
    } else if (!run && raf) {
      cancelAnimationFrame(raf);
      raf = 0;
    }
  };
  const ctl = {
    el: b as HTMLElement,
    set(on: boolean) {
      if (on === ctl.playing()) return;
      b.setAttribute("aria-pressed", String(on));
      b.textContent = on ? kt("pause") : kt("play");
      update();
    },
    enable: (on: boolean) => (b.disabled = !on),
    playing: () => b.getAttribute("aria-pressed") === "true",
    dispose: () => {
      cancelAnimationFrame(raf);
      raf = 0;
      seen?.disconnect();
      document.removeEventListener("visibilitychange", update);
    },
  };
  const seen = o.watch && typeof IntersectionObserver !== "undefined"
    ? new IntersectionObserver((entries) => {
        inView = entries[entries.length - 1].isIntersecting;
        update();
      })
    : null;
  if (o.watch && !seen) inView = true;
  if (o.watch) seen?.observe(o.watch);
  document.addEventListener("visibilitychange", update);
  b.addEventListener("click", () => ctl.set(!ctl.playing()));
  if (o.autoplay && !reducedMotion()) ctl.set(true);
  return ctl;
}
