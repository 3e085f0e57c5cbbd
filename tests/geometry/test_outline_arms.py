"""Arms found from an outline's medial axis (oracle: the shapes are built from known arms)."""

from __future__ import annotations

import pytest
from _outline_shapes import rounded_v, tri_blader, v_shape
from shapely.geometry import Point, box

from boomsim.models.bet.outline import find_arms


def _by_azimuth(found):
    return sorted(found.arms, key=lambda a: a.azimuth_deg % 360.0)


def test_straight_bar_is_two_arms_from_its_middle():
    # A 0.30 × 0.04 bar: two arms of 0.15 m at 0° and 180° from its centre, chord 0.04.
    found = find_arms(box(-0.15, -0.02, 0.15, 0.02))
    assert found.hub_m == pytest.approx((0.0, 0.0), abs=1e-6)
    arms = _by_azimuth(found)
    assert [a.azimuth_deg % 360 for a in arms] == pytest.approx([0.0, 180.0], abs=1e-3)
    for arm in arms:
        assert arm.length_m == pytest.approx(0.15, abs=1e-6)
        assert (arm.root_chord_m, arm.tip_chord_m) == pytest.approx((0.04, 0.04), abs=1e-6)


@pytest.mark.parametrize("elbow", [90.0, 120.0])
def test_v_is_two_arms_from_the_elbow(elbow):
    # Two 0.25 × 0.04 arms from the origin: hub at the origin, arms along 0° and the elbow angle.
    found = find_arms(v_shape(elbow))
    assert found.hub_m == pytest.approx((0.0, 0.0), abs=1e-4)
    arms = _by_azimuth(found)
    assert [a.azimuth_deg % 360 for a in arms] == pytest.approx([0.0, elbow], abs=0.05)
    for arm in arms:
        assert arm.length_m == pytest.approx(0.25, abs=1e-4)
        assert arm.root_chord_m == pytest.approx(0.04, abs=2e-4)


def test_rounded_v_arm_reaches_the_round_tip():
    # Centre line 0.25 m long per arm, buffered by 0.022: tip at 0.25 + 0.022, chord 0.044 at the
    # root; the round tip narrows the fitted tip chord.
    arms = _by_azimuth(find_arms(rounded_v()))
    for arm in arms:
        assert arm.length_m == pytest.approx(0.272, abs=1e-3)
        assert arm.root_chord_m == pytest.approx(0.044, rel=0.08)
        assert arm.tip_chord_m < arm.root_chord_m


def test_tri_blader_is_three_arms_from_the_hub():
    found = find_arms(tri_blader())
    assert found.hub_m == pytest.approx((0.0, 0.0), abs=1e-6)
    arms = _by_azimuth(found)
    assert [a.azimuth_deg % 360 for a in arms] == pytest.approx([0.0, 120.0, 240.0], abs=1e-3)
    assert [a.length_m for a in arms] == pytest.approx([0.25] * 3, abs=1e-6)


def test_disc_has_no_arms():
    with pytest.raises(ValueError, match="no arms"):
        find_arms(Point(0, 0).buffer(0.1, 64))


def test_stubby_cross_has_no_arms():
    # A plus sign whose arms are as long as they are wide is not a boomerang.
    plus = box(-0.03, -0.01, 0.03, 0.01).union(box(-0.01, -0.03, 0.01, 0.03))
    with pytest.raises(ValueError, match="no arms"):
        find_arms(plus)
