"""Averaged profile-drag coefficients (boomsim's addition): closed forms vs quadrature."""

import numpy as np
import pytest

from boomsim.aero._quadrature import drag_quadrature
from boomsim.aero.averaged import (
    SERIES_SWITCH_CHI,
    coefficients_scalar,
    drag_scalar,
    roll_pitch_drag_scalar,
)

CHIS = [0.0, 1e-4, 0.05, SERIES_SWITCH_CHI, 0.5, 0.999, 1.0, 1.001, 2.0, 10.0]


@pytest.mark.parametrize("chi", CHIS)
def test_drag_matches_quadrature(chi):
    c_drag, c_spin = drag_scalar(chi)
    ref = drag_quadrature(chi)
    # measured at worst 6.2e-15 (C_D, χ = 1) and 1.9e-14 (C_Q, χ = 1e-4) relative
    assert abs(c_drag - ref["cdrag"]) <= 1e-13 * max(abs(ref["cdrag"]), 1e-3)
    assert abs(c_spin - ref["cspin"]) <= 1e-13 * max(abs(ref["cspin"]), 1e-3)


def test_drag_limits():
    """χ = 0: ⟨|cos|³⟩ = 4/(3π) and no spin torque; χ ≫ 1: C_D → χ/2, C_Q → (1 + χ²)/4."""
    c_drag, c_spin = drag_scalar(0.0)
    assert c_drag == pytest.approx(4 / (3 * np.pi), abs=1e-15) and c_spin == 0.0
    big = 1e4
    c_drag, c_spin = drag_scalar(big)
    assert c_drag == pytest.approx(big / 2, rel=1e-8)
    assert c_spin == pytest.approx((1 + big**2) / 4, rel=1e-8)


def test_fused_hot_path_equals_the_separate_calls():
    rng = np.random.default_rng(3)
    for chi, k0 in zip(rng.uniform(0, 3, 100), rng.uniform(-2, 2, 100), strict=True):
        fused = roll_pitch_drag_scalar(chi, k0)
        c = coefficients_scalar(chi, k0, 0.3)
        assert fused[0] == pytest.approx(c[2], abs=1e-15)
        assert fused[1] == pytest.approx(c[4], abs=1e-15)
        assert fused[2:] == pytest.approx(drag_scalar(chi), abs=1e-15)
