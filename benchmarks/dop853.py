"""Adaptive Dormand–Prince 8(5,3) integrator with terminal events, compiled with numba.

The same method as ``scipy.integrate.solve_ivp(method="DOP853")``: the 12-stage 8th-order
tableau, scipy's error estimate that blends the 5th- and 3rd-order embedded estimates
(``|h|·‖e5‖² / sqrt((‖e5‖² + 0.01·‖e3‖²)·n)`` with the weights ``atol + rtol·max(|y|, |y_new|)``),
the step controller with exponent −1/8 (safety 0.9, factors 0.2…10, no growth right after a
rejection), the starting-step heuristic with error-estimator order 7, and the 7th-order dense
output. The coefficients are scipy's (``scipy/integrate/_ivp/dop853_coefficients.py``), written
out as Python floats (exact ``repr`` round trips) so that numba can cache the compiled code.

The dense output needs three extra stages per step. They are computed only on steps that use
it — an event sign change to locate, or output times inside the step when ``dt_out > 0`` — and
counted in ``nfev``, as ``solve_ivp`` does.

Interface and semantics are those of :func:`boomsim.numerics.dopri5.dopri5`:

* ``rhs(t, y, params) -> dydt``;
* ``events(t, y, params) -> g`` — event ``i`` fires when ``g[i]`` goes from ``> 0`` to ``≤ 0``
  between two accepted steps. Every event is terminal: the crossing is located on the dense
  output (Illinois regula falsi) and the solution ends there.
"""

from __future__ import annotations

import numpy as np

from boomsim.numerics.dopri5 import (
    STATUS_EVENT,
    STATUS_FAILED,
    STATUS_MAX_STEPS,
    STATUS_T_END,
    _initial_step,
)
from boomsim.numerics.jit import jit

__all__ = ["STATUS_EVENT", "STATUS_FAILED", "STATUS_MAX_STEPS", "STATUS_T_END", "dop853"]

# Nodes c_0..c_15 (12 main stages, the FSAL stage at c = 1, three dense-output stages).
_C = (
    0.0,
    0.05260015195876773,
    0.0789002279381516,
    0.1183503419072274,
    0.2816496580927726,
    0.3333333333333333,
    0.25,
    0.3076923076923077,
    0.6512820512820513,
    0.6,
    0.8571428571428571,
    1.0,
    1.0,
    0.1,
    0.2,
    0.7777777777777778,
)
_A1 = (0.05260015195876773,)
_A2 = (0.0197250569845379, 0.0591751709536137)
_A3 = (0.02958758547680685, 0.0, 0.08876275643042054)
_A4 = (0.2413651341592667, 0.0, -0.8845494793282861, 0.924834003261792)
_A5 = (0.037037037037037035, 0.0, 0.0, 0.17082860872947386, 0.12546768756682242)
_A6 = (0.037109375, 0.0, 0.0, 0.17025221101954405, 0.06021653898045596, -0.017578125)
_A7 = (
    0.03709200011850479,
    0.0,
    0.0,
    0.17038392571223998,
    0.10726203044637328,
    -0.015319437748624402,
    0.008273789163814023,
)
_A8 = (
    0.6241109587160757,
    0.0,
    0.0,
    -3.3608926294469414,
    -0.868219346841726,
    27.59209969944671,
    20.154067550477894,
    -43.48988418106996,
)
_A9 = (
    0.47766253643826434,
    0.0,
    0.0,
    -2.4881146199716677,
    -0.590290826836843,
    21.230051448181193,
    15.279233632882423,
    -33.28821096898486,
    -0.020331201708508627,
)
_A10 = (
    -0.9371424300859873,
    0.0,
    0.0,
    5.186372428844064,
    1.0914373489967295,
    -8.149787010746927,
    -18.52006565999696,
    22.739487099350505,
    2.4936055526796523,
    -3.0467644718982196,
)
_A11 = (
    2.273310147516538,
    0.0,
    0.0,
    -10.53449546673725,
    -2.0008720582248625,
    -17.9589318631188,
    27.94888452941996,
    -2.8589982771350235,
    -8.87285693353063,
    12.360567175794303,
    0.6433927460157636,
)
_A13 = (
    0.056167502283047954,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.25350021021662483,
    -0.2462390374708025,
    -0.12419142326381637,
    0.15329179827876568,
    0.00820105229563469,
    0.007567897660545699,
    -0.008298,
)
_A14 = (
    0.03183464816350214,
    0.0,
    0.0,
    0.0,
    0.0,
    0.028300909672366776,
    0.053541988307438566,
    -0.05492374857139099,
    0.0,
    0.0,
    -0.00010834732869724932,
    0.0003825710908356584,
    -0.00034046500868740456,
    0.1413124436746325,
)
_A15 = (
    -0.42889630158379194,
    0.0,
    0.0,
    0.0,
    0.0,
    -4.697621415361164,
    7.683421196062599,
    4.06898981839711,
    0.3567271874552811,
    0.0,
    0.0,
    0.0,
    -0.0013990241651590145,
    2.9475147891527724,
    -9.15095847217987,
)
_B = (
    0.054293734116568765,
    0.0,
    0.0,
    0.0,
    0.0,
    4.450312892752409,
    1.8915178993145003,
    -5.801203960010585,
    0.3111643669578199,
    -0.1521609496625161,
    0.20136540080403034,
    0.04471061572777259,
)
_E3 = (
    -0.18980075407240762,
    0.0,
    0.0,
    0.0,
    0.0,
    4.450312892752409,
    1.8915178993145003,
    -5.801203960010585,
    -0.4226823213237919,
    -0.1521609496625161,
    0.20136540080403034,
    0.02265179219836082,
)
_E5 = (
    0.01312004499419488,
    0.0,
    0.0,
    0.0,
    0.0,
    -1.2251564463762044,
    -0.4957589496572502,
    1.6643771824549864,
    -0.35032884874997366,
    0.3341791187130175,
    0.08192320648511571,
    -0.022355307863886294,
)
_D0 = (
    -8.428938276109013,
    0.0,
    0.0,
    0.0,
    0.0,
    0.5667149535193777,
    -3.0689499459498917,
    2.38466765651207,
    2.117034582445028,
    -0.871391583777973,
    2.2404374302607883,
    0.6315787787694688,
    -0.08899033645133331,
    18.148505520854727,
    -9.194632392478356,
    -4.436036387594894,
)
_D1 = (
    10.427508642579134,
    0.0,
    0.0,
    0.0,
    0.0,
    242.28349177525817,
    165.20045171727028,
    -374.5467547226902,
    -22.113666853125306,
    7.733432668472264,
    -30.674084731089398,
    -9.332130526430229,
    15.697238121770845,
    -31.139403219565178,
    -9.35292435884448,
    35.81684148639408,
)
_D2 = (
    19.985053242002433,
    0.0,
    0.0,
    0.0,
    0.0,
    -387.0373087493518,
    -189.17813819516758,
    527.8081592054236,
    -11.57390253995963,
    6.8812326946963,
    -1.0006050966910838,
    0.7777137798053443,
    -2.778205752353508,
    -60.19669523126412,
    84.32040550667716,
    11.99229113618279,
)
_D3 = (
    -25.69393346270375,
    0.0,
    0.0,
    0.0,
    0.0,
    -154.18974869023643,
    -231.5293791760455,
    357.6391179106141,
    93.40532418362432,
    -37.45832313645163,
    104.0996495089623,
    29.8402934266605,
    -43.53345659001114,
    96.32455395918828,
    -39.17726167561544,
    -149.72683625798564,
)

_SAFETY = 0.9
_MIN_FACTOR = 0.2
_MAX_FACTOR = 10.0
_ERROR_EXPONENT = -1.0 / 8.0  # -1 / (error estimator order 7 + 1), as scipy


@jit
def _combine(out, y, h, k, a):
    """``out = y + h·Σ_j a[j]·k[j]`` over the ``len(a)`` first stages (as scipy, zeros included)."""
    for i in range(y.size):
        acc = 0.0
        for j in range(len(a)):
            acc += a[j] * k[j, i]
        out[i] = y[i] + h * acc


@jit
def _error_norm(k, h, y, y_new, rtol, atol):
    """scipy's DOP853 error norm from the 5th- and 3rd-order estimates (NaN if not finite)."""
    n = y.size
    e5sq = 0.0
    e3sq = 0.0
    for i in range(n):
        scale = atol + rtol * max(abs(y[i]), abs(y_new[i]))
        e5 = 0.0
        e3 = 0.0
        for j in range(12):
            e5 += _E5[j] * k[j, i]
            e3 += _E3[j] * k[j, i]
        e5sq += (e5 / scale) ** 2
        e3sq += (e3 / scale) ** 2
        if not np.isfinite(k[12, i]):  # scipy's dot includes the FSAL row (weight 0)
            e5sq = np.nan
    # scipy squares np.linalg.norm: keep the same rounding
    e5sq = np.sqrt(e5sq) ** 2
    e3sq = np.sqrt(e3sq) ** 2
    if e5sq == 0.0 and e3sq == 0.0:
        return 0.0
    return abs(h) * e5sq / np.sqrt((e5sq + 0.01 * e3sq) * n)


@jit
def _prepare_dense(rhs, params, t, y, y_new, h, k, ytmp, dense):
    """Three extra stages and the coefficients of the 7th-order continuous extension."""
    _combine(ytmp, y, h, k, _A13)
    k[13] = rhs(t + _C[13] * h, ytmp, params)
    _combine(ytmp, y, h, k, _A14)
    k[14] = rhs(t + _C[14] * h, ytmp, params)
    _combine(ytmp, y, h, k, _A15)
    k[15] = rhs(t + _C[15] * h, ytmp, params)
    for i in range(y.size):
        dy = y_new[i] - y[i]
        dense[0, i] = dy
        dense[1, i] = h * k[0, i] - dy
        dense[2, i] = 2.0 * dy - h * (k[12, i] + k[0, i])
    _dense_row(dense, 3, h, k, _D0)
    _dense_row(dense, 4, h, k, _D1)
    _dense_row(dense, 5, h, k, _D2)
    _dense_row(dense, 6, h, k, _D3)


@jit
def _dense_row(dense, row, h, k, d):
    for i in range(k.shape[1]):
        acc = 0.0
        for j in range(16):
            acc += d[j] * k[j, i]
        dense[row, i] = h * acc


@jit
def _dense_into(out, y, dense, x):
    """Write the continuous extension at fraction ``x`` of the step into ``out`` (as scipy)."""
    x1 = 1.0 - x
    for i in range(y.size):
        v = dense[6, i] * x
        v = (v + dense[5, i]) * x1
        v = (v + dense[4, i]) * x
        v = (v + dense[3, i]) * x1
        v = (v + dense[2, i]) * x
        v = (v + dense[1, i]) * x1
        v = (v + dense[0, i]) * x
        out[i] = v + y[i]


@jit
def _locate(events, params, i_event, t, y, h, dense, g_old, buf):
    """Time fraction of the step at which ``events[i_event]`` crosses zero (Illinois method)."""
    a, b = 0.0, 1.0
    ga = g_old
    _dense_into(buf, y, dense, 1.0)
    gb = events(t + h, buf, params)[i_event]
    side = 0
    theta = 1.0
    for _ in range(100):
        if gb == ga:
            theta = b
            break
        theta = (a * gb - b * ga) / (gb - ga)
        _dense_into(buf, y, dense, theta)
        g = events(t + theta * h, buf, params)[i_event]
        if abs(b - a) * abs(h) < 1e-13 * max(1.0, abs(t)) or g == 0.0:
            break
        if g > 0.0:
            a, ga = theta, g
            if side == -1:
                gb *= 0.5
            side = -1
        else:
            b, gb = theta, g
            if side == 1:
                ga *= 0.5
            side = 1
    return theta


@jit
def dop853(rhs, events, t0, y0, params, t_end, rtol, atol, max_steps, h_max, dt_out=0.0):
    """Integrate ``y' = rhs(t, y, params)`` from ``t0`` to ``t_end`` or the first event.

    With ``dt_out > 0`` the solution is returned at ``t0 + j·dt_out`` (from the dense output,
    like ``solve_ivp``'s ``t_eval``) plus the final time; otherwise at every accepted step.

    Parameters
    ----------
    rhs : callable
        Jitted ``rhs(t, y, params) -> dydt`` (a new array).
    events : callable
        Jitted ``events(t, y, params) -> g``; event ``i`` fires (terminal) when ``g[i]`` goes
        from ``> 0`` to ``≤ 0`` between two accepted steps.
    t0 : float
        Initial time.
    y0 : ndarray (m,)
        Initial state (not modified).
    params : any
        Passed through to ``rhs`` and ``events``.
    t_end : float
        Final time (``> t0``).
    rtol, atol : float
        Relative and absolute tolerances.
    max_steps : int
        Maximum number of accepted steps.
    h_max : float
        Largest step size.
    dt_out : float, optional
        Output interval; ``0`` (default) returns every accepted step.

    Returns
    -------
    t : ndarray (n,)
        Output times, the last one at ``t_end`` or at the event.
    y : ndarray (n, m)
        States at those times.
    status : int
        ``STATUS_T_END``, ``STATUS_EVENT``, ``STATUS_MAX_STEPS`` or ``STATUS_FAILED``
        (non-finite state or step size underflow).
    event : int
        Index of the event that ended the run, or -1.
    nfev : int
        Number of right-hand-side evaluations (the dense-output stages included).
    """
    n = y0.size
    if dt_out > 0.0:
        n_out = int((t_end - t0) / dt_out) + 3
    else:
        n_out = max_steps + 2
    ts = np.empty(n_out)
    ys = np.empty((n_out, n))
    ts[0] = t0
    ys[0] = y0
    stored = 1
    j_out = 1
    y = y0.copy()
    t = t0
    k = np.empty((16, n))
    k[0] = rhs(t, y, params)
    nfev = 1
    g = events(t, y, params)
    h = min(_initial_step(rhs, t0, y0, k[0], params, t_end - t0, rtol, atol, 8), h_max)
    nfev += 1
    y_new = np.empty(n)
    ytmp = np.empty(n)
    dense = np.empty((7, n))
    step = 0
    status = STATUS_T_END
    event = -1
    rejected = False
    while t < t_end:
        if step >= max_steps:
            status = STATUS_MAX_STEPS
            break
        h = min(h, t_end - t)
        last = h >= t_end - t  # this step would reach t_end: land on it exactly
        if not h >= 1e-14 * max(1.0, abs(t)):  # also a NaN step (a NaN state): fail, never spin
            status = STATUS_FAILED
            break
        # FSAL: k[0] holds f(t, y) (k[12] of the last accepted step)
        _combine(ytmp, y, h, k, _A1)
        k[1] = rhs(t + _C[1] * h, ytmp, params)
        _combine(ytmp, y, h, k, _A2)
        k[2] = rhs(t + _C[2] * h, ytmp, params)
        _combine(ytmp, y, h, k, _A3)
        k[3] = rhs(t + _C[3] * h, ytmp, params)
        _combine(ytmp, y, h, k, _A4)
        k[4] = rhs(t + _C[4] * h, ytmp, params)
        _combine(ytmp, y, h, k, _A5)
        k[5] = rhs(t + _C[5] * h, ytmp, params)
        _combine(ytmp, y, h, k, _A6)
        k[6] = rhs(t + _C[6] * h, ytmp, params)
        _combine(ytmp, y, h, k, _A7)
        k[7] = rhs(t + _C[7] * h, ytmp, params)
        _combine(ytmp, y, h, k, _A8)
        k[8] = rhs(t + _C[8] * h, ytmp, params)
        _combine(ytmp, y, h, k, _A9)
        k[9] = rhs(t + _C[9] * h, ytmp, params)
        _combine(ytmp, y, h, k, _A10)
        k[10] = rhs(t + _C[10] * h, ytmp, params)
        _combine(ytmp, y, h, k, _A11)
        k[11] = rhs(t + h, ytmp, params)
        _combine(y_new, y, h, k, _B)
        k[12] = rhs(t + h, y_new, params)
        nfev += 12
        err_norm = _error_norm(k, h, y, y_new, rtol, atol)
        if not np.isfinite(err_norm):
            h *= _MIN_FACTOR
            rejected = True
            continue
        if err_norm >= 1.0:
            h *= max(_MIN_FACTOR, _SAFETY * err_norm**_ERROR_EXPONENT)
            rejected = True
            continue
        # Step accepted: look for event crossings in it.
        step += 1
        g_new = events(t + h, y_new, params)
        dense_ready = False
        fired = -1
        theta_stop = 1.0
        for i in range(g.size):
            if g[i] > 0.0 and g_new[i] <= 0.0:
                if not dense_ready:
                    _prepare_dense(rhs, params, t, y, y_new, h, k, ytmp, dense)
                    nfev += 3
                    dense_ready = True
                theta_i = _locate(events, params, i, t, y, h, dense, g[i], ytmp)
                if fired < 0 or theta_i < theta_stop:
                    theta_stop = theta_i
                    fired = i
        t_stop = t + theta_stop * h
        if dt_out > 0.0:
            while stored < n_out - 1:
                t_next = t0 + j_out * dt_out
                if t_next >= t_stop:
                    break
                if not dense_ready:
                    _prepare_dense(rhs, params, t, y, y_new, h, k, ytmp, dense)
                    nfev += 3
                    dense_ready = True
                ts[stored] = t_next
                _dense_into(ys[stored], y, dense, (t_next - t) / h)
                stored += 1
                j_out += 1
        if fired >= 0:
            ts[stored] = t_stop
            _dense_into(ys[stored], y, dense, theta_stop)
            stored += 1
            status = STATUS_EVENT
            event = fired
            break
        factor = _MAX_FACTOR if err_norm == 0.0 else _SAFETY * err_norm**_ERROR_EXPONENT
        if rejected:  # no growth right after a rejection (as scipy)
            factor = min(1.0, factor)
        rejected = False
        t = t_end if last else t + h
        finite = True
        for i in range(n):
            y[i] = y_new[i]
            k[0, i] = k[12, i]
            finite = finite and np.isfinite(y_new[i])
        g = g_new
        if dt_out <= 0.0 or t >= t_end:
            ts[stored] = t
            ys[stored] = y
            stored += 1
        if not finite:
            status = STATUS_FAILED
            break
        h = min(h * min(_MAX_FACTOR, factor), h_max)
    if status != STATUS_EVENT and dt_out > 0.0 and ts[stored - 1] < t:
        ts[stored] = t
        ys[stored] = y
        stored += 1
    return ts[:stored].copy(), ys[:stored].copy(), status, event, nfev
