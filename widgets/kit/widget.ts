// A widget as a description: its spec, its strings, the engine call for a state, and a
// build() that lays out controls bound to spec fields and says how to draw an answer. The
// kit does the rest (frame, deep link, rollback, latency, summary, keyboard, palettes).
//
//   export default defineWidget<State, Answer>({ spec, strings,
//     compute: (s) => call("bezier.figure", { points: s.points, t: s.t }),
//     build(k) { k.slider("t"); const fig = k.svg2d(...); return { draw(res, s) { ... } }; } });
import { call, latest, type Args, type EngineFn, type Result } from "../runtime/engine";
import { button, checkbox, numberField, playPause, segmented, select, slider, type Control } from "./controls";
import { publish } from "./figures";
import { createFrame, type Frame } from "./frame";
import { strings as translator, type Strings, type Translate } from "./i18n";
import { linePlot, type LinePlot, type PlotOptions } from "./plot";
import type { ChoiceField, NumberField, Spec, State } from "./spec";
import { figureState, type FigureState } from "./state";
import { svg2d, type Svg2D } from "./svg2d";

export interface Drawing<S, R> {
  draw(res: R, s: S): void;
  preview?(s: S): void;
  summary?(res: R, s: S): { text: string; values?: unknown };
}

export interface Kit<S extends State> {
  frame: Frame;
  spec: Spec;
  t: Translate;
  state: FigureState<S>;
  /** Bound controls: label = the widget string named like the field (or `label`), range and steps from the spec. */
  slider(field: keyof S & string, format?: (v: number) => string): Control<number>;
  number(field: keyof S & string, label?: string): Control<number>;
  checkbox(field: keyof S & string): Control<boolean>;
  /** A select bound to `field`; `onChange`, when given, replaces the plain set (e.g. to set other fields with it). */
  select(field: keyof S & string, onChange?: (v: string) => void): Control<string>;
  segmented(field: keyof S & string): Control<string>;
  /** A button labelled by string `key`, enabled while `enabled(state)` holds. */
  button(key: string, onClick: (s: S) => void, enabled?: (s: S) => boolean): Control<string>;
  /** Play/pause: each frame maps the state and the seconds elapsed to a state change (an empty
   * change asks the engine nothing). `offscreen: "pause"` suspends playing while the figure is out
   * of the viewport or the page hidden. */
  play(step: (s: S, dt: number) => Partial<S>, o?: { offscreen?: "pause" }): Control<boolean> & { playing(): boolean };
  /** A piece of text in the toolbar that follows the state (e.g. "degree n = 3"). */
  text(cls: string): HTMLElement;
  /** The controls `fill` creates, framed together in the toolbar under the string `key` (a fieldset). */
  group(key: string, fill: () => void): HTMLFieldSetElement;
  svg2d(o: { viewBox: [number, number, number, number]; className: string; label: string }): Svg2D;
  plot(o: PlotOptions): LinePlot;
  /**
   * An engine channel where only the latest request counts (drags on a gizmo or arcball that ask
   * the engine before they set the state): its answers go to `onResult`, its errors to the error
   * line, and the figure is `aria-busy` while it waits, as for its own state's requests.
   */
  latest<F extends EngineFn>(fn: F, onResult: (v: Result<F>) => void): (args: Args<F>) => void;
  /** A one-off engine call outside the state (a button's random scene, the ring under the pointer at a drag's start); the figure is `aria-busy` until it answers. */
  ask<F extends EngineFn>(fn: F, args: Args<F>): Promise<Result<F>>;
}

export interface WidgetDescription<S extends State, R> {
  spec: Spec;
  strings: Strings;
  compute: (s: S) => Promise<R>;
  build: (k: Kit<S>) => Drawing<S, R>;
  /** Fields a deep link from before they existed lacks, derived from the others (see state.ts). */
  upgrade?: (s: S) => Promise<Partial<S>>;
}

export interface Widget {
  spec: Spec;
  mount(root: HTMLElement, index: number): Frame;
}

export function defineWidget<S extends State, R>(d: WidgetDescription<S, R>): Widget {
  return {
    spec: d.spec,
    mount(root, index) {
      const t = translator(d.strings);
      const frame = createFrame(root, d.spec.id, index, t("label"));
      let drawing: Drawing<S, R> | null = null;
      const state = figureState<S, R>({
        frame,
        spec: d.spec,
        compute: d.compute,
        upgrade: d.upgrade,
        draw: (res, s) => drawing?.draw(res, s),
        preview: (s) => drawing?.preview?.(s),
        summary: (res, s) => drawing?.summary?.(res, s) ?? { text: "" },
      });
      const tools: HTMLElement[] = [];
      const svgs: Svg2D[] = [];
      const bind = <T>(c: Control<T>, field: string) => {
        tools.push(c.el);
        state.watch((s) => c.set(s[field] as T));
        return c;
      };
      const set = (field: string) => (v: unknown) => state.set({ [field]: v } as Partial<S>, { input: true });
      const num = (field: string) => d.spec.fields[field] as NumberField;
      const choices = (field: string) => (d.spec.fields[field] as ChoiceField).options.map((v): [string, string] => [v, t(`${field}.${v}`)]);
      const k: Kit<S> = {
        frame,
        spec: d.spec,
        t,
        state,
        slider: (field, format) => {
          const f = num(field);
          return bind(slider({ label: t(field), min: f.range[0], max: f.range[1], step: f.step, bigStep: f.bigStep, format: format ?? ((v) => v.toFixed(f.decimals)), onInput: set(field) }), field);
        },
        number: (field, label) => {
          const f = num(field);
          return bind(numberField({ label: t(label ?? field), min: f.range[0], max: f.range[1], step: f.step, bigStep: f.bigStep, onChange: set(field) }), field);
        },
        checkbox: (field) => bind(checkbox({ label: t(field), onChange: set(field) }), field),
        select: (field, onChange) => bind(select({ label: t(field), options: choices(field), onChange: onChange ?? set(field) }), field),
        segmented: (field) => bind(segmented({ label: t(field), options: choices(field), onChange: set(field) }), field),
        button: (key, onClick, enabled) => {
          const c = button({ label: t(key), onClick: () => onClick(state.value) });
          tools.push(c.el);
          if (enabled) state.watch((s) => c.enable(enabled(s)));
          return c;
        },
        play: (step, po) => {
          const onFrame = (dt: number) => {
            const patch = step(state.value, dt);
            if (Object.keys(patch).length) state.set(patch);
          };
          const c = playPause({ onFrame, watch: po?.offscreen === "pause" ? root : undefined });
          tools.push(c.el);
          frame.onDispose(c.dispose);
          return c;
        },
        text: (cls) => {
          const e = document.createElement("span");
          e.className = cls;
          tools.push(e);
          return e;
        },
        group: (key, fill) => {
          const set = document.createElement("fieldset");
          set.className = "cj-group";
          const legend = document.createElement("legend");
          legend.textContent = t(key);
          const outside = tools.splice(0);
          fill();
          set.append(legend, ...tools.splice(0));
          tools.push(...outside, set);
          return set;
        },
        latest: (fn, onResult) => latest(fn, onResult, (e) => frame.showError(e.message), frame.busy),
        ask: (fn, args) => {
          frame.busy(true);
          return (call as (f: typeof fn, a: typeof args) => Promise<Result<typeof fn>>)(fn, args).finally(() => frame.busy(false));
        },
        svg2d: (o) => {
          const s = svg2d(o);
          svgs.push(s);
          frame.body.append(s.svg);
          return s;
        },
        plot: (o) => {
          const p = linePlot(o);
          frame.body.append(p.el);
          frame.onDispose(p.dispose);
          return p;
        },
      };
      drawing = d.build(k);
      frame.controls.prepend(...tools);
      state.start();
      frame.onDispose(publish({ id: d.spec.id, root, state: state as unknown as FigureState<State>, svgs }));
      return frame;
    },
  };
}

