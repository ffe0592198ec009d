"""Line-search SQP (kinopt.optimize.sqp) on Hock-Schittkowski problems with known solutions,
against SciPy's SLSQP on a constrained Rosenbrock, the elastic QP, and honest failure."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import minimize

from kinopt.optimize.hock_schittkowski import HS_PROBLEMS
from kinopt.optimize.ipm import ipm
from kinopt.optimize.sqp import ConstrainedProblem, _qp_step, sqp
from kinopt.status import Status

INF = np.inf


@pytest.mark.parametrize("name", sorted(HS_PROBLEMS))
def test_hock_schittkowski(name: str) -> None:
    """SQP from the standard start reaches the published optimum with KKT residuals <= 1e-9,
    inside the bounds, multipliers of the right sign."""
    case = HS_PROBLEMS[name]
    problem = case.make()
    res = sqp(problem, case.x0)
    assert res.success, res.status
    assert problem.f(res.x) == pytest.approx(case.f_star, rel=1e-8, abs=1e-10)
    np.testing.assert_allclose(res.x, case.x_star, atol=1e-6)
    assert max(res.kkt) <= 1e-9
    assert (res.x >= problem.lower).all() and (res.x <= problem.upper).all()
    assert res.lam_ineq.min(initial=0.0) >= 0.0 and res.lam_lower.min() >= 0.0


def test_matches_slsqp_on_a_constrained_rosenbrock() -> None:
    problem = ConstrainedProblem(
        f=lambda x: (1 - x[0]) ** 2 + 100 * (x[1] - x[0] ** 2) ** 2,
        grad=lambda x: np.array(
            [-2 * (1 - x[0]) - 400 * x[0] * (x[1] - x[0] ** 2), 200 * (x[1] - x[0] ** 2)]
        ),
        lower=np.array([-2.0, -2.0]),
        upper=np.array([2.0, 2.0]),
        ineq=lambda x: np.array([1.5 - x @ x]),
        ineq_jac=lambda x: -2 * x[None],
    )
    res = sqp(problem, np.array([-1.0, 1.0]))
    ref = minimize(
        problem.f,
        [-1.0, 1.0],
        jac=problem.grad,
        method="SLSQP",
        bounds=[(-2, 2)] * 2,
        options={"ftol": 1e-14, "maxiter": 500},
        constraints=[{"type": "ineq", "fun": problem.ineq, "jac": problem.ineq_jac}],
    )
    assert res.success and ref.success
    assert problem.f(res.x) == pytest.approx(ref.fun, rel=1e-7)
    assert res.x @ res.x == pytest.approx(1.5, abs=1e-9)  # the disk is active
    assert res.lam_ineq[0] > 0.0


def test_elastic_qp_and_honest_failure() -> None:
    """At x2 = 0 the linearized equalities x1 = 1 and x1 = 3 - x2^2 contradict each other:
    the elastic QP still returns a step; from there x2 can never move (its derivative is
    0 everywhere on x2 = 0), so the run must end without claiming success."""
    problem = ConstrainedProblem(
        f=lambda x: x @ x,
        grad=lambda x: 2 * x,
        lower=np.full(2, -INF),
        upper=np.full(2, INF),
        eq=lambda x: np.array([x[0] - 1.0, x[0] + x[1] ** 2 - 3.0]),
        eq_jac=lambda x: np.array([[1.0, 0.0], [1.0, 2 * x[1]]]),
    )
    x = np.zeros(2)
    ce, ae, ci, ai = problem.constraints(x)
    step = _qp_step(np.eye(2), problem.grad(x), ce, ae, ci, ai, np.full(2, -INF),
                    np.full(2, INF), 10.0)  # fmt: skip
    assert step is not None and step[2]  # the elastic form was used
    res = sqp(problem, x)
    assert not res.success and res.status is not Status.CONVERGED
    good = sqp(problem, np.array([0.0, 0.5]))
    assert good.success
    np.testing.assert_allclose(np.abs(good.x), [1.0, np.sqrt(2.0)], atol=1e-8)


@pytest.mark.parametrize("name", sorted(HS_PROBLEMS))
def test_interior_point_matches_the_optimum(name: str) -> None:
    """kinopt.optimize.ipm on the same problems: the same optimum, strictly inside the
    bounds, multipliers of the right sign."""
    case = HS_PROBLEMS[name]
    problem = case.make()
    res = ipm(problem, case.x0)
    assert res.success, (res.status, res.kkt)
    assert problem.f(res.x) == pytest.approx(case.f_star, rel=1e-7, abs=1e-8)
    np.testing.assert_allclose(res.x, case.x_star, atol=1e-5)
    assert ((res.x > problem.lower) & (res.x < problem.upper)).all()
    assert res.lam_ineq.min(initial=0.0) >= 0.0 and res.lam_lower.min() >= 0.0
