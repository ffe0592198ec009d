"""Robustness of the barrier planner: a seeded random sweep and the replayed hard cases."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import kinopt
from kinopt.planning.motion_problem import build_motion

LIM = 3 * np.pi / 4
DATA = Path(__file__).parents[1] / "data"


def _instance(rng: np.random.Generator) -> dict:
    n = int(rng.integers(2, 11))
    lengths = rng.uniform(0.3, 1.5, n)
    goal = rng.uniform(-LIM, LIM, n)
    return {
        "lengths": lengths.tolist(),
        "start": rng.uniform(-0.9 * LIM, 0.9 * LIM, n).tolist(),
        "target": kinopt.PlanarArm(lengths).fk(goal).tolist(),
        "stages": int(rng.integers(1, 6)),
    }


def _plan(case: dict, method: str = "auglag") -> tuple[kinopt.MotionPlan, bool]:
    arm = kinopt.PlanarArm(case["lengths"])
    plan = kinopt.plan_motion(
        arm, case["start"], case["target"], stages=case["stages"], limits=(-LIM, LIM),
        method=method, time_budget=None,
    )  # type: ignore[arg-type]
    problem = build_motion(
        arm, case["start"], case["target"], stages=case["stages"], limits=(-LIM, LIM)
    )
    inside = all((np.abs(problem.path(x)[1:]) < LIM).all() for x in plan.history.x)
    return plan, inside


def test_random_sweep_succeeds_and_never_leaves_the_limits() -> None:
    """100 seeded instances (the benchmark runs 500: 100.0%); at least 99 must succeed."""
    rng = np.random.default_rng(12345)
    failures = 0
    for _ in range(100):
        case = _instance(rng)
        plan, inside = _plan(case)
        assert inside and plan.limit_margin >= 0.0
        if not plan.success:
            failures += 1
            # Honest failure: never a false success, a status that says why.
            assert plan.status in (kinopt.Status.INFEASIBLE, kinopt.Status.MAX_ITER)
            assert plan.constraint_violation > 1e-10
    assert failures <= 1


def _hard_cases() -> list[tuple[str, dict]]:
    cases = []
    for path in sorted(DATA.glob("motion_hard_cases_*.json")):
        method = path.stem.rsplit("_", 1)[-1]
        cases += [(method, c) for c in json.loads(path.read_text())]
    return cases


@pytest.mark.parametrize(("method", "case"), _hard_cases())
def test_hard_cases_replay(method: str, case: dict) -> None:
    """Cases that once failed: the augmented Lagrangian (default) must now solve every one;
    the penalty method's failures must stay honest and inside the limits."""
    plan, inside = _plan(case, "auglag")
    assert inside and plan.success, plan.message
    plan, inside = _plan(case, method)
    assert inside
    if not plan.success:
        assert plan.status is not kinopt.Status.CONVERGED and plan.constraint_violation > 1e-10
