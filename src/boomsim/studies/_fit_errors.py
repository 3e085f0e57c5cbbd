"""Error bars of a fit and the warnings when the track does not determine a parameter.

The covariance is the Gauss–Newton one, ``C = s² (Jᵀ W J)⁻¹``, with ``J`` the Jacobian of the
σ-weighted residuals at the solution and ``W`` the robust loss's weights (1 for least squares).
``s² = χ²/dof`` when the track gives no uncertainties (the noise is estimated from the
residuals); with uncertainties, ``s² = 1`` (the given σ are trusted) unless the residuals reject
them, χ²/dof above its 99th percentile (:data:`MISFIT_P`): then ``s² = χ²/dof`` and the error bars
grow with the misfit. (Always taking ``max(1, χ²/dof)`` makes the error bars ~7 % too large when σ
is right: measured, 98 % inside 2σ over 200 seeds.)

Identifiability: the columns of ``J`` scaled to unit length have singular values whose ratio to
the largest is below :data:`SINGULAR` only when a combination of parameters leaves the path
unchanged (to 1e-6 of the largest effect); those parameters get an infinite standard error and a
warning naming them.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

#: With given σ, the error bars grow with the misfit only when χ²/dof is this unlikely for σ
#: that are right (a one-sided χ² test).
MISFIT_P = 0.01
#: The verdict (docs/fitting.md, "The verdict"): a fit is a success when its search converged
#: and its residuals are at most this many times the measurement noise in RMS (a tracker's σ is
#: seldom known better than to a factor 2)...
NOISE_RATIO = 2.0
#: ...and, for few degrees of freedom, not beyond the χ² law's 99.9th percentile.
VERDICT_P = 0.001
#: The noise a track that states none is judged against [m per coordinate] (a tracked video of
#: a 20-50 m flight: a few decimetres).
NOMINAL_SIGMA_M = 0.25
#: Singular-value ratio below which a direction of the scaled Jacobian counts as flat.
SINGULAR = 1e-6
#: Part of a flat direction [of a unit vector] a parameter must carry to be named.
NAMED = 0.2
#: |correlation| above which a pair is reported as strongly correlated (0.99 is common among
#: launch conditions that the track still pins down well: measured on the 6-DOF example).
STRONG = 0.999


@dataclass(frozen=True)
class Errors:
    """Standard errors [unit of each key], correlation matrix, flat directions."""

    stderr: np.ndarray
    correlation: np.ndarray
    covariance: np.ndarray
    reduced_chi2: float
    condition: float
    no_effect: tuple[int, ...]
    flat: tuple[tuple[int, ...], ...]


def covariance(
    jac: np.ndarray, r: np.ndarray, weights: np.ndarray, dof: int, absolute: bool
) -> Errors:
    """Gauss–Newton covariance (module docstring) of the parameters.

    Parameters
    ----------
    jac : ndarray (m, k)
        Jacobian of the weighted residuals [1/unit of each parameter].
    r : ndarray (m,)
        Weighted residuals at the solution.
    weights : ndarray (m,)
        Robust-loss weights ρ′ (ones for least squares).
    dof : int
        m − k.
    absolute : bool
        The residuals are weighted by given uncertainties (else by 1 m).
    """
    k = jac.shape[1]
    jw = jac * np.sqrt(weights)[:, None]
    chi2 = float(np.sum(weights * r**2)) / max(dof, 1)
    s2 = chi2
    if absolute:  # trust the given σ unless the residuals reject them at 1 %
        from scipy import stats  # here: 0.45 s of import that the other commands need not wait for

        s2 = chi2 if chi2 > stats.chi2.ppf(1.0 - MISFIT_P, max(dof, 1)) / max(dof, 1) else 1.0
    norms = np.sqrt(np.sum(jw**2, axis=0))
    scale = norms.max() if norms.size and norms.max() > 0 else 1.0
    no_effect = tuple(int(j) for j in np.flatnonzero(norms <= 1e-12 * scale))
    live = np.array([j for j in range(k) if j not in no_effect], dtype=int)
    cov = np.full((k, k), np.nan)
    flat: list[tuple[int, ...]] = []
    condition = math.inf
    if live.size:
        jn = jw[:, live] / norms[live]
        _, sv, vt = np.linalg.svd(jn, full_matrices=False)
        condition = float(sv[0] / sv[-1]) if sv[-1] > 0 else math.inf
        good = sv > SINGULAR * sv[0]
        inv = (vt[good].T / sv[good] ** 2) @ vt[good]
        cov_live = inv / np.outer(norms[live], norms[live]) * s2
        cov[np.ix_(live, live)] = cov_live
        for i in np.flatnonzero(~good):
            names = tuple(int(live[j]) for j in np.flatnonzero(np.abs(vt[i]) > NAMED))
            flat.append(names)
            for j in names:  # undetermined along a flat direction: no finite error bar
                cov[j, :] = cov[:, j] = np.nan
                cov[j, j] = math.inf
    for j in no_effect:
        cov[j, j] = math.inf
    diag = np.diag(cov).copy()
    stderr = np.sqrt(np.where(np.isfinite(diag), diag, math.inf))
    with np.errstate(invalid="ignore", divide="ignore"):
        corr = cov / np.outer(stderr, stderr)
    corr = np.where(np.isfinite(corr), corr, np.nan)
    np.fill_diagonal(corr, 1.0)
    return Errors(
        stderr=stderr,
        correlation=np.clip(corr, -1.0, 1.0),
        covariance=cov,
        reduced_chi2=chi2,
        condition=condition,
        no_effect=no_effect,
        flat=tuple(flat),
    )


def noise_bound(dof: int) -> float:
    """The largest χ²/dof of a successful fit: ``max(NOISE_RATIO², χ²₁₋ₚ(dof)/dof)``."""
    dof = max(int(dof), 1)
    from scipy import stats

    return max(NOISE_RATIO**2, float(stats.chi2.ppf(1.0 - VERDICT_P, dof)) / dof)


def identifiability_warnings(
    problem, p: np.ndarray, errors: Errors, plausible: Mapping[str, tuple[float, float]]
) -> list[str]:
    """Readable warnings: no effect, flat combinations, barely constrained, strong pairs,
    values at a bound."""
    keys = problem.all_keys
    out = []
    for j in errors.no_effect:
        out.append(
            f"{keys[j]} does not change the path at these values: it is not identifiable from "
            f"this track with the {problem.config.model.name} model (fix it)"
        )
    for names in errors.flat:
        listed = " and ".join(keys[j] for j in names)
        out.append(
            f"near-singular Jacobian (condition {errors.condition:.2g}): {listed} change the "
            "path in the same way, so this track cannot tell them apart (fix all but one)"
        )
    named = {j for names in errors.flat for j in names} | set(errors.no_effect)
    for j, key in enumerate(keys):
        if j in named or key not in plausible:
            continue
        lo, hi = plausible[key]
        if errors.stderr[j] > 0.5 * (hi - lo):
            out.append(
                f"{key} is barely constrained by this track: ± {errors.stderr[j]:.3g} against "
                f"a plausible range of [{lo:g}, {hi:g}]"
            )
    corr = errors.correlation
    for a in range(len(keys)):
        for b in range(a + 1, len(keys)):
            if a in named or b in named or not np.isfinite(corr[a, b]):
                continue
            if abs(corr[a, b]) > STRONG:
                out.append(
                    f"{keys[a]} and {keys[b]} are strongly correlated (r = {corr[a, b]:+.3f}): "
                    "the track fixes a combination of them better than each"
                )
    lo_q, hi_q = problem.bounds_q
    for j, key in enumerate(problem.keys):
        width = hi_q[j] - lo_q[j]
        if min(p[j] - lo_q[j], hi_q[j] - p[j]) <= 1e-6 * width:
            out.append(
                f"{key} = {p[j]:.6g} ended at its bound [{lo_q[j]:g}, {hi_q[j]:g}]: the best "
                "fit may lie outside, and its error bar is not meaningful"
            )
    return out
