r"""Strong-Wolfe line search: bracketing then zoom (Nocedal & Wright, Alg. 3.5 and 3.6).

Along a descent direction p from x the search works on the scalar function

.. math:: \phi(\alpha) = f(x + \alpha p), \qquad \phi'(\alpha) = \nabla f(x + \alpha p)^T p,

and returns a step :math:`\alpha > 0` satisfying the strong Wolfe conditions

.. math::
    \phi(\alpha) \le \phi(0) + c_1 \alpha \phi'(0)          \quad\text{(sufficient decrease)}

    |\phi'(\alpha)| \le c_2 |\phi'(0)|                        \quad\text{(curvature)}

with :math:`0 < c_1 < c_2 < 1`. The zoom phase interpolates a cubic through the values and
slopes at both ends of the bracket, safeguarded to the middle 80% of the bracket, falling
back to bisection. A trial point where f is not finite (outside a barrier's domain) counts as
"too far": the search backs off towards the last finite point. ``alpha_max`` caps every trial
(for a feasible-region boundary); when the cap is reached with sufficient decrease but the
slope still negative, the cap itself is returned, as in Alg. 3.5.

The objective is a Numba-compiled ``fun(x, args, g_out) -> f`` that writes the gradient into
``g_out``; the whole search runs compiled, with no Python call per trial.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from kinopt._jit import kernel, solve_clock
from kinopt._validate import FloatArray, as_vector
from kinopt.errors import KinoptError
from kinopt.result import Result
from kinopt.status import Status

__all__ = [
    "LS_MAX_EVAL",
    "LS_NON_FINITE",
    "LS_NOT_DESCENT",
    "LS_OK",
    "LS_ROUNDING",
    "LineSearchResult",
    "WolfeOptions",
    "WolfeParams",
    "line_search",
    "wolfe_search",
]

LS_OK = 0
LS_MAX_EVAL = 1
LS_NOT_DESCENT = 2
LS_NON_FINITE = 3
LS_ROUNDING = 4

_LS_STATUS = {
    LS_OK: Status.CONVERGED,
    LS_MAX_EVAL: Status.MAX_ITER,
    LS_NOT_DESCENT: Status.LINE_SEARCH_FAILED,
    LS_NON_FINITE: Status.NON_FINITE,
    LS_ROUNDING: Status.STALLED,
}
_LS_MESSAGES = {
    LS_OK: "strong Wolfe conditions satisfied",
    LS_MAX_EVAL: "evaluation limit reached before the Wolfe conditions held",
    LS_NOT_DESCENT: "p is not a descent direction (phi'(0) >= 0)",
    LS_NON_FINITE: "f is not finite at any trial step (or at alpha = 0)",
    LS_ROUNDING: "bracket shrank to rounding level: no acceptable step in floating point",
}

# Safeguard: an interpolated trial must lie in the middle (1 - 2*_SAFE) of the bracket.
_SAFE = 0.1


class WolfeParams(NamedTuple):
    """The kernel record of :class:`WolfeOptions` (same fields and meaning)."""

    c1: float
    c2: float
    max_eval: int


@dataclass(frozen=True, kw_only=True)
class WolfeOptions:
    """Options of the strong-Wolfe line search.

    Attributes:
        c1: sufficient-decrease constant, 0 < c1 < c2. Default 0.1 (the seed's choice).
        c2: curvature constant, c1 < c2 < 1. Default 0.4 (the seed's choice).
        max_eval: most function evaluations in one search, >= 2.
    """

    c1: float = 0.1
    c2: float = 0.4
    max_eval: int = 40

    def __post_init__(self) -> None:
        if not (0.0 < self.c1 < self.c2 < 1.0):
            raise KinoptError(
                "line search constants must satisfy 0 < c1 < c2 < 1, "
                f"got c1={self.c1}, c2={self.c2}"
            )
        if (
            isinstance(self.max_eval, bool)
            or not isinstance(self.max_eval, int)
            or self.max_eval < 2
        ):
            raise KinoptError(f"max_eval must be an integer >= 2, got {self.max_eval!r}")

    @property
    def params(self) -> WolfeParams:
        """The record the compiled kernels take."""
        return WolfeParams(float(self.c1), float(self.c2), int(self.max_eval))


@kernel
def _phi(
    fun: Any,
    args: Any,
    x: FloatArray,
    p: FloatArray,
    alpha: float,
    x_new: FloatArray,
    g_new: FloatArray,
) -> tuple[float, float]:
    """phi(alpha) and phi'(alpha); leaves x + alpha p in x_new and its gradient in g_new."""
    for i in range(x.shape[0]):
        x_new[i] = x[i] + alpha * p[i]
    f = fun(x_new, args, g_new)
    d = 0.0
    for i in range(x.shape[0]):
        d += g_new[i] * p[i]
    return f, d


@kernel
def _cubic_min(a: float, fa: float, da: float, b: float, fb: float, db: float) -> float:
    """Minimizer of the cubic matching phi, phi' at a and b (N&W eq. 3.59); NaN if none."""
    d1 = da + db - 3.0 * (fa - fb) / (a - b)
    rad = d1 * d1 - da * db
    if rad < 0.0:
        return np.nan
    d2 = np.sqrt(rad)
    if b < a:
        d2 = -d2
    denom = db - da + 2.0 * d2
    if denom == 0.0:
        return np.nan
    return b - (b - a) * (db + d2 - d1) / denom


@kernel
def wolfe_search(
    fun: Any,
    args: Any,
    x: FloatArray,
    p: FloatArray,
    f0: float,
    dphi0: float,
    alpha_init: float,
    alpha_max: float,
    params: WolfeParams,
    x_new: FloatArray,
    g_new: FloatArray,
) -> tuple[float, float, int, int]:
    """Compiled strong-Wolfe search (N&W Alg. 3.5/3.6).

    Args:
        fun, args: objective ``fun(x, args, g_out) -> f``.
        x: (n,) start; p: (n,) direction; f0 = f(x); dphi0 = grad f(x)' p (< 0).
        alpha_init: first trial step (> 0); alpha_max: cap on every trial (may be inf).
        params: c1, c2 and max_eval (:class:`WolfeParams`).
        x_new, g_new: (n,) work arrays; on success they hold x + alpha p and its gradient.

    Returns:
        (alpha, f(x + alpha p), status code LS_*, number of evaluations).
    """
    c1, c2, max_eval = params.c1, params.c2, params.max_eval
    if not (dphi0 < 0.0):
        return 0.0, f0, LS_NOT_DESCENT, 0
    if not np.isfinite(f0):
        return 0.0, f0, LS_NON_FINITE, 0
    a_prev = 0.0
    f_prev = f0
    d_prev = dphi0
    a = min(alpha_init, alpha_max)
    nfev = 0
    lo = 0.0
    hi = 0.0
    f_lo = f0
    d_lo = dphi0
    f_hi = 0.0
    d_hi = 0.0
    bracketed = False
    # Bracketing phase (Alg. 3.5).
    while nfev < max_eval:
        fa, da = _phi(fun, args, x, p, a, x_new, g_new)
        nfev += 1
        if not (np.isfinite(fa) and np.isfinite(da)):
            # Too far (outside the domain): back off towards the last finite point.
            a = a_prev + 0.5 * (a - a_prev)
            if a - a_prev <= 1e-16 * max(1.0, a):
                return 0.0, f0, LS_NON_FINITE, nfev
            continue
        if fa > f0 + c1 * a * dphi0 or (nfev > 1 and fa >= f_prev):
            lo, f_lo, d_lo = a_prev, f_prev, d_prev
            hi, f_hi, d_hi = a, fa, da
            bracketed = True
            break
        if abs(da) <= -c2 * dphi0:
            return a, fa, LS_OK, nfev
        if da >= 0.0:
            lo, f_lo, d_lo = a, fa, da
            hi, f_hi, d_hi = a_prev, f_prev, d_prev
            bracketed = True
            break
        if a >= alpha_max:
            # Sufficient decrease holds at the cap and phi still falls: take the cap.
            return a, fa, LS_OK, nfev
        a_prev, f_prev, d_prev = a, fa, da
        a = min(2.0 * a, alpha_max)
    if not bracketed:
        return 0.0, f0, LS_MAX_EVAL, nfev
    # Zoom phase (Alg. 3.6): invariant: lo satisfies sufficient decrease with the lowest f
    # found so far, and d_lo * (hi - lo) < 0.
    while nfev < max_eval:
        width = hi - lo
        if abs(width) <= 1e-15 * max(abs(lo), abs(hi)):
            return 0.0, f0, LS_ROUNDING, nfev
        a = _cubic_min(lo, f_lo, d_lo, hi, f_hi, d_hi)
        left = min(lo, hi) + _SAFE * abs(width)
        right = max(lo, hi) - _SAFE * abs(width)
        if not (left <= a <= right):
            a = 0.5 * (lo + hi)
        fa, da = _phi(fun, args, x, p, a, x_new, g_new)
        nfev += 1
        if not (np.isfinite(fa) and np.isfinite(da)):
            hi, f_hi, d_hi = a, np.inf, 0.0
            # Without finite data at hi the cubic is undefined: the next trial bisects.
            continue
        if fa > f0 + c1 * a * dphi0 or fa >= f_lo:
            hi, f_hi, d_hi = a, fa, da
        else:
            if abs(da) <= -c2 * dphi0:
                return a, fa, LS_OK, nfev
            if da * (hi - lo) >= 0.0:
                hi, f_hi, d_hi = lo, f_lo, d_lo
            lo, f_lo, d_lo = a, fa, da
    return 0.0, f0, LS_MAX_EVAL, nfev


@dataclass(frozen=True)
class LineSearchResult(Result):
    """Outcome of :func:`line_search`.

    Attributes:
        alpha: accepted step (0 on failure); x: (n,) x + alpha p; f, grad: f and grad f at x.
        nfev: evaluations used. status: CONVERGED where the strong Wolfe conditions hold,
            else MAX_ITER (the evaluation limit), LINE_SEARCH_FAILED (p not a descent
            direction), NON_FINITE or STALLED (the bracket at rounding level); ``success``
            and ``message`` say it. nit: trial steps (the evaluations after the one at x).
        time: seconds the call spent solving [s] (loading or compiling kernels not counted).
    """

    alpha: float
    x: FloatArray
    f: float
    grad: FloatArray
    nfev: int
    status: Status
    message: str
    time: float

    @property
    def nit(self) -> int:
        """Trial steps evaluated."""
        return self.nfev - 1


def line_search(
    fun: Callable[..., float],
    x: Any,
    p: Any,
    *,
    args: tuple[Any, ...] = (),
    alpha_init: float = 1.0,
    alpha_max: float = np.inf,
    options: WolfeOptions | None = None,
) -> LineSearchResult:
    """Strong-Wolfe line search from ``x`` along ``p`` for a compiled objective.

    Args:
        fun: Numba-compiled ``fun(x, args, g_out) -> f`` writing the gradient into g_out.
        x: (n,) start; p: (n,) descent direction.
        alpha_init: first trial step > 0; alpha_max: cap on the step (>= alpha_init not needed).
        options: c1, c2 and the evaluation limit.

    The search is compiled with ``fun`` once per process: a signature that holds a function
    is never cached (:mod:`kinopt._jit`).

    Example:
        >>> from numba import njit
        >>> @njit
        ... def quad(x, args, g):
        ...     g[0] = 2.0 * (x[0] - 3.0)
        ...     return (x[0] - 3.0) ** 2
        >>> res = line_search(quad, [0.0], [1.0])
        >>> res.success, 0.0 < res.alpha
        (True, True)
    """
    start = solve_clock()
    opts = options or WolfeOptions()
    xv = as_vector(x, "x")
    pv = as_vector(p, "p", xv.shape[0])
    if not (alpha_init > 0.0 and np.isfinite(alpha_init)):
        raise KinoptError(f"alpha_init must be a finite number > 0, got {alpha_init!r}")
    if not alpha_max > 0.0:
        raise KinoptError(f"alpha_max must be > 0 (inf allowed), got {alpha_max!r}")
    g0 = np.empty_like(xv)
    f0 = fun(xv, args, g0)
    x_new = np.empty_like(xv)
    g_new = np.empty_like(xv)
    alpha, f, code, nfev = wolfe_search(
        fun,
        args,
        xv,
        pv,
        f0,
        float(g0 @ pv),
        float(alpha_init),
        float(alpha_max),
        opts.params,
        x_new,
        g_new,
    )
    if code != LS_OK:
        x_new, g_new, f = xv.copy(), g0, f0
    return LineSearchResult(alpha, x_new, float(f), g_new, nfev + 1, _LS_STATUS[code],
                            _LS_MESSAGES[code], solve_clock() - start)  # fmt: skip
