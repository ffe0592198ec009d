r"""Posture task: joints towards a reference configuration.

.. math:: e_j = q_j - q^*_j, \qquad \partial e_j / \partial v = e_{col(j)}^T ,

one row per chosen joint [rad or m] (a floating base has no posture rows: pin it with a
frame task). An objective: it picks, among the configurations that meet the levels above, the
one closest to the reference in the weighted norm.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, ClassVar

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray
from kinopt.errors import KinoptError
from kinopt.models.robot import Robot
from kinopt.tasks.base import KIND_POSTURE, UNBOUNDED, PackedTask, Task, as_weights

__all__ = ["PostureTask", "joint_columns", "posture_rows"]


def joint_columns(robot: Robot, joints: Sequence[str] | None, what: str) -> np.ndarray:
    """Indices (into the joint part of q) of the named joints, all of them for None."""
    if joints is None:
        return np.arange(len(robot.joint_names), dtype=np.int64)
    index = {name: i for i, name in enumerate(robot.joint_names)}
    out = []
    for name in joints:
        if name not in index:
            raise KinoptError(
                f"{what}: {name!r} is not an actuated joint; joints: {', '.join(robot.joint_names)}"
            )
        out.append(index[name])
    if not out:
        raise KinoptError(f"{what}: joints must name at least one joint")
    return np.array(out, dtype=np.int64)


@kernel
def posture_rows(
    base: int, pool: np.ndarray, floats: FloatArray, q: FloatArray, e: FloatArray, jac: FloatArray
) -> None:
    """e_r = q[base_q + j_r] - ref_r; jac[r, base_v + j_r] = 1 (base: 6 with a floating base,
    whose q has one more entry than v)."""
    for r in range(e.shape[0]):
        j = pool[r]
        qi = j + (base + 1 if base > 0 else 0)
        e[r] = q[qi] - floats[r]
        for c in range(jac.shape[1]):
            jac[r, c] = 0.0
        jac[r, base + j] = 1.0


class PostureTask(Task):
    """Pull joints towards ``reference``.

    Args:
        reference: (nq,) configuration (its joint part is used), or None for
            ``robot.neutral()`` (resolved when the stack is built).
        joints: names of the joints to pull (default: all).
        weight: positive scalar or one per chosen joint.
    """

    objective: ClassVar[bool] = True

    def __init__(
        self,
        reference: Any = None,
        *,
        joints: Sequence[str] | None = None,
        weight: Any = 1.0,
        name: str = "posture",
    ) -> None:
        self.reference = None if reference is None else np.asarray(reference, dtype=np.float64)
        self.joints = None if joints is None else list(joints)
        self.weight = weight
        self.name = name

    def _reference(self, robot: Robot, cols: np.ndarray) -> FloatArray:
        ref = robot.neutral() if self.reference is None else robot.check_q(
            self.reference, f"reference of {self.name}"
        )  # fmt: skip
        offset = 7 if robot.floating_base else 0
        return np.ascontiguousarray(ref[offset + cols])

    def pack(self, robot: Robot) -> PackedTask:
        cols = joint_columns(robot, self.joints, f"task {self.name!r}")
        rows = cols.shape[0]
        return PackedTask(
            kind=KIND_POSTURE,
            ints=(0, 0, 0, 0),
            floats=self._reference(robot, cols),
            weights=as_weights(self.weight, rows, f"weight of {self.name}"),
            tol_class=np.full(rows, UNBOUNDED, dtype=np.int64),
            inequality=np.zeros(rows, dtype=np.bool_),
            pool=cols,
            target=(0, rows),
        )

    def retarget(self, robot: Robot, target: Any) -> FloatArray:
        cols = joint_columns(robot, self.joints, f"task {self.name!r}")
        self.reference = robot.check_q(target, f"reference of {self.name}").copy()
        return self._reference(robot, cols)

    def errors(self, robot: Robot, q: FloatArray) -> dict[str, float]:
        cols = joint_columns(robot, self.joints, f"task {self.name!r}")
        offset = 7 if robot.floating_base else 0
        return {"norm": float(np.linalg.norm(q[offset + cols] - self._reference(robot, cols)))}
