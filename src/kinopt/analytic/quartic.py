r"""The real roots in an interval [-b, b] of a polynomial of degree at most 4 (subproblem
6's resultant, whose unknown is bounded).

Between two consecutive real roots of its derivative a polynomial is monotone, so it has at
most one root there, found where the ends differ in sign. The derivative's roots come the
same way from the second derivative, and so on down to a linear polynomial: degree 1, 2, 3,
4 in turn. On each monotone interval (the outer ones ended by -b and b; Cauchy's bound
:math:`1 + \max_i \lvert c_i / c_0 \rvert` where that is smaller) the root is found
by Newton steps kept inside a shrinking bracket (a bisection step where Newton would leave
it), to rounding. A critical point where the polynomial itself vanishes (to rounding,
relative to the size of its terms) is a double root (two circles touching) and counts once.

Returns ``(roots, count)``: the first ``count`` entries of the (4,) array, increasing.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from kinopt._validate import FloatArray

__all__ = ["real_roots"]

# A critical point with |p| below this times the size of p's terms is a double root.
TANGENT_TOL = 1e-12
BRACKET_STEPS = 100


@njit(cache=True)
def _eval(c: FloatArray, m: int, x: float) -> tuple[float, float, float]:
    """p(x), p'(x) and sum |c_i| |x|^(m - i) (the terms' size) for p = c[0] x^m + ... + c[m]."""
    p, dp, size = c[0], 0.0, abs(c[0])
    ax = abs(x)
    for i in range(1, m + 1):
        dp = dp * x + p
        p = p * x + c[i]
        size = size * ax + abs(c[i])
    return p, dp, size


@njit(cache=True)
def _root_in(c: FloatArray, m: int, a: float, b: float, pa: float) -> float:
    """The root of p in [a, b] where p(a) = pa and p(b) differ in sign (p monotone there)."""
    x = 0.5 * (a + b)
    for _ in range(BRACKET_STEPS):
        p, dp, _ = _eval(c, m, x)
        if p == 0.0:
            return x
        if (p < 0.0) == (pa < 0.0):
            a = x
        else:
            b = x
        step = x - p / dp if dp != 0.0 else 0.5 * (a + b)
        if not (a < step < b):
            step = 0.5 * (a + b)
        if abs(step - x) <= 4e-16 * abs(x) + 1e-300 or b - a <= 4e-16 * max(abs(a), abs(b)):
            return step
        x = step
    return x


@njit(cache=True)
def _roots_given_critical(c: FloatArray, m: int, crit: FloatArray, ncrit: int, bound: float,
                          out: FloatArray) -> int:  # fmt: skip
    """The real roots of p (degree m), increasing, from the sorted roots of p'."""
    count = 0
    a = -bound
    pa, _, _ = _eval(c, m, a)
    for i in range(ncrit + 1):
        b = crit[i] if i < ncrit else bound
        pb, _, size = _eval(c, m, b)
        if i < ncrit and abs(pb) <= TANGENT_TOL * size:  # a double root at the critical point
            if count == 0 or out[count - 1] != b:
                out[count] = b
                count += 1
        elif pa != 0.0 and pb != 0.0 and (pa < 0.0) != (pb < 0.0):
            out[count] = _root_in(c, m, a, b, pa)
            count += 1
        a, pa = b, pb
    return count


@njit(cache=True)
def real_roots(coefficients: FloatArray, limit: float) -> tuple[FloatArray, int]:
    """(roots, count): the real roots in [-limit, limit] of c[0] x^4 + c[1] x^3 + c[2] x^2
    + c[3] x + c[4] (module text)."""
    roots = np.zeros(4)
    scale = np.max(np.abs(coefficients))
    if scale == 0.0:
        return roots, 0
    first = 0
    while first < 4 and abs(coefficients[first]) <= 1e-14 * scale:
        first += 1
    m = 4 - first
    if m == 0:
        return roots, 0
    c = coefficients[first:] / coefficients[first]
    bound = 1.0
    for i in range(1, m + 1):
        bound = max(bound, 1.0 + abs(c[i]))
    bound = min(bound, limit)
    # derivatives: d[k] holds the k-th derivative's coefficients (degree m - k), monic
    d = np.zeros((m, 5))
    d[0, : m + 1] = c
    for k in range(1, m):
        deg = m - k
        for i in range(deg + 1):
            d[k, i] = d[k - 1, i] * (deg + 1 - i)
        d[k, : deg + 1] /= d[k, 0]
    crit = np.zeros(4)
    ncrit = 1
    crit[0] = -d[m - 1, 1]  # the root of the (m-1)-th derivative, linear
    if m == 1:
        roots[0] = crit[0]
        return roots, 1 if abs(crit[0]) <= bound else 0
    if not abs(crit[0]) < bound:  # (outside the interval: p' has no critical point in it)
        ncrit = 0
    level = np.zeros(4)
    for k in range(m - 2, -1, -1):  # the roots of derivative k from those of k + 1
        ncrit = _roots_given_critical(d[k], m - k, crit, ncrit, bound, level)
        crit[:ncrit] = level[:ncrit]
    roots[:ncrit] = crit[:ncrit]
    return roots, ncrit
