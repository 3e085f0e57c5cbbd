"""The printed slips of the paper that docs/paper-equations.md corrects, each against quadrature.

Oracle: adaptive quadrature of the defining integrals (scipy ``quad``, and the package's public
``quadrature``). Each test checks that the corrected form agrees and that the printed one does not,
so that the page's statement "the printed line is wrong" stays a measured fact.
"""

from __future__ import annotations

import math

import pytest
from scipy.integrate import quad

from boomsim.aero.averaged import quadrature


def _te_pitch_inner(u: float) -> float:
    """(1/π)∫ over the TE region (π − acos u, π] of (cos ψ + u)²·cos ψ dψ, by quadrature."""
    value, _ = quad(lambda p: (math.cos(p) + u) ** 2 * math.cos(p), math.pi - math.acos(u), math.pi)
    return value / math.pi


@pytest.mark.parametrize("u", [0.1, 0.3, 0.7, 0.95])
def test_eq12_middle_line_has_the_wrong_sign(u):
    bracket = ((2.0 + u * u) * math.sqrt(1.0 - u * u) - 3.0 * u * math.acos(u)) / (3.0 * math.pi)
    reference = _te_pitch_inner(u)
    assert -bracket == pytest.approx(reference, rel=1e-12)  # corrected: −(1/3π)[…]
    assert abs(bracket - reference) > abs(reference)  # printed: +(1/3π)[…]


@pytest.mark.parametrize("chi", [0.3, 0.5, 0.9])
def test_appendix_b_cmxa_needs_asin_over_chi(chi):
    """C_MXα = ¼ + (1 + kα)·P; at kα = 0 the bracket P is C_MXα − ¼ (Eq. 9, right as printed)."""
    sq = math.sqrt(1.0 - chi * chi)

    def bracket(asin_term: float) -> float:
        return ((2 * chi * chi - 1) * sq + asin_term) / (16 * math.pi * chi) - (
            math.asin(chi) / chi + 2 * chi * math.acos(chi) - sq
        ) / (8 * math.pi * chi)

    reference = quadrature(chi, k0=0.0, ka=0.0)["cmxa"] - 0.25
    assert bracket(math.asin(chi) / chi) == pytest.approx(reference, rel=1e-10)  # Eq. 9
    assert bracket(math.asin(chi)) != pytest.approx(reference, rel=0.05)  # Appendix B
