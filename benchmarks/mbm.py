"""MotionBenchMaker's Panda problems (VAMP's copy) for the benchmarks: the problems, the
robot, and coal's exact distances from the robot's collision meshes to a scene."""

from __future__ import annotations

import tarfile
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import coal
import numpy as np
import pinocchio as pin

from kinopt.collision.moveit import read_motion_request, read_moveit_scene

Problem = tuple[str, str, list[dict[str, Any]], np.ndarray, np.ndarray]


def problems(folder: Path, joint_names: Any, per_family: int | None = None
             ) -> Iterator[Problem]:  # fmt: skip
    """(family, problem name, obstacles, start, goal) of each problem in problems.tar.bz2
    (or an extracted problems/ folder beside it), the first ``per_family`` of each family."""
    packed = folder / "problems.tar.bz2"
    with tempfile.TemporaryDirectory() as tmp:
        root = folder / "problems"
        if not root.is_dir():
            with tarfile.open(packed) as tar:
                tar.extractall(tmp, filter="data")
            root = Path(tmp, "problems")
        for family in sorted(p for p in root.iterdir() if p.is_dir()):
            scenes = sorted(family.glob("scene*.yaml"))[:per_family]
            for scene_file in scenes:
                request = family / scene_file.name.replace("scene", "request")
                start, goal = read_motion_request(request, joint_names)
                yield (family.name.removesuffix("_panda"), scene_file.stem,
                       read_moveit_scene(scene_file), start, goal)  # fmt: skip


class MeshOracle:
    """Exact distances from the Panda's collision meshes (placed by Pinocchio) to primitive
    obstacles (coal): the judge of every claimed plan."""

    def __init__(self, urdf: Path) -> None:
        self.model = pin.buildModelFromUrdf(str(urdf))
        self.geom = pin.buildGeomFromUrdf(self.model, str(urdf), pin.GeometryType.COLLISION,
                                          package_dirs=[str(urdf.parent)])  # fmt: skip
        self.data, self.gdata = self.model.createData(), pin.GeometryData(self.geom)
        self._shapes: tuple[Any, list[tuple[Any, Any]]] = (None, [])
        for g in self.geom.geometryObjects:
            g.geometry.computeLocalAABB()
        self._bound = [coal.Sphere(g.geometry.aabb_radius) for g in self.geom.geometryObjects]

    def clearance(self, q: np.ndarray, obstacles: list[dict[str, Any]]) -> float:
        """The smallest distance [m] of the meshes at q to the obstacles (< 0: contact)."""
        qp = pin.neutral(self.model)
        qp[: len(q)] = q
        pin.updateGeometryPlacements(self.model, self.data, self.geom, self.gdata, qp)
        if self._shapes[0] is not obstacles:  # (one scene's shapes, built once)
            self._shapes = (obstacles, [self.shape(ob) for ob in obstacles])
        request = coal.DistanceRequest()
        # each mesh's bounding sphere first (a lower bound on its distance); the meshes in
        # the order of their bounds, until a bound reaches the smallest distance found: the
        # exact minimum, without the far pairs' mesh distances
        bounds = []
        for i, g in enumerate(self.geom.geometryObjects):
            place = self.gdata.oMg[i]
            center = coal.Transform3s(np.eye(3), place.act(g.geometry.aabb_center))
            for shape, at in self._shapes[1]:
                low = coal.distance(self._bound[i], center, shape, at, request,
                                    coal.DistanceResult())  # fmt: skip
                bounds.append((low, i, shape, at))
        best = np.inf
        for low, i, shape, at in sorted(bounds, key=lambda b: b[0]):
            if low >= best:
                break
            place = self.gdata.oMg[i]
            tf = coal.Transform3s(place.rotation, place.translation)
            d = coal.distance(self.geom.geometryObjects[i].geometry, tf, shape, at, request,
                              coal.DistanceResult())  # fmt: skip
            best = min(best, d)
        return float(best)

    @staticmethod
    def shape(ob: dict[str, Any]) -> tuple[Any, Any]:
        tf = coal.Transform3s()
        tf.setTranslation(np.asarray(ob["center"], dtype=float))
        if "rotation" in ob:
            tf.setRotation(np.asarray(ob["rotation"], dtype=float))
        if ob["type"] == "sphere":
            return coal.Sphere(float(ob["radius"])), tf
        if ob["type"] == "box":
            return coal.Box(*np.asarray(ob["size"], dtype=float)), tf
        if ob["type"] == "cylinder":
            return coal.Cylinder(float(ob["radius"]), float(ob["length"])), tf
        raise ValueError(ob["type"])
