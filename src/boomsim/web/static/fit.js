// boomsim web app, the fit panel: drop a measured track, choose the free values, POST /api/fit,
// draw the fit over the track with the numbers and their error bars. Separate from app.js; it
// uses app.js's readForm() (the config in the form) when it is there. User text is only ever
// set as textContent, never as HTML.
"use strict";

const FIT_KEYS = [
  ["throw.speed_mps", true], ["throw.spin_hz", true], ["throw.launch_angle_deg", true],
  ["throw.elevation_deg", false], ["throw.disc_aoa_deg", false],
  ["throw.release_height_m", false], ["section.k0", false], ["section.cd0", false],
  ["frame.t0_s", false],
];
const fitState = { csv: null, name: null, result: null };
const fit$ = (sel) => document.querySelector(sel);

function fitStatus(text, isError = false) {
  const box = fit$("#fit-status");
  box.textContent = text;
  box.classList.toggle("error", isError);
}

function fitFreeBoxes() {
  const box = fit$("#fit-free");
  for (const [key, on] of FIT_KEYS) {
    const label = document.createElement("label");
    label.className = "toggle";
    const input = document.createElement("input");
    input.type = "checkbox";
    input.value = key;
    input.checked = on;
    label.append(input, ` ${key} `);
    box.append(label);
  }
}

function fitLoadFile(file) {
  if (!file) return;
  const limit = 2 * 1024 * 1024;
  if (file.size > limit) {
    fitStatus(`${file.name}: ${file.size} bytes, over the ${limit} bytes this page sends`, true);
    return;
  }
  const reader = new FileReader();
  reader.onload = () => {
    fitState.csv = String(reader.result);
    fitState.name = file.name;
    const lines = fitState.csv.split("\n").filter((l) => l.trim() && !l.startsWith("#"));
    fit$("#fit-track-info").textContent = `${file.name}: ${Math.max(lines.length - 1, 0)} samples`;
    fit$("#fit-run").disabled = false;
    fitStatus("track loaded: choose the free values and press Fit");
  };
  reader.onerror = () => fitStatus(`${file.name}: cannot be read`, true);
  reader.readAsText(file);
}

function fitRequest() {
  const free = [...document.querySelectorAll("#fit-free input:checked")].map((i) => i.value);
  const body = { track_csv: fitState.csv, free, loss: fit$("#fit-loss").value };
  if (fit$("#fit-frame").value === "throw") body.frame = "throw";
  if (typeof readForm === "function") body.config = readForm();
  return body;
}

async function fitRun() {
  fit$("#fit-run").disabled = true;
  fitStatus("fitting… (many flights)");
  try {
    const response = await fetch("/api/fit", {
      method: "POST", headers: { "Content-Type": "application/json" },
      body: JSON.stringify(fitRequest()),
    });
    const data = await response.json();
    if (!response.ok) {
      const detail = Array.isArray(data.detail) ? data.detail.map((d) => d.msg).join("; ") : "";
      fitStatus(`not fitted: ${detail || `HTTP ${response.status}`}`, true);
      return;
    }
    fitState.result = data;
    fitDraw(data);
    fit$("#fit-toml").disabled = false;
    fitStatus(data.message, !data.success);  // the verdict: converged and within the noise
  } catch (error) {
    fitStatus(`not fitted: ${error}`, true);
  } finally {
    fit$("#fit-run").disabled = false;
  }
}

function fitNumber(value, digits = 5) {
  return value === null || value === undefined ? "not determined" : window.boomsimNice(Number(value), digits);
}

function fitTable(data) {
  const body = fit$("#fit-table tbody");
  body.replaceChildren();
  const head = document.createElement("tr");
  for (const text of ["key", "fitted", "± 1σ"]) {
    const th = document.createElement("th");
    th.textContent = text;
    head.append(th);
  }
  body.append(head);
  const rows = Object.entries(data.fitted).map(([k, v]) => [k, fitNumber(v), fitNumber(data.stderr[k], 2)]);
  const angle = rows.findIndex(([k]) => k === "throw.launch_angle_deg"); // the thrower's layover beside it
  if (angle >= 0) rows.splice(angle + 1, 0, ["layover 90° − θ [deg]", window.boomsimLayover(data.fitted["throw.launch_angle_deg"]), ""]);
  rows.push(["RMS residual [m]", fitNumber(data.rms_m, 3), ""]);
  rows.push(["samples / dof", `${data.n_points} / ${data.dof}`, ""]);
  for (const row of rows) {
    const tr = document.createElement("tr");
    for (const text of row) {
      const td = document.createElement("td");
      td.textContent = text;
      tr.append(td);
    }
    body.append(tr);
  }
  const list = fit$("#fit-warnings");
  list.replaceChildren();
  for (const text of data.warnings) {
    const li = document.createElement("li");
    li.textContent = text;
    list.append(li);
  }
}

function fitDraw(data) {
  fitTable(data);
  if (typeof Plotly === "undefined") return;
  const measured = { x: data.track.x_m, y: data.track.y_m, mode: "markers", name: "measured",
    marker: { size: 4, color: "#333" } };
  const fitted = { x: data.path.x_m, y: data.path.y_m, mode: "lines", name: "fitted",
    line: { color: "#1f6feb" } };
  Plotly.react("fit-plot-top", [measured, fitted], {
    title: { text: "Measured and fitted (top view, track frame)" },
    xaxis: { title: { text: "x [m]" } }, yaxis: { title: { text: "y [m]" }, scaleanchor: "x" },
    margin: { t: 40, r: 10 },
  }, { responsive: true });
  const names = ["x", "y", "z"];
  const residuals = data.residuals_m.map((r, i) => ({ x: data.track.t_s, y: r, mode: "markers",
    name: `${names[i]} fitted − measured`, marker: { size: 3 } }));
  Plotly.react("fit-plot-residuals", residuals, {
    title: { text: "Residuals [m]" }, xaxis: { title: { text: "t_s [s]" } },
    margin: { t: 40, r: 10 },
  }, { responsive: true });
}

function fitDownload() {
  if (!fitState.result) return;
  const blob = new Blob([fitState.result.toml], { type: "application/toml" });
  const link = document.createElement("a");
  link.href = URL.createObjectURL(blob);
  link.download = "fitted.toml";
  link.click();
  setTimeout(() => URL.revokeObjectURL(link.href), 1000);
}

function fitStart() {
  if (!fit$("#fit-section")) return;
  fitFreeBoxes();
  const drop = fit$("#fit-drop");
  drop.addEventListener("dragover", (event) => { event.preventDefault(); drop.classList.add("over"); });
  drop.addEventListener("dragleave", () => drop.classList.remove("over"));
  drop.addEventListener("drop", (event) => {
    event.preventDefault();
    drop.classList.remove("over");
    fitLoadFile(event.dataTransfer.files[0]);
  });
  fit$("#fit-file").addEventListener("change", (event) => fitLoadFile(event.target.files[0]));
  fit$("#fit-run").addEventListener("click", fitRun);
  fit$("#fit-toml").addEventListener("click", fitDownload);
}

document.addEventListener("DOMContentLoaded", fitStart);
