"""The element sum's camber against the vortex lattice's: the section moment in three dimensions.

Oracle: the stored revolution-averaged loads of the lattice (uvlm.py, its camber verified against
thin-airfoil theory in test_uvlm_oracle.py) for the tri-blader's plates flat and with a parabolic
camber line 3 % of the chord high, in tests/data/aero_reference/uvlm_camber.json, made by
``scripts/make_aero_reference.py --camber``. The element sum flies the same cambered plate as
thin-airfoil theory gives it: the camber's lift (Cl0 + 4πh, the same from either edge) and its
moment Cm = −πh about the quarter chord of the edge that meets the flow
(_boomerangs.camber_bet_params). Compared is what camber changes, cambered minus flat, state by
state (docs/validation-aero.md, "Camber").
"""

from __future__ import annotations

import json
from pathlib import Path

import _boomerangs as B
import pytest

DATA = Path(__file__).resolve().parents[1] / "data" / "aero_reference" / "uvlm_camber.json"
DEFAULT = "pitt-peters, lifting line, couple"
NO_COUPLE = "pitt-peters, lifting line"


@pytest.fixture(scope="module")
def reference():
    return json.loads(DATA.read_text())


@pytest.fixture(scope="module")
def increments(reference):
    return {o: B.camber_increments(reference, o) for o in (DEFAULT, NO_COUPLE)}


def test_reference_holds_the_states(reference):
    assert reference["boomerang"] == "tri-blader" and reference["camber"] == 0.03
    assert len(reference["states"]) == 8
    for s in reference["states"]:
        assert s["camber"]["lift"] > s["flat"]["lift"] > 0.0


def test_camber_lift_and_roll_follow_the_lattice(increments):
    """The lift that camber adds agrees with the lattice's within 18 % at every state (measured:
    −16.5 % … +2 %), the rolling moment it adds within 18 % (measured −0.5 … +16 %; with one
    elliptic factor per arm it was +10 … +29 %, as for flat plates)."""
    for row in increments[DEFAULT]:
        lat, bet = row["lattice"], row["bet"]
        assert bet["lift"] / lat["lift"] == pytest.approx(1.0, abs=0.18)
        assert bet["roll"] / lat["roll"] == pytest.approx(1.0, abs=0.18)


def test_section_moment_is_offset_by_the_cambers_lift_in_both(increments):
    """The camber's section moment alone would take 0.015–0.030 N·m off the disc's pitching
    moment (the element sum's Cm part); in the lattice the camber changes the pitch by
    −0.0015 … +0.017 N·m, and with the spanwise couple the element sum's change is within
    0.0105 N·m of the lattice's at every state (measured 0.0094 at most). Without the couple it
    misses by up to 0.0136 N·m."""
    for row in increments[DEFAULT]:
        assert row["bet_moment"]["pitch"] < -0.014
        assert abs(row["bet"]["pitch"] - row["lattice"]["pitch"]) < 0.0105
    worst = max(abs(r["bet"]["pitch"] - r["lattice"]["pitch"]) for r in increments[NO_COUPLE])
    assert worst > 0.012
