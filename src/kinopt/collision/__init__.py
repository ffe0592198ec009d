"""Collision models of robots: spheres enclosing each link's URDF collision geometry
(:mod:`~kinopt.collision.model`)."""

from kinopt.collision.model import CollisionModel, resolve_mesh_path, robot_collision_model

__all__ = ["CollisionModel", "resolve_mesh_path", "robot_collision_model"]
