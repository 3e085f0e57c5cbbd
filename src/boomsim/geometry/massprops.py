"""Exact mass properties of a uniform flat plate cut to a polygon (holes allowed), SI.

The plate lies in the body x–y plane, mid-plane at ``z = 0``, thickness ``t``, uniform density
``ρ``. Its area moments follow exactly from the polygon's vertices by Green's theorem, ring by
ring (exterior counter-clockwise, holes clockwise, so a hole subtracts):

* ``A = ½ Σ c_i``, with ``c_i = x_i·y_{i+1} − x_{i+1}·y_i``;
* ``∫x dA = ⅙ Σ c_i (x_i + x_{i+1})`` (likewise ``y``);
* ``∫x² dA = 1/12 Σ c_i (x_i² + x_i x_{i+1} + x_{i+1}²)`` (likewise ``y``);
* ``∫xy dA = 1/24 Σ c_i (x_i y_{i+1} + 2 x_i y_i + 2 x_{i+1} y_{i+1} + x_{i+1} y_i)``.

With ``m = ρ·t·A`` and ``σ = ρ·t`` the inertia tensor about the origin, body axes, is

``I_xx = σ∫y² dA + m t²/12``, ``I_yy = σ∫x² dA + m t²/12``, ``I_zz = σ∫(x² + y²) dA``,
``I_xy = −σ∫xy dA``, ``I_xz = I_yz = 0`` (the plate is symmetric about its mid-plane);

the parallel-axis theorem moves it to the centre of mass. The ``m t²/12`` terms are those of a
slab of thickness ``t`` about an in-plane axis through its mid-plane.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["PlateProperties", "check_plate", "plate_polygon", "plate_properties"]


@dataclass(frozen=True)
class PlateProperties:
    """Mass properties of a uniform plate.

    Attributes
    ----------
    area_m2 : float
        Plan area [m²] (holes subtracted).
    mass_kg : float
        Mass [kg].
    com_m : ndarray (3,)
        Centre of mass in the polygon's coordinates [m] (``z = 0``).
    inertia_kgm2 : ndarray (3, 3)
        Inertia tensor about the centre of mass, body axes [kg·m²].
    thickness_m : float
        Plate thickness [m].
    """

    area_m2: float
    mass_kg: float
    com_m: np.ndarray
    inertia_kgm2: np.ndarray
    thickness_m: float

    @property
    def density_kgpm3(self) -> float:
        """Material density [kg/m³]."""
        return self.mass_kg / (self.area_m2 * self.thickness_m)


def check_plate(polygon, where: str = "outline") -> None:
    """Raise ``ValueError`` unless ``polygon`` is one plate: simple rings, holes strictly inside.

    The moments below are exact for such a shape only: a self-intersecting (bow-tie) ring's
    lobes cancel, and a hole that is not inside the outside ring subtracts area the plate does
    not have (a negative area, a negative mass).

    Parameters
    ----------
    polygon : shapely Polygon or MultiPolygon
        The plan shape [m].
    where : str
        What the shape is, for the message (``"boomerang.outline_m"``).
    """
    from shapely.geometry import Polygon
    from shapely.validation import explain_validity

    for k, part in enumerate(getattr(polygon, "geoms", [polygon])):
        name = where if k == 0 and not hasattr(polygon, "geoms") else f"{where} part {k + 1}"
        outer = Polygon(part.exterior.coords)
        rings = [outer] + [Polygon(h.coords) for h in part.interiors]
        for i, ring in enumerate(rings):
            if not (ring.is_valid and ring.area > 0):
                why = explain_validity(ring) if not ring.is_valid else "no area"
                raise ValueError(
                    f"{name}[{i}]: the ring is self-intersecting or has no area ({why}); each "
                    "ring must be a simple closed polygon"
                )
        for i, hole in enumerate(rings[1:], start=1):
            if not outer.contains_properly(hole):
                raise ValueError(
                    f"{name}[{i}]: the hole is not strictly inside the outside ring {name}[0] "
                    "(a hole must lie inside it without touching its edge)"
                )
            for j in range(1, i):
                if hole.intersects(rings[j]):
                    raise ValueError(f"{name}[{j}] and {name}[{i}]: the holes overlap or touch")
    if not polygon.is_valid:  # parts of a MultiPolygon that overlap, or a ring pinched
        raise ValueError(f"{where}: not a valid shape ({explain_validity(polygon)})")


def plate_polygon(rings, where: str = "outline"):
    """The shapely Polygon of ``rings`` (the outside, then holes), checked by :func:`check_plate`.

    Parameters
    ----------
    rings : sequence of (n, 2) array_like
        The outside ring first, then the holes [m]; each at least 3 vertices.
    where : str
        What the rings are, for the message.

    Returns
    -------
    shapely.geometry.Polygon
    """
    from shapely.geometry import Polygon

    if len(rings) == 0:
        raise ValueError(f"{where}: no ring (the outside ring comes first, then the holes)")
    polygon = Polygon(rings[0], list(rings[1:]))
    check_plate(polygon, where)
    return polygon


def _ring_moments(xy: np.ndarray) -> np.ndarray:
    """``[A, ∫x, ∫y, ∫x², ∫y², ∫xy]`` of one closed ring (signed: counter-clockwise > 0)."""
    x0, y0 = xy[:, 0], xy[:, 1]
    x1, y1 = np.roll(x0, -1), np.roll(y0, -1)
    c = x0 * y1 - x1 * y0
    return np.array(
        [
            np.sum(c) / 2.0,
            np.sum(c * (x0 + x1)) / 6.0,
            np.sum(c * (y0 + y1)) / 6.0,
            np.sum(c * (x0 * x0 + x0 * x1 + x1 * x1)) / 12.0,
            np.sum(c * (y0 * y0 + y0 * y1 + y1 * y1)) / 12.0,
            np.sum(c * (x0 * y1 + 2.0 * x0 * y0 + 2.0 * x1 * y1 + x1 * y0)) / 24.0,
        ]
    )


def _open_ring(coords) -> np.ndarray:
    xy = np.asarray(coords, dtype=float)[:, :2]
    if len(xy) > 1 and np.array_equal(xy[0], xy[-1]):
        xy = xy[:-1]
    return xy


def plate_properties(
    polygon, thickness_m: float, *, mass_kg: float | None = None, density_kgpm3: float | None = None
) -> PlateProperties:
    """Exact mass properties of a uniform plate cut to ``polygon``.

    Parameters
    ----------
    polygon : shapely Polygon or MultiPolygon
        The plan shape [m]; holes (interior rings) are cut out. It must be one valid plate
        (:func:`check_plate`; a ``ValueError`` names the ring otherwise).
    thickness_m : float
        Plate thickness [m], > 0.
    mass_kg, density_kgpm3 : float
        Exactly one: the total mass [kg] (the density follows) or the density [kg/m³].

    Returns
    -------
    PlateProperties
    """
    from shapely.geometry.polygon import orient

    if not (math.isfinite(thickness_m) and thickness_m > 0):
        raise ValueError(f"thickness_m = {thickness_m!r}: must be > 0 m")
    if (mass_kg is None) == (density_kgpm3 is None):
        raise ValueError("plate_properties needs exactly one of mass_kg and density_kgpm3")
    check_plate(polygon)
    parts = list(getattr(polygon, "geoms", [polygon]))
    moments = np.zeros(6)
    for part in parts:
        part = orient(part, sign=1.0)  # exterior counter-clockwise, holes clockwise
        moments += _ring_moments(_open_ring(part.exterior.coords))
        for hole in part.interiors:
            moments += _ring_moments(_open_ring(hole.coords))
    area, sx, sy, sxx, syy, sxy = moments
    if not area > 0:
        raise ValueError(f"outline area = {area:g} m²: the shape has no area")
    if mass_kg is not None:
        sigma = float(mass_kg / area)  # areal density [kg/m²]
    else:
        assert density_kgpm3 is not None  # exactly one of the two, checked above
        sigma = float(density_kgpm3 * thickness_m)
    mass = sigma * area
    cx, cy = sx / area, sy / area
    # Second moments about the centroid (parallel-axis theorem on the area integrals).
    ixx_a = syy - area * cy * cy
    iyy_a = sxx - area * cx * cx
    ixy_a = sxy - area * cx * cy
    slab = mass * thickness_m**2 / 12.0
    inertia = np.array(
        [
            [sigma * ixx_a + slab, -sigma * ixy_a, 0.0],
            [-sigma * ixy_a, sigma * iyy_a + slab, 0.0],
            [0.0, 0.0, sigma * (ixx_a + iyy_a)],
        ]
    )
    return PlateProperties(
        area_m2=float(area),
        mass_kg=float(mass),
        com_m=np.array([cx, cy, 0.0]),
        inertia_kgm2=inertia,
        thickness_m=float(thickness_m),
    )
