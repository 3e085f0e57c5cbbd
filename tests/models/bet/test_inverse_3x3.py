"""The BLAS-free 3×3 inverse of the inertia tensor (``params.inverse_3x3``).

Oracles: ``M·M⁻¹ = I``; LAPACK's inverse (``np.linalg.inv``) to rounding; a diagonal tensor's
inverse is exact (one division per entry).
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from boomsim.models.bet.params import inverse_3x3


@settings(max_examples=200, deadline=None)
@given(
    st.lists(st.floats(1e-5, 1e-2), min_size=3, max_size=3),
    st.lists(st.floats(-0.3, 0.3), min_size=3, max_size=3),
)
def test_inverse_of_an_inertia_tensor(principal, angles):
    """A rotated diagonal tensor of condition ≤ 1000, as boomerangs' are (I_z ≈ 2 I_x)."""
    a, b, c = angles
    rz = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
    rx = np.array([[1, 0, 0], [0, np.cos(b), -np.sin(b)], [0, np.sin(b), np.cos(b)]])
    ry = np.array([[np.cos(c), 0, np.sin(c)], [0, 1, 0], [-np.sin(c), 0, np.cos(c)]])
    rot = rz @ rx @ ry
    m = rot @ np.diag(principal) @ rot.T
    m = 0.5 * (m + m.T)  # symmetric to the last bit, as an inertia tensor is
    inv = inverse_3x3(m)
    cond = max(principal) / min(principal)
    np.testing.assert_allclose(m @ inv, np.eye(3), atol=50 * cond * np.finfo(float).eps)
    tol = 50 * cond * np.abs(inv).max() * np.finfo(float).eps
    np.testing.assert_allclose(inv, np.linalg.inv(m), rtol=0, atol=tol)
    assert np.array_equal(inv, inv.T)


def test_diagonal_to_rounding():
    m = np.diag([2.0e-4, 3.0e-4, 5.0e-4])
    expected = np.diag([1 / 2.0e-4, 1 / 3.0e-4, 1 / 5.0e-4])
    np.testing.assert_allclose(inverse_3x3(m), expected, rtol=4 * np.finfo(float).eps, atol=0)


def test_singular_is_refused():
    with pytest.raises(ValueError, match="singular"):
        inverse_3x3(np.ones((3, 3)))
