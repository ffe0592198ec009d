"""Planning: from a start to a goal, and from a path to a trajectory a robot can execute.

- :mod:`~kinopt.planning.motion`: the seed's minimum-energy motion of the tip to a target
  (:func:`~kinopt.plan_motion`, :class:`~kinopt.MotionPlan`).
- :mod:`~kinopt.planning.path`: minimum-energy motion between two configurations among
  obstacles (:func:`~kinopt.plan_path`).
- :mod:`~kinopt.planning.sampling`: the compiled RRT-Connect that seeds it.
- :mod:`~kinopt.planning.timing`: time-optimal parameterization of a joint path under
  velocity and acceleration limits (TOPP-RA).
- :mod:`~kinopt.planning.execution`: a plan as such a trajectory, proven collision-free.
"""

from kinopt.planning.execution import plan_trajectory
from kinopt.planning.timing import Trajectory, time_parameterize

__all__ = ["Trajectory", "plan_trajectory", "time_parameterize"]
