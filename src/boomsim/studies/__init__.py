"""Design studies at scale: parameter sweeps, Monte Carlo dispersion, throw tuning and
fitting a measured track.

Every study varies a whole config with :func:`boomsim.override` and runs its cases in chunks on
one of three backends (``"serial"``, ``"parallel"``, ``"dask"``) that give identical tables; see
``docs/studies.md``.
"""

from boomsim.studies._engine import result_columns
from boomsim.studies.distributions import (
    Distribution,
    Normal,
    Triangular,
    Uniform,
    parse_distribution,
)
from boomsim.studies.fit import FitResult, fit
from boomsim.studies.montecarlo import (
    CatchEllipse,
    MonteCarloResult,
    catch_ellipse,
    montecarlo,
    parse_disperse,
    percentile_table,
)
from boomsim.studies.optimize import OptimizeResult, optimize, set_keys
from boomsim.studies.sweep import SweepResult, grid, parse_vary, sweep
from boomsim.studies.track import Track, TrackError, load_track
from boomsim.studies.tune import DEFAULT_FREE, TABLE1_BOUNDS, TuneResult, tune

__all__ = [
    "DEFAULT_FREE",
    "TABLE1_BOUNDS",
    "CatchEllipse",
    "Distribution",
    "FitResult",
    "MonteCarloResult",
    "Normal",
    "OptimizeResult",
    "SweepResult",
    "Track",
    "TrackError",
    "Triangular",
    "TuneResult",
    "Uniform",
    "catch_ellipse",
    "fit",
    "grid",
    "load_track",
    "montecarlo",
    "optimize",
    "parse_disperse",
    "parse_distribution",
    "parse_vary",
    "percentile_table",
    "result_columns",
    "set_keys",
    "sweep",
    "tune",
]
