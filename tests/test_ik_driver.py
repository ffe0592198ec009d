"""The compiled driver's parts (kinopt.ik.driver): seed search, classification, wrapping."""

from __future__ import annotations

import numpy as np

from kinopt.ik.driver import Thresholds, budget_spent, classify, wrap_into_limits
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
