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
:math:`t_1 = \infty` proves the constraints infeasible, except for an equality that the
active set already meets to ``tol`` (linearly dependent on it, consistent): that one is
marked met and skipped (multiplier 0). Each step strictly increases the
dual objective, so the active set never repeats and the method ends in finitely many steps.

As in Goldfarb and Idnani's paper (and quadprog), :math:`M` is never formed: with
:math:`G = L L^T` the method keeps :math:`J = L^{-T} Q` and an upper-triangular R with
:math:`J^T N = [R; 0]` (a QR factorization of :math:`L^{-1} N`). For
:math:`d = J^T n_p = [d_1; d_2]`: :math:`z = J_2 d_2`, :math:`r = R^{-1} d_1`; adding p
rotates :math:`d_2` onto its first entry (Givens rotations of J's columns) and appends
:math:`[d_1; \|d_2\|]` to R; dropping a constraint deletes its column of R and restores the
triangle by rotations applied to R's rows and J's columns. Each step costs O(n^2).

**Warm start.** Any active set whose equality-constrained minimum has nonnegative
inequality multipliers is a valid start of the method. Given a guess (say the active set
of the previous QP of an SQP, or of the previous tick of a controller), the equalities and
the guessed inequalities are entered as equalities: each a full step of either sign, so x
stays the minimum with the set entered as equalities (a guessed row dependent on those
before is skipped). The inequality with the most negative multiplier is then dropped, x
and u recomputed for the smaller set (with :math:`y_1 = R^{-T} b_A`:
:math:`x = J_1 y_1 - J_2 J_2^T a`, :math:`u = R^{-1}(y_1 + J_1^T a)`), until none is
negative; the method goes on from there. A right guess leaves only the changes to do
(without it, a controller's QP with 50 active rows out of 700 took 257 steps); a wrong
one costs its entries and drops but never the optimum (tested).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from kinopt._jit import kernel, solve_clock
from kinopt._validate import FloatArray
from kinopt.errors import KinoptError
from kinopt.optimize._dense import bandwidth, cholesky_factor
from kinopt.result import Result
from kinopt.status import Status

__all__ = [
    "QP_INFEASIBLE",
    "QP_MAX_ITER",
    "QP_NOT_CONVEX",
    "QP_OPTIMAL",
    "QPResult",
    "no_guess",
    "quadratic_program",
    "solve_qp",
]

# The compiled solve's own outcome codes, for the compiled callers (SQP, the task cascade,
# the MPC); :func:`quadratic_program` turns them into a :class:`~kinopt.Status`.
QP_OPTIMAL = 0
QP_INFEASIBLE = 1
QP_NOT_CONVEX = 2
QP_MAX_ITER = 3
_STATUS = {QP_OPTIMAL: Status.CONVERGED, QP_INFEASIBLE: Status.INFEASIBLE,
           QP_MAX_ITER: Status.MAX_ITER}  # fmt: skip


@kernel
def no_guess() -> np.ndarray:
    """solve_qp's guess when there is none (a cold start): a writable (0,) array, as every
    guess is (a global array is read-only in compiled code: another solve_qp to compile)."""
    return np.zeros(0, dtype=np.bool_)


@dataclass(frozen=True)
class QPResult(Result):
    """Outcome of :func:`quadratic_program`.

    Attributes:
        x: (n,) the minimizer (the last iterate where the solve did not converge).
        multipliers: (m,) one per constraint row (0 where inactive; >= 0 for inequalities).
        status: CONVERGED (the optimum), INFEASIBLE (the constraints contradict each other)
            or MAX_ITER; ``success`` and ``message`` say it.
        nit: active-set changes (constraints added or dropped).
        active: (m,) bool, the rows active at x (a warm start's ``guess`` for a similar QP).
        time: seconds the call spent solving [s] (loading or compiling kernels not counted).
    """

    x: FloatArray
    multipliers: FloatArray
    status: Status
    nit: int
    active: np.ndarray
    time: float

    @property
    def message(self) -> str:
        """How the solve ended, in words."""
        return f"{self.status.description} after {self.nit} active-set changes"


@kernel
def _inverse_factor(g: FloatArray) -> tuple[FloatArray, bool]:
    """L^-1 for G = L L' (False if G is not positive definite): the initial J' = Q' L^-1.
    A banded G (half-bandwidth w) costs O(n^2 w), not O(n^3)."""
    n = g.shape[0]
    low = g.copy()
    w = bandwidth(low)
    if not cholesky_factor(low, w):
        return low, False
    inv = np.zeros((n, n))  # L^-1 e_c, column by column (zero above the diagonal)
    col = np.empty(n)
    for c in range(n):
        # L y = e_c: y = 0 before row c
        col[c] = 1.0 / low[c, c]
        for i in range(c + 1, n):
            t = 0.0
            for m in range(max(c, i - w), i):
                t -= low[i, m] * col[m]
            col[i] = t / low[i, i]
        for i in range(c, n):
            inv[i, c] = col[i]
    return inv, True


@kernel(inline="always")
def _rotate_rows(mat: FloatArray, a: int, b: int, c: float, s: float) -> None:
    """(row a, row b) <- (c a + s b, -s a + c b)."""
    for col in range(mat.shape[1]):
        x, y = mat[a, col], mat[b, col]
        mat[a, col] = c * x + s * y
        mat[b, col] = -s * x + c * y


@kernel
def solve_qp(
    g: FloatArray, a: FloatArray, c: FloatArray, b: FloatArray, meq: int, tol: float,
    max_iter: int, guess: np.ndarray,
) -> tuple[FloatArray, FloatArray, int, int, np.ndarray]:  # fmt: skip
    """Solve the QP of the module text; returns the fields of :class:`QPResult`.

    g (n, n) SPD; a (n,); c (m, n) constraint rows, the first ``meq`` equalities; b (m,);
    tol: the violation [units of b] below which a constraint counts as met; max_iter: most
    steps (each adds or drops one constraint); guess: (m,) bool, the inequalities thought
    active (module text, *warm start*), or (0,) for none.
    """
    n = g.shape[0]
    m = c.shape[0]
    jt, ok = _inverse_factor(g)  # J' (rows: J's columns, so rotations touch rows)
    x = np.zeros(n)
    u_all = np.zeros(m)
    active = np.zeros(m, dtype=np.bool_)
    if not ok:
        return x, u_all, QP_NOT_CONVEX, 0, active
    # the rows' nonzeros (CSR): the scans for violated rows touch only them
    start = np.zeros(m + 1, dtype=np.int64)
    for i in range(m):
        count = 0
        for j in range(n):
            count += c[i, j] != 0.0
        start[i + 1] = start[i] + count
    cols = np.empty(start[m], dtype=np.int64)
    vals = np.empty(start[m])
    for i in range(m):
        k = start[i]
        for j in range(n):
            if c[i, j] != 0.0:
                cols[k], vals[k] = j, c[i, j]
                k += 1
    # x = -G^-1 a = -J J' a
    t = np.empty(n)
    for i in range(n):
        acc = 0.0
        for j in range(n):
            acc += jt[i, j] * a[j]
        t[i] = acc
    for i in range(n):
        for j in range(n):
            x[j] -= jt[i, j] * t[i]
    act = np.empty(n, dtype=np.int64)  # active constraint indices, in order
    sign = np.empty(n)  # +1, or -1 for an equality entered from above
    u = np.empty(n + 1)  # their multipliers
    rr = np.zeros((n, n))  # R: J' N = [R; 0], upper triangular q x q
    q = 0
    np_ = np.empty(n)
    d = np.empty(n)
    z = np.empty(n)
    r = np.empty(n)
    steps = 0
    status = QP_OPTIMAL
    p = -1
    sp_sign = 1.0
    u_p = 0.0
    if guess.shape[0] == m:
        q, steps = _warm_start(c, b, a, meq, guess, jt, rr, act, sign, u, x, active, max_iter)
    while True:
        if p < 0:  # choose the next constraint to add
            worst = 0.0
            for i in range(meq):
                if not active[i]:
                    s = -b[i]
                    for k in range(start[i], start[i + 1]):
                        s += vals[k] * x[cols[k]]
                    if p < 0 or abs(s) > worst:
                        p, worst = i, abs(s)
                        sp_sign = -1.0 if s > 0.0 else 1.0
            if p < 0:
                worst = -tol
                for i in range(meq, m):
                    if not active[i]:
                        s = -b[i]
                        for k in range(start[i], start[i + 1]):
                            s += vals[k] * x[cols[k]]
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
        _directions(jt, rr, np_, q, d, z, r)
        # step lengths
        t1 = np.inf
        block = -1
        for k in range(q):
            if act[k] >= meq and r[k] > 0.0:
                tk = u[k] / r[k]
                if tk < t1:
                    t1, block = tk, k
        zn = 0.0
        znorm = 0.0
        for j in range(n):
            zn += z[j] * np_[j]
            znorm = max(znorm, abs(z[j]))
        t2 = np.inf
        if znorm > 1e-14 and zn > 1e-300:
            t2 = -s_p / zn
        if not np.isfinite(t1) and not np.isfinite(t2):
            if p < meq and abs(s_p) <= tol:  # a dependent equality the active set meets
                active[p] = True
                p = -1
                continue
            status = QP_INFEASIBLE
            break
        step = min(t1, t2)
        if np.isfinite(t2):
            for j in range(n):
                x[j] += step * z[j]
        for k in range(q):
            u[k] -= step * r[k]
        u_p += step
        if t2 <= t1:  # full step: p joins
            q = _append(jt, rr, d, act, sign, u, q, p, sp_sign, u_p)
            active[p] = True
            p = -1
        else:  # partial step: drop the blocking constraint, restore R's triangle, p again
            active[act[block]] = False
            q = _drop(rr, jt, act, sign, u, q, block)
    for k in range(q):
        u_all[act[k]] = sign[k] * u[k]
    return x, u_all, status, steps, active


@kernel
def _warm_start(
    c: FloatArray, b: FloatArray, a: FloatArray, meq: int, guess: np.ndarray, jt: FloatArray,
    rr: FloatArray, act: np.ndarray, sign: FloatArray, u: FloatArray, x: FloatArray,
    active: np.ndarray, max_iter: int,
) -> tuple[int, int]:  # fmt: skip
    """The warm start of the module text: the equalities and the guessed inequalities
    entered as equalities (each a full step of any sign, skipped where dependent on those
    before), then the inequality
    with the most negative multiplier dropped until none is, x and u recomputed for the
    active set each time; returns (q, steps). On return (x, the active set, u) is a dual
    feasible start of the method: x the minimum with the active set as equalities."""
    n, m = x.shape[0], c.shape[0]
    q = 0
    steps = 0
    d = np.empty(n)
    z = np.empty(n)
    r = np.empty(n)
    for p in range(m):
        if not (p < meq or guess[p]) or q == n or steps >= max_iter:
            continue
        _directions(jt, rr, c[p], q, d, z, r)
        tail = 0.0
        full = 0.0
        for i in range(n):
            full += d[i] * d[i]
            if i >= q:
                tail += d[i] * d[i]
        if tail <= 1e-20 * (1.0 + full):
            continue  # dependent on the rows entered
        steps += 1
        s_p = -b[p]
        for j in range(n):
            s_p += c[p, j] * x[j]
        t = -s_p / tail  # z' n_p = |d2|^2
        for j in range(n):
            x[j] += t * z[j]
        for k in range(q):
            u[k] -= t * r[k]
        q = _append(jt, rr, d, act, sign, u, q, p, 1.0, t)
        active[p] = True
    while q > 0:
        worst, block = 0.0, -1
        for k in range(q):
            if act[k] >= meq and u[k] < worst:
                worst, block = u[k], k
        if block < 0:
            break
        steps += 1
        active[act[block]] = False
        q = _drop(rr, jt, act, sign, u, q, block)
        # y1 = R^-T b_A; x = J1 y1 - J2 J2' a; u = R^-1 (y1 + J1' a)
        y = np.empty(q)
        for k in range(q):
            acc = sign[k] * b[act[k]]
            for l in range(k):
                acc -= rr[l, k] * y[l]
            y[k] = acc / rr[k, k]
        x[:] = 0.0
        for i in range(n):
            if i < q:
                coef = y[i]
            else:
                coef = 0.0
                for j in range(n):
                    coef -= jt[i, j] * a[j]
            for j in range(n):
                x[j] += jt[i, j] * coef
        for k in range(q):
            acc = y[k]
            for j in range(n):
                acc += jt[k, j] * a[j]
            d[k] = acc
        for k in range(q - 1, -1, -1):
            acc = d[k]
            for l in range(k + 1, q):
                acc -= rr[k, l] * u[l]
            u[k] = acc / rr[k, k]
    return q, steps


@kernel
def _directions(jt: FloatArray, rr: FloatArray, normal: FloatArray, q: int, d: FloatArray,
                z: FloatArray, r: FloatArray) -> None:  # fmt: skip
    """For a constraint normal n_p: d = J' n_p, the primal direction z = J2 d2 and the dual
    direction r = R^-1 d1 (module text), into d, z, r."""
    n = d.shape[0]
    for i in range(n):
        acc = 0.0
        for j in range(n):
            acc += jt[i, j] * normal[j]
        d[i] = acc
    z[:] = 0.0
    for i in range(q, n):
        di = d[i]
        for j in range(n):
            z[j] += jt[i, j] * di
    for k in range(q - 1, -1, -1):
        acc = d[k]
        for l in range(k + 1, q):
            acc -= rr[k, l] * r[l]
        r[k] = acc / rr[k, k]


@kernel
def _append(jt: FloatArray, rr: FloatArray, d: FloatArray, act: np.ndarray, sign: FloatArray,
            u: FloatArray, q: int, p: int, sign_p: float, u_p: float) -> int:  # fmt: skip
    """Make constraint p (d = J' n_p) active slot q: d2 rotated onto its first entry (Givens
    rotations of J's columns), [d1; |d2|] appended to R; returns the new q."""
    for i in range(d.shape[0] - 1, q, -1):
        h = np.hypot(d[i - 1], d[i])
        if h == 0.0:
            continue
        cs, sn = d[i - 1] / h, d[i] / h
        _rotate_rows(jt, i - 1, i, cs, sn)
        d[i - 1], d[i] = h, 0.0
    for k in range(q + 1):
        rr[k, q] = d[k]
    act[q] = p
    sign[q] = sign_p
    u[q] = u_p
    return q + 1


@kernel
def _drop(rr: FloatArray, jt: FloatArray, act: np.ndarray, sign: FloatArray, u: FloatArray,
          q: int, block: int) -> int:  # fmt: skip
    """Delete active slot ``block``: its column of R, the triangle restored by rotations of
    R's rows and J's columns; returns the new q."""
    for k in range(block, q - 1):
        act[k] = act[k + 1]
        sign[k] = sign[k + 1]
        u[k] = u[k + 1]
        for row in range(q):
            rr[row, k] = rr[row, k + 1]
    for row in range(q):
        rr[row, q - 1] = 0.0
    for k in range(block, q - 1):
        h = np.hypot(rr[k, k], rr[k + 1, k])
        if h == 0.0:
            continue
        cs, sn = rr[k, k] / h, rr[k + 1, k] / h
        for col in range(k, q - 1):
            y0, y1 = rr[k, col], rr[k + 1, col]
            rr[k, col] = cs * y0 + sn * y1
            rr[k + 1, col] = -sn * y0 + cs * y1
        _rotate_rows(jt, k, k + 1, cs, sn)
    return q - 1


def quadratic_program(
    g: FloatArray, a: FloatArray, c: FloatArray | None = None, b: FloatArray | None = None,
    *, meq: int = 0, tol: float = 1e-12, max_iter: int | None = None, guess: Any = None,
) -> QPResult:  # fmt: skip
    """:func:`solve_qp` from Python (C and b default to no constraints; guess: the
    inequalities thought active, (m,) bool, or None). A G that is not positive definite is
    a KinoptError (the method needs a strictly convex QP)."""
    start = solve_clock()
    n = g.shape[0]
    cc = np.zeros((0, n)) if c is None else np.ascontiguousarray(c, dtype=np.float64)
    bb = np.zeros(0) if b is None else np.ascontiguousarray(b, dtype=np.float64)
    limit = 10 * (n + cc.shape[0]) + 10 if max_iter is None else max_iter
    x, u, code, nit, active = solve_qp(
        np.ascontiguousarray(g, dtype=np.float64),
        np.ascontiguousarray(a, dtype=np.float64),
        cc,
        bb,
        meq,
        tol,
        limit,
        no_guess() if guess is None else np.asarray(guess, dtype=np.bool_),
    )
    if code == QP_NOT_CONVEX:
        raise KinoptError("g must be symmetric positive definite (a strictly convex QP)")
    return QPResult(x, u, _STATUS[int(code)], int(nit), active, solve_clock() - start)
