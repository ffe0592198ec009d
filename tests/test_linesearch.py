"""Strong-Wolfe line search: postconditions on many functions, failures reported."""

from __future__ import annotations

import numpy as np
import pytest
from numba import njit
from testfunctions import booth, quadratic, rosenbrock

from kinopt import KinoptError, Status
from kinopt.optimize import WolfeOptions, line_search


def assert_wolfe(fun, args, x, p, res, c1: float, c2: float) -> None:
    g0 = np.empty_like(x)
    f0 = fun(x, args, g0)
    d0 = g0 @ p
    g1 = np.empty_like(x)
    f1 = fun(x + res.alpha * p, args, g1)
    assert f1 <= f0 + c1 * res.alpha * d0 + 1e-14 * abs(f0), "sufficient decrease"
    assert abs(g1 @ p) <= c2 * abs(d0) + 1e-14, "curvature"


@njit(cache=True)
def wavy(x, args, g):
    """A 1-D function with many local minima: x^2/10 + sin(3x)."""
    g[0] = 0.2 * x[0] + 3.0 * np.cos(3.0 * x[0])
    return 0.1 * x[0] ** 2 + np.sin(3.0 * x[0])


@njit(cache=True)
def barrier_1d(x, args, g):
    """-log(1 - x) + x^2: finite only for x < 1 (a barrier's domain)."""
    if x[0] >= 1.0:
        g[0] = np.nan
        return np.inf
    g[0] = 1.0 / (1.0 - x[0]) + 2.0 * x[0]
    return -np.log(1.0 - x[0]) + x[0] ** 2


@pytest.mark.parametrize("c1,c2", [(0.1, 0.4), (1e-4, 0.9), (0.3, 0.35)])
def test_wolfe_conditions_hold_on_random_descent_directions(c1, c2, rng) -> None:
    opts = WolfeOptions(c1=c1, c2=c2)
    cases = [(rosenbrock, (), 2), (rosenbrock, (), 6), (booth, (), 2), (wavy, (), 1)]
    a = rng.normal(size=(4, 4))
    cases.append((quadratic, (a @ a.T + 0.1 * np.eye(4), rng.normal(size=4)), 4))
    for fun, args, n in cases:
        for _ in range(10):
            x = rng.uniform(-2, 2, n)
            g = np.empty(n)
            fun(x, args, g)
            p = -g * rng.uniform(1e-3, 10.0)  # badly and well scaled steepest descent
            for alpha_init in (1.0, 1e-4, 50.0):
                res = line_search(fun, x, p, args=args, options=opts, alpha_init=alpha_init)
                assert res.success, res.message
                assert res.alpha > 0
                assert_wolfe(fun, args, x, p, res, c1, c2)
                np.testing.assert_allclose(res.x, x + res.alpha * p)


def test_not_a_descent_direction_is_reported() -> None:
    res = line_search(booth, [0.0, 0.0], [-1.0, -1.0])  # grad at 0 is (-34, -38): this ascends
    assert not res.success and res.status is Status.LINE_SEARCH_FAILED
    assert "not a descent direction" in res.message
    assert res.alpha == 0.0


def test_backs_off_from_a_non_finite_region() -> None:
    # From x = 0 along +1 the first trial (alpha = 5) is outside the domain x < 1.
    res = line_search(barrier_1d, [0.0], [-1.0])
    assert res.success  # descent is towards -x
    res = line_search(barrier_1d, [-2.0], [5.0], alpha_init=1.0)
    assert res.success and res.x[0] < 1.0
    assert np.isfinite(res.f)


def test_alpha_max_caps_the_step() -> None:
    res = line_search(rosenbrock, [-1.2, 1.0], [1.0, 0.0], alpha_max=1e-3)
    assert res.success and res.alpha <= 1e-3


def test_evaluation_limit_is_respected_and_reported() -> None:
    res = line_search(wavy, [0.0], [-1e6], options=WolfeOptions(max_eval=2))
    assert res.nfev <= 3  # the limit plus the evaluation at alpha = 0
    assert not res.success and "limit" in res.message
    assert res.status is Status.MAX_ITER and res.to_dict()["status"] == "max_iter"


@pytest.mark.parametrize(
    "kwargs",
    [{"c1": 0.5, "c2": 0.4}, {"c1": 0.0, "c2": 0.4}, {"c1": 0.1, "c2": 1.0}, {"max_eval": 1}],
)
def test_bad_options_raise(kwargs) -> None:
    with pytest.raises(KinoptError):
        WolfeOptions(**kwargs)


def test_bad_arguments_raise() -> None:
    with pytest.raises(KinoptError, match="p must have shape"):
        line_search(booth, [0.0, 0.0], [1.0])
    with pytest.raises(KinoptError, match="alpha_init"):
        line_search(booth, [0.0, 0.0], [1.0, 1.0], alpha_init=0.0)
