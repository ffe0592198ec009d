r"""Subproblem 1: the rotation about an axis that takes one point onto another.

Find :math:`\theta` with :math:`R(k, \theta)\, p_1 = p_2`, or, where none exists, the
:math:`\theta` minimizing :math:`\lVert R(k, \theta) p_1 - p_2 \rVert`.

Derivation. :math:`\lVert R p_1 - p_2 \rVert^2 = \lVert p_1 \rVert^2 + \lVert p_2 \rVert^2
- 2\, p_2^T R p_1` and, from the Rodrigues form,

.. math:: p_2^T R(k, \theta) p_1 = (k^T p_1)(k^T p_2) + \cos\theta\; p_2^T (p_1 - k k^T p_1)
          + \sin\theta\; p_2^T (k \times p_1),

so the minimum is at :math:`\theta = \operatorname{atan2}(p_2^T (k \times p_1),\;
p_2^T (p_1 - k k^T p_1))`: one solution, exact when the two points lie on the same circle
about the axis (:math:`k^T p_1 = k^T p_2` and equal distances from it), otherwise the
least-squares one. When :math:`p_1` lies on the axis every :math:`\theta` is as good
(atan2(0, 0) = 0 is returned).

Returns ``(theta, residual)``, the residual :math:`\lVert R(k, \theta) p_1 - p_2 \rVert`
[the points' unit]: zero (to rounding) for an exact solution.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from kinopt._validate import FloatArray
from kinopt.models.serial import rodrigues

__all__ = ["perpendicular", "rotate", "rotation", "sp1"]


@njit(cache=True, inline="always")
def rotate(k: FloatArray, theta: float, p: FloatArray) -> FloatArray:
    """:math:`R(k, \\theta)\\, p` by the Rodrigues form (k a unit vector)."""
    c, s = np.cos(theta), np.sin(theta)
    kp = k[0] * p[0] + k[1] * p[1] + k[2] * p[2]
    out = np.empty(3)
    out[0] = kp * k[0] + c * (p[0] - kp * k[0]) + s * (k[1] * p[2] - k[2] * p[1])
    out[1] = kp * k[1] + c * (p[1] - kp * k[1]) + s * (k[2] * p[0] - k[0] * p[2])
    out[2] = kp * k[2] + c * (p[2] - kp * k[2]) + s * (k[0] * p[1] - k[1] * p[0])
    return out


@njit(cache=True)
def sp1(p1: FloatArray, p2: FloatArray, k: FloatArray) -> tuple[float, float]:
    """(theta [rad], residual) of the module text."""
    kp1 = k[0] * p1[0] + k[1] * p1[1] + k[2] * p1[2]
    cross = np.array([k[1] * p1[2] - k[2] * p1[1], k[2] * p1[0] - k[0] * p1[2],
                      k[0] * p1[1] - k[1] * p1[0]])  # fmt: skip
    along = (
        p2[0] * (p1[0] - kp1 * k[0]) + p2[1] * (p1[1] - kp1 * k[1]) + p2[2] * (p1[2] - kp1 * k[2])
    )
    theta = np.arctan2(p2[0] * cross[0] + p2[1] * cross[1] + p2[2] * cross[2], along)
    r = rotate(k, theta, p1)
    return theta, np.sqrt((r[0] - p2[0]) ** 2 + (r[1] - p2[1]) ** 2 + (r[2] - p2[2]) ** 2)


@njit(cache=True)
def rotation(k: FloatArray, theta: float) -> FloatArray:
    """The (3, 3) matrix :math:`R(k, \\theta)` (k a unit vector; serial.rodrigues)."""
    out = np.empty((3, 3))
    (out[0, 0], out[0, 1], out[0, 2], out[1, 0], out[1, 1], out[1, 2],
     out[2, 0], out[2, 1], out[2, 2]) = rodrigues(k[0], k[1], k[2], theta)  # fmt: skip
    return out


@njit(cache=True)
def perpendicular(k: FloatArray) -> FloatArray:
    """A unit vector perpendicular to the unit vector k."""
    a = np.array([1.0, 0.0, 0.0]) if abs(k[0]) < 0.6 else np.array([0.0, 1.0, 0.0])
    d = a[0] * k[0] + a[1] * k[1] + a[2] * k[2]
    v = a - d * k
    return v / np.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
