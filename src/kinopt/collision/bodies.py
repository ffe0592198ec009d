r"""Collision bodies fixed to the frames of an IK model, and the clearance rows that the IK
driver appends to the target residual.

Two kinds of body set:

- :class:`ChainBodies`: spheres fixed to the joint frames of a :class:`~kinopt.SerialChain`
  (from a robot's :class:`~kinopt.collision.CollisionModel`: each link's spheres go to the
  last chain joint above it; links no chain joint moves are static), grouped by link, with
  the model's self-collision link pairs;
- :class:`PlanarBodies`: each link of a :class:`~kinopt.PlanarArm` a capsule of one radius
  (the segment from its joint to the next, in the plane z = 0), pairs of links two or more
  apart checked against each other.

**Clearance rows.** With the margin m and :math:`m' = m + b` (a buffer b = 1e-4 m, so that a
solve accepted with rows below its tolerance is at least m clear), the hinge of a body
element e (a sphere, or a link's closest point) against an obstacle o (or another body) is
:math:`h = \max(0,\, m' - d_{eo}(q))`, and each moving link g (and each checked pair) gives
one row

.. math:: \rho_g = \Big(\sum_{e \in g,\, o} h_{eo}^2\Big)^{1/2}, \qquad
    \nabla \rho_g = -\frac{1}{\rho_g} \sum h_{eo}\, \nabla_x d_{eo}^T J_e(q),

(0 and a zero row where nothing is within m'), so that :math:`\sum_g \rho_g^2 = \sum h^2` is
the squared-hinge penalty of every element. The rows are zero exactly on the configurations
at least m' clear, so an IK solution with every row at zero is an exact solution that is
collision-free; LM drives target rows and clearance rows to zero together, and the driver's
restarts try other starts when they cannot both be. J_e is the Jacobian of the element's
point (a sphere center; for a planar capsule its point closest to the obstacle, whose motion
along the link does not change d to first order).

**Broad phase**, in three levels: each link's spheres lie in one bounding sphere, and in
clusters of at most ``CLUSTER`` neighbouring spheres with their own bounding spheres
(:func:`sphere_clusters`); an obstacle farther than m' from a link's bound is skipped
without visiting its clusters, one farther from a cluster's bound without visiting its
spheres (each test the obstacle's exact distance to the bound's center), so the cost grows
with the number of spheres near an obstacle, not with the scene or the model.

Chain scenes are in the chain's base frame; planar scenes use x, y (obstacles in z = 0:
spheres are circles, capsules are planar segments, half-spaces have n_z = 0; boxes are
refused for planar arms).
"""

from __future__ import annotations

import dataclasses
import weakref
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray, as_vector
from kinopt.collision.model import (
    CollisionModel,
    build_collision_model,
    find_srdf,
    robot_collision_model,
)
from kinopt.collision.pairtable import (
    ALL,
    in_mask,
    no_tables,
    pair_bound,
    pair_cell,
    pair_masks,
    pair_tables,
)
from kinopt.collision.scene import (
    BOX,
    CAPSULE,
    CYLINDER,
    HALFSPACE,
    ROW,
    SPHERE,
    Scene,
    obstacle_bounds,
    obstacle_clear,
    obstacle_distance,
)
from kinopt.errors import KinoptError
from kinopt.models.planar import PlanarArm
from kinopt.models.serial import SerialChain, frame_point, serial_frames, z_to

if TYPE_CHECKING:
    from kinopt.models.robot import Robot

__all__ = [
    "BUFFER",
    "ChainBodies",
    "PlanarBodies",
    "chain_clearance_constraints",
    "chain_clearance_rows",
    "chain_reach",
    "planar_clearance_constraints",
    "planar_clearance_rows",
]

# Extra clearance [m] the rows ask for beyond the margin (see the module text).
BUFFER = 1e-4
# How far past m' [m] the linearized constraints aim, so that a converged step is >= m'.
AIM = 1e-6
# The smooth minimum's terms more than SOFT_CUT k above the nearest (weights below e^-36,
# 2e-16) are skipped (chain_clearance_constraints).
SOFT_CUT = 36.0
_EMPTY_ROWS = np.zeros((0, ROW))
# Spheres per cluster, the broad phase's middle level (module text).
CLUSTER = 8
# ChainBodies.refined: the finer fit of a link whose default spheres overlap an obstacle
# that its meshes clear [m] (protrusion, surface sampling).
REFINE_PROTRUSION = 0.003
REFINE_PAD = 0.001
# Each ChainBodies' refitted versions (ChainBodies.refined), kept while it lives.
_REFINED: weakref.WeakKeyDictionary[ChainBodies, dict[Any, ChainBodies]] = (
    weakref.WeakKeyDictionary()
)


# --- chains: spheres on joint frames -------------------------------------------------------


@kernel(inline="always")
def _far(obounds: FloatArray, o: int, x0: float, x1: float, x2: float, reach: float) -> bool:
    """True if a sphere of radius ``reach`` about x misses obstacle o's bounding sphere (no
    square root: the broad phase's first test)."""
    d0, d1, d2 = x0 - obounds[o, 0], x1 - obounds[o, 1], x2 - obounds[o, 2]
    lim = reach + obounds[o, 3]
    return d0 * d0 + d1 * d1 + d2 * d2 > lim * lim


@kernel(inline="always")
def group_far(
    obstacles: FloatArray, obounds: FloatArray, o: int, b0: float, b1: float, b2: float,
    radius: float, reach: float,
) -> bool:  # fmt: skip
    """True if every point of a group's bounding sphere (center b, ``radius``) is farther
    than ``reach`` from obstacle o: the bounding spheres first, then the obstacle's own
    exact test (:func:`~kinopt.collision.scene.obstacle_clear`)."""
    if _far(obounds, o, b0, b1, b2, radius + reach):
        return True
    return obstacle_clear(obstacles, o, b0, b1, b2, radius + reach)


@kernel(inline="always")
def cluster_far(
    obstacles: FloatArray, obounds: FloatArray, o: int, frames: FloatArray, k: int,
    cbound: FloatArray, c: int, reach: float,
) -> bool:  # fmt: skip
    """:func:`group_far` for cluster c (its bound cbound[c] local to joint frame k)."""
    x0, x1, x2 = frame_point(frames, k, cbound[c])
    return group_far(obstacles, obounds, o, x0, x1, x2, cbound[c, 3], reach)


@kernel(inline="always")
def place_group(frames: FloatArray, gframe: np.ndarray, gspan: np.ndarray, centers: FloatArray,
                grp: int, world: FloatArray, placed: np.ndarray) -> None:  # fmt: skip
    """The world centers of group grp's spheres into world (S, 3), unless placed[grp]
    says they are there already (then it is set): each group placed at most once."""
    if placed[grp]:
        return
    placed[grp] = True
    k = gframe[grp]
    for s in range(gspan[grp, 0], gspan[grp, 1]):
        world[s, 0], world[s, 1], world[s, 2] = frame_point(frames, k, centers[s])


@kernel(inline="always")
def place_masked(frames: FloatArray, gframe: np.ndarray, gspan: np.ndarray,
                 centers: FloatArray, grp: int, mask: np.uint64, world: FloatArray,
                 placed: np.ndarray) -> None:  # fmt: skip
    """:func:`place_group` for a test that visits only the spheres of ``mask``
    (:func:`~kinopt.collision.pairtable.pair_masks`): all of them for ALL (flagged), else
    only the mask's (not flagged: another pair may need others)."""
    if placed[grp]:
        return
    if mask == ALL:
        place_group(frames, gframe, gspan, centers, grp, world, placed)
        return
    k = gframe[grp]
    s0 = gspan[grp, 0]
    for s in range(s0, gspan[grp, 1]):
        if in_mask(mask, s - s0):
            world[s, 0], world[s, 1], world[s, 2] = frame_point(frames, k, centers[s])


@kernel(inline="always")
def chain_point_row(
    frames: FloatArray, types: np.ndarray, k: int, c0: float, c1: float, c2: float,
    w0: float, w1: float, w2: float, scale: float, row: FloatArray,
) -> None:  # fmt: skip
    """row += scale * w^T J_c, J_c the Jacobian of the point c fixed to joint frame k."""
    for j in range(k + 1):
        f = frames[j]
        z0, z1, z2 = f[2], f[5], f[8]
        if types[j] == 1:  # prismatic: the point slides along z_j
            row[j] += scale * (w0 * z0 + w1 * z1 + w2 * z2)
        else:  # revolute: w . (z_j x (c - o_j))
            d0, d1, d2 = c0 - f[9], c1 - f[10], c2 - f[11]
            row[j] += scale * (
                w0 * (z1 * d2 - z2 * d1) + w1 * (z2 * d0 - z0 * d2) + w2 * (z0 * d1 - z1 * d0)
            )


@kernel(inline="always")
def _chain_wrench_row(
    frames: FloatArray, types: np.ndarray, k: int, force: FloatArray, moment: FloatArray,
    row: FloatArray,
) -> None:  # fmt: skip
    """row += sum_s w_s^T J_{c_s} over points c_s fixed to joint frame k, given their sums
    force = sum_s w_s and moment = sum_s c_s x w_s: revolute joint j gets
    z_j . (moment - o_j x force) (= sum_s w_s . (z_j x (c_s - o_j))), prismatic z_j . force."""
    for j in range(k + 1):
        f = frames[j]
        z0, z1, z2 = f[2], f[5], f[8]
        if types[j] == 1:
            row[j] += z0 * force[0] + z1 * force[1] + z2 * force[2]
        else:
            o0, o1, o2 = f[9], f[10], f[11]
            m0 = moment[0] - (o1 * force[2] - o2 * force[1])
            m1 = moment[1] - (o2 * force[0] - o0 * force[2])
            m2 = moment[2] - (o0 * force[1] - o1 * force[0])
            row[j] += z0 * m0 + z1 * m1 + z2 * m2


@kernel(inline="always")
def _add_point(force: FloatArray, moment: FloatArray, c0: float, c1: float, c2: float,
               w0: float, w1: float, w2: float) -> None:  # fmt: skip
    """force += w, moment += c x w (the sums of :func:`_chain_wrench_row`)."""
    force[0] += w0
    force[1] += w1
    force[2] += w2
    moment[0] += c1 * w2 - c2 * w1
    moment[1] += c2 * w0 - c0 * w2
    moment[2] += c0 * w1 - c1 * w0


@kernel
def chain_clearance_rows(
    fk_frames: FloatArray, types: np.ndarray, q: FloatArray, coll: Any, r: FloatArray,
    jac: FloatArray,
) -> float:  # fmt: skip
    """The clearance rows (module text) into r (rows,) and jac (rows, n): one per moving
    group, holding its obstacle hinges and those of the pairs it owns (a pair's second
    group, or its first when the second is static). Returns the smallest distance met
    (>= m' where every element was skipped or clear) [m].

    coll = (row_of (G,) each group's row (-1: static), group_frame (G,), group_span (G, 2),
    moving (M,) groups checked against the scene, pairs (P, 2), centers (S, 3) local,
    radii (S,), bounds (G, 4) local center and radius, obstacles (K, 16), floats (margin,
    m'), obstacle bounds (K, 4), then the clusters (:func:`sphere_clusters`): order (S,)
    sphere indices cluster by cluster, cluster_span (C, 2) into order, cluster_bounds
    (C, 4) local, group_clusters (G, 2), then the pairs' lookup tables
    (:mod:`~kinopt.collision.pairtable`): rows (P, WIDTH), values, masks).
    """
    (row_of, gframe, gspan, moving, pairs, centers, radii, bounds, obstacles, floats,
     obounds) = coll[:11]  # fmt: skip
    order, cspan, cbound, gclus, ptab, pvals = coll[11:17]
    need = floats[1]
    n = q.shape[0]
    frames = np.empty((n, 12))
    serial_frames(fk_frames, types, q, frames)
    acc = np.zeros(r.shape[0])
    jac[:, :] = 0.0
    nearest = np.inf
    # (each row's hinge gradients summed as wrenches, one per joint frame, then mapped
    # to joint space once: O(1) per element instead of O(n))
    force, moment = np.empty(3), np.empty(3)
    force_b, moment_b = np.empty(3), np.empty(3)
    for i in range(moving.shape[0]):
        grp = moving[i]
        row_i = row_of[grp]
        k = gframe[grp]
        b0, b1, b2 = frame_point(frames, k, bounds[grp])
        force[:] = 0.0
        moment[:] = 0.0
        hit = False
        for o in range(obstacles.shape[0]):
            if group_far(obstacles, obounds, o, b0, b1, b2, bounds[grp, 3], need):
                continue
            for c in range(gclus[grp, 0], gclus[grp, 1]):
                if cluster_far(obstacles, obounds, o, frames, k, cbound, c, need):
                    continue
                for at in range(cspan[c, 0], cspan[c, 1]):
                    s = order[at]
                    c0, c1, c2 = frame_point(frames, k, centers[s])
                    if obstacle_clear(obstacles, o, c0, c1, c2, radii[s] + need):
                        continue  # (farther than m': no hinge)
                    d, g0, g1, g2 = obstacle_distance(obstacles, o, c0, c1, c2)
                    d -= radii[s]
                    nearest = min(nearest, d)
                    h = need - d
                    if h > 0.0:
                        acc[row_i] += h * h
                        _add_point(force, moment, c0, c1, c2, -h * g0, -h * g1, -h * g2)
                        hit = True
        if hit:
            _chain_wrench_row(frames, types, k, force, moment, jac[row_i])
    world = np.empty((centers.shape[0], 3))
    placed = np.zeros(gspan.shape[0], dtype=np.bool_)
    pmask = coll[17]
    for t in range(pairs.shape[0]):
        cell = pair_cell(q, ptab, t)
        if cell >= 0 and pvals[cell] > need:
            continue  # (the pair's table: farther than need)
        ma, mb = pair_masks(pmask, cell, need)
        ga, gb = pairs[t, 0], pairs[t, 1]
        row_i = row_of[gb] if row_of[gb] >= 0 else row_of[ga]
        ka, kb = gframe[ga], gframe[gb]
        a0, a1, a2 = frame_point(frames, ka, bounds[ga])
        b0, b1, b2 = frame_point(frames, kb, bounds[gb])
        lim = bounds[ga, 3] + bounds[gb, 3] + need
        if (a0 - b0) ** 2 + (a1 - b1) ** 2 + (a2 - b2) ** 2 > lim * lim:
            continue
        place_masked(frames, gframe, gspan, centers, ga, ma, world, placed)
        place_masked(frames, gframe, gspan, centers, gb, mb, world, placed)
        force[:] = 0.0
        moment[:] = 0.0
        force_b[:] = 0.0
        moment_b[:] = 0.0
        hit = False
        for s in range(gspan[ga, 0], gspan[ga, 1]):
            if not in_mask(ma, s - gspan[ga, 0]):
                continue  # (the pair's table: farther than the masks' reach from group b)
            c0, c1, c2 = world[s, 0], world[s, 1], world[s, 2]
            lim = radii[s] + bounds[gb, 3] + need
            if (c0 - b0) ** 2 + (c1 - b1) ** 2 + (c2 - b2) ** 2 > lim * lim:
                continue  # far from all of group b
            for u in range(gspan[gb, 0], gspan[gb, 1]):
                if not in_mask(mb, u - gspan[gb, 0]):
                    continue
                e0, e1, e2 = world[u, 0], world[u, 1], world[u, 2]
                w0, w1, w2 = c0 - e0, c1 - e1, c2 - e2
                sq = w0 * w0 + w1 * w1 + w2 * w2
                lim = radii[s] + radii[u] + need
                if sq > lim * lim:
                    continue
                norm = np.sqrt(sq)
                d = norm - radii[s] - radii[u]
                nearest = min(nearest, d)
                h = need - d
                if h > 0.0:
                    acc[row_i] += h * h
                    if norm > 0.0:
                        w0, w1, w2 = w0 / norm, w1 / norm, w2 / norm
                    else:
                        w0, w1, w2 = 0.0, 0.0, 1.0
                    _add_point(force, moment, c0, c1, c2, -h * w0, -h * w1, -h * w2)
                    _add_point(force_b, moment_b, e0, e1, e2, h * w0, h * w1, h * w2)
                    hit = True
        if hit:
            _chain_wrench_row(frames, types, ka, force, moment, jac[row_i])
            _chain_wrench_row(frames, types, kb, force_b, moment_b, jac[row_i])
    for row_i in range(r.shape[0]):
        _finish_row(acc[row_i], r, jac, row_i)
    return nearest


@kernel(inline="always")
def clearance_inequalities(count: int, b: FloatArray, a: FloatArray, band: float) -> None:
    r"""The first ``count`` fixed-layout rows (b = min(t, band) - AIM, a; t = d - m' the
    clearance excess [m]) turned, in place, into the constrained solvers' inequalities
    c(q) >= 0 and their gradients: b <- sat(t), a <- -sat'(t) a with

    .. math:: \operatorname{sat}(t) = t \;(t \le 0), \quad t - \frac{t^2}{2 w}
        \;(0 < t < w), \quad \frac{w}{2} \;(t \ge w), \qquad w = \text{band},

    continuously differentiable (the cap min(t, w) has a kink at t = w, where a barrier's
    line search stalls) and equal to t where the constraint is violated or active."""
    for i in range(count):
        t = b[i] + AIM
        if t <= 0.0:
            slope = 1.0
        elif t < band:
            slope = 1.0 - t / band
            t -= 0.5 * t * t / band
        else:
            slope = 0.0
            t = 0.5 * band
        b[i] = t
        for j in range(a.shape[1]):
            a[i, j] = -slope * a[i, j]


@kernel
def chain_clearance_constraints(
    fk_frames: FloatArray, types: np.ndarray, q: FloatArray, coll: Any, band: float,
    fixed: bool, a: FloatArray, b: FloatArray, soft: float = 0.0,
) -> tuple[int, float]:  # fmt: skip
    r"""Linearized clearance constraints a_i dq <= b_i (i.e. d_i + grad d_i dq >= m'), one per
    (moving group, obstacle) and per pair whose closest element lies within m' + band:
    a_i = -grad d_i^T J, b_i = d_i - m' - AIM. Returns (rows written, smallest distance met [m]);
    a needs (M K + P, n) rows (coll as :func:`chain_clearance_rows`).

    ``fixed``: every (group, obstacle) and pair has its own row (group i, obstacle o: row
    i K + o; pair t: row M K + t), and those farther than m' + band read a = 0,
    b = band - AIM: the capped distance min(d, m' + band) - m' - AIM, continuous in q, with
    a fixed row count (the constrained solvers' inequality c = b + AIM >= 0).

    ``soft`` > 0 (a length k [m]): a row's distance is the smooth minimum of its sphere
    (or sphere-pair) distances :math:`d_s`,

    .. math:: d = d_{\min} - k \log \sum_s e^{-(d_s - d_{\min}) / k}, \qquad
        \nabla d = \sum_s w_s \nabla d_s, \quad w_s \propto e^{-(d_s - d_{\min})/k},

    smooth where the hard minimum has a kink (two spheres equally near: an interior point's
    line search stalls on such a kink), never above :math:`d_{\min}` (so d >= m' implies
    the true clearance) and at most k log N below it (N spheres within a few k of the
    nearest; terms beyond ``SOFT_CUT`` k are below rounding and skipped). A row is then
    computed wherever :math:`d_{\min} - k \log N` can reach m' + band, so the capped
    value stays continuous. A pair whose self-collision table bounds it beyond that is
    skipped (:func:`~kinopt.collision.pairtable.pair_bound`: its row reads the cap)."""
    (_row_of, gframe, gspan, moving, pairs, centers, radii, bounds, obstacles, floats,
     obounds) = coll[:11]  # fmt: skip
    ptab, pvals = coll[15], coll[16]
    need = floats[1]
    n = q.shape[0]
    frames = np.empty((n, 12))
    serial_frames(fk_frames, types, q, frames)
    world = np.empty((centers.shape[0], 3))  # every sphere's centre, once
    for grp in range(gframe.shape[0]):
        for s in range(gspan[grp, 0], gspan[grp, 1]):
            world[s, 0], world[s, 1], world[s, 2] = frame_point(frames, gframe[grp], centers[s])
    dist = np.empty(centers.shape[0])  # a group's sphere distances to one obstacle
    grad = np.empty((centers.shape[0], 3))
    force = np.empty(3)
    moment = np.empty(3)
    force_b = np.empty(3)
    moment_b = np.empty(3)
    count = 0
    nearest = np.inf
    n_obs = obstacles.shape[0]
    if fixed:
        for i in range(moving.shape[0] * n_obs + pairs.shape[0]):
            a[i, :] = 0.0
            b[i] = band - AIM
    for i in range(moving.shape[0]):
        grp = moving[i]
        k = gframe[grp]
        b0, b1, b2 = frame_point(frames, k, bounds[grp])
        s0, s1 = gspan[grp, 0], gspan[grp, 1]
        reach = need + band + soft * np.log(max(1, s1 - s0))
        for o in range(obstacles.shape[0]):
            if group_far(obstacles, obounds, o, b0, b1, b2, bounds[grp, 3], reach):
                continue
            best = np.inf
            for s in range(s0, s1):
                d, g0, g1, g2 = obstacle_distance(obstacles, o, world[s, 0], world[s, 1],
                                                  world[s, 2])  # fmt: skip
                dist[s] = d - radii[s]
                grad[s, 0], grad[s, 1], grad[s, 2] = g0, g1, g2
                best = min(best, dist[s])
            nearest = min(nearest, best)
            if best > reach:
                continue
            row = i * n_obs + o if fixed else count
            a[row, :] = 0.0
            force[:] = 0.0
            moment[:] = 0.0
            total = 0.0
            for s in range(s0, s1):
                if soft > 0.0 and dist[s] - best <= SOFT_CUT * soft:
                    w = -np.exp(-(dist[s] - best) / soft)  # -: a = -grad d
                elif soft == 0.0 and dist[s] == best and total == 0.0:
                    w = -1.0
                else:
                    continue
                total -= w
                _add_point(force, moment, world[s, 0], world[s, 1], world[s, 2], w * grad[s, 0],
                           w * grad[s, 1], w * grad[s, 2])  # fmt: skip
            force /= total
            moment /= total
            _chain_wrench_row(frames, types, k, force, moment, a[row])
            value = best - soft * np.log(total) if soft > 0.0 else best
            b[row] = min(value - need, band) - AIM if fixed else value - need - AIM
            count += 1
    for t in range(pairs.shape[0]):
        ga, gb = pairs[t, 0], pairs[t, 1]
        ka, kb = gframe[ga], gframe[gb]
        spheres = (gspan[ga, 1] - gspan[ga, 0]) * (gspan[gb, 1] - gspan[gb, 0])
        reach = need + band + soft * np.log(max(1, spheres))
        if pair_bound(q, ptab, pvals, t) >= reach:
            continue  # (the pair's table: its row reads the cap)
        a0, a1, a2 = frame_point(frames, ka, bounds[ga])
        b0, b1, b2 = frame_point(frames, kb, bounds[gb])
        lim = bounds[ga, 3] + bounds[gb, 3] + reach
        if (a0 - b0) ** 2 + (a1 - b1) ** 2 + (a2 - b2) ** 2 > lim * lim:
            continue
        # pass 1: the nearest sphere pair; pass 2 (soft): every pair within SOFT_CUT k of it
        best = _nearest_pair(world, radii, gspan, ga, gb, b0, b1, b2, bounds[gb, 3], reach)
        nearest = min(nearest, best)
        if best > reach:
            continue
        row = moving.shape[0] * n_obs + t if fixed else count
        a[row, :] = 0.0
        window = SOFT_CUT * soft + 1e-9  # 1e-9: the nearest pair itself despite rounding
        total = 0.0
        force[:] = 0.0
        moment[:] = 0.0
        force_b[:] = 0.0
        moment_b[:] = 0.0
        for s in range(gspan[ga, 0], gspan[ga, 1]):
            c0, c1, c2 = world[s, 0], world[s, 1], world[s, 2]
            lim = radii[s] + bounds[gb, 3] + best + window
            if (c0 - b0) ** 2 + (c1 - b1) ** 2 + (c2 - b2) ** 2 > lim * lim:
                continue
            for u in range(gspan[gb, 0], gspan[gb, 1]):
                e0, e1, e2 = world[u, 0], world[u, 1], world[u, 2]
                sq = (c0 - e0) ** 2 + (c1 - e1) ** 2 + (c2 - e2) ** 2
                lim = radii[s] + radii[u] + best + window
                if sq > lim * lim:
                    continue
                norm = np.sqrt(sq)
                d = norm - radii[s] - radii[u]
                if soft > 0.0:
                    w = np.exp(-(d - best) / soft)
                elif d == best and total == 0.0:
                    w = 1.0
                else:
                    continue
                total += w
                if norm > 0.0:
                    w0, w1, w2 = (c0 - e0) / norm, (c1 - e1) / norm, (c2 - e2) / norm
                else:
                    w0, w1, w2 = 0.0, 0.0, 1.0
                _add_point(force, moment, c0, c1, c2, -w * w0, -w * w1, -w * w2)
                _add_point(force_b, moment_b, e0, e1, e2, w * w0, w * w1, w * w2)
        force /= total
        moment /= total
        force_b /= total
        moment_b /= total
        _chain_wrench_row(frames, types, ka, force, moment, a[row])
        _chain_wrench_row(frames, types, kb, force_b, moment_b, a[row])
        value = best - soft * np.log(total) if soft > 0.0 else best
        b[row] = min(value - need, band) - AIM if fixed else value - need - AIM
        count += 1
    if fixed:
        count = moving.shape[0] * n_obs + pairs.shape[0]
    return count, nearest


@kernel(inline="always")
def _nearest_pair(
    world: FloatArray, radii: FloatArray, gspan: np.ndarray, ga: int, gb: int, b0: float,
    b1: float, b2: float, rb: float, reach: float,
) -> float:  # fmt: skip
    """The smallest sphere-pair distance between groups ga and gb (b, rb: gb's bounding
    sphere), pruning pairs that cannot be nearer than min(best so far, reach)."""
    best = np.inf
    for s in range(gspan[ga, 0], gspan[ga, 1]):
        c0, c1, c2 = world[s, 0], world[s, 1], world[s, 2]
        lim = radii[s] + rb + min(best, reach)
        if (c0 - b0) ** 2 + (c1 - b1) ** 2 + (c2 - b2) ** 2 > lim * lim:
            continue
        for u in range(gspan[gb, 0], gspan[gb, 1]):
            e0, e1, e2 = world[u, 0], world[u, 1], world[u, 2]
            sq = (c0 - e0) ** 2 + (c1 - e1) ** 2 + (c2 - e2) ** 2
            lim = radii[s] + radii[u] + min(best, reach)
            if sq > lim * lim:
                continue
            best = min(best, np.sqrt(sq) - radii[s] - radii[u])
    return best


@kernel(inline="always")
def _finish_row(acc: float, r: FloatArray, jac: FloatArray, row_i: int) -> None:
    """r = sqrt(acc); the accumulated sum_e h_e grad h_e divided by it (the row's gradient)."""
    if acc > 0.0:
        rho = np.sqrt(acc)
        r[row_i] = rho
        for j in range(jac.shape[1]):
            jac[row_i, j] /= rho
    else:
        r[row_i] = 0.0


@kernel
def chain_clear_mask(
    fk_frames: FloatArray, types: np.ndarray, configs: FloatArray, coll: Any, rows: int
) -> np.ndarray:
    """(M,) True where the configuration is at least the margin clear (compiled rows)."""
    out = np.empty(configs.shape[0], dtype=np.bool_)
    r = np.empty(rows)
    jac = np.empty((rows, configs.shape[1]))
    for i in range(configs.shape[0]):
        out[i] = chain_clearance_rows(fk_frames, types, configs[i], coll, r, jac) >= coll[9][0]
    return out


def bounding_sphere(centers: FloatArray, radii: FloatArray) -> FloatArray:
    """(4,) a sphere holding every sphere (centers (k, 3), radii (k,)): its center the middle
    of the centers' bounding box, its radius the farthest reach from there [m]."""
    mid = 0.5 * (centers.min(axis=0) + centers.max(axis=0))
    return np.array([*mid, float((np.linalg.norm(centers - mid, axis=1) + radii).max())])


def sphere_clusters(centers: FloatArray, radii: FloatArray, spans: np.ndarray
                    ) -> tuple[np.ndarray, np.ndarray, FloatArray, np.ndarray]:  # fmt: skip
    """The broad phase's middle level (module text): each group's spheres (its span of
    ``centers`` (S, 3), ``radii`` (S,)) split at the median of their longest extent, again
    and again, until each part holds at most ``CLUSTER``. Returns (order (S,) the sphere
    indices cluster by cluster, cluster spans (C, 2) into order, cluster bounding spheres
    (C, 4), each group's span of clusters (G, 2))."""
    order: list[int] = []
    cspan: list[tuple[int, int]] = []
    cbound: list[FloatArray] = []
    gclus = np.zeros((spans.shape[0], 2), dtype=np.int64)

    def split(idx: np.ndarray) -> None:
        if len(idx) <= CLUSTER:
            cspan.append((len(order), len(order) + len(idx)))
            order.extend(int(i) for i in idx)
            cbound.append(bounding_sphere(centers[idx], radii[idx]))
            return
        axis = int(np.argmax(np.ptp(centers[idx], axis=0)))
        ranked = idx[np.argsort(centers[idx, axis], kind="stable")]
        split(ranked[: len(idx) // 2])
        split(ranked[len(idx) // 2 :])

    for g, (a, b) in enumerate(spans):
        gclus[g, 0] = len(cspan)
        split(np.arange(a, b))
        gclus[g, 1] = len(cspan)
    return (np.array(order, dtype=np.int64), np.array(cspan, dtype=np.int64).reshape(-1, 2),
            np.array(cbound).reshape(-1, 4), gclus)  # fmt: skip


@dataclass(frozen=True, eq=False)
class ChainBodies:
    """Spheres fixed to a chain's joint frames, grouped by link (see the module text).

    Attributes:
        chain: the chain.
        links: group names (robot link names).
        frame: (G,) the joint frame each group is fixed to (-1: the base, static).
        centers: (S, 3) in the URDF joint frame of its group (the frame after the joint's
            motion; the base frame for static groups) [m].
        radii: (S,) [m].
        group: (S,) group index of each sphere, in group order.
        pairs: (P, 2) group indices checked for self-collision (pairs of two static groups
            left out).
        protrusion: worst-case reach of the spheres beyond the geometry [m].
        fitted: (URDF, SRDF) whose meshes the spheres were fitted to (:meth:`for_chain`;
            None otherwise): what :meth:`refined` fits again.
    """

    chain: SerialChain
    links: tuple[str, ...]
    frame: np.ndarray
    centers: FloatArray
    radii: FloatArray
    group: np.ndarray
    pairs: np.ndarray
    protrusion: float
    fitted: tuple[Path, Path | None] | None = None

    @classmethod
    def from_model(
        cls, model: CollisionModel, robot: Robot, chain: SerialChain, q: Any = None
    ) -> ChainBodies:
        """Attach a robot's collision model to one of its chains.

        Each link's spheres go to the deepest chain joint on its path to the root; the
        robot's other joints are held at ``q`` (robot configuration; default: its neutral
        configuration), so e.g. a gripper's fingers ride on the last joint, as at q.
        """
        model.check_robot(robot)
        index = {name: k for k, name in enumerate(chain.joint_names)}
        for name in chain.joint_names:
            if name not in robot.joint_names:
                raise KinoptError(f"chain joint {name!r} is not a joint of the robot")
        qr = robot.neutral() if q is None else robot.check_q(q)
        offset = 7 if robot.floating_base else 0
        qc = np.array([qr[offset + robot.joint_names.index(n)] for n in chain.joint_names])
        poses = robot.frame_poses(qr)
        base = poses[robot.frame_index(chain.base_link)]
        joint_frames = chain.joint_frames(qc)
        links = list(dict.fromkeys(model.links))
        frame = np.empty(len(links), dtype=np.int64)
        centers, radii, group = [], [], []
        for g, link in enumerate(links):
            k = -1
            for f in reversed(robot.path_joints(link)):  # the deepest chain joint above it
                if not robot.is_mimic(f) and robot.joint_of(f) in index:
                    k = index[robot.joint_of(f)]
                    break
            frame[g] = k
            owner = base if k < 0 else base @ joint_frames[k]
            c_link, r_link = model.spheres_of(link)
            world = c_link @ poses[robot.frame_index(link), :3, :3].T
            world += poses[robot.frame_index(link), :3, 3]
            centers.append((world - owner[:3, 3]) @ owner[:3, :3])
            radii.append(r_link)
            group += [g] * len(r_link)
        pos = {link: g for g, link in enumerate(links)}
        pairs = [
            (pos[a], pos[b]) for a, b in model.pairs if frame[pos[a]] >= 0 or frame[pos[b]] >= 0
        ]
        return cls(
            chain, tuple(links), frame, np.vstack(centers), np.concatenate(radii),
            np.array(group, dtype=np.int64), np.array(pairs, dtype=np.int64).reshape(-1, 2),
            model.max_protrusion,
        )  # fmt: skip

    @classmethod
    def for_chain(cls, chain: SerialChain, *, srdf: Any = None) -> ChainBodies:
        """The bodies of a chain read from a URDF file (:attr:`SerialChain.urdf`), from its
        cached collision model (:func:`~kinopt.collision.robot_collision_model`); the SRDF
        defaults to the one beside the URDF (:func:`~kinopt.collision.model.find_srdf`)."""
        from kinopt.models.robot import Robot

        if chain.urdf is None:
            raise KinoptError(
                "this chain was not read from a URDF file, so it has no collision geometry; "
                "give collision=ChainBodies.from_model(model, robot, chain)"
            )
        robot = Robot.from_urdf(chain.urdf)
        srdf = find_srdf(chain.urdf) if srdf is None else srdf
        bodies = cls.from_model(robot_collision_model(chain.urdf, robot, srdf=srdf), robot, chain)
        fitted = (Path(chain.urdf), None if srdf is None else Path(srdf))
        return dataclasses.replace(bodies, fitted=fitted)

    def refined(self, links: Sequence[str], protrusion: float = REFINE_PROTRUSION,
                pad: float = REFINE_PAD) -> ChainBodies:
        """The same bodies with these links' spheres fitted again to their meshes, reaching
        at most ``protrusion`` [m] beyond them (default 3 mm, against the 1 cm of the
        default fit; more spheres, fitted once per machine and kept on disk): where the
        default spheres overlap an obstacle that the meshes clear, e.g. a grasp a few
        millimetres from an object. KinoptError for bodies not fitted to a URDF's meshes
        (``fitted`` None)."""
        if self.fitted is None:
            raise KinoptError(
                "these collision bodies were not fitted to a URDF's meshes "
                "(ChainBodies.for_chain), so they cannot be refitted"
            )
        from kinopt.models.robot import Robot

        urdf, srdf = self.fitted
        chosen = tuple(sorted(links))
        key = (chosen, protrusion, pad)
        done = _REFINED.setdefault(self, {})
        if key in done:
            return done[key]
        robot = Robot.from_urdf(urdf)
        base = robot_collision_model(urdf, robot, srdf=srdf)
        fine = build_collision_model(urdf, robot, protrusion=protrusion, pad=pad,
                                     links=list(chosen))  # fmt: skip
        names: list[str] = []
        centers, radii = [], []
        for link in dict.fromkeys(base.links):  # (the groups in the same order)
            c, r = (fine if link in chosen else base).spheres_of(link)
            names += [link] * len(r)
            centers.append(c)
            radii.append(r)
        model = CollisionModel(names, np.vstack(centers), np.concatenate(radii), base.pairs,
                               {**base.protrusion, **fine.protrusion})  # fmt: skip
        out = dataclasses.replace(ChainBodies.from_model(model, robot, self.chain),
                                  fitted=self.fitted)  # fmt: skip
        done[key] = out
        return out

    @property
    def moving(self) -> np.ndarray:
        """Indices of the groups some chain joint moves (the ones checked against a scene)."""
        return np.flatnonzero(self.frame >= 0)

    def rows(self, scene: Scene, self_collision: bool) -> int:
        """How many clearance rows a solve appends: one per moving link (0 if there is
        nothing to check)."""
        if not len(scene) and not (self_collision and len(self.pairs)):
            return 0
        return len(self.moving)

    def kernel_data(self, scene: Scene, margin: float, self_collision: bool) -> tuple[Any, ...]:
        """The ``coll`` tuple of :func:`chain_clearance_rows`: centers re-expressed in the
        chain's z-aligned joint frames, bounding spheres per group."""
        local, spans, bounds = self._local
        row_of = np.full(len(self.links), -1, dtype=np.int64)
        row_of[self.moving] = np.arange(len(self.moving))
        moving = self.moving if len(scene) else np.zeros(0, dtype=np.int64)
        pairs = self.pairs if self_collision else np.zeros((0, 2), dtype=np.int64)
        return (
            row_of, self.frame, spans, moving.astype(np.int64), np.ascontiguousarray(pairs),
            np.ascontiguousarray(local), self.radii, bounds,
            np.ascontiguousarray(scene.rows) if len(scene) else _EMPTY_ROWS,
            np.array([margin, margin + BUFFER]),
            obstacle_bounds(scene.rows) if len(scene) else np.zeros((0, 4)),
            *self._clusters,
            *(self._pair_tables if self_collision else no_tables()),
        )  # fmt: skip

    @cached_property
    def _local(self) -> tuple[FloatArray, np.ndarray, FloatArray]:
        """The centers in the chain's z-aligned joint frames (S, 3), each group's span of
        them (G, 2) and its bounding sphere (G, 4) there."""
        aligned = [z_to(a) for a in self.chain.kernel_data[1]]
        local = np.array([
            c if self.frame[g] < 0 else aligned[self.frame[g]].T @ c
            for c, g in zip(self.centers, self.group, strict=True)
        ])  # fmt: skip
        spans = np.zeros((len(self.links), 2), dtype=np.int64)
        bounds = np.zeros((len(self.links), 4))
        for g in range(len(self.links)):
            idx = np.flatnonzero(self.group == g)
            spans[g] = idx[0], idx[-1] + 1
            bounds[g] = bounding_sphere(local[idx], self.radii[idx])
        return np.ascontiguousarray(local), spans, bounds

    @cached_property
    def _pair_tables(self) -> tuple[FloatArray, FloatArray, np.ndarray]:
        """The lookup tables of :attr:`pairs` (:mod:`~kinopt.collision.pairtable`)."""
        local, spans, bounds = self._local
        return pair_tables(self.chain.fk_data, self.chain.lower, self.chain.upper, local,
                           self.radii, self.frame, spans, bounds, self.pairs,
                           chain_reach(self))  # fmt: skip

    @cached_property
    def _clusters(self) -> tuple[np.ndarray, np.ndarray, FloatArray, np.ndarray]:
        local, spans, _ = self._local
        return sphere_clusters(local, self.radii, spans)

    def clear_mask(self, configs: FloatArray, coll: tuple[Any, ...], rows: int) -> np.ndarray:
        """(M,) True where a configuration (M, n) is at least the margin clear."""
        frames, types = self.chain.fk_data
        return chain_clear_mask(frames, types, np.ascontiguousarray(configs), coll, rows)

    def world_spheres(self, q: Any) -> FloatArray:
        """(S, 4) sphere centers in the base frame [m] and radii at chain configuration q,
        with NumPy (the independent re-check of the compiled rows)."""
        frames = self.chain.joint_frames(q)
        out = np.empty((self.radii.shape[0], 4))
        for s, g in enumerate(self.group):
            k = self.frame[g]
            t = np.eye(4) if k < 0 else frames[k]
            out[s, :3] = t[:3, :3] @ self.centers[s] + t[:3, 3]
        out[:, 3] = self.radii
        return out

    def closest_points(
        self, q: Any, scene: Scene, self_collision: bool = True
    ) -> tuple[str, float, FloatArray, FloatArray]:
        """(name, distance [m], point on the robot, point on the obstacle or other link) of
        the closest pair at q (the points on the spheres' and obstacle's surfaces)."""
        spheres = self.world_spheres(q)
        best: tuple[str, float, FloatArray, FloatArray] = ("", np.inf, np.zeros(3), np.zeros(3))
        if len(scene):
            d, grad = scene.distances(spheres[:, :3], spheres[:, 3])
            for g in self.moving:
                idx = np.flatnonzero(self.group == g)
                s, o = np.unravel_index(np.argmin(d[idx]), d[idx].shape)
                s = idx[s]
                if d[s, o] < best[1]:
                    c, r, n = spheres[s, :3], spheres[s, 3], grad[s, o]
                    best = (self.links[g], float(d[s, o]), c - r * n, c - (r + d[s, o]) * n)
        if self_collision:
            for a, b in self.pairs:
                sa = np.flatnonzero(self.group == a)
                sb = np.flatnonzero(self.group == b)
                ca, cb = spheres[sa, :3], spheres[sb, :3]
                gap = np.linalg.norm(ca[:, None] - cb[None], axis=2)
                gap -= spheres[sa, 3][:, None] + spheres[sb, 3][None]
                i, j = np.unravel_index(np.argmin(gap), gap.shape)
                if gap[i, j] < best[1]:
                    u = ca[i] - cb[j]
                    u = u / max(float(np.linalg.norm(u)), 1e-300)
                    pa = ca[i] - spheres[sa[i], 3] * u
                    pb = cb[j] + spheres[sb[j], 3] * u
                    best = (f"{self.links[a]}|{self.links[b]}", float(gap[i, j]), pa, pb)
        return best

    def clearances(self, q: Any, scene: Scene, self_collision: bool = True) -> dict[str, float]:
        """Smallest sphere distance [m] of each moving link to the scene (key: the link) and
        of each checked pair (key ``a|b``) at q, with NumPy."""
        spheres = self.world_spheres(q)
        out: dict[str, float] = {}
        if len(scene):
            d, _ = scene.distances(spheres[:, :3], spheres[:, 3])
            for g in self.moving:
                out[self.links[g]] = float(d[self.group == g].min())
        if self_collision:
            for a, b in self.pairs:
                sa, sb = spheres[self.group == a], spheres[self.group == b]
                gap = np.linalg.norm(sa[:, None, :3] - sb[None, :, :3], axis=2)
                gap -= sa[:, None, 3] + sb[None, :, 3]
                out[f"{self.links[a]}|{self.links[b]}"] = float(gap.min())
        return out


# --- planar arms: capsules on the links ----------------------------------------------------


@kernel(inline="always")
def _segment_params(
    p10: float, p11: float, p12: float, d10: float, d11: float, d12: float,
    p20: float, p21: float, p22: float, d20: float, d21: float, d22: float,
) -> tuple[float, float]:  # fmt: skip
    """(s, t) in [0, 1]^2 of the closest points p1 + s d1, p2 + t d2 of two segments
    (Ericson, Real-Time Collision Detection, 5.1.9), in scalars."""
    r0, r1, r2 = p10 - p20, p11 - p21, p12 - p22
    a = d10 * d10 + d11 * d11 + d12 * d12
    e = d20 * d20 + d21 * d21 + d22 * d22
    f = d20 * r0 + d21 * r1 + d22 * r2
    if a <= 1e-300 and e <= 1e-300:
        return 0.0, 0.0
    if a <= 1e-300:
        return 0.0, min(1.0, max(0.0, f / e))
    c = d10 * r0 + d11 * r1 + d12 * r2
    if e <= 1e-300:
        return min(1.0, max(0.0, -c / a)), 0.0
    bb = d10 * d20 + d11 * d21 + d12 * d22
    denom = a * e - bb * bb
    s = min(1.0, max(0.0, (bb * f - c * e) / denom)) if denom > 0.0 else 0.0
    t = (bb * s + f) / e
    if t < 0.0:
        t = 0.0
        s = min(1.0, max(0.0, -c / a))
    elif t > 1.0:
        t = 1.0
        s = min(1.0, max(0.0, (bb - c) / a))
    return s, t


@kernel(inline="always")
def _closest_on_link(
    rows: FloatArray, o: int, joints: FloatArray, i: int
) -> tuple[float, float, float]:
    """The point of link i (joints[i] to joints[i + 1]) nearest the obstacle ``rows[o]``
    (sphere, capsule, half-space)."""
    a0, a1, a2 = joints[i, 0], joints[i, 1], joints[i, 2]
    u0, u1, u2 = joints[i + 1, 0] - a0, joints[i + 1, 1] - a1, joints[i + 1, 2] - a2
    kind = int(rows[o, 0])
    if kind == HALFSPACE:
        # the end lower along the normal: a, or a + u
        s = 0.0 if rows[o, 1] * u0 + rows[o, 2] * u1 + rows[o, 3] * u2 >= 0.0 else 1.0
    elif kind == SPHERE:
        s, _t = _segment_params(
            a0, a1, a2, u0, u1, u2, rows[o, 1], rows[o, 2], rows[o, 3], 0.0, 0.0, 0.0
        )
    else:  # capsule
        s, _t = _segment_params(
            a0, a1, a2, u0, u1, u2, rows[o, 1], rows[o, 2], rows[o, 3],
            rows[o, 4] - rows[o, 1], rows[o, 5] - rows[o, 2], rows[o, 6] - rows[o, 3],
        )  # fmt: skip
    return a0 + s * u0, a1 + s * u1, a2 + s * u2


@kernel(inline="always")
def _planar_joints(lengths: FloatArray, q: FloatArray) -> FloatArray:
    """(n + 1, 3) the base, every joint and the tip (z = 0) [m]."""
    n = q.shape[0]
    joints = np.zeros((n + 1, 3))
    phi = 0.0
    for i in range(n):
        phi += q[i]
        joints[i + 1, 0] = joints[i, 0] + lengths[i] * np.cos(phi)
        joints[i + 1, 1] = joints[i, 1] + lengths[i] * np.sin(phi)
    return joints


@kernel(inline="always")
def _planar_point_row(
    joints: FloatArray, link: int, c0: float, c1: float, w0: float, w1: float, scale: float,
    row: FloatArray,
) -> None:  # fmt: skip
    """row += scale * w^T J_c for a point c on ``link`` (joints j <= link turn it)."""
    for j in range(link + 1):
        row[j] += scale * (-w0 * (c1 - joints[j, 1]) + w1 * (c0 - joints[j, 0]))


@kernel(inline="always")
def _side(p0: float, p1: float, u0: float, u1: float, x0: float, x1: float) -> float:
    """Which side of the line p + t u the point x lies (the sign)."""
    return u0 * (x1 - p1) - u1 * (x0 - p0)


@kernel(inline="always")
def _signed_segments(
    pa0: float, pa1: float, ua0: float, ua1: float, pb0: float, pb1: float, ub0: float,
    ub1: float,
) -> tuple[float, float, float, float, float]:  # fmt: skip
    """(sign, c (2), c' (2)) of the planar segments pa + s ua and pb + t ub: their closest
    points (sign +1), or, where they cross, the endpoint of one nearest the other and its
    nearest point there (sign -1: the distance that undoes the crossing, with a sign)."""
    crossing = (
        _side(pa0, pa1, ua0, ua1, pb0, pb1) * _side(pa0, pa1, ua0, ua1, pb0 + ub0, pb1 + ub1) < 0.0
        and _side(pb0, pb1, ub0, ub1, pa0, pa1) * _side(pb0, pb1, ub0, ub1, pa0 + ua0, pa1 + ua1)
        < 0.0
    )
    if not crossing:
        s, u = _segment_params(pa0, pa1, 0.0, ua0, ua1, 0.0, pb0, pb1, 0.0, ub0, ub1, 0.0)
        return 1.0, pa0 + s * ua0, pa1 + s * ua1, pb0 + u * ub0, pb1 + u * ub1
    best = np.inf
    out = (-1.0, 0.0, 0.0, 0.0, 0.0)
    for which in range(4):
        if which < 2:  # an end of a against segment b
            e0, e1 = pa0 + which * ua0, pa1 + which * ua1
            s, _t = _segment_params(pb0, pb1, 0.0, ub0, ub1, 0.0, e0, e1, 0.0, 0.0, 0.0, 0.0)
            x0, x1 = pb0 + s * ub0, pb1 + s * ub1
        else:
            e0, e1 = pb0 + (which - 2) * ub0, pb1 + (which - 2) * ub1
            s, _t = _segment_params(pa0, pa1, 0.0, ua0, ua1, 0.0, e0, e1, 0.0, 0.0, 0.0, 0.0)
            x0, x1 = pa0 + s * ua0, pa1 + s * ua1
        dist = np.sqrt((e0 - x0) ** 2 + (e1 - x1) ** 2)
        if dist < best:
            best = dist
            out = (-1.0, e0, e1, x0, x1) if which < 2 else (-1.0, x0, x1, e0, e1)
    return out


@kernel(inline="always")
def _link_obstacle(
    joints: FloatArray, i: int, rows: FloatArray, o: int
) -> tuple[float, float, float, float, float]:
    """(signed distance, the link's point (2), the gradient of the distance in it (2)) of
    link i's segment to obstacle o (a capsule crossing the link: signed as in
    :func:`_signed_segments`)."""
    if int(rows[o, 0]) == CAPSULE:
        p0, p1 = joints[i, 0], joints[i, 1]
        u0, u1 = joints[i + 1, 0] - p0, joints[i + 1, 1] - p1
        sign, c0, c1, e0, e1 = _signed_segments(
            p0, p1, u0, u1, rows[o, 1], rows[o, 2], rows[o, 4] - rows[o, 1], rows[o, 5] - rows[o, 2]
        )
        w0, w1 = c0 - e0, c1 - e1
        norm = np.sqrt(w0 * w0 + w1 * w1)
        if norm > 0.0:
            return sign * norm - rows[o, 7], c0, c1, sign * w0 / norm, sign * w1 / norm
        return -rows[o, 7], c0, c1, 1.0, 0.0
    c0, c1, c2 = _closest_on_link(rows, o, joints, i)
    d, g0, g1, _g2 = obstacle_distance(rows, o, c0, c1, c2)
    return d, c0, c1, g0, g1


@kernel(inline="always")
def _pair_far(joints: FloatArray, lengths: FloatArray, a: int, b: int, reach: float) -> bool:
    """True if links a and b are farther apart than ``reach`` (their midpoints' circles)."""
    d0 = 0.5 * (joints[a, 0] + joints[a + 1, 0] - joints[b, 0] - joints[b + 1, 0])
    d1 = 0.5 * (joints[a, 1] + joints[a + 1, 1] - joints[b, 1] - joints[b + 1, 1])
    lim = 0.5 * (lengths[a] + lengths[b]) + reach
    return d0 * d0 + d1 * d1 > lim * lim


@kernel(inline="always")
def _pair_points(joints: FloatArray, a: int, b: int) -> tuple[float, float, float, float, float]:
    """:func:`_signed_segments` of links a and b."""
    pa0, pa1, pb0, pb1 = joints[a, 0], joints[a, 1], joints[b, 0], joints[b, 1]
    return _signed_segments(
        pa0, pa1, joints[a + 1, 0] - pa0, joints[a + 1, 1] - pa1,
        pb0, pb1, joints[b + 1, 0] - pb0, joints[b + 1, 1] - pb1,
    )  # fmt: skip


@kernel
def planar_clearance_rows(
    lengths: FloatArray, q: FloatArray, coll: Any, r: FloatArray, jac: FloatArray
) -> float:
    """Clearance rows of the capsule links (module text) into r, jac; returns the smallest
    distance met [m]: one row per link, holding its obstacle hinges and those of its pairs
    with the links before it. coll = (pairs (P, 2), obstacles (K, 16), floats (margin, m',
    radius, scene rows on)). Self pairs use a signed segment distance: the segments' distance, or,
    where they cross, minus the shortest endpoint-to-segment distance that undoes it."""
    pairs, obstacles, floats, obounds = coll
    need = floats[1]
    radius = floats[2]
    n = q.shape[0]
    joints = _planar_joints(lengths, q)
    nearest = np.inf
    acc = np.zeros(n)
    jac[:, :] = 0.0
    for i in range(n if floats[3] > 0.0 else 0):
        m0, m1 = 0.5 * (joints[i, 0] + joints[i + 1, 0]), 0.5 * (joints[i, 1] + joints[i + 1, 1])
        for o in range(obstacles.shape[0]):
            if _far(obounds, o, m0, m1, 0.0, 0.5 * lengths[i] + radius + need):
                continue
            d, c0, c1, g0, g1 = _link_obstacle(joints, i, obstacles, o)
            d -= radius
            nearest = min(nearest, d)
            h = need - d
            if h > 0.0:
                acc[i] += h * h
                _planar_point_row(joints, i, c0, c1, g0, g1, -h, jac[i])
    for t in range(pairs.shape[0]):
        a, b = pairs[t, 0], pairs[t, 1]  # a < b: the row of link b holds it
        if _pair_far(joints, lengths, a, b, 2.0 * radius + need):
            continue
        sign, c0, c1, e0, e1 = _pair_points(joints, a, b)
        w0, w1 = c0 - e0, c1 - e1
        norm = np.sqrt(w0 * w0 + w1 * w1)
        d = sign * norm - 2.0 * radius
        nearest = min(nearest, d)
        h = need - d
        if h > 0.0:
            if norm > 0.0:
                w0, w1 = sign * w0 / norm, sign * w1 / norm
            else:
                w0, w1 = 1.0, 0.0
            acc[b] += h * h
            _planar_point_row(joints, a, c0, c1, w0, w1, -h, jac[b])
            _planar_point_row(joints, b, e0, e1, w0, w1, h, jac[b])
    for i in range(n):
        _finish_row(acc[i], r, jac, i)
    return nearest


@kernel
def planar_clearance_constraints(
    lengths: FloatArray, q: FloatArray, coll: Any, band: float, fixed: bool, a: FloatArray,
    b: FloatArray,
) -> tuple[int, float]:  # fmt: skip
    """As :func:`chain_clearance_constraints` for capsule links: one row per (link,
    obstacle) and per pair within m' + band; a needs (n K + P, n) rows (``fixed``: link i,
    obstacle o at row i K + o, pair t at n K + t, the capped distance elsewhere)."""
    pairs, obstacles, floats, obounds = coll
    need = floats[1]
    radius = floats[2]
    n = q.shape[0]
    joints = _planar_joints(lengths, q)
    count = 0
    nearest = np.inf
    n_obs = obstacles.shape[0]
    if fixed:
        for i in range(n * n_obs + pairs.shape[0]):
            a[i, :] = 0.0
            b[i] = band - AIM
    for i in range(n if floats[3] > 0.0 else 0):
        m0, m1 = 0.5 * (joints[i, 0] + joints[i + 1, 0]), 0.5 * (joints[i, 1] + joints[i + 1, 1])
        for o in range(obstacles.shape[0]):
            if _far(obounds, o, m0, m1, 0.0, 0.5 * lengths[i] + radius + need + band):
                continue
            d, c0, c1, g0, g1 = _link_obstacle(joints, i, obstacles, o)
            d -= radius
            nearest = min(nearest, d)
            if d <= need + band:
                row = i * n_obs + o if fixed else count
                a[row, :] = 0.0
                _planar_point_row(joints, i, c0, c1, g0, g1, -1.0, a[row])
                b[row] = d - need - AIM
                count += 1
    for t in range(pairs.shape[0]):
        i, j = pairs[t, 0], pairs[t, 1]
        if _pair_far(joints, lengths, i, j, 2.0 * radius + need + band):
            continue
        sign, c0, c1, e0, e1 = _pair_points(joints, i, j)
        w0, w1 = c0 - e0, c1 - e1
        norm = np.sqrt(w0 * w0 + w1 * w1)
        d = sign * norm - 2.0 * radius
        nearest = min(nearest, d)
        if d <= need + band:
            if norm > 0.0:
                w0, w1 = sign * w0 / norm, sign * w1 / norm
            else:
                w0, w1 = 1.0, 0.0
            row = n * n_obs + t if fixed else count
            a[row, :] = 0.0
            _planar_point_row(joints, i, c0, c1, w0, w1, -1.0, a[row])
            _planar_point_row(joints, j, e0, e1, w0, w1, 1.0, a[row])
            b[row] = d - need - AIM
            count += 1
    if fixed:
        count = n * n_obs + pairs.shape[0]
    return count, nearest


@kernel
def planar_clear_mask(lengths: FloatArray, configs: FloatArray, coll: Any, rows: int) -> np.ndarray:
    """(M,) True where the configuration is at least the margin clear (compiled rows)."""
    out = np.empty(configs.shape[0], dtype=np.bool_)
    r = np.empty(rows)
    jac = np.empty((rows, configs.shape[1]))
    for i in range(configs.shape[0]):
        out[i] = planar_clearance_rows(lengths, configs[i], coll, r, jac) >= coll[2][0]
    return out


@dataclass(frozen=True, eq=False)
class PlanarBodies:
    """A planar arm's links as capsules of one ``radius`` [m] (>= 0; 0: segments), and the
    link pairs two or more apart checked for self-collision."""

    arm: PlanarArm
    radius: float = 0.0

    def __post_init__(self) -> None:
        if not isinstance(self.arm, PlanarArm):
            raise KinoptError(f"arm must be a kinopt.PlanarArm, got {type(self.arm).__name__}")
        r = float(self.radius)
        if not (np.isfinite(r) and r >= 0.0):
            raise KinoptError(f"radius must be a finite number >= 0 [m], got {self.radius!r}")

    @property
    def links(self) -> tuple[str, ...]:
        """Link names: "link0" .. "link{n-1}"."""
        return tuple(f"link{i}" for i in range(self.arm.n))

    @property
    def pairs(self) -> np.ndarray:
        """(P, 2) link pairs i < j - 1."""
        n = self.arm.n
        return np.array(
            [(i, j) for i in range(n) for j in range(i + 2, n)], dtype=np.int64
        ).reshape(-1, 2)

    def check_scene(self, scene: Scene) -> None:
        """KinoptError for an obstacle a planar arm cannot be checked against."""
        for i, row in enumerate(scene.rows):
            if int(row[0]) in (BOX, CYLINDER):
                kind = "box" if int(row[0]) == BOX else "cylinder"
                raise KinoptError(
                    f"obstacle {i} is a {kind}; planar arms avoid spheres (circles), capsules "
                    "and half-spaces (use capsules or half-spaces for walls)"
                )
            if int(row[0]) == HALFSPACE and abs(row[3]) > 1e-12:
                raise KinoptError(
                    f"obstacle {i}: a planar arm's half-space needs a normal in the plane (n_z = 0)"
                )
            if int(row[0]) in (SPHERE, CAPSULE):
                zs = [row[3]] if int(row[0]) == SPHERE else [row[3], row[6]]
                if max(abs(z) for z in zs) > 1e-12:
                    raise KinoptError(
                        f"obstacle {i} lies off the arm's plane; planar obstacles need z = 0"
                    )

    def rows(self, scene: Scene, self_collision: bool) -> int:
        """How many clearance rows a solve appends: one per link (0 if there is nothing to
        check)."""
        if not len(scene) and not (self_collision and len(self.pairs)):
            return 0
        return self.arm.n

    def kernel_data(self, scene: Scene, margin: float, self_collision: bool) -> tuple[Any, ...]:
        """The ``coll`` tuple of :func:`planar_clearance_rows`."""
        self.check_scene(scene)
        pairs = self.pairs if self_collision else np.zeros((0, 2), dtype=np.int64)
        return (
            np.ascontiguousarray(pairs),
            np.ascontiguousarray(scene.rows) if len(scene) else _EMPTY_ROWS,
            np.array([margin, margin + BUFFER, float(self.radius), 1.0 if len(scene) else 0.0]),
            obstacle_bounds(scene.rows) if len(scene) else np.zeros((0, 4)),
        )

    def clear_mask(self, configs: FloatArray, coll: tuple[Any, ...], rows: int) -> np.ndarray:
        """(M,) True where a configuration (M, n) is at least the margin clear."""
        return planar_clear_mask(self.arm.lengths, np.ascontiguousarray(configs), coll, rows)

    def clearances(self, q: Any, scene: Scene, self_collision: bool = True) -> dict[str, float]:
        """Smallest distance [m] of each link's capsule to the scene (key ``link<i>``) and of
        each checked pair (``link<i>|link<j>``; negative where the segments cross), with
        NumPy (every link, or every pair, at once)."""
        pts = np.zeros((self.arm.n + 1, 3))
        pts[:, :2] = self.arm.joint_positions(q)
        start, end = pts[:-1], pts[1:]
        out: dict[str, float] = {}
        if len(scene):
            best = np.min([_np_link_obstacle(row, start, end) for row in scene.rows], axis=0)
            out.update((f"link{i}", float(d - self.radius)) for i, d in enumerate(best))
        if self_collision and len(self.pairs):
            i, j = self.pairs[:, 0], self.pairs[:, 1]
            d = _np_segment_distance(start[i, :2], end[i, :2], start[j, :2], end[j, :2])
            out.update((f"link{a}|link{b}", float(v - 2.0 * self.radius))
                       for a, b, v in zip(i, j, d, strict=True))  # fmt: skip
        return out


def _np_point_segment(p: FloatArray, x: FloatArray, y: FloatArray) -> FloatArray:
    """Distance from points p to segments x-y (arrays (..., k), broadcast), with NumPy."""
    e = y - x
    t = np.clip(np.sum((p - x) * e, axis=-1) / np.maximum(np.sum(e * e, axis=-1), 1e-300),
                0.0, 1.0)  # fmt: skip
    return np.asarray(np.linalg.norm(p - (x + t[..., None] * e), axis=-1))


def _np_link_obstacle(row: FloatArray, a: FloatArray, b: FloatArray) -> FloatArray:
    """Signed distance from the planar segments a-b ((n, 3), z = 0) to one obstacle row, in
    closed form with NumPy (the independent re-check of the compiled rows)."""
    kind = int(row[0])
    if kind == HALFSPACE:
        return np.minimum(a @ row[1:4], b @ row[1:4]) - row[4]
    if kind == SPHERE:
        return _np_point_segment(row[1:4], a, b) - row[4]
    # a capsule in the plane (ends row[1:3], row[4:6]), signed where the segments cross
    c = np.broadcast_to(row[1:3], (a.shape[0], 2))
    d = np.broadcast_to(row[4:6], (a.shape[0], 2))
    return _np_segment_distance(a[:, :2], b[:, :2], c, d) - row[7]


def _np_segment_distance(a: FloatArray, b: FloatArray, c: FloatArray, d: FloatArray
                         ) -> FloatArray:  # fmt: skip
    """Signed distance of planar segments a-b and c-d ((P, 2) each; negative where they
    cross), with NumPy."""
    ends = np.minimum(
        np.minimum(_np_point_segment(a, c, d), _np_point_segment(b, c, d)),
        np.minimum(_np_point_segment(c, a, b), _np_point_segment(d, a, b)),
    )

    def cross(o: FloatArray, p: FloatArray, x: FloatArray) -> FloatArray:
        return (p[:, 0] - o[:, 0]) * (x[:, 1] - o[:, 1]) - (p[:, 1] - o[:, 1]) * (x[:, 0] - o[:, 0])

    crossing = (cross(a, b, c) * cross(a, b, d) < 0) & (cross(c, d, a) * cross(c, d, b) < 0)
    return np.where(crossing, -ends, ends)


def as_bodies(model: Any, collision: Any) -> ChainBodies | PlanarBodies:
    """The body set of an IK model: ``collision`` itself, or the model's default (a chain's
    URDF collision model; a planar arm's links as segments)."""
    if collision is not None:
        if not isinstance(collision, ChainBodies | PlanarBodies):
            raise KinoptError(
                "collision must be a kinopt.collision.ChainBodies or PlanarBodies, got "
                f"{type(collision).__name__}"
            )
        owner = collision.chain if isinstance(collision, ChainBodies) else collision.arm
        if owner is not model:
            raise KinoptError("collision was built for another model")
        return collision
    if isinstance(model, PlanarArm):
        return PlanarBodies(model)
    if isinstance(model, SerialChain):
        return ChainBodies.for_chain(model)
    raise KinoptError(f"collision avoidance is for PlanarArm and SerialChain, got {model!r}")


def clear_endpoints(bodies: ChainBodies | PlanarBodies, scene: Scene,
                    configs: Sequence[tuple[str, FloatArray]], self_collision: bool
                    ) -> tuple[ChainBodies | PlanarBodies, str]:  # fmt: skip
    """Exact geometry where it decides: each named configuration must be collision-free;
    where a chain's spheres fitted to its URDF's meshes overlap (an obstacle, or a pair) at
    one, the links involved are fitted again, tighter (:meth:`ChainBodies.refined`), and
    checked on those: (the bodies to plan with, a note saying what was refitted, or "").
    KinoptError (:func:`check_q_clear`) for a configuration that the refined spheres (or
    bodies that cannot be refitted) still find in collision."""
    involved: dict[str, list[str]] = {}
    rows = bodies.rows(scene, self_collision)
    if rows:
        coll = bodies.kernel_data(scene, 0.0, self_collision)
        for name, q in configs:
            if bodies.clear_mask(q[None], coll, rows)[0]:
                continue
            for element, d in bodies.clearances(q, scene, self_collision).items():
                if d < 0.0:
                    for link in element.split("|"):
                        involved.setdefault(link, []).append(name)
    if not involved:
        return bodies, ""
    if isinstance(bodies, ChainBodies) and bodies.fitted is not None:
        bodies = bodies.refined(sorted(involved))
    for name, q in configs:
        check_q_clear(bodies, q, scene, name, self_collision)
    where = ", ".join(f"{link} (at {' and '.join(dict.fromkeys(names))})"
                      for link, names in involved.items())  # fmt: skip
    return bodies, (f"the spheres of {where} fitted again to within {1000 * REFINE_PROTRUSION:g} "
                    "mm of their meshes, which the default fit overlaps there")  # fmt: skip


def check_q_clear(bodies: ChainBodies | PlanarBodies, q: Any, scene: Scene, name: str,
                  self_collision: bool) -> None:  # fmt: skip
    """KinoptError if the configuration q is in collision (a distance < 0), found by the
    compiled rows (the per-link distances, for the message, only where it is)."""
    q = as_vector(q, name)
    rows = bodies.rows(scene, self_collision)
    if not rows or bodies.clear_mask(q[None], bodies.kernel_data(scene, 0.0, self_collision),
                                     rows)[0]:  # fmt: skip
        return
    d = bodies.clearances(q, scene, self_collision)
    if d:
        worst = min(d, key=d.__getitem__)
        if d[worst] < 0.0:
            reach = (f", which reach up to {bodies.protrusion:.3g} m beyond the geometry they "
                     "enclose" if isinstance(bodies, ChainBodies) and bodies.protrusion > 0
                     else "")  # fmt: skip
            raise KinoptError(
                f"{name} is in collision: {worst} overlap by {-d[worst]:.4g} m (on the "
                f"collision bodies{reach}); start from a collision-free configuration"
            )


_REACH: weakref.WeakKeyDictionary[ChainBodies, FloatArray] = weakref.WeakKeyDictionary()


def chain_reach(bodies: ChainBodies) -> FloatArray:
    r"""(S, n) R: sphere s's center moves at most :math:`\sum_j |\dot q_j| R_{sj}` [m/s].

    For a revolute joint j, the speed it gives the center c is at most the distance from c
    to j's axis, at most :math:`\|c - o_j\|`, at most the sum of the fixed offsets between
    joint frames j .. k (k the sphere's frame; a prismatic joint between adds its largest
    extension) and the center's offset in frame k, whatever q is. A prismatic joint moves
    it at speed :math:`|\dot q_j|` (R = 1); joints past k and static spheres: R = 0.
    Computed once per body set (kept while it lives; read-only).
    """
    if bodies in _REACH:
        return _REACH[bodies]
    frames, types = bodies.chain.fk_data
    n = bodies.chain.n
    ext = np.maximum(np.abs(bodies.chain.lower), np.abs(bodies.chain.upper))
    hop = np.linalg.norm(frames[:n, 9:12], axis=1) + np.where(types == 1, ext, 0.0)
    out = np.zeros((bodies.radii.shape[0], n))
    for s, g in enumerate(bodies.group):
        k = int(bodies.frame[g])
        if k < 0:
            continue
        lever = float(np.linalg.norm(bodies.centers[s]))
        for j in range(k, -1, -1):
            out[s, j] = 1.0 if types[j] == 1 else lever
            lever += hop[j]
    out.flags.writeable = False
    _REACH[bodies] = out
    return out
