// "BVH in 3D" (widgets/bvh3d) on the spatial page. The canvas matches its moderngl reference
// (widgets/bvh3d/reference.py, the mesh figure's tolerance); a click on the picture casts a ray
// from the camera (camera.pick_ray of the clicked point, then bvh3d.explorer), and the summary's
// counts equal window.casteljau.call of the same entry; the keyboard path (cursor sliders, the cast
// button, Enter on the focused picture); each control changes the engine's answer; a refused link
// opens the default with the engine's message; deep links round-trip; input-to-DOM latency logged.
// Goldens: desktop light/dark and phone light/dark in zh, desktop light in en, and the fallback.
import { readFileSync } from "node:fs";
import { resolve } from "node:path";
import { expect, test, type Locator, type Page } from "@playwright/test";
import { allReady, goldens, settled, settledUrl } from "./helpers";
import { matchesReference } from "./reference";

const spec = JSON.parse(readFileSync(resolve(__dirname, "../../widgets/bvh3d/spec.json"), "utf8"));
const [W, H] = spec.view.canvas;
const fig = (page: Page) => page.locator("[data-widget=bvh3d]").first();
const values = async (root: Locator) => JSON.parse((await root.locator(".cj-summary").getAttribute("data-values")) ?? "null");
type V = { mesh: string; method: string; leaf: number; depth: number; origin: number[]; direction: number[]; cursor: number[]; [k: string]: unknown };
type Explorer = { nodes_visited: number; bounds_tests: number; primitive_tests: number; brute_force_tests: number; n_nodes: number; shown_count: number; hit: boolean; hit_index: number; hit_t: number; visited: ArrayLike<number>; tested: ArrayLike<number> };
type Ray = { origin: ArrayLike<number>; direction: ArrayLike<number> };
const indices = (a: ArrayLike<number>) => Array.from(a).flatMap((v, i) => (v ? [i] : []));

/** The figure's answer is the engine's, called directly for the figure's own state. */
async function expectEngine(page: Page, v: V) {
  const e = await page.evaluate((a) => window.casteljau.call<Explorer>("bvh3d.explorer", a), {
    origin: v.origin, direction: v.direction, mesh: v.mesh, method: v.method, leaf_size: v.leaf, depth: v.depth,
  });
  expect([v.nodes_visited, v.bounds_tests, v.primitive_tests, v.brute_force_tests, v.n_nodes, v.shown_count, v.hit, v.hit_index])
    .toEqual([e.nodes_visited, e.bounds_tests, e.primitive_tests, e.brute_force_tests, e.n_nodes, e.shown_count, e.hit, e.hit_index]);
  expect(v.hit_t).toBe(e.hit_t);
  expect(v.visited).toEqual(indices(e.visited));
  expect(v.tested).toEqual(indices(e.tested));
}

/** The figure's ray is camera.pick_ray of its cursor from its camera (rounded as the deep link stores it). */
async function expectPicked(page: Page, root: Locator, v: V) {
  const [yaw, pitch, distance] = (await root.getAttribute("data-state"))!.split("~").slice(-3).map(Number);
  const r = await page.evaluate((a) => window.casteljau.call<Ray>("camera.pick_ray", a), { x: v.cursor[0], y: v.cursor[1], yaw, pitch, distance, fovy: spec.view.fovy, aspect: W / H });
  Array.from(r.origin).forEach((x, i) => expect(v.origin[i]).toBeCloseTo(x, 4));
  Array.from(r.direction).forEach((x, i) => expect(v.direction[i]).toBeCloseTo(x, 4));
}

test("bvh3d: reference render; a click casts a ray from the camera; keyboard cursor and Enter; controls; deep link", async ({ page }) => {
  test.setTimeout(240_000); // two page loads: Pyodide boots twice on the shared 2-core machine
  await page.goto("en/spatial/");
  await allReady(page);
  const root = fig(page);
  await root.scrollIntoViewIfNeeded();
  await matchesReference(root, "bvh3d-default");
  let v: V = await values(root);
  // docs/spatial.md (tests/widgets/test_bvh3d.py::test_chapter_default_ray_counts)
  expect([v.mesh, v.method, v.leaf, v.depth, v.triangle_count, v.n_nodes, v.depth_max]).toEqual(["wave", "sah", 2, 3, 288, 303, 8]);
  expect([v.nodes_visited, v.bounds_tests, v.primitive_tests, v.brute_force_tests, v.hit_index]).toEqual([14, 27, 2, 288, 133]);
  await expectEngine(page, v);
  await expect(root.locator(".cj-live .cj-bvh3d-stats").nth(1)).toContainText("triangle 133 at t = 1.618");
  await expect(root.locator(".cj-live .cj-bvh3d-cursor")).toHaveText("+");

  // A click on the picture: the cursor moves there and the ray leaves the camera through it.
  const canvas = root.locator(".cj-live canvas.cj-canvas");
  const box = (await canvas.boundingBox())!;
  const before = await root.getAttribute("data-state");
  await canvas.click({ position: { x: box.width * 0.5, y: box.height * 0.5 } });
  await expect.poll(async () => (await values(root)).cursor.map((c: number) => Math.abs(c) < 0.01)).toEqual([true, true]);
  await expect.poll(async () => (await values(root)).origin[0]).not.toBe(v.origin[0]);
  await settled(root);
  v = await values(root);
  expect(await root.getAttribute("data-state")).not.toBe(before);
  await expectPicked(page, root, v);
  await expectEngine(page, v);
  expect(v.hit).toBe(true); // the picture's centre lies on the wave grid
  // A drag orbits and does not cast: the ray stays where it is.
  const ray = (await root.getAttribute("data-state"))!.split("~")[4];
  await page.mouse.move(box.x + box.width * 0.3, box.y + box.height * 0.5);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.55, { steps: 5 });
  await page.mouse.up();
  await settled(root);
  const state = (await root.getAttribute("data-state"))!.split("~");
  expect(state[4]).toBe(ray);
  expect(Number(state[7])).not.toBe(-0.6); // the yaw moved

  // Keyboard: the cursor sliders move the "+", the cast button (Enter) casts through it from the new camera.
  const cx = root.getByRole("slider", { name: "Cursor x (−1 left, 1 right)" });
  await cx.focus();
  await page.keyboard.press("Shift+ArrowRight");
  await page.keyboard.press("Shift+ArrowRight");
  const cy = root.getByRole("slider", { name: "Cursor y (−1 bottom, 1 top)" });
  await cy.focus();
  await page.keyboard.press("Shift+ArrowDown");
  await expect.poll(async () => (await values(root)).cursor).toEqual([0.2, -0.1]);
  const castButton = root.getByRole("button", { name: "Cast a ray through the cursor" });
  await castButton.focus();
  await page.keyboard.press("Enter");
  await expect.poll(async () => (await root.getAttribute("data-state"))!.split("~")[4]).not.toBe(ray);
  await settled(root);
  v = await values(root);
  await expectPicked(page, root, v);
  await expectEngine(page, v);
  // Enter on the focused picture casts too (after the arrow keys orbit the camera).
  await canvas.focus();
  await page.keyboard.press("ArrowLeft");
  await settled(root);
  const ray2 = (await root.getAttribute("data-state"))!.split("~")[4];
  await page.keyboard.press("Enter");
  await expect.poll(async () => (await root.getAttribute("data-state"))!.split("~")[4]).not.toBe(ray2);
  await settled(root);
  v = await values(root);
  await expectPicked(page, root, v);
  await expectEngine(page, v);

  // Controls: mesh, builder, leaf size, depth; each answer is the engine's.
  await root.getByRole("combobox", { name: "Mesh" }).selectOption("torus");
  await expect.poll(async () => (await values(root)).triangle_count).toBe(576);
  await root.getByRole("radio", { name: "Median" }).click();
  await expect.poll(async () => (await values(root)).method).toBe("median");
  const leaf = root.getByRole("slider", { name: "Most triangles per leaf" });
  await leaf.focus();
  await page.keyboard.press("Shift+ArrowRight");
  await expect.poll(async () => (await values(root)).leaf).toBe(4);
  const depth = root.getByRole("slider", { name: "Depth of the boxes shown" });
  await depth.focus();
  await page.keyboard.press("ArrowLeft");
  await expect.poll(async () => (await values(root)).depth).toBe(2);
  await settled(root);
  v = await values(root);
  expect(v.shown_count).toBe(4); // depth 2 of a tree this large: four boxes
  await expectEngine(page, v);

  const drawn = await page.evaluate(() => window.casteljau.metrics.drawn["bvh3d"] ?? []);
  const sorted = [...drawn].sort((a, b) => a - b);
  console.log(`bvh3d input-to-DOM: ${drawn.length} samples, median ${sorted[Math.floor(sorted.length / 2)]?.toFixed(1)} ms, max ${sorted[sorted.length - 1]?.toFixed(1)} ms`);
  expect(drawn.length).toBeGreaterThan(5);

  // Deep link round trip.
  const url = await settledUrl(page, "bvh3d");
  const s = await root.getAttribute("data-state");
  await page.goto(url);
  await allReady(page);
  await expect(fig(page)).toHaveAttribute("data-state", s!);
  expect(await values(fig(page))).toEqual(v);
});

test("bvh3d: a linked state is drawn as its reference; a link with a zero direction is refused, the default kept", async ({ page }) => {
  test.setTimeout(240_000);
  await page.goto(`en/spatial/?bvh3d=${encodeURIComponent("sphere~median~2~4~-1.2,-0.9,0.6,1.3,0.95,-0.6~0~0~-0.6~0.75~1.9")}`);
  await allReady(page);
  const root = fig(page);
  await root.scrollIntoViewIfNeeded();
  const v = await values(root);
  expect([v.mesh, v.method, v.depth, v.triangle_count]).toEqual(["sphere", "median", 4, 320]);
  await expectEngine(page, v);
  await matchesReference(root, "bvh3d-sphere-median");
  await page.goto(`en/spatial/?bvh3d=${encodeURIComponent("torus~sah~2~3~0,0,1,0,0,0~0~0~-0.6~0.75~1.9")}`);
  await allReady(page);
  await expect(fig(page)).toHaveAttribute("data-error", /direction: must be a non-zero vector/);
  await expect(fig(page).locator(".cj-error")).toBeVisible();
  const d = await values(fig(page));
  expect([d.mesh, d.hit_index, d.nodes_visited]).toEqual(["wave", 133, 14]);
});

// --- goldens -----------------------------------------------------------------------------------
goldens({ chapter: "spatial", widget: "bvh3d", timeout: 120_000 });
