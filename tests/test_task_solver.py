"""Task stacks on whole robots (kinopt.solve_tasks, TaskSolver, IKSolver / Tracker on a Robot):
strict priorities, redundancy, humanoids, warm-started tracking without drift, bad input."""

from __future__ import annotations

import json

import numpy as np
import pytest
from robots import ROBOTS_DIR

import kinopt
from kinopt import KinoptError, Status
from kinopt.ik.stack import TaskStack
from kinopt.tasks import (
    ComPolygonTask,
    FrameTask,
    JointLimitTask,
    ManipulabilityTask,
    PostureTask,
    support_polygon,
)

TCP = "panda_hand_tcp"
FEET = ("left_sole_link", "right_sole_link")
HANDS = ("gripper_left_base_link", "gripper_right_base_link")
SOLE = [[x, y, 0.0] for x in (-0.1, 0.1) for y in (-0.05, 0.05)]


@pytest.fixture(scope="module")
def arm_start(panda_robot):
    q = panda_robot.neutral()
    q[:7] = [0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.8]
    return q


def _humanoid_stack(robot, q_feet, hand_targets, posture):
    poly = support_polygon(robot, q_feet, {f: SOLE for f in FEET})
    return [
        [FrameTask(f, robot.frame_pose(q_feet, f)) for f in FEET] + [ComPolygonTask(poly)],
        [FrameTask(h, t) for h, t in zip(HANDS, hand_targets, strict=True)],
        [PostureTask(posture)],
    ]


@pytest.mark.parametrize("target", [[0.3, 0.2, 0.5], [1.5, 0.5, 0.8]], ids=["reach", "beyond"])
def test_a_lower_level_never_changes_the_primary_error(target, panda_robot, arm_start) -> None:
    """Secondary weights over 1e-6 ... 1e6: the primary error stays the same to 1e-9, whether
    the primary is met or (out of reach) only minimized."""
    joints = list(panda_robot.joint_names[:7])
    errors = []
    for w in (1e-6, 1e-3, 1.0, 1e3, 1e6):
        stack = [
            [FrameTask(TCP, target, mode="position", name="tip")],
            [PostureTask(arm_start, joints=joints, weight=w)],
        ]
        res = kinopt.solve_tasks(panda_robot, stack, q0=arm_start, restarts=0)
        errors.append(res.errors["tip"]["position"])
        assert res.success == (target[0] < 1.0)
    assert np.ptp(errors) < 1e-9
    if target[0] > 1.0:
        assert min(errors) > 0.5  # really out of reach: the error is the least-squares one


@pytest.mark.parametrize("objective", ["limits", "manipulability"])
def test_redundancy_objectives_improve_on_the_primary_only_solution(
    objective, panda_robot, arm_start
) -> None:
    robot = panda_robot
    joints = robot.joint_names[:7]
    measure = JointLimitTask(joints=joints) if objective == "limits" else ManipulabilityTask(TCP)
    rows = TaskStack(robot, [[measure]])  # the objective's own rows: sum x^6, or 1 / w
    rng = np.random.default_rng(5)
    for _ in range(4):
        q_t = arm_start.copy()
        q_t[:7] = rng.uniform(robot.lower[:7], robot.upper[:7])
        target = robot.frame_pose(q_t, TCP)
        primary = kinopt.solve_tasks(robot, [[FrameTask(TCP, target)]], q0=arm_start,
                                     time_budget=None)  # fmt: skip
        assert primary.success
        full = kinopt.solve_tasks(robot, [[FrameTask(TCP, target)], [measure]], q0=primary.q,
                                  time_budget=None)  # fmt: skip
        assert full.success
        assert full.errors[f"pose:{TCP}"]["position"] <= 1e-9
        before = np.sum(rows.evaluate(primary.q)[0] ** 2)
        assert np.sum(rows.evaluate(full.q)[0] ** 2) < before


def test_humanoid_meets_feet_com_and_hands_and_keeps_the_feet_when_hands_are_out_of_reach(
    talos,
) -> None:
    robot, q_hs = talos
    rng = np.random.default_rng(3)
    q_t = q_hs.copy()
    q_t[7:] += rng.uniform(-0.25, 0.25, size=robot.nv - 6)  # a posture near half-sitting
    q_t = np.clip(q_t, robot.lower, robot.upper)
    hands = [robot.frame_pose(q_t, h) for h in HANDS]
    stack = _humanoid_stack(robot, q_hs, hands, q_hs)
    res = kinopt.solve_tasks(robot, stack, q0=q_hs, tol=1e-6, rotation_tol=1e-5)
    assert res.success, res.message
    assert res.infeasible_levels == []
    for h in HANDS:
        assert res.errors[f"pose:{h}"]["position"] <= 1e-6
    far = [h.copy() for h in hands]
    far[0][:3, 3] += [1.5, 0.0, 0.0]  # 1.5 m in front: out of reach with the feet fixed
    res = kinopt.solve_tasks(robot, _humanoid_stack(robot, q_hs, far, q_hs), q0=q_hs, tol=1e-6,
                             time_budget=None, restarts=3)  # (a count: INFEASIBLE is found)
    assert not res.success and res.status in (Status.INFEASIBLE, Status.MAX_ITER)
    assert res.infeasible_levels == [1]
    for f in FEET:
        assert res.errors[f"pose:{f}"]["position"] <= 1e-6
    assert res.errors["com_polygon"]["violation"] <= 1e-6
    json.dumps(res.to_dict())  # a plain-JSON result


def test_g1_humanoid_on_a_floating_base() -> None:
    robot = kinopt.Robot.from_urdf(
        ROBOTS_DIR / "g1_description/urdf/g1_29dof_rev_1_0.urdf", floating_base=True
    )
    q0 = robot.neutral()
    q0[2] = 0.79
    q_t = q0.copy()
    q_t[7:] += np.random.default_rng(0).uniform(-0.2, 0.2, size=robot.nv - 6)
    q_t = np.clip(q_t, robot.lower, robot.upper)
    feet = ["left_ankle_roll_link", "right_ankle_roll_link"]
    hands = ["left_rubber_hand", "right_rubber_hand"]
    stack = [
        [FrameTask(f, robot.frame_pose(q0, f)) for f in feet],
        [FrameTask(h, robot.frame_pose(q_t, h), mode="position") for h in hands],
        [PostureTask(q0)],
    ]
    res = kinopt.solve_tasks(robot, stack, q0=q0, tol=1e-6, rotation_tol=1e-5)
    assert res.success, res.message


def test_tracking_a_circle_with_a_posture_task_returns_to_the_same_configuration(
    panda_robot, arm_start
) -> None:
    robot = panda_robot
    start = robot.frame_pose(arm_start, TCP)
    path = kinopt.cartesian_path("circle", start[:3, 3] - [0.1, 0, 0], 0.1, 60)
    targets = []
    for p in path:
        t = start.copy()
        t[:3, 3] = p
        targets.append(t)
    posture = PostureTask(arm_start, joints=robot.joint_names[:7])
    stack = [[FrameTask(TCP, start, name="hand")], [posture]]
    tracker = kinopt.Tracker(robot, arm_start, tasks=stack)
    laps = []
    for _ in range(3):
        for t in targets:
            assert tracker.step({"hand": t}).success
        laps.append(tracker.q.copy())
    assert np.abs(laps[2] - laps[0]).max() < 1e-6
    # the same path without the posture task drifts along the self-motion
    bare = kinopt.Tracker(robot, arm_start, frame=TCP)
    ends = []
    for _ in range(2):
        for t in targets:
            assert bare.step(t).success
        ends.append(bare.q.copy())
    assert np.abs(ends[1] - ends[0]).max() > 1e-3


def test_one_frame_is_a_task_solver_and_the_chain_ik_names_it(panda_robot, arm_start) -> None:
    """A whole Robot's IK is TaskSolver's (one frame or a stack); IKSolver and solve_ik, the
    IK of one model, refuse a Robot with an error that names it (no class switched behind
    the caller's back)."""
    target = panda_robot.frame_pose(arm_start, TCP)
    solver = kinopt.TaskSolver(panda_robot, frame=TCP, orientation=None)
    res = solver.solve(target[:3, 3], q0=arm_start)
    assert isinstance(res, kinopt.TaskResult)
    assert res.success and res.nit == 0  # already there
    res = kinopt.TaskSolver(panda_robot, frame=TCP, time_budget=None).solve(target)
    assert res.success and res.position_error <= 1e-9 and res.rotation_error <= 1e-9
    stack_solver = kinopt.TaskSolver(panda_robot, [[FrameTask(TCP, target, name="t")]],
                                     time_budget=None)  # fmt: skip
    assert stack_solver.solve({"t": target}).success
    with pytest.raises(KinoptError, match=r"got Robot; a whole Robot is solved by kinopt.TaskS"):
        kinopt.IKSolver(panda_robot)  # type: ignore[arg-type]
    with pytest.raises(KinoptError, match=r"model: a whole Robot is solved by kinopt.TaskSolver"):
        kinopt.solve_ik(panda_robot, target, frame=TCP)  # type: ignore[arg-type]


def test_bad_input_gets_clear_errors(panda_robot, arm_start) -> None:
    target = panda_robot.frame_pose(arm_start, TCP)
    stack = [[FrameTask(TCP, target)]]
    bad = arm_start.copy()
    bad[3] = 1.0  # panda_joint4 lives in [-3.07, -0.07]
    with pytest.raises(KinoptError, match=r"q0\[3\] \(panda_joint4\) = 1 is outside"):
        kinopt.solve_tasks(panda_robot, stack, q0=bad)
    with pytest.raises(KinoptError, match=r"q0 must have shape \(8,\)"):
        kinopt.solve_tasks(panda_robot, stack, q0=[0.0] * 7)
    with pytest.raises(KinoptError, match=r"unknown options \[.tolerance.\]; options: tol, "):
        kinopt.solve_tasks(panda_robot, stack, tolerance=1e-3)
    with pytest.raises(KinoptError, match="max_step must be a finite number > 0"):
        kinopt.solve_tasks(panda_robot, stack, max_step=0.0)
    with pytest.raises(KinoptError, match=r"robot must be a kinopt\.Robot"):
        kinopt.solve_tasks("panda", stack)
    with pytest.raises(KinoptError, match=r"give tasks \(a stack\) or frame"):
        kinopt.TaskSolver(panda_robot)
    with pytest.raises(KinoptError, match="finite"):
        kinopt.TaskSolver(panda_robot, frame=TCP).solve(np.full((4, 4), np.nan))
    with pytest.raises(KinoptError, match="dict task name"):
        kinopt.TaskSolver(panda_robot, [[FrameTask(TCP, target)], [PostureTask()]]).solve(target)


def test_pictures_of_a_solve_and_of_a_tracking_run(talos, tmp_path) -> None:
    from kinopt.viz.robot import plot_robot, plot_task_errors

    robot, q_hs = talos
    hands = [robot.frame_pose(q_hs, h) for h in HANDS]
    stack = _humanoid_stack(robot, q_hs, hands, q_hs)
    res = kinopt.solve_tasks(robot, stack, q0=q_hs)
    tasks = [t for level in stack for t in level]
    fig = plot_robot(robot, res.q, tasks=tasks, errors=res.errors)
    labels = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert len(labels) == len(tasks) and labels[0].startswith("pose:left_sole_link: position")
    fig.savefig(tmp_path / "robot.png")
    stack[1][0] = FrameTask(HANDS[0], hands[0], name="hand")
    tracker = kinopt.Tracker(robot, q_hs, tasks=stack)
    runs = []
    for dz in np.linspace(0.0, 0.05, 5):
        t = hands[0].copy()
        t[2, 3] += dz
        runs.append(tracker.step({"hand": t}))
    fig = plot_task_errors(runs, dt=0.002)
    assert len(fig.axes[0].get_lines()) == 9  # position and rotation of 4 frames + polygon
    fig.savefig(tmp_path / "errors.png")


def test_restarts_draw_the_drivers_stream_and_keep_the_least_shortfall(panda_robot,
                                                                       arm_start) -> None:
    """A stack's random starts are the IK driver's: restart_stream(seed, the stack's
    targets, q0) drawn by uniform_fill over the joints with finite limits (so a solve is
    reproducible, and another target or start explores other starts). Where no attempt
    converges, the attempt of least shortfall is returned, not the first."""
    from kinopt._random import uniform_fill
    from kinopt.ik.driver import restart_stream
    from kinopt.ik.task_solver import StackOptions, random_starts, run_stack, shortfall

    robot = panda_robot
    stack = TaskStack(robot, [[FrameTask(TCP, robot.frame_pose(arm_start, TCP), name="hand")]])
    drawn = random_starts(robot, arm_start, stack.data.floats, 7)
    finite = np.flatnonzero(np.isfinite(robot.lower) & np.isfinite(robot.upper))
    state = np.uint64(restart_stream(7, stack.data.floats, arm_start))
    lo, hi = robot.lower[finite].copy(), robot.upper[finite].copy()
    for _ in range(3):
        expected = np.empty(finite.size)
        state = np.uint64(uniform_fill(state, lo, hi, expected))
        np.testing.assert_array_equal(next(drawn)[finite], expected)
    other = random_starts(robot, arm_start + 0.01, stack.data.floats, 7)
    assert not np.array_equal(next(other), next(random_starts(robot, arm_start,
                                                              stack.data.floats, 7)))

    # a kernel that never converges and ends each attempt at a scripted configuration:
    # the third lies nearest the target, so it is the one returned
    near = arm_start.copy()
    near[0] += 1e-3
    ends = [arm_start + 0.5, arm_start - 0.4, near, arm_start + 0.3]
    ends = [np.clip(e, robot.lower, robot.upper) for e in ends]
    ends[2] = near
    calls = iter(ends)

    def scripted(robot_data, stack_data, params, q_start, q_out):
        q_out[:] = next(calls)
        return int(Status.MAX_ITER), 5

    options = StackOptions(restarts=3, time_budget=None, seed=7)
    res = run_stack(stack, options, arm_start, kernel=scripted)
    np.testing.assert_array_equal(res.q, near)
    assert res.attempts == 4 and res.status is Status.MAX_ITER
    shorts = [shortfall(stack, e, 1e-9, 1e-9) for e in ends]
    assert min(shorts) == shorts[2] and shorts[0] > shorts[2]
