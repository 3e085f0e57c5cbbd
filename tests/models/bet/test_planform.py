"""Mass properties and discretisation of planforms (oracles: closed forms of rods and plates)."""

import math
from dataclasses import replace

import numpy as np
import pytest

from boomsim.geometry.elements import discretize, mass_properties
from boomsim.geometry.planform import PRESETS, Arm, Planform


def test_rod_pair_inertia_is_m_r2_over_3():
    # Two radial blades of length R with negligible chord and thickness: I_z = m·R²/3.
    radius, mass = 0.3, 0.2
    arm = dict(length_m=radius, root_chord_m=1e-5)
    rods = Planform(
        arms=(Arm(azimuth_deg=0.0, **arm), Arm(azimuth_deg=180.0, **arm)),
        thickness_m=1e-6,
        mass_kg=mass,
    )
    props = mass_properties(rods)
    assert props.mass_kg == pytest.approx(mass, rel=1e-12)
    assert np.allclose(props.com_b, 0.0, atol=1e-15)
    assert props.inertia_b[2, 2] == pytest.approx(mass * radius**2 / 3, rel=1e-8)
    assert props.inertia_b[1, 1] == pytest.approx(mass * radius**2 / 3, rel=1e-8)
    assert props.inertia_b[0, 0] == pytest.approx(0.0, abs=1e-10)


@pytest.mark.parametrize("name", sorted(PRESETS))
def test_perpendicular_axis_theorem_for_thin_plates(name):
    # Flat (unpitched, not coned) and thin: a planar body. (A pitched or coned blade is not
    # planar: the test fails.)
    arms = tuple(
        replace(a, root_pitch_deg=0.0, tip_pitch_deg=0.0, dihedral_deg=0.0)
        for a in PRESETS[name].arms
    )
    thin = Planform(arms=arms, thickness_m=1e-7, mass_kg=0.1)
    inertia = mass_properties(thin).inertia_b
    # exact but for the plate's thickness, (h/L)² ≈ 4e-13: measured 2.7e-13 at worst (paper-v120)
    assert inertia[0, 0] + inertia[1, 1] == pytest.approx(inertia[2, 2], rel=2e-12)
    assert abs(inertia[0, 2]) < 1e-12 and abs(inertia[1, 2]) < 1e-12


def test_single_plate_with_offset_com_parallel_axis():
    # One rectangular arm from the reference point: CoM at L/2 along its azimuth; about the CoM
    # the rectangle gives I_z = m(L² + C²)/12, I_span = m(C² + h²)/12, I_chord = m(L² + h²)/12.
    length, chord, h, mass, az = 0.4, 0.05, 0.004, 0.3, math.radians(30.0)
    plate = Planform(
        arms=(
            Arm(length_m=length, root_chord_m=chord, azimuth_deg=30.0, root_offset_m=(0.1, -0.2)),
        ),
        thickness_m=h,
        mass_kg=mass,
    )
    props = mass_properties(plate)
    b = np.array([math.cos(az), math.sin(az), 0.0])
    assert np.allclose(props.com_b, np.array([0.1, -0.2, 0.0]) + 0.5 * length * b, atol=1e-14)
    t = np.array([-math.sin(az), math.cos(az), 0.0])
    z = np.array([0.0, 0.0, 1.0])
    expected = (
        mass * (chord**2 + h**2) / 12 * np.outer(b, b)
        + mass * (length**2 + h**2) / 12 * np.outer(t, t)
        + mass * (length**2 + chord**2) / 12 * np.outer(z, z)
    )
    assert np.allclose(props.inertia_b, expected, rtol=0, atol=1e-12 * np.max(expected))
    # Parallel-axis theorem: about the arm root (the reference point) the closed forms are
    # I_z = m(L²/3 + C²/12) and I_chord = m(L²/3 + h²/12).
    d = props.com_b - np.array([0.1, -0.2, 0.0])
    about_root = props.inertia_b + mass * (d @ d * np.eye(3) - np.outer(d, d))
    # measured 2.2e-16, 2.2e-16 and 6.2e-15 relative (rounding)
    assert about_root[2, 2] == pytest.approx(mass * (length**2 / 3 + chord**2 / 12), rel=1e-13)
    assert t @ about_root @ t == pytest.approx(mass * (length**2 / 3 + h**2 / 12), rel=1e-13)
    assert b @ about_root @ b == pytest.approx(mass * (chord**2 + h**2) / 12, rel=1e-13)


def test_preset_masses_and_quoted_inertia():
    for name, planform in PRESETS.items():
        assert mass_properties(planform).mass_kg == pytest.approx(planform.mass_kg, rel=1e-12)
        assert planform.description, name
    # docs/reference-boomerangs.md §4 quotes I_z = 1.48e-3 kg·m² for the 98 g tri-blader.
    izz = mass_properties(PRESETS["triblader-98g"]).inertia_b[2, 2]
    assert izz == pytest.approx(1.48e-3, rel=0.05)


def test_leading_edge_vectors_and_coning():
    geometry = discretize(PRESETS["triblader-52g"], 10)
    z = np.array([0.0, 0.0, 1.0])
    for i in range(geometry.n_elements):
        b = geometry.r_b[i] / np.linalg.norm(geometry.r_b[i])
        assert np.allclose(geometry.t_b[i], np.cross(z, b), atol=1e-12)
        assert np.allclose(geometry.nrm_b[i], z)
    coned = Planform(
        arms=(Arm(length_m=0.2, root_chord_m=0.04, dihedral_deg=10.0, sweep_deg=20.0),),
        thickness_m=0.003,
        mass_kg=0.05,
    )
    g = discretize(coned, 8)
    d = g.r_b[-1] - g.r_b[0]
    assert d[2] > 0  # tip toward +z
    assert d[1] < 0  # swept back: the tip trails the spin (t = +y for an arm along +x)
    assert np.allclose(np.einsum("ij,ij->i", g.nrm_b, g.t_b), 0.0, atol=1e-14)
    assert np.allclose(g.nrm_b @ d, 0.0, atol=1e-14)
    assert np.all(g.nrm_b[:, 2] == pytest.approx(math.cos(math.radians(10.0))))


def test_left_handed_planform_is_the_mirror_image():
    right = PRESETS["azuma-120"]
    left = right.mirrored()
    gr, gl = discretize(right, 12), discretize(left, 12)
    mirror = np.array([1.0, -1.0, 1.0])
    assert np.allclose(gl.r_b, gr.r_b * mirror, atol=1e-15)
    assert np.allclose(gl.t_b, gr.t_b * mirror, atol=1e-15)
    assert np.allclose(gl.nrm_b, gr.nrm_b * mirror, atol=1e-15)
    p = np.diag(mirror)
    assert np.allclose(
        mass_properties(left).inertia_b, p @ mass_properties(right).inertia_b @ p, atol=1e-15
    )
    assert gl.spin_sign == -1.0 and gr.spin_sign == 1.0


def test_invalid_planform_names_the_field():
    with pytest.raises(ValueError, match="length_m"):
        Arm(length_m=-1.0, root_chord_m=0.04)
    with pytest.raises(ValueError, match="exactly one"):
        Planform(arms=(Arm(length_m=0.1, root_chord_m=0.04),), thickness_m=0.002)
