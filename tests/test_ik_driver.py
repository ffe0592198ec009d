"""The compiled driver's parts (kinopt.ik.driver): seed search, classification, wrapping."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

from kinopt._jit import solve_clock
from kinopt.ik.driver import (
    Thresholds,
    budget_spent,
    classify,
    restart_search,
    wrap_into_limits,
)
from kinopt.status import Status


def test_one_classifier_for_every_outcome() -> None:
    th = Thresholds(1e-9, 1e-9, 1e-9, 1e-12, 0.0)
    assert classify(True, 1e-10, 1e-10, 1e-20, 0, th) == Status.CONVERGED
    assert classify(False, 1e-10, 1e-10, 1e-20, 0, th) == Status.LIMITS_VIOLATED
    assert classify(True, 1e-3, 0.0, 1e-6, 0, th) == Status.LOCAL_MINIMUM
    assert classify(True, 1e-3, 0.0, np.inf, Status.NON_FINITE, th) == Status.NON_FINITE
    gap = Thresholds(1e-9, 1e-9, 0.5, 1e-12, 0.5)
    assert classify(True, 0.5, 0.0, 0.125, 0, gap) == Status.UNREACHABLE


def test_a_search_the_clock_ended_claims_no_finding() -> None:
    """Before its attempts are spent, a search has found no local minimum, infeasibility or
    collision it can stand by: those become TIME_BUDGET; a proof (UNREACHABLE) stays."""
    for found in (Status.LOCAL_MINIMUM, Status.LIMITS_VIOLATED, Status.INFEASIBLE,
                  Status.IN_COLLISION):  # fmt: skip
        assert budget_spent(int(found), 3, 10) == Status.TIME_BUDGET
        assert budget_spent(int(found), 10, 10) == found
    for kept in (Status.CONVERGED, Status.UNREACHABLE, Status.NON_FINITE):
        assert budget_spent(int(kept), 3, 10) == kept


def test_angles_are_shifted_into_their_limits_where_a_copy_fits() -> None:
    q = np.array([4.0, -4.0, 10.0, 0.5])
    lower = np.array([-np.pi, -np.pi, 0.0, -np.inf])
    upper = np.array([np.pi, np.pi, 1.0, np.inf])
    wrap_into_limits(q, lower, upper)
    np.testing.assert_allclose(q[:2], [4.0 - 2 * np.pi, -4.0 + 2 * np.pi])
    assert q[2] == 10.0  # no copy of 10 rad fits in [0, 1]
    assert q[3] == 0.5


Found = tuple[tuple[int, float], int, list[int]]


def _search(ranks: list[float], accept: float, max_attempts: int,
            time_budget: float | None = None) -> Found:  # fmt: skip
    """restart_search over starts 0, 1, 2, ... whose attempt ranks ranks[start]."""
    drawn: list[int] = []

    def starts() -> Iterator[np.ndarray]:
        for k in range(len(ranks)):
            drawn.append(k)
            yield np.array([float(k)])

    def attempt(x0: np.ndarray, index: int) -> tuple[float, bool, tuple[int, float]]:
        assert index == int(x0[0])
        rank = ranks[index]
        return rank, rank <= accept, (index, rank)

    found, attempts = restart_search(starts(), attempt, max_attempts, time_budget, solve_clock())
    return found, attempts, drawn


def test_the_python_restart_policy_is_the_drivers() -> None:
    """One restart policy (kinopt.ik.driver.restart_search): the first accepted attempt ends
    the search; else the least rank is kept (the first of equal ones); max_attempts counts
    every attempt; a spent budget ends the search before a restart, never before the first;
    a start is drawn only when it runs."""
    assert _search([5.0, 3.0, 0.5, 0.1], accept=1.0, max_attempts=10)[:2] == ((2, 0.5), 3)
    assert _search([5.0, 3.0, 3.0, 4.0], accept=1.0, max_attempts=10)[:2] == ((1, 3.0), 4)
    found, attempts, drawn = _search([5.0, 4.0, 3.0, 0.0], accept=1.0, max_attempts=2)
    assert (found, attempts, drawn) == ((1, 4.0), 2, [0, 1])
    found, attempts, drawn = _search([5.0, 0.0], accept=1.0, max_attempts=10, time_budget=-1.0)
    assert (found, attempts, drawn) == ((0, 5.0), 1, [0])
    assert _search([5.0, 0.0], accept=1.0, max_attempts=10, time_budget=None)[:2] == ((1, 0.0), 2)
