r"""Joint angles against joint limits, modulo :math:`2\pi`: a revolute joint at q is also at
:math:`q + 2\pi k`, so a solution of the decomposition (angles in :math:`(-\pi, \pi]`)
is in the limits where some copy is.
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["SLACK", "has_copy", "nearest_copy"]

TWO_PI = 2.0 * np.pi
INV_TWO_PI = 1.0 / TWO_PI  # (a product, not a division, in the hot path)
# [rad] a copy this far outside a limit counts (and is clamped onto it): more than the
# decomposition's angles can be off where a URDF's axes meet or are parallel only to ~1e-13
# (Kinova's: ~4e-12 rad), so a configuration on a limit is found; the caller checks the
# clamped angles by FK
SLACK = 1e-9


@njit(cache=True, inline="always")
def _range(v: float, lo: float, hi: float) -> tuple[float, float]:
    """The k with v + 2 pi k within [lo, hi] (SLACK included): (first, last); first > last
    when none; +-inf for a side without a limit (an infinite limit gives an infinite bound
    by IEEE arithmetic: no branch, a few instructions where it is inlined)."""
    return np.ceil((lo - SLACK - v) * INV_TWO_PI), np.floor((hi + SLACK - v) * INV_TWO_PI)


@njit(cache=True)
def has_copy(v: float, lo: float, hi: float) -> bool:
    """Some v + 2 pi k lies within [lo, hi]."""
    first, last = _range(v, lo, hi)
    return first <= last


@njit(cache=True)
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
