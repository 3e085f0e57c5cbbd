"""Section constants for the flight models: Cl0±, Clα±, Cd0±, k0 and kα (docs/conventions.md).

With ``Cl_f`` the forward polar, ``Cl_m`` the reversed (mirrored) polar, both up-positive, and
the blade pitch ``p`` (leading edge up):

``Cl0+ = Cl_f(p)``, ``Clα+ = Cl_f'(p)``, ``Cl0− = Cl_m(−p)``, ``Clα− = Cl_m'(−p)``,
``Cd0+ = Cd_f(p)``, ``Cd0− = Cd_m(−p)``, ``k0 = Cl0−/Cl0+``, ``kα = Clα−/Clα+``.

Slopes and values are the least-squares line through the polar at ``±p + (−2, −1, 0, 1, 2)°``
(for thin-airfoil theory this is exact: 2π); XFOIL may drop unconverged angles, and at least three
of the five are needed.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from boomsim.airfoil._errors import AirfoilInputError, XfoilError
from boomsim.airfoil.lookup import get_section
from boomsim.airfoil.published import POLAR_PRESETS, polar_preset_file
from boomsim.airfoil.section import Section
from boomsim.airfoil.sources import compute_polar

__all__ = [
    "AIR_DENSITY_KGPM3",
    "AIR_VISCOSITY_PAS",
    "PITCH_RANGE_DEG",
    "TYPICAL_CHORD_M",
    "TYPICAL_SPEED_MPS",
    "SectionConstants",
    "reynolds_number",
    "section_constants",
]

#: Chord [m] and speed [m/s] of the paper's typical blade (Table 1), for the default Re.
TYPICAL_CHORD_M = 0.04
TYPICAL_SPEED_MPS = 20.0
#: Air density [kg/m³] and dynamic viscosity [Pa·s]; ν = μ/ρ = 1.5e-5 m²/s.
AIR_DENSITY_KGPM3 = 1.225
AIR_VISCOSITY_PAS = 1.8375e-5
#: Allowed blade pitch [deg]: the slope fit uses ±2° around ±p and must stay attached.
PITCH_RANGE_DEG = (-15.0, 15.0)
_FIT_OFFSETS_DEG = np.array([-2.0, -1.0, 0.0, 1.0, 2.0])


@dataclass(frozen=True)
class SectionConstants:
    """Disk-normal section constants (docs/conventions.md, "Reversal ratios").

    Attributes
    ----------
    cl0_plus, cl0_minus : float
        Lift coefficient at zero disc incidence in LE and TE flow [-].
    cla_plus_per_rad, cla_minus_per_rad : float
        Lift slopes [1/rad].
    cd0_plus, cd0_minus : float
        Drag coefficients at zero disc incidence [-].
    k0 : float or None
        ``cl0_minus/cl0_plus``; ``None`` when ``cl0_plus`` is 0.
    k_alpha : float
        ``cla_minus_per_rad/cla_plus_per_rad``.
    re : float
        Chord Reynolds number used [-].
    source : str
        Polar source.
    pitch_rad : float
        Blade pitch [rad].
    """

    cl0_plus: float
    cl0_minus: float
    cla_plus_per_rad: float
    cla_minus_per_rad: float
    cd0_plus: float
    cd0_minus: float
    k0: float | None
    k_alpha: float
    re: float
    source: str
    pitch_rad: float = 0.0

    def to_dict(self) -> dict[str, Any]:
        """The ten public keys (without ``pitch_rad``), JSON-ready."""
        d = asdict(self)
        d.pop("pitch_rad")
        return d


def reynolds_number(
    chord_m: float = TYPICAL_CHORD_M,
    speed_mps: float = TYPICAL_SPEED_MPS,
    viscosity_pas: float = AIR_VISCOSITY_PAS,
    density_kgpm3: float = AIR_DENSITY_KGPM3,
) -> float:
    """Chord Reynolds number ``ρ·V·C/μ`` [-] (5.33e4 for the defaults).

    Parameters
    ----------
    chord_m : float
        Chord [m], > 0.
    speed_mps : float
        Air speed over the section [m/s], > 0.
    viscosity_pas : float
        Dynamic viscosity [Pa·s], > 0.
    density_kgpm3 : float
        Density [kg/m³], > 0.
    """
    for name, v in (
        ("chord_m", chord_m),
        ("speed_mps", speed_mps),
        ("viscosity_pas", viscosity_pas),
        ("density_kgpm3", density_kgpm3),
    ):
        if not (np.isfinite(v) and v > 0.0):
            raise AirfoilInputError(f"{name}: {v!r} must be a positive finite number")
    return float(density_kgpm3 * speed_mps * chord_m / viscosity_pas)


def _line(polar_alpha: np.ndarray, cl: np.ndarray, at_deg: float) -> tuple[float, float]:
    """Value at ``at_deg`` and slope [1/rad] of the least-squares line through (alpha, cl)."""
    slope_deg, intercept = np.polyfit(polar_alpha - at_deg, cl, 1)
    return float(intercept), float(np.rad2deg(slope_deg))


def section_constants(
    section: Section | str | Path = "standard",
    source: str | Path = "thin",
    re: float | None = None,
    chord_m: float = TYPICAL_CHORD_M,
    speed_mps: float = TYPICAL_SPEED_MPS,
    viscosity_pas: float = AIR_VISCOSITY_PAS,
    density_kgpm3: float = AIR_DENSITY_KGPM3,
    pitch_deg: float = 5.0,
    **options: Any,
) -> SectionConstants:
    """Cl0±, Clα±, Cd0±, k0 and kα of a section at a blade pitch.

    Parameters
    ----------
    section : Section, str or Path
        Section, preset name or ``.dat`` file.
    source : str or Path
        ``"thin"``, ``"neuralfoil"``, ``"xfoil"`` or a polar CSV (see :func:`compute_polar`).
    re : float, optional
        Chord Reynolds number [-]; from ``chord_m``, ``speed_mps``, ``viscosity_pas`` and
        ``density_kgpm3`` when omitted.
    chord_m, speed_mps, viscosity_pas, density_kgpm3 : float
        Chord [m], speed [m/s], dynamic viscosity [Pa·s], density [kg/m³] for the default Re.
    pitch_deg : float
        Blade pitch ``p`` [deg], leading edge up, in [−15, 15].
    **options
        Passed to :func:`~boomsim.airfoil.compute_polar`.

    Returns
    -------
    SectionConstants
    """
    if not (np.isfinite(pitch_deg) and PITCH_RANGE_DEG[0] <= pitch_deg <= PITCH_RANGE_DEG[1]):
        raise AirfoilInputError(
            f"pitch_deg: {pitch_deg!r} is outside [{PITCH_RANGE_DEG[0]:g}, {PITCH_RANGE_DEG[1]:g}]"
        )
    if re is None:
        re = reynolds_number(chord_m, speed_mps, viscosity_pas, density_kgpm3)
    if not isinstance(section, Section) and str(section) in POLAR_PRESETS:
        section, source = _polar_preset_source(str(section), source)
    sec = section if isinstance(section, Section) else get_section(section)
    p = float(pitch_deg)
    fwd = compute_polar(sec, source, re, p + _FIT_OFFSETS_DEG, "forward", **options)
    rev = compute_polar(sec, source, re, -p + _FIT_OFFSETS_DEG, "reversed", **options)
    for pol in (fwd, rev):
        if pol.alpha_deg.size < 3:
            raise XfoilError(
                f"{pol.source}: only {pol.alpha_deg.size} of 5 angles converged in {pol.flow} "
                f"flow around {p if pol.flow == 'forward' else -p:g} deg; cannot fit a slope"
            )
    cl0p, clap = _line(fwd.alpha_deg, fwd.cl, p)
    cl0m, clam = _line(rev.alpha_deg, rev.cl, -p)
    cd0p = float(np.interp(p, fwd.alpha_deg, fwd.cd))
    cd0m = float(np.interp(-p, rev.alpha_deg, rev.cd))
    if str(source) == "thin":  # exact values, free of fitting round-off
        cl0p, cl0m = float(fwd.cl[2]), float(rev.cl[2])
        clap = clam = 2.0 * np.pi
    k0 = None if cl0p == 0.0 else cl0m / cl0p
    return SectionConstants(
        cl0_plus=cl0p,
        cl0_minus=cl0m,
        cla_plus_per_rad=clap,
        cla_minus_per_rad=clam,
        cd0_plus=cd0p,
        cd0_minus=cd0m,
        k0=k0,
        k_alpha=clam / clap,
        re=float(re),
        source=str(fwd.source) if str(source) != "thin" else "thin",
        pitch_rad=float(np.deg2rad(p)),
    )


def _polar_preset_source(name: str, source: str | Path) -> tuple[Section, str]:
    """A polar preset's constants come from its shipped table, which holds both flows (so the
    section returned, the standard one, is never analysed); a computed source is refused."""
    table = str(polar_preset_file(name))
    if str(source) not in ("thin", table):
        raise AirfoilInputError(
            f"source: {str(source)!r} cannot analyse section {name!r}, a polar preset known by "
            "its published polars only (leave --source out to use its table)"
        )
    return get_section("standard"), table
