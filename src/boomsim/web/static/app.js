// boomsim web app: the form is generated from the server's config schema (GET /api/schema);
// every value goes to the server as typed, and the server's validation messages are shown next
// to their fields. Plain JavaScript, no build step.
"use strict";

// Fields shown open; the others of each table sit under "more".
const PRIMARY = {
  boomerang: ["preset", "blades", "radius_m", "chord_m", "mass_kg"],
  section: ["name", "cl0_plus", "cla_plus_per_rad", "k0", "k_alpha"],
  air: ["wind_mps"],
  throw: ["speed_mps", "spin_hz", "launch_angle_deg", "heading_deg", "handedness"],
  model: ["name", "elements_per_blade"],
  solver: [],
};
const COLORS = ["#1f6feb", "#9aa3b2"]; // this flight, the kept one

const state = { schema: null, defaults: {}, presets: [], sections: [], limits: {},
  current: null, previous: null };
const $ = (sel, root = document) => root.querySelector(sel);

// Other scripts (planform.js) own parts of the config: each pushes an editor onto
// window.boomsimEditors before this one starts, with any of: owned (dotted keys the form leaves
// to it), init(page), read(config) (changes the config read from the form), fill(config) and
// drew(flight).
const editors = () => window.boomsimEditors || [];
const owned = () => new Set(editors().flatMap((e) => e.owned || []));
function tellEditors(hook, ...args) {
  for (const editor of editors()) if (editor[hook]) editor[hook](...args);
}

// --- talking to the server ----------------------------------------------------------------------

async function api(method, path, body, asText = false) {
  const init = { method, headers: {} };
  if (body !== undefined) {
    init.headers["Content-Type"] = asText ? "text/plain" : "application/json";
    init.body = asText ? body : JSON.stringify(body);
  }
  const { response, tries } = await fetchRetrying(path, init);
  const type = response.headers.get("Content-Type") || "";
  const data = type.includes("json") ? await response.json() : await response.text();
  return { ok: response.ok, status: response.status, data, tries };
}

// HTTP 429 (the server's simulation slots are all taken): wait and try again, a bounded number
// of times. The wait doubles from try to try (0.5 s, 1 s, 2 s), is never shorter than the
// server's Retry-After, and is capped so that the page never sits silent for long.
const RETRY = { tries: 4, firstDelayMs: 500, maxDelayMs: 4000 };

function retryDelayMs(response, attempt) {
  const header = Number.parseFloat(response.headers.get("Retry-After"));
  const asked = Number.isFinite(header) && header > 0 ? header * 1000 : 0;
  return Math.min(Math.max(asked, RETRY.firstDelayMs * 2 ** (attempt - 1)), RETRY.maxDelayMs);
}

function showRetry(attempt, delayMs) {
  const seconds = (delayMs / 1000).toFixed(1);
  setStatus(`busy, retrying (try ${attempt + 1} of ${RETRY.tries} in ${seconds} s)…`);
}

async function fetchRetrying(path, init) {
  for (let attempt = 1; ; attempt++) {
    const response = await fetch(path, init);
    if (response.status !== 429 || attempt >= RETRY.tries) return { response, tries: attempt };
    const delayMs = retryDelayMs(response, attempt);
    showRetry(attempt, delayMs);
    await new Promise((done) => setTimeout(done, delayMs));
  }
}

function errorText(result) {
  if (result.status === 429) {
    return `the server is busy with other simulations (tried ${result.tries} times); `
      + "try again in a minute";
  }
  const detail = result.data && result.data.detail;
  if (Array.isArray(detail)) return detail.map((d) => d.msg).join("; ");
  return `HTTP ${result.status}: ${typeof detail === "string" ? detail : "request failed"}`;
}

function setStatus(text, isError = false) {
  const box = $("#status");
  box.textContent = text;
  box.classList.toggle("error", isError);
}

// --- the form -------------------------------------------------------------------------------

function resolve(node) {
  if (node && node.$ref) return state.schema.$defs[node.$ref.split("/").pop()];
  return node;
}

// One field's kind: {kind, nullable, min, max, ...} from its JSON schema.
function describe(prop) {
  let base = prop;
  let nullable = false;
  if (prop.anyOf) {
    nullable = prop.anyOf.some((p) => p.type === "null");
    base = prop.anyOf.find((p) => p.type !== "null") || {};
  }
  if (base.enum) return { kind: "enum", options: base.enum, nullable };
  if (base.type === "boolean") return { kind: "bool", nullable };
  if (base.type === "array") return { kind: "vector", size: (base.prefixItems || []).length || 3 };
  if (base.type === "number" || base.type === "integer") {
    return { kind: "number", integer: base.type === "integer", nullable,
      min: base.minimum ?? base.exclusiveMinimum, minOpen: base.exclusiveMinimum !== undefined,
      max: base.maximum ?? base.exclusiveMaximum, maxOpen: base.exclusiveMaximum !== undefined };
  }
  return { kind: "text", nullable };
}

function rangeText(d) {
  if (d.kind !== "number" || (d.min === undefined && d.max === undefined)) return "";
  const lo = d.min === undefined ? "(-inf" : (d.minOpen ? "(" : "[") + d.min;
  const hi = d.max === undefined ? "inf)" : d.max + (d.maxOpen ? ")" : "]");
  return ` ${lo}, ${hi}`;
}

function makeInput(key, d, id) {
  if (key === "boomerang.preset") {
    const select = document.createElement("select");
    select.add(new Option("(none)", ""));
    for (const p of state.presets) select.add(new Option(p.name, p.name));
    select.title = state.presets.map((p) => `${p.name}: ${p.description}`).join("\n");
    select.addEventListener("change", () => applyPreset(select.value));
    return select;
  }
  if (d.kind === "enum") {
    const select = document.createElement("select");
    if (d.nullable) select.add(new Option("(default)", ""));
    for (const option of d.options) select.add(new Option(option, option));
    return select;
  }
  const input = document.createElement("input");
  if (d.kind === "bool") {
    input.type = "checkbox";
    return input;
  }
  input.type = "text"; // sent as typed: the server, not the browser, says what is wrong
  if (d.kind === "number") input.inputMode = d.integer ? "numeric" : "decimal";
  if (d.nullable) input.placeholder = "default";
  if (key === "section.name") {
    input.setAttribute("list", "section-names");
    input.placeholder = "none: the constants below";
  }
  input.id = id;
  return input;
}

function buildField(table, name, prop) {
  const key = `${table}.${name}`;
  const d = describe(prop);
  const row = document.createElement("div");
  row.className = "field";
  const id = `f-${table}-${name}`;
  const label = document.createElement("label");
  label.htmlFor = id;
  label.textContent = name;
  label.title = key;
  const inputs = document.createElement("div");
  inputs.className = "inputs";
  if (d.kind === "vector") {
    for (let i = 0; i < d.size; i++) {
      const input = document.createElement("input");
      input.type = "text";
      input.inputMode = "decimal";
      input.dataset.key = key;
      input.dataset.index = String(i);
      input.dataset.kind = "vector";
      input.title = `${key}[${"xyz"[i] || i}]`;
      if (i === 0) input.id = id;
      inputs.append(input);
    }
  } else {
    const input = makeInput(key, d, id);
    input.id = id;
    input.dataset.key = key;
    input.dataset.kind = d.kind;
    if (d.nullable) input.dataset.nullable = "1";
    inputs.append(input);
  }
  const hint = document.createElement("div");
  hint.className = "hint";
  hint.textContent = (prop.description || "") + rangeText(d);
  const error = document.createElement("div");
  error.className = "field-error";
  error.dataset.errorFor = key;
  row.append(label, inputs, hint, error);
  return row;
}

function buildForm() {
  const root = $("#form-fields");
  root.replaceChildren();
  for (const [table, ref] of Object.entries(state.schema.properties)) {
    const def = resolve(ref);
    const set = document.createElement("fieldset");
    set.dataset.table = table;
    const legend = document.createElement("legend");
    legend.textContent = table;
    legend.title = def.description || "";
    const tableError = document.createElement("div");
    tableError.className = "field-error";
    tableError.dataset.errorFor = table;
    set.append(legend, tableError);
    const more = document.createElement("details");
    more.className = "more";
    const summary = document.createElement("summary");
    summary.textContent = "more";
    more.append(summary);
    const primary = PRIMARY[table] || [];
    const mine = (name) => !owned().has(`${table}.${name}`);
    for (const name of primary) {
      if (def.properties[name] && mine(name)) set.append(buildField(table, name, def.properties[name]));
    }
    for (const [name, prop] of Object.entries(def.properties)) {
      if (!primary.includes(name) && mine(name)) more.append(buildField(table, name, prop));
    }
    if (more.children.length > 1) set.append(more);
    root.append(set);
  }
  const list = document.createElement("datalist");
  list.id = "section-names";
  for (const name of state.sections) list.append(new Option(name));
  root.append(list);
}

// A typed text as JSON: a number when it reads as one, else the text itself (the server says why
// it is wrong). Nothing is dropped or clamped here.
function parseNumber(text) {
  const trimmed = text.trim();
  return trimmed !== "" && Number.isFinite(Number(trimmed)) ? Number(trimmed) : text;
}

function readForm() {
  const config = {};
  for (const el of document.querySelectorAll("#form-fields [data-key]")) {
    const [table, name] = el.dataset.key.split(".");
    const values = (config[table] ??= {});
    const kind = el.dataset.kind;
    if (kind === "vector") {
      (values[name] ??= [])[Number(el.dataset.index)] = parseNumber(el.value);
    } else if (kind === "bool") {
      values[name] = el.checked;
    } else if (el.dataset.nullable && el.value.trim() === "") {
      continue; // optional and blank: the default
    } else if (el.dataset.key === "boomerang.preset" && el.value === "") {
      continue;
    } else {
      values[name] = kind === "number" ? parseNumber(el.value) : el.value;
    }
  }
  tellEditors("read", config);
  return config;
}

// Set one form field from its table's value (a vector field takes its own item).
function setField(el, value) {
  if (el.dataset.kind === "vector") value = (value || [])[Number(el.dataset.index)];
  if (el.dataset.kind === "bool") el.checked = Boolean(value);
  else el.value = value === undefined || value === null ? "" : String(value);
}

function fillForm(config) {
  // A preset's config leaves out what the preset derives (blades, radius, chord, pitch, and its
  // mass and thickness unless given): those fields take the preset's values, not blanks.
  const presetName = (config.boomerang || {}).preset;
  const preset = presetName ? state.presets.find((p) => p.name === presetName) : undefined;
  const derived = (preset && preset.boomerang) || {};
  for (const el of document.querySelectorAll("#form-fields [data-key]")) {
    const [table, name] = el.dataset.key.split(".");
    let value = (config[table] || {})[name];
    if (value === undefined && table === "boomerang") value = derived[name];
    setField(el, value);
  }
  clearErrors();
  tellEditors("fill", config);
}

function applyPreset(name) {
  const preset = state.presets.find((p) => p.name === name);
  if (!preset || !preset.boomerang) return;
  for (const [field, value] of Object.entries(preset.boomerang)) {
    const el = $(`#form-fields [data-key="boomerang.${field}"]`);
    if (el) el.value = String(value);
  }
  setStatus(`preset ${name}: ${preset.description}`);
}

function clearErrors() {
  for (const el of document.querySelectorAll(".field-error")) el.textContent = "";
  for (const el of document.querySelectorAll(".invalid")) el.classList.remove("invalid");
}

// Put each server message next to its field (by dotted key), else its table, else the status.
function showErrors(detail) {
  clearErrors();
  const loose = [];
  for (const { loc, msg } of detail || []) {
    const key = String(loc);
    const box = $(`[data-error-for="${CSS.escape(key)}"]`) ||
      $(`[data-error-for="${CSS.escape(key.split(".")[0])}"]`);
    if (!box) {
      loose.push(msg);
      continue;
    }
    box.textContent = box.textContent ? `${box.textContent}; ${msg}` : msg;
    for (const input of document.querySelectorAll(`[data-key="${CSS.escape(key)}"]`)) {
      input.classList.add("invalid");
    }
    const more = box.closest("details");
    if (more) more.open = true;
  }
  return loose;
}

// --- actions --------------------------------------------------------------------------------

function busy(on) {
  for (const id of ["throw", "tune", "known-throw", "download-csv"]) $(`#${id}`).disabled = on;
}

async function throwIt() {
  busy(true);
  setStatus("flying…");
  try {
    const result = await api("POST", "/api/fly", readForm());
    if (!result.ok) {
      const loose = result.status === 422 ? showErrors(result.data.detail) : [];
      setStatus(result.status === 422 && !loose.length
        ? "not thrown: fix the fields marked in red" : `not thrown: ${loose.join("; ") || errorText(result)}`, true);
      return;
    }
    clearErrors();
    state.previous = $("#compare").checked ? state.current : null;
    state.current = result.data;
    draw();
    const s = result.data.summary;
    setStatus(`${window.boomsimVerdict(s)} after ${s.flight_time_s.toFixed(2)} s (${s.model} model)`);
  } catch (error) {
    setStatus(`not thrown: ${error}`, true);
  } finally {
    busy(false);
  }
}

// The preset in the boomerang box whose known returning throw the Known return button flies
// (GET /api/presets' known_throw), or a sentence saying why there is none.
function knownReturn() {
  const planform = window.boomsimPlanform;
  if (planform && planform.active()) {
    return { why: "the known return is a preset's: untick the planform editor's \"fly these arms\" and choose the preset in the boomerang box" };
  }
  const select = $('#form-fields [data-key="boomerang.preset"]');
  const name = select ? select.value : "";
  const known = state.presets.filter((p) => p.known_throw).map((p) => p.name).join(", ");
  const preset = state.presets.find((p) => p.name === name);
  if (!preset || !preset.known_throw) {
    return { why: `${name ? `preset ${name} has no known return` : "no preset chosen"}: choose one that has (${known})` };
  }
  return { preset };
}

// The tables a known return sets: known_throw gives only its changes from the defaults, so these
// start from the defaults (an option left from an earlier return or edit would fly another throw).
const KNOWN_RETURN_TABLES = ["throw", "model", "section"];

// Fill the form with the preset's known return (its throw, and the model and section it returns
// with, on the defaults) and fly it: what boomsim fly --preset NAME --known-throw flies.
async function flyKnownThrow() {
  const { preset, why } = knownReturn();
  if (!preset) {
    setStatus(`not thrown: ${why}`, true);
    return;
  }
  for (const el of document.querySelectorAll("#form-fields [data-key]")) {
    const [table, name] = el.dataset.key.split(".");
    if (KNOWN_RETURN_TABLES.includes(table)) setField(el, (state.defaults[table] || {})[name]);
  }
  for (const [key, value] of Object.entries(preset.known_throw)) {
    const el = $(`#form-fields [data-key="${CSS.escape(key)}"]`);
    if (!el) continue;
    setField(el, value);
    el.dispatchEvent(new Event("change")); // the model switch follows model.name
  }
  await throwIt();
  if (!$("#status").classList.contains("error")) setStatus(`known return of ${preset.name}: ${$("#status").textContent}`);
}

async function tune() {
  busy(true);
  setStatus("tuning the launch… (many flights)");
  try {
    const result = await api("POST", "/api/tune", { config: readForm() });
    if (!result.ok) {
      const loose = result.status === 422 ? showErrors(result.data.detail) : [];
      setStatus(`not tuned: ${loose.join("; ") || errorText(result)}`, true);
      return;
    }
    const tuned = result.data;
    if (tuned.config) fillForm(tuned.config);
    else {
      for (const [key, value] of Object.entries(tuned.values || {})) {
        const el = $(`#form-fields [data-key="${CSS.escape(key)}"]`);
        if (el) el.value = String(value);
      }
    }
    const found = Object.entries(tuned.values || {})
      .map(([k, v]) => `${k} = ${typeof v === "number" ? window.boomsimNice(v, 4) : v}`
        + (k === "throw.launch_angle_deg" ? ` (layover ${window.boomsimLayover(v)})` : "")).join(", ");
    busy(false);
    await throwIt();
    setStatus(`${tuned.success ? "tuned" : "tuner did not converge"}: ${found}. ${tuned.message}`,
      !tuned.success);
  } catch (error) {
    setStatus(`not tuned: ${error}`, true);
  } finally {
    busy(false);
  }
}

function saveBlob(blob, filename) {
  const link = document.createElement("a");
  link.href = URL.createObjectURL(blob);
  link.download = filename;
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(link.href), 1000);
}

async function download(path, config, filename, type) {
  const result = await api("POST", path, config);
  if (!result.ok) {
    const loose = result.status === 422 ? showErrors(result.data.detail) : [];
    setStatus(`no download: ${loose.join("; ") || errorText(result)}`, true);
    return;
  }
  saveBlob(new Blob([result.data], { type }), filename);
}

// A binary download (the GIF): the answer is read as a blob, never as text.
async function downloadBinary(path, config, filename) {
  setStatus(`drawing ${filename}…`);
  const init = {
    method: "POST",
    headers: { "Content-Type": "application/json" },
    body: JSON.stringify(config),
  };
  const { response } = await fetchRetrying(path, init);
  if (!response.ok) {
    const type = response.headers.get("Content-Type") || "";
    const data = type.includes("json") ? await response.json() : await response.text();
    const result = { ok: false, status: response.status, data };
    const loose = response.status === 422 ? showErrors(data.detail) : [];
    setStatus(`no download: ${loose.join("; ") || errorText(result)}`, true);
    return;
  }
  saveBlob(await response.blob(), filename);
  setStatus(`${filename} downloaded`);
}

async function loadToml() {
  const box = $("#toml-error");
  box.textContent = "";
  const file = $("#toml-file").files[0];
  const text = file ? await file.text() : $("#toml-text").value;
  const result = await api("POST", "/api/toml", text, true);
  if (!result.ok) {
    box.textContent = errorText(result);
    return;
  }
  fillForm(result.data.config);
  setStatus("config loaded: press Throw");
}

// --- plots ----------------------------------------------------------------------------------

function flights() {
  const list = [];
  if (state.current) list.push({ name: "this throw", data: state.current, color: COLORS[0] });
  if (state.previous) list.push({ name: "previous", data: state.previous, color: COLORS[1], dash: "dash" });
  for (const editor of editors()) if (editor.flights) list.push(...editor.flights()); // kept designs
  return list;
}

// True proportions in x and y (the thrower's ground), z a little taller when the flight is low.
function aspect(all) {
  const span = (key) => {
    const values = all.flatMap((f) => f.data.trajectory[key]).filter((v) => v !== null);
    return Math.max(Math.max(...values, 0) - Math.min(...values, 0), 1e-6);
  };
  const [x, y, z] = [span("x_m"), span("y_m"), span("z_m")];
  const big = Math.max(x, y);
  return { x: x / big, y: y / big, z: Math.max(z / big, 0.3) };
}

// The top view as the CLI draws it (boomsim.plotting.flight.plot_ground_track): seen from above
// with the thrower facing up the page, x (along the throw) up, y (to the thrower's left) to the
// left. advise.js draws its tracks through these too.
const TOP = {
  xy: (t) => ({ x: t.y_m, y: t.x_m }),
  xaxis: { title: { text: "y: to the thrower's left [m]" }, autorange: "reversed", zeroline: true },
  yaxis: { title: { text: "x: along the throw [m]" }, scaleanchor: "x", zeroline: true },
  title: "Top view (thrower facing up the page)",
};

function draw() {
  const all = flights();
  if (!all.length) return;
  const thrower = { name: "thrower", showlegend: false, hoverinfo: "name",
    marker: { symbol: "diamond", size: 6, color: "#c62828" } };
  const path3d = all.map((f) => ({ type: "scatter3d", mode: "lines", name: f.name,
    x: f.data.trajectory.x_m, y: f.data.trajectory.y_m, z: f.data.trajectory.z_m,
    line: { color: f.color, width: 5, dash: f.dash || "solid" } }));
  path3d.push({ ...thrower, type: "scatter3d", mode: "markers", x: [0], y: [0], z: [0] });
  Plotly.react("plot-3d", path3d, { title: { text: "Flight path (drag to turn)" },
    margin: { l: 0, r: 0, t: 40, b: 0 }, legend: { x: 0, y: 0.95 },
    scene: { aspectmode: "manual", aspectratio: aspect(all), camera: { eye: { x: -1.15, y: -1.35, z: 0.8 } },
      xaxis: { title: { text: "x [m]" } },
      yaxis: { title: { text: "y [m]" } }, zaxis: { title: { text: "z [m]" } } } },
  { responsive: true, displaylogo: false });

  const top = all.map((f) => ({ type: "scatter", mode: "lines", name: f.name,
    ...TOP.xy(f.data.trajectory), line: { color: f.color, dash: f.dash || "solid" } }));
  top.push({ ...thrower, type: "scatter", mode: "markers+text", x: [0], y: [0],
    text: ["thrower"], textposition: "bottom right",
    marker: { symbol: "star", size: 14, color: "#c62828" } });
  Plotly.react("plot-top", top, { title: { text: TOP.title }, showlegend: false,
    margin: { l: 50, r: 10, t: 40, b: 40 }, xaxis: TOP.xaxis, yaxis: TOP.yaxis },
  { responsive: true, displaylogo: false });

  const theta = all.map((f) => ({ type: "scatter", mode: "lines", name: f.name,
    x: f.data.trajectory.t_s, y: f.data.trajectory.theta_deg,
    line: { color: f.color, dash: f.dash || "solid" } }));
  Plotly.react("plot-theta", theta, { title: { text: "Disc angle θ (the thrower's layover is 90° − θ)" }, showlegend: false,
    margin: { l: 50, r: 10, t: 40, b: 40 }, xaxis: { title: { text: "t [s]" } },
    yaxis: { title: { text: "θ [deg] (90 = vertical disc)" } } },
  { responsive: true, displaylogo: false });

  drawSummary(all);
  tellEditors("drew", state.current);
}

function cell(value, key = "") {
  if (value === null || value === undefined) return "—";
  if (typeof value === "number") {
    const text = window.boomsimNice(value, 4); // no 1e-19, no -0 (readable.js)
    return key.startsWith("theta_") ? `${text} (layover ${window.boomsimLayover(value)})` : text;
  }
  return String(value);
}

function drawSummary(all) {
  const table = $("#summary");
  table.replaceChildren();
  const head = table.createTHead().insertRow();
  for (const text of ["key", ...all.map((f) => f.name)]) {
    const th = document.createElement("th");
    th.textContent = text;
    head.append(th);
  }
  const body = table.createTBody();
  for (const key of Object.keys(all[0].data.summary)) {
    const row = body.insertRow();
    row.dataset.key = key;
    const name = row.insertCell();
    name.textContent = window.boomsimLabel(key); // "flight time [s]" (readable.js)
    name.title = key;
    for (const f of all) row.insertCell().textContent = cell(f.data.summary[key], key);
  }
  const current = all[0].data;
  $("#flight-message").textContent = [current.message, ...current.warnings].join(" ");
}

// --- start ----------------------------------------------------------------------------------

async function start() {
  if (typeof Plotly === "undefined") {
    setStatus("plotly.js did not load: install the web extra (pip install 'boomsim[web]')", true);
    return;
  }
  const [schema, defaults, presets, limits] = await Promise.all(
    ["/api/schema", "/api/defaults", "/api/presets", "/api/limits"].map((p) => api("GET", p)));
  state.schema = schema.data;
  state.defaults = defaults.data;
  state.presets = presets.data.presets || [];
  state.sections = presets.data.sections || [];
  state.limits = limits.data;
  buildForm();
  for (const editor of editors()) {
    if (editor.init) await editor.init({ api, errorText, setStatus, showErrors, clearErrors, readForm, fillForm, throwIt, draw, state, downloadBinary, saveBlob, top: TOP });
  }
  fillForm(state.defaults);
  $("#tune").disabled = !state.limits.tune_available;
  if (!state.limits.tune_available) $("#tune").title = "the tuner is not available in this boomsim";
  $("#throw").addEventListener("click", throwIt);
  $("#tune").addEventListener("click", tune);
  $("#known-throw").addEventListener("click", flyKnownThrow);
  $("#config-form").addEventListener("submit", (event) => { event.preventDefault(); throwIt(); });
  $("#reset").addEventListener("click", () => fillForm(state.defaults));
  $("#download-toml").addEventListener("click", () =>
    download("/api/config.toml", readForm(), "boomsim.toml", "application/toml"));
  $("#download-csv").addEventListener("click", () =>
    download("/api/flight.csv", state.current ? state.current.config : readForm(), "flight.csv", "text/csv"));
  $("#download-gif").addEventListener("click", () =>
    downloadBinary("/api/animation.gif", state.current ? state.current.config : readForm(), "flight.gif"));
  $("#load-toml").addEventListener("click", loadToml);
  document.body.dataset.ready = "1";
  setStatus("ready: press Throw");
}

start().catch((error) => setStatus(`could not start: ${error}`, true));
