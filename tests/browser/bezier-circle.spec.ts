// The quarter-circle figure (issue 17): the κ slider and field change the engine's radius error
// (summary data-values, cross-checked with window.casteljau.call), the presets set the engine's
// constants, keyboard steps, the deep link round-trips, a κ out of range is refused with the last
// good state kept; goldens (light and dark, desktop and phone, zh; en desktop light; static
// fallback), shot alone as bezier-deep.spec.ts shoots its figures.
import { expect, test, type Locator, type Page } from "@playwright/test";
import { allReady, settled, settledUrl } from "./helpers";

const fig = (page: Page) => page.locator('[data-widget="bezier-circle"]').first();
const values = async (root: Locator) => JSON.parse((await root.locator(".cj-summary").getAttribute("data-values")) ?? "null");
interface Circle { max_abs_error: number; max_error: number; min_error: number; error_at_half: number }
const engine = (page: Page, kappa: number) => page.evaluate((k) => window.casteljau.call<Circle>("bezier.circle_figure", { kappa: k, samples: 129 }), kappa);

test("κ: default midpoint on the circle, the minimax preset, keyboard, deep link and a refused κ", async ({ page }) => {
  test.setTimeout(180_000); // two page loads
  await page.goto("bezier/");
  await allReady(page);
  const root = fig(page);
  await settled(root);
  let v = await values(root);
  // The chapter's numbers (tests/engine/test_bezier_shape_length.py::test_circle_midpoint_kappa_puts_the_midpoint_on_the_circle).
  expect(v.kappa).toBe(v.kappa_midpoint);
  expect(Math.abs(v.error_at_half)).toBeLessThan(1e-15);
  expect(v.max_abs_error).toBeCloseTo(2.725e-4, 7);
  expect(v.min_error).toBeGreaterThan(-1e-15);
  // The minimax preset: the engine's constant, error ±1.961e-4.
  await root.getByRole("button", { name: "最大误差最小的 κ" }).click();
  await expect.poll(async () => (await values(root)).kappa).toBeCloseTo(0.551915, 6);
  v = await values(root);
  expect(v.kappa).toBe(v.kappa_minimax);
  expect(v.max_abs_error).toBeCloseTo(1.961e-4, 7);
  expect(v.max_error).toBeCloseTo(-v.min_error, 8);
  const e = await engine(page, v.kappa);
  expect(v.max_abs_error).toBe(e.max_abs_error);
  // Keyboard: the slider steps by 0.0001 (Shift: 0.001); the error grows either way from the minimax.
  const slider = root.getByRole("slider", { name: /κ/ });
  await slider.focus();
  await page.keyboard.press("Shift+ArrowRight");
  // (a range input may snap the value to its 0.0001 grid: 0.5529 or 0.55291...)
  await expect.poll(async () => (await values(root)).kappa).toBeGreaterThan(0.5528);
  v = await values(root);
  expect(v.kappa).toBeLessThan(0.5531);
  expect(v.max_abs_error).toBeGreaterThan(1.961e-4);
  expect(v.max_abs_error).toBe((await engine(page, v.kappa)).max_abs_error);
  await expect(root.locator(".cj-live .cj-plot")).toHaveAttribute("data-marker", /"x":0\.5/);
  await expect(root.locator(".cj-live .cj-bc-errors")).toContainText(`${(v.max_abs_error * 1e4).toFixed(3)} × 10⁻⁴`);
  // Deep link round trip.
  const url = await settledUrl(page, "bezier-circle");
  await page.goto(url);
  await allReady(page);
  await settled(fig(page));
  expect(await values(fig(page))).toEqual(v);
  // Bad input: κ = 0.7 is refused by the engine, the last good state stays.
  const good = await fig(page).getAttribute("data-state");
  const exact = fig(page).getByRole("spinbutton", { name: "κ =" });
  await exact.fill("0.7");
  await exact.press("Enter");
  await expect(fig(page)).toHaveAttribute("data-error", /kappa: must be in \[0\.5, 0\.6\]/);
  expect(await fig(page).getAttribute("data-state")).toBe(good);
  // The midpoint preset brings the default back.
  await fig(page).getByRole("button", { name: /中点落在圆上/ }).click();
  await expect.poll(async () => (await values(fig(page))).kappa).toBe(v.kappa_midpoint);
});
