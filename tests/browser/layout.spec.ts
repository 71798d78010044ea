// Layout: no page scrolls horizontally at phone widths (live figures, controls wrapped), and
// print: a live figure prints its current state without controls (not the static fallback).
import { expect, test } from "@playwright/test";
import { allDrawn, PAGES } from "./helpers";

for (const width of [360, 390]) {
  test.describe(`${width} px wide`, () => {
    test.use({ viewport: { width, height: 800 }, deviceScaleFactor: 2, hasTouch: true, isMobile: true });
    for (const path of PAGES) {
      test(`/${path} does not scroll horizontally at ${width} px`, async ({ page }) => {
        await page.goto(path);
        await allDrawn(page);
        const { scroll, client } = await page.evaluate(() => ({ scroll: document.documentElement.scrollWidth, client: document.documentElement.clientWidth }));
        expect(scroll, `/${path} is ${scroll} px wide in a ${client} px window`).toBeLessThanOrEqual(client);
      });
    }
  });
  test.describe(`${width} px wide, without JavaScript`, () => {
    // The static fallbacks and the theme's header as a reader without JavaScript gets them (the
    // language menu once reached past the viewport there: 409 px at 390).
    test.use({ viewport: { width, height: 800 }, deviceScaleFactor: 2, hasTouch: true, isMobile: true, javaScriptEnabled: false });
    for (const path of PAGES) {
      test(`/${path} does not scroll horizontally at ${width} px without JavaScript`, async ({ page }) => {
        await page.goto(path);
        const { scroll, client } = await page.evaluate(() => ({ scroll: document.documentElement.scrollWidth, client: document.documentElement.clientWidth }));
        expect(scroll, `/${path} is ${scroll} px wide in a ${client} px window`).toBeLessThanOrEqual(client);
      });
    }
  });
}

test("/bezier/ prints its figures' current state without controls", async ({ page }) => {
  await page.goto("bezier/");
  await allDrawn(page);
  const root = page.locator("[data-widget=bezier]").nth(1);
  await root.locator("input[type=range]").fill("0.25"); // the current state, not the default
  await expect(root).toHaveAttribute("data-state", /~0.25~1~0~0~0$/); // t, basis, then the hull, halves and hodograph toggles (off)
  await page.emulateMedia({ media: "print" });
  const roots = page.locator("[data-widget]");
  for (let i = 0; i < (await roots.count()); i++) {
    const r = roots.nth(i);
    await expect(r.locator(".cj-controls")).toBeHidden();
    // The de Casteljau figures draw svg.cj-bezier; the chapter's other figures their own drawing.
    const drawing = (await r.getAttribute("data-widget")) === "bezier" ? ".cj-live svg.cj-bezier" : ".cj-live svg";
    await expect(r.locator(drawing).first()).toBeVisible();
    await expect(r.locator(".cj-fallback")).toBeHidden();
  }
  await expect(root.locator(".cj-plot canvas").first()).toBeVisible();
  const pdf = await page.pdf({ format: "A4", printBackground: true });
  expect(pdf.subarray(0, 5).toString("latin1")).toBe("%PDF-");
  // The live basis plots are canvases, which print as images; the fallback's plot is vector
  // SVG. Two figures show the basis, so at least two images prove the live figures printed.
  const images = pdf.toString("latin1").match(/\/Subtype\s*\/Image/g) ?? [];
  expect(images.length).toBeGreaterThanOrEqual(2);
});
