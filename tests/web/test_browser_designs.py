"""Keeping and comparing designs on the page, in a real browser (designs.js, masses.js).

One page and one server for the whole file; each test starts from an empty localStorage. Set
``BOOMSIM_WEB_SCREENSHOT_DESIGNS=docs/img/web-designs.png`` to write the documentation's picture.
The oracles are the page's own earlier state (undo, cancel, reload give back what was typed), the
preset tables (an arm's length, the arm count), the server's planform report (the masses enter the
mass shown), and the API's messages; no flight number is pinned.
"""

from __future__ import annotations

import json
import os

import pytest

from boomsim.flight import SUMMARY_KEYS, SUMMARY_LABELS
from boomsim.models.bet.report import planform_report
from boomsim.web._design import preset_planform

STORE = "boomsim.designs.v1"


@pytest.fixture(scope="module")
def shared(browser, live_server):
    page = browser.new_page(viewport={"width": 1400, "height": 1000})
    problems: list[str] = []
    page.on("pageerror", lambda exc: problems.append(f"page error: {exc}"))
    page.on(
        "console",
        lambda msg: (
            problems.append(f"console: {msg.text}")
            if msg.type == "error" and not msg.text.startswith("Failed to load resource")
            else None
        ),
    )
    # the 422s provoked on purpose: a bad mass, checked by the planform and config endpoints
    page.on(
        "response",
        lambda r: (
            problems.append(f"HTTP {r.status} {r.url}")
            if r.status != 200 and not (r.status == 422 and "/api/" in r.url)
            else None
        ),
    )
    yield page, problems
    page.close()


def _open(page, url):
    page.goto(url)
    page.wait_for_selector("body[data-ready='1']", timeout=30_000)


@pytest.fixture
def page(shared, live_server):
    page, problems = shared
    page.unroute("**/*")
    page.goto(live_server + "/api/limits")  # same origin, no script that could write the store
    page.evaluate("() => localStorage.clear()")
    _open(page, live_server + "/")
    problems.clear()
    yield page
    assert not problems, problems


def _start_from(page, preset, arms):
    page.select_option("#pf-preset", preset)
    page.locator("#pf-arms thead th").nth(arms).wait_for(timeout=30_000)
    page.locator("#pf-props tr[data-key='mass_kg']").wait_for(timeout=30_000)


def _prop(page, key):
    return page.locator(f"#pf-props tr[data-key='{key}'] td").nth(1).inner_text()


def _settled(page):
    """Wait until the last edit is one undo step (the page settles 0.3 s after an edit)."""
    page.wait_for_function("() => !document.getElementById('design-undo').disabled")
    page.wait_for_timeout(400)


def _g(mass_kg):
    """A mass in grams as the comparison table shows it: 3 significant digits."""
    return f"{float(f'{mass_kg * 1000:.3g}'):g}"


def _keep(page, name):
    page.fill("#design-name", name)
    page.click("#design-keep")
    # keeping flies the design for its track (the first flight may compile the kernels)
    page.locator("#status").filter(has_text=f'kept "{name}"').wait_for(timeout=240_000)


def test_two_kept_designs_are_shown_side_by_side_and_survive_a_reload(page, live_server):
    _start_from(page, "paper-v120", 2)
    assert page.locator("#design-confirm").is_hidden()  # nothing edited: no warning
    _keep(page, "two-blader")
    _start_from(page, "triblader-52g", 3)
    assert page.locator("#design-confirm").is_hidden()
    _keep(page, "tri <b>blader</b>")

    heads = page.locator("#designs-table thead input.design-name")
    assert [heads.nth(i).input_value() for i in range(heads.count())] == [
        "two-blader",
        "tri <b>blader</b>",
    ]
    masses = page.locator("#designs-table tr[data-key='mass [g]'] td").all_inner_texts()[1:]
    two = planform_report(preset_planform("paper-v120"))["mass_kg"]
    tri = planform_report(preset_planform("triblader-52g"))["mass_kg"]
    assert masses == [_g(two), _g(tri)]
    arms = page.locator("#designs-table tr[data-key='arms / blades'] td").all_inner_texts()[1:]
    assert arms == ["2", "3"]
    names = page.evaluate("() => document.getElementById('plot-designs').data.map((t) => t.name)")
    assert "two-blader" in names and "tri ‹b›blader‹/b›" in names  # no markup reaches plotly
    tracks = page.evaluate("() => document.getElementById('plot-top').data.map((t) => t.name)")
    assert {"kept: two-blader", "kept: tri ‹b›blader‹/b›"} <= set(tracks)
    throws = page.locator("#designs-table tr[data-key='last throw'] td").all_inner_texts()[1:]
    assert all(t.startswith(("came back", "did not come back")) for t in throws), throws
    # the summary compares their last throws, its rows labelled with units
    columns = page.locator("#summary thead th").all_inner_texts()
    assert columns == ["key", "kept: two-blader", "kept: tri ‹b›blader‹/b›"]
    label = page.locator("#summary tr[data-key='flight_time_s'] td").nth(0).inner_text()
    assert label == SUMMARY_LABELS["flight_time_s"]

    target = os.environ.get("BOOMSIM_WEB_SCREENSHOT_DESIGNS")  # docs/img/web-designs.png
    if target:
        page.locator("#designs-box").screenshot(path=target)

    # renamed, reloaded: still there; loaded back: the editor has its arms again
    heads.nth(0).fill("classic")
    heads.nth(0).press("Enter")
    _open(page, live_server + "/")
    heads = page.locator("#designs-table thead input.design-name")
    assert [heads.nth(i).input_value() for i in range(heads.count())] == [
        "classic",
        "tri <b>blader</b>",
    ]
    page.locator("#designs-table .design-load").nth(0).click()
    page.locator("#pf-arms thead th").nth(2).wait_for(timeout=10_000)
    assert page.locator("#pf-arms thead th").count() == 3  # key and the two-blader's 2 arms
    page.locator("#designs-table .design-remove").nth(1).click()
    assert page.locator("#designs-table thead input.design-name").count() == 1


def test_a_preset_over_edits_asks_first_and_cancel_keeps_them(page):
    _start_from(page, "paper-v120", 2)
    length = page.locator('[data-key="boomerang.arms[0].length_m"]')
    length.fill("0.2")
    _settled(page)
    page.select_option("#pf-preset", "triblader-52g")
    confirm = page.locator("#design-confirm")
    confirm.wait_for(state="visible", timeout=5_000)
    assert "Replace your edited design" in confirm.inner_text()
    page.click("#design-cancel")
    assert confirm.is_hidden()
    assert length.input_value() == "0.2"
    assert page.locator("#pf-arms thead th").count() == 3
    assert page.locator("#pf-preset").input_value() == ""

    page.select_option("#pf-preset", "triblader-52g")
    page.click("#design-replace")
    page.locator("#pf-arms thead th").nth(3).wait_for(timeout=10_000)
    first = preset_planform("triblader-52g")["arms"][0]["length_m"]
    assert float(length.input_value()) == pytest.approx(first)

    # the form's own preset list asks too, once the design is edited
    page.locator('#form-fields [data-key="boomerang.mass_kg"]').fill("0.07")
    _settled(page)
    page.select_option('#form-fields [data-key="boomerang.preset"]', "paper-typical")
    confirm.wait_for(state="visible", timeout=5_000)
    page.click("#design-cancel")
    assert page.locator('#form-fields [data-key="boomerang.preset"]').input_value() == ""
    assert page.locator('#form-fields [data-key="boomerang.mass_kg"]').input_value() == "0.07"


def test_a_model_or_section_choice_is_no_edit_a_preset_asks_about(page):
    # the web trial: clicking 6-DOF, then picking a planform preset, asked to replace an
    # "edited" design; a preset replaces the boomerang alone, so only its edits count
    _start_from(page, "paper-v120", 2)
    page.check('input[name="pf-model"][value="bet"]')
    _settled(page)
    page.select_option("#pf-preset", "triblader-52g")
    page.locator("#pf-arms thead th").nth(3).wait_for(timeout=10_000)
    assert page.locator("#design-confirm").is_hidden()
    assert page.is_checked('input[name="pf-model"][value="bet"]')  # the choice stays


def test_a_reload_brings_the_design_back(page, live_server):
    _start_from(page, "paper-v120", 2)
    page.locator('[data-key="boomerang.arms[1].length_m"]').fill("0.18")
    page.locator('#form-fields [data-key="throw.speed_mps"]').fill("21")
    page.wait_for_function(
        f"() => (localStorage.getItem('{STORE}') || '').includes('\"throw.speed_mps\":\"21\"')"
    )
    _open(page, live_server + "/")
    assert page.locator('[data-key="boomerang.arms[1].length_m"]').input_value() == "0.18"
    assert page.locator('#form-fields [data-key="throw.speed_mps"]').input_value() == "21"
    assert page.locator("#pf-active").is_checked()
    page.locator("#status").filter(has_text="your last design is back").wait_for(timeout=5_000)
    # still an edited design after the reload: a preset asks first
    page.select_option("#pf-preset", "triblader-52g")
    page.locator("#design-confirm").wait_for(state="visible", timeout=5_000)


CORRUPT = [
    "{not json",
    "[]",
    json.dumps({"v": 1, "current": {"form": {"throw.speed_mps": {"x": 1}}}, "designs": "x"}),
    json.dumps({"v": 1, "current": {"form": {}, "planform": {"table": {"arms": "zzz"}}}}),
    json.dumps({"v": 1, "designs": [{"name": 5}, {"name": "a", "snapshot": None}]}),
    json.dumps({"v": 0, "current": {"form": {"throw.speed_mps": "99"}, "planform": None}}),
]


def test_a_corrupt_or_old_store_is_ignored(page, live_server):
    speed = page.locator('#form-fields [data-key="throw.speed_mps"]')
    default = speed.input_value()
    for raw in CORRUPT:
        page.goto(live_server + "/api/limits")  # no page script left to write the store
        page.evaluate("([k, v]) => localStorage.setItem(k, v)", [STORE, raw])
        _open(page, live_server + "/")
        assert speed.input_value() == default, raw
        assert page.locator("#designs-box").is_hidden(), raw
        page.locator("#status.error").filter(has_text="ignored").wait_for(timeout=5_000)
    # and the page still works: a planform draws
    _start_from(page, "paper-v120", 2)


def test_undo_gives_back_the_previous_value(page):
    mass = page.locator('#form-fields [data-key="boomerang.mass_kg"]')
    before = mass.input_value()
    assert page.locator("#design-undo").is_disabled()
    mass.fill("0.07")
    _settled(page)
    page.locator("header").click()  # focus out of the text field: Ctrl+Z is the page's
    page.keyboard.press("Control+z")
    assert mass.input_value() == before
    _start_from(page, "paper-v120", 2)
    length = page.locator('[data-key="boomerang.arms[0].length_m"]')
    typed = length.input_value()
    length.fill("0.25")
    _settled(page)
    page.click("#design-undo")
    assert length.input_value() == typed
    page.click("#design-undo")  # before the preset: no planform
    assert page.locator("#pf-arms thead th").count() == 1  # the key column only
    assert page.locator("#pf-body").is_hidden()


def test_an_added_mass_is_sent_and_changes_the_mass_properties(page):
    _start_from(page, "triblader-52g", 3)
    assert _prop(page, "I_xy") == "0 kg m²"  # rounding noise of 1e-20 is shown as 0
    bare = planform_report(preset_planform("triblader-52g"))["mass_kg"]
    assert _prop(page, "mass_kg") == f"{bare * 1000:.1f} g"
    izz = _prop(page, "I_zz")
    page.click("#ms-add")
    row = page.locator("#ms-table tbody tr").nth(0)
    with page.expect_request(
        lambda r: "/api/planform" in r.url and '"position_m":[0.1,0]' in (r.post_data or ""),
        timeout=10_000,
    ) as sent:
        row.locator('[data-name="mass_kg"]').fill("0.01")
        row.locator('[data-name="x"]').fill("0.1")
    assert json.loads(sent.value.post_data)["masses"] == [{"mass_kg": 0.01, "position_m": [0.1, 0]}]
    mass = page.locator("#pf-props tr[data-key='mass_kg'] td").nth(1)
    mass.filter(has_text=f"{(bare + 0.01) * 1000:.1f} g").wait_for(timeout=10_000)
    assert _prop(page, "I_zz") != izz
    flown = page.evaluate(
        "() => window.boomsimEditors.map((e) => { const c = {}; e.read && e.read(c); return c; })"
    )
    assert {"mass_kg": 0.01, "position_m": [0.1, 0]} in flown[0]["boomerang"]["masses"]

    row.locator('[data-name="mass_kg"]').fill("2")
    error = page.locator('#ms-errors [data-error-for="boomerang.masses[0].mass_kg"]')
    error.filter(has_text="allowed range (0, 1]").wait_for(timeout=10_000)
    assert "boomerang.masses[0].mass_kg = 2" in error.inner_text()
    row.locator("button").click()  # removed: the bare mass again
    mass.filter(has_text=f"{bare * 1000:.1f} g").wait_for(timeout=10_000)


ASSESSED = {
    "throw": {"throw.speed_mps": 24.0, "throw.spin_hz": 10.0, "throw.launch_angle_deg": 72.0},
    "returned": True,
    "catch_rate": 0.3,
    "miss_p50_m": 1.0,
    "miss_p95_m": 3.0,
    "max_range_m": 20.0,
    "max_height_m": 5.0,
    "flight_time_s": 4.0,
    "model": "paper",
    "n": 50,
    "n_failed": 0,
    "envelope": {},
    "pressed": False,
    "message": "comes back",
    "config": {},
}


def test_an_assessment_is_marked_stale_once_the_design_changes(page):
    # the assessment's numbers are the route's: this tests the page, not the search
    page.route(
        "**/api/assess",
        lambda route: route.fulfill(
            status=200, content_type="application/json", body=json.dumps(ASSESSED)
        ),
    )
    if page.locator("#assess").is_disabled():
        pytest.skip("this boomsim has no tuner: the Assess button is off")
    page.click("#assess")
    angle = page.locator("#assess-result tr[data-key='throw.launch_angle_deg'] td").nth(1)
    angle.wait_for(timeout=10_000)
    assert angle.inner_text() == "72 (layover 18°)"
    result = page.locator("#assess-result")
    assert "stale" not in (result.get_attribute("class") or "")
    page.locator('#form-fields [data-key="boomerang.mass_kg"]').fill("0.07")
    page.locator("#assess-stale").filter(has_text="Stale").wait_for(timeout=5_000)
    assert "stale" in result.get_attribute("class")
    # the throw is only where the search starts: no staleness of its own
    page.locator('#form-fields [data-key="throw.speed_mps"]').fill("23")
    page.locator("header").click()
    page.click("#design-undo")
    page.click("#design-undo")
    page.locator("#assess-stale").filter(has_text="Stale").wait_for(state="detached", timeout=5_000)
    assert "stale" not in (result.get_attribute("class") or "")


def test_labels_carry_units_and_the_launch_angle_its_layover(page):
    label = page.locator('label[for="f-throw-speed_mps"]').inner_text()
    assert label == "speed_mps [m/s]"
    page.locator('#form-fields [data-key="throw.launch_angle_deg"]').fill("70")
    page.locator("#layover-note").filter(has_text="layover 20°").wait_for(timeout=5_000)


@pytest.mark.parametrize("name", ["readable.js", "compare.js", "masses.js", "designs.js"])
def test_the_page_loads_the_design_scripts(client, name):
    """Without a browser too: the page names each script, and the server sends it as JavaScript."""
    assert f'<script src="/static/{name}" defer></script>' in client.get("/").text
    script = client.get(f"/static/{name}")
    assert script.status_code == 200
    assert "javascript" in script.headers["content-type"]
    assert '"use strict";' in script.text


def test_the_summary_labels_are_the_cli_tables(client):
    labels = client.get("/api/labels").json()["summary"]
    assert labels == SUMMARY_LABELS
    assert set(SUMMARY_KEYS) <= set(labels)
