"""Pictures of task-stack solves: the robot at its solution with each task's target and
error, and a tracking run's per-task errors over time."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from kinopt.models.robot import Robot
from kinopt.viz.spatial import draw_frame

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from kinopt.ik.task_solver import TaskResult
    from kinopt.tasks.base import Task

__all__ = ["plot_robot", "plot_task_errors"]


def _error_text(errors: dict[str, float]) -> str:
    return ", ".join(f"{k} {v:.1e}" for k, v in errors.items())


def plot_robot(
    robot: Robot,
    q: Any,
    *,
    tasks: Sequence[Task] = (),
    errors: dict[str, dict[str, float]] | None = None,
    title: str | None = None,
) -> Figure:
    """The robot's link tree at q (3-D, equal axes), each frame task's frame and target (a
    translucent frame and a dashed line between them), the centre of mass and a support
    polygon if the tasks hold one; the legend lists each task's error."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.figure import Figure

    from kinopt.tasks.com import ComPolygonTask, ComTask
    from kinopt.tasks.frame import FrameTask

    poses = robot.frame_poses(q)
    parents = robot.data.parents
    fig = Figure(figsize=(7.0, 7.0), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    for k in range(1, poses.shape[0]):
        a, b = poses[parents[k], :3, 3], poses[k, :3, 3]
        ax.plot(*np.column_stack([a, b]), color="0.35", lw=2)
    pts = poses[:, :3, 3]
    span = float(np.ptp(pts, axis=0).max()) or 1.0
    for i, task in enumerate(tasks):
        label = task.name + ("" if errors is None else f": {_error_text(errors[task.name])}")
        color = f"C{i % 10}"
        if isinstance(task, FrameTask):
            t = task.pose_at(robot, q)
            ref = np.eye(4) if task.relative_to is None else robot.frame_pose(q, task.relative_to)
            world_t, world_target = ref @ t, ref @ task.target
            draw_frame(ax, world_t, 0.06 * span)
            if task.mode != "orientation":
                draw_frame(ax, world_target, 0.09 * span, alpha=0.35)
                seg = np.column_stack([world_t[:3, 3], world_target[:3, 3]])
                ax.plot(*seg, "--", color=color)
            ax.scatter(*world_target[:3, 3], color=color, marker="x", s=60, label=label)
        elif isinstance(task, ComTask | ComPolygonTask):
            c = robot.com(q)
            ax.scatter(*c, color=color, marker="o", s=60, label=label)
            ax.plot([c[0], c[0]], [c[1], c[1]], [c[2], pts[:, 2].min()], ":", color=color)
            if isinstance(task, ComPolygonTask):
                ring = np.vstack([task.vertices, task.vertices[:1]])
                z = np.full(ring.shape[0], pts[:, 2].min())
                ax.plot(ring[:, 0], ring[:, 1], z, color=color)
        else:
            ax.plot([], [], " ", label=label)
    center = pts.mean(axis=0)
    for setter, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), center, strict=True):
        setter(c - 0.6 * span, c + 0.6 * span)
    ax.set_box_aspect((1.0, 1.0, 1.0))
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    if tasks:
        ax.legend(loc="upper left", fontsize=7)
    ax.set_title(title or repr(robot))
    return fig


def plot_task_errors(results: Sequence[TaskResult], *, dt: float | None = None) -> Figure:
    """Each task's errors (log scale) over a run of results (a Tracker's steps): one line
    per task and error kind; x is the step, or time [s] with dt."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.figure import Figure

    fig = Figure(figsize=(8.0, 4.0), layout="constrained")
    ax = fig.add_subplot()
    x = np.arange(len(results)) * (1.0 if dt is None else dt)
    keys = [(t, k) for t, errs in results[0].errors.items() for k in errs] if results else []
    for name, kind in keys:
        if kind in ("position", "rotation", "violation"):
            y = np.array([r.errors[name][kind] for r in results])
            ax.semilogy(x, np.maximum(y, 1e-16), label=f"{name} {kind}")
    ax.set_xlabel("step" if dt is None else "time [s]")
    ax.set_ylabel("error [m or rad] (1e-16 floor)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    return fig
