r"""Step regularization: the least-norm step among those the levels above leave free.

.. math:: e = 0, \qquad \partial e / \partial v = I_{n_v} \quad (\text{rows: } w\,\delta v),

so on a level of its own it picks the smallest weighted joint-velocity step, and beside other
tasks of a level it acts as Levenberg-Marquardt damping of that level. An objective with
nothing to report.
"""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np

from kinopt._validate import FloatArray
from kinopt.models.robot import Robot
from kinopt.tasks.base import KIND_REGULARIZATION, UNBOUNDED, PackedTask, Task, as_weights

__all__ = ["RegularizationTask"]


class RegularizationTask(Task):
    """Penalize the step: weight (scalar or one per tangent coordinate, nv) times dv."""

    objective: ClassVar[bool] = True

    def __init__(self, *, weight: Any = 1e-3, name: str = "regularization") -> None:
        self.weight = weight
        self.name = name

    def pack(self, robot: Robot) -> PackedTask:
        return PackedTask(
            kind=KIND_REGULARIZATION,
            ints=(0, 0, 0, 0),
            floats=np.zeros(0),
            weights=as_weights(self.weight, robot.nv, f"weight of {self.name}"),
            tol_class=np.full(robot.nv, UNBOUNDED, dtype=np.int64),
            inequality=np.zeros(robot.nv, dtype=np.bool_),
        )

    def errors(self, robot: Robot, q: FloatArray) -> dict[str, float]:
        return {}
