// The joined-cubics figure's linked view (issue 17): the speed and direction plots under the curves
// share the figure's one state, so a drag or a key in the curve view redraws them, and the step at
// the join is the engine's (window.casteljau.call): a speed step for G1-not-C1, none for C1, a
// direction step by the engine's angle for C0-not-G1. Goldens: bezier-deep.spec.ts shoots the figure.
import { expect, test, type Locator, type Page } from "@playwright/test";
import { allReady, settled } from "./helpers";

const fig = (page: Page) => page.locator('[data-widget="bezier-join"]').first();
const values = async (root: Locator) => JSON.parse((await root.locator(".cj-summary").getAttribute("data-values")) ?? "null");
const markers = (root: Locator) => root.locator(".cj-live .cj-plot").evaluateAll((ps) => ps.map((p) => JSON.parse((p as HTMLElement).dataset.marker ?? "null")));
interface Join { u_fraction: Float64Array; speed: Float64Array; direction_deg: Float64Array; angle_deg: number }
const engine = (page: Page, points: number[][], h1: number) =>
  page.evaluate(([p, h1]) => window.casteljau.call<Join>("bezier.join_figure", { points: p, intervals: [1, h1], samples: 96 }).then((f) => ({ u: Array.from(f.u_fraction), speed: Array.from(f.speed), dir: Array.from(f.direction_deg), angle: f.angle_deg })), [points, h1] as const);
const JOIN = [[0.05, 0.15], [0.12, 0.55], [0.35, 0.6], [0.5, 0.6], [0.8, 0.6], [0.95, 0.45], [0.75, 0.1]];

test("the linked plots: a speed step for G1 without C1, none for C1, a direction step when G1 fails", async ({ page }) => {
  await page.goto("bezier/");
  await allReady(page);
  const root = fig(page);
  await expect(root.locator(".cj-live .cj-plot")).toHaveCount(2);
  await settled(root);
  // Default: G1, speed 0.45 -> 0.9 at the join (tests/engine/test_bezier_shape_length.py::test_join_plots_show_the_chapter_cases).
  let v = await values(root);
  expect(v.speed_step[0]).toBeCloseTo(0.45, 12);
  expect(v.speed_step[1]).toBeCloseTo(0.9, 12);
  expect(v.direction_step[1] - v.direction_step[0]).toBeCloseTo(0, 9);
  let e = await engine(page, JOIN, 1);
  // The plots' markers sit at the join (u = h0 / (h0 + h1) = 0.5) at the engine's leaving values.
  let [sm, dm] = await markers(root);
  expect(sm.x).toBe(e.u[96]);
  expect(sm.x).toBe(0.5);
  expect(sm.ys[0]).toBe(e.speed[96]);
  expect(dm.ys[0]).toBe(e.dir[96]);
  // h1 = 2 by typing: C1, no step; the join moves to u = 1/3 in the plots.
  const exact = root.getByRole("spinbutton", { name: "h₁ =" });
  await exact.fill("2");
  await exact.press("Enter");
  await expect.poll(async () => (await values(root)).c1).toBe(true);
  v = await values(root);
  expect(v.speed_step[1] - v.speed_step[0]).toBeCloseTo(0, 12);
  e = await engine(page, JOIN, 2);
  await expect.poll(async () => (await markers(root))[0].x).toBe(e.u[96]);
  expect(e.u[96]).toBeCloseTo(1 / 3, 12);
  // Keyboard in the curve view: Q1 up by 0.01 breaks G1; the direction plot steps by the engine's angle.
  await root.locator(".cj-live .cj-handle").nth(4).focus();
  await page.keyboard.press("ArrowUp");
  await expect.poll(async () => (await values(root)).g1).toBe(false);
  await settled(root);
  v = await values(root);
  const bent = JOIN.map((p, i) => (i === 4 ? [0.8, 0.61] : p));
  e = await engine(page, bent, 2);
  expect(v.direction_step[1] - v.direction_step[0]).toBeCloseTo(e.angle, 9);
  expect(e.angle).toBeCloseTo(1.909, 3);
  [sm, dm] = await markers(root);
  expect(dm.ys[0]).toBe(e.dir[96]);
});
