"""The page's advice panel, in a real browser: the ranked sentences and the before/after tracks.

Oracle: the library's ``advise`` of the very request the page sent (its config and symptom):
the panel lists its sentences in its order, draws the chosen adjustment's track over the base
throw's in its own plot and on the page's top view, and a click on another sentence draws that
one instead.
"""

from __future__ import annotations

from boomsim.config import config_from_dict
from boomsim.studies.advise import advise


def test_the_advice_panel_lists_the_sentences_and_draws_the_tracks(
    browser, live_server, watch_page
):
    page = browser.new_page(viewport={"width": 1400, "height": 1000})
    problems = watch_page(page)
    page.goto(live_server + "/")
    page.wait_for_selector("body[data-ready='1']", timeout=30_000)
    with page.expect_response("**/api/fly", timeout=120_000):
        page.click("#throw")  # the page's top view, which the advice draws over
    page.wait_for_function(
        "() => (document.getElementById('plot-top').data || []).length > 0", timeout=30_000
    )
    page.select_option("#advise-symptom", "short-flight")
    with page.expect_response("**/api/advise", timeout=120_000) as answer:
        page.click("#advise")
    sent = answer.value.request.post_data_json
    assert sent["symptom"] == "short-flight"
    expected = advise(config_from_dict(sent["config"]), "short-flight")
    page.wait_for_selector("#advise-list li", timeout=30_000)
    items = page.locator("#advise-list li")
    assert items.all_inner_texts() == [a.sentence for a in expected.advice]
    assert f"Answered by the paper's model (paper). {expected.as_thrown}" == page.inner_text(
        "#advise-model"
    )
    names = page.evaluate("() => document.getElementById('plot-advise').data.map((t) => t.name)")
    assert names[:2] == ["as thrown", expected.advice[0].action]
    overlay = page.evaluate(
        "() => document.getElementById('plot-top').data.filter((t) => t.meta === 'advice')"
        ".map((t) => t.name)"
    )
    assert overlay == ["advice: as thrown", f"advice: {expected.advice[0].action}"]
    items.nth(1).click()
    assert "selected" in (items.nth(1).get_attribute("class") or "")
    assert "selected" not in (items.nth(0).get_attribute("class") or "")
    second = page.evaluate("() => document.getElementById('plot-advise').data[1].name")
    assert second == expected.advice[1].action
    overlay = page.evaluate(
        "() => document.getElementById('plot-top').data.filter((t) => t.meta === 'advice').length"
    )
    assert overlay == 2  # the earlier overlay replaced, not stacked
    assert not problems, problems
    page.close()
