"""Small dense linear algebra for the compiled kernels (no LAPACK call, no allocation)."""

from __future__ import annotations

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray


@kernel
def bandwidth(a: FloatArray) -> int:
    """The half-bandwidth w of a symmetric (k, k) matrix: the largest i - j with a[i, j] != 0
    in its lower triangle (0 for a diagonal matrix, k - 1 for a full one)."""
    k = a.shape[0]
    w = 0
    for i in range(k):
        for j in range(i - w):  # only entries farther out than the band found so far
            if a[i, j] != 0.0:
                w = i - j
                break
    return w


@kernel
def cholesky_factor(a: FloatArray, band: int = -1) -> bool:
    """Factorize symmetric positive definite A (k, k) = L L' in place in the lower triangle
    of ``a`` (the upper triangle is left alone). False if A is not numerically positive
    definite (``a`` is then partly overwritten).

    ``band`` >= 0: A's half-bandwidth (:func:`bandwidth`); L then has the same band and the
    cost is O(k band^2) instead of O(k^3) (entries beyond the band are neither read nor
    written). -1: a full matrix."""
    k = a.shape[0]
    w = k - 1 if band < 0 else band
    for j in range(k):
        s = a[j, j]
        for m in range(max(0, j - w), j):
            s -= a[j, m] * a[j, m]
        if not (s > 0.0):
            return False
        d = np.sqrt(s)
        a[j, j] = d
        for i in range(j + 1, min(k, j + w + 1)):
            t = a[i, j]
            for m in range(max(0, i - w), j):
                t -= a[i, m] * a[j, m]
            a[i, j] = t / d
    return True


@kernel
def forward_substitute(lower: FloatArray, b: FloatArray, out: FloatArray, band: int = -1) -> None:
    """Solve L y = b into ``out`` (k,) for the lower triangle L of ``lower`` (half-bandwidth
    ``band``, -1: full)."""
    k = lower.shape[0]
    w = k - 1 if band < 0 else band
    for i in range(k):
        t = b[i]
        for m in range(max(0, i - w), i):
            t -= lower[i, m] * out[m]
        out[i] = t / lower[i, i]


@kernel
def cholesky_apply(lower: FloatArray, b: FloatArray, out: FloatArray, band: int = -1) -> None:
    """Solve L L' x = b into ``out`` (k,) with the factor of :func:`cholesky_factor` (the same
    ``band``)."""
    k = lower.shape[0]
    w = k - 1 if band < 0 else band
    forward_substitute(lower, b, out, band)
    for i in range(k - 1, -1, -1):
        t = out[i]
        for m in range(i + 1, min(k, i + w + 1)):
            t -= lower[m, i] * out[m]
        out[i] = t / lower[i, i]


@kernel
def cholesky_solve(a: FloatArray, b: FloatArray, out: FloatArray) -> bool:
    """Solve A x = b for symmetric positive definite A (k, k); x goes into ``out`` (k,).

    Factorizes A in place (:func:`cholesky_factor`). Returns False, leaving ``out``
    undefined, if A is not numerically positive definite.
    """
    if not cholesky_factor(a):
        return False
    cholesky_apply(a, b, out)
    return True


@kernel
def dot(a: FloatArray, b: FloatArray) -> float:
    """a' b for two (k,) vectors, as a plain loop.

    ``np.dot`` would call BLAS through a function pointer, which Numba cannot write to its
    on-disk cache; a kernel that uses it recompiles in every new process.
    """
    t = 0.0
    for i in range(a.shape[0]):
        t += a[i] * b[i]
    return t


@kernel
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


@kernel
def copy_into(dst: FloatArray, src: FloatArray) -> None:
    """dst[i] = src[i] for every i of the (k,) vector src (dst at least as long).

    The slice assignment ``dst[:] = src`` compiles NumPy's broadcasting checks and the
    formatting of their error message, about 0.7 s of a first run's compiling per use.
    """
    for i in range(src.shape[0]):
        dst[i] = src[i]


@kernel
def copy_rows(dst: FloatArray, at: int, src: FloatArray, start: int, count: int) -> None:
    """dst[at + k, :] = src[start + k, :] for k < count (2-D arrays of equal width), as
    plain loops (see :func:`copy_into`)."""
    for k in range(count):
        for j in range(src.shape[1]):
            dst[at + k, j] = src[start + k, j]
