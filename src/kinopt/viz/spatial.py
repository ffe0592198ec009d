"""3-D drawing of a serial chain at a configuration, with the target frame."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from kinopt.models.serial import SerialChain

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["draw_frame", "plot_chain"]


def draw_frame(ax: Any, t: np.ndarray, length: float, alpha: float = 1.0) -> None:
    """Draw the frame t (4x4) as its x, y, z axes (red, green, blue) of ``length``."""
    for k, color in enumerate(("C3", "C2", "C0")):
        end = t[:3, 3] + length * t[:3, k]
        ax.plot(*np.column_stack([t[:3, 3], end]), color=color, lw=2, alpha=alpha)


def plot_chain(
    chain: SerialChain, q: Any, *, target: Any = None, title: str | None = None
) -> Figure:
    """The chain's joint origins and tip at q (3-D), the tip frame and the target frame."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6.0, 6.0), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    pts = chain.joint_positions(q)
    ax.plot(pts[:, 0], pts[:, 1], pts[:, 2], "-o", color="0.3", lw=3, ms=5)
    span = float(np.ptp(pts, axis=0).max()) or 1.0
    draw_frame(ax, chain.fk(q), 0.15 * span)
    if target is not None:
        t = np.asarray(target, dtype=float)
        if t.shape == (4, 4):
            draw_frame(ax, t, 0.2 * span, alpha=0.5)
        else:
            ax.scatter(*t[:3], color="C3", marker="x", s=80)
    center = pts.mean(axis=0)
    for setter, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), center, strict=True):
        setter(c - 0.6 * span, c + 0.6 * span)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.set_title(title or f"{chain.base_link} -> {chain.tip_link}")
    return fig
