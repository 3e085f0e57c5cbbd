"""Driver of the 6-DOF blade-element flight: one compiled call per flight.

The right-hand side and events live in :mod:`boomsim.models.bet.kernel` and reach the integrator as
module attributes (``bet.rhs``) so that numba can cache this driver on disk (a jitted function
passed by its bare global name counts as a "dynamic global" and disables the cache).

Each driver flies a borrowed view of ``params`` (:mod:`boomsim.numerics.borrow`): the caller
holds the arrays for the whole call, and the right-hand side then takes them out of the tuple
without numba's atomic reference counts (the same bits; docs/bet.md, "Kernel parameters").
"""

from __future__ import annotations

from boomsim.models.bet import kernel as bet
from boomsim.numerics.borrow import borrow
from boomsim.numerics.dopri5 import dopri5
from boomsim.numerics.jit import jit


@jit(nogil=True)
def fly(y0, params, t0, t_end, rtol, atol, max_steps, h_max, dt_out):
    """Integrate one BET flight; returns ``(t, y, status, event, nfev)`` as ``dopri5``.

    The error of each component is measured against its component (scipy's norm)."""
    return dopri5(
        bet.rhs, bet.events, t0, y0, borrow(params), t_end, rtol, atol, max_steps, h_max, dt_out
    )


@jit(nogil=True)
def fly_grouped(y0, params, t0, t_end, rtol, atol, max_steps, h_max, dt_out, groups, scale):
    """As :func:`fly`, the error of each vector of the state measured against its length
    (``groups``: :data:`boomsim.models.bet.kernel.ERROR_GROUPS`), each component's tolerance
    times ``scale`` (:func:`boomsim.models.bet.dynamics.integrate_bet`)."""
    return dopri5(
        bet.rhs, bet.events, t0, y0, borrow(params), t_end, rtol, atol, max_steps, h_max, dt_out,
        groups, scale,
    )  # fmt: skip


@jit(nogil=True)
def fly_lag(y0, params, t0, t_end, rtol, atol, max_steps, h_max, dt_out):
    """As :func:`fly`, with dynamic stall's separation points in the state (``bet.rhs_lag``)."""
    return dopri5(
        bet.rhs_lag, bet.events, t0, y0, borrow(params), t_end, rtol, atol, max_steps, h_max,
        dt_out,
    )  # fmt: skip


@jit(nogil=True)
def fly_grouped_lag(y0, params, t0, t_end, rtol, atol, max_steps, h_max, dt_out, groups, scale):
    """As :func:`fly_grouped`, with dynamic stall's separation points in the state."""
    return dopri5(
        bet.rhs_lag, bet.events, t0, y0, borrow(params), t_end, rtol, atol, max_steps, h_max,
        dt_out, groups, scale,
    )  # fmt: skip
