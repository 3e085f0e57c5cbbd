"""Cooperative cancellation of long work: a study whose caller has stopped waiting stops at its
next flight or batch instead of running to its end.

The web app gives each job an event (:func:`cancellable`) and sets it when the request's time
is up (``boomsim.web._runner``); :func:`check` raises :class:`Cancelled` in the job's thread once
it is set. Checked where the job's own thread starts new work: each :func:`boomsim.simulate`,
each batch of the studies' engine (``case_rows``: the tuner's and the optimiser's rounds) and
each chunk of a study (``execute``). A compiled flight is not interrupted: the work stops at
most one flight (or one round or chunk) after the event is set. Outside :func:`cancellable`
nothing is ever cancelled.
"""

from __future__ import annotations

import threading
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar

__all__ = ["Cancelled", "cancellable", "check", "interrupts_kept"]

_EVENT: ContextVar[threading.Event | None] = ContextVar("boomsim_cancel", default=None)


class Cancelled(BaseException):
    """The work was cancelled: whoever asked for it has stopped waiting for the answer.

    A ``BaseException``, like ``KeyboardInterrupt``: the studies turn a case's ``Exception``
    into its error row and go on, and a cancelled study must not go on.
    """


@contextmanager
def cancellable(event: threading.Event) -> Iterator[None]:
    """Run the block so that :func:`check` raises :class:`Cancelled` once ``event`` is set
    (in this thread and its context only: worker threads of a study are stopped by it)."""
    token = _EVENT.set(event)
    try:
        yield
    finally:
        _EVENT.reset(token)


def check() -> None:
    """Raise :class:`Cancelled` if this work's event (:func:`cancellable`) is set."""
    event = _EVENT.get()
    if event is not None and event.is_set():
        raise Cancelled("the work was cancelled: its caller stopped waiting for the answer")


@contextmanager
def interrupts_kept() -> Iterator[None]:
    """Run a compiled call so that Ctrl-C during it is a ``KeyboardInterrupt``: numba returns a
    ``SystemError`` ("returned a result with an exception set") chained to it, which a study
    took for a failed case and went on (a studies trial: a serial Monte Carlo ran to its end,
    its interrupted throw stored as failed; ``tune`` ignored Ctrl-C)."""
    try:
        yield
    except SystemError as exc:
        seen, cause = 0, exc.__cause__ or exc.__context__
        while cause is not None and seen < 16:
            if isinstance(cause, KeyboardInterrupt):
                raise KeyboardInterrupt from None
            seen, cause = seen + 1, cause.__cause__ or cause.__context__
        raise
