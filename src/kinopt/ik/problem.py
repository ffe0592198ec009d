r"""An inspectable IK problem: :func:`~kinopt.build_ik` turns (model, target, options) into the
exact residual the solvers minimize, so it can be evaluated and tested on its own.

.. math:: \min_q \tfrac12 \|r(q)\|^2, \qquad \nabla = J_r(q)^T r(q),

with r the model's residual for the target kind (planar: F(q) - p [m]; pose:
(p - p_t, w log(R R_t^T)) [m]; position: p - p_t [m]).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from kinopt._validate import FloatArray
from kinopt.ik.result import IKResult
from kinopt.models.protocol import KinematicModel, TargetKind

if TYPE_CHECKING:
    from kinopt.ik.solver import IKSolver

__all__ = ["IKProblem"]


@dataclass(frozen=True)
class IKProblem:
    """One IK problem: a solver (model and options) and one target, in kernel form.

    Attributes:
        solver: the :class:`~kinopt.IKSolver` that solves it (its options, thresholds).
        target: the target as the kernels take it ((2,) position or (4, 4) pose).
        args: the tuple the compiled residual / objective / errors kernels take.
        min_error: lower bound on any reachable position error [m] (planar arms: the
            distance to the workspace annulus; 0 where unknown).
    """

    solver: IKSolver
    target: FloatArray
    args: tuple[Any, ...]
    min_error: float

    @property
    def model(self) -> KinematicModel:
        """The model."""
        return self.solver.model

    @property
    def kind(self) -> TargetKind:
        """The target kind (name, residual rows m, shapes)."""
        return self.solver.kind

    @property
    def m(self) -> int:
        """Number of residual rows (the target's, then any clearance rows)."""
        return self.solver.residual_rows

    @property
    def wrap(self) -> np.ndarray:
        """(n,) bool: joints whose solutions are wrapped into [-pi, pi)."""
        return self.model.wrap

    @property
    def tol(self) -> float:
        """Position threshold of success [m]."""
        return self.solver.tol

    @property
    def rotation_tol(self) -> float:
        """Rotation threshold of success [rad]."""
        return self.solver.rotation_tol

    def value(self, q: Any) -> float:
        """f(q) = 1/2 ||r(q)||^2 [m^2]."""
        g = np.empty(self.model.n)
        return float(self.solver.family.objective(self.model.check_q(q), self.args, g))

    def gradient(self, q: Any) -> FloatArray:
        """(n,) grad f(q) = J(q)' r(q) [m^2/rad]."""
        g = np.empty(self.model.n)
        self.solver.family.objective(self.model.check_q(q), self.args, g)
        return g

    def residual(self, q: Any) -> tuple[FloatArray, FloatArray]:
        """(r (m,), J (m, n)): the residual [m] and its Jacobian [m/rad]."""
        r = np.empty(self.m)
        jac = np.empty((self.m, self.model.n))
        self.solver.family.residual(self.model.check_q(q), self.args, r, jac)
        return r, jac

    def errors(self, q: Any) -> tuple[float, float]:
        """(position error [m], rotation error [rad]) at q, as success is judged."""
        r, _jac = self.residual(q)
        pos, rot = self.solver.family.errors(r, self.args)
        return float(pos), float(rot)

    def solve(self, q0: Any = None) -> IKResult:
        """Solve it (the solver's options) from q0."""
        return self.solver.solve(self.target, q0)
