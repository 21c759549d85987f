// cdprsim HTML report: draws the DATA block of docs/report-format.md (format cdprsim-report/1).
// Inlined after uPlot's IIFE build (global `uPlot`); no other library, no network, no build step.
(function () {
  "use strict";

  const FORMAT = "cdprsim-report/1";
  const KINDS = ["simulate", "compare", "cwu", "robot", "sweep"];
  // Curve colours, one per axis / motor / configuration (colour-blind friendly set).
  const PALETTE = ["#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00", "#56b4e9", "#8c564b", "#555555"];
  // Shading of event intervals on the time axes (docs/scenario-format.md sec. 7).
  const EVENT_COLOURS = {
    slack_rope: "rgba(220, 30, 30, 0.16)",
    voltage_saturation: "rgba(230, 140, 0, 0.20)",
    current_saturation: "rgba(150, 60, 200, 0.18)",
    left_workspace: "rgba(120, 80, 30, 0.20)",
    singular_jacobian: "rgba(80, 80, 80, 0.20)",
    blow_up: "rgba(0, 0, 0, 0.25)",
    torque_limit: "rgba(200, 0, 90, 0.18)",    // drive limits (summary.limits)
    current_limit: "rgba(90, 0, 200, 0.14)",
    speed_limit: "rgba(0, 120, 200, 0.16)",
    tension_limit: "rgba(160, 100, 0, 0.20)",  // a rope over its rated load
    out_of_range: "rgba(0, 110, 110, 0.22)",   // cwu: the winch ran empty or full
  };
  // CWU phase kinds (summary.phases[].kind): colour for the label, a lighter fill for the bands.
  const PHASE_COLOURS = {
    con: "#2166ac", smvar: "#e08214", layer: "#5e3c99", riser: "#c51b7d",
    spiral: "#1b7837", constant: "#666666", jump: "#b2182b",
  };
  // Tension colour ramp (viridis anchor colours, the pale yellow end darkened for a white page), low -> high.
  const RAMP = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [200, 224, 32]];
  const SLACK_COLOUR = "#e41a1c";

  const app = document.getElementById("cdpr-app");
  const charts = [];     // live uPlot instances (compare rebuilds the per-run part)
  const anims = [];      // live animated views

  // ------------------------------------------------------------------------------------------
  // Small DOM and number helpers

  const el = window.cdprDom.el;   // web/src/dom.js

  // Four significant digits; exponent form for very small or large magnitudes.
  function fmt(v, digits = 4) {
    if (v == null || typeof v !== "number") return v == null ? "–" : String(v);
    if (!Number.isFinite(v)) return String(v);
    if (v === 0) return "0";
    const a = Math.abs(v);
    if (a < 1e-3 || a >= 1e6) {
      const [m, e] = v.toExponential(digits - 1).split("e");
      return `${m}×10${[...String(Number(e))].map((c) => SUP[c]).join("")}`;
    }
    return String(Number(v.toPrecision(digits)));
  }
  const SUP = { "-": "⁻", 0: "⁰", 1: "¹", 2: "²", 3: "³", 4: "⁴", 5: "⁵", 6: "⁶", 7: "⁷", 8: "⁸", 9: "⁹" };

  // Axis tick labels: as many decimals as the tick spacing needs (153.0, 152.8, ... not 153).
  function ticks(vals) {
    const step = vals.length > 1 ? Math.abs(vals[1] - vals[0]) : Math.abs(vals[0]) || 1;
    const big = Math.max(...vals.map(Math.abs));
    if (big !== 0 && (big < 1e-3 || big >= 1e6)) return vals.map((v) => fmt(v, 3));
    const dec = Math.max(0, Math.min(8, -Math.floor(Math.log10(step) + 1e-9)));
    return vals.map((v) => (v == null ? "" : v.toFixed(dec)));
  }

  function pct(v) {
    if (typeof v !== "number" || !Number.isFinite(v)) return "–";
    if (Math.abs(v) < 5e-5) return "0.00 %";
    return (v > 0 ? "+" : "") + v.toFixed(2) + " %";
  }

  class ReportError extends Error {}
  function need(cond, what) { if (!cond) throw new ReportError(what); }

  // ------------------------------------------------------------------------------------------
  // DATA access and validation: every place the drawing relies on is checked up front so that a
  // malformed file gives one clear message instead of a half-drawn page.

  function validate(data) {
    need(data && typeof data === "object", "DATA is not a JSON object");
    need(data.format === FORMAT, `DATA.format is ${JSON.stringify(data.format)}, expected "${FORMAT}"`);
    need(KINDS.includes(data.kind), `DATA.kind is ${JSON.stringify(data.kind)}, expected one of ${KINDS.join(", ")}`);
    if (data.kind === "sweep") {
      const w = data.sweep;
      need(w && Array.isArray(w.columns) && Array.isArray(w.rows), "DATA.sweep (columns, rows) is missing (sweep report)");
      need(Array.isArray(w.parameters) && Array.isArray(w.metrics) && Array.isArray(w.kept), "DATA.sweep: parameters, metrics or kept missing");
      w.rows.forEach((r, i) => need(Array.isArray(r) && r.length === w.columns.length, `DATA.sweep.rows[${i}] has ${r && r.length} cells, the table ${w.columns.length} columns`));
      for (const c of w.parameters.concat(w.metrics, ["run", "status"])) need(w.columns.includes(c), `DATA.sweep names column ${c}, not in the table`);
      return;
    }
    need(Array.isArray(data.runs) && data.runs.length > 0, "DATA.runs is missing or empty");
    if (data.kind !== "compare") need(data.runs.length === 1, `a ${data.kind} report holds one run, got ${data.runs.length}`);
    if (data.kind === "compare") {
      need(data.comparison && Array.isArray(data.comparison.rows), "DATA.comparison.rows is missing (compare report)");
    }
    data.runs.forEach((run, i) => {
      const where = `DATA.runs[${i}] (${run && run.name})`;
      need(run && typeof run === "object", `${where} is not an object`);
      need(Array.isArray(run.columns) && Array.isArray(run.data), `${where}: columns or data missing`);
      need(run.columns.length === run.data.length, `${where}: ${run.columns.length} columns but ${run.data.length} data arrays`);
      need(run.columns.includes("t[s]"), `${where}: no t[s] column`);
      const n = run.data[0].length;
      need(n >= 1, `${where}: no samples`);
      run.data.forEach((col, k) => {
        need(Array.isArray(col) && col.length === n, `${where}: column ${run.columns[k]} has ${col && col.length} values, t[s] has ${n}`);
      });
      need(run.summary && typeof run.summary === "object", `${where}: summary missing`);
      run.events = Array.isArray(run.events) ? run.events : [];
      run.text_columns = run.text_columns || {};
      if (data.kind !== "cwu") {
        const g = run.geometry;
        need(g && g.box && Array.isArray(g.anchors) && Array.isArray(g.segments), `${where}: geometry (box, anchors, segments) missing`);
        for (const c of g.carrier_columns || []) need(run.columns.includes(c), `${where}: geometry.carrier_columns names ${c}, not a column`);
        if (data.kind === "robot") {
          const b = g.body;
          need(b && Array.isArray(b.center_of_mass) && Array.isArray(b.orientation_columns), `${where}: geometry.body (center_of_mass, orientation_columns) missing (robot report)`);
          for (const c of b.orientation_columns.concat(b.camera_columns || [])) need(run.columns.includes(c), `${where}: geometry.body names ${c}, not a column`);
        }
      } else {
        need(run.winch && run.winch.parameters, `${where}: winch block missing (cwu report)`);
      }
    });
  }

  // Column lookup by exact CSV name; null when absent.
  function col(run, name) {
    if (!run._index) run._index = new Map(run.columns.map((c, k) => [c, k]));
    const k = run._index.get(name);
    return k == null ? null : run.data[k];
  }
  const scaled = (a, f) => (a ? a.map((v) => (v == null ? null : v * f)) : null);

  // Index of the last sample with t <= time (binary search; t is increasing).
  function sampleAt(t, time) {
    let lo = 0, hi = t.length - 1;
    if (time <= t[0]) return 0;
    if (time >= t[hi]) return hi;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (t[mid] <= time) lo = mid; else hi = mid;
    }
    return lo;
  }

  // Values of (tx, ty) at the times tBase, linear in between, null outside tx's range.
  function resample(tx, ty, tBase) {
    if (tx.length === tBase.length && tx.every((v, i) => v === tBase[i])) return ty;
    return tBase.map((time) => {
      if (time < tx[0] || time > tx[tx.length - 1]) return null;
      const i = sampleAt(tx, time);
      if (i >= tx.length - 1 || tx[i + 1] === tx[i]) return ty[i];
      const w = (time - tx[i]) / (tx[i + 1] - tx[i]);
      return ty[i] + w * (ty[i + 1] - ty[i]);
    });
  }

  // ------------------------------------------------------------------------------------------
  // Charts (uPlot). Each chart sits in .cdpr-plot[data-panel]; bands (events, CWU phases) are
  // painted under the curves in the drawClear hook; a DOM line marks the animation's time.

  function bandPainter(bands) {
    return (u) => {
      if (!bands.length) return;
      const ctx = u.ctx, b = u.bbox;
      ctx.save();
      for (const band of bands) {
        let x0 = u.valToPos(band.t0, "x", true), x1 = u.valToPos(band.t1, "x", true);
        x0 = Math.max(x0, b.left); x1 = Math.min(x1, b.left + b.width);
        if (x1 < b.left || x0 > b.left + b.width) continue;
        const w = Math.max(x1 - x0, 2 * devicePixelRatio);   // one-sample events stay visible
        if (band.strip) {
          // events over phase shading: a solid strip along the bottom, edges at full height
          const hS = 9 * devicePixelRatio;
          ctx.fillStyle = band.strip;
          ctx.fillRect(x0, b.top + b.height - hS, w, hS);
          ctx.strokeStyle = band.strip; ctx.lineWidth = devicePixelRatio;
          ctx.setLineDash([3 * devicePixelRatio, 3 * devicePixelRatio]);
          ctx.beginPath(); ctx.moveTo(x0, b.top); ctx.lineTo(x0, b.top + b.height);
          ctx.moveTo(x0 + w, b.top); ctx.lineTo(x0 + w, b.top + b.height); ctx.stroke();
          ctx.setLineDash([]);
          continue;
        }
        ctx.fillStyle = band.fill;
        ctx.fillRect(x0, b.top, w, b.height);
        if (band.label) {
          ctx.font = `${10 * devicePixelRatio}px sans-serif`;
          // a label only where it fits inside its band
          if (ctx.measureText(band.label).width + 5 * devicePixelRatio < x1 - x0) {
            ctx.fillStyle = band.text || "#333";
            ctx.fillText(band.label, x0 + 3 * devicePixelRatio, b.top + 11 * devicePixelRatio);
          }
        }
      }
      ctx.restore();
    };
  }

  // Horizontal levels (the tension bounds) over the curves: a dashed line with its label where
  // the level is on the scale, else the label at the edge it lies beyond.
  function levelPainter(levels) {
    return (u) => {
      if (!levels.length) return;
      const ctx = u.ctx, b = u.bbox, dpr = devicePixelRatio;
      const { min, max } = u.scales.y;
      ctx.save();
      ctx.font = `${10 * dpr}px sans-serif`;
      for (const lv of levels) {
        ctx.strokeStyle = ctx.fillStyle = lv.colour || "#b2182b";
        const text = lv.label;
        const tw = ctx.measureText(text + " ↑").width;
        if (lv.y >= min && lv.y <= max) {
          const y = u.valToPos(lv.y, "y", true);
          ctx.lineWidth = 1.4 * dpr;
          ctx.setLineDash([7 * dpr, 4 * dpr]);
          ctx.beginPath(); ctx.moveTo(b.left, y); ctx.lineTo(b.left + b.width, y); ctx.stroke();
          ctx.setLineDash([]);
          ctx.fillText(text, b.left + b.width - tw - 4 * dpr, y - 3 * dpr);
        } else {
          const above = lv.y > max;
          ctx.fillText(`${text} ${above ? "↑" : "↓"}`, b.left + b.width - tw - 4 * dpr,
                       above ? b.top + 12 * dpr : b.top + b.height - 4 * dpr);
        }
      }
      ctx.restore();
    };
  }

  // y range: uPlot's own padding, except that a flat curve (R' = 0 on a standard drum) gets a
  // small symmetric range around its value instead of uPlot's 0..100.
  function yRange(u, min, max) {
    if (min == null || max == null) return [0, 1];
    if (min === max) { const h = Math.abs(min) * 0.05 || 1; return [min - h, max + h]; }
    return uPlot.rangeNum(min, max, 0.1, true);
  }

  // spec: {panel, title, yLabel, t, series: [{label, values, colour, ref}], bands, syncKey}
  function makeChart(parent, spec) {
    const box = el("figure", { class: "cdpr-plot", "data-panel": spec.panel });
    box.append(el("figcaption", {}, spec.title));
    const holder = el("div", { class: "cdpr-plot-body" });
    box.append(holder);
    parent.append(box);
    const width = Math.max(300, Math.floor(holder.clientWidth || parent.clientWidth || 600));
    const series = [{ label: "t [s]", value: (u, v) => (v == null ? "–" : v.toFixed(3)) }];
    const values = [spec.t];
    for (const s of spec.series) {
      if (!s.values) continue;
      series.push({
        label: s.label,
        stroke: s.colour,
        width: s.ref ? 1.25 : 1.6,
        dash: s.ref ? [6, 4] : undefined,
        show: s.show !== false,
        points: { show: false },
        value: (u, v) => (v == null ? "–" : fmt(v)),
      });
      values.push(s.values);
    }
    const opts = {
      width,
      height: spec.height || 230,
      scales: { x: { time: false }, y: { range: spec.range || yRange } },
      legend: { live: true },
      cursor: { sync: { key: spec.syncKey || "cdpr" }, drag: { x: true, y: false } },
      series,
      axes: [
        { label: "time t [s]", labelSize: 18, size: 36, grid: { stroke: "#ececec" }, ticks: { stroke: "#ccc" } },
        { label: spec.yLabel, labelSize: 18, size: 62, grid: { stroke: "#ececec" }, ticks: { stroke: "#ccc" },
          values: (u, vals) => ticks(vals) },
      ],
      hooks: { drawClear: [bandPainter(spec.bands || [])], draw: [levelPainter(spec.levels || [])] },
    };
    const u = new uPlot(opts, values, holder);
    // Time marker of the linked animation (a DOM line: moving it needs no redraw).
    const marker = el("div", { class: "cdpr-tmark" });
    u.over.append(marker);
    u._cdprMark = (time) => {
      const x = u.valToPos(time, "x");
      marker.style.left = `${x}px`;
      marker.style.display = Number.isFinite(x) && x >= 0 && x <= u.over.clientWidth ? "block" : "none";
    };
    // A click (not a drag-zoom) on the plot area moves the linked animation to that time.
    let downX = null;
    u.over.addEventListener("pointerdown", (e) => { downX = e.clientX; }, true);
    u.over.addEventListener("click", (e) => {
      if (downX != null && Math.abs(e.clientX - downX) < 3 && u._cdprSeek) {
        u._cdprSeek(u.posToVal(e.clientX - u.over.getBoundingClientRect().left, "x"));
      }
      downX = null;
    }, true);
    u._cdprBox = box;
    charts.push(u);
    return u;
  }

  function destroyCharts(list) {
    for (const u of list) {
      const i = charts.indexOf(u);
      if (i >= 0) charts.splice(i, 1);
      resizer.unobserve(u._cdprBox.querySelector(".cdpr-plot-body"));
      u.destroy();
      u._cdprBox.remove();
    }
  }

  // Charts follow their cell's width (the grid reflows at narrow windows and in print).
  const resizer = new ResizeObserver((entries) => {
    for (const entry of entries) {
      const u = charts.find((c) => c._cdprBox.querySelector(".cdpr-plot-body") === entry.target);
      if (!u) continue;
      const w = Math.max(300, Math.floor(entry.contentRect.width));
      if (Math.abs(w - u.width) > 2) u.setSize({ width: w, height: u.height });
    }
  });
  function observe(list) { for (const u of list) resizer.observe(u._cdprBox.querySelector(".cdpr-plot-body")); }

  // asStrip: draw as a strip (on CWU charts, whose background already shows the phases)
  function eventBands(run, asStrip) {
    return run.events.map((e) => {
      const fill = EVENT_COLOURS[e.kind] || "rgba(120,120,120,0.2)";
      return { t0: e.t_start, t1: e.t_end, fill, strip: asStrip ? opaque(fill) : null };
    });
  }
  const opaque = (rgba) => rgba.replace(/,\s*[\d.]+\)$/, ", 0.85)");

  function phaseList(run) {
    const ph = run.summary.phases;
    return Array.isArray(ph) ? ph.filter((p) => p && p.t_end > p.t_start) : [];
  }

  function phaseBands(run) {
    return phaseList(run).map((p, i) => ({
      t0: p.t_start, t1: p.t_end,
      fill: hexAlpha(PHASE_COLOURS[p.kind] || "#888888", p.kind === "layer" ? (i % 2 ? 0.16 : 0.07) : 0.13),
      label: `${p.kind} ${p.layer}`, text: PHASE_COLOURS[p.kind] || "#444",
    }));
  }

  function hexAlpha(hex, a) {
    const n = parseInt(hex.slice(1), 16);
    return `rgba(${(n >> 16) & 255}, ${(n >> 8) & 255}, ${n & 255}, ${a})`;
  }

  // ------------------------------------------------------------------------------------------
  // Tables

  function table(headers, rows, cls) {
    return el("table", { class: cls || "cdpr-table" },
      el("thead", {}, el("tr", {}, headers.map((h) => el("th", {}, h)))),
      el("tbody", {}, rows.map((r) => el("tr", {}, r.map((c) => (c instanceof Node ? el("td", {}, c) : el("td", {}, c == null ? "–" : String(c))))))));
  }

  // key/value rows; values that are objects are flattened as "parent.child".
  function flatten(obj, prefix, out) {
    for (const [k, v] of Object.entries(obj)) {
      const key = prefix ? `${prefix}.${k}` : k;
      if (v && typeof v === "object" && !Array.isArray(v)) flatten(v, key, out);
      else out.push([key, v]);
    }
    return out;
  }

  function valueText(v) {
    if (Array.isArray(v)) return v.map((x) => (typeof x === "object" ? JSON.stringify(x) : String(x))).join("\n");
    if (typeof v === "number") return fmt(v, 6);
    return v == null ? "–" : String(v);
  }

  function kvTable(pairs) {
    return el("table", { class: "cdpr-kv" }, el("tbody", {}, pairs.map(([k, v, unit]) =>
      el("tr", {}, el("th", {}, k), el("td", {}, typeof v === "number" ? fmt(v, 5) : valueText(v)), el("td", { class: "cdpr-unit" }, unit || "")))));
  }

  function eventTotal(events) {
    return events ? Object.values(events).reduce((a, b) => a + (Number(b) || 0), 0) : 0;
  }

  function eventText(events) {
    if (!events) return "–";
    const nz = Object.entries(events).filter(([, n]) => n > 0);
    return nz.length ? nz.map(([k, n]) => `${n} ${k}`).join(", ") : "none";
  }

  // A key-figure card: label, value, unit; `bad` marks a figure worth a look (events, slack).
  function figure(label, value, unit, bad, note) {
    return el("div", { class: "cdpr-fig" + (bad ? " cdpr-bad" : "") },
      el("div", { class: "cdpr-fig-label" }, label),
      el("div", { class: "cdpr-fig-value" }, typeof value === "number" ? fmt(value) : value, el("span", { class: "cdpr-unit" }, unit ? ` ${unit}` : "")),
      note ? el("div", { class: "cdpr-fig-note" }, note) : null);
  }

  function simulateSummary(run, title) {
    const s = run.summary;
    const minT = run.geometry ? run.geometry.min_tension : 0;
    const wrap = el("section", { class: "cdpr-summary" }, el("h2", {}, title || "Summary"));
    wrap.append(el("div", { class: "cdpr-figs" },
      figure("carrier error max", s.carrier_error_max * 1e3, "mm"),
      figure("|u| max", s.voltage_max, "V"),
      figure("tension min", s.tension_min, "N", s.tension_min != null && s.tension_min < minT),
      figure("events (samples)", eventText(s.events), "", eventTotal(s.events) > 0),
      figure("energy residual max", s.energy ? s.energy.residual_max_J : null, "J"),
      figure("realtime factor", s.realtime_factor, "×")));
    const units = {
      carrier_error_max: "m", carrier_error_rms: "m", motor_error_max: "rad", voltage_max: "V",
      tension_min: "N", tension_max: "N", simulated_time_s: "s", wall_time_s: "s",
      "energy.input_J": "J", "energy.dissipated_J": "J", "energy.residual_max_J": "J",
    };
    const rows = flatten(s, "", []).filter(([k]) => k !== "actuators" && !k.startsWith("limits.")).map(([k, v]) => [k, v, units[k] || (k.startsWith("events.") ? "samples" : "")]);
    const acts = Array.isArray(s.actuators) ? s.actuators : [];
    wrap.append(placeholderNote(acts.join(" ")) || "");
    wrap.append(limitsSection(s.limits) || "");
    // the three winches usually share one drive train: say it once
    const sources = acts.length > 1 && acts.every((a) => a === acts[0]) ? [`winches 1-${acts.length}: ${acts[0]}`] : acts.map((a, i) => `winch ${i + 1}: ${a}`);
    wrap.append(el("details", {}, el("summary", {}, "All summary figures"), kvTable(rows),
      sources.length ? el("div", {}, el("h4", {}, "Drive data sources"), el("ul", { class: "cdpr-sources" }, sources.map((a) => el("li", {}, a)))) : null));
    return wrap;
  }

  // Actuator limits (summary.limits, docs/scenario-format.md): per limit and winch the
  // threshold, the run's peak (RMS for thermal) and their ratio; a ratio above 1 is marked.
  const LIMIT_LABELS = {
    torque_limit: "gearbox output torque", current_limit: "motor current",
    speed_limit: "motor speed", thermal_limit: "thermal: RMS current / RMS gearbox torque",
  };
  function limitsSection(limits) {
    if (!limits || typeof limits !== "object") return null;
    const ratio = (r) => r == null ? "–" : el("span", { class: r > 1 ? "cdpr-badval" : "" }, fmt(r, 3));
    const rows = [];
    for (const kind of ["torque_limit", "current_limit", "speed_limit"]) {
      const b = limits[kind];
      if (!b || !Array.isArray(b.winches)) continue;
      for (const w of b.winches) {
        const iv = Array.isArray(w.intervals) ? w.intervals : [];
        const spans = iv.slice(0, 3).map((i) => `${fmt(i.t_start)}–${fmt(i.t_end)} s`).join(", ") +
          (w.intervals_total > 3 ? ` (+${w.intervals_total - 3})` : "");
        rows.push(el("tr", { class: "cdpr-limit", "data-kind": kind, "data-winch": w.winch },
          ...[LIMIT_LABELS[kind], w.winch, w.limit == null ? "none given" : `${fmt(w.limit)} ${b.unit}`,
            `${fmt(w.peak)} ${b.unit}`, ratio(w.peak_ratio), spans || "–"].map((c) => el("td", {}, c))));
      }
    }
    const th = limits.thermal_limit;
    if (th && Array.isArray(th.winches)) {
      for (const w of th.winches) {
        const r = [w.current_ratio, w.gear_torque_ratio].filter((x) => x != null);
        const lim = [w.current_nominal_A != null ? `${fmt(w.current_nominal_A)} A` : null,
          w.gear_torque_rated_Nm != null ? `${fmt(w.gear_torque_rated_Nm)} N m` : null].filter(Boolean).join(" / ");
        rows.push(el("tr", { class: "cdpr-limit", "data-kind": "thermal_limit", "data-winch": w.winch },
          ...[LIMIT_LABELS.thermal_limit, w.winch, lim || "none given",
            `${fmt(w.current_rms_A)} A / ${fmt(w.gear_torque_rms_Nm)} N m`,
            r.length ? ratio(Math.max(...r)) : "–", "whole run"].map((c) => el("td", {}, c))));
      }
    }
    if (!rows.length) return null;
    return el("div", { class: "cdpr-limits" }, el("h3", {}, "Actuator limits"),
      el("table", { class: "cdpr-table" },
        el("thead", {}, el("tr", {}, ["limit", "winch", "limit value", "peak (thermal: RMS)", "peak / limit", "over the limit"].map((h) => el("th", {}, h)))),
        el("tbody", {}, rows)),
      el("p", { class: "cdpr-note" }, "Checked at every integration step. Torque: gearbox output against its repeated-peak (else rated) torque; current: against the motor's peak (stall) current; speed: against the lower of the motor's max. speed and the gearbox's max. input speed; thermal: the run's RMS against the continuous ratings. \"none given\": the drive data hold no such figure."));
  }

  // The catalogue marks motor data without a datasheet as PLACEHOLDER; the figures that depend
  // on them (voltages, currents, energies) are then illustrations, and the page says so.
  function placeholderNote(text) {
    if (!/PLACEHOLDER/.test(text || "")) return null;
    return el("p", { class: "cdpr-note cdpr-caveat" },
      "Drive data of this run are PLACEHOLDER figures, not datasheet values (see the sources under " +
      "All summary figures): every figure that depends on the drives (voltages, currents, energies " +
      "and, through them, the tracking errors) illustrates the model and predicts no real hardware.");
  }

  function cwuSummary(run) {
    const s = run.summary;
    const phases = phaseList(run);
    const wrap = el("section", { class: "cdpr-summary" }, el("h2", {}, "Summary"));
    wrap.append(el("div", { class: "cdpr-figs" },
      figure("θ total", s.theta_total, "rad"),
      figure("θ' max", s.theta_dot_max, "rad/s"),
      figure("phases", `${phases.length}`, ""),
      figure("R initial → final", `${fmt(s.R_initial * 1e3)} → ${fmt(s.R_final * 1e3)}`, "mm"),
      figure("|M| max", s.torque_max * 1e3, "mN m"),
      figure("|u| max", s.voltage_max, "V"),
      // jumps are the standard drum's layer changes, expected: not marked as a problem
      figure("events", eventText(s.events), "", eventTotal(s.events) - ((s.events && s.events.jumps) || 0) > 0)));
    wrap.append(placeholderNote(s.actuator && s.actuator.source) || "");
    if (s.seed_comparison && typeof s.seed_comparison === "object") {
      const rows = Object.entries(s.seed_comparison).map(([k, c]) => [
        SEED_LABELS[k] || k, fmt(c.seed, 5),
        fmt(c.reference, 5), pct(c.reference_diff_percent),
        fmt(c.response, 5), pct(c.response_diff_percent),
      ]);
      wrap.append(el("h3", {}, "Against the seed's published figures"),
        table(["quantity", "published (seed)", "cdprsim reference", "Δ", "cdprsim response", "Δ"], rows, "cdpr-table cdpr-seed"),
        el("p", { class: "cdpr-note" }, "Reference: kinematics of the reference trajectory (CWUSOFT subroutine 1). Response: simulated closed loop. Δ relative to the published value."));
    }
    if (phases.length) {
      wrap.append(el("details", {}, el("summary", {}, `Phases (${phases.length})`),
        table(["phase", "t start [s]", "t end [s]", "θ start [rad]", "θ end [rad]"],
          phases.map((p) => [phaseChip(`${p.kind} ${p.layer}`), fmt(p.t_start), fmt(p.t_end), fmt(p.theta_start), fmt(p.theta_end)]))));
    }
    const rest = flatten(Object.fromEntries(Object.entries(s).filter(([k]) => !["phases", "seed_comparison", "units"].includes(k))), "", [])
      .filter(([k]) => !/\.phases$/.test(k));
    const units = s.units || {};
    wrap.append(el("details", {}, el("summary", {}, "All summary figures"),
      kvTable(rest.map(([k, v]) => [k, v, units[k] || units[k.split(".").pop()] || ""]))));
    return wrap;
  }

  // Readable names of summary.seed_comparison's keys (seed sec. 3.6-3.7); unknown keys show as is.
  const SEED_LABELS = {
    theta_total: "θ total [rad]",
    theta_total_vs_experiment: "θ total vs the experiment [rad]",
    theta_dot_max: "θ' max [rad/s]",
    R_first_con: "R in the first con phase [m]",
    con_end: "end of the first con phase [s]",
    smvar_start: "start of the first smvar phase [s]",
    smvar_end: "end of the first smvar phase [s]",
  };

  function phaseChip(text) {
    const kind = String(text).split(" ")[0];
    return el("span", { class: "cdpr-chip", style: `background:${PHASE_COLOURS[kind] || "#777"}` }, text);
  }

  function eventList(run, label) {
    const box = el("div", { class: "cdpr-events" });
    if (!run.events.length) {
      box.append(el("p", { class: "cdpr-note" }, `${label ? label + ": " : ""}no events.`));
      return box;
    }
    box.append(el("p", { class: "cdpr-note" }, `${label ? label + ": " : ""}${run.events.length} event interval(s), shaded on every time axis:`));
    box.append(el("ul", {}, run.events.map((e) =>
      el("li", { class: "cdpr-event", "data-kind": e.kind, "data-run": run.name },
        el("span", { class: "cdpr-swatch", style: `background:${EVENT_COLOURS[e.kind] || "#ccc"}` }),
        `${e.kind}: ${fmt(e.t_start)} – ${fmt(e.t_end)} s (${e.samples} sample${e.samples === 1 ? "" : "s"})`))));
    return box;
  }

  // ------------------------------------------------------------------------------------------
  // The six panels of the seed's Figs. 14-17 for one simulate run.

  function tensionRuns(run) {
    return run.columns.map((c) => /^T_(.+)\[N\]$/.exec(c)).filter((m) => m && !m[1].endsWith("_ref")).map((m) => m[1]);
  }

  function sixPanels(parent, run) {
    const t = col(run, "t[s]");
    const bands = eventBands(run);
    const key = "run-" + run.name;
    const grid = el("div", { class: "cdpr-grid" });
    parent.append(grid);
    const pairs = (names, unitSuffix, f, labelOf) => names.flatMap((n, i) => [
      { label: labelOf(n), values: scaled(col(run, `${n}${unitSuffix}`), f), colour: PALETTE[i % PALETTE.length] },
      { label: labelOf(n) + " ref", values: scaled(col(run, `${n}_ref${unitSuffix}`), f), colour: PALETTE[i % PALETTE.length], ref: true },
    ]);
    const list = [];
    const add = (panel, title, yLabel, series) => list.push(makeChart(grid, { panel, title, yLabel, t, series, bands, syncKey: key }));
    add("a", "a) carrier position: reference (dashed) and real", "position [m]", pairs(["x", "y", "z"], "[m]", 1, (n) => n));
    add("b", "b) motor angles θ (pay-out positive)", "angle [rad]", pairs(["q1", "q2", "q3"], "[rad]", 1, (n) => n));
    const runs = tensionRuns(run);
    add("c", "c) rope forces (run tensions)", "tension [N]", pairs(runs.map((r) => "T_" + r), "[N]", 1, (n) => n.slice(2)));
    add("d", "d) carrier deviation p − p°", "deviation [mm]",
      ["ex", "ey", "ez"].map((n, i) => ({ label: n, values: scaled(col(run, `${n}[m]`), 1e3), colour: PALETTE[i] })));
    add("e", "e) motor deviations θ − θ°", "deviation [mrad]",
      ["eq1", "eq2", "eq3"].map((n, i) => ({ label: n, values: scaled(col(run, `${n}[rad]`), 1e3), colour: PALETTE[i] })));
    add("f", "f) control signals: reference (dashed) and applied", "voltage [V]", pairs(["u1", "u2", "u3"], "[V]", 1, (n) => n));
    observe(list);
    return list;
  }

  // ------------------------------------------------------------------------------------------
  // Animation controls shared by the 3-D view and the winch view.
  //
  // view: {n, t, draw(index)}; the slider value is the sample index, time advances in real time
  // scaled by the speed choice.

  function animControls(container, view, onTime) {
    const play = el("button", { class: "cdpr-play", type: "button" }, "▶ play");
    const slider = el("input", { class: "cdpr-time", type: "range", min: 0, max: view.n - 1, step: 1, value: 0, "aria-label": "sample index" });
    const label = el("span", { class: "cdpr-time-label" });
    const speed = el("select", { class: "cdpr-speed", "aria-label": "playback speed" },
      [0.1, 0.25, 0.5, 1, 2, 4].map((s) => el("option", { value: s, selected: s === 1 }, `${s}×`)));
    const bar = el("div", { class: "cdpr-controls" }, play, slider, label, el("label", {}, "speed ", speed));
    container.append(bar);
    const t = view.t;
    let playing = false, simTime = t[0], last = 0, raf = 0;

    function show(index) {
      slider.value = String(index);
      label.textContent = `t = ${t[index].toFixed(3)} s / ${t[t.length - 1].toFixed(3)} s   (sample ${index + 1} of ${t.length})`;
      view.draw(index);
      if (onTime) onTime(t[index]);
    }
    function frame(now) {
      if (!playing) return;
      const dt = Math.min(0.1, (now - last) / 1000);   // a background tab must not jump ahead
      last = now;
      simTime += dt * Number(speed.value);
      let i = sampleAt(t, simTime);
      if (simTime >= t[t.length - 1]) { i = t.length - 1; setPlaying(false); }
      if (String(i) !== slider.value || !playing) show(i);
      if (playing) raf = requestAnimationFrame(frame);
    }
    function setPlaying(on) {
      playing = on;
      play.textContent = on ? "❚❚ pause" : "▶ play";
      play.setAttribute("aria-pressed", on ? "true" : "false");
      if (on) {
        if (Number(slider.value) >= t.length - 1) show(0);     // replay from the start
        simTime = t[Number(slider.value)];
        last = performance.now();
        raf = requestAnimationFrame(frame);
      } else cancelAnimationFrame(raf);
    }
    play.addEventListener("click", () => setPlaying(!playing));
    slider.addEventListener("input", () => { show(Number(slider.value)); simTime = t[Number(slider.value)]; });
    show(0);
    const seek = (time) => { const i = sampleAt(t, time); show(i); simTime = t[i]; };
    return { show, seek, stop: () => setPlaying(false) };
  }

  // Canvas sized to its CSS box at the device pixel ratio; returns a 2-D context in CSS pixels.
  function fitCanvas(canvas) {
    const r = canvas.getBoundingClientRect();
    const w = Math.max(200, Math.round(r.width)), h = Math.max(150, Math.round(r.height));
    const dpr = window.devicePixelRatio || 1;
    if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) {
      canvas.width = Math.round(w * dpr);
      canvas.height = Math.round(h * dpr);
    }
    const ctx = canvas.getContext("2d");
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    return { ctx, w, h };
  }

  function rampColour(f) {
    const x = Math.min(1, Math.max(0, f)) * (RAMP.length - 1);
    const i = Math.min(RAMP.length - 2, Math.floor(x)), w = x - i;
    const c = RAMP[i].map((v, k) => Math.round(v + w * (RAMP[i + 1][k] - v)));
    return `rgb(${c[0]}, ${c[1]}, ${c[2]})`;
  }

  // ------------------------------------------------------------------------------------------
  // 3-D view of one CPR run: own perspective projection on a 2-D canvas (no WebGL in headless
  // test browsers). World frame of docs/conventions.md: x along d, y along s, z up, anchors at
  // z = 0, carrier below.
  //
  // A robot run's geometry has a `body`: the carrier is then drawn as a body, its points (the
  // reference point A, the attachments b_j and the centre of mass c, carrier frame) placed at each
  // sample by p + R b with R = Rz(yaw) Ry(pitch) Rx(roll) from the pose columns
  // (docs/conventions.md sec. 7): the convex hull of the points, A joined to each of them, the
  // carrier's axes at A, and a close-up of the carrier in the lower left corner.

  const IDENTITY = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  function rpyMatrix(roll, pitch, yaw) {
    const cr = Math.cos(roll), sr = Math.sin(roll), cp = Math.cos(pitch), sp = Math.sin(pitch);
    const cy = Math.cos(yaw), sy = Math.sin(yaw);
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]];
  }
  const mulv = (R, b) => [R[0][0] * b[0] + R[0][1] * b[1] + R[0][2] * b[2],
                          R[1][0] * b[0] + R[1][1] * b[1] + R[1][2] * b[2],
                          R[2][0] * b[0] + R[2][1] * b[1] + R[2][2] * b[2]];
  const placed = (R, p, b) => { const q = mulv(R, b); return [p[0] + q[0], p[1] + q[1], p[2] + q[2]]; };

  function uniquePoints(pts) {
    const out = [];
    for (const p of pts) if (!out.some((q) => Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]) < 1e-9)) out.push(p);
    return out;
  }

  // The points idx (all in the plane with unit normal n) as a convex polygon, counter-clockwise
  // seen from the side n points to (monotone chain in a basis u, v of the plane, u x v = n).
  function planarHull(pts, idx, n) {
    const a = Math.abs(n[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
    const u = norm(cross(a, n)), v = cross(n, u);
    const q = idx.map((i) => ({ i, x: dot(pts[i], u), y: dot(pts[i], v) })).sort((p, r) => p.x - r.x || p.y - r.y);
    if (q.length < 3) return q.map((p) => p.i);
    const turn = (o, a2, b) => (a2.x - o.x) * (b.y - o.y) - (a2.y - o.y) * (b.x - o.x);
    const chain = (list) => {
      const out = [];
      for (const p of list) {
        while (out.length >= 2 && turn(out[out.length - 2], out[out.length - 1], p) <= 1e-14) out.pop();
        out.push(p);
      }
      return out;
    };
    const lower = chain(q), upper = chain(q.slice().reverse());
    return lower.slice(0, -1).concat(upper.slice(0, -1)).map((p) => p.i);
  }

  // Faces of the convex hull of a few points (at most 18: A, 16 attachments, c): every plane
  // through three of them with no point on its outer side, its points as one polygon. Fewer than
  // four points off one plane give one flat face, or none (two points: the body is a rod).
  function hullFaces(pts) {
    const n = pts.length;
    const size = Math.max(1e-6, ...pts.map((p) => Math.hypot(p[0], p[1], p[2])));
    const eps = 1e-9 * size;
    const faces = [], seen = new Set();
    let flat = null;
    for (let i = 0; i < n; i++) for (let j = i + 1; j < n; j++) for (let k = j + 1; k < n; k++) {
      const c = cross(sub(pts[j], pts[i]), sub(pts[k], pts[i]));
      const len = Math.hypot(c[0], c[1], c[2]);
      if (len < 1e-12 * size * size) continue;
      let m = [c[0] / len, c[1] / len, c[2] / len];
      const d = dot(m, pts[i]);
      let pos = 0, neg = 0;
      const on = [];
      for (let q = 0; q < n; q++) {
        const sd = dot(m, pts[q]) - d;
        if (sd > eps) pos++; else if (sd < -eps) neg++; else on.push(q);
      }
      if (pos && neg) continue;
      if (!pos && !neg) { flat = flat || { m, on }; continue; }
      if (pos) m = [-m[0], -m[1], -m[2]];   // outward: every other point behind the face
      const key = on.join(",");
      if (seen.has(key)) continue;
      seen.add(key);
      faces.push({ idx: planarHull(pts, on, m), n: m });
    }
    if (!faces.length && flat) faces.push({ idx: planarHull(pts, flat.on, flat.m), n: flat.m });
    return faces.filter((f) => f.idx.length >= 3);
  }

  function view3d(parent, run, onTime) {
    const g = run.geometry;
    const { d, s, v } = g.box;
    const t = col(run, "t[s]");
    const [cx, cy, cz] = (g.carrier_columns || ["x[m]", "y[m]", "z[m]"]).map((c) => col(run, c));
    const ref = (g.reference_columns || []).map((c) => col(run, c));
    const hasRef = ref.length === 3 && ref.every(Boolean);
    const segs = g.segments.map((sg) => ({ ...sg, T: col(run, sg.tension_column), a: g.anchors[sg.anchor] }));
    const minT = Number(g.min_tension) || 0;
    // the carrier as a body (robot runs): its points in the carrier frame, the pose columns
    const body = g.body || null;
    const cols3 = (names) => { const c = (names || []).map((n) => col(run, n)); return c.length === 3 && c.every(Boolean) ? c : null; };
    const rpy = body ? cols3(body.orientation_columns) : null;
    const camPath = body ? cols3(body.camera_columns) : null;
    const camRef = body ? cols3(body.camera_reference_columns) : null;
    const com = body && Array.isArray(body.center_of_mass) ? body.center_of_mass : [0, 0, 0];
    const attachments = uniquePoints(segs.map((sg) => sg.attachment || [0, 0, 0]));
    const bodyPts = body ? uniquePoints([[0, 0, 0], ...attachments, com]) : [];
    const faces = body ? hullFaces(bodyPts) : [];
    const drawsBody = !!(body && (body.rigid || bodyPts.length > 1));
    const bodyExtent = Math.max(0.02, ...bodyPts.map((p) => Math.hypot(p[0], p[1], p[2])));
    const rotation = (i) => (rpy ? rpyMatrix(rpy[0][i], rpy[1][i], rpy[2][i]) : IDENTITY);
    // Colour scale over every rope tension of the run (slack values are drawn red anyway).
    let tLo = Infinity, tHi = -Infinity;
    for (const sg of segs) if (sg.T) for (const x of sg.T) { if (x < tLo) tLo = x; if (x > tHi) tHi = x; }
    tLo = Math.max(tLo, minT);
    if (!(tHi > tLo)) { tLo = minT; tHi = minT + 1; }
    // Ropes that share an anchor are the same direction passed by two rope runs: they are drawn
    // side by side a few pixels apart so both colours show.
    const perAnchor = new Map();
    for (const sg of segs) { const k = sg.anchor; sg.slot = perAnchor.get(k) || 0; perAnchor.set(k, sg.slot + 1); }
    for (const sg of segs) sg.slots = perAnchor.get(sg.anchor);

    // tracking runs: the object on the floor (z = floor_z), the gimbal angles of the camera
    const trk = run.summary && run.summary.tracking ? run.summary.tracking : null;
    const objX = col(run, "obj_x[m]"), objY = col(run, "obj_y[m]");
    const pan = col(run, "pan[rad]"), tilt = col(run, "tilt[rad]");
    const tracking = !!(trk && objX && objY && pan && tilt);
    const floorZ = trk && Number.isFinite(Number(trk.floor_z)) ? Number(trk.floor_z) : -v;
    // The view cone is drawn with this half-angle (a display choice: the scenario gives no lens).
    const CONE_HALF_ANGLE = 0.35;
    function drawTracking(ctx, P, index) {
      const zs = objX.map(() => floorZ);
      ctx.strokeStyle = "rgba(230, 159, 0, 0.45)"; ctx.lineWidth = 1.2; ctx.setLineDash([4, 3]);
      path(ctx, P, objX, objY, zs, t.length - 1); ctx.setLineDash([]);
      ctx.strokeStyle = "#e69f00"; ctx.lineWidth = 2.2; path(ctx, P, objX, objY, zs, index);
      const o = P([objX[index], objY[index], floorZ]);
      ctx.fillStyle = "#e69f00"; ctx.strokeStyle = "#fff"; ctx.lineWidth = 1.5;
      ctx.beginPath(); ctx.arc(o[0], o[1], 6, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
      // the cone: apex at the carrier, axis (sin tilt cos pan, sin tilt sin pan, -cos tilt),
      // its rays cut by the floor plane (or drawn 1.5 frame heights long where they miss it)
      const apex = [cx[index], cy[index], cz[index]];
      const a = [Math.sin(tilt[index]) * Math.cos(pan[index]), Math.sin(tilt[index]) * Math.sin(pan[index]), -Math.cos(tilt[index])];
      const u = norm(Math.abs(a[2]) < 0.9 ? cross(a, [0, 0, 1]) : cross(a, [1, 0, 0])), w2 = cross(a, u);
      const rim = [];
      for (let k = 0; k < 24; k++) {
        const phi = 2 * Math.PI * k / 24, c = Math.cos(CONE_HALF_ANGLE), sn = Math.sin(CONE_HALF_ANGLE);
        const dir = [0, 1, 2].map((j) => c * a[j] + sn * (Math.cos(phi) * u[j] + Math.sin(phi) * w2[j]));
        const reach = dir[2] < -1e-6 ? Math.min((floorZ - apex[2]) / dir[2], 3 * v) : 1.5 * v;
        rim.push([apex[0] + reach * dir[0], apex[1] + reach * dir[1], apex[2] + reach * dir[2]]);
      }
      const A = P(apex), R2 = rim.map((q) => P(q));
      ctx.fillStyle = "rgba(0, 158, 115, 0.12)"; ctx.strokeStyle = "rgba(0, 158, 115, 0.8)"; ctx.lineWidth = 1.2;
      ctx.beginPath(); R2.forEach((q, k) => (k ? ctx.lineTo(q[0], q[1]) : ctx.moveTo(q[0], q[1]))); ctx.closePath(); ctx.fill(); ctx.stroke();
      for (const k of [0, 6, 12, 18]) { ctx.beginPath(); ctx.moveTo(A[0], A[1]); ctx.lineTo(R2[k][0], R2[k][1]); ctx.stroke(); }
      const axisEnd = P([apex[0] + 0.4 * a[0], apex[1] + 0.4 * a[1], apex[2] + 0.4 * a[2]]);
      ctx.strokeStyle = "#009e73"; ctx.lineWidth = 2; ctx.beginPath(); ctx.moveTo(A[0], A[1]); ctx.lineTo(axisEnd[0], axisEnd[1]); ctx.stroke();
    }

    const box = el("div", { class: "cdpr-anim cdpr-anim3d" });
    const canvas = el("canvas", { class: "cdpr-canvas", "aria-label": "3-D view of the robot; drag to orbit, wheel to zoom" });
    const readout = el("div", { class: "cdpr-readout" });
    // per-run tensions at the current sample, one line per rope run (its anchors in brackets)
    const runNames = [...new Set(segs.map((sg) => sg.run))];
    const ropeRows = runNames.map((r) => {
      const sg = segs.find((x) => x.run === r);
      const where = segs.filter((x) => x.run === r).map((x) => x.a.name).join("+");
      const sw = el("span", { class: "cdpr-swatch" }), val = el("span", { class: "cdpr-num" });
      return { T: sg.T, sw, val, row: el("tr", {}, el("td", {}, sw, `${r} (${where})`), el("td", {}, val)) };
    });
    const ropes = el("table", { class: "cdpr-ropes" }, el("thead", {}, el("tr", {}, el("th", {}, body ? "cable" : "rope run"), el("th", {}, body ? "F [N]" : "T [N]"))), el("tbody", {}, ropeRows.map((r) => r.row)));
    if (body) {
      box.dataset.body = body.rigid ? "rigid" : "point";
      box.dataset.bodyPoints = String(bodyPts.length);
      box.dataset.bodyFaces = String(faces.length);
    }
    box.append(el("div", { class: "cdpr-canvas-wrap" }, canvas, readout, ropes));
    parent.append(box);

    const centre = [d / 2, s / 2, -v / 2];
    const home = { yaw: -2.05, pitch: 0.5, dist: 1.55 * Math.hypot(d, s, v) };
    const cam = { ...home };
    let current = 0;

    function basis() {
      const ce = Math.cos(cam.pitch);
      const eye = [centre[0] + cam.dist * ce * Math.cos(cam.yaw), centre[1] + cam.dist * ce * Math.sin(cam.yaw), centre[2] + cam.dist * Math.sin(cam.pitch)];
      const f = norm(sub(centre, eye));
      const r = norm(cross(f, [0, 0, 1]));
      const up = cross(r, f);
      return { eye, f, r, up };
    }
    function projector(w, h) {
      const B = basis();
      const focal = 0.5 * Math.min(w, h) / Math.tan(0.5 * 0.62);   // ~36 degree field of view
      return (p) => {
        const q = sub(p, B.eye);
        const z = Math.max(1e-3, dot(q, B.f));
        return [w / 2 + focal * dot(q, B.r) / z, h / 2 - focal * dot(q, B.up) / z, z];
      };
    }
    function line(ctx, P, a, b) { const p = P(a), q = P(b); ctx.beginPath(); ctx.moveTo(p[0], p[1]); ctx.lineTo(q[0], q[1]); ctx.stroke(); }
    function path(ctx, P, xs, ys, zs, upto) {
      ctx.beginPath();
      for (let i = 0; i <= upto; i++) { const p = P([xs[i], ys[i], zs[i]]); if (i) ctx.lineTo(p[0], p[1]); else ctx.moveTo(p[0], p[1]); }
      ctx.stroke();
    }

    function draw(index) {
      current = index;
      const { ctx, w, h } = fitCanvas(canvas);
      const P = projector(w, h);
      ctx.clearRect(0, 0, w, h);
      ctx.fillStyle = "#fbfbfd"; ctx.fillRect(0, 0, w, h);
      ctx.lineCap = "round";
      // floor grid (z = -v), 0.5 m spacing, for depth cues
      ctx.strokeStyle = "#e6e8ee"; ctx.lineWidth = 1;
      for (let x = 0; x <= d + 1e-9; x += 0.5) line(ctx, P, [x, 0, -v], [x, s, -v]);
      for (let y = 0; y <= s + 1e-9; y += 0.5) line(ctx, P, [0, y, -v], [d, y, -v]);
      // box wireframe: anchor plane darker than the rest
      const C = (i) => [i & 1 ? d : 0, i & 2 ? s : 0, i & 4 ? -v : 0];
      const edges = [[0, 1], [1, 3], [3, 2], [2, 0], [4, 5], [5, 7], [7, 6], [6, 4], [0, 4], [1, 5], [2, 6], [3, 7]];
      for (const [a, b] of edges) {
        const top = a < 4 && b < 4;
        ctx.strokeStyle = top ? "#5a6270" : "#a9afba"; ctx.lineWidth = top ? 1.6 : 1;
        line(ctx, P, C(a), C(b));
      }
      // axes at the origin (corner k)
      const axisLen = 0.35;
      [["x", [axisLen, 0, 0], "#c0392b"], ["y", [0, axisLen, 0], "#27ae60"], ["z", [0, 0, axisLen], "#2980b9"]].forEach(([name, e, c]) => {
        ctx.strokeStyle = c; ctx.lineWidth = 2; line(ctx, P, [0, 0, 0], e);
        const p = P(e); ctx.fillStyle = c; ctx.font = "bold 12px sans-serif"; ctx.fillText(name, p[0] + 3, p[1] - 3);
      });
      // reference path (dashed) and travelled path up to now
      if (hasRef) { ctx.strokeStyle = "#888"; ctx.lineWidth = 1.3; ctx.setLineDash([5, 4]); path(ctx, P, ref[0], ref[1], ref[2], t.length - 1); ctx.setLineDash([]); }
      ctx.strokeStyle = "#0072b2"; ctx.lineWidth = 2; path(ctx, P, cx, cy, cz, index);
      // the camera point (centre of mass): its reference path (dashed) and its path up to now
      if (camRef) { ctx.strokeStyle = "rgba(213, 94, 0, 0.55)"; ctx.lineWidth = 1.2; ctx.setLineDash([3, 4]); path(ctx, P, camRef[0], camRef[1], camRef[2], t.length - 1); ctx.setLineDash([]); }
      if (camPath) { ctx.strokeStyle = "#d55e00"; ctx.lineWidth = 1.8; path(ctx, P, camPath[0], camPath[1], camPath[2], index); }
      // a tracking run (cdprsim track): the object's path on the floor and the camera's view cone
      if (tracking) drawTracking(ctx, P, index);
      // shadow of the carrier on the floor and its plumb line
      const pc = [cx[index], cy[index], cz[index]];
      const R = rotation(index);
      const endOf = (att) => (body ? placed(R, pc, att) : [pc[0] + att[0], pc[1] + att[1], pc[2] + att[2]]);
      ctx.strokeStyle = "rgba(0,0,0,0.25)"; ctx.lineWidth = 1; ctx.setLineDash([2, 3]);
      line(ctx, P, pc, [pc[0], pc[1], -v]); ctx.setLineDash([]);
      const sh = P([pc[0], pc[1], -v]); ctx.fillStyle = "rgba(0,0,0,0.18)"; ctx.beginPath(); ctx.ellipse(sh[0], sh[1], 7, 3.5, 0, 0, 2 * Math.PI); ctx.fill();
      // ropes: anchor -> carrier + attachment, coloured by tension, slack dashed red
      let slackNow = 0;
      for (const sg of segs) {
        const a = P(sg.a.p), b = P(endOf(sg.attachment || [0, 0, 0]));
        const T = sg.T ? sg.T[index] : null;
        const slack = T != null && T < minT;
        if (slack) slackNow++;
        const off = (sg.slot - (sg.slots - 1) / 2) * 3;
        const nx = -(b[1] - a[1]), ny = b[0] - a[0], nl = Math.hypot(nx, ny) || 1;
        ctx.strokeStyle = T == null ? "#999" : slack ? SLACK_COLOUR : rampColour((T - tLo) / (tHi - tLo));
        ctx.lineWidth = slack ? 2 : 2.4;
        ctx.setLineDash(slack ? [6, 4] : []);
        ctx.beginPath(); ctx.moveTo(a[0] + off * nx / nl, a[1] + off * ny / nl); ctx.lineTo(b[0] + off * nx / nl, b[1] + off * ny / nl); ctx.stroke();
      }
      ctx.setLineDash([]);
      // anchors
      for (const an of g.anchors) {
        const p = P(an.p);
        ctx.fillStyle = "#222"; ctx.beginPath(); ctx.arc(p[0], p[1], 4, 0, 2 * Math.PI); ctx.fill();
        ctx.font = "bold 13px sans-serif"; ctx.fillText(an.name, p[0] + 6, p[1] - 6);
      }
      // carrier, with the reference point for this sample
      if (hasRef) { const r = P([ref[0][index], ref[1][index], ref[2][index]]); ctx.strokeStyle = "#555"; ctx.lineWidth = 1.2; ctx.beginPath(); ctx.arc(r[0], r[1], 7, 0, 2 * Math.PI); ctx.stroke(); }
      if (drawsBody) {
        drawBody(ctx, P, R, pc, Math.max(0.12, 0.05 * Math.max(d, s, v)), false);
        closeUp(ctx, w, h, R, pc, index);
      } else {
        const pp = P(pc);
        ctx.fillStyle = "#0b3d91"; ctx.strokeStyle = "#fff"; ctx.lineWidth = 1.5;
        ctx.beginPath(); ctx.rect(pp[0] - 6, pp[1] - 6, 12, 12); ctx.fill(); ctx.stroke();
      }
      legend3d(ctx, w, h);
      for (const r of ropeRows) {
        const T = r.T ? r.T[index] : null;
        r.val.textContent = T == null ? "–" : T.toFixed(1);
        r.sw.style.background = T == null ? "#999" : T < minT ? SLACK_COLOUR : rampColour((T - tLo) / (tHi - tLo));
        r.row.classList.toggle("cdpr-slack", T != null && T < minT);
      }
      const at = (c) => (c ? [c[0][index], c[1][index], c[2][index]] : null);
      const cNow = at(camPath), cRef = at(camRef);
      readout.textContent = `${body ? "A" : "p"} = (${pc.map((x) => x.toFixed(3)).join(", ")}) m` +
        (hasRef ? `   |p − p°| = ${(1e3 * Math.hypot(pc[0] - ref[0][index], pc[1] - ref[1][index], pc[2] - ref[2][index])).toFixed(2)} mm` : "") +
        (rpy ? `   roll, pitch, yaw = (${rpy.map((c) => c[index].toFixed(4)).join(", ")}) rad` : "") +
        (cNow && cRef ? `   |c − c°| = ${(1e3 * Math.hypot(cNow[0] - cRef[0], cNow[1] - cRef[1], cNow[2] - cRef[2])).toFixed(2)} mm` : "") +
        `   slack ${body ? "cables" : "ropes"}: ${slackNow}` +
        (tracking ? `   view error ${fmt(col(run, "view_error[rad]")[index])} rad, lag ${fmt(col(run, "lag[m]")[index])} m` : "");
    }

    // The body at pose (R, pc) through the projector P (returns [x, y, depth]): hull faces far to
    // near, A joined to every point, the centre of mass c, the carrier's axes (length L) at A.
    function drawBody(ctx, P, R, pc, L, large) {
      const W = bodyPts.map((b) => placed(R, pc, b));
      const S = W.map((p) => P(p));
      const order = faces.map((f) => ({ f, z: f.idx.reduce((a, i) => a + S[i][2], 0) / f.idx.length }))
        .sort((a, b) => b.z - a.z);
      const light = norm([0.3, -0.4, 0.85]);
      for (const { f } of order) {
        const shade = 0.45 + 0.55 * Math.abs(dot(mulv(R, f.n), light));
        ctx.fillStyle = `rgba(${Math.round(40 + 60 * shade)}, ${Math.round(90 + 80 * shade)}, ${Math.round(170 + 60 * shade)}, 0.38)`;
        ctx.strokeStyle = "rgba(11, 61, 145, 0.75)"; ctx.lineWidth = large ? 1.4 : 1;
        ctx.beginPath();
        f.idx.forEach((i, k) => (k ? ctx.lineTo(S[i][0], S[i][1]) : ctx.moveTo(S[i][0], S[i][1])));
        ctx.closePath(); ctx.fill(); ctx.stroke();
      }
      const A = P(pc);
      // A joined to the attachments (thin) and to the centre of mass (the rod that carries it)
      ctx.strokeStyle = "#0b3d91"; ctx.lineWidth = large ? 1.5 : 1.2;
      for (const b of attachments) {
        const q = P(placed(R, pc, b));
        ctx.beginPath(); ctx.moveTo(A[0], A[1]); ctx.lineTo(q[0], q[1]); ctx.stroke();
        ctx.fillStyle = "#0b3d91"; ctx.beginPath(); ctx.arc(q[0], q[1], large ? 3.5 : 2.5, 0, 2 * Math.PI); ctx.fill();
      }
      const c = P(placed(R, pc, com));
      ctx.strokeStyle = "#444"; ctx.lineWidth = large ? 4 : 3;
      ctx.beginPath(); ctx.moveTo(A[0], A[1]); ctx.lineTo(c[0], c[1]); ctx.stroke();
      // the carrier's axes at A
      [[1, 0, 0], [0, 1, 0], [0, 0, 1]].forEach((e, k) => {
        const q = P(placed(R, pc, [e[0] * L, e[1] * L, e[2] * L]));
        ctx.strokeStyle = ["#c0392b", "#27ae60", "#2980b9"][k]; ctx.lineWidth = large ? 2 : 1.5;
        ctx.beginPath(); ctx.moveTo(A[0], A[1]); ctx.lineTo(q[0], q[1]); ctx.stroke();
      });
      ctx.fillStyle = "#d55e00"; ctx.strokeStyle = "#fff"; ctx.lineWidth = 1.5;
      ctx.beginPath(); ctx.arc(c[0], c[1], large ? 7 : 5, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
      ctx.fillStyle = "#fff"; ctx.strokeStyle = "#0b3d91"; ctx.lineWidth = 2;
      ctx.beginPath(); ctx.rect(A[0] - 4, A[1] - 4, 8, 8); ctx.fill(); ctx.stroke();
      if (large) {
        ctx.fillStyle = "#222"; ctx.font = "bold 12px sans-serif";
        ctx.fillText("A", A[0] + 7, A[1] - 6); ctx.fillText("c", c[0] + 9, c[1] + 4);
      }
    }

    // Close-up of the carrier (lower left): the same view direction, orthographic, scaled to the
    // body; the cables leave towards their anchors.
    function closeUp(ctx, w, h, R, pc, index) {
      const size = Math.min(240, Math.max(150, Math.round(Math.min(w, h) * 0.36)));
      const x0 = 10, y0 = h - size - 34;
      const B = basis();
      const L = bodyExtent * 0.45;
      const k = 0.34 * size / Math.max(bodyExtent, L);
      const ox = x0 + size / 2, oy = y0 + size / 2;
      const Pc = (p) => { const q = sub(p, pc); return [ox + k * dot(q, B.r), oy - k * dot(q, B.up), dot(q, B.f)]; };
      ctx.save();
      ctx.fillStyle = "rgba(255, 255, 255, 0.92)"; ctx.strokeStyle = "#c8ccd4"; ctx.lineWidth = 1;
      ctx.fillRect(x0, y0, size, size); ctx.strokeRect(x0 + 0.5, y0 + 0.5, size - 1, size - 1);
      ctx.beginPath(); ctx.rect(x0, y0, size, size); ctx.clip();
      for (const sg of segs) {
        const e = placed(R, pc, sg.attachment || [0, 0, 0]);
        const u = norm(sub(sg.a.p, e));
        const far = [e[0] + u[0] * bodyExtent * 1.6, e[1] + u[1] * bodyExtent * 1.6, e[2] + u[2] * bodyExtent * 1.6];
        const T = sg.T ? sg.T[index] : null;
        ctx.strokeStyle = T == null ? "#999" : T < minT ? SLACK_COLOUR : rampColour((T - tLo) / (tHi - tLo));
        ctx.lineWidth = 2; ctx.setLineDash(T != null && T < minT ? [5, 3] : []);
        const a = Pc(e), b = Pc(far);
        ctx.beginPath(); ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]); ctx.stroke();
      }
      ctx.setLineDash([]);
      // where the reference pose would put the centre of mass (the camera point's reference)
      if (camRef) {
        const r = Pc([camRef[0][index], camRef[1][index], camRef[2][index]]);
        ctx.strokeStyle = "#d55e00"; ctx.lineWidth = 1.2; ctx.setLineDash([2, 2]);
        ctx.beginPath(); ctx.arc(r[0], r[1], 8, 0, 2 * Math.PI); ctx.stroke(); ctx.setLineDash([]);
      }
      drawBody(ctx, Pc, R, pc, L, true);
      ctx.restore();
      ctx.fillStyle = "#222"; ctx.font = "12px sans-serif";
      ctx.fillText(`carrier close-up (${fmt(size / k, 2)} m across)`, x0 + 6, y0 + 15);
    }

    function legend3d(ctx, w, h) {
      const x0 = w - 200, y0 = 14, bw = 150, bh = 10;
      const extra = camPath ? 2 : 0;
      ctx.fillStyle = "rgba(255,255,255,0.85)"; ctx.fillRect(x0 - 10, y0 - 8, 200, 116 + 20 * extra + (drawsBody ? 20 : 0));
      ctx.fillStyle = "#222"; ctx.font = "12px sans-serif"; ctx.fillText(body ? "cable force [N]" : "rope tension [N]", x0, y0 + 6);
      for (let i = 0; i < bw; i++) { ctx.fillStyle = rampColour(i / (bw - 1)); ctx.fillRect(x0 + i, y0 + 12, 1, bh); }
      ctx.fillStyle = "#222"; ctx.font = "11px sans-serif";
      ctx.fillText(fmt(tLo, 3), x0, y0 + 36); const hi = fmt(tHi, 3); ctx.fillText(hi, x0 + bw - ctx.measureText(hi).width, y0 + 36);
      ctx.strokeStyle = SLACK_COLOUR; ctx.lineWidth = 2; ctx.setLineDash([6, 4]);
      ctx.beginPath(); ctx.moveTo(x0, y0 + 52); ctx.lineTo(x0 + 30, y0 + 52); ctx.stroke(); ctx.setLineDash([]);
      ctx.fillStyle = "#222"; ctx.fillText(`slack (< ${fmt(minT, 3)} N)`, x0 + 36, y0 + 56);
      ctx.strokeStyle = "#888"; ctx.lineWidth = 1.3; ctx.setLineDash([5, 4]);
      ctx.beginPath(); ctx.moveTo(x0, y0 + 72); ctx.lineTo(x0 + 30, y0 + 72); ctx.stroke(); ctx.setLineDash([]);
      ctx.fillText("reference path", x0 + 36, y0 + 76);
      ctx.strokeStyle = "#0072b2"; ctx.lineWidth = 2;
      ctx.beginPath(); ctx.moveTo(x0, y0 + 92); ctx.lineTo(x0 + 30, y0 + 92); ctx.stroke();
      ctx.fillText(body ? "travelled path of A" : "travelled path", x0 + 36, y0 + 96);
      if (camPath) {
        ctx.strokeStyle = "rgba(213, 94, 0, 0.55)"; ctx.lineWidth = 1.2; ctx.setLineDash([3, 4]);
        ctx.beginPath(); ctx.moveTo(x0, y0 + 112); ctx.lineTo(x0 + 30, y0 + 112); ctx.stroke(); ctx.setLineDash([]);
        ctx.fillText("camera point reference", x0 + 36, y0 + 116);
        ctx.strokeStyle = "#d55e00"; ctx.lineWidth = 1.8;
        ctx.beginPath(); ctx.moveTo(x0, y0 + 132); ctx.lineTo(x0 + 30, y0 + 132); ctx.stroke();
        ctx.fillText("camera point (c) path", x0 + 36, y0 + 136);
      }
      if (drawsBody) {
        const yb = y0 + 112 + 20 * extra;
        ctx.fillStyle = "rgba(90, 150, 215, 0.5)"; ctx.fillRect(x0, yb - 7, 30, 10);
        ctx.fillStyle = "#222"; ctx.fillText(faces.length ? "carrier: hull, A, c" : "carrier: A, c", x0 + 36, yb + 4);
      }
    }

    // orbit by dragging, zoom with the wheel, double-click resets the view
    let drag = null;
    canvas.addEventListener("pointerdown", (e) => { drag = { x: e.clientX, y: e.clientY, yaw: cam.yaw, pitch: cam.pitch }; canvas.setPointerCapture(e.pointerId); });
    canvas.addEventListener("pointermove", (e) => {
      if (!drag) return;
      cam.yaw = drag.yaw - (e.clientX - drag.x) * 0.008;
      cam.pitch = Math.max(-1.45, Math.min(1.45, drag.pitch + (e.clientY - drag.y) * 0.008));
      draw(current);
    });
    canvas.addEventListener("pointerup", () => { drag = null; });
    canvas.addEventListener("wheel", (e) => {
      e.preventDefault();
      cam.dist = Math.max(0.6 * Math.hypot(d, s, v), Math.min(8 * Math.hypot(d, s, v), cam.dist * Math.exp(e.deltaY * 0.001)));
      draw(current);
    }, { passive: false });
    canvas.addEventListener("dblclick", () => { Object.assign(cam, home); draw(current); });
    const ro = new ResizeObserver(() => draw(current));
    ro.observe(canvas);

    const ctl = animControls(box, { n: t.length, t, draw }, onTime);
    box.append(el("p", { class: "cdpr-note cdpr-hint" }, drawsBody
      ? "Drag to orbit, wheel to zoom, double-click to reset. The carrier is drawn as a body at " +
        "each sample's pose: white square A (the reference point the position columns give), " +
        "blue points the cable attachments, orange dot c the centre of mass (the camera point), " +
        "the shaded hull of these points, the carrier's x, y, z axes at A; circle: the reference " +
        "point; dashed orange: the camera point's reference path. Lower left: a close-up of the carrier."
      : "Drag to orbit, wheel to zoom, double-click to reset. Square: carrier; circle: reference " +
        "point; the two ropes of one direction are drawn side by side."));
    const a = { box, stop() { ctl.stop(); ro.disconnect(); }, seek: ctl.seek };
    anims.push(a);
    return a;
  }

  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const norm = (a) => { const l = Math.hypot(a[0], a[1], a[2]) || 1; return [a[0] / l, a[1] / l, a[2] / l]; };

  function destroyAnim(a) { a.stop(); a.box.remove(); const i = anims.indexOf(a); if (i >= 0) anims.splice(i, 1); }

  // One run's full view: 3-D animation, event list, six panels; the animation's time is marked
  // on the charts.
  function runView(parent, run) {
    const part = el("div", { class: "cdpr-runview" });
    parent.append(part);
    part.append(el("h2", {}, "3-D view"));
    let list = [];
    const anim = view3d(part, run, (time) => list.forEach((u) => u._cdprMark(time)));
    part.append(el("h2", {}, "Time series (seed Figs. 14-17, panels a-f)"), eventList(run));
    list = sixPanels(part, run);
    if (run.summary.tracking) list = list.concat(trackingSection(part, run));
    list.forEach((u) => { u._cdprMark(col(run, "t[s]")[0]); u._cdprSeek = anim.seek; });
    return { destroy() { destroyCharts(list); destroyAnim(anim); part.remove(); } };
  }

  // A tracking run (cdprsim track, docs/tracking.md): its figures and charts of the object,
  // the reference, the gimbal, the view error and the lag.
  function trackingSection(parent, run) {
    const s = run.summary, k = s.tracking, lim = s.limits || {};
    const t = col(run, "t[s]");
    const list3 = (x) => (Array.isArray(x) ? x.map((y) => fmt(y)).join(", ") : "–");
    parent.append(el("h2", {}, "Tracking (cdprsim track)"));
    parent.append(el("div", { class: "cdpr-figs cdpr-tracking" },
      figure("view error max", k.view_error_max, "rad", false, `rms ${fmt(k.view_error_rms)} rad, at t = ${fmt(k.t_view_error_max)} s`),
      figure("lag max", k.lag_max, "m", false, `at t = ${fmt(k.t_lag_max)} s; final ${fmt(k.lag_final)} m`),
      figure("object faster than v_max", k.target_faster_time_s, "s", k.target_faster_time_s > 0, `target speed up to ${fmt(k.target_speed_max)} m/s`),
      figure("reference within limits", k.within_limits ? "yes" : "NO", "", !k.within_limits,
             `v_max ${list3(lim.v_max)} m/s, a_max ${list3(lim.a_max)} m/s², j_max ${list3(lim.j_max)} m/s³`)));
    const grid = el("div", { class: "cdpr-grid" });
    parent.append(grid);
    const bands = eventBands(run), key = "run-" + run.name, list = [];
    const add = (panel, title, yLabel, series) => list.push(makeChart(grid, { panel, title, yLabel, t, series, bands, syncKey: key }));
    const c = (i) => PALETTE[i % PALETTE.length];
    add("track-xy", "object, placement target (dashed) and carrier reference on x and y", "position [m]", [
      { label: "object x", values: col(run, "obj_x[m]"), colour: c(0) },
      { label: "target x", values: col(run, "target_x[m]"), colour: c(0), ref: true },
      { label: "x_ref", values: col(run, "x_ref[m]"), colour: c(1) },
      { label: "object y", values: col(run, "obj_y[m]"), colour: c(2) },
      { label: "target y", values: col(run, "target_y[m]"), colour: c(2), ref: true },
      { label: "y_ref", values: col(run, "y_ref[m]"), colour: c(3) }]);
    add("track-error", "view error (angle between the optical axis and the object) and lag", "view error [rad] / lag [m]", [
      { label: "view error [rad]", values: col(run, "view_error[rad]"), colour: c(4) },
      { label: "lag [m]", values: col(run, "lag[m]"), colour: c(5) }]);
    add("track-gimbal", "gimbal pan and tilt", "angle [rad]", [
      { label: "pan", values: col(run, "pan[rad]"), colour: c(6) },
      { label: "tilt", values: col(run, "tilt[rad]"), colour: c(7) }]);
    return list;
  }

  // ------------------------------------------------------------------------------------------
  // Pages per kind

  function header(data) {
    const runs = data.runs;
    const statuses = data.kind === "sweep"
      ? Object.entries(data.sweep.index.status_counts || {}).filter(([, n]) => n > 0).map(([k]) => k)
      : [...new Set(runs.map((r) => r.summary.status || "–"))];
    const strides = [...new Set(runs.map((r) => r.stride))];
    const head = el("header", { class: "cdpr-header" },
      el("h1", {}, data.title || "cdprsim report"),
      el("div", { class: "cdpr-meta" },
        el("span", { class: "cdpr-badge" }, data.kind),
        el("span", {}, `generator: ${data.generator || "–"}`),
        el("span", { class: statuses.every((s) => s === "completed") ? "cdpr-ok" : "cdpr-warn" }, `status: ${statuses.join(", ")}`),
        el("span", {}, `source: ${data.source_folder || "–"}`),
        el("span", {}, strides.every((k) => k === 1) ? `samples shown: every CSV row (max ${data.max_samples})`
          : `samples shown: 1 in ${strides.join("/")} CSV rows (max ${data.max_samples} per run)`)));
    return head;
  }

  // A run that did not complete says so above its figures (partial results).
  function statusNotice(run) {
    const s = run.summary;
    if (!s.status || s.status === "completed") return null;
    const b = s.blow_up;
    const stop = s.stop && typeof s.stop === "object" ? s.stop : null;   // a robot run's stop
    const detail = b && typeof b === "object" ? ` at t = ${fmt(b.t)} s; last finite position (${(b.position || []).map((x) => fmt(x)).join(", ")}) m`
      : stop ? ` at t = ${fmt(stop.t)} s (${stop.reason})` : "";
    return el("div", { class: "cdpr-notice" }, `${run.name}: status ${s.status}${detail}. The curves end there: these are partial results.`);
  }

  function simulatePage(data) {
    const run = data.runs[0];
    app.append(statusNotice(run) || "");
    app.append(simulateSummary(run));
    runView(app, run);
    yamlSections(run);
  }

  // ------------------------------------------------------------------------------------------
  // robot: a general robot's run (a rigid-body carrier; summary.json "kind": "robot")

  function robotSummary(run) {
    const s = run.summary, g = run.geometry;
    const bounds = Array.isArray(s.tension_bounds) ? s.tension_bounds : [g.min_tension, g.max_tension];
    const [tMin, tMax] = bounds.map(Number);
    const within = typeof s.tension_min === "number" && typeof s.tension_max === "number" &&
      s.tension_min >= tMin && s.tension_max <= tMax;
    const at = (key) => (typeof s["t_" + key] === "number" ? `at t = ${fmt(s["t_" + key])} s` : null);
    const deg = (r) => (typeof r === "number" ? `rad (${fmt(r * 180 / Math.PI, 3)}°)` : "rad");
    const mm = (m) => (typeof m === "number" ? m * 1e3 : m);
    const energy = s.energy || {};
    const wrap = el("section", { class: "cdpr-summary" }, el("h2", {}, "Summary"));
    wrap.append(el("div", { class: "cdpr-figs" },
      figure("status", s.status || "–", "", s.status !== "completed", `${fmt(s.simulated_time_s)} s simulated`),
      figure("position error max (A)", mm(s.position_error_max), "mm", false, at("position_error_max")),
      figure("orientation error max", s.orientation_error_max, deg(s.orientation_error_max), false, at("orientation_error_max")),
      figure("tilt max", s.tilt_max, deg(s.tilt_max), false, at("tilt_max")),
      figure("camera point error max", mm(s.camera_error_max), "mm", false, at("camera_error_max")),
      figure("cable forces", `${fmt(s.tension_min)} … ${fmt(s.tension_max)}`, "N", !within,
             `${within ? "within" : "OUTSIDE"} the bounds [${fmt(tMin)}, ${fmt(tMax)}] N`),
      figure("energy residual max", energy.residual_max_J, "J", false,
             typeof energy.input_J === "number" ? `of ${fmt(energy.input_J)} J put in` : null),
      figure("events (step points)", eventText(s.events), "", eventTotal(s.events) > 0),
      figure("|u| max, |i| max", `${fmt(s.voltage_max)} V, ${fmt(s.current_max)} A`, ""),
      figure("realtime factor", s.realtime_factor, "×", false,
             `${s.dof}-DOF, ${s.cables} cables, ${s.winches} winches`)));
    const units = {
      position_error_max: "m", orientation_error_max: "rad", tilt_max: "rad", camera_error_max: "m",
      voltage_max: "V", current_max: "A", tension_min: "N", tension_max: "N", tension_bounds: "N",
      center_of_mass: "m", simulated_time_s: "s", wall_time_s: "s", "energy.input_J": "J",
      "energy.dissipated_J": "J", "energy.gear_loss_J": "J", "energy.residual_max_J": "J",
    };
    const rows = flatten(s, "", []).map(([k, v]) => [k, v,
      units[k] || (/^t_/.test(k) ? "s" : k.startsWith("events.") || /\.steps$/.test(k) ? "step points" : /\.time_s$/.test(k) ? "s" : "")]);
    wrap.append(el("details", {}, el("summary", {}, "All summary figures"), kvTable(rows)));
    return wrap;
  }

  // |a - b| per sample, in mm, of two column triples.
  function distanceMm(run, a, b) {
    const A = a.map((c) => col(run, c)), B = b.map((c) => col(run, c));
    if (!A.every(Boolean) || !B.every(Boolean)) return null;
    return A[0].map((x, i) => 1e3 * Math.hypot(x - B[0][i], A[1][i] - B[1][i], A[2][i] - B[2][i]));
  }

  function robotPanels(parent, run) {
    const t = col(run, "t[s]");
    const bands = eventBands(run);
    const key = "run-" + run.name;
    const g = run.geometry, s = run.summary;
    const grid = el("div", { class: "cdpr-grid" });
    parent.append(grid);
    const list = [];
    const add = (panel, title, yLabel, series, extra) => list.push(makeChart(grid, { panel, title, yLabel, t, series, bands, syncKey: key, ...(extra || {}) }));
    const colour = (i) => PALETTE[i % PALETTE.length];
    const pairs = (names, unit, label) => names.flatMap((n, i) => [
      { label: label ? label(n) : n, values: col(run, `${n}[${unit}]`), colour: colour(i) },
      { label: (label ? label(n) : n) + " ref", values: col(run, `${n}_ref[${unit}]`), colour: colour(i), ref: true },
    ]);
    const winches = run.columns.map((c) => /^theta_(.+)\[rad\]$/.exec(c)).filter((m) => m && !m[1].startsWith("ref_")).map((m) => m[1]);
    const cables = run.columns.map((c) => /^F_(.+)\[N\]$/.exec(c)).filter(Boolean).map((m) => m[1]);
    const xyz = ["x[m]", "y[m]", "z[m]"], xyzRef = ["x_ref[m]", "y_ref[m]", "z_ref[m]"];
    const cam = ["camera_x[m]", "camera_y[m]", "camera_z[m]"], camRef = ["camera_x_ref[m]", "camera_y_ref[m]", "camera_z_ref[m]"];

    add("position", "carrier point A: reference (dashed) and real", "position [m]", pairs(["x", "y", "z"], "m"));
    add("errors", "position errors: |p − p°| of A, |c − c°| of the camera point", "error [mm]", [
      { label: "|p − p°| (A)", values: distanceMm(run, xyz, xyzRef), colour: colour(0) },
      { label: "|c − c°| (camera point)", values: distanceMm(run, cam, camRef), colour: colour(1) }]);
    add("orientation", "orientation roll, pitch, yaw (R = Rz(yaw) Ry(pitch) Rx(roll))", "angle [rad]",
      ["roll", "pitch", "yaw"].map((n, i) => ({ label: n, values: col(run, `${n}[rad]`), colour: colour(i) })));
    add("tilt", "tilt of the carrier's z axis and the orientation error", "angle [rad]", [
      { label: "tilt", values: col(run, "tilt[rad]"), colour: colour(3) },
      { label: "orientation error", values: col(run, "orientation_error[rad]"), colour: colour(4) }]);
    add("camera", "camera point c (centre of mass): reference (dashed) and real", "position [m]",
      pairs(["camera_x", "camera_y", "camera_z"], "m", (n) => n.replace("camera_", "c_")));
    // the tension bounds as levels; one far above the forces is named at the top edge instead
    const bounds = Array.isArray(s.tension_bounds) ? s.tension_bounds.map(Number) : [Number(g.min_tension) || 0, Number(g.max_tension)];
    const levels = [{ y: bounds[0], label: `t_min ${fmt(bounds[0])} N` }];
    if (Number.isFinite(bounds[1])) levels.push({ y: bounds[1], label: `t_max ${fmt(bounds[1])} N` });
    add("forces", "cable forces and the tension bounds", "force [N]",
      cables.map((c, i) => ({ label: c, values: col(run, `F_${c}[N]`), colour: colour(i) })),
      { levels, range: (u, min, max) => {
        if (min == null || max == null) return [0, 1];
        const hi = Number.isFinite(bounds[1]) && bounds[1] <= 1.5 * max ? Math.max(max, bounds[1]) : max;
        return yRange(u, Math.min(min, bounds[0]), hi);
      } });
    add("winch-angles", "winch angles θ: reference (dashed) and real", "angle [rad]", winches.flatMap((w, i) => [
      { label: `θ ${w}`, values: col(run, `theta_${w}[rad]`), colour: colour(i) },
      { label: `θ ${w} ref`, values: col(run, `theta_ref_${w}[rad]`), colour: colour(i), ref: true }]));
    add("voltages", "winch voltages u", "voltage [V]", winches.map((w, i) => ({ label: `u ${w}`, values: col(run, `u_${w}[V]`), colour: colour(i) })));
    add("currents", "winch currents i", "current [A]", winches.map((w, i) => ({ label: `i ${w}`, values: col(run, `i_${w}[A]`), colour: colour(i) })));
    add("torques", "winch torques M", "torque [N m]", winches.map((w, i) => ({ label: `M ${w}`, values: col(run, `M_${w}[N m]`), colour: colour(i) })));
    // a residual at integration-error level reads in mJ, µJ, nJ or pJ (ticks without exponents)
    const residual = col(run, "energy_residual[J]");
    const peak = residual ? Math.max(...residual.map((x) => Math.abs(x || 0))) : 0;
    const [unit, factor] = [["J", 1], ["mJ", 1e3], ["µJ", 1e6], ["nJ", 1e9], ["pJ", 1e12]]
      .find(([, f], k, all) => peak * f >= 1 || k === all.length - 1 || peak === 0);
    add("energy", "energy residual: stored − (input − dissipated)", `residual [${unit}]`,
      [{ label: `residual [${unit}]`, values: scaled(residual, factor), colour: colour(7) }]);
    observe(list);
    return list;
  }

  function robotPage(data) {
    const run = data.runs[0];
    app.append(statusNotice(run) || "");
    app.append(robotSummary(run));
    const part = el("div", { class: "cdpr-runview" });
    app.append(part);
    part.append(el("h2", {}, "3-D view"));
    let list = [];
    const anim = view3d(part, run, (time) => list.forEach((u) => u._cdprMark(time)));
    part.append(el("h2", {}, "Time series"), eventList(run));
    list = robotPanels(part, run);
    list.forEach((u) => { u._cdprMark(col(run, "t[s]")[0]); u._cdprSeek = anim.seek; });
    yamlSections(run);
  }

  function comparePage(data) {
    const rows = data.comparison.rows;
    const sec = el("section", {}, el("h2", {}, "Comparison"));
    if (data.comparison.case) sec.append(el("p", { class: "cdpr-note" }, `Case: ${data.comparison.case}`));
    const best = (key, f) => Math.min(...rows.filter((r) => r.moment_mapping === "exact").map((r) => f(r[key])));
    const bErr = best("carrier_error_max", (x) => x);
    sec.append(table(["configuration", "mapping", "status", "carrier error max [mm]", "carrier error rms [mm]", "motor error max [rad]", "|u| max [V]", "tension min [N]", "tension max [N]", "events (samples)"],
      rows.map((r) => [
        r.configuration, r.moment_mapping, r.status,
        el("span", { class: r.carrier_error_max === bErr ? "cdpr-best" : "" }, fmt(r.carrier_error_max * 1e3)),
        fmt(r.carrier_error_rms * 1e3), fmt(r.motor_error_max), fmt(r.voltage_max),
        el("span", { class: r.tension_min < 0 ? "cdpr-badval" : "" }, fmt(r.tension_min)), fmt(r.tension_max),
        el("span", { class: eventTotal(r.events) ? "cdpr-badval" : "" }, eventText(r.events)),
      ]), "cdpr-table cdpr-compare"));
    sec.append(el("p", { class: "cdpr-note" }, "Bold: the smallest carrier error among the exact-map runs. Red: a negative tension (slack) or flagged samples. Click a row to show that run in detail below."));
    const compareTable = sec.querySelector(".cdpr-compare");
    app.append(sec);

    // Overlays of q1..q3 (and the carrier error) across configurations, one curve per run.
    const base = data.runs[0];
    const tBase = col(base, "t[s]");
    const mapOf = (r) => r.summary.moment_mapping || (r.name.endsWith("seed_adapted") ? "seed_adapted" : "exact");
    const configOf = (r) => r.summary.model || r.name;
    const configs = [...new Set(data.runs.map(configOf))];
    const ov = el("section", {}, el("h2", {}, "Motor angles across configurations"));
    const toggle = el("div", { class: "cdpr-toggle" }, "show: ",
      ["exact", "seed_adapted", "both"].map((m) => el("label", {}, el("input", { type: "radio", name: "cdpr-map", value: m, checked: m === "exact" }), ` ${m} `)));
    ov.append(toggle, el("p", { class: "cdpr-note" }, "Solid: exact map; dashed: seed_adapted. Colour: configuration. The angles differ because the four routings wind different rope runs."));
    const grid = el("div", { class: "cdpr-grid" });
    ov.append(grid);
    app.append(ov);
    const overlays = [];
    const overlay = (panel, title, yLabel, valuesOf) => {
      const series = data.runs.map((r) => ({
        label: `${configOf(r)}${mapOf(r) === "exact" ? "" : " (seed)"}`,
        values: (() => { const y = valuesOf(r); return y ? resample(col(r, "t[s]"), y, tBase) : null; })(),
        colour: PALETTE[configs.indexOf(configOf(r)) % PALETTE.length],
        ref: mapOf(r) !== "exact",
        show: mapOf(r) === "exact",
      }));
      overlays.push(makeChart(grid, { panel, title, yLabel, t: tBase, series, bands: [], syncKey: "overlay" }));
    };
    ["q1", "q2", "q3"].forEach((q) => overlay(`overlay-${q}`, `${q}: motor ${q.slice(1)} angle θ`, "angle [rad]", (r) => col(r, `${q}[rad]`)));
    overlay("overlay-e", "|p − p°|: carrier error", "error [mm]", (r) => {
      const e = ["ex[m]", "ey[m]", "ez[m]"].map((c) => col(r, c));
      return e.every(Boolean) ? e[0].map((x, i) => 1e3 * Math.hypot(x, e[1][i], e[2][i])) : null;
    });
    observe(overlays);
    toggle.addEventListener("change", (e) => {
      const m = e.target.value;
      for (const u of overlays) data.runs.forEach((r, i) => u.setSeries(i + 1, { show: m === "both" || mapOf(r) === m }));
    });

    // Every run's event intervals, then one run's full view chosen by a selector.
    const evs = el("div", { class: "cdpr-events-all" });
    data.runs.forEach((r) => evs.append(eventList(r, r.name)));
    app.append(el("details", { class: "cdpr-allevents", open: data.runs.some((r) => r.events.length) }, el("summary", {}, "Events of all runs"), evs));

    const pick = el("select", { class: "cdpr-run-select", "aria-label": "run to show" }, data.runs.map((r, i) => el("option", { value: i }, `${r.name} (${mapOf(r)})`)));
    const holder = el("section", { class: "cdpr-run" });
    app.append(el("section", {}, el("h2", {}, "One run in detail"), el("label", {}, "run: ", pick)), holder);
    let view = null;
    const yamlHolder = el("div");
    const showRun = () => {
      if (view) view.destroy();
      holder.textContent = "";
      const run = data.runs[Number(pick.value)];
      holder.append(statusNotice(run) || "", simulateSummary(run, `Summary of ${run.name} (${mapOf(run)})`));
      view = runView(holder, run);
      yamlHolder.textContent = "";
      yamlSections(run, yamlHolder);
      updateStatus();
    };
    pick.addEventListener("change", showRun);
    // a row of the comparison table opens its run (rows name their run folder)
    compareTable.querySelectorAll("tbody tr").forEach((tr, k) => {
      const folder = String(rows[k].folder || "").split(/[\\/]/).pop();
      const i = data.runs.findIndex((r) => r.name === folder);
      if (i < 0) return;
      tr.classList.add("cdpr-clickable");
      tr.addEventListener("click", () => { pick.value = String(i); showRun(); pick.scrollIntoView({ behavior: "smooth", block: "start" }); });
    });
    app.append(yamlHolder);
    showRun();
  }

  // CWU: Figs. 24-29 and the winch animation.
  function cwuPage(data) {
    const run = data.runs[0];
    app.append(statusNotice(run) || "");
    app.append(cwuSummary(run));
    const t = col(run, "t[s]");
    const bands = phaseBands(run).concat(eventBands(run, true));
    app.append(el("h2", {}, "Winch animation"));
    let list = [];
    const anim = winchView(app, run, (time) => list.forEach((u) => u._cdprMark(time)));
    const sec = el("section", {}, el("h2", {}, "Time series (seed Figs. 24-29)"));
    sec.append(phaseKey(run), eventList(run));
    const grid = el("div", { class: "cdpr-grid" });
    sec.append(grid);
    app.append(sec);
    const c = (name, f = 1) => scaled(col(run, name), f);
    const one = (label, values, colour = PALETTE[0]) => ({ label, values, colour });
    const refOf = (label, values, colour = PALETTE[0]) => ({ label: label + " ref", values, colour, ref: true });
    const specs = [
      ["cwu-24a", "Fig. 24a: load position y", "y [m]", [one("y", c("y[m]")), refOf("y", c("y_ref[m]"))]],
      ["cwu-24b", "Fig. 24b: load velocity y'", "y' [m/s]", [one("y'", c("y'[m/s]"))]],
      ["cwu-25a", "Fig. 25a: winch angle θ (winding positive)", "θ [rad]", [one("θ", c("theta[rad]")), refOf("θ", c("theta_ref[rad]"))]],
      ["cwu-25b", "Fig. 25b: winch rate θ'", "θ' [rad/s]", [one("θ'", c("theta'[rad/s]"))]],
      ["cwu-26a", "Fig. 26a: winding radius R", "R [mm]", [one("R", c("R[m]", 1e3))]],
      ["cwu-26b", "Fig. 26b: radius rate R'", "R' [mm/s]", [one("R'", c("R'[m/s]", 1e3))]],
      ["cwu-27a", "Fig. 27a: free rope length l_w (winch to pulley)", "l_w [mm]", [one("l_w", c("l_w[m]", 1e3))]],
      ["cwu-27b", "Fig. 27b: rate l_w'", "l_w' [mm/s]", [one("l_w'", c("l_w'[m/s]", 1e3))]],
      ["cwu-28a", "Fig. 28a: rope angle γ", "γ [rad]", [one("γ", c("gamma[rad]"))]],
      ["cwu-28b", "Fig. 28b: rate γ'", "γ' [rad/s]", [one("γ'", c("gamma'[rad/s]"))]],
      ["cwu-29a", "Fig. 29a: control signal u", "u [V]", [one("u", c("u[V]"))]],
      ["cwu-29b", "Fig. 29b: load torque M (winding sense)", "M [mN m]", [one("M", c("M[N m]", 1e3))]],
    ];
    if (col(run, "c_theta[m]") && col(run, "c_theta[m]").some((x) => x !== 0)) specs.push(["cwu-ctheta", "axial travel c_θ (multi-row winch)", "c_θ [mm]", [one("c_θ", c("c_theta[m]", 1e3))]]);
    specs.push(["cwu-i", "armature current i and rope force F", "i [A], F [N]", [one("i [A]", c("i[A]")), one("F [N]", c("F[N]"), PALETTE[1])]]);
    for (const [panel, title, yLabel, series] of specs) list.push(makeChart(grid, { panel, title, yLabel, t, series, bands, syncKey: "cwu" }));
    list.forEach((u) => { u._cdprMark(t[0]); u._cdprSeek = anim.seek; });
    observe(list);
    yamlSections(run);
  }

  function phaseKey(run) {
    const kinds = [...new Set(phaseList(run).map((p) => p.kind))];
    if (!kinds.length) return el("span");
    return el("p", { class: "cdpr-note" }, "Shaded phases (summary.phases): ", kinds.map((k) => el("span", { class: "cdpr-chip", style: `background:${PHASE_COLOURS[k] || "#777"}` }, k)), " with the layer number.");
  }

  // ------------------------------------------------------------------------------------------
  // CWU winch view (2-D canvas): left, the rig to scale (winch at O, pulley B at (a, b), load on
  // the vertical below B at height y); right, the drum enlarged, turning by theta, with the
  // rope leaving at the tangent point and the current phase.
  //
  // Geometry (include/cdpr/cwu/winch_geometry.hpp): gamma is the direction of the free rope AB;
  // on the tangent branch with sign s (+1 plus, -1 minus) the tangent point A lies at the angle
  // gamma - s pi/2 from O. Winding moves the drum surface at A away from B, i.e. the drum turns
  // by -s theta; a drum-frame angle phi (measured in the sense s from the two-cylinder's smooth
  // junction) sits at the space angle rho0 - s theta + s phi, and A's drum-frame angle is the
  // sector phase psi (con: psi mod 2 pi in [0, pi), smvar: [pi, 2 pi)).

  function winchView(parent, run, onTime) {
    const W = run.winch, P = W.parameters || {};
    const pulley = P.pulley || {};
    const a = Number(pulley.a), b = Number(pulley.b);
    need(Number.isFinite(a) && Number.isFinite(b), "winch.parameters.pulley {a, b} missing");
    const sign = pulley.branch === "plus" ? 1 : -1; // minus is the default (winch_geometry.hpp)
    const t = col(run, "t[s]");
    const y = col(run, "y[m]"), yRef = col(run, "y_ref[m]");
    const theta = col(run, "theta[rad]"), R = col(run, "R[m]"), gamma = col(run, "gamma[rad]");
    need(y && theta && R && gamma, "cwu run lacks y[m], theta[rad], R[m] or gamma[rad]");
    const phase = run.text_columns.phase || null;
    const d = Number(P.rope_diameter) || 0;
    const two = W.type === "two_cylinder";
    const r1 = Number(P.small_radius), r2 = Number(P.large_radius), eps = two ? r2 - r1 : 0;
    const core = Number(P.core_radius || P.small_radius || P.radius) || Math.min(...R) * 0.9;
    const Rmax = Math.max(...R);
    const alpha0 = gamma[0] - sign * Math.PI / 2;
    // absolute sector phase at theta = 0: whole turns of the layers below, then the phase
    const psi0 = two ? 2 * Math.PI * (Number(P.initial_layer) || 0) + (Number(P.initial_phase) || 0) : 0;
    const rho0 = alpha0 - sign * psi0;
    const D = Math.hypot(a, b);

    const box = el("div", { class: "cdpr-anim cdpr-animwinch" });
    const canvas = el("canvas", { class: "cdpr-canvas", "aria-label": "winch, pulley and load" });
    const readout = el("div", { class: "cdpr-readout" });
    box.append(el("div", { class: "cdpr-canvas-wrap" }, canvas, readout));
    parent.append(box);

    // psi (two-cylinder) from theta: psi = psi0 + theta + asin(R/D) - asin(R0/D).
    const psiAt = (i) => psi0 + theta[i] + Math.asin(Math.min(1, R[i] / D)) - Math.asin(Math.min(1, R[0] / D));

    function draw(i) {
      const { ctx, w, h } = fitCanvas(canvas);
      ctx.clearRect(0, 0, w, h);
      ctx.fillStyle = "#fbfbfd"; ctx.fillRect(0, 0, w, h);
      const split = Math.round(w * 0.42);
      const ph = phase ? String(phase[i]) : (run.summary.winch_type || W.type);
      const phKind = ph.split(" ")[0];
      const phColour = PHASE_COLOURS[phKind] || "#444";
      const alpha = gamma[i] - sign * Math.PI / 2;

      // ---- left: the rig to scale --------------------------------------------------------
      const yLo = Math.min(...y, ...(yRef || [])) - 0.06, yHi = Math.max(b, 0) + 0.06;
      const xLo = -0.08, xHi = a + 0.08;
      const sc = Math.min((split - 40) / (xHi - xLo), (h - 50) / (yHi - yLo));
      const ox = 20 + ((split - 40) - sc * (xHi - xLo)) / 2 - sc * xLo, oy = 30 + sc * yHi;
      const X = (x) => ox + sc * x, Y = (v) => oy - sc * v;
      ctx.fillStyle = "#222"; ctx.font = "bold 13px sans-serif"; ctx.fillText("rig (to scale)", 12, 18);
      // ground hatch at the winch axis level
      ctx.strokeStyle = "#c8ccd4"; ctx.lineWidth = 1; ctx.setLineDash([3, 3]);
      ctx.beginPath(); ctx.moveTo(X(xLo), Y(0)); ctx.lineTo(X(xHi), Y(0)); ctx.stroke(); ctx.setLineDash([]);
      // drum (to scale, tiny) and the free rope A -> B
      ctx.fillStyle = "#9aa3b2"; ctx.beginPath(); ctx.arc(X(0), Y(0), Math.max(2, sc * R[i]), 0, 2 * Math.PI); ctx.fill();
      const A = [R[i] * Math.cos(alpha), R[i] * Math.sin(alpha)];
      ctx.strokeStyle = "#333"; ctx.lineWidth = 1.5;
      ctx.beginPath(); ctx.moveTo(X(A[0]), Y(A[1])); ctx.lineTo(X(a), Y(b)); ctx.lineTo(X(a), Y(y[i])); ctx.stroke();
      // pulley B
      ctx.fillStyle = "#fff"; ctx.strokeStyle = "#333"; ctx.beginPath(); ctx.arc(X(a), Y(b), 5, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
      ctx.fillStyle = "#222"; ctx.font = "12px sans-serif"; ctx.fillText("B (pulley)", X(a) - 72, Y(b) - 8); ctx.fillText("O", X(0) - 14, Y(0) + 14);
      // reference height and the load
      if (yRef) {
        ctx.strokeStyle = "#777"; ctx.setLineDash([5, 4]); ctx.beginPath(); ctx.moveTo(X(a) - 26, Y(yRef[i])); ctx.lineTo(X(a) + 26, Y(yRef[i])); ctx.stroke(); ctx.setLineDash([]);
      }
      const lw = 26, lh = 18;
      ctx.fillStyle = "#0b3d91"; ctx.fillRect(X(a) - lw / 2, Y(y[i]), lw, lh);
      ctx.fillStyle = "#222"; ctx.fillText(`load ${fmt(W.load_mass)} kg`, X(a) + 18, Y(y[i]) + 13);
      ctx.fillText(`y = ${y[i].toFixed(4)} m`, X(a) + 18, Y(y[i]) + 28);
      // the lift: start and end heights of the reference, as a ruler beside the rope
      if (yRef) {
        const y0 = yRef[0], y1 = yRef[yRef.length - 1], xr = X(a) - 34;
        ctx.strokeStyle = "#8a93a3"; ctx.lineWidth = 1;
        ctx.beginPath(); ctx.moveTo(xr, Y(y0)); ctx.lineTo(xr, Y(y1)); ctx.stroke();
        ctx.fillStyle = "#5d6677"; ctx.font = "11px sans-serif";
        [[y0, "start"], [y1, "end"]].forEach(([yy, name]) => {
          ctx.beginPath(); ctx.moveTo(xr - 4, Y(yy)); ctx.lineTo(xr + 4, Y(yy)); ctx.stroke();
          const txt = `${name} ${yy.toFixed(3)} m`;
          ctx.fillText(txt, xr - 8 - ctx.measureText(txt).width, Y(yy) + 4);
        });
      }
      // scale bar 0.1 m
      ctx.strokeStyle = "#222"; ctx.lineWidth = 2; ctx.beginPath(); ctx.moveTo(16, h - 14); ctx.lineTo(16 + sc * 0.1, h - 14); ctx.stroke();
      ctx.font = "11px sans-serif"; ctx.fillText("0.1 m", 20 + sc * 0.1, h - 10);
      // separator
      ctx.strokeStyle = "#dde"; ctx.lineWidth = 1; ctx.beginPath(); ctx.moveTo(split, 8); ctx.lineTo(split, h - 8); ctx.stroke();

      // ---- right: the drum enlarged ------------------------------------------------------
      const cw = w - split;
      const ccx = split + cw * 0.42, ccy = h * 0.52;
      const k = Math.min(cw * 0.36, h * 0.40) / (Rmax + d);   // px per metre
      const S = (p) => [ccx + k * p[0], ccy - k * p[1]];
      const rho = rho0 - sign * theta[i];
      const sp = (phi) => rho + sign * phi;   // space angle of a drum-frame angle
      ctx.fillStyle = "#222"; ctx.font = "bold 13px sans-serif";
      ctx.fillText(`drum ×${fmt(k / sc, 2)} (${W.type})`, split + 12, 18);
      // the free rope from A towards B, leaving the detail frame
      const dir = [Math.cos(gamma[i]), Math.sin(gamma[i])];
      const As = S(A);
      ctx.strokeStyle = "#333"; ctx.lineWidth = Math.max(1.5, k * d);
      ctx.beginPath(); ctx.moveTo(As[0], As[1]); ctx.lineTo(As[0] + dir[0] * cw, As[1] - dir[1] * cw); ctx.stroke();
      if (two) drawTwoCylinder(ctx, S, sp, k, i); else drawRound(ctx, S, rho, k, i);
      // current winding circle R (dashed, phase colour), O, and the tangent point A
      ctx.strokeStyle = phColour; ctx.lineWidth = 1.2; ctx.setLineDash([4, 3]);
      ctx.beginPath(); ctx.arc(ccx, ccy, k * R[i], 0, 2 * Math.PI); ctx.stroke(); ctx.setLineDash([]);
      ctx.fillStyle = "#222"; ctx.beginPath(); ctx.arc(ccx, ccy, 2.5, 0, 2 * Math.PI); ctx.fill();
      ctx.fillStyle = phColour; ctx.beginPath(); ctx.arc(As[0], As[1], 4.5, 0, 2 * Math.PI); ctx.fill();
      ctx.fillStyle = "#222"; ctx.font = "12px sans-serif"; ctx.fillText("A", As[0] + 7, As[1] + 14); ctx.fillText("O", ccx - 14, ccy + 14);
      // phase badge
      ctx.font = "bold 18px sans-serif";
      const tw = ctx.measureText(ph).width;
      ctx.fillStyle = phColour; ctx.fillRect(w - tw - 30, 10, tw + 20, 28);
      ctx.fillStyle = "#fff"; ctx.fillText(ph, w - tw - 20, 31);
      ctx.fillStyle = "#222"; ctx.font = "12px sans-serif";
      const lines = [`θ = ${theta[i].toFixed(3)} rad`, `R = ${(R[i] * 1e3).toFixed(3)} mm`, `γ = ${gamma[i].toFixed(4)} rad`];
      lines.forEach((s, j) => ctx.fillText(s, w - 150, 58 + 16 * j));
      readout.textContent = `phase ${ph}; θ = ${theta[i].toFixed(3)} rad, R = ${(R[i] * 1e3).toFixed(3)} mm, y = ${y[i].toFixed(4)} m` + (yRef ? `, y − y° = ${((y[i] - yRef[i]) * 1e3).toFixed(3)} mm` : "");
    }

    // Two-cylinder profile: body 1 arc (O, r1) over phi in [0, pi], body 2 arc (O2, r2) over
    // [pi, 2 pi] with O2 at eps along phi = 0; the wound layers follow the same profile offset
    // by d/2 + n d; the current layer is drawn up to A.
    function drawTwoCylinder(ctx, S, sp, k, i) {
      const O2 = [eps * Math.cos(sp(0)), eps * Math.sin(sp(0))];
      const profilePath = (off, phiFrom, phiTo) => {
        const pts = [];
        const n = 96;
        for (let j = 0; j <= n; j++) {
          const phi = phiFrom + (phiTo - phiFrom) * j / n;
          const m = ((phi % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI);
          const onBody2 = m >= Math.PI - 1e-12 || (phi >= 2 * Math.PI - 1e-12 && m < 1e-9);
          const c = onBody2 ? O2 : [0, 0], r = (onBody2 ? r2 : r1) + off;
          pts.push(S([c[0] + r * Math.cos(sp(phi)), c[1] + r * Math.sin(sp(phi))]));
        }
        return pts;
      };
      const stroke = (pts) => { ctx.beginPath(); pts.forEach((p, j) => (j ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1]))); ctx.stroke(); };
      // drum body
      ctx.fillStyle = "#d9dde5"; ctx.strokeStyle = "#5a6270"; ctx.lineWidth = 1.5;
      const body = profilePath(0, 0, 2 * Math.PI);
      ctx.beginPath(); body.forEach((p, j) => (j ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1]))); ctx.closePath(); ctx.fill(); ctx.stroke();
      // wound rope: complete layers, then the current one from its start to A
      const psi = psiAt(i);
      const layer = Math.max(0, Math.floor(psi / (2 * Math.PI)));
      ctx.lineWidth = Math.max(1.2, k * d * 0.9);
      for (let n = 0; n < layer; n++) { ctx.strokeStyle = n % 2 ? "#b08d57" : "#c9a66b"; stroke(profilePath(d / 2 + n * d, 0, 2 * Math.PI)); }
      ctx.strokeStyle = layer % 2 ? "#b08d57" : "#c9a66b";
      stroke(profilePath(d / 2 + layer * d, 0, psi - 2 * Math.PI * layer));
      // the step E (where body 2 ends on the larger radius) and the smooth junction
      const e0 = S([O2[0] + r2 * Math.cos(sp(0)), O2[1] + r2 * Math.sin(sp(0))]);
      ctx.fillStyle = "#222"; ctx.font = "bold 12px sans-serif"; ctx.fillText("E", e0[0] + 5 * Math.cos(sp(0)), e0[1] - 5 * Math.sin(sp(0)));
      // sector key: con on body 1, smvar on body 2 (drum-frame halves)
      ctx.lineWidth = 4;
      ctx.strokeStyle = hexAlpha(PHASE_COLOURS.con, 0.55); stroke(profilePath(-0.35 * r1, 0.04, Math.PI - 0.04));
      ctx.strokeStyle = hexAlpha(PHASE_COLOURS.smvar, 0.55); stroke(profilePath(-0.35 * r1, Math.PI + 0.04, 2 * Math.PI - 0.04));
      ctx.font = "bold 11px sans-serif";
      [["con", Math.PI / 2, PHASE_COLOURS.con], ["smvar", 1.5 * Math.PI, PHASE_COLOURS.smvar]].forEach(([name, phi, c]) => {
        const p = S([0.5 * r1 * Math.cos(sp(phi)), 0.5 * r1 * Math.sin(sp(phi))]);
        ctx.fillStyle = c; ctx.fillText(name, p[0] - ctx.measureText(name).width / 2, p[1] + 4);
      });
    }

    // Round drums (constant, standard, spiral, multi-row): core and a spoke marker for the
    // rotation; the wound rope as a ring from the core to the current R.
    function drawRound(ctx, S, rho, k, i) {
      const c = S([0, 0]);
      ctx.fillStyle = "#d9dde5"; ctx.strokeStyle = "#5a6270"; ctx.lineWidth = 1.5;
      ctx.beginPath(); ctx.arc(c[0], c[1], k * core, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
      if (R[i] - core > 1e-9) {
        ctx.strokeStyle = "#c9a66b"; ctx.lineWidth = Math.max(1.5, k * (R[i] - core) * 2 - 1);
        ctx.beginPath(); ctx.arc(c[0], c[1], k * (R[i] + core) / 2, 0, 2 * Math.PI); ctx.stroke();
      }
      for (let j = 0; j < 3; j++) {
        const ang = rho + j * 2 * Math.PI / 3;
        ctx.strokeStyle = j ? "#8c94a3" : "#b2182b"; ctx.lineWidth = j ? 1.5 : 3;
        ctx.beginPath(); ctx.moveTo(c[0], c[1]); ctx.lineTo(c[0] + 0.85 * k * core * Math.cos(ang), c[1] - 0.85 * k * core * Math.sin(ang)); ctx.stroke();
      }
    }

    new ResizeObserver(() => draw(Number(box.querySelector(".cdpr-time")?.value || 0))).observe(canvas);
    const ctl = animControls(box, { n: t.length, t, draw }, onTime);
    box.append(el("p", { class: "cdpr-note cdpr-hint" },
      "Left: winch O, pulley B at (a, b) = (" + fmt(a) + ", " + fmt(b) + ") m and the load on the vertical below B, to scale. " +
      "Right: the drum enlarged; the dashed circle is the current winding radius R, A the tangent point of the free rope. " +
      (two ? `Two-cylinder: con while A is on the concentric half (r = ${fmt(r1 * 1e3)} mm), smvar on ` +
             `the offset half (r = ${fmt(r2 * 1e3)} mm); E is the step.`
           : "The red spoke shows the drum's rotation.")));
    const an = { box, stop: ctl.stop, seek: ctl.seek };
    anims.push(an);
    return an;
  }

  // ------------------------------------------------------------------------------------------
  // Texts: model and scenario YAML, licences

  function yamlSections(run, target) {
    const into = target || app;
    const sec = el("section", { class: "cdpr-texts" }, el("h2", {}, "Inputs"));
    if (run.model_yaml) sec.append(el("details", {}, el("summary", {}, `Model file (${run.summary.model || "model"})`), el("pre", {}, run.model_yaml)));
    if (run.scenario_yaml) sec.append(el("details", {}, el("summary", {}, `Scenario file (${run.summary.scenario || run.name})`), el("pre", {}, run.scenario_yaml)));
    into.append(sec);
  }

  function licences() {
    const node = document.getElementById("cdpr-licenses");
    const text = node ? node.textContent.replace(/<\\\//g, "</") : "";
    return el("section", { class: "cdpr-texts" }, el("details", {}, el("summary", {}, "Licences of the inlined libraries"), el("pre", {}, text || "(none given)")));
  }

  function updateStatus() {
    if (window.cdprReport) Object.assign(window.cdprReport, { plots: charts.length, animations: anims.length });
  }

  function showError(e) {
    const msg = e instanceof ReportError || e instanceof SyntaxError ? e.message : String(e && e.stack || e);
    app.textContent = "";
    app.append(el("div", { class: "cdpr-error", role: "alert" },
      el("h1", {}, "This report cannot be drawn"),
      el("p", {}, msg),
      el("p", {}, "The embedded data (script#cdpr-data) does not follow docs/report-format.md (format cdprsim-report/1). Re-create the file with `cdprsim report DIR`.")));
    window.cdprReport = { ready: false, error: msg, kind: null, plots: 0, animations: 0 };
  }

  // ------------------------------------------------------------------------------------------
  // sweep: a parameter study's table (docs/sweep.md): sortable table, parameter-metric
  // scatter plots, a parallel-coordinate plot, links to the kept runs' reports

  const isNum = (v) => typeof v === "number" && Number.isFinite(v);

  // what a study's runs are, by index.json's study.base_kind (a simulate base says its model kind)
  const SWEEP_BASES = { cwu: "CWU winch runs", choose: "actuator choices", workspace: "workspace grids" };

  function sweepSummary(w) {
    const ix = w.index, st = ix.study || {};
    const counts = Object.entries(ix.status_counts || {}).filter(([, n]) => n > 0).map(([k, n]) => `${n} ${k}`).join(", ");
    return el("section", { class: "cdpr-summary" },
      el("p", {}, `Study ${st.name} on ${st.base_file} (${SWEEP_BASES[st.base_kind] || (st.model_kind === "robot" ? "general robot" : "3-DOF point mass")}), ` +
        `${st.design} design, ${ix.runs} runs${ix.complete ? "" : " (incomplete)"}: ${counts || "none"}. ` +
        `Parameters: ${w.parameters.join(", ")}. Metrics: ${w.metrics.join(", ")}.`),
      el("p", {}, "Every run has its row, whatever its status; failed runs have empty metric cells and say why in `message`. " +
        "Click a column header to sort; the kept runs link to their own reports."));
  }

  function sweepTable(w) {
    const kept = new Map(w.kept.map((k) => [k.run, k.report]));
    const statusCol = w.columns.indexOf("status");
    const table = el("table", { class: "cdpr-table cdpr-sweep-table" });
    const tbody = el("tbody");
    let order = { col: 0, dir: 1 };
    const cell = (v) => (v == null ? "" : isNum(v) ? fmt(v, 5) : String(v));
    function fill() {
      const rows = w.rows.slice().sort((a, b) => {
        const x = a[order.col], y = b[order.col];
        if (x == null && y == null) return 0;
        if (x == null) return 1;   // empty cells last either way
        if (y == null) return -1;
        const c = isNum(x) && isNum(y) ? x - y : String(x).localeCompare(String(y));
        return c * order.dir || a[0] - b[0];
      });
      tbody.textContent = "";
      for (const r of rows) {
        const tr = el("tr", { class: "cdpr-sweep-row" + (r[statusCol] === "completed" ? "" : " cdpr-warn"), "data-run": r[0] });
        r.forEach((v, k) => {
          const link = k === 0 && kept.has(r[0]) ? el("a", { href: kept.get(r[0]), class: "cdpr-kept" }, cell(v)) : cell(v);
          tr.append(el("td", { title: v == null ? "" : String(v) }, link));
        });
        tbody.append(tr);
      }
    }
    const head = el("tr");
    w.columns.forEach((c, k) => {
      head.append(el("th", {
        class: "cdpr-sortable", "data-col": k, title: "sort by " + c,
        onclick: () => {
          order = { col: k, dir: order.col === k ? -order.dir : 1 };
          head.querySelectorAll("th").forEach((th) => th.removeAttribute("data-sorted"));
          head.children[k].setAttribute("data-sorted", order.dir > 0 ? "asc" : "desc");
          fill();
        },
      }, c));
    });
    table.append(el("thead", {}, head), tbody);
    fill();
    return el("section", {}, el("h2", {}, "Results table"), el("div", { class: "cdpr-table-wrap" }, table));
  }

  // The numeric columns among the parameters and metrics (a column with a number in some row).
  function numericColumns(w, names) {
    return names.filter((c) => { const k = w.columns.indexOf(c); return w.rows.some((r) => isNum(r[k])); });
  }

  // One scatter plot: metric against parameter, a point per completed run.
  function scatter(parent, w, px, my) {
    const kx = w.columns.indexOf(px), ky = w.columns.indexOf(my);
    const pts = w.rows.filter((r) => isNum(r[kx]) && isNum(r[ky])).map((r) => [r[kx], r[ky]]).sort((a, b) => a[0] - b[0]);
    const box = el("figure", { class: "cdpr-plot cdpr-scatter", "data-panel": `${px} / ${my}` });
    box.append(el("figcaption", {}, `${my} against ${px}`));
    const holder = el("div", { class: "cdpr-plot-body" });
    box.append(holder);
    parent.append(box);
    const opts = {
      width: 380, height: 250,
      scales: { x: { time: false }, y: { range: yRange } },
      legend: { show: false },
      series: [{ label: px }, { label: my, stroke: PALETTE[0], fill: PALETTE[0], paths: () => null, points: { show: true, size: 7, fill: PALETTE[0] } }],
      axes: [
        { label: px, labelSize: 18, size: 36, grid: { stroke: "#ececec" }, values: (u, v) => ticks(v) },
        { label: my, labelSize: 18, size: 64, grid: { stroke: "#ececec" }, values: (u, v) => ticks(v) },
      ],
    };
    charts.push(new uPlot(opts, [pts.map((p) => p[0]), pts.map((p) => p[1])], holder));
  }

  // Parallel coordinates (Inselberg 1985): one vertical axis per parameter and metric, scaled to
  // its range; one line per completed run, coloured by the first metric.
  function parallelPlot(w, names, colourBy) {
    const NS = "http://www.w3.org/2000/svg";
    const svgEl = (tag, attrs) => { const e = document.createElementNS(NS, tag); for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v); return e; };
    const W = Math.max(600, 150 * names.length), H = 320, top = 30, bottom = 40, left = 60, right = 60;
    const svg = svgEl("svg", { width: W, height: H, class: "cdpr-parallel", role: "img", "aria-label": "parallel coordinates" });
    const cols = names.map((c) => w.columns.indexOf(c));
    const range = cols.map((k) => {
      const v = w.rows.map((r) => r[k]).filter(isNum);
      const lo = Math.min(...v), hi = Math.max(...v);
      return [lo, hi > lo ? hi : lo + 1];
    });
    const xs = names.map((_, i) => left + (names.length > 1 ? (i * (W - left - right)) / (names.length - 1) : 0));
    const y = (i, v) => top + (1 - (v - range[i][0]) / (range[i][1] - range[i][0])) * (H - top - bottom);
    const rgb = (f) => {
      const t = Math.min(1, Math.max(0, f)) * (RAMP.length - 1), i = Math.min(RAMP.length - 2, Math.floor(t)), a = t - i;
      return `rgb(${RAMP[i].map((c, j) => Math.round(c + a * (RAMP[i + 1][j] - c))).join(",")})`;
    };
    for (const r of w.rows) {
      if (!cols.every((k) => isNum(r[k]))) continue;
      const d = cols.map((k, i) => `${i ? "L" : "M"}${xs[i].toFixed(1)},${y(i, r[k]).toFixed(1)}`).join(" ");
      const ci = Math.min(colourBy, cols.length - 1);
      const f = (r[cols[ci]] - range[ci][0]) / (range[ci][1] - range[ci][0]);
      const line = svgEl("path", { d, fill: "none", stroke: rgb(f), "stroke-width": 1.5, "stroke-opacity": 0.8, class: "cdpr-pc-line", "data-run": r[0] });
      const title = document.createElementNS(NS, "title");
      title.textContent = `run ${r[0]}`;
      line.append(title);
      svg.append(line);
    }
    names.forEach((c, i) => {
      svg.append(svgEl("line", { x1: xs[i], x2: xs[i], y1: top, y2: H - bottom, stroke: "#444", "stroke-width": 1 }));
      const label = svgEl("text", { x: xs[i], y: H - bottom + 18, "text-anchor": "middle", "font-size": 12 });
      label.textContent = c;
      svg.append(label);
      for (const [v, yy] of [[range[i][1], top - 8], [range[i][0], H - bottom + 32]]) {
        const t = svgEl("text", { x: xs[i], y: yy, "text-anchor": "middle", "font-size": 11, fill: "#555" });
        t.textContent = fmt(v, 4);
        svg.append(t);
      }
    });
    return el("section", {}, el("h2", {}, "Parallel coordinates (parameters, then metrics; colour: " + (names[Math.min(colourBy, names.length - 1)] || "–") + ")"), svg);
  }

  function sweepPage(data) {
    const w = data.sweep;
    app.append(sweepSummary(w));
    app.append(sweepTable(w));
    const ps = numericColumns(w, w.parameters), ms = numericColumns(w, w.metrics);
    if (ps.length && ms.length) {
      const grid = el("div", { class: "cdpr-scatter-grid" });
      app.append(el("section", {}, el("h2", {}, "Metrics against parameters (completed runs)"), grid));
      for (const m of ms) for (const p of ps) scatter(grid, w, p, m);
    }
    if (ps.length + ms.length >= 2) app.append(parallelPlot(w, ps.concat(ms), ms.length ? ps.length : 0));
    if (w.kept.length) {
      app.append(el("section", {}, el("h2", {}, "Kept runs"),
        el("ul", {}, w.kept.map((k) => el("li", {}, el("a", { href: k.report, class: "cdpr-kept" }, `run ${k.run}`), ` (${k.dir})`)))));
    }
    const sec = el("section", { class: "cdpr-texts" });
    sec.append(el("details", {}, el("summary", {}, "Study file"), el("pre", {}, w.study_yaml || "")));
    app.append(sec);
  }

  function main() {
    const node = document.getElementById("cdpr-data");
    need(node, "no <script id=\"cdpr-data\"> element in the file");
    let data;
    try { data = JSON.parse(node.textContent); } catch (e) { throw new ReportError("DATA is not valid JSON: " + e.message); }
    need(typeof uPlot === "function", "uPlot is not loaded (the inlined uPlot.iife.min.js is missing)");
    validate(data);
    document.title = data.title || document.title;
    app.textContent = "";
    app.classList.add("cdpr-report");
    app.append(header(data));
    if (data.kind === "simulate") simulatePage(data);
    else if (data.kind === "compare") comparePage(data);
    else if (data.kind === "robot") robotPage(data);
    else if (data.kind === "sweep") sweepPage(data);
    else cwuPage(data);
    app.append(licences());
    app.append(el("footer", { class: "cdpr-footer" }, `${data.generator || "cdprsim"} · ${data.format} · ${data.kind === "sweep" ? data.sweep.rows.length : data.runs.length} run(s)`));
    // Ready once the browser has laid out and painted the first frame.
    requestAnimationFrame(() => setTimeout(() => {
      window.cdprReport = { ready: true, kind: data.kind, plots: charts.length, animations: anims.length };
    }, 0));
  }

  try { main(); } catch (e) { showError(e); }
})();
