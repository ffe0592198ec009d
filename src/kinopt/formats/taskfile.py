"""Task files: a robot, a start and a stack of tasks in TOML, for ``kinopt solve``.

::

    urdf = "talos_reduced.urdf"          # relative to this file; or robot = "talos" (a name
    floating_base = true                 #   of kinopt.robots: its URDF and SRDF)
    srdf = "talos.srdf"                  # optional: q0 = an SRDF group_state by name
    q0 = "half_sitting"                  # or a list of nq numbers; default: neutral

    [options]                            # those of kinopt.solve_tasks
    tol = 1e-6

    [[levels]]                           # highest priority first
    [[levels.tasks]]
    type = "frame"                       # frame, posture, limits, manipulability, com,
    frame = "left_sole_link"             #   com_polygon, regularization
    hold = true                          # target: the frame's pose at q0
    [[levels.tasks]]
    type = "com_polygon"
    soles = { left_sole_link = [[0.1, 0.05, 0], [0.1, -0.05, 0], [-0.1, 0.05, 0]] }

    [[levels]]
    [[levels.tasks]]
    type = "frame"
    frame = "gripper_left_base_link"
    position = [0.3, 0.3, 1.0]           # and wxyz = [w, x, y, z] or rotation = 3x3;
    mode = "pose"                        #   rotation left out: the one at q0

Each task table takes the keyword arguments of its class (``weight``, ``name``, ``joints``,
``relative_to``, ``axes``, ``margin``, ``base``, ``rows``); ``reference = "q0"`` sets a
posture's reference to q0. Errors name the table (``levels[1].tasks[0]``) and the key.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from kinopt._validate import FloatArray, as_vector, read_text
from kinopt.errors import KinoptError
from kinopt.models.robot import Robot
from kinopt.pose import pose
from kinopt.tasks import (
    ComPolygonTask,
    ComTask,
    FrameTask,
    JointLimitTask,
    ManipulabilityTask,
    PostureTask,
    RegularizationTask,
    Task,
    support_polygon,
)

__all__ = ["TaskFile", "load_task_file"]

_TOP_KEYS = {"robot", "urdf", "floating_base", "srdf", "q0", "options", "levels"}


@dataclass
class TaskFile:
    """A loaded task file: the robot, the start, the stack and the solve options (and where
    the robot's URDF and SRDF files are)."""

    robot: Robot
    q0: FloatArray
    levels: list[list[Task]]
    options: dict[str, Any]
    urdf: Path | None = None
    srdf: Path | None = None


def _take(table: dict[str, Any], key: str, where: str) -> Any:
    if key not in table:
        raise KinoptError(f"{where}: missing key {key!r}")
    return table.pop(key)


def _frame_task(robot: Robot, q0: FloatArray, t: dict[str, Any], where: str) -> FrameTask:
    frame = _take(t, "frame", where)
    robot.frame_index(frame)
    mode = t.pop("mode", "pose")
    relative_to = t.get("relative_to")
    current = robot.frame_pose(q0, frame)
    if relative_to is not None:
        current = np.linalg.inv(robot.frame_pose(q0, relative_to)) @ current
    if t.pop("hold", False):
        target = current
    else:
        position = t.pop("position", None)
        wxyz, rotation = t.pop("wxyz", None), t.pop("rotation", None)
        p = current[:3, 3] if position is None else as_vector(position, f"{where}.position", 3)
        if wxyz is None and rotation is None:
            rotation = current[:3, :3]
        target = pose(p, wxyz=wxyz, rotation=rotation)
    return FrameTask(frame, target, mode=mode, **t)


def _task(robot: Robot, q0: FloatArray, table: Any, where: str) -> Task:
    if not isinstance(table, dict):
        raise KinoptError(f"{where} must be a table")
    t = dict(table)
    kind = _take(t, "type", where)
    try:
        if kind == "frame":
            return _frame_task(robot, q0, t, where)
        if kind == "posture":
            ref = t.pop("reference", "q0")
            return PostureTask(q0 if ref == "q0" else ref, **t)
        if kind == "limits":
            return JointLimitTask(**t)
        if kind == "manipulability":
            return ManipulabilityTask(_take(t, "frame", where), **t)
        if kind == "com":
            target = t.pop("target", None)
            return ComTask(robot.com(q0) if target is None else target, **t)
        if kind == "com_polygon":
            if "soles" in t:
                polygon = support_polygon(robot, q0, t.pop("soles"))
            else:
                polygon = _take(t, "polygon", where)
            return ComPolygonTask(polygon, **t)
        if kind == "regularization":
            return RegularizationTask(**t)
    except TypeError as exc:  # an unknown keyword argument
        raise KinoptError(f"{where}: {exc}") from None
    raise KinoptError(
        f"{where}.type must be frame, posture, limits, manipulability, com, com_polygon or "
        f"regularization, got {kind!r}"
    )


def load_task_file(path: str | Path) -> TaskFile:
    """Read a task file (see the module text); errors are KinoptError naming the key."""
    path = Path(path)
    text = read_text(path, "task file")
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise KinoptError(f"task file {str(path)!r} is not valid TOML: {exc}") from None
    unknown = sorted(set(data) - _TOP_KEYS)
    if unknown:
        raise KinoptError(f"task file: unknown keys {unknown}; allowed: {sorted(_TOP_KEYS)}")
    urdf, srdf = _robot_files(data, path)
    robot = Robot.from_urdf(urdf, floating_base=bool(data.get("floating_base", False)))
    q0_spec = data.get("q0")
    if isinstance(q0_spec, str):
        if srdf is None:
            raise KinoptError(f"q0 = {q0_spec!r} names an SRDF state: give srdf = <file>")
        q0 = robot.srdf_configuration(srdf, q0_spec)
    elif q0_spec is None:
        q0 = robot.neutral()
    else:
        q0 = robot.check_q(q0_spec, "q0")
    levels_spec = data.get("levels")
    if not isinstance(levels_spec, list) or not levels_spec:
        raise KinoptError("task file: [[levels]] must hold at least one level")
    levels = []
    for k, level in enumerate(levels_spec):
        tasks = level.get("tasks") if isinstance(level, dict) else None
        if not isinstance(tasks, list) or not tasks:
            raise KinoptError(f"levels[{k}] must hold at least one [[levels.tasks]] table")
        levels.append([_task(robot, q0, t, f"levels[{k}].tasks[{i}]") for i, t in enumerate(tasks)])
    options = data.get("options", {})
    if not isinstance(options, dict):
        raise KinoptError("task file: [options] must be a table")
    return TaskFile(robot, q0, levels, dict(options), urdf, srdf)


def _robot_files(data: dict[str, Any], path: Path) -> tuple[Path, Path | None]:
    """(URDF, SRDF or None) of a task file: ``urdf`` / ``srdf`` relative to the file, or
    ``robot``, a name of :mod:`kinopt.robots` (its SRDF where it has one, unless ``srdf``
    names another)."""
    from kinopt import robots

    if ("robot" in data) == ("urdf" in data):
        raise KinoptError("task file: give robot = <name> (kinopt.robots) or urdf = <file>, "
                          "one of the two")  # fmt: skip
    srdf = path.parent / str(data["srdf"]) if "srdf" in data else None
    if "urdf" in data:
        return path.parent / str(data["urdf"]), srdf
    name = str(data["robot"])
    urdf = robots.path(name)  # (an unknown name: KinoptError listing the known ones)
    if srdf is None and robots.ROBOTS[name].srdf:
        srdf = robots.srdf(name)
    return urdf, srdf
