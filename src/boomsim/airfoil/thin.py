"""Thin-airfoil theory on a section's mean line (Glauert), for either flow direction.

With ``x = (1 − cos θ)/2`` and the mean-line slope ``z'(x)``:

* zero-lift angle ``α_L0 = −(1/π)·∫₀^π z'·(cos θ − 1) dθ``;
* lift ``Cl = 2π·(α − α_L0)`` (so ``Clα = 2π`` exactly, for any mean line);
* quarter-chord moment ``Cm = (π/4)·(A2 − A1) = ½·∫₀^π z'·(cos 2θ − cos θ) dθ``, independent of α.

Both weights vanish at the leading edge like θ², so the integrals converge even for a
flat-bottomed section whose mean line starts with an infinite slope (``z ∝ √x``). They are
evaluated with Gauss–Legendre quadrature on θ. Reversed flow uses the mean line of the
mirrored section with its round end cut (:func:`~boomsim.airfoil.section.reversed_section`, the
same shape the viscous tools get): ``z_m(x) ≈ z(1 − x)``; ``Clα`` is again 2π, so
thin-airfoil theory gives ``kα = +1`` for every section.

There is no drag in potential flow. So that ``L/D`` is defined, :func:`thin_polar` adds a constant
profile drag :data:`THIN_CD0` = 0.02, a typical value for a thin laminar section at Re ≈ 5·10⁴
(NeuralFoil gives 0.015–0.03 for the standard section over ±5°); it is an estimate, not theory.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from boomsim.airfoil.polar import FLOWS, Polar
from boomsim.airfoil.section import DEFAULT_BASE_FRACTION, Section, reversed_section

__all__ = ["THIN_CD0", "ThinAirfoil", "thin_airfoil", "thin_polar"]

#: Constant profile drag [-] attached to thin-airfoil polars (an estimate; see module docstring).
THIN_CD0 = 0.02

_N_QUAD = 256


@dataclass(frozen=True)
class ThinAirfoil:
    """Thin-airfoil constants of one mean line.

    Attributes
    ----------
    alpha_l0_rad : float
        Zero-lift angle of attack [rad], from the section's x axis.
    cla_per_rad : float
        Lift slope [1/rad]; always 2π.
    cm_c4 : float
        Quarter-chord pitching moment coefficient [-], positive nose up.
    """

    alpha_l0_rad: float
    cla_per_rad: float
    cm_c4: float

    def cl(self, alpha_rad: ArrayLike) -> np.ndarray:
        """Lift coefficient ``2π(α − α_L0)`` at ``alpha_rad`` [rad]."""
        return self.cla_per_rad * (np.asarray(alpha_rad, dtype=float) - self.alpha_l0_rad)


@functools.lru_cache(maxsize=8)
def _glauert_nodes(n_quad: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Gauss–Legendre nodes on θ ∈ (0, π): ``(θ, weights, x = (1 − cos θ)/2)``, read-only.

    Computed once per node count: ``leggauss`` solves an eigenproblem, which was more than half
    the cost of a thin-airfoil polar (and a 6-DOF flight with a computed section builds one)."""
    t, w = np.polynomial.legendre.leggauss(n_quad)
    theta = 0.5 * np.pi * (t + 1.0)
    w = 0.5 * np.pi * w
    x = 0.5 * (1.0 - np.cos(theta))
    for a in (theta, w, x):
        a.setflags(write=False)
    return theta, w, x


def thin_airfoil(section: Section, n_quad: int = _N_QUAD) -> ThinAirfoil:
    """Glauert integrals of the section's mean line (forward flow; mirror first for reversed).

    Parameters
    ----------
    section : Section
        Any section; only its mean line ``(y_upper + y_lower)/2`` is used.
    n_quad : int
        Gauss–Legendre nodes on θ ∈ (0, π).
    """
    theta, w, x = _glauert_nodes(int(n_quad))
    dz = section.camber_slope(x)
    alpha_l0 = -np.sum(w * dz * (np.cos(theta) - 1.0)) / np.pi
    cm = 0.5 * np.sum(w * dz * (np.cos(2.0 * theta) - np.cos(theta)))
    return ThinAirfoil(float(alpha_l0), 2.0 * np.pi, float(cm))


def thin_polar(
    section: Section,
    alpha_deg: ArrayLike,
    flow: str = "forward",
    cd0: float = THIN_CD0,
    base_fraction: float | None = DEFAULT_BASE_FRACTION,
) -> Polar:
    """Thin-airfoil polar of a section in forward or reversed flow.

    Parameters
    ----------
    section : Section
        Section in its forward frame.
    alpha_deg : array_like
        Angles of attack [deg], strictly increasing, in the frame of the section as the flow
        meets it (the mirrored frame for ``flow="reversed"``).
    flow : {"forward", "reversed"}
        Which edge meets the flow.
    cd0 : float
        Constant profile drag [-] (see :data:`THIN_CD0`).
    base_fraction : float or None
        Reversed flow only: the round end is cut as in
        :func:`~boomsim.airfoil.section.reversed_section`.

    Returns
    -------
    Polar
        ``source="thin"``, ``re=None``, ``confidence=None``.
    """
    if flow not in FLOWS:
        from boomsim.airfoil._errors import AirfoilInputError

        raise AirfoilInputError(f"flow: {flow!r}, allowed: {', '.join(FLOWS)}")
    geom = section if flow == "forward" else reversed_section(section, base_fraction)
    ta = thin_airfoil(geom)
    a = np.asarray(alpha_deg, dtype=float).reshape(-1)
    cl = ta.cl(np.deg2rad(a))
    return Polar(
        alpha_deg=a,
        cl=cl,
        cd=np.full_like(a, cd0),
        cm=np.full_like(a, ta.cm_c4),
        source="thin",
        re=None,
        confidence=None,
        flow=flow,
    )
