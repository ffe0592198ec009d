r"""Subproblem 4: the rotations about an axis that bring a point onto a plane.

Find every :math:`\theta` with :math:`h^T R(k, \theta)\, p = d` (``h`` need not be a unit
vector), or, where none exists, the :math:`\theta` minimizing
:math:`\lvert h^T R(k, \theta) p - d \rvert`.

Derivation. From the Rodrigues form,

.. math:: h^T R(k, \theta)\, p = (h^T k)(k^T p) + A \cos\theta + B \sin\theta,\qquad
          A = h^T (p - k k^T p),\; B = h^T (k \times p),

so with :math:`c = d - (h^T k)(k^T p)`, :math:`\rho = \sqrt{A^2 + B^2}` and
:math:`\varphi = \operatorname{atan2}(B, A)` the equation reads
:math:`\rho \cos(\theta - \varphi) = c`: two solutions
:math:`\theta = \varphi \pm \arccos(c / \rho)` when :math:`\lvert c \rvert \le \rho` (one
when :math:`\lvert c \rvert = \rho`), else the least-squares one, :math:`\theta = \varphi`
for :math:`c > 0` and :math:`\varphi + \pi` for :math:`c < 0` (the extreme of the cosine
nearest to ``c``). When :math:`\rho = 0` the left side does not depend on
:math:`\theta`: one solution, 0, exact only if :math:`c = 0`.

The two angles come as cosine-sine pairs, :math:`(\cos\varphi, \sin\varphi) = (A, B) /
\rho` turned by :math:`\pm\delta` with :math:`\cos\delta = c / \rho`,
:math:`\sin\delta = \sqrt{1 - (c/\rho)^2}` (the addition formulas), and each
:math:`\theta` is the atan2 of its pair: no arccos, and angle and pair agree to rounding.

Returns ``(angle_1, angle_2, count, exact)``: ``count`` solutions (1 or 2; angle_2 repeats
angle_1 when 1), each :math:`(\theta, \cos\theta, \sin\theta)`
(:mod:`kinopt.analytic.vec3`), and whether they solve the equation exactly.
"""

from __future__ import annotations

import numpy as np

from kinopt.analytic._jit import compiled
from kinopt.analytic.vec3 import Angle, Vec, angle_cs, cross, dot

__all__ = ["sp4", "sp4_terms", "turned_pair"]

# |c| may exceed rho by this relative amount (rounding) and still count as the double root.
TANGENT_TOL = 1e-12


@compiled
def sp4_terms(h: Vec, k: Vec, p: Vec) -> tuple[float, float, float]:
    """(e, A, B) with h^T R(k, t) p = e + A cos t + B sin t: e = (h^T k)(k^T p) (module text)."""
    kp, hk = dot(k, p), dot(h, k)
    return hk * kp, dot(h, p) - hk * kp, dot(h, cross(k, p))


@compiled(inline="always")
def turned_pair(cp: float, sp: float, cd: float, sd: float) -> tuple[Angle, Angle]:
    """The angles phi + delta and phi - delta from the cosines and sines of phi (cp, sp)
    and delta (cd, sd), by the addition formulas (module text)."""
    return (angle_cs(cp * cd - sp * sd, sp * cd + cp * sd),
            angle_cs(cp * cd + sp * sd, sp * cd - cp * sd))  # fmt: skip


@compiled(inline="always")
def sp4(h: Vec, p: Vec, k: Vec, d: float) -> tuple[Angle, Angle, int, bool]:
    """(angle_1, angle_2, count, exact) of the module text."""
    e, a, b = sp4_terms(h, k, p)
    c = d - e
    rho = np.sqrt(a * a + b * b)
    scale = abs(d) + abs(e) + rho
    if rho <= 1e-300 or rho <= 1e-15 * scale:
        zero = (0.0, 1.0, 0.0)
        return zero, zero, 1, abs(c) <= 1e-12 * max(scale, 1.0)
    cp, sp = a / rho, b / rho
    ratio = c / rho
    if abs(ratio) < 1.0:
        plus, minus = turned_pair(cp, sp, ratio, np.sqrt((1.0 - ratio) * (1.0 + ratio)))
        return plus, minus, 2, True
    # the double root (|ratio| = 1 to rounding), or the least-squares extreme: phi or phi + pi
    t = angle_cs(cp, sp) if ratio > 0 else angle_cs(-cp, -sp)
    return t, t, 1, abs(ratio) <= 1.0 + TANGENT_TOL
