"""The couple of the flow along an arm's span on the arm's chordwise vorticity
(``BetOptions.spanwise_couple``, docs/bet.md, "The spanwise flow's couple").

Oracle: the closed form. The bound vorticity of a lifting blade turns chordwise where its
circulation changes along the span; the spanwise flow ``W`` crossing it loads the blade
``ρ·W·∂G/∂y`` per unit span, ``G = ∫Γ(x) dx = Γ·(c − x_cp)``, which integrates to no force and a
couple ``−t·ρ·(u·e_s)·∫G dy`` about the chord line (``u`` the element's velocity relative to
the air, ``e_s = t × n``). With ``Γ = ½·U·c·Cl`` and the centre of pressure
``x_cp = c/4 − c·Cm/Cl`` from the edge that meets the flow, ``ρG = ½ρ·U·c²·(0.75·Cl + Cm)``.
On a straight wing every element sees the same flow, so the couple is the closed form times the
span. The vortex lattice's yawed wing, which carries the same couple, is in
tests/reference/test_uvlm_oracle.py.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from boomsim.geometry.elements import discretize, mass_properties
from boomsim.geometry.planform import Arm, Planform
from boomsim.models.bet import kernel as k
from boomsim.models.bet.params import Air, BetOptions, LinearSection, TabulatedSection, pack_params

RHO = 1.225
LENGTH, CHORD = 0.2, 0.04


def _wing():
    """Arms at 0° and 180°: a straight wing along x; arm 0 leads toward +y, arm 1 toward −y."""
    arms = tuple(Arm(length_m=LENGTH, root_chord_m=CHORD, azimuth_deg=a) for a in (0.0, 180.0))
    return Planform(arms=arms, thickness_m=0.002, mass_kg=0.05)


def _params(section, couple, finite=False):
    p = _wing()
    return pack_params(
        discretize(p, 16, "midpoint"),
        mass_properties(p),
        section,
        Air(density_kgpm3=RHO),
        options=BetOptions(spanwise_couple=couple, finite_span=finite),
    )


def _constant_table(cl, cm):
    """Forward flow: constant ``cl``, ``cm``, no drag; reversed flow carries nothing."""
    a = np.linspace(-math.pi, math.pi, 361)
    one = np.ones((1, a.size))
    zero = np.zeros((1, a.size))
    return TabulatedSection(a, cl * one, zero, a, zero, zero, cm * one, zero, None)


# the body moves along −x (the air comes from −x: arm 0's root end is upwind) and toward +y
# (arm 0's flow is forward), the air arriving a little from below
STATE = (-15.0, 12.0, -1.0)


@pytest.mark.parametrize("finite", [False, True])
def test_linear_section_couple_is_the_closed_form(finite):
    """Linear section carried by arm 0 alone (k0 = kα = 0, no drag): the option adds to the
    moment ``−t·(u·e_s)·0.75·c·F_n/|V_c|`` = ``(0, −v_x·0.75·c·F_z/v_y, 0)`` (``ρΓ·dr = F_n/|V_c|``
    for each element) and leaves the force alone. The wing has no spin, so every element sees
    the same flow and the sum is exact to round-off."""
    section = LinearSection(0.4, 2.0 * math.pi, 0.0, 0.0, 0.0, in_plane_lift=True)
    off = np.array(k.body_loads(_params(section, False, finite), *STATE, 0.0, 0.0, 0.0)[:6])
    on = np.array(k.body_loads(_params(section, True, finite), *STATE, 0.0, 0.0, 0.0)[:6])
    vx, vy, _ = STATE
    np.testing.assert_array_equal(on[:3], off[:3])
    fz = off[2]
    assert fz > 0.1
    want = np.array([0.0, -vx * 0.75 * CHORD * fz / vy, 0.0])
    np.testing.assert_allclose(on[3:] - off[3:], want, rtol=1e-12, atol=1e-15)
    # the load moves toward the upwind (root) end of arm 0: M_y = −Σ x·F_z grows
    assert want[1] > 0.0


def test_tabulated_section_couple_uses_the_centre_of_pressure():
    """Constant Cl 0.5 and Cm −0.1 in forward flow (arm 0), nothing reversed (arm 1): the couple
    is ``−v_x·½ρ·c·L·U·c·(0.75·Cl + Cm)`` about y, ``U`` the in-plane speed ``√(v_y² + v_z²)``."""
    cl, cm = 0.5, -0.1
    section = _constant_table(cl, cm)
    off = np.array(k.body_loads(_params(section, False), *STATE, 0.0, 0.0, 0.0)[:6])
    on = np.array(k.body_loads(_params(section, True), *STATE, 0.0, 0.0, 0.0)[:6])
    vx, vy, vz = STATE
    u = math.hypot(vy, vz)
    want_y = -vx * 0.5 * RHO * CHORD * LENGTH * u * CHORD * (0.75 * cl + cm)
    np.testing.assert_array_equal(on[:3], off[:3])
    np.testing.assert_allclose(on[3:] - off[3:], [0.0, want_y, 0.0], rtol=1e-12, atol=1e-15)


def test_no_couple_without_spanwise_flow():
    """Flow square to the span (v_x = 0): the option changes nothing, bit for bit."""
    section = _constant_table(0.5, -0.1)
    state = (0.0, 12.0, -1.0, 0.0, 0.0, 0.0)
    off = k.body_loads(_params(section, False), *state)[:6]
    on = k.body_loads(_params(section, True), *state)[:6]
    assert on == off
