"""Dynamic stall of the 6-DOF model as a lag of the separation point (``model.dynamic_stall``).

The tables of a tabulated section give each element the static polar at its instantaneous
incidence. A blade element's incidence changes at reduced frequencies ``k = ωc/(2U)`` of
0.05–0.5, where a real section stalls late and reattaches late. The option models this as rotor
and wind-turbine codes do: the trailing-edge separation point lags its static value (Øye 1991;
the ``f`` state of Beddoes–Leishman models in the form of Hansen, Gaunaa & Madsen 2004,
Risø-R-1354). docs/bet.md, "Dynamic stall", gives the equations and the evidence.

Kirchhoff's split of each static lift table (:func:`separation_tables`):

* attached lift ``Cl_inv(α) = Clα·sin(α − α0)``, with ``Clα`` and ``α0`` the least-squares line
  of the table over ``|α| ≤`` :data:`FIT_DEG` (thin-airfoil theory's 2π and 0 for a table that
  does not rise there); where the table lies above that line, the flow is taken as attached and
  ``Cl_inv`` is the table itself;
* the static separation point ``f_st = (2·sqrt(Cl/Cl_inv) − 1)²`` clipped to [0, 1] (0 where the
  two lifts differ in sign or ``|α − α0| > 90°``; interpolated between its neighbours within
  :data:`ZERO_LIFT_GAP_DEG` of ``α0``, where the ratio is 0/0, and both lifts there from
  Kirchhoff's law at that ``f``);
* the fully separated lift ``Cl_fs = (Cl − f_st·Cl_inv)/(1 − f_st)`` (``Cl_inv/2`` where
  ``f_st = 1``), so that ``Cl = f_st·Cl_inv + (1 − f_st)·Cl_fs`` holds on every row.

In flight each element carries its own ``f``, ``df/dt = (f_st(α) − f)/τ`` with
``τ = A·c/U`` (``A`` = ``model.separation_lag_chords``, ``c`` the chord, ``U`` the element's speed
in the section plane), and lifts ``Cl(α) + (f − f_st(α))·(Cl_inv(α) − Cl_fs(α))``: the table
itself whenever ``f = f_st`` (outside the edge switch's band, where the forward and the reversed
flow's separation points, two different points, share the one state). Drag and moment stay
static. On the low-Re tables, whose laminar bubbles bend the lift within ±4°, ``f_st`` dips below
1 in attached flow: the split reads that nonlinearity as separation (docs/bet.md).
"""

from __future__ import annotations

import numpy as np

__all__ = ["FIT_DEG", "NO_LAG_TABLES", "separation_tables", "separation_tables_of"]

#: Half-width [deg] of the incidence window of the attached-flow line (slope and zero-lift angle).
FIT_DEG = 4.0

#: Within this angle [deg] of the zero-lift angle ``Cl/Cl_inv`` is 0/0: ``f_st`` is interpolated.
ZERO_LIFT_GAP_DEG = 0.5

#: The tables of a flight without the lag: none. Not an empty array: every array in the kernel's
#: ``Params`` costs two atomic reference counts on each call that passes the tuple
#: (docs/bet.md, "Kernel parameters"); the flights with the lag compile for their own type.
NO_LAG_TABLES = None


def separation_tables(polars: np.ndarray) -> np.ndarray:
    """Kirchhoff's split of each lift table of the kernel stack ``polars`` (K, 4, m).

    Returns (K, 3, m): rows ``Cl_inv``, ``Cl_fs`` and ``f_st`` on the stack's incidence grid
    (``polars[0, 0]``, radians), one block per table (module docstring).
    """
    alpha = polars[0, 0]
    window = np.abs(alpha) <= np.deg2rad(FIT_DEG)
    if np.count_nonzero(window) < 2:
        raise ValueError(
            f"dynamic stall: the section's incidence grid has fewer than two points within "
            f"±{FIT_DEG:g}° to fit its attached-flow line on"
        )
    out = np.empty((polars.shape[0], 3, alpha.size))
    for r in range(polars.shape[0]):
        cl = polars[r, 1]
        slope, intercept = np.polyfit(alpha[window], cl[window], 1)
        if slope > 0.0:
            alpha0 = -intercept / slope
        else:  # no rise near zero incidence: thin-airfoil theory's attached lift
            slope, alpha0 = 2.0 * np.pi, 0.0
        attached = slope * np.sin(alpha - alpha0)
        # Cl/Cl_inv is 0/0 at the zero-lift angle: f there is interpolated from its neighbours
        defined = np.abs(alpha - alpha0) > np.radians(ZERO_LIFT_GAP_DEG)
        safe = np.where(defined, attached, 1.0)
        ratio = np.where(defined, cl / safe, 0.0)
        f_st = np.clip(2.0 * np.sqrt(np.clip(ratio, 0.0, None)) - 1.0, 0.0, 1.0) ** 2
        f_st[np.abs(alpha - alpha0) > 0.5 * np.pi] = 0.0
        f_st[~defined] = np.interp(alpha[~defined], alpha[defined], f_st[defined])
        attached = np.where(f_st >= 1.0, cl, attached)  # above the line: the table is attached
        gap = np.where(f_st < 1.0, 1.0 - f_st, 1.0)
        separated = np.where(f_st < 1.0, (cl - f_st * attached) / gap, 0.5 * attached)
        # at the zero-lift angle Cl_inv ≈ 0 while Cl is not: both lifts from Kirchhoff's law
        # at the interpolated f, Cl = Cl_inv·((1 + √f)/2)², Cl_fs = Cl_inv·(1 + 3√f)/(4(1 + √f))
        s = np.sqrt(f_st[~defined])
        attached[~defined] = 4.0 * cl[~defined] / (1.0 + s) ** 2
        separated[~defined] = attached[~defined] * (1.0 + 3.0 * s) / (4.0 * (1.0 + s))
        out[r] = attached, separated, f_st
    return np.ascontiguousarray(out)


def separation_tables_of(linear: bool, polars: np.ndarray, lag_chords: float) -> np.ndarray | None:
    """``Params.separation_tables`` of a flight: :func:`separation_tables` of ``polars``
    (read-only) when ``lag_chords`` > 0, a tabulated section only (``linear`` False); else
    :data:`NO_LAG_TABLES` (None)."""
    if not lag_chords > 0.0:
        if lag_chords != 0.0:
            raise ValueError(
                f"separation_lag_chords = {lag_chords!r}: must be 0 (no dynamic stall) or > 0"
            )
        return NO_LAG_TABLES
    if linear:
        raise ValueError("section: dynamic stall needs a tabulated section, not linear constants")
    out = separation_tables(polars)
    out.flags.writeable = False
    return out
