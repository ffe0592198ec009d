"""Batched IK: many targets in one call, the compiled solve run in parallel over all cores.

Each target i is solved by the same compiled kernel as :func:`kinopt.solve_ik`, with its own
random stream (seed + i), so the results do not depend on the number of threads, on how the
targets are split into chunks, or on which machine (or Dask worker) solved them. A target that
fails never spoils the others: its row says why.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
from numba import njit, prange

from kinopt._validate import FloatArray, as_int, as_positive_float
from kinopt.errors import KinoptError
from kinopt.ik import (
    _DEFAULT_GTOL,
    _METHOD_CODES,
    _METHODS,
    _POLISH,
    planar_ik_kernel,
    spatial_ik_kernel,
)
from kinopt.models.planar import PlanarArm
from kinopt.models.serial import SerialChain, _rigid_defect
from kinopt.optimize.bfgs import BFGSOptions
from kinopt.optimize.lm import LMOptions
from kinopt.status import CODE_NON_FINITE, Status

__all__ = ["BatchResult", "solve_ik_batch"]

# Per-target status codes of a batch (the BatchResult.status strings are their names).
_CONVERGED, _LOCAL_MINIMUM, _UNREACHABLE, _LIMITS, _NON_FINITE = 0, 1, 2, 3, 4
_STATUS_NAMES = np.array(
    [
        s.name.lower()
        for s in (
            Status.CONVERGED,
            Status.LOCAL_MINIMUM,
            Status.UNREACHABLE,
            Status.LIMITS_VIOLATED,
            Status.NON_FINITE,
        )
    ]
)


@dataclass(frozen=True)
class BatchResult:
    """Per-target outcomes of :func:`solve_ik_batch`, as arrays (row i: target i).

    Attributes:
        q: (N, n) joint values; success: (N,) bool (re-checked like solve_ik's).
        status: (N,) status names ("converged", "local_minimum", "unreachable",
            "limits_violated", "non_finite").
        position_error: (N,) [m]; rotation_error: (N,) [rad] (0 for position-only/planar).
        nit: (N,) iterations of the returned attempt; attempts: (N,) solves run per target.
    """

    q: FloatArray
    success: np.ndarray
    status: np.ndarray
    position_error: FloatArray
    rotation_error: FloatArray
    nit: np.ndarray
    attempts: np.ndarray

    def __len__(self) -> int:
        return int(self.success.shape[0])

    @property
    def success_rate(self) -> float:
        """Fraction of targets solved."""
        return float(self.success.mean()) if len(self) else 0.0

    def as_dict(self) -> dict[str, np.ndarray]:
        """The arrays by name (for ``np.savez`` or a table)."""
        return {k: getattr(self, k) for k in self.__dataclass_fields__}

    @classmethod
    def concatenate(cls, parts: list[BatchResult]) -> BatchResult:
        """Join results of consecutive chunks, in order."""
        return cls(
            *(np.concatenate([getattr(p, k) for p in parts]) for k in cls.__dataclass_fields__)
        )


@njit(parallel=True, cache=True)
def _spatial_batch(
    origins: FloatArray,
    axes: FloatArray,
    types: np.ndarray,
    tip: FloatArray,
    targets: FloatArray,
    weight: float,
    m: int,
    q0s: FloatArray,
    lower: FloatArray,
    upper: FloatArray,
    wrap: np.ndarray,
    method: int,
    accept: float,
    stop: float,
    gtol: float,
    max_iter: int,
    restarts: int,
    seed: int,
    first: int,
    c1: float,
    c2: float,
    ls_max_eval: int,
    curvature_eps: float,
    initial_scaling: bool,
    tau: float,
    xtol: float,
    stall_window: int,
    stall_ratio: float,
    tol: float,
    rotation_tol: float,
    out_q: FloatArray,
    out_pos: FloatArray,
    out_rot: FloatArray,
    out_nit: np.ndarray,
    out_attempts: np.ndarray,
    out_code: np.ndarray,
) -> None:
    n = q0s.shape[1]
    for i in prange(targets.shape[0]):
        history = np.empty((max_iter + 1, 5 + n))
        q, f, _g, inside, nit, _nfev, code, attempts, pos, rot = spatial_ik_kernel(
            origins,
            axes,
            types,
            tip,
            targets[i],
            weight,
            m,
            q0s[i],
            lower,
            upper,
            wrap,
            method,
            accept,
            stop,
            gtol,
            max_iter,
            restarts,
            seed + first + i,
            c1,
            c2,
            ls_max_eval,
            curvature_eps,
            initial_scaling,
            tau,
            xtol,
            stall_window,
            stall_ratio,
            history,
        )
        if m == 3:
            rot = 0.0
        out_q[i] = q
        out_pos[i] = pos
        out_rot[i] = rot
        out_nit[i] = nit
        out_attempts[i] = attempts
        if not inside:
            out_code[i] = _LIMITS
        elif pos <= tol and rot <= rotation_tol:
            out_code[i] = _CONVERGED
        elif code == CODE_NON_FINITE or not np.isfinite(f):
            out_code[i] = _NON_FINITE
        else:
            out_code[i] = _LOCAL_MINIMUM


@njit(parallel=True, cache=True)
def _planar_batch(
    lengths: FloatArray,
    targets: FloatArray,
    q0s: FloatArray,
    lower: FloatArray,
    upper: FloatArray,
    wrap: np.ndarray,
    method: int,
    tol: float,
    stop: float,
    gtol: float,
    max_iter: int,
    restarts: int,
    seed: int,
    first: int,
    c1: float,
    c2: float,
    ls_max_eval: int,
    curvature_eps: float,
    initial_scaling: bool,
    tau: float,
    xtol: float,
    stall_window: int,
    stall_ratio: float,
    reach: float,
    min_reach: float,
    out_q: FloatArray,
    out_pos: FloatArray,
    out_nit: np.ndarray,
    out_attempts: np.ndarray,
    out_code: np.ndarray,
) -> None:
    n = q0s.shape[1]
    for i in prange(targets.shape[0]):
        history = np.empty((max_iter + 1, 5 + n))
        dist = np.sqrt(targets[i, 0] ** 2 + targets[i, 1] ** 2)
        min_error = max(0.0, dist - reach, min_reach - dist)
        q, f, _g, inside, nit, _nfev, code, attempts = planar_ik_kernel(
            lengths,
            targets[i],
            q0s[i],
            lower,
            upper,
            wrap,
            method,
            max(tol, min_error + tol),
            stop,
            gtol,
            max_iter,
            restarts,
            seed + first + i,
            c1,
            c2,
            ls_max_eval,
            curvature_eps,
            initial_scaling,
            tau,
            xtol,
            stall_window,
            stall_ratio,
            history,
        )
        err = np.sqrt(2.0 * f) if f >= 0.0 else np.inf
        out_q[i] = q
        out_pos[i] = err
        out_nit[i] = nit
        out_attempts[i] = attempts
        if not inside:
            out_code[i] = _LIMITS
        elif err <= tol:
            out_code[i] = _CONVERGED
        elif min_error > tol:
            out_code[i] = _UNREACHABLE
        elif code == CODE_NON_FINITE or not np.isfinite(f):
            out_code[i] = _NON_FINITE
        else:
            out_code[i] = _LOCAL_MINIMUM


def _targets_array(
    model: PlanarArm | SerialChain, targets: Any, orientation: str | None
) -> FloatArray:
    try:
        arr = np.ascontiguousarray(targets, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise KinoptError(
            f"targets must be an array of numbers, got {type(targets).__name__}"
        ) from exc
    shape: tuple[int, ...]
    if isinstance(model, PlanarArm):
        want, shape = "(N, 2) positions", (2,)
    elif orientation is None:
        want, shape = "(N, 3) positions", (3,)
    else:
        want, shape = "(N, 4, 4) poses", (4, 4)
    if arr.ndim != 1 + len(shape) or arr.shape[1:] != shape:
        raise KinoptError(f"targets must have shape {want}, got {arr.shape}")
    bad = np.flatnonzero(~np.isfinite(arr.reshape(arr.shape[0], -1)).all(axis=1))
    if bad.size:
        raise KinoptError(f"targets must be finite; target {int(bad[0])} holds NaN or inf")
    if shape == (4, 4):
        for i in range(arr.shape[0]):
            if _rigid_defect(arr[i]) > 1e-9:
                raise KinoptError(f"targets[{i}] is not a rigid transform (orthonormal, det +1)")
    if shape == (3,):
        poses = np.tile(np.eye(4), (arr.shape[0], 1, 1))
        poses[:, :3, 3] = arr
        return poses
    return arr


def _starts(model: PlanarArm | SerialChain, q0: Any, count: int) -> FloatArray:
    n = model.n
    lower, upper = model.lower, model.upper
    if q0 is None:
        if isinstance(model, PlanarArm):
            start = np.clip(np.zeros(n), lower, upper)
        else:
            both = np.isfinite(lower) & np.isfinite(upper)
            start = 0.5 * (np.where(both, lower, 0.0) + np.where(both, upper, 0.0))
        return np.ascontiguousarray(np.tile(start, (count, 1)))
    arr = np.asarray(q0, dtype=np.float64)
    if arr.shape == (n,):
        arr = np.tile(arr, (count, 1))
    if arr.shape != (count, n):
        raise KinoptError(f"q0 must have shape ({n},) or ({count}, {n}), got {arr.shape}")
    if not np.isfinite(arr).all():
        raise KinoptError("q0 must be finite (no NaN or inf)")
    outside = np.argwhere((arr < lower) | (arr > upper))
    if outside.size:
        i, j = (int(v) for v in outside[0])
        raise KinoptError(
            f"q0 must lie within the joint limits; q0[{i}, {j}] = {arr[i, j]} "
            f"is outside [{lower[j]}, {upper[j]}]"
        )
    return np.ascontiguousarray(arr)


def solve_ik_batch(
    model: PlanarArm | SerialChain,
    targets: Any,
    *,
    q0: Any = None,
    method: Literal["bfgs", "lm"] = "lm",
    orientation: Literal["full"] | None = "full",
    orientation_weight: float = 0.5,
    tol: float = 1e-9,
    rotation_tol: float = 1e-9,
    max_iter: int | None = None,
    restarts: int = 8,
    seed: int = 0,
    chunk_size: int = 8192,
    progress: bool | None = None,
    first_index: int = 0,
) -> BatchResult:
    """Solve IK for N targets at once, in parallel over all cores.

    Args:
        model: a PlanarArm (targets (N, 2)) or a SerialChain (targets (N, 4, 4) poses, or
            (N, 3) positions with orientation=None).
        q0: (n,) start for every target or (N, n) one per target; default as solve_ik.
        method, orientation, orientation_weight, tol, rotation_tol, max_iter, restarts:
            as :func:`kinopt.solve_ik` (but LM is the default here).
        seed: target i uses the random stream seed + first_index + i.
        chunk_size: targets per compiled call (the progress bar advances per chunk).
        progress: show a progress bar (tqdm); None: only when stderr is a terminal and there
            is more than one chunk.
        first_index: global index of targets[0] (for chunks of a bigger batch: keeps seeds).

    Example:
        >>> import numpy as np, kinopt
        >>> arm = kinopt.PlanarArm([1.0, 1.0])
        >>> out = kinopt.solve_ik_batch(arm, [[1.0, 1.0], [0.5, -0.5], [3.0, 0.0]])
        >>> out.success.tolist(), out.status[2]
        ([True, True, False], np.str_('unreachable'))
    """
    if not isinstance(model, (PlanarArm, SerialChain)):
        raise KinoptError(f"model must be a PlanarArm or a SerialChain, got {type(model).__name__}")
    code = _METHOD_CODES.get(method, -1)
    if code < 0:
        raise KinoptError(f"method must be one of {_METHODS}, got {method!r}")
    if orientation not in ("full", None):
        raise KinoptError(f"orientation must be 'full' or None, got {orientation!r}")
    tol = as_positive_float(tol, "tol")
    rotation_tol = as_positive_float(rotation_tol, "rotation_tol")
    weight = as_positive_float(orientation_weight, "orientation_weight")
    if max_iter is None:
        max_iter = 30 if isinstance(model, SerialChain) else 200
    max_iter = as_int(max_iter, "max_iter", minimum=0)
    restarts = as_int(restarts, "restarts", minimum=0)
    seed = as_int(seed, "seed", minimum=0)
    chunk_size = as_int(chunk_size, "chunk_size", minimum=1)
    first_index = as_int(first_index, "first_index", minimum=0)
    arr = _targets_array(model, targets, orientation)
    count = arr.shape[0]
    starts = _starts(model, q0, count)
    chunks = range(0, count, chunk_size)
    show = progress if progress is not None else (sys.stderr.isatty() and len(chunks) > 1)
    bar = None
    if show:
        from tqdm import tqdm

        bar = tqdm(total=count, unit="IK", desc="solve_ik_batch")
    n = model.n
    out_q = np.empty((count, n))
    out_pos = np.empty(count)
    out_rot = np.zeros(count)
    out_nit = np.empty(count, dtype=np.int64)
    out_att = np.empty(count, dtype=np.int64)
    out_code = np.empty(count, dtype=np.int64)
    ls = BFGSOptions().line_search
    bopts = BFGSOptions()
    lopts = LMOptions(stall_window=6) if isinstance(model, SerialChain) else LMOptions()
    for lo in chunks:
        hi = min(lo + chunk_size, count)
        if isinstance(model, PlanarArm):
            _planar_batch(
                model.lengths,
                arr[lo:hi],
                starts[lo:hi],
                model.lower,
                model.upper,
                np.zeros(n, dtype=np.bool_),
                code,
                tol,
                _POLISH * tol,
                _DEFAULT_GTOL,
                max_iter,
                restarts,
                seed,
                first_index + lo,
                ls.c1,
                ls.c2,
                ls.max_eval,
                bopts.curvature_eps,
                bopts.initial_scaling,
                lopts.tau,
                lopts.xtol,
                lopts.stall_window,
                lopts.stall_ratio,
                model.reach,
                model.min_reach,
                out_q[lo:hi],
                out_pos[lo:hi],
                out_nit[lo:hi],
                out_att[lo:hi],
                out_code[lo:hi],
            )
        else:
            origins, axes, types, tip = model.kernel_data
            m = 6 if orientation == "full" else 3
            accept = min(tol, weight * rotation_tol) if m == 6 else tol
            _spatial_batch(
                origins,
                axes,
                types,
                tip,
                arr[lo:hi],
                weight,
                m,
                starts[lo:hi],
                model.lower,
                model.upper,
                model.continuous,
                code,
                accept,
                _POLISH * accept,
                _DEFAULT_GTOL,
                max_iter,
                restarts,
                seed,
                first_index + lo,
                ls.c1,
                ls.c2,
                ls.max_eval,
                bopts.curvature_eps,
                bopts.initial_scaling,
                lopts.tau,
                lopts.xtol,
                lopts.stall_window,
                lopts.stall_ratio,
                tol,
                rotation_tol if m == 6 else np.inf,
                out_q[lo:hi],
                out_pos[lo:hi],
                out_rot[lo:hi],
                out_nit[lo:hi],
                out_att[lo:hi],
                out_code[lo:hi],
            )
        if bar is not None:
            bar.update(hi - lo)
    if bar is not None:
        bar.close()
    return BatchResult(
        out_q, out_code == _CONVERGED, _STATUS_NAMES[out_code], out_pos, out_rot, out_nit, out_att
    )
