"""Warm-started tracking: follow a stream of targets, each solve starting at the last answer.

Every :meth:`Tracker.step` iterates to tolerance from the previous configuration (not one
differential step), with no random restarts, so the motion stays on one branch of solutions.
With ``max_step`` a solution that would move some joint by more than max_step [rad or m] is
refused: the tracker reports the target as lost and keeps its configuration, rather than
jumping to another branch. Among obstacles, a step is taken only if the straight joint
motion to it is proven collision-free by the swept check (else MOTION_IN_COLLISION, and the
tracker stays).
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING, Any, Literal

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray, as_positive_float
from kinopt.errors import KinoptError
from kinopt.ik import IKResult, IKSolver
from kinopt.ik.task_solver import TaskSolver, start_q
from kinopt.models.protocol import KinematicModel
from kinopt.models.robot import Robot
from kinopt.result import PoseResult
from kinopt.status import Status

if TYPE_CHECKING:
    from kinopt.collision.swept import SweptCheck

__all__ = ["Tracker", "cartesian_path"]


def cartesian_path(kind: str, center: Any, radius: float, steps: int) -> FloatArray:
    """(steps, d) points of a closed path around ``center`` (d = 2 or 3) in its x-y plane.

    kind: "circle" (starting at center + (radius, 0)) or "eight" (a lemniscate of Gerono
    through the center).
    """
    c = np.asarray(center, dtype=np.float64)
    t = np.linspace(0.0, 2.0 * np.pi, steps)
    if kind == "circle":
        dx, dy = radius * np.cos(t), radius * np.sin(t)
    elif kind == "eight":
        dx, dy = radius * np.sin(t), radius * np.sin(t) * np.cos(t)
    else:
        raise KinoptError(f"path must be 'circle' or 'eight', got {kind!r}")
    out = np.tile(c, (steps, 1))
    out[:, 0] += dx
    out[:, 1] += dy
    return out


class Tracker:
    """Follow targets one at a time, warm-started from the last solution.

    Args:
        model: a kinopt model (PlanarArm, SerialChain), or a :class:`~kinopt.Robot` with
            ``tasks`` (a stack; ``step`` then takes a dict task name -> target) or ``frame``
            (one link; ``step`` takes its target). Each step solves the whole stack from the
            last q, so a posture task below a redundant arm's frame task keeps it on one
            configuration lap after lap.
        q0: (n,) (nq for a Robot) starting configuration, inside the limits.
        method, orientation, orientation_weight, tol, rotation_tol, max_iter: as
            :class:`kinopt.IKSolver` (no restarts, no time limit); with "sqp" or "ipm"
            each step is warm-started from the last success's q and constraint multipliers
            (:meth:`kinopt.IKSolver.solve_warm`; the interior point with mu0 = 1e-6); with
            "analytic" (or "auto") each step takes the exact solution nearest the last q (a
            7-joint arm: its held joint searched from the last q's value outward), and where
            that one is more than max_step away (or there is none), LM's step from q.
        max_step: largest allowed change of any joint per step [rad or m]; None: no bound.
        scene, collision, margin, self_collision: collision avoidance on every step, as
            :class:`kinopt.IKSolver` (models; a Robot takes a CollisionTask in its stack),
            each step's end the margin clear and the motion to it proven contact-free
            (:class:`~kinopt.collision.swept.SweptCheck`; else MOTION_IN_COLLISION).
            q0 in collision raises KinoptError.

    Attributes:
        q: the current configuration; lost: steps whose target was not tracked so far.

    Example:
        >>> import numpy as np, kinopt
        >>> arm = kinopt.PlanarArm([1.0, 1.0])
        >>> start = kinopt.solve_ik(arm, [1.3, 0.8], q0=[0.3, 0.6]).q  # on the circle
        >>> tr = kinopt.Tracker(arm, q0=start, max_step=0.2)
        >>> ok = [tr.step([1.2 + 0.1 * np.cos(t), 0.8 + 0.1 * np.sin(t)]).success
        ...       for t in np.linspace(0, 2 * np.pi, 50)]
        >>> all(ok), tr.lost
        (True, 0)
    """

    def __init__(
        self,
        model: KinematicModel | Robot,
        q0: Any,
        *,
        tasks: Any = None,
        frame: str | None = None,
        method: Literal["bfgs", "lm", "sqp", "ipm", "analytic", "auto"] = "lm",
        orientation: Literal["full"] | None = "full",
        orientation_weight: float = 0.5,
        tol: float = 1e-9,
        rotation_tol: float = 1e-9,
        max_iter: int | None = None,
        max_step: float | None = None,
        scene: Any = None,
        collision: Any = None,
        margin: float = 0.01,
        self_collision: bool = True,
    ) -> None:
        self.max_step = None if max_step is None else as_positive_float(max_step, "max_step")
        self.lost = 0
        self.model: KinematicModel | Robot = model
        self.swept: SweptCheck | None = None
        self.task_solver: TaskSolver | None = None
        if isinstance(model, Robot):
            self.task_solver = TaskSolver(
                model, tasks, frame=frame, orientation=orientation, tol=tol,
                rotation_tol=rotation_tol, restarts=0, time_budget=None,
                **({} if max_iter is None else {"max_iter": max_iter}),
            )  # fmt: skip
            self.q: FloatArray = start_q(model, q0)
            return
        if tasks is not None or frame is not None:
            raise KinoptError("tasks and frame are for a kinopt.Robot")
        self.solver = IKSolver(
            model,
            method=method,
            orientation=orientation,
            orientation_weight=orientation_weight,
            tol=tol,
            rotation_tol=rotation_tol,
            max_iter=max_iter,
            restarts=0,
            time_budget=None,
            table_seeds=0,
            scene=scene,
            collision=collision,
            margin=margin,
            self_collision=self_collision,
            held_search="nearest",
        )
        q = model.check_q(q0, "q0")
        if ((q < model.lower) | (q > model.upper)).any():
            raise KinoptError("q0 must lie within the joint limits")
        if self.solver.bodies is not None:
            from kinopt.collision.bodies import check_q_clear

            assert self.solver.scene is not None
            check_q_clear(self.solver.bodies, q, self.solver.scene, "q0", self_collision)
            from kinopt.collision.swept import SweptCheck

            self.swept = SweptCheck(self.solver.bodies, self.solver.scene, self_collision)
        self.q = q.copy()
        self._multipliers: FloatArray | None = None  # sqp / ipm: the last success's
        # analytic / auto: where the nearest exact solution is more than max_step away (a
        # 7-joint arm whose held joint must move, a branch ending at a limit), LM from q
        self._local: IKSolver | None = None
        if method in ("analytic", "auto"):
            self._local = IKSolver(
                model, orientation=orientation, orientation_weight=orientation_weight,
                tol=tol, rotation_tol=rotation_tol, max_iter=max_iter, restarts=0,
                time_budget=None, table_seeds=0,
            )  # fmt: skip

    def _within_step(self, res: IKResult) -> bool:
        """A success no further than max_step from q (any success without max_step)."""
        if not res.success or self.max_step is None:
            return res.success
        assert not isinstance(self.model, Robot)
        return max_joint_change(res.q, self.q, self.model.wrap) <= self.max_step

    def step(self, target: Any) -> PoseResult:
        """Solve for ``target`` from the current q; on success move there, else stay.

        Returns a :class:`~kinopt.result.PoseResult`: the :class:`~kinopt.IKResult` of a
        model's solve, the :class:`~kinopt.TaskResult` of a robot's stack, with the same
        fields (status, success, message, q, errors, nit, time, attempts, closest).

        A success that would move a joint by more than max_step is returned with status
        TARGET_LOST (and success False); q is then left unchanged.
        """
        if self.task_solver is not None:
            robot = self.task_solver.robot
            out = self.task_solver.solve(target, self.q)
            if out.success and self.max_step is not None:
                if np.abs(robot.difference(self.q, out.q)).max() > self.max_step:
                    out = dataclasses.replace(out, status=Status.TARGET_LOST)
            if out.success:
                self.q = out.q
            else:
                self.lost += 1
            return out
        if self.solver.method in ("sqp", "ipm"):  # warm: the last step's q and multipliers
            res, lam = self.solver.solve_warm(target, self.q, self._multipliers)
        else:
            res, lam = self.solver.solve(target, self.q), None
        if not self._within_step(res) and self._local is not None:
            res = self._local.solve(target, self.q)  # (no exact solution near: a local step)
        if not self._within_step(res):
            res = res.with_status(Status.TARGET_LOST) if res.success else res
        if res.success and self.swept is not None:  # the motion to it, not only its end
            assert not isinstance(self.model, Robot)
            end = self.q + joint_change(res.q, self.q, self.model.wrap)
            if not self.swept.clear(self.q, end):
                res = res.with_status(Status.MOTION_IN_COLLISION)
        if res.success:
            self.q = res.q
            self._multipliers = lam
        else:
            self.lost += 1
        return res


@kernel
def joint_change(a: FloatArray, b: FloatArray, wrap: np.ndarray) -> FloatArray:
    """a - b, taken modulo 2 pi into [-pi, pi) where wrap_i (continuous joints)."""
    out = np.empty(a.shape[0])
    for i in range(a.shape[0]):
        d = a[i] - b[i]
        if wrap[i]:
            d = np.mod(d + np.pi, 2.0 * np.pi) - np.pi
        out[i] = d
    return out


@kernel
def max_joint_change(a: FloatArray, b: FloatArray, wrap: np.ndarray) -> float:
    """max_i |a_i - b_i|, the difference taken modulo 2 pi where wrap_i (continuous joints)."""
    return float(np.abs(joint_change(a, b, wrap)).max()) if a.shape[0] else 0.0
