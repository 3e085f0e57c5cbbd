"""Outlines drawn for the tests (shapely polygons in metres, SVG/DXF/CSV bytes)."""

from __future__ import annotations

from pathlib import Path

from shapely import affinity
from shapely.geometry import LineString, box
from shapely.ops import unary_union


def v_shape(elbow_deg: float = 120.0, length: float = 0.25, chord: float = 0.04):
    """Two chord-wide rectangular arms from the origin, along 0° and ``elbow_deg``."""
    arm = box(0.0, -chord / 2, length, chord / 2)
    shape = unary_union([arm, affinity.rotate(arm, elbow_deg, origin=(0, 0))])
    return shape.buffer(0.01).buffer(-0.01)  # fills the notch at the elbow's outer corner


def tri_blader(length: float = 0.25, chord: float = 0.04):
    arm = box(0.0, -chord / 2, length, chord / 2)
    return unary_union([affinity.rotate(arm, a, origin=(0, 0)) for a in (0.0, 120.0, 240.0)])


def rounded_v(elbow_deg: float = 120.0, length: float = 0.25, half_width: float = 0.022):
    import math

    a = math.radians(elbow_deg)
    line = LineString([(length, 0), (0, 0), (length * math.cos(a), length * math.sin(a))])
    return line.buffer(half_width)


def svg(body: str, width_mm: float = 400, height_mm: float = 400) -> bytes:
    return (
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width_mm}mm" height="{height_mm}mm" '
        f'viewBox="0 0 {width_mm} {height_mm}">{body}</svg>'
    ).encode()


#: The shipped example template.
EXAMPLE_SVG = Path(__file__).parents[2] / "examples" / "classic-two-blader.svg"
EXAMPLE_TOML = EXAMPLE_SVG.with_suffix(".toml")
