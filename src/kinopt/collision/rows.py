"""What every body set's clearance rows share (the rows of :mod:`kinopt.collision.bodies`'
module text): the buffer b beyond the margin, how far the linearized constraints aim past
it, the broad phase's bound test and the finishing of a row."""

from __future__ import annotations

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray
from kinopt.collision.scene import ROW

__all__ = ["AIM", "BUFFER", "EMPTY_ROWS", "bound_far", "finish_row"]

# Extra clearance [m] the rows ask for beyond the margin (see the module text).
BUFFER = 1e-4
# How far past m' [m] the linearized constraints aim, so that a converged step is >= m'.
AIM = 1e-6
# The rows of no obstacle.
EMPTY_ROWS = np.zeros((0, ROW))


@kernel(inline="always")
def bound_far(obounds: FloatArray, o: int, x0: float, x1: float, x2: float, reach: float) -> bool:
    """True if a sphere of radius ``reach`` about x misses obstacle o's bounding sphere (no
    square root: the broad phase's first test)."""
    d0, d1, d2 = x0 - obounds[o, 0], x1 - obounds[o, 1], x2 - obounds[o, 2]
    lim = reach + obounds[o, 3]
    return d0 * d0 + d1 * d1 + d2 * d2 > lim * lim


@kernel(inline="always")
def finish_row(acc: float, r: FloatArray, jac: FloatArray, row_i: int) -> None:
    """r = sqrt(acc); the accumulated sum_e h_e grad h_e divided by it (the row's gradient)."""
    if acc > 0.0:
        rho = np.sqrt(acc)
        r[row_i] = rho
        for j in range(jac.shape[1]):
            jac[row_i, j] /= rho
    else:
        r[row_i] = 0.0
