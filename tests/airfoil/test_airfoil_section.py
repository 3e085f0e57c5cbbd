"""Section geometry: presets, parameters, mirroring, trimming, .dat files."""

from __future__ import annotations

import numpy as np
import pytest

import boomsim.airfoil as af


def test_standard_section_has_requested_shape():
    s = af.standard_section(thickness=0.05, x_max_thickness=0.3, te_thickness=0.002)
    x = np.linspace(0.0, 1.0, 2001)
    th = s.thickness(x)
    assert s.max_thickness == pytest.approx(0.05, rel=1e-3)
    assert x[np.argmax(th)] == pytest.approx(0.3, abs=0.01)
    assert th[-1] == pytest.approx(0.002, abs=1e-6)
    np.testing.assert_allclose(s.lower[:, 1], 0.0, atol=1e-15)  # flat bottom


def test_leading_edge_radius_is_the_parameter():
    # y_u ≈ sqrt(2 r x) near the nose (flat bottom): r = y²/(2x).
    r = 0.008
    s = af.standard_section(le_radius=r, n_points=401)
    up = s.upper[1:6]
    np.testing.assert_allclose(up[:, 1] ** 2 / (2 * up[:, 0]), r, rtol=0.02)


def test_undercut_raises_bottom_and_adds_camber():
    flat, cut = af.standard_section(), af.standard_section(undercut=0.01)
    assert np.max(cut.lower[:, 1]) == pytest.approx(0.01, rel=1e-3)
    assert af.thin_airfoil(cut).alpha_l0_rad < af.thin_airfoil(flat).alpha_l0_rad


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"thickness": 0.5}, "thickness"),
        ({"le_radius": 0.5}, "le_radius"),
        ({"x_max_thickness": 0.9}, "x_max_thickness"),
        ({"undercut": 0.03}, "undercut"),
    ],
)
def test_bad_parameters_name_the_field(kwargs, field):
    with pytest.raises(af.AirfoilInputError, match=field):
        af.standard_section(**kwargs)


@pytest.mark.parametrize("name", ["standard", "flat-plate", "naca0012", "naca2412"])
def test_mirror_twice_is_identity(name):
    s = af.get_section(name)
    m = af.mirror(s)
    mm = af.mirror(m)
    np.testing.assert_allclose(mm.coordinates, s.coordinates, atol=1e-15)
    assert mm.name == s.name
    # mirrored: x -> 1 - x, y unchanged: thickness and camber are reflected
    x = np.linspace(0.01, 0.99, 50)
    np.testing.assert_allclose(m.thickness(x), s.thickness(1 - x), atol=2e-4)
    np.testing.assert_allclose(m.camber(x), s.camber(1 - x), atol=2e-4)


def test_mirrored_standard_keeps_up_and_has_round_trailing_edge():
    s = af.standard_section()
    m = af.mirror(s)
    assert np.all(m.upper[:, 1] >= m.lower[:, 1])
    assert m.thickness(1.0) == pytest.approx(0.0, abs=1e-12)  # old round nose
    assert m.thickness(0.0) == pytest.approx(0.0025, abs=1e-9)  # old TE, now a flat face


def test_reversed_section_cuts_round_end_to_blunt_base():
    s = af.standard_section()
    r = af.reversed_section(s)
    assert r.thickness(1.0) == pytest.approx(0.2 * s.max_thickness, rel=0.01)
    assert r.coordinates[:, 0].max() == pytest.approx(1.0)
    assert r.max_thickness == pytest.approx(s.max_thickness, rel=0.01)


@pytest.mark.parametrize("name", ["standard", "naca0012", "naca2412"])
def test_dat_roundtrip(tmp_path, name):
    s = af.get_section(name)
    p = tmp_path / "foil.dat"
    p.write_text(af.format_dat(s))
    back = af.load_dat(p)
    assert back.name == s.name
    # naca2412's upper nose reaches x = -6e-5: the file is rescaled to unit chord.
    np.testing.assert_allclose(
        back.coordinates, s.coordinates, atol=1e-7 if s.name != "naca2412" else 1e-4
    )
    assert af.get_section(str(p)).name == s.name


def test_dat_error_names_the_line(tmp_path):
    lines = af.format_dat(af.naca4("0012")).splitlines()
    lines[5] = "0.95 abc"
    p = tmp_path / "bad.dat"
    p.write_text("\n".join(lines))
    with pytest.raises(af.SectionFileError, match=r"line 6"):
        af.load_dat(p)
    assert issubclass(af.SectionFileError, ValueError)


def test_dat_wrong_order_names_the_line():
    text = "name\n1 0\n0.5 0.05\n0.7 0.04\n0 0\n0.5 -0.05\n0.8 -0.02\n1 0\n"
    with pytest.raises(af.SectionFileError, match=r"line 4.*Selig"):
        af.parse_dat(text)


def test_dat_lednicer_is_recognised():
    text = "name\n3. 3.\n\n0 0\n0.5 0.05\n1 0\n\n0 0\n0.5 -0.05\n1 0\n"
    with pytest.raises(af.SectionFileError, match=r"line 2.*Lednicer"):
        af.parse_dat(text)


def test_unknown_section_is_a_clear_error():
    with pytest.raises(af.AirfoilInputError, match="section: 'bogus'"):
        af.get_section("bogus")
