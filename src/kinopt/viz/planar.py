"""Drawings of planar arms and of the optimizers' evidence. Each function returns its Figure.

matplotlib is imported inside the functions (with the non-interactive Agg backend), so
``import kinopt`` never pays for it.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from kinopt._validate import FIGURE_SUFFIXES
from kinopt.errors import KinoptError
from kinopt.models.planar import PlanarArm
from kinopt.result import History
from kinopt.seed.convexity import MinimaCensus, convexity_gap

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = ["plot_arm", "plot_census", "plot_convergence", "plot_convexity", "save_figure"]


def new_figure(ncols: int = 1, size: tuple[float, float] = (5.5, 5.0)) -> tuple[Figure, Any]:
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.figure import Figure

    fig = Figure(figsize=(size[0] * ncols, size[1]), layout="constrained")
    axes = fig.subplots(1, ncols)
    return fig, axes


def save_figure(fig: Figure, path: str | Path) -> Path:
    """Write ``fig`` to ``path`` (format from the suffix: .png, .svg, .pdf); returns the path."""
    out = Path(path)
    if out.suffix.lower() not in FIGURE_SUFFIXES:
        raise KinoptError(f"plot file must end in .png, .svg or .pdf, got {str(path)!r}")
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    return out


def draw_arm(
    ax: Axes,
    arm: PlanarArm,
    q: Any,
    *,
    color: str = "C0",
    label: str | None = None,
    alpha: float = 1.0,
) -> None:
    """Draw the links and joints of ``arm`` at ``q`` on ``ax``."""
    pts = arm.joint_positions(q)
    ax.plot(pts[:, 0], pts[:, 1], "-", color=color, lw=3, alpha=alpha, label=label)
    ax.plot(pts[:-1, 0], pts[:-1, 1], "o", color="k", ms=5, alpha=alpha)
    ax.plot(pts[-1, 0], pts[-1, 1], "s", color=color, ms=6, alpha=alpha)


def draw_scene_2d(ax: Any, scene: Any, *, closest: Any = None) -> None:
    """Draw a scene's obstacles in the plane z = 0 (circles, capsules, half-planes shaded),
    and, given ``closest`` ((2, 2) two points), the closest pair as a red segment."""
    from matplotlib.patches import Circle

    for ob in scene.obstacles:
        kind = ob["type"]
        if kind == "sphere":
            c = ob["center"]
            ax.add_patch(Circle((c[0], c[1]), ob["radius"], color="0.45", alpha=0.6))
        elif kind == "capsule":
            a, b = np.asarray(ob["a"], float), np.asarray(ob["b"], float)
            ax.plot([a[0], b[0]], [a[1], b[1]], "-", color="0.45", alpha=0.6,
                    lw=2.0 * 72.0 * ob["radius"] / 1.0, solid_capstyle="round")  # fmt: skip
        elif kind == "halfspace":
            n = np.asarray(ob["normal"], float)[:2]
            n = n / np.linalg.norm(n)
            base = n * float(ob["offset"])
            along = np.array([-n[1], n[0]])
            span = 100.0
            corners = [base - span * along, base + span * along,
                       base + span * along - span * n, base - span * along - span * n]  # fmt: skip
            ax.fill(*np.array(corners).T, color="0.45", alpha=0.35, lw=0)
    if closest is not None:
        pts = np.asarray(closest, dtype=float)
        ax.plot(pts[:, 0], pts[:, 1], "-", color="C3", lw=2, label="closest pair")


def plot_arm(
    arm: PlanarArm,
    q: Any,
    *,
    target: Any = None,
    q0: Any = None,
    title: str | None = None,
    scene: Any = None,
) -> Figure:
    """The arm at ``q`` (and, faded, at the start ``q0``), the target and the reach circles;
    with a ``scene``, its obstacles too."""
    fig, ax = new_figure()
    if scene is not None:
        draw_scene_2d(ax, scene)
    theta = np.linspace(0.0, 2.0 * np.pi, 241)
    for radius, style in ((arm.reach, "--"), (arm.min_reach, ":")):
        if radius > 0.0:
            ax.plot(radius * np.cos(theta), radius * np.sin(theta), style, color="0.6", lw=1)
    if q0 is not None:
        draw_arm(ax, arm, q0, color="0.6", label="start", alpha=0.6)
    draw_arm(ax, arm, q, color="C0", label="solution")
    if target is not None:
        p = np.asarray(target, dtype=float)
        ax.plot(p[0], p[1], "x", color="C3", ms=12, mew=3, label="target")
    ax.plot(0.0, 0.0, "^", color="k", ms=9)
    ax.set_aspect("equal")
    if scene is not None:
        ax.set_xlim(-1.05 * arm.reach, 1.05 * arm.reach)
        ax.set_ylim(-1.05 * arm.reach, 1.05 * arm.reach)
    ax.grid(True, alpha=0.3)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(loc="upper right")
    ax.set_title(title or f"{arm.n}-link arm, lengths {arm.lengths.tolist()}")
    return fig


def plot_convergence(histories: dict[str, History], *, title: str = "Convergence") -> Figure:
    """Semilog gradient norm and objective against iteration, one line per labelled history."""
    fig, (ax_g, ax_f) = new_figure(2, (5.0, 4.2))
    for k, (label, hist) in enumerate(histories.items()):
        it = np.arange(len(hist))
        ax_g.semilogy(it, np.maximum(hist.grad_norm, 1e-300), "o-", color=f"C{k}", label=label)
        ax_f.semilogy(it, np.maximum(hist.f, 1e-300), "o-", color=f"C{k}", label=label)
    ax_g.set_ylabel("gradient norm ||grad d|| [m^2/rad]")
    ax_f.set_ylabel("objective d = 1/2 ||F - p||^2 [m^2]")
    for ax in (ax_g, ax_f):
        ax.set_xlabel("iteration k")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    fig.suptitle(title)
    return fig


def plot_convexity(length: float = 1.0) -> Figure:
    """The seed's one-link counterexample: its stated d, the true d, and the convexity gap.

    Left: d(t) along t in [0, 2 pi] for p = (0, 1) (the seed's target) and p = (1, 0), with the
    chord from t = 0 to t = 2 pi. Right: the gap d(mid) - mean along the segment for both.
    """
    arm = PlanarArm([length])
    fig, (ax_d, ax_gap) = new_figure(2, (5.0, 4.2))
    t = np.linspace(0.0, 2.0 * np.pi, 361)
    for k, (p, name) in enumerate((((0.0, 1.0), "p = (0, 1) (seed)"), ((1.0, 0.0), "p = (1, 0)"))):
        d = 0.5 * ((length * np.cos(t) - p[0]) ** 2 + (length * np.sin(t) - p[1]) ** 2)
        ax_d.plot(t, d, color=f"C{k}", label=f"true d, {name}")
        ax_d.plot([0.0, 2.0 * np.pi], [d[0], d[-1]], "--", color=f"C{k}", lw=1)
        alphas = np.linspace(0.0, 1.0, 101)
        gap = convexity_gap(arm, p, [2.0 * np.pi], [0.0], alphas)
        ax_gap.plot(alphas, gap, color=f"C{k}", label=name)
    seed_d = 0.5 * (length**2 - 2.0 * length * np.cos(t) + 1.0)
    ax_d.plot(t, seed_d, ":", color="C2", lw=2, label="seed's formula, p = (0, 1)")
    ax_d.set_xlabel("t [rad]")
    ax_d.set_ylabel("d(t) [m^2]")
    ax_d.legend(fontsize=8)
    ax_gap.axhline(0.0, color="k", lw=0.8)
    ax_gap.set_xlabel("alpha (segment from y = 0 to x = 2 pi)")
    ax_gap.set_ylabel("gap d(a x + (1-a) y) - a d(x) - (1-a) d(y) [m^2]")
    ax_gap.legend()
    for ax in (ax_d, ax_gap):
        ax.grid(True, alpha=0.3)
    fig.suptitle(f"One link, l = {length:g}: a convexity gap > 0 proves d is not convex")
    return fig


def plot_census(arm: PlanarArm, target: Any, census: MinimaCensus) -> Figure:
    """The distinct minima found: each configuration drawn, with its error and basin size."""
    fig, (ax_arm, ax_bar) = new_figure(2, (5.0, 4.6))
    k = len(census)
    for i in range(min(k, 8)):
        draw_arm(
            ax_arm,
            arm,
            census.q[i],
            color=f"C{i}",
            label=f"#{i}: error {census.position_error[i]:.3g} m",
            alpha=0.85,
        )
    p = np.asarray(target, dtype=float)
    ax_arm.plot(p[0], p[1], "x", color="k", ms=12, mew=3)
    ax_arm.set_aspect("equal")
    ax_arm.grid(True, alpha=0.3)
    ax_arm.legend(fontsize=8, loc="best")
    ax_arm.set_title(f"{k} distinct minima (mod 2 pi) from {census.samples} starts")
    shown = min(k, 20)
    colors = ["C2" if g else "C3" for g in census.is_global[:shown]]
    ax_bar.bar(np.arange(shown), census.count[:shown], color=colors)
    ax_bar.set_xlabel("minimum # (sorted by d; green: global, red: local only)")
    ax_bar.set_ylabel("starts ending there")
    ax_bar.grid(True, axis="y", alpha=0.3)
    fig.suptitle(f"Local-minima census, target {p.tolist()}")
    return fig
