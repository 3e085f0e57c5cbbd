"""Ctrl-C during a compiled flight stops the work (a studies trial of 2026-12-25).

numba hands a ``KeyboardInterrupt`` raised while its code runs back as a ``SystemError``
("returned a result with an exception set") chained to it; the studies took it for a failed
case: a serial 6-DOF Monte Carlo ran to its end with the interrupted throw stored as failed, and
``tune`` ignored Ctrl-C. Oracle: the exception chain numba produces, reproduced here (the real
one was measured with a SIGINT during a flight: SystemError ← SystemError ← KeyboardInterrupt).
"""

from __future__ import annotations

import pytest

import boomsim
from boomsim._cancel import interrupts_kept
from boomsim.models.bet import dynamics
from boomsim.studies import montecarlo


def _numba_interrupted(*args, **kwargs):
    try:
        try:
            raise KeyboardInterrupt
        except KeyboardInterrupt as exc:
            raise SystemError("CPUDispatcher(...) returned a result with an exception set") from exc
    except SystemError as exc:
        raise SystemError("returned a result with an exception set") from exc


def test_the_chained_interrupt_is_raised_as_itself_and_other_errors_stay():
    with pytest.raises(KeyboardInterrupt), interrupts_kept():
        _numba_interrupted()
    with pytest.raises(SystemError, match="other"), interrupts_kept():
        raise SystemError("other")


def test_a_6dof_study_interrupted_in_a_flight_stops_instead_of_storing_a_failed_case(
    monkeypatch, tmp_path
):
    monkeypatch.setattr(dynamics._flight, "fly_grouped", _numba_interrupted)
    base = boomsim.override(boomsim.default_config(), {"model.name": "bet"})
    out = tmp_path / "mc.parquet"
    with pytest.raises(KeyboardInterrupt):
        montecarlo(base, {"throw.speed_mps": "normal(20, 1)"}, n=4, backend="serial", out=out)
    assert not out.exists()
    assert not list((tmp_path / "mc.parquet.parts").glob("part-*"))  # no failed case stored
