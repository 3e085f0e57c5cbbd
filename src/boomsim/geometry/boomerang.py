"""The planform of a config's ``boomerang`` node, its mass properties and the paper model's keys.

One definition for every user: the config derives the paper model's ``blades``, ``radius_m``,
``chord_m`` and ``pitch_deg`` with :func:`paper_keys`, the 6-DOF model flies
:func:`boomerang_planform` with :func:`boomerang_mass`, ``planform show`` reports them.
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = [
    "boomerang_inertia",
    "boomerang_mass",
    "boomerang_planform",
    "paper_keys",
    "planform_keys",
    "with_point_masses",
]


def boomerang_planform(b: Any):
    """The planform of a ``boomerang`` config node with ``arms`` or ``preset`` (else None).

    A preset's mass and thickness give way to ``mass_kg`` and ``thickness_m`` when those are
    given with it.
    """
    from dataclasses import replace

    from boomsim.geometry.planform import PRESETS, planform_from_table

    if b.arms is not None:
        table = {
            "arms": [arm.model_dump() for arm in b.arms],
            "thickness_m": b.thickness_m,
            "mass_kg": b.mass_kg,
            "description": b.description or "",
        }
        return planform_from_table(table)
    if b.preset is None:
        return None
    planform = PRESETS[b.preset]
    changes = {k: getattr(b, k) for k in ("mass_kg", "thickness_m") if k in b.model_fields_set}
    return replace(planform, **changes) if changes else planform


def _shift(d: np.ndarray) -> np.ndarray:
    """``|d|²·1 − d dᵀ``: the parallel-axis term of a unit mass at ``d`` [m²]."""
    return float(d @ d) * np.eye(3) - np.outer(d, d)


def with_point_masses(mass: Any, masses: Any) -> Any:
    """``mass`` (a ``MassProperties``) with point masses added (parallel-axis theorem).

    Parameters
    ----------
    mass : MassProperties
        The body: ``mass_kg`` [kg], ``com_b`` [m] and ``inertia_b`` about it [kg m²], body axes.
    masses : iterable of (float, array_like)
        ``(m_i, r_i)``: each point's mass [kg] and position ``(x, y, z)`` [m], body frame.

    Returns
    -------
    MassProperties
        ``M = m + Σ m_i``, centre ``(m·c + Σ m_i r_i)/M`` and the tensor about it:
        ``I + m·S(c − c') + Σ m_i S(r_i − c')`` with ``S(d) = |d|²·1 − d dᵀ``.
    """
    from boomsim.geometry.elements import MassProperties

    points = [(float(m), np.asarray(r, dtype=float)) for m, r in masses]
    if not points:
        return mass
    total = mass.mass_kg + sum(m for m, _ in points)
    com = (mass.mass_kg * mass.com_b + sum(m * r for m, r in points)) / total
    inertia = mass.inertia_b + mass.mass_kg * _shift(mass.com_b - com)
    for m, r in points:
        inertia = inertia + m * _shift(r - com)
    return MassProperties(mass_kg=float(total), com_b=com, inertia_b=inertia)


def _points(b: Any) -> list:
    return [(m.mass_kg, m.position_b) for m in getattr(b, "masses", None) or ()]


def boomerang_mass(b: Any, planform: Any, *, added: bool = True):
    """Mass properties of a ``boomerang`` node's planform with its overrides and added masses.

    ``com_m`` moves the centre of mass (the strips' inertia is carried to it by the parallel-axis
    theorem), ``inertia_kgm2`` replaces the tensor, ``inertia_z_kgm2``/``inertia_x_kgm2`` make it
    ``diag(I_x, I_x, I_z)`` (``I_x`` default ``I_z/2``): all of them, like ``mass_kg``, describe
    the bare boomerang. Then (unless ``added`` is false) the ``masses`` are added to it as point
    masses (:func:`with_point_masses`). Returns a ``MassProperties``.
    """
    from boomsim.geometry.elements import MassProperties, mass_properties

    mass = mass_properties(planform)
    com, inertia = mass.com_b, mass.inertia_b
    if b.com_m is not None:
        new = np.array([b.com_m[0], b.com_m[1], 0.0])
        d = mass.com_b - new  # the old centre seen from the new one
        inertia = inertia + mass.mass_kg * (
            float(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) * np.eye(3) - np.outer(d, d)
        )
        com = new
    if b.inertia_kgm2 is not None:
        inertia = np.array(b.inertia_kgm2, dtype=float)
    if b.inertia_z_kgm2 is not None or b.inertia_x_kgm2 is not None:
        iz = b.inertia_z_kgm2 if b.inertia_z_kgm2 is not None else inertia[2, 2]
        ix = b.inertia_x_kgm2 if b.inertia_x_kgm2 is not None else iz / 2.0
        inertia = np.diag([ix, ix, iz])
    bare = MassProperties(mass_kg=mass.mass_kg, com_b=com, inertia_b=inertia)
    return with_point_masses(bare, _points(b)) if added else bare


def boomerang_inertia(b: Any, *, added: bool = True) -> tuple[float, float]:
    """``(I_z, I_x)`` [kg m²] of a ``boomerang`` node: its tensor spin-averaged.

    With ``arms`` or ``preset`` the planform's (:func:`boomerang_mass`); with the paper model's
    radial blades the bare ``diag(I_x, I_x, I_z)`` of ``Boomerang.iz_kgm2``/``ix_kgm2`` at
    ``com_m`` (else the hub), with the ``masses`` added (unless ``added`` is false).
    """
    from boomsim.geometry.elements import MassProperties

    planform = boomerang_planform(b)
    if planform is not None:
        inertia = boomerang_mass(b, planform, added=added).inertia_b
    else:
        iz, ix = b._bare_inertia()
        com = np.array([*(b.com_m or (0.0, 0.0)), 0.0])
        bare = MassProperties(mass_kg=b.mass_kg, com_b=com, inertia_b=np.diag([ix, ix, iz]))
        inertia = (with_point_masses(bare, _points(b)) if added else bare).inertia_b
    return float(inertia[2, 2]), float(0.5 * (inertia[0, 0] + inertia[1, 1]))


def planform_keys(planform: Any, com_b: np.ndarray | None = None) -> dict[str, Any]:
    """The paper model's numbers of a planform, derived as the presets always derived them.

    ``blades`` is the number of arms, ``radius_m`` the largest in-plane distance of an element's
    outer end from the centre of mass (at least the longest arm, at most 1 m), ``chord_m`` the
    span-weighted mean chord, ``pitch_deg`` the mean root pitch, ``mass_kg`` the strips' mass.
    """
    from boomsim.geometry.elements import discretize, mass_properties

    geometry = discretize(planform, 200, com_b=com_b)
    mass = mass_properties(planform)
    tips = np.array([arm.length_m for arm in planform.arms])
    chord = float(np.sum(geometry.chord * geometry.dr) / np.sum(geometry.dr))
    pitches = [arm.root_pitch_deg for arm in planform.arms]
    return {
        "blades": len(planform.arms),
        "radius_m": float(min(max(geometry.tip_radius_m, tips.max()), 1.0)),
        "chord_m": chord,
        "thickness_m": planform.thickness_m,
        "mass_kg": float(mass.mass_kg),
        "pitch_deg": float(np.mean(pitches)),
    }


def paper_keys(b: Any) -> dict[str, Any]:
    """:func:`planform_keys` of a ``boomerang`` node with ``arms`` or ``preset``."""
    planform = boomerang_planform(b)
    com = None if b.com_m is None else np.array([b.com_m[0], b.com_m[1], 0.0])
    if _points(b):  # the paper model's radius is measured from the loaded centre of mass
        com = boomerang_mass(b, planform).com_b
    return planform_keys(planform, com)
