r"""Primal-dual interior point (Nocedal & Wright, *Numerical Optimization*, 2nd ed., ch. 19)
for the problems of :class:`kinopt.optimize.sqp.ConstrainedProblem`.

With slacks :math:`c_I(x) - s = 0`, s > 0, and the bounds kept strictly, the barrier problem

.. math:: \min_{x, s} f(x) - \mu \Big(\sum \log s_i + \sum \log(x_j - l_j)
    + \sum \log(u_j - x_j)\Big) \quad\text{s.t.}\quad c_E(x) = 0, \; c_I(x) - s = 0

is solved by Newton steps on its primal-dual conditions for a decreasing :math:`\mu`. The
slack, bound and inequality-multiplier steps are eliminated (:math:`\Sigma = Z_l (X - L)^{-1}
+ Z_u (U - X)^{-1}`, :math:`D = Y_I S^{-1}`), leaving

.. math:: \begin{bmatrix} W + \Sigma + A_I^T D A_I + \delta I & A_E^T \\ A_E & 0 \end{bmatrix}
    \begin{bmatrix} \Delta x \\ -\Delta y_E \end{bmatrix} =
    \begin{bmatrix} -\nabla_x \mathcal L_\mu + A_I^T (\mu S^{-1} e - y_I - D (c_I - s)) \\
    -c_E \end{bmatrix}

with W a damped BFGS approximation of the Lagrangian's Hessian and :math:`\delta \ge 0` the
inertia correction: raised (from 1e-8, tenfold) until the matrix has n positive and
:math:`m_E` negative eigenvalues. The fraction-to-the-boundary rule
(:math:`\tau = \max(0.99, 1 - \mu)`) caps the primal step (s, x - l, u - x) and, separately,
the dual step (y_I, z_l, z_u), so no iterate ever leaves the strict interior; the primal
step is then shortened by backtracking on the merit
:math:`\phi_\mu = f - \mu \sum \log(\cdot) + \nu \|(c_E, c_I - s)\|_1`. :math:`\mu` is
monotone: :math:`\mu \leftarrow \max(\text{tol}/10, \min(0.2\mu, \mu^{1.5}))` once the barrier
problem's KKT error is below :math:`10\mu`.
"""

from __future__ import annotations

import numpy as np

from kinopt._validate import FloatArray
from kinopt.optimize.sqp import ConstrainedProblem, SQPOptions, SQPResult, _damped_bfgs, _kkt
from kinopt.status import Status

__all__ = ["ipm"]

# Smallest distance [units of x] of the start from a bound.
_PUSH = 1e-2


def _interior(x: FloatArray, lo: FloatArray, hi: FloatArray) -> FloatArray:
    """x moved strictly inside [lo, hi]."""
    width = np.where(np.isfinite(hi - lo), hi - lo, np.inf)
    push = np.minimum(_PUSH * np.maximum(1.0, np.abs(x)), 0.25 * width)
    return np.minimum(np.maximum(x, lo + push), hi - push)


def _fraction_to_boundary(v: FloatArray, dv: FloatArray, tau: float) -> float:
    """Largest alpha in (0, 1] with v + alpha dv >= (1 - tau) v (v > 0)."""
    neg = dv < 0.0
    if not neg.any():
        return 1.0
    return float(min(1.0, (-tau * v[neg] / dv[neg]).min()))


def ipm(problem: ConstrainedProblem, x0: FloatArray, options: SQPOptions | None = None
        ) -> SQPResult:  # fmt: skip
    """Solve ``problem`` from x0 (moved strictly inside the bounds); the result's fields as
    :class:`~kinopt.optimize.sqp.SQPResult` (bound multipliers z_l, z_u)."""
    opts = options or SQPOptions()
    lo, hi = problem.lower, problem.upper
    x = _interior(np.asarray(x0, dtype=np.float64), lo, hi)
    n = x.shape[0]
    has_lo, has_hi = np.isfinite(lo), np.isfinite(hi)
    f, g = problem.f(x), problem.grad(x)
    ce, ae, ci, ai = problem.constraints(x)
    me, mi = ce.shape[0], ci.shape[0]
    s = np.maximum(ci, 1e-2)
    y_e, y_i = np.zeros(me), np.ones(mi)
    mu = 0.1
    z_l = np.where(has_lo, mu / np.where(has_lo, x - lo, 1.0), 0.0)
    z_u = np.where(has_hi, mu / np.where(has_hi, hi - x, 1.0), 0.0)
    w = np.eye(n)
    nu = 1.0
    history = []
    status = Status.MAX_ITER
    kkt = (np.inf, np.inf, np.inf)
    nit = 0
    for nit in range(opts.max_iter + 1):
        kkt = _kkt(problem, x, g, (y_e, y_i, z_l, z_u))
        history.append((f, *kkt))
        if max(kkt) <= opts.tol:
            status = Status.CONVERGED
            break
        if nit == opts.max_iter:
            break
        gap_l = np.where(has_lo, x - lo, 1.0)
        gap_u = np.where(has_hi, hi - x, 1.0)
        # the barrier problem's KKT error decides when mu falls
        barrier_err = max(
            float(np.abs(g - ae.T @ y_e - ai.T @ y_i - z_l + z_u).max(initial=0.0)),
            float(np.abs(ce).max(initial=0.0)), float(np.abs(ci - s).max(initial=0.0)),
            float(np.abs(s * y_i - mu).max(initial=0.0)),
            float(np.abs(np.where(has_lo, gap_l * z_l - mu, 0.0)).max(initial=0.0)),
            float(np.abs(np.where(has_hi, gap_u * z_u - mu, 0.0)).max(initial=0.0)),
        )  # fmt: skip
        if barrier_err <= 10.0 * mu:
            mu = max(opts.tol / 10.0, min(0.2 * mu, mu**1.5))
        sig = np.where(has_lo, z_l / gap_l, 0.0) + np.where(has_hi, z_u / gap_u, 0.0)
        d = y_i / s
        grad_b = (
            g - ae.T @ y_e - np.where(has_lo, mu / gap_l, 0.0) + np.where(has_hi, mu / gap_u, 0.0)
        )  # grad_x of the barrier Lagrangian without the inequality term
        rhs_x = -(grad_b - ai.T @ y_i) + ai.T @ (mu / s - y_i - d * (ci - s))
        h = w + np.diag(sig) + ai.T @ (d[:, None] * ai)
        delta = 0.0
        step = None
        for _ in range(30):
            k = np.zeros((n + me, n + me))
            k[:n, :n] = h + delta * np.eye(n)
            k[:n, n:] = ae.T
            k[n:, :n] = ae
            eig = np.linalg.eigvalsh(k)
            if (eig > 1e-12).sum() == n and (eig < -1e-12).sum() == me:
                step = np.linalg.solve(k, np.concatenate([rhs_x, -ce]))
                break
            delta = 1e-8 if delta == 0.0 else 10.0 * delta
        if step is None:
            status = Status.LINE_SEARCH_FAILED
            break
        dx, dy_e = step[:n], -step[n:]
        ds = ci + ai @ dx - s
        dy_i = mu / s - y_i - d * ds
        dz_l = np.where(has_lo, mu / gap_l - z_l - z_l / gap_l * dx, 0.0)
        dz_u = np.where(has_hi, mu / gap_u - z_u + z_u / gap_u * dx, 0.0)
        tau = max(0.99, 1.0 - mu)
        a_pri = min(
            _fraction_to_boundary(s, ds, tau),
            _fraction_to_boundary(gap_l[has_lo], dx[has_lo], tau),
            _fraction_to_boundary(gap_u[has_hi], -dx[has_hi], tau),
        )
        a_dual = min(
            _fraction_to_boundary(y_i, dy_i, tau),
            _fraction_to_boundary(z_l[has_lo], dz_l[has_lo], tau),
            _fraction_to_boundary(z_u[has_hi], dz_u[has_hi], tau),
        )
        nu = max(nu, float(np.abs(np.concatenate([y_e + dy_e, y_i + dy_i])).max(initial=0.0)))

        def merit(xv: FloatArray, sv: FloatArray, nu: float = nu, mu: float = mu) -> float:
            cev, _, civ, _ = problem.constraints(xv)
            logs = np.log(sv).sum() + np.log(xv[has_lo] - lo[has_lo]).sum()
            logs += np.log(hi[has_hi] - xv[has_hi]).sum()
            return float(problem.f(xv) - mu * logs + nu * (np.abs(cev).sum()
                                                           + np.abs(civ - sv).sum()))  # fmt: skip

        phi = merit(x, s)
        alpha = a_pri
        for _ in range(40):
            x_t, s_t = x + alpha * dx, s + alpha * ds
            if merit(x_t, s_t) <= phi - 1e-4 * alpha * max(0.0, -float(dx @ rhs_x)) or (
                alpha < 1e-10
            ):
                break
            alpha *= 0.5
        lag_old = g - ae.T @ (y_e + a_dual * dy_e) - ai.T @ (y_i + a_dual * dy_i)
        x_prev = x
        x, s = x + alpha * dx, s + alpha * ds
        y_e, y_i = y_e + a_dual * dy_e, y_i + a_dual * dy_i
        z_l, z_u = z_l + a_dual * dz_l, z_u + a_dual * dz_u
        f, g = problem.f(x), problem.grad(x)
        ce, ae, ci, ai = problem.constraints(x)
        w = _damped_bfgs(w, x - x_prev, g - ae.T @ y_e - ai.T @ y_i - lag_old)
    return SQPResult(x, y_e, y_i, z_l, z_u, status, nit, kkt, np.array(history))
