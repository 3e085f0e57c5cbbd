"""Parameter sweeps: every combination of the listed values of some config keys."""

from __future__ import annotations

import itertools
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from boomsim.config import Config, ConfigError, override, parse_value
from boomsim.studies._engine import Progress
from boomsim.studies._study import StudyTable, check_key, run_study

__all__ = ["SweepResult", "grid", "parse_vary", "sweep"]

_RANGE = re.compile(r"^\s*([^:]+):([^:]+):([^:]+)\s*$")


def parse_vary(text: str) -> tuple[str, list[Any]]:
    """Parse ``key=start:stop:n`` (n values, both ends included) or ``key=a,b,c``.

    Values of a list are TOML literals (``2.5``, ``true``) or text (``left``).

    Raises
    ------
    ConfigError
        A ValueError naming the bad item: no ``=``, an unknown key, a bad range.
    """
    if "=" not in text:
        raise ConfigError(f"--vary {text!r}: expected key=start:stop:n or key=a,b,c")
    key, spec = (part.strip() for part in text.split("=", 1))
    check_key(key)
    match = _RANGE.match(spec)
    if match:
        try:
            start, stop = float(match.group(1)), float(match.group(2))
            n = int(match.group(3))
        except ValueError:
            raise ConfigError(
                f"--vary {text!r}: start:stop:n needs two numbers and a whole count"
            ) from None
        if n < 2 and start != stop:
            raise ConfigError(f"--vary {text!r}: n = {n}, need at least 2 values")
        return key, [float(v) for v in np.linspace(start, stop, max(n, 1))]
    if ":" in spec:
        raise ConfigError(f"--vary {text!r}: a range is start:stop:n (three parts)")
    values = [parse_value(v.strip()) for v in spec.split(",") if v.strip()]
    if not values:
        raise ConfigError(f"--vary {text!r}: no values")
    return key, values


def grid(vary: Mapping[str, Sequence[Any]]) -> list[dict[str, Any]]:
    """Every combination of the values, the first key varying slowest: ``{key: value}`` each."""
    keys = list(vary)
    for key in keys:
        check_key(key)
        if len(vary[key]) == 0:
            raise ConfigError(f"{key}: no values to vary")
    values = [[_python(v) for v in vary[k]] for k in keys]
    return [dict(zip(keys, combo, strict=True)) for combo in itertools.product(*values)]


@dataclass(frozen=True)
class SweepResult(StudyTable):
    """The outcome of :func:`sweep`.

    Attributes
    ----------
    table : DataFrame
        One row per case in grid order: ``case``, one column per varied key (its dotted name, in
        the key's unit), every key of ``Flight.summary()``, the catch point ``x_return_m`` and
        ``y_return_m`` [m, throw frame] and ``error`` (None, or why the case failed; its summary
        is then empty).
    base : Config
        The config every case overrides.
    vary : dict of str to tuple
        The values of each varied key.
    computed, resumed : int
        Cases computed in this call, and read back from an earlier run's parts.
    out : Path or None
        Where the table was written.
    """

    table: pd.DataFrame
    base: Config
    vary: dict[str, tuple[Any, ...]]
    computed: int = 0
    resumed: int = 0
    out: Path | None = None

    @property
    def keys(self) -> list[str]:
        return list(self.vary)

    def config(self, case: int) -> Config:
        """The config of one case (``override(base, its values)``; raises for a failed one)."""
        row = self.table.iloc[case]
        return override(self.base, {k: _python(row[k]) for k in self.vary})

    def plot(self, metric: str = "miss_distance_m", ax=None):
        """Line plot (one key) or heat map (two or more keys) of ``metric``; returns the axes."""
        from boomsim.studies.plots import plot_sweep

        return plot_sweep(self.table, self.keys, metric, ax=ax)


def _python(value: Any) -> Any:
    return value.item() if isinstance(value, np.generic) else value


def sweep(
    config: Config,
    vary: Mapping[str, Sequence[Any]],
    *,
    workers: int | None = None,
    scheduler: Any = None,
    backend: str | None = None,
    chunk_size: int | None = None,
    out: str | Path | None = None,
    progress: Progress | None = None,
) -> SweepResult:
    """Fly every combination of the ``vary`` values (each case is ``override(config, ...)``).

    Parameters
    ----------
    config : Config
        The base config; its model (``model.name``) and solver settings apply to every case.
    vary : mapping of str to sequence
        ``{"throw.speed_mps": [18, 20, 22], ...}`` — values in the unit of each key.
    workers : int, optional
        Run on a local Dask cluster of this many single-threaded worker processes.
    scheduler : str or distributed.Client, optional
        Run on an existing Dask cluster (its address, or a client).
    backend : {"serial", "parallel", "dask"}, optional
        Default ``"dask"`` with workers/scheduler, else ``"parallel"`` (paper-model flights spread
        over this machine's cores, 6-DOF flights on a thread per core). Results never depend on
        it.
    chunk_size : int, optional
        Cases per task (default 200 paper-model flights, times the thread count on
        ``"parallel"``, or 8 BET flights: ≥ 100 ms of work).
    out : str or Path, optional
        Write the table here (``.parquet`` or ``.csv``), with finished chunks kept in
        ``<out>.parts/``; a rerun with the same ``out`` skips the cases already there.
    progress : callable, optional
        ``progress(done, total)`` [cases], called at the start and after each chunk.

    Returns
    -------
    SweepResult
    """
    if not isinstance(config, Config):
        raise TypeError(f"sweep expects a boomsim Config, got {type(config).__name__}")
    cases = grid(vary)
    keys = list(vary)
    table, computed, resumed, written = run_study(
        "sweep",
        config,
        cases,
        keys,
        workers=workers,
        scheduler=scheduler,
        backend=backend,
        chunk_size=chunk_size,
        out=out,
        progress=progress,
    )
    return SweepResult(
        table=table,
        base=config,
        vary={k: tuple(v) for k, v in vary.items()},
        computed=computed,
        resumed=resumed,
        out=written,
    )
