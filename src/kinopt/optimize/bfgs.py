r"""BFGS on the inverse Hessian with a strong-Wolfe line search (Nocedal & Wright, Alg. 6.1).

Each iteration takes the quasi-Newton direction :math:`p_k = -H_k \nabla f_k`, a step
:math:`\alpha_k` from :func:`~kinopt.optimize.linesearch.wolfe_search`, and updates

.. math::
    s_k = x_{k+1} - x_k, \quad y_k = \nabla f_{k+1} - \nabla f_k, \quad \rho_k = 1 / (y_k^T s_k),

    H_{k+1} = (I - \rho_k s_k y_k^T) H_k (I - \rho_k y_k s_k^T) + \rho_k s_k s_k^T ,

done in O(n^2). The update is skipped (and the skip recorded in the history) when the
curvature :math:`s_k^T y_k \le \epsilon \|s_k\| \|y_k\|` is not safely positive, which keeps
H positive definite. :math:`H_0 = I` as in the seed; ``initial_scaling`` rescales it to
:math:`(s_0^T y_0 / y_0^T y_0) I` before the first update (N&W eq. 6.20). If rounding ever makes
:math:`p_k` an ascent direction, H is reset to I.

Stops when :math:`\|\nabla f\| \le` ``gtol`` or :math:`f \le` ``f_target`` (a known lower bound
reached, e.g. 0 for a least-squares fit), or with a failure status.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, NamedTuple

import numpy as np

from kinopt._jit import kernel, solve_clock
from kinopt._validate import FloatArray, as_vector
from kinopt.errors import KinoptError
from kinopt.optimize._dense import copy_into, dot
from kinopt.optimize.linesearch import (
    LS_NON_FINITE,
    LS_OK,
    WolfeOptions,
    WolfeParams,
    wolfe_search,
)
from kinopt.optimize.result import OptimizeResult, history_buffer, record
from kinopt.result import History
from kinopt.status import (
    CODE_CONVERGED,
    CODE_LINE_SEARCH_FAILED,
    CODE_MAX_ITER,
    CODE_NON_FINITE,
    Status,
)

__all__ = ["BFGSOptions", "BFGSParams", "bfgs", "bfgs_kernel", "run_bfgs", "unbounded_step"]


class BFGSParams(NamedTuple):
    """The kernel record of :class:`BFGSOptions` (same fields and meaning)."""

    gtol: float
    f_target: float
    max_iter: int
    curvature_eps: float
    initial_scaling: bool
    boundary_fraction: float
    wolfe: WolfeParams


@dataclass(frozen=True, kw_only=True)
class BFGSOptions:
    """Options of :func:`bfgs`.

    Attributes:
        gtol: stop when the gradient norm is <= gtol (>= 0).
        f_target: stop when f <= f_target (a known lower bound; -inf disables it).
        max_iter: most iterations (>= 0).
        curvature_eps: skip the update unless s'y > curvature_eps * |s| |y| (in [0, 1)).
        initial_scaling: scale H_0 by s'y / y'y before the first update (N&W 6.20).
        boundary_fraction: with a step limit (a barrier's domain), each line search stops at
            this fraction of the distance to the boundary, in (0, 1).
        line_search: the strong-Wolfe search's c1, c2 and evaluation limit.
    """

    gtol: float = 1e-10
    f_target: float = -np.inf
    max_iter: int = 200
    curvature_eps: float = 1e-12
    initial_scaling: bool = False
    boundary_fraction: float = 0.995
    line_search: WolfeOptions = field(default_factory=WolfeOptions)

    def __post_init__(self) -> None:
        if not (self.gtol >= 0.0 and np.isfinite(self.gtol)):
            raise KinoptError(f"gtol must be a finite number >= 0, got {self.gtol!r}")
        if np.isnan(self.f_target):
            raise KinoptError("f_target must be a number or -inf, got NaN")
        if (
            isinstance(self.max_iter, bool)
            or not isinstance(self.max_iter, int)
            or self.max_iter < 0
        ):
            raise KinoptError(f"max_iter must be an integer >= 0, got {self.max_iter!r}")
        if not (0.0 < self.boundary_fraction < 1.0):
            raise KinoptError(
                f"boundary_fraction must be in (0, 1), got {self.boundary_fraction!r}"
            )
        if not (0.0 <= self.curvature_eps < 1.0):
            raise KinoptError(f"curvature_eps must be in [0, 1), got {self.curvature_eps!r}")

    @property
    def params(self) -> BFGSParams:
        """The record the compiled kernels take."""
        return BFGSParams(
            float(self.gtol),
            float(self.f_target),
            int(self.max_iter),
            float(self.curvature_eps),
            bool(self.initial_scaling),
            float(self.boundary_fraction),
            self.line_search.params,
        )


@kernel
def bfgs_kernel(
    fun: Any,
    step_limit: Any,
    args: Any,
    x0: FloatArray,
    params: BFGSParams,
    history: FloatArray,
) -> tuple[FloatArray, float, float, int, int, int]:
    """Compiled BFGS with the options record ``params``; ``history`` is a :func:`history_buffer`.

    ``step_limit(x, p, args) -> alpha`` gives the largest step along p that stays in f's
    domain (inf if unbounded); each line search is capped at boundary_fraction times it.

    Returns (x, f, grad_norm, nit, nfev, status code).
    """
    gtol, f_target, max_iter = params.gtol, params.f_target, params.max_iter
    n = x0.shape[0]
    x = x0.copy()
    g = np.empty(n)
    x_new = np.empty(n)
    g_new = np.empty(n)
    p = np.empty(n)
    hy = np.empty(n)
    h = np.eye(n)
    f = fun(x, args, g)
    nfev = 1
    gnorm = np.sqrt(dot(g, g))
    record(history, 0, f, gnorm, 0.0, 0.0, False, x)
    if not (np.isfinite(f) and np.isfinite(gnorm)):
        return x, f, gnorm, 0, nfev, CODE_NON_FINITE
    nit = 0
    status = CODE_MAX_ITER
    first = True
    while True:
        if gnorm <= gtol or f <= f_target:
            status = CODE_CONVERGED
            break
        if nit >= max_iter:
            break
        # p = -H g
        dphi0 = 0.0
        for i in range(n):
            t = 0.0
            for j in range(n):
                t -= h[i, j] * g[j]
            p[i] = t
            dphi0 += t * g[i]
        if not (dphi0 < 0.0):
            # Rounding lost positive definiteness: restart from steepest descent.
            h[:, :] = 0.0
            dphi0 = 0.0
            for i in range(n):
                h[i, i] = 1.0
                p[i] = -g[i]
                dphi0 -= g[i] * g[i]
        alpha_max = params.boundary_fraction * step_limit(x, p, args)
        alpha, f_new, ls, ne = wolfe_search(
            fun, args, x, p, f, dphi0, 1.0, alpha_max, params.wolfe, x_new, g_new
        )
        nfev += ne
        if ls != LS_OK:
            status = CODE_NON_FINITE if ls == LS_NON_FINITE else CODE_LINE_SEARCH_FAILED
            break
        # s = x_new - x (kept in p), y = g_new - g (kept in g, then swapped below).
        sy = 0.0
        ss = 0.0
        yy = 0.0
        for i in range(n):
            s_i = x_new[i] - x[i]
            y_i = g_new[i] - g[i]
            p[i] = s_i
            g[i] = y_i
            sy += s_i * y_i
            ss += s_i * s_i
            yy += y_i * y_i
        skipped = not (sy > params.curvature_eps * np.sqrt(ss * yy))
        if not skipped:
            if first and params.initial_scaling:
                scale = sy / yy
                for i in range(n):
                    for j in range(n):
                        h[i, j] *= scale
            first = False
            rho = 1.0 / sy
            yhy = 0.0
            for i in range(n):
                t = 0.0
                for j in range(n):
                    t += h[i, j] * g[j]
                hy[i] = t
                yhy += g[i] * t
            coef = rho * rho * yhy + rho
            for i in range(n):
                for j in range(n):
                    h[i, j] += coef * p[i] * p[j] - rho * (hy[i] * p[j] + p[i] * hy[j])
        copy_into(x, x_new)
        copy_into(g, g_new)
        f = f_new
        gnorm = np.sqrt(dot(g, g))
        nit += 1
        record(history, nit, f, gnorm, np.sqrt(ss), alpha, skipped, x)
    return x, f, gnorm, nit, nfev, status


@kernel
def unbounded_step(x: FloatArray, p: FloatArray, args: Any) -> float:
    """The step limit of an objective defined everywhere: +inf."""
    return np.inf


_MESSAGES = {
    Status.CONVERGED: "converged: gradient norm <= gtol or f <= f_target",
    Status.MAX_ITER: "stopped: max_iter iterations without convergence",
    Status.LINE_SEARCH_FAILED: "stopped: the line search found no strong-Wolfe step "
    "(usually rounding level reached)",
    Status.NON_FINITE: "stopped: f or its gradient is not finite",
}


def bfgs(
    fun: Callable[..., float],
    x0: Any,
    *,
    args: tuple[Any, ...] = (),
    step_limit: Callable[..., float] | None = None,
    options: BFGSOptions | None = None,
) -> OptimizeResult:
    """Minimize a compiled objective by BFGS.

    Args:
        fun: Numba-compiled ``fun(x, args, g_out) -> f`` that writes the gradient into g_out.
        x0: (n,) start, inside f's domain.
        args: extra arguments passed to ``fun`` (a tuple of arrays and numbers).
        step_limit: Numba-compiled ``step_limit(x, p, args) -> alpha``, the largest step from x
            along p that stays in f's domain (for a barrier); None: f is defined everywhere.
        options: tolerances, limits and the line search's constants.

    The kernel is compiled with ``fun`` once per process: a signature that holds a function
    is never cached (:mod:`kinopt._jit`). A library callback calls :func:`run_bfgs` with
    its own cached entry instead.

    Example:
        >>> from numba import njit
        >>> @njit
        ... def bowl(x, args, g):  # (x0 - 1)^2 + 10 (x1 + 2)^2 and its gradient into g
        ...     g[0] = 2.0 * (x[0] - 1.0)
        ...     g[1] = 20.0 * (x[1] + 2.0)
        ...     return (x[0] - 1.0) ** 2 + 10.0 * (x[1] + 2.0) ** 2
        >>> res = bfgs(bowl, [0.0, 0.0])
        >>> res.success, bool(abs(res.x - [1.0, -2.0]).max() < 1e-8)
        (True, True)
    """
    start = solve_clock()
    opts = options or BFGSOptions()
    x = as_vector(x0, "x0")
    history = history_buffer(opts.max_iter, x.shape[0])
    out = bfgs_kernel(fun, step_limit or unbounded_step, args, x, opts.params, history)
    return _result(out, history, start)


def run_bfgs(
    entry: Callable[..., Any],
    x0: Any,
    *,
    args: tuple[Any, ...] = (),
    options: BFGSOptions | None = None,
) -> OptimizeResult:
    """:func:`bfgs` through a compiled entry ``entry(args, x0, params, history)`` that
    returns :func:`bfgs_kernel`'s tuple for one objective and step limit, such as

    .. code-block:: python

        @kernel
        def my_bfgs(args, x0, params, history):
            return bfgs_kernel(static(my_fun), static(unbounded_step), args, x0, params, history)

    (cached, since no function reaches it as an argument, and the functions it hands on go
    through :func:`kinopt._intrinsics.static`: :mod:`kinopt._jit`).
    """
    start = solve_clock()
    opts = options or BFGSOptions()
    x = as_vector(x0, "x0")
    history = history_buffer(opts.max_iter, x.shape[0])
    return _result(entry(args, x, opts.params, history), history, start)


def _result(out: tuple[FloatArray, float, float, int, int, int], history: FloatArray,
            start: float) -> OptimizeResult:  # fmt: skip
    """The :class:`OptimizeResult` of :func:`bfgs_kernel`'s tuple and history buffer, for a
    call that began at ``start`` (:func:`~kinopt._jit.solve_clock`)."""
    xk, f, gnorm, nit, nfev, code = out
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
