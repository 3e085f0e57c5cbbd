"""Every error of the JSON API is JSON: deep nesting, bugs outside the flight, bad TOML.

Oracle: the HTTP contract of docs/web.md — 422 with ``{"detail": [{"loc", "msg"}]}`` for bad
input, a JSON 500 naming no internals for a bug; never a plain-text answer.
"""

from __future__ import annotations

import warnings

import pytest

from boomsim.web import app as web_app
from boomsim.web import create_app

with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    from fastapi.testclient import TestClient


@pytest.fixture(scope="module")
def quiet_client() -> TestClient:
    """A client that answers server exceptions as the server would (no re-raise in the test)."""
    return TestClient(create_app(), raise_server_exceptions=False)


@pytest.mark.parametrize("path", ["/api/fly", "/api/config.toml", "/api/tune"])
def test_deep_json_is_a_422_naming_the_body(quiet_client, path):
    # 30,000 levels fit in the 64 kB body cap and overflowed json's recursion: a plain 500.
    body = "[" * 30_000 + "]" * 30_000
    response = quiet_client.post(path, content=body, headers={"content-type": "application/json"})
    assert response.status_code == 422
    detail = response.json()["detail"][0]
    assert detail["loc"] == "body" and "nested deeper than" in detail["msg"]


def test_moderately_deep_json_inside_a_table_is_a_422(quiet_client):
    deep: dict = {}
    node = deep
    for _ in range(40):
        node["a"] = {}
        node = node["a"]
    response = quiet_client.post("/api/fly", json={"throw": deep})
    assert response.status_code == 422
    assert "nested deeper than" in response.json()["detail"][0]["msg"]


def test_deep_toml_is_a_422_naming_the_toml(quiet_client):
    body = "a = " + "[" * 20_000 + "]" * 20_000
    response = quiet_client.post("/api/toml", content=body)
    assert response.status_code == 422
    detail = response.json()["detail"][0]
    assert detail["loc"] == "toml" and "nested deeper than" in detail["msg"]


def test_a_bug_outside_the_flight_is_a_json_500_without_internals(monkeypatch):
    # Oracle: the exception handler of the app; the test breaks a helper on the request path.
    def broken(*args):
        raise KeyError("internal-detail-xyz")

    monkeypatch.setattr(web_app, "validated_config", broken)
    client = TestClient(create_app(), raise_server_exceptions=False)
    response = client.post("/api/fly", json={})
    assert response.status_code == 500
    assert response.headers["content-type"].startswith("application/json")
    assert response.json()["detail"][0]["loc"] == "server"
    assert "internal-detail-xyz" not in response.text and "KeyError" not in response.text


@pytest.mark.parametrize(
    ("path", "body", "loc", "words"),
    [
        ("/api/advise", {"symptom": ["lands-short"]}, "symptom", "unknown (allowed:"),
        ("/api/advise", {"symptom": {"a": 1}}, "symptom", "unknown (allowed:"),
        (
            "/api/optimize",
            {"vary": {"throw.spin_hz": [8, 14]}, "objective": []},
            "objective",
            "allowed",
        ),
        (
            "/api/optimize",
            {"vary": {"throw.spin_hz": [8, 14]}, "objective": {}},
            "objective",
            "allowed",
        ),
    ],
)
def test_a_list_or_object_where_a_name_belongs_is_a_422(quiet_client, path, body, loc, words):
    """Found by a hostile-input trial: ``value in SYMPTOMS`` of a list raised "unhashable type",
    a 500. Oracle: docs/web.md's contract, a 422 naming the field."""
    response = quiet_client.post(path, json=body)
    assert response.status_code == 422, response.text[:300]
    detail = response.json()["detail"][0]
    assert detail["loc"] == loc and words in detail["msg"], detail


_TRACK = "t_s,x_m,y_m,sigma_m\n" + "\n".join(f"{i / 10},{i},{i % 3},SIGMA" for i in range(8))


@pytest.mark.parametrize(
    ("body", "words"),
    [
        ({"frame": {"x0_m": 1e308}}, "frame.x0_m = 1e+308: allowed range [-500, 500]"),
        ({"frame": {"heading_deg": 1e308}}, "frame.heading_deg = 1e+308: allowed range"),
        ({"frame": {"t0_s": -1e308}}, "frame.t0_s = -1e+308: allowed range [-600, 600]"),
        ({"sigma_m": 1e-300}, "sigma_m = 1e-300: allowed range [1e-06, 500]"),
        (
            {"track": "1e-300"},
            "sigma_m in row 1 = 1e-300: an uncertainty must be in [1e-06, 500] m",
        ),
    ],
)
def test_frame_values_and_uncertainties_out_of_range_are_a_422(quiet_client, body, words):
    """Found by the same trial: a frame of ±1e308 or a σ of 1e-300 overflowed inside the fit
    (a 500), and a heading of 1e308 gave a nonsense 200. Oracle: the ranges of
    ``fit.FRAME_RANGES`` and ``track.MIN_SIGMA_M``, named with the value."""
    sigma = body.pop("track", "0.03")
    request = {"track_csv": _TRACK.replace("SIGMA", sigma), **body}
    response = quiet_client.post("/api/fit", json=request)
    assert response.status_code == 422, response.text[:300]
    assert words in response.text, response.text[:400]
    # the request's field it is about, as web.md lists them (body.KEY, as the type checks and
    # the unknown keys name it: a thrower's trial found both forms), not "fit"
    (detail,) = response.json()["detail"]
    assert detail["loc"] == ("track" if "row" in words else f"body.{words.split()[0]}")


@pytest.mark.parametrize(
    ("free", "words"),
    [
        (["throw.handedness"], "throw.handedness: not a number to vary"),
        (["boomerang.mass_kg"], "boomerang.mass_kg has no default bounds, and this API tunes only"),
        (["throw.speed_mps"] * 2, "'throw.speed_mps' is given twice"),
        ([f"throw.k{i}" for i in range(9)], "9 keys, at most 8"),
    ],
)
def test_tune_refuses_free_keys_it_cannot_search_at_free(quiet_client, free, words):
    """Found by a hostile-input trial: a text key got "no bounds known …; give them
    (bounds={...})" at loc ``tune`` (the API has no bounds), and 1,000 keys were accepted."""
    response = quiet_client.post("/api/tune", json={"free": free})
    assert response.status_code == 422, response.text[:300]
    detail = response.json()["detail"][0]
    assert detail["loc"] == "free" and words in detail["msg"], detail


@pytest.mark.parametrize(
    ("body", "loc", "words"),
    [
        ({"throw": {"a b": 1}}, "throw", "throw: unknown key 'a b' (allowed: speed_mps"),
        ({"throw": {"x]": 1}}, "throw", "throw: unknown key 'x]'"),
        ({"throw": {"": 1}}, "throw", "throw: unknown key ''"),
        ({"": 1}, "config", "config: unknown key '' (allowed: boomerang"),
        ({"throw": {"foo": 1}}, "throw.foo", "throw.foo: unknown key (allowed: speed_mps"),
    ],
)
def test_an_unknown_key_no_table_could_hold_is_quoted_under_its_table(quiet_client, body, loc,
                                                                       words):  # fmt: skip
    """A key with a space, a bracket or nothing in it was read back out of the message as the
    dotted key: ``loc`` "throw.a" for "a b", "config" for "x]" (a hostile-input trial)."""
    response = quiet_client.post("/api/fly", json=body)
    assert response.status_code == 422, response.text
    (detail,) = response.json()["detail"]
    assert detail["loc"] == loc and detail["msg"].startswith(words), detail
