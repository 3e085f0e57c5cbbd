"""The batch engine: run many cases (a base config plus dotted-key changes) in chunks.

A *case* is ``(index, changes)``: the flight of ``override(base, changes)``. A *chunk* is a list of
cases run as one task; :func:`run_chunk` turns it into one table row per case. Paper-model cases
are flown by the compiled batch (:mod:`boomsim.models.paper.batch`), every other case by
:func:`boomsim.simulate`. A case that raises (a bad value → ``ConfigError``, anything else the
model throws) is a row with its ``error`` and an empty summary; it never stops the study.

Backends (:func:`execute`) differ only in where chunks run — ``"serial"`` (this process, one
core), ``"parallel"`` (this process, paper cases spread over the cores with numba ``prange``) and
``"dask"`` (one task per chunk on a Dask cluster, a single thread per worker) — so every backend
gives the same table, bit for bit.
"""

from __future__ import annotations

import logging
import math
import warnings
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd

from boomsim._cancel import check as check_cancelled
from boomsim._cancel import interrupts_kept
from boomsim.config import Config, ConfigError, override
from boomsim.flight import SUMMARY_KEYS, Flight, make_summary

#: Columns that every study table adds after the summary keys.
EXTRA_KEYS = ("x_return_m", "y_return_m", "error", "warnings")
#: Summary keys whose values are floats (None where undefined).
FLOAT_KEYS = tuple(
    k
    for k in (*SUMMARY_KEYS, "x_return_m", "y_return_m")
    if k not in ("returned", "end_reason") and k != "model"
)
STRING_KEYS = ("end_reason", "model", "error", "warnings")
#: Between two of a row's warnings in the ``warnings`` column (no warning text contains it).
WARNINGS_SEPARATOR = "; "

#: Flights per task when ``chunk_size`` is not given: ≥ 100 ms of work per task (a default paper
#: flight costs ~0.65 ms on one core; a returning 6-DOF flight ~25 ms). The ``"parallel"``
#: backend makes its chunks larger (:func:`default_chunk_size`): paper chunks as many times as
#: it has threads, so that the per-chunk table work stays below ~10 % of the time, and 6-DOF
#: chunks twice that, so that a thread idling at a chunk's end costs little.
DEFAULT_CHUNK = {"paper": 200, "bet": 8}

Case = tuple[int, dict[str, Any]]
Progress = Callable[[int, int], None]


def result_columns(keys: Sequence[str]) -> list[str]:
    """Column order of a study table: ``case``, the study's keys, the summary, the extras."""
    return ["case", *keys, *SUMMARY_KEYS, *EXTRA_KEYS]


def _clean(value: float) -> float | None:
    value = float(value)
    return value if math.isfinite(value) else None


def _empty_row(error: str) -> dict[str, Any]:
    row: dict[str, Any] = dict.fromkeys((*SUMMARY_KEYS, "x_return_m", "y_return_m"))
    row["error"] = error
    row["warnings"] = ""
    return row


def _error_text(exc: BaseException) -> str:
    """The first line of a case's error, never its exception's class name."""
    text = str(exc).splitlines()[0] if str(exc).strip() else ""
    return text or "the case failed without a message"


def flight_row(flight: Flight) -> dict[str, Any]:
    """A study row of one flight: its summary plus the catch point ``x/y_return_m`` [m]."""
    i = flight.returned_index if flight.returned_index is not None else flight.t.size - 1
    return _with_catch_point(
        flight.summary(), flight.series["x_m"][i], flight.series["y_m"][i], flight.warnings
    )


def _with_catch_point(
    summary: dict[str, Any], x_m: float, y_m: float, warnings: Sequence[str]
) -> dict[str, Any]:
    """A study row: a summary (:func:`boomsim.flight.make_summary`) plus the catch point [m]
    and the flight's warnings, joined by :data:`WARNINGS_SEPARATOR` ("" when none)."""
    summary["x_return_m"] = _clean(x_m)
    summary["y_return_m"] = _clean(y_m)
    summary["error"] = None
    summary["warnings"] = WARNINGS_SEPARATOR.join(warnings)
    return summary


def _simulate_row(base: Config, change: dict[str, Any] | Config) -> dict[str, Any]:
    """The row of ``simulate(override(base, change))`` (``change`` may be the case's config
    itself); warnings must already be silenced by the caller (a ``catch_warnings`` per thread
    would race on the global filter list)."""
    from boomsim.simulate import simulate

    try:
        if isinstance(change, Config):
            config = change
        else:
            config = override(base, change) if change else base
        flight = simulate(config)
    except Exception as exc:  # a case never kills the study
        return _empty_row(_error_text(exc))
    return flight_row(flight)


def _simulate_rows(
    base: Config, changes: Sequence[dict[str, Any] | Config], parallel: bool
) -> list[dict[str, Any]]:
    """Rows of cases flown by ``simulate`` (6-DOF): with ``parallel``, on a thread per core.

    Each thread builds its case's config and flies it: the compiled 6-DOF flight releases the
    GIL, so one thread's Python set-up and summary overlap the other's flight (built in the
    calling thread, the configs were a serial part of every chunk). Each case is computed
    alone, so the rows are the same as one after the other.
    """
    import numba

    threads = numba.get_num_threads() if parallel else 1
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        if threads < 2 or len(changes) < 2:
            return [_simulate_row(base, c) for c in changes]
        from concurrent.futures import ThreadPoolExecutor

        with ThreadPoolExecutor(max_workers=threads, thread_name_prefix="boomsim") as pool:
            return list(pool.map(_simulate_row, [base] * len(changes), changes))


def _model_name(base: Config, change: dict[str, Any]) -> str | None:
    """The model of a case read from its change and the base, or None when the change sets the
    model in a way only its config tells (a ``model`` table)."""
    if "model.name" in change:
        name = change["model.name"]
        return name if isinstance(name, str) else None
    return None if "model" in change else base.model.name


@dataclass
class _Batch:
    """One chunk's cases made ready for the compiled batch (:func:`_prepare`).

    ``rows`` holds the rows already known (errors, and cases of models flown by ``simulate``);
    ``paper`` indexes the rows the compiled batch will fill, from ``arrays``; ``configs`` and
    ``cl0s`` are those cases' configs and Cl0+ (for their warnings).
    """

    rows: list[dict[str, Any] | None]
    paper: list[int] = field(default_factory=list)
    configs: list[Config] = field(default_factory=list)
    cl0s: list[float] = field(default_factory=list)
    arrays: tuple[np.ndarray, ...] = ()


def _prepare(base: Config, changes: Sequence[dict[str, Any]], parallel: bool = False) -> _Batch:
    """Validate every case; fly the non-paper ones; stack the paper ones' kernel inputs."""
    from boomsim.models.paper import batch as kb
    from boomsim.models.paper.model import params_and_state

    batch = _Batch(rows=[None] * len(changes))
    p_rows, y_rows, s_rows = [], [], []
    others: list[tuple[int, dict[str, Any] | Config]] = []
    for j, change in enumerate(changes):
        if _model_name(base, change) not in (None, "paper"):
            others.append((j, change))  # built and flown by a worker (_simulate_rows)
            continue
        try:
            config = override(base, change) if change else base
            if config.model.name != "paper":
                others.append((j, config))
                continue
            p, y0, cl0 = params_and_state(config)
        except Exception as exc:  # a case never kills the study
            batch.rows[j] = _empty_row(_error_text(exc))
            continue
        s = config.solver
        rtol, atol = s.tolerances("paper")
        sign = 1.0 if config.throw.handedness == "right" else -1.0
        batch.paper.append(j)
        p_rows.append(p)
        y_rows.append(y0)
        bound = config.model.misalignment_warn_deg
        s_rows.append([s.max_time_s, rtol, atol, float(s.max_steps), s.output_step_s, sign, bound])
        batch.configs.append(config)
        batch.cl0s.append(cl0)
    rows = _simulate_rows(base, [c for _, c in others], parallel)
    for (j, _), row in zip(others, rows, strict=True):
        batch.rows[j] = row
    if batch.paper:
        n = len(batch.paper)
        outs = np.full((n, kb.N_OUT), np.nan)
        codes = np.zeros((n, kb.N_CODES), dtype=np.int64)
        params = np.array([tuple(p) for p in p_rows], dtype=kb.PARAMS_DTYPE)
        batch.arrays = (np.array(y_rows), params, np.array(s_rows), outs, codes)
    return batch


def _fly(batch: _Batch, parallel: bool) -> None:
    """Run the compiled batch of ``batch`` (it releases the GIL while it flies)."""
    from boomsim.models.paper import batch as kb

    if not batch.paper:
        return
    with interrupts_kept():
        if parallel and len(batch.paper) > 1:
            import numba

            kb.fly_batch_parallel(*batch.arrays, numba.get_num_threads())
        else:
            kb.fly_batch(*batch.arrays)


def _finish(batch: _Batch) -> list[dict[str, Any]]:
    """Every row of a flown ``batch``: the compiled outputs turned into summary rows."""
    from boomsim.models.common import end_reason
    from boomsim.models.paper import batch as kb
    from boomsim.models.paper.model import EVENT_REASONS, flight_warnings

    rows = batch.rows
    if batch.paper:
        outs, codes = batch.arrays[3], batch.arrays[4]
        for k, j in enumerate(batch.paper):
            o, c = outs[k], codes[k]
            status, event = int(c[kb.C_STATUS]), int(c[kb.C_EVENT])
            returned = bool(c[kb.C_RETURNED])
            row = make_summary(
                {
                    "returned": returned,
                    "flight_time_s": o[kb.O_FLIGHT_TIME],
                    "end_reason": end_reason(returned, status, EVENT_REASONS, event),
                    "miss_distance_m": o[kb.O_MISS],
                    "theta_return_deg": o[kb.O_THETA_RETURN],
                    "speed_return_mps": o[kb.O_SPEED_RETURN],
                    "spin_return_hz": o[kb.O_SPIN_RETURN],
                    "theta_launch_deg": o[kb.O_THETA_LAUNCH],
                    "max_range_m": o[kb.O_MAX_RANGE],
                    "x_max_m": o[kb.O_X_MAX],
                    "x_min_m": o[kb.O_X_MIN],
                    "y_max_m": o[kb.O_Y_MAX],
                    "y_min_m": o[kb.O_Y_MIN],
                    # the level-flight model flies at its release height (z_m is constant)
                    "max_height_m": float(batch.configs[k].throw.release_height_m),
                    "cl0_plus_used": float(batch.cl0s[k]),
                    "max_misalignment_deg": o[kb.O_MISALIGNMENT],
                    "model": "paper",
                }
            )
            found = flight_warnings(
                batch.configs[k], o[kb.O_MISALIGNMENT], o[kb.O_MIS_PASSED_T], batch.cl0s[k]
            )
            texts = [text for text, _ in found]
            rows[j] = _with_catch_point(row, o[kb.O_X_RETURN], o[kb.O_Y_RETURN], texts)
    return rows  # type: ignore[return-value]


def case_rows(
    base: Config, changes: Sequence[dict[str, Any]], parallel: bool = False
) -> list[dict[str, Any]]:
    """Summary rows (no keys, no case index) of ``override(base, c)`` for each ``c``."""
    check_cancelled()  # a job past its deadline flies no more batches (boomsim._cancel)
    batch = _prepare(base, changes, parallel)
    _fly(batch, parallel)
    return _finish(batch)


def case_row(base: Config, change: dict[str, Any]) -> dict[str, Any]:
    """The summary row of ``override(base, change)`` alone, the bits of :func:`case_rows`'s row
    of it, for callers that fly from several threads at once (``tune``'s overlapped searches):
    warnings must already be silenced by the caller (a ``catch_warnings`` per thread would race
    on the global filter list)."""
    check_cancelled()
    try:
        config = override(base, change) if change else base
    except Exception as exc:  # a case never kills the study
        return _empty_row(_error_text(exc))
    if config.model.name != "paper":
        return _simulate_row(base, config)
    batch = _prepare(config, [{}])
    _fly(batch, False)
    return _finish(batch)[0]


def normalize(frame: pd.DataFrame, keys: Sequence[str], whole: bool = False) -> pd.DataFrame:
    """Fixed column order and dtypes, rows sorted by case (the same whatever the backend).

    The dtype of a varied key's column is inferred from its values (a chunk of ``None`` only is
    ``object``, one with numbers ``float64``); ``whole=True`` (the finished table) infers it again
    over every row, so that it does not depend on where the chunks were cut.
    """
    columns = result_columns(keys)
    if list(frame.columns) != columns:
        frame = frame.reindex(columns=columns)
    if whole:
        frame = frame.assign(**{k: pd.Series(frame[k].tolist(), index=frame.index) for k in keys})
    dtypes = {"case": "int64", "returned": "boolean"}
    dtypes.update(dict.fromkeys(FLOAT_KEYS, "float64"))
    dtypes.update(dict.fromkeys(STRING_KEYS, "string"))  # None stays missing on pandas 2 and 3
    have = frame.dtypes.astype(str)
    casts = {k: v for k, v in dtypes.items() if have[k] != v}
    if casts:  # a cast per column that needs one (most come right from the records)
        frame = frame.astype(casts)
    if not frame["case"].is_monotonic_increasing:
        frame = frame.sort_values("case", kind="stable")
    return frame.reset_index(drop=True)


def run_chunk(
    base: Config, cases: Sequence[Case], keys: Sequence[str], parallel: bool = False
) -> pd.DataFrame:
    """The table rows of one chunk of cases (the unit of work of every backend)."""
    return _frame(cases, keys, case_rows(base, [changes for _, changes in cases], parallel))


def _frame(
    cases: Sequence[Case], keys: Sequence[str], rows: Sequence[dict[str, Any]]
) -> pd.DataFrame:
    """The normalized table of ``rows``, built column by column (a record-wise build and cast
    cost ~80 µs per case, a quarter of a paper flight)."""
    floats, strings = set(FLOAT_KEYS), set(STRING_KEYS)
    columns: dict[str, Any] = {}
    for name in result_columns(keys):  # in table order: no reindexing afterwards
        if name == "case":
            columns[name] = np.array([index for index, _ in cases], dtype=np.int64)
        elif name in floats:  # None becomes NaN
            columns[name] = np.array([row[name] for row in rows], dtype=np.float64)
        elif name == "returned":
            columns[name] = pd.array([row[name] for row in rows], dtype="boolean")
        elif name in strings:
            columns[name] = pd.array([row[name] for row in rows], dtype="string")
        else:  # a varied key
            columns[name] = [changes.get(name) for _, changes in cases]
    return normalize(pd.DataFrame(columns), keys)


def chunked(cases: Sequence[Case], size: int) -> Iterator[list[Case]]:
    """Consecutive chunks of ``size`` cases, each built when it is reached (a lazy ``cases``
    stays lazy: only one chunk of the serial and parallel backends is in memory)."""
    return (list(cases[i : i + size]) for i in range(0, len(cases), size))


def default_chunk_size(base: Config, backend: str = "serial") -> int:
    """Cases per task: about 100–400 ms of work for the base config's model on one core."""
    size = DEFAULT_CHUNK.get(base.model.name, 8)
    if backend == "parallel":
        import numba

        # paper: the compiled batch flies each chunk on every thread; 6-DOF: one flight per
        # thread at a time, and a thread idles at the end of each chunk until the last flight
        # is done (about half a flight per thread per chunk: 3 % with 16 flights per thread)
        size *= numba.get_num_threads() * (1 if base.model.name == "paper" else 2)
    return size


def _dask_client(workers: int | None, scheduler: Any):
    try:
        from distributed import Client, LocalCluster
    except ImportError:  # pragma: no cover - dask is an optional dependency
        raise ConfigError(
            "--workers/--scheduler need dask[distributed] (pip install 'boomsim[studies]')"
        ) from None
    if scheduler is not None:
        if isinstance(scheduler, Client):
            return scheduler, None
        return Client(scheduler), "client"
    cluster = LocalCluster(
        n_workers=int(workers or 1),
        threads_per_worker=1,
        processes=True,
        dashboard_address=None,
        silence_logs=logging.ERROR,
    )
    return Client(cluster), cluster


def execute(
    base: Config,
    pending: Sequence[Case],
    keys: Sequence[str],
    *,
    backend: str,
    chunk_size: int,
    workers: int | None = None,
    scheduler: Any = None,
    on_chunk: Callable[[pd.DataFrame], None],
) -> None:
    """Run ``pending`` cases in chunks on ``backend``, handing each finished chunk to ``on_chunk``.

    Chunks finish in any order on ``"dask"``; ``on_chunk`` gets each as soon as it is done (to be
    written and counted), so an interrupted run keeps every finished chunk.
    """
    chunks = chunked(pending, chunk_size)
    if backend == "serial":
        for chunk in chunks:
            on_chunk(run_chunk(base, chunk, keys))
        return
    if backend == "parallel":
        if _streams(base):
            _execute_streamed(base, chunks, keys, on_chunk)
            return
        for chunk in chunks:
            on_chunk(run_chunk(base, chunk, keys, parallel=True))
        return
    if backend != "dask":
        raise ValueError(f"backend = {backend!r}: allowed 'serial', 'parallel' or 'dask'")
    from distributed import as_completed

    client, owned = _dask_client(workers, scheduler)
    futures = []
    try:
        futures = [
            client.submit(run_chunk, base, chunk, list(keys), False, pure=False) for chunk in chunks
        ]
        for future in as_completed(futures):
            check_cancelled()
            on_chunk(future.result())
    finally:
        if owned is not None:
            for future in futures:
                future.cancel()
            client.close()
            if owned != "client":
                owned.close()


def _streams(base: Config) -> bool:
    """Whether the ``"parallel"`` backend streams ``base``'s cases through one pool of threads
    (:func:`_execute_streamed`): 6-DOF studies on more than one thread."""
    import numba

    return base.model.name == "bet" and numba.get_num_threads() > 1


def _execute_streamed(
    base: Config,
    chunks: Iterator[list[Case]],
    keys: Sequence[str],
    on_chunk: Callable[[pd.DataFrame], None],
) -> None:
    """The ``"parallel"`` backend for 6-DOF studies: every case on one pool of a thread per core,
    the next chunk's cases queued behind the current one's, so that no thread waits at a
    chunk's end for the last flight and the finished chunk's table is built and written while
    the next one flies (docs/studies.md, "Backends"). Each case is computed alone and the
    chunks are handed to ``on_chunk`` in order: the table is that of one chunk after another.
    A chunk with a case that sets the model (``model.name``, a ``model`` table) is run as
    :func:`run_chunk` runs it, once the chunks before it are handed on. An error or an
    interrupt cancels the cases not yet started; those running finish first (at most one flight
    per thread).
    """
    from collections import deque
    from concurrent.futures import ThreadPoolExecutor

    import numba

    pool = ThreadPoolExecutor(max_workers=numba.get_num_threads(), thread_name_prefix="boomsim")
    queued: deque = deque()

    def hand_on(keep: int) -> None:
        while len(queued) > keep:
            done, futures = queued.popleft()
            on_chunk(_frame(done, keys, [f.result() for f in futures]))

    # the workers' flights are silenced as _simulate_rows silences them: one filter, set here
    # for as long as any flight may run (a filter per thread would race)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            for chunk in chunks:
                check_cancelled()
                if any(_model_name(base, c) != "bet" for _, c in chunk):
                    hand_on(0)
                    on_chunk(run_chunk(base, chunk, keys, parallel=True))
                    continue
                queued.append((chunk, [pool.submit(_simulate_row, base, c) for _, c in chunk]))
                hand_on(1)
            hand_on(0)
        finally:
            pool.shutdown(wait=True, cancel_futures=True)


def warm_up() -> None:
    """Compile (or load from cache) the batch kernels in this process."""
    from boomsim.config import default_config

    run_chunk(default_config(), [(0, {})], [], parallel=False)
    run_chunk(default_config(), [(0, {}), (1, {})], [], parallel=True)
