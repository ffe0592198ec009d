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
import time
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, Literal

import numpy as np
from numba import njit

from kinopt._random import uniform_fill
from kinopt._validate import FloatArray, as_int, as_positive_float, as_vector, first_outside
from kinopt.errors import KinoptError
from kinopt.ik_kernel import METHOD_BFGS, METHOD_LM, restart_kernel
from kinopt.models.planar import PlanarArm, planar_jacobian
from kinopt.models.serial import SerialChain, serial_fk_jacobian
from kinopt.optimize.bfgs import BFGSOptions
from kinopt.optimize.lm import LMOptions
from kinopt.optimize.result import History, history_buffer
from kinopt.pose import left_jacobian_inverse_coefficient, so3_log_scalars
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
    planar_jacobian(lengths, q, jac)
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


_METHOD_CODES = {"bfgs": METHOD_BFGS, "lm": METHOD_LM}

# Stationarity test of the IK solves: tiny, so that a degenerate minimum (a target on the
# workspace boundary, where the gradient vanishes like error^(3/2)) is iterated down to the
# error threshold instead of being declared stationary early.
_DEFAULT_GTOL = 1e-15
# Iterations continue until the error is this fraction of tol, so a success is accurate to
# near machine precision rather than just below tol.
_POLISH = 1e-3


@njit(cache=True)
def planar_ik_kernel(
    lengths: FloatArray,
    target: FloatArray,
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
    """:func:`~kinopt.ik_kernel.restart_kernel` for a planar arm (args = (lengths, target))."""
    return restart_kernel(
        planar_ik_objective,
        planar_ik_residual,
        (lengths, target),
        2,
        q0,
        lower,
        upper,
        wrap,
        method,
        accept_error,
        stop_error,
        gtol,
        max_iter,
        restarts,
        seed,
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


@njit(cache=True)
def spatial_ik_residual(q: FloatArray, args: Any, r: FloatArray, jac: FloatArray) -> None:
    """Pose residual of a serial chain: r = (p - p_t [m], w log(R R_t')^v [m]) and its Jacobian.

    args = (origins, axes, types, tip, target (4, 4), weight [m/rad], scratch (6, n)); with
    m = 3 residual rows only the position is used. The rotation rows are w J_l^{-1}(rho) J_w,
    exact, so BFGS gets the true gradient and LM the true Jacobian.
    """
    origins, axes, types, tip, target, weight, scratch = args
    n = q.shape[0]
    m = r.shape[0]
    full = jac if m == 6 else scratch
    pose = scratch[:4, n : n + 4]
    serial_fk_jacobian(origins, axes, types, tip, q, pose, full, True)
    r[0] = pose[0, 3] - target[0, 3]
    r[1] = pose[1, 3] - target[1, 3]
    r[2] = pose[2, 3] - target[2, 3]
    if m == 3:
        for i in range(3):
            for k in range(n):
                jac[i, k] = full[i, k]
        return
    # E = R R_t'
    e00 = pose[0, 0] * target[0, 0] + pose[0, 1] * target[0, 1] + pose[0, 2] * target[0, 2]
    e01 = pose[0, 0] * target[1, 0] + pose[0, 1] * target[1, 1] + pose[0, 2] * target[1, 2]
    e02 = pose[0, 0] * target[2, 0] + pose[0, 1] * target[2, 1] + pose[0, 2] * target[2, 2]
    e10 = pose[1, 0] * target[0, 0] + pose[1, 1] * target[0, 1] + pose[1, 2] * target[0, 2]
    e11 = pose[1, 0] * target[1, 0] + pose[1, 1] * target[1, 1] + pose[1, 2] * target[1, 2]
    e12 = pose[1, 0] * target[2, 0] + pose[1, 1] * target[2, 1] + pose[1, 2] * target[2, 2]
    e20 = pose[2, 0] * target[0, 0] + pose[2, 1] * target[0, 1] + pose[2, 2] * target[0, 2]
    e21 = pose[2, 0] * target[1, 0] + pose[2, 1] * target[1, 1] + pose[2, 2] * target[1, 2]
    e22 = pose[2, 0] * target[2, 0] + pose[2, 1] * target[2, 1] + pose[2, 2] * target[2, 2]
    theta, x, y, z = so3_log_scalars(e00, e01, e02, e10, e11, e12, e20, e21, e22)
    c = left_jacobian_inverse_coefficient(theta)
    t2 = theta * theta
    # J_l^{-1} = I - 1/2 [rho]x + c (rho rho' - theta^2 I)
    j00 = 1.0 + c * (x * x - t2)
    j01 = 0.5 * z + c * x * y
    j02 = -0.5 * y + c * x * z
    j10 = -0.5 * z + c * y * x
    j11 = 1.0 + c * (y * y - t2)
    j12 = 0.5 * x + c * y * z
    j20 = 0.5 * y + c * z * x
    j21 = -0.5 * x + c * z * y
    j22 = 1.0 + c * (z * z - t2)
    r[3] = weight * x
    r[4] = weight * y
    r[5] = weight * z
    for k in range(n):
        wx, wy, wz = full[3, k], full[4, k], full[5, k]
        jac[3, k] = weight * (j00 * wx + j01 * wy + j02 * wz)
        jac[4, k] = weight * (j10 * wx + j11 * wy + j12 * wz)
        jac[5, k] = weight * (j20 * wx + j21 * wy + j22 * wz)


@njit(cache=True)
def spatial_ik_objective6(q: FloatArray, args: Any, g: FloatArray) -> float:
    """1/2 ||r||^2 of the 6-row pose residual, gradient J' r into g."""
    return _objective_from_residual(q, args, g, 6)


@njit(cache=True)
def spatial_ik_objective3(q: FloatArray, args: Any, g: FloatArray) -> float:
    """1/2 ||r||^2 of the 3-row position residual, gradient J' r into g."""
    return _objective_from_residual(q, args, g, 3)


@njit(cache=True)
def _objective_from_residual(q: FloatArray, args: Any, g: FloatArray, m: int) -> float:
    n = q.shape[0]
    r = np.empty(m)
    jac = np.empty((m, n))
    spatial_ik_residual(q, args, r, jac)
    f = 0.0
    for i in range(m):
        f += r[i] * r[i]
    for k in range(n):
        t = 0.0
        for i in range(m):
            t += jac[i, k] * r[i]
        g[k] = t
    return 0.5 * f


@njit(cache=True)
def pose_errors(
    origins: FloatArray,
    axes: FloatArray,
    types: np.ndarray,
    tip: FloatArray,
    q: FloatArray,
    target: FloatArray,
) -> tuple[float, float]:
    """(position error [m], geodesic rotation error [rad]) of the chain at q against target."""
    pose = np.empty((4, 4))
    serial_fk_jacobian(origins, axes, types, tip, q, pose, np.empty((6, 0)), False)
    dx = pose[0, 3] - target[0, 3]
    dy = pose[1, 3] - target[1, 3]
    dz = pose[2, 3] - target[2, 3]
    e = np.empty(9)
    for i in range(3):
        for j in range(3):
            e[3 * i + j] = (
                pose[i, 0] * target[j, 0] + pose[i, 1] * target[j, 1] + pose[i, 2] * target[j, 2]
            )
    theta = so3_log_scalars(e[0], e[1], e[2], e[3], e[4], e[5], e[6], e[7], e[8])[0]
    return np.sqrt(dx * dx + dy * dy + dz * dz), theta


@njit(cache=True)
def spatial_ik_kernel(
    origins: FloatArray,
    axes: FloatArray,
    types: np.ndarray,
    tip: FloatArray,
    target: FloatArray,
    weight: float,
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
) -> tuple[FloatArray, float, float, bool, int, int, int, int, float, float]:
    """:func:`~kinopt.ik_kernel.restart_kernel` for a serial chain (m = 6 pose, 3 position).

    Also returns the position and rotation errors of the returned q, recomputed from FK.
    """
    args = (origins, axes, types, tip, target, weight, np.empty((6, q0.shape[0] + 4)))
    if m == 6:
        q, f, g, inside, nit, nfev, code, attempts = restart_kernel(
            spatial_ik_objective6,
            spatial_ik_residual,
            args,
            6,
            q0,
            lower,
            upper,
            wrap,
            method,
            accept_error,
            stop_error,
            gtol,
            max_iter,
            restarts,
            seed,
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
    else:
        q, f, g, inside, nit, nfev, code, attempts = restart_kernel(
            spatial_ik_objective3,
            spatial_ik_residual,
            args,
            3,
            q0,
            lower,
            upper,
            wrap,
            method,
            accept_error,
            stop_error,
            gtol,
            max_iter,
            restarts,
            seed,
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
    pos, rot = pose_errors(origins, axes, types, tip, q, target)
    return q, f, g, inside, nit, nfev, code, attempts, pos, rot


@dataclass(frozen=True)
class IKResult:
    """Outcome of :func:`solve_ik`; ``success`` is re-checked on the returned ``q``.

    Attributes:
        q: (n,) joint values [rad or m] of the best attempt.
        success: position_error <= tol, rotation_error <= rotation_tol and q within the limits.
        status: why it ended (:class:`~kinopt.Status`); ``message`` says it in words.
        position_error: ||p(q) - p_target|| [m], recomputed on q.
        rotation_error: geodesic angle between R(q) and the target rotation [rad], recomputed
            on q; 0 for planar arms and position-only targets (no orientation asked for).
        f: 1/2 ||r(q)||^2 of the solved residual; grad_norm: ||grad f(q)||.
        nit, nfev: iterations and evaluations of the returned attempt.
        attempts: solves run (1 + restarts used).
        method: "bfgs" or "lm".
        tol, rotation_tol: the success thresholds [m], [rad]; min_error: lower bound on any
            reachable position error [m] (planar arms; 0 where unknown).
        optimizer_status: how the optimizer itself stopped on the returned attempt.
        solutions: (k, n) distinct successful solutions sorted by distance to q0 (with
            ``all_solutions=True``; otherwise empty).
        history_rows: (nit+1, 5 + n) raw history rows; ``history`` is its typed view.
    """

    q: FloatArray
    success: bool
    status: Status
    position_error: float
    rotation_error: float
    f: float
    grad_norm: float
    nit: int
    nfev: int
    attempts: int
    method: str
    tol: float
    rotation_tol: float
    min_error: float
    optimizer_status: Status
    solutions: FloatArray = field(repr=False, compare=False)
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
            return f"reached the target: position error {err:.3g} m <= tol {self.tol:g} m" + (
                f", rotation error {self.rotation_error:.3g} rad" if self.rotation_error else ""
            )
        if self.status is Status.TARGET_LOST:
            return (
                f"solved (error {err:.3g} m) but only by a jump larger than the tracker's "
                "max_step: the target is lost; the tracker keeps its configuration"
            )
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
            f"no attempt of {self.attempts} reached the target: best position error {err:.3g} m, "
            f"rotation error {self.rotation_error:.3g} rad (tol {self.tol:g} m, "
            f"{self.rotation_tol:g} rad; optimizer: {self.optimizer_status.value}); the target "
            "may be unreachable within the joint limits, or more restarts may find it"
        )


def _start(model: PlanarArm | SerialChain, q0: Any) -> FloatArray:
    lower, upper = model.lower, model.upper
    if q0 is None:
        if isinstance(model, PlanarArm):
            return np.clip(np.zeros(model.n), lower, upper)
        both = np.isfinite(lower) & np.isfinite(upper)
        mid = 0.5 * (np.where(both, lower, 0.0) + np.where(both, upper, 0.0))
        return np.clip(mid, lower, upper)
    start = model.check_q(q0, "q0")
    i = first_outside(start, lower, upper)
    if i >= 0:
        raise KinoptError(
            f"q0 must lie within the joint limits; joint {i} has q0={start[i]} outside "
            f"[{lower[i]}, {upper[i]}]"
        )
    return start


def solve_ik(
    model: PlanarArm | SerialChain,
    target: Any,
    *,
    q0: Any = None,
    method: Method = "bfgs",
    orientation: Literal["full"] | None = "full",
    orientation_weight: float = 0.5,
    tol: float = 1e-9,
    rotation_tol: float = 1e-9,
    max_iter: int | None = None,
    restarts: int = 8,
    seed: int = 0,
    timeout: float | None = None,
    all_solutions: bool = False,
    bfgs_options: BFGSOptions | None = None,
    lm_options: LMOptions | None = None,
) -> IKResult:
    """Solve inverse kinematics by minimizing 1/2 ||r(q)||^2 of the target residual r.

    Args:
        model: a :class:`~kinopt.PlanarArm` or a :class:`~kinopt.SerialChain`.
        target: planar arm: (2,) position [m]. Serial chain: a 4x4 homogeneous pose in the
            base frame (build one with :func:`kinopt.pose`), or a (3,) position with
            ``orientation=None``.
        q0: (n,) start, inside the joint limits; default: zeros for a planar arm, the middle
            of the limits (0 where unlimited) for a chain.
        method: "bfgs" (BFGS with a strong-Wolfe line search on 1/2 ||r||^2) or "lm"
            (Levenberg-Marquardt on r, which keeps every iterate inside the limits).
        orientation: "full" solves the 6-D pose; None only the position (chains only).
        orientation_weight: w [m/rad] in r = (p - p_t, w log(R R_t')); > 0.
        tol, rotation_tol: success thresholds on the position [m] and rotation [rad] errors.
            Iterations go on until the residual is 1000 times smaller, so a success is
            accurate to near machine precision.
        max_iter: most iterations per attempt (ignored when *_options is given); default 200
            for a planar arm, 30 for a chain, where a restart beats iterating on (measured in
            benchmarks/RESULTS.md).
        restarts: extra attempts from seeded random starts inside the limits, made only while
            no attempt has succeeded (with all_solutions, all are made).
        seed: seed (integer >= 0) of the restarts' random stream.
        timeout: wall-clock budget [s] for the restarts, read between compiled batches of 8
            attempts (the first batch always runs); None: no budget.
        all_solutions: run every attempt and return the distinct solutions found in
            ``solutions``, sorted by distance to q0 (q is the nearest one).
        bfgs_options, lm_options: the optimizer's own options (line search constants,
            damping, iteration limit); their stopping thresholds are replaced by the IK ones.

    Returns:
        IKResult. An unreachable target gives ``UNREACHABLE`` (planar arms, with the closest
        configuration) or ``LOCAL_MINIMUM``, never a false success.

    Example:
        >>> import kinopt
        >>> arm = kinopt.PlanarArm([3, 2, 1, 1])
        >>> res = kinopt.solve_ik(arm, target=[0, 0], q0=[0.3, 0.3, 0.3, 0.3])
        >>> res.success, res.nit, bool(res.position_error < 1e-9)
        (True, 9, True)
        >>> kinopt.solve_ik(arm, target=[8, 0]).status.name
        'UNREACHABLE'
    """
    code = _METHOD_CODES.get(method, -1)
    if code < 0:
        raise KinoptError(f"method must be one of {_METHODS}, got {method!r}")
    tol = as_positive_float(tol, "tol")
    rotation_tol = as_positive_float(rotation_tol, "rotation_tol")
    if max_iter is None:
        max_iter = 30 if isinstance(model, SerialChain) else 200
    max_iter = as_int(max_iter, "max_iter", minimum=0)
    restarts = as_int(restarts, "restarts", minimum=0)
    seed = as_int(seed, "seed", minimum=0)
    if timeout is not None:
        timeout = as_positive_float(timeout, "timeout")
    if isinstance(model, SerialChain):
        return _solve_spatial(
            model,
            target,
            q0,
            code,
            method,
            orientation,
            orientation_weight,
            tol,
            rotation_tol,
            max_iter,
            restarts,
            seed,
            timeout,
            all_solutions,
            bfgs_options,
            lm_options,
        )
    p, min_error = _checked_target(model, target)
    start = _start(model, q0)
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
        model.lower,
        model.upper,
        _NO_WRAP.get(model.n),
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
        lopts.stall_window,
        lopts.stall_ratio,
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
        0.0,
        f,
        gnorm,
        nit,
        nfev,
        attempts,
        method,
        tol,
        rotation_tol,
        min_error,
        Status.from_code(opt_code),
        _EMPTY.get(model.n),
        history[: nit + 1],
    )


class _ZerosCache:
    """Read-only per-size constant arrays (no allocation per call)."""

    def __init__(self, make: Any) -> None:
        self._make = make
        self._cache: dict[int, np.ndarray] = {}

    def get(self, n: int) -> np.ndarray:
        arr = self._cache.get(n)
        if arr is None:
            arr = self._make(n)
            arr.setflags(write=False)
            self._cache[n] = arr
        return arr


_NO_WRAP = _ZerosCache(lambda n: np.zeros(n, dtype=np.bool_))
_EMPTY = _ZerosCache(lambda n: np.empty((0, n)))


def _spatial_target(
    chain: SerialChain, target: Any, orientation: str | None
) -> tuple[FloatArray, int]:
    if orientation is None:
        arr = np.asarray(target, dtype=np.float64)
        if arr.shape == (4, 4):
            arr = arr[:3, 3]
        p = as_vector(arr, "target", 3)
        t = np.eye(4)
        t[:3, 3] = p
        return t, 3
    if orientation != "full":
        raise KinoptError(f"orientation must be 'full' or None, got {orientation!r}")
    try:
        arr = np.asarray(target, dtype=np.float64)
    except (TypeError, ValueError):
        arr = np.empty(0)
    if arr.shape != (4, 4):
        raise KinoptError(
            "target must be a 4x4 homogeneous pose (use kinopt.pose(position, wxyz=...)), or "
            f"pass orientation=None for a (3,) position; got {np.shape(arr)}"
        )
    from kinopt.models.serial import _checked_transform

    return _checked_transform(arr, "target"), 6


def _solve_spatial(
    chain: SerialChain,
    target: Any,
    q0: Any,
    code: int,
    method: str,
    orientation: str | None,
    weight: float,
    tol: float,
    rotation_tol: float,
    max_iter: int,
    restarts: int,
    seed: int,
    timeout: float | None,
    all_solutions: bool,
    bfgs_options: BFGSOptions | None,
    lm_options: LMOptions | None,
) -> IKResult:
    weight = as_positive_float(weight, "orientation_weight")
    t_target, m = _spatial_target(chain, target, orientation)
    start = _start(chain, q0)
    bopts = bfgs_options or _DEFAULT_BFGS
    lopts = lm_options or _DEFAULT_LM_CHAIN
    if bfgs_options is not None or lm_options is not None:
        max_iter = bopts.max_iter if code == METHOD_BFGS else lopts.max_iter
    ls = bopts.line_search
    origins, axes, types, tip = chain.kernel_data
    wrap = chain.continuous
    accept = min(tol, weight * rotation_tol) if m == 6 else tol
    deadline = None if timeout is None else time.perf_counter() + timeout

    def attempt(x0: FloatArray, n_restarts: int, attempt_seed: int) -> tuple[Any, FloatArray]:
        history = history_buffer(max_iter, chain.n)
        out = spatial_ik_kernel(
            origins,
            axes,
            types,
            tip,
            t_target,
            weight,
            m,
            x0,
            chain.lower,
            chain.upper,
            wrap,
            code,
            accept,
            _POLISH * accept,
            _DEFAULT_GTOL,
            max_iter,
            n_restarts,
            attempt_seed,
            ls.c1,
            ls.c2,
            ls.max_eval,
            bopts.curvature_eps,
            bopts.initial_scaling,
            lopts.tau,
            lopts.xtol,
            lopts.stall_window,
            lopts.stall_ratio,
            history,
        )
        return out, history

    def ok(out: Any, q: FloatArray) -> bool:
        return bool(out[3]) and out[8] <= tol and (m == 3 or out[9] <= rotation_tol)

    found: list[tuple[Any, FloatArray]] = []  # (kernel output, history) per distinct solution
    if deadline is not None and not all_solutions:
        # Compiled batches of attempts (the first from q0), until success or the budget ends.
        out, history = attempt(start, min(restarts, _TIMEOUT_BATCH - 1), seed)
        attempts = out[7]
        best_pair = (out, history)
        while not ok(out, out[0]) and attempts <= restarts and time.perf_counter() < deadline:
            batch = min(_TIMEOUT_BATCH, restarts + 1 - attempts)
            if batch <= 0:
                break
            x0 = np.empty(chain.n)
            uniform_fill(np.uint64(seed + 7919 * attempts), *_start_box(chain), x0)
            out, history = attempt(x0, batch - 1, seed + attempts)
            attempts += out[7]
            if ok(out, out[0]) or out[1] < best_pair[0][1]:
                best_pair = (out, history)
        out, history = best_pair
        out = (*out[:7], attempts, *out[8:])
    elif all_solutions:
        # Attempts one at a time (Python between them), to collect the solution set.
        rng = np.random.default_rng(seed)
        best: tuple[Any, FloatArray] | None = None
        attempts = 0
        for k in range(restarts + 1):
            if k > 0 and deadline is not None and time.perf_counter() > deadline:
                break
            x0 = start if k == 0 else chain.random_configuration(rng)
            out, history = attempt(x0, 0, seed)
            attempts += 1
            if ok(out, out[0]):
                if not any(np.abs(_angle_diff(out[0], o[0], wrap)).max() < 1e-6 for o, _ in found):
                    found.append((out, history))
                if not all_solutions:
                    break
            elif best is None or out[1] < best[0][1]:
                best = (out, history)
        if found:
            found.sort(key=lambda oh: float(np.linalg.norm(_angle_diff(oh[0][0], start, wrap))))
            best = found[0]
        assert best is not None
        out, history = best
        out = (*out[:7], attempts, *out[8:])
    else:
        out, history = attempt(start, restarts, seed)
    q, f, gnorm, inside, nit, nfev, opt_code, attempts, pos, rot = out
    if m == 3:
        rot = 0.0
    if not inside:
        status = Status.LIMITS_VIOLATED
    elif pos <= tol and (m == 3 or rot <= rotation_tol):
        status = Status.CONVERGED
    elif opt_code == CODE_NON_FINITE or not math.isfinite(f):
        status = Status.NON_FINITE
    else:
        status = Status.LOCAL_MINIMUM
    sols = (
        np.array([o[0] for o, _ in found]).reshape(-1, chain.n)
        if all_solutions
        else _EMPTY.get(chain.n)
    )
    return IKResult(
        q,
        status is Status.CONVERGED,
        status,
        pos,
        rot,
        float(f),
        float(gnorm),
        int(nit),
        int(nfev),
        int(attempts),
        method,
        tol,
        rotation_tol,
        0.0,
        Status.from_code(opt_code),
        sols,
        history[: nit + 1],
    )


def _start_box(chain: SerialChain) -> tuple[FloatArray, FloatArray]:
    """Where random starts are drawn: the limits, [-pi, pi] where a joint is unlimited."""
    lo = np.where(np.isfinite(chain.lower), chain.lower, -np.pi)
    hi = np.where(np.isfinite(chain.upper), chain.upper, np.pi)
    return lo, hi


def _angle_diff(a: FloatArray, b: FloatArray, wrap: np.ndarray) -> FloatArray:
    d = a - b
    return np.where(wrap, np.mod(d + np.pi, TWO_PI) - np.pi, d)


_DEFAULT_BFGS = BFGSOptions()
_DEFAULT_LM = LMOptions()
# For chains an LM attempt that stops making progress is cut short: a restart is cheaper
# (6 iterations without halving f; measured in benchmarks/RESULTS.md).
_DEFAULT_LM_CHAIN = LMOptions(stall_window=6)
# Attempts per compiled call when a timeout is set (the clock is read between calls).
_TIMEOUT_BATCH = 8
