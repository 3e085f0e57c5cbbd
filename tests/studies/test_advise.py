"""``advise``: every effect is the difference of two flights, ranked by the symptom asked.

Oracles: flights flown here, independently of ``advise`` (``simulate(override(...))`` and arm
tables edited by hand); the tip of an arm from its azimuth and length (trigonometry); the
ranking's definition (gains in order). No flight number is pinned: the 6-DOF aerodynamics change.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest

import boomsim
from boomsim.config import ConfigError, config_from_dict, load_config, override
from boomsim.studies.advise import KINDS, SYMPTOMS, advise, outcome

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "classic-two-blader.toml"


@pytest.fixture(scope="module")
def paper():
    """The default throw (paper model, radial blades): fast, and it comes back."""
    return boomsim.default_config()


@pytest.fixture(scope="module")
def two_blader():
    """The example two-blader (6-DOF, measured centre of mass and inertia), 1.5 s of flight."""
    return override(load_config(EXAMPLE), {"solver.max_time_s": 1.5})


def _row(result, action_start):
    return next(a for a in result.advice if a.action.startswith(action_start))


def test_speed_effect_is_the_difference_of_two_flights(paper):
    result = advise(paper, kinds=("speed",))
    assert result.model == "paper" and result.flights == 3
    base = outcome(boomsim.simulate(paper))
    harder = override(paper, {"throw.speed_mps": paper.throw.speed_mps * 1.1})
    after = outcome(boomsim.simulate(harder))
    row = _row(result, "throw it 10% harder")
    assert row.after == after
    assert result.base == base
    assert row.gain == pytest.approx(base.miss_m - after.miss_m, abs=1e-12)
    assert f"{after.miss_m:.1f} m from you" in row.effect


def test_a_symptom_ranks_by_its_own_outcome(paper):
    result = advise(paper, "short-flight", kinds=("speed", "spin", "layover"))
    base = result.base
    gains = [a.gain for a in result.advice]
    assert gains == sorted(gains, reverse=True)
    for a in result.advice:  # time aloft: the gain is the change of the flight time
        assert a.gain == pytest.approx(a.after.time_s - base.time_s, abs=1e-12)
    assert result.unit == "s"
    assert result.ranked_by == "its time aloft (longer is better)"


def test_lands_short_ranks_by_the_distance_along_the_throw(two_blader):
    result = advise(two_blader, "lands-short", kinds=("speed", "layover", "elevation"))
    assert result.model == "bet"
    gains = [a.gain for a in result.advice]
    assert gains == sorted(gains, reverse=True)
    for a in result.advice:
        expected = abs(result.base.end_x_m) - abs(a.after.end_x_m)
        assert a.gain == pytest.approx(expected, abs=1e-12)
        assert a.sentence.startswith(a.action + ": ")


def test_bending_an_arm_changes_only_that_arm_and_keeps_the_measured_mass(two_blader):
    result = advise(two_blader, kinds=("coning", "twist"))
    assert len(result.advice) == 8  # 2 arms x (up, down) x (coning, twist)
    row = _row(result, "bend arm 2's tip up 3°")
    assert row.arm == 2
    arms = row.config.boomerang.arms
    assert arms[1].coning_deg == pytest.approx(two_blader.boomerang.arms[1].coning_deg + 3.0)
    assert arms[0] == two_blader.boomerang.arms[0]
    for key in ("com_m", "inertia_kgm2", "mass_kg", "thickness_m", "outline_m"):
        assert getattr(row.config.boomerang, key) == getattr(two_blader.boomerang, key)
    # the same change made by hand, flown here
    data = two_blader.to_dict()
    data["boomerang"]["arms"][1]["coning_deg"] = 3.0
    assert row.after == outcome(boomsim.simulate(config_from_dict(data)))
    twist = _row(result, "twist arm 1's tip 2° leading edge down")
    assert twist.config.boomerang.arms[0].tip_pitch_deg == pytest.approx(5.0 - 2.0)


def test_a_tip_weight_sits_at_the_tip_of_its_arm():
    config = override(
        boomsim.default_config(),
        {"boomerang.preset": "triblader-98g", "solver.max_time_s": 0.5},
    )
    result = advise(config, kinds=("tip-weight",))
    assert result.model == "bet" and result.model_note  # a preset: the 6-DOF model answered
    assert [a.arm for a in sorted(result.advice, key=lambda a: a.arm)] == [1, 2, 3]
    row = _row(result, "tape 3 g at arm 2's tip")
    (mass,) = row.config.boomerang.masses
    assert mass.mass_kg == pytest.approx(0.003)
    tip = (0.208 * math.cos(math.radians(120.0)), 0.208 * math.sin(math.radians(120.0)), 0.0)
    assert mass.position_b == pytest.approx(tip, abs=1e-12)
    assert row.config.boomerang.preset == "triblader-98g"  # the planform is kept as it was
    assert row.config.boomerang.total_mass_kg == pytest.approx(0.0978 + 0.003)


def test_a_change_outside_a_keys_range_is_not_possible_and_ranks_last(paper):
    config = override(paper, {"throw.launch_angle_deg": 178.0})  # +5° leaves (0, 180)
    result = advise(config, kinds=("layover",), model="bet")
    last = result.advice[-1]
    assert last.error is not None and "launch_angle_deg" in last.error
    assert last.effect.startswith("not possible")
    assert math.isnan(last.gain) and last.after is None
    assert result.rows()[-1]["gain"] is None


def test_the_paper_model_is_used_when_asked_and_skips_what_it_ignores(two_blader):
    result = advise(two_blader, model="paper", kinds=("coning", "tip-weight", "elevation"))
    assert result.model == "paper" and result.model_note == ""
    assert {a.kind for a in result.advice} == {"tip-weight"}  # coning, elevation: 6-DOF only
    assert "ignores coning, twist and elevation" in result.note
    # asked about height, the paper model is refused before it flies (it had flown a table of
    # "no real change", the reason only in its last note)
    for symptom in ("too-high", "too-low", "hits-ground"):
        with pytest.raises(ValueError, match=f"flies level .* cannot answer {symptom}"):
            advise(boomsim.default_config(), symptom, kinds=("speed",))


def test_the_note_says_when_the_throw_does_not_show_the_symptom(paper):
    base = outcome(boomsim.simulate(paper))
    symptom = "lands-long" if base.end_x_m > 0 else "lands-short"
    result = advise(paper, symptom, kinds=("spin",))
    assert "not " + symptom.split("-")[1] in result.note


@pytest.mark.parametrize(
    ("kwargs", "words"),
    [
        ({"symptom": "lands-sideways"}, "symptom 'lands-sideways': unknown (allowed: no-return"),
        ({"kinds": ("coning", "wings")}, "adjustment 'wings': unknown (allowed: coning"),
        ({"kinds": ()}, "adjustments: none given"),
        ({"steps": {"speed": -0.1}}, "steps['speed'] = -0.1: allowed range (0, inf)"),
        ({"steps": {"wings": 1.0}}, "steps: 'wings' is not an adjustment"),
        ({"model": "cfd"}, "model = 'cfd': allowed paper, bet"),
        ({"kinds": ("coning",)}, "none applies to this boomerang with the paper model"),
    ],
)
def test_bad_input_is_one_clear_error(paper, kwargs, words):
    with pytest.raises(ValueError) as info:
        advise(paper, **kwargs)
    assert words in str(info.value)
    assert "\n" not in str(info.value)


def test_not_a_config_and_the_lists_of_names():
    with pytest.raises(TypeError, match="advise expects a boomsim Config"):
        advise({"throw": {}})
    assert None in SYMPTOMS and "lands-short" in SYMPTOMS
    assert set(KINDS) >= {"coning", "twist", "tip-weight", "layover", "elevation", "aim"}
    assert issubclass(ConfigError, ValueError)


def test_aim_off_the_wind_is_tried_only_with_wind(two_blader):
    calm = advise(two_blader, kinds=("aim", "speed"))
    assert "aim" not in {a.kind for a in calm.advice}
    windy = override(two_blader, {"air.wind_mps": [2.0, 0.0, 0.0]})
    result = advise(windy, kinds=("aim",))
    assert sorted(a.config.throw.heading_deg for a in result.advice) == [-15.0, 15.0]


def test_a_throw_change_beyond_a_human_thrower_says_so():
    # The new user's trial: "throw it 10% harder (33.0 m/s)" beyond the 30 m/s that assess
    # takes a thrower to reach. Oracle: assess's envelope (15–30 m/s, 5–15 rev/s, launch angle
    # 55–85°, elevation 0–20°).
    from boomsim.studies._advise_adjust import adjustments

    config = override(
        boomsim.default_config(),
        {
            "throw.speed_mps": 29.0,
            "throw.spin_hz": 14.0,
            "throw.elevation_deg": 1.0,
            "throw.launch_angle_deg": 58.0,
        },
    )
    kinds = ("speed", "spin", "elevation", "layover")
    actions = {a.action for a in adjustments(config, "bet", kinds)}
    assert "throw it 10% harder (31.9 m/s, beyond a human thrower's 15–30 m/s)" in actions
    assert "throw it 10% softer (26.1 m/s)" in actions
    assert "spin it 10% more (15.4 rev/s, beyond a human thrower's 5–15 rev/s)" in actions
    assert "aim 3° lower (2° below the horizon, beyond a human thrower's 0–20°)" in actions
    # the launch angle said as a thrower says it: layover from vertical, 5–35°
    assert (
        "lay it over 5° more (37° from vertical, beyond a human thrower's 5–35° from vertical)"
        in actions
    )
    assert "lay it over 5° less (27° from vertical)" in actions


def test_the_distance_along_the_throw_is_worded_as_distance_to_you():
    # a new user's trial: "it lands 1.1 m farther along the throw (1.2 m short)" of a throw that
    # came back; the ranking is by |x|, the distance to you along the line of the throw
    from boomsim.studies._advise_goals import Outcome, _along_words

    def ended(x: float, returned: bool) -> Outcome:
        reason = "returned" if returned else "ground"
        return Outcome(returned, False, abs(x), x, 0.0, 0.0, 5.0, 20.0, 5.0, reason)

    base = ended(-0.3, True)
    assert _along_words(base, ended(1.2, True)) == (
        "it comes back 0.9 m farther from you along the line of the throw (1.2 m short)"
    )
    assert _along_words(ended(3.0, False), ended(1.0, False)) == (
        "it lands 2.0 m nearer to you along the line of the throw (1.0 m short)"
    )


def test_a_caught_base_throw_is_said_to_land_neither_short_nor_long():
    """The example two-blader comes back 0.1 m from the thrower: asked why it lands short, the
    advice had said nothing of it (a new user's trial). Oracle: the base flight's own miss."""
    config = boomsim.load_config("examples/classic-two-blader.toml")
    result = advise(config, "lands-short", kinds=("spin",))
    assert result.base.caught
    assert f"comes back {result.base.miss_m:.1f} m from you" in result.note
    assert "catch radius: caught, not short." in result.note


def _ends(reason: str, z: float, t: float, returned: bool = False):
    from boomsim.studies._advise_goals import Outcome

    return Outcome(returned, False, 5.0, 1.0, 1.0, z, 10.0, 20.0, t, reason)


def test_hits_ground_ranks_flights_that_end_first_by_their_time_aloft():
    """A thrower's trial: a throw that turned upside down 22.7 m up ranked first with a gain of
    +22.7 m, though it came down sooner. Oracle: the ranking docs/advise.md states (the
    height where it comes back, and two flights that both end first by their time aloft),
    wherever in the air an end happens."""
    from boomsim.studies.advise import _gain

    goal = SYMPTOMS["hits-ground"]
    base = _ends("ground", 0.0, 4.9)
    high_sooner = _ends("upside_down", 22.7, 2.4)
    later = _ends("ground", 0.0, 6.3)
    back = _ends("returned", 1.5, 5.0, returned=True)
    ranked = sorted([high_sooner, later, back], key=goal.score, reverse=True)
    assert ranked == [back, later, high_sooner]
    assert _gain(goal, base, high_sooner) == 0.0
    assert _gain(goal, base, back) == 1.5
    words = goal.words(base, high_sooner)
    assert words == "it still ends first (the disc turned upside down), 2.5 s sooner"
    assert goal.words(base, later) == "it still hits the ground, 1.4 s later"
    assert "upside_down" not in words


def test_the_paper_model_is_not_offered_a_pitch_it_cannot_see():
    """A thrower's trial: ``advise`` (paper model) ranked "pitch the blades 1° more: no real
    change", and ``fly --set boomerang.pitch_deg=10`` said nothing. Oracle: the paper flight
    itself, the same with any pitch (its Cl0 is [section]'s)."""
    import warnings

    from boomsim.models.paper.model import IgnoredInputWarning
    from boomsim.studies._advise_adjust import adjustments

    base = boomsim.default_config()
    misses = set()
    for pitch in (0.0, 10.0):
        with warnings.catch_warnings(record=True) as said:
            warnings.simplefilter("always")
            flight = boomsim.simulate(override(base, {"boomerang.pitch_deg": pitch}))
        misses.add(flight.summary()["miss_distance_m"])
        ignored = [w for w in said if issubclass(w.category, IgnoredInputWarning)]
        assert any("boomerang.pitch_deg" in str(w.message) for w in ignored)
    assert len(misses) == 1
    assert "pitch" not in {a.kind for a in adjustments(base, "paper", KINDS, None)}
    bet = override(base, {"model.name": "bet"})
    assert "pitch" in {a.kind for a in adjustments(bet, "bet", KINDS, None)}
