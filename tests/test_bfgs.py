"""BFGS on problems with known minima; postconditions on every iteration."""

from __future__ import annotations

import numpy as np
import pytest
from numba import njit
from testfunctions import booth, quadratic, rosenbrock

from kinopt import KinoptError, Status
from kinopt._jit import kernel
from kinopt.optimize import BFGSOptions, WolfeOptions, bfgs, run_bfgs
from kinopt.optimize.bfgs import bfgs_kernel, unbounded_step


def _spd(rng: np.random.Generator, n: int, cond: float) -> np.ndarray:
    q, _ = np.linalg.qr(rng.normal(size=(n, n)))
    return q @ np.diag(np.geomspace(1.0, cond, n)) @ q.T


# Solver x problem matrix: (objective, args, start, known minimizer).
def _problems(rng: np.random.Generator):
    a = _spd(rng, 8, 1e4)
    c = rng.normal(size=8)
    return {
        "rosenbrock-2": (rosenbrock, (), np.array([-1.2, 1.0]), np.ones(2)),
        "rosenbrock-10": (rosenbrock, (), np.zeros(10), np.ones(10)),
        "booth": (booth, (), np.array([-5.0, 8.0]), np.array([1.0, 3.0])),
        "quadratic-ill": (quadratic, (a, c), np.zeros(8), c),
    }


@pytest.mark.parametrize("name", ["rosenbrock-2", "rosenbrock-10", "booth", "quadratic-ill"])
@pytest.mark.parametrize("scaling", [False, True])
def test_bfgs_reaches_known_minima(name: str, scaling: bool, rng) -> None:
    fun, args, x0, xstar = _problems(rng)[name]
    res = bfgs(fun, x0, args=args, options=BFGSOptions(gtol=1e-9, initial_scaling=scaling))
    assert res.status is Status.CONVERGED, res.message
    np.testing.assert_allclose(res.x, xstar, atol=1e-6)
    assert res.grad_norm <= 1e-9
    assert res.nit <= 200 and len(res.history) == res.nit + 1


def test_every_bfgs_step_satisfies_both_wolfe_conditions() -> None:
    c1, c2 = 0.1, 0.4
    res = bfgs(rosenbrock, np.zeros(6), options=BFGSOptions(line_search=WolfeOptions(c1=c1, c2=c2)))
    h = res.history
    assert res.success
    for k in range(res.nit):
        x0, x1, alpha = h.x[k], h.x[k + 1], h.parameter[k + 1]
        p = (x1 - x0) / alpha
        g0, g1 = np.empty(6), np.empty(6)
        f0, f1 = rosenbrock(x0, (), g0), rosenbrock(x1, (), g1)
        assert f1 <= f0 + c1 * alpha * (g0 @ p) + 1e-15
        assert abs(g1 @ p) <= c2 * abs(g0 @ p) + 1e-15
        assert g0 @ p < 0  # a descent direction every time
        assert h.f[k + 1] == pytest.approx(f1, rel=1e-14, abs=1e-300)


def test_update_is_skipped_and_recorded_when_curvature_is_not_safely_positive() -> None:
    # A strong-Wolfe step always has s'y > 0, so force skips with a demanding threshold:
    # skip unless the angle between s and y is below acos(0.9).
    res = bfgs(rosenbrock, [-1.2, 1.0], options=BFGSOptions(curvature_eps=0.9, max_iter=50))
    flags = res.history.flag[1:]
    assert flags.any() and not flags.all()
    # H stays positive definite through the skips: every step still decreases f.
    assert (np.diff(res.history.f) < 0).all()


def test_max_iter_is_honoured() -> None:
    res = bfgs(rosenbrock, [-1.2, 1.0], options=BFGSOptions(max_iter=3))
    assert res.status is Status.MAX_ITER and res.nit == 3 and not res.success


def test_f_target_stops_early() -> None:
    res = bfgs(rosenbrock, [-1.2, 1.0], options=BFGSOptions(gtol=0.0, f_target=1e-3))
    assert res.success and res.f <= 1e-3 and res.history.f[-2] > 1e-3


@kernel
def rosenbrock_bfgs(args, x0, params, history):  # a cached entry: no function argument
    return bfgs_kernel(rosenbrock, unbounded_step, args, x0, params, history)


def test_run_bfgs_through_a_cached_entry_matches_bfgs() -> None:
    """run_bfgs with an entry that names its objective: the same iterates as bfgs(fun)."""
    direct = bfgs(rosenbrock, [-1.2, 1.0])
    entry = run_bfgs(rosenbrock_bfgs, [-1.2, 1.0])
    assert entry.success and entry.nit == direct.nit
    np.testing.assert_array_equal(entry.x, direct.x)
    np.testing.assert_array_equal(entry.history.f, direct.history.f)


@njit(cache=True)
def nan_objective(x, args, g):
    g[0] = np.nan
    return np.nan


def test_non_finite_start_is_reported() -> None:
    res = bfgs(nan_objective, [1.0])
    assert res.status is Status.NON_FINITE and res.nit == 0


@pytest.mark.parametrize(
    ("cls", "kwargs"),
    [
        (BFGSOptions, {"gtol": -1.0}),
        (BFGSOptions, {"max_iter": -1}),
        (BFGSOptions, {"max_iter": 2.5}),
        (BFGSOptions, {"curvature_eps": 1.0}),
        (BFGSOptions, {"f_target": np.nan}),
    ],
)
def test_bad_options_raise(cls, kwargs) -> None:
    with pytest.raises(KinoptError):
        cls(**kwargs)
