"""MoveIt planning scenes as :class:`~kinopt.collision.scene.Scene` obstacles.

A MoveIt planning scene (``moveit_msgs/PlanningScene`` written as YAML, the form in which
MotionBenchMaker and MoveIt users keep their scenes) holds collision objects under
``world.collision_objects``; each has an ``id``, optional ``pose`` (the object's pose in the
planning frame: its primitives' poses are relative to it) and lists ``primitives`` (a
``type`` and ``dimensions``, as ``shape_msgs/SolidPrimitive``) with one ``primitive_poses``
entry each: a ``position`` [m] and an ``orientation`` quaternion (x, y, z, w). The primitives
become obstacles:

- ``box``: dimensions (x, y, z) [m], the full side lengths;
- ``sphere``: (radius,);
- ``cylinder``: (height, radius), its axis the pose's z.

Meshes (``shape_msgs/Mesh``: ``vertices`` as x, y, z and ``triangles`` as
``vertex_indices``, one ``mesh_poses`` entry each) become mesh obstacles.

Each obstacle keeps its object's ``id`` as ``name``. Objects are assumed to be given in the
robot's base frame (MBM's ``world`` frame is the Panda's ``panda_link0``). A file may also be a
bare list of collision objects, or one object. Cones are refused by name.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from scipy.spatial.transform import Rotation

from kinopt._validate import FloatArray, as_vector, read_yaml
from kinopt.errors import KinoptError

__all__ = ["moveit_obstacles", "read_motion_request", "read_moveit_scene"]


def read_moveit_scene(path: str | Path) -> list[dict[str, Any]]:
    """The obstacles of the MoveIt planning-scene YAML file ``path`` (module text)."""
    data = read_yaml(path, "MoveIt scene")
    return moveit_obstacles(data, where=f"MoveIt scene {Path(path).name!r}")


def moveit_obstacles(data: Any, *, where: str = "MoveIt scene") -> list[dict[str, Any]]:
    """The obstacles of a parsed planning scene, a list of collision objects or one object."""
    if isinstance(data, dict) and "world" in data:
        world = data["world"] or {}
        objects = world.get("collision_objects", []) if isinstance(world, dict) else None
    elif isinstance(data, dict) and ("primitives" in data or "meshes" in data):
        objects = [data]
    else:
        objects = data
    if not isinstance(objects, list):
        raise KinoptError(
            f"{where} must be a planning scene with world.collision_objects, a list of "
            f"collision objects or one object; got {type(data).__name__}"
        )
    out: list[dict[str, Any]] = []
    for i, obj in enumerate(objects):
        out.extend(_object_obstacles(obj, f"{where}, collision object {i}"))
    return out


def _pose(pose: Any, where: str) -> tuple[FloatArray, FloatArray]:
    """(rotation (3, 3), position (3,)) of a ``geometry_msgs/Pose`` dict."""
    if not isinstance(pose, dict):
        raise KinoptError(f"{where} must be a pose {{position: [x, y, z], orientation: "
                          "[x, y, z, w]}}")  # fmt: skip
    position = as_vector(pose.get("position", [0.0, 0.0, 0.0]), f"{where}.position", 3)
    quat = as_vector(pose.get("orientation", [0.0, 0.0, 0.0, 1.0]), f"{where}.orientation", 4)
    norm = float(np.linalg.norm(quat))
    if not norm > 1e-9:
        raise KinoptError(f"{where}.orientation must be a non-zero quaternion (x, y, z, w)")
    return Rotation.from_quat(quat / norm).as_matrix(), position


def _object_obstacles(obj: Any, where: str) -> list[dict[str, Any]]:
    """The obstacles of one ``moveit_msgs/CollisionObject`` dict."""
    if not isinstance(obj, dict):
        raise KinoptError(f"{where} must be a dict with 'primitives' and 'primitive_poses'")
    name = str(obj.get("id", ""))
    if name:
        where = f"{where} ({name!r})"
    prims, poses = obj.get("primitives") or [], obj.get("primitive_poses") or []
    if not isinstance(prims, list) or not isinstance(poses, list) or len(prims) != len(poses):
        raise KinoptError(f"{where} needs one primitive_poses entry per primitive, got "
                          f"{len(poses) if isinstance(poses, list) else poses!r} for "
                          f"{len(prims) if isinstance(prims, list) else prims!r}")  # fmt: skip
    base_rot, base_pos = _pose(obj["pose"], f"{where}.pose") if "pose" in obj else (
        np.eye(3), np.zeros(3))  # fmt: skip
    out = []
    for k, (prim, pose) in enumerate(zip(prims, poses, strict=True)):
        at = f"{where}.primitives[{k}]"
        if not isinstance(prim, dict) or "type" not in prim:
            raise KinoptError(f"{at} must be a dict with 'type' and 'dimensions'")
        rot, pos = _pose(pose, f"{where}.primitive_poses[{k}]")
        rot, pos = base_rot @ rot, base_rot @ pos + base_pos
        kind = str(prim["type"]).lower()
        try:
            dims = np.atleast_1d(np.asarray(prim.get("dimensions", []), dtype=np.float64))
        except (TypeError, ValueError):
            dims = np.full(1, np.nan)
        need = {"box": 3, "sphere": 1, "cylinder": 2}.get(kind)
        if need is None:
            raise KinoptError(f"{at}.type must be box, sphere or cylinder, got {prim['type']!r}")
        if dims.shape != (need,) or not (np.isfinite(dims).all() and (dims > 0).all()):
            raise KinoptError(f"{at} ({kind}) needs {need} positive dimensions, got "
                              f"{prim.get('dimensions')!r}")  # fmt: skip
        ob: dict[str, Any] = {"type": kind, "center": pos.tolist(), "name": name}
        if kind == "box":
            ob |= {"size": dims.tolist(), "rotation": rot.tolist()}
        elif kind == "sphere":
            ob |= {"radius": float(dims[0])}
        else:  # (height, radius), as shape_msgs/SolidPrimitive orders them
            ob |= {"length": float(dims[0]), "radius": float(dims[1]), "rotation": rot.tolist()}
        out.append(ob)
    meshes, mesh_poses = obj.get("meshes") or [], obj.get("mesh_poses") or []
    if not isinstance(meshes, list) or not isinstance(mesh_poses, list) or (
            len(meshes) != len(mesh_poses)):  # fmt: skip
        raise KinoptError(f"{where} needs one mesh_poses entry per mesh")
    for k, (mesh, pose) in enumerate(zip(meshes, mesh_poses, strict=True)):
        at = f"{where}.meshes[{k}]"
        rot, pos = _pose(pose, f"{where}.mesh_poses[{k}]")
        rot, pos = base_rot @ rot, base_rot @ pos + base_pos
        try:
            vertices = [[float(v["x"]), float(v["y"]), float(v["z"])] if isinstance(v, dict)
                        else [float(c) for c in v] for v in mesh["vertices"]]  # fmt: skip
            faces = [list(t["vertex_indices"]) if isinstance(t, dict) else list(t)
                     for t in mesh["triangles"]]  # fmt: skip
        except (KeyError, TypeError, ValueError):
            raise KinoptError(f"{at} must be a shape_msgs/Mesh: vertices (x, y, z) and "
                              "triangles (vertex_indices)") from None  # fmt: skip
        out.append({"type": "mesh", "vertices": vertices, "faces": faces,
                    "center": pos.tolist(), "rotation": rot.tolist(), "name": name})  # fmt: skip
    return out


def read_motion_request(path: str | Path, joint_names: Any) -> tuple[FloatArray, FloatArray]:
    """(start, goal) joint positions [rad or m], ordered as ``joint_names``, of a MoveIt motion
    request YAML (``moveit_msgs/MotionPlanRequest``, MBM's ``requestNNNN.yaml``): the start from
    ``start_state.joint_state`` (name and position lists), the goal from the first goal's
    ``joint_constraints`` (joint_name, position). Joints the request names that are not in
    ``joint_names`` (fixed fingers) are ignored; a joint of ``joint_names`` it lacks is refused."""
    where = f"motion request {Path(path).name!r}"
    data = read_yaml(path, "motion request")
    try:
        state = data["start_state"]["joint_state"]
        start_of = dict(zip(state["name"], state["position"], strict=True))
        goal_of = {c["joint_name"]: c["position"]
                   for c in data["goal_constraints"][0]["joint_constraints"]}  # fmt: skip
    except (KeyError, TypeError, IndexError, ValueError) as exc:
        raise KinoptError(f"{where} needs start_state.joint_state (name, position) and "
                          f"goal_constraints[0].joint_constraints; {exc!r}") from None  # fmt: skip
    names = list(joint_names)
    out = []
    for label, table in (("start", start_of), ("goal", goal_of)):
        missing = [n for n in names if n not in table]
        if missing:
            raise KinoptError(f"{where}: its {label} gives no position for {missing}")
        out.append(as_vector([table[n] for n in names], f"{label} of {where}", len(names)))
    return out[0], out[1]
