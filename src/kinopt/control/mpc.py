r"""Model predictive control: every control tick, a short-horizon plan from the robot's
current state to a (moving) target among (moving) obstacles, its first stage applied, the
plan shifted to warm-start the next tick.

**The plan.** With the current joints :math:`q_0` and velocities :math:`v_0`, the
variables are the joint positions :math:`q_1 \dots q_N` of the next N ticks (``horizon``,
spacing ``dt`` [s]); the velocities and accelerations are their differences,
:math:`v_k = (q_k - q_{k-1}) / \Delta t` and :math:`a_k = (v_k - v_{k-1}) / \Delta t`. The
plan solves

.. math:: \min_{q_1..q_N} \sum_{k=1}^{N} \frac{w_k}{2} \|r(q_k)\|^2
    + \frac{w_e \Delta t}{2} \sum_k \|v_k\|^2 + \frac{w_s \Delta t}{2} \sum_k \|a_k\|^2
    + \frac{w_p \Delta t}{2} \sum_k \|q_k - \bar q\|^2

subject to :math:`l \le q_k \le u` (bounds), :math:`|v_k| \le v_{\max}`, :math:`|a_k| \le
a_{\max}` (linear rows) and, with a scene, every collision distance of every stage at least
the margin (:mod:`kinopt.ik.constrained`'s saturated clearance rows), each stage against
its own obstacles: the scene held over the horizon, or the obstacles predicted at each
stage (a moving obstacle's scripted path: the plan then clears where it will be). r is the
IK residual of the stage's target (position, or the 6-D pose with ``orientation_weight``):
one target held over the horizon, or the target predicted at each stage (a scripted path's next N
points: a moving target is then tracked without lag); :math:`w_k` = ``tracking_weight`` for
k < N and ``terminal_weight`` for the last stage. The control effort is the seed's energy
(the squared joint velocities), the smoothness the squared accelerations; the posture
term (``posture_weight``, toward ``posture`` :math:`\bar q`, by default the first state the
controller sees) holds a redundant arm's self-motion: without it the Panda's elbow drifted
a little every lap of a 6-D circle until joint 2 reached its limit (every third lap,
tracking errors of 25 mm; 13 % of the ticks above 5 mm); its default is small enough to
cost the tracking nothing measurable (a 0.5 rad deviation weighs as a 0.02 mm error).

**Terminal braking rows.** The last stage must be able to stop within the joint limits at
the acceleration limit: per joint, :math:`q_N + \max(v_N, 0)^2 / (2 a_{\max}) \le u` and
:math:`q_N - \min(v_N, 0)^2 / (2 a_{\max}) \ge l` (C^1). Without them a plan could end
moving fast toward a limit it no longer had time to brake for: on the Panda's circle a
joint reached its limit at 0.29 rad/s with 4 mm left, 5.6 mm of braking needed, and the
safe stop could not keep it inside. With them the shifted plan followed by braking is
feasible at the next tick (the limits are recursively feasible).

**Terminal condition for tracking: a cost, not a constraint.** A terminal equality
:math:`r(q_N) = 0` is infeasible whenever the target moves faster, or jumps farther, than
the limits let the arm follow within N ticks, and an infeasible plan leaves the controller
with nothing but its safe stop; a heavier terminal weight pulls the plan's end onto the
target whenever that is possible and degrades gracefully when it is not.

**Solver.** The SQP of :mod:`kinopt.optimize.sqp` on one compiled callback
(:func:`chain_mpc_evaluate` / :func:`planar_mpc_evaluate`); Hessian: Gauss-Newton for the
tracking terms plus the exact (constant) Hessian of the effort and smoothness terms, which
makes it positive definite (``effort_weight`` > 0). Each tick starts from the previous plan
shifted by one stage (its last stage repeated) and its shifted multipliers. (The interior
point, warm-started the same way with a small barrier parameter, ran into its iteration
limit on most ticks of a Panda circle among a moving sphere and fell back to the safe stop:
an interior point's warm starts are weak, so it is not offered here.)

**Command and safety.** The command is the joint velocity :math:`v_1` for the next tick (the
robot is taken to integrate it: :math:`q \leftarrow q + v_1 \Delta t`). It is returned only
if, re-checked, it keeps the next position inside the limits, the velocity and the
acceleration within theirs (clipped into that box exactly: the solve meets its linear rows
to ``MPC_TOL``) and the next configuration's distances at least the margin, and only from a
plan that is feasible as a whole (the first stage to ``MPC_TOL``, the later stages'
clearances to ``LATER_STAGE_SLACK`` of the margin, the terminal braking rows). **Real-time
iterations**: the solve runs in chunks of ``CHUNK`` SQP iteration(s), warm from the last
tick's iterate (feasible or not: the iteration goes on where the last tick stopped, as in
acados' real-time iteration scheme) and its multipliers; each chunk's feasible plan is the
command's candidate, until the plan converges or the per-tick ``time_budget`` would be
spent (status ``TIME_BUDGET``: the last feasible plan's command). If no chunk gave a
feasible plan, the last feasible plan, shifted and continued by braking, is the fallback
(feasible with the obstacles where it saw them; re-checked against the new ones). A
chunk starts only if the time spent plus the chunks' expected duration (the latest
chunk's at once if it was longer, else a decaying average) stays within the budget, so a
tick overruns it by at most one chunk slower than the ones before it. The default budget,
1.5 ms, is a 500 Hz loop's (the issue's real-time figure); ``None`` runs up to
``MAX_CHUNKS`` chunks, the same iterations on every machine. Where no feasible command was
found the controller **stops safely**: each joint decelerates at most at its acceleration
limit, the velocity clipped so the next position stays inside the limits (status
``SAFE_STOP``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from kinopt._jit import solve_clock
from kinopt._validate import FloatArray, as_int, as_positive_float, as_vector
from kinopt.collision.scene import Scene, obstacle_bounds
from kinopt.control.mpc_program import (
    PROGRAMS,
    difference_offsets,
    difference_operators,
)
from kinopt.errors import KinoptError
from kinopt.ik.constrained import CAP_BAND
from kinopt.ik.solver import IKSolver
from kinopt.models.protocol import KinematicModel
from kinopt.models.robot import Robot
from kinopt.optimize.nlp import NLPParams, result_of
from kinopt.pose import rotation_angle
from kinopt.result import Result
from kinopt.status import Status

__all__ = ["MPC", "MPCCommand"]

# Solver iterations per chunk: the time budget and the feasibility of the command are
# checked between chunks.
CHUNK = 1
# Most chunks per tick.
MAX_CHUNKS = 50
# The default per-tick time budget [s]: a 500 Hz loop with a quarter of its period left to
# the robot's own.
TIME_BUDGET = 1.5e-3
# KKT tolerance of a tick's plan (its first stage is applied and the rest re-planned next
# tick: far below the tracking accuracy asked, 1e-3 m, is enough).
MPC_TOL = 1e-6
# How far outside the joint limits a given state q may lie (rounding) [rad].
FEASIBLE_TOL = 1e-9
# How far below the margin a plan's stages after the first may come (a fraction of the
# margin): they are re-planned before they run, against the obstacles seen then.
LATER_STAGE_SLACK = 0.5


@dataclass(frozen=True)
class MPCCommand(Result):
    """One tick of :meth:`MPC.step`.

    Attributes:
        velocity: (n,) joint velocities for the next tick [rad/s or m/s].
        status: CONVERGED, MAX_ITER (the chunks ran out, the command feasible), TIME_BUDGET
            (the budget ran out; the best feasible command found), or SAFE_STOP (no feasible
            command: decelerating within the limits).
        plan: (N + 1, n) the predicted positions q_0..q_N (q_0 the state).
        nit: solver iterations this tick; time: seconds the tick spent solving [s]
            (loading or compiling kernels not counted).
        tracking_error: the residual norm of the plan's first stage [m, or m and w rad].
        feasible: whether the command passed its re-check, safe to apply (False only with
            SAFE_STOP; True also where the iterations or the budget ran out first).
    """

    velocity: FloatArray
    status: Status
    plan: FloatArray
    nit: int
    time: float
    tracking_error: float
    feasible: bool

    @property
    def message(self) -> str:
        """How the tick ended: converged or not, and whether the command may be applied."""
        applied = ("the command is feasible" if self.feasible
                   else "no feasible command: decelerating within the limits")  # fmt: skip
        return (f"{self.status.description} after {self.nit} iterations in "
                f"{1e3 * self.time:.3g} ms; {applied}")  # fmt: skip


class MPC:
    """A receding-horizon controller for a planar arm or serial chain (module text).

    Args:
        model: a :class:`~kinopt.PlanarArm` or :class:`~kinopt.SerialChain`.
        horizon: stages N >= 1 (default 10); dt: their spacing [s] > 0 (default 10 ms).
        velocity_limit, acceleration_limit: per joint (scalar or (n,)) [rad/s, rad/s^2] > 0.
        scene: obstacles (a :class:`~kinopt.Scene`); ``step`` may pass a moved copy with the
            same obstacles (count and kinds). collision: the bodies (default: the model's
            URDF spheres, or capsules for a planar arm); margin [m]; self_collision.
        orientation: "full" (6-D pose targets for a chain) or None (position only).
        orientation_weight: w [m/rad] of the rotation residual.
        tracking_weight, terminal_weight: w_k of the stages before the last and of the last.
        effort_weight (> 0), smoothness_weight (>= 0), posture_weight (>= 0): w_e, w_s, w_p
            of the module text; posture: (n,) the posture q-bar [rad] (None: the first state
            stepped from, again after reset()).
        time_budget: seconds of solving per tick (loading or compiling kernels not counted;
            default 1.5 ms; None: up to MAX_CHUNKS chunks of CHUNK iterations, the same
            iterations on every machine).
    """

    def __init__(
        self,
        model: KinematicModel,
        *,
        horizon: int = 10,
        dt: float = 0.01,
        velocity_limit: Any = 2.0,
        acceleration_limit: Any = 20.0,
        scene: Scene | None = None,
        collision: Any = None,
        margin: float = 0.01,
        self_collision: bool = True,
        orientation: Literal["full"] | None = "full",
        orientation_weight: float = 0.5,
        tracking_weight: float = 1.0,
        terminal_weight: float = 10.0,
        effort_weight: float = 1e-4,
        smoothness_weight: float = 1e-7,
        posture_weight: float = 1e-3,
        posture: Any = None,
        time_budget: float | None = TIME_BUDGET,
    ) -> None:
        if not isinstance(model, KinematicModel):
            raise KinoptError(
                f"model must be a kinopt model (PlanarArm, SerialChain), got {type(model).__name__}"
                + ("; a whole Robot's task stack: kinopt.StackMPC(robot, tasks=...)"
                   if isinstance(model, Robot) else "")
            )
        self.model = model
        self._ik = IKSolver(
            model, method="sqp", orientation=orientation, orientation_weight=orientation_weight,
            scene=scene, collision=collision, margin=margin, self_collision=self_collision,
            restarts=0, time_budget=None, table_seeds=0,
        )  # fmt: skip
        constrained = self._ik.constrained
        assert constrained is not None
        self._constrained = constrained
        kernel = self._ik.kind.kernel
        self._evaluate, self._entry = PROGRAMS[kernel]
        self._self_collision = bool(self_collision)
        self.scene: Scene = Scene() if self._ik.scene is None else self._ik.scene
        self._me = 0  # equality rows per stage (a task stack's hard levels)
        self._mc = constrained.m
        self._m_res = self._ik.kind.m
        self._coll = constrained.coll_args
        self._setup(
            model.n, model.lower, model.upper, horizon, dt, velocity_limit,
            acceleration_limit, tracking_weight, terminal_weight, effort_weight,
            smoothness_weight, posture_weight, posture, time_budget,
            LATER_STAGE_SLACK * self._ik.margin,
        )  # fmt: skip
        self._stage_scenes(self.scene)

    def _setup(
        self, n: int, lower: FloatArray, upper: FloatArray, horizon: Any, dt: Any,
        velocity_limit: Any, acceleration_limit: Any, tracking_weight: Any,
        terminal_weight: Any, effort_weight: Any, smoothness_weight: Any,
        posture_weight: Any, posture: Any, time_budget: Any, later_slack: float,
    ) -> None:  # fmt: skip
        """The options and matrices every plan has (n variables per stage within [lower,
        upper]); the model's own (rows per stage: _me, _mc, _m_res) are set before."""
        self.horizon = as_int(horizon, "horizon", minimum=1)
        self.dt = as_positive_float(dt, "dt")
        self._n = n
        self.velocity_limit = _per_joint(velocity_limit, n, "velocity_limit")
        self.acceleration_limit = _per_joint(acceleration_limit, n, "acceleration_limit")
        self.effort_weight = as_positive_float(effort_weight, "effort_weight")
        self.smoothness_weight = float(smoothness_weight)
        if not (np.isfinite(self.smoothness_weight) and self.smoothness_weight >= 0.0):
            raise KinoptError(
                f"smoothness_weight must be a finite number >= 0, got {smoothness_weight!r}"
            )
        self.posture_weight = float(posture_weight)
        if not (np.isfinite(self.posture_weight) and self.posture_weight >= 0.0):
            raise KinoptError(
                f"posture_weight must be a finite number >= 0, got {posture_weight!r}"
            )
        self._posture = None if posture is None else as_vector(posture, "posture", n).copy()
        self._rest = self._posture
        tracking = as_positive_float(tracking_weight, "tracking_weight")
        terminal = as_positive_float(terminal_weight, "terminal_weight")
        self.time_budget = (
            None if time_budget is None else as_positive_float(time_budget, "time_budget")
        )
        self._later_slack = later_slack
        self._hard_tol = MPC_TOL  # the applied stage's equality rows
        self._weights = np.full(self.horizon, tracking)
        self._weights[-1] = terminal
        dv, da = difference_operators(n, self.horizon, self.dt)
        self._dv, self._da = dv, da
        self._quad = self.dt * (
            self.effort_weight * dv.T @ dv
            + self.smoothness_weight * da.T @ da
            + self.posture_weight * np.eye(n * self.horizon)
        )
        self._rows = _linear_rows(dv, da, n, self.horizon)
        self._vmax = np.tile(self.velocity_limit, (self.horizon, 1))
        self._amax = np.tile(self.acceleration_limit, (self.horizon, 1))
        self._chunk_time = 0.0
        self._lo = np.asarray(lower, dtype=np.float64)
        self._hi = np.asarray(upper, dtype=np.float64)
        self._lower = np.tile(lower, self.horizon)
        self._upper = np.tile(upper, self.horizon)
        self._params = NLPParams(MPC_TOL, CHUNK, 1e-4, True, 0.1, 1e-10, -np.inf)
        self._plan: FloatArray | None = None  # the last iterate and its multipliers
        self._lam: FloatArray | None = None
        self._fallback: FloatArray | None = None  # the last feasible plan
        self._v = np.zeros(n)
        nv, m = n * self.horizon, self.rows  # the re-check's scratch (values only)
        self._scratch = (np.zeros(m), np.empty(nv), np.empty((nv, nv)), np.empty(m),
                         np.empty((m, nv)))  # fmt: skip

    @property
    def rows(self) -> int:
        """Constraint rows of a plan: me equality rows per stage (none for a model), 4 n
        per stage (velocity and acceleration, both signs), the mc inequality (clearance)
        rows of each stage, and 2 n terminal braking rows."""
        return self.horizon * (self._me + 4 * self._n + self._mc) + 2 * self._n

    def reset(self) -> None:
        """Forget the previous plan (the next step starts cold, from rest)."""
        self._plan = None
        self._lam = None
        self._fallback = None
        self._rest = self._posture
        self._v = np.zeros(self._n)

    def _data(self, q0: FloatArray, v0: FloatArray, targets: FloatArray) -> Any:
        n, stages, dt = self._n, self.horizon, self.dt
        ev, ea = difference_offsets(q0, v0, stages, dt)
        we, ws = self.effort_weight * dt, self.smoothness_weight * dt
        k = min(2, stages) * n  # e_v, e_a vanish past the first two stages
        linear = we * self._dv[:k].T @ ev[:k] + ws * self._da[:k].T @ ea[:k]
        constant = 0.5 * (we * ev[:k] @ ev[:k] + ws * ea[:k] @ ea[:k])
        if self._rest is None:
            self._rest = q0.copy()
        wp = self.posture_weight * dt
        linear = linear - wp * np.tile(self._rest, stages)
        constant += 0.5 * wp * stages * float(self._rest @ self._rest)
        ev2, ea2 = ev.reshape(stages, n), ea.reshape(stages, n)
        # the rows' offsets, per stage in the order of _linear_rows (c = C x - d)
        vmax, amax = self._vmax, self._amax
        rhs = np.hstack([ev2 - vmax, -ev2 - vmax, ea2 - amax, -ea2 - amax]).ravel()
        return (self._stage_data(targets), self._weights, self._quad, linear, float(constant),
                self._rows, rhs, n, self._m_res, self._me, self._mc,
                (self._lo, self._hi, self.acceleration_limit, dt, q0))  # fmt: skip

    def _stage_data(self, targets: Any) -> Any:
        """The stage kernel's data (:func:`planar_stage`, :func:`chain_stage`)."""
        base = self._constrained.base_family.args(
            self._constrained.base_data, targets[0], self.model.n
        )
        return (base, targets, self._coll, self._obstacles, self._bounds, CAP_BAND)

    def _state(self, state: Any) -> tuple[FloatArray, FloatArray]:
        n = self.model.n
        if isinstance(state, tuple):
            if len(state) != 2:
                raise KinoptError("state must be q (n,) or a pair (q, v) of (n,) arrays")
            q, v = (np.asarray(s, dtype=np.float64) for s in state)
        else:
            q, v = np.asarray(state, dtype=np.float64), self._v.copy()
        for name, a in (("state q", q), ("state v", v)):
            if a.shape != (n,) or not np.isfinite(a).all():
                raise KinoptError(f"{name} must be a finite ({n},) array, got shape {a.shape}")
        if (q < self.model.lower - FEASIBLE_TOL).any() or (
            q > self.model.upper + FEASIBLE_TOL
        ).any():
            raise KinoptError("state q must lie within the joint limits")
        return np.clip(q, self.model.lower, self.model.upper), v

    def _targets(self, target: Any) -> FloatArray:
        """(N, ...) kernel-form targets: one target held over the horizon, or N of them."""
        single = (2,) if self._ik.kind.kernel == "planar" else None
        a = np.asarray(target, dtype=np.float64)
        one = a.shape == single if single else a.shape in ((4, 4), (3,))
        if not one and (a.ndim == 0 or a.shape[0] != self.horizon):
            raise KinoptError(
                f"target must be one target or a sequence of horizon={self.horizon} targets "
                f"(one per stage), got shape {a.shape}"
            )
        kind = self._ik.kind
        first = self._ik.kernel_target(a if one else a[0])  # (checks it, naming what is valid)
        if one:
            out = first[None]
        else:  # all N at once, in the first one's form
            batch = a[:, :3, 3] if a.shape[1:] == (4, 4) and kind.m == 3 else a
            if batch.shape[1:] != kind.shape:
                raise KinoptError(f"target: every stage's target must have shape {kind.shape}")
            out = self.model.as_kernel_targets(np.ascontiguousarray(batch), kind)
        if not np.isfinite(out).all():
            raise KinoptError("target must be finite (no NaN or inf)")
        return np.repeat(out, self.horizon, axis=0) if one else out

    def _stage_scenes(self, scene: Any) -> None:
        """Each stage's obstacles: one Scene held over the horizon, or a sequence of
        ``horizon`` Scenes (the obstacles predicted at each stage), each with the obstacles
        (count and kinds) of the MPC's scene."""
        scenes = [scene] if isinstance(scene, Scene) else scene
        if not isinstance(scenes, list | tuple) or len(scenes) not in (1, self.horizon):
            raise KinoptError(
                f"scene must be a kinopt.Scene or a sequence of horizon={self.horizon} Scenes "
                f"(one per stage), got {type(scene).__name__}"
            )
        for sc in scenes:
            if not isinstance(sc, Scene):
                raise KinoptError(f"scene must be a kinopt.Scene, got {type(sc).__name__}")
        ref = self._coll.obstacles
        if self._ik.bodies is None and any(len(sc) for sc in scenes):
            raise KinoptError("this MPC has no collision bodies: give it a scene at construction")
        rows = np.array([sc.rows for sc in scenes]).reshape(len(scenes), -1, ref.shape[1])
        if rows.shape[1:] != ref.shape or not np.array_equal(rows[:, :, 0], np.broadcast_to(
            ref[:, 0], rows.shape[:2]
        )):  # fmt: skip
            raise KinoptError(
                "scene must have the same obstacles (count and kinds) as the MPC's scene"
            )
        if rows.shape[0] == 1:
            rows = np.repeat(rows, self.horizon, axis=0)
        self._obstacles = np.ascontiguousarray(rows)
        self._bounds = np.ascontiguousarray(obstacle_bounds(rows))
        self.scene = scenes[0]

    def step(self, state: Any, target: Any, scene: Any = None) -> MPCCommand:
        """One control tick from ``state`` (q, or (q, v); q alone takes v as the last
        command) toward ``target`` (a (2,) point for a planar arm, a (4, 4) pose or (3,)
        point for a chain, held over the horizon; or a sequence of ``horizon`` of them, the
        target predicted at each stage), among ``scene`` (the obstacles moved, held over the
        horizon; or a sequence of ``horizon`` Scenes, the obstacles predicted at each stage;
        None: as before)."""
        start = solve_clock()
        q0, v0 = self._state(state)
        if scene is not None:
            self._stage_scenes(scene)
        targets = self._targets(target)
        n, stages = self._n, self.horizon
        data = self._data(q0, v0, targets)
        m = self.rows
        best: FloatArray | None = None
        if self._plan is None or self._lam is None:  # from the state, braking
            x = self._braking_plan(q0, v0)
            lam = np.zeros(m)
        else:  # the last iterate, shifted (it goes on where the last tick stopped)
            x = self._shifted(self._plan)
            lam = self._shift(self._lam)
        best_x = x
        iterations = 0
        status = Status.MAX_ITER
        for chunk in range(MAX_CHUNKS):
            if (
                self.time_budget is not None
                and chunk
                and (solve_clock() - start + self._chunk_time > self.time_budget)
            ):  # another chunk would likely overrun the budget
                status = Status.TIME_BUDGET
                break
            began = solve_clock()
            meq = stages * self._me
            raw = self._entry(data, x, lam, self._lower, self._upper, meq, self._params)
            res = result_of(raw, meq, began)
            iterations += res.nit
            if res.status not in (Status.CONVERGED, Status.MAX_ITER):
                break  # (x, lam) stay the last good iterate
            x, lam = res.x, res.multipliers
            v = self._feasible(q0, v0, x, data, res.kkt[1] <= MPC_TOL)
            # the chunks' duration expected: the latest at once if longer, else decaying to it
            spent = solve_clock() - began
            expected = max(spent, 0.8 * self._chunk_time + 0.2 * spent)
            self._chunk_time = min(expected, self.time_budget or expected)
            if v is not None:
                best, best_x = v, x
            if res.status == Status.CONVERGED and v is not None:
                status = Status.CONVERGED
                break
        if best is None and self._fallback is not None:  # the last feasible plan, continued
            best_x = self._shifted(self._fallback)
            best = self._feasible(q0, v0, best_x, data)
        self._plan, self._lam = x, lam
        feasible = best is not None
        if best is None:
            status = Status.SAFE_STOP
            best = self.safe_stop(q0, v0)
            best_x = self._braking_plan(q0, v0)
            self._fallback = None
        else:
            self._fallback = best_x
        self._v = best.copy()
        plan = np.vstack([q0, best_x.reshape(stages, n)])
        return MPCCommand(
            velocity=self._command(best), status=status, plan=self._configurations(plan),
            nit=iterations, time=solve_clock() - start,
            tracking_error=self._tracking_error(targets, plan), feasible=feasible,
        )

    def _command(self, v: FloatArray) -> FloatArray:
        """The command of a plan's first velocity (in the plan's coordinates)."""
        return v

    def _configurations(self, plan: FloatArray) -> FloatArray:
        """The configurations of a plan's stages (N + 1, n): the plan itself."""
        return plan

    def _tracking_error(self, targets: Any, plan: FloatArray) -> float:
        """The residual norm of the plan's first stage toward its target."""
        data = self._constrained.data(targets[0])
        r, _ = self._constrained.target_residual(data, plan[1])
        return float(np.linalg.norm(r))

    # --- the simulated robot (kinopt.simulate) ---------------------------------------------
    @property
    def n(self) -> int:
        """Entries of a command's velocity (a model's joints; a robot's tangent space)."""
        return self._n

    @property
    def joint_columns(self) -> slice:
        """The velocity entries that are joints' (all of a model's)."""
        return slice(None)

    @property
    def bodies(self) -> Any:
        """The collision bodies the plans keep ``margin`` clear (None without)."""
        return self._ik.bodies

    @property
    def margin(self) -> float:
        """The clearance [m] the plans keep from the obstacles."""
        return float(self._ik.margin)

    @property
    def hard_tol(self) -> float:
        """How far the applied stage may miss the hard equality rows [m or rad]."""
        return self._hard_tol

    def integrate(self, q: Any, velocity: Any) -> FloatArray:
        """The configuration after one tick at ``velocity``: q + v dt (the kinematic model)."""
        return np.asarray(q, dtype=np.float64) + np.asarray(velocity, dtype=np.float64) * self.dt

    def target_errors(self, q: Any, target: Any) -> tuple[float, float]:
        """(position [m], rotation [rad]) errors of configuration q against ``target`` (a
        (4, 4) pose, or a point: rotation 0)."""
        goal = np.asarray(target, dtype=np.float64)
        tip = self.model.fk(np.asarray(q, dtype=np.float64))
        if goal.shape == (4, 4):
            return (float(np.linalg.norm(tip[:3, 3] - goal[:3, 3])),
                    float(rotation_angle(tip, goal)))  # fmt: skip
        point = tip[:3, 3] if np.ndim(tip) == 2 else np.asarray(tip)[: goal.shape[0]]
        return float(np.linalg.norm(point - goal)), 0.0

    def hard_error(self, q: Any) -> float:
        """The largest error of the hard task rows at q (a task stack's; none here: 0)."""
        return 0.0

    def _shifted(self, plan: FloatArray) -> FloatArray:
        """A plan shifted by one stage, continued by braking: its new last stage moves on
        from the old last one at the old last velocity decelerated by at most the
        acceleration limit (so the shifted plan meets every row the old one met, with the
        obstacles where they were)."""
        n = self._n
        last = plan[-n:]
        prev = plan[-2 * n : -n] if self.horizon > 1 else last
        return np.concatenate([plan[n:], self._braked(last, (last - prev) / self.dt)])

    def _decelerated(self, v: FloatArray) -> FloatArray:
        """v decelerated toward 0 by at most the acceleration limit over one tick."""
        dv = self.acceleration_limit * self.dt
        return v - np.clip(v, -dv, dv)

    def _braked(self, q: FloatArray, v: FloatArray) -> FloatArray:
        """The next position from (q, v) braking at the acceleration limit (clipped into the
        joint limits)."""
        return np.clip(q + self._decelerated(v) * self.dt, self._lo, self._hi)

    def _braking_plan(self, q0: FloatArray, v0: FloatArray) -> FloatArray:
        """The N stages of braking from the state: the first the safe stop's command, each
        next one braked from the last (:meth:`_braked`)."""
        out = [q0, q0 + self.safe_stop(q0, v0) * self.dt]
        for _ in range(self.horizon - 1):
            out.append(self._braked(out[-1], (out[-1] - out[-2]) / self.dt))
        return np.concatenate(out[1:])

    def _shift(self, lam: FloatArray | None) -> FloatArray:
        """The multipliers of a plan shifted by one stage: the equality rows' blocks (me per
        stage), the linear rows' (4 n per stage) and the inequality rows' (mc per stage),
        each stage-major, the last repeated; the braking rows' kept."""
        assert lam is not None
        stages = self.horizon
        out, at = [], 0
        for width in (self._me, 4 * self._n, self._mc):
            block = lam[at : at + width * stages].reshape(stages, width)
            out += [block[1:].ravel(), block[-1]]
            at += width * stages
        return np.concatenate([*out, lam[at:]])

    def _command_box(self, q0: FloatArray, v0: FloatArray) -> tuple[FloatArray, FloatArray]:
        """The per-joint interval of commands that keep the next position inside the joint
        limits, the velocity and the acceleration within theirs (empty where lo > hi)."""
        dt = self.dt
        lo = np.maximum.reduce([-self.velocity_limit, v0 - self.acceleration_limit * dt,
                                (self._lo - q0) / dt])  # fmt: skip
        hi = np.minimum.reduce([self.velocity_limit, v0 + self.acceleration_limit * dt,
                                (self._hi - q0) / dt])  # fmt: skip
        return lo, hi

    def _feasible(self, q0: FloatArray, v0: FloatArray, x: FloatArray, data: Any,
                  met: bool = False) -> FloatArray | None:  # fmt: skip
        """The plan's first command if the whole plan is feasible (every row, including the
        first stage's clearance and the terminal braking rows, to MPC_TOL in its units: so
        the next tick has this plan, continued, to fall back on; the later stages'
        clearances to LATER_STAGE_SLACK of the margin), clipped into
        :meth:`_command_box` (exact limits for the next tick); None otherwise. ``met``: the
        solver found every row met to MPC_TOL at x (its feasibility residual): the rows
        are not evaluated again."""
        n = self._n
        v = (x[:n] - q0) / self.dt
        lo, hi = self._command_box(q0, v0)
        # (a plan braking onto a joint limit meets it exactly: lo may exceed hi by rounding)
        if (lo > hi + MPC_TOL).any() or (v < lo - MPC_TOL).any() or (v > hi + MPC_TOL).any():
            return None
        if met:
            return np.clip(v, lo, hi)
        lam, g, h, c, jac = self._scratch
        self._evaluate(x, lam, data, 0, g, h, c, jac)
        me, meq = self._me, self.horizon * self._me
        first = meq + self._rows.shape[0] + self._mc  # the linear rows, the first stage's
        brake = first + (self.horizon - 1) * self._mc
        slack = self._later_slack
        if (
            np.abs(c[:me]).max(initial=0.0) > self._hard_tol
            or np.abs(c[me:meq]).max(initial=0.0) > slack + MPC_TOL
            or c[meq:first].min(initial=0.0) < -MPC_TOL
            or c[first:brake].min(initial=0.0) < -slack - MPC_TOL
            or c[brake:].min(initial=0.0) < -MPC_TOL
        ):
            return None
        return np.clip(v, lo, hi)

    def safe_stop(self, q0: FloatArray, v0: FloatArray) -> FloatArray:
        """The safe-stop command (module text): v0 decelerated toward 0 by at most the
        acceleration limit per joint, clipped into :meth:`_command_box` wherever that box is
        not empty."""
        v = self._decelerated(v0)
        lo, hi = self._command_box(q0, v0)
        return np.where(lo <= hi + MPC_TOL, np.clip(v, lo, hi), v)


def _linear_rows(dv: FloatArray, da: FloatArray, n: int, stages: int) -> FloatArray:
    """C of the velocity and acceleration rows C x - d >= 0, per stage: vmax - v, vmax + v,
    amax - a, amax + a (n rows each; constant, d follows the state in MPC._data)."""
    blocks = []
    for k in range(stages):
        s = slice(k * n, (k + 1) * n)
        blocks += [-dv[s], dv[s], -da[s], da[s]]
    return np.vstack(blocks)


def _per_joint(value: Any, n: int, name: str) -> FloatArray:
    try:
        a = np.array(np.broadcast_to(np.asarray(value, dtype=np.float64), (n,)))
    except (TypeError, ValueError) as exc:
        raise KinoptError(
            f"{name} must be a positive number or ({n},) array, got {value!r}"
        ) from exc
    if a.shape != (n,) or not np.isfinite(a).all() or (a <= 0).any():
        raise KinoptError(f"{name} must be a positive finite number or ({n},) array, got {value!r}")
    return a
