"""Adaptive Dormand–Prince 5(4) integrator with terminal events, compiled with numba.

The same method as ``scipy.integrate.solve_ivp(method="RK45")`` — tableau, error norm
(RMS of ``err/(atol + rtol·max(|y|, |y_new|))``), step controller and 4th-order dense output —
so that the two can be compared at equal tolerances.

Interface (pure numbers in and out):

* ``rhs(t, y, params) -> dydt`` — one signature for every model (STYLE.md habit 1);
* ``events(t, y, params) -> g`` — a float array; event ``i`` fires when ``g[i]`` goes from
  ``> 0`` to ``≤ 0`` between two accepted steps. Every event is terminal: the crossing is located
  on the dense output (Illinois regula falsi) and the solution ends there. Termination is never a
  hack inside the right-hand side (STYLE.md habit 4).

``params`` is passed through untouched, so any numba-compatible value works (an array, a tuple).
"""

from __future__ import annotations

import numpy as np

from boomsim.numerics.jit import jit

#: Status codes of :func:`dopri5`.
STATUS_T_END = 0
STATUS_EVENT = 1
STATUS_MAX_STEPS = -1
STATUS_FAILED = -2

_C2, _C3, _C4, _C5 = 1 / 5, 3 / 10, 4 / 5, 8 / 9
_A21 = 1 / 5
_A31, _A32 = 3 / 40, 9 / 40
_A41, _A42, _A43 = 44 / 45, -56 / 15, 32 / 9
_A51, _A52, _A53, _A54 = 19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729
_A61, _A62, _A63, _A64, _A65 = 9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656
_B1, _B3, _B4, _B5, _B6 = 35 / 384, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84
_E1, _E3, _E4, _E5, _E6, _E7 = (
    -71 / 57600,
    71 / 16695,
    -71 / 1920,
    17253 / 339200,
    -22 / 525,
    1 / 40,
)
# Dense output (Shampine), as scipy's RK45.P: y(t+θh) = y + h·Σ_i k_i·Σ_j P[i, j]·θ^(j+1).
_P = (
    (1.0, -8048581381 / 2820520608, 8663915743 / 2820520608, -12715105075 / 11282082432),
    (0.0, 0.0, 0.0, 0.0),
    (
        0.0,
        131558114200 / 32700410799,
        -68118460800 / 10900136933,
        87487479700 / 32700410799,
    ),
    (0.0, -1754552775 / 470086768, 14199869525 / 1410260304, -10690763975 / 1880347072),
    (
        0.0,
        127303824393 / 49829197408,
        -318862633887 / 49829197408,
        701980252875 / 199316789632,
    ),
    (0.0, -282668133 / 205662961, 2019193451 / 616988883, -1453857185 / 822651844),
    (0.0, 40617522 / 29380423, -110615467 / 29380423, 69997945 / 29380423),
)

_SAFETY = 0.9
_MIN_FACTOR = 0.2
_MAX_FACTOR = 10.0


@jit
def _rms_norm(err, y, y_new, rtol, atol):
    acc = 0.0
    for i in range(err.size):
        scale = atol + rtol * max(abs(y[i]), abs(y_new[i]))
        acc += (err[i] / scale) ** 2
    return np.sqrt(acc / err.size)


@jit
def _rms_norm_grouped(err, y, y_new, rtol, atol, groups, group_scale=None):
    """RMS error norm in which each component is scaled by the magnitude of its group.

    ``groups[i]`` labels component ``i`` (the components of a group are contiguous): the scale
    of component ``i`` is ``atol + rtol·max(‖y_g‖, ‖y_new,g‖)`` with ``‖·‖`` the Euclidean norm
    of its group. For the components of a vector (a position, a velocity, a quaternion) the
    error is then measured relative to the vector's length, the same in every frame, instead
    of relative to a component that passes through zero twice per revolution of a spinning body.
    ``group_scale`` (one float per component): component ``i``'s tolerance times
    ``group_scale[i]``, a component held looser (> 1) or tighter than the others, still
    relative to its group's length.
    """
    n = err.size
    acc = 0.0
    i = 0
    while i < n:
        j = i
        a = 0.0
        b = 0.0
        e = 0.0
        while j < n and groups[j] == groups[i]:
            a += y[j] * y[j]
            b += y_new[j] * y_new[j]
            if group_scale is None:
                e += err[j] * err[j]
            else:
                e += (err[j] / group_scale[j]) ** 2
            j += 1
        scale = atol + rtol * np.sqrt(max(a, b))
        acc += e / (scale * scale)
        i = j
    return np.sqrt(acc / n)


@jit
def _dense_into(out, y, h, k, theta):
    """Write the 4th-order continuous extension at fraction ``theta`` of the step into ``out``."""
    t1 = theta
    t2 = t1 * theta
    t3 = t2 * theta
    t4 = t3 * theta
    for j in range(y.size):
        out[j] = y[j]
    for i in range(7):
        row = _P[i]
        w = h * (row[0] * t1 + row[1] * t2 + row[2] * t3 + row[3] * t4)
        if w != 0.0:
            for j in range(y.size):
                out[j] += w * k[i, j]


@jit
def _dense(y, h, k, theta):
    """The 4th-order continuous extension at fraction ``theta`` of the last step."""
    out = np.empty(y.size)
    _dense_into(out, y, h, k, theta)
    return out


@jit
def _initial_step(rhs, t0, y0, f0, params, direction_span, rtol, atol, order=5):
    """Hairer's starting-step heuristic (as scipy's ``select_initial_step``), for a method whose
    error estimator has order ``order`` (5 here; ``benchmarks/dop853.py`` passes 8)."""
    scale = atol + rtol * np.abs(y0)
    d0 = np.sqrt(np.mean((y0 / scale) ** 2))
    d1 = np.sqrt(np.mean((f0 / scale) ** 2))
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    h0 = min(h0, direction_span)
    y1 = y0 + h0 * f0
    f1 = rhs(t0 + h0, y1, params)
    d2 = np.sqrt(np.mean(((f1 - f0) / scale) ** 2)) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** (1.0 / order)
    return min(100.0 * h0, h1, direction_span)


@jit
def _locate(events, params, i_event, t, y, h, k, g_old):
    """Time fraction of the step at which ``events[i_event]`` crosses zero (Illinois method)."""
    a, b = 0.0, 1.0
    ga = g_old
    gb = events(t + h, _dense(y, h, k, 1.0), params)[i_event]
    side = 0
    theta = 1.0
    for _ in range(100):
        if gb == ga:
            theta = b
            break
        theta = (a * gb - b * ga) / (gb - ga)
        g = events(t + theta * h, _dense(y, h, k, theta), params)[i_event]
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
def _stages(rhs, t, y, h, params, k, ytmp, y_new, err, rtol, atol, groups=None, group_scale=None):
    """One Dormand–Prince step of size ``h`` from ``(t, y)``: stages into ``k[1:7]``, the 5th-order
    solution into ``y_new``, the error estimate into ``err``; returns its RMS norm (6 rhs calls).
    """
    n = y.size
    # FSAL: k[6] of the last accepted step is f(t, y); k[0] holds it from the start
    for i in range(n):
        ytmp[i] = y[i] + h * (_A21 * k[0, i])
    k[1] = rhs(t + _C2 * h, ytmp, params)
    for i in range(n):
        ytmp[i] = y[i] + h * (_A31 * k[0, i] + _A32 * k[1, i])
    k[2] = rhs(t + _C3 * h, ytmp, params)
    for i in range(n):
        ytmp[i] = y[i] + h * (_A41 * k[0, i] + _A42 * k[1, i] + _A43 * k[2, i])
    k[3] = rhs(t + _C4 * h, ytmp, params)
    for i in range(n):
        ytmp[i] = y[i] + h * (_A51 * k[0, i] + _A52 * k[1, i] + _A53 * k[2, i] + _A54 * k[3, i])
    k[4] = rhs(t + _C5 * h, ytmp, params)
    for i in range(n):
        ytmp[i] = y[i] + h * (
            _A61 * k[0, i] + _A62 * k[1, i] + _A63 * k[2, i] + _A64 * k[3, i] + _A65 * k[4, i]
        )
    k[5] = rhs(t + h, ytmp, params)
    for i in range(n):
        y_new[i] = y[i] + h * (
            _B1 * k[0, i] + _B3 * k[2, i] + _B4 * k[3, i] + _B5 * k[4, i] + _B6 * k[5, i]
        )
    k[6] = rhs(t + h, y_new, params)
    for i in range(n):
        err[i] = h * (
            _E1 * k[0, i]
            + _E3 * k[2, i]
            + _E4 * k[3, i]
            + _E5 * k[4, i]
            + _E6 * k[5, i]
            + _E7 * k[6, i]
        )
    if groups is None:
        return _rms_norm(err, y, y_new, rtol, atol)
    return _rms_norm_grouped(err, y, y_new, rtol, atol, groups, group_scale)


@jit
def _first_event(events, params, t, y, h, k, g, g_new):
    """The earliest event that crossed from > 0 to ≤ 0 in the accepted step: ``(index, θ)``
    with the crossing at ``t + θ·h`` (``(-1, 1.0)`` for none)."""
    fired = -1
    theta_stop = 1.0
    for i in range(g.size):
        if g[i] > 0.0 and g_new[i] <= 0.0:
            theta_i = _locate(events, params, i, t, y, h, k, g[i])
            if fired < 0 or theta_i < theta_stop:
                theta_stop = theta_i
                fired = i
    return fired, theta_stop


@jit
def _dense_outputs(ts, ys, stored, j_out, t0, dt_out, t, t_stop, y, h, k):
    """Write the output times ``t0 + j·dt_out`` before ``t_stop`` of the accepted step from the
    dense output; returns the new ``(stored, j_out)``."""
    n_out = ts.size
    while stored < n_out - 1:
        t_next = t0 + j_out * dt_out
        if t_next >= t_stop:
            break
        ts[stored] = t_next
        _dense_into(ys[stored], y, h, k, (t_next - t) / h)
        stored += 1
        j_out += 1
    return stored, j_out


@jit
def dopri5(
    rhs,
    events,
    t0,
    y0,
    params,
    t_end,
    rtol,
    atol,
    max_steps,
    h_max,
    dt_out=0.0,
    groups=None,
    group_scale=None,
):
    """Integrate ``y' = rhs(t, y, params)`` from ``t0`` to ``t_end`` or the first event.

    With ``dt_out > 0`` the solution is returned at ``t0 + j·dt_out`` (from the dense output,
    like ``solve_ivp``'s ``t_eval``) plus the final time; otherwise at every accepted step.
    ``groups`` (an int array, one label per component, contiguous groups) measures the error of
    each group relative to the group's Euclidean length (:func:`_rms_norm_grouped`); ``None``
    measures each component relative to itself, as scipy does. ``group_scale`` (with
    ``groups``; a float per component) multiplies each component's tolerance.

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
        Number of right-hand-side evaluations.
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
    f = rhs(t, y, params)
    y_new = np.empty(n)
    nfev = 1
    g = events(t, y, params)
    span = t_end - t0
    h = min(_initial_step(rhs, t0, y0, f, params, span, rtol, atol), h_max)
    nfev += 1
    k = np.empty((7, n))
    k[0] = f
    ytmp = np.empty(n)
    err = np.empty(n)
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
        err_norm = _stages(
            rhs, t, y, h, params, k, ytmp, y_new, err, rtol, atol, groups, group_scale
        )
        nfev += 6
        if not np.isfinite(err_norm):
            h *= _MIN_FACTOR
            rejected = True
            continue
        if err_norm > 1.0:
            h *= max(_MIN_FACTOR, _SAFETY * err_norm ** (-0.2))
            rejected = True
            continue
        # Step accepted: look for event crossings in it.
        step += 1
        g_new = events(t + h, y_new, params)
        fired, theta_stop = _first_event(events, params, t, y, h, k, g, g_new)
        t_stop = t + theta_stop * h
        if dt_out > 0.0:
            stored, j_out = _dense_outputs(ts, ys, stored, j_out, t0, dt_out, t, t_stop, y, h, k)
        if fired >= 0:
            ts[stored] = t_stop
            ys[stored] = _dense(y, h, k, theta_stop)
            stored += 1
            status = STATUS_EVENT
            event = fired
            break
        factor = _MAX_FACTOR if err_norm == 0.0 else _SAFETY * err_norm ** (-0.2)
        if rejected:  # no growth right after a rejection (as scipy)
            factor = min(1.0, factor)
        rejected = False
        t = t_end if last else t + h
        finite = True
        for i in range(n):
            y[i] = y_new[i]
            k[0, i] = k[6, i]
            finite = finite and np.isfinite(y_new[i])
        g = g_new
        if dt_out <= 0.0 or t >= t_end:
            ts[stored] = t
            ys[stored] = y
            stored += 1
        if not finite:
            status = STATUS_FAILED
            break
        h = min(h * min(_MAX_FACTOR, max(_MIN_FACTOR, factor)), h_max)
    if status != STATUS_EVENT and dt_out > 0.0 and ts[stored - 1] < t:
        ts[stored] = t
        ys[stored] = y
        stored += 1
    return ts[:stored].copy(), ys[:stored].copy(), status, event, nfev
