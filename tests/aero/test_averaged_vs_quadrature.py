"""Closed forms of the averaged coefficients against quadrature of their defining integrals.

Oracle: ``boomsim.aero.averaged.quadrature`` integrates the defining integrals of
docs/paper-equations.md directly.
Tolerance: 3e-13 relative to max(|reference|, 1e-3), five times the measured worst (6.1e-14,
k = −1); issue 2 asked for 1e-10.
"""

import numpy as np
import pytest

from boomsim import averaged_coefficients
from boomsim.aero.averaged import SERIES_SWITCH_CHI, quadrature

CHIS = [0.0, 1e-4, 0.01, 0.3, 0.5, 0.999, 1.0, 1.001, 1.5, 3.0, 10.0]
CHIS += [SERIES_SWITCH_CHI * (1 - 1e-9), SERIES_SWITCH_CHI, 0.05, 0.75, 2.0]
RNG = np.random.default_rng(20190101)
KS = [(1.0, 1.0), (-1.0, -1.0), (0.0, 0.0)] + [tuple(RNG.uniform(-2, 2, 2)) for _ in range(4)]


def _rel_err(value: float, ref: float) -> float:
    return abs(value - ref) / max(abs(ref), 1e-3)


@pytest.mark.parametrize("k0,ka", KS)
def test_exact_forms_match_quadrature(k0, ka):
    coeffs = averaged_coefficients(np.array(CHIS), k0, ka).as_dict()
    worst = 0.0
    for i, chi in enumerate(CHIS):
        ref = quadrature(chi, k0, ka)
        for name, value in ref.items():
            worst = max(worst, _rel_err(coeffs[name][i], value))
    assert worst <= 3e-13  # measured 6.1e-14 at worst (k = −1)


def test_simplified_within_three_percent_on_half_to_one():
    """Eqs 15–20 are within ~3 % of the exact forms for 0.5 ≤ χ ≤ 1 (k = −1).

    docs/paper-equations.md, slip 5.
    """
    chi = np.linspace(0.5, 1.0, 51)
    exact = averaged_coefficients(chi, -1.0, -1.0).as_dict()
    simple = averaged_coefficients(chi, -1.0, -1.0, form="simplified").as_dict()
    for name in exact:
        err = np.abs(simple[name] - exact[name]) / np.maximum(np.abs(exact[name]), 1e-3)
        assert err.max() < 0.03, name


def test_simplified_is_not_accurate_to_two():
    """The paper's claim "good fit for 0.5 < χ < 2" fails: some coefficient is off by > 5 %."""
    chi = np.linspace(1.6, 2.0, 5)
    exact = averaged_coefficients(chi, -1.0, -1.0).as_dict()
    simple = averaged_coefficients(chi, -1.0, -1.0, form="simplified").as_dict()
    worst = max(
        np.max(np.abs(simple[n] - exact[n]) / np.maximum(np.abs(exact[n]), 1e-3)) for n in exact
    )
    assert worst > 0.05


def test_large_chi_matches_quadrature_without_warnings():
    # Oracle: quadrature of the defining integrals, at the top of the allowed range; QUADPACK's
    # round-off warning (χ ≳ 70) is handled inside quadrature, never shown to the user.
    import warnings

    from boomsim.aero.averaged import CHI_MAX

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for chi in (100.0, CHI_MAX):
            ref = quadrature(chi, -1.0, -1.0)
            coeffs = averaged_coefficients(chi, -1.0, -1.0).as_dict()
            for name, value in ref.items():
                assert abs(float(coeffs[name]) - value) <= 1e-13 * abs(value), (chi, name)


@pytest.mark.parametrize("func", [quadrature, averaged_coefficients])
@pytest.mark.parametrize("chi", [1e300, 1e9, 1000.0001])
def test_chi_above_the_allowed_range_is_a_value_error(func, chi):
    # Oracle: the documented range [0, CHI_MAX]; 1e300 returned inf before.
    with pytest.raises(ValueError, match=r"chi .*allowed range \[0, 1000\]"):
        func(chi)


@pytest.mark.parametrize("func", [quadrature, averaged_coefficients])
def test_a_boolean_chi_is_a_type_error(func):
    with pytest.raises(TypeError, match="chi"):
        func(True)
    with pytest.raises(TypeError, match="chi"):
        func("abc")


def test_averaged_loads_names_the_spin_ratio_when_it_is_too_large():
    from boomsim import averaged_loads

    with pytest.raises(ValueError, match="radius_m \\* omega_radps / speed_mps"):
        averaged_loads(
            density_kgpm3=1.2,
            speed_mps=1e-6,
            omega_radps=60.0,
            radius_m=0.15,
            chord_m=0.04,
            lift_offset_m=0.01,
            cl0_plus=0.4,
            cla_plus_per_rad=5.5,
        )


def test_averaged_loads_rejects_booleans_as_numbers():
    from boomsim import averaged_loads

    kwargs = dict(
        density_kgpm3=1.2,
        speed_mps=20.0,
        omega_radps=60.0,
        radius_m=0.15,
        chord_m=0.04,
        lift_offset_m=0.01,
        cl0_plus=0.4,
        cla_plus_per_rad=5.5,
    )
    with pytest.raises(ValueError, match="blades must be a positive integer"):
        averaged_loads(**kwargs, blades=True)
    with pytest.raises(TypeError, match="speed_mps must be a number"):
        averaged_loads(**{**kwargs, "speed_mps": True})
