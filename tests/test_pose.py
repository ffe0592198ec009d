"""Poses and rotations (kinopt.pose): builders, quaternions, the SO(3) log, the pose residual."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import central_difference

from kinopt import KinoptError, pose, quaternion_wxyz, rotation_angle
from kinopt.pose import pose_error_rows, so3_log


def test_rotation_angle_is_geodesic() -> None:
    from scipy.spatial.transform import Rotation

    r = Rotation.from_rotvec([0.3, -0.2, 0.9]).as_matrix()
    assert rotation_angle(r, np.eye(3)) == pytest.approx(np.linalg.norm([0.3, -0.2, 0.9]))


def test_pose_helpers_round_trip(rng) -> None:
    from scipy.spatial.transform import Rotation

    for _ in range(10):
        r = Rotation.random(random_state=int(rng.integers(1 << 31)))
        xyzw = r.as_quat()
        t = pose([0.1, 0.2, 0.3], wxyz=[xyzw[3], *xyzw[:3]])
        np.testing.assert_allclose(t[:3, :3], r.as_matrix(), atol=1e-12)
        np.testing.assert_allclose(
            pose([0, 0, 0], wxyz=quaternion_wxyz(t))[:3, :3], t[:3, :3], atol=1e-12
        )


def test_bad_pose_arguments() -> None:
    with pytest.raises(KinoptError, match="non-zero quaternion"):
        pose([0, 0, 0], wxyz=[0, 0, 0, 0])
    with pytest.raises(KinoptError, match="not both"):
        pose([0, 0, 0], wxyz=[1, 0, 0, 0], rotation=np.eye(3))
    with pytest.raises(KinoptError, match="position must be finite"):
        pose([0, np.inf, 0])


@pytest.mark.parametrize("angle", [0.0, 1e-7, 1e-3, 0.5, 2.0, np.pi - 0.05, np.pi - 1e-9, np.pi])
def test_so3_log_recovers_the_rotation_vector(angle: float, rng) -> None:
    from scipy.spatial.transform import Rotation

    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    r = Rotation.from_rotvec(angle * axis).as_matrix()
    out = np.empty(3)
    theta = so3_log(np.ascontiguousarray(r), out)
    assert theta == pytest.approx(angle, abs=1e-12)
    back = Rotation.from_rotvec(out).as_matrix()
    np.testing.assert_allclose(back, r, atol=1e-12)


def _rows(q: np.ndarray, target: np.ndarray, weight: float, m: int) -> tuple:
    """Pose residual of a frame moved by the body twist q (rotation vector q[3:], shift q[:3])."""
    from scipy.spatial.transform import Rotation

    frame = np.eye(4)
    frame[:3, :3] = Rotation.from_rotvec(q[3:]).as_matrix()
    frame[:3, 3] = q[:3]
    # Geometric Jacobian of (p, R) w.r.t. q at q: linear rows d p / d q, angular rows the
    # world angular velocity per unit dq, i.e. the left Jacobian of SO(3) at q[3:].
    jw = central_difference(
        lambda x: Rotation.from_matrix(
            Rotation.from_rotvec(x).as_matrix() @ frame[:3, :3].T
        ).as_rotvec(),
        q[3:],
        h=1e-7,
    )
    geo = np.zeros((6, 6))
    geo[:3, :3] = np.eye(3)
    geo[3:, 3:] = jw
    r = np.empty(m)
    jac = np.empty((m, 6))
    pose_error_rows(frame, target, weight, geo, r, jac)
    return r, jac


@pytest.mark.parametrize("m", [6, 3])
def test_pose_residual_rotation_rows_match_finite_differences(m: int, rng) -> None:
    """The rotation rows w J_l^{-1}(rho) J_w are the exact derivative of w log(R R_t')."""
    target = pose(rng.normal(size=3), wxyz=rng.normal(size=4))
    for _ in range(5):
        q = np.concatenate([rng.normal(size=3), rng.normal(size=3) * 0.8])
        r, jac = _rows(q, target, 0.7, m)
        numeric = central_difference(lambda x: _rows(x, target, 0.7, m)[0], q, h=1e-6)
        np.testing.assert_allclose(jac, numeric, atol=1e-6)
        assert np.linalg.norm(r[:3]) == pytest.approx(np.linalg.norm(q[:3] - target[:3, 3]))
        if m == 6:
            angle = rotation_angle(_frame(q), target)
            assert np.linalg.norm(r[3:]) / 0.7 == pytest.approx(angle, abs=1e-12)


def _frame(q: np.ndarray) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    return np.vstack(
        [np.column_stack([Rotation.from_rotvec(q[3:]).as_matrix(), q[:3]]), [0, 0, 0, 1]]
    )
