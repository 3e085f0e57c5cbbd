// boomsim web app: numbers and labels as a person reads them. Numbers rounded to a few digits
// (no 0.0798281476393296, no -0, no I_xy of 1e-19 kg m²: 0), a unit on every field label, the
// summary's keys labelled as the CLI labels them, and the thrower's layover beside the launch
// angle. app.js, planform.js, assess.js and designs.js
// format through window.boomsimNice, boomsimFixed and boomsimLayover.
"use strict";

(() => {
  const $ = (sel, root = document) => root.querySelector(sel);

  // `digits` significant digits, trailing zeros dropped; rounding noise (|v| < 1e-12) and -0 are
  // 0; an integer whole; not a finite number: a dash.
  function nice(v, digits = 3) {
    if (typeof v !== "number" || !Number.isFinite(v)) return "—";
    if (Math.abs(v) < 1e-12) return "0";
    if (Number.isInteger(v)) return String(v);
    const r = Number(v.toPrecision(digits));
    return r === 0 ? "0" : String(r);
  }

  // toFixed without "-0.0".
  function fixed(v, decimals) {
    if (typeof v !== "number" || !Number.isFinite(v)) return "—";
    const text = v.toFixed(decimals);
    return Number(text) === 0 ? (0).toFixed(decimals) : text;
  }

  // The thrower's layover: the disc's tilt from vertical, 90° − θ (docs/conventions.md: θ is the
  // paper's launch angle, the disc normal from the vertical; θ = 90° is a vertical disc, so a
  // launch angle of 72° is an 18° layover).
  const layover = (launchDeg) => (typeof launchDeg === "number" && Number.isFinite(launchDeg)
    ? `${nice(90 - launchDeg, 3)}°` : "—");

  // A flight's verdict as the CLI's message gives it (boomsim.models.common.returned_message):
  // how near a return came, and a turn that ends beyond the catch radius is no return to the hand.
  const CATCH_RADIUS_M = 2.0; // boomsim.models.common.CATCH_RADIUS_M (tested equal)
  function verdict(s) {
    if (!s.returned) return "did not come back";
    const miss = s.miss_distance_m;
    if (typeof miss !== "number") return "came back";
    return miss <= CATCH_RADIUS_M
      ? `came back to ${nice(miss, 3)} m of the thrower`
      : `turned back, ${nice(miss, 3)} m from the thrower (beyond the ${nice(CATCH_RADIUS_M)} m catch radius)`;
  }

  window.boomsimNice = nice;
  window.boomsimFixed = fixed;
  window.boomsimLayover = layover;
  window.boomsimVerdict = verdict;

  // Each field's label gets its unit: the one its hint gives in brackets, else its name's suffix
  // (a count or a ratio has none).
  const SUFFIX_UNITS = { _mps2: "m/s²", _mps: "m/s", _kgpm3: "kg/m³", _kgm2: "kg m²", _pas: "Pa s", _deg: "deg",
    _hz: "rev/s", _kg: "kg", _m: "m", _s: "s", _rad: "rad" };

  function unitLabels() {
    for (const row of document.querySelectorAll("#controls .field")) {
      const label = row.querySelector("label");
      if (!label || label.textContent.includes("[")) continue;
      const hint = row.querySelector(".hint");
      const given = hint && hint.textContent.match(/\[(?!(?:section|boomerang|throw|air|model|solver)\])([^\]]+)\]/); // a unit, not a [table]
      const suffix = Object.keys(SUFFIX_UNITS).find((s) => label.textContent.endsWith(s));
      const unit = given ? given[1] : suffix && SUFFIX_UNITS[suffix];
      if (unit) label.textContent = `${label.textContent} [${unit}]`;
    }
  }

  const angleField = () => $('#form-fields [data-key="throw.launch_angle_deg"]');

  // The launch angle's layover, beside the field.
  function showLayover() {
    const input = angleField();
    const note = $("#layover-note");
    if (!input || !note) return;
    const t = input.value.trim();
    note.textContent = t !== "" && Number.isFinite(Number(t)) ? `layover ${layover(Number(t))}` : "";
  }

  // The summary's keys as the CLI's tables label them (GET /api/labels: boomsim's SUMMARY_LABELS).
  const labels = {};
  window.boomsimLabel = (key) => labels[key] || key;

  async function init(page) {
    const answer = await page.api("GET", "/api/labels");
    if (answer.ok && answer.data && answer.data.summary) Object.assign(labels, answer.data.summary);
    unitLabels();
    const angle = angleField();
    if (!angle) return;
    const note = Object.assign(document.createElement("span"), { id: "layover-note", className: "layover",
      title: "the thrower's layover: 90° − θ, the disc's tilt from vertical" });
    angle.after(note);
    angle.addEventListener("input", showLayover);
    document.addEventListener("boomsim:design-restored", showLayover); // designs.js's undo, reload
  }

  (window.boomsimEditors ??= []).push({ init, fill: showLayover });
})();
