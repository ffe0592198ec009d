"""A plan as a trajectory a robot can execute: time-optimal under its limits, and proven free.

:func:`plan_trajectory` time-parameterizes a plan's waypoints (:mod:`kinopt.planning.timing`)
along the cubic spline through them, then proves the executed motion collision-free with
the swept check the planner uses (:class:`~kinopt.collision.swept.SweptCheck`: contact,
as the planner proves its stages; the margins are the waypoints', held by the planner)
between consecutive samples (every ``dt``). Where the spline is not proven free, the
trajectory follows the straight stages themselves, at rest at each waypoint: exactly the
path the planner proved, slower.
"""

from __future__ import annotations

from typing import Any

from kinopt.collision.bodies import as_bodies, clear_endpoints
from kinopt.collision.scene import Scene
from kinopt.collision.swept import SweptCheck
from kinopt.errors import KinoptError
from kinopt.planning.timing import DT, Trajectory, time_parameterize

__all__ = ["plan_trajectory"]


def plan_trajectory(model: Any, waypoints: Any, max_velocity: Any, max_acceleration: Any, *,
                    scene: Scene | None = None, collision: Any = None,
                    self_collision: bool = True, dt: float = DT) -> Trajectory:  # fmt: skip
    """The trajectory along a plan's waypoints (m + 1, n) of ``model`` (a SerialChain or
    PlanarArm), within the limits, proven collision-free among ``scene`` (the bodies as for
    :func:`kinopt.plan_path`; module text)."""
    spline = time_parameterize(waypoints, max_velocity, max_acceleration, dt=dt)
    scene = Scene() if scene is None else scene
    if not isinstance(scene, Scene):
        raise KinoptError(f"scene must be a kinopt.Scene, got {type(scene).__name__}")
    if len(scene) == 0 and not self_collision:
        return spline
    q = spline.positions
    ends = [("the first waypoint", q[0]), ("the last waypoint", q[-1])]
    # (the endpoints decided as plan_path decides them: refitted spheres where the default
    # fit overlaps a grasp the meshes clear)
    bodies, _ = clear_endpoints(as_bodies(model, collision), scene, ends, self_collision)
    check = SweptCheck(bodies, scene, self_collision)
    if not check.unproven(q, first_only=True):
        return spline
    return time_parameterize(waypoints, max_velocity, max_acceleration, path="linear", dt=dt)
