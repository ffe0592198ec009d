r"""Feasibility first: RRT-Connect in joint space (Kuffner & LaValle, ICRA 2000), compiled,
with shortcuts: a collision-free path between two configurations in milliseconds, the seed
that :func:`kinopt.plan_path` then optimizes.

Two trees grow from the start and the goal. Each round draws a uniform configuration
:math:`q_r` in the limits; the first tree *extends* toward it (its nearest node moves by at
most ``step`` [rad, Euclidean] toward :math:`q_r`, kept if the edge is free) and the other
tree *connects* to the new node (extends toward it until it reaches it or is stopped); the
trees then swap roles. An edge is free when the configurations spaced at most
``resolution`` along it all pass the validity check; as in VAMP they are visited coarse to
fine (the far end, then the middle, the quarters, ...), so that a colliding edge is usually
refuted by its first few checks. For a chain they go in batches (:func:`chain_edge_free`):
:func:`chain_lanes_valid` runs the validity check's tests over up to ``LANES``
configurations at once (VAMP's idea: an edge's configurations share their near obstacles
and pairs, and the loops over them run in SIMD lanes); it says what :func:`chain_valid`
says of each (tested). Its loops over the lanes index flat arrays with unsigned indices
(:func:`~kinopt.models.serial.lane_at`), so that LLVM vectorizes them. The path found is
then shortened by random shortcuts (two points of it joined by a free straight edge).

The validity check is the sphere model's (every sphere clear of every obstacle and of every
checked pair; each link's bounding sphere first, then its clusters', so far links cost
one test; a pair with a self-collision table, :mod:`~kinopt.collision.pairtable`, is read
from it first; it stops at the first contact, and takes the links from the tip, where an
arm's contacts mostly are: on MotionBenchMaker the same paths 23 % sooner than from the
base). It is a discrete check, as in OMPL and
VAMP: what :func:`kinopt.plan_path` returns is proven by its swept check, not by this one.
The defaults (step 1.5 rad, resolution 0.05 rad) suit a 7-joint arm's limits (about 20 % and
0.7 % of their extent).

Each model kind has its compiled entry (:func:`chain_rrt_connect`, :func:`planar_rrt_connect`)
naming its edge check as a global, so that it is cached (:mod:`kinopt._jit`); both run the
same inlined search.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numba import uint64

from kinopt._intrinsics import monotonic_ns
from kinopt._jit import kernel
from kinopt._random import splitmix64, uniform_fill
from kinopt._validate import FloatArray
from kinopt.collision.bodies import ChainBodies
from kinopt.collision.chain_rows import cluster_far, group_far, place_group, place_masked
from kinopt.collision.pairtable import ALL, in_mask, pair_cell, pair_masks
from kinopt.collision.planar_bodies import planar_clearance_rows
from kinopt.collision.scene import obstacle_clear, obstacle_near_count
from kinopt.models.serial import LANES, frame_point, lane_point, serial_frames, serial_frames_lanes

__all__ = ["chain_rrt_connect", "planar_rrt_connect", "resample", "validity_args"]

STEP = 1.5
RESOLUTION = 0.05
MAX_NODES = 4000
SHORTCUTS = 60
# A sphere counts as touching within this [m] (the check's distance cap).
CONTACT = 1e-9
# An edge's check takes LANES (models.serial) configurations at once, one a SIMD lane (first
# batches of 4 or 8, doubling to 16, found the same paths 8-16 % and 8 % later on 140 MBM
# problems, batches of 32 no sooner: benchmarks/RESULTS.md).


@kernel
def chain_valid(q: FloatArray, vargs: Any) -> bool:
    """True where no sphere of the chain touches an obstacle or its pair's spheres, with
    an exit at the first contact (vargs = :func:`validity_args`: fk_frames, types, coll
    built with margin 0, a (S, 3) buffer of world centers, a (G,) buffer of flags). The
    broad phase is the clearance rows' (link bounds, cluster bounds, then spheres); a
    link's world centers are computed once, when a test first needs them; pairs compare
    squared distances."""
    fk_frames, types, coll, world, placed = vargs[:5]
    gframe, gspan, moving = coll.group_frame, coll.group_span, coll.moving
    pairs, centers, radii, bounds = coll.pairs, coll.centers, coll.radii, coll.bounds
    obstacles, obounds = coll.obstacles, coll.obstacle_bounds
    order, cspan, cbound, gclus = (coll.order, coll.cluster_span, coll.cluster_bounds,
                                   coll.group_clusters)  # fmt: skip
    ptab, pvals = coll.pair_rows, coll.pair_values
    n = q.shape[0]
    frames = np.empty((n, 12))
    serial_frames(fk_frames, types, q, frames)
    placed[:] = False
    for i in range(moving.shape[0] - 1, -1, -1):  # (tip first: where contacts come first)
        grp = moving[i]
        k = gframe[grp]
        b0, b1, b2 = frame_point(frames, k, bounds[grp])
        for o in range(obstacles.shape[0]):
            if group_far(obstacles, obounds, o, b0, b1, b2, bounds[grp, 3], CONTACT):
                continue
            for c in range(gclus[grp, 0], gclus[grp, 1]):
                if cluster_far(obstacles, obounds, o, frames, k, cbound, c, CONTACT):
                    continue
                place_group(frames, gframe, gspan, centers, grp, world, placed)
                for at in range(cspan[c, 0], cspan[c, 1]):
                    s = order[at]
                    if not obstacle_clear(obstacles, o, world[s, 0], world[s, 1], world[s, 2],
                                          radii[s] + CONTACT):  # fmt: skip
                        return False
    pmask = coll.pair_masks
    for t in range(pairs.shape[0]):
        cell = pair_cell(q, ptab, t)
        if cell >= 0 and pvals[cell] > CONTACT:
            continue  # (the pair's table: apart)
        ma, mb = pair_masks(pmask, cell, CONTACT)
        ga, gb = pairs[t, 0], pairs[t, 1]
        a0, a1, a2 = frame_point(frames, gframe[ga], bounds[ga])
        b0, b1, b2 = frame_point(frames, gframe[gb], bounds[gb])
        lim = bounds[ga, 3] + bounds[gb, 3] + CONTACT
        if (a0 - b0) ** 2 + (a1 - b1) ** 2 + (a2 - b2) ** 2 > lim * lim:
            continue
        place_masked(frames, gframe, gspan, centers, ga, ma, world, placed)
        place_masked(frames, gframe, gspan, centers, gb, mb, world, placed)
        u0 = gspan[gb, 0]
        for s in range(gspan[ga, 0], gspan[ga, 1]):
            if not in_mask(ma, s - gspan[ga, 0]):
                continue  # (the pair's table: farther than the masks' reach from group b)
            c0, c1, c2 = world[s, 0], world[s, 1], world[s, 2]
            lim = radii[s] + bounds[gb, 3] + CONTACT
            if (c0 - b0) ** 2 + (c1 - b1) ** 2 + (c2 - b2) ** 2 > lim * lim:
                continue  # farther than contact from all of group b
            hit = False
            for u in range(u0, gspan[gb, 1]):  # (no exit inside: it vectorizes)
                lim = radii[s] + radii[u] + CONTACT
                sq = (c0 - world[u, 0]) ** 2 + (c1 - world[u, 1]) ** 2 + (c2 - world[u, 2]) ** 2
                hit |= sq <= lim * lim and in_mask(mb, u - u0)
            if hit:
                return False
    return True


@kernel(inline="always")
def _at(row: int, j: int) -> Any:
    """The index row LANES + j of lane j in a flat array of LANES-long rows, unsigned (as
    :func:`~kinopt.models.serial.lane_at`: so that the loops over the lanes run in SIMD).
    Point i of such an array has its x, y, z in rows 3i, 3i + 1, 3i + 2."""
    return uint64(row * LANES + j)


@kernel(inline="always")
def _lanes_point(frames: FloatArray, k: int, p: FloatArray, out: FloatArray, i: int,
                 lanes: int) -> None:  # fmt: skip
    """Point i of ``out`` (:func:`_at`) = the point p (3,) fixed to joint frame k, in every
    lane's frames (:func:`~kinopt.models.serial.lane_point`)."""
    p0, p1, p2 = p[0], p[1], p[2]
    for j in range(lanes):
        out[_at(3 * i, j)], out[_at(3 * i + 1, j)], out[_at(3 * i + 2, j)] = lane_point(
            frames, k, j, p0, p1, p2)  # fmt: skip


@kernel(inline="always")
def _lanes_within(a: FloatArray, i: int, b: FloatArray, e: int, lim: float,
                  lanes: int) -> int:  # fmt: skip
    """How many lanes j have point i of ``a`` within lim of point e of ``b`` (:func:`_at`)."""
    count = 0
    lim2 = lim * lim
    for j in range(lanes):
        count += ((a[_at(3 * i, j)] - b[_at(3 * e, j)]) ** 2
                  + (a[_at(3 * i + 1, j)] - b[_at(3 * e + 1, j)]) ** 2
                  + (a[_at(3 * i + 2, j)] - b[_at(3 * e + 2, j)]) ** 2 <= lim2)  # fmt: skip
    return count


@kernel(inline="always")
def _lanes_near_point(a: FloatArray, i: int, c: FloatArray, lim: float, lanes: int) -> int:
    """How many lanes j have point i of ``a`` (:func:`_at`) within lim of the point c (3,)."""
    count = 0
    lim2 = lim * lim
    c0, c1, c2 = c[0], c[1], c[2]
    for j in range(lanes):
        count += ((a[_at(3 * i, j)] - c0) ** 2 + (a[_at(3 * i + 1, j)] - c1) ** 2
                  + (a[_at(3 * i + 2, j)] - c2) ** 2 <= lim2)  # fmt: skip
    return count


@kernel(inline="always")
def _batch_bounds(frames: FloatArray, gframe: np.ndarray, bounds: FloatArray,
                  glanes: FloatArray, gbound: FloatArray, lanes: int) -> None:  # fmt: skip
    """Each group's bounding-sphere centre in every lane into point g of ``glanes``
    (:func:`_at`), and one sphere holding the group's bounding spheres of all lanes into
    gbound (G, 4): the centre of their box, its half diagonal plus the group's radius."""
    for g in range(bounds.shape[0]):
        _lanes_point(frames, gframe[g], bounds[g], glanes, g, lanes)
        lo0, lo1, lo2 = glanes[_at(3 * g, 0)], glanes[_at(3 * g + 1, 0)], glanes[_at(3 * g + 2, 0)]
        hi0, hi1, hi2 = lo0, lo1, lo2
        for j in range(1, lanes):
            x, y, z = glanes[_at(3 * g, j)], glanes[_at(3 * g + 1, j)], glanes[_at(3 * g + 2, j)]
            lo0, hi0 = min(lo0, x), max(hi0, x)
            lo1, hi1 = min(lo1, y), max(hi1, y)
            lo2, hi2 = min(lo2, z), max(hi2, z)
        gbound[g, 0] = 0.5 * (lo0 + hi0)
        gbound[g, 1] = 0.5 * (lo1 + hi1)
        gbound[g, 2] = 0.5 * (lo2 + hi2)
        half = 0.5 * np.sqrt((hi0 - lo0) ** 2 + (hi1 - lo1) ** 2 + (hi2 - lo2) ** 2)
        gbound[g, 3] = half + bounds[g, 3]


@kernel(inline="always")
def _groups_near(gbound: FloatArray, obounds: FloatArray, reach: float,
                 near: np.ndarray) -> None:  # fmt: skip
    """near[g O + o] = whether group g's sphere over the batch (gbound) comes within
    ``reach`` of obstacle o's bounding sphere (O obstacles): every pair's first test of
    :func:`~kinopt.collision.chain_rows.group_far` at once, a loop of loads, squares and one
    store, with no branch."""
    count = obounds.shape[0]
    for g in range(gbound.shape[0]):
        b0, b1, b2, radius = gbound[g, 0], gbound[g, 1], gbound[g, 2], gbound[g, 3]
        for o in range(count):
            d0, d1, d2 = b0 - obounds[o, 0], b1 - obounds[o, 1], b2 - obounds[o, 2]
            lim = (radius + reach) + obounds[o, 3]
            near[uint64(g * count + o)] = d0 * d0 + d1 * d1 + d2 * d2 <= lim * lim


@kernel
def chain_lanes_valid(qs: FloatArray, vargs: Any) -> bool:
    """:func:`chain_valid` for a batch: True where every configuration of qs (W, n),
    W <= LANES, is valid. The same tests in the same order, each over all W at once (the
    configurations along an edge share their near obstacles and pairs: VAMP's idea), so
    that the loops over lanes run in SIMD (the frames too:
    :func:`~kinopt.models.serial.serial_frames_lanes`, joint by joint over the lanes, with
    a sine and cosine that make no call); a level is entered where any lane needs it, and
    a group (or pair) is first tested once for the whole batch, by a sphere holding its
    bounding spheres in every lane (:func:`_batch_bounds`). vargs = :func:`validity_args`."""
    fk_frames, types, coll, _world, placed = vargs[:5]
    frames, slanes, glanes, gbound, near = vargs[5], vargs[6], vargs[8], vargs[9], vargs[10]
    gframe, gspan, moving = coll.group_frame, coll.group_span, coll.moving
    pairs, centers, radii, bounds = coll.pairs, coll.centers, coll.radii, coll.bounds
    obstacles, obounds = coll.obstacles, coll.obstacle_bounds
    order, cspan, cbound, gclus = (coll.order, coll.cluster_span, coll.cluster_bounds,
                                   coll.group_clusters)  # fmt: skip
    ptab, pvals = coll.pair_rows, coll.pair_values
    lanes = qs.shape[0]
    serial_frames_lanes(fk_frames, types, qs, frames)
    _batch_bounds(frames, gframe, bounds, glanes, gbound, lanes)
    count = obstacles.shape[0]
    _groups_near(gbound, obounds, CONTACT, near)
    for i in range(moving.shape[0] - 1, -1, -1):  # (tip first: where contacts come first)
        grp = moving[i]
        k = gframe[grp]
        for o in range(count):
            if not near[uint64(grp * count + o)] or obstacle_clear(
                    obstacles, o, gbound[grp, 0], gbound[grp, 1], gbound[grp, 2],
                    gbound[grp, 3] + CONTACT):  # fmt: skip
                continue  # (every lane's bounding sphere)
            reach = bounds[grp, 3] + CONTACT
            if _lanes_near_point(glanes, grp, obounds[o], reach + obounds[o, 3], lanes) == 0:
                continue  # (the obstacle's bounding sphere, in every lane)
            if obstacle_near_count(obstacles, o, frames, k, bounds[grp, 0], bounds[grp, 1],
                                   bounds[grp, 2], reach, lanes) == 0:  # fmt: skip
                continue
            for c in range(gclus[grp, 0], gclus[grp, 1]):
                if obstacle_near_count(obstacles, o, frames, k, cbound[c, 0], cbound[c, 1],
                                       cbound[c, 2], cbound[c, 3] + CONTACT,
                                       lanes) == 0:  # fmt: skip
                    continue
                for at in range(cspan[c, 0], cspan[c, 1]):
                    s = order[at]
                    if obstacle_near_count(obstacles, o, frames, k, centers[s, 0],
                                           centers[s, 1], centers[s, 2], radii[s] + CONTACT,
                                           lanes) > 0:  # fmt: skip
                        return False
    placed[:] = False
    pmask = coll.pair_masks
    for t in range(pairs.shape[0]):
        ga, gb = pairs[t, 0], pairs[t, 1]
        lim = gbound[ga, 3] + gbound[gb, 3] + CONTACT
        if ((gbound[ga, 0] - gbound[gb, 0]) ** 2 + (gbound[ga, 1] - gbound[gb, 1]) ** 2
                + (gbound[ga, 2] - gbound[gb, 2]) ** 2 > lim * lim):  # fmt: skip
            continue  # (every lane's bounding spheres)
        if _lanes_within(glanes, ga, glanes, gb, bounds[ga, 3] + bounds[gb, 3] + CONTACT,
                         lanes) == 0:  # fmt: skip
            continue  # (the groups' bounding spheres, in every lane)
        proven = ptab[t, 0] != 0  # (a pair without a table: every sphere, in every lane)
        ma, mb = (uint64(0), uint64(0)) if proven else (ALL, ALL)  # (the lanes' masks together)
        for j in range(lanes if proven else 0):
            cell = pair_cell(qs[j], ptab, t)
            if cell >= 0 and pvals[cell] > CONTACT:
                continue
            proven = False
            la, lb = pair_masks(pmask, cell, CONTACT)
            ma, mb = ma | la, mb | lb
        if proven:
            continue  # (the pair's table, in every lane)
        for g, mask in ((ga, ma), (gb, mb)):
            if placed[g]:
                continue
            placed[g] = mask == ALL  # (a mask's spheres only: not flagged, as place_masked)
            for s in range(gspan[g, 0], gspan[g, 1]):
                if in_mask(mask, s - gspan[g, 0]):
                    _lanes_point(frames, gframe[g], centers[s], slanes, s, lanes)
        for s in range(gspan[ga, 0], gspan[ga, 1]):
            if not in_mask(ma, s - gspan[ga, 0]):
                continue  # (the pair's table: farther than the masks' reach, in every lane)
            if _lanes_within(slanes, s, glanes, gb, radii[s] + bounds[gb, 3] + CONTACT,
                             lanes) == 0:  # fmt: skip
                continue  # farther than contact from all of group b, in every lane
            for e in range(gspan[gb, 0], gspan[gb, 1]):
                if not in_mask(mb, e - gspan[gb, 0]):
                    continue
                if _lanes_within(slanes, s, slanes, e, radii[s] + radii[e] + CONTACT,
                                 lanes) > 0:  # fmt: skip
                    return False
    return True


def validity_args(bodies: ChainBodies, free: tuple[Any, ...]) -> tuple[Any, ...]:
    """The vargs of :func:`chain_valid`, :func:`chain_lanes_valid` and
    :func:`chain_rrt_connect` for the bodies' kernel data ``free`` (built with margin 0):
    fk_frames, types, free, then buffers: world centers (S, 3), group flags (G,), LANES
    lanes of frames (n * 12 * LANES,) as :func:`~kinopt.models.serial.serial_frames_lanes`,
    every sphere's centre in each lane (S points of :func:`_at`), a batch of configurations
    (LANES, n), every group's bounding-sphere centre in each lane (G points of :func:`_at`),
    and over the lanes (G, 4), and whether each group is near each obstacle (G O,))."""
    spheres, n = bodies.radii.shape[0], bodies.chain.fk_data[1].shape[0]
    groups = len(bodies.links)
    return (*bodies.chain.fk_data, free, np.empty((spheres, 3)),
            np.zeros(groups, dtype=np.bool_), np.empty(n * 12 * LANES),
            np.empty(3 * spheres * LANES), np.empty((LANES, n)), np.empty(3 * groups * LANES),
            np.empty((groups, 4)), np.empty(groups * free[8].shape[0], dtype=np.bool_))  # fmt: skip


@kernel
def planar_valid(q: FloatArray, vargs: Any) -> bool:
    """The same for a planar arm's capsules (vargs = (lengths, coll, rows buffers))."""
    lengths, coll, r, jac = vargs
    return planar_clearance_rows(lengths, q, coll, r, jac) >= coll.floats[0]


@kernel(inline="always")
def _edge_steps(a: FloatArray, b: FloatArray, resolution: float) -> tuple[int, np.ndarray]:
    """(m, steps): the edge a -> b is checked at a + (i / m)(b - a), i = 1 .. m (b itself
    for i = m), at most ``resolution`` apart; ``steps`` holds the i coarse to fine (m, then
    the middle, the quarters, ...: module text)."""
    gap = 0.0
    for j in range(a.shape[0]):
        gap += (b[j] - a[j]) ** 2
    m = max(1, int(np.ceil(np.sqrt(gap) / resolution)))
    steps = np.empty(m, dtype=np.int64)
    steps[0] = m
    count = 1
    stride = 1
    while stride < m:
        stride *= 2
    stride //= 2
    while stride >= 1:
        for i in range(stride, m, 2 * stride):
            steps[count] = i
            count += 1
        stride //= 2
    return m, steps


@kernel(inline="always")
def _edge_point(a: FloatArray, b: FloatArray, i: int, m: int, out: FloatArray) -> None:
    """out = the edge's step i of m: b itself for i = m, else a + (i / m)(b - a)."""
    t = i / m
    for c in range(a.shape[0]):
        out[c] = b[c] if i == m else a[c] + t * (b[c] - a[c])


@kernel
def chain_edge_free(vargs: Any, a: FloatArray, b: FloatArray, resolution: float,
                    buf: FloatArray) -> bool:  # fmt: skip
    """The configurations of :func:`_edge_steps` on a -> b are valid for the chain: in
    the coarse-to-fine order of :func:`_edge_steps`, in batches of LANES through
    :func:`chain_lanes_valid` (a 1.5 rad edge at 0.05 rad is two). ``buf`` is unused (the
    batch lives in vargs)."""
    m, steps = _edge_steps(a, b, resolution)
    batch = vargs[7]
    for done in range(0, m, LANES):
        size = min(LANES, m - done)
        for j in range(size):
            _edge_point(a, b, steps[done + j], m, batch[j])
        if not chain_lanes_valid(batch[:size], vargs):
            return False
    return True


@kernel
def planar_edge_free(vargs: Any, a: FloatArray, b: FloatArray, resolution: float,
                     buf: FloatArray) -> bool:  # fmt: skip
    """The same for a planar arm, one configuration at a time (:func:`_edge_free`)."""
    return _edge_free(planar_valid, vargs, a, b, resolution, buf)


@kernel(inline="always")
def _edge_free(valid: Any, vargs: Any, a: FloatArray, b: FloatArray, resolution: float,
               buf: FloatArray) -> bool:  # fmt: skip
    """The configurations of :func:`_edge_steps` on a -> b are valid, one at a time,
    coarse to fine."""
    m, steps = _edge_steps(a, b, resolution)
    for i in steps:
        _edge_point(a, b, i, m, buf)
        if not valid(buf, vargs):
            return False
    return True


@kernel(inline="always")
def _nearest(nodes: FloatArray, size: int, q: FloatArray) -> int:
    best, arg = np.inf, 0
    for i in range(size):
        d = 0.0
        for j in range(q.shape[0]):
            d += (nodes[i, j] - q[j]) ** 2
        if d < best:
            best, arg = d, i
    return arg


@kernel(inline="always")
def _extend(edge_free: Any, vargs: Any, nodes: FloatArray, parent: np.ndarray, size: int,
            q: FloatArray, step: float, resolution: float, buf: FloatArray,
            new: FloatArray) -> tuple[int, bool]:  # fmt: skip
    """Grow one tree toward q by at most step: (its new size, whether q was reached);
    the size is unchanged where the edge is blocked."""
    near = _nearest(nodes, size, q)
    n = q.shape[0]
    gap = 0.0
    for j in range(n):
        gap += (q[j] - nodes[near, j]) ** 2
    gap = np.sqrt(gap)
    reached = gap <= step
    for j in range(n):
        new[j] = q[j] if reached else nodes[near, j] + (step / gap) * (q[j] - nodes[near, j])
    if not edge_free(vargs, nodes[near], new, resolution, buf):
        return size, False
    nodes[size] = new
    parent[size] = near
    return size + 1, reached


@kernel(inline="always")
def _branch_length(parent: np.ndarray, i: int) -> int:
    k = 0
    while i >= 0:
        k += 1
        i = parent[i]
    return k


@kernel(inline="always")
def _connect(edge_free: Any, vargs: Any, start: FloatArray, goal: FloatArray, lo: FloatArray,
             hi: FloatArray, step: float, resolution: float, max_nodes: int, seed: int,
             shortcuts: int, budget_ns: int) -> tuple[FloatArray, bool]:  # fmt: skip
    """RRT-Connect then shortcuts (module text): ((k, n) path start .. goal, True), or
    (empty, False) when the trees hold ``max_nodes`` between them or ``budget_ns`` [ns] of
    the monotonic clock have passed (0: no limit)."""
    began = monotonic_ns()
    state = uint64(seed)  # (SplitMix64: the stream is a function of the seed alone)
    n = start.shape[0]
    buf = np.empty(n)
    new = np.empty(n)
    if edge_free(vargs, start, goal, resolution, buf):
        path = np.empty((2, n))
        path[0], path[1] = start, goal
        return path, True
    nodes = np.empty((2, max_nodes + 1, n))
    parent = np.full((2, max_nodes + 1), -1, dtype=np.int64)
    nodes[0, 0], nodes[1, 0] = start, goal
    size = np.ones(2, dtype=np.int64)
    grow = 0
    q = np.empty(n)
    found = False
    ends = (0, 0)
    while size[0] + size[1] < max_nodes and not found:
        if budget_ns > 0 and monotonic_ns() - began > budget_ns:
            break
        state = uniform_fill(state, lo, hi, q)
        other = 1 - grow
        before = size[grow]
        size[grow], _ = _extend(edge_free, vargs, nodes[grow], parent[grow], size[grow], q, step,
                                resolution, buf, new)  # fmt: skip
        if size[grow] > before:
            target = nodes[grow, size[grow] - 1].copy()
            while size[other] < max_nodes:  # connect the other tree to the new node
                was = size[other]
                size[other], reached = _extend(edge_free, vargs, nodes[other], parent[other],
                                               size[other], target, step, resolution, buf,
                                               new)  # fmt: skip
                if size[other] == was:
                    break
                if reached:
                    found = True
                    ends = (size[grow] - 1, size[other] - 1) if grow == 0 else (
                        size[other] - 1, size[grow] - 1)  # fmt: skip
                    break
        grow = other
    if not found:
        return np.empty((0, n)), False
    a, b = ends  # the meeting nodes of the start tree and the goal tree
    la, lb = _branch_length(parent[0], a), _branch_length(parent[1], b)
    path = np.empty((la + lb - 1, n))
    i = a
    for k in range(la - 1, -1, -1):
        path[k] = nodes[0, i]
        i = parent[0, i]
    i = parent[1, b]  # (the meeting node is in both branches)
    for k in range(la, la + lb - 1):
        path[k] = nodes[1, i]
        i = parent[1, i]
    return _shortcut(edge_free, vargs, path, resolution, shortcuts, state), True


@kernel(inline="always")
def _shortcut(edge_free: Any, vargs: Any, path: FloatArray, resolution: float, tries: int,
              state: np.uint64) -> FloatArray:  # fmt: skip
    """``tries`` times: two random points along the path joined by a straight edge where
    that edge is free."""
    n = path.shape[1]
    buf = np.empty(n)
    pu, pv = np.empty(n), np.empty(n)
    pts = path
    for _ in range(tries):
        k = pts.shape[0]
        if k < 3:
            break
        cum = np.zeros(k)
        for i in range(1, k):
            d = 0.0
            for j in range(n):
                d += (pts[i, j] - pts[i - 1, j]) ** 2
            cum[i] = cum[i - 1] + np.sqrt(d)
        state, bits_u = splitmix64(state)
        state, bits_v = splitmix64(state)
        u = float(bits_u >> uint64(11)) * (cum[-1] / 9007199254740992.0)
        v = float(bits_v >> uint64(11)) * (cum[-1] / 9007199254740992.0)
        if u > v:
            u, v = v, u
        i = min(np.searchsorted(cum, u, side="right") - 1, k - 2)
        j2 = min(np.searchsorted(cum, v, side="right") - 1, k - 2)
        if i == j2:
            continue
        su = (u - cum[i]) / max(cum[i + 1] - cum[i], 1e-300)
        sv = (v - cum[j2]) / max(cum[j2 + 1] - cum[j2], 1e-300)
        for j in range(n):
            pu[j] = pts[i, j] + su * (pts[i + 1, j] - pts[i, j])
            pv[j] = pts[j2, j] + sv * (pts[j2 + 1, j] - pts[j2, j])
        if not edge_free(vargs, pu, pv, resolution, buf):
            continue
        out = np.empty((i + 1 + 2 + (k - j2 - 1), n))
        out[: i + 1] = pts[: i + 1]
        out[i + 1] = pu
        out[i + 2] = pv
        out[i + 3 :] = pts[j2 + 1 :]
        pts = out
    return pts


@kernel
def chain_rrt_connect(
    vargs: Any, start: FloatArray, goal: FloatArray, lo: FloatArray, hi: FloatArray,
    step: float, resolution: float, max_nodes: int, seed: int, shortcuts: int,
    budget_ns: int,
) -> tuple[FloatArray, bool]:  # fmt: skip
    """RRT-Connect and shortcuts for a chain (vargs: :func:`validity_args`; ``budget_ns``:
    the search's time limit [ns], 0 for none)."""
    return _connect(chain_edge_free, vargs, start, goal, lo, hi, step, resolution, max_nodes,
                    seed, shortcuts, budget_ns)  # fmt: skip


@kernel
def planar_rrt_connect(
    vargs: Any, start: FloatArray, goal: FloatArray, lo: FloatArray, hi: FloatArray,
    step: float, resolution: float, max_nodes: int, seed: int, shortcuts: int,
    budget_ns: int,
) -> tuple[FloatArray, bool]:  # fmt: skip
    """The same for a planar arm (vargs as :func:`planar_valid`)."""
    return _connect(planar_edge_free, vargs, start, goal, lo, hi, step, resolution, max_nodes,
                    seed, shortcuts, budget_ns)  # fmt: skip


def resample(path: FloatArray, stages: int) -> FloatArray:
    """(stages + 1, n) configurations equally spaced in arc length along the path (the
    least-energy timing of it)."""
    seg = np.linalg.norm(np.diff(path, axis=0), axis=1)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    s = np.linspace(0.0, cum[-1], stages + 1)
    i = np.minimum(np.searchsorted(cum, s, side="right") - 1, len(seg) - 1)
    t = np.divide(s - cum[i], seg[i], out=np.zeros_like(s), where=seg[i] != 0.0)
    out = path[i] + t[:, None] * (path[i + 1] - path[i])
    out[0], out[-1] = path[0], path[-1]
    return out
