// The page side of the engine: one worker per visit, shared by every widget and kept
// across MkDocs-Material's instant navigation (this module is loaded once).
//
// Calls are typed by name from the generated ./engine-api.ts (widgets/build/gen_types.py):
// `call("bezier.figure", { points, t })` is checked by tsc against the engine's annotations.
//
// Watchdog: the worker runs one call at a time (Pyodide is synchronous), so the page sends
// them one at a time and gives each a deadline (DEFAULT_DEADLINE_MS, longer for entries marked
// casteljau.api.heavy, three times longer for the first call into a module, which imports it).
// When a deadline passes, the worker is terminated and a fresh one boots (from the HTTP cache,
// reporting progress as the first boot did, reloading the packages loaded so far); the call
// rejects with an EngineTimeout ("... took too long ..."), the calls queued behind it go to
// the fresh worker, and the figure keeps its last good picture.
//
// Test hook: when localStorage["casteljau:test"] is "1" (set by the browser tests before the
// page loads), `window.casteljauTest` offers `stallNext(ms)` (the worker blocks for ms before it
// runs the next call, as a runaway Python call would), `setDeadline(ms | null)` (overrides every
// deadline) and `starts()` (workers started so far). Without the flag nothing of it exists.
import type { EngineCalls, EngineFn } from "./engine-api";
import { DEADLINES_MS, DEFAULT_DEADLINE_MS } from "./engine-api";
import { metrics, recordCall } from "./metrics";
import type { FromWorker, NDArray, Step, ToWorker, TypedArray } from "./protocol";

export type { EngineCalls, EngineFn, NDArray, Step, TypedArray };
/** The argument object of the call `F`. */
export type Args<F extends EngineFn> = EngineCalls[F]["args"];
/** What the call `F` resolves to. */
export type Result<F extends EngineFn> = EngineCalls[F]["result"];
/** Per-call options: `deadline` in ms replaces the entry's watchdog deadline. */
export interface CallOptions {
  deadline?: number;
}
type Rest<F extends EngineFn> = Record<string, never> extends Args<F>
  ? [args?: Args<F>, options?: CallOptions]
  : [args: Args<F>, options?: CallOptions];

/** A call that ran past its deadline; the engine was restarted. */
export class EngineTimeout extends Error {
  constructor(
    readonly fn: string,
    readonly ms: number,
  ) {
    super(`${fn}: this took too long (more than ${(ms / 1000).toFixed(1)} s), so the engine was restarted`);
    this.name = "EngineTimeout";
  }
}

type Listener = (step: Step | "ready" | "error", detail?: string) => void;

interface Job {
  id: number;
  fn: string;
  args: Record<string, unknown>;
  deadline: number;
  /** performance.now() when it was sent to the worker. */
  sent?: number;
  resolve: (v: unknown) => void;
  reject: (e: Error) => void;
}

let worker: Worker | null = null;
let assetsUrl = "";
let readyResolve!: () => void;
let readyReject!: (e: Error) => void;
/** Resolves once Python, numpy and the engine are loaded (the first boot). */
export const ready: Promise<void> = new Promise((res, rej) => {
  readyResolve = res;
  readyReject = rej;
});
ready.catch(() => {}); // failures are reported to each figure; avoid unhandled rejections
let alive = false; // the current worker has booted
let lastStep: Step | "ready" | "error" = "download";
let bootError = "";
const listeners = new Set<Listener>();
const queue: Job[] = [];
let current: Job | null = null;
let timer: ReturnType<typeof setTimeout> | undefined;
let deadlineOverride: number | null = null;
let stallNext = 0; // test hook: ms the worker blocks before the next call
const imported = new Set<string>(); // modules a call has already reached (their import is paid)
const needed = new Map<string, { promise: Promise<void>; resolve: () => void; reject: (e: Error) => void }>();
const loaded = new Set<string>(); // packages the worker has loaded (reloaded after a restart)
let nextId = 1;

function emit(step: Step | "ready" | "error", detail?: string) {
  lastStep = step;
  metrics.boot[step] ??= performance.now();
  for (const l of listeners) l(step, detail);
}

/** Subscribe to boot progress; the listener is called at once with the current step. */
export function onProgress(l: Listener): () => void {
  listeners.add(l);
  l(lastStep, lastStep === "error" ? bootError : undefined);
  return () => listeners.delete(l);
}

function send(msg: ToWorker) {
  worker?.postMessage(msg);
}

/** Start the worker (idempotent). `assets` is the site's assets/ URL. */
export function start(assets: string, packages: string[] = []): void {
  if (worker) {
    void need(packages);
    return;
  }
  assetsUrl = assets;
  spawn([], packages);
  // Extra packages load after the engine is ready, so they never delay the first figure.
  void need(packages);
}

function spawn(packages: string[], prefetch: string[]) {
  metrics.workerStarts += 1;
  metrics.boot.start ??= performance.now();
  alive = false;
  try {
    worker = new Worker(new URL("widgets/worker.js", assetsUrl), { type: "module", name: "casteljau-engine" });
  } catch (err) {
    fail(String(err));
    return;
  }
  const self = worker;
  worker.onmessage = (ev: MessageEvent<FromWorker>) => {
    if (worker !== self) return; // a terminated worker's last words
    const m = ev.data;
    if (m.type === "progress") emit(m.step, m.detail);
    else if (m.type === "ready") {
      alive = true;
      emit("ready");
      readyResolve();
      // After a restart: packages asked for but not loaded by the old worker are asked again.
      const pendingPackages = [...needed.keys()].filter((p) => !loaded.has(p));
      if (metrics.workerStarts > 1 && pendingPackages.length) send({ type: "need", packages: pendingPackages });
      pump();
    } else if (m.type === "boot-error") fail(m.error);
    else if (m.type === "loaded")
      for (const name of m.packages) {
        loaded.add(name);
        needed.get(name)?.resolve();
      }
    else if (m.type === "load-error") {
      for (const name of m.packages) {
        needed.get(name)?.reject(new Error(m.error));
        needed.delete(name); // a later need() asks the worker again
      }
    } else if (m.type === "result") {
      const job = current;
      if (!job || job.id !== m.id) return;
      clearTimeout(timer);
      current = null;
      imported.add(job.fn.split(".")[0]);
      if (m.ok) {
        const r0 = performance.now();
        const value = revive(m.value);
        const t = m.timing;
        if (t) {
          const sent = performance.timeOrigin + (job.sent ?? r0);
          recordCall(job.fn, {
            python: t.python, convert: t.convert, setup: t.setup, revive: performance.now() - r0, total: performance.now() - (job.sent ?? r0),
            toWorker: t.received - sent, fromWorker: performance.timeOrigin + r0 - t.posted,
          });
        }
        job.resolve(value);
      }
      else job.reject(new Error(m.error));
      pump();
    }
  };
  worker.onerror = (ev) => {
    if (worker === self) fail(ev.message || "the engine worker failed to start");
  };
  send({ type: "boot", base: new URL("pyodide/", assetsUrl).href, packages, prefetch });
}

/** The worker's {__ndarray__: true, array, shape} -> the typed array with its .shape (NDArray). */
function revive(value: unknown): unknown {
  if (Array.isArray(value)) return value.map(revive);
  if (value && typeof value === "object" && !ArrayBuffer.isView(value) && !(value instanceof ArrayBuffer)) {
    const o = value as Record<string, unknown>;
    if (o.__ndarray__ === true) {
      const arr = o.array as NDArray;
      arr.shape = o.shape as number[];
      return arr;
    }
    for (const k of Object.keys(o)) o[k] = revive(o[k]);
  }
  return value;
}

function fail(error: string) {
  bootError = error;
  alive = false;
  clearTimeout(timer);
  emit("error", error);
  readyReject(new Error(error));
  for (const job of [...(current ? [current] : []), ...queue.splice(0)]) job.reject(new Error(error));
  current = null;
  for (const n of needed.values()) n.reject(new Error(error));
}

/** The running call passed its deadline: terminate the worker, boot a fresh one, go on with the queue. */
function restart(job: Job) {
  current = null;
  worker?.terminate();
  worker = null;
  job.reject(new EngineTimeout(job.fn, job.deadline));
  // Packages the old worker had loaded are loaded during the new boot, before "ready".
  spawn([...loaded], []);
}

function pump() {
  if (current || !alive || !queue.length) return;
  const job = queue.shift()!;
  current = job;
  timer = setTimeout(() => {
    if (current === job) restart(job);
  }, job.deadline);
  const stall = stallNext;
  stallNext = 0;
  job.sent = performance.now();
  send({ type: "call", id: job.id, fn: job.fn, args: job.args, ...(stall ? { stall } : {}) });
}

function deadlineOf(fn: string, options?: CallOptions): number {
  if (options?.deadline !== undefined) return options.deadline;
  if (deadlineOverride !== null) return deadlineOverride;
  const base = DEADLINES_MS[fn as EngineFn] ?? DEFAULT_DEADLINE_MS;
  return imported.has(fn.split(".")[0]) ? base : 3 * base;
}

function enqueue(fn: string, args: Record<string, unknown>, deadline: number): Promise<unknown> {
  return new Promise((resolve, reject) => {
    queue.push({ id: nextId++, fn, args, deadline, resolve, reject });
    pump();
  });
}

/**
 * Load extra packages (e.g. trimesh) once the engine is ready; resolves when they are
 * importable. Each package is requested once per visit.
 */
export function need(packages: string[]): Promise<void> {
  const fresh = packages.filter((p) => !needed.has(p));
  for (const p of fresh) {
    let resolve!: () => void;
    let reject!: (e: Error) => void;
    const promise = new Promise<void>((res, rej) => ((resolve = res), (reject = rej)));
    promise.catch(() => {});
    needed.set(p, { promise, resolve, reject });
  }
  if (fresh.length) void ready.then(() => send({ type: "need", packages: fresh }), () => {});
  return Promise.all(packages.map((p) => needed.get(p)!.promise)).then(() => {});
}

/**
 * Call a registry function, typed by its name (engine-api.ts). Rejects with the engine's
 * message (e.g. "points: contains NaN or inf"), or an EngineTimeout past the deadline.
 */
export async function call<F extends EngineFn>(fn: F, ...rest: Rest<F>): Promise<Result<F>> {
  const [args, options] = rest;
  await ready;
  return (await enqueue(fn, (args ?? {}) as Record<string, unknown>, deadlineOf(fn, options))) as Result<F>;
}

/**
 * A channel where only the latest request counts (for drags): while one call is in
 * flight, newer requests replace each other, and answers to superseded requests are dropped.
 * `busy(true)` when a request starts from idle, `busy(false)` when the last one has landed
 * (a figure passes its frame's counter: `k.latest` in the kit).
 */
export function latest<F extends EngineFn>(fn: F, onResult: (v: Result<F>) => void, onError: (e: Error) => void, busy?: (on: boolean) => void) {
  let inFlight = false;
  let queued: Args<F> | null = null;
  let generation = 0;
  const run = (args: Args<F>) => {
    if (!inFlight) busy?.(true);
    inFlight = true;
    const gen = ++generation;
    (call as (fn: F, args: Args<F>) => Promise<Result<F>>)(fn, args)
      .then((v) => {
        if (gen === generation && queued === null) onResult(v);
      })
      .catch((e: Error) => {
        if (gen === generation && queued === null) onError(e);
      })
      .finally(() => {
        if (queued) {
          const next = queued;
          queued = null;
          run(next);
        } else {
          inFlight = false;
          busy?.(false);
        }
      });
  };
  return (args: Args<F>) => {
    if (inFlight) queued = args;
    else run(args);
  };
}

// --- test hook (see the header) ---------------------------------------------------------------
declare global {
  interface Window {
    casteljauTest?: {
      stallNext(ms: number): void;
      setDeadline(ms: number | null): void;
      starts(): number;
    };
  }
}
try {
  if (typeof window !== "undefined" && window.localStorage?.getItem("casteljau:test") === "1") {
    window.casteljauTest = {
      stallNext: (ms: number) => void (stallNext = ms),
      setDeadline: (ms: number | null) => void (deadlineOverride = ms),
      starts: () => metrics.workerStarts,
    };
  }
} catch {
  // storage blocked: no hook
}
