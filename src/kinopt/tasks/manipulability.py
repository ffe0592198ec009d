r"""Manipulability task: keep a frame away from singularities (Yoshikawa's measure).

For the Jacobian :math:`J` (r x p: the r = 6 pose rows or 3 position rows of a frame, over
the p joints on its path from ``base``) the measure is :math:`w = \sqrt{\det(J J^T)}`. The
task's one row is :math:`e = 1 / w` (so least squares pushes w up, hardest near a
singularity). Its exact gradient goes through the kinematic Hessian
:math:`H_k = \partial J / \partial q_k` (Yoshikawa 1985; Haviland & Corke, *Manipulator
differential kinematics*, 2023):

.. math:: \frac{\partial w}{\partial q_k} = w\, \langle (J J^T)^{-1} J,\ H_k \rangle_F ,
    \qquad \frac{\partial e}{\partial q_k} = -\frac{1}{w^2} \frac{\partial w}{\partial q_k},

where, with the columns :math:`J_c = (l_c; \omega_c)` (a revolute joint: :math:`\omega_c =
z_c`, :math:`l_c = z_c \times (p_f - p_c)`; a prismatic one: :math:`\omega_c = 0, l_c = z_c`),

.. math:: (H_k)_{:,c} = (\omega_k \times l_c;\ \omega_k \times \omega_c) \ (k < c), \qquad
    (H_k)_{:,c} = (\omega_c \times l_k;\ 0) \ (k \ge c).

w is invariant to the base's pose, so a floating base's columns are zero. :math:`J J^T` gets
:math:`10^{-12} I` added before its determinant and solve, so a singular J gives a large,
finite row.
"""

from __future__ import annotations

from typing import Any, ClassVar, Literal

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray
from kinopt.errors import KinoptError
from kinopt.models.robot import PRISMATIC, Robot, RobotData
from kinopt.tasks.base import KIND_MANIPULABILITY, UNBOUNDED, PackedTask, Task, as_weights

__all__ = ["ManipulabilityTask", "manipulability_rows"]


@kernel
def manipulability_rows(
    data: RobotData,
    poses: FloatArray,
    ints: np.ndarray,
    pool: np.ndarray,
    e: FloatArray,
    jac: FloatArray,
) -> float:
    """e[0] = 1/w and its gradient into jac[0]; returns w. ints: (frame, rows r, -, -);
    pool: the moving links on the path (root first)."""
    frame, r = ints[0], ints[1]
    p = pool.shape[0]
    pf = poses[frame]
    lin = np.empty((3, p))
    ang = np.empty((3, p))
    for c in range(p):
        k = pool[c]
        pk = poses[k]
        ax, ay, az = data.axes[k, 0], data.axes[k, 1], data.axes[k, 2]
        zx = pk[0] * ax + pk[1] * ay + pk[2] * az
        zy = pk[3] * ax + pk[4] * ay + pk[5] * az
        zz = pk[6] * ax + pk[7] * ay + pk[8] * az
        if data.kinds[k] == PRISMATIC:
            lin[0, c], lin[1, c], lin[2, c] = zx, zy, zz
            ang[0, c], ang[1, c], ang[2, c] = 0.0, 0.0, 0.0
        else:
            dx, dy, dz = pf[9] - pk[9], pf[10] - pk[10], pf[11] - pk[11]
            lin[0, c] = zy * dz - zz * dy
            lin[1, c] = zz * dx - zx * dz
            lin[2, c] = zx * dy - zy * dx
            ang[0, c], ang[1, c], ang[2, c] = zx, zy, zz
    j = np.empty((r, p))
    for c in range(p):
        for i in range(3):
            j[i, c] = lin[i, c]
            if r == 6:
                j[3 + i, c] = ang[i, c]
    a = j @ j.T + 1e-12 * np.eye(r)
    w = np.sqrt(max(np.linalg.det(a), 1e-300))
    b = np.linalg.solve(a, j)  # (J J^T)^{-1} J
    for c in range(jac.shape[1]):
        jac[0, c] = 0.0
    base = 6 if data.floating else 0
    h = np.empty(6)
    for k in range(p):
        acc = 0.0
        for c in range(p):
            if k < c:
                u0, u1, u2 = ang[0, k], ang[1, k], ang[2, k]
                v0, v1, v2 = lin[0, c], lin[1, c], lin[2, c]
                h[0], h[1], h[2] = u1 * v2 - u2 * v1, u2 * v0 - u0 * v2, u0 * v1 - u1 * v0
                v0, v1, v2 = ang[0, c], ang[1, c], ang[2, c]
                h[3], h[4], h[5] = u1 * v2 - u2 * v1, u2 * v0 - u0 * v2, u0 * v1 - u1 * v0
            else:
                u0, u1, u2 = ang[0, c], ang[1, c], ang[2, c]
                v0, v1, v2 = lin[0, k], lin[1, k], lin[2, k]
                h[0], h[1], h[2] = u1 * v2 - u2 * v1, u2 * v0 - u0 * v2, u0 * v1 - u1 * v0
                h[3], h[4], h[5] = 0.0, 0.0, 0.0
            for i in range(r):
                acc += b[i, c] * h[i]
        jac[0, base + data.q_index[pool[k]]] = -acc / w  # -(w acc) / w^2
    e[0] = 1.0 / w
    return w


class ManipulabilityTask(Task):
    """Raise Yoshikawa's manipulability of ``frame`` over the joints between ``base`` (a link
    on its path; default the root) and the frame.

    Args:
        frame: link name.
        base: link name where the counted path starts (None: the root).
        rows: "pose" (6-row Jacobian, needs >= 6 joints) or "position" (3 rows, >= 3).
        weight: positive scalar.
    """

    objective: ClassVar[bool] = True

    def __init__(
        self,
        frame: str,
        *,
        base: str | None = None,
        rows: Literal["pose", "position"] = "pose",
        weight: Any = 1.0,
        name: str | None = None,
    ) -> None:
        if rows not in ("pose", "position"):
            raise KinoptError(f"rows must be 'pose' or 'position', got {rows!r}")
        self.frame = frame
        self.base = base
        self.rows = rows
        self.weight = weight
        self.name = name or f"manipulability:{frame}"

    def path(self, robot: Robot) -> list[int]:
        """The moving links counted (root first)."""
        path = robot.path_joints(self.frame)
        if self.base is not None:
            before = robot.path_joints(self.base)
            if path[: len(before)] != before or self.base == self.frame:
                raise KinoptError(
                    f"task {self.name!r}: base {self.base!r} is not on the path to {self.frame!r}"
                )
            path = path[len(before) :]
        r = 6 if self.rows == "pose" else 3
        if len(path) < r:
            raise KinoptError(
                f"task {self.name!r}: {len(path)} joints move {self.frame!r}; a {self.rows} "
                f"manipulability needs at least {r}"
            )
        if any(robot.is_mimic(k) for k in path):
            raise KinoptError(f"task {self.name!r}: mimic joints on the path are not supported")
        return path

    def pack(self, robot: Robot) -> PackedTask:
        path = self.path(robot)
        return PackedTask(
            kind=KIND_MANIPULABILITY,
            ints=(robot.frame_index(self.frame), 6 if self.rows == "pose" else 3, 0, 0),
            floats=np.zeros(0),
            weights=as_weights(self.weight, 1, f"weight of {self.name}"),
            tol_class=np.array([UNBOUNDED], dtype=np.int64),
            inequality=np.zeros(1, dtype=np.bool_),
            pool=np.array(path, dtype=np.int64),
        )

    def value(self, robot: Robot, q: Any) -> float:
        """w at q, from :meth:`Robot.frame_jacobian` with NumPy."""
        cols = [robot.column(k) for k in self.path(robot)]
        j = robot.frame_jacobian(q, self.frame)[: 6 if self.rows == "pose" else 3][:, cols]
        return float(np.sqrt(max(np.linalg.det(j @ j.T), 0.0)))

    def errors(self, robot: Robot, q: FloatArray) -> dict[str, float]:
        return {"manipulability": self.value(robot, q)}
