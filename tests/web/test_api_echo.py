"""A request's own text is never echoed back whole (issue 19, part 2, item 7): a 64 KB ``free``
list or ``sigma_m`` string comes back cut short, as every config message does (short_repr).

Oracle: the message is about the field, names it, and stays under a few hundred characters.
"""

from __future__ import annotations

import pytest

BIG = "x" * 30_000
TRACK = "t_s,x_m,y_m\n" + "".join(f"{i / 10},{i},0\n" for i in range(6))


@pytest.mark.parametrize(
    ("path", "body", "loc"),
    [
        ("/api/tune", {"free": BIG}, "free"),
        ("/api/tune", {"free": [BIG]}, "free"),
        ("/api/fit", {"track_csv": TRACK, "free": BIG}, "free"),
        ("/api/fit", {"track_csv": TRACK, "sigma_m": BIG}, "body.sigma_m"),
        ("/api/fit", {"track_csv": TRACK, "loss": [BIG]}, "body.loss"),
        ("/api/tune", {"config": BIG}, "config"),
    ],
)
def test_a_huge_value_is_not_echoed_whole(client, path, body, loc):
    response = client.post(path, json=body)
    assert response.status_code == 422, response.text[:300]
    detail = response.json()["detail"][0]
    assert detail["loc"] == loc and len(detail["msg"]) < 300, detail["msg"][:300]
