"""The compiled IK driver shared by every model: restarts, angle wrapping, best-attempt bookkeeping.

The model-specific wrappers in :mod:`kinopt.ik` pass their objective and residual; this
kernel is inlined into each of them, so they stay cacheable by Numba.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numba import njit

from kinopt._random import uniform_fill
from kinopt._validate import FloatArray
from kinopt.optimize.bfgs import bfgs_kernel, unbounded_step
from kinopt.optimize.lm import lm_kernel
from kinopt.status import CODE_NON_FINITE

__all__ = ["METHOD_BFGS", "METHOD_LM", "restart_kernel", "wrap_into_limits"]

METHOD_BFGS = 0
METHOD_LM = 1
TWO_PI = 2.0 * np.pi


@njit(cache=True)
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


@njit(cache=True, inline="always")
def restart_kernel(
    objective: Any,
    residual: Any,
    args: Any,
    m: int,
    q0: FloatArray,
    lower: FloatArray,
    upper: FloatArray,
    wrap: np.ndarray,
    method: int,
    accept_error: float,
    stop_error: float,
    gtol: float,
    max_iter: int,
    restarts: int,
    seed: int,
    c1: float,
    c2: float,
    ls_max_eval: int,
    curvature_eps: float,
    initial_scaling: bool,
    tau: float,
    xtol: float,
    stall_window: int,
    stall_ratio: float,
    history: FloatArray,
) -> tuple[FloatArray, float, float, bool, int, int, int, int]:
    """IK with restarts: attempt 0 from q0, then seeded uniform starts in the limits.

    ``objective(q, args, g) -> f`` is 1/2 ||r||^2 with its gradient and ``residual(q, args,
    r, jac)`` the m residuals; BFGS uses the first, LM the second. BFGS is unconstrained: an
    attempt that ends outside the limits is continued from its clipped end by LM, which
    keeps every iterate inside (the history then shows that LM continuation). After each attempt the
    angles are shifted by 2 pi into their limits where possible and joints flagged in
    ``wrap`` (continuous ones) are wrapped into [-pi, pi).

    Stops as soon as an attempt inside the limits has error <= accept_error. The best attempt
    (inside the limits first, then lowest error) is returned with its history in ``history``.
    Returns (q, d(q), ||grad d(q)||, q within the limits, nit, nfev, optimizer status code,
    attempts), with d and its gradient evaluated afresh at the returned q.
    """
    n = q0.shape[0]
    x0 = q0.copy()
    start_lo = lower
    start_hi = upper
    # Attempts write their history into ``history`` or into ``spare`` (made on the first
    # restart), never over the best attempt so far.
    spare = history
    best_in_history = True
    cur_is_history = True
    best_q = q0.copy()
    best_inside = False
    best_error = np.inf
    best_nit = 0
    best_nfev = 0
    best_code = CODE_NON_FINITE
    state = np.uint64(seed)
    attempts = 0
    for attempt in range(restarts + 1):
        if attempt == 1:
            spare = np.empty_like(history)
            start_lo = np.maximum(lower, -np.pi)
            start_hi = np.minimum(upper, np.pi)
            for i in range(n):
                if start_lo[i] > start_hi[i]:  # a joint limited to outside [-pi, pi]
                    start_lo[i] = lower[i]
                    start_hi[i] = upper[i]
        if attempt > 0:
            state = uniform_fill(state, start_lo, start_hi, x0)
            cur_is_history = not best_in_history
        work = history if cur_is_history else spare
        if method == METHOD_BFGS:
            q, f, gnorm, nit, nfev, code = bfgs_kernel(
                objective,
                unbounded_step,
                args,
                x0,
                gtol,
                0.5 * stop_error * stop_error,
                max_iter,
                curvature_eps,
                initial_scaling,
                c1,
                c2,
                ls_max_eval,
                1.0,  # no domain boundary: unbounded_step is +inf
                work,
            )
        else:
            q, f, gnorm, nit, nfev, code = lm_kernel(
                residual,
                args,
                x0,
                m,
                lower,
                upper,
                gtol,
                stop_error,
                xtol,
                max_iter,
                tau,
                stall_window,
                stall_ratio,
                work,
            )
        attempts += 1
        wrap_into_limits(q, lower, upper)
        for i in range(n):
            if wrap[i]:
                q[i] = np.mod(q[i] + np.pi, TWO_PI) - np.pi
        inside = True
        for i in range(n):
            if not (lower[i] <= q[i] <= upper[i]):
                inside = False
        if not inside and method == METHOD_BFGS:
            # Limit repair: BFGS is unconstrained; continue from its end clipped into the
            # limits with the bound-respecting LM (same attempt, same history buffer).
            for i in range(n):
                x0[i] = min(max(q[i], lower[i]), upper[i])
            q, f, gnorm, nit, nfev2, code = lm_kernel(
                residual,
                args,
                x0,
                m,
                lower,
                upper,
                gtol,
                stop_error,
                xtol,
                max_iter,
                tau,
                stall_window,
                stall_ratio,
                work,
            )
            nfev += nfev2
            inside = True
            for i in range(n):
                if wrap[i]:
                    q[i] = np.mod(q[i] + np.pi, TWO_PI) - np.pi
        error = np.sqrt(2.0 * f) if np.isfinite(f) else np.inf
        better = (inside and not best_inside) or (inside == best_inside and error < best_error)
        if better or attempt == 0:
            best_q[:] = q
            best_inside = inside
            best_error = error
            best_nit = nit
            best_nfev = nfev
            best_code = code
            best_in_history = cur_is_history
        if best_inside and best_error <= accept_error:
            break
    if not best_in_history:
        history[: best_nit + 1] = spare[: best_nit + 1]
    # Re-evaluate at the returned q, independently of the optimizer's bookkeeping.
    g = np.empty(n)
    f = objective(best_q, args, g)
    gnorm = 0.0
    for i in range(n):
        gnorm += g[i] * g[i]
    return best_q, f, np.sqrt(gnorm), best_inside, best_nit, best_nfev, best_code, attempts
