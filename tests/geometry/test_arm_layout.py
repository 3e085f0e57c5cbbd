"""Arms that lie as no boomerang is cut: apart from the others, or on top of each other (a new
user's trial: such layouts flew without a word, and only ``planform export`` refused them).
Oracles: rectangles placed with shapely (their distance and overlap), and the shipped designs,
which are each one piece with arms meeting at a hub or an elbow."""

from __future__ import annotations

import math
import warnings

import pytest
from shapely import affinity
from shapely.geometry import box
from typer.testing import CliRunner

import boomsim
from boomsim.cli import app
from boomsim.geometry.elements import ARM_OVERLAP_SHARE, arm_layout_faults
from boomsim.models.bet.model import planform_of
from boomsim.models.common import PlanformWarning
from boomsim.presets import presets

LENGTH, CHORD = 0.25, 0.05


def _config(second: dict):
    arms = [
        {"length_m": LENGTH, "root_chord_m": CHORD, "azimuth_deg": 0.0},
        {"length_m": LENGTH, "root_chord_m": CHORD, "azimuth_deg": 110.0, **second},
    ]
    return boomsim.override(
        boomsim.default_config(),
        {
            "model.name": "bet",
            "boomerang.arms": arms,
            "boomerang.mass_kg": 0.08,
            "boomerang.thickness_m": 0.005,
        },
    )


@pytest.mark.parametrize("name", [*presets(), "example"])
def test_the_shipped_designs_have_no_fault(name):
    if name == "example":
        config = boomsim.load_config("examples/classic-two-blader.toml")
    else:
        config = boomsim.override(boomsim.default_config(), {"boomerang.preset": name})
    assert arm_layout_faults(planform_of(config)) == ()


def test_two_arms_at_one_azimuth_overlap_whole():
    faults = arm_layout_faults(planform_of(_config({"azimuth_deg": 0.0})))
    assert len(faults) == 1
    assert "boomerang.arms[0] and boomerang.arms[1] overlap over 100%" in faults[0]


def test_arms_meeting_at_an_elbow_overlap_less_than_the_share():
    """Two arms from one root at 110°: their rectangles overlap near the root only (shapely's
    area of the two boxes, a few per cent), below the share that is said."""
    first = box(0.0, -CHORD / 2, LENGTH, CHORD / 2)
    second = affinity.rotate(first, 110.0, origin=(0.0, 0.0))
    share = first.intersection(second).area / first.area
    assert 0.0 < share < ARM_OVERLAP_SHARE
    assert arm_layout_faults(planform_of(_config({}))) == ()


def test_an_arm_moved_apart_is_named_with_its_distance():
    offset = (0.5, 0.5)
    faults = arm_layout_faults(planform_of(_config({"root_offset_m": list(offset)})))
    first = box(0.0, -CHORD / 2, LENGTH, CHORD / 2)
    second = affinity.translate(affinity.rotate(first, 110.0, origin=(0.0, 0.0)), *offset)
    gap_mm = first.distance(second) * 1000.0
    assert len(faults) == 1 and "do not make one piece" in faults[0]
    assert "boomerang.arms[1] lies" in faults[0]
    shown = float(faults[0].split(" lies ")[1].split(" mm")[0])
    assert shown == pytest.approx(gap_mm, rel=5e-3)  # printed to 3 digits
    assert math.isfinite(shown)


def test_a_flight_warns_and_keeps_the_fault_and_a_study_row_carries_it():
    config = _config({"azimuth_deg": 0.0})
    with pytest.warns(PlanformWarning, match="overlap over 100%"):
        flight = boomsim.simulate(config)
    assert any("overlap over 100%" in w for w in flight.warnings)
    from boomsim.studies._engine import case_row

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        row = case_row(config, {"throw.speed_mps": 21.0})
    assert "overlap over 100%" in row["warnings"]


def test_planform_show_says_the_fault(tmp_path):
    path = tmp_path / "apart.toml"
    path.write_text(
        "[boomerang]\nthickness_m = 0.005\nmass_kg = 0.08\n"
        "[[boomerang.arms]]\nlength_m = 0.25\nroot_chord_m = 0.05\n"
        "[[boomerang.arms]]\nlength_m = 0.25\nroot_chord_m = 0.05\nazimuth_deg = 110\n"
        "root_offset_m = [0.5, 0.5]\n"
    )
    result = CliRunner().invoke(app, ["planform", "show", str(path)])
    assert result.exit_code == 0, result.output
    assert "do not make one piece of plate" in result.output


def test_arms_that_touch_at_a_corner_only_are_said_and_still_fly():
    """Two arms whose strips share one corner: their union has no common area, and the check
    had crashed every flight of the design (a review). Oracle: shapely's touching rectangles."""
    first = box(0.0, -CHORD / 2, LENGTH, CHORD / 2)
    offset = (-CHORD / 2, CHORD / 2)
    second = affinity.translate(affinity.rotate(first, 90.0, origin=(0.0, 0.0)), *offset)
    assert first.touches(second) and first.intersection(second).area == 0.0
    config = _config({"azimuth_deg": 90.0, "root_offset_m": list(offset)})
    faults = arm_layout_faults(planform_of(config))
    assert len(faults) == 1 and "touches the others at a point" in faults[0]
    with pytest.warns(PlanformWarning, match="at a point"):
        assert boomsim.simulate(config).t.size > 1
