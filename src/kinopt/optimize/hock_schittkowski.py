"""A Hock-Schittkowski subset (Hock & Schittkowski, *Test Examples for Nonlinear Programming
Codes*, 1981) as :class:`~kinopt.optimize.sqp.ConstrainedProblem` data: each entry has the
problem, its standard start, and the published optimum (f*, x*), for the constrained solvers'
tests and benchmarks."""

from __future__ import annotations

from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from kinopt._validate import FloatArray
from kinopt.optimize.sqp import ConstrainedProblem

__all__ = ["HS_PROBLEMS", "TestProblem"]

INF = np.inf


class TestProblem(NamedTuple):
    """make() builds the problem; x0 its standard start; f_star, x_star the optimum."""

    make: Callable[[], ConstrainedProblem]
    x0: FloatArray
    f_star: float
    x_star: FloatArray


def _free(n: int) -> tuple[FloatArray, FloatArray]:
    return np.full(n, -INF), np.full(n, INF)


def hs006() -> ConstrainedProblem:
    """min (1 - x1)^2 s.t. 10 (x2 - x1^2) = 0."""
    return ConstrainedProblem(
        lambda x: (1 - x[0]) ** 2,
        lambda x: np.array([-2 * (1 - x[0]), 0.0]),
        *_free(2),
        eq=lambda x: np.array([10 * (x[1] - x[0] ** 2)]),
        eq_jac=lambda x: np.array([[-20 * x[0], 10.0]]),
    )


def hs021() -> ConstrainedProblem:
    """min 0.01 x1^2 + x2^2 - 100 s.t. 10 x1 - x2 >= 10, 2 <= x1 <= 50, |x2| <= 50."""
    return ConstrainedProblem(
        lambda x: 0.01 * x[0] ** 2 + x[1] ** 2 - 100.0,
        lambda x: np.array([0.02 * x[0], 2 * x[1]]),
        np.array([2.0, -50.0]),
        np.array([50.0, 50.0]),
        ineq=lambda x: np.array([10 * x[0] - x[1] - 10.0]),
        ineq_jac=lambda x: np.array([[10.0, -1.0]]),
    )


_H35 = np.array([[4.0, 2.0, 2.0], [2.0, 4.0, 0.0], [2.0, 0.0, 2.0]])
_C35 = np.array([-8.0, -6.0, -4.0])


def hs035() -> ConstrainedProblem:
    """A convex quadratic in x >= 0 with one linear inequality."""
    return ConstrainedProblem(
        lambda x: 9.0 + _C35 @ x + 0.5 * x @ _H35 @ x,
        lambda x: _C35 + _H35 @ x,
        np.zeros(3),
        np.full(3, INF),
        ineq=lambda x: np.array([3.0 - x[0] - x[1] - 2 * x[2]]),
        ineq_jac=lambda x: np.array([[-1.0, -1.0, -2.0]]),
    )


def hs043() -> ConstrainedProblem:
    """Rosen-Suzuki: a convex quadratic with three convex quadratic inequalities."""

    def ineq(x: FloatArray) -> FloatArray:
        x1, x2, x3, x4 = x
        return np.array([
            8 - x1**2 - x2**2 - x3**2 - x4**2 - x1 + x2 - x3 + x4,
            10 - x1**2 - 2 * x2**2 - x3**2 - 2 * x4**2 + x1 + x4,
            5 - 2 * x1**2 - x2**2 - x3**2 - 2 * x1 + x2 + x4,
        ])  # fmt: skip

    def ineq_jac(x: FloatArray) -> FloatArray:
        x1, x2, x3, x4 = x
        return np.array([
            [-2 * x1 - 1, -2 * x2 + 1, -2 * x3 - 1, -2 * x4 + 1],
            [-2 * x1 + 1, -4 * x2, -2 * x3, -4 * x4 + 1],
            [-4 * x1 - 2, -2 * x2 + 1, -2 * x3, 1.0],
        ])  # fmt: skip

    return ConstrainedProblem(
        lambda x: x[0] ** 2 + x[1] ** 2 + 2 * x[2] ** 2 + x[3] ** 2 - 5 * x[0] - 5 * x[1]
        - 21 * x[2] + 7 * x[3],
        lambda x: np.array([2 * x[0] - 5, 2 * x[1] - 5, 4 * x[2] - 21, 2 * x[3] + 7]),
        *_free(4),
        ineq=ineq,
        ineq_jac=ineq_jac,
    )  # fmt: skip


def hs071() -> ConstrainedProblem:
    """min x1 x4 (x1 + x2 + x3) + x3 s.t. x1 x2 x3 x4 >= 25, |x|^2 = 40, 1 <= x <= 5."""
    return ConstrainedProblem(
        lambda x: x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2],
        lambda x: np.array([x[3] * (2 * x[0] + x[1] + x[2]), x[0] * x[3], x[0] * x[3] + 1,
                            x[0] * (x[0] + x[1] + x[2])]),
        np.ones(4),
        5 * np.ones(4),
        eq=lambda x: np.array([x @ x - 40.0]),
        eq_jac=lambda x: 2 * x[None],
        ineq=lambda x: np.array([np.prod(x) - 25.0]),
        ineq_jac=lambda x: np.array([[x[1] * x[2] * x[3], x[0] * x[2] * x[3],
                                      x[0] * x[1] * x[3], x[0] * x[1] * x[2]]]),
    )  # fmt: skip


_H76 = np.array([[2.0, 0, -1, 0], [0, 1, 0, 0], [-1, 0, 2, 1], [0, 0, 1, 1]])
_C76 = np.array([-1.0, -3.0, 1.0, -1.0])
_A76 = np.array([[-1.0, -2, -1, -1], [-3, -1, -2, 1], [0, 1, 4, 0]])
_B76 = np.array([5.0, 4.0, -1.5])


def hs076() -> ConstrainedProblem:
    """A convex quadratic with three linear inequalities and x >= 0."""
    return ConstrainedProblem(
        lambda x: 0.5 * x @ _H76 @ x + _C76 @ x,
        lambda x: _H76 @ x + _C76,
        np.zeros(4),
        np.full(4, INF),
        ineq=lambda x: _A76 @ x + _B76,
        ineq_jac=lambda x: _A76,
    )


HS_PROBLEMS: dict[str, TestProblem] = {
    "hs006": TestProblem(hs006, np.array([-1.2, 1.0]), 0.0, np.array([1.0, 1.0])),
    "hs021": TestProblem(hs021, np.array([-1.0, -1.0]), -99.96, np.array([2.0, 0.0])),
    "hs035": TestProblem(hs035, np.array([0.5, 0.5, 0.5]), 1.0 / 9.0,
                         np.array([4.0 / 3.0, 7.0 / 9.0, 4.0 / 9.0])),
    "hs043": TestProblem(hs043, np.zeros(4), -44.0, np.array([0.0, 1.0, 2.0, -1.0])),
    "hs071": TestProblem(hs071, np.array([1.0, 5.0, 5.0, 1.0]), 17.0140172891564,
                         np.array([1.0, 4.74299963, 3.82114998, 1.37940829])),
    "hs076": TestProblem(hs076, np.full(4, 0.5), -4.681818181818182,
                         np.array([3.0 / 11.0, 23.0 / 11.0, 0.0, 6.0 / 11.0])),
}  # fmt: skip
