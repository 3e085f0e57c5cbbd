"""The local search of :func:`boomsim.studies.fit.fit`: bounded least squares (scipy's
``least_squares``, trust-region reflective) that stops once the Gauss–Newton step is a small part
of the error bars (docs/fitting.md)."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from boomsim.studies import _fit_model as fm

__all__ = ["SETTLED_SIGMA", "local_search"]


class _Settled(Exception):
    """Raised from the Jacobian when the Gauss–Newton step is a small part of the error bars."""

    def __init__(self, p: np.ndarray, stepped: np.ndarray) -> None:
        self.p = p
        self.stepped = stepped


@dataclass
class _Local:
    """The end of one local search (``least_squares``'s result, or a settled point)."""

    x: np.ndarray
    cost: float
    status: int
    fun: np.ndarray


#: A search has settled when the Gauss–Newton step to the minimum is shorter than this many
#: standard errors (the Mahalanobis length of the step under the fit's covariance). Far above
#: the noise, least squares crawl along flat valleys whose cost hardly changes (a model that
#: does not fit the track; measured: 50 iterations for the paper model on a 6-DOF flight, the
#: step shrinking from 14 σ to 0.06 σ): this stops them once further steps cannot move the
#: answer by more than a tenth of its error bar, and takes that last step when it lowers the cost.
SETTLED_SIGMA = 0.1


def _gauss_newton_step(problem: fm.Problem, p, jac, loss: str, f_scale: float):
    """The Gauss–Newton step at ``p`` and its length in standard errors (``_fit_errors``)."""
    r = problem.residuals(p)
    w = np.sqrt(fm.robust_weights((r / f_scale) ** 2, loss))
    jw, rw = jac * w[:, None], r * w
    dof = max(r.size - p.size, 1)
    s2 = max(float(rw @ rw) / dof, 1e-300)
    step = np.linalg.lstsq(jw, -rw, rcond=1e-10)[0]
    return step, float(np.linalg.norm(jw @ step)) / math.sqrt(s2)


def local_search(
    problem: fm.Problem,
    p0: np.ndarray,
    bounds: tuple[np.ndarray, np.ndarray],
    loss: str,
    f_scale: float,
    max_nfev: int,
) -> _Local:
    """One bounded local least-squares search from ``p0``, stopped once it has settled."""
    from scipy.optimize import least_squares  # here: scipy.optimize is 0.4 s of import

    lo, hi = bounds
    p0 = np.clip(p0, lo, hi)
    scale = np.array([fm.typical(k, v) for k, v in zip(problem.all_keys, p0, strict=True)])

    def jac(p: np.ndarray) -> np.ndarray:
        j = problem.jacobian(p)
        inside = np.all((p > lo) & (p < hi))  # at a bound the free step is not the answer
        if inside:
            step, length = _gauss_newton_step(problem, p, j, loss, f_scale)
            if length < SETTLED_SIGMA:
                raise _Settled(p.copy(), np.clip(p + step, lo, hi))
        return j

    try:
        res = least_squares(
            problem.residuals,
            p0,
            jac=jac,
            bounds=(lo, hi),
            method="trf",
            loss=loss,
            f_scale=f_scale,
            x_scale=scale,
            max_nfev=max_nfev,
            xtol=1e-8,
            ftol=1e-8,
            gtol=1e-8,
        )
    except _Settled as settled:
        ends = []
        for p in (settled.stepped, settled.p):
            r = problem.residuals(p)
            z = (r / f_scale) ** 2
            cost = 0.5 * float(r @ r) if loss == "linear" else _robust_cost(z, loss, f_scale)
            ends.append(_Local(x=p, cost=cost, status=5, fun=r))
        return min(ends, key=lambda e: e.cost)
    return _Local(x=res.x, cost=float(res.cost), status=int(res.status), fun=res.fun)


def _robust_cost(z: np.ndarray, loss: str, f_scale: float) -> float:
    """``least_squares``'s cost ½·f²·Σρ(z) of a robust loss."""
    losses: dict[str, Callable[[np.ndarray], np.ndarray]] = {
        "soft_l1": lambda z: 2.0 * (np.sqrt(1.0 + z) - 1.0),
        "huber": lambda z: np.where(z <= 1.0, z, 2.0 * np.sqrt(z) - 1.0),
        "cauchy": np.log1p,
        "arctan": np.arctan,
    }
    rho = losses[loss]
    return 0.5 * f_scale**2 * float(np.sum(rho(z)))
