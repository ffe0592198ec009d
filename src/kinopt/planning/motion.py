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

import itertools
import math
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from kinopt._jit import solve_clock
from kinopt._validate import FloatArray, as_int, as_positive_float, as_vector
from kinopt.collision.planar_bodies import (
    PlanarBodies,
)
from kinopt.collision.scene import Scene
from kinopt.errors import KinoptError
from kinopt.ik import IKSolver
from kinopt.models.planar import PlanarArm
from kinopt.optimize.auglag import AugLagOptions, AugLagRule
from kinopt.optimize.barrier import BarrierOptions, BarrierRule
from kinopt.optimize.bfgs import BFGSOptions, run_bfgs
from kinopt.optimize.ipm import ipm
from kinopt.optimize.nlp import NLPOptions
from kinopt.optimize.outer import ConstrainedResult, outer_loop
from kinopt.optimize.penalty import PenaltyOptions, PenaltyRule
from kinopt.optimize.result import OptimizeResult
from kinopt.optimize.sqp import sqp
from kinopt.planning.motion_problem import (
    MotionProblem,
    build_motion,
    motion_bfgs,
)
from kinopt.result import History, Result, closest_dict, steps
from kinopt.status import Status

__all__ = ["MotionPlan", "plan_motion", "solve_plan_from"]

PlanMethod = Literal["auglag", "penalty", "sqp", "ipm"]
_METHODS = ("auglag", "penalty", "sqp", "ipm")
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
    x0 = problem.flat(phi0).copy()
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
