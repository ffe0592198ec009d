"""The independent collision check of the tests: coal's exact distances between the Panda's
real collision meshes (placed by Pinocchio) and the obstacles of a scene."""

from __future__ import annotations

from functools import cache

import coal
import numpy as np
import pinocchio as pin
from robots import ROBOTS_DIR

PANDA = ROBOTS_DIR / "panda_description/urdf/panda.urdf"


@cache
def _panda() -> tuple[object, object]:
    model = pin.buildModelFromUrdf(str(PANDA))
    geom = pin.buildGeomFromUrdf(
        model, str(PANDA), pin.GeometryType.COLLISION, package_dirs=[str(ROBOTS_DIR.parents[1])]
    )
    return model, geom


def _shape(ob: dict) -> tuple[object, object]:
    """A scene obstacle as a coal shape and its placement."""
    tf = coal.Transform3s()
    kind = ob["type"]
    if kind == "sphere":
        tf.setTranslation(np.array(ob["center"], dtype=float))
        return coal.Sphere(float(ob["radius"])), tf
    if kind == "box":
        tf.setTranslation(np.array(ob["center"], dtype=float))
        if "rotation" in ob:
            tf.setRotation(np.array(ob["rotation"], dtype=float))
        return coal.Box(*np.asarray(ob["size"], dtype=float)), tf
    if kind == "halfspace":
        return coal.Halfspace(np.array(ob["normal"], dtype=float), float(ob["offset"])), tf
    raise ValueError(f"no coal shape for {kind}")


def panda_clearance(q: np.ndarray, obstacles: list[dict]) -> float:
    """The smallest exact distance [m] from the Panda's collision meshes at q (7 arm joints,
    or 8 with the finger opening) to the obstacles (negative: penetration)."""
    model, geom = _panda()
    data, gdata = model.createData(), pin.GeometryData(geom)
    qp = pin.neutral(model)
    qp[:7] = q[:7]
    if len(q) > 7:
        qp[7] = qp[8] = q[7]
    pin.updateGeometryPlacements(model, data, geom, gdata, qp)
    shapes = [_shape(ob) for ob in obstacles]
    best = np.inf
    for i, g in enumerate(geom.geometryObjects):
        place = gdata.oMg[i]
        tf = coal.Transform3s(place.rotation, place.translation)
        for shape, at in shapes:
            res = coal.DistanceResult()
            best = min(best, coal.distance(g.geometry, tf, shape, at, coal.DistanceRequest(), res))
    return float(best)
