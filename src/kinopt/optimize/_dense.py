"""Small dense linear algebra for the compiled kernels (no LAPACK call, no allocation)."""

from __future__ import annotations

import numpy as np
from numba import njit

from kinopt._validate import FloatArray


@njit(cache=True)
def cholesky_factor(a: FloatArray) -> bool:
    """Factorize symmetric positive definite A (k, k) = L L' in place in the lower triangle
    of ``a`` (the upper triangle is left alone). False if A is not numerically positive
    definite (``a`` is then partly overwritten)."""
    k = a.shape[0]
    for j in range(k):
        s = a[j, j]
        for m in range(j):
            s -= a[j, m] * a[j, m]
        if not (s > 0.0):
            return False
        d = np.sqrt(s)
        a[j, j] = d
        for i in range(j + 1, k):
            t = a[i, j]
            for m in range(j):
                t -= a[i, m] * a[j, m]
            a[i, j] = t / d
    return True


@njit(cache=True)
def forward_substitute(lower: FloatArray, b: FloatArray, out: FloatArray) -> None:
    """Solve L y = b into ``out`` (k,) for the lower triangle L of ``lower``."""
    k = lower.shape[0]
    for i in range(k):
        t = b[i]
        for m in range(i):
            t -= lower[i, m] * out[m]
        out[i] = t / lower[i, i]


@njit(cache=True)
def cholesky_apply(lower: FloatArray, b: FloatArray, out: FloatArray) -> None:
    """Solve L L' x = b into ``out`` (k,) with the factor of :func:`cholesky_factor`."""
    k = lower.shape[0]
    forward_substitute(lower, b, out)
    for i in range(k - 1, -1, -1):
        t = out[i]
        for m in range(i + 1, k):
            t -= lower[m, i] * out[m]
        out[i] = t / lower[i, i]


@njit(cache=True)
def cholesky_solve(a: FloatArray, b: FloatArray, out: FloatArray) -> bool:
    """Solve A x = b for symmetric positive definite A (k, k); x goes into ``out`` (k,).

    Factorizes A in place (:func:`cholesky_factor`). Returns False, leaving ``out``
    undefined, if A is not numerically positive definite.
    """
    if not cholesky_factor(a):
        return False
    cholesky_apply(a, b, out)
    return True


@njit(cache=True)
def dot(a: FloatArray, b: FloatArray) -> float:
    """a' b for two (k,) vectors, as a plain loop.

    ``np.dot`` would call BLAS through a function pointer, which Numba cannot write to its
    on-disk cache; a kernel that uses it recompiles in every new process.
    """
    t = 0.0
    for i in range(a.shape[0]):
        t += a[i] * b[i]
    return t


@njit(cache=True)
def half_sq_norm_and_gradient(r: FloatArray, jac: FloatArray, g: FloatArray) -> float:
    """f = 1/2 ||r||^2 of residuals r (m,), and its gradient J' r (n,) into g; J: (m, n)."""
    m, n = jac.shape
    f = 0.0
    for i in range(m):
        f += r[i] * r[i]
    for k in range(n):
        t = 0.0
        for i in range(m):
            t += jac[i, k] * r[i]
        g[k] = t
    return 0.5 * f
