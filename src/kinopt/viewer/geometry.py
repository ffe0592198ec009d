"""What the viewer draws: each link's triangle meshes in its own frame, and the link poses of
a configuration.

- A **planar arm**: link k a capsule of radius ``LINK_RADIUS`` along its own x axis from
  joint k to joint k + 1 (length l_k), posed at joint k rotated by q_1 + ... + q_k about z.
- A **whole robot** (:class:`~kinopt.Robot`, with its floating base): the same meshes,
  posed by the robot's own q.
- A **serial chain from a URDF**: every link of the URDF tree with its visual geometry
  (meshes through trimesh, Collada ``.dae`` with pycollada; boxes, cylinders, spheres), the
  visual's origin and scale applied, posed by :class:`~kinopt.Robot`'s forward kinematics
  with the chain's joints set and every other joint at its neutral value. A link whose
  visual mesh cannot be read falls back to its collision geometry (said in ``notes``).

Meshes travel to the page as binary: uint32 vertex and triangle counts, float32 positions
(x y z per vertex, in the link frame [m]), uint32 triangle indices (vertices merged).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from kinopt._validate import FloatArray
from kinopt.errors import KinoptError
from kinopt.models.planar import PlanarArm
from kinopt.models.robot import Robot
from kinopt.models.serial import SerialChain

__all__ = ["Drawing", "LinkMesh", "drawing_of", "obstacle_meshes"]

# The radius of a planar arm's links as drawn [a fraction of its reach].
LINK_RADIUS = 0.025
# A URDF visual without a material colour.
DEFAULT_COLOR = (0.82, 0.82, 0.85)
# Obstacles, as drawn.
OBSTACLE_COLOR = (0.85, 0.55, 0.2)
OBSTACLE_OPACITY = 0.6


@dataclass
class LinkMesh:
    """One triangle mesh in its link's frame: vertices (V, 3) [m], faces (F, 3), an RGB
    colour in [0, 1] and an opacity."""

    vertices: FloatArray
    faces: np.ndarray
    color: tuple[float, float, float] = DEFAULT_COLOR
    opacity: float = 1.0

    def to_bytes(self) -> bytes:
        """The binary form of the module text."""
        head = np.array([self.vertices.shape[0], self.faces.shape[0]], dtype=np.uint32)
        return (head.tobytes() + self.vertices.astype(np.float32).tobytes()
                + self.faces.astype(np.uint32).tobytes())  # fmt: skip


@dataclass
class Drawing:
    """The links to draw (names, meshes) and how to pose them: ``poses(q)`` -> (L, 4, 4)
    world poses, one per link; ``base``: the model's base frame in the world."""

    names: list[str]
    meshes: list[list[LinkMesh]]
    poses: Any
    base: FloatArray = field(default_factory=lambda: np.eye(4))
    notes: list[str] = field(default_factory=list)


def drawing_of(model: Any) -> Drawing:
    """The :class:`Drawing` of a planar arm, of a serial chain loaded from a URDF, or of a
    whole :class:`~kinopt.Robot` loaded from a URDF (posed by its own q)."""
    if isinstance(model, PlanarArm):
        return _planar_drawing(model)
    if isinstance(model, SerialChain | Robot):
        if model.urdf is None:
            raise KinoptError(
                f"the viewer draws a {type(model).__name__} loaded from a URDF file (from_urdf)"
            )
        return _urdf_drawing(model)
    raise KinoptError(
        f"model must be a PlanarArm, a SerialChain or a Robot, got {type(model).__name__}"
    )


def _planar_drawing(arm: PlanarArm) -> Drawing:
    import trimesh

    radius = LINK_RADIUS * max(arm.reach, 1e-3)
    meshes = []
    for length in arm.lengths:
        ends = np.array([[0.0, 0.0, 0.0], [float(length), 0.0, 0.0]])
        body = trimesh.creation.cylinder(radius, segment=ends)
        joint = trimesh.creation.icosphere(2, 1.6 * radius)
        meshes.append([
            LinkMesh(np.asarray(body.vertices), np.asarray(body.faces), (0.25, 0.45, 0.75)),
            LinkMesh(np.asarray(joint.vertices), np.asarray(joint.faces), (0.2, 0.2, 0.2)),
        ])  # fmt: skip

    def poses(q: Any) -> FloatArray:
        qv = arm.check_q(q)
        pts = arm.joint_positions(qv)
        phi = np.cumsum(qv)
        out = np.tile(np.eye(4), (arm.n, 1, 1))
        out[:, 0, 0] = out[:, 1, 1] = np.cos(phi)
        out[:, 1, 0] = np.sin(phi)
        out[:, 0, 1] = -np.sin(phi)
        out[:, :2, 3] = pts[:-1]
        return out

    return Drawing([f"link{k}" for k in range(arm.n)], meshes, poses)


def _urdf_drawing(model: SerialChain | Robot) -> Drawing:
    from kinopt.models.urdf import load_urdf

    assert model.urdf is not None
    path = Path(model.urdf)
    whole = isinstance(model, Robot)
    robot = model if isinstance(model, Robot) else Robot.from_urdf(path)
    urdf = load_urdf(path).robot
    notes: list[str] = []
    names, meshes = [], []
    for link in urdf.links:
        parts = []
        for visual in link.visuals:
            parts += _geometry(visual, path.parent, notes, link.name)
        if link.visuals and not parts:
            for collision in link.collisions:  # (no visual readable)
                parts += _geometry(collision, path.parent, notes, link.name)
        if parts:
            names.append(link.name)
            meshes.append(parts)
    frames = np.array([robot.frame_index(n) for n in names], dtype=np.int64)
    if whole:
        return Drawing(names, meshes, lambda q: robot.frame_poses(q)[frames], np.eye(4), notes)
    chain = model
    assert isinstance(chain, SerialChain)
    index = {name: i for i, name in enumerate(robot.joint_names)}
    missing = [j for j in chain.joint_names if j not in index]
    if missing:
        raise KinoptError(f"the chain's joints {missing} are not joints of {path.name}")
    columns = np.array([index[j] for j in chain.joint_names], dtype=np.int64)
    neutral = robot.neutral()
    full = neutral.copy()
    full[columns] = chain.default_start()
    base = robot.frame_pose(full, chain.base_link)  # (no chain joint moves it)

    def poses(q: Any) -> FloatArray:
        full = neutral.copy()
        full[columns] = chain.check_q(q)
        return robot.frame_poses(full)[frames]

    return Drawing(names, meshes, poses, base, notes)


def _geometry(element: Any, root: Path, notes: list[str], link: str) -> list[LinkMesh]:
    """The meshes of one URDF visual or collision element, in its link's frame."""
    import trimesh

    from kinopt.collision.model import resolve_mesh_path

    geo = element.geometry
    origin = np.eye(4) if element.origin is None else np.asarray(element.origin, dtype=float)
    if geo.box is not None:
        mesh = trimesh.creation.box(np.asarray(geo.box.size, dtype=float))
    elif geo.cylinder is not None:
        mesh = trimesh.creation.cylinder(float(geo.cylinder.radius), float(geo.cylinder.length))
    elif geo.sphere is not None:
        mesh = trimesh.creation.icosphere(2, float(geo.sphere.radius))
    elif geo.mesh is not None:
        try:
            file = resolve_mesh_path(geo.mesh.filename, root)
            mesh = trimesh.load(file, force="mesh")
        except Exception as exc:  # (a missing file, a format trimesh cannot read)
            notes.append(f"{link}: {geo.mesh.filename} not drawn ({exc})")
            return []
        if geo.mesh.scale is not None:
            mesh.apply_scale(np.asarray(geo.mesh.scale, dtype=float))
    else:
        return []
    mesh.apply_transform(origin)
    color = DEFAULT_COLOR
    material = getattr(element, "material", None)
    if material is not None and material.color is not None:
        color = tuple(float(c) for c in material.color.rgba[:3])  # type: ignore[assignment]
    mesh.merge_vertices(merge_tex=True, merge_norm=True)
    return [LinkMesh(np.asarray(mesh.vertices), np.asarray(mesh.faces), color)]


def obstacle_meshes(scene: Any) -> tuple[list[LinkMesh], list[str]]:
    """A :class:`~kinopt.Scene`'s obstacles as world meshes (spheres, boxes, cylinders,
    capsules, point clouds as spheres), and notes on those not drawn (half-spaces: unbounded)."""
    import trimesh

    meshes, notes = [], []
    for i, ob in enumerate(scene.obstacles):
        kind = ob["type"]
        parts = []
        if kind == "sphere":
            parts = [trimesh.creation.icosphere(2, float(ob["radius"]))]
            parts[0].apply_translation(np.asarray(ob["center"], dtype=float))
        elif kind == "points":
            for p in np.asarray(ob["points"], dtype=float):
                parts.append(trimesh.creation.icosphere(1, float(ob["radius"])))
                parts[-1].apply_translation(p)
        elif kind == "box":
            t = np.eye(4)
            t[:3, :3] = np.asarray(ob.get("rotation", np.eye(3)), dtype=float)
            t[:3, 3] = np.asarray(ob["center"], dtype=float)
            parts = [trimesh.creation.box(np.asarray(ob["size"], dtype=float), transform=t)]
        elif kind == "cylinder":
            t = np.eye(4)
            t[:3, :3] = np.asarray(ob.get("rotation", np.eye(3)), dtype=float)
            t[:3, 3] = np.asarray(ob["center"], dtype=float)
            parts = [trimesh.creation.cylinder(float(ob["radius"]), float(ob["length"]),
                                               transform=t)]  # fmt: skip
        elif kind == "capsule":
            a, b = np.asarray(ob["a"], dtype=float), np.asarray(ob["b"], dtype=float)
            r = float(ob["radius"])
            parts = [trimesh.creation.cylinder(r, segment=np.array([a, b]))]
            for end in (a, b):
                parts.append(trimesh.creation.icosphere(2, r))
                parts[-1].apply_translation(end)
        else:
            notes.append(f"obstacles[{i}] ({kind}) not drawn")
        for m in parts:
            meshes.append(LinkMesh(np.asarray(m.vertices), np.asarray(m.faces), OBSTACLE_COLOR,
                                   OBSTACLE_OPACITY))  # fmt: skip
    return meshes, notes
