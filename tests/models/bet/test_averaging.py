"""The paper's averaged loads are the revolution average of the instantaneous BET loads.

Oracle: ``boomsim.averaged_loads`` (Eqs 6–9, 13–14 extended to all χ, checked against quadrature
of the defining integrals in ``boomsim.aero``) versus the mean of the compiled element loads over
720 azimuths, on the paper's geometry: two radial blades starting at the centre (mid-chord line
through the centre), lift at the quarter chord from the edge that meets the flow
(R_offset = C/4), the linear-constant section with the pitch folded into Cl0+.
"""

import math

import numpy as np
import pytest

import boomsim
from boomsim.models.bet import (
    PRESETS,
    Air,
    BetOptions,
    LinearSection,
    TabulatedSection,
    discretize,
    instantaneous_disc_loads,
    mass_properties,
    pack_params,
    revolution_average,
)

RADIUS, CHORD, RHO, SPEED = 0.15, 0.04, 1.225, 20.0
CL0, CLA = 0.38, 5.3


@pytest.fixture(scope="module")
def geometry():
    return discretize(PRESETS["paper-typical"], 200)


@pytest.fixture(scope="module")
def mass():
    return mass_properties(PRESETS["paper-typical"])


def _reference(chi, k0, ka, alpha, cl0, cla):
    return boomsim.averaged_loads(
        density_kgpm3=RHO,
        speed_mps=SPEED,
        omega_radps=chi * SPEED / RADIUS,
        radius_m=RADIUS,
        chord_m=CHORD,
        lift_offset_m=CHORD / 4,
        cl0_plus=cl0,
        cla_plus_per_rad=cla,
        disk_aoa_rad=alpha,
        k0=k0,
        ka=ka,
        blades=2,
    )


@pytest.mark.parametrize("chi", [0.3, 0.47, 0.8, 1.0, 1.3, 2.0, 3.0])
@pytest.mark.parametrize("k0, ka", [(-1.0, -1.0), (1.0, 1.0), (-1.0, 1.0), (0.5, -2.0), (2.0, 0.0)])
def test_revolution_average_matches_closed_forms(geometry, mass, chi, k0, ka):
    alpha = 0.06
    section = LinearSection(cl0_plus=CL0, cla_plus_per_rad=CLA, k0=k0, ka=ka, cd0=0.01)
    params = pack_params(geometry, mass, section, Air(density_kgpm3=RHO))
    bet = revolution_average(params, SPEED, chi * SPEED / RADIUS, alpha, n_azimuth=720)
    ref = _reference(chi, k0, ka, alpha, CL0, CLA)
    part0 = _reference(chi, k0, ka, alpha, CL0, 0.0)
    part_a = _reference(chi, k0, ka, alpha, 0.0, CLA)
    for name in ("lift_n", "roll_nm", "pitch_nm"):
        scale = abs(getattr(part0, name)) + abs(getattr(part_a, name))
        error = abs(getattr(bet, name) - float(getattr(ref, name)))
        assert error <= 5e-3 * scale, (name, getattr(bet, name), float(getattr(ref, name)))


def test_instantaneous_signs_follow_conventions(geometry, mass):
    # k0 = 1, α = 0: the advancing blade (ψ = 0, along +Y) carries more lift -> M_X > 0; the lift
    # sits a quarter chord ahead of the blade axis -> M_Y > 0 on average.
    params = pack_params(geometry, mass, LinearSection(0.4, 5.0, 1.0, 1.0), Air(RHO))
    at0 = instantaneous_disc_loads(params, SPEED, 2 * math.pi * 10, 0.0)
    assert at0.lift_n > 0 and at0.roll_nm > 0
    mean = revolution_average(params, SPEED, 2 * math.pi * 10)
    assert mean.pitch_nm > 0
    # ψ = π/2: both blades along the flight line see V_c = rω on both sides: no roll.
    quarter = instantaneous_disc_loads(params, SPEED, 2 * math.pi * 10, 0.5 * math.pi)
    assert abs(quarter.roll_nm) < 1e-12 * abs(at0.roll_nm) + 1e-15


def test_tabulated_constant_polars_equal_linear_at_zero_incidence(geometry, mass):
    # With w = 0 (α = 0, pure spin and translation in the disc plane), a tabulated section with
    # constant cl (forward 0.5, reversed -0.3) must give the linear model with k0 = -0.6.
    a = np.linspace(-math.pi, math.pi, 73)
    ones = np.ones_like(a)
    table = TabulatedSection(a, 0.5 * ones, 0.0 * ones, a, -0.3 * ones, 0.0 * ones)
    lin = LinearSection(cl0_plus=0.5, cla_plus_per_rad=3.0, k0=-0.6, ka=1.0, cd0=0.0)
    for chi in (0.4, 1.7):
        omega = chi * SPEED / RADIUS
        # the sharp edge switch: the linear model's own (docs/bet.md, "Smoothed edge switch")
        sharp = BetOptions(switch_band_mps=0.0)
        p_tab = pack_params(geometry, mass, table, Air(RHO), options=sharp)
        p_smooth = pack_params(geometry, mass, table, Air(RHO))
        p_lin = pack_params(geometry, mass, lin, Air(RHO))
        band = BetOptions().switch_band_mps
        for psi in (0.0, 1.0, 2.5, 3.0):
            lt = instantaneous_disc_loads(p_tab, SPEED, omega, psi)
            ll = instantaneous_disc_loads(p_lin, SPEED, omega, psi)
            assert lt.lift_n == pytest.approx(ll.lift_n, rel=1e-12)
            assert lt.roll_nm == pytest.approx(ll.roll_nm, rel=1e-12, abs=1e-15)
            assert lt.pitch_nm == pytest.approx(ll.pitch_nm, rel=1e-12, abs=1e-15)
            # Smoothed: only elements with |V_c| < δ change, each by at most
            # ½ρ·C·dr·δ²·(|cl+| + |cl-|) (independent bound from the blend weights).
            side = np.where(geometry.arm == 0, 1.0, -1.0)  # blade 2 at ψ + π
            vc = SPEED * math.cos(psi) * side + omega * np.linalg.norm(geometry.r_b, axis=1)
            inside = np.abs(vc) < band
            bound = np.sum(RHO * 0.5 * geometry.chord * geometry.dr * band**2 * 0.8 * inside)
            ls = instantaneous_disc_loads(p_smooth, SPEED, omega, psi)
            assert abs(ls.lift_n - lt.lift_n) <= bound + 1e-14
