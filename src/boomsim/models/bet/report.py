"""The planform in numbers: what ``boomsim planform show --json`` prints and the browser draws.

:func:`planform_report` takes a config's ``boomerang`` table (or a whole config) and returns a
JSON-ready dict: mass, area, centre of mass, inertia tensor, span, and for each arm its reference
line, leading and trailing edges and element strips. Coordinates are body axes seen from the top
(the rounded side up), origin at the planform's reference point (the hub), in metres; a
left-handed throw is drawn as the boomerang the thrower holds, the mirror image ``y → −y`` of the
right-handed twin that the config describes (``docs/conventions.md``).

Mass properties are the boomerang's own: the measured or outline values where the config gives
them (``com_m``, ``inertia_kgm2``), else the element strips', with the added point masses
(``masses``: coins, lead, tip weights) on top. The area is the outline's where the
config has one (``outline_m``) or its preset draws one (the sport presets), else the strips' (arms
that overlap at the hub count twice).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from boomsim.config import Config, config_from_dict
from boomsim.geometry.elements import arm_edges, discretize

__all__ = ["REPORT_KEYS", "planform_report"]

#: The keys every report has (``planform show --json``).
REPORT_KEYS = ("mass_kg", "area_m2", "com_m", "inertia_kgm2", "arms", "span_m")

_STRIPS_PER_ARM = 20


def _xy(points: np.ndarray, mirror: bool) -> list:
    p = np.asarray(points, dtype=float)[..., :2].copy()
    if mirror:
        p[..., 1] = -p[..., 1]
    return np.round(p, 9).tolist()


def _diameter(points: np.ndarray) -> float:
    d = points[:, None, :] - points[None, :, :]
    return float(np.sqrt(np.max(np.einsum("ijk,ijk->ij", d, d))))


def _arm_rows(config: Config, planform, com_b: np.ndarray, mirror: bool) -> list[dict[str, Any]]:
    """Per arm: its table, reference line, edges and strips (reference-point coordinates)."""
    geometry = discretize(planform, _STRIPS_PER_ARM, com_b=com_b)
    r = geometry.r_b + com_b  # back to the reference point
    span_dir = np.zeros_like(r)
    rows = []
    tables = _arm_tables(config, planform)
    for index, table in enumerate(tables):
        sel = geometry.arm == index
        ri, ti, ci, dri = r[sel], geometry.t_b[sel], geometry.chord[sel], geometry.dr[sel]
        d = np.cross(ti, geometry.nrm_b[sel])  # t = nrm × d  ⇒  d = t × nrm
        span_dir[sel] = d
        half = 0.5 * dri[:, None] * d
        lead_edge, trail_edge = arm_edges(ri, ti, geometry.nrm_b[sel], ci, dri)
        lead, trail = lead_edge[1:-1], trail_edge[1:-1]
        root, tip = ri[0] - half[0], ri[-1] + half[-1]
        corners = np.stack([lead - half, lead + half, trail + half, trail - half], axis=1)
        rows.append(
            {
                **table,
                "root_m": _xy(root, mirror),
                "tip_m": _xy(tip, mirror),
                "leading_edge_m": _xy(lead_edge, mirror),
                "trailing_edge_m": _xy(trail_edge, mirror),
                "strips_m": _xy(corners, mirror),
            }
        )
    return rows


#: How far from the outline's edge a leading edge is drawn, in the arm's root chords: the
#: model's straight edge follows the drawing's to within this, and leaves it where a rounded tip
#: turns away from it and where it runs on into a hub or another arm's root.
LEAD_PAST_OUTLINE = 0.05
#: Pieces shorter than this (in root chords) are not drawn: where the straight edge crosses the
#: outline's edge inside a hub or an elbow.
LEAD_PIECE_MIN = 0.5


def _on_outline(arm: dict[str, Any], outline, kind: str = "leading") -> list:
    """The parts of ``arm``'s leading (or trailing) edge within :data:`LEAD_PAST_OUTLINE` root
    chords of the drawn ``outline``'s edge (shapely polygon), none shorter than
    :data:`LEAD_PIECE_MIN` root chords: the model's straight edge would run on past a rounded
    tip's drawing, and from the reference point through a hub or the other arm's root. Where
    those parts are less than half the edge, the arm does not follow the outline, and the whole
    edge is drawn."""
    from shapely.geometry import LineString

    chord = arm["root_chord_m"]
    whole = arm[f"{kind}_edge_m"]
    edge = LineString(whole)
    inside = edge.intersection(outline.boundary.buffer(LEAD_PAST_OUTLINE * chord))
    parts = [
        p
        for p in getattr(inside, "geoms", [inside])
        if p.geom_type == "LineString" and p.length >= LEAD_PIECE_MIN * chord
    ]
    if sum(p.length for p in parts) < 0.5 * edge.length:
        # the arms do not follow the outline (arms edited after an outline was drawn): the
        # model's whole edge, so that the drawing shows the mismatch instead of hiding the edge
        return [whole]
    return [_xy(np.array(p.coords), mirror=False) for p in parts]  # (already mirrored)


def _arm_tables(config: Config, planform) -> list[dict[str, Any]]:
    b = config.boomerang
    if b.arms is not None:
        return [arm.model_dump(exclude_none=True) for arm in b.arms]
    return [
        {
            "length_m": arm.length_m,
            "root_chord_m": arm.root_chord_m,
            "tip_chord_m": arm.tip_chord_m,
            "azimuth_deg": arm.azimuth_deg,
            "sweep_deg": arm.sweep_deg,
            "coning_deg": arm.dihedral_deg,
            "root_pitch_deg": arm.root_pitch_deg,
            "tip_pitch_deg": arm.tip_pitch_deg,
            "root_offset_m": list(arm.root_offset_m),
        }
        for arm in planform.arms
    ]


def planform_report(boomerang: dict[str, Any] | Config) -> dict[str, Any]:
    """The planform of a config in numbers (module docstring).

    Parameters
    ----------
    boomerang : dict or Config
        A config's ``boomerang`` table (validated here; a bad one raises ``ConfigError``), or a
        whole validated :class:`~boomsim.config.Config` (its ``throw.handedness`` is used).

    Returns
    -------
    dict
        ``mass_kg`` [kg], ``area_m2`` [m²], ``com_m`` ``[x, y]`` [m], ``inertia_kgm2`` (3×3 about
        the centre of mass, body axes) [kg m²], ``span_m`` [m], ``arms`` (each arm's keys plus
        ``root_m``, ``tip_m``, ``leading_edge_m``, ``trailing_edge_m``, ``strips_m``, and with
        an outline ``leading_edge_drawn_m`` and ``trailing_edge_drawn_m``: the parts of each
        edge on it), and
        ``handedness``, ``outline_m`` (or None), ``mass_source`` ("given" or "strips"),
        ``description``, ``paper_model`` (the derived blades, radius, chord, pitch), ``masses``
        (each added mass's ``mass_kg``, ``position_m`` ``[x, y, z]`` and ``label``) and
        ``added_mass_kg`` (their sum, part of ``mass_kg``).
    """
    from boomsim.geometry.boomerang import boomerang_mass
    from boomsim.models.bet.model import planform_of

    config = (
        boomerang if isinstance(boomerang, Config) else config_from_dict({"boomerang": boomerang})
    )
    b = config.boomerang
    mirror = config.throw.handedness == "left"
    planform = planform_of(config)
    mass = boomerang_mass(b, planform)
    arms = _arm_rows(config, planform, mass.com_b, mirror)
    inertia = np.array(mass.inertia_b, dtype=float)
    if mirror:  # y → −y flips the signs of the xy and yz products
        flip = np.diag([1.0, -1.0, 1.0])
        inertia = flip @ inertia @ flip
    outline = None
    rings = b.outline_m
    if rings is None and b.preset is not None and b.arms is None:
        from boomsim.geometry.planform import preset_outline

        rings = preset_outline(b.preset)  # a sport preset's drawing
    if rings is not None:
        from shapely.geometry import Polygon

        from boomsim.models.bet.outline import span_of

        polygon = Polygon(rings[0], rings[1:])
        area, span = float(polygon.area), span_of(polygon)
        outline = [_xy(np.array(ring), mirror) for ring in rings]
        drawn = Polygon(outline[0], outline[1:])
        for arm in arms:
            for kind in ("leading", "trailing"):
                arm[f"{kind}_edge_drawn_m"] = _on_outline(arm, drawn, kind)
    else:
        corners = np.concatenate([np.array(a["strips_m"]).reshape(-1, 2) for a in arms])
        area = float(
            sum(
                a["length_m"] * 0.5 * (a["root_chord_m"] + a.get("tip_chord_m", a["root_chord_m"]))
                for a in arms
            )
        )
        span = _diameter(corners)
    given = b.com_m is not None or b.inertia_kgm2 is not None or b.inertia_z_kgm2 is not None
    return {
        "mass_kg": float(mass.mass_kg),
        "area_m2": area,
        "com_m": _xy(mass.com_b, mirror),
        "inertia_kgm2": inertia.tolist(),
        "arms": arms,
        "span_m": span,
        "handedness": config.throw.handedness,
        "outline_m": outline,
        "mass_source": "given" if given else "strips",
        "description": b.description or planform.description or "",
        "paper_model": {k: getattr(b, k) for k in ("blades", "radius_m", "chord_m", "pitch_deg")},
        "masses": [
            {
                "mass_kg": m.mass_kg,
                "position_m": [*_xy(np.array(m.position_b), mirror), m.position_b[2]],
                "label": m.label or "",
            }
            for m in b.masses or ()
        ],
        "added_mass_kg": b.added_mass_kg,
    }
