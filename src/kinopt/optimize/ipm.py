r"""Primal-dual interior point (Nocedal & Wright, *Numerical Optimization*, 2nd ed., ch. 19),
compiled, for the problems of :mod:`kinopt.optimize.nlp`.

With slacks :math:`c_I(x) - s = 0`, s > 0, and the bounds kept strictly, the barrier problem

.. math:: \min_{x, s} f(x) - \mu \Big(\sum \log s_i + \sum \log(x_j - l_j)
    + \sum \log(u_j - x_j)\Big) \quad\text{s.t.}\quad c_E(x) = 0, \; c_I(x) - s = 0

is solved by Newton steps on its primal-dual conditions for a decreasing :math:`\mu`. The
slack, bound and inequality-multiplier steps are eliminated (:math:`\Sigma = Z_l (X - L)^{-1}
+ Z_u (U - X)^{-1}`, :math:`D = Y_I S^{-1}`), leaving

.. math:: \begin{bmatrix} \tilde W & A_E^T \\ A_E & -\delta_c I \end{bmatrix}
    \begin{bmatrix} \Delta x \\ -\Delta y_E \end{bmatrix} =
    \begin{bmatrix} -\nabla_x \mathcal L_\mu + A_I^T (\mu S^{-1} e - y_I - D (c_I - s)) \\
    -c_E \end{bmatrix}, \qquad \tilde W = W + \Sigma + A_I^T D A_I + \delta I,

with W the callback's Lagrangian Hessian (``hessian="exact"``) or a damped BFGS
approximation. **Inertia correction**: where :math:`\tilde W` is not positive definite,
:math:`\rho A_E^T A_E` is added first (:func:`~kinopt.optimize.sqp.augmentation`: the same
:math:`\Delta x` when :math:`\tilde W` is positive definite on the equalities' tangent
space); otherwise the system has the inertia (n, m_E, 0) a descent step
needs exactly when :math:`\tilde W` is positive definite and the Schur complement
:math:`A_E \tilde W^{-1} A_E^T + \delta_c I` is too (for full-rank :math:`A_E` the second
holds with :math:`\delta_c = 0`); so :math:`\tilde W` is Cholesky-factorized (banded:
O(n w^2) for half-bandwidth w, e.g. the block-tridiagonal waypoints of a motion) with
:math:`\delta = 0`, then :math:`\delta` from ``regularization`` (1 + max |W_ii|) up tenfold
until it succeeds, and :math:`\delta_c = 10^{-10}` is added where :math:`A_E` is rank
deficient. The fraction-to-the-boundary rule (:math:`\tau = \max(0.99, 1 - \mu)`) caps the
primal step (s, x - l, u - x) and, separately, the dual step (y_I, z_l, z_u), so no iterate
— and no point where the callback is evaluated — ever leaves the strict interior; the primal
step is then shortened by backtracking on the merit
:math:`\phi_\mu = f - \mu \sum \log(\cdot) + \nu \|(c_E, c_I - s)\|_1` (a full step whose
predicted decrease is at the merit's rounding level, ``TINY``, is taken when the merit does
not rise beyond that level). :math:`\mu` is
monotone: :math:`\mu \leftarrow \max(\text{tol}/10, \min(0.2\mu, \mu^{1.5}))` once the barrier
problem's KKT error is below :math:`10\mu`. After each step the bound and inequality
multipliers are reset into :math:`[\mu / (\kappa\, \text{gap}), \kappa \mu / \text{gap}]`,
:math:`\kappa = 10^{10}` (IPOPT's safeguard, Wachter & Biegler 2006, eq. 16), so the
primal-dual curvature cannot drift arbitrarily far from the primal barrier's.

**Met inequalities stay met**: an inequality met strictly at the start, :math:`c_i(x_0) > 0`,
keeps its slack equal to its value, :math:`s_i = c_i(x)`, at every iterate: the step is the
same Newton step (its linearized residual :math:`c_i - s_i` is 0), the merit is
:math:`+\infty` where :math:`c_i(x) \le 0` (so the line search backtracks as at a bound),
and every iterate satisfies it, like the bounds (a robot's clearances stay positive along
the whole solve; with free slacks a long step entered an obstacle and stalled there, the
linearized distance far away having no information). Inequalities violated at the start
get free slacks, as above.

Warm starts: x0 is moved strictly inside the bounds by at most ``PUSH`` (relative), ``lam0``
starts the multipliers (inequality multipliers at least :math:`\mu_0 / s`), and a small
``mu0`` keeps the barrier from pushing a good start off its active set.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from kinopt._jit import kernel, solve_clock
from kinopt._validate import FloatArray
from kinopt.optimize._dense import bandwidth, cholesky_apply, cholesky_factor
from kinopt.optimize.nlp import (
    HISTORY_COLUMNS,
    ConstrainedProblem,
    NLPOptions,
    NLPParams,
    NLPResult,
    damped_bfgs,
    entry_of,
    lagrangian_gradient,
    merit_accepts,
    record_iterate,
    result_of,
)
from kinopt.optimize.sqp import augmentation
from kinopt.status import (
    CODE_CONVERGED,
    CODE_LINE_SEARCH_FAILED,
    CODE_MAX_ITER,
    CODE_NON_FINITE,
)

__all__ = ["PUSH", "fraction_to_boundary", "ipm", "ipm_entry", "ipm_kernel"]

# Relative distance of the start from a bound: x moved to at least PUSH max(1, |x|) inside
# (at most a quarter of the bound interval), with cold multipliers mu0 / gap.
PUSH = 1e-2
# A warm start (mu0 < 1e-3) is moved only this far.
WARM_PUSH = 1e-8
_BACKTRACKS = 40
_DELTA_C = 1e-10
# The least gap [relative to max(1, |x|)] kept to a bound or of a slack: below it the gaps'
# rounding reaches 0 (the fraction to the boundary shrinks a gap by mu per step at most).
ROUNDING = 1e-14
# After each step z (x - l), z (u - x) and y_I s are kept within [mu / KAPPA, KAPPA mu].
KAPPA = 1e10


@kernel
def fraction_to_boundary(v: FloatArray, dv: FloatArray, tau: float, mask: np.ndarray) -> float:
    """Largest alpha in (0, 1] with v + alpha dv >= (1 - tau) v over the entries of ``mask``
    (v > 0 there)."""
    alpha = 1.0
    for i in range(v.shape[0]):
        if mask[i] and dv[i] < 0.0:
            alpha = min(alpha, -tau * v[i] / dv[i])
    return alpha


@kernel
def _merit(
    f: float, c: FloatArray, s: FloatArray, x: FloatArray, lower: FloatArray,
    upper: FloatArray, meq: int, mu: float, nu: float,
) -> float:  # fmt: skip
    """phi_mu of the module text (inf outside the strict interior)."""
    logs = 0.0
    viol = 0.0
    for i in range(c.shape[0]):
        if i < meq:
            viol += abs(c[i])
        else:
            si = s[i - meq]
            if not (si > 0.0):
                return np.inf
            logs += np.log(si)
            viol += abs(c[i] - si)
    for j in range(x.shape[0]):
        if np.isfinite(lower[j]):
            if not (x[j] > lower[j]):
                return np.inf
            logs += np.log(x[j] - lower[j])
        if np.isfinite(upper[j]):
            if not (x[j] < upper[j]):
                return np.inf
            logs += np.log(upper[j] - x[j])
    return f - mu * logs + nu * viol


@kernel
def _newton_step(
    wt: FloatArray, ae: FloatArray, rhs_x: FloatArray, ce: FloatArray, regularization: float
) -> tuple[FloatArray, FloatArray, bool]:
    """(dx, -dy_E) of the reduced system (module text), with the inertia correction."""
    n = rhs_x.shape[0]
    me = ce.shape[0]
    big = 0.0
    for j in range(n):
        big = max(big, abs(wt[j, j]))
    band = bandwidth(wt)  # e.g. block tridiagonal for a motion's waypoints
    low = wt.copy()
    ok = cholesky_factor(low, band)
    rho = 0.0
    if not ok and me > 0:  # W~ + rho A_E' A_E: the same dx, -dy_E less rho c_E
        rho = augmentation(wt, ae, low)
        if rho > 0.0:
            band = bandwidth(low)
            ok = cholesky_factor(low, band)
        if not ok:
            rho = 0.0
            band = bandwidth(wt)
    delta = 0.0
    for _ in range(25):
        if ok:
            break
        delta = regularization * (1.0 + big) if delta == 0.0 else 10.0 * delta
        low[:, :] = wt
        for j in range(n):
            low[j, j] += delta
        ok = cholesky_factor(low, band)
    v = np.zeros(me)
    dx = np.zeros(n)
    if not ok:
        return dx, v, False
    # dx = W~^-1 (r1 - A_E' v), v = S^-1 (A_E W~^-1 r1 - r2), S = A_E W~^-1 A_E' (+ delta_c)
    w_r1 = np.empty(n)
    cholesky_apply(low, rhs_x, w_r1, band)
    if me > 0:
        w_at = np.empty((me, n))  # rows: W~^-1 a_i
        for i in range(me):
            cholesky_apply(low, np.ascontiguousarray(ae[i]), w_at[i], band)
        schur = np.empty((me, me))
        rhs_v = np.empty(me)
        for i in range(me):
            acc = ce[i]  # -r2 = c_E
            for j in range(n):
                acc += ae[i, j] * w_r1[j]
            rhs_v[i] = acc
            for k in range(me):
                acc = 0.0
                for j in range(n):
                    acc += ae[i, j] * w_at[k, j]
                schur[i, k] = acc
        sl = schur.copy()
        if not cholesky_factor(sl):
            sl[:, :] = schur
            for i in range(me):
                sl[i, i] += _DELTA_C * (1.0 + abs(schur[i, i]))
            if not cholesky_factor(sl):
                return dx, v, False
        cholesky_apply(sl, rhs_v, v)
        for j in range(n):
            acc = w_r1[j]
            for i in range(me):
                acc -= w_at[i, j] * v[i]
            dx[j] = acc
        for i in range(me):
            v[i] -= rho * ce[i]
    else:
        dx[:] = w_r1
    return dx, v, True


@kernel(inline="always")
def ipm_kernel(
    evaluate: Any, data: Any, x0: FloatArray, lam0: FloatArray, lower: FloatArray,
    upper: FloatArray, meq: int, params: NLPParams,
) -> Any:  # fmt: skip
    """The method of the module text; returns (x, f, lam, z_l, z_u, status code, nit, nfev,
    kkt (3,), history (max_iter + 1, 5 + n)) as :func:`~kinopt.optimize.sqp.sqp_kernel`
    (inlined into each callback's entry point, as that)."""
    n = x0.shape[0]
    m = lam0.shape[0]
    mi = m - meq
    order = 2 if params.exact_hessian else 1
    has_lo = np.empty(n, dtype=np.bool_)
    has_hi = np.empty(n, dtype=np.bool_)
    push = WARM_PUSH if params.mu0 < 1e-3 else PUSH
    x = np.empty(n)
    for j in range(n):
        has_lo[j] = np.isfinite(lower[j])
        has_hi[j] = np.isfinite(upper[j])
        width = upper[j] - lower[j] if has_lo[j] and has_hi[j] else np.inf
        d = min(push * max(1.0, abs(x0[j])), 0.25 * width)
        x[j] = min(max(x0[j], lower[j] + d), upper[j] - d)
    lam = lam0.copy()
    g = np.empty(n)
    c = np.empty(m)
    jac = np.empty((m, n))
    w = np.zeros((n, n))
    f = evaluate(x, lam, data, order, g, w, c, jac)
    nfev = 1
    if not params.exact_hessian:
        w[:, :] = 0.0
        for j in range(n):
            w[j, j] = 1.0
    history = np.zeros((params.max_iter + 1, HISTORY_COLUMNS + n))
    kkt = np.full(3, np.inf)
    mu = params.mu0
    zl = np.zeros(n)
    zu = np.zeros(n)
    for j in range(n):
        if has_lo[j]:
            zl[j] = mu / (x[j] - lower[j])
        if has_hi[j]:
            zu[j] = mu / (upper[j] - x[j])
    if not (np.isfinite(f) and np.isfinite(c).all()):
        return x, f, lam, zl, zu, CODE_NON_FINITE, 0, nfev, kkt, history
    s = np.empty(mi)
    # inequalities met strictly at the start are kept met (s = c_I(x) at every iterate)
    kept = np.empty(mi, dtype=np.bool_)
    for i in range(mi):
        kept[i] = c[meq + i] > 0.0
        if kept[i]:
            s[i] = c[meq + i]
        else:
            s[i] = max(c[meq + i], max(1e-2, 10.0 * mu) if params.mu0 >= 1e-3 else 1e-8)
        lam[meq + i] = max(lam[meq + i], mu / s[i])
    nu = 1.0
    code = CODE_MAX_ITER
    nit = 0
    alpha = 0.0
    ones = np.ones(mi, dtype=np.bool_)
    gap_l = np.empty(n)
    gap_u = np.empty(n)
    lag = np.empty(n)
    lag_old = np.empty(n)
    gt = np.empty(n)
    wt_scratch = np.empty((n, n))
    ct = np.empty(m)
    jt = np.empty((m, n))
    while True:
        if record_iterate(x, f, g, c, jac, meq, lam, zl, zu, lower, upper, alpha, nit, params,
                          kkt, history):  # fmt: skip
            code = CODE_CONVERGED
            break
        if nit == params.max_iter:
            break
        for j in range(n):
            gap_l[j] = x[j] - lower[j] if has_lo[j] else 1.0
            gap_u[j] = upper[j] - x[j] if has_hi[j] else 1.0
        # the barrier problem's KKT error decides when mu falls
        lagrangian_gradient(g, jac, lam, lag)
        err = 0.0
        for j in range(n):
            err = max(err, abs(lag[j] - zl[j] + zu[j]))
            if has_lo[j]:
                err = max(err, abs(gap_l[j] * zl[j] - mu))
            if has_hi[j]:
                err = max(err, abs(gap_u[j] * zu[j] - mu))
        for i in range(m):
            if i < meq:
                err = max(err, abs(c[i]))
            else:
                err = max(err, abs(c[i] - s[i - meq]), abs(s[i - meq] * lam[i] - mu))
        if err <= 10.0 * mu:
            mu = max(params.tol / 10.0, min(0.2 * mu, mu**1.5))
        # reduced Newton system
        wt = w.copy()
        rhs_x = np.empty(n)
        for j in range(n):
            sig = 0.0
            if has_lo[j]:
                sig += zl[j] / gap_l[j]
            if has_hi[j]:
                sig += zu[j] / gap_u[j]
            wt[j, j] += sig
            r = -lag[j]  # -(grad f - A_E' y_E - A_I' y_I) - mu/gap_l + mu/gap_u terms below
            if has_lo[j]:
                r += mu / gap_l[j]
            if has_hi[j]:
                r -= mu / gap_u[j]
            rhs_x[j] = r
        for i in range(mi):
            row = meq + i
            d = lam[row] / s[i]
            t = mu / s[i] - lam[row] - d * (c[row] - s[i])
            for j in range(n):
                aij = jac[row, j]
                if aij != 0.0:
                    rhs_x[j] += aij * t
                    for k in range(n):
                        wt[j, k] += d * aij * jac[row, k]
        dx, v, ok = _newton_step(wt, jac[:meq], rhs_x, c[:meq], params.regularization)
        if not ok:
            code = CODE_LINE_SEARCH_FAILED
            break
        ds = np.empty(mi)
        dyi = np.empty(mi)
        for i in range(mi):
            row = meq + i
            acc = c[row] - s[i]
            for j in range(n):
                acc += jac[row, j] * dx[j]
            ds[i] = acc
            dyi[i] = mu / s[i] - lam[row] - lam[row] / s[i] * acc
        dzl = np.zeros(n)
        dzu = np.zeros(n)
        for j in range(n):
            if has_lo[j]:
                dzl[j] = mu / gap_l[j] - zl[j] - zl[j] / gap_l[j] * dx[j]
            if has_hi[j]:
                dzu[j] = mu / gap_u[j] - zu[j] + zu[j] / gap_u[j] * dx[j]
        tau = max(0.99, 1.0 - mu)
        a_pri = min(
            fraction_to_boundary(s, ds, tau, ones),
            fraction_to_boundary(gap_l, dx, tau, has_lo),
            fraction_to_boundary(gap_u, -dx, tau, has_hi),
        )
        yi = lam[meq:].copy()
        a_dual = min(
            fraction_to_boundary(yi, dyi, tau, ones),
            fraction_to_boundary(zl, dzl, tau, has_lo),
            fraction_to_boundary(zu, dzu, tau, has_hi),
        )
        for i in range(meq):
            nu = max(nu, abs(lam[i] - v[i]))
        for i in range(mi):
            nu = max(nu, abs(yi[i] + dyi[i]))
        phi = _merit(f, c, s, x, lower, upper, meq, mu, nu)
        decrease = 0.0
        for j in range(n):
            decrease += dx[j] * rhs_x[j]
        decrease = max(0.0, decrease)
        alpha = a_pri
        xt = np.empty(n)
        stt = np.empty(mi)
        accepted = False
        ft = f
        lam_t = lam.copy()  # the multipliers after the dual step (it does not depend on alpha)
        for i in range(meq):
            lam_t[i] -= a_dual * v[i]
        for i in range(mi):
            lam_t[meq + i] += a_dual * dyi[i]
        for _ in range(_BACKTRACKS):
            for j in range(n):
                xt[j] = x[j] + alpha * dx[j]
            # with its derivatives: an accepted trial needs no second evaluation
            ft = evaluate(xt, lam_t, data, order, gt, wt_scratch, ct, jt)
            nfev += 1
            for i in range(mi):
                # a kept inequality's slack is its value: the merit is inf where it fails
                stt[i] = ct[meq + i] if kept[i] else s[i] + alpha * ds[i]
            if np.isfinite(ft) and np.isfinite(ct).all():
                phi_t = _merit(ft, ct, stt, xt, lower, upper, meq, mu, nu)
                if merit_accepts(phi_t, phi, decrease, alpha, params.armijo, alpha == a_pri):
                    accepted = True
                    break
            alpha *= 0.5
            if alpha < 1e-12:
                break
        if not accepted:
            if not (np.isfinite(ft) and np.isfinite(ct).all()):
                code = CODE_NON_FINITE
                break
            if (stt <= 0.0).any():
                code = CODE_LINE_SEARCH_FAILED
                break
            # take the shortest step tried: the merit's model may be poor, the barrier
            # keeps the point interior
        lam[:] = lam_t
        for j in range(n):
            zl[j] += a_dual * dzl[j]
            zu[j] += a_dual * dzu[j]
        lagrangian_gradient(g, jac, lam, lag_old)  # old Jacobian, new multipliers
        # strictly inside in floating point too: a gap the fraction to the boundary shrank
        # below the rounding of x is put back to it (a shift of one ulp or so)
        stale = False  # whether the trial's evaluation no longer holds at (x, lam)
        for j in range(n):
            floor = ROUNDING * max(1.0, abs(xt[j]))
            if has_lo[j] and xt[j] - lower[j] < floor:
                xt[j] = lower[j] + floor
                stale = True
            if has_hi[j] and upper[j] - xt[j] < floor:
                xt[j] = upper[j] - floor
                stale = True
        for i in range(mi):
            if not kept[i]:
                stt[i] = max(stt[i], ROUNDING * max(1.0, abs(ct[meq + i])))
        s_step = xt - x
        x[:] = xt
        s[:] = stt
        # keep each primal-dual product within a factor KAPPA of mu (IPOPT's safeguard)
        for j in range(n):
            if has_lo[j]:
                gap = x[j] - lower[j]
                zl[j] = min(max(zl[j], mu / (KAPPA * gap)), KAPPA * mu / gap)
            if has_hi[j]:
                gap = upper[j] - x[j]
                zu[j] = min(max(zu[j], mu / (KAPPA * gap)), KAPPA * mu / gap)
        for i in range(mi):
            safe = min(max(lam[meq + i], mu / (KAPPA * s[i])), KAPPA * mu / s[i])
            stale = stale or (safe != lam[meq + i] and params.exact_hessian)
            lam[meq + i] = safe
        if stale:
            f = evaluate(x, lam, data, order, g, wt_scratch, c, jac)
            nfev += 1
        else:
            f = ft
            g[:] = gt
            c[:] = ct
            jac[:, :] = jt
        nit += 1
        if params.exact_hessian:
            w[:, :] = wt_scratch
        else:
            lagrangian_gradient(g, jac, lam, lag)
            damped_bfgs(w, s_step, lag - lag_old)
    return x, f, lam, zl, zu, code, nit, nfev, kkt, history


def ipm_entry(evaluate: Any) -> Any:
    """The compiled entry ``(data, x0, lam0, lower, upper, meq, params) -> tuple`` of
    :func:`ipm_kernel` for a compiled callback ``evaluate``
    (:func:`~kinopt.optimize.nlp.entry_of`)."""
    return entry_of(ipm_kernel, evaluate)


def ipm(
    problem: ConstrainedProblem, x0: Any, *, options: NLPOptions | None = None,
    multipliers0: Any = None,
) -> NLPResult:
    """Solve ``problem`` from x0 (moved strictly inside the bounds) by the module's method;
    ``multipliers0`` (m,) warm-starts the multipliers; pass ``NLPOptions(mu0=1e-6)`` with a warm
    start."""
    start = solve_clock()
    opts = options or NLPOptions()
    x, lam = problem.start(x0, multipliers0)
    run = problem.solvers[1] if problem.solvers is not None else ipm_entry(problem.evaluate)
    raw = run(
        problem.data, x, lam, problem.lower, problem.upper, problem.meq,
        opts.params(problem.hessian == "exact"),
    )  # fmt: skip
    return result_of(raw, problem.meq, start)
