r"""Joint angles against joint limits, modulo :math:`2\pi`: a revolute joint at q is also at
:math:`q + 2\pi k`, so a solution of the decomposition (angles in :math:`(-\pi, \pi]`)
is in the limits where some copy is.
"""

from __future__ import annotations

import numpy as np

from kinopt._validate import FloatArray
from kinopt.analytic._jit import compiled
from kinopt.analytic.vec3 import Angle

__all__ = ["SLACK", "has_copy", "limit_arcs", "nearest_copy"]

TWO_PI = 2.0 * np.pi
INV_TWO_PI = 1.0 / TWO_PI  # (a product, not a division, in the hot path)
# [rad] a copy this far outside a limit counts (and is clamped onto it): more than the
# decomposition's angles can be off where a URDF's axes meet or are parallel only to ~1e-13
# (Kinova's: ~4e-12 rad), so a configuration on a limit is found; the caller checks the
# clamped angles by FK
SLACK = 1e-9
# has_copy's allowance for the rounding of its dot product and of cos(w + SLACK): a
# direction this close to an arc's end passes (the angle then decides)
ARC_ROUNDING = 1e-15


@compiled(inline="always")
def _range(v: float, lo: float, hi: float) -> tuple[float, float]:
    """The k with v + 2 pi k within [lo, hi] (SLACK included): (first, last); first > last
    when none; +-inf for a side without a limit (an infinite limit gives an infinite bound
    by IEEE arithmetic: no branch, a few instructions where it is inlined)."""
    return np.ceil((lo - SLACK - v) * INV_TWO_PI), np.floor((hi + SLACK - v) * INV_TWO_PI)


def limit_arcs(lower: FloatArray, upper: FloatArray) -> FloatArray:
    """(k, 3) each joint's range [lo - SLACK, hi + SLACK] as the arc of the unit circle its
    copies cover: :math:`(\\cos m, \\sin m, \\cos(w + \\mathrm{SLACK}) - \\mathrm{ARC\\_ROUNDING})`,
    m the range's middle and w its half width (:func:`has_copy`); the last entry -2 (every
    direction passes) where the range spans 2 pi or a side has no limit."""
    lo, hi = np.asarray(lower, dtype=np.float64), np.asarray(upper, dtype=np.float64)
    arcs = np.empty((lo.shape[0], 3))
    arcs[:] = (1.0, 0.0, -2.0)
    narrow = np.isfinite(lo) & np.isfinite(hi)
    narrow[narrow] = hi[narrow] - lo[narrow] + 2.0 * SLACK < TWO_PI
    middle, half = 0.5 * (lo[narrow] + hi[narrow]), 0.5 * (hi[narrow] - lo[narrow])
    arcs[narrow, 0], arcs[narrow, 1] = np.cos(middle), np.sin(middle)
    arcs[narrow, 2] = np.cos(half + SLACK) - ARC_ROUNDING
    return arcs


@compiled(inline="always")
def has_copy(a: Angle, arcs: FloatArray, j: int) -> bool:
    """Some copy of the angle a (:mod:`~kinopt.analytic.vec3`) lies within joint j's range
    (SLACK included), from its direction alone: a copy is within [m - w, m + w] (w < pi)
    where :math:`\\cos(\\theta - m) = \\cos\\theta \\cos m + \\sin\\theta \\sin m \\ge
    \\cos w` (``arcs``: :func:`limit_arcs`, flat). No angle is needed (the decomposition
    computes none it does not return), and the test errs on the side of keeping: by
    ARC_ROUNDING a direction at the arc's end to rounding passes, and
    :func:`nearest_copy` decides on the angle."""
    at = 3 * j
    return a[1] * arcs[at] + a[2] * arcs[at + 1] >= arcs[at + 2]


@compiled
def nearest_copy(v: float, lo: float, hi: float, ref: float) -> tuple[float, float, bool]:
    """(the copy v + 2 pi k within [lo, hi] nearest ref, clamped onto [lo, hi]; the clamp
    it took (0 unless the copy lay within SLACK outside); whether there is one)."""
    if lo <= v <= hi and abs(ref - v) <= np.pi:  # (v is the nearest copy of all, and inside)
        return v, 0.0, True
    first, last = _range(v, lo, hi)
    if first > last:
        return v, 0.0, False
    c = v + TWO_PI * min(max(np.round((ref - v) * INV_TWO_PI), first), last)
    inside = min(max(c, lo), hi)
    return inside, inside - c, True
