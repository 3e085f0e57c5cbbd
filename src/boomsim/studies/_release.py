"""The 6-DOF loads at release, averaged over the spin phase, and the closed forms of thin-blade
theory they are held against (the ``balance`` and ``hess`` cases of :mod:`.validation`;
docs/validation.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from boomsim.config import Config, default_config, override

__all__ = [
    "BALANCE_RTOL",
    "HESS_RTOL",
    "HESS_SPEEDS_MPS",
    "HESS_SPINS_HZ",
    "ReleaseLoads",
    "hess_radii",
    "hess_radius",
    "launch_balance",
    "release_loads",
    "release_rates",
    "thin_blade_balance",
]


@dataclass(frozen=True)
class ReleaseLoads:
    """Aerodynamic loads of the 6-DOF model averaged over the spin phase (:func:`release_loads`),
    in the body frame of the state, with that state's body velocity and rates and the mass."""

    force_b: np.ndarray  # [N]
    moment_b: np.ndarray  # [N·m]
    velocity_b: np.ndarray  # [m/s]
    omega_b: np.ndarray  # [rad/s]
    mass: Any  # MassProperties


def release_loads(config: Config, n_phase: int = 72, state: np.ndarray | None = None):
    """The 6-DOF loads at ``state`` (default: the release state of ``config``'s throw),
    averaged over the spin phase in the frame that turns with the velocity and the transverse
    rates: the body is turned by ψ about its normal, the loads are turned back. Returns a
    :class:`ReleaseLoads`."""
    from boomsim.models.bet import kernel
    from boomsim.models.bet.model import initial_state_of, mass_properties_of, params_of

    params = params_of(config)
    y0 = initial_state_of(config) if state is None else np.asarray(state, dtype=float)
    rot = np.array(kernel.rotation_matrix(*y0[6:10]))  # body -> earth
    vb = rot.T @ y0[3:6]
    wb = np.array(y0[10:13], dtype=float)
    total = np.zeros(6)
    for psi in np.linspace(0.0, 2.0 * math.pi, n_phase, endpoint=False):
        c, s = math.cos(psi), math.sin(psi)
        v = (c * vb[0] - s * vb[1], s * vb[0] + c * vb[1], vb[2])
        w = (c * wb[0] - s * wb[1], s * wb[0] + c * wb[1], wb[2])
        loads = np.array(kernel.body_loads(params, *v, *w)[:6])
        for a in (0, 3):  # back into the frame where the body velocity is vb
            x, y = loads[a], loads[a + 1]
            loads[a], loads[a + 1] = c * x + s * y, -s * x + c * y
        total += loads
    total /= n_phase
    return ReleaseLoads(total[:3], total[3:], vb, wb, mass_properties_of(config))


def _release_average(config: Config, n_phase: int):
    r = release_loads(config, n_phase)
    return np.concatenate([r.force_b, r.moment_b]), r.velocity_b, r.omega_b, r.mass


def launch_balance(config: Config, n_phase: int = 72) -> tuple[float, float]:
    """Precession rate of the disc and turn rate of the path at the release state [rad/s].

    The aerodynamic loads of the 6-DOF model at the release state, averaged over the spin phase
    in the frame that turns with the velocity: the rolling moment ``M`` precesses the disc at
    ``|M| / (I_z ω)``; the force along the normal turns the path at ``F_z / (m V)``. A disc that
    is to stay aligned with its path needs the two equal.
    """
    total, vb, w, mass = _release_average(config, n_phase)
    precession = math.hypot(total[3], total[4]) / (mass.inertia_b[2, 2] * w[2])
    turn = total[2] / (mass.mass_kg * float(np.linalg.norm(vb)))
    return precession, turn


def release_rates(config: Config, n_phase: int = 72) -> tuple[float, float, float]:
    """``(φ̇, θ̇, turn)`` at the release of a flat disc [rad/s]: the precession about the rolling
    axis ``X`` (backward along the in-plane velocity) ``M_X/(I_z·ω)``, the rate ``M_Y/(I_z·ω)``
    at which the pitching moment tilts the disc (about ``Y = Z × X``), and ``F_z/(m·V)``.

    For a vertical disc ``φ̇`` turns the normal about the vertical (the heading's precession)
    and ``M_Y`` rolls the disc away from vertical.
    """
    total, vb, w, mass = _release_average(config, n_phase)
    x_b = -np.array([vb[0], vb[1], 0.0]) / math.hypot(vb[0], vb[1])
    y_b = np.cross((0.0, 0.0, 1.0), x_b)
    spin_inertia = mass.inertia_b[2, 2] * w[2]
    return (
        float(total[3:6] @ x_b) / spin_inertia,
        float(total[3:6] @ y_b) / spin_inertia,
        total[2] / (mass.mass_kg * float(np.linalg.norm(vb))),
    )


def thin_blade_balance(config: Config) -> float:
    """Precession over turn rate of radial thin blades from the hub, k0 = +1, at zero disc
    incidence: ``(2R²/(3k²)) / (1 + 2χ²/3)`` with ``k² = I_z/m`` and ``χ = ωR/V``.

    Lift ``N·½ρC·Cl0·R·(V²/2 + ω²R²/3)``, rolling moment ``N·½ρC·Cl0·VωR³/3`` (the
    spin-phase averages of ``(V cos ψ + ωr)²`` and of its moment arm ``r cos ψ``).
    """
    from boomsim.models.bet.model import mass_properties_of, planform_of

    mass = mass_properties_of(config)
    radius = max(arm.length_m for arm in planform_of(config).effective_arms())  # from the hub
    chi = config.throw.spin_radps * radius / config.throw.speed_mps
    k2 = mass.inertia_b[2, 2] / mass.mass_kg
    return (2.0 * radius**2 / (3.0 * k2)) / (1.0 + 2.0 * chi**2 / 3.0)


#: Agreement of the element sum with the thin-blade closed form for blades of chord R/37.5: the
#: span rule integrates the quadratic span loading exactly, and the force's quarter-chord lever
#: (which the closed form leaves out) is 0.02 % there (measured); at the paper's chord (R/3.75)
#: it is 2 %. The band is 2.5 times the measured 0.02 %.
BALANCE_RTOL = 5e-4


def _thin_blade_config(changes: dict | None = None, chord_m: float | None = 0.004) -> Config:
    """The ``paper-typical`` planform (with ``chord_m``, default 4 mm: chord ≪ radius, as the
    balance's closed form assumes; ``None`` keeps the preset's 0.04 m), a linear section Cl0 0.4
    with k0 = kα = +1, no drag, no induced inflow, no lifting-line loss and no spanwise couple
    (the closed forms have none of them)."""
    import tomllib

    from boomsim.config import config_from_dict
    from boomsim.presets import preset_text

    data = override(
        default_config(),
        {
            "model.name": "bet",
            "section.mode": "constants",
            "section.k0": 1.0,
            "section.k_alpha": 1.0,
            "section.cd0": 0.0,
            "model.induced_inflow": False,
            "model.finite_span": False,
            "model.spanwise_couple": False,
            "model.element_placement": "gauss",  # exact for the quadratic span loading
            **(changes or {}),
        },
    ).to_dict()
    data["boomerang"] = tomllib.loads(preset_text("paper-typical"))["boomerang"]
    for arm in data["boomerang"]["arms"] if chord_m is not None else ():
        arm["root_chord_m"] = chord_m
    return config_from_dict(data)


def hess_radius(config: Config) -> float:
    """Hess's (1975) path radius of a vertical disc of thin radial blades, k0 = +1 [m]:
    ``6·I_z / (N·ρ·C·Cl0·R³)``.

    Each blade's rolling moment ``½ρV²·R·C·R·Cl0·χ/3 = ½ρ·V·ω·R³·C·Cl0/3`` precesses the disc at
    ``M/(I_z·ω)`` (Euler's equation at θ = 90°, where the ``I·φ̇²·cosθ`` term vanishes); a path
    that keeps pace with it has the radius ``V/φ̇``, in which V and ω cancel.
    """
    from boomsim.models.bet.model import mass_properties_of, planform_of

    arms = planform_of(config).effective_arms()
    radius = max(arm.length_m for arm in arms)
    chord = arms[0].root_chord_m
    i_z = mass_properties_of(config).inertia_b[2, 2]
    rho = config.air.density_kgpm3
    return 6.0 * i_z / (len(arms) * rho * chord * config.section.cl0_plus * radius**3)


#: Hess's throws: a vertical disc at three speeds and three spins (χ = 0.16–1.4).
HESS_SPEEDS_MPS = (10.0, 20.0, 30.0)
HESS_SPINS_HZ = (5.0, 10.0, 15.0)
#: Agreement of V/φ̇ from the element sum with Hess's closed form: the Gauss span rule
#: integrates the rolling moment's quadratic span loading exactly and the quarter-chord lever of
#: the force averages out of M_X over the spin phase, so the law holds to rounding (measured
#: ≤ 7e-16 over the nine throws); the band leaves room for rounding on any CPU.
HESS_RTOL = 1e-12


def hess_radii() -> tuple[float, np.ndarray, np.ndarray, np.ndarray]:
    """Hess's radius and, over :data:`HESS_SPEEDS_MPS` × :data:`HESS_SPINS_HZ` (rows: speeds,
    columns: spins), at the release of a vertical disc of the ``paper-typical`` planform (chord
    0.04 m): the radius of the steady circle ``V/φ̇`` [m], the lift's own radius ``V/turn =
    mV²/L`` [m], and the roll rate over the precession ``θ̇/φ̇`` from the pitching moment [-]."""
    shape = (len(HESS_SPEEDS_MPS), len(HESS_SPINS_HZ))
    circle, lift_radius, roll = np.empty(shape), np.empty(shape), np.empty(shape)
    theory = math.nan
    for i, speed in enumerate(HESS_SPEEDS_MPS):
        for j, spin in enumerate(HESS_SPINS_HZ):
            config = _thin_blade_config(
                {
                    "throw.speed_mps": speed,
                    "throw.spin_hz": spin,
                    "throw.launch_angle_deg": 90.0,
                    "throw.elevation_deg": 0.0,
                    "throw.disc_aoa_deg": 0.0,
                },
                chord_m=None,
            )
            precession, tilt, turn = release_rates(config)
            circle[i, j], lift_radius[i, j] = speed / precession, speed / turn
            roll[i, j] = tilt / precession
            theory = hess_radius(config)
    return theory, circle, lift_radius, roll
