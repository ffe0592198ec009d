r"""Model predictive control of a whole robot through its task stack: a humanoid's hands
following targets while its feet stay put, re-planned every tick.

The plan, the limits, the real-time iterations, the fallback and the safe stop are
:mod:`kinopt.control.mpc`'s; what changes is the model of a stage.

**Plan coordinates.** Each stage is a point x of the tangent space (nv entries): with a
floating base, x = (p, w, joints) with p the base position in the world [m], w the rotation
vector of the base orientation relative to the current state's, :math:`R = R_0
\exp([w]_\times)` [rad], and the joints as in q; without one, x = q. The configuration is
:math:`q(x) = q_0 \oplus (R_0^T (p - p_0),\ w,\ x_J - q_{0,J})` exactly
(:func:`~kinopt.models.robot.robot_integrate`), and the rows' Jacobian in x is the stack's
(in the body twist) times :math:`\partial v / \partial x`: :math:`J_{lin} R^T` for p (the
body columns turned to the world), :math:`J_{ang} J_r(w)` for w (:math:`J_r` the right
Jacobian of SO(3)), the identity for the joints. Velocities and accelerations are the
differences of x (:mod:`kinopt.control.mpc`), so the velocity and acceleration limits bound the
base's world velocity and its rate of turn as well as the joints'. Each tick re-anchors
the plan at the new state (its rotation vectors re-expressed relative to the new
:math:`R_0`), so w stays small.

**Priorities become constraints and weights.** Strict priorities over a whole horizon
would be a hierarchy of optimal control problems; the plan keeps their order instead:
the equality rows of the first ``hard_levels`` levels are **equality constraints** at every
stage (the soles' 6-D poses stay where they are, to ``hard_tol`` on the applied stage), every
inequality row is an **inequality constraint** at every stage (the centre of mass over its
support polygon, collision margins), and every other row is a cost
:math:`\frac{w_k}{2} \rho^{2 (l - h)} (w_i e_i)^2` (level l, h = ``hard_levels``, row
weight :math:`w_i`, ``priority_ratio`` :math:`\rho`), :math:`w_k` the stage's tracking or
terminal weight. The command is the body twist of the base and the joint velocities
(``robot.integrate(q, v * dt)`` gives the plan's first stage exactly).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray, as_int, as_positive_float
from kinopt.collision.scene import Scene
from kinopt.control.mpc import FEASIBLE_TOL, MPC
from kinopt.control.mpc_program import mpc_terms
from kinopt.errors import KinoptError
from kinopt.ik.stack import TaskStack, evaluate_stack
from kinopt.models.robot import Robot, robot_integrate
from kinopt.optimize.nlp import NLPParams
from kinopt.optimize.qp import quadratic_program
from kinopt.optimize.sqp import sqp_kernel
from kinopt.pose import quat_to_matrix, so3_exp, so3_log, so3_right_jacobian
from kinopt.tasks.base import UNBOUNDED
from kinopt.tasks.frame import FrameTask

__all__ = ["StackMPC"]

# The default per-tick time budget [s]: a 100 Hz loop's, with a fifth of its period left.
TIME_BUDGET = 8e-3
# How far the applied stage may miss its hard equality rows [m, rad]: one real-time
# iteration per tick left a G1's soles ~2e-6 m off at horizon 5; refused at 1e-6, the
# controller stood still in safe stops.
HARD_TOL = 1e-5
# How far a plan's stages after the first may miss their hard rows [m, rad]: they are
# re-planned before they run.
LATER_STAGE_SLACK = 1e-4


@kernel
def stack_configuration(x: FloatArray, q0: FloatArray, rot0: FloatArray, floating: bool,
                        v: FloatArray, q: FloatArray) -> None:  # fmt: skip
    """q = q(x) of the module text into ``q`` (nq,); v (nv,) scratch."""
    if floating:
        for i in range(3):
            v[i] = (rot0[0, i] * (x[0] - q0[0]) + rot0[1, i] * (x[1] - q0[1])
                    + rot0[2, i] * (x[2] - q0[2]))  # fmt: skip
        for i in range(3, 6):
            v[i] = x[i]
        for i in range(6, x.shape[0]):
            v[i] = x[i] - q0[i + 1]
    else:
        for i in range(x.shape[0]):
            v[i] = x[i] - q0[i]
    robot_integrate(floating, q0, v, q)


@kernel
def _stack_stage(
    x: FloatArray, k: int, stage_data: Any, r: FloatArray, jr: FloatArray, ce: FloatArray,
    cje: FloatArray, cc: FloatArray, cj: FloatArray,
) -> None:  # fmt: skip
    """Stage k of a task stack (module text): the stack's rows at q(x) with the stage's
    targets floats[k], split into costs r (scaled), equalities ce and inequalities cc = -e."""
    (robot, stack, floats, q0, rot0, cost_rows, cost_scale, eq_rows, ineq_rows, e, jac, poses,
     ja, jb, v, q) = stage_data  # fmt: skip
    stack.floats[:] = floats[k]
    floating = robot.floating
    stack_configuration(x, q0, rot0, floating, v, q)
    evaluate_stack(robot, stack, q, poses, e, jac, ja, jb)
    if floating:  # body twist columns -> (p, w) columns
        rot = np.empty((3, 3))
        jrw = np.empty((3, 3))
        w = x[3:6].copy()
        so3_exp(w, rot)
        rk = rot0 @ rot
        so3_right_jacobian(w, jrw)
        for i in range(e.shape[0]):
            lin = jac[i, 0:3].copy()
            ang = jac[i, 3:6].copy()
            for c in range(3):
                jac[i, c] = lin[0] * rk[c, 0] + lin[1] * rk[c, 1] + lin[2] * rk[c, 2]
                jac[i, 3 + c] = ang[0] * jrw[0, c] + ang[1] * jrw[1, c] + ang[2] * jrw[2, c]
    for i in range(cost_rows.shape[0]):
        row = cost_rows[i]
        r[i] = cost_scale[i] * e[row]
        for c in range(x.shape[0]):
            jr[i, c] = cost_scale[i] * jac[row, c]
    for i in range(eq_rows.shape[0]):
        row = eq_rows[i]
        ce[i] = e[row]
        for c in range(x.shape[0]):
            cje[i, c] = jac[row, c]
    for i in range(ineq_rows.shape[0]):
        row = ineq_rows[i]
        cc[i] = -e[row]
        for c in range(x.shape[0]):
            cj[i, c] = -jac[row, c]


@kernel
def stack_mpc_evaluate(x: FloatArray, lam: FloatArray, data: Any, order: int, g: FloatArray,
                       h: FloatArray, c: FloatArray, jac: FloatArray) -> float:  # fmt: skip
    """The :mod:`kinopt.optimize.nlp` callback of a task stack's plan (module text)."""
    return mpc_terms(_stack_stage, x, data, order, g, h, c, jac)


@kernel
def stack_mpc_sqp(data: Any, x0: FloatArray, lam0: FloatArray, lower: FloatArray,
                  upper: FloatArray, meq: int, params: NLPParams) -> Any:  # fmt: skip
    return sqp_kernel(stack_mpc_evaluate, data, x0, lam0, lower, upper, meq, params)


class StackMPC(MPC):
    """A receding-horizon controller of a whole robot's task stack (module text).

    Args:
        robot: a :class:`~kinopt.Robot` (a floating base or not).
        tasks: the stack: a list of levels, each a task or a list of tasks, highest
            priority first (as :class:`~kinopt.TaskSolver`'s).
        hard_levels: how many top levels' equality rows are constraints (default 1: the
            first level, a humanoid's feet; at least one level must be left to track).
        priority_ratio: rho in (0, 1] (default 1e-2): each level below the hard ones weighs
            rho^2 times the one above (0.1 let a posture level pull a G1's hand 13 mm off
            a moving target; 1e-2: 0.2 mm).
        hard_tol: how far the applied stage may miss the hard equality rows (default 1e-5
            m or rad; the later stages: ``LATER_STAGE_SLACK``, 1e-4).
        horizon: stages (default 3: the plan's QP is dense, its cost grows with (N nv)^2 to
            (N nv)^3; on a G1, nv = 35, one iteration took 2 ms at N = 3, 10 ms at N = 5);
        time_budget: seconds per tick (default 8 ms, a 100 Hz loop's).
        dt, velocity_limit, acceleration_limit: as :class:`~kinopt.MPC`'s, per tangent
            coordinate ((nv,) or a scalar: the base's in m/s and rad/s as well).
        tracking_weight, terminal_weight, effort_weight, smoothness_weight, posture_weight:
            as :class:`~kinopt.MPC`'s.
        posture: (nv,) in plan coordinates, as :class:`~kinopt.MPC`'s (None: the first
            state).
    """

    def __init__(
        self,
        robot: Robot,
        *,
        tasks: Any,
        hard_levels: int = 1,
        priority_ratio: float = 1e-2,
        hard_tol: float = HARD_TOL,
        horizon: int = 3,
        dt: float = 0.01,
        velocity_limit: Any = 2.0,
        acceleration_limit: Any = 20.0,
        tracking_weight: float = 1.0,
        terminal_weight: float = 10.0,
        effort_weight: float = 1e-4,
        smoothness_weight: float = 1e-7,
        posture_weight: float = 1e-3,
        posture: Any = None,
        time_budget: float | None = TIME_BUDGET,
    ) -> None:
        if not isinstance(robot, Robot):
            raise KinoptError(f"robot must be a kinopt.Robot, got {type(robot).__name__}")
        self.model = robot  # type: ignore[assignment]  # (a Robot: no KinematicModel)
        self.robot = robot
        self.stack = TaskStack(robot, tasks)
        self.scene = Scene()  # (none: obstacles are the stack's collision tasks)
        levels = len(self.stack.levels)
        self.hard_levels = as_int(hard_levels, "hard_levels", minimum=0)
        if self.hard_levels >= levels:
            raise KinoptError(
                f"hard_levels must be below the stack's {levels} level(s) (at least one "
                f"level is tracked as a cost), got {hard_levels}"
            )
        ratio = as_positive_float(priority_ratio, "priority_ratio")
        if ratio > 1.0:
            raise KinoptError(f"priority_ratio must be in (0, 1], got {priority_ratio!r}")
        self.priority_ratio = ratio
        sd = self.stack.data
        level = np.searchsorted(sd.level_start, np.arange(self.stack.rows), side="right") - 1
        hard = (level < self.hard_levels) & ~sd.inequality
        self._eq_rows = np.flatnonzero(hard).astype(np.int64)
        self._ineq_rows = np.flatnonzero(sd.inequality).astype(np.int64)
        self._cost_rows = np.flatnonzero(~hard & ~sd.inequality).astype(np.int64)
        depth = level[self._cost_rows] - self.hard_levels
        self._cost_scale = sd.weights[self._cost_rows] * ratio**depth
        self._tracked = self._cost_rows[sd.tol_class[self._cost_rows] != UNBOUNDED]
        self._me = self._eq_rows.shape[0]
        self._mc = self._ineq_rows.shape[0]
        self._m_res = self._cost_rows.shape[0]
        self._floating = robot.floating_base
        nv = robot.nv
        base = 6 if self._floating else 0
        lower = np.concatenate([np.full(base, -np.inf), robot.lower[robot.nq - robot.nv + base :]])
        upper = np.concatenate([np.full(base, np.inf), robot.upper[robot.nq - robot.nv + base :]])
        self._setup(
            nv, lower, upper, horizon, dt, velocity_limit, acceleration_limit,
            tracking_weight, terminal_weight, effort_weight, smoothness_weight,
            posture_weight, posture, time_budget, LATER_STAGE_SLACK,
        )  # fmt: skip
        self._hard_tol = as_positive_float(hard_tol, "hard_tol")
        self._evaluate, self._entry = stack_mpc_evaluate, stack_mpc_sqp
        self._own = sd._replace(floats=sd.floats.copy())  # (its floats: each stage's targets)
        self._q0 = robot.neutral()
        self._rot0 = np.eye(3)
        m = self.stack.rows
        frames = len(robot.frame_names)
        self._work = (np.empty(m), np.empty((m, nv)), np.empty((frames, 12)), np.empty((6, nv)),
                      np.empty((6, nv)), np.empty(nv), np.empty(robot.nq))  # fmt: skip

    # --- the stage model ------------------------------------------------------------------
    def _state(self, state: Any) -> tuple[FloatArray, FloatArray]:
        """(x_0, v_0) in plan coordinates from q (nq,) or (q, v) with v (nv,) the body twist
        and joint velocities; the plans kept re-anchored at q."""
        robot = self.robot
        if isinstance(state, tuple):
            if len(state) != 2:
                raise KinoptError("state must be q (nq,) or a pair (q, v) of (nq,), (nv,) arrays")
            q = robot.check_q(state[0], "state q")
            v = np.asarray(state[1], dtype=np.float64)
            if v.shape != (robot.nv,) or not np.isfinite(v).all():
                raise KinoptError(
                    f"state v must be a finite ({robot.nv},) array, got shape {v.shape}"
                )
            v = self._to_plan_rate(q, v)
        else:
            q, v = robot.check_q(state, "state q"), self._v.copy()
        if (q < robot.lower - FEASIBLE_TOL).any() or (q > robot.upper + FEASIBLE_TOL).any():
            raise KinoptError("state q must lie within the joint limits")
        q = np.clip(q, robot.lower, robot.upper)
        rot_old = self._rot0
        if self._floating:
            q[3:7] /= np.linalg.norm(q[3:7])
        self._q0 = q
        self._rot0 = self._base_rotation(q)
        if self._floating:  # the kept plans' rotation vectors, relative to the new R_0
            turn = self._rot0.T @ rot_old
            self._plan = self._reanchored(self._plan, turn)
            self._fallback = self._reanchored(self._fallback, turn)
        return self._plan_point(q), v

    def _base_rotation(self, q: FloatArray) -> FloatArray:
        return _quat_rotation(q[3:7]) if self._floating else np.eye(3)

    def _plan_point(self, q: FloatArray) -> FloatArray:
        """x of a configuration q relative to the current anchor (module text)."""
        if not self._floating:
            return q.copy()
        out = np.empty(self.robot.nv)
        out[:3] = q[:3]
        rel = self._rot0.T @ _quat_rotation(q[3:7])
        so3_log(np.ascontiguousarray(rel), out[3:6])
        out[6:] = q[7:]
        return out

    def _reanchored(self, plan: FloatArray | None, turn: FloatArray) -> FloatArray | None:
        """A plan's stages with their rotation vectors w re-expressed: w' = log(turn exp(w))."""
        if plan is None:
            return None
        out = plan.reshape(self.horizon, self._n).copy()
        rot = np.empty((3, 3))
        for stage in out:
            so3_exp(np.ascontiguousarray(stage[3:6]), rot)
            so3_log(np.ascontiguousarray(turn @ rot), stage[3:6])
        return out.ravel()

    def _to_plan_rate(self, q: FloatArray, v: FloatArray) -> FloatArray:
        """A body twist and joint velocities as plan-coordinate rates (to first order)."""
        if not self._floating:
            return v.copy()
        out = v.copy()
        out[:3] = _quat_rotation(q[3:7] / np.linalg.norm(q[3:7])) @ v[:3]
        return out

    def _command(self, v: FloatArray) -> FloatArray:
        """The plan's first velocity as the body twist and joint velocities (module text)."""
        out = v.copy()
        if self._floating:
            out[:3] = self._rot0.T @ v[:3]
        return out

    def _configurations(self, plan: FloatArray) -> FloatArray:
        """(N + 1, nq) configurations of the plan's stages."""
        out = np.empty((plan.shape[0], self.robot.nq))
        v = np.empty(self.robot.nv)
        for k, x in enumerate(plan):
            stack_configuration(x, self._q0, self._rot0, self._floating, v, out[k])
        return out

    def _targets(self, target: Any) -> FloatArray:
        """(N, F) each stage's packed task floats: ``target`` None (the tasks' current
        targets), or {task name: one target (held) or a sequence of ``horizon`` targets}."""
        stack = self.stack
        floats = np.repeat(stack.data.floats[None], self.horizon, axis=0)
        if target is None:
            return floats
        if not isinstance(target, Mapping):
            raise KinoptError(
                "target must be None or a dict {task name: target, or a sequence of "
                f"horizon={self.horizon} targets}}, got {type(target).__name__}"
            )
        for name, value in target.items():
            task = stack.task(name)
            at = stack.target_slice(name)
            try:  # one target held over the horizon
                floats[:, at] = task.retarget(self.robot, value)
                stack.set_target(name, value)
                continue
            except KinoptError:
                a = np.asarray(value, dtype=np.float64)
                if a.ndim == 0 or a.shape[0] != self.horizon:
                    raise
            for k in range(self.horizon):
                floats[k, at] = task.retarget(self.robot, a[k])
            stack.set_target(name, a[0])
        return floats

    def _stage_data(self, targets: Any) -> Any:
        e, jac, poses, ja, jb, v, q = self._work
        return (self.robot.data, self._own, targets, self._q0, self._rot0, self._cost_rows,
                self._cost_scale, self._eq_rows, self._ineq_rows, e, jac, poses, ja, jb, v,
                q)  # fmt: skip

    def _tracking_error(self, targets: Any, plan: FloatArray) -> float:
        """The norm of the tracked levels' target rows (unweighted) at the plan's first
        stage, toward the first stage's targets."""
        e, _ = self.stack.evaluate(self._configurations(plan[1:2])[0])
        return float(np.linalg.norm(e[self._tracked]))

    def step(self, state: Any, target: Any = None, scene: Any = None) -> Any:
        """One control tick from ``state`` (q (nq,), or (q, v) with v the body twist and
        joint velocities; q alone takes v as the last command) toward ``target`` (None:
        the tasks' current targets; or {task name: a target held over the horizon, or a
        sequence of ``horizon`` targets, one per stage}). Obstacles are the stack's
        collision tasks: ``scene`` must be None."""
        if scene is not None:
            raise KinoptError(
                "scene must be None for a task stack's MPC (obstacles are its CollisionTasks)"
            )
        return super().step(state, target, None)

    def safe_stop(self, q0: FloatArray, v0: FloatArray) -> FloatArray:
        """The safe stop of :class:`~kinopt.MPC` (each coordinate decelerated within its
        limits) made to keep the hard equality rows to first order: the command closest to
        it in the command box with :math:`J_E v = 0` (the hard rows' Jacobian at the
        state; a small QP), so a humanoid stops with its soles where they are (decelerating
        every joint alone would slide them); where no such command exists (the box and the
        rows disagree), the plain deceleration."""
        v = super().safe_stop(q0, v0)
        if not self._me:
            return v
        _, jac = self.stack.evaluate(self._q0)
        je = jac[self._eq_rows]
        if self._floating:  # body linear columns -> world position columns (w = 0 here)
            je[:, :3] = je[:, :3] @ self._rot0.T
        lo, hi = self._command_box(q0, v0)
        box = np.isfinite(lo) & np.isfinite(hi) & (lo <= hi)
        eye = np.eye(self._n)
        rows = np.vstack([je, eye[box], -eye[box]])
        rhs = np.concatenate([np.zeros(self._me), lo[box], -hi[box]])
        res = quadratic_program(eye, -v, rows, rhs, meq=self._me, tol=1e-12)
        return res.x if res.success else v

    # --- the simulated robot (kinopt.simulate) ---------------------------------------------
    @property
    def joint_columns(self) -> slice:
        """The velocity entries that are joints' (after a floating base's six)."""
        return slice(6 if self._floating else 0, None)

    @property
    def bodies(self) -> Any:
        """None: a stack keeps its clearance through its CollisionTask's rows."""
        return None

    @property
    def margin(self) -> float:
        """0: a stack's CollisionTask holds its own margin."""
        return 0.0

    def integrate(self, q: Any, velocity: Any) -> FloatArray:
        """The configuration after one tick at ``velocity`` (body twist and joint
        velocities): q (+) v dt."""
        return self.robot.integrate(q, np.asarray(velocity, dtype=np.float64) * self.dt)

    def target_errors(self, q: Any, target: Any) -> tuple[float, float]:
        """The largest (position [m], rotation [rad]) errors of q's frames against
        ``target`` {frame task name: (4, 4) pose or (3,) point} (the tasks not named: 0)."""
        if target is None:
            return 0.0, 0.0
        qv = self.robot.check_q(q)
        pos = rot = 0.0
        for name, goal in target.items():
            task = self.stack.task(name)
            if not isinstance(task, FrameTask):
                continue
            aim = task.as_target(goal)
            err = FrameTask(task.frame, aim, mode=task.mode, relative_to=task.relative_to)
            found = err.errors(self.robot, qv)
            pos = max(pos, found.get("position", 0.0))
            rot = max(rot, found.get("rotation", 0.0))
        return pos, rot

    def hard_error(self, q: Any) -> float:
        """The largest error of the hard rows at q against the tasks' current targets: the
        hard levels' equality rows |e| and the inequality rows max(e, 0) [m, rad]."""
        e, _ = self.stack.evaluate(q)
        eq = np.abs(e[self._eq_rows]).max(initial=0.0)
        return float(max(eq, e[self._ineq_rows].max(initial=0.0)))


def _quat_rotation(xyzw: FloatArray) -> FloatArray:
    """The rotation matrix of a quaternion (x, y, z, w)."""
    return quat_to_matrix(np.array([xyzw[3], xyzw[0], xyzw[1], xyzw[2]]))
