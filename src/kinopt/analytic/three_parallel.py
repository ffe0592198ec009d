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
   subproblem 6, up to four pairs.
2. :math:`q_6`. With :math:`R_{16} = R_1^T R_{06} = R_{234} R_5 R_6`,
   :math:`R(h_6, -q_6) (R_5^T h_2) = R_{16}^T h_2`: subproblem 1 about :math:`-h_6`.
3. :math:`q_{234} = q_2 + q_3 + q_4`: :math:`R_{234} = R_{16} R_6^T R_5^T`, subproblem 1
   about :math:`h_2` on a vector perpendicular to it.
4. :math:`q_3`. :math:`v = R_1^T p_{16} - p_{12} - R_{234}(p_{45} + R_5 p_{56}) = R_2 (p_{23}
   + R_3 p_{34})`, so :math:`\lVert R_3 p_{34} + p_{23} \rVert = \lVert v \rVert`: subproblem
   3, up to two.
5. :math:`q_2` takes :math:`p_{23} + R_3 p_{34}` onto v about :math:`h_2` (subproblem 1), and
   :math:`q_4 = q_{234} - q_2 - q_3`.

Up to 8 solutions. Each comes with a flag: whether every subproblem on its way was exact
(a least-squares step means the target is out of reach along that branch).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from kinopt._validate import FloatArray
from kinopt.analytic.sp1 import perpendicular, rotation, sp1
from kinopt.analytic.sp3 import sp3
from kinopt.analytic.sp6 import sp6
from kinopt.analytic.vec3 import dot, mmt, mtm, mtv, mv

__all__ = ["three_parallel_ik"]

# A subproblem-1 step counts as exact when its residual is below this [m, or for unit
# vectors rad].
EXACT_TOL = 1e-8


@njit(cache=True)
def three_parallel_ik(
    h: FloatArray, p: FloatArray, rt: FloatArray, r: FloatArray, t: FloatArray
) -> tuple[FloatArray, np.ndarray, int]:
    """(q (8, 6), exact (8,), count) for target rotation r (3, 3) and position t (3,);
    h (6, 3) axes, p (7, 3) offsets, rt (3, 3) the tip's rotation at q = 0."""
    out = np.zeros((8, 6))
    exact = np.zeros(8, dtype=np.bool_)
    r06 = mmt(r, rt)
    p16 = t - p[0] - mv(r06, p[6])
    terms_h = np.empty((4, 3))
    terms_k = np.empty((4, 3))
    terms_p = np.empty((4, 3))
    terms_h[0], terms_k[0], terms_p[0] = h[1], -h[0], p16
    terms_h[1], terms_k[1], terms_p[1] = -h[1], h[4], p[5]
    terms_h[2], terms_k[2], terms_p[2] = h[1], -h[0], mv(r06, h[5])
    terms_h[3], terms_k[3], terms_p[3] = -h[1], h[4], h[5]
    d1 = dot(h[1], p[1] + p[2] + p[3] + p[4])
    pairs, npairs = sp6(terms_h, terms_k, terms_p, d1, 0.0)
    x2 = perpendicular(h[1])
    count = 0
    for i in range(npairs):
        q1, q5 = pairs[i, 0], pairs[i, 1]
        r1, r5 = rotation(h[0], q1), rotation(h[4], q5)
        r16 = mtm(r1, r06)
        q6, e6 = sp1(mtv(r5, h[1]), mtv(r16, h[1]), -h[5])
        r6 = rotation(h[5], q6)
        r234 = mmt(mmt(r16, r6), r5)
        q234, e234 = sp1(x2, mv(r234, x2), h[1])
        v = mtv(r1, p16) - p[1] - mv(r234, p[4] + mv(r5, p[5]))
        dv = float(np.sqrt(dot(v, v)))
        t3a, t3b, n3, ok3 = sp3(p[3], -p[2], h[2], dv)
        for j in range(n3):
            q3 = t3a if j == 0 else t3b
            w = p[2] + mv(rotation(h[2], q3), p[3])
            q2, e2 = sp1(w, v, h[1])
            q4 = q234 - q2 - q3
            out[count, 0], out[count, 1], out[count, 2] = q1, q2, q3
            out[count, 3], out[count, 4], out[count, 5] = q4, q5, q6
            exact[count] = ok3 and max(e6, e234, e2) <= EXACT_TOL * (1.0 + dv)
            count += 1
    return out, exact, count
