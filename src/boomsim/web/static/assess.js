// boomsim web app: will it come back? The assessment of the form's config (the
// launch search inside the thrower's envelope, then N throws with a thrower's scatter). It plugs into app.js through
// window.boomsimEditors (see planform.js); user text is only ever set as textContent.
"use strict";

(() => {
  const $ = (sel, root = document) => root.querySelector(sel);
  const fmt = (v, digits = 4) => window.boomsimNice(v, digits); // readable.js: no 1e-19, no -0
  let page = null; // app.js's helpers (init)
  const formField = (key) => $(`#form-fields [data-key="${key}"]`);
  let assessed = null;

  // --- assess ----------------------------------------------------------------------------------

  async function assessIt() {
    const button = $("#assess");
    button.disabled = true;
    const n = page.state.limits.max_assess_n || 50;
    page.setStatus(`assessing: searching the thrower's envelope, then ${n} throws…`);
    try {
      const radius = Number($("#assess-radius").value); // empty or out of range: the server's 422
      const result = await page.api("POST", "/api/assess", { config: page.readForm(), n, catch_radius_m: radius });
      if (!result.ok) {
        const loose = result.status === 422 ? page.showErrors(result.data.detail) : [];
        page.setStatus(`not assessed: ${loose.join("; ") || page.errorText(result)}`, true);
        return;
      }
      showAssess(result.data);
      const by = MODELS[result.data.model] || result.data.model;
      page.setStatus(`assessed by the ${by}: it ${result.data.returned ? "comes back" : "does not come back"}`, !result.data.returned);
    } finally {
      button.disabled = false;
    }
  }

  // which model answered: the paper model flies an armed design as radial blades, ignoring
  // its coning and twist (a new user's trial read its verdict as the design's)
  const MODELS = { paper: "paper level-flight model", bet: "6-DOF blade-element model" };

  function showAssess(data) {
    assessed = data;
    const body = $("#assess-result tbody");
    body.replaceChildren();
    const rows = [["model", MODELS[data.model] || String(data.model)], ...Object.entries(data.throw).map(([k, v]) => [k, fmt(v, 3) + (k.endsWith("launch_angle_deg") ? ` (layover ${window.boomsimLayover(v)})` : "")]),
      ["returned", String(data.returned)], ["catch_radius_m", fmt(data.catch_radius_m, 3)],
      ["catch_rate", `${fmt(100 * data.catch_rate, 3)} % of ${data.n} within ${fmt(data.catch_radius_m, 3)} m`],
      ["miss_p50_m", fmt(data.miss_p50_m, 3)], ["miss_p95_m", fmt(data.miss_p95_m, 3)],
      ["max_range_m", fmt(data.max_range_m, 3)], ["max_height_m", fmt(data.max_height_m, 3)],
      ["flight_time_s", fmt(data.flight_time_s, 3)]];
    for (const [key, value] of rows) {
      const row = body.insertRow();
      row.dataset.key = key;
      row.insertCell().textContent = key;
      row.insertCell().textContent = value;
    }
    $("#assess-message").textContent = data.message;
    $("#assess-fly").disabled = false;
    document.dispatchEvent(new CustomEvent("boomsim:assessed", { detail: data })); // designs.js
  }

  async function flyAssessed() {
    if (!assessed) return;
    for (const [key, value] of Object.entries(assessed.throw)) {
      const field = formField(key);
      if (field) field.value = String(value);
    }
    await page.throwIt();
  }

  (window.boomsimEditors ??= []).push({
    init(helpers) {
      page = helpers;
      const cap = String(page.state.limits.max_assess_n || 50);
      $("#assess-n").textContent = cap;
      $("#assess-cap").textContent = cap;
      $("#assess").disabled = !page.state.limits.tune_available;
      $("#assess").addEventListener("click", assessIt);
      $("#assess-fly").addEventListener("click", flyAssessed);
    },
  });
})();
