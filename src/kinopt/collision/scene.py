r"""Scenes of obstacles, and signed distances from spheres to them with their gradients.

Obstacle kinds and their signed distance to a point x (negative inside), from which a sphere
of radius r is at :math:`d(x) - r`:

- **sphere** (center o, radius R): :math:`\|x - o\| - R`;
- **box** (center o, rotation R, half-sides h): with :math:`p = R^T (x - o)`,
  :math:`u = |p| - h`: :math:`\|\max(u, 0)\| + \min(\max_i u_i, 0)`;
- **capsule** (segment a-b, radius R): :math:`\|x - c(x)\| - R` with c the closest point of
  the segment;
- **half-space** (unit normal n pointing out of the obstacle, offset): :math:`n^T x - \text{off}`
  (a table's top, a floor);
- a **point cloud** is a set of spheres of one radius.

The gradient :math:`\nabla_x d` is the unit direction away from the obstacle (for a box from
inside: the normal of the nearest face). Scenes are plain data: :meth:`Scene.save` /
:meth:`Scene.load` write and read JSON.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numba import njit

from kinopt._validate import FloatArray, as_positive_float, as_vector, read_json
from kinopt.errors import KinoptError

__all__ = ["Scene", "sphere_obstacle_distance"]

SPHERE = 0
BOX = 1
CAPSULE = 2
HALFSPACE = 3
_KINDS = {"sphere": SPHERE, "box": BOX, "capsule": CAPSULE, "halfspace": HALFSPACE}
# One obstacle is a row of 16 numbers: kind-specific parameters (see Scene.rows).
ROW = 16


@njit(cache=True)
def sphere_obstacle_distance(row: FloatArray, x: FloatArray, grad: FloatArray) -> float:
    """Signed distance from the point x (3,) to the obstacle ``row`` (see :class:`Scene`),
    its gradient with respect to x into ``grad`` (3,)."""
    kind = int(row[0])
    if kind == SPHERE:
        d0, d1, d2 = x[0] - row[1], x[1] - row[2], x[2] - row[3]
        n = np.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
        if n > 0.0:
            grad[0], grad[1], grad[2] = d0 / n, d1 / n, d2 / n
        else:
            grad[0], grad[1], grad[2] = 0.0, 0.0, 1.0
        return n - row[4]
    if kind == HALFSPACE:
        grad[0], grad[1], grad[2] = row[1], row[2], row[3]
        return row[1] * x[0] + row[2] * x[1] + row[3] * x[2] - row[4]
    if kind == CAPSULE:
        a0, a1, a2 = row[1], row[2], row[3]
        b0, b1, b2 = row[4] - a0, row[5] - a1, row[6] - a2
        t = (x[0] - a0) * b0 + (x[1] - a1) * b1 + (x[2] - a2) * b2
        bb = b0 * b0 + b1 * b1 + b2 * b2
        t = min(1.0, max(0.0, t / bb)) if bb > 0.0 else 0.0
        d0, d1, d2 = x[0] - a0 - t * b0, x[1] - a1 - t * b1, x[2] - a2 - t * b2
        n = np.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
        if n > 0.0:
            grad[0], grad[1], grad[2] = d0 / n, d1 / n, d2 / n
        else:
            grad[0], grad[1], grad[2] = 0.0, 0.0, 1.0
        return n - row[7]
    # box: row = (kind, center (3), rotation row-major (9), half-sides (3))
    d0, d1, d2 = x[0] - row[1], x[1] - row[2], x[2] - row[3]
    p = np.empty(3)
    for i in range(3):  # p = R^T (x - o)
        p[i] = row[4 + i] * d0 + row[7 + i] * d1 + row[10 + i] * d2
    u = np.empty(3)
    g = np.zeros(3)
    outside = 0.0
    for i in range(3):
        u[i] = abs(p[i]) - row[13 + i]
        if u[i] > 0.0:
            outside += u[i] * u[i]
    if outside > 0.0:
        dist = np.sqrt(outside)
        for i in range(3):
            if u[i] > 0.0:
                g[i] = (1.0 if p[i] >= 0.0 else -1.0) * u[i] / dist
    else:
        k = 0
        for i in range(1, 3):
            if u[i] > u[k]:
                k = i
        dist = u[k]
        g[k] = 1.0 if p[k] >= 0.0 else -1.0
    for i in range(3):  # back to the world: R g
        grad[i] = row[4 + 3 * i] * g[0] + row[5 + 3 * i] * g[1] + row[6 + 3 * i] * g[2]
    return dist


@dataclass
class Scene:
    """Obstacles: a list of dicts, each with ``type`` and its parameters:

    - ``{"type": "sphere", "center": [x, y, z], "radius": r}``
    - ``{"type": "box", "center": [...], "size": [sx, sy, sz], "rotation": 3x3 (optional)}``
    - ``{"type": "capsule", "a": [...], "b": [...], "radius": r}``
    - ``{"type": "halfspace", "normal": [nx, ny, nz], "offset": d}``: the obstacle is
      n.x <= d (n points into free space)
    - ``{"type": "points", "points": [[x, y, z], ...], "radius": r}`` (becomes spheres)

    All lengths in metres. ``rows`` is the compiled form (one row of 16 numbers each).
    """

    obstacles: list[dict[str, Any]] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.rows = np.zeros((0, ROW))
        rows = []
        for i, ob in enumerate(self.obstacles):
            rows.extend(_rows(ob, f"obstacles[{i}]"))
        if rows:
            self.rows = np.ascontiguousarray(np.array(rows, dtype=np.float64))

    def __len__(self) -> int:
        return int(self.rows.shape[0])

    def distances(self, points: Any, radii: Any = 0.0) -> tuple[FloatArray, FloatArray]:
        """(N, K) signed distances from N spheres (centers (N, 3), radii) to the K rows, and
        (N, K, 3) their gradients with respect to the centers."""
        pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        r = np.broadcast_to(np.asarray(radii, dtype=np.float64), (pts.shape[0],))
        out = np.empty((pts.shape[0], len(self)))
        grad = np.empty((pts.shape[0], len(self), 3))
        for i in range(pts.shape[0]):
            for k in range(len(self)):
                out[i, k] = sphere_obstacle_distance(self.rows[k], pts[i], grad[i, k]) - r[i]
        return out, grad

    def save(self, path: str | Path) -> None:
        """Write the scene as JSON."""
        Path(path).write_text(json.dumps({"obstacles": self.obstacles}, indent=1))

    @classmethod
    def load(cls, path: str | Path) -> Scene:
        """Read a scene file (JSON: ``{"obstacles": [...]}``); errors name the obstacle."""
        data = read_json(path, "scene")
        if not isinstance(data, dict) or not isinstance(data.get("obstacles"), list):
            raise KinoptError(f"scene {str(path)!r} must be {{'obstacles': [...]}}")
        return cls(list(data["obstacles"]))


def _rows(ob: Any, where: str) -> list[FloatArray]:
    if not isinstance(ob, dict) or "type" not in ob:
        raise KinoptError(f"{where} must be a dict with a 'type'")
    kind = ob["type"]
    row = np.zeros(ROW)
    try:
        if kind == "sphere":
            row[0] = SPHERE
            row[1:4] = as_vector(ob["center"], f"{where}.center", 3)
            row[4] = as_positive_float(ob["radius"], f"{where}.radius")
            return [row]
        if kind == "points":
            pts = np.asarray(ob["points"], dtype=np.float64)
            if pts.ndim != 2 or pts.shape[1] != 3 or not np.isfinite(pts).all():
                raise KinoptError(f"{where}.points must be (n, 3) finite points")
            radius = as_positive_float(ob["radius"], f"{where}.radius")
            return [np.r_[SPHERE, p, radius, np.zeros(ROW - 5)] for p in pts]
        if kind == "box":
            row[0] = BOX
            row[1:4] = as_vector(ob["center"], f"{where}.center", 3)
            rot = np.asarray(ob.get("rotation", np.eye(3)), dtype=np.float64)
            if rot.shape != (3, 3) or not np.allclose(rot @ rot.T, np.eye(3), atol=1e-9):
                raise KinoptError(f"{where}.rotation must be a 3x3 rotation matrix")
            row[4:13] = rot.ravel()
            size = as_vector(ob["size"], f"{where}.size", 3)
            if not (size > 0).all():
                raise KinoptError(f"{where}.size must be > 0 on every axis, got {size.tolist()}")
            row[13:16] = size / 2
            return [row]
        if kind == "capsule":
            row[0] = CAPSULE
            row[1:4] = as_vector(ob["a"], f"{where}.a", 3)
            row[4:7] = as_vector(ob["b"], f"{where}.b", 3)
            row[7] = as_positive_float(ob["radius"], f"{where}.radius")
            return [row]
        if kind == "halfspace":
            row[0] = HALFSPACE
            n = as_vector(ob["normal"], f"{where}.normal", 3)
            norm = float(np.linalg.norm(n))
            if not norm > 1e-12:
                raise KinoptError(f"{where}.normal must be non-zero")
            row[1:4] = n / norm
            row[4] = float(ob.get("offset", 0.0)) / norm
            if not np.isfinite(row[4]):
                raise KinoptError(f"{where}.offset must be finite")
            return [row]
    except KeyError as exc:
        raise KinoptError(f"{where} ({kind}) is missing {exc.args[0]!r}") from None
    raise KinoptError(
        f"{where}.type must be one of sphere, box, capsule, halfspace, points; got {kind!r}"
    )
