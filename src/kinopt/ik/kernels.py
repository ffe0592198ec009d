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
from numba import njit

from kinopt._validate import FloatArray
from kinopt.ik.driver import (
    BAD_TARGET,
    Bounds,
    Outcome,
    SolveParams,
    Thresholds,
    drive,
)
from kinopt.ik.seeds import SeedTable
from kinopt.models.planar import (
    planar_errors,
    planar_fk,
    planar_min_error,
    planar_objective,
    planar_residual,
)
from kinopt.models.serial import (
    _rigid_defect,
    chain_errors,
    chain_objective,
    chain_residual,
    serial_fk,
)
from kinopt.pose import pose_features

__all__ = ["FAMILIES", "BatchOut", "KernelFamily"]


class BatchOut(NamedTuple):
    """Per-target output arrays of a batch kernel (row i: target i)."""

    q: FloatArray
    position_error: FloatArray
    rotation_error: FloatArray
    nit: np.ndarray
    attempts: np.ndarray
    status: np.ndarray


@njit(cache=True)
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


@njit(cache=True)
def _bad_target(q0: FloatArray) -> Outcome:
    return Outcome(q0.copy(), np.inf, np.inf, np.inf, np.inf, 0, 0, 0, 0, BAD_TARGET, 0.0)


@njit(cache=True)
def _store(out: BatchOut, i: int, o: Outcome) -> None:
    out.q[i] = o.q
    out.position_error[i] = o.position_error
    out.rotation_error[i] = o.rotation_error
    out.nit[i] = o.nit
    out.attempts[i] = o.attempts
    out.status[i] = o.status_code


# --- planar arms: data = (lengths,), target (2,) ----------------------------------------------


@njit(cache=True)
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
        planar_residual, planar_objective, planar_errors, args, 2, q0, target, bounds, th,
        params, table, history,
    )  # fmt: skip


@njit(cache=True)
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


@njit(cache=True, nogil=True)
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


@njit(cache=True)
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


@njit(cache=True)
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
    if _rigid_defect(target) > 1e-9:
        return _bad_target(q0)
    n = q0.shape[0]
    args = (frames, types, target, weight, m, np.empty((4, 4)), np.empty((6, n)))
    features = np.empty(12 if m == 6 else 3)
    pose_features(target, weight, m, features)
    return drive(
        chain_residual, chain_objective, chain_errors, args, m, q0, features, bounds,
        thresholds, params, table, history,
    )  # fmt: skip


@njit(cache=True)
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


@njit(cache=True, nogil=True)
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


@njit(cache=True)
def chain_table(data: Any, configs: FloatArray, m: int) -> FloatArray:
    """(M, 12) or (M, 3) pose features (:func:`kinopt.pose.pose_features`) of configurations."""
    frames, types, weight, _m = data
    out = np.empty((configs.shape[0], 12 if m == 6 else 3))
    pose = np.empty((4, 4))
    for i in range(configs.shape[0]):
        serial_fk(frames, types, configs[i], pose)
        pose_features(pose, weight, m, out[i])
    return out


def chain_args(data: Any, target: FloatArray, n: int) -> tuple[Any, ...]:
    """The residual's args for one (4, 4) target (for inspection from Python)."""
    frames, types, weight, m = data
    return (frames, types, target, weight, m, np.empty((4, 4)), np.empty((6, n)))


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
}  # fmt: skip
