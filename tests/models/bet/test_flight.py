"""Whole flights of the 6-DOF BET model: symmetry, convergence, wind, events, the default throw."""

import math

import numpy as np
import pytest

from boomsim.models.bet import (
    PRESETS,
    Air,
    BetOptions,
    LinearSection,
    TabulatedSection,
    Wind,
    discretize,
    initial_state,
    integrate_bet,
    kernel,
    mass_properties,
    mirror_state,
    pack_params,
)
from boomsim.numerics.dopri5 import STATUS_FAILED, STATUS_T_END

SPIN = 2 * math.pi * 10.0
THETA = math.radians(75.0)
PAPER = LinearSection(cl0_plus=0.38, cla_plus_per_rad=5.0, k0=-1.0, ka=-1.0, cd0=0.01)


def _flat_plate() -> TabulatedSection:
    """Synthetic thin flat plate over −180…180°: cl = 2π·sin a·cos a, cd = 0.02 + 1.8·sin²a."""
    a = np.radians(np.linspace(-180.0, 180.0, 361))
    cl = 2 * np.pi * np.sin(a) * np.cos(a)
    cd = 0.02 + 1.8 * np.sin(a) ** 2
    return TabulatedSection(a, cl, cd, a, cl, cd)


def _params(name="paper-typical", section=PAPER, n=20, averaged=True, **kw):
    planform = PRESETS[name]
    mass = mass_properties(planform)
    return pack_params(discretize(planform, n), mass.spin_averaged() if averaged else mass,
                       section, **kw)  # fmt: skip


def test_default_throw_full_tensor_integrates_without_numerical_failure():
    # Paper-typical straight stick with its full inertia tensor, k0 = kα = −1, events off: it
    # tumbles (docs/bet.md) and its kα = −1 reversed flow anti-damps the roll about the stick's
    # own axis (I_x = m·C²/12), so some of these runs diverge under either error norm (measured:
    # 2 of 15 with scipy's component norm, 4 of 15 with the vector norm). The integrator must
    # then say so: each run reaches t_end with a finite state, or stops with STATUS_FAILED —
    # never a NaN passed on as a result, never max_steps.
    params = _params(averaged=False)
    finished = 0
    for hz, theta_deg in ((8, 75), (10, 70), (10, 80), (12, 75)):
        y0 = initial_state(20.0, 2 * math.pi * hz, math.radians(theta_deg), 0.0, 1.5)
        sol = integrate_bet(params, y0, 1.0, use_events=False)
        assert sol.status in (STATUS_T_END, STATUS_FAILED)
        if sol.status == STATUS_T_END:
            finished += 1
            assert sol.t[-1] == 1.0 and np.all(np.isfinite(sol.y))
            assert np.max(np.abs(np.linalg.norm(sol.y[:, 6:10], axis=1) - 1.0)) < 1e-4
    assert finished >= 3  # regression pin: 4 of these 4 finish today


PHYSICAL = LinearSection(cl0_plus=0.38, cla_plus_per_rad=5.0, k0=-1.0, ka=1.0, cd0=0.01)


@pytest.mark.parametrize("section", [PHYSICAL, _flat_plate()], ids=["linear-ka+1", "flat-plate"])
def test_default_throw_stays_up_for_one_second(section):
    # Spin-averaged inertia (the paper's disc); kα = −1 removes much of the aerodynamic damping of
    # the 2/rev-driven nutation of a two-bladed rotor and the disc tumbles (docs/bet.md).
    params = _params(section=section)
    y0 = initial_state(20.0, SPIN, THETA, 0.0, 1.8, elevation_rad=math.radians(12.0))
    sol = integrate_bet(params, y0, 1.0)
    assert sol.status == STATUS_T_END, sol.message
    assert np.all(np.isfinite(sol.y))
    assert sol.y[-1, 13] > 0.1  # a right-handed throw turns left (counter-clockwise)
    assert sol.y[-1, 1] > 0.0


def test_mirrored_planform_flies_the_mirrored_trajectory():
    right = PRESETS["azuma-120"]
    y0 = initial_state(
        25.0, SPIN, math.radians(70.0), 0.3, 1.5, elevation_rad=0.1, spin_phase_rad=0.7
    )
    sols = []
    for planform, start in ((right, y0), (right.mirrored(), mirror_state(y0))):
        params = pack_params(discretize(planform, 10), mass_properties(planform), _flat_plate())
        sols.append(integrate_bet(params, start, 0.6, rtol=1e-10, atol=1e-12, use_events=False))
    a, b = sols
    assert a.status == b.status == STATUS_T_END
    assert np.allclose(mirror_state(b.y[-1]), a.y[-1], rtol=1e-7, atol=1e-8)
    assert abs(a.y[-1, 1]) > 0.1  # the flight is not trivially symmetric


def test_trajectory_converges_as_rtol_shrinks():
    # A physical section (kα = +1): with kα = −1 the disc tumbles and neighbouring trajectories
    # diverge, which measures the chaos, not the integrator. The reference holds every component
    # to rtol (wobble_tolerance 1); the default holds the wobble ω_x, ω_y to 10·rtol
    # (docs/bet.md, "The wobble's tolerance") and converges as well.
    params = _params(section=PHYSICAL)
    y0 = initial_state(20.0, SPIN, THETA, 0.0, 1.8, elevation_rad=0.2)
    ref = integrate_bet(
        params, y0, 1.0, rtol=1e-11, atol=1e-13, use_events=False, wobble_tolerance=1.0
    ).y[-1]
    errors = {}
    for wobble in (1.0, None):
        errors[wobble] = []
        for rtol in (1e-4, 1e-6, 1e-8):
            y = integrate_bet(
                params, y0, 1.0, rtol=rtol, atol=rtol * 1e-2, use_events=False,
                wobble_tolerance=wobble,
            ).y[-1]  # fmt: skip
            errors[wobble].append(np.linalg.norm(y[0:3] - ref[0:3]))
        assert errors[wobble][0] > errors[wobble][1] > errors[wobble][2]
    # measured with the vector error norm (docs/bet.md): 1.1e-2, 1.1e-3, 5.9e-5 m (scipy's
    # component norm: 7.2e-3, 1.4e-4, 2.1e-5 m); the linear section's in-plane lift, blended over
    # the switch band where V_c reverses, is the least smooth term
    assert errors[1.0][1] < 1.2e-3
    assert errors[1.0][2] < 1e-4
    # the default wobble tolerance: 6.3e-3, 3.5e-4, 1.3e-4 m
    assert errors[None][1] < 5e-4
    assert errors[None][2] < 2e-4


def test_constant_wind_is_a_galilean_shift():
    wind = np.array([3.0, -2.0, 0.5])
    y0 = initial_state(20.0, SPIN, THETA, 0.0, 1.8, elevation_rad=0.2)
    still = y0.copy()
    still[3:6] -= wind
    p_wind = _params(wind=Wind(constant_e=tuple(wind)))
    kw = dict(rtol=1e-11, atol=1e-13, use_events=False)
    a = integrate_bet(p_wind, y0, 0.8, **kw).y[-1]
    b = integrate_bet(_params(), still, 0.8, **kw).y[-1]
    assert np.allclose(a[0:3], b[0:3] + wind * 0.8, atol=1e-7)
    assert np.allclose(a[3:6], b[3:6] + wind, atol=1e-7)
    assert np.allclose(a[6:13], b[6:13], atol=1e-7)


def test_power_law_wind_profile():
    params = _params(wind=Wind((1.0, 0.0, 0.0), (0.0, 4.0, 0.0), 10.0, 0.2, 0.5))
    for z, f in ((20.0, 2.0**0.2), (0.1, 0.05**0.2), (10.0, 1.0)):
        assert np.allclose(kernel.wind_e(z, params), (1.0, 4.0 * f, 0.0), rtol=1e-14)


def test_induced_inflow_is_a_momentum_theory_fixed_point():
    options = BetOptions(induced_inflow=True, inflow_iterations=30)
    params = _params(section=_flat_plate(), options=options)
    v = (-15.0, 4.0, -1.0)
    *loads, v_i = kernel.body_loads(params, *v, 0.0, 0.0, SPIN)
    expected = loads[2] / (2 * params.rho * params.disc_area
                           * math.hypot(math.hypot(v[0], v[1]), v[2] + v_i))  # fmt: skip
    assert v_i > 0.0 and v_i == pytest.approx(expected, rel=1e-9)
    off = kernel.body_loads(_params(section=_flat_plate()), *v, 0.0, 0.0, SPIN)
    assert off[6] == 0.0 and loads[2] < off[2]  # the downwash reduces the thrust


def test_events_ground_and_upside_down():
    params = _params(section=_flat_plate(), air=Air(density_kgpm3=0.0))
    sol = integrate_bet(params, initial_state(5.0, SPIN, THETA, 0.0, 2.0), 5.0)
    assert sol.event == "ground" and sol.y[-1, 2] == pytest.approx(0.0, abs=1e-9)
    g = Air().gravity_mps2  # the default gravity, the config's (9.81 m/s²)
    assert sol.t[-1] == pytest.approx(math.sqrt(2 * 2.0 / g), rel=1e-9)  # free fall from 2 m
    y0 = initial_state(20.0, 0.0, THETA, 0.0, 50.0)
    y0[10:13] = (3.0, 0.0, 0.0)  # turn the disc over about its node line
    sol = integrate_bet(params, y0, 5.0)
    assert sol.event == "upside_down"


def test_returned_event_on_a_circle():
    # A gravity-free, aerodynamics-free body cannot turn; give the heading state a head start
    # instead and check that the event waits for the distance minimum.
    params = _params(air=Air(0.0, 0.0))
    y0 = initial_state(10.0, 0.0, THETA, 0.0, 2.0)
    y0[0:2] = (-5.0, 1.0)  # approaching the release point along +x
    y0[13] = math.pi
    sol = integrate_bet(params, y0, 5.0)
    assert sol.event == "returned"
    assert sol.t[-1] == pytest.approx(0.5, rel=1e-9) and sol.y[-1, 0] == pytest.approx(
        0.0, abs=1e-9
    )
