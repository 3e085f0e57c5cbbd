"""Borrowed views (boomsim.numerics.borrow): the same arrays without numba's reference count.

Oracles: the owner's data, shape and strides (a borrowed view reads and writes the very
memory); the memory record read back from the compiled struct (null in a view, set in the
owner); a 6-DOF flight whose parameters are borrowed against the same flight through the same
compiled integrator with counted parameters, bit for bit (one machine, one process).
"""

from typing import NamedTuple

import numpy as np
from llvmlite import ir
from numba.core import types
from numba.extending import intrinsic

import boomsim
from boomsim.models.bet import driver
from boomsim.models.bet import kernel as bet
from boomsim.models.bet.dynamics import integrate_bet
from boomsim.models.bet.model import _initial_state, params_of
from boomsim.numerics.borrow import borrow
from boomsim.numerics.dopri5 import dopri5
from boomsim.numerics.jit import jit
from boomsim.presets import returning_throw


@intrinsic
def _counted(typingctx, arr):
    """Whether the array struct carries a memory record (numba counts references to it)."""

    def codegen(context, builder, sig, args):
        ary = context.make_array(sig.args[0])(context, builder, value=args[0])
        null = ir.Constant(ary.meminfo.type, None)
        return builder.icmp_unsigned("!=", ary.meminfo, null)

    return types.boolean(arr), codegen


class _Pair(NamedTuple):
    table: np.ndarray
    scale: float
    nothing: None
    inner: tuple


@jit
def _records(a):
    b = borrow(a)
    return _counted(a), _counted(b), b.shape[0], b.shape[1], b[1, 2]


@jit
def _write_through(a):
    b = borrow(a)
    b[0, 1] = 7.5
    return b.strides[0], b.strides[1]


@jit
def _members(pair):
    b = borrow(pair)
    return (
        _counted(pair.table), _counted(b.table), _counted(b.inner[1]), b.scale, b.inner[0],
        b.table.sum(), b.inner[1].sum(), b.nothing is None,
    )  # fmt: skip


@jit
def _with_text(n, arr):
    total = 0
    for _ in range(n):
        pair = (arr, "abc" + str(n))  # the array held by the caller, as the rule asks
        b = borrow(pair)
        total += len(b[1]) + int(b[0].sum())
    return total


def test_counted_members_that_are_not_arrays_keep_their_count():
    """A string in the tuple is passed through with its own count (numba takes the
    intrinsic's result as a new reference): without it each round frees the string once too
    often, and the process aborts in the allocator (seen at the first round)."""
    assert _with_text(500, np.ones(3)) == 500 * (6 + 3)


def test_a_borrowed_view_reads_the_owner_without_its_record():
    a = np.arange(12.0).reshape(3, 4)
    owner, view, rows, cols, value = _records(a)
    assert owner and not view
    assert (rows, cols, value) == (3, 4, 6.0)


def test_a_borrowed_view_writes_the_owner_and_keeps_its_strides():
    a = np.zeros((5, 6))[::2, 1:]  # not contiguous: rows 2·48 bytes apart
    strides = _write_through(a)
    assert strides == a.strides
    assert a[0, 1] == 7.5 and np.count_nonzero(a) == 1


def test_a_tuple_is_borrowed_member_by_member_at_any_depth():
    table, nested = np.arange(6.0).reshape(2, 3), np.ones(4)
    got = _members(_Pair(table, 2.5, None, (3.0, nested)))
    assert got == (True, False, False, 2.5, 3.0, 15.0, 4.0, True)


@jit(nogil=True)
def _fly_counted(y0, params, t_end, rtol, atol, max_steps, groups, scale):
    """:func:`boomsim.models.bet.driver.fly_grouped` without the borrow."""
    return dopri5(
        bet.rhs, bet.events, 0.0, y0, params, t_end, rtol, atol, max_steps, 1e300, 0.0, groups,
        scale,
    )  # fmt: skip


def test_a_flight_of_borrowed_params_is_the_counted_flight_bit_for_bit():
    config = boomsim.override(boomsim.default_config(), returning_throw("paper-v120"))
    params, y0 = params_of(config), _initial_state(config)
    rtol, atol = config.solver.tolerances("bet")
    scale = np.ones(y0.size)
    scale[bet.WOBBLE_COMPONENTS] = bet.WOBBLE_TOLERANCE
    steps = config.solver.max_steps
    counted = _fly_counted(y0, params, 3.0, rtol, atol, steps, bet.ERROR_GROUPS, scale)
    borrowed = driver.fly_grouped(
        y0, params, 0.0, 3.0, rtol, atol, steps, 1e300, 0.0, bet.ERROR_GROUPS, scale
    )
    assert counted[1].shape[0] > 400  # a real flight: hundreds of steps
    for a, b in zip(counted, borrowed, strict=True):
        np.testing.assert_array_equal(a, b)
    solution = integrate_bet(params, y0, 3.0, rtol, atol, max_steps=steps)
    np.testing.assert_array_equal(solution.y, borrowed[1])
