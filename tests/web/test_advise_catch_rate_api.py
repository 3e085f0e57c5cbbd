"""``POST /api/advise`` with ``"symptom": "low-catch-rate"``: bounded throws, the library's answer.

Oracles: the library's ``advise`` for the same config, throws and seed; the API's error shape
(``detail[].loc`` names the field, the message its value and the allowed range).
"""

from __future__ import annotations

import pytest

from boomsim.config import config_from_dict
from boomsim.studies.advise import advise
from boomsim.web.advise import MAX_THROWS


def test_the_catch_rate_advice_is_the_librarys(client):
    body = {"symptom": "low-catch-rate", "only": ["layover"], "throws": 5, "seed": 2}
    response = client.post("/api/advise", json=body)
    assert response.status_code == 200, response.text
    data = response.json()
    expected = advise(config_from_dict({}), "low-catch-rate", kinds=("layover",), throws=5, seed=2)
    assert [row["sentence"] for row in data["advice"]] == [a.sentence for a in expected.advice]
    assert data["scatter_note"] == expected.scatter_note
    assert data["scatter"]["throws"] == 5 and data["flights"] == expected.flights
    assert [row["caught_throws"] for row in data["advice"]] == [
        a.scatter.caught for a in expected.advice
    ]
    assert all(row["track"] for row in data["advice"])


@pytest.mark.parametrize(
    ("body", "loc", "words"),
    [
        ({"throws": MAX_THROWS + 1}, "throws", f"throws = {MAX_THROWS + 1}: a whole number, "),
        ({"throws": 0}, "throws", f"allowed [1, {MAX_THROWS}]"),
        ({"throws": "5"}, "throws", "throws = '5': a whole number"),
        ({"throws": 2.5}, "throws", "throws = 2.5"),
        ({"seed": -1}, "seed", "seed = -1: a whole number, allowed [0, 4294967295]"),
        ({"seed": True}, "seed", "seed = true"),  # as JSON spells it
    ],
)
def test_bad_throws_or_seed_is_json_naming_the_field(client, body, loc, words):
    response = client.post("/api/advise", json={"symptom": "low-catch-rate", **body})
    assert response.status_code == 422, response.text
    (detail,) = response.json()["detail"]
    assert detail["loc"] == loc
    assert words in detail["msg"]


def test_throws_without_the_catch_rate_symptom_is_refused(client):
    response = client.post("/api/advise", json={"symptom": "lands-short", "throws": 5})
    assert response.status_code == 422, response.text
    (detail,) = response.json()["detail"]
    assert detail["loc"] == "throws"
    assert "only with symptom low-catch-rate" in detail["msg"]


def test_the_page_offers_the_catch_rate(client):
    script = client.get("/static/advise.js").text
    assert '"low-catch-rate"' in script and "body.throws = THROWS" in script
    assert f"at most {MAX_THROWS}" in script
    assert ".innerHTML" not in script


def test_the_catch_radius_is_the_librarys(client):
    body = {"symptom": "low-catch-rate", "only": ["layover"], "throws": 5, "catch_radius_m": 20}
    response = client.post("/api/advise", json=body)
    assert response.status_code == 200, response.text
    data = response.json()
    expected = advise(
        config_from_dict({}), "low-catch-rate", kinds=("layover",), throws=5, catch_radius_m=20
    )
    assert data["catch_radius_m"] == 20.0 and data["scatter_note"] == expected.scatter_note
    assert "within 20 m" in data["scatter_note"]
    assert [row["caught_throws"] for row in data["advice"]] == [
        a.scatter.caught for a in expected.advice
    ]


@pytest.mark.parametrize("bad", [25, 0.4, "2", False])
def test_a_catch_radius_out_of_range_is_refused(client, bad):
    response = client.post("/api/advise", json={"catch_radius_m": bad})
    assert response.status_code == 422
    (detail,) = response.json()["detail"]
    assert detail["loc"] == "catch_radius_m" and "allowed 0.5 to 20 m" in detail["msg"]
