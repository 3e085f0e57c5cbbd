// boomsim web app, the designer's bench: keep the current design under a name and compare several
// (compare.js draws them side by side: planforms over each other, mass properties, last tracks on
// the flight plots, last verdicts); undo the design's edits; a warning before a preset replaces
// edits; a stale assessment marked; the design and the kept ones kept across a reload
// (localStorage, read only when of this page's shape). masses.js edits the added masses,
// readable.js formats the numbers. It plugs into app.js through window.boomsimEditors and into
// planform.js through window.boomsimPlanform. User text is only ever set as textContent.
"use strict";

(() => {
  const $ = (sel, root = document) => root.querySelector(sel);

  // --- state ------------------------------------------------------------------------------------

  const STORE = "boomsim.designs.v1"; // {v: 1, current, baseline, designs}
  const MAX_DESIGNS = 12;
  const MAX_UNDO = 50;
  let page = null; // app.js's helpers (init)
  const planform = () => window.boomsimPlanform;
  const view = () => window.boomsimCompare; // compare.js
  const ds = {
    designs: [], undo: [], last: null, lastKey: "", baseline: null, pendingLoad: true,
    timer: null, restoring: false, started: false, allowOnce: false, tuning: false,
    flown: null, assessed: null, assessPending: null, storeNote: "", redrawing: false,
  };

  const isObject = (v) => v !== null && typeof v === "object" && !Array.isArray(v);

  // --- the design's snapshot: what the form and the planform editor hold ------------------------

  const formKey = (node) => (node.dataset.kind === "vector" ? `${node.dataset.key}[${node.dataset.index}]` : node.dataset.key);

  function snapshot() {
    const form = {};
    for (const node of document.querySelectorAll("#form-fields [data-key]")) {
      form[formKey(node)] = node.type === "checkbox" ? node.checked : node.value;
    }
    return { form, planform: planform() ? planform().snapshot() : null };
  }

  function restore(snap) {
    ds.restoring = true;
    try {
      for (const node of document.querySelectorAll("#form-fields [data-key]")) {
        const key = formKey(node);
        if (!(key in snap.form)) continue;
        if (node.type === "checkbox") node.checked = Boolean(snap.form[key]);
        else node.value = String(snap.form[key]);
      }
      page.clearErrors();
      if (snap.planform && planform()) planform().restore(snap.planform);
      const model = snap.form["model.name"];
      if (typeof model === "string" && model && planform()) planform().setModel(model);
      document.dispatchEvent(new CustomEvent("boomsim:design-restored"));
    } finally {
      ds.restoring = false;
    }
  }

  // A stored snapshot is read only when it has this shape; anything else is ignored.
  function validSnapshot(snap) {
    if (!isObject(snap) || !isObject(snap.form)) return false;
    if (!Object.values(snap.form).every((v) => typeof v === "string" || typeof v === "boolean")) return false;
    if (snap.planform === null) return true;
    const p = snap.planform;
    if (!isObject(p) || !isObject(p.table)) return false;
    const list = (v, most) => v === undefined || (Array.isArray(v) && v.length <= most && v.every(isObject));
    return list(p.table.arms, 8) && list(p.table.masses, 32);
  }

  const part = (snap, keep) => JSON.stringify([Object.entries(snap.form).filter(([k]) => keep(k)), snap.planform]);
  // what a preset replaces (the boomerang, its section, the model); what an assessment depends on
  // (all but the throw, which is only where its search starts); the whole of it (a flight's)
  const designKey = (snap) => part(snap, (k) => /^(boomerang|section|model)\./.test(k));
  // what picking a preset replaces: the boomerang alone (the model and the section stay; a new
  // user's click on 6-DOF had made a preset ask to replace an "edited" design)
  const presetKey = (snap) => part(snap, (k) => k.startsWith("boomerang."));
  const assessKey = (snap) => part(snap, (k) => !k.startsWith("throw."));
  const fullKey = (snap) => JSON.stringify(snap);

  // --- edits: undo, the kept current design, the stale assessment --------------------------------

  function touched() {
    clearTimeout(ds.timer);
    ds.timer = setTimeout(settle, 300);
  }

  // A load (a preset, a config, an outline) settles at once, once its own code has run: an edit
  // typed just after it is an edit of the loaded design, never part of it.
  function loaded() {
    ds.pendingLoad = true;
    clearTimeout(ds.timer);
    ds.timer = setTimeout(settle, 0);
  }

  // An edit has settled: one undo step (the state before it), the design kept for a reload.
  function settle() {
    clearTimeout(ds.timer);
    ds.timer = null;
    const snap = snapshot();
    const key = fullKey(snap);
    if (key !== ds.lastKey) {
      if (ds.last) ds.undo.push(ds.last);
      if (ds.undo.length > MAX_UNDO) ds.undo.shift();
      ds.last = snap;
      ds.lastKey = key;
    }
    if (ds.pendingLoad || ds.baseline === null) {
      ds.baseline = designKey(snap);
      ds.presetBaseline = presetKey(snap);
    }
    ds.pendingLoad = false;
    writeStore();
    showUndo();
    markStale();
  }

  function undo() {
    if (ds.timer) settle(); // the edit being typed is the step undone
    const previous = ds.undo.pop();
    if (!previous) {
      page.setStatus("nothing to undo");
      return;
    }
    restore(previous);
    ds.last = snapshot();
    ds.lastKey = fullKey(ds.last);
    ds.pendingLoad = false;
    writeStore();
    showUndo();
    markStale();
    page.setStatus(`undone (${ds.undo.length} more step${ds.undo.length === 1 ? "" : "s"} to undo)`);
  }

  function showUndo() {
    const button = $("#design-undo");
    button.disabled = ds.undo.length === 0;
    button.title = `Undo the last edit of the design (Ctrl+Z outside a text field); ${ds.undo.length} step${ds.undo.length === 1 ? "" : "s"}`;
  }

  // Edited since the last load (a load not settled yet is no edit).
  const dirty = (snap = snapshot()) => !ds.pendingLoad && ds.baseline !== null && designKey(snap) !== ds.baseline;

  function markStale() {
    const box = $("#assess-result");
    const stale = Boolean(ds.assessed && ds.last && assessKey(ds.last) !== ds.assessed.key);
    box.classList.toggle("stale", stale);
    $("#assess-stale").textContent = stale
      ? "Stale: the design was edited after this assessment (greyed out below). Assess again." : "";
  }

  // --- storage --------------------------------------------------------------------------------

  function writeStore() {
    try {
      window.localStorage.setItem(STORE, JSON.stringify({ v: 1, current: ds.last, baseline: ds.baseline, designs: ds.designs }));
      ds.storeNote = "";
    } catch (error) { // full, or storage off: the page works on, without keeping
      ds.storeNote = `not kept across a reload (${error.name})`;
    }
  }

  function validRings(rings) {
    return Array.isArray(rings) && rings.length <= 64 && rings.every((ring) => Array.isArray(ring)
      && ring.length <= 2000 && ring.every((p) => Array.isArray(p) && p.length === 2 && p.every(Number.isFinite)));
  }

  function validFlight(f) {
    if (f === null) return true;
    if (!isObject(f) || !isObject(f.summary) || !isObject(f.trajectory)) return false;
    const t = f.trajectory;
    return ["t_s", "x_m", "y_m", "z_m", "theta_deg"].every((k) => Array.isArray(t[k]) && t[k].length <= 2000
      && t[k].every((v) => v === null || Number.isFinite(v)));
  }

  function validDesign(d) {
    return isObject(d) && typeof d.name === "string" && d.name.length > 0 && d.name.length <= 60
      && validSnapshot(d.snapshot) && (d.props === null || (isObject(d.props) && (d.props.outline === undefined || validRings(d.props.outline))))
      && validFlight(d.flight) && (d.verdict === null || isObject(d.verdict));
  }

  // What a reload finds: only values of this page's shape; anything else is ignored (and said).
  function readStore() {
    let raw = null;
    try {
      raw = window.localStorage.getItem(STORE);
    } catch {
      return null;
    }
    if (raw === null) return null;
    try {
      const data = JSON.parse(raw);
      if (!isObject(data) || data.v !== 1) throw new Error("not this page's");
      const current = validSnapshot(data.current) ? data.current : null;
      const all = Array.isArray(data.designs) ? data.designs : [];
      const designs = all.filter(validDesign).slice(0, MAX_DESIGNS);
      const names = new Set();
      const unique = designs.filter((d) => !names.has(d.name) && names.add(d.name));
      const ignored = (data.current != null && !current) || unique.length < all.length
        || (data.designs !== undefined && !Array.isArray(data.designs));
      return { current, designs: unique, ignored, baseline: typeof data.baseline === "string" ? data.baseline : null };
    } catch {
      return { current: null, designs: [], ignored: true, baseline: null };
    }
  }

  // At start-up, after the form holds the defaults.
  function restoreStored() {
    const stored = readStore();
    if (!stored) return;
    ds.designs = stored.designs;
    let note = stored.ignored ? "a stored design could not be read and was ignored" : "";
    if (stored.current) {
      try {
        restore(stored.current);
        ds.baseline = stored.baseline;
        ds.presetBaseline = null; // not stored: a preset pick asks as a design load does
        ds.pendingLoad = stored.baseline === null;
        note = note || "your last design is back (from this browser)";
      } catch (error) {
        note = `the stored design could not be restored (${error.message}): the defaults`;
        ds.restoring = true;
        try { page.fillForm(page.state.defaults); } finally { ds.restoring = false; }
      }
    }
    renderDesigns();
    if (note) setTimeout(() => page.setStatus(note, stored.ignored), 0); // after app.js's "ready"
  }

  // --- keeping designs ---------------------------------------------------------------------------

  // The mass properties of the design flown: the planform's report, else the radial blades'.
  async function measure(config) {
    const b = config.boomerang || {};
    const P = planform();
    let request = null;
    if (P && P.active()) request = P.request();
    else if (b.preset) request = { path: "/api/planform", body: { preset: b.preset, masses: b.masses } };
    if (request) {
      const result = await page.api("POST", request.path, request.body);
      if (result.ok) return view().fromReport(result.data);
    }
    const added = (b.masses || []).reduce((sum, m) => sum + (Number(m.mass_kg) || 0), 0);
    const mass = typeof b.mass_kg === "number" ? b.mass_kg + added : null;
    return { mass_kg: mass, blades: b.blades, radius_m: b.radius_m, added_mass_kg: added };
  }

  // The track of the design as it stands: the flight on screen if it is this design's, else one
  // flown now.
  async function track(snap) {
    if (ds.flown && ds.flown.key === fullKey(snap)) return { flight: view().compactFlight(ds.flown.flight) };
    const result = await page.api("POST", "/api/fly", page.readForm());
    if (!result.ok) return { flight: null, note: `not flown: ${page.errorText(result)}` };
    return { flight: view().compactFlight(result.data) };
  }

  const cleanName = (text) => String(text).replace(/\s+/g, " ").trim().slice(0, 60);

  function nextName() {
    for (let n = ds.designs.length + 1; ; n++) if (!ds.designs.some((d) => d.name === `design ${n}`)) return `design ${n}`;
  }

  async function keep() {
    settle();
    const snap = ds.last;
    const name = cleanName($("#design-name").value) || nextName();
    const at = ds.designs.findIndex((d) => d.name === name);
    if (at < 0 && ds.designs.length >= MAX_DESIGNS) {
      page.setStatus(`at most ${MAX_DESIGNS} kept designs: remove one first`, true);
      return;
    }
    const button = $("#design-keep");
    button.disabled = true;
    page.setStatus(`keeping "${name}"…`);
    try {
      const config = page.readForm();
      const [props, flown] = [await measure(config), await track(snap)];
      const verdict = ds.assessed && ds.assessed.key === assessKey(snap) ? verdictOf(ds.assessed.data) : null;
      const record = { name, snapshot: snap, props, flight: flown.flight, verdict };
      if (at >= 0) ds.designs[at] = record;
      else ds.designs.push(record);
      $("#design-name").value = "";
      writeStore();
      renderDesigns();
      redrawFlights();
      page.setStatus(`kept "${name}"${at >= 0 ? " (replaced the one of that name)" : ""}${flown.note ? `; ${flown.note}` : ""}${ds.storeNote ? `; ${ds.storeNote}` : ""}`, Boolean(flown.note));
    } finally {
      button.disabled = false;
    }
  }

  const verdictOf = (a) => ({ returned: Boolean(a.returned), catch_rate: a.catch_rate, n: a.n, message: a.message });

  function loadDesign(i) {
    const d = ds.designs[i];
    if (!d) return;
    const go = () => {
      settle();
      restore(d.snapshot);
      ds.pendingLoad = true;
      settle();
      page.setStatus(`loaded "${d.name}" into the editor (Undo goes back)`);
    };
    if (dirty()) ask(`Replace your edited design with "${d.name}"?`, $("#designs-table"), go, () => {});
    else go();
  }

  function removeDesign(i) {
    const [gone] = ds.designs.splice(i, 1);
    writeStore();
    renderDesigns();
    redrawFlights();
    if (gone) page.setStatus(`removed "${gone.name}"`);
  }

  function renameDesign(i, input) {
    const name = cleanName(input.value);
    const d = ds.designs[i];
    if (!name || ds.designs.some((other, k) => k !== i && other.name === name)) {
      input.value = d.name;
      page.setStatus(name ? `a design is already called "${name}"` : "a kept design needs a name", true);
      return;
    }
    d.name = name;
    writeStore();
    renderDesigns();
    redrawFlights();
  }

  // --- the comparison (compare.js draws it) ------------------------------------------------------

  const renderDesigns = () => view().render(ds.designs,
    { load: loadDesign, remove: removeDesign, rename: renameDesign });
  const flights = () => view().flights(ds.designs);

  function redrawFlights() {
    if (!page.state.current && !flights().length) return;
    ds.redrawing = true;
    try { page.draw(); } finally { ds.redrawing = false; }
  }

  // --- a warning before a load replaces edits --------------------------------------------------------

  function ask(question, near, onReplace, onCancel) {
    const box = $("#design-confirm");
    $("#design-confirm-text").textContent = question;
    near.after(box);
    box.hidden = false;
    const done = (go) => {
      box.hidden = true;
      $("#design-replace").onclick = null;
      $("#design-cancel").onclick = null;
      go();
    };
    $("#design-replace").onclick = () => done(onReplace);
    $("#design-cancel").onclick = () => done(onCancel);
    $("#design-cancel").focus();
  }

  const isPreset = (node) => node.id === "pf-preset" || node.dataset.key === "boomerang.preset";

  // A preset picked over an edited design: the change waits for "Replace" (capture phase: before
  // app.js's and planform.js's own listeners hear of it).
  function onPreset(event, node) {
    if (ds.allowOnce) {
      ds.allowOnce = false;
      loaded();
      return;
    }
    const previous = node.id === "pf-preset" ? "" : String((ds.last && ds.last.form["boomerang.preset"]) ?? "");
    const chosen = node.value;
    const now = snapshot();
    if ("boomerang.preset" in now.form) now.form["boomerang.preset"] = previous; // the pick itself is no edit
    const known = typeof ds.presetBaseline === "string";
    const edited = known ? !ds.pendingLoad && presetKey(now) !== ds.presetBaseline : dirty(now);
    if (!chosen || !edited) {
      loaded();
      return;
    }
    event.stopImmediatePropagation();
    node.value = previous;
    ask(`Replace your edited design with the preset ${chosen}?`, node.closest(".buttons, .field") || node, () => {
      node.value = chosen;
      ds.allowOnce = true;
      node.dispatchEvent(new Event("change", { bubbles: true }));
    }, () => page.setStatus("kept your edits (the preset was not loaded)"));
  }

  function onEdit(event) {
    const node = event.target;
    if (!(node instanceof Element) || !node.closest("#controls") || node.closest("#paste, #pf-outline, #design-bar, #design-confirm")) return;
    if (event.type === "change" && node.tagName === "SELECT" && isPreset(node)) onPreset(event, node);
    else touched();
  }

  function onKey(event) {
    if (!(event.ctrlKey || event.metaKey) || event.shiftKey || event.altKey || event.key.toLowerCase() !== "z") return;
    const focus = document.activeElement;
    const typing = focus && (focus.tagName === "TEXTAREA" || focus.isContentEditable
      || (focus.tagName === "INPUT" && !["checkbox", "radio", "button", "range", "file"].includes(focus.type)));
    if (typing) return; // the field's own undo
    event.preventDefault();
    undo();
  }

  // --- wiring -------------------------------------------------------------------------------------

  function el(tag, props = {}, ...children) {
    const node = Object.assign(document.createElement(tag), props);
    node.append(...children);
    return node;
  }

  function buildDom() {
    const bar = el("div", { className: "buttons", id: "design-bar" },
      el("button", { type: "button", id: "design-undo", textContent: "↶ Undo", disabled: true }),
      el("input", { type: "text", id: "design-name", size: 12, placeholder: "name", title: "the name to keep this design under" }),
      el("button", { type: "button", id: "design-keep", textContent: "Keep design", title: "Keep this design (and its last throw and verdict) to compare it with others" }));
    $("#model-switch").after(bar);
    const confirm = el("div", { id: "design-confirm", hidden: true, role: "alertdialog" },
      el("span", { id: "design-confirm-text" }), " ",
      el("button", { type: "button", id: "design-replace", textContent: "Replace" }), " ",
      el("button", { type: "button", id: "design-cancel", textContent: "Cancel", className: "primary" }));
    bar.after(confirm);
    const box = el("div", { id: "designs-box", hidden: true },
      el("h2", { textContent: "Kept designs" }),
      el("p", { className: "hint", textContent: "Each kept design with its mass properties, its last throw (dotted on the flight plots) and its last verdict (from Assess, when it was run on that design). Rename in the header; load puts it back in the editor." }),
      el("div", { className: "plots" }, el("div", { className: "plot", id: "plot-designs" }),
        el("div", { className: "plot", id: "designs-table-box" }, el("table", { id: "designs-table" }))));
    $("#results").append(box);
    $("#assess-result").before(el("p", { id: "assess-stale", className: "stale-note", role: "status" }));
  }

  function init(helpers) {
    page = helpers;
    buildDom();
    document.addEventListener("input", onEdit, true);
    document.addEventListener("change", onEdit, true);
    document.addEventListener("click", (event) => {
      const node = event.target instanceof Element ? event.target : null;
      if (!node) return;
      if (node.closest("#assess")) ds.assessPending = assessKey(snapshot());
      if (node.closest("#tune")) ds.tuning = true;
      if (node.closest("#controls button") && !node.closest("#design-bar, #design-confirm")) touched();
    }, true);
    document.addEventListener("keydown", onKey);
    document.addEventListener("boomsim:planform-loaded", () => { if (!ds.restoring) loaded(); });
    document.addEventListener("boomsim:assessed", (event) => {
      ds.assessed = { key: ds.assessPending ?? assessKey(snapshot()), data: event.detail };
      ds.assessPending = null;
      markStale();
      lastOfKept((d) => assessKey(d.snapshot) === ds.assessed.key, (d) => { d.verdict = verdictOf(ds.assessed.data); });
    });
    $("#design-undo").addEventListener("click", undo);
    $("#design-keep").addEventListener("click", () => keep().catch((error) => page.setStatus(`not kept: ${error}`, true)));
    $("#design-name").addEventListener("keydown", (event) => { if (event.key === "Enter") $("#design-keep").click(); });
  }

  // app.js's fillForm: a load (defaults, a TOML config), unless it is the tuner's throw.
  function fill() {
    if (ds.restoring) return;
    if (!ds.started) { // the page's start: the state that the first undo goes back to
      ds.started = true;
      restoreStored();
      settle();
      return;
    } else if (ds.tuning) {
      ds.tuning = false;
    } else {
      loaded();
      return;
    }
    touched();
  }

  // A throw or an assessment of a kept design as it was kept (loaded back, not edited) is its
  // last one.
  function lastOfKept(same, update) {
    const kept = ds.designs.filter(same);
    if (!kept.length) return;
    kept.forEach(update);
    writeStore();
    renderDesigns();
    setTimeout(redrawFlights, 0); // after app.js's draw, which is calling us
  }

  function drew(flight) {
    if (ds.redrawing) return;
    if (!flight) ds.flown = null;
    else if (!ds.flown || ds.flown.flight !== flight) {
      const key = fullKey(snapshot());
      ds.flown = { key, flight };
      lastOfKept((d) => fullKey(d.snapshot) === key, (d) => { d.flight = view().compactFlight(flight); });
    }
    ds.tuning = false;
    touched(); // a throw the page filled in (Fly this throw, the tuner's) is a step of its own
  }

  (window.boomsimEditors ??= []).push({ init, fill, drew, flights });
})();
