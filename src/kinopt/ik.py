r"""Inverse kinematics: build the objective from a model and a target, solve, wrap the outcome.

For a planar arm the problem is the seed's least-squares fit

.. math:: \min_q d(q) = \tfrac12 \|F(q) - p\|^2, \qquad \nabla d(q) = J(q)^T (F(q) - p),

solved by BFGS (:mod:`kinopt.optimize.bfgs`) on d, or by Levenberg-Marquardt
(:mod:`kinopt.optimize.lm`) on the residual r(q) = F(q) - p. :func:`build_ik` makes the
inspectable problem; :func:`solve_ik` builds it, solves it, restarts when a solve ends short
of the target, and re-checks the outcome on the returned q.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, Literal

import numpy as np
from numba import njit

from kinopt._random import uniform_fill
from kinopt._validate import FloatArray, as_int, as_positive_float, as_vector, first_outside
from kinopt.errors import KinoptError
from kinopt.models.planar import PlanarArm
from kinopt.optimize.bfgs import BFGSOptions, bfgs_kernel, unbounded_step
from kinopt.optimize.lm import LMOptions, lm_kernel
from kinopt.optimize.result import History, history_buffer
from kinopt.status import CODE_NON_FINITE, Status

__all__ = [
    "IKProblem",
    "IKResult",
    "build_ik",
    "planar_ik_objective",
    "planar_ik_residual",
    "solve_ik",
]

Method = Literal["bfgs", "lm"]
_METHODS = ("bfgs", "lm")
TWO_PI = 2.0 * np.pi


@njit(cache=True)
def planar_ik_objective(q: FloatArray, args: tuple[FloatArray, FloatArray], g: FloatArray) -> float:
    """d(q) = 1/2 ||F(q) - p||^2 [m^2], gradient J' (F - p) [m^2/rad] into g; O(n), n sin/cos.

    args = (lengths (n,), target p (2,)). With P_i the position of joint i and r = F - p,
    column i of J is (F - P_i) turned by +90 degrees, so g_i = (F - P_i) x r (2-D cross).
    """
    lengths, target = args
    n = q.shape[0]
    prefix_y = np.empty(n)
    phi = 0.0
    x = 0.0
    y = 0.0
    for i in range(n):
        g[i] = x
        prefix_y[i] = y
        phi += q[i]
        x += lengths[i] * np.cos(phi)
        y += lengths[i] * np.sin(phi)
    rx = x - target[0]
    ry = y - target[1]
    tip_cross_r = x * ry - y * rx
    for i in range(n):
        g[i] = tip_cross_r - (g[i] * ry - prefix_y[i] * rx)
    return 0.5 * (rx * rx + ry * ry)


@njit(cache=True)
def planar_ik_residual(
    q: FloatArray, args: tuple[FloatArray, FloatArray], r: FloatArray, jac: FloatArray
) -> None:
    """r = F(q) - p (2,) [m] and its Jacobian (2, n) [m/rad]; args = (lengths, target)."""
    lengths, target = args
    n = q.shape[0]
    phi = 0.0
    for i in range(n):
        phi += q[i]
        jac[0, i] = -lengths[i] * np.sin(phi)
        jac[1, i] = lengths[i] * np.cos(phi)
    for i in range(n - 2, -1, -1):
        jac[0, i] += jac[0, i + 1]
        jac[1, i] += jac[1, i + 1]
    # The first column is the whole tip turned by +90 degrees: F = (J[1, 0], -J[0, 0]).
    r[0] = jac[1, 0] - target[0]
    r[1] = -jac[0, 0] - target[1]


@dataclass(frozen=True)
class IKProblem:
    """An inspectable IK problem: the compiled objective/residual and their arguments.

    Attributes:
        model: the arm.
        target: (2,) target position [m].
        args: the tuple the compiled functions take (lengths, target).
        m: number of residuals (2 for a planar position target).
        min_error: lower bound on the reachable position error [m]: the distance from the
            target to the workspace annulus [min_reach, reach] (0 when the target is inside).
            Joint limits can only make the true bound larger.
    """

    model: PlanarArm
    target: FloatArray
    args: tuple[FloatArray, FloatArray]
    m: int
    min_error: float

    def value(self, q: Any) -> float:
        """d(q) = 1/2 ||F(q) - p||^2 [m^2]."""
        return float(planar_ik_objective(self.model.check_q(q), self.args, np.empty(self.model.n)))

    def gradient(self, q: Any) -> FloatArray:
        """(n,) grad d(q) = J(q)' (F(q) - p) [m^2/rad]."""
        g = np.empty(self.model.n)
        planar_ik_objective(self.model.check_q(q), self.args, g)
        return g

    def residual(self, q: Any) -> tuple[FloatArray, FloatArray]:
        """(r (2,), J (2, n)): r = F(q) - p [m] and its Jacobian [m/rad]."""
        r = np.empty(self.m)
        jac = np.empty((self.m, self.model.n))
        planar_ik_residual(self.model.check_q(q), self.args, r, jac)
        return r, jac


def _checked_target(model: PlanarArm, target: Any) -> tuple[FloatArray, float]:
    """Validate (model, target); return the (2,) target and its distance to the workspace."""
    if not isinstance(model, PlanarArm):
        raise KinoptError(f"model must be a kinopt.PlanarArm, got {type(model).__name__}")
    p = as_vector(target, "target", 2)
    dist = math.hypot(p[0], p[1])
    return p, max(0.0, dist - model.reach, model.min_reach - dist)


def build_ik(model: PlanarArm, target: Any) -> IKProblem:
    """Build the IK problem for ``model`` and a (2,) ``target`` position [m]."""
    p, min_error = _checked_target(model, target)
    return IKProblem(model, p, (model.lengths, p), 2, min_error)


METHOD_BFGS = 0
METHOD_LM = 1
_METHOD_CODES = {"bfgs": METHOD_BFGS, "lm": METHOD_LM}

# Stationarity test of the IK solves: tiny, so that a degenerate minimum (a target on the
# workspace boundary, where the gradient vanishes like error^(3/2)) is iterated down to the
# error threshold instead of being declared stationary early.
_DEFAULT_GTOL = 1e-15
# Iterations continue until the error is this fraction of tol, so a success is accurate to
# near machine precision rather than just below tol.
_POLISH = 1e-3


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


@njit(cache=True, fastmath={"reassoc", "contract", "nsz", "arcp"})
def planar_ik_kernel(
    lengths: FloatArray,
    target: FloatArray,
    q0: FloatArray,
    lower: FloatArray,
    upper: FloatArray,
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
    history: FloatArray,
) -> tuple[FloatArray, float, float, bool, int, int, int, int]:
    """Compiled IK with restarts: attempt 0 from q0, then seeded uniform starts in the limits.

    Stops as soon as an attempt inside the limits has error <= accept_error. The best attempt
    (inside the limits first, then lowest error) is returned with its history in ``history``.
    Returns (q, d(q), ||grad d(q)||, q within the limits, nit, nfev, optimizer status code,
    attempts), with d and its gradient evaluated afresh at the returned q.
    """
    n = q0.shape[0]
    args = (lengths, target)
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
                planar_ik_objective,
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
                planar_ik_residual,
                args,
                x0,
                2,
                lower,
                upper,
                gtol,
                stop_error,
                xtol,
                max_iter,
                tau,
                work,
            )
        attempts += 1
        wrap_into_limits(q, lower, upper)
        inside = True
        for i in range(n):
            if not (lower[i] <= q[i] <= upper[i]):
                inside = False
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
    f = planar_ik_objective(best_q, args, g)
    gnorm = 0.0
    for i in range(n):
        gnorm += g[i] * g[i]
    return best_q, f, np.sqrt(gnorm), best_inside, best_nit, best_nfev, best_code, attempts


@dataclass(frozen=True)
class IKResult:
    """Outcome of :func:`solve_ik`; ``success`` is re-checked on the returned ``q``.

    Attributes:
        q: (n,) joint angles [rad] of the best attempt.
        success: position_error <= tol and q within the joint limits.
        status: why it ended (:class:`~kinopt.Status`); ``message`` says it in words.
        position_error: ||F(q) - target|| [m], recomputed on q.
        f: d(q) = 1/2 position_error^2 [m^2]; grad_norm: ||grad d(q)|| [m^2/rad].
        nit, nfev: iterations and evaluations of the returned attempt.
        attempts: solves run (1 + restarts used).
        method: "bfgs" or "lm".
        tol: the success threshold [m]; min_error: lower bound on any reachable error [m].
        optimizer_status: how the optimizer itself stopped on the returned attempt.
        history_rows: (nit+1, 5 + n) raw history rows; ``history`` is its typed view.
    """

    q: FloatArray
    success: bool
    status: Status
    position_error: float
    f: float
    grad_norm: float
    nit: int
    nfev: int
    attempts: int
    method: str
    tol: float
    min_error: float
    optimizer_status: Status
    history_rows: FloatArray = field(repr=False, compare=False)

    @cached_property
    def history(self) -> History:
        """Per-iteration record of the returned attempt (see :class:`~kinopt.optimize.History`)."""
        return History.from_buffer(self.history_rows, self.nit)

    @property
    def message(self) -> str:
        """What happened, in words a user can act on."""
        err = self.position_error
        if self.status is Status.CONVERGED:
            return f"reached the target: position error {err:.3g} m <= tol {self.tol:g} m"
        if self.status is Status.LIMITS_VIOLATED:
            return (
                f"best of {self.attempts} attempt(s) ends outside the joint limits (error "
                f"{err:.3g} m); use method='lm', which keeps every iterate inside the limits"
            )
        if self.status is Status.UNREACHABLE:
            closest = err <= self.min_error + self.tol
            return (
                f"target lies {self.min_error:.6g} m outside the workspace; returned "
                + ("the closest reachable configuration" if closest else "the closest one found")
                + f" (error {err:.6g} m)"
            )
        return (
            f"no attempt of {self.attempts} reached the target: best position error {err:.3g} m "
            f"> tol {self.tol:g} m (optimizer: {self.optimizer_status.value}); the target may be "
            "unreachable within the joint limits, or more restarts may find it"
        )


def solve_ik(
    model: PlanarArm,
    target: Any,
    *,
    q0: Any = None,
    method: Method = "bfgs",
    tol: float = 1e-9,
    max_iter: int = 200,
    restarts: int = 8,
    seed: int = 0,
    bfgs_options: BFGSOptions | None = None,
    lm_options: LMOptions | None = None,
) -> IKResult:
    """Solve F(q) = target for the joint angles q by minimizing d(q) = 1/2 ||F(q) - target||^2.

    Args:
        model: the arm (:class:`~kinopt.PlanarArm`).
        target: (2,) target position [m].
        q0: (n,) start [rad], inside the joint limits; default zeros (clipped into the limits).
        method: "bfgs" (the seed's BFGS with a strong-Wolfe line search) or "lm"
            (Levenberg-Marquardt on the residual, which keeps every iterate in the limits).
        tol: success threshold on the position error [m], > 0. Iterations go on until the
            error is 1000 times smaller (or no progress is possible), so a success is accurate
            to near machine precision, not just to tol.
        max_iter: most iterations per attempt (ignored when *_options is given).
        restarts: extra attempts from seeded random starts inside the limits, made only while
            no attempt has succeeded (0 disables them).
        seed: seed (integer >= 0) of the restarts' random stream.
        bfgs_options, lm_options: the optimizer's own options (line search constants, damping,
            iteration limit); their stopping thresholds are replaced by the IK ones.

    Returns:
        IKResult. An unreachable target gives ``status=UNREACHABLE`` with the closest
        configuration found, never a false success.

    Example:
        >>> import kinopt
        >>> arm = kinopt.PlanarArm([3, 2, 1, 1])
        >>> res = kinopt.solve_ik(arm, target=[0, 0], q0=[0.3, 0.3, 0.3, 0.3])
        >>> res.success, res.nit, bool(res.position_error < 1e-9)
        (True, 9, True)
        >>> kinopt.solve_ik(arm, target=[8, 0]).status.name
        'UNREACHABLE'
    """
    p, min_error = _checked_target(model, target)
    code = _METHOD_CODES.get(method, -1)
    if code < 0:
        raise KinoptError(f"method must be one of {_METHODS}, got {method!r}")
    tol = as_positive_float(tol, "tol")
    max_iter = as_int(max_iter, "max_iter", minimum=0)
    restarts = as_int(restarts, "restarts", minimum=0)
    seed = as_int(seed, "seed", minimum=0)
    lower, upper = model.lower, model.upper
    if q0 is None:
        start = np.clip(np.zeros(model.n), lower, upper)
    else:
        start = model.check_q(q0, "q0")
        i = first_outside(start, lower, upper)
        if i >= 0:
            raise KinoptError(
                f"q0 must lie within the joint limits; joint {i} has q0={start[i]} outside "
                f"[{lower[i]}, {upper[i]}]"
            )
    bopts = bfgs_options or _DEFAULT_BFGS
    lopts = lm_options or _DEFAULT_LM
    if bfgs_options is not None or lm_options is not None:
        max_iter = bopts.max_iter if code == METHOD_BFGS else lopts.max_iter
    ls = bopts.line_search
    history = history_buffer(max_iter, model.n)
    accept = max(tol, min_error + tol)
    q, f, gnorm, inside, nit, nfev, opt_code, attempts = planar_ik_kernel(
        model.lengths,
        p,
        start,
        lower,
        upper,
        code,
        accept,
        _POLISH * tol,
        _DEFAULT_GTOL,
        max_iter,
        restarts,
        seed,
        ls.c1,
        ls.c2,
        ls.max_eval,
        bopts.curvature_eps,
        bopts.initial_scaling,
        lopts.tau,
        lopts.xtol,
        history,
    )
    error = math.sqrt(2.0 * f) if f >= 0.0 else math.inf
    if not inside:
        status = Status.LIMITS_VIOLATED
    elif error <= tol:
        status = Status.CONVERGED
    elif min_error > tol:
        status = Status.UNREACHABLE
    elif opt_code == CODE_NON_FINITE or not math.isfinite(f):
        status = Status.NON_FINITE
    else:
        status = Status.LOCAL_MINIMUM
    return IKResult(
        q,
        status is Status.CONVERGED,
        status,
        error,
        f,
        gnorm,
        nit,
        nfev,
        attempts,
        method,
        tol,
        min_error,
        Status.from_code(opt_code),
        history[: nit + 1],
    )


_DEFAULT_BFGS = BFGSOptions()
_DEFAULT_LM = LMOptions()
