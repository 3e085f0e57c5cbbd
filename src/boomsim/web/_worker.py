"""Untrusted parsing in a child process the server can kill: a time and a memory budget.

An uploaded outline is parsed by svgelements, ezdxf and shapely, none of which can be stopped
from the outside once they run: in a thread of the server a hostile file held its simulation
slots for minutes (every request answered 429), grew the process by gigabytes that it never
gave back, and kept Ctrl-C from stopping the server. Here the work runs in a child process:

* its address space is capped (``RLIMIT_AS``) at what it holds when the job starts plus the
  memory budget, so that an allocation past it fails in the child (a ``MemoryError``, or the
  child dies) and never in the server;
* the server waits at most the time budget for the answer, then kills the child (``SIGKILL``);
* the children are forked from a small server process (``multiprocessing``'s ``forkserver``)
  that has the parsing libraries already imported, so a job starts in milliseconds, and not
  from the web server itself (no copy of its threads or its memory). Where ``forkserver`` does
  not exist (Windows) a fresh interpreter is spawned, and without the ``resource`` module there
  is no memory cap (the time budget still holds).

:func:`stop_workers` kills every child still running (the server calls it when it stops).
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import threading
from collections.abc import Callable
from typing import Any

__all__ = ["WorkerFailed", "run_in_worker", "stop_workers"]

#: Modules the fork server imports once, so that each job starts with them loaded.
PRELOAD = ("boomsim.web._outline_job",)
#: Thread pools of the numerical libraries, one thread each in the children: a pool's stacks
#: and buffers would spend the memory budget before the job does.
_THREAD_VARS = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS")

_lock = threading.Lock()
_context: Any = None
_live: set[Any] = set()


class WorkerFailed(Exception):
    """The job did not answer: ``reason`` is ``"timeout"``, ``"memory"`` or ``"crash"``."""

    def __init__(self, reason: str, message: str) -> None:
        super().__init__(message)
        self.reason = reason


def _get_context():
    """The multiprocessing context, its fork server started once with :data:`PRELOAD`."""
    global _context
    with _lock:
        if _context is not None:
            return _context
        if "forkserver" not in multiprocessing.get_all_start_methods():
            _context = multiprocessing.get_context("spawn")
            return _context
        from multiprocessing import forkserver

        ctx = multiprocessing.get_context("forkserver")
        ctx.set_forkserver_preload(list(PRELOAD))
        saved = {k: os.environ.get(k) for k in _THREAD_VARS}
        os.environ.update({k: "1" for k in _THREAD_VARS})  # read by the fork server at start
        try:
            forkserver.ensure_running()
        finally:
            for key, value in saved.items():
                if value is None:
                    os.environ.pop(key, None)
                else:
                    os.environ[key] = value
        _context = ctx
        return ctx


def _vm_size_bytes() -> int:
    with open("/proc/self/status", encoding="ascii") as status:  # boomsim-internal, Linux
        for line in status:
            if line.startswith("VmSize:"):
                return int(line.split()[1]) * 1024
    return 0  # pragma: no cover - every Linux kernel reports it


def _cap_memory(budget_bytes: int) -> None:
    try:
        import resource
    except ImportError:  # pragma: no cover - Windows: the time budget still holds
        return
    try:
        base = _vm_size_bytes()
    except OSError:  # pragma: no cover - no /proc (macOS): cap the budget alone, generously
        base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024 * 4
    limit = base + budget_bytes
    _soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    if hard != resource.RLIM_INFINITY:
        limit = min(limit, hard)
    resource.setrlimit(resource.RLIMIT_AS, (limit, hard))


def _child(send, func: Callable[..., Any], args: tuple, budget_bytes: int) -> None:
    """Run in the child: cap the memory, run the job, send ``(kind, value)`` back."""
    try:
        _cap_memory(budget_bytes)
        answer: tuple[str, Any] = ("ok", func(*args))
    except MemoryError:
        answer = ("memory", None)
    except BaseException as exc:  # sent back whole when it pickles, else as text
        # GEOS (shapely) reports a failed allocation as GEOSException("std::bad_alloc").
        answer = ("memory", None) if "bad_alloc" in str(exc) else ("error", exc)
    try:
        send.send(answer)
    except Exception:
        send.send(("error", RuntimeError(f"{type(answer[1]).__name__}: {answer[1]}")))
    finally:
        send.close()


def run_in_worker(func: Callable[..., Any], *args: Any, timeout_s: float, memory_bytes: int) -> Any:
    """``func(*args)`` in a child process, within ``timeout_s`` and ``memory_bytes``.

    Parameters
    ----------
    func : callable
        A module-level function (it is pickled by name); its result and exceptions must pickle.
    *args
        Its arguments (pickled).
    timeout_s : float
        Wall-clock budget [s]; past it the child is killed.
    memory_bytes : int
        Memory budget [bytes]: how much the child's address space may grow.

    Returns
    -------
    The function's result; an exception it raised is raised here.

    Raises
    ------
    WorkerFailed
        The child ran past the time budget (``reason="timeout"``), past the memory budget
        (``"memory"``), or died without an answer (``"crash"``).
    """
    ctx = _get_context()
    receive, send = ctx.Pipe(duplex=False)
    process = ctx.Process(target=_child, args=(send, func, args, memory_bytes), daemon=True)
    with _lock:
        _live.add(process)
    try:
        process.start()
        send.close()
        if not receive.poll(timeout_s):
            raise WorkerFailed("timeout", f"did not finish within {timeout_s:g} s")
        try:
            kind, value = receive.recv()
        except Exception:  # EOF: it died; or its answer does not unpickle
            kind, value = "crash", None
    finally:
        if process.is_alive():
            process.kill()
        process.join(5.0)
        receive.close()
        with _lock:
            _live.discard(process)
    if kind == "ok":
        return value
    if kind == "memory":
        raise WorkerFailed("memory", f"needed more than {memory_bytes / 1e6:.0f} MB of memory")
    if kind == "crash":
        code = process.exitcode
        raise WorkerFailed("crash", f"stopped without an answer (exit status {code})")
    raise value


def stop_workers() -> None:
    """Kill every child still running (their callers get ``WorkerFailed("crash")``)."""
    with _lock:
        running = list(_live)
    for process in running:
        with contextlib.suppress(Exception):
            process.kill()
