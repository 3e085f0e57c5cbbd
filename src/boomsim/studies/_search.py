"""The evaluation side of :func:`boomsim.studies.optimize.optimize`: a generation of designs
flown as one batch of the study engine, scored, and stored for resume.

:class:`Evaluator` is the ``workers=`` map handed to ``scipy.optimize.differential_evolution``:
it gets a whole generation at once, answers the designs already evaluated from its cache (the
store of an earlier run, with ``resume``), builds each new design's cases (its nominal throw, and
a thrower's dispersed throws of it for a catch rate), flies them all through
:func:`boomsim.studies._engine.execute` on the chosen backend, and scores each design
(:func:`boomsim.studies._objectives.score`).
"""

from __future__ import annotations

import json
import math
import os
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from boomsim.config import Config, ConfigError, override
from boomsim.studies._engine import SUMMARY_KEYS, execute
from boomsim.studies._keys import KeySpec, changes_for
from boomsim.studies._lock import StoreLock
from boomsim.studies._objectives import PENALTY, Constraint, score
from boomsim.studies.assess import CATCH_RADIUS_M, DISPERSION

#: The columns of a flight's study row that a design's record keeps.
ROW_KEYS = (*SUMMARY_KEYS, "x_return_m", "y_return_m", "error", "warnings")


def py(value: Any) -> Any:
    """A table cell as a plain Python value (NA and NaN → None)."""
    if value is None or value is pd.NA:
        return None
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


class Store:
    """The evaluated designs of one optimisation in ``out`` (module docstring)."""

    def __init__(
        self,
        out: Path,
        print_: str,
        definition: dict[str, Any],
        settings: dict[str, Any] | None = None,
    ) -> None:
        self.out, self.fingerprint, self.definition = Path(out), print_, definition
        #: How the search ran (its ``popsize``): written beside the definition, not part of the
        #: fingerprint, so that a resumed run can search the same way (:meth:`stored`).
        self.settings = dict(settings or {})
        self.points = self.out / "points"
        self.lock = StoreLock(self.out, self.out)

    def _meta(self) -> dict[str, Any] | None:
        """``study.json`` of the run stored in ``out``, or None when there is none."""
        meta = self.out / "study.json"
        if not meta.exists():
            return None
        from boomsim._io import read_bounded_text

        old = json.loads(read_bounded_text(meta, limit=1_000_000, what="study metadata"))
        return old if isinstance(old, dict) else {}

    def stored(self, key: str) -> Any:
        """A setting of the run stored in ``out`` (None when there is none, or it has none: a
        store written before the settings were kept)."""
        settings = (self._meta() or {}).get("settings")
        return settings.get(key) if isinstance(settings, dict) else None

    def check(self, resume: bool) -> bool:
        """Whether an earlier run of this optimisation is stored (refused without ``resume``,
        or when it is another optimisation)."""
        old = self._meta()
        if old is None:
            return False
        if not resume:
            raise ConfigError(
                f"--out {self.out}: holds an earlier optimisation; pass --resume to re-use "
                "its evaluated designs, or choose another --out"
            )
        if old.get("fingerprint") != self.fingerprint:
            raise ConfigError(
                f"--out {self.out}: holds a different optimisation (other config, keys, "
                "objective, constraints or throws); remove it or choose another --out"
            )
        return True

    def open(self, resume: bool) -> pd.DataFrame | None:
        """The designs stored by an earlier run (None when new); ``study.json`` (re)written
        with this run's settings, so that the next resume searches as this one did. The store's
        lock is held until :meth:`close` (a second run on ``out`` is refused)."""
        return self.lock.holding(lambda: self._open(resume))

    def close(self) -> None:
        """Release the store's lock."""
        self.lock.release()

    def _open(self, resume: bool) -> pd.DataFrame | None:
        resumed = self.check(resume)
        self.points.mkdir(parents=True, exist_ok=True)
        record = {"fingerprint": self.fingerprint, **self.definition, "settings": self.settings}
        text = json.dumps(record, indent=2)
        atomic(self.out / "study.json", lambda tmp: tmp.write_text(text))
        if not resumed:
            return None
        parts = sorted(self.points.glob("part-*.parquet"))
        return pd.concat([pd.read_parquet(p) for p in parts]) if parts else None

    def write(self, frame: pd.DataFrame, batch: int) -> None:
        path = self.points / f"part-{batch:06d}-{os.getpid()}.parquet"
        atomic(path, lambda tmp: frame.to_parquet(tmp, index=False))


def atomic(path: Path, write: Callable[[Path], Any]) -> None:
    tmp = path.with_name(path.name + ".tmp")
    write(tmp)
    os.replace(tmp, path)


@dataclass
class Runner:
    """Flies lists of cases through the study engine on one backend (a Dask client kept)."""

    base: Config
    backend: str
    chunk_size: int
    client: Any = None
    flights: int = 0

    def fly(self, cases: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
        rows: list[dict[str, Any] | None] = [None] * len(cases)

        def on_chunk(frame: pd.DataFrame) -> None:
            for record in frame.to_dict("records"):
                rows[int(record["case"])] = {k: py(record[k]) for k in ROW_KEYS}

        execute(
            self.base,
            [(i, dict(c)) for i, c in enumerate(cases)],
            [],
            backend=self.backend,
            chunk_size=self.chunk_size,
            scheduler=self.client,
            on_chunk=on_chunk,
        )
        self.flights += len(cases)
        return rows  # type: ignore[return-value]


@dataclass
class Evaluator:
    """The ``workers=`` map of ``differential_evolution``: scores a generation as one batch."""

    base: Config
    specs: dict[str, KeySpec]
    objective: Any
    constraints: list[Constraint]
    throws: np.ndarray  # standard-normal draws (n, keys) of the dispersion, or (0, 0)
    throw_keys: tuple[str, ...]
    runner: Runner
    store: Store | None
    cache: dict[tuple[float, ...], dict[str, Any]]
    progress: Callable[[int, int], None] | None
    budget: int
    records: list[dict[str, Any]] = field(default_factory=list)
    computed: int = 0
    stored: frozenset = frozenset()  # the designs read back from the store
    reused: set = field(default_factory=set)
    generation: int = 0
    seen: list[str] = field(default_factory=list)
    catch_radius_m: float = CATCH_RADIUS_M  #: how near the thrower counts as caught [m]

    @property
    def resumed(self) -> int:
        """Distinct designs answered from the store of an earlier run."""
        return len(self.reused)

    def __call__(self, func: Any, xs: Any) -> list[float]:
        return self.evaluate([np.asarray(x, dtype=float) for x in xs])

    def one(self, x: np.ndarray) -> float:
        """The score of one design (``differential_evolution``'s ``func``)."""
        return self.evaluate([np.asarray(x, dtype=float)])[0]

    def values(self, x: np.ndarray) -> dict[str, float]:
        return {k: float(v) for k, v in zip(self.specs, x, strict=True)}

    def evaluate(self, xs: list[np.ndarray]) -> list[float]:
        keys = [tuple(float(v) for v in x) for x in xs]
        new = [k for k in dict.fromkeys(keys) if k not in self.cache]
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            fresh = self._fly(new) if new else []
        for w in caught:
            if str(w.message) not in self.seen:
                self.seen.append(str(w.message))
        for k, record in zip(new, fresh, strict=True):
            self.cache[k] = record
        if self.store is not None and fresh:
            self.store.write(pd.DataFrame(fresh), self.generation)
        scores = []
        for k in keys:
            record = dict(self.cache[k])
            record["eval"], record["generation"] = len(self.records), self.generation
            self.records.append(record)
            scores.append(float(record["score"]))
        self.computed += len(new)
        self.reused.update(k for k in keys if k in self.stored)
        self.generation += 1
        if self.progress is not None:
            self.progress(len(self.records), self.budget)
        return scores

    def _fly(self, points: list[tuple[float, ...]]) -> list[dict[str, Any]]:
        """Build each design's cases, fly them all as one batch, reduce them to records."""
        cases: list[dict[str, Any]] = []
        spans: list[tuple[int, int] | str] = []
        masses: list[float | None] = []
        for point in points:
            values = self.values(np.array(point))
            try:
                change = changes_for(self.base, values, self.specs)
                config = override(self.base, change)
            except Exception as exc:  # a design the schema refuses is a failed design
                spans.append(str(exc).splitlines()[0] or "the design failed")
                masses.append(None)
                continue
            masses.append(float(config.boomerang.total_mass_kg))
            first = len(cases)
            cases.append(change)
            for z in self.throws:
                cases.append({**change, **self._dispersed(config, z)})
            spans.append((first, len(cases)))
        rows = self.runner.fly(cases) if cases else []
        return [
            self._record(point, span, mass, rows)
            for point, span, mass in zip(points, spans, masses, strict=True)
        ]

    def _dispersed(self, config: Config, z: np.ndarray) -> dict[str, float]:
        data = config.to_dict()["throw"]
        out = {}
        for key, dz in zip(self.throw_keys, z, strict=True):
            mean = float(data[key.split(".")[1]])
            kind, sd = DISPERSION[key]
            out[key] = mean + dz * (sd * abs(mean) if kind == "relative" else sd)
        return out

    def _record(self, point, span, mass, rows) -> dict[str, Any]:
        record: dict[str, Any] = dict(self.values(np.array(point)))
        if isinstance(span, str):
            metrics: dict[str, Any] = dict.fromkeys(ROW_KEYS)
            metrics["error"], metrics["warnings"] = span, ""
        else:
            first, end = span
            metrics = dict(rows[first])
        radius = self.catch_radius_m
        metrics["mass_kg"] = mass
        metrics["catch_radius_m"] = radius  # for the constraints (not a column of the table)
        metrics["caught"] = bool(
            metrics.get("returned") and (metrics.get("miss_distance_m") or math.inf) <= radius
        )
        metrics["catch_rate"] = None
        if len(self.throws) and not isinstance(span, str):
            hits = [
                bool(r["returned"]) and (r["miss_distance_m"] or math.inf) <= radius
                for r in rows[first + 1 : end]
            ]
            metrics["catch_rate"] = float(np.mean(hits))
        s, violation, value = score(self.objective, self.constraints, metrics)
        record.update(objective=value, score=s, violation=violation, feasible=bool(s < PENALTY))
        record.update(metrics)
        return record
