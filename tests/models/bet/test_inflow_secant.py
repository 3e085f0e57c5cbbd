"""The secant inflow solver (``model.inflow_solver = "secant"``, docs/bet.md, "Speed"): two
element sums per load evaluation instead of the fixed point's four.

Oracles: exactness where the loads are linear in the inflow (a linear section without in-plane
lift on flat radial arms, no gradient: the normal velocity, and with it every load, is linear in
``v_0``) against the fixed point iterated to convergence; the error bound on 200 random flight
states of the default aerodynamics, measured against the converged fixed point (largest 2.7 %
of the largest force component, median 3e-4 to 7e-4; the three fixed-point iterations: 7.8 % and
7e-6: the secant is worse in the median and better in the worst case); and a known return that
still comes back, against the same throw flown with the fixed point.

The secant is the default (``model.inflow_solver``), so every reference here sets
``inflow_secant=False`` (or ``"fixed-point"``) itself: a reference taken from the default config
would be the secant compared with itself (the test-quality review found three such).
"""

from __future__ import annotations

import math

import numba
import numpy as np
import pytest

import boomsim
from boomsim import ConfigError, default_config, override, simulate
from boomsim.models.bet import kernel as k
from boomsim.models.bet.model import _params
from boomsim.presets import returning_throw


def _states(n, seed=0):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        speed = rng.uniform(5.0, 30.0)
        alpha = np.radians(rng.uniform(-15.0, 20.0))
        psi = rng.uniform(0.0, 2.0 * np.pi)
        v = (
            speed * np.cos(alpha) * np.cos(psi),
            speed * np.cos(alpha) * np.sin(psi),
            -speed * np.sin(alpha),
        )
        yield (*v, rng.normal(0.0, 2.0), rng.normal(0.0, 2.0), rng.uniform(30.0, 120.0))


def test_secant_is_exact_when_the_loads_are_linear_in_the_inflow():
    config = override(
        default_config(),
        {
            "model.name": "bet",
            "boomerang.preset": "paper-typical",
            "section.mode": "constants",
            "section.in_plane_lift": False,
            "model.inflow_gradient": False,
            "model.finite_span": False,
        },
    )
    base = _params(config)[0]  # (params, geometry, ...)
    converged = base._replace(inflow_iterations=60, inflow_secant=False)
    secant = base._replace(inflow_secant=True)
    assert not converged.inflow_secant and secant.inflow_secant
    for state in _states(20, seed=1):
        ref = np.array(k.body_loads(converged, *state))
        got = np.array(k.body_loads(secant, *state))
        scale = np.abs(ref[:6]).max()
        # measured 1.43e-15 of the largest load, 1.47e-15 of v_i (Newton's root on the line);
        # the default model's nonlinear loads differ by up to 2.7e-2 (next test)
        np.testing.assert_allclose(got[:6], ref[:6], rtol=0, atol=1e-14 * scale)
        assert got[6] == pytest.approx(ref[6], rel=1e-14, abs=1e-15)


@pytest.mark.parametrize("preset", ["azuma-120", "triblader-98g"])
def test_secant_error_on_flight_states_is_bounded(preset):
    config = override(default_config(), {"model.name": "bet", "boomerang.preset": preset})
    base = _params(config)[0]  # (params, geometry, ...)
    converged = base._replace(inflow_iterations=40, inflow_secant=False)
    secant = base._replace(inflow_secant=True)
    assert not converged.inflow_secant and secant.inflow_secant
    errors = []
    for state in _states(200):
        ref = np.array(k.body_loads(converged, *state))
        got = np.array(k.body_loads(secant, *state))
        errors.append(np.abs(got[:3] - ref[:3]).max() / np.abs(ref[:3]).max())
    assert max(errors) < 0.03  # measured 0.0274 (azuma-120), 0.0224 (triblader-98g)
    assert np.median(errors) < 1e-3  # measured 2.9e-4, 6.7e-4


def test_a_known_return_still_comes_back_with_the_secant():
    config = override(default_config(), returning_throw("azuma-120"))
    fixed = simulate(override(config, {"model.inflow_solver": "fixed-point"})).summary()
    secant = simulate(override(config, {"model.inflow_solver": "secant"})).summary()
    assert fixed["returned"] and secant["returned"]
    # measured 0.076 m (the fixed point 0.016 m); the bound is the error budget's 90th
    # percentile of the secant's catch point against the converged inflow (docs/bet.md, "The
    # wobble's tolerance": 0.39 m over 48 thrower's throws)
    assert secant["miss_distance_m"] < 0.4
    # measured 0.057 s apart (7.95 against 8.00 s)
    assert secant["flight_time_s"] == pytest.approx(fixed["flight_time_s"], abs=0.1)


def test_an_unknown_solver_is_refused_by_name():
    with pytest.raises(ConfigError, match="inflow_solver"):
        override(default_config(), {"model.inflow_solver": "newton"})
    assert boomsim.default_config().model.inflow_solver == "secant"


@numba.njit
def _all_steps(loads0, slope, v1, v_par, vz, denom0, n=k.SECANT_ITERATIONS):
    """The secant's scalar steps as first written: all ``SECANT_ITERATIONS`` of them."""
    v = v1
    for _ in range(n):
        speed = math.sqrt(v_par * v_par + (vz + v) ** 2)
        v = (loads0 + slope * v) / (denom0 * max(speed, 1e-3))
    return v


def _secant_lines(params, states):
    """For each state: the secant's thrust line ``(T_0, T', v_1)`` and ``(V_∥, V_⊥, 2ρA)``, as
    the kernel builds them (the element sums at ``v_0 = 0`` and at ``v_1``)."""
    radius = math.sqrt(params.disc_area / math.pi)
    denom0 = 2.0 * params.rho * params.disc_area
    none = (1.0, 0.0)
    for state in states:
        vx, vy, vz, _, _, wz = state
        loads0 = k._element_sum(params, *state, (0.0, 0.0, 0.0, none, none, 1.0))
        v_par = math.sqrt(vx * vx + vy * vy)  # as the kernel: hypot rounds differently
        ex = (-vx / v_par, -vy / v_par)
        ey = (-ex[1], ex[0])
        tip = max(abs(wz) * radius, 1e-6)
        v1 = loads0[2] / (denom0 * max(math.sqrt(v_par * v_par + vz * vz), 1e-3))
        kx, ky = k.inflow_gradient(v_par / tip, (vz + v1) / tip)
        loads1 = k._element_sum(params, *state, (v1, kx, ky, ex, ey, radius))
        slope = (loads1[2] - loads0[2]) / v1
        yield state, (loads0[2], slope, v1, v_par, vz, denom0)


def _triblader():
    config = override(default_config(), {"model.name": "bet", "boomerang.preset": "triblader-98g"})
    return _params(config)[0]


def test_the_fixed_point_stops_at_a_repeated_value_with_the_same_bits():
    """The fall-back scalar steps stop once the arithmetic repeats a value (a fixed point or a
    2-cycle); the result must be the bits that all 30 steps give, on every flight state."""
    cycles = 0
    for _, (t0, slope, v1, v_par, vz, denom0) in _secant_lines(_triblader(), _states(300, 5)):
        want = _all_steps(t0, slope, v1, v_par, vz, denom0)
        got = k._momentum_fixed_point(t0, slope, denom0, v_par, vz, v1)
        assert got == want  # bit for bit
        cycles += want != _all_steps(t0, slope, want, v_par, vz, denom0, 1)
    # states that end on a 2-cycle (or have not settled after 30 steps): the branch is exercised
    assert cycles > 15  # measured 33 of 300


def test_newton_solves_the_momentum_equation_where_the_fixed_point_converges():
    """Newton's root of ``v·2ρA·S(v) = T_0 + T'·v`` (the kernel's inflow, ``body_loads``' last
    value): its residual is at rounding level, and it is the value that the fixed-point steps
    settle on (iterated 2,000 times here), to a few units in the last place."""
    params = _triblader()
    same_bits = 0
    worst = 0.0
    for state, (t0, slope, v1, v_par, vz, denom0) in _secant_lines(params, _states(300, 5)):
        v = k.body_loads(params, *state)[6]
        assert v == k._momentum_root(t0, slope, denom0, v_par, vz, v1)
        speed = math.sqrt(v_par * v_par + (vz + v) ** 2)
        assert v * denom0 * speed - (t0 + slope * v) == pytest.approx(0.0, abs=1e-13 * abs(t0))
        settled = _all_steps(t0, slope, v1, v_par, vz, denom0, 2000)
        worst = max(worst, abs(v - settled) / abs(settled))
        same_bits += v == k._momentum_fixed_point(t0, slope, denom0, v_par, vz, v1)
    assert worst < 2e-15  # measured 5.8e-16 (2.6 units in the last place)
    # Newton's root, not the fixed point's: in some states the last bits differ (measured: 182
    # of 300 with the 30 steps' bits, the rest within 3 ulp); all 300 equal would mean no Newton
    assert same_bits < 250


def test_newton_falls_back_to_the_fixed_point_outside_its_conditions():
    """Where Newton's conditions fail the result is the fixed point's, as before Newton: ``S``
    under 1e-3 m/s; a derivative ``G'`` ≤ 0 at ``v_1``; and a root Newton converges to that
    repels the fixed-point map (``|φ'| ≥ 1``), which the fixed-point steps never settle on."""
    cases = [
        (1e-9, 0.0, 1.0, 0.0, 0.0, 1e-6),  # S(v) under 1e-3 m/s
        (1.0, 10.0, 1.0, 0.5, 0.0, 0.5),  # G'(v_1) < 0
        (1.0, -5.0, 1.0, 1.0, 0.0, 1.0),  # root v ≈ 0.166 with φ' ≈ −5
    ]
    for t0, slope, denom0, v_par, vz, v1 in cases:
        want = k._momentum_fixed_point(t0, slope, denom0, v_par, vz, v1)
        assert k._momentum_root(t0, slope, denom0, v_par, vz, v1) == want
    # the repelling root is a root, and not the fixed point's answer
    t0, slope, denom0, v_par, vz, v1 = cases[2]
    v = 0.166
    for _ in range(50):  # Newton by hand
        speed = math.sqrt(v_par**2 + v**2)
        v -= (v * speed - t0 - slope * v) / (speed + v * v / speed - slope)
    assert abs(k._momentum_fixed_point(t0, slope, denom0, v_par, vz, v1) - v) > 0.01
