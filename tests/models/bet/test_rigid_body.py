"""Rigid-body part of the 6-DOF right-hand side, aerodynamics off (ρ = 0).

Oracles: conservation of angular momentum (earth frame) and rotational energy without torque;
the intermediate-axis (Dzhanibekov, tennis-racket) instability; free fall z = z0 − g·t²/2.
"""

import math

import numpy as np

from boomsim.models.bet import (
    PRESETS,
    Air,
    LinearSection,
    MassProperties,
    discretize,
    integrate_bet,
    pack_params,
)
from boomsim.models.bet.kernel import rotation_matrix
from boomsim.numerics.dopri5 import STATUS_T_END

GEOMETRY = discretize(PRESETS["triblader-52g"], 4)


def _params(inertia, gravity=0.0):
    mass = MassProperties(mass_kg=0.1, com_b=np.zeros(3), inertia_b=np.asarray(inertia, float))
    return pack_params(GEOMETRY, mass, LinearSection(), Air(0.0, gravity))


def _state(omega_b, q=(1.0, 0.0, 0.0, 0.0), z0=100.0):
    y0 = np.zeros(14)
    y0[2] = z0
    y0[6:10] = np.asarray(q) / np.linalg.norm(q)
    y0[10:13] = omega_b
    return y0


def _momentum_energy(y, inertia):
    q = y[6:10] / np.linalg.norm(y[6:10])
    r = rotation_matrix(*q)
    w = y[10:13]
    return r @ (inertia @ w), 0.5 * w @ inertia @ w


def test_torque_free_body_conserves_momentum_and_energy():
    rot = rotation_matrix(
        *(np.array([0.9, 0.2, -0.3, 0.25]) / np.linalg.norm([0.9, 0.2, -0.3, 0.25]))
    )
    inertia = rot @ np.diag([2.0e-4, 3.1e-4, 4.7e-4]) @ rot.T  # full tensor, off-diagonal terms
    params = _params(inertia)
    y0 = _state([3.0, -5.0, 60.0], q=(0.3, 0.5, -0.1, 0.8))
    sol = integrate_bet(params, y0, 10.0, rtol=1e-12, atol=1e-14, use_events=False)
    assert sol.status == STATUS_T_END
    h0, e0 = _momentum_energy(y0, inertia)
    for y in sol.y[:: max(1, len(sol.t) // 50)]:
        h, e = _momentum_energy(y, inertia)
        assert np.linalg.norm(h - h0) <= 1e-8 * np.linalg.norm(h0)
        assert abs(e - e0) <= 1e-8 * e0
    # and the centre of mass does not move without forces
    assert np.allclose(sol.y[-1, 0:6], y0[0:6], atol=1e-12)


def test_intermediate_axis_flips_and_extreme_axes_do_not():
    inertia = np.diag([1.0e-4, 2.0e-4, 3.0e-4])
    params = _params(inertia)
    spin = 10.0
    mid = integrate_bet(params, _state([1e-3, spin, 1e-3]), 4.0, rtol=1e-10, atol=1e-12,
                        use_events=False)  # fmt: skip
    assert mid.y[:, 11].min() < -0.9 * spin  # ω_y reverses: the racket flips
    for axis in (10, 12):
        w0 = np.full(3, 1e-3)
        w0[axis - 10] = spin
        sol = integrate_bet(params, _state(w0), 4.0, rtol=1e-10, atol=1e-12, use_events=False)
        assert sol.y[:, axis].min() > 0.99 * spin


def test_non_spinning_body_falls_at_g():
    g = 9.81
    params = _params(np.diag([1e-4, 1e-4, 2e-4]), gravity=g)
    y0 = _state([0.0, 0.0, 0.0], z0=50.0)
    sol = integrate_bet(params, y0, 3.0, rtol=1e-10, atol=1e-12)
    assert sol.status == STATUS_T_END
    assert np.allclose(sol.y[:, 2], 50.0 - 0.5 * g * sol.t**2, rtol=0, atol=1e-9)
    assert np.allclose(sol.y[:, 5], -g * sol.t, rtol=0, atol=1e-9)
    assert math.isclose(sol.y[-1, 6], 1.0)
