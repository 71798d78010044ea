// The quadtree figure of the spatial chapter (widgets/quadtree): each control changes the
// engine-reported state (the summary's data-values, cross-checked with window.casteljau.call),
// one frame and play/pause, keyboard and mouse drags, a box pushed out of the world refused with
// the last good state kept, deep-link round trip, input-to-DOM latency logged; goldens (default
// state; light and dark; 1280 px and 390 px phone; static fallback without JavaScript).
import { expect, test, type Locator, type Page } from "@playwright/test";
import { allReady, goldens, settled, settledUrl } from "./helpers";
import { readFileSync } from "node:fs";
import { resolve } from "node:path";

const spec = JSON.parse(readFileSync(resolve(__dirname, "../../widgets/quadtree/spec.json"), "utf8"));
const C0: number[][] = spec.fields.centres.default;

const fig = (page: Page) => page.locator('[data-widget="quadtree"]').first();
const values = async (root: Locator) => JSON.parse((await root.locator(".cj-summary").getAttribute("data-values")) ?? "null");
type Side = { levels: ArrayLike<number>; node_changes: number; depth_changes: number; splits: number; merges: number; n_nodes: number; at_root: number };
type Explorer = { n_nodes: number; obj_level: ArrayLike<number>; next: ArrayLike<number>; moved: boolean; strict: Side; loose: Side };
const engine = (page: Page, args: Record<string, unknown>) =>
  page.evaluate((a) => window.casteljau.call<Explorer>("octree.explorer", a), { half: spec.view.half, ...args });
const plain = (s: Side) => ({ ...s, levels: Array.from(s.levels) });
const centresOf = (state: string) => {
  const flat = state.split("~")[0].split(",").map(Number);
  return Array.from({ length: flat.length / 2 }, (_, i) => flat.slice(2 * i, 2 * i + 2));
};
test("tree, k, depth, capacity, one frame, play/pause and boxes change the engine's trees", async ({ page }) => {
  test.setTimeout(180_000); // two page loads: Pyodide boots twice on the shared machine
  await page.goto("spatial/");
  await allReady(page);
  const root = fig(page);
  let v = await values(root);
  // Default (docs/spatial.md): strict, 17 nodes, boxes 0 and 6 at the root; loose 26 nodes, none at the root.
  expect([v.tree, v.n, v.n_nodes, v.strict.at_root, v.loose.n_nodes, v.loose.at_root, v.moved]).toEqual(["strict", 10, 17, 2, 26, 0, false]);
  await expect(root.locator(".cj-live rect.cj-cell")).toHaveCount(17);
  await expect(root.locator(".cj-live rect.cj-box.cj-l-0")).toHaveCount(2);
  await expect(root.locator(".cj-live rect.cj-bound")).toHaveCount(0);
  const e0 = await engine(page, { centres: C0 });
  expect(v.strict).toEqual(plain(e0.strict));
  expect(v.loose).toEqual(plain(e0.loose));
  // Tree: loose draws its 26 nodes and each box's loose box; every box at level 3 or 4.
  await root.getByRole("radio", { name: "松散" }).click();
  await expect.poll(async () => (await values(root)).tree).toBe("loose");
  v = await values(root);
  expect(v.n_nodes).toBe(26);
  expect([...new Set(v.obj_level)].sort()).toEqual([3, 4]);
  await expect(root.locator(".cj-live rect.cj-bound")).toHaveCount(10);
  await expect(root.locator(".cj-live rect.cj-cell")).toHaveCount(26);
  // k = 3: 36 nodes (docs/spatial.md), as the engine says for the same arguments.
  await root.getByRole("slider", { name: "松散系数 k" }).fill("3");
  await expect.poll(async () => (await values(root)).n_nodes).toBe(36);
  const e1 = await engine(page, { centres: C0, loose: true, k: 3 });
  expect((await values(root)).loose).toEqual(plain(e1.loose));
  // Maximum depth by keyboard: Shift steps by 2 (5 -> 3); the loose boxes then all sit at level 3.
  const depth = root.getByRole("slider", { name: "最大深度" });
  await depth.focus();
  await page.keyboard.press("Shift+ArrowLeft");
  await expect.poll(async () => (await values(root)).depth).toBe(3);
  v = await values(root);
  expect([...new Set(v.obj_level)]).toEqual([3]);
  expect(v.loose).toEqual(plain((await engine(page, { centres: C0, loose: true, k: 3, max_depth: 3 })).loose));
  await page.keyboard.press("Shift+ArrowRight");
  await root.getByRole("slider", { name: "松散系数 k" }).fill("2");
  // Capacity 4 (strict): 5 nodes, the 2 straddling boxes still at the root.
  await root.getByRole("radio", { name: "严格" }).click();
  await root.getByRole("slider", { name: "节点容量" }).fill("4");
  await expect.poll(async () => (await values(root)).n_nodes).toBe(5);
  expect((await values(root)).strict.at_root).toBe(2);
  await root.getByRole("slider", { name: "节点容量" }).fill("1");
  await expect.poll(async () => (await values(root)).n_nodes).toBe(17);
  // One frame: every box turned by 3 degrees, both trees' counts those of the engine's step.
  await root.getByRole("button", { name: "走一帧" }).click();
  await expect.poll(async () => (await values(root)).moved).toBe(true);
  const next = Array.from((await engine(page, { centres: C0, turn: 3 })).next);
  const step = await engine(page, { centres: centresOf(next.join(",")), previous: C0 });
  await expect(root).toHaveAttribute("data-state", new RegExp(`^${next.join(",").replace(/\./g, "\\.")}~strict~`));
  v = await values(root);
  expect(v.strict).toEqual(plain(step.strict));
  expect(v.loose).toEqual(plain(step.loose));
  expect([v.strict.node_changes, v.strict.depth_changes, v.loose.node_changes, v.loose.depth_changes]).toEqual([1, 1, 5, 0]);
  await expect(root.locator(".cj-live .cj-quadtree-counts")).toContainText("严格树 1 个盒子换了节点");
  // Play turns the scene until Pause; then the state holds still.
  await settled(root); // no answer still on its way: `before` is the last good state
  const before = await root.getAttribute("data-state");
  await root.getByRole("button", { name: "播放" }).click();
  await expect(root).not.toHaveAttribute("data-state", before!);
  await page.waitForTimeout(500);
  await root.getByRole("button", { name: "暂停" }).click();
  await settled(root);
  const paused = await root.getAttribute("data-state");
  await page.waitForTimeout(500);
  await expect(root).toHaveAttribute("data-state", paused!);
  expect((await values(root)).moved).toBe(true);
  await expect(root.locator(".cj-plot")).toHaveAttribute("data-drawn", "true");
  // Add and remove boxes: a fresh build (no step to report).
  await root.getByRole("button", { name: "添加盒子" }).click();
  await expect.poll(async () => (await values(root)).n).toBe(11);
  expect((await values(root)).moved).toBe(false);
  await expect(root.locator(".cj-live rect.cj-box")).toHaveCount(11);
  await root.getByRole("button", { name: "删除盒子" }).click();
  await expect.poll(async () => (await values(root)).n).toBe(10);
  // Speed: one frame at 10 degrees is the engine's next frame for turn = 10.
  await root.getByRole("slider", { name: "每帧转动（度）" }).fill("10");
  await expect.poll(async () => (await values(root)).speed).toBe(10);
  const here = centresOf((await root.getAttribute("data-state"))!);
  const far = Array.from((await engine(page, { centres: here, turn: 10 })).next);
  await root.getByRole("button", { name: "走一帧" }).click();
  await expect(root).toHaveAttribute("data-state", new RegExp(`^${far.join(",").replace(/\./g, "\\.")}~`));
  // Input-to-DOM latency (window.casteljau.metrics): ten keyboard moves of box 1, each awaited.
  await page.goto("spatial/");
  await allReady(page);
  const box = fig(page).locator(".cj-live .cj-handle").nth(1);
  await box.focus();
  for (let i = 1; i <= 10; i++) {
    await page.keyboard.press("ArrowUp");
    await expect(fig(page)).toHaveAttribute("data-state", new RegExp(`^0\\.5,0\\.3,0\\.2,${String(Math.round(20 + i) / 100).replace(".", "\\.")},`));
  }
  const m = await page.evaluate(() => window.casteljau.metrics);
  const drawn = (m.drawn["quadtree"] ?? []).slice().sort((a, b) => a - b);
  console.log("quadtree input-to-DOM ms", JSON.stringify({ n: drawn.length, median: drawn[Math.floor(drawn.length / 2)], all: drawn.map((x) => Math.round(x)) }));
  expect(drawn.length).toBeGreaterThanOrEqual(10);
});

test("a box pushed out of the world is refused and the last good state kept; keyboard and mouse moves report the step; the deep link restores the figure", async ({ page }) => {
  test.setTimeout(180_000);
  await page.goto("spatial/");
  await allReady(page);
  const root = fig(page);
  // Box 7 (0.88, 0.62), half width 0.025: one big step right is fine (0.93), the next (0.98) reaches x = 1.005.
  const box7 = root.locator(".cj-live .cj-handle").nth(7);
  await box7.focus();
  await page.keyboard.press("Shift+ArrowRight");
  await expect(root).toHaveAttribute("data-state", /,0\.93,0\.62,/);
  let v = await values(root);
  expect(v.moved).toBe(true);
  const moved = C0.map((p, i) => (i === 7 ? [0.93, 0.62] : p));
  expect(v.strict).toEqual(plain((await engine(page, { centres: moved, previous: C0 })).strict));
  await page.keyboard.press("Shift+ArrowRight");
  await expect(root).toHaveAttribute("data-error", /centres: box 7 reaches outside the world square/);
  await expect(root.locator(".cj-error")).toBeVisible();
  await expect(root).toHaveAttribute("data-state", /,0\.93,0\.62,/);
  expect(await values(root)).toEqual(v);
  // The next good move clears the message.
  await page.keyboard.press("ArrowLeft");
  await expect(root).toHaveAttribute("data-state", /,0\.92,0\.62,/);
  await expect(root).not.toHaveAttribute("data-error", /./);
  await expect(root.locator(".cj-error")).toBeHidden();
  // Mouse: drag box 5 down and left; the trees are the engine's for the state drawn.
  const h = root.locator(".cj-live .cj-handle").nth(5);
  await h.scrollIntoViewIfNeeded();
  const b = (await h.boundingBox())!;
  await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2);
  await page.mouse.down();
  await page.mouse.move(b.x + b.width / 2 - 40, b.y + b.height / 2 + 30, { steps: 6 });
  await page.mouse.up();
  await settled(root);
  const state = (await root.getAttribute("data-state"))!;
  const centres = centresOf(state);
  expect(centres[5][0]).toBeLessThan(0.62);
  expect(centres[5][1]).toBeLessThan(0.55);
  v = await values(root);
  expect(v.moved).toBe(true);
  const e = await engine(page, { centres });
  expect(Array.from(v.strict.levels)).toEqual(Array.from(e.strict.levels));
  expect(v.n_nodes).toBe(e.n_nodes);
  // Deep link round trip: the same centres and trees (the step itself is not part of the link).
  await root.getByRole("radio", { name: "松散" }).click();
  await expect.poll(async () => (await values(root)).tree).toBe("loose");
  const url = await settledUrl(page, "quadtree");
  const s2 = (await root.getAttribute("data-state"))!;
  const v2 = await values(root);
  await page.goto(url);
  await allReady(page);
  const r2 = fig(page);
  await expect(r2).toHaveAttribute("data-state", s2);
  const v3 = await values(r2);
  expect([v3.tree, v3.n_nodes, v3.obj_level, v3.loose.levels, v3.strict.levels]).toEqual([v2.tree, v2.n_nodes, v2.obj_level, v2.loose.levels, v2.strict.levels]);
  expect(v3.moved).toBe(false);
});

// --- goldens (the chapter's standard set, configured as spatial.spec.ts configures bvh2d's) ------
goldens({ chapter: "spatial", widget: "quadtree" });
