"""The paper's level-flight model (Section IV, Eqs 21–27), compiled.

State ``y`` (9): ``x, y`` [m] horizontal position (earth frame), ``V`` [m/s] speed, ``β`` [rad]
velocity heading (unwrapped), ``θ`` [rad] nutation, ``θ̇`` [rad/s], ``φ`` [rad] precession (azimuth
of the forward node direction), ``φ̇`` [rad/s], ``ω`` [rad/s] body spin (``ψ̇ + φ̇·cosθ``).

Translational motion, Eqs 21–24: the vertical part of the lift balances the weight, so its
horizontal part is ``m·g·tanθ`` along ``(−sinφ, cosφ)``. Written for speed and heading,
``V̇ = g·tanθ·sin(β − φ) − D/m`` and ``β̇ = g·tanθ·cos(β − φ)/V`` — the same as Eqs 23–24 plus the
averaged profile drag ``D`` (zero when drag is off).

Angular motion, Eqs 25–27 with ``I_X = I_Y = I``:

* ``I·θ̈ = M_X + I·φ̇²·sinθ·cosθ − I_z·φ̇·sinθ·ω``                       (Eq. 25)
* ``I·sinθ·φ̈ = M_Y + I_z·θ̇·ω − 2·I·θ̇·φ̇·cosθ``                          (Eq. 26)
* ``I_z·ω̇ = M_Z``                                                     (Eq. 27)

with the averaged moments at the current χ = Rω/V and the disc angle of attack α = 0:
``M_X = N·½ρV²R²C·Cl0+·C_MX0``, ``M_Y = s·N·½ρV²RC·R_offset·Cl0+·C_MY0`` (``s`` the
pitching-moment scale), ``M_Z = −N·½ρV²R²C·Cd0·C_Q``.

Parameters are a float array indexed by the ``P_*`` constants. The flight driver is
:func:`boomsim.kernels.paper_flight.fly`.
"""

from __future__ import annotations

import math

import numpy as np

from boomsim.aero.averaged import roll_pitch_drag_scalar
from boomsim.kernels._jit import jit

# State layout
S_X, S_Y, S_V, S_BETA, S_THETA, S_THETA_DOT, S_PHI, S_PHI_DOT, S_OMEGA = range(9)
N_STATE = 9

# Parameter layout
(
    P_G,
    P_MASS,
    P_IZ,
    P_IX,
    P_BLADES,
    P_RHO,
    P_RADIUS,
    P_CHORD,
    P_OFFSET,
    P_CL0,
    P_K0,
    P_KA,
    P_CD0,
    P_MY_SCALE,
    P_V_MIN,
    P_THETA_MIN,
    P_OMEGA_MIN,
    P_X0,
    P_Y0,
    P_BETA0,
    P_PHASE,
) = range(21)
N_PARAMS = 21

#: Event indices (the meaning of event 0 depends on the phase).
EV_TURN_OR_RETURN, EV_DISC_FLAT, EV_UPSIDE_DOWN, EV_SPEED_LOW, EV_SPIN_LOW = range(5)


@jit
def loads(chi, q_r, p):
    """Averaged ``(M_X, M_Y, M_Z, D)`` [N·m, N] at spin ratio ``chi``; ``q_r = N·½ρV²RC`` [N].

    With α = 0 only the basic (Cl0+) parts enter; kα has no effect in this model.
    """
    c_mx0, c_my0, c_drag, c_spin = roll_pitch_drag_scalar(chi, p[P_K0])
    m_x = q_r * p[P_RADIUS] * p[P_CL0] * c_mx0
    m_y = p[P_MY_SCALE] * q_r * p[P_OFFSET] * p[P_CL0] * c_my0
    m_z = -q_r * p[P_RADIUS] * p[P_CD0] * c_spin
    return m_x, m_y, m_z, q_r * p[P_CD0] * c_drag


@jit
def rhs(t, y, p):
    """Right-hand side of Eqs 23–27 (plus averaged drag), ``f(t, y, params)``."""
    speed = y[S_V]
    beta = y[S_BETA]
    theta = y[S_THETA]
    theta_dot = y[S_THETA_DOT]
    phi = y[S_PHI]
    phi_dot = y[S_PHI_DOT]
    omega = y[S_OMEGA]
    g = p[P_G]
    iz = p[P_IZ]
    ix = p[P_IX]
    sin_t = math.sin(theta)
    cos_t = math.cos(theta)
    tan_t = sin_t / cos_t
    q_r = p[P_BLADES] * 0.5 * p[P_RHO] * speed * speed * p[P_RADIUS] * p[P_CHORD]
    chi = p[P_RADIUS] * max(omega, 0.0) / speed
    m_x, m_y, m_z, drag = loads(chi, q_r, p)
    out = np.empty(N_STATE)
    out[S_X] = speed * math.cos(beta)
    out[S_Y] = speed * math.sin(beta)
    out[S_V] = g * tan_t * math.sin(beta - phi) - drag / p[P_MASS]
    out[S_BETA] = g * tan_t * math.cos(beta - phi) / speed
    out[S_THETA] = theta_dot
    out[S_THETA_DOT] = (
        m_x + ix * phi_dot * phi_dot * sin_t * cos_t - iz * phi_dot * sin_t * omega
    ) / ix
    out[S_PHI] = phi_dot
    out[S_PHI_DOT] = (m_y + iz * theta_dot * omega - 2.0 * ix * theta_dot * phi_dot * cos_t) / (
        ix * sin_t
    )
    out[S_OMEGA] = m_z / iz
    return out


@jit
def events(t, y, p):
    """Terminal events; each fires when its value goes from > 0 to ≤ 0."""
    g = np.empty(5)
    if p[P_PHASE] == 0.0:
        g[EV_TURN_OR_RETURN] = math.pi - (y[S_BETA] - p[P_BETA0])
    else:  # minus the rate of change of the distance from the release point
        dx = y[S_X] - p[P_X0]
        dy = y[S_Y] - p[P_Y0]
        g[EV_TURN_OR_RETURN] = -(dx * math.cos(y[S_BETA]) + dy * math.sin(y[S_BETA]))
    g[EV_DISC_FLAT] = y[S_THETA] - p[P_THETA_MIN]
    g[EV_UPSIDE_DOWN] = (math.pi - p[P_THETA_MIN]) - y[S_THETA]
    g[EV_SPEED_LOW] = y[S_V] - p[P_V_MIN]
    g[EV_SPIN_LOW] = y[S_OMEGA] - p[P_OMEGA_MIN]
    return g
