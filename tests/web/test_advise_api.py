"""``POST /api/advise``: the CLI's answer with the tracks; bad input is JSON naming the problem.

Oracles: the library's ``advise`` for the same config, the flights' own series (the tracks end
where each flight comes back or ends), and the API's error shape (``detail[].loc``).
"""

from __future__ import annotations

import pytest

from boomsim.config import config_from_dict
from boomsim.studies.advise import advise


def test_advice_comes_with_the_tracks(client):
    body = {"config": {}, "only": ["speed"], "symptom": "short-flight"}
    response = client.post("/api/advise", json=body)
    assert response.status_code == 200, response.text
    data = response.json()
    expected = advise(config_from_dict({}), "short-flight", kinds=("speed",))
    assert [row["sentence"] for row in data["advice"]] == [a.sentence for a in expected.advice]
    assert data["model"] == "paper" and data["as_thrown"] == expected.as_thrown
    base = expected.base_flight
    end = base.returned_index if base.returned_index is not None else base.t.size - 1
    assert data["base_track"]["x_m"][-1] == pytest.approx(base.series["x_m"][end])
    assert len(data["base_track"]["x_m"]) <= 201
    for row in data["advice"]:
        assert len(row["track"]["t_s"]) == len(row["track"]["z_m"]) > 10


@pytest.mark.parametrize(
    ("body", "loc", "words"),
    [
        ({"symptom": "wobbles"}, "symptom", "symptom 'wobbles': unknown"),
        ({"only": ["wings"]}, "only", "'wings' is not one"),
        ({"only": "speed"}, "only", "a list of adjustments"),
        ({"model": "cfd"}, "model", "allowed paper, bet"),
        ({"colour": "red"}, "body.colour", "colour: unknown key"),
        ({"config": {"throw": {"speed_mps": -1}}}, "throw.speed_mps", "throw.speed_mps = -1"),
        ({"config": {"solver": {"max_time_s": 100}}}, "solver.max_time_s", "server's cap"),
        ({"only": ["coning"]}, "advice", "none applies to this boomerang"),
    ],
)
def test_bad_input_is_json_naming_the_problem(client, body, loc, words):
    response = client.post("/api/advise", json=body)
    assert response.status_code == 422, response.text
    (detail,) = response.json()["detail"]
    assert detail["loc"] == loc
    assert words in detail["msg"]


def test_the_page_loads_the_advice_panel(client):
    """Without a browser: the page names the script and holds its panel; the script plugs in as
    the other editors do and never sets user text as HTML."""
    page = client.get("/").text
    assert '<script src="/static/advise.js" defer></script>' in page
    assert page.index("/static/advise.js") < page.index("/static/app.js")  # before app starts
    for element in ('id="advise"', 'id="advise-symptom"', 'id="advise-list"', 'id="plot-advise"'):
        assert element in page
    script = client.get("/static/advise.js")
    assert script.status_code == 200 and "javascript" in script.headers["content-type"]
    assert '"use strict";' in script.text and "boomsimEditors" in script.text
    assert "innerHTML" not in script.text
    assert '"/api/advise"' in script.text
    from boomsim.studies.advise import SYMPTOMS

    for symptom in (s for s in SYMPTOMS if s not in (None, "no-return")):
        assert f'<option value="{symptom}">' in page  # every symptom can be chosen
