"""3-D drawing of a chain's collision spheres among the obstacles of a scene, with the
closest pair."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from kinopt.collision.bodies import ChainBodies
from kinopt.collision.scene import Scene
from kinopt.viz.spatial import draw_frame

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["animate_path", "plot_collision"]


def _sphere(ax: Any, c: np.ndarray, r: float, color: str, alpha: float) -> None:
    u, v = np.meshgrid(np.linspace(0.0, 2.0 * np.pi, 10), np.linspace(0.0, np.pi, 7))
    ax.plot_surface(c[0] + r * np.cos(u) * np.sin(v), c[1] + r * np.sin(u) * np.sin(v),
                    c[2] + r * np.cos(v), color=color, alpha=alpha, linewidth=0)  # fmt: skip


def _box(ax: Any, ob: dict[str, Any]) -> None:
    half = 0.5 * np.asarray(ob["size"], dtype=float)
    rot = np.asarray(ob.get("rotation", np.eye(3)), dtype=float)
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    pts = (corners * half) @ rot.T + np.asarray(ob["center"], dtype=float)
    for i in range(8):
        for j in range(i + 1, 8):
            if np.count_nonzero(corners[i] != corners[j]) == 1:  # an edge
                ax.plot(*pts[[i, j]].T, color="0.35", lw=1.5)


def draw_bodies(ax: Any, bodies: ChainBodies, q: Any, scene: Scene, lo: np.ndarray,
          hi: np.ndarray, self_collision: bool) -> tuple[str, float]:  # fmt: skip
    """The spheres at q, the obstacles and the closest pair into ax; returns the pair."""
    for c in bodies.world_spheres(q):
        _sphere(ax, c[:3], c[3], "C0", 0.25)
    for ob in scene.obstacles:
        if ob["type"] == "sphere":
            _sphere(ax, np.asarray(ob["center"], float), float(ob["radius"]), "0.5", 0.45)
        elif ob["type"] == "box":
            _box(ax, ob)
        elif ob["type"] == "capsule":
            ax.plot(*np.array([ob["a"], ob["b"]], dtype=float).T, color="0.5", lw=6)
        elif ob["type"] == "cylinder":  # its axis, as thick as the cylinder looks
            axis = np.asarray(ob.get("rotation", np.eye(3)), float)[:, 2] * 0.5 * ob["length"]
            ends = np.asarray(ob["center"], float) + np.array([-axis, axis])
            ax.plot(*ends.T, color="0.5", lw=max(2.0, 150.0 * float(ob["radius"])))
        elif ob["type"] == "halfspace" and abs(ob["normal"][2]) > 0.5:
            n = np.asarray(ob["normal"], float)
            x, y = np.meshgrid([lo[0], hi[0]], [lo[1], hi[1]])
            ax.plot_surface(x, y, (ob["offset"] - n[0] * x - n[1] * y) / n[2], color="0.7",
                            alpha=0.3)  # fmt: skip
    name, dist, a, b = bodies.closest_points(q, scene, self_collision)
    if name:
        ax.plot(*np.array([a, b]).T, color="C3", lw=3)
    center, span = 0.5 * (lo + hi), float((hi - lo).max())
    for setter, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), center, strict=True):
        setter(c - 0.5 * span, c + 0.5 * span)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    return name, dist


def plot_collision(
    bodies: ChainBodies,
    q: Any,
    scene: Scene,
    *,
    target: Any = None,
    self_collision: bool = True,
    title: str | None = None,
) -> Figure:
    """The chain's collision spheres at q (blue), the scene's spheres and boxes (grey; a
    half-space as a patch under the arm), the closest pair as a red segment with its
    distance in the title, and the target frame."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6.5, 6.5), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    spheres = bodies.world_spheres(q)
    lo, hi = spheres[:, :3].min(axis=0) - 0.3, spheres[:, :3].max(axis=0) + 0.3
    name, dist = draw_bodies(ax, bodies, q, scene, lo, hi, self_collision)
    if target is not None and np.shape(target) == (4, 4):
        draw_frame(ax, np.asarray(target, float), 0.1, alpha=0.6)
    ax.set_title(title or f"closest: {name} at {1000 * dist:.1f} mm")
    return fig


def animate_path(
    bodies: ChainBodies,
    path: Any,
    scene: Scene,
    out: str | Path,
    *,
    self_collision: bool = True,
    fps: int = 8,
) -> Path:
    """Write a GIF of the chain moving along ``path`` ((k, n) configurations, e.g. a
    :class:`~kinopt.MotionPlan`'s) among the obstacles, the closest pair of each frame in
    red and in the title; returns the file's path."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.animation import FuncAnimation, PillowWriter
    from matplotlib.figure import Figure

    configs = np.asarray(path, dtype=np.float64)
    every = np.vstack([bodies.world_spheres(q)[:, :3] for q in configs])
    lo, hi = every.min(axis=0) - 0.3, every.max(axis=0) + 0.3
    fig = Figure(figsize=(6.0, 6.0), layout="constrained")
    ax = fig.add_subplot(projection="3d")

    def frame(k: int) -> list[Any]:
        ax.cla()
        name, dist = draw_bodies(ax, bodies, configs[k], scene, lo, hi, self_collision)
        ax.set_title(f"waypoint {k}/{len(configs) - 1}: closest {name} at {1000 * dist:.1f} mm")
        return []

    target = Path(out)
    FuncAnimation(fig, frame, frames=len(configs)).save(str(target), writer=PillowWriter(fps=fps))
    return target
