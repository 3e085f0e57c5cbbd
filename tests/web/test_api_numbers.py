"""Huge and non-finite numbers in request bodies (issue 19, part 2, item 3).

Oracle: docs/web.md's error shape — a 422 ``{"detail": [{"loc": KEY, "msg": ...}]}`` whose
``loc`` is the key the number sits at — on every JSON endpoint and on ``/api/toml``; never a 500,
and the keep-alive connection is kept (the next request on the same client succeeds).
"""

from __future__ import annotations

import pytest

HUGE = "1" * 5000  # written where a case has "@"


@pytest.mark.parametrize(
    ("path", "body", "loc"),
    [
        ("/api/fly", '{"throw": {"speed_mps": @}}', "throw.speed_mps"),
        ("/api/flight.csv", '{"throw": {"speed_mps": @}}', "throw.speed_mps"),
        ("/api/config.toml", '{"throw": {"speed_mps": @}}', "throw.speed_mps"),
        ("/api/planform", '{"boomerang": {"radius_m": @}}', "boomerang.radius_m"),
        ("/api/assess", '{"config": {}, "n": @}', "n"),
        ("/api/tune", '{"config": {"throw": {"speed_mps": @}}}', "config.throw.speed_mps"),
        ("/api/fit", '{"track_csv": "t_s,x_m,y_m\\n0,0,0\\n", "sigma_m": @}', "sigma_m"),
        ("/api/fly", '{"throw": {"speed_mps": 1e999}}', "throw.speed_mps"),
        ("/api/fly", '{"throw": {"speed_mps": NaN}}', "throw.speed_mps"),
        ("/api/fit", '{"track_csv": "t", "sigma_m": -Infinity}', "sigma_m"),
        ("/api/fly", HUGE, "body"),
        ("/api/toml", "[throw]\nspeed_mps = @\n", "throw.speed_mps"),
    ],
)
def test_a_huge_number_is_a_422_naming_its_key(client, path, body, loc):
    body = body.replace("@", HUGE)
    response = client.post(path, content=body, headers={"content-type": "application/json"})
    assert response.status_code == 422, response.text[:300]
    detail = response.json()["detail"]
    assert detail[0]["loc"] == loc, detail
    assert len(detail[0]["msg"]) < 300
    # the connection is still good
    assert client.get("/api/limits").status_code == 200
