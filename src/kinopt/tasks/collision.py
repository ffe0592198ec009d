r"""Collision avoidance as inequality rows: every link away from the obstacles and from the
other links, by at least a margin.

With the robot's collision spheres (:class:`~kinopt.collision.CollisionModel`, centers
:math:`c_s(q)` fixed to links, radii :math:`r_s`) and a :class:`~kinopt.collision.Scene`:

- one row per link with spheres that a joint moves (a link fixed to the world cannot avoid
  anything: it is left out): :math:`e = m - \min_{s \in link,\,o} (d_o(c_s) - r_s) \le 0`,
  Jacobian :math:`-\nabla d_o(c_s)^T J_{c_s}(q)` of the closest (sphere, obstacle);
- one row per self-collision link pair: :math:`e = m - \min_{s \in a,\, t \in b}
  (\|c_s - c_t\| - r_s - r_t) \le 0`, Jacobian :math:`-n^T (J_{c_s} - J_{c_t})` with n the unit
  vector from :math:`c_t` to :math:`c_s`.

The minimum makes each row piecewise smooth (its closest pair can switch); the rows are
inequalities, so a level holds them while they are satisfied and pushes them back when not.
Since the spheres enclose the links' collision geometry, a row met is a proof that the
geometry is at least the margin apart (the reported ``distance`` is between spheres).
"""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray
from kinopt.collision.model import CollisionModel
from kinopt.collision.scene import ROW, Scene, sphere_obstacle_distance
from kinopt.errors import KinoptError
from kinopt.models.robot import Robot, RobotData, robot_point_jacobian
from kinopt.tasks.base import KIND_COLLISION, POSITION, PackedTask, Task

__all__ = ["CollisionTask", "collision_rows"]


@kernel
def _world(poses: FloatArray, frame: int, local: FloatArray, out: FloatArray) -> None:
    p = poses[frame]
    for i in range(3):
        out[i] = p[9 + i] + p[3 * i] * local[0] + p[3 * i + 1] * local[1] + p[3 * i + 2] * local[2]


@kernel
def _point_rows(
    data: RobotData, poses: FloatArray, frame: int, c: FloatArray, w: FloatArray,
    scratch: FloatArray, row: FloatArray, sign: float,
) -> None:  # fmt: skip
    """row += sign * w^T J_c (the point c fixed to ``frame``)."""
    scratch[:3, :] = 0.0
    robot_point_jacobian(
        data.parents, data.axes, data.kinds, data.q_index, data.mimic, data.floating, poses,
        frame, c[0], c[1], c[2], 1.0, scratch,
    )  # fmt: skip
    for k in range(row.shape[0]):
        row[k] += sign * (w[0] * scratch[0, k] + w[1] * scratch[1, k] + w[2] * scratch[2, k])


@kernel
def collision_rows(
    data: RobotData,
    poses: FloatArray,
    ints: np.ndarray,
    pool: np.ndarray,
    floats: FloatArray,
    e: FloatArray,
    jac: FloatArray,
    scratch: FloatArray,
) -> None:
    """Raw rows (see the module text). ints: (link rows L, pair rows P, spheres S, obstacles K);
    pool: per link row (frame, first sphere, end), then per pair row (frame a, first, end,
    frame b, first, end); floats: (margin, centers (S, 3), radii (S), scene rows (K, 16))."""
    n_links, n_pairs, n_spheres, n_obs = ints[0], ints[1], ints[2], ints[3]
    margin = floats[0]
    centers = floats[1 : 1 + 3 * n_spheres].reshape(n_spheres, 3)
    radii = floats[1 + 3 * n_spheres : 1 + 4 * n_spheres]
    rows = floats[1 + 4 * n_spheres :].reshape(n_obs, ROW)
    c = np.empty(3)
    c2 = np.empty(3)
    best_c = np.empty(3)
    best_c2 = np.empty(3)
    g = np.empty(3)
    best_g = np.empty(3)
    for r in range(n_links):
        frame, s0, s1 = pool[3 * r], pool[3 * r + 1], pool[3 * r + 2]
        best = np.inf
        for s in range(s0, s1):
            _world(poses, frame, centers[s], c)
            for o in range(n_obs):
                d = sphere_obstacle_distance(rows[o], c, g) - radii[s]
                if d < best:
                    best = d
                    best_c[:] = c
                    best_g[:] = g
        e[r] = margin - best
        jac[r, :] = 0.0
        _point_rows(data, poses, frame, best_c, best_g, scratch, jac[r], -1.0)
    base = 3 * n_links
    for t in range(n_pairs):
        r = n_links + t
        fa, a0, a1 = pool[base + 6 * t], pool[base + 6 * t + 1], pool[base + 6 * t + 2]
        fb, b0, b1 = pool[base + 6 * t + 3], pool[base + 6 * t + 4], pool[base + 6 * t + 5]
        best = np.inf
        for s in range(a0, a1):
            _world(poses, fa, centers[s], c)
            for u in range(b0, b1):
                _world(poses, fb, centers[u], c2)
                d0, d1, d2 = c[0] - c2[0], c[1] - c2[1], c[2] - c2[2]
                n = np.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
                d = n - radii[s] - radii[u]
                if d < best:
                    best = d
                    best_c[:] = c
                    best_c2[:] = c2
                    if n > 0.0:
                        best_g[0], best_g[1], best_g[2] = d0 / n, d1 / n, d2 / n
                    else:
                        best_g[0], best_g[1], best_g[2] = 0.0, 0.0, 1.0
        e[r] = margin - best
        jac[r, :] = 0.0
        _point_rows(data, poses, fa, best_c, best_g, scratch, jac[r], -1.0)
        _point_rows(data, poses, fb, best_c2, best_g, scratch, jac[r], 1.0)


class CollisionTask(Task):
    """Keep every link at least ``margin`` [m] from the scene's obstacles and (with
    ``self_collision``) from the links it may hit, as inequality rows (put it on the first
    level: a constraint the other tasks live with).

    Args:
        model: the robot's collision spheres (:func:`kinopt.collision.robot_collision_model`).
        scene: obstacles, or None for self-collision only.
        margin: the clearance asked for [m], >= 0.
        self_collision: also keep the model's link pairs apart.
    """

    objective: ClassVar[bool] = False

    def __init__(
        self,
        model: CollisionModel,
        scene: Scene | None = None,
        *,
        margin: float = 0.01,
        self_collision: bool = True,
        name: str = "collision",
    ) -> None:
        if not isinstance(model, CollisionModel):
            raise KinoptError(f"model must be a CollisionModel, got {type(model).__name__}")
        if scene is not None and not isinstance(scene, Scene):
            raise KinoptError(f"scene must be a kinopt.collision.Scene, got {type(scene).__name__}")
        self.margin = float(margin)
        if not (np.isfinite(self.margin) and self.margin >= 0.0):
            raise KinoptError(f"margin must be a finite number >= 0, got {margin!r}")
        self.model = model
        self.scene = Scene() if scene is None else scene
        self.self_collision = bool(self_collision)
        self.name = name

    def _groups(self) -> tuple[list[str], np.ndarray, FloatArray, FloatArray, dict[str, range]]:
        """Links in order, the sphere order grouping them, centers and radii so ordered."""
        links = list(dict.fromkeys(self.model.links))
        order = np.concatenate([[i for i, n in enumerate(self.model.links) if n == link]
                                for link in links]).astype(np.int64)  # fmt: skip
        spans: dict[str, range] = {}
        start = 0
        for link in links:
            count = self.model.links.count(link)
            spans[link] = range(start, start + count)
            start += count
        return links, order, self.model.centers[order], self.model.radii[order], spans

    def pack(self, robot: Robot) -> PackedTask:
        self.model.check_robot(robot)
        links, _, centers, radii, spans = self._groups()
        pool: list[int] = []
        link_rows = self._moved(robot, links) if len(self.scene) else []
        for link in link_rows:
            pool += [robot.frame_index(link), spans[link].start, spans[link].stop]
        pairs = self.model.pairs if self.self_collision else []
        for a, b in pairs:
            pool += [robot.frame_index(a), spans[a].start, spans[a].stop]
            pool += [robot.frame_index(b), spans[b].start, spans[b].stop]
        rows = len(link_rows) + len(pairs)
        if rows == 0:
            raise KinoptError(f"task {self.name!r}: no obstacles and no self-collision pairs")
        floats = np.concatenate([[self.margin], centers.ravel(), radii, self.scene.rows.ravel()])
        return PackedTask(
            kind=KIND_COLLISION,
            ints=(len(link_rows), len(pairs), int(radii.shape[0]), len(self.scene)),
            floats=floats,
            weights=np.ones(rows),
            tol_class=np.full(rows, POSITION, dtype=np.int64),
            inequality=np.ones(rows, dtype=np.bool_),
            pool=np.array(pool, dtype=np.int64),
        )

    @staticmethod
    def _moved(robot: Robot, links: list[str]) -> list[str]:
        """The links some joint moves (a link fixed to the world cannot avoid anything)."""
        return [n for n in links if robot.floating_base or robot.path_joints(n)]

    def distances(self, robot: Robot, q: Any) -> dict[str, float]:
        """The smallest sphere distance of each moving link to the scene and of each checked
        pair (keys ``link`` and ``a|b``) at q, with NumPy."""
        spheres = self.model.world_spheres(robot, q)
        names = np.array(self.model.links)
        out: dict[str, float] = {}
        if len(self.scene):
            d, _ = self.scene.distances(spheres[:, :3], spheres[:, 3])
            for link in self._moved(robot, list(dict.fromkeys(self.model.links))):
                out[link] = float(d[names == link].min())
        if self.self_collision:
            for a, b in self.model.pairs:
                sa, sb = spheres[names == a], spheres[names == b]
                gap = np.linalg.norm(sa[:, None, :3] - sb[None, :, :3], axis=2)
                out[f"{a}|{b}"] = float((gap - sa[:, None, 3] - sb[None, :, 3]).min())
        return out

    def errors(self, robot: Robot, q: FloatArray) -> dict[str, float]:
        d = self.distances(robot, q)
        closest = min(d, key=d.__getitem__)
        return {"distance": d[closest], "violation": max(0.0, self.margin - d[closest])}

    def closest(self, robot: Robot, q: Any) -> tuple[str, float]:
        """The closest link (or pair ``a|b``) and its distance [m] at q."""
        d = self.distances(robot, q)
        name = min(d, key=d.__getitem__)
        return name, d[name]

    def met(self, errors: dict[str, float], tol: float, rotation_tol: float) -> bool:
        return errors["violation"] <= tol
