"""Each arm's finite span as a lifting line (``model.finite_span``; docs/bet.md, "Finite span of
the arms"): the element table's columns 18 and 19.

Two loadings (``model.span_loading``):

* ``"elliptic"``: Prandtl's result for an elliptic loading, one factor for the whole arm;
* ``"lifting-line"`` (the config's default): Prandtl's lifting-line equation solved once for
  each arm, with its own chord distribution and both ends free, in the onset flow of the spin
  (the chordwise component of ``ω × r``, the revolution mean of the arm's onset speed); each
  element keeps the local ratio of the arm's circulation to the strip theory's.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from boomsim.geometry.elements import ElementGeometry
from boomsim.numerics.jit import jit

__all__ = [
    "INTERVAL_POINTS",
    "LIFTING_LINE_PANELS",
    "SPAN_LOADINGS",
    "TABLE_LIFT_SLOPE",
    "arm_aspect_ratios",
    "lifting_line_columns",
    "lifting_line_ratio",
]

#: Lift slope a₀ [1/rad] of a tabulated section in the lifting-line factor (thin-airfoil 2π;
#: a linear section uses its own Clα+).
TABLE_LIFT_SLOPE = 2.0 * math.pi

#: The loadings of ``model.span_loading`` (module docstring).
SPAN_LOADINGS = ("lifting-line", "elliptic")

#: Horseshoe vortices of the discrete lifting line along one arm (cosine spacing): a rectangular
#: wing's lift is 8e-5 off Glauert's series solution at 160 (tested to 1.5e-4).
LIFTING_LINE_PANELS = 160

#: Gauss–Legendre points per element interval where the elements tile the arm (the midpoint
#: rule): the interval means of the ratio are exact to rounding for its smooth part.
INTERVAL_POINTS = 8


def arm_aspect_ratios(geometry: ElementGeometry) -> np.ndarray:
    """Aspect ratio ``A = b²/S`` of each arm as a wing (n_arms,): ``b`` the arm's length along its
    elements (Σ dr), ``S`` its area (Σ C·dr)."""
    n_arms = int(geometry.arm.max()) + 1
    span = np.zeros(n_arms)
    area = np.zeros(n_arms)
    for k in range(n_arms):
        on = geometry.arm == k
        span[k] = float(np.sum(geometry.dr[on]))
        area[k] = float(np.sum(geometry.chord[on] * geometry.dr[on]))
    return span * span / area


def lifting_line_ratio(
    span: float,
    chord: Callable[[np.ndarray], np.ndarray],
    onset: Callable[[np.ndarray], np.ndarray],
    lift_slope: float,
    stations: np.ndarray,
    n_panels: int = LIFTING_LINE_PANELS,
) -> np.ndarray:
    """``Γ/Γ_2D`` of a straight lifting line ``0 ≤ y ≤ span`` with both ends free, at ``stations``.

    Prandtl's equation ``Γ(y) = ½·a₀·c(y)·(U(y)·α − w(y))``, ``w`` the downwash of the trailing
    vorticity ``−dΓ/dy``, at uniform incidence ``α`` (the ratio does not depend on it), against the
    strip theory's ``Γ_2D = ½·a₀·c·U·α``. ``chord(y)``, ``onset(y)``: callables on arrays [m,
    m/s]. Discrete: ``n_panels`` horseshoe vortices on the cosine grid ``y = ½b(1 − cos θ)``,
    each with its bound segment on a panel and its trailing legs at the panel's ends, the
    downwash taken at the panel's middle in ``θ`` (with this collocation an elliptic wing's
    ratio is exact to 5e-6 at 160 panels, and a rectangular wing's lift converges as 1/n² to
    Glauert's series solution; tested); the ratio is interpolated linearly to ``stations`` (the
    end panels' collocation points hold it beyond).
    """
    theta = np.linspace(0.0, math.pi, n_panels + 1)
    edges = 0.5 * span * (1.0 - np.cos(theta))
    mid = 0.5 * span * (1.0 - np.cos(0.5 * (theta[:-1] + theta[1:])))
    half_slope_chord = 0.5 * lift_slope * np.asarray(chord(mid), dtype=float)
    strip = half_slope_chord * np.asarray(onset(mid), dtype=float)
    gamma = _solve_lifting_line(edges, mid, half_slope_chord, strip)
    ratio = np.divide(gamma, strip, out=np.ones_like(gamma), where=strip != 0.0)
    return np.interp(stations, mid, ratio)


@jit
def _solve_lifting_line(edges, mid, half_slope_chord, strip):
    """``Γ`` of ``(I + diag(½a₀c)·W)·Γ = Γ_2D``, ``W[i, j]`` the downwash at ``mid[i]`` of a unit
    horseshoe on panel ``j`` (legs at ``edges[j]``, +, and ``edges[j + 1]``, −), by Gaussian
    elimination with partial pivoting.

    Compiled, not ``numpy.linalg.solve``: LAPACK's threads, called from the studies' pool of
    threads on a busy machine, made one 160-panel solve take 0.2 s instead of 2 ms.
    """
    n = mid.size
    a = np.empty((n, n + 1))
    for i in range(n):
        for j in range(n):
            w = (1.0 / (mid[i] - edges[j]) - 1.0 / (mid[i] - edges[j + 1])) / (4.0 * math.pi)
            a[i, j] = half_slope_chord[i] * w
        a[i, i] += 1.0
        a[i, n] = strip[i]
    for k in range(n):
        p = k
        for i in range(k + 1, n):
            if abs(a[i, k]) > abs(a[p, k]):
                p = i
        if p != k:
            for j in range(k, n + 1):
                a[k, j], a[p, j] = a[p, j], a[k, j]
        for i in range(k + 1, n):
            f = a[i, k] / a[k, k]
            if f != 0.0:
                for j in range(k + 1, n + 1):
                    a[i, j] -= f * a[k, j]
    gamma = np.empty(n)
    for i in range(n - 1, -1, -1):
        acc = a[i, n]
        for j in range(i + 1, n):
            acc -= a[i, j] * gamma[j]
        gamma[i] = acc / a[i, i]
    return gamma


def lifting_line_columns(
    geometry: ElementGeometry, lift_slope: float, on: bool, loading: str = "elliptic"
) -> np.ndarray:
    """Columns 18, 19 of the element table (n, 2): the induced-angle factor ``k`` and the lift
    factor ``f`` of each element; ``(0, 1)`` when ``on`` is False.

    ``loading = "elliptic"``: Prandtl's lifting line for an elliptic loading, an arm of aspect
    ratio ``A`` (:func:`arm_aspect_ratios`) sees the induced angle ``α_i = Cl/(πA)``, so the
    lift of a section of slope ``a₀`` falls to ``f = 1/(1 + a₀·k)`` of the two-dimensional value
    and tilts back by ``α_i``, a drag ``Cl·α_i = k·Cl²``, ``k = 1/(πA)``.

    ``loading = "lifting-line"``: each arm's lifting-line equation solved in the spin's onset
    flow (:func:`lifting_line_ratio`, ``U`` the chordwise component of ``ẑ × r`` at each element,
    interpolated linearly along the arm), ``f`` the local ratio ``Γ/Γ_2D`` and
    ``k = (1 − f)/(f·a₀)``, so that the induced angle ``α_i = (1 − f)·α`` and the induced drag
    ``Cl·α_i = k·Cl²`` hold locally; the elliptic values where the loading is elliptic (tested).
    ``f`` is held within [0.001, 1]: at the root of an arm that starts at the spin axis the strip
    load vanishes and the lifting line gives an upwash there (``f`` = 1.62 at the first of six
    Gauss stations of a radial arm from the centre), which is left out, as its load is nearly nil.
    """
    if loading not in SPAN_LOADINGS:
        raise ValueError(f"span loading must be one of {SPAN_LOADINGS}, got {loading!r}")
    n = geometry.dr.size
    if not on:
        return np.column_stack([np.zeros(n), np.ones(n)])
    if loading == "elliptic":
        k = 1.0 / (math.pi * arm_aspect_ratios(geometry))[geometry.arm]
        return np.column_stack([k, 1.0 / (1.0 + lift_slope * k)])
    f = np.ones(n)
    for arm in range(int(geometry.arm.max()) + 1):
        idx = np.flatnonzero(geometry.arm == arm)
        f[idx] = _arm_ratio(geometry, idx, lift_slope)
    f = np.clip(f, 1e-3, 1.0)
    return np.column_stack([(1.0 - f) / (f * lift_slope), f])


def _arm_ratio(geometry: ElementGeometry, idx: np.ndarray, lift_slope: float) -> np.ndarray:
    """``Γ/Γ_2D`` of the lifting line at the elements ``idx`` of one arm, in the spin's onset flow.

    Gauss stations take the ratio at each station (the quadrature integrates it); equal
    intervals (the midpoint rule) take each interval's share of the arm's circulation, the ratio
    averaged over the interval with the weight ``Γ_2D ∝ c·U``. The onset ``(ẑ × r)·t`` is
    interpolated with its sign (linear along a straight arm, through zero where the arm passes
    the foot of the perpendicular from the centre of mass) and its magnitude taken after.
    """
    dr = geometry.dr[idx]
    stations = _span_stations(geometry.r_b[idx], dr)
    t, r = geometry.t_b[idx], geometry.r_b[idx]
    chord = _along(stations, geometry.chord[idx])
    signed = _along(stations, r[:, 0] * t[:, 1] - r[:, 1] * t[:, 0], floor=None)  # (ẑ × r)·t

    def speed(y):
        return np.abs(signed(y))

    span = float(np.sum(dr))
    if np.allclose(stations - 0.5 * dr, np.concatenate([[0.0], np.cumsum(dr)[:-1]])):
        x, wq = np.polynomial.legendre.leggauss(INTERVAL_POINTS)
        y = stations[:, None] + 0.5 * dr[:, None] * x[None, :]
        points = np.concatenate([y.ravel(), stations])
        ratio = lifting_line_ratio(span, chord, speed, lift_slope, points)
        inner, at = ratio[: y.size].reshape(y.shape), ratio[y.size :]
        weight = wq[None, :] * chord(y) * speed(y)
        total = np.sum(weight, axis=1)
        return np.divide(np.sum(weight * inner, axis=1), total, out=at, where=total > 0.0)
    return lifting_line_ratio(span, chord, speed, lift_slope, stations)


def _along(stations: np.ndarray, values: np.ndarray, floor: float | None = 0.0):
    """``values`` at the ``stations`` as a function of the span coordinate: linear between them,
    extrapolated linearly to the arm's ends (exact for a tapered straight arm's chord and a
    straight arm's signed onset speed), held at or above ``floor`` (None: not held)."""
    low = -np.inf if floor is None else floor
    if values.size == 1:
        return lambda y: np.full_like(y, max(float(values[0]), low))
    start = (values[1] - values[0]) / (stations[1] - stations[0])
    end = (values[-1] - values[-2]) / (stations[-1] - stations[-2])

    def fn(y):
        out = np.interp(y, stations, values)
        out = np.where(y < stations[0], values[0] + start * (y - stations[0]), out)
        out = np.where(y > stations[-1], values[-1] + end * (y - stations[-1]), out)
        return np.maximum(out, low)

    return fn


def _span_stations(r: np.ndarray, dr: np.ndarray) -> np.ndarray:
    """Span coordinate of an arm's elements from its root end [m]: the distance along the chain
    of element midpoints, centred in the arm's length ``Σ dr`` (midpoint and Gauss stations are
    both symmetric about the arm's middle)."""
    step = np.linalg.norm(np.diff(r, axis=0), axis=1)
    chain = np.concatenate([[0.0], np.cumsum(step)])
    return chain + 0.5 * (float(np.sum(dr)) - chain[-1])
