r"""Self-collision lookup tables: an O(1) lower bound on a link pair's distance.

A checked pair of links whose relative pose turns with at most two joints (those between
their frames: the Panda's link5 against its hand and fingers turns with q6 and q7 only) has
its smallest sphere distance tabulated once, on a grid g over those joints, less the most
it can change within half a cell:

.. math:: \underline d(g) = \min\Big(\min_{s \in a,\, u \in b}
    \big(\|c_s(g) - c_u(g)\| - r_s - r_u\big),\ \text{CAP}\Big)
    - \sum_j R_j\, h_j / 2 \;\le\; d(q)

for every q whose nearest grid point is g: turning joint j moves the later link's spheres
relative to the earlier one at most :math:`R_j = \max_{u \in b} R_{uj}` per radian
(:func:`~kinopt.collision.bodies.chain_reach`), and :math:`|q_j - g_j| \le h_j / 2`. The steps
h_j are chosen so that the slack :math:`\sum_j R_j h_j / 2` is SLACK (coarser, with a larger
slack, where that would pass MAX_POINTS grid points). The checks read the bound first
(:func:`pair_bound`): a pair whose bound exceeds the clearance asked for is skipped without
placing a sphere; the others are checked sphere by sphere as before. Along a straight
segment, the smallest value over the cells it crosses bounds the pair all along it
(:func:`pair_segment_bound`: the swept check's pairs). On the Panda such
pairs are most of a configuration's self-collision work (link5 lies within a few
centimetres of the hand at every configuration).

Each grid point also keeps two **masks** (a bit per sphere, for groups of at most 64):
the spheres of either group that come within MASK_REACH of the other group's at that
point, less the slack,

.. math:: s \in A(g) \iff \min_{u \in b} \big(\|c_s(g) - c_u(g)\| - r_s - r_u\big)
    - \text{slack} < \text{MASK\_REACH},

and B(g) alike; a sphere pair within MASK_REACH anywhere in the cell has both its spheres
in the masks, so a check asking for a clearance up to MASK_REACH visits only those
(:func:`pair_masks`, :func:`in_mask`): the Panda's link5 lies within 12 mm of link7 at
most configurations (on the spheres), but only a few of its 52 spheres do.

Tables are kept on disk once per machine (beside the fitted spheres, keyed on the spheres,
the joints' geometry and limits, and this module's source).
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

import numpy as np

from kinopt._jit import kernel, say
from kinopt._validate import FloatArray
from kinopt.collision.model import sphere_cache_dir
from kinopt.models.serial import frame_point, serial_frames

__all__ = ["ALL", "CAP", "MASK_REACH", "SLACK", "WIDTH", "in_mask", "no_tables", "pair_bound",
           "pair_cell", "pair_masks", "pair_segment_bound", "pair_tables"]

# A bound lies at most this far [m] below the pair's distance (the grid's share) ...
SLACK = 0.002
# ... unless the grid would pass this many points (then it is coarser, the slack larger).
MAX_POINTS = 200_000
# A table whose slack would pass this [m] is not made (the pair is checked as before).
MOST_SLACK = 0.01
# Distances are tabulated up to this [m] (beyond it the bound is CAP less the slack).
CAP = 0.2
# The masks hold the spheres within this [m] of the other group (module text) ...
MASK_REACH = 0.02
# ... and this one holds every sphere (no mask: beyond MASK_REACH, off the grid, no table).
ALL = np.uint64(0xFFFFFFFFFFFFFFFF)
# A group with more spheres than a mask's bits has no mask.
MASK_BITS = 64
# A table's row: the joint count m (0: no table), (joint, first value, step, points) for
# each of at most two joints, the offset of its values, its slack [m].
WIDTH = 11
_SOURCE = hashlib.sha256(Path(__file__).read_bytes()).hexdigest()


@kernel(inline="always")
def pair_cell(q: FloatArray, ptab: FloatArray, t: int) -> int:
    """The index of the grid point nearest q in pair t's table (into its values and
    masks), or -1 where the pair has no table or q lies beyond its grid (or is NaN)."""
    m = int(ptab[t, 0])
    if m == 0:
        return -1
    at = 0
    for d in range(m):
        j, first, step = int(ptab[t, 1 + 4 * d]), ptab[t, 2 + 4 * d], ptab[t, 3 + 4 * d]
        points = int(ptab[t, 4 + 4 * d])
        x = (q[j] - first) / step + 0.5
        if not (x >= 0.0 and x < points):
            return -1
        at = at * points + int(x)
    return int(ptab[t, 9]) + at


@kernel(inline="always")
def pair_bound(q: FloatArray, ptab: FloatArray, pvals: FloatArray, t: int) -> float:
    """A lower bound [m] of pair t's sphere distance at q (module text): its table's value
    at the grid point nearest q, or -inf where the pair has no table or q lies beyond its
    grid (or is NaN)."""
    cell = pair_cell(q, ptab, t)
    return -np.inf if cell < 0 else pvals[cell]


@kernel(inline="always")
def pair_masks(pmask: np.ndarray, cell: int, reach: float) -> tuple[np.uint64, np.uint64]:
    """The masks of a pair's spheres (its first group's, its second's) that a check asking
    for ``reach`` [m] needs to visit at grid point ``cell`` (:func:`pair_cell`): the
    cell's (module text), or ALL where there is none or reach is not below MASK_REACH
    (by 1e-9: the rounding of distances computed in other frames)."""
    if cell < 0 or reach > MASK_REACH - 1e-9:
        return ALL, ALL
    return pmask[cell, 0], pmask[cell, 1]


@kernel(inline="always")
def in_mask(mask: np.uint64, i: int) -> bool:
    """Whether the i-th sphere of a group is in ``mask`` (every sphere past MASK_BITS is)."""
    return i >= MASK_BITS or (mask >> np.uint64(i)) & np.uint64(1) != np.uint64(0)


@kernel
def pair_segment_bound(qa: FloatArray, qb: FloatArray, ptab: FloatArray, pvals: FloatArray,
                       t: int) -> float:  # fmt: skip
    """A lower bound [m] of pair t's sphere distance all along the straight segment
    qa -> qb: the smallest of its table's values over every cell the segment crosses
    (its projection on the table's joints; each cell's value bounds the distance wherever
    that grid point is the nearest), or -inf where the pair has no table or the segment
    leaves the grid. It reads about as many cells as the segment crosses (at most the
    grid's columns and rows together)."""
    m = int(ptab[t, 0])
    if m == 0:
        return -np.inf
    xa, xb, points = np.empty(2), np.empty(2), np.empty(2, dtype=np.int64)
    for d in range(m):
        j, first, step = int(ptab[t, 1 + 4 * d]), ptab[t, 2 + 4 * d], ptab[t, 3 + 4 * d]
        points[d] = int(ptab[t, 4 + 4 * d])
        xa[d] = (qa[j] - first) / step + 0.5
        xb[d] = (qb[j] - first) / step + 0.5
        if not (0.0 <= xa[d] < points[d] and 0.0 <= xb[d] < points[d]):
            return -np.inf
    base = int(ptab[t, 9])
    c0 = max(int(np.floor(min(xa[0], xb[0]) - 1e-9)), 0)
    c1 = min(int(np.floor(max(xa[0], xb[0]) + 1e-9)), points[0] - 1)
    if m == 1:
        return pvals[base + c0 : base + c1 + 1].min()
    dx, dy = xb[0] - xa[0], xb[1] - xa[1]
    best = np.inf
    for c in range(c0, c1 + 1):  # each column: the rows the segment crosses in it
        t0, t1 = 0.0, 1.0
        if abs(dx) > 1e-12:
            t0, t1 = (c - 1e-9 - xa[0]) / dx, (c + 1.0 + 1e-9 - xa[0]) / dx
            t0, t1 = max(min(t0, t1), 0.0), min(max(t0, t1), 1.0)
        ya, yb = xa[1] + t0 * dy, xa[1] + t1 * dy
        r0 = max(int(np.floor(min(ya, yb) - 1e-9)), 0)
        r1 = min(int(np.floor(max(ya, yb) + 1e-9)), points[1] - 1)
        at = base + c * points[1]
        for r in range(r0, r1 + 1):
            best = min(best, pvals[at + r])
    return best


@kernel
def _tabulate(
    fk_frames: FloatArray, types: np.ndarray, n: int, local: FloatArray, radii: FloatArray,
    spans: np.ndarray, bounds: FloatArray, ka: int, kb: int, ga: int, gb: int,
    joints: np.ndarray, first: FloatArray, step: FloatArray, points: np.ndarray,
    slack: float, out: FloatArray, masks: np.ndarray,
) -> None:  # fmt: skip
    """min(d(g), CAP) - slack at every grid point g (row-major over ``joints``) into out,
    d the smallest distance between group ga's spheres (frame ka) and gb's (frame kb), the
    other joints at 0 (they move both groups together), and the two masks (module text)
    into masks (points, 2) (ALL for a group of more than MASK_BITS spheres)."""
    q = np.zeros(n)
    frames = np.empty((n, 12))
    wa = np.empty((spans[ga, 1] - spans[ga, 0], 3))
    wide_a = spans[ga, 1] - spans[ga, 0] > MASK_BITS
    wide_b = spans[gb, 1] - spans[gb, 0] > MASK_BITS
    one = np.uint64(1)
    for p in range(out.shape[0]):
        rest = p
        for d in range(joints.shape[0] - 1, -1, -1):
            q[joints[d]] = first[d] + (rest % points[d]) * step[d]
            rest //= points[d]
        serial_frames(fk_frames, types, q, frames)
        best = CAP
        ma, mb = np.uint64(0), np.uint64(0)
        b0, b1, b2 = frame_point(frames, kb, bounds[gb])
        a0, a1, a2 = frame_point(frames, ka, bounds[ga])
        gap = np.sqrt((a0 - b0) ** 2 + (a1 - b1) ** 2 + (a2 - b2) ** 2)
        if gap - bounds[ga, 3] - bounds[gb, 3] < best:
            for s in range(spans[ga, 0], spans[ga, 1]):
                i = s - spans[ga, 0]
                wa[i, 0], wa[i, 1], wa[i, 2] = frame_point(frames, ka, local[s])
            for u in range(spans[gb, 0], spans[gb, 1]):
                e0, e1, e2 = frame_point(frames, kb, local[u])
                for s in range(spans[ga, 0], spans[ga, 1]):
                    i = s - spans[ga, 0]
                    sq = (wa[i, 0] - e0) ** 2 + (wa[i, 1] - e1) ** 2 + (wa[i, 2] - e2) ** 2
                    near = MASK_REACH + slack + radii[s] + radii[u]
                    if sq < near * near:  # (within MASK_REACH less the slack)
                        if not wide_a:
                            ma |= one << np.uint64(i)
                        if not wide_b:
                            mb |= one << np.uint64(u - spans[gb, 0])
                    lim = best + radii[s] + radii[u]  # (nearer than best: |c - e| < lim)
                    if lim > 0.0 and sq < lim * lim:
                        best = np.sqrt(sq) - radii[s] - radii[u]
        out[p] = best - slack
        masks[p, 0] = ALL if wide_a else ma
        masks[p, 1] = ALL if wide_b else mb


def pair_tables(
    fk_data: tuple[FloatArray, np.ndarray], lower: FloatArray, upper: FloatArray,
    local: FloatArray, radii: FloatArray, frame: np.ndarray, spans: np.ndarray,
    bounds: FloatArray, pairs: np.ndarray, reach: FloatArray,
) -> tuple[FloatArray, FloatArray, np.ndarray]:  # fmt: skip
    """The tables of a chain's checked pairs (P, 2) (module text): (P, WIDTH) rows, the
    values they index and the masks beside them ((values, 2) uint64: the pair's first group's
    spheres, then its second's, as ``pairs`` orders them). ``local`` (S, 3)
    holds the sphere centers in their groups' joint frames (``frame`` (G,), -1: the
    base), ``spans`` (G, 2) each group's spheres,
    ``bounds`` (G, 4) their bounding spheres there, ``reach`` (S, n) R of
    :func:`~kinopt.collision.bodies.chain_reach`, lower / upper the joint limits. A pair
    gets a table where at most two joints lie between its frames, all with finite limits."""
    fk_frames, types = fk_data
    n = lower.shape[0]
    rows = np.zeros((pairs.shape[0], WIDTH))
    values: list[FloatArray] = []
    masks: list[np.ndarray] = []
    offset = 0
    for t, (g0, g1) in enumerate(pairs):
        ga, gb = (int(g0), int(g1)) if frame[g0] <= frame[g1] else (int(g1), int(g0))
        ka, kb = int(frame[ga]), int(frame[gb])
        joints = np.arange(ka + 1, kb + 1, dtype=np.int64)
        if not 1 <= joints.size <= 2 or not np.isfinite(lower[joints]).all() \
                or not np.isfinite(upper[joints]).all():  # fmt: skip
            continue
        lever = np.maximum(reach[spans[gb, 0]:spans[gb, 1]][:, joints].max(axis=0), 1e-6)
        step = 2.0 * SLACK / (joints.size * lever)  # (sum_j R_j h_j / 2 = SLACK)
        span = upper[joints] - lower[joints]
        grow = max(1.0, (np.prod(span / step + 1.0) / MAX_POINTS) ** (1.0 / joints.size))
        step *= grow
        slack = float(0.5 * (lever * step).sum())
        if slack > MOST_SLACK:
            continue
        points = (np.ceil(span / step) + 1.0).astype(np.int64)
        first = lower[joints].astype(np.float64)
        table, mask = _cached_table(fk_frames, types, n, local, radii, spans, bounds, ka, kb,
                                    ga, gb, joints, first, step, points, slack)  # fmt: skip
        if ga != int(g0):  # (the masks in the pair's own order: its first group's first)
            mask = np.ascontiguousarray(mask[:, ::-1])
        rows[t, 0] = joints.size
        for d in range(joints.size):
            rows[t, 1 + 4 * d : 5 + 4 * d] = joints[d], first[d], step[d], points[d]
        rows[t, 9], rows[t, 10] = offset, slack
        values.append(table)
        masks.append(mask)
        offset += table.size
    if not values:
        return no_tables(pairs.shape[0])
    return (np.ascontiguousarray(rows), np.ascontiguousarray(np.concatenate(values)),
            np.ascontiguousarray(np.concatenate(masks)))  # fmt: skip


def no_tables(pairs: int = 0) -> tuple[FloatArray, FloatArray, np.ndarray]:
    """The rows, values and masks of ``pairs`` pairs none of which has a table."""
    return np.zeros((pairs, WIDTH)), np.zeros(1), np.zeros((1, 2), dtype=np.uint64)


def _cached_table(
    fk_frames: FloatArray, types: np.ndarray, n: int, local: FloatArray, radii: FloatArray,
    spans: np.ndarray, bounds: FloatArray, ka: int, kb: int, ga: int, gb: int,
    joints: np.ndarray, first: FloatArray, step: FloatArray, points: np.ndarray, slack: float,
) -> tuple[FloatArray, np.ndarray]:  # fmt: skip
    """One pair's values and masks, from the disk cache or tabulated now (said on stderr)."""
    a, b = slice(spans[ga, 0], spans[ga, 1]), slice(spans[gb, 0], spans[gb, 1])
    # (the distances depend on the joints between the frames and the two sphere sets only)
    parts = [fk_frames[ka + 1 : kb + 1], types[ka + 1 : kb + 1], local[a], local[b], radii[a],
             radii[b], joints, first, step, points, np.array([slack, CAP])]  # fmt: skip
    digest = hashlib.sha256(_SOURCE.encode())
    for part in parts:
        digest.update(np.ascontiguousarray(part).tobytes())
    folder = sphere_cache_dir().parent / "pairs"
    file = folder / f"{digest.hexdigest()[:32]}.npz"
    size = int(np.prod(points))
    try:
        with np.load(file) as kept:
            table, mask = kept["values"], kept["masks"]
        if table.shape == (size,) and table.dtype == np.float64 \
                and mask.shape == (size, 2) and mask.dtype == np.uint64:  # fmt: skip
            return table, mask
    except (OSError, ValueError, KeyError):
        pass
    say(f"tabulating self-collision distances (once per machine: kept in {folder})",
        once=f"pairs {folder}")  # fmt: skip
    table = np.empty(size)
    mask = np.empty((size, 2), dtype=np.uint64)
    _tabulate(fk_frames, types, n, local, radii, spans, bounds, ka, kb, ga, gb, joints, first,
              step, points, slack, table, mask)  # fmt: skip
    try:
        folder.mkdir(parents=True, exist_ok=True)
        tmp = folder / f"{file.stem}.{os.getpid()}.tmp.npz"
        np.savez(tmp, values=table, masks=mask)
        tmp.replace(file)
    except OSError as exc:
        say(f"self-collision tables cannot be kept in {folder} ({exc}); the next process "
            "tabulates them again", once=f"pairs unwritable {folder}")  # fmt: skip
    return table, mask
