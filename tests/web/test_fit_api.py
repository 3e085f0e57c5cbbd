"""``POST /api/fit``: the shipped example fitted through the API as by the library; untrusted
uploads bounded, every failure a JSON error naming the problem.

Oracle: :func:`boomsim.fit` on the same track and config (the API is a thin layer over it), and
the example's known values (its first comment line) within 3 reported standard errors.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from boomsim.web.fit import FitLimits

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "tracks" / "paper_ground.csv"
TRUTH = {"throw.speed_mps": 23.5, "throw.spin_hz": 11.5, "throw.launch_angle_deg": 72.0}


def test_fit_of_the_example_matches_the_library(client):
    import boomsim

    text = EXAMPLE.read_text()
    response = client.post("/api/fit", json={"track_csv": text, "config": {}})
    assert response.status_code == 200, response.text
    data = response.json()
    assert data["converged"] is True and data["n_points"] == 300
    for key, value in TRUTH.items():
        assert abs(data["fitted"][key] - value) < 3 * data["stderr"][key]
    direct = boomsim.fit(EXAMPLE, boomsim.default_config(), list(TRUTH), max_iterations=40)
    for key, value in direct.fitted.items():
        assert data["fitted"][key] == pytest.approx(value, rel=1e-9, abs=1e-9)
    assert len(data["track"]["x_m"]) == 300 and "z_m" not in data["track"]
    assert len(data["path"]["x_m"]) == direct.flight.t.size
    assert len(data["residuals_m"]) == 2 and len(data["residuals_m"][0]) == 300
    assert "[throw]" in data["toml"] and data["config"]["throw"]["speed_mps"] == pytest.approx(
        data["fitted"]["throw.speed_mps"]
    )


def _csv(rows):
    return "t_s,x_m,y_m\n" + "".join(f"{t},{x},{y}\n" for t, x, y in rows)


@pytest.mark.parametrize(
    ("body", "loc", "match"),
    [
        ({"track_csv": _csv([(0, 0, 0), (0.1, 1, 0)])}, "track", "2 samples"),
        ({"track_csv": _csv([(i / 10, i * 1000, 0) for i in range(9)])}, "track", "millimetres"),
        ({"track_csv": "a,b\n1,2\n"}, "track", "missing column t_s"),
        ({"track_csv": _csv([(i * 10, i, 0) for i in range(7)])}, "track", "longer than this"),
        ({"track_csv": ""}, "track", "give the track's CSV text"),
        ({"track_csv": 42}, "track", "give the track's CSV text"),
        ({"track": "x"}, "body.track", "unknown key"),
        (
            {"track_csv": EXAMPLE.read_text(), "free": ["throw.heading_deg"]},
            "throw.heading_deg",
            "frame.",
        ),
        ({"track_csv": EXAMPLE.read_text(), "free": "speed"}, "free", "non-empty list"),
        ({"track_csv": EXAMPLE.read_text(), "free": ["throw.speed_mps"] * 9}, "free", "at most 8"),
        # merged without a word, where /api/tune refused them (a hostile-input trial)
        (
            {"track_csv": EXAMPLE.read_text(), "free": ["throw.speed_mps"] * 2},
            "free",
            "'throw.speed_mps' is given twice",
        ),
        ({"track_csv": EXAMPLE.read_text(), "loss": "l9"}, "body.loss", "loss = 'l9'"),
        # a European spreadsheet's CSV (a thrower's trial): said as such, as the CLI says it
        ({"track_csv": "t_s;x_m;y_m\n0;0;0\n0.1;1;0\n"}, "track", "separated by semicolons"),
        ({"track_csv": EXAMPLE.read_text(), "frame": {"heading_deg": "x"}}, "body.frame", "frame"),
        (
            {"track_csv": EXAMPLE.read_text(), "config": {"throw": {"speed_mps": -1}}},
            "throw.speed_mps",
            "greater than or equal to 0.1",
        ),
    ],
)
def test_bad_requests_are_json_errors_naming_the_problem(client, body, loc, match):
    response = client.post("/api/fit", json=body)
    assert response.status_code == 422, response.text
    detail = response.json()["detail"]
    assert detail[0]["loc"] == loc and match in detail[0]["msg"]


def test_uploads_are_bounded(client):
    limit = FitLimits().max_track_bytes
    big = "t_s,x_m,y_m\n" + "0,0,0\n" * (limit // 6 + 10)
    response = client.post("/api/fit", json={"track_csv": big})
    assert response.status_code == 413
    assert response.json()["detail"][0]["loc"] == "body"
    deep = "[" * 100_000 + "]" * 100_000  # bounded size, hostile depth: still one JSON error
    response = client.post("/api/fit", content=deep, headers={"Content-Type": "application/json"})
    assert response.status_code == 422 and response.json()["detail"][0]["loc"] == "body"
    response = client.post("/api/fit", content=b"\xff\xfe", headers={"Content-Type": "text/csv"})
    assert response.status_code == 422 and "not valid JSON" in response.json()["detail"][0]["msg"]


def test_the_page_has_the_fit_panel(client):
    page = client.get("/").text
    assert 'id="fit-section"' in page and "/static/fit.js" in page
    script = client.get("/static/fit.js")
    assert script.status_code == 200 and "/api/fit" in script.text
    assert "innerHTML" not in script.text  # user text only as textContent
