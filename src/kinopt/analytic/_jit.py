"""The decorator of :mod:`kinopt.analytic`'s compiled functions: :func:`kinopt._jit.kernel`
(Numba's ``njit``, cached) with NumPy's error model. A division by zero then gives an inf
or a nan, which the kernel's FK check rejects, instead of a test and an exception path at
each of the subproblems' divisions (~0.23 µs of a UR5 solve, ~5 s of its compile).
``@compiled``, or ``@compiled(inline="always")`` and the like with ``njit``'s options.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, TypeVar, overload

from kinopt._jit import kernel

__all__ = ["compiled"]

F = TypeVar("F", bound=Callable[..., Any])


@overload
def compiled(func: F) -> F: ...
@overload
def compiled(**options: Any) -> Callable[[F], F]: ...
def compiled(func: Any = None, **options: Any) -> Any:
    """``func`` compiled (kinopt.analytic's options, then ``options``), or the decorator
    that compiles so where ``func`` is not given."""
    jit = kernel(error_model="numpy", **options)
    return jit if func is None else jit(func)
