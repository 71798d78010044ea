// The anti-aliasing lab chapter (widgets/aalab, aapattern, aaerror): every mode renders on every
// scene, the figures' reported values equal the engine's for the same state (and the page's frame
// equals CPython's, by digest), the loupe follows keyboard and pointer, deep links restore mode,
// scene and loupe position, bad input keeps the last good picture. Per-mode input-to-DOM
// latencies are printed (window.casteljau.metrics), not asserted.
import { execFileSync } from "node:child_process";
import { readFileSync } from "node:fs";
import { resolve } from "node:path";
import { expect, test, type Locator, type Page } from "@playwright/test";
import { allReady, settledUrl } from "./helpers";

const MODES = ["none", "ssaa_2x2", "ssaa_4x4", "ssaa_rgss4", "fsaa2_box", "fsaa2_tent", "fsaa4_tent", "msaa2", "msaa4", "msaa8", "csaa8", "csaa16", "quincunx", "cfaa4_narrow", "cfaa4_wide", "mlaa", "fxaa", "taa", "txaa2", "txaa4", "mfaa"];
const SCENES = ["siemens_star", "thin_edges", "rotating", "mesh", "random"];
/** The lab's words (the engine's mode table gives card ids; the words are the figure's strings). */
const WORDS: Record<"zh" | "en", Record<string, string>> = JSON.parse(readFileSync(resolve(__dirname, "../../widgets/aalab/strings.json"), "utf8"));
const HAN = /[\u4e00-\u9fff]/g;
type Point = { mode: string; x: number; y: number };
type CostValues = { scene: string; mode: string; size: number; metric: string; cost: string; frame: number; points: Point[]; refused: { mode: string; message: string }[] };
type LabValues = { scene: string; mode: string; size: number; frame: number; digest: string; samples: number; shading_invocations: number; bytes_per_pixel: number; loupe: { x: number; y: number; covered: number; samples: number } };

const fig = (page: Page, id: string) => page.locator(`[data-widget][data-id="${id}"]`);
const values = async <T>(root: Locator): Promise<T> => JSON.parse((await root.locator(".cj-summary").getAttribute("data-values")) ?? "null");
/** Wait until the figure's summary satisfies `ok`, then return it. */
async function until<T>(root: Locator, ok: (v: T) => boolean): Promise<T> {
  await expect.poll(async () => ok(await values<T>(root)), { timeout: 60_000 }).toBe(true);
  return values<T>(root);
}
const select = (root: Locator, label: RegExp) => root.locator(".cj-controls label", { hasText: label }).locator("select");
/** The card's verdict and notes paragraphs (after their headings) and its card id. */
async function card(root: Locator, where: "live" | "fallback" = "live") {
  const c = root.locator(`.cj-${where} .cj-aa-card`);
  const para = (i: number) => c.locator("h5").nth(i).locator("xpath=following-sibling::p[1]").innerText();
  return { id: await c.getAttribute("data-card"), notes: await para(0), verdict: await para(1), text: await c.innerText() };
}
const number = (root: Locator, label: RegExp) => root.locator(".cj-controls label", { hasText: label }).locator("input");

test.describe.configure({ timeout: 300_000 });

// One page load for everything but the deep link's reload: each load boots Pyodide (about half a
// minute on a loaded CI machine), and the spec should stay near two minutes.
test("the lab, its loupe, the sample patterns and the error map follow the engine", async ({ page }) => {
  await page.emulateMedia({ reducedMotion: "reduce" }); // picking a temporal mode does not play its frames
  await page.goto("en/antialiasing/");
  await allReady(page);
  const lab = fig(page, "aalab");

  await test.step("the page's default msaa4 frame equals the engine's CPython frame", async () => {
    const v = await values<LabValues>(lab);
    expect([v.scene, v.mode, v.size, v.frame]).toEqual(["siemens_star", "msaa4", 256, 0]);
    const root = resolve(__dirname, "../..");
    const py = "from casteljau.raster import aalab; print(aalab.frame('siemens_star', 'msaa4', 256, 0)['digest'])";
    expect(v.digest).toBe(execFileSync(resolve(root, ".venv/bin/python"), ["-c", py], { cwd: root, encoding: "utf8" }).trim());
  });

  await test.step("the mode card is in English: the engine's card id, the figure's words", async () => {
    const c = await card(lab);
    const info = await page.evaluate(() => window.casteljau.call("aa.mode_info", { mode: "msaa4" }));
    expect(c.id).toBe(info.card);
    expect([c.notes, c.verdict]).toEqual([WORDS.en[`card.${info.card}.notes`], WORDS.en[`card.${info.card}.verdict`]]);
    expect(c.text).toContain("RGBA8 resolve target 4 B");
    expect((c.text.match(HAN) ?? []).length).toBeLessThan(20); // the notes' typo quoted, nothing more
  });

  await test.step("every mode renders on every scene; the lab's values equal the engine's", async () => {
    for (const mode of MODES) {
      await select(lab, /Anti-aliasing mode/).selectOption(mode);
      const v = await until<LabValues>(lab, (x) => x.mode === mode);
      expect(await lab.getAttribute("data-error")).toBeNull();
      const engine = await page.evaluate((m) => window.casteljau.call("aalab.frame", { scene: "siemens_star", mode: m as never, size: 256, frame: 0 }), mode);
      expect(v.digest).toBe(engine.digest);
      expect([v.samples, v.bytes_per_pixel, v.shading_invocations]).toEqual([engine.samples, engine.bytes_per_pixel, engine.shading_invocations]);
      await expect(lab.locator(".cj-live .cj-aa-card")).toHaveAttribute("data-card", engine.card); // drawn after the summary
      expect((await card(lab)).verdict).toBe(WORDS.en[`card.${engine.card}.verdict`]);
    }
    const lat = await page.evaluate(() => window.casteljau.metrics.latency["aalab"] ?? []);
    expect(lat.length).toBe(MODES.length); // every selection is a change (msaa4 -> none first)
    console.log(`aalab mode switch at 256^2, input to painted frame (ms): ${JSON.stringify(Object.fromEntries(MODES.map((m, i) => [m, Math.round(lat[i])])))}`);
    // The other scenes through the engine at 128 x 128 (the figure's small size): no error for any mode.
    const failures = await page.evaluate(async ([modes, scenes]) => {
      const bad: string[] = [];
      for (const scene of scenes.slice(1))
        for (const mode of modes)
          await window.casteljau.call("aalab.frame", { scene: scene as never, mode: mode as never, size: 128, frame: 0 }).catch((e: Error) => bad.push(`${scene}/${mode}: ${e.message}`));
      return bad;
    }, [MODES, SCENES] as const);
    expect(failures).toEqual([]);
    await select(lab, /Anti-aliasing mode/).selectOption("msaa4");
    await until<LabValues>(lab, (x) => x.mode === "msaa4");
  });

  await test.step("the loupe follows the keyboard and the pointer", async () => {
    const start = await values<LabValues>(lab);
    const canvas = lab.locator("canvas.cj-aa-frame");
    await canvas.focus();
    const before = (await page.evaluate(() => window.casteljau.metrics.latency["aalab"] ?? [])).length;
    await page.keyboard.press("ArrowRight");
    await until<LabValues>(lab, (x) => x.loupe.x === start.loupe.x + 1);
    await page.keyboard.press("Shift+ArrowDown");
    const v = await until<LabValues>(lab, (x) => x.loupe.x === start.loupe.x + 1 && x.loupe.y === start.loupe.y + 8);
    const engine = await page.evaluate(([x, y]) => window.casteljau.call("aalab.loupe", { scene: "siemens_star", mode: "msaa4", size: 256, x, y, n: 8, frame: 0 }), [v.loupe.x, v.loupe.y]);
    expect([v.loupe.covered, v.loupe.samples]).toEqual([engine.covered_count, engine.sample_count]);
    for (let i = 0; i < 4; i++) {
      const x = (await values<LabValues>(lab)).loupe.x;
      await page.keyboard.press("ArrowLeft");
      await until<LabValues>(lab, (s) => s.loupe.x === x - 1);
    }
    // The pointer: a click at the canvas' centre puts the loupe's centre there (256 / 2 - 8 / 2 = 124).
    const box = (await canvas.boundingBox())!;
    await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
    await until<LabValues>(lab, (x) => x.loupe.x === 124 && x.loupe.y === 124);
    const lat = (await page.evaluate(() => window.casteljau.metrics.latency["aalab"] ?? [])).slice(before);
    console.log(`aalab loupe move, input to painted frame (ms): ${JSON.stringify(lat.map(Math.round))}`);
  });

  await test.step("bad input keeps the last good picture and says why", async () => {
    // Typed positions; 128 x 128 frames then leave room for the loupe up to x = 120: the engine refuses 200.
    await page.mouse.move(0, 0); // a mouse over the frame would move the loupe
    const x = number(lab, /Loupe x/);
    const y = number(lab, /Loupe y/);
    await x.fill("40");
    await x.press("Enter");
    await y.fill("30");
    await y.press("Enter");
    await until<LabValues>(lab, (v) => v.loupe.x === 40 && v.loupe.y === 30);
    await lab.locator(".cj-controls button", { hasText: "128²" }).click();
    await until<LabValues>(lab, (v) => v.size === 128);
    const small = await values<LabValues>(lab);
    await x.fill("200");
    await x.press("Enter");
    await expect(lab).toHaveAttribute("data-error", /x: must be <= 120/);
    expect(await values<LabValues>(lab)).toEqual(small);
    // A temporal frame far into its sequence at 256 x 256: the page asks frames 0..15 one call each
    // (each one frame's work: frame 15 alone would be over one call's budget) and shows frame 15.
    await select(lab, /Anti-aliasing mode/).selectOption("taa");
    await until<LabValues>(lab, (v) => v.mode === "taa");
    await lab.locator(".cj-controls button", { hasText: "256²" }).click();
    await until<LabValues>(lab, (v) => v.size === 256);
    const frame = number(lab, /Frame number/);
    await frame.fill("15");
    await frame.press("Enter");
    const v15 = await until<LabValues>(lab, (v) => v.frame === 15);
    expect(await lab.getAttribute("data-error")).toBeNull();
    const py15 = "from casteljau.raster import aalab; print(aalab.frame('siemens_star', 'taa', 256, 15)['digest'])";
    const repo = resolve(__dirname, "../..");
    expect(v15.digest).toBe(execFileSync(resolve(repo, ".venv/bin/python"), ["-c", py15], { cwd: repo, encoding: "utf8" }).trim());
    await frame.fill("3");
    await frame.press("Enter");
    const v3 = await until<LabValues>(lab, (v) => v.frame === 3);
    const engine = await page.evaluate(() => window.casteljau.call("aalab.frame", { scene: "siemens_star", mode: "taa", size: 256, frame: 3 }));
    expect(v3.digest).toBe(engine.digest);
  });

  await test.step("sample patterns: taps, weights and history are the engine's", async () => {
    const p = fig(page, "aapattern");
    type P = { mode: string; frame: number; taps: number; weights: number[]; history: number; coverage: number };
    await select(p, /Anti-aliasing mode/).selectOption("quincunx");
    let v = await until<P>(p, (x) => x.mode === "quincunx");
    expect(v.weights).toEqual([0.5, 0.125, 0.125, 0.125, 0.125]);
    await expect(p.locator(".cj-live .cj-aa-tap")).toHaveCount(5);
    await select(p, /Anti-aliasing mode/).selectOption("csaa16");
    v = await until<P>(p, (x) => x.mode === "csaa16");
    expect(v.coverage).toBe(16);
    await expect(p.locator(".cj-live .cj-aa-coverage")).toHaveCount(16);
    await select(p, /Anti-aliasing mode/).selectOption("taa");
    await number(p, /Frame/).focus();
    await page.keyboard.press("Shift+ArrowUp");
    v = await until<P>(p, (x) => x.mode === "taa" && x.frame === 4);
    const engine = await page.evaluate(() => window.casteljau.call("aalab.pattern", { mode: "taa", frame: 4, history: 3 }));
    expect(v.history).toBe(engine.history.length / 2);
    expect(v.weights).toEqual(Array.from(engine.weights));
    await expect(p.locator(".cj-live .cj-aa-history")).toHaveCount(3);
  });

  await test.step("the error map's metrics equal the engine's; a size over the budget is refused", async () => {
    const e = fig(page, "aaerror");
    type E = { scene: string; mode: string; size: number; frame: number; rmse: number; psnr: number; ssim: number; edge_rmse: number };
    let v = await until<E>(e, (x) => x.mode === "none");
    expect([v.scene, v.size]).toEqual(["thin_edges", 128]);
    await select(e, /Anti-aliasing mode/).selectOption("ssaa_rgss4");
    v = await until<E>(e, (x) => x.mode === "ssaa_rgss4");
    const engine = await page.evaluate(() => window.casteljau.call("aalab.errors", { scene: "thin_edges", mode: "ssaa_rgss4", size: 128, frame: 0 }));
    expect([v.rmse, v.psnr, v.ssim, v.edge_rmse]).toEqual([engine.rmse, engine.psnr, engine.ssim, engine.edge_rmse]);
    expect(v.psnr).toBeCloseTo(35.23, 2); // the chapter's number (tests/engine/test_aalab.py::test_chapter_numbers)
    // The textured sphere's ground truth at 128 x 128 is over one call's budget: refused, the last good
    // picture stays; at 64 x 64 it renders.
    await select(e, /Scene/).selectOption("mesh");
    await expect(e).toHaveAttribute("data-error", /size: this call asks for/);
    expect(await values<E>(e)).toEqual(v);
    await e.locator(".cj-controls button", { hasText: "64²" }).click();
    await until<E>(e, (x) => x.size === 64);
    await select(e, /Scene/).selectOption("mesh");
    await until<E>(e, (x) => x.scene === "mesh" && x.size === 64);
    expect(await e.getAttribute("data-error")).toBeNull();
  });

  await test.step("quality against cost: the plotted points are the engine's; refused points are said to be refused", async () => {
    const c = fig(page, "aacost");
    const plot = c.locator(".cj-live .cj-scatter");
    const engineScores = (scene: string, size: number) =>
      page.evaluate(([sc, n, modes]) => Promise.all(modes.map((m) => window.casteljau.call("aalab.score", { scene: sc as never, mode: m as never, size: n, frame: 7 }))), [scene, size, MODES] as const);
    let v = await until<CostValues>(c, (x) => x.points.length === MODES.length);
    expect([v.scene, v.mode, v.size, v.metric, v.cost, v.frame]).toEqual(["siemens_star", "msaa4", 64, "rmse", "samples", 7]);
    let scores = await engineScores("siemens_star", 64);
    expect(v.points).toEqual(scores.map((e) => ({ mode: e.mode, x: e.samples, y: e.rmse })));
    await expect(plot).toHaveAttribute("data-drawn", "true");
    expect(JSON.parse((await plot.getAttribute("data-points"))!)).toEqual(v.points.map((p) => ({ key: p.mode, x: p.x, y: p.y })));
    await expect(plot).toHaveAttribute("data-current", "msaa4");
    // The chapter's number (tests/engine/test_aalab.py::test_chapter_cost_plot_numbers).
    expect(v.points.find((p) => p.mode === "none")!.y).toBeCloseTo(0.138, 4);
    // Metric and cost axis: the same engine answers, other fields.
    await c.locator(".cj-controls button", { hasText: "SSIM" }).click();
    await select(c, /Cost/).selectOption("bytes_per_pixel");
    v = await until<CostValues>(c, (x) => x.metric === "ssim" && x.cost === "bytes_per_pixel");
    expect(v.points).toEqual(scores.map((e) => ({ mode: e.mode, x: e.bytes_per_pixel, y: e.ssim })));
    await select(c, /Cost/).selectOption("shading_per_pixel");
    v = await until<CostValues>(c, (x) => x.cost === "shading_per_pixel");
    expect(v.points.map((p) => p.x)).toEqual(scores.map((e) => e.shading_per_pixel));
    // The mode picker moves the highlight (keyboard on the select), without asking the engine again.
    const before = (await page.evaluate(() => window.casteljau.metrics.latency["aacost"] ?? [])).length;
    for (const mode of ["ssaa_4x4", "csaa16", "mfaa", "fxaa", "none"]) {
      await select(c, /Anti-aliasing mode/).selectOption(mode);
      await until<CostValues>(c, (x) => x.mode === mode);
      await expect(plot).toHaveAttribute("data-current", mode);
    }
    const lat = (await page.evaluate(() => window.casteljau.metrics.latency["aacost"] ?? [])).slice(before);
    console.log(`aacost mode switch, input to DOM (ms): ${JSON.stringify(lat.map(Math.round))}, median ${[...lat].sort((a, b) => a - b)[Math.floor(lat.length / 2)].toFixed(1)}`);
    // A click on a point selects its mode.
    await plot.scrollIntoViewIfNeeded();
    await page.mouse.move(0, 0);
    const pos: Record<string, [number, number]> = JSON.parse((await plot.getAttribute("data-positions"))!);
    const over = (await plot.locator(".u-over").boundingBox())!;
    await page.mouse.click(over.x + pos.ssaa_4x4[0], over.y + pos.ssaa_4x4[1]);
    await until<CostValues>(c, (x) => x.mode === "ssaa_4x4");
    // The 300 triangles' ground truth at 64 x 64 is over one call's budget: every point is refused
    // and the figure says so (no figure error); at 32 x 32 every point is drawn.
    await select(c, /Scene/).selectOption("random");
    v = await until<CostValues>(c, (x) => x.scene === "random");
    expect(v.points).toEqual([]);
    expect(v.refused.map((r) => r.mode)).toEqual(MODES);
    const refusal = await page.evaluate(() => window.casteljau.call("aalab.score", { scene: "random", mode: "none", size: 64, frame: 7 }).then(() => "", (e: Error) => e.message));
    expect(refusal).toMatch(/size: this call asks for/);
    expect(v.refused[0].message).toBe(refusal);
    expect(await c.getAttribute("data-error")).toBeNull();
    await expect(c.locator(".cj-live .cj-aa-refused")).toContainText("Over the work budget, not plotted (21)");
    await c.locator(".cj-controls button", { hasText: "32²" }).click();
    v = await until<CostValues>(c, (x) => x.size === 32 && x.points.length === MODES.length);
    scores = await engineScores("random", 32);
    expect(v.points).toEqual(scores.map((e) => ({ mode: e.mode, x: e.shading_per_pixel, y: e.ssim })));
    await expect(c.locator(".cj-live .cj-aa-refused")).toContainText("All 21 modes computed");
  });

  await test.step("the deep link restores mode, scene and loupe", async () => {
    await select(lab, /Scene/).selectOption("thin_edges");
    await select(lab, /Anti-aliasing mode/).selectOption("csaa16");
    const v = await until<LabValues>(lab, (x) => x.scene === "thin_edges" && x.mode === "csaa16");
    const url = await settledUrl(page, "aalab");
    expect(new URL(url).searchParams.get("aalab")).toBe(`thin_edges~csaa16~256~${v.frame}~${v.loupe.x}~${v.loupe.y}~off~50`);
    const cost = await values<CostValues>(fig(page, "aacost"));
    await settledUrl(page, "aacost");
    await page.goto(page.url());
    await allReady(page);
    expect(await values<LabValues>(lab)).toEqual(v);
    expect(await until<CostValues>(fig(page, "aacost"), (x) => x.points.length === MODES.length)).toEqual(cost);
  });
});

// The words on the card are the page's language: the zh page's card is Chinese, live and static.
test("the zh page's mode card is Chinese", async ({ page }) => {
  await page.goto("antialiasing/");
  await allReady(page);
  const lab = fig(page, "aalab");
  for (const mode of ["msaa4", "mlaa", "csaa16", "none"]) {
    if (mode !== "msaa4") await select(lab, /抗锯齿模式/).selectOption(mode);
    await until<LabValues>(lab, (x) => x.mode === mode);
    const id = (await page.evaluate((m) => window.casteljau.call("aa.mode_info", { mode: m as never }), mode)).card;
    await expect(lab.locator(".cj-live .cj-aa-card")).toHaveAttribute("data-card", id); // drawn after the summary
    const c = await card(lab);
    expect([c.notes, c.verdict]).toEqual([WORDS.zh[`card.${id}.notes`], WORDS.zh[`card.${id}.verdict`]]);
    expect((c.verdict.match(HAN) ?? []).length).toBeGreaterThan(c.verdict.length / 4);
    expect(c.text).not.toMatch(/\b(resolve|coverage samples|What the notes say)\b/);
  }
  expect((await card(lab)).text).toContain("每像素显存 8 字节：1 ×（RGBA8 颜色 + D24S8 深度/模板，8 字节）");
});

test.describe("without JavaScript", () => {
  test.use({ javaScriptEnabled: false });
  test("the static cards speak the page's language", async ({ page }) => {
    for (const [lang, path] of [["zh", "antialiasing/"], ["en", "en/antialiasing/"]] as const) {
      await page.goto(path);
      const c = await card(page.locator("[data-widget=aalab]").first(), "fallback");
      expect([c.id, c.notes, c.verdict]).toEqual(["msaa", WORDS[lang]["card.msaa.notes"], WORDS[lang]["card.msaa.verdict"]]);
      expect(c.text).toContain(lang === "zh" ? "RGBA8 解析目标 4 字节" : "RGBA8 resolve target 4 B");
    }
  });
});
