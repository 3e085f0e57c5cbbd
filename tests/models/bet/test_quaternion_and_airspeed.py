"""Quaternion length and the minimum-airspeed event of the 6-DOF model (issue 14).

Oracles: the closed-form decay of the quaternion's length error under the restoring term
(``d|q|²/dt = 2κ|q|²(1 − |q|²)``, a logistic law); conservation of angular momentum (the
rotation is that of ``q/|q|``); free fall in a constant wind (the airspeed crosses the threshold
at ``t = (w_z − v_min)/g``).
"""

import math

import numpy as np
import pytest

from boomsim.models.bet import (
    PRESETS,
    Air,
    BetOptions,
    LinearSection,
    MassProperties,
    Wind,
    discretize,
    integrate_bet,
    kernel,
    pack_params,
)
from boomsim.models.bet.kernel import rotation_matrix

GEOMETRY = discretize(PRESETS["triblader-52g"], 4)
INERTIA = np.diag([2e-4, 3e-4, 4.5e-4])


def _params(gravity=0.0, wind=None, options=None):
    mass = MassProperties(mass_kg=0.1, com_b=np.zeros(3), inertia_b=INERTIA)
    return pack_params(GEOMETRY, mass, LinearSection(), Air(0.0, gravity), wind, options)


def _spinning_state(scale=1.0):
    y0 = np.zeros(14)
    y0[2] = 100.0
    q = np.array([0.9, 0.1, -0.3, 0.2])
    y0[6:10] = scale * q / np.linalg.norm(q)
    y0[10:13] = (3.0, -2.0, 100.0)
    return y0


def test_quaternion_length_error_decays_as_the_logistic_law():
    y0 = _spinning_state(scale=math.sqrt(1.02))  # |q|² = 1.02 at release
    sol = integrate_bet(_params(), y0, 0.3, 1e-10, 1e-12, use_events=False, dt_out=0.05)
    n2 = np.sum(sol.y[:, 6:10] ** 2, axis=1)
    k = kernel.QUAT_GAIN
    exact = 1.0 / (1.0 - (1.0 - 1.0 / 1.02) * np.exp(-2.0 * k * sol.t))
    assert n2 == pytest.approx(exact, rel=1e-9)


def test_quaternion_length_drift_stays_bounded_over_a_long_spin():
    # Measured without the restoring term (κ = 0, rtol 1e-6, vector norm): the length error
    # grows linearly, 1.6e-4 after 5 s and 6.5e-4 after 20 s. With it, it settles where the
    # restoring rate balances the local error: 1.08e-6, the same after 5 s and after 20 s.
    drift = []
    for t_end in (5.0, 20.0):
        sol = integrate_bet(_params(), _spinning_state(), t_end, use_events=False)
        drift.append(np.abs(np.linalg.norm(sol.y[:, 6:10], axis=1) - 1.0))
    assert max(np.max(d) for d in drift) < 1.5e-6
    assert abs(drift[1][-1] - drift[0][-1]) < 2e-7  # bounded, not growing with time


def test_rotation_of_a_drifted_quaternion_is_its_unit_rotation():
    q = np.array([0.9, 0.1, -0.3, 0.2])
    r1 = rotation_matrix(*(q / np.linalg.norm(q)))
    r2 = rotation_matrix(*(1.05 * q / np.linalg.norm(q)))
    assert np.allclose(r1, r2, rtol=0, atol=1e-15)
    assert np.allclose(r2 @ r2.T, np.eye(3), atol=1e-15)


def test_torque_free_momentum_is_conserved_from_a_drifted_quaternion():
    y0 = _spinning_state(scale=math.sqrt(1.02))
    sol = integrate_bet(_params(), y0, 0.5, 1e-10, 1e-12, use_events=False)

    def momentum_e(y):
        return rotation_matrix(*y[6:10]) @ (INERTIA @ y[10:13])

    assert momentum_e(sol.y[-1]) == pytest.approx(momentum_e(sol.y[0]), rel=1e-8)


def test_minimum_speed_event_uses_the_airspeed():
    # Drifting with a 10 m/s wind, thrown 3 m/s up: the ground speed never drops below 10 m/s,
    # the airspeed |v_z| reaches v_min = 0.5 m/s at t = (3 − 0.5)/g.
    g = 9.80665
    wind = Wind(constant_e=(10.0, 0.0, 0.0))
    params = _params(gravity=g, wind=wind, options=BetOptions(min_speed_mps=0.5))
    y0 = _spinning_state()
    y0[3:6] = (10.0, 0.0, 3.0)
    sol = integrate_bet(params, y0, 2.0, 1e-10, 1e-12)
    assert sol.event == "min_speed"
    assert sol.t[-1] == pytest.approx((3.0 - 0.5) / g, rel=1e-9)
