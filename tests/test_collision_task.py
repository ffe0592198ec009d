"""Collision avoidance in task stacks (kinopt.tasks.collision): rows against finite
differences, and every collision-free IK solution checked by coal on the real meshes."""

from __future__ import annotations

import numpy as np
import pytest
from coal_oracle import panda_clearance
from conftest import central_difference
from robots import ROBOTS_DIR

import kinopt
from kinopt import KinoptError, Status
from kinopt.collision import Scene, robot_collision_model
from kinopt.ik.stack import TaskStack
from kinopt.tasks import CollisionTask, FrameTask

PANDA = ROBOTS_DIR / "panda_description/urdf/panda.urdf"
OBSTACLE = {"type": "sphere", "center": [0.45, 0.0, 0.45], "radius": 0.08}
SCENE = [OBSTACLE, {"type": "halfspace", "normal": [0, 0, 1], "offset": -0.01}]


@pytest.fixture(scope="module")
def setup(panda_robot):
    model = robot_collision_model(
        PANDA, panda_robot, srdf=ROBOTS_DIR / "panda_description/srdf/panda.srdf"
    )
    return panda_robot, CollisionTask(model, Scene(SCENE), margin=0.01)


def test_collision_rows_match_finite_differences(setup, rng) -> None:
    robot, task = setup
    stack = TaskStack(robot, [[task]])
    assert stack.rows == 10 + len(task.model.pairs)  # moving links + self pairs
    for _ in range(3):
        q = robot.neutral()
        q[:7] = rng.uniform(robot.lower[:7], robot.upper[:7])
        e, jac = stack.evaluate(q)
        fd = central_difference(
            lambda v, q=q: stack.evaluate(robot.integrate(q, v))[0], np.zeros(robot.nv), h=1e-7
        )
        np.testing.assert_allclose(jac, fd, atol=1e-5)
        violation = task.errors(robot, q)["violation"]  # NumPy, from the spheres
        assert max(0.0, e.max()) == pytest.approx(violation, abs=1e-12)


def _free_start(robot, task, rng):
    """A configuration at least the margin from everything (by sampling)."""
    while True:
        q = robot.neutral()
        q[:7] = rng.uniform(robot.lower[:7], robot.upper[:7])
        if task.errors(robot, q)["violation"] == 0.0:
            return q


def test_collision_free_ik_is_collision_free_for_coal_too(setup) -> None:
    robot, task = setup
    rng = np.random.default_rng(11)
    q0 = _free_start(robot, task, rng)
    solved = 0
    while solved < 4:
        q_t = robot.neutral()
        q_t[:7] = rng.uniform(robot.lower[:7], robot.upper[:7])
        if task.errors(robot, q_t)["violation"] > 0.0:
            continue  # only targets some collision-free configuration reaches
        target = robot.frame_pose(q_t, "panda_hand_tcp")
        res = kinopt.solve_tasks(robot, [[task], [FrameTask("panda_hand_tcp", target)]], q0=q0,
                                 time_budget=None)  # fmt: skip
        assert res.success, res.message
        assert res.errors["collision"]["distance"] >= 0.01 - 1e-9
        assert panda_clearance(res.q, [OBSTACLE]) >= 0.01 - 1e-9  # spheres enclose the meshes
        solved += 1


def test_collision_task_input_checks(setup) -> None:
    robot, task = setup
    with pytest.raises(KinoptError, match="CollisionModel"):
        CollisionTask("panda")
    with pytest.raises(KinoptError, match="margin must be"):
        CollisionTask(task.model, margin=-0.1)
    with pytest.raises(KinoptError, match=r"kinopt\.collision\.Scene"):
        CollisionTask(task.model, [OBSTACLE])
    name, distance = task.closest(robot, robot.neutral())
    assert isinstance(name, str) and np.isfinite(distance)


def test_a_start_in_collision_is_refused_and_a_blocked_target_says_in_collision(setup) -> None:
    robot, task = setup
    q_in = robot.neutral()
    q_in[:7] = [0.0, 0.6, 0.0, -1.2, 0.0, 1.6, 0.8]
    name, distance = task.closest(robot, q_in)
    if distance >= 0.0:  # find a configuration whose spheres overlap the obstacle
        rng = np.random.default_rng(2)
        while distance >= 0.0:
            q_in[:7] = rng.uniform(robot.lower[:7], robot.upper[:7])
            name, distance = task.closest(robot, q_in)
    target = kinopt.pose([0.45, 0.0, 0.45])  # the hand inside the obstacle
    solver = kinopt.TaskSolver(robot, [[task], [FrameTask("panda_hand_tcp", target)]])
    with pytest.raises(KinoptError, match=rf"q0 is in collision: {name} overlap by"):
        solver.solve(q0=q_in)
    blocked = kinopt.TaskSolver(robot, [[FrameTask("panda_hand_tcp", target)], [task]],
                                time_budget=None, restarts=4)  # (a count: IN_COLLISION is found)
    res = blocked.solve(
        q0=_free_start(robot, task, np.random.default_rng(3))
    )  # the hand first: it must enter the obstacle
    assert not res.success and res.status == Status.IN_COLLISION
    assert res.closest is not None and res.closest[1] < 0.01
    assert "closest" in res.message
    timed = kinopt.TaskSolver(robot, [[FrameTask("panda_hand_tcp", target)], [task]],
                              time_budget=0.02, restarts=10**6)  # (the clock ends it)
    assert timed.solve(q0=_free_start(robot, task, np.random.default_rng(3))).status == (
        Status.TIME_BUDGET)  # fmt: skip
