// The scene-graph figure of the spatial chapter (widgets/scenegraph): each control (time slider and
// typed day, play/pause, camera heading, camera drag and keys, the tree's buttons and keys, a body
// pressed in the view) changes the engine-reported state (the summary's data-values, cross-checked
// with window.casteljau.call), a typed day the engine refuses keeps the last good state, a refused deep
// link opens the default state, the deep link round trip; goldens (default state, paused at day 0;
// light and dark; 1280 px and 390 px phone; static fallback without JavaScript).
import { expect, test, type Locator, type Page } from "@playwright/test";
import { allReady, goldens, settled, settledUrl } from "./helpers";
import { readFileSync } from "node:fs";
import { resolve } from "node:path";

const spec = JSON.parse(readFileSync(resolve(__dirname, "../../widgets/scenegraph/spec.json"), "utf8"));
const V = spec.view;

const fig = (page: Page) => page.locator('[data-widget="scenegraph"]').first();
const values = async (root: Locator) => JSON.parse((await root.locator(".cj-summary").getAttribute("data-values")) ?? "null");
type Explorer = { local: ArrayLike<number>; world: ArrayLike<number>; visible: ArrayLike<number>; culled: ArrayLike<number>; outcome: ArrayLike<number>;
  footprint: ArrayLike<number>; bounds_tests: number; primitive_tests: number; skipped: number; accepted: number; n_visible: number };
/** The engine's answer for a figure state, called directly (the same arguments as index.ts's compute). */
const engine = (page: Page, s: { t?: number; eye?: number[]; heading?: number; node?: number }) =>
  page.evaluate(
    (a) => window.casteljau.call<Explorer>("scene.explorer", a),
    { t: s.t ?? 0, eye: s.eye ?? [0, -18], heading: s.heading ?? 90, fov: V.fov, near: V.near, far: V.far, extent: V.extent,
      aim_length: V.aimLength, step: V.daysPerFrame, select: s.node ?? 6, axis_length: V.axisLength },
  );
const flags = (a: ArrayLike<number>) => Array.from(a).flatMap((v, i) => (v ? [i] : []));
/** As data-values carries it (JSON: -0 becomes 0). */
const json = <T>(x: T): T => JSON.parse(JSON.stringify(x));
const mat = (a: ArrayLike<number>, i: number) => json(Array.from(a).slice(16 * i, 16 * i + 16));
/** The figure's values agree with the engine's answer for the same state. */
async function agrees(page: Page, root: Locator) {
  await settled(root);
  const v = await values(root);
  const e = await engine(page, { t: v.t, eye: v.eye, heading: v.heading, node: v.node });
  expect(v.visible).toEqual(flags(e.visible));
  expect(v.culled).toEqual(flags(e.culled));
  expect(v.outcome).toEqual(Array.from(e.outcome));
  expect(v.footprint).toEqual(json(Array.from(e.footprint)));
  expect(v.local).toEqual(mat(e.local, v.node));
  expect(v.world).toEqual(mat(e.world, v.node));
  expect([v.bounds_tests, v.primitive_tests, v.skipped, v.accepted, v.n_visible]).toEqual([e.bounds_tests, e.primitive_tests, e.skipped, e.accepted, e.n_visible]);
  return v;
}

test("time, typed day, play/pause, heading, camera drag and keys, tree and bodies change the engine's culling and transforms", async ({ page }) => {
  test.setTimeout(180_000);
  await page.goto("spatial/");
  await allReady(page);
  const root = fig(page);
  // Default (docs/spatial.md): day 0, the Moon's orbit frame selected (local x offset 2, world -8);
  // the Sun's and the Moon's spheres visible; 6 subtree tests, 3 instances skipped, 3 accepted.
  let v = await agrees(page, root);
  expect([v.t, v.eye, v.heading, v.node, v.names[6]]).toEqual([0, [0, -18], 90, 6, "moon_orbit"]);
  expect([v.visible, v.culled, v.bounds_tests, v.skipped, v.accepted]).toEqual([[2, 8], [4, 5, 9, 10, 11], 6, 3, 3]);
  expect([v.local[3], v.world[3]]).toEqual([2, -8]);
  await expect(root.locator(".cj-live circle.cj-body.cj-visible")).toHaveCount(2);
  await expect(root.locator(".cj-live circle.cj-body.cj-culled")).toHaveCount(2);
  await expect(root.locator(".cj-live .cj-scenegraph-node.cj-culled")).toHaveCount(5);
  await expect(root.locator(".cj-live .cj-scenegraph-matrix")).toHaveCount(2);
  await expect(root.locator(".cj-live .cj-scenegraph-matrix").nth(1)).toContainText("-8.000");
  // The tree: pressing earth_spin selects it; Down moves the selection (and the focus) to its sphere.
  const nodes = root.locator(".cj-live .cj-scenegraph-node");
  await nodes.nth(4).click();
  await expect.poll(async () => (await values(root)).node).toBe(4);
  await expect(nodes.nth(4)).toHaveAttribute("aria-pressed", "true");
  await page.keyboard.press("ArrowDown");
  await expect.poll(async () => (await values(root)).node).toBe(5);
  await expect(nodes.nth(5)).toBeFocused();
  await page.keyboard.press("ArrowUp");
  await expect.poll(async () => (await values(root)).node).toBe(4);
  // Time: a quarter year, the Earth's axis (the spin frame's third column, 0.8 (0, sin e, cos e)) unchanged.
  await root.getByRole("slider", { name: "时间（天）" }).fill("91");
  await expect.poll(async () => (await values(root)).t).toBe(91);
  v = await agrees(page, root);
  expect([v.world[2], v.world[6], v.world[10]].map((x: number) => x.toFixed(3))).toEqual(["0.000", "0.318", "0.734"]);
  // A typed day.
  const typed = root.getByRole("spinbutton", { name: "输入时间（天）" });
  await typed.fill("29.53");
  await typed.press("Enter");
  await expect.poll(async () => (await values(root)).t).toBe(29.53);
  await agrees(page, root);
  // Heading by keyboard (Shift: 15 degrees) and by value; turned away, one test culls everything.
  const heading = root.getByRole("slider", { name: "相机朝向（度）" });
  await heading.focus();
  await page.keyboard.press("Shift+ArrowLeft");
  await expect.poll(async () => (await values(root)).heading).toBe(75);
  await agrees(page, root);
  await root.getByRole("slider", { name: "时间（天）" }).fill("0");
  await heading.fill("-90");
  await expect.poll(async () => (await values(root)).heading).toBe(-90);
  v = await agrees(page, root);
  expect([v.t, v.bounds_tests, v.skipped, v.visible]).toEqual([0, 1, 11, []]);
  await expect(root.locator(".cj-live .cj-scenegraph-node.cj-culled")).toHaveCount(12);
  await heading.fill("90");
  // The camera by keyboard: one step right (0.5), one big step up (2).
  const cam = root.locator(".cj-live .cj-handle");
  await cam.focus();
  await page.keyboard.press("ArrowRight");
  await page.keyboard.press("Shift+ArrowUp");
  await expect.poll(async () => (await values(root)).eye).toEqual([0.5, -16]);
  await agrees(page, root);
  // The camera by mouse: dragged left and up, the engine's culling for where it was dropped.
  await cam.scrollIntoViewIfNeeded();
  const b = (await cam.boundingBox())!;
  await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2);
  await page.mouse.down();
  await page.mouse.move(b.x + b.width / 2 - 60, b.y + b.height / 2 - 40, { steps: 6 });
  await page.mouse.up();
  v = await agrees(page, root);
  expect(v.eye[0]).toBeLessThan(0);
  expect(v.eye[1]).toBeGreaterThan(-16);
  // A body pressed in the view selects its sphere (the Sun's, instance 2).
  await root.locator('.cj-live circle.cj-body[data-index="2"]').click();
  await expect.poll(async () => (await values(root)).node).toBe(2);
  v = await agrees(page, root);
  // The shared sphere node: identity local transform; this instance's world transform is the Sun's spin frame's (at the origin).
  expect(v.local).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  expect([v.world[3], v.world[7], v.world[11], v.world[15]]).toEqual([0, 0, 0, 1]);
  // Play runs the days until Pause; then the state holds still.
  const before = (await values(root)).t;
  await root.getByRole("button", { name: "播放" }).click();
  await expect.poll(async () => (await values(root)).t).toBeGreaterThan(before + 2);
  await root.getByRole("button", { name: "暂停" }).click();
  await settled(root);
  const paused = await root.getAttribute("data-state");
  await page.waitForTimeout(500);
  await expect(root).toHaveAttribute("data-state", paused!);
  v = await agrees(page, root);
  expect(Number.isInteger(v.t)).toBe(true); // one day per frame from a whole day
});

test("a day the engine refuses keeps the last good state; the deep link restores the figure; a refused link opens the default", async ({ page }) => {
  test.setTimeout(180_000);
  await page.goto("spatial/");
  await allReady(page);
  const root = fig(page);
  await root.getByRole("slider", { name: "时间（天）" }).fill("100");
  await root.locator(".cj-live .cj-scenegraph-node").nth(3).click();
  await expect.poll(async () => (await values(root)).node).toBe(3);
  const good = await agrees(page, root);
  const state = await root.getAttribute("data-state");
  const typed = root.getByRole("spinbutton", { name: "输入时间（天）" });
  await typed.fill("2000000");
  await typed.press("Enter");
  await expect(root).toHaveAttribute("data-error", /t: must be in \[-1e\+06, 1e\+06\], got 2000000/);
  await expect(root.locator(".cj-error")).toBeVisible();
  await settled(root);
  await expect(root).toHaveAttribute("data-state", state!);
  expect(await values(root)).toEqual(good);
  // The next good value clears the message.
  await typed.fill("120");
  await typed.press("Enter");
  await expect.poll(async () => (await values(root)).t).toBe(120);
  await expect(root).not.toHaveAttribute("data-error", /./);
  await expect(root.locator(".cj-error")).toBeHidden();
  // Deep link round trip: the same state and the same engine values.
  const url = await settledUrl(page, "scenegraph");
  const s2 = await root.getAttribute("data-state");
  const v2 = await values(root);
  await page.goto(url);
  await allReady(page);
  const r2 = fig(page);
  await expect(r2).toHaveAttribute("data-state", s2!);
  expect(await agrees(page, r2)).toEqual(v2);
  // A link selecting an instance that does not exist (12 of 12): the engine refuses it; the default state opens with the reason.
  const bad = new URL(url);
  bad.searchParams.set("scenegraph", "0~0,-18~90~12");
  await page.goto(bad.toString());
  await allReady(page);
  const r3 = fig(page);
  await settled(r3);
  await expect(r3).toHaveAttribute("data-state", "0~0,-18~90~6");
  await expect(r3.locator(".cj-error")).toBeVisible();
  await expect(r3.locator(".cj-error")).toContainText("select: must be an instance index in [0, 12)");
  expect((await agrees(page, r3)).node).toBe(6);
});

// --- goldens (the chapter's standard set, configured as spatial.spec.ts configures bvh2d's) ------
// The figure starts paused at day 0 (its default state); it is shot alone (helpers.ts alone()).
goldens({
  chapter: "spatial",
  widget: "scenegraph",
  // opened paused, in the default state
  check: async (_page, root, lang) => {
    await expect(root.getByRole("button", { name: lang === "zh" ? "播放" : "Play" })).toHaveAttribute("aria-pressed", "false");
    await expect(root).toHaveAttribute("data-state", "0~0,-18~90~6");
  },
});
