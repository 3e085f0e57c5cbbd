"""A plate's rings are validated before its mass is computed (issue 19, part 2, item 5).

Oracle: the shapes are drawn so that their faults are plain — a bow-tie's two lobes cross at
its middle, a hole equal to the outside leaves nothing, a hole larger than the outside is not
inside it. Before the fix they gave an area of 0 or −0.005 m² and "a plate of −0.014 kg".
"""

from __future__ import annotations

import pytest
from shapely.geometry import Polygon
from typer.testing import CliRunner

from boomsim.cli import app
from boomsim.config import ConfigError, config_from_dict
from boomsim.geometry.massprops import plate_polygon, plate_properties
from boomsim.models.bet.outline_io import OutlineError, parse_outline

OUTSIDE = [(0.0, -0.02), (0.3, -0.02), (0.3, 0.02), (0.0, 0.02)]
#: Two lobes of unequal size crossing at (0.1, 0): signed areas 0.002 and −0.004 m² sum to −0.002.
BOW_TIE = [(0.0, -0.01), (0.0, 0.01), (0.3, -0.02), (0.3, 0.02)]
LARGER = [(-0.05, -0.05), (0.35, -0.05), (0.35, 0.05), (-0.05, 0.05)]
INSIDE = [(0.1, -0.005), (0.12, -0.005), (0.12, 0.005), (0.1, 0.005)]
ARMS = [
    {"length_m": 0.3, "root_chord_m": 0.04, "azimuth_deg": 0.0},
    {"length_m": 0.3, "root_chord_m": 0.04, "azimuth_deg": 120.0},
]

BAD = {
    "bow-tie": ([BOW_TIE], r"outline_m\[0\]: the ring is self-intersecting"),
    "hole equal to the outside": ([OUTSIDE, OUTSIDE], r"outline_m\[1\]: the hole is not strictly"),
    "hole larger than the outside": (
        [OUTSIDE, LARGER],
        r"outline_m\[1\]: the hole is not strictly",
    ),
    "two holes overlapping": ([OUTSIDE, INSIDE, INSIDE], r"outline_m\[1\] and .*\[2\]: the holes"),
}


def _boomerang(rings) -> dict:
    return {"arms": ARMS, "mass_kg": 0.05, "thickness_m": 0.004, "outline_m": rings}


@pytest.mark.parametrize("case", list(BAD))
def test_a_config_outline_must_be_one_plate(case):
    rings, message = BAD[case]
    with pytest.raises(ConfigError, match=message):
        config_from_dict({"boomerang": _boomerang(rings)})


def test_a_valid_outline_with_a_hole_is_accepted():
    config = config_from_dict({"boomerang": _boomerang([OUTSIDE, INSIDE])})
    assert len(config.boomerang.outline_m) == 2


@pytest.mark.parametrize("case", list(BAD))
def test_plate_properties_refuse_what_is_not_one_plate(case):
    rings, message = BAD[case]
    polygon = Polygon(rings[0], rings[1:])
    with pytest.raises(ValueError, match=message.replace("outline_m", "outline")):
        plate_properties(polygon, 0.004, density_kgpm3=700.0)


def test_plate_polygon_names_the_rings():
    with pytest.raises(ValueError, match=r"plan\[0\]: the ring is self-intersecting"):
        plate_polygon([BOW_TIE], "plan")
    assert plate_polygon([OUTSIDE, INSIDE]).area == pytest.approx(0.012 - 0.0002, rel=1e-12)


def test_planform_show_of_a_bad_outline_exits_2(tmp_path):
    import tomli_w

    path = tmp_path / "bow.toml"
    path.write_text(tomli_w.dumps({"boomerang": _boomerang([BOW_TIE]), "model": {"name": "bet"}}))
    result = CliRunner().invoke(app, ["planform", "show", str(path), "--json"])
    assert result.exit_code == 2, result.output
    assert "boomerang.outline_m[0]: the ring is self-intersecting" in result.stderr


def test_an_outline_file_with_a_hole_equal_to_its_outside_is_one_clear_error():
    ring = "\n".join(f"{x * 1000:g},{y * 1000:g}" for x, y in OUTSIDE)
    with pytest.raises(OutlineError, match=r"a hole that touches the outline's edge or is the"):
        parse_outline(f"{ring}\n\n{ring}\n".encode(), "csv")


def test_web_planform_with_a_density_refuses_a_hole_larger_than_the_plate():
    pytest.importorskip("fastapi")
    from fastapi.testclient import TestClient

    from boomsim.web import Limits, create_app

    client = TestClient(create_app(Limits()))
    table = _boomerang([OUTSIDE, LARGER])
    response = client.post("/api/planform?density_kgpm3=700", json=table)
    assert response.status_code == 422, response.text
    (detail,) = response.json()["detail"]
    assert detail["loc"] == "boomerang.outline_m[1]"
    assert "the hole is not strictly inside" in detail["msg"]
    assert "-0." not in response.text  # no negative plate mass or area
