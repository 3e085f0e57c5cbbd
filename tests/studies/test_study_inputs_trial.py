"""Inputs a studies trial of 2026-12-25 found let through to every case (each would fail) or to
Python's own messages. Oracle: the schema's types and ranges, and the paper model's own check
(0 < θ < 90, Eq. 21)."""

from __future__ import annotations

import pytest

import boomsim
from boomsim.config import ConfigError
from boomsim.studies.distributions import Triangular, Uniform
from boomsim.studies.montecarlo import check_dispersions
from boomsim.studies.sweep import check_values
from boomsim.studies.tune import tune_bounds

BASE = boomsim.default_config()


def test_a_vector_key_is_not_a_number_to_vary():
    with pytest.raises(ConfigError, match=r"air\.wind_mps: not a number to vary"):
        check_dispersions(BASE, {"air.wind_mps": Uniform(0.0, 1.0)})
    with pytest.raises(ConfigError, match=r"air\.wind_mps: not a number to vary"):
        tune_bounds(BASE, ["air.wind_mps"], {"air.wind_mps": (0.0, 2.0)})


def test_the_paper_models_launch_angle_bound_is_checked_before_a_study():
    with pytest.raises(ConfigError, match=r"no draw lies inside .* \(0, 90\)"):
        check_dispersions(BASE, {"throw.launch_angle_deg": Uniform(91.0, 100.0)})
    said = check_dispersions(BASE, {"throw.launch_angle_deg": Uniform(80.0, 100.0)})
    assert len(said) == 1 and "lie outside the key's allowed range (0, 90)" in said[0]
    assert (
        check_dispersions(  # the 6-DOF model flies it
            boomsim.override(BASE, {"model.name": "bet"}),
            {"throw.launch_angle_deg": Uniform(80.0, 100.0)},
        )
        == []
    )
    with pytest.raises(ConfigError, match=r"throw\.launch_angle_deg = 95: allowed range \(0, 90\)"):
        check_values(BASE, {"throw.launch_angle_deg": [70.0, 95.0]})


def test_a_whole_number_key_takes_whole_numbers_and_is_not_tuned():
    with pytest.raises(ConfigError, match=r"solver\.max_steps = 100\.5: a whole number"):
        check_values(BASE, {"solver.max_steps": [100.5, 2000]})
    check_values(BASE, {"solver.max_steps": [100, 2000.0]})
    with pytest.raises(ConfigError, match="is a whole number; tune searches real-valued keys"):
        tune_bounds(BASE, ["solver.max_steps"], {"solver.max_steps": (100, 5000)})


def test_a_key_tuned_twice_is_refused():
    with pytest.raises(ConfigError, match=r"throw\.speed_mps is given twice"):
        tune_bounds(BASE, ["throw.speed_mps", "throw.speed_mps"], None)


def test_a_distribution_whose_width_overflows_is_refused():
    with pytest.raises(ValueError, match=r"width high − low must be a finite number"):
        Uniform(-1e308, 1e308)
    with pytest.raises(ValueError, match=r"width high − low must be a finite number"):
        Triangular(-1e308, 0.0, 1e308)
    assert Uniform(-1e307, 1e307).high == 1e307
