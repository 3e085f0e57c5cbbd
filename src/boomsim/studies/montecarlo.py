"""Monte Carlo studies: throws with dispersed inputs, catch-point ellipse, percentiles."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from boomsim._config_text import SEED_MAX
from boomsim.config import Config, ConfigError, override
from boomsim.flight import SUMMARY_KEYS
from boomsim.studies._engine import Progress
from boomsim.studies._study import (
    StudyTable,
    check_case_count,
    check_key,
    gave_up,
    run_study,
)
from boomsim.studies.distributions import Distribution, parse_distribution

__all__ = [
    "PERCENTILES",
    "CatchEllipse",
    "MonteCarloResult",
    "catch_ellipse",
    "montecarlo",
    "parse_disperse",
    "percentile_table",
]

#: Percentiles of the summary table [%].
PERCENTILES = (5.0, 25.0, 50.0, 75.0, 95.0)
#: Numeric columns summarised by :func:`percentile_table` (``returned`` as 0/1: its mean is the
#: fraction of throws that came back).
NUMERIC_KEYS = (
    *(k for k in SUMMARY_KEYS if k not in ("end_reason", "model")),
    "x_return_m",
    "y_return_m",
)


def parse_disperse(text: str) -> tuple[str, Distribution]:
    """Parse ``key=normal(20, 1)`` (see :func:`parse_distribution`)."""
    if "=" not in text:
        raise ConfigError(f"--disperse {text!r}: expected key=normal(mean, sd) or similar")
    key, spec = (part.strip() for part in text.split("=", 1))
    check_key(key)
    try:
        return key, parse_distribution(spec)
    except ValueError as exc:
        raise ConfigError(f"--disperse {key}: {exc}") from None


class Draws(Sequence[dict[str, float]]):
    """The drawn cases as columns; case ``i`` is the dict ``{key: value}`` built on demand."""

    def __init__(self, columns: Mapping[str, np.ndarray]) -> None:
        self.columns = dict(columns)
        self._n = len(next(iter(self.columns.values()))) if self.columns else 0

    def __len__(self) -> int:
        return self._n

    def __getitem__(self, i):  # type: ignore[override]
        if isinstance(i, slice):
            return [self[j] for j in range(*i.indices(self._n))]
        return {k: float(v[i]) for k, v in self.columns.items()}


def draw(disperse: Mapping[str, Distribution], n: int, seed: int) -> Draws:
    """The ``n`` cases: one ``numpy.random.default_rng(seed)``, keys drawn in the given order."""
    rng = np.random.default_rng(seed)
    return Draws({key: dist.sample(rng, n) for key, dist in disperse.items()})


@dataclass(frozen=True)
class CatchEllipse:
    """The dispersion ellipse of the catch points (x_return_m, y_return_m) of returned throws.

    Attributes
    ----------
    center_m : tuple of float
        Mean catch point (x, y) [m, throw frame].
    semi_axes_m : tuple of float
        Semi-major and semi-minor axes [m].
    angle_deg : float
        Direction of the major axis, counter-clockwise from x [deg].
    coverage : float
        Probability inside the ellipse for a Gaussian spread (0.95: the 95 % ellipse).
    n_points : int
        Catch points used.
    """

    center_m: tuple[float, float]
    semi_axes_m: tuple[float, float]
    angle_deg: float
    coverage: float
    n_points: int

    def to_dict(self) -> dict[str, Any]:
        return {
            "center_m": list(self.center_m),
            "semi_axes_m": list(self.semi_axes_m),
            "angle_deg": self.angle_deg,
            "coverage": self.coverage,
            "n_points": self.n_points,
        }


def catch_ellipse(table: pd.DataFrame, coverage: float = 0.95) -> CatchEllipse | None:
    """The ``coverage`` ellipse of the returned throws' catch points (None for < 3 points)."""
    ok = table["returned"].fillna(False).astype(bool) & table["error"].isna()
    xy = table.loc[ok, ["x_return_m", "y_return_m"]].to_numpy(dtype=float)
    xy = xy[np.all(np.isfinite(xy), axis=1)]
    if len(xy) < 3:
        return None
    center = xy.mean(axis=0)
    eigval, eigvec = np.linalg.eigh(np.cov(xy.T))
    scale = -2.0 * math.log(1.0 - coverage)  # chi-square quantile, 2 degrees of freedom
    major = eigvec[:, 1]
    return CatchEllipse(
        center_m=(float(center[0]), float(center[1])),
        semi_axes_m=(
            float(math.sqrt(max(eigval[1], 0) * scale)),
            float(math.sqrt(max(eigval[0], 0) * scale)),
        ),
        angle_deg=float(math.degrees(math.atan2(major[1], major[0])) % 180.0),
        coverage=coverage,
        n_points=len(xy),
    )


def percentile_table(
    table: pd.DataFrame, percentiles: Sequence[float] = PERCENTILES
) -> pd.DataFrame:
    """Count, mean, std and percentiles of each numeric summary key over the cases that ran.

    Failed cases are left out: an ``error`` set, or the solver gave up (``end_reason``
    ``max_steps`` or ``solver_failure``: such a flight ends where the integrator stopped, so its
    miss and range are not the boomerang's); an undefined value (None) is skipped.
    """
    ran = table[table["error"].isna() & ~gave_up(table)]
    rows = {}
    for key in NUMERIC_KEYS:
        values = ran[key].astype("float64").to_numpy()
        values = values[np.isfinite(values)]
        row = {"n": float(values.size)}
        if values.size:
            row["mean"] = float(values.mean())
            row["std"] = float(values.std(ddof=1)) if values.size > 1 else 0.0
            for q, v in zip(percentiles, np.percentile(values, percentiles), strict=True):
                row[f"p{q:g}"] = float(v)
        else:
            row.update({"mean": np.nan, "std": np.nan, **{f"p{q:g}": np.nan for q in percentiles}})
        rows[key] = row
    return pd.DataFrame.from_dict(rows, orient="index")


@dataclass(frozen=True)
class MonteCarloResult(StudyTable):
    """The outcome of :func:`montecarlo`.

    Attributes
    ----------
    table : DataFrame
        One row per throw: ``case``, one column per dispersed key (its dotted name, the key's
        unit), the summary keys, the catch point ``x_return_m``/``y_return_m`` [m] and ``error``.
    base : Config
        The config every throw overrides.
    disperse : dict of str to Distribution
    n, seed : int
    percentiles : DataFrame
        :func:`percentile_table` of ``table``.
    ellipse : CatchEllipse or None
        95 % dispersion ellipse of the catch points of the throws that returned.
    computed, resumed : int
    out : Path or None
    """

    table: pd.DataFrame
    base: Config
    disperse: dict[str, Distribution]
    n: int
    seed: int
    percentiles: pd.DataFrame
    ellipse: CatchEllipse | None
    computed: int = 0
    resumed: int = 0
    out: Path | None = None

    @property
    def n_returned(self) -> int:
        return int(self.table["returned"].fillna(False).astype(bool).sum())

    def config(self, case: int) -> Config:
        """The config of one throw (raises for a throw whose drawn values are invalid)."""
        row = self.table.iloc[case]
        return override(self.base, {k: float(row[k]) for k in self.disperse})

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready numbers: counts, seed, percentiles (NaN → None) and the ellipse."""

        def number(column: str, v: float) -> float | int | None:
            if not math.isfinite(v):
                return None
            return int(v) if column == "n" else v  # a count is a whole number (a studies trial)

        pct = {
            key: {c: number(c, v) for c, v in row.items()}
            for key, row in self.percentiles.to_dict(orient="index").items()
        }
        return {
            "n": self.n,
            "seed": self.seed,
            "disperse": {k: d.text() for k, d in self.disperse.items()},
            "n_errors": self.n_errors,
            "n_gave_up": self.n_gave_up,
            "n_failed": self.n_failed,
            "n_returned": self.n_returned,
            "percentiles": pct,
            "ellipse": None if self.ellipse is None else self.ellipse.to_dict(),
            "out": None if self.out is None else str(self.out),
        }

    def plot(self, ax=None):
        """Catch-point scatter with the dispersion ellipse; returns the axes."""
        from boomsim.studies.plots import plot_catch

        return plot_catch(self.table, self.ellipse, ax=ax)

    def _repr_html_(self) -> str:
        """Jupyter's view: a compact summary table (escaped)."""
        from boomsim.studies._views import montecarlo_view

        return montecarlo_view(self)

    def report(self, path: str | Path) -> Path:
        """Write a self-contained HTML report of the study (``docs/reports.md``).

        The page also flies the nominal throw once to show its path.

        Parameters
        ----------
        path : str or Path
            The ``.html`` file; its folder must exist. Written whole or not at all.
        """
        from boomsim.studies.reports import montecarlo_report

        return montecarlo_report(self).write(path)


#: Draws :func:`check_dispersions` takes of each distribution to size its share outside a
#: key's range (seeded: the same answer every time).
_RANGE_DRAWS = 100_000


def check_dispersions(config: Config, dispersions: Mapping[str, Distribution]) -> list[str]:
    """Check, before a Monte Carlo starts, that each dispersed key is a real number of ``config``
    and that its draws fall inside the key's range; a ConfigError names the key otherwise.

    A key that is text, a switch or a list (``throw.handedness``), or an integer
    (``solver.max_steps``, whose draws would not be whole), is refused: every throw would fail.
    So is a distribution none of whose draws lies inside the key's range. One that reaches
    outside it in part gives a warning: its share of the draws (of :data:`_RANGE_DRAWS`, seeded),
    the throws that will fail. ``boomsim montecarlo`` calls it; :func:`montecarlo` itself flies
    such throws as error rows.

    Returns
    -------
    list of str
        The warnings.
    """
    from boomsim.studies._keys import flown_spec, key_spec

    warnings_out = []
    for key, dist in dispersions.items():
        spec = flown_spec(key_spec(key, config), config)  # a number, or a ConfigError naming it
        if spec.integer:
            raise ConfigError(
                f"{spec.shown}: a whole number, which a distribution's draws are not; disperse "
                "a real-valued key"
            )
        draws = dist.sample(np.random.default_rng(0), _RANGE_DRAWS)
        out = float(np.mean(spec.outside(draws)))
        if out == 1.0:
            raise ConfigError(
                f"{spec.shown} ~ {dist.text()}: no draw lies inside the key's allowed range "
                f"{spec.allowed()} (the Monte Carlo was not started: every throw would fail)"
            )
        if out > 0.0:
            share = f"{100 * out:.2g} %" if out >= 1e-3 else "under 0.1 %"
            warnings_out.append(
                f"{spec.shown} ~ {dist.text()}: {share} of its draws lie outside the key's allowed "
                f"range {spec.allowed()}; those throws will fail"
            )
    return warnings_out


def montecarlo(
    config: Config,
    disperse: Mapping[str, Distribution | str],
    n: int = 1000,
    seed: int = 0,
    *,
    workers: int | None = None,
    scheduler: Any = None,
    backend: str | None = None,
    chunk_size: int | None = None,
    out: str | Path | None = None,
    progress: Progress | None = None,
    max_cases: int | None = None,
) -> MonteCarloResult:
    """Fly ``n`` throws whose ``disperse`` keys are drawn at random (seeded).

    Parameters
    ----------
    config : Config
        The nominal throw; every other key keeps its value (solver settings included).
    disperse : mapping of str to Distribution or str
        ``{"throw.speed_mps": Normal(20, 1), "throw.spin_hz": "uniform(9, 11)"}`` in each key's
        unit. A draw outside a key's allowed range is a failed throw (its ``error`` says why).
    n : int
        Throws.
    seed : int
        Seed of ``numpy.random.default_rng``: the same seed and the same ``disperse`` (same order)
        give the same table.
    workers, scheduler, backend, chunk_size, out, progress, max_cases
        As for :func:`boomsim.studies.sweep`.

    Returns
    -------
    MonteCarloResult
    """
    if not isinstance(config, Config):
        raise TypeError(f"montecarlo expects a boomsim Config, got {type(config).__name__}")
    for name, value in (("n", n), ("seed", seed)):
        if isinstance(value, bool) or not isinstance(value, int | np.integer):
            raise TypeError(f"{name} must be a whole number, got {value!r}")
    if n < 1:
        raise ValueError(f"n = {n}: at least 1 throw (allowed range [1, max_cases])")
    if not 0 <= seed <= SEED_MAX:
        raise ValueError(f"seed = {seed}: allowed range [0, {SEED_MAX}]")
    check_case_count("montecarlo", int(n), max_cases)
    dists: dict[str, Distribution] = {}
    for key, dist in disperse.items():
        check_key(key)
        dists[key] = parse_distribution(dist) if isinstance(dist, str) else dist
        if not isinstance(dists[key], Distribution):
            raise TypeError(f"{key}: expected a Distribution or its text, got {dist!r}")
    if not dists:
        raise ValueError("montecarlo: nothing to disperse")
    cases = draw(dists, int(n), int(seed))
    table, computed, resumed, written = run_study(
        "montecarlo",
        config,
        cases,
        list(dists),
        fingerprint_extra={
            "_seed": int(seed),
            "_disperse": {k: d.text() for k, d in dists.items()},
        },
        workers=workers,
        scheduler=scheduler,
        backend=backend,
        chunk_size=chunk_size,
        out=out,
        progress=progress,
    )
    return MonteCarloResult(
        table=table,
        base=config,
        disperse=dists,
        n=int(n),
        seed=int(seed),
        percentiles=percentile_table(table),
        ellipse=catch_ellipse(table),
        computed=computed,
        resumed=resumed,
        out=written,
    )
