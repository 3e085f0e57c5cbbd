"""The disc normal of a 6-DOF flight in the throw frame (``boomsim.models.bet.attitude``).

Oracles: the release attitude of ``docs/conventions.md`` (no elevation, no incidence: the normal
is ``(0, sin θ, cos θ)`` for a right-handed throw, leaning to the thrower's left, whatever the
heading); the flight's own θ series, computed from the state by the model (``arccos n_z = θ``).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from boomsim.config import config_from_dict
from boomsim.models.bet.attitude import disc_normal_t
from boomsim.simulate import simulate


def _flight(**throw):
    throw = {"elevation_deg": 0.0, "disc_aoa_deg": 0.0, "launch_angle_deg": 70.0, **throw}
    config = {
        "boomerang": {"preset": "paper-v120"},
        "model": {"name": "bet"},
        "throw": throw,
        "solver": {"max_time_s": 0.5},
    }
    return simulate(config_from_dict(config))


@pytest.mark.parametrize("heading_deg", [0.0, 40.0, -150.0])
def test_release_normal_in_the_throw_frame(heading_deg):
    flight = _flight(heading_deg=heading_deg)
    n = disc_normal_t(flight)
    theta = math.radians(70.0)
    assert n[0] == pytest.approx([0.0, math.sin(theta), math.cos(theta)], abs=1e-12)
    assert np.allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-12)
    assert np.allclose(np.degrees(np.arccos(n[:, 2])), flight.series["theta_deg"], atol=1e-9)


def test_left_handed_is_the_mirror_image():
    right, left = disc_normal_t(_flight()), disc_normal_t(_flight(handedness="left"))
    assert np.allclose(left * [1.0, -1.0, 1.0], right, atol=1e-12)


def test_paper_flight_has_no_attitude():
    flight = simulate(config_from_dict({"solver": {"max_time_s": 0.5}}))
    with pytest.raises(ValueError, match="no 6-DOF attitude"):
        disc_normal_t(flight)
