"""An outline whose slit is finer than the 1 µm rounding of ``outline_m`` still imports to a
valid config (found by the outline fuzzer: the rounded ring touched itself).

Oracle: the config's own ring check (``check_plate``, via ``config_from_dict``) on what the
import writes, and the plate's area against the drawn polygon's.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from boomsim.config import config_from_dict
from boomsim.models.bet.from_outline import outline_boomerang
from boomsim.models.bet.outline_io import parse_outline

SVG = Path(__file__).resolve().parents[1] / "data" / "outlines" / "slit-finer-than-rounding.svg"


def test_a_slit_finer_than_the_rounding_imports_to_a_valid_config():
    polygon = parse_outline(SVG.read_bytes(), "svg")
    imported = outline_boomerang(polygon)
    config = config_from_dict(imported.config)  # raises if a stored ring is not simple
    rings = config.boomerang.outline_m
    from shapely.geometry import Polygon

    stored = Polygon(rings[0], rings[1:])
    assert stored.is_valid
    assert stored.area == pytest.approx(polygon.area, rel=1e-6)
