"""Hierarchical least squares (kinopt.optimize.hls) against its definition."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sl
from scipy.optimize import minimize

from kinopt.optimize.hls import hls_solve

INF = np.inf


def _reference(a, b, level_start):
    """Level by level: least squares in the null space of the levels above (SciPy)."""
    n = a.shape[1]
    x, z = np.zeros(n), np.eye(n)
    for k in range(len(level_start) - 1):
        ak, bk = a[level_start[k] : level_start[k + 1]], b[level_start[k] : level_start[k + 1]]
        m = ak @ z
        x = x + z @ np.linalg.lstsq(m, bk - ak @ x, rcond=None)[0]
        z = z @ sl.null_space(m, rcond=1e-8)
        if z.shape[1] == 0:
            break
    return x


def _solve(a, b, level_start, inequality=None, lower=None, upper=None, max_step=INF):
    n = a.shape[1]
    x = np.empty(n)
    ineq = np.zeros(a.shape[0], dtype=bool) if inequality is None else inequality
    lo = np.full(n, -INF) if lower is None else lower
    hi = np.full(n, INF) if upper is None else upper
    hls_solve(
        a, b, np.array(level_start), ineq, lo, hi, 0.0, 1e-10, max_step, len(level_start) - 1, x
    )
    return x


@pytest.mark.parametrize("seed", range(5))
def test_equality_levels_match_the_null_space_reference(seed) -> None:
    rng = np.random.default_rng(seed)
    a, b = rng.normal(size=(15, 9)), rng.normal(size=15)
    levels = [0, 3, 7, 15]  # 3 + 4 rows leave 2 directions for the last 8 rows
    np.testing.assert_allclose(_solve(a, b, levels), _reference(a, b, levels), atol=1e-12)


def test_a_rank_deficient_level_leaves_the_directions_it_does_not_use() -> None:
    rng = np.random.default_rng(1)
    row = rng.normal(size=6)
    a = np.vstack([row, 2.0 * row, rng.normal(size=(4, 6))])  # level 1 has rank 1
    b = np.array([1.0, 2.0, *rng.normal(size=4)])
    x = _solve(a, b, [0, 2, 6])
    np.testing.assert_allclose(a[:2] @ x, b[:2], atol=1e-12)  # consistent: met exactly
    np.testing.assert_allclose(x, _reference(a, b, [0, 2, 6]), atol=1e-12)


def test_strict_priority_whatever_the_scale_of_the_lower_level() -> None:
    rng = np.random.default_rng(2)
    a, b = rng.normal(size=(9, 5)), rng.normal(size=9)  # level 1: 3 rows, level 2: 6 rows
    first = [a[:3] @ _solve(np.vstack([a[:3], s * a[3:]]), np.r_[b[:3], s * b[3:]], [0, 3, 9])
             for s in (1e-6, 1.0, 1e6)]  # fmt: skip
    for f in first:
        np.testing.assert_allclose(f, b[:3], atol=1e-10)


def test_bounds_are_hard_and_lower_levels_cannot_break_higher_ones() -> None:
    rng = np.random.default_rng(3)
    a = rng.normal(size=(8, 6))
    b = 3.0 * rng.normal(size=8)
    lo, hi = np.full(6, -0.5), np.full(6, 0.5)
    x = _solve(a, b, [0, 2, 8], lower=lo, upper=hi)
    assert (x >= lo - 1e-15).all() and (x <= hi + 1e-15).all()
    # level 1 alone within the bounds, by a general solver: hls reaches the same optimum
    f1 = lambda v: float(np.sum((a[:2] @ v - b[:2]) ** 2))  # noqa: E731
    best = minimize(f1, np.zeros(6), bounds=list(zip(lo, hi, strict=True)), method="L-BFGS-B")
    assert f1(x) <= best.fun + 1e-9


def test_an_inequality_row_holds_when_the_level_below_pushes_against_it() -> None:
    a = np.array([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    b = np.array([0.5, 3.0, 0.0])  # level 1: x0 <= 0.5; level 2: x0 + x1 ~ 3, x1 ~ 0
    ineq = np.array([True, False, False])
    x = _solve(a, b, [0, 1, 3], inequality=ineq)
    assert x[0] <= 0.5 + 1e-12
    np.testing.assert_allclose(x, [0.5, 1.25], atol=1e-12)  # the best of level 2 on x0 = 0.5


def test_the_trust_region_is_spent_by_priority() -> None:
    a = np.eye(2)
    b = np.array([0.3, 5.0])  # level 1 asks 0.3 of x0, level 2 asks 5 of x1
    x = _solve(a, b, [0, 1, 2], max_step=0.5)
    np.testing.assert_allclose(x, [0.3, 0.5], atol=1e-12)
    x = _solve(a[::-1].copy(), b[::-1].copy(), [0, 1, 2], max_step=0.5)
    np.testing.assert_allclose(x, [0.0, 0.5], atol=1e-12)  # level 1 takes it all
