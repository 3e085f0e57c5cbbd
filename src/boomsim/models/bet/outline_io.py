"""Reading a drawn boomerang outline: ``.svg`` paths, ``.dxf`` polylines, ``.csv`` x,y vertices.

Files are untrusted (they may come from the browser): the bytes are bounded in size, an SVG with
a DOCTYPE or an ENTITY declaration is refused before it reaches the XML parser (no entity
expansion, no external references), and every failure is an :class:`OutlineError` that names the
problem. Nothing is written anywhere. Nothing is let grow past a bound, each checked before the
work it bounds:

* an SVG's elements, nesting and path numbers, every ``<use>`` copy counted, before svgelements
  expands the references (:mod:`boomsim.models.bet._svg_scan`);
* the extent of a DXF curve, whose flattening costs more the larger it is: no control point
  farther than :data:`MAX_EXTENT_M` from the origin, in metres after ``units`` and ``scale``,
  checked before it is flattened (SVG curves are cut into a fixed number of pieces, whatever
  their size; an implausible size of any outline is refused by its span afterwards);
* every vertex within :data:`MAX_COORDINATE_M` of the origin, in metres, before the rings
  reach GEOS;
* the vertices, counted while curves are flattened: at most :data:`MAX_VERTICES` in all, in at
  most :data:`MAX_RINGS` closed rings (a config's ``boomerang.outline_m`` holds no more);
* the rings are simple, the holes strictly inside the outside and apart, the area positive.

Units: the outline's numbers are turned into metres by ``units`` (one drawing unit) and then
multiplied by ``scale`` (a template printed at 50 % is read with ``scale=2``). Defaults: SVG in
the file's own physical size (svgelements resolves ``width``/``height``/``viewBox`` to CSS pixels
of 1/96 inch; with ``units`` given, one drawing unit is one unit of the root's coordinate
system, the numbers of the paths); DXF from its ``$INSUNITS`` header (millimetres when unset);
CSV in millimetres.
The drawing is the boomerang **seen from its top** (the rounded side toward the viewer); SVG's
``y`` axis points down and is flipped so that ``y`` points up.
"""

from __future__ import annotations

import io
import math
import re
from pathlib import Path

import numpy as np

from boomsim._io import read_bounded_bytes
from boomsim.models.bet._svg_scan import check_svg_expansion

__all__ = [
    "MAX_EXTENT_M",
    "MAX_OUTLINE_BYTES",
    "MAX_RINGS",
    "MAX_VERTICES",
    "UNITS_M",
    "OutlineError",
    "load_outline",
    "parse_outline",
]

#: Largest outline file read [bytes].
MAX_OUTLINE_BYTES = 5_000_000
#: Largest number of vertices in all rings together, after curves are flattened (a config's
#: ``boomerang.outline_m`` ring holds at most as many; a drawn outline has a few hundred).
MAX_VERTICES = 20_000
#: Most closed rings (the outside and its holes), as ``boomerang.outline_m`` takes.
MAX_RINGS = 64
#: Farthest a DXF curve's control point may lie from the drawing's origin [m], after units and
#: scale: a boomerang spans less than 2 m, so this leaves room for a drawing placed anywhere on
#: a sheet.
MAX_EXTENT_M = 10.0
#: Farthest any outline's vertex may lie from the drawing's origin [m], after units and scale,
#: checked before the rings reach GEOS: past about 1e154 its validity test squares them into
#: an overflow, and a ring of 1e300 m is no drawing. Far beyond any sheet, so that an outline of
#: an implausible size (41 m, 1.6 km) still reaches the span check, which says what a boomerang
#: spans.
MAX_COORDINATE_M = 1e6
#: Length of one drawing unit [m].
UNITS_M: dict[str, float] = {
    "m": 1.0,
    "cm": 0.01,
    "mm": 0.001,
    "in": 0.0254,
    "px": 0.0254 / 96.0,
}
_DXF_INSUNITS = {1: "in", 4: "mm", 5: "cm", 6: "m"}
_KINDS = ("svg", "dxf", "csv")


#: How the import's options are named, by where they are set: the command line's flags and the
#: web API's query parameters (``{units}`` in a message stands for the option).
OPTION_NAMES = {
    "cli": {
        "units": "--units",
        "scale": "--scale",
        "thickness_m": "--thickness-m",
        "mass_kg": "--mass-kg",
        "density_kgpm3": "--density",
        "pitch_deg": "--pitch-deg",
        "handedness": "--handedness",
    },
    "api": {
        "units": "units",
        "scale": "scale",
        "thickness_m": "thickness_m",
        "mass_kg": "mass_kg",
        "density_kgpm3": "density_kgpm3",
        "pitch_deg": "pitch_deg",
        "handedness": "handedness",
    },
}


class OutlineError(ValueError):
    """An outline that cannot be read or is not a boomerang; the message names the problem.

    ``param`` is the import option the error is about (a key of ``OPTION_NAMES["api"]``), or
    None when it is about the file. The message names options as ``{units}``, ``{scale}``, …;
    :meth:`render` writes them as the command line's flags or the API's query parameters, and
    ``str()`` as the API's.
    """

    def __init__(self, message: str, param: str | None = None) -> None:
        super().__init__(message)
        self.template = message
        self.param = param

    def render(self, where: str = "api") -> str:
        """The message with each ``{option}`` as ``where`` ("cli" or "api") names it."""
        text = self.template
        for key, name in OPTION_NAMES[where].items():
            text = text.replace("{" + key + "}", name)
        return text

    def __str__(self) -> str:
        return self.render("api")


class _Vertices:
    """The count of vertices flattened so far, refused past :data:`MAX_VERTICES`."""

    def __init__(self) -> None:
        self.n = 0

    def add(self, k: int) -> None:
        self.n += k
        if self.n > MAX_VERTICES:
            raise OutlineError(
                f"the outline has more than {MAX_VERTICES:,} vertices once its curves are "
                "flattened (at most that many); simplify it"
            )


def _check_extent(xy: np.ndarray, metres: float, what: str, limit: float = MAX_EXTENT_M) -> None:
    """Refuse points farther than ``limit`` from the origin (``metres`` per unit): a DXF curve's
    control points against :data:`MAX_EXTENT_M`, every ring's vertices against
    :data:`MAX_COORDINATE_M`."""
    if len(xy) == 0:
        return
    with np.errstate(over="ignore"):  # 1e308 drawing units × a scale: inf, refused below
        far = float(np.max(np.abs(xy))) * metres
    if not far <= limit:
        raise OutlineError(
            f"{what}: a point lies {far:.3g} m from the drawing's origin (at most "
            f"{limit:g} m; a boomerang spans under 2 m); check {{units}} and {{scale}}"
        )


def _check_units(units: str | None, scale: float) -> None:
    if units is not None and units not in UNITS_M:
        raise OutlineError(
            f"{{units}} = {units!r}: unknown unit (allowed: {', '.join(UNITS_M)})", "units"
        )
    if not (isinstance(scale, int | float) and math.isfinite(scale) and 0 < scale <= 1e6):
        raise OutlineError(f"{{scale}} = {scale!r}: must be a number in (0, 1e6]", "scale")


#: A length attribute of the root ``<svg>``: a number and an optional unit svgelements resolves.
_SVG_LENGTH = re.compile(
    r"^\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)\s*(px|mm|cm|in|pt|pc|)\s*$"
)


def _check_svg_size(data: bytes) -> None:
    """Refuse a root ``width``, ``height`` or ``viewBox`` that svgelements would drop without a
    word (``width="1e308mm"``, ``viewBox="0 0 abc"``), reading the drawing in pixels at another
    size (found by a hostile-input trial: 71 mm instead of 269 mm), or take as no shape at all
    (``width="0"``). Each is named with its value."""
    import xml.etree.ElementTree as ET

    try:
        _, root = next(ET.iterparse(io.BytesIO(data), events=("start",)))
    except (ET.ParseError, StopIteration):
        return  # svgelements names the parse error
    for name in ("width", "height"):
        text = root.get(name)
        if text is None or text.strip().endswith("%"):
            continue  # a share of the viewport: the viewBox sizes the drawing
        match = _SVG_LENGTH.match(text)
        value = float(match.group(1)) if match else math.nan
        if not (match and math.isfinite(value) and 0.0 < value <= 1e6):
            raise OutlineError(
                f"SVG: <svg {name}={text[:40]!r}> is not a length this reader takes (a "
                "positive number up to 1e6 with px, mm, cm, in, pt or pc, or none); fix it, or "
                "remove it and give {units}"
            )
    box = root.get("viewBox")
    if box is not None:
        parts = box.replace(",", " ").split()
        try:
            numbers = [float(v) for v in parts]
        except ValueError:
            numbers = []
        if len(numbers) != 4 or not all(map(math.isfinite, numbers)) or min(numbers[2:]) <= 0:
            raise OutlineError(
                f"SVG: <svg viewBox={box[:60]!r}> is not four numbers with a positive width "
                "and height; fix it or remove it"
            )


def _svg_rings(
    data: bytes, metres, user_units: bool = False
) -> tuple[list[np.ndarray], list[str], str]:
    """Closed rings [px, y down] and the open subpaths' descriptions of an SVG.

    With ``user_units`` the rings are in the drawing's own units (the numbers of its paths, in the
    root's coordinate system, before its ``width``/``height``/``viewBox`` size it), which
    ``{units}`` names: a file drawn in millimetres on a sheet sized in millimetres
    (``width="382.1mm" viewBox="0 0 382.1 290.5"``) read with ``units="mm"`` is read at its size,
    not 3.78 times larger (a new user's trial).
    """
    import svgelements as se

    if b"\x00" in data[:4096]:
        raise OutlineError("SVG: the file must be UTF-8 text (UTF-16 is not accepted)")
    head = data.lower()
    if b"<!doctype" in head or b"<!entity" in head:
        raise OutlineError("SVG: DOCTYPE/ENTITY declarations are not accepted (remove them)")
    check_svg_expansion(data, OutlineError)  # before svgelements expands any <use>
    _check_svg_size(data)
    vertices = _Vertices()
    try:
        doc = se.SVG.parse(io.BytesIO(data), reify=False)  # each transform applied below
    except Exception as exc:  # svgelements raises ElementTree's ParseError and others
        raise OutlineError(f"SVG: cannot be parsed{_why(exc)}{_SVG_HINT}") from None
    if not isinstance(doc, se.SVG):  # svgelements takes any root: <html>, a bare <g>
        tag = getattr(doc, "values", {}).get("tag") or type(doc).__name__.lower()
        raise OutlineError(f"SVG: the root element is <{str(tag)[:40]}>, not <svg>")
    rings: list[np.ndarray] = []
    open_paths: list[str] = []
    n_shapes = 0
    for element in doc.elements():
        if not isinstance(element, se.Shape) or isinstance(element, se.SVG):
            continue
        n_shapes += 1
        name = getattr(element, "id", None) or type(element).__name__.lower()
        try:
            pieces = [_svg_subpath(se, se.Path(sub), vertices)
                      for sub in _transformed(se, element).as_subpaths()]  # fmt: skip
        except OutlineError:
            raise
        except Exception as exc:  # svgelements' arithmetic on odd numbers (a huge arc)
            raise OutlineError(
                f"SVG: <{str(name)[:40]}> cannot be read ({_why(exc)}){_SVG_HINT}"
            ) from None
        for ring, closed in pieces:
            if len(ring) < 3:
                continue
            if closed:
                rings.append(ring)
            else:
                open_paths.append(str(name))
    if n_shapes == 0:
        raise OutlineError("SVG: no path or shape in the file")
    if user_units and doc.viewbox_transform:  # px -> the root's user units
        m = se.Matrix(doc.viewbox_transform)
        inverse = np.linalg.inv(np.array([[m.a, m.c, m.e], [m.b, m.d, m.f], [0.0, 0.0, 1.0]]))
        rings = [ring @ inverse[:2, :2].T + inverse[:2, 2] for ring in rings]
    return rings, open_paths, "px"


_SVG_HINT = (
    ": check its transforms (six numbers to a matrix, finite angles) and its path data (an arc's "
    "flags 0 or 1, radii of a drawing's size)"
)


def _why(exc: BaseException) -> str:
    """A library's exception in words: an XML syntax error's message (where the file is broken),
    else none: svgelements' arithmetic fails on odd numbers with Python's own messages ("tuple
    index out of range", "must be real number, not NoneType"), which say nothing of the file."""
    import xml.etree.ElementTree as ET

    text = str(exc).splitlines()[0].strip() if str(exc).strip() else ""
    if isinstance(exc, ET.ParseError) and text:
        return f" ({text[:160]})"
    return ""


def _transformed(se, element):
    """The element as a path in px with its transform applied.

    svgelements' own reify left a ``<circle>``, ``<rect>`` or ``<ellipse>`` under a rotation or a
    matrix with its transform, which the subpaths then dropped (a new user's trial: the hole read
    outside the outline), and it maps elliptical arcs through a skew or an unequal scale wrongly
    (a circle's area 1.5 % off under ``skewX(10)``, or a self-intersecting ring). So the arcs are
    first made cubic Béziers (which an affine map keeps exactly) wherever the transform is not a
    rotation, reflection and uniform scale, and the transform is then applied to the path.
    """
    path = se.Path(element)
    m = path.transform
    tol = 1e-12 * (abs(m.a) + abs(m.b))  # of the transform's scale

    def near(a: float, b: float) -> bool:
        return math.isclose(a, b, abs_tol=tol)

    similar = near(m.a, m.d) and near(m.b, -m.c)  # a rotation and a uniform scale
    mirrored = near(m.a, -m.d) and near(m.b, m.c)  # the same with a reflection
    if not (similar or mirrored) and any(isinstance(seg, se.Arc) for seg in path):
        path.approximate_arcs_with_cubics()
    return abs(path)


def _svg_subpath(se, path, vertices: _Vertices) -> tuple[np.ndarray, bool]:
    points: list[tuple[float, float]] = []
    closed = False
    for seg in path:
        if isinstance(seg, se.Move):
            if seg.end is not None:
                points.append((seg.end.x, seg.end.y))
            continue
        if isinstance(seg, se.Close):
            closed = True
            continue
        if isinstance(seg, se.Line):
            vertices.add(1)
            points.append((seg.end.x, seg.end.y))
            continue
        ts = np.linspace(0.0, 1.0, 25)[1:]
        vertices.add(len(ts))
        # a curve through coordinates near the float limit evaluates to inf/NaN (svgelements'
        # numpy warns): the non-finite ring is refused with a message below, not a warning
        with np.errstate(over="ignore", invalid="ignore"):
            for t in ts:
                p = seg.point(float(t))
                points.append((p.x, p.y))
    xy = np.array(points, dtype=float).reshape(-1, 2)
    if len(xy) > 1 and np.all(np.isfinite(xy)):  # a non-finite ring is refused by _rings_of
        gap = np.hypot(*(xy[0] - xy[-1]))
        size = float(np.ptp(xy, axis=0).max()) if len(xy) else 0.0
        if gap <= 1e-9 * max(size, 1.0):
            closed = True
            xy = xy[:-1]
    return xy, closed


def _dxf_units(doc) -> str:
    try:
        code = int(doc.header.get("$INSUNITS", 0) or 0)
    except (TypeError, ValueError):
        code = 0
    return _DXF_INSUNITS.get(code, "mm")


def _dxf_flat(p, vertices: _Vertices) -> np.ndarray:
    """The path flattened to within 0.01 drawing units, its vertices counted as they come."""
    points = []
    for v in p.flattening(distance=0.01):
        vertices.add(1)
        points.append((v.x, v.y))
    return np.array(points, dtype=float).reshape(-1, 2)


def _dxf_rings(data: bytes, metres) -> tuple[list[np.ndarray], list[str], str]:
    from ezdxf import path as ezpath
    from ezdxf import recover

    try:
        doc, _auditor = recover.read(io.BytesIO(data))
    except Exception as exc:  # ezdxf raises DXFStructureError and others
        raise OutlineError(f"DXF: cannot be read ({type(exc).__name__}: {exc})") from None
    units = _dxf_units(doc)
    factor = metres(units)
    vertices = _Vertices()
    rings: list[np.ndarray] = []
    open_paths: list[str] = []
    n_shapes = 0
    kinds = ("LWPOLYLINE", "POLYLINE", "SPLINE", "CIRCLE", "ELLIPSE")
    for entity in doc.modelspace():  # INSERTs (block references) are not followed
        kind = entity.dxftype()
        if kind not in kinds:
            continue
        n_shapes += 1
        if n_shapes > MAX_VERTICES:
            raise OutlineError(f"DXF: more than {MAX_VERTICES:,} curves in the model space")
        try:
            p = ezpath.make_path(entity)  # Bézier curves: a curve lies inside its control points
            spatial = np.array([(v.x, v.y, v.z) for v in p.control_vertices()], dtype=float)
        except Exception as exc:
            raise OutlineError(f"DXF: {kind} cannot be read ({exc})") from None
        spatial = spatial.reshape(-1, 3)
        if not np.all(np.isfinite(spatial)):
            raise OutlineError(f"DXF: {kind} has a coordinate that is not a finite number")
        control = spatial[:, :2]
        if len(spatial) and np.ptp(spatial[:, 2]) > 1e-9 * max(float(np.ptp(control)), 1.0):
            # its z was dropped without a word (a hostile-input trial): the top view of a
            # curve in space is not the outline drawn
            raise OutlineError(
                f"DXF: {kind} is not flat (its z runs from {spatial[:, 2].min():.4g} to "
                f"{spatial[:, 2].max():.4g}); draw the outline in one plane, seen from the top"
            )
        closed = bool(p.is_closed) or kind == "CIRCLE" or bool(getattr(entity, "closed", False))
        closed = closed or (len(control) > 1 and np.allclose(control[0], control[-1]))
        if not closed:  # refused as open (when it is more than a line): never flattened
            if len(control) >= 3:
                open_paths.append(kind)
            continue
        _check_extent(control, factor, f"DXF {kind}")  # before flattening: the cost grows with it
        try:
            xy = _dxf_flat(p, vertices)
        except OutlineError:
            raise
        except Exception as exc:
            raise OutlineError(f"DXF: {kind} cannot be flattened ({exc})") from None
        if len(xy) > 1 and np.allclose(xy[0], xy[-1]):
            xy = xy[:-1]
        if len(xy) >= 3:
            rings.append(xy)
    if n_shapes == 0:
        raise OutlineError(f"DXF: no polyline in the model space (looked for {', '.join(kinds)})")
    return rings, open_paths, units


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _csv_rings(data: bytes, metres) -> tuple[list[np.ndarray], list[str], str]:
    """x,y per line; a blank line starts the next ring (holes); a first line of names (no
    number in it) is a header and skipped."""
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError:
        raise OutlineError("CSV: not UTF-8 text") from None
    rings: list[np.ndarray] = []
    current: list[tuple[float, float]] = []
    vertices = _Vertices()
    for number, line in enumerate(text.splitlines(), start=1):
        fields = [f.strip() for f in re.split(r"[,;\t ]+", line.strip()) if f.strip()]
        if not fields:
            if current:
                rings.append(np.array(current))
                current = []
            continue
        try:
            x, y = (float(f) for f in fields[:2])
            if len(fields) != 2:
                raise ValueError
        except ValueError:
            if number == 1 and not any(_is_number(f) for f in fields):
                continue  # a header: names only ("x,y"); "0,a" is a vertex with a typo
            raise OutlineError(
                f"CSV line {number}: expected two numbers x,y, got {line!r}"
            ) from None
        if not (math.isfinite(x) and math.isfinite(y)):
            raise OutlineError(f"CSV line {number}: x, y must be finite, got {line!r}")
        vertices.add(1)
        current.append((x, y))
    if current:
        rings.append(np.array(current))
    if not rings:
        raise OutlineError("CSV: no x,y vertices in the file")
    for i, ring in enumerate(rings):
        if len(ring) < 3:
            raise OutlineError(f"CSV ring {i + 1}: {len(ring)} vertices, at least 3 needed")
    return rings, [], "mm"


def _polygon_of(rings: list[np.ndarray], open_paths: list[str]):
    """One shapely polygon: the largest ring, every other ring a hole inside it."""
    import shapely
    from shapely.geometry import Polygon
    from shapely.validation import explain_validity

    if open_paths:
        raise OutlineError(
            f"the outline is open ({len(open_paths)} open path(s): {', '.join(open_paths[:3])}); "
            "close it (SVG: end the path with Z)"
        )
    if not rings:
        raise OutlineError("no closed outline in the file")
    if sum(len(r) for r in rings) > MAX_VERTICES:
        raise OutlineError(f"the outline has more than {MAX_VERTICES:,} vertices")
    if len(rings) > MAX_RINGS:
        raise OutlineError(
            f"the file holds {len(rings):,} closed shapes (at most {MAX_RINGS}: one outline and "
            "its holes)"
        )
    polys = []
    for i, ring in enumerate(rings):
        if not np.all(np.isfinite(ring)):
            raise OutlineError(
                f"outline ring {i + 1} has a coordinate that is not a finite number (a size "
                "past 1e308 overflows)"
            )
        poly = Polygon(ring)
        if not poly.is_valid:
            why = explain_validity(poly)
            raise OutlineError(f"outline ring {i + 1} is self-intersecting or degenerate ({why})")
        polys.append(poly)
    order = sorted(range(len(polys)), key=lambda i: -polys[i].area)
    outer = polys[order[0]]
    holes = []
    for i in order[1:]:
        if not outer.contains(polys[i]):
            raise OutlineError(
                f"the file holds {len(polys)} shapes that are not one piece (shape {i + 1} lies "
                "outside the largest one); keep one outline, its holes inside it"
            )
        if not outer.contains_properly(polys[i]):
            raise OutlineError(
                f"shape {i + 1} of the file is a hole that touches the outline's edge or is the "
                "outline itself; a hole must lie strictly inside the outline"
            )
        holes.append(polys[i])
    for a in range(len(holes)):
        for b in range(a + 1, len(holes)):
            if holes[a].intersects(holes[b]):
                raise OutlineError("two holes of the outline overlap or are nested")
    shape = Polygon(outer.exterior.coords, [h.exterior.coords for h in holes])
    if not shape.is_valid:
        raise OutlineError(f"the outline is not a valid shape ({explain_validity(shape)})")
    return shapely.normalize(shape)


def parse_outline(data: bytes, kind: str, *, units: str | None = None, scale: float = 1.0):
    """The outline in ``data`` as a shapely Polygon in metres, seen from the top, y up.

    Parameters
    ----------
    data : bytes
        The file's contents (at most :data:`MAX_OUTLINE_BYTES`).
    kind : {"svg", "dxf", "csv"}
    units : str, optional
        Length of one drawing unit, a key of :data:`UNITS_M`; default per kind (module doc).
    scale : float
        Factor applied after the units.

    Returns
    -------
    shapely.geometry.Polygon
        Holes allowed. Raises :class:`OutlineError` for anything else.
    """
    from shapely import affinity

    _check_units(units, scale)
    if len(data) > MAX_OUTLINE_BYTES:
        raise OutlineError(f"outline file of {len(data):,} bytes (at most {MAX_OUTLINE_BYTES:,})")
    kind = kind.lower().lstrip(".")
    readers = {"svg": _svg_rings, "dxf": _dxf_rings, "csv": _csv_rings}
    if kind not in readers:
        raise OutlineError(f"outline kind {kind!r}: allowed {', '.join(_KINDS)}")

    def metres(default_units: str) -> float:  # one drawing unit, scaled [m]
        return UNITS_M[units or default_units] * float(scale)

    if kind == "svg":  # a unit given names the drawing's own unit, not a CSS pixel
        rings, open_paths, default_units = _svg_rings(data, metres, user_units=units is not None)
    else:
        rings, open_paths, default_units = readers[kind](data, metres)
    factor = metres(default_units)
    # before GEOS sees them (its validity test overflows past about 1e154) and before the
    # units and scale can overflow them (1e308 × 1e6 would be an infinite polygon)
    for i, ring in enumerate(rings):
        if np.all(np.isfinite(ring)):  # a NaN or inf is named by _polygon_of
            _check_extent(ring, factor, f"outline ring {i + 1}", MAX_COORDINATE_M)
    shape = _polygon_of(rings, open_paths)
    y_sign = -1.0 if kind == "svg" else 1.0
    out = affinity.scale(shape, xfact=factor, yfact=y_sign * factor, origin=(0.0, 0.0))
    # and tiny ones can underflow: a ring of numbers near 1e-300 has an area in the drawing's
    # units but none in metres (hypothesis found 2.5e-291 mm)
    if not (out.area > 0.0 and out.is_valid):
        raise OutlineError(
            "the outline has no area once converted to metres (numbers near 1e-300 in the "
            "file underflow); check {units} and {scale}"
        )
    return out


def load_outline(path: str | Path, *, units: str | None = None, scale: float = 1.0):
    """Read an outline file (kind from its suffix) with :func:`parse_outline`."""
    path = Path(path)
    kind = path.suffix.lower().lstrip(".")
    if kind not in _KINDS:
        raise OutlineError(f"{path.name}: outline files are .svg, .dxf or .csv")
    data = read_bounded_bytes(
        path, limit=MAX_OUTLINE_BYTES, what="outline file", error=OutlineError
    )
    return parse_outline(data, kind, units=units, scale=scale)
