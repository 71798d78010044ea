// Input-to-DOM latency of the book's figures (the rotation chapters', then the Bezier, mesh,
// spatial and anti-aliasing chapters'; CHAPTERS=rotation for the first list only), and where the time goes (prints, asserts
// nothing about time). Run: node tests/bench/bench_figures.mjs  (after the site build;
// Debian chromium). For each figure it presses a key on one of its controls STEPS times, waiting
// for each answer, and prints medians (ms) of:
// * drawn: input event -> answer in the DOM (window.casteljau.metrics.drawn, the kit's own metric);
// * engine: the input's engine calls, sent to the worker -> answer revived in the page
//   (window.casteljau.metrics.calls), of which python = registry.call_json in Pyodide (validation,
//   the view model, encoding), convert = toJs + typed arrays in the worker, revive = in the page,
//   setup = in the worker before call_json, to/from = the call's and the answer's transit between
//   page and worker (from = posted in the worker -> handled in the page, so it includes the page's
//   main thread being busy with something else);
// * draw: the widget's draw() (WebGL, SVG, DOM), of which tex = inside KaTeX (katex.render, wrapped);
// * other = drawn - engine - draw: messaging, scheduling and the main thread being busy elsewhere.
// The machine may be shared: `uptime`'s load average is printed with the numbers.
// Env: BENCH_PORT (default 8141), STEPS (default 12), ONLY (comma-separated figure ids), SITE (the
// built site folder, default site/), CHROMIUM.
import { spawn, execSync } from "node:child_process";
import { dirname, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "@playwright/test";

const root = resolve(dirname(fileURLToPath(import.meta.url)), "../..");
const STEPS = Number(process.env.STEPS ?? 12);
const ARGS = ["--no-sandbox", "--disable-background-networking", "--disable-component-update", "--disable-sync",
  "--no-first-run", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"];
// page, figure, the control pressed (role, accessible name)
const FIGURES = [
  { path: "en/euler/", id: "euler", control: ["slider", "First angle (degrees)"] },
  { path: "en/euler/", id: "gimbal", control: ["slider", "First angle (degrees)"] },
  { path: "en/axis-angle/", id: "rodrigues", control: ["slider", "Angle θ (degrees)"] },
  { path: "en/quaternion/", id: "quaternion", control: ["slider", "Angle θ (degrees)"] },
  { path: "en/quaternion/", id: "qproduct", control: ["slider", "Angle of p (degrees)"] },
  { path: "en/interpolation/", id: "slerp3d", control: ["slider", "q₁ angle (degrees)"] },
  { path: "en/squad/", id: "keyframes", control: ["slider", "Animation progress"] },
  { path: "en/dual-quaternion/", id: "skinning", control: ["slider", "Twist of the second bone (degrees)"] },
  // the other chapters' figures (CHAPTERS=rotation limits the run to the list above)
  ...(process.env.CHAPTERS === "rotation" ? [] : [
    { path: "en/bezier/", id: "bezier", control: ["slider", "Parameter t"] },
    { path: "en/bezier/", id: "bezier-join", control: ["slider", "Parameter interval of the second piece, h₁ (h₀ = 1)"] },
    { path: "en/bezier/", id: "bezier-speed", control: ["slider", "Fraction of the length travelled, u"] },
    { path: "en/bezier/", id: "bezier-circle", control: ["slider", "Handle length κ"] },
    { path: "en/mesh/", id: "meshindex", control: ["slider", "Step"] },
    { path: "en/mesh/", id: "mesh", control: ["slider", "Height amplitude"] },
    { path: "en/mesh/", id: "seam", control: ["spinbutton", "Quads around"], keys: ["ArrowUp", "ArrowDown"] },
    { path: "en/spatial/", id: "bvh2d", control: ["slider", "Show levels down to"] },
    { path: "en/spatial/", id: "bvh3d", control: ["slider", "Depth of the boxes shown"] },
    { path: "en/spatial/", id: "quadtree", control: ["slider", "Looseness k"] },
    { path: "en/spatial/", id: "bsp", control: ["slider", "Fragments painted"] },
    { path: "en/spatial/", id: "scenegraph", control: ["slider", "Time (days)"] },
    { path: "en/antialiasing/", id: "aalab", control: ["spinbutton", "Loupe x"], keys: ["ArrowUp", "ArrowDown"] },
  ]),
].filter((f) => !process.env.ONLY || process.env.ONLY.split(",").includes(f.id));
const PORT = Number(process.env.BENCH_PORT ?? 8141);
const median = (a) => (a.length ? [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)] : NaN);

const server = spawn(resolve(root, ".venv/bin/python"), [resolve(root, "widgets/build/serve.py"), resolve(root, process.env.SITE ?? "site"),
  "--port", String(PORT), "--base", "/bench/"], { stdio: ["ignore", "pipe", "inherit"] });
await new Promise((ok) => server.stdout.once("data", ok));
const base = `http://127.0.0.1:${PORT}/bench/`;
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium", args: ARGS });
const rows = [];
try {
  for (const f of FIGURES) {
    const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
    // KaTeX time: wrap katex.render once it exists (loaded before the widgets).
    await page.addInitScript(() => {
      window.__tex = 0;
      const wrap = () => {
        const k = window.katex;
        if (!k || k.__wrapped) return;
        const render = k.render.bind(k);
        k.render = (...a) => { const t = performance.now(); try { return render(...a); } finally { window.__tex += performance.now() - t; } };
        k.__wrapped = true;
      };
      const id = setInterval(() => { wrap(); if (window.katex?.__wrapped) clearInterval(id); }, 5);
    });
    await page.goto(base + f.path);
    const root_ = page.locator(`[data-widget="${f.id}"]`).first();
    await root_.waitFor();
    await page.waitForFunction((id) => document.querySelector(`[data-widget="${id}"]`)?.getAttribute("data-ready") === "true", f.id, { timeout: 180_000 });
    const [role, name] = f.control;
    const ctl = root_.getByRole(role, { name, exact: true }).first();
    await ctl.focus();
    const drawn0 = await page.evaluate((id) => (window.casteljau.metrics.drawn[id] ?? []).length, f.id);
    const snap = () => page.evaluate(() => Object.fromEntries(Object.entries(window.casteljau.metrics.calls).map(([k, v]) => [k, v.length])));
    const KEYS = ["python", "convert", "revive", "engine", "setup", "toWorker", "fromWorker"];
    const per = Object.fromEntries(["tex", ...KEYS].map((k) => [k, []]));
    for (let i = 0; i < STEPS; i++) {
      const counts = await snap();
      const tex0 = await page.evaluate(() => window.__tex);
      const [fwd, back] = f.keys ?? ["ArrowRight", "ArrowLeft"];
      await page.keyboard.press(i % 2 ? back : fwd);
      await page.waitForFunction(([id, n]) => (window.casteljau.metrics.drawn[id] ?? []).length > n, [f.id, drawn0 + i], { timeout: 60_000 });
      const c = await page.evaluate((counts) => {
        const out = { python: 0, convert: 0, revive: 0, engine: 0, setup: 0, toWorker: 0, fromWorker: 0, fns: [] };
        for (const [fn, list] of Object.entries(window.casteljau.metrics.calls)) {
          for (const r of list.slice(counts[fn] ?? 0)) {
            out.python += r.python; out.convert += r.convert; out.revive += r.revive; out.engine += r.total; out.fns.push(fn);
            out.setup += r.setup ?? NaN; out.toWorker += r.toWorker ?? NaN; out.fromWorker += r.fromWorker ?? NaN;
          }
        }
        return out;
      }, counts);
      for (const k of KEYS) per[k].push(c[k]);
      per.tex.push((await page.evaluate(() => window.__tex)) - tex0);
      if (i === 0) console.log(`${f.id}: calls per input ${c.fns.join(", ")}`);
    }
    const m = await page.evaluate((id) => ({ drawn: window.casteljau.metrics.drawn[id], draw: window.casteljau.metrics.draw[id] ?? [] }), f.id);
    const drawn = m.drawn.slice(drawn0);
    rows.push({ figure: f.id, drawn: median(drawn), draw: median(m.draw.slice(-STEPS)), ...Object.fromEntries(["tex", ...KEYS].map((k) => [k, median(per[k])])) });
    await page.close();
  }
} finally {
  await browser.close();
  server.kill();
}
const load = execSync("uptime").toString().trim();
console.log(`\nfigures, input-to-DOM (median of ${STEPS} key presses, ms); ${load}`);
console.log("figure        drawn  engine  python convert  revive   setup      to    from    draw   (tex)   other");
for (const r of rows) {
  const other = r.drawn - r.engine - r.draw;
  console.log([r.figure.padEnd(12), ...[r.drawn, r.engine, r.python, r.convert, r.revive, r.setup, r.toWorker, r.fromWorker, r.draw, r.tex, other].map((v) => v.toFixed(1).padStart(7))].join(" "));
}
