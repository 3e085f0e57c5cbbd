"""Compiled core of the 6-DOF blade-element (BET) flight model: pure numbers in and out.

State vector ``y`` (14 floats)
------------------------------
====== ========== ==========================================================================
index  name       meaning
====== ========== ==========================================================================
0:3    ``r_e``    position of the centre of mass, earth frame E [m] (docs/conventions.md: x fixed,
                  y to its left, z up; origin on the ground below the release point)
3:6    ``v_e``    velocity of the centre of mass, earth frame [m/s]
6:10   ``q``      attitude quaternion body → earth, scalar first (``v_e = R(q)·v_b``)
10:13  ``ω_b``    angular velocity, body frame [rad/s]
13     ``turn``   unwrapped change of the horizontal velocity heading since release [rad]
                  (counter-clockwise seen from above positive); used by the "returned" event
14:    ``f``      with dynamic stall only (``params.separation_lag_chords > 0``): each
                  element's separation point, 1 attached, 0 separated
                  (:mod:`boomsim.models.bet.separation`)
====== ========== ==========================================================================

``params``: a :class:`~boomsim.models.bet.layout.Params` (a NamedTuple of the element table, the
inertia, the polar tables and the flight's constants, each by name), built by
:func:`boomsim.models.bet.params.pack_params`; its fields are documented with the class.

Element kinematics and loads (``docs/bet.md``)
----------------------------------------------
``v_rel = Rᵀ(v_e − wind(z)) + ω_b × r + v_i·z_b`` is the element's velocity relative to the air
(body frame; ``v_i`` the optional induced inflow). ``V_c = v_rel·t`` (> 0: flow from the leading
edge), ``w = −v_rel·nrm`` (air arriving from below positive) evaluated at the three-quarter chord
from the edge that meets the flow (pitch-rate damping); the spanwise component is ignored.
Lift is positive toward ``+nrm`` in both flow directions and acts at the quarter chord from the
edge that meets the flow (``r ± C/4·t``).

* Linear constants (``params.tabulated`` False): ``dF = ½ρC·dr·[Cl0±·V_c² + Clα±·w·|V_c|]·nrm
  − ½ρC·dr·Cd0·V_c·|V_c|·t`` with ``Cl0− = k0·Cl0+``, ``Clα− = kα·Clα+`` (the paper's
  small-angle flow). The element pitch is *not* used: fold it into ``Cl0+`` and ``k0``.
* Tabulated polars (``params.tabulated`` True): incidence ``pitch + atan2(w, V_c)`` (forward) or
  ``−pitch + atan2(w, |V_c|)`` (reversed), lift ⟂ the in-plane flow, drag along it,
  ``q = ½ρ(V_c² + w²)``, section moment ``q·C·cm`` about the span; linear interpolation in the
  incidence and in log Re at the element's ``Re = ρ·U·C/μ`` (held at the tables' ends). Inside
  ``|V_c| < δ`` (``params.switch_band``) the forward and reversed descriptions are
  blended.
"""

from __future__ import annotations

import math

import numpy as np

from boomsim.models.bet.aero import (  # noqa: F401 (atan2, inflow_gradient re-exported)
    _element_sum,
    _element_sum_lag,
    _element_sum_lag_or_phased,
    atan2,
    inflow_gradient,
)
from boomsim.models.bet.layout import (  # noqa: F401 (re-exported: the kernel's input)
    Params,
)
from boomsim.numerics.jit import jit

N_STATE = 14

#: Gain κ [1/s] of the quaternion's length restoring term in :func:`rhs` (docs/bet.md): a length
#: error decays as ``exp(−2κt)``; ``κ·h`` stays below 0.05 at the steps of a flight.
QUAT_GAIN = 10.0

#: Vectors of the state for the integrator's error norm (``dopri5(..., groups=...)``): r_e, v_e,
#: q, ω_b, turn. Each is measured relative to its own length (docs/bet.md, "Error norm"). The
#: separation points of dynamic stall that follow form one more vector (group 5).
ERROR_GROUPS = np.array([0, 0, 0, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 4], dtype=np.int64)

#: Tolerance of the body-frame wobble ``ω_x``, ``ω_y`` against the other components' (docs/bet.md,
#: "The wobble's tolerance"): their local error is held to 10·rtol of ``|ω_b|``; the spin ``ω_z``
#: and every other vector to rtol. The wobble passes into the attitude, whose error is held to
#: rtol, at the next step. Over 48 thrower's throws around three known returns the catch points
#: moved a median 0.16 m from the converged reference instead of 0.14 m, no verdict changed, at
#: 3/4 of the evaluations.
WOBBLE_TOLERANCE = 10.0
#: The state's ``ω_x``, ``ω_y`` (the wobble); ``ω_z`` after them is the spin.
WOBBLE_COMPONENTS = slice(10, 12)

#: Event indices of :func:`events`.
EVENT_GROUND = 0
EVENT_MIN_SPEED = 1
EVENT_UPSIDE_DOWN = 2
EVENT_RETURNED = 3
EVENT_NAMES = ("ground", "min_speed", "upside_down", "returned")


@jit
def _rotation(q0, q1, q2, q3):
    """Rows of the rotation body → earth of the quaternion ``q/|q|`` (9 floats, row-major).

    Normalised here, so that a quaternion whose length has drifted still gives a rotation.
    """
    k = 2.0 / (q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3)
    return (
        1.0 - k * (q2 * q2 + q3 * q3),
        k * (q1 * q2 - q0 * q3),
        k * (q1 * q3 + q0 * q2),
        k * (q1 * q2 + q0 * q3),
        1.0 - k * (q1 * q1 + q3 * q3),
        k * (q2 * q3 - q0 * q1),
        k * (q1 * q3 - q0 * q2),
        k * (q2 * q3 + q0 * q1),
        1.0 - k * (q1 * q1 + q2 * q2),
    )


@jit
def rotation_matrix(q0, q1, q2, q3):
    """Rotation matrix body → earth of the quaternion ``(q0; q1, q2, q3)`` (normalised first)."""
    r = np.empty((3, 3))
    e = _rotation(q0, q1, q2, q3)
    for i in range(3):
        for j in range(3):
            r[i, j] = e[3 * i + j]
    return r


@jit(inline="always")
def body_loads(params, vx, vy, vz, wx, wy, wz):
    """:func:`body_loads_lag` with the static section tables (no separation state)."""
    return body_loads_lag(params, vx, vy, vz, wx, wy, wz, None, None)


@jit(inline="always")
def body_loads_lag(params, vx, vy, vz, wx, wy, wz, sep, rate):
    """Aerodynamic loads in the body frame, with the induced inflow when it is switched on.

    Momentum theory (Glauert): the mean inflow ``v_0 = T/(2ρA·sqrt(V_∥² + (V_⊥ + v_0)²))`` with
    ``T`` the force along ``+z_b``, ``V_⊥ = v·z_b`` and ``V_∥`` the in-plane speed of the centre
    relative to the air, solved by ``params.inflow_iterations`` fixed-point iterations from
    ``v_0 = 0``.
    With ``params.inflow_gradient`` the inflow varies over the disc as Pitt & Peters' steady
    first harmonic (:func:`inflow_gradient`): larger at the disc's rear (downstream, ``e_x``)
    than at its front; its disc average stays ``v_0``.

    ``sep``, ``rate``: the elements' separation points and their rates (dynamic stall,
    :func:`boomsim.models.bet.aero._element_sum_lag`); ``rate`` is that of the last fixed-point
    iterate, or read off the secant's lines like the loads.

    Returns ``(Fx, Fy, Fz, Mx, My, Mz, v_0)`` [N, N·m, m/s].
    """
    none = (1.0, 0.0)
    still = (0.0, 0.0, 0.0, none, none, 1.0)
    loads = _element_sum_lag_or_phased(params, vx, vy, vz, wx, wy, wz, still, sep, rate)
    v0 = 0.0
    c = params
    if c.induced and c.rho > 0.0:
        denom0 = 2.0 * c.rho * c.disc_area
        radius = math.sqrt(c.disc_area / math.pi)
        v_par = math.sqrt(vx * vx + vy * vy)
        ex = (-vx / v_par, -vy / v_par) if v_par > 0.0 else none
        ey = (-ex[1], ex[0])  # z_b × e_x
        tip_speed = max(abs(wz) * radius, 1e-6)
        if c.inflow_secant:
            inflow = (denom0, v_par, ex, ey, radius, tip_speed)
            return _secant_inflow(params, vx, vy, vz, wx, wy, wz, loads, inflow, sep, rate)
        for _ in range(c.inflow_iterations):
            speed = math.sqrt(v_par * v_par + (vz + v0) ** 2)
            v0 = loads[2] / (denom0 * max(speed, 1e-3))
            kx = ky = 0.0
            if c.inflow_gradient:
                kx, ky = inflow_gradient(v_par / tip_speed, (vz + v0) / tip_speed)
            inflow = (v0, kx, ky, ex, ey, radius)
            loads = _element_sum_lag_or_phased(params, vx, vy, vz, wx, wy, wz, inflow, sep, rate)
    return loads[0], loads[1], loads[2], loads[3], loads[4], loads[5], v0


#: Fixed-point steps of the momentum equation on the secant's linear thrust (no element sums),
#: where Newton's method (:func:`_momentum_root`) does not apply.
SECANT_ITERATIONS = 30


@jit(inline="always")
def _secant_inflow(params, vx, vy, vz, wx, wy, wz, loads0, inflow, sep, rate):
    """:func:`body_loads`' inflow by a secant (``model.inflow_solver = "secant"``): two element
    sums instead of ``inflow_iterations + 1``.

    The loads at ``v_0 = 0`` (``loads0``) and at the first fixed-point value ``v_1`` define each
    load as a line in ``v_0``; the momentum equation is solved on the line's thrust
    (:func:`_momentum_root`: Newton's method, the fixed-point steps where it does not apply),
    and every load is read off the lines at the solution. Exact when the loads are linear in
    ``v_0`` (a flat section's normal force, no gradient); otherwise its error is of second
    order in ``v_0`` (docs/bet.md, "Speed").
    ``inflow = (2ρA, V_∥, e_x, e_y, R, ΩR)`` as :func:`body_loads` has computed them.
    """
    c = params
    denom0, v_par, ex, ey, radius, tip_speed = inflow
    v1 = loads0[2] / (denom0 * max(math.sqrt(v_par * v_par + vz * vz), 1e-3))
    if v1 == 0.0:
        return loads0[0], loads0[1], loads0[2], loads0[3], loads0[4], loads0[5], 0.0
    kx = ky = 0.0
    if c.inflow_gradient:
        kx, ky = inflow_gradient(v_par / tip_speed, (vz + v1) / tip_speed)
    if rate is not None:  # dynamic stall: the rates at v_0 = 0 kept, to read them off lines too
        first = rate.copy()
    inflow1 = (v1, kx, ky, ex, ey, radius)
    loads1 = _element_sum_lag_or_phased(params, vx, vy, vz, wx, wy, wz, inflow1, sep, rate)
    slope = (loads1[2] - loads0[2]) / v1
    v = _momentum_root(loads0[2], slope, denom0, v_par, vz, v1)
    g = v / v1
    if rate is not None:
        for i in range(rate.size):
            rate[i] = first[i] + g * (rate[i] - first[i])
    return (
        loads0[0] + g * (loads1[0] - loads0[0]),
        loads0[1] + g * (loads1[1] - loads0[1]),
        loads0[2] + g * (loads1[2] - loads0[2]),
        loads0[3] + g * (loads1[3] - loads0[3]),
        loads0[4] + g * (loads1[4] - loads0[4]),
        loads0[5] + g * (loads1[5] - loads0[5]),
        v,
    )


#: Newton steps on the secant's momentum equation before the fixed point takes over.
NEWTON_ITERATIONS = 8


@jit(inline="always")
def _momentum_root(thrust0, slope, denom0, v_par, vz, v1):
    """The inflow ``v`` of the momentum equation on the secant's thrust line,
    ``v·2ρA·S(v) = T_0 + T'·v`` with ``S(v) = sqrt(V_∥² + (V_⊥ + v)²)`` (:func:`_secant_inflow`).

    Newton's method from the first fixed-point value ``v_1``: converged when a step is below
    1e-14 of ``v`` (quadratic convergence: about four steps). The root is taken only where the
    fixed-point map ``φ(v) = (T_0 + T'·v)/(2ρA·S(v))`` attracts (``|φ'| < 1``), so that it is
    the value the fixed-point iteration tends to. Otherwise (no convergence in
    :data:`NEWTON_ITERATIONS` steps, ``S`` under 1e-3 m/s, a derivative ``G' ≤ 0`` on the way,
    a repelling root) the result is :func:`_momentum_fixed_point`'s, as before Newton.
    """
    v = v1
    p2 = v_par * v_par
    for _ in range(NEWTON_ITERATIONS):
        z = vz + v
        speed = math.sqrt(p2 + z * z)
        if not speed > 1e-3:
            break
        residual = v * denom0 * speed - (thrust0 + slope * v)
        derivative = denom0 * (speed + v * z / speed) - slope
        if not derivative > 0.0:
            break
        step = residual / derivative
        v -= step
        if abs(step) <= 1e-14 * abs(v):
            z = vz + v
            speed = math.sqrt(p2 + z * z)
            if speed > 1e-3 and abs(slope - v * denom0 * z / speed) < denom0 * speed:
                return v
            break
    return _momentum_fixed_point(thrust0, slope, denom0, v_par, vz, v1)


@jit(inline="always")
def _momentum_fixed_point(thrust0, slope, denom0, v_par, vz, v1):
    """:func:`_momentum_root` by :data:`SECANT_ITERATIONS` fixed-point steps from ``v_1``."""
    # v_i after i steps, from v_0 = v_1 of the fixed point. The steps are a function of v alone,
    # so once the arithmetic repeats a value the rest of the SECANT_ITERATIONS steps is known:
    # stopping there gives the same bits as running them all, in about 19 steps instead of 30.
    v = v1
    v_prev = math.nan
    for i in range(SECANT_ITERATIONS):
        speed = math.sqrt(v_par * v_par + (vz + v) ** 2)
        v_next = (thrust0 + slope * v) / (denom0 * max(speed, 1e-3))
        if v_next == v:  # a fixed point: every later step gives v
            break
        if v_next == v_prev:  # a 2-cycle: the last step lands on v_i when its parity is i's
            if (SECANT_ITERATIONS - i) % 2 == 1:
                v = v_next
            break
        v_prev, v = v, v_next
    return v


@jit(inline="always")
def _wind(z, constant, reference, z_ref, z_min, exponent):
    """Wind at height ``z`` [m] (earth frame [m/s]) from the fields of :func:`wind_e`, which
    arrive one by one: passing the whole ``Params`` counts references to its arrays."""
    wx, wy, wz = constant
    ax, ay, az = reference
    if ax != 0.0 or ay != 0.0 or az != 0.0:
        f = (max(z, z_min) / z_ref) ** exponent
        wx += f * ax
        wy += f * ay
        wz += f * az
    return wx, wy, wz


@jit
def wind_e(z, params):
    """Wind velocity at height ``z`` [m], earth frame [m/s]: constant + power law."""
    c = params
    return _wind(z, c.wind_e, c.wind_ref_e, c.wind_z_ref, c.wind_z_min, c.wind_exponent)


@jit
def wind_e_many(z, params):
    """:func:`wind_e` at each height of ``z`` (n,) [m]: an (n, 3) array [m/s]."""
    out = np.empty((z.size, 3))
    for i in range(z.size):
        out[i, 0], out[i, 1], out[i, 2] = wind_e(z[i], params)
    return out


@jit(inline="always")
def _derivatives(y, params, sep, rate, dy):
    """The right-hand side into ``dy`` (:func:`rhs`; ``sep``, ``rate``: dynamic stall's
    separation points and their rates, None without)."""
    inertia, inertia_inv = params.inertia_b, params.inertia_inv_b
    q0, q1, q2, q3 = y[6], y[7], y[8], y[9]
    wx, wy, wz = y[10], y[11], y[12]
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = _rotation(q0, q1, q2, q3)
    c = params
    gx, gy, gz = _wind(y[2], c.wind_e, c.wind_ref_e, c.wind_z_ref, c.wind_z_min, c.wind_exponent)
    ax_e = y[3] - gx
    ay_e = y[4] - gy
    az_e = y[5] - gz
    vx = r00 * ax_e + r10 * ay_e + r20 * az_e
    vy = r01 * ax_e + r11 * ay_e + r21 * az_e
    vz = r02 * ax_e + r12 * ay_e + r22 * az_e
    fx, fy, fz, mx, my, mz, _ = body_loads_lag(params, vx, vy, vz, wx, wy, wz, sep, rate)
    inv_m = 1.0 / params.mass
    dy[0] = y[3]
    dy[1] = y[4]
    dy[2] = y[5]
    dy[3] = (r00 * fx + r01 * fy + r02 * fz) * inv_m
    dy[4] = (r10 * fx + r11 * fy + r12 * fz) * inv_m
    dy[5] = (r20 * fx + r21 * fy + r22 * fz) * inv_m - params.gravity
    k = QUAT_GAIN * (1.0 - (q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3))
    dy[6] = 0.5 * (-q1 * wx - q2 * wy - q3 * wz) + k * q0
    dy[7] = 0.5 * (q0 * wx + q2 * wz - q3 * wy) + k * q1
    dy[8] = 0.5 * (q0 * wy + q3 * wx - q1 * wz) + k * q2
    dy[9] = 0.5 * (q0 * wz + q1 * wy - q2 * wx) + k * q3
    hx = inertia[0] * wx + inertia[1] * wy + inertia[2] * wz
    hy = inertia[3] * wx + inertia[4] * wy + inertia[5] * wz
    hz = inertia[6] * wx + inertia[7] * wy + inertia[8] * wz
    bx = mx - (wy * hz - wz * hy)
    by = my - (wz * hx - wx * hz)
    bz = mz - (wx * hy - wy * hx)
    dy[10] = inertia_inv[0] * bx + inertia_inv[1] * by + inertia_inv[2] * bz
    dy[11] = inertia_inv[3] * bx + inertia_inv[4] * by + inertia_inv[5] * bz
    dy[12] = inertia_inv[6] * bx + inertia_inv[7] * by + inertia_inv[8] * bz
    h2 = y[3] * y[3] + y[4] * y[4]
    dy[13] = (y[3] * dy[4] - y[4] * dy[3]) / (h2 + 1e-12)


@jit
def rhs_lag(t, y, params):
    """:func:`rhs` of a flight with dynamic stall (``params.separation_lag_chords > 0``): the 14
    floats, then each element's separation point ``f`` (``df/dt`` from the element sums)."""
    dy = np.empty(y.size)
    _derivatives(y, params, y[N_STATE:], dy[N_STATE:], dy)
    return dy


@jit
def rhs(t, y, params):
    """Right-hand side of the 6-DOF rigid-body equations (state layout in the module docstring).

    Gravity, the summed element loads, ``I·ω̇ = M − ω × (I·ω)`` with the full tensor and
    ``dq/dt = ½ q ⊗ (0, ω_b) + κ·(1 − |q|²)·q`` (κ = ``QUAT_GAIN``). The second term is
    radial: it leaves the rotation alone and pulls the length back to 1,
    ``d|q|²/dt = 2κ|q|²(1 − |q|²)``; the rotation used is that of ``q/|q|``.
    """
    dy = np.empty(N_STATE)
    _derivatives(y, params, None, None, dy)
    return dy


@jit
def static_separation(y, params):
    """Each element's static separation point ``f_st`` at the rigid-body state ``y[:14]`` (n,):
    the separation states of a release (dynamic stall, ``params.separation_lag_chords`` > 0):
    the loads of :func:`rhs` with no separation state, their ``f_st`` kept."""
    f_st = np.zeros(params.elements.shape[0])
    _derivatives(y, params, None, f_st, np.empty(N_STATE))
    return f_st


@jit
def events(t, y, params):
    """Terminal event functions (each fires when it goes from > 0 to ≤ 0).

    0. ground: ``z``;
    1. min speed: ``|v_e − wind(z)| − v_min``, the airspeed of the centre of mass;
    2. upside down: ``n_z − n_z,min`` with ``n_z`` the earth-z component of the disc normal
       (of ``q/|q|``);
    3. returned: once the heading has turned by ``|turn| ≥ return_turn`` (π), minus the rate of
       change of the horizontal distance to the release point (origin): it fires at the first
       minimum of that distance after the turn (at once if the distance is already growing).
    """
    g = np.empty(4)
    if not params.events:
        g[:] = 1.0
        return g
    g[0] = y[2]
    c = params
    gx, gy, gz = _wind(y[2], c.wind_e, c.wind_ref_e, c.wind_z_ref, c.wind_z_min, c.wind_exponent)
    ax, ay, az = y[3] - gx, y[4] - gy, y[5] - gz
    g[1] = math.sqrt(ax * ax + ay * ay + az * az) - params.v_min
    q2 = y[6] * y[6] + y[7] * y[7] + y[8] * y[8] + y[9] * y[9]
    g[2] = 1.0 - 2.0 * (y[7] * y[7] + y[8] * y[8]) / q2 - params.nz_min
    if abs(y[13]) >= params.return_turn:
        g[3] = -(y[0] * y[3] + y[1] * y[4])
    else:
        g[3] = 1.0
    return g


@jit
def disc_loads(params, speed, omega, psi, alpha):
    """Loads at one instant in the non-spinning disc frame (X back, Y advancing, Z normal).

    Blade 1 (arm 0) points along ``b(ψ) = cosψ·Y − sinψ·X``; the centre moves relative to the air
    with ``−V·X − αV·Z`` (conventions.md: ``V_z = αV``), the body spins at ``ω`` about ``Z``.
    Returns ``(lift, roll, pitch)`` = ``(F_Z, M_X, M_Y)`` [N, N·m], moments about the centre of
    mass.
    """
    gamma = psi + 0.5 * math.pi - params.blade1_azimuth
    cg, sg = math.cos(gamma), math.sin(gamma)
    vdx, vdz = -speed, -alpha * speed
    vx = cg * vdx
    vy = -sg * vdx
    _, _, fz, mx, my, _, _ = body_loads(params, vx, vy, vdz, 0.0, 0.0, omega)
    return fz, cg * mx - sg * my, sg * mx + cg * my


@jit
def revolution_mean(params, speed, omega, alpha, n_azimuth):
    """Mean of :func:`disc_loads` over ``n_azimuth`` uniform azimuths of one revolution."""
    lift = roll = pitch = 0.0
    for k in range(n_azimuth):
        a, b, c = disc_loads(params, speed, omega, 2.0 * math.pi * k / n_azimuth, alpha)
        lift += a
        roll += b
        pitch += c
    return lift / n_azimuth, roll / n_azimuth, pitch / n_azimuth
