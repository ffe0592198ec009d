"""Planar arms' collision bodies: each link of a :class:`~kinopt.PlanarArm` a capsule of one
radius (the segment from its joint to the next, in the plane z = 0), pairs of links two or
more apart checked against each other (:class:`PlanarBodies`); their compiled clearance
rows, smooth constraints and clear masks (the rows of :mod:`kinopt.collision.bodies`'
module text)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray
from kinopt.collision.rows import AIM, BUFFER, EMPTY_ROWS, bound_far, finish_row
from kinopt.collision.scene import (
    BOX,
    CAPSULE,
    CYLINDER,
    HALFSPACE,
    SPHERE,
    Scene,
    obstacle_bounds,
    obstacle_distance,
)
from kinopt.errors import KinoptError
from kinopt.models.planar import PlanarArm

__all__ = [
    "PlanarBodies",
    "PlanarCollision",
    "no_planar_collision",
    "planar_clear_mask",
    "planar_clearance_constraints",
    "planar_clearance_rows",
    "planar_collision_among"
]

class PlanarCollision(NamedTuple):
    """A planar arm's collision data as its compiled clearance rows take it
    (:meth:`PlanarBodies.kernel_data`)."""

    pairs: np.ndarray  # (P, 2) the self-collision pairs of links
    obstacles: FloatArray  # (K, ROW) the scene's obstacles
    floats: FloatArray  # (margin, m', the capsules' radius, 1 where the scene has rows)
    obstacle_bounds: FloatArray  # (K, 4) their bounding spheres


@kernel(inline="always")
def planar_collision_among(coll: PlanarCollision, obstacles: FloatArray,
                           obstacle_bounds: FloatArray) -> PlanarCollision:  # fmt: skip
    """``coll`` among other obstacles (an MPC stage's scene): the same links, new rows."""
    return PlanarCollision(pairs=coll.pairs, obstacles=obstacles, floats=coll.floats,
                           obstacle_bounds=obstacle_bounds)  # fmt: skip


def no_planar_collision() -> PlanarCollision:
    """The collision data of no links and no scene (constraints of a fixed layout, no row)."""
    return PlanarCollision(pairs=np.zeros((0, 2), dtype=np.int64), obstacles=EMPTY_ROWS,
                           floats=np.array([0.0, BUFFER, 0.0, 0.0]),
                           obstacle_bounds=np.zeros((0, 4)))  # fmt: skip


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
    with the links before it (coll: a :class:`PlanarCollision`). Self pairs use a signed
    segment distance: the segments' distance, or, where they cross, minus the shortest
    endpoint-to-segment distance that undoes it."""
    pairs, obstacles, floats = coll.pairs, coll.obstacles, coll.floats
    obounds = coll.obstacle_bounds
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
            if bound_far(obounds, o, m0, m1, 0.0, 0.5 * lengths[i] + radius + need):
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
        finish_row(acc[i], r, jac, i)
    return nearest


@kernel
def planar_clearance_constraints(
    lengths: FloatArray, q: FloatArray, coll: Any, band: float, fixed: bool, a: FloatArray,
    b: FloatArray,
) -> tuple[int, float]:  # fmt: skip
    """As :func:`chain_clearance_constraints` for capsule links: one row per (link,
    obstacle) and per pair within m' + band; a needs (n K + P, n) rows (``fixed``: link i,
    obstacle o at row i K + o, pair t at n K + t, the capped distance elsewhere)."""
    pairs, obstacles, floats = coll.pairs, coll.obstacles, coll.floats
    obounds = coll.obstacle_bounds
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
            if bound_far(obounds, o, m0, m1, 0.0, 0.5 * lengths[i] + radius + need + band):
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
        out[i] = planar_clearance_rows(lengths, configs[i], coll, r, jac) >= coll.floats[0]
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

    def kernel_data(self, scene: Scene, margin: float, self_collision: bool) -> PlanarCollision:
        """The :class:`PlanarCollision` of :func:`planar_clearance_rows`."""
        self.check_scene(scene)
        pairs = self.pairs if self_collision else np.zeros((0, 2), dtype=np.int64)
        return PlanarCollision(
            pairs=np.ascontiguousarray(pairs),
            obstacles=np.ascontiguousarray(scene.rows) if len(scene) else EMPTY_ROWS,
            floats=np.array([margin, margin + BUFFER, float(self.radius),
                             1.0 if len(scene) else 0.0]),
            obstacle_bounds=obstacle_bounds(scene.rows) if len(scene) else np.zeros((0, 4)),
        )

    def clear_mask(self, configs: FloatArray, coll: Any, rows: int) -> np.ndarray:
        """(M,) True where a configuration (M, n) is at least the margin clear (coll: this body
        set's kernel_data)."""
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
