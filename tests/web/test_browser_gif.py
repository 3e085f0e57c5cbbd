"""The page's "Download GIF" in a real browser: the button downloads the flight as a GIF.

Oracle: the downloaded file (Pillow reads it: a GIF of several frames). ``browser`` and
BOOMSIM_SKIP_BROWSER are in ``conftest.py``.
"""

from __future__ import annotations

import pytest

PIL = pytest.importorskip("PIL.Image")


def test_download_gif_button_saves_the_animation(browser, live_server, tmp_path, watch_page):
    page = browser.new_page(accept_downloads=True)
    problems = watch_page(page)
    page.goto(live_server + "/")
    page.wait_for_selector("body[data-ready='1']", timeout=30_000)
    with page.expect_download(timeout=240_000) as info:
        page.click("#download-gif")
    download = info.value
    assert download.suggested_filename == "flight.gif"
    path = tmp_path / "flight.gif"
    download.save_as(path)
    image = PIL.open(path)
    assert image.format == "GIF" and image.n_frames >= 2
    assert problems == []
