"""The incidence at the three-quarter chord: a rotation about the blade span changes the
normal air speed by ``(C/4)·ω_span·sgn(V_c)`` (thin-airfoil collocation point), for both flow
directions; a spin about the normal changes nothing (oracle: hand calculation)."""

import math

import numpy as np
import pytest

from boomsim.geometry.planform import Arm, Planform
from boomsim.models.bet import Air, LinearSection, discretize, kernel, mass_properties, pack_params

CHORD, LENGTH, CLA, SPEED, RHO = 0.04, 0.15, 5.5, 20.0, 1.225


def _params():
    planform = Planform(arms=(Arm(length_m=LENGTH, root_chord_m=CHORD),), thickness_m=0.002,
                        mass_kg=0.02)  # fmt: skip
    section = LinearSection(cl0_plus=0.0, cla_plus_per_rad=CLA, k0=1.0, ka=1.0, cd0=0.0)
    geometry = discretize(planform, 10)
    return pack_params(geometry, mass_properties(planform), section, Air(RHO, 9.81)), geometry


@pytest.mark.parametrize("direction", [1.0, -1.0], ids=["leading-edge flow", "reversed flow"])
def test_pitch_rate_about_the_span_lifts_at_the_three_quarter_chord(direction):
    params, geometry = _params()
    # The arm lies along body x; its leading edge faces +y (t = z × x). Air meets it along ∓t.
    omega_span = 3.0
    fz = kernel.body_loads(params, 0.0, direction * SPEED, 0.0, omega_span, 0.0, 0.0)[2]
    delta_w = 0.25 * CHORD * omega_span * direction
    expected = np.sum(0.5 * RHO * geometry.chord * geometry.dr) * CLA * delta_w * SPEED
    assert fz == pytest.approx(expected, rel=1e-12)
    assert math.copysign(1.0, fz) == direction


def test_spin_about_the_normal_adds_no_incidence():
    params, _ = _params()
    still = kernel.body_loads(params, 0.0, SPEED, 0.0, 0.0, 0.0, 0.0)[2]
    spinning = kernel.body_loads(params, 0.0, SPEED, 0.0, 0.0, 0.0, 40.0)[2]
    assert still == 0.0 and spinning == 0.0  # cl0 = 0 and no incidence either way
