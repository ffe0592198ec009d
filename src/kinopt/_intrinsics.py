"""Three machine-level helpers for the compiled kernels: a monotonic clock, a float's bits
and a function handed on without its address.

All are Numba intrinsics that emit plain LLVM IR: the clock calls the C library's
``clock_gettime(CLOCK_MONOTONIC)`` by symbol name (resolved when the code is loaded, so a
kernel that reads it stays cacheable, unlike one holding a function pointer),
:func:`float_bits` reinterprets a float64 as its IEEE-754 bit pattern (a no-op bitcast), and
:func:`static` passes a compiled function to a kernel as its type alone.
"""

from __future__ import annotations

import sys
from typing import Any

from llvmlite import ir
from numba import types
from numba.core import cgutils
from numba.extending import intrinsic

__all__ = ["HAS_CLOCK", "float_bits", "monotonic_ns", "static"]

# CLOCK_MONOTONIC of Linux and macOS; elsewhere the kernels have no clock (HAS_CLOCK False)
# and time budgets are enforced between compiled calls instead.
_CLOCK_MONOTONIC = {"linux": 1, "darwin": 6}.get(sys.platform, -1)
HAS_CLOCK = _CLOCK_MONOTONIC >= 0


def _monotonic_ns(typingctx: Any) -> Any:
    sig = types.int64()

    def codegen(context: Any, builder: Any, signature: Any, args: Any) -> Any:
        i64 = ir.IntType(64)
        i32 = ir.IntType(32)
        if not HAS_CLOCK:
            return i64(0)
        timespec = ir.LiteralStructType([i64, i64])  # tv_sec, tv_nsec (LP64)
        fnty = ir.FunctionType(i32, [i32, timespec.as_pointer()])
        fn = cgutils.get_or_insert_function(builder.module, fnty, "clock_gettime")
        ts = cgutils.alloca_once(builder, timespec)
        builder.call(fn, [i32(_CLOCK_MONOTONIC), ts])
        sec = builder.load(cgutils.gep_inbounds(builder, ts, 0, 0))
        nsec = builder.load(cgutils.gep_inbounds(builder, ts, 0, 1))
        return builder.add(builder.mul(sec, i64(1_000_000_000)), nsec)

    return sig, codegen


def _float_bits(typingctx: Any, x: Any) -> Any:
    sig = types.uint64(types.float64)

    def codegen(context: Any, builder: Any, signature: Any, args: Any) -> Any:
        return builder.bitcast(args[0], ir.IntType(64))

    return sig, codegen


def _static(typingctx: Any, fn: Any) -> Any:
    sig = fn(fn)

    def codegen(context: Any, builder: Any, signature: Any, args: Any) -> Any:
        return context.get_constant_null(signature.return_type)

    return sig, codegen


#: ``monotonic_ns() -> int64``: nanoseconds of the monotonic clock (the one
#: ``time.monotonic_ns`` reads), in compiled code only; 0 where there is no clock.
monotonic_ns: Any = intrinsic(_monotonic_ns)
#: ``float_bits(x) -> uint64``: the 64 bits of the float64 x (for hashing exact values).
float_bits: Any = intrinsic(_float_bits)
#: ``static(f) -> f``: a compiled function as an argument that leaves its caller cacheable.
#: Numba calls a function-typed argument by its type (the function is known when the callee
#: compiles), but it materializes a global function passed as a value by the address of its
#: Python object, which makes the caller's machine code uncacheable; ``static`` hands on the
#: same type with a null value instead (nothing ever reads it).
static: Any = intrinsic(_static)
