"""Compiled entry points of a constrained-problem callback for :mod:`~kinopt.optimize.sqp` and
:mod:`~kinopt.optimize.ipm`.

Numba caches a kernel on disk only if no function reaches it as an argument, so the two
solvers are ``inline="always"`` and each callback gets entry points that name it as a global:
the library's own callbacks (Hock-Schittkowski, IK, motion) define theirs at module level
with ``cache=True``, like

.. code-block:: python

    @njit(cache=True)
    def my_sqp(data, x0, lam0, lower, upper, meq, params):
        return sqp_kernel(my_evaluate, data, x0, lam0, lower, upper, meq, params)

and :func:`entry_points` makes them for any other callback (compiled once per process).
"""

from __future__ import annotations

from typing import Any

from numba import njit

from kinopt.optimize.ipm import ipm_kernel
from kinopt.optimize.sqp import sqp_kernel

__all__ = ["entry_points"]

_made: dict[Any, tuple[Any, Any]] = {}


def entry_points(evaluate: Any) -> tuple[Any, Any]:
    """(SQP, IPM) entry points ``(data, x0, lam0, lower, upper, meq, params) -> tuple`` of a
    compiled callback, made once per callback."""
    pair = _made.get(evaluate)
    if pair is None:

        @njit
        def run_sqp(data: Any, x0: Any, lam0: Any, lower: Any, upper: Any, meq: int,
                    params: Any) -> Any:  # fmt: skip
            return sqp_kernel(evaluate, data, x0, lam0, lower, upper, meq, params)

        @njit
        def run_ipm(data: Any, x0: Any, lam0: Any, lower: Any, upper: Any, meq: int,
                    params: Any) -> Any:  # fmt: skip
            return ipm_kernel(evaluate, data, x0, lam0, lower, upper, meq, params)

        pair = _made[evaluate] = (run_sqp, run_ipm)
    return pair
