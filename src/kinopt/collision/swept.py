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

For a chain's spheres (:class:`~kinopt.collision.ChainBodies`), the same bound holds per
sphere with :math:`\delta_s = \sum_j |\Delta q_j| R_{sj}` (:func:`chain_reach`); the check
applies it to the broad phase's clusters of at most eight spheres (each cluster's nearest
sphere, moving at most its fastest sphere's :func:`cluster_reach`), tightened for each piece
by the cluster's distances from the joint axes where the piece starts
(:func:`_piece_delta`), and :func:`chain_segment_clear` (compiled) advances along the
segment instead of recursing: a piece is proven or halved, and a proven piece doubles the
next one. Along a path, each segment starts from the distances the last one computed at
its end, or from what is left of them (:func:`chain_path_unproven`). A pair with a
self-collision table (:mod:`~kinopt.collision.pairtable`) whose cells along the segment
all lie clear is proven by the table alone; the others are bounded by it before their
spheres are placed.
"""

from __future__ import annotations

import weakref
from typing import Any

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray
from kinopt.collision.bodies import ChainBodies, chain_reach
from kinopt.collision.chain_rows import cluster_far, group_far, place_masked
from kinopt.collision.pairtable import in_mask, pair_cell, pair_masks, pair_segment_bound
from kinopt.collision.planar_bodies import PlanarBodies
from kinopt.collision.scene import Scene, obstacle_clear, obstacle_distance
from kinopt.models.serial import frame_point, serial_frames

__all__ = [
    "SweptCheck",
    "chain_nearest",
    "chain_path_unproven",
    "chain_segment_clear",
    "chain_sphere_distances",
    "cluster_reach",
    "planar_displacement",
    "segment_clear",
]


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


# --- chains: spheres on joint frames, compiled ---------------------------------------------


_CLUSTER_REACH: weakref.WeakKeyDictionary[ChainBodies, FloatArray] = weakref.WeakKeyDictionary()


def cluster_reach(bodies: ChainBodies) -> FloatArray:
    """(C, n) each sphere cluster's rates: the largest of its spheres' :func:`chain_reach`
    rows (the clusters of the broad phase, in the kernel data's order; kept while the body
    set lives; read-only)."""
    if bodies in _CLUSTER_REACH:
        return _CLUSTER_REACH[bodies]
    reach = chain_reach(bodies)
    order, cspan = bodies.kernel_data(Scene(), 0.0, False)[11:13]
    out = np.array([reach[order[a:b]].max(axis=0) for a, b in cspan])
    out.flags.writeable = False
    _CLUSTER_REACH[bodies] = out
    return out


@kernel
def chain_sphere_distances(
    fk_frames: FloatArray, types: np.ndarray, q: FloatArray, coll: Any, gcap: FloatArray,
    pcap: FloatArray, ds: FloatArray, dp: FloatArray,
) -> float:  # fmt: skip
    """min(cap, distance) of each sphere to the scene into ds (S,), the cap its group's
    gcap (G,) (the cap for static groups), and of each checked pair of groups (its
    closest spheres) into dp (P,), the cap pcap (P,); returns the smallest [m] (negative:
    in collision). The broad phase skips what lies beyond the cap. coll as
    :func:`chain_clearance_rows`."""
    gframe, gspan, moving = coll.group_frame, coll.group_span, coll.moving
    pairs, centers, radii, bounds = coll.pairs, coll.centers, coll.radii, coll.bounds
    obstacles, obounds = coll.obstacles, coll.obstacle_bounds
    order, cspan, cbound, gclus = (coll.order, coll.cluster_span, coll.cluster_bounds,
                                   coll.group_clusters)  # fmt: skip
    ptab, pvals = coll.pair_rows, coll.pair_values
    n = q.shape[0]
    frames = np.empty((n, 12))
    serial_frames(fk_frames, types, q, frames)
    nearest = np.inf
    for g in range(gspan.shape[0]):
        ds[gspan[g, 0] : gspan[g, 1]] = gcap[g]
        nearest = min(nearest, gcap[g])
    for i in range(moving.shape[0]):
        grp = moving[i]
        k = gframe[grp]
        cap = gcap[grp]
        b0, b1, b2 = frame_point(frames, k, bounds[grp])
        for o in range(obstacles.shape[0]):
            if group_far(obstacles, obounds, o, b0, b1, b2, bounds[grp, 3], cap):
                continue
            for c in range(gclus[grp, 0], gclus[grp, 1]):
                if cluster_far(obstacles, obounds, o, frames, k, cbound, c, cap):
                    continue
                for at in range(cspan[c, 0], cspan[c, 1]):
                    s = order[at]
                    c0, c1, c2 = frame_point(frames, k, centers[s])
                    if obstacle_clear(obstacles, o, c0, c1, c2, radii[s] + ds[s]):
                        continue  # (no nearer than what it holds)
                    d = obstacle_distance(obstacles, o, c0, c1, c2)[0] - radii[s]
                    if d < ds[s]:
                        ds[s] = d
                        nearest = min(nearest, d)
    world = np.empty((centers.shape[0], 3))
    placed = np.zeros(gspan.shape[0], dtype=np.bool_)
    pmask = coll.pair_masks
    for t in range(pairs.shape[0]):
        ga, gb = pairs[t, 0], pairs[t, 1]
        cap = pcap[t]
        dp[t] = cap
        nearest = min(nearest, cap)
        cell = pair_cell(q, ptab, t)
        if cell >= 0 and pvals[cell] >= cap:
            continue  # (the pair's table: at least cap apart)
        ma, mb = pair_masks(pmask, cell, cap)
        a0, a1, a2 = frame_point(frames, gframe[ga], bounds[ga])
        b0, b1, b2 = frame_point(frames, gframe[gb], bounds[gb])
        lim = bounds[ga, 3] + bounds[gb, 3] + cap
        if (a0 - b0) ** 2 + (a1 - b1) ** 2 + (a2 - b2) ** 2 > lim * lim:
            continue
        place_masked(frames, gframe, gspan, centers, ga, ma, world, placed)
        place_masked(frames, gframe, gspan, centers, gb, mb, world, placed)
        for s in range(gspan[ga, 0], gspan[ga, 1]):
            if not in_mask(ma, s - gspan[ga, 0]):
                continue  # (the pair's table: farther than the masks' reach from group b)
            c0, c1, c2 = world[s, 0], world[s, 1], world[s, 2]
            lim = radii[s] + bounds[gb, 3] + cap
            if (c0 - b0) ** 2 + (c1 - b1) ** 2 + (c2 - b2) ** 2 > lim * lim:
                continue  # farther than cap from all of group b
            for u in range(gspan[gb, 0], gspan[gb, 1]):
                if not in_mask(mb, u - gspan[gb, 0]):
                    continue
                lim = radii[s] + radii[u] + cap
                sq = (c0 - world[u, 0]) ** 2 + (c1 - world[u, 1]) ** 2 + (c2 - world[u, 2]) ** 2
                if sq < lim * lim:
                    dp[t] = min(dp[t], np.sqrt(sq) - radii[s] - radii[u])
        nearest = min(nearest, dp[t])
    return nearest


@kernel
def chain_nearest(
    fk_frames: FloatArray, types: np.ndarray, configs: FloatArray, coll: Any, cap: float,
    credit: float, distance: FloatArray, element: np.ndarray,
) -> None:  # fmt: skip
    """For each configuration (M, n): min(cap, its smallest sphere-obstacle or sphere-pair
    distance [m]) into distance (M,) and what it is into element (M,): the sphere s >= 0,
    or -1 - t for pair t (cap and 0 where nothing is nearer). A pair's distance d >= 0
    counts as d + ``credit`` (>= 0; inf: pairs count only where they overlap): a planner
    that asks its own links for ``credit`` less clearance than the obstacles compares one
    number with one margin. With cap = inf, exact: computed within NEAREST_CAP first (the
    broad phase skips what lies farther), then without a cap where nothing is that near."""
    sph, npair, groups = coll.radii.shape[0], coll.pairs.shape[0], coll.group_span.shape[0]
    ds, dp = np.empty(sph), np.empty(npair)
    first = min(cap, NEAREST_CAP)
    gnear, pnear = np.full(groups, first), np.full(npair, first)
    gall, pall = np.full(groups, cap), np.full(npair, cap)
    for i in range(configs.shape[0]):
        q = configs[i]
        chain_sphere_distances(fk_frames, types, q, coll, gnear, pnear, ds, dp)
        _nearest_element(coll, cap, credit, ds, dp, distance, element, i)
        if distance[i] >= first and cap > first:
            chain_sphere_distances(fk_frames, types, q, coll, gall, pall, ds, dp)
            _nearest_element(coll, cap, credit, ds, dp, distance, element, i)


@kernel(inline="always")
def _nearest_element(coll: Any, cap: float, credit: float, ds: FloatArray, dp: FloatArray,
                     distance: FloatArray, element: np.ndarray, i: int) -> None:  # fmt: skip
    """Configuration i's entry of :func:`chain_nearest` from its distances ds, dp."""
    distance[i], element[i] = cap, 0
    if coll.moving.shape[0]:
        for s in range(ds.shape[0]):
            if ds[s] < distance[i]:
                distance[i], element[i] = ds[s], s
    for t in range(dp.shape[0]):
        d = dp[t] + credit if dp[t] >= 0.0 else dp[t]
        if d < distance[i]:
            distance[i], element[i] = d, -1 - t


# chain_nearest computes distances within this [m] first.
NEAREST_CAP = 0.05
# Distances above this [m] are not computed exactly by the compiled swept check.
SWEPT_CAP = 0.1
# Halvings of a segment the swept checks may make.
SWEPT_DEPTH = 12
# At a segment's ends the swept check computes the distances this many segments' motion
# could close (at most SWEPT_CAP), for the next segments to carry.
CARRY = 1.0


@kernel(inline="always")
def _caps(span: float, gunit: FloatArray, punit: FloatArray, gcap: FloatArray,
          pcap: FloatArray) -> None:  # fmt: skip
    """The distances to compute exactly, per group (gunit: its spheres' largest delta over
    the segment) and per pair (punit: its delta), for the proofs that read them over at
    most ``span`` of the segment: a distance beyond span x its delta decides none of them
    (a capped one still proves its sphere cannot reach an obstacle within span)."""
    for g in range(gunit.shape[0]):
        gcap[g] = min(span * gunit[g] + 1e-9, SWEPT_CAP)
    for t in range(punit.shape[0]):
        pcap[t] = min(span * punit[t] + 1e-9, SWEPT_CAP)


@kernel(inline="always")
def _axis_rates(
    fk_frames: FloatArray, types: np.ndarray, q: FloatArray, coll: Any, dq: FloatArray,
    unit: FloatArray, l1: float, out: FloatArray, gout: FloatArray,
) -> None:  # fmt: skip
    r"""Each sphere cluster's A_c at q into out (C,) (:func:`_piece_delta`: the distances
    of its bounding sphere's centre from the joint axes plus how far its spheres' centres
    lie from that centre, at most the bound's radius less their smallest radius), and each
    group's largest rate over a piece of length 1, max_c min(u_c, A_c + l1 u_c / 2), into
    gout (G,)."""
    gframe, gspan, radii = coll.group_frame, coll.group_span, coll.radii
    order, cspan, cbound, gclus = (coll.order, coll.cluster_span, coll.cluster_bounds,
                                   coll.group_clusters)  # fmt: skip
    n = q.shape[0]
    frames = np.empty((n, 12))
    serial_frames(fk_frames, types, q, frames)
    for g in range(gspan.shape[0]):
        k = gframe[g]
        gout[g] = 0.0
        for c in range(gclus[g, 0], gclus[g, 1]):
            if k < 0:
                out[c] = 0.0
                continue
            c0, c1, c2 = frame_point(frames, k, cbound[c])
            r = 0.0
            for at in range(cspan[c, 0], cspan[c, 1]):
                r = max(r, cbound[c, 3] - radii[order[at]])
            acc = 0.0
            for j in range(k + 1):
                if types[j] == 1:
                    acc += abs(dq[j])
                    continue
                f = frames[j]
                d0, d1, d2 = c0 - f[9], c1 - f[10], c2 - f[11]
                along = d0 * f[2] + d1 * f[5] + d2 * f[8]
                acc += abs(dq[j]) * (np.sqrt(max(d0 * d0 + d1 * d1 + d2 * d2 - along * along,
                                                 0.0)) + r)  # fmt: skip
            out[c] = acc
            gout[g] = max(gout[g], _piece_delta(1.0, acc, unit[c], l1))


@kernel(inline="always")
def _piece_delta(h: float, a: float, u: float, l1: float) -> float:
    r"""How far [m] a sphere's center can move over a piece of length h <= 1 of the segment:

    .. math:: \delta_s(h) = h \min\big(u_s,\; A_s + \tfrac12 h \|\Delta q\|_1 u_s\big),
        \quad A_s = \sum_{j \le k} |\Delta q_j|\, \rho_{sj}

    with u_s the lever sums' rate (:func:`chain_reach`) and :math:`\rho_{sj}` the center's
    distance from joint j's axis where the piece starts (1 for a prismatic joint): joint j
    moves the center at |dq_j| times that distance, which only the joints after j change,
    by at most the center's own motion (at most t u_s after t)."""
    return h * min(u, a + 0.5 * h * l1 * u)


@kernel(inline="always")
def _piece_reach(d: float, a: float, u: float, l1: float) -> float:
    """The longest piece over which a sphere d [m] clear cannot reach contact: the largest
    h with :func:`_piece_delta` <= d (inf where it does not move)."""
    if u <= 0.0:
        return np.inf
    h = d / u
    if l1 * u > 0.0:  # (the root of h (a + h l1 u / 2) = d)
        h = max(h, 2.0 * d / (a + np.sqrt(a * a + 2.0 * l1 * u * max(d, 0.0))))
    elif a > 0.0:
        h = max(h, d / a)
    return h


@kernel
def chain_segment_clear(
    fk_frames: FloatArray, types: np.ndarray, qa: FloatArray, qb: FloatArray, coll: Any,
    reach: FloatArray, depth: int,
) -> bool:  # fmt: skip
    """True if the segment qa -> qb is proven collision-free (:func:`_advance` from no
    distances known at qa; reach: :func:`cluster_reach`)."""
    _check_reach(reach, coll)
    da, pa = np.empty(reach.shape[0]), np.empty(coll.pairs.shape[0])
    return _advance(fk_frames, types, qa, qb, coll, reach, depth, da, pa, 0) > 0


@kernel(inline="always")
def _check_reach(reach: FloatArray, coll: Any) -> None:
    """A clear error where ``reach`` is not one row per sphere cluster of ``coll``."""
    if reach.shape[0] != coll.cluster_span.shape[0]:
        raise ValueError("reach must hold one row per sphere cluster: cluster_reach(bodies)")


# What _advance knows at the start of a segment: nothing, lower bounds carried from the
# last segment's start, or distances computed there.
UNKNOWN, CARRIED, COMPUTED = 0, 1, 2


@kernel
def _advance(
    fk_frames: FloatArray, types: np.ndarray, qa: FloatArray, qb: FloatArray, coll: Any,
    reach: FloatArray, depth: int, da: FloatArray, pa: FloatArray, known: int,
) -> int:  # fmt: skip
    """Prove the segment qa -> qb collision-free (the module's bound with each cluster's
    delta_c = sum_j |dq_j| R_cj, ``reach`` (C, n) of :func:`cluster_reach`; a pair of
    groups closes in at most the deeper group's largest delta from the joints below the
    other's frame, and not at all where its table proves it clear along the segment:
    :func:`~kinopt.collision.pairtable.pair_segment_bound`). Each piece reads its clusters'
    deltas from where it starts (:func:`_piece_delta`: their distances from the joint axes
    there, tighter than the lever sums). Distances are lower bounds min(cap, d), each
    group's and pair's cap its own delta's and shrinking with the piece (:func:`_caps`); at
    the segment's ends, CARRY segments' worth.

    da (C,) (each cluster's nearest sphere), pa (P,) hold lower bounds of the distances
    at qa where ``known`` is CARRIED (used where they prove the whole segment, else
    computed again) or COMPUTED (used as they are); on success they hold lower bounds at
    qb: the distances there (returns COMPUTED) or those at the last computed point less
    what the rest of the segment can move them (CARRIED). Returns UNKNOWN (0) if the
    segment is not proven.

    It advances along t from 0: a piece [t_a, t_b] is proven when every sphere and pair
    has d(t_a) + d(t_b) >= delta (two-sided), or when t_b - t_a <= d(t_a) / delta for all
    of them (conservative advancement: nothing can reach an obstacle so soon); a piece
    that is neither is halved, down to 2^-depth of the segment (then unproven); a proven
    one doubles the next. A colliding point is unproven."""
    gspan, pairs, order = coll.group_span, coll.pairs, coll.order
    cspan, gclus = coll.cluster_span, coll.group_clusters
    ptab, pvals = coll.pair_rows, coll.pair_values
    n = qa.shape[0]
    clusters = reach.shape[0]
    npair = pairs.shape[0]
    db, pb = np.empty(clusters), np.empty(npair)
    ds = np.empty(coll.radii.shape[0])  # (each sphere's distance, then its cluster's least)
    dq = np.empty(n)
    l1 = 0.0
    for j in range(n):
        dq[j] = qb[j] - qa[j]
        l1 += abs(dq[j])
    unit = np.empty(clusters)  # delta_c of the whole segment
    for c in range(clusters):
        acc = 0.0
        for j in range(n):
            acc += abs(dq[j]) * reach[c, j]
        unit[c] = acc
    groups = gspan.shape[0]
    gunit = np.empty(groups)  # each group's largest rate from where a piece starts
    gcap, pcap = np.empty(groups), np.empty(npair)
    gframe = coll.group_frame
    punit = np.empty(npair)  # joints above both groups move them together: only those
    for t in range(npair):  # between the two frames close a pair in
        ga, gb = pairs[t, 0], pairs[t, 1]
        if gframe[ga] > gframe[gb]:
            ga, gb = gb, ga
        most = 0.0
        for c in range(gclus[gb, 0], gclus[gb, 1]):
            acc = 0.0
            for j in range(gframe[ga] + 1, n):
                acc += abs(dq[j]) * reach[c, j]
            most = max(most, acc)
        punit[t] = most
        if most > 0.0 and pair_segment_bound(qa, qb, ptab, pvals, t) > 1e-9:
            punit[t] = 0.0  # (its table proves it clear all along: it asks nothing more)
    axis = np.empty(clusters)  # A_c where the piece starts (_piece_delta)
    _axis_rates(fk_frames, types, qa, coll, dq, unit, l1, axis, gunit)
    if known == CARRIED and _reach(da, pa, axis, unit, punit, l1) < 1.0:
        known = UNKNOWN  # (too little carried to prove it all: computed again)
    if known == UNKNOWN:
        _caps(CARRY, gunit, punit, gcap, pcap)
        if chain_sphere_distances(fk_frames, types, qa, coll, gcap, pcap, ds, pa) < 0.0:
            return UNKNOWN
        _cluster_least(ds, order, cspan, da)
    q = np.empty(n)
    ta, h, hmin = 0.0, 1.0, 0.5**depth
    while ta < 1.0:
        hca = _reach(da, pa, axis, unit, punit, l1)  # conservative advancement from t_a
        if hca >= 1.0 - ta:
            for c in range(clusters):  # (the bounds at qb: what is left of them)
                da[c] -= _piece_delta(1.0 - ta, axis[c], unit[c], l1)
            for t in range(npair):
                pa[t] -= (1.0 - ta) * punit[t]
            return CARRIED
        h = min(max(h, hca), 1.0 - ta)
        tb = ta + h
        for j in range(n):
            q[j] = qa[j] + tb * dq[j]
        # (this piece's and the next, twice as long; at qb, the next segments')
        _caps(CARRY if tb >= 1.0 else 2.0 * h, gunit, punit, gcap, pcap)
        hit = chain_sphere_distances(fk_frames, types, q, coll, gcap, pcap, ds, pb) < 0.0
        _cluster_least(ds, order, cspan, db)
        proven = not hit
        if proven and h > hca:
            for c in range(clusters):
                if da[c] + db[c] < _piece_delta(h, axis[c], unit[c], l1):
                    proven = False
                    break
            for t in range(npair):
                if pa[t] + pb[t] < h * punit[t]:
                    proven = False
                    break
        if proven:
            ta = tb
            da[:] = db
            pa[:] = pb
            h = 2.0 * h
            if ta < 1.0:
                _axis_rates(fk_frames, types, q, coll, dq, unit, l1, axis, gunit)
        elif h <= hca:
            return UNKNOWN  # a colliding point the bound did not exclude: rounding
        else:
            h = max(0.5 * h, hca)
            if h < hmin:
                return UNKNOWN
    return COMPUTED


@kernel(inline="always")
def _cluster_least(ds: FloatArray, order: np.ndarray, cspan: np.ndarray,
                   out: FloatArray) -> None:  # fmt: skip
    """Each cluster's smallest sphere distance (ds (S,) per sphere) into out (C,)."""
    for c in range(cspan.shape[0]):
        least = np.inf
        for at in range(cspan[c, 0], cspan[c, 1]):
            least = min(least, ds[order[at]])
        out[c] = least


@kernel(inline="always")
def _reach(da: FloatArray, pa: FloatArray, axis: FloatArray, unit: FloatArray,
           punit: FloatArray, l1: float) -> float:  # fmt: skip
    """The longest piece from a point whose distances are at least da, pa over which no
    sphere or pair can reach contact (:func:`_piece_reach`)."""
    hca = np.inf
    for c in range(da.shape[0]):
        hca = min(hca, _piece_reach(da[c], axis[c], unit[c], l1))
    for t in range(pa.shape[0]):
        if punit[t] > 0.0:
            hca = min(hca, pa[t] / punit[t])
    return hca


@kernel
def chain_path_unproven(
    fk_frames: FloatArray, types: np.ndarray, path: FloatArray, coll: Any, reach: FloatArray,
    depth: int, first_only: bool, out: np.ndarray,
) -> int:  # fmt: skip
    """:func:`_advance` along each segment path[k] -> path[k + 1] of a path (m + 1, n),
    each starting from what the last one proved at its end (conservative advancement
    across waypoints: a segment the carried distances prove costs no distance at all):
    out[k] (m,) True where it is not proven; returns how many are not (with
    ``first_only``, it stops at the first: the rest stay False)."""
    _check_reach(reach, coll)
    out[:] = False
    da, pa = np.empty(reach.shape[0]), np.empty(coll.pairs.shape[0])
    known = UNKNOWN
    count = 0
    for k in range(path.shape[0] - 1):
        known = _advance(fk_frames, types, path[k], path[k + 1], coll, reach, depth, da, pa,
                         known)  # fmt: skip
        if known == UNKNOWN:
            out[k] = True
            count += 1
            if first_only:
                break
    return count


class SweptCheck:
    """The swept check of one body set among one scene: ``clear(qa, qb)`` proves the
    straight joint motion qa -> qb collision-free (every distance >= 0 along it: contact,
    not a margin), ``unproven(path)`` each segment of a path (chains:
    :func:`chain_segment_clear`, compiled; planar arms: :func:`segment_clear`)."""

    def __init__(self, bodies: ChainBodies | PlanarBodies, scene: Scene,
                 self_collision: bool = True) -> None:  # fmt: skip
        self.bodies, self.scene, self.self_collision = bodies, scene, self_collision
        if isinstance(bodies, ChainBodies):
            self.fk = bodies.chain.fk_data
            self.coll = bodies.kernel_data(scene, 0.0, self_collision)
            self.reach = cluster_reach(bodies)

    def clear(self, qa: FloatArray, qb: FloatArray) -> bool:
        """True if qa -> qb is proven collision-free."""
        a, b = np.ascontiguousarray(qa, dtype=np.float64), np.ascontiguousarray(qb, np.float64)
        if isinstance(self.bodies, ChainBodies):
            return bool(chain_segment_clear(*self.fk, a, b, self.coll, self.reach, SWEPT_DEPTH))
        return segment_clear(self.bodies, self.scene, a, b, self_collision=self.self_collision,
                             depth=SWEPT_DEPTH)  # fmt: skip

    def unproven(self, path: FloatArray, first_only: bool = False) -> list[int]:
        """The segments k (path[k] -> path[k + 1] of a path (m + 1, n)) not proven
        collision-free (with ``first_only``, at most the first of them)."""
        p = np.ascontiguousarray(path, dtype=np.float64)
        if isinstance(self.bodies, ChainBodies):
            out = np.zeros(max(p.shape[0] - 1, 0), dtype=np.bool_)
            chain_path_unproven(*self.fk, p, self.coll, self.reach, SWEPT_DEPTH, first_only,
                                out)  # fmt: skip
            return [int(k) for k in np.flatnonzero(out)]
        bad = []
        for k in range(p.shape[0] - 1):
            if not self.clear(p[k], p[k + 1]):
                bad.append(k)
                if first_only:
                    break
        return bad
