"""The 6-DOF model behind the public API: simulate(config), blade_element_loads,
compare_averaging, presets and the CLI commands (issue 5)."""

import json
import math

import numpy as np
import pytest
from typer.testing import CliRunner

import boomsim
from boomsim.cli import app
from boomsim.models.bet.model import compare_averaging as compare_averaging_at
from boomsim.presets import RETURNING_THROWS, returning_throw

#: A thrower's launch for the paper's blades built as a 120° two-blader (docs/model.md).
V120_THROW = returning_throw("paper-v120")
runner = CliRunner()


def bet(changes=None):
    return boomsim.override(boomsim.default_config(), {"model.name": "bet", **(changes or {})})


def test_default_bet_flight_has_the_summary_keys():
    flight = boomsim.simulate(bet())
    summary = flight.summary()
    assert tuple(summary) == boomsim.SUMMARY_KEYS
    assert summary["model"] == "bet"
    assert summary["end_reason"] in {"returned", "ground", "upside_down", "speed_too_low",
                                     "time_limit"}  # fmt: skip
    assert np.all(np.isfinite(flight.series["z_m"]))


@pytest.mark.parametrize("name", sorted(RETURNING_THROWS))
def test_every_known_returning_throw_comes_back(name):
    summary = boomsim.simulate(
        boomsim.override(boomsim.default_config(), returning_throw(name))
    ).summary()
    assert summary["returned"]
    assert summary["miss_distance_m"] < 0.5
    assert summary["flight_time_s"] > 4.0
    assert summary["theta_return_deg"] < summary["theta_launch_deg"] - 5  # it lays over


def test_a_known_returns_model_settings_are_needed():
    """KNOWN_RETURN_MODEL's reason, checked: under the default aerodynamics the azuma-120 throw
    does not come back (11.4 s, ends 49.7 m out, docs/model.md), nor with one elliptic factor
    per arm alone, now that the lifting line is an induced angle (8.2 s, 10.4 m off); its known
    return is flown with one elliptic factor per arm and the lifting line as the factor."""
    from boomsim.presets import KNOWN_RETURN_MODEL

    throw = returning_throw("azuma-120")
    changes = {k: v for k, v in throw.items() if k not in KNOWN_RETURN_MODEL["azuma-120"]}
    summary = boomsim.simulate(boomsim.override(boomsim.default_config(), changes)).summary()
    assert KNOWN_RETURN_MODEL["azuma-120"] == {
        "model.span_loading": "elliptic",
        "model.induced_angle": False,
    }
    assert not summary["returned"] and summary["miss_distance_m"] > 40.0
    elliptic = boomsim.simulate(
        boomsim.override(boomsim.default_config(), {**throw, "model.induced_angle": True})
    ).summary()
    assert elliptic["miss_distance_m"] > 5.0


def test_returning_throw_of_an_unknown_preset_names_the_known_ones():
    with pytest.raises(ValueError, match="paper-v120"):
        returning_throw("triblader-52g")


def test_left_handed_bet_flight_is_the_mirror_image():
    right = boomsim.simulate(boomsim.override(boomsim.default_config(), V120_THROW))
    left = boomsim.simulate(
        boomsim.override(boomsim.default_config(), {**V120_THROW, "throw.handedness": "left"})
    )
    np.testing.assert_allclose(left.series["x_m"], right.series["x_m"], atol=1e-9)
    np.testing.assert_allclose(left.series["y_m"], -right.series["y_m"], atol=1e-9)
    np.testing.assert_allclose(left.series["z_m"], right.series["z_m"], atol=1e-9)


def test_left_handed_throw_in_a_crosswind_mirrors_with_the_wind():
    """Heading 30° and a crosswind: the left-handed mirror flies heading −30° in the mirrored
    wind (wind is given in the earth frame, so a wrong twin heading would show here)."""
    short = {**V120_THROW, "solver.max_time_s": 2.0}
    right = boomsim.simulate(boomsim.override(boomsim.default_config(), {
        **short, "throw.heading_deg": 30.0, "air.wind_mps": [2.0, 1.5, 0.0]}))  # fmt: skip
    left = boomsim.simulate(boomsim.override(boomsim.default_config(), {
        **short, "throw.heading_deg": -30.0, "air.wind_mps": [2.0, -1.5, 0.0],
        "throw.handedness": "left"}))  # fmt: skip
    np.testing.assert_allclose(left.series["x_m"], right.series["x_m"], atol=1e-9)
    np.testing.assert_allclose(left.series["y_m"], -right.series["y_m"], atol=1e-9)
    np.testing.assert_allclose(left.series["heading_deg"], -right.series["heading_deg"], atol=1e-7)
    still = boomsim.simulate(boomsim.override(boomsim.default_config(), {
        **short, "throw.heading_deg": 30.0}))  # fmt: skip
    drift = np.hypot(
        still.series["x_m"] - right.series["x_m"], still.series["y_m"] - right.series["y_m"]
    )
    assert drift.max() > 0.05  # the wind matters, so the mirror above is not trivial


RNG = np.random.default_rng(2004)
CASES = [(chi, *RNG.uniform(-2, 2, 2), RNG.uniform(-5, 5)) for chi in (0.3, 0.7, 1.0, 1.6, 3.0)]


@pytest.mark.parametrize("chi,k0,ka,aoa_deg", CASES)
def test_revolution_average_is_the_paper_closed_form(chi, k0, ka, aoa_deg):
    """Oracle: Eqs 6–14 (averaged_loads). Bound: 0.5 % of each load's scale (issue 5)."""
    config = boomsim.override(boomsim.default_config(), {"section.k0": k0, "section.k_alpha": ka})
    spin_hz = chi * 20.0 / 0.15 / (2 * math.pi)
    cmp = boomsim.compare_averaging(config, 20.0, spin_hz, aoa_deg)
    assert cmp.chi == pytest.approx(chi)
    assert max(cmp.relative_errors().values()) < 5e-3


def test_blade_element_loads_average_to_compare_averaging():
    config = boomsim.override(
        boomsim.default_config(),
        {
            "section.mode": "constants",
            "model.elements_per_blade": 200,
            "model.element_placement": "midpoint",  # compare_averaging's span rule
            "model.induced_inflow": False,  # compare_averaging's closed forms have none
            "model.finite_span": False,  # nor a lifting-line loss
            "model.spanwise_couple": False,  # nor the spanwise flow's couple
        },
    )
    spin_hz = 10.0
    loads = [boomsim.blade_element_loads(config, 20.0, spin_hz, psi, 2.0) for psi in
             np.arange(0.0, 360.0, 5.0)]  # fmt: skip
    cmp = compare_averaging_at(config, 20.0, spin_hz, 2.0, n_elements=200, n_azimuth=72)
    for name in ("lift_n", "roll_nm", "pitch_nm"):
        mean = np.mean([getattr(x, name) for x in loads])
        assert mean == pytest.approx(getattr(cmp.instantaneous, name), rel=1e-9, abs=1e-12)


def test_blade_element_loads_vary_around_the_revolution():
    """Two blades: the lift at ψ = 0 (blades across the flight) beats ψ = 90° (along it)."""
    config = bet({"section.mode": "constants", "section.k0": 1.0, "section.k_alpha": 1.0})
    across = boomsim.blade_element_loads(config, 20.0, 10.0, 0.0)
    along = boomsim.blade_element_loads(config, 20.0, 10.0, 90.0)
    assert across.lift_n > along.lift_n > 0


def test_bad_preset_is_named():
    with pytest.raises(boomsim.ConfigError, match=r"boomerang\.preset"):
        bet({"boomerang.preset": "frisbee"})


def test_cli_presets_check_averaging_fly_and_compare(tmp_path):
    result = runner.invoke(app, ["presets", "--json"])
    assert result.exit_code == 0, result.output
    listed = json.loads(result.stdout)
    assert {"paper-typical", "azuma-120", "triblader-98g", "triblader-52g"} <= set(listed)
    assert (
        listed["paper-v120"]["returning_throw"]["spin_hz"]
        == RETURNING_THROWS["paper-v120"]["spin_hz"]
    )
    assert listed["paper-typical"]["returning_throw"] is None
    table = runner.invoke(app, ["presets"])
    assert table.exit_code == 0 and "--preset paper-v120 --known-throw" in table.stdout
    result = runner.invoke(app, ["check-averaging", "--json"])
    assert result.exit_code == 0, result.output
    rows = json.loads(result.stdout)["rows"]
    assert max(r["roll_nm_rel_error"] for r in rows) < 5e-3
    result = runner.invoke(
        app, ["fly", "--model", "bet", "--json", "--no-plots", "--out", str(tmp_path)]
    )
    assert result.exit_code == 0, result.output
    assert json.loads(result.stdout)["model"] == "bet"
    sets = [
        x
        for k, v in V120_THROW.items()
        if k != "model.name"
        for x in ("--set", f"{k}={str(v).lower() if isinstance(v, bool) else v}")
    ]
    result = runner.invoke(app, ["compare", "--json", "--out", str(tmp_path), *sets])
    assert result.exit_code == 0, result.output
    both = json.loads(result.stdout)
    assert both["paper"]["model"] == "paper" and both["bet"]["returned"] is True
    assert (tmp_path / "compare.png").stat().st_size > 10_000


@pytest.mark.parametrize("speed", ["100", "1e6", "0", "-1", "nan"])
def test_check_averaging_refuses_a_speed_outside_its_range(speed):
    """Its help says (0, 60]: the upper bound was not enforced (fresh-user trial, 2026-12-24)."""
    result = runner.invoke(app, ["check-averaging", "--speed", speed, "--json"])
    assert result.exit_code == 2
    assert result.stderr.startswith(f"error: --speed {float(speed):g}: allowed range (0, 60] m/s")


@pytest.mark.parametrize("aoa", ["nan", "91", "-200"])
def test_check_averaging_refuses_an_incidence_outside_its_range(aoa):
    """NaN reached the averaging's check as "disk_aoa_rad must be finite", a name the command
    line never shows (the CLI trial of 2026-12-25)."""
    result = runner.invoke(app, ["check-averaging", "--aoa-deg", aoa, "--json"])
    assert result.exit_code == 2
    assert result.stderr.startswith(f"error: --aoa-deg {float(aoa):g}: allowed range [-90, 90]")


@pytest.mark.parametrize(("speed", "spin"), [(60.5, 10.0), (20.0, -1.0), (20.0, math.inf)])
def test_compare_averaging_names_the_speed_or_spin_out_of_range(speed, spin):
    which = "speed_mps" if speed > 60 else "spin_hz"
    with pytest.raises(ValueError, match=rf"^{which} = .*allowed range"):
        boomsim.compare_averaging(boomsim.default_config(), speed, spin)


def test_a_return_far_from_the_thrower_says_how_far_it_passed():
    """The new-user trial: a throw that turned back 51.5 m away said "The boomerang came back".
    Oracle: the message's distance is the summary's miss, and the wording follows the catch
    radius that ``assess`` counts catches by."""
    from boomsim.studies.assess import CATCH_RADIUS_M as NEAR_M

    near = boomsim.simulate(boomsim.override(boomsim.default_config(), V120_THROW))
    assert near.summary()["miss_distance_m"] < NEAR_M
    assert near.message.startswith(
        f"The boomerang came back to {near.summary()['miss_distance_m']:.2f} m of the thrower"
    )
    hard = {**returning_throw("sport-twoblader"), "throw.spin_hz": 40.0, "throw.speed_mps": 45.0}
    far = boomsim.simulate(boomsim.override(boomsim.default_config(), hard))
    summary = far.summary()
    assert summary["returned"] and summary["miss_distance_m"] > 40.0
    assert f"was {summary['miss_distance_m']:.1f} m from the thrower, beyond the 2 m" in far.message


def test_a_known_throw_of_a_misspelt_preset_says_the_preset_is_unknown():
    """The new-user trial: ``--preset sport-tribladder --known-throw`` said the preset had no
    known throw, as if it existed."""
    with pytest.raises(ValueError, match=r"'sport-tribladder': unknown preset \(allowed: .*sport"):
        returning_throw("sport-tribladder")


def test_a_miss_is_said_to_the_centimetre_near_the_catch_radius():
    """A review: 2.03 m beyond a 2 m catch radius read "2.0 m", and a catch under 5 mm "to
    0.00 m". Oracle: the numbers themselves, rounded as written."""
    from boomsim.models.common import came_back_to, returned_message, said_miss

    assert said_miss(2.03) == "2.03 m" and said_miss(18.49) == "18.5 m"
    assert came_back_to(0.003) == "within 0.01 m" and came_back_to(0.26) == "to 0.26 m"
    assert "was 2.03 m from the thrower, beyond the 2 m catch radius" in returned_message(2.03)
    assert "came back within 0.01 m of the thrower" in returned_message(0.003)


def test_a_return_above_a_throwers_reach_says_its_height(tmp_path):
    """A thrower's trial: "came back to 0.02 m" of a boomerang passing 4.7 m overhead read as a
    catch. The return stays horizontal (its definition); its height is said above REACH_M.
    Oracle: the flight's own height at its last sample, which is the return."""
    from boomsim.cli._common import ending, return_height
    from boomsim.models.common import REACH_M, returned_message

    assert "m up" not in returned_message(0.3, REACH_M)  # at the reach: nothing said
    assert "It passes 3.1 m up, above a thrower's reach" in returned_message(0.3, 3.1)
    assert "m up" not in returned_message(5.0, 9.0)  # not at the thrower: not a catch anyway
    flight = boomsim.simulate(
        boomsim.override(boomsim.default_config(), returning_throw("paper-v120"))
    )
    height = return_height(flight)
    assert height == flight.series["z_m"][-1] and height > REACH_M  # it passes 4.7 m up
    summary = flight.summary()
    assert ending(summary, height).endswith(f", {height:.1f} m up")
    assert f"It passes {height:.1f} m up" in flight.message
