// boomsim web app: the kept designs side by side (designs.js keeps them): a table of their mass
// properties, last throws and verdicts, their planforms drawn over each other, and their last
// tracks for app.js's flight plots; and what of a design is kept (compact enough for the
// browser's storage). A pure view: designs.js owns the list and the actions. User
// text only ever as textContent; in plotly's text (which reads tags) as look-alike characters.
"use strict";

(() => {
  const $ = (sel, root = document) => root.querySelector(sel);
  const nice = (v, digits) => window.boomsimNice(v, digits);
  const COLORS = ["#d81b60", "#00897b", "#f4511e", "#5e35b1", "#7cb342", "#3949ab", "#8d6e63", "#fdd835",
    "#00acc1", "#6d4c41", "#c0ca33", "#546e7a"];
  const color = (i) => COLORS[i % COLORS.length];
  const plotText = (text) => text.replace(/</g, "‹").replace(/>/g, "›").replace(/&/g, "＆");
  const mm = (v) => (typeof v === "number" ? nice(v * 1000, 3) : "—");

  function verdictText(v) {
    if (!v) return "not assessed";
    const rate = typeof v.catch_rate === "number" ? `, ${nice(100 * v.catch_rate, 3)} % of ${nice(v.n)} caught` : "";
    return `${v.returned ? "comes back" : "does not come back"}${rate}`;
  }

  function flightText(f) {
    if (!f) return "not flown";
    const s = f.summary;
    return `${window.boomsimVerdict(s)} after ${nice(s.flight_time_s, 3)} s`;
  }

  const p = (d) => d.props || {};

  // [label with its unit, the value of one design]
  const ROWS = [
    ["model", (d) => String(d.snapshot.form["model.name"] || "—")],
    ["arms / blades", (d) => String(p(d).arms ?? p(d).blades ?? "—")],
    ["mass [g]", (d) => mm(p(d).mass_kg)],
    ["added masses [g]", (d) => mm(p(d).added_mass_kg)],
    ["span [mm]", (d) => (p(d).span_m !== undefined ? mm(p(d).span_m)
      : typeof p(d).radius_m === "number" ? `R ${mm(p(d).radius_m)}` : "—")],
    ["centre of mass [mm]", (d) => (Array.isArray(p(d).com_m) ? `(${mm(p(d).com_m[0])}, ${mm(p(d).com_m[1])})` : "—")],
    ["I_zz [kg m²]", (d) => nice(p(d).i_zz, 3)],
    ["I_xx [kg m²]", (d) => nice(p(d).i_xx, 3)],
    ["I_yy [kg m²]", (d) => nice(p(d).i_yy, 3)],
    ["last throw", (d) => flightText(d.flight)],
    ["max range [m]", (d) => nice(d.flight && d.flight.summary.max_range_m, 3)],
    ["launch angle θ [deg]", (d) => {
      const t = Number(d.snapshot.form["throw.launch_angle_deg"]);
      return Number.isFinite(t) ? `${nice(t, 3)} (layover ${window.boomsimLayover(t)})` : "—";
    }],
    ["last verdict", (d) => verdictText(d.verdict)],
  ];

  function button(text, title, className, onClick) {
    const node = Object.assign(document.createElement("button"), { type: "button", textContent: text, title, className });
    node.addEventListener("click", onClick);
    return node;
  }

  // The table: a column per design, its name editable in the header. `on`: load(i), remove(i),
  // rename(i, input).
  function render(designs, on) {
    $("#designs-box").hidden = designs.length === 0;
    const table = $("#designs-table");
    table.replaceChildren();
    const head = table.createTHead().insertRow();
    head.append(Object.assign(document.createElement("th"), { textContent: "design" }));
    designs.forEach((d, i) => {
      const th = document.createElement("th");
      const name = Object.assign(document.createElement("input"), { type: "text", value: d.name, title: "rename", className: "design-name" });
      name.setAttribute("aria-label", `name of kept design ${i + 1}`);
      name.style.borderColor = color(i);
      name.addEventListener("change", () => on.rename(i, name));
      th.append(name);
      head.append(th);
    });
    const body = table.createTBody();
    for (const [label, value] of ROWS) {
      const row = body.insertRow();
      row.dataset.key = label;
      row.insertCell().textContent = label;
      for (const d of designs) row.insertCell().textContent = value(d);
    }
    const actions = body.insertRow();
    actions.insertCell();
    designs.forEach((d, i) => actions.insertCell().append(
      button("load", `load "${d.name}" into the editor`, "design-load", () => on.load(i)),
      button("remove", `forget "${d.name}"`, "design-remove", () => on.remove(i))));
    draw(designs);
  }

  // The planforms over each other, each with its centre of mass.
  function draw(designs) {
    if (!designs.length || typeof Plotly === "undefined") return;
    const traces = [];
    designs.forEach((d, i) => {
      const rings = p(d).outline || [];
      const x = [], y = [];
      for (const ring of rings) {
        if (!ring.length) continue;
        x.push(...ring.map((q) => q[0] * 1000), ring[0][0] * 1000, null); // mm, as the CLI draws
        y.push(...ring.map((q) => q[1] * 1000), ring[0][1] * 1000, null);
      }
      const c = color(i);
      traces.push({ type: "scatter", mode: "lines", name: plotText(d.name) + (rings.length ? "" : " (radial blades: no drawing)"),
        x, y, fill: "toself", fillcolor: `${c}1f`, line: { color: c, width: 2 }, hoverinfo: "name" });
      if (Array.isArray(p(d).com_m)) {
        traces.push({ type: "scatter", mode: "markers", name: `${plotText(d.name)}: centre of mass`, showlegend: false,
          x: [p(d).com_m[0] * 1000], y: [p(d).com_m[1] * 1000], hoverinfo: "name",
          marker: { symbol: "circle-cross-open", size: 12, color: c, line: { width: 2 } } });
      }
    });
    Plotly.react("plot-designs", traces, {
      title: { text: "Kept planforms, seen from the top (right-handed)", font: { size: 13 } },
      legend: { orientation: "h", x: 0, y: -0.2, yanchor: "top", font: { size: 10 } },
      margin: { l: 50, r: 10, t: 36, b: 90 },
      xaxis: { title: { text: "body x [mm], seen from the top" }, zeroline: false },
      yaxis: { title: { text: "body y [mm]" }, scaleanchor: "x", zeroline: false },
    }, { responsive: true, displaylogo: false });
  }

  // The last tracks, for app.js's plots (dotted, in each design's colour).
  function flights(designs) {
    return designs.map((d, i) => ({ d, i })).filter(({ d }) => d.flight)
      .map(({ d, i }) => ({ name: `kept: ${plotText(d.name)}`, data: d.flight, color: color(i), dash: "dot" }));
  }

  // --- what a kept design keeps: its report and its flight, small enough to store ----------------

  const round = (v, step) => (Number.isFinite(v) ? Math.round(v / step) / Math.round(1 / step) : null);

  // Every k-th point, so that at most `most` are kept (the last always).
  function thin(list, most) {
    const k = Math.max(1, Math.ceil(list.length / most));
    return list.filter((_, i) => i % k === 0 || i === list.length - 1);
  }

  // The planform report's mass properties, its outline (or each arm's edges) at 0.1 mm.
  function fromReport(r) {
    const i = r.inertia_kgm2;
    const rings = r.outline_m || r.arms.map((a) => [...a.leading_edge_m, ...[...a.trailing_edge_m].reverse()]);
    return {
      mass_kg: r.mass_kg, span_m: r.span_m, area_m2: r.area_m2, com_m: r.com_m, arms: r.arms.length,
      i_xx: i[0][0], i_yy: i[1][1], i_zz: i[2][2], i_xy: i[0][1], added_mass_kg: r.added_mass_kg || 0,
      outline: rings.slice(0, 64).map((ring) => thin(ring, 400).map((p) => [round(p[0], 1e-4), round(p[1], 1e-4)])),
    };
  }

  // At most 300 samples of the path, at 1 mm.
  function compactFlight(f) {
    const t = f.trajectory;
    const keep = thin(t.t_s.map((_, i) => i), 300);
    const pick = (key, step) => keep.map((i) => (t[key][i] === null ? null : round(t[key][i], step)));
    return { summary: f.summary, message: f.message || "", warnings: [],
      trajectory: { t_s: pick("t_s", 1e-3), x_m: pick("x_m", 1e-3), y_m: pick("y_m", 1e-3), z_m: pick("z_m", 1e-3), theta_deg: pick("theta_deg", 1e-2) } };
  }

  window.boomsimCompare = { render, flights, fromReport, compactFlight };
})();
