"""Fitting the model to a measured flight: launch conditions and section numbers, with error bars.

:func:`fit` is a weighted least-squares fit (``scipy.optimize.least_squares``, trust-region
reflective within the config schema's bounds, an optional robust loss) of the positions that
``simulate(override(config, free values))`` predicts at the measured times, in the track's own
frame (origin offset and heading estimated unless fixed; ``docs/fitting.md``). It starts from the
config's values, and from the best points of a coarse grid when that start ends poorly. The error
bars come from the Jacobian at the solution (Gauss–Newton covariance), the identifiability
warnings from its singular values.
"""

from __future__ import annotations

import itertools
import math
import warnings
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from boomsim._config_text import first_repeated, short_repr, split_list
from boomsim.config import Config, ConfigError, default_config, override
from boomsim.flight import Flight
from boomsim.studies import _fit_model as fm
from boomsim.studies._fit_errors import (
    NOMINAL_SIGMA_M,
    covariance,
    identifiability_warnings,
    noise_bound,
)
from boomsim.studies._fit_local import local_search
from boomsim.studies._fit_result import FitResult
from boomsim.studies.track import MAX_DURATION_S, MAX_SPAN_M, MIN_SIGMA_M, Track, as_track

__all__ = ["DEFAULT_FREE", "FRAME_KEYS", "PLAUSIBLE", "FitResult", "fit", "synthetic_track"]

FRAME_KEYS = fm.FRAME_KEYS
DEFAULT_FREE = ("throw.speed_mps", "throw.spin_hz", "throw.launch_angle_deg")
#: Ranges a real throw and section fall in [unit of each key]: the coarse grid's box, and the
#: yardstick of "barely constrained" (the paper's Table 1 for the throw).
PLAUSIBLE: dict[str, tuple[float, float]] = {
    "throw.speed_mps": (10.0, 35.0),
    "throw.spin_hz": (5.0, 25.0),
    "throw.launch_angle_deg": (45.0, 89.0),
    "throw.elevation_deg": (-10.0, 30.0),
    "throw.disc_aoa_deg": (-15.0, 15.0),
    "throw.release_height_m": (0.5, 3.0),
    "section.cl0_plus": (0.0, 1.0),
    "section.k0": (-2.0, 1.0),
    "section.k_alpha": (-2.0, 1.0),
    "section.cd0": (0.0, 0.1),
}
#: Coarse grid by model: a full 3-level grid up to this many points, else this many Sobol points.
GRID_POINTS = {"paper": (81, 64), "bet": (27, 16)}
#: A fit from the config's values that ends with a larger RMS residual [m] tries the grid too.
POOR_RMS_M = 0.5


def _free_keys(config: Config, free: str | Sequence[str]) -> list[str]:
    if isinstance(free, str):
        free = split_list(free)
    free = list(free)
    twice = first_repeated(free)
    if twice is not None:  # the web API refused it, the CLI merged it (a thrower's trial)
        raise ConfigError(f"fit: {short_repr(twice)} is given twice in the free keys; give it once")
    if not free:
        raise ConfigError("fit: no free keys (give e.g. free=['throw.speed_mps'])")
    return [fm.check_free_key(config, k) for k in free]


#: The range of each fixed frame value [unit of the key]: the tracker's origin within a track's
#: largest span of the throw, a heading within a turn either way, a time offset within a track's
#: longest duration (``boomsim.studies.track``).
FRAME_RANGES: dict[str, tuple[float, float]] = {
    "frame.x0_m": (-MAX_SPAN_M, MAX_SPAN_M),
    "frame.y0_m": (-MAX_SPAN_M, MAX_SPAN_M),
    "frame.heading_deg": (-360.0, 360.0),
    "frame.t0_s": (-MAX_DURATION_S, MAX_DURATION_S),
}


def _frame_values(frame: str | Mapping[str, float] | None) -> dict[str, float]:
    """Fixed frame values: ``None`` fixes nothing, ``"throw"`` fixes the throw frame."""
    if frame is None:
        return {}
    if frame == "throw":
        return dict.fromkeys(fm.FRAME_ESTIMATED, 0.0)
    if not isinstance(frame, Mapping):
        raise ConfigError(f"frame = {frame!r}: give None, 'throw' or a mapping of frame keys")
    out = {}
    for key, value in frame.items():
        full = key if key.startswith("frame.") else f"frame.{key}"
        if full not in FRAME_KEYS:
            raise ConfigError(f"frame: unknown key {key!r} (allowed: {', '.join(FRAME_KEYS)})")
        value = float(value)
        low, high = FRAME_RANGES[full]
        if not (low <= value <= high):
            raise ConfigError(f"{full} = {value:g}: allowed range [{low:g}, {high:g}]")
        out[full] = value
    return out


def _problem(track: Track, config: Config, keys: list[str], frame, sigma_m) -> fm.Problem:
    fixed = _frame_values(frame)
    config_keys = [k for k in keys if k not in FRAME_KEYS]
    frame_free = [
        k for k in FRAME_KEYS if k in keys or (k in fm.FRAME_ESTIMATED and k not in fixed)
    ]
    frame_all = {k: fixed.get(k, 0.0) for k in FRAME_KEYS}
    dims = 3 if (track.has_z and config.model.name == "bet") else 2
    if sigma_m is not None:
        sigma_m = float(sigma_m)
        if not (math.isfinite(sigma_m) and MIN_SIGMA_M <= sigma_m <= MAX_SPAN_M):
            # the track's sigma columns' range: one bound whichever way the σ is given
            raise ConfigError(
                f"sigma_m = {sigma_m:g}: allowed range [{MIN_SIGMA_M:g}, {MAX_SPAN_M:g}] m"
            )
        sigma = np.full((track.n_points, dims), sigma_m)
    elif track.sigma_m is not None:
        sigma = track.sigma_m[:, :dims].copy()
    else:
        sigma = np.ones((track.n_points, dims))
    k = len(config_keys) + len(frame_free)
    if track.n_points * dims <= k:
        raise ConfigError(
            f"fit: {track.n_points} samples × {dims} coordinates cannot determine {k} free "
            f"values ({', '.join(config_keys + frame_free)})"
        )
    lo = np.array([fm.schema_bounds(config, key)[0] for key in config_keys])
    hi = np.array([fm.schema_bounds(config, key)[1] for key in config_keys])
    import numba

    threads = numba.get_num_threads() if config.model.name == "bet" else 1
    return fm.Problem(
        user_config=config,
        config=fm.fit_config(config, float(track.t_s[-1] - min(track.t_s[0], 0.0))),
        keys=tuple(config_keys),
        frame_keys=tuple(frame_free),
        frame_fixed=frame_all,
        track=track,
        dims=dims,
        sigma=sigma,
        bounds_q=(lo, hi),
        threads=threads,
    )


def _bounds(problem: fm.Problem, bounds: Mapping[str, tuple[float, float]] | None) -> None:
    """Narrow the schema's bounds by the user's (each inside the schema's range)."""
    lo, hi = (b.copy() for b in problem.bounds_q)
    for key, pair in (bounds or {}).items():
        if key not in problem.keys:
            raise ConfigError(f"bounds: {key} is not a free config key ({', '.join(problem.keys)})")
        a, b = (float(v) for v in pair)
        j = problem.keys.index(key)
        if not (math.isfinite(a) and math.isfinite(b) and lo[j] <= a < b <= hi[j]):
            raise ConfigError(
                f"bounds of {key} = ({a:g}, {b:g}): need low < high inside the allowed range "
                f"[{lo[j]:g}, {hi[j]:g}]"
            )
        lo[j], hi[j] = a, b
    problem.bounds_q = (lo, hi)


def _full_bounds(problem: fm.Problem) -> tuple[np.ndarray, np.ndarray]:
    lo_q, hi_q = problem.bounds_q
    n_frame = len(problem.frame_keys)
    return (
        np.concatenate([lo_q, np.full(n_frame, -np.inf)]),
        np.concatenate([hi_q, np.full(n_frame, np.inf)]),
    )


def _start(problem: fm.Problem, q: np.ndarray) -> np.ndarray:
    """Parameter vector at config values ``q``, with the frame aligned in closed form."""
    frame = fm.align_frame(problem, problem.path(q), dict(problem.frame_fixed))
    return np.concatenate([q, [frame[k] for k in problem.frame_keys]])


def grid_starts(problem: fm.Problem, q0: np.ndarray, n_best: int = 2) -> list[np.ndarray]:
    """The ``n_best`` points of a coarse grid over the plausible box with the lowest cost.

    3 levels per key while that is at most :data:`GRID_POINTS` points, else that many scrambled
    Sobol points (seeded).
    Each point gets its best frame in closed form before it is scored.
    """
    lo_q, hi_q = problem.bounds_q
    box_lo, box_hi = [], []
    for j, key in enumerate(problem.keys):
        step = 10.0 * fm.typical(key, q0[j])
        a, b = PLAUSIBLE.get(key, (q0[j] - step, q0[j] + step))
        box_lo.append(max(a, lo_q[j]))
        box_hi.append(min(b, hi_q[j]))
    box_lo_a, box_hi_a = np.array(box_lo), np.array(box_hi)
    nq = len(problem.keys)
    full, sobol = GRID_POINTS[problem.config.model.name]
    if 3**nq <= full:
        units = np.array(list(itertools.product((1 / 6, 1 / 2, 5 / 6), repeat=nq)))
    else:
        from scipy.stats import qmc

        units = qmc.Sobol(nq, scramble=True, seed=0).random(sobol)
    qs = box_lo_a + units * (box_hi_a - box_lo_a)
    costs = []
    for q, path in zip(qs, problem.paths(list(qs)), strict=True):
        if isinstance(path, str):
            costs.append(math.inf)
            continue
        frame = fm.align_frame(problem, path, dict(problem.frame_fixed))
        p = np.concatenate([q, [frame[k] for k in problem.frame_keys]])
        problem._cache = (tuple(float(v) for v in q), path)
        costs.append(float(np.sum(problem.residuals(p) ** 2)))
    order = np.argsort(costs, kind="stable")
    return [qs[i] for i in order[:n_best] if math.isfinite(costs[i])]


def fit(
    track: Track | str | Path | Any,
    config: Config | None = None,
    free: str | Sequence[str] = DEFAULT_FREE,
    *,
    model: str | None = None,
    frame: str | Mapping[str, float] | None = None,
    sigma_m: float | None = None,
    loss: fm.Loss = "linear",
    f_scale_m: float | None = None,
    start: str = "auto",
    bounds: Mapping[str, tuple[float, float]] | None = None,
    max_iterations: int = 60,
) -> FitResult:
    """Fit the free keys of ``config`` (and the track's frame) to a measured track.

    Parameters
    ----------
    track : Track, path, DataFrame or dict
        The measured flight (:mod:`boomsim.studies.track`): ``t_s`` [s], ``x_m, y_m[, z_m]`` [m],
        optional ``sigma_m`` or ``sigma_x_m, …`` [m].
    config : Config, optional
        The boomerang, the air and the start of the search (default ``default_config()``).
    free : str or sequence of str
        Dotted keys to fit (a comma-separated string is split): any real-valued config key, and
        ``frame.t0_s`` (the release time on the track's clock [s], else fixed at 0).
    model : {"paper", "bet"}, optional
        Shorthand for ``model.name``.
    frame : None, "throw" or mapping
        Frame values to hold fixed (``{"heading_deg": 30.0}``; ``"throw"``: the track is in
        boomsim's throw frame). The origin offset ``frame.x0_m, frame.y0_m`` [m] and heading
        ``frame.heading_deg`` [deg] not given are estimated.
    sigma_m : float, optional
        One-sigma uncertainty of every coordinate [m]; replaces the track's sigma columns.
    loss : {"linear", "soft_l1", "huber", "cauchy", "arctan"}
        ``least_squares`` loss; a robust one limits outliers' pull beyond ``f_scale_m``.
    f_scale_m : float, optional
        Residual where a robust loss turns over [m] (default 3 σ, or 0.1 m without σ).
    start : {"auto", "config", "grid"}
        Start from the config's values (``"config"``), from the best points of a coarse grid
        (``"grid"``), or from the config and then the grid if that ends above 0.5 m RMS.
    bounds : mapping of str to (low, high), optional
        Narrower bounds of free config keys [their unit] (default the config schema's range).
    max_iterations : int
        Budget of least-squares iterations per start.

    Returns
    -------
    FitResult
    """
    track = as_track(track)
    if config is None:
        config = default_config()
    if not isinstance(config, Config):
        raise TypeError(f"fit expects a boomsim Config, got {type(config).__name__}")
    if model is not None:
        config = override(config, {"model.name": model})
    if start not in ("auto", "config", "grid"):
        raise ConfigError(f"start = {start!r}: allowed 'auto', 'config' or 'grid'")
    fm.robust_weights(np.zeros(1), loss)  # validates the loss name
    keys = _free_keys(config, free)
    problem = _problem(track, config, keys, frame, sigma_m)
    _bounds(problem, bounds)
    absolute = sigma_m is not None or track.sigma_m is not None
    if f_scale_m is None:
        f_scale = 3.0 if absolute else 0.1
    else:
        if not (math.isfinite(f_scale_m) and f_scale_m > 0):
            raise ConfigError(f"f_scale_m = {f_scale_m}: must be a positive number of metres")
        f_scale = float(f_scale_m) / (float(np.median(problem.sigma)) if absolute else 1.0)
    q0 = np.array([fm.start_value(config, k) for k in problem.keys])
    lo_q, hi_q = problem.bounds_q
    q0 = np.clip(q0, lo_q, hi_q)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        results = []
        if start != "grid":
            results.append(
                local_search(
                    problem,
                    _start(problem, q0),
                    _full_bounds(problem),
                    loss,
                    f_scale,
                    max_iterations,
                )
            )
        if start == "grid" or (start == "auto" and _rms(problem, results[0].fun) > POOR_RMS_M):
            for q in grid_starts(problem, q0):
                results.append(
                    local_search(
                        problem,
                        _start(problem, q),
                        _full_bounds(problem),
                        loss,
                        f_scale,
                        max_iterations,
                    )
                )
        if not results:
            raise ConfigError("fit: no point of the coarse grid could be flown; give a start")
        best = min(results, key=lambda r: r.cost)
        return _finish(problem, best, q0, loss, f_scale, absolute)


def _rms(problem: fm.Problem, weighted: np.ndarray) -> float:
    """RMS distance [m] from weighted residuals."""
    r = weighted.reshape(-1, problem.dims) * problem.sigma
    return float(np.sqrt(np.mean(np.sum(r**2, axis=1))))


def _finish(problem, res, q0, loss, f_scale, absolute) -> FitResult:
    keys = problem.all_keys
    p = np.array(res.x, dtype=float)
    nq = len(problem.keys)
    frame = problem.frame(p)
    if "frame.heading_deg" in problem.frame_keys:
        j = keys.index("frame.heading_deg")
        p[j] = (p[j] + 180.0) % 360.0 - 180.0
        frame["frame.heading_deg"] = float(p[j])
    jac = problem.jacobian(p)
    r = problem.residuals(p)
    weights = fm.robust_weights((r / f_scale) ** 2, loss)
    dof = r.size - len(keys)
    errors = covariance(jac, r, weights, dof, absolute)
    for j in errors.no_effect:  # wherever the search left it, it meant nothing: the start
        if j < nq:
            p[j] = q0[j]
    values = {k: float(v) for k, v in zip(problem.keys, p[:nq], strict=True)}
    # the fitted config keeps the user's solver settings, not the fit's tighter ones
    config = override(problem.user_config, values)
    path = problem.path(p[:nq])
    if isinstance(path, str):
        raise ConfigError(f"fit: the model cannot fly the fitted values ({path})")
    flight = path.flight
    predicted = problem.predict(path, frame)
    rms = _rms(problem, r)
    messages = identifiability_warnings(problem, p, errors, PLAUSIBLE)
    messages += _path_warnings(problem, path, frame, flight)
    stderr = {k: float(s) for k, s in zip(keys, errors.stderr, strict=True)}
    fitted = {k: float(v) for k, v in zip(keys, p, strict=True)}
    converged = bool(res.status > 0)
    chi2 = errors.reduced_chi2 if absolute else None
    # the verdict: χ²/dof against the stated σ, or against NOMINAL_SIGMA_M (residuals in m)
    judged = errors.reduced_chi2 if absolute else errors.reduced_chi2 / NOMINAL_SIGMA_M**2
    success = converged and judged <= noise_bound(dof)
    verdict = (judged, noise_bound(dof), absolute)
    return FitResult(
        fitted=fitted,
        stderr=stderr,
        correlation=errors.correlation,
        rms_m=rms,
        n_points=problem.track.n_points,
        dof=dof,
        converged=converged,
        message=_message(
            converged, success, rms, verdict, len(keys), problem.track.n_points, problem.flights
        ),
        warnings=tuple(messages),
        config=config,
        frame=frame,
        flight=flight,
        track=problem.track,
        predicted_m=predicted,
        compared=problem.dims,
        start={k: float(v) for k, v in zip(problem.keys, q0, strict=True)},
        nfev=problem.flights,
        reduced_chi2=chi2,
        loss=loss,
        success=success,
        noise_ratio=math.sqrt(judged),
    )


def _path_warnings(problem: fm.Problem, path: fm.Path, frame: dict, flight: Flight) -> list[str]:
    """Samples compared with an extrapolation, ignored coordinates, the model's own warnings."""
    out = []
    tau = problem.track.t_s - frame["frame.t0_s"]
    after = int(np.sum(tau > path.t_end + 1e-9))
    if after:
        out.append(
            f"the fitted flight ends ({flight.status}) at {path.t_end:.2f} s, before "
            f"{after} of the samples (up to {tau.max():.2f} s): they are compared with a "
            "straight-line extrapolation"
        )
        first = float(problem.track.t_s[0])
        if "frame.t0_s" not in problem.frame_keys and first - frame["frame.t0_s"] > path.t_end:
            # every sample after the flight: a tracker's clock that does not start at the release
            out.append(
                f"every sample comes after the fitted flight ends (the first at t_s = {first:.2f} "
                "s): if the tracker's clock does not start at the release, give its time there, "
                f"--frame t0_s={first:.2f} (or free it: --free ...,frame.t0_s)"
            )
    before = int(np.sum(tau < 0.0))
    if before:
        out.append(
            f"{before} samples come before the release (t_s < frame.t0_s = "
            f"{frame['frame.t0_s']:.3f} s): they are compared with a straight-line extrapolation"
        )
    if problem.track.has_z and problem.dims == 2:
        out.append(
            "the paper's level-flight model keeps the release height: z_m is not compared "
            "(fit with --model bet to use it)"
        )
    out.extend(f"model: {w}" for w in flight.warnings)
    return out


def _message(converged, success, rms, verdict, k, n, flights) -> str:
    """One sentence: converged or not, the RMS distance over the ``n`` samples (``rms_m``: per
    sample, over its compared coordinates), and the verdict against the noise."""
    judged, bound, absolute = verdict
    if success:
        head = "converged"
    elif converged:
        head = "no fit (converged, but the model does not explain this track)"
    else:
        head = "no fit (did not converge: iteration budget spent)"
    text = f"{head}: RMS distance {rms:.3g} m over {n} samples with {k} free values "
    text += f"({flights} flights)"
    noise = (
        "the track's stated uncertainties"
        if absolute
        else f"a tracker's nominal {NOMINAL_SIGMA_M:g} m (the track states no uncertainties)"
    )
    if converged and not success:
        text += (
            f"; the residuals are {math.sqrt(judged):.3g} times {noise} (χ²/dof = {judged:.3g}, "
            f"a fit needs at most {bound:.3g})"
        )
    return text


def synthetic_track(
    config: Config,
    t_s: Sequence[float],
    *,
    sigma_m: float = 0.0,
    frame: Mapping[str, float] | None = None,
    seed: int | None = None,
    ground: bool = False,
) -> Track:
    """A track flown by boomsim: ``simulate(config)`` seen in a tracker's frame, with noise.

    Parameters
    ----------
    config : Config
        The throw that makes the track.
    t_s : sequence of float
        Sample times on the track's clock [s] (any spacing, strictly increasing).
    sigma_m : float
        Standard deviation of the Gaussian noise added to each coordinate [m] (also stored as
        the track's ``sigma_m`` when positive).
    frame : mapping, optional
        The tracker's frame (``frame.x0_m``, ``frame.y0_m``, ``frame.heading_deg``,
        ``frame.t0_s``; missing ones 0), as in :func:`fit`.
    seed : int, optional
        Seed of the noise.
    ground : bool
        Leave z out (a ground track).

    Returns
    -------
    Track
    """
    values = {k: 0.0 for k in FRAME_KEYS}
    values.update(_frame_values(dict(frame or {})))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        path = fm.fly_path(fm.fit_config(config, float(np.max(t_s))))
    if isinstance(path, str):
        raise ConfigError(f"synthetic_track: the model cannot fly this config ({path})")
    t = np.asarray(t_s, dtype=float)
    pos, _ = path.at(t - values["frame.t0_s"])
    pos = fm.to_track_frame(pos, values)[:, : 2 if ground else 3]
    rng = np.random.default_rng(seed)
    if sigma_m > 0:
        pos = pos + rng.normal(0.0, sigma_m, pos.shape)
    sigma = np.full(pos.shape, sigma_m) if sigma_m > 0 else None
    return Track(t_s=t, positions_m=pos, sigma_m=sigma, source="synthetic")
