// Temporal modes in motion (widgets/aalab): play/pause and frame step, reduced motion keeps a picked
// temporal mode paused, playing is suspended while the figure is off screen, frame n's pixels are the
// engine's CPython frame n (digest), the error and flicker over frames are the engine's
// (aalab.motion), the loupe shows modes A and B beside the truth, a deep link restores the frame
// (walked one engine frame per call). Goldens of a paused temporal state with a comparison. Each
// mode's engine time for one 256² frame (a temporal mode's step from the frame before) is printed.
import { execFileSync } from "node:child_process";
import { resolve } from "node:path";
import { expect, test, type Locator, type Page } from "@playwright/test";
import { allDrawn, allReady, alone, GOLDEN_DEVICES, settled, settledUrl } from "./helpers";

const MODES = ["none", "ssaa_2x2", "ssaa_4x4", "ssaa_rgss4", "fsaa2_box", "fsaa2_tent", "fsaa4_tent", "msaa2", "msaa4", "msaa8", "csaa8", "csaa16", "quincunx", "cfaa4_narrow", "cfaa4_wide", "mlaa", "fxaa", "taa", "txaa2", "txaa4", "mfaa"];
const TEMPORAL = ["taa", "txaa2", "txaa4", "mfaa"];
type Motion = { rmse: number[]; flicker: number[] };
type LabValues = {
  scene: string; mode: string; size: number; frame: number; digest: string;
  loupe: { x: number; y: number; covered: number; samples: number }; loupeB: { covered: number; samples: number } | null;
  compare: { mode: string; digest: string } | null; motion: Motion[];
};

const REPO = resolve(__dirname, "../..");
const python = (code: string) => execFileSync(resolve(REPO, ".venv/bin/python"), ["-c", code], { cwd: REPO, encoding: "utf8" }).trim();
const values = async (root: Locator): Promise<LabValues> => JSON.parse((await root.locator(".cj-summary").getAttribute("data-values")) ?? "null");
async function until(root: Locator, ok: (v: LabValues) => boolean): Promise<LabValues> {
  await expect.poll(async () => ok(await values(root)), { timeout: 90_000 }).toBe(true);
  return values(root);
}
const select = (root: Locator, label: RegExp) => root.locator(".cj-controls label", { hasText: label }).locator("select");
const lab = (page: Page) => page.locator("[data-widget=aalab]").first();
const play = (root: Locator) => root.locator(".cj-controls button.cj-play");
const button = (root: Locator, name: string) => root.locator(".cj-controls button", { hasText: name });

test.describe.configure({ timeout: 300_000 });

test("reduced motion: picking a temporal mode leaves it paused at its frame", async ({ page }) => {
  await page.emulateMedia({ reducedMotion: "reduce" });
  await page.goto("en/antialiasing/");
  await allReady(page);
  const root = lab(page);
  await select(root, /Scene/).selectOption("rotating");
  await select(root, /Anti-aliasing mode/).selectOption("taa");
  await until(root, (v) => v.mode === "taa" && v.scene === "rotating");
  await settled(root);
  await expect(play(root)).toHaveAttribute("aria-pressed", "false");
  expect((await values(root)).frame).toBe(0);
  // The step buttons still move it, one frame each.
  await button(root, "Next frame").click();
  const v1 = await until(root, (v) => v.frame === 1);
  expect(v1.digest).toBe(python("from casteljau.raster import aalab; print(aalab.frame('rotating', 'taa', 256, 1)['digest'])"));
  await expect(button(root, "Previous frame")).toBeEnabled();
});

test("temporal modes play, pause, step; frames, error and flicker are the engine's; the loupe shows A, B and the truth", async ({ page }) => {
  await page.goto("en/antialiasing/");
  await allReady(page);
  const root = lab(page);

  await test.step("picking a temporal mode plays its frames; pause stops them", async () => {
    await play(root).scrollIntoViewIfNeeded(); // playing is suspended while the figure is off screen
    await select(root, /Scene/).selectOption("rotating");
    await until(root, (v) => v.scene === "rotating");
    await select(root, /Anti-aliasing mode/).selectOption("txaa4");
    await expect(play(root)).toHaveAttribute("aria-pressed", "true");
    await until(root, (v) => v.mode === "txaa4" && v.frame >= 3);
    await play(root).click();
    await expect(play(root)).toHaveAttribute("aria-pressed", "false");
    await settled(root);
    const v = await values(root);
    const py = `from casteljau.raster import aalab; print(aalab.frame('rotating', 'txaa4', 256, ${v.frame})['digest'])`;
    expect(v.digest).toBe(python(py));
    await settled(root);
    expect((await values(root)).frame).toBe(v.frame); // paused: the frame holds
  });

  await test.step("error and flicker over the frames are the engine's CPython values", async () => {
    const v = await values(root);
    const py = "import json; from casteljau.raster import aalab; m = aalab.motion('rotating', 'txaa4', 32); print(json.dumps([m['rmse'].tolist(), m['flicker'].tolist()]))";
    // Equal to the page's engine; to CPython's to 12 decimals (numpy under WebAssembly may sum in
    // another order: the last bit of a mean differs, the frames' bytes do not).
    const page_ = await page.evaluate(() => window.casteljau.call("aalab.motion", { scene: "rotating", mode: "txaa4", size: 32 }));
    const [rmse, flicker] = [Array.from(page_.rmse), Array.from(page_.flicker)];
    expect(v.motion).toEqual([{ rmse, flicker }]);
    const [pyRmse, pyFlicker] = JSON.parse(python(py)) as number[][];
    expect(pyRmse.length).toBe(16);
    expect(pyFlicker.length).toBe(15);
    pyRmse.forEach((x, i) => expect(rmse[i]).toBeCloseTo(x, 12));
    pyFlicker.forEach((x, i) => expect(flicker[i]).toBeCloseTo(x, 12));
    // The plots' markers sit at the frame with the engine's values.
    const plots = root.locator(".cj-live .cj-aa-motion .cj-plot");
    await expect(plots).toHaveCount(2);
    await expect(plots.nth(0)).toHaveAttribute("data-marker", JSON.stringify({ x: v.frame, ys: [rmse[v.frame]] }));
    await expect(plots.nth(1)).toHaveAttribute("data-marker", JSON.stringify({ x: v.frame, ys: v.frame > 0 ? [flicker[v.frame - 1]] : [] }));
  });

  await test.step("frame step: forward and back, each frame the engine's", async () => {
    const f = (await values(root)).frame;
    await button(root, "Previous frame").click();
    await until(root, (v) => v.frame === f - 1);
    await button(root, "Previous frame").click();
    const back = await until(root, (v) => v.frame === f - 2);
    const engine = await page.evaluate((n) => window.casteljau.call("aalab.frame", { scene: "rotating", mode: "txaa4", size: 256, frame: n }), f - 2);
    expect(back.digest).toBe(engine.digest);
    await button(root, "Next frame").click();
    const fwd = await until(root, (v) => v.frame === f - 1);
    expect(fwd.digest).toBe(python(`from casteljau.raster import aalab; print(aalab.frame('rotating', 'txaa4', 256, ${f - 1})['digest'])`));
  });

  await test.step("playing is suspended while the figure is off screen", async () => {
    await play(root).click();
    await expect(play(root)).toHaveAttribute("data-suspended", "false");
    await page.locator("[data-widget]").last().scrollIntoViewIfNeeded();
    await expect(play(root)).toHaveAttribute("data-suspended", "true");
    await expect(play(root)).toHaveAttribute("aria-pressed", "true");
    await play(root).scrollIntoViewIfNeeded();
    await expect(play(root)).toHaveAttribute("data-suspended", "false");
    await play(root).click();
    await expect(play(root)).toHaveAttribute("aria-pressed", "false");
    await settled(root);
  });

  await test.step("with a comparison the loupe shows mode A, mode B and the truth, each the engine's", async () => {
    await select(root, /Compare with/).selectOption("msaa4");
    const v = await until(root, (x) => x.compare?.mode === "msaa4" && x.loupeB !== null);
    const lenses = root.locator(".cj-live .cj-aa-lenses");
    await expect(lenses).toHaveAttribute("data-lenses", "3");
    await expect(lenses.locator(".cj-aa-lens:visible")).toHaveCount(3);
    await expect(lenses.locator(".cj-aa-lens-b figcaption")).toHaveText("Multisampling MSAA 4× (pixels and samples)");
    const args = { scene: "rotating", size: 256, x: v.loupe.x, y: v.loupe.y, n: 8, frame: v.frame };
    const [la, lb] = await page.evaluate((a) => Promise.all([
      window.casteljau.call("aalab.loupe", { ...a, mode: "txaa4" } as never),
      window.casteljau.call("aalab.loupe", { ...a, mode: "msaa4" } as never),
    ]), args);
    expect(v.loupeB).toEqual({ covered: lb.covered_count, samples: lb.sample_count });
    expect(v.loupe.covered).toBe(la.covered_count);
    const fills = (cls: string) => lenses.locator(`.${cls} rect`).evaluateAll((rs) => rs.map((r) => r.getAttribute("fill")));
    const rgb = (a: ArrayLike<number>) => Array.from({ length: 64 }, (_, i) => `rgb(${a[4 * i]},${a[4 * i + 1]},${a[4 * i + 2]})`);
    expect(await fills("cj-aa-lens-a")).toEqual(rgb(la.rgba));
    expect(await fills("cj-aa-lens-b")).toEqual(rgb(lb.rgba));
    expect(await fills("cj-aa-lens-truth")).toEqual(rgb(la.truth));
    expect(await lenses.locator(".cj-aa-lens-b circle").count()).toBe(lb.sample_count);
    // The flicker plot has a series per mode: msaa4's is the engine's too.
    const mb = await page.evaluate(() => window.casteljau.call("aalab.motion", { scene: "rotating", mode: "msaa4", size: 32 }));
    expect(v.motion[1]).toEqual({ rmse: Array.from(mb.rmse), flicker: Array.from(mb.flicker) });
  });

  await test.step("a deep link restores the frame (walked from frame 0 in a fresh engine), paused", async () => {
    const v = await values(root);
    const url = await settledUrl(page, "aalab");
    expect(new URL(url).searchParams.get("aalab")).toBe(`rotating~txaa4~256~${v.frame}~${v.loupe.x}~${v.loupe.y}~msaa4~50`);
    await page.goto(url);
    await allReady(page);
    const again = await until(lab(page), (x) => x.frame === v.frame && x.compare?.mode === "msaa4");
    expect(again).toEqual(v);
    await expect(play(lab(page))).toHaveAttribute("aria-pressed", "false");
  });

  await test.step("each mode's engine time for one 256² frame (printed, measured on a quiet page)", async () => {
    await settled(lab(page));
    const times = await page.evaluate(async ([modes, temporal]) => {
      const out: Record<string, number> = {};
      const calls = window.casteljau.metrics.calls;
      // Scenes this page has not rendered at 256² (no kept frame answers for them): the star and the
      // textured sphere. Frames 1 and 2 (the lab's frame 0 is cached); a temporal mode's frame 0 first
      // (untimed), so frames 1 and 2 are each one step from the frame before.
      for (const scene of ["siemens_star", "mesh"]) {
        for (const mode of modes) {
          const args = { scene: scene as never, mode: mode as never, size: 256 };
          if (temporal.includes(mode)) await window.casteljau.call("aalab.frame", { ...args, frame: 0 });
          let best = Infinity;
          for (const frame of [1, 2]) {
            await window.casteljau.call("aalab.frame", { ...args, frame });
            const rec = calls["aalab.frame"];
            best = Math.min(best, rec[rec.length - 1].python);
          }
          out[`${scene}/${mode}`] = Math.round(best);
        }
      }
      return out;
    }, [MODES, TEMPORAL] as const);
    console.log(`aalab.frame at 256^2, engine (python) ms, best of 2: ${JSON.stringify(times)}`);
    expect(Object.keys(times)).toHaveLength(2 * MODES.length);
  });
});

const GOLDEN = "rotating~txaa4~256~5~96~112~msaa4~50";
for (const [lang, path] of [["zh", "antialiasing/"], ["en", "en/antialiasing/"]] as const) {
  for (const [device, scheme] of [["desktop", "light"], ["desktop", "dark"], ["phone", "light"]] as const) {
    test.describe(`temporal golden, ${lang}, ${device}, ${scheme}`, () => {
      test.use({ ...GOLDEN_DEVICES[device], colorScheme: scheme });
      test(`a paused TXAA 4x frame 5 with MSAA 4x compared, /${path}`, async ({ page }) => {
        await page.goto(`${path}?aalab=${GOLDEN}`);
        const root = lab(page);
        // The link walks frames 0..5 of two sequences and two modes' curves, behind the page's other figures.
        await expect(root).toHaveAttribute("data-ready", "true", { timeout: 180_000 });
        expect(await allDrawn(page)).toBeGreaterThan(0);
        await until(root, (v) => v.frame === 5 && v.compare?.mode === "msaa4");
        await settled(root);
        await expect(root.locator(".cj-live .cj-aa-motion .cj-plot").nth(1)).toHaveAttribute("data-drawn", "true");
        await alone(page, 0);
        await expect(root).toHaveScreenshot(`antialiasing-temporal-${lang}-${device}-${scheme}.png`);
      });
    });
  }
}
