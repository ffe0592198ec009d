"""Workspace and reachability maps: a grid of targets, solved in one batch.

For every cell the map stores whether IK succeeded, the iterations it took, and the
manipulability w = sqrt(det(J_p J_p')) of the position Jacobian J_p at the solution
(Yoshikawa's measure; 0 at a singularity, NaN where the cell was not reached).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from kinopt._validate import FloatArray, as_int
from kinopt.errors import KinoptError
from kinopt.ik import solve_ik_batch
from kinopt.models.protocol import KinematicModel

__all__ = ["ReachMap", "reachability_map"]


@dataclass(frozen=True)
class ReachMap:
    """A reachability map on a regular grid; arrays indexed [iz, iy, ix] (iz only in 3-D).

    Attributes:
        x, y, z: the grid coordinates [m] (z has one entry for a planar arm or a slice).
        success: bool grid; iterations: int grid; manipulability: float grid (NaN if failed).
    """

    x: FloatArray
    y: FloatArray
    z: FloatArray
    success: np.ndarray
    iterations: np.ndarray
    manipulability: FloatArray

    @property
    def reachable_fraction(self) -> float:
        """Fraction of cells reached."""
        return float(self.success.mean())

    def save(self, path: str) -> None:
        """Write all arrays to a NumPy .npz file."""
        if not str(path).endswith(".npz"):
            raise KinoptError(f"reach map file must end in .npz, got {path!r}")
        arrays = {k: getattr(self, k) for k in self.__dataclass_fields__}
        np.savez_compressed(path, **arrays)


def _axis(spec: Any, name: str) -> FloatArray:
    try:
        lo, hi, count = spec
    except (TypeError, ValueError):
        raise KinoptError(f"{name} must be (low, high, count), got {spec!r}") from None
    count = as_int(count, f"{name} count", minimum=1)
    if not (np.isfinite(lo) and np.isfinite(hi) and lo <= hi):
        raise KinoptError(f"{name} needs finite low <= high, got ({lo}, {hi})")
    return np.linspace(float(lo), float(hi), count)


def reachability_map(
    model: KinematicModel,
    *,
    x: Any,
    y: Any,
    z: Any = None,
    rotation: Any = None,
    restarts: int = 8,
    seed: int = 0,
    **options: Any,
) -> ReachMap:
    """Solve IK on every cell of a grid and map the outcome.

    Args:
        model: a planar arm (x, y grid) or a chain (x, y and z: a scalar for one slice, or
            (low, high, count) for a 3-D voxel map).
        x, y: (low, high, count) of each axis [m].
        rotation: for a chain, a 3x3 tip orientation every cell must reach; None: position
            only.
        restarts: attempts after the first per cell (a count, not a time budget, so the map
            does not depend on the machine's speed).
        options: passed to :func:`kinopt.solve_ik_batch` (method, tol, ...).

    Example:
        >>> import kinopt
        >>> m = reachability_map(kinopt.PlanarArm([1.0, 1.0]), x=(-2.5, 2.5, 11), y=(-2.5, 2.5, 11))
        >>> m.success.shape, bool(m.success[0, 5, 5]), bool(m.success[0, 0, 0])
        ((1, 11, 11), True, False)
    """
    xs, ys = _axis(x, "x"), _axis(y, "y")
    dims = model.target_kind(None).shape[0]  # 2: a planar arm, 3: a spatial chain
    if dims == 2:
        zs = np.zeros(1)
        gx, gy = np.meshgrid(xs, ys)
        targets = np.column_stack([gx.ravel(), gy.ravel()])
        orientation: str | None = None
    else:
        zs = np.array([float(z)]) if np.ndim(z) == 0 and z is not None else _axis(z, "z")
        gz, gy3, gx3 = np.meshgrid(zs, ys, xs, indexing="ij")
        points = np.column_stack([gx3.ravel(), gy3.ravel(), gz.ravel()])
        if rotation is None:
            targets, orientation = points, None
        else:
            rot = np.asarray(rotation, dtype=float)
            targets = np.tile(np.eye(4), (points.shape[0], 1, 1))
            targets[:, :3, :3] = rot
            targets[:, :3, 3] = points
            orientation = "full"
    kw: dict[str, Any] = {"time_budget": None, **options}
    if dims == 3:
        kw["orientation"] = orientation
    out = solve_ik_batch(model, targets, restarts=restarts, seed=seed, **kw)
    shape = (zs.shape[0], ys.shape[0], xs.shape[0])
    manip = np.full(out.success.shape[0], np.nan)
    for i in np.flatnonzero(out.success):
        jac = model.jacobian(out.q[i])
        jp = jac[:dims]
        manip[i] = np.sqrt(max(np.linalg.det(jp @ jp.T), 0.0))
    return ReachMap(
        xs, ys, zs, out.success.reshape(shape), out.nit.reshape(shape), manip.reshape(shape)
    )
