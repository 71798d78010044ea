// The Bezier figure's toggles (issue 17): the control points' convex hull, the two halves of the
// split at t and the hodograph panel. Each checkbox (reached with Tab, toggled with Space) shows
// what the engine computed (the summary's data-values, cross-checked with window.casteljau.call),
// the toggles ride in the deep link (and links written before them still open), a refused state
// keeps the last good picture; goldens of figure 2 with all three on (light and dark, desktop and
// phone, zh; en desktop light), shot alone as visual.spec.ts shoots the Bezier figures.
import { expect, test, type Locator, type Page } from "@playwright/test";
import { allDrawn, allReady, alone, GOLDEN_DEVICES, settled, settledUrl } from "./helpers";

const second = (page: Page) => page.locator("[data-widget=bezier]").nth(1);
const values = async (root: Locator) => JSON.parse((await root.locator(".cj-summary").getAttribute("data-values")) ?? "null");
const close = (a: ArrayLike<number>, b: ArrayLike<number>, eps = 1e-12) => a.length === b.length && Array.from(a).every((v, i) => Math.abs(v - b[i]) <= eps);
const FIG2 = [[0.08, 0.15], [0.3, 0.85], [0.7, 0.85], [0.92, 0.15]];
const ALL_ON = "bezier/?bezier-2=0.08,0.15,0.3,0.85,0.7,0.85,0.92,0.15~0.5~1~1~1~1";

interface Fig {
  hull: Float64Array;
  left: Float64Array;
  right: Float64Array;
  hodograph: Float64Array;
  hodograph_scale: number;
  hodograph_polygon: Float64Array;
}
const engine = (page: Page, points: number[][], t: number) =>
  page.evaluate(([p, t]) => window.casteljau.call<Fig>("bezier.figure", { points: p, t, samples: 160 }).then((f) => ({ ...f, hull: Array.from(f.hull), left: Array.from(f.left), right: Array.from(f.right), hodograph: Array.from(f.hodograph), hodograph_polygon: Array.from(f.hodograph_polygon) })), [points, t] as const);

test("the three toggles: keyboard, the engine's hull, halves and hodograph, the deep link and reload", async ({ page }) => {
  test.setTimeout(180_000); // two page loads
  await page.goto("bezier/");
  await allReady(page);
  const root = second(page);
  // Off by default: nothing drawn.
  await expect(root.locator(".cj-live polygon.cj-hull")).toBeHidden();
  await expect(root.locator(".cj-live .cj-halves")).toBeHidden();
  await expect(root.locator(".cj-live svg.cj-hodo")).toBeHidden();
  // Keyboard: Tab from the basis checkbox reaches the hull checkbox; Space ticks it.
  await root.getByRole("checkbox", { name: "显示伯恩斯坦基函数" }).focus();
  await page.keyboard.press("Tab");
  const hull = root.getByRole("checkbox", { name: "显示控制点的凸包" });
  await expect(hull).toBeFocused();
  await page.keyboard.press("Space");
  await expect(hull).toBeChecked();
  await expect(root.locator(".cj-live polygon.cj-hull")).toBeVisible();
  await page.keyboard.press("Tab");
  await page.keyboard.press("Space");
  await page.keyboard.press("Tab");
  await page.keyboard.press("Space");
  await expect(root.getByRole("checkbox", { name: "显示在 t 处分割出的两段" })).toBeChecked();
  await expect(root.getByRole("checkbox", { name: "显示速端曲线 B′(t)" })).toBeChecked();
  await expect(root.locator(".cj-live svg.cj-hodo")).toBeVisible();
  await settled(root);
  // What is drawn is the engine's answer: the chapter's trapezoid, the table's columns, 3 (P_{i+1} - P_i).
  const want = await engine(page, FIG2, 0.5);
  let v = await values(root);
  expect(close(v.hull, want.hull)).toBe(true);
  expect(close(v.hull, [0.08, 0.15, 0.92, 0.15, 0.7, 0.85, 0.3, 0.85])).toBe(true);
  expect(close(v.left, [0.08, 0.15, 0.19, 0.5, 0.345, 0.675, 0.5, 0.675])).toBe(true);
  expect(close(v.right, [0.5, 0.675, 0.655, 0.675, 0.81, 0.5, 0.92, 0.15])).toBe(true);
  expect(close(v.hodograph, [0.66, 2.1, 1.2, 0, 0.66, -2.1])).toBe(true);
  expect(close(v.tangent, [0.93, 0])).toBe(true);
  await expect(root.locator(".cj-live .cj-hodo-caption")).toContainText("(0.930, 0.000)");
  const hullPts = await root.locator(".cj-live polygon.cj-hull").getAttribute("points");
  expect(hullPts).toBe("0.08,0.15 0.92,0.15 0.7,0.85 0.3,0.85");
  await expect(root.locator(".cj-live circle.cj-half-left")).toHaveCount(4);
  await expect(root.locator(".cj-live circle.cj-half-right")).toHaveCount(4);
  await expect(root.locator(".cj-live circle.cj-hodo-dot")).toHaveCount(3);
  const dots = await root.locator(".cj-live circle.cj-hodo-dot").evaluateAll((cs) => cs.flatMap((c) => [Number(c.getAttribute("cx")), Number(c.getAttribute("cy"))]));
  expect(close(dots, want.hodograph_polygon)).toBe(true);
  // The t slider moves the split: the halves meet at the engine's B(t).
  await root.locator("input[type=range]").fill("0.25");
  await expect.poll(async () => (await values(root)).t).toBe(0.25);
  v = await values(root);
  const at = await engine(page, FIG2, 0.25);
  expect(close(v.left, at.left) && close(v.right, at.right)).toBe(true);
  expect(close(v.left.slice(-2), v.point) && close(v.right.slice(0, 2), v.point)).toBe(true);
  // Dragging P1 into the triangle P0 P2 P3 with the keyboard takes it off the hull (the chapter's claim).
  await root.locator(".cj-live .cj-handle").nth(1).focus();
  for (let i = 0; i < 7; i++) await page.keyboard.press("Shift+ArrowDown");
  for (let i = 0; i < 3; i++) await page.keyboard.press("Shift+ArrowRight");
  await expect(root).toHaveAttribute("data-state", /^0\.08,0\.15,0\.45,0\.5,/);
  await expect.poll(async () => (await values(root)).hull.length).toBe(6);
  // Deep link: the toggles are the last three fields; reload restores the same picture.
  await expect(page).toHaveURL(/bezier-2=.*~1~1~1$/);
  const url = await settledUrl(page, "bezier-2");
  const before = await values(root);
  await page.goto(url);
  await allReady(page);
  await settled(second(page));
  expect(await values(second(page))).toEqual(before);
  await expect(second(page).getByRole("checkbox", { name: "显示速端曲线 B′(t)" })).toBeChecked();
});

test("a link written before the toggles still opens (they default to off); a refused state keeps the picture", async ({ page }) => {
  await page.goto("bezier/?bezier-2=0.08,0.15,0.3,0.85,0.7,0.85,0.92,0.15~0.3~1");
  await allReady(page);
  const root = second(page);
  expect(await root.getAttribute("data-error")).toBeNull();
  await expect.poll(async () => (await values(root)).t).toBe(0.3);
  await expect(root.getByRole("checkbox", { name: "显示控制点的凸包" })).not.toBeChecked();
  // Bad input: a t typed outside [0, 1] is refused with the engine's message; the last good state stays.
  await root.getByRole("checkbox", { name: "显示控制点的凸包" }).check();
  await settled(root);
  const good = await root.getAttribute("data-state");
  const exact = root.getByRole("spinbutton", { name: "t =" });
  await exact.fill("1.5");
  await exact.press("Enter");
  await expect(root).toHaveAttribute("data-error", /t: must be in \[0, 1\]/);
  expect(await root.getAttribute("data-state")).toBe(good);
  await expect(root.locator(".cj-live polygon.cj-hull")).toBeVisible();
});

// --- goldens: figure 2 with the hull, the halves and the hodograph on --------------------------
for (const [device, options] of Object.entries(GOLDEN_DEVICES)) {
  for (const scheme of ["light", "dark"] as const) {
    test.describe(`goldens ${device}, ${scheme}`, () => {
      test.use({ ...options, colorScheme: scheme });
      for (const lang of ["zh", "en"]) {
        if (lang === "en" && (device !== "desktop" || scheme !== "light")) continue;
        test(`figure 2 with its toggles on, ${lang}`, async ({ page }) => {
          await page.goto(lang === "en" ? `en/${ALL_ON}` : ALL_ON);
          await allDrawn(page);
          await alone(page, 1);
          await expect(second(page)).toHaveScreenshot(`bezier-toggles-${lang}-${device}-${scheme}.png`);
        });
      }
    });
  }
}
