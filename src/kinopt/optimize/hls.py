r"""Hierarchical (lexicographic) least squares with inequality rows and hard variable bounds.

Rows are grouped in levels :math:`k = 1 \dots L`; a row is an equality :math:`a_i^T x \approx
b_i` or an inequality :math:`a_i^T x \le b_i`. The step solves, level after level,

.. math:: x_k \in \arg\min_{x \in S_{k-1}} \|A_k x - b_k\|^2, \qquad
    S_k = \arg\min_{x \in S_{k-1}} \|A_k x - b_k\|^2 ,

so a lower level only uses what the higher levels leave free (strict priority), subject to
:math:`l \le x \le u` above every level. Each level is solved in the null space of the ones
before it (Siciliano & Slotine, *A general framework for managing multiple tasks in highly
redundant robotic systems*, ICAR 1991): with :math:`x = x_{k-1} + Z_{k-1} y` and the SVD
:math:`A_k Z_{k-1} = U \Sigma V^T`,

.. math:: y = \sum_{\sigma_i > \tau} \frac{\sigma_i}{\sigma_i^2 + \lambda^2}\, v_i\, u_i^T
    (b_k - A_k x_{k-1}), \qquad Z_k = Z_{k-1} V_{[:, r:]} ,

where r counts the singular values above :math:`\tau = ` ``rank_tol`` :math:`\sigma_1`
(a rank-deficient level only removes the directions it really uses) and :math:`\lambda` is a
small damping (the damped least squares of Wampler and Nakamura for near-singular levels).

Bounds and inequalities are handled level by level with an active set that only grows
(the saturation in the null space of Flacco, De Luca & Khatib, ICRA 2012, extended to
inequality rows as in Kanoun, Lamiraux & Wieber, IEEE T-RO 2011): after solving level k, the
worst violated bound :math:`x_j \le u_j` (or inequality row of a level above) becomes an
equality :math:`x_j = u_j` placed just above level k: x moves onto it inside the null space
of the levels above (which the levels above therefore do not feel) and that direction leaves
the null space; a violated inequality row of level k itself becomes one of its equalities.
Level k is then solved again. Each round adds one constraint, so the rounds are bounded; the
returned x satisfies every bound, and every inequality row that the levels above it allow.
"""

from __future__ import annotations

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray
from kinopt.optimize._dense import cholesky_solve

__all__ = ["hls_solve"]


@kernel
def _null_space_step(
    r: int, m_mat: FloatArray, rhs: FloatArray, damping: float, rank_tol: float
) -> tuple[FloatArray, FloatArray, int]:
    """Damped least squares y of (M y ~ rhs) with M = A Z (mk x r), and Z's columns that
    M leaves free: (y (r,), Vt (r, r) of M's SVD, rank)."""
    u, sig, vt = np.linalg.svd(m_mat)
    rank = 0
    if sig.shape[0] > 0:
        cut = rank_tol * sig[0]
        while rank < sig.shape[0] and sig[rank] > cut and sig[rank] > 0.0:
            rank += 1
    y = np.zeros(r)
    lam2 = damping * damping
    for i in range(rank):
        proj = 0.0
        for t in range(m_mat.shape[0]):
            proj += u[t, i] * rhs[t]
        coef = proj * sig[i] / (sig[i] * sig[i] + lam2)
        for s in range(r):
            y[s] += coef * vt[i, s]
    return y, vt, rank


@kernel
def _damped_solve(m_mat: FloatArray, rhs: FloatArray, damping: float, y: FloatArray) -> bool:
    """y = argmin ||M y - rhs||^2 + damping^2 ||y||^2 by Cholesky of the smaller Gram matrix
    (M M' + d^2 I or M' M + d^2 I); False if it is not numerically positive definite."""
    mk, r = m_mat.shape
    lam2 = damping * damping
    if mk <= r:
        g = np.empty((mk, mk))
        for i in range(mk):
            for j in range(i + 1):
                acc = 0.0
                for s in range(r):
                    acc += m_mat[i, s] * m_mat[j, s]
                g[i, j] = acc
            g[i, i] += lam2
        u = np.empty(mk)
        if not cholesky_solve(g, rhs, u):
            return False
        for s in range(r):
            acc = 0.0
            for i in range(mk):
                acc += m_mat[i, s] * u[i]
            y[s] = acc
        return True
    g = np.empty((r, r))
    mtr = np.empty(r)
    for i in range(r):
        acc = 0.0
        for t in range(mk):
            acc += m_mat[t, i] * rhs[t]
        mtr[i] = acc
        for j in range(i + 1):
            acc = 0.0
            for t in range(mk):
                acc += m_mat[t, i] * m_mat[t, j]
            g[i, j] = acc
        g[i, i] += lam2
    return cholesky_solve(g, mtr, y)


@kernel
def _null_space_qr(m_mat: FloatArray, rank_tol: float) -> tuple[FloatArray, int]:
    """(Q^T (r, r), rank) of a Householder QR with column pivoting of M^T (r x mk): the rows
    of Q^T from ``rank`` on span the null space of M. The rank counts the diagonal entries
    of R above ``rank_tol`` times the first (which approximate the singular values)."""
    mk, r = m_mat.shape
    a = np.empty((r, mk))
    for i in range(mk):
        for j in range(r):
            a[j, i] = m_mat[i, j]
    qt = np.eye(r)
    v = np.empty(r)
    rank = 0
    first = 0.0
    for k in range(min(r, mk)):
        best, piv = -1.0, k
        for j in range(k, mk):
            acc = 0.0
            for i in range(k, r):
                acc += a[i, j] * a[i, j]
            if acc > best:
                best, piv = acc, j
        norm = np.sqrt(best)
        if k == 0:
            first = norm
        if not norm > rank_tol * first or norm == 0.0:
            break
        if piv != k:
            for i in range(r):
                a[i, k], a[i, piv] = a[i, piv], a[i, k]
        alpha = -norm if a[k, k] >= 0.0 else norm
        vv = 0.0
        for i in range(k, r):
            v[i] = a[i, k]
        v[k] -= alpha
        for i in range(k, r):
            vv += v[i] * v[i]
        if vv > 0.0:
            for j in range(k, mk):
                acc = 0.0
                for i in range(k, r):
                    acc += v[i] * a[i, j]
                f = 2.0 * acc / vv
                for i in range(k, r):
                    a[i, j] -= f * v[i]
            for j in range(r):
                acc = 0.0
                for i in range(k, r):
                    acc += v[i] * qt[i, j]
                f = 2.0 * acc / vv
                for i in range(k, r):
                    qt[i, j] -= f * v[i]
        rank += 1
    return qt, rank


@kernel
def _restrict(z: FloatArray, vt: FloatArray, rank: int) -> FloatArray:
    """Z V[:, rank:]: the columns of Z that a level with right singular vectors V leaves."""
    n, r = z.shape
    out = np.zeros((n, r - rank))
    for c in range(n):
        for s in range(r):
            zcs = z[c, s]
            if zcs != 0.0:
                for t in range(r - rank):
                    out[c, t] += zcs * vt[rank + t, s]
    return out


@kernel
def _drop_direction(z: FloatArray, w: FloatArray) -> FloatArray:
    """Z H[:, 1:] with the Householder reflection H that maps w to a multiple of e_1: the
    columns of Z that are orthogonal (in Z's coordinates) to w."""
    n, r = z.shape
    v = w.copy()
    norm = np.sqrt(np.sum(w * w))
    v[0] += norm if w[0] >= 0.0 else -norm
    scale = 2.0 / np.sum(v * v)
    zv = np.zeros(n)
    for c in range(n):
        acc = 0.0
        for s in range(r):
            acc += z[c, s] * v[s]
        zv[c] = acc * scale
    out = np.empty((n, r - 1))
    for c in range(n):
        for t in range(r - 1):
            out[c, t] = z[c, t + 1] - zv[c] * v[t + 1]
    return out


@kernel
def _row_times(a: FloatArray, i: int, z: FloatArray, out: FloatArray) -> None:
    """out = a[i] Z."""
    for s in range(z.shape[1]):
        out[s] = 0.0
    for c in range(z.shape[0]):
        aic = a[i, c]
        if aic != 0.0:
            for s in range(z.shape[1]):
                out[s] += aic * z[c, s]


@kernel
def hls_solve(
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
    """Solve the first ``levels`` levels of the hierarchy into ``x`` (n,); returns the
    number of active-set rounds.

    a: (m, n) rows, grouped by level: level k owns rows level_start[k]:level_start[k+1];
    b: (m,); inequality: (m,) bool (a_i x <= b_i, else a_i x ~= b_i); lower, upper: (n,)
    bounds on x with lower <= 0 <= upper (+-inf allowed); damping: lambda >= 0 in the units
    of the rows; rank_tol: relative singular-value cut-off of each level; max_step: a trust
    region on max |x_j| spent by priority: the first level whose step would leave it is
    scaled back onto its edge and the levels below it get nothing (inf: no region).
    """
    m, n = a.shape
    tol = 1e-12
    lower = lower.copy()
    upper = upper.copy()
    active = np.zeros(m, dtype=np.bool_)
    for j in range(n):
        x[j] = 0.0
    z = np.eye(n)
    ident = True  # z is still the identity: its products are copies
    r = n
    rows = np.empty(m, dtype=np.int64)
    xt = np.empty(n)
    w = np.empty(n)
    rounds = 0
    for k in range(levels):
        if r == 0:
            break
        dirty = True  # the level's rows changed: M = A Z is formed afresh
        m_mat = np.empty((0, r))
        mk = 0
        for _ in range(n + m + 1):
            rounds += 1
            if dirty:
                mk = 0
                for i in range(level_start[k], level_start[k + 1]):
                    if not inequality[i] or active[i]:
                        rows[mk] = i
                        mk += 1
                m_mat = np.empty((mk, r))
                for t in range(mk):
                    i = rows[t]
                    if ident:
                        for s in range(r):
                            m_mat[t, s] = a[i, s]
                    else:
                        _row_times(a, i, z, w)
                        for s in range(r):
                            m_mat[t, s] = w[s]
                dirty = False
            rhs = np.empty(mk)
            for t in range(mk):
                i = rows[t]
                acc = b[i]
                for j in range(n):
                    acc -= a[i, j] * x[j]
                rhs[t] = acc
            exact = False  # y from the SVD (else from the damped Gram system)
            if mk > 0:
                y = np.empty(r)
                if not _damped_solve(m_mat, rhs, damping, y):
                    y, vt, rank = _null_space_step(r, m_mat, rhs, damping, rank_tol)
                    exact = True
                if ident:
                    for c in range(n):
                        xt[c] = x[c] + y[c]
                else:
                    for c in range(n):
                        acc = x[c]
                        for s in range(r):
                            acc += z[c, s] * y[s]
                        xt[c] = acc
            else:
                for c in range(n):
                    xt[c] = x[c]
            # the worst violation: a bound, else an inequality row of this level or above
            worst = tol
            var = -1
            for j in range(n):
                if xt[j] - upper[j] > worst:
                    worst, var = xt[j] - upper[j], j
                elif lower[j] - xt[j] > worst:
                    worst, var = lower[j] - xt[j], j
            row = -1
            if var < 0:
                worst = tol
                for i in range(level_start[k + 1]):
                    if inequality[i] and not active[i]:
                        viol = -b[i]
                        for j in range(n):
                            viol += a[i, j] * xt[j]
                        if viol > worst:
                            worst, row = viol, i
            if var < 0 and row < 0:
                break
            if row >= level_start[k]:  # this level's own inequality: one of its equalities
                active[row] = True
                dirty = True
                continue
            # a bound or a higher level's inequality: an equality just above this level
            if var >= 0:
                for s in range(r):
                    w[s] = z[var, s]
                beta = (upper[var] if xt[var] > upper[var] else lower[var]) - x[var]
            else:
                if ident:
                    for s in range(r):
                        w[s] = a[row, s]
                else:
                    _row_times(a, row, z, w)
                beta = b[row]
                for j in range(n):
                    beta -= a[row, j] * x[j]
                active[row] = True
            norm2 = 0.0
            for s in range(r):
                norm2 += w[s] * w[s]
            if norm2 <= 1e-24:  # the levels above fix this direction: nothing to move
                if var >= 0:
                    lower[var] = min(lower[var], x[var])
                    upper[var] = max(upper[var], x[var])
                continue
            for c in range(n):
                acc = 0.0
                for s in range(r):
                    acc += z[c, s] * w[s]
                x[c] += acc * beta / norm2
            z = _drop_direction(z, w[:r])
            if mk > 0:  # M Z' = (A Z) H[:, 1:]: the same reflection on M's rows
                m_mat = _drop_direction(m_mat, w[:r])
            ident = False
            r -= 1
            if r == 0:
                break
        else:
            continue
        if r == 0:
            break
        big = 0.0
        for c in range(n):
            big = max(big, abs(xt[c]))
        if big > max_step:  # largest t in [0, 1] with |x + t (xt - x)| <= max_step
            frac = 1.0
            for c in range(n):
                d = xt[c] - x[c]
                if d > 0.0:
                    frac = min(frac, (max_step - x[c]) / d)
                elif d < 0.0:
                    frac = min(frac, (-max_step - x[c]) / d)
            frac = max(frac, 0.0)
            for c in range(n):
                x[c] += frac * (xt[c] - x[c])
            break
        for c in range(n):
            x[c] = xt[c]
        if mk > 0 and k < levels - 1:  # the null space, once per level
            if not exact:
                vt, rank = _null_space_qr(m_mat, rank_tol)
            if rank > 0:
                if ident:
                    z = np.ascontiguousarray(vt[rank:].T)
                    ident = False
                else:
                    z = _restrict(z, vt, rank)
                r -= rank
    for j in range(n):
        x[j] = min(max(x[j], lower[j]), upper[j])
    return rounds
