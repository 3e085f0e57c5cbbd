"""Reading outlines: SVG, DXF, CSV, units, and one clear error (nothing written) for bad files."""

from __future__ import annotations

import re

import pytest
from _outline_shapes import EXAMPLE_SVG, svg
from shapely.geometry import box

from boomsim.models.bet.from_outline import outline_boomerang
from boomsim.models.bet.outline_io import OutlineError, load_outline, parse_outline

RECT = '<path d="M 10 10 L 310 10 L 310 50 L 10 50 Z"/>'


def test_svg_in_millimetres_is_read_in_metres_with_y_up():
    # Oracle: a 300 × 40 mm rectangle drawn in a mm viewBox has area 0.012 m²; SVG's y points
    # down, so its top edge (y = 10 mm) becomes y = −0.010 m. svgelements converts mm with
    # 0.0393701 in/mm (1/25.4 rounded: 5.4e-7 relative in length, 1.1e-6 in area).
    shape = parse_outline(svg(RECT), "svg")
    assert shape.area == pytest.approx(0.300 * 0.040, rel=1.2e-6)
    assert shape.bounds == pytest.approx((0.010, -0.050, 0.310, -0.010), rel=6e-7)


def test_units_and_scale():
    # Without a physical size an SVG user unit is a CSS pixel (1/96 in); --units mm reads it as
    # a millimetre, --scale 2 doubles every length (area × 4).
    plain = f'<svg xmlns="http://www.w3.org/2000/svg">{RECT}</svg>'.encode()
    px = parse_outline(plain, "svg")
    assert px.area == pytest.approx(300 * 40 * (0.0254 / 96) ** 2, rel=1e-9)
    mm2 = parse_outline(plain, "svg", units="mm", scale=2.0)
    assert mm2.area == pytest.approx(4 * 0.012, rel=1e-9)


@pytest.mark.parametrize(
    ("units", "factor"), [("mm", 1.0), ("cm", 10.0), ("px", 0.0254 / 96 / 1e-3)]
)
def test_units_name_the_drawings_own_unit_on_a_sheet_with_a_physical_size(units, factor):
    """A drawing made in millimetres on a sheet sized in millimetres (``width="400mm"``,
    ``viewBox="0 0 400 400"``): ``units`` says what one of its numbers is, so mm reads it at its
    size, cm ten times larger. It had scaled the CSS pixels that svgelements resolves the sheet
    to, 3.78 times too large (a new user's trial). Oracle: the rectangle's 300 × 40 numbers."""
    shape = parse_outline(svg(RECT), "svg", units=units)
    assert shape.area == pytest.approx(0.300 * 0.040 * factor**2, rel=1e-12)
    assert shape.bounds == pytest.approx(
        tuple(factor * v for v in (0.010, -0.050, 0.310, -0.010)), rel=1e-12
    )


def test_units_on_a_sheet_with_an_offset_and_unequal_scales():
    """The root's viewBox offset and a stretched sheet (``preserveAspectRatio="none"``) are
    undone too: the numbers of the paths, in millimetres."""
    doc = (
        '<svg xmlns="http://www.w3.org/2000/svg" width="800mm" height="200mm" '
        f'viewBox="5 5 400 400" preserveAspectRatio="none">{RECT}</svg>'
    ).encode()
    shape = parse_outline(doc, "svg", units="mm")
    assert shape.bounds == pytest.approx((0.010, -0.050, 0.310, -0.010), rel=1e-12)


@pytest.mark.parametrize(
    "transform",
    ["rotate(30 150 150)", "matrix(0.866 0.5 -0.5 0.866 95.1 -54.9)", "skewX(10)"],
)
@pytest.mark.parametrize(
    ("hole", "as_path"),
    [
        ('<circle cx="100" cy="30" r="5"/>', "M 95 30 A 5 5 0 1 0 105 30 A 5 5 0 1 0 95 30 Z"),
        ('<rect x="95" y="25" width="10" height="10"/>', "M 95 25 H 105 V 35 H 95 Z"),
        (
            '<ellipse cx="100" cy="30" rx="6" ry="4"/>',
            "M 94 30 A 6 4 0 1 0 106 30 A 6 4 0 1 0 94 30 Z",
        ),
    ],
)
def test_a_shape_in_a_transformed_group_is_read_where_the_group_puts_it(transform, hole, as_path):
    """A <circle>, <rect> or <ellipse> under a rotation or a matrix kept its transform through
    svgelements' reify and was read untransformed, outside the outline ("2 shapes that are not
    one piece", a new user's trial). Oracle: the same hole written as a <path> of arcs in the
    same group, which svgelements reifies: the hole's centre where the path's is, its area that
    of the path's (the two are flattened from different arcs: 2e-5 of the whole plate)."""
    from shapely.geometry import Polygon

    group = f'<g transform="{transform}">{RECT}{{}}</g>'
    shape = parse_outline(svg(group.format(hole)), "svg")
    reference = parse_outline(svg(group.format(f'<path d="{as_path}"/>')), "svg")
    assert len(shape.interiors) == len(reference.interiors) == 1
    assert shape.area == pytest.approx(reference.area, rel=5e-5)
    centre, expected = (Polygon(p.interiors[0]).centroid for p in (shape, reference))
    assert centre.distance(expected) < 1e-9  # m


def test_svg_hole_is_cut_out():
    hole = '<path d="M 100 20 L 150 20 L 150 40 L 100 40 Z"/>'
    shape = parse_outline(svg(RECT + hole), "svg")
    assert shape.area == pytest.approx(0.012 - 0.050 * 0.020, rel=1.2e-6)
    assert len(shape.interiors) == 1


def test_csv_with_header_and_a_hole(tmp_path):
    text = "x,y\n0,0\n300,0\n300,40\n0,40\n\n100,10\n150,10\n150,30\n100,30\n"
    path = tmp_path / "bar.csv"
    path.write_text(text)
    shape = load_outline(path)  # CSV default: millimetres
    assert shape.area == pytest.approx(0.012 - 0.05 * 0.02, rel=1e-12)


@pytest.mark.parametrize("first", ["0,a", "0,0,7", "O,0"])  # "O,0": a letter O for a zero
def test_a_first_line_with_a_number_is_a_vertex_not_a_header(tmp_path, first):
    """Only a line of names is skipped as a header: "0,a" was dropped silently, and the outline
    read without its first vertex (the web trial of 2026-12-25)."""
    path = tmp_path / "bar.csv"
    path.write_text(f"{first}\n300,0\n300,40\n0,40\n")
    with pytest.raises(OutlineError, match=r"^CSV line 1: expected two numbers x,y"):
        load_outline(path)


def test_dxf_closed_polyline_in_its_insunits(tmp_path):
    import ezdxf

    doc = ezdxf.new()
    doc.header["$INSUNITS"] = 5  # centimetres
    doc.modelspace().add_lwpolyline([(0, 0), (30, 0), (30, 4), (0, 4)], close=True)
    path = tmp_path / "bar.dxf"
    doc.saveas(path)
    assert load_outline(path).area == pytest.approx(0.012, rel=1e-9)


@pytest.mark.parametrize(("zs", "flat"), [((5.0, 5.0, 5.0, 5.0), True), ((0, 0, 7.0, 0), False)])
def test_a_dxf_polyline_in_space_is_refused_and_a_raised_flat_one_read(tmp_path, zs, flat):
    """A 3D POLYLINE's z was dropped without a word (a hostile-input trial): its top view is not
    the outline drawn. A flat one at any height is read. Oracle: the rectangle's 300 × 40 mm."""
    import ezdxf

    doc = ezdxf.new()
    doc.header["$INSUNITS"] = 4  # millimetres
    corners = [(0, 0), (300, 0), (300, 40), (0, 40)]
    doc.modelspace().add_polyline3d([(x, y, z) for (x, y), z in zip(corners, zs, strict=True)],
                                    close=True)  # fmt: skip
    path = tmp_path / "space.dxf"
    doc.saveas(path)
    if flat:
        assert load_outline(path).area == pytest.approx(0.012, rel=1e-9)
    else:
        with pytest.raises(OutlineError, match=r"POLYLINE is not flat \(its z runs from 0 to 7\)"):
            load_outline(path)


def test_dxf_open_polyline_is_refused(tmp_path):
    import ezdxf

    doc = ezdxf.new()
    doc.modelspace().add_lwpolyline([(0, 0), (300, 0), (300, 40), (0, 40)], close=False)
    path = tmp_path / "open.dxf"
    doc.saveas(path)
    with pytest.raises(OutlineError, match="open"):
        load_outline(path)


@pytest.mark.parametrize(
    ("body", "match"),
    [
        ('<path d="M 10 10 L 310 10 L 310 50 L 10 50"/>', "open"),
        ('<path d="M 10 10 L 310 50 L 310 10 L 10 50 Z"/>', "self-intersecting"),
        ('<text x="1" y="1">no shape</text>', "no path"),
        (RECT + '<path d="M 10 100 L 310 100 L 310 140 L 10 140 Z"/>', "not one piece"),
    ],
)
def test_bad_svg_is_one_clear_error(body, match):
    with pytest.raises(OutlineError, match=match):
        parse_outline(svg(body), "svg")


def test_svg_entities_are_refused_before_parsing():
    bomb = (
        b'<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY a "aaaaaaaaaa">'
        b'<!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;">]>'
        b'<svg xmlns="http://www.w3.org/2000/svg"><text>&b;</text></svg>'
    )
    with pytest.raises(OutlineError, match="DOCTYPE/ENTITY"):
        parse_outline(bomb, "svg")


def test_oversized_and_unknown_files_are_refused(tmp_path):
    with pytest.raises(OutlineError, match="at most"):
        parse_outline(b" " * 5_000_001, "svg")
    path = tmp_path / "shape.png"
    path.write_bytes(b"x")
    with pytest.raises(OutlineError, match=r"\.svg, \.dxf or \.csv"):
        load_outline(path)
    with pytest.raises(OutlineError, match="not found"):
        load_outline(tmp_path / "missing.svg")


@pytest.mark.parametrize(("units", "span"), [("m", "433.2 m"), ("in", "11 m")])
def test_implausible_span_is_refused(units, span):
    polygon = load_outline(EXAMPLE_SVG, units=units)
    with pytest.raises(OutlineError, match=f"span = {span}.*0.05–2 m"):
        outline_boomerang(polygon)
    tiny = box(0, 0, 0.04, 0.004)
    with pytest.raises(OutlineError, match=r"span = 0\.0402 m"):
        outline_boomerang(tiny)


@pytest.mark.parametrize(
    ("document", "words"),
    [
        # svgelements took any root: it had failed later, on a missing method, as an internal
        # error (a 500 on the page; a hostile-input trial)
        (b'<html><path d="M10 10 L200 10 L200 50 L10 50 Z"/></html>', "the root element is <html>"),
        (b'<g xmlns="http://www.w3.org/2000/svg"><path d="M10 10 L200 10 Z"/></g>', "is <g>, not"),
        # svgelements' own exceptions had reached the user by their class names
        (
            svg('<path transform="matrix(1 0 0 1 0)" d="M10 10 L200 10 L200 50 Z"/>'),
            "not a transform",
        ),
        (svg('<path d="M0 0 A 10 10 0 7 9 100 100Z"/>'), "an arc's flags 0 or 1"),
    ],
)
def test_an_svg_svgelements_cannot_read_is_named_in_words(document, words):
    with pytest.raises(OutlineError) as caught:
        parse_outline(document, "svg")
    message = str(caught.value)
    assert words in message
    assert not any(name in message for name in ("Error", "SVGElement", "NoneType", "attribute"))


@pytest.mark.parametrize(
    "transform",
    [
        "foo(1,2", "rotate(30,1)", "matrix(1 0 0 1 0)", "scale(nan)", "translate(1)x",
        # numbers Python's float takes and SVG does not (svgelements read 1_00 as 1: a review)
        "translate(1_00 0)", "scale(\uff12)",
    ],
)  # fmt: skip
def test_a_transform_that_is_not_one_is_refused_by_name(transform):
    """svgelements dropped an unknown transform without a word (``foo(1,2``: the outline read
    untransformed, a hostile-input trial) and failed on a wrong count of numbers with Python's
    messages. Oracle: SVG's grammar of transform lists (six functions, their counts of
    numbers)."""
    document = svg(f'<g transform="{transform}">{RECT}</g>')
    with pytest.raises(OutlineError, match=r"<g> transform=.* is not a transform this reader"):
        parse_outline(document, "svg")


@pytest.mark.parametrize(
    ("transform", "factor"),
    [
        ("translate(10) scale(2,2)", 4.0), (" matrix(1,0,0,1,0,0),rotate(5) ", 1.0),
        ("skewY(3)", 1.0), ("scale(1e0)", 1.0),
        # the compact forms minifiers write (no separator before a sign or a point): refused
        # by the first grammar check (a review)
        ("translate(100-20)", 1.0), ("matrix(.5 0 0 .5-10 20)", 0.25), ("scale(.5.5)", 0.25),
    ],
)  # fmt: skip
def test_transform_lists_as_svg_writes_them_are_read(transform, factor):
    shape = parse_outline(svg(f'<g transform="{transform}">{RECT}</g>'), "svg", units="mm")
    assert shape.area == pytest.approx(0.012 * factor, rel=1e-9)


@pytest.mark.parametrize(
    ("markup", "words"),
    [
        ('<g style="transform:foo(1,2">{}</g>', "<g> style transform='foo(1,2'"),
        ("<style>.a{{transform:foo(1}}</style><g class='a'>{}</g>", "<style> style transform="),
    ],
)
def test_a_css_transform_that_is_not_one_is_refused_too(markup, words):
    """svgelements applies CSS transforms as well, and dropped a bad one without a word (a
    review)."""
    with pytest.raises(OutlineError, match=re.escape(words)):
        parse_outline(svg(markup.format(RECT)), "svg")
    css = parse_outline(
        svg(f'<g style="fill:red; transform: scale(2)">{RECT}</g>'), "svg", units="mm"
    )
    assert css.area == pytest.approx(4 * 0.012, rel=1e-9)
