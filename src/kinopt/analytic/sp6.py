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

Returns ``(thetas (4, 2), count)``: the first ``count`` rows are the solutions
:math:`(\theta_1, \theta_2)`.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from kinopt._validate import FloatArray
from kinopt.analytic.quartic import real_roots
from kinopt.analytic.sp4 import sp4_terms

__all__ = ["sp6"]

# A polished pair is kept when both equations hold to this, relative to their scale.
RESIDUAL_TOL = 1e-9
NEWTON_STEPS = 4
# The fixed turn of the null-space basis (rad): keeps the z2^2 coefficients generic.
TURN = 0.3719


@njit(cache=True, inline="always")
def _dot4(a: FloatArray, b: FloatArray) -> float:
    return float(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3])


@njit(cache=True)
def _poly_mul(a: FloatArray, b: FloatArray) -> FloatArray:
    """Coefficients (highest first) of the product of two polynomials."""
    out = np.zeros(a.shape[0] + b.shape[0] - 1)
    for i in range(a.shape[0]):
        for j in range(b.shape[0]):
            out[i + j] += a[i] * b[j]
    return out


@njit(cache=True)
def _pad(a: FloatArray, n: int) -> FloatArray:
    """``a`` with leading zeros to n coefficients."""
    out = np.zeros(n)
    out[n - a.shape[0] :] = a
    return out


@njit(cache=True)
def sp6(
    h: FloatArray, k: FloatArray, p: FloatArray, d1: float, d2: float
) -> tuple[FloatArray, int]:
    """(thetas (4, 2), count) of the module text; h, k, p (4, 3): the four terms' vectors."""
    e = np.empty(4)
    a = np.empty(4)
    b = np.empty(4)
    for i in range(4):
        e[i], a[i], b[i] = sp4_terms(h[i], k[i], p[i])
    m = np.array([[a[0], b[0], a[1], b[1]], [a[2], b[2], a[3], b[3]]])
    rhs = np.array([d1 - e[0] - e[1], d2 - e[2] - e[3]])
    scale = max(np.max(np.abs(m)), abs(rhs[0]), abs(rhs[1]), 1e-300)
    out = np.zeros((4, 2))
    # an orthonormal basis (u1, u2) of M's rows (Gram-Schmidt); x0 = M^+ rhs
    n1 = np.sqrt(_dot4(m[0], m[0]))
    if n1 <= 1e-300:
        return out, 0
    u1 = m[0] / n1
    w = m[1] - _dot4(m[1], u1) * u1
    n2 = np.sqrt(_dot4(w, w))
    if n2 <= 1e-13 * max(n1, np.sqrt(_dot4(m[1], m[1]))):  # (dependent equations: a family)
        return out, 0
    u2 = w / n2
    # M = L [u1; u2] with L lower triangular: solve L y = rhs, x0 = y1 u1 + y2 u2
    y1 = rhs[0] / n1
    y2 = (rhs[1] - _dot4(m[1], u1) * y1) / n2
    x0 = y1 * u1 + y2 * u2
    # the null space: the two coordinate axes least in the row space, orthonormalized
    basis = np.empty((2, 4))
    got = 0
    residual = np.empty(4)
    for j in range(4):
        residual[j] = 1.0 - u1[j] * u1[j] - u2[j] * u2[j]
    order = np.argsort(-residual)
    for j in order[:2]:
        v = -u1[j] * u1 - u2[j] * u2
        v[j] += 1.0
        for i in range(got):
            v -= _dot4(v, basis[i]) * basis[i]
        basis[got] = v / np.sqrt(_dot4(v, v))
        got += 1
    c, sn = np.cos(TURN), np.sin(TURN)
    n = np.empty((4, 2))
    n[:, 0] = c * basis[0] + sn * basis[1]
    n[:, 1] = -sn * basis[0] + c * basis[1]
    # conic i: ||x0[2i:2i+2] + N[2i:2i+2] z||^2 - 1 = a_i z2^2 + B_i(z1) z2 + C_i(z1)
    qa = np.empty(2)
    qb = np.empty((2, 2))  # B_i = qb[i, 0] z1 + qb[i, 1]
    qc = np.empty((2, 3))  # C_i = qc[i, 0] z1^2 + qc[i, 1] z1 + qc[i, 2]
    for i in range(2):
        j = 2 * i
        n1, n2, x = (n[j, 0], n[j + 1, 0]), (n[j, 1], n[j + 1, 1]), (x0[j], x0[j + 1])
        qa[i] = n2[0] * n2[0] + n2[1] * n2[1]
        qb[i, 0] = 2.0 * (n1[0] * n2[0] + n1[1] * n2[1])
        qb[i, 1] = 2.0 * (x[0] * n2[0] + x[1] * n2[1])
        qc[i, 0] = n1[0] * n1[0] + n1[1] * n1[1]
        qc[i, 1] = 2.0 * (x[0] * n1[0] + x[1] * n1[1])
        qc[i, 2] = x[0] * x[0] + x[1] * x[1] - 1.0
    lead = qa[0] * qc[1] - qa[1] * qc[0]  # a1 C2 - a2 C1 (degree 2)
    slope = qa[0] * qb[1] - qa[1] * qb[0]  # a1 B2 - a2 B1 (degree 1)
    cross = _pad(_poly_mul(qb[0], qc[1]) - _poly_mul(qb[1], qc[0]), 4)  # B1 C2 - B2 C1
    resultant = _pad(_poly_mul(lead, lead), 5) - _poly_mul(slope, cross)
    # x0 is orthogonal to N's columns, so ||z||^2 = ||x||^2 - ||x0||^2 = 2 - ||x0||^2
    spare = 2.0 - _dot4(x0, x0)
    if spare < -1e-9:
        return out, 0
    roots, nroots = real_roots(resultant, np.sqrt(max(spare, 0.0)) * (1.0 + 1e-9) + 1e-9)
    count = 0
    for r in range(nroots):
        z1 = roots[r]
        den = slope[0] * z1 + slope[1]
        num = lead[0] * z1 * z1 + lead[1] * z1 + lead[2]
        if abs(den) <= 1e-14 * (abs(num) + 1.0):
            continue
        z2 = -num / den
        x = x0 + n[:, 0] * z1 + n[:, 1] * z2
        t1, t2 = np.arctan2(x[1], x[0]), np.arctan2(x[3], x[2])
        # Newton steps on the two equations in (t1, t2)
        for _ in range(NEWTON_STEPS):
            c1, s1, c2, s2 = np.cos(t1), np.sin(t1), np.cos(t2), np.sin(t2)
            f1 = e[0] + e[1] + a[0] * c1 + b[0] * s1 + a[1] * c2 + b[1] * s2 - d1
            f2 = e[2] + e[3] + a[2] * c1 + b[2] * s1 + a[3] * c2 + b[3] * s2 - d2
            j11, j12 = -a[0] * s1 + b[0] * c1, -a[1] * s2 + b[1] * c2
            j21, j22 = -a[2] * s1 + b[2] * c1, -a[3] * s2 + b[3] * c2
            det = j11 * j22 - j12 * j21
            if det == 0.0:
                break
            t1 -= (j22 * f1 - j12 * f2) / det
            t2 -= (-j21 * f1 + j11 * f2) / det
        c1, s1, c2, s2 = np.cos(t1), np.sin(t1), np.cos(t2), np.sin(t2)
        f1 = e[0] + e[1] + a[0] * c1 + b[0] * s1 + a[1] * c2 + b[1] * s2 - d1
        f2 = e[2] + e[3] + a[2] * c1 + b[2] * s1 + a[3] * c2 + b[3] * s2 - d2
        if max(abs(f1), abs(f2)) > RESIDUAL_TOL * scale:
            continue
        t1 = np.arctan2(np.sin(t1), np.cos(t1))
        t2 = np.arctan2(np.sin(t2), np.cos(t2))
        duplicate = False
        for j in range(count):
            if abs(np.sin(out[j, 0] - t1)) + abs(np.sin(out[j, 1] - t2)) < 1e-9 and (
                np.cos(out[j, 0] - t1) > 0 and np.cos(out[j, 1] - t2) > 0
            ):
                duplicate = True
        if duplicate:
            continue
        out[count, 0], out[count, 1] = t1, t2
        count += 1
    return out, count
