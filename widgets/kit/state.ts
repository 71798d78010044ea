// Figure state: one object per figure that owns the current state, the last state the
// engine accepted, the deep link and the engine round trip. set() -> preview (drawn at once,
// e.g. handles) -> compute (the engine; only the latest request counts) -> draw + URL +
// summary; an engine error shows its message and rolls back to the last good state. A deep
// link that does not parse, or that the engine refuses, opens the default state and says why.
import * as engine from "../runtime/engine";
import { recordLatency } from "../runtime/metrics";
import type { Frame } from "./frame";
import { kt } from "./i18n";
import { decode, defaults, encode, type Spec, type State } from "./spec";

export interface StateOptions<S extends State, R> {
  frame: Frame;
  spec: Spec;
  /** The engine call(s) for a state (e.g. `(s) => engine.call("bezier.figure", {...})`). */
  compute: (s: S) => Promise<R>;
  /** Draw an accepted answer. */
  draw: (res: R, s: S) => void;
  /** Draw what needs no engine (handles under the pointer), at once on every change. */
  preview?: (s: S) => void;
  /** The aria-live sentence and the engine-derived values behind it (data-values). */
  summary?: (res: R, s: S) => { text: string; values?: unknown };
  /**
   * A deep link shorter than the spec's `url` (written before its later fields existed) gives
   * those fields their defaults, unless this derives them from the fields it has (e.g. from the
   * engine); asked once, before the first engine call. If it fails, the defaults stay.
   */
  upgrade?: (s: S) => Promise<Partial<S>>;
}

export interface FigureState<S extends State> {
  /** The current state (read-only by convention; change it with set). */
  readonly value: S;
  /** The figure's default state (spec defaults with the page's data-* attributes). */
  readonly initial: S;
  /** Change the state; `input` marks a reader's input whose repaint latency is measured. */
  set(patch: Partial<S>, opts?: { input?: boolean }): void;
  /** Subscribe to state changes (controls sync themselves here); called at once. */
  watch(fn: (s: S) => void): void;
  /** Draw the preview now and ask the engine once it is ready (call after the controls exist). */
  start(): void;
}

export function figureState<S extends State, R>(o: StateOptions<S, R>): FigureState<S> {
  const { frame, spec } = o;
  const initial = defaults(spec, frame.root) as S;
  const link = frame.urlState();
  const parsed = decode(spec, link, initial) as S | null;
  let current: S = structuredClone(parsed ?? initial);
  let good: S = structuredClone(current);
  let fromLink = parsed !== null; // the state came from a deep link the engine has not judged yet
  const shortLink = parsed !== null && link!.split("~").length < spec.url.length;
  let keepNotice = false; // a link message outlives the first answer
  if (link && !parsed) {
    // data-error stays in English for tests and bug reports; the reader sees their language.
    frame.showNotice(kt("link.invalid", { id: frame.id }), `URL parameter ${frame.id}: not a valid figure state`);
    frame.forgetLink();
    keepNotice = true;
  }
  const watchers: ((s: S) => void)[] = [];
  const changed = () => {
    o.preview?.(current);
    for (const w of watchers) w(current);
  };

  // Only the latest request counts: while one is in flight, newer states replace each other
  // and answers to superseded states are dropped.
  let inFlight = false;
  let queued: S | null = null;
  let generation = 0;
  let lastInput = 0;
  function run(s: S) {
    if (!inFlight) frame.busy(true); // an answer is coming (until the last queued one lands)
    inFlight = true;

    const gen = ++generation;
    o.compute(s).then(
      (res) => {
        if (gen !== generation || queued !== null) return;
        fromLink = false;
        good = s;
        if (!keepNotice) frame.showError(null);
        keepNotice = false;
        const t0 = performance.now();
        o.draw(res, s);
        if (lastInput) recordLatency(frame.id, lastInput, performance.now() - t0);
        lastInput = 0;
        frame.saveState(encode(spec, s));
        if (o.summary) {
          const { text, values } = o.summary(res, s);
          frame.summarize(text, values);
        }
        if (!frame.root.dataset.ready) frame.live();
      },
      (err: Error) => {
        if (gen !== generation || queued !== null) return;
        // A call past the watchdog's deadline is not the reader's mistake: say so in the page's language.
        const timedOut = err instanceof engine.EngineTimeout;
        const reason = timedOut ? kt("error.timeout", { s: ((err as engine.EngineTimeout).ms / 1000).toFixed(1) }) : err.message;
        if (fromLink) {
          // The link's state is refused: open the default state and say why.
          fromLink = false;
          frame.showNotice(kt("link.refused", { msg: reason }), err.message);
          frame.forgetLink();
          keepNotice = true;
          current = structuredClone(initial);
          good = structuredClone(initial);
          changed();
          queued = current;
          return;
        }
        if (timedOut) frame.showNotice(reason, err.message);
        else frame.showError(err.message);
        lastInput = 0;
        current = structuredClone(good);
        changed();
      },
    ).finally(() => {
      if (queued) {
        const next = queued;
        queued = null;
        run(next);
      } else {
        inFlight = false;
        frame.busy(false);
      }
    });
  }
  function request() {
    const s = structuredClone(current);
    if (inFlight) queued = s;
    else run(s);
  }

  return {
    get value() {
      return current;
    },
    initial,
    set(patch, opts = {}) {
      if (opts.input) lastInput = performance.now(); // the answer drawn is always the latest input's
      current = { ...current, ...patch };
      changed();
      request();
    },
    watch(fn) {
      watchers.push(fn);
      fn(current);
    },
    start() {
      changed();
      const upgraded = shortLink && o.upgrade
        ? o.upgrade(current).then((patch) => {
            current = { ...current, ...patch };
            changed();
          }, () => {})
        : Promise.resolve();
      engine.ready.then(() => upgraded.then(request), () => {}); // a failed boot is the frame's to report
    },
  };
}
