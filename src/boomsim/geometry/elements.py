"""Blade elements and mass properties of a planform (:mod:`boomsim.geometry.planform`).

:func:`discretize` cuts each arm into span elements in the body frame, origin at the centre of
mass; :func:`mass_properties` integrates mass, centre of mass and inertia tensor over
element-wise rectangular plates. Frames: ``docs/conventions.md``.
"""

from __future__ import annotations

import functools
import itertools
import math
from dataclasses import dataclass, replace

import numpy as np

from boomsim.geometry.planform import Planform

__all__ = ["ElementGeometry", "MassProperties", "discretize", "mass_properties"]

_MASS_ELEMENTS_PER_ARM = 400


@dataclass(frozen=True)
class ElementGeometry:
    """Blade elements in the body frame, origin at the centre of mass.

    Attributes
    ----------
    r_b : ndarray (n, 3)
        Mid-chord point of each element [m].
    dr : ndarray (n,)
        Span length of each element [m].
    chord : ndarray (n,)
        Chord [m].
    t_b : ndarray (n, 3)
        Unit chordwise vector toward the leading edge (unpitched).
    nrm_b : ndarray (n, 3)
        Unit section normal (the blade's up, unpitched).
    pitch : ndarray (n,)
        Blade pitch [rad], leading edge toward ``+nrm`` positive.
    arm : ndarray (n,) of int
        Index of the arm of each element.
    arm_azimuth_rad : ndarray (n_arms,)
        Azimuth of each arm's reference direction in the body x–y plane [rad] (mirrored for a
        left-handed planform).
    tip_radius_m : float
        Largest in-plane distance of an element's outer end from the centre of mass [m] (the
        disc radius used by the induced-inflow option).
    spin_sign : float
        +1 for a right-handed planform (spins about +z), −1 for a left-handed one.
    """

    r_b: np.ndarray
    dr: np.ndarray
    chord: np.ndarray
    t_b: np.ndarray
    nrm_b: np.ndarray
    pitch: np.ndarray
    arm: np.ndarray
    arm_azimuth_rad: np.ndarray
    tip_radius_m: float
    spin_sign: float

    @property
    def n_elements(self) -> int:
        """Total number of elements."""
        return int(self.dr.size)


@dataclass(frozen=True)
class MassProperties:
    """Mass, centre of mass and inertia tensor.

    Attributes
    ----------
    mass_kg : float
        Total mass [kg].
    com_b : ndarray (3,)
        Centre of mass relative to the planform's reference point, body axes [m].
    inertia_b : ndarray (3, 3)
        Inertia tensor about the centre of mass, body axes [kg·m²].
    """

    mass_kg: float
    com_b: np.ndarray
    inertia_b: np.ndarray

    @property
    def principal_moments(self) -> np.ndarray:
        """Principal moments of inertia, ascending [kg·m²]."""
        return np.linalg.eigvalsh(self.inertia_b)

    def spin_averaged(self) -> MassProperties:
        """The inertia averaged over a spin about ``z``: ``I_x = I_y = (I_xx + I_yy)/2``.

        The in-plane products of inertia vanish; ``I_zz`` and the ``xz``/``yz`` products (which
        average to zero over a revolution) are replaced by ``I_zz`` and 0. This is the disc
        inertia of the paper's Eqs 25–27 and keeps a two-bladed straight stick (whose
        ``I_xx = m·C²/12`` is tiny) from its quasi-steady feathering divergence (``docs/bet.md``).
        """
        i = self.inertia_b
        transverse = 0.5 * (i[0, 0] + i[1, 1])
        return MassProperties(
            mass_kg=self.mass_kg,
            com_b=self.com_b.copy(),
            inertia_b=np.diag([transverse, transverse, i[2, 2]]),
        )


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


PLACEMENTS = ("midpoint", "gauss")


def _span_rule(n: int, placement: str) -> tuple[np.ndarray, np.ndarray]:
    """Stations and weights on the unit span [0, 1]: midpoint rule or Gauss–Legendre."""
    if placement == "midpoint":
        return (np.arange(n) + 0.5) / n, np.full(n, 1.0 / n)
    if placement == "gauss":
        x, w = np.polynomial.legendre.leggauss(n)
        return 0.5 * (x + 1.0), 0.5 * w
    raise ValueError(f"placement = {placement!r}: allowed {', '.join(PLACEMENTS)}")


def _raw_elements(planform: Planform, n: int, placement: str = "midpoint") -> dict[str, np.ndarray]:
    """Elements relative to the reference point (before the shift to the centre of mass)."""
    if int(n) != n or n < 1:
        raise ValueError(f"n_elements_per_arm must be a positive integer, got {n!r}")
    z = np.array([0.0, 0.0, 1.0])
    handed = -1.0 if planform.handedness == "left" else 1.0
    keys = ("r", "dr", "chord", "t", "nrm", "pitch", "arm", "p", "tip")
    out: dict[str, list] = {k: [] for k in keys}
    azimuths = []
    s_frac, weights = _span_rule(int(n), placement)
    for index, arm in enumerate(planform.effective_arms()):
        a = math.radians(arm.azimuth_deg)
        sweep = math.radians(arm.sweep_deg)  # with `lead` mirrored, the tip still trails the spin
        cone = math.radians(arm.dihedral_deg)
        azimuths.append(a)
        b = np.array([math.cos(a), math.sin(a), 0.0])
        lead = handed * np.cross(z, b)
        d = math.cos(cone) * (math.cos(sweep) * b - math.sin(sweep) * lead) + math.sin(cone) * z
        nrm = _unit(z - (z[0] * d[0] + z[1] * d[1] + z[2] * d[2]) * d)  # no BLAS (docs/testing.md)
        t = handed * np.cross(nrm, d)
        root = np.array([arm.root_offset_m[0], arm.root_offset_m[1], 0.0])
        s = s_frac * arm.length_m
        out["r"].append(root + s[:, None] * d)
        out["dr"].append(weights * arm.length_m)
        tip_chord = arm.root_chord_m if arm.tip_chord_m is None else arm.tip_chord_m
        out["chord"].append(arm.root_chord_m + (tip_chord - arm.root_chord_m) * s_frac)
        out["t"].append(np.tile(t, (n, 1)))
        out["nrm"].append(np.tile(nrm, (n, 1)))
        tip_pitch = arm.root_pitch_deg if arm.tip_pitch_deg is None else arm.tip_pitch_deg
        pitch_deg = arm.root_pitch_deg + (tip_pitch - arm.root_pitch_deg) * s_frac
        out["pitch"].append(np.radians(pitch_deg))
        out["arm"].append(np.full(n, index, dtype=np.int64))
        out["p"].append(np.tile(d, (n, 1)))
        out["tip"].append(np.tile(root + arm.length_m * d, (n, 1)))
    result = {k: np.concatenate(v) for k, v in out.items()}
    result["arm_azimuth_rad"] = np.array(azimuths)
    return result


def _density(planform: Planform, raw: dict[str, np.ndarray]) -> float:
    if planform.material_density_kgpm3 is not None:
        return float(planform.material_density_kgpm3)
    volume = float(np.sum(raw["chord"] * raw["dr"])) * planform.thickness_m
    assert planform.mass_kg is not None  # Planform checks that one of the two is given
    return float(planform.mass_kg) / volume


def _mass_from_raw(planform: Planform, raw: dict[str, np.ndarray]) -> MassProperties:
    h = planform.thickness_m
    dm = _density(planform, raw) * h * raw["chord"] * raw["dr"]
    mass = float(np.sum(dm))
    com = np.sum(dm[:, None] * raw["r"], axis=0) / mass
    rel = raw["r"] - com
    span = raw["p"]
    pitch = raw["pitch"]
    chordwise = np.cos(pitch)[:, None] * raw["t"] + np.sin(pitch)[:, None] * raw["nrm"]
    normal = np.cross(span, chordwise)
    ds, c = raw["dr"], raw["chord"]
    w = dm / 12.0
    inertia = (
        np.einsum("i,ij,ik->jk", w * (c * c + h * h), span, span)
        + np.einsum("i,ij,ik->jk", w * (ds * ds + h * h), chordwise, chordwise)
        + np.einsum("i,ij,ik->jk", w * (ds * ds + c * c), normal, normal)
        + np.sum(dm * np.einsum("ij,ij->i", rel, rel)) * np.eye(3)
        - np.einsum("i,ij,ik->jk", dm, rel, rel)
    )
    inertia = 0.5 * (inertia + inertia.T)
    return MassProperties(mass_kg=mass, com_b=com, inertia_b=inertia)


def mass_properties(
    planform: Planform, n_elements_per_arm: int = _MASS_ELEMENTS_PER_ARM
) -> MassProperties:
    """Mass, centre of mass and inertia tensor of a planform.

    Integrates over element-wise rectangular plates (span ``dr`` × chord × thickness, each turned
    by its local pitch): thin-plate terms plus the thickness term ``dm·h²/12``, and the parallel-
    axis term of each element about the centre of mass.

    Parameters
    ----------
    planform : Planform
    n_elements_per_arm : int
        Elements per arm for the integration (default 400; error ∝ 1/n²).

    Returns
    -------
    MassProperties
        Mass [kg], centre of mass relative to the reference point [m, body], inertia about the
        centre of mass [kg·m², body].
    """
    cached = _cached_mass(planform, int(n_elements_per_arm))
    return MassProperties(cached.mass_kg, cached.com_b.copy(), cached.inertia_b.copy())


@functools.lru_cache(maxsize=64)
def _cached_mass(planform: Planform, n_elements_per_arm: int) -> MassProperties:
    return _mass_from_raw(planform, _raw_elements(planform, n_elements_per_arm))


def discretize(
    planform: Planform,
    n_elements_per_arm: int = 20,
    placement: str = "midpoint",
    com_b: np.ndarray | None = None,
) -> ElementGeometry:
    """Blade elements of a planform in the body frame, origin at the centre of mass.

    ``placement = "midpoint"``: each arm is cut into ``n_elements_per_arm`` equal span intervals
    and each element sits at the midpoint of its interval (midpoint rule for the span
    integrals). ``"gauss"``: the elements sit at the Gauss–Legendre stations of the arm and
    ``dr`` is the station's weight times the arm length (exact for span integrands that are
    polynomials of degree ``2n − 1``; docs/bet.md). The centre of mass is that of
    :func:`mass_properties` at its default resolution, so that geometry and mass properties share
    one origin whatever the discretisation is.

    Parameters
    ----------
    planform : Planform
    n_elements_per_arm : int
        Number of elements per arm (default 20).
    placement : {"midpoint", "gauss"}
        Span rule (default "midpoint").
    com_b : ndarray (3,), optional
        The centre of mass relative to the reference point [m, body] when it is known better
        than the strips give it (an outline's exact centroid, a measured balance point).

    Returns
    -------
    ElementGeometry
    """
    com_key = None if com_b is None else tuple(float(c) for c in np.asarray(com_b, dtype=float))
    g = _cached_geometry(planform, int(n_elements_per_arm), placement, com_key)
    return replace(g, **{k: getattr(g, k).copy() for k in _ARRAYS})


_ARRAYS = ("r_b", "dr", "chord", "t_b", "nrm_b", "pitch", "arm", "arm_azimuth_rad")


@functools.lru_cache(maxsize=64)
def _cached_geometry(
    planform: Planform,
    n_elements_per_arm: int,
    placement: str,
    com_key: tuple[float, float, float] | None,
):
    """:func:`discretize`, computed once per planform (studies fly one planform many times)."""
    raw = _raw_elements(planform, n_elements_per_arm, placement)
    com = mass_properties(planform).com_b if com_key is None else np.array(com_key)
    scale = max(arm.length_m for arm in planform.arms)
    com = np.where(np.abs(com) < 1e-12 * scale, 0.0, com)  # exact zero for symmetric planforms
    r_b = raw["r"] - com
    outer = raw["tip"] - com
    tip_radius = float(np.max(np.hypot(outer[:, 0], outer[:, 1])))
    return ElementGeometry(
        r_b=np.ascontiguousarray(r_b),
        dr=raw["dr"].copy(),
        chord=raw["chord"].copy(),
        t_b=np.ascontiguousarray(raw["t"]),
        nrm_b=np.ascontiguousarray(raw["nrm"]),
        pitch=raw["pitch"].copy(),
        arm=raw["arm"].copy(),
        arm_azimuth_rad=raw["arm_azimuth_rad"],
        tip_radius_m=tip_radius,
        spin_sign=-1.0 if planform.handedness == "left" else 1.0,
    )


def arm_edges(
    r: np.ndarray, t: np.ndarray, nrm: np.ndarray, chord: np.ndarray, dr: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """One arm's leading and trailing edge through its strips (the elements' mid-chord points
    ``r``, chordwise ``t`` and normal ``nrm`` unit vectors, chords and span lengths, root to
    tip), each from the root's end of the first strip to the tip's end of the last, in the frame
    of ``r``."""
    half = 0.5 * dr[:, None] * np.cross(t, nrm)  # t = nrm × d  ⇒  d = t × nrm
    lead, trail = r + 0.5 * chord[:, None] * t, r - 0.5 * chord[:, None] * t
    return (
        np.vstack([lead[0] - half[0], lead, lead[-1] + half[-1]]),
        np.vstack([trail[0] - half[0], trail, trail[-1] + half[-1]]),
    )


#: Overlap of two arms, as a share of the smaller one's area, past which the layout is said
#: to count plate twice (arms that meet at a hub overlap by a few per cent near their roots).
ARM_OVERLAP_SHARE = 0.25


@functools.lru_cache(maxsize=64)
def arm_layout_faults(planform: Planform) -> tuple[str, ...]:
    """What is wrong with how a planform's arms lie, as sentences (empty when nothing is).

    * arms that do not make one piece of plate (an arm moved off the others by its
      ``root_offset_m``): each flies, and a template cannot be cut;
    * two arms that overlap over more than :data:`ARM_OVERLAP_SHARE` of the smaller one (two
      arms at one azimuth): the overlap counts twice in the lift, and in the mass properties
      unless they are given.

    The arms' shapes are their strips seen from the top (flattened: coning and pitch left out).
    Found by a new user's trial: such layouts flew without a word, and only ``planform export``
    refused them.
    """
    from shapely.geometry import Polygon
    from shapely.ops import unary_union

    g = _cached_geometry(planform, 20, "midpoint", None)
    shapes = []
    for index in range(planform.n_arms):
        sel = g.arm == index
        lead, trail = arm_edges(g.r_b[sel], g.t_b[sel], g.nrm_b[sel], g.chord[sel], g.dr[sel])
        shape = Polygon(np.vstack([lead, trail[::-1]])[:, :2])
        shapes.append(shape if shape.is_valid else shape.buffer(0))
    faults = []
    for i, j in itertools.combinations(range(len(shapes)), 2):
        share = shapes[i].intersection(shapes[j]).area / min(shapes[i].area, shapes[j].area)
        if share > ARM_OVERLAP_SHARE:
            faults.append(
                f"boomerang.arms[{i}] and boomerang.arms[{j}] overlap over {share:.0%} of the "
                "smaller one: the overlap counts twice in the lift (and in the mass properties "
                "unless they are given); give the arms different azimuth_deg or root_offset_m"
            )
    pieces = unary_union(shapes)
    if pieces.geom_type != "Polygon":
        main = max(getattr(pieces, "geoms", [pieces]), key=lambda p: p.area)
        # an arm lies in the largest piece or apart from it; arms that touch it at a corner
        # only are apart as well (their union had no common area: a review's crash)
        apart = [k for k, s in enumerate(shapes) if s.intersection(main).area < 0.5 * s.area]
        if apart:
            gap = min(shapes[k].distance(main) for k in apart)
            off = gap > 1e-9  # a nanometre: the strips' corners are rounded to about 1e-17 m
            where = f"{gap * 1000:.3g} mm from the others" if off else "the others at a point"
            names = ", ".join(f"boomerang.arms[{k}]" for k in apart)
            verb = ("lies" if off else "touches") if len(apart) == 1 else (
                "lie" if off else "touch")  # fmt: skip
            faults.append(
                f"the arms do not make one piece of plate: {names} {verb} {where} (move "
                "root_offset_m so that they meet; planform export refuses such a layout)"
            )
    return tuple(faults)
