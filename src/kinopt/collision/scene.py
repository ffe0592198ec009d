r"""Scenes of obstacles, and signed distances from spheres to them with their gradients.

Obstacle kinds and their signed distance to a point x (negative inside), from which a sphere
of radius r is at :math:`d(x) - r`:

- **sphere** (center o, radius R): :math:`\|x - o\| - R`;
- **box** (center o, rotation R, half-sides h): with :math:`p = R^T (x - o)`,
  :math:`u = |p| - h`: :math:`\|\max(u, 0)\| + \min(\max_i u_i, 0)`;
- **capsule** (segment a-b, radius R): :math:`\|x - c(x)\| - R` with c the closest point of
  the segment;
- **cylinder** (center o, rotation R whose z is the axis, radius R_c, half-length h): with
  :math:`p = R^T (x - o)`, :math:`u = (\|p_{xy}\| - R_c,\ |p_z| - h)`:
  :math:`\|\max(u, 0)\| + \min(\max(u_1, u_2), 0)` (MoveIt's and MotionBenchMaker's third
  primitive);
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

from kinopt._jit import kernel
from kinopt._validate import FloatArray, as_positive_float, as_vector, read_json
from kinopt.errors import KinoptError
from kinopt.models.serial import lane_point

__all__ = [
    "Scene",
    "obstacle_bounds",
    "obstacle_clear",
    "obstacle_distance",
    "obstacle_near_count",
    "sphere_obstacle_distance",
]

SPHERE = 0
BOX = 1
CAPSULE = 2
HALFSPACE = 3
CYLINDER = 4
# One obstacle is a row of 16 numbers: kind-specific parameters (see Scene.rows).
ROW = 16


@kernel(inline="always")
def _round_center(rows: FloatArray, o: int, kind: int, x0: float, x1: float,
                  x2: float) -> tuple[float, float, float, float]:  # fmt: skip
    """(c, R): a sphere's center, or the point of a capsule's segment nearest x, and the
    radius: the obstacle is the ball of radius R about c (x's distance ||x - c|| - R)."""
    c0, c1, c2 = rows[o, 1], rows[o, 2], rows[o, 3]
    if kind != CAPSULE:
        return c0, c1, c2, rows[o, 4]
    b0, b1, b2 = rows[o, 4] - c0, rows[o, 5] - c1, rows[o, 6] - c2
    bb = b0 * b0 + b1 * b1 + b2 * b2
    t = (x0 - c0) * b0 + (x1 - c1) * b1 + (x2 - c2) * b2
    t = min(1.0, max(0.0, t / bb)) if bb > 0.0 else 0.0
    return c0 + t * b0, c1 + t * b1, c2 + t * b2, rows[o, 7]


@kernel(inline="always")
def _local(row: FloatArray, x0: float, x1: float, x2: float) -> tuple[float, float, float]:
    """p = R^T (x - o): the point x in a box's or cylinder's frame (row: center o (1:4),
    rotation R row-major (4:13))."""
    d0, d1, d2 = x0 - row[1], x1 - row[2], x2 - row[3]
    return (row[4] * d0 + row[7] * d1 + row[10] * d2, row[5] * d0 + row[8] * d1 + row[11] * d2,
            row[6] * d0 + row[9] * d1 + row[12] * d2)  # fmt: skip


@kernel
def obstacle_distance(
    rows: FloatArray, o: int, x0: float, x1: float, x2: float
) -> tuple[float, float, float, float]:
    """(signed distance, its gradient (3)) from the point x to the obstacle ``rows[o]`` (see
    :class:`Scene`), all in scalars: the compiled loops' form (writing the gradient into
    an array costs the loops ten times more)."""
    kind = int(rows[o, 0])
    if kind == SPHERE or kind == CAPSULE:
        c0, c1, c2, radius = _round_center(rows, o, kind, x0, x1, x2)
        d0, d1, d2 = x0 - c0, x1 - c1, x2 - c2
        n = np.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
        if n > 0.0:
            return n - radius, d0 / n, d1 / n, d2 / n
        return n - radius, 0.0, 0.0, 1.0
    if kind == HALFSPACE:
        g0, g1, g2 = rows[o, 1], rows[o, 2], rows[o, 3]
        return g0 * x0 + g1 * x1 + g2 * x2 - rows[o, 4], g0, g1, g2
    if kind == CYLINDER:
        return _cylinder_distance(rows, o, x0, x1, x2)
    return _box_distance(rows, o, x0, x1, x2)


@kernel(inline="always")
def obstacle_clear(rows: FloatArray, o: int, x0: float, x1: float, x2: float,
                   gap: float) -> bool:  # fmt: skip
    """True where the point x is farther than ``gap`` [m] from obstacle ``rows[o]`` (its
    signed distance of :func:`obstacle_distance` > gap): the broad phase's exact test. For
    gap >= 0 it compares squares and per-axis excesses (no gradient, no square root but
    a cylinder's radial one, and only where it decides); a negative gap reads the
    distance."""
    if gap < 0.0:
        return obstacle_distance(rows, o, x0, x1, x2)[0] > gap
    kind = int(rows[o, 0])
    if kind == HALFSPACE:
        return rows[o, 1] * x0 + rows[o, 2] * x1 + rows[o, 3] * x2 - rows[o, 4] > gap
    if kind == SPHERE or kind == CAPSULE:
        c0, c1, c2, radius = _round_center(rows, o, kind, x0, x1, x2)
        d0, d1, d2 = x0 - c0, x1 - c1, x2 - c2
        lim = radius + gap  # (||x - c|| - R > gap)
        return d0 * d0 + d1 * d1 + d2 * d2 > lim * lim
    row = rows[o]
    p0, p1, p2 = _local(row, x0, x1, x2)
    if kind == CYLINDER:
        uz = abs(p2) - row[14]
        rho2 = p0 * p0 + p1 * p1
        if uz > gap or rho2 > (row[13] + gap) ** 2:
            return True  # (beyond gap along the axis, or radially)
        vr = max(np.sqrt(rho2) - row[13], 0.0)
        vz = max(uz, 0.0)
        return vr * vr + vz * vz > gap * gap
    u0, u1, u2 = abs(p0) - row[13], abs(p1) - row[14], abs(p2) - row[15]
    if u0 > gap or u1 > gap or u2 > gap:
        return True  # (beyond gap along one of the box's axes)
    v0, v1, v2 = max(u0, 0.0), max(u1, 0.0), max(u2, 0.0)
    return v0 * v0 + v1 * v1 + v2 * v2 > gap * gap


@kernel(inline="always")
def obstacle_near_count(rows: FloatArray, o: int, frames: FloatArray, k: int, p0: float,
                        p1: float, p2: float, gap: float, lanes: int) -> int:  # fmt: skip
    """How many lanes j < lanes put the point p, fixed to joint frame k of lane j's frames
    (:func:`~kinopt.models.serial.serial_frames_lanes`' flat layout, k >= 0), within
    ``gap`` >= 0 [m] of obstacle ``rows[o]`` (signed distance <= gap):
    :func:`obstacle_clear`'s test over a batch, its kind chosen once and each lane's point
    and test free of branches and stores (squares only; a cylinder's radial square root),
    so that the loop runs in SIMD lanes."""
    kind = int(rows[o, 0])
    count = 0
    g2 = gap * gap
    if kind == HALFSPACE:
        n0, n1, n2, off = rows[o, 1], rows[o, 2], rows[o, 3], rows[o, 4] + gap
        for j in range(lanes):
            x, y, z = lane_point(frames, k, j, p0, p1, p2)
            count += n0 * x + n1 * y + n2 * z <= off
        return count
    c0, c1, c2 = rows[o, 1], rows[o, 2], rows[o, 3]
    if kind == SPHERE:
        lim = (rows[o, 4] + gap) ** 2
        for j in range(lanes):
            x, y, z = lane_point(frames, k, j, p0, p1, p2)
            count += (x - c0) ** 2 + (y - c1) ** 2 + (z - c2) ** 2 <= lim
        return count
    if kind == CAPSULE:
        b0, b1, b2 = rows[o, 4] - c0, rows[o, 5] - c1, rows[o, 6] - c2
        bb = b0 * b0 + b1 * b1 + b2 * b2
        inv = 1.0 / bb if bb > 0.0 else 0.0
        lim = (rows[o, 7] + gap) ** 2
        for j in range(lanes):
            x, y, z = lane_point(frames, k, j, p0, p1, p2)
            d0, d1, d2 = x - c0, y - c1, z - c2
            t = min(1.0, max(0.0, (d0 * b0 + d1 * b1 + d2 * b2) * inv))
            count += (d0 - t * b0) ** 2 + (d1 - t * b1) ** 2 + (d2 - t * b2) ** 2 <= lim
        return count
    r = rows[o]
    if kind == CYLINDER:
        for j in range(lanes):
            x, y, z = lane_point(frames, k, j, p0, p1, p2)
            q0, q1, q2 = _local(r, x, y, z)
            vr = max(np.sqrt(q0 * q0 + q1 * q1) - r[13], 0.0)
            vz = max(abs(q2) - r[14], 0.0)
            count += vr * vr + vz * vz <= g2
        return count
    for j in range(lanes):  # a box: ||max(|R^T (x - o)| - h, 0)|| <= gap
        x, y, z = lane_point(frames, k, j, p0, p1, p2)
        q0, q1, q2 = _local(r, x, y, z)
        v0 = max(abs(q0) - r[13], 0.0)
        v1 = max(abs(q1) - r[14], 0.0)
        v2 = max(abs(q2) - r[15], 0.0)
        count += v0 * v0 + v1 * v1 + v2 * v2 <= g2
    return count


def obstacle_bounds(rows: FloatArray) -> FloatArray:
    """(..., 4) a bounding sphere (center, radius [m]) of each obstacle row (..., 16), for
    the broad phase of the compiled loops (a half-space: radius inf, never skipped)."""
    rows = np.asarray(rows, dtype=np.float64)
    out = np.empty((*rows.shape[:-1], 4))
    _bounds(np.ascontiguousarray(rows.reshape(-1, ROW)), out.reshape(-1, 4))
    return out


@kernel
def _bounds(rows: FloatArray, out: FloatArray) -> None:
    for o in range(rows.shape[0]):
        kind = int(rows[o, 0])
        if kind == SPHERE:
            out[o, :] = rows[o, 1:5]
        elif kind == CAPSULE:
            out[o, :3] = 0.5 * (rows[o, 1:4] + rows[o, 4:7])
            out[o, 3] = 0.5 * np.linalg.norm(rows[o, 4:7] - rows[o, 1:4]) + rows[o, 7]
        elif kind == BOX:
            out[o, :3] = rows[o, 1:4]
            out[o, 3] = np.linalg.norm(rows[o, 13:16])
        elif kind == CYLINDER:
            out[o, :3] = rows[o, 1:4]
            out[o, 3] = np.sqrt(rows[o, 13] ** 2 + rows[o, 14] ** 2)
        else:
            out[o, :3] = 0.0
            out[o, 3] = np.inf


@kernel
def sphere_obstacle_distance(row: FloatArray, x: FloatArray, grad: FloatArray) -> float:
    """Signed distance from the point x (3,) to the obstacle ``row`` (see :class:`Scene`),
    its gradient with respect to x into ``grad`` (3,)."""
    d, grad[0], grad[1], grad[2] = obstacle_distance(row.reshape(1, ROW), 0, x[0], x[1], x[2])
    return d


@kernel
def _all_distances(
    rows: FloatArray, pts: FloatArray, radii: FloatArray, out: FloatArray, grad: FloatArray
) -> None:
    """out[i, k] = distance of sphere i (pts[i], radii[i]) to row k, grad[i, k] its
    gradient with respect to the center (:meth:`Scene.distances`)."""
    for i in range(pts.shape[0]):
        for k in range(rows.shape[0]):
            d, grad[i, k, 0], grad[i, k, 1], grad[i, k, 2] = obstacle_distance(
                rows, k, pts[i, 0], pts[i, 1], pts[i, 2]
            )
            out[i, k] = d - radii[i]


@kernel
def _box_distance(
    rows: FloatArray, o: int, x0: float, x1: float, x2: float
) -> tuple[float, float, float, float]:
    """The box case of :func:`obstacle_distance`: a row (kind, center (3), rotation
    row-major (9), half-sides (3))."""
    row = rows[o]
    p0, p1, p2 = _local(row, x0, x1, x2)  # u = |p| - h
    u0, u1, u2 = abs(p0) - row[13], abs(p1) - row[14], abs(p2) - row[15]
    s0 = 1.0 if p0 >= 0.0 else -1.0
    s1 = 1.0 if p1 >= 0.0 else -1.0
    s2 = 1.0 if p2 >= 0.0 else -1.0
    v0, v1, v2 = max(u0, 0.0), max(u1, 0.0), max(u2, 0.0)
    outside = v0 * v0 + v1 * v1 + v2 * v2
    if outside > 0.0:
        dist = np.sqrt(outside)
        g0, g1, g2 = s0 * v0 / dist, s1 * v1 / dist, s2 * v2 / dist
    else:  # inside: the nearest face
        g0 = g1 = g2 = 0.0
        if u0 >= u1 and u0 >= u2:
            dist, g0 = u0, s0
        elif u1 >= u2:
            dist, g1 = u1, s1
        else:
            dist, g2 = u2, s2
    # back to the world: R g
    w0 = row[4] * g0 + row[5] * g1 + row[6] * g2
    w1 = row[7] * g0 + row[8] * g1 + row[9] * g2
    w2 = row[10] * g0 + row[11] * g1 + row[12] * g2
    return dist, w0, w1, w2


@kernel
def _cylinder_distance(
    rows: FloatArray, o: int, x0: float, x1: float, x2: float
) -> tuple[float, float, float, float]:
    """The cylinder case of :func:`obstacle_distance`: a row (kind, center (3), rotation
    row-major (9, its third column the axis), radius, half-length)."""
    row = rows[o]
    p0, p1, p2 = _local(row, x0, x1, x2)
    rho = np.sqrt(p0 * p0 + p1 * p1)
    e0, e1 = (p0 / rho, p1 / rho) if rho > 0.0 else (1.0, 0.0)  # the radial unit
    sz = 1.0 if p2 >= 0.0 else -1.0
    ur, uz = rho - row[13], abs(p2) - row[14]
    vr, vz = max(ur, 0.0), max(uz, 0.0)
    outside = vr * vr + vz * vz
    if outside > 0.0:
        dist = np.sqrt(outside)
        g0, g1, g2 = e0 * vr / dist, e1 * vr / dist, sz * vz / dist
    elif ur >= uz:  # inside, nearer the curved side
        dist, g0, g1, g2 = ur, e0, e1, 0.0
    else:  # inside, nearer a cap
        dist, g0, g1, g2 = uz, 0.0, 0.0, sz
    w0 = row[4] * g0 + row[5] * g1 + row[6] * g2  # back to the world: R g
    w1 = row[7] * g0 + row[8] * g1 + row[9] * g2
    w2 = row[10] * g0 + row[11] * g1 + row[12] * g2
    return dist, w0, w1, w2


@dataclass(eq=False)
class Scene:
    """Obstacles: a list of dicts, each with ``type`` and its parameters:

    - ``{"type": "sphere", "center": [x, y, z], "radius": r}``
    - ``{"type": "box", "center": [...], "size": [sx, sy, sz], "rotation": 3x3 (optional)}``
    - ``{"type": "cylinder", "center": [...], "radius": r, "length": l, "rotation": 3x3
      (optional; its third column is the axis)}``
    - ``{"type": "capsule", "a": [...], "b": [...], "radius": r}``
    - ``{"type": "halfspace", "normal": [nx, ny, nz], "offset": d}``: the obstacle is
      n.x <= d (n points into free space)
    - ``{"type": "points", "points": [[x, y, z], ...], "radius": r}`` (becomes spheres)
    - ``{"type": "mesh", "path": "part.stl"}`` (STL, OBJ, DAE, PLY, ... as trimesh reads
      them; a relative path is the scene file's folder's when read by :meth:`load`), or
      ``"vertices": [[x, y, z], ...], "faces": [[i, j, k], ...]``; optional ``"scale"``
      (one factor or three), ``"center"`` and ``"rotation"`` (its pose), ``"protrusion"``:
      it becomes the spheres that enclose its surface, none reaching more than the
      protrusion (5 mm) beyond it (fitted once per machine,
      :func:`~kinopt.collision.model.mesh_obstacle_spheres`). Like a point cloud, it is a
      surface: a body wholly inside a closed mesh is not seen.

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
        _all_distances(self.rows, np.ascontiguousarray(pts), np.ascontiguousarray(r), out, grad)
        return out, grad

    def save(self, path: str | Path) -> None:
        """Write the scene as JSON."""
        Path(path).write_text(json.dumps({"obstacles": self.obstacles}, indent=1))

    @classmethod
    def from_moveit(cls, path: str | Path) -> Scene:
        """Read a MoveIt planning-scene YAML file (``world.collision_objects``: boxes,
        spheres and cylinders with poses, under object poses, as MotionBenchMaker keeps its
        scenes; :mod:`kinopt.collision.moveit`); errors name the object."""
        from kinopt.collision.moveit import read_moveit_scene

        return cls(read_moveit_scene(path))

    @classmethod
    def load(cls, path: str | Path) -> Scene:
        """Read a scene file: JSON (``{"obstacles": [...]}``), or a MoveIt planning scene
        where the name ends in .yaml or .yml (:meth:`from_moveit`); errors name the obstacle."""
        if Path(path).suffix.lower() in (".yaml", ".yml"):
            return cls.from_moveit(path)
        data = read_json(path, "scene")
        if not isinstance(data, dict) or not isinstance(data.get("obstacles"), list):
            raise KinoptError(f"scene {str(path)!r} must be {{'obstacles': [...]}}")
        folder = Path(path).parent
        obstacles = [
            {**ob, "path": str(folder / ob["path"])}
            if isinstance(ob, dict) and ob.get("type") == "mesh" and "path" in ob
            and not Path(str(ob["path"])).is_absolute() else ob
            for ob in data["obstacles"]
        ]  # fmt: skip
        return cls(obstacles)


def _rotation(ob: dict[str, Any], where: str) -> FloatArray:
    """An obstacle's ``rotation`` (3, 3) (the identity where it has none), checked."""
    try:
        rot = np.asarray(ob.get("rotation", np.eye(3)), dtype=np.float64)
    except (TypeError, ValueError):
        rot = np.full((3, 3), np.nan)
    if (rot.shape != (3, 3) or not np.isfinite(rot).all()
            or not np.allclose(rot @ rot.T, np.eye(3), atol=1e-9)
            or not np.linalg.det(rot) > 0.0):  # fmt: skip
        raise KinoptError(f"{where}.rotation must be a 3x3 rotation matrix")
    return rot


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
        if kind == "mesh":
            from kinopt.collision.model import mesh_obstacle_spheres

            rot = _rotation(ob, where)
            at = as_vector(ob.get("center", [0.0, 0.0, 0.0]), f"{where}.center", 3)
            centers, radii = mesh_obstacle_spheres(ob, where)
            world = centers @ rot.T + at
            return [np.r_[SPHERE, c, r, np.zeros(ROW - 5)] for c, r in zip(world, radii,
                                                                           strict=True)]
        if kind == "points":
            pts = np.asarray(ob["points"], dtype=np.float64)
            if pts.ndim != 2 or pts.shape[1] != 3 or not np.isfinite(pts).all():
                raise KinoptError(f"{where}.points must be (n, 3) finite points")
            radius = as_positive_float(ob["radius"], f"{where}.radius")
            return [np.r_[SPHERE, p, radius, np.zeros(ROW - 5)] for p in pts]
        if kind in ("box", "cylinder"):
            row[0] = BOX if kind == "box" else CYLINDER
            row[1:4] = as_vector(ob["center"], f"{where}.center", 3)
            row[4:13] = _rotation(ob, where).ravel()
        if kind == "cylinder":
            row[13] = as_positive_float(ob["radius"], f"{where}.radius")
            row[14] = 0.5 * as_positive_float(ob["length"], f"{where}.length")
            return [row]
        if kind == "box":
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
        f"{where}.type must be one of sphere, box, cylinder, capsule, halfspace, points, mesh; "
        f"got {kind!r}"
    )
