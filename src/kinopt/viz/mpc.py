"""Pictures of a closed-loop MPC run (:func:`kinopt.simulate`): its per-tick figures, and a GIF
of the robot, the target and the moving obstacles."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from kinopt.collision.scene import Scene
from kinopt.control.simulation import SimulationRecord
from kinopt.errors import KinoptError
from kinopt.models.planar import PlanarArm
from kinopt.status import Status
from kinopt.viz.planar import draw_arm, draw_scene_2d, new_figure

__all__ = ["animate_simulation", "plot_simulation"]


def plot_simulation(rec: SimulationRecord, *, title: str = "MPC") -> Figure:
    """Four panels over time: the tracking error [mm] (and rotation [mrad]), the solve time per
    tick [ms] (safe stops marked), the smallest margins to the joint, velocity and
    acceleration limits (relative to each limit), and the smallest clearance [mm] against the
    margin (for a task stack without a scene: the largest error of its hard rows)."""
    fig = Figure(figsize=(11.0, 7.0), layout="constrained")
    ax = fig.subplots(2, 2)
    t = rec.t
    ax[0, 0].semilogy(t, np.maximum(rec.position_error, 1e-9) * 1e3, label="position [mm]")
    if rec.rotation_error.any():
        ax[0, 0].semilogy(t, np.maximum(rec.rotation_error, 1e-9) * 1e3, label="rotation [mrad]")
    ax[0, 0].set_title("tracking error after each tick")
    ax[0, 0].legend()
    ms = rec.solve_time * 1e3
    ax[0, 1].plot(t, ms, lw=0.8)
    stop = rec.status == int(Status.SAFE_STOP)
    if stop.any():
        ax[0, 1].plot(t[stop], ms[stop], "x", color="C3", label="safe stop")
        ax[0, 1].legend()
    ax[0, 1].set_title(f"solve time per tick [ms]: median {np.median(ms):.2f}, "
                       f"p99 {np.percentile(ms, 99):.2f}")  # fmt: skip
    ax[1, 0].plot(t, rec.limit_margin, label="joint limits [rad]")
    ax[1, 0].plot(t, rec.velocity_margin, label="velocity [rad/s]")
    ax[1, 0].plot(t, rec.acceleration_margin, label="acceleration [rad/s^2]")
    ax[1, 0].axhline(0.0, color="k", lw=0.8)
    ax[1, 0].set_yscale("symlog", linthresh=1e-3)
    ax[1, 0].set_title("smallest margin to each limit (< 0: violated)")
    ax[1, 0].legend()
    if np.isfinite(rec.clearance).any() or not rec.hard_error.any():
        if np.isfinite(rec.clearance).any():
            ax[1, 1].plot(t, rec.clearance * 1e3)
            ax[1, 1].axhline(rec.margin * 1e3, color="C3", lw=0.8, label="margin")
            ax[1, 1].axhline(0.0, color="k", lw=0.8)
            ax[1, 1].legend()
        ax[1, 1].set_title("smallest clearance [mm]")
    else:  # a task stack's hard rows (the feet), no scene
        ax[1, 1].semilogy(t, np.maximum(rec.hard_error, 1e-16))
        ax[1, 1].set_title("largest error of the hard rows (feet, CoM) [m, rad]")
    for a in ax.ravel():
        a.set_xlabel("t [s]")
        a.grid(True, alpha=0.3)
    fig.suptitle(title)
    return fig


def animate_simulation(
    model: Any, rec: SimulationRecord, path: str | Path, *,
    scene: Callable[[float], Scene] | Scene | None = None, every: int = 5, fps: int = 20,
    bodies: Any = None,
) -> Path:  # fmt: skip
    """Write a GIF of the run: every ``every``-th tick, the robot (a planar arm in its plane,
    a chain's collision spheres in 3-D), the target and the obstacles at that time."""
    out = Path(path)
    if out.suffix.lower() != ".gif":
        raise KinoptError(f"animation file must end in .gif, got {str(path)!r}")
    from matplotlib.animation import FuncAnimation, PillowWriter

    def scene_at(t: float) -> Scene | None:
        return scene(t) if callable(scene) else scene

    ticks = list(range(0, rec.t.shape[0], max(1, int(every))))
    if isinstance(model, PlanarArm):
        fig, ax = new_figure(1, (5.0, 5.0))
        reach = model.reach * 1.1
        tips = np.array([model.fk(q) for q in rec.q[1:]])

        def frame(i: int) -> list[Any]:
            k = ticks[i]
            ax.clear()
            ax.set_xlim(-reach, reach)
            ax.set_ylim(-reach, reach)
            ax.set_aspect("equal")
            ax.grid(True, alpha=0.3)
            world = scene_at(rec.t[k])
            if world is not None:
                draw_scene_2d(ax, world)
            ax.plot(tips[: k + 1, 0], tips[: k + 1, 1], "-", color="C1", lw=1)
            draw_arm(ax, model, rec.q[k + 1])
            goal = rec.targets[k]
            ax.plot(goal[0], goal[1], "x", color="C3", ms=10, mew=2)
            ax.set_title(f"t = {rec.t[k]:.2f} s, error {1e3 * rec.position_error[k]:.1f} mm")
            return []

    else:
        from kinopt.viz.collision import draw_bodies

        if bodies is None:
            from kinopt.collision.bodies import as_bodies

            bodies = as_bodies(model, None)
        fig = Figure(figsize=(6.0, 6.0), layout="constrained")
        ax = fig.add_subplot(projection="3d")
        every_sphere = np.vstack([bodies.world_spheres(q)[:, :3] for q in rec.q[1::10]])
        lo, hi = every_sphere.min(axis=0) - 0.3, every_sphere.max(axis=0) + 0.3

        def frame(i: int) -> list[Any]:
            k = ticks[i]
            ax.cla()
            world = scene_at(rec.t[k])
            world = Scene() if world is None else world
            draw_bodies(ax, bodies, rec.q[k + 1], world, lo, hi, False)
            goal = rec.targets[k]
            p = goal[:3, 3] if goal.shape == (4, 4) else goal
            ax.scatter([p[0]], [p[1]], [p[2]], marker="x", color="C3", s=60)
            ax.set_title(f"t = {rec.t[k]:.2f} s, error {1e3 * rec.position_error[k]:.1f} mm")
            return []

    out.parent.mkdir(parents=True, exist_ok=True)
    FuncAnimation(fig, frame, frames=len(ticks)).save(str(out), writer=PillowWriter(fps=fps))
    return out
