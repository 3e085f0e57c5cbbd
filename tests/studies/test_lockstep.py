"""Local searches in lockstep (``boomsim.studies._lockstep``, the local stage of ``assess``).

Oracles: each search evaluates exactly the points it evaluates alone (its points depend only on
its own values), run twice; a round holds one point of every running search; the allowance caps
the evaluations, the last point going to the first search in order; an error in a batch, in the
allowance or in a search reaches the caller, and no search thread is left behind.

``run_overlapped`` (the default local stage) against ``run_lockstep`` as its oracle: the same
rounds, points and values for 1–5 workers with random delays in each evaluation, at budgets
that cut the searches mid-round, and when a value ends every search; each search's evaluations
run in the caller's context; an error in an evaluation or a search is raised and no thread is
left.

A search that trails (``Trailing``): the rule written out again from its definition on each
search's values alone says where it ends; the lockstep ends it there and the overlapped
searches give the lockstep's rounds, with and without a budget.
"""

from __future__ import annotations

import threading
import time

import numpy as np
import pytest
from scipy.optimize import minimize

from boomsim.studies._lockstep import Trailing, run_lockstep, run_overlapped

STARTS = [np.array([0.9, -0.4]), np.array([-1.2, 1.0]), np.array([0.3, 2.0])]


def _value(u: np.ndarray) -> float:
    return float((u[0] - 0.5) ** 2 + 3.0 * (u[1] + 0.25) ** 2 + 0.1 * np.sin(5.0 * u[0]))


def _search(objective, start):
    minimize(objective, start, method="Nelder-Mead", options={"maxfev": 120})


def _alone(start) -> list[tuple[float, ...]]:
    seen: list[tuple[float, ...]] = []

    def objective(u):
        seen.append(tuple(u))
        return _value(np.asarray(u))

    _search(objective, start)
    return seen


def _lockstep(allowance=lambda: 10**9):
    batches: list[list[tuple[float, ...]]] = []

    def evaluate(points):
        batches.append([tuple(p) for p in points])
        return [_value(p) for p in points]

    run_lockstep(STARTS, _search, evaluate, allowance)
    return batches


def test_each_search_flies_the_points_it_flies_alone():
    alone = [_alone(s) for s in STARTS]
    batches = _lockstep()
    # round r holds the r-th point of every search still running, in the searches' order
    for r, batch in enumerate(batches):
        expected = [points[r] for points in alone if r < len(points)]
        assert batch == expected
    assert len(batches) == max(len(points) for points in alone)
    assert _lockstep() == batches  # the same again


def test_the_allowance_caps_the_evaluations():
    batches = []

    def allowance():
        return 25 - sum(len(b) for b in batches)

    def evaluate(points):
        batches.append([tuple(p) for p in points])
        return [_value(p) for p in points]

    run_lockstep(STARTS, _search, evaluate, allowance)
    assert sum(len(b) for b in batches) == 25  # 8 rounds of 3, then one point
    assert batches[-1] == [_alone(STARTS[0])[8]]  # the first search's 9th, in the searches' order


def _no_search_left(before: int) -> bool:
    return threading.active_count() == before


def test_an_error_in_a_batch_reaches_the_caller_and_no_search_is_left_waiting():
    def evaluate(points):
        raise RuntimeError("the flight engine failed")

    def allowance():
        raise RuntimeError("the budget failed")

    before = threading.active_count()
    with pytest.raises(RuntimeError, match="engine failed"):
        run_lockstep(STARTS, _search, evaluate, lambda: 100)
    with pytest.raises(RuntimeError, match="budget failed"):
        run_lockstep(STARTS, _search, lambda points: [0.0] * len(points), allowance)
    with pytest.raises(ValueError, match="evaluate gave 1 values for 3 points"):
        run_lockstep(STARTS, _search, lambda points: [0.0], lambda: 100)
    assert _no_search_left(before)


def test_an_error_in_a_search_stops_the_others_and_is_raised():
    rounds = []

    def search(objective, start):
        if start is STARTS[1]:
            objective(start)
            raise KeyError("search 2 broke")
        _search(objective, start)

    def evaluate(points):
        rounds.append(len(points))
        return [_value(p) for p in points]

    before = threading.active_count()
    with pytest.raises(KeyError, match="search 2 broke"):
        run_lockstep(STARTS, search, evaluate, lambda: 10**9)
    assert rounds == [3]  # the round it broke in was flown; then every search was stopped
    assert _no_search_left(before)


# --- run_overlapped: the lockstep's rounds without its barrier --------------------------------

_FOUND = 0.2  # a value at or below this ends every search after its round (tune's "found")


def _lockstep_rounds(allowance, ends=lambda f: False, trailing=None):
    """``run_lockstep``'s rounds as (search, point, value), the allowance 0 once ``ends``."""
    rounds: list[list[tuple[int, tuple[float, ...], float]]] = []
    seen_end = [False]

    def evaluate(points):
        values = [_value(p) for p in points]
        seen_end[0] = seen_end[0] or any(ends(f) for f in values)
        rounds.append([(None, tuple(p), f) for p, f in zip(points, values, strict=True)])
        return values

    run_lockstep(
        STARTS, _search, evaluate, lambda: 0 if seen_end[0] else allowance(rounds), trailing
    )
    return [[(tuple(p), f) for _, p, f in r] for r in rounds]


def _overlapped_rounds(budget, ends=lambda f: False, workers=2, jitter=0.0, trailing=None):
    rng = np.random.default_rng(7)
    lock = threading.Lock()

    def value(u):
        if jitter:
            with lock:
                pause = float(rng.uniform(0.0, jitter))
            time.sleep(pause)  # a flight's time varies: the threads' order must not matter
        return _value(u)

    rounds = run_overlapped(
        STARTS, _search, value, budget=budget, ends_all=ends, workers=workers, trailing=trailing
    )
    return [[(tuple(p), f) for _, p, f in r] for r in rounds]


@pytest.mark.parametrize("workers", [1, 2, 3, 5])
def test_overlapped_searches_give_the_lockstep_rounds(workers):
    expected = _lockstep_rounds(lambda rounds: 10**9)
    got = _overlapped_rounds(10**9, workers=workers, jitter=2e-4)
    assert got == expected
    assert sum(len(r) for r in got) > 200  # three whole searches, not a trivial case


@pytest.mark.parametrize("budget", [1, 7, 25, 61])
def test_overlapped_searches_stop_at_the_budget_as_the_lockstep_does(budget):
    expected = _lockstep_rounds(lambda rounds: budget - sum(len(r) for r in rounds))
    got = _overlapped_rounds(budget, workers=2, jitter=2e-4)
    assert got == expected
    assert sum(len(r) for r in got) == budget


def test_overlapped_searches_end_after_the_round_of_a_value_that_ends_all():
    ends = lambda f: f <= _FOUND  # noqa: E731
    expected = _lockstep_rounds(lambda rounds: 10**9, ends)
    assert any(ends(f) for _, f in expected[-1])  # it ended on such a value, early
    assert len(expected) < len(_lockstep_rounds(lambda rounds: 10**9))
    for workers in (1, 2, 3):
        assert _overlapped_rounds(10**9, ends, workers=workers, jitter=2e-4) == expected


def test_overlapped_searches_see_the_callers_context():
    import contextvars

    var: contextvars.ContextVar[str] = contextvars.ContextVar("who", default="nobody")
    seen = set()

    def value(u):
        seen.add(var.get())
        return _value(u)

    token = var.set("the caller")
    try:
        run_overlapped(STARTS, _search, value, budget=30, ends_all=lambda f: False, workers=2)
    finally:
        var.reset(token)
    assert seen == {"the caller"}  # boomsim._cancel's event reaches every search's flights


def test_an_error_in_an_overlapped_value_or_search_is_raised_and_no_search_is_left():
    before = threading.active_count()
    calls = []

    def value(u):
        calls.append(1)
        if len(calls) == 10:
            raise RuntimeError("the flight engine failed")
        return _value(u)

    with pytest.raises(RuntimeError, match="engine failed"):
        run_overlapped(STARTS, _search, value, budget=10**9, ends_all=lambda f: False, workers=2)
    assert len(calls) < 20  # the others stopped at their next point

    def search(objective, start):
        if start is STARTS[1]:
            objective(start)
            raise KeyError("search 2 broke")
        _search(objective, start)

    with pytest.raises(KeyError, match="search 2 broke"):
        run_overlapped(STARTS, search, _value, budget=10**9, ends_all=lambda f: False, workers=2)
    assert _no_search_left(before)


# --- Trailing: a search that another is ahead of ends -------------------------------------------

#: Search 2 (best 4.19 of its first 12 values, search 1's 0.036) trails at round 14; search 3
#: (1.23) does not, and later finds search 1's minimum.
_TRAILING = Trailing(lambda mine, lead: mine > lead + 3.0, after=14, lag=2)


def _trailing_ends(alone: list[list[float]], trailing: Trailing) -> list[int]:
    """How many values each search gets under ``trailing``, from the definition: search ``k``
    ends before round ``i ≥ after`` when its best of its first ``i − lag`` values trails the best
    of the others' first ``i − lag`` (those still running, or all of one that ended)."""
    ends = [len(v) for v in alone]
    for i in range(trailing.after, max(ends)):
        p = i - trailing.lag
        behind = [
            k for k in range(len(alone)) if ends[k] > i
            and trailing.trails(min(alone[k][:p]), min(min(alone[j][: min(p, ends[j])])
                                for j in range(len(alone)) if j != k))
        ]  # fmt: skip
        for k in behind:
            ends[k] = i
    return ends


def test_a_trailing_search_ends_where_the_rule_first_holds():
    alone = [_alone(s) for s in STARTS]
    values = [[_value(np.asarray(u)) for u in points] for points in alone]
    ends = _trailing_ends(values, _TRAILING)
    assert ends == [len(values[0]), _TRAILING.after, len(values[2])]  # the case is not trivial
    rounds = _lockstep_rounds(lambda rounds: 10**9, trailing=_TRAILING)
    # search 2 ended at round 14: from then on a round holds searches 1 and 3
    assert [len(r) for r in rounds[:16]] == [3] * 14 + [2, 2]
    for k, end in enumerate(ends):  # each search flew its own first points, in order
        assert [p for r in rounds for p, _ in r if p in alone[k]] == alone[k][:end]
    flown = {p for r in rounds for p, _ in r}
    assert flown == set(alone[0]) | set(alone[1][:14]) | set(alone[2])


@pytest.mark.parametrize("workers", [1, 2, 3])
def test_overlapped_trailing_searches_give_the_lockstep_rounds(workers):
    expected = _lockstep_rounds(lambda rounds: 10**9, trailing=_TRAILING)
    assert sum(len(r) for r in expected) < sum(len(r) for r in _lockstep_rounds(lambda r: 10**9))
    got = _overlapped_rounds(10**9, workers=workers, jitter=2e-4, trailing=_TRAILING)
    assert got == expected


@pytest.mark.parametrize("budget", [30, 40, 100])
def test_overlapped_trailing_searches_stop_at_the_budget_as_the_lockstep_does(budget):
    expected = _lockstep_rounds(
        lambda rounds: budget - sum(len(r) for r in rounds), trailing=_TRAILING
    )
    got = _overlapped_rounds(budget, workers=2, jitter=2e-4, trailing=_TRAILING)
    assert got == expected
    assert sum(len(r) for r in got) == budget


@pytest.mark.parametrize(("after", "lag"), [(5, 0), (5, 5), (3, 7)])
def test_trailing_reads_only_finished_rounds(after, lag):
    with pytest.raises(ValueError, match="1 ≤ lag < after"):
        Trailing(lambda mine, lead: True, after=after, lag=lag)


def _slow_lead(delay: float):
    """A value that takes ``delay`` seconds for search 1's points (the lead): the others run
    ahead of it, so a search deciding whether it trails must wait for the lead's rounds."""
    lead = set(_alone(STARTS[0]))

    def value(u):
        if tuple(u) in lead:
            time.sleep(delay)
        return _value(u)

    return value


@pytest.mark.parametrize("workers", [2, 3])
def test_a_trailing_search_waits_for_the_rounds_it_reads(workers):
    """Search 2 reaches round 14 long before search 1 has flown the 12 rounds its decision reads:
    it waits for them (without them it would read a shorter lead and decide otherwise)."""
    expected = _lockstep_rounds(lambda rounds: 10**9, trailing=_TRAILING)
    rounds = run_overlapped(
        STARTS, _search, _slow_lead(3e-3), budget=10**9, ends_all=lambda f: False,
        workers=workers, trailing=_TRAILING,
    )  # fmt: skip
    assert [[(tuple(p), f) for _, p, f in r] for r in rounds] == expected


@pytest.mark.parametrize("budget", [43, 44])
def test_the_budget_cuts_the_round_in_which_a_search_trails(budget):
    """Round 14 starts after 42 flights; search 2 trails there, so the 43rd flight is search 1's
    and the 44th search 3's (a trailing search's slot is not counted against the budget)."""
    expected = _lockstep_rounds(
        lambda rounds: budget - sum(len(r) for r in rounds), trailing=_TRAILING
    )
    assert [len(r) for r in expected][-1] == budget - 42
    got = _overlapped_rounds(budget, workers=2, jitter=2e-4, trailing=_TRAILING)
    assert got == expected


def test_a_value_that_ends_all_after_a_search_trailed():
    """Search 1 reaches a value of 0.006 or less at its 20th point, after search 2 trailed at round
    14: the searches end after that round."""
    ends = lambda f: f <= 0.006  # noqa: E731
    expected = _lockstep_rounds(lambda rounds: 10**9, ends, trailing=_TRAILING)
    assert len(expected) == 20 and [len(r) for r in expected[13:15]] == [3, 2]
    for workers in (1, 2, 3):
        got = _overlapped_rounds(10**9, ends, workers=workers, jitter=2e-4, trailing=_TRAILING)
        assert got == expected


def test_an_error_while_a_search_waits_to_decide_is_raised_and_no_search_is_left():
    """Search 1 (slow) fails at its 13th point while search 2 waits at round 14 for its rounds."""
    before = threading.active_count()
    lead = _alone(STARTS[0])
    slow = _slow_lead(3e-3)

    def value(u):
        if tuple(u) == lead[12]:
            raise RuntimeError("the flight engine failed")
        return slow(u)

    with pytest.raises(RuntimeError, match="engine failed"):
        run_overlapped(
            STARTS, _search, value, budget=10**9, ends_all=lambda f: False, workers=2,
            trailing=_TRAILING,
        )  # fmt: skip
    assert _no_search_left(before)
