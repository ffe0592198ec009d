"""Pictures (matplotlib only here, imported lazily by the functions that draw)."""

from kinopt.viz.motion import animate_motion, plot_joint_paths, plot_outer_history
from kinopt.viz.planar import (
    plot_arm,
    plot_census,
    plot_convergence,
    plot_convexity,
    save_figure,
)

__all__ = [
    "animate_motion",
    "plot_arm",
    "plot_census",
    "plot_convergence",
    "plot_convexity",
    "plot_joint_paths",
    "plot_outer_history",
    "save_figure",
]
