"""Inverse kinematics: one problem, one compiled driver, one solver for every model.

- :mod:`~kinopt.ik.problem`: :func:`build_ik` / :class:`IKProblem`, the inspectable residual.
- :mod:`~kinopt.ik.driver`: the compiled restart driver, its parameter records and the one
  classifier of outcomes into :class:`~kinopt.Status`.
- :mod:`~kinopt.ik.kernels`: the driver specialized per model kind (solve, batch, seed table).
- :mod:`~kinopt.ik.solver`: :class:`IKSolver`, :func:`solve_ik`, :func:`solve_ik_batch`.
- :mod:`~kinopt.ik.result`: :class:`IKResult`, :class:`BatchResult`.
- :mod:`~kinopt.ik.stack`: task stacks with strict priorities on a whole robot (compiled).
- :mod:`~kinopt.ik.task_solver`: :class:`TaskSolver`, :func:`solve_tasks`, :class:`TaskResult`.
"""

from kinopt.ik.problem import IKProblem, build_ik
from kinopt.ik.result import BatchResult, IKResult
from kinopt.ik.solver import IKSolver, Method, solve_ik, solve_ik_batch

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
