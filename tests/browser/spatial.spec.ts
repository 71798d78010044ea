// The spatial data structures chapter's figure (bvh2d): each control changes the engine-reported
// state (the summary's data-values, cross-checked with window.casteljau.call), mouse and keyboard
// drags, deep-link round trip, bad input keeps the last good state, input-to-DOM latency logged;
// goldens (default state; light and dark; 1280 px and 390 px phone; static fallback without
// JavaScript), configured as visual.spec.ts configures the Bezier ones.
import { expect, test, type Locator, type Page } from "@playwright/test";
import { allDrawn, allReady, alone, GOLDEN_DEVICES, settledUrl } from "./helpers";
import { readFileSync } from "node:fs";
import { resolve } from "node:path";

const spec = JSON.parse(readFileSync(resolve(__dirname, "../../widgets/bvh2d/spec.json"), "utf8"));

const fig = (page: Page) => page.locator('[data-widget="bvh2d"]').first();
const values = async (root: Locator) => JSON.parse((await root.locator(".cj-summary").getAttribute("data-values")) ?? "null");
const indices = (a: ArrayLike<number>) => Array.from(a).flatMap((v, i) => (v ? [i] : []));
type Explorer = { n_nodes: number; nodes_visited: number; bounds_tests: number; primitive_tests: number; hit_index: number; visited: Uint8Array; tested: Uint8Array; sah_cost: number };
const engine = (page: Page, args: Record<string, unknown>) =>
  page.evaluate((a) => window.casteljau.call<Explorer>("bvh.explorer", a), { half: spec.view.half, reach: spec.view.reach, ...args });

test("builder, leaf size, depth, scenes and boxes change the engine's tree and the ray's path", async ({ page }) => {
  test.setTimeout(180_000); // two page loads: Pyodide boots twice (30 s or more each on the shared 2-core machine)
  await page.goto("spatial/");
  await allReady(page);
  const root = fig(page);
  let v = await values(root);
  // Default (docs/spatial.md): SAH, 12 boxes, 23 nodes; the ray visits 4 nodes, 7 box tests, 1 exact test, hits box 3.
  expect([v.method, v.n, v.n_nodes, v.depth_max]).toEqual(["sah", 12, 23, 4]);
  expect([v.nodes_visited, v.bounds_tests, v.primitive_tests, v.brute_force_tests, v.hit_index]).toEqual([4, 7, 1, 12, 3]);
  expect(v.tested).toEqual([3]);
  await expect(root.locator(".cj-live rect.cj-prim")).toHaveCount(12);
  await expect(root.locator(".cj-live rect.cj-prim.cj-hit")).toHaveCount(1);
  await expect(root.locator(".cj-live rect.cj-node.cj-visited")).toHaveCount(v.visited.filter((i: number) => v.shown.includes(i)).length);
  await expect(root.locator(".cj-live circle.cj-tnode.cj-visited")).toHaveCount(4);
  const e0 = await engine(page, { centres: spec.fields.centres.default, ray: spec.fields.ray.default });
  expect(indices(e0.visited)).toEqual(v.visited);
  // Builder: median visits 5 nodes (9 box tests) for the same hit.
  await root.getByRole("radio", { name: "中位数" }).click();
  await expect.poll(async () => (await values(root)).method).toBe("median");
  v = await values(root);
  expect([v.nodes_visited, v.bounds_tests, v.hit_index]).toEqual([5, 9, 3]);
  const e1 = await engine(page, { centres: spec.fields.centres.default, ray: spec.fields.ray.default, method: "median" });
  expect([e1.nodes_visited, e1.bounds_tests]).toEqual([v.nodes_visited, v.bounds_tests]);
  expect(indices(e1.visited)).toEqual(v.visited);
  expect(v.sah_cost).toBeCloseTo(e1.sah_cost, 12);
  // Depth slider by keyboard: Shift steps by 3; every node of the 4-deep tree is drawn at depth 5.
  const depth = root.getByRole("slider", { name: "显示到第几层" });
  await depth.focus();
  await page.keyboard.press("Shift+ArrowRight");
  await expect.poll(async () => (await values(root)).depth).toBe(5);
  v = await values(root);
  expect(v.shown).toHaveLength(v.n_nodes);
  await expect(root.locator(".cj-live rect.cj-node")).toHaveCount(v.n_nodes);
  // Leaf size 4: 7 nodes.
  await root.getByRole("radio", { name: "SAH" }).click();
  const leaf = root.getByRole("slider", { name: "叶内最多图元数" });
  await leaf.fill("4");
  await expect.poll(async () => (await values(root)).n_nodes).toBe(7);
  v = await values(root);
  expect([v.leaf, v.nodes_visited, v.primitive_tests]).toEqual([4, 3, 2]);
  await leaf.fill("1");
  // Scene buttons: the crowded corner; SAH's root rejects the ray at once.
  await root.getByRole("button", { name: "场景：挤在角落" }).click();
  await expect.poll(async () => (await values(root)).n).toBe(10);
  v = await values(root);
  expect([v.n_nodes, v.nodes_visited, v.bounds_tests, v.hit]).toEqual([19, 1, 3, false]);
  expect(v.sah_cost).toBeCloseTo(3.6467391304347823, 12);
  expect(v.sah_cost_median).toBeCloseTo(5.543478260869565, 12);
  // Random: the engine's scatter with the next seed, same number of boxes.
  await root.getByRole("button", { name: "场景：随机" }).click();
  const scattered = await page.evaluate(() => window.casteljau.call<Float64Array>("bvh.scatter", { n: 10, seed: 1 }));
  const expected = Array.from(scattered).map(String).join(",");
  await expect(root).toHaveAttribute("data-state", new RegExp(`^${expected.replace(/\./g, "\\.")}~`));
  expect((await values(root)).n).toBe(10);
  // Add and remove boxes.
  await root.getByRole("button", { name: "添加盒子" }).click();
  await expect.poll(async () => (await values(root)).n).toBe(11);
  await expect(root.locator(".cj-live rect.cj-prim")).toHaveCount(11);
  for (let i = 0; i < 9; i++) await root.getByRole("button", { name: "删除盒子" }).click();
  await expect.poll(async () => (await values(root)).n).toBe(2);
  await expect(root.getByRole("button", { name: "删除盒子" })).toBeDisabled();
  v = await values(root);
  expect(v.n_nodes).toBe(3);
  // Input-to-DOM latency (window.casteljau.metrics): ten keyboard moves of box 0, each awaited.
  await page.goto("spatial/");
  await allReady(page);
  const box = fig(page).locator(".cj-live .cj-handles").first().locator(".cj-handle").first();
  await box.focus();
  for (let i = 1; i <= 10; i++) {
    await page.keyboard.press("ArrowUp");
    await expect(fig(page)).toHaveAttribute("data-state", new RegExp(`^0\\.12,${String(Math.round(20 + i) / 100).replace(".", "\\.")},`));
  }
  const m = await page.evaluate(() => window.casteljau.metrics);
  const drawn = (m.drawn["bvh2d"] ?? []).slice().sort((a, b) => a - b);
  console.log("bvh2d input-to-DOM ms", JSON.stringify({ n: drawn.length, median: drawn[Math.floor(drawn.length / 2)], all: drawn.map((x) => Math.round(x)) }));
  expect(drawn.length).toBeGreaterThanOrEqual(10);
});

test("a coincident ray is refused and the last good state kept; boxes and the ray move by keyboard and mouse; the deep link restores the figure", async ({ page }) => {
  test.setTimeout(180_000); // two page loads, as above
  await page.goto("spatial/");
  await allReady(page);
  // Bad input: the ray's two points on top of each other; the engine refuses, the last good state stays.
  const r3 = fig(page);
  const good = await r3.getAttribute("data-state");
  const o = r3.locator(".cj-live .cj-handles").nth(1).locator(".cj-handle").first();
  await o.focus();
  // O (0.04, 0.96) onto D (0.5, 0.55): 9 big steps and 1 small step right, 8 big steps down, then 1 small step down.
  for (let i = 0; i < 9; i++) await page.keyboard.press("Shift+ArrowRight");
  await page.keyboard.press("ArrowRight");
  for (let i = 0; i < 8; i++) await page.keyboard.press("Shift+ArrowDown");
  await expect(r3).toHaveAttribute("data-state", /~0\.5,0\.56,0\.5,0\.55~/);
  await page.keyboard.press("ArrowDown");
  await expect(r3).toHaveAttribute("data-error", /ray: its two points coincide/);
  await expect(r3.locator(".cj-error")).toBeVisible();
  // The last good state and its picture stay: the summary is the engine's answer for O = (0.5, 0.56).
  await expect(r3).toHaveAttribute("data-state", /~0\.5,0\.56,0\.5,0\.55~/);
  expect(good).not.toBe(await r3.getAttribute("data-state"));
  const lv = await values(r3);
  const le = await engine(page, { centres: spec.fields.centres.default, ray: [[0.5, 0.56], [0.5, 0.55]] });
  expect([lv.nodes_visited, lv.bounds_tests, lv.hit_index]).toEqual([le.nodes_visited, le.bounds_tests, le.hit_index]);
  // The next good move clears the message.
  await page.keyboard.press("Shift+ArrowLeft");
  await expect(r3).not.toHaveAttribute("data-error", /./);
  await expect(r3.locator(".cj-error")).toBeHidden();
  const root = r3;
  const before = await values(root);
  // Keyboard: box 3 (the one hit) moves right by a big step and down; the engine's answer follows.
  const box3 = root.locator(".cj-live .cj-handles").first().locator(".cj-handle").nth(3);
  await box3.focus();
  await page.keyboard.press("Shift+ArrowRight");
  await page.keyboard.press("ArrowDown");
  await expect(root).toHaveAttribute("data-state", /^0\.12,0\.2,0\.2,0\.1,0\.27,0\.3,0\.19,0\.79,/);
  // Mouse: drag the ray's direction point D.
  const d = root.locator(".cj-live .cj-handles").nth(1).locator(".cj-handle").nth(1);
  await d.scrollIntoViewIfNeeded();
  const b = (await d.boundingBox())!;
  await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2);
  await page.mouse.down();
  await page.mouse.move(b.x + b.width / 2 + 40, b.y + b.height / 2 + 50, { steps: 6 });
  await page.mouse.up();
  await expect(root).not.toHaveAttribute("data-state", /,0\.5,0\.55~/);
  // Wait until the drag's last answer is drawn (the state holds still for 0.5 s).
  await expect.poll(async () => {
    const a = await root.getAttribute("data-state");
    await page.waitForTimeout(500);
    return a === (await root.getAttribute("data-state"));
  }).toBe(true);
  const state = (await root.getAttribute("data-state"))!;
  const nums = state.split("~").map((p) => p.split(",").map(Number));
  expect(nums[1][2]).toBeGreaterThan(0.5);
  expect(nums[1][3]).toBeLessThan(0.55);
  await expect.poll(async () => (await values(root)).n).toBe(12);
  const v = await values(root);
  const centres = Array.from({ length: nums[0].length / 2 }, (_, i) => nums[0].slice(2 * i, 2 * i + 2));
  const ray = [nums[1].slice(0, 2), nums[1].slice(2, 4)];
  const e = await engine(page, { centres, ray });
  expect([e.nodes_visited, e.bounds_tests, e.primitive_tests, e.hit_index]).toEqual([v.nodes_visited, v.bounds_tests, v.primitive_tests, v.hit_index]);
  expect(indices(e.tested)).toEqual(v.tested);
  expect(v).not.toEqual(before);
  // Deep link round trip.
  const url = await settledUrl(page, "bvh2d");
  await page.goto(url);
  await allReady(page);
  const r2 = fig(page);
  await expect(r2).toHaveAttribute("data-state", state);
  expect(await values(r2)).toEqual(v);
});

// --- goldens -----------------------------------------------------------------------------------
// The figure is shot alone (helpers.ts alone(), as visual.spec.ts shoots the Bezier figures).
for (const [device, options] of Object.entries(GOLDEN_DEVICES)) {
  for (const scheme of ["light", "dark"] as const) {
    test.describe(`goldens ${device}, ${scheme}`, () => {
      test.use({ ...options, colorScheme: scheme });
      for (const [lang, path] of Object.entries({ zh: "spatial/", en: "en/spatial/" })) {
        // English: desktop light only (the figure's strings; the layout is the same as zh's).
        if (lang === "en" && (device !== "desktop" || scheme !== "light")) continue;
        test(`live figure of /${path}`, async ({ page }) => {
          await page.goto(path);
          expect(await allDrawn(page)).toBe(5); // the BVH, quadtree, BSP, scene-graph and BVH-or-octree figures
          await alone(page, "bvh2d");
          await expect(fig(page)).toHaveScreenshot(`spatial-${lang}-bvh2d-${device}-${scheme}.png`);
        });
      }
    });
  }
  test.describe(`goldens ${device}, without JavaScript`, () => {
    test.use({ ...options, isMobile: false, javaScriptEnabled: false });
    test("static fallback of /spatial/", async ({ page }) => {
      await page.goto("spatial/");
      await page.evaluate(() => document.fonts.ready.then(() => undefined));
      await alone(page, "bvh2d");
      await expect(fig(page).locator(".cj-fallback")).toBeVisible();
      await expect(fig(page)).toHaveScreenshot(`spatial-zh-bvh2d-${device}-fallback.png`);
    });
  });
}
