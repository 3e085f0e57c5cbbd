"""Speed of the compiled 6-DOF BET flight versus scipy ``solve_ivp`` (RK45) on a NumPy rhs.

A plain script (``python benchmarks/bench_bet.py``), not a test: it prints, it asserts nothing
about time. The flight: the paper-typical boomerang (2 blades × 20 elements, spin-averaged
inertia), linear section constants (Cl0+ = 0.38, Clα+ = 5.3, k0 = −1, kα = +1, Cd0 = 0.01),
20 m/s, 10 Hz, θ = 75°, 12° elevation, 5 s with events off, rtol = 1e-6, atol = 1e-8.
Targets (issue 5): ≤ 20 ms per flight after warm-up, ≥ 50× faster than scipy.
"""

from __future__ import annotations

import math
import time

import numpy as np
from scipy.integrate import solve_ivp

from boomsim.models.bet import (
    PRESETS,
    LinearSection,
    discretize,
    initial_state,
    integrate_bet,
    mass_properties,
    pack_params,
)

RTOL, ATOL, T_END = 1e-6, 1e-8, 5.0


def numpy_rhs(t, y, params):
    """The equations of ``boomsim.models.bet.kernel.rhs`` (linear section without its in-plane
    lift, no wind, no inflow)."""
    elements = params.elements
    inertia = np.reshape(params.inertia_b, (3, 3))  # the kernel's row-major 9 floats
    inertia_inv = np.reshape(params.inertia_inv_b, (3, 3))
    c = params
    r_b, t_b, n_b = elements[:, 0:3], elements[:, 3:6], elements[:, 6:9]
    chord, dr = elements[:, 9], elements[:, 10]
    q0, q1, q2, q3 = y[6:10]
    rot = np.array(
        [
            [1 - 2 * (q2 * q2 + q3 * q3), 2 * (q1 * q2 - q0 * q3), 2 * (q1 * q3 + q0 * q2)],
            [2 * (q1 * q2 + q0 * q3), 1 - 2 * (q1 * q1 + q3 * q3), 2 * (q2 * q3 - q0 * q1)],
            [2 * (q1 * q3 - q0 * q2), 2 * (q2 * q3 + q0 * q1), 1 - 2 * (q1 * q1 + q2 * q2)],
        ]
    )
    omega = y[10:13]
    u = rot.T @ y[3:6] + np.cross(omega, r_b)
    vc = np.einsum("ij,ij->i", u, t_b)
    fwd = vc >= 0
    # incidence at the three-quarter chord from the edge that meets the flow
    d34 = -0.25 * chord * np.where(fwd, 1.0, -1.0)
    u34 = u + d34[:, None] * np.cross(omega, t_b)
    w = -np.einsum("ij,ij->i", u34, n_b)
    qd = 0.5 * c.rho * chord * dr
    cl0 = np.where(fwd, c.cl0, c.k0 * c.cl0)
    cla = np.where(fwd, c.cla, c.ka * c.cla)
    fn = qd * (cl0 * vc * vc + cla * w * np.abs(vc))
    ft = -qd * c.cd0 * vc * np.abs(vc)
    f_el = ft[:, None] * t_b + fn[:, None] * n_b
    p = r_b + (0.25 * chord * np.where(fwd, 1.0, -1.0))[:, None] * t_b
    force = f_el.sum(axis=0)
    moment = np.cross(p, f_el).sum(axis=0)
    dy = np.empty(14)
    dy[0:3] = y[3:6]
    dy[3:6] = rot @ force / c.mass - np.array([0.0, 0.0, c.gravity])
    wx, wy, wz = omega
    dy[6:10] = 0.5 * np.array(
        [-q1 * wx - q2 * wy - q3 * wz, q0 * wx + q2 * wz - q3 * wy,
         q0 * wy + q3 * wx - q1 * wz, q0 * wz + q1 * wy - q2 * wx]
    )  # fmt: skip
    dy[10:13] = inertia_inv @ (moment - np.cross(omega, inertia @ omega))
    dy[13] = (y[3] * dy[4] - y[4] * dy[3]) / (y[3] ** 2 + y[4] ** 2 + 1e-12)
    return dy


def _case():
    planform = PRESETS["paper-typical"]
    section = LinearSection(
        cl0_plus=0.38, cla_plus_per_rad=5.3, k0=-1.0, ka=1.0, cd0=0.01, in_plane_lift=False
    )
    params = pack_params(
        discretize(planform, 20), mass_properties(planform).spin_averaged(), section
    )
    y0 = initial_state(20.0, 2 * math.pi * 10, math.radians(75), 0.0, 1.8, math.radians(12))
    return params, y0


def run():
    """``make bench`` section: the 5 s linear-section flight, and a real returning flight."""
    import boomsim
    from boomsim.presets import returning_throw
    from run import best_of

    params, y0 = _case()
    integrate_bet(params, y0, T_END, RTOL, ATOL, use_events=False)
    ours = best_of(lambda: integrate_bet(params, y0, T_END, RTOL, ATOL, use_events=False), 7)
    base = best_of(
        lambda: solve_ivp(numpy_rhs, (0.0, T_END), y0, rtol=RTOL, atol=ATOL, args=(params,)), 1
    )
    v120 = boomsim.override(boomsim.default_config(), returning_throw("paper-v120"))
    boomsim.simulate(v120)
    real = best_of(lambda: boomsim.simulate(v120), 3)
    return [
        ("6-DOF 5 s flight, 2x20 elements, linear section (target 20 ms)", ours, base),
        ("6-DOF paper-v120 known return, polars (no baseline)", real, float("nan")),
    ]


def main() -> None:
    params, y0 = _case()
    t0 = time.perf_counter()
    integrate_bet(params, y0, T_END, RTOL, ATOL, use_events=False)
    compile_s = time.perf_counter() - t0
    runs = []
    for _ in range(20):
        t0 = time.perf_counter()
        sol = integrate_bet(params, y0, T_END, RTOL, ATOL, use_events=False)
        runs.append(time.perf_counter() - t0)
    bet_s = min(runs)
    print(f"compiled BET: first call (compile or cache load + run) {compile_s:.2f} s")
    median_ms = 1e3 * np.median(runs)
    steps = len(sol.t) - 1
    print(f"compiled BET: 5 s flight, best of 20: {1e3 * bet_s:.2f} ms (median {median_ms:.2f} ms)")
    print(f"compiled BET: {steps} steps, {sol.nfev} rhs evaluations")

    t0 = time.perf_counter()
    ref = solve_ivp(numpy_rhs, (0.0, T_END), y0, method="RK45", rtol=RTOL, atol=ATOL,
                    args=(params,))  # fmt: skip
    scipy_s = time.perf_counter() - t0
    print(f"scipy RK45 + NumPy rhs: {scipy_s:.2f} s, {ref.t.size - 1} steps, {ref.nfev} rhs")
    print(f"speed-up: {scipy_s / bet_s:.0f}x (targets: <= 20 ms, >= 50x)")
    diff = np.abs(ref.y[0:3, -1] - sol.y[-1, 0:3]).max()
    print(f"same equations: |Δ position| at t = 5 s: {diff:.2e} m")


if __name__ == "__main__":
    main()
