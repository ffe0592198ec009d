r"""Joint angles against joint limits, modulo :math:`2\pi`: a revolute joint at q is also at
:math:`q + 2\pi k`, so a solution of the decomposition (angles in :math:`(-\pi, \pi]`)
is in the limits where some copy is.
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["has_copy", "nearest_copy"]

TWO_PI = 2.0 * np.pi
INV_TWO_PI = 1.0 / TWO_PI  # (a product, not a division, in the hot path)
SLACK = 1e-12  # [rad] a copy this far outside a limit counts (and is clamped onto it)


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
def nearest_copy(v: float, lo: float, hi: float, ref: float) -> tuple[float, bool]:
    """(the copy v + 2 pi k within [lo, hi] nearest ref, whether there is one)."""
    if lo <= v <= hi and abs(ref - v) <= np.pi:  # (v is the nearest copy of all, and inside)
        return v, True
    first, last = _range(v, lo, hi)
    if first > last:
        return v, False
    c = v + TWO_PI * min(max(np.round((ref - v) * INV_TWO_PI), first), last)
    return min(max(c, lo), hi), True
