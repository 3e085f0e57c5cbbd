"""A job whose request timed out is cancelled (``boomsim._cancel``): the study stops at its next
flight, round or chunk instead of running to its end with the slot held.

Oracles: the job's own outcome (it ends with ``Cancelled``, not with its answer), the number of
flights it asked for against the search's budget, and the worker threads left (none).
"""

from __future__ import annotations

import asyncio
import importlib
import re
import threading

import pytest

import boomsim
from boomsim._cancel import Cancelled, cancellable, check
from boomsim.studies import _engine as engine
from boomsim.studies import sweep
from boomsim.web._errors import ApiError
from boomsim.web._runner import Runner


def test_check_raises_only_inside_a_cancelled_block():
    check()  # no block: never cancelled
    event = threading.Event()
    with cancellable(event):
        check()
        event.set()
        with pytest.raises(Cancelled):
            check()
    check()  # the block's event is gone with it


def test_a_timed_out_assessment_stops_and_gives_its_slot_back(monkeypatch):
    from boomsim.studies.assess import assess

    config = boomsim.override(
        boomsim.default_config(), {"boomerang.preset": "triblader-98g", "model.name": "bet"}
    )
    assess(config, n=2, max_flights=2)  # compiled before the clock starts
    batches = []
    rows = engine.case_rows

    def counted(base, changes, parallel=False):
        batches.append(len(changes))
        return rows(base, changes, parallel)

    tune_module = importlib.import_module(
        "boomsim.studies.tune"
    )  # the package's tune is a function
    monkeypatch.setattr(tune_module, "case_rows", counted)
    outcome = {}

    def job():
        try:
            assess(config, n=200, max_flights=1000)  # seconds of flights: far past 0.3 s
        except Cancelled:
            outcome["cancelled"] = True
            raise
        outcome["finished"] = True

    runner = Runner(1)
    with pytest.raises(ApiError) as err:
        asyncio.run(runner.run(job, timeout_s=0.3, what="assessment"))
    assert err.value.status_code == 504
    assert runner._slots.acquire(timeout=120)  # given back when the job has stopped
    runner._slots.release()
    runner.shutdown()
    assert outcome == {"cancelled": True}
    assert 0 < sum(batches) < 1000  # stopped inside the search's 1,000-flight budget


def test_a_cancelled_streamed_study_leaves_no_flight_running():
    bet = boomsim.override(
        boomsim.default_config(), {"model.name": "bet", "solver.max_time_s": 0.3}
    )
    vary = {"throw.speed_mps": [18.0 + 0.5 * i for i in range(12)]}
    event = threading.Event()
    seen = []

    def progress(done, total):
        seen.append(done)
        if done >= 2:
            event.set()  # as the runner does when the request's time is up

    with cancellable(event), pytest.raises(Cancelled):
        sweep(bet, vary, backend="parallel", chunk_size=2, progress=progress)
    assert seen[-1] < 12
    assert not [t for t in threading.enumerate() if re.fullmatch(r"boomsim_\d+", t.name)]


def test_a_cancelled_serial_study_stops_instead_of_filling_error_rows(monkeypatch):
    """A case's exception becomes its error row; cancellation is not a case's error: a serial
    sweep (its flights in the job's own thread) cancelled during its first flight stops at the
    second instead of recording it as failed."""
    from boomsim.models.bet import model as bet_model

    bet = boomsim.override(
        boomsim.default_config(), {"model.name": "bet", "solver.max_time_s": 0.3}
    )
    event = threading.Event()
    flown = []
    simulate_bet = bet_model.simulate_bet

    def first_then_cancel(config):
        flown.append(config.throw.speed_mps)
        flight = simulate_bet(config)
        event.set()  # the caller gives up while this flight is under way
        return flight

    monkeypatch.setattr(bet_model, "simulate_bet", first_then_cancel)
    with cancellable(event), pytest.raises(Cancelled):
        sweep(bet, {"throw.speed_mps": [18.0, 19.0, 20.0]}, backend="serial", chunk_size=3)
    assert flown == [18.0]
