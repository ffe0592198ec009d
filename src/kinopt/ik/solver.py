r"""The IK pipeline: :class:`IKSolver`, built once per model and option set, and the one-call
conveniences :func:`solve_ik` and :func:`solve_ik_batch` on top of it.

Every solve minimizes :math:`\tfrac12\|r(q)\|^2` of the model's target residual r (planar:
:math:`F(q) - p`; spatial: :math:`(p - p_t,\ w \log(R R_t^T)^\vee)`) by Levenberg-Marquardt
(default) or BFGS with the seed's strong-Wolfe line search, in the compiled driver of
:mod:`kinopt.ik.driver`: the caller's start first, then configurations of a stored table of
forward-kinematics samples whose pose lies nearest the target, then random starts, until an
attempt succeeds or the budget (``time_budget``, ``restarts``) is spent.

Why LM by default: on the TRAC-IK protocol (benchmarks/RESULTS.md) it succeeds more often and
about twice as fast as BFGS on the same residual (it uses the residual's Jacobian, BFGS only
the gradient of its square), and it keeps every iterate inside the joint limits, where BFGS
must be repaired afterwards. ``method="bfgs"`` (the seed's method, Wolfe constants
(0.1, 0.4)) stays one keyword away.
"""

from __future__ import annotations

from time import perf_counter
from typing import TYPE_CHECKING, Any, Literal

import numpy as np

from kinopt._intrinsics import HAS_CLOCK
from kinopt._jit import entry_point, solve_clock
from kinopt._validate import FloatArray, as_int, as_positive_float
from kinopt.analytic.data import settings
from kinopt.analytic.kernel import RAW, batch_kernel
from kinopt.analytic.solver import SEARCH_STEPS
from kinopt.errors import KinoptError
from kinopt.ik.batch import batch_of, batch_starts, progress_bar, run_chunks
from kinopt.ik.closed_form import closed_form_solver, hot_path
from kinopt.ik.driver import (
    Bounds,
    Outcome,
    RestartParams,
    SolveParams,
    Thresholds,
    restart_draws,
    target_features,
)
from kinopt.ik.kernels import FAMILIES, BatchOut, KernelFamily
from kinopt.status import BAD_SHAPE, BAD_START, BAD_START_COLLISION, BAD_TARGET

if TYPE_CHECKING:
    from kinopt.collision import Scene
    from kinopt.collision.bodies import ChainBodies
    from kinopt.collision.planar_bodies import PlanarBodies
    from kinopt.ik.constrained import ConstrainedIK
    from kinopt.ik.problem import IKProblem
    from kinopt.optimize.nlp import ConstrainedProblem
from kinopt.ik.result import BatchResult, IKResult
from kinopt.ik.seeds import SeedTable, build_seed_table, cached_seed_table, empty_seed_table
from kinopt.models.protocol import KinematicModel, TargetKind
from kinopt.models.robot import Robot
from kinopt.optimize.bfgs import BFGSOptions
from kinopt.optimize.lm import LMOptions, LMParams
from kinopt.result import History

__all__ = ["IKSolver", "Method"]

Method = Literal["lm", "bfgs", "sqp", "ipm", "analytic", "auto"]
# sqp / ipm run kinopt.ik.constrained, analytic / auto kinopt.analytic first (their
# driver records are LM's); only "bfgs" runs BFGS attempts.
_METHODS = ("lm", "bfgs", "sqp", "ipm", "analytic", "auto")
# A whole Robot's IK is a task stack, solved by its own class (named where a Robot is refused).
ROBOT_HINT = ("a whole Robot is solved by kinopt.TaskSolver(robot, frame=<link>) or "
              "kinopt.TaskSolver(robot, tasks), once by kinopt.solve_tasks")  # fmt: skip

# Stationarity test of the IK solves: tiny, so that a degenerate minimum (a target on the
# workspace boundary, where the gradient vanishes like error^(3/2)) is iterated down to the
# error threshold instead of being declared stationary early.
_GTOL = 1e-15
# After success, iterations continue until the residual norm is below
# min(POLISH_FACTOR * accept, POLISH_FLOOR) [m] (or no further progress is possible).
POLISH_FACTOR = 1e-3
POLISH_FLOOR = 1e-12
_POLISH_ITER = 10
# Seed table: configurations sampled once per (model, target kind, weight) and their pose
# features; restarts after q0 start from the nearest TABLE_SEEDS of them.
TABLE_SIZE = 1024
TABLE_SEEDS = 4
_NO_LIMIT = 2**62
# A collision-aware solve first makes up to this many attempts on the target rows alone (a
# solution clear of everything is the answer: kinopt.ik.kernels).
POSE_FIRST = 4
# The LM stall window of a solve with collision rows (see IKSolver.__init__).
COLLISION_STALL_WINDOW = 8
# Where the compiled code has no monotonic clock (see kinopt._intrinsics), a time budget
# without a restart count becomes this many restarts.
NO_CLOCK_RESTARTS = 200

def _read_only(a: FloatArray) -> FloatArray:
    """A read-only view of a (itself where it is one): the LM drivers take read-only starts,
    one array type (a writable and a read-only start would each compile the whole driver)."""
    if a.flags.writeable:
        a = a.view()
        a.setflags(write=False)
    return a


def _refuse_stopping_options(
    given: Any, defaults: Any, names: tuple[str, ...], what: str
) -> None:
    """KinoptError if ``given`` (an optimizer's options, or None) sets one of ``names``."""
    if given is None:
        return
    changed = [
        f"{n}={getattr(given, n)!r}" for n in names if getattr(given, n) != getattr(defaults, n)
    ]
    if changed:
        raise KinoptError(
            f"{what} sets {', '.join(changed)}, but an IK attempt stops by the IK's own "
            "thresholds: give tol / rotation_tol instead (and leave these at their defaults)"
        )


class IKSolver:
    """Inverse kinematics for one model and one set of options, built once, solved many times.

    Args:
        model: any model of :class:`~kinopt.models.protocol.KinematicModel`: a
            :class:`~kinopt.PlanarArm` (targets: (2,) positions) or a
            :class:`~kinopt.SerialChain` (4x4 poses, or (3,) positions with
            ``orientation=None``). A whole :class:`~kinopt.Robot` is solved by
            :class:`~kinopt.TaskSolver` (``TaskSolver(robot, frame=link)`` for one frame,
            ``TaskSolver(robot, tasks)`` for a stack).
        method: "lm" (Levenberg-Marquardt, keeps every iterate inside the limits; default),
            "bfgs" (BFGS with a strong-Wolfe line search; an end outside the limits is
            continued by LM), or the constrained programs of :mod:`kinopt.ik.constrained`:
            "sqp" (:mod:`kinopt.optimize.sqp`) or "ipm" (:mod:`kinopt.optimize.ipm`), the
            limits as bounds and each collision pair's distance as an inequality.
            "analytic": every solution by subproblem decomposition (:mod:`kinopt.analytic`;
            a SerialChain of 6 revolute joints with a spherical wrist or shoulder or three
            parallel axes, or of 7 whose other six are such with an end joint held; pose
            targets, no scene), checked by FK and polished to machine precision, in the
            limits, nearest q0 first: ``q`` the nearest, ``solutions`` all. A 7-joint chain
            searches its held joint (q0's value first, then 128 values across its range,
            coarse to fine) and returns the solutions at the first value that has some in
            the limits; where none has, LM from q0 takes over. "auto": "analytic" where the
            chain's structure allows and a solution exists, else "lm".
        orientation: "full" solves the 6-D pose; None only the position (chains).
        orientation_weight: w [m/rad] in r = (p - p_t, w log(R R_t')); > 0.
        tol, rotation_tol: success thresholds on the position [m] and rotation [rad] errors,
            re-checked on the returned q. After success the solve goes on until the residual
            is below min(1e-3 tol, 1e-12) or no further progress is possible, so a success is
            accurate to near machine precision, not just below tol.
        time_budget: wall-clock budget of one solve [s] (default 0.005, TRAC-IK's), read between
            attempts inside the compiled solve; None: no time limit. At least one attempt
            always runs. A search it ends with restarts left and no success is TIME_BUDGET
            (LOCAL_MINIMUM, IN_COLLISION, LIMITS_VIOLATED: only once every restart ran).
            (On a platform without clock_gettime, Linux and macOS have it, the budget is 200
            restarts instead.)
        restarts: most attempts after the first; None (default): as many as the time_budget
            allows. With time_budget=None it must be given.
        seed: seed (>= 0) of the random starts; mixed with the exact target and q0 of each
            call, so a call is reproducible and a retry from another q0 explores other starts.
        max_iter: most iterations per attempt (default: 30 for chains, 200 for planar arms,
            measured in benchmarks/RESULTS.md); with lm_options / bfgs_options, theirs.
        table_seeds: restarts drawn from the nearest stored samples before random ones (0:
            random restarts only).
        table_size: configurations in the seed table (sampled once per model and kept).
        bfgs_options, lm_options: the optimizers' own options (line search constants,
            damping, stall test, max_iter); their stopping thresholds (gtol, r_target,
            f_target) belong to the IK (tol, rotation_tol) and must stay at their defaults.
        scene: a :class:`~kinopt.Scene` of obstacles to stay ``margin`` away from (chains:
            in the base frame; planar arms: in the plane z = 0).
        collision: the model's collision bodies (:class:`~kinopt.collision.ChainBodies`,
            :class:`~kinopt.collision.PlanarBodies`); default with a scene: a chain's URDF
            collision spheres, a planar arm's links as segments. Given without a scene: self-
            collision only.
        margin: the clearance asked for [m] (>= 0, default 0.01); a success is at least this
            far from every obstacle (and, with ``self_collision``, between checked links) on
            the collision bodies, re-checked on the returned q; a target met only closer
            gives IN_COLLISION (after every restart; TIME_BUDGET where the clock ended the
            search). A q0 in collision (distance < 0) raises KinoptError.
        self_collision: with collision avoidance, also keep the bodies' link pairs apart.
        held_search: the order a 7-joint chain's analytic search tries its held joint after
            q0's value: "spread" (coarse to fine across the range: finds a branch in the
            fewest tries from an arbitrary q0) or "nearest" (outward from q0's value in
            equal steps: keeps the held joint near q0's, as tracking wants).

    Example:
        >>> import kinopt
        >>> solver = kinopt.IKSolver(kinopt.PlanarArm([3, 2, 1, 1]))
        >>> res = solver.solve([0.0, 0.0], q0=[0.3, 0.3, 0.3, 0.3])
        >>> res.success, res.nit, bool(res.position_error < 1e-12)
        (True, 9, True)
        >>> solver.solve([8.0, 0.0]).status.name
        'UNREACHABLE'
    """

    def __init__(
        self,
        model: KinematicModel,
        *,
        method: Method = "lm",
        orientation: Literal["full"] | None = "full",
        orientation_weight: float = 0.5,
        tol: float = 1e-9,
        rotation_tol: float = 1e-9,
        time_budget: float | None = 0.005,
        restarts: int | None = None,
        seed: int = 0,
        max_iter: int | None = None,
        table_seeds: int = TABLE_SEEDS,
        table_size: int = TABLE_SIZE,
        bfgs_options: BFGSOptions | None = None,
        lm_options: LMOptions | None = None,
        scene: Scene | None = None,
        collision: ChainBodies | PlanarBodies | None = None,
        margin: float = 0.01,
        self_collision: bool = True,
        held_search: Literal["spread", "nearest"] = "spread",
    ) -> None:
        if not isinstance(model, KinematicModel):
            raise KinoptError(
                f"model must be a kinopt model (PlanarArm, SerialChain), got {type(model).__name__}"
                + (f"; {ROBOT_HINT}" if isinstance(model, Robot) else "")
            )
        if method not in _METHODS:
            raise KinoptError(f"method must be one of {tuple(_METHODS)}, got {method!r}")
        kind = model.target_kind(orientation)
        weight = as_positive_float(orientation_weight, "orientation_weight")
        tol = as_positive_float(tol, "tol")
        rotation_tol = as_positive_float(rotation_tol, "rotation_tol")
        if time_budget is not None:
            time_budget = as_positive_float(time_budget, "time_budget")
        if restarts is not None:
            restarts = as_int(restarts, "restarts", minimum=0)
        if time_budget is None and restarts is None:
            raise KinoptError("give a budget: time_budget (seconds) or restarts (a count), or both")
        seed = as_int(seed, "seed", minimum=0)
        table_seeds = as_int(table_seeds, "table_seeds", minimum=0)
        table_size = as_int(table_size, "table_size", minimum=1)
        if max_iter is not None:
            max_iter = as_int(max_iter, "max_iter", minimum=0)
        self.model = model
        self.kind = kind
        self.method = method
        self.orientation_weight = weight
        self.tol = tol
        self.rotation_tol = rotation_tol
        self.time_budget = time_budget
        self.restarts = restarts
        self.seed = seed
        family = FAMILIES[kind.kernel]
        self._data = model.ik_data(kind, weight)
        self.scene = scene
        self._self_collision = bool(self_collision)
        self.bodies: ChainBodies | PlanarBodies | None = None
        # Rows of the solved residual: the target's, then the clearance rows if any.
        self.residual_rows = kind.m
        self.margin = margin
        if scene is not None or collision is not None:
            family, self._data = self._with_collision(scene, collision, margin, self_collision)
        self._family = family
        accept = min(tol, weight * rotation_tol) if kind.m == 6 else tol
        polish = min(POLISH_FACTOR * accept, POLISH_FLOOR)
        self._thresholds = Thresholds(
            tol, rotation_tol if kind.m == 6 else np.inf, accept, polish, 0.0
        )
        # With collision rows an attempt can stall against an obstacle (the penalty's
        # compromise); a stall test hands it to the next start.
        stall_kind = (
            kind
            if self.bodies is None
            else kind._replace(stall_window=max(kind.stall_window, COLLISION_STALL_WINDOW))
        )
        self._params = self._solve_params(
            method == "bfgs", stall_kind, polish, max_iter, lm_options, bfgs_options, restarts,
            time_budget, seed, table_seeds,
        )  # fmt: skip
        lo, hi = model.sample_box()
        self._bounds = Bounds(model.lower, model.upper, model.wrap, lo, hi)
        if table_seeds == 0:
            self._table = empty_seed_table(12 if kind.m == 6 else kind.m, model.n)
        elif self.bodies is None:
            self._table = cached_seed_table(model, family.table, self._data, kind, weight,
                                            table_size)  # fmt: skip
        else:
            self._table = self._clear_table(table_size)
        p = self._params
        local_iter = p.lm.max_iter if p.bfgs is None else max(p.lm.max_iter, p.bfgs.max_iter)
        self._rows = local_iter + p.polish.max_iter + 1
        self._spec = (method, tol, rotation_tol)
        self._start = model.default_start() if self.bodies is None else self._clear_start()
        self._start.setflags(write=False)
        self._entry: Any = None
        self._clearance: Any = None
        if self.bodies is not None:
            bodies, sc, own = self.bodies, self.scene, self_collision
            self._clearance = lambda q: bodies.clearances(q, sc, own)
        if held_search not in ("spread", "nearest"):
            raise KinoptError(f"held_search must be 'spread' or 'nearest', got {held_search!r}")
        self.held_search = held_search
        self._no_history = np.empty((0, 5 + model.n))
        self._no_history.setflags(write=False)
        self._setup_closed_form()
        self._constrained: ConstrainedIK | None = None
        if method in ("sqp", "ipm"):
            self._constrained = self._constrained_solver(max_iter)

    def _setup_closed_form(self) -> None:
        """The analytic route's state (method "analytic" / "auto"; none otherwise)."""
        self._analytic: Any = None
        if self.method in ("analytic", "auto"):
            self._analytic = closed_form_solver(self.model, self.kind, self.bodies, self.method)
        # a 7-joint chain's search over its held joint (> 0 spread, < 0 nearest; 0 for 6),
        # in the analytic kernel's data with the orientation weight
        self._analytic_steps = 0
        self._analytic_data: Any = None
        if self._analytic is not None:
            if self._analytic.fixed_joint is not None:
                spread = self.held_search == "spread"
                self._analytic_steps = SEARCH_STEPS if spread else -SEARCH_STEPS
            self._analytic_data = settings(
                self._analytic.data, self._analytic_steps, self.orientation_weight
            )
        self._hot: Any = None  # (the analytic solve, made on the first: _analytic_hot_path)

    def _constrained_solver(self, max_iter: int | None) -> ConstrainedIK:
        """The SQP / interior-point IK of :mod:`kinopt.ik.constrained` on this solver's
        set-up."""
        from kinopt.ik.constrained import ConstrainedIK, SolverSetup

        setup = SolverSetup(
            model=self.model, kind=self.kind, method=self.method, seed=self.seed,
            time_budget=self.time_budget, orientation_weight=self.orientation_weight,
            margin=self.margin, bodies=self.bodies, scene=self.scene,
            self_collision=self._self_collision, data=self._data, bounds=self._bounds,
            thresholds=self._thresholds, params=self._params, table=self._table,
            spec=self._spec, clearance=self._clearance, raise_bad_input=self.raise_bad_input,
        )  # fmt: skip
        return ConstrainedIK(setup, max_iter)

    def _q0_array(self, q0: Any) -> FloatArray:
        """q0 as an (n,) C-contiguous float64 array, as given where it already is one (the
        kernels check its values), or the default start."""
        if q0 is None:
            return self._start
        q = np.asarray(q0, dtype=np.float64)
        if q.shape != (self.model.n,) or not q.flags.c_contiguous:
            q = self.model.check_q(q0, "q0")
        return q

    def _analytic_hot_path(self) -> Any:
        """``solve`` for the analytic method (:func:`~kinopt.ik.closed_form.hot_path`), made
        on the first solve and set on the instance: it shadows the method from then on."""
        solve = hot_path(self._analytic_data, self.model, self._start, self._spec,
                         self._no_history, self.kernel_target, self._q0_array,
                         self._analytic_fallback)  # fmt: skip
        solve.__doc__ = IKSolver.solve.__doc__
        return solve

    def _analytic_fallback(self, t: Any, q: Any, q0: Any, out: FloatArray, began: float
                           ) -> IKResult:  # fmt: skip
        """The analytic hot path's answer where the kernel kept no solution for target t
        from q (its RAW row in out; the call began at ``began``, perf_counter): a shape the
        kernel does not take goes through the general conversion (KinoptError where it is
        wrong); KinoptError for bad values;
        "auto" and a 7-joint search that found none go on with LM from q0 (a search can
        miss a narrow branch); else q0 with its errors and the status that says why."""
        _, f, ep, er, status = out[RAW, :5]
        code = int(status)
        if code == BAD_SHAPE:
            assert self._hot is not None
            return self._hot(self.kernel_target(t), self._q0_array(q0))
        if code < 0:
            self.raise_bad_input(code, t, q, "target", "q0")
        if self.method == "auto" or self._analytic_steps:
            return self._solve_numeric(t, q0)
        outcome = Outcome(q=q.copy(), f=float(f), grad_norm=0.0, position_error=float(ep),
                          rotation_error=float(er), nit=0, nfev=1, attempts=1, optimizer_code=0,
                          status_code=code, min_error=0.0)  # fmt: skip
        return IKResult(outcome, self._no_history, self._spec, perf_counter() - began, out[:0])

    def _with_collision(
        self, scene: Any, collision: Any, margin: Any, self_collision: bool
    ) -> tuple[KernelFamily, tuple[Any, ...]]:
        """The collision family and its data (the model's, the bodies', the row count)."""
        from kinopt.collision import Scene
        from kinopt.collision.bodies import as_bodies

        if scene is not None and not isinstance(scene, Scene):
            raise KinoptError(f"scene must be a kinopt.Scene, got {type(scene).__name__}")
        self.scene = Scene() if scene is None else scene
        self.margin = float(margin)
        if not (np.isfinite(self.margin) and self.margin >= 0.0):
            raise KinoptError(f"margin must be a finite number >= 0 [m], got {margin!r}")
        self.bodies = as_bodies(self.model, collision)
        rows = self.bodies.rows(self.scene, bool(self_collision))
        if rows == 0:
            raise KinoptError(
                "nothing to avoid: the scene is empty and the bodies have no self-collision "
                "pairs (or self_collision=False)"
            )
        coll = self.bodies.kernel_data(self.scene, self.margin, bool(self_collision))
        self.residual_rows = self.kind.m + rows
        return FAMILIES[self.kind.kernel + "+collision"], (*self._data, coll, rows)

    def _clear_table(self, size: int) -> SeedTable:
        """A seed table of configurations at least the margin clear: uniform samples of the
        start box, the collision-free ones kept (up to ``size``; at most 8 size drawn)."""
        assert self.bodies is not None
        rng = np.random.default_rng(0)
        lo, hi = self.model.sample_box()
        coll, rows = self._data[-2], self._data[-1]
        kept: list[FloatArray] = []
        count = 0
        for _ in range(8):
            configs = rng.uniform(lo, hi, size=(size, self.model.n))
            good = configs[self.bodies.clear_mask(configs, coll, rows)]
            kept.append(good)
            count += good.shape[0]
            if count >= size:
                break
        clear = np.ascontiguousarray(np.vstack(kept)[:size])
        if clear.shape[0] == 0:
            return empty_seed_table(12 if self.kind.m == 6 else self.kind.m, self.model.n)
        return build_seed_table(self._family.table(self._data, clear, self.kind.m), clear)

    def _clear_start(self) -> FloatArray:
        """The default start: the model's, or (if that collides) the first seed-table or
        seeded random configuration at least the margin clear."""
        assert self.bodies is not None and self.scene is not None
        candidates = [self.model.default_start(), *self._table.configs]
        rng = np.random.default_rng(self.seed)
        candidates += [self.model.random_configuration(rng) for _ in range(1000)]
        configs = np.ascontiguousarray(candidates, dtype=np.float64)
        clear = np.flatnonzero(self.bodies.clear_mask(configs, self._data[-2], self._data[-1]))
        if clear.size:
            return configs[clear[0]].copy()
        raise KinoptError(
            "no collision-free configuration found among 2000 samples: is the robot inside an "
            "obstacle at every configuration? Check the scene (and give q0)"
        )

    @staticmethod
    def _solve_params(
        bfgs_attempts: bool,
        kind: TargetKind,
        polish: float,
        max_iter: int | None,
        lm_options: LMOptions | None,
        bfgs_options: BFGSOptions | None,
        restarts: int | None,
        time_budget: float | None,
        seed: int,
        table_seeds: int,
    ) -> SolveParams:
        """The records the driver takes. The IK's own thresholds (``tol``, ``rotation_tol``
        and the polish after success) decide when an attempt stops, so an optimizer option
        that would set them (gtol, r_target, f_target) or a ``max_iter`` beside the options'
        own is refused rather than silently replaced."""
        _refuse_stopping_options(lm_options, LMOptions(), ("gtol", "r_target"), "lm_options")
        _refuse_stopping_options(bfgs_options, BFGSOptions(), ("gtol", "f_target"),
                                 "bfgs_options")  # fmt: skip
        if max_iter is not None and (lm_options is not None or bfgs_options is not None):
            raise KinoptError("give max_iter, or the max_iter of lm_options / bfgs_options, "
                              "not both")  # fmt: skip
        probe = 0
        if lm_options is None:
            lm_options = LMOptions(
                max_iter=kind.max_iter if max_iter is None else max_iter,
                stall_window=kind.stall_window,
            )
            # The first attempt gives up early when stored seeds near the target come next.
            probe = kind.probe_iter if table_seeds > 0 else 0
        if bfgs_options is None:
            bfgs_options = BFGSOptions(max_iter=200 if max_iter is None else max_iter)
        lm = lm_options.params._replace(gtol=_GTOL, r_target=polish)
        first = lm._replace(probe_iter=probe) if probe else lm
        polish_lm = LMParams(
            _GTOL, polish, lm.xtol, _POLISH_ITER, lm.tau, 0, lm.stall_ratio, 0, lm.probe_ratio
        )
        bfgs = bfgs_options.params._replace(gtol=_GTOL, f_target=0.5 * polish * polish)
        if restarts is None and not HAS_CLOCK:
            restarts = NO_CLOCK_RESTARTS  # no clock in compiled code here: a count instead
        restart = RestartParams(
            _NO_LIMIT if restarts is None else restarts + 1,
            0 if time_budget is None else max(1, round(time_budget * 1e9)),
            seed,
            table_seeds,
            POSE_FIRST,
        )
        return SolveParams(first, lm, polish_lm, bfgs if bfgs_attempts else None, restart)

    # --- one target ------------------------------------------------------------------------
    @property
    def closed_form(self) -> bool:
        """True where solves take the closed form: method "analytic", or "auto" on a chain
        whose axes allow it (False: "auto" solves by LM)."""
        return self._analytic is not None

    @property
    def family(self) -> KernelFamily:
        """The compiled kernels of the model's target kind (:mod:`kinopt.ik.kernels`)."""
        return self._family

    @property
    def constrained(self) -> ConstrainedIK | None:
        """With method "sqp" or "ipm": the constrained form of the problems
        (:class:`~kinopt.ik.constrained.ConstrainedIK`); None otherwise."""
        return self._constrained

    def kernel_target(self, target: Any) -> FloatArray:
        """``target`` checked and in the kernels' form (a chain's (4, 4) pose, a position
        target as the pose of identity rotation; a planar arm's (2,) position); KinoptError
        naming what is valid."""
        kind = self.kind
        try:
            arr = np.asarray(target, dtype=np.float64)
        except (TypeError, ValueError):
            arr = np.empty(0)
        if arr.shape == kind.kernel_shape and arr.flags.c_contiguous:
            return arr
        if arr.shape == (4, 4) and kind.m == 3:  # a pose given for a position target
            arr = arr[:3, 3]
        if arr.shape != kind.shape:
            hint = (
                "a 4x4 homogeneous pose (use kinopt.pose(position, wxyz=...)), or pass "
                "orientation=None for a (3,) position"
                if kind.m == 6
                else f"a {kind.shape} position [m]"
            )
            raise KinoptError(f"target must be {hint}; got shape {np.shape(arr)}")
        return self.model.as_kernel_targets(arr[None], kind)[0]

    def _q0(self, q0: Any) -> FloatArray:
        """q0 as a read-only (n,) array: the kernels take one array type (a writable and a
        read-only q0 would each compile the whole driver)."""
        return _read_only(self._q0_array(q0))

    def solve(self, target: Any, q0: Any = None) -> IKResult:
        """Solve for ``target`` from ``q0`` ((n,), inside the limits; default: the model's
        default start); returns an :class:`~kinopt.IKResult` (never raises for a target it
        cannot reach; raises KinoptError for bad input)."""
        if self._analytic is not None:  # (after the first solve, the instance's own solve)
            if self._hot is None:
                self._hot = self.solve = self._analytic_hot_path()  # type: ignore[method-assign]
            return self._hot(target, q0)  # (a bound solve taken before that comes here)
        return self._solve_numeric(target, q0)

    def _solve_numeric(self, target: Any, q0: Any) -> IKResult:
        """:meth:`solve` by the numeric method (LM, BFGS, SQP, IPM)."""
        # (once the entry point is taken nothing compiles: the plain clock, ~0.1 us less)
        clock = solve_clock if self._entry is None else perf_counter
        began = clock()
        t = self.kernel_target(target)
        q = self._q0(q0)
        if self._constrained is not None:
            return self._constrained.solve(t, q, None, began=began)[0]
        history = np.empty((self._rows, 5 + q.shape[0]))
        args = (
            self._data,
            t,
            q,
            self._bounds,
            self._thresholds,
            self._params,
            self._table,
            history,
        )
        if self._entry is None:  # the first solve: dispatch (compile or load), then go direct
            raw = self._family.solve(*args)
            self._entry = entry_point(self._family.solve, args)
        else:
            raw = self._entry(*args)
        outcome = tuple.__new__(Outcome, raw)
        if outcome.status_code < 0:
            self.raise_bad_input(outcome.status_code, t, q, "target", "q0")
        return IKResult(outcome, history, self._spec, clock() - began,
                        clearance=self._clearance)  # fmt: skip

    def solve_warm(
        self, target: Any, q0: Any = None, multipliers: Any = None
    ) -> tuple[IKResult, FloatArray]:
        """With method "sqp" or "ipm": :meth:`solve`, warm-started from a previous solve's
        ``multipliers`` (the second item this returns; None: a cold start), e.g. along a
        trajectory. Returns (result, the returned attempt's constraint multipliers)."""
        if self._constrained is None:
            raise KinoptError(
                f"solve_warm needs method 'sqp' or 'ipm' (multipliers), this solver uses "
                f"{self.method!r}"
            )
        began = solve_clock()
        t = self.kernel_target(target)
        q = self._q0(q0)
        lam = None
        if multipliers is not None:
            lam = np.asarray(multipliers, dtype=np.float64)
            if lam.shape != (self._constrained.m,) or not np.isfinite(lam).all():
                raise KinoptError(
                    f"multipliers must be a finite ({self._constrained.m},) array (from a "
                    f"previous solve_warm), got shape {lam.shape}"
                )
        return self._constrained.solve(t, q, lam, began=began)

    def constrained_problem(self, target: Any) -> ConstrainedProblem:
        """With method "sqp" or "ipm": the :class:`~kinopt.optimize.nlp.ConstrainedProblem`
        one attempt solves for ``target`` (:mod:`kinopt.ik.constrained`)."""
        if self._constrained is None:
            raise KinoptError(
                f"constrained_problem needs method 'sqp' or 'ipm', this solver uses {self.method!r}"
            )
        t = self.kernel_target(target)
        if not np.isfinite(t).all():
            raise KinoptError("target must be finite (no NaN or inf)")
        return self._constrained.problem(t)

    def build(self, target: Any) -> IKProblem:
        """The inspectable :class:`~kinopt.IKProblem` of one target (value, gradient, ...)."""
        from kinopt.ik.problem import IKProblem

        t = self.kernel_target(target)
        if not np.isfinite(t).all():
            raise KinoptError("target must be finite (no NaN or inf)")
        args = self._family.args(self._data, t, self.model.n)
        min_error = self._family.min_error(self._data, t)
        return IKProblem(self, t, args, float(min_error))

    def raise_bad_input(
        self, code: int, target: FloatArray, q: FloatArray, tname: str, qname: str
    ) -> None:
        """Raise the KinoptError of a kernel's bad-input ``code`` (:mod:`kinopt.status`)
        for ``target`` and ``q`` (named ``tname``, ``qname`` in the message)."""
        if code == BAD_TARGET:
            if not np.isfinite(target).all():
                raise KinoptError(f"{tname} must be finite (no NaN or inf)")
            raise KinoptError(
                f"{tname} must be a rigid transform: orthonormal rotation (det +1), last row "
                "0 0 0 1"
            )
        inside = bool(np.all((q >= self.model.lower) & (q <= self.model.upper)))
        if code == BAD_START_COLLISION and inside:
            from kinopt.collision.bodies import check_q_clear

            assert self.bodies is not None and self.scene is not None
            check_q_clear(self.bodies, q, self.scene, qname, self._self_collision)
            raise KinoptError(f"{qname} is in collision (a collision distance < 0)")
        if code in (BAD_START, BAD_START_COLLISION):
            self.model.check_q(q, qname)  # NaN / inf
            lower, upper = self.model.lower, self.model.upper
            i = int(np.flatnonzero((q < lower) | (q > upper))[0])
            raise KinoptError(
                f"{qname} must lie within the joint limits; joint {i} has {qname}={q[i]} "
                f"outside [{lower[i]}, {upper[i]}]"
            )

    def all_solutions(self, target: Any, q0: Any = None, *, restarts: int = 29) -> IKResult:
        """Run 1 + ``restarts`` single local solves (q0, then the random starts of
        :meth:`solve`: :func:`~kinopt.ik.driver.restart_draws`) and collect the distinct
        solutions (joint values equal to 1e-6, modulo 2 pi for wrapping joints), sorted by
        distance to q0, in ``result.solutions``; ``result.q`` is the nearest one."""
        began = solve_clock()
        attempts = 1 + as_int(restarts, "restarts", minimum=0)
        if self._analytic is not None:  # (every solution already, exactly)
            return self.solve(target, q0)
        p = self._params  # single full attempts: no restarts, no early probe
        single = p._replace(first=p.lm, restart=p.restart._replace(max_attempts=1))
        t = self.kernel_target(target)
        start = self._q0(q0)
        draws = restart_draws(self.seed, target_features(t, self.kind, self.orientation_weight),
                              start, self._bounds.sample_lo, self._bounds.sample_hi)  # fmt: skip
        found: list[tuple[Outcome, FloatArray | History]] = []
        best: tuple[Outcome, FloatArray | History] | None = None
        wrap = self.model.wrap
        for k in range(attempts):
            x0 = start if k == 0 else next(draws)
            history: FloatArray | History
            if self._constrained is not None:
                if k > 0 and self.bodies is not None and not self._clear(x0):
                    continue  # a random start in collision: not a start
                one = self._constrained.solve(t, x0, single=True)[0]
                out, history = one.outcome, one.history
            else:
                history = np.empty((self._rows, 5 + self.model.n))
                raw = self._family.solve(
                    self._data, t, x0, self._bounds, self._thresholds, single, self._table,
                    history,
                )  # fmt: skip
                out = tuple.__new__(Outcome, raw)
            if out.status_code == BAD_START_COLLISION and k > 0:
                continue  # a random start in collision: not a start
            if out.status_code < 0:
                self.raise_bad_input(out.status_code, t, x0, "target", "q0")
            if out.status_code == 0:
                if not any(np.abs(_angle_diff(out.q, o.q, wrap)).max() < 1e-6 for o, _ in found):
                    found.append((out, history))
            elif best is None or out.f < best[0].f:
                best = (out, history)
        if found:
            found.sort(key=lambda oh: float(np.linalg.norm(_angle_diff(oh[0].q, start, wrap))))
            best = found[0]
        assert best is not None
        outcome, history = best
        outcome = outcome._replace(attempts=attempts)
        sols = np.array([o.q for o, _ in found]).reshape(-1, self.model.n)
        return IKResult(outcome, history, self._spec, solve_clock() - began, sols)

    def _clear(self, q: FloatArray) -> bool:
        """q at least the margin clear (with collision bodies)."""
        assert self.bodies is not None
        configs = np.ascontiguousarray(q[None], dtype=np.float64)
        return bool(self.bodies.clear_mask(configs, self._data[-2], self._data[-1])[0])

    # --- many targets ----------------------------------------------------------------------
    def solve_batch(
        self,
        targets: Any,
        q0: Any = None,
        *,
        chunk_size: int = 8192,
        progress: bool | None = None,
    ) -> BatchResult:
        """Solve N targets at once on all cores (threads running the compiled batch loop with
        the GIL released; ``NUMBA_NUM_THREADS`` of them), each exactly as :meth:`solve`.

        Args:
            targets: (N, 2) positions (planar), (N, 4, 4) poses, or (N, 3) positions with
                orientation=None.
            q0: (n,) start for every target, or (N, n) one per target; default as solve.
            chunk_size: targets per compiled call (the progress bar advances per chunk).
            progress: show a progress bar (tqdm); None: only when stderr is a terminal and
                there is more than one chunk.

        Each target's random stream depends only on the seed, its target and its start, so a
        batch gives the same answers as a loop of :meth:`solve` (with a restart budget rather
        than a time budget), whatever the chunking, the threads or the Dask workers.
        """
        began = solve_clock()
        chunk_size = as_int(chunk_size, "chunk_size", minimum=1)
        arr = self.model.as_kernel_targets(targets, self.kind)
        count = arr.shape[0]
        starts = batch_starts(self.model, q0, count)
        n = self.model.n
        if self._constrained is not None:  # sqp / ipm: one solve after another, this thread
            return batch_of([self.solve(arr[i], starts[i]) for i in range(count)], n, began)
        out = BatchOut(
            np.empty((count, n)),
            np.empty(count),
            np.empty(count),
            np.empty(count, dtype=np.int64),
            np.empty(count, dtype=np.int64),
            np.empty(count, dtype=np.int64),
        )
        bar = progress_bar(progress, count, chunk_size, "solve_batch")
        rest = None  # (analytic: the targets LM still solves)
        if self._analytic is not None:
            out.nit[:], out.attempts[:] = 0, 1
            data = self._analytic_data

            def closed_form_slice(lo: int, hi: int) -> None:
                batch_kernel(data, arr[lo:hi], starts[lo:hi], out.q[lo:hi],
                             out.position_error[lo:hi], out.rotation_error[lo:hi],
                             out.status[lo:hi])  # fmt: skip

            run_chunks(count, chunk_size, closed_form_slice)
            fallback = self.method == "auto" or self._analytic_steps != 0
            rest = np.flatnonzero(out.status > 0) if fallback else np.empty(0, dtype=np.int64)
            if bar is not None:
                bar.update(count - rest.size)

        def solve_slice(lo: int, hi: int) -> None:
            if rest is None:
                part = BatchOut(*(a[lo:hi] for a in out))
                self._family.batch(
                    self._data, arr[lo:hi], _read_only(starts[lo:hi]), self._bounds,
                    self._thresholds, self._params, self._table, self._rows, part,
                )  # fmt: skip
                return
            pick = rest[lo:hi]  # (the analytic misses, by LM)
            part = BatchOut(*(np.ascontiguousarray(a[pick]) for a in out))
            self._family.batch(
                self._data, np.ascontiguousarray(arr[pick]),
                _read_only(np.ascontiguousarray(starts[pick])), self._bounds, self._thresholds,
                self._params, self._table, self._rows, part,
            )  # fmt: skip
            for full, got in zip(out, part, strict=True):
                full[pick] = got

        run_chunks(count if rest is None else rest.size, chunk_size, solve_slice, bar)
        if bar is not None:
            bar.close()
        bad = np.flatnonzero(out.status < 0)
        if bad.size:
            i = int(bad[0])
            self.raise_bad_input(
                int(out.status[i]), arr[i], starts[i], f"targets[{i}]", f"q0[{i}]"
            )
        return BatchResult(
            q=out.q, success=out.status == 0, status=out.status.astype(np.int8),
            position_error=out.position_error, rotation_error=out.rotation_error, nit=out.nit,
            attempts=out.attempts, time=solve_clock() - began,
        )

    def __repr__(self) -> str:
        budget = f"time_budget={self.time_budget}" if self.time_budget is not None else ""
        if self.restarts is not None:
            budget += ("," if budget else "") + f" restarts={self.restarts}"
        return f"IKSolver({self.model!r}, {self.kind.name}, method={self.method!r}, {budget})"


def _angle_diff(a: FloatArray, b: FloatArray, wrap: np.ndarray) -> FloatArray:
    d = a - b
    return np.where(wrap, np.mod(d + np.pi, 2.0 * np.pi) - np.pi, d)
