r"""Subproblem 1: the rotation about an axis that takes one point onto another.

Find :math:`\theta` with :math:`R(k, \theta)\, p_1 = p_2`, or, where none exists, the
:math:`\theta` minimizing :math:`\lVert R(k, \theta) p_1 - p_2 \rVert`.

Derivation. :math:`\lVert R p_1 - p_2 \rVert^2 = \lVert p_1 \rVert^2 + \lVert p_2 \rVert^2
- 2\, p_2^T R p_1` and, from the Rodrigues form,

.. math:: p_2^T R(k, \theta) p_1 = (k^T p_1)(k^T p_2) + \cos\theta\; p_2^T (p_1 - k k^T p_1)
          + \sin\theta\; p_2^T (k \times p_1),

so the minimum is at :math:`\theta = \operatorname{atan2}(p_2^T (k \times p_1),\;
p_2^T (p_1 - k k^T p_1))`, the cosine's term taken as :math:`u_2^T u_1` of the parts
:math:`u_i = p_i - k k^T p_i` off the axis (the same value; a difference of two products
near 1 would lose it where both points lie near the axis, as a nearly straight wrist's):
one solution, exact when the two points lie on the same circle about the axis
(:math:`k^T p_1 = k^T p_2` and equal distances from it), otherwise the least-squares one.
When :math:`p_1` lies on the axis every :math:`\theta` is as good (atan2(0, 0) = 0 is
returned).

Returns ``(angle, residual)``: the angle :math:`(\theta, \cos\theta, \sin\theta)`
(:mod:`kinopt.analytic.vec3`; the cosine and sine are the atan2 pair normalized), the
residual :math:`\lVert R(k, \theta) p_1 - p_2 \rVert` [the points' unit]: zero (to
rounding) for an exact solution.
"""

from __future__ import annotations

from kinopt.analytic._jit import compiled
from kinopt.analytic.vec3 import Angle, Vec, angle_cs, axpy, cross, dot, norm, rotate, sub

__all__ = ["sp1"]


@compiled(inline="always")
def sp1(p1: Vec, p2: Vec, k: Vec) -> tuple[Angle, float]:
    """(angle, residual) of the module text."""
    u1, u2 = axpy(-dot(k, p1), k, p1), axpy(-dot(k, p2), k, p2)  # (the parts off the axis)
    a = angle_cs(dot(u1, u2), dot(u2, cross(k, p1)))
    return a, norm(sub(rotate(k, a, p1), p2))
