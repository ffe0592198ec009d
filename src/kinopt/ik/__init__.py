"""Inverse kinematics: one problem, one compiled driver, one solver for every model.

- :mod:`~kinopt.ik.problem`: :class:`IKProblem`, the inspectable residual (:func:`build_ik`).
- :mod:`~kinopt.ik.driver`: the compiled restart driver, its parameter records and the one
  classifier of outcomes into :class:`~kinopt.Status`.
- :mod:`~kinopt.ik.kernels`: the driver specialized per model kind (solve, batch, seed table).
- :mod:`~kinopt.ik.solver`: :class:`IKSolver`, built once, solved many times.
- :mod:`~kinopt.ik.oneshot`: :func:`solve_ik`, :func:`solve_ik_batch`, :func:`build_ik`.
- :mod:`~kinopt.ik.result`: :class:`IKResult`, :class:`BatchResult`.
- :mod:`~kinopt.ik.stack`: task stacks with strict priorities on a whole robot (compiled).
- :mod:`~kinopt.ik.task_solver`: :class:`TaskSolver`, :func:`solve_tasks`, :class:`TaskResult`.
"""

from kinopt.ik.oneshot import build_ik, solve_ik, solve_ik_batch
from kinopt.ik.problem import IKProblem
from kinopt.ik.result import BatchResult, IKResult
from kinopt.ik.solver import IKSolver, Method

__all__ = [
    "BatchResult",
    "IKProblem",
    "IKResult",
    "IKSolver",
    "Method",
    "build_ik",
    "solve_ik",
    "solve_ik_batch",
]
