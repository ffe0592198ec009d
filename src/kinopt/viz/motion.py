"""Pictures of planned motions: joint paths with limit bands, outer-loop history, animation."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from kinopt.errors import KinoptError
from kinopt.models.planar import PlanarArm
from kinopt.planning.motion import MotionPlan
from kinopt.viz.planar import draw_arm, draw_scene_2d, new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["animate_motion", "plot_joint_paths", "plot_outer_history"]


def plot_joint_paths(plan: MotionPlan, limits: Any = None, *, title: str | None = None) -> Figure:
    """Joint angles psi_k against time t = k / s, with the limit band shaded."""
    fig, ax = new_figure(1, (7.0, 4.2))
    s = plan.velocities.shape[0]
    t = np.arange(s + 1) / s
    for j in range(plan.path.shape[1]):
        ax.plot(t, plan.path[:, j], "o-", ms=3, color=f"C{j}", label=f"joint {j + 1}")
    if limits is not None:
        lo, hi = (float(np.min(limits[0])), float(np.max(limits[1])))
        ax.axhspan(lo, hi, color="C2", alpha=0.08, label="allowed")
        for v in (lo, hi):
            ax.axhline(v, color="C3", ls="--", lw=1)
    ax.set_xlabel("time t")
    ax.set_ylabel("joint angle psi [rad]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(title or f"{s}-stage plan, energy {plan.energy:.4g}")
    return fig


def plot_outer_history(plans: dict[str, MotionPlan]) -> Figure:
    """Constraint violation and the weights mu, beta per outer iteration, one line per plan."""
    fig, (ax_v, ax_w) = new_figure(2, (5.0, 4.2))
    for k, (label, plan) in enumerate(plans.items()):
        h = plan.history  # (mu: the parameter column; beta: the complementarity column)
        it = np.arange(len(h))
        ax_v.semilogy(it, np.maximum(h.violation, 1e-300), "o-", ms=3, color=f"C{k}", label=label)
        ax_w.semilogy(it, h.parameter, "-", color=f"C{k}", label=f"mu, {label}")
        if (h.complementarity > 0).any():
            ax_w.semilogy(it, h.complementarity, ":", color=f"C{k}", label=f"beta, {label}")
    ax_v.set_ylabel("constraint violation ||F(psi_s) - q|| [m]")
    ax_w.set_ylabel("weights")
    for ax in (ax_v, ax_w):
        ax.set_xlabel("outer iteration (0: the start)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("Outer loop: penalty vs augmented Lagrangian")
    return fig


def animate_motion(
    arm: PlanarArm,
    plan: MotionPlan,
    target: Any,
    path: str | Path,
    *,
    fps: int = 10,
    scene: Any = None,
) -> Path:
    """Write the arm's motion along plan.path as a GIF (one frame per configuration), among
    the obstacles of ``scene`` if given."""
    out = Path(path)
    if out.suffix.lower() != ".gif":
        raise KinoptError(f"animation file must end in .gif, got {str(path)!r}")
    from matplotlib.animation import FuncAnimation, PillowWriter

    fig, ax = new_figure(1, (5.0, 5.0))
    reach = arm.reach * 1.1
    p = np.asarray(target, dtype=float)

    def frame(k: int) -> list[Any]:
        ax.clear()
        ax.set_xlim(-reach, reach)
        ax.set_ylim(-reach, reach)
        ax.set_aspect("equal")
        ax.grid(True, alpha=0.3)
        if scene is not None:
            draw_scene_2d(ax, scene)
        tip = np.array([arm.fk(q) for q in plan.path[: k + 1]])
        ax.plot(tip[:, 0], tip[:, 1], "-", color="C1", lw=1, label="tip path")
        draw_arm(ax, arm, plan.path[k])
        ax.plot(p[0], p[1], "x", color="C3", ms=12, mew=3)
        ax.set_title(f"t = {k / (plan.path.shape[0] - 1):.2f}")
        return []

    anim = FuncAnimation(fig, frame, frames=plan.path.shape[0])
    out.parent.mkdir(parents=True, exist_ok=True)
    anim.save(str(out), writer=PillowWriter(fps=fps))
    return out
