// The viewer in headless Chromium (Debian's chromium, driven by playwright-core), used as a person
// would: arrow keys on the q slider, a mouse drag on the L2 slider's thumb. Checks that the diagram
// and the values follow, that they agree with `footing pose` and `footing draw` for the same
// parameters, and how long a slider move takes from the input event to the redraw on screen.
//
//   node viewer.test.mjs --footing build/release/footing --out build/release/viewer
//        [--chromium /usr/bin/chromium] [--examples examples] [--budget-ms 50] [--fourier-budget-ms N]
//
// --budget-ms bounds the redraw on piecewise terrains (0: measure only, for sanitizer builds);
// --fourier-budget-ms bounds it on the Fourier zig-zag, which is only measured without it.
// Exit code 77 (skipped) when playwright-core is not installed (scripts/install-deps.sh does it).
import { after, before, test } from "node:test";
import assert from "node:assert/strict";
import { spawn, execFileSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";

const here = path.dirname(fileURLToPath(import.meta.url));
const args = { chromium: "/usr/bin/chromium", examples: path.resolve(here, "../../../examples"), "budget-ms": "50" };
for (let i = 2; i < process.argv.length; i += 2) args[process.argv[i].replace(/^--/, "")] = process.argv[i + 1];
for (const need of ["footing", "out"]) {
  if (!args[need]) { console.error(`viewer.test.mjs: --${need} is required`); process.exit(2); }
}
const budget = Number(args["budget-ms"]);
const fourierBudget = args["fourier-budget-ms"] === undefined ? null : Number(args["fourier-budget-ms"]);

let chromium;
try {
  ({ chromium } = await import("playwright-core"));
} catch (e) {
  console.log(`SKIP: playwright-core is not installed in ${here}/node_modules (bash scripts/install-deps.sh installs it)`);
  process.exit(77);
}
fs.mkdirSync(args.out, { recursive: true });

// ---------------------------------------------------------------------------------------------
// The server and the command line

function serve(...extra) {
  return new Promise((resolve, reject) => {
    const proc = spawn(args.footing, ["serve", "--port", "0", ...extra], { stdio: ["ignore", "pipe", "inherit"] });
    process.on("exit", () => proc.kill("SIGTERM"));  // also when a test fails half-way
    let out = "";
    const timer = setTimeout(() => reject(new Error(`footing serve printed no address: ${out}`)), 30000);
    proc.stdout.on("data", (d) => {
      out += d;
      const m = out.match(/viewer at (http:\/\/\S+\/)/);
      if (m) { clearTimeout(timer); resolve({ url: m[1], stop: () => proc.kill("SIGTERM") }); }
    });
    proc.on("error", (e) => { clearTimeout(timer); reject(e); });
    proc.on("exit", (code) => { clearTimeout(timer); reject(new Error(`footing serve exited (${code}): ${out}`)); });
  });
}

// `footing CMD [SCENARIO] --q Q --set ...`: the command line for what the page shows.
const footing = (cmd, scenario, q, sets, ...rest) => execFileSync(args.footing,
  [cmd, ...(scenario ? [scenario] : []), "--q", String(q), ...sets.flatMap((s) => ["--set", s]), ...rest], { encoding: "utf8" });
const poseJson = (scenario, q, sets) => JSON.parse(footing("pose", scenario, q, sets, "--format", "json"));
function drawSvg(scenario, q, sets) {
  const file = path.join(args.out, "expected-diagram.svg");
  footing("draw", scenario, q, sets, "--out", file);
  return fs.readFileSync(file, "utf8");
}

// ---------------------------------------------------------------------------------------------
// What the page shows, read as a person reads it

// The scenario in the form: every visible field with a scenario key, as --set overrides.
const formSets = (page) => page.$$eval("[data-key]", (els) =>
  els.filter((el) => !el.closest("[hidden]")).map((el) => `${el.dataset.key}=${el.value === "" ? "null" : el.value}`));
const fieldValue = (page, key) => page.$eval(`[data-key="${key}"]`, (el) => el.value);
const shownQ = (page) => page.inputValue("#q-number");
const scenarioType = (file) => fs.readFileSync(file, "utf8").match(/type: *(\w+)/)[1];
const valuesTable = (page) => page.$$eval("#values tr", (rows) => rows.map((r) => [r.cells[0] ? r.querySelector("th").textContent : "", r.querySelector("td").textContent]));
// The diagram as a list of elements with their attributes and text, comparable across parsers.
const canonical = (page, svgText) => page.evaluate((text) => {
  const root = text === null ? document.querySelector("#diagram svg")
                             : new DOMParser().parseFromString(text, "image/svg+xml").documentElement;
  if (!root) return [];
  return [root, ...root.querySelectorAll("*")].map((e) => e.localName + " " +
    [...e.attributes].filter((a) => a.name !== "xmlns").map((a) => `${a.name}=${a.value}`).sort().join(" ") +
    (e.children.length === 0 ? ` «${e.textContent}»` : ""));
}, svgText);

const redraws = (page) => page.evaluate(() => Number(document.body.dataset.redraws || 0));
// Waits for the redraw after `before`, without polling the page (which would load it while timed).
function nextRedraw(page, before) {
  return page.evaluate((n) => new Promise((resolve, reject) => {
    const done = () => Number(document.body.dataset.redraws || 0) > n;
    const result = () => ({ ms: Number(document.body.dataset.redrawMs), written: Number(document.body.dataset.writtenMs) });
    if (done()) return resolve(result());
    const timer = setTimeout(() => { observer.disconnect(); reject(new Error(`no redraw after redraw ${n} in 20 s`)); }, 20000);
    const observer = new MutationObserver(() => {
      if (done()) { observer.disconnect(); clearTimeout(timer); resolve(result()); }
    });
    observer.observe(document.body, { attributes: true, attributeFilter: ["data-redraws"] });
  }), before);
}
async function idle(page) {  // the start-up redraw (pose, drawing and sweep) is on screen
  await page.waitForFunction(() => Number(document.body.dataset.redraws || 0) > 0 && document.querySelector("#plot svg"), null, { timeout: 30000 });
}

// The values table the page must show for a `footing pose --format json` document: the page's
// formatting rules, written again here.
function expectedTable(j) {
  const fmt = (v, d = 6) => (v === null || v === undefined) ? "none" : (typeof v === "number" ? +v.toPrecision(d) + "" : String(v));
  const deg = (r) => (r === null || r === undefined) ? "-" : (r * 180 / Math.PI).toFixed(3) + "°";
  const mu = (v) => Array.isArray(v) ? `[${fmt(v[0], 4)}, ${fmt(v[1], 4)}]` : fmt(v);
  const rows = [["status", j.status === "ok" ? "ok" : j.message]];
  if (j.status !== "ok") return rows;
  const p = j.pose, c = j.contacts[1], s = j.statics;
  rows.push(["pitch β", deg(p.pitch)], ["second contact", `${c.feature} at (${fmt(c.point[0])}, ${fmt(c.point[1])}) m`],
            ["centre of mass", `(${fmt(p.com[0])}, ${fmt(p.com[1])}) m`], ["body touches", j.body_contact ? "yes" : "no"]);
  if (j.seed_case) rows.push(["seed's case", j.seed_case]);
  if (!s) return rows;
  if (s.vertical.forces) rows.push(["vertical forces (N)", s.vertical.forces.map((f) => `(${fmt(f[0], 4)}, ${fmt(f[1], 4)})`).join(" ")]);
  const end = (v, inf) => v === null ? inf : fmt(v);
  rows.push(s.vertical.mu_required === null
              ? ["vertical solution", s.vertical.forces ? "no friction holds it: a foot would have to pull, or has no normal force" : "none: the two contacts share an x"]
              : ["vertical solution needs μ ≥", fmt(s.vertical.mu_required)], ["μ*", mu(s.mu_star)],
            ["λ at μ*", s.lambda_at_mu_star === null ? "none" : fmt(s.lambda_at_mu_star) + " N"],
            [`holds at μ = ${mu(s.mu)}`, s.feasible ? "yes" : "no"],
            ["λ interval", s.lambda_interval ? `[${end(s.lambda_interval[0], "−∞")}, ${end(s.lambda_interval[1], "+∞")}] N` : "empty"],
            ["support interval", s.support_interval ? `[${fmt(s.support_interval[0])}, ${fmt(s.support_interval[1])}] m` : "empty"],
            ["margin", s.margin_unbounded ? "unbounded" : (s.margin === null ? "none" : fmt(s.margin * 1000, 4) + " mm")],
            ["V′, V″", s.dV === null ? "not differentiable" : `${fmt(s.dV, 4)} N, ${fmt(s.d2V, 4)} N/m`],
            ["critical tilt", `down ${deg(s.critical_tilt[0])}, up ${deg(s.critical_tilt[1])}`]);
  return rows;
}

// The page agrees with the command line for what its form shows now. `scenario`: the file the
// server was started with, which the page's requests start from while its terrain type is the file's.
async function agreesWithCommandLine(page, what, scenario = null) {
  const sets = await formSets(page);
  const q = Number(await shownQ(page));
  if (scenario && (await page.inputValue("#terrain-type")) !== scenarioType(scenario)) scenario = null;
  const j = poseJson(scenario, q, sets);
  assert.equal(j.status, "ok", `${what}: footing pose ${scenario || ""} --q ${q} ${sets.join(" ")}`);
  assert.deepEqual(await valuesTable(page), expectedTable(j), `${what}: the values table is footing pose's at q = ${q}`);
  const pitch = await page.$eval("#pitch", (el) => Number(el.dataset.value));
  assert.equal(pitch, j.pose.pitch, `${what}: the pitch is footing pose's, to the last bit`);
  assert.deepEqual(await canonical(page, null), await canonical(page, drawSvg(scenario, q, sets)), `${what}: the diagram is footing draw's`);
  return j;
}

// A mouse drag of a range input's thumb by dx pixels, in steps as a hand moves.
async function dragThumb(page, selector, dx, steps = 12) {
  const box = await page.locator(selector).boundingBox();
  const [value, min, max] = await page.$eval(selector, (el) => [+el.value, +el.min, +el.max]);
  const thumb = 16;  // Chromium's thumb; its centre travels over width − thumb
  const x = box.x + thumb / 2 + (value - min) / (max - min) * (box.width - thumb), y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= steps; i++) await page.mouse.move(x + dx * i / steps, y);
  await page.mouse.up();
}

// Redraw latency: `presses` arrow-key moves of a focused slider, each waited for (after one to warm up).
async function latency(page, selector, presses = 10) {
  await page.focus(selector);
  const warm = await redraws(page);
  await page.keyboard.press("ArrowRight");
  await nextRedraw(page, warm);
  const ms = [];
  for (let i = 0; i < presses; i++) {
    const n = await redraws(page);
    await page.keyboard.press(i % 2 ? "ArrowLeft" : "ArrowRight");
    ms.push((await nextRedraw(page, n)).ms);
  }
  ms.sort((a, b) => a - b);
  return { median: ms[Math.floor(ms.length / 2)], max: ms[ms.length - 1] };
}

// The latency of `what`, in up to three rounds while its median is over `limit`: the best round
// counts, so that a burst of load from elsewhere on the machine does not fail the test, while a
// page or server that is slow fails every round.
async function measure(key, limit, what) {
  let best = null;
  for (let round = 1; round <= 3; round++) {
    const m = await what();
    if (best === null || m.median < best.median) best = Object.assign(m, { rounds: round });
    if (!(limit > 0) || best.median < limit) break;
  }
  measured[key] = best;
  return best;
}

// ---------------------------------------------------------------------------------------------

let browser, server;
const measured = {};

before(async () => {
  browser = await chromium.launch({
    executablePath: args.chromium,
    args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--no-first-run", "--disable-background-networking",
           "--disable-component-update", "--disable-sync", "--disable-quic"],
  });
  server = await serve();
});

after(async () => {
  if (browser) await browser.close();
  if (server) server.stop();
  const lines = Object.entries(measured).map(([k, v]) =>
    `  ${k}: median ${v.median.toFixed(1)} ms, max ${v.max.toFixed(1)} ms${v.rounds > 1 ? ` (best of ${v.rounds} rounds)` : ""}`);
  if (lines.length) {
    console.log(`redraw latency, input event to the redraw on screen (load average ${os.loadavg().map((l) => l.toFixed(2)).join(" ")}):\n${lines.join("\n")}`);
  }
});

async function openPage(url = server.url) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  await page.goto(url);
  await idle(page);
  return { page, errors };
}

test("the q slider (arrow keys) and the L2 slider (mouse drag) move the pose; the page agrees with footing pose and draw", async () => {
  const { page, errors } = await openPage();
  // Without a file the page starts from the built-in default, as every command does: the slope.
  assert.equal(await page.inputValue("#terrain-type"), "slope");
  await agreesWithCommandLine(page, "at start");
  // On a zig-zag, where μ* depends on q and the legs.
  const m = await redraws(page);
  await page.selectOption("#terrain-type", "zigzag");
  await nextRedraw(page, m);
  const start = { q: await shownQ(page), table: await valuesTable(page), diagram: await canonical(page, null) };
  assert.ok(start.diagram.length > 20, "a diagram is shown");
  await agreesWithCommandLine(page, "on the zig-zag");

  // q: five presses of the right arrow on the focused slider.
  await page.focus("#q");
  for (let i = 0; i < 5; i++) {
    const n = await redraws(page);
    await page.keyboard.press("ArrowRight");
    await nextRedraw(page, n);
  }
  const afterQ = { q: await shownQ(page), table: await valuesTable(page), diagram: await canonical(page, null) };
  assert.ok(Number(afterQ.q) > Number(start.q), `q went up: ${start.q} → ${afterQ.q}`);
  assert.notDeepEqual(afterQ.table, start.table, "the values changed");
  assert.notDeepEqual(afterQ.diagram, start.diagram, "the diagram changed");
  await agreesWithCommandLine(page, "after the q slider");

  // L2: a drag of its thumb to the right, as a hand does it.
  const l2 = await fieldValue(page, "robot.leg_lengths[1]");
  const plotBefore = await page.innerHTML("#plot");
  const n = await redraws(page);
  await dragThumb(page, "#l2", 60);
  await nextRedraw(page, n);
  await page.waitForFunction(() => !document.querySelector("#status").textContent.includes("computing"), null, { polling: 25 });
  const afterL2 = { l2: await fieldValue(page, "robot.leg_lengths[1]"), table: await valuesTable(page), diagram: await canonical(page, null) };
  assert.ok(Number(afterL2.l2) > Number(l2), `L2 got longer: ${l2} → ${afterL2.l2}`);
  assert.notDeepEqual(afterL2.table, afterQ.table, "the values changed");
  assert.notDeepEqual(afterL2.diagram, afterQ.diagram, "the diagram changed");
  assert.notEqual(await page.innerHTML("#plot"), plotBefore, "the friction plot was swept again");
  await agreesWithCommandLine(page, "after the L2 slider");
  assert.deepEqual(errors, [], "no error in the page");

  const shot = path.join(args.out, "viewer-playwright.png");
  await page.screenshot({ path: shot, fullPage: true });
  console.log(`screenshot: ${shot}`);
  await page.close();
});

test(`a slider move redraws ${budget > 0 ? `within ${budget} ms` : "(measured only: --budget-ms 0)"} on piecewise terrains, with the 200-point sweep`, async () => {
  const { page } = await openPage();
  for (const type of ["slope", "zigzag", "cylinders"]) {  // the page starts on the built-in default's slope
    if (type !== "slope") {
      const n = await redraws(page);
      await page.selectOption("#terrain-type", type);
      await nextRedraw(page, n);
    }
    for (const [key, slider] of [[`${type}, q slider`, "#q"], [`${type}, L2 slider (with the sweep)`, "#l2"]]) {
      const m = await measure(key, budget, () => latency(page, slider));
      if (budget > 0) assert.ok(m.median < budget, `${key}: median ${m.median} ms ≥ ${budget} ms`);
    }
    // A drag (measured only): the last position is on screen soon after the hand stops, one redraw
    // being on its way at a time.
    const n = await redraws(page);
    await dragThumb(page, "#l1", -12, 24);
    const drag = await nextRedraw(page, n);
    await page.waitForFunction(() => !document.querySelector("#status").textContent.includes("computing"), null, { polling: 25 });
    const last = await page.evaluate(() => Number(document.body.dataset.redrawMs));
    measured[`${type}, L1 drag, the last move (with the sweep)`] = { median: last, max: Math.max(last, drag.ms) };
  }
  await page.close();
});

test("the page starts from the scenario the server was started with; another terrain type starts from the default", async () => {
  const file = path.join(args.examples, "sinusoid.yaml");
  const sinusoid = await serve(file);
  try {
    const { page, errors } = await openPage(sinusoid.url);
    assert.equal(await page.inputValue("#terrain-type"), "sinusoid");
    assert.equal(await fieldValue(page, "terrain.amplitude"), "0.02");
    assert.equal(await shownQ(page), "0.05");
    assert.match(await page.textContent("header"), /sinusoid\.yaml/, "the header names the scenario");
    await agreesWithCommandLine(page, "sinusoid.yaml", file);
    const n = await redraws(page);
    await page.selectOption("#terrain-type", "zigzag");
    await nextRedraw(page, n);
    assert.equal(await page.textContent("#banner"), "", "no error after the change of terrain");
    await agreesWithCommandLine(page, "sinusoid.yaml, then zigzag", file);
    assert.deepEqual(errors, [], "no error in the page");
    await page.close();
  } finally {
    sinusoid.stop();
  }
});

test(`the Fourier zig-zag (examples/zigzag_fourier.yaml): redraw ${fourierBudget === null ? "measured only (--fourier-budget-ms N checks it)" : `within ${fourierBudget} ms`}`, async () => {
  const file = path.join(args.examples, "zigzag_fourier.yaml");
  const fourier = await serve(file);
  try {
    const { page } = await openPage(fourier.url);
    assert.equal(await page.inputValue("#terrain-type"), "zigzag_fourier");
    assert.equal(await fieldValue(page, "terrain.harmonics"), "15");
    for (const [key, slider] of [["zigzag_fourier, q slider", "#q"], ["zigzag_fourier, L2 slider (with the sweep)", "#l2"]]) {
      const m = await measure(key, fourierBudget, () => latency(page, slider, 6));
      if (fourierBudget !== null) assert.ok(m.median < fourierBudget, `${key}: median ${m.median} ms ≥ ${fourierBudget} ms`);
    }
    await agreesWithCommandLine(page, "zigzag_fourier.yaml", file);
    await page.close();
  } finally {
    fourier.stop();
  }
});

test("the best-legs option puts the legs footing plan chooses at this q into the fields", async () => {
  const file = path.join(args.examples, "sinusoid.yaml");
  const sinusoid = await serve(file);
  try {
    const { page, errors } = await openPage(sinusoid.url);
    const q = await shownQ(page);
    const plan = JSON.parse(footing("plan", file, q, await formSets(page), "--format", "json", "--quiet"));
    const legs = plan.plan[0].leg_lengths;
    const n = await redraws(page);
    await page.check("#best-legs");
    await nextRedraw(page, n);
    await page.waitForFunction(() => !document.querySelector("#status").textContent.includes("computing"), null, { polling: 25 });
    for (const [k, key] of ["robot.leg_lengths[0]", "robot.leg_lengths[1]"].entries())
      assert.equal(await fieldValue(page, key), legs[k].toFixed(6), `${key}: footing plan's choice at q = ${q}`);
    await agreesWithCommandLine(page, "best legs", file);
    assert.deepEqual(errors, [], "no error in the page");
    await page.close();
  } finally {
    sinusoid.stop();
  }
});
