"""Friendly layer of the 6-DOF blade-element model: config → planform, section, params → Flight.

Choices (docs/model.md):

* **Planform**: ``boomerang.arms`` or ``boomerang.preset`` if given, else ``boomerang.blades``
  straight radial blades of ``radius_m`` and ``chord_m`` (mid-chord line through the centre,
  pitch ``pitch_deg``) — for two blades the paper's straight stick. Mass properties: the
  planform's, with the measured ``com_m``, ``inertia_kgm2`` or ``inertia_z_kgm2``/
  ``inertia_x_kgm2`` in their place where given
  (:func:`boomsim.geometry.boomerang.boomerang_mass`).
* **Section**: ``section.mode = "auto"`` or ``"polars"`` uses the 360° forward and reversed
  polars of ``section.name`` (default the shipped standard-section table) at the launch Reynolds
  number, and each arm's own ``section`` where it gives one
  (:mod:`boomsim.models.bet.sections`); ``"constants"`` uses ``cl0_plus``,
  ``cla_plus_per_rad``, ``k0``, ``k_alpha``, ``cd0`` as a linear section (the paper's
  small-angle flow; the blade pitch is then in ``cl0_plus``).
* **Left-handed** throws are the mirror image of the right-handed twin (``y → −y``).
* ``model.trim`` and ``model.pitching_moment_scale`` belong to the paper model and are ignored.
"""

from __future__ import annotations

import math
import threading
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from boomsim.config import Config, ConfigError
from boomsim.flight import Flight
from boomsim.geometry.elements import MassProperties, arm_layout_faults, discretize
from boomsim.geometry.planform import Arm, Planform
from boomsim.models import common
from boomsim.models.bet import dynamics as dyn
from boomsim.models.bet import kernel as kb
from boomsim.models.bet import params as prm
from boomsim.models.bet.sections import kernel_section
from boomsim.models.bet.series import SERIES_ROWS, flight_series

__all__ = [
    "AveragingComparison",
    "blade_element_loads",
    "compare_averaging",
    "initial_state_of",
    "mass_properties_of",
    "params_of",
    "planform_of",
    "simulate_bet",
]

#: End reason of each terminal event of the kernel (``kernel.EVENT_NAMES``).
EVENT_REASONS = {
    i: {"ground": "ground", "min_speed": "speed_too_low"}.get(name, name)
    for i, name in enumerate(kb.EVENT_NAMES)
}

MESSAGES = {
    **common.MESSAGES,
    "ground": "The boomerang hit the ground before it came back.",
    "speed_too_low": "The speed fell below the minimum before it came back.",
    "upside_down": "The disc turned upside down.",
}

#: Columns of ``Flight.state`` (the kernel's state vector).
STATE_COLUMNS = tuple(
    "x_m y_m z_m vx_mps vy_mps vz_mps q0 q1 q2 q3 p_radps q_radps r_radps turn_rad".split()
)


def planform_of(config: Config) -> Planform:
    """The right-handed planform a config describes (arms, preset, or radial blades)."""
    from boomsim.geometry.boomerang import boomerang_planform

    b = config.boomerang
    planform = boomerang_planform(b)
    if planform is not None:
        return planform
    arms = tuple(
        Arm(
            length_m=b.radius_m,
            root_chord_m=b.chord_m,
            root_pitch_deg=b.pitch_deg,
            azimuth_deg=360.0 * i / b.blades,
        )
        for i in range(b.blades)
    )
    return Planform(arms=arms, thickness_m=b.thickness_m, mass_kg=b.mass_kg)


def _mass(config: Config, planform: Planform) -> MassProperties:
    from boomsim.geometry.boomerang import boomerang_mass

    return boomerang_mass(config.boomerang, planform)


def mass_properties_of(config: Config) -> MassProperties:
    """Mass and inertia tensor the 6-DOF model flies for ``config`` (about the centre of mass,
    body frame)."""
    return _mass(config, planform_of(config))


def params_of(config: Config):
    """The kernel's :class:`~boomsim.models.bet.layout.Params` for ``config`` (as it flies).

    Its arrays are the caller's own copies: the flights share the cached ones
    (``_PARAMS_CACHE``), which nothing may write."""
    params = _params(config)[0]
    return params._replace(
        **{k: v.copy() for k, v in params._asdict().items() if isinstance(v, np.ndarray)}
    )


def initial_state_of(config: Config) -> np.ndarray:
    """The 6-DOF release state of ``config``'s throw (right-handed twin; docs/bet.md)."""
    return _initial_state(config)


class _IdentityCache:
    """The last ``size`` values built, by a key that holds ids of objects: each entry keeps those
    objects (``held``), so that their ids cannot be reused while it lives, and a hit must find
    the very same objects. Shared by the study engine's worker threads (insertion and eviction
    under a lock; a read is one dict look-up)."""

    def __init__(self, size: int) -> None:
        self.size = size
        self._entries: dict[tuple, tuple[tuple, Any]] = {}
        self._lock = threading.Lock()

    def __len__(self) -> int:
        return len(self._entries)

    def clear(self) -> None:
        with self._lock:
            self._entries.clear()

    def get(self, key: tuple, held: tuple, build: Callable[[], Any]) -> Any:
        hit = self._entries.get(key)
        if hit is not None and all(a is b for a, b in zip(hit[0], held, strict=True)):
            return hit[1]
        value = build()
        with self._lock:
            while len(self._entries) >= self.size:
                self._entries.pop(next(iter(self._entries)))
            self._entries[key] = (held, value)
        return value


#: The last few planforms' mass properties and elements, by the identity of the config's
#: ``boomerang`` node: a study of throws shares one node between its cases
#: (:func:`boomsim.config.override`), and the planform's polygon moments and Gauss stations cost
#: more than the rest of a flight's set-up.
_GEOMETRY_CACHE_SIZE = 8
_GEOMETRY_CACHE = _IdentityCache(_GEOMETRY_CACHE_SIZE)


def _geometry(config: Config, n_elements: int | None):
    placement = config.model.element_placement if n_elements is None else "midpoint"
    n = n_elements or config.model.elements_per_blade

    def build() -> tuple[MassProperties, Any]:
        planform = planform_of(config)
        mass = _mass(config, planform)
        geometry = discretize(planform, n, placement, mass.com_b)
        for value in vars(geometry).values():  # shared between flights: never written
            if isinstance(value, np.ndarray):
                value.flags.writeable = False
        return mass, geometry

    key = (id(config.boomerang), placement, n)
    return _GEOMETRY_CACHE.get(key, (config.boomerang,), build)


#: The last few packed kernel parameters, by the identity of what they are packed from (the
#: cached geometry and mass, the section objects) and the value of the rest (air, wind,
#: options): a study of throws packs one set again and again, since the shipped standard
#: section's tables over Reynolds number are one object (docs/bet.md, "The study fast path").
#: The kernel reads a ``Params`` and writes only its scratch, which every flight replaces with its
#: own (``params.with_scratch``), so the flights of a study share one, on any thread.
_PARAMS_CACHE_SIZE = 8
_PARAMS_CACHE = _IdentityCache(_PARAMS_CACHE_SIZE)


def _section_key(section) -> tuple:
    """The cache key of a kernel section: a linear section by value, tables by identity."""
    if isinstance(section, prm.LinearSection):
        return ("linear", section)
    parts = section if isinstance(section, tuple) else (section,)
    return ("tables", *(id(s) for s in parts))


def _packed(mass, geometry, section, air, wind, options) -> kb.Params:
    """:func:`~boomsim.models.bet.params.pack_params`, the last few kept (``_PARAMS_CACHE``)."""
    # the wind's zeros by their sign as well (0.0 == -0.0, but the mirrored twin's is -0.0)
    signs = tuple(math.copysign(1.0, v) for v in (*wind.constant_e, *wind.reference_e))
    key = (id(mass), id(geometry), _section_key(section), air, wind, signs, options)
    return _PARAMS_CACHE.get(
        key,
        (mass, geometry, section),
        lambda: prm.pack_params(geometry, mass, section, air, wind, options),
    )


def _params(config: Config, n_elements: int | None = None):
    mass, geometry = _geometry(config, n_elements)
    section, cl0 = kernel_section(config, geometry)
    air = config.air
    # the right-handed twin flies in the mirrored wind
    wind_sign = np.array([1.0, common.handedness_sign(config.throw), 1.0])
    wind = prm.Wind(
        constant_e=tuple(np.array(air.wind_mps) * wind_sign),
        reference_e=tuple(np.array(air.wind_profile_mps) * wind_sign),
        reference_height_m=air.wind_reference_height_m,
        exponent=air.wind_profile_exponent,
    )
    options = prm.BetOptions(
        induced_inflow=config.model.induced_inflow,
        inflow_gradient=config.model.inflow_gradient,
        finite_span=config.model.finite_span,
        spanwise_couple=config.model.spanwise_couple,
        span_loading=config.model.span_loading,
        induced_angle=config.model.induced_angle,
        rotational_stall=config.model.rotational_stall,
        inflow_solver=config.model.inflow_solver,
        separation_lag_chords=_lag_chords(config),
    )
    kernel_air = prm.Air(
        density_kgpm3=air.density_kgpm3,
        gravity_mps2=air.gravity_mps2,
        viscosity_pas=air.viscosity_pas,
    )
    return _packed(mass, geometry, section, kernel_air, wind, options), geometry, cl0


def _lag_chords(config: Config) -> float:
    """``A`` of dynamic stall's separation lag ``τ = A·c/U`` (0: the static tables)."""
    model = config.model
    if model.dynamic_stall == "none":
        return 0.0
    if config.section.mode == "constants":
        raise ConfigError(
            f"model.dynamic_stall = {model.dynamic_stall!r} needs the section's polars, not its "
            "linear constants: set section.mode = 'auto' or 'polars', or model.dynamic_stall = "
            "'none'"
        )
    return float(model.separation_lag_chords)


def _initial_state(config: Config) -> np.ndarray:
    throw = config.throw
    heading = common.right_handed_heading(throw)
    try:
        return dyn.initial_state(
            throw.speed_mps,
            throw.spin_radps,
            throw.theta_rad,
            heading,
            throw.release_height_m,
            elevation_rad=math.radians(throw.elevation_deg),
            disc_aoa_rad=math.radians(throw.disc_aoa_deg),
        )
    except ValueError as exc:
        raise ConfigError(
            f"throw.disc_aoa_deg = {throw.disc_aoa_deg:g} with throw.launch_angle_deg = "
            f"{throw.launch_angle_deg:g} and throw.elevation_deg = {throw.elevation_deg:g}: {exc}"
        ) from None


def _series(
    config: Config, t: np.ndarray, y: np.ndarray, tip_radius: float, params: kb.Params
) -> dict:
    """Derived series in the throw frame from the right-handed twin's states (compiled:
    :func:`boomsim.models.bet.series.flight_series`; :func:`_series_numpy` is its oracle)."""
    throw = config.throw
    sign = common.handedness_sign(throw)
    out = flight_series(y, params, throw.heading_rad * sign, sign, tip_radius)
    rows = dict(zip(SERIES_ROWS, out, strict=True))
    return {"t_s": t, "x_m": rows.pop("x_m"), "y_m": rows.pop("y_m"), "z_m": y[:, 2], **rows}


def _series_numpy(
    config: Config, t: np.ndarray, y: np.ndarray, tip_radius: float, params: kb.Params
) -> dict:
    """:func:`_series` in numpy array operations (the compiled pass's oracle)."""
    throw = config.throw
    sign = common.handedness_sign(throw)
    heading0 = throw.heading_rad * sign
    c, s = math.cos(heading0), math.sin(heading0)
    q = y[:, 6:10]
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    q0, q1, q2, q3 = q.T
    n_e = np.column_stack(
        [2 * (q1 * q3 + q0 * q2), 2 * (q2 * q3 - q0 * q1), 1 - 2 * (q1 * q1 + q2 * q2)]
    )
    wind = kb.wind_e_many(np.ascontiguousarray(y[:, 2]), params)  # the flight's own wind
    v_air = y[:, 3:6] - wind
    speed_air = np.linalg.norm(v_air, axis=1)
    spin = y[:, 12]
    heading = heading0 + y[:, 13]
    phi = np.arctan2(-n_e[:, 0], n_e[:, 1])
    x_t, y_t = common.throw_frame(y[:, 0], y[:, 1], c, s, sign)
    return {
        "t_s": t,
        "x_m": x_t,
        "y_m": y_t,
        "z_m": y[:, 2],
        "speed_mps": np.linalg.norm(y[:, 3:6], axis=1),
        "spin_hz": spin / (2 * math.pi),
        "chi": tip_radius * np.abs(spin) / np.maximum(speed_air, 1e-9),
        "theta_deg": np.degrees(np.arccos(np.clip(n_e[:, 2], -1.0, 1.0))),
        "phi_deg": sign * np.degrees(np.unwrap(phi)),
        "heading_deg": sign * np.degrees(heading),
        "misalignment_deg": sign * np.degrees(common.wrap_angle(heading - phi)),
    }


#: The arms' layout faults of the last few ``boomerang`` nodes, by identity (a study's throws
#: share one node: the shapes are unioned once).
_FAULTS_CACHE = _IdentityCache(_GEOMETRY_CACHE_SIZE)


def _layout_faults(config: Config) -> tuple[str, ...]:
    """:func:`~boomsim.geometry.elements.arm_layout_faults` of the config's planform."""
    return _FAULTS_CACHE.get(
        (id(config.boomerang),),
        (config.boomerang,),
        lambda: arm_layout_faults(planform_of(config)),
    )


def _ignored_inputs(config: Config) -> list[str]:
    """Warnings for keys this config sets that its 6-DOF flight does not use."""
    model = config.model
    found = []
    if model.dynamic_stall == "none" and common.changed(model, "separation_lag_chords"):
        found.append(
            f"model.separation_lag_chords = {model.separation_lag_chords:g} is not used with "
            "model.dynamic_stall = 'none' (set model.dynamic_stall = 'separation-lag')"
        )
    unflown = common.unflown_section(config)
    if unflown is not None:
        found.append(unflown)
    return found


def simulate_bet(config: Config) -> Flight:
    """Fly ``config`` with the 6-DOF blade-element model."""
    ignored = _ignored_inputs(config)
    for text in ignored:
        warnings.warn(text, common.IgnoredInputWarning, stacklevel=3)
    faults = _layout_faults(config)
    for text in faults:
        warnings.warn(text, common.PlanformWarning, stacklevel=3)
    params, geometry, cl0 = _params(config)
    y0 = dyn.with_separation(params, _initial_state(config))
    solver = config.solver
    rtol, atol = solver.tolerances("bet")
    sol = dyn.integrate_bet(
        params,
        y0,
        solver.max_time_s,
        rtol=rtol,
        atol=atol,
        max_steps=solver.max_steps,
        dt_out=solver.output_step_s,
    )
    reason = common.end_reason(False, sol.status, EVENT_REASONS, sol.event_index)
    rigid = sol.y[:, : len(STATE_COLUMNS)]  # without dynamic stall's separation points
    state = rigid if config.throw.handedness == "right" else dyn.mirror_state(rigid)
    series = _series(config, sol.t, sol.y, float(geometry.tip_radius_m), params)
    return common.flight_of(
        config,
        t=sol.t,
        series=series,
        state=state,
        reason=reason,
        messages=MESSAGES,
        cl0_plus_used=cl0,
        nfev=sol.nfev,
        state_columns=STATE_COLUMNS,
        warnings=(*ignored, *faults),
    )


# ---------------------------------------------------------------------------------------------
# Proofs: instantaneous loads and their revolution average vs the paper's closed forms


def _constant_params(config: Config, n_elements: int):
    """Params of the config with its section as linear constants and no induced inflow (for
    the comparisons with the paper's closed forms, which have neither; the constants are one
    section for the whole boomerang: per-arm sections are left out)."""
    from boomsim.config import config_from_dict, override

    if config.own_section_arms():
        data = config.to_dict()
        for arm in data["boomerang"]["arms"]:
            arm.pop("section", None)
        config = config_from_dict(data)
    linear = override(
        config,
        {
            "section.mode": "constants",
            "model.induced_inflow": False,
            "model.finite_span": False,
            "model.spanwise_couple": False,
            "model.dynamic_stall": "none",
        },
    )
    return _params(linear, n_elements)


def blade_element_loads(
    config: Config,
    speed_mps: float,
    spin_hz: float,
    azimuth_deg: float,
    disk_aoa_deg: float = 0.0,
) -> dyn.DiscLoads:
    """Loads at one instant, blade 1 at azimuth ψ, in the non-spinning disc frame.

    The same compiled element-load routine as the 6-DOF right-hand side; the section is the
    config's (polars or constants as ``section.mode`` says). ``lift_n`` along the disc normal,
    ``roll_nm`` about X, ``pitch_nm`` about Y (``docs/conventions.md``).
    """
    _check_speed_spin(speed_mps, spin_hz)
    params, _, _ = _params(config)
    return dyn.instantaneous_disc_loads(
        params,
        speed_mps,
        2 * math.pi * spin_hz,
        math.radians(azimuth_deg),
        math.radians(disk_aoa_deg),
    )


@dataclass(frozen=True)
class AveragingComparison:
    """Revolution average of the instantaneous loads vs the paper's closed forms."""

    chi: float
    instantaneous: dyn.DiscLoads
    closed_form: dyn.DiscLoads
    scale: dyn.DiscLoads

    def relative_errors(self) -> dict[str, float]:
        """|average − closed form| / scale for each load."""
        return {
            name: abs(getattr(self.instantaneous, name) - getattr(self.closed_form, name))
            / getattr(self.scale, name)
            for name in ("lift_n", "roll_nm", "pitch_nm")
        }


def _check_speed_spin(speed_mps: float, spin_hz: float) -> None:
    """The speed inside the throw's range (0, 60] m/s; the spin finite and ≥ 0 (a revolution
    average holds at any spin: check-averaging's χ = 3 at 60 m/s spins a 0.15 m arm 191 rev/s)."""
    if not (math.isfinite(speed_mps) and 0 < speed_mps <= 60.0):
        raise ValueError(f"speed_mps = {speed_mps!r}: allowed range (0, 60]")
    if not (math.isfinite(spin_hz) and spin_hz >= 0):
        raise ValueError(f"spin_hz = {spin_hz!r}: must be finite and >= 0 (allowed range [0, ∞))")


def compare_averaging(
    config: Config,
    speed_mps: float,
    spin_hz: float,
    disk_aoa_deg: float = 0.0,
    n_elements: int = 200,
    n_azimuth: int = 720,
) -> AveragingComparison:
    """Average :func:`blade_element_loads` over a revolution and compare with Eqs 6–14.

    The section is taken as the config's constants (``cl0_plus``, ``cla_plus_per_rad``, ``k0``,
    ``k_alpha``); the closed form uses the planform's blade count, radius, chord and the lift
    offset C/4 of the blade-element model. The scale of each load is the sum of the magnitudes
    of its Cl0 part and its α part.
    """
    from boomsim.aero.averaged import averaged_loads

    _check_speed_spin(speed_mps, spin_hz)
    params, geometry, _ = _constant_params(config, n_elements)
    omega = 2 * math.pi * spin_hz
    alpha = math.radians(disk_aoa_deg)
    avg = dyn.revolution_average(params, speed_mps, omega, alpha, n_azimuth)
    sec = config.section
    planform = planform_of(config)
    radius = max(arm.length_m for arm in planform.arms)
    chord = float(np.mean(geometry.chord))
    common: dict[str, Any] = dict(
        density_kgpm3=config.air.density_kgpm3,
        speed_mps=speed_mps,
        omega_radps=omega,
        radius_m=radius,
        chord_m=chord,
        lift_offset_m=chord / 4.0,
        k0=sec.k0,
        ka=sec.k_alpha,
        blades=len(planform.arms),
    )
    both = averaged_loads(
        cl0_plus=sec.cl0_plus, cla_plus_per_rad=sec.cla_plus_per_rad, disk_aoa_rad=alpha, **common
    )
    part0 = averaged_loads(cl0_plus=sec.cl0_plus, cla_plus_per_rad=0.0, **common)
    parta = averaged_loads(
        cl0_plus=0.0, cla_plus_per_rad=sec.cla_plus_per_rad, disk_aoa_rad=alpha, **common
    )
    scale = dyn.DiscLoads(
        *(
            abs(float(getattr(part0, n))) + abs(float(getattr(parta, n))) or 1.0
            for n in ("lift_n", "roll_nm", "pitch_nm")
        )
    )
    closed = dyn.DiscLoads(float(both.lift_n), float(both.roll_nm), float(both.pitch_nm))
    return AveragingComparison(
        chi=radius * omega / speed_mps, instantaneous=avg, closed_form=closed, scale=scale
    )
