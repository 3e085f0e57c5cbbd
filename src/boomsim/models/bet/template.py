"""A 1:1 cutting template of a planform: the outline and its marks, in millimetres.

:func:`cutting_template` turns a config's planform (:func:`boomsim.models.bet.report.
planform_report`) into a :class:`Template`: the outline's rings (the outside first, then the
holes), each arm's leading and trailing edge, the centre of mass, the added masses and a 100 mm
scale bar, all in body coordinates seen from the top (the rounded side toward you, ``y`` up), in
millimetres; a left-handed boomerang is drawn as its thrower holds it, the mirror image
``y → −y`` of its right-handed twin (``docs/conventions.md``). :func:`template_svg` writes it as
an SVG at true size (``width="…mm"`` with a matching ``viewBox``: one user unit is 1 mm);
:mod:`boomsim.models.bet.template_files` writes DXF and STL, :mod:`boomsim.plotting.template`
the PDF. Nothing here writes a file.

The outline is the config's own ``outline_m`` where it has one (an imported drawing), else the
union of the arms' plan shapes (each arm's leading edge, tip, trailing edge and root: straight
lines, since chord and sweep vary linearly along an arm).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from html import escape
from typing import Any

import numpy as np

__all__ = ["SCALE_BAR_MM", "Mark", "Template", "cutting_template", "template_svg"]

#: Length of the scale bar [mm]: measure it on the print.
SCALE_BAR_MM = 100.0
#: Paper left around the drawing [mm].
MARGIN_MM = 10.0
_MM = 1000.0  # millimetres per metre


@dataclass(frozen=True)
class Mark:
    """A straight mark: ``kind`` ("leading", "trailing"), its label, its ends ``(x, y)`` [mm]."""

    kind: str
    label: str
    start_mm: tuple[float, float]
    end_mm: tuple[float, float]


@dataclass(frozen=True)
class Template:
    """A cutting template, body coordinates seen from the top, millimetres.

    Attributes
    ----------
    rings_mm : tuple of ndarray (n, 2)
        The outline: the outside ring first (counter-clockwise), then the holes (clockwise),
        open (the first vertex is not repeated) [mm].
    edges : tuple of Mark
        Each arm's leading and trailing edge.
    com_mm : tuple of float
        The centre of mass ``(x, y)`` [mm], with the added masses.
    masses : tuple of (tuple of float, str)
        Each added mass's ``(x, y)`` [mm] and label.
    thickness_mm : float
        Plate thickness [mm] (the STL's extrusion).
    handedness : str
        ``"right"`` or ``"left"`` (as drawn).
    title : str
        One line for the sheet (the config's description).
    """

    rings_mm: tuple[np.ndarray, ...]
    edges: tuple[Mark, ...]
    com_mm: tuple[float, float]
    masses: tuple[tuple[tuple[float, float], str], ...]
    thickness_mm: float
    handedness: str
    title: str

    @property
    def bounds_mm(self) -> tuple[float, float, float, float]:
        """``(x_min, y_min, x_max, y_max)`` of the outline [mm]."""
        lo, hi = self.rings_mm[0].min(axis=0), self.rings_mm[0].max(axis=0)
        return float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])

    @property
    def scale_bar_mm(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """The scale bar's ends [mm], under the outline, :data:`SCALE_BAR_MM` long."""
        x0, y0, _, _ = self.bounds_mm
        return (x0, y0 - 8.0), (x0 + SCALE_BAR_MM, y0 - 8.0)

    @property
    def notes(self) -> tuple[str, ...]:
        """The sheet's text lines (under the scale bar): how to print it, the sheet's size and
        how many A4 sheets it tiles onto (a 382 × 315 mm page had said nothing of its size: the
        new-user trial), then the boomerang."""
        width, height = self.page_mm
        first = f"{SCALE_BAR_MM:g} mm: print at 100 % (no 'fit to page') and measure it"
        sheets = a4_sheets(width, height)
        tiles = "fits one A4 sheet" if sheets == 1 else f"{sheets} A4 sheets, tiled"
        size = f"sheet {width:.0f} × {height:.0f} mm: {tiles}"
        plate = (
            f"{self.handedness}-handed, seen from the top (rounded side up), "
            f"plate {self.thickness_mm:g} mm"
        )
        return (first, size, f"{self.title} · {plate}" if self.title else plate)

    @property
    def page_mm(self) -> tuple[float, float]:
        """Width and height of the sheet [mm]: the outline, the bar and notes, the margins."""
        x0, y0, x1, y1 = self.bounds_mm
        width = max(x1 - x0, SCALE_BAR_MM + 10.0) + 2 * MARGIN_MM
        return width, (y1 - y0) + 29.0 + 2 * MARGIN_MM  # the bar and three lines of notes

    def to_page(self, xy: Any) -> np.ndarray:
        """Body ``(x, y)`` [mm] to the sheet's ``(x, y down)`` [mm] from its top-left corner."""
        x0, _, _, y1 = self.bounds_mm
        p = np.asarray(xy, dtype=float)
        return np.stack([p[..., 0] - x0 + MARGIN_MM, y1 + MARGIN_MM - p[..., 1]], axis=-1)


#: An A4 sheet [mm], portrait.
A4_MM = (210.0, 297.0)


def a4_sheets(width_mm: float, height_mm: float) -> int:
    """How many A4 sheets a page of ``width_mm`` × ``height_mm`` tiles onto, edge to edge, in
    the better of the two orientations (1 when it fits on one)."""
    a, b = A4_MM
    return min(
        math.ceil(width_mm / a) * math.ceil(height_mm / b),
        math.ceil(width_mm / b) * math.ceil(height_mm / a),
    )


def _outline_polygon(report: dict[str, Any]):
    """The outline of a report [m]: its ``outline_m``, else the union of the arms' shapes."""
    from shapely.geometry import Polygon
    from shapely.geometry.polygon import orient
    from shapely.ops import unary_union

    if report.get("outline_m"):
        rings = report["outline_m"]
        return orient(Polygon(rings[0], rings[1:]), sign=1.0)
    arms = [
        Polygon(np.vstack([arm["leading_edge_m"], arm["trailing_edge_m"][::-1]]))
        for arm in report["arms"]
    ]
    shape = unary_union([a if a.is_valid else a.buffer(0) for a in arms])
    if shape.geom_type != "Polygon":
        from boomsim.config import ConfigError  # a config's mistake: the API's 422 on its key

        raise ConfigError(
            f"boomerang.arms: the {len(arms)} arms do not make one piece of plate (move their "
            "root_offset_m so that they meet); a template needs one outline"
        )
    return orient(shape.simplify(1e-7), sign=1.0)  # the strips' collinear vertices dropped


#: How far inside the cut line an edge's mark is drawn [m]: parallel to the model's straight
#: edge, toward the arm's middle. On the edge itself a mark would lie on the cut line (or up to a
#: few per cent of a chord outside it, where the straight edge leaves a rounded tip) and read as
#: part of the outline (a new user's trial: marks 13 mm outside the cut line).
MARK_INSET_M = 0.003


def _on_the_plate(piece, polygon, arm: dict[str, Any]) -> list[tuple[tuple, tuple]]:
    """The ends [mm] of the mark of the straight edge ``piece`` [m]: moved
    :data:`MARK_INSET_M` toward the arm's reference line, its parts inside the plate (by a
    tenth of that) kept where at least half a root chord long."""
    from shapely import affinity
    from shapely.geometry import LineString

    xy = np.asarray(piece, dtype=float)
    direction = xy[-1] - xy[0]
    normal = np.array([-direction[1], direction[0]]) / max(float(np.hypot(*direction)), 1e-12)
    root, tip = np.asarray(arm["root_m"], dtype=float), np.asarray(arm["tip_m"], dtype=float)
    towards = 0.5 * (root + tip) - 0.5 * (xy[0] + xy[-1])
    shift = MARK_INSET_M * (normal if float(normal @ towards) > 0.0 else -normal)
    line = affinity.translate(LineString(xy), *shift)
    inside = line.intersection(polygon.buffer(-0.1 * MARK_INSET_M))
    ends = []
    for part in getattr(inside, "geoms", [inside]):
        if part.geom_type != "LineString" or part.length < 0.5 * arm["root_chord_m"]:
            continue
        mm = np.asarray(part.coords, dtype=float) * _MM
        ends.append(((float(mm[0, 0]), float(mm[0, 1])), (float(mm[-1, 0]), float(mm[-1, 1]))))
    return ends


def _open(coords) -> np.ndarray:
    xy = np.asarray(coords, dtype=float)[:, :2]
    return xy[:-1] if len(xy) > 1 and np.array_equal(xy[0], xy[-1]) else xy


def cutting_template(report: dict[str, Any], thickness_m: float) -> Template:
    """The template of a planform report (:func:`~boomsim.models.bet.report.planform_report`).

    Parameters
    ----------
    report : dict
        The planform report, drawn for the handedness it names.
    thickness_m : float
        Plate thickness [m].

    Returns
    -------
    Template
    """
    polygon = _outline_polygon(report)
    rings = [_open(polygon.exterior.coords)] + [_open(h.coords) for h in polygon.interiors]
    edges = []
    for i, arm in enumerate(report["arms"]):
        for kind in ("leading", "trailing"):
            # on an outline, the parts of the straight edge along it (planform_report): the
            # whole edge ran past a rounded tip and into the other arm's plate
            for piece in arm.get(f"{kind}_edge_drawn_m") or [arm[f"{kind}_edge_m"]]:
                for start, end in _on_the_plate(piece, polygon, arm):
                    edges.append(Mark(kind, f"{i + 1} {kind}", start, end))
    masses = tuple(
        (
            (float(m["position_m"][0] * _MM), float(m["position_m"][1] * _MM)),
            m.get("label") or f"{m['mass_kg'] * 1000:g} g",
        )
        for m in report.get("masses", ())
    )
    com = report["com_m"]
    return Template(
        rings_mm=tuple(ring * _MM for ring in rings),
        edges=tuple(edges),
        com_mm=(float(com[0] * _MM), float(com[1] * _MM)),
        masses=masses,
        thickness_mm=float(thickness_m * _MM),
        handedness=str(report.get("handedness", "right")),
        title=str(report.get("description") or ""),
    )


def _num(v: float) -> str:
    return f"{v:.4f}".rstrip("0").rstrip(".")


def _line(a: np.ndarray, b: np.ndarray, **attrs: str) -> str:
    extra = "".join(f' {k.replace("_", "-")}="{v}"' for k, v in attrs.items())
    return f'<line x1="{_num(a[0])}" y1="{_num(a[1])}" x2="{_num(b[0])}" y2="{_num(b[1])}"{extra}/>'


#: Characters XML 1.0 does not allow in a document, not even escaped (a NUL, an ESC, U+FFFE):
#: one in a description or a label made a template no browser would draw.
_NOT_XML = re.compile("[^\t\n\r\u0020-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff]")


def _xml_text(text: str) -> str:
    """``text`` escaped for SVG, with the characters XML cannot hold shown as U+FFFD."""
    return escape(_NOT_XML.sub("\ufffd", text))


def _text(p: np.ndarray, text: str, size: float = 3.0, fill: str = "black") -> str:
    return (
        f'<text x="{_num(p[0])}" y="{_num(p[1])}" font-family="sans-serif" '
        f'font-size="{size:g}" fill="{fill}">{_xml_text(text)}</text>'
    )


def _cross(t: Template, xy: tuple[float, float], size: float, colour: str) -> list[str]:
    c = np.asarray(xy, dtype=float)
    dx, dy = np.array([size, 0.0]), np.array([0.0, size])
    return [
        _line(t.to_page(c - dx), t.to_page(c + dx), stroke=colour, stroke_width="0.3"),
        _line(t.to_page(c - dy), t.to_page(c + dy), stroke=colour, stroke_width="0.3"),
    ]


_EDGE_STYLE = {"leading": ("#d62728", "2 1"), "trailing": ("#1f77b4", "0.6 1")}


def template_svg(t: Template) -> str:
    """The template as an SVG document at true size (one user unit = 1 mm).

    The outline is one closed ``<path>`` per ring (the outside, then the holes); every mark is a
    two-point ``<line>`` or text, so that ``boomsim planform from-outline`` reads the file back
    as the outline alone.
    """
    width, height = t.page_mm
    out = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{_num(width)}mm" '
        f'height="{_num(height)}mm" viewBox="0 0 {_num(width)} {_num(height)}">',
        f"<title>{_xml_text(t.title or 'boomsim cutting template')}</title>",
        '<g id="cut" fill="none" stroke="black" stroke-width="0.25">',
    ]
    for i, ring in enumerate(t.rings_mm):
        page = t.to_page(ring)
        d = "M " + " L ".join(f"{_num(x)} {_num(y)}" for x, y in page) + " Z"
        out.append(f'<path id="{"outline" if i == 0 else f"hole-{i}"}" d="{d}"/>')
    out.append("</g>")
    out.append('<g id="edges" fill="none">')
    for mark in t.edges:
        colour, dash = _EDGE_STYLE[mark.kind]
        a, b = t.to_page(mark.start_mm), t.to_page(mark.end_mm)
        out.append(_line(a, b, stroke=colour, stroke_width="0.3", stroke_dasharray=dash))
        out.append(_text(0.5 * (a + b), mark.label, 2.5, colour))
    out.append("</g>")
    out.append('<g id="centre-of-mass">')
    out += _cross(t, t.com_mm, 4.0, "black")
    out.append(_text(t.to_page(np.add(t.com_mm, (1.5, 1.5))), "centre of mass", 2.5))
    out.append("</g>")
    out.append('<g id="masses">')
    for xy, label in t.masses:
        out += _cross(t, xy, 2.5, "#9467bd")
        out.append(_text(t.to_page(np.add(xy, (1.5, 1.5))), label, 2.5, "#9467bd"))
    out.append("</g>")
    a, b = (t.to_page(p) for p in t.scale_bar_mm)
    out.append('<g id="scale">')
    out.append(_line(a, b, id="scale-bar", stroke="black", stroke_width="0.5"))
    tick = np.array([0.0, 2.0])
    for end in (a, b):
        out.append(_line(end - tick, end + tick, stroke="black", stroke_width="0.3"))
    for k, note in enumerate(t.notes):
        out.append(_text(a + np.array([0.0, 6.0 + 5.0 * k]), note, 3.0))
    out.append("</g>")
    out.append("</svg>")
    return "\n".join(out) + "\n"
