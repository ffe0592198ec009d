r"""Joint-limit margin task: joints away from their limits.

With the normalized deviation from the middle of the range

.. math:: x_j = \frac{q_j - m_j}{h_j}, \qquad m_j = \tfrac12 (l_j + u_j),\quad
    h_j = \tfrac12 (u_j - l_j) \qquad (0 \text{ in the middle}, \pm 1 \text{ at a limit}),

each joint with finite limits gets the row :math:`e_j = x_j^p` (p = ``power``, odd), Jacobian
:math:`p\, x_j^{p-1} / h_j`. Least squares then minimizes :math:`\sum_j x_j^{2p}`: with p = 1
Liégeois' criterion (*Automatic supervisory control of the configuration and behavior of
multibody mechanisms*, IEEE SMC 1977), which centres every joint alike; the default p = 3
(the l6 norm of x) is nearly flat in the middle and steep near a limit, a smooth stand-in for
maximizing the smallest margin :math:`\min_j (1 - |x_j|)`, which is the reported error. An
objective; the limits themselves are hard constraints of every solve.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, ClassVar

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray
from kinopt.errors import KinoptError
from kinopt.models.robot import Robot
from kinopt.tasks.base import KIND_LIMITS, UNBOUNDED, PackedTask, Task, as_weights
from kinopt.tasks.posture import joint_columns

__all__ = ["JointLimitTask", "limit_rows"]


@kernel
def limit_rows(
    base: int,
    power: int,
    pool: np.ndarray,
    floats: FloatArray,
    q: FloatArray,
    e: FloatArray,
    jac: FloatArray,
) -> None:
    """e_r = x_r^p with x_r = (q_j - mid_r) / half_r, floats = (mid (m), half (m));
    jac[r, base + j] = p x_r^(p-1) / half_r."""
    m = e.shape[0]
    for r in range(m):
        j = pool[r]
        qi = j + (base + 1 if base > 0 else 0)
        x = (q[qi] - floats[r]) / floats[m + r]
        e[r] = x**power
        for c in range(jac.shape[1]):
            jac[r, c] = 0.0
        jac[r, base + j] = power * x ** (power - 1) / floats[m + r]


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
        power: p, an odd integer >= 1 (default 3; 1 is Liégeois' criterion).
        weight: positive scalar or one per joint.
    """

    objective: ClassVar[bool] = True

    def __init__(
        self,
        *,
        joints: Sequence[str] | None = None,
        power: int = 3,
        weight: Any = 1.0,
        name: str = "limits",
    ) -> None:
        if not (isinstance(power, int) and power >= 1 and power % 2 == 1):
            raise KinoptError(f"power must be an odd integer >= 1, got {power!r}")
        self.power = power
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
            ints=(self.power, 0, 0, 0),
            floats=np.concatenate([0.5 * (lo + hi), 0.5 * (hi - lo)]),
            weights=as_weights(self.weight, rows, f"weight of {self.name}"),
            tol_class=np.full(rows, UNBOUNDED, dtype=np.int64),
            inequality=np.zeros(rows, dtype=np.bool_),
            pool=cols,
        )

    def errors(self, robot: Robot, q: FloatArray) -> dict[str, float]:
        return {"min_margin": float(normalized_margins(robot, q, self._columns(robot)).min())}
