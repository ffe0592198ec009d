"""The driver specialized for each model's compiled residual: one solve, one batch loop
(GIL released, run by threads) and one seed-table builder per kernel family, registered in
:data:`FAMILIES`.

A model names its family in :attr:`~kinopt.models.protocol.TargetKind.kernel`; adding a
model kind means writing its residual / objective / errors kernels in ``models/`` and three
short entry points here (Numba caches a kernel only when the residual it inlines is a
global of a top-level function, never an argument). Every entry point takes the same
records (:mod:`kinopt.ik.driver`) and returns a plain tuple in :class:`Outcome` order, which
crosses into Python faster than the named tuple itself.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, NamedTuple

import numpy as np

from kinopt._intrinsics import monotonic_ns, static
from kinopt._jit import kernel
from kinopt._validate import FloatArray
from kinopt.collision.chain_rows import chain_clearance_constraints, chain_clearance_rows
from kinopt.collision.planar_bodies import planar_clearance_constraints, planar_clearance_rows
from kinopt.ik.driver import (
    Bounds,
    Outcome,
    RestartParams,
    SolveParams,
    Thresholds,
    budget_spent,
    drive,
    refused,
)
from kinopt.ik.repair import clearance_repair, no_repair
from kinopt.ik.seeds import SeedTable
from kinopt.models.chain_residual import (
    ChainTarget,
    chain_errors,
    chain_objective,
    chain_residual,
    chain_target,
)
from kinopt.models.planar import (
    planar_errors,
    planar_fk,
    planar_min_error,
    planar_objective,
    planar_residual,
)
from kinopt.models.serial import (
    rigid_defect,
    serial_fk,
)
from kinopt.optimize._dense import half_sq_norm_and_gradient
from kinopt.pose import pose_features
from kinopt.status import (
    BAD_START_COLLISION,
    BAD_TARGET,
    CODE_CONVERGED,
    CODE_IN_COLLISION,
    CODE_LOCAL_MINIMUM,
)

__all__ = ["FAMILIES", "BatchOut", "KernelFamily"]


class BatchOut(NamedTuple):
    """Per-target output arrays of a batch kernel (row i: target i)."""

    q: FloatArray
    position_error: FloatArray
    rotation_error: FloatArray
    nit: np.ndarray
    attempts: np.ndarray
    status: np.ndarray


@kernel
def _flat(o: Outcome) -> Any:
    return (
        o.q,
        o.f,
        o.grad_norm,
        o.position_error,
        o.rotation_error,
        o.nit,
        o.nfev,
        o.attempts,
        o.optimizer_code,
        o.status_code,
        o.min_error,
    )


@kernel
def _bad_target(q0: FloatArray) -> Outcome:
    return refused(q0, BAD_TARGET)


@kernel
def _store(out: BatchOut, i: int, o: Outcome) -> None:
    out.q[i] = o.q
    out.position_error[i] = o.position_error
    out.rotation_error[i] = o.rotation_error
    out.nit[i] = o.nit
    out.attempts[i] = o.attempts
    out.status[i] = o.status_code


# --- planar arms: data = (lengths,), target (2,) ----------------------------------------------


@kernel
def _planar(
    data: Any,
    target: FloatArray,
    q0: FloatArray,
    bounds: Bounds,
    thresholds: Thresholds,
    params: SolveParams,
    table: SeedTable,
    history: FloatArray,
) -> Outcome:
    lengths = data[0]
    if not (np.isfinite(target[0]) and np.isfinite(target[1])):
        return _bad_target(q0)
    gap = planar_min_error(lengths, target)
    th = Thresholds(
        thresholds.tol,
        thresholds.rotation_tol,
        max(thresholds.accept, gap + thresholds.tol),
        thresholds.polish,
        gap,
    )
    args = (lengths, target)
    return drive(
        static(planar_residual), static(planar_objective), static(planar_errors), static(no_repair),
        args, 2, q0, target,
        bounds, th, params, table, history,
    )  # fmt: skip


@kernel
def planar_solve(
    data: Any,
    target: FloatArray,
    q0: FloatArray,
    bounds: Bounds,
    thresholds: Thresholds,
    params: SolveParams,
    table: SeedTable,
    history: FloatArray,
) -> Any:
    """Solve one planar position target; returns the :class:`Outcome` fields as a tuple."""
    return _flat(_planar(data, target, q0, bounds, thresholds, params, table, history))


@kernel(nogil=True)
def planar_batch(
    data: Any,
    targets: FloatArray,
    q0s: FloatArray,
    bounds: Bounds,
    thresholds: Thresholds,
    params: SolveParams,
    table: SeedTable,
    rows: int,
    out: BatchOut,
) -> None:
    """Solve targets (N, 2) from starts (N, n) into ``out``; ``rows``: history rows per solve.

    Releases the GIL, so threads solve disjoint slices of a batch at once.
    """
    n = q0s.shape[1]
    for i in range(targets.shape[0]):
        history = np.empty((rows, 5 + n))
        _store(
            out, i, _planar(data, targets[i], q0s[i], bounds, thresholds, params, table, history)
        )


@kernel
def planar_table(data: Any, configs: FloatArray, m: int) -> FloatArray:
    """(M, 2) tip positions of the configurations (M, n): the planar seed-table features."""
    out = np.empty((configs.shape[0], 2))
    for i in range(configs.shape[0]):
        planar_fk(data[0], configs[i], out[i])
    return out


def planar_args(data: Any, target: FloatArray, n: int) -> tuple[Any, ...]:
    """The residual's args for one (2,) target (for inspection from Python)."""
    return (data[0], target)


# --- serial chains: data = (frames, types, weight, m), target (4, 4) ------------------------


@kernel
def _chain(
    data: Any,
    target: FloatArray,
    q0: FloatArray,
    bounds: Bounds,
    thresholds: Thresholds,
    params: SolveParams,
    table: SeedTable,
    history: FloatArray,
) -> Outcome:
    frames, types, weight, m = data
    if rigid_defect(target) > 1e-9:
        return _bad_target(q0)
    args = chain_target(frames, types, target, weight, m)
    features = np.empty(12 if m == 6 else 3)
    pose_features(target, weight, m, features)
    return drive(
        static(chain_residual), static(chain_objective), static(chain_errors), static(no_repair),
        args, m, q0, features,
        bounds, thresholds, params, table, history,
    )  # fmt: skip


@kernel
def chain_solve(
    data: Any,
    target: FloatArray,
    q0: FloatArray,
    bounds: Bounds,
    thresholds: Thresholds,
    params: SolveParams,
    table: SeedTable,
    history: FloatArray,
) -> Any:
    """Solve one (4, 4) pose (or position) target; returns the :class:`Outcome` fields."""
    return _flat(_chain(data, target, q0, bounds, thresholds, params, table, history))


@kernel(nogil=True)
def chain_batch(
    data: Any,
    targets: FloatArray,
    q0s: FloatArray,
    bounds: Bounds,
    thresholds: Thresholds,
    params: SolveParams,
    table: SeedTable,
    rows: int,
    out: BatchOut,
) -> None:
    """Solve targets (N, 4, 4) from starts (N, n) into ``out``; ``rows``: history rows.

    Releases the GIL, so threads solve disjoint slices of a batch at once.
    """
    n = q0s.shape[1]
    for i in range(targets.shape[0]):
        history = np.empty((rows, 5 + n))
        _store(out, i, _chain(data, targets[i], q0s[i], bounds, thresholds, params, table, history))


@kernel
def chain_table(data: Any, configs: FloatArray, m: int) -> FloatArray:
    """(M, 12) or (M, 3) pose features (:func:`kinopt.pose.pose_features`) of configurations."""
    frames, types, weight, _m = data
    out = np.empty((configs.shape[0], 12 if m == 6 else 3))
    pose = np.empty((4, 4))
    for i in range(configs.shape[0]):
        serial_fk(frames, types, configs[i], pose)
        pose_features(pose, weight, m, out[i])
    return out


def chain_args(data: Any, target: FloatArray, n: int) -> ChainTarget:
    """The residual's args for one (4, 4) target (for inspection from Python)."""
    frames, types, weight, m = data
    return ChainTarget(frames=frames, types=types, target=target, weight=weight, m=m,
                       pose=np.empty((4, 4)), frame_jacobian=np.empty((6, n)))


# --- with collision avoidance: the target rows, then the clearance rows ---------------------
# (kinopt.collision.bodies). data = (the model's data..., coll, rows); a solve whose target
# is met but whose returned q is closer than the margin is IN_COLLISION.
#
# Target rows first: a solve with restarts first makes up to ``restart.pose_first`` attempts
# on the target rows alone (the plain solve, several times cheaper an iteration: no
# clearance rows, whose iterates pass through obstacles and the robot itself). Where that
# converges to a q at least the margin clear of everything, q is the collision solve's
# answer too (its clearance rows are zero where q is m' = margin + buffer clear, and only
# f is scored again where it is nearer); otherwise the collision solve starts from that q
# (on the target, only the clearance left to gain), or from q0 where the target rows did
# not converge. The target rows' attempts count among the solve's. Among 20
# random spheres this answers about 82 % of Panda targets from random starts
# (benchmarks/RESULTS.md).


@kernel
def _start_in_collision(q0: FloatArray) -> Outcome:
    return refused(q0, BAD_START_COLLISION)


@kernel(inline="always")
def _pose_first_params(params: SolveParams) -> SolveParams:
    """The records of the target rows' attempts: at most ``pose_first`` of them, and one
    fewer than the solve's (max_attempts > 1), so that the collision solve has one."""
    r = params.restart
    restart = RestartParams(min(r.pose_first, r.max_attempts - 1), r.time_budget_ns, r.seed,
                            r.table_seeds, 0)  # fmt: skip
    return SolveParams(params.first, params.lm, params.polish, params.bfgs,
                       restart)  # fmt: skip


@kernel(inline="always")
def _after_pose_first(params: SolveParams, first: Outcome, began_ns: int) -> SolveParams:
    """The collision solve's records after the target rows' attempts: their count comes
    off the solve's attempts and the time they took off its budget (at least 1 ns is
    left, so that one attempt still runs)."""
    r = params.restart
    time_budget = r.time_budget_ns
    if time_budget > 0:
        time_budget = max(1, time_budget - (monotonic_ns() - began_ns))
    restart = RestartParams(r.max_attempts - first.attempts, time_budget, r.seed, r.table_seeds, 0)
    return SolveParams(params.first, params.lm, params.polish, params.bfgs,
                       restart)  # fmt: skip


@kernel(inline="always")
def _rescored(residual: Any, args: Any, rows: int, o: Outcome) -> Outcome:
    """o with f and the gradient's norm of the collision residual at o.q (a target-rows
    solution closer than m' but at least the margin clear: its hinges are nonzero)."""
    n = o.q.shape[0]
    r = np.empty(rows)
    jac = np.empty((rows, n))
    residual(o.q, args, r, jac)
    g = np.empty(n)
    f = half_sq_norm_and_gradient(r, jac, g)
    return Outcome(
        q=o.q, f=f, grad_norm=np.sqrt(np.sum(g * g)), position_error=o.position_error,
        rotation_error=o.rotation_error, nit=o.nit, nfev=o.nfev, attempts=o.attempts,
        optimizer_code=o.optimizer_code, status_code=o.status_code, min_error=o.min_error,
    )  # fmt: skip


@kernel(inline="always")
def _with_pose_first(o: Outcome, first: Outcome) -> Outcome:
    """o, counting the target rows' attempts and evaluations before it."""
    return Outcome(
        q=o.q, f=o.f, grad_norm=o.grad_norm, position_error=o.position_error,
        rotation_error=o.rotation_error, nit=o.nit, nfev=o.nfev + first.nfev,
        attempts=o.attempts + first.attempts, optimizer_code=o.optimizer_code,
        status_code=o.status_code, min_error=o.min_error,
    )  # fmt: skip


@kernel(inline="always")
def _clear_solve(
    plain_residual: Any, plain_objective: Any, plain_errors: Any, nearest: Any,
    residual: Any, objective: Any, errors: Any, repair: Any, args: Any, m: int,
    floats: FloatArray, q0: FloatArray, features: FloatArray, bounds: Bounds,
    thresholds: Thresholds, params: SolveParams, table: SeedTable, history: FloatArray,
) -> Outcome:  # fmt: skip
    """A collision solve (the comment above): args = (the target rows' args, coll, rows),
    m target rows, floats = (margin, m') of coll; ``nearest(q, args, r, jac)`` fills the
    clearance rows and returns the smallest distance [m]."""
    rows = args[2]
    r = np.empty(rows)
    jac = np.empty((rows, q0.shape[0]))
    if nearest(q0, args, r, jac) < 0.0:
        return _start_in_collision(q0)
    began = monotonic_ns()
    start = q0.copy()
    first = Outcome(q=q0.copy(), f=0.0, grad_norm=0.0, position_error=0.0, rotation_error=0.0,
                    nit=0, nfev=0, attempts=0, optimizer_code=0, status_code=0,
                    min_error=0.0)  # fmt: skip
    if params.restart.pose_first > 0 and params.restart.max_attempts > 1:
        first = drive(
            static(plain_residual), static(plain_objective), static(plain_errors),
            static(no_repair), args[0], m, q0, features,
            bounds, thresholds, _pose_first_params(params), table, history,
        )  # fmt: skip
        if first.status_code == CODE_CONVERGED:
            d = nearest(first.q, args, r, jac)
            if d >= floats[1]:
                return first  # (every clearance row zero: the collision solve's answer)
            if d >= floats[0]:
                return _rescored(residual, args, m + rows, first)
            start = first.q
        params = _after_pose_first(params, first, began)
    o = drive(
        static(residual), static(objective), static(errors), static(repair), args, m + rows,
        start, features, bounds,
        thresholds, params, table, history,
    )  # fmt: skip
    o = _collision_status(o, nearest(o.q, args, r, jac), floats[0],
                          params.restart.max_attempts)  # fmt: skip
    return _with_pose_first(o, first)


@kernel
def _collision_status(o: Outcome, nearest: float, margin: float, max_attempts: int) -> Outcome:
    """IN_COLLISION for an outcome that meets the target (or stopped) closer than the margin
    after every attempt; TIME_BUDGET where the clock ended the search first
    (:func:`~kinopt.ik.driver.budget_spent`)."""
    code = o.status_code
    if (code == CODE_CONVERGED or code == CODE_LOCAL_MINIMUM) and nearest < margin:
        code = budget_spent(CODE_IN_COLLISION, o.attempts, max_attempts)
    return Outcome(
        q=o.q, f=o.f, grad_norm=o.grad_norm, position_error=o.position_error,
        rotation_error=o.rotation_error, nit=o.nit, nfev=o.nfev, attempts=o.attempts,
        optimizer_code=o.optimizer_code, status_code=code, min_error=o.min_error,
    )  # fmt: skip


@kernel
def planar_collision_residual(q: FloatArray, args: Any, r: FloatArray, jac: FloatArray) -> None:
    """Tip rows F(q) - p (2) then the clearance rows; args = ((lengths, target), coll)."""
    base, coll = args[0], args[1]
    planar_residual(q, base, r[:2], jac[:2])
    planar_clearance_rows(base[0], q, coll, r[2:], jac[2:])


@kernel
def _planar_nearest(q: FloatArray, args: Any, r: FloatArray, jac: FloatArray) -> float:
    """The clearance rows at q into r, jac; the smallest distance [m]."""
    return planar_clearance_rows(args[0][0], q, args[1], r, jac)


@kernel
def planar_collision_objective(q: FloatArray, args: Any, g: FloatArray) -> float:
    """1/2 ||r||^2 of :func:`planar_collision_residual` and its gradient into g."""
    rows = 2 + args[2]
    r = np.empty(rows)
    jac = np.empty((rows, q.shape[0]))
    planar_collision_residual(q, args, r, jac)
    return half_sq_norm_and_gradient(r, jac, g)


@kernel
def planar_collision_errors(r: FloatArray, args: Any) -> tuple[float, float]:
    """The target's errors, from the first two rows."""
    return planar_errors(r[:2], args[0])


@kernel
def _planar_constraints(
    q: FloatArray, cargs: Any, band: float, a: FloatArray, b: FloatArray
) -> tuple[int, float]:
    return planar_clearance_constraints(cargs[0], q, cargs[1], band, False, a, b)


@kernel
def planar_repair(
    q: FloatArray, args: Any, lower: FloatArray, upper: FloatArray, accept: float
) -> bool:
    """:func:`kinopt.ik.repair.clearance_repair` of a planar collision solve."""
    base, coll, _rows = args
    cap = q.shape[0] * coll.obstacles.shape[0] + coll.pairs.shape[0]
    return clearance_repair(
        planar_residual, _planar_constraints, base, (base[0], coll), 2, cap, q, lower, upper,
        accept, coll.floats[0],
    )  # fmt: skip


@kernel
def _planar_collision(
    data: Any, target: FloatArray, q0: FloatArray, bounds: Bounds, thresholds: Thresholds,
    params: SolveParams, table: SeedTable, history: FloatArray,
) -> Outcome:  # fmt: skip
    lengths, coll, rows = data
    if not (np.isfinite(target[0]) and np.isfinite(target[1])):
        return _bad_target(q0)
    gap = planar_min_error(lengths, target)
    th = Thresholds(
        thresholds.tol, thresholds.rotation_tol, max(thresholds.accept, gap + thresholds.tol),
        thresholds.polish, gap,
    )  # fmt: skip
    args = ((lengths, target), coll, rows)
    return _clear_solve(
        planar_residual, planar_objective, planar_errors, _planar_nearest,
        planar_collision_residual, planar_collision_objective, planar_collision_errors,
        planar_repair, args, 2, coll.floats, q0, target, bounds, th, params, table, history,
    )  # fmt: skip


@kernel
def planar_collision_solve(
    data: Any, target: FloatArray, q0: FloatArray, bounds: Bounds, thresholds: Thresholds,
    params: SolveParams, table: SeedTable, history: FloatArray,
) -> Any:  # fmt: skip
    """Solve one planar target clear of the scene; the :class:`Outcome` fields as a tuple."""
    return _flat(_planar_collision(data, target, q0, bounds, thresholds, params, table, history))


@kernel(nogil=True)
def planar_collision_batch(
    data: Any, targets: FloatArray, q0s: FloatArray, bounds: Bounds, thresholds: Thresholds,
    params: SolveParams, table: SeedTable, rows: int, out: BatchOut,
) -> None:  # fmt: skip
    """As :func:`planar_batch`, clear of the scene."""
    n = q0s.shape[1]
    for i in range(targets.shape[0]):
        history = np.empty((rows, 5 + n))
        _store(out, i, _planar_collision(
            data, targets[i], q0s[i], bounds, thresholds, params, table, history
        ))  # fmt: skip


@kernel
def planar_collision_table(data: Any, configs: FloatArray, m: int) -> FloatArray:
    """The planar seed-table features (the bodies do not change them)."""
    return planar_table((data[0],), configs, m)


def planar_collision_args(data: Any, target: FloatArray, n: int) -> tuple[Any, ...]:
    """The residual's args for one target (for inspection from Python)."""
    return ((data[0], target), data[1], data[2])


@kernel
def chain_collision_residual(q: FloatArray, args: Any, r: FloatArray, jac: FloatArray) -> None:
    """Pose rows (m) then the clearance rows; args = (chain args, coll, rows)."""
    base, coll = args[0], args[1]
    m = base.m
    chain_residual(q, base, r[:m], jac[:m])
    chain_clearance_rows(base.frames, base.types, q, coll, r[m:], jac[m:])


@kernel
def _chain_nearest(q: FloatArray, args: Any, r: FloatArray, jac: FloatArray) -> float:
    """The clearance rows at q into r, jac; the smallest distance [m]."""
    return chain_clearance_rows(args[0].frames, args[0].types, q, args[1], r, jac)


@kernel
def chain_collision_objective(q: FloatArray, args: Any, g: FloatArray) -> float:
    """1/2 ||r||^2 of :func:`chain_collision_residual` and its gradient into g."""
    rows = args[0].m + args[2]
    r = np.empty(rows)
    jac = np.empty((rows, q.shape[0]))
    chain_collision_residual(q, args, r, jac)
    return half_sq_norm_and_gradient(r, jac, g)


@kernel
def chain_collision_errors(r: FloatArray, args: Any) -> tuple[float, float]:
    """The target's errors, from the first m rows."""
    return chain_errors(r[: args[0].m], args[0])


@kernel
def _chain_constraints(
    q: FloatArray, cargs: Any, band: float, a: FloatArray, b: FloatArray
) -> tuple[int, float]:
    return chain_clearance_constraints(cargs[0], cargs[1], q, cargs[2], band, False, a, b)


@kernel
def chain_repair(
    q: FloatArray, args: Any, lower: FloatArray, upper: FloatArray, accept: float
) -> bool:
    """:func:`kinopt.ik.repair.clearance_repair` of a chain collision solve."""
    base, coll, _rows = args
    cap = coll.moving.shape[0] * coll.obstacles.shape[0] + coll.pairs.shape[0]
    return clearance_repair(
        chain_residual, _chain_constraints, base, (base.frames, base.types, coll), base.m, cap, q,
        lower, upper, accept, coll.floats[0],
    )  # fmt: skip


@kernel
def _chain_collision(
    data: Any, target: FloatArray, q0: FloatArray, bounds: Bounds, thresholds: Thresholds,
    params: SolveParams, table: SeedTable, history: FloatArray,
) -> Outcome:  # fmt: skip
    frames, types, weight, m, coll, rows = data
    if rigid_defect(target) > 1e-9:
        return _bad_target(q0)
    base = chain_target(frames, types, target, weight, m)
    args = (base, coll, rows)
    features = np.empty(12 if m == 6 else 3)
    pose_features(target, weight, m, features)
    return _clear_solve(
        chain_residual, chain_objective, chain_errors, _chain_nearest,
        chain_collision_residual, chain_collision_objective, chain_collision_errors,
        chain_repair, args, m, coll.floats, q0, features, bounds, thresholds, params, table,
        history,
    )  # fmt: skip


@kernel
def chain_collision_solve(
    data: Any, target: FloatArray, q0: FloatArray, bounds: Bounds, thresholds: Thresholds,
    params: SolveParams, table: SeedTable, history: FloatArray,
) -> Any:  # fmt: skip
    """Solve one pose (or position) target clear of the scene; the :class:`Outcome` fields."""
    return _flat(_chain_collision(data, target, q0, bounds, thresholds, params, table, history))


@kernel(nogil=True)
def chain_collision_batch(
    data: Any, targets: FloatArray, q0s: FloatArray, bounds: Bounds, thresholds: Thresholds,
    params: SolveParams, table: SeedTable, rows: int, out: BatchOut,
) -> None:  # fmt: skip
    """As :func:`chain_batch`, clear of the scene."""
    n = q0s.shape[1]
    for i in range(targets.shape[0]):
        history = np.empty((rows, 5 + n))
        _store(out, i, _chain_collision(
            data, targets[i], q0s[i], bounds, thresholds, params, table, history
        ))  # fmt: skip


@kernel
def chain_collision_table(data: Any, configs: FloatArray, m: int) -> FloatArray:
    """The chain seed-table features (the bodies do not change them)."""
    return chain_table(data[:4], configs, m)


def chain_collision_args(data: Any, target: FloatArray, n: int) -> tuple[Any, ...]:
    """The residual's args for one target (for inspection from Python)."""
    return (chain_args(data[:4], target, n), data[4], data[5])


class KernelFamily(NamedTuple):
    """The compiled entry points of one model kind's residual."""

    solve: Callable[..., Any]
    batch: Callable[..., None]
    table: Callable[..., FloatArray]
    residual: Callable[..., None]
    objective: Callable[..., float]
    errors: Callable[..., tuple[float, float]]
    args: Callable[..., tuple[Any, ...]]
    min_error: Callable[..., float]


FAMILIES = {
    "planar": KernelFamily(
        planar_solve, planar_batch, planar_table, planar_residual, planar_objective,
        planar_errors, planar_args, lambda data, target: planar_min_error(data[0], target),
    ),
    "chain": KernelFamily(
        chain_solve, chain_batch, chain_table, chain_residual, chain_objective, chain_errors,
        chain_args, lambda data, target: 0.0,
    ),
    "planar+collision": KernelFamily(
        planar_collision_solve, planar_collision_batch, planar_collision_table,
        planar_collision_residual, planar_collision_objective, planar_collision_errors,
        planar_collision_args, lambda data, target: planar_min_error(data[0], target),
    ),
    "chain+collision": KernelFamily(
        chain_collision_solve, chain_collision_batch, chain_collision_table,
        chain_collision_residual, chain_collision_objective, chain_collision_errors,
        chain_collision_args, lambda data, target: 0.0,
    ),
}  # fmt: skip
