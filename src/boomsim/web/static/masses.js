// boomsim web app: the added masses' editor ([[boomerang.masses]]: coins, lead, tip weights), a
// row per mass. They live in planform.js's table (window.boomsimPlanform), so that they are
// drawn, enter the mass properties and fly with the arms; with the form's radial blades they are
// sent with the form's boomerang. The page checks nothing itself: the server's message, naming
// the field and its allowed range, is shown under the rows. User text only ever as textContent.
"use strict";

(() => {
  const $ = (sel, root = document) => root.querySelector(sel);
  const MAX = 32; // boomsim's MAX_MASSES
  const FIELDS = ["mass_kg", "position_m", "position_m[0]", "position_m[1]", "position_m[2]", "label"];
  let page = null; // app.js's helpers (init)
  const planform = () => window.boomsimPlanform;
  const ms = { timer: null, seq: 0 };

  function el(tag, props = {}, ...children) {
    const node = Object.assign(document.createElement(tag), props);
    node.append(...children);
    return node;
  }

  function parseValue(text) {
    const t = String(text).trim();
    return t !== "" && Number.isFinite(Number(t)) ? Number(t) : t;
  }

  const shown = (v) => (v === undefined || v === null ? "" : String(v));

  function input(i, name, value, hint) {
    const key = name === "label" || name === "mass_kg" ? name : `position_m[${"xyz".indexOf(name)}]`;
    const node = el("input", { type: "text", value: shown(value), title: `boomerang.masses[${i}].${key}: ${hint}` });
    node.dataset.name = name;
    node.dataset.key = `boomerang.masses[${i}].${key}`;
    node.inputMode = name === "label" ? "text" : "decimal";
    node.addEventListener("input", changed);
    return node;
  }

  function render() {
    const list = planform() ? planform().masses() : [];
    const body = $("#ms-table tbody");
    body.replaceChildren();
    const errors = $("#ms-errors");
    errors.replaceChildren();
    list.forEach((m, i) => {
      const mass = m && typeof m === "object" ? m : {};
      const p = Array.isArray(mass.position_m) ? mass.position_m : [];
      const row = body.insertRow();
      row.dataset.mass = String(i);
      row.insertCell().append(input(i, "mass_kg", mass.mass_kg, "its mass [kg], (0, 1]"));
      ["x", "y", "z"].forEach((axis, k) => row.insertCell().append(input(i, axis, p[k], `${axis} from the reference point, body axes [m], [-1, 1]`)));
      row.insertCell().append(input(i, "label", mass.label, "what it is (at most 80 characters)"));
      const remove = el("button", { type: "button", textContent: "×", title: `remove mass ${i + 1}`, className: "pf-remove" });
      remove.addEventListener("click", () => removeMass(i));
      row.insertCell().append(remove);
      for (const key of ["", ...FIELDS.map((f) => `.${f}`)]) {
        const loc = `boomerang.masses[${i}]${key}`;
        const box = el("div", { className: "field-error" });
        box.dataset.errorFor = loc;
        box.dataset.pfErrorFor = loc;
        errors.append(box);
      }
    });
    const whole = el("div", { className: "field-error" });
    whole.dataset.errorFor = whole.dataset.pfErrorFor = "boomerang.masses";
    errors.append(whole);
    $("#ms-table").hidden = list.length === 0;
    $("#ms-add").disabled = list.length >= MAX;
  }

  // The masses as typed: a blank coordinate is 0, a blank z leaves the mass in the plane.
  function readRows() {
    return [...document.querySelectorAll("#ms-table tbody tr")].map((row) => {
      const text = (name) => row.querySelector(`[data-name="${name}"]`).value.trim();
      const mass = {};
      if (text("mass_kg") !== "") mass.mass_kg = parseValue(text("mass_kg"));
      const xyz = ["x", "y", "z"].map(text);
      mass.position_m = xyz.slice(0, xyz[2] === "" ? 2 : 3).map((t) => (t === "" ? 0 : parseValue(t)));
      if (text("label") !== "") mass.label = text("label");
      return mass;
    });
  }

  function changed() {
    planform().setMasses(readRows()); // with arms, planform.js redraws and shows the messages
    if (!planform().hasArms()) {
      clearTimeout(ms.timer);
      ms.timer = setTimeout(check, 250);
    }
  }

  function addMass() {
    const list = readRows();
    list.push({ mass_kg: 0.005, position_m: [0, 0] });
    planform().setMasses(list);
    render();
    if (!planform().hasArms()) check();
    const rows = document.querySelectorAll("#ms-table tbody tr");
    rows[rows.length - 1].querySelector('[data-name="mass_kg"]').focus();
  }

  function removeMass(i) {
    planform().setMasses(readRows().filter((_, k) => k !== i));
    render();
    if (!planform().hasArms()) check();
  }

  // Without arms nothing redraws: the masses are checked by the server on their own.
  async function check() {
    const seq = ++ms.seq;
    const masses = planform().masses();
    const result = await page.api("POST", "/api/config.toml", { boomerang: { masses } });
    if (seq !== ms.seq) return;
    for (const box of document.querySelectorAll("#ms-errors .field-error")) box.textContent = "";
    for (const node of document.querySelectorAll("#masses-editor .invalid")) node.classList.remove("invalid");
    if (result.ok) return;
    for (const { loc, msg } of (result.data && result.data.detail) || []) {
      const box = $(`#ms-errors [data-error-for="${CSS.escape(String(loc))}"]`) || $('#ms-errors [data-error-for="boomerang.masses"]');
      if (!String(loc).startsWith("boomerang.masses")) continue;
      box.textContent = box.textContent ? `${box.textContent}; ${msg}` : msg;
      for (const node of document.querySelectorAll(`#masses-editor [data-key="${CSS.escape(String(loc))}"]`)) node.classList.add("invalid");
    }
  }

  function init(helpers) {
    page = helpers;
    const head = el("tr", {}, ...["mass_kg [kg]", "x [m]", "y [m]", "z [m]", "label", ""].map((t) => el("th", { textContent: t })));
    const table = el("table", { id: "ms-table", hidden: true }, el("thead", {}, head), el("tbody"));
    const box = el("fieldset", { id: "masses-editor" },
      el("legend", { textContent: "added masses" }),
      el("div", { className: "pf-scroll" }, table),
      el("div", { id: "ms-errors" }),
      el("div", { className: "buttons" }, el("button", { type: "button", id: "ms-add", textContent: "+ mass", title: "add a point mass: a coin, lead, a tip weight" })),
      el("div", { className: "hint", textContent: "Point masses fixed to the boomerang (boomerang.masses): mass (0, 1] kg at (x, y, z) from the reference point in body axes, each in [-1, 1] m (z blank: in the plane; +z the upper side). They add to the mass, move the centre of mass and change the inertia; at most 32." }));
    $("#planform-editor").after(box);
    $("#ms-add").addEventListener("click", addMass);
    document.addEventListener("boomsim:design-restored", render);
    document.addEventListener("boomsim:planform-loaded", render);
  }

  // A config loaded into the form brings its masses (with arms, planform.js has them already).
  function fill(config) {
    const b = config.boomerang || {};
    if (!b.arms) planform().setMasses(Array.isArray(b.masses) ? b.masses.filter((m) => m && typeof m === "object") : []);
    render();
  }

  // The form's radial blades fly the masses too (with arms, planform.js's table carries them).
  function read(config) {
    const masses = planform().masses();
    if (!planform().active() && masses.length) (config.boomerang ??= {}).masses = masses;
  }

  (window.boomsimEditors ??= []).push({ owned: ["boomerang.masses"], init, fill, read });
})();
