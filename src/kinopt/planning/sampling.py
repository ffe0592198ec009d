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
refuted by its first few checks. The path found is then shortened by random shortcuts (two
points of it joined by a free straight edge).

The validity check is the sphere model's (every sphere clear of every obstacle and of every
checked pair; each link's bounding sphere first, then its clusters', so far links cost
one test; a pair with a self-collision table, :mod:`~kinopt.collision.pairtable`, is read
from it first; it stops at the first contact). It is a discrete check, as in OMPL and
VAMP: what :func:`kinopt.plan_path` returns is proven by its swept check, not by this one.
The defaults (step 1.5 rad, resolution 0.05 rad) suit a 7-joint arm's limits (about 20 % and
0.7 % of their extent).

Each model kind has its compiled entry (:func:`chain_rrt_connect`, :func:`planar_rrt_connect`)
naming its validity check as a global, so that it is cached (:mod:`kinopt._jit`); both run
the same inlined search.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numba import uint64

from kinopt._intrinsics import monotonic_ns
from kinopt._jit import kernel
from kinopt._random import splitmix64, uniform_fill
from kinopt._validate import FloatArray
from kinopt.collision.bodies import (
    ChainBodies,
    _cluster_far,
    _group_far,
    _to_world,
    place_group,
    planar_clearance_rows,
)
from kinopt.collision.pairtable import pair_bound
from kinopt.collision.scene import obstacle_clear
from kinopt.models.serial import serial_frames

__all__ = ["chain_rrt_connect", "planar_rrt_connect", "resample", "validity_args"]

STEP = 1.5
RESOLUTION = 0.05
MAX_NODES = 4000
SHORTCUTS = 60
# A sphere counts as touching within this [m] (the check's distance cap).
CONTACT = 1e-9


@kernel
def chain_valid(q: FloatArray, vargs: Any) -> bool:
    """True where no sphere of the chain touches an obstacle or its pair's spheres, with
    an exit at the first contact (vargs = :func:`validity_args`: fk_frames, types, coll
    built with margin 0, a (S, 3) buffer of world centers, a (G,) buffer of flags). The
    broad phase is the clearance rows' (link bounds, cluster bounds, then spheres); a
    link's world centers are computed once, when a test first needs them; pairs compare
    squared distances."""
    fk_frames, types, coll, world, placed = vargs
    (_row_of, gframe, gspan, moving, pairs, centers, radii, bounds, obstacles, _fl,
     obounds) = coll[:11]  # fmt: skip
    order, cspan, cbound, gclus, ptab, pvals = coll[11:17]
    n = q.shape[0]
    frames = np.empty((n, 12))
    serial_frames(fk_frames, types, q, frames)
    placed[:] = False
    for i in range(moving.shape[0]):
        grp = moving[i]
        k = gframe[grp]
        b0, b1, b2 = _to_world(frames, k, bounds[grp])
        for o in range(obstacles.shape[0]):
            if _group_far(obstacles, obounds, o, b0, b1, b2, bounds[grp, 3], CONTACT):
                continue
            for c in range(gclus[grp, 0], gclus[grp, 1]):
                if _cluster_far(obstacles, obounds, o, frames, k, cbound, c, CONTACT):
                    continue
                place_group(frames, gframe, gspan, centers, grp, world, placed)
                for at in range(cspan[c, 0], cspan[c, 1]):
                    s = order[at]
                    if not obstacle_clear(obstacles, o, world[s, 0], world[s, 1], world[s, 2],
                                          radii[s] + CONTACT):  # fmt: skip
                        return False
    for t in range(pairs.shape[0]):
        if pair_bound(q, ptab, pvals, t) > CONTACT:
            continue  # (the pair's table: apart)
        ga, gb = pairs[t, 0], pairs[t, 1]
        a0, a1, a2 = _to_world(frames, gframe[ga], bounds[ga])
        b0, b1, b2 = _to_world(frames, gframe[gb], bounds[gb])
        lim = bounds[ga, 3] + bounds[gb, 3] + CONTACT
        if (a0 - b0) ** 2 + (a1 - b1) ** 2 + (a2 - b2) ** 2 > lim * lim:
            continue
        place_group(frames, gframe, gspan, centers, ga, world, placed)
        place_group(frames, gframe, gspan, centers, gb, world, placed)
        for s in range(gspan[ga, 0], gspan[ga, 1]):
            c0, c1, c2 = world[s, 0], world[s, 1], world[s, 2]
            lim = radii[s] + bounds[gb, 3] + CONTACT
            if (c0 - b0) ** 2 + (c1 - b1) ** 2 + (c2 - b2) ** 2 > lim * lim:
                continue  # farther than contact from all of group b
            hit = False
            for u in range(gspan[gb, 0], gspan[gb, 1]):  # (no exit inside: it vectorizes)
                lim = radii[s] + radii[u] + CONTACT
                sq = (c0 - world[u, 0]) ** 2 + (c1 - world[u, 1]) ** 2 + (c2 - world[u, 2]) ** 2
                hit |= sq <= lim * lim
            if hit:
                return False
    return True


def validity_args(bodies: ChainBodies, free: tuple[Any, ...]) -> tuple[Any, ...]:
    """The vargs of :func:`chain_valid` (and :func:`chain_rrt_connect`) for the bodies'
    kernel data ``free`` (built with margin 0)."""
    return (*bodies.chain.fk_data, free, np.empty((bodies.radii.shape[0], 3)),
            np.zeros(len(bodies.links), dtype=np.bool_))  # fmt: skip


@kernel
def planar_valid(q: FloatArray, vargs: Any) -> bool:
    """The same for a planar arm's capsules (vargs = (lengths, coll, rows buffers))."""
    lengths, coll, r, jac = vargs
    return planar_clearance_rows(lengths, q, coll, r, jac) >= coll[2][0]


@kernel(inline="always")
def _edge_free(valid: Any, vargs: Any, a: FloatArray, b: FloatArray, resolution: float,
               buf: FloatArray) -> bool:  # fmt: skip
    """Every configuration at most ``resolution`` apart on a -> b (b included) is valid,
    visited coarse to fine (module text)."""
    n = a.shape[0]
    gap = 0.0
    for j in range(n):
        gap += (b[j] - a[j]) ** 2
    m = max(1, int(np.ceil(np.sqrt(gap) / resolution)))
    if not valid(b, vargs):
        return False
    stride = 1
    while stride < m:
        stride *= 2
    stride //= 2
    while stride >= 1:
        for i in range(stride, m, 2 * stride):
            t = i / m
            for j in range(n):
                buf[j] = a[j] + t * (b[j] - a[j])
            if not valid(buf, vargs):
                return False
        stride //= 2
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
def _extend(valid: Any, vargs: Any, nodes: FloatArray, parent: np.ndarray, size: int,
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
    if not _edge_free(valid, vargs, nodes[near], new, resolution, buf):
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
def _connect(valid: Any, vargs: Any, start: FloatArray, goal: FloatArray, lo: FloatArray,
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
    if _edge_free(valid, vargs, start, goal, resolution, buf):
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
        size[grow], _ = _extend(valid, vargs, nodes[grow], parent[grow], size[grow], q, step,
                                resolution, buf, new)  # fmt: skip
        if size[grow] > before:
            target = nodes[grow, size[grow] - 1].copy()
            while size[other] < max_nodes:  # connect the other tree to the new node
                was = size[other]
                size[other], reached = _extend(valid, vargs, nodes[other], parent[other],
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
    return _shortcut(valid, vargs, path, resolution, shortcuts, state), True


@kernel(inline="always")
def _shortcut(valid: Any, vargs: Any, path: FloatArray, resolution: float, tries: int,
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
        if not _edge_free(valid, vargs, pu, pv, resolution, buf):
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
    return _connect(chain_valid, vargs, start, goal, lo, hi, step, resolution, max_nodes,
                    seed, shortcuts, budget_ns)  # fmt: skip


@kernel
def planar_rrt_connect(
    vargs: Any, start: FloatArray, goal: FloatArray, lo: FloatArray, hi: FloatArray,
    step: float, resolution: float, max_nodes: int, seed: int, shortcuts: int,
    budget_ns: int,
) -> tuple[FloatArray, bool]:  # fmt: skip
    """The same for a planar arm (vargs as :func:`planar_valid`)."""
    return _connect(planar_valid, vargs, start, goal, lo, hi, step, resolution, max_nodes,
                    seed, shortcuts, budget_ns)  # fmt: skip


def resample(path: FloatArray, stages: int) -> FloatArray:
    """(stages + 1, n) configurations equally spaced in arc length along the path (the
    least-energy timing of it)."""
    seg = np.linalg.norm(np.diff(path, axis=0), axis=1)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    out = np.empty((stages + 1, path.shape[1]))
    for k, s in enumerate(np.linspace(0.0, cum[-1], stages + 1)):
        i = min(int(np.searchsorted(cum, s, side="right")) - 1, len(seg) - 1)
        t = 0.0 if seg[i] == 0.0 else (s - cum[i]) / seg[i]
        out[k] = path[i] + t * (path[i + 1] - path[i])
    out[0], out[-1] = path[0], path[-1]
    return out
