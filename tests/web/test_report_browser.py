"""A ``--report`` page opened from a file in Debian's chromium makes no network request.

Every request the page makes is recorded twice — Playwright's ``request`` event and the DevTools
protocol's ``Network.requestWillBeSent`` — and each must stay on ``file://`` (or be an inline
``data:``/``blob:`` URL); any other is also aborted, so a failing run fetches nothing either.
The plotly figures must have drawn (their ``.main-svg``). Skips without chromium, like
test_browser.py (scripts/install-browser.sh; BOOMSIM_SKIP_BROWSER=1).
"""

from __future__ import annotations

import boomsim

LOCAL = ("file://", "data:", "blob:", "about:")


def test_report_opens_offline_and_draws(browser, tmp_path, watch_page):
    path = boomsim.simulate(boomsim.default_config()).report(tmp_path / "flight.html")
    context = browser.new_context(viewport={"width": 1200, "height": 900})
    context.route(
        "**/*",
        lambda route: route.continue_() if route.request.url.startswith(LOCAL) else route.abort(),
    )
    page = context.new_page()
    seen: list[str] = []
    page.on("request", lambda request: seen.append(request.url))
    cdp = context.new_cdp_session(page)
    cdp.send("Network.enable")
    cdp.on("Network.requestWillBeSent", lambda event: seen.append(event["request"]["url"]))
    problems = watch_page(page)
    page.goto(path.as_uri())
    page.wait_for_selector("#boomsim-figure-2 .main-svg", timeout=60_000)  # the top view
    page.wait_for_selector("#boomsim-summary tr[data-key='returned']", timeout=10_000)
    page.wait_for_load_state("networkidle")
    assert page.locator(".js-plotly-plot").count() == 3
    assert path.as_uri() in seen
    assert [url for url in seen if not url.startswith(LOCAL)] == []
    assert not problems, problems
    context.close()
