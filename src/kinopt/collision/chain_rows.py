"""The compiled clearance of a chain's spheres (:class:`~kinopt.collision.bodies.ChainBodies`;
the rows and the broad phase of :mod:`kinopt.collision.bodies`' module text): the spheres
placed on the joint frames, the clearance rows and their Jacobians that LM appends to the
target residual, the smooth constraints of SQP and the interior point, the clear masks of
many configurations at once, and the clusters of the broad phase."""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray
from kinopt.collision.pairtable import (
    ALL,
    in_mask,
    no_tables,
    pair_bound,
    pair_cell,
    pair_masks,
)
from kinopt.collision.rows import AIM, BUFFER, bound_far, finish_row
from kinopt.collision.scene import ROW, obstacle_clear, obstacle_distance
from kinopt.models.serial import frame_point, serial_frames

__all__ = [
    "CLUSTER",
    "SOFT_CUT",
    "ChainCollision",
    "bounding_sphere",
    "chain_clear_mask",
    "chain_clearance_constraints",
    "chain_clearance_rows",
    "chain_collision_among",
    "chain_point_row",
    "clearance_inequalities",
    "cluster_far",
    "group_far",
    "no_chain_collision",
    "place_group",
    "place_masked",
    "sphere_clusters"
]

class ChainCollision(NamedTuple):
    """A chain's collision data as its compiled clearance rows take it
    (:meth:`~kinopt.collision.bodies.ChainBodies.kernel_data`): G groups (links), S spheres,
    P checked pairs, K obstacles, C sphere clusters."""

    row_of: np.ndarray  # (G,) each group's row (-1: static)
    group_frame: np.ndarray  # (G,) the joint frame a group rides on
    group_span: np.ndarray  # (G, 2) its spheres
    moving: np.ndarray  # (M,) the groups checked against the scene
    pairs: np.ndarray  # (P, 2) the self-collision pairs of groups
    centers: FloatArray  # (S, 3) the sphere centers, in their frames
    radii: FloatArray  # (S,)
    bounds: FloatArray  # (G, 4) each group's bounding sphere, in its frame
    obstacles: FloatArray  # (K, ROW) the scene's obstacles
    floats: FloatArray  # (margin, m')
    obstacle_bounds: FloatArray  # (K, 4) their bounding spheres
    order: np.ndarray  # (S,) the sphere indices cluster by cluster (sphere_clusters)
    cluster_span: np.ndarray  # (C, 2) each cluster's span of order
    cluster_bounds: FloatArray  # (C, 4) each cluster's bounding sphere, in its frame
    group_clusters: np.ndarray  # (G, 2) each group's span of clusters
    pair_rows: FloatArray  # (P, WIDTH) the pairs' lookup tables (pairtable): rows,
    pair_values: FloatArray  # their values,
    pair_masks: np.ndarray  # their sphere masks


@kernel(inline="always")
def chain_collision_among(coll: ChainCollision, obstacles: FloatArray,
                          obstacle_bounds: FloatArray) -> ChainCollision:  # fmt: skip
    """``coll`` among other obstacles (an MPC stage's scene): the same bodies, new rows."""
    return ChainCollision(
        row_of=coll.row_of, group_frame=coll.group_frame, group_span=coll.group_span,
        moving=coll.moving, pairs=coll.pairs, centers=coll.centers, radii=coll.radii,
        bounds=coll.bounds, obstacles=obstacles, floats=coll.floats,
        obstacle_bounds=obstacle_bounds, order=coll.order,
        cluster_span=coll.cluster_span, cluster_bounds=coll.cluster_bounds,
        group_clusters=coll.group_clusters, pair_rows=coll.pair_rows,
        pair_values=coll.pair_values, pair_masks=coll.pair_masks,
    )


def no_chain_collision() -> ChainCollision:
    """The collision data of no bodies and no scene (constraints of a fixed layout, no row)."""
    i0 = np.zeros(0, dtype=np.int64)
    pairs = np.zeros((0, 2), dtype=np.int64)
    rows, values, masks = no_tables()
    return ChainCollision(
        row_of=i0, group_frame=i0, group_span=pairs, moving=i0, pairs=pairs,
        centers=np.zeros((0, 3)), radii=np.zeros(0), bounds=np.zeros((0, 4)),
        obstacles=np.zeros((0, ROW)), floats=np.array([0.0, BUFFER]),
        obstacle_bounds=np.zeros((0, 4)), order=i0, cluster_span=pairs,
        cluster_bounds=np.zeros((0, 4)), group_clusters=pairs, pair_rows=rows,
        pair_values=values, pair_masks=masks,
    )  # fmt: skip


@kernel(inline="always")
def group_far(
    obstacles: FloatArray, obounds: FloatArray, o: int, b0: float, b1: float, b2: float,
    radius: float, reach: float,
) -> bool:  # fmt: skip
    """True if every point of a group's bounding sphere (center b, ``radius``) is farther
    than ``reach`` from obstacle o: the bounding spheres first, then the obstacle's own
    exact test (:func:`~kinopt.collision.scene.obstacle_clear`)."""
    if bound_far(obounds, o, b0, b1, b2, radius + reach):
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

    coll: the chain's :class:`ChainCollision`.
    """
    row_of, gframe, gspan, moving = coll.row_of, coll.group_frame, coll.group_span, coll.moving
    pairs, centers, radii, bounds = coll.pairs, coll.centers, coll.radii, coll.bounds
    obstacles, floats, obounds = coll.obstacles, coll.floats, coll.obstacle_bounds
    order, cspan, cbound, gclus = (coll.order, coll.cluster_span, coll.cluster_bounds,
                                   coll.group_clusters)  # fmt: skip
    ptab, pvals = coll.pair_rows, coll.pair_values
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
    pmask = coll.pair_masks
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
        finish_row(acc[row_i], r, jac, row_i)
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
    gframe, gspan, moving = coll.group_frame, coll.group_span, coll.moving
    pairs, centers, radii, bounds = coll.pairs, coll.centers, coll.radii, coll.bounds
    obstacles, floats, obounds = coll.obstacles, coll.floats, coll.obstacle_bounds
    ptab, pvals = coll.pair_rows, coll.pair_values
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


@kernel
def chain_clear_mask(
    fk_frames: FloatArray, types: np.ndarray, configs: FloatArray, coll: Any, rows: int
) -> np.ndarray:
    """(M,) True where the configuration is at least the margin clear (compiled rows)."""
    out = np.empty(configs.shape[0], dtype=np.bool_)
    r = np.empty(rows)
    jac = np.empty((rows, configs.shape[1]))
    for i in range(configs.shape[0]):
        out[i] = chain_clearance_rows(fk_frames, types, configs[i], coll, r, jac) >= coll.floats[0]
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


# The smooth minimum's terms more than SOFT_CUT k above the nearest (weights below e^-36,
# 2e-16) are skipped (chain_clearance_constraints).
SOFT_CUT = 36.0
# Spheres per cluster, the broad phase's middle level (module text).
CLUSTER = 8
