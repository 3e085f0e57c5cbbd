"""The result of a fit: values, error bars, residuals, the fitted config and flight."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from boomsim.config import Config, dump_toml
from boomsim.flight import Flight
from boomsim.studies import _fit_model as fm
from boomsim.studies.track import Track

__all__ = ["FitResult"]


@dataclass(frozen=True)
class FitResult:
    """The outcome of :func:`fit`.

    Attributes
    ----------
    fitted : dict of str to float
        Each free key (config keys, then frame keys) → fitted value [its unit].
    stderr : dict of str to float
        One standard error of each [its unit]; ``inf`` where the track does not determine it.
    correlation : ndarray (k, k)
        Correlation matrix of the free keys, in the order of ``fitted``.
    rms_m : float
        RMS distance between measured and fitted positions over the compared coordinates [m].
    n_points : int
        Samples of the track.
    dof : int
        Degrees of freedom: residuals (samples × coordinates) minus free keys.
    converged : bool
        The least-squares search met its tolerances (not its flight budget).
    success : bool
        The verdict: converged, and the residuals consistent with the measurement noise
        (χ²/dof at most :func:`~boomsim.studies._fit_errors.noise_bound`; docs/fitting.md).
    message : str
        What was found, in a sentence.
    warnings : tuple of str
        Identifiability, bounds, extrapolation and model warnings.
    config : Config
        The fitted config, ready for ``boomsim fly`` (see :meth:`to_toml`).
    frame : dict of str to float
        All four frame values (fitted or fixed): ``frame.x0_m``, ``frame.y0_m`` [m],
        ``frame.heading_deg`` [deg], ``frame.t0_s`` [s].
    flight : Flight
        The fitted flight (throw frame).
    track : Track
        The measured track.
    predicted_m : ndarray (n, d)
        The fitted positions at the measured times, in the track's frame [m].
    compared : int
        Coordinates compared per sample: 2 (x, y) or 3 (x, y, z).
    start : dict of str to float
        The values the search started from.
    nfev : int
        Flights flown.
    reduced_chi2 : float or None
        χ²/dof when the track gives uncertainties (≈ 1 when model and σ are right).
    loss : str
        The loss of the least squares.
    noise_ratio : float
        RMS of the residuals over the noise they are judged against, ``√(χ²/dof)``: the stated
        σ, or ``NOMINAL_SIGMA_M`` when the track states none.
    """

    fitted: dict[str, float]
    stderr: dict[str, float]
    correlation: np.ndarray
    rms_m: float
    n_points: int
    dof: int
    converged: bool
    message: str
    warnings: tuple[str, ...]
    config: Config
    frame: dict[str, float]
    flight: Flight
    track: Track
    predicted_m: np.ndarray
    compared: int
    start: dict[str, float] = field(default_factory=dict)
    nfev: int = 0
    reduced_chi2: float | None = None
    loss: str = "linear"
    success: bool = False
    noise_ratio: float = math.nan

    @property
    def residuals_m(self) -> np.ndarray:
        """Fitted minus measured positions (n, compared) [m]."""
        return self.predicted_m - self.track.positions_m[:, : self.compared]

    @property
    def path_m(self) -> np.ndarray:
        """The whole fitted flight (n, 3) in the track's frame [m]."""
        s = self.flight.series
        return fm.to_track_frame(np.column_stack([s["x_m"], s["y_m"], s["z_m"]]), self.frame)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: ``fitted``, ``stderr`` (null where undetermined), ``rms_m``, ``n_points``,
        ``converged``, ``success`` (the verdict), ``message``, ``correlation``, ``dof``,
        ``warnings`` and more."""
        keys = list(self.fitted)
        corr = {
            a: {b: _clean(self.correlation[i, j]) for j, b in enumerate(keys)}
            for i, a in enumerate(keys)
        }
        return {
            "fitted": {k: _clean(v) for k, v in self.fitted.items()},
            "stderr": {k: _clean(v) for k, v in self.stderr.items()},
            "rms_m": _clean(self.rms_m),
            "n_points": self.n_points,
            "converged": self.converged,
            "success": self.success,
            "noise_ratio": _clean(self.noise_ratio),
            "message": self.message,
            "dof": self.dof,
            "correlation": corr,
            "warnings": list(self.warnings),
            "frame": {k: _clean(v) for k, v in self.frame.items()},
            "model": self.config.model.name,
            "compared": ["x_m", "y_m", "z_m"][: self.compared],
            "reduced_chi2": None if self.reduced_chi2 is None else _clean(self.reduced_chi2),
            "loss": self.loss,
            "nfev": self.nfev,
            "start": {k: _clean(v) for k, v in self.start.items()},
        }

    def to_toml(self) -> str:
        """The fitted config as TOML, ready for ``boomsim fly``."""
        return dump_toml(self.config)

    def to_pandas(self):
        """Measured and fitted positions and residuals at each sample (track frame) [m]."""
        table = self.track.to_dataframe()
        for i, name in enumerate(("x", "y", "z")[: self.compared]):
            table[f"{name}_fit_m"] = self.predicted_m[:, i]
            table[f"{name}_residual_m"] = self.residuals_m[:, i]
        return table

    def plot(self, out_dir: str | Path) -> list[Path]:
        """Top view, side view and residuals as PNG files in ``out_dir`` (delegates)."""
        from boomsim.plotting.fit import save_fit_plots

        return save_fit_plots(self, out_dir)

    def _repr_html_(self) -> str:
        """Jupyter's view: a compact summary table (escaped)."""
        from boomsim.studies._views import fit_view

        return fit_view(self)

    def report(self, path: str | Path) -> Path:
        """Write a self-contained HTML report of the fit (see ``docs/reports.md``).

        Parameters
        ----------
        path : str or Path
            The ``.html`` file; its folder must exist. Written whole or not at all.
        """
        from boomsim.studies.reports import fit_report

        return fit_report(self).write(path)


def _clean(value: float) -> float | None:
    value = float(value)
    return value if math.isfinite(value) else None
