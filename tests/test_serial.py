"""SerialChain: FK and Jacobian against Pinocchio on real robots, finite differences, DH, URDF."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from conftest import central_difference
from robots import CHAINS, urdf_path

from kinopt import KinoptError, PlanarArm, SerialChain


def _pinocchio(name: str):
    model = pin.buildModelFromUrdf(str(urdf_path(name)))
    return model, model.createData()


def _chain(name: str) -> SerialChain:
    _, base, tip = CHAINS[name]
    return SerialChain.from_urdf(urdf_path(name), base_link=base, tip_link=tip)


@pytest.mark.parametrize("name", sorted(CHAINS))
def test_fk_and_jacobian_match_pinocchio(name: str, rng) -> None:
    chain = _chain(name)
    model, data = _pinocchio(name)
    _, base, tip = CHAINS[name]
    base_id, tip_id = model.getFrameId(base), model.getFrameId(tip)
    idx = [model.joints[model.getJointId(j)].idx_q for j in chain.joint_names]
    vidx = [model.joints[model.getJointId(j)].idx_v for j in chain.joint_names]
    for _ in range(20):
        q = chain.random_configuration(rng)
        qp = pin.neutral(model)
        for k, i in enumerate(idx):
            if model.joints[model.getJointId(chain.joint_names[k])].nq == 2:  # continuous
                qp[i], qp[i + 1] = np.cos(q[k]), np.sin(q[k])
            else:
                qp[i] = q[k]
        pin.forwardKinematics(model, data, qp)
        pin.updateFramePlacements(model, data)
        t_base = data.oMf[base_id].homogeneous
        t_tip = data.oMf[tip_id].homogeneous
        expected = np.linalg.inv(t_base) @ t_tip
        np.testing.assert_allclose(chain.fk(q), expected, rtol=0, atol=1e-12)
        jac_world = pin.computeFrameJacobian(model, data, qp, tip_id, pin.LOCAL_WORLD_ALIGNED)
        rot = t_base[:3, :3].T  # express in the chain's base frame
        j_base = np.vstack([rot @ jac_world[:3], rot @ jac_world[3:]])[:, vidx]
        np.testing.assert_allclose(chain.jacobian(q), j_base, rtol=0, atol=1e-12)


def _fk_vector(chain: SerialChain):
    def position(q):
        return chain.fk(q)[:3, 3]

    return position


@pytest.mark.parametrize("name", ["panda", "tiago_torso_arm", "kinova"])
def test_jacobian_matches_finite_differences(name: str, rng) -> None:
    chain = _chain(name)
    for _ in range(5):
        q = chain.random_configuration(rng)
        jac = chain.jacobian(q)
        np.testing.assert_allclose(jac[:3], central_difference(_fk_vector(chain), q), atol=1e-8)
        # Angular rows: d/dt R = [w]x R  =>  w_k from the finite-difference of R along q_k.
        r0 = chain.fk(q)[:3, :3]
        for k in range(chain.n):
            e = np.zeros(chain.n)
            e[k] = 1e-6
            dr = (chain.fk(q + e)[:3, :3] - chain.fk(q - e)[:3, :3]) / 2e-6
            w = dr @ r0.T
            np.testing.assert_allclose([w[2, 1], w[0, 2], w[1, 0]], jac[3:, k], atol=1e-8)


def test_standard_dh_reproduces_a_planar_arm(rng) -> None:
    lengths = [3.0, 2.0, 1.0, 1.0]
    chain = SerialChain.from_dh([[a, 0.0, 0.0, 0.0] for a in lengths])
    arm = PlanarArm(lengths)
    for _ in range(5):
        q = rng.uniform(-np.pi, np.pi, 4)
        np.testing.assert_allclose(chain.fk(q)[:2, 3], arm.fk(q), atol=1e-14)
        np.testing.assert_allclose(chain.jacobian(q)[:2], arm.jacobian(q), atol=1e-14)


def test_modified_dh_of_panda_matches_its_urdf(rng) -> None:
    """Franka's published (Craig) DH table gives the URDF's panda_link7 frame."""
    a = [0.0, 0.0, 0.0, 0.0825, -0.0825, 0.0, 0.088]
    d = [0.333, 0.0, 0.316, 0.0, 0.384, 0.0, 0.0]
    alpha = [0.0, -np.pi / 2, np.pi / 2, np.pi / 2, -np.pi / 2, np.pi / 2, np.pi / 2]
    dh = SerialChain.from_dh(np.column_stack([a, alpha, d, np.zeros(7)]), convention="modified")
    urdf = SerialChain.from_urdf(
        urdf_path("panda"), base_link="panda_link0", tip_link="panda_link7"
    )
    for _ in range(10):
        q = urdf.random_configuration(rng)
        np.testing.assert_allclose(dh.fk(q), urdf.fk(q), atol=1e-12)


def test_prismatic_dh_joint() -> None:
    chain = SerialChain.from_dh([[0.0, 0.0, 0.5, 0.0]], joint_types="P")
    np.testing.assert_allclose(chain.fk([0.25])[:3, 3], [0, 0, 0.75])
    np.testing.assert_allclose(chain.jacobian([0.0])[:, 0], [0, 0, 1, 0, 0, 0])


def test_bad_chain_input() -> None:
    with pytest.raises(KinoptError, match="DH table"):
        SerialChain.from_dh([[0.0, 1.0, 0.0]])
    with pytest.raises(KinoptError, match="joint_types"):
        SerialChain.from_dh([[0.0, 0.0, 0.0, 0.0]], joint_types="X")
    with pytest.raises(KinoptError, match="lower must be <= upper"):
        SerialChain.from_dh([[1.0, 0.0, 0.0, 0.0]], lower=[1.0], upper=[0.0])
    with pytest.raises(KinoptError, match="axes must be non-zero"):
        SerialChain(np.eye(4)[None], [[0.0, 0.0, 0.0]], ["revolute"])
    chain = SerialChain.from_dh([[1.0, 0.0, 0.0, 0.0]])
    with pytest.raises(KinoptError, match="q must be finite"):
        chain.fk([np.nan])


def test_sincos_is_numpys(rng) -> None:
    """The call-free sine and cosine of the planner's batched FK agree with NumPy's to
    about one ulp, at quarter turns, across the reduced range and beyond it."""
    from kinopt.models.serial import sincos

    quarter = np.pi / 2 * np.arange(-8, 9)
    xs = np.concatenate([quarter, np.nextafter(quarter, np.inf), np.nextafter(quarter, -np.inf),
                         quarter + np.pi / 4, rng.uniform(-7.0, 7.0, 2000),
                         rng.uniform(-1e5, 1e5, 2000)])  # fmt: skip
    far = rng.uniform(-6e6, 6e6, 2000)  # (whole turns taken off first)
    for x, tol in ((xs, 2.3e-16), (far, 1e-14)):
        got = np.array([sincos(v) for v in x])
        np.testing.assert_allclose(got[:, 0], np.sin(x), rtol=0, atol=tol)
        np.testing.assert_allclose(got[:, 1], np.cos(x), rtol=0, atol=tol)


@pytest.mark.parametrize("name", ["panda", "tiago_torso_arm"])
def test_lane_frames_are_serial_frames(name: str, rng) -> None:
    """The planner's batched FK (every configuration of a batch in one lane) gives each
    lane the frames of the one-configuration FK: revolute and prismatic joints."""
    from kinopt.models.serial import LANES, lane_point, serial_frames, serial_frames_lanes

    chain = _chain(name)
    fk, types = chain.fk_data
    n = chain.n
    qs = np.array([chain.random_configuration(rng) for _ in range(11)])
    qs[-1] += 2e5  # (beyond the reduced range of sincos)
    flat = np.full(n * 12 * LANES, np.nan)
    serial_frames_lanes(fk, types, qs, flat)
    lanes = flat.reshape(n, 12, LANES)  # (the layout: (12 k + e) LANES + j)
    one = np.empty((n, 12))
    point = np.array([0.03, -0.2, 0.1])
    for j, q in enumerate(qs):
        serial_frames(fk, types, q, one)
        np.testing.assert_allclose(lanes[:, :, j], one, rtol=0, atol=1e-14)
        for k in (-1, 0, n - 1):  # (a point fixed to the base, to joint 0, to the last)
            want = point if k < 0 else one[k, 9:] + one[k, :9].reshape(3, 3) @ point
            np.testing.assert_allclose(lane_point(flat, k, j, *point), want, rtol=0, atol=1e-14)
    assert np.isnan(lanes[:, :, len(qs):]).all()  # (the lanes beyond the batch untouched)
