"""boomsim assess: a throw inside the thrower's envelope, thrown N times with a scatter."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from boomsim.cli import app
from boomsim.config import default_config, load_config, override
from boomsim.studies.assess import (
    CATCH_RADIUS_M,
    ENVELOPE,
    _pressed,
    assess,
    dispersion,
    throwers_words,
)

EXAMPLE = Path(__file__).parents[2] / "examples" / "classic-two-blader.toml"
KEYS = (
    "throw",
    "returned",
    "catch_rate",
    "miss_p50_m",
    "miss_p95_m",
    "max_range_m",
    "max_height_m",
    "flight_time_s",
)


def test_dispersion_is_the_documented_one():
    d = dispersion({"throw.speed_mps": 20.0, "throw.spin_hz": 10.0, "throw.elevation_deg": 5.0})
    assert (d["throw.speed_mps"].mean, d["throw.speed_mps"].sd) == (20.0, pytest.approx(1.0))
    assert d["throw.spin_hz"].sd == pytest.approx(0.5)
    assert d["throw.elevation_deg"].sd == 2.0


def test_pressed_names_the_bounds_touched():
    values = {"throw.speed_mps": 29.9996, "throw.spin_hz": 10.0, "throw.elevation_deg": 0.1}
    values["throw.disc_aoa_deg"] = 9.9  # within 2 % of 0–10°, shown as 9.9, not 10
    assert _pressed(values, ENVELOPE) == [
        "throw.speed_mps at its upper bound 30",
        "throw.elevation_deg near its lower bound 0 (0.1)",
        "throw.disc_aoa_deg near its upper bound 10 (9.9)",
    ]


def test_throwers_words():
    text = throwers_words({"throw.speed_mps": 25.0, "throw.launch_angle_deg": 70.0})
    assert text == "throw it at 25.0 m/s (90 km/h), laid over 20° from vertical (launch angle 70°)"


@pytest.mark.slow
def test_example_comes_back_and_the_numbers_follow_from_its_throws():
    result = assess(load_config(EXAMPLE), n=16, seed=3, max_flights=400)  # the oracle is the table
    data = result.to_dict()
    assert set(KEYS) <= set(data)
    # under the default aerodynamics the example returns only at 23.7 rev/s, outside the
    # envelope (docs/planform.md): the verdict and its sentence must agree either way
    assert data["returned"] is ("It comes back:" in data["message"])
    assert data["returned"] is not ("does not come back" in data["message"])
    for key, (lo, hi) in ENVELOPE.items():
        assert lo <= data["throw"][key] <= hi
    # Oracle: the catch rate and percentiles recomputed from the table of dispersed throws.
    table = result.dispersion.table
    miss = table["miss_distance_m"].astype(float).to_numpy()
    caught = table["returned"].astype(bool).to_numpy() & (miss <= CATCH_RADIUS_M)
    assert data["catch_rate"] == caught.sum() / 16
    assert data["miss_p50_m"] == pytest.approx(np.percentile(miss, 50), rel=1e-12)
    assert data["max_height_m"] > 1.5  # above the release height


@pytest.mark.slow
def test_a_design_that_cannot_return_says_so():
    config = override(default_config(), {"boomerang.preset": "paper-typical", "model.name": "bet"})
    result = assess(config, n=4, max_flights=12)
    assert result.returned is False
    assert "does not come back inside the thrower's envelope" in result.message
    assert result.pressed == _pressed(result.throw, ENVELOPE)


@pytest.mark.slow
def test_cli_assess_json():
    # the paper model answers in a second (the example in 6-DOF searches 797 throws: about 8 s)
    result = CliRunner().invoke(
        app, ["assess", "--preset", "paper-typical", "--model", "paper", "--n", "4", "--json"]
    )
    assert result.exit_code in (0, 1), result.output
    data = json.loads(result.stdout)
    assert set(KEYS) <= set(data) and data["n"] == 4
    assert result.exit_code == (0 if data["returned"] else 1)  # exit 1: it does not come back


def test_progress_counts_the_search_then_the_throws():
    """The CLI's progress bar: one count through the search's flights and the dispersed throws,
    its total brought down to what was flown once the search ends (oracle: the result's own
    flight count, ``nfev``, and ``n``)."""
    config = override(default_config(), {"boomerang.preset": "paper-typical"})  # paper model
    calls: list[tuple[int, int]] = []
    result = assess(config, n=8, max_flights=200, progress=lambda d, t: calls.append((d, t)))
    searched = result.tuning.nfev + 1  # and the flight of the throw found (the global stage
    # finds it here, so no overlapped flight is flown past a stop: tune's test has those)
    done = [d for d, _ in calls]
    assert done == sorted(done) and calls[0] == (0, 200 + 8)  # the clock starts before a flight
    totals = [t for _, t in calls]
    during = totals.index(searched + 8)  # the budget while the search runs, then what it flew
    assert during >= 1 and set(totals[:during]) == {200 + 8}
    assert set(totals[during:]) == {searched + 8}
    assert calls[-1] == (searched + 8, searched + 8)  # it ends full, at what was flown


@pytest.mark.parametrize("kwargs", [{"n": "10"}, {"seed": 1.5}, {"max_flights": True}])
def test_a_count_of_the_wrong_type_is_refused_as_montecarlo_refuses_it(kwargs):
    """``assess(n="10")`` ran where ``montecarlo(n="10")`` raised (the researcher's trial of
    2026-12-25)."""
    with pytest.raises(TypeError, match=rf"^{next(iter(kwargs))} must be a whole number"):
        assess(default_config(), **kwargs)


def test_a_chunk_size_of_the_wrong_type_is_refused():
    from boomsim.studies import sweep

    with pytest.raises(TypeError, match=r"^chunk_size must be a whole number, got '5'"):
        sweep(default_config(), {"throw.speed_mps": [20.0]}, chunk_size="5")


@pytest.mark.parametrize("name", ["found.toml", "found.json"])
def test_cli_assess_out_writes_the_design_with_the_throw_found(tmp_path, name):
    """``--out`` writes the config with the throw found, to give ``optimize``, ``fly`` or
    ``compare`` (the README's workflow), as TOML or JSON (a config file may be either); flown
    again, it is the throw's flight."""
    out = tmp_path / name
    args = ["assess", "--preset", "paper-typical", "--model", "paper", "--n", "4", "--json"]
    result = CliRunner().invoke(app, [*args, "--out", str(out)])
    assert result.exit_code in (0, 1), result.output
    data = json.loads(result.stdout)
    config = load_config(out)
    assert config.boomerang.preset == "paper-typical" and config.model.name == "paper"
    for key, value in data["throw"].items():
        assert getattr(config.throw, key.split(".")[1]) == value, key
    from boomsim.simulate import simulate

    assert simulate(config).summary()["flight_time_s"] == pytest.approx(data["flight_time_s"])


def test_cli_assess_out_of_another_kind_is_refused_before_the_search(tmp_path):
    out = tmp_path / "found.txt"
    args = ["assess", "--preset", "paper-typical", "--model", "paper", "--out", str(out)]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 2, result.output
    assert "--out" in result.output and "ends in .toml or .json" in result.output
    assert "searching the envelope" not in result.output and not out.exists()


def test_cli_assess_out_makes_its_folder_as_the_report_does(tmp_path):
    out = tmp_path / "new" / "found.toml"
    args = ["assess", "--preset", "paper-typical", "--model", "paper", "--n", "4"]
    result = CliRunner().invoke(app, [*args, "--out", str(out)])
    assert result.exit_code in (0, 1), result.output
    assert load_config(out).boomerang.preset == "paper-typical"
    assert "wrote:" in result.output and str(out) in result.output


@pytest.mark.parametrize(("flag", "name"), [("--out", "f.toml"), ("--report", "r.html")])
def test_cli_assess_outputs_that_cannot_be_written_are_refused_before_the_search(
    tmp_path, flag, name
):
    """The review: a folder of that name, or a file where its folder should be, was found only
    after the whole search (and a design that does not come back then exited 2, not 1)."""
    (tmp_path / name).mkdir()
    (tmp_path / "afile").write_text("x")
    args = ["assess", "--preset", "paper-typical", "--model", "paper", "--n", "4"]
    for target, shown, words in (
        (tmp_path / name, tmp_path / name, "is a folder"),
        (tmp_path / "afile" / name, tmp_path / "afile", "is a file"),  # the folder in the way
    ):
        result = CliRunner().invoke(app, [*args, flag, str(target)])
        assert result.exit_code == 2, result.output
        assert f"{flag} {shown}: " in result.output and words in result.output
        assert "searching the envelope" not in result.output


def test_a_return_on_the_envelopes_edge_says_so():
    """The new-user trial: a return at 14.9 rev/s and 5° of layover did not say that it pressed
    the envelope's bounds, as a nearest miss does."""
    import boomsim
    from boomsim.studies.assess import _verdict

    flight = boomsim.simulate(default_config())
    throw = {"throw.speed_mps": 20.0, "throw.spin_hz": 15.0, "throw.launch_angle_deg": 75.0}
    pressed = ["throw.spin_hz at its upper bound 15"]
    text = _verdict(True, throw, flight, 0.5, pressed, 10, 0, CATCH_RADIUS_M)
    assert text.startswith("It comes back") and text.endswith(
        " The throw presses against throw.spin_hz at its upper bound 15."
    )
    assert "presses" not in _verdict(True, throw, flight, 0.5, [], 10, 0, CATCH_RADIUS_M)


def test_a_catch_in_the_hand_is_said_as_within_a_centimetre():
    """The new-user trial: "It returns to 0.00 m of you" for a miss under 5 mm."""
    import boomsim
    from boomsim.studies.assess import _verdict

    flight = boomsim.simulate(default_config())  # 0.26 m: said to the centimetre
    throw = {"throw.speed_mps": 20.0, "throw.spin_hz": 10.0, "throw.launch_angle_deg": 75.0}
    miss = flight.summary()["miss_distance_m"]
    text = _verdict(True, throw, flight, 0.5, [], 10, 0, CATCH_RADIUS_M)
    assert f"It returns to {miss:.2f} m of you after" in text

    class Near:  # the same flight, its closest approach 3 mm off
        def summary(self):
            return {**flight.summary(), "miss_distance_m": 0.003}

    near = _verdict(True, throw, Near(), 0.5, [], 10, 0, CATCH_RADIUS_M)
    assert "It returns within 0.01 m of you after" in near and "0.00 m" not in near


def test_the_answer_gives_the_found_throws_own_miss():
    config = override(
        default_config(), {"boomerang.preset": "paper-typical", "model.name": "paper"}
    )
    result = assess(config, n=4)
    data = result.to_dict()
    assert data["miss_distance_m"] == result.tuning.flight.summary()["miss_distance_m"]
    table = CliRunner().invoke(
        app, ["assess", "--preset", "paper-typical", "--model", "paper", "--n", "4"]
    )
    assert "miss distance of the throw found [m]" in table.output
