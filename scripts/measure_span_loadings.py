"""Load distributions tried against the vortex lattice and not chosen (docs/validation-aero.md,
"The lifting line along the span").

    python scripts/measure_span_loadings.py [--uniform-onset] [--per-azimuth] [--moment-harmonic]

Each flies the element sum of the two flat-plate boomerangs of the aerodynamic reference
(``tests/reference/_boomerangs.py``) at the 24 stored states of
``tests/data/aero_reference/uvlm_reference.json`` and prints the normalised RMS errors as
``test_inflow_choice.py`` does:

* ``--uniform-onset``: each arm's lifting line solved in a uniform onset flow (a wing's) instead
  of the spin's, the model's element table otherwise;
* ``--per-azimuth``: a numpy element sum of the linear flat plate (equal to the kernel's to
  1e-16 with the elliptic factor, checked first) whose arms' circulations are solved at every
  azimuth in their own onset flow, ``Γ = (I + diag(½a₀c)·W)⁻¹·Γ_2D`` on the element grid;
* ``--moment-harmonic``: Pitt–Peters' moment-driven lateral inflow harmonic
  ``λ_s = 4·C_L/(V_T·(1 + cos χ))`` added to the default by fixed-point iteration through the
  element sum's lateral gradient.

No option: all three. A few minutes on 2 cores (the per-azimuth sum is plain numpy).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "reference"))

import _boomerangs as B  # noqa: E402

from boomsim.models.bet import aero  # noqa: E402
from boomsim.models.bet import kernel as K  # noqa: E402
from boomsim.models.bet import params as P  # noqa: E402
from boomsim.models.bet.lifting_line import lifting_line_ratio  # noqa: E402

REFERENCE = ROOT / "tests" / "data" / "aero_reference" / "uvlm_reference.json"
DEFAULT = "pitt-peters, lifting line, couple"
ELLIPTIC = "pitt-peters, finite span, couple"
N_AZIMUTH = 72


def errors(states, loads) -> dict[str, float]:
    """Normalised RMS error of each load and of the force and moment vectors."""
    out = {}
    for load in B.LOADS:
        ref = np.array([s["loads"][load] for s in states])
        val = np.array([x[load] for x in loads])
        out[load] = float(np.sqrt(np.sum((val - ref) ** 2) / np.sum(ref**2)))
    for vector, keys in B.VECTORS.items():
        ref = np.array([[s["loads"][k] for k in keys] for s in states])
        val = np.array([[x[k] for k in keys] for x in loads])
        out[vector] = float(np.sqrt(np.sum((val - ref) ** 2) / np.sum(ref**2)))
    return out


def average(body, speed, incidence, omega) -> dict[str, float]:
    """Revolution mean of ``body(v_body, ω_body) -> (F, M)``, disc frame (as _boomerangs)."""
    vi = B.v_inf(speed, incidence)
    f = np.zeros(3)
    m = np.zeros(3)
    for psi in 2.0 * math.pi * np.arange(N_AZIMUTH) / N_AZIMUTH:
        rot = B._rot(psi)
        force, moment = body(rot.T @ (-vi), np.array([0.0, 0.0, float(omega)]))
        f += rot @ force
        m += rot @ moment
    return B.loads_dict(f / N_AZIMUTH, m / N_AZIMUTH)


def kernel_body(params):
    def body(v, om):
        out = K.body_loads(params, *map(float, v), *map(float, om))
        return np.array(out[:3]), np.array(out[3:6])

    return body


def uniform_onset_columns(geometry, lift_slope, on, loading="elliptic"):
    """The lifting-line columns with a uniform onset flow along each arm."""
    n = geometry.dr.size
    k, f = np.zeros(n), np.ones(n)
    for arm in range(int(geometry.arm.max()) + 1):
        idx = np.flatnonzero(geometry.arm == arm)
        dr = geometry.dr[idx]
        s = np.cumsum(dr) - 0.5 * dr
        chord = geometry.chord[idx]
        ratio = lifting_line_ratio(
            float(dr.sum()), lambda y, c=chord, s=s: np.interp(y, s, c), np.ones_like, lift_slope, s
        )
        f[idx] = ratio
        k[idx] = (1.0 - ratio) / (ratio * lift_slope)
    return np.column_stack([k, f])


class PerAzimuth:
    """The linear flat plate's element sum in numpy, each arm's circulation solved per state."""

    def __init__(self, params, n_arms, full):
        self.p, self.full = params, full
        e = params.elements
        m = e.shape[0] // n_arms
        self.blocks = []
        for a in range(n_arms):
            idx = np.arange(a * m, (a + 1) * m)
            dr = e[idx, 10]
            s = np.cumsum(dr) - 0.5 * dr
            edges = np.concatenate([[s[0] - 0.5 * dr[0]], s + 0.5 * dr])
            w = (1.0 / (s[:, None] - edges[None, :-1]) - 1.0 / (s[:, None] - edges[None, 1:])) / (
                4.0 * math.pi
            )
            self.blocks.append((idx, np.linalg.inv(np.eye(m) + (math.pi * e[idx, 9])[:, None] * w)))

    def loads(self, v, om, inflow):
        p, e = self.p, self.p.elements
        v0, kx, ex, radius = inflow
        r, t, nrm, ax, chord = e[:, 0:3], e[:, 3:6], e[:, 6:9], e[:, 13:16], e[:, 9]
        u = v[None, :] + np.cross(om[None, :], r)
        u[:, 2] += v0 * (1.0 + kx * (r[:, 0] * ex[0] + r[:, 1] * ex[1]) / radius)
        vc = (u * t).sum(1)
        w = -(u * nrm).sum(1)
        s = np.where(vc >= 0.0, 1.0, -1.0)
        x = np.clip(vc / p.switch_band, -1.0, 1.0)
        sb = np.where(np.abs(vc) >= p.switch_band, s, 0.5 * x * (3.0 - x * x))
        w = w + 0.25 * chord * s * (ax @ om)
        qd = p.rho * e[:, 12]
        avc = s * vc
        gp = p.cl0 * avc + p.cla * w
        gm = p.k0 * p.cl0 * avc + p.ka * p.cla * w
        g = np.where(s > 0.0, gp, gm)
        if not self.full:  # the kernel's arithmetic with the element table's factors
            kk, f = e[:, 18], e[:, 19]
            a = 0.5 * (1.0 + sb)
            lift = qd * f * avc * g
            ft = -qd * p.cd0 * vc * avc - qd * kk * f * f * (a * gp * gp - (1.0 - a) * gm * gm)
            ft += qd * f * w * (a * gp - (1.0 - a) * gm)
        else:
            gamma2 = 0.5 * chord * s * g
            gamma3 = np.empty_like(gamma2)
            for idx, inverse in self.blocks:
                gamma3[idx] = inverse @ gamma2[idx]
            g3 = 2.0 * gamma3 / (chord * s)
            lift = qd * avc * g3
            ft = -qd * p.cd0 * vc * avc - sb * qd * g3 * (g - g3) / p.cla + sb * qd * w * g3
        lever = np.where(vc != 0.0, 0.75 * chord * lift / np.where(vc != 0.0, np.abs(vc), 1.0), 0.0)
        couple = lever * (u * ax).sum(1)
        force = ft[:, None] * t + lift[:, None] * nrm
        point = r + (0.25 * chord * s)[:, None] * t
        return force.sum(0), np.cross(point, force).sum(0) - (couple[:, None] * t).sum(0)

    def __call__(self, v, om):
        p = self.p
        force, moment = self.loads(v, om, (0.0, 0.0, (1.0, 0.0), 1.0))
        radius = math.sqrt(p.disc_area / math.pi)
        v_par = math.hypot(v[0], v[1])
        ex = (-v[0] / v_par, -v[1] / v_par)
        tip = max(abs(om[2]) * radius, 1e-6)
        v0 = 0.0
        for _ in range(p.inflow_iterations):
            v0 = force[2] / (2.0 * p.rho * p.disc_area * max(math.hypot(v_par, v[2] + v0), 1e-3))
            kx, _ = K.inflow_gradient(v_par / tip, (v[2] + v0) / tip)
            force, moment = self.loads(v, om, (v0, kx, ex, radius))
        return force, moment


def moment_harmonic_body(params):
    """The default's element sum with Pitt–Peters' roll-moment-driven lateral harmonic."""

    def body(v, om):
        vx, vy, vz = map(float, v)
        wx, wy, wz = map(float, om)
        still = (1.0, 0.0)
        loads = aero._element_sum(
            params, vx, vy, vz, wx, wy, wz, (0.0, 0.0, 0.0, still, still, 1.0)
        )
        radius = math.sqrt(params.disc_area / math.pi)
        v_par = math.hypot(vx, vy)
        ex = (-vx / v_par, -vy / v_par)
        ey = (-ex[1], ex[0])  # the advancing side
        tip = max(abs(wz) * radius, 1e-6)
        v0 = ky = 0.0
        for _ in range(12):
            v0 = loads[2] / (
                2.0 * params.rho * params.disc_area * max(math.hypot(v_par, vz + v0), 1e-3)
            )
            mu, lam = v_par / tip, (vz + v0) / tip
            kx, _ = K.inflow_gradient(mu, lam)
            if v0 > 0.0:
                hyp = math.hypot(mu, lam)
                roll = loads[3] * ex[0] + loads[4] * ex[1]
                c_roll = roll / (params.rho * params.disc_area * tip**2 * radius)
                ky = 4.0 * c_roll / (hyp * (1.0 + abs(lam) / hyp)) * tip / v0
            loads = aero._element_sum(params, vx, vy, vz, wx, wy, wz, (v0, kx, ky, ex, ey, radius))
        return np.array(loads[:3]), np.array(loads[3:6])

    return body


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for flag in ("--uniform-onset", "--per-azimuth", "--moment-harmonic"):
        parser.add_argument(flag, action="store_true")
    args = parser.parse_args(argv)
    every = not (args.uniform_onset or args.per_azimuth or args.moment_harmonic)
    reference = json.loads(REFERENCE.read_text())
    print("| loading | boomerang | " + " | ".join([*B.LOADS, *B.VECTORS]) + " |")
    for bname, b in B.BOOMERANGS.items():
        states = [s for s in reference["states"] if s["boomerang"] == bname]

        def row(name, body, states=states, bname=bname):
            loads = [
                average(body, s["speed_mps"], s["incidence_deg"], s["spin_radps"]) for s in states
            ]
            err = errors(states, loads)
            print(
                f"| {name} | {bname} | " + " | ".join(f"{v:.3f}" for v in err.values()) + " |",
                flush=True,
            )

        row("default (lifting line, spin's onset)", kernel_body(B.bet_params(b, DEFAULT)))
        if every or args.uniform_onset:
            saved = P.lifting_line_columns
            P.lifting_line_columns = uniform_onset_columns
            try:
                params = B.bet_params(b, DEFAULT)
            finally:
                P.lifting_line_columns = saved
            row("lifting line, uniform onset", kernel_body(params))
        if every or args.per_azimuth:
            elliptic = B.bet_params(b, ELLIPTIC)
            check = PerAzimuth(elliptic, b.n_arms, full=False)
            s0 = states[0]
            vb = -B.v_inf(s0["speed_mps"], s0["incidence_deg"])
            om = np.array([0.0, 0.0, float(s0["spin_radps"])])
            ours, theirs = check(vb, om), kernel_body(elliptic)(vb, om)
            assert np.allclose(ours[0], theirs[0], atol=1e-12) and np.allclose(
                ours[1], theirs[1], atol=1e-12
            )
            row("lifting line solved at every azimuth", PerAzimuth(elliptic, b.n_arms, full=True))
        if every or args.moment_harmonic:
            row(
                "default + Pitt–Peters moment harmonic",
                moment_harmonic_body(B.bet_params(b, DEFAULT)),
            )
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
