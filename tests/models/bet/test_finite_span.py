"""Each arm's lifting line in the element sum (``BetOptions.finite_span``, docs/bet.md, "Finite
span of the arms").

Oracles: Prandtl's lifting line for an elliptic loading (the lift of a wing of aspect ratio A
is ``1/(1 + a₀/(πA))`` of the two-dimensional lift, its induced drag ``L²/(q·π·b²)``), the
aspect ratio of a rectangle and of a trapezoid (``b²/S``), and the option switched off giving
the two-dimensional element sum bit for bit. The UVLM comparison of the whole model is in
tests/reference/test_inflow_choice.py.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from boomsim.airfoil.polar import Polar
from boomsim.geometry.elements import discretize, mass_properties
from boomsim.geometry.planform import Arm, Planform
from boomsim.models.bet import kernel as k
from boomsim.models.bet.params import (
    Air,
    BetOptions,
    LinearSection,
    TabulatedSection,
    arm_aspect_ratios,
    pack_params,
)

RHO = 1.225
LENGTH, CHORD = 0.2, 0.04  # one arm: A = 5


def _straight_wing(tip_chord=None):
    """Two arms at 0° and 180°: a straight wing along x whose arms lead toward ±y."""
    arms = tuple(
        Arm(length_m=LENGTH, root_chord_m=CHORD, tip_chord_m=tip_chord, azimuth_deg=a)
        for a in (0.0, 180.0)
    )
    return Planform(arms=arms, thickness_m=0.002, mass_kg=0.05)


def _params(section, finite, planform=None, n=16):
    p = planform or _straight_wing()
    return pack_params(
        discretize(p, n, "midpoint"),
        mass_properties(p),
        section,
        Air(density_kgpm3=RHO),
        options=BetOptions(finite_span=finite),
    )


def _arm0_loads(params, speed, alpha):
    """Loads of the arm that meets the flow at its leading edge (+y), the other arm's elements
    taken out by moving the air along +y in the body frame with spin 0: arm 0 leads toward +y
    (its flow is forward), arm 1 toward −y (reversed); a section with k0 = kα = 0 and no drag
    carries nothing in reversed flow."""
    vy = speed * math.cos(alpha)
    vz = -speed * math.sin(alpha)  # the air arrives from below: positive incidence
    return k.body_loads(params, 0.0, vy, vz, 0.0, 0.0, 0.0)


def test_aspect_ratio_of_a_rectangle_and_a_trapezoid():
    g = discretize(_straight_wing(), 16, "midpoint")
    np.testing.assert_allclose(arm_aspect_ratios(g), [LENGTH / CHORD] * 2, rtol=1e-13)
    tip = 0.02
    g = discretize(_straight_wing(tip_chord=tip), 16, "midpoint")
    area = LENGTH * 0.5 * (CHORD + tip)
    np.testing.assert_allclose(arm_aspect_ratios(g), [LENGTH**2 / area] * 2, rtol=1e-13)


@pytest.mark.parametrize("alpha_deg", [0.0, 4.0])
def test_linear_section_lift_and_induced_drag_are_prandtls(alpha_deg):
    """A linear section (Cl0 0.3, slope 2π, forward flow only, no profile drag): the finite-span
    lift is ``1/(1 + 2/A)`` of the two-dimensional lift and the drag grows by ``L²/(q·π·b²)``."""
    section = LinearSection(0.3, 2.0 * math.pi, 0.0, 0.0, 0.0, in_plane_lift=True)
    two_d = _arm0_loads(_params(section, False), 20.0, math.radians(alpha_deg))
    finite = _arm0_loads(_params(section, True), 20.0, math.radians(alpha_deg))
    f = 1.0 / (1.0 + 2.0 / (LENGTH / CHORD))
    assert finite[2] == pytest.approx(f * two_d[2], rel=1e-12)
    # the in-plane force (along +y, the flight direction) loses f of the lift's tilt and gains
    # the induced drag; with the small-angle lift tilted by w/|V_c| = tanα:
    lift = finite[2]
    q = 0.5 * RHO * 20.0**2 * math.cos(math.radians(alpha_deg)) ** 2  # chordwise dynamic pressure
    induced = lift**2 / (q * math.pi * LENGTH**2)
    assert finite[1] == pytest.approx(f * two_d[1] - induced, rel=1e-10, abs=1e-15)


def test_tabulated_section_lift_factor_and_induced_drag_coefficient():
    """A tabulated section at zero incidence: cl × 1/(1 + 2π/(πA)), cd + cl²/(πA)."""
    alpha = np.linspace(-180.0, 180.0, 361)
    cl = 0.4 + 2.0 * math.pi * np.radians(np.clip(alpha, -10, 10))
    cd = np.full(alpha.size, 0.02)
    cm = np.zeros(alpha.size)
    fwd = Polar(alpha, cl, cd, cm, source="test", re=None, flow="forward")
    rev = Polar(alpha, cl * 0.0, cd * 0.0, cm, source="test", re=None, flow="reversed")
    section = TabulatedSection.from_polars(fwd, rev)
    two_d = _arm0_loads(_params(section, False), 20.0, 0.0)
    finite = _arm0_loads(_params(section, True), 20.0, 0.0)
    a = LENGTH / CHORD
    f = 1.0 / (1.0 + 2.0 / a)
    assert finite[2] == pytest.approx(f * two_d[2], rel=1e-12)
    q_s = 0.5 * RHO * 20.0**2 * LENGTH * CHORD
    cl_eff = f * 0.4
    assert -finite[1] == pytest.approx(q_s * (0.02 + cl_eff**2 / (math.pi * a)), rel=1e-12)
    assert -two_d[1] == pytest.approx(q_s * 0.02, rel=1e-12)


def test_option_off_packs_no_loss_and_the_finite_branch_reduces_to_it():
    """``finite_span`` off packs k = 0, f = 1 and takes the old code path (its bits are the
    stored flight records', tests/regression); the finite-span branch with those same k = 0,
    f = 1 gives the two-dimensional loads to rounding (1e-13 of the largest), so the branch adds
    nothing but the lifting line."""
    section = LinearSection(0.3, 5.0, -1.0, 1.0, 0.01, in_plane_lift=True)
    off = _params(section, False)
    assert np.all(off.elements[:, 18] == 0.0) and np.all(off.elements[:, 19] == 1.0)
    state = (-3.0, 14.0, -2.0, 0.4, -0.2, 60.0)
    two_d = np.array(k.body_loads(off, *state))
    finite_branch = np.array(k.body_loads(off._replace(finite_span=True), *state))
    on = np.array(k.body_loads(_params(section, True), *state))
    scale = np.abs(two_d[:6]).max()
    np.testing.assert_allclose(finite_branch[:6], two_d[:6], rtol=0, atol=1e-13 * scale)
    assert np.abs(on[:6] - two_d[:6]).max() > 0.05 * scale  # the loss itself is not small


def test_finite_span_removes_energy_it_never_adds():
    """The induced drag is a drag: in steady translation the in-plane force of the finite arm is
    never more forward than f times the two-dimensional one (for every incidence sign)."""
    section = LinearSection(0.3, 2.0 * math.pi, 0.0, 0.0, 0.0, in_plane_lift=True)
    f = 1.0 / (1.0 + 2.0 / (LENGTH / CHORD))
    for alpha_deg in (-6.0, -2.0, 0.0, 3.0, 8.0):
        two_d = _arm0_loads(_params(section, False), 15.0, math.radians(alpha_deg))
        finite = _arm0_loads(_params(section, True), 15.0, math.radians(alpha_deg))
        assert finite[1] <= f * two_d[1] + 1e-15
