"""Robot (kinopt.models.robot): whole URDF trees against Pinocchio, finite differences, errors."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
import yourdfpy
from conftest import central_difference
from robots import ROBOTS_DIR, urdf_path

from kinopt import KinoptError, SerialChain
from kinopt.models.robot import Robot

# (URDF, floating base): two humanoids on a free-flyer, a mobile manipulator, an arm with a
# mimic joint (Panda's second finger follows the first).
ROBOTS = {
    "talos": ("talos_data/robots/talos_reduced.urdf", True),
    "g1": ("g1_description/urdf/g1_29dof_rev_1_0.urdf", True),
    "tiago": ("tiago_description/robots/tiago.urdf", False),
    "panda": ("panda_description/urdf/panda.urdf", False),
}


def _random_q(robot: Robot, rng: np.random.Generator) -> np.ndarray:
    lo = np.where(np.isfinite(robot.lower), robot.lower, -np.pi)
    hi = np.where(np.isfinite(robot.upper), robot.upper, np.pi)
    q = rng.uniform(lo, hi)
    if robot.floating_base:
        q[:3] = rng.normal(size=3)
        quat = rng.normal(size=4)
        q[3:7] = quat / np.linalg.norm(quat)
    return q


def _pinocchio_q(model, robot: Robot, q: np.ndarray, mimics: dict, free: bool) -> np.ndarray:
    """Pinocchio's configuration for ours (mimic joints set from the joints they follow)."""
    qp = pin.neutral(model)
    if free:
        qp[:7] = q[:7] if robot.floating_base else [0, 0, 0, 0, 0, 0, 1]
    offset = 7 if robot.floating_base else 0
    for jid in range(1, model.njoints):
        name = model.names[jid]
        if name == "root_joint":
            continue
        if name in mimics:
            leader, mult, off = mimics[name]
            val = mult * q[offset + robot.joint_names.index(leader)] + off
        else:
            val = q[offset + robot.joint_names.index(name)]
        j = model.joints[jid]
        if j.nq == 2:  # Pinocchio's continuous joints: (cos, sin)
            qp[j.idx_q], qp[j.idx_q + 1] = np.cos(val), np.sin(val)
        else:
            qp[j.idx_q] = val
    return qp


def _our_columns(model, robot: Robot, jac: np.ndarray, mimics: dict) -> np.ndarray:
    """Pinocchio's Jacobian columns in our tangent order (mimic columns added to leaders;
    a free-flyer's six columns kept only if our robot has a floating base)."""
    out = np.zeros((jac.shape[0], robot.nv))
    base = 6 if robot.floating_base else 0
    if robot.floating_base:
        out[:, :6] = jac[:, :6]
    for jid in range(1, model.njoints):
        name = model.names[jid]
        if name == "root_joint":
            continue
        col = jac[:, model.joints[jid].idx_v]
        if name in mimics:
            leader, mult, _ = mimics[name]
            out[:, base + robot.joint_names.index(leader)] += mult * col
        else:
            out[:, base + robot.joint_names.index(name)] += col
    return out


@pytest.mark.parametrize("name", sorted(ROBOTS))
def test_frames_jacobians_and_com_match_pinocchio(name: str, rng) -> None:
    rel, floating = ROBOTS[name]
    path = str(ROBOTS_DIR / rel)
    robot = Robot.from_urdf(path, floating_base=floating)
    urdf = yourdfpy.URDF.load(path, load_meshes=False, build_scene_graph=False)
    mimics = {
        j.name: (j.mimic.joint, j.mimic.multiplier or 1.0, j.mimic.offset or 0.0)
        for j in urdf.robot.joints
        if j.mimic is not None
    }
    model = (
        pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer())
        if floating
        else (pin.buildModelFromUrdf(path))
    )
    data = model.createData()
    # Pinocchio leaves out of its centre of mass the bodies fixed to the world; on a
    # free-flyer with the base at the identity every body counts, as in kinopt.
    free = pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer())
    free_data = free.createData()
    for _ in range(3):
        q = _random_q(robot, rng)
        qp = _pinocchio_q(model, robot, q, mimics, floating)
        pin.forwardKinematics(model, data, qp)
        pin.updateFramePlacements(model, data)
        pin.computeJointJacobians(model, data, qp)
        poses = robot.frame_poses(q)
        for i, frame in enumerate(robot.frame_names):
            fid = model.getFrameId(frame)
            np.testing.assert_allclose(poses[i][:3, :3], data.oMf[fid].rotation, atol=1e-10)
            np.testing.assert_allclose(poses[i][:3, 3], data.oMf[fid].translation, atol=1e-10)
            want = pin.getFrameJacobian(model, data, fid, pin.LOCAL_WORLD_ALIGNED)
            np.testing.assert_allclose(
                robot.frame_jacobian(q, frame),
                _our_columns(model, robot, want, mimics),
                atol=1e-10,
            )
        qf = _pinocchio_q(free, robot, q, mimics, True)
        np.testing.assert_allclose(robot.com(q), pin.centerOfMass(free, free_data, qf), atol=1e-10)
        jc = pin.jacobianCenterOfMass(free, free_data, qf)
        want_c = _our_columns(free, robot, jc, mimics)
        np.testing.assert_allclose(robot.com_jacobian(q), want_c, atol=1e-10)
    assert robot.mass == pytest.approx(pin.computeTotalMass(free))


def test_jacobians_match_finite_differences_in_the_tangent_space(rng) -> None:
    robot = Robot.from_urdf(ROBOTS_DIR / ROBOTS["talos"][0], floating_base=True)
    q = _random_q(robot, rng)
    frame = "gripper_left_base_link"
    jac = robot.frame_jacobian(q, frame)
    pos = central_difference(
        lambda dv: robot.frame_pose(robot.integrate(q, dv), frame)[:3, 3], np.zeros(robot.nv)
    )
    np.testing.assert_allclose(jac[:3], pos, atol=1e-6)
    r0 = robot.frame_pose(q, frame)[:3, :3]

    def rotation_vector(dv: np.ndarray) -> np.ndarray:
        from scipy.spatial.transform import Rotation

        r = robot.frame_pose(robot.integrate(q, dv), frame)[:3, :3]
        return Rotation.from_matrix(r @ r0.T).as_rotvec()

    np.testing.assert_allclose(jac[3:], central_difference(rotation_vector, np.zeros(robot.nv)),
                               atol=1e-6)  # fmt: skip
    com = central_difference(lambda dv: robot.com(robot.integrate(q, dv)), np.zeros(robot.nv))
    np.testing.assert_allclose(robot.com_jacobian(q), com, atol=1e-6)


def test_a_serial_chain_is_a_path_of_the_robot(rng) -> None:
    robot = Robot.from_urdf(urdf_path("panda"))
    chain = SerialChain.from_urdf(urdf_path("panda"), base_link="panda_link0",
                                  tip_link="panda_hand_tcp")  # fmt: skip
    qc = chain.random_configuration(rng)
    q = robot.neutral()
    for name, value in zip(chain.joint_names, qc, strict=True):
        q[robot.joint_names.index(name)] = value
    np.testing.assert_allclose(robot.frame_pose(q, "panda_hand_tcp"), chain.fk(qc), atol=1e-12)


def test_the_robots_chain_is_the_fast_path_for_one_chain(rng) -> None:
    robot = Robot.from_urdf(ROBOTS_DIR / ROBOTS["talos"][0], floating_base=True)
    arm = robot.chain("torso_2_link", "gripper_left_base_link")
    assert arm.n == 7 and arm.joint_names[0] == "arm_left_1_joint"
    q = _random_q(robot, rng)
    qc = np.array([q[7 + robot.joint_names.index(n)] for n in arm.joint_names])
    base = robot.frame_pose(q, "torso_2_link")
    np.testing.assert_allclose(
        base @ arm.fk(qc), robot.frame_pose(q, "gripper_left_base_link"), atol=1e-12
    )
    with pytest.raises(KinoptError, match="is not an ancestor"):
        robot.chain("arm_left_7_link", "arm_right_7_link")
    panda = Robot.from_urdf(urdf_path("panda"))
    with pytest.raises(KinoptError, match="mimic joint"):
        panda.chain("panda_link0", "panda_rightfinger")
    assert panda.chain("panda_link0", "panda_leftfinger").n == 8


def test_robot_bad_input() -> None:
    robot = Robot.from_urdf(ROBOTS_DIR / ROBOTS["g1"][0], floating_base=True)
    assert robot.nq == robot.nv + 1 == 7 + 29
    with pytest.raises(KinoptError, match=r"frame 'hand' is not a link .*pelvis"):
        robot.frame_pose(robot.neutral(), "hand")
    bad = robot.neutral()
    bad[3:7] = 0.0
    with pytest.raises(KinoptError, match="non-zero quaternion"):
        robot.com(bad)
    with pytest.raises(KinoptError, match=r"q must have shape \(36,\)"):
        robot.com(np.zeros(3))
    with pytest.raises(KinoptError, match="could not parse the URDF text as URDF"):
        Robot.from_urdf("<robot><link name='a'></robot>")
