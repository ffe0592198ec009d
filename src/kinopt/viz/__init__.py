"""Pictures (matplotlib only here, imported lazily by the functions that draw)."""

from kinopt.viz.planar import (
    plot_arm,
    plot_census,
    plot_convergence,
    plot_convexity,
    save_figure,
)

__all__ = ["plot_arm", "plot_census", "plot_convergence", "plot_convexity", "save_figure"]
