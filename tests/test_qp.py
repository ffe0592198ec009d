"""The dense dual active-set QP solver (kinopt.optimize.qp): KKT conditions on random
problems, SciPy's SLSQP as a second opinion, a textbook example, infeasible and nonconvex
problems, warm starts from right and wrong guesses."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import minimize

from kinopt import KinoptError, Status
from kinopt.optimize.qp import quadratic_program


def _random_qp(rng: np.random.Generator, n: int, m: int, meq: int):
    """A strictly convex QP whose constraints hold at a known point (so it is feasible)."""
    half = rng.normal(size=(n, n))
    g = half @ half.T + 0.1 * np.eye(n)
    a = rng.normal(size=n) * 3.0
    c = rng.normal(size=(m, n))
    inside = rng.normal(size=n)
    b = c @ inside
    b[meq:] -= rng.uniform(0.0, 1.0, m - meq)  # inequalities hold with slack at `inside`
    return g, a, c, b


@pytest.mark.parametrize(("n", "m", "meq"), [(2, 3, 0), (8, 12, 2), (20, 40, 5), (30, 10, 10)])
def test_kkt_conditions_hold_on_random_problems(rng, n: int, m: int, meq: int) -> None:
    for _ in range(20):
        g, a, c, b = _random_qp(rng, n, m, meq)
        res = quadratic_program(g, a, c, b, meq=meq)
        assert res.status is Status.CONVERGED and res.success
        x, u = res.x, res.multipliers
        slack = c @ x - b
        scale = 1.0 + np.abs(a).max() + np.abs(g).max()
        np.testing.assert_allclose(g @ x + a - c.T @ u, 0.0, atol=1e-9 * scale)  # stationary
        np.testing.assert_allclose(slack[:meq], 0.0, atol=1e-9)  # equalities
        assert slack[meq:].min(initial=0.0) >= -1e-9  # inequalities
        assert u[meq:].min(initial=0.0) >= -1e-12  # dual feasible
        assert np.abs(u[meq:] * slack[meq:]).max(initial=0.0) <= 1e-8 * scale  # complementary
        assert not u[~res.active].any()


@pytest.mark.parametrize(("n", "m", "meq"), [(8, 12, 2), (20, 60, 0), (30, 10, 10)])
def test_warm_starts_reach_the_cold_optimum(rng, n: int, m: int, meq: int) -> None:
    """Any guess (the optimal active set, a random one, every inequality, a duplicated
    row) ends at the cold start's optimum; the optimal active set as the guess needs no
    step beyond entering it."""
    for _ in range(20):
        g, a, c, b = _random_qp(rng, n, m, meq)
        c = np.vstack([c, c[-1]])  # a duplicated inequality: dependent when both guessed
        b = np.append(b, b[-1])
        cold = quadratic_program(g, a, c, b, meq=meq)
        assert cold.success
        guesses = [cold.active, rng.random(m + 1) < 0.5, np.ones(m + 1, dtype=bool)]
        for guess in guesses:
            warm = quadratic_program(g, a, c, b, meq=meq, guess=guess)
            assert warm.success
            np.testing.assert_allclose(warm.x, cold.x, atol=1e-8 * (1.0 + np.abs(cold.x).max()))
            np.testing.assert_allclose(c.T @ warm.multipliers, c.T @ cold.multipliers,
                                       atol=1e-7 * (1.0 + np.abs(a).max()))  # fmt: skip
        exact = quadratic_program(g, a, c, b, meq=meq, guess=cold.active)
        assert exact.nit <= cold.active[meq:].sum() + meq


def test_matches_slsqp(rng) -> None:
    g, a, c, b = _random_qp(rng, 6, 9, 1)
    res = quadratic_program(g, a, c, b, meq=1)
    cons = [
        {"type": "eq", "fun": lambda x: c[:1] @ x - b[:1], "jac": lambda x: c[:1]},
        {"type": "ineq", "fun": lambda x: c[1:] @ x - b[1:], "jac": lambda x: c[1:]},
    ]
    ref = minimize(
        lambda x: 0.5 * x @ g @ x + a @ x,
        np.zeros(6),
        jac=lambda x: g @ x + a,
        constraints=cons,
        method="SLSQP",
        options={"ftol": 1e-12, "maxiter": 500},
    )
    assert ref.success, ref.message
    f = 0.5 * res.x @ g @ res.x + a @ res.x
    assert f == pytest.approx(ref.fun, rel=1e-8, abs=1e-10)
    np.testing.assert_allclose(res.x, ref.x, atol=1e-6)


def test_nocedal_wright_example_16_4() -> None:
    """min (x1 - 1)^2 + (x2 - 2.5)^2 over five inequalities: x* = (1.4, 1.7), one active."""
    c = np.array([[1.0, -2.0], [-1.0, -2.0], [-1.0, 2.0], [1.0, 0.0], [0.0, 1.0]])
    b = np.array([-2.0, -6.0, -2.0, 0.0, 0.0])
    res = quadratic_program(2.0 * np.eye(2), np.array([-2.0, -5.0]), c, b)
    assert res.status is Status.CONVERGED and res.success
    np.testing.assert_allclose(res.x, [1.4, 1.7], atol=1e-12)
    np.testing.assert_array_equal(res.active, [True, False, False, False, False])
    assert res.multipliers[0] == pytest.approx(0.8)


def test_unconstrained_infeasible_and_nonconvex() -> None:
    g, a = np.diag([2.0, 4.0]), np.array([1.0, -2.0])
    free = quadratic_program(g, a)
    np.testing.assert_allclose(free.x, [-0.5, 0.5])
    assert free.nit == 0
    both = quadratic_program(g, a, np.array([[1.0, 0.0], [-1.0, 0.0]]), np.array([1.0, 0.0]))
    assert both.status is Status.INFEASIBLE and not both.success  # x1 >= 1 and x1 <= 0
    assert "could not be met" in both.message
    eq = quadratic_program(g, a, np.array([[1.0, 1.0], [1.0, 1.0]]), np.array([0.0, 1.0]), meq=2)
    assert eq.status is Status.INFEASIBLE  # x1 + x2 = 0 and = 1
    with pytest.raises(KinoptError, match="g must be symmetric positive definite"):
        quadratic_program(-g, a)


def test_the_result_is_of_the_family() -> None:
    """status, success, message, nit and to_dict, as every kinopt result."""
    res = quadratic_program(np.eye(2), np.array([-1.0, 0.0]), np.array([[-1.0, 0.0]]),
                            np.array([-0.5]))  # min 1/2|x|^2 - x1 with x1 <= 0.5
    assert res.success and res.status is Status.CONVERGED and res.nit == 1
    assert res.message == "converged after 1 active-set changes"
    d = res.to_dict()
    assert d["status"] == "converged" and d["x"] == pytest.approx([0.5, 0.0])
    assert d["active"] == [True] and d["multipliers"] == pytest.approx([0.5])
