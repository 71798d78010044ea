// Shared helpers of the browser suite.
import { readFileSync } from "node:fs";
import { resolve } from "node:path";
import { expect, test, type Locator, type Page } from "@playwright/test";
import { BASE } from "./playwright.config";

/** Every page of the book, Chinese then English, in the order of mkdocs.yml's nav (the one list
 *  of chapters): "index.md" is the home page "", "x.md" is "x/". */
export const PAGES: string[] = (() => {
  const yml = readFileSync(resolve(__dirname, "../../mkdocs.yml"), "utf8");
  const nav = /^nav:\n((?:  - .*\n)+)/m.exec(yml);
  if (!nav) throw new Error("mkdocs.yml: no nav list");
  const files = [...nav[1].matchAll(/^  - (?:.*: )?([\w-]+)\.md$/gm)].map((m) => m[1]);
  const paths = files.map((f) => (f === "index" ? "" : `${f}/`));
  return [...paths, ...paths.map((p) => `en/${p}`)];
})();

/** Collect requests that leave the page's origin, console errors and page errors. */
export function watch(page: Page) {
  const foreign: string[] = [];
  const errors: string[] = [];
  const origin = new URL(BASE).origin;
  page.on("request", (r) => {
    const u = r.url();
    if (!u.startsWith(origin) && !u.startsWith("data:") && !u.startsWith("blob:")) foreign.push(u);
  });
  page.on("console", (m) => {
    if (m.type() === "error") errors.push(m.text());
  });
  page.on("pageerror", (e) => errors.push(e.message));
  return { foreign, errors };
}

/** Wait until every figure on the page is interactive (never on time). */
export async function allReady(page: Page) {
  const roots = page.locator("[data-widget]");
  const n = await roots.count();
  for (let i = 0; i < n; i++) await expect(roots.nth(i)).toHaveAttribute("data-ready", "true");
  return n;
}

/**
 * Wait until figure `root` has no engine answer coming and its data-state has held for one
 * poll interval. The kit sets aria-busy while any answer the figure waits for is in flight or
 * queued: its state's request, and a `k.latest`/`k.ask` call (a gizmo or arcball drag asks the
 * engine for the new angles before it sets the state; frame.busy counts both, so there is no
 * idle gap between the two). The hold is a second guard, for input still being dispatched.
 * Its data-state and data-values are then those of the last input.
 */
export async function settled(root: Locator) {
  let last: string | null = null;
  await expect.poll(async () => {
    const busy = (await root.getAttribute("aria-busy")) === "true";
    const now = await root.getAttribute("data-state");
    const held = !busy && now !== null && now === last;
    last = now;
    return held;
  }, { intervals: [250] }).toBe(true);
}

/**
 * The page URL once figure `id` has written its current state (`data-state`) into it:
 * figures update the URL at most a few times a second, the last state always landing.
 */
export async function settledUrl(page: Page, id: string): Promise<string> {
  const root = page.locator(`[data-widget][data-id="${id}"]`);
  await settled(root);
  await expect.poll(async () => {
    const want = await root.getAttribute("data-state");
    return want !== null && new URL(page.url()).searchParams.get(id) === want;
  }).toBe(true);
  return page.url();
}

/**
 * Figure `id`'s input-to-paint latencies (ms) once at least `n` are recorded: the kit records
 * one on the animation frame after an input's answer is drawn, so a read right after the DOM
 * changed may come one frame early.
 */
export async function latencies(page: Page, id: string, n = 1): Promise<number[]> {
  await expect.poll(() => page.evaluate((i) => window.casteljau.metrics.latency[i]?.length ?? 0, id)).toBeGreaterThanOrEqual(n);
  return page.evaluate((i) => window.casteljau.metrics.latency[i], id);
}

/** Wait until every figure is interactive and every visible plot has painted, fonts loaded. */
export async function allDrawn(page: Page) {
  const n = await allReady(page);
  const plots = page.locator(".cj-is-live .cj-plot:visible");
  for (let i = 0; i < (await plots.count()); i++) await expect(plots.nth(i)).toHaveAttribute("data-drawn", "true");
  await page.evaluate(() => document.fonts.ready.then(() => undefined));
  return n;
}

/** The devices of the visual goldens: desktop (1280 px) and phone (390 px, scale 2, touch). */
export const GOLDEN_DEVICES = {
  desktop: { viewport: { width: 1280, height: 900 }, deviceScaleFactor: 1, hasTouch: false, isMobile: false },
  phone: { viewport: { width: 390, height: 844 }, deviceScaleFactor: 2, hasTouch: true, isMobile: true },
};

/**
 * Shoot figure `which` of the page alone (its index among the page's figures, or its widget id):
 * the page's other content is hidden, so a golden depends on the figure only, and the sticky header
 * cannot cover it (as visual.spec.ts does; a <style> added by hand, since addStyleTag waits for a
 * load event that never fires without JavaScript).
 */
export const alone = (page: Page, which: number | string) =>
  page.evaluate((which) => {
    document.querySelectorAll("[data-golden]").forEach((e) => e.removeAttribute("data-golden"));
    const figure = typeof which === "number" ? document.querySelectorAll("[data-widget]")[which] : document.querySelector(`[data-widget="${which}"]`);
    figure!.setAttribute("data-golden", "");
    let style = document.getElementById("cj-golden-style");
    if (!style) {
      style = document.createElement("style");
      style.id = "cj-golden-style";
      style.textContent = ".md-header { position: static !important; visibility: hidden !important; } .md-content__inner > :not([data-golden]) { display: none !important; }";
      document.head.append(style);
    }
  }, which);

/**
 * The visual goldens of one figure, each shot `alone()`: live on the desktop and the phone, light
 * and dark, in Chinese (English on the desktop in light only: the figure's strings; its layout is
 * the Chinese one's), and the static fallback without JavaScript. Golden names:
 * `<chapter>-<lang>-<widget>-<device>-<scheme>.png` and `<chapter>-zh-<widget>-<device>-fallback.png`.
 * Every figure of the page must be drawn first: as many as its Markdown source places
 * (`data-widget=` in docs/<chapter>.md or .en.md). `check` runs before each live shot (e.g. that
 * the figure opened paused, in its default state).
 */
export function goldens(o: {
  chapter: string;
  widget: string;
  check?: (page: Page, root: Locator, lang: "zh" | "en") => Promise<void>;
  /** The live shot's test timeout in ms, for pages whose figures boot slowly. */
  timeout?: number;
}) {
  const root = (page: Page) => page.locator(`[data-widget="${o.widget}"]`).first();
  for (const [device, options] of Object.entries(GOLDEN_DEVICES)) {
    for (const scheme of ["light", "dark"] as const) {
      test.describe(`${o.widget} goldens ${device}, ${scheme}`, () => {
        test.use({ ...options, colorScheme: scheme });
        for (const [lang, path] of [["zh", `${o.chapter}/`], ["en", `en/${o.chapter}/`]] as const) {
          if (lang === "en" && (device !== "desktop" || scheme !== "light")) continue;
          test(`live ${o.widget} of /${path}`, async ({ page }) => {
            if (o.timeout) test.setTimeout(o.timeout);
            await page.goto(path);
            const md = readFileSync(resolve(__dirname, `../../docs/${o.chapter}${lang === "en" ? ".en" : ""}.md`), "utf8");
            expect(await allDrawn(page)).toBe(md.match(/data-widget="/g)?.length ?? 0);
            await alone(page, o.widget);
            await o.check?.(page, root(page), lang);
            await expect(root(page)).toHaveScreenshot(`${o.chapter}-${lang}-${o.widget}-${device}-${scheme}.png`);
          });
        }
      });
    }
    test.describe(`${o.widget} goldens ${device}, without JavaScript`, () => {
      test.use({ ...options, isMobile: false, javaScriptEnabled: false });
      test(`static ${o.widget} fallback of /${o.chapter}/`, async ({ page }) => {
        await page.goto(`${o.chapter}/`);
        await page.evaluate(() => document.fonts.ready.then(() => undefined));
        await alone(page, o.widget);
        await expect(root(page).locator(".cj-fallback")).toBeVisible();
        await expect(root(page)).toHaveScreenshot(`${o.chapter}-zh-${o.widget}-${device}-fallback.png`);
      });
    });
  }
}
