// The "BVH or octree?" figure of the spatial chapter (widgets/dynbench): a run on the smallest size
// completes, its counts equal the engine's called directly (window.casteljau.call) and the committed
// CPython answer (widgets/dynbench/cpython.json, same seed), with no main-thread task over 50 ms while
// it runs (PerformanceObserver longtask); Stop stops between steps; a newer setting supersedes a run;
// deep link; bad input refused with the last good state kept; keyboard. Goldens of the state before a
// run only (a finished run's times are measured, not deterministic): light and dark, 1280 px and 390 px
// phone, zh and en, and the static fallback without JavaScript.
import { expect, test, type Locator, type Page } from "@playwright/test";
import { allReady, goldens, settled, settledUrl } from "./helpers";
import { readFileSync } from "node:fs";
import { resolve } from "node:path";

const cpython = JSON.parse(readFileSync(resolve(__dirname, "../../widgets/dynbench/cpython.json"), "utf8"));
const TIMES = ["update_ms", "rebuild_ms", "ray_ms", "cull_ms"];
type Row = Record<string, number | string>;
const counts = (r: Row) => Object.fromEntries(Object.entries(r).filter(([k]) => !TIMES.includes(k) && k !== "sah_cost"));

const fig = (page: Page) => page.locator('[data-widget="dynbench"]').first();
const values = async (root: Locator) => JSON.parse((await root.locator(".cj-summary").getAttribute("data-values")) ?? "null");
const measureCalls = (page: Page) => page.evaluate(() => window.casteljau.metrics.calls["dynamic.measure"]?.length ?? 0);
/** Resolves once the engine worker has run everything sent before it (calls run one at a time). */
const drained = (page: Page) => page.evaluate(() => window.casteljau.call("dynamic.plan", {}).then(() => undefined));

test("a run on 500 objects: counts equal the engine's and CPython's, no long task, keyboard", async ({ page }) => {
  test.setTimeout(240_000);
  await page.goto("spatial/");
  await allReady(page);
  const root = fig(page);
  await root.getByRole("radio", { name: "500" }).click();
  await settled(root);
  let v = await values(root);
  expect([v.n, v.frames, v.seed, v.rays, v.status, v.done, v.rows]).toEqual([500, 10, 2, 1000, "idle", 0, []]);
  expect(v.plan.structures).toEqual(["strict", "loose", "refit", "rebuild"]);
  // Keyboard: focus Run (located before the watch starts: Playwright's own queries and polling run
  // on the page's main thread, so none run while it is watched).
  await root.getByRole("button", { name: "运行" }).focus();
  // Watch the main thread until the figure says the run is done (a MutationObserver in the page, not a
  // poll from the test): every task over 50 ms (Chromium's longtask threshold), and the figure's own
  // work (its "dynbench:work" measures: an answer handled, the layout it causes included).
  const watched = page.evaluate(() => new Promise<{ long: number[][]; work: number[][] }>((resolve) => {
    const long: number[][] = [];
    const work: number[][] = [];
    const fig = document.querySelector('[data-widget="dynbench"]')!;
    const since = performance.now();
    const end = () => {
      const run = fig.getAttribute("data-run");
      if (run !== "stopped" && run !== "done") return; // stopped: an engine error, reported below
      // The figure's measures from the performance timeline (the observer may start after the click's).
      work.splice(0, work.length, ...performance.getEntriesByName("dynbench:work").filter((e) => e.startTime >= since).map((e) => [e.startTime, e.duration]));
      obs.disconnect();
      resolve({ long, work });
    };
    const obs = new PerformanceObserver((list) => {
      for (const e of list.getEntries()) {
        if (e.entryType === "longtask") long.push([e.startTime, e.duration]);
      }
      end();
    });
    obs.observe({ entryTypes: ["longtask", "measure"] }); // a measure wakes end() when the run is over
  }));
  await page.keyboard.press("Enter");
  const { long, work } = await watched;
  await expect(root.locator(".cj-error")).toBeEmpty();
  await expect(root).toHaveAttribute("data-run", "done");
  // The figure's work: (the click,) four answers and the end of the run, none of it a long task.
  expect(work.length).toBeGreaterThanOrEqual(5);
  // Every long task is logged (the machine is shared: most are not the figure's), then judged.
  console.log(`dynbench run: figure work ${work.map(([, d]) => d.toFixed(1)).join(", ")} ms (layout included); long tasks ${JSON.stringify(long.map(([, d]) => Math.round(d)))}`);
  const overlapping = long.filter(([s, d]) => work.some(([ws, wd]) => s < ws + wd && ws < s + d));
  expect(overlapping).toEqual([]);
  for (const [, d] of work) expect(d).toBeLessThan(50);
  v = await values(root);
  expect(v.done).toBe(4);
  expect(v.rows.map((r: Row) => r.structure)).toEqual(["strict", "loose", "refit", "rebuild"]);
  // The committed CPython answer for the same seed: the same counts, exactly.
  const ref: Row[] = cpython.runs["500"];
  for (let i = 0; i < 4; i++) {
    expect(counts(v.rows[i])).toEqual(counts(ref[i]));
    expect(v.rows[i].sah_cost).toBeCloseTo(ref[i].sah_cost as number, 9);
  }
  // The engine called directly in the page: the same counts again.
  const direct = (await page.evaluate(() => window.casteljau.call("dynamic.measure", { structure: "strict", n: 500, frames: 10, seed: 2, rays: 1000 }))) as unknown as Row;
  expect(counts(v.rows[0])).toEqual(counts(direct));
  // The table shows every row's counts; the ratios come from the engine (dynamic.compare).
  await expect(root.locator('.cj-live tr[data-structure="loose"] td').nth(4)).toHaveText("0"); // depth changes
  expect(v.ratio).toHaveLength(8);
  for (const r of v.ratio) expect(r).toBeGreaterThan(0);
  console.log(`dynbench 500 in the browser: ${v.rows.map((r: Row) => `${r.structure} update ${(r.update_ms as number).toFixed(2)} ms, rebuild ${(r.rebuild_ms as number).toFixed(2)} ms, rays ${(r.ray_ms as number).toFixed(1)} ms`).join("; ")}; browser/CPython ${v.ratio.map((x: number) => x.toFixed(2)).join(", ")}`);
});

test("Stop stops between steps; a new setting supersedes a run", async ({ page }) => {
  test.setTimeout(240_000);
  await page.goto("spatial/");
  await allReady(page);
  const root = fig(page);
  await settled(root);
  const before = await measureCalls(page);
  // 10,000 objects: each step takes seconds in Pyodide, so Stop lands while a step is in flight.
  await root.getByRole("radio", { name: "10000" }).click();
  await settled(root);
  await root.getByRole("button", { name: "运行" }).click();
  await expect(root).toHaveAttribute("data-run", "running");
  await root.getByRole("button", { name: "停止" }).click();
  await expect(root).toHaveAttribute("data-run", "stopped");
  const atStop = await values(root);
  expect(atStop.done).toBeLessThan(4);
  await drained(page); // the step in flight has finished
  const calls = await measureCalls(page);
  expect(calls - before).toBe(atStop.done + 1); // the steps done and the one in flight, nothing after Stop
  await drained(page);
  let v = await values(root);
  expect([v.status, v.done, v.rows.length]).toEqual(["stopped", atStop.done, atStop.done]);
  expect(await measureCalls(page)).toBe(calls);
  await expect(root.getByRole("button", { name: "停止" })).toBeDisabled();
  // A new run, then a new size while it runs: the run is dropped, the figure shows the new scene idle.
  await root.getByRole("button", { name: "运行" }).click();
  await expect(root).toHaveAttribute("data-run", "running");
  await root.getByRole("radio", { name: "500" }).click();
  await settled(root);
  await drained(page);
  v = await values(root);
  expect([v.n, v.status, v.done, v.rows]).toEqual([500, "idle", 0, []]);
  expect(await measureCalls(page)).toBe(calls + 1); // the new run's first step only
});

test("deep link, bad input and the keyboard on the fields", async ({ page }) => {
  test.setTimeout(180_000);
  await page.goto("spatial/?dynbench=500~3~7");
  await allReady(page);
  const root = fig(page);
  await settled(root);
  let v = await values(root);
  expect([v.n, v.frames, v.seed, v.plan.n, v.plan.frames, v.plan.seed]).toEqual([500, 3, 7, 500, 3, 7]);
  await expect(root.getByRole("radio", { name: "500" })).toHaveAttribute("aria-checked", "true");
  // Keyboard: the frames slider steps with the arrows (Shift: 3).
  const frames = root.getByRole("slider", { name: "帧数" });
  await frames.focus();
  await page.keyboard.press("Shift+ArrowRight");
  await settled(root);
  expect((await values(root)).frames).toBe(6);
  // A seed the engine refuses: its message, the last good state kept.
  const seed = root.getByRole("spinbutton", { name: "随机种子" });
  const state = await root.getAttribute("data-state");
  await seed.fill("-4");
  await seed.press("Enter");
  await expect(root.locator(".cj-error")).toContainText("seed");
  await settled(root);
  expect(await root.getAttribute("data-state")).toBe(state);
  // Round trip of the current state.
  const url = await settledUrl(page, "dynbench");
  expect(new URL(url).searchParams.get("dynbench")).toBe("500~6~7");
  await page.goto(url);
  await allReady(page);
  await settled(fig(page));
  v = await values(fig(page));
  expect([v.n, v.frames, v.seed]).toEqual([500, 6, 7]);
  // A link the engine refuses (11 frames): the default state and a message.
  await page.goto("spatial/?dynbench=2000~11~2");
  await allReady(page);
  await settled(fig(page));
  v = await values(fig(page));
  expect([v.n, v.frames, v.seed]).toEqual([2000, 10, 2]);
  await expect(fig(page).locator(".cj-error")).not.toBeEmpty();
});

// --- goldens -----------------------------------------------------------------------------------
// Before a run only: its times are CPython's, from the committed cpython.json (re-shoot them when
// npm run bench rewrites it); a finished run's times are measured in the browser and differ each run.
// before a run (the CPython times come from the committed cpython.json; re-shoot when npm run bench rewrites it)
goldens({ chapter: "spatial", widget: "dynbench", check: (_page, root) => settled(root) });
