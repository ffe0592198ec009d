r"""Minimum-energy motion planning for a planar arm (the seed's optimal-control half).

The start :math:`\vartheta` is held; :math:`s` stages of piecewise-constant joint velocity
:math:`\varphi^{(1)}, \dots, \varphi^{(s)}` on :math:`[0, 1]` pass through the configurations

.. math:: \psi_k = \vartheta + \frac1s \sum_{i \le k} \varphi^{(i)}, \qquad k = 0, \dots, s,

and the problem is

.. math:: \min_\varphi E = \frac{1}{2s} \sum_i \|\varphi^{(i)}\|^2
    \quad\text{s.t.}\quad c(\varphi) = F(\psi_s) - q = 0, \qquad l \le \psi_k \le u \; (k \ge 1).

It is solved in all :math:`s n` variables at once (no shortcut), by a quadratic penalty or an
augmented Lagrangian for c = 0 (:mod:`kinopt.optimize.penalty`, :mod:`~kinopt.optimize.auglag`)
and, with limits, a log barrier on every :math:`\psi_k` (:mod:`kinopt.optimize.barrier`). The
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

import math
import time
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
from numba import njit

from kinopt._validate import FloatArray, as_bounds, as_int, as_positive_float, as_vector
from kinopt.errors import KinoptError
from kinopt.ik import IKSolver
from kinopt.models.planar import PlanarArm, planar_residual
from kinopt.optimize.auglag import AugLagOptions, AugLagRule
from kinopt.optimize.barrier import BarrierOptions, BarrierRule, box_barrier, box_step_limit
from kinopt.optimize.bfgs import BFGSOptions, bfgs
from kinopt.optimize.outer import ConstrainedResult, OuterHistory, outer_loop
from kinopt.optimize.penalty import PenaltyOptions, PenaltyRule
from kinopt.optimize.result import OptimizeResult
from kinopt.status import Status

__all__ = ["MotionPlan", "MotionProblem", "build_motion", "plan_motion", "solve_plan_from"]

PlanMethod = Literal["auglag", "penalty"]
_METHODS = ("auglag", "penalty")
# Layout of the weights array passed to the compiled merit: mu, beta, lambda (2).
_MU, _BETA, _LAM = 0, 1, 2


@njit(cache=True)
def _path(theta: FloatArray, phi: FloatArray, s: int, psi: FloatArray) -> None:
    """psi (s+1, n): psi_0 = theta, psi_k = theta + (1/s) sum_{i<=k} phi_i; phi flat (s n,)."""
    n = theta.shape[0]
    for j in range(n):
        psi[0, j] = theta[j]
    for k in range(s):
        for j in range(n):
            psi[k + 1, j] = psi[k, j] + phi[k * n + j] / s


@njit(cache=True)
def motion_merit(phi: FloatArray, args: Any, g: FloatArray) -> float:
    """Merit M(phi) [rad^2] and its gradient into g; args see :func:`build_motion`."""
    lengths, target, theta, lower, upper, s, weights = args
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
    if beta > 0.0:
        db = np.empty(n)
        acc = np.zeros(n)
        for k in range(s, 0, -1):  # suffix sums of dB/dpsi_k, k = s .. 1
            b = box_barrier(psi[k], lower, upper, db)
            if not np.isfinite(b):
                return np.inf
            merit += beta * b
            for j in range(n):
                acc[j] += db[j]
                g[(k - 1) * n + j] += beta * acc[j] / s
    return merit


@njit(cache=True)
def motion_step_limit(phi: FloatArray, p: FloatArray, args: Any) -> float:
    """Largest alpha keeping every psi_k (k >= 1) of phi + alpha p within the limits."""
    _lengths, _target, theta, lower, upper, s, weights = args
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


@dataclass(frozen=True)
class MotionProblem:
    """An inspectable planning problem (see :func:`build_motion`)."""

    arm: PlanarArm
    q_start: FloatArray
    target: FloatArray
    stages: int
    lower: FloatArray
    upper: FloatArray

    @property
    def has_limits(self) -> bool:
        """True if any limit is finite (a barrier is used)."""
        return bool(np.isfinite(self.lower).any() or np.isfinite(self.upper).any())

    def args(self, mu: float, lam: FloatArray, beta: float) -> tuple[Any, ...]:
        """The tuple the compiled merit takes, for weights (mu, lambda, beta)."""
        weights = np.array([mu, beta, lam[0], lam[1]])
        return (
            self.arm.lengths,
            self.target,
            self.q_start,
            self.lower,
            self.upper,
            self.stages,
            weights,
        )

    def merit(self, phi: Any, mu: float, lam: Any = (0.0, 0.0), beta: float = 0.0) -> float:
        """M(phi) for the given weights."""
        g = np.empty(self.stages * self.arm.n)
        return float(motion_merit(self._flat(phi), self.args(mu, np.asarray(lam), beta), g))

    def merit_gradient(
        self, phi: Any, mu: float, lam: Any = (0.0, 0.0), beta: float = 0.0
    ) -> FloatArray:
        """(s n,) gradient of M."""
        g = np.empty(self.stages * self.arm.n)
        motion_merit(self._flat(phi), self.args(mu, np.asarray(lam), beta), g)
        return g

    def energy(self, phi: Any) -> float:
        """E = 1/(2s) sum ||phi_i||^2 [rad^2]."""
        x = self._flat(phi)
        return float(0.5 / self.stages * (x @ x))

    def constraint(self, phi: Any) -> FloatArray:
        """(2,) c = F(psi_s) - q [m]."""
        return self.arm.fk(self.path(phi)[-1]) - self.target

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


def build_motion(
    arm: PlanarArm, q_start: Any, target: Any, *, stages: int = 1, limits: Any = None
) -> MotionProblem:
    """Validate and build a planning problem.

    ``limits`` is (lower, upper), scalars or (n,) arrays [rad]; None uses the arm's own
    limits. The start must lie strictly inside the limits (the barrier needs it).
    """
    if not isinstance(arm, PlanarArm):
        raise KinoptError(f"arm must be a kinopt.PlanarArm, got {type(arm).__name__}")
    theta = arm.check_q(q_start, "q_start")
    p = as_vector(target, "target", 2)
    s = as_int(stages, "stages", minimum=1)
    if limits is None:
        lo, hi = arm.lower.copy(), arm.upper.copy()
    else:
        try:
            lo_in, hi_in = limits
        except (TypeError, ValueError):
            raise KinoptError(f"limits must be a pair (lower, upper), got {limits!r}") from None
        lo = as_bounds(lo_in, "limits lower", arm.n, -np.inf)
        hi = as_bounds(hi_in, "limits upper", arm.n, np.inf)
    bad = np.flatnonzero(lo >= hi)
    if bad.size:
        i = int(bad[0])
        raise KinoptError(f"limits need lower < upper; joint {i} has [{lo[i]}, {hi[i]}]")
    outside = np.flatnonzero(~((theta > lo) & (theta < hi)))
    if outside.size:
        i = int(outside[0])
        raise KinoptError(
            f"q_start must lie strictly inside the limits; joint {i} has q_start={theta[i]} "
            f"and limits [{lo[i]}, {hi[i]}]"
        )
    return MotionProblem(arm, theta, p, s, lo, hi)


@dataclass(frozen=True)
class MotionPlan:
    """A planned motion and the evidence.

    Attributes:
        velocities: (stages, n) stage velocities phi_i [rad per unit time].
        path: (stages+1, n) configurations psi_0 = q_start .. psi_s [rad].
        energy: E = 1/(2s) sum ||phi_i||^2 [rad^2].
        constraint_violation: ||F(psi_s) - target|| [m], recomputed on the returned plan.
        limit_margin: smallest distance of any psi_k to a limit [rad] (inf without limits;
            >= 0 means inside).
        success, status, message: the outcome (violation <= tol and inside the limits).
        nit, inner_nit, nfev: outer iterations, inner BFGS iterations and evaluations.
        history: outer iterations of the returned start (mu, beta, violation, ...).
        multipliers: (2,) estimate of the constraint's Lagrange multipliers.
        start_energies: energy reached from each start tried (nan where it failed), in the
            order of the search (see :func:`plan_motion`); chosen_start: the returned one's
            index. start_labels: what each start was.
        method: "auglag" or "penalty".
    """

    velocities: FloatArray
    path: FloatArray
    energy: float
    constraint_violation: float
    limit_margin: float
    success: bool
    status: Status
    message: str
    nit: int
    inner_nit: int
    nfev: int
    history: OuterHistory
    multipliers: FloatArray
    start_energies: FloatArray
    chosen_start: int
    start_labels: tuple[str, ...]
    method: str

    @property
    def starts_run(self) -> int:
        """How many starts were solved."""
        return int(self.start_energies.shape[0])

    @property
    def energy_range(self) -> tuple[float, float]:
        """(lowest, highest) energy of the starts that met the constraint (nan, nan if none)."""
        ok = self.start_energies[np.isfinite(self.start_energies)]
        return (float(ok.min()), float(ok.max())) if ok.size else (math.nan, math.nan)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready view (outer history included)."""
        h = self.history
        lo, hi = self.energy_range
        return {
            "success": self.success,
            "status": str(self.status),
            "message": self.message,
            "velocities": self.velocities.tolist(),
            "path": self.path.tolist(),
            "energy": self.energy,
            "constraint_violation": self.constraint_violation,
            "limit_margin": self.limit_margin if np.isfinite(self.limit_margin) else None,
            "outer_iterations": self.nit,
            "inner_iterations": self.inner_nit,
            "method": self.method,
            "starts_run": self.starts_run,
            "start_energies": [e if np.isfinite(e) else None for e in self.start_energies],
            "energy_range": [lo, hi] if np.isfinite(lo) else None,
            "chosen_start": self.chosen_start,
            "start_labels": list(self.start_labels),
            "history": {
                "mu": h.mu.tolist(),
                "beta": h.beta.tolist(),
                "violation": h.violation.tolist(),
                "inner_nit": h.inner_nit.tolist(),
            },
        }


def _inner_solver(problem: MotionProblem, opts: BFGSOptions) -> Any:
    """inner(x0, mu, lambda, beta): BFGS on the merit, its line search capped at the limits."""

    def inner(x0: FloatArray, mu: float, lam: FloatArray, beta: float) -> OptimizeResult:
        args = problem.args(mu, lam, beta)
        return bfgs(motion_merit, x0, args=args, step_limit=motion_step_limit, options=opts)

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
    rule: PenaltyRule | AugLagRule
    rule = PenaltyRule(penalty, 2) if method == "penalty" else AugLagRule(auglag, 2)
    return outer_loop(
        _inner_solver(problem, inner_opts),
        problem.constraint,
        problem.energy,
        x0,
        rule=rule,
        barrier=BarrierRule(barrier) if problem.has_limits else None,
        tol=tol,
        max_outer=max_outer,
    )


# The default search: at most this many starts, within this wall-clock budget [s].
SEARCH_STARTS = 8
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
    starts: int | None = None,
    budget: float | None = SEARCH_BUDGET,
    seed: int = 0,
    phi0: Any = None,
    max_outer: int = 100,
    inner_options: BFGSOptions | None = None,
    penalty_options: PenaltyOptions | None = None,
    auglag_options: AugLagOptions | None = None,
    barrier_options: BarrierOptions | None = None,
) -> MotionPlan:
    """Plan the minimum-energy motion from ``q_start`` that puts the tip at ``target``.

    The problem is non-convex: several local minima of different energy meet the
    constraint. By default the planner searches: it solves from the standard start phi = 0
    (or ``phi0``), then from straight-line motions to each distinct IK solution inside the
    limits (nearest first), then from straight lines to seeded random configurations, and
    returns the lowest-energy plan that meets the constraint. ``starts=1`` is the pure local
    solve from the first start.

    Args:
        arm: the planar arm; q_start: (n,) start [rad]; target: (2,) tip target [m].
        stages: number s of piecewise-constant velocity stages (>= 1).
        limits: (lower, upper) joint limits [rad] on every configuration psi_1..psi_s,
            scalars or (n,); None uses the arm's own limits (none if it has none).
        method: "auglag" (augmented Lagrangian, default) or "penalty" (the seed's quadratic
            penalty, mu <- 2 mu).
        tol: success threshold on the constraint violation ||F(psi_s) - target|| [m].
        starts: how many starts to solve from, in the order above; None (default): up to
            SEARCH_STARTS (8) within ``budget``.
        budget: wall-clock budget of the search [s] (read between starts; the first always
            runs); None: no limit.
        seed: seed of the IK and random starts (>= 0).
        phi0: (stages, n) first start instead of phi = 0 (a warm start); its path must lie
            strictly inside the limits.
        max_outer: most outer iterations per start.
        inner_options, penalty_options, auglag_options, barrier_options: the parts' options.

    Returns:
        MotionPlan; ``starts_run``, ``start_energies`` and ``energy_range`` report the search,
        and ``message`` says when a start other than the first won, or, after a single
        start, that another start may find a lower energy.

    Example:
        >>> import numpy as np, kinopt
        >>> arm = kinopt.PlanarArm([3, 2, 2])
        >>> plan = kinopt.plan_motion(arm, [np.pi / 2] * 3, [2, 1], stages=20)
        >>> plan.success, plan.velocities.shape, bool(plan.constraint_violation <= 1e-10)
        (True, (20, 3), True)
    """
    problem = build_motion(arm, q_start, target, stages=stages, limits=limits)
    if method not in _METHODS:
        raise KinoptError(f"method must be one of {_METHODS}, got {method!r}")
    tol = as_positive_float(tol, "tol")
    count = SEARCH_STARTS if starts is None else as_int(starts, "starts", minimum=1)
    if budget is not None:
        budget = as_positive_float(budget, "budget")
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
    deadline = None if budget is None else time.perf_counter() + budget
    outcomes: list[ConstrainedResult] = []
    labels: list[str] = []
    for x0, label in _search_starts(problem, first, first_label, count, seed):
        if outcomes and deadline is not None and time.perf_counter() > deadline:
            break
        outcomes.append(
            _solve_from(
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
    return _best_plan(problem, outcomes, labels, method, tol, searched=count > 1)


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
    found = IKSolver(inner, seed=seed, restarts=0, timeout=None).all_solutions(
        problem.target, start, attempts=_IK_GOAL_ATTEMPTS
    )
    return list(found.solutions)


# IK attempts made to find the distinct IK solutions of the planner's search.
_IK_GOAL_ATTEMPTS = 24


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
    searched: bool,
) -> MotionPlan:
    """Re-check each start's plan; return the lowest-energy success (else the least violation)."""
    checked = []
    for out in outcomes:
        path = problem.path(out.x)
        violation = float(np.linalg.norm(problem.constraint(out.x)))
        margin = _margin(problem, path)
        ok = bool(violation <= tol and margin >= 0.0 and np.isfinite(violation))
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
        found = energies[np.isfinite(energies)]
        if searched:
            message += (
                f"; lowest energy of {len(checked)} starts ({found.size} met the constraint, "
                f"energies {found.min():.6g} to {found.max():.6g})"
            )
        else:
            message += (
                "; a single local solve: the problem is non-convex and other starts may find "
                "a lower energy (the default search tries several)"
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
    else:
        status = Status.INFEASIBLE if out.status is not Status.MAX_ITER else Status.MAX_ITER
        message = (
            f"constraint not met: best violation {violation:.3g} m > tol {tol:g} m after "
            f"{out.nit} outer iterations; the target may be unreachable "
            + ("within the limits" if problem.has_limits else "from this start")
            + "; the returned plan is the best feasible one found"
        )
    return MotionPlan(
        out.x.reshape(problem.stages, problem.arm.n).copy(),
        path,
        energy,
        violation,
        margin,
        ok,
        status,
        message,
        out.nit,
        out.inner_nit,
        out.nfev,
        out.history,
        out.multipliers,
        energies,
        best,
        tuple(labels),
        method,
    )
