// cdprsim workspace report: the interactive 3-D view and z-slices of a workspace grid
// (docs/report-format.md, "The workspace report"). Each <section class="cdpr-ws3d"> holds its
// data in a <script type="application/json" class="cdpr-ws3d-data"> block (format
// cdprsim-workspace-view/1); this script draws every such section.
//
// Why not three.js: the view is a cloud of equal squares on a regular grid plus a few lines. A
// software z-buffer on a 2-D canvas draws 41^3 points in a few tens of milliseconds, needs no
// WebGL (headless test browsers run without a GPU), picks a point exactly from the same buffer
// and is about 24 KB with its styles, where three.js's minified build would add several hundred
// KB to every report.
(function () {
  "use strict";

  const FORMAT = "cdprsim-workspace-view/1";
  // Class colours: green feasible and orange outside a drive's limits, as the SVG z-slices had
  // them; two greys for the points the ropes do not hold.
  const CLASS_COLOURS = { feasible: "#2a9d3a", kinematic: "#c9ccd3", static: "#7f8aa3", actuator: "#f4a261" };
  // Binding-limit colours, most frequent limit first (colour-blind friendly set without green,
  // which stays the feasible points'); further limits get hues at the golden angle.
  const LIMIT_PALETTE = ["#0072b2", "#d55e00", "#cc79a7", "#e69f00", "#56b4e9", "#8c564b",
                         "#f0e442", "#555555", "#b2182b", "#5e3c99"];
  const CLOSURE_COLOURS = ["#0072b2", "#d5d8de"];
  // What each binding limit means (the legend's hover text; the names of docs/workspace.md
  // sec. 1.1 and 1.2, the binding text up to its ':').
  const LIMIT_MEANING = {
    above_anchors: "a point mass not below the lowest anchor", outside_box: "a cable's attachment point outside the frame",
    zero_length: "a cable of zero length", singular: "cond(M) above the bound", t_min: "a rope slack at rest (below t_min)",
    t_max: "a rope over its rated load at rest (above t_max)", supply_voltage: "outside the motor's torque-speed envelope at the supply",
    amplifier_current: "the amplifier's current band", peak_current: "the motor's peak current", motor_speed: "the motor's maximum speed",
    gear_input_speed: "the gearbox's maximum input speed", gear_torque: "the gearbox's peak torque",
    gear_rated_torque: "holding: the gearbox's rated torque", continuous_current: "holding: the motor's continuous current",
    cable_tension: "the motion needs a cable tension outside [t_min, t_max]" };
  const BOX_COLOURS = { wrench_feasible: "#0b3d91", actuator: "#b2182b" };
  const BACKGROUND = [251, 251, 253];
  // A point is drawn as a square this fraction of its cell wide, so that the grid stays readable
  // and points behind show through the gaps.
  const SPLAT = 0.62;

  const views = [];

  const el = window.cdprDom.el;   // web/src/dom.js

  class ViewError extends Error {}
  function need(cond, what) { if (!cond) throw new ViewError(what); }

  // Every field the drawing relies on, checked once: a malformed block gives one message.
  function validate(w) {
    need(w && typeof w === "object", "the data block is not a JSON object");
    need(w.format === FORMAT, `format is ${JSON.stringify(w.format)}, expected "${FORMAT}"`);
    const M = w.resolution;
    need(Number.isInteger(M) && M >= 2, "resolution is not an integer >= 2");
    const n = M * M * M;
    for (const a of ["x", "y", "z"]) {
      need(Array.isArray(w.axes?.[a]) && w.axes[a].length === M && w.axes[a].every(Number.isFinite),
           `axes.${a} does not hold ${M} numbers`);
    }
    need(Array.isArray(w.frame_box?.min) && Array.isArray(w.frame_box?.max), "frame_box (min, max) is missing");
    need(Array.isArray(w.classes) && w.classes.length >= 2, "classes is missing");
    need(Array.isArray(w.class) && w.class.length === n, `class does not hold ${n} codes`);
    need(w.class.every((c) => Number.isInteger(c) && c >= 0 && c < w.classes.length), "a class code is out of range");
    need(Array.isArray(w.bindings) && Array.isArray(w.binding) && w.binding.length === n, `binding does not hold ${n} indices`);
    need(w.binding.every((b) => Number.isInteger(b) && b >= 0 && b < w.bindings.length), "a binding index is out of range");
    need(Array.isArray(w.closure) && w.closure.length === n, `closure does not hold ${n} flags`);
    need(w.ratio == null || (Array.isArray(w.ratio) && w.ratio.length === n), `ratio does not hold ${n} values`);
    need(Array.isArray(w.anchors), "anchors is missing");
    const d = w.decimation;
    need(d == null || (Number.isInteger(d.step) && d.step >= 2 && Number.isInteger(d.grid_resolution) &&
                       Math.ceil(d.grid_resolution / d.step) === M), "decimation (step, grid_resolution) does not match resolution");
  }

  const hex = (c) => [1, 3, 5].map((i) => parseInt(c.slice(i, i + 2), 16));
  function goldenHue(i) {
    // HSL (h, 0.55, 0.5) to RGB
    const h = ((i * 137.508) % 360) / 60, s = 0.55, l = 0.5;
    const c = (1 - Math.abs(2 * l - 1)) * s, x = c * (1 - Math.abs((h % 2) - 1)), m = l - c / 2;
    const [r, g, b] = [[c, x, 0], [x, c, 0], [0, c, x], [0, x, c], [x, 0, c], [c, 0, x]][Math.floor(h) % 6];
    return "#" + [r, g, b].map((v) => Math.round(255 * (v + m)).toString(16).padStart(2, "0")).join("");
  }

  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const norm = (a) => { const l = Math.hypot(a[0], a[1], a[2]) || 1; return [a[0] / l, a[1] / l, a[2] / l]; };

  // The groups a point falls in, per colouring mode. "class": its class (feasible, or the first
  // criterion it fails). "limit": feasible, or the limit that binds it (the binding text up to
  // its '@': the key summary.json counts under `binding` and `actuator_binding.limits`).
  function groupsOf(w) {
    const n = w.class.length;
    const cls = Uint8Array.from(w.class);
    const classGroups = w.classes.map((c) => ({ name: c.name, label: c.label, colour: CLASS_COLOURS[c.name] || "#999", count: 0, visible: true }));
    for (let k = 0; k < n; k++) classGroups[cls[k]].count++;
    const keyOf = w.bindings.map((b) => b.split("@")[0]);
    const limitIndex = new Map();
    const counts = new Map();
    for (let k = 0; k < n; k++) if (cls[k] !== 0) { const key = keyOf[w.binding[k]]; counts.set(key, (counts.get(key) || 0) + 1); }
    const keys = [...counts.keys()].sort((a, b) => counts.get(b) - counts.get(a) || (a < b ? -1 : 1));
    const limitGroups = [{ name: "feasible", label: classGroups[0].label, colour: CLASS_COLOURS.feasible, count: classGroups[0].count, visible: true }];
    keys.forEach((key, i) => {
      limitIndex.set(key, i + 1);
      limitGroups.push({ name: key, label: key, colour: i < LIMIT_PALETTE.length ? LIMIT_PALETTE[i] : goldenHue(i), count: counts.get(key), visible: true,
                         meaning: LIMIT_MEANING[key.split(":")[0]] });
    });
    const limit = new Uint16Array(n);
    for (let k = 0; k < n; k++) limit[k] = cls[k] === 0 ? 0 : limitIndex.get(keyOf[w.binding[k]]);
    // "closure": wrench closure or not (issue 11's criterion: a property of the cable directions,
    // whatever the tension bounds)
    const closure = Uint8Array.from(w.closure, (c) => (c ? 0 : 1));
    const closureGroups = [
      { name: "closure", label: "wrench closure: any wrench held with enough pretension", colour: CLOSURE_COLOURS[0], count: 0, visible: true },
      { name: "no_closure", label: "no wrench closure", colour: CLOSURE_COLOURS[1], count: 0, visible: true }];
    for (let k = 0; k < n; k++) closureGroups[closure[k]].count++;
    return { class: withTones({ groups: classGroups, of: cls }), limit: withTones({ groups: limitGroups, of: limit }),
             closure: withTones({ groups: closureGroups, of: closure }) };
  }

  // Depth shading: SHADES levels from the nearest corner of the frame box (the colour itself) to
  // the farthest (0.55 of it), inner and edge (0.72 darker) tone per group, packed once.
  const SHADES = 32;
  const pack = (r, g, b) => ((255 << 24) | (b << 16) | (g << 8) | r) >>> 0;   // little-endian RGBA
  function withTones(m) {
    m.tones = new Uint32Array(2 * SHADES * m.groups.length);
    m.visible = new Uint8Array(m.groups.length);
    m.groups.forEach((g, i) => {
      const c = hex(g.colour);
      for (let l = 0; l < SHADES; l++) {
        const f = 1 - 0.45 * l / (SHADES - 1);
        m.tones[2 * (i * SHADES + l)] = pack(...c.map((v) => Math.round(v * f)));
        m.tones[2 * (i * SHADES + l) + 1] = pack(...c.map((v) => Math.round(v * f * 0.72)));
      }
    });
    return m;
  }

  function view(section) {
    const block = section.querySelector("script.cdpr-ws3d-data");
    need(block, "no data block in the section");
    let w;
    try { w = JSON.parse(block.textContent); } catch (e) { throw new ViewError("the data block is not JSON: " + e.message); }
    validate(w);
    const t0 = performance.now();
    const M = w.resolution, n = M * M * M;
    const pos = new Float32Array(3 * n);
    for (let k = 0; k < n; k++) {
      pos[3 * k] = w.axes.x[k % M]; pos[3 * k + 1] = w.axes.y[Math.floor(k / M) % M]; pos[3 * k + 2] = w.axes.z[Math.floor(k / (M * M))];
    }
    const lo = w.frame_box.min, hi = w.frame_box.max;
    const cell = Math.min((hi[0] - lo[0]) / M, (hi[1] - lo[1]) / M, (hi[2] - lo[2]) / M);
    const gridM = w.decimation ? w.decimation.grid_resolution : M;
    const modes = groupsOf(w);
    let mode = "class";
    const boxes = [["wrench_feasible", w.inscribed_box], ["actuator", w.inscribed_box_actuator]]
      .filter(([, b]) => b && Array.isArray(b.min_m) && Array.isArray(b.max_m))
      .map(([name, b]) => ({ name, box: b, visible: true }));

    // --- DOM: toolbar, canvas, legend, readout
    const MODE_NAMES = { class: "colour by class", limit: "colour by binding limit", closure: "colour by wrench closure" };
    const modeButtons = Object.keys(MODE_NAMES).map((m) => el("button", { type: "button", class: "cdpr-ws3d-mode", "data-mode": m, "aria-pressed": m === mode ? "true" : "false", onclick: () => setMode(m) },
      MODE_NAMES[m]));
    const canvas = el("canvas", { class: "cdpr-ws3d-canvas", "aria-label": "3-D view of the workspace grid; drag to rotate, wheel to zoom, click a point to name it" });
    const readout = el("div", { class: "cdpr-ws3d-readout" }, "Hover or click a point.");
    const legend = el("ul", { class: "cdpr-ws3d-legend" });
    const boxLegend = el("ul", { class: "cdpr-ws3d-boxes" });
    const root = el("div", { class: "cdpr-ws3d-view" },
      el("div", { class: "cdpr-ws3d-toolbar" }, modeButtons, el("button", { type: "button", class: "cdpr-ws3d-reset", onclick: () => { Object.assign(cam, home); draw(); } }, "reset view")),
      el("div", { class: "cdpr-ws3d-main" }, el("div", { class: "cdpr-ws3d-stage" }, canvas, readout), el("div", { class: "cdpr-ws3d-side" }, legend, boxLegend)),
      el("p", { class: "cdpr-ws3d-hint" }, "Drag to rotate, wheel to zoom, double-click to reset; click a point to name it; " +
        "untick a group to hide its points. Each point stands for its grid cell (drawn smaller, so that points behind show through). " +
        "Boxes: the cells of the largest inscribed axis-aligned box of summary.json. Black dots: the anchors." +
        (w.decimation ? ` Shown: one grid point in ${w.decimation.step} along each axis, ${n} of the ` +
          `${w.decimation.grid_points} points of the ${w.decimation.grid_resolution}^3 grid (the view turns smoothly up to about 150 000); ` +
          "the counts are those of the points shown, points.csv and summary.json hold every point." : "")));
    if (w.decimation) section.dataset.decimation = String(w.decimation.step);
    // the z-slices: one map per grid layer, top first, x to the right and y up, in the colours
    // of the view's mode; hover or click a cell to name its point
    const cellPx = Math.max(4, Math.min(14, Math.floor(220 / M)));
    const sliceCanvases = [];
    const slices = el("div", { class: "cdpr-ws3d-slices" });
    for (let iz = M - 1; iz >= 0; iz--) {
      const c = el("canvas", { class: "cdpr-ws3d-slice", "data-z": String(iz), width: M * cellPx, height: M * cellPx,
                               "aria-label": `grid layer z = ${w.axes.z[iz].toFixed(3)} m` });
      const at = (e) => {
        const r = c.getBoundingClientRect();
        const ix = Math.floor((e.clientX - r.left) / r.width * M), iy = M - 1 - Math.floor((e.clientY - r.top) / r.height * M);
        return ix >= 0 && ix < M && iy >= 0 && iy < M ? (iz * M + iy) * M + ix : -1;
      };
      c.addEventListener("pointermove", (e) => show(at(e), false));
      c.addEventListener("pointerleave", () => show(-1, false));
      c.addEventListener("click", (e) => select(at(e)));
      sliceCanvases.push({ c, iz });
      slices.append(el("figure", { class: "cdpr-ws3d-figure" }, c, el("figcaption", {}, `z = ${w.axes.z[iz].toFixed(3)} m`)));
    }
    root.append(el("h3", {}, "z-slices"), el("p", { class: "cdpr-ws3d-hint" },
      "One map per layer of the grid, from the top; x to the right, y up; the colours and hidden groups of the 3-D view. " +
      "Hover or click a cell to name its point."), slices);
    section.append(root);

    function fillLegend() {
      legend.replaceChildren(el("li", { class: "cdpr-ws3d-legend-title" }, { class: "class (first failed criterion)", limit: "binding limit", closure: "wrench closure" }[mode]),
        ...modes[mode].groups.map((g, i) => {
          const box = el("input", { type: "checkbox" });
          box.checked = g.visible;
          box.addEventListener("change", () => { g.visible = box.checked; refresh(); });
          const attrs = { class: "cdpr-ws3d-group", "data-group": g.name, "data-count": String(g.count), "data-colour": g.colour, "data-index": String(i) };
          if (g.meaning) attrs.title = g.meaning;
          return el("li", attrs,
            el("label", {}, box, el("span", { class: "cdpr-ws3d-swatch", style: `background:${g.colour}` }), el("span", { class: "cdpr-ws3d-name" }, g.label), " ", el("span", { class: "cdpr-ws3d-count" }, String(g.count))));
        }));
    }
    boxLegend.append(...boxes.map((b) => {
      const box = el("input", { type: "checkbox" });
      box.checked = true;
      box.addEventListener("change", () => { b.visible = box.checked; draw(); });
      const f = (v) => v.map((x) => x.toFixed(3)).join(", ");
      return el("li", { class: "cdpr-ws3d-box", "data-box": b.name },
        el("label", {}, box, el("span", { class: "cdpr-ws3d-line", style: `border-color:${BOX_COLOURS[b.name]}` }),
          `largest inscribed box (${b.name === "actuator" ? "actuator" : "wrench-feasible"}): ${b.box.points.join(" × ")} points, ${b.box.volume_m3.toFixed(3)} m³; corner points (${f(b.box.min_m)}) to (${f(b.box.max_m)}) m`));
    }));
    if (!boxes.length) boxLegend.append(el("li", { class: "cdpr-ws3d-box-none" }, "No inscribed box: no feasible point."));
    if (Array.isArray(w.orientation_rpy_rad)) {
      boxLegend.append(el("li", { class: "cdpr-ws3d-orientation" }, "Carrier orientation at every point: roll, pitch, yaw = (" +
        w.orientation_rpy_rad.map((x) => x.toFixed(4)).join(", ") + ") rad."));
    }
    fillLegend();

    // --- camera: orbit about the frame box centre (z up), perspective with a ~36 degree field
    const centre = [0, 1, 2].map((i) => (lo[i] + hi[i]) / 2);
    const diag = Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
    const home = { yaw: -2.05, pitch: 0.5, dist: 1.45 * diag };
    const cam = { ...home };
    function basis() {
      const ce = Math.cos(cam.pitch);
      const eye = [centre[0] + cam.dist * ce * Math.cos(cam.yaw), centre[1] + cam.dist * ce * Math.sin(cam.yaw), centre[2] + cam.dist * Math.sin(cam.pitch)];
      const f = norm(sub(centre, eye)), r = norm(cross(f, [0, 0, 1])), up = cross(r, f);
      return { eye, f, r, up };
    }

    // --- frame buffers, reused while the canvas keeps its size: a frame allocates nothing per
    // pixel or per point
    let W = 0, H = 0, dpr = 1, image = null, rgba = null, depth = null, ids = null, proj = null;
    function fit() {
      const r = canvas.getBoundingClientRect();
      dpr = window.devicePixelRatio || 1;
      const w2 = Math.max(200, Math.round(r.width * dpr)), h2 = Math.max(150, Math.round(r.height * dpr));
      if (w2 !== W || h2 !== H || !image) {
        W = w2; H = h2; canvas.width = W; canvas.height = H;
        const ctx = canvas.getContext("2d");
        image = ctx.createImageData(W, H);
        rgba = new Uint32Array(image.data.buffer);
        depth = new Float32Array(W * H);
        ids = new Int32Array(W * H);
      }
    }
    const bg = pack(...BACKGROUND);
    let selected = -1;
    const stats = { frames: 0, lastMs: 0, totalMs: 0, readyMs: 0 };

    function draw() {
      const start = performance.now();
      fit();
      const B = basis();
      const focal = 0.5 * Math.min(W, H) / Math.tan(0.31);
      proj = { B, focal };
      rgba.fill(bg); depth.fill(Infinity); ids.fill(-1);
      // depth range of the frame box, for the depth shading (far points darker)
      let zNear = Infinity, zFar = -Infinity;
      for (let c = 0; c < 8; c++) {
        const z = dot(sub([c & 1 ? hi[0] : lo[0], c & 2 ? hi[1] : lo[1], c & 4 ? hi[2] : lo[2]], B.eye), B.f);
        zNear = Math.min(zNear, z); zFar = Math.max(zFar, z);
      }
      zNear = Math.max(zNear, 1e-3);
      const m = modes[mode], of = m.of, show = m.visible, tone = m.tones;
      for (let g = 0; g < m.groups.length; g++) show[g] = m.groups[g].visible ? 1 : 0;
      const D = depth, I = ids, C = rgba;   // locals: the inner loop runs ~10^6 times a frame
      const [ex, ey, ez] = B.eye, [fx, fy, fz] = B.f, [rx, ry, rz] = B.r, [ux, uy, uz] = B.up;
      const halfCell = 0.5 * SPLAT * focal * cell;
      for (let k = 0; k < n; k++) {
        const g = of[k];
        if (!show[g]) continue;
        const qx = pos[3 * k] - ex, qy = pos[3 * k + 1] - ey, qz = pos[3 * k + 2] - ez;
        const z = qx * fx + qy * fy + qz * fz;
        if (z < 1e-3) continue;
        const sx = W / 2 + focal * (qx * rx + qy * ry + qz * rz) / z, sy = H / 2 - focal * (qx * ux + qy * uy + qz * uz) / z;
        const half = Math.max(1, halfCell / z);
        const x0 = Math.max(0, Math.round(sx - half)), x1 = Math.min(W - 1, Math.round(sx + half) - 1);
        const y0 = Math.max(0, Math.round(sy - half)), y1 = Math.min(H - 1, Math.round(sy + half) - 1);
        if (x0 > x1 || y0 > y1) continue;
        const level = Math.round((SHADES - 1) * Math.min(1, Math.max(0, (z - zNear) / (zFar - zNear || 1))));
        const inner = tone[2 * (g * SHADES + level)], edge = tone[2 * (g * SHADES + level) + 1];
        for (let y = y0; y <= y1; y++) {
          let i = y * W + x0;
          const rim = y === y0 || y === y1;
          for (let x = x0; x <= x1; x++, i++) {
            if (z < D[i]) { D[i] = z; I[i] = k; C[i] = rim || x === x0 || x === x1 ? edge : inner; }
          }
        }
      }
      const ctx = canvas.getContext("2d");
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.putImageData(image, 0, 0);
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      overlay(ctx);
      const ms = performance.now() - start;
      stats.frames++; stats.lastMs = ms; stats.totalMs += ms;
    }

    // CSS-pixel projection of a world point (null behind the eye)
    function project(p) {
      const { B, focal } = proj;
      const q = sub(p, B.eye), z = dot(q, B.f);
      if (z < 1e-3) return null;
      return [(W / 2 + focal * dot(q, B.r) / z) / dpr, (H / 2 - focal * dot(q, B.up) / z) / dpr, z];
    }
    function line(ctx, a, b) {
      const p = project(a), q = project(b);
      if (!p || !q) return;
      ctx.beginPath(); ctx.moveTo(p[0], p[1]); ctx.lineTo(q[0], q[1]); ctx.stroke();
    }
    function wireBox(ctx, a, b) {
      const C = (i) => [i & 1 ? b[0] : a[0], i & 2 ? b[1] : a[1], i & 4 ? b[2] : a[2]];
      for (const [i, j] of [[0, 1], [1, 3], [3, 2], [2, 0], [4, 5], [5, 7], [7, 6], [6, 4], [0, 4], [1, 5], [2, 6], [3, 7]]) line(ctx, C(i), C(j));
    }
    function overlay(ctx) {
      ctx.lineCap = "round";
      // the frame box: its top face (the anchor plane of the seed's models) darker
      const C = (i) => [i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]];
      for (const [i, j] of [[0, 1], [1, 3], [3, 2], [2, 0], [4, 5], [5, 7], [7, 6], [6, 4], [0, 4], [1, 5], [2, 6], [3, 7]]) {
        const top = i >= 4 && j >= 4;
        ctx.strokeStyle = top ? "#5a6270" : "#a9afba"; ctx.lineWidth = top ? 1.6 : 1;
        line(ctx, C(i), C(j));
      }
      // the world axes at the origin (corner k of the seed's frame)
      const L = 0.12 * diag;
      [["x", [L, 0, 0], "#c0392b"], ["y", [0, L, 0], "#27ae60"], ["z", [0, 0, L], "#2980b9"]].forEach(([name, e, c]) => {
        const o = [0, 0, 0], t = e;
        ctx.strokeStyle = c; ctx.lineWidth = 2; line(ctx, o, t);
        const p = project(t);
        if (p) { ctx.fillStyle = c; ctx.font = "bold 12px sans-serif"; ctx.fillText(name, p[0] + 3, p[1] - 3); }
      });
      // the inscribed boxes around their cells: corner points +- half a cell
      for (const b of boxes) {
        if (!b.visible) continue;
        const h = [0, 1, 2].map((i) => 0.5 * (hi[i] - lo[i]) / gridM);   // the grid's own cells
        ctx.strokeStyle = BOX_COLOURS[b.name]; ctx.lineWidth = 2.2; ctx.setLineDash(b.name === "actuator" ? [6, 4] : []);
        wireBox(ctx, b.box.min_m.map((x, i) => x - h[i]), b.box.max_m.map((x, i) => x + h[i]));
        ctx.setLineDash([]);
      }
      for (const a of w.anchors) {
        const p = project(a.p);
        if (!p) continue;
        ctx.fillStyle = "#222"; ctx.beginPath(); ctx.arc(p[0], p[1], 4, 0, 2 * Math.PI); ctx.fill();
        ctx.font = "bold 12px sans-serif"; ctx.fillText(a.name, p[0] + 6, p[1] - 6);
      }
      if (selected >= 0) {
        const p = project(point(selected));
        if (p) { ctx.strokeStyle = "#000"; ctx.lineWidth = 2; ctx.beginPath(); ctx.arc(p[0], p[1], 9, 0, 2 * Math.PI); ctx.stroke(); }
      }
    }

    const point = (k) => [pos[3 * k], pos[3 * k + 1], pos[3 * k + 2]];
    // The point under a CSS-pixel position: the drawn one at that pixel, else the nearest drawn
    // within 4 px (the gaps between the squares).
    function pick(cx, cy) {
      const px = Math.round(cx * dpr), py = Math.round(cy * dpr);
      let best = -1, bestD = Infinity;
      const r = Math.round(4 * dpr);
      for (let y = Math.max(0, py - r); y <= Math.min(H - 1, py + r); y++) {
        for (let x = Math.max(0, px - r); x <= Math.min(W - 1, px + r); x++) {
          const id = ids[y * W + x];
          if (id < 0) continue;
          const d2 = (x - px) ** 2 + (y - py) ** 2;
          if (d2 < bestD) { bestD = d2; best = id; }
        }
      }
      return best;
    }
    function describe(k) {
      const p = point(k), c = w.classes[modes.class.of[k]];
      const text = w.bindings[w.binding[k]];
      const ratio = w.ratio ? w.ratio[k] : null;
      const r = ratio == null ? "" : ` (${ratio} of the limit)`;
      const why = c.name === "feasible" ? (ratio == null ? "" : `; tightest limit ${text}${r}`) : `; binding limit ${text}${c.name === "actuator" ? r : ""}`;
      return `(${p.map((x) => x.toFixed(4)).join(", ")}) m: ${c.label}${why}; ${w.closure[k] ? "wrench closure" : "no wrench closure"}`;
    }
    function show(k, pinned) {
      readout.textContent = k < 0 ? (selected >= 0 ? "selected " + describe(selected) : "Hover or click a point.") : (pinned ? "selected " : "") + describe(k);
      readout.dataset.point = String(k);
    }

    function drawSlices() {
      const m = modes[mode], of = m.of;
      for (const { c, iz } of sliceCanvases) {
        const ctx = c.getContext("2d");
        ctx.fillStyle = "#ffffff"; ctx.fillRect(0, 0, c.width, c.height);
        for (let iy = 0; iy < M; iy++) {
          for (let ix = 0; ix < M; ix++) {
            const k = (iz * M + iy) * M + ix, g = m.groups[of[k]];
            ctx.fillStyle = g.visible ? g.colour : "#f1f2f5";
            ctx.fillRect(ix * cellPx, (M - 1 - iy) * cellPx, cellPx - 1, cellPx - 1);
          }
        }
        if (selected >= 0 && Math.floor(selected / (M * M)) === iz) {
          const ix = selected % M, iy = Math.floor(selected / M) % M;
          ctx.strokeStyle = "#000"; ctx.lineWidth = 2;
          ctx.strokeRect(ix * cellPx + 1, (M - 1 - iy) * cellPx + 1, cellPx - 3, cellPx - 3);
        }
      }
    }
    function refresh() { draw(); drawSlices(); }
    function select(k) {
      selected = k;
      section.dataset.selected = String(k);
      refresh();
      show(k, true);
    }

    function setMode(m) {
      mode = m;
      for (const b of modeButtons) b.setAttribute("aria-pressed", b.dataset.mode === m ? "true" : "false");
      section.dataset.mode = m;
      fillLegend();
      refresh();
    }

    // --- interaction: drag rotates, a click (no drag) selects, the wheel zooms
    let drag = null;
    canvas.addEventListener("pointerdown", (e) => {
      drag = { x: e.clientX, y: e.clientY, yaw: cam.yaw, pitch: cam.pitch, moved: false };
      canvas.setPointerCapture(e.pointerId);
    });
    canvas.addEventListener("pointermove", (e) => {
      const r = canvas.getBoundingClientRect();
      if (!drag) { show(pick(e.clientX - r.left, e.clientY - r.top), false); return; }
      if (Math.hypot(e.clientX - drag.x, e.clientY - drag.y) > 3) drag.moved = true;
      if (!drag.moved) return;
      cam.yaw = drag.yaw - (e.clientX - drag.x) * 0.008;
      cam.pitch = Math.max(-1.45, Math.min(1.45, drag.pitch + (e.clientY - drag.y) * 0.008));
      draw();
    });
    canvas.addEventListener("pointerup", (e) => {
      if (drag && !drag.moved) {
        const r = canvas.getBoundingClientRect();
        select(pick(e.clientX - r.left, e.clientY - r.top));
      }
      drag = null;
    });
    canvas.addEventListener("pointerleave", () => { if (!drag) show(-1, false); });
    canvas.addEventListener("wheel", (e) => {
      e.preventDefault();
      cam.dist = Math.max(0.5 * diag, Math.min(8 * diag, cam.dist * Math.exp(e.deltaY * 0.001)));
      draw();
    }, { passive: false });
    canvas.addEventListener("dblclick", () => { Object.assign(cam, home); draw(); });
    new ResizeObserver(() => draw()).observe(canvas);

    refresh();
    stats.readyMs = performance.now() - t0;
    section.dataset.mode = mode;
    section.dataset.points = String(n);
    // Hooks for the browser test (tests/report/workspace_test.mjs): where point k is drawn, and
    // with which colour.
    const api = {
      stats,
      screenOf(k) {
        const p = project(point(k));
        if (!p) return null;
        const i = Math.round(p[1] * dpr) * W + Math.round(p[0] * dpr);
        return { x: p[0], y: p[1], drawn: i >= 0 && i < W * H && ids[i] === k };
      },
      colourOf(k) { const m2 = modes[mode]; return m2.groups[m2.of[k]].colour; },
      // where the cell of point k is in its z-slice: the slice canvas's layer and the cell's
      // centre in CSS pixels of that canvas
      sliceOf(k) {
        const ix = k % M, iy = Math.floor(k / M) % M, iz = Math.floor(k / (M * M));
        const c = sliceCanvases.find((x) => x.iz === iz).c, r = c.getBoundingClientRect();
        return { z: iz, x: (ix + 0.5) * r.width / M, y: (M - 1 - iy + 0.5) * r.height / M };
      },
      // pixels showing each group of the current mode (its legend order)
      pixelsPerGroup() {
        const m2 = modes[mode], out = new Array(m2.groups.length).fill(0);
        for (let i = 0; i < ids.length; i++) if (ids[i] >= 0) out[m2.of[ids[i]]]++;
        return out;
      },
      rotate(dyaw, dpitch) { cam.yaw += dyaw; cam.pitch = Math.max(-1.45, Math.min(1.45, cam.pitch + dpitch)); draw(); },
    };
    section.cdprView = api;
    return api;
  }

  function main() {
    const sections = [...document.querySelectorAll("section.cdpr-ws3d")];
    const errors = [];
    for (const s of sections) {
      try {
        views.push(view(s));
      } catch (e) {
        const message = e instanceof ViewError ? e.message : "the view failed: " + (e && e.message);
        errors.push(message);
        s.append(el("div", { class: "cdpr-error" }, "The 3-D view cannot be drawn: " + message));
      }
    }
    window.cdprWorkspace = errors.length ? { ready: false, error: errors.join("; "), views: views.length }
                                         : { ready: true, views: views.length };
  }
  main();
})();
