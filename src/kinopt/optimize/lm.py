r"""Levenberg-Marquardt for nonlinear least squares min 1/2 ||r(x)||^2, with box bounds.

Each iteration solves the damped Gauss-Newton system for the step :math:`\delta`

.. math:: (J^T J + \lambda I)\,\delta = -J^T r
    \quad\Longleftrightarrow\quad
    \delta = -J^T (J J^T + \lambda I)^{-1} r ,

using whichever form is smaller (m x m for a 2- or 6-row IK residual, whatever the number of
joints), by an in-kernel Cholesky factorization. Bounds are handled by an active set: a
variable at a bound whose gradient component pushes it outward is held fixed (its Jacobian
column left out of the system), and the trial point of the free variables is projected onto
the box [lower, upper], so every iterate respects the bounds. Convergence is tested on the
*projected* gradient (the free components), which vanishes at a bound-constrained minimum
(a KKT point). The gain ratio

.. math:: \rho = \frac{\tfrac12\|r(x)\|^2 - \tfrac12\|r(x+\delta)\|^2}
                    {-\nabla f^T \delta - \tfrac12 \|J\delta\|^2}

decides acceptance and the damping, by Nielsen's rule (Madsen, Nielsen & Tingleff, *Methods
for Non-Linear Least Squares Problems*, 2004, Alg. 3.16): on success
:math:`\lambda \leftarrow \lambda \max(1/3, 1 - (2\rho - 1)^3)`, :math:`\nu \leftarrow 2`; on
failure :math:`\lambda \leftarrow \nu\lambda`, :math:`\nu \leftarrow 2\nu`. The first damping
is ``tau`` times the largest diagonal entry of :math:`J^T J`.

Stops when :math:`\|r\| \le` ``r_target``, :math:`\|J^T r\| \le` ``gtol``, or the step is below
``xtol`` relative to x (no further progress in floating point).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from kinopt._jit import kernel, solve_clock
from kinopt._validate import FloatArray, as_bounds, as_int, as_vector
from kinopt.errors import KinoptError
from kinopt.optimize._dense import cholesky_solve, copy_into, dot
from kinopt.optimize.result import OptimizeResult, history_buffer, record
from kinopt.result import History
from kinopt.status import (
    CODE_CONVERGED,
    CODE_MAX_ITER,
    CODE_NON_FINITE,
    CODE_STALLED,
    Status,
)

__all__ = ["LMOptions", "LMParams", "LMWork", "levenberg_marquardt", "lm_kernel", "lm_workspace"]


class LMParams(NamedTuple):
    """The kernel record of :class:`LMOptions` (same fields and meaning)."""

    gtol: float
    r_target: float
    xtol: float
    max_iter: int
    tau: float
    stall_window: int
    stall_ratio: float
    probe_iter: int
    probe_ratio: float


@dataclass(frozen=True, kw_only=True)
class LMOptions:
    """Options of :func:`levenberg_marquardt`.

    Attributes:
        gtol: stop when the projected gradient ||J' r|| (free variables) is <= gtol (>= 0).
        r_target: stop when ||r|| <= r_target (>= 0): the residual is small enough.
        xtol: stop (stalled) when ||delta|| <= xtol (||x|| + xtol), in [0, 1).
        max_iter: most iterations, accepted or rejected (>= 0).
        tau: initial damping relative to max diag(J'J), > 0.
        stall_window: stop (STALLED) when f has not fallen below stall_ratio times its value
            stall_window iterations earlier; 0 disables the test. A restart beats iterating
            on a run that is stuck (see kinopt.solve_ik, which sets 6 for chains).
        stall_ratio: the required decrease over the window, in (0, 1).
        probe_iter: stop (STALLED) after probe_iter iterations if ||r|| is still above
            probe_ratio times its starting value (0 disables the probe): a run that has not
            closed most of the gap by then is abandoned early, which pays when a better
            start is at hand (kinopt's IK tries its table seeds next).
        probe_ratio: the required fraction, in (0, 1).
    """

    gtol: float = 1e-12
    r_target: float = 0.0
    xtol: float = 1e-15
    max_iter: int = 200
    tau: float = 1e-3
    stall_window: int = 0
    stall_ratio: float = 0.5
    probe_iter: int = 0
    probe_ratio: float = 0.2

    def __post_init__(self) -> None:
        for name in ("gtol", "r_target"):
            v = getattr(self, name)
            if not (v >= 0.0 and np.isfinite(v)):
                raise KinoptError(f"{name} must be a finite number >= 0, got {v!r}")
        if not (0.0 <= self.xtol < 1.0):
            raise KinoptError(f"xtol must be in [0, 1), got {self.xtol!r}")
        if (
            isinstance(self.max_iter, bool)
            or not isinstance(self.max_iter, int)
            or self.max_iter < 0
        ):
            raise KinoptError(f"max_iter must be an integer >= 0, got {self.max_iter!r}")
        if (
            isinstance(self.stall_window, bool)
            or not isinstance(self.stall_window, int)
            or self.stall_window < 0
        ):
            raise KinoptError(f"stall_window must be an integer >= 0, got {self.stall_window!r}")
        if (
            isinstance(self.probe_iter, bool)
            or not isinstance(self.probe_iter, int)
            or self.probe_iter < 0
        ):
            raise KinoptError(f"probe_iter must be an integer >= 0, got {self.probe_iter!r}")
        if not (0.0 < self.probe_ratio < 1.0):
            raise KinoptError(f"probe_ratio must be in (0, 1), got {self.probe_ratio!r}")
        if not (0.0 < self.stall_ratio < 1.0):
            raise KinoptError(f"stall_ratio must be in (0, 1), got {self.stall_ratio!r}")
        if not (self.tau > 0.0 and np.isfinite(self.tau)):
            raise KinoptError(f"tau must be a finite number > 0, got {self.tau!r}")

    @property
    def params(self) -> LMParams:
        """The record the compiled kernels take."""
        return LMParams(
            float(self.gtol),
            float(self.r_target),
            float(self.xtol),
            int(self.max_iter),
            float(self.tau),
            int(self.stall_window),
            float(self.stall_ratio),
            int(self.probe_iter),
            float(self.probe_ratio),
        )


class LMWork(NamedTuple):
    """Work buffers of :func:`lm_kernel` for m residuals and n variables (see
    :func:`lm_workspace`), so that repeated runs allocate nothing."""

    x: FloatArray  # (n,) current and trial points (swapped on acceptance)
    x_t: FloatArray
    r: FloatArray  # (m,) residuals at x and at x_t
    r_t: FloatArray
    jac: FloatArray  # (m, n) Jacobians at x and at x_t
    jac_t: FloatArray
    g: FloatArray  # (n,) J' r
    delta: FloatArray  # (n,) the step
    a: FloatArray  # (k, k), k = min(m, n): the damped system
    rhs: FloatArray  # (k,)
    w: FloatArray  # (k,)
    free: np.ndarray  # (n,) bool: variables not held at a bound


@kernel
def lm_workspace(m: int, n: int) -> LMWork:
    """Fresh :class:`LMWork` for m residuals and n variables."""
    k = min(m, n)
    return LMWork(
        np.empty(n),
        np.empty(n),
        np.empty(m),
        np.empty(m),
        np.empty((m, n)),
        np.empty((m, n)),
        np.empty(n),
        np.empty(n),
        np.empty((k, k)),
        np.empty(k),
        np.empty(k),
        np.ones(n, dtype=np.bool_),
    )


@kernel
def _norm(v: FloatArray) -> float:
    return np.sqrt(dot(v, v))


@kernel
def _gradient_and_free_set(
    jac: FloatArray,
    r: FloatArray,
    x: FloatArray,
    lower: FloatArray,
    upper: FloatArray,
    g: FloatArray,
    free: np.ndarray,
) -> float:
    """g = J' r; free[j] = False where x_j sits at a bound that -g_j pushes against.

    Returns the norm of the projected gradient (the free components of g).
    """
    m, n = jac.shape
    total = 0.0
    for j in range(n):
        t = 0.0
        for i in range(m):
            t += jac[i, j] * r[i]
        g[j] = t
        free[j] = not ((x[j] <= lower[j] and t > 0.0) or (x[j] >= upper[j] and t < 0.0))
        if free[j]:
            total += t * t
    return np.sqrt(total)


@kernel
def lm_kernel(
    res: Any,
    args: Any,
    x0: FloatArray,
    m: int,
    lower: FloatArray,
    upper: FloatArray,
    params: LMParams,
    history: FloatArray,
    work: LMWork,
) -> tuple[FloatArray, float, float, int, int, int]:
    """Compiled Levenberg-Marquardt; ``res(x, args, r_out (m,), jac_out (m, n))``.

    x0 must lie in [lower, upper] (and not be one of ``work``'s arrays); ``params`` is the
    options record; ``history`` a :func:`history_buffer`; ``work`` an :func:`lm_workspace`
    (the returned x is one of its arrays: copy it before reusing ``work``). With
    params.stall_window > 0 the run stops (STALLED) once f has not fallen below stall_ratio
    times its value stall_window iterations earlier.
    Returns (x, f = 1/2 ||r||^2, ||projected J' r||, nit, nfev, status code).
    """
    gtol, r_target, xtol, max_iter = params.gtol, params.r_target, params.xtol, params.max_iter
    stall_window, stall_ratio = params.stall_window, params.stall_ratio
    n = x0.shape[0]
    x, x_t, r, r_t, jac, jac_t = work.x, work.x_t, work.r, work.r_t, work.jac, work.jac_t
    g, delta, a, rhs, w, free = work.g, work.delta, work.a, work.rhs, work.w, work.free
    copy_into(x, x0)
    res(x, args, r, jac)
    nfev = 1
    f = 0.5 * dot(r, r)
    gnorm = _gradient_and_free_set(jac, r, x, lower, upper, g, free)
    dmax = 0.0
    for j in range(n):
        t = 0.0
        for i in range(m):
            t += jac[i, j] * jac[i, j]
        dmax = max(dmax, t)
    lam = params.tau * max(dmax, 1e-300)
    record(history, 0, f, gnorm, 0.0, lam, False, x)
    if not (np.isfinite(f) and np.isfinite(gnorm)):
        return x, f, gnorm, 0, nfev, CODE_NON_FINITE
    nu = 2.0
    nit = 0
    status = CODE_MAX_ITER
    while True:
        if np.sqrt(2.0 * f) <= r_target or gnorm <= gtol:
            status = CODE_CONVERGED
            break
        if nit >= max_iter:
            break
        if (
            stall_window > 0
            and nit >= stall_window
            and f > stall_ratio * history[nit - stall_window, 0]
        ):
            status = CODE_STALLED
            break
        if (
            nit == params.probe_iter
            and nit > 0
            and f > params.probe_ratio * params.probe_ratio * history[0, 0]
        ):
            status = CODE_STALLED
            break
        # Damped Gauss-Newton step, in the smaller of the two equivalent forms.
        ok = True
        # Fixed (active) variables enter with a zero column, so their step is 0.
        all_free = True
        for j in range(n):
            all_free = all_free and free[j]
        if m <= n:
            for i in range(m):
                for l in range(i + 1):
                    t = 0.0
                    if all_free:
                        for j in range(n):
                            t += jac[i, j] * jac[l, j]
                    else:
                        for j in range(n):
                            if free[j]:
                                t += jac[i, j] * jac[l, j]
                    a[i, l] = t
                a[i, i] += lam
                rhs[i] = r[i]
            ok = cholesky_solve(a, rhs, w)
            for j in range(n):
                t = 0.0
                if free[j]:
                    for i in range(m):
                        t -= jac[i, j] * w[i]
                delta[j] = t
        else:
            for i in range(n):
                for l in range(i + 1):
                    t = 0.0
                    if free[i] and free[l]:
                        for j in range(m):
                            t += jac[j, i] * jac[j, l]
                    a[i, l] = t
                a[i, i] += lam
                rhs[i] = -g[i] if free[i] else 0.0
            ok = cholesky_solve(a, rhs, delta)
        nit += 1
        if not ok:
            record(history, nit, f, gnorm, 0.0, lam, True, x)
            lam *= nu
            nu *= 2.0
            continue
        # Project the trial point onto the box; the step actually taken is x_t - x.
        xnorm = 0.0
        for j in range(n):
            v = min(max(x[j] + delta[j], lower[j]), upper[j])
            x_t[j] = v
            delta[j] = v - x[j]
            xnorm += x[j] * x[j]
        dnorm = _norm(delta)
        if dnorm <= xtol * (np.sqrt(xnorm) + xtol):
            status = CODE_STALLED
            nit -= 1
            break
        # Predicted decrease of the Gauss-Newton model: -g'd - 1/2 |J d|^2.
        pred = 0.0
        for j in range(n):
            pred -= g[j] * delta[j]
        for i in range(m):
            t = 0.0
            for j in range(n):
                t += jac[i, j] * delta[j]
            pred -= 0.5 * t * t
        res(x_t, args, r_t, jac_t)
        nfev += 1
        f_t = 0.5 * dot(r_t, r_t)
        lam_used = lam
        rejected = True
        if np.isfinite(f_t) and pred > 0.0 and f_t < f:
            rho = (f - f_t) / pred
            rejected = False
            # Accept: the trial buffers become the current ones (no copy).
            x, x_t = x_t, x
            r, r_t = r_t, r
            jac, jac_t = jac_t, jac
            f = f_t
            gnorm = _gradient_and_free_set(jac, r, x, lower, upper, g, free)
            c = 2.0 * rho - 1.0
            lam *= max(1.0 / 3.0, 1.0 - c * c * c)
            nu = 2.0
        else:
            lam *= nu
            nu *= 2.0
        record(history, nit, f, gnorm, 0.0 if rejected else dnorm, lam_used, rejected, x)
    return x, f, gnorm, nit, nfev, status


_MESSAGES = {
    Status.CONVERGED: "converged: ||r|| <= r_target or ||J'r|| <= gtol",
    Status.MAX_ITER: "stopped: max_iter iterations without convergence",
    Status.STALLED: "stopped: the step fell below xtol (no further progress in floating point)",
    Status.NON_FINITE: "stopped: the residual or its Jacobian is not finite",
}


def levenberg_marquardt(
    res: Callable[..., None],
    x0: Any,
    m: int,
    *,
    args: tuple[Any, ...] = (),
    lower: Any = None,
    upper: Any = None,
    options: LMOptions | None = None,
) -> OptimizeResult:
    """Solve min 1/2 ||r(x)||^2 subject to lower <= x <= upper by Levenberg-Marquardt.

    Args:
        res: Numba-compiled ``res(x, args, r_out, jac_out)`` writing r (m,) and J (m, n).
        x0: (n,) start, inside the bounds.
        m: number of residuals.
        lower, upper: (n,) bounds or None (unbounded).
        options: tolerances and limits.

    The kernel is compiled with ``res`` once per process: a signature that holds a function
    is never cached (:mod:`kinopt._jit`).

    Example:
        >>> from numba import njit
        >>> @njit
        ... def rosenbrock_residual(x, args, r, jac):  # r = (10 (x1 - x0^2), 1 - x0), its J
        ...     r[0] = 10.0 * (x[1] - x[0] * x[0])
        ...     r[1] = 1.0 - x[0]
        ...     jac[0, 0], jac[0, 1], jac[1, 0], jac[1, 1] = -20.0 * x[0], 10.0, -1.0, 0.0
        >>> out = levenberg_marquardt(rosenbrock_residual, [-1.2, 1.0], 2)
        >>> out.success, bool(abs(out.x - 1.0).max() < 1e-10)
        (True, True)
    """
    start = solve_clock()
    opts = options or LMOptions()
    x = as_vector(x0, "x0")
    n = x.shape[0]
    m = as_int(m, "m", minimum=1)
    lo = as_bounds(lower, "lower", n, -np.inf)
    hi = as_bounds(upper, "upper", n, np.inf)
    if ((x < lo) | (x > hi)).any():
        raise KinoptError("x0 must lie within [lower, upper]")
    history = history_buffer(opts.max_iter, n)
    work = lm_workspace(m, n)
    xk, f, gnorm, nit, nfev, code = lm_kernel(res, args, x, m, lo, hi, opts.params, history, work)
    status = Status.from_code(code)
    return OptimizeResult(
        xk,
        float(f),
        float(gnorm),
        status,
        _MESSAGES[status],
        int(nit),
        int(nfev),
        solve_clock() - start,
        History.from_buffer(history, int(nit)),
    )
