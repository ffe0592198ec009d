"""The result family (kinopt.result): every solve's result has status, success, message, nit,
time and a JSON-ready to_dict(), is frozen, and keeps its iterations in one History layout
(a batch, one row per target, has the arrays, a message, time and to_dict())."""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
from hock_schittkowski import HS_PROBLEMS
from testfunctions import rosenbrock, rosenbrock_residual

import kinopt
from kinopt import History, Result, Status
from kinopt.optimize import bfgs, levenberg_marquardt, line_search
from kinopt.optimize.ipm import ipm
from kinopt.optimize.qp import quadratic_program
from kinopt.optimize.sqp import sqp
from kinopt.result import json_ready

ARM = kinopt.PlanarArm([1.0, 1.0, 1.0])
HS = next(iter(HS_PROBLEMS.values()))

# name -> a call that solves something small and returns its result
SOLVES: dict[str, Callable[[], Any]] = {
    "bfgs": lambda: bfgs(rosenbrock, [-1.2, 1.0]),
    "levenberg_marquardt": lambda: levenberg_marquardt(rosenbrock_residual, [-1.2, 1.0], 2),
    "line_search": lambda: line_search(rosenbrock, [-1.2, 1.0], [1.0, 0.0]),
    "quadratic_program": lambda: quadratic_program(np.eye(2), np.array([-1.0, 0.0]),
                                                   np.array([[1.0, 0.0]]), np.array([0.5])),
    "sqp": lambda: sqp(HS.problem, HS.x0),
    "ipm": lambda: ipm(HS.problem, HS.x0),
    "ik lm": lambda: kinopt.IKSolver(ARM).solve([1.5, 1.0], [0.3, 0.3, 0.3]),
    "ik sqp": lambda: kinopt.IKSolver(ARM, method="sqp").solve([1.5, 1.0], [0.3, 0.3, 0.3]),
    "ik unreachable": lambda: kinopt.IKSolver(ARM).solve([4.0, 0.0]),
    "ik batch": lambda: kinopt.IKSolver(ARM).solve_batch([[1.5, 1.0], [4.0, 0.0]]),
    "plan_motion": lambda: kinopt.plan_motion(ARM, [0.3, 0.3, 0.3], [1.5, 1.0], stages=5,
                                              restarts=0),
    "mpc": lambda: kinopt.MPC(ARM, horizon=3, time_budget=None).step([0.3, 0.3, 0.3],
                                                                     [1.5, 1.0]),
}  # fmt: skip


@pytest.mark.parametrize("name", sorted(SOLVES))
def test_every_result_has_the_family_shape(name: str) -> None:
    res = SOLVES[name]()
    assert isinstance(res, Result) or isinstance(res, kinopt.BatchResult), name
    d = res.to_dict()
    json.dumps(d)  # JSON-ready: no array, no Status member, no inf left
    assert d["time"] == res.time and math.isfinite(res.time) and res.time >= 0.0
    assert isinstance(res.message, str) and res.message and d["message"] == res.message
    if isinstance(res, kinopt.BatchResult):  # one row per target
        assert res.status.dtype == np.int8 and d["success_rate"] == 0.5
        return
    assert isinstance(res.status, Status) and d["status"] == str(res.status)
    assert res.success is (res.status is Status.CONVERGED) and d["success"] == res.success
    assert isinstance(res.nit, int) and res.nit >= 0 and d["nit"] == res.nit
    history = getattr(res, "history", None)
    if history is not None:
        assert isinstance(history, History) and len(history) == res.nit + 1, name
        assert history.x.shape[0] == len(history) and history.flag.dtype == bool
        for column in ("f", "grad_norm", "violation", "complementarity", "step", "parameter"):
            assert getattr(history, column).shape == (len(history),), (name, column)
    if dataclasses.is_dataclass(res):
        field = dataclasses.fields(res)[0].name
        with pytest.raises(dataclasses.FrozenInstanceError):
            setattr(res, field, None)


def test_histories_mean_the_same_columns() -> None:
    """The step column is ||x_k - x_{k-1}|| whatever wrote the history; the constrained
    solvers' violation column ends at the violation their KKT residuals report."""
    for res in (bfgs(rosenbrock, [-1.2, 1.0]), sqp(HS.problem, HS.x0),
                kinopt.IKSolver(ARM, method="ipm").solve([1.5, 1.0], [0.3, 0.3, 0.3])):  # fmt: skip
        h = res.history
        assert h.step[0] == 0.0
        np.testing.assert_allclose(h.step[1:], np.linalg.norm(np.diff(h.x, axis=0), axis=1),
                                   rtol=1e-12, atol=1e-15)  # fmt: skip
    res = sqp(HS.problem, HS.x0)
    assert res.history.violation[-1] == pytest.approx(res.kkt[1], abs=1e-15)
    assert res.history.grad_norm[-1] == pytest.approx(res.kkt[0], abs=1e-15)


def test_an_outer_loop_history_starts_at_the_start() -> None:
    """Row 0 of a motion plan's outer history is the start phi = 0 (no inner solve yet:
    nan stationarity), the last row the returned plan; mu is the parameter column."""
    plan = kinopt.plan_motion(ARM, [0.3, 0.3, 0.3], [1.5, 1.0], stages=5, restarts=0,
                              method="penalty")  # fmt: skip
    h = plan.history
    assert np.isnan(h.grad_norm[0]) and not np.isnan(h.grad_norm[1:]).any()
    np.testing.assert_array_equal(h.x[0], np.zeros(5 * 3))
    np.testing.assert_allclose(h.x[-1], plan.velocities.ravel())
    assert h.parameter[0] == h.parameter[1]  # (the start row: the first solve's weight)
    np.testing.assert_array_equal(h.parameter[2:], 2.0 * h.parameter[1:-1])  # mu <- 2 mu
    assert h.violation[-1] == pytest.approx(plan.constraint_violation, abs=1e-12)


def test_json_ready_turns_what_json_cannot_hold() -> None:
    out = json_ready({"a": np.array([1.0, np.inf]), "s": Status.MAX_ITER, "t": (1, np.int64(2)),
                      "n": math.nan})  # fmt: skip
    assert out == {"a": [1.0, None], "s": "max_iter", "t": [1, 2], "n": None}


def test_a_tracker_returns_one_type_for_a_model_and_for_a_robot(panda_robot) -> None:
    """Tracker.step gives a PoseResult: an IKResult for a model, a TaskResult for a robot's
    stack, with the same fields."""
    from kinopt.tasks import FrameTask

    arm = kinopt.Tracker(ARM, [0.3, 0.3, 0.3]).step([1.5, 1.0])
    q = panda_robot.neutral()
    tcp = panda_robot.frame_pose(q, "panda_hand_tcp")
    robot = kinopt.Tracker(panda_robot, q, tasks=[[FrameTask("panda_hand_tcp", tcp, name="hand")]]
                           ).step({"hand": tcp})  # fmt: skip
    for res in (arm, robot):
        assert isinstance(res, kinopt.PoseResult) and res.success
        assert res.position_error <= 1e-9 and res.attempts >= 1 and res.closest is None
    assert type(arm) is kinopt.IKResult and type(robot) is kinopt.TaskResult
