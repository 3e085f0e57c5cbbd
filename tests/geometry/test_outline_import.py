"""Outline → config: exact plate mass properties kept, handedness, the example, the CLI."""

from __future__ import annotations

import json
import tomllib

import numpy as np
import pytest
from _outline_shapes import EXAMPLE_SVG, EXAMPLE_TOML, v_shape
from shapely import affinity
from typer.testing import CliRunner

from boomsim.cli import app
from boomsim.config import config_from_dict, load_config
from boomsim.geometry.boomerang import boomerang_mass, boomerang_planform
from boomsim.geometry.massprops import plate_properties
from boomsim.models.bet.from_outline import config_toml, outline_boomerang
from boomsim.models.bet.outline_io import load_outline
from boomsim.models.bet.report import REPORT_KEYS, planform_report

runner = CliRunner()


def test_plate_mass_properties_are_the_boomerangs_own():
    # The imported config carries the polygon's exact mass properties (about the hub-centred
    # outline), and the 6-DOF model flies them, not the arm strips' (which differ).
    imported = outline_boomerang(v_shape(110.0), thickness_m=0.004, mass_kg=0.09)
    config = config_from_dict(imported.config)
    exact = plate_properties(imported.polygon, 0.004, mass_kg=0.09)
    flown = boomerang_mass(config.boomerang, boomerang_planform(config.boomerang))
    assert flown.mass_kg == pytest.approx(0.09, rel=1e-12)
    np.testing.assert_allclose(flown.com_b[:2], exact.com_m[:2], rtol=0, atol=1e-15)
    np.testing.assert_allclose(flown.inertia_b, exact.inertia_kgm2, rtol=0, atol=1e-18)
    report = planform_report(config)
    assert report["mass_source"] == "given"
    assert report["area_m2"] == pytest.approx(exact.area_m2, rel=1e-5)  # stored to 1 µm


def test_density_default_is_plywood():
    imported = outline_boomerang(v_shape(), thickness_m=0.005)
    assert imported.plate.density_kgpm3 == pytest.approx(700.0, rel=1e-12)


def test_left_handed_outline_is_the_mirror_of_the_right_handed_twin():
    # A left-handed boomerang is drawn as the mirror image; boomsim stores its right-handed
    # twin (the same arms) and flies it mirrored (throw.handedness = "left").
    right = outline_boomerang(v_shape(110.0), mass_kg=0.08)
    mirrored = affinity.scale(v_shape(110.0), xfact=1.0, yfact=-1.0, origin=(0, 0))
    left = outline_boomerang(mirrored, mass_kg=0.08, handedness="left")
    assert left.config["throw"]["handedness"] == "left"
    assert left.config["boomerang"]["arms"] == right.config["boomerang"]["arms"]
    np.testing.assert_allclose(left.plate.inertia_kgm2, right.plate.inertia_kgm2, atol=1e-18)
    report = planform_report(config_from_dict(left.config))
    # Drawn as held: the report mirrors back (y → −y), I_xy changes sign.
    assert report["com_m"][1] == pytest.approx(-right.plate.com_m[1], abs=1e-9)
    assert report["inertia_kgm2"][0][1] == pytest.approx(-right.plate.inertia_kgm2[0, 1])


def test_leading_edges_face_the_spin():
    # Right-handed: spins counter-clockwise seen from the top, so the leading edge of an arm
    # along +x is on its +y side (the side z × d).
    report = planform_report(config_from_dict(outline_boomerang(v_shape(120.0)).config))
    arm = next(a for a in report["arms"] if abs(a["azimuth_deg"]) < 1e-3)
    lead, trail = np.array(arm["leading_edge_m"]), np.array(arm["trailing_edge_m"])
    assert np.all(lead[:, 1] > trail[:, 1])


def test_example_is_in_sync_with_its_svg():
    # Regression pin: the shipped TOML is the import of the shipped SVG plus its [throw].
    shipped = tomllib.loads(EXAMPLE_TOML.read_text())
    fresh = outline_boomerang(
        load_outline(EXAMPLE_SVG), description=shipped["boomerang"]["description"]
    )
    again = tomllib.loads(config_toml(fresh.config))
    assert shipped["boomerang"] == again["boomerang"]


@pytest.mark.slow
def test_example_flies_a_known_return():
    from boomsim.simulate import simulate

    summary = simulate(load_config(EXAMPLE_TOML)).summary()
    assert summary["returned"] is True
    assert summary["miss_distance_m"] < 0.5
    assert summary["flight_time_s"] > 3.0


def test_cli_from_outline_writes_a_valid_config(tmp_path):
    out = tmp_path / "mine.toml"
    result = runner.invoke(app, ["planform", "from-outline", str(EXAMPLE_SVG), "--out", str(out)])
    assert result.exit_code == 0, result.output
    assert f"wrote: {out}" in result.stderr  # the file named, as by every command
    config = load_config(out)
    assert config.boomerang.arms is not None and len(config.boomerang.arms) == 2
    assert config.boomerang.blades == 2  # derived for the paper model


def test_cli_from_outline_error_writes_nothing(tmp_path):
    out = tmp_path / "mine.toml"
    result = runner.invoke(
        app, ["planform", "from-outline", str(EXAMPLE_SVG), "--out", str(out), "--units", "m"]
    )
    assert result.exit_code == 2
    # the drawing's 433.2 mm read as metres
    assert "span = 433.2 m" in result.output and "Traceback" not in result.output
    assert list(tmp_path.iterdir()) == []
    bad = tmp_path / "x.svg"
    bad.write_text('<svg xmlns="http://www.w3.org/2000/svg"><path d="M0 0 L9 0 L9 9"/></svg>')
    result = runner.invoke(app, ["planform", "from-outline", str(bad), "--out", str(out)])
    assert result.exit_code == 2 and "outline is open" in result.output
    assert not out.exists()
    # A file name is user text: shown as written, never read as rich markup.
    result = runner.invoke(app, ["planform", "from-outline", "[bold]y.svg", "--out", str(out)])
    assert result.exit_code == 2 and "not found: [bold]y.svg" in result.output


def test_cli_show_json_and_png(tmp_path):
    png = tmp_path / "planform.png"
    result = runner.invoke(
        app, ["planform", "show", str(EXAMPLE_TOML), "--json", "--out", str(png)]
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert set(REPORT_KEYS) <= set(data)
    assert np.array(data["inertia_kgm2"]).shape == (3, 3)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_strip_report_of_the_straight_stick():
    # Oracle: paper-typical is a 0.30 × 0.04 × 0.002 stick pitched 5°: strip area 0.012 m²,
    # I_zz of the slab m(L² + (C cos p)² + (t sin p)²)/12; the span is the tip-to-tip
    # diagonal of the strips as drawn (full chord, unpitched), sqrt(0.30² + C²).
    report = planform_report({"preset": "paper-typical"})
    assert report["area_m2"] == pytest.approx(0.012, rel=1e-12)
    c, t = 0.04 * np.cos(np.radians(5.0)), 0.002 * np.sin(np.radians(5.0))
    assert report["span_m"] == pytest.approx(np.hypot(0.30, 0.04), rel=1e-12)
    izz = 0.05 * (0.30**2 + c**2 + t**2) / 12
    assert report["inertia_kgm2"][2][2] == pytest.approx(izz, rel=1e-9)
    assert report["mass_source"] == "strips"


def test_presets_show_prints_the_toml():
    result = runner.invoke(app, ["presets", "--show", "azuma-120"])
    assert result.exit_code == 0
    assert tomllib.loads(result.stdout)["boomerang"]["mass_kg"] == 0.13
    result = runner.invoke(app, ["presets", "--show", "nope"])
    assert result.exit_code == 2 and "unknown preset" in result.output


def test_presets_show_says_where_a_known_return_is():
    """The new-user trial: the shown file of a sport preset flew the paper model at its default
    throw, and nothing said that its known return (a throw, the 6-DOF model and a section) is
    not in it. The text stays a TOML file."""
    result = runner.invoke(app, ["presets", "--show", "sport-triblader"])
    assert result.exit_code == 0
    assert "boomsim fly --preset sport-triblader --known-throw" in result.stdout
    assert tomllib.loads(result.stdout)["boomerang"]["mass_kg"] == 0.0978
    plain = runner.invoke(app, ["presets", "--show", "triblader-52g"]).stdout
    assert "--known-throw" not in plain


@pytest.mark.parametrize("name", ["sport-triblader", "paper-v120"])
def test_presets_show_known_throw_writes_a_file_that_flies_the_known_return(name, tmp_path):
    """The new-user trial: a copied preset file could not carry its known return. Oracle: the
    file flies the flight of `fly --preset NAME --known-throw`, summary for summary."""
    result = runner.invoke(app, ["presets", "--show", name, "--known-throw"])
    assert result.exit_code == 0, result.output
    path = tmp_path / "known.toml"
    path.write_text(result.stdout)
    assert tomllib.loads(result.stdout)["model"]["name"] == "bet"

    def flown(*args):
        fly = runner.invoke(app, ["fly", *args, "--json", "--no-plots", "--out", str(tmp_path)])
        assert fly.exit_code == 0, fly.output
        return json.loads(fly.stdout)

    assert flown(str(path)) == flown("--preset", name, "--known-throw")
    refused = runner.invoke(app, ["presets", "--show", "triblader-52g", "--known-throw"])
    assert refused.exit_code == 2 and refused.stdout == ""  # nothing half-written
    assert "no known returning 6-DOF throw" in refused.output


@pytest.mark.parametrize("hole_radius", [0.004, 0.008, 0.012])
def test_a_hole_at_the_hub_moves_no_arm(hole_radius):
    """A lightening hole at the hub had bent the medial axis: a symmetric tri-blader with an
    8 mm centre hole got arms of 192/235/235 mm at 0/126/234° and its hub 28 mm off (a new
    user's trial). Oracle: the same outline without the hole (its arms) and the plate's
    symmetry (the centre of mass at the hub); the hole still counts in the mass properties
    (the polygon moments of the outline with the hole, ``plate_properties``)."""
    from _outline_shapes import tri_blader
    from shapely.geometry import Point
    from shapely.ops import unary_union

    solid = unary_union([tri_blader(0.2, 0.04), Point(0, 0).buffer(0.035)])
    holed = solid.difference(Point(0, 0).buffer(hole_radius))
    plain = outline_boomerang(solid, mass_kg=0.09)
    found = outline_boomerang(holed, mass_kg=0.09)
    for a, b in zip(plain.arms.arms, found.arms.arms, strict=True):
        assert b.length_m == pytest.approx(a.length_m, abs=1e-9)
        assert b.azimuth_deg == pytest.approx(a.azimuth_deg, abs=1e-9)
        assert b.root_chord_m == pytest.approx(a.root_chord_m, abs=1e-9)
    assert found.arms.hub_m == pytest.approx((0.0, 0.0), abs=1e-9)
    com = found.config["boomerang"]["com_m"]
    assert np.hypot(*com) < 1e-6 * 0.2
    exact = plate_properties(holed, 0.005, mass_kg=0.09)
    assert found.plate.inertia_kgm2[2][2] == pytest.approx(exact.inertia_kgm2[2][2], rel=1e-12)
    # the same mass with the centre cut out lies farther out on average: a larger I_z
    assert found.plate.inertia_kgm2[2][2] > plain.plate.inertia_kgm2[2][2]


@pytest.mark.parametrize("handedness", ["right", "left"])
def test_the_arm_table_is_as_held_like_the_drawing(tmp_path, handedness):
    """A left-handed import listed the stored right-handed twin's azimuths (250°) beside a
    drawing and a centre of mass as held (110°; a new user's trial). Oracle: the outline as
    drawn, whose arms lie at 110° and 0° for either hand (the file is the drawing)."""
    out = tmp_path / "b.toml"
    args = ["planform", "from-outline", str(EXAMPLE_SVG), "--out", str(out)]
    result = runner.invoke(app, [*args, "--handedness", handedness], env={"COLUMNS": "120"})
    assert result.exit_code == 0, result.output
    shown = runner.invoke(app, ["planform", "show", str(out)], env={"COLUMNS": "120"})
    for text in (result.stdout, shown.stdout):
        rows = [line for line in text.splitlines() if line.startswith(("│   1 ", "│   2 "))]
        assert sorted(row.split("│")[3].strip() for row in rows) == ["-0.001", "110"], text
        assert ("as held (left-handed)" in text) == (handedness == "left")
