"""Reversed-flow polar of a polar CSV that has forward-flow rows only.

A section met by air from its trailing edge is the same body as the forward section at incidence
``α = 180° − α_m`` (wrapped to (−180°, 180°]), where ``α_m`` is the incidence in the mirrored
frame of the reversed flow (docs/conventions.md, docs/airfoil.md). So:

1. **A 360° forward table** (one that covers ``180° − α_m`` for every requested ``α_m``) gives
   the reversed polar exactly: ``Cl_m(α_m) = Cl(α)``, ``Cd_m(α_m) = Cd(α)`` (lift is
   up-positive in both frames), and the moment, moved from the section's quarter chord to the
   mirrored section's quarter chord (the old 3/4 chord) and flipped in sense,
   ``Cm_m(α_m) = −Cm(α) − Cn/2`` with ``Cn = Cl·|cos α| + Cd·sin α``. This is the inverse of the
   back half of :func:`~boomsim.airfoil.extend_360`, which builds 360° tables the same way.
2. **Otherwise** the data say nothing about the trailing edge, and the reversed flow is the one
   the project always has: thin-airfoil theory on the mirrored section named by ``section``
   (:func:`~boomsim.airfoil.thin.thin_polar`, round end cut as for every reversed section).

Either way a :class:`DerivedReversedFlowWarning` says which was done, and the polar's
``source`` says it too.
"""

from __future__ import annotations

import warnings

import numpy as np

from boomsim.airfoil._errors import AirfoilInputError, DerivedReversedFlowWarning
from boomsim.airfoil.polar import Polar
from boomsim.airfoil.section import Section
from boomsim.airfoil.thin import thin_polar

__all__ = ["covers_reversed", "reversed_from_forward"]


def _table_angle_deg(forward: Polar, alpha_m_deg: np.ndarray) -> np.ndarray:
    """Forward-frame incidence ``180° − α_m`` [deg], wrapped into the table's own range."""
    a = 180.0 - alpha_m_deg
    a = np.where(a > 180.0, a - 360.0, a)
    # α_m = 0 maps to 180°, the same point as −180° of a periodic table.
    return np.where((a == 180.0) & (forward.alpha_deg[-1] < 180.0), -180.0, a)


def covers_reversed(forward: Polar, alpha_m_deg: np.ndarray) -> bool:
    """Whether the forward table reaches ``180° − α_m`` for every ``α_m`` [deg] (case 1)."""
    a = _table_angle_deg(forward, alpha_m_deg)
    return bool(np.all((a >= forward.alpha_deg[0]) & (a <= forward.alpha_deg[-1])))


def _from_360(forward: Polar, alpha_m_deg: np.ndarray, name: str) -> Polar:
    a = _table_angle_deg(forward, alpha_m_deg)
    cl, cd, cm = forward.at(a)
    ar = np.deg2rad(a)
    cn = cl * np.abs(np.cos(ar)) + cd * np.sin(ar)
    return Polar(
        alpha_m_deg,
        cl,
        cd,
        -cm - 0.5 * cn,
        f"{forward.source} (reversed from forward at 180-alpha)",
        forward.re,
        None,
        "reversed",
        meta={"derived": "forward-360", "table": name},
    )


def reversed_from_forward(
    forward: Polar, section: Section | None, alpha_deg: np.ndarray, name: str
) -> Polar:
    """The reversed-flow polar of a forward-only table (module docstring), with a warning.

    Parameters
    ----------
    forward : Polar
        The table's forward polar (of the Reynolds number selected).
    section : Section or None
        The section the table belongs to, in its forward frame; used only when the table does
        not cover ``180° − α`` (None: then an :class:`AirfoilInputError`).
    alpha_deg : numpy.ndarray
        Incidences [deg] in the mirrored frame, strictly increasing, within [−180, 180].
    name : str
        The table's file name, for the messages.

    Returns
    -------
    Polar
        ``flow="reversed"``; ``meta["derived"]`` is ``"forward-360"`` or ``"thin"``.
    """
    if covers_reversed(forward, alpha_deg):
        warnings.warn(
            f"{name} has no reversed-flow rows; the reversed flow is its forward data at "
            "180 deg - alpha (the same section seen from the trailing edge)",
            DerivedReversedFlowWarning,
            stacklevel=3,
        )
        return _from_360(forward, alpha_deg, name)
    if section is None:
        raise AirfoilInputError(
            f"{name}: no rows with flow = 'reversed', and its forward data do not reach "
            "180 deg - alpha to derive them from; add rows with flow = reversed"
        )
    warnings.warn(
        f"{name} has no reversed-flow rows and does not reach 180 deg - alpha; the reversed flow "
        f"is thin-airfoil theory on the mirrored section {section.name!r} (--section); add rows "
        "with flow = reversed to use your own",
        DerivedReversedFlowWarning,
        stacklevel=3,
    )
    thin = thin_polar(section, alpha_deg, "reversed")
    return Polar(
        thin.alpha_deg,
        thin.cl,
        thin.cd,
        thin.cm,
        f"{forward.source} (reversed: thin {section.name})",
        forward.re,
        None,
        "reversed",
        meta={"derived": "thin", "table": name},
    )
