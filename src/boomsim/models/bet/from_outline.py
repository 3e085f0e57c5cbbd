"""A boomerang config from a drawn outline: arms, exact plate mass properties, the TOML table.

The outline (a shapely Polygon in metres, seen from the top) is checked for a plausible size,
mirrored for a left-handed boomerang (boomsim describes every planform by its right-handed twin
and flies a left-handed one as the mirror image, ``docs/conventions.md``), its arms are found
(:mod:`boomsim.models.bet.outline`), and it is moved so that the hub is the reference point.
The plate's exact mass, centre of mass and inertia tensor (:mod:`boomsim.geometry.massprops`)
are written into the table as the boomerang's own (``mass_kg``, ``com_m``, ``inertia_kgm2``), so
the 6-DOF model flies the plate's true mass properties and not those of its element strips.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from boomsim.geometry.massprops import PlateProperties, plate_properties
from boomsim.models.bet.outline import OutlineArms, find_arms, span_of
from boomsim.models.bet.outline_io import OutlineError

__all__ = ["DEFAULT_DENSITY_KGPM3", "SPAN_RANGE_M", "OutlineBoomerang", "outline_boomerang"]

#: Plausible tip-to-tip span of a boomerang [m].
SPAN_RANGE_M = (0.05, 2.0)
#: Density of birch plywood, the usual boomerang material [kg/m³], when no mass is given.
DEFAULT_DENSITY_KGPM3 = 700.0
#: Narrowest mean width an outline may have, its area over its span [m]: a boomerang's arms are
#: centimetres wide. A sliver of 0.2 m by a micrometre had reached the arm finder, which found
#: nothing ("max() arg is an empty sequence") or arms of no chord.
MIN_MEAN_WIDTH_M = 0.002


@dataclass(frozen=True)
class OutlineBoomerang:
    """An imported outline.

    Attributes
    ----------
    config : dict
        The config tables to write (``boomerang``, ``throw``, ``model``), TOML-ready.
    polygon : shapely Polygon
        The right-handed outline, hub at the origin [m].
    plate : PlateProperties
        Exact mass properties of the plate (centre of mass relative to the hub).
    arms : OutlineArms
        The arms found (relative to the hub).
    span_m : float
        Tip-to-tip span [m].
    """

    config: dict[str, Any]
    polygon: Any
    plate: PlateProperties
    arms: OutlineArms
    span_m: float


def _check_inputs(thickness_m, mass_kg, density_kgpm3, pitch_deg, handedness) -> None:
    # the ranges of the config's boomerang.thickness_m and boomerang.mass_kg, which the result
    # must pass (a looser check here had let 1e-9 m through, to fail there under another name)
    if not (isinstance(thickness_m, int | float) and 1e-5 <= thickness_m <= 0.03):
        raise OutlineError(
            f"{{thickness_m}} = {thickness_m!r}: allowed range [1e-05, 0.03] m", "thickness_m"
        )
    if mass_kg is not None and not (1e-5 <= mass_kg <= 1.0):
        raise OutlineError(f"{{mass_kg}} = {mass_kg!r}: allowed range [1e-05, 1] kg", "mass_kg")
    if density_kgpm3 is not None and not (50.0 <= density_kgpm3 <= 3000.0):
        raise OutlineError(
            f"{{density_kgpm3}} = {density_kgpm3!r}: allowed range [50, 3000] kg/m³",
            "density_kgpm3",
        )
    if not (-20.0 <= pitch_deg <= 20.0):
        raise OutlineError(
            f"{{pitch_deg}} = {pitch_deg!r}: allowed range [-20, 20] deg", "pitch_deg"
        )
    if handedness not in ("right", "left"):
        raise OutlineError(f"{{handedness}} = {handedness!r}: allowed right or left", "handedness")


def _rings(polygon, tolerance: float) -> list[list[list[float]]]:
    """The outline's rings for the drawing (simplified to ``tolerance``, rounded to 1 µm).

    Rounding can make two parts of a ring closer than 1 µm touch (a slit drawn finer than the
    rounding): then the rings are kept unrounded, and a ring that is still not simple is an
    :class:`OutlineError` (the config's own check, ``check_plate``, would refuse it).
    """
    from shapely.geometry import Polygon

    from boomsim.geometry.massprops import check_plate

    simple = polygon.simplify(tolerance, preserve_topology=True)
    coords = [np.asarray(r.coords)[:-1, :2].tolist() for r in (simple.exterior, *simple.interiors)]
    rounded = [[[round(x, 6), round(y, 6)] for x, y in ring] for ring in coords]
    for rings in (rounded, coords):
        try:
            check_plate(Polygon(rings[0], rings[1:]), "the outline")
        except ValueError as exc:
            problem = exc
            continue
        return rings
    raise OutlineError(f"{problem}; draw the outline without parts that touch")


def _arm_table(arm, pitch_deg: float) -> dict[str, Any]:
    return {
        "length_m": round(arm.length_m, 5),
        "root_chord_m": round(arm.root_chord_m, 5),
        "tip_chord_m": round(arm.tip_chord_m, 5),
        "azimuth_deg": round(arm.azimuth_deg, 3),
        "root_pitch_deg": float(pitch_deg),
        "root_offset_m": [round(v, 5) + 0.0 for v in arm.root_offset_m],
    }


def _moved(found: OutlineArms) -> OutlineArms:
    """The arms with the hub as the origin."""
    hub = np.array(found.hub_m)
    arms = tuple(
        replace(
            arm,
            root_offset_m=(arm.root_offset_m[0] - hub[0], arm.root_offset_m[1] - hub[1]),
            axis_m=arm.axis_m - hub,
        )
        for arm in found.arms
    )
    return OutlineArms(hub_m=(0.0, 0.0), hub_radius_m=found.hub_radius_m, arms=arms)


def outline_boomerang(
    polygon,
    *,
    thickness_m: float = 0.005,
    mass_kg: float | None = None,
    density_kgpm3: float | None = None,
    pitch_deg: float = 5.0,
    handedness: str = "right",
    description: str | None = None,
) -> OutlineBoomerang:
    """The config of the boomerang cut from ``polygon``.

    Parameters
    ----------
    polygon : shapely Polygon
        The outline seen from the top [m] (holes allowed), as drawn: a left-handed boomerang is
        drawn as it is, and mirrored here.
    thickness_m : float
        Plate thickness [m], in (0, 0.03].
    mass_kg : float, optional
        Measured mass [kg]; default: the plate's volume times ``density_kgpm3``.
    density_kgpm3 : float, optional
        Material density [kg/m³] when no mass is given (default 700, birch plywood).
    pitch_deg : float
        Blade pitch written for every arm [deg] (an outline carries none).
    handedness : {"right", "left"}
    description : str, optional

    Returns
    -------
    OutlineBoomerang
        Raises :class:`OutlineError` for an implausible size, a shape without arms or bad input.
    """
    from shapely import affinity

    _check_inputs(thickness_m, mass_kg, density_kgpm3, pitch_deg, handedness)
    span = span_of(polygon)
    lo, hi = SPAN_RANGE_M
    if not (lo <= span <= hi):
        raise OutlineError(
            f"outline span = {span:.4g} m: a boomerang spans {lo:g}–{hi:g} m tip to tip; check "
            "{units} and {scale} (e.g. {units} mm)"
        )
    width = polygon.area / span
    if width < MIN_MEAN_WIDTH_M:
        raise OutlineError(
            f"outline area {polygon.area:.3g} m² over its span {span:.4g} m is a mean width of "
            f"{width * 1000:.3g} mm (at least {MIN_MEAN_WIDTH_M * 1000:g} mm: a boomerang's arms "
            "are centimetres wide); draw the whole outline, not a line"
        )
    if handedness == "left":
        polygon = affinity.scale(polygon, xfact=1.0, yfact=-1.0, origin=(0.0, 0.0))
    try:
        found = find_arms(polygon)
    except ValueError as exc:
        raise OutlineError(str(exc)) from None
    polygon = affinity.translate(polygon, -found.hub_m[0], -found.hub_m[1])
    found = _moved(found)
    if len(found.arms) > 8:
        raise OutlineError(f"the outline has {len(found.arms)} arms (at most 8)")
    if mass_kg is None:
        density = DEFAULT_DENSITY_KGPM3 if density_kgpm3 is None else density_kgpm3
        plate = plate_properties(polygon, thickness_m, density_kgpm3=density)
    else:
        plate = plate_properties(polygon, thickness_m, mass_kg=mass_kg)
    if not plate.mass_kg <= 1.0:
        raise OutlineError(f"outline plate mass = {plate.mass_kg:.3g} kg (at most 1 kg)")
    grams = plate.mass_kg * 1000
    default_text = f"{len(found.arms)}-arm outline, span {span * 1000:.0f} mm, {grams:.0f} g"
    boomerang: dict[str, Any] = {
        "description": description or default_text,
        "thickness_m": float(thickness_m),
        "mass_kg": plate.mass_kg,
        "com_m": [float(plate.com_m[0]), float(plate.com_m[1])],
        "inertia_kgm2": [[float(v) for v in row] for row in plate.inertia_kgm2],
        "outline_m": _rings(polygon, 1e-6),
        "arms": [_arm_table(arm, pitch_deg) for arm in found.arms],
    }
    config = {
        "boomerang": boomerang,
        "model": {"name": "bet"},
        "throw": {"handedness": handedness},
    }
    return OutlineBoomerang(config=config, polygon=polygon, plate=plate, arms=found, span_m=span)


def config_toml(config: dict[str, Any]) -> str:
    """The config tables of :func:`outline_boomerang` as compact TOML (arrays on few lines)."""
    from boomsim._toml import toml_text

    return toml_text(config)
