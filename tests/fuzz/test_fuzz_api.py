"""Fuzzing ``/api/fly`` with hostile JSON bodies through FastAPI's TestClient (issue 12,
item 11).

Oracle: the API's contract (docs/web.md) — 200 with a flight, or 4xx with
``{"detail": [{"loc", "msg"}, ...]}`` where every entry names its field (or the body); never a
500, never a non-JSON answer. Cost: the server caps ``solver.max_time_s`` at 0.1 s here, so a
valid config flies for a tenth of a second of simulated time at most (half the examples set
0.05 s, so that flights do happen) and 2,000 requests take seconds of CPU.
"""

from __future__ import annotations

import json
import os
import warnings

from _fuzz_strategies import HUGE_LITERALS, config_trees, huge_number_trees, with_huge_number
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from boomsim.web import Limits, create_app

with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    from fastapi.testclient import TestClient

FUZZ = settings(
    max_examples=int(os.environ.get("BOOMSIM_FUZZ_EXAMPLES", "2000")),
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
    database=None,
)
#: Wall-clock limits are not what this fuzzer checks: on a loaded machine the first flight in a
#: worker thread (loading the compiled kernels) took over the default 30 s, a 504.
CLIENT = TestClient(
    create_app(Limits(max_flight_time_s=0.1, max_concurrent=4, flight_timeout_s=600.0)),
    raise_server_exceptions=False,
)
assert CLIENT.post("/api/fly", json={"solver": {"max_time_s": 0.05}}).status_code == 200


def _short(tree, short: bool):
    """The tree, with ``solver.max_time_s = 0.05`` set where it has room for it."""
    if short and isinstance(tree, dict) and isinstance(tree.get("solver", {}), dict):
        return {**tree, "solver": {**tree.get("solver", {}), "max_time_s": 0.05}}
    return tree


@FUZZ
@given(
    tree=st.one_of(
        config_trees(surrogates=True), st.lists(st.integers(), max_size=2), huge_number_trees()
    ),
    short=st.booleans(),
    huge=HUGE_LITERALS,
)
def test_fuzz_api_fly(tree, short, huge):
    try:
        body = json.dumps(_short(tree, short))  # NaN and Infinity as JSON's common extension
    except RecursionError:
        return
    body = with_huge_number(body, huge)  # a 5000-digit number, 1e999 (issue 19, part 2, item 3)
    response = CLIENT.post("/api/fly", content=body, headers={"content-type": "application/json"})
    assert response.status_code in (200, 413, 422), (body[:300], response.text[:300])
    data = response.json()  # always JSON
    if response.status_code == 200:
        assert set(data) >= {"summary", "trajectory", "config"}
        return
    assert data["detail"], data
    for entry in data["detail"]:  # each error names its field, or says it is about the body
        assert entry["loc"] and entry["msg"], entry
        assert entry["loc"] in entry["msg"] or entry["loc"] in ("body", "config"), entry
