r"""Line-search sequential quadratic programming (Nocedal & Wright, *Numerical Optimization*,
2nd ed., Algorithm 18.3) for

.. math:: \min_x f(x) \quad\text{s.t.}\quad c_E(x) = 0, \quad c_I(x) \ge 0,
    \quad l \le x \le u.

Each iteration solves the QP

.. math:: \min_p \tfrac12 p^T B p + \nabla f^T p \quad\text{s.t.}\quad
    c_E + A_E p = 0, \quad c_I + A_I p \ge 0, \quad l - x \le p \le u - x

with the dense dual active-set solver of :mod:`kinopt.optimize.qp`; B is a damped BFGS
approximation of the Lagrangian's Hessian (Powell's damping keeps it positive definite:
with :math:`s = \alpha p`, :math:`y = \nabla_x L(x^+, \lambda^+) - \nabla_x L(x, \lambda^+)`,
:math:`r = \theta y + (1 - \theta) B s`, :math:`\theta = 1` if :math:`s^T y \ge 0.2\,
s^T B s` else :math:`0.8\, s^T B s / (s^T B s - s^T y)`). The step length comes from a
backtracking line search on the :math:`\ell_1` merit function

.. math:: \phi(x) = f(x) + \nu \big(\|c_E(x)\|_1 + \|\min(0, c_I(x))\|_1\big),

:math:`\nu` raised to :math:`\|\lambda\|_\infty + 1` whenever it is lower (so the QP step is a
descent direction of :math:`\phi`: :math:`D\phi(x; p) \le \nabla f^T p - \nu \|c\|_1`). When
the full step is refused, a second-order correction (the least-norm step
:math:`\hat p = -A_W^T (A_W A_W^T)^{-1} c_W(x + p)` onto the working constraints) is tried
once against the Maratos effect. A QP without a solution (inconsistent linearized
constraints) is replaced by its elastic form: the constraints relaxed by slacks
:math:`v, w \ge 0` charged :math:`\nu (1^T v + 1^T w)`, which always has one.

The iteration stops when the KKT residuals (stationarity :math:`\|\nabla f - A^T
\lambda\|_\infty`, feasibility, complementarity :math:`\max |\lambda_i c_i|`) are all below
``tol``; bounds are kept: every iterate lies in [l, u].
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from kinopt._validate import FloatArray
from kinopt.optimize.qp import QP_OPTIMAL, solve_qp
from kinopt.status import Status

__all__ = ["ConstrainedProblem", "SQPOptions", "SQPResult", "sqp"]

Fun = Callable[[FloatArray], float]
Vec = Callable[[FloatArray], FloatArray]


@dataclass(frozen=True)
class ConstrainedProblem:
    """min f(x) s.t. c_E(x) = 0, c_I(x) >= 0, lower <= x <= upper.

    Attributes:
        f, grad: the objective and its gradient (n,).
        eq, eq_jac: c_E (m_E,) and its Jacobian (m_E, n) (None: no equalities).
        ineq, ineq_jac: c_I (m_I,) and its Jacobian (m_I, n) (None: none).
        lower, upper: (n,) bounds (+-inf where none).
    """

    f: Fun
    grad: Vec
    lower: FloatArray
    upper: FloatArray
    eq: Vec | None = None
    eq_jac: Vec | None = None
    ineq: Vec | None = None
    ineq_jac: Vec | None = None

    def constraints(self, x: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
        """(c_E, A_E, c_I, A_I) at x, empty arrays where there are none."""
        n = x.shape[0]
        ce = np.zeros(0) if self.eq is None else np.atleast_1d(self.eq(x))
        ae = np.zeros((0, n)) if self.eq_jac is None else np.atleast_2d(self.eq_jac(x))
        ci = np.zeros(0) if self.ineq is None else np.atleast_1d(self.ineq(x))
        ai = np.zeros((0, n)) if self.ineq_jac is None else np.atleast_2d(self.ineq_jac(x))
        return ce, ae, ci, ai


@dataclass(frozen=True)
class SQPOptions:
    """tol: KKT tolerance (stationarity, feasibility, complementarity); max_iter: most
    iterations; armijo: sufficient-decrease constant of the merit line search."""

    tol: float = 1e-9
    max_iter: int = 200
    armijo: float = 1e-4


@dataclass(frozen=True)
class SQPResult:
    """x; multipliers of c_E, c_I and the bounds (lower, upper; >= 0); status; nit;
    kkt: (stationarity, feasibility, complementarity) at x; history: (nit + 1, 4) rows
    (f, stationarity, feasibility, complementarity) per iterate."""

    x: FloatArray
    lam_eq: FloatArray
    lam_ineq: FloatArray
    lam_lower: FloatArray
    lam_upper: FloatArray
    status: Status
    nit: int
    kkt: tuple[float, float, float]
    history: FloatArray

    @property
    def success(self) -> bool:
        return self.status is Status.CONVERGED


def _kkt(problem: ConstrainedProblem, x: FloatArray, g: FloatArray, lam: tuple[FloatArray, ...]
         ) -> tuple[float, float, float]:  # fmt: skip
    """(stationarity, feasibility, complementarity) at x for the multipliers lam."""
    ce, ae, ci, ai = problem.constraints(x)
    le, li, ll, lu = lam
    station = g - ae.T @ le - ai.T @ li - ll + lu
    feas = max(
        np.abs(ce).max(initial=0.0),
        (-np.minimum(ci, 0.0)).max(initial=0.0),
    )
    lo_gap = np.where(np.isfinite(problem.lower), x - problem.lower, 0.0)
    hi_gap = np.where(np.isfinite(problem.upper), problem.upper - x, 0.0)
    comp = max(
        np.abs(li * ci).max(initial=0.0),
        np.abs(ll * lo_gap).max(initial=0.0),
        np.abs(lu * hi_gap).max(initial=0.0),
    )
    return float(np.abs(station).max(initial=0.0)), float(feas), float(comp)


def _violation(ce: FloatArray, ci: FloatArray) -> float:
    """||c_E||_1 + ||min(0, c_I)||_1."""
    return float(np.abs(ce).sum() - np.minimum(ci, 0.0).sum())


def _qp_step(b_mat: FloatArray, g: FloatArray, ce: FloatArray, ae: FloatArray, ci: FloatArray,
             ai: FloatArray, lo: FloatArray, hi: FloatArray, nu: float
             ) -> tuple[FloatArray, FloatArray, bool] | None:  # fmt: skip
    """The QP step p and its multipliers (rows: c_E, c_I, bounds lower, bounds upper), and
    whether the elastic form was needed; None if even that failed."""
    n = g.shape[0]
    fin_lo, fin_hi = np.flatnonzero(np.isfinite(lo)), np.flatnonzero(np.isfinite(hi))
    eye = np.eye(n)
    rows = np.vstack([ae, ai, eye[fin_lo], -eye[fin_hi]])
    rhs = np.concatenate([-ce, -ci, lo[fin_lo], -hi[fin_hi]])
    meq = ce.shape[0]
    x, u, status, _, _ = solve_qp(b_mat, g, np.ascontiguousarray(rows), rhs, meq, 1e-13,
                                  10 * (n + rows.shape[0]) + 10)  # fmt: skip
    if status == QP_OPTIMAL:
        return x, _spread(u, meq, ci.shape[0], n, fin_lo, fin_hi), False
    # elastic: p, v_E+, v_E-, w_I >= 0 with c_E + A_E p = v+ - v-, c_I + A_I p + w >= 0
    me, mi = meq, ci.shape[0]
    k = n + 2 * me + mi
    big = np.eye(k) * 1e-8
    big[:n, :n] = b_mat
    lin = np.concatenate([g, nu * np.ones(2 * me + mi)])
    er = np.zeros((me, k))
    er[:, :n] = ae
    er[:, n : n + me] = -np.eye(me)
    er[:, n + me : n + 2 * me] = np.eye(me)
    ir = np.zeros((mi, k))
    ir[:, :n] = ai
    ir[:, n + 2 * me :] = np.eye(mi)
    slack = np.hstack([np.zeros((2 * me + mi, n)), np.eye(2 * me + mi)])
    ek = np.eye(k)[:n]
    rows = np.vstack([er, ir, slack, ek[fin_lo], -ek[fin_hi]])
    rhs = np.concatenate([-ce, -ci, np.zeros(2 * me + mi), lo[fin_lo], -hi[fin_hi]])
    x, u, status, _, _ = solve_qp(big, lin, np.ascontiguousarray(rows), rhs, me, 1e-13,
                                  10 * (k + rows.shape[0]) + 10)  # fmt: skip
    if status != QP_OPTIMAL:
        return None
    u = np.concatenate([u[: me + mi], u[me + mi + 2 * me + mi :]])
    return x[:n], _spread(u, me, mi, n, fin_lo, fin_hi), True


def _spread(u: FloatArray, me: int, mi: int, n: int, fin_lo: np.ndarray, fin_hi: np.ndarray
            ) -> FloatArray:  # fmt: skip
    """QP multipliers laid out as (lam_E (me), lam_I (mi), lower (n), upper (n))."""
    out = np.zeros(me + mi + 2 * n)
    out[: me + mi] = u[: me + mi]
    out[me + mi + fin_lo] = u[me + mi : me + mi + fin_lo.size]
    out[me + mi + n + fin_hi] = u[me + mi + fin_lo.size :]
    return out


def _split(
    lam: FloatArray, me: int, mi: int, n: int
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """(lam_E, lam_I, lower, upper) of the layout of :func:`_spread`."""
    return lam[:me], lam[me : me + mi], lam[me + mi : me + mi + n], lam[me + mi + n :]


def sqp(problem: ConstrainedProblem, x0: FloatArray, options: SQPOptions | None = None
        ) -> SQPResult:  # fmt: skip
    """Solve ``problem`` from x0 (clipped into the bounds) by the module's method."""
    opts = options or SQPOptions()
    lo, hi = problem.lower, problem.upper
    x = np.clip(np.asarray(x0, dtype=np.float64), lo, hi)
    n = x.shape[0]
    b_mat = np.eye(n)
    f, g = problem.f(x), problem.grad(x)
    ce, ae, ci, ai = problem.constraints(x)
    me, mi = ce.shape[0], ci.shape[0]
    lam = np.zeros(me + mi + 2 * n)
    nu = 1.0
    history = []
    status = Status.MAX_ITER
    kkt = (np.inf, np.inf, np.inf)
    nit = 0
    for nit in range(opts.max_iter + 1):
        kkt = _kkt(problem, x, g, _split(lam, me, mi, n))
        history.append((f, *kkt))
        if max(kkt) <= opts.tol:
            status = Status.CONVERGED
            break
        if nit == opts.max_iter:
            break
        step = _qp_step(b_mat, g, ce, ae, ci, ai, lo - x, hi - x, nu)
        if step is None:
            status = Status.INFEASIBLE
            break
        p, lam_qp, _ = step
        nu = max(nu, float(np.abs(lam_qp[: me + mi]).max(initial=0.0)) + 1.0)
        phi = f + nu * _violation(ce, ci)
        slope = float(g @ p) - nu * _violation(ce, ci)
        alpha, accepted = 1.0, False
        x_new = x
        for trial in range(40):
            cand = np.clip(x + alpha * p, lo, hi)
            ce_t, _, ci_t, _ = problem.constraints(cand)
            phi_t = problem.f(cand) + nu * _violation(ce_t, ci_t)
            if phi_t <= phi + opts.armijo * alpha * min(slope, 0.0):
                x_new, accepted = cand, True
                break
            if trial == 0:  # second-order correction of the full step
                corr = _second_order(ce_t, ae, ci_t, ai, lam_qp[me : me + mi])
                cand2 = np.clip(x + p + corr, lo, hi)
                ce2, _, ci2, _ = problem.constraints(cand2)
                if problem.f(cand2) + nu * _violation(ce2, ci2) <= phi + opts.armijo * min(
                    slope, 0.0
                ):
                    x_new, accepted = cand2, True
                    break
            alpha *= 0.5
        if not accepted:
            status = Status.LINE_SEARCH_FAILED
            break
        g_old_l = g - ae.T @ lam_qp[:me] - ai.T @ lam_qp[me : me + mi]
        x_prev = x
        x = x_new
        f, g = problem.f(x), problem.grad(x)
        ce, ae, ci, ai = problem.constraints(x)
        lam = lam_qp
        g_new_l = g - ae.T @ lam[:me] - ai.T @ lam[me : me + mi]
        b_mat = _damped_bfgs(b_mat, x - x_prev, g_new_l - g_old_l)
    return SQPResult(x, *_split(lam, me, mi, n), status, nit, kkt, np.array(history))


def _second_order(ce: FloatArray, ae: FloatArray, ci: FloatArray, ai: FloatArray,
                  lam_i: FloatArray) -> FloatArray:  # fmt: skip
    """The least-norm step onto the linearized working set (the equalities and the
    inequalities with positive multipliers) at the trial point."""
    work = lam_i > 0.0
    a = np.vstack([ae, ai[work]])
    c = np.concatenate([ce, ci[work]])
    if a.shape[0] == 0:
        return np.zeros(ae.shape[1])
    sol, *_ = np.linalg.lstsq(a @ a.T, c, rcond=None)
    return -a.T @ sol


def _damped_bfgs(b_mat: FloatArray, s: FloatArray, y: FloatArray) -> FloatArray:
    """Powell's damped BFGS update of B (module text); B unchanged for a zero step."""
    bs = b_mat @ s
    sbs = float(s @ bs)
    if sbs <= 1e-300:
        return b_mat
    sy = float(s @ y)
    theta = 1.0 if sy >= 0.2 * sbs else 0.8 * sbs / (sbs - sy)
    r = theta * y + (1.0 - theta) * bs
    return b_mat - np.outer(bs, bs) / sbs + np.outer(r, r) / float(s @ r)
