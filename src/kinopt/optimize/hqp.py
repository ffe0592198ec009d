r"""Hierarchical least squares as a cascade of convex QPs (Kanoun, Lamiraux & Wieber, *Kinematic
control of redundant manipulators: generalizing the task-priority framework to inequality
tasks*, IEEE T-RO 2011), each solved by the dual active-set method of
:mod:`kinopt.optimize.qp`; the same problem and signature as
:func:`kinopt.optimize.hls.hls_solve`.

Rows are grouped in levels; row i is an equality :math:`a_i^T x \approx b_i` or an
inequality :math:`a_i^T x \le b_i`. Level k solves

.. math:: \min_{x, w} \tfrac12 \|A^E_k x - b^E_k\|^2 + \tfrac12 \|w\|^2
    + \tfrac{\lambda^2}{2} \|x\|^2 \quad\text{s.t.}\quad A^I_k x - w \le b^I_k,

and, from every level j < k, its equality rows held at the values they reached,
:math:`A^E_j x = A^E_j x_j`, its inequality rows at the violations they kept,
:math:`A^I_j x \le b^I_j + w_j^+` (:math:`w_j^+ = \max(0, w_j)`), and the bounds
:math:`l \le x \le u` (with ``max_step``, :math:`|x_i| \le` max_step too). So a lower level
only uses what the higher levels leave free, and an infeasible inequality is violated as
little as possible, at its own level. :math:`\lambda` is the damping of
:func:`~kinopt.optimize.hls.hls_solve` (it makes each QP strictly convex; the slacks get
curvature 1 of their own). The equality rows of a higher level that the ones above it
already determine are dependent constraints: the QP solver is told to accept a dependent
equality that its active set already meets (to ``rank_tol`` relative), and only a
contradicting one makes a level infeasible, which then keeps the x of the level above.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from kinopt._validate import FloatArray
from kinopt.optimize.qp import QP_OPTIMAL, solve_qp

__all__ = ["hqp_solve"]


@njit(cache=True)
def hqp_solve(
    a: FloatArray,
    b: FloatArray,
    level_start: np.ndarray,
    inequality: np.ndarray,
    lower: FloatArray,
    upper: FloatArray,
    damping: float,
    rank_tol: float,
    max_step: float,
    levels: int,
    x: FloatArray,
) -> int:
    """Solve the first ``levels`` levels (module text) into ``x`` (n,); returns the number of
    QP active-set steps. Arguments as :func:`kinopt.optimize.hls.hls_solve` (``rank_tol``:
    the relative tolerance of a met dependent equality)."""
    m, n = a.shape
    lo = np.empty(n)
    hi = np.empty(n)
    for j in range(n):
        lo[j] = max(lower[j], -max_step)
        hi[j] = min(upper[j], max_step)
        x[j] = min(max(0.0, lo[j]), hi[j])
    held = np.zeros(m)  # the value (equalities) or the bound (inequalities) a row is held to
    done = np.zeros(m, dtype=np.bool_)  # rows of the levels already solved
    steps = 0
    lam2 = max(damping * damping, 1e-14)
    for k in range(levels):
        r0, r1 = level_start[k], level_start[k + 1]
        n_in = 0
        for i in range(r0, r1):
            n_in += inequality[i]
        nv = n + n_in  # x, then one slack per inequality row of this level
        g = np.zeros((nv, nv))
        c = np.zeros(nv)
        for j in range(n):
            g[j, j] = lam2
        for i in range(r0, r1):
            if not inequality[i]:
                for p in range(n):
                    if a[i, p] != 0.0:
                        c[p] -= a[i, p] * b[i]
                        for q in range(n):
                            g[p, q] += a[i, p] * a[i, q]
        for t in range(n_in):
            g[n + t, n + t] = 1.0
        # constraints: held equalities of the levels above, then inequalities (held ones,
        # this level's with their slacks, bounds)
        n_eq = 0
        n_ineq = n_in
        for i in range(r0):
            if done[i]:
                if inequality[i]:
                    n_ineq += 1
                else:
                    n_eq += 1
        n_bounds = 0
        for j in range(n):
            n_bounds += np.isfinite(lo[j]) + np.isfinite(hi[j])
        rows = np.zeros((n_eq + n_ineq + n_bounds, nv))
        rhs = np.zeros(n_eq + n_ineq + n_bounds)
        e = 0
        for i in range(r0):
            if done[i] and not inequality[i]:
                rows[e, :n] = a[i]
                rhs[e] = held[i]
                e += 1
        for i in range(r0):
            if done[i] and inequality[i]:  # a x <= held  <=>  -a x >= -held
                rows[e, :n] = -a[i]
                rhs[e] = -held[i]
                e += 1
        t = 0
        for i in range(r0, r1):
            if inequality[i]:  # a x - w <= b  <=>  -a x + w >= -b
                rows[e, :n] = -a[i]
                rows[e, n + t] = 1.0
                rhs[e] = -b[i]
                e += 1
                t += 1
        for j in range(n):
            if np.isfinite(lo[j]):
                rows[e, j] = 1.0
                rhs[e] = lo[j]
                e += 1
            if np.isfinite(hi[j]):
                rows[e, j] = -1.0
                rhs[e] = -hi[j]
                e += 1
        sol, _, status, it, _ = solve_qp(g, c, rows, rhs, n_eq, rank_tol, 10 * (nv + e) + 10)
        steps += it
        if status != QP_OPTIMAL:
            break  # this level contradicts the ones above: keep their x
        for j in range(n):
            x[j] = sol[j]
        t = 0
        for i in range(r0, r1):
            acc = 0.0
            for p in range(n):
                acc += a[i, p] * x[p]
            if inequality[i]:
                held[i] = b[i] + max(0.0, sol[n + t], acc - b[i])
                t += 1
            else:
                held[i] = acc
            done[i] = True
    return steps
