// The Bezier chapter's issue-17 figures (bezier-join: C0, G1 and C1 at a join; bezier-speed: arc length and uniform speed; bezier-shape:
// inflections, cusps, loops and bounding boxes): each control changes the engine-reported state
// (the summary's data-values, cross-checked with window.casteljau.call), deep links round-trip,
// keyboard paths work, bad input keeps the last good state or opens the default with a message;
// goldens of both figures (default state; light and dark; 1280 px and 390 px phone; static
// fallback without JavaScript), configured as visual.spec.ts configures the Bezier ones.
import { expect, test, type Locator, type Page } from "@playwright/test";
import { allDrawn, allReady, alone, GOLDEN_DEVICES, latencies, settledUrl } from "./helpers";

const fig = (page: Page, id: string) => page.locator(`[data-widget="${id}"]`).first();
const values = async (root: Locator) => JSON.parse((await root.locator(".cj-summary").getAttribute("data-values")) ?? "null");
const close = (a: number[], b: number[], eps = 1e-9) => a.length === b.length && a.every((v, i) => Math.abs(v - b[i]) <= eps);
const SPEED_DEFAULT = [[0.1, 0.1], [0.3, 0.9], [0.7, 0.9], [0.9, 0.1]];

test("joining: G1 by default; h1 = 2 makes it C1; Q1 lifted by a key breaks G1; P2 on S is a zero handle; bad h1", async ({ page }) => {
  test.setTimeout(180_000); // two page loads
  await page.goto("bezier/");
  await allReady(page);
  const root = fig(page, "bezier-join");
  let v = await values(root);
  expect([v.c0, v.g1, v.c1]).toEqual([true, true, false]);
  expect(v.speed_ratio).toBeCloseTo(2, 12);
  // h1 = 2 by typing: C1 holds (the handle ratio equals the interval ratio).
  const exact = root.getByRole("spinbutton", { name: "h₁ =" });
  await exact.fill("2");
  await exact.press("Enter");
  await expect.poll(async () => (await values(root)).c1).toBe(true);
  expect((await values(root)).speed_ratio).toBeCloseTo(1, 12);
  // Keyboard: Q1 up by 0.01 bends the join: G1 fails, with the engine's angle.
  await root.locator(".cj-live .cj-handle").nth(4).focus();
  await page.keyboard.press("ArrowUp");
  await expect(root).toHaveAttribute("data-state", /^0\.05,0\.15,0\.12,0\.55,0\.35,0\.6,0\.5,0\.6,0\.8,0\.61,/);
  await expect.poll(async () => (await values(root)).g1).toBe(false);
  v = await values(root);
  const pts = [[0.05, 0.15], [0.12, 0.55], [0.35, 0.6], [0.5, 0.6], [0.8, 0.61], [0.95, 0.45], [0.75, 0.1]];
  const engine = await page.evaluate((p) => window.casteljau.call<{ angle_deg: number; tangent_out: Float64Array }>("bezier.join_figure", { points: p, intervals: [1, 2], samples: 96 }), pts);
  expect(v.angle_deg).toBeCloseTo(engine.angle_deg, 12);
  expect(close(v.tangent_out, Array.from(engine.tangent_out))).toBe(true);
  await expect(root.locator(".cj-live .cj-join-status .cj-no")).toHaveCount(2);
  // Bad input: h1 = 0 is refused by the engine (intervals must be positive); the last good state stays.
  const good = await root.getAttribute("data-state");
  await exact.fill("0");
  await exact.press("Enter");
  await expect(root).toHaveAttribute("data-error", /intervals: values must lie in/);
  expect(await root.getAttribute("data-state")).toBe(good);
  // Deep link: P2 on S, a zero-length handle.
  await page.goto("bezier/?bezier-join=0.05,0.15,0.12,0.55,0.5,0.6,0.5,0.6,0.8,0.6,0.95,0.45,0.75,0.1~1");
  await allReady(page);
  v = await values(fig(page, "bezier-join"));
  expect([v.zero_handle, v.g1, v.c1]).toEqual([true, false, false]);
});

test("arc length: u, marks and a dragged point change the engine's answer; keyboard, deep link and bad input", async ({ page }) => {
  test.setTimeout(180_000); // two page loads: Pyodide boots twice (about 30 s each on the shared 2-core machine)
  await page.goto("bezier/");
  await allReady(page);
  const root = fig(page, "bezier-speed");
  let v = await values(root);
  // Default: the chapter's numbers (tests/engine/test_bezier_shape_length.py recomputes them).
  expect(v.marks).toBe(11);
  expect(v.length).toBeCloseTo(1.5266665210009551, 12);
  expect(v.step_ratio).toBeCloseTo(2.41, 2);
  expect(v.t_of_u).toBeCloseTo(0.183, 3);
  expect(v.steps_by_length.every((s: number) => Math.abs(s - 0.1) < 1e-12)).toBe(true);
  // Keyboard: the u slider steps by 0.01, the marks slider by 5 with Shift.
  const u = root.getByRole("slider", { name: /u/ });
  await u.focus();
  await page.keyboard.press("ArrowRight");
  await expect.poll(async () => (await values(root)).u).toBe(0.26);
  const marks = root.getByRole("slider", { name: /刻度数/ });
  await marks.focus();
  await page.keyboard.press("Shift+ArrowRight");
  await expect.poll(async () => (await values(root)).marks).toBe(16);
  v = await values(root);
  expect(v.steps_by_length).toHaveLength(15);
  // Move P1 with the keyboard: the length and t(u) change as the engine says.
  await root.locator(".cj-live .cj-handle").nth(1).focus();
  await page.keyboard.press("Shift+ArrowRight");
  await expect(root).toHaveAttribute("data-state", /^0\.1,0\.1,0\.35,0\.9,/);
  await expect.poll(async () => (await values(root)).length).not.toBeCloseTo(v.length, 6);
  v = await values(root);
  const points = [[0.1, 0.1], [0.35, 0.9], [0.7, 0.9], [0.9, 0.1]];
  const engine = await page.evaluate((p) => window.casteljau.call<{ length: number; t_of_u: number; steps_by_t: Float64Array }>("bezier.speed_figure", { points: p, u: 0.26, marks: 16, samples: 160 }), points);
  expect(v.length).toBeCloseTo(engine.length, 12);
  expect(v.t_of_u).toBeCloseTo(engine.t_of_u, 12);
  expect(close(v.steps_by_t, Array.from(engine.steps_by_t))).toBe(true);
  const lat = await latencies(page, "bezier-speed");
  console.log("bezier-speed latency (ms)", JSON.stringify(lat));
  for (const ms of lat) expect(ms).toBeGreaterThan(0);
  // Deep link round trip.
  const url = await settledUrl(page, "bezier-speed");
  expect(new URL(url).searchParams.get("bezier-speed")).toBe("0.1,0.1,0.35,0.9,0.7,0.9,0.9,0.1~0.26~16");
  await page.goto(url);
  await allReady(page);
  const r2 = fig(page, "bezier-speed");
  await expect.poll(async () => (await values(r2)).marks).toBe(16);
  expect((await values(r2)).length).toBeCloseTo(v.length, 12);
  // Bad input: u = 2 is refused by the engine; the last good picture stays.
  const good = await r2.getAttribute("data-state");
  const exact = r2.getByRole("spinbutton", { name: "u =" });
  await exact.fill("2");
  await exact.press("Enter");
  await expect(r2).toHaveAttribute("data-error", /u: must be in \[0, 1\]/);
  await expect(r2.locator(".cj-error")).toBeVisible();
  expect(await r2.getAttribute("data-state")).toBe(good);
  expect((await values(r2)).u).toBe(0.26);
});

test("arc length: a link to a curve of length 0 is refused and the default opens with the engine's message", async ({ page }) => {
  await page.goto("bezier/?bezier-speed=0.5,0.5,0.5,0.5,0.5,0.5,0.5,0.5~0.25~11");
  await allReady(page);
  const root = fig(page, "bezier-speed");
  await expect(root).toHaveAttribute("data-error", /points: the curve has length 0/);
  const v = await values(root);
  expect(v.length).toBeCloseTo(1.5266665210009551, 12);
  expect(await root.locator(".cj-live .cj-handle").evaluateAll((hs) => hs.map((h) => [Number(h.getAttribute("cx")), Number(h.getAttribute("cy"))]))).toEqual(SPEED_DEFAULT);
});

test("curve shape: a loop by default, a cusp by deep link, an arch after a key press; the boxes toggle", async ({ page }) => {
  test.setTimeout(180_000); // two page loads: Pyodide boots twice (about 30 s each on the shared 2-core machine)
  await page.goto("bezier/?bezier-shape=0.4,0.2,0.4,0.5,0.7,0.5,0.1,0.2~1");
  await allReady(page);
  const root = fig(page, "bezier-shape");
  let v = await values(root);
  expect(v.kind).toBe("cusp");
  expect(v.cusp).toBeCloseTo(0.5, 12);
  expect(close(v.canonical, [-1, 0], 1e-12)).toBe(true);
  await expect(root.locator("span.cj-kind")).toHaveText("形状：尖点");
  await expect(root.locator(".cj-live circle.cj-feature")).toHaveCount(1);
  // Keyboard: P3 one step to the right moves the canonical point off the cusp parabola, below it: an arch or a loop.
  await root.locator(".cj-live .cj-handle").nth(3).focus();
  await page.keyboard.press("ArrowRight");
  await expect(root).toHaveAttribute("data-state", /^0\.4,0\.2,0\.4,0\.5,0\.7,0\.5,0\.11,0\.2~1$/);
  await expect.poll(async () => (await values(root)).kind).not.toBe("cusp");
  v = await values(root);
  const engine = await page.evaluate(() => window.casteljau.call<{ kind: string; loop: Float64Array; canonical: Float64Array; bbox: Float64Array }>("bezier.shape_figure", { points: [[0.4, 0.2], [0.4, 0.5], [0.7, 0.5], [0.11, 0.2]], samples: 200 }));
  expect(v.kind).toBe(engine.kind);
  expect(close(v.loop, Array.from(engine.loop))).toBe(true);
  expect(close(v.canonical, Array.from(engine.canonical))).toBe(true);
  expect(close(v.bbox, Array.from(engine.bbox))).toBe(true);
  // No cusp: Python's None arrives in the page as null (engine-api.ts types it `number | null`), not undefined.
  expect(await page.evaluate(() => window.casteljau.call("bezier.shape_figure", { points: [[0.4, 0.2], [0.4, 0.5], [0.7, 0.5], [0.11, 0.2]], samples: 200 }).then((r) => [r.cusp === null, r.cusp_point === null]))).toEqual([true, true]);
  // The boxes check box hides both boxes and changes the state (URL), not the engine's values.
  await expect(root.locator(".cj-live rect.cj-bbox")).toBeVisible();
  await root.getByRole("checkbox", { name: "显示包围盒" }).uncheck();
  await expect(root).toHaveAttribute("data-state", /~0$/);
  await expect(root.locator(".cj-live rect.cj-bbox")).toBeHidden();
  const url = await settledUrl(page, "bezier-shape");
  await page.goto(url);
  await allReady(page);
  const r2 = fig(page, "bezier-shape");
  await expect.poll(async () => (await values(r2)).kind).toBe(v.kind);
  await expect(r2.locator(".cj-live rect.cj-bbox")).toBeHidden();
  await expect(r2.getByRole("checkbox", { name: "显示包围盒" })).not.toBeChecked();
});

test("curve shape: the default loop, its numbers, and a broken link", async ({ page }) => {
  await page.goto("bezier/?bezier-shape=0.1,0.2~1");
  await allReady(page);
  const root = fig(page, "bezier-shape");
  await expect(root).toHaveAttribute("data-error", /not a valid figure state/);
  const v = await values(root);
  expect(v.kind).toBe("loop");
  expect(v.loop).toHaveLength(2);
  expect(v.bbox_area / v.hull_box_area).toBeCloseTo(0.25, 2);
  await expect(root.locator("span.cj-kind")).toHaveText("形状：自交环");
  // The engine refuses a curve that is not a planar cubic, naming the argument.
  const refused = await page.evaluate(() => window.casteljau.call("bezier.shape_figure", { points: [[0, 0], [1, 1], [2, 0]] }).then(() => "", (e: Error) => e.message));
  expect(refused).toMatch(/points: expected shape \(4, 2\)/);
});

// --- goldens -----------------------------------------------------------------------------------
// bezier-circle (the quarter circle, tested in bezier-circle.spec.ts) is shot here with the others.
const FIGURES = ["bezier-join", "bezier-speed", "bezier-shape", "bezier-circle"];
// Each figure is shot alone (helpers.ts alone(), as visual.spec.ts shoots the Bezier figures).
for (const [device, options] of Object.entries(GOLDEN_DEVICES)) {
  for (const scheme of ["light", "dark"] as const) {
    test.describe(`goldens ${device}, ${scheme}`, () => {
      test.use({ ...options, colorScheme: scheme });
      for (const [lang, path] of Object.entries({ zh: "bezier/", en: "en/bezier/" })) {
        // English: desktop light only (the figures' strings; layout is the same as zh's).
        if (lang === "en" && (device !== "desktop" || scheme !== "light")) continue;
        test(`live issue-17 figures of /${path}`, async ({ page }) => {
          await page.goto(path);
          await allDrawn(page);
          for (const id of FIGURES) {
            await alone(page, id);
            await expect(fig(page, id)).toHaveScreenshot(`${id}-${lang}-${device}-${scheme}.png`);
          }
        });
      }
    });
  }
  test.describe(`goldens ${device}, without JavaScript`, () => {
    test.use({ ...options, isMobile: false, javaScriptEnabled: false });
    test("static issue-17 fallbacks of /bezier/", async ({ page }) => {
      await page.goto("bezier/");
      await page.evaluate(() => document.fonts.ready.then(() => undefined));
      for (const id of FIGURES) {
        await alone(page, id);
        await expect(fig(page, id).locator(".cj-fallback")).toBeVisible();
        await expect(fig(page, id)).toHaveScreenshot(`${id}-zh-${device}-fallback.png`);
      }
    });
  });
}
