"""What moves: kinematic models. A model does geometry and never optimizes."""

from kinopt.models.planar import PlanarArm

__all__ = ["PlanarArm"]
