"""Collision models of robots and scenes of obstacles.

- :mod:`~kinopt.collision.model`: spheres enclosing each link's URDF collision geometry
  (fitted by :mod:`~kinopt.collision.spherefit`, or read from a spherized URDF or a cuRobo
  sphere file).
- :mod:`~kinopt.collision.scene`: obstacles and the signed distances of spheres to them.
- :mod:`~kinopt.collision.bodies`: bodies fixed to a chain's or planar arm's frames, and the
  clearance rows of collision-free IK (the module text); a chain's spheres
  (:class:`ChainBodies`) with their compiled rows in :mod:`~kinopt.collision.chain_rows`, a
  planar arm's capsules in :mod:`~kinopt.collision.planar_bodies`, what both share in
  :mod:`~kinopt.collision.rows`.
"""

from kinopt.collision.bodies import ChainBodies
from kinopt.collision.model import (
    CollisionModel,
    curobo_sphere_model,
    resolve_mesh_path,
    robot_collision_model,
    spherized_urdf_model,
)
from kinopt.collision.planar_bodies import PlanarBodies
from kinopt.collision.scene import Scene

__all__ = [
    "ChainBodies",
    "CollisionModel",
    "PlanarBodies",
    "Scene",
    "curobo_sphere_model",
    "resolve_mesh_path",
    "robot_collision_model",
    "spherized_urdf_model",
]
