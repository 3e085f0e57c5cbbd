"""A 6-DOF flight's derived series in one compiled pass (:func:`flight_series`).

``boomsim.models.bet.model._series`` turns the integrator's states into the series of a
:class:`~boomsim.flight.Flight` (throw-frame position, speed, spin, χ, θ, φ, heading,
misalignment). Written with numpy it took about 40 array operations per flight, 0.4–0.6 ms after
the compiled flight had left the caches cold, about a twentieth of a study's flight (docs/bet.md,
"The study fast path"). Here each output row is one loop iteration with the arithmetic of those
array operations in their order (numpy's ``norm`` of a row and ``unwrap`` written out; numba's
float ``%`` is CPython's, which is numpy's ``mod``). The series are the same bits but for θ, φ
and the misalignment, whose ``acos`` and ``atan2`` are the C library's here and numpy's own
vectorised routines there: at most 1e-13° apart (``tests/models/bet/test_series.py``).
"""

from __future__ import annotations

import math

import numpy as np

from boomsim.flight import SERIES_KEYS
from boomsim.models.bet.kernel import wind_e
from boomsim.models.common import throw_frame
from boomsim.numerics.jit import jit

__all__ = ["SERIES_ROWS", "flight_series"]

#: The rows of :func:`flight_series`' output, in order: the flight's series but time and height,
#: which are the integrator's own.
SERIES_ROWS = tuple(k for k in SERIES_KEYS if k not in ("t_s", "z_m"))

_DEGREES = 180.0 / math.pi  # numpy's degrees: x·(180/π)


@jit(nogil=True)
def flight_series(y, params, heading0, sign, tip_radius):
    """The derived series of the right-handed twin's states ``y`` (n, ≥ 14).

    Parameters
    ----------
    y : ndarray (n, m)
        States of the kernel (``kernel.STATE_COLUMNS`` first).
    params : Params
        The flight's kernel parameters (its wind).
    heading0 : float
        The throw's initial heading, signed for the twin [rad].
    sign : float
        +1 right hand, −1 left hand (the series are the mirror image's).
    tip_radius : float
        Tip radius [m] (χ = R·|ω|/|V_air|).

    Returns
    -------
    ndarray (len(SERIES_ROWS), n)
        One row per entry of :data:`SERIES_ROWS`.
    """
    n = y.shape[0]
    out = np.empty((len(SERIES_ROWS), n))
    c, s = math.cos(heading0), math.sin(heading0)
    period = 2.0 * math.pi
    correction = 0.0  # np.unwrap's running sum of the corrections
    phi_prev = 0.0
    for i in range(n):
        q0, q1, q2, q3 = y[i, 6], y[i, 7], y[i, 8], y[i, 9]
        norm = math.sqrt(q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3)
        if norm == 0.0:  # numpy's 0/0 (numba would raise)
            q0 = q1 = q2 = q3 = math.nan
        else:
            q0, q1, q2, q3 = q0 / norm, q1 / norm, q2 / norm, q3 / norm
        n_x = 2 * (q1 * q3 + q0 * q2)
        n_y = 2 * (q2 * q3 - q0 * q1)
        n_z = 1 - 2 * (q1 * q1 + q2 * q2)
        wx, wy, wz = wind_e(y[i, 2], params)
        ax, ay, az = y[i, 3] - wx, y[i, 4] - wy, y[i, 5] - wz
        speed_air = math.sqrt(ax * ax + ay * ay + az * az)
        spin = y[i, 12]
        heading = heading0 + y[i, 13]
        phi = math.atan2(-n_x, n_y)
        if i > 0:  # np.unwrap, period 2π, discontinuity π
            dd = phi - phi_prev
            ddmod = (dd + math.pi) % period - math.pi
            if ddmod == -math.pi and dd > 0:
                ddmod = math.pi
            ph_correct = ddmod - dd
            if abs(dd) < math.pi:
                ph_correct = 0.0
            correction += ph_correct
        phi_prev = phi
        x_t, y_t = throw_frame(y[i, 0], y[i, 1], c, s, sign)
        out[0, i] = x_t
        out[1, i] = y_t
        out[2, i] = math.sqrt(y[i, 3] * y[i, 3] + y[i, 4] * y[i, 4] + y[i, 5] * y[i, 5])
        out[3, i] = spin / (2 * math.pi)
        if speed_air < 1e-9:  # np.maximum(·, 1e-9) and np.clip(·, -1, 1): a NaN stays NaN
            speed_air = 1e-9
        if n_z < -1.0:
            n_z = -1.0
        elif n_z > 1.0:
            n_z = 1.0
        out[4, i] = tip_radius * abs(spin) / speed_air
        out[5, i] = math.acos(n_z) * _DEGREES
        out[6, i] = sign * ((phi + correction) if i > 0 else phi) * _DEGREES
        out[7, i] = sign * (heading * _DEGREES)
        out[8, i] = sign * (((heading - phi + np.pi) % (2 * np.pi) - np.pi) * _DEGREES)
    return out
