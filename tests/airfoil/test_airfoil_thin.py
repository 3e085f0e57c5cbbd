"""Thin-airfoil theory oracles and the k0/kα definitions (docs/conventions.md)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import boomsim.airfoil as af

X = 0.5 * (1.0 - np.cos(np.linspace(0.0, np.pi, 241)))


def _arc_section(h: float, thickness: float = 0.01) -> af.Section:
    """Circular-arc mean line of camber ratio h, uniform thickness (blunt, fore-aft symmetric)."""
    radius = (0.25 + h * h) / (2.0 * h)
    z = np.sqrt(radius**2 - (X - 0.5) ** 2) - (radius - h)
    return af.section_from_camber(X, z, np.full_like(X, thickness), name=f"arc{h}")


def test_flat_plate_lift_slope_is_two_pi_and_zero_lift_at_zero():
    p = af.compute_polar("flat-plate", "thin", None, [-4.0, 0.0, 4.0])
    ta = af.thin_airfoil(af.flat_plate())
    assert ta.alpha_l0_rad == pytest.approx(0.0, abs=1e-12)
    assert ta.cla_per_rad == 2.0 * np.pi
    np.testing.assert_allclose(p.cl, 2.0 * np.pi * np.deg2rad([-4.0, 0.0, 4.0]), atol=1e-12)
    assert p.cm == pytest.approx(0.0, abs=1e-12)


def test_symmetric_section_has_zero_alpha_l0():
    ta = af.thin_airfoil(af.naca4("0012"))
    assert ta.alpha_l0_rad == pytest.approx(0.0, abs=1e-12)
    assert ta.cm_c4 == pytest.approx(0.0, abs=1e-12)


@pytest.mark.parametrize("h", [0.01, 0.02, 0.04])
def test_circular_arc_alpha_l0_is_minus_two_h(h):
    # Oracle: Glauert, z' = 4h·cosθ to first order in h: A1 = 4h, A2 = 0, so
    # α_L0 = −2h [rad] and Cm_c/4 = (π/4)(A2 − A1) = −πh. The exact arc's slope is larger by a
    # relative 2h² (measured 1.99–2.01 h² at these h): the bound holds the first order to that
    ta = af.thin_airfoil(_arc_section(h))
    assert ta.alpha_l0_rad == pytest.approx(-2.0 * h, rel=2.2 * h * h)
    assert ta.cm_c4 == pytest.approx(-np.pi * h, rel=2.2 * h * h)


def test_naca2412_matches_textbook():
    # Oracle: Abbott & von Doenhoff / Anderson (Fundamentals of Aerodynamics, ex. 4.6):
    # thin-airfoil theory gives α_L0 = −2.08°, Cm_c/4 = −0.053 for NACA 2412.
    ta = af.thin_airfoil(af.naca4("2412"))
    assert np.rad2deg(ta.alpha_l0_rad) == pytest.approx(-2.08, abs=0.05)
    assert ta.cm_c4 == pytest.approx(-0.053, abs=0.002)


def test_fore_aft_symmetric_camber_gives_k0_one_at_zero_pitch():
    c = af.section_constants(_arc_section(0.03), "thin", pitch_deg=0.0)
    assert c.cl0_plus > 0.3
    assert c.k0 == pytest.approx(1.0, abs=1e-14)  # measured 4.4e-16
    assert c.k_alpha == 1.0


@settings(max_examples=15, deadline=None)
@given(
    b1=st.floats(-0.03, 0.03),
    b2=st.floats(-0.02, 0.02),
    b3=st.floats(-0.01, 0.01),
    pitch=st.floats(-10.0, 10.0),
)
def test_thin_k_alpha_is_one_for_any_camber_line(b1, b2, b3, pitch):
    theta = np.arccos(1.0 - 2.0 * X)
    z = b1 * np.sin(theta) + b2 * np.sin(2 * theta) + b3 * np.sin(3 * theta)
    sec = af.section_from_camber(X, z, np.full_like(X, 0.01))
    c = af.section_constants(sec, "thin", pitch_deg=pitch)
    assert c.k_alpha == 1.0
    assert c.cla_plus_per_rad == pytest.approx(2 * np.pi)
    # forward and reversed slopes from the polars themselves, too
    rev = af.compute_polar(sec, "thin", None, [-1.0, 1.0], "reversed")
    assert (rev.cl[1] - rev.cl[0]) / np.deg2rad(2.0) == pytest.approx(2 * np.pi, rel=1e-9)


@pytest.mark.parametrize("section", ["standard", "naca2412"])
def test_pitch_moves_cl0_plus_up_and_cl0_minus_down(section):
    p = 5.0
    c0 = af.section_constants(section, "thin", pitch_deg=0.0)
    c5 = af.section_constants(section, "thin", pitch_deg=p)
    step = 2 * np.pi * np.deg2rad(p)
    # measured 2.2e-16 and 0 relative: a pitch is a rotation of the chord line only
    assert c5.cl0_plus - c0.cl0_plus == pytest.approx(step, rel=1e-13)
    assert c5.cl0_minus - c0.cl0_minus == pytest.approx(-step, rel=1e-13)


def test_standard_section_reversed_camber_sits_aft():
    # Mirroring moves the flat-bottom section's camber aft: more lift at zero incidence, k0 > 1.
    c = af.section_constants("standard", "thin", pitch_deg=0.0)
    assert c.cl0_plus > 0.1
    assert c.k0 is not None and c.k0 > 1.0


def test_flat_plate_k0_is_none_at_zero_pitch_and_minus_one_when_pitched():
    assert af.section_constants("flat-plate", "thin", pitch_deg=0.0).k0 is None
    c = af.section_constants("flat-plate", "thin", pitch_deg=5.0)
    assert c.k0 == pytest.approx(-1.0, abs=1e-14)  # pure pitch reversal (measured exactly −1)
    assert c.k_alpha == 1.0


def test_reynolds_number_from_the_typical_blade():
    assert af.reynolds_number() == pytest.approx(0.04 * 20.0 / 1.5e-5, rel=1e-9)
    with pytest.raises(af.AirfoilInputError, match="chord_m"):
        af.reynolds_number(chord_m=-1.0)
    with pytest.raises(af.AirfoilInputError, match=r"pitch_deg: 40\.0 is outside \[-15, 15\]"):
        af.section_constants(pitch_deg=40.0)
