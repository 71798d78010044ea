// The index figure of the mesh chapter (widgets/meshindex): each control (columns, rows, winding,
// the step slider with its keyboard path, previous/next) changes the engine-reported state (the
// summary's data-values, cross-checked with window.casteljau.call("mesh.index_figure")); a column
// count the engine refuses shows its message and keeps the last good state; deep-link round trip;
// goldens (default state; light and dark; 1280 px and 390 px phone; static fallback without
// JavaScript), each figure shot alone as in quadtree.spec.ts.
import { expect, test, type Locator, type Page } from "@playwright/test";
import { readFileSync } from "node:fs";
import { resolve } from "node:path";
import { allReady, goldens, settled, settledUrl } from "./helpers";

const spec = JSON.parse(readFileSync(resolve(__dirname, "../../widgets/meshindex/spec.json"), "utf8"));
const view = spec.view;

const fig = (page: Page) => page.locator('[data-widget="meshindex"]');
const values = async (root: Locator) => {
  await settled(root);
  return JSON.parse((await root.locator(".cj-summary").getAttribute("data-values")) ?? "null");
};
type Answer = { faces: ArrayLike<number>; labels: ArrayLike<number>; quad_indices: ArrayLike<number>; phase: string; step: number; steps: number; current_vertex: number; current_face: number; loop_x: number; loop_y: number };
const engine = (page: Page, x: number, y: number, winding: string, step: number) =>
  page.evaluate(
    (a) => window.casteljau.call<Answer>("mesh.index_figure", a),
    { x_size: x, y_size: y, winding, step, box_width: view.box[0], box_height: view.box[1], shrink: view.shrink, label_dx: view.labelOffset[0], label_dy: view.labelOffset[1] },
  );
/** The figure's values agree with the engine's answer for the same arguments. */
async function agrees(page: Page, root: Locator) {
  const v = await values(root);
  const e = await engine(page, v.x, v.y, v.winding, v.step);
  expect([v.phase, v.step, v.steps, v.current_vertex, v.current_face, v.loop_x, v.loop_y]).toEqual([e.phase, e.step, e.steps, e.current_vertex, e.current_face, e.loop_x, e.loop_y]);
  expect([v.faces, v.labels, v.quad_indices]).toEqual([Array.from(e.faces), Array.from(e.labels), Array.from(e.quad_indices)]);
  return v;
}

test("step slider, keyboard, previous/next, winding and grid size change the engine's figure; a refused size keeps the last good state", async ({ page }) => {
  test.setTimeout(120_000);
  await page.goto("mesh/");
  await allReady(page);
  const root = fig(page);
  // Default (docs/mesh.md): the finished 3 x 2 grid, counter-clockwise, 25 steps.
  let v = await agrees(page, root);
  expect([v.x, v.y, v.winding, v.phase, v.step, v.steps, v.vertex_count, v.triangle_count]).toEqual([3, 2, "ccw", "done", 25, 25, 12, 12]);
  await expect(root.locator(".cj-live .cj-tri.cj-added")).toHaveCount(12);
  await expect(root.locator(".cj-live .cj-vlabel")).toHaveCount(12);
  await expect(root.locator(".cj-live .cj-entry.cj-added")).toHaveCount(36);
  await expect(root.getByRole("button", { name: "下一步" })).toBeDisabled();
  // Previous: the last triangle (11) of quad 5 was the last step.
  await root.getByRole("button", { name: "上一步" }).click();
  v = await agrees(page, root);
  expect([v.phase, v.step, v.current_face, v.quad_indices]).toEqual(["triangles", 24, 11, [6, 7, 10, 7, 11, 10]]);
  await expect(root.locator(".cj-live .cj-meshindex-row.cj-current .cj-entry.cj-new")).toHaveText(["7", "11", "10"]);
  await expect(root.getByRole("button", { name: "下一步" })).toBeEnabled();
  // The slider: step 13 is quad 0's first triangle (0, 1, 4) (docs/mesh.md: quad 0 writes 0, 1, 4, 1, 5, 4).
  const slider = root.getByRole("slider", { name: "步骤" });
  await slider.fill("13");
  v = await agrees(page, root);
  expect([v.phase, v.current_face, v.face_slice, v.quad_indices]).toEqual(["triangles", 0, [0, 3], [0, 1, 4, 1, 5, 4]]);
  await expect(root.locator(".cj-live .cj-tri.cj-new")).toHaveCount(1);
  await expect(root.locator(".cj-live .cj-entry.cj-new")).toHaveText(["0", "1", "4"]);
  await expect(slider).toHaveAttribute("aria-valuetext", "第 13 步，共 25 步");
  // Keyboard: left arrow back into the vertex loop (vertex 11), Shift+left five more (vertex 6 at (2, 1)).
  await slider.focus();
  await page.keyboard.press("ArrowLeft");
  v = await agrees(page, root);
  expect([v.phase, v.step, v.current_vertex, v.faces_shown]).toEqual(["vertices", 12, 11, 0]);
  await page.keyboard.press("Shift+ArrowLeft");
  v = await agrees(page, root);
  expect([v.step, v.current_vertex, v.loop_x, v.loop_y, v.vertices_shown]).toEqual([7, 6, 2, 1, 7]);
  await expect(root.locator(".cj-live .cj-vlabel")).toHaveCount(7);
  await expect(root.locator(".cj-live .cj-vlabel.cj-new")).toHaveText("6");
  await expect(root.locator(".cj-live .cj-meshindex-step")).toHaveText("顶点循环：y = 1，x = 2，i = y·(x_size+1) + x = 6。");
  // Next: step 8, vertex 7.
  await root.getByRole("button", { name: "下一步" }).click();
  v = await agrees(page, root);
  expect([v.step, v.current_vertex]).toEqual([8, 7]);
  // Winding: clockwise swaps each triangle's last two indices; the labels stay.
  const ccwFaces = v.faces;
  await root.getByRole("radio", { name: "顺时针（Unity）" }).click();
  await expect.poll(async () => (await values(root)).winding).toBe("cw");
  v = await agrees(page, root);
  expect(v.faces).toEqual(ccwFaces.map((_: number, i: number) => ccwFaces[i - (i % 3) + [0, 2, 1][i % 3]]));
  expect(v.step).toBe(8);
  // Columns: 6 -> the same step on a 7-wide row of vertices: vertex 7 is (0, 1).
  const cols = root.getByRole("spinbutton", { name: "列数 x_size" });
  await cols.fill("6");
  await cols.press("Enter");
  await expect.poll(async () => (await values(root)).x).toBe(6);
  v = await agrees(page, root);
  expect([v.steps, v.current_vertex, v.loop_x, v.loop_y]).toEqual([7 * 3 + 24 + 1, 7, 0, 1]);
  // Bad input: 7 columns is refused with the engine's message; the last good state stays.
  const state = await root.getAttribute("data-state");
  await cols.fill("7");
  await cols.press("Enter");
  await expect(root).toHaveAttribute("data-error", /x_size: must be in \[1, 6\], got 7/);
  await expect(root.locator(".cj-error")).toBeVisible();
  await expect(root).toHaveAttribute("data-state", state!);
  expect(await values(root)).toEqual(v);
  // Rows 4: a good value clears the message.
  const rows = root.getByRole("spinbutton", { name: "行数 y_size" });
  await rows.fill("4");
  await rows.press("Enter");
  await expect.poll(async () => (await values(root)).y).toBe(4);
  await expect(root).not.toHaveAttribute("data-error", /./);
  v = await agrees(page, root);
  expect([v.x, v.y, v.steps]).toEqual([6, 4, 84]);
});

test("the deep link restores the step, size and winding", async ({ page }) => {
  test.setTimeout(120_000);
  await page.goto("en/mesh/?meshindex=4~3~cw~27");
  await allReady(page);
  const root = fig(page);
  let v = await agrees(page, root);
  // V = 20, so step 27 is triangle 6: quad 3 = (3, 0), vi = 3
  expect([v.x, v.y, v.winding, v.phase, v.current_face, v.loop_x, v.loop_y]).toEqual([4, 3, "cw", "triangles", 6, 3, 0]);
  await expect(root.locator(".cj-live .cj-meshindex-step")).toHaveText("Triangle loop: quad (x, y) = (3, 0), vi = 3; triangle 6 (3, 8, 4) goes into indices[18:21].");
  await root.getByRole("button", { name: "Next step" }).click();
  await expect.poll(async () => (await values(root)).step).toBe(28);
  const url = await settledUrl(page, "meshindex");
  const s = await root.getAttribute("data-state");
  v = await values(root);
  await page.goto(url);
  await allReady(page);
  await expect(fig(page)).toHaveAttribute("data-state", s!);
  expect(await values(fig(page))).toEqual(v);
});

// --- goldens (helpers.ts goldens(): desktop and phone, light and dark, zh and en, the fallback) ---
goldens({ chapter: "mesh", widget: "meshindex" });
