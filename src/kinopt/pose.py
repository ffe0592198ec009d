r"""Rigid poses and rotations: building targets, and the SO(3) log map for orientation errors.

The orientation error of a pose R against a target R_t is the rotation vector

.. math:: \rho = \log(R R_t^T)^\vee, \qquad \|\rho\| = \text{geodesic angle [rad]},

and its derivative with respect to a base-frame angular velocity is the inverse left Jacobian
of SO(3), :math:`\dot\rho = J_l^{-1}(\rho)\,\omega` with

.. math:: J_l^{-1}(\rho) = I - \tfrac12 [\rho]_\times
    + \Big(\frac{1}{\theta^2} - \frac{1 + \cos\theta}{2\theta\sin\theta}\Big) [\rho]_\times^2,
    \quad \theta = \|\rho\| .
"""

from __future__ import annotations

from typing import Any

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray, as_vector
from kinopt.errors import KinoptError

__all__ = ["pose", "quaternion_wxyz", "rodrigues", "rodrigues_cs", "rotation_angle", "so3_log"]


@kernel
def rodrigues_cs(
    x: float, y: float, z: float, c: float, s: float
) -> tuple[float, float, float, float, float, float, float, float, float]:
    """Entries (row-major) of the rotation about the unit axis (x, y, z) by the angle whose
    cosine and sine are c and s: :math:`c I + s [k]_\\times + (1 - c) k k^T`."""
    v = 1.0 - c
    return (
        c + x * x * v,
        x * y * v - z * s,
        x * z * v + y * s,
        y * x * v + z * s,
        c + y * y * v,
        y * z * v - x * s,
        z * x * v - y * s,
        z * y * v + x * s,
        c + z * z * v,
    )


@kernel
def rodrigues(
    x: float, y: float, z: float, angle: float
) -> tuple[float, float, float, float, float, float, float, float, float]:
    """Entries (row-major) of the rotation by ``angle`` about the unit axis (x, y, z)."""
    return rodrigues_cs(x, y, z, np.cos(angle), np.sin(angle))


@kernel
def so3_log(e: FloatArray, out: FloatArray) -> float:
    """Rotation vector of the 3x3 rotation e into ``out`` (3,); returns its angle in [0, pi]."""
    theta, x, y, z, _s, _c = so3_log_sin_cos(
        e[0, 0], e[0, 1], e[0, 2], e[1, 0], e[1, 1], e[1, 2], e[2, 0], e[2, 1], e[2, 2]
    )
    out[0] = x
    out[1] = y
    out[2] = z
    return theta


@kernel
def so3_log_sin_cos(
    e00: float,
    e01: float,
    e02: float,
    e10: float,
    e11: float,
    e12: float,
    e20: float,
    e21: float,
    e22: float,
) -> tuple[float, float, float, float, float, float]:
    """(theta, rho_x, rho_y, rho_z, sin theta, cos theta) of a rotation's 9 entries.

    sin and cos come from the matrix itself (|skew part| / 2 and (trace - 1) / 2), so the
    callers need no further trigonometric call.
    """
    c = min(1.0, max(-1.0, 0.5 * (e00 + e11 + e22 - 1.0)))
    vx = e21 - e12
    vy = e02 - e20
    vz = e10 - e01
    s = 0.5 * np.sqrt(vx * vx + vy * vy + vz * vz)
    theta = np.arctan2(s, c)
    if theta < 1e-5:
        k = 0.5 * (1.0 + theta * theta / 6.0)
        return theta, k * vx, k * vy, k * vz, s, c
    if theta < np.pi - 0.1:
        k = theta / (2.0 * s)
        return theta, k * vx, k * vy, k * vz, s, c
    # Near pi: the largest column of sym(e) - cos(theta) I is parallel to the axis.
    if e00 >= e11 and e00 >= e22:
        ux, uy, uz = e00 - c, 0.5 * (e01 + e10), 0.5 * (e02 + e20)
    elif e11 >= e22:
        ux, uy, uz = 0.5 * (e01 + e10), e11 - c, 0.5 * (e12 + e21)
    else:
        ux, uy, uz = 0.5 * (e02 + e20), 0.5 * (e12 + e21), e22 - c
    norm = np.sqrt(ux * ux + uy * uy + uz * uz)
    k = theta / norm if (ux * vx + uy * vy + uz * vz) >= 0.0 else -theta / norm
    return theta, k * ux, k * uy, k * uz, s, c


@kernel
def so3_exp(w: FloatArray, out: FloatArray) -> None:
    r"""The rotation exp([w]x) of the rotation vector w (3,) into ``out`` (3, 3) (Rodrigues:
    :math:`I + \frac{\sin\theta}{\theta}[w]_\times + \frac{1 - \cos\theta}{\theta^2}
    [w]_\times^2`, series below 1e-5 rad)."""
    theta = np.sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2])
    if theta < 1e-5:
        a, b = 1.0 - theta * theta / 6.0, 0.5 - theta * theta / 24.0
    else:
        a, b = np.sin(theta) / theta, (1.0 - np.cos(theta)) / (theta * theta)
    _skew_series(w, 1.0, -a, b, out)


@kernel
def so3_right_jacobian(w: FloatArray, out: FloatArray) -> None:
    r"""The right Jacobian of SO(3) at w into ``out`` (3, 3): exp([w + d]x) = exp([w]x)
    exp([J_r d]x) to first order, :math:`J_r = I - \frac{1 - \cos\theta}{\theta^2}
    [w]_\times + \frac{\theta - \sin\theta}{\theta^3} [w]_\times^2` (series below 1e-5
    rad)."""
    theta = np.sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2])
    if theta < 1e-5:
        a, b = 0.5 - theta * theta / 24.0, 1.0 / 6.0 - theta * theta / 120.0
    else:
        a = (1.0 - np.cos(theta)) / (theta * theta)
        b = (theta - np.sin(theta)) / (theta * theta * theta)
    _skew_series(w, 1.0, a, b, out)


@kernel
def _skew_series(w: FloatArray, c0: float, c1: float, c2: float, out: FloatArray) -> None:
    """out = c0 I - c1 [w]x + c2 [w]x^2."""
    x, y, z = w[0], w[1], w[2]
    k = ((0.0, -z, y), (z, 0.0, -x), (-y, x, 0.0))
    for i in range(3):
        for j in range(3):
            k2 = k[i][0] * k[0][j] + k[i][1] * k[1][j] + k[i][2] * k[2][j]
            out[i, j] = (c0 if i == j else 0.0) - c1 * k[i][j] + c2 * k2


@kernel
def left_jacobian_inverse_coefficient(theta: float, sin_theta: float, cos_theta: float) -> float:
    """c(theta) = 1/theta^2 - (1 + cos theta) / (2 theta sin theta) in
    J_l^{-1} = I - 1/2 [rho]x + c [rho]x^2 (series below 1e-5 rad)."""
    if theta < 1e-5:
        return 1.0 / 12.0 + theta * theta / 720.0
    sn = max(sin_theta, 1e-12)
    return 1.0 / (theta * theta) - (1.0 + cos_theta) / (2.0 * theta * sn)


def rotation_angle(r_a: Any, r_b: Any) -> float:
    """Geodesic angle between two rotations (3x3, or the rotation parts of 4x4 poses) [rad]."""
    a = np.asarray(r_a, dtype=np.float64)[:3, :3]
    b = np.asarray(r_b, dtype=np.float64)[:3, :3]
    out = np.empty(3)
    return float(so3_log(np.ascontiguousarray(a @ b.T), out))


def quat_to_matrix(wxyz: FloatArray) -> FloatArray:
    w, x, y, z = wxyz / np.linalg.norm(wxyz)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def pose(position: Any, *, wxyz: Any = None, rotation: Any = None) -> FloatArray:
    """4x4 homogeneous pose from a position [m] and a unit quaternion (w, x, y, z) or a 3x3
    rotation (at most one; neither means the identity rotation).

    Example:
        >>> import numpy as np
        >>> T = pose([0.3, 0.0, 0.5], wxyz=[0.0, 1.0, 0.0, 0.0])  # 180 degrees about x
        >>> T[:3, 3].tolist(), np.round(T[2, 2], 12)
        ([0.3, 0.0, 0.5], np.float64(-1.0))
    """
    p = as_vector(position, "position", 3)
    if wxyz is not None and rotation is not None:
        raise KinoptError("give wxyz or rotation, not both")
    t = np.eye(4)
    t[:3, 3] = p
    if wxyz is not None:
        qv = as_vector(wxyz, "wxyz", 4)
        if not 1e-6 < np.linalg.norm(qv):
            raise KinoptError(f"wxyz must be a non-zero quaternion (w, x, y, z), got {qv.tolist()}")
        t[:3, :3] = quat_to_matrix(qv)
    elif rotation is not None:
        r = np.asarray(rotation, dtype=np.float64)
        if (
            r.shape != (3, 3)
            or not np.isfinite(r).all()
            or not np.allclose(r @ r.T, np.eye(3), atol=1e-9)
            or np.linalg.det(r) < 0
        ):
            raise KinoptError("rotation must be a finite 3x3 rotation matrix (orthonormal, det +1)")
        t[:3, :3] = r
    return t


def quaternion_wxyz(t: Any) -> FloatArray:
    """Unit quaternion (w, x, y, z), w >= 0, of a 3x3 rotation or a 4x4 pose."""
    r = np.asarray(t, dtype=np.float64)[:3, :3]
    w = np.sqrt(max(0.0, 1.0 + r[0, 0] + r[1, 1] + r[2, 2])) / 2
    x = np.sqrt(max(0.0, 1.0 + r[0, 0] - r[1, 1] - r[2, 2])) / 2
    y = np.sqrt(max(0.0, 1.0 - r[0, 0] + r[1, 1] - r[2, 2])) / 2
    z = np.sqrt(max(0.0, 1.0 - r[0, 0] - r[1, 1] + r[2, 2])) / 2
    x = np.copysign(x, r[2, 1] - r[1, 2])
    y = np.copysign(y, r[0, 2] - r[2, 0])
    z = np.copysign(z, r[1, 0] - r[0, 1])
    return np.array([w, x, y, z])


@kernel
def pose_error_rows(
    pose: FloatArray,
    target: FloatArray,
    weight: float,
    frame_jacobian: FloatArray,
    r: FloatArray,
    jac: FloatArray,
) -> None:
    r"""Pose residual of a frame and its Jacobian, from the frame's pose and geometric Jacobian.

    r = (p - p_t [m], w log(R R_t^T)^\vee [m]) with m = r.shape[0] rows (6: pose, 3: position
    only), and its Jacobian :math:`(J_v;\ w J_l^{-1}(\rho) J_\omega)` into ``jac`` (m, n):
    exact, so BFGS gets the true gradient and LM the true Jacobian.

    pose: (4, 4) frame pose; target: (4, 4); weight w [m/rad] > 0; frame_jacobian: (6, n)
    geometric Jacobian, linear rows first (it may be ``jac`` itself when m = 6: the angular
    rows are then transformed in place).
    """
    n = frame_jacobian.shape[1]
    m = r.shape[0]
    r[0] = pose[0, 3] - target[0, 3]
    r[1] = pose[1, 3] - target[1, 3]
    r[2] = pose[2, 3] - target[2, 3]
    for i in range(3):
        for k in range(n):
            jac[i, k] = frame_jacobian[i, k]
    if m == 3:
        return
    # E = R R_t'
    e00 = pose[0, 0] * target[0, 0] + pose[0, 1] * target[0, 1] + pose[0, 2] * target[0, 2]
    e01 = pose[0, 0] * target[1, 0] + pose[0, 1] * target[1, 1] + pose[0, 2] * target[1, 2]
    e02 = pose[0, 0] * target[2, 0] + pose[0, 1] * target[2, 1] + pose[0, 2] * target[2, 2]
    e10 = pose[1, 0] * target[0, 0] + pose[1, 1] * target[0, 1] + pose[1, 2] * target[0, 2]
    e11 = pose[1, 0] * target[1, 0] + pose[1, 1] * target[1, 1] + pose[1, 2] * target[1, 2]
    e12 = pose[1, 0] * target[2, 0] + pose[1, 1] * target[2, 1] + pose[1, 2] * target[2, 2]
    e20 = pose[2, 0] * target[0, 0] + pose[2, 1] * target[0, 1] + pose[2, 2] * target[0, 2]
    e21 = pose[2, 0] * target[1, 0] + pose[2, 1] * target[1, 1] + pose[2, 2] * target[1, 2]
    e22 = pose[2, 0] * target[2, 0] + pose[2, 1] * target[2, 1] + pose[2, 2] * target[2, 2]
    theta, x, y, z, sin_t, cos_t = so3_log_sin_cos(e00, e01, e02, e10, e11, e12, e20, e21, e22)
    c = left_jacobian_inverse_coefficient(theta, sin_t, cos_t)
    t2 = theta * theta
    # J_l^{-1} = I - 1/2 [rho]x + c (rho rho' - theta^2 I)
    j00 = 1.0 + c * (x * x - t2)
    j01 = 0.5 * z + c * x * y
    j02 = -0.5 * y + c * x * z
    j10 = -0.5 * z + c * y * x
    j11 = 1.0 + c * (y * y - t2)
    j12 = 0.5 * x + c * y * z
    j20 = 0.5 * y + c * z * x
    j21 = -0.5 * x + c * z * y
    j22 = 1.0 + c * (z * z - t2)
    r[3] = weight * x
    r[4] = weight * y
    r[5] = weight * z
    for k in range(n):
        wx, wy, wz = frame_jacobian[3, k], frame_jacobian[4, k], frame_jacobian[5, k]
        jac[3, k] = weight * (j00 * wx + j01 * wy + j02 * wz)
        jac[4, k] = weight * (j10 * wx + j11 * wy + j12 * wz)
        jac[5, k] = weight * (j20 * wx + j21 * wy + j22 * wz)


@kernel
def pose_features(pose: FloatArray, weight: float, m: int, out: FloatArray) -> None:
    """A point in R^12 (m = 6) or R^3 (m = 3) whose distances approximate pose distances.

    out = (p, w R[:, 0], w R[:, 1], w R[:, 2]): ||R_a - R_b||_F = 2 sqrt(2) sin(theta / 2),
    so the Euclidean distance of two features tracks position error plus w times the
    rotation angle. Used to find stored configurations whose pose lies near a target.
    """
    out[0] = pose[0, 3]
    out[1] = pose[1, 3]
    out[2] = pose[2, 3]
    if m == 6:
        for j in range(3):
            for i in range(3):
                out[3 + 3 * j + i] = weight * pose[i, j]
