"""The JSON API of ``boomsim serve`` through FastAPI's TestClient.

Oracle: the library itself — a flight from the API has the summary of ``simulate`` on the same
config, and an error names the dotted key with the message of ``config_from_dict``.
"""

from __future__ import annotations

import threading
import tomllib

import pytest

import boomsim
from boomsim.config import ConfigError, config_from_dict
from boomsim.web import app as web_app
from boomsim.web._errors import config_error_details


def locs(response) -> list[str]:
    return [d["loc"] for d in response.json()["detail"]]


# ---------------------------------------------------------------------------------------------
# Valid requests


def test_default_throw_matches_simulate(client):
    response = client.post("/api/fly", json={})
    assert response.status_code == 200
    data = response.json()
    assert list(data["summary"]) == list(boomsim.SUMMARY_KEYS)
    assert data["summary"] == boomsim.simulate(boomsim.default_config()).summary()
    trajectory = data["trajectory"]
    for key in ("t_s", "x_m", "y_m", "z_m", "theta_deg"):
        assert len(trajectory[key]) == len(trajectory["t_s"]) > 10
    assert data["config"] == boomsim.default_config().to_dict()


def test_partial_config_takes_defaults(client):
    response = client.post("/api/fly", json={"throw": {"speed_mps": 22, "handedness": "left"}})
    assert response.status_code == 200
    config = response.json()["config"]
    assert config["throw"]["speed_mps"] == 22
    assert config["throw"]["handedness"] == "left"
    assert config["boomerang"] == boomsim.default_config().boomerang.model_dump(exclude_none=True)
    assert response.json()["summary"]["y_max_m"] <= 0.5  # a left-handed throw circles right


def test_bet_model_when_available(client):
    try:
        boomsim.simulate(config_from_dict({"model": {"name": "bet"}, "solver": {"max_time_s": 1}}))
    except ConfigError as exc:
        pytest.skip(f"the blade-element model is not wired into simulate yet: {exc}")
    response = client.post("/api/fly", json={"model": {"name": "bet"}})
    assert response.status_code == 200
    assert response.json()["summary"]["model"] == "bet"


def test_schema_defaults_presets_limits(client):
    schema = client.get("/api/schema").json()
    assert schema == boomsim.Config.model_json_schema()
    assert client.get("/api/defaults").json() == boomsim.default_config().to_dict()
    presets = client.get("/api/presets").json()["presets"]
    assert all({"name", "description"} <= set(p) for p in presets)
    limits = client.get("/api/limits").json()
    assert limits["max_concurrent"] >= 1 and "tune_available" in limits


def test_each_preset_flies(client):
    presets = client.get("/api/presets").json()["presets"]
    if not presets:
        pytest.skip("this boomsim has no presets")
    for preset in presets:
        table = {**preset.get("boomerang", {}), "preset": preset["name"]}
        response = client.post("/api/fly", json={"boomerang": table})
        assert response.status_code == 200, (preset["name"], response.json())
        assert response.json()["config"]["boomerang"]["preset"] == preset["name"]


def test_presets_give_their_known_return_which_flies_back(client):
    """``known_throw`` is ``boomsim.presets.returning_throw`` for the presets that have one and
    absent for the others; flown as the page's Known return sends it (the changes on the
    defaults), ``paper-v120``'s comes back (docs/model.md: to 0.02 m; 0.5 m is a tolerance across
    CPUs far above the pin's, tests/models/bet)."""
    from boomsim.presets import RETURNING_THROWS, returning_throw

    presets = {p["name"]: p for p in client.get("/api/presets").json()["presets"]}
    with_one = {name for name, p in presets.items() if "known_throw" in p}
    assert with_one == set(RETURNING_THROWS)
    for name in with_one:
        assert presets[name]["known_throw"] == returning_throw(name)
    config = boomsim.default_config().to_dict()
    for key, value in presets["paper-v120"]["known_throw"].items():
        table, name = key.split(".")
        config[table][name] = value
    summary = client.post("/api/fly", json=config).json()["summary"]
    assert summary["returned"] and summary["miss_distance_m"] < 0.5


def test_toml_round_trip(client):
    config = {"throw": {"speed_mps": 23.5}, "model": {"drag": False}}
    toml_text = client.post("/api/config.toml", json=config)
    assert toml_text.status_code == 200
    assert "attachment" in toml_text.headers["content-disposition"]
    assert tomllib.loads(toml_text.text)["throw"]["speed_mps"] == 23.5
    loaded = client.post("/api/toml", content=toml_text.text)
    assert loaded.status_code == 200
    assert loaded.json()["config"] == config_from_dict(config).to_dict()


def test_flight_csv(client):
    response = client.post("/api/flight.csv", json={"throw": {"spin_hz": 11}})
    assert response.status_code == 200
    assert response.headers["content-type"].startswith("text/csv")
    flight = boomsim.simulate(config_from_dict({"throw": {"spin_hz": 11}}))
    assert response.text == flight.to_dataframe().to_csv(index=False)


# ---------------------------------------------------------------------------------------------
# Bad input: always 422 with the field named


@pytest.mark.parametrize("body", [b"{bad json", b"\xff\xfe", b"[1, 2]", b"3"])
def test_bad_json_body(client, body):
    response = client.post("/api/fly", content=body, headers={"content-type": "application/json"})
    assert response.status_code == 422
    assert locs(response) == ["body"]


def test_unknown_field(client):
    response = client.post("/api/fly", json={"throw": {"sped_mps": 20}})
    assert response.status_code == 422
    assert locs(response) == ["throw.sped_mps"]
    assert "unknown key" in response.json()["detail"][0]["msg"]
    response = client.post("/api/fly", json={"thro": {}, "throw": {"speed_mps": 0}})
    assert response.status_code == 422
    assert sorted(locs(response)) == ["thro", "throw.speed_mps"]


def test_out_of_range_has_the_cli_message(client):
    response = client.post("/api/fly", json={"throw": {"speed_mps": -3}})
    assert response.status_code == 422
    with pytest.raises(ConfigError) as cli_error:
        config_from_dict({"throw": {"speed_mps": -3}})
    assert response.json()["detail"] == [{"loc": "throw.speed_mps", "msg": str(cli_error.value)}]
    assert "allowed range [0.1, 60]" in str(cli_error.value)


def test_wrong_types(client):
    response = client.post(
        "/api/fly",
        json={"boomerang": {"blades": 2.5}, "throw": {"spin_hz": "fast"}, "model": "paper"},
    )
    assert response.status_code == 422
    assert set(locs(response)) == {"boomerang.blades", "throw.spin_hz", "model"}


def test_model_rejection_is_mapped_to_its_field(client):
    # The paper model flies only launch angles under 90 deg: simulate's ConfigError, as 422.
    response = client.post("/api/fly", json={"throw": {"launch_angle_deg": 120}})
    assert response.status_code == 422
    assert locs(response)[0].startswith("throw.launch_angle_deg")


def test_bad_toml(client):
    response = client.post("/api/toml", content="[throw\nspeed_mps = ")
    assert response.status_code == 422
    assert locs(response) == ["toml"]
    response = client.post("/api/toml", content="[throw]\nspeed_mps = 99\n")
    assert response.status_code == 422
    assert locs(response) == ["throw.speed_mps"]


def test_toml_and_json_with_a_byte_order_mark_or_twice_a_key(client):
    """A file saved by Notepad starts with a byte-order mark; a key twice is refused by name
    (the web trial of 2026-12-25: the BOM was a 422, the duplicate's last value won)."""
    response = client.post("/api/toml", content=b"\xef\xbb\xbf[throw]\nspeed_mps = 21.5\n")
    assert response.status_code == 200
    assert response.json()["config"]["throw"]["speed_mps"] == 21.5
    body = b'{"throw": {"speed_mps": 20, "speed_mps": 25}}'
    response = client.post("/api/fly", content=body)
    assert response.status_code == 422
    assert "'speed_mps' appears twice" in response.json()["detail"][0]["msg"]
    response = client.post("/api/fly", json={"throw": {"speed_mps": "20"}})
    assert response.status_code == 422
    assert locs(response) == ["throw.speed_mps"]


def test_several_errors_split_by_key():
    message = (
        "throw.speed_mps = -3: bad; a; b; air.wind_mps = [50]: each component; "
        "section.source needs section.name; thro: unknown key; odd text"
    )
    details = config_error_details(message)
    assert [d["loc"] for d in details] == [
        "throw.speed_mps",
        "air.wind_mps",
        "section.source",
        "thro",
    ]
    assert details[0]["msg"] == "throw.speed_mps = -3: bad; a; b"
    assert details[-1]["msg"] == "thro: unknown key; odd text"


# ---------------------------------------------------------------------------------------------
# Limits


def test_over_cap_duration_elements_steps_samples_rejected(make_client):
    client = make_client(max_flight_time_s=10, max_elements_per_blade=10, max_samples=100)
    response = client.post(
        "/api/fly",
        json={
            "solver": {"max_time_s": 20, "max_steps": 5_000_000},
            "model": {"elements_per_blade": 50},
        },
    )
    assert response.status_code == 422
    assert set(locs(response)) == {
        "solver.max_time_s",
        "model.elements_per_blade",
        "solver.max_steps",
        "solver.output_step_s",
    }
    assert "at most 10 s" in response.json()["detail"][0]["msg"]


def test_a_value_past_the_schemas_range_names_the_servers_cap_too(make_client):
    """A retry inside the schema's range met the server's cap next (the new-user trial of
    2026-12-25: 1000 was "allowed (0, 600]", then 500 "at most 60 s")."""
    client = make_client(max_flight_time_s=10)
    response = client.post("/api/fly", json={"solver": {"max_time_s": 1000}})
    assert response.status_code == 422
    (detail,) = response.json()["detail"]
    assert detail["loc"] == "solver.max_time_s"
    assert "(0, 600]" in detail["msg"] and detail["msg"].endswith("this server's cap is 10 s")


def test_no_files_or_programs_through_the_section(client):
    response = client.post(
        "/api/fly", json={"section": {"name": "/etc/passwd.dat", "source": "xfoil"}}
    )
    assert response.status_code == 422
    assert set(locs(response)) == {"section.name", "section.source"}


def test_body_size_limit(make_client):
    client = make_client(max_body_bytes=100)
    response = client.post("/api/fly", content=b"{" + b" " * 200 + b"}")
    assert response.status_code == 413


def test_concurrency_limit(monkeypatch, make_client):
    """With one slot taken by a flight that waits, the next request is refused at once (429)."""
    started, release = threading.Event(), threading.Event()

    def slow_fly(config):
        started.set()
        release.wait(10)
        return boomsim.simulate(config)

    monkeypatch.setattr(web_app, "_fly", slow_fly)
    client = make_client(max_concurrent=1)
    results = {}
    first = threading.Thread(target=lambda: results.update(a=client.post("/api/fly", json={})))
    first.start()
    try:
        assert started.wait(10)
        second = client.post("/api/fly", json={})
        assert second.status_code == 429
        assert locs(second) == ["server"] and "busy" in second.json()["detail"][0]["msg"]
        assert second.headers["retry-after"]
    finally:
        release.set()
        first.join(10)
    assert results["a"].status_code == 200
    assert client.post("/api/fly", json={}).status_code == 200  # the slot came back


def test_wall_clock_timeout(monkeypatch, make_client):
    release = threading.Event()

    def stuck_fly(config):
        release.wait(10)
        return boomsim.simulate(config)

    monkeypatch.setattr(web_app, "_fly", stuck_fly)
    client = make_client(flight_timeout_s=0.05)
    try:
        response = client.post("/api/fly", json={})
    finally:
        release.set()
    assert response.status_code == 504
    assert "did not finish within 0.05 s" in response.json()["detail"][0]["msg"]


def test_a_failing_simulation_is_a_json_500_without_internals(monkeypatch, make_client):
    # Oracle: the error's own text and type stay in the server's log, never in the answer.
    def broken(config):
        raise RuntimeError("kernel exploded at /secret/path")

    monkeypatch.setattr(web_app, "_fly", broken)
    response = make_client().post("/api/fly", json={})
    assert response.status_code == 500
    detail = response.json()["detail"]
    assert detail[0]["loc"] == "server"
    assert "internal error" in detail[0]["msg"]
    assert "exploded" not in response.text and "RuntimeError" not in response.text


# ---------------------------------------------------------------------------------------------
# Tune


def test_tune_or_501(client):
    try:
        from boomsim.studies import tune  # noqa: F401
    except ImportError:
        response = client.post("/api/tune", json={})
        assert response.status_code == 501
        assert "not available" in response.json()["detail"][0]["msg"]
        pytest.skip("boomsim.studies.tune is not there yet: the endpoint answers 501")
    bad = client.post("/api/tune", json={"free": ["throw.nope"]})
    assert bad.status_code == 422 and locs(bad) == ["free"]
    bad = client.post("/api/tune", json={"config": {"throw": {"spin_hz": -1}}, "extra": 1})
    assert bad.status_code == 422 and locs(bad) == ["body.extra"]
    bad = client.post("/api/tune", json={"config": {"throw": {"spin_hz": -1}}})
    assert bad.status_code == 422 and locs(bad) == ["throw.spin_hz"]
    response = client.post("/api/tune", json={"config": {}, "free": ["throw.speed_mps"]})
    assert response.status_code == 200
    data = response.json()
    assert set(data["values"]) == {"throw.speed_mps"}
    assert data["config"]["throw"]["speed_mps"] == pytest.approx(data["values"]["throw.speed_mps"])
    assert list(data["summary"]) == list(boomsim.SUMMARY_KEYS)
    assert isinstance(data["success"], bool) and data["message"]


# ---------------------------------------------------------------------------------------------
# Static files


def test_page_and_plotly_are_served(client):
    page = client.get("/")
    assert page.status_code == 200 and "/static/app.js" in page.text
    assert "content-security-policy" in page.headers
    for name in ("app.js", "style.css", "plotly.min.js"):
        assert client.get(f"/static/{name}").status_code == 200


@pytest.mark.parametrize(
    "path",
    [
        "/static/../app.py",
        "/static/..%2fapp.py",
        "/static/%2e%2e/%2e%2e/config.py",
        "/static/%2e%2e%2f%2e%2e%2fconfig.py",
        "/static/..%5c..%5cconfig.py",
        "/static//etc/passwd",
        "/static/%2fetc%2fpasswd",
        "/../../pyproject.toml",
        "/static/app.py",
        "/static/__init__.py",
        "/static/.",
        "/static/",
    ],
)
def test_no_path_traversal(client, path):
    response = client.get(path)
    assert response.status_code == 404
    assert "def create_app" not in response.text and "root:" not in response.text
