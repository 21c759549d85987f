#!/usr/bin/env node
// Browser test of the 3-D view of a workspace report (docs/report-format.md, "The workspace
// view"): what the page shows is checked against the folder's points.csv and summary.json,
// read here independently of the report writer.
//
//   node tests/report/workspace_test.mjs --chromium PATH --screenshots DIR --points POINTS.csv
//        [--summary SUMMARY.json] [--measure FRAMES] [--node-modules DIR] [--timeout MS] FILE.html
//
// --measure also prints the page's load time and the mean time of FRAMES rotate frames (no
// check depends on a time). One PASS/FAIL line per check; exit 0 when all pass, 1 on any
// failure, 2 on a usage error.
import { readFileSync, mkdirSync, existsSync } from "node:fs";
import path from "node:path";
import { pathToFileURL } from "node:url";
import { parseArgs } from "node:util";
import { CHROMIUM_ARGS, loadPlaywright, foreignAddresses, shotName, watchPage } from "./browser.mjs";

const USAGE =
  "usage: node tests/report/workspace_test.mjs --chromium PATH --screenshots DIR --points CSV " +
  "[--summary JSON] [--measure FRAMES] [--expect-decimation STEP] [--node-modules DIR] [--timeout MS] FILE.html";

function usage(message) {
  if (message) console.error("workspace_test: " + message);
  console.error(USAGE);
  process.exit(2);
}

function options(argv) {
  let parsed;
  try {
    parsed = parseArgs({
      args: argv, allowPositionals: true, strict: true,
      options: {
        chromium: { type: "string" }, screenshots: { type: "string" }, points: { type: "string" },
        summary: { type: "string" }, measure: { type: "string", default: "0" },
        "expect-decimation": { type: "string", default: "0" },
        "node-modules": { type: "string" }, timeout: { type: "string", default: "60000" },
        help: { type: "boolean", short: "h" },
      },
    });
  } catch (e) {
    usage(e.message);
  }
  const v = parsed.values;
  if (v.help) usage();
  if (!v.chromium || !v.screenshots || !v.points || parsed.positionals.length !== 1) {
    usage("--chromium, --screenshots, --points and one FILE.html are required");
  }
  const opts = { chromium: v.chromium, screenshots: v.screenshots, points: v.points, file: parsed.positionals[0],
                 summary: v.summary ?? path.join(path.dirname(v.points), "summary.json"),
                 measure: Number(v.measure), nodeModules: v["node-modules"], timeout: Number(v.timeout),
                 expectDecimation: Number(v["expect-decimation"]) };
  if (!(opts.timeout > 0)) usage("--timeout must be a positive number of milliseconds");
  if (!(Number.isInteger(opts.measure) && opts.measure >= 0)) usage("--measure must be a number of frames >= 0");
  if (!(Number.isInteger(opts.expectDecimation) && (opts.expectDecimation === 0 || opts.expectDecimation >= 2))) {
    usage("--expect-decimation must be 0 (none) or a step >= 2");
  }
  for (const f of [opts.chromium, opts.points, opts.summary, opts.file]) if (!existsSync(f)) usage("no such file " + f);
  return opts;
}

let failures = 0;
function check(name, ok, detail) {
  if (!ok) failures++;
  console.log(`${ok ? "PASS" : "FAIL"} ${name}${detail ? " (" + detail + ")" : ""}`);
  return ok;
}

// points.csv as the view must show it: per row its coordinate cells, its class (the first
// criterion failed, docs/workspace.md sec. 1) and its binding text; the counts per class and per
// binding limit (the text up to '@').
function readPoints(file) {
  const lines = readFileSync(file, "utf8").split("\n").filter((l) => l.length);
  const header = lines[0].split(",");
  const at = (name) => header.indexOf(name);
  const actuator = at("actuator") >= 0;
  const rows = [];
  const classCounts = { feasible: 0, kinematic: 0, static: 0, actuator: 0 };
  const limitCounts = {};
  const closureCounts = { closure: 0, no_closure: 0 };
  for (const line of lines.slice(1)) {
    // binding texts hold no comma or quote (names are model identifiers)
    const c = line.split(",");
    const kin = c[at("kinematic")] === "1", wrench = c[at("wrench_feasible")] === "1";
    const act = actuator ? c[at("actuator")] === "1" : wrench;
    const cls = !kin ? "kinematic" : !wrench ? "static" : !act ? "actuator" : "feasible";
    const binding = actuator && wrench ? c[at("actuator_binding")] : c[at("binding")];
    classCounts[cls]++;
    closureCounts[c[at("wrench_closure")] === "1" ? "closure" : "no_closure"]++;
    if (cls !== "feasible") { const key = binding.split("@")[0]; limitCounts[key] = (limitCounts[key] || 0) + 1; }
    rows.push({ xyz: [c[at("x[m]")], c[at("y[m]")], c[at("z[m]")]].map(Number), cls, binding,
                closure: c[at("wrench_closure")] === "1" });
  }
  return { rows, classCounts, limitCounts, closureCounts, actuator };
}

// A decimated view (docs/report-format.md, "Size and speed") shows every step-th row along each
// axis: those rows and their counts are what it must show.
function shownPoints(points, M, step) {
  const out = { rows: [], classCounts: { feasible: 0, kinematic: 0, static: 0, actuator: 0 }, limitCounts: {},
                closureCounts: { closure: 0, no_closure: 0 }, actuator: points.actuator };
  for (let iz = 0; iz < M; iz += step) {
    for (let iy = 0; iy < M; iy += step) {
      for (let ix = 0; ix < M; ix += step) {
        const r = points.rows[ix + M * (iy + M * iz)];
        out.rows.push(r);
        out.classCounts[r.cls]++;
        out.closureCounts[r.closure ? "closure" : "no_closure"]++;
        if (r.cls !== "feasible") { const key = r.binding.split("@")[0]; out.limitCounts[key] = (out.limitCounts[key] || 0) + 1; }
      }
    }
  }
  return out;
}

const sameCounts = (a, b) => {
  const keys = new Set([...Object.keys(a), ...Object.keys(b)]);
  return [...keys].every((k) => (a[k] || 0) === (b[k] || 0));
};

async function legendCounts(page) {
  return page.evaluate(() => Object.fromEntries([...document.querySelectorAll("section.cdpr-ws3d .cdpr-ws3d-group")]
    .map((li) => [li.dataset.group, Number(li.dataset.count)])));
}

// The canvas: the share of pixels that are not the background, and the pixel at a CSS point.
async function canvasFacts(page, at) {
  return page.evaluate((p) => {
    const c = document.querySelector("section.cdpr-ws3d canvas.cdpr-ws3d-canvas");
    const ctx = c.getContext("2d");
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    let drawn = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] !== 251 || d[i + 1] !== 251 || d[i + 2] !== 253) drawn++;
    const dpr = c.width / c.getBoundingClientRect().width;
    const px = p ? [...ctx.getImageData(Math.round(p.x * dpr), Math.round(p.y * dpr), 1, 1).data].slice(0, 3) : null;
    return { share: drawn / (d.length / 4), pixel: px, sum: d.reduce((a, v, i) => (a + v * ((i % 7) + 1)) % 1000000007, 0) };
  }, at);
}

// The pixel is the base colour darkened by one factor (depth shade, edge): every channel
// base * f within rounding, f in (0.3, 1].
function shadeOf(pixel, hex) {
  const base = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
  const k = base.indexOf(Math.max(...base));
  const f = pixel[k] / base[k];
  const ok = f > 0.3 && f <= 1.01 && base.every((b, i) => Math.abs(b * f - pixel[i]) <= 2.5);
  return { ok, f };
}

async function main() {
  const opts = options(process.argv.slice(2));
  const all = readPoints(opts.points);
  let points = all;
  const summary = JSON.parse(readFileSync(opts.summary, "utf8"));
  let n = points.rows.length;
  check("points.csv has resolution^3 rows", n === summary.resolution ** 3, `${n} rows, resolution ${summary.resolution}`);
  // the summary's counts are the same points seen from the other side
  const s = summary.counts;
  const fromSummary = {
    feasible: points.actuator ? s.actuator : s.wrench_feasible, kinematic: summary.points - s.kinematic,
    static: s.kinematic - s.wrench_feasible, actuator: points.actuator ? s.wrench_feasible - s.actuator : 0,
  };
  check("points.csv's classes agree with summary.json's counts", sameCounts(points.classCounts, fromSummary),
        `${JSON.stringify(points.classCounts)} vs ${JSON.stringify(fromSummary)}`);

  const text = readFileSync(opts.file, "utf8");
  const foreign = foreignAddresses(text);
  check("no http(s) address besides www.w3.org namespaces", foreign.length === 0, foreign.slice(0, 3).join(", "));

  const { playwright, error } = loadPlaywright(opts.nodeModules);
  if (!playwright) usage(error);
  const browser = await playwright.chromium.launch({ executablePath: opts.chromium, args: CHROMIUM_ARGS });
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  const { consoleErrors, blocked } = await watchPage(page);
  try {
    await page.goto(pathToFileURL(path.resolve(opts.file)).href, { waitUntil: "load", timeout: opts.timeout });
    const settled = await page.waitForFunction(() => window.cdprWorkspace, null, { timeout: opts.timeout }).then(() => true, () => false);
    const rep = settled ? await page.evaluate(() => window.cdprWorkspace) : null;
    if (!check("window.cdprWorkspace.ready with one view", rep && rep.ready === true && rep.views === 1,
               rep ? JSON.stringify(rep) : `not set within ${opts.timeout} ms`)) return;
    await page.locator("section.cdpr-ws3d").first().scrollIntoViewIfNeeded();

    // a grid larger than the view turns smoothly is shown decimated, and says so
    const data = await page.evaluate(() => JSON.parse(document.querySelector("script.cdpr-ws3d-data").textContent));
    const dec = data.decimation;
    if (opts.expectDecimation) {
      check(`decimated by ${opts.expectDecimation} to at most 150000 points, the hint naming the grid`,
            dec && dec.step === opts.expectDecimation && dec.grid_resolution === summary.resolution && dec.grid_points === n &&
            data.resolution === Math.ceil(summary.resolution / dec.step) && data.resolution ** 3 <= 150000 &&
            (await page.evaluate(() => document.querySelector("section.cdpr-ws3d .cdpr-ws3d-hint").textContent))
              .includes(`of the ${n} points of the ${summary.resolution}^3 grid`),
            JSON.stringify(dec));
    } else {
      check("not decimated", dec === null, JSON.stringify(dec));
    }
    if (dec) {
      points = shownPoints(all, summary.resolution, dec.step);
      n = points.rows.length;
    }

    // the view renders: a good share of the canvas is points and lines
    const before = await canvasFacts(page, null);
    check("the canvas is not blank (over 5 % of it drawn)", before.share > 0.05, `${(100 * before.share).toFixed(1)} %`);

    // the legend's counts are points.csv's, per class
    const classes = await legendCounts(page);
    check("legend: the class counts equal points.csv's", sameCounts(classes, points.classCounts),
          `${JSON.stringify(classes)} vs ${JSON.stringify(points.classCounts)}`);

    // anchors and inscribed boxes come from summary.json
    check("the anchors of summary.json are drawn", data.anchors.length === (summary.anchors || []).length && data.anchors.length > 0,
          `${data.anchors.length} in the view, ${(summary.anchors || []).length} in summary.json`);
    const box = await page.evaluate(() => document.querySelector('li[data-box="wrench_feasible"]')?.textContent ?? null);
    const ib = summary.inscribed_box;
    check("legend: the inscribed box's points and volume are summary.json's",
          ib ? box !== null && box.includes(ib.points.join(" × ")) && box.includes(ib.volume_m3.toFixed(3) + " m³") : box === null, box ?? "none");

    // a click on known points names them: one of each class drawn on top somewhere
    const picks = await page.evaluate((n2) => {
      const v = document.querySelector("section.cdpr-ws3d").cdprView;
      const data2 = JSON.parse(document.querySelector("script.cdpr-ws3d-data").textContent);
      const found = {};
      for (let k = 0; k < n2; k++) {
        const c = data2.class[k];
        if (found[c]) continue;
        const p = v.screenOf(k);
        if (p && p.drawn) found[c] = { k, x: p.x, y: p.y };
      }
      return Object.values(found);
    }, n);
    check("points of at least two classes are on top somewhere", picks.length >= 2, `${picks.length}`);
    let canvasBox = await page.locator("section.cdpr-ws3d canvas.cdpr-ws3d-canvas").boundingBox();
    for (const p of picks) {
      const row = points.rows[p.k];
      await page.mouse.click(canvasBox.x + p.x, canvasBox.y + p.y);
      const got = await page.evaluate(() => ({
        selected: Number(document.querySelector("section.cdpr-ws3d").dataset.selected),
        text: document.querySelector("section.cdpr-ws3d .cdpr-ws3d-readout").textContent,
      }));
      const label = data.classes.find((c) => c.name === row.cls).label;
      const coords = `(${row.xyz.map((x) => x.toFixed(4)).join(", ")}) m`;
      const named = got.selected === p.k && got.text.includes(coords) && got.text.includes(label) &&
                    (row.cls === "feasible" && !points.actuator ? true : got.text.includes(row.binding)) &&
                    got.text.endsWith(row.closure ? "; wrench closure" : "; no wrench closure");
      check(`a click names point ${p.k} (${row.cls}): coordinates, class, binding limit, closure of points.csv`, named,
            `${got.text} | expected ${coords}, ${label}, ${row.binding}`);
    }

    // the z-slices: one per layer, captioned with points.csv's z, a cell in its point's colour
    // and a click on it naming that point
    const M = data.resolution;
    const layers = await page.evaluate(() => [...document.querySelectorAll("section.cdpr-ws3d .cdpr-ws3d-figure")]
      .map((f) => ({ z: Number(f.querySelector("canvas").dataset.z), caption: f.querySelector("figcaption").textContent })));
    const zOf = (iz) => points.rows[iz * M * M].xyz[2].toFixed(3);
    check("z-slices: one per layer, from the top, captioned with points.csv's z",
          layers.length === M && layers.every((l, i) => l.z === M - 1 - i && l.caption === `z = ${zOf(l.z)} m`),
          `${layers.length} slices; first ${layers[0]?.caption}, last ${layers[layers.length - 1]?.caption}`);
    const probeK = picks.find((p) => points.rows[p.k].cls !== "feasible")?.k ?? picks[0].k;
    const cellOf = await page.evaluate((k) => {
      const v = document.querySelector("section.cdpr-ws3d").cdprView, at2 = v.sliceOf(k);
      const c = document.querySelector(`section.cdpr-ws3d canvas.cdpr-ws3d-slice[data-z="${at2.z}"]`);
      const r = c.getBoundingClientRect(), f = c.width / r.width;
      const px = [...c.getContext("2d").getImageData(Math.floor(at2.x * f), Math.floor(at2.y * f), 1, 1).data].slice(0, 3);
      return { ...at2, left: r.left + window.scrollX, top: r.top + window.scrollY, pixel: px, colour: v.colourOf(k) };
    }, probeK);
    const hexOf = (px) => "#" + px.map((v) => v.toString(16).padStart(2, "0")).join("");
    check(`z-slices: point ${probeK}'s cell has its class colour`, hexOf(cellOf.pixel) === cellOf.colour, `${hexOf(cellOf.pixel)} vs ${cellOf.colour}`);
    await page.locator(`section.cdpr-ws3d canvas.cdpr-ws3d-slice[data-z="${cellOf.z}"]`).click({ position: { x: cellOf.x, y: cellOf.y } });
    const sliceClick = await page.evaluate(() => ({
      selected: Number(document.querySelector("section.cdpr-ws3d").dataset.selected),
      text: document.querySelector("section.cdpr-ws3d .cdpr-ws3d-readout").textContent,
    }));
    const probeRow = points.rows[probeK];
    check(`z-slices: a click on a cell names its point ${probeK}`,
          sliceClick.selected === probeK && sliceClick.text.includes(`(${probeRow.xyz.map((x) => x.toFixed(4)).join(", ")}) m`) &&
          sliceClick.text.includes(probeRow.binding), sliceClick.text);
    await page.locator("section.cdpr-ws3d canvas.cdpr-ws3d-canvas").scrollIntoViewIfNeeded();

    // the toggle colours by the binding limit: new legend, counts from points.csv, and the
    // pixel of an infeasible point turns from its class colour to its limit's
    const probe = picks.find((p) => points.rows[p.k].cls !== "feasible");
    const at = probe ? await page.evaluate((k) => document.querySelector("section.cdpr-ws3d").cdprView.screenOf(k), probe.k) : null;
    const colourBefore = probe ? await page.evaluate((k) => document.querySelector("section.cdpr-ws3d").cdprView.colourOf(k), probe.k) : null;
    const pixelBefore = (await canvasFacts(page, at)).pixel;
    await page.click('section.cdpr-ws3d button[data-mode="limit"]');
    const limits = await legendCounts(page);
    const expected = { feasible: points.classCounts.feasible, ...points.limitCounts };
    check("toggle: the legend lists the binding limits with points.csv's counts", sameCounts(limits, expected),
          `${JSON.stringify(limits)} vs ${JSON.stringify(expected)}`);
    // every limit group says what its limit means (hover text), cable_tension its bounds
    const titles = await page.evaluate(() => Object.fromEntries([...document.querySelectorAll("section.cdpr-ws3d .cdpr-ws3d-group")]
      .filter((li) => li.dataset.group !== "feasible").map((li) => [li.dataset.group, li.title])));
    check("toggle: every binding limit's legend entry names its meaning",
          Object.values(titles).every((t) => t.length > 0) &&
          Object.entries(titles).every(([g, t]) => !g.startsWith("cable_tension") || t.includes("[t_min, t_max]")),
          JSON.stringify(titles));
    const summaryLimits = { ...summary.binding, ...(summary.actuator_binding ? summary.actuator_binding.limits : {}) };
    check("toggle: the binding-limit counts equal summary.json's binding and actuator_binding",
          sameCounts(all.limitCounts, summaryLimits), JSON.stringify(summaryLimits));
    const after = await canvasFacts(page, at);
    if (check("an infeasible point is on top to probe the colours", !!probe)) {
      const colourAfter = await page.evaluate((k) => document.querySelector("section.cdpr-ws3d").cdprView.colourOf(k), probe.k);
      const key = points.rows[probe.k].binding.split("@")[0];
      const swatch = await page.evaluate((g) => [...document.querySelectorAll("section.cdpr-ws3d .cdpr-ws3d-group")]
        .find((li) => li.dataset.group === g)?.dataset.colour ?? null, key);
      const was = shadeOf(pixelBefore, colourBefore), now = shadeOf(after.pixel, colourAfter);
      check("toggle: the probed point's colour changes to its limit's legend colour",
            colourAfter !== colourBefore && colourAfter === swatch && was.ok && now.ok,
            `${colourBefore} -> ${colourAfter} (legend ${swatch}), pixel ${pixelBefore} -> ${after.pixel}`);
    }
    check("toggle: the picture changes", after.sum !== before.sum);

    // the closure colouring (issue 11): counts of points.csv's wrench_closure and summary.json's
    await page.click('section.cdpr-ws3d button[data-mode="closure"]');
    const closure = await legendCounts(page);
    check("closure mode: the legend's counts equal points.csv's and summary.json's wrench_closure",
          sameCounts(closure, points.closureCounts) && all.closureCounts.closure === summary.counts.wrench_closure,
          `${JSON.stringify(closure)} vs ${JSON.stringify(points.closureCounts)}, summary ${summary.counts.wrench_closure}`);
    await page.click('section.cdpr-ws3d button[data-mode="limit"]');

    // unticking a group hides its points: none of its pixels is left
    const groups = await page.evaluate(() => document.querySelector("section.cdpr-ws3d").cdprView.pixelsPerGroup());
    const biggest = groups.indexOf(Math.max(...groups));
    await page.locator(`section.cdpr-ws3d .cdpr-ws3d-group[data-index="${biggest}"] input`).uncheck();
    const hidden = await page.evaluate(() => document.querySelector("section.cdpr-ws3d").cdprView.pixelsPerGroup());
    check("unticking a group hides its points", groups[biggest] > 0 && hidden[biggest] === 0, `${groups[biggest]} -> ${hidden[biggest]} pixels`);
    await page.locator(`section.cdpr-ws3d .cdpr-ws3d-group[data-index="${biggest}"] input`).check();

    // dragging rotates, the wheel zooms
    const frames0 = await page.evaluate(() => document.querySelector("section.cdpr-ws3d").cdprView.stats.frames);
    canvasBox = await page.locator("section.cdpr-ws3d canvas.cdpr-ws3d-canvas").boundingBox();
    const cx = canvasBox.x + canvasBox.width / 2, cy = canvasBox.y + canvasBox.height / 2;
    await page.mouse.move(cx, cy); await page.mouse.down();
    for (let i = 1; i <= 10; i++) await page.mouse.move(cx + 12 * i, cy + 3 * i);
    await page.mouse.up();
    const rotated = await canvasFacts(page, null);
    const frames1 = await page.evaluate(() => document.querySelector("section.cdpr-ws3d").cdprView.stats.frames);
    check("a drag rotates the view", rotated.sum !== before.sum && frames1 > frames0, `${frames1 - frames0} frames`);
    await page.mouse.wheel(0, -400);
    const zoomed = await canvasFacts(page, null);
    check("the wheel zooms", zoomed.sum !== rotated.sum);

    if (opts.measure > 0) {
      const m = await page.evaluate((frames) => {
        const v = document.querySelector("section.cdpr-ws3d").cdprView;
        const times = [];
        for (let i = 0; i < frames; i++) { v.rotate(0.03, 0.004); times.push(v.stats.lastMs); }
        times.sort((a, b) => a - b);
        const nav = performance.getEntriesByType("navigation")[0];
        return { readyMs: v.stats.readyMs, loadMs: nav.loadEventEnd, domMs: nav.domContentLoadedEventEnd,
                 median: times[Math.floor(times.length / 2)], max: times[times.length - 1],
                 mean: times.reduce((a, b) => a + b, 0) / times.length };
      }, opts.measure);
      console.log(`     measure: ${n} points, ${(text.length / 1e6).toFixed(2)} MB; page load ${m.loadMs.toFixed(0)} ms ` +
                  `(DOM ${m.domMs.toFixed(0)} ms), view ready in ${m.readyMs.toFixed(0)} ms; rotate frame over ${opts.measure}: ` +
                  `median ${m.median.toFixed(1)} ms, mean ${m.mean.toFixed(1)} ms, max ${m.max.toFixed(1)} ms`);
    }
    mkdirSync(opts.screenshots, { recursive: true });
    const shot = path.join(opts.screenshots, `${shotName(opts.file)}-workspace.png`);
    await page.locator("section.cdpr-ws3d").first().screenshot({ path: shot });
    console.log(`     screenshot ${shot}`);
  } catch (e) {
    check("page opens and runs", false, e.message.split("\n")[0]);
  } finally {
    check("no console error or page error", consoleErrors.length === 0, consoleErrors.slice(0, 3).join(" | "));
    check("no request other than file:, data:, blob:", blocked.length === 0, blocked.slice(0, 3).join(", "));
    await browser.close();
  }
  console.log(failures ? `FAIL ${failures} check(s) failed` : "PASS all checks");
  process.exit(failures ? 1 : 0);
}

main().catch((e) => {
  console.error("workspace_test: " + (e.stack || e));
  process.exit(1);
});
