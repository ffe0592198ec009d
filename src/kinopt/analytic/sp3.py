r"""Subproblem 3: the rotations about an axis that put a point at a distance from another.

Find every :math:`\theta` with :math:`\lVert R(k, \theta)\, p_1 - p_2 \rVert = d`
(:math:`d \ge 0`), or, where none exists, the :math:`\theta` minimizing
:math:`\lvert\, \lVert R(k, \theta) p_1 - p_2 \rVert - d \,\rvert`.

Derivation. :math:`\lVert R p_1 - p_2 \rVert^2 = \lVert p_1 \rVert^2 + \lVert p_2 \rVert^2
- 2\, p_2^T R p_1` (a rotation keeps lengths), so the equation is

.. math:: p_2^T R(k, \theta)\, p_1 = \tfrac12 (\lVert p_1 \rVert^2 + \lVert p_2 \rVert^2 - d^2),

subproblem 4 (:mod:`kinopt.analytic.sp4`) with :math:`h = p_2`, :math:`p = p_1`. Its
least-squares answer is also this one's: the distance is monotone in :math:`p_2^T R p_1`,
so the angle that brings :math:`p_2^T R p_1` nearest to its target brings the distance
nearest to ``d``.

Returns ``(angle_1, angle_2, count, exact)`` as subproblem 4 does (angles
:math:`(\theta, \cos\theta, \sin\theta)`).
"""

from __future__ import annotations

from kinopt.analytic._jit import compiled
from kinopt.analytic.sp4 import sp4
from kinopt.analytic.vec3 import Angle, Vec, dot

__all__ = ["sp3"]


@compiled(inline="always")
def sp3(p1: Vec, p2: Vec, k: Vec, d: float) -> tuple[Angle, Angle, int, bool]:
    """(angle_1, angle_2, count, exact) of the module text."""
    return sp4(p2, p1, k, 0.5 * (dot(p1, p1) + dot(p2, p2) - d * d))
