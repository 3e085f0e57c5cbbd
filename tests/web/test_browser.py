"""The page in a real browser: Debian's chromium driven by Playwright (never a downloaded one).

``scripts/install-browser.sh`` installs chromium with apt-get; without it this test skips. Set
``BOOMSIM_WEB_SCREENSHOT=docs/img/web.png`` to also write the documentation's screenshot.
"""

from __future__ import annotations

import os
import re
import shutil

import pytest


def test_page_throws_and_shows_the_flight(browser, live_server, tmp_path, watch_page):
    page = browser.new_page(viewport={"width": 1400, "height": 1000})
    # The one error response expected is the 422 of the out-of-range value below.
    problems = watch_page(page, expected=lambda r: r.status == 422)
    page.goto(live_server + "/")
    page.wait_for_selector("body[data-ready='1']", timeout=30_000)

    speed = page.locator('[data-key="throw.speed_mps"]')
    # An out-of-range value: the server's message appears next to its field, nothing is flown.
    speed.fill("-3")
    page.click("#throw")
    error = page.locator('[data-error-for="throw.speed_mps"]')
    error.filter(has_text="greater than or equal to 0.1").wait_for(timeout=30_000)
    assert "allowed range" in error.inner_text()
    assert page.locator("#plot-3d .main-svg").count() == 0

    speed.fill("22")
    page.click("#throw")
    # The first flight after a source change compiles the kernels (a minute or more on 2 cores).
    page.wait_for_selector("#plot-top .main-svg", timeout=240_000)
    page.wait_for_selector("#summary tr[data-key='returned']", timeout=30_000)
    assert error.inner_text() == ""
    assert page.locator("#plot-3d .main-svg").count() >= 1
    assert page.locator("#plot-theta .main-svg").count() >= 1
    returned = page.locator("#summary tr[data-key='returned'] td").nth(1).inner_text()
    assert returned in ("true", "false")
    model = page.locator("#summary tr[data-key='model'] td").nth(1).inner_text()
    assert model == "paper"

    # Keep it and throw again with another spin: the table compares the two.
    page.check("#compare")
    page.locator('[data-key="throw.spin_hz"]').fill("11")
    page.click("#throw")
    page.wait_for_selector("#summary th:nth-child(3)", timeout=30_000)
    assert page.locator("#summary thead th").all_inner_texts() == [
        "key",
        "this throw",
        "previous",
    ]

    page.locator("#summary").scroll_into_view_if_needed()
    shot = tmp_path / "web.png"
    page.screenshot(path=str(shot), full_page=True)
    assert shot.stat().st_size > 10_000
    target = os.environ.get("BOOMSIM_WEB_SCREENSHOT")
    if target:
        shutil.copyfile(shot, target)
    assert not problems, problems
    page.close()


def test_tune_button_fills_the_launch(browser, live_server):
    try:
        from boomsim.studies import tune  # noqa: F401
    except ImportError:
        pytest.skip("boomsim.studies.tune is not there yet (the button is disabled)")
    page = browser.new_page(viewport={"width": 1400, "height": 1000})
    page.goto(live_server + "/")
    page.wait_for_selector("body[data-ready='1']", timeout=30_000)
    presets = page.locator('[data-key="boomerang.preset"] option').all_inner_texts()
    if "triblader-52g" in presets:  # a preset fills in the boomerang
        page.select_option('[data-key="boomerang.preset"]', "triblader-52g")
        assert page.locator('[data-key="boomerang.blades"]').input_value() == "3"
    speed = page.locator('[data-key="throw.speed_mps"]')
    speed.fill("14")
    # The first tune after a source change compiles the tuner's kernels: allow for it.
    with page.expect_response("**/api/tune", timeout=180_000) as answer:
        page.click("#tune")
    values = answer.value.json()["values"]
    page.locator("#status").filter(has_text="throw.speed_mps = ").wait_for(timeout=30_000)
    page.wait_for_selector("#summary tr[data-key='returned']", timeout=30_000)
    for key, value in values.items():  # the form holds what the tuner found
        field = page.locator(f'[data-key="{key}"]')
        assert float(field.input_value()) == pytest.approx(value), key
    page.close()


# Records every text the status line shows, so that a message shown for a moment is seen.
STATUS_LOG = """
window.__statusLog = [];
new MutationObserver(() => {
  const box = document.getElementById("status");
  const log = window.__statusLog;
  if (box && log[log.length - 1] !== box.textContent) log.push(box.textContent);
}).observe(document, { subtree: true, childList: true, characterData: true });
"""


def _busy_server(page, answers_429: int) -> list[str]:
    """Answer the first ``answers_429`` POSTs to /api/fly with HTTP 429, then pass them on."""
    seen: list[str] = []

    def handle(route):
        seen.append(route.request.method)
        if len(seen) <= answers_429:
            route.fulfill(
                status=429,
                headers={"Retry-After": "0"},
                content_type="application/json",
                body='{"detail": [{"loc": ["server"], "msg": "busy", "type": "busy"}]}',
            )
        else:
            route.continue_()

    page.route("**/api/fly", handle)
    return seen


def test_busy_server_is_retried_with_a_message(browser, live_server):
    """Two 429s, then the real server: the page says "busy, retrying" and flies on try 3.

    Oracle: the request count seen by the interception (deterministic: no timing asserted).
    """
    page = browser.new_page(viewport={"width": 1400, "height": 1000})
    page.add_init_script(STATUS_LOG)
    page.goto(live_server + "/")
    page.wait_for_selector("body[data-ready='1']", timeout=30_000)
    seen = _busy_server(page, answers_429=2)
    page.click("#throw")
    page.wait_for_selector("#summary tr[data-key='returned']", timeout=60_000)
    log = page.evaluate("window.__statusLog")
    assert len(seen) == 3, seen
    busy = [t for t in log if t.startswith("busy, retrying")]
    assert busy == [
        "busy, retrying (try 2 of 4 in 0.5 s)…",
        "busy, retrying (try 3 of 4 in 1.0 s)…",
    ]
    # a return says how near (a turn 50 m out "came back" too)
    verdicts = (
        r"(came back to [\d.]+ m of the thrower"
        r"|turned back, [\d.]+ m from the thrower .*|did not come back)"
    )
    assert re.match(verdicts + " after", log[-1]), log
    page.close()


def test_busy_server_gives_up_after_a_few_tries(browser, live_server):
    """Always 429: exactly 4 tries, then one clear message, and the Throw button works again."""
    page = browser.new_page(viewport={"width": 1400, "height": 1000})
    page.goto(live_server + "/")
    page.wait_for_selector("body[data-ready='1']", timeout=30_000)
    seen = _busy_server(page, answers_429=1_000)
    page.click("#throw")
    status = page.locator("#status.error")
    status.filter(has_text="busy with other simulations").wait_for(timeout=30_000)
    assert status.inner_text() == (
        "not thrown: the server is busy with other simulations (tried 4 times); "
        "try again in a minute"
    )
    assert len(seen) == 4, seen
    assert page.locator("#throw").is_enabled()
    page.close()
