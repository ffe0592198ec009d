r"""Swept collision checks: is the straight joint-space segment from q_a to q_b free?

Along :math:`q(t) = q_a + t\,\Delta q`, a point of planar link i moves at most

.. math:: \delta_i = \sum_{j \le i} |\Delta q_j| \sum_{l=j}^{i} \ell_l

(joint j turns it about a point at most :math:`\sum_{l=j}^{i} \ell_l` away), so each distance
d of link i (to an obstacle; to another link b, with :math:`\delta_i + \delta_b`) changes by
at most that much over the segment, and

.. math:: d(t) \ge \max(d(0) - t\,\delta,\; d(1) - (1 - t)\,\delta) \ge
    \tfrac12\,(d(0) + d(1) - \delta).

A segment whose every link and pair has :math:`d(0) + d(1) \ge \delta` is proven collision-free
(distance >= 0 everywhere on it); otherwise it is split at its middle, whose distances are
computed (a colliding middle disproves it), down to ``depth`` halvings; a segment still not
proven then is reported unproven (treated as colliding), never guessed free. This is the
bound behind conservative advancement (Mirtich 1996; Schwarzer, Saha and Latombe 2005).
"""

from __future__ import annotations

import numpy as np

from kinopt._validate import FloatArray
from kinopt.collision.bodies import PlanarBodies
from kinopt.collision.scene import Scene

__all__ = ["planar_displacement", "segment_clear"]


def planar_displacement(bodies: PlanarBodies, dq: FloatArray) -> FloatArray:
    """(n,) delta_i: the farthest any point of each link moves along the segment dq [m]."""
    lengths = bodies.arm.lengths
    n = lengths.shape[0]
    out = np.zeros(n)
    for i in range(n):
        for j in range(i + 1):
            out[i] += abs(dq[j]) * lengths[j : i + 1].sum()
    return out


def _bounds(bodies: PlanarBodies, dq: FloatArray, names: list[str]) -> FloatArray:
    """The displacement bound of each clearance entry (a link, or a pair's two links)."""
    delta = planar_displacement(bodies, dq)
    out = np.empty(len(names))
    for k, name in enumerate(names):
        out[k] = sum(delta[int(part[4:])] for part in name.split("|"))
    return out


def segment_clear(
    bodies: PlanarBodies,
    scene: Scene,
    qa: FloatArray,
    qb: FloatArray,
    *,
    self_collision: bool = True,
    depth: int = 12,
) -> bool:
    """True if the segment qa -> qb is proven collision-free (see the module text)."""
    da = bodies.clearances(qa, scene, self_collision)
    db = bodies.clearances(qb, scene, self_collision)
    if not da:
        return True
    names = list(da)
    return _prove(bodies, scene, np.asarray(qa, float), np.asarray(qb, float),
                  np.array([da[k] for k in names]), np.array([db[k] for k in names]), names,
                  self_collision, depth)  # fmt: skip


def _prove(
    bodies: PlanarBodies, scene: Scene, qa: FloatArray, qb: FloatArray, da: FloatArray,
    db: FloatArray, names: list[str], self_collision: bool, depth: int,
) -> bool:  # fmt: skip
    if da.min() < 0.0 or db.min() < 0.0:
        return False
    if (da + db >= _bounds(bodies, qb - qa, names)).all():
        return True
    if depth == 0:
        return False
    mid = 0.5 * (qa + qb)
    dm_dict = bodies.clearances(mid, scene, self_collision)
    dm = np.array([dm_dict[k] for k in names])
    return _prove(bodies, scene, qa, mid, da, dm, names, self_collision, depth - 1) and _prove(
        bodies, scene, mid, qb, dm, db, names, self_collision, depth - 1
    )
