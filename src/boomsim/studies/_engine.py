"""The batch engine: run many cases (a base config plus dotted-key changes) in chunks.

A *case* is ``(index, changes)``: the flight of ``override(base, changes)``. A *chunk* is a list of
cases run as one task; :func:`run_chunk` turns it into one table row per case. Paper-model cases
are flown by the compiled batch (:mod:`boomsim.studies._kernel`), every other case by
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
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
import pandas as pd

from boomsim.config import Config, ConfigError, override
from boomsim.flight import SUMMARY_KEYS, Flight

#: Columns that every study table adds after the summary keys.
EXTRA_KEYS = ("x_return_m", "y_return_m", "error")
#: Summary keys whose values are floats (None where undefined).
FLOAT_KEYS = tuple(
    k
    for k in (*SUMMARY_KEYS, "x_return_m", "y_return_m")
    if k not in ("returned", "end_reason") and k != "model"
)
STRING_KEYS = ("end_reason", "model", "error")

#: Flights per task when ``chunk_size`` is not given: ≥ 100 ms of work per task.
DEFAULT_CHUNK = {"paper": 100, "bet": 8}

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
    return row


def _error_text(exc: BaseException) -> str:
    text = str(exc).splitlines()[0] if str(exc) else ""
    if isinstance(exc, ConfigError):
        return text
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def flight_row(flight: Flight) -> dict[str, Any]:
    """A study row of one flight: its summary plus the catch point ``x/y_return_m`` [m]."""
    row = flight.summary()
    i = flight.returned_index if flight.returned_index is not None else flight.t.size - 1
    row["x_return_m"] = _clean(flight.series["x_m"][i])
    row["y_return_m"] = _clean(flight.series["y_m"][i])
    row["error"] = None
    return row


def _simulate_row(config: Config) -> dict[str, Any]:
    from boomsim.simulate import simulate

    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            flight = simulate(config)
    except Exception as exc:  # a case never kills the study
        return _empty_row(_error_text(exc))
    return flight_row(flight)


def _paper_rows(configs: list[Config], parallel: bool) -> list[dict[str, Any]]:
    """Rows of paper-model configs, flown by the compiled batch."""
    from boomsim._paper_model import end_reason, params_and_state
    from boomsim.studies import _kernel as kb

    rows: list[dict[str, Any] | None] = [None] * len(configs)
    ok: list[int] = []
    p_rows, y_rows, s_rows, cl0s = [], [], [], []
    for j, config in enumerate(configs):
        try:
            p, y0, cl0 = params_and_state(config)
        except Exception as exc:
            rows[j] = _empty_row(_error_text(exc))
            continue
        s = config.solver
        rtol, atol = s.tolerances("paper")
        sign = 1.0 if config.throw.handedness == "right" else -1.0
        ok.append(j)
        p_rows.append(p)
        y_rows.append(y0)
        s_rows.append([s.max_time_s, rtol, atol, float(s.max_steps), s.output_step_s, sign])
        cl0s.append(cl0)
    if ok:
        n = len(ok)
        outs = np.full((n, kb.N_OUT), np.nan)
        codes = np.zeros((n, kb.N_CODES), dtype=np.int64)
        batch = kb.fly_batch_parallel if parallel and n > 1 else kb.fly_batch
        batch(np.array(y_rows), np.array(p_rows), np.array(s_rows), outs, codes)
        for k, j in enumerate(ok):
            o, c = outs[k], codes[k]
            status, event, returned = int(c[kb.C_STATUS]), int(c[kb.C_EVENT]), bool(c[2])
            reason = end_reason(returned, status, event)
            rows[j] = {
                "returned": returned,
                "flight_time_s": _clean(o[kb.O_FLIGHT_TIME]),
                "end_reason": reason,
                "miss_distance_m": _clean(o[kb.O_MISS]),
                "theta_return_deg": _clean(o[kb.O_THETA_RETURN]),
                "speed_return_mps": _clean(o[kb.O_SPEED_RETURN]),
                "spin_return_hz": _clean(o[kb.O_SPIN_RETURN]),
                "theta_launch_deg": _clean(o[kb.O_THETA_LAUNCH]),
                "max_range_m": _clean(o[kb.O_MAX_RANGE]),
                "x_max_m": _clean(o[kb.O_X_MAX]),
                "x_min_m": _clean(o[kb.O_X_MIN]),
                "y_max_m": _clean(o[kb.O_Y_MAX]),
                "y_min_m": _clean(o[kb.O_Y_MIN]),
                "cl0_plus_used": _clean(cl0s[k]),
                "max_misalignment_deg": _clean(o[kb.O_MISALIGNMENT]),
                "model": "paper",
                "x_return_m": _clean(o[kb.O_X_RETURN]),
                "y_return_m": _clean(o[kb.O_Y_RETURN]),
                "error": None,
            }
    return rows  # type: ignore[return-value]


def case_rows(
    base: Config, changes: Sequence[dict[str, Any]], parallel: bool = False
) -> list[dict[str, Any]]:
    """Summary rows (no keys, no case index) of ``override(base, c)`` for each ``c``."""
    rows: list[dict[str, Any] | None] = [None] * len(changes)
    paper: list[tuple[int, Config]] = []
    for j, change in enumerate(changes):
        try:
            config = override(base, change) if change else base
        except Exception as exc:
            rows[j] = _empty_row(_error_text(exc))
            continue
        if config.model.name == "paper":
            paper.append((j, config))
        else:
            rows[j] = _simulate_row(config)
    if paper:
        for (j, _), row in zip(paper, _paper_rows([c for _, c in paper], parallel), strict=True):
            rows[j] = row
    return rows  # type: ignore[return-value]


def normalize(frame: pd.DataFrame, keys: Sequence[str]) -> pd.DataFrame:
    """Fixed column order and dtypes, rows sorted by case (the same whatever the backend)."""
    frame = frame.reindex(columns=result_columns(keys))
    frame["case"] = frame["case"].astype("int64")
    for key in FLOAT_KEYS:
        frame[key] = frame[key].astype("float64")
    frame["returned"] = frame["returned"].astype("boolean")
    for key in STRING_KEYS:
        frame[key] = frame[key].astype("string")  # None stays missing on pandas 2 and 3
    return frame.sort_values("case", kind="stable").reset_index(drop=True)


def run_chunk(
    base: Config, cases: Sequence[Case], keys: Sequence[str], parallel: bool = False
) -> pd.DataFrame:
    """The table rows of one chunk of cases (the unit of work of every backend)."""
    rows = case_rows(base, [changes for _, changes in cases], parallel)
    records = []
    for (index, changes), row in zip(cases, rows, strict=True):
        record = {"case": index, **{k: changes.get(k) for k in keys}}
        record.update(row)
        records.append(record)
    return normalize(pd.DataFrame.from_records(records, columns=result_columns(keys)), keys)


def chunked(cases: Sequence[Case], size: int) -> list[list[Case]]:
    """Consecutive chunks of ``size`` cases."""
    return [list(cases[i : i + size]) for i in range(0, len(cases), size)]


def default_chunk_size(base: Config) -> int:
    """Cases per task: about 100–400 ms of work for the base config's model."""
    return DEFAULT_CHUNK.get(base.model.name, 8)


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
    if backend in ("serial", "parallel"):
        for chunk in chunks:
            on_chunk(run_chunk(base, chunk, keys, parallel=backend == "parallel"))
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
            on_chunk(future.result())
    finally:
        if owned is not None:
            for future in futures:
                future.cancel()
            client.close()
            if owned != "client":
                owned.close()


def warm_up() -> None:
    """Compile (or load from cache) the batch kernels in this process."""
    from boomsim.config import default_config

    run_chunk(default_config(), [(0, {})], [], parallel=False)
    run_chunk(default_config(), [(0, {}), (1, {})], [], parallel=True)
