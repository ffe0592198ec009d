"""The compiled constrained solvers (kinopt.optimize.sqp, kinopt.optimize.ipm) checked by their
postconditions: the published Hock-Schittkowski optima with KKT residuals at the returned
point, SciPy's SLSQP on a constrained Rosenbrock, the elastic QP and honest failure, the
interior point's strict interior at every evaluation, and warm starts."""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np
import pytest
from hock_schittkowski import HS_PROBLEMS, hs_evaluate, numbered_problem
from scipy.optimize import minimize

from kinopt.errors import KinoptError
from kinopt.optimize.ipm import fraction_to_boundary, ipm
from kinopt.optimize.nlp import ConstrainedProblem, NLPOptions, NLPResult, kkt_residuals
from kinopt.optimize.sqp import qp_step, sqp
from kinopt.status import Status

INF = np.inf
SOLVERS = {"sqp": sqp, "ipm": ipm}


def _kkt_at(problem: ConstrainedProblem, res: NLPResult) -> tuple[float, float, float]:
    """The KKT residuals recomputed from the callback at the returned point."""
    _, g, c, jac = problem.derivatives(res.x)
    return kkt_residuals(res.x, g, c, jac, problem.meq, res.multipliers, res.lower_multipliers,
                         res.upper_multipliers, problem.lower, problem.upper)  # fmt: skip


@pytest.mark.parametrize("hessian", ["exact", "bfgs"])
@pytest.mark.parametrize("method", sorted(SOLVERS))
def test_hock_schittkowski(method: str, hessian: str) -> None:
    """Every problem of the subset from its standard start: the published optimum, KKT
    residuals <= 1e-9 recomputed at x, inside the bounds (strictly for the interior point),
    inequality and bound multipliers >= 0."""
    for name, case in HS_PROBLEMS.items():
        problem = dataclasses.replace(case.problem, hessian=hessian)
        res = SOLVERS[method](problem, case.x0)
        assert res.success, (name, res.status, res.kkt)
        f, c = problem.values(res.x)
        assert f == pytest.approx(case.f_star, rel=1e-8, abs=1e-9), name
        np.testing.assert_allclose(res.x, case.x_star, atol=1e-6, err_msg=name)
        assert max(_kkt_at(problem, res)) <= 1e-9, name
        assert np.abs(c[: problem.meq]).max(initial=0.0) <= 1e-9
        assert c[problem.meq :].min(initial=0.0) >= -1e-9
        assert (res.x >= problem.lower).all() and (res.x <= problem.upper).all()
        if method == "ipm":
            assert ((res.x > problem.lower) & (res.x < problem.upper)).all(), name
        assert res.inequality_multipliers.min(initial=0.0) >= 0.0
        assert res.lower_multipliers.min() >= 0.0 and res.upper_multipliers.min() >= 0.0
        assert len(res.history) == res.nit + 1 and res.history.x.shape == (res.nit + 1, problem.n)
        np.testing.assert_array_equal(res.history.x[-1], res.x)
        assert res.history.violation[-1] == pytest.approx(res.kkt[1])


def _disk(lo: Any, hi: Any, hessian: str = "exact") -> tuple[ConstrainedProblem, Any]:
    """Rosenbrock in the disk |x|^2 <= 1.5 within the box [lo, hi], and the counter of its
    evaluations outside the strict box."""
    p = numbered_problem(1, 2, 0, 1, lo, hi)
    return dataclasses.replace(p, hessian=hessian), p.data[3]  # type: ignore[arg-type]


@pytest.mark.parametrize("method", sorted(SOLVERS))
def test_matches_slsqp_on_a_constrained_rosenbrock(method: str) -> None:
    problem, _ = _disk([-2.0, -2.0], [2.0, 2.0])
    res = SOLVERS[method](problem, np.array([-1.0, 1.0]))

    def f(x: Any) -> float:
        return problem.values(x)[0]

    ref = minimize(
        f, [-1.0, 1.0], jac=lambda x: problem.derivatives(x)[1], method="SLSQP",
        bounds=[(-2, 2)] * 2, options={"ftol": 1e-14, "maxiter": 500},
        constraints=[{"type": "ineq", "fun": lambda x: problem.values(x)[1],
                      "jac": lambda x: problem.derivatives(x)[3]}],
    )  # fmt: skip
    assert res.success and ref.success
    assert res.f == pytest.approx(ref.fun, rel=1e-7)
    # the disk is active: exactly for SQP, to the complementarity |lam c| <= 1e-9 for IPM
    assert res.x @ res.x == pytest.approx(1.5, abs=1e-9 if method == "sqp" else 1e-7)
    assert res.inequality_multipliers[0] > 0.0


def test_interior_point_never_evaluates_outside_the_strict_bounds() -> None:
    """With bounds active at the solution (x <= 0.9 cuts the disk's optimum), from starts on
    and outside the bounds, no callback evaluation is ever at or beyond a bound."""
    for x0 in ([-1.0, 1.0], [0.9, 0.9], [5.0, -5.0], [-0.5, 0.0]):
        problem, outside = _disk([-0.5, -2.0], [0.9, 0.9])
        res = ipm(problem, np.array(x0))
        assert res.success, (x0, res.status)
        assert res.x[0] == pytest.approx(0.9, abs=1e-8)
        assert res.upper_multipliers[0] > 0.0
        assert outside[0] == 0.0, x0
        assert problem.lower[0] < res.x[0] < problem.upper[0]
    problem, outside = _disk([-0.5, -2.0], [0.9, 0.9])
    sqp(problem, np.array([5.0, -5.0]))  # SQP evaluates on the bounds (the control)
    assert outside[0] > 0.0


def test_fraction_to_the_boundary() -> None:
    """The step cap keeps v + alpha dv >= (1 - tau) v, with equality at the blocking entry."""
    rng = np.random.default_rng(3)
    for _ in range(200):
        v = rng.uniform(0.01, 2.0, 6)
        dv = rng.normal(size=6) * 3
        mask = rng.uniform(size=6) < 0.8
        tau = 0.99
        alpha = fraction_to_boundary(v, dv, tau, mask)
        assert 0.0 < alpha <= 1.0
        assert (v + alpha * dv >= (1 - tau) * v - 1e-15)[mask].all()
        if alpha < 1.0:
            assert np.isclose(v + alpha * dv, (1 - tau) * v)[mask].any()


def test_elastic_qp_and_honest_failure() -> None:
    """At x2 = 0 the linearized equalities x1 = 1 and x1 = 3 - x2^2 contradict each other:
    the elastic QP still returns a step; from there x2 can never move (its derivative is
    0 everywhere on x2 = 0), so neither method may claim success."""
    problem = numbered_problem(2, 2, 2, 2)  # x1 = 1, x1 + x2^2 = 3
    _, g, c, jac = problem.derivatives(np.zeros(2))
    p, _, _, _, kind = qp_step(np.eye(2), g, c, jac, 2, np.full(2, -INF), np.full(2, INF),
                                 10.0, 1e-10, np.zeros(2), np.zeros(2), np.zeros(2))  # fmt: skip
    assert kind == 1  # the elastic form was used
    assert p[0] == pytest.approx(1.0, abs=1e-6) or abs(p[0] - 3.0) < 1e-6 or 1 <= p[0] <= 3
    for method in SOLVERS.values():
        res = method(problem, np.zeros(2))
        assert not res.success and res.status is not Status.CONVERGED
        good = method(problem, np.array([0.0, 0.5]))
        assert good.success
        np.testing.assert_allclose(np.abs(good.x), [1.0, np.sqrt(2.0)], atol=1e-8)


@pytest.mark.parametrize("method", sorted(SOLVERS))
def test_warm_start_needs_fewer_iterations(method: str) -> None:
    """A re-solve from the previous solution and multipliers, after a small change of the
    problem (the box moved by 1e-3), takes at most a third of the cold iterations."""
    problem, _ = _disk([-0.5, -2.0], [0.9, 0.9])
    cold = SOLVERS[method](problem, np.array([-1.0, 1.0]))
    moved, _ = _disk([-0.5, -2.0], [0.901, 0.9])
    opts = NLPOptions(mu0=1e-6) if method == "ipm" else None
    warm = SOLVERS[method](moved, cold.x, options=opts, multipliers0=cold.multipliers)
    again = SOLVERS[method](moved, np.array([-1.0, 1.0]))
    assert warm.success and again.success
    np.testing.assert_allclose(warm.x, again.x, atol=1e-7)
    assert warm.nit * 3 <= again.nit, (warm.nit, again.nit)


def test_bad_input_is_refused() -> None:
    problem, _ = _disk([-2.0, -2.0], [2.0, 2.0])
    with pytest.raises(KinoptError, match="x0"):
        sqp(problem, np.array([np.nan, 0.0]))
    with pytest.raises(KinoptError, match="multipliers0"):
        ipm(problem, np.zeros(2), multipliers0=np.zeros(3))
    with pytest.raises(KinoptError, match="lower <= upper"):
        _disk([1.0, -2.0], [0.0, 2.0])
    with pytest.raises(KinoptError, match="meq"):
        ConstrainedProblem(hs_evaluate, (), np.zeros(2), np.ones(2), 2, 1)
    with pytest.raises(KinoptError, match="hessian"):
        ConstrainedProblem(hs_evaluate, (), np.zeros(2), np.ones(2), 0, 1, "newton")  # type: ignore[arg-type]
    with pytest.raises(KinoptError, match="armijo"):
        NLPOptions(armijo=0.7)
