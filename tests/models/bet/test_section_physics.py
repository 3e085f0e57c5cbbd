"""Section physics of the 6-DOF model (issue 14): Reynolds number, section moment, inflow
gradient, the linear section's in-plane lift.

Oracles: log-Re interpolation between two constant tables (an independent formula); the couple
``½ρU²C²·dr·cm`` and the centre of pressure of a section whose ``cm = −cl/4`` (at mid-chord: no
moment about the element's mid-chord point); Pitt–Peters' gradient in its hover limit (uniform
momentum theory) and edgewise limit (15π/32); the small-angle lift ⟂ the flow.
"""

import math

import numpy as np
import pytest

from boomsim.models.bet import (
    PRESETS,
    Air,
    BetOptions,
    LinearSection,
    TabulatedSection,
    discretize,
    kernel,
    mass_properties,
    pack_params,
)

PLANFORM = PRESETS["paper-typical"]
MASS = mass_properties(PLANFORM)
A = np.radians(np.linspace(-180.0, 180.0, 361))
ONES = np.ones_like(A)
SHARP = BetOptions(switch_band_mps=0.0)


def _one_element(section, options=SHARP):
    params = pack_params(discretize(PLANFORM, 1), MASS, section, Air(), options=options)
    return params._replace(elements=params.elements[:1].copy())


def _element_flow(params, vc, w):
    """Loads of the single element when the centre moves so that it sees ``(V_c, w)``."""
    el = params.elements[0]
    t, nrm = el[3:6], el[6:9]
    v = vc * t - w * nrm
    return np.array(kernel.body_loads(params, *v, 0.0, 0.0, 0.0)[:6])


def test_element_reynolds_number_interpolates_in_log_re():
    # Two tables, cl = 0.2 at Re 3e4 and 0.8 at Re 1e5, no drag: at the element's Re the lift
    # coefficient is 0.2 + 0.6·ln(Re/3e4)/ln(1e5/3e4), held beyond the ends.
    res = np.array([3e4, 1e5])
    section = TabulatedSection(
        A, np.array([0.2 * ONES, 0.8 * ONES]), np.zeros((2, A.size)),
        A, np.array([0.2 * ONES, 0.8 * ONES]), np.zeros((2, A.size)), reynolds=res,
    )  # fmt: skip
    params = _one_element(section)
    el = params.elements[0]
    air = Air()
    for vc in (5.0, 12.0, 20.0, 30.0, 60.0):
        re = air.density_kgpm3 * vc * el[9] / air.viscosity_pas
        cl = 0.2 + 0.6 * np.clip(math.log(re / 3e4) / math.log(1e5 / 3e4), 0.0, 1.0)
        lift = _element_flow(params, vc, 0.0) @ np.r_[el[6:9], 0, 0, 0]
        assert lift == pytest.approx(air.density_kgpm3 * el[12] * vc * vc * cl, rel=1e-12)


def test_one_reynolds_table_is_used_at_every_re():
    cl = 2 * np.pi * np.sin(A) * np.cos(A)
    single = TabulatedSection(A, cl, 0.02 * ONES, A, cl, 0.02 * ONES)
    stacked = TabulatedSection(
        A, np.array([cl, cl]), np.full((2, A.size), 0.02),
        A, np.array([cl, cl]), np.full((2, A.size), 0.02), reynolds=np.array([3e4, 1e5]),
    )  # fmt: skip
    a, b = _one_element(single), _one_element(stacked)
    for vc, w in ((20.0, 1.0), (-7.0, 2.0), (3.0, -4.0)):
        assert np.allclose(_element_flow(a, vc, w), _element_flow(b, vc, w), rtol=1e-14)


@pytest.mark.parametrize("vc", [15.0, -15.0])
def test_section_moment_is_the_cm_couple_about_the_span(vc):
    # cl = cd = 0, cm = −0.05: no force, a couple ½ρU²C²·dr·cm about t × nrm (nose up +) in
    # forward flow; in reversed flow the nose is the trailing edge: about −(t × nrm).
    section = TabulatedSection(
        A, 0 * ONES, 0 * ONES, A, 0 * ONES, 0 * ONES, forward_cm=-0.05 * ONES,
        reversed_cm=-0.05 * ONES,
    )  # fmt: skip
    params = _one_element(section)
    el = params.elements[0]
    loads = _element_flow(params, vc, 1.0)
    u2 = vc * vc + 1.0
    couple = Air().density_kgpm3 * el[12] * u2 * el[9] * -0.05 * np.sign(vc) * el[13:16]
    assert np.allclose(loads[:3], 0.0, atol=1e-15)
    assert np.allclose(loads[3:], couple, rtol=1e-12, atol=1e-15)


def test_cm_moves_the_centre_of_pressure_as_the_polar_says():
    # cm about the quarter chord = −cn/4 puts the centre of pressure at mid-chord: the element's
    # force then has no moment about its own mid-chord point r (forward and reversed flow). With
    # the flow along the chord line (w = 0, incidence = the blade pitch) and no drag, cn = cl.
    cl = 2 * np.pi * np.sin(A) * np.cos(A)
    section = TabulatedSection(
        A, cl, 0 * ONES, A, cl, 0 * ONES, forward_cm=-cl / 4, reversed_cm=-cl / 4
    )
    params = _one_element(section)
    r = params.elements[0][0:3]
    for vc in (20.0, -20.0, 10.0):
        loads = _element_flow(params, vc, 0.0)
        about_r = loads[3:] - np.cross(r, loads[:3])
        assert np.linalg.norm(about_r) < 1e-14 * np.linalg.norm(loads[:3])
        assert np.linalg.norm(loads[:3]) > 0.1  # a real lift (pitch 5°)


def test_inflow_gradient_limits():
    kx, ky = kernel.inflow_gradient(0.0, 0.05)  # hover: uniform inflow
    assert (kx, ky) == (0.0, 0.0)
    kx, _ = kernel.inflow_gradient(0.8, 0.0)  # edgewise: Pitt–Peters' 15π/32
    assert kx == pytest.approx(15 * math.pi / 32, rel=1e-15)
    for mu, lam in ((0.3, 0.05), (1.0, -0.2), (0.1, 0.4)):
        chi = math.atan(mu / abs(lam))
        assert kernel.inflow_gradient(mu, lam)[0] == pytest.approx(
            15 * math.pi / 32 * math.tan(chi / 2), rel=1e-13
        )


def _disc_params(gradient):
    options = BetOptions(induced_inflow=True, inflow_iterations=30, inflow_gradient=gradient)
    cl = 2 * np.pi * np.sin(A) * np.cos(A) + 0.4
    section = TabulatedSection(A, cl, 0.02 + ONES * 0, A, cl, 0.02 + ONES * 0)
    return pack_params(
        discretize(PRESETS["triblader-52g"], 20), MASS, section, Air(), None, options
    )


def test_inflow_gradient_in_hover_is_uniform_momentum_theory():
    on, off = _disc_params(True), _disc_params(False)
    spin = 2 * math.pi * 10
    a = kernel.body_loads(on, 0.0, 0.0, -1.0, 0.0, 0.0, spin)
    b = kernel.body_loads(off, 0.0, 0.0, -1.0, 0.0, 0.0, spin)
    assert a == pytest.approx(b, rel=1e-14, abs=1e-15)


def test_inflow_gradient_keeps_the_momentum_mean_and_changes_the_moments():
    on, off = _disc_params(True), _disc_params(False)
    v, spin = (-15.0, 4.0, -1.0), 2 * math.pi * 10
    *loads, v0 = kernel.body_loads(on, *v, 0.0, 0.0, spin)
    expected = loads[2] / (2 * on.rho * on.disc_area
                           * math.hypot(math.hypot(v[0], v[1]), v[2] + v0))  # fmt: skip
    assert v0 > 0.0 and v0 == pytest.approx(expected, rel=1e-9)
    uniform = kernel.body_loads(off, *v, 0.0, 0.0, spin)
    # more downwash at the rear, less at the front: the disc moment about the lateral axis changes
    assert abs(loads[3] - uniform[3]) + abs(loads[4] - uniform[4]) > 0.05 * abs(uniform[4])


def test_linear_in_plane_lift_is_the_lift_perpendicular_to_the_flow():
    # Small-angle lift L = q·(Cl0·V_c² + Clα·w·|V_c|) ⟂ the flow: its chordwise part L·w/|V_c|.
    base = LinearSection(0.4, 5.0, -1.0, 1.0, 0.0, in_plane_lift=False)
    with_lift = LinearSection(cl0_plus=0.4, cla_plus_per_rad=5.0, k0=-1.0, ka=1.0, cd0=0.0)
    a, b = _one_element(base), _one_element(with_lift)
    el = a[0][0]
    for vc, w in ((20.0, 1.0), (-20.0, 1.0), (15.0, -0.5)):
        la, lb = _element_flow(a, vc, w), _element_flow(b, vc, w)
        lift = la[:3] @ el[6:9]
        chordwise = (lb[:3] - la[:3]) @ el[3:6]
        assert chordwise == pytest.approx(lift * np.sign(vc) * w / abs(vc), rel=1e-12)


@pytest.mark.parametrize("vc", [23.0, -17.0, 0.2, -0.35])
def test_element_loop_reads_the_tables_as_numpy_interpolates(vc):
    """The element loop reads the tables itself (docs/bet.md, "Element loop written out"): its
    loads equal an independent evaluation with cl, cd, cm from ``np.interp`` of a non-uniform
    random table (lift ⟂ the flow, drag along it, the couple ``q·C·cm`` about the span, the
    force at the quarter chord of the edge that meets the flow), at incidences all round the
    circle (w up to 40× V_c: near ±90° and, reversed, near ±180°) and inside the switch band
    (|V_c| < 0.5 m/s: the two descriptions blended with weight ``(1 + s)/2``), to rounding
    (1e-14 of the largest load; measured 3e-15). The incidence uses the kernel's polynomial
    atan2 (2e-8 rad, tested on its own)."""
    rng = np.random.default_rng(7)
    grid = np.sort(np.concatenate([[-math.pi, math.pi], rng.uniform(-math.pi, math.pi, 60)]))
    cl, cd = rng.uniform(-1.5, 1.5, grid.size), rng.uniform(0.01, 1.2, grid.size)
    cm = rng.uniform(-0.2, 0.2, grid.size)
    section = TabulatedSection(
        grid, cl, cd, grid, cl[::-1], cd[::-1], forward_cm=cm, reversed_cm=cm[::-1]
    )
    band = BetOptions().switch_band_mps
    params = _one_element(section, BetOptions())
    el = params.elements[0]
    r, t, nrm, span = el[0:3], el[3:6], el[6:9], el[13:16]
    pitch, chord, qd = el[11], el[9], Air().density_kgpm3 * el[12]

    def flow_loads(vc, w, sg, c_l, c_d, c_m):
        """(F_t, F_n, couple) of one description: sg = +1 forward, −1 reversed."""
        a = sg * pitch + kernel.atan2(w, sg * vc)
        a = (a + math.pi) % (2.0 * math.pi) - math.pi
        u = math.hypot(vc, w)
        lift, drag, mom = (np.interp(a, grid, c) for c in (c_l, c_d, c_m))
        return (
            qd * u * (lift * sg * w - drag * vc),
            qd * u * (lift * sg * vc + drag * w),
            (qd * u * u * chord * mom),
        )

    for w in (-9.0, 0.3, 4.0, 11.0, 14.0 * abs(vc) + 8.0):
        x = max(-1.0, min(1.0, vc / band))
        s_b = 0.5 * x * (3.0 - x * x)
        blend = 0.5 * (1.0 + s_b)
        ft_f, fn_f, m_f = flow_loads(vc, w, 1.0, cl, cd, cm)
        ft_r, fn_r, m_r = flow_loads(vc, w, -1.0, cl[::-1], cd[::-1], cm[::-1])
        ft = blend * ft_f + (1.0 - blend) * ft_r
        fn = blend * fn_f + (1.0 - blend) * fn_r
        couple = blend * m_f - (1.0 - blend) * m_r
        force = ft * t + fn * nrm
        moment = np.cross(r + 0.25 * chord * s_b * t, force) + couple * span
        want = np.concatenate([force, moment])
        got = _element_flow(params, vc, w)
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-14 * np.abs(want).max())
