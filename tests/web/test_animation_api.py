"""``POST /api/animation.gif``: the page's "Download GIF" — the flight as an animation.

Oracle: the GIF itself (Pillow reads it back: its frame count is the server's bound, its first
and last frames differ) and the API's error shape for a bad config.
"""

from __future__ import annotations

import io

import pytest

PIL = pytest.importorskip("PIL.Image")


def test_animation_is_a_bounded_gif(client):
    from boomsim.web.app import ANIMATION_FRAMES

    response = client.post("/api/animation.gif", json={"solver": {"max_time_s": 2.0}})
    assert response.status_code == 200, response.text
    assert response.headers["content-type"] == "image/gif"
    assert 'filename="flight.gif"' in response.headers["content-disposition"]
    image = PIL.open(io.BytesIO(response.content))
    assert 2 <= image.n_frames <= ANIMATION_FRAMES
    first = image.convert("RGB").tobytes()
    image.seek(image.n_frames - 1)
    assert image.convert("RGB").tobytes() != first


def test_bad_config_is_the_apis_422(client):
    response = client.post("/api/animation.gif", json={"throw": {"speed_mps": -1}})
    assert response.status_code == 422
    assert response.json()["detail"][0]["loc"] == "throw.speed_mps"
