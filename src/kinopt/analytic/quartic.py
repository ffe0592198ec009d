r"""The real roots of a polynomial of degree at most 4 (subproblem 6's resultant).

Roots are the eigenvalues of the companion matrix of the polynomial made monic (after
dropping leading coefficients that vanish relative to the largest), kept where their
imaginary part is small, then polished by Newton steps on the polynomial itself, which
makes a simple root exact to rounding. A double root (two circles touching) may come out
of the eigenvalues as a close complex pair: such a pair is kept as one real root.

Returns ``(roots, count)``: the first ``count`` entries of the (4,) array.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from kinopt._validate import FloatArray

__all__ = ["real_roots"]

# Imaginary parts up to this (relative to the root's size + 1) count as rounding.
IMAG_TOL = 1e-7
NEWTON_STEPS = 3


@njit(cache=True)
def _value_and_slope(c: FloatArray, m: int, x: float) -> tuple[float, float]:
    """p(x) and p'(x) for p = c[0] x^m + ... + c[m] (Horner)."""
    p, dp = c[0], 0.0
    for i in range(1, m + 1):
        dp = dp * x + p
        p = p * x + c[i]
    return p, dp


@njit(cache=True)
def real_roots(coefficients: FloatArray) -> tuple[FloatArray, int]:
    """(roots, count) of c[0] x^4 + c[1] x^3 + c[2] x^2 + c[3] x + c[4] (module text)."""
    scale = np.max(np.abs(coefficients))
    roots = np.zeros(4)
    if scale == 0.0:
        return roots, 0
    first = 0
    while first < 4 and abs(coefficients[first]) <= 1e-13 * scale:
        first += 1
    m = 4 - first
    if m == 0:
        return roots, 0
    c = coefficients[first:] / coefficients[first]
    companion = np.zeros((m, m))
    for j in range(m):
        companion[0, j] = -c[j + 1]
    for i in range(1, m):
        companion[i, i - 1] = 1.0
    eig = np.linalg.eigvals(companion.astype(np.complex128))
    count = 0
    for e in eig:
        if abs(e.imag) > IMAG_TOL * (abs(e.real) + 1.0):
            continue
        x = e.real
        duplicate = False
        for j in range(count):  # (a complex pair of a double root: one real root)
            if abs(roots[j] - x) <= IMAG_TOL * (abs(x) + 1.0) and e.imag != 0.0:
                duplicate = True
        if duplicate:
            continue
        p, dp = _value_and_slope(c, m, x)
        for _ in range(NEWTON_STEPS):  # (a step is kept only where it lowers |p|)
            if dp == 0.0:
                break
            trial = x - p / dp
            pt, dpt = _value_and_slope(c, m, trial)
            if abs(pt) >= abs(p):
                break
            x, p, dp = trial, pt, dpt
        roots[count] = x
        count += 1
    return roots, count
