"""Tasks for :func:`kinopt.solve_tasks`: each a residual with its Jacobian, one per module.

- :class:`FrameTask` (:mod:`~kinopt.tasks.frame`): a link's pose, position or orientation, in
  the world or in another link's frame;
- :class:`PostureTask` (:mod:`~kinopt.tasks.posture`): joints towards a reference;
- :class:`JointLimitTask` (:mod:`~kinopt.tasks.limits`): joints away from their limits;
- :class:`ManipulabilityTask` (:mod:`~kinopt.tasks.manipulability`): Yoshikawa's measure;
- :class:`ComTask`, :class:`ComPolygonTask` (:mod:`~kinopt.tasks.com`): centre of mass at a
  point, or over a support polygon (inequalities);
- :class:`RegularizationTask` (:mod:`~kinopt.tasks.regularization`): the least-norm step;
- :class:`CollisionTask` (:mod:`~kinopt.tasks.collision`): clearance from obstacles and
  between links (inequalities).
"""

from kinopt.tasks.base import Task
from kinopt.tasks.collision import CollisionTask
from kinopt.tasks.com import ComPolygonTask, ComTask, support_polygon
from kinopt.tasks.frame import FrameTask
from kinopt.tasks.limits import JointLimitTask
from kinopt.tasks.manipulability import ManipulabilityTask
from kinopt.tasks.posture import PostureTask
from kinopt.tasks.regularization import RegularizationTask

__all__ = [
    "CollisionTask",
    "ComPolygonTask",
    "ComTask",
    "FrameTask",
    "JointLimitTask",
    "ManipulabilityTask",
    "PostureTask",
    "RegularizationTask",
    "Task",
    "support_polygon",
]
