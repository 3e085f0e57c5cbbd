"""The ``boomerang`` table of the config: radial blades, a preset, or arms (docs/planform.md).

Part of :mod:`boomsim.config` (which re-exports :class:`Boomerang` and :class:`Arm`); kept apart
so that each module stays short. With ``arms`` or ``preset`` the paper model's ``blades``,
``radius_m``, ``chord_m`` and ``pitch_deg`` (and a preset's mass and thickness) are derived from
the planform by :func:`boomsim.geometry.boomerang.paper_keys`, as the presets always derived them.
"""

from __future__ import annotations

import math
from typing import Annotated, Any

from pydantic import Field, model_validator

from boomsim._config_node import _Node
from boomsim.catalog import preset_names

__all__ = ["DERIVED_KEYS", "MAX_MASSES", "TIP_DEFAULTS", "AddedMass", "Arm", "Boomerang"]


#: The arm keys whose default (None) is another key of the same arm: a straight taper and no
#: twist unless the tip's own value is given.
TIP_DEFAULTS = {"tip_chord_m": "root_chord_m", "tip_pitch_deg": "root_pitch_deg"}


class Arm(_Node):
    """One arm of the planform: its mid-chord reference line, chord, pitch (docs/planform.md)."""

    length_m: float = Field(
        ge=1e-3, le=1.0, description="root to tip along the reference line [m]", allow_inf_nan=False
    )
    root_chord_m: float = Field(
        ge=1e-4, le=0.3, description="chord at the root [m]", allow_inf_nan=False
    )
    tip_chord_m: float | None = Field(
        None,
        ge=1e-4,
        le=0.3,
        description="chord at the tip [m]; default the root chord",
        allow_inf_nan=False,
    )
    azimuth_deg: float = Field(
        0.0,
        ge=-360.0,
        le=360.0,
        description="direction, counter-clockwise from +x [deg]",
        allow_inf_nan=False,
    )
    sweep_deg: float = Field(
        0.0,
        ge=-80.0,
        le=80.0,
        description="in-plane sweep, tip trailing the spin [deg]",
        allow_inf_nan=False,
    )
    coning_deg: float = Field(
        0.0,
        ge=-45.0,
        le=45.0,
        description="tip toward the upper side (+z) [deg]",
        allow_inf_nan=False,
    )
    root_pitch_deg: float = Field(
        0.0,
        ge=-20.0,
        le=20.0,
        description="pitch at the root, leading edge up [deg]",
        allow_inf_nan=False,
    )
    tip_pitch_deg: float | None = Field(
        None,
        ge=-20.0,
        le=20.0,
        description="pitch at the tip [deg]; default the root pitch",
        allow_inf_nan=False,
    )
    root_offset_m: tuple[float, float] = Field(
        (0.0, 0.0), description="root of the reference line (x, y) from the reference point [m]"
    )
    section: str | None = Field(
        None, description="this arm's section (preset, .dat, polar .csv); default: [section]"
    )

    def value(self, name: str) -> Any:
        """The arm's ``name``, a tip key left out being its root's (:data:`TIP_DEFAULTS`)."""
        value = getattr(self, name)
        return (
            getattr(self, TIP_DEFAULTS[name]) if value is None and name in TIP_DEFAULTS else value
        )

    @model_validator(mode="after")
    def _bounded_offset(self) -> Arm:
        if not all(math.isfinite(v) and abs(v) <= 1.0 for v in self.root_offset_m):
            raise ValueError(f"root_offset_m = {list(self.root_offset_m)}: each in [-1, 1] m")
        return self


#: Most ``[[boomerang.masses]]`` entries a boomerang may carry.
MAX_MASSES = 32


class AddedMass(_Node):
    """A point mass fixed to the boomerang: a coin, lead, a tip weight (docs/planform.md)."""

    mass_kg: float = Field(gt=0.0, le=1.0, description="its mass [kg]", allow_inf_nan=False)
    position_m: tuple[float, ...] = Field(
        min_length=2,
        max_length=3,
        description="(x, y) or (x, y, z) from the reference point, body frame [m]",
    )
    label: str | None = Field(None, max_length=80, description="what it is: 'tip weight arm 2'")

    @model_validator(mode="after")
    def _bounded_position(self) -> AddedMass:
        if not all(math.isfinite(v) and abs(v) <= 1.0 for v in self.position_m):
            raise ValueError(f"position_m = {list(self.position_m)}: each in [-1, 1] m")
        return self

    @property
    def position_b(self) -> tuple[float, float, float]:
        """``(x, y, z)`` [m], body frame (``z = 0`` when only ``(x, y)`` is given)."""
        p = self.position_m
        return (p[0], p[1], p[2] if len(p) == 3 else 0.0)


#: One ring of an outline: 3 to 20,000 (x, y) vertices [m].
Ring = Annotated[tuple[tuple[float, float], ...], Field(min_length=3, max_length=20_000)]

#: Keys of the paper model that ``boomerang.arms`` (or a preset) derives.
DERIVED_KEYS = ("blades", "radius_m", "chord_m", "pitch_deg")


class Boomerang(_Node):
    """Geometry and mass of the boomerang: N identical radial blades, or arms, or a preset."""

    blades: int = Field(2, ge=1, le=8, description="number of blades N")
    # Lower bounds far below any boomerang (Table 1: radius 5–30 cm, width 1–10 cm, thickness
    # 0.5–10 mm, mass 3–150 g) but above the underflow of the inertias they make: a subnormal mass
    # made the trim divide by an inertia of zero
    radius_m: float = Field(
        0.15, ge=1e-3, le=1.0, description="blade radius R [m]", allow_inf_nan=False
    )
    chord_m: float = Field(
        0.04, ge=1e-4, le=0.3, description="blade chord C [m]", allow_inf_nan=False
    )
    thickness_m: float = Field(
        0.002, ge=1e-5, le=0.03, description="blade thickness [m]", allow_inf_nan=False
    )
    mass_kg: float = Field(0.05, ge=1e-5, le=1.0, description="mass m [kg]", allow_inf_nan=False)
    lift_offset_m: float | None = Field(
        None,
        ge=0.0,
        le=0.15,
        description="R_offset: lift from the mid-chord line [m]; default chord/4",
        allow_inf_nan=False,
    )
    inertia_z_kgm2: float | None = Field(
        None, ge=1e-12, le=1.0, description="I_z about the disc normal [kg m²]", allow_inf_nan=False
    )
    inertia_x_kgm2: float | None = Field(
        None, ge=1e-12, le=1.0, description="I_x = I_y in-plane [kg m²]", allow_inf_nan=False
    )
    pitch_deg: float = Field(
        5.0,
        ge=-20.0,
        le=20.0,
        description="blade pitch, leading edge up [deg]",
        allow_inf_nan=False,
    )
    preset: str | None = Field(
        None,
        description="planform preset (boomsim presets); default: N straight radial blades from "
        "the keys above",
    )
    arms: tuple[Arm, ...] | None = Field(
        None, min_length=1, max_length=8, description="the planform, one table per arm"
    )
    com_m: tuple[float, float] | None = Field(
        None, description="measured centre of mass (x, y) from the reference point [m]"
    )
    inertia_kgm2: (
        tuple[tuple[float, float, float], tuple[float, float, float], tuple[float, float, float]]
        | None
    ) = Field(None, description="inertia tensor about the centre of mass, body axes [kg m²]")
    outline_m: tuple[Ring, ...] | None = Field(
        None,
        max_length=64,
        description="plan outline (x, y) rings [m], the first the outside, the others holes; "
        "for drawings only",
    )
    masses: tuple[AddedMass, ...] | None = Field(
        None,
        max_length=MAX_MASSES,
        description="point masses added to the planform (coins, lead, tip weights)",
    )
    description: str | None = Field(None, max_length=300, description="one line for listings")

    @model_validator(mode="after")
    def _planform(self) -> Boomerang:
        given = self.model_fields_set
        if self.preset is not None:
            names = preset_names()
            if self.preset not in names:
                raise ValueError(
                    f"boomerang.preset = {self.preset!r}: unknown preset "
                    f"(allowed: {', '.join(names)})"
                )
        if self.arms is not None:
            _check_arms(self, given)
        _check_mass_overrides(self)
        _check_outline(self)
        if self.arms is not None or self.preset is not None:
            from boomsim.geometry.boomerang import paper_keys

            derived = paper_keys(self)
            if self.preset is not None:
                _check_preset_keys(self, given, derived)
            for key, value in derived.items():
                if key not in given:
                    self.__dict__[key] = value  # derived, not given: to_dict() leaves it out
        return self

    def derived_keys(self) -> tuple[str, ...]:
        """The keys derived from ``arms`` or ``preset`` (not given in the input)."""
        if self.arms is None and self.preset is None:
            return ()
        return tuple(
            k for k in (*DERIVED_KEYS, "mass_kg", "thickness_m") if k not in self.model_fields_set
        )

    @property
    def offset_m(self) -> float:
        """R_offset [m]: the given value or the quarter chord (the paper's choice)."""
        return self.chord_m / 4.0 if self.lift_offset_m is None else self.lift_offset_m

    @property
    def added_mass_kg(self) -> float:
        """Σ of ``masses`` [kg] (0 without them)."""
        return float(sum(m.mass_kg for m in self.masses or ()))

    @property
    def total_mass_kg(self) -> float:
        """The mass that flies [kg]: ``mass_kg`` (the bare boomerang) plus ``masses``."""
        return self.mass_kg + self.added_mass_kg

    @property
    def iz_kgm2(self) -> float:
        """I_z [kg m²] with the added masses: given, else the planform's (arms or preset), else N
        radial rods: m·R²/3 (:func:`boomsim.geometry.boomerang.boomerang_inertia`)."""
        if self.masses:
            from boomsim.geometry.boomerang import boomerang_inertia

            return boomerang_inertia(self)[0]
        return self._bare_inertia()[0]

    @property
    def ix_kgm2(self) -> float:
        """I_x = I_y [kg m²] with the added masses: given, else the planform's spin average, else
        I_z/2 (thin plate)."""
        if self.masses:
            from boomsim.geometry.boomerang import boomerang_inertia

            return boomerang_inertia(self)[1]
        return self._bare_inertia()[1]

    def _bare_inertia(self) -> tuple[float, float]:
        """``(I_z, I_x)`` [kg m²] of the boomerang without ``masses`` (the paper model's)."""
        planform = self.arms is not None or self.preset is not None
        if self.inertia_z_kgm2 is not None:
            iz = self.inertia_z_kgm2
        elif planform:
            from boomsim.geometry.boomerang import boomerang_inertia

            iz = boomerang_inertia(self, added=False)[0]
        else:
            iz = self.mass_kg * self.radius_m**2 / 3.0
        if self.inertia_x_kgm2 is not None:
            return iz, self.inertia_x_kgm2
        if planform and self.inertia_z_kgm2 is None:
            from boomsim.geometry.boomerang import boomerang_inertia

            return iz, boomerang_inertia(self, added=False)[1]
        return iz, iz / 2.0


def _check_arms(b: Boomerang, given: set[str]) -> None:
    if b.preset is not None:
        raise ValueError("boomerang.arms and boomerang.preset: give one of them, not both")
    clash = [k for k in DERIVED_KEYS if k in given]
    if clash:
        keys = ", ".join(f"boomerang.{k}" for k in clash)
        raise ValueError(
            f"boomerang.arms and {keys}: give the arms or these keys, not both (with arms "
            "the paper model's blades, radius_m, chord_m and pitch_deg follow from the arms)"
        )
    if "mass_kg" not in given:
        raise ValueError("boomerang.mass_kg: required with boomerang.arms (the measured mass)")
    if "thickness_m" not in given:
        raise ValueError("boomerang.thickness_m: required with boomerang.arms")


def _check_preset_keys(b: Boomerang, given: set[str], derived: dict[str, float]) -> None:
    """A preset's paper-model keys follow from its arms, as an arms table's do: one given with
    another value was flown by the paper model and ignored by the 6-DOF model, which flies the
    arms, so it is refused. One given at the preset's own value (the page sends every field, a
    preset's as ``/api/presets`` lists them, without the added masses that move the radius's
    centre) is taken as not given: derived, and left out of ``to_dict`` (so that a study that
    writes the preset's arms out does not meet the arms' clash with these keys)."""
    bare: dict[str, float] | None = None
    for key in DERIVED_KEYS:
        if key not in given or key not in derived:
            continue
        value = float(getattr(b, key))
        if not _close(value, float(derived[key])):
            if bare is None:  # the preset alone: no added masses, no measured centre of mass
                from boomsim.geometry.boomerang import boomerang_planform, planform_keys

                bare = planform_keys(boomerang_planform(b), None)
            if not _close(value, float(bare[key])):
                raise ValueError(
                    f"boomerang.preset and boomerang.{key} = {value:g}: the preset's {key} is "
                    f"{float(derived[key]):.6g}, from its arms; give the preset alone, or its "
                    f"arms (boomsim presets --show {b.preset}) to change them"
                )
        given.discard(key)  # the preset's own value: derived, as if not given


def _close(a: float, b: float) -> bool:
    return math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12)


def _check_outline(b: Boomerang) -> None:
    if b.outline_m is None:
        return
    for i, ring in enumerate(b.outline_m):
        if not all(math.isfinite(v) and abs(v) <= 2.0 for xy in ring for v in xy):
            raise ValueError(f"boomerang.outline_m[{i}]: every x, y finite and in [-2, 2] m")
    from boomsim.geometry.massprops import plate_polygon

    plate_polygon(b.outline_m, "boomerang.outline_m")  # simple rings, holes inside the outside


def _check_mass_overrides(b: Boomerang) -> None:
    if b.com_m is not None and not all(math.isfinite(v) and abs(v) <= 1.0 for v in b.com_m):
        raise ValueError(f"boomerang.com_m = {list(b.com_m)}: each in [-1, 1] m")
    if b.inertia_kgm2 is None:
        return
    if b.inertia_z_kgm2 is not None or b.inertia_x_kgm2 is not None:
        raise ValueError(
            "boomerang.inertia_kgm2 and boomerang.inertia_z_kgm2/inertia_x_kgm2: give the full "
            "tensor or the two moments, not both"
        )
    i = b.inertia_kgm2
    rows = [list(r) for r in i]
    finite = all(math.isfinite(v) and abs(v) <= 1.0 for r in i for v in r)
    symmetric = finite and all(
        abs(i[r][c] - i[c][r]) <= 1e-9 * max(abs(i[r][c]), abs(i[c][r]), 1e-12)
        for r in range(3)
        for c in range(3)
    )
    if not symmetric:
        raise ValueError(
            f"boomerang.inertia_kgm2 = {rows}: a symmetric 3×3 tensor, entries in [-1, 1] kg m²"
        )
    import numpy as np

    eig = np.linalg.eigvalsh(np.array(i, dtype=float))
    # A rigid body's principal moments are positive and obey the triangle inequality.
    if eig[0] <= 0 or eig[2] > (eig[0] + eig[1]) * (1 + 1e-9):
        raise ValueError(
            f"boomerang.inertia_kgm2 = {rows}: not the inertia of a rigid body (principal "
            f"moments {', '.join(f'{e:.3g}' for e in eig)} must be > 0 and each at most the sum "
            "of the other two)"
        )
