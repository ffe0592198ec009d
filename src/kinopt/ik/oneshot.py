"""One-call IK: :func:`solve_ik`, :func:`solve_ik_batch` and :func:`build_ik`, each on the
:class:`~kinopt.IKSolver` of (model, options), built on the first call and kept
(:func:`cached_solver`)."""

from __future__ import annotations

import weakref
from typing import Any

from kinopt.errors import KinoptError
from kinopt.ik.problem import IKProblem
from kinopt.ik.result import BatchResult, IKResult
from kinopt.ik.solver import ROBOT_HINT, IKSolver
from kinopt.models.protocol import KinematicModel
from kinopt.models.robot import Robot

__all__ = ["build_ik", "cached_solver", "solve_ik", "solve_ik_batch"]


_solvers: weakref.WeakKeyDictionary[Any, dict[Any, IKSolver]]
_solvers = weakref.WeakKeyDictionary()
_SOLVERS_PER_MODEL = 16


def cached_solver(model: KinematicModel, options: dict[str, Any]) -> IKSolver:
    """The IKSolver of (model, options), built on first use and kept while the model lives
    (the last 16 option sets per model), so the one-call conveniences cost one solve."""
    try:
        key = tuple(sorted(options.items()))
        hash(key)
    except TypeError:  # an unhashable option value: build afresh
        return IKSolver(model, **options)
    try:
        per_model = _solvers.setdefault(model, {})
    except TypeError:  # a model that cannot be weakly referenced
        return IKSolver(model, **options)
    solver = per_model.get(key)
    if solver is None:
        solver = IKSolver(model, **options)
        if len(per_model) >= _SOLVERS_PER_MODEL:
            per_model.pop(next(iter(per_model)))
        per_model[key] = solver
    return solver


def solve_ik(
    model: KinematicModel,
    target: Any,
    *,
    q0: Any = None,
    all_solutions: bool = False,
    **options: Any,
) -> IKResult:
    """Solve inverse kinematics once: ``IKSolver(model, **options).solve(target, q0)``.

    Args:
        model: a :class:`~kinopt.PlanarArm` or a :class:`~kinopt.SerialChain` (a whole
            :class:`~kinopt.Robot`: :class:`~kinopt.TaskSolver`, :func:`~kinopt.solve_tasks`).
        target: planar arm: (2,) position [m]. Serial chain: a 4x4 homogeneous pose in the
            base frame (build one with :func:`kinopt.pose`), or a (3,) position with
            ``orientation=None``.
        q0: (n,) start inside the joint limits; default: zeros for a planar arm, the middle
            of the limits for a chain.
        all_solutions: run ``restarts + 1`` (default 30) single attempts and return the
            distinct solutions found in ``solutions``, nearest to q0 first.
        options: those of :class:`IKSolver` (method, orientation, orientation_weight, tol,
            rotation_tol, time_budget, restarts, seed, max_iter, ...).

    The solver of (model, options) is built on the first call and reused (see
    :func:`cached_solver`); holding an :class:`IKSolver` yourself skips that lookup.

    Example:
        >>> import kinopt
        >>> arm = kinopt.PlanarArm([3, 2, 1, 1])
        >>> res = kinopt.solve_ik(arm, target=[0, 0], q0=[0.3, 0.3, 0.3, 0.3], method="bfgs")
        >>> res.success, res.nit, bool(res.position_error < 1e-9)
        (True, 9, True)
        >>> kinopt.solve_ik(arm, target=[8, 0]).status.name
        'UNREACHABLE'
    """
    if isinstance(model, Robot):
        raise KinoptError(f"model: {ROBOT_HINT}")
    solver = cached_solver(model, options)
    if all_solutions:
        restarts = options.get("restarts")
        return solver.all_solutions(target, q0, **({} if restarts is None
                                                    else {"restarts": restarts}))  # fmt: skip
    return solver.solve(target, q0)


def solve_ik_batch(
    model: KinematicModel,
    targets: Any,
    *,
    q0: Any = None,
    chunk_size: int = 8192,
    progress: bool | None = None,
    **options: Any,
) -> BatchResult:
    """Solve IK for N targets at once, in parallel over all cores:
    ``IKSolver(model, **options).solve_batch(targets, q0)`` (same defaults as solve_ik).

    Example:
        >>> import numpy as np, kinopt
        >>> arm = kinopt.PlanarArm([1.0, 1.0])
        >>> out = kinopt.solve_ik_batch(arm, [[1.0, 1.0], [0.5, -0.5], [3.0, 0.0]])
        >>> out.success.tolist(), out.statuses[2].name
        ([True, True, False], 'UNREACHABLE')
    """
    solver = cached_solver(model, options)
    return solver.solve_batch(targets, q0, chunk_size=chunk_size, progress=progress)


def build_ik(model: KinematicModel, target: Any, **options: Any) -> IKProblem:
    """Build the IK problem for ``model`` and ``target`` (options: as :class:`~kinopt.IKSolver`).

    Example:
        >>> import kinopt
        >>> problem = kinopt.build_ik(kinopt.PlanarArm([1.0, 1.0]), [1.0, 1.0])
        >>> r, jac = problem.residual([0.0, 0.0])
        >>> r.tolist(), jac.shape
        ([1.0, -1.0], (2, 2))
    """
    return IKSolver(model, **options).build(target)
