"""Reachability heatmaps and tracking plots."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from kinopt.ik.reach import ReachMap
from kinopt.viz.planar import new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["plot_reach_map", "plot_tracking"]


def plot_reach_map(m: ReachMap, quantity: str = "success", *, slice_index: int = 0) -> Figure:
    """Heatmap of one z-slice: success (0/1), iterations, or manipulability."""
    fig, ax = new_figure(1, (6.0, 5.0))
    grid = {
        "success": m.success.astype(float),
        "iterations": m.iterations.astype(float),
        "manipulability": m.manipulability,
    }[quantity][slice_index]
    if quantity == "iterations":
        grid = np.where(m.success[slice_index], grid, np.nan)
    image = ax.imshow(
        grid,
        origin="lower",
        extent=(m.x[0], m.x[-1], m.y[0], m.y[-1]),
        cmap="viridis",
        aspect="equal",
    )
    fig.colorbar(image, ax=ax, label=quantity)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    title = f"{quantity}, {100 * m.success[slice_index].mean():.1f}% of cells reached"
    if m.z.shape[0] > 1 or m.z[0] != 0.0:
        title += f", z = {m.z[slice_index]:.3g} m"
    ax.set_title(title)
    return fig


def plot_tracking(times: Any, errors: Any, qs: Any, *, title: str = "Tracking") -> Figure:
    """Tracking error (semilog) and joint paths against the step index."""
    fig, (ax_e, ax_q) = new_figure(2, (5.5, 4.2))
    t = np.asarray(times)
    ax_e.semilogy(t, np.maximum(np.asarray(errors), 1e-17), color="C3")
    ax_e.set_xlabel("step")
    ax_e.set_ylabel("position error [m]")
    q = np.asarray(qs)
    for j in range(q.shape[1]):
        ax_q.plot(t, q[:, j], label=f"joint {j + 1}")
    ax_q.set_xlabel("step")
    ax_q.set_ylabel("joint value [rad or m]")
    ax_q.legend(fontsize=7, ncol=2)
    for ax in (ax_e, ax_q):
        ax.grid(True, alpha=0.3)
    fig.suptitle(title)
    return fig
