"""The web app's pool of simulation slots: at most ``max_concurrent`` jobs at once, each with a
wall-clock timeout, every failure an :class:`~boomsim.web._errors.ApiError` (429 busy, 503
shutting down, 504 timed out, 422 a bad config, 500 a bug, logged)."""

from __future__ import annotations

import asyncio
import logging
import threading
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import Any

from boomsim._cancel import cancellable
from boomsim.config import ConfigError
from boomsim.web._errors import ApiError, config_error_details, internal_error

__all__ = ["Runner"]

_LOG = logging.getLogger("boomsim.web")


class Runner:
    """At most ``max_concurrent`` simulations at once, each with a wall-clock timeout.

    A slot is taken before a job starts and given back when the job's thread finishes — not when
    its request times out — so a slow flight keeps its slot and the server never runs more than
    the limit. A job whose request has timed out is cancelled (:mod:`boomsim._cancel`): a
    study (tune, assess, optimise, advise, fit) stops at its next flight, round or chunk and
    gives its slot back. (A compiled flight cannot be interrupted; the caps on
    ``solver.max_time_s``, ``solver.max_steps`` and the elements bound how long it can keep the
    slot.)
    """

    def __init__(self, max_concurrent: int) -> None:
        self.max_concurrent = max_concurrent
        self._slots = threading.BoundedSemaphore(max_concurrent)
        self._pool = ThreadPoolExecutor(max_concurrent, thread_name_prefix="boomsim-web")

    async def run(self, func: Callable[..., Any], *args: Any, timeout_s: float, what: str) -> Any:
        if not self._slots.acquire(blocking=False):
            raise ApiError.one(
                429,
                "server",
                f"busy: {self.max_concurrent} simulation(s) already running, this server's "
                "limit; try again in a moment",
                headers={"Retry-After": "2"},
            )

        stop = threading.Event()

        def job() -> Any:
            try:
                with cancellable(stop):
                    return func(*args)
            finally:
                self._slots.release()

        try:
            future = self._pool.submit(job)
        except RuntimeError:  # pool shut down
            self._slots.release()
            raise ApiError.one(503, "server", "the server is shutting down") from None
        try:
            return await asyncio.wait_for(asyncio.wrap_future(future), timeout_s)
        except asyncio.CancelledError:  # the request's task was cancelled: nobody waits
            stop.set()
            raise
        except TimeoutError:
            stop.set()  # the job stops at its next flight, round or chunk
            raise ApiError.one(
                504,
                "server",
                f"the {what} did not finish within {timeout_s:g} s, this server's limit "
                "(try a shorter solver.max_time_s, fewer elements or the paper model)",
            ) from None
        except ConfigError as exc:
            raise ApiError(422, config_error_details(str(exc))) from None
        except ApiError:
            raise
        except Exception:
            _LOG.exception("the %s failed", what)
            raise internal_error(what) from None

    def shutdown(self) -> None:
        self._pool.shutdown(wait=False, cancel_futures=True)
