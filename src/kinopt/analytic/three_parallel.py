r"""Every IK solution of a 6R arm whose axes 2, 3 and 4 are parallel (UR arms), from
subproblems 6, 1 and 3.

Notation of :mod:`kinopt.analytic.structure`: axes :math:`h_i` through points :math:`o_i`,
offsets :math:`p_{i,i+1}`, the tip's rotation :math:`R_T` at q = 0; target :math:`(R, t)`,
:math:`R_{06} = R R_T^T = R_1 \cdots R_6` and
:math:`p_{16} = t - p_{01} - R_{06}\, p_{6T} = R_1 (p_{12} + R_2 p_{23} + R_2 R_3 p_{34}
+ R_{234} p_{45} + R_{234} R_5 p_{56})`, with :math:`R_{234} = R_2 R_3 R_4` a rotation
about :math:`h_2`.

1. :math:`q_1, q_5`. A rotation about :math:`h_2` keeps :math:`h_2^T`, so projecting on
   :math:`h_2` removes joints 2-4:

   .. math:: h_2^T R(-h_1, q_1)\, p_{16} - h_2^T R(h_5, q_5)\, p_{56}
             = h_2^T (p_{12} + p_{23} + p_{34} + p_{45}),\qquad
             h_2^T R(-h_1, q_1) R_{06} h_6 - h_2^T R(h_5, q_5)\, h_6 = 0

   (the second from :math:`h_2^T R_1^T R_{06} = h_2^T R_5 R_6` and :math:`R_6 h_6 = h_6`):
   subproblem 6, up to four pairs. Where axes 5 and 6 meet (UR arms; ``POSITION_MEETING``)
   their points are both taken at the meeting point, :math:`p_{56} = 0`, and the equations
   separate: the first is subproblem 4 for :math:`q_1` (up to two), the second then
   subproblem 4 for :math:`q_5` (up to two each), in closed form. Where :math:`h_6`'s cone
   about :math:`h_5` passes through :math:`h_2` (UR arms: :math:`h_2^T R_5 h_6 =
   \cos(q_5 - \varphi)`), :math:`q_5 - \varphi = \pm\delta` with
   :math:`\cos\delta = h_2^T y`, :math:`\sin\delta = \lVert h_2 \times y \rVert`,
   :math:`y = R_1^T R_{06} h_6` (:func:`_cone_angles`: exact near the straight wrist, where
   subproblem 4's :math:`\sqrt{1 - \cos^2}` is not).
2. :math:`q_6`. With :math:`R_{16} = R_1^T R_{06} = R_{234} R_5 R_6`,
   :math:`R(h_6, -q_6) (R_5^T h_2) = R_{16}^T h_2`: subproblem 1 about :math:`-h_6`.
   **Straight wrist** (axis 6 along :math:`h_2`, :math:`R_5 h_6 = \sigma_6 h_2`: subproblem
   1 is degenerate): :math:`R_5 R_6 = R(h_2, \sigma_6 q_6) R_5`, so only
   :math:`q_{234} + \sigma_6 q_6 = \psi`, the angle of :math:`R_{16} R_5^T` about
   :math:`h_2`, is fixed: a one-parameter family of solutions. ``hint`` (q0's q6) picks
   its member where that puts the wrist in reach (step 4's distance within what joint
   3 allows), else :math:`q_{234}` puts :math:`\lVert v \rVert` in the middle of what
   both joint 3 and the rotation of :math:`u = p_{45} + R_5 p_{56}` about :math:`h_2`
   allow (subproblem 3, the root nearer the hint's), and :math:`q_6 = \sigma_6 (\psi -
   q_{234})`.
3. :math:`q_{234} = q_2 + \sigma_3 q_3 + \sigma_4 q_4` (:math:`\sigma_i = h_i^T h_2 = \pm 1`:
   an axis may point against :math:`h_2`, as a leg's knee does):
   :math:`R_{234} = R_{16} R_6^T R_5^T`, subproblem 1 about :math:`h_2` on a vector
   perpendicular to it.
4. :math:`q_3`. :math:`v = R_1^T p_{16} - p_{12} - R_{234}(p_{45} + R_5 p_{56}) = R_2 (p_{23}
   + R_3 p_{34})`, so :math:`\lVert R_3 p_{34} + p_{23} \rVert = \lVert v \rVert`: subproblem
   3, up to two.
5. :math:`q_2` takes :math:`p_{23} + R_3 p_{34}` onto v about :math:`h_2` (subproblem 1), and
   :math:`q_4 = \sigma_4 (q_{234} - q_2 - \sigma_3 q_3)`.

Up to 8 candidates, written into the first rows of ``out`` (:func:`store`: each angle as
its cosine and sine, :mod:`kinopt.analytic.vec3`, the angles taken from them by the
caller; :math:`q_4` by the addition formulas); a least-squares step on the way (a target
out of reach along that branch) is not flagged here: the caller checks every candidate by
FK (:mod:`kinopt.analytic.kernel`).
"""

from __future__ import annotations

import numpy as np

from kinopt._validate import FloatArray
from kinopt.analytic._jit import compiled
from kinopt.analytic.limits import has_copy
from kinopt.analytic.sp1 import sp1
from kinopt.analytic.sp3 import sp3
from kinopt.analytic.sp4 import sp4, sp4_terms, turned_pair
from kinopt.analytic.sp6 import sp6
from kinopt.analytic.vec3 import (
    Angle,
    Mat,
    Vec,
    add,
    angle_of,
    angle_sum,
    cross,
    dot,
    mmt,
    mtm,
    mtv,
    mv,
    norm,
    perpendicular,
    rotate,
    rotation,
    row,
    scale,
    sub,
)  # fmt: skip

__all__ = [
    "CANDIDATE",
    "PAIRS",
    "POSITION_GENERAL",
    "POSITION_MEETING",
    "SCRATCH",
    "lane",
    "lane_angle",
    "set_lane_angle",
    "store",
    "three_parallel_ik",
]

CANDIDATE = 12  # a candidate's entries in the family kernels' output: cosines, sines
# a family kernel's lanes block: PAIRS lanes a row (three_parallel_ik: a (q1, q5) pair
# each; spherical_wrist_ik: an arm solution (q1, q2, q3) each), SCRATCH floats; this one's rows
PAIRS = 4
C1, S1, C5, S5, C6, S6, C234, S234, VX, VY, VZ = 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10
# q3's roots, then q2 and q4 for each: two rows each (root 0, root 1)
C3, S3, ROOTS, STRAIGHT_ROW, C2, S2, C4, S4 = 11, 13, 15, 16, 17, 19, 21, 23
SCRATCH = PAIRS * 25  # floats of the lanes block
POSITION_GENERAL = 0  # q1, q5 by subproblem 6
POSITION_MEETING = 1  # axes 5 and 6 meet: q1, q5 by subproblem 4 each
# |R5^T h2 x h6| below this: a straight wrist (module text; above it subproblem 1's q6 may be
# far off, q234 makes up for it: the pose is right to ~1e-16 / STRAIGHT x that)
STRAIGHT = 1e-12


@compiled(inline="always")
def store(out: FloatArray, i: int, a: tuple[Angle, Angle, Angle, Angle, Angle, Angle]) -> None:
    """Candidate i's six angles into out (flat, CANDIDATE = 12 entries a candidate) as their
    cosines, then their sines (entries 12 i + 0-5, 6-11): the caller takes the angles from
    them, all candidates together (:func:`kinopt.analytic.kernel._solutions`), so the
    decomposition computes no angle it does not use (no atan2 but in :func:`has_copy`
    for a joint whose range is narrower than 2 pi)."""
    at = CANDIDATE * i
    for j in range(6):
        out[at + j], out[at + 6 + j] = a[j][1], a[j][2]


@compiled(inline="always")
def _put_pair(pairs: FloatArray, i: int, c1: float, s1: float, c5: float, s5: float) -> None:
    """Pair i's cosines and sines into lane i's rows C1, S1, C5, S5."""
    pairs[PAIRS * C1 + i], pairs[PAIRS * S1 + i] = c1, s1
    pairs[PAIRS * C5 + i], pairs[PAIRS * S5 + i] = c5, s5


@compiled(inline="always")
def _cone_angles(a: float, b: float, cos: float, sin: float) -> tuple[Angle, Angle, int]:
    """The angles t with a cos t + b sin t = cos (a^2 + b^2 = 1: t = phi +- delta, phi the
    angle of (a, b)), delta's sine given as ``sin`` >= 0 (not from 1 - cos^2: exact near a
    double root); one where sin is 0."""
    r = np.sqrt(cos * cos + sin * sin)
    plus, minus = turned_pair(a, b, cos / r, sin / r)
    return plus, minus, 1 if sin == 0.0 else 2


@compiled
def _pairs(
    h: FloatArray, p: FloatArray, r06: Mat, p16: Vec, position: int, pairs: FloatArray
) -> int:
    """Step 1: the (q1, q5) pairs into the first four rows of the lanes block ``pairs``
    (:func:`three_parallel_ik`: pair i in lane i; the cosine and sine of q1, then of q5;
    no angle: the caller uses none, and one stored would be computed); returns how many."""
    h1, h2, h5, h6 = row(h, 0), row(h, 1), row(h, 4), row(h, 5)
    m1 = scale(-1.0, h1)
    d1 = dot(h2, add(add(row(p, 1), row(p, 2)), add(row(p, 3), row(p, 4))))
    r06h6 = mv(r06, h6)
    count = 0
    if position == POSITION_MEETING:
        e5, c5, s5 = sp4_terms(h2, h5, h6)
        # (h6's cone about h5 through h2, as UR arms': h2^T R5 h6 = cos(q5 - phi) exactly,
        # so the sine of q5 - phi is |h2 x R1^T R06 h6|, exact where the cosine is near 1)
        through = abs(e5) <= 1e-15 and abs(c5 * c5 + s5 * s5 - 1.0) <= 1e-15
        a1, b1, n1, _ = sp4(h2, p16, m1, d1)
        for i in range(n1):
            q1 = a1 if i == 0 else b1
            r1h2 = rotate(h1, q1, h2)
            d5 = dot(r1h2, r06h6)  # h2^T R1^T R06 h6 = (R1 h2)^T R06 h6
            if through:
                a5, b5, n5 = _cone_angles(c5, s5, d5, norm(cross(r1h2, r06h6)))
            else:
                a5, b5, n5, _ = sp4(h2, h6, h5, d5)
            for j in range(n5):
                q5 = a5 if j == 0 else b5
                _put_pair(pairs, count, q1[1], q1[2], q5[1], q5[2])
                count += 1
        return count
    m2 = scale(-1.0, h2)
    found, count = sp6((h2, m2, h2, m2), (m1, h5, m1, h5), (p16, row(p, 5), r06h6, h6), d1, 0.0)
    for i in range(count):
        a, b = found[i, 0], found[i, 1]
        _put_pair(pairs, i, np.cos(a), np.sin(a), np.cos(b), np.sin(b))
    return count


@compiled
def _squared_range(c: Vec, k: Vec, p: Vec) -> tuple[float, float]:
    """The least and greatest :math:`\\lVert c + R(k, \\theta) p \\rVert^2` over theta
    (:math:`\\lVert c \\rVert^2 + \\lVert p \\rVert^2 + 2 c^T R p`, subproblem 4's terms)."""
    e, a, b = sp4_terms(c, k, p)
    rho, base = np.sqrt(a * a + b * b), dot(c, c) + dot(p, p) + 2.0 * e
    return base - 2.0 * rho, base + 2.0 * rho


@compiled
def _straight_wrist(
    h2: Vec, h3: Vec, h6: Vec, p23: Vec, p34: Vec, r16: Mat, r5: Mat, u: Vec, w: Vec, x2: Vec,
    hint: float,
) -> tuple[Angle, Angle]:  # fmt: skip
    """(q6, q234) of the straight wrist (module text, step 2): u = p45 + R5 p56, w =
    R1^T p16 - p12 (so v = w - R234 u), x2 a unit vector perpendicular to h2."""
    s6 = 1.0 if dot(h2, mv(r5, h6)) > 0.0 else -1.0
    psi, _ = sp1(x2, mv(mmt(r16, r5), x2), h2)
    q6 = angle_of(hint)
    q234 = angle_sum(psi, q6, -s6)
    lo3, hi3 = _squared_range(p23, h3, p34)  # (what joint 3 reaches: |p23 + R3 p34|^2)
    v = sub(w, mv(rotation(h2, q234), u))
    slack = 1e-12 * hi3  # (a straight elbow too: at the end of joint 3's reach, to rounding)
    if lo3 - slack <= dot(v, v) <= hi3 + slack:
        return q6, q234
    lo2, hi2 = _squared_range(w, h2, scale(-1.0, u))  # (|w - R234 u|^2 over q234)
    middle = 0.5 * (max(lo3, lo2) + min(hi3, hi2))
    a, b, n, _ = sp3(u, w, h2, np.sqrt(max(middle, 0.0)))
    if n == 2 and abs(np.sin(0.5 * (b[0] - q234[0]))) < abs(np.sin(0.5 * (a[0] - q234[0]))):
        a = b  # (the root nearer the hint's q234)
    q6 = angle_sum(psi, a, -1.0)
    if s6 < 0.0:
        q6 = (-q6[0], q6[1], -q6[2])
    return q6, a


@compiled(inline="always")
def lane(lanes: FloatArray, row: int, c: int) -> float:
    """Lane c's entry of a row of the lanes block."""
    return lanes[PAIRS * row + c]


@compiled(inline="always")
def lane_angle(lanes: FloatArray, cos_row: int, sin_row: int, c: int) -> Angle:
    """Lane c's angle of its cosine and sine rows (the angle slot unused: 0)."""
    return (0.0, lanes[PAIRS * cos_row + c], lanes[PAIRS * sin_row + c])


@compiled(inline="always")
def set_lane_angle(lanes: FloatArray, cos_row: int, sin_row: int, c: int, a: Angle) -> None:
    """The cosine and sine of the angle a into lane c of its rows."""
    lanes[PAIRS * cos_row + c], lanes[PAIRS * sin_row + c] = a[1], a[2]


@compiled(inline="always")
def _frames(
    lanes: FloatArray, c: int, h1: Vec, h5: Vec, r06: Mat, p16: Vec, p12: Vec, p45: Vec,
    p56: Vec,
) -> tuple[Mat, Mat, Vec, Vec]:  # fmt: skip
    """Lane c's R5, R16 = R1^T R06, u = p45 + R5 p56 and w = R1^T p16 - p12 (module text)."""
    r1 = rotation(h1, lane_angle(lanes, C1, S1, c))
    r5 = rotation(h5, lane_angle(lanes, C5, S5, c))
    return r5, mtm(r1, r06), add(p45, mv(r5, p56)), sub(mtv(r1, p16), p12)


@compiled(inline="always")
def _wrist_and_elbow(
    lanes: FloatArray, c: int, q6: Angle, q234: Angle, r234: Mat, u: Vec, w: Vec, p23: Vec,
    p34: Vec, h3: Vec,
) -> None:  # fmt: skip
    """Steps 3-4's results for lane c: q6, q234, v and q3's roots with their count."""
    v = sub(w, mv(r234, u))
    a3, b3, n3, _ = sp3(p34, scale(-1.0, p23), h3, norm(v))
    set_lane_angle(lanes, C6, S6, c, q6)
    set_lane_angle(lanes, C234, S234, c, q234)
    lanes[PAIRS * VX + c], lanes[PAIRS * VY + c], lanes[PAIRS * VZ + c] = v
    set_lane_angle(lanes, C3, S3, c, a3)
    set_lane_angle(lanes, C3 + 1, S3 + 1, c, b3)
    lanes[PAIRS * ROOTS + c] = n3


@compiled
def three_parallel_ik(
    h: FloatArray, p: FloatArray, rt: Mat, r: Mat, t: Vec, position: int, arcs: FloatArray,
    prune: bool, hint: float, lanes: FloatArray, out: FloatArray,
) -> int:  # fmt: skip
    """The number of candidates written into ``out`` (8 CANDIDATE, :func:`store`) for
    target rotation r and position t; h the 6 axes, p the 7 offsets (flat, :func:`row`;
    p56 = 0 for POSITION_MEETING), rt the tip's rotation at q = 0; ``hint`` the q6 a
    straight wrist takes where it can (q0's); ``lanes`` (SCRATCH) scratch; with ``prune``,
    a branch is dropped at a joint with no copy within its limits (``arcs``, flat:
    :func:`~kinopt.analytic.limits.limit_arcs`).

    Steps 2-5 run on every (q1, q5) pair at once, a pair a lane (rows of PAIRS floats at
    offsets known when compiling: loops of PAIRS trips over them compile to vector
    instructions, the pairs' arithmetic side by side instead of one pair after another);
    a straight wrist's lane is done again alone (:func:`_straight_wrist`), and the pruning
    and the candidates' order (pair by pair, root by root) come after, lane by lane."""
    h1, h2, h3, h5, h6 = row(h, 0), row(h, 1), row(h, 2), row(h, 4), row(h, 5)
    p12, p23, p34, p45, p56 = row(p, 1), row(p, 2), row(p, 3), row(p, 4), row(p, 5)
    r06 = mmt(r, rt)
    p16 = sub(sub(t, row(p, 0)), mv(r06, row(p, 6)))
    npairs = _pairs(h, p, r06, p16, position, lanes)
    for c in range(npairs, PAIRS):  # (no pair: finite values, not read)
        _put_pair(lanes, c, 1.0, 0.0, 1.0, 0.0)
    x2 = perpendicular(h2)
    m6 = scale(-1.0, h6)
    s3, s4 = np.sign(dot(h3, h2)), np.sign(dot(row(h, 3), h2))  # (along h2 or against it)
    for c in range(PAIRS):  # (steps 2-4, every lane)
        r5, r16, u, w = _frames(lanes, c, h1, h5, r06, p16, p12, p45, p56)
        a6 = mtv(r5, h2)
        off = cross(a6, h6)
        lanes[PAIRS * STRAIGHT_ROW + c] = 1.0 if dot(off, off) <= STRAIGHT * STRAIGHT else 0.0
        q6, _ = sp1(a6, mtv(r16, h2), m6)
        r234 = mmt(mmt(r16, rotation(h6, q6)), r5)
        q234, _ = sp1(x2, mv(r234, x2), h2)
        _wrist_and_elbow(lanes, c, q6, q234, r234, u, w, p23, p34, h3)
    for c in range(npairs):  # (a straight wrist's lane again: its own q6 and q234)
        if lanes[PAIRS * STRAIGHT_ROW + c] != 0.0:
            r5, r16, u, w = _frames(lanes, c, h1, h5, r06, p16, p12, p45, p56)
            q6, q234 = _straight_wrist(h2, h3, h6, p23, p34, r16, r5, u, w, x2, hint)
            _wrist_and_elbow(lanes, c, q6, q234, rotation(h2, q234), u, w, p23, p34, h3)
    for j in range(2):  # (step 5 for root j of every lane: q2, then q4)
        for c in range(PAIRS):
            q3 = lane_angle(lanes, C3 + j, S3 + j, c)
            v = (lane(lanes, VX, c), lane(lanes, VY, c), lane(lanes, VZ, c))
            q2, _ = sp1(add(p23, rotate(h3, q3, p34)), v, h2)
            # q4 = s4 (q234 - q2 - s3 q3)
            q4 = angle_sum(angle_sum(lane_angle(lanes, C234, S234, c), q2, -1.0), q3, -s3)
            set_lane_angle(lanes, C2 + j, S2 + j, c, q2)
            set_lane_angle(lanes, C4 + j, S4 + j, c, (0.0, q4[1], s4 * q4[2]))
    count = 0
    for c in range(npairs):
        q1, q5 = lane_angle(lanes, C1, S1, c), lane_angle(lanes, C5, S5, c)
        q6 = lane_angle(lanes, C6, S6, c)
        if prune and not (has_copy(q1, arcs, 0) and has_copy(q5, arcs, 4)
                          and has_copy(q6, arcs, 5)):  # fmt: skip
            continue
        for j in range(int(lane(lanes, ROOTS, c))):
            q2, q3 = lane_angle(lanes, C2 + j, S2 + j, c), lane_angle(lanes, C3 + j, S3 + j, c)
            q4 = lane_angle(lanes, C4 + j, S4 + j, c)
            if prune and not (has_copy(q2, arcs, 1) and has_copy(q3, arcs, 2)
                              and has_copy(q4, arcs, 3)):  # fmt: skip
                continue
            store(out, count, (q1, q2, q3, q4, q5, q6))
            count += 1
    return count
