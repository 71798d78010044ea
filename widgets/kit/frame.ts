// The frame every figure shares: the live container beside the static fallback, the boot
// progress line, the error line, the aria-live summary, the deep link (state in the URL,
// coalesced, clean until the reader changes the figure), "copy link" and `data-ready`.
import * as engine from "../runtime/engine";
import { metrics } from "../runtime/metrics";
import { el } from "./dom";
import { kt } from "./i18n";

export interface Frame {
  root: HTMLElement;
  /** Container for the widget's interactive DOM (hidden until `live()` is called). */
  body: HTMLElement;
  /** Toolbar where the widget puts its controls. */
  controls: HTMLElement;
  /** Unique id of this figure on the page; its URL parameter name. */
  id: string;
  /** The state saved in the URL for this figure, if any. */
  urlState(): string | null;
  /** Save the state: `data-state` at once, the URL (replaceState) within URL_INTERVAL ms. */
  saveState(state: string): void;
  /** The link's state was refused: drop it from the URL; the figure continues as if opened without it. */
  forgetLink(): void;
  /**
   * One more (`true`) or one fewer (`false`) engine answer this figure waits for: its state's
   * request and any `k.latest` channel's (a gizmo drag asks the engine for angles before it sets
   * them). `aria-busy="true"` while the count is above 0: assistive tech holds the summary, tests wait.
   */
  busy(on: boolean): void;
  /** Show an engine error ("Input rejected: ..."); the widget keeps its last good state. null clears. */
  showError(message: string | null): void;
  /** Show a sentence beside the figure as it is (no prefix); `data-error` gets `detail`. */
  showNotice(text: string, detail: string): void;
  /** Text summary for screen readers and tests (aria-live); `values` go to its data-values as JSON. */
  summarize(text: string, values?: unknown): void;
  /** Swap the fallback for the live figure and set data-ready. */
  live(): void;
  /** Boot failed: keep the fallback and say so in a sentence. */
  failed(message: string): void;
  /** Called when the page navigates away (instant navigation). */
  onDispose(fn: () => void): void;
  dispose(): void;
}

/** Minimum time between two URL updates of one figure, in ms. */
const URL_INTERVAL = 350;
/** The spoken summary follows the state this long after its last change (drags make one per frame). */
const SUMMARY_DELAY = 200;

export function createFrame(root: HTMLElement, name: string, index: number, label: string): Frame {
  const id = root.dataset.id || `${name}${index ? `-${index + 1}` : ""}`;
  root.dataset.id = id; // the figure's key in the URL's query
  root.setAttribute("role", "group");
  root.setAttribute("aria-label", label);
  root.removeAttribute("data-ready");
  root.removeAttribute("data-error");
  const progress = el("p", { class: "cj-progress", role: "status", "aria-live": "polite" });
  const error = el("p", { class: "cj-error", role: "alert", hidden: "" });
  const body = el("div", { class: "cj-live" });
  const controls = el("div", { class: "cj-controls" });
  const summary = el("p", { class: "cj-summary cj-sr", "aria-live": "polite" });
  const copy = el("button", { type: "button", class: "cj-copy" }, kt("copy.link"));
  controls.append(copy);
  body.append(controls, summary);
  root.append(progress, body, error);
  const disposers: (() => void)[] = [];

  disposers.push(
    engine.onProgress((step, detail) => {
      if (step === "ready") progress.hidden = true;
      else if (step === "error") frame.failed(detail ?? "");
      else if (!root.dataset.ready) {
        progress.hidden = false;
        progress.textContent = kt(`step.${step}`);
      }
    }),
  );

  // The URL follows the state at most every URL_INTERVAL ms, the last state always landing:
  // browsers cap history changes (Safari: 100 per 30 s, then SecurityError; Chrome: 200 per
  // 10 s, then ignored), and a drag makes one state per frame.
  let openedWith = new URLSearchParams(location.search).get(id);
  let defaultState: string | null | undefined; // the first saved state when opened without one
  let urlPending: string | null = null;
  let urlTimer = 0;
  let urlWritten = -Infinity;
  function writeQuery(params: URLSearchParams) {
    // Keep the state readable: "~" and "," need no escaping in a query string.
    const query = [...params].map(([k, v]) => `${encodeURIComponent(k)}=${encodeURIComponent(v).replace(/%2C/g, ",").replace(/%7E/gi, "~")}`);
    history.replaceState(history.state, "", `${location.pathname}${query.length ? "?" : ""}${query.join("&")}${location.hash}`);
  }
  function writeUrl() {
    urlTimer = 0;
    if (urlPending === null) return;
    const params = new URLSearchParams(location.search);
    if (urlPending === defaultState) params.delete(id);
    else params.set(id, urlPending);
    urlPending = null;
    urlWritten = performance.now();
    writeQuery(params);
  }
  function flushUrl() {
    if (urlTimer) window.clearTimeout(urlTimer);
    writeUrl();
  }
  disposers.push(() => {
    // Leaving the page (instant navigation): never write this page's state into the next URL.
    if (urlTimer) window.clearTimeout(urlTimer);
    urlTimer = 0;
    urlPending = null;
  });

  copy.addEventListener("click", async () => {
    flushUrl();
    try {
      await navigator.clipboard.writeText(location.href);
      copy.textContent = kt("copy.done");
    } catch {
      copy.textContent = kt("copy.manual");
    }
    setTimeout(() => (copy.textContent = kt("copy.link")), 2000);
  });

  let summaryTimer = 0;
  let waiting = 0;
  const frame: Frame = {
    root,
    body,
    controls,
    id,
    urlState: () => new URLSearchParams(location.search).get(id),
    saveState(state) {
      root.dataset.state = state;
      // A page opened without this figure's state keeps a clean URL until the reader
      // changes the figure (and again when it returns to the default).
      if (defaultState === undefined) {
        defaultState = openedWith === null ? state : null;
        if (defaultState !== null) return;
      }
      urlPending = state;
      if (urlTimer) return;
      const wait = urlWritten + URL_INTERVAL - performance.now();
      if (wait <= 0) writeUrl();
      else urlTimer = window.setTimeout(writeUrl, wait);
    },
    forgetLink() {
      openedWith = null;
      defaultState = undefined;
      urlPending = null;
      const params = new URLSearchParams(location.search);
      if (params.has(id)) {
        params.delete(id);
        writeQuery(params);
      }
    },
    busy(on) {
      waiting = Math.max(0, waiting + (on ? 1 : -1));
      if (waiting) root.setAttribute("aria-busy", "true");
      else root.removeAttribute("aria-busy");
    },
    showError(message) {
      if (message === null) {
        error.hidden = true;
        error.textContent = "";
        root.removeAttribute("data-error");
      } else frame.showNotice(kt("error.prefix") + message, message);
    },
    showNotice(text, detail) {
      error.hidden = false;
      error.textContent = text;
      root.dataset.error = detail;
    },
    summarize(text, values) {
      if (values !== undefined) summary.dataset.values = JSON.stringify(values);
      window.clearTimeout(summaryTimer);
      summaryTimer = window.setTimeout(() => (summary.textContent = text), summary.textContent ? SUMMARY_DELAY : 0);
    },
    live() {
      metrics.interactiveAt[id] ??= performance.now();
      root.classList.add("cj-is-live");
      progress.hidden = true;
      root.dataset.ready = "true";
    },
    failed(message) {
      root.classList.remove("cj-is-live");
      progress.hidden = false;
      progress.classList.add("cj-failed");
      progress.setAttribute("role", "alert");
      progress.textContent = kt("step.error", { msg: message });
      root.dataset.error = message;
    },
    onDispose: (fn) => disposers.push(fn),
    dispose() {
      window.clearTimeout(summaryTimer);
      for (const d of disposers.splice(0)) d();
    },
  };
  return frame;
}
