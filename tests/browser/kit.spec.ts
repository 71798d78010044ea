// The figure kit, tested through the Bezier figure: the plot marker follows t and shows the
// engine's values; keyboard path (slider steps, number field, play/pause); deep links (round
// trip, links written by the figures before the kit, a link the engine refuses); bad input
// keeps the last good state; reduced motion never animates on its own.
import { readFileSync } from "node:fs";
import { resolve } from "node:path";
import { expect, test, type Locator, type Page } from "@playwright/test";
import { allReady, settled, settledUrl } from "./helpers";

const spec = JSON.parse(readFileSync(resolve(__dirname, "../../widgets/bezier/spec.json"), "utf8"));
const T_MAX: number = spec.fields.t.range[1];

const fig = (page: Page, i: number) => page.locator("[data-widget=bezier]").nth(i);
const values = async (root: Locator) => JSON.parse((await root.locator(".cj-summary").getAttribute("data-values")) ?? "null");
const marker = async (root: Locator) => JSON.parse((await root.locator(".cj-plot").getAttribute("data-marker")) ?? "null");
const handles = (root: Locator) => root.locator(".cj-live .cj-handle").evaluateAll((hs) => hs.map((h) => [Number(h.getAttribute("cx")), Number(h.getAttribute("cy"))]));

test("the basis plot's marker follows t, with the engine's Bernstein weights", async ({ page }) => {
  await page.goto("bezier/");
  await allReady(page);
  const root = fig(page, 1); // the cubic with the basis plot
  await root.locator("input[type=range]").fill("0.25");
  await expect.poll(async () => (await values(root))?.t).toBe(0.25);
  await expect.poll(async () => (await marker(root))?.x).toBe(0.25);
  const m = await marker(root);
  const v = await values(root);
  // Known answer: b(i,3)(1/4) = C(3,i) (3/4)^(3-i) (1/4)^i = 27/64, 27/64, 9/64, 1/64.
  [27 / 64, 27 / 64, 9 / 64, 1 / 64].forEach((w, i) => expect(m.ys[i]).toBeCloseTo(w, 12));
  expect(v.weights).toEqual(m.ys);
  // Cross-checked with the engine's own functions, called by the test in the page.
  const points = await handles(root);
  const engine = await page.evaluate(async (points) => ({
    basis: Array.from(await window.casteljau.call<Float64Array>("bezier.bernstein", { n: 3, ts: [0.25] })),
    point: Array.from(await window.casteljau.call<Float64Array>("bezier.evaluate", { points, ts: 0.25 })),
  }), points);
  engine.basis.forEach((w, i) => expect(m.ys[i]).toBeCloseTo(w, 12));
  engine.point.forEach((c, i) => expect(v.point[i]).toBeCloseTo(c, 12));
  await expect(root.locator(".cj-summary")).toContainText("t = 0.250");
  await expect(root.locator(".cj-summary")).toContainText("0.422, 0.422, 0.141, 0.016");
  // The legend reads the weights at t when the pointer is away from the plot.
  await expect(root.locator(".cj-plot .u-legend")).toContainText("0.422");
});

test("keyboard: the t slider steps (Shift for big steps), the number field, play and pause", async ({ page }) => {
  await page.goto("en/bezier/");
  await allReady(page);
  const root = fig(page, 0);
  const slider = root.locator("input[type=range]");
  await slider.focus();
  await page.keyboard.press("ArrowRight");
  await expect.poll(async () => (await values(root))?.t).toBe(0.501);
  await page.keyboard.press("Shift+ArrowRight");
  await expect.poll(async () => (await values(root))?.t).toBe(0.551);
  await expect(slider).toHaveAttribute("aria-valuetext", "0.551");
  await page.keyboard.press("Tab");
  const exact = root.getByRole("spinbutton", { name: "t =" });
  await expect(exact).toBeFocused();
  await expect(exact).toHaveValue("0.551");
  await page.keyboard.press("Shift+ArrowDown");
  await expect.poll(async () => (await values(root))?.t).toBe(0.501);
  await page.keyboard.press("Tab");
  const play = root.locator("button.cj-play");
  await expect(play).toBeFocused();
  await expect(play).toHaveText("Play");
  await page.keyboard.press("Enter");
  await expect(play).toHaveAttribute("aria-pressed", "true");
  await expect(play).toHaveText("Pause");
  await expect.poll(async () => (await values(root))?.t).not.toBe(0.501); // t moves
  await page.keyboard.press("Enter");
  await expect(play).toHaveAttribute("aria-pressed", "false");
  await settled(root); // the answer to the last frame's state may still land
  const paused = await root.getAttribute("data-state");
  await page.waitForTimeout(500);
  expect(await root.getAttribute("data-state")).toBe(paused);
});

test.describe("reduced motion", () => {
  test.use({ reducedMotion: "reduce" });
  test("play/pause starts paused and nothing moves on its own", async ({ page }) => {
    await page.goto("bezier/");
    await allReady(page);
    const root = fig(page, 1);
    await expect(root.locator("button.cj-play")).toHaveAttribute("aria-pressed", "false");
    const state = await root.getAttribute("data-state");
    await page.waitForTimeout(500);
    expect(await root.getAttribute("data-state")).toBe(state);
  });
});

test("deep links written before the kit open the same state, and round-trip unchanged", async ({ page }) => {
  test.slow(); // two page loads, each booting Python
  // The encoding of the pre-kit widgets/bezier.ts (main at 88d7622): points flat, t, basis 1/0,
  // in this order, which the spec must keep; the fields added since (the hull, halves and
  // hodograph toggles) follow and are optional in a link (urlRequired), off when absent.
  expect(spec.url.slice(0, 3)).toEqual(["points", "t", "basis"]);
  expect(spec.urlRequired).toBe(3);
  const added = "~0".repeat(spec.url.length - 3); // the figure now writes them, off
  const old1 = "0.1,0.2,0.5,0.9,0.9,0.2~0.75~1";
  const old2 = "0.08,0.15,0.3,0.85,0.7,0.85,0.92,0.15,0.95,0.5~0.25~0";
  await page.goto(`bezier/?bezier=${old1}&bezier-2=${old2}`);
  await allReady(page);
  const a = fig(page, 0), b = fig(page, 1);
  expect(await handles(a)).toEqual([[0.1, 0.2], [0.5, 0.9], [0.9, 0.2]]);
  expect(await handles(b)).toHaveLength(5);
  await expect(a.locator("input[type=range]")).toHaveValue("0.75");
  await expect(b.locator("input[type=range]")).toHaveValue("0.25");
  await expect(a.locator(".cj-plot")).toBeVisible(); // basis 1: the plot shows, though this figure's default hides it
  await expect(b.locator(".cj-plot")).toBeHidden();
  await expect(a).toHaveAttribute("data-state", old1 + added);
  await expect(b).toHaveAttribute("data-state", old2 + added);
  await expect(b.locator(".cj-degree")).toContainText("4");
  await expect.poll(() => new URL(page.url()).searchParams.get("bezier")).toBe(old1 + added);
  // Change one figure; reload; both come back as they were.
  await a.locator(".cj-live .cj-handle").first().focus();
  await page.keyboard.press("ArrowUp");
  const moved = "0.1,0.21,0.5,0.9,0.9,0.2~0.75~1" + added;
  await expect(a).toHaveAttribute("data-state", moved);
  const url = await settledUrl(page, "bezier");
  await page.goto(url);
  await allReady(page);
  await expect(fig(page, 0)).toHaveAttribute("data-state", moved);
  await expect(fig(page, 1)).toHaveAttribute("data-state", old2 + added);
});

test("a deep link the engine refuses opens the default state and says why, without reloading", async ({ page }) => {
  await page.goto(`bezier/?bezier=0.1,0.2,0.5,0.9,0.9,0.2~${T_MAX + 0.5}~1`);
  await allReady(page);
  const root = fig(page, 0);
  // The engine's reason names the argument and its value (its exact wording is the engine's).
  await expect(root).toHaveAttribute("data-error", new RegExp(`^ValueError: t: .*${T_MAX + 0.5}`));
  await expect(root.locator(".cj-error")).toBeVisible();
  await expect(root.locator(".cj-error")).toContainText("默认状态");
  await expect(root.locator(".cj-error")).toContainText(await root.getAttribute("data-error") ?? "-");
  // The default state of this figure (the page's data-points, data-t, data-basis).
  await expect(root).toHaveAttribute("data-state", "0.1,0.2,0.5,0.9,0.9,0.2~0.5~0" + "~0".repeat(spec.url.length - 3)); // the toggles off
  expect(await handles(root)).toEqual([[0.1, 0.2], [0.5, 0.9], [0.9, 0.2]]);
  expect(new URL(page.url()).searchParams.has("bezier")).toBe(false);
  expect(await page.evaluate(() => performance.getEntriesByType("navigation").map((e) => (e as PerformanceNavigationTiming).type))).toEqual(["navigate"]);
  // The figure works: the next change clears the message.
  await root.locator("input[type=range]").fill("0.3");
  await expect(root.locator(".cj-error")).toBeHidden();
  await expect(root).not.toHaveAttribute("data-error", /.*/);
});

test("a number out of range shows the engine's message and keeps the last good state", async ({ page }) => {
  await page.goto("bezier/");
  await allReady(page);
  const root = fig(page, 1);
  const exact = root.getByRole("spinbutton", { name: "t =" });
  await exact.fill("0.3");
  await exact.press("Enter");
  await expect.poll(async () => (await values(root))?.t).toBe(0.3);
  const good = await root.getAttribute("data-state");
  const trace = await root.locator(".cj-live .cj-trace").getAttribute("points");
  await exact.fill(String(T_MAX + 0.5));
  await exact.press("Enter");
  await expect(root).toHaveAttribute("data-error", new RegExp(`^ValueError: t: .*${T_MAX + 0.5}`));
  await expect(root.locator(".cj-error")).toContainText("输入有误");
  await expect(exact).toHaveValue("0.3"); // the controls roll back
  await expect(root.locator("input[type=range]")).toHaveValue("0.3");
  expect(await root.getAttribute("data-state")).toBe(good);
  expect(await root.locator(".cj-live .cj-trace").getAttribute("points")).toBe(trace);
  expect((await values(root)).t).toBe(0.3);
});
