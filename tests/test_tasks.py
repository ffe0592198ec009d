"""Tasks (kinopt.tasks): every Jacobian against finite differences, the errors they report,
and their input checks."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import central_difference

from kinopt import KinoptError, pose
from kinopt.ik.stack import TaskStack
from kinopt.tasks import (
    ComPolygonTask,
    ComTask,
    FrameTask,
    JointLimitTask,
    ManipulabilityTask,
    PostureTask,
    RegularizationTask,
    support_polygon,
)


def _random_q(robot, rng, base=None):
    q = robot.neutral() if base is None else base.copy()
    finite = np.isfinite(robot.lower)
    q[finite] = rng.uniform(robot.lower[finite], robot.upper[finite])
    if robot.floating_base:
        q[:3] = rng.normal(size=3)
        quat = rng.normal(size=4)
        q[3:7] = quat / np.linalg.norm(quat)
    return q


def _all_tasks(robot, frame, other, target):
    return [
        FrameTask(frame, target, name="pose"),
        FrameTask(frame, target[:3, 3], mode="position", name="position"),
        FrameTask(frame, target, mode="orientation", weight=[1, 2, 3], name="orientation"),
        FrameTask(frame, target, relative_to=other, name="relative"),
        PostureTask(weight=2.0),
        JointLimitTask(),
        JointLimitTask(power=1, name="liegeois"),
        ComTask([0.1, 0.0, 0.5], axes="xy"),
        ComPolygonTask([[0, 0], [1, 0], [0, 1], [0.2, 0.2]], margin=0.01),
        ManipulabilityTask(frame, base=other),
        ManipulabilityTask(frame, rows="position", name="manipulability_p"),
    ]


@pytest.mark.parametrize(
    "which, frame, other",
    [("panda", "panda_hand_tcp", "panda_link1"), ("talos", "arm_left_7_link", "torso_2_link")],
)
def test_every_task_jacobian_matches_finite_differences(
    which, frame, other, panda_robot, talos, rng
) -> None:
    robot = panda_robot if which == "panda" else talos[0]
    q = _random_q(robot, rng)
    target = robot.frame_pose(_random_q(robot, rng), frame)
    stack = TaskStack(robot, [_all_tasks(robot, frame, other, target)])
    _, jac = stack.evaluate(q)
    fd = central_difference(lambda v: stack.evaluate(robot.integrate(q, v))[0], np.zeros(robot.nv))
    for task in stack.tasks:
        rows = stack.rows_of(task.name)
        scale = max(1.0, np.abs(fd[rows]).max())
        np.testing.assert_allclose(jac[rows], fd[rows], atol=2e-6 * scale, err_msg=task.name)


def test_regularization_rows_are_the_identity(panda_robot) -> None:
    stack = TaskStack(panda_robot, [[RegularizationTask(weight=0.1)]])
    e, jac = stack.evaluate(panda_robot.neutral())
    np.testing.assert_array_equal(e, 0.0)
    np.testing.assert_array_equal(jac, np.eye(panda_robot.nv))
    np.testing.assert_array_equal(stack.data.weights, 0.1)


def test_compiled_rows_agree_with_the_reported_errors(panda_robot, rng) -> None:
    robot = panda_robot
    q = _random_q(robot, rng)
    target = robot.frame_pose(_random_q(robot, rng), "panda_hand_tcp")
    tasks = _all_tasks(robot, "panda_hand_tcp", "panda_link1", target)
    stack = TaskStack(robot, [tasks])
    e, _ = stack.evaluate(q)
    err = {t.name: t.errors(robot, q) for t in tasks}
    assert np.linalg.norm(e[stack.rows_of("pose")][:3]) == pytest.approx(err["pose"]["position"])
    assert np.linalg.norm(e[stack.rows_of("pose")][3:]) == pytest.approx(err["pose"]["rotation"])
    m = tasks[-2].value(robot, q)
    assert e[stack.rows_of("manipulability:panda_hand_tcp")][0] == pytest.approx(1.0 / m)
    margins = 1.0 - np.abs(np.cbrt(e[stack.rows_of("limits")]))  # rows x^3
    assert margins.min() == pytest.approx(err["limits"]["min_margin"])


def test_manipulability_is_yoshikawas_measure_with_its_exact_gradient(panda_robot, rng) -> None:
    robot = panda_robot
    task = ManipulabilityTask("panda_hand_tcp")
    q = _random_q(robot, rng)
    cols = [robot.column(k) for k in task.path(robot)]
    j = robot.frame_jacobian(q, "panda_hand_tcp")[:, cols]
    assert task.value(robot, q) == pytest.approx(np.sqrt(np.linalg.det(j @ j.T)))
    stack = TaskStack(robot, [[task]])
    _, jac = stack.evaluate(q)
    w = task.value(robot, q)
    grad_w = central_difference(
        lambda v: task.value(robot, robot.integrate(q, v)), np.zeros(robot.nv)
    )
    np.testing.assert_allclose(-jac[0] * w * w, grad_w, atol=1e-7)  # d(1/w) = -dw / w^2


def test_a_relative_frame_task_holds_two_hands_on_a_box(talos) -> None:
    robot, q = talos
    left, right = "gripper_left_base_link", "gripper_right_base_link"
    rel = np.linalg.inv(robot.frame_pose(q, right)) @ robot.frame_pose(q, left)
    task = FrameTask(left, rel, relative_to=right)
    assert task.errors(robot, q)["position"] < 1e-12
    moved = q.copy()
    moved[:3] += [0.3, -0.2, 0.1]  # the whole robot moves: the grip does not change
    assert task.errors(robot, moved)["position"] < 1e-12


def test_support_polygon_is_the_hull_of_both_soles(talos) -> None:
    robot, q = talos
    sole = [[x, y, 0.0] for x in (-0.1, 0.1) for y in (-0.05, 0.05)]
    poly = support_polygon(robot, q, {"left_sole_link": sole, "right_sole_link": sole})
    assert poly.shape == (4, 2)  # two parallel feet: one rectangle
    com = ComPolygonTask(poly)
    assert com.errors(robot, q)["violation"] == 0.0  # half-sitting stands over its feet
    assert not com.met({"violation": 0.1}, 1e-6, 1e-6)


@pytest.mark.parametrize(
    "make, match",
    [
        (lambda: FrameTask("panda_hand", np.eye(3)), "4x4 pose"),
        (lambda: FrameTask("panda_hand", [np.nan] * 3, mode="position"), "finite"),
        (lambda: FrameTask("panda_hand", np.eye(4), weight=0.0), "> 0"),
        (lambda: FrameTask("panda_hand", np.eye(4), weight=[1, 1, 1]), r"shape \(6,\)"),
        (lambda: FrameTask("panda_hand", np.eye(4), mode="twist"), "mode"),
        (lambda: FrameTask("panda_hand", 2 * np.eye(4)), "rigid transform"),
        (lambda: ComTask([0, 0, 0], axes="xq"), "axes"),
        (lambda: ComPolygonTask([[0, 0], [1, 1], [2, 2]]), "collinear"),
        (lambda: ComPolygonTask([[0, 0], [1, 0]]), "k >= 3"),
        (lambda: ComPolygonTask([[0, 0], [1, 0], [0, 1]], margin=-1), "margin"),
        (lambda: ManipulabilityTask("panda_hand", rows="all"), "rows"),
        (lambda: JointLimitTask(power=2), "odd integer"),
    ],
)
def test_bad_task_arguments_say_what_is_valid(make, match) -> None:
    with pytest.raises(KinoptError, match=match):
        make()


@pytest.mark.parametrize(
    "task, match",
    [
        (FrameTask("hand", np.eye(4)), "frames: panda_link0, panda_link1"),
        (FrameTask("panda_link0", np.eye(4)), "no joint moves frame 'panda_link0'"),
        (FrameTask("panda_hand", np.eye(4), relative_to="panda_hand"), "another frame"),
        (PostureTask(joints=["elbow"]), "joints: panda_joint1"),
        (PostureTask(weight=-1.0), "> 0"),
        (PostureTask(reference=[0.0] * 3), r"shape \(8,\)"),
        (JointLimitTask(joints=[]), "at least one"),
        (ManipulabilityTask("panda_link3"), "needs at least 6"),
        (ManipulabilityTask("panda_rightfinger"), "mimic"),
        (ManipulabilityTask("panda_hand", base="panda_rightfinger"), "not on the path"),
    ],
)
def test_tasks_are_checked_against_the_robot(task, match, panda_robot) -> None:
    with pytest.raises(KinoptError, match=match):
        TaskStack(panda_robot, [[task]])


def test_stack_shape_and_names_are_checked(panda_robot) -> None:
    t = FrameTask("panda_hand", pose([0.3, 0, 0.5]))
    with pytest.raises(KinoptError, match="list of levels"):
        TaskStack(panda_robot, "hand")
    with pytest.raises(KinoptError, match="non-empty"):
        TaskStack(panda_robot, [[t], []])
    with pytest.raises(KinoptError, match="not a kinopt task"):
        TaskStack(panda_robot, [[t, 3]])
    with pytest.raises(KinoptError, match="unique"):
        TaskStack(panda_robot, [[t], [FrameTask("panda_hand", np.eye(4))]])
    stack = TaskStack(panda_robot, [[t]])
    with pytest.raises(KinoptError, match="tasks: pose:panda_hand"):
        stack.set_target("hand", np.eye(4))
    with pytest.raises(KinoptError, match="has no target"):
        TaskStack(panda_robot, [[RegularizationTask()]]).set_target("regularization", 1.0)
