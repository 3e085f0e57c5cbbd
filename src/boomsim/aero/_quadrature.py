"""Reference quadrature of the defining integrals of the averaged coefficients.

The integrals are tabulated in docs/paper-equations.md. This is the oracle every closed form is
tested against, and it is public so that a user can verify any point:
``boomsim.aero.averaged.quadrature(chi, k0, ka)``. It integrates the blade-element integrands
directly — ``(1/π)∫₀^π dψ`` split at the flow-reversal angle
``ψ* = π − acos(u)``, then ``∫₀¹ ds`` split at ``s = 1/χ`` — with adaptive Gauss–Kronrod
(``scipy.integrate.quad``). It is slow (milliseconds per point) and meant for checking only.
"""

from __future__ import annotations

import math
import warnings

__all__ = ["CHI_MAX", "QUADRATURE_NAMES", "drag_quadrature", "quadrature"]

#: Largest spin ratio χ the closed forms (``averaged_coefficients``) and this oracle accept. The
#: coefficients grow like χ² (C_L0 → χ²/3 at k = +1) and overflow near χ ~ 1e154; a boomerang
#: flies at χ < 10. Up to χ = 1000 the closed forms agree with this quadrature to 2e-14 (tested).
CHI_MAX = 1000.0

QUADRATURE_NAMES = ("cl0", "cla", "cmx0", "cmxa", "cmy0", "cmya")

# (power of V_n/V in the integrand, extra factor cos ψ?, radial weight s?, TE sign, which k)
# The TE integrand is sign·k·|c+u|ⁿ·(c or 1); n = 2 is even so |c+u|² = (c+u)².
_DEFS = {
    "cl0": (2, False, False, +1.0, "k0"),
    "cla": (1, False, False, +1.0, "ka"),
    "cmx0": (2, True, True, +1.0, "k0"),
    "cmxa": (1, True, True, +1.0, "ka"),
    "cmy0": (2, True, False, -1.0, "k0"),  # the lift offset flips side in reversed flow
    "cmya": (1, True, False, -1.0, "ka"),
}
# Profile drag, averaged: the chordwise element force ∝ −|V_n|·V_n; its component along the flight
# direction (cos ψ) and its spin torque (lever arm s). TE integrand −(c+u)², so k is fixed at +1.
_DRAG_DEFS = {
    "cdrag": (2, True, False, -1.0, "one"),
    "cspin": (2, False, True, -1.0, "one"),
}

_OPTS = {"epsabs": 1e-14, "epsrel": 1e-12, "limit": 200}


def _inner(s: float, chi: float, n: int, with_cos: bool, te_factor: float) -> float:
    from scipy.integrate import quad  # the oracle only; kept off `import boomsim`

    u = s * chi

    def le(psi: float) -> float:
        c = math.cos(psi)
        return (c + u) ** n * (c if with_cos else 1.0)

    def te(psi: float) -> float:
        c = math.cos(psi)
        return te_factor * abs(c + u) ** n * (c if with_cos else 1.0)

    if u >= 1.0:
        value = quad(le, 0.0, math.pi, **_OPTS)[0]
    else:
        switch = math.pi - math.acos(u)
        value = quad(le, 0.0, switch, **_OPTS)[0] + quad(te, switch, math.pi, **_OPTS)[0]
    return value / math.pi


def quadrature(chi: float, k0: float = -1.0, ka: float = -1.0) -> dict[str, float]:
    """Averaged coefficients at one point by direct numerical integration.

    Parameters
    ----------
    chi : float
        Spin ratio χ = Rω/V [-], 0 ≤ χ ≤ :data:`CHI_MAX` (1000).
    k0, ka : float
        Reversal ratios k0 = Cl0−/Cl0+, kα = Clα−/Clα+ [-] (disk-normal convention).

    Returns
    -------
    dict
        ``{"cl0", "cla", "cmx0", "cmxa", "cmy0", "cmya"}`` → value, accurate to about 1e-12
        relative (2e-14 against the closed forms up to χ = 1000).

    Raises
    ------
    ValueError
        When ``chi`` is outside [0, CHI_MAX] or ``k0``/``ka`` is not finite.
    TypeError
        When an argument is not a real number.
    """
    chi = _checked_chi(chi)
    ks = {"k0": _real("k0", k0), "ka": _real("ka", ka)}
    for name, value in ks.items():
        if not math.isfinite(value):
            raise ValueError(f"{name} must be finite (allowed range (-inf, inf)), got {value!r}")
    return _integrate_all(chi, _DEFS, ks)


def _real(name: str, value: object) -> float:
    """``value`` as a float, or a TypeError naming ``name`` (``True`` is not a number)."""
    if isinstance(value, bool) or not hasattr(value, "__float__"):
        raise TypeError(f"{name} must be a real number, got {value!r}")
    return float(value)  # type: ignore[arg-type]


def _checked_chi(chi: object) -> float:
    value = _real("chi", chi)
    if not math.isfinite(value) or not 0.0 <= value <= CHI_MAX:
        raise ValueError(f"chi out of range (allowed range [0, {CHI_MAX:g}]), got {chi!r}")
    return value


def drag_quadrature(chi: float) -> dict[str, float]:
    """Averaged profile-drag coefficients ``cdrag`` (force), ``cspin`` (spin torque) by quadrature.

    See :func:`boomsim.aero.averaged.drag_scalar` for their definitions.
    """
    return _integrate_all(_checked_chi(chi), _DRAG_DEFS, {"one": 1.0})


def _integrate_all(chi: float, defs: dict, ks: dict[str, float]) -> dict[str, float]:
    from scipy.integrate import IntegrationWarning

    # Above χ ≈ 70 QUADPACK reports "round-off detected" on these polynomial integrands of size
    # χ²: it cannot reach epsrel 1e-12, yet the results agree with the closed forms to 2e-14 up
    # to χ = 1000 (tests/aero/test_averaged_vs_quadrature.py). The warning is not the user's.
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", IntegrationWarning)
        return _integrate_each(chi, defs, ks)


def _integrate_each(chi: float, defs: dict, ks: dict[str, float]) -> dict[str, float]:
    from scipy.integrate import quad

    out = {}
    for name, (n, with_cos, radial, sign, kname) in defs.items():
        te_factor = sign * ks[kname]

        def outer(s: float, n=n, with_cos=with_cos, radial=radial, te_factor=te_factor) -> float:
            return _inner(s, chi, n, with_cos, te_factor) * (s if radial else 1.0)

        split = 1.0 / chi if chi > 1.0 else 1.0
        value = quad(outer, 0.0, split, **_OPTS)[0]
        if split < 1.0:
            value += quad(outer, split, 1.0, **_OPTS)[0]
        out[name] = value
    return out
