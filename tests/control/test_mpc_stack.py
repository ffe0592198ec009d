"""The whole-robot MPC (kinopt.control.mpc_stack): a G1 humanoid's hands following targets with its
feet held, on a floating base."""

from __future__ import annotations

import numpy as np
import pytest
from robots import ROBOTS_DIR

import kinopt
from kinopt.control.mpc_stack import StackMPC
from kinopt.pose import so3_exp, so3_right_jacobian
from kinopt.tasks import ComPolygonTask, FrameTask, PostureTask, support_polygon

G1 = "g1_description/urdf/g1_29dof_rev_1_0.urdf"
FEET = ("left_ankle_roll_link", "right_ankle_roll_link")
HANDS = ("left_rubber_hand", "right_rubber_hand")
SOLE = np.array([[x, y, 0.0] for x in (-0.1, 0.1) for y in (-0.05, 0.05)])


@pytest.fixture(scope="module")
def g1() -> tuple[kinopt.Robot, np.ndarray]:
    robot = kinopt.Robot.from_urdf(ROBOTS_DIR / G1, floating_base=True)
    q = robot.neutral()
    q[2] = 0.79
    return robot, q


def stack(robot: kinopt.Robot, q: np.ndarray) -> list:
    poly = support_polygon(robot, q, {f: SOLE for f in FEET})
    return [
        [FrameTask(f, robot.frame_pose(q, f)) for f in FEET] + [ComPolygonTask(poly)],
        [FrameTask(h, robot.frame_pose(q, h), name=f"hand{i}") for i, h in enumerate(HANDS)],
        [PostureTask(q)],
    ]


def test_so3_exp_and_right_jacobian_match_their_definitions() -> None:
    rng = np.random.default_rng(0)
    for w in [rng.normal(size=3) for _ in range(5)] + [np.array([1e-7, 0.0, 2e-7])]:
        rot, jr = np.empty((3, 3)), np.empty((3, 3))
        so3_exp(w, rot)
        theta = np.linalg.norm(w)
        k = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])
        expected = np.eye(3) + np.sinc(theta / np.pi) * k
        expected += (0.5 if theta < 1e-6 else (1 - np.cos(theta)) / theta**2) * k @ k
        np.testing.assert_allclose(rot, expected, atol=1e-12)
        so3_right_jacobian(w, jr)
        eps = 1e-6
        for c in range(3):  # exp(w + eps e_c) = exp(w) exp(eps [J_r e_c]x) to first order
            d = np.zeros(3)
            d[c] = eps
            plus, minus = np.empty((3, 3)), np.empty((3, 3))
            so3_exp(w + d, plus)
            so3_exp(w - d, minus)
            skew = rot.T @ (plus - minus) / (2 * eps)
            np.testing.assert_allclose([skew[2, 1], skew[0, 2], skew[1, 0]], jr[:, c], atol=1e-7)


def test_mpc_of_a_robot_is_a_stack_mpc_and_its_callback_matches_finite_differences(g1) -> None:
    robot, q = g1
    mpc = kinopt.StackMPC(robot, tasks=stack(robot, q), horizon=2, time_budget=None)
    assert isinstance(mpc, StackMPC)
    assert mpc._me == 12 and mpc._mc == 4  # two soles' 6-D poses; the polygon's 4 edges
    rng = np.random.default_rng(1)
    moved = robot.integrate(q, 0.05 * rng.normal(size=robot.nv))
    q0, v0 = mpc._state((moved, 0.1 * rng.normal(size=robot.nv)))
    goal = robot.frame_pose(q, HANDS[0])
    goal[:3, 3] += 0.05
    data = mpc._data(q0, v0, mpc._targets({"hand0": goal}))
    x = np.tile(q0, 2) + 0.05 * rng.normal(size=2 * robot.nv)  # w != 0: the right Jacobian
    m, nv = mpc.rows, x.shape[0]
    g, h, c, jac = np.empty(nv), np.empty((nv, nv)), np.empty(m), np.empty((m, nv))
    mpc._evaluate(x, np.zeros(m), data, 1, g, h, c, jac)
    eps = 1e-6
    for j in rng.choice(nv, 25, replace=False):
        step = np.zeros(nv)
        step[j] = eps
        gp, cp, jp, hp = np.empty(nv), np.empty(m), np.empty((m, nv)), np.empty((nv, nv))
        fp = mpc._evaluate(x + step, np.zeros(m), data, 0, gp, hp, cp, jp)
        cm = np.empty(m)
        fm = mpc._evaluate(x - step, np.zeros(m), data, 0, gp, hp, cm, jp)
        assert abs((fp - fm) / (2 * eps) - g[j]) <= 1e-5 * (1 + abs(g[j]))
        np.testing.assert_allclose((cp - cm) / (2 * eps), jac[:, j], atol=1e-5)


def test_reanchoring_keeps_the_planned_configurations(g1) -> None:
    robot, q = g1
    mpc = kinopt.StackMPC(robot, tasks=stack(robot, q), horizon=3, time_budget=None)
    rng = np.random.default_rng(2)
    x0, _ = mpc._state(q)
    plan = np.tile(x0, 3) + 0.1 * rng.normal(size=3 * robot.nv)
    before = mpc._configurations(plan.reshape(3, -1))
    mpc._plan = plan
    turned = robot.integrate(q, np.r_[0, 0, 0, 0.3, -0.2, 0.4, np.zeros(robot.nv - 6)])
    mpc._state(turned)  # the new anchor: the plan re-expressed relative to it
    after = mpc._configurations(mpc._plan.reshape(3, -1))
    for a, b in zip(before, after, strict=True):
        np.testing.assert_allclose(a[:3], b[:3], atol=1e-12)
        assert min(np.abs(a[3:7] - b[3:7]).max(), np.abs(a[3:7] + b[3:7]).max()) < 1e-12
        np.testing.assert_allclose(a[7:], b[7:], atol=1e-12)


def test_hands_follow_their_targets_with_the_feet_held(g1) -> None:
    robot, q = g1
    mpc = kinopt.StackMPC(robot, tasks=stack(robot, q), time_budget=None)
    left = kinopt.scripted_target("circle", robot.frame_pose(q, HANDS[0]), radius=0.1, speed=0.2)
    right = kinopt.scripted_target("figure8", robot.frame_pose(q, HANDS[1]), radius=0.1,
                                   speed=0.2)  # fmt: skip
    rec = kinopt.simulate(mpc, q, lambda t: {"hand0": left(t), "hand1": right(t)}, 150)
    s = rec.summary(settle=0.3)
    assert s["safe_stops"] == 0 and s["limit_violations"] == 0
    assert s["hard_error"] <= 1e-6  # the soles where they were, the CoM over its polygon
    assert s["rms_position"] <= 1e-3 and s["rms_rotation"] <= 1e-3
    feet = [robot.frame_pose(q, f) for f in FEET]
    for f, pose in zip(FEET, feet, strict=True):
        np.testing.assert_allclose(robot.frame_pose(rec.q[-1], f), pose, atol=1e-6)
    # the hands moved 10 cm: the base and the legs took part (a whole-body motion)
    assert np.linalg.norm(rec.q[-1][:3] - q[:3]) > 1e-4
    # the commands integrate to the plan's first stage: q_{k+1} = q_k (+) v dt
    cmd = mpc.step((rec.q[-1], rec.v[-1]), {"hand0": left(1.5)})
    np.testing.assert_allclose(mpc.integrate(rec.q[-1], cmd.velocity), cmd.plan[1], atol=1e-12)


def test_the_safe_stop_keeps_the_soles_where_they_are(g1) -> None:
    robot, q = g1
    mpc = kinopt.StackMPC(robot, tasks=stack(robot, q))
    x0, _ = mpc._state(q)
    _, jac = mpc.stack.evaluate(q)
    je = jac[mpc._eq_rows]  # (the base's columns: body = world at the identity orientation)
    rng = np.random.default_rng(3)
    null = np.linalg.svd(je)[2][mpc._me :].T  # a moving state that keeps the soles
    v0 = null @ rng.normal(size=null.shape[1])
    v0 *= 1.0 / np.abs(v0).max()
    plain = v0 - np.clip(v0, -0.2, 0.2)  # each coordinate decelerated by a dt = 0.2
    assert np.abs(je @ plain).max() > 1e-3  # would slide the soles
    v = mpc.safe_stop(x0, v0)
    assert np.abs(je @ v).max() < 1e-10
    lo, hi = mpc._command_box(x0, v0)
    assert (v >= lo - 1e-12).all() and (v <= hi + 1e-12).all()
    assert np.linalg.norm(v) < np.linalg.norm(v0)


def test_bad_input_gets_clear_errors(g1) -> None:
    robot, q = g1
    tasks = stack(robot, q)
    with pytest.raises(kinopt.KinoptError, match="hard_levels"):
        kinopt.StackMPC(robot, tasks=tasks, hard_levels=3)
    with pytest.raises(kinopt.KinoptError, match="priority_ratio"):
        kinopt.StackMPC(robot, tasks=tasks, priority_ratio=2.0)
    with pytest.raises(kinopt.KinoptError, match="tasks"):
        kinopt.StackMPC(robot, tasks=[])
    mpc = kinopt.StackMPC(robot, tasks=tasks)
    with pytest.raises(kinopt.KinoptError, match="no task named"):
        mpc.step(q, {"elbow": np.eye(4)})
    with pytest.raises(kinopt.KinoptError, match="dict"):
        mpc.step(q, np.eye(4))
    with pytest.raises(kinopt.KinoptError, match="scene"):
        mpc.step(q, None, kinopt.Scene())
    with pytest.raises(kinopt.KinoptError, match="state q"):
        mpc.step(q[:-1])
    with pytest.raises(kinopt.KinoptError, match="state v"):
        mpc.step((q, np.zeros(3)))
    with pytest.raises(kinopt.KinoptError, match="4x4"):
        mpc.step(q, {"hand0": np.full((4, 4), np.nan)})
    with pytest.raises(kinopt.KinoptError, match="joint limits"):
        bad = q.copy()
        bad[7] = robot.upper[7] + 1.0
        mpc.step(bad)
