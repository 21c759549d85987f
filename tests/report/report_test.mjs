#!/usr/bin/env node
// Browser test of cdprsim HTML reports (docs/report-format.md, "DOM the tests rely on").
//
//   node tests/report/report_test.mjs --chromium /usr/bin/chromium --screenshots DIR
//        [--expect-kind K] [--expect-events KIND]... [--node-modules DIR] [--timeout MS] FILE.html...
//
// Each file is opened from a file:// URL in headless Chromium. One PASS/FAIL line per check;
// exit 0 when all pass, 1 on any failure, 2 on a usage error.
import { readFileSync, mkdirSync, existsSync } from "node:fs";
import path from "node:path";
import { pathToFileURL } from "node:url";
import { CHROMIUM_ARGS, loadPlaywright, foreignAddresses, shotName, watchPage } from "./browser.mjs";

const USAGE =
  "usage: node tests/report/report_test.mjs --chromium PATH --screenshots DIR " +
  "[--expect-kind simulate|compare|cwu|robot|sweep] [--expect-events KIND]... [--expect-tracking] " +
  "[--node-modules DIR] " +
  "[--timeout MS] FILE.html...";

// Minimum chart counts per kind: six panels a-f; compare adds three q overlays; cwu has
// Figs. 24-29 as twelve charts.
// robot (a general robot's run) has eleven: position, errors, orientation, tilt, camera point,
// cable forces, winch angles, voltages, currents, torques, energy residual.
// sweep (a parameter study) has one scatter plot per numeric parameter and metric, at least one.
const MIN_PLOTS = { simulate: 6, compare: 9, cwu: 12, robot: 11, sweep: 1 };

function usage(message) {
  if (message) console.error("report_test: " + message);
  console.error(USAGE);
  process.exit(2);
}

function parseArgs(argv) {
  const opts = { chromium: null, screenshots: null, kind: null, events: [], nodeModules: null,
                 timeout: 20000, files: [], tracking: false };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    const value = () => {
      if (i + 1 >= argv.length) usage(a + " needs a value");
      return argv[++i];
    };
    if (a === "--chromium") opts.chromium = value();
    else if (a === "--screenshots") opts.screenshots = value();
    else if (a === "--expect-kind") opts.kind = value();
    else if (a === "--expect-events") opts.events.push(value());
    else if (a === "--expect-tracking") opts.tracking = true;
    else if (a === "--node-modules") opts.nodeModules = value();
    else if (a === "--timeout") opts.timeout = Number(value());
    else if (a === "-h" || a === "--help") usage();
    else if (a.startsWith("--")) usage("unknown option " + a);
    else opts.files.push(a);
  }
  if (!opts.chromium) usage("--chromium is required");
  if (!opts.screenshots) usage("--screenshots is required");
  if (!opts.files.length) usage("no FILE.html given");
  if (opts.kind && !(opts.kind in MIN_PLOTS)) usage("--expect-kind must be simulate, compare, cwu, robot or sweep");
  if (!(opts.timeout > 0)) usage("--timeout must be a positive number of milliseconds");
  if (!existsSync(opts.chromium)) usage("no Chromium at " + opts.chromium);
  for (const f of opts.files) if (!existsSync(f)) usage("no such file " + f);
  return opts;
}

let failures = 0;
function check(file, name, ok, detail) {
  if (!ok) failures++;
  console.log(`${ok ? "PASS" : "FAIL"} ${path.basename(file)}: ${name}${detail ? " (" + detail + ")" : ""}`);
  return ok;
}

async function testFile(browser, file, opts) {
  const text = readFileSync(file, "utf8");
  const foreign = foreignAddresses(text);
  check(file, "no http(s) address besides www.w3.org namespaces", foreign.length === 0,
        foreign.slice(0, 3).join(", "));

  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  // console errors, and every request that is not the file itself or inline data, counted
  const { consoleErrors, blocked } = await watchPage(page);

  try {
    await page.goto(pathToFileURL(path.resolve(file)).href, { waitUntil: "load", timeout: opts.timeout });
    // The report sets window.cdprReport once: ready true when drawn, ready false with an error
    // message when its DATA cannot be drawn (then the page shows .cdpr-error).
    const settled = await page
      .waitForFunction(() => window.cdprReport && (window.cdprReport.ready === true || "error" in window.cdprReport),
                       null, { timeout: opts.timeout })
      .then(() => true, () => false);
    const rep = settled ? await page.evaluate(() => window.cdprReport) : null;
    if (!check(file, "window.cdprReport.ready", rep && rep.ready === true,
               rep ? "error: " + rep.error : `not set within ${opts.timeout} ms`)) {
      mkdirSync(opts.screenshots, { recursive: true });
      await page.screenshot({ path: path.join(opts.screenshots, `${shotName(file)}-failed.png`), fullPage: true });
      return;
    }
    const kind = rep.kind;
    if (opts.kind) check(file, "kind is " + opts.kind, kind === opts.kind, "got " + kind);
    const dom = await page.evaluate(() => {
      const plots = [...document.querySelectorAll(".cdpr-plot")];
      return {
        plots: plots.length,
        withoutCanvas: plots.filter((p) => !p.querySelector("canvas")).map((p) => p.dataset.panel),
        anims: document.querySelectorAll(".cdpr-anim").length,
        errorBox: document.querySelector(".cdpr-error")?.textContent ?? null,
      };
    });
    check(file, "no error box", dom.errorBox === null, dom.errorBox ?? "");
    const min = MIN_PLOTS[kind] ?? Infinity;
    check(file, `plots >= ${min} for ${kind}`, rep.plots >= min && dom.plots >= min,
          `cdprReport.plots ${rep.plots}, .cdpr-plot ${dom.plots}`);
    check(file, "every .cdpr-plot holds a canvas", dom.plots > 0 && dom.withoutCanvas.length === 0,
          dom.withoutCanvas.join(", "));
    if (kind === "sweep") {
      // the table has a row per run and sorts on a header click; lines and kept links exist
      const sweep = await page.evaluate(() => {
        const data = JSON.parse(document.getElementById("cdpr-data").textContent).sweep;
        const firstRun = () => document.querySelector(".cdpr-sweep-table tbody tr")?.dataset.run;
        const before = firstRun();
        const th = [...document.querySelectorAll(".cdpr-sweep-table th")];
        const metric = th[data.columns.indexOf(data.metrics[0])];
        metric.click();
        const asc = firstRun();
        metric.click();
        const desc = firstRun();
        return {
          rows: document.querySelectorAll(".cdpr-sweep-table tbody tr").length, expected: data.rows.length,
          before, asc, desc, sorted: metric.dataset.sorted,
          lines: document.querySelectorAll(".cdpr-parallel .cdpr-pc-line").length,
          kept: document.querySelectorAll("a.cdpr-kept").length, keptExpected: data.kept.length,
        };
      });
      check(file, "sweep: a table row per run", sweep.rows === sweep.expected && sweep.rows > 0, JSON.stringify(sweep));
      check(file, "sweep: a header click sorts, a second reverses", sweep.sorted === "desc" && sweep.asc !== sweep.desc,
            `first run ${sweep.before} -> ${sweep.asc} -> ${sweep.desc}`);
      check(file, "sweep: a parallel-coordinate line per completed run", sweep.lines > 0, `${sweep.lines} lines`);
      check(file, "sweep: the kept runs link to their reports", sweep.kept >= sweep.keptExpected, `${sweep.kept} links`);
    } else if (check(file, "at least one .cdpr-anim", dom.anims >= 1 && rep.animations >= 1,
              `${dom.anims} in the DOM, cdprReport.animations ${rep.animations}`)) {
      const anim = page.locator(".cdpr-anim").first();
      const parts = await anim.evaluate((el) => ({
        canvas: !!el.querySelector("canvas"), play: !!el.querySelector(".cdpr-play"),
        time: !!el.querySelector(".cdpr-time"), label: !!el.querySelector(".cdpr-time-label"),
      }));
      check(file, ".cdpr-anim holds canvas, .cdpr-play, .cdpr-time, .cdpr-time-label",
            parts.canvas && parts.play && parts.time && parts.label, JSON.stringify(parts));
      if (parts.play && parts.time) {
        const time = anim.locator(".cdpr-time").first();
        const before = Number(await time.inputValue());
        await anim.locator(".cdpr-play").first().click();
        await page.waitForTimeout(600);
        const after = Number(await time.inputValue());
        check(file, "playing advances .cdpr-time", after > before, `${before} -> ${after}`);
      }
    }
    if (kind === "robot") {
      // the carrier is drawn as a body whose pose follows the slider
      const view = page.locator(".cdpr-anim3d").first();
      const body = await view.evaluate((el) => ({
        body: el.dataset.body ?? null, points: Number(el.dataset.bodyPoints || 0),
        faces: Number(el.dataset.bodyFaces || 0),
      }));
      check(file, "robot: the 3-D view draws the carrier as a body (A, attachments, c)",
            body.body !== null && body.points >= 2, JSON.stringify(body));
      const readout = async (fraction) => view.evaluate((el, f) => {
        const slider = el.querySelector(".cdpr-time");
        slider.value = String(Math.round(Number(slider.max) * f));
        slider.dispatchEvent(new Event("input"));
        return el.querySelector(".cdpr-readout").textContent;
      }, fraction);
      const early = await readout(0.1), late = await readout(0.9);
      check(file, "robot: scrubbing moves the pose (roll, pitch, yaw in the readout)",
            /roll, pitch, yaw/.test(late) && early !== late, `${early} | ${late}`);
    }
    if (opts.tracking) {
      // a cdprsim track folder: the tracking figures and charts, and the view error in the 3-D
      // view's readout once the slider moves
      const figs = await page.locator(".cdpr-tracking").count();
      const panels = await page.locator('.cdpr-plot[data-panel^="track-"]').count();
      check(file, "tracking: figures and three charts", figs === 1 && panels === 3, `${figs} figures, ${panels} charts`);
      const text = await page.locator(".cdpr-anim3d").first().evaluate((el) => {
        const slider = el.querySelector(".cdpr-time");
        slider.value = String(Math.round(Number(slider.max) * 0.5));
        slider.dispatchEvent(new Event("input"));
        return el.querySelector(".cdpr-readout").textContent;
      });
      check(file, "tracking: the readout gives the view error and the lag", /view error .* rad, lag .* m/.test(text), text);
    }
    for (const ev of opts.events) {
      const n = await page.locator(`.cdpr-event[data-kind="${ev}"]`).count();
      check(file, `event ${ev} listed`, n > 0, `${n} .cdpr-event[data-kind=${ev}]`);
      if (ev.endsWith("_limit")) {  // drive limits also have a row in the limits table
        const rows = await page.locator(`.cdpr-limit[data-kind="${ev}"]`).count();
        check(file, `limit ${ev} in the limits table`, rows > 0, `${rows} .cdpr-limit[data-kind=${ev}]`);
      }
    }
    mkdirSync(opts.screenshots, { recursive: true });
    const shot = path.join(opts.screenshots, `${shotName(file)}-${kind}.png`);
    await page.screenshot({ path: shot, fullPage: true });
    console.log(`     screenshot ${shot}`);
  } catch (e) {
    check(file, "page opens and runs", false, e.message.split("\n")[0]);
  } finally {
    check(file, "no console error or page error", consoleErrors.length === 0,
          consoleErrors.slice(0, 3).join(" | "));
    check(file, "no request other than file:, data:, blob:", blocked.length === 0,
          blocked.slice(0, 3).join(", "));
    await page.close();
  }
}

async function main() {
  const opts = parseArgs(process.argv.slice(2));
  const { playwright, error } = loadPlaywright(opts.nodeModules);
  if (!playwright) usage(error);
  const { chromium } = playwright;
  const browser = await chromium.launch({ executablePath: opts.chromium, args: CHROMIUM_ARGS });
  try {
    for (const f of opts.files) await testFile(browser, f, opts);
  } finally {
    await browser.close();
  }
  console.log(failures ? `FAIL ${failures} check(s) failed` : "PASS all checks");
  process.exit(failures ? 1 : 0);
}

main().catch((e) => {
  console.error("report_test: " + (e.stack || e));
  process.exit(1);
});
