r"""Frame tasks: a link frame's pose, position or orientation, in the world or another frame.

With the frame's pose :math:`T_A = (R_A, p_A)` and, for ``relative_to=B``, the reference
:math:`T_B`, the task acts on :math:`T = T_B^{-1} T_A` (the world pose when B is None):

.. math:: e = \bigl(p - p^*,\ \log(R R^{*T})^\vee\bigr) \quad [m,\ rad],

both in the reference frame's axes (so per-axis weights weigh world axes, or B's axes: two
hands holding a box are one hand's pose in the other's frame). Its Jacobian, from the
geometric Jacobians :math:`J_A, J_B` (world-aligned, linear rows first), is with
:math:`d = p_A - p_B`

.. math:: J_p = R_B^T (J_{A,v} - J_{B,v} + [d]_\times J_{B,\omega}), \qquad
    J_\omega = R_B^T (J_{A,\omega} - J_{B,\omega}),

and the rotation rows are :math:`J_l^{-1}(\rho) J_\omega` (exact, :func:`pose.pose_error_rows`).
``mode="position"`` keeps the first three rows, ``"orientation"`` the last three.
"""

from __future__ import annotations

from typing import Any, ClassVar, Literal

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray, as_vector
from kinopt.errors import KinoptError
from kinopt.models.robot import Robot, RobotData, robot_point_jacobian
from kinopt.models.serial import checked_transform
from kinopt.pose import pose_error_rows, rotation_angle
from kinopt.tasks.base import KIND_FRAME, POSITION, ROTATION, PackedTask, Task, as_weights

__all__ = ["FrameTask", "frame_rows"]

_MODES = {"pose": 0, "position": 1, "orientation": 2}


@kernel
def _frame_jacobian(data: RobotData, poses: FloatArray, link: int, jac: FloatArray) -> None:
    jac[:, :] = 0.0
    p = poses[link]
    robot_point_jacobian(
        data.parents, data.axes, data.kinds, data.q_index, data.mimic, data.floating, poses,
        link, p[9], p[10], p[11], 1.0, jac,
    )  # fmt: skip


@kernel
def frame_rows(
    data: RobotData,
    poses: FloatArray,
    ints: np.ndarray,
    floats: FloatArray,
    e: FloatArray,
    jac: FloatArray,
    ja: FloatArray,
    jb: FloatArray,
) -> None:
    """Raw rows of a frame task into e (m,) and jac (m, nv); ja, jb: (6, nv) scratch.

    ints: (frame, reference frame or -1, mode, -); floats[0:16]: the 4x4 target."""
    a, b, mode = ints[0], ints[1], ints[2]
    target = floats[0:16].reshape(4, 4)
    pa = poses[a]
    t = np.eye(4)
    _frame_jacobian(data, poses, a, ja)
    if b < 0:
        for i in range(3):
            for k in range(3):
                t[i, k] = pa[3 * i + k]
            t[i, 3] = pa[9 + i]
    else:
        pb = poses[b]
        _frame_jacobian(data, poses, b, jb)
        d0, d1, d2 = pa[9] - pb[9], pa[10] - pb[10], pa[11] - pb[11]
        for i in range(3):
            for k in range(3):  # R = R_B^T R_A
                t[i, k] = pb[i] * pa[k] + pb[3 + i] * pa[3 + k] + pb[6 + i] * pa[6 + k]
            t[i, 3] = pb[i] * d0 + pb[3 + i] * d1 + pb[6 + i] * d2
        nv = ja.shape[1]
        tmp = np.empty(6)
        for c in range(nv):
            wx, wy, wz = jb[3, c], jb[4, c], jb[5, c]
            lin0 = ja[0, c] - jb[0, c] + d1 * wz - d2 * wy
            lin1 = ja[1, c] - jb[1, c] + d2 * wx - d0 * wz
            lin2 = ja[2, c] - jb[2, c] + d0 * wy - d1 * wx
            ang0, ang1, ang2 = ja[3, c] - wx, ja[4, c] - wy, ja[5, c] - wz
            for i in range(3):
                tmp[i] = pb[i] * lin0 + pb[3 + i] * lin1 + pb[6 + i] * lin2
                tmp[3 + i] = pb[i] * ang0 + pb[3 + i] * ang1 + pb[6 + i] * ang2
            for i in range(6):
                ja[i, c] = tmp[i]
    r6 = np.empty(6)
    pose_error_rows(t, target, 1.0, ja, r6, ja)
    first = 3 if mode == 2 else 0
    for i in range(e.shape[0]):
        e[i] = r6[first + i]
        for c in range(ja.shape[1]):
            jac[i, c] = ja[first + i, c]


class FrameTask(Task):
    """Put a link frame at a target pose (``mode="pose"``, 6 rows), position (3 rows) or
    orientation (3 rows), in world coordinates or in ``relative_to``'s frame.

    Args:
        frame: link name.
        target: a 4x4 pose; for mode "position" also a 3-vector, for "orientation" also a
            3x3 rotation.
        relative_to: a link name (the target is then the pose of ``frame`` in that link's
            frame), or None for the world.
        weight: a positive scalar or per-axis weights (6 for a pose: x y z rx ry rz; 3
            otherwise), in the reference frame's axes [1/m, 1/rad].
        name: the task's name in results (default ``"<mode>:<frame>"``).
    """

    objective: ClassVar[bool] = False

    def __init__(
        self,
        frame: str,
        target: Any,
        *,
        mode: Literal["pose", "position", "orientation"] = "pose",
        relative_to: str | None = None,
        weight: Any = 1.0,
        name: str | None = None,
    ) -> None:
        if mode not in _MODES:
            raise KinoptError(f"mode must be 'pose', 'position' or 'orientation', got {mode!r}")
        self.frame = frame
        self.mode = mode
        self.relative_to = relative_to
        self.weight = as_weights(weight, 6 if mode == "pose" else 3)
        self.name = name or f"{mode}:{frame}"
        self.target = self.as_target(target)

    def as_target(self, target: Any) -> FloatArray:
        """``target`` as this task's (4, 4) world pose: a pose, or a (3,) position
        ("position" mode), or a (3, 3) rotation ("orientation" mode); KinoptError naming what
        is valid."""
        arr = np.asarray(target, dtype=np.float64) if not isinstance(target, str) else None
        if self.mode == "position" and arr is not None and arr.shape == (3,):
            t = np.eye(4)
            t[:3, 3] = as_vector(arr, f"target of {self.name}", 3)
            return t
        if self.mode == "orientation" and arr is not None and arr.shape == (3, 3):
            t = np.eye(4)
            t[:3, :3] = arr
            return checked_transform(t, f"target of {self.name} (a rotation)")
        want = {
            "pose": "a 4x4 pose",
            "position": "a 3-vector or a 4x4 pose",
            "orientation": "a 3x3 rotation or a 4x4 pose",
        }[self.mode]
        if arr is None or arr.shape != (4, 4):
            shape = None if arr is None else arr.shape
            raise KinoptError(f"target of {self.name} must be {want}, got shape {shape}")
        return checked_transform(arr, f"target of {self.name}").copy()

    def pack(self, robot: Robot) -> PackedTask:
        a = robot.frame_index(self.frame)
        b = -1 if self.relative_to is None else robot.frame_index(self.relative_to)
        if a == b:
            raise KinoptError(f"task {self.name!r}: relative_to must be another frame")
        moved = robot.floating_base or robot.path_joints(self.frame) != (
            [] if b < 0 else robot.path_joints(self.relative_to or "")
        )
        if not moved:
            raise KinoptError(
                f"task {self.name!r}: no joint moves frame {self.frame!r}"
                + ("" if b < 0 else f" relative to {self.relative_to!r}")
            )
        rows = 6 if self.mode == "pose" else 3
        cls = {0: [POSITION] * 3 + [ROTATION] * 3, 1: [POSITION] * 3, 2: [ROTATION] * 3}
        return PackedTask(
            kind=KIND_FRAME,
            ints=(a, b, _MODES[self.mode], 0),
            floats=self.target.ravel().copy(),
            weights=self.weight.copy(),
            tol_class=np.array(cls[_MODES[self.mode]], dtype=np.int64),
            inequality=np.zeros(rows, dtype=np.bool_),
            target=(0, 16),
        )

    def retarget(self, robot: Robot, target: Any) -> FloatArray:
        self.target = self.as_target(target)
        return self.target.ravel()

    def pose_at(self, robot: Robot, q: FloatArray) -> FloatArray:
        """(4, 4) pose of the frame at q, in the reference frame."""
        t = robot.frame_pose(q, self.frame)
        if self.relative_to is not None:
            t = np.linalg.inv(robot.frame_pose(q, self.relative_to)) @ t
        return t

    def errors(self, robot: Robot, q: FloatArray) -> dict[str, float]:
        t = self.pose_at(robot, q)
        out = {}
        if self.mode != "orientation":
            out["position"] = float(np.linalg.norm(t[:3, 3] - self.target[:3, 3]))
        if self.mode != "position":
            out["rotation"] = rotation_angle(t, self.target)
        return out

    def met(self, errors: dict[str, float], tol: float, rotation_tol: float) -> bool:
        return errors.get("position", 0.0) <= tol and errors.get("rotation", 0.0) <= rotation_tol
