"""Several local searches advanced in lockstep: each round evaluates one point of every search
that is still running, as one batch (the searches of ``tune(..., global_points=N)``: ``assess``
flies each round's throws together, on every core).

Each search runs in its own thread and blocks in its objective until the round's batch has been
evaluated; the batch is assembled in the searches' order once every running search has asked for
its next point. A search's points depend only on its own values, and a flight only on its throw,
so the outcome does not depend on the threads' timing: running it twice gives the same searches,
the same flights and the same answer.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Sequence

import numpy as np

__all__ = ["Stop", "run_lockstep"]


class Stop(Exception):
    """Raised in a search's objective to end that search (the budget is spent, it is found, or it
    stalled)."""


_STOP = object()


def run_lockstep(
    starts: Sequence[np.ndarray],
    search: Callable[[Callable[[np.ndarray], float], np.ndarray], object],
    evaluate: Callable[[list[np.ndarray]], list[float]],
    allowance: Callable[[], int],
) -> None:
    """Run ``search(objective, start)`` from every start, the objectives' points evaluated in
    rounds of one batch.

    Parameters
    ----------
    starts : sequence of ndarray
        The start of each search, in the order its points enter a batch.
    search : callable
        Runs one local search from ``start``, calling ``objective(u) -> float`` (for example
        ``scipy.optimize.minimize``); it ends when it converges, or when its objective raises
        :class:`Stop`.
    evaluate : callable
        The values of a batch of points, in order.
    allowance : callable
        How many more points may be evaluated (checked at each round; 0 stops every search).
        A round with more requests than that evaluates the first ones, in the searches' order,
        and stops the others.

    An error in ``evaluate`` or ``allowance`` (or an interrupt) stops every search before it
    reaches the caller; an error in a search stops the others at the next round and is raised
    once they have ended.
    """
    cond = threading.Condition()
    pending: dict[int, np.ndarray] = {}
    answers: dict[int, object] = {}
    running = set(range(len(starts)))
    errors: list[BaseException] = []
    closed = False  # once set, every search's next point is answered with Stop

    def objective_of(k: int) -> Callable[[np.ndarray], float]:
        def objective(u: np.ndarray) -> float:
            with cond:
                if closed:
                    raise Stop
                pending[k] = np.array(u, dtype=float)
                cond.notify_all()
                while k not in answers:
                    cond.wait()
                value = answers.pop(k)
            if value is _STOP:
                raise Stop
            return float(value)  # type: ignore[arg-type]

        return objective

    def worker(k: int) -> None:
        try:
            search(objective_of(k), starts[k])
        except Stop:
            pass
        except BaseException as exc:  # re-raised by the caller, after the others have ended
            errors.append(exc)
        finally:
            with cond:
                running.discard(k)
                cond.notify_all()

    threads = [threading.Thread(target=worker, args=(k,), daemon=True) for k in sorted(running)]
    try:
        for thread in threads:
            thread.start()
        while True:
            with cond:
                while running and set(pending) != running:
                    cond.wait()
                if not running:
                    break
                order = sorted(pending)
                points = [pending.pop(k) for k in order]
            allowed = 0 if errors else max(min(int(allowance()), len(order)), 0)
            values: list[object] = list(evaluate(points[:allowed])) if allowed else []
            if len(values) != allowed:
                raise ValueError(f"evaluate gave {len(values)} values for {allowed} points")
            values += [_STOP] * (len(order) - allowed)
            with cond:
                answers.update(zip(order, values, strict=True))
                cond.notify_all()
    finally:  # whatever happened here (an error, Ctrl-C), no search is left waiting
        with cond:
            closed = True
            # a search waits for its answer from the moment it asks (pending) until the round's
            # batch is answered: Stop all of them (a stale answer is never read: closed)
            answers.update((k, _STOP) for k in range(len(starts)) if k not in answers)
            pending.clear()
            cond.notify_all()
        for thread in threads:
            if thread.ident is not None:  # started
                thread.join()
    if errors:
        raise errors[0]
