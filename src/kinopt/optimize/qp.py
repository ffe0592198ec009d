r"""Dense strictly convex quadratic programs by the dual active-set method of Goldfarb and
Idnani (*A numerically stable dual method for solving strictly convex quadratic programs*,
Math. Programming 27, 1983), compiled.

.. math:: \min_x \tfrac12 x^T G x + a^T x \quad\text{s.t.}\quad
    c_i^T x = b_i \;(i < m_E), \qquad c_i^T x \ge b_i \;(i \ge m_E),

G symmetric positive definite (n, n), the constraints the rows of C (m, n).

The method starts at the unconstrained minimum :math:`x = -G^{-1} a` (dual feasible, the
active set A empty) and adds one violated constraint p at a time (the equalities first, then
the most violated inequality) while keeping the primal solution of the active set and
nonnegative multipliers of its inequalities. With the active normals N (n, q),
:math:`M = N^T G^{-1} N`, the step directions for a new normal :math:`n_p` are

.. math:: z = G^{-1} n_p - G^{-1} N M^{-1} N^T G^{-1} n_p \ \text{(primal)},\qquad
    r = M^{-1} N^T G^{-1} n_p \ \text{(dual)},

the primal step :math:`t_2 = -s_p / z^T n_p` (s_p the violation) makes p active, and the
dual step :math:`t_1 = \min_{r_j > 0} u_j / r_j` over the active inequalities is the
largest keeping their multipliers nonnegative. A full step (:math:`t_2 \le t_1`) adds p; a
partial one drops the blocking constraint and tries again; :math:`z = 0` with
:math:`t_1 = \infty` proves the constraints infeasible. Each step strictly increases the
dual objective, so the active set never repeats and the method ends in finitely many steps.

This first version forms :math:`G^{-1}` once and :math:`M^{-1}` afresh each step (a Cholesky
factor of the q x q matrix), O(n^2 q + q^3) per step: enough for the small dense problems of
IK (tens of variables) and a few hundred variables of a motion plan.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from kinopt._validate import FloatArray
from kinopt.optimize._dense import cholesky_apply, cholesky_factor

__all__ = [
    "QP_INFEASIBLE",
    "QP_MAX_ITER",
    "QP_NOT_CONVEX",
    "QP_OPTIMAL",
    "QPResult",
    "quadratic_program",
    "solve_qp",
]

QP_OPTIMAL = 0
QP_INFEASIBLE = 1
QP_NOT_CONVEX = 2
QP_MAX_ITER = 3


class QPResult(NamedTuple):
    """x (n,); multipliers (m,) (0 for inactive constraints; >= 0 for inequalities);
    status (QP_*); iterations (constraints added or dropped); active (m,) bool."""

    x: FloatArray
    multipliers: FloatArray
    status: int
    iterations: int
    active: np.ndarray


@njit(cache=True)
def _inverse_spd(g: FloatArray) -> tuple[FloatArray, bool]:
    """G^-1 of a symmetric positive definite G (False if it is not)."""
    n = g.shape[0]
    fac = g.copy()
    if not cholesky_factor(fac):
        return fac, False
    out = np.empty((n, n))
    e = np.zeros(n)
    col = np.empty(n)
    for j in range(n):
        e[j] = 1.0
        cholesky_apply(fac, e, col)
        out[:, j] = col
        e[j] = 0.0
    return out, True


@njit(cache=True)
def solve_qp(
    g: FloatArray, a: FloatArray, c: FloatArray, b: FloatArray, meq: int, tol: float,
    max_iter: int,
) -> tuple[FloatArray, FloatArray, int, int, np.ndarray]:  # fmt: skip
    """Solve the QP of the module text; returns the fields of :class:`QPResult`.

    g (n, n) SPD; a (n,); c (m, n) constraint rows, the first ``meq`` equalities; b (m,);
    tol: the violation [units of b] below which a constraint counts as met; max_iter: most
    steps (each adds or drops one constraint).
    """
    n = g.shape[0]
    m = c.shape[0]
    ginv, ok = _inverse_spd(g)
    x = np.zeros(n)
    u_all = np.zeros(m)
    active = np.zeros(m, dtype=np.bool_)
    if not ok:
        return x, u_all, QP_NOT_CONVEX, 0, active
    for i in range(n):
        acc = 0.0
        for j in range(n):
            acc -= ginv[i, j] * a[j]
        x[i] = acc
    act = np.empty(n, dtype=np.int64)  # active constraint indices, in order
    sign = np.empty(n)  # +1, or -1 for an equality entered from above
    u = np.empty(n + 1)  # their multipliers
    q = 0
    hn = np.empty((n, n))  # G^-1 N, column k for the k-th active constraint
    np_ = np.empty(n)
    gn = np.empty(n)
    z = np.empty(n)
    r = np.empty(n)
    steps = 0
    status = QP_OPTIMAL
    p = -1
    sp_sign = 1.0
    u_p = 0.0
    while True:
        if p < 0:  # choose the next constraint to add
            worst = 0.0
            for i in range(meq):
                if not active[i]:
                    s = 0.0
                    for j in range(n):
                        s += c[i, j] * x[j]
                    s -= b[i]
                    if p < 0 or abs(s) > worst:
                        p, worst = i, abs(s)
                        sp_sign = -1.0 if s > 0.0 else 1.0
            if p < 0:
                worst = -tol
                for i in range(meq, m):
                    if not active[i]:
                        s = 0.0
                        for j in range(n):
                            s += c[i, j] * x[j]
                        s -= b[i]
                        if s < worst:
                            p, worst = i, s
                sp_sign = 1.0
            if p < 0:
                break  # every constraint met: optimal
            u_p = 0.0
        if steps >= max_iter:
            status = QP_MAX_ITER
            break
        steps += 1
        for j in range(n):
            np_[j] = sp_sign * c[p, j]
        s_p = -sp_sign * b[p]
        for j in range(n):
            s_p += np_[j] * x[j]
        # gn = G^-1 n_p; w = N^T G^-1 n_p; r = M^-1 w; z = gn - (G^-1 N) r
        for i in range(n):
            acc = 0.0
            for j in range(n):
                acc += ginv[i, j] * np_[j]
            gn[i] = acc
        if q > 0:
            mm = np.empty((q, q))
            w = np.empty(q)
            for k in range(q):
                ck = act[k]
                acc = 0.0
                for j in range(n):
                    acc += sign[k] * c[ck, j] * gn[j]
                w[k] = acc
                for l in range(k + 1):
                    acc = 0.0
                    for j in range(n):
                        acc += sign[k] * c[ck, j] * hn[j, l]
                    mm[k, l] = acc
                    mm[l, k] = acc
            if not cholesky_factor(mm):
                status = QP_INFEASIBLE  # dependent active normals: cannot happen in theory
                break
            rq = np.empty(q)
            cholesky_apply(mm, w, rq)
            for k in range(q):
                r[k] = rq[k]
        for i in range(n):
            acc = gn[i]
            for k in range(q):
                acc -= hn[i, k] * r[k]
            z[i] = acc
        # step lengths
        t1 = np.inf
        block = -1
        for k in range(q):
            if act[k] >= meq and r[k] > 0.0:
                t = u[k] / r[k]
                if t < t1:
                    t1, block = t, k
        zn = 0.0
        znorm = 0.0
        for j in range(n):
            zn += z[j] * np_[j]
            znorm = max(znorm, abs(z[j]))
        t2 = np.inf
        if znorm > 1e-14 and zn > 1e-300:
            t2 = -s_p / zn
        if not np.isfinite(t1) and not np.isfinite(t2):
            status = QP_INFEASIBLE
            break
        t = min(t1, t2)
        if np.isfinite(t2):
            for j in range(n):
                x[j] += t * z[j]
        for k in range(q):
            u[k] -= t * r[k]
        u_p += t
        if t2 <= t1:  # full step: p joins the active set
            act[q] = p
            sign[q] = sp_sign
            u[q] = u_p
            for i in range(n):
                hn[i, q] = gn[i]
            q += 1
            active[p] = True
            p = -1
        else:  # partial step: drop the blocking constraint, p again
            active[act[block]] = False
            for k in range(block, q - 1):
                act[k] = act[k + 1]
                sign[k] = sign[k + 1]
                u[k] = u[k + 1]
                for i in range(n):
                    hn[i, k] = hn[i, k + 1]
            q -= 1
    for k in range(q):
        u_all[act[k]] = sign[k] * u[k]
    return x, u_all, status, steps, active


def quadratic_program(
    g: FloatArray, a: FloatArray, c: FloatArray | None = None, b: FloatArray | None = None,
    meq: int = 0, *, tol: float = 1e-12, max_iter: int | None = None,
) -> QPResult:  # fmt: skip
    """:func:`solve_qp` from Python (C and b default to no constraints)."""
    n = g.shape[0]
    cc = np.zeros((0, n)) if c is None else np.ascontiguousarray(c, dtype=np.float64)
    bb = np.zeros(0) if b is None else np.ascontiguousarray(b, dtype=np.float64)
    limit = 10 * (n + cc.shape[0]) + 10 if max_iter is None else max_iter
    return QPResult(
        *solve_qp(
            np.ascontiguousarray(g, dtype=np.float64),
            np.ascontiguousarray(a, dtype=np.float64),
            cc,
            bb,
            meq,
            tol,
            limit,
        )
    )
