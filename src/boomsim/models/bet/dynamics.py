"""Thin Python layer over the compiled 6-DOF blade-element model (``boomsim.models.bet.kernel``):
the release state, the mirror image, the integration and the disc loads.

The kernel's inputs are packed in :mod:`boomsim.models.bet.params`. The state layout is
documented in :mod:`boomsim.models.bet.kernel` (14 floats: ``r_e, v_e, q, ω_b, turn``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from boomsim._cancel import interrupts_kept
from boomsim.models.bet import driver as _flight
from boomsim.models.bet import kernel as _k
from boomsim.models.bet.params import with_scratch
from boomsim.numerics.dopri5 import (
    STATUS_EVENT,
    STATUS_FAILED,
    STATUS_MAX_STEPS,
    STATUS_T_END,
)

__all__ = [
    "BetSolution",
    "DiscLoads",
    "initial_state",
    "instantaneous_disc_loads",
    "integrate_bet",
    "mirror_state",
    "revolution_average",
    "with_separation",
]


def _quat_from_matrix(r: np.ndarray) -> np.ndarray:
    """Unit quaternion (scalar first, w ≥ 0) of a rotation matrix (Shepperd's method).

    Kept instead of ``scipy.spatial.transform.Rotation.from_matrix``: scipy's quaternion differs
    in the last bit (1.1e-16) for three of the four initial attitudes of the frozen flights.
    """
    tr = np.trace(r)
    k = int(np.argmax([tr, r[0, 0], r[1, 1], r[2, 2]]))
    if k == 0:
        w = 0.5 * math.sqrt(1.0 + tr)
        q = [
            w,
            (r[2, 1] - r[1, 2]) / (4 * w),
            (r[0, 2] - r[2, 0]) / (4 * w),
            (r[1, 0] - r[0, 1]) / (4 * w),
        ]
    else:
        i, j, m = [(0, 1, 2), (1, 2, 0), (2, 0, 1)][k - 1]
        v = 0.5 * math.sqrt(1.0 + r[i, i] - r[j, j] - r[m, m])
        q = [0.0, 0.0, 0.0, 0.0]
        q[0] = (r[m, j] - r[j, m]) / (4 * v)
        q[1 + i] = v
        q[1 + j] = (r[j, i] + r[i, j]) / (4 * v)
        q[1 + m] = (r[m, i] + r[i, m]) / (4 * v)
    quat = np.array(q)
    return quat if quat[0] >= 0 else -quat


def initial_state(
    speed_mps: float,
    spin_radps: float,
    theta_rad: float,
    heading_rad: float,
    release_height_m: float,
    elevation_rad: float = 0.0,
    spin_phase_rad: float = 0.0,
    disc_aoa_rad: float = 0.0,
) -> np.ndarray:
    """Release state of a right-handed throw (``docs/conventions.md``).

    The velocity is along the heading ``φ`` tilted up by ``elevation_rad``: ``v̂``. The disc normal
    ``n`` makes the angle ``θ`` with the vertical and meets the flow at the disc angle of attack
    ``α`` (``−v̂·n = sin α``, air from below for ``α > 0``), leaning to the thrower's left:
    ``n = (sinθ·cos ξ, sinθ·sin ξ, cosθ)`` in the heading frame with
    ``cos ξ = −(sin α + sin(el)·cosθ)/(cos(el)·sinθ)``, ``sin ξ > 0``. With ``α = el = 0`` this is
    ``n = (−sinθ·sinφ, sinθ·cosφ, cosθ)``. The body ``x`` axis is the forward in-plane direction
    turned about ``n`` by ``spin_phase_rad``; the spin is ``ω_b = (0, 0, spin)``.

    Parameters
    ----------
    speed_mps : launch speed [m/s]
    spin_radps : spin rate [rad/s], ≥ 0 (right-handed)
    theta_rad : angle between the disc normal and the vertical [rad] (75° for the paper)
    heading_rad : flight direction, counter-clockwise from x_e [rad]
    release_height_m : height of the centre of mass [m]
    elevation_rad : velocity above the horizon [rad]
    spin_phase_rad : rotation of the body about its normal at release [rad]
    disc_aoa_rad : disc angle of attack at release [rad]

    Returns
    -------
    ndarray (14,)

    Raises
    ------
    ValueError
        When no disc attitude has this θ and α for this elevation.
    """
    st, ct = math.sin(theta_rad), math.cos(theta_rad)
    se, ce = math.sin(elevation_rad), math.cos(elevation_rad)
    cos_xi = -(math.sin(disc_aoa_rad) + se * ct) / (ce * st)
    if abs(cos_xi) > 1.0:
        raise ValueError(
            "throw: no disc attitude has this launch angle and angle of attack at this elevation"
        )
    sin_xi = math.sqrt(1.0 - cos_xi * cos_xi)
    sp, cp = math.sin(heading_rad), math.cos(heading_rad)
    # heading frame: (forward, left, up) = ((cp, sp, 0), (-sp, cp, 0), (0, 0, 1))
    a, b = st * cos_xi, st * sin_xi
    n = np.array([a * cp - b * sp, a * sp + b * cp, ct])
    v_hat = np.array([ce * cp, ce * sp, se])
    # Plain arithmetic, not np.dot/np.linalg.norm: those call the BLAS kernel OpenBLAS picks for
    # the CPU, whose last bits differ between CPUs (docs/testing.md).
    f = v_hat - (v_hat[0] * n[0] + v_hat[1] * n[1] + v_hat[2] * n[2]) * n
    f /= math.sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2])
    g = np.cross(n, f)
    cs, ss = math.cos(spin_phase_rad), math.sin(spin_phase_rad)
    ex = cs * f + ss * g
    ey = np.cross(n, ex)
    q = _quat_from_matrix(np.column_stack([ex, ey, n]))
    y0 = np.zeros(_k.N_STATE)
    y0[0:3] = (0.0, 0.0, release_height_m)
    y0[3:6] = speed_mps * v_hat
    y0[6:10] = q
    y0[10:13] = (0.0, 0.0, spin_radps)
    return y0


def with_separation(params: _k.Params, y0: np.ndarray) -> np.ndarray:
    """The release state of a flight of ``params``.

    Parameters
    ----------
    params : Params
        From :func:`pack_params`.
    y0 : ndarray (14,)
        The rigid-body release state (:func:`initial_state`).

    Returns
    -------
    ndarray (14 + n,) or (14,)
        ``y0`` followed by each of the n elements' static separation points with dynamic stall
        (``params.separation_lag_chords`` > 0); ``y0`` itself without.
    """
    if not params.separation_lag_chords > 0.0:
        return y0
    _check_separation(params)
    y0 = np.ascontiguousarray(y0, dtype=float)
    # the separation-lag sum, which never writes Params.work: no scratch of its own needed
    return np.concatenate([y0, _k.static_separation(y0, params)])


def _check_separation(params: _k.Params) -> None:
    """Dynamic stall needs its tables: one split per section table (``pack_params``)."""
    tables, polars = params.separation_tables, params.polars
    expected = (polars.shape[0], 3, polars.shape[2])
    shape = None if tables is None else tables.shape
    if params.separation_lag_chords > 0.0 and shape != expected:
        raise ValueError(
            f"params.separation_lag_chords = {params.separation_lag_chords:g} without its "
            f"separation tables (shape {shape}): build the params with pack_params"
        )


def mirror_state(y: np.ndarray) -> np.ndarray:
    """The mirror image ``y_e → −y_e`` (and ``y_b → −y_b``) of a state or of a state history.

    True vectors flip their y component; the attitude ``R → P·R·P`` maps ``q → (q0, −q1, q2, −q3)``;
    the angular velocity is a pseudo-vector, ``ω_b → −P·ω_b``; the heading change changes sign.
    """
    out = np.array(y, dtype=float, copy=True)
    for index in (1, 4, 7, 9, 10, 12, 13):
        out[..., index] *= -1.0
    return out


_MESSAGES = {
    STATUS_T_END: "reached t_end",
    STATUS_EVENT: "terminated by event",
    STATUS_MAX_STEPS: "stopped: max_steps reached",
    STATUS_FAILED: "failed: non-finite state or step-size underflow",
}


@dataclass(frozen=True)
class BetSolution:
    """Result of :func:`integrate_bet`.

    Attributes
    ----------
    t : ndarray (n,)
        Accepted step times [s].
    y : ndarray (n, 14) or (n, 14 + elements)
        States (layout in :mod:`boomsim.models.bet.kernel`; dynamic stall adds each element's
        separation point).
    status : int
        A ``boomsim.numerics.dopri5.STATUS_*`` code.
    event_index : int
        Index of the event that ended the flight (``boomsim.models.bet.kernel.EVENT_*``) or −1.
    nfev : int
        Right-hand-side evaluations.
    """

    t: np.ndarray
    y: np.ndarray
    status: int
    event_index: int
    nfev: int

    @property
    def success(self) -> bool:
        """True when the run reached ``t_end`` or an event."""
        return self.status >= 0

    @property
    def event(self) -> str | None:
        """Name of the terminating event, or None."""
        return _k.EVENT_NAMES[self.event_index] if self.event_index >= 0 else None

    @property
    def message(self) -> str:
        """A readable status."""
        text = _MESSAGES.get(self.status, f"status {self.status}")
        return f"{text} ({self.event})" if self.event else text


def integrate_bet(
    params: _k.Params,
    y0: np.ndarray,
    t_end: float,
    rtol: float = 1e-6,
    atol: float = 1e-8,
    max_steps: int = 200_000,
    h_max: float = math.inf,
    t0: float = 0.0,
    use_events: bool = True,
    dt_out: float = 0.0,
    error_norm: str = "vector",
    wobble_tolerance: float | None = None,
) -> BetSolution:
    """Integrate a BET flight with the compiled Dormand–Prince 5(4) integrator.

    Parameters
    ----------
    params : Params
        From :func:`pack_params`.
    y0 : ndarray (14,) or (14 + n,)
        Initial state, e.g. from :func:`initial_state`; with dynamic stall
        (``params.separation_lag_chords`` > 0) followed by the n elements' separation points
        (:func:`with_separation`).
    t_end : float
        Time limit [s].
    rtol, atol : float
        Tolerances (as ``scipy.integrate.solve_ivp``).
    max_steps : int
        Step limit.
    h_max : float
        Largest step [s].
    t0 : float
        Start time [s].
    use_events : bool
        False integrates to ``t_end`` whatever happens (for numerical tests).
    dt_out : float
        Output interval [s] (dense output); 0 returns every accepted step.
    error_norm : {"vector", "component"}
        ``"vector"`` (default) measures the local error of position, velocity, quaternion and
        angular velocity relative to each vector's length; ``"component"`` relative to each
        component, as ``scipy.integrate.solve_ivp`` (docs/bet.md, "Error norm").
    wobble_tolerance : float, optional
        With ``"vector"``: the tolerance of ``ω_x``, ``ω_y`` (the body-frame wobble, relative
        to ``|ω_b|``) as a multiple of the others' (default
        :data:`~boomsim.models.bet.kernel.WOBBLE_TOLERANCE`, 10; 1 holds every component to
        rtol, as before it was chosen).
    """
    if error_norm not in ("vector", "component"):
        raise ValueError(f"error_norm = {error_norm!r}: allowed 'vector' or 'component'")
    y0 = np.ascontiguousarray(y0, dtype=float)
    _check_separation(params)
    n = _k.N_STATE + (params.elements.shape[0] if params.separation_lag_chords > 0.0 else 0)
    if y0.shape != (n,):
        more = " (with dynamic stall: with_separation(params, y0))" if n > _k.N_STATE else ""
        raise ValueError(f"y0 must have shape ({n},), got {y0.shape}{more}")
    params = with_scratch(params)  # threads may share one Params
    if not use_events:
        params = params._replace(events=False)
    args = (
        y0, params, float(t0), float(t_end), float(rtol), float(atol), int(max_steps),
        min(float(h_max), 1e300), float(dt_out),
    )  # fmt: skip
    lagged = n > _k.N_STATE
    if error_norm == "vector":
        groups = np.concatenate([_k.ERROR_GROUPS, np.full(n - _k.N_STATE, 5, dtype=np.int64)])
        wobble = _k.WOBBLE_TOLERANCE if wobble_tolerance is None else float(wobble_tolerance)
        if not (math.isfinite(wobble) and wobble > 0.0):
            raise ValueError(f"wobble_tolerance = {wobble_tolerance!r}: a positive finite number")
        scale = np.ones(n)
        scale[_k.WOBBLE_COMPONENTS] = wobble  # the spin ω_z keeps rtol
        fly = _flight.fly_grouped_lag if lagged else _flight.fly_grouped
        with interrupts_kept():
            t, y, status, event, nfev = fly(*args, groups, scale)
    else:
        with interrupts_kept():
            t, y, status, event, nfev = (_flight.fly_lag if lagged else _flight.fly)(*args)
    return BetSolution(t=t, y=y, status=int(status), event_index=int(event), nfev=int(nfev))


@dataclass(frozen=True)
class DiscLoads:
    """Whole-boomerang loads in the non-spinning disc frame (X back, Y advancing, Z normal).

    Attributes
    ----------
    lift_n : float
        Force along +Z [N].
    roll_nm : float
        Moment about +X [N·m], about the centre of mass.
    pitch_nm : float
        Moment about +Y [N·m], about the centre of mass.
    """

    lift_n: float
    roll_nm: float
    pitch_nm: float


def instantaneous_disc_loads(
    params: _k.Params,
    speed_mps: float,
    spin_radps: float,
    azimuth_rad: float,
    disk_aoa_rad: float = 0.0,
) -> DiscLoads:
    """Loads at one instant, blade 1 (arm 0) at azimuth ψ (paper Eq. 1 layout).

    Blade 1 points along ``b(ψ) = cosψ·Y − sinψ·X`` so that its element at radius ``r`` has the
    chordwise airspeed ``V·cosψ + r·ω``; the centre moves with ``−V·X`` in the disc plane and the
    air arrives along ``+Z`` at ``α·V`` (``V_z = αV``). Computed by the same compiled element-load
    routine as the flight right-hand side (induced inflow included when switched on). For a
    right-handed planform; mirror a left-handed one first.

    Parameters
    ----------
    params : Params
        From :func:`pack_params`.
    speed_mps : in-plane speed V of the centre relative to the air [m/s]
    spin_radps : spin ω about +Z [rad/s]
    azimuth_rad : blade azimuth ψ [rad]
    disk_aoa_rad : disc angle of attack α [rad]
    """
    lift, roll, pitch = _k.disc_loads(
        with_scratch(params),
        float(speed_mps),
        float(spin_radps),
        float(azimuth_rad),
        float(disk_aoa_rad),
    )
    return DiscLoads(float(lift), float(roll), float(pitch))


def revolution_average(
    params: _k.Params,
    speed_mps: float,
    spin_radps: float,
    disk_aoa_rad: float = 0.0,
    n_azimuth: int = 720,
) -> DiscLoads:
    """Mean of :func:`instantaneous_disc_loads` over one revolution (uniform azimuth samples).

    The oracle that relates the blade-element model to the paper's averaged closed forms
    (``boomsim.averaged_loads``).
    """
    if int(n_azimuth) != n_azimuth or n_azimuth < 1:
        raise ValueError(f"n_azimuth must be a positive integer, got {n_azimuth!r}")
    lift, roll, pitch = _k.revolution_mean(
        with_scratch(params),
        float(speed_mps),
        float(spin_radps),
        float(disk_aoa_rad),
        int(n_azimuth),
    )
    return DiscLoads(float(lift), float(roll), float(pitch))
