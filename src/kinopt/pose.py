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
from numba import njit

from kinopt._validate import FloatArray, as_vector
from kinopt.errors import KinoptError

__all__ = ["pose", "quaternion_wxyz", "rotation_angle", "so3_log"]


@njit(cache=True)
def so3_log(e: FloatArray, out: FloatArray) -> float:
    """Rotation vector of the 3x3 rotation e into ``out`` (3,); returns its angle in [0, pi]."""
    c = 0.5 * (e[0, 0] + e[1, 1] + e[2, 2] - 1.0)
    c = min(1.0, max(-1.0, c))
    vx = e[2, 1] - e[1, 2]
    vy = e[0, 2] - e[2, 0]
    vz = e[1, 0] - e[0, 1]
    s = 0.5 * np.sqrt(vx * vx + vy * vy + vz * vz)
    theta = np.arctan2(s, c)
    if theta < 1e-5:
        k = 0.5 * (1.0 + theta * theta / 6.0)
    elif theta < np.pi - 0.1:
        k = theta / (2.0 * np.sin(theta))
    else:
        # Near pi: sym(e) = cos(theta) I + (1 - cos(theta)) u u', so u is the largest column of
        # sym(e) - cos(theta) I, normalized; its sign comes from the skew part 2 sin(theta) u.
        best = 0
        for i in range(1, 3):
            if e[i, i] > e[best, best]:
                best = i
        u = np.empty(3)
        for i in range(3):
            u[i] = 0.5 * (e[i, best] + e[best, i]) - (c if i == best else 0.0)
        norm = np.sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2])
        sign = 1.0 if (u[0] * vx + u[1] * vy + u[2] * vz) >= 0.0 else -1.0
        for i in range(3):
            out[i] = sign * theta * u[i] / norm
        return theta
    out[0] = k * vx
    out[1] = k * vy
    out[2] = k * vz
    return theta


@njit(cache=True)
def so3_log_scalars(
    e00: float,
    e01: float,
    e02: float,
    e10: float,
    e11: float,
    e12: float,
    e20: float,
    e21: float,
    e22: float,
) -> tuple[float, float, float, float]:
    """(theta, rho_x, rho_y, rho_z) of a rotation given by its 9 entries (no allocation)."""
    c = min(1.0, max(-1.0, 0.5 * (e00 + e11 + e22 - 1.0)))
    vx = e21 - e12
    vy = e02 - e20
    vz = e10 - e01
    s = 0.5 * np.sqrt(vx * vx + vy * vy + vz * vz)
    theta = np.arctan2(s, c)
    if theta < 1e-5:
        k = 0.5 * (1.0 + theta * theta / 6.0)
        return theta, k * vx, k * vy, k * vz
    if theta < np.pi - 0.1:
        k = theta / (2.0 * np.sin(theta))
        return theta, k * vx, k * vy, k * vz
    # Near pi: the largest column of sym(e) - cos(theta) I is parallel to the axis.
    if e00 >= e11 and e00 >= e22:
        ux, uy, uz = e00 - c, 0.5 * (e01 + e10), 0.5 * (e02 + e20)
    elif e11 >= e22:
        ux, uy, uz = 0.5 * (e01 + e10), e11 - c, 0.5 * (e12 + e21)
    else:
        ux, uy, uz = 0.5 * (e02 + e20), 0.5 * (e12 + e21), e22 - c
    norm = np.sqrt(ux * ux + uy * uy + uz * uz)
    k = theta / norm if (ux * vx + uy * vy + uz * vz) >= 0.0 else -theta / norm
    return theta, k * ux, k * uy, k * uz


@njit(cache=True)
def left_jacobian_inverse_coefficient(theta: float) -> float:
    """c(theta) in J_l^{-1} = I - 1/2 [rho]x + c [rho]x^2."""
    if theta < 1e-5:
        return 1.0 / 12.0 + theta * theta / 720.0
    sn = max(np.sin(theta), 1e-12)
    return 1.0 / (theta * theta) - (1.0 + np.cos(theta)) / (2.0 * theta * sn)


def rotation_angle(r_a: Any, r_b: Any) -> float:
    """Geodesic angle between two rotations (3x3, or the rotation parts of 4x4 poses) [rad]."""
    a = np.asarray(r_a, dtype=np.float64)[:3, :3]
    b = np.asarray(r_b, dtype=np.float64)[:3, :3]
    out = np.empty(3)
    return float(so3_log(np.ascontiguousarray(a @ b.T), out))


def _quat_to_matrix(wxyz: FloatArray) -> FloatArray:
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
        t[:3, :3] = _quat_to_matrix(qv)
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
