"""Named tuples across the boundary between Python and the compiled kernels.

Kernels and their callers agree by name: gains, options, memories and results are NamedTuple
classes, and the kernels read their fields by name. Across the call from Python they travel as
plain tuples in the order of the class's fields: numba types a plain tuple argument in C, but a
NamedTuple class in Python, and boxes a returned NamedTuple by calling its class, which costs
microseconds per argument in a 1 kHz loop (docs/performance.md). A kernel names a plain tuple
on entry (`Gains(*gains)`), and returns `plain(Step(...))`, which its caller names again
(`Step._make`); the class stays the one definition of the order.
"""

from __future__ import annotations

from typing import Any

from numba import types
from numba.core.imputils import impl_ret_borrowed
from numba.extending import intrinsic


@intrinsic
def plain(typingctx: Any, value: types.Type) -> Any:
    """The NamedTuple `value` as the plain tuple of its fields (compiled code only: the same
    bits, another type)."""
    if not isinstance(value, types.BaseNamedTuple):
        return None
    result = types.BaseTuple.from_types(value.types)

    def codegen(context: Any, builder: Any, signature: Any, args: Any) -> Any:
        # The fields' arrays are the argument's, borrowed: the result holds its own references.
        return impl_ret_borrowed(context, builder, signature.return_type, args[0])
    return result(value), codegen
