r"""IK as a constrained program, for ``IKSolver(method="sqp")`` and ``method="ipm"``:

.. math:: \min_q \tfrac12 \|r(q)\|^2 \quad\text{s.t.}\quad l \le q \le u, \qquad
    \operatorname{sat}\big(d_k(q) - m'\big) \ge 0 \ \text{(every collision pair k)},

r the model's target residual (as the LM and BFGS solves), the joint limits as bounds, and,
with a scene, one inequality per (moving link, obstacle) and per checked link pair: its
smallest capsule distance (planar) or the smooth minimum of its sphere distances (chains,
length ``SMOOTH_MIN`` = 2 mm: :func:`~kinopt.collision.chain_rows.chain_clearance_constraints`;
never above the true minimum, so the clearance holds; the hard minimum has a kink where two
spheres are equally near, and on two Panda problems of the benchmark suite the interior
point's line search stalled on it for 500 iterations) :math:`d_k` minus :math:`m'` (the margin plus
:data:`~kinopt.collision.rows.BUFFER`), saturated smoothly at ``CAP_BAND`` / 2 beyond
it (:func:`~kinopt.collision.chain_rows.clearance_inequalities`: C^1, equal to the excess where
violated) so that far pairs cost nothing and the row count is fixed
(:func:`~kinopt.collision.chain_rows.chain_clearance_constraints` with ``fixed=True``). The
Hessian given to the solvers is Gauss-Newton with a Levenberg-Marquardt term, :math:`J_r^T
J_r + (c\|J_r^T r\| + \epsilon) I` (the constraints' curvature left out): at a singular or
redundant configuration :math:`J_r^T J_r` alone has no bounded inverse, and the damping
:math:`c\|J_r^T r\|` (the gradient-norm variant of Fan and Yuan's :math:`c\|r\|`, c =
``RESIDUAL_DAMPING`` = 0.1) bounds the step while vanishing at every stationary point,
reachable (r = 0) or not (at a local minimum with r != 0, :math:`c\|r\|` would stay and slow
Gauss-Newton's linear rate further); the floor :math:`\epsilon` = ``DAMPING_FLOOR`` bounds
the steps along the null space of :math:`J_r` once the gradient is tiny: 1e-4 for the
interior point, whose barrier pushes there (steps of :math:`\mu / \epsilon`; with 1e-10 it
stalled at f ~ 1e-12 on most planar problems of ``benchmarks/constrained_suite.py``, its
steps chasing the barrier's analytic centre along the self-motion manifold), 1e-10 for SQP
(no barrier: a floor :math:`\epsilon` = 1e-4 contracts the error along a singular direction
of :math:`J_r` only by :math:`\epsilon / (\sigma^2 + \epsilon)` per step, near 1 where
:math:`\sigma^2 \ll \epsilon`: 200 iterations on a Panda problem of that suite).

A solve runs the caller's start, then the seed table's nearest stored configurations, then
seeded random starts (:mod:`kinopt.ik.driver`'s order), until one succeeds or the budget
(restarts, time_budget, checked between attempts) is spent; the best is re-checked on its q
and classified with the driver's :func:`~kinopt.ik.driver.classify`. Each attempt is one
compiled :func:`~kinopt.optimize.sqp.sqp_kernel` or :func:`~kinopt.optimize.ipm.ipm_kernel`
call (through this module's cached entry points); a warm start passes the previous
solution's multipliers (:meth:`ConstrainedIK.solve` ``multipliers0``).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Any, NamedTuple

import numpy as np

from kinopt._jit import kernel, solve_clock
from kinopt._validate import FloatArray
from kinopt.collision.chain_rows import (
    chain_clearance_constraints,
    clearance_inequalities,
    no_chain_collision,
)
from kinopt.collision.planar_bodies import no_planar_collision, planar_clearance_constraints
from kinopt.ik.driver import (
    Bounds,
    Outcome,
    SolveParams,
    Thresholds,
    budget_spent,
    classify,
    restart_draws,
    restart_search,
    settle_angles,
    target_features,
)
from kinopt.ik.kernels import FAMILIES
from kinopt.ik.result import IKResult
from kinopt.ik.seeds import SeedTable, nearest_seeds
from kinopt.models.chain_residual import chain_residual
from kinopt.models.planar import planar_min_error, planar_residual
from kinopt.models.protocol import KinematicModel, TargetKind
from kinopt.models.serial import rigid_defect
from kinopt.optimize.ipm import ipm_kernel
from kinopt.optimize.nlp import (
    ConstrainedProblem,
    NLPOptions,
    NLPParams,
    NLPResult,
    result_of,
)
from kinopt.optimize.sqp import sqp_kernel
from kinopt.status import (
    BAD_START,
    BAD_TARGET,
    CODE_CONVERGED,
    CODE_IN_COLLISION,
    CODE_LOCAL_MINIMUM,
)

__all__ = ["CAP_BAND", "ConstrainedIK", "SolverSetup"]

# How far beyond m' [m] a pair's distance is computed; farther pairs read the cap.
CAP_BAND = 0.05
# The smooth minimum's length k [m] over a chain row's spheres (module text).
SMOOTH_MIN = 2e-3
# The damping c ||J_r' r|| (module text): 1 holds a Panda's first steps from 1 m away to a
# fifth of Gauss-Newton's; 0.1 keeps them near it.
RESIDUAL_DAMPING = 0.1
# The damping's floor [m^2/rad^2] per method (module text).
DAMPING_FLOOR = {"ipm": 1e-4, "sqp": 1e-10}
# The interior point's attempt gets this many times the model kind's LM iterations (its
# barrier needs mu down to ~tol where a collision constraint is active at the solution).
IPM_ITER_FACTOR = 3
# KKT tolerance of an IK attempt (a reachable target has f = 0, so its stationarity and the
# residual fall together; an attempt also ends once the residual is below the polish level,
# NLPOptions.f_target; the success test is on the re-checked errors).
IK_TOL = 1e-13


@kernel(inline="always")
def _least_squares(r: FloatArray, jr: FloatArray, order: int, g: FloatArray, h: FloatArray,
                   floor: float) -> float:  # fmt: skip
    """f = 1/2 ||r||^2, g = Jr' r, h = Jr' Jr + (c ||g|| + floor) I as order asks (module
    text; c = RESIDUAL_DAMPING)."""
    m, n = jr.shape
    f = 0.0
    for i in range(m):
        f += 0.5 * r[i] * r[i]
    if order >= 1:
        for j in range(n):
            acc = 0.0
            for i in range(m):
                acc += jr[i, j] * r[i]
            g[j] = acc
    if order >= 2:
        damping = RESIDUAL_DAMPING * np.sqrt(np.dot(g, g)) + floor
        for a in range(n):
            for b in range(a, n):
                acc = 0.0
                for i in range(m):
                    acc += jr[i, a] * jr[i, b]
                h[a, b] = acc
                h[b, a] = acc
            h[a, a] += damping
    return f


@kernel
def planar_ik_evaluate(
    x: FloatArray, lam: FloatArray, data: Any, order: int, g: FloatArray, h: FloatArray,
    c: FloatArray, jac: FloatArray,
) -> float:  # fmt: skip
    """The :mod:`kinopt.optimize.nlp` callback of a planar IK target: c the saturated
    clearances (module text, none for empty bodies); data = ((lengths, target), coll, band,
    damping floor); Gauss-Newton Hessian with damping."""
    base, coll, band, floor = data
    r = np.empty(2)
    jr = np.empty((2, x.shape[0]))
    planar_residual(x, base, r, jr)
    count, _ = planar_clearance_constraints(base[0], x, coll, band, True, jac, c)
    clearance_inequalities(count, c, jac, band)
    return _least_squares(r, jr, order, g, h, floor)


@kernel
def chain_ik_evaluate(
    x: FloatArray, lam: FloatArray, data: Any, order: int, g: FloatArray, h: FloatArray,
    c: FloatArray, jac: FloatArray,
) -> float:  # fmt: skip
    """The callback of a chain's pose (or position) target with the saturated clearances;
    data = (chain residual args, coll, band, damping floor)."""
    base, coll, band, floor = data
    m = base.m
    r = np.empty(m)
    jr = np.empty((m, x.shape[0]))
    chain_residual(x, base, r, jr)
    count, _ = chain_clearance_constraints(base.frames, base.types, x, coll, band, True, jac, c,
                                           SMOOTH_MIN)  # fmt: skip
    clearance_inequalities(count, c, jac, band)
    return _least_squares(r, jr, order, g, h, floor)


# Cached entry points (as kinopt.optimize.sqp.sqp_entry makes them):
# (data, x0, lam0, lower, upper, meq, params).


@kernel
def planar_sqp(data: Any, x0: FloatArray, lam0: FloatArray, lower: FloatArray,
               upper: FloatArray, meq: int, params: NLPParams) -> Any:  # fmt: skip
    return sqp_kernel(planar_ik_evaluate, data, x0, lam0, lower, upper, meq, params)


@kernel
def planar_ipm(data: Any, x0: FloatArray, lam0: FloatArray, lower: FloatArray,
               upper: FloatArray, meq: int, params: NLPParams) -> Any:  # fmt: skip
    return ipm_kernel(planar_ik_evaluate, data, x0, lam0, lower, upper, meq, params)


@kernel
def chain_sqp(data: Any, x0: FloatArray, lam0: FloatArray, lower: FloatArray,
              upper: FloatArray, meq: int, params: NLPParams) -> Any:  # fmt: skip
    return sqp_kernel(chain_ik_evaluate, data, x0, lam0, lower, upper, meq, params)


@kernel
def chain_ipm(data: Any, x0: FloatArray, lam0: FloatArray, lower: FloatArray,
              upper: FloatArray, meq: int, params: NLPParams) -> Any:  # fmt: skip
    return ipm_kernel(chain_ik_evaluate, data, x0, lam0, lower, upper, meq, params)


# (callback, SQP entry, IPM entry) per model kind; without a scene the same callbacks run
# with empty bodies (no rows), so each kind compiles once.
_KERNELS = {
    "planar": (planar_ik_evaluate, planar_sqp, planar_ipm),
    "chain": (chain_ik_evaluate, chain_sqp, chain_ipm),
}


class SolverSetup(NamedTuple):
    """What the constrained form needs of its :class:`~kinopt.IKSolver`, handed over by
    keyword when the solver is built: the model and its target kind, the options, the
    compiled data (the kernel family's, with the collision data last where there are
    bodies), the driver's records (bounds, thresholds, parameters, seed table), the
    result's spec (method, tol, rotation_tol), the clearance function (None without bodies)
    and the solver's bad-input error (code, target, q0, target's name, q0's name)."""

    model: KinematicModel
    kind: TargetKind
    method: str
    seed: int
    time_budget: float | None
    orientation_weight: float
    margin: float
    bodies: Any
    scene: Any
    self_collision: bool
    data: Any
    bounds: Bounds
    thresholds: Thresholds
    params: SolveParams
    table: SeedTable
    spec: tuple[str, float, float]
    clearance: Callable[[FloatArray], dict[str, float]] | None
    raise_bad_input: Callable[[int, FloatArray, FloatArray, str, str], None]


class ConstrainedIK:
    """The constrained form of one :class:`~kinopt.IKSolver`'s problems (module text)."""

    def __init__(self, setup: SolverSetup, max_iter: int | None) -> None:
        self.setup = setup
        kind = setup.kind
        self.collision = setup.bodies is not None
        self.evaluate, sqp_entry, ipm_entry = _KERNELS[kind.kernel]
        self.entries = (sqp_entry, ipm_entry)
        self.kernel = sqp_entry if setup.method == "sqp" else ipm_entry
        self.base_family = FAMILIES[kind.kernel]
        base_data = setup.data[:-2] if self.collision else setup.data
        self.base_data = base_data
        model = setup.model
        none = no_planar_collision() if kind.kernel == "planar" else no_chain_collision()
        coll: Any = setup.data[-2] if self.collision else none
        self.coll_args: Any = coll
        if kind.kernel == "planar":
            self.m = model.n * coll.obstacles.shape[0] + coll.pairs.shape[0]
        else:
            self.m = coll.moving.shape[0] * coll.obstacles.shape[0] + coll.pairs.shape[0]
        iters = kind.max_iter * (IPM_ITER_FACTOR if setup.method == "ipm" else 1)
        iters = iters if max_iter is None else max_iter
        polish = setup.thresholds.polish  # the residual norm LM polishes a success to
        self.options = NLPOptions(tol=IK_TOL, max_iter=iters, f_target=0.5 * polish * polish)
        self.params = self.options.params(True)
        self.warm_params = self.params._replace(mu0=1e-9)

    def data(self, target: FloatArray) -> Any:
        """The callback's data for one kernel-form target."""
        base = self.base_family.args(self.base_data, target, self.setup.model.n)
        return (base, self.coll_args, CAP_BAND, DAMPING_FLOOR[self.setup.method])

    def problem(self, target: FloatArray) -> ConstrainedProblem:
        """The :class:`~kinopt.optimize.nlp.ConstrainedProblem` of one kernel-form target
        (for :func:`~kinopt.optimize.sqp.sqp`, :func:`~kinopt.optimize.ipm.ipm`, or a peer
        solver through its callbacks)."""
        model = self.setup.model
        return ConstrainedProblem(
            self.evaluate, self.data(target), model.lower, model.upper, 0, self.m, "exact",
            self.entries,
        )  # fmt: skip

    def attempt(self, data: Any, x0: FloatArray, multipliers0: FloatArray | None = None
                ) -> NLPResult:  # fmt: skip
        """One local solve from x0 (multipliers0: a warm start's multipliers)."""
        s = self.setup
        start = solve_clock()
        warm = multipliers0 is not None
        lam = np.zeros(self.m) if multipliers0 is None else np.array(multipliers0,
                                                                     dtype=np.float64)  # fmt: skip
        raw = self.kernel(
            data, np.array(x0, dtype=np.float64), lam, s.model.lower,
            s.model.upper, 0, self.warm_params if warm else self.params,
        )  # fmt: skip
        return result_of(raw, 0, start)

    def _bad_target(self, t: FloatArray) -> bool:
        if not np.isfinite(t).all():
            return True
        return self.setup.kind.kernel == "chain" and rigid_defect(t) > 1e-9

    def solve(self, t: FloatArray, q0: FloatArray, multipliers0: Any = None, single: bool = False,
              began: float | None = None) -> tuple[IKResult, FloatArray]:  # fmt: skip
        """Solve kernel-form target t from q0 (checked by the caller; ``single``: that start
        only; ``began``: when the caller's call began, solve_clock); returns the result and
        the multipliers of the returned attempt (for a warm start)."""
        start = solve_clock() if began is None else began
        s = self.setup
        model = s.model
        if self._bad_target(t):
            s.raise_bad_input(BAD_TARGET, t, q0, "target", "q0")
        if not (np.isfinite(q0).all() and (q0 >= model.lower).all() and (q0 <= model.upper).all()):
            s.raise_bad_input(BAD_START, t, q0, "target", "q0")
        if self.collision:
            from kinopt.collision.bodies import check_q_clear

            assert s.bodies is not None and s.scene is not None
            check_q_clear(s.bodies, q0, s.scene, "q0", s.self_collision)
        data = self.data(t)
        th = s.thresholds
        min_error = 0.0
        if s.kind.kernel == "planar":
            min_error = float(planar_min_error(self.base_data[0], t))
            th = th._replace(accept=max(th.accept, min_error + th.tol), min_error=min_error)
        most = 1 if single else s.params.restart.max_attempts

        def attempt(x0: FloatArray, index: int) -> tuple[float, bool, tuple[NLPResult, FloatArray]]:
            res = self.attempt(data, x0, multipliers0 if index == 0 else None)
            q = res.x.copy()
            settle_angles(q, s.bounds)
            error = self._error(data, q, res)
            return error, error <= th.accept, (res, q)

        (res, q), attempts = restart_search(self._starts(t, q0), attempt, most, s.time_budget,
                                            start)  # fmt: skip
        outcome = self._outcome(data, q, res, attempts, most, th, min_error)
        result = IKResult(outcome, res.history, s.spec, solve_clock() - start,
                          clearance=s.clearance)  # fmt: skip
        return result, res.multipliers

    def _starts(self, t: FloatArray, q0: FloatArray) -> Iterator[FloatArray]:
        """The driver's starts, in its order: q0, the seed table's nearest configurations,
        then the driver's stream of random starts (:func:`~kinopt.ik.driver.restart_draws`)."""
        s = self.setup
        yield q0
        features = self._features(t)
        nearest = np.empty(s.params.restart.table_seeds, dtype=np.int64)
        n_near = nearest_seeds(s.table, features, len(nearest), nearest)
        for k in range(n_near):
            yield s.table.configs[nearest[k]]
        yield from restart_draws(s.seed, features, q0, s.bounds.sample_lo, s.bounds.sample_hi)

    def _features(self, t: FloatArray) -> FloatArray:
        return target_features(t, self.setup.kind, self.setup.orientation_weight)

    def target_residual(self, data: Any, q: FloatArray) -> tuple[FloatArray, FloatArray]:
        m = self.setup.kind.m
        r = np.empty(m)
        jr = np.empty((m, q.shape[0]))
        self.base_family.residual(q, data[0], r, jr)
        return r, jr

    def _error(self, data: Any, q: FloatArray, res: NLPResult) -> float:
        """The attempt's residual norm, inf where a collision constraint is violated."""
        r, _ = self.target_residual(data, q)
        if self.collision and self.m:
            c = np.empty(self.m)
            n = q.shape[0]
            self.evaluate(q, np.zeros(self.m), data, 0, np.empty(n), np.empty((n, n)), c,
                          np.empty((self.m, n)))  # fmt: skip
            if c.min() < 0.0:
                return float(np.inf)
        return float(np.linalg.norm(r))

    def _outcome(self, data: Any, q: FloatArray, res: NLPResult, attempts: int, most: int,
                 th: Any, min_error: float) -> Outcome:  # fmt: skip
        """The driver's Outcome for q, re-checked (errors, limits, clearance), classified as
        the driver's (TIME_BUDGET where the clock ended the search before ``most``
        attempts)."""
        s = self.setup
        r, jr = self.target_residual(data, q)
        f = 0.5 * float(r @ r)
        pos, rot = self.base_family.errors(r, data[0])
        inside = bool(np.all((q >= s.model.lower) & (q <= s.model.upper)))
        code = int(classify(inside, pos, rot, f, int(res.status), th))
        if self.collision and code in (CODE_CONVERGED, CODE_LOCAL_MINIMUM):
            assert s.clearance is not None
            d = s.clearance(q)
            if d and min(d.values()) < s.margin:
                code = CODE_IN_COLLISION
        code = int(budget_spent(code, attempts, most))
        return Outcome(
            q=q, f=f, grad_norm=float(np.linalg.norm(jr.T @ r)), position_error=float(pos),
            rotation_error=float(rot), nit=res.nit, nfev=res.nfev, attempts=attempts,
            optimizer_code=int(res.status), status_code=code, min_error=min_error,
        )
