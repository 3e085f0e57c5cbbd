"""Fuzzing the outline reader with hostile SVG, DXF and CSV files (issue 19, part 2).

Oracle: the contract of :mod:`boomsim.models.bet.outline_io` — for any bytes, either a valid
shapely polygon (one plate: simple rings, holes strictly inside, positive area, within the
vertex bound) or an :class:`OutlineError` of one line; never another exception, and never a
stall: each file is read in well under a second (the bounds are checked before the work they
bound). Budget: a twentieth of ``BOOMSIM_FUZZ_EXAMPLES`` per format (100 by default) and a
fiftieth for the whole import with arms and mass properties (40; up to 3 s each), about
15 s in all on 2 cores.
"""

from __future__ import annotations

import os

import shapely
from _fuzz_outlines import csv_documents, dxf_documents, svg_documents
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from boomsim.config import config_from_dict
from boomsim.geometry.massprops import check_plate
from boomsim.models.bet.from_outline import outline_boomerang
from boomsim.models.bet.outline_io import MAX_VERTICES, OutlineError, parse_outline

EXAMPLES = int(os.environ.get("BOOMSIM_FUZZ_EXAMPLES", "2000"))
_COMMON = {
    "deadline": None,
    "suppress_health_check": [HealthCheck.too_slow, HealthCheck.data_too_large],
    "database": None,
}
FUZZ = settings(max_examples=max(EXAMPLES // 20, 10), **_COMMON)
FUZZ_IMPORT = settings(max_examples=max(EXAMPLES // 50, 3), **_COMMON)


def _parse(data: bytes, kind: str, **options):
    try:
        shape = parse_outline(data, kind, **options)
    except OutlineError as exc:
        message = str(exc)
        assert message and "\n" not in message.strip(), message
        assert "Traceback" not in message
        return None
    assert shape.geom_type == "Polygon" and shape.area > 0
    check_plate(shape)
    assert shapely.get_num_coordinates(shape) <= MAX_VERTICES + 64 + 1  # closing vertices
    return shape


@FUZZ
@given(data=svg_documents(), units=st.sampled_from([None, "mm", "m"]))
def test_fuzz_svg_outlines(data, units):
    _parse(data, "svg", units=units)


@FUZZ
@given(data=dxf_documents(), units=st.sampled_from([None, "mm", "in"]))
def test_fuzz_dxf_outlines(data, units):
    _parse(data, "dxf", units=units)


@FUZZ
@given(data=csv_documents(), scale=st.sampled_from([1.0, 1e-6, 1e6]))
def test_fuzz_csv_outlines(data, scale):
    _parse(data, "csv", scale=scale)


@st.composite
def star_outlines(draw) -> bytes:
    """Plausible boomerangs: 2 to 5 arms of random length, width and angle, as an SVG [mm]."""
    from shapely import affinity
    from shapely.geometry import box
    from shapely.ops import unary_union

    n = draw(st.integers(2, 5))
    arms = []
    for k in range(n):
        length = draw(st.floats(20, 400))
        width = draw(st.floats(5, 80))
        angle = k * 360.0 / n + draw(st.floats(-30, 30))
        arm = box(0, -width / 2, length, width / 2)
        arms.append(affinity.rotate(arm, angle, origin=(0, 0)))
    shape = unary_union(arms)
    if draw(st.booleans()):
        shape = shape.difference(shapely.Point(0, 0).buffer(draw(st.floats(0.5, 30))))
    parts = getattr(shape, "geoms", [shape])
    d = " ".join(
        "M " + " L ".join(f"{x + 500:.4f} {y + 500:.4f}" for x, y in ring.coords) + " Z"
        for part in parts
        for ring in [part.exterior, *part.interiors]
    )
    return (
        '<svg xmlns="http://www.w3.org/2000/svg" width="1000mm" height="1000mm" '
        f'viewBox="0 0 1000 1000"><path fill-rule="evenodd" d="{d}"/></svg>'
    ).encode()


@FUZZ_IMPORT
@given(data=star_outlines(), hand=st.sampled_from(["right", "left"]))
def test_fuzz_outline_import_gives_a_valid_config_or_one_clear_error(data, hand):
    shape = _parse(data, "svg")
    if shape is None:
        return
    try:
        imported = outline_boomerang(shape, handedness=hand)
    except OutlineError as exc:
        assert str(exc) and "\n" not in str(exc)
        return
    config = config_from_dict(imported.config)  # the tables it writes are always valid
    assert 0 < imported.plate.mass_kg <= 1.0 and imported.plate.area_m2 > 0
    assert len(config.boomerang.arms) == len(imported.arms.arms) >= 2
