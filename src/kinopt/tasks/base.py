"""What every task is: residual rows with their Jacobian, packed for the compiled stack.

A task contributes m rows :math:`e(q)` with Jacobian :math:`J = \\partial e / \\partial v`
(with respect to the tangent space of :class:`~kinopt.Robot`, so a floating base's columns are
its body twist). Each row has a weight (the per-axis weights of a frame task) and a tolerance
class: a **target** row (a frame's position or orientation, the centre of mass) is met when
its raw value is within the solve's ``tol`` / ``rotation_tol``; an **objective** row
(posture, limit margin, manipulability, regularization) only chooses among the solutions the
targets leave, so it never makes a level infeasible. Inequality rows ask for e <= 0.

The Python side validates and packs (frame names, shapes, weights); the compiled side
(:func:`kinopt.ik.stack.evaluate_stack`) evaluates every task of a stack in one pass; each
task's :meth:`Task.errors` re-checks its achieved error on a returned q with plain NumPy.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from kinopt._validate import FloatArray, as_positive_float, as_vector
from kinopt.errors import KinoptError
from kinopt.models.robot import Robot

__all__ = ["POSITION", "ROTATION", "UNBOUNDED", "PackedTask", "Task", "as_weights"]

# Tolerance class of a row: met within tol [m], within rotation_tol [rad], or never judged.
POSITION = 0
ROTATION = 1
UNBOUNDED = 2

# Task kinds: the compiled stack dispatches on these.
KIND_FRAME = 0
KIND_POSTURE = 1
KIND_LIMITS = 2
KIND_MANIPULABILITY = 3
KIND_COM = 4
KIND_COM_POLYGON = 5
KIND_REGULARIZATION = 6
KIND_COLLISION = 7


@dataclass
class PackedTask:
    """A task's rows as the compiled stack reads them.

    ints: 4 integer parameters; pool: further integers (joint columns, path links); floats:
    float parameters (targets, references); weights, tol_class, inequality: one entry per
    row; target: (start, stop) of the target inside ``floats`` (for :meth:`Task.retarget`).
    """

    kind: int
    ints: tuple[int, int, int, int]
    floats: FloatArray
    weights: FloatArray
    tol_class: np.ndarray
    inequality: np.ndarray
    pool: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    target: tuple[int, int] = (0, 0)

    @property
    def rows(self) -> int:
        return int(self.weights.shape[0])


def as_weights(value: Any, rows: int, name: str = "weight") -> FloatArray:
    """A positive scalar broadcast to ``rows``, or ``rows`` positive numbers."""
    if np.ndim(value) == 0:
        return np.full(rows, as_positive_float(value, name))
    arr = as_vector(value, name, rows)
    if not (arr > 0.0).all():
        raise KinoptError(f"{name} must be > 0 on every axis, got {arr.tolist()}")
    return arr


class Task(ABC):
    """A residual with its Jacobian; see the module text. Subclasses set ``objective``."""

    objective: ClassVar[bool]
    name: str

    @abstractmethod
    def pack(self, robot: Robot) -> PackedTask:
        """Validate against ``robot`` (frame names, sizes) and pack the rows."""

    @abstractmethod
    def errors(self, robot: Robot, q: FloatArray) -> dict[str, float]:
        """The achieved errors at q, recomputed with NumPy (the result's re-check)."""

    def met(self, errors: dict[str, float], tol: float, rotation_tol: float) -> bool:
        """True if ``errors`` meet the tolerances (objectives are always met)."""
        return True

    def retarget(self, robot: Robot, target: Any) -> FloatArray:
        """Take a new target (for tracking) and return its packed floats; tasks without a
        target refuse."""
        raise KinoptError(f"task {self.name!r} has no target to set")

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.name!r})"
