"""Each arm's lifting line solved along its span (``span_loading = "lifting-line"``, docs/bet.md,
"Finite span of the arms").

Oracles: Prandtl's lifting line for an elliptic chord distribution (uniform downwash, the lift
ratio ``1/(1 + a₀/(πA))`` at every station); Glauert's sine-series solution of the same
equation (an independent method, written here) for a rectangular wing in uniform flow and for a
rotating arm whose onset speed grows along its span, and the element sum of a spinning two-arm
flat plate in still air against that series solution's thrust and induced-drag torque.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from boomsim.geometry.elements import discretize, mass_properties
from boomsim.geometry.planform import Arm, Planform
from boomsim.models.bet import kernel as k
from boomsim.models.bet.lifting_line import (
    LIFTING_LINE_PANELS,
    lifting_line_columns,
    lifting_line_ratio,
)
from boomsim.models.bet.params import Air, BetOptions, LinearSection, pack_params

A0 = 2.0 * math.pi
RHO = 1.225


def glauert(span, chord, onset, alpha, n_terms=60):
    """Γ(y) of Prandtl's equation ``Γ = ½·a₀·c·(U·α − w)`` on ``0 ≤ y ≤ span`` by Glauert's
    series ``Γ = 2·b·Σ A_n·sin nθ``, ``y = ½b(1 − cos θ)``, collocated at ``n_terms`` angles
    (the downwash ``w = Σ n·A_n·sin nθ / sin θ``; ``onset`` in m/s, so ``A_n`` carries it).

    Returns ``(gamma, downwash)``: callables of ``y`` [m²/s, m/s]."""
    theta = np.linspace(0.0, math.pi, n_terms + 2)[1:-1]
    n = np.arange(1, n_terms + 1)
    y = 0.5 * span * (1.0 - np.cos(theta))
    mu = A0 * chord(y) / (4.0 * span)
    matrix = np.sin(np.outer(theta, n)) * (1.0 + mu[:, None] * n[None, :] / np.sin(theta)[:, None])
    coeff = np.linalg.solve(matrix, mu * onset(y) * alpha)

    def angle(y):
        return np.arccos(np.clip(1.0 - 2.0 * np.asarray(y) / span, -1.0, 1.0))

    def gamma(y):
        return 2.0 * span * np.sin(np.outer(angle(y), n)) @ coeff

    def downwash(y):
        t = angle(y)
        return (np.sin(np.outer(t, n)) * n) @ coeff / np.sin(t)

    return gamma, downwash


def test_elliptic_chord_keeps_prandtls_ratio_everywhere():
    """An elliptic chord in uniform flow loads elliptically: Γ/Γ_2D = 1/(1 + a₀/(πA)) at every
    station (measured 4.5e-6 off at 160 panels)."""
    span, c0 = 0.2, 0.05
    aspect = span * span / (math.pi / 4.0 * c0 * span)
    expected = 1.0 / (1.0 + A0 / (math.pi * aspect))
    y = np.linspace(0.01, 0.19, 9)
    ratio = lifting_line_ratio(
        span,
        lambda s: c0 * np.sqrt(np.maximum(1.0 - (2.0 * s / span - 1.0) ** 2, 0.0)),
        np.ones_like,
        A0,
        y,
    )
    assert np.max(np.abs(ratio / expected - 1.0)) < 2e-5


@pytest.mark.parametrize("root_speed", [None, 0.02])
def test_lift_agrees_with_glauerts_series(root_speed):
    """A rectangular wing of A = 5 in uniform flow, and a rotating arm (onset ∝ r from a root at
    0.02 m): the lift ∫ρUΓ dy of the discrete lifting line within 1.5e-4 of the series solution
    (measured 7.8e-5 and 6e-5)."""
    span, chord = 0.2, 0.04

    def onset(y):
        return np.ones_like(y) if root_speed is None else root_speed + y

    y = np.linspace(0.0, span, 20001)
    strip = 0.5 * A0 * chord * onset(y)
    ratio = lifting_line_ratio(span, lambda s: np.full_like(s, chord), onset, A0, y)
    gamma, _ = glauert(span, lambda s: np.full_like(s, chord), onset, 1.0)
    lift_ll = np.trapezoid(onset(y) * ratio * strip, y)
    lift_series = np.trapezoid(onset(y) * gamma(y), y)
    assert lift_ll / lift_series == pytest.approx(1.0, abs=1.5e-4)


def test_convergence_in_the_number_of_panels():
    """The rectangular wing's lift converges as 1/n²: the error falls by 3.5–4.5 per doubling."""
    span, chord = 0.2, 0.04
    y = np.linspace(0.0, span, 4001)
    gamma, _ = glauert(span, lambda s: np.full_like(s, chord), np.ones_like, 1.0, n_terms=120)
    exact = np.trapezoid(gamma(y), y) / (0.5 * A0 * chord * span)
    errors = []
    for n in (40, 80, 160):
        ratio = lifting_line_ratio(span, lambda s: np.full_like(s, chord), np.ones_like, A0, y, n)
        errors.append(abs(np.trapezoid(ratio, y) / span - exact))
    assert 3.5 < errors[0] / errors[1] < 4.5 and 3.5 < errors[1] / errors[2] < 4.5
    assert LIFTING_LINE_PANELS >= 160


def _rotor(n, placement="gauss"):
    """Two radial arms at 0° and 180° from a root 0.02 m out, 0.19 m long, chord 0.04 m."""
    arms = tuple(
        Arm(
            length_m=0.19,
            root_chord_m=0.04,
            azimuth_deg=a,
            root_offset_m=(0.02 * math.cos(math.radians(a)), 0.02 * math.sin(math.radians(a))),
        )
        for a in (0.0, 180.0)
    )
    planform = Planform(arms=arms, thickness_m=0.002, mass_kg=0.05)
    return discretize(planform, n, placement), mass_properties(planform)


def test_spinning_plate_in_still_air_has_the_lifting_lines_thrust_and_torque():
    """Oracle: Glauert's series for an arm of onset Ωr. A flat plate pitched 2° spinning at
    60 rad/s in still air (no momentum inflow, no profile drag): the element sum's thrust is
    2·∫ρUΓ dy and its spin torque −2·∫ρΓ·w·r dy (the induced drag's), within 3e-4 at 40 Gauss
    elements per arm (measured 4e-5 and 2e-5)."""
    theta, omega = math.radians(2.0), 60.0
    geometry, mass = _rotor(40)
    section = LinearSection(cl0_plus=A0 * theta, cla_plus_per_rad=A0, k0=-1.0, ka=1.0, cd0=0.0)
    params = pack_params(
        geometry,
        mass,
        section,
        Air(density_kgpm3=RHO),
        options=BetOptions(finite_span=True, span_loading="lifting-line"),
    )
    out = k.body_loads(params, 0.0, 0.0, 0.0, 0.0, 0.0, omega)
    span, root = 0.19, 0.02
    gamma, downwash = glauert(
        span, lambda s: np.full_like(s, 0.04), lambda s: omega * (root + s), theta
    )
    y = np.linspace(0.0, span, 40001)[1:-1]
    thrust = 2.0 * RHO * np.trapezoid(omega * (root + y) * gamma(y), y)
    torque = -2.0 * RHO * np.trapezoid(gamma(y) * downwash(y) * (root + y), y)
    assert out[2] / thrust == pytest.approx(1.0, abs=3e-4)
    assert out[5] / torque == pytest.approx(1.0, abs=3e-4)


@pytest.mark.parametrize("placement", ["gauss", "midpoint"])
def test_columns_hold_the_local_induced_angle(placement):
    """``k = (1 − f)/(f·a₀)`` at every element (the induced angle (1 − f)·α, the drag k·Cl²),
    ``0 < f < 1``, the ratio falling toward both ends of each arm; the same on both arms."""
    geometry, _ = _rotor(12, placement)
    cols = lifting_line_columns(geometry, A0, True, "lifting-line")
    kk, f = cols[:, 0], cols[:, 1]
    assert np.all((f > 0.0) & (f < 1.0))
    np.testing.assert_allclose(kk, (1.0 - f) / (f * A0), rtol=1e-14)
    arm0 = f[geometry.arm == 0]
    assert arm0[-1] < arm0[len(arm0) // 2] and arm0[0] < arm0[len(arm0) // 2]
    np.testing.assert_allclose(arm0, f[geometry.arm == 1], rtol=1e-12)


def test_midpoint_elements_keep_their_intervals_share_of_the_lift():
    """With equal intervals each element's factor is its interval's lift share: 12 elements per
    arm reproduce the lifting line's lift of a spinning arm (∫U²·Γ/Γ_2D weight) to 0.15 %
    (measured 0.10 %); the point value at the midpoints misses by 1.4 %."""
    geometry, _ = _rotor(12, "midpoint")
    cols = lifting_line_columns(geometry, A0, True, "lifting-line")
    on = geometry.arm == 0
    r = np.hypot(geometry.r_b[on, 0], geometry.r_b[on, 1])
    dr = geometry.dr[on]
    y = np.linspace(0.0, 0.19, 20001)
    fine = lifting_line_ratio(0.19, lambda s: np.full_like(s, 0.04), lambda s: 0.02 + s, A0, y)
    exact = np.trapezoid(fine * (0.02 + y) ** 2, y) / np.trapezoid((0.02 + y) ** 2, y)
    elements = np.sum(cols[on, 1] * r**2 * dr) / np.sum(r**2 * dr)
    assert elements / exact == pytest.approx(1.0, abs=1.5e-3)
    point = lifting_line_ratio(
        0.19, lambda s: np.full_like(s, 0.04), lambda s: 0.02 + s, A0, r - 0.02
    )
    assert abs(np.sum(point * r**2 * dr) / np.sum(r**2 * dr) / exact - 1.0) > 1e-2


def test_unknown_loading_is_refused():
    geometry, _ = _rotor(4)
    with pytest.raises(ValueError, match="span loading"):
        lifting_line_columns(geometry, A0, True, "parabolic")


def test_the_config_default_flies_the_lifting_line_and_elliptic_stays_an_option():
    """``model.span_loading``: the default packs each arm's lifting line (columns that vary along
    the arm), ``"elliptic"`` the one factor per arm; anything else is refused naming the key."""
    from boomsim import ConfigError, default_config, override
    from boomsim.models.bet.model import _params

    base = {"boomerang.preset": "triblader-98g", "model.name": "bet"}
    default, _, _ = _params(override(default_config(), base))
    elliptic, _, _ = _params(override(default_config(), {**base, "model.span_loading": "elliptic"}))
    assert default_config().model.span_loading == "lifting-line"
    f_default, f_elliptic = default.elements[:, 19], elliptic.elements[:, 19]
    assert np.ptp(f_elliptic) == 0.0 and np.ptp(f_default) > 0.3
    with pytest.raises(ConfigError, match="span_loading"):
        override(default_config(), {**base, "model.span_loading": "parabolic"})


def test_the_ratio_is_held_at_one_where_a_root_on_the_spin_axis_has_an_upwash():
    """A radial arm from the spin axis: the lifting line's ratio at the first of six Gauss
    stations is 1.625 (an upwash where the strip load vanishes); the columns hold it at f = 1,
    k = 0, and leave the other stations as they are."""
    arms = tuple(Arm(length_m=0.15, root_chord_m=0.04, azimuth_deg=a) for a in (0.0, 180.0))
    planform = Planform(arms=arms, thickness_m=0.002, mass_kg=0.05)
    geometry = discretize(planform, 6, "gauss")
    on = geometry.arm == 0
    r = np.hypot(geometry.r_b[on, 0], geometry.r_b[on, 1])
    raw = lifting_line_ratio(0.15, lambda s: np.full_like(s, 0.04), lambda s: s, A0, r)
    cols = lifting_line_columns(geometry, A0, True, "lifting-line")[on]
    assert raw[0] == pytest.approx(1.625, abs=0.005) and np.all(raw[1:] < 1.0)
    assert cols[0, 1] == 1.0 and cols[0, 0] == 0.0
    np.testing.assert_allclose(cols[1:, 1], raw[1:], rtol=1e-12)


def test_the_compiled_elimination_solves_what_numpy_solves():
    """Oracle: numpy.linalg.solve (LAPACK) on systems of the lifting line's form whose chords
    (signed, 0.02–0.3 m) and stations make the elimination pivot: the same solution to 1e-11
    (measured 3.5e-13 at condition numbers up to 1e8)."""
    from boomsim.models.bet.lifting_line import _solve_lifting_line

    rng = np.random.default_rng(7)
    pivoted = 0
    for _ in range(40):
        n = int(rng.integers(5, 40))
        edges = np.sort(rng.uniform(0.0, 1.0, n + 1))
        mid = 0.5 * (edges[:-1] + edges[1:]) + rng.uniform(-0.2, 0.2, n) * np.diff(edges)
        scale = rng.uniform(0.02, 0.3, n) * rng.choice([-1.0, 1.0], n)
        rhs = rng.normal(size=n)
        w = (1.0 / (mid[:, None] - edges[None, :-1]) - 1.0 / (mid[:, None] - edges[None, 1:])) / (
            4.0 * np.pi
        )
        a = np.eye(n) + scale[:, None] * w
        expected = np.linalg.solve(a, rhs)
        got = _solve_lifting_line(edges, mid, scale, rhs)
        assert np.max(np.abs(got - expected)) <= 1e-11 * np.max(np.abs(expected))
        pivoted += int(np.any(np.abs(np.diag(a)) < np.max(np.abs(a), axis=0)))
    assert pivoted > 0  # some systems needed a row swap
