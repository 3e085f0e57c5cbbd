"""Draw examples/classic-two-blader.svg and import it into examples/classic-two-blader.toml.

Run from the repository root. The TOML is what ``boomsim planform from-outline`` writes, plus
the returning throw that ``boomsim tune`` finds for it (tested in tests/geometry).

Two tapered arms with round tips, 110° between them: each arm is the convex hull of a 50 mm
circle at the elbow and a 40 mm circle 240 mm out. The SVG is in millimetres (width/height in
mm, viewBox in mm), the boomerang seen from its top (rounded side up), leading edges as flown
right-handed: the spin is counter-clockwise on this view.
"""

from pathlib import Path

import numpy as np
from shapely import affinity
from shapely.geometry import Point
from shapely.ops import unary_union

ELBOW_DEG, ARM_MM, ROOT_R_MM, TIP_R_MM = 110.0, 240.0, 25.0, 20.0


def outline():
    arm = unary_union([Point(0, 0).buffer(ROOT_R_MM, 64), Point(ARM_MM, 0).buffer(TIP_R_MM, 64)])
    arm = arm.convex_hull
    shape = unary_union([arm, affinity.rotate(arm, ELBOW_DEG, origin=(0, 0))])
    return shape.simplify(0.05)


def main() -> None:
    shape = outline()
    x0, y0, x1, y1 = shape.bounds
    pad = 10.0
    xy = np.asarray(shape.exterior.coords)[:-1]
    # SVG y points down: draw y → −y so that the file shows the boomerang as seen from the top.
    pts = [(x - x0 + pad, (y1 - y) + pad) for x, y in xy]
    d = "M " + " L ".join(f"{x:.2f},{y:.2f}" for x, y in pts) + " Z"
    w, h = x1 - x0 + 2 * pad, y1 - y0 + 2 * pad
    size = f'width="{w:.1f}mm" height="{h:.1f}mm" viewBox="0 0 {w:.1f} {h:.1f}"'
    svg = f"""<?xml version="1.0" encoding="UTF-8"?>
<svg xmlns="http://www.w3.org/2000/svg" {size}>
  <title>Classic two-blader, 110° elbow, 260 mm arms (boomsim example; print at 100 %)</title>
  <path id="outline" d="{d}" fill="#e8d8b0" stroke="#000" stroke-width="0.3"/>
</svg>
"""
    Path("examples/classic-two-blader.svg").write_text(svg)
    write_config()


#: The returning throw ``boomsim tune`` finds for it under the present defaults (rounded; the
#: file's history of its throws, above ``[throw]``, is kept by hand: docs/planform.md).
THROW = {
    "speed_mps": 27.9,
    "spin_hz": 23.6,
    "launch_angle_deg": 74.0,
    "elevation_deg": -6.3,
    "disc_aoa_deg": 0.3,
}


def write_config() -> None:
    from boomsim.models.bet.from_outline import config_toml, outline_boomerang
    from boomsim.models.bet.outline_io import load_outline

    imported = outline_boomerang(
        load_outline("examples/classic-two-blader.svg"),
        description="Classic two-blader, 110° elbow, 260 mm arms, 5 mm birch plywood",
    )
    config = dict(imported.config)
    config["throw"] = {**config["throw"], **THROW}
    header = (
        "# A classic two-blader, imported from classic-two-blader.svg by\n"
        "#   boomsim planform from-outline examples/classic-two-blader.svg --out my.toml\n"
        "# and given a returning 6-DOF throw (the [throw] table).\n"
        "# Fly it: boomsim fly examples/classic-two-blader.toml\n"
    )
    Path("examples/classic-two-blader.toml").write_text(header + config_toml(config))


if __name__ == "__main__":
    main()
