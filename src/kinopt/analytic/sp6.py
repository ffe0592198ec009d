r"""Subproblem 6: two angles from two equations, each a sum of two subproblem-4 terms.

Find every :math:`(\theta_1, \theta_2)` with

.. math:: h_1^T R(k_1, \theta_1)\, p_1 + h_2^T R(k_2, \theta_2)\, p_2 = d_1,\qquad
          h_3^T R(k_3, \theta_1)\, p_3 + h_4^T R(k_4, \theta_2)\, p_4 = d_2

(the subproblem of an arm with three parallel axes: :math:`\theta_1` and :math:`\theta_5`
of a UR arm). Up to four solutions.

Derivation. Each term is affine in :math:`(\cos\theta, \sin\theta)`
(:func:`kinopt.analytic.sp4.sp4_terms`):
:math:`h^T R(k, \theta) p = e + A \cos\theta + B \sin\theta`
with :math:`e = (h^T k)(k^T p)`, :math:`A = h^T (p - k k^T p)`, :math:`B = h^T (k \times p)`.
With :math:`x = (\cos\theta_1, \sin\theta_1, \cos\theta_2, \sin\theta_2)` the equations are
two linear ones, :math:`M x = b` (M 2 x 4), so :math:`x = x_0 + N z` with :math:`x_0` the
least-norm solution, N (4 x 2) an orthonormal basis of M's null space (both by
Gram-Schmidt on M's rows)
and :math:`z \in \mathbb{R}^2`. The two unit-circle conditions
:math:`\lVert x_{1:2} \rVert^2 = 1`, :math:`\lVert x_{3:4} \rVert^2 = 1` are two conics in
z, each written as a quadratic in :math:`z_2` whose coefficients are polynomials in
:math:`z_1`, :math:`a_i z_2^2 + B_i(z_1) z_2 + C_i(z_1) = 0` (:math:`B_i` of degree 1,
:math:`C_i` of degree 2). They share a root :math:`z_2` exactly where their resultant
vanishes,

.. math:: (a_1 C_2 - a_2 C_1)^2 - (a_1 B_2 - a_2 B_1)(B_1 C_2 - B_2 C_1) = 0,

a quartic in :math:`z_1` (:mod:`kinopt.analytic.quartic`), whose roots lie in
:math:`\lvert z_1 \rvert \le \lVert z \rVert = \sqrt{2 - \lVert x_0 \rVert^2}` (x0 is
orthogonal to N's columns and :math:`\lVert x \rVert^2 = 2`). For each real root,
:math:`z_2 = -(a_1 C_2 - a_2 C_1) / (a_1 B_2 - a_2 B_1)` (the difference of the two
quadratics, scaled to cancel :math:`z_2^2`), then :math:`\theta_i` from
:math:`(\cos\theta_i, \sin\theta_i)` by atan2. The basis N is first turned by a fixed
angle so that :math:`a_1 \ne 0` in the cases met in practice; each pair is then polished
by Newton steps on the two equations themselves (2 x 2), and the pairs whose residual is
not at rounding level are dropped.

``h``, ``k``, ``p``: the four terms' vectors, each a 4-tuple of 3-tuples. Returns
``(thetas (4, 2), count)``: the first ``count`` rows are the solutions
:math:`(\theta_1, \theta_2)`.
"""

from __future__ import annotations

import numpy as np

from kinopt._validate import FloatArray
from kinopt.analytic._jit import compiled
from kinopt.analytic.quartic import real_roots
from kinopt.analytic.sp4 import sp4_terms
from kinopt.analytic.vec3 import Vec

__all__ = ["sp6"]

# A polished pair is kept when both equations hold to this, relative to their scale.
RESIDUAL_TOL = 1e-9
NEWTON_STEPS = 4
# Residuals below this (relative) are rounding: no further Newton step.
ROUNDING = 1e-15
# The fixed turn of the null-space basis (rad): keeps the z2^2 coefficients generic.
TURN = 0.3719

V4 = tuple[float, float, float, float]
Terms = tuple[Vec, Vec, Vec, Vec]


@compiled
def _wrap(t: float) -> float:
    """t moved into [-pi, pi) (|t| at most a few turns)."""
    while t >= np.pi:
        t -= 2.0 * np.pi
    while t < -np.pi:
        t += 2.0 * np.pi
    return t


@compiled
def _dot4(a: V4, b: V4) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]


@compiled
def _axpy4(s: float, a: V4, b: V4) -> V4:
    """s a + b."""
    return (s * a[0] + b[0], s * a[1] + b[1], s * a[2] + b[2], s * a[3] + b[3])


@compiled
def _unit4(a: V4) -> V4:
    s = 1.0 / np.sqrt(_dot4(a, a))
    return (s * a[0], s * a[1], s * a[2], s * a[3])


@compiled
def _axis4(j: int, u1: V4, u2: V4) -> V4:
    """e_j minus its projection on span(u1, u2) (orthonormal)."""
    v = _axpy4(-u2[j], u2, _axpy4(-u1[j], u1, (0.0, 0.0, 0.0, 0.0)))
    if j == 0:
        return (v[0] + 1.0, v[1], v[2], v[3])
    if j == 1:
        return (v[0], v[1] + 1.0, v[2], v[3])
    if j == 2:
        return (v[0], v[1], v[2] + 1.0, v[3])
    return (v[0], v[1], v[2], v[3] + 1.0)


@compiled
def _conic(n1: tuple[float, float], n2: tuple[float, float], x: tuple[float, float]) -> tuple[
    float, float, float, float, float, float
]:  # fmt: skip
    """(a, B1, B0, C2, C1, C0): ||x + n1 z1 + n2 z2||^2 - 1 = a z2^2 + (B1 z1 + B0) z2
    + C2 z1^2 + C1 z1 + C0."""
    return (
        n2[0] * n2[0] + n2[1] * n2[1],
        2.0 * (n1[0] * n2[0] + n1[1] * n2[1]),
        2.0 * (x[0] * n2[0] + x[1] * n2[1]),
        n1[0] * n1[0] + n1[1] * n1[1],
        2.0 * (x[0] * n1[0] + x[1] * n1[1]),
        x[0] * x[0] + x[1] * x[1] - 1.0,
    )


@compiled
def sp6(h: Terms, k: Terms, p: Terms, d1: float, d2: float) -> tuple[FloatArray, int]:
    """(thetas (4, 2), count) of the module text."""
    e0, a0, b0 = sp4_terms(h[0], k[0], p[0])
    e1, a1, b1 = sp4_terms(h[1], k[1], p[1])
    e2, a2, b2 = sp4_terms(h[2], k[2], p[2])
    e3, a3, b3 = sp4_terms(h[3], k[3], p[3])
    m0 = (a0, b0, a1, b1)
    m1 = (a2, b2, a3, b3)
    r0, r1 = d1 - e0 - e1, d2 - e2 - e3
    scale = max(abs(r0), abs(r1), 1e-300)
    for i in range(4):
        scale = max(scale, abs(m0[i]), abs(m1[i]))
    out = np.zeros((4, 2))
    # an orthonormal basis (u1, u2) of M's rows (Gram-Schmidt); x0 = M^+ rhs
    n1 = np.sqrt(_dot4(m0, m0))
    if n1 <= 1e-300:
        return out, 0
    u1 = _unit4(m0)
    proj = _dot4(m1, u1)
    w = _axpy4(-proj, u1, m1)
    n2 = np.sqrt(_dot4(w, w))
    if n2 <= 1e-13 * max(n1, np.sqrt(_dot4(m1, m1))):  # (dependent equations: a family)
        return out, 0
    u2 = _unit4(w)
    # M = L [u1; u2] with L lower triangular: solve L y = rhs, x0 = y1 u1 + y2 u2
    y1 = r0 / n1
    y2 = (r1 - proj * y1) / n2
    x0 = _axpy4(y1, u1, _axpy4(y2, u2, (0.0, 0.0, 0.0, 0.0)))
    # the null space: the two coordinate axes least in the row space, orthonormalized
    first, second, best1, best2 = -1, -1, -1.0, -1.0
    for j in range(4):
        left = 1.0 - u1[j] * u1[j] - u2[j] * u2[j]
        if left > best1:
            second, best2 = first, best1
            first, best1 = j, left
        elif left > best2:
            second, best2 = j, left
    v1 = _unit4(_axis4(first, u1, u2))
    v2 = _axis4(second, u1, u2)
    v2 = _unit4(_axpy4(-_dot4(v2, v1), v1, v2))
    c, sn = np.cos(TURN), np.sin(TURN)
    na = _axpy4(c, v1, _axpy4(sn, v2, (0.0, 0.0, 0.0, 0.0)))  # N's first column
    nb = _axpy4(-sn, v1, _axpy4(c, v2, (0.0, 0.0, 0.0, 0.0)))  # N's second
    # conic i: ||x0[2i:2i+2] + N[2i:2i+2] z||^2 - 1 = a_i z2^2 + B_i(z1) z2 + C_i(z1)
    qa0, qb01, qb00, qc02, qc01, qc00 = _conic((na[0], na[1]), (nb[0], nb[1]), (x0[0], x0[1]))
    qa1, qb11, qb10, qc12, qc11, qc10 = _conic((na[2], na[3]), (nb[2], nb[3]), (x0[2], x0[3]))
    # a1 C2 - a2 C1 (degree 2), a1 B2 - a2 B1 (degree 1), B1 C2 - B2 C1 (degree 3)
    l2, l1, l0 = qa0 * qc12 - qa1 * qc02, qa0 * qc11 - qa1 * qc01, qa0 * qc10 - qa1 * qc00
    s1, s0 = qa0 * qb11 - qa1 * qb01, qa0 * qb10 - qa1 * qb00
    x3 = qb01 * qc12 - qb11 * qc02
    x2 = qb01 * qc11 + qb00 * qc12 - qb11 * qc01 - qb10 * qc02
    x1 = qb01 * qc10 + qb00 * qc11 - qb11 * qc00 - qb10 * qc01
    xc = qb00 * qc10 - qb10 * qc00
    resultant = (
        l2 * l2 - s1 * x3,
        2.0 * l2 * l1 - s1 * x2 - s0 * x3,
        l1 * l1 + 2.0 * l2 * l0 - s1 * x1 - s0 * x2,
        2.0 * l1 * l0 - s1 * xc - s0 * x1,
        l0 * l0 - s0 * xc,
    )
    # x0 is orthogonal to N's columns, so ||z||^2 = ||x||^2 - ||x0||^2 = 2 - ||x0||^2
    spare = 2.0 - _dot4(x0, x0)
    if spare < -1e-9:
        return out, 0
    roots, nroots = real_roots(resultant, np.sqrt(max(spare, 0.0)) * (1.0 + 1e-9) + 1e-9)
    ee0, ee1 = e0 + e1 - d1, e2 + e3 - d2
    count = 0
    for r in range(nroots):
        z1 = roots[r]
        den = s1 * z1 + s0
        num = l2 * z1 * z1 + l1 * z1 + l0
        if abs(den) <= 1e-14 * (abs(num) + 1.0):
            continue
        z2 = -num / den
        x = _axpy4(z1, na, _axpy4(z2, nb, x0))
        t1, t2 = np.arctan2(x[1], x[0]), np.arctan2(x[3], x[2])
        # Newton steps on the two equations in (t1, t2), until they hold to rounding
        for step in range(NEWTON_STEPS + 1):
            c1, s1_, c2, s2_ = np.cos(t1), np.sin(t1), np.cos(t2), np.sin(t2)
            f1 = ee0 + a0 * c1 + b0 * s1_ + a1 * c2 + b1 * s2_
            f2 = ee1 + a2 * c1 + b2 * s1_ + a3 * c2 + b3 * s2_
            if max(abs(f1), abs(f2)) <= ROUNDING * scale or step == NEWTON_STEPS:
                break
            j11, j12 = -a0 * s1_ + b0 * c1, -a1 * s2_ + b1 * c2
            j21, j22 = -a2 * s1_ + b2 * c1, -a3 * s2_ + b3 * c2
            det = j11 * j22 - j12 * j21
            if det == 0.0:
                break
            t1 -= (j22 * f1 - j12 * f2) / det
            t2 -= (-j21 * f1 + j11 * f2) / det
        if max(abs(f1), abs(f2)) > RESIDUAL_TOL * scale:
            continue
        t1, t2 = _wrap(t1), _wrap(t2)
        duplicate = False
        for j in range(count):
            if abs(_wrap(out[j, 0] - t1)) + abs(_wrap(out[j, 1] - t2)) < 1e-9:
                duplicate = True
        if duplicate:
            continue
        out[count, 0], out[count, 1] = t1, t2
        count += 1
    return out, count
