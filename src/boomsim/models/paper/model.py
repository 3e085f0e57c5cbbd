"""Friendly layer of the paper's level-flight model: config → kernel parameters → Flight.

Choices the paper leaves open (documented in docs/model.md, tested in tests/models/paper):

* **Trim** (``model.trim``, default on): Cl0+ is set at launch so that the precession rate that
  the rolling moment drives (Eq. 25 in steady state) equals the turn rate of the level flight,
  ``φ̇ = g·tanθ/V``: ``N·½ρV²R²C·Cl0+·C_MX0(χ) = I_z·ω·φ̇·sinθ − I·φ̇²·sinθ·cosθ``.
* **Release on the slow precession manifold** (trimmed): steady precession, ``φ̇(0) = g·tanθ/V``
  and ``θ̇(0)`` from Eq. 26 with ``φ̈ = 0``, then one first-order correction for the slow drift
  of V, θ and ω (:func:`boomsim.models.paper.rhs.slow_release`), so the disc starts without a
  nutation wobble. An untrimmed launch starts in the zeroth-order state and wobbles.
* **Disc angle of attack α = 0** (the velocity lies in the disc plane, as the paper assumes).
* **Left-handed** throws are the mirror image (``y → −y``) of the right-handed flight.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from boomsim._cancel import interrupts_kept
from boomsim.aero.averaged import coefficients_scalar
from boomsim.config import Config, ConfigError
from boomsim.flight import Flight
from boomsim.models import common
from boomsim.models.paper import driver as paper_flight
from boomsim.models.paper import rhs as kp

#: End of flight below this speed [m/s], spin [rev/s], or this close to flat/upside down [deg].
SPEED_MIN_MPS = 1.0
SPIN_MIN_HZ = 0.1
THETA_MIN_DEG = 1.0
#: Time step of the central difference that gives the slow accelerations at release [s].
SLOW_RELEASE_EPS_S = 1e-4


class MisalignmentWarning(UserWarning):
    """The velocity heading and the precession angle φ drifted apart (paper model)."""


class TrimWarning(UserWarning):
    """The trim condition asks for an implausible Cl0+."""


#: End reason of each terminal event of the kernel.
EVENT_REASONS = {
    kp.EV_DISC_FLAT: "disc_flat",
    kp.EV_UPSIDE_DOWN: "upside_down",
    kp.EV_SPEED_LOW: "speed_too_low",
    kp.EV_SPIN_LOW: "spin_stopped",
}

MESSAGES = {
    **common.MESSAGES,
    "disc_flat": "The disc laid over flat (θ → 0), where the level-flight model ends.",
    "upside_down": "The disc turned upside down (θ → 180°).",
    "speed_too_low": f"The speed fell below {SPEED_MIN_MPS} m/s.",
    "spin_stopped": f"The spin fell below {SPIN_MIN_HZ} rev/s.",
}

#: Columns of ``Flight.state`` (the kernel's state vector).
STATE_COLUMNS = (
    "x_m",
    "y_m",
    "speed_mps",
    "heading_rad",
    "theta_rad",
    "theta_dot_radps",
    "phi_rad",
    "phi_dot_radps",
    "omega_radps",
)


def trim_cl0(config: Config) -> float:
    """Cl0+ that makes the precession rate equal the turn rate at launch (see module docstring)."""
    b, air, throw, sec = config.boomerang, config.air, config.throw, config.section
    theta = throw.theta_rad
    speed = throw.speed_mps
    omega = throw.spin_radps
    phi_dot = air.gravity_mps2 * math.tan(theta) / speed
    chi = b.radius_m * omega / speed
    c_mx0 = coefficients_scalar(chi, sec.k0, sec.k_alpha)[2]
    need = b.iz_kgm2 * omega * phi_dot * math.sin(theta) - b.ix_kgm2 * phi_dot**2 * math.sin(
        theta
    ) * math.cos(theta)
    scale = b.blades * 0.5 * air.density_kgpm3 * speed**2 * b.radius_m**2 * b.chord_m
    if c_mx0 * scale <= 0.0:
        raise ConfigError(
            f"model.trim: impossible at χ = {chi:.3f} with section.k0 = {sec.k0:g}: "
            f"C_MX0 = {c_mx0:.3g} ≤ 0, the rolling moment cannot drive the precession "
            "(set model.trim = false and give section.cl0_plus)"
        )
    return need / (scale * c_mx0)


#: A config value the paper's level-flight model has no use for was set (:mod:`common`'s).
IgnoredInputWarning = common.IgnoredInputWarning


def _ignored_inputs(config: Config) -> list[str]:
    """Keys that only the 6-DOF model uses but that this config sets."""
    air, throw = config.air, config.throw
    ignored = []
    if any(air.wind_mps) or any(air.wind_profile_mps):
        ignored.append("air.wind_mps / air.wind_profile_mps")
    if throw.elevation_deg != 0.0:
        ignored.append("throw.elevation_deg")
    if throw.disc_aoa_deg != 0.0:
        ignored.append("throw.disc_aoa_deg")
    if config.model.dynamic_stall != "none":
        ignored.append("model.dynamic_stall")
    b = config.boomerang
    if b.arms is None and b.preset is None and common.changed(b, "pitch_deg"):
        ignored.append("boomerang.pitch_deg")  # its Cl0 is [section]'s (a thrower's trial)
    # the paper model flies [section]'s constants, never a named section's polars: a name, even
    # a misspelled one, changed nothing and said nothing (the new-user trial of 2026-12-25)
    if config.section.mode != "constants":  # (with constants: common.unflown_section)
        ignored += [f"section.{k}" for k in ("name", "source") if getattr(config.section, k)]
    # one set of section coefficients, [section]'s, for every blade (docs/planform.md)
    ignored += [f"boomerang.arms[{i}].section" for i in config.own_section_arms()]
    ignored += _ignored_bends(config)
    return ignored


def _ignored_bends(config: Config) -> list[str]:
    """The arms' bends that the paper's radial blades cannot carry: it flies ``blades`` blades
    of the arms' mean chord and mean root pitch (docs/planform.md), so coning, sweep and twist,
    a preset's or given, change nothing (the new-user trial: ``--set
    'boomerang.arms[0].coning_deg=3'`` on a preset flew the paper model unchanged, unwarned)."""
    from boomsim.geometry.boomerang import boomerang_planform

    planform = boomerang_planform(config.boomerang)
    if planform is None:
        return []
    arms = planform.arms
    bends = []
    if any(arm.dihedral_deg != 0.0 for arm in arms):
        bends.append("the arms' coning_deg")
    if any(arm.sweep_deg != 0.0 for arm in arms):
        bends.append("the arms' sweep_deg")
    if any(arm.tip_pitch_deg not in (None, arm.root_pitch_deg) for arm in arms):
        bends.append("the arms' twist (tip_pitch_deg)")
    return bends


def _check(config: Config) -> None:
    theta = config.throw.launch_angle_deg
    if not 0.0 < theta < 90.0:
        raise ConfigError(
            f"throw.launch_angle_deg = {theta:g}: the paper's level-flight model needs "
            "0 < θ < 90 (Eq. 21: L·cosθ = m·g) (allowed range (0, 90))"
        )


def params_and_state(config: Config) -> tuple[kp.Params, np.ndarray, float]:
    """Kernel parameters, initial state and Cl0+ of a right-handed flight of ``config``.

    A left-handed config is mirrored here: its right-handed twin has heading ``−heading``.
    """
    _check(config)
    b, air, throw, sec, model = (
        config.boomerang,
        config.air,
        config.throw,
        config.section,
        config.model,
    )
    cl0 = trim_cl0(config) if model.trim else sec.cl0_plus
    heading = common.right_handed_heading(throw)
    p = kp.Params(
        g=air.gravity_mps2,
        mass=b.total_mass_kg,  # the bare boomerang and its added masses
        iz=b.iz_kgm2,
        ix=b.ix_kgm2,
        blades=float(b.blades),
        rho=air.density_kgpm3,
        radius=b.radius_m,
        chord=b.chord_m,
        offset=b.offset_m,
        cl0=float(cl0),
        k0=sec.k0,
        cd0=sec.cd0 if model.drag else 0.0,
        my_scale=model.pitching_moment_scale,
        v_min=SPEED_MIN_MPS,
        theta_min=math.radians(THETA_MIN_DEG),
        omega_min=2 * math.pi * SPIN_MIN_HZ,
        beta0=heading,
        phase=0.0,
    )

    theta = throw.theta_rad
    speed = throw.speed_mps
    omega = throw.spin_radps
    phi_dot = air.gravity_mps2 * math.tan(theta) / speed
    q_r = b.blades * 0.5 * air.density_kgpm3 * speed**2 * b.radius_m * b.chord_m
    _, m_y, _, _ = kp.loads(b.radius_m * omega / speed, q_r, p)
    # Eq. 26 with φ̈ = 0: θ̇·(2·I·φ̇·cosθ − I_z·ω) = M_Y
    theta_dot = m_y / (2.0 * b.ix_kgm2 * phi_dot * math.cos(theta) - b.iz_kgm2 * omega)
    y0 = np.zeros(kp.N_STATE)
    y0[kp.S_V] = speed
    y0[kp.S_BETA] = heading
    y0[kp.S_THETA] = theta
    y0[kp.S_THETA_DOT] = theta_dot
    y0[kp.S_PHI] = heading
    y0[kp.S_PHI_DOT] = phi_dot
    y0[kp.S_OMEGA] = omega
    if model.trim:  # on the slow manifold: no nutation wobble from the drift of V, θ and ω
        y0[kp.S_THETA_DOT], y0[kp.S_PHI_DOT] = kp.slow_release(y0, p, SLOW_RELEASE_EPS_S)
    return p, y0, cl0


def _series(config: Config, t: np.ndarray, y: np.ndarray, heading0: float) -> dict:
    """Derived series in the throw frame from the right-handed twin's states ``y``."""
    sign = common.handedness_sign(config.throw)
    x_t, y_t = common.throw_frame(
        y[:, kp.S_X], y[:, kp.S_Y], math.cos(heading0), math.sin(heading0), sign
    )
    misalignment = np.degrees(common.wrap_angle(y[:, kp.S_BETA] - y[:, kp.S_PHI]))
    return {
        "t_s": t,
        "x_m": x_t,
        "y_m": y_t,
        "z_m": np.full(t.size, config.throw.release_height_m),
        "speed_mps": y[:, kp.S_V],
        "spin_hz": y[:, kp.S_OMEGA] / (2 * math.pi),
        "chi": config.boomerang.radius_m * y[:, kp.S_OMEGA] / y[:, kp.S_V],
        "theta_deg": np.degrees(y[:, kp.S_THETA]),
        "phi_deg": sign * np.degrees(y[:, kp.S_PHI]),
        "heading_deg": sign * np.degrees(y[:, kp.S_BETA]),
        "misalignment_deg": sign * misalignment,
    }


def _mirrored_state(config: Config, y: np.ndarray) -> np.ndarray:
    """The raw state of the throw itself: a left hand's flips y, β, φ and their rates."""
    state = y.copy()
    if common.handedness_sign(config.throw) < 0:
        for i in (kp.S_Y, kp.S_BETA, kp.S_PHI, kp.S_PHI_DOT):
            state[:, i] = -state[:, i]
    return state


def misalignment_passage(
    t: np.ndarray, misalignment_deg: np.ndarray, bound_deg: float
) -> tuple[float, float]:
    """The two numbers of a flight's misalignment that :func:`flight_warnings` needs.

    Parameters
    ----------
    t : ndarray
        Sample times [s].
    misalignment_deg : ndarray
        Heading minus precession angle φ at those times [deg] (either handedness).
    bound_deg : float
        The bound ``model.misalignment_warn_deg`` [deg].

    Returns
    -------
    worst_deg : float
        The largest ``|misalignment|`` [deg], NaN samples skipped (NaN if all are NaN), the
        ``max_misalignment_deg`` of the summary.
    passed_s : float
        The first time [s] at which ``|misalignment| > bound_deg``, NaN if never. The compiled
        batch computes the same two numbers (:func:`boomsim.models.paper.batch.summarize`).
    """
    size = np.abs(misalignment_deg)
    finite = ~np.isnan(size)
    worst = float(np.max(size[finite])) if finite.any() else math.nan
    over = size > bound_deg
    passed = float(t[int(np.argmax(over))]) if over.any() else math.nan
    return worst, passed


def flight_warnings(
    config: Config, worst_deg: float, passed_s: float, cl0: float
) -> list[tuple[str, type[UserWarning]]]:
    """The warnings of a paper-model flight (text and category), in the order they are raised.

    The one definition for every path: :func:`simulate_paper` and the compiled batch of the
    studies both call it, with the numbers of :func:`misalignment_passage` (the batch computes
    them in compiled code).

    Parameters
    ----------
    config : Config
        The flight's validated config.
    worst_deg : float
        Largest ``|misalignment|`` of the flight [deg].
    passed_s : float
        First time the misalignment passed ``model.misalignment_warn_deg`` [s], NaN if never.
    cl0 : float
        The Cl0+ flown (the trimmed value when ``model.trim``) [-].
    """
    found: list[tuple[str, type[UserWarning]]] = []
    ignored = _ignored_inputs(config)
    if ignored:
        text = (
            f"the paper's level-flight model ignores {', '.join(ignored)} (use model.name = 'bet')"
        )
        found.append((text, IgnoredInputWarning))
    unflown = common.unflown_section(config)  # both models' warning: no advice to use 'bet'
    if unflown is not None:
        found.append((unflown, IgnoredInputWarning))
    if config.model.trim and common.changed(config.section, "cl0_plus"):
        # a researcher's trial: section.cl0_plus = 0.8 flew unchanged and unwarned
        text = (
            f"section.cl0_plus = {config.section.cl0_plus:g} is not flown with model.trim = "
            "true: the trim sets Cl0+ so that the disc precesses as fast as its path turns "
            f"(Eq. 25; {cl0:.3g} here); set model.trim = false to fly it"
        )
        found.append((text, IgnoredInputWarning))
    if not math.isnan(passed_s):
        bound = config.model.misalignment_warn_deg
        text = (
            f"heading and precession angle φ drifted {worst_deg:.0f}° apart (bound "
            f"model.misalignment_warn_deg = {bound:g}°, first passed at t = {passed_s:.2f} s): "
            "the level-flight path is not meaningful past that point"
        )
        found.append((text, MisalignmentWarning))
    if abs(cl0) > 1.5:
        text = f"the trim condition needs Cl0+ = {cl0:.2f}, more than a boomerang section gives"
        found.append((text, TrimWarning))
    return found


#: End reasons that say how the integration stopped, not what the boomerang did: past the
#: misalignment bound their message says the level-flight model had stopped holding.
_STOPPED = ("solver_failure", "max_steps", "time_limit")


def _messages(
    reason: str, config: Config, t: np.ndarray, speed: np.ndarray, passed_s: float
) -> dict[str, str]:
    """:data:`MESSAGES`, the one of an integration stopped after the misalignment bound was
    passed saying so (docs/model.md, "Misalignment"): the lift of Eq. 21, set to carry the
    weight, then pushes along the flight (``g·tanθ·sin(β − φ)``) and the speed can grow without
    bound, as it does for a throw with a fraction of a rev/s of spin."""
    if reason not in _STOPPED or math.isnan(passed_s):
        return MESSAGES
    bound = config.model.misalignment_warn_deg
    text = (
        f"{MESSAGES[reason]} Heading and precession had drifted more than {bound:g}° apart "
        f"from t = {passed_s:.2f} s on, where the level-flight model no longer holds"
    )
    top = float(np.nanmax(speed)) if np.isfinite(speed).any() else math.nan
    if top > speed[0]:
        text += (
            f": its lift, set to carry the weight, pushed along the flight, and the speed grew "
            f"from {speed[0]:.3g} to {top:.3g} m/s"
        )
    return {**MESSAGES, reason: text + "."}


def simulate_paper(config: Config) -> Flight:
    """Fly ``config`` with the paper's level-flight model."""
    p, y0, cl0 = params_and_state(config)
    solver = config.solver
    rtol, atol = solver.tolerances("paper")
    with interrupts_kept():
        t, y, status, event, returned, nfev = paper_flight.fly(
            y0, p, solver.max_time_s, rtol, atol, solver.max_steps, solver.output_step_s
        )
    reason = common.end_reason(returned, status, EVENT_REASONS, event)
    # the misalignment of the right-handed twin: the same magnitude as the throw's own
    misalignment = np.degrees(common.wrap_angle(y[:, kp.S_BETA] - y[:, kp.S_PHI]))
    worst, passed = misalignment_passage(t, misalignment, config.model.misalignment_warn_deg)
    found = flight_warnings(config, worst, passed, cl0)
    for text, category in found:
        warnings.warn(text, category, stacklevel=3)
    return common.flight_of(
        config,
        t=t,
        series=_series(config, t, y, p.beta0),
        state=_mirrored_state(config, y),
        reason=reason,
        messages=_messages(reason, config, t, y[:, kp.S_V], passed),
        cl0_plus_used=float(cl0),
        nfev=nfev,
        state_columns=STATE_COLUMNS,
        warnings=[text for text, _ in found],
    )
