"""``POST /api/optimize``: a bounded optimisation for the page; bad input is JSON naming the field.

Oracles: the library's ``optimize`` for the same request (the same seed gives the same designs,
so the same best design and table), the request's own bounds (every design lies in the box), the
server's caps (a request over them is refused before anything flies) and the API's error shape.
The searches are tiny paper-model ones (a few seconds).
"""

from __future__ import annotations

import tomllib

import pytest

from boomsim.config import config_from_dict
from boomsim.studies.optimize import optimize
from boomsim.web import Limits, create_app
from boomsim.web.optimize import OptimizeLimits

BODY = {
    "config": {},
    "vary": {"throw.spin_hz": [8, 14], "throw.launch_angle_deg": [60, 80]},
    "objective": "accuracy",
    "budget": 16,
    "seed": 3,
}


def test_the_answer_is_the_librarys_with_a_table_and_the_best_toml(client):
    response = client.post("/api/optimize", json=BODY)
    assert response.status_code == 200, response.text
    data = response.json()
    box = {k: tuple(v) for k, v in BODY["vary"].items()}
    expected = optimize(config_from_dict({}), box, "accuracy", budget=16, seed=3, backend="serial")
    assert data["values"] == pytest.approx(expected.values)
    assert data["feasible"] == expected.feasible and data["nfev"] == expected.nfev <= 16
    assert data["config"] == expected.config.to_dict()
    assert tomllib.loads(data["toml"]) == tomllib.loads(expected.to_toml())
    columns, rows = data["table"]["columns"], data["table"]["rows"]
    assert columns[:4] == ["eval", "generation", "throw.spin_hz", "throw.launch_angle_deg"]
    assert len(rows) == data["nfev"]
    for row in rows:
        assert 8 <= row[2] <= 14 and 60 <= row[3] <= 80
    assert "files" not in data  # nothing was written


def test_an_arm_key_and_a_catch_rate(client):
    body = {
        "config": {"boomerang": {"preset": "paper-v120"}},
        "vary": {"boomerang.arms[*].root_pitch_deg": [2, 8]},
        "objective": "catch-rate",
        "budget": 5,
        "throws": 2,
    }
    response = client.post("/api/optimize", json=body)
    assert response.status_code == 200, response.text
    data = response.json()
    pitch = data["values"]["boomerang.arms[*].root_pitch_deg"]
    arms = data["config"]["boomerang"]["arms"]
    assert len(arms) == 2 and all(a["root_pitch_deg"] == pytest.approx(pitch) for a in arms)
    assert data["flights"] == 5 * 3
    assert 0.0 <= data["metrics"]["catch_rate"] <= 1.0


def test_the_catch_radius_is_the_librarys(client):
    body = {**BODY, "objective": "fast-catch", "catch_radius_m": 15}
    response = client.post("/api/optimize", json=body)
    assert response.status_code == 200, response.text
    data = response.json()
    box = {k: tuple(v) for k, v in BODY["vary"].items()}
    expected = optimize(
        config_from_dict({}), box, "fast-catch", budget=16, seed=3, backend="serial",
        catch_radius_m=15,
    )  # fmt: skip
    assert data["catch_radius_m"] == 15.0 and data["values"] == pytest.approx(expected.values)
    feasible = data["table"]["columns"].index("feasible")  # fast-catch must be caught
    assert [row[feasible] for row in data["table"]["rows"]] == expected.table["caught"].tolist()
    assert any(expected.table["caught"])  # 15 m catches some of these throws


def test_the_limits_name_the_caps_and_the_objectives(client):
    caps = client.get("/api/limits").json()["optimize"]
    assert caps["max_keys"] == OptimizeLimits().max_keys
    assert set(caps["objectives"]) == {
        "catch-rate", "loop-size", "time-aloft", "fast-catch", "accuracy", "mass",
    }  # fmt: skip


@pytest.mark.parametrize(
    ("change", "loc", "words"),
    [
        ({"objective": "speed"}, "objective", "objective = 'speed': allowed catch-rate"),
        ({"objective": None}, "objective", "allowed catch-rate"),
        ({"vary": {}}, "vary", "give an object {KEY: [LO, HI]}"),
        ({"vary": {"throw.spin_hz": [8, "x"]}}, "vary", "need [LO, HI], two finite numbers"),
        ({"vary": {"throw.spin_hz": [8, 100]}}, "vary", "throw.spin_hz allows (0, 60]"),
        ({"vary": {"boomerang.arms[0].dihedral_deg": [0, 3]}}, "vary", "dihedral is coning_deg"),
        ({"vary": {f"throw.k{i}": [0, 1] for i in range(4)}}, "vary", "4 keys, at most 3"),
        ({"vary": {"boomerang.arms[0].coning_deg": [0, 3]}}, "vary", "has no boomerang.arms"),
        ({"budget": 0}, "budget", "budget = 0: a whole number in [1, 60]"),
        ({"budget": 2}, "budget", "at least one population"),
        # the API has no popsize: its advice is the budget (the web trial of 2026-12-25)
        ({"budget": 2}, "budget", "the fewest; raise budget to "),
        ({"budget": True}, "budget", "a whole number"),
        ({"throws": 50, "objective": "catch-rate"}, "throws", "throws = 50: a whole number in"),
        ({"objective": "catch-rate", "budget": 60, "throws": 6}, "budget", "cap of 200"),
        ({"constraints": ["foo"]}, "constraints", "constraint 'foo': expected returned"),
        ({"constraints": "returned"}, "constraints", "a list of at most 4 texts"),
        ({"seed": -1}, "seed", "seed = -1"),
        ({"catch_radius_m": 25}, "catch_radius_m", "catch_radius_m = 25: allowed 0.5 to 20 m"),
        ({"catch_radius_m": "2"}, "catch_radius_m", "allowed 0.5 to 20 m"),
        ({"colour": 1}, "body.colour", "colour: unknown key"),
        ({"config": {"throw": {"speed_mps": -1}}}, "throw.speed_mps", "throw.speed_mps = -1"),
        ({"config": {"solver": {"max_time_s": 100}}}, "solver.max_time_s", "server's cap"),
        # varied, the capped keys went past the caps (a hostile-input trial: 200 elements,
        # 10 million steps, a server blocked for minutes)
        ({"vary": {"model.elements_per_blade": [100, 200]}}, "vary", "not varied on this server"),
        ({"vary": {"solver.max_steps": [5e6, 1e7]}}, "vary", "not varied on this server"),
        ({"vary": {"solver.output_step_s": [2e-5, 3e-5]}}, "vary", "the boomerang, the throw"),
        # a space before the key passed that check, and a spaced key was an internal error
        ({"vary": {" model.elements_per_blade": [150, 200]}}, "vary", "not varied on this"),
        ({"vary": {" throw.spin_hz": [8, 9], "throw.spin_hz": [8, 9]}}, "vary", "given twice"),
    ],
)
def test_bad_input_is_json_naming_the_problem(client, change, loc, words):
    response = client.post("/api/optimize", json={**BODY, **change})
    assert response.status_code == 422, response.text
    (detail,) = response.json()["detail"]
    assert detail["loc"] == loc
    assert words in detail["msg"]
    assert "--" not in detail["msg"]  # the page's fields, not the CLI's flags
    assert "popsize" not in detail["msg"]  # not one of its fields


def test_a_search_past_the_deadline_is_stopped():
    from fastapi.testclient import TestClient

    slow_ok = Limits(flight_timeout_s=600, tune_timeout_s=600, assess_timeout_s=600)
    tight = OptimizeLimits(timeout_s=1e-9)  # past it at the first look
    client = TestClient(create_app(slow_ok, optimize_limits=tight))
    response = client.post("/api/optimize", json=BODY)
    assert response.status_code == 504, response.text
    (detail,) = response.json()["detail"]
    assert detail["loc"] == "server" and "it was stopped" in detail["msg"]
