"""Parameter sweeps: every combination of the listed values of some config keys."""

from __future__ import annotations

import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from boomsim._config_text import short_repr
from boomsim.config import Config, ConfigError, override, parse_value
from boomsim.studies._engine import Progress
from boomsim.studies._keys import (
    changes_for,
    check_any_key,
    check_derived,
    check_overlaps,
    flown_spec,
    is_real,
    key_spec,
    set_keys,
)
from boomsim.studies._study import StudyTable, check_case_count, run_study

__all__ = ["Grid", "Linspace", "SweepResult", "check_values", "grid", "parse_vary", "sweep"]


class Linspace(Sequence[float]):
    """``numpy.linspace(start, stop, n)`` computed value by value: ``n`` may be huge for free.

    ``parse_vary("k=18:22:100000000")`` must not allocate 800 MB before the study is sized.
    """

    def __init__(self, start: float, stop: float, n: int) -> None:
        self.start, self.stop, self.n = float(start), float(stop), int(n)

    def __len__(self) -> int:
        return self.n

    def __getitem__(self, i):  # type: ignore[override]
        if isinstance(i, slice):
            return [self[j] for j in range(*i.indices(self.n))]
        if not -self.n <= i < self.n:
            raise IndexError(i)
        i %= self.n
        if self.n == 1:
            return self.start
        if i == self.n - 1:
            return self.stop
        return float(self.start + i * ((self.stop - self.start) / (self.n - 1)))

    def __repr__(self) -> str:
        return f"Linspace({self.start:g}, {self.stop:g}, {self.n})"


class Grid(Sequence[dict[str, Any]]):
    """Every combination of some keys' values, case ``i`` built on demand (first key slowest).

    Parameters
    ----------
    keys : sequence of str
    values : sequence of sequences
        The values of each key (any sized, indexable sequence, e.g. :class:`Linspace`).
    """

    def __init__(self, keys: Sequence[str], values: Sequence[Sequence[Any]]) -> None:
        self.keys = list(keys)
        self.values = list(values)
        self._sizes = [len(v) for v in self.values]
        self._n = math.prod(self._sizes)

    def __len__(self) -> int:
        return self._n

    def __getitem__(self, i):  # type: ignore[override]
        if isinstance(i, slice):
            return [self[j] for j in range(*i.indices(self._n))]
        if not -self._n <= i < self._n:
            raise IndexError(i)
        i %= self._n
        case: dict[str, Any] = {}
        for key, values, size in zip(
            reversed(self.keys), reversed(self.values), reversed(self._sizes), strict=True
        ):
            i, j = divmod(i, size)
            case[key] = _python(values[j])
        return {k: case[k] for k in self.keys}


_RANGE = re.compile(r"^\s*([^:]+):([^:]+):([^:]+)\s*$")


def parse_vary(text: str) -> tuple[str, Sequence[Any]]:
    """Parse ``key=start:stop:n`` (n values, both ends included) or ``key=a,b,c``.

    Values of a list are TOML literals (``2.5``, ``true``) or text (``left``).

    Raises
    ------
    ConfigError
        A ValueError naming the bad item: no ``=``, an unknown key, a bad range.
    """
    shown = short_repr(text)  # a pasted megabyte is not repeated back
    if "=" not in text:
        raise ConfigError(f"--vary {shown}: expected key=start:stop:n or key=a,b,c")
    key, spec = (part.strip() for part in text.split("=", 1))
    check_any_key(key)
    match = _RANGE.match(spec)
    if match:
        try:
            start, stop = float(match.group(1)), float(match.group(2))
            n = int(match.group(3))
        except ValueError:
            raise ConfigError(
                f"--vary {shown}: start:stop:n needs two numbers and a whole count"
            ) from None
        if not (math.isfinite(start) and math.isfinite(stop)):
            raise ConfigError(f"--vary {shown}: start and stop must be finite numbers")
        if n < 1 or (n < 2 and start != stop):
            raise ConfigError(f"--vary {shown}: n = {n}, need at least 2 values")
        return key, Linspace(start, stop, n)
    if ":" in spec:
        raise ConfigError(f"--vary {shown}: a range is start:stop:n (three parts)")
    values = [parse_value(v.strip(), f"--vary {key}") for v in spec.split(",") if v.strip()]
    if not values:
        raise ConfigError(f"--vary {shown}: no values")
    return key, values


def grid(vary: Mapping[str, Sequence[Any]]) -> Grid:
    """Every combination of the values, the first key varying slowest: ``{key: value}`` each.

    The cases are built on demand (``len(grid(vary))`` costs nothing), so a study is sized
    before it allocates anything.
    """
    if not isinstance(vary, Mapping):
        raise TypeError(f"vary must be a mapping {{key: values}}, got {type(vary).__name__}")
    keys = list(vary)
    values = []
    for key in keys:
        check_any_key(key)
        items = vary[key]
        if isinstance(items, str) or not isinstance(items, Sequence | np.ndarray):
            raise TypeError(f"vary[{key!r}] must be a sequence of values, got {items!r}")
        if len(items) == 0:
            raise ConfigError(f"{key}: no values to vary")
        values.append(items)
    return Grid(keys, values)


def _hashable(value: Any) -> bool:
    try:
        hash(value)
    except TypeError:
        return False
    return True


def check_values(config: Config, vary: Mapping[str, Sequence[Any]]) -> None:
    """A ConfigError when a number to vary lies outside its key's own schema range
    (``throw.speed_mps = -5``: every case with it would fail), for a caller that wants the grid
    refused before it starts (``boomsim sweep``: bad input, exit 2), and likewise a text or a
    switch its key refuses on its own (``model.drag = "maybe"``). :func:`sweep` itself flies such
    a case as an error row, as it does any case that fails. Ranges and choices that depend on
    another key are left to each case's validation (a grid may pair them)."""
    for key, items in vary.items():
        _check_numbers(config, key, [v for v in items if is_real(v)])
        for value in dict.fromkeys(v for v in items if not is_real(v) and _hashable(v)):
            # a text or a switch (model.drag = "maybe"): the key's own validation, alone; an
            # error about another key (a pairing the grid may make right) is left to the cases
            try:
                override(config, {key: value})
            except ConfigError as exc:  # (a ValueError: caught before the others)
                if str(exc).startswith(f"{key} "):
                    raise ConfigError(
                        f"{exc} (the sweep was not started: every case with this value would fail)"
                    ) from None
            except (KeyError, TypeError, ValueError):
                continue  # a key override does not take alone (an entry key): the cases check it


def _check_numbers(config: Config, key: str, numbers: list[Any]) -> None:
    if not numbers:
        return
    try:
        check_derived(key, config)
    except ConfigError as exc:
        raise ConfigError(f"{exc} (the sweep was not started: every case would fail)") from None
    try:
        spec = flown_spec(key_spec(key, config), config)
    except ConfigError:  # not a number to vary (checked case by case)
        return
    for value in numbers:
        try:
            v = float(value)
        except OverflowError:  # an integer past the double's range
            v = math.inf if value > 0 else -math.inf
        if not math.isfinite(v) or spec.outside(v):
            raise ConfigError(
                f"{spec.shown} = {v:g}: allowed range {spec.allowed()} (the sweep was not "
                "started: every case with this value would fail)"
            )
        if spec.integer and not float(v).is_integer():
            raise ConfigError(
                f"{spec.shown} = {v:g}: a whole number (the sweep was not started: every case "
                "with this value would fail)"
            )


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
        """The config of one case (its values set on ``base``; raises for a failed one)."""
        row = self.table.iloc[case]
        values = {k: _python(row[k]) for k in self.vary}
        if any("[" in k for k in values):  # an arm's key: the whole boomerang table is set
            return set_keys(self.base, values)
        return override(self.base, values)

    def plot(self, metric: str = "miss_distance_m", ax=None):
        """Line plot (one key) or heat map (two or more keys) of ``metric``; returns the axes."""
        from boomsim.studies.plots import plot_sweep

        return plot_sweep(self.table, self.keys, metric, ax=ax)

    def _repr_html_(self) -> str:
        """Jupyter's view: a compact summary table (escaped)."""
        from boomsim.studies._views import sweep_view

        return sweep_view(self)

    def report(self, path: str | Path, metric: str = "miss_distance_m") -> Path:
        """Write a self-contained HTML report of the sweep (``docs/reports.md``).

        The page also flies the base config once to show its path.

        Parameters
        ----------
        path : str or Path
            The ``.html`` file; its folder must exist. Written whole or not at all.
        metric : str
            The summary key drawn over the grid.
        """
        from boomsim.studies.reports import sweep_report

        return sweep_report(self, metric=metric).write(path)


def _python(value: Any) -> Any:
    return value.item() if isinstance(value, np.generic) else value


class _EntryCases(Sequence[dict[str, Any]]):
    """A grid whose cases set entry keys (``boomerang.arms[1].coning_deg``): case ``i`` is the
    ``override`` changes that set its values (:func:`~boomsim.studies._keys.changes_for`: the
    whole ``boomerang`` table with the named arms' key changed), built when its chunk is."""

    def __init__(self, config: Config, cases: Grid) -> None:
        self.config, self.cases = config, cases
        self.specs = {key: key_spec(key, config) for key in cases.keys}  # the arm count checked
        check_overlaps(self.specs)

    def __len__(self) -> int:
        return len(self.cases)

    def __getitem__(self, i):  # type: ignore[override]
        if isinstance(i, slice):
            return [self[j] for j in range(*i.indices(len(self)))]
        values = self.cases[i]
        plain = {k: v for k, v in values.items() if self.specs[k].entries is None}
        entries = {k: v for k, v in values.items() if k not in plain}
        return {**plain, **changes_for(self.config, entries, self.specs)}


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
    max_cases: int | None = None,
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
    max_cases : int, optional
        Refuse a grid of more cases (default ``DEFAULT_MAX_CASES``, 1,000,000), before
        anything runs or is allocated.

    Returns
    -------
    SweepResult

    Raises
    ------
    ValueError
        When the grid has more than ``max_cases`` cases (the message names the count).
    """
    if not isinstance(config, Config):
        raise TypeError(f"sweep expects a boomsim Config, got {type(config).__name__}")
    cases = grid(vary)
    check_case_count("sweep", len(cases), max_cases)
    keys = list(vary)
    entry_keys = [k for k in keys if "[" in k]
    table, computed, resumed, written = run_study(
        "sweep",
        config,
        _EntryCases(config, cases) if entry_keys else cases,
        keys,
        workers=workers,
        scheduler=scheduler,
        backend=backend,
        chunk_size=chunk_size,
        out=out,
        progress=progress,
        values_of=cases if entry_keys else None,  # the changes name the whole boomerang table
    )
    return SweepResult(
        table=table,
        base=config,
        vary={k: tuple(_python(x) for x in v) for k, v in vary.items()},
        computed=computed,
        resumed=resumed,
        out=written,
    )
