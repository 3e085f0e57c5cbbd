// boomsim web app: the disc's attitude along a 6-DOF flight, drawn in the 3-D plot
// as a ring perpendicular to the disc normal, with play, pause and a scrub slider. It plugs into app.js through
// window.boomsimEditors (see planform.js); user text is only ever set as textContent.
"use strict";

(() => {
  const $ = (sel, root = document) => root.querySelector(sel);
  const fmt = (v, digits = 4) => window.boomsimNice(v, digits); // readable.js: no -0
  const anim = { frames: [], index: 0, timer: null, traces: [], scale: 1 };

  // --- the disc's attitude along the flight ---------------------------------------------------

  function frames(flight) {
    const att = flight && flight.attitude;
    if (!att) return [];
    const tr = flight.trajectory;
    return att.index.map((k, i) => ({ t: att.t_s[i], n: att.normal_t[i], p: [tr.x_m[k], tr.y_m[k], tr.z_m[k]], theta: tr.theta_deg[k] }));
  }

  function discShape(frame) {
    const [nx, ny, nz] = frame.n;
    // e1 ⟂ n, horizontal where it can be; e2 = n × e1.
    let e1 = [ny, -nx, 0];
    let len = Math.hypot(...e1);
    if (len < 1e-6) { e1 = [1, 0, 0]; len = 1; }
    e1 = e1.map((v) => v / len);
    const e2 = [ny * e1[2] - nz * e1[1], nz * e1[0] - nx * e1[2], nx * e1[1] - ny * e1[0]];
    const r = anim.scale;
    const ringPts = { x: [], y: [], z: [] };
    for (let k = 0; k <= 32; k++) {
      const a = (2 * Math.PI * k) / 32;
      for (const [axis, j] of [["x", 0], ["y", 1], ["z", 2]]) {
        ringPts[axis].push(frame.p[j] + r * (Math.cos(a) * e1[j] + Math.sin(a) * e2[j]));
      }
    }
    const tip = frame.n.map((v, j) => frame.p[j] + 1.2 * r * v);
    return { ring: ringPts, normal: { x: [frame.p[0], tip[0]], y: [frame.p[1], tip[1]], z: [frame.p[2], tip[2]] } };
  }

  function showFrame(i) {
    if (!anim.frames.length) return;
    anim.index = Math.max(0, Math.min(i, anim.frames.length - 1));
    const frame = anim.frames[anim.index];
    const shape = discShape(frame);
    Plotly.restyle("plot-3d", {
      x: [shape.ring.x, shape.normal.x, [frame.p[0]]],
      y: [shape.ring.y, shape.normal.y, [frame.p[1]]],
      z: [shape.ring.z, shape.normal.z, [frame.p[2]]],
    }, anim.traces);
    $("#anim-scrub").value = String(anim.index);
    $("#anim-time").textContent = `t = ${frame.t.toFixed(2)} s · θ = ${fmt(frame.theta, 3)}°`;
  }

  function pause() {
    clearInterval(anim.timer);
    anim.timer = null;
    $("#anim-play").disabled = false;
    $("#anim-pause").disabled = true;
  }

  function play() {
    if (!anim.frames.length || anim.timer) return;
    if (anim.index >= anim.frames.length - 1) anim.index = 0;
    const dt = anim.frames.length > 1 ? anim.frames[1].t - anim.frames[0].t : 0.04;
    const step = Math.max(1, Math.round(0.04 / Math.max(dt, 1e-3))); // about real time
    $("#anim-play").disabled = true;
    $("#anim-pause").disabled = false;
    anim.timer = setInterval(() => {
      if (anim.index >= anim.frames.length - 1) { pause(); return; }
      showFrame(anim.index + step);
    }, 40);
  }

  function drew(flight) {
    pause();
    anim.frames = frames(flight);
    const bar = $("#anim");
    bar.hidden = anim.frames.length === 0;
    $("#anim-note").textContent = flight && !anim.frames.length ? "the disc's attitude: 6-DOF flights only" : "";
    if (!anim.frames.length) return;
    const tr = flight.trajectory;
    const extent = Math.max(...["x_m", "y_m", "z_m"].map((k) => {
      const v = tr[k].filter((x) => x !== null);
      return Math.max(...v) - Math.min(...v);
    }), 1);
    anim.scale = 0.05 * extent; // the disc enlarged to be seen at the scale of the flight
    const plot = $("#plot-3d");
    const first = plot.data.length;
    Plotly.addTraces("plot-3d", [
      { type: "scatter3d", mode: "lines", name: "disc (enlarged)", x: [], y: [], z: [], line: { color: "#ef6c00", width: 6 } },
      { type: "scatter3d", mode: "lines", name: "disc normal", x: [], y: [], z: [], line: { color: "#c62828", width: 4 }, showlegend: false },
      { type: "scatter3d", mode: "markers", name: "boomerang", x: [], y: [], z: [], marker: { size: 3, color: "#000" }, showlegend: false },
    ]);
    anim.traces = [first, first + 1, first + 2];
    const scrub = $("#anim-scrub");
    scrub.max = String(anim.frames.length - 1);
    showFrame(0);
  }

  (window.boomsimEditors ??= []).push({
    init() {
      $("#anim-play").addEventListener("click", play);
      $("#anim-pause").addEventListener("click", pause);
      $("#anim-scrub").addEventListener("input", (event) => { pause(); showFrame(Number(event.target.value)); });
    },
    drew,
  });
})();
