"""The numerical choices that make the 6-DOF flight cheap (issue 14, docs/bet.md "Speed").

Oracles: the published error bound of the atan polynomial (Abramowitz & Stegun 4.4.49); exact
Gauss–Legendre quadrature of polynomials; continuity of the loads across the chordwise-flow
reversal (a bound from the blend weights); convergence of both error norms to the same
trajectory at tight tolerance.
"""

import math

import numpy as np
import pytest

from boomsim.geometry.elements import _span_rule
from boomsim.models.bet import (
    PRESETS,
    Air,
    BetOptions,
    TabulatedSection,
    discretize,
    initial_state,
    integrate_bet,
    kernel,
    mass_properties,
    pack_params,
)


def test_polynomial_atan2_is_within_the_published_bound():
    # A&S 4.4.49: |ε| ≤ 2e-8 on [0, 1]; the octant reduction keeps that bound everywhere.
    rng = np.random.default_rng(0)
    ys, xs = rng.normal(size=20_000), rng.normal(size=20_000) * rng.uniform(0.01, 100, 20_000)
    ys = np.concatenate([ys, [0.0, 1.0, -1.0, 1.0, 0.0, -0.0, 1e-300]])
    xs = np.concatenate([xs, [1.0, 1.0, -1.0, 0.0, -1.0, -1.0, 1.0]])
    errors = [abs(kernel.atan2(y, x) - math.atan2(y, x)) for y, x in zip(ys, xs, strict=True)]
    assert max(errors) <= 2e-8
    assert kernel.atan2(0.0, 0.0) == 0.0


@pytest.mark.parametrize("n", [2, 5, 8])
def test_gauss_stations_integrate_polynomials_exactly(n):
    # Gauss–Legendre with n stations is exact for degree ≤ 2n − 1: Σ w·s^k = 1/(k+1) on [0, 1];
    # the midpoint rule only to degree 1.
    s, w = _span_rule(n, "gauss")
    for k in range(2 * n):
        assert np.sum(w * s**k) == pytest.approx(1.0 / (k + 1), rel=1e-13)
    s, w = _span_rule(n, "midpoint")
    assert np.sum(w * s) == pytest.approx(0.5, rel=1e-14)
    assert abs(np.sum(w * s**2) - 1.0 / 3.0) == pytest.approx(1.0 / (12 * n * n), rel=1e-12)


def test_gauss_and_midpoint_share_span_and_tip():
    planform = PRESETS["paper-v120"]
    mid, gauss = discretize(planform, 20), discretize(planform, 8, placement="gauss")
    assert gauss.dr.sum() == pytest.approx(mid.dr.sum(), rel=1e-14)
    assert gauss.tip_radius_m == pytest.approx(mid.tip_radius_m, rel=1e-14)
    with pytest.raises(ValueError, match="placement = 'simpson'"):
        discretize(planform, 8, placement="simpson")


def _flat_plate(shift: float = 0.0) -> TabulatedSection:
    a = np.radians(np.linspace(-180.0, 180.0, 361))
    cl = 2 * np.pi * np.sin(a) * np.cos(a) + shift
    cd = 0.02 + 1.8 * np.sin(a) ** 2
    return TabulatedSection(a, cl, cd, a, cl - 2 * shift, cd)


def test_smoothed_switch_makes_the_loads_continuous_where_the_flow_reverses():
    # One element of the paper-typical stick; sweep the centre's velocity so that the element's
    # V_c crosses zero. Sharp: the loads jump (forward and reversed tables disagree by 2·shift
    # and the force point moves by C/2). Smoothed: the largest change between neighbouring
    # samples shrinks with the sample spacing (continuity), and outside |V_c| < δ both agree.
    planform = PRESETS["paper-typical"]
    geometry = discretize(planform, 1)
    mass = mass_properties(planform)
    section = _flat_plate(shift=0.3)
    sharp = pack_params(geometry, mass, section, Air(), options=BetOptions(switch_band_mps=0.0))
    smooth = pack_params(geometry, mass, section, Air(), options=BetOptions(switch_band_mps=0.5))
    elements = sharp.elements[:1].copy()  # element 0 only
    sharp = sharp._replace(elements=elements)
    smooth = smooth._replace(elements=elements)
    t = elements[0, 3:6]
    vcs = np.linspace(-1.0, 1.0, 4001)

    def loads(params, vc):
        v = vc * t + np.array([0.0, 0.0, -2.0])
        return np.array(kernel.body_loads(params, *v, 0.0, 0.0, 0.0)[:6])

    ls = np.array([loads(smooth, vc) for vc in vcs])
    lh = np.array([loads(sharp, vc) for vc in vcs])
    scale = np.max(np.abs(lh), axis=0) + 1e-30
    jump_sharp = np.max(np.abs(np.diff(lh, axis=0)) / scale)
    jump_smooth = np.max(np.abs(np.diff(ls, axis=0)) / scale)
    assert jump_sharp > 0.5  # the chordwise force flips sign with the lift
    assert jump_smooth < 5e-3  # 4000 samples over ±1 m/s: a continuous change
    outside = np.abs(vcs) >= 0.5
    assert np.array_equal(ls[outside], lh[outside])


def test_vector_and_component_norms_converge_to_the_same_flight():
    # Same equations, two ways of measuring the local error: at tight tolerance both reach the
    # same state (oracle: each other at 1e-10; measured 6.8e-7 m apart after 0.5 s). Every
    # vector is held to rtol (wobble_tolerance 1), as the component norm holds every component.
    planform = PRESETS["paper-v120"]
    params = pack_params(
        discretize(planform, 6, placement="gauss"), mass_properties(planform), _flat_plate()
    )
    y0 = initial_state(25.0, 2 * math.pi * 12, math.radians(70), 0.0, 1.8, math.radians(5))
    a = integrate_bet(
        params, y0, 0.5, 1e-10, 1e-12, use_events=False, error_norm="vector", wobble_tolerance=1.0
    )
    b = integrate_bet(params, y0, 0.5, 1e-10, 1e-12, use_events=False, error_norm="component")
    assert np.linalg.norm(a.y[-1, 0:3] - b.y[-1, 0:3]) < 1e-6
    with pytest.raises(ValueError, match="error_norm = 'max'"):
        integrate_bet(params, y0, 0.5, error_norm="max")


def test_group_scale_multiplies_a_groups_tolerance():
    """The grouped RMS norm with a component's tolerance times c is the norm with that
    component's error divided by c (oracle: the definition; two of ω's three components)."""
    from boomsim.numerics.dopri5 import _rms_norm_grouped

    rng = np.random.default_rng(2)
    groups = kernel.ERROR_GROUPS
    y, y_new, err = rng.normal(size=(3, groups.size))
    scale = np.ones(groups.size)
    scale[10:12] = 10.0
    divided = err / scale
    got = _rms_norm_grouped(err, y, y_new, 1e-5, 1e-7, groups, scale)
    want = _rms_norm_grouped(divided, y, y_new, 1e-5, 1e-7, groups)
    assert got == pytest.approx(want, rel=1e-14)
    assert got < _rms_norm_grouped(err, y, y_new, 1e-5, 1e-7, groups)


def test_the_wobble_tolerance_is_the_default_and_checked():
    """The default holds the wobble ω_x, ω_y to WOBBLE_TOLERANCE (10) × rtol: fewer evaluations
    than every component at rtol (the paper-v120 return: measured 6,356 against 8,552); a factor
    that is not a positive finite number is refused."""
    import boomsim
    from boomsim.models.bet.model import _initial_state, _params
    from boomsim.presets import returning_throw

    assert kernel.WOBBLE_TOLERANCE == 10.0
    config = boomsim.override(boomsim.default_config(), returning_throw("paper-v120"))
    params = _params(config)[0]
    y0 = _initial_state(config)
    default = integrate_bet(params, y0, 20.0, 1e-5, 1e-7)
    ten = integrate_bet(params, y0, 20.0, 1e-5, 1e-7, wobble_tolerance=10.0)
    assert default.nfev == ten.nfev
    one = integrate_bet(params, y0, 20.0, 1e-5, 1e-7, wobble_tolerance=1.0)
    assert np.array_equal(default.y, ten.y)
    assert default.nfev < 0.8 * one.nfev  # measured 0.74
    for bad in (0.0, -1.0, math.inf, math.nan):
        with pytest.raises(ValueError, match="wobble_tolerance"):
            integrate_bet(params, y0, 1.0, wobble_tolerance=bad)
