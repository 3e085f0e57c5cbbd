"""The paper group's averaged 6-DOF model (ported in :mod:`peer_foss`) against boomsim.

Identical inputs throughout: the group's 97.8 g tri-blader (R 0.208 m, C 0.04 m, their inertia
tensor) and linear section (Cl0± = ±0.617, Clα± 5.3/rad, so k0 = −1 and kα = +1 in boomsim's
disk-normal convention; Cd0 0.01526), flown by boomsim's 6-DOF model with the physics the peer
also has: no induced inflow, no finite span, no in-plane lift (``shared``). Each test says which
assertion is an **oracle** (the two models must agree, because they share the physics) and which
a **regression pin** (a documented difference, pinned near its measured size so that a change
in either model shows). docs/validation.md, "The paper group's averaged model", explains each.
"""

from __future__ import annotations

import math

import numpy as np
import peer_foss as peer
import pytest
from scipy.spatial.transform import Rotation

from boomsim.aero.averaged import averaged_coefficients, drag_scalar
from boomsim.config import config_from_dict, default_config, override
from boomsim.geometry.planform import preset_table
from boomsim.models.bet.dynamics import integrate_bet
from boomsim.models.bet.model import initial_state_of, params_of
from boomsim.studies.validation import release_loads

BOOM = peer.Boomerang()
FOIL = BOOM.foil
#: boomsim's blade area N·R·C over the peer's quoted area A (0.0249 m²): the peer's loads are
#: scaled by it where both are compared on the same planform.
AREA = BOOM.blades * BOOM.radius_m * BOOM.chord_m / BOOM.area_m2
BOTH = peer.Changes(rotor_force=True, precession_damping=True)


def foss_config(throw: peer.Throw, in_plane_lift: bool = False):
    """boomsim's 6-DOF model on the peer's boomerang, section and release (``shared``)."""
    theta0 = peer.initial_state(throw)[7]  # the normal's elevation: boomsim's θ is 90° − it
    changes = {
        "model.name": "bet",
        "section.mode": "constants",
        "section.cl0_plus": FOIL.cl0p,
        "section.cla_plus_per_rad": FOIL.clap,
        "section.k0": FOIL.cl0m / FOIL.cl0p,
        "section.k_alpha": FOIL.clam / FOIL.clap,
        "section.cd0": FOIL.cd0p,
        "section.in_plane_lift": in_plane_lift,
        "model.induced_inflow": False,
        "model.inflow_gradient": False,
        "model.finite_span": False,
        "model.spanwise_couple": False,
        "throw.speed_mps": throw.speed_mps,
        "throw.spin_hz": throw.spin_radps / (2 * math.pi),
        "throw.launch_angle_deg": 90.0 - math.degrees(theta0),
        "throw.elevation_deg": math.degrees(throw.elevation_rad),
        "throw.disc_aoa_deg": math.degrees(throw.alpha_rad),
        "throw.release_height_m": throw.height_m,
    }
    data = override(default_config(), changes).to_dict()
    table = preset_table("triblader-98g")
    table["mass_kg"] = BOOM.mass_kg
    i1, i2, i3 = BOOM.inertia
    table["inertia_kgm2"] = [[i1, 0.0, 0.0], [0.0, i2, 0.0], [0.0, 0.0, i3]]
    data["boomerang"] = table
    return config_from_dict(data)


def boomsim_state(y: np.ndarray) -> np.ndarray:
    """The peer's state (Euler angles of :func:`peer_foss.tbi`, body rates) as boomsim's."""
    quat = Rotation.from_matrix(np.array(peer.tbi(*y[6:9]))).as_quat()  # (x, y, z, w)
    state = np.zeros(14)
    state[0:6] = y[0:6]
    state[6], state[7:10] = quat[3], quat[:3]
    state[10:13] = y[9:12]
    return state


def disc_axes(loads):
    """X (backward along the in-plane velocity) and Y = Z × X in the body frame."""
    v = loads.velocity_b
    x_b = -np.array([v[0], v[1], 0.0]) / math.hypot(v[0], v[1])
    return x_b, np.cross((0.0, 0.0, 1.0), x_b)


def with_alpha(throw: peer.Throw, alpha_deg: float) -> peer.Throw:
    return peer.Throw(
        throw.speed_mps, throw.spin_radps, throw.elevation_rad, throw.layover_rad,
        math.radians(alpha_deg), throw.height_m,
    )  # fmt: skip


def test_matlab_branches_beyond_one():
    """Oracle: MATLAB's documented values acos(2) = 0 + 1.3170i, asin(2) = 1.5708 − 1.3170i."""
    assert peer._acos(2.0) == pytest.approx(1.3169578969248166j, abs=1e-15)
    assert peer._asin(2.0) == pytest.approx(math.pi / 2 - 1.3169578969248166j, abs=1e-15)
    assert peer._acos(0.3) == pytest.approx(math.acos(0.3), abs=1e-16)


def test_port_step_is_converged():
    """Regression pin of the port's one departure, its RK4 step (1e-3 s, the MATLAB's 1e-4 s):
    over the first 0.5 s the track moves by under 1e-6 m when the step is halved (measured
    2.3e-7 m; over the whole flights 5.5e-6 m and 6.7e-5 m against 1e-4 s)."""
    throw = peer.THROWS["12 m/s"]
    a = peer.fly(throw, dt=1e-3, tmax=0.5)
    b = peer.fly(throw, dt=5e-4, tmax=0.5)
    assert np.max(np.abs(a.state[-1, :3] - b.state[-1, :3])) < 1e-6


@pytest.mark.parametrize("chi", [0.1, 0.3, 0.6, 0.9, 1.307, 1.538, 2.0])
def test_peer_coefficients_are_the_papers_closed_forms(chi):
    """Oracle: the peer's boomerangCoefs.m and boomsim.aero.averaged implement the paper's
    Eqs 6–14 (and boomsim's drag and spin-down averages): lift, rolling and pitching moment
    coefficients at α = 0 and 0.1 rad, C_D and C_Q of the profile drag, agree to 5e-14
    (measured ≤ 1.1e-15, also beyond χ = 1, where both keep the real part and boomsim the
    series below χ = 0.2)."""
    c = averaged_coefficients(chi, FOIL.cl0m / FOIL.cl0p, FOIL.clam / FOIL.clap)
    for alpha in (0.0, 0.1):
        cl, _, cmx, cmy, _ = peer.coefficients(chi, alpha, FOIL)
        assert cl == pytest.approx(FOIL.cl0p * c.cl0 + FOIL.clap * c.cla * alpha, abs=5e-14)
        assert cmx == pytest.approx(FOIL.cl0p * c.cmx0 + FOIL.clap * c.cmxa * alpha, abs=5e-14)
        assert cmy == pytest.approx(FOIL.cl0p * c.cmy0 + FOIL.clap * c.cmya * alpha, abs=5e-14)
    unit = peer.Foil(cd0p=1.0, cd0m=1.0)  # at α = 0 the drag slope drops out
    _, c_drag, _, _, c_spin = peer.coefficients(chi, 0.0, unit)
    assert (c_drag, c_spin) == pytest.approx(drag_scalar(chi), abs=5e-14)


def test_peer_doubles_its_drag_and_spin_torque():
    """Regression pin of a documented difference: boomerangTrajectory2.m multiplies the drag
    and the spin-down torque by 2 (``D = 2*.5*rho*Vw^2*A*CD``, ``Mz = 2*...``) and adds a drag
    slope ``CDα·C_Dα·α`` that the element sum does not have; at α = 0 the peer's loads are
    exactly twice the profile drag of its own Cd0 (to 1e-12)."""
    y = peer.initial_state(with_alpha(peer.THROWS["12 m/s"], 0.0))
    f = peer.loads(y)
    c_drag, c_spin = drag_scalar(f.chi)
    q_area = 0.5 * peer.RHO * 12.0**2 * BOOM.area_m2
    assert f.drag_n / (q_area * FOIL.cd0p * c_drag) == pytest.approx(2.0, rel=1e-12)
    assert f.spin_torque_nm / (q_area * BOOM.radius_m * FOIL.cd0p * c_spin) == pytest.approx(
        2.0, rel=1e-12
    )
    tilted = peer.loads(peer.initial_state(with_alpha(peer.THROWS["12 m/s"], 8.0)))
    assert tilted.drag_n > 1.2 * f.drag_n  # the CDα term (measured 1.57)


#: Largest relative difference of the element sum (boomsim, shared physics) from the peer's
#: averaged normal force and moments, by disc incidence: measured 3e-4, 3e-3 and 1.1e-2 (it
#: grows as α²: the element sum's in-plane speed is V·cos α and its incidence sin α, the
#: averaged model's V and α); the tolerances are 1.5 times those.
SHARED_RTOL = {1.0: 5e-4, 4.0: 5e-3, 8.0: 1.7e-2}


@pytest.mark.parametrize("alpha_deg", sorted(SHARED_RTOL))
@pytest.mark.parametrize("throw_name", sorted(peer.THROWS))
def test_element_sum_matches_the_peer_where_the_physics_is_shared(throw_name, alpha_deg):
    """Oracle: at the release state of the peer's throw (disc incidence 1°, 4°, 8°), boomsim's
    element sum averaged over the spin phase (shared physics) and the peer's closed forms give
    the same normal force, rolling and pitching moment (within SHARED_RTOL), and, once the
    peer's factor 2 and drag slope are taken out, the same in-plane profile drag and spin-down
    torque (within SHARED_RTOL as well)."""
    throw = with_alpha(peer.THROWS[throw_name], alpha_deg)
    r = release_loads(foss_config(throw))
    x_b, y_b = disc_axes(r)
    f = peer.loads(peer.initial_state(throw))
    tol = SHARED_RTOL[alpha_deg]
    assert r.force_b[2] == pytest.approx(f.lift_n * AREA, rel=tol)
    assert r.moment_b @ x_b == pytest.approx(f.roll_nm * AREA, rel=tol)
    assert r.moment_b @ y_b == pytest.approx(f.pitch_nm * AREA, rel=tol)
    _, c_drag, _, _, c_spin = peer.coefficients(f.chi, 0.0, peer.Foil(cd0p=1.0, cd0m=1.0))
    q_area = 0.5 * peer.RHO * throw.speed_mps**2 * BOOM.area_m2 * AREA * FOIL.cd0p
    assert r.force_b @ x_b == pytest.approx(q_area * c_drag, rel=tol)
    assert -r.moment_b[2] == pytest.approx(q_area * BOOM.radius_m * c_spin, rel=tol)


#: boomsim's drag (−F·v̂, with its linear section's in-plane lift) over the peer's D, at the
#: 12 m/s throw's release with disc incidence 1°, 4°, 8°: measured 0.762, 1.624, 2.883.
ROTOR_DRAG_RATIO = {1.0: 0.762, 4.0: 1.624, 8.0: 2.883}


def test_rotor_force_the_peer_leaves_out():
    """Regression pin of a documented difference: the peer turns its lift ⟂ V and adds a drag
    along −V, where the element sum's normal force stays along the disc normal (its rearward
    part L·sin α is drag) and the in-plane force of the rotor (the H force, here with the
    in-plane lift) acts in the disc plane. boomsim's drag over the peer's is pinned to 2 %.
    Oracle beside it: without in-plane lift, boomsim's drag is the tilt of its normal force
    plus its profile drag, −F·v̂ = F_z·sin α + F_X·cos α, to rounding."""
    for alpha_deg, ratio in ROTOR_DRAG_RATIO.items():
        throw = with_alpha(peer.THROWS["12 m/s"], alpha_deg)
        f = peer.loads(peer.initial_state(throw))
        r = release_loads(foss_config(throw, in_plane_lift=True))
        v_hat = r.velocity_b / np.linalg.norm(r.velocity_b)
        assert -r.force_b @ v_hat / (f.drag_n * AREA) == pytest.approx(ratio, rel=0.02)
        shared = release_loads(foss_config(throw))
        x_b, _ = disc_axes(shared)
        alpha = math.asin(-v_hat[2])  # air from below
        tilt = shared.force_b[2] * math.sin(alpha) + shared.force_b @ x_b * math.cos(alpha)
        assert -shared.force_b @ v_hat == pytest.approx(tilt, rel=1e-9)


#: The precession damping at the peer's own states: boomsim's moment about Y from the disc's
#: transverse rates over the peer's pitching moment M_Y there (throw, time [s]): measured.
DAMPING_OVER_LAYOVER = {
    ("12 m/s", 0.5): -0.739,
    ("12 m/s", 1.0): -0.660,
    ("17 m/s", 0.5): -1.206,
    ("17 m/s", 1.0): -0.820,
}


@pytest.mark.parametrize("throw_name", sorted(peer.THROWS))
def test_precession_damping_the_peer_leaves_out(throw_name):
    """At the peer's states 0.5 s and 1 s into its flight:

    * oracle: boomsim's element sum with the disc's transverse rates set to zero gives the
      peer's pitching moment (shared physics; within 0.6 %, measured ≤ 0.4 %);
    * regression pin: the transverse rates (the precession, 0.9–1.8 rad/s) draw from the lift
      slope a moment about Y of −0.66 to −1.21 times the peer's layover moment M_Y, which the
      averaged model, whose loads depend on V, χ and α only, does not have (pinned to 3 %);
    * oracle for the factorial's damping model (:class:`peer_foss.Changes`): the closed form
      ``K·|ω_t|``, ``K = N·ρ·C·Clα·ω·R⁴/16``, is within 4 % of the element sum's (measured
      ≤ 2.6 %).
    """
    throw = peer.THROWS[throw_name]
    flight = peer.fly(throw, tmax=1.0)
    config = foss_config(throw)
    for t in (0.5, 1.0):
        y = flight.state[round(t / 1e-3)]
        state = boomsim_state(y)
        with_rates = release_loads(config, state=state)
        state[10:12] = 0.0
        without = release_loads(config, state=state)
        _, y_b = disc_axes(without)
        f = peer.loads(y)
        assert without.moment_b @ y_b == pytest.approx(f.pitch_nm * AREA, rel=1e-2)
        damping = with_rates.moment_b - without.moment_b
        assert damping @ y_b / (f.pitch_nm * AREA) == pytest.approx(
            DAMPING_OVER_LAYOVER[throw_name, t], rel=0.03
        )
        k = BOOM.blades * peer.RHO * BOOM.chord_m * FOIL.clap * y[11] * BOOM.radius_m**4 / 16
        assert k * math.hypot(y[9], y[10]) == pytest.approx(np.hypot(*damping[:2]), rel=0.04)


def boomsim_track(throw: peer.Throw, tmax: float = 5.0):
    """boomsim's flight (shared physics) on the peer's 1 ms grid, until it first passes z < 0
    as the peer's loop does (no return event: the peer has none)."""
    config = foss_config(throw)
    sol = integrate_bet(params_of(config), initial_state_of(config), tmax, use_events=False,
                        dt_out=1e-3)  # fmt: skip
    below = np.nonzero(sol.y[:, 2] < 0)[0]
    n = below[0] + 1 if below.size else len(sol.t)
    return sol.t[:n], sol.y[:n]


@pytest.fixture(scope="module")
def flights():
    out = {}
    for name, throw in peer.THROWS.items():
        out[name] = (
            peer.fly(throw),
            peer.fly(throw, changes=BOTH, tmax=1.5),
            boomsim_track(throw),
        )
    return out


def test_peer_flights_as_published(flights):
    """Regression pins of the port's flights (the MATLAB model as it is): 12 m/s lands after
    3.764 s, closest to the thrower (after 1 s) 4.77 m; 17 m/s is still airborne at the MATLAB's
    5 s limit, closest 5.42 m; both reach 13.8 m and 21.1 m out."""
    slow, fast = flights["12 m/s"][0], flights["17 m/s"][0]
    assert slow.flight_time_s == pytest.approx(3.764, abs=0.01)
    assert slow.closest_return_m() == pytest.approx(4.77, abs=0.05)
    assert slow.max_range_m() == pytest.approx(13.78, abs=0.05)
    assert fast.flight_time_s == pytest.approx(5.0, abs=1e-9) and fast.state[-1, 2] > 5.0
    assert fast.closest_return_m() == pytest.approx(5.42, abs=0.05)
    assert fast.max_range_m() == pytest.approx(21.06, abs=0.05)


def test_the_two_left_out_loads_explain_the_flights(flights):
    """The factorial on identical inputs.

    * Regression pins: boomsim (shared physics) lands the 12 m/s throw after 1.36 s (the peer
      3.76 s) and flies the 17 m/s throw the 5 s; at 1 s the MATLAB peer is 0.35 m and 0.58 m
      from boomsim's track.
    * Oracle: with the two loads it leaves out put in (:data:`BOTH`: the rotor's force
      directions and the precession damping), the peer follows boomsim: within 0.12 m and 0.17 m
      at 1 s (measured 0.074 m and 0.112 m, a fifth of the gap), and the 12 m/s throw lands
      within 0.1 s of boomsim's (measured 1.401 against 1.359 s).
    """
    gaps = {}
    for name, (matlab, both, (t_b, y_b)) in flights.items():
        k = 1000  # 1 s on the 1 ms grid
        assert t_b[k] == pytest.approx(1.0, abs=1e-9)
        gaps[name] = (
            float(np.linalg.norm(matlab.state[k, :3] - y_b[k, :3])),
            float(np.linalg.norm(both.state[k, :3] - y_b[k, :3])),
        )
    assert flights["12 m/s"][2][0][-1] == pytest.approx(1.359, abs=0.02)
    assert flights["17 m/s"][2][0][-1] == pytest.approx(5.0, abs=1e-9)
    assert gaps["12 m/s"][0] == pytest.approx(0.35, abs=0.05)
    assert gaps["17 m/s"][0] == pytest.approx(0.575, abs=0.06)
    assert gaps["12 m/s"][1] < 0.12 and gaps["17 m/s"][1] < 0.17
    landed = flights["12 m/s"][1]  # flown to 1.5 s: it lands before
    assert landed.flight_time_s == pytest.approx(flights["12 m/s"][2][0][-1], abs=0.1)
