r"""Every IK solution of a 6R arm with a spherical wrist (axes 4, 5, 6 meeting in one point
:math:`c_0`), from subproblems 3, 2, 4 and 1.

Notation of :mod:`kinopt.analytic.structure`; target :math:`(R, t)`,
:math:`R_{06} = R R_T^T = R_1 \cdots R_6`, :math:`p_T` the tip's position at q = 0. Joints
4-6 turn about lines through the wrist centre, so its position
:math:`w = t - R_{06} (p_T - c_0)` is set by joints 1-3 alone:

**Joints 1-3, axes 1 and 2 meeting at s** (a point neither joint moves):
:math:`w - s = R_1 R_2\, u(q_3)` with :math:`u(q_3) = o_3 - s + R_3 (c_0 - o_3)`.
Lengths give :math:`\lVert R_3 (c_0 - o_3) - (s - o_3) \rVert = \lVert w - s \rVert`
(subproblem 3, up to two :math:`q_3`), then :math:`R(-h_1, q_1)(w - s) = R(h_2, q_2)\, u`
(subproblem 2, up to two :math:`(q_1, q_2)`).

**Joints 1-3, axes 2 and 3 parallel**: rotations about :math:`h_2` keep :math:`h_2^T`, so
:math:`h_2^T R(-h_1, q_1)(w - o_1) = h_2^T (c_0 - o_1)` (subproblem 4, up to two
:math:`q_1`); with :math:`v = R_1^T (w - o_1) - (o_2 - o_1) = R_2 ((o_3 - o_2) + R_3
(c_0 - o_3))`, lengths give :math:`q_3` (subproblem 3, up to two) and subproblem 1 gives
:math:`q_2`.

**Joints 4-6**: :math:`R_{36} = (R_1 R_2 R_3)^T R_{06} = R_4 R_5 R_6` and
:math:`R_6 h_6 = h_6`, so :math:`R(-h_4, q_4) R_{36} h_6 = R(h_5, q_5)\, h_6` (subproblem 2,
up to two :math:`(q_4, q_5)`), then :math:`q_6` takes a vector x perpendicular to
:math:`h_6` onto :math:`R_5^T R_4^T R_{36}\, x` (subproblem 1).

Up to 8 candidates, written into the first rows of ``out`` (each angle as its cosine and
sine, :func:`kinopt.analytic.three_parallel.store`; checked by the caller, as in
:mod:`kinopt.analytic.three_parallel`). The arm's up to four (q1, q2, q3) are found one
after another; the wrist's steps run on all of them at once, one a lane (rows of PAIRS
floats at offsets known when compiling: vector instructions).
"""

from __future__ import annotations

from kinopt._validate import FloatArray
from kinopt.analytic._jit import compiled
from kinopt.analytic.limits import has_copy
from kinopt.analytic.sp1 import sp1
from kinopt.analytic.sp2 import sp2
from kinopt.analytic.sp3 import sp3
from kinopt.analytic.sp4 import sp4
from kinopt.analytic.three_parallel import (
    PAIRS,
    SCRATCH,
    lane,
    lane_angle,
    set_lane_angle,
    store,
)  # fmt: skip
from kinopt.analytic.vec3 import (
    Angle,
    Mat,
    Vec,
    add,
    dot,
    mm,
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

__all__ = ["POSITION_INTERSECTING", "POSITION_PARALLEL", "spherical_wrist_ik"]

POSITION_INTERSECTING = 0  # axes 1 and 2 meet
POSITION_PARALLEL = 1  # axes 2 and 3 parallel
# the lanes block's rows (three_parallel's block: an arm solution a lane): q1, q2, q3, then
# the wrist's two (q4, q5) roots (two rows each: root 0, root 1), their count, R36 x and q6
C1, S1, C2, S2, C3, S3, C4, S4, C5, S5, ROOTS, RX, C6, S6 = (
    0, 1, 2, 3, 4, 5, 6, 8, 10, 12, 14, 15, 18, 20
)  # fmt: skip
assert PAIRS * (S6 + 2) <= SCRATCH


@compiled(inline="always")
def _put_arm(lanes: FloatArray, i: int, q1: Angle, q2: Angle, q3: Angle) -> None:
    """Arm solution i's cosines and sines into lane i."""
    set_lane_angle(lanes, C1, S1, i, q1)
    set_lane_angle(lanes, C2, S2, i, q2)
    set_lane_angle(lanes, C3, S3, i, q3)


@compiled
def _wrists(
    h: FloatArray, r06: Mat, arcs: FloatArray, prune: bool, lanes: FloatArray, arms: int,
    out: FloatArray,
) -> int:  # fmt: skip
    """The candidates of the first ``arms`` lanes' arm solutions into out (the module text's
    joints 4-6, every lane at once, then the pruning and the candidates' order, arm by arm,
    root by root); returns how many."""
    h1, h2, h3, h4, h5, h6 = row(h, 0), row(h, 1), row(h, 2), row(h, 3), row(h, 4), row(h, 5)
    m4 = scale(-1.0, h4)
    x = perpendicular(h6)
    one = (0.0, 1.0, 0.0)
    for c in range(arms, PAIRS):  # (no arm solution: finite values, not read)
        _put_arm(lanes, c, one, one, one)
    for c in range(PAIRS):  # ((q4, q5) by subproblem 2, every lane)
        q1, q2 = lane_angle(lanes, C1, S1, c), lane_angle(lanes, C2, S2, c)
        r03 = mm(mm(rotation(h1, q1), rotation(h2, q2)), rotation(h3, lane_angle(lanes, C3, S3, c)))
        r36 = mtm(r03, r06)
        a4, a5, b4, b5, n45, _ = sp2(mv(r36, h6), h6, m4, h5)
        set_lane_angle(lanes, C4, S4, c, a4)
        set_lane_angle(lanes, C5, S5, c, a5)
        set_lane_angle(lanes, C4 + 1, S4 + 1, c, b4)
        set_lane_angle(lanes, C5 + 1, S5 + 1, c, b5)
        lanes[PAIRS * ROOTS + c] = n45
        lanes[PAIRS * RX + c], lanes[PAIRS * (RX + 1) + c], lanes[PAIRS * (RX + 2) + c] = mv(r36, x)
    for j in range(2):  # (q6 for root j of every lane)
        for c in range(PAIRS):
            q4, q5 = lane_angle(lanes, C4 + j, S4 + j, c), lane_angle(lanes, C5 + j, S5 + j, c)
            r45 = mm(rotation(h4, q4), rotation(h5, q5))
            r36x = (lane(lanes, RX, c), lane(lanes, RX + 1, c), lane(lanes, RX + 2, c))
            q6, _ = sp1(x, mtv(r45, r36x), h6)
            set_lane_angle(lanes, C6 + j, S6 + j, c, q6)
    count = 0
    for c in range(arms):
        q1, q2 = lane_angle(lanes, C1, S1, c), lane_angle(lanes, C2, S2, c)
        q3 = lane_angle(lanes, C3, S3, c)
        for j in range(int(lane(lanes, ROOTS, c))):
            q4, q5 = lane_angle(lanes, C4 + j, S4 + j, c), lane_angle(lanes, C5 + j, S5 + j, c)
            q6 = lane_angle(lanes, C6 + j, S6 + j, c)
            if prune and not (has_copy(q4, arcs, 3) and has_copy(q5, arcs, 4)
                              and has_copy(q6, arcs, 5)):  # fmt: skip
                continue
            store(out, count, (q1, q2, q3, q4, q5, q6))
            count += 1
    return count


@compiled
def spherical_wrist_ik(
    h: FloatArray, o: FloatArray, c0: Vec, s: Vec, pt: Vec, rt: Mat, position: int, r: Mat,
    t: Vec, arcs: FloatArray, prune: bool, lanes: FloatArray, out: FloatArray,
) -> int:  # fmt: skip
    """The number of candidates written into ``out`` (8 CANDIDATE,
    :func:`~kinopt.analytic.three_parallel.store`) for target rotation r and position t;
    h, o the 6 axes and points on them (flat, :func:`~kinopt.analytic.vec3.row`), c0 the
    wrist centre, s the meeting point of axes 1 and 2 (POSITION_INTERSECTING), pt and rt
    the tip's pose at q = 0; ``lanes`` (three_parallel.SCRATCH) scratch; with ``prune``, a
    branch stops at a joint with no copy within its limits (``arcs``, flat:
    :func:`~kinopt.analytic.limits.limit_arcs`)."""
    h1, h2, h3 = row(h, 0), row(h, 1), row(h, 2)
    o1, o2, o3 = row(o, 0), row(o, 1), row(o, 2)
    r06 = mmt(r, rt)
    w = sub(t, mv(r06, sub(pt, c0)))
    c3 = sub(c0, o3)
    arms = 0
    if position == POSITION_INTERSECTING:
        ws = sub(w, s)
        a3, b3, n3, _ = sp3(c3, sub(s, o3), h3, norm(ws))
        for i in range(n3):
            q3 = a3 if i == 0 else b3
            if prune and not has_copy(q3, arcs, 2):
                continue
            u = add(sub(o3, s), rotate(h3, q3, c3))
            a1, a2, b1, b2, n12, _ = sp2(ws, u, scale(-1.0, h1), h2)
            for j in range(n12):
                q1 = a1 if j == 0 else b1
                q2 = a2 if j == 0 else b2
                if prune and not (has_copy(q1, arcs, 0) and has_copy(q2, arcs, 1)):
                    continue
                _put_arm(lanes, arms, q1, q2, q3)
                arms += 1
        return _wrists(h, r06, arcs, prune, lanes, arms, out)
    w1, o21 = sub(w, o1), sub(o2, o1)
    a1, b1, n1, _ = sp4(h2, w1, scale(-1.0, h1), dot(h2, sub(c0, o1)))
    for i in range(n1):
        q1 = a1 if i == 0 else b1
        if prune and not has_copy(q1, arcs, 0):
            continue
        v = sub(mtv(rotation(h1, q1), w1), o21)
        a3, b3, n3, _ = sp3(c3, sub(o2, o3), h3, norm(v))
        for j in range(n3):
            q3 = a3 if j == 0 else b3
            q2, _ = sp1(add(sub(o3, o2), rotate(h3, q3, c3)), v, h2)
            if prune and not (has_copy(q2, arcs, 1) and has_copy(q3, arcs, 2)):
                continue
            _put_arm(lanes, arms, q1, q2, q3)
            arms += 1
    return _wrists(h, r06, arcs, prune, lanes, arms, out)
