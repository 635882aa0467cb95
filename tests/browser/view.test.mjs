// The browser test of polyblend view: Playwright drives Debian's Chromium
// against `polyblend view` and checks the page's shapes against the CLI.
//
//   node view.test.mjs --cli POLYBLEND --data TESTS_DATA --examples EXAMPLES --work DIR [--screenshot PNG]
//
// Exit 0 passed, 1 failed, 77 skipped (no Chromium or no node_modules; 1
// instead when POLYBLEND_VIEW_BROWSER_REQUIRED is set).
import { spawn, execFileSync } from "node:child_process";
import { existsSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, copyFileSync } from "node:fs";
import { tmpdir } from "node:os";
import path from "node:path";
import assert from "node:assert/strict";

// Skipped where the tools are missing, unless the caller (CI) requires the test.
const required = Boolean(process.env.POLYBLEND_VIEW_BROWSER_REQUIRED);
const SKIP = required ? 1 : 77;
const cannotRun = required ? "failed: required but cannot run" : "skipped";
const chromiumPath = process.env.CHROMIUM || "/usr/bin/chromium";
const args = Object.fromEntries(
  process.argv.slice(2).reduce((pairs, a, i, all) => (a.startsWith("--") ? [...pairs, [a.slice(2), all[i + 1]]] : pairs), []));

let chromium;
try {
  ({ chromium } = await import("playwright-core"));
} catch {
  console.log(`view browser test: ${cannotRun}: playwright-core is not installed (npm ci in tests/browser)`);
  process.exit(SKIP);
}
if (!existsSync(chromiumPath)) {
  console.log(`view browser test: ${cannotRun}: no Chromium at ${chromiumPath} (apt-get install chromium)`);
  process.exit(SKIP);
}

mkdirSync(args.work, { recursive: true });
const work = (name) => path.join(args.work, name);
const setFiles = (set) => {
  const dir = path.join(args.data, "sets", set);
  return readdirSync(dir).filter((f) => f.endsWith(".poly")).sort().map((f) => path.join(dir, f));
};

// ---- helpers ----------------------------------------------------------------------

function cli(...commandArgs) {
  execFileSync(args.cli, commandArgs, { stdio: ["ignore", "ignore", "inherit"] });
}

function readPoly(file) {
  const numbers = readFileSync(file, "utf8").trim().split(/\s+/).map(Number);
  const points = [];
  for (let i = 1; i < numbers.length; i += 2) points.push([numbers[i], numbers[i + 1]]);
  assert.equal(points.length, numbers[0]);
  return points;
}

function pathPoints(d) {
  const numbers = d.split(/[MLZ\s]+/).filter((s) => s.length).map(Number);
  const points = [];
  for (let i = 0; i < numbers.length; i += 2) points.push([numbers[i], numbers[i + 1]]);
  return points;
}

// Exact equality of every coordinate: the page must show the library's doubles.
function assertSamePolygon(actual, expected, what) {
  assert.equal(actual.length, expected.length, `${what}: vertex count`);
  for (let i = 0; i < actual.length; ++i)
    if (actual[i][0] !== expected[i][0] || actual[i][1] !== expected[i][1])
      assert.fail(`${what}: vertex ${i} is ${actual[i]} on the page, ${expected[i]} from the CLI`);
}

// Starts `polyblend view` and resolves with the server and the printed URL.
function startView(inputs) {
  return new Promise((resolve, reject) => {
    const server = spawn(args.cli, ["view", ...inputs], { stdio: ["ignore", "pipe", "inherit"] });
    let out = "";
    server.stdout.on("data", (chunk) => {
      out += chunk;
      const url = out.match(/http:\/\/127\.0\.0\.1:\d+\//);
      if (url) resolve({ server, url: url[0] });
    });
    server.on("exit", (code) => reject(new Error(`polyblend view exited with ${code}: ${out}`)));
  });
}

async function settle(page) {
  await page.waitForFunction(() => {
    const view = window.polyblendView;
    return view.ready && !view.busy && view.shown === view.current();
  });
  const error = await page.evaluate(() => window.polyblendView.error);
  assert.equal(error, null, "the page reported an error");
}

// Drags a range input's thumb to `fraction` of its width, as a person would.
async function drag(page, selector, fraction) {
  const box = await page.locator(selector).boundingBox();
  const y = box.y + box.height / 2;
  await page.mouse.move(box.x + box.width / 2, y);
  await page.mouse.down();
  await page.mouse.move(box.x + fraction * box.width, y, { steps: 8 });
  await page.mouse.up();
  await settle(page);
}

const blendPath = async (page, id = "#blend-path") => pathPoints(await page.locator(id).getAttribute("d"));

async function download(page, button, name) {
  const [file] = await Promise.all([page.waitForEvent("download"), page.click(button)]);
  await file.saveAs(work(name));
  return work(name);
}

// ---- the checks -------------------------------------------------------------------

async function checkUniformSet(context, measurements) {
  const shapes = setFiles("geo-italy-greece-japan-n2000");
  const { server, url } = await startView(shapes);
  try {
    const page = await context.newPage();
    await page.goto(url);
    await settle(page);
    const before = await blendPath(page);
    assert.equal(before.length, 2000);

    await drag(page, "#weight-0-1", 0.15);
    const weights = await page.evaluate(() => [0, 1, 2].map((s) => document.getElementById(`weight-0-${s}`).value));
    const after = await blendPath(page);
    assert.notDeepEqual(after, before, "moving a weight slider changed nothing");
    cli("blend", ...shapes, "-w", weights.join(","), "-o", work("cli.poly"));
    assertSamePolygon(after, readPoly(work("cli.poly")), "hierarchical blend");

    await page.click("#compare");
  await settle(page);
    assert.ok(await page.locator("#linear-figure").isVisible(), "the linear blend is not shown");
    cli("blend", ...shapes, "-w", weights.join(","), "--method", "linear", "-o", work("cli-linear.poly"));
    assertSamePolygon(await blendPath(page, "#linear-path"), readPoly(work("cli-linear.poly")), "linear blend");

    await drag(page, "#level", 0.9);
    const level = Number(await page.locator("#level").inputValue());
    assert.ok(level > 0, "the level slider did not move");
    const levelPolygon = pathPoints(await page.locator("#blend-level").getAttribute("d"));
    assert.ok(levelPolygon.length > 2 && levelPolygon.length < 2000, `level ${level} has ${levelPolygon.length} vertices`);
    assert.ok((await page.locator("#blend-triangles path").count()) > 1, "no triangles coloured by level");
    assertSamePolygon(await blendPath(page), after, "the blend under the level view");

    const spec = await download(page, "#download-spec", "frame.json");
    cli("blend", "--spec", spec, "-o", work("spec.poly"));
    assertSamePolygon(after, readPoly(work("spec.poly")), "the downloaded spec's blend");
    const poly = await download(page, "#download-poly", "frame.poly");
    assert.equal(readFileSync(poly, "utf8"), readFileSync(work("cli.poly"), "utf8"), "the downloaded .poly");
    const svg = readFileSync(await download(page, "#download-svg", "frame.svg"), "utf8");
    assert.match(svg, /<svg[^>]*xmlns="http:\/\/www.w3.org\/2000\/svg"/);

    await drag(page, "#level", 0.55);
    await page.screenshot({ path: work("view.png") });
    if (args.screenshot) copyFileSync(work("view.png"), args.screenshot);
    await page.keyboard.press("Home");
    await settle(page);
    assert.equal(await page.locator("#blend-triangles path").count(), 0, "level 0 still shows triangles");

    await page.click("#repair");
    await settle(page);
    cli("blend", ...shapes, "-w", weights.join(","), "--repair", "-o", work("cli-repair.poly"));
    assertSamePolygon(await blendPath(page), readPoly(work("cli-repair.poly")), "repaired blend");
    assert.match(await page.locator("#blend-caption").textContent(), /repair/, "the caption says nothing of the repair");
    await page.click("#repair");
    await settle(page);

    await measure(page, measurements);
    await page.close();
  } finally {
    server.kill();
  }
}

// Requests per second of sequential blend round trips, and pictures per
// second while a weight slider moves on every animation frame.
async function measure(page, measurements) {
  await page.click("#compare");
  await settle(page);  // the single blend, as when dragging without the comparison
  Object.assign(measurements, await page.evaluate(async () => {
    const body = JSON.stringify({ weights: [[0.3, 0.5, 0.2]] });
    let requests = 0;
    const start = performance.now();
    while (performance.now() - start < 2000) {
      const r = await fetch("/api/blend", { method: "POST", headers: { "Content-Type": "application/json" }, body });
      await r.json();
      requests += 1;
    }
    const roundTripsPerSecond = requests / ((performance.now() - start) / 1000);

    const slider = document.getElementById("weight-0-0");
    const rendersBefore = window.polyblendView.renders;
    let frames = 0;
    const dragStart = performance.now();
    await new Promise((done) => {
      const step = (now) => {
        slider.value = 0.5 + 0.5 * Math.sin(frames / 10);
        slider.dispatchEvent(new Event("input"));
        frames += 1;
        if (now - dragStart < 3000) requestAnimationFrame(step);
        else done();
      };
      requestAnimationFrame(step);
    });
    const seconds = (performance.now() - dragStart) / 1000;
    return {
      roundTripsPerSecond,
      picturesPerSecond: (window.polyblendView.renders - rendersBefore) / seconds,
      animationFramesPerSecond: frames / seconds,
    };
  }));
  // Coalesced, never queued: once the slider stops, the picture is that of its last value.
  await settle(page);
  const latest = await page.evaluate(async () => {
    const r = await fetch("/api/blend", { method: "POST", headers: { "Content-Type": "application/json" },
      body: JSON.stringify({ weights: [[0, 1, 2].map((s) => Number(document.getElementById(`weight-0-${s}`).value))] }) });
    return (await r.json()).points;
  });
  assertSamePolygon(await blendPath(page), latest, "the picture after the slider stopped");
}

async function checkMorphSpec(context) {
  const spec = path.join(args.examples, "specs", "dog-to-duck-via-turkey.json");
  const { server, url } = await startView([spec]);
  try {
    const page = await context.newPage();
    await page.goto(url);
    await settle(page);
    assert.ok(await page.locator("#time-control").isVisible(), "no time slider for a morph");
    assert.equal(await page.locator("#groups fieldset").count(), 3, "one set of sliders per group");
    await drag(page, "#time", 0.4);
    const t = await page.locator("#time").inputValue();
    cli("blend", "--spec", spec, "--t", t, "-o", work("morph-cli.poly"));
    const frame = await blendPath(page);
    assertSamePolygon(frame, readPoly(work("morph-cli.poly")), `the morph at t = ${t}`);

    await drag(page, "#sigma", 0.3);
    await page.click("#scaling-1");
    await settle(page);
    const changed = await blendPath(page);
    assert.notDeepEqual(changed, frame, "sigma and scaling changed nothing");
    const downloaded = await download(page, "#download-spec", "morph-frame.json");
    cli("blend", "--spec", downloaded, "-o", work("morph-spec.poly"));
    assertSamePolygon(changed, readPoly(work("morph-spec.poly")), "the downloaded spec of a morph frame");

    const renders = await page.evaluate(() => window.polyblendView.renders);
    await page.click("#play");
    await page.waitForTimeout(500);
    await page.click("#play");
    await settle(page);
    assert.ok((await page.evaluate(() => window.polyblendView.renders)) > renders + 5, "play did not animate");
    assert.notEqual(await page.locator("#time").inputValue(), t, "play did not move the time");
    await page.close();
  } finally {
    server.kill();
  }
}

// ---- main -------------------------------------------------------------------------

const profile = mkdtempSync(path.join(tmpdir(), "polyblend-view-chromium-"));
let context;
let failed = false;
try {
  context = await chromium.launchPersistentContext(profile, {
    executablePath: chromiumPath,
    headless: true,
    acceptDownloads: true,
    viewport: { width: 1280, height: 800 },
    args: ["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
           "--disable-sync", "--no-first-run"],
  });
  const measurements = {};
  await checkUniformSet(context, measurements);
  console.log(`view: 2000 vertices, 3 shapes: ${measurements.roundTripsPerSecond.toFixed(0)} blend round trips/s; ` +
              `dragging a slider: ${measurements.picturesPerSecond.toFixed(1)} pictures/s ` +
              `at ${measurements.animationFramesPerSecond.toFixed(1)} animation frames/s`);
  assert.ok(measurements.picturesPerSecond >= 20, "the picture updates too slowly while dragging");
  await checkMorphSpec(context);
} catch (e) {
  failed = true;
  console.error(`view browser test: ${e.stack || e}`);
} finally {
  if (context) await context.close();
  rmSync(profile, { recursive: true, force: true });
}
console.log(failed ? "0 passed, 1 failed" : "1 passed, 0 failed");
process.exit(failed ? 1 : 0);
