"""The designer's page with added masses (``[[boomerang.masses]]``), in a real browser.

Oracle: the planform report of the same table (``planform_report``): the page shows its total
mass and lists each mass; the masses survive the editor (the config the page sends back holds
them), and a label that looks like markup is shown as typed.
"""

from __future__ import annotations

from boomsim.models.bet.report import planform_report

TOML = """
[boomerang]
mass_kg = 0.06
thickness_m = 0.004
[[boomerang.arms]]
length_m = 0.3
root_chord_m = 0.05
[[boomerang.masses]]
mass_kg = 0.0075
position_m = [0.25, 0.01]
label = "<b>tip</b>"
[model]
name = "bet"
"""


def test_the_page_shows_and_keeps_the_added_masses(browser, live_server, watch_page):
    page = browser.new_page(viewport={"width": 1400, "height": 1000})
    problems = watch_page(page)
    page.goto(live_server + "/")
    page.wait_for_selector("body[data-ready='1']", timeout=30_000)
    page.locator("#paste summary").click()
    page.locator("#toml-text").fill(TOML)
    page.click("#load-toml")
    row = page.locator("#pf-props tr[data-key='masses[0]']")
    row.wait_for(timeout=30_000)
    cells = row.locator("td")
    assert cells.nth(1).inner_text() == "7.5 g"
    assert cells.nth(2).inner_text() == "at (250.0, 10.0) mm <b>tip</b>"
    assert row.locator("b").count() == 0
    expected = planform_report(
        {
            "mass_kg": 0.06,
            "thickness_m": 0.004,
            "arms": [{"length_m": 0.3, "root_chord_m": 0.05}],
            "masses": [{"mass_kg": 0.0075, "position_m": [0.25, 0.01]}],
        }
    )
    mass = page.locator("#pf-props tr[data-key='mass_kg'] td").nth(1).inner_text()
    assert mass == f"{expected['mass_kg'] * 1000:.1f} g"  # 67.5 g: the plate and the mass
    names = page.evaluate("() => document.getElementById('plot-planform').data.map((t) => t.name)")
    assert "added masses" in names
    sent = page.evaluate(
        "() => window.boomsimEditors.map((e) => { const c = {}; e.read && e.read(c); return c; })"
    )
    masses = next(c["boomerang"]["masses"] for c in sent if "boomerang" in c)
    assert masses == [{"mass_kg": 0.0075, "position_m": [0.25, 0.01], "label": "<b>tip</b>"}]
    assert not problems, problems
    page.close()
