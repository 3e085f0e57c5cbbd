"""``POST /api/planform`` with ``boomerang.masses``: the report carries them, a bad one is a 422.

Oracle: the library's :func:`planform_report` of the same table (the endpoint only carries it).
"""

from __future__ import annotations

import pytest

from boomsim.models.bet.report import planform_report

COIN = {"mass_kg": 0.0075, "position_m": [0.12, 0.03], "label": "coin"}


def test_the_planform_endpoint_returns_the_masses(client):
    table = {"preset": "paper-v120", "masses": [COIN]}
    response = client.post("/api/planform", json=table)
    assert response.status_code == 200, response.text
    body = response.json()
    expected = planform_report(table)
    assert body["masses"] == [{**COIN, "position_m": [0.12, 0.03, 0.0]}]
    assert body["mass_kg"] == pytest.approx(expected["mass_kg"])
    assert body["com_m"] == pytest.approx(expected["com_m"])
    left = client.post("/api/planform?handedness=left", json=table).json()
    assert left["masses"][0]["position_m"] == [0.12, -0.03, 0.0]  # drawn as the thrower holds it


def test_a_bad_mass_is_a_422_naming_its_key(client):
    table = {"preset": "paper-v120", "masses": [COIN, {"mass_kg": 2.0, "position_m": [0, 0]}]}
    response = client.post("/api/planform", json=table)
    assert response.status_code == 422
    detail = response.json()["detail"]
    assert any(d["loc"] == "boomerang.masses[1].mass_kg" for d in detail), detail
    assert any("(0, 1]" in d["msg"] for d in detail), detail
