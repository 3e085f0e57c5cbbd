"""A cutting template as DXF (for a laser or CNC cutter) and as an STL solid (for a printer).

* :func:`template_dxf`: the outline as closed ``LWPOLYLINE``\\ s in millimetres (``$INSUNITS``
  4), body coordinates seen from the top: the outside on layer ``OUTLINE``, each hole its own
  polyline on layer ``HOLES``; the marks as ``LINE``\\ s and ``TEXT`` on their own layers
  (``LEADING_EDGE``, ``TRAILING_EDGE``, ``CENTRE_OF_MASS``, ``MASSES``, ``SCALE_BAR``,
  ``NOTES``), so that a cutter can switch them off and ``boomsim planform from-outline`` reads
  the outline alone.
* :func:`template_stl`: the outline extruded by the plate's thickness, mid-plane at ``z = 0``
  (the body frame's), in millimetres: a closed triangle mesh, every edge shared by exactly two
  triangles, consistently oriented (normals outward). The plan is triangulated exactly by
  shapely's constrained Delaunay triangulation (no vertex added), the walls are two triangles
  per outline edge. Binary STL.

Nothing here writes a file: each returns the file's contents.
"""

from __future__ import annotations

import io
import struct

import numpy as np

from boomsim.models.bet.template import Template

__all__ = ["stl_triangles", "template_dxf", "template_stl"]

_LAYERS = {
    "OUTLINE": 7,  # ACI colours: white/black, red, blue, ...
    "HOLES": 7,
    "LEADING_EDGE": 1,
    "TRAILING_EDGE": 5,
    "CENTRE_OF_MASS": 3,
    "MASSES": 6,
    "SCALE_BAR": 7,
    "NOTES": 8,
}


def _plain(text: str) -> str:
    """Text a DXF ``TEXT`` can hold: printable, one line."""
    return "".join(c if c.isprintable() else " " for c in text)


def template_dxf(t: Template) -> str:
    """The template as DXF text (R2010, millimetres)."""
    import ezdxf

    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = 4  # millimetres
    for name, colour in _LAYERS.items():
        doc.layers.add(name, color=colour)
    msp = doc.modelspace()
    for i, ring in enumerate(t.rings_mm):
        layer = "OUTLINE" if i == 0 else "HOLES"
        msp.add_lwpolyline([tuple(p) for p in ring], close=True, dxfattribs={"layer": layer})

    def text(content: str, xy, layer: str, height: float = 2.5) -> None:
        msp.add_text(_plain(content), height=height, dxfattribs={"layer": layer}).set_placement(
            tuple(map(float, xy))
        )

    for mark in t.edges:
        layer = "LEADING_EDGE" if mark.kind == "leading" else "TRAILING_EDGE"
        msp.add_line(mark.start_mm, mark.end_mm, dxfattribs={"layer": layer})
        text(mark.label, 0.5 * (np.add(mark.start_mm, mark.end_mm)), layer)
    for xy, label, layer, size in [
        (t.com_mm, "centre of mass", "CENTRE_OF_MASS", 4.0),
        *((xy, label, "MASSES", 2.5) for xy, label in t.masses),
    ]:
        x, y = xy
        msp.add_line((x - size, y), (x + size, y), dxfattribs={"layer": layer})
        msp.add_line((x, y - size), (x, y + size), dxfattribs={"layer": layer})
        text(label, (x + 1.5, y + 1.5), layer)
    a, b = t.scale_bar_mm
    msp.add_line(a, b, dxfattribs={"layer": "SCALE_BAR"})
    for x, y in (a, b):
        msp.add_line((x, y - 2.0), (x, y + 2.0), dxfattribs={"layer": "SCALE_BAR"})
    for k, note in enumerate(t.notes):
        text(note, (a[0], a[1] - 6.0 - 5.0 * k), "NOTES", 3.0)
    stream = io.StringIO()
    doc.write(stream)
    return stream.getvalue()


def stl_triangles(t: Template) -> np.ndarray:
    """The extruded outline as triangles, ``(n, 3, 3)`` [mm], counter-clockwise seen from
    outside (the right-hand rule gives the outward normal)."""
    import shapely
    from shapely.geometry import Polygon

    polygon = Polygon(t.rings_mm[0], list(t.rings_mm[1:]))
    half = 0.5 * t.thickness_mm
    plan = np.array(
        [
            np.asarray(tri.exterior.coords)[:3]
            for tri in shapely.constrained_delaunay_triangles(polygon).geoms
        ]
    )
    # counter-clockwise seen from +z: the top faces up as it is, the bottom reversed
    x, y = plan[..., 0], plan[..., 1]
    signed = (x[:, 1] - x[:, 0]) * (y[:, 2] - y[:, 0]) - (x[:, 2] - x[:, 0]) * (y[:, 1] - y[:, 0])
    plan[signed < 0] = plan[signed < 0][:, ::-1]
    top = np.concatenate([plan, np.full((*plan.shape[:2], 1), half)], axis=-1)
    bottom = np.concatenate([plan[:, ::-1], np.full((*plan.shape[:2], 1), -half)], axis=-1)
    walls = []
    for ring in t.rings_mm:  # the outside counter-clockwise, the holes clockwise: outward
        a, b = ring, np.roll(ring, -1, axis=0)
        a0, b0 = np.c_[a, np.full(len(a), -half)], np.c_[b, np.full(len(b), -half)]
        a1, b1 = np.c_[a, np.full(len(a), half)], np.c_[b, np.full(len(b), half)]
        walls.append(np.stack([a0, b0, b1], axis=1))
        walls.append(np.stack([a0, b1, a1], axis=1))
    return np.concatenate([top, bottom, *walls])


def template_stl(t: Template) -> bytes:
    """The extruded outline as a binary STL [mm] (:func:`stl_triangles`)."""
    tri = stl_triangles(t)
    normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    record = np.zeros(len(tri), dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
    record["n"], record["v"] = normal, tri
    header = b"boomsim cutting template, extruded outline, mm".ljust(80, b" ")
    return header + struct.pack("<I", len(tri)) + record.tobytes()
