// The UV-seam figure (widgets/seam/, figure 5 of the mesh chapter): the canvas matches its moderngl
// reference (widgets/seam/reference.py, tests/browser/seam-states.json) as the checkboxes switch the
// welded normals, the seam line, the texture and the tangent frames; the counts and the seam angle
// the figure reports are the engine's (mesh.cylinder through window.casteljau.call); the quad
// counts move with the keyboard; a deep link round-trips; a count the engine refuses shows its
// message and keeps the last good picture. Goldens: the live figure (desktop and phone, light and
// dark, zh and en) and its static fallback, each shot alone.
import { readFileSync } from "node:fs";
import { resolve } from "node:path";
import { expect, test, type Locator, type Page } from "@playwright/test";
import { encode, loadSpec, type State } from "../../widgets/kit/spec";
import { GOLDEN_DEVICES, allDrawn, allReady, alone, latencies, settled, settledUrl } from "./helpers";
import { compareCanvas, matchesReference } from "./reference";

const specJson = JSON.parse(readFileSync(resolve(__dirname, "../../widgets/seam/spec.json"), "utf8"));
const spec = loadSpec(specJson);
const states: Record<string, State> = JSON.parse(readFileSync(resolve(__dirname, "seam-states.json"), "utf8"));
const full = (s: State) => ({ ...Object.fromEntries(Object.entries(specJson.fields).map(([k, f]) => [k, (f as { default: unknown }).default])), ...s }) as State;
const fig = (page: Page) => page.locator("[data-widget=seam]").first();
const values = async (root: Locator) => JSON.parse((await root.locator(".cj-summary").getAttribute("data-values")) ?? "null");
const shot = { stylePath: resolve(__dirname, "unstick.css") };

/** The figure's counts and seam angle are mesh.cylinder's for its quad counts and weld switch. */
async function expectEngine(page: Page, root: Locator, x: number, y: number, weld: boolean) {
  const c = await page.evaluate((a) => window.casteljau.call("mesh.cylinder", a), { x_size: x, y_size: y, weld });
  const v = await values(root);
  expect(v.vertex_count).toBe(c.vertex_count);
  expect(v.shared_vertex_count).toBe(c.shared_vertex_count);
  expect(v.seam_angle_deg).toBeCloseTo(c.seam_angle_deg, 9);
  expect(v.seam_vertices).toEqual(Array.from(c.seam as ArrayLike<number>));
  return v;
}

test("seam: reference renders as the checkboxes change; counts and seam angle are the engine's; keyboard", async ({ page }) => {
  test.setTimeout(180_000);
  await page.goto("en/mesh/");
  await allReady(page);
  const root = fig(page);
  await root.scrollIntoViewIfNeeded();
  await expect(root).toHaveAttribute("data-state", encode(spec, full(states.default)));
  await matchesReference(root, "seam-default");
  let v = await expectEngine(page, root, 8, 4, false);
  expect([v.vertex_count, v.shared_vertex_count, v.triangle_count]).toEqual([45, 40, 64]);
  expect(v.seam_angle_deg).toBeCloseTo(45, 9);
  await expect(root.locator(".cj-live .cj-stats")).toHaveText("45 vertices (40 distinct positions), 64 triangles; the seam's normals are 45.0° apart");

  const box = (name: string) => root.getByRole("checkbox", { name });
  const toggle = async (name: string, want: string) => {
    await box(name).click();
    await expect(root).toHaveAttribute("data-state", encode(spec, full(states[want])));
    await settled(root);
    await matchesReference(root, `seam-${want}`);
  };
  await toggle("Weld the seam's normals", "welded");
  v = await expectEngine(page, root, 8, 4, true);
  expect(v.seam_angle_deg).toBeCloseTo(0, 9);
  // the crease is gone: the welded canvas is far from the unwelded reference (mean 3.1/255, 8 % of pixels by > 16)
  expect((await compareCanvas(root, readFileSync(resolve(__dirname, "../../.cache/reference/seam-default.png")))).fractionOver16).toBeGreaterThan(0.04);
  await expect(root.locator(".cj-summary")).toContainText("the seam's normals are 0.0° apart (welded)");
  await box("Weld the seam's normals").click();
  await toggle("UV checker texture", "texture");
  await box("UV checker texture").click();
  await toggle("Draw tangent frames (T, B, N)", "frames");
  v = await values(root);
  expect(v.handedness.length).toBe(45);
  expect(v.handedness.every((w: number) => w === 1)).toBe(true); // N x T = +z, the direction of v
  await box("Weld the seam's normals").click();
  await toggle("UV checker texture", "welded-frames");

  const lat = (await latencies(page, "seam", 4)).slice().sort((a, b) => a - b);
  console.log(`seam input-to-paint latencies (ms): ${lat.map((x) => x.toFixed(1)).join(", ")}; median ${lat[Math.floor(lat.length / 2)].toFixed(1)}`);
  expect(lat.length).toBeGreaterThanOrEqual(4);

  // the quad counts from the keyboard: ArrowUp adds one quad around (9 x 4: 50 vertices, 45 positions)
  const around = root.getByLabel("Quads around");
  await around.focus();
  await page.keyboard.press("ArrowUp");
  await expect(root).toHaveAttribute("data-state", /^9~4~1~1~1~1~/);
  await settled(root);
  v = await expectEngine(page, root, 9, 4, true);
  expect([v.vertex_count, v.shared_vertex_count]).toEqual([50, 45]);
  // the coarsest tube, no seam line, typed in
  for (const [label, n] of [["Quads around", "3"], ["Quads along the axis", "1"]]) {
    await root.getByLabel(label).fill(n);
    await root.getByLabel(label).press("Enter");
  }
  for (const name of ["Weld the seam's normals", "Mark the seam", "UV checker texture", "Draw tangent frames (T, B, N)"]) await box(name).click();
  await expect(root).toHaveAttribute("data-state", encode(spec, full(states.coarse)));
  await settled(root);
  v = await expectEngine(page, root, 3, 1, false);
  expect(v.seam_angle_deg).toBeCloseTo(120, 9); // 360 / 3
  await matchesReference(root, "seam-coarse");
});

test("seam: a deep link round-trips, and a count the engine refuses keeps the last good picture", async ({ page }) => {
  test.setTimeout(180_000);
  const s = full(states["welded-frames"]);
  await page.goto(`en/mesh/?seam=${encodeURIComponent(encode(spec, s))}`);
  await allReady(page);
  const root = fig(page);
  await root.scrollIntoViewIfNeeded();
  await expect(root).toHaveAttribute("data-state", encode(spec, s));
  await matchesReference(root, "seam-welded-frames");
  // orbit from the keyboard; the link keeps the view
  const canvas = root.locator(".cj-live canvas.cj-canvas");
  await canvas.focus();
  await page.keyboard.press("ArrowLeft");
  const url = await settledUrl(page, "seam");
  const fields = new URL(url).searchParams.get("seam")!.split("~");
  expect(Number(fields[spec.url.indexOf("yaw")])).toBeCloseTo(Number(s.yaw) + specJson.view.orbit.keyStep, 3);
  await page.goto(url);
  await allReady(page);
  await expect(fig(page)).toHaveAttribute("data-state", fields.join("~"));
  // two quads around cannot close a tube: the engine's message, the last good state and picture kept
  await page.goto(`en/mesh/?seam=${encodeURIComponent(encode(spec, s))}`);
  await allReady(page);
  const field = fig(page).getByLabel("Quads around");
  await field.fill("2");
  await field.press("Enter");
  const message = await page.evaluate(() => window.casteljau.call("mesh.seam_figure", { x_size: 2, y_size: 4 }).then(() => "accepted", (e: Error) => e.message));
  expect(message).toMatch(/x_size: must be in \[3, 64\], got 2/);
  await expect(fig(page)).toHaveAttribute("data-error", message);
  await expect(fig(page).locator(".cj-error")).toContainText(message);
  await expect(fig(page)).toHaveAttribute("data-state", encode(spec, s));
  await expect(field).toHaveValue("8");
  await fig(page).scrollIntoViewIfNeeded();
  await matchesReference(fig(page), "seam-welded-frames");
});

const PAGES = { zh: "mesh/", en: "en/mesh/" };
for (const [device, options] of Object.entries(GOLDEN_DEVICES)) {
  for (const scheme of ["light", "dark"] as const) {
    test.describe(`seam golden, ${device}, ${scheme}`, () => {
      test.use({ ...options, colorScheme: scheme });
      for (const [lang, path] of Object.entries(PAGES)) {
        test(`live seam figure of /${path}`, async ({ page }) => {
          await page.goto(path);
          await allDrawn(page);
          await alone(page, "seam");
          await expect(fig(page)).toHaveScreenshot(`seam-${lang}-${device}-${scheme}.png`, shot);
        });
      }
    });
  }
  test.describe(`seam golden, ${device}, without JavaScript`, () => {
    test.use({ ...options, javaScriptEnabled: false });
    for (const [lang, path] of Object.entries(PAGES)) {
      test(`static seam fallback of /${path}`, async ({ page }) => {
        await page.goto(path);
        await page.evaluate(() => document.fonts.ready.then(() => undefined));
        await alone(page, "seam");
        await expect(fig(page).locator(".cj-fallback img")).toHaveJSProperty("complete", true);
        await expect(fig(page)).toHaveScreenshot(`seam-${lang}-${device}-fallback.png`, shot);
      });
    }
  });
}
