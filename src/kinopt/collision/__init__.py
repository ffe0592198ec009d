"""Collision models of robots and scenes of obstacles.

- :mod:`~kinopt.collision.model`: spheres enclosing each link's URDF collision geometry.
- :mod:`~kinopt.collision.scene`: obstacles and the signed distances of spheres to them.
- :mod:`~kinopt.collision.bodies`: bodies fixed to a chain's or planar arm's frames, and the
  clearance rows of collision-free IK.
"""

from kinopt.collision.bodies import ChainBodies, PlanarBodies
from kinopt.collision.model import CollisionModel, resolve_mesh_path, robot_collision_model
from kinopt.collision.scene import Scene

__all__ = [
    "ChainBodies",
    "CollisionModel",
    "PlanarBodies",
    "Scene",
    "resolve_mesh_path",
    "robot_collision_model",
]
