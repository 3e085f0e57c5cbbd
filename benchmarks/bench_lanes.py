"""Many flights' element sums in SIMD lanes: is issue 22's last lever worth a lockstep integrator?

A plain script (``python benchmarks/bench_lanes.py``): it prints, it asserts nothing about time.
The prototype :func:`sum_lanes` evaluates the element sum of one boomerang for ``K`` flight
states at once, the elements in the outer loop and the flights (lanes) in the inner one, so that
the inner loop has one element's constants and can run in the CPU's vector lanes. It is the
arithmetic of ``models.bet.aero._element_sum_phased`` written lane by lane: every table look-up
a gather, every branch a select; the index fix-ups of the scalar code's ``while`` loops are one
step each (the incidence grid is uniform, so the computed index is off by at most one; checked
against the scalar code below). What it leaves out: the rotational-stall option and the states
inside the edge switch's band (the scalar code's second flow), which a lockstep integrator would
hand to the scalar sum; lanes with an element in the band are counted and left out of the
comparison.

It checks each lane's six loads against the scalar sum (``aero._element_sum``, which runs
``_element_sum_phased`` for these tabulated sections) at the same state (printed: the
largest difference in units of the last place), then times, in one process, interleaved, best
of 7: the scalar sum called once per state and :func:`sum_lanes` for 8, 16 and 32 lanes, in ns
per state. States are drawn around two known returns (``paper-v120``'s kernel, the issue's Monte
Carlo) and a tri-blader with the default aerodynamics (lifting line, induced angle, couple,
inflow gradient).
"""

from __future__ import annotations

import math
import time

import numba
import numpy as np

from boomsim.config import default_config, override
from boomsim.models.bet import aero
from boomsim.models.bet.element import atan2
from boomsim.models.bet.model import _params
from boomsim.models.bet.params import with_scratch
from boomsim.presets import returning_throw

OPTS = {"cache": False, "error_model": "numpy"}


@numba.njit(inline="always", **OPTS)
def _table_index(grid0, alpha0, alpha1, alpha_scale, m_alpha, a):
    """``(lo, f)`` of the incidence ``a`` on the uniform grid, as the scalar code finds them."""
    lo = min(max(int((a - alpha0) * alpha_scale), 0), m_alpha - 2)
    lo = lo - 1 if grid0[lo] > a else lo
    lo = lo + 1 if grid0[lo + 1] <= a else lo
    lo = min(max(lo, 0), m_alpha - 2)
    f = (a - grid0[lo]) / (grid0[lo + 1] - grid0[lo])
    f = 0.0 if a <= alpha0 else f
    f = 1.0 if a >= alpha1 else f
    lo = 0 if a <= alpha0 else lo
    lo = m_alpha - 2 if a >= alpha1 else lo
    return lo, f


@numba.njit(**OPTS)
def sum_lanes(p, state, inflow, work, out, banded):
    """Element sums of ``K`` states: ``state`` (6, K) = v_b, ω_b; ``inflow`` (5, K) = v_0 and the
    gradient's four products ``kx·e_x/R``, ``ky·e_y/R`` (zero without it); ``work`` (14, n, K)
    scratch; ``out`` (6, K) the loads; ``banded`` (K,) set to 1 where an element is inside the
    switch band (left to the scalar sum: its loads here are the forward flow's only). Returns the
    number of (element, lane) pairs inside the band."""
    elements, polars, log_re = p.elements, p.polars, p.log_re
    n = elements.shape[0]
    k_lanes = state.shape[1]
    rho, viscosity, band = p.rho, p.viscosity, p.switch_band
    finite = p.finite_span
    as_angle = finite and p.induced_angle
    couple = p.spanwise_couple
    m_alpha = polars.shape[2]
    grid0 = polars[0, 0]
    alpha0 = grid0[0]
    alpha1 = grid0[m_alpha - 1]
    alpha_scale = (m_alpha - 1) / (alpha1 - alpha0)
    in_band = 0
    for i in range(n):
        rx, ry, rz = elements[i, 0], elements[i, 1], elements[i, 2]
        tx, ty, tz = elements[i, 3], elements[i, 4], elements[i, 5]
        nx, ny, nz = elements[i, 6], elements[i, 7], elements[i, 8]
        chord, twist, qd = elements[i, 9], elements[i, 11], rho * elements[i, 12]
        sx, sy, sz = elements[i, 13], elements[i, 14], elements[i, 15]
        t0, k_re = int(elements[i, 16]), int(elements[i, 17])
        k_ind, f_span = elements[i, 18], elements[i, 19]
        for k in range(k_lanes):  # kinematics
            vx, vy, vz = state[0, k], state[1, k], state[2, k]
            wx, wy, wz = state[3, k], state[4, k], state[5, k]
            v0 = inflow[0, k]
            v_i = v0 * (1.0 + inflow[1, k] * rx + inflow[2, k] * ry + inflow[3, k] * rx
                        + inflow[4, k] * ry)  # fmt: skip
            ux = vx + wy * rz - wz * ry
            uy = vy + wz * rx - wx * rz
            uz = vz + wx * ry - wy * rx + v_i
            vc = ux * tx + uy * ty + uz * tz
            w = -(ux * nx + uy * ny + uz * nz)
            xb = vc / band
            s = 0.5 * xb * (3.0 - xb * xb)
            s = -1.0 if vc <= -band else s
            s = 1.0 if vc >= band else s
            spin = wx * sx + wy * sy + wz * sz
            w += 0.25 * chord * s * spin
            sg = -1.0 if s == -1.0 else 1.0
            work[0, i, k] = vc
            work[1, i, k] = w
            u = math.sqrt(vc * vc + w * w)
            work[2, i, k] = u
            work[3, i, k] = s
            work[4, i, k] = sg * twist + atan2(w, sg * vc)
            work[9, i, k] = ux * sx + uy * sy + uz * sz
        if k_re > 1:  # the Reynolds tables: each lane's interval j (row 11) and weight g (12)
            last = t0 + k_re - 1
            for k in range(k_lanes):  # the logarithm: a library call, one lane at a time
                work[10, i, k] = math.log(rho * work[2, i, k] * chord / viscosity)
            for k in range(k_lanes):
                work[11, i, k] = t0
            for q in range(1, k_re - 1):  # the last table at or below (the scalar while loop)
                for k in range(k_lanes):
                    work[11, i, k] = t0 + q if log_re[t0 + q] <= work[10, i, k] else work[11, i, k]
            for k in range(k_lanes):
                lre = work[10, i, k]
                jj = int(work[11, i, k])
                gg = (lre - log_re[jj]) / (log_re[jj + 1] - log_re[jj])
                inside = lre > log_re[t0]
                work[11, i, k] = last - 1 if lre >= log_re[last] else (jj if inside else t0)
                work[12, i, k] = 1.0 if lre >= log_re[last] else (gg if inside else 0.0)
        else:
            for k in range(k_lanes):
                work[11, i, k] = t0
                work[12, i, k] = 0.0
        for k in range(k_lanes):  # the tables
            vc, w, u, s = work[0, i, k], work[1, i, k], work[2, i, k], work[3, i, k]
            j, g = int(work[11, i, k]), work[12, i, k]
            flow = 1 if s == -1.0 else 0
            sg = -1.0 if s == -1.0 else 1.0
            a = work[4, i, k]
            wrapped = a - 2.0 * math.pi * math.floor((a + math.pi) / (2.0 * math.pi))
            a = wrapped if a < -math.pi or a >= math.pi else a
            lo, f = _table_index(grid0, alpha0, alpha1, alpha_scale, m_alpha, a)
            r = j + flow * k_re
            cl = polars[r, 1, lo] + f * (polars[r, 1, lo + 1] - polars[r, 1, lo])
            cd = polars[r, 2, lo] + f * (polars[r, 2, lo + 1] - polars[r, 2, lo])
            cm = polars[r, 3, lo] + f * (polars[r, 3, lo + 1] - polars[r, 3, lo])
            r1 = r + 1 if g != 0.0 else r
            cl1 = polars[r1, 1, lo] + f * (polars[r1, 1, lo + 1] - polars[r1, 1, lo])
            cd1 = polars[r1, 2, lo] + f * (polars[r1, 2, lo + 1] - polars[r1, 2, lo])
            cm1 = polars[r1, 3, lo] + f * (polars[r1, 3, lo + 1] - polars[r1, 3, lo])
            cl = cl + g * (cl1 - cl) if g != 0.0 else cl
            cd = cd + g * (cd1 - cd) if g != 0.0 else cd
            cm = cm + g * (cm1 - cm) if g != 0.0 else cm
            if as_angle:
                a_i = k_ind * f_span * cl
                b = a - a_i
                lo, f = _table_index(grid0, alpha0, alpha1, alpha_scale, m_alpha, b)
                cl = polars[r, 1, lo] + f * (polars[r, 1, lo + 1] - polars[r, 1, lo])
                cl1 = polars[r1, 1, lo] + f * (polars[r1, 1, lo + 1] - polars[r1, 1, lo])
                cl = cl + g * (cl1 - cl) if g != 0.0 else cl
                cd += a_i * cl
            elif finite:
                cl *= f_span
                cd += k_ind * cl * cl
            ft = qd * u * (cl * sg * w - cd * vc)
            fn = qd * u * (cl * sg * vc + cd * w)
            m_a = sg * (qd * u * u * chord * cm)
            cpl = qd * u * chord * (0.75 * cl + cm) if couple else 0.0
            zero = u == 0.0
            work[5, i, k] = 0.0 if zero else ft
            work[6, i, k] = 0.0 if zero else fn
            work[7, i, k] = 0.0 if zero else m_a
            work[8, i, k] = 0.0 if zero else cpl
        for k in range(k_lanes):
            s = work[3, i, k]
            inside = 1 if s != 1.0 and s != -1.0 else 0
            in_band += inside
            banded[k] |= inside
    for k in range(k_lanes):
        for row in range(6):
            out[row, k] = 0.0
    for i in range(n):  # the sum, in element order
        tx, ty, tz = elements[i, 3], elements[i, 4], elements[i, 5]
        nx, ny, nz = elements[i, 6], elements[i, 7], elements[i, 8]
        sx, sy, sz = elements[i, 13], elements[i, 14], elements[i, 15]
        rx, ry, rz, quarter = elements[i, 0], elements[i, 1], elements[i, 2], 0.25 * elements[i, 9]
        for k in range(k_lanes):
            ft, fn, m_a = work[5, i, k], work[6, i, k], work[7, i, k]
            mx = out[3, k] + m_a * sx
            my = out[4, k] + m_a * sy
            mz = out[5, k] + m_a * sz
            if couple:
                c = work[8, i, k] * work[9, i, k]
                mx -= c * tx
                my -= c * ty
                mz -= c * tz
            ex_ = ft * tx + fn * nx
            ey_ = ft * ty + fn * ny
            ez_ = ft * tz + fn * nz
            off = quarter * work[3, i, k]
            px, py, pz = rx + off * tx, ry + off * ty, rz + off * tz
            out[0, k] += ex_
            out[1, k] += ey_
            out[2, k] += ez_
            out[3, k] = mx + (py * ez_ - pz * ey_)
            out[4, k] = my + (pz * ex_ - px * ez_)
            out[5, k] = mz + (px * ey_ - py * ex_)
    return in_band


@numba.njit(cache=False)
def _scalar_many(p, state, inflow, out, repeat):
    """The scalar sum at each state, ``repeat`` times; ``out`` as :func:`sum_lanes`'."""
    for _ in range(repeat):
        for k in range(state.shape[1]):
            # kx = ky = R = 1: the scalar sum's kx·e_x/R and ky·e_y/R are the lanes' rows 1–4
            flow = (inflow[0, k], 1.0, 1.0, (inflow[1, k], inflow[2, k]),
                    (inflow[3, k], inflow[4, k]), 1.0)  # fmt: skip
            f = aero._element_sum(p, state[0, k], state[1, k], state[2, k], state[3, k],
                                  state[4, k], state[5, k], flow)  # fmt: skip
            for row in range(6):
                out[row, k] = f[row]


@numba.njit(cache=False)
def _lanes_many(p, state, inflow, work, out, banded, repeat):
    """:func:`sum_lanes` over blocks of lanes: ``state`` (blocks, 6, K), ``inflow`` (blocks, 5,
    K), ``out`` (blocks, 6, K), ``banded`` (blocks, K), each block contiguous."""
    total = 0
    for _ in range(repeat):
        for b in range(state.shape[0]):
            total += sum_lanes(p, state[b], inflow[b], work, out[b], banded[b])
    return total


def _blocks(a, lanes):
    """(rows, count) → (count / lanes, rows, lanes), contiguous."""
    rows, count = a.shape
    return np.ascontiguousarray(a.reshape(rows, count // lanes, lanes).transpose(1, 0, 2))


def _states(config, count, rng):
    """``count`` body-frame states around the release of ``config``'s throw: speeds, rates and
    incidences spread as a flight's are."""
    throw = config.throw
    speed = throw.speed_mps * rng.uniform(0.4, 1.0, count)
    phase = rng.uniform(0, 2 * np.pi, count)
    tilt = np.radians(rng.uniform(-12, 12, count))
    state = np.empty((6, count))
    state[0] = speed * np.cos(phase) * np.cos(tilt)
    state[1] = speed * np.sin(phase) * np.cos(tilt)
    state[2] = speed * np.sin(tilt)
    state[3] = rng.normal(0, 3, count)
    state[4] = rng.normal(0, 3, count)
    state[5] = 2 * np.pi * throw.spin_hz * rng.uniform(0.5, 1.0, count)
    return state


def _inflow(count, rng, graded):
    flow = np.zeros((5, count))
    flow[0] = rng.uniform(0.0, 1.5, count)
    if graded:  # kx·e_x/R and ky·e_y/R with e_x, e_y unit: the scalar path's tuple form
        c, s = np.cos(phase := rng.uniform(0, 2 * np.pi, count)), np.sin(phase)
        kx, ky, radius = rng.uniform(0.5, 1.2, count), rng.uniform(-0.3, 0.3, count), 0.2
        flow[1], flow[2] = kx * c / radius, kx * s / radius
        flow[3], flow[4] = ky * -s / radius, ky * c / radius
    return flow


def _ulps(a, b):
    scale = np.maximum(np.abs(a).max(axis=1, keepdims=True), 1e-300)
    return float((np.abs(a - b) / (scale * np.finfo(float).eps)).max())


def case(name, config, graded, count=4096, repeat=7):
    rng = np.random.default_rng(5)
    p = with_scratch(_params(config)[0])
    state = _states(config, count, rng)
    inflow = _inflow(count, rng, graded)
    ref = np.empty((6, count))
    _scalar_many(p, state, inflow, ref, 1)
    n = p.elements.shape[0]
    results = {}
    for lanes in (8, 16, 32):
        work = np.zeros((14, n, lanes))
        blocks = (_blocks(state, lanes), _blocks(inflow, lanes))
        out = np.empty((count // lanes, 6, lanes))
        banded = np.zeros((count // lanes, lanes), dtype=np.int64)
        in_band = _lanes_many(p, *blocks, work, out, banded, 1)
        loads = out.transpose(1, 0, 2).reshape(6, count)
        ok = banded.reshape(count) == 0  # the lanes outside the band: the scalar sum's bits
        results[lanes] = (blocks, work, out, banded, in_band, _ulps(loads[:, ok], ref[:, ok]))
    times = {"scalar": []} | {lanes: [] for lanes in results}
    for _ in range(repeat):
        start = time.perf_counter()
        _scalar_many(p, state, inflow, ref, 10)
        times["scalar"].append(time.perf_counter() - start)
        for lanes, (blocks, work, out, banded, _, _) in results.items():
            start = time.perf_counter()
            _lanes_many(p, *blocks, work, out, banded, 10)
            times[lanes].append(time.perf_counter() - start)
    per = {key: 1e9 * min(v) / (10 * count) for key, v in times.items()}
    band = results[8][4] / (n * count)
    print(
        f"{name} ({n} elements, {count} states, {100 * band:.2f} % of element-states in the band):"
    )
    print(f"  scalar sum {per['scalar']:.0f} ns per state")
    for lanes, (*_, ulps) in results.items():
        print(
            f"  {lanes:2d} lanes {per[lanes]:.0f} ns per state "
            f"({per['scalar'] / per[lanes]:.2f}x), largest difference from the scalar sum "
            f"{ulps:.1f} ulp of the largest load"
            + ("" if ulps == 0.0 else "  <- NOT the scalar sum's bits")
        )
    return per


def _cases():
    v120 = override(default_config(), returning_throw("paper-v120"))
    tri = override(
        default_config(),
        {"boomerang.preset": "triblader-98g", "model.name": "bet", "throw.speed_mps": 25.0,
         "throw.spin_hz": 10.0},
    )  # fmt: skip
    return [
        ("paper-v120 known return's kernel (no lifting line)", v120, False),
        ("triblader-98g, default aerodynamics", tri, True),
    ]


def run():
    """``make bench`` section: 32 lanes against the scalar sum, per state."""
    rows = []
    for name, config, graded in _cases():
        per = case(name, config, graded)
        label = f"1000 element sums, 32 SIMD lanes vs scalar: {name.split()[0]}"
        rows.append((label, per[32], per["scalar"]))
    return [(label, 1e-6 * ours, 1e-6 * base) for label, ours, base in rows]


def main() -> None:
    for name, config, graded in _cases():
        case(name, config, graded)


if __name__ == "__main__":
    main()
