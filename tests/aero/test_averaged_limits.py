"""Analytic limits and special cases of the averaged coefficients (docs/paper-equations.md)."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from boomsim import averaged_coefficients
from boomsim.aero.averaged import SERIES_SWITCH_CHI, coefficients_scalar, simplified_scalar

PI = math.pi


@pytest.mark.parametrize("k0,ka", [(1.0, 1.0), (-1.0, -1.0), (0.3, -1.7), (2.0, 0.5)])
def test_limits_at_zero_spin(k0, ka):
    c = averaged_coefficients(0.0, k0, ka)
    expected = {
        "cl0": (1 + k0) / 4,
        "cla": (1 + ka) / PI,
        "cmx0": (1 - k0) / (3 * PI),
        "cmxa": (1 - ka) / 8,
        "cmy0": 2 * (1 + k0) / (3 * PI),
        "cmya": (1 + ka) / 4,
    }
    for name, value in expected.items():
        assert getattr(c, name) == pytest.approx(value, abs=1e-15), name


def test_vassberg_case():
    """k0 = kα = +1 reduces to Vassberg's coefficients (ref. [9])."""
    chi = np.array([0.0, 0.2, 0.5, 0.9, 1.0, 1.5, 3.0])
    c = averaged_coefficients(chi, 1.0, 1.0)
    np.testing.assert_allclose(c.cl0, 0.5 + chi**2 / 3, rtol=0, atol=1e-15)
    np.testing.assert_allclose(c.cmx0, chi / 3, rtol=0, atol=1e-15)
    hi = chi >= 1
    np.testing.assert_allclose(c.cla[hi], chi[hi] / 2 + 1 / (4 * chi[hi]), rtol=1e-15)
    np.testing.assert_allclose(c.cmxa[hi], 0.25 - 1 / (16 * chi[hi] ** 2), rtol=1e-15)


@pytest.mark.parametrize("switch", [SERIES_SWITCH_CHI, 1.0])
@pytest.mark.parametrize("k0,ka", [(-1.0, -1.0), (1.0, 1.0), (0.4, -1.2)])
def test_continuous_across_branch_switches(switch, k0, ka):
    below = np.array(coefficients_scalar(np.nextafter(switch, 0.0), k0, ka))
    above = np.array(coefficients_scalar(switch, k0, ka))
    np.testing.assert_allclose(below, above, rtol=0, atol=5e-14)


@pytest.mark.parametrize("k", [1.0, 0.0, -1.0])
def test_no_kink_at_chi_one(k):
    """The χ < 1 and χ ≥ 1 forms join with the same slope (docs/paper-equations.md, "χ ≥ 1":
    earlier docs claimed a kink in C_Lα and C_MXα). Oracle: one-sided differences of the closed
    forms, h = 1e-6 (their truncation error is about h times the curvature, ≤ 1e-6), and for
    k = −1 the exact C_Lα = χ/2, C_MXα = ¼ on both sides."""
    h = 1e-6
    at = np.array(coefficients_scalar(1.0, k, k))
    left = (at - np.array(coefficients_scalar(1.0 - h, k, k))) / h
    right = (np.array(coefficients_scalar(1.0 + h, k, k)) - at) / h
    np.testing.assert_allclose(left, right, rtol=0, atol=3e-6)
    if k == -1.0:
        for chi in (0.5, 0.999, 1.0, 1.001, 2.0):
            cla, cmxa = (coefficients_scalar(chi, k, k)[i] for i in (1, 3))
            assert cla == pytest.approx(chi / 2, abs=1e-15)
            assert cmxa == pytest.approx(0.25, abs=1e-15)


def test_linear_in_k():
    """The forms are linear in k0 and kα: C(k) = C(0) + k·(C(1) − C(0))."""
    chi = np.linspace(0, 3, 31)
    c0 = averaged_coefficients(chi, 0.0, 0.0).as_dict()
    c1 = averaged_coefficients(chi, 1.0, 1.0).as_dict()
    ck = averaged_coefficients(chi, 1.7, -0.6).as_dict()
    for name in c0:
        k = 1.7 if name in ("cl0", "cmx0", "cmy0") else -0.6
        np.testing.assert_allclose(ck[name], c0[name] + k * (c1[name] - c0[name]), atol=1e-14)


def test_scalar_kernel_equals_array_version():
    rng = np.random.default_rng(7)
    chi = np.concatenate([rng.uniform(0, 4, 200), [0.0, SERIES_SWITCH_CHI, 1.0]])
    k0 = rng.uniform(-2, 2, chi.size)
    ka = rng.uniform(-2, 2, chi.size)
    arr = averaged_coefficients(chi, k0, ka)
    arr_s = averaged_coefficients(chi, k0, ka, form="simplified")
    for i in range(chi.size):
        assert coefficients_scalar(chi[i], k0[i], ka[i]) == tuple(
            getattr(arr, n)[i] for n in arr.NAMES
        )
        assert simplified_scalar(chi[i], k0[i], ka[i]) == tuple(
            getattr(arr_s, n)[i] for n in arr.NAMES
        )


def test_broadcasting_shapes():
    c = averaged_coefficients(np.linspace(0, 2, 5)[:, None], np.array([-1.0, 0.0, 1.0]), 1.0)
    assert c.cl0.shape == (5, 3)
    assert c.cmya.shape == (5, 3)


@pytest.mark.parametrize(
    "kwargs,name",
    [
        ({"chi": -0.1}, "chi"),
        ({"chi": float("nan")}, "chi"),
        ({"chi": 0.5, "k0": float("inf")}, "k0"),
        ({"chi": 0.5, "ka": float("nan")}, "ka"),
    ],
)
def test_bad_input_names_the_argument(kwargs, name):
    with pytest.raises(ValueError, match=name):
        averaged_coefficients(**kwargs)


@settings(max_examples=300, deadline=None)
@given(
    chi=st.floats(0, 1e6, allow_nan=False),
    k0=st.floats(-1e3, 1e3, allow_nan=False),
    ka=st.floats(-1e3, 1e3, allow_nan=False),
)
def test_finite_everywhere(chi, k0, ka):
    values = coefficients_scalar(chi, k0, ka)
    assert all(math.isfinite(v) for v in values)


def test_finite_at_awkward_points():
    # C_L0 grows like χ²/3 (loads are normalised by V², and χ → ∞ is V → 0): it overflows
    # float64 only beyond χ ≈ 1e154. The public function stops at CHI_MAX (documented); the
    # compiled scalar form the kernels use stays finite up to 1e150.
    chi = np.array([0.0, 5e-324, 1e-300, 1e-8, np.nextafter(1.0, 0.0), 1.0, 1000.0])
    c = averaged_coefficients(chi, -1.0, -1.0)
    for name, values in c.as_dict().items():
        assert np.all(np.isfinite(values)), name
    assert all(math.isfinite(v) for v in coefficients_scalar(1e150, -1.0, -1.0))
