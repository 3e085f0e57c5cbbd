"""What sweeps and Monte Carlo studies share: key checks, backends, resume, progress."""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from boomsim.config import Config, ConfigError
from boomsim.studies._engine import (
    Progress,
    default_chunk_size,
    execute,
    normalize,
)
from boomsim.studies._store import PartStore, fingerprint

BACKENDS = ("serial", "parallel", "dask")

#: Most cases a study runs unless its ``max_cases`` says more: about 4 minutes of paper-model
#: flights on 2 cores, a table of ~0.2 GB in memory (183 bytes a case, measured with two keys).
#: A study is sized before anything is built.
DEFAULT_MAX_CASES = 1_000_000


def check_case_count(kind: str, count: int, max_cases: int | None) -> int:
    """``count`` if it is within ``max_cases`` (default :data:`DEFAULT_MAX_CASES`), else an error.

    Parameters
    ----------
    kind : str
        ``"sweep"`` or ``"montecarlo"``, for the message.
    count : int
        Cases the study would run.
    max_cases : int or None
        The limit; None means :data:`DEFAULT_MAX_CASES`.

    Raises
    ------
    ValueError
        One line naming the count, the limit and the option that raises it.
    """
    limit = DEFAULT_MAX_CASES if max_cases is None else max_cases
    if isinstance(limit, bool) or not isinstance(limit, int) or limit < 1:
        raise ValueError(f"max_cases = {max_cases!r}: a whole number >= 1")
    if count > limit:
        raise ValueError(
            f"{kind}: {count:,} cases, over the limit of {limit:,} "
            f"(raise it with --max-cases {count} on the command line, max_cases= in Python)"
        )
    return count


class StudyTable:
    """What every study result offers on top of its ``table`` and ``config(case)``."""

    table: pd.DataFrame

    def config(self, case: int) -> Config:  # pragma: no cover - defined by each result
        raise NotImplementedError

    @property
    def configs(self) -> list[Config | None]:
        """The config of every case (None where its values are invalid)."""
        out: list[Config | None] = []
        for case in range(len(self.table)):
            try:
                out.append(self.config(case))
            except ConfigError:
                out.append(None)
        return out

    def to_pandas(self) -> pd.DataFrame:
        """A copy of the table."""
        return self.table.copy()

    @property
    def n_errors(self) -> int:
        """Cases whose ``error`` is set (their summary is empty)."""
        return int(self.table["error"].notna().sum())

    @property
    def n_gave_up(self) -> int:
        """Cases that ran but where the solver gave up (:func:`gave_up`)."""
        return int(gave_up(self.table).sum())

    @property
    def n_failed(self) -> int:
        """Cases that failed: an error (:attr:`n_errors`) or the solver gave up
        (:attr:`n_gave_up`), the count of the CLI's warning and exit status."""
        return self.n_errors + self.n_gave_up

    def commonest_error(self) -> tuple[str, int] | None:
        """The error most cases failed with, as the first case's text, and how many failed with
        it, or None when none failed. Errors are the same when they differ only in their numbers
        (``throw.speed_mps = 69.1…: … ≤ 60`` and ``= 71.3…``: each case's drawn value), so a
        Monte Carlo whose five throws failed alike says 5 cases, not 1."""
        errors = self.table["error"].dropna().astype(str)
        if errors.empty:
            return None
        kinds = errors.map(lambda text: _NUMBER.sub("#", text))
        commonest = kinds.value_counts().index[0]
        first = errors[kinds == commonest].iloc[0]
        return first, int((kinds == commonest).sum())


def gave_up(table: pd.DataFrame) -> pd.Series:
    """Which rows of a study's table ran but where the solver gave up (``end_reason``
    ``max_steps`` or ``solver_failure``): they stopped where the integrator did, not where the
    boomerang went, so they count as failed and are no flight's numbers."""
    from boomsim.models.common import GAVE_UP

    if "end_reason" not in table:  # a table of failures only
        return pd.Series(False, index=table.index)
    return table["error"].isna() & table["end_reason"].isin(GAVE_UP)


#: A number in an error's text (``-69.1``, ``1e+308``): what tells two cases' errors apart when
#: they are the same error.
_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def check_key(key: str) -> str:
    """``key`` if it names a config value (``table.key``), else a ConfigError naming it."""
    parts = key.split(".")
    tables = ", ".join(Config.model_fields)
    if len(parts) != 2 or parts[0] not in Config.model_fields:
        raise ConfigError(f"{key}: keys are <table>.<key> with table one of {tables}")
    table, name = parts
    fields = Config.model_fields[table].annotation.model_fields  # type: ignore[union-attr]
    if name not in fields:
        raise ConfigError(f"{key}: unknown key (allowed in table {table}: {', '.join(fields)})")
    return key


def resolve_backend(backend: str | None, workers: int | None, scheduler: Any) -> str:
    """The backend implied by the arguments (``workers``/``scheduler`` mean Dask)."""
    if workers is not None and scheduler is not None:
        raise ValueError("give either workers (a local Dask cluster) or scheduler, not both")
    if workers is not None and int(workers) < 1:
        raise ValueError(f"workers = {workers}: at least 1")
    wants_dask = workers is not None or scheduler is not None
    if backend is None:
        return "dask" if wants_dask else "parallel"
    if backend not in BACKENDS:
        raise ValueError(f"backend = {backend!r}: allowed {', '.join(BACKENDS)}")
    if wants_dask and backend != "dask":
        raise ValueError(f"backend = {backend!r} with workers/scheduler: those are Dask options")
    return backend


class _Pending(Sequence[tuple[int, dict[str, Any]]]):
    """The cases still to run as ``(index, changes)``, each built when its chunk is: 8 bytes a
    case instead of ~280 for a list of dicts (measured with two keys)."""

    def __init__(self, cases: Sequence[dict[str, Any]], indices: np.ndarray) -> None:
        self.cases, self.indices = cases, indices

    def __len__(self) -> int:
        return len(self.indices)

    def __getitem__(self, i):  # type: ignore[override]
        if isinstance(i, slice):
            return [(int(j), dict(self.cases[int(j)])) for j in self.indices[i]]
        j = int(self.indices[i])
        return j, dict(self.cases[j])


def run_study(
    kind: str,
    base: Config,
    cases: Sequence[dict[str, Any]],
    keys: Sequence[str],
    *,
    fingerprint_extra: dict[str, Any] | None = None,
    workers: int | None = None,
    scheduler: Any = None,
    backend: str | None = None,
    chunk_size: int | None = None,
    out: str | Path | None = None,
    progress: Progress | None = None,
    values_of: Sequence[dict[str, Any]] | None = None,
) -> tuple[pd.DataFrame, int, int, Path | None]:
    """Run every case (resuming from ``out``'s parts); return (table, computed, resumed, out).

    ``values_of[i]`` gives the keys' values of case ``i`` where its changes do not name them
    (an arm's key, set as the whole ``boomerang`` table); by default the changes do."""
    if len(cases) == 0:
        raise ValueError(f"{kind}: no cases to run")
    backend = resolve_backend(backend, workers, scheduler)
    if chunk_size is not None and (
        isinstance(chunk_size, bool) or not isinstance(chunk_size, int | np.integer)
    ):
        raise TypeError(f"chunk_size must be a whole number, got {chunk_size!r}")
    size = default_chunk_size(base, backend) if chunk_size is None else int(chunk_size)
    if size < 1:
        raise ValueError(f"chunk_size = {chunk_size}: at least 1")
    keys = list(keys)
    total = len(cases)
    frames: list[pd.DataFrame] = []
    done: set[int] = set()
    store = None
    if out is not None:
        extra = fingerprint_extra or {}
        store = PartStore(out, fingerprint(kind, {**base.to_dict(), **extra}, cases), kind, total)
        store.open()
    try:
        previous = None if store is None else store.read_done(keys)
        if previous is not None:
            previous = previous[previous["case"] < total]
            frames.append(previous)
            done = set(previous["case"].tolist())
        todo = np.array([i for i in range(total) if i not in done], dtype=np.int64)
        pending = _Pending(cases, todo)
        count = [len(done)]
        if progress is not None:
            progress(count[0], total)

        def on_chunk(frame: pd.DataFrame) -> None:
            if store is not None:
                store.write(frame)
            frames.append(frame)
            count[0] += len(frame)
            if progress is not None:
                progress(count[0], total)

        if len(pending):
            execute(
                base,
                pending,
                keys,
                backend=backend,
                chunk_size=size,
                workers=workers,
                scheduler=scheduler,
                on_chunk=on_chunk,
            )
        table = normalize(pd.concat(frames, ignore_index=True), keys, whole=True)
        if values_of is not None:
            cases_done = table["case"].to_numpy()
            for key in keys:
                table[key] = [values_of[int(i)][key] for i in cases_done]
        written = store.write_table(table) if store is not None else None
        return table, len(pending), len(done), written
    finally:
        if store is not None:
            store.close()
