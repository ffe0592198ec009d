r"""Task stacks with strict priorities on a whole robot: Gauss-Newton on a hierarchy.

A stack is a list of levels, each a list of :mod:`kinopt.tasks`. Every iteration evaluates
all rows at q (:func:`evaluate_stack`, one compiled pass: FK of every frame, then each task's
rows), weights them, and takes the step :math:`\delta v` of the hierarchical least-squares
problem (:func:`kinopt.optimize.hls.hls_solve`)

.. math:: \text{lex}\min_{\delta v}\ \bigl(\|W_1(J_1 \delta v + e_1)\|^2,\ \dots,\
    \|W_L(J_L \delta v + e_L)\|^2\bigr)
    \quad \text{s.t.}\quad l - q \le \delta v_{joints} \le u - q,\ J_I \delta v + e_I \le 0,

so a lower level only uses the freedom the higher levels leave (null-space projection), the
joint limits are hard, and inequality rows (a support polygon) hold unless a higher level
needs otherwise. The step is scaled so that no tangent coordinate moves more than
``max_step``, and q <- q (+) delta v (:func:`~kinopt.models.robot.robot_integrate`). At a
fixed point each level is at a constrained stationary point of its weighted least squares
within the set the levels above leave: the lexicographic optimum, locally.

The solve stops when every target row is met and the objective rows (posture, margins,
manipulability) improve by less than ``objective_rtol`` relative; when a level with an unmet
target cannot be improved (no step helps, or one improves it by less than ``objective_rtol``
relative: it is infeasible, at its least-squares point); or after ``max_iter`` iterations.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, NamedTuple

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray, all_finite
from kinopt.errors import KinoptError
from kinopt.models.robot import Robot, RobotData, robot_fk, robot_integrate
from kinopt.optimize.hls import hls_solve
from kinopt.optimize.hqp import hqp_solve
from kinopt.status import CODE_CONVERGED, CODE_INFEASIBLE, CODE_MAX_ITER, CODE_NON_FINITE
from kinopt.tasks.base import (
    KIND_COLLISION,
    KIND_COM,
    KIND_COM_POLYGON,
    KIND_FRAME,
    KIND_LIMITS,
    KIND_MANIPULABILITY,
    KIND_POSTURE,
    POSITION,
    UNBOUNDED,
    Task,
)
from kinopt.tasks.collision import collision_rows
from kinopt.tasks.com import com_rows
from kinopt.tasks.frame import frame_rows
from kinopt.tasks.limits import limit_rows
from kinopt.tasks.manipulability import manipulability_rows
from kinopt.tasks.posture import posture_rows

__all__ = ["StackData", "StackParams", "TaskStack", "evaluate_stack", "solve_stack"]


# Damping above which no step improves the judged level: a stationary point.
MAX_DAMPING = 1e8
# Target-only steps after an objective step, to get back onto the targets.
RESTORE = 3
# A converged solve polishes its targets to this fraction of tol and rotation_tol.
POLISH = 1e-3
# While objectives are optimized, targets are held within this [m, rad] (or tol if looser).
LOOSE = 1e-6


class StackData(NamedTuple):
    """A packed stack: tasks (kind, rows, ints, pools, floats) and rows (weights, tolerance
    class, inequality), rows sorted by level; the joint limits in q."""

    kind: np.ndarray
    row_start: np.ndarray
    ints: np.ndarray
    pool_start: np.ndarray
    pool: np.ndarray
    float_start: np.ndarray
    floats: FloatArray
    weights: FloatArray
    tol_class: np.ndarray
    inequality: np.ndarray
    level_start: np.ndarray
    lower: FloatArray
    upper: FloatArray


class StackParams(NamedTuple):
    """Options of one stack solve (see :func:`solve_tasks`)."""

    tol: float
    rotation_tol: float
    max_iter: int
    max_step: float
    step_tol: float
    damping: float
    rank_tol: float
    objective_rtol: float
    step_method: int  # STEP_HLS, STEP_HQP or STEP_HQP_IPM


# How each iteration's linearized hierarchy is solved: null-space hierarchical least squares
# (kinopt.optimize.hls) or the cascade of QPs (kinopt.optimize.hqp), each QP by the
# active-set method (method="sqp") or the interior point (method="ipm").
STEP_HLS = 0
STEP_HQP = 1
STEP_HQP_IPM = 2


@kernel
def _hierarchy_step(
    stack: StackData, params: StackParams, a: FloatArray, b: FloatArray, lo: FloatArray,
    hi: FloatArray, damping: float, levels: int, dv: FloatArray,
) -> None:  # fmt: skip
    """The step dv of the first ``levels`` levels of the linearized stack."""
    if params.step_method != STEP_HLS:
        hqp_solve(
            a, b, stack.level_start, stack.inequality, lo, hi, damping, params.rank_tol,
            params.max_step, levels, dv, params.step_method == STEP_HQP_IPM,
        )  # fmt: skip
    else:
        hls_solve(
            a, b, stack.level_start, stack.inequality, lo, hi, damping, params.rank_tol,
            params.max_step, levels, dv,
        )  # fmt: skip


@kernel
def evaluate_stack(
    data: RobotData,
    stack: StackData,
    q: FloatArray,
    poses: FloatArray,
    e: FloatArray,
    jac: FloatArray,
    ja: FloatArray,
    jb: FloatArray,
) -> None:
    """Raw rows e (m,) and their Jacobian jac (m, nv) at q; poses: (L, 12) FK output;
    ja, jb: (6, nv) scratch."""
    robot_fk(
        data.parents, data.origins, data.axes, data.kinds, data.q_index, data.mimic,
        data.floating, q, poses,
    )  # fmt: skip
    base = 6 if data.floating else 0
    for t in range(stack.kind.shape[0]):
        r0, r1 = stack.row_start[t], stack.row_start[t + 1]
        et = e[r0:r1]
        jt = jac[r0:r1]
        ints = stack.ints[t]
        pool = stack.pool[stack.pool_start[t] : stack.pool_start[t + 1]]
        fl = stack.floats[stack.float_start[t] : stack.float_start[t + 1]]
        kind = stack.kind[t]
        if kind == KIND_FRAME:
            frame_rows(data, poses, ints, fl, et, jt, ja, jb)
        elif kind == KIND_POSTURE:
            posture_rows(base, pool, fl, q, et, jt)
        elif kind == KIND_LIMITS:
            limit_rows(base, ints[0], pool, fl, q, et, jt)
        elif kind == KIND_MANIPULABILITY:
            manipulability_rows(data, poses, ints, pool, et, jt)
        elif kind == KIND_COM or kind == KIND_COM_POLYGON:
            com_rows(data, poses, kind - KIND_COM, pool, fl, et, jt, ja)
        elif kind == KIND_COLLISION:
            collision_rows(data, poses, ints, pool, fl, et, jt, ja)
        else:  # regularization: e = 0, J = I
            for i in range(r1 - r0):
                et[i] = 0.0
                for c in range(jt.shape[1]):
                    jt[i, c] = 0.0
                jt[i, i] = 1.0


@kernel
def _targets_met(stack: StackData, params: StackParams, e: FloatArray, levels: int) -> bool:
    """Every target row of the first ``levels`` levels within its tolerance / sqrt(3) (so a
    3-row norm is within it)."""
    k = 1.0 / np.sqrt(3.0)
    for i in range(stack.level_start[levels]):
        cls = stack.tol_class[i]
        if cls == UNBOUNDED:
            continue
        tol = k * (params.tol if cls == POSITION else params.rotation_tol)
        v = e[i] if stack.inequality[i] else abs(e[i])
        if not v <= tol:
            return False
    return True


@kernel
def _level_merit(stack: StackData, e: FloatArray, k: int, objectives: bool) -> float:
    """Level k's weighted squared rows (inequality rows only where violated; objective
    rows only with ``objectives``)."""
    acc = 0.0
    for i in range(stack.level_start[k], stack.level_start[k + 1]):
        if not objectives and stack.tol_class[i] == UNBOUNDED:
            continue
        v = stack.weights[i] * e[i]
        if stack.inequality[i] and v < 0.0:
            continue
        acc += v * v
    return acc


@kernel
def _fill(
    stack: StackData,
    e: FloatArray,
    jac: FloatArray,
    objectives: bool,
    last: int,
    a: FloatArray,
    b: FloatArray,
) -> None:
    """Weighted rows a = W J, b = -W e of the levels up to ``last`` (the rows below it, and
    objective rows without ``objectives``, are zero)."""
    end = stack.level_start[last + 1]
    for i in range(e.shape[0]):
        w = stack.weights[i]
        if i >= end or (not objectives and stack.tol_class[i] == UNBOUNDED):
            w = 0.0
        b[i] = -w * e[i]
        for c in range(jac.shape[1]):
            a[i, c] = w * jac[i, c]


@kernel
def _step_box(
    stack: StackData, q: FloatArray, base_q: int, base_v: int, lo: FloatArray, hi: FloatArray
) -> None:
    """Bounds on the step that keep the joints inside their limits."""
    for j in range(lo.shape[0] - base_v):
        lo[base_v + j] = min(0.0, stack.lower[base_q + j] - q[base_q + j])
        hi[base_v + j] = max(0.0, stack.upper[base_q + j] - q[base_q + j])


@kernel
def _move(
    data: RobotData, stack: StackData, q: FloatArray, dv: FloatArray, out: FloatArray
) -> None:
    """out = q (+) dv, clipped into the limits (against rounding)."""
    robot_integrate(data.floating, q, dv, out)
    for i in range(q.shape[0]):
        out[i] = min(max(out[i], stack.lower[i]), stack.upper[i])


@kernel
def _max_abs(x: FloatArray) -> float:
    big = 0.0
    for i in range(x.shape[0]):
        big = max(big, abs(x[i]))
    return big


@kernel
def _restore(
    data: RobotData,
    stack: StackData,
    params: StackParams,
    levels: int,
    q: FloatArray,
    e: FloatArray,
    jac: FloatArray,
    work: tuple[Any, ...],
) -> bool:
    """Up to RESTORE Gauss-Newton steps on the targets of the first ``levels`` levels, in
    place on (q, e, jac); True if they are met."""
    poses, ja, jb, a, b, lo, hi, dv, q_tmp, base_q, base_v = work
    for _ in range(RESTORE):
        if _targets_met(stack, params, e, levels):
            return True
        _fill(stack, e, jac, False, levels - 1, a, b)
        _step_box(stack, q, base_q, base_v, lo, hi)
        _hierarchy_step(stack, params, a, b, lo, hi, params.damping, levels, dv)
        _move(data, stack, q, dv, q_tmp)
        q[:] = q_tmp
        evaluate_stack(data, stack, q, poses, e, jac, ja, jb)
    return _targets_met(stack, params, e, levels)


@kernel
def solve_stack(
    data: RobotData, stack: StackData, params: StackParams, q0: FloatArray, q: FloatArray
) -> tuple[int, int]:
    """Iterate from q0; the last iterate goes into q. Returns (status code, iterations).

    Each iteration judges one level: the first with an unmet target, or, once every target
    is met, the first level with objective rows. It takes a Levenberg-Marquardt step of the
    hierarchy down to that level (the levels below wait; objective rows only count when
    judged), then up to RESTORE target-only steps that bring the levels above back onto
    their targets, and accepts when those are met and the judged level improved; otherwise
    it raises the damping (a stationary point once no damping helps: the judged level is
    infeasible, or the objectives are optimal). A feasible-descent method, level by level.
    """
    nq = q0.shape[0]
    m = stack.weights.shape[0]
    nv = nq - 1 if data.floating else nq
    base_q = 7 if data.floating else 0
    base_v = 6 if data.floating else 0
    poses = np.empty((data.parents.shape[0], 12))
    e = np.empty(m)
    jac = np.empty((m, nv))
    e_try = np.empty(m)
    jac_try = np.empty((m, nv))
    ja = np.empty((6, nv))
    jb = np.empty((6, nv))
    a = np.empty((m, nv))
    b = np.empty(m)
    lo = np.full(nv, -np.inf)
    hi = np.full(nv, np.inf)
    dv = np.empty(nv)
    q_try = np.empty(nq)
    work = (poses, ja, jb, a, b, lo, hi, dv, np.empty(nq), base_q, base_v)
    for i in range(nq):
        q[i] = q0[i]
    levels = stack.level_start.shape[0] - 1
    objective_level = -1
    for k in range(levels - 1, -1, -1):
        for i in range(stack.level_start[k], stack.level_start[k + 1]):
            if stack.tol_class[i] == UNBOUNDED:
                objective_level = k
    evaluate_stack(data, stack, q, poses, e, jac, ja, jb)
    # While the objectives are optimized the targets are held to a looser tolerance (one
    # restoration step usually reaches it); the final polish makes them exact again.
    loose = StackParams(
        max(params.tol, LOOSE), max(params.rotation_tol, LOOSE), params.max_iter,
        params.max_step, params.step_tol, params.damping, params.rank_tol,
        params.objective_rtol, params.step_method,
    )  # fmt: skip
    held = params  # the tolerances the targets are judged by: params, then loose
    lam = params.damping
    prev_judged = -1
    it = 0
    code = CODE_MAX_ITER
    while True:
        if not all_finite(e):
            return CODE_NON_FINITE, it
        judged = -1
        for k in range(levels):
            if not _targets_met(stack, held, e, k + 1):
                judged = k
                break
        objectives = judged < 0
        if objectives:
            held = loose
        if objectives:
            if objective_level < 0:
                code = CODE_CONVERGED
                break
            judged = objective_level
        if judged != prev_judged:
            lam = params.damping
            prev_judged = judged
        if it >= params.max_iter:
            code = CODE_CONVERGED if objectives else CODE_MAX_ITER
            break
        merit = _level_merit(stack, e, judged, objectives)
        restore = levels if objectives else judged
        accepted = False
        while lam <= MAX_DAMPING:
            _fill(stack, e, jac, objectives, levels - 1 if objectives else judged, a, b)
            _step_box(stack, q, base_q, base_v, lo, hi)
            _hierarchy_step(
                stack, params, a, b, lo, hi, lam, levels if objectives else judged + 1, dv
            )
            big = _max_abs(dv)
            if not np.isfinite(big):
                return CODE_NON_FINITE, it
            if big <= params.step_tol:
                break
            _move(data, stack, q, dv, q_try)
            evaluate_stack(data, stack, q_try, poses, e_try, jac_try, ja, jb)
            # the judged level must improve before (cheap test) and after the restoration
            if _level_merit(stack, e_try, judged, objectives) < merit and (
                restore == 0 or _restore(data, stack, held, restore, q_try, e_try, jac_try, work)
            ):
                merit_try = _level_merit(stack, e_try, judged, objectives)
                if merit_try < merit:
                    accepted = True
                    break
            lam = max(10.0 * lam, 1e-3)
        if not accepted:  # no damping helps: a stationary point of the judged level
            code = CODE_CONVERGED if objectives else CODE_INFEASIBLE
            break
        lam = max(lam / 3.0, params.damping)
        q[:] = q_try
        e[:] = e_try
        jac[:, :] = jac_try
        it += 1
        if merit - merit_try <= params.objective_rtol * merit:
            # no real progress: optimal objectives, or a target level at its least squares
            if objectives:
                code = CODE_CONVERGED
                break
            if not _targets_met(stack, held, e, judged + 1):
                code = CODE_INFEASIBLE
                break
    if code == CODE_CONVERGED:  # polish the targets far below their tolerances
        tight = StackParams(
            POLISH * params.tol, POLISH * params.rotation_tol, params.max_iter, params.max_step,
            params.step_tol, params.damping, params.rank_tol, params.objective_rtol,
            params.step_method,
        )  # fmt: skip
        _restore(data, stack, tight, levels, q, e, jac, work)
    return code, it


def _levels(tasks: Any) -> list[list[Task]]:
    """A stack as levels: a Task (one level), or a list of levels, each a Task or a list of
    tasks, highest priority first."""
    if isinstance(tasks, Task):
        return [[tasks]]
    if not isinstance(tasks, Sequence) or isinstance(tasks, str) or len(tasks) == 0:
        raise KinoptError(
            "tasks must be a Task, a list of levels (each a Task or a list of tasks), "
            f"got {type(tasks).__name__}"
        )
    levels = []
    for k, level in enumerate(tasks):
        items = [level] if isinstance(level, Task) else level
        if not isinstance(items, Sequence) or len(items) == 0:
            raise KinoptError(f"tasks[{k}] must be a Task or a non-empty list of tasks")
        for t in items:
            if not isinstance(t, Task):
                raise KinoptError(f"tasks[{k}] holds {type(t).__name__}, not a kinopt task")
        levels.append(list(items))
    return levels


class TaskStack:
    """Tasks in priority levels, validated and packed for a robot (built once, solved many
    times; :meth:`set_target` moves a task's target in place)."""

    def __init__(self, robot: Robot, tasks: Any) -> None:
        if not isinstance(robot, Robot):
            raise KinoptError(f"robot must be a kinopt.Robot, got {type(robot).__name__}")
        self.robot = robot
        self.levels = _levels(tasks)
        self.tasks: list[Task] = [t for level in self.levels for t in level]
        names = [t.name for t in self.tasks]
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise KinoptError(f"task names must be unique (give name=...), repeated: {dup}")
        self._index = {t.name: i for i, t in enumerate(self.tasks)}
        packed = [t.pack(robot) for t in self.tasks]
        self.level_of = [k for k, level in enumerate(self.levels) for _ in level]
        self.level_names = tuple(tuple(t.name for t in level) for level in self.levels)
        rows = np.cumsum([0] + [p.rows for p in packed])
        pools = np.cumsum([0] + [p.pool.shape[0] for p in packed])
        floats = np.cumsum([0] + [p.floats.shape[0] for p in packed])
        ends = np.cumsum([len(level) for level in self.levels])  # tasks are level-ordered
        level_start = np.concatenate([[0], rows[ends]])
        self._packed = packed
        self.data = StackData(
            kind=np.array([p.kind for p in packed], dtype=np.int64),
            row_start=rows.astype(np.int64),
            ints=np.array([p.ints for p in packed], dtype=np.int64).reshape(-1, 4),
            pool_start=pools.astype(np.int64),
            pool=np.concatenate([p.pool for p in packed]).astype(np.int64),
            float_start=floats.astype(np.int64),
            floats=np.concatenate([p.floats for p in packed]).astype(np.float64),
            weights=np.concatenate([p.weights for p in packed]),
            tol_class=np.concatenate([p.tol_class for p in packed]).astype(np.int64),
            inequality=np.concatenate([p.inequality for p in packed]).astype(np.bool_),
            level_start=np.array(level_start, dtype=np.int64),
            lower=robot.lower.copy(),
            upper=robot.upper.copy(),
        )

    @property
    def rows(self) -> int:
        return int(self.data.weights.shape[0])

    def task(self, name: str) -> Task:
        """The task called ``name`` (a wrong name lists the names)."""
        try:
            return self.tasks[self._index[name]]
        except KeyError:
            raise KinoptError(f"no task named {name!r}; tasks: {', '.join(self._index)}") from None

    def index(self, name: str) -> int:
        """The position of task ``name`` in :attr:`tasks` (a wrong name lists the names)."""
        return self._index[self.task(name).name]

    def target_slice(self, name: str) -> slice:
        """Where task ``name``'s target lies in ``data.floats``."""
        i = self.index(name)
        lo, hi = self._packed[i].target
        start = int(self.data.float_start[i])
        return slice(start + lo, start + hi)

    def set_target(self, name: str, target: Any) -> None:
        """Move the target of task ``name`` (a frame pose, a CoM point, a posture reference)."""
        self.data.floats[self.target_slice(name)] = self.task(name).retarget(self.robot, target)

    def evaluate(self, q: Any) -> tuple[FloatArray, FloatArray]:
        """(raw rows e (m,), Jacobian (m, nv)) at q (unweighted)."""
        qv = self.robot.check_q(q)
        nv = self.robot.nv
        e, jac = np.empty(self.rows), np.empty((self.rows, nv))
        poses = np.empty((len(self.robot.frame_names), 12))
        evaluate_stack(
            self.robot.data, self.data, qv, poses, e, jac, np.empty((6, nv)), np.empty((6, nv))
        )
        return e, jac

    def rows_of(self, name: str) -> slice:
        """The rows of task ``name`` in :meth:`evaluate`'s output."""
        i = self.index(name)
        return slice(int(self.data.row_start[i]), int(self.data.row_start[i + 1]))
