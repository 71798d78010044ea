// The anti-aliasing lab's comparison (widgets/aalab: "compare" and "split"): a second mode right of a
// split across the frame. Each side's pixels on the page (a screenshot of the stage, each engine
// pixel a whole k x k block) equal the engine's frame of that side's mode (window.casteljau.call),
// split at the engine's column (aalab.split); the slider, the divider's keyboard and a drag move the
// split; the card and summary say which side is which; the deep link keeps mode B and the split; bad
// input (a frame the engine refuses for B, a split out of range in a link) keeps or restores a good
// state with the engine's message. Also: engine pictures are magnified by whole numbers only.
import { expect, test, type Locator, type Page } from "@playwright/test";
import { allReady, settled, settledUrl } from "./helpers";

type Compare = { mode: string; split: number; column: number; digest: string; samples: number; shading_invocations: number; bytes_per_pixel: number };
type LabValues = { scene: string; mode: string; size: number; frame: number; digest: string; samples: number; compare: Compare | null; loupe: { x: number; y: number; covered: number; samples: number } };

const values = async (root: Locator): Promise<LabValues> => JSON.parse((await root.locator(".cj-summary").getAttribute("data-values")) ?? "null");
/** The figure's values once no engine answer is in flight (aria-busy gone) and `ok` holds. */
async function until(root: Locator, ok: (v: LabValues) => boolean): Promise<LabValues> {
  await expect.poll(async () => ok(await values(root)), { timeout: 60_000 }).toBe(true);
  await settled(root);
  return values(root);
}
const select = (root: Locator, label: RegExp) => root.locator(".cj-controls label", { hasText: label }).locator("select");

/**
 * Compare the stage's screenshot with the engine's frames of `a` (left of `column`) and `b` (right):
 * the centre of each engine pixel's k x k block. Returns, per side, how many pixels were compared,
 * how many differ from that side's engine frame, and how many of them differ between a and b (so the
 * comparison can tell the sides apart).
 */
async function sides(page: Page, stage: Locator, s: { scene: string; a: string; b: string; size: number; column: number }) {
  const lab = stage.locator("xpath=ancestor::*[@data-widget][1]");
  // The loupe's marker, the divider and the page's sticky header are hidden for the shot.
  const hide = (v: string) => lab.evaluate((r, vis) => [...r.querySelectorAll<HTMLElement>(".cj-live :is(.cj-aa-marker, .cj-aa-divider)"), document.querySelector<HTMLElement>(".md-header")!].forEach((e) => (e.style.visibility = vis)), v);
  await hide("hidden");
  // The page around the stage, from whole CSS pixels (the stage may sit at a fractional x).
  await stage.scrollIntoViewIfNeeded();
  const box = (await stage.boundingBox())!;
  const clip = { x: Math.floor(box.x), y: Math.floor(box.y), width: Math.ceil(box.width) + 2, height: Math.ceil(box.height) + 2 };
  const png = (await page.screenshot({ clip, scale: "css", animations: "disabled" })).toString("base64");
  await hide("");
  return page.evaluate(async ({ png, s, box }) => {
    const img = new Image();
    img.src = `data:image/png;base64,${png}`;
    await img.decode();
    const c = document.createElement("canvas");
    [c.width, c.height] = [img.width, img.height];
    const ctx = c.getContext("2d")!;
    ctx.drawImage(img, 0, 0);
    const shot = ctx.getImageData(0, 0, c.width, c.height).data;
    const args = { scene: s.scene as never, size: s.size, frame: 0 };
    const [fa, fb] = await Promise.all([window.casteljau.call("aalab.frame", { ...args, mode: s.a as never }), window.casteljau.call("aalab.frame", { ...args, mode: s.b as never })]);
    const k = box.width / s.size;
    const out = { k, width: box.width, height: box.height, left: { n: 0, bad: 0, distinct: 0 }, right: { n: 0, bad: 0, distinct: 0 } };
    for (let i = 0; i < s.size; i++)
      for (let j = 0; j < s.size; j++) {
        const side = j < s.column ? out.left : out.right;
        const want = j < s.column ? fa.rgba : fb.rgba;
        const other = j < s.column ? fb.rgba : fa.rgba;
        const p = 4 * (Math.floor(box.y + (i + 0.5) * k) * img.width + Math.floor(box.x + (j + 0.5) * k)); // the block's centre
        const q = 4 * (i * s.size + j);
        side.n++;
        if ([0, 1, 2].some((ch) => shot[p + ch] !== want[q + ch])) side.bad++;
        if ([0, 1, 2].some((ch) => want[q + ch] !== other[q + ch])) side.distinct++;
      }
    return out;
  }, { png, s, box: { x: box.x - clip.x, y: box.y - clip.y, width: box.width, height: box.height } });
}

test.describe.configure({ timeout: 240_000 });

test("two modes across a split: each side is the engine's frame; slider, keys and drag move the split", async ({ page }) => {
  await page.goto("en/antialiasing/");
  await allReady(page);
  const labs = page.locator("[data-widget=aalab]");
  const lab = labs.first();
  const stage = lab.locator(".cj-live .cj-aa-stage");
  const divider = stage.locator(".cj-aa-divider");

  await test.step("engine pictures are magnified by whole numbers (the lab's frame, the error map's panes)", async () => {
    for (const canvas of await page.locator(".cj-live canvas.cj-image:visible").all()) {
      const [w, n] = await canvas.evaluate((c: HTMLCanvasElement) => [c.getBoundingClientRect().width, c.width]);
      expect(w % n, `${await canvas.getAttribute("class")}: ${w} px for ${n} pixels`).toBe(0);
      expect(w / n).toBeGreaterThanOrEqual(1);
    }
  });

  await test.step("the page's second lab compares FXAA with MSAA 4x on the textured sphere by default", async () => {
    const second = labs.nth(1);
    const v = await values(second);
    expect([v.scene, v.mode, v.compare?.mode, v.compare?.split, v.compare?.column]).toEqual(["mesh", "fxaa", "msaa4", 50, 128]);
    const engine = await page.evaluate(() => window.casteljau.call("aalab.frame", { scene: "mesh", mode: "msaa4", size: 256, frame: 0 }));
    expect(v.compare?.digest).toBe(engine.digest);
    await expect(second.locator(".cj-live .cj-aa-sides")).toHaveText("Left of the split: Post-process FXAA 3.11. Right of it: Multisampling MSAA 4× (frame columns 128 to 255).");
  });

  await test.step("without a comparison there is no second frame and no divider", async () => {
    expect((await values(lab)).compare).toBeNull();
    await expect(divider).toBeHidden();
    await expect(stage.locator(".cj-aa-frame-b")).toBeHidden();
  });

  await test.step("a second mode: the summary, the card and the sides' line name both", async () => {
    await select(lab, /Anti-aliasing mode/).selectOption("none");
    await select(lab, /Compare with/).selectOption("ssaa_4x4");
    const v = await until(lab, (x) => x.mode === "none" && x.compare?.mode === "ssaa_4x4");
    const engine = await page.evaluate(() => window.casteljau.call("aalab.frame", { scene: "siemens_star", mode: "ssaa_4x4", size: 256, frame: 0 }));
    expect(v.compare).toEqual({ mode: "ssaa_4x4", split: 50, column: 128, digest: engine.digest, samples: engine.samples, shading_invocations: engine.shading_invocations, bytes_per_pixel: engine.bytes_per_pixel });
    const card = lab.locator(".cj-live .cj-aa-card");
    await expect(card.locator("h4").first()).toHaveText("Left of the split: None (1 sample per pixel)");
    await expect(card.locator("h4.cj-aa-card-right")).toHaveText("Right of the split: Supersampling SSAA 4×4 (ordered grid)");
    await expect(card).toContainText("16 samples per pixel");
    await expect(lab.locator(".cj-live .cj-aa-sides")).toHaveText("Left of the split: None (1 sample per pixel). Right of it: Supersampling SSAA 4×4 (ordered grid) (frame columns 128 to 255).");
    await expect(lab.locator(".cj-summary")).toContainText("; compared with Supersampling SSAA 4×4 (ordered grid) right of column 128 (50 %)");
    await expect(divider).toHaveAttribute("aria-valuenow", "50");
  });

  await test.step("the divider's keyboard, the slider and a drag move the split to the engine's column", async () => {
    await divider.focus();
    await page.keyboard.press("Shift+ArrowLeft");
    await until(lab, (x) => x.compare?.split === 40);
    await page.keyboard.press("ArrowRight");
    let v = await until(lab, (x) => x.compare?.split === 41);
    const engine = await page.evaluate(() => window.casteljau.call("aalab.split", { size: 256, split: 41 }));
    expect(v.compare?.column).toBe(engine.column); // floor(256 * 0.41) = 104
    expect(engine.column).toBe(104);
    await page.keyboard.press("End");
    await until(lab, (x) => x.compare?.split === 100 && x.compare.column === 256);
    await lab.locator(".cj-controls label", { hasText: /Split/ }).locator("input[type=range]").fill("30");
    await until(lab, (x) => x.compare?.split === 30 && x.compare.column === 76);
    // A drag of the divider to three quarters of the frame's width.
    const box = (await stage.boundingBox())!;
    const from = (await divider.boundingBox())!;
    await page.mouse.move(from.x + from.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.6, box.y + box.height / 2, { steps: 4 });
    await page.mouse.move(box.x + box.width * 0.75, box.y + box.height / 2, { steps: 4 });
    await page.mouse.up();
    v = await until(lab, (x) => x.compare?.split === 75);
    expect(v.compare?.column).toBe(192);
    // The divider sits on the engine's column: 192 / 256 of the frame's width from its left edge.
    const line = (await divider.boundingBox())!;
    expect(line.x + line.width / 2 - box.x).toBeCloseTo((192 / 256) * box.width, 0);
  });

  await test.step("each side's pixels on the page are the engine's frame of its mode", async () => {
    const r = await sides(page, stage, { scene: "siemens_star", a: "none", b: "ssaa_4x4", size: 256, column: 192 });
    expect(Number.isInteger(r.k) && r.k >= 1 && r.width === r.height).toBe(true);
    expect(r.left).toEqual({ n: 256 * 192, bad: 0, distinct: r.left.distinct });
    expect(r.right).toEqual({ n: 256 * 64, bad: 0, distinct: r.right.distinct });
    expect(r.left.distinct).toBeGreaterThan(500); // the two modes differ on both sides: the test can tell them apart
    expect(r.right.distinct).toBeGreaterThan(100);
  });

  await test.step("mode B's temporal frame 15 is walked one frame per call and is the engine's", async () => {
    await select(lab, /Compare with/).selectOption("taa");
    await until(lab, (x) => x.compare?.mode === "taa");
    const frame = lab.locator(".cj-controls label", { hasText: /Frame number/ }).locator("input");
    await frame.fill("15");
    await frame.press("Enter");
    const v = await until(lab, (x) => x.frame === 15 && x.compare?.mode === "taa");
    expect(await lab.getAttribute("data-error")).toBeNull();
    const engine = await page.evaluate(() => window.casteljau.call("aalab.frame", { scene: "siemens_star", mode: "taa", size: 256, frame: 15 }));
    expect(v.compare?.digest).toBe(engine.digest);
  });

  await test.step("the deep link keeps mode B and the split", async () => {
    const v = await values(lab);
    const url = await settledUrl(page, "aalab");
    expect(new URL(url).searchParams.get("aalab")).toBe(`siemens_star~none~256~15~${v.loupe.x}~${v.loupe.y}~taa~75`);
    await page.goto(url);
    await allReady(page);
    expect(await until(labs.first(), (x) => x.compare?.mode === "taa")).toEqual(v);
  });
});

test("a link with a split out of range opens the default state with the engine's reason", async ({ page }) => {
  await page.goto("en/antialiasing/?aalab=siemens_star~msaa4~256~0~72~88~fxaa~150");
  await allReady(page);
  const lab = page.locator("[data-widget=aalab]").first();
  await expect(lab).toHaveAttribute("data-error", /split: must be in \[0, 100\], got 150/);
  const v = await until(lab, (x) => x.mode === "msaa4");
  expect([v.compare, v.loupe]).toEqual([null, { x: 72, y: 88, covered: v.loupe.covered, samples: v.loupe.samples }]);
  // A link of the lab from before the comparison (six values) still opens: no comparison.
  await page.goto("en/antialiasing/?aalab=thin_edges~csaa16~128~0~40~30");
  await allReady(page);
  const old = await until(lab, (x) => x.scene === "thin_edges");
  expect([old.mode, old.size, old.compare, old.loupe.x, old.loupe.y]).toEqual(["csaa16", 128, null, 40, 30]);
});
