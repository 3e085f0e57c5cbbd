"""The blade-element model's induced-inflow options against the vortex-lattice reference.

Oracle: the stored revolution-averaged loads of the unsteady vortex lattice (uvlm.py, verified
in test_uvlm_oracle.py) in tests/data/aero_reference/uvlm_reference.json, made by
scripts/make_aero_reference.py, for two flat-plate boomerangs over μ ∈ {0.6, 1, 1.5, 2.5} and
disc incidence ∈ {0°, 5°, 10°} at 20 m/s. The element sum is evaluated at the same states with
the same flat-plate section (_boomerangs.py); the error of a load is its normalised RMS error
over a boomerang's 12 states, √Σ(bet − ref)² / √Σref² (docs/validation-aero.md, §4).
"""

from __future__ import annotations

import json
from pathlib import Path

import _boomerangs as B
import pytest

DATA = Path(__file__).resolve().parents[1] / "data" / "aero_reference" / "uvlm_reference.json"

#: The option docs/validation-aero.md recommends, and the bounds on its errors (the measured
#: 0.51/0.40, 1.23/0.97, 0.71/0.67, 0.54/0.65, 2.45/1.83 for the two-/tri-blader, rounded up;
#: they are large because no option models the arms' own tip and root vortices, §4).
RECOMMENDED = "uniform"
BOUNDS = {"lift": 0.55, "h_force": 1.35, "roll": 0.75, "pitch": 0.70, "spin_torque": 2.6}


@pytest.fixture(scope="module")
def reference():
    return json.loads(DATA.read_text())


@pytest.fixture(scope="module")
def table(reference):
    return B.compare(reference)


def test_reference_holds_the_grid_and_its_inputs(reference):
    states = reference["states"]
    assert len(states) == 24
    for s in states:
        assert s["boomerang"] in B.BOOMERANGS
        assert s["speed_mps"] == 20.0 and s["spin_radps"] > 0
        assert set(s["loads"]) == set(B.LOADS)
    assert reference["settings"]["n_rev"] >= 3


def test_recommended_option_errors_within_bounds(table):
    for bname in B.BOOMERANGS:
        err = table[RECOMMENDED][bname]["error"]
        for load, bound in BOUNDS.items():
            assert err[load] < bound, (bname, load, err[load])


def test_momentum_inflow_is_closer_than_none(table):
    """The evidence that is clear: with either momentum inflow the lift, the H force, the rolling
    moment and the spin torque are closer to the reference than without (by a factor 1.3–2.2),
    for both boomerangs."""
    for bname in B.BOOMERANGS:
        none = table["none"][bname]["error"]
        for option in ("uniform", "pitt-peters"):
            err = table[option][bname]["error"]
            for load in ("lift", "h_force", "roll", "spin_torque"):
                assert err[load] < 0.8 * none[load], (option, bname, load)


def test_gradient_trades_the_pitching_moment_for_a_side_force(table):
    """The Pitt–Peters gradient halves the pitching-moment error of uniform inflow (0.54 → 0.27,
    0.65 → 0.25) but its in-plane lift makes a side force 2.5–9 times the lattice's (error
    2.5–9.3, against 1.0 for the zero side force of uniform inflow); lift, H force, roll and
    spin torque change by under 0.15 in error."""
    for bname in B.BOOMERANGS:
        pp = table["pitt-peters"][bname]["error"]
        uniform = table["uniform"][bname]["error"]
        assert pp["pitch"] < 0.6 * uniform["pitch"]
        assert pp["side_force"] > 2.0 * uniform["side_force"]
        for load in ("lift", "h_force", "roll", "spin_torque"):
            assert abs(pp[load] - uniform[load]) < 0.15, (bname, load)
