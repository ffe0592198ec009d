"""3-D drawing of a serial chain at a configuration, with the target frame; the exact census
of a pose's solutions and their basins."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from kinopt.models.serial import SerialChain

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from kinopt.seed.convexity import SolutionBasins

__all__ = ["draw_frame", "plot_chain", "plot_solution_basins"]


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


def plot_solution_basins(chain: SerialChain, basins: SolutionBasins) -> Figure:
    """Every solution of one pose (3-D, one colour each), how many random LM starts reached
    each (and how many ended at no solution), and the slice map of which solution LM
    reaches from each start of a 2-D slice (:func:`kinopt.seed.convexity.solution_basins`)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.colors import ListedColormap
    from matplotlib.figure import Figure

    k = len(basins.solutions)
    colors = [f"C{i}" for i in (0, 1, 2, 3, 4, 5, 6, 8, 9)][:k]  # (C7 is grey: "none")
    fig = Figure(figsize=(16.0, 5.2), layout="constrained")
    ax3 = fig.add_subplot(1, 3, 1, projection="3d")
    for i, q in enumerate(basins.solutions):
        pts = chain.joint_positions(q)
        ax3.plot(pts[:, 0], pts[:, 1], pts[:, 2], "-o", color=colors[i], lw=2.5, ms=3,
                 label=f"#{i}")  # fmt: skip
    target = chain.fk(basins.solutions[0])
    draw_frame(ax3, target, 0.12)
    ax3.set_xlabel("x [m]")
    ax3.set_ylabel("y [m]")
    ax3.set_zlabel("z [m]")
    ax3.legend(fontsize=8, loc="upper left")
    ax3.set_title(f"all {k} exact solutions of one pose (analytic)")
    bars = fig.add_subplot(1, 3, 2)
    counts = basins.counts
    missed = int((basins.reached < 0).sum())
    bars.bar(np.arange(k), counts, color=colors)
    bars.bar([k], [missed], color="0.6")
    bars.set_xticks(np.arange(k + 1), [f"#{i}" for i in range(k)] + ["none"])
    bars.set_ylabel("random starts ending there")
    bars.set_title(f"LM (one attempt) from {len(basins.reached)} random starts")
    bars.grid(True, axis="y", alpha=0.3)
    cells = fig.add_subplot(1, 3, 3)
    cmap = ListedColormap(["0.85", *colors])
    v = basins.values
    image = cells.imshow(basins.grid + 1, origin="lower", cmap=cmap, vmin=0, vmax=k,
                         extent=(v[0], v[-1], v[0], v[-1]), interpolation="nearest")  # fmt: skip
    del image
    a, b = basins.joints
    cells.set_xlabel(f"start of joint {b + 1} [rad]")
    cells.set_ylabel(f"start of joint {a + 1} [rad]")
    cells.set_title("which solution LM reaches from where (grey: none)")
    fig.suptitle("IK is non-convex: one pose, every solution, and each one's basin")
    return fig
