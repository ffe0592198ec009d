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
:mod:`kinopt.analytic.three_parallel`).
"""

from __future__ import annotations

from kinopt._validate import FloatArray
from kinopt.analytic._jit import compiled
from kinopt.analytic.limits import has_copy
from kinopt.analytic.sp1 import sp1
from kinopt.analytic.sp2 import sp2
from kinopt.analytic.sp3 import sp3
from kinopt.analytic.sp4 import sp4
from kinopt.analytic.three_parallel import store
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


@compiled
def _wrist(
    h: FloatArray, r06: Mat, q1: Angle, q2: Angle, q3: Angle, arcs: FloatArray,
    prune: bool, out: FloatArray, count: int,
) -> int:  # fmt: skip
    """Append the (up to two) wrist solutions for (q1, q2, q3) to out; returns the new count."""
    h4, h5, h6 = row(h, 3), row(h, 4), row(h, 5)
    r03 = mm(mm(rotation(row(h, 0), q1), rotation(row(h, 1), q2)), rotation(row(h, 2), q3))
    r36 = mtm(r03, r06)
    a4, a5, b4, b5, n45, _ = sp2(mv(r36, h6), h6, scale(-1.0, h4), h5)
    x = perpendicular(h6)
    r36x = mv(r36, x)
    for j in range(n45):
        q4 = a4 if j == 0 else b4
        q5 = a5 if j == 0 else b5
        if prune and not (has_copy(q4, arcs, 3) and has_copy(q5, arcs, 4)):
            continue
        r45 = mm(rotation(h4, q4), rotation(h5, q5))
        q6, _ = sp1(x, mtv(r45, r36x), h6)
        if prune and not has_copy(q6, arcs, 5):
            continue
        store(out, count, (q1, q2, q3, q4, q5, q6))
        count += 1
    return count


@compiled
def spherical_wrist_ik(
    h: FloatArray, o: FloatArray, c0: Vec, s: Vec, pt: Vec, rt: Mat, position: int, r: Mat,
    t: Vec, arcs: FloatArray, prune: bool, out: FloatArray,
) -> int:  # fmt: skip
    """The number of candidates written into ``out`` (8 CANDIDATE,
    :func:`~kinopt.analytic.three_parallel.store`) for target rotation r and position t;
    h, o the 6 axes and points on them (flat, :func:`~kinopt.analytic.vec3.row`), c0 the
    wrist centre, s the meeting point of axes 1 and 2 (POSITION_INTERSECTING), pt and rt
    the tip's pose at q = 0; with ``prune``, a branch stops at a joint with no copy
    within its limits (``arcs``, flat: :func:`~kinopt.analytic.limits.limit_arcs`)."""
    h1, h2, h3 = row(h, 0), row(h, 1), row(h, 2)
    o1, o2, o3 = row(o, 0), row(o, 1), row(o, 2)
    r06 = mmt(r, rt)
    w = sub(t, mv(r06, sub(pt, c0)))
    c3 = sub(c0, o3)
    count = 0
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
                count = _wrist(h, r06, q1, q2, q3, arcs, prune, out, count)
        return count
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
            count = _wrist(h, r06, q1, q2, q3, arcs, prune, out, count)
    return count
