"""kinopt: robot-arm inverse kinematics and motion planning as non-convex optimization."""

import kinopt._cache  # noqa: F401  (first: drops stale Numba caches before kernels load)
from kinopt import robots, tasks, viewer
from kinopt.collision import ChainBodies, CollisionModel, PlanarBodies, Scene
from kinopt.control.mpc import MPC, MPCCommand
from kinopt.control.mpc_stack import StackMPC
from kinopt.control.simulation import SimulationRecord, scripted_target, simulate
from kinopt.errors import KinoptError, KinoptWarning
from kinopt.ik import BatchResult, IKProblem, IKResult, IKSolver, build_ik, solve_ik, solve_ik_batch
from kinopt.ik.reach import ReachMap, reachability_map
from kinopt.ik.task_solver import TaskResult, TaskSolver, solve_tasks
from kinopt.ik.tracking import Tracker, cartesian_path
from kinopt.models import KinematicModel, PlanarArm, Robot, SerialChain
from kinopt.planning.motion import MotionPlan, plan_motion
from kinopt.planning.motion_problem import MotionProblem, build_motion
from kinopt.planning.path import plan_path
from kinopt.pose import pose, quaternion_wxyz, rotation_angle
from kinopt.result import History, PoseResult, Result
from kinopt.seed.convexity import MinimaCensus, convexity_gap, local_minima, wrap_angles
from kinopt.status import Status

__all__ = [
    "MPC",
    "BatchResult",
    "ChainBodies",
    "CollisionModel",
    "History",
    "IKProblem",
    "IKResult",
    "IKSolver",
    "KinematicModel",
    "KinoptError",
    "KinoptWarning",
    "MPCCommand",
    "MinimaCensus",
    "MotionPlan",
    "MotionProblem",
    "PlanarArm",
    "PlanarBodies",
    "PoseResult",
    "ReachMap",
    "Result",
    "Robot",
    "Scene",
    "SerialChain",
    "SimulationRecord",
    "StackMPC",
    "Status",
    "TaskResult",
    "TaskSolver",
    "Tracker",
    "build_ik",
    "build_motion",
    "cartesian_path",
    "convexity_gap",
    "local_minima",
    "plan_motion",
    "plan_path",
    "pose",
    "quaternion_wxyz",
    "reachability_map",
    "robots",
    "rotation_angle",
    "scripted_target",
    "simulate",
    "solve_ik",
    "solve_ik_batch",
    "solve_tasks",
    "tasks",
    "viewer",
    "wrap_angles",
]
__version__ = "0.2.0"
