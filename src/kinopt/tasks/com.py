r"""Centre-of-mass tasks: a target position, or staying over a support polygon.

With the centre of mass :math:`c(q)` and its Jacobian :math:`J_c` (:meth:`Robot.com_jacobian`):

- :class:`ComTask`: :math:`e = (c - c^*)_{axes}` [m], Jacobian :math:`(J_c)_{axes}`;
- :class:`ComPolygonTask`: for each edge of the convex support polygon, with outward unit
  normal :math:`n_i` and offset :math:`d_i` (inside: :math:`n_i^T x + d_i \le 0`), the
  inequality row :math:`e_i = n_i^T c_{xy} + d_i + \text{margin} \le 0` [m], Jacobian
  :math:`n_i^T (J_c)_{xy}`. Its error is the worst violation (0 when the centre of mass is at
  least ``margin`` inside).

:func:`support_polygon` builds the polygon from sole corner points of the feet at a q.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, ClassVar

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray, as_vector
from kinopt.errors import KinoptError
from kinopt.models.robot import Robot, RobotData, robot_com
from kinopt.tasks.base import (
    KIND_COM,
    KIND_COM_POLYGON,
    POSITION,
    PackedTask,
    Task,
    as_weights,
)

__all__ = ["ComPolygonTask", "ComTask", "com_rows", "support_polygon"]

_AXES = {"x": 0, "y": 1, "z": 2}


@kernel
def com_rows(
    data: RobotData,
    poses: FloatArray,
    kind: int,
    pool: np.ndarray,
    floats: FloatArray,
    e: FloatArray,
    jac: FloatArray,
    scratch: FloatArray,
) -> None:
    """Raw rows of a ComTask (pool: axes; floats: target (3)) or of a ComPolygonTask
    (floats: per edge nx, ny, d + margin) into e, jac; scratch: (6, nv)."""
    com = np.empty(3)
    robot_com(
        data.parents, data.axes, data.kinds, data.q_index, data.mimic, data.floating, poses,
        data.masses, data.centers, com, scratch, True,
    )  # fmt: skip
    nv = jac.shape[1]
    if kind == 0:
        for r in range(e.shape[0]):
            ax = pool[r]
            e[r] = com[ax] - floats[ax]
            for c in range(nv):
                jac[r, c] = scratch[ax, c]
        return
    for r in range(e.shape[0]):
        nx, ny, d = floats[3 * r], floats[3 * r + 1], floats[3 * r + 2]
        e[r] = nx * com[0] + ny * com[1] + d
        for c in range(nv):
            jac[r, c] = nx * scratch[0, c] + ny * scratch[1, c]


class ComTask(Task):
    """Put the centre of mass at ``target`` (3,) on the chosen ``axes`` (e.g. "xy")."""

    objective: ClassVar[bool] = False

    def __init__(
        self, target: Any, *, axes: str = "xyz", weight: Any = 1.0, name: str = "com"
    ) -> None:
        if not axes or any(a not in _AXES for a in axes) or len(set(axes)) != len(axes):
            raise KinoptError(f"axes must be distinct letters of 'xyz', got {axes!r}")
        self.axes = axes
        self.name = name
        self.target = as_vector(target, f"target of {name}", 3)
        self.weight = as_weights(weight, len(axes), f"weight of {name}")

    def pack(self, robot: Robot) -> PackedTask:
        if robot.mass <= 0.0:
            raise KinoptError(f"task {self.name!r}: the robot's URDF has no link masses")
        rows = len(self.axes)
        return PackedTask(
            kind=KIND_COM,
            ints=(0, 0, 0, 0),
            floats=self.target.copy(),
            weights=self.weight.copy(),
            tol_class=np.full(rows, POSITION, dtype=np.int64),
            inequality=np.zeros(rows, dtype=np.bool_),
            pool=np.array([_AXES[a] for a in self.axes], dtype=np.int64),
            target=(0, 3),
        )

    def retarget(self, robot: Robot, target: Any) -> FloatArray:
        self.target = as_vector(target, f"target of {self.name}", 3).copy()
        return self.target

    def errors(self, robot: Robot, q: FloatArray) -> dict[str, float]:
        cols = [_AXES[a] for a in self.axes]
        return {"position": float(np.linalg.norm((robot.com(q) - self.target)[cols]))}

    def met(self, errors: dict[str, float], tol: float, rotation_tol: float) -> bool:
        return errors["position"] <= tol


def _halfspaces(vertices: Any) -> tuple[FloatArray, FloatArray]:
    """The convex hull of 2-D points: its (k, 3) edge rows (nx, ny, d), inside iff
    n.x + d <= 0, and its (k, 2) vertices, counter-clockwise."""
    from scipy.spatial import ConvexHull, QhullError

    pts = np.asarray(vertices, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] != 2 or pts.shape[0] < 3 or not np.isfinite(pts).all():
        raise KinoptError(
            f"polygon must be (k, 2) finite x-y points with k >= 3, got shape {pts.shape}"
        )
    try:
        hull = ConvexHull(pts)
    except QhullError as exc:
        raise KinoptError("polygon's points are collinear: no area to stand on") from exc
    return np.ascontiguousarray(hull.equations), np.ascontiguousarray(pts[hull.vertices])


class ComPolygonTask(Task):
    """Keep the centre of mass's x-y inside the convex hull of ``polygon`` ((k, 2) world
    points [m]), at least ``margin`` [m] from its edges: one inequality row per edge."""

    objective: ClassVar[bool] = False

    def __init__(
        self, polygon: Any, *, margin: float = 0.0, weight: Any = 1.0, name: str = "com_polygon"
    ) -> None:
        self.name = name
        self.margin = float(margin)
        if not (np.isfinite(self.margin) and self.margin >= 0.0):
            raise KinoptError(f"margin must be a finite number >= 0, got {margin!r}")
        self.halfspaces, self.vertices = _halfspaces(polygon)
        self.weight = weight

    def pack(self, robot: Robot) -> PackedTask:
        if robot.mass <= 0.0:
            raise KinoptError(f"task {self.name!r}: the robot's URDF has no link masses")
        h = self.halfspaces.copy()
        h[:, 2] += self.margin
        rows = h.shape[0]
        return PackedTask(
            kind=KIND_COM_POLYGON,
            ints=(0, 0, 0, 0),
            floats=h.ravel(),
            weights=as_weights(self.weight, rows, f"weight of {self.name}"),
            tol_class=np.full(rows, POSITION, dtype=np.int64),
            inequality=np.ones(rows, dtype=np.bool_),
        )

    def errors(self, robot: Robot, q: FloatArray) -> dict[str, float]:
        c = robot.com(q)[:2]
        g = self.halfspaces[:, :2] @ c + self.halfspaces[:, 2] + self.margin
        return {"violation": float(max(0.0, g.max()))}

    def met(self, errors: dict[str, float], tol: float, rotation_tol: float) -> bool:
        return errors["violation"] <= tol


def support_polygon(robot: Robot, q: Any, soles: Mapping[str, Any]) -> FloatArray:
    """(k, 2) x-y vertices of the convex hull of sole points at q.

    soles: frame name -> (p, 3) points in that frame (e.g. the four corners of a foot's
    sole). Returns the hull's vertices in counter-clockwise order.
    """
    pts = []
    for frame, local in soles.items():
        arr = np.asarray(local, dtype=np.float64)
        if arr.ndim != 2 or arr.shape[1] != 3 or not np.isfinite(arr).all():
            raise KinoptError(f"soles[{frame!r}] must be (p, 3) finite points, got {arr.shape}")
        t = robot.frame_pose(q, frame)
        pts.append(arr @ t[:3, :3].T + t[:3, 3])
    return _halfspaces(np.concatenate(pts)[:, :2])[1]
