"""A Hock-Schittkowski subset (Hock & Schittkowski, *Test Examples for Nonlinear Programming
Codes*, 1981) as :class:`~kinopt.optimize.nlp.ConstrainedProblem` data: each entry has the
problem, its standard start and the published optimum (f*, x*), for the constrained solvers'
tests and benchmarks.

All problems share one compiled callback, :func:`hs_evaluate`, that switches on the problem
number in ``data`` (so the solvers compile once for the whole set, two more test problems
included: Rosenbrock in a disk, and a pair of contradictory equalities); it gives exact
Lagrangian Hessians and counts evaluations outside the strict bounds.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray
from kinopt.optimize.ipm import ipm_kernel
from kinopt.optimize.nlp import ConstrainedProblem, NLPParams
from kinopt.optimize.sqp import sqp_kernel

__all__ = ["HS_PROBLEMS", "TestProblem", "hs_evaluate", "numbered_problem"]

INF = np.inf

_H35 = np.array([[4.0, 2.0, 2.0], [2.0, 4.0, 0.0], [2.0, 0.0, 2.0]])
_C35 = np.array([-8.0, -6.0, -4.0])
_H76 = np.array([[2.0, 0, -1, 0], [0, 1, 0, 0], [-1, 0, 2, 1], [0, 0, 1, 1]])
_C76 = np.array([-1.0, -3.0, 1.0, -1.0])
_A76 = np.array([[-1.0, -2, -1, -1], [-3, -1, -2, 1], [0, 1, 4, 0]])
_B76 = np.array([5.0, 4.0, -1.5])


@kernel
def _quadratic(x: FloatArray, hq: FloatArray, cq: FloatArray, g: FloatArray, h: FloatArray,
               order: int) -> float:  # fmt: skip
    """1/2 x'Hx + c'x, its gradient and Hessian."""
    n = x.shape[0]
    f = 0.0
    for i in range(n):
        hx = 0.0
        for j in range(n):
            hx += hq[i, j] * x[j]
        f += 0.5 * x[i] * hx + cq[i] * x[i]
        if order >= 1:
            g[i] = hx + cq[i]
    if order >= 2:
        h[:, :] = hq
    return f


@kernel
def hs_evaluate(
    x: FloatArray, lam: FloatArray, data: Any, order: int, g: FloatArray, h: FloatArray,
    c: FloatArray, jac: FloatArray,
) -> float:  # fmt: skip
    """The callback of :mod:`kinopt.optimize.nlp` for problem ``data[0]`` (the HS number, or
    1: Rosenbrock in a disk, 2: contradictory equalities); exact Lagrangian Hessians.

    data = (number, lower, upper, outside): ``outside[0]`` counts the evaluations at points
    not strictly inside (lower, upper) (the interior point's tests read it)."""
    pid, lower, upper, outside = data
    for j in range(x.shape[0]):
        if not (lower[j] < x[j] < upper[j]):
            outside[0] += 1.0
    if order >= 1:
        jac[:, :] = 0.0
    if order >= 2:
        h[:, :] = 0.0
    if pid == 1:  # Rosenbrock in the disk |x|^2 <= 1.5
        c[0] = 1.5 - x[0] ** 2 - x[1] ** 2
        if order >= 1:
            g[0] = -2.0 * (1.0 - x[0]) - 400.0 * x[0] * (x[1] - x[0] ** 2)
            g[1] = 200.0 * (x[1] - x[0] ** 2)
            jac[0, 0], jac[0, 1] = -2.0 * x[0], -2.0 * x[1]
        if order >= 2:
            h[0, 0] = 2.0 - 400.0 * (x[1] - x[0] ** 2) + 800.0 * x[0] ** 2 + 2.0 * lam[0]
            h[0, 1] = h[1, 0] = -400.0 * x[0]
            h[1, 1] = 200.0 + 2.0 * lam[0]
        return (1.0 - x[0]) ** 2 + 100.0 * (x[1] - x[0] ** 2) ** 2
    if pid == 2:  # min |x|^2 s.t. x1 = 1 and x1 + x2^2 = 3
        c[0] = x[0] - 1.0
        c[1] = x[0] + x[1] ** 2 - 3.0
        if order >= 1:
            g[0], g[1] = 2.0 * x[0], 2.0 * x[1]
            jac[0, 0], jac[0, 1], jac[1, 0], jac[1, 1] = 1.0, 0.0, 1.0, 2.0 * x[1]
        if order >= 2:
            h[0, 0], h[1, 1] = 2.0, 2.0 + 2.0 * lam[1]
        return x[0] ** 2 + x[1] ** 2
    if pid == 6:  # min (1 - x1)^2 s.t. 10 (x2 - x1^2) = 0
        c[0] = 10.0 * (x[1] - x[0] ** 2)
        if order >= 1:
            g[0], g[1] = -2.0 * (1.0 - x[0]), 0.0
            jac[0, 0], jac[0, 1] = -20.0 * x[0], 10.0
        if order >= 2:
            h[0, 0] = 2.0 + 20.0 * lam[0]
        return (1.0 - x[0]) ** 2
    if pid == 10:  # min x1 - x2 s.t. -3 x1^2 + 2 x1 x2 - x2^2 + 1 >= 0
        c[0] = -3.0 * x[0] ** 2 + 2.0 * x[0] * x[1] - x[1] ** 2 + 1.0
        if order >= 1:
            g[0], g[1] = 1.0, -1.0
            jac[0, 0], jac[0, 1] = -6.0 * x[0] + 2.0 * x[1], 2.0 * x[0] - 2.0 * x[1]
        if order >= 2:
            h[0, 0], h[0, 1], h[1, 0], h[1, 1] = (
                6.0 * lam[0],
                -2.0 * lam[0],
                -2.0 * lam[0],
                (2.0 * lam[0]),
            )
        return x[0] - x[1]
    if pid == 11:  # min (x1 - 5)^2 + x2^2 - 25 s.t. x2 - x1^2 >= 0
        c[0] = x[1] - x[0] ** 2
        if order >= 1:
            g[0], g[1] = 2.0 * (x[0] - 5.0), 2.0 * x[1]
            jac[0, 0], jac[0, 1] = -2.0 * x[0], 1.0
        if order >= 2:
            h[0, 0], h[1, 1] = 2.0 + 2.0 * lam[0], 2.0
        return (x[0] - 5.0) ** 2 + x[1] ** 2 - 25.0
    if pid == 12:  # min x1^2/2 + x2^2 - x1 x2 - 7 x1 - 7 x2 s.t. 25 - 4 x1^2 - x2^2 >= 0
        c[0] = 25.0 - 4.0 * x[0] ** 2 - x[1] ** 2
        if order >= 1:
            g[0], g[1] = x[0] - x[1] - 7.0, 2.0 * x[1] - x[0] - 7.0
            jac[0, 0], jac[0, 1] = -8.0 * x[0], -2.0 * x[1]
        if order >= 2:
            h[0, 0], h[0, 1], h[1, 0], h[1, 1] = 1.0 + 8.0 * lam[0], -1.0, -1.0, 2.0 + 2.0 * lam[0]
        return 0.5 * x[0] ** 2 + x[1] ** 2 - x[0] * x[1] - 7.0 * x[0] - 7.0 * x[1]
    if pid == 14:  # min (x1-2)^2 + (x2-1)^2 s.t. x1 - 2 x2 + 1 = 0, 1 - x1^2/4 - x2^2 >= 0
        c[0] = x[0] - 2.0 * x[1] + 1.0
        c[1] = 1.0 - 0.25 * x[0] ** 2 - x[1] ** 2
        if order >= 1:
            g[0], g[1] = 2.0 * (x[0] - 2.0), 2.0 * (x[1] - 1.0)
            jac[0, 0], jac[0, 1] = 1.0, -2.0
            jac[1, 0], jac[1, 1] = -0.5 * x[0], -2.0 * x[1]
        if order >= 2:
            h[0, 0], h[1, 1] = 2.0 + 0.5 * lam[1], 2.0 + 2.0 * lam[1]
        return (x[0] - 2.0) ** 2 + (x[1] - 1.0) ** 2
    if pid == 21:  # min 0.01 x1^2 + x2^2 - 100 s.t. 10 x1 - x2 >= 10 (bounds)
        c[0] = 10.0 * x[0] - x[1] - 10.0
        if order >= 1:
            g[0], g[1] = 0.02 * x[0], 2.0 * x[1]
            jac[0, 0], jac[0, 1] = 10.0, -1.0
        if order >= 2:
            h[0, 0], h[1, 1] = 0.02, 2.0
        return 0.01 * x[0] ** 2 + x[1] ** 2 - 100.0
    if pid == 35:  # a convex quadratic in x >= 0, one linear inequality
        c[0] = 3.0 - x[0] - x[1] - 2.0 * x[2]
        if order >= 1:
            jac[0, 0], jac[0, 1], jac[0, 2] = -1.0, -1.0, -2.0
        return 9.0 + _quadratic(x, _H35, _C35, g, h, order)
    if pid == 43:  # Rosen-Suzuki
        x1, x2, x3, x4 = x[0], x[1], x[2], x[3]
        c[0] = 8 - x1**2 - x2**2 - x3**2 - x4**2 - x1 + x2 - x3 + x4
        c[1] = 10 - x1**2 - 2 * x2**2 - x3**2 - 2 * x4**2 + x1 + x4
        c[2] = 5 - 2 * x1**2 - x2**2 - x3**2 - 2 * x1 + x2 + x4
        if order >= 1:
            g[0], g[1], g[2], g[3] = 2 * x1 - 5, 2 * x2 - 5, 4 * x3 - 21, 2 * x4 + 7
            jac[0, 0], jac[0, 1], jac[0, 2], jac[0, 3] = (
                -2 * x1 - 1,
                -2 * x2 + 1,
                -2 * x3 - 1,
                (-2 * x4 + 1),
            )
            jac[1, 0], jac[1, 1], jac[1, 2], jac[1, 3] = -2 * x1 + 1, -4 * x2, -2 * x3, -4 * x4 + 1
            jac[2, 0], jac[2, 1], jac[2, 2], jac[2, 3] = -4 * x1 - 2, -2 * x2 + 1, -2 * x3, 1.0
        if order >= 2:
            h[0, 0] = 2.0 + 2 * lam[0] + 2 * lam[1] + 4 * lam[2]
            h[1, 1] = 2.0 + 2 * lam[0] + 4 * lam[1] + 2 * lam[2]
            h[2, 2] = 4.0 + 2 * lam[0] + 2 * lam[1] + 2 * lam[2]
            h[3, 3] = 2.0 + 2 * lam[0] + 4 * lam[1]
        return x1**2 + x2**2 + 2 * x3**2 + x4**2 - 5 * x1 - 5 * x2 - 21 * x3 + 7 * x4
    if pid == 71:  # min x1 x4 (x1 + x2 + x3) + x3 s.t. |x|^2 = 40, x1 x2 x3 x4 >= 25
        x1, x2, x3, x4 = x[0], x[1], x[2], x[3]
        c[0] = x1 * x1 + x2 * x2 + x3 * x3 + x4 * x4 - 40.0
        c[1] = x1 * x2 * x3 * x4 - 25.0
        if order >= 1:
            g[0], g[1], g[2], g[3] = (
                x4 * (2 * x1 + x2 + x3),
                x1 * x4,
                x1 * x4 + 1,
                (x1 * (x1 + x2 + x3)),
            )
            for j in range(4):
                jac[0, j] = 2.0 * x[j]
            jac[1, 0], jac[1, 1], jac[1, 2], jac[1, 3] = (
                x2 * x3 * x4,
                x1 * x3 * x4,
                (x1 * x2 * x4),
                x1 * x2 * x3,
            )
        if order >= 2:
            # objective
            h[0, 0] = 2 * x4
            h[0, 1] = h[1, 0] = x4
            h[0, 2] = h[2, 0] = x4
            h[0, 3] = h[3, 0] = 2 * x1 + x2 + x3
            h[1, 3] = h[3, 1] = x1
            h[2, 3] = h[3, 2] = x1
            for j in range(4):
                h[j, j] -= 2.0 * lam[0]
            for a in range(4):
                for b in range(4):
                    if a != b:
                        prod = 1.0
                        for k in range(4):
                            if k != a and k != b:
                                prod *= x[k]
                        h[a, b] -= lam[1] * prod
        return x1 * x4 * (x1 + x2 + x3) + x3
    # 76: a convex quadratic with three linear inequalities and x >= 0
    for i in range(3):
        acc = _B76[i]
        for j in range(4):
            acc += _A76[i, j] * x[j]
            if order >= 1:
                jac[i, j] = _A76[i, j]
        c[i] = acc
    return _quadratic(x, _H76, _C76, g, h, order)


@kernel
def hs_sqp(data: Any, x0: FloatArray, lam0: FloatArray, lower: FloatArray, upper: FloatArray,
           meq: int, params: NLPParams) -> Any:  # fmt: skip
    """SQP on :func:`hs_evaluate` (cached entry point)."""
    return sqp_kernel(hs_evaluate, data, x0, lam0, lower, upper, meq, params)


@kernel
def hs_ipm(data: Any, x0: FloatArray, lam0: FloatArray, lower: FloatArray, upper: FloatArray,
           meq: int, params: NLPParams) -> Any:  # fmt: skip
    """The interior point on :func:`hs_evaluate` (cached entry point)."""
    return ipm_kernel(hs_evaluate, data, x0, lam0, lower, upper, meq, params)


class TestProblem(NamedTuple):
    """The problem, its standard start x0, and the published optimum f*, x*."""

    problem: ConstrainedProblem
    x0: FloatArray
    f_star: float
    x_star: FloatArray


def numbered_problem(pid: int, n: int, meq: int, m: int, lower: Any = None, upper: Any = None
                 ) -> ConstrainedProblem:  # fmt: skip
    """Problem ``pid`` of :func:`hs_evaluate` with these bounds (None: none), its own
    ``outside`` counter in ``problem.data[3]``."""
    lo = np.full(n, -INF) if lower is None else np.asarray(lower, dtype=float)
    hi = np.full(n, INF) if upper is None else np.asarray(upper, dtype=float)
    data = (pid, lo, hi, np.zeros(1))
    return ConstrainedProblem(hs_evaluate, data, lo, hi, meq, m, "exact", (hs_sqp, hs_ipm))


def _case(pid: int, n: int, meq: int, m: int, lower: Any, upper: Any, x0: Any, f_star: float,
          x_star: Any) -> TestProblem:  # fmt: skip
    problem = numbered_problem(pid, n, meq, m, lower, upper)
    return TestProblem(problem, np.asarray(x0, dtype=float), f_star,
                       np.asarray(x_star, dtype=float))  # fmt: skip


_SQ7 = np.sqrt(7.0)
HS_PROBLEMS: dict[str, TestProblem] = {
    "hs006": _case(6, 2, 1, 1, None, None, [-1.2, 1.0], 0.0, [1.0, 1.0]),
    "hs010": _case(10, 2, 0, 1, None, None, [-10.0, 10.0], -1.0, [0.0, 1.0]),
    "hs011": _case(11, 2, 0, 1, None, None, [4.9, 0.1], -8.498464223514721,
                   [1.2347728, 1.5246640]),
    "hs012": _case(12, 2, 0, 1, None, None, [0.0, 0.0], -30.0, [2.0, 3.0]),
    "hs014": _case(14, 2, 1, 2, None, None, [2.0, 2.0], 9.0 - 2.875 * _SQ7,
                   [0.5 * (_SQ7 - 1.0), 0.25 * (_SQ7 + 1.0)]),
    "hs021": _case(21, 2, 0, 1, [2.0, -50.0], [50.0, 50.0], [-1.0, -1.0], -99.96, [2.0, 0.0]),
    "hs035": _case(35, 3, 0, 1, np.zeros(3), None, [0.5, 0.5, 0.5], 1.0 / 9.0,
                   [4.0 / 3.0, 7.0 / 9.0, 4.0 / 9.0]),
    "hs043": _case(43, 4, 0, 3, None, None, np.zeros(4), -44.0, [0.0, 1.0, 2.0, -1.0]),
    "hs071": _case(71, 4, 1, 2, np.ones(4), 5 * np.ones(4), [1.0, 5.0, 5.0, 1.0],
                   17.0140172891564, [1.0, 4.74299963, 3.82114998, 1.37940829]),
    "hs076": _case(76, 4, 0, 3, np.zeros(4), None, np.full(4, 0.5), -4.681818181818182,
                   [3.0 / 11.0, 23.0 / 11.0, 0.0, 6.0 / 11.0]),
}  # fmt: skip
