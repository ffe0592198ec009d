r"""The real roots in an interval [-b, b] of a polynomial of degree at most 4 (subproblem
6's resultant, whose unknown is bounded).

Between two consecutive real roots of its derivative a polynomial is monotone, so it has at
most one root there, found where the ends differ in sign. The derivative's roots come the
same way from the second derivative, and so on down to a quadratic, solved in closed form:
degree 2, 3, 4 in turn. On each monotone interval (the outer ones ended by -b and b;
Cauchy's bound :math:`1 + \max_i \lvert c_i / c_0 \rvert` where that is smaller) the root
is found
by Newton steps kept inside a shrinking bracket (a bisection step where Newton would leave
it), until p(x) is zero to its rounding error. A critical point where the polynomial itself
vanishes (to rounding, relative to the size of its terms) is a double root (two circles
touching) and counts once.

Returns ``(roots, count)``: the first ``count`` entries of the (4,) array, increasing.
"""

from __future__ import annotations

import numpy as np

from kinopt._validate import FloatArray
from kinopt.analytic._jit import compiled

__all__ = ["real_roots"]

Quartic = tuple[float, float, float, float, float]

# A critical point with |p| below this times the size of p's terms is a double root.
TANGENT_TOL = 1e-12
BRACKET_STEPS = 100
# |p(x)| below this times the size of p's terms at x is rounding: x is a root to rounding.
ROUNDING = 4e-16
# A derivative's root ends a bracket: a Newton step below this (relative) is enough there
# (p's value at it is off by p'' step^2, far below the tangency test's level).
CRITICAL_STEP = 1e-9


@compiled
def _eval(c: FloatArray, m: int, x: float) -> tuple[float, float, float]:
    """p(x), p'(x) and sum |c_i| |x|^(m - i) (the terms' size) for p = c[0] x^m + ... + c[m]."""
    p, dp, size = c[0], 0.0, abs(c[0])
    ax = abs(x)
    for i in range(1, m + 1):
        dp = dp * x + p
        p = p * x + c[i]
        size = size * ax + abs(c[i])
    return p, dp, size


@compiled
def _root_in(c: FloatArray, m: int, a: float, b: float, pa: float, step_tol: float) -> float:
    """The root of p in [a, b] where p(a) = pa and p(b) differ in sign (p monotone there),
    to rounding or until a step is below step_tol (1 + |x|)."""
    x = 0.5 * (a + b)
    for _ in range(BRACKET_STEPS):
        p, dp, size = _eval(c, m, x)
        if abs(p) <= ROUNDING * size:  # (p is zero to its rounding: x is the root)
            return x
        if (p < 0.0) == (pa < 0.0):
            a = x
        else:
            b = x
        step = x - p / dp if dp != 0.0 else 0.5 * (a + b)
        if not (a < step < b):
            step = 0.5 * (a + b)
        if abs(step - x) <= step_tol * (1.0 + abs(x)) or b - a <= 4e-16 * max(abs(a), abs(b)):
            return step
        x = step
    return x


@compiled
def _roots_given_critical(c: FloatArray, m: int, crit: FloatArray, ncrit: int, bound: float,
                          out: FloatArray, step_tol: float) -> int:  # fmt: skip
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
            pb = 0.0  # (the next interval starts at this root: none more at its end)
        elif pa != 0.0 and pb != 0.0 and (pa < 0.0) != (pb < 0.0):
            out[count] = _root_in(c, m, a, b, pa, step_tol)
            count += 1
        a, pa = b, pb
    return count


@compiled
def real_roots(coefficients: Quartic, limit: float) -> tuple[FloatArray, int]:
    """(roots, count): the real roots in [-limit, limit] of c[0] x^4 + c[1] x^3 + c[2] x^2
    + c[3] x + c[4] (module text)."""
    work = np.zeros((6, 5))  # rows 0-3: p and its derivatives (monic); 4, 5: critical points
    roots = work[4, :4]
    scale = 0.0
    for i in range(5):
        scale = max(scale, abs(coefficients[i]))
    if scale == 0.0:
        return roots, 0
    first = 0
    while first < 4 and abs(coefficients[first]) <= 1e-14 * scale:
        first += 1
    m = 4 - first
    if m == 0:
        return roots, 0
    d = work[:4]
    for i in range(m + 1):
        d[0, i] = coefficients[first + i] / coefficients[first]
    bound = 1.0
    for i in range(1, m + 1):
        bound = max(bound, 1.0 + abs(d[0, i]))
    bound = min(bound, limit)
    # d[k] holds the k-th derivative's coefficients (degree m - k), monic
    for k in range(1, m):
        deg = m - k
        for i in range(deg + 1):
            d[k, i] = d[k - 1, i] * (deg + 1 - i)
        lead = d[k, 0]
        for i in range(deg + 1):
            d[k, i] /= lead
    crit = work[4, :4]
    level = work[5, :4]
    if m == 1:
        crit[0] = -d[0, 1]
        return crit, 1 if abs(crit[0]) <= bound else 0
    # the roots of the (m-2)-th derivative, a monic quadratic x^2 + b x + c, in closed form
    b, c = d[m - 2, 1], d[m - 2, 2]
    disc = b * b - 4.0 * c
    if -TANGENT_TOL * (b * b + 4.0 * abs(c)) <= disc < 0.0:  # (a double root, rounded)
        disc = 0.0
    ncrit = 0
    if disc >= 0.0:
        big = -0.5 * (b + np.copysign(np.sqrt(disc), b))  # (no cancellation)
        for x in (c / big if big != 0.0 else 0.0, big):
            if abs(x) <= bound:
                level[ncrit] = x
                ncrit += 1
        if ncrit == 2 and level[0] > level[1]:
            level[0], level[1] = level[1], level[0]
        elif ncrit == 2 and level[0] == level[1]:
            ncrit = 1
    crit[:ncrit] = level[:ncrit]
    for k in range(m - 3, -1, -1):  # the roots of derivative k from those of k + 1
        tol = 1e-16 if k == 0 else CRITICAL_STEP  # (a bracket's end needs less)
        ncrit = _roots_given_critical(d[k], m - k, crit, ncrit, bound, level, tol)
        crit[:ncrit] = level[:ncrit]
    return crit, ncrit
