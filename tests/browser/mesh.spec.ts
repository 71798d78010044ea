// The mesh figure (widgets/mesh/): the WebGL2 canvas matches the moderngl reference render
// (widgets/mesh/reference.py: same engine answers, same shaders, same GL state) in every
// reference state, the light direction included; the wrong winding is culled; the sphere gizmo
// changes the light the engine reports; the grid-size field refuses what the engine refuses,
// with its message, keeping the last good picture; old deep links still open; the mesh
// downloads as files made by trimesh in the browser.
import { readFileSync } from "node:fs";
import { resolve } from "node:path";
import { expect, test, type Page } from "@playwright/test";
import { encode, loadSpec, type State } from "../../widgets/kit/spec";
import { allReady, settled, settledUrl } from "./helpers";

const specJson = JSON.parse(readFileSync(resolve(__dirname, "../../widgets/mesh/spec.json"), "utf8"));
const spec = loadSpec(specJson);
// Written by `python widgets/mesh/reference.py tests/browser/mesh-states.json .cache/reference`.
const REF = resolve(__dirname, "../../.cache/reference");
const states: Record<string, State> = JSON.parse(readFileSync(resolve(REF, "mesh-states.json"), "utf8"));
const link = (s: State) => encodeURIComponent(encode(spec, s));
const mesh = (page: Page) => page.locator("[data-widget=mesh]").first();
const values = async (page: Page) => JSON.parse((await mesh(page).locator(".cj-summary").getAttribute("data-values")) ?? "null");

/** Compare the first mesh canvas with a PNG, in the page; returns difference statistics. */
async function compare(page: Page, png: Buffer) {
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const w = img.naturalWidth, h = img.naturalHeight;
    const read = (src: CanvasImageSource) => {
      const c = document.createElement("canvas");
      c.width = w; c.height = h;
      const ctx = c.getContext("2d")!;
      ctx.drawImage(src, 0, 0, w, h);
      return ctx.getImageData(0, 0, w, h).data;
    };
    const ref = read(img);
    const got = read(document.querySelector<HTMLCanvasElement>("[data-widget=mesh] canvas")!);
    let sum = 0, over16 = 0, max = 0, nonBg = 0;
    for (let i = 0; i < ref.length; i += 4) {
      let d = 0;
      for (let c = 0; c < 3; c++) d = Math.max(d, Math.abs(ref[i + c] - got[i + c]));
      sum += d; max = Math.max(max, d);
      if (d > 16) over16++;
      if (Math.abs(ref[i] - 245) > 3) nonBg++;
    }
    const n = ref.length / 4;
    return { mean: sum / n, max, fractionOver16: over16 / n, coverage: nonBg / n };
  }, png.toString("base64"));
}
const reference = (name: string) => readFileSync(resolve(REF, `mesh-${name}.png`));

/** Tolerance: SwiftShader (Chromium) and llvmpipe (moderngl) rasterize the same triangles with the
 *  same GL rules but differ in edge/sub-pixel rounding and line rasterization, so a few silhouette
 *  and line pixels may differ; interiors must agree. */
function expectMatch(d: { mean: number; fractionOver16: number }) {
  expect(d.mean).toBeLessThan(1.5);
  expect(d.fractionOver16).toBeLessThan(0.005);
}

for (const [name, state] of Object.entries(states)) {
  test(`mesh canvas matches the moderngl reference: ${name}`, async ({ page }) => {
    await page.goto(`mesh/?mesh=${link(state)}`);
    await allReady(page);
    await expect(mesh(page)).toHaveAttribute("data-state", encode(spec, state));
    const d = await compare(page, reference(name));
    console.log(`mesh ${name}: mean |diff| ${d.mean.toFixed(3)}/255, max ${d.max}, pixels off by >16: ${(d.fractionOver16 * 100).toFixed(3)}%, reference coverage ${(d.coverage * 100).toFixed(1)}%`);
    expectMatch(d);
  });
}

test("clockwise winding is culled by the OpenGL convention", async ({ page }) => {
  await page.goto(`mesh/?mesh=${link(states.cw)}`);
  await allReady(page);
  expect((await compare(page, reference("cw"))).mean).toBeLessThan(1.5);
  expect((await compare(page, reference("default"))).mean).toBeGreaterThan(5); // the visible surface is gone
});

test("a deep link written by the figure before the light existed opens the same state", async ({ page }) => {
  test.slow(); // opens the page (Python, numpy, trimesh) twice
  const old = "8~6~0.25~wave~ccw~smooth~0~float~1~0~-0.6~0.75~1.7"; // today's main: 13 fields
  await page.goto(`mesh/?mesh=${old}`);
  await allReady(page);
  await expect(mesh(page)).toHaveAttribute("data-state", encode(spec, states.default));
  await expect(mesh(page)).not.toHaveAttribute("data-error", /.*/);
  expectMatch(await compare(page, reference("default")));
  const below = "8~6~0.25~wave~cw~smooth~0~float~0~0~-0.6~-0.6~1.7"; // the old "below" state
  await page.goto(`en/mesh/?mesh=${below}`);
  await allReady(page);
  expectMatch(await compare(page, reference("below")));
});

test("dragging on the sphere gizmo moves the light the engine reports", async ({ page }) => {
  test.slow(); // opens the page (Python, numpy, trimesh) twice
  await page.goto("en/mesh/");
  await allReady(page);
  const before = await values(page);
  const gizmo = mesh(page).getByRole("slider", { name: "Light direction" });
  await gizmo.scrollIntoViewIfNeeded();
  const box = (await gizmo.boundingBox())!;
  // from the centre towards the lower left of the sphere, in a few pointer moves
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  for (const f of [0.45, 0.35, 0.25]) await page.mouse.move(box.x + box.width * f, box.y + box.height * (1 - f), { steps: 2 });
  await page.mouse.up();
  await expect.poll(async () => (await values(page)).azimuth).not.toBeCloseTo(before.azimuth, 3);
  const url = await settledUrl(page, "mesh");
  const fields = new URL(url).searchParams.get("mesh")!.split("~");
  const az = Number(fields[spec.url.indexOf("lightAz")]), el = Number(fields[spec.url.indexOf("lightEl")]);
  // the light drawn is the engine's direction for the state in the link
  const engine = await page.evaluate(([a, e]) => window.casteljau.call("camera.direction", { azimuth: a, elevation: e }), [az, el]);
  const after = await values(page);
  for (let i = 0; i < 3; i++) expect(after.light[i]).toBeCloseTo(Array.from(engine.direction as ArrayLike<number>)[i], 2);
  expect(after.light).not.toEqual(before.light);
  // the gizmo's text and its slider value follow the engine's angles
  await expect(gizmo).toHaveAttribute("aria-valuetext", `azimuth ${Math.round(engine.azimuth_deg)}°, elevation ${Math.round(engine.elevation_deg)}°`);
  // the keyboard steps the azimuth
  await gizmo.focus();
  await page.keyboard.press("ArrowRight");
  await expect.poll(async () => Number((await mesh(page).getAttribute("data-state"))!.split("~")[spec.url.indexOf("lightAz")])).toBeCloseTo(az + specJson.view.light.keyStep, 2);
  await page.goto(url); // the link holds the angles to 3 decimals
  await allReady(page);
  const reopened = (await values(page)).light;
  for (let i = 0; i < 3; i++) expect(reopened[i]).toBeCloseTo(after.light[i], 2);
});

test("a gizmo drag keeps the figure aria-busy from the pointer move until its state has landed", async ({ page }) => {
  // The gizmo asks the engine for the angles under the pointer (camera.pick_direction, k.latest)
  // before it sets the state, which asks the engine again: the figure must be busy through both,
  // with no idle moment between them, or a test (or a screen reader) reads a stale state.
  await page.goto("en/mesh/");
  await allReady(page);
  const gizmo = mesh(page).getByRole("slider", { name: "Light direction" });
  await gizmo.scrollIntoViewIfNeeded();
  const box = (await gizmo.boundingBox())!;
  await mesh(page).evaluate((root) => {
    const log: string[] = [];
    (window as unknown as { busyLog: string[] }).busyLog = log;
    new MutationObserver((ms) => {
      for (const m of ms) log.push(m.attributeName === "aria-busy" ? (root.getAttribute("aria-busy") === "true" ? "busy" : "idle") : "state");
    }).observe(root, { attributes: true, attributeFilter: ["aria-busy", "data-state"] });
    // after the gizmo's own pointerdown handler, which asks the engine for the picked direction
    const gizmo = [...root.querySelectorAll("[role=slider]")].find((e) => e.getAttribute("aria-label")?.startsWith("Light direction"))!;
    gizmo.addEventListener("pointerdown", () => log.push(root.getAttribute("aria-busy") === "true" ? "down:busy" : "down:idle"));
  });
  await settled(mesh(page));
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.3, box.y + box.height * 0.7);
  await page.mouse.up();
  await settled(mesh(page));
  const log = await page.evaluate(() => (window as unknown as { busyLog: string[] }).busyLog);
  // busy from the pointer's first pick on (the handler has just asked the engine), not only once
  // the state's own request starts; idle only right after a state has landed (the figure may be
  // idle between two pointer events), and idle at the end
  expect(log[0]).toBe("busy");
  expect(log[1]).toBe("down:busy");
  log.forEach((e, i) => {
    if (e === "idle") expect(log[i - 1], `event ${i} of ${log.join(" ")}`).toBe("state");
  });
  expect(log.filter((e) => e === "state").length).toBeGreaterThan(0);
  expect(log[log.length - 1]).toBe("idle");
});

test("a grid size over the engine's cap is refused with the engine's message, keeping the picture", async ({ page }) => {
  await page.goto("en/mesh/");
  await allReady(page);
  const field = mesh(page).getByLabel("Quads along x (xSize)");
  await field.fill("300");
  await field.press("Enter");
  const message = await page.evaluate(() => window.casteljau.call("mesh.figure", { x_size: 300, y_size: 6 }).then(() => "accepted", (e: Error) => e.message));
  expect(message).toMatch(/x_size: must be .*256/); // the front end's refusal (the worker keeps Python's "ValueError: ")
  await expect(mesh(page)).toHaveAttribute("data-error", message);
  await expect(mesh(page).locator(".cj-error")).toContainText(message);
  await expect(mesh(page)).toHaveAttribute("data-state", encode(spec, states.default));
  await expect(field).toHaveValue("8");
  expectMatch(await compare(page, reference("default")));
  // a value the engine accepts clears the message
  await field.fill("3");
  await field.press("Enter");
  await expect(mesh(page)).not.toHaveAttribute("data-error", /.*/);
  expect((await values(page)).vertex_count).toBe(28);
});

test("OBJ and GLB buttons download files made by trimesh in the page, and controls change them", async ({ page }) => {
  await page.goto("en/mesh/");
  await allReady(page);
  const root = mesh(page);
  for (const [label, v] of [["Quads along x (xSize)", "3"], ["Quads along y (ySize)", "2"]]) {
    await root.getByLabel(label).fill(v);
    await root.getByLabel(label).press("Enter");
  }
  await expect(root.locator(".cj-stats")).toContainText("12 vertices, 12 triangles");
  await expect(page).toHaveURL(/mesh=3~2~/);
  // A real browser download: the file the reader would get.
  const obj = page.waitForEvent("download");
  await root.getByRole("button", { name: "OBJ" }).click();
  const objFile = await obj;
  expect(objFile.suggestedFilename()).toBe("casteljau-grid-3x2.obj");
  const text = readFileSync(await objFile.path(), "utf8");
  expect(text.split("\n").filter((l) => l.startsWith("v ")).length).toBe(12);
  expect(text.split("\n").filter((l) => l.startsWith("f ")).length).toBe(12);
  expect(text.split("\n").filter((l) => l.startsWith("vt ")).length).toBe(12);
  const glb = page.waitForEvent("download");
  await root.getByRole("button", { name: "GLB" }).click();
  const glbFile = await glb;
  expect(glbFile.suggestedFilename()).toBe("casteljau-grid-3x2.glb");
  const bytes = readFileSync(await glbFile.path());
  expect(bytes.subarray(0, 4).toString("latin1")).toBe("glTF"); // binary glTF magic
  expect(bytes.readUInt32LE(8)).toBe(bytes.length); // header's total length
});

test("the orbit camera moves with the keyboard within the engine's pitch limit, and the URL keeps the view", async ({ page }) => {
  test.slow(); // opens the page (Python, numpy, trimesh) twice
  await page.goto(`en/mesh/?mesh=${link(states.default)}`);
  await allReady(page);
  const canvas = mesh(page).locator("canvas");
  const before = await canvas.screenshot();
  const start = encode(spec, states.default).split("~");
  await canvas.focus();
  await page.keyboard.press("ArrowLeft"); // yaw + 0.1 rad
  await page.keyboard.press("ArrowUp"); // pitch + 0.1 rad
  await expect.poll(async () => (await canvas.screenshot()).equals(before)).toBe(false);
  const url = await settledUrl(page, "mesh");
  const after = new URL(url).searchParams.get("mesh")!.split("~");
  const yaw = spec.url.indexOf("yaw"), pitch = spec.url.indexOf("pitch");
  expect(Number(after[yaw]) - Number(start[yaw])).toBeCloseTo(0.1, 3);
  expect(Number(after[pitch]) - Number(start[pitch])).toBeCloseTo(0.1, 3);
  expect(after.filter((_, i) => i !== yaw && i !== pitch)).toEqual(start.filter((_, i) => i !== yaw && i !== pitch));
  await page.goto(url);
  await allReady(page);
  expect(await mesh(page).getAttribute("data-state")).toBe(after.join("~"));
  // many steps up stop at the engine's limit (camera.orbit's max_pitch), never beyond
  const maxPitch = await page.evaluate(() => window.casteljau.call("camera.orbit", { yaw: 0, pitch: 0, distance: 2 }).then((c) => c.max_pitch));
  await canvas.focus();
  for (let i = 0; i < 12; i++) await page.keyboard.press("ArrowUp");
  await expect.poll(async () => Number((await mesh(page).getAttribute("data-state"))!.split("~")[pitch])).toBeCloseTo(maxPitch, 3);
});
