// The BSP figure of the spatial chapter (widgets/bsp): each control changes the engine-reported
// state (the summary's data-values, cross-checked with window.casteljau.call("bsp.explorer")),
// step-by-step painting, keyboard and mouse moves, a wall shrunk to nothing refused with the last
// good state kept, deep-link round trip; goldens (default state; light and dark; 1280 px and 390 px
// phone; static fallback without JavaScript), configured as quadtree.spec.ts configures its own.
import { expect, test, type Locator, type Page } from "@playwright/test";
import { allReady, goldens, settled, settledUrl } from "./helpers";
import { readFileSync } from "node:fs";
import { resolve } from "node:path";

const spec = JSON.parse(readFileSync(resolve(__dirname, "../../widgets/bsp/spec.json"), "utf8"));
const view = spec.view;

const fig = (page: Page) => page.locator('[data-widget="bsp"]').first();
const values = async (root: Locator) => JSON.parse((await root.locator(".cj-summary").getAttribute("data-values")) ?? "null");
type Explorer = { node_painted: ArrayLike<number>; current_node: number; order: ArrayLike<number>; source: ArrayLike<number>; viewer_front: ArrayLike<number>; node_wall: ArrayLike<number>; fragments: number; splits: number; n_nodes: number; depth_max: number; n_painted: number; current: number; plane_tests: number };
const engine = (page: Page, args: Record<string, unknown>) =>
  page.evaluate((a) => window.casteljau.call<Explorer>("bsp.explorer", a), { box: view.box, mark: view.mark, ...args });
/** The engine's answer for the state the figure shows (data-state: ends~eye~candidates~paint). */
const stateArgs = (state: string) => {
  const [ends, eye, candidates, paint] = state.split("~");
  const pts = (s: string) => {
    const f = s.split(",").map(Number);
    return Array.from({ length: f.length / 2 }, (_, i) => f.slice(2 * i, 2 * i + 2));
  };
  return { ends: pts(ends), viewpoint: pts(eye)[0], candidates: Number(candidates), paint: Number(paint) };
};
const agree = async (page: Page, root: Locator) => {
  await settled(root);
  const v = await values(root);
  const e = await engine(page, stateArgs((await root.getAttribute("data-state"))!));
  expect([v.fragments, v.splits, v.n_nodes, v.depth_max, v.n_painted, v.current, v.plane_tests]).toEqual([e.fragments, e.splits, e.n_nodes, e.depth_max, e.n_painted, e.current, e.plane_tests]);
  expect(v.order).toEqual(Array.from(e.order));
  expect(v.source).toEqual(Array.from(e.source));
  expect(v.viewer_front).toEqual(Array.from(e.viewer_front, Boolean));
  expect([v.current_node, v.node_painted]).toEqual([e.current_node, Array.from(e.node_painted, Boolean)]);
  return v;
};

test("candidates, painting step by step, scenes and the viewpoint change the engine's tree and painter's order", async ({ page }) => {
  test.setTimeout(180_000); // two page loads: Pyodide boots twice on the shared machine
  await page.goto("spatial/");
  await allReady(page);
  const root = fig(page);
  // Default (docs/spatial.md): the room, 7 walls, 1 candidate: 5 cuts, 12 fragments, 12 nodes, deepest level 4, 12 plane tests.
  let v = await agree(page, root);
  expect([v.walls, v.candidates, v.splits, v.fragments, v.n_nodes, v.depth_max, v.plane_tests, v.n_painted]).toEqual([7, 1, 5, 12, 12, 4, 12, 12]);
  await expect(root.locator(".cj-live polyline.cj-frag")).toHaveCount(12);
  await expect(root.locator(".cj-live polyline.cj-frag.cj-painted")).toHaveCount(12);
  await expect(root.locator(".cj-live polyline.cj-split")).toHaveCount(12);
  await expect(root.locator(".cj-live circle.cj-tnode")).toHaveCount(12);
  await expect(root.locator(".cj-live line.cj-edge")).toHaveCount(11);
  await expect(root.locator(".cj-live .cj-bsp-counts").first()).toHaveText("7 面墙切成 12 个片段（5 次切分），12 个节点，最深第 4 层；画家顺序做了 12 次平面测试，片段测试 0 次");
  // Candidates 4: the outer walls go first, no cut, 7 fragments, deepest level 6.
  await root.getByRole("slider", { name: "每个节点试几个分割候选" }).fill("4");
  await expect.poll(async () => (await values(root)).candidates).toBe(4);
  v = await agree(page, root);
  expect([v.splits, v.fragments, v.depth_max]).toEqual([0, 7, 6]);
  await expect(root.locator(".cj-live polyline.cj-frag")).toHaveCount(7);
  await root.getByRole("slider", { name: "每个节点试几个分割候选" }).fill("1");
  await expect.poll(async () => (await values(root)).fragments).toBe(12);
  // Painting: start over (nothing painted), then two "next": the first two of the order, the second the current one.
  await root.getByRole("button", { name: "从头画" }).click();
  await expect.poll(async () => (await values(root)).n_painted).toBe(0);
  await expect(root.locator(".cj-live polyline.cj-frag.cj-painted")).toHaveCount(0);
  const next = root.getByRole("button", { name: "画下一段" });
  await next.click();
  await expect.poll(async () => (await values(root)).n_painted).toBe(1);
  await next.click();
  await expect.poll(async () => (await values(root)).n_painted).toBe(2);
  v = await agree(page, root);
  expect(v.current).toBe(v.order[1]);
  await expect(root.locator(".cj-live polyline.cj-frag.cj-painted")).toHaveCount(2);
  await expect(root.locator(".cj-live polyline.cj-frag.cj-current")).toHaveCount(1);
  await expect(root.locator(".cj-live text.cj-rank.cj-current")).toHaveText("2");
  // In the tree: the current fragment's node outlined, the nodes whose fragments are all painted filled.
  await expect(root.locator(".cj-live circle.cj-tnode.cj-current")).toHaveCount(1);
  await expect(root.locator(".cj-live circle.cj-tnode.cj-painted")).toHaveCount(v.node_painted.filter(Boolean).length);
  expect(v.node_painted.filter(Boolean).length).toBe(2);
  // The paint slider by keyboard: one step on (3 painted), Shift for five more (8).
  const paint = root.getByRole("slider", { name: "已画片段" });
  await paint.focus();
  await page.keyboard.press("ArrowRight");
  await expect.poll(async () => (await values(root)).n_painted).toBe(3);
  await page.keyboard.press("Shift+ArrowRight");
  await expect.poll(async () => (await values(root)).n_painted).toBe(8);
  v = await agree(page, root);
  expect(v.current).toBe(v.order[7]);
  await expect(paint).toHaveAttribute("aria-valuetext", "8 / 12");
  // Paint all: every fragment; "next" is then disabled.
  await root.getByRole("button", { name: "全部画完" }).click();
  await expect.poll(async () => (await values(root)).n_painted).toBe(12);
  await expect(next).toBeDisabled();
  // Scenes: the cross (docs/spatial.md: the vertical wall is the root and cuts the other, 3 fragments), then scattered walls.
  await root.getByRole("button", { name: "场景：十字" }).click();
  await expect.poll(async () => (await values(root)).walls).toBe(2);
  v = await agree(page, root);
  expect([v.fragments, v.splits, v.node_wall[0], v.source]).toEqual([3, 1, 0, [0, 1, 1]]);
  await root.getByRole("button", { name: "场景：散落的墙" }).click();
  await expect.poll(async () => (await values(root)).walls).toBe(6);
  await agree(page, root);
  // The viewpoint by mouse: dragged left and down; the order is the engine's for the state drawn.
  await root.getByRole("button", { name: "场景：房间" }).click();
  await expect.poll(async () => (await values(root)).walls).toBe(7);
  await settled(root);
  const before = (await values(root)).order;
  const eye = root.locator(".cj-live .cj-handle").nth(14);
  await eye.scrollIntoViewIfNeeded();
  const b = (await eye.boundingBox())!;
  await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2);
  await page.mouse.down();
  await page.mouse.move(b.x + b.width / 2 - 120, b.y + b.height / 2 - 90, { steps: 6 });
  await page.mouse.up();
  await settled(root);
  const [, eyeXY] = (await root.getAttribute("data-state"))!.split("~");
  const [ex, ey] = eyeXY.split(",").map(Number);
  expect(ex).toBeLessThan(0.7);
  expect(ey).toBeGreaterThan(0.5);
  v = await agree(page, root);
  expect(v.order).not.toEqual(before);
  // Deep link round trip: the same walls, viewpoint, candidates, paint step and order.
  await root.getByRole("button", { name: "从头画" }).click();
  await next.click();
  await expect.poll(async () => (await values(root)).n_painted).toBe(1);
  const url = await settledUrl(page, "bsp");
  const s1 = (await root.getAttribute("data-state"))!;
  const v1 = await values(root);
  await page.goto(url);
  await allReady(page);
  const r2 = fig(page);
  await expect(r2).toHaveAttribute("data-state", s1);
  await settled(r2);
  expect(await values(r2)).toEqual(v1);
});

test("a wall shrunk to a point is refused and the last good state kept; the keyboard moves endpoints and the viewpoint", async ({ page }) => {
  test.setTimeout(120_000);
  await page.goto("spatial/");
  await allReady(page);
  const root = fig(page);
  // Wall 2 runs from end 4 (0.3, 0.3) to end 5 (0.45, 0.22). Move end 4 onto end 5: 3 big steps right,
  // one big step down (0.45, 0.25), two small steps down (0.45, 0.23); the next step down is refused.
  const end4 = root.locator(".cj-live .cj-handle").nth(4);
  await end4.focus();
  for (const key of ["Shift+ArrowRight", "Shift+ArrowRight", "Shift+ArrowRight", "Shift+ArrowDown", "ArrowDown", "ArrowDown"]) await page.keyboard.press(key);
  await expect(root).toHaveAttribute("data-state", /^0\.1,0\.55,0\.45,0\.55,0\.62,0\.3,0\.62,0\.75,0\.45,0\.23,0\.45,0\.22,/);
  const good = await agree(page, root);
  const state = (await root.getAttribute("data-state"))!;
  await page.keyboard.press("ArrowDown");
  await expect(root).toHaveAttribute("data-error", /ends: wall 2 has length 0/);
  await settled(root); // no answer still on its way: the state read now is the one kept
  await expect(root.locator(".cj-error")).toBeVisible();
  await expect(root).toHaveAttribute("data-state", state);
  expect(await values(root)).toEqual(good);
  // The next good move clears the message.
  await page.keyboard.press("ArrowLeft");
  await expect(root).toHaveAttribute("data-state", /,0\.44,0\.23,0\.45,0\.22,/);
  await expect(root).not.toHaveAttribute("data-error", /./);
  await expect(root.locator(".cj-error")).toBeHidden();
  await agree(page, root);
  // Input-to-DOM latency (window.casteljau.metrics): ten keyboard moves of the viewpoint, each awaited.
  const eye = root.locator(".cj-live .cj-handle").nth(14);
  await eye.focus();
  for (let i = 1; i <= 10; i++) {
    await page.keyboard.press("ArrowUp");
    await expect(root).toHaveAttribute("data-state", new RegExp(`~0\\.75,${String(Math.round(45 + i) / 100).replace(".", "\\.")}~`));
  }
  await settled(root);
  await agree(page, root);
  await expect.poll(async () => (await page.evaluate(() => window.casteljau.metrics.drawn["bsp"] ?? [])).length).toBeGreaterThanOrEqual(10);
  const drawn = (await page.evaluate(() => window.casteljau.metrics.drawn["bsp"] ?? [])).slice().sort((a, b) => a - b);
  console.log("bsp input-to-DOM ms", JSON.stringify({ n: drawn.length, median: drawn[Math.floor(drawn.length / 2)], all: drawn.map((x) => Math.round(x)) }));
});

// --- goldens (helpers.ts goldens()) ---------------------------------------------------------------
goldens({ chapter: "spatial", widget: "bsp" });
