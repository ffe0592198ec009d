"""Solving task stacks: :class:`TaskSolver` (built once, solved many times), :func:`solve_tasks`
and :class:`TaskResult`, on the compiled solve of :mod:`kinopt.ik.stack`.

A solve starts at q0 (default ``robot.neutral()``) and at a start that meets its frame tasks
limb by limb with the single-chain IK (:func:`limb_seeder`), the seed first on a fixed base and
second on a floating one; while a target is unmet it starts again from random joints
(``restarts``, ``time_budget``). The returned attempt is
re-checked with NumPy on its q (each task's :meth:`~kinopt.tasks.base.Task.errors`),
independently of the compiled rows.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from kinopt._jit import entry_point, solve_clock
from kinopt._validate import FloatArray, as_int, as_positive_float
from kinopt.errors import KinoptError
from kinopt.ik.driver import budget_spent, restart_draws, restart_search
from kinopt.ik.stack import (
    STEP_HLS,
    STEP_HQP,
    STEP_HQP_IPM,
    StackParams,
    TaskStack,
    solve_stack,
)
from kinopt.models.robot import Robot
from kinopt.result import Result, closest_dict
from kinopt.status import CODE_CONVERGED, Status
from kinopt.tasks.base import Task
from kinopt.tasks.collision import CollisionTask
from kinopt.tasks.frame import FrameTask

__all__ = ["StackOptions", "TaskResult", "TaskSolver", "solve_tasks"]


@dataclass(frozen=True)
class TaskResult(Result):
    """Outcome of a stack solve; every figure is re-checked on the returned q.

    Attributes:
        q: (nq,) the configuration; ``success``: every target task met (errors within tol /
            rotation_tol) and q inside the limits.
        status: CONVERGED, INFEASIBLE (a stationary point where some level's targets are
            unmet: ``infeasible_levels`` says which), IN_COLLISION (a collision task's level
            is unmet), LIMITS_VIOLATED, MAX_ITER, NON_FINITE, TIME_BUDGET (the clock ended
            the restarts first), or TARGET_LOST (a tracker's step longer than its
            max_step).
        closest: with a collision task, the closest link (or pair "a|b") and its sphere
            distance [m] at q.
        errors: task name -> its achieved errors (:meth:`Task.errors`: position [m],
            rotation [rad], violation [m], min_margin, manipulability, norm).
        infeasible_levels: 0-based indices of the levels with an unmet target task.
        nit: Gauss-Newton iterations of the returned attempt; attempts: starts run.
        time: seconds the whole call spent solving [s] (loading or compiling kernels not
            counted).
    """

    q: FloatArray
    status: Status
    errors: dict[str, dict[str, float]]
    infeasible_levels: list[int]
    nit: int
    attempts: int
    time: float
    tol: float
    rotation_tol: float
    levels: list[list[str]] = field(default_factory=list)
    closest: tuple[str, float] | None = None

    @property
    def position_error(self) -> float:
        """The largest position error [m] of the target tasks (0 if none)."""
        return max((e.get("position", 0.0) for e in self.errors.values()), default=0.0)

    @property
    def rotation_error(self) -> float:
        """The largest rotation error [rad] of the target tasks (0 if none)."""
        return max((e.get("rotation", 0.0) for e in self.errors.values()), default=0.0)

    @property
    def message(self) -> str:
        """How the solve ended: the unmet levels, or the closest pair in collision."""
        if self.success:
            return f"all targets met in {self.nit} iterations"
        if self.status == Status.IN_COLLISION and self.closest is not None:
            name, d = self.closest
            return f"{self.status.description}: closest {name} at {d:.4g} m"
        if self.infeasible_levels:
            return f"{self.status.description}; unmet levels: " + ", ".join(
                str(k) for k in self.infeasible_levels
            )
        return self.status.description

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready view: the outcome, every field, the largest errors."""
        return {**super().to_dict(), "closest": closest_dict(self.closest),
                "position_error": self.position_error,
                "rotation_error": self.rotation_error}  # fmt: skip


def recheck(
    stack: TaskStack, q: FloatArray, tol: float, rotation_tol: float
) -> tuple[dict[str, dict[str, float]], list[int], bool]:
    """(errors by task, unmet levels, within limits) at q, with NumPy (independent of the
    compiled rows)."""
    robot = stack.robot
    errors = {t.name: t.errors(robot, q) for t in stack.tasks}
    unmet = sorted(
        {
            lv
            for t, lv in zip(stack.tasks, stack.level_of, strict=True)
            if not t.met(errors[t.name], tol, rotation_tol)
        }
    )
    inside = bool(np.all(q >= robot.lower) and np.all(q <= robot.upper))
    return errors, unmet, inside


_STEP_METHODS = {"hls": STEP_HLS, "sqp": STEP_HQP, "ipm": STEP_HQP_IPM}


@dataclass(frozen=True, kw_only=True)
class StackOptions:
    """Validated options of :func:`solve_tasks` (see there)."""

    tol: float = 1e-9
    rotation_tol: float = 1e-9
    max_iter: int = 100
    max_step: float = 0.5
    step_tol: float = 1e-12
    damping: float = 1e-6
    rank_tol: float = 1e-8
    objective_rtol: float = 1e-3
    restarts: int = 50
    time_budget: float | None = 0.01
    seed: int = 0
    method: str = "hls"

    def __post_init__(self) -> None:
        if self.method not in _STEP_METHODS:
            raise KinoptError(
                f"method must be one of {tuple(_STEP_METHODS)} for a task stack, got "
                f"{self.method!r}"
            )
        for name in ("tol", "rotation_tol", "max_step", "step_tol", "damping", "rank_tol",
                     "objective_rtol"):  # fmt: skip
            as_positive_float(getattr(self, name), name)
        as_int(self.max_iter, "max_iter", minimum=1)
        as_int(self.restarts, "restarts", minimum=0)
        as_int(self.seed, "seed", minimum=0)
        if self.time_budget is not None:
            as_positive_float(self.time_budget, "time_budget")

    @property
    def params(self) -> StackParams:
        return StackParams(
            self.tol, self.rotation_tol, self.max_iter, self.max_step, self.step_tol,
            self.damping, self.rank_tol, self.objective_rtol, _STEP_METHODS[self.method],
        )  # fmt: skip


def random_starts(robot: Robot, q0: FloatArray, features: FloatArray, seed: int
                  ) -> Iterator[FloatArray]:  # fmt: skip
    """q0 with every joint of finite limits drawn uniformly inside them (the base and
    unlimited joints kept), without end, from the IK driver's stream of random starts:
    :func:`~kinopt.ik.driver.restart_draws` of ``seed``, the stack's targets
    (``features``) and q0. A solve is reproducible; another target or start explores other
    starts."""
    finite = np.flatnonzero(np.isfinite(robot.lower) & np.isfinite(robot.upper))
    lo = np.ascontiguousarray(robot.lower[finite])
    hi = np.ascontiguousarray(robot.upper[finite])
    for draw in restart_draws(seed, features, q0, lo, hi):
        q = q0.copy()
        q[finite] = draw
        yield q


def shortfall(stack: TaskStack, q: FloatArray, tol: float, rotation_tol: float
              ) -> tuple[int, float]:  # fmt: skip
    """How far q is from meeting the stack, lower is better: (minus the number of levels met
    before the first unmet one, the summed position and rotation errors of that level's
    target tasks); q outside the limits ranks after every q inside. The restart loop keeps
    the attempt of least shortfall, as the IK driver keeps the least residual."""
    errors, unmet, inside = recheck(stack, q, tol, rotation_tol)
    levels = len(stack.levels)
    rank = -unmet[0] if unmet else -(levels + 1)
    if not inside:
        rank += levels + 2
    total = sum(errors[t.name].get("position", 0.0) + errors[t.name].get("rotation", 0.0)
                for t, lv in zip(stack.tasks, stack.level_of, strict=True)
                if unmet and lv == unmet[0])  # fmt: skip
    return rank, float(total)


def limb_seeder(
    stack: TaskStack, options: StackOptions
) -> Callable[[FloatArray], FloatArray | None] | None:
    """q0 -> a start that meets the stack's frame tasks limb by limb, or None.

    Frame tasks in world coordinates (pose or position), taken in priority order, each claim
    the joints on their path from the root that no earlier task claimed: a leg from the
    pelvis, the first arm from the pelvis through the torso, the second arm from the torso.
    Each such sub-chain is solved with the single-chain IK (the compiled LM with its seed
    table and restarts, :class:`~kinopt.IKSolver` on ``robot.chain``) for its target in the
    frame of the link it hangs from, at the joints set so far. A fixed-base arm whose first
    level is one frame task thus starts on an exact solution of that level (any one is a
    minimizer of it), and a humanoid with both feet and hands on targets near one. Sub-chains
    with mimic joints, and tasks whose joints are all claimed, are left to the stack.
    """
    from kinopt.ik.solver import IKSolver

    robot = stack.robot
    offset = 7 if robot.floating_base else 0
    parents = robot.data.parents
    claimed: set[int] = set()
    limbs = []
    for task in stack.tasks:
        if not isinstance(task, FrameTask) or task.relative_to is not None:
            continue
        if task.mode == "orientation":
            continue
        path = robot.path_joints(task.frame)
        done = [i for i, k in enumerate(path) if k in claimed]
        sub = path[done[-1] + 1 :] if done else path
        if not sub or any(robot.is_mimic(k) for k in sub):
            continue
        claimed.update(sub)
        base = robot.frame_names[int(parents[sub[0]])]
        chain = robot.chain(base, task.frame)
        cols = offset + np.array([robot.joint_names.index(n) for n in chain.joint_names])
        ik = IKSolver(
            chain, orientation="full" if task.mode == "pose" else None, tol=options.tol,
            rotation_tol=options.rotation_tol, time_budget=min(options.time_budget or 0.005, 0.005),
            seed=options.seed,
        )  # fmt: skip
        limbs.append((task, base, cols, ik))
    if not limbs:
        return None

    def seed(q0: FloatArray) -> FloatArray | None:
        q = q0.copy()
        found = False
        for task, base, cols, ik in limbs:
            local = np.linalg.inv(robot.frame_pose(q, base)) @ task.target
            res = ik.solve(local if task.mode == "pose" else local[:3, 3], q[cols])
            if res.success:
                q[cols] = res.q
                found = True
        return q if found else None

    return seed


def _starts(
    robot: Robot,
    q0: FloatArray,
    seed: Callable[[FloatArray], FloatArray | None] | None,
    random: Iterator[FloatArray],
) -> Iterator[FloatArray]:
    """The starts in order: a fixed-base arm's limb seed (its q0 is often any
    configuration), q0, a floating-base robot's limb seed (its q0 a posture it stands in),
    then the ``random`` starts (seeds that find nothing are skipped)."""
    if seed is not None and not robot.floating_base:
        seeded = seed(q0)
        if seeded is not None:
            yield seeded
    yield q0
    if seed is not None and robot.floating_base:
        seeded = seed(q0)
        if seeded is not None:
            yield seeded
    yield from random


def run_stack(
    stack: TaskStack,
    options: StackOptions,
    q0: FloatArray,
    params: StackParams | None = None,
    seed: Callable[[FloatArray], FloatArray | None] | None = None,
    kernel: Callable[..., tuple[int, int]] = solve_stack,
) -> TaskResult:
    """Solve from q0 and from ``seed(q0)`` where a seeder is given (the seed first on a
    fixed base), then, while a target is unmet, from random joints (``restarts`` times at
    most, within ``time_budget``; the IK driver's stream of random starts,
    :func:`random_starts`). A converged attempt ends the search; else the attempt of least
    :func:`shortfall` is kept, as the driver keeps the least residual. The returned one is
    re-checked and classified."""
    start = solve_clock()
    robot = stack.robot
    p = options.params if params is None else params
    q = np.empty(robot.nq)

    def attempt(q_start: FloatArray, index: int
                ) -> tuple[tuple[int, float], bool, tuple[FloatArray, int, int]]:  # fmt: skip
        code, nit = kernel(robot.data, stack.data, p, q_start, q)
        found = (q.copy(), code, nit)
        if code == CODE_CONVERGED:
            return (-1, 0.0), True, found
        # (without restarts there is one attempt: nothing to compare it with)
        short = (shortfall(stack, q, options.tol, options.rotation_tol) if options.restarts
                 else (0, 0.0))  # fmt: skip
        return short, False, found

    random = random_starts(robot, q0, stack.data.floats, options.seed)
    (qb, code, nit), attempts = restart_search(
        _starts(robot, q0, seed, random), attempt, options.restarts + 1, options.time_budget,
        start,
    )
    errors, unmet, inside = recheck(stack, qb, options.tol, options.rotation_tol)
    success = not unmet and inside
    status = Status(code)
    if success:
        status = Status.CONVERGED
    elif status == Status.CONVERGED:
        status = Status.INFEASIBLE if unmet else Status.LIMITS_VIOLATED
    closest = None
    for task, level in zip(stack.tasks, stack.level_of, strict=True):
        if isinstance(task, CollisionTask):
            closest = task.closest(robot, qb)
            if not success and level in unmet:
                status = Status.IN_COLLISION
    if not success:  # (the clock may have ended the search before its restarts)
        status = Status(budget_spent(int(status), attempts, options.restarts + 1))
    return TaskResult(
        q=qb, status=status, errors=errors, infeasible_levels=unmet,
        nit=nit, attempts=attempts, time=solve_clock() - start, tol=options.tol,
        rotation_tol=options.rotation_tol,
        levels=[list(names) for names in stack.level_names], closest=closest,
    )  # fmt: skip


def start_q(robot: Robot, q0: Any) -> FloatArray:
    """q0 checked (inside the limits) or the robot's neutral configuration."""
    if q0 is None:
        return robot.neutral()
    q = robot.check_q(q0, "q0").copy()
    bad = np.flatnonzero((q < robot.lower) | (q > robot.upper))
    if bad.size:
        i = int(bad[0])
        off = 7 if robot.floating_base else 0
        name = robot.joint_names[i - off] if i >= off else f"base[{i}]"
        raise KinoptError(
            f"q0[{i}] ({name}) = {q[i]:.6g} is outside its limits "
            f"[{robot.lower[i]:.6g}, {robot.upper[i]:.6g}]"
        )
    if robot.floating_base:
        q[3:7] /= np.linalg.norm(q[3:7])
    return q


class TaskSolver:
    """A task stack on a robot, built once and solved many times (warm starts, moving
    targets).

    Args:
        robot: a :class:`~kinopt.Robot`.
        tasks: levels, highest priority first (see :func:`solve_tasks`); or None with
            ``frame``: the one-frame case, a pose task on that link (``orientation=None``
            for its position only) whose target each :meth:`solve` call gives.
        options: those of :func:`solve_tasks` (tol, rotation_tol, max_iter, max_step,
            step_tol, damping, rank_tol, objective_rtol, restarts, time_budget, seed, method).
    """

    def __init__(
        self,
        robot: Robot,
        tasks: Any = None,
        *,
        frame: str | None = None,
        orientation: str | None = "full",
        **options: Any,
    ) -> None:
        if not isinstance(robot, Robot):
            raise KinoptError(f"robot must be a kinopt.Robot, got {type(robot).__name__}")
        if (tasks is None) == (frame is None):
            raise KinoptError("give tasks (a stack) or frame (a one-frame solver), not both")
        if orientation not in ("full", None):
            raise KinoptError(f"orientation must be 'full' or None, got {orientation!r}")
        self._single: str | None = None
        if frame is not None:
            robot.frame_index(frame)
            neutral = robot.frame_pose(robot.neutral(), frame)
            task = FrameTask(frame, neutral, mode="pose" if orientation == "full" else "position")
            tasks = [[task]]
            self._single = task.name
        self.robot = robot
        self.stack = TaskStack(robot, tasks)
        known = StackOptions.__dataclass_fields__
        unknown = sorted(set(options) - set(known))
        if unknown:
            raise KinoptError(f"unknown options {unknown}; options: {', '.join(known)}")
        self.options = StackOptions(**options)
        self._params = self.options.params
        self._seed = limb_seeder(self.stack, self.options) if self.options.restarts else None
        self._kernel: Callable[..., tuple[int, int]] = solve_stack
        self._data = robot.data

    @property
    def tasks(self) -> list[Task]:
        return self.stack.tasks

    def set_target(self, name: str, target: Any) -> None:
        """Move the target of task ``name`` (kept for later solves)."""
        self.stack.set_target(name, target)

    def solve(self, target: Any = None, q0: Any = None) -> TaskResult:
        """Solve from q0 (default ``robot.neutral()``).

        target: None (the tasks' own targets), a dict task name -> new target, or, for a
        one-frame solver, that frame's target (a 4x4 pose, or (3,) with orientation=None).
        """
        if target is not None:
            if isinstance(target, dict):
                for name, value in target.items():
                    self.stack.set_target(name, value)
            elif self._single is not None:
                self.stack.set_target(self._single, target)
            else:
                raise KinoptError(
                    "target must be a dict task name -> target for a stack of several tasks"
                )
        q_start = start_q(self.robot, q0)
        for task in self.stack.tasks:
            if isinstance(task, CollisionTask):
                name, d = task.closest(self.robot, q_start)
                if d < 0.0:
                    raise KinoptError(
                        f"q0 is in collision: {name} overlap by {-d:.4g} m (collision "
                        "spheres); start from a collision-free configuration"
                    )
        if self._kernel is solve_stack:  # the compiled entry point, once its types are known
            self._kernel = entry_point(
                solve_stack, (self._data, self.stack.data, self._params, q_start, q_start)
            )
        return run_stack(self.stack, self.options, q_start, self._params, self._seed, self._kernel)

    def __repr__(self) -> str:
        levels = [len(level) for level in self.stack.levels]
        return f"TaskSolver({self.robot!r}, tasks per level {levels})"


def solve_tasks(robot: Robot, tasks: Any, q0: Any = None, **options: Any) -> TaskResult:
    """Solve a stack of tasks with strict priorities on a whole robot.

    Args:
        robot: a :class:`~kinopt.Robot`.
        tasks: levels, highest priority first: ``[[feet, com], [hands], [posture]]`` (a level
            may be a single task; a single task is a one-level stack). Within a level the
            tasks' weights trade off; across levels the priority is strict.
        q0: (nq,) start inside the limits (default ``robot.neutral()``).
        tol, rotation_tol: a target task is met within these [m], [rad] (default 1e-9).
        max_iter: iterations per attempt (default 100); max_step: trust region on the
            tangent step, spent by priority [rad or m] (0.5); step_tol: a smaller step is a
            stationary point (1e-12); damping: the least damping of each level's damped
            least squares (1e-6); rank_tol: relative singular-value cut-off (1e-8);
            objective_rtol: stop once the targets are met and the first objective level
            improves by less than this, relative (1e-3); a converged solve then polishes its
            targets to 1e-3 of tol and rotation_tol.
        restarts: most attempts from random joints after the first while a target is unmet
            (default 50); time_budget: wall-clock budget of the attempts [s] (default 0.01; None:
            no limit; the first attempt always runs to its end); seed: of the random starts.
        method: how each iteration's linearized hierarchy is solved: "hls" (default, the
            null-space hierarchical least squares of :mod:`kinopt.optimize.hls`) or "sqp"
            (a cascade of convex QPs, one per level, :mod:`kinopt.optimize.hqp`, each by the
            dual active-set solver of :mod:`kinopt.optimize.qp`): the iterations are then a
            sequential (hierarchical) QP method; or "ipm" (the same cascade, each level's QP
            by the primal-dual interior point of :mod:`kinopt.optimize.ipm`, made exact by
            a crossover to the active-set QP over the constraints it found active).

    Returns:
        :class:`TaskResult`, re-checked on its q.
    """
    return TaskSolver(robot, tasks, **options).solve(q0=q0)
