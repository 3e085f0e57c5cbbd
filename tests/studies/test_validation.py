"""``boomsim validate``: the fast cases through the CLI, the invariants holding, the energy.

Oracles: the invariants themselves (energy of a flight in still air never rises, beyond the
integrator's rtol; the mirrored flight); the mechanical energy of a hand-made state against the
textbook formula ½mv² + ½ωᵀIω + mgz.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from typer.testing import CliRunner

from boomsim import default_config, override
from boomsim.cli import app
from boomsim.models.bet.model import mass_properties_of
from boomsim.studies.validation import CASES, mechanical_energy, validate


@pytest.fixture(scope="module")
def fast_run(tmp_path_factory):
    out_dir = tmp_path_factory.mktemp("validate")
    result = CliRunner().invoke(app, ["validate", "--fast", "--json", "--out", str(out_dir)])
    return result, out_dir


def test_fast_cases_run_and_every_invariant_holds(fast_run):
    result, _ = fast_run
    assert result.exit_code == 0, result.output
    outcomes = json.loads(result.stdout)["outcomes"]
    fast = {c.name for c in CASES if c.fast}
    assert len(outcomes) >= len(fast)
    invariants = [o for o in outcomes if o["kind"] == "invariant"]
    assert invariants and all(o["verdict"] == "holds" for o in invariants), invariants
    for o in outcomes:
        assert o["source"] and o["inputs"] and o["published"]
        assert o["verdict"] in ("holds", "agrees", "differs")


def test_element_sum_has_the_thin_blade_balance(fast_run):
    """Oracle: the closed form of precession over turn rate for thin radial blades, k0 = +1."""
    rows = json.loads(fast_run[0].stdout)["outcomes"]
    (row,) = [o for o in rows if o["case"] == "launch balance, thin blades"]
    assert row["verdict"] == "agrees", row


def test_files_hold_the_same_outcomes(fast_run):
    result, out_dir = fast_run
    printed = json.loads(result.stdout)["outcomes"]
    assert json.loads((out_dir / "validation.json").read_text())["outcomes"] == printed
    lines = (out_dir / "validation.csv").read_text().splitlines()
    assert len(lines) == len(printed) + 1
    assert (out_dir / "validation.png").stat().st_size > 10_000


def test_reference_verdicts_follow_their_bands(fast_run):
    for o in json.loads(fast_run[0].stdout)["outcomes"]:
        if o["kind"] != "reference":
            continue
        inside = o["low"] <= o["boomsim"] <= o["high"]
        assert o["verdict"] == ("agrees" if inside else "differs"), o


def test_unknown_case_is_refused_with_the_known_ones():
    result = CliRunner().invoke(app, ["validate", "--only", "energy,nope"])
    assert result.exit_code == 2
    assert "nope" in result.output and "practice-triblader" in result.output
    with pytest.raises(ValueError, match="unknown validation case 'x'"):
        validate(only=["x"])


def test_mechanical_energy_of_a_known_state():
    config = override(default_config(), {"model.name": "bet", "boomerang.preset": "azuma-120"})
    mass = mass_properties_of(config)
    state = np.zeros((1, 14))
    state[0, 2] = 1.5  # height [m]
    state[0, 3:6] = (3.0, 4.0, 0.0)  # |v| = 5 m/s
    state[0, 6] = 1.0  # attitude quaternion (identity)
    state[0, 10:13] = (0.5, -0.2, 60.0)  # body angular velocity [rad/s]
    w = state[0, 10:13]
    expected = (
        0.5 * mass.mass_kg * 25.0
        + 0.5 * float(w @ mass.inertia_b @ w)
        + mass.mass_kg * config.air.gravity_mps2 * 1.5
    )
    assert math.isclose(mechanical_energy(config, state)[0], expected, rel_tol=1e-14)
