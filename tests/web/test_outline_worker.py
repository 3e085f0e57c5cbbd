"""Outline imports run in a worker process with a time and a memory budget (issue 19, part 2,
item 1).

Before: two uploads of a 3 kB ``<use>`` bomb held both simulation slots for minutes (every
request answered 429), grew the server by gigabytes and kept Ctrl-C from stopping it. Oracle:
the server's answers (status codes, the budget named in the message) and its list of live
workers, which must be empty once a request is answered.
"""

from __future__ import annotations

import threading
import time
from pathlib import Path

import pytest

from _hostile_outlines import csv_vertices, use_bomb
from boomsim.web import _worker

SVG = (Path(__file__).parents[2] / "examples" / "classic-two-blader.svg").read_bytes()
#: A disc of 1,999 vertices on one circle: seconds of medial axis (GEOS's Voronoi diagram).
SLOW_CSV = csv_vertices(1_999)


def _msg(response) -> str:
    return response.json()["detail"][0]["msg"]


def test_use_bombs_are_refused_and_leave_the_server_free(make_client):
    client = make_client(max_concurrent=2, flight_timeout_s=20)
    for _ in range(2):
        response = client.post("/api/outline?filename=bomb.svg", content=use_bomb())
        assert response.status_code == 422, response.text
        assert "expand to more than 10,000 elements" in _msg(response)
    good = client.post("/api/outline?filename=classic.svg", content=SVG)
    assert good.status_code == 200, good.text
    assert not _worker._live


def test_an_import_past_its_time_budget_is_killed_and_frees_its_slot(make_client):
    # the disc's import takes 2.7 s on the 2-core host: a budget 27 times shorter, so that a
    # faster machine still runs past it (0.5 s left a margin of 5)
    client = make_client(max_concurrent=1, outline_timeout_s=0.1)
    response = client.post("/api/outline?filename=disc.csv", content=SLOW_CSV)
    assert response.status_code == 504, response.text
    assert "within 0.1 s" in _msg(response) and "outline_timeout_s" in _msg(response)
    assert not _worker._live  # killed, not left running
    again = client.post("/api/outline?filename=disc.csv", content=SLOW_CSV)
    assert again.status_code == 504  # the slot came back: not a 429


def test_an_import_past_its_memory_budget_is_stopped(make_client):
    client = make_client(outline_memory_bytes=1)
    response = client.post("/api/outline?filename=classic.svg", content=SVG)
    assert response.status_code == 422, response.text
    assert "outline_memory_bytes" in _msg(response)
    assert not _worker._live


def test_stopping_the_server_kills_running_imports():
    from boomsim.web._outline_job import import_outline

    failed: list[BaseException] = []

    def job() -> None:
        options = {"kind": "csv", "units": None, "handedness": "right"}
        try:
            _worker.run_in_worker(
                import_outline, SLOW_CSV, options, 10**6, timeout_s=300, memory_bytes=10**9
            )
        except BaseException as exc:
            failed.append(exc)

    thread = threading.Thread(target=job)
    thread.start()
    deadline = time.monotonic() + 60
    while not _worker._live and time.monotonic() < deadline:
        time.sleep(0.01)
    time.sleep(0.2)
    _worker.stop_workers()
    thread.join(60)
    assert not thread.is_alive()
    assert len(failed) == 1 and isinstance(failed[0], _worker.WorkerFailed)
    assert failed[0].reason == "crash"


def test_the_budgets_are_checked():
    from boomsim.web import Limits

    with pytest.raises(ValueError, match="outline_timeout_s"):
        Limits(outline_timeout_s=0)
    with pytest.raises(ValueError, match="outline_memory_bytes"):
        Limits(outline_memory_bytes=0)
