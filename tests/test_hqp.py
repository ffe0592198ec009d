"""The cascade of QPs (kinopt.optimize.hqp), each level by the active-set QP or by the
interior point, against the null-space hierarchical least squares (kinopt.optimize.hls) and
SciPy, and task stacks solved with method="sqp" and "ipm"."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import minimize

import kinopt
from kinopt import KinoptError
from kinopt.optimize.hls import hls_solve
from kinopt.optimize.hqp import hqp_solve
from kinopt.tasks import ComPolygonTask, FrameTask, PostureTask, support_polygon

N = 7
STARTS = np.array([0, 3, 8, 12])


def _levels(a, b, ineq, x) -> list[float]:
    """Each level's residual norm (inequalities: their violation)."""
    out = []
    for k in range(3):
        r = a[STARTS[k] : STARTS[k + 1]] @ x - b[STARTS[k] : STARTS[k + 1]]
        r = np.where(ineq[STARTS[k] : STARTS[k + 1]], np.maximum(r, 0.0), r)
        out.append(float(np.linalg.norm(r)))
    return out


@pytest.mark.parametrize("interior", [False, True], ids=["active-set", "interior"])
def test_equality_hierarchies_match_the_null_space_solution(interior) -> None:
    """Levels 1 and 2 hold 8 rows on 7 unknowns (dependent): level 3 gets what is left."""
    rng = np.random.default_rng(0)
    for _ in range(20):
        a, b = rng.normal(size=(12, N)), rng.normal(size=12)
        ineq = np.zeros(12, dtype=bool)
        lo, hi = np.full(N, -np.inf), np.full(N, np.inf)
        x1, x2 = np.empty(N), np.empty(N)
        hls_solve(a, b, STARTS, ineq, lo, hi, 1e-9, 1e-8, np.inf, 3, x1)
        hqp_solve(a, b, STARTS, ineq, lo, hi, 1e-9, 1e-8, np.inf, 3, x2, interior)
        np.testing.assert_allclose(x2, x1, atol=1e-9)


@pytest.mark.parametrize("interior", [False, True], ids=["active-set", "interior"])
def test_bounds_and_inequalities_level_by_level_optimal(interior) -> None:
    """With bounds and inequality rows: the first level's violation is SciPy's minimum over
    the bounds (an independent QP), never worse than the null-space method's; every
    bound holds."""
    rng = np.random.default_rng(1)
    better = 0
    for _ in range(20):
        a, b = rng.normal(size=(12, N)), rng.normal(size=12)
        ineq = rng.uniform(size=12) < 0.4
        lo, hi = np.full(N, -0.3), np.full(N, 0.3)
        x1, x2 = np.empty(N), np.empty(N)
        hls_solve(a, b, STARTS, ineq, lo, hi, 1e-9, 1e-8, np.inf, 3, x1)
        hqp_solve(a, b, STARTS, ineq, lo, hi, 1e-9, 1e-8, np.inf, 3, x2, interior)
        if interior:  # after the crossover: the active-set cascade's optima
            x3 = np.empty(N)
            hqp_solve(a, b, STARTS, ineq, lo, hi, 1e-9, 1e-8, np.inf, 3, x3, False)
            np.testing.assert_allclose(x2, x3, atol=1e-9)
        assert (x2 >= lo - 1e-12).all() and (x2 <= hi + 1e-12).all()

        def first(x, a=a, b=b, ineq=ineq):
            return 0.5 * _levels(a, b, ineq, x)[0] ** 2

        ref = minimize(first, np.zeros(N), method="SLSQP", bounds=[(-0.3, 0.3)] * N,
                       options={"ftol": 1e-15, "maxiter": 500})  # fmt: skip
        assert first(x2) <= ref.fun + 1e-9
        assert _levels(a, b, ineq, x2)[0] <= _levels(a, b, ineq, x1)[0] + 1e-9
        better += _levels(a, b, ineq, x2)[0] < _levels(a, b, ineq, x1)[0] - 1e-6
    assert better >= 1  # the grow-only active set of hls is not always optimal


@pytest.mark.parametrize("interior", [False, True], ids=["active-set", "interior"])
def test_dependent_equalities_of_a_higher_level_are_accepted(interior) -> None:
    """Level 2 repeats a row of level 1 (dependent, consistent with what level 1 reached):
    the cascade goes on to level 3 instead of stopping."""
    rng = np.random.default_rng(2)
    a, b = rng.normal(size=(12, N)), rng.normal(size=12)
    a[3], b[3] = a[0], b[0] + 1.0  # level 2's first row: level 1's first, another target
    ineq = np.zeros(12, dtype=bool)
    lo, hi = np.full(N, -np.inf), np.full(N, np.inf)
    x = np.empty(N)
    hqp_solve(a, b, STARTS, ineq, lo, hi, 1e-9, 1e-8, np.inf, 3, x, interior)
    x1 = np.empty(N)
    hls_solve(a, b, STARTS, ineq, lo, hi, 1e-9, 1e-8, np.inf, 3, x1)
    np.testing.assert_allclose(x, x1, atol=1e-8)


@pytest.mark.parametrize("method", ["sqp", "ipm"])
@pytest.mark.parametrize("target", [[0.3, 0.2, 0.5], [1.5, 0.5, 0.8]], ids=["reach", "beyond"])
def test_stack_with_qps_keeps_the_primary_error(target, method, panda_robot) -> None:
    """method="sqp" / "ipm": the primary error does not depend on the secondary weight, as
    with the default method, and is no larger than the default's (out of reach, with the
    joint limits active, the QP cascade's exact level-1 optimum is 2 mm closer)."""
    q0 = panda_robot.neutral()
    q0[:7] = [0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.8]
    joints = list(panda_robot.joint_names[:7])
    errors = []
    for w in (1e-6, 1.0, 1e6):
        stack = [
            [FrameTask("panda_hand_tcp", target, mode="position", name="tip")],
            [PostureTask(q0, joints=joints, weight=w)],
        ]
        res = kinopt.solve_tasks(panda_robot, stack, q0=q0, restarts=0, method=method)
        assert res.success == (target[0] < 1.0)
        assert (res.q >= panda_robot.lower).all() and (res.q <= panda_robot.upper).all()
        errors.append(res.errors["tip"]["position"])
    ref = kinopt.solve_tasks(panda_robot, stack, q0=q0, restarts=0)
    assert np.ptp(errors) < 1e-9
    assert errors[0] <= ref.errors["tip"]["position"] + 1e-9
    with pytest.raises(KinoptError, match="method must be one of"):
        kinopt.solve_tasks(panda_robot, stack, q0=q0, method="lm")


@pytest.mark.parametrize("method", ["sqp", "ipm"])
def test_humanoid_stack_with_qps(talos, method) -> None:
    robot, q_hs = talos
    rng = np.random.default_rng(3)
    q_t = np.clip(q_hs + np.r_[np.zeros(7), rng.uniform(-0.25, 0.25, robot.nv - 6)],
                  robot.lower, robot.upper)  # fmt: skip
    feet = ("left_sole_link", "right_sole_link")
    hands = ("gripper_left_base_link", "gripper_right_base_link")
    sole = [[x, y, 0.0] for x in (-0.1, 0.1) for y in (-0.05, 0.05)]
    poly = support_polygon(robot, q_hs, {f: sole for f in feet})
    stack = [
        [FrameTask(f, robot.frame_pose(q_hs, f)) for f in feet] + [ComPolygonTask(poly)],
        [FrameTask(h, robot.frame_pose(q_t, h)) for h in hands],
        [PostureTask(q_hs)],
    ]
    res = kinopt.solve_tasks(robot, stack, q0=q_hs, tol=1e-6, rotation_tol=1e-5, method=method)
    assert res.success, res.message
    for h in hands:
        assert res.errors[f"pose:{h}"]["position"] <= 1e-6
