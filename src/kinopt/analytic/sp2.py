r"""Subproblem 2: rotations about two axes that take two points to a common point.

Find every :math:`(\theta_1, \theta_2)` with :math:`R(k_1, \theta_1)\, p_1 = R(k_2,
\theta_2)\, p_2` for non-parallel unit axes :math:`k_1, k_2`, or, where none exists, a
least-squares pair.

Derivation. Work with the directions :math:`u_i = p_i / \lVert p_i \rVert` (an exact
solution needs :math:`\lVert p_1 \rVert = \lVert p_2 \rVert`). The common point
:math:`x = R(k_1, \theta_1) u_1 = R(k_2, \theta_2) u_2` keeps each point's height along
its axis and its length:

.. math:: k_1^T x = k_1^T u_1 =: a_1,\qquad k_2^T x = k_2^T u_2 =: a_2,\qquad
          \lVert x \rVert = 1.

Write :math:`x = \alpha k_1 + \beta k_2 + \gamma\, (k_1 \times k_2)`; with
:math:`c = k_1^T k_2` the first two equations are :math:`\alpha + c \beta = a_1`,
:math:`c \alpha + \beta = a_2`, so :math:`\alpha = (a_1 - c a_2) / (1 - c^2)`,
:math:`\beta = (a_2 - c a_1) / (1 - c^2)`, and the third gives
:math:`\gamma^2 = (1 - \alpha^2 - \beta^2 - 2 c \alpha \beta) / (1 - c^2)` (as
:math:`\lVert k_1 \times k_2 \rVert^2 = 1 - c^2`). Two solutions for
:math:`\gamma = \pm\sqrt{\gamma^2}`, one when :math:`\gamma^2 = 0`; when
:math:`\gamma^2 < 0` the two circles miss each other and the least-squares answer takes
:math:`x` along :math:`\alpha k_1 + \beta k_2`, the direction between them. Each angle is
then subproblem 1 (:mod:`kinopt.analytic.sp1`): :math:`\theta_i` takes :math:`u_i` onto
:math:`x` about :math:`k_i`.

Returns ``(angle1_a, angle2_a, angle1_b, angle2_b, count, exact)``: ``count`` (1 or 2)
solutions, the second repeating the first when 1, each angle
:math:`(\theta, \cos\theta, \sin\theta)` (:mod:`kinopt.analytic.vec3`).
"""

from __future__ import annotations

import numpy as np

from kinopt.analytic._jit import compiled
from kinopt.analytic.sp1 import sp1
from kinopt.analytic.vec3 import Angle, Vec, axpy, cross, dot, norm, scale

__all__ = ["sp2"]

# |p1| and |p2| may differ by this relative amount for the solution to count as exact.
LENGTH_TOL = 1e-10


@compiled(inline="always")
def sp2(p1: Vec, p2: Vec, k1: Vec, k2: Vec) -> tuple[Angle, Angle, Angle, Angle, int, bool]:
    """(angle1_a, angle2_a, angle1_b, angle2_b, count, exact) of the module text."""
    n1, n2 = norm(p1), norm(p2)
    u1, u2 = scale(1.0 / n1, p1), scale(1.0 / n2, p2)
    a1, a2, c = dot(k1, u1), dot(k2, u2), dot(k1, k2)
    den = 1.0 - c * c
    alpha = (a1 - c * a2) / den
    beta = (a2 - c * a1) / den
    w = cross(k1, k2)
    base = axpy(alpha, k1, scale(beta, k2))
    g2 = (1.0 - alpha * alpha - beta * beta - 2.0 * c * alpha * beta) / den
    exact = abs(n1 - n2) <= LENGTH_TOL * max(n1, n2)
    if g2 < 0.0:
        exact = exact and g2 >= -1e-14
        x = scale(1.0 / norm(base), base)
        t1, _ = sp1(u1, x, k1)
        t2, _ = sp1(u2, x, k2)
        return t1, t2, t1, t2, 1, exact
    g = float(np.sqrt(g2))
    xa = axpy(g, w, base)
    t1a, _ = sp1(u1, xa, k1)
    t2a, _ = sp1(u2, xa, k2)
    if g == 0.0:
        return t1a, t2a, t1a, t2a, 1, exact
    xb = axpy(-g, w, base)
    t1b, _ = sp1(u1, xb, k1)
    t2b, _ = sp1(u2, xb, k2)
    return t1a, t2a, t1b, t2b, 2, exact
