"""The paper's level-flight model (Eqs 21–27): what it must show (issue 4).

Oracles: the analytic circle of radius V²/(g·tanθ) (Eqs 22–24 with constant θ), the trim values
of docs/paper-equations.md, mirror symmetry, the paper's reported layover (75° → ~55°), tolerance
refinement.
"""

import math
import warnings

import numpy as np
import pytest

from boomsim import default_config, override, simulate
from boomsim.models.paper.model import MisalignmentWarning, trim_cl0

CIRCLE = {"model.pitching_moment_scale": 0.0, "model.drag": False}


def fly(changes=None):
    return simulate(override(default_config(), changes or {}))


def test_trim_values_of_the_notes():
    """Cl0+ ≈ 0.38 for the typical boomerang with k0 = −1, ≈ 0.60 with k0 = +1.

    Oracle: the values docs/paper-equations.md gives for its trim condition.
    """
    assert trim_cl0(default_config()) == pytest.approx(0.38, abs=0.005)
    plus = override(default_config(), {"section.k0": 1.0, "section.k_alpha": 1.0})
    assert trim_cl0(plus) == pytest.approx(0.60, abs=0.01)


def test_trimmed_flight_without_pitching_moment_is_the_analytic_circle():
    """At rtol 1e-8 the path is the circle to 1e-7; at the default 1e-6 to 1e-4 m. The bounds
    sit 2–8 times above the errors measured at rtol 1e-8 (in the comments)."""
    default = fly(CIRCLE)
    r0 = default.config.throw.speed_mps**2 / (
        default.config.air.gravity_mps2 * math.tan(default.config.throw.theta_rad)
    )
    off = np.hypot(default.series["x_m"], default.series["y_m"] - r0) - r0
    assert default.returned and np.max(np.abs(off)) < 1e-4
    flight = fly({**CIRCLE, "solver.rtol": 1e-8, "solver.atol": 1e-10})
    s = flight.series
    cfg = flight.config
    radius = cfg.throw.speed_mps**2 / (cfg.air.gravity_mps2 * math.tan(cfg.throw.theta_rad))
    assert flight.returned
    np.testing.assert_allclose(s["theta_deg"], 75.0, rtol=0, atol=1e-7)
    np.testing.assert_allclose(s["speed_mps"], 20.0, rtol=1e-12)
    dist_from_centre = np.hypot(s["x_m"], s["y_m"] - radius)
    np.testing.assert_allclose(dist_from_centre, radius, rtol=1e-7)
    summary = flight.summary()
    assert summary["miss_distance_m"] < 1e-7  # measured 2.4e-8 m
    # measured 5.7e-9 and 3.8e-10 relative
    assert summary["flight_time_s"] == pytest.approx(2 * math.pi * radius / 20.0, rel=3e-8)
    assert summary["max_misalignment_deg"] < 1e-6
    assert summary["y_max_m"] == pytest.approx(2 * radius, rel=3e-9)


def test_untrimmed_launch_reports_and_warns_about_misalignment():
    changes = {**CIRCLE, "model.trim": False, "section.cl0_plus": 0.6}
    with pytest.warns(MisalignmentWarning, match="misalignment_warn_deg"):
        flight = fly({**changes, "model.misalignment_warn_deg": 5.0})
    assert flight.summary()["max_misalignment_deg"] > 5.0
    assert flight.warnings
    assert flight.summary()["cl0_plus_used"] == 0.6


@pytest.mark.parametrize("spin_hz", [0.1, 0.5])
def test_a_throw_without_spin_says_where_the_level_flight_model_stopped_holding(spin_hz):
    """A fraction of a rev/s: the precession runs away from the heading, the lift of Eq. 21
    (set to carry the weight) pushes along the flight, and the speed grows until the integrator
    fails. Oracle: without wind and at a constant height, a boomerang cannot fly faster than it
    was thrown, so the speed over the release speed is the model's breakdown; the message says
    so, with the numbers of the series, instead of the integrator's alone."""
    with pytest.warns(MisalignmentWarning):
        flight = fly({"throw.spin_hz": spin_hz})
    speed = flight.series["speed_mps"]
    assert flight.status == "solver_failure"
    assert max(speed) > 5 * speed[0]  # measured: 20 → 200–319 m/s
    assert flight.message.startswith("The integrator failed")
    assert "the level-flight model no longer holds" in flight.message
    assert "had drifted more than 30° apart from t = " in flight.message
    assert f"from {speed[0]:.3g} to {max(speed):.3g} m/s" in flight.message


def test_a_return_past_the_misalignment_bound_keeps_its_message():
    """Only an integration stopped past the bound says the model stopped holding: a return
    whose misalignment passed a 5° bound is still said as a return."""
    changes = {**CIRCLE, "model.trim": False, "section.cl0_plus": 0.6}
    with pytest.warns(MisalignmentWarning):
        flight = fly({**changes, "model.misalignment_warn_deg": 5.0})
    assert flight.status == "returned"
    assert "level-flight model" not in flight.message


def test_pitching_moment_lays_the_disc_over_about_twenty_degrees():
    """Paper Fig. 22: 75° at launch to about 55° at the return with M_Y (×1)."""
    literal = fly({"model.drag": False}).summary()
    assert literal["returned"]
    assert 48.0 < literal["theta_return_deg"] < 58.0
    default = fly().summary()
    assert default["returned"]
    assert 48.0 < default["theta_return_deg"] < 58.0


def test_double_pitching_moment_lays_over_more():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", MisalignmentWarning)
        double = fly({"model.drag": False, "model.pitching_moment_scale": 2.0}).summary()
    single = fly({"model.drag": False}).summary()
    assert double["theta_return_deg"] < single["theta_return_deg"] - 10.0


def test_pitching_moment_makes_the_tear_drop_reach_farther_out():
    """Paper Fig. 23: with M_Y the path is shifted toward +x (farther out, shorter behind)."""
    circle = fly(CIRCLE).summary()
    tear = fly({"model.drag": False}).summary()
    assert tear["x_max_m"] > circle["x_max_m"] + 0.5
    assert tear["x_min_m"] > circle["x_min_m"] + 0.5


@pytest.mark.parametrize("heading", [0.0, 30.0])
def test_left_handed_throw_is_the_mirror_image(heading):
    right = fly({"throw.heading_deg": heading})
    left = fly({"throw.heading_deg": -heading, "throw.handedness": "left"})
    np.testing.assert_allclose(left.series["x_m"], right.series["x_m"], atol=1e-12)
    np.testing.assert_allclose(left.series["y_m"], -right.series["y_m"], atol=1e-12)
    np.testing.assert_allclose(left.series["theta_deg"], right.series["theta_deg"], atol=1e-12)
    # earth-frame angles mirror too: heading and precession change sign
    np.testing.assert_allclose(left.series["heading_deg"], -right.series["heading_deg"], atol=1e-9)
    np.testing.assert_allclose(left.series["phi_deg"], -right.series["phi_deg"], atol=1e-9)
    assert left.summary()["y_min_m"] == pytest.approx(-right.summary()["y_max_m"])


def test_heading_rotates_the_throw_but_not_the_throw_frame_summary():
    a = fly().summary()
    b = fly({"throw.heading_deg": 40.0}).summary()
    # measured at most 3.1e-11 (s and m) and 4.2e-7° (the layover at the return, where θ moves
    # fastest): a rotation of the frame only, the integrator's steps differ in their last bits
    for key in ("flight_time_s", "miss_distance_m", "x_max_m", "y_max_m"):
        assert b[key] == pytest.approx(a[key], rel=0, abs=1e-9)
    assert b["theta_return_deg"] == pytest.approx(a["theta_return_deg"], rel=0, abs=2e-6)


def test_tolerance_refinement_converges():
    """Errors of the return point against a tight reference shrink with rtol."""
    ref = fly({"solver.rtol": 1e-12, "solver.atol": 1e-13}).summary()
    errors = []
    for rtol in (1e-5, 1e-7, 1e-9):
        s = fly({"solver.rtol": rtol, "solver.atol": rtol * 1e-2}).summary()
        errors.append(
            abs(s["flight_time_s"] - ref["flight_time_s"])
            + abs(s["theta_return_deg"] - ref["theta_return_deg"])
        )
    assert errors[2] < errors[1] < errors[0]
    assert errors[2] < 3e-8  # measured 4.9e-5, 2.4e-6, 6.6e-9


def test_default_tolerance_is_far_below_what_a_throw_can_resolve():
    """The default rtol 1e-6 / atol 1e-8 against rtol 1e-12, over the central part of Table 1
    (15–30 m/s, 5–15 Hz, 45–85°).

    Random throws (speed, spin, launch angle, k0, pitching-moment scale up to ×2, where some no
    longer return). Both tolerances must agree on which throws return, and every returning
    one's summary must agree within 5–15 times the worst difference measured over 1,200 such
    throws (miss 7.3e-8 m, catch point 1.1e-5 m, flight time 1.4e-6 s, θ 1.8e-4°).
    """
    from boomsim.studies._engine import case_rows

    rng = np.random.default_rng(7)
    n = 30
    changes = [
        {
            "throw.speed_mps": float(rng.uniform(15.0, 30.0)),
            "throw.spin_hz": float(rng.uniform(5.0, 15.0)),
            "throw.launch_angle_deg": float(rng.uniform(45.0, 85.0)),
            "section.k0": float(rng.uniform(-1.0, 1.0)),
            "model.pitching_moment_scale": float(rng.uniform(0.0, 2.0)),
        }
        for _ in range(n)
    ]
    default = case_rows(default_config(), changes)
    tight = override(default_config(), {"solver.rtol": 1e-12, "solver.atol": 1e-14})
    ref = case_rows(tight, changes, parallel=True)
    assert [a["returned"] for a in default] == [b["returned"] for b in ref]
    both = [(a, b) for a, b in zip(default, ref, strict=True) if a["returned"]]
    assert 20 <= len(both) < n  # mostly returning, not all
    bounds = {
        "miss_distance_m": 1e-6,
        "x_return_m": 5e-5,
        "y_return_m": 5e-5,
        "flight_time_s": 1e-5,
        "theta_return_deg": 2e-3,
        "speed_return_mps": 2e-5,
        "max_range_m": 1e-7,
        "max_misalignment_deg": 1e-2,
    }
    for key, bound in bounds.items():
        worst = max(abs(a[key] - b[key]) for a, b in both)
        assert worst < bound, (key, worst)


def test_drag_slows_the_boomerang_and_its_spin():
    s = fly().summary()
    assert s["speed_return_mps"] < 20.0
    assert s["spin_return_hz"] < 10.0
    literal = fly({"model.drag": False})
    assert literal.series["spin_hz"][-1] == pytest.approx(10.0, rel=1e-12)


def test_paper_model_needs_a_tilted_disc():
    with pytest.raises(ValueError, match="launch_angle_deg"):
        fly({"throw.launch_angle_deg": 90.0})


def test_inputs_only_the_6dof_model_uses_are_flagged():
    from boomsim.models.paper.model import IgnoredInputWarning

    with pytest.warns(IgnoredInputWarning, match="air.wind_mps"):
        flight = fly({"air.wind_mps": [3.0, 0.0, 0.0]})
    assert any("ignores" in w for w in flight.warnings)


def _wobble(y0, p, seconds=1.5):
    """Largest deviation of θ̇ from a smooth (degree-8) fit: the nutation amplitude [rad/s]."""
    from boomsim.models.paper import driver as paper_flight
    from boomsim.models.paper import rhs as kp

    t, y, *_ = paper_flight.fly(y0, p, seconds, 1e-11, 1e-13, 10_000_000, 1e-3)
    keep = t < seconds - 1e-9  # the flight continues: drop the final sample
    t, theta_dot = t[keep], y[keep, kp.S_THETA_DOT]
    fit = np.polynomial.Chebyshev.fit(t, theta_dot, 8)
    return float(np.max(np.abs(theta_dot - fit(t))))


def test_release_on_the_slow_manifold_starts_without_a_nutation_wobble():
    """Steady precession (θ̈ = φ̈ = 0) ignores the drift of V, θ and ω and starts a nutation of
    6.6e-4 rad/s in θ̇ (period 0.05 s) for the default throw; the first-order slow release
    leaves 2.7e-6 rad/s (measured), the bound is 1/50. An untrimmed launch keeps the
    zeroth-order (steady) state."""
    from boomsim.models.paper import rhs as kp
    from boomsim.models.paper.model import params_and_state

    config = default_config()
    p, y0, _ = params_and_state(config)
    steady = y0.copy()
    theta = config.throw.theta_rad
    steady[kp.S_PHI_DOT] = config.air.gravity_mps2 * math.tan(theta) / config.throw.speed_mps
    steady[kp.S_THETA_DOT] = kp._precession_rates(steady, p, 0.0, 0.0)[0]
    assert steady[kp.S_PHI_DOT] == pytest.approx(kp._precession_rates(steady, p, 0.0, 0.0)[1])
    slow, old = _wobble(y0, p), _wobble(steady, p)
    assert old > 5e-4
    assert slow < old / 50
    untrimmed = override(config, {"model.trim": False, "section.cl0_plus": 0.381})
    _, y_untrimmed, _ = params_and_state(untrimmed)
    assert y_untrimmed[kp.S_PHI_DOT] == steady[kp.S_PHI_DOT]
    np.testing.assert_allclose(y_untrimmed[kp.S_THETA_DOT], steady[kp.S_THETA_DOT], rtol=1e-3)


def test_slow_release_keeps_steady_precession_without_scale_separation():
    """The guard's mechanics: at a slow, steep, k0 = 1.4 throw the first-order change would be
    ~39 % of φ̇ (beyond twice the 5 % bound: no scale separation), so the release is steady
    precession (the zeroth order). Between 1× and 2× the bound it fades linearly."""
    from boomsim.models.paper import rhs as kp
    from boomsim.models.paper.model import SLOW_RELEASE_EPS_S, params_and_state

    config = override(
        default_config(),
        {
            "throw.speed_mps": 30.0,
            "throw.spin_hz": 3.75,
            "throw.launch_angle_deg": 85.0,
            "section.k0": 1.376,
            "section.cd0": 0.13,
        },
    )
    p, y0, _ = params_and_state(config)
    theta_dot, phi_dot = kp._precession_rates(y0, p, 0.0, 0.0)
    assert (y0[kp.S_THETA_DOT], y0[kp.S_PHI_DOT]) == (theta_dot, phi_dot)
    # ... while the unguarded correction would have been large
    z = y0.copy()
    dy = kp.rhs(0.0, z, p)
    eps = SLOW_RELEASE_EPS_S
    ahead = kp._precession_rates(z + eps * dy, p, 0.0, 0.0)
    behind = kp._precession_rates(z - eps * dy, p, 0.0, 0.0)
    acc = [(a - b) / (2 * eps) for a, b in zip(ahead, behind, strict=True)]
    corrected = kp._precession_rates(z, p, acc[0], acc[1])
    change = max(abs(corrected[0] - theta_dot), abs(corrected[1] - phi_dot)) / abs(phi_dot)
    assert change > kp.SLOW_RELEASE_MAX_CHANGE


@pytest.mark.parametrize(
    "changes", [{"section.name": "vasberg-2012"}, {"section.name": "naca0012"}]
)
def test_the_paper_model_says_it_ignores_a_section_name(changes):
    """The paper model flies [section]'s constants, never a named section: a name (a misspelled
    one too: the new-user trial) is said to be ignored, and the flight is the one without it."""
    from boomsim.models.paper.model import IgnoredInputWarning

    with pytest.warns(IgnoredInputWarning, match=r"ignores section\.name"):
        named = fly(changes)
    assert named.summary() == fly().summary()  # nothing in the flight changed


def test_a_cl0_plus_the_trim_replaces_is_said():
    """``section.cl0_plus = 0.8`` flew unchanged and unwarned under the trim (a researcher's
    trial). Oracle: the flight equal to the default's, to the bit (the trim ignores it)."""
    from boomsim.models.common import IgnoredInputWarning

    with pytest.warns(IgnoredInputWarning, match=r"section.cl0_plus = 0.8 is not flown with"):
        given = fly({"section.cl0_plus": 0.8}).summary()
    with warnings.catch_warnings():
        warnings.simplefilter("error", IgnoredInputWarning)  # the default value: nothing said
        assert fly().summary() == given
        fly({"section.cl0_plus": 0.8, "model.trim": False})  # flown: nothing said


def test_the_lift_the_blades_make_at_zero_incidence():
    """The docs' "about 0.34 N" against the 1.9 N Eq. 21 demands (a researcher's trial found
    "0.5 N"). A regression pin of ``averaged_loads`` at the trimmed Cl0+, the typical throw."""
    from boomsim import averaged_loads

    config = default_config()
    b = config.boomerang
    loads = averaged_loads(
        density_kgpm3=config.air.density_kgpm3, speed_mps=20.0, omega_radps=2 * math.pi * 10,
        radius_m=b.radius_m, chord_m=b.chord_m, lift_offset_m=b.offset_m,
        cl0_plus=trim_cl0(config), cla_plus_per_rad=5.5, disk_aoa_rad=0.0, blades=b.blades,
        k0=-1.0, ka=-1.0,
    )  # fmt: skip
    assert loads.lift_n == pytest.approx(0.342, abs=0.001)
    weight = b.total_mass_kg * config.air.gravity_mps2 / math.cos(math.radians(75.0))
    assert weight == pytest.approx(1.9, abs=0.01)
