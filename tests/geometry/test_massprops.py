"""Exact plate mass properties against independent closed forms (rectangles, holes, L-shape)."""

from __future__ import annotations

import numpy as np
import pytest
from shapely import affinity
from shapely.geometry import Polygon, box

from boomsim.geometry.massprops import plate_properties

T = 0.004  # plate thickness [m]


def _rect_inertia(m: float, b: float, h: float, t: float) -> np.ndarray:
    """Oracle: a b×h×t slab about its centre, b along x: I_xx = m(h²+t²)/12, I_yy = m(b²+t²)/12."""
    return np.diag(
        [m * (h * h + t * t) / 12.0, m * (b * b + t * t) / 12.0, m * (b * b + h * h) / 12]
    )


def test_rectangle_is_b_h3_over_12():
    # Oracle: I_xx = ρt·b·h³/12 + m t²/12 (second moment of area of a rectangle).
    b, h, rho = 0.30, 0.04, 700.0
    props = plate_properties(box(-0.1, 0.3, -0.1 + b, 0.3 + h), T, density_kgpm3=rho)
    m = rho * T * b * h
    assert props.area_m2 == pytest.approx(b * h, rel=1e-14)
    assert props.mass_kg == pytest.approx(m, rel=1e-14)
    assert props.com_m == pytest.approx([-0.1 + b / 2, 0.3 + h / 2, 0.0], abs=1e-15)
    assert props.inertia_kgm2[0, 0] == pytest.approx(
        rho * T * b * h**3 / 12 + m * T * T / 12, rel=1e-12
    )
    np.testing.assert_allclose(
        props.inertia_kgm2, _rect_inertia(m, b, h, T), rtol=1e-11, atol=1e-18
    )


def test_rotated_rectangle_rotates_the_tensor():
    # Oracle: I' = R I Rᵀ for the rectangle turned by 30° about its centre.
    b, h = 0.2, 0.05
    rect = box(-b / 2, -h / 2, b / 2, h / 2)
    props = plate_properties(affinity.rotate(rect, 30.0, origin=(0, 0)), T, mass_kg=0.1)
    c, s = np.cos(np.radians(30)), np.sin(np.radians(30))
    rot = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    expected = rot @ _rect_inertia(0.1, b, h, T) @ rot.T
    np.testing.assert_allclose(props.inertia_kgm2, expected, rtol=1e-11, atol=1e-15)


def test_hole_is_the_difference_of_rectangles():
    # Oracle: a 0.2×0.1 plate with an off-centre 0.05×0.02 hole = outer minus inner rectangle
    # (each about its own centre, moved by the parallel-axis theorem to the combined centroid).
    rho = 650.0
    outer, inner = box(0, 0, 0.2, 0.1), box(0.12, 0.06, 0.17, 0.08)
    props = plate_properties(
        Polygon(outer.exterior.coords, [inner.exterior.coords]), T, density_kgpm3=rho
    )
    parts = []
    for shape, sign in ((outer, 1.0), (inner, -1.0)):
        x0, y0, x1, y1 = shape.bounds
        m = sign * rho * T * (x1 - x0) * (y1 - y0)
        parts.append(
            (
                m,
                np.array([(x0 + x1) / 2, (y0 + y1) / 2, 0.0]),
                _rect_inertia(m, x1 - x0, y1 - y0, T),
            )
        )
    mass = sum(p[0] for p in parts)
    com = sum(p[0] * p[1] for p in parts) / mass
    inertia = sum(
        i + m * (np.dot(c - com, c - com) * np.eye(3) - np.outer(c - com, c - com))
        for m, c, i in parts
    )
    assert props.mass_kg == pytest.approx(mass, rel=1e-13)
    assert props.com_m == pytest.approx(com, abs=1e-15)
    np.testing.assert_allclose(props.inertia_kgm2, inertia, rtol=1e-11, atol=1e-16)
    assert props.inertia_kgm2[0, 1] != 0.0  # the off-centre hole gives a product of inertia


def test_l_shape_is_the_sum_of_two_rectangles():
    # Oracle: an L = a 0.25×0.04 bar + a 0.04×0.21 bar on it; parallel-axis sum; I_xy ≠ 0.
    L = Polygon([(0, 0), (0.25, 0), (0.25, 0.04), (0.04, 0.04), (0.04, 0.25), (0, 0.25)])
    props = plate_properties(L, T, mass_kg=0.08)
    pieces = [box(0, 0, 0.25, 0.04), box(0, 0.04, 0.04, 0.25)]
    sigma = 0.08 / L.area
    com = sum(sigma * p.area * np.array([*p.centroid.coords[0], 0.0]) for p in pieces) / 0.08
    inertia = np.zeros((3, 3))
    for p in pieces:
        x0, y0, x1, y1 = p.bounds
        m = sigma * p.area
        r = np.array([(x0 + x1) / 2, (y0 + y1) / 2, 0.0]) - com
        inertia += _rect_inertia(m, x1 - x0, y1 - y0, T) + m * (r @ r * np.eye(3) - np.outer(r, r))
    assert props.area_m2 == pytest.approx(0.25 * 0.04 + 0.04 * 0.21, rel=1e-14)
    assert props.com_m == pytest.approx(com, abs=1e-15)
    np.testing.assert_allclose(props.inertia_kgm2, inertia, rtol=1e-11, atol=1e-16)
    # The arms lie at (+x, −y) and (−x, +y) of the centre of mass: ∫xy dm < 0, so I_xy > 0.
    assert props.inertia_kgm2[0, 1] > 0


def test_thin_plate_perpendicular_axis_theorem():
    # Oracle: for a plate, I_zz = I_xx + I_yy − 2·m·t²/12 (perpendicular-axis theorem + slab term).
    tri = Polygon([(0, 0), (0.3, 0.05), (0.1, 0.2)])
    i = plate_properties(tri, T, mass_kg=0.05).inertia_kgm2
    assert i[2, 2] == pytest.approx(i[0, 0] + i[1, 1] - 2 * 0.05 * T * T / 12, rel=1e-13)


def test_needs_exactly_one_of_mass_and_density():
    with pytest.raises(ValueError, match="exactly one"):
        plate_properties(box(0, 0, 1, 1), T)
    with pytest.raises(ValueError, match="thickness_m"):
        plate_properties(box(0, 0, 1, 1), 0.0, mass_kg=1.0)
