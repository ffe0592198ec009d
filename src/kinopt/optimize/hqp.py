r"""Hierarchical least squares as a cascade of convex QPs (Kanoun, Lamiraux & Wieber, *Kinematic
control of redundant manipulators: generalizing the task-priority framework to inequality
tasks*, IEEE T-RO 2011), each solved by the dual active-set method of
:mod:`kinopt.optimize.qp` or (``interior=True``) by the primal-dual interior point of
:mod:`kinopt.optimize.ipm` on the level's QP; the same problem and signature as
:func:`kinopt.optimize.hls.hls_solve` otherwise.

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

With ``interior=True`` each level is first solved by the interior point (:func:`qp_evaluate`
as its callback, the exact Hessian, the bounds as its bounds), from the x of the level above
(which meets every held row), with the held equalities replaced by an orthonormal basis of
their row space (:func:`_independent_equalities`: dependent rows would make its Schur
complement singular) and the damping raised to at least :math:`\lambda^2` =
``LEVEL_CURVATURE`` = 1e-6 (along the directions a level leaves free the curvature is
:math:`\lambda^2` alone, and with 1e-14 the barrier's push :math:`\mu / \text{gap}` carried
x there to the middle of the step box: steps of 0.2 rad that left a humanoid's feet 0.16 off
their targets). Its answer is then made exact by a **crossover** (:func:`_crossover`): the
active-set QP with the true damping over the held equalities and only the rows and bounds
the interior point found active (multiplier above its gap), those it violates added and
solved again, until it meets every other row and bound, which makes it the optimum of the
whole level (the interior point's own x, met to ``LEVEL_TOL`` only and damped 1e-6, left a
humanoid's feet hovering at their 1e-9 tolerance, so its hands never got theirs: 6 of 30
Talos and 3 of 30 G1 target sets solved). A level the interior point does not solve keeps
the x of the level above, as an infeasible QP does; where the crossover is refused, its x is
the interior point's.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray
from kinopt.optimize.ipm import ipm_kernel
from kinopt.optimize.nlp import NLPParams
from kinopt.optimize.qp import QP_OPTIMAL, no_guess, solve_qp
from kinopt.status import CODE_CONVERGED

__all__ = ["LEVEL_TOL", "hqp_solve", "qp_evaluate", "qp_ipm"]

# KKT tolerance of a level's interior-point solve (the QPs are scaled as J' J ~ 1).
LEVEL_TOL = 1e-10
# Most active-set solves of a level's crossover (module text; each adds the rows violated).
CROSSOVER_ROUNDS = 5
# The least curvature lambda^2 of x in a level's QP for the interior point (module text).
LEVEL_CURVATURE = 1e-6
# The interior point's options per level: tol, max_iter, armijo, exact Hessian, mu0,
# regularization, f_target (off).
_LEVEL_PARAMS = NLPParams(LEVEL_TOL, 200, 1e-4, True, 0.1, 1e-10, -np.inf)


@kernel
def qp_evaluate(
    x: FloatArray, lam: FloatArray, data: tuple[FloatArray, FloatArray, FloatArray, FloatArray],
    order: int, g: FloatArray, h: FloatArray, c: FloatArray, jac: FloatArray,
) -> float:  # fmt: skip
    """The :mod:`kinopt.optimize.nlp` callback of the convex QP min 1/2 x' G x + a' x
    s.t. C x - d (first rows = 0, the rest >= 0); data = (G, a, C, d); exact Hessian G."""
    gm, av, rows, rhs = data
    n = x.shape[0]
    gx = gm @ x
    for i in range(rows.shape[0]):
        c[i] = np.dot(rows[i], x) - rhs[i]
    if order >= 1:
        for j in range(n):
            g[j] = gx[j] + av[j]
        jac[:, :] = rows
    if order >= 2:
        h[:, :] = gm
    return 0.5 * np.dot(x, gx) + np.dot(av, x)


@kernel
def qp_ipm(data: tuple[FloatArray, FloatArray, FloatArray, FloatArray], x0: FloatArray,
           lam0: FloatArray, lower: FloatArray, upper: FloatArray, meq: int,
           params: NLPParams) -> Any:  # fmt: skip
    """The interior point on :func:`qp_evaluate` (its cached entry point, as
    :func:`kinopt.optimize.ipm.ipm_entry` makes one)."""
    return ipm_kernel(qp_evaluate, data, x0, lam0, lower, upper, meq, params)


@kernel
def _independent_equalities(
    rows: FloatArray, rhs: FloatArray, n_eq: int, rank_tol: float
) -> tuple[FloatArray, FloatArray, int]:
    r"""The first ``n_eq`` (consistent) equality rows C x = d replaced by an orthonormal basis
    of their row space, :math:`\Sigma_r^{-1} U_r^T (C x - d) = V_r^T x - \Sigma_r^{-1} U_r^T
    d`, singular values above ``rank_tol`` times the largest (the interior point's Schur
    complement is then regular); the other rows follow unchanged."""
    if n_eq == 0:
        return rows, rhs, 0
    u, sv, vt = np.linalg.svd(rows[:n_eq])
    rank = 0
    for k in range(sv.shape[0]):
        rank += sv[k] > rank_tol * sv[0]
    rest = rows.shape[0] - n_eq
    out = np.empty((rank + rest, rows.shape[1]))
    out_rhs = np.empty(rank + rest)
    for k in range(rank):
        out[k] = vt[k]
        out_rhs[k] = np.dot(u[:, k], rhs[:n_eq]) / sv[k]
    out[rank:] = rows[n_eq:]
    out_rhs[rank:] = rhs[n_eq:]
    return out, out_rhs, rank


@kernel
def _crossover(
    g: FloatArray,
    c: FloatArray,
    rows: FloatArray,
    rhs: FloatArray,
    n_eq: int,
    lo: FloatArray,
    hi: FloatArray,
    sol: FloatArray,
    lam: FloatArray,
    zl: FloatArray,
    zu: FloatArray,
    rank_tol: float,
) -> FloatArray:
    """The exact optimum of a level's QP (G, c with the true damping) from the interior
    point's solution: the active-set QP over the held equalities and only the rows and
    bounds the interior point found active (multiplier above its gap); rows or bounds its
    answer violates join and it is solved again (at most ``CROSSOVER_ROUNDS`` times); once
    it meets every row and bound it is the optimum of the whole QP. Empty where not."""
    nv = sol.shape[0]
    n = lo.shape[0]
    e = rows.shape[0]
    pick = np.zeros(e, dtype=np.bool_)
    for i in range(e):
        pick[i] = i < n_eq or lam[i] > np.dot(rows[i], sol) - rhs[i]
    at_lo = np.zeros(n, dtype=np.bool_)
    at_hi = np.zeros(n, dtype=np.bool_)
    for j in range(n):
        at_lo[j] = np.isfinite(lo[j]) and zl[j] > sol[j] - lo[j]
        at_hi[j] = np.isfinite(hi[j]) and zu[j] > hi[j] - sol[j]
    for _ in range(CROSSOVER_ROUNDS):
        count = 0
        for i in range(e):
            count += pick[i]
        for j in range(n):
            count += at_lo[j] + at_hi[j]
        sub = np.zeros((count, nv))
        sub_rhs = np.zeros(count)
        r = 0
        for i in range(e):
            if pick[i]:
                sub[r] = rows[i]
                sub_rhs[r] = rhs[i]
                r += 1
        for j in range(n):
            if at_lo[j]:
                sub[r, j] = 1.0
                sub_rhs[r] = lo[j]
                r += 1
            if at_hi[j]:
                sub[r, j] = -1.0
                sub_rhs[r] = -hi[j]
                r += 1
        x, _, status, _, _ = solve_qp(g, c, sub, sub_rhs, n_eq, rank_tol,
                                      10 * (nv + count) + 10, no_guess())  # fmt: skip
        if status != QP_OPTIMAL:
            return np.zeros(0)
        met = True
        for i in range(n_eq, e):
            if not pick[i] and np.dot(rows[i], x) - rhs[i] < -rank_tol * (1.0 + abs(rhs[i])):
                pick[i] = True
                met = False
        for j in range(n):
            if not at_lo[j] and x[j] < lo[j] - rank_tol * (1.0 + abs(lo[j])):
                at_lo[j] = True
                met = False
            if not at_hi[j] and x[j] > hi[j] + rank_tol * (1.0 + abs(hi[j])):
                at_hi[j] = True
                met = False
        if met:
            for j in range(n):
                x[j] = min(max(x[j], lo[j]), hi[j])
            return x
    return np.zeros(0)


@kernel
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
    interior: bool,
) -> int:
    """Solve the first ``levels`` levels (module text) into ``x`` (n,); returns the number of
    QP active-set steps (``interior``: interior-point iterations). Arguments as
    :func:`kinopt.optimize.hls.hls_solve` (``rank_tol``: the relative tolerance of a met
    dependent equality)."""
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
    lam2_exact = max(damping * damping, 1e-14)
    lam2 = max(lam2_exact, LEVEL_CURVATURE) if interior else lam2_exact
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
        n_bounds = 0  # as rows for the active-set QP; the interior point keeps them itself
        if not interior:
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
        if interior:
            rows, rhs, n_eq = _independent_equalities(rows, rhs, n_eq, rank_tol)
            e = rows.shape[0]
            lo_v = np.full(nv, -np.inf)
            hi_v = np.full(nv, np.inf)
            lo_v[:n] = lo
            hi_v[:n] = hi
            x0 = np.zeros(nv)  # x of the level above; slacks at their least violation
            x0[:n] = x
            t = 0
            for i in range(r0, r1):
                if inequality[i]:
                    x0[n + t] = max(0.0, np.dot(a[i], x) - b[i])
                    t += 1
            raw = qp_ipm((g, c, rows, rhs), x0, np.zeros(e), lo_v, hi_v, n_eq, _LEVEL_PARAMS)
            sol, code, it = raw[0], raw[5], raw[6]
            steps += it
            if code != CODE_CONVERGED:
                break  # not solved (or infeasible): keep the x of the levels above
            for j in range(n):
                g[j, j] += lam2_exact - lam2
            exact = _crossover(g, c, rows, rhs, n_eq, lo, hi, sol, raw[2], raw[3], raw[4],
                               rank_tol)  # fmt: skip
            if exact.shape[0]:
                sol = exact
        else:
            for j in range(n):
                if np.isfinite(lo[j]):
                    rows[e, j] = 1.0
                    rhs[e] = lo[j]
                    e += 1
                if np.isfinite(hi[j]):
                    rows[e, j] = -1.0
                    rhs[e] = -hi[j]
                    e += 1
            sol, _, status, it, _ = solve_qp(g, c, rows, rhs, n_eq, rank_tol,
                                             10 * (nv + e) + 10, no_guess())  # fmt: skip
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
