"""The designer's page in a real browser (Debian's chromium, Playwright; skips without it).

Set ``BOOMSIM_WEB_SCREENSHOT_PLANFORM=docs/img/web-planform.png`` to also write the
documentation's screenshot.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest


def _prop(page, key: str) -> str:
    return page.locator(f"#pf-props tr[data-key='{key}'] td").nth(1).inner_text()


def _planform_x_max(page) -> float:
    """The largest x of the drawing's arm strips [mm] (read from the plotly figure's data)."""
    return page.evaluate(
        """() => Math.max(...document.getElementById('plot-planform').data
            .filter((t) => t.name.endsWith('strips')).flatMap((t) => t.x)
            .filter((v) => v !== null))"""
    )


def test_planform_editor_outline_and_6dof_animation(browser, live_server, tmp_path, watch_page):
    """Edit an arm (drawing and mass change), import the example outline, fly it in 6-DOF.

    Oracles: the plate mass of two rectangular arms is area × thickness × density
    (0.15 + 0.20 m) × 0.04 m × 0.002 m × 700 kg/m³ = 19.6 g (independent formula); the imported
    outline's mass is the one the CLI wrote into examples/classic-two-blader.toml (79.8 g); the
    example returns at its throw (the outline engineer's flight, the same config).
    """
    page = browser.new_page(viewport={"width": 1400, "height": 1000})
    # The error responses expected: the 422s of the bad values typed into the arms table and of
    # the bad outline.
    problems = watch_page(
        page,
        lambda r: r.status == 422 and ("/api/planform" in r.url or "/api/outline" in r.url),
    )
    page.goto(live_server + "/")
    page.wait_for_selector("body[data-ready='1']", timeout=30_000)

    # Start from a preset's planform: the arms table, the drawing, the mass properties.
    page.select_option("#pf-preset", "paper-v120")
    page.locator("#pf-props tr[data-key='mass_kg']").wait_for(timeout=30_000)
    assert page.locator("#pf-arms thead th").count() == 3  # key, arm 1, arm 2
    assert _prop(page, "mass_kg") == "50.0 g"
    assert page.is_checked("#pf-active")
    izz_before = _prop(page, "I_zz")
    assert _planform_x_max(page) == pytest.approx(150.0, abs=1.0)  # mm, as the CLI draws

    # Mass from the plate, then a longer arm 1: the drawing and the mass follow.
    page.check("#pf-density-on")
    page.locator("#pf-props tr[data-key='mass_kg'] td").nth(1).filter(has_text="16.8 g").wait_for(
        timeout=30_000
    )
    page.locator('[data-key="boomerang.arms[0].length_m"]').fill("0.2")
    mass = page.locator("#pf-props tr[data-key='mass_kg'] td").nth(1)
    mass.filter(has_text="19.6 g").wait_for(timeout=30_000)
    assert _planform_x_max(page) == pytest.approx(200.0, abs=1.0)
    assert _prop(page, "I_zz") != izz_before

    # A bad value: the server's message beside the arms, the field marked.
    page.locator('[data-key="boomerang.arms[1].root_chord_m"]').fill("-1")
    page.locator('[data-error-for="boomerang.arms[1].root_chord_m"]').filter(
        has_text="greater than or equal to 0.0001"
    ).wait_for(timeout=30_000)
    page.locator('[data-key="boomerang.arms[1].root_chord_m"]').fill("0.04")
    page.locator('[data-error-for="boomerang.arms[1].root_chord_m"]:empty').wait_for(
        state="attached", timeout=30_000
    )

    # User text in a message is text: a section named like markup comes back as typed.
    section = page.locator('[data-key="boomerang.arms[0].section"]')
    section.fill("<b>bold</b>")
    box = page.locator('[data-error-for="boomerang.arms[0].section"]')
    box.filter(has_text="<b>bold</b>").wait_for(timeout=30_000)
    assert box.locator("b").count() == 0
    section.fill("")
    box.filter(has_text="bold").wait_for(state="detached", timeout=30_000)

    # A bad outline: the server's message on the page, nothing loaded.
    page.locator("#pf-outline summary").click()
    page.set_input_files(
        "#pf-file",
        files=[
            {"name": "bow.csv", "mimeType": "text/csv", "buffer": b"0,0\n100,100\n0,100\n100,0\n"}
        ],
    )
    page.click("#pf-import")
    page.locator("#pf-error").filter(has_text="self-intersecting").wait_for(timeout=30_000)
    assert page.locator('[data-key="boomerang.arms[0].length_m"]').input_value() == "0.2"

    # Import the example outline: its arms, mass and outline; the model switches to 6-DOF.
    example = Path(__file__).parents[2] / "examples" / "classic-two-blader.svg"
    page.set_input_files("#pf-file", str(example))
    page.click("#pf-import")
    mass.filter(has_text="79.8 g").wait_for(timeout=60_000)
    assert page.locator("#pf-arms thead th").count() == 3
    names = page.evaluate("() => document.getElementById('plot-planform').data.map((t) => t.name)")
    assert "outline" in names and "centre of mass" in names
    assert page.is_checked('input[name="pf-model"][value="bet"]')
    assert page.locator('[data-key="model.name"]').input_value() == "bet"

    # The example's returning throw, flown in 6-DOF: the path and the disc's attitude.
    # (examples/classic-two-blader.toml's [throw])
    for key, value in {"speed_mps": "23.9", "spin_hz": "23.7", "launch_angle_deg": "65.4"}.items():
        page.locator(f'[data-key="throw.{key}"]').fill(value)
    page.locator('fieldset[data-table="throw"] details.more > summary').click()
    page.locator('[data-key="throw.elevation_deg"]').fill("-3.7")
    page.locator('[data-key="throw.disc_aoa_deg"]').fill("0.2")
    with page.expect_response("**/api/fly", timeout=180_000) as flown:
        page.click("#throw")
    page.wait_for_selector("#summary tr[data-key='model']", timeout=30_000)
    assert page.locator("#summary tr[data-key='model'] td").nth(1).inner_text() == "bet"
    sent = flown.value.request.post_data_json
    returned = page.locator("#summary tr[data-key='returned'] td").nth(1).inner_text()
    assert returned == "true", (sent.get("throw"), sent.get("model"), flown.value.json()["summary"])
    page.wait_for_selector("#anim:not([hidden])", timeout=30_000)
    traces = page.evaluate("() => document.getElementById('plot-3d').data.map((t) => t.name)")
    assert "disc (enlarged)" in traces

    scrub = page.locator("#anim-scrub")
    assert scrub.input_value() == "0"
    start_label = page.inner_text("#anim-time")
    page.click("#anim-play")
    page.wait_for_function(
        "() => Number(document.getElementById('anim-scrub').value) > 10", timeout=30_000
    )
    page.click("#anim-pause")
    held = scrub.input_value()
    page.wait_for_timeout(300)
    assert scrub.input_value() == held  # paused: it stays
    assert page.inner_text("#anim-time") != start_label
    ring_x = page.evaluate(
        "() => document.getElementById('plot-3d').data.find((t) => t.name === 'disc (enlarged)').x"
    )
    assert len(ring_x) == 33
    # Scrub to the end: the clock shows the flight's time.
    page.evaluate(
        """() => { const s = document.getElementById('anim-scrub'); s.value = s.max;
                   s.dispatchEvent(new Event('input')); }"""
    )
    flight_time = page.locator("#summary tr[data-key='flight_time_s'] td").nth(1).inner_text()
    assert f"t = {float(flight_time):.2f} s" in page.inner_text("#anim-time")

    # Will it come back? The assessment of the page (N = the server's cap).
    # (The example returns only at 23.7 rev/s, outside the envelope, under the default
    # aerodynamics: docs/planform.md. The page shows the server's verdict, whichever it is.)
    # A catch radius out of range is the server's 422, shown; then the 20 m circle.
    page.fill("#assess-radius", "25")
    with page.expect_response("**/api/assess", timeout=60_000) as refused:
        page.click("#assess")
    assert refused.value.status == 422
    expected_422 = f"HTTP 422 {refused.value.url}"
    page.wait_for_timeout(100)  # the page's listener records it
    assert problems.count(expected_422) == 1  # asked for: the one problem allowed
    problems.remove(expected_422)
    page.wait_for_function(
        "() => document.getElementById('status').textContent.includes('allowed 0.5 to 20 m')",
        timeout=30_000,
    )
    page.fill("#assess-radius", "20")
    with page.expect_response("**/api/assess", timeout=300_000) as assessed:
        page.click("#assess")
    page.wait_for_selector("#assess-result tr[data-key='catch_rate']", timeout=30_000)
    assert assessed.value.request.post_data_json["catch_radius_m"] == 20
    answer = assessed.value.json()
    assert answer["catch_radius_m"] == 20.0
    radius_row = page.locator("#assess-result tr[data-key='catch_radius_m'] td").nth(1)
    assert radius_row.inner_text() == "20"
    rate_row = page.locator("#assess-result tr[data-key='catch_rate'] td").nth(1).inner_text()
    assert rate_row.endswith("within 20 m")
    verdict = answer["returned"]
    shown = page.locator("#assess-result tr[data-key='returned'] td").nth(1).inner_text()
    assert shown == str(verdict).lower()
    message = page.inner_text("#assess-message")
    assert ("does not come back" in message) is (not verdict) and "come back" in message
    # which model answered, in the table and the status (the imported outline flies in 6-DOF)
    model_row = page.locator("#assess-result tr[data-key='model'] td").nth(1).inner_text()
    assert answer["model"] == "bet" and model_row == "6-DOF blade-element model"
    assert page.inner_text("#status").startswith("assessed by the 6-DOF blade-element model")

    shot = tmp_path / "web-planform.png"
    page.screenshot(path=str(shot), full_page=True)
    target = os.environ.get("BOOMSIM_WEB_SCREENSHOT_PLANFORM")
    if target:
        shutil.copyfile(shot, target)
    assert not problems, problems
    page.close()


def test_an_arm_edit_drops_the_imported_outline(browser, live_server, watch_page):
    """An imported outline is the drawing of the arms it was fitted to; once an arm changes, the
    drawing and the plate's area follow the arms' strips (the review of 2026-12-25: the mass from
    a density kept the old outline's area).

    Oracle: with a density the plate's mass is density × area × thickness, the product of the
    numbers the page shows (700 kg/m³, the area row, the example's 5 mm), before the edit with
    the outline's area and after it with the strips'.
    """
    page = browser.new_page(viewport={"width": 1400, "height": 1000})
    problems = watch_page(page)
    page.goto(live_server + "/")
    page.wait_for_selector("body[data-ready='1']", timeout=30_000)
    page.locator("#pf-outline summary").click()
    example = Path(__file__).parents[2] / "examples" / "classic-two-blader.svg"
    page.set_input_files("#pf-file", str(example))
    page.click("#pf-import")
    mass = page.locator("#pf-props tr[data-key='mass_kg'] td").nth(1)
    mass.filter(has_text="79.8 g").wait_for(timeout=60_000)
    # the plate's exact mass (the CLI's import of the same file, examples/classic-two-blader.toml)
    # is shown to six digits and flown exact
    exact = 0.0798281476393296
    assert page.input_value("#pf-mass") == "0.0798281"
    flown = page.evaluate("() => window.boomsimPlanform.snapshot().table.mass_kg")
    assert flown == pytest.approx(exact, rel=1e-12)
    imported = page.input_value("#pf-description")
    assert imported.startswith("2-arm outline, span 433 mm")
    page.check("#pf-density-on")
    page.locator("#pf-props tr[data-key='mass_kg'] td").nth(2).filter(
        has_text="plate at 700"
    ).wait_for(timeout=30_000)

    def shown() -> tuple[float, float, str]:
        area_cm2 = float(_prop(page, "area_m2").split()[0])
        source = page.locator("#pf-props tr[data-key='area_m2'] td").nth(2).inner_text()
        return area_cm2, float(mass.inner_text().split()[0]), source

    area, grams, source = shown()
    assert source == "outline"
    assert grams == pytest.approx(700 * area * 1e-4 * 0.005 * 1e3, abs=0.06)  # one decimal shown
    names = page.evaluate("() => document.getElementById('plot-planform').data.map((t) => t.name)")
    assert "outline" in names

    # a bend after cutting leaves the flat outline true: it stays
    with page.expect_response(lambda r: "/api/planform" in r.url):
        page.locator('[data-key="boomerang.arms[0].coning_deg"]').fill("4")
    page.wait_for_timeout(300)
    assert page.locator("#pf-props tr[data-key='area_m2'] td").nth(2).inner_text() == "outline"
    page.locator('[data-key="boomerang.arms[0].length_m"]').fill("0.2")
    page.locator("#pf-props tr[data-key='area_m2'] td").nth(2).filter(has_text="strips").wait_for(
        timeout=30_000
    )
    area_after, grams_after, _ = shown()
    assert area_after < area  # a 200 mm arm instead of a 260 mm one
    assert grams_after == pytest.approx(700 * area_after * 1e-4 * 0.005 * 1e3, abs=0.06)
    names = page.evaluate("() => document.getElementById('plot-planform').data.map((t) => t.name)")
    assert "outline" not in names
    assert "imported outline is dropped" in page.inner_text("#status")
    # the importer's description measured the outline: it says it was edited since
    assert page.input_value("#pf-description") == f"edited from: {imported}"
    assert not problems, problems


def test_a_bad_density_is_marked_at_its_field(browser, live_server, watch_page):
    """A density outside 50–3000 kg/m³: the server's message under the density field, the field
    marked (the web trial of 2026-12-25: the message was in the editor's general box)."""
    page = browser.new_page(viewport={"width": 1400, "height": 1000})
    problems = watch_page(page, lambda r: r.status == 422 and "/api/planform" in r.url)
    page.goto(live_server + "/")
    page.wait_for_selector("body[data-ready='1']", timeout=30_000)
    page.select_option("#pf-preset", "paper-v120")
    page.locator("#pf-props tr[data-key='mass_kg']").wait_for(timeout=30_000)
    page.check("#pf-density-on")
    page.locator("#pf-density").fill("5")
    box = page.locator('[data-pf-error-for="density_kgpm3"]')
    box.filter(has_text="allowed range [50, 3000] kg/m³").wait_for(timeout=30_000)
    assert "density_kgpm3 = '5'" in box.inner_text()
    assert "invalid" in (page.get_attribute("#pf-density", "class") or "")
    assert page.inner_text("#pf-error") == ""
    page.locator("#pf-density").fill("700")
    page.locator('[data-pf-error-for="density_kgpm3"]:empty').wait_for(
        state="attached", timeout=30_000
    )
    assert "invalid" not in (page.get_attribute("#pf-density", "class") or "")
    assert not problems, problems
