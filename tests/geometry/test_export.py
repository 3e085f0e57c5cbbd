"""``boomsim planform export``: 1:1 cutting templates as SVG, DXF, PDF and STL.

Oracles, per test:

* the project's own outline importer (``parse_outline``, behind ``planform from-outline``) reads
  the exported SVG and DXF back, and the exact plate properties of what it reads
  (``plate_properties``, Green's theorem) equal the config's: ``com_m`` and ``inertia_kgm2``
  that ``from-outline`` computed for the example, or a rectangle's ``m (a² + b²)/12`` by hand.
  Tolerances as measured: the DXF gives back the numbers to ~1e-16 (it holds full floats; we
  ask 1e-9); the SVG to ~1e-6 relative (its coordinates are written to 0.1 µm, and the mm → px
  → m conversion of svgelements costs another ~1e-6; we ask 1e-5, com to 1 µm);
* the sheet's geometry: the SVG's ``width="…mm"`` over its ``viewBox`` is one user unit per mm
  and its scale bar is 100 of them; the PDF's page is the sheet in points (72/25.4 per mm) and
  its scale bar is 100 mm = 283.46 pt long in the page's content stream;
* topology and the divergence theorem for the STL: every directed edge once and its reverse
  once (closed, consistently oriented), the volume ``⅙ Σ v₀·(v₁ × v₂)`` equal to area × thickness.
"""

from __future__ import annotations

import re
import tomllib
import xml.etree.ElementTree as ET
import zlib
from pathlib import Path

import numpy as np
import pytest
from shapely.geometry import Polygon
from typer.testing import CliRunner

from boomsim.cli import app
from boomsim.geometry.massprops import plate_properties
from boomsim.models.bet.outline_io import load_outline

EXAMPLE = Path(__file__).parents[2] / "examples" / "classic-two-blader.toml"
CONFIG = tomllib.loads(EXAMPLE.read_text())["boomerang"]
runner = CliRunner()


def _export(tmp_path, fmt, *args, config=EXAMPLE):
    out = tmp_path / f"template.{fmt}"
    result = runner.invoke(app, ["planform", "export", str(config), "--out", str(out), *args])
    assert result.exit_code == 0, result.output
    return out


def _plate(polygon):
    return plate_properties(polygon, CONFIG["thickness_m"], mass_kg=CONFIG["mass_kg"])


def _with_hole(tmp_path) -> Path:
    """The example with a 6 mm square hole near its elbow (a written config file)."""
    import tomli_w

    data = tomllib.loads(EXAMPLE.read_text())
    shape = Polygon(data["boomerang"]["outline_m"][0])
    x, y = shape.buffer(-0.01).representative_point().coords[0]
    hole = [[x - 0.003, y - 0.003], [x - 0.003, y + 0.003], [x + 0.003, y + 0.003],
            [x + 0.003, y - 0.003]]  # fmt: skip
    data["boomerang"]["outline_m"] = [data["boomerang"]["outline_m"][0], hole]
    del data["boomerang"]["com_m"], data["boomerang"]["inertia_kgm2"]
    path = tmp_path / "holed.toml"
    path.write_text(tomli_w.dumps(data), encoding="utf-8")
    return path


def test_dxf_reimports_to_the_same_plate(tmp_path):
    """The example as shipped: the read-back DXF's plate is its ``outline_m``'s, and the
    config's ``com_m`` and tensor (which ``from-outline`` computed from the drawing before it
    stored the outline simplified: 7e-8 m and 1.1e-6 relative apart, measured)."""
    plate = _plate(load_outline(_export(tmp_path, "dxf")))
    stored = _plate(Polygon(CONFIG["outline_m"][0]))
    assert plate.area_m2 == pytest.approx(stored.area_m2, rel=1e-9)
    np.testing.assert_allclose(plate.com_m, stored.com_m, rtol=0, atol=1e-9)
    np.testing.assert_allclose(plate.inertia_kgm2, stored.inertia_kgm2, rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(plate.com_m[:2], CONFIG["com_m"], rtol=0, atol=1e-6)
    np.testing.assert_allclose(plate.inertia_kgm2, CONFIG["inertia_kgm2"], rtol=1e-5, atol=1e-10)


def test_svg_reimports_to_the_same_plate_with_its_hole(tmp_path):
    config = _with_hole(tmp_path)
    rings = tomllib.loads(config.read_text())["boomerang"]["outline_m"]
    original = Polygon(rings[0], rings[1:])
    svg = load_outline(_export(tmp_path, "svg", config=config))
    dxf = load_outline(_export(tmp_path, "dxf", config=config))
    assert len(svg.interiors) == len(dxf.interiors) == 1
    want = _plate(original)
    for shape, rtol, atol in ((svg, 1e-5, 1e-6), (dxf, 1e-9, 1e-9)):
        got = _plate(shape)
        assert got.area_m2 == pytest.approx(want.area_m2, rel=rtol)
        np.testing.assert_allclose(got.inertia_kgm2, want.inertia_kgm2, rtol=rtol, atol=1e-12)
        # the SVG sheet moves the drawing: compare the centre from the outline's corner
        corner = np.array([*shape.bounds[:2], 0.0]) - np.array([*original.bounds[:2], 0.0])
        np.testing.assert_allclose(got.com_m - corner, want.com_m, rtol=0, atol=atol)


def test_a_rectangle_arm_is_its_rectangle(tmp_path):
    """Arms alone: the outline is the arms' plan shape, here a 300 × 50 mm plate."""
    length, chord, mass = 0.3, 0.05, 0.06
    config = tmp_path / "stick.toml"
    config.write_text(
        "[boomerang]\nmass_kg = 0.06\nthickness_m = 0.004\n"
        "[[boomerang.arms]]\nlength_m = 0.3\nroot_chord_m = 0.05\n",
        encoding="utf-8",
    )
    plate = plate_properties(
        load_outline(_export(tmp_path, "dxf", config=config)), 0.004, mass_kg=mass
    )
    assert plate.area_m2 == pytest.approx(length * chord, rel=1e-9)
    np.testing.assert_allclose(plate.com_m, [length / 2, 0.0, 0.0], atol=1e-12)
    assert plate.inertia_kgm2[2, 2] == pytest.approx(mass * (length**2 + chord**2) / 12, rel=1e-9)


def test_left_mirrors_the_template(tmp_path):
    right = load_outline(_export(tmp_path, "dxf"))
    left = load_outline(_export(tmp_path, "dxf", "--left"))
    a, b = _plate(right), _plate(left)
    assert b.area_m2 == pytest.approx(a.area_m2, rel=1e-12)
    np.testing.assert_allclose(b.com_m, a.com_m * [1, -1, 1], atol=1e-12)
    assert b.inertia_kgm2[0, 1] == pytest.approx(-a.inertia_kgm2[0, 1], rel=1e-9)


def test_svg_is_true_size_with_a_100_mm_scale_bar_and_marks(tmp_path):
    root = ET.parse(_export(tmp_path, "svg")).getroot()
    ns = {"s": "http://www.w3.org/2000/svg"}
    width_mm = float(root.get("width").removesuffix("mm"))
    height_mm = float(root.get("height").removesuffix("mm"))
    assert root.get("width").endswith("mm") and root.get("height").endswith("mm")
    box = [float(v) for v in root.get("viewBox").split()]
    assert box == [0.0, 0.0, width_mm, height_mm]  # one user unit = 1 mm
    bar = root.find(".//s:line[@id='scale-bar']", ns)
    assert float(bar.get("x2")) - float(bar.get("x1")) == pytest.approx(100.0, abs=1e-9)
    assert float(bar.get("y2")) == float(bar.get("y1"))
    edges = root.findall(".//s:g[@id='edges']/s:line", ns)
    labels = [t.text for t in root.findall(".//s:g[@id='edges']/s:text", ns)]
    assert len(edges) == 2 * len(CONFIG["arms"])
    assert labels == ["1 leading", "1 trailing", "2 leading", "2 trailing"]
    com = root.findall(".//s:g[@id='centre-of-mass']/s:line", ns)
    centre = [(float(c.get("x1")) + float(c.get("x2"))) / 2 for c in com]
    x0 = min(x for x, _ in CONFIG["outline_m"][0])  # the sheet starts 10 mm left of the outline
    assert centre[0] == pytest.approx((CONFIG["com_m"][0] - x0) * 1000 + 10.0, abs=1e-3)


def test_dxf_marks_are_on_their_own_layers(tmp_path):
    import ezdxf

    doc = ezdxf.readfile(_export(tmp_path, "dxf", "--set", _COIN))
    assert doc.header["$INSUNITS"] == 4
    msp = doc.modelspace()
    outline = msp.query('LWPOLYLINE[layer=="OUTLINE"]')
    assert len(outline) == 1 and outline[0].closed
    assert len(msp.query('LINE[layer=="LEADING_EDGE"]')) == len(CONFIG["arms"])
    assert len(msp.query('LINE[layer=="TRAILING_EDGE"]')) == len(CONFIG["arms"])
    assert len(msp.query('LINE[layer=="CENTRE_OF_MASS"]')) == 2
    assert len(msp.query('LINE[layer=="MASSES"]')) == 2
    assert "coin" in [t.dxf.text for t in msp.query('TEXT[layer=="MASSES"]')]
    (bar,) = [e for e in msp.query('LINE[layer=="SCALE_BAR"]') if e.dxf.start.y == e.dxf.end.y]
    assert bar.dxf.end.x - bar.dxf.start.x == pytest.approx(100.0)


_COIN = "boomerang.masses=[{mass_kg=0.005, position_m=[0.1, 0.05], label='coin'}]"


def test_pdf_is_true_size(tmp_path):
    """The page is the SVG's sheet in points, and the scale bar 100 mm of it."""
    svg = ET.parse(_export(tmp_path, "svg")).getroot()
    width_mm = float(svg.get("width").removesuffix("mm"))
    height_mm = float(svg.get("height").removesuffix("mm"))
    data = _export(tmp_path, "pdf").read_bytes()
    box = re.search(rb"/MediaBox \[ *([\d.]+) ([\d.]+) ([\d.]+) ([\d.]+) *\]", data)
    pt = 72 / 25.4
    assert float(box[3]) == pytest.approx(width_mm * pt, abs=0.01)
    assert float(box[4]) == pytest.approx(height_mm * pt, abs=0.01)
    content = b"".join(
        zlib.decompress(m[1])
        for m in re.finditer(rb"stream\r?\n(.*?)endstream", data, re.S)
        if m[1][:1] == b"x"  # zlib streams (the fonts' are left alone)
    ).decode("latin-1")
    segments = re.findall(r"([\d.]+) ([\d.]+) m\s+([\d.]+) ([\d.]+) l\s", content)
    horizontal = [float(x1) - float(x0) for x0, y0, x1, y1 in segments if y0 == y1]
    assert any(abs(d - 100 * pt) < 0.01 for d in horizontal), horizontal[:10]


def _stl(path: Path) -> np.ndarray:
    data = path.read_bytes()
    n = int(np.frombuffer(data[80:84], "<u4")[0])
    record = np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
    assert len(data) == 84 + n * record.itemsize
    return np.frombuffer(data[84:], record)["v"].astype(float)


def test_stl_is_closed_oriented_and_of_the_plate_volume(tmp_path):
    config = _with_hole(tmp_path)
    rings = tomllib.loads(config.read_text())["boomerang"]["outline_m"]
    tri = _stl(_export(tmp_path, "stl", config=config))
    _, ids = np.unique(tri.reshape(-1, 3), axis=0, return_inverse=True)
    ids = ids.reshape(-1, 3)
    directed = np.concatenate([ids[:, [0, 1]], ids[:, [1, 2]], ids[:, [2, 0]]])
    edges = {tuple(e) for e in directed.tolist()}
    assert len(edges) == len(directed)  # no directed edge twice: consistently oriented
    assert all((b, a) in edges for a, b in edges)  # each edge in exactly two triangles
    volume = np.sum(np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2]))) / 6
    area_mm2 = Polygon(rings[0], rings[1:]).area * 1e6
    assert volume == pytest.approx(area_mm2 * 5.0, rel=1e-5)  # 5 mm plate, float32 vertices
    assert tri[..., 2].min() == pytest.approx(-2.5) and tri[..., 2].max() == pytest.approx(2.5)


def test_a_bad_format_exits_2_naming_the_allowed_ones(tmp_path):
    out = tmp_path / "t.png"
    result = runner.invoke(app, ["planform", "export", str(EXAMPLE), "--out", str(out)])
    assert result.exit_code == 2
    assert "svg, dxf, pdf, stl" in result.output
    result = runner.invoke(
        app, ["planform", "export", str(EXAMPLE), "--out", str(out), "--format", "png"]
    )
    assert result.exit_code == 2 and "--format = 'png'" in result.output
    assert not out.exists()


def test_a_format_that_contradicts_the_file_name_is_refused(tmp_path):
    """``--out t.svg --format dxf`` wrote DXF into a .svg file (fresh-user trial, 2026-12-24);
    a name without a format's suffix takes --format as given."""
    out = tmp_path / "t.svg"
    result = runner.invoke(
        app, ["planform", "export", str(EXAMPLE), "--out", str(out), "--format", "dxf"]
    )
    assert result.exit_code == 2 and not out.exists()
    assert "the file's name says svg, write it as t.dxf or drop --format" in result.stderr
    plain = tmp_path / "t.cut"
    result = runner.invoke(
        app, ["planform", "export", str(EXAMPLE), "--out", str(plain), "--format", "dxf"]
    )
    assert result.exit_code == 0 and plain.read_bytes().lstrip().startswith(b"0")  # DXF groups


def test_characters_xml_cannot_hold_leave_the_svg_well_formed(tmp_path):
    """Found by a hostile-input trial of the API: a NUL, an ESC or U+FFFE in the description made
    a template that is not XML (a browser draws nothing). Oracle: an XML parser reads the file,
    and the description's other characters, markup escaped, are all there."""
    text = EXAMPLE.read_text(encoding="utf-8")
    bad = tmp_path / "bad.toml"
    line = 'description = "a\\u0000b\\u001bc\\ufffe <&> d"'
    bad.write_text(
        re.sub(r"(?m)^description = .*$", lambda _: line, text, count=1), encoding="utf-8"
    )
    svg = _export(tmp_path, "svg", config=bad).read_text(encoding="utf-8")
    root = ET.fromstring(svg)  # raises on a character XML does not allow
    texts = "".join(root.itertext())
    assert "a\ufffdb\ufffdc\ufffd <&> d" in texts


def test_the_sheet_says_its_size_and_how_many_a4_sheets_it_tiles_onto():
    """The new-user trial: a 382 × 315 mm PDF page said nothing of its size. Oracle: A4 is
    210 × 297 mm; a page tiles onto ⌈w/210⌉·⌈h/297⌉ sheets upright or ⌈w/297⌉·⌈h/210⌉ turned,
    whichever is fewer."""
    from boomsim.models.bet.template import a4_sheets

    assert a4_sheets(200.0, 290.0) == 1 and a4_sheets(290.0, 200.0) == 1  # either way up
    assert a4_sheets(382.0, 320.0) == 4  # 2 × 2 both ways
    assert a4_sheets(420.0, 297.0) == 2  # A3 upright: two A4 side by side
    assert a4_sheets(300.0, 200.0) == 2  # 2 upright (⌈300/210⌉ · 1) or 2 turned (⌈300/297⌉ · 1)


def test_the_example_sheet_names_its_size(tmp_path):
    """The example two-blader's sheet (382 mm wide) says its size and its four A4 sheets."""
    example = Path(__file__).parents[2] / "examples" / "classic-two-blader.toml"
    out = tmp_path / "t.svg"
    result = CliRunner().invoke(app, ["planform", "export", str(example), "--out", str(out)])
    assert result.exit_code == 0, result.output
    text = out.read_text()
    width = float(re.search(r'width="([\d.]+)mm"', text).group(1))
    height = float(re.search(r'height="([\d.]+)mm"', text).group(1))
    assert f"sheet {width:.0f} × {height:.0f} mm: 4 A4 sheets, tiled" in text


@pytest.mark.parametrize("preset", [None, "sport-triblader", "sport-twoblader", "triblader-98g"])
def test_edge_marks_lie_on_the_plate_beside_their_edges(preset):
    """The edge marks ran past the cut line (13 mm past a rounded tip, into the other arm's
    plate: a new user's trial). Oracle: shapely's geometry of the sheet's outline: every mark
    lies inside the cut line, parallel to its arm's model edge at ``MARK_INSET_M`` toward the
    arm's middle, and the marks still run most of each edge."""
    from shapely.geometry import LineString, Point

    import boomsim
    from boomsim.models.bet.report import planform_report
    from boomsim.models.bet.template import MARK_INSET_M, _outline_polygon, cutting_template

    config = (
        boomsim.load_config(EXAMPLE)
        if preset is None
        else boomsim.override(boomsim.default_config(), {"boomerang.preset": preset})
    )
    report = planform_report(config)
    template = cutting_template(report, 0.005)
    plate = _outline_polygon(report)
    inset_mm = MARK_INSET_M * 1000.0
    for arm_index, arm in enumerate(report["arms"]):
        for kind in ("leading", "trailing"):
            marks = [m for m in template.edges if m.label == f"{arm_index + 1} {kind}"]
            assert marks, (arm_index, kind)
            xy = np.asarray(arm[f"{kind}_edge_m"]) * 1000.0
            edge = LineString(xy)
            d = xy[-1] - xy[0]
            n = np.array([-d[1], d[0]])
            middle = 0.5 * (np.asarray(arm["root_m"]) + np.asarray(arm["tip_m"])) * 1000.0
            side = np.sign(n @ (middle - xy[0]))
            for mark in marks:
                line = LineString([mark.start_mm, mark.end_mm])
                assert line.within(Polygon(np.asarray(plate.exterior.coords) * 1000.0))
                for end in (mark.start_mm, mark.end_mm):  # parallel, at the inset, inward
                    # (the strips' edge points are straight to 1.3e-6 mm)
                    assert edge.distance(Point(end)) == pytest.approx(inset_mm, abs=1e-5)
                    assert np.sign(n @ (np.asarray(end) - xy[0])) == side
            covered = sum(np.hypot(*np.subtract(m.end_mm, m.start_mm)) for m in marks)
            assert covered > 0.6 * edge.length, (arm_index, kind, covered, edge.length)
