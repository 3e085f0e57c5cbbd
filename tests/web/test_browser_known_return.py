"""The page's Known return button in a real browser (Debian's chromium, Playwright; skips
without it): it flies the preset's known returning 6-DOF throw, as ``boomsim fly --known-throw``.

Oracles: the form holds ``boomsim.presets.returning_throw``'s values after the click (the same
numbers the CLI flies), and ``paper-v120``'s known return comes back (docs/model.md: 0.02 m); a
preset without one, or the planform editor's arms, is refused in the status line (naming the
presets that have one).
"""

from __future__ import annotations

from boomsim.presets import RETURNING_THROWS, returning_throw


def test_known_return_fills_the_form_and_flies_it(browser, live_server, watch_page):
    page = browser.new_page(viewport={"width": 1400, "height": 1000})
    problems = watch_page(page)
    page.goto(live_server + "/")
    page.wait_for_selector("body[data-ready='1']", timeout=30_000)
    preset = page.locator('#form-fields [data-key="boomerang.preset"]')
    status = page.locator("#status")

    # the planform editor's own arms are not the preset's: said, nothing flown
    page.select_option("#pf-preset", "paper-v120")
    page.wait_for_function("() => window.boomsimPlanform.active()", timeout=30_000)
    page.click("#known-throw")
    assert status.inner_text().startswith("not thrown: the known return is a preset's")
    page.uncheck("#pf-active")

    # no known return: said, with the presets that have one; nothing flown
    preset.select_option("paper-typical")
    if page.is_visible("#design-confirm"):  # the planform's arms count as edits: replace them
        page.click("#design-replace")
    assert preset.input_value() == "paper-typical"
    page.click("#known-throw")
    assert "error" in (status.get_attribute("class") or "")
    text = status.inner_text()
    assert text.startswith("not thrown: preset paper-typical has no known return")
    assert all(name in text for name in RETURNING_THROWS)
    assert page.locator("#plot-top .main-svg").count() == 0

    preset.select_option("paper-v120")
    page.click("#known-throw")
    # the first 6-DOF flight after a source change compiles the kernels
    status.filter(has_text="known return of paper-v120: came back to").wait_for(timeout=240_000)
    for key, value in returning_throw("paper-v120").items():
        field = page.locator(f'#form-fields [data-key="{key}"]')
        if isinstance(value, bool):
            assert field.is_checked() == value, key
        elif isinstance(value, float):
            assert float(field.input_value()) == value, key
        else:
            assert field.input_value() == value, key
    assert page.is_checked('input[name="pf-model"][value="bet"]')  # the switch followed
    model = page.locator("#summary tr[data-key='model'] td").nth(1).inner_text()
    assert model == "bet"

    # one known return after another: each on the defaults, not on the options the last one set
    # (the review: sport-triblader after azuma-120 kept its elliptic loading and missed by 20 m)
    for name in ("azuma-120", "sport-triblader"):
        preset.select_option(name)
        page.click("#known-throw")
        status.filter(has_text=f"known return of {name}: came back to").wait_for(timeout=240_000)
    loading = page.locator('#form-fields [data-key="model.span_loading"]').input_value()
    assert loading == "lifting-line"  # the default again, azuma-120's elliptic gone
    assert not problems, problems
