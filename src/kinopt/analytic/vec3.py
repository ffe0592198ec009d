"""Small fixed-size linear algebra for the analytic kernels, written out: NumPy's ``@`` on a
3-vector or a 3 x 3 matrix inside a Numba kernel goes through BLAS, whose call costs more
than the product itself.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from kinopt._validate import FloatArray

__all__ = ["dot", "mm", "mmt", "mtm", "mtv", "mv", "solve_square"]


@njit(cache=True, inline="always")
def dot(a: FloatArray, b: FloatArray) -> float:
    """a . b for 3-vectors."""
    return float(a[0] * b[0] + a[1] * b[1] + a[2] * b[2])


@njit(cache=True, inline="always")
def mv(m: FloatArray, v: FloatArray) -> FloatArray:
    """m v (3 x 3 times 3)."""
    out = np.empty(3)
    for i in range(3):
        out[i] = m[i, 0] * v[0] + m[i, 1] * v[1] + m[i, 2] * v[2]
    return out


@njit(cache=True, inline="always")
def mtv(m: FloatArray, v: FloatArray) -> FloatArray:
    """m^T v (3 x 3 transposed times 3)."""
    out = np.empty(3)
    for i in range(3):
        out[i] = m[0, i] * v[0] + m[1, i] * v[1] + m[2, i] * v[2]
    return out


@njit(cache=True, inline="always")
def mm(a: FloatArray, b: FloatArray) -> FloatArray:
    """a b (3 x 3)."""
    out = np.empty((3, 3))
    for i in range(3):
        for j in range(3):
            out[i, j] = a[i, 0] * b[0, j] + a[i, 1] * b[1, j] + a[i, 2] * b[2, j]
    return out


@njit(cache=True, inline="always")
def mtm(a: FloatArray, b: FloatArray) -> FloatArray:
    """a^T b (3 x 3)."""
    out = np.empty((3, 3))
    for i in range(3):
        for j in range(3):
            out[i, j] = a[0, i] * b[0, j] + a[1, i] * b[1, j] + a[2, i] * b[2, j]
    return out


@njit(cache=True, inline="always")
def mmt(a: FloatArray, b: FloatArray) -> FloatArray:
    """a b^T (3 x 3)."""
    out = np.empty((3, 3))
    for i in range(3):
        for j in range(3):
            out[i, j] = a[i, 0] * b[j, 0] + a[i, 1] * b[j, 1] + a[i, 2] * b[j, 2]
    return out


@njit(cache=True)
def solve_square(a: FloatArray, b: FloatArray, out: FloatArray) -> bool:
    """x with a x = b into ``out`` (a square, small) by Gaussian elimination with partial
    pivoting, on copies; False (out untouched) where a pivot is below 1e-13 of the largest
    entry (a singular matrix)."""
    n = b.shape[0]
    m = a.copy()
    r = b.copy()
    big = np.max(np.abs(m))
    if big == 0.0:
        return False
    for k in range(n):
        p = k
        for i in range(k + 1, n):
            if abs(m[i, k]) > abs(m[p, k]):
                p = i
        if abs(m[p, k]) <= 1e-13 * big:
            return False
        if p != k:
            for j in range(n):
                m[k, j], m[p, j] = m[p, j], m[k, j]
            r[k], r[p] = r[p], r[k]
        for i in range(k + 1, n):
            f = m[i, k] / m[k, k]
            for j in range(k, n):
                m[i, j] -= f * m[k, j]
            r[i] -= f * r[k]
    for k in range(n - 1, -1, -1):
        s = r[k]
        for j in range(k + 1, n):
            s -= m[k, j] * out[j]
        out[k] = s / m[k, k]
    return True
