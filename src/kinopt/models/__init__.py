"""What moves: kinematic models. A model does geometry and never optimizes."""

from kinopt.models.planar import PlanarArm
from kinopt.models.protocol import KinematicModel, TargetKind
from kinopt.models.robot import Robot
from kinopt.models.serial import SerialChain

__all__ = ["KinematicModel", "PlanarArm", "Robot", "SerialChain", "TargetKind"]
