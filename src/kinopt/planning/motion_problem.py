r"""The motion problem of :func:`~kinopt.planning.motion.plan_motion` (its module text has
the formulas): :class:`MotionProblem` (built by :func:`build_motion`) with its compiled merit
M = E + lambda' c + mu/2 ||c||^2 + beta B and gradient (:func:`motion_merit`), the barrier's
step cap (:func:`motion_step_limit`), and the constrained form's evaluation for SQP and the
interior point (:func:`motion_evaluate`).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from kinopt._intrinsics import static
from kinopt._jit import kernel
from kinopt._validate import FloatArray, as_int, as_limit_pair, as_vector
from kinopt.collision.chain_rows import clearance_inequalities
from kinopt.collision.planar_bodies import (
    PlanarBodies,
    PlanarCollision,
    no_planar_collision,
    planar_clearance_constraints,
    planar_clearance_rows,
)
from kinopt.collision.rows import BUFFER
from kinopt.collision.scene import Scene
from kinopt.errors import KinoptError
from kinopt.models.planar import PlanarArm, planar_residual
from kinopt.optimize.barrier import box_barrier, box_step_limit
from kinopt.optimize.bfgs import BFGSParams, bfgs_kernel
from kinopt.optimize.ipm import ipm_kernel
from kinopt.optimize.nlp import ConstrainedProblem, NLPParams
from kinopt.optimize.sqp import sqp_kernel

__all__ = [
    "MotionProblem",
    "build_motion",
    "motion_bfgs",
    "motion_evaluate",
    "motion_ipm",
    "motion_merit",
    "motion_sqp",
    "motion_step_limit",
]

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
    coll: PlanarCollision | None = None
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
        coll = self.coll or no_planar_collision()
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
        return float(motion_merit(self.flat(phi), self.args(mu, lam, beta), g))

    def merit_gradient(self, phi: Any, mu: float, lam: Any = None, beta: float = 0.0) -> FloatArray:
        """(s n,) gradient of M."""
        g = np.empty(self.stages * self.arm.n)
        motion_merit(self.flat(phi), self.args(mu, lam, beta), g)
        return g

    def energy(self, phi: Any) -> float:
        """E = 1/(2s) sum ||phi_i||^2 [rad^2]."""
        x = self.flat(phi)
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
        x = self.flat(phi)
        return (
            self.q_start
            + np.vstack(
                [np.zeros(self.arm.n), np.cumsum(x.reshape(self.stages, self.arm.n), axis=0)]
            )
            / self.stages
        )

    def flat(self, phi: Any) -> FloatArray:
        """phi, (s, n) or flat, as the (s n,) C-contiguous float64 vector the kernels take."""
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
        coll = self.coll or no_planar_collision()
        n, s = self.arm.n, self.stages
        rows = n * coll.obstacles.shape[0] + coll.pairs.shape[0] if self.rows else 0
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
