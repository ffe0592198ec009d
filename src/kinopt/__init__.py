"""kinopt: robot-arm inverse kinematics and motion planning as non-convex optimization."""

from kinopt.convexity import MinimaCensus, convexity_gap, local_minima, wrap_angles
from kinopt.errors import KinoptError
from kinopt.ik import IKProblem, IKResult, build_ik, solve_ik
from kinopt.models import PlanarArm
from kinopt.status import Status

__all__ = [
    "IKProblem",
    "IKResult",
    "KinoptError",
    "MinimaCensus",
    "PlanarArm",
    "Status",
    "build_ik",
    "convexity_gap",
    "local_minima",
    "solve_ik",
    "wrap_angles",
]
__version__ = "0.1.0"
