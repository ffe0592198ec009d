r"""Joint-limit margin task: joints towards the middle of their ranges (Liégeois, *Automatic
supervisory control of the configuration and behavior of multibody mechanisms*, IEEE SMC 1977).

.. math:: e_j = \frac{q_j - m_j}{h_j}, \qquad m_j = \tfrac12 (l_j + u_j),\quad
    h_j = \tfrac12 (u_j - l_j),

one row per joint with finite limits (dimensionless; 0 in the middle, +-1 at a limit), so the
weighted least squares of the rows maximizes the margin to the limits in the sense of
Liégeois' criterion. An objective; the limits themselves are hard constraints of every solve.
The reported error is the smallest normalized margin :math:`\min_j (1 - |e_j|)`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, ClassVar

import numpy as np
from numba import njit

from kinopt._validate import FloatArray
from kinopt.errors import KinoptError
from kinopt.models.robot import Robot
from kinopt.tasks.base import KIND_LIMITS, UNBOUNDED, PackedTask, Task, as_weights
from kinopt.tasks.posture import joint_columns

__all__ = ["JointLimitTask", "limit_rows"]


@njit(cache=True)
def limit_rows(
    base: int, pool: np.ndarray, floats: FloatArray, q: FloatArray, e: FloatArray, jac: FloatArray
) -> None:
    """e_r = (q_j - mid_r) / half_r with floats = (mid (m), half (m)); jac[r, base + j]."""
    m = e.shape[0]
    for r in range(m):
        j = pool[r]
        qi = j + (base + 1 if base > 0 else 0)
        e[r] = (q[qi] - floats[r]) / floats[m + r]
        for c in range(jac.shape[1]):
            jac[r, c] = 0.0
        jac[r, base + j] = 1.0 / floats[m + r]


def normalized_margins(robot: Robot, q: FloatArray, cols: np.ndarray) -> FloatArray:
    """min(q - l, u - q) / (u - l) * 2 for the joints ``cols`` (1 in the middle, 0 at a limit)."""
    offset = 7 if robot.floating_base else 0
    lo, hi = robot.lower[offset + cols], robot.upper[offset + cols]
    v = q[offset + cols]
    return np.asarray(2.0 * np.minimum(v - lo, hi - v) / (hi - lo))


class JointLimitTask(Task):
    """Keep joints away from their limits (joints with finite limits only).

    Args:
        joints: names (default: every joint with finite limits).
        weight: positive scalar or one per joint.
    """

    objective: ClassVar[bool] = True

    def __init__(
        self, *, joints: Sequence[str] | None = None, weight: Any = 1.0, name: str = "limits"
    ) -> None:
        self.joints = None if joints is None else list(joints)
        self.weight = weight
        self.name = name

    def _columns(self, robot: Robot) -> np.ndarray:
        cols = joint_columns(robot, self.joints, f"task {self.name!r}")
        offset = 7 if robot.floating_base else 0
        finite = np.isfinite(robot.lower[offset + cols]) & np.isfinite(robot.upper[offset + cols])
        if self.joints is not None and not finite.all():
            bad = [robot.joint_names[c] for c in cols[~finite]]
            raise KinoptError(f"task {self.name!r}: joints without finite limits: {bad}")
        if not finite.any():
            raise KinoptError(f"task {self.name!r}: the robot has no joint with finite limits")
        return cols[finite]

    def pack(self, robot: Robot) -> PackedTask:
        cols = self._columns(robot)
        offset = 7 if robot.floating_base else 0
        lo, hi = robot.lower[offset + cols], robot.upper[offset + cols]
        rows = cols.shape[0]
        return PackedTask(
            kind=KIND_LIMITS,
            ints=(0, 0, 0, 0),
            floats=np.concatenate([0.5 * (lo + hi), 0.5 * (hi - lo)]),
            weights=as_weights(self.weight, rows, f"weight of {self.name}"),
            tol_class=np.full(rows, UNBOUNDED, dtype=np.int64),
            inequality=np.zeros(rows, dtype=np.bool_),
            pool=cols,
        )

    def errors(self, robot: Robot, q: FloatArray) -> dict[str, float]:
        return {"min_margin": float(normalized_margins(robot, q, self._columns(robot)).min())}
