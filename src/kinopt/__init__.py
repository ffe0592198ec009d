"""kinopt: robot-arm inverse kinematics and motion planning as non-convex optimization."""

from kinopt.convexity import MinimaCensus, convexity_gap, local_minima, wrap_angles
from kinopt.errors import KinoptError
from kinopt.ik import IKProblem, IKResult, build_ik, solve_ik
from kinopt.models import PlanarArm, SerialChain
from kinopt.motion import MotionPlan, MotionProblem, build_motion, plan_motion
from kinopt.pose import pose, quaternion_wxyz, rotation_angle
from kinopt.status import Status

__all__ = [
    "IKProblem",
    "IKResult",
    "KinoptError",
    "MinimaCensus",
    "MotionPlan",
    "MotionProblem",
    "PlanarArm",
    "SerialChain",
    "Status",
    "build_ik",
    "build_motion",
    "convexity_gap",
    "local_minima",
    "plan_motion",
    "pose",
    "quaternion_wxyz",
    "rotation_angle",
    "solve_ik",
    "wrap_angles",
]
__version__ = "0.1.0"
