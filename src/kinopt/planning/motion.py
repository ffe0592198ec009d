r"""Minimum-energy motion planning for a planar arm (the seed's optimal-control half).

The start :math:`\vartheta` is held; :math:`s` stages of piecewise-constant joint velocity
:math:`\varphi^{(1)}, \dots, \varphi^{(s)}` on :math:`[0, 1]` pass through the configurations

.. math:: \psi_k = \vartheta + \frac1s \sum_{i \le k} \varphi^{(i)}, \qquad k = 0, \dots, s,

and the problem is

.. math:: \min_\varphi E = \frac{1}{2s} \sum_i \|\varphi^{(i)}\|^2
    \quad\text{s.t.}\quad c(\varphi) = F(\psi_s) - q = 0, \qquad l \le \psi_k \le u \; (k \ge 1).

It is solved in all :math:`s n` variables at once (no shortcut), by a quadratic penalty or an
augmented Lagrangian for c = 0 (:mod:`kinopt.optimize.penalty`, :mod:`~kinopt.optimize.auglag`)
and, with limits, a log barrier on every :math:`\psi_k` (:mod:`kinopt.optimize.barrier`).
Among obstacles (``scene=``), the clearance rows :math:`\rho` (:mod:`kinopt.collision.bodies`:
zero exactly where the arm is the margin clear) of every configuration :math:`\psi_k` and of
every stage's middle :math:`(\psi_{k-1} + \psi_k)/2` (so that a stage cannot jump across an
obstacle between its ends) join c, so the same multipliers and penalty drive them to zero;
a plan also passes a swept check of every stage (:mod:`kinopt.collision.swept`). The
merit function and its gradient (all O(sn)) are

.. math::
    M = E + \lambda^T c + \frac{\mu}{2}\|c\|^2 + \beta B(\psi_1, \dots, \psi_s), \qquad
    \frac{\partial M}{\partial \varphi^{(b)}} = \frac{\varphi^{(b)}}{s}
        + \frac1s J(\psi_s)^T (\lambda + \mu c) + \frac{\beta}{s} \sum_{k \ge b}
        \frac{\partial B}{\partial \psi_k},

and BFGS's line search is capped at the barrier's boundary, so no iterate leaves the limits.
The seed's theorem (the minimizer has equal stage velocities, each solving the single-stage
problem) is checked numerically, not assumed.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np

from kinopt._intrinsics import static
from kinopt._jit import kernel, solve_clock
from kinopt._validate import FloatArray, as_int, as_limit_pair, as_positive_float, as_vector
from kinopt.collision.chain_rows import clearance_inequalities
from kinopt.collision.planar_bodies import (
    PlanarBodies,
    planar_clearance_constraints,
    planar_clearance_rows,
)
from kinopt.collision.rows import BUFFER
from kinopt.collision.scene import Scene
from kinopt.errors import KinoptError
from kinopt.ik import IKSolver
from kinopt.models.planar import PlanarArm, planar_residual
from kinopt.optimize.auglag import AugLagOptions, AugLagRule
from kinopt.optimize.barrier import BarrierOptions, BarrierRule, box_barrier, box_step_limit
from kinopt.optimize.bfgs import BFGSOptions, BFGSParams, bfgs_kernel, run_bfgs
from kinopt.optimize.ipm import ipm, ipm_kernel
from kinopt.optimize.nlp import ConstrainedProblem, NLPOptions, NLPParams
from kinopt.optimize.outer import ConstrainedResult, outer_loop
from kinopt.optimize.penalty import PenaltyOptions, PenaltyRule
from kinopt.optimize.result import OptimizeResult
from kinopt.optimize.sqp import sqp, sqp_kernel
from kinopt.result import History, Result, closest_dict, steps
from kinopt.status import Status

__all__ = ["MotionPlan", "MotionProblem", "build_motion", "plan_motion", "solve_plan_from"]

PlanMethod = Literal["auglag", "penalty", "sqp", "ipm"]
_METHODS = ("auglag", "penalty", "sqp", "ipm")
# How far beyond m' [m] the constrained form's clearances are computed (then saturated).
CAP_BAND = 0.05
# Layout of the weights array passed to the compiled merit: mu, beta, lambda (2).
_MU, _BETA, _LAM = 0, 1, 2


@kernel
def _path(theta: FloatArray, phi: FloatArray, s: int, psi: FloatArray) -> None:
    """psi (s+1, n): psi_0 = theta, psi_k = theta + (1/s) sum_{i<=k} phi_i; phi flat (s n,)."""
    n = theta.shape[0]
    for j in range(n):
        psi[0, j] = theta[j]
    for k in range(s):
        for j in range(n):
            psi[k + 1, j] = psi[k, j] + phi[k * n + j] / s


@kernel
def _clearance_term(
    lengths: FloatArray, q: FloatArray, coll: Any, weights: FloatArray, base: int, mu: float,
    rk: FloatArray, jk: FloatArray, grad: FloatArray,
) -> float:  # fmt: skip
    """sum_i (lambda_i + mu/2 rho_i) rho_i over the clearance rows rho of q (multipliers at
    weights[base:]); its gradient with respect to q added into grad."""
    planar_clearance_rows(lengths, q, coll, rk, jk)
    out = 0.0
    for i in range(rk.shape[0]):
        lam = weights[base + i]
        if rk[i] != 0.0 or lam != 0.0:
            out += (lam + 0.5 * mu * rk[i]) * rk[i]
            w = lam + mu * rk[i]
            for j in range(q.shape[0]):
                grad[j] += w * jk[i, j]
    return out


@kernel
def motion_merit(phi: FloatArray, args: Any, g: FloatArray) -> float:
    """Merit M(phi) [rad^2] and its gradient into g; args see :func:`build_motion`.

    weights = (mu, beta, lambda (2 + M rows)): the tip constraint's multipliers, then those
    of the clearance rows at each sample psi_{k-1} + t (psi_k - psi_k-1) of the path
    (sample_t (M,), stage k's samples at stage_start[k-1]:stage_start[k])."""
    lengths, target, theta, lower, upper, s, weights, coll, rows, sample_t, stage_start = args
    n = theta.shape[0]
    mu = weights[_MU]
    beta = weights[_BETA]
    psi = np.empty((s + 1, n))
    _path(theta, phi, s, psi)
    energy = 0.0
    for i in range(s * n):
        energy += phi[i] * phi[i]
        g[i] = phi[i] / s
    energy *= 0.5 / s
    r = np.empty(2)
    jac = np.empty((2, n))
    planar_residual(psi[s], (lengths, target), r, jac)
    w0 = weights[_LAM] + mu * r[0]
    w1 = weights[_LAM + 1] + mu * r[1]
    merit = energy + weights[_LAM] * r[0] + weights[_LAM + 1] * r[1]
    merit += 0.5 * mu * (r[0] * r[0] + r[1] * r[1])
    for i in range(s):
        for j in range(n):
            g[i * n + j] += (jac[0, j] * w0 + jac[1, j] * w1) / s
    if beta > 0.0 or rows > 0:
        db = np.zeros(n)
        acc = np.zeros(n)
        rk = np.empty(rows)
        jk = np.empty((rows, n))
        wk = np.empty(n)
        x = np.empty(n)
        for k in range(s, 0, -1):  # suffix sums of the terms' d/dpsi_k, k = s .. 1
            if beta > 0.0:
                b = box_barrier(psi[k], lower, upper, db)
                if not np.isfinite(b):
                    return np.inf
                merit += beta * b
                for j in range(n):
                    acc[j] += beta * db[j]
            for j in range(n):
                wk[j] = 0.0
            for i in range(stage_start[k - 1], stage_start[k]):  # samples of stage k
                t = sample_t[i]
                for j in range(n):
                    x[j] = psi[k - 1, j] + t * (psi[k, j] - psi[k - 1, j])
                db[:] = 0.0
                base = _LAM + 2 + i * rows
                merit += _clearance_term(lengths, x, coll, weights, base, mu, rk, jk, db)
                for j in range(n):  # x moves by t phi_k / s and all of phi_1 .. phi_{k-1}
                    g[(k - 1) * n + j] += t * db[j] / s
                    wk[j] += db[j]
            for j in range(n):
                g[(k - 1) * n + j] += acc[j] / s
                acc[j] += wk[j]
    return merit


@kernel
def motion_step_limit(phi: FloatArray, p: FloatArray, args: Any) -> float:
    """Largest alpha keeping every psi_k (k >= 1) of phi + alpha p within the limits."""
    _lengths, _target, theta, lower, upper, s, weights = args[:7]
    if weights[_BETA] <= 0.0:
        return np.inf
    n = theta.shape[0]
    psi = np.empty((s + 1, n))
    _path(theta, phi, s, psi)
    dpsi = np.zeros(n)
    alpha = np.inf
    for k in range(s):
        for j in range(n):
            dpsi[j] += p[k * n + j] / s
        alpha = min(alpha, box_step_limit(psi[k + 1], dpsi, lower, upper))
    return alpha


@kernel
def motion_bfgs(args: Any, x0: FloatArray, params: BFGSParams, history: FloatArray) -> Any:
    """BFGS on :func:`motion_merit`, each line search capped by :func:`motion_step_limit`
    (the cached entry of :func:`~kinopt.optimize.bfgs.run_bfgs`)."""
    return bfgs_kernel(static(motion_merit), static(motion_step_limit), args, x0, params, history)


@kernel
def motion_evaluate(
    x: FloatArray, lam: FloatArray, data: Any, order: int, g: FloatArray, h: FloatArray,
    c: FloatArray, jac: FloatArray,
) -> float:  # fmt: skip
    r"""The :mod:`kinopt.optimize.nlp` callback of the motion problem in its waypoints
    x = (psi_1 .. psi_s) (see :meth:`MotionProblem.constrained`); exact Hessian of the
    energy and of the tip constraint, the clearances' curvature left out.

    data = (lengths, target, theta, s, coll, sample_k (M,), sample_t (M,), rows per sample,
    band).
    """
    lengths, target, theta, s, coll, sample_k, sample_t, rows, band = data
    n = theta.shape[0]
    f = 0.0
    if order >= 1:
        g[:] = 0.0
        jac[:, :] = 0.0
    for k in range(s):
        for j in range(n):
            prev = theta[j] if k == 0 else x[(k - 1) * n + j]
            d = x[k * n + j] - prev
            f += 0.5 * s * d * d
            if order >= 1:
                g[k * n + j] += s * d
                if k > 0:
                    g[(k - 1) * n + j] -= s * d
    r = np.empty(2)
    jt = np.empty((2, n))
    last = (s - 1) * n
    planar_residual(x[last:], (lengths, target), r, jt)
    c[0], c[1] = r[0], r[1]
    if order >= 1:
        for j in range(n):
            jac[0, last + j] = jt[0, j]
            jac[1, last + j] = jt[1, j]
    if order >= 2:
        h[:, :] = 0.0
        for k in range(s):
            for j in range(n):
                i = k * n + j
                h[i, i] = 2.0 * s if k < s - 1 else 1.0 * s
                if k < s - 1:
                    h[i, i + n] = -1.0 * s
                    h[i + n, i] = -1.0 * s
        # - lam_0 d2 F_x - lam_1 d2 F_y, d2 F_x[a, b] = -J[1, max], d2 F_y[a, b] = J[0, max]
        for a in range(n):
            for b in range(n):
                top = max(a, b)
                h[last + a, last + b] += lam[0] * jt[1, top] - lam[1] * jt[0, top]
    if rows > 0:
        arow = np.empty((rows, n))
        brow = np.empty(rows)
        y = np.empty(n)
        for i in range(sample_k.shape[0]):
            k = sample_k[i]
            t = sample_t[i]
            for j in range(n):
                prev = theta[j] if k == 1 else x[(k - 2) * n + j]
                y[j] = prev + t * (x[(k - 1) * n + j] - prev)
            planar_clearance_constraints(lengths, y, coll, band, True, arow, brow)
            clearance_inequalities(rows, brow, arow, band)
            base = 2 + i * rows
            for q in range(rows):
                c[base + q] = brow[q]
                if order >= 1:
                    for j in range(n):
                        jac[base + q, (k - 1) * n + j] = t * arow[q, j]
                        if k > 1:
                            jac[base + q, (k - 2) * n + j] = (1.0 - t) * arow[q, j]
    return f


@kernel
def motion_sqp(data: Any, x0: FloatArray, lam0: FloatArray, lower: FloatArray,
               upper: FloatArray, meq: int, params: NLPParams) -> Any:  # fmt: skip
    """SQP on :func:`motion_evaluate` (its cached entry point, as
    :func:`kinopt.optimize.sqp.sqp_entry` makes one)."""
    return sqp_kernel(motion_evaluate, data, x0, lam0, lower, upper, meq, params)


@kernel
def motion_ipm(data: Any, x0: FloatArray, lam0: FloatArray, lower: FloatArray,
               upper: FloatArray, meq: int, params: NLPParams) -> Any:  # fmt: skip
    """The interior point on :func:`motion_evaluate` (cached entry point)."""
    return ipm_kernel(motion_evaluate, data, x0, lam0, lower, upper, meq, params)


@dataclass(frozen=True)
class MotionProblem:
    """An inspectable planning problem (see :func:`build_motion`); with a scene, ``bodies``
    and ``coll`` (the compiled clearance data, ``rows`` per configuration)."""

    arm: PlanarArm
    q_start: FloatArray
    target: FloatArray
    stages: int
    lower: FloatArray
    upper: FloatArray
    scene: Scene | None = None
    bodies: PlanarBodies | None = None
    margin: float = 0.0
    self_collision: bool = True
    coll: tuple[Any, ...] = ()
    rows: int = 0
    samples: FloatArray = field(default_factory=lambda: np.zeros((0, 2)))

    @property
    def constraints(self) -> int:
        """Entries of c: the tip's 2, then the clearance rows at every sample."""
        return 2 + self.samples.shape[0] * self.rows

    def _samples(self) -> tuple[FloatArray, np.ndarray]:
        """(t (M,), stage_start (s + 1,)): the samples (stage k, fraction t) of the path
        where the clearance rows are imposed, sorted by stage."""
        order = np.lexsort((self.samples[:, 1], self.samples[:, 0]))
        smp = self.samples[order]
        counts = np.bincount(smp[:, 0].astype(np.int64), minlength=self.stages + 1)[1:]
        return np.ascontiguousarray(smp[:, 1]), np.concatenate([[0], np.cumsum(counts)])

    def sample_points(self, phi: Any) -> FloatArray:
        """(M, n) the configurations at the samples, in constraint order."""
        path = self.path(phi)
        t, start = self._samples()
        out = np.empty((t.shape[0], self.arm.n))
        for k in range(1, self.stages + 1):
            for i in range(start[k - 1], start[k]):
                out[i] = path[k - 1] + t[i] * (path[k] - path[k - 1])
        return out

    def with_samples(self, extra: FloatArray) -> MotionProblem:
        """The same problem with more samples (rows (stage, t)), sorted."""
        smp = np.vstack([self.samples, np.asarray(extra, dtype=np.float64).reshape(-1, 2)])
        order = np.lexsort((smp[:, 1], smp[:, 0]))
        return dataclasses.replace(self, samples=np.ascontiguousarray(smp[order]))

    @property
    def has_limits(self) -> bool:
        """True if any limit is finite (a barrier is used)."""
        return bool(np.isfinite(self.lower).any() or np.isfinite(self.upper).any())

    def args(self, mu: float, lam: FloatArray, beta: float) -> tuple[Any, ...]:
        """The tuple the compiled merit takes, for weights (mu, lambda, beta)."""
        weights = np.concatenate([[mu, beta], self._lam(lam)])
        coll = self.coll or PlanarBodies(self.arm).kernel_data(Scene(), 0.0, False)
        sample_t, stage_start = self._samples()
        return (
            self.arm.lengths,
            self.target,
            self.q_start,
            self.lower,
            self.upper,
            self.stages,
            weights,
            coll,
            self.rows,
            sample_t,
            stage_start.astype(np.int64),
        )

    def _lam(self, lam: Any) -> FloatArray:
        """lambda as (constraints,): (2,) for the tip alone is padded with zeros."""
        arr = np.zeros(self.constraints) if lam is None else np.asarray(lam, dtype=np.float64)
        if arr.shape == (2,) and self.constraints > 2:
            arr = np.concatenate([arr, np.zeros(self.constraints - 2)])
        return arr

    def merit(self, phi: Any, mu: float, lam: Any = None, beta: float = 0.0) -> float:
        """M(phi) for the given weights."""
        g = np.empty(self.stages * self.arm.n)
        return float(motion_merit(self._flat(phi), self.args(mu, lam, beta), g))

    def merit_gradient(self, phi: Any, mu: float, lam: Any = None, beta: float = 0.0) -> FloatArray:
        """(s n,) gradient of M."""
        g = np.empty(self.stages * self.arm.n)
        motion_merit(self._flat(phi), self.args(mu, lam, beta), g)
        return g

    def energy(self, phi: Any) -> float:
        """E = 1/(2s) sum ||phi_i||^2 [rad^2]."""
        x = self._flat(phi)
        return float(0.5 / self.stages * (x @ x))

    def constraint(self, phi: Any) -> FloatArray:
        """c: (2,) F(psi_s) - q [m], then the clearance rows at each sample [m]."""
        tip = self.arm.fk(self.path(phi)[-1]) - self.target
        if self.rows == 0:
            return tip
        out = [tip]
        r = np.empty(self.rows)
        jac = np.empty((self.rows, self.arm.n))
        for q in self.sample_points(phi):
            planar_clearance_rows(self.arm.lengths, q, self.coll, r, jac)
            out.append(r.copy())
        return np.concatenate(out)

    def met_constraint(self, phi: Any) -> FloatArray:
        """c as the outer loop measures it: the tip rows, and each clearance row less half
        the rows' buffer (0 once the configuration is margin + buffer / 2 clear), so the
        hinges count as met strictly inside their buffer, where the margin already holds."""
        c = self.constraint(phi)
        c[2:] = np.maximum(c[2:] - 0.5 * BUFFER, 0.0)
        return c

    def tip_error(self, phi: Any) -> float:
        """||F(psi_s) - q|| [m]."""
        return float(np.linalg.norm(self.arm.fk(self.path(phi)[-1]) - self.target))

    def path(self, phi: Any) -> FloatArray:
        """(s+1, n) configurations psi_0 .. psi_s [rad]."""
        x = self._flat(phi)
        return (
            self.q_start
            + np.vstack(
                [np.zeros(self.arm.n), np.cumsum(x.reshape(self.stages, self.arm.n), axis=0)]
            )
            / self.stages
        )

    def _flat(self, phi: Any) -> FloatArray:
        return np.ascontiguousarray(np.asarray(phi, dtype=np.float64).reshape(-1))

    def constrained(self) -> ConstrainedProblem:
        r"""The same problem for :mod:`kinopt.optimize.sqp` / :mod:`~kinopt.optimize.ipm`, in
        the waypoints :math:`x = (\psi_1, \dots, \psi_s)` (a linear change of variables,
        :math:`\varphi_k = s(\psi_k - \psi_{k-1})`, so the limits become bounds):

        .. math:: \min_x \frac s2 \sum_k \|\psi_k - \psi_{k-1}\|^2 \quad\text{s.t.}\quad
            F(\psi_s) - q = 0, \quad l \le \psi_k \le u, \quad
            \operatorname{sat}(d(y_i) - m') \ge 0

        with, among obstacles, one inequality per (link, obstacle) and checked pair at
        each sample :math:`y_i` of the path (as the penalty's clearance rows, saturated
        smoothly at ``CAP_BAND`` / 2 beyond m':
        :func:`~kinopt.collision.chain_rows.clearance_inequalities`). Convert with
        :meth:`waypoints` and :meth:`velocities`."""
        coll = self.coll or PlanarBodies(self.arm).kernel_data(Scene(), 0.0, False)
        n, s = self.arm.n, self.stages
        rows = n * coll[1].shape[0] + coll[0].shape[0] if self.rows else 0
        smp = self.samples if rows else np.zeros((0, 2))
        data = (
            self.arm.lengths, self.target, self.q_start, s, coll,
            np.ascontiguousarray(smp[:, 0].astype(np.int64)), np.ascontiguousarray(smp[:, 1]),
            rows, CAP_BAND,
        )  # fmt: skip
        return ConstrainedProblem(
            motion_evaluate, data, np.tile(self.lower, s), np.tile(self.upper, s), 2,
            2 + smp.shape[0] * rows, "exact", (motion_sqp, motion_ipm),
        )  # fmt: skip

    def waypoints(self, phi: Any) -> FloatArray:
        """(s n,) x = (psi_1 .. psi_s) of the constrained form, from velocities phi."""
        return np.ascontiguousarray(self.path(phi)[1:].reshape(-1))

    def velocities(self, x: Any) -> FloatArray:
        """(s n,) phi from the constrained form's waypoints x."""
        psi = np.vstack([self.q_start, np.asarray(x, dtype=np.float64).reshape(self.stages, -1)])
        return np.ascontiguousarray((self.stages * np.diff(psi, axis=0)).reshape(-1))


def build_motion(
    arm: PlanarArm,
    q_start: Any,
    target: Any,
    *,
    stages: int = 1,
    limits: Any = None,
    scene: Scene | None = None,
    collision: PlanarBodies | None = None,
    margin: float = 0.01,
    self_collision: bool = True,
) -> MotionProblem:
    """Validate and build a planning problem.

    ``limits`` is (lower, upper), scalars or (n,) arrays [rad]; None uses the arm's own
    limits. The start must lie strictly inside the limits (the barrier needs it). With a
    ``scene`` (or ``collision`` bodies alone, for self-collision), every configuration keeps
    ``margin`` [m] clear (see :class:`kinopt.IKSolver` for the three); the start must not be
    in collision.
    """
    if not isinstance(arm, PlanarArm):
        raise KinoptError(f"arm must be a kinopt.PlanarArm, got {type(arm).__name__}")
    theta = arm.check_q(q_start, "q_start")
    p = as_vector(target, "target", 2)
    s = as_int(stages, "stages", minimum=1)
    lo, hi = as_limit_pair(limits, arm.lower, arm.upper, strict=True)
    outside = np.flatnonzero(~((theta > lo) & (theta < hi)))
    if outside.size:
        i = int(outside[0])
        raise KinoptError(
            f"q_start must lie strictly inside the limits; joint {i} has q_start={theta[i]} "
            f"and limits [{lo[i]}, {hi[i]}]"
        )
    if scene is None and collision is None:
        return MotionProblem(arm, theta, p, s, lo, hi)
    from kinopt.collision.bodies import as_bodies, check_q_clear

    if scene is not None and not isinstance(scene, Scene):
        raise KinoptError(f"scene must be a kinopt.Scene, got {type(scene).__name__}")
    scene = Scene() if scene is None else scene
    bodies = as_bodies(arm, collision)
    assert isinstance(bodies, PlanarBodies)
    m = float(margin)
    if not (np.isfinite(m) and m >= 0.0):
        raise KinoptError(f"margin must be a finite number >= 0 [m], got {margin!r}")
    rows = bodies.rows(scene, self_collision)
    if rows == 0:
        raise KinoptError("nothing to avoid: the scene is empty and no self-collision pairs")
    check_q_clear(bodies, theta, scene, "q_start", self_collision)
    coll = bodies.kernel_data(scene, m, self_collision)
    # every configuration psi_k (t = 1) and every stage's middle (t = 1/2)
    samples = np.array([(k, t) for k in range(1, s + 1) for t in (0.5, 1.0)])
    return MotionProblem(
        arm, theta, p, s, lo, hi, scene, bodies, m, self_collision, coll, rows, samples
    )


@dataclass(frozen=True)
class MotionPlan(Result):
    """A planned motion and the evidence.

    Attributes:
        velocities: (stages, n) stage velocities phi_i [rad per unit time].
        path: (stages+1, n) configurations psi_0 = q_start .. psi_s [rad].
        energy: E = 1/(2s) sum ||phi_i||^2 [rad^2].
        constraint_violation: ||F(psi_s) - target|| [m], recomputed on the returned plan.
        limit_margin: smallest distance of any psi_k to a limit [rad] (inf without limits;
            >= 0 means inside).
        status, message: the outcome (``success``: violation <= tol, inside the limits and,
            with a scene, every stage proven collision-free).
        nit, inner_nit, nfev: outer iterations, inner iterations and evaluations of the
            returned start. time: seconds the call spent solving [s] (loading or compiling
            kernels not counted).
        history: outer iterations of the returned start (:class:`~kinopt.result.History`:
            the energy, violation, the penalty weight mu as parameter, the barrier weight
            beta as complementarity).
        multipliers: (2,) estimate of the constraint's Lagrange multipliers.
        start_energies: energy reached from each start tried (nan where it failed), in the
            order of the search (see :func:`plan_motion`); chosen_start: the returned one's
            index. start_labels: what each start was.
        method: "auglag", "penalty", "sqp" or "ipm".
        closest: with a scene, the closest link (or pair "a|b") over the configurations
            and its distance [m] (for :func:`kinopt.plan_path`, the one nearest its
            margin); None otherwise.
        stage_clearance: (stages,) for :func:`kinopt.plan_path`, the smallest clearance
            [m] at each stage's ends and middle (sphere model), as the margins measure it:
            the distance to an obstacle, or between the robot's own links plus margin -
            self_margin where they do not touch; None otherwise.
        stage_margin: (stages,) the clearance each stage was asked to keep [m] (the margin,
            eased next to an endpoint closer than it); None where not used.
    """

    velocities: FloatArray
    path: FloatArray
    energy: float
    constraint_violation: float
    limit_margin: float
    status: Status
    message: str
    nit: int
    inner_nit: int
    nfev: int
    time: float
    history: History
    multipliers: FloatArray
    start_energies: FloatArray
    chosen_start: int
    start_labels: tuple[str, ...]
    method: str
    closest: tuple[str, float] | None = None
    stage_clearance: FloatArray | None = None
    stage_margin: FloatArray | None = None

    @property
    def attempts(self) -> int:
        """How many starts were solved."""
        return int(self.start_energies.shape[0])

    @property
    def energy_range(self) -> tuple[float, float]:
        """(lowest, highest) energy of the starts that met the constraint (nan, nan if none)."""
        ok = self.start_energies[np.isfinite(self.start_energies)]
        return (float(ok.min()), float(ok.max())) if ok.size else (math.nan, math.nan)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready view: the outcome, every field (the outer history included), the
        starts solved and the range of their energies."""
        lo, hi = self.energy_range
        return {**super().to_dict(), "closest": closest_dict(self.closest),
                "attempts": self.attempts,
                "energy_range": [lo, hi] if np.isfinite(lo) else None}  # fmt: skip


def _inner_solver(problem: MotionProblem, opts: BFGSOptions) -> Any:
    """inner(x0, mu, lambda, beta): BFGS on the merit, its line search capped at the limits."""

    def inner(x0: FloatArray, mu: float, lam: FloatArray, beta: float) -> OptimizeResult:
        args = problem.args(mu, lam, beta)
        return run_bfgs(motion_bfgs, x0, args=args, options=opts)

    return inner


def _solve_from(
    problem: MotionProblem,
    x0: FloatArray,
    method: str,
    tol: float,
    max_outer: int,
    inner_opts: BFGSOptions,
    penalty: PenaltyOptions,
    auglag: AugLagOptions,
    barrier: BarrierOptions,
) -> ConstrainedResult:
    if method in ("sqp", "ipm"):
        return _solve_constrained(problem, x0, method, tol, max_outer)
    rule: PenaltyRule | AugLagRule
    m = problem.constraints
    rule = PenaltyRule(penalty, m) if method == "penalty" else AugLagRule(auglag, m)
    return outer_loop(
        _inner_solver(problem, inner_opts),
        problem.met_constraint,
        problem.energy,
        x0,
        rule=rule,
        barrier=BarrierRule(barrier) if problem.has_limits else None,
        tol=tol,
        max_outer=max_outer,
    )


# Most SQP / interior-point iterations of one motion solve.
CONSTRAINED_MAX_ITER = 300


def _solve_constrained(
    problem: MotionProblem, x0: FloatArray, method: str, tol: float, max_outer: int
) -> ConstrainedResult:
    """One SQP or interior-point solve of :meth:`MotionProblem.constrained` from phi = x0,
    as the outer loop's result (its history: the start, the solution)."""
    cp = problem.constrained()
    start = problem.waypoints(x0)
    opts = NLPOptions(tol=tol, max_iter=CONSTRAINED_MAX_ITER)
    solve = sqp if method == "sqp" else ipm
    res = solve(cp, start, options=opts)
    phi = problem.velocities(res.x)
    violation = float(np.linalg.norm(problem.met_constraint(phi)))
    x0_phi = np.asarray(x0, dtype=float)
    xs = np.stack([x0_phi, phi.ravel()])
    two = np.zeros(2)
    history = History(
        np.array([problem.energy(x0_phi), problem.energy(phi)]),
        np.array([math.nan, res.kkt[0]]),
        np.array([float(np.linalg.norm(problem.met_constraint(x0_phi))), violation]),
        np.array([0.0, res.kkt[2]]), steps(xs), two, np.array([False, not res.success]), xs,
    )
    status = Status.CONVERGED if res.success and violation <= tol else res.status
    return ConstrainedResult(phi, violation, res.multipliers, status, 1, res.nit, res.nfev,
                             res.time, history)  # fmt: skip


# Rounds of adding samples where a plan's stage is not proven collision-free.
DENSIFY_ROUNDS = 4


def _solve_clear(problem: MotionProblem, x0: FloatArray, *args: Any) -> ConstrainedResult:
    """:func:`_solve_from`; among obstacles, while the plan meets the target but some stage
    is not proven collision-free (it crossed an obstacle between samples), add samples in
    those stages (its closest point on a 64-point scan, and the quarter points) and solve
    again from the plan, at most DENSIFY_ROUNDS times."""
    from kinopt.collision.swept import segment_clear

    out = _solve_from(problem, x0, *args)
    if problem.bodies is None:
        return out
    assert problem.scene is not None
    bodies, scene, own = problem.bodies, problem.scene, problem.self_collision
    scan = np.linspace(0.0, 1.0, 65)[1:-1]
    for _ in range(DENSIFY_ROUNDS):
        path = problem.path(out.x)
        if problem.tip_error(out.x) > POLISH_BELOW:
            break
        extra = []
        for k, (a, b) in enumerate(itertools.pairwise(path), start=1):
            if segment_clear(bodies, scene, a, b, self_collision=own):
                continue
            d = [min(bodies.clearances(a + t * (b - a), scene, own).values()) for t in scan]
            extra += [(k, float(scan[int(np.argmin(d))])), (k, 0.25), (k, 0.75)]
        if not extra:
            break
        problem = problem.with_samples(np.array(extra))
        out = _solve_from(problem, out.x.copy(), *args)
    return out


# The default search: at most this many restarts after the first start, within this
# wall-clock budget [s].
SEARCH_RESTARTS = 7
SEARCH_BUDGET = 1.0


def plan_motion(
    arm: PlanarArm,
    q_start: Any,
    target: Any,
    *,
    stages: int = 1,
    limits: Any = None,
    method: PlanMethod = "auglag",
    tol: float = 1e-10,
    restarts: int | None = None,
    time_budget: float | None = SEARCH_BUDGET,
    seed: int = 0,
    phi0: Any = None,
    max_outer: int = 100,
    inner_options: BFGSOptions | None = None,
    penalty_options: PenaltyOptions | None = None,
    auglag_options: AugLagOptions | None = None,
    barrier_options: BarrierOptions | None = None,
    scene: Scene | None = None,
    collision: PlanarBodies | None = None,
    margin: float = 0.01,
    self_collision: bool = True,
) -> MotionPlan:
    """Plan the minimum-energy motion from ``q_start`` that puts the tip at ``target``.

    The problem is non-convex: several local minima of different energy meet the
    constraint. By default the planner searches: it solves from the standard start phi = 0
    (or ``phi0``), then from straight-line motions to each distinct IK solution inside the
    limits (nearest first), then from straight lines to seeded random configurations, and
    returns the lowest-energy plan that meets the constraint. ``restarts=0`` is the pure
    local solve from the first start.

    Args:
        arm: the planar arm; q_start: (n,) start [rad]; target: (2,) tip target [m].
        stages: number s of piecewise-constant velocity stages (>= 1).
        limits: (lower, upper) joint limits [rad] on every configuration psi_1..psi_s,
            scalars or (n,); None uses the arm's own limits (none if it has none).
        method: "auglag" (augmented Lagrangian, default), "penalty" (the seed's quadratic
            penalty, mu <- 2 mu), or the constrained programs "sqp" / "ipm" on
            :meth:`MotionProblem.constrained` (:mod:`kinopt.optimize.sqp`,
            :mod:`~kinopt.optimize.ipm`; ``max_outer`` and the penalty options unused).
        tol: success threshold on the constraint violation ||F(psi_s) - target|| [m].
        restarts: most starts after the first, in the order above; None (default):
            SEARCH_RESTARTS (7) at most, within ``time_budget``.
        time_budget: wall-clock budget of the search [s] (read between starts; the first
            always runs; time spent loading or compiling kernels is not counted); None: no
            limit.
            A search it stops before any start met the constraint is TIME_BUDGET.
        seed: seed of the IK and random starts (>= 0).
        phi0: (stages, n) first start instead of phi = 0 (a warm start); its path must lie
            strictly inside the limits.
        max_outer: most outer iterations per start.
        inner_options, penalty_options, auglag_options, barrier_options: the parts' options.
        scene, collision, margin, self_collision: obstacles to keep ``margin`` [m] from at
            every configuration psi_1..psi_s, and the arm's bodies (default: its links as
            segments; see :class:`kinopt.IKSolver`). A success is then also collision-free
            between configurations, proven by the swept check of
            :mod:`kinopt.collision.swept`; a plan that meets the target only in collision
            is IN_COLLISION. The IK goals of the search are collision-free ones.

    Returns:
        MotionPlan; ``attempts``, ``start_energies`` and ``energy_range`` report the search,
        and ``message`` says when a start other than the first won, or, after a single
        start, that another start may find a lower energy.

    Example:
        >>> import numpy as np, kinopt
        >>> arm = kinopt.PlanarArm([3, 2, 2])
        >>> plan = kinopt.plan_motion(arm, [np.pi / 2] * 3, [2, 1], stages=20)
        >>> plan.success, plan.velocities.shape, bool(plan.constraint_violation <= 1e-10)
        (True, (20, 3), True)
    """
    began = solve_clock()
    problem = build_motion(
        arm, q_start, target, stages=stages, limits=limits, scene=scene, collision=collision,
        margin=margin, self_collision=self_collision,
    )  # fmt: skip
    if method not in _METHODS:
        raise KinoptError(f"method must be one of {_METHODS}, got {method!r}")
    tol = as_positive_float(tol, "tol")
    count = 1 + (SEARCH_RESTARTS if restarts is None
                 else as_int(restarts, "restarts", minimum=0))  # fmt: skip
    if time_budget is not None:
        time_budget = as_positive_float(time_budget, "time_budget")
    seed = as_int(seed, "seed", minimum=0)
    max_outer = as_int(max_outer, "max_outer", minimum=1)
    inner_opts = inner_options or BFGSOptions(gtol=1e-12, max_iter=2000)
    s, n = problem.stages, arm.n
    if phi0 is None:
        first, first_label = np.zeros(s * n), "standard (phi = 0)"
    else:
        first = as_vector(np.asarray(phi0, dtype=np.float64).reshape(-1), "phi0", s * n)
        if problem.has_limits and _margin(problem, problem.path(first)) <= 0.0:
            raise KinoptError("phi0 must give a path strictly inside the limits")
        first, first_label = first.copy(), "given phi0"
    deadline = None if time_budget is None else solve_clock() + time_budget
    outcomes: list[ConstrainedResult] = []
    labels: list[str] = []
    for x0, label in _search_starts(problem, first, first_label, count, seed):
        if outcomes and deadline is not None and solve_clock() > deadline:
            break
        outcomes.append(
            _solve_clear(
                problem,
                x0,
                method,
                tol,
                max_outer,
                inner_opts,
                penalty_options or PenaltyOptions(),
                auglag_options or AugLagOptions(),
                barrier_options or BarrierOptions(),
            )
        )
        labels.append(label)
    return _best_plan(problem, outcomes, labels, method, tol, count=count, began=began)


def _search_starts(
    problem: MotionProblem, first: FloatArray, first_label: str, count: int, seed: int
) -> Iterator[tuple[FloatArray, str]]:
    """The starts of the search, lazily: first, lines to IK solutions, random lines."""
    s = problem.stages
    yield first, first_label
    made = 1
    if made >= count:
        return
    for goal in _ik_goals(problem, seed):
        yield np.tile(goal - problem.q_start, s), "straight line to an IK solution"
        made += 1
        if made >= count:
            return
    rng = np.random.default_rng(seed)
    lo = np.where(np.isfinite(problem.lower), problem.lower, problem.q_start - np.pi)
    hi = np.where(np.isfinite(problem.upper), problem.upper, problem.q_start + np.pi)
    while made < count:
        # A straight-line motion to a random configuration strictly inside the limits.
        goal = rng.uniform(lo + 0.01 * (hi - lo), hi - 0.01 * (hi - lo))
        yield np.tile(goal - problem.q_start, s), "random straight line"
        made += 1


def solve_plan_from(problem: MotionProblem, phi0: Any, method: PlanMethod = "auglag") -> FloatArray:
    """The (s n,) stationary plan the outer loop reaches from the given start phi0."""
    x0 = problem._flat(phi0).copy()
    out = _solve_from(
        problem,
        x0,
        method,
        1e-12,
        100,
        BFGSOptions(gtol=1e-12, max_iter=2000),
        PenaltyOptions(),
        AugLagOptions(),
        BarrierOptions(),
    )
    return out.x


def _ik_goals(problem: MotionProblem, seed: int) -> list[FloatArray]:
    """Distinct configurations strictly inside the limits that reach the target, nearest to
    q_start first (LM from q_start, then seeded random starts).

    The straight line to one is feasible (the limits are a box, so convex) and meets the
    constraint, so the outer loop starts from a feasible plan.
    """
    width = np.where(np.isfinite(problem.upper - problem.lower), problem.upper - problem.lower, 1.0)
    margin = 1e-6 * width
    inner = PlanarArm(
        problem.arm.lengths, lower=problem.lower + margin, upper=problem.upper - margin
    )
    start = np.clip(problem.q_start, inner.lower, inner.upper)
    avoid: dict[str, Any] = {}
    if problem.bodies is not None:
        avoid = {
            "scene": problem.scene, "collision": PlanarBodies(inner, problem.bodies.radius),
            "margin": problem.margin, "self_collision": problem.self_collision,
        }  # fmt: skip
    found = IKSolver(inner, seed=seed, restarts=0, time_budget=None, **avoid).all_solutions(
        problem.target, start, restarts=_IK_GOAL_RESTARTS
    )
    return list(found.solutions)


# IK restarts made to find the distinct IK solutions of the planner's search.
_IK_GOAL_RESTARTS = 23


# A plan whose tip misses by at most this [m] is polished (see _polish_tip).
POLISH_BELOW = 1e-6


def _polish_tip(problem: MotionProblem, x: FloatArray) -> FloatArray:
    """Meet the tip constraint exactly by the least change of the plan: psi_s moves by the
    Gauss-Newton step D = J^+ (q - F(psi_s)) (twice), every stage velocity by the same D
    (the least-norm change with that sum), so psi_k moves by (k/s) D. Used after the outer
    loop among obstacles, whose hinge terms stall the tip's last digits; D is at most 1e-6
    here, far inside the clearance rows' buffer. Returns x unchanged if it does not help."""
    s = problem.stages
    best = x.copy()
    err = problem.tip_error(best)
    if not (err <= POLISH_BELOW):
        return x
    cand = best.copy()
    for _ in range(2):
        end = problem.path(cand)[-1]
        step = np.linalg.pinv(problem.arm.jacobian(end)) @ (problem.target - problem.arm.fk(end))
        cand += np.tile(step, s)
    if problem.tip_error(cand) < err and _margin(problem, problem.path(cand)) >= 0.0:
        return cand
    return x


def _clearance(problem: MotionProblem, path: FloatArray) -> tuple[str, float]:
    """The closest link (or pair) over psi_1 .. psi_s and its distance [m], with NumPy."""
    assert problem.bodies is not None and problem.scene is not None
    best = ("", math.inf)
    for q in path[1:]:
        d = problem.bodies.clearances(q, problem.scene, problem.self_collision)
        name = min(d, key=d.__getitem__)
        if d[name] < best[1]:
            best = (name, d[name])
    return best


def _clear_path(problem: MotionProblem, path: FloatArray) -> bool:
    """Every configuration the margin clear and every segment proven collision-free."""
    from kinopt.collision.swept import segment_clear

    assert problem.bodies is not None and problem.scene is not None
    if _clearance(problem, path)[1] < problem.margin:
        return False
    return all(
        segment_clear(problem.bodies, problem.scene, a, b, self_collision=problem.self_collision)
        for a, b in itertools.pairwise(path)
    )


def _workspace_gap(problem: MotionProblem) -> float:
    """Distance from the target to the arm's (limit-free) workspace annulus [m]."""
    dist = float(np.hypot(*problem.target))
    return max(0.0, dist - problem.arm.reach, problem.arm.min_reach - dist)


def _margin(problem: MotionProblem, path: FloatArray) -> float:
    inner = path[1:]
    gaps = np.concatenate([(inner - problem.lower).ravel(), (problem.upper - inner).ravel()])
    return float(gaps.min()) if gaps.size else math.inf


def _best_plan(
    problem: MotionProblem,
    outcomes: list[ConstrainedResult],
    labels: list[str],
    method: str,
    tol: float,
    *,
    count: int,
    began: float,
) -> MotionPlan:
    """Re-check each start's plan; return the lowest-energy success (else the least
    violation). ``count``: the starts the search was to solve (fewer ran if the budget
    was spent); ``began``: when the call began (solve_clock)."""
    searched = count > 1
    checked = []
    for out in outcomes:
        if problem.bodies is not None:
            out.x[:] = _polish_tip(problem, out.x)
        path = problem.path(out.x)
        violation = problem.tip_error(out.x)
        margin = _margin(problem, path)
        ok = bool(violation <= tol and margin >= 0.0 and np.isfinite(violation))
        if ok and problem.bodies is not None:
            ok = _clear_path(problem, path)
        checked.append((ok, violation, margin, problem.energy(out.x), path))
    energies = np.array([c[3] if c[0] else np.nan for c in checked])
    successes = [k for k, c in enumerate(checked) if c[0]]
    if successes:
        best = min(successes, key=lambda k: checked[k][3])
    else:
        best = min(range(len(checked)), key=lambda k: checked[k][1])
    ok, violation, margin, energy, path = checked[best]
    out = outcomes[best]
    if ok:
        status = Status.CONVERGED
        message = f"constraint met: violation {violation:.2e} m <= tol {tol:g} m"
        if problem.bodies is not None:
            name, dist = _clearance(problem, path)
            message += f", collision-free (closest: {name} at {dist:.4g} m, every segment proven)"
        found = energies[np.isfinite(energies)]
        if searched:
            message += (
                f"; lowest energy of {len(checked)} starts ({found.size} met the constraint, "
                f"energies {found.min():.6g} to {found.max():.6g})"
            )
        else:
            message += (
                "; a single local solve: the problem is non-convex and other starts may find "
                "a lower energy (restarts: the default search tries several)"
            )
        if best != 0:
            message += (
                f"; from start {best} ({labels[best]}), energy {energy:.6g}; the first "
                "start "
                + (
                    f"gave the higher energy {energies[0]:.6g}"
                    if np.isfinite(energies[0])
                    else "failed"
                )
            )
    elif margin < 0.0:
        status = Status.LIMITS_VIOLATED
        message = f"the plan leaves the limits by {-margin:.3g} rad"
    elif (gap := _workspace_gap(problem)) > tol:
        status = Status.UNREACHABLE
        message = (
            f"target lies {gap:.6g} m outside the workspace; the returned plan ends "
            f"{violation:.6g} m from it"
        )
    elif len(outcomes) < count:
        status = Status.TIME_BUDGET
        found = (
            "the best meets the target but is not proven collision-free"
            if violation <= tol
            else f"none met the constraint yet (best violation {violation:.3g} m > tol {tol:g} m)"
        )
        message = (
            f"budget spent after {len(outcomes)} of {count} starts: {found}; a larger "
            "time_budget tries the other starts; the returned plan is the best feasible one "
            "found"
        )
    elif problem.bodies is not None and violation <= tol:
        status = Status.IN_COLLISION
        name, dist = _clearance(problem, path)
        message = (
            f"the target is met but not collision-free: {name} comes {dist:.4g} m close "
            f"(margin {problem.margin:g} m)"
            + ("" if dist < problem.margin else ", or a segment is not proven free")
            + "; more stages or starts may find a way around"
        )
    else:
        status = Status.INFEASIBLE if out.status is not Status.MAX_ITER else Status.MAX_ITER
        message = (
            f"constraint not met: best violation {violation:.3g} m > tol {tol:g} m after "
            f"{out.nit} outer iterations; the target may be unreachable "
            + ("within the limits" if problem.has_limits else "from this start")
            + "; the returned plan is the best feasible one found"
        )
    return MotionPlan(
        velocities=out.x.reshape(problem.stages, problem.arm.n).copy(), path=path,
        energy=energy, constraint_violation=violation, limit_margin=margin, status=status,
        message=message, nit=out.nit, inner_nit=out.inner_nit, nfev=out.nfev,
        time=solve_clock() - began, history=out.history, multipliers=out.multipliers,
        start_energies=energies, chosen_start=best, start_labels=tuple(labels), method=method,
        closest=None if problem.bodies is None else _clearance(problem, path),
    )
