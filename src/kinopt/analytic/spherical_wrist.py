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

Up to 8 solutions, each with a flag: whether every subproblem on its way was exact.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from kinopt._validate import FloatArray
from kinopt.analytic.sp1 import perpendicular, rotation, sp1
from kinopt.analytic.sp2 import sp2
from kinopt.analytic.sp3 import sp3
from kinopt.analytic.sp4 import sp4
from kinopt.analytic.vec3 import dot, mm, mmt, mtm, mtv, mv

__all__ = ["POSITION_INTERSECTING", "POSITION_PARALLEL", "spherical_wrist_ik"]

POSITION_INTERSECTING = 0  # axes 1 and 2 meet
POSITION_PARALLEL = 1  # axes 2 and 3 parallel
EXACT_TOL = 1e-8


@njit(cache=True)
def _wrist(
    h: FloatArray, r06: FloatArray, q: FloatArray, out: FloatArray, exact: np.ndarray,
    count: int, ok: bool,
) -> int:  # fmt: skip
    """Append the (up to two) wrist solutions for q[:3] to out; returns the new count."""
    r03 = mm(mm(rotation(h[0], q[0]), rotation(h[1], q[1])), rotation(h[2], q[2]))
    r36 = mtm(r03, r06)
    t4a, t5a, t4b, t5b, n45, ok45 = sp2(mv(r36, h[5]), h[5], -h[3], h[4])
    x = perpendicular(h[5])
    for j in range(n45):
        q4 = t4a if j == 0 else t4b
        q5 = t5a if j == 0 else t5b
        r45 = mm(rotation(h[3], q4), rotation(h[4], q5))
        q6, e6 = sp1(x, mtv(r45, mv(r36, x)), h[5])
        out[count, 0], out[count, 1], out[count, 2] = q[0], q[1], q[2]
        out[count, 3], out[count, 4], out[count, 5] = q4, q5, q6
        exact[count] = ok and ok45 and e6 <= EXACT_TOL
        count += 1
    return count


@njit(cache=True)
def spherical_wrist_ik(
    h: FloatArray, o: FloatArray, c0: FloatArray, s: FloatArray, pt: FloatArray,
    rt: FloatArray, position: int, r: FloatArray, t: FloatArray,
) -> tuple[FloatArray, np.ndarray, int]:  # fmt: skip
    """(q (8, 6), exact (8,), count) for target rotation r (3, 3) and position t (3,); h, o
    (6, 3) axes and points on them, c0 the wrist centre, s the meeting point of axes 1 and
    2 (POSITION_INTERSECTING), pt and rt the tip's pose at q = 0."""
    out = np.zeros((8, 6))
    exact = np.zeros(8, dtype=np.bool_)
    r06 = mmt(r, rt)
    w = t - mv(r06, pt - c0)
    q = np.zeros(3)
    count = 0
    if position == POSITION_INTERSECTING:
        ws = w - s
        dist = float(np.sqrt(dot(ws, ws)))
        t3a, t3b, n3, ok3 = sp3(c0 - o[2], s - o[2], h[2], dist)
        for i in range(n3):
            q[2] = t3a if i == 0 else t3b
            u = o[2] - s + mv(rotation(h[2], q[2]), c0 - o[2])
            t1a, t2a, t1b, t2b, n12, ok12 = sp2(ws, u, -h[0], h[1])
            for j in range(n12):
                q[0] = t1a if j == 0 else t1b
                q[1] = t2a if j == 0 else t2b
                count = _wrist(h, r06, q, out, exact, count, ok3 and ok12)
        return out, exact, count
    t1a, t1b, n1, ok1 = sp4(h[1], w - o[0], -h[0], dot(h[1], c0 - o[0]))
    for i in range(n1):
        q[0] = t1a if i == 0 else t1b
        v = mtv(rotation(h[0], q[0]), w - o[0]) - (o[1] - o[0])
        dv = float(np.sqrt(dot(v, v)))
        t3a, t3b, n3, ok3 = sp3(c0 - o[2], o[1] - o[2], h[2], dv)
        for j in range(n3):
            q[2] = t3a if j == 0 else t3b
            q[1], e2 = sp1(o[2] - o[1] + mv(rotation(h[2], q[2]), c0 - o[2]), v, h[1])
            count = _wrist(h, r06, q, out, exact, count, ok1 and ok3 and e2 <= EXACT_TOL * (1 + dv))
    return out, exact, count
