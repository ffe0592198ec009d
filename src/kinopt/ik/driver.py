r"""The one compiled IK driver: attempts from the caller's start, then from seeds near the
target, then from random starts, within an attempt and a time budget; the best attempt is
polished, re-checked on its own q and classified into a :class:`~kinopt.Status` code.

Every IK entry point (:class:`~kinopt.IKSolver`, :func:`~kinopt.solve_ik`, batches,
:class:`~kinopt.Tracker`, reachability maps, Dask) runs this driver, specialized for a model's
compiled residual in :mod:`kinopt.ik.kernels`. It is ``inline="always"`` so that those
specializations stay cacheable by Numba (a kernel that receives a function cannot be cached).

The starts of a solve, in order:

1. the caller's ``q0`` (always first);
2. up to ``table_seeds`` stored configurations whose pose lies nearest the target (a table of
   forward-kinematics samples, :mod:`kinopt.ik.seeds`);
3. uniform random configurations in the model's start box, from a SplitMix64 stream seeded by
   ``seed`` mixed with the exact bits of the target and of ``q0``: reproducible for the same
   call, different for a retry from another start.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Any, NamedTuple, TypeVar

import numpy as np

from kinopt._intrinsics import monotonic_ns, static
from kinopt._jit import kernel, solve_clock
from kinopt._random import mix_values, uniform_fill
from kinopt._validate import FloatArray
from kinopt.ik.seeds import SeedTable, nearest_seeds
from kinopt.models.protocol import TargetKind
from kinopt.optimize._dense import copy_into, copy_rows, half_sq_norm_and_gradient
from kinopt.optimize.bfgs import BFGSParams, bfgs_kernel, unbounded_step
from kinopt.optimize.lm import LMParams, LMWork, lm_kernel, lm_workspace
from kinopt.pose import pose_features
from kinopt.status import (
    BAD_START,
    CODE_CONVERGED,
    CODE_IN_COLLISION,
    CODE_INFEASIBLE,
    CODE_LIMITS_VIOLATED,
    CODE_LOCAL_MINIMUM,
    CODE_NON_FINITE,
    CODE_TIME_BUDGET,
    CODE_UNREACHABLE,
)

__all__ = [
    "Bounds",
    "Outcome",
    "RestartParams",
    "SolveParams",
    "Thresholds",
    "budget_spent",
    "classify",
    "drive",
    "refused",
    "restart_draws",
    "restart_search",
    "restart_stream",
    "target_features",
    "wrap_into_limits",
]

TWO_PI = 2.0 * np.pi
# An attempt whose residual norm ends at most this far above success is handed to the
# family's repair (see drive).
REPAIR_BELOW = 0.05


class Bounds(NamedTuple):
    """Joint limits and start box of a model (all (n,))."""

    lower: FloatArray
    upper: FloatArray
    wrap: np.ndarray  # bool: wrap the solution into [-pi, pi)
    sample_lo: FloatArray
    sample_hi: FloatArray


class Thresholds(NamedTuple):
    """When a solve succeeds and how far it is polished.

    tol [m], rotation_tol [rad]: success thresholds on the re-checked errors. accept: an
    attempt whose residual norm is <= accept ends the search (min(tol, w rotation_tol) for a
    pose; raised to min_error + tol for a target outside the workspace). polish: the residual
    norm iterations continue to after success (near machine precision). min_error [m]: lower
    bound on any reachable position error (0 where unknown).
    """

    tol: float
    rotation_tol: float
    accept: float
    polish: float
    min_error: float


class RestartParams(NamedTuple):
    """The restart budget: most attempts, a wall-clock limit [ns] (0: none), the stream seed,
    how many table seeds come before the random starts, and how many attempts a
    collision-aware solve first makes on the target rows alone (``pose_first``:
    :mod:`kinopt.ik.kernels`; 0: none)."""

    max_attempts: int
    time_budget_ns: int
    seed: int
    table_seeds: int
    pose_first: int


class SolveParams(NamedTuple):
    """Everything the driver is told besides the problem: the optimizers' records.

    first: the LM record of the first attempt (from q0; it may carry an early probe);
    lm: that of every other attempt; polish: that of the polishing continuation (no stall
    test, r_target = polish); bfgs: the BFGS record where the attempts run BFGS, None where
    they run LM. The two are different Numba types, so an LM solve compiles without BFGS
    (the ``is None`` tests are decided when the driver is compiled).
    """

    first: LMParams
    lm: LMParams
    polish: LMParams
    bfgs: BFGSParams | None
    restart: RestartParams


class Outcome(NamedTuple):
    """What a solve returns: the best q and the evidence, re-checked on q itself."""

    q: FloatArray
    f: float
    grad_norm: float
    position_error: float
    rotation_error: float
    nit: int
    nfev: int
    attempts: int
    optimizer_code: int
    status_code: int
    min_error: float


@kernel
def wrap_into_limits(q: FloatArray, lower: FloatArray, upper: FloatArray) -> None:
    """Shift each angle, in place, by a multiple of 2 pi into [lower, upper] where possible.

    The pose is unchanged (revolute joints are 2 pi periodic). A joint with no finite limit,
    or whose interval holds no shifted copy, keeps its value.
    """
    for i in range(q.shape[0]):
        lo = lower[i]
        hi = upper[i]
        if (np.isfinite(lo) or np.isfinite(hi)) and not (lo <= q[i] <= hi):
            anchor = lo if np.isfinite(lo) else hi - TWO_PI
            shifted = anchor + np.mod(q[i] - anchor, TWO_PI)
            if shifted <= hi:
                q[i] = shifted


@kernel
def settle_angles(q: FloatArray, bounds: Bounds) -> None:
    """In place: shift angles by 2 pi into the limits where a copy fits
    (:func:`wrap_into_limits`), and wrap the joints flagged in ``bounds.wrap`` into
    [-pi, pi). The pose is unchanged."""
    wrap_into_limits(q, bounds.lower, bounds.upper)
    for i in range(q.shape[0]):
        if bounds.wrap[i]:
            q[i] = np.mod(q[i] + np.pi, TWO_PI) - np.pi


@kernel
def classify(
    inside: bool, pos: float, rot: float, f: float, optimizer_code: int, thresholds: Thresholds
) -> int:
    """The Status code of an outcome: the one classification every IK entry point uses."""
    if not inside:
        return CODE_LIMITS_VIOLATED
    if pos <= thresholds.tol and rot <= thresholds.rotation_tol:
        return CODE_CONVERGED
    if thresholds.min_error > thresholds.tol:
        return CODE_UNREACHABLE
    if optimizer_code == CODE_NON_FINITE or not np.isfinite(f):
        return CODE_NON_FINITE
    return CODE_LOCAL_MINIMUM


@kernel
def budget_spent(code: int, attempts: int, max_attempts: int) -> int:
    """The Status code of a search that did not succeed, told by how it ended: one that
    the clock stopped before its attempts were spent (attempts < max_attempts) found no
    stationary point, infeasibility or collision that it can stand by, so LOCAL_MINIMUM,
    LIMITS_VIOLATED, INFEASIBLE and IN_COLLISION become TIME_BUDGET; UNREACHABLE (a bound on
    the workspace) and NON_FINITE stay. Every IK restart loop classifies its end by this."""
    if attempts >= max_attempts:
        return code
    if (code == CODE_LOCAL_MINIMUM or code == CODE_LIMITS_VIOLATED or code == CODE_INFEASIBLE
            or code == CODE_IN_COLLISION):  # fmt: skip
        return CODE_TIME_BUDGET
    return code


@kernel
def restart_stream(seed: int, features: FloatArray, q0: FloatArray) -> np.uint64:
    """The state of a solve's stream of random starts: ``seed`` mixed with the exact bits
    of the target's pose features and of q0 (SplitMix64, :mod:`kinopt._random`). Every IK
    restart loop draws its random starts from it with :func:`~kinopt._random.uniform_fill`,
    so a method, a batch and a single solve start from the same configurations."""
    return mix_values(mix_values(np.uint64(seed), features), q0)


def restart_draws(seed: int, features: FloatArray, q0: FloatArray, lo: FloatArray,
                  hi: FloatArray) -> Iterator[FloatArray]:  # fmt: skip
    """A Python restart loop's random starts: uniform draws in [lo, hi), without end, from
    :func:`restart_stream` (seed, the target's features, q0), as the compiled driver draws
    them. The state is kept as uint64: Numba hands it back as a Python int, which above
    2^63 would not convert back."""
    stream = np.uint64(restart_stream(seed, np.ascontiguousarray(features, dtype=np.float64),
                                      np.ascontiguousarray(q0, dtype=np.float64)))  # fmt: skip
    while True:
        draw = np.empty(lo.shape[0])
        stream = np.uint64(uniform_fill(stream, lo, hi, draw))
        yield draw


def target_features(target: FloatArray, kind: TargetKind, orientation_weight: float) -> FloatArray:
    """What a solve's random stream and seed search read of its kernel target: a planar
    target itself; a chain's pose features (:func:`kinopt.pose.pose_features`), as the
    compiled driver computes them."""
    if kind.kernel == "planar":
        return target
    out = np.empty(12 if kind.m == 6 else 3)
    pose_features(target, orientation_weight, kind.m, out)
    return out


Found = TypeVar("Found")


def restart_search(
    configurations: Iterator[FloatArray],
    attempt: Callable[[FloatArray, int], tuple[Any, bool, Found]],
    max_attempts: int,
    time_budget: float | None,
    began: float,
) -> tuple[Found, int]:
    """The restart policy of the Python restart loops (constrained IK by SQP / IPM, task
    stacks), the compiled :func:`drive`'s in Python: ``attempt(x0, index)`` from each of the
    start ``configurations`` in order returns (rank, accepted, what it found); the search
    ends at the first accepted attempt, after ``max_attempts``, or where ``time_budget``
    [s] since ``began`` (:func:`~kinopt._jit.solve_clock`) is spent before a restart (the
    first attempt always runs). Returns what the attempt of least rank found (the first of
    equal ranks; an accepted one is the last run) and the number of attempts run, to
    classify by :func:`classify` and :func:`budget_spent`."""
    best: tuple[Any, Found] | None = None
    attempts = 0
    while attempts < max_attempts:
        if attempts and time_budget is not None and solve_clock() - began > time_budget:
            break
        x0 = next(configurations, None)  # drawn only when it will run
        if x0 is None:
            break
        rank, accepted, found = attempt(x0, attempts)
        attempts += 1
        if accepted:
            return found, attempts
        if best is None or rank < best[0]:
            best = (rank, found)
    assert best is not None, "restart_search needs at least one start"
    return best[1], attempts


@kernel(inline="always")
def refused(q0: FloatArray, code: int) -> Outcome:
    """The outcome of a solve refused before any attempt (a bad target, a start outside the
    limits or in collision): q0, infinite errors, no work done, the bad-input ``code``."""
    return Outcome(
        q=q0.copy(), f=np.inf, grad_norm=np.inf, position_error=np.inf, rotation_error=np.inf,
        nit=0, nfev=0, attempts=0, optimizer_code=0, status_code=code, min_error=0.0,
    )  # fmt: skip


@kernel
def _attempt(
    residual: Any,
    objective: Any,
    args: Any,
    m: int,
    x0: FloatArray,
    bounds: Bounds,
    params: SolveParams,
    bfgs: BFGSParams | None,
    lm: LMParams,
    history: FloatArray,
    work: LMWork,
) -> tuple[FloatArray, float, int, int, int, bool]:
    """One local solve from x0; returns (q, f, nit, nfev, optimizer code, q inside limits).

    ``lm`` is the LM record of this attempt; ``bfgs`` is ``params.bfgs``, an argument of its
    own because Numba decides ``bfgs is None`` when it compiles only for an argument (an LM
    solve then compiles no BFGS); ``history`` receives the iterations; ``work`` is the LM
    workspace (q may be one of its arrays).

    BFGS is unconstrained: an attempt that ends outside the limits is continued from its
    clipped end by the bound-respecting LM (same history buffer). The result is shifted by
    2 pi into the limits where possible and wrapped where ``bounds.wrap``.
    """
    n = x0.shape[0]
    lower, upper = bounds.lower, bounds.upper
    if bfgs is not None:
        q, f, _g, nit, nfev, code = bfgs_kernel(
            objective, static(unbounded_step), args, x0, bfgs, history
        )
    else:
        q, f, _g, nit, nfev, code = lm_kernel(
            residual, args, x0, m, lower, upper, lm, history, work
        )
    wrap_into_limits(q, lower, upper)
    inside = True
    for i in range(n):
        if not (lower[i] <= q[i] <= upper[i]):
            inside = False
    if not inside and bfgs is not None:
        clipped = np.empty(n)
        for i in range(n):
            clipped[i] = min(max(q[i], lower[i]), upper[i])
        q, f, _g, nit, nfev2, code = lm_kernel(
            residual, args, clipped, m, lower, upper, params.lm, history, work
        )
        nfev += nfev2
        inside = True
    settle_angles(q, bounds)
    return q, f, nit, nfev, code, inside


@kernel
def drive(
    residual: Any,
    objective: Any,
    errors: Any,
    repair: Any,
    args: Any,
    m: int,
    q0: FloatArray,
    features: FloatArray,
    bounds: Bounds,
    thresholds: Thresholds,
    params: SolveParams,
    table: SeedTable,
    history: FloatArray,
) -> Outcome:
    """Solve one IK problem: ``residual(q, args, r, jac)``, ``objective(q, args, g) -> f``
    (1/2 ||r||^2 for BFGS) and ``errors(r, args) -> (position [m], rotation [rad])`` from a
    residual. ``repair(q, args, lower, upper, accept) -> bool`` may turn an attempt that
    ended within REPAIR_BELOW of success into one (in place; :mod:`kinopt.ik.repair`;
    ``no_repair`` for residuals without constraints).

    q0 must be finite and inside the limits (else status BAD_START). ``features`` locates
    the target in the seed ``table`` (which may be empty).
    ``history`` (rows >= lm/bfgs max_iter + polish max_iter + 1) receives the returned
    attempt's iterations, then the polish's.
    """
    n = q0.shape[0]
    for i in range(n):
        if not (np.isfinite(q0[i]) and bounds.lower[i] <= q0[i] <= bounds.upper[i]):
            return refused(q0, BAD_START)
    restart = params.restart
    start_ns: int = monotonic_ns()
    state = restart_stream(restart.seed, features, q0)
    nearest = np.empty(0, dtype=np.int64)
    n_nearest = -1  # searched lazily, on the first restart
    spare = np.empty((0, history.shape[1]))  # a second history buffer, made on first need
    work = lm_workspace(m, n)
    x0 = q0.copy()
    best_q = q0.copy()
    best_inside = False
    best_accepted = False
    best_error = np.inf
    best_nit = 0
    best_nfev = 0
    best_code = CODE_NON_FINITE
    attempts = 0
    while attempts < restart.max_attempts:
        if attempts > 0:
            if restart.time_budget_ns > 0 and monotonic_ns() - start_ns > restart.time_budget_ns:
                break
            if n_nearest < 0:
                spare = np.empty_like(history)
                nearest = np.empty(restart.table_seeds, dtype=np.int64)
                n_nearest = nearest_seeds(table, features, restart.table_seeds, nearest)
            if attempts <= n_nearest:
                copy_into(x0, table.configs[nearest[attempts - 1]])
            else:
                state = uniform_fill(state, bounds.sample_lo, bounds.sample_hi, x0)
        rows = history if attempts == 0 else spare
        lm = params.first if attempts == 0 else params.lm
        q, f, nit, nfev, code, inside = _attempt(
            residual, objective, args, m, x0, bounds, params, params.bfgs, lm, rows, work
        )
        attempts += 1
        error = np.sqrt(2.0 * f) if np.isfinite(f) else np.inf
        accepted = inside and error <= thresholds.accept
        if inside and thresholds.accept < error <= REPAIR_BELOW:
            if repair(q, args, bounds.lower, bounds.upper, thresholds.accept):
                # a success: the target met, every clearance at least the margin (the
                # residual's hinges aim at the margin + 0.1 mm and may still be nonzero)
                accepted = True
                settle_angles(q, bounds)
                r = np.empty(m)
                jac = np.empty((m, n))
                residual(q, args, r, jac)
                f = half_sq_norm_and_gradient(r, jac, np.empty(n))
                error = np.sqrt(2.0 * f)
        if (
            attempts == 1
            or (inside and not best_inside)
            or (accepted and not best_accepted)
            or (inside == best_inside and accepted == best_accepted and error < best_error)
        ):
            copy_into(best_q, q)
            best_accepted = accepted
            best_inside = inside
            best_error = error
            best_nit = nit
            best_nfev = nfev
            best_code = code
            if attempts > 1:
                copy_rows(history, 0, spare, 0, nit + 1)
        if best_accepted:
            break
    if best_inside and best_error <= thresholds.accept and best_error > thresholds.polish:
        # Polish a success towards machine precision (the attempt may have stopped early on
        # its stall test); keep the continuation only if it improves.
        if spare.shape[0] < history.shape[0]:
            spare = np.empty_like(history)
        q, f, _g, nit, nfev, code = lm_kernel(
            residual, args, best_q, m, bounds.lower, bounds.upper, params.polish, spare, work
        )
        error = np.sqrt(2.0 * f) if np.isfinite(f) else np.inf
        best_nfev += nfev
        if error < best_error and best_nit + nit + 1 <= history.shape[0]:
            copy_rows(history, best_nit + 1, spare, 1, nit)
            best_nit += nit
            copy_into(best_q, q)
            best_error = error
            settle_angles(best_q, bounds)
    # Re-evaluate at the returned q, independently of the optimizer's bookkeeping.
    r = np.empty(m)
    jac = np.empty((m, n))
    residual(best_q, args, r, jac)
    g = np.empty(n)
    f = half_sq_norm_and_gradient(r, jac, g)
    gnorm = 0.0
    for k in range(n):
        gnorm += g[k] * g[k]
    pos, rot = errors(r, args)
    status = budget_spent(classify(best_inside, pos, rot, f, best_code, thresholds), attempts,
                          restart.max_attempts)  # fmt: skip
    return Outcome(
        q=best_q, f=f, grad_norm=np.sqrt(gnorm), position_error=pos, rotation_error=rot,
        nit=best_nit, nfev=best_nfev, attempts=attempts, optimizer_code=best_code,
        status_code=status, min_error=thresholds.min_error,
    )  # fmt: skip
