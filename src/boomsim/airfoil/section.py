"""Airfoil section geometry: presets, mirroring for reversed flow, trailing-edge trimming.

A :class:`Section` holds coordinates in chord units (the chord is 1), in Selig order: from the
upper-surface trailing edge, forward over the upper surface to the leading edge, then back along
the lower surface to the lower-surface trailing edge. The section frame has ``x`` along the chord
from the leading edge (``x = 0``) to the trailing edge (``x = 1``) and ``y`` "up", toward the
rounded upper side of a boomerang blade (the disc normal ``+n`` of docs/conventions.md). Angles of
attack of every polar are measured from this ``x`` axis, positive with air arriving from below.

Reversed flow (air meeting the blade at its trailing edge) is the section seen from its trailing
edge: :func:`mirror` maps ``x → 1 − x`` and keeps ``y``, so "up" stays up and a positive lift
coefficient still pushes toward ``+n``. The old rounded leading edge becomes a round trailing edge
that viscous tools handle badly; :func:`trim_trailing_edge` cuts it to a small blunt base.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from boomsim.airfoil._errors import AirfoilInputError

__all__ = [
    "Section",
    "flat_plate",
    "mirror",
    "naca4",
    "reversed_section",
    "section_from_camber",
    "standard_section",
    "trim_trailing_edge",
]

FloatArray = NDArray[np.float64]

#: Default base thickness [chord] of :func:`trim_trailing_edge`.
DEFAULT_BASE_THICKNESS = 0.01
#: Default base of :func:`reversed_section`, as a fraction of the section's maximum thickness.
DEFAULT_BASE_FRACTION = 0.2


def _cosine_spacing(n: int) -> FloatArray:
    """``n`` chordwise stations in [0, 1], clustered at both ends."""
    return 0.5 * (1.0 - np.cos(np.linspace(0.0, np.pi, n)))


@dataclass(frozen=True, eq=False)
class Section:
    """A 2-D airfoil section in chord units, Selig order.

    Parameters
    ----------
    name : str
        Label used in tables, figures and cache keys.
    coordinates : array_like, shape (N, 2)
        ``(x, y)`` [chord] from the upper trailing edge over the leading edge to the lower
        trailing edge. The leading edge is the point of smallest ``x``.
    """

    name: str
    coordinates: FloatArray = field(repr=False)

    def __post_init__(self) -> None:
        xy = np.array(self.coordinates, dtype=float)
        if xy.ndim != 2 or xy.shape[1] != 2 or xy.shape[0] < 7:
            raise AirfoilInputError(
                f"coordinates: shape {xy.shape}, expected (N, 2) with N >= 7 points"
            )
        if not np.all(np.isfinite(xy)):
            raise AirfoilInputError("coordinates: contain NaN or infinite values")
        xy.setflags(write=False)
        object.__setattr__(self, "coordinates", xy)
        # Validate that both surfaces are single-valued in x (raises otherwise).
        _ = self.upper, self.lower

    @property
    def le_index(self) -> int:
        """Index of the leading-edge point (smallest ``x``)."""
        return int(np.argmin(self.coordinates[:, 0]))

    @property
    def upper(self) -> FloatArray:
        """Upper surface ``(x, y)``, from leading to trailing edge (x strictly increasing)."""
        return _surface(self.coordinates[: self.le_index + 1][::-1], "upper", self.name)

    @property
    def lower(self) -> FloatArray:
        """Lower surface ``(x, y)``, from leading to trailing edge (x strictly increasing)."""
        return _surface(self.coordinates[self.le_index :], "lower", self.name)

    def _interp(self, x: ArrayLike, which: str, nu: int = 0) -> FloatArray:
        s = self.upper if which == "upper" else self.lower
        from scipy.interpolate import PchipInterpolator  # here: 0.4 s of import otherwise

        f = PchipInterpolator(s[:, 0], s[:, 1], extrapolate=True)
        return np.asarray(f(np.clip(np.asarray(x, dtype=float), s[0, 0], s[-1, 0]), nu))

    def camber(self, x: ArrayLike) -> FloatArray:
        """Mean line ``(y_upper + y_lower)/2`` [chord] at chordwise stations ``x`` [chord]."""
        return 0.5 * (self._interp(x, "upper") + self._interp(x, "lower"))

    def camber_slope(self, x: ArrayLike) -> FloatArray:
        """Slope ``dz/dx`` [-] of the mean line at ``x`` [chord]."""
        return 0.5 * (self._interp(x, "upper", 1) + self._interp(x, "lower", 1))

    def thickness(self, x: ArrayLike) -> FloatArray:
        """Local thickness ``y_upper − y_lower`` [chord] at ``x`` [chord]."""
        return self._interp(x, "upper") - self._interp(x, "lower")

    @property
    def max_thickness(self) -> float:
        """Largest thickness [chord] (sampled on 401 cosine-spaced stations)."""
        return float(np.max(self.thickness(_cosine_spacing(401))))

    def with_name(self, name: str) -> Section:
        """The same coordinates under another name."""
        return Section(name, self.coordinates)


def _surface(xy: FloatArray, which: str, name: str) -> FloatArray:
    """Drop repeated stations at the leading edge and check the surface is single-valued."""
    keep = np.concatenate([np.diff(xy[:, 0]) != 0.0, [True]])  # last of a run of equal x
    s = xy[keep]
    if s.shape[0] < 3 or np.any(np.diff(s[:, 0]) <= 0.0):
        bad = int(np.argmax(np.diff(s[:, 0]) <= 0.0)) if s.shape[0] >= 3 else 0
        raise AirfoilInputError(
            f"section {name!r}: the {which} surface is not single-valued in x "
            f"(x must increase from the leading edge; it does not near x = {s[bad, 0]:.4g}); "
            "expected Selig order: upper TE → LE → lower TE"
        )
    return s


def _from_surfaces(name: str, x: FloatArray, y_upper: FloatArray, y_lower: FloatArray) -> Section:
    """Build a Selig-ordered section from two surfaces on the same stations ``x`` (x[0] = LE)."""
    if np.any(y_upper[1:] - y_lower[1:] < -1e-12):
        i = int(np.argmax(y_upper - y_lower < -1e-12))
        raise AirfoilInputError(
            f"section {name!r}: upper surface below lower surface at x = {x[i]:.4g} "
            f"(thickness {y_upper[i] - y_lower[i]:.4g}); reduce the undercut or camber"
        )
    return Section(name, _assemble(np.column_stack([x, y_upper]), np.column_stack([x, y_lower])))


def standard_section(
    thickness: float = 0.05,
    le_radius: float = 0.01,
    x_max_thickness: float = 0.25,
    undercut: float = 0.0,
    te_thickness: float = 0.0025,
    n_points: int = 121,
    name: str = "standard",
) -> Section:
    """The parametric "standard boomerang airfoil".

    A flat (optionally undercut) bottom, a rounded leading edge, and a long tapered bevel on the
    upper surface down to a thin trailing edge. With ``ξ = x/x_m`` ahead of the thickest point,
    ``y_u = y_l + t·(a0·√ξ + (2 − 1.5·a0)·ξ + (a0/2 − 1)·ξ²)`` with ``a0 = √(2·r_le·x_m)/t`` (the
    nose radius of curvature is ``r_le``; zero slope at ``x_m``). Behind it, with
    ``η = (x − x_m)/(1 − x_m)``, the bevel is ``y_u = y_l + t_te + (t − t_te)·(1 − 2η² + η³)``.
    The bottom is ``y_l = 0`` or, with an undercut of depth ``d``, the raised arc
    ``y_l = 4·d·ζ·(1 − ζ)`` over the front half (``ζ = 2x``), flat behind.

    Parameters
    ----------
    thickness : float
        Maximum thickness ``t`` [chord]; the paper's typical blade is about 2 mm on 40 mm (0.05).
    le_radius : float
        Leading-edge radius ``r_le`` [chord]; ``0 < r_le ≤ 2·t²/x_m`` (a0 ≤ 2 keeps the nose
        convex).
    x_max_thickness : float
        Position of maximum thickness ``x_m`` [chord], in [0.1, 0.6].
    undercut : float
        Undercut depth ``d`` [chord], in [0, t/2).
    te_thickness : float
        Trailing-edge thickness ``t_te`` [chord], in [0, t/2].
    n_points : int
        Points per surface (cosine spaced), in [21, 401].
    name : str
        Section name.

    Returns
    -------
    Section
    """
    t, r, xm, d, tte = thickness, le_radius, x_max_thickness, undercut, te_thickness
    _check_range("thickness", t, 0.005, 0.3)
    _check_range("x_max_thickness", xm, 0.1, 0.6)
    _check_range("le_radius", r, 1e-5, 2.0 * t * t / xm)
    _check_range("undercut", d, 0.0, 0.5 * t, hi_open=True)
    _check_range("te_thickness", tte, 0.0, 0.5 * t)
    _check_range("n_points", n_points, 21, 401)
    x = _cosine_spacing(int(n_points))
    a0 = np.sqrt(2.0 * r * xm) / t
    xi = np.clip(x / xm, 0.0, 1.0)
    front = a0 * np.sqrt(xi) + (2.0 - 1.5 * a0) * xi + (0.5 * a0 - 1.0) * xi**2
    eta = np.clip((x - xm) / (1.0 - xm), 0.0, 1.0)
    back = (tte + (t - tte) * (1.0 - 2.0 * eta**2 + eta**3)) / t
    shape = np.where(x <= xm, t * front, t * back)
    zeta = np.clip(2.0 * x, 0.0, 1.0)
    y_lower = 4.0 * d * zeta * (1.0 - zeta)
    return _from_surfaces(name, x, y_lower + shape, y_lower)


def flat_plate(thickness: float = 0.01, n_points: int = 121, name: str = "flat-plate") -> Section:
    """A thin flat plate with rounded ends, symmetric top-bottom and fore-aft (zero camber).

    The half-thickness is the superellipse ``(t/2)·(1 − |2x − 1|^8)^(1/8)``.

    Parameters
    ----------
    thickness : float
        Thickness [chord], in [0.001, 0.1].
    n_points : int
        Points per surface, in [21, 401].
    name : str
        Section name.
    """
    _check_range("thickness", thickness, 0.001, 0.1)
    _check_range("n_points", n_points, 21, 401)
    x = _cosine_spacing(int(n_points))
    half = 0.5 * thickness * np.clip(1.0 - np.abs(2.0 * x - 1.0) ** 8, 0.0, 1.0) ** 0.125
    return _from_surfaces(name, x, half, -half)


def naca4(code: str = "0012", n_points: int = 121, name: str | None = None) -> Section:
    """A NACA four-digit section with a closed trailing edge.

    Parameters
    ----------
    code : str
        Four digits ``MPTT``: camber ``M`` [% chord], its position ``P`` [tenths], thickness
        ``TT`` [% chord].
    n_points : int
        Points per surface, in [21, 401].
    name : str, optional
        Section name; ``"naca" + code`` by default.
    """
    if len(code) != 4 or not code.isdigit():
        raise AirfoilInputError(f"code: {code!r} is not a NACA four-digit code such as '2412'")
    _check_range("n_points", n_points, 21, 401)
    m, p, t = int(code[0]) / 100.0, int(code[1]) / 10.0, int(code[2:]) / 100.0
    x = _cosine_spacing(int(n_points))
    yt = (
        5.0 * t * (0.2969 * np.sqrt(x) - 0.1260 * x - 0.3516 * x**2 + 0.2843 * x**3 - 0.1036 * x**4)
    )
    if m > 0.0 and 0.0 < p < 1.0:
        yc = np.where(
            x < p, m / p**2 * (2 * p * x - x**2), m / (1 - p) ** 2 * (1 - 2 * p + 2 * p * x - x**2)
        )
        dyc = np.where(x < p, 2 * m / p**2 * (p - x), 2 * m / (1 - p) ** 2 * (p - x))
    else:
        yc, dyc = np.zeros_like(x), np.zeros_like(x)
    th = np.arctan(dyc)
    xu, yu = x - yt * np.sin(th), yc + yt * np.cos(th)
    xl, yl = x + yt * np.sin(th), yc - yt * np.cos(th)
    xy = np.vstack([np.column_stack([xu[::-1], yu[::-1]]), np.column_stack([xl[1:], yl[1:]])])
    return Section(name or f"naca{code}", xy)


def section_from_camber(
    x: ArrayLike, camber: ArrayLike, thickness: ArrayLike, name: str = "custom"
) -> Section:
    """A section from a mean line and a thickness distribution on the same stations.

    Parameters
    ----------
    x : array_like
        Chordwise stations [chord], strictly increasing from 0 to 1.
    camber : array_like
        Mean-line height ``z(x)`` [chord].
    thickness : array_like
        Thickness ``t(x)`` [chord], ≥ 0; the surfaces are ``z ± t/2`` (vertical, not normal,
        offsets, so the mean line of the result is exactly ``z``).
    name : str
        Section name.
    """
    xa = np.asarray(x, dtype=float)
    z = np.asarray(camber, dtype=float)
    t = np.asarray(thickness, dtype=float)
    if xa.ndim != 1 or z.shape != xa.shape or t.shape != xa.shape:
        raise AirfoilInputError("x, camber, thickness: must be 1-D arrays of the same length")
    if abs(xa[0]) > 1e-12 or abs(xa[-1] - 1.0) > 1e-12 or np.any(np.diff(xa) <= 0):
        raise AirfoilInputError("x: must increase strictly from 0 to 1")
    return _from_surfaces(name, xa, z + 0.5 * t, z - 0.5 * t)


def mirror(section: Section) -> Section:
    """The section seen from its trailing edge: ``x → 1 − x``, ``y`` unchanged (up stays up).

    The old trailing edge becomes the new leading edge (a blunt old trailing edge becomes a small
    flat face there), and the old rounded leading edge becomes a round trailing edge. The result
    is again in Selig order; mirroring twice returns the original surfaces.

    Parameters
    ----------
    section : Section
        Section in its own (forward-flow) frame.

    Returns
    -------
    Section
        Named ``section.name + " (mirrored)"`` (the suffix is removed when un-mirroring).
    """
    up, lo = section.upper, section.lower
    new_up = np.column_stack([1.0 - up[::-1, 0], up[::-1, 1]])
    new_lo = np.column_stack([1.0 - lo[::-1, 0], lo[::-1, 1]])
    suffix = " (mirrored)"
    name = section.name[: -len(suffix)] if section.name.endswith(suffix) else section.name + suffix
    return Section(name, _assemble(new_up, new_lo))


def _assemble(upper: FloatArray, lower: FloatArray) -> FloatArray:
    """Selig coordinates from two surfaces given leading edge → trailing edge."""
    if np.allclose(upper[0], lower[0], rtol=0.0, atol=1e-14):
        lower = lower[1:]
    return np.vstack([upper[::-1], lower])


def trim_trailing_edge(section: Section, base_thickness: float = DEFAULT_BASE_THICKNESS) -> Section:
    """Cut a round trailing edge to a blunt base of a given thickness, and rescale to unit chord.

    The cut is at the largest ``x`` where the thickness is still ``base_thickness``; the part
    behind it is dropped, both surfaces end at the cut, and the section is scaled by
    ``1/x_cut`` (x and y) so its chord is 1 again. A section whose trailing edge is already at
    least ``base_thickness`` thick is returned unchanged.

    Parameters
    ----------
    section : Section
        Section with a round trailing edge (e.g. a mirrored boomerang section).
    base_thickness : float
        Thickness of the blunt base [chord], in (0, 0.05].
    """
    _check_range("base_thickness", base_thickness, 1e-4, 0.05)
    xs = 1.0 - np.geomspace(1e-6, 0.3, 2000)[::-1]  # fine toward the trailing edge
    th = section.thickness(xs)
    if th[-1] >= base_thickness:
        return section
    thick = np.nonzero(th >= base_thickness)[0]
    if thick.size == 0:
        raise AirfoilInputError(
            f"base_thickness: {base_thickness:g} is thicker than the rear 30 % of {section.name!r}"
        )
    i = int(thick[-1])
    # Linear refinement between stations i and i+1.
    f = (th[i] - base_thickness) / (th[i] - th[i + 1])
    x_cut = float(xs[i] + f * (xs[i + 1] - xs[i]))
    up, lo = section.upper, section.lower
    yu_cut = float(section._interp(x_cut, "upper"))
    yl_cut = float(section._interp(x_cut, "lower"))
    up = np.vstack([up[up[:, 0] < x_cut], [x_cut, yu_cut]])
    lo = np.vstack([lo[lo[:, 0] < x_cut], [x_cut, yl_cut]])
    return Section(section.name, _assemble(up, lo) / x_cut)


def reversed_section(
    section: Section, base_fraction: float | None = DEFAULT_BASE_FRACTION
) -> Section:
    """The section as reversed flow sees it: :func:`mirror`, then its round end cut.

    Every polar source (thin-airfoil theory included) analyses this shape for
    ``flow="reversed"``, so all of them see the same geometry. The old rounded leading edge, now
    the trailing edge, is cut by :func:`trim_trailing_edge` to a blunt base of
    ``base_fraction × max thickness`` (1 % chord for the standard 5 % section). Viscous tools
    need it; thin-airfoil theory needs it too, because the mean line of a flat-bottomed section
    rises steeply over the nose (``z ∝ √x``), and at the trailing edge the Kutta condition
    weights that tiny, steep "flap" so strongly that the zero-lift angle depends on how finely
    the nose is sampled (see docs/airfoil.md for the numbers).

    Parameters
    ----------
    section : Section
        Section in its forward frame.
    base_fraction : float or None
        Base thickness as a fraction of the maximum thickness, in (0, 0.5]; ``None`` keeps the
        raw mirrored shape.
    """
    m = mirror(section)
    if base_fraction is None:
        return m
    _check_range("base_fraction", base_fraction, 1e-3, 0.5)
    return trim_trailing_edge(m, base_fraction * section.max_thickness)


def _check_range(
    field_name: str, value: float, lo: float, hi: float, *, hi_open: bool = False
) -> None:
    ok = np.isfinite(value) and lo <= value and (value < hi if hi_open else value <= hi)
    if not ok:
        bracket = ")" if hi_open else "]"
        raise AirfoilInputError(f"{field_name}: {value!r} is outside [{lo:g}, {hi:g}{bracket}")
