"""Borrowed views: arrays that numba does not reference-count (docs/bet.md, "Kernel parameters").

numba counts references to every array it takes out of a tuple or hands to a function it does
not inline: an atomic increment and decrement of the array's memory record, about 20–40 cycles
each on a shared x86-64 core, several dozen per right-hand side of a 6-DOF flight. A
*borrowed* view is the same array (data, shape, strides) without that record: numba's counting
helpers skip a null record, so the counts cost a compare instead of an atomic operation, and
the arithmetic — hence every bit of the results — is unchanged. Members that are not arrays
(numbers, strings, tuples of floats) are passed through as they are.

A borrowed view owns nothing, so it is valid only while something else holds the array. The one
safe use is an array that the *caller* of a compiled function holds for the whole call: a
function argument passed from Python (the 6-DOF driver borrows its ``Params``). Never borrow an
array allocated inside compiled code (numba frees it after its last use, which may come before
the view's) and never return a borrowed view to Python.
"""

from __future__ import annotations

from numba.core import cgutils, types
from numba.extending import intrinsic


def _borrowed(context, builder, typ, value):
    """LLVM value of ``value`` (numba type ``typ``) with each array's memory record nulled.

    The intrinsic's result is a new reference, as numba expects: a borrowed array needs none
    (nothing counts it), any other counted member (a string, a list) is counted once more here
    (no code for numbers, booleans and None). ``parent`` (the Python array, used only when an
    array goes back to Python) is kept."""
    if isinstance(typ, types.Array):
        ary = context.make_array(typ)(context, builder, value=value)
        ary.meminfo = cgutils.get_null_value(ary.meminfo.type)
        return ary._getvalue()
    if isinstance(typ, types.BaseTuple):  # tuples and NamedTuples, members by position
        out = value
        for i, member in enumerate(typ):
            item = builder.extract_value(value, i)
            out = builder.insert_value(out, _borrowed(context, builder, member, item), i)
        return out
    context.nrt.incref(builder, typ, value)
    return value


@intrinsic
def borrow(typingctx, value):
    """``value`` (an array, or a tuple or NamedTuple holding arrays, at any depth) with every
    array borrowed: the same type and data, no reference counts (the module's rules apply)."""

    def codegen(context, builder, sig, args):
        return _borrowed(context, builder, sig.args[0], args[0])

    return value(value), codegen
