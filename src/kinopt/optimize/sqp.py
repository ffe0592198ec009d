r"""Line-search sequential quadratic programming (Nocedal & Wright, *Numerical Optimization*,
2nd ed., Algorithm 18.3), compiled, for the problems of :mod:`kinopt.optimize.nlp`.

Each iteration solves the QP

.. math:: \min_p \tfrac12 p^T B p + \nabla f^T p \quad\text{s.t.}\quad
    c_E + A_E p = 0, \quad c_I + A_I p \ge 0, \quad l - x \le p \le u - x

with the dense dual active-set solver of :mod:`kinopt.optimize.qp`. B is the callback's
Lagrangian Hessian (``hessian="exact"``; where it is not positive definite, first augmented
by :math:`\rho A_E^T A_E` (:func:`augmentation`: the same step when B is positive definite on
the equalities' tangent space), else shifted by :math:`\delta I`: first :math:`\delta` =
``regularization`` (1 + max |H_ii|), enough for a semidefinite Gauss-Newton matrix, then
:math:`10^{-3}` (1 + max |H_ii|) growing tenfold until the QP's Cholesky factorization
succeeds, N&W Algorithm 3.3) or a damped BFGS approximation (``hessian="bfgs"``, Powell's
damping,
:func:`~kinopt.optimize.nlp.damped_bfgs`, with :math:`s = x^+ - x`,
:math:`y = \nabla_x L(x^+, \lambda^+) - \nabla_x L(x, \lambda^+)`). The step length comes
from a backtracking line search on the :math:`\ell_1` merit function

.. math:: \phi(x) = f(x) + \nu \big(\|c_E(x)\|_1 + \|\min(0, c_I(x))\|_1\big),

:math:`\nu` set each iteration by Powell's rule, :math:`\nu \leftarrow \max(\|\lambda\|_\infty
+ 1, (\nu + \|\lambda\|_\infty + 1) / 2)` (so the QP step is a descent direction of
:math:`\phi`: :math:`D\phi(x; p) \le \nabla f^T p - \nu \|c^-\|_1`; a weight raised by the
huge multipliers of a far-off iterate falls back instead of freezing the steps: with the
monotone rule a 10-stage motion of the suite crept at steps of 4e-6 for 490 iterations).
A full step whose predicted decrease is below the merit's rounding (``TINY``
:math:`\max(1, |\phi|)`) is taken when the merit does not rise beyond that level.
When the full step is refused, a second-order correction (the least-norm step :math:`\hat p
= -A_W^T (A_W A_W^T)^{-1} c_W(x + p)` onto the working constraints) is tried once against
the Maratos effect. **Feasibility guard**: a trial point is also refused where an inequality
met at x, :math:`c_i(x) > 0`, whose linearization keeps at least ``GUARD`` = 1/2 of it over
the step (:math:`c_i + A_i \Delta x \ge c_i / 2`) is violated: the model was wrong to first
order there (e.g. an obstacle's saturated distance, which has no gradient, crossed by a long
step), and the :math:`\ell_1` merit alone would accept the crossing into a region whose only
stationary points are infeasible. Active inequalities (the curvature of a tangential step)
are left to the merit and the correction. A QP without a solution (inconsistent linearized
constraints) is replaced by its elastic form: the equalities relaxed by slacks :math:`v^\pm
\ge 0`, each inequality violated at x by its own slack :math:`w_i \ge 0` and the met ones by
one common slack (so the QP stays narrow however many rows there are), charged :math:`\nu
(1^T v^+ + 1^T v^- + 1^T w)`, which always has a solution; an elastic step of zero length at
an infeasible point (a stationary point of the violation) ends the run as INFEASIBLE.

Warm starts: ``lam0`` (the multipliers of a previous solve) starts the Hessian of the
Lagrangian and the merit weight; x0 is clipped into the bounds. Every iterate lies in [l, u].
"""

from __future__ import annotations

from typing import Any

import numpy as np

from kinopt._jit import kernel, solve_clock
from kinopt._validate import FloatArray
from kinopt.optimize._dense import bandwidth, cholesky_factor, cholesky_solve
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
from kinopt.optimize.qp import QP_NOT_CONVEX, QP_OPTIMAL, no_guess, solve_qp
from kinopt.status import (
    CODE_CONVERGED,
    CODE_INFEASIBLE,
    CODE_LINE_SEARCH_FAILED,
    CODE_MAX_ITER,
    CODE_NON_FINITE,
)

__all__ = ["qp_step", "sqp", "sqp_entry", "sqp_kernel"]

# Most halvings of the merit line search.
_BACKTRACKS = 40
# QP feasibility tolerance [units of c].
_QP_TOL = 1e-13
# A met inequality whose linearization keeps at least this fraction of it is kept met.
GUARD = 0.5


@kernel
def _violation(c: FloatArray, meq: int) -> float:
    """||c_E||_1 + ||min(0, c_I)||_1."""
    v = 0.0
    for i in range(c.shape[0]):
        v += abs(c[i]) if i < meq else max(0.0, -c[i])
    return v


@kernel
def qp_step(
    b: FloatArray, g: FloatArray, c: FloatArray, jac: FloatArray, meq: int, lo: FloatArray,
    hi: FloatArray, nu: float, regularization: float, lam: FloatArray, zl0: FloatArray,
    zu0: FloatArray,
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, int]:  # fmt: skip
    """The SQP step of the module text: (p, lam (m,), z_l (n,), z_u (n,), kind) with kind 0
    (the QP), 1 (its elastic form) or -1 (no step). lo, hi: the bounds on p (l - x, u - x).
    Where b is not positive definite it is shifted (module text; b itself is not changed).
    The QP starts warm from the rows whose multipliers (lam, zl0, zu0: the last step's, or
    the caller's) are positive. A met inequality with a zero gradient row (a saturated
    clearance row) is left out of the QP: it holds for every step (multiplier 0)."""
    n, m = g.shape[0], c.shape[0]
    n_lo = 0
    n_hi = 0
    for j in range(n):
        n_lo += np.isfinite(lo[j])
        n_hi += np.isfinite(hi[j])
    live = np.empty(m, dtype=np.int64)  # the constraint rows the QP keeps
    ml = 0
    for i in range(m):
        keep = i < meq or c[i] < 0.0
        j = 0
        while not keep and j < n:
            keep = jac[i, j] != 0.0
            j += 1
        if keep:
            live[ml] = i
            ml += 1
    rows = np.zeros((ml + n_lo + n_hi, n))
    rhs = np.empty(ml + n_lo + n_hi)
    guess = np.zeros(ml + n_lo + n_hi, dtype=np.bool_)
    for r in range(ml):
        rows[r] = jac[live[r]]
        rhs[r] = -c[live[r]]
        guess[r] = live[r] >= meq and lam[live[r]] > 0.0
    k = ml
    for j in range(n):
        if np.isfinite(lo[j]):
            rows[k, j] = 1.0
            rhs[k] = lo[j]
            guess[k] = zl0[j] > 0.0
            k += 1
    for j in range(n):
        if np.isfinite(hi[j]):
            rows[k, j] = -1.0
            rhs[k] = -hi[j]
            guess[k] = zu0[j] > 0.0
            k += 1
    big = 0.0
    for j in range(n):
        big = max(big, abs(b[j, j]))
    gm = b.copy()
    x, ul, status, _, _ = solve_qp(gm, g, rows, rhs, meq, _QP_TOL, 10 * (n + k) + 10, guess)
    rho = 0.0
    if status == QP_NOT_CONVEX and meq > 0:  # B + rho A_E' A_E: the same step (module text)
        rho = augmentation(b, jac[:meq], gm)
        if rho > 0.0:
            x, ul, status, _, _ = solve_qp(gm, g, rows, rhs, meq, _QP_TOL, 10 * (n + k) + 10,
                                           guess)  # fmt: skip
            if status == QP_OPTIMAL:
                for i in range(meq):
                    ul[i] += rho * c[i]
    shift = regularization * (1.0 + big)  # first enough for a semidefinite (Gauss-Newton) B
    for _ in range(12):
        if status != QP_NOT_CONVEX:
            break
        gm[:, :] = b
        for j in range(n):
            gm[j, j] += shift
        x, ul, status, _, _ = solve_qp(gm, g, rows, rhs, meq, _QP_TOL, 10 * (n + k) + 10,
                                       guess)  # fmt: skip
        rho = 0.0
        shift = 1e-3 * (1.0 + big) if shift < 1e-3 * (1.0 + big) else 10.0 * shift
    zl = np.zeros(n)
    zu = np.zeros(n)
    u = np.zeros(m + n_lo + n_hi)  # the multipliers of every row (0 for those left out)
    for r in range(ml):
        u[live[r]] = ul[r]
    u[m:] = ul[ml:]
    if status == QP_OPTIMAL:
        _bound_multipliers(u, m, lo, hi, zl, zu)
        return x, u[:m].copy(), zl, zu, 0
    if status == QP_NOT_CONVEX:
        return x, np.zeros(m), zl, zu, -1
    # elastic: (p, v+ (meq), v- (meq), w) with c_E + A_E p = v+ - v-, c_I + A_I p + w_i >= 0
    # where each inequality violated at x has its own w_i and the others share one (so the
    # QP stays narrow however many rows are met), slacks >= 0, charged nu each
    mi = m - meq
    slack_of = np.empty(mi, dtype=np.int64)
    own = 0
    for i in range(mi):
        if c[meq + i] < 0.0:
            slack_of[i] = own
            own += 1
    shared = own
    for i in range(mi):
        if c[meq + i] >= 0.0:
            slack_of[i] = shared
    ns = 2 * meq + own + (1 if own < mi else 0)
    kk = n + ns
    ge = np.zeros((kk, kk))
    ge[:n, :n] = gm
    for j in range(n, kk):
        ge[j, j] = 1e-8 * (1.0 + big)
    ae = np.empty(kk)
    ae[:n] = g
    ae[n:] = nu
    erows = np.zeros((m + ns + n_lo + n_hi, kk))
    erhs = np.zeros(m + ns + n_lo + n_hi)
    erows[:m, :n] = jac
    erhs[:m] = -c
    for i in range(meq):
        erows[i, n + i] = -1.0
        erows[i, n + meq + i] = 1.0
    for i in range(mi):
        erows[meq + i, n + 2 * meq + slack_of[i]] = 1.0
    for j in range(ns):
        erows[m + j, n + j] = 1.0
    erows[m + ns :, :n] = rows[ml:]
    erhs[m + ns :] = rhs[ml:]
    xe, ue, status, _, _ = solve_qp(ge, ae, erows, erhs, meq, _QP_TOL, 10 * (kk + m + ns) + 10,
                                    no_guess())  # fmt: skip
    if status != QP_OPTIMAL:
        return x, np.zeros(m), zl, zu, -1
    ub = np.empty(n_lo + n_hi + m)  # the bound rows' multipliers after the m constraint rows
    ub[:m] = ue[:m]
    ub[m:] = ue[m + ns :]
    _bound_multipliers(ub, m, lo, hi, zl, zu)
    return xe[:n].copy(), ue[:m].copy(), zl, zu, 1


@kernel
def augmentation(b: FloatArray, ae: FloatArray, out: FloatArray) -> float:
    r"""The smallest :math:`\rho = 10^k (1 + \max|B_{jj}|) / (1 + \max_j (A_E^T A_E)_{jj})`,
    k = -2 .. 6, for which :math:`B + \rho A_E^T A_E` is positive definite, written into
    ``out`` (not factorized); 0 if none is (``out`` is then garbage). On
    :math:`A_E p = -c_E` the term adds only the constant :math:`\rho \|c_E\|^2 / 2`, so a
    QP (or Newton system) with it has the same primal step, and its equality multipliers
    are those of the original less
    :math:`\rho c_E`: it convexifies a Lagrangian Hessian that is positive definite only on
    the constraints' tangent space without changing the Newton step."""
    n = b.shape[0]
    me = ae.shape[0]
    ata = np.zeros((n, n))
    for i in range(me):
        for a in range(n):
            if ae[i, a] != 0.0:
                for c in range(n):
                    ata[a, c] += ae[i, a] * ae[i, c]
    big_b = 0.0
    big_a = 0.0
    for j in range(n):
        big_b = max(big_b, abs(b[j, j]))
        big_a = max(big_a, ata[j, j])
    test = np.empty((n, n))
    band = -1
    for k in range(-2, 7):
        rho = 10.0**k * (1.0 + big_b) / (1.0 + big_a)
        for a in range(n):
            for c in range(n):
                out[a, c] = b[a, c] + rho * ata[a, c]
        if band < 0:
            band = bandwidth(out)
        test[:, :] = out
        if cholesky_factor(test, band):
            return rho
    return 0.0


@kernel
def _bound_multipliers(
    u: FloatArray, m: int, lo: FloatArray, hi: FloatArray, zl: FloatArray, zu: FloatArray
) -> None:
    """Spread the QP multipliers of the bound rows (after the m constraint rows, lower bounds
    then upper, finite ones only) into z_l, z_u."""
    k = m
    for j in range(lo.shape[0]):
        if np.isfinite(lo[j]):
            zl[j] = u[k]
            k += 1
    for j in range(hi.shape[0]):
        if np.isfinite(hi[j]):
            zu[j] = u[k]
            k += 1


@kernel
def _second_order(c: FloatArray, jac: FloatArray, meq: int, lam: FloatArray) -> FloatArray:
    """The least-norm step onto the linearized working set at the trial point (module text):
    the equalities and the inequalities with positive multipliers."""
    m, n = jac.shape
    work = np.empty(m, dtype=np.int64)
    w = 0
    for i in range(m):
        if i < meq or lam[i] > 0.0:
            work[w] = i
            w += 1
    corr = np.zeros(n)
    if w == 0:
        return corr
    aat = np.empty((w, w))
    for a in range(w):
        for b in range(w):
            acc = 0.0
            for j in range(n):
                acc += jac[work[a], j] * jac[work[b], j]
            aat[a, b] = acc
    cw = np.empty(w)
    for a in range(w):
        cw[a] = c[work[a]]
    sol = np.empty(w)
    if not cholesky_solve(aat, cw, sol):
        return corr
    for a in range(w):
        for j in range(n):
            corr[j] -= jac[work[a], j] * sol[a]
    return corr


@kernel
def _kept(ct: FloatArray, c: FloatArray, change: FloatArray, meq: int, tol: float) -> bool:
    """The guard of the module text: False where an inequality met at x whose linearization
    stays above GUARD c_i(x) over the step (``change`` = A dx) is violated (below -tol) at
    the trial point."""
    for i in range(meq, c.shape[0]):
        if c[i] > 0.0 and c[i] + change[i] >= GUARD * c[i] and ct[i] < -tol:
            return False
    return True


@kernel
def _finite(f: float, c: FloatArray) -> bool:
    if not np.isfinite(f):
        return False
    for i in range(c.shape[0]):
        if not np.isfinite(c[i]):
            return False
    return True


@kernel(inline="always")
def sqp_kernel(
    evaluate: Any, data: Any, x0: FloatArray, lam0: FloatArray, lower: FloatArray,
    upper: FloatArray, meq: int, params: NLPParams,
) -> Any:  # fmt: skip
    """The method of the module text; returns (x, f, lam, z_l, z_u, status code, nit, nfev,
    kkt (3,), history (max_iter + 1, 5 + n)).

    ``inline="always"``: each callback gets its own cached entry point that names it as a
    global (:func:`sqp_entry` makes one for any callback, compiled once per process).
    Inlined, not called: called with the callback as an argument, the first compile of an
    IK entry took 56 s against 46 s inlined (the IK driver is the other way round: its
    inlining copied a far larger IR, :mod:`kinopt._jit`)."""
    n = x0.shape[0]
    m = lam0.shape[0]
    order = 2 if params.exact_hessian else 1
    x = np.empty(n)
    for j in range(n):
        x[j] = min(max(x0[j], lower[j]), upper[j])
    lam = lam0.copy()
    zl = np.zeros(n)
    zu = np.zeros(n)
    g = np.empty(n)
    h = np.zeros((n, n))
    c = np.empty(m)
    jac = np.empty((m, n))
    f = evaluate(x, lam, data, order, g, h, c, jac)
    nfev = 1
    bmat = h if params.exact_hessian else np.eye(n)
    history = np.zeros((params.max_iter + 1, HISTORY_COLUMNS + n))
    kkt = np.full(3, np.inf)
    if not _finite(f, c):
        return x, f, lam, zl, zu, CODE_NON_FINITE, 0, nfev, kkt, history
    nu = 1.0
    for i in range(m):
        nu = max(nu, abs(lam[i]) + 1.0)
    lo = np.empty(n)
    hi = np.empty(n)
    trial = np.empty(n)
    gt = np.empty(n)
    ht = np.empty((n, n))
    ct = np.empty(m)
    jt = np.empty((m, n))
    lag_old = np.empty(n)
    lag_new = np.empty(n)
    code = CODE_MAX_ITER
    nit = 0
    alpha = 0.0
    while True:
        if record_iterate(x, f, g, c, jac, meq, lam, zl, zu, lower, upper, alpha, nit, params,
                          kkt, history):  # fmt: skip
            code = CODE_CONVERGED
            break
        if nit == params.max_iter:
            break
        for j in range(n):
            lo[j] = lower[j] - x[j]
            hi[j] = upper[j] - x[j]
        p, lam_qp, zl_qp, zu_qp, kind = qp_step(
            bmat, g, c, jac, meq, lo, hi, nu, params.regularization, lam, zl, zu
        )
        if kind < 0:
            code = CODE_INFEASIBLE
            break
        pmax = 0.0
        for j in range(n):
            pmax = max(pmax, abs(p[j]))
        viol = _violation(c, meq)
        if kind == 1 and pmax <= 1e-14 * (1.0 + np.abs(x).max()) and viol > params.tol:
            code = CODE_INFEASIBLE  # the violation cannot be reduced to first order
            break
        # Powell's weight: at least |lambda|_inf + 1, else halfway down to it (so a weight
        # raised by a far-off iterate's multipliers does not freeze the steps for good)
        big = 0.0
        for i in range(m):
            big = max(big, abs(lam_qp[i]) + 1.0)
        nu = max(big, 0.5 * (nu + big))
        phi = f + nu * viol
        # D phi(x; p) <= g'p + nu (||(c + J p)^-||_1 - ||c^-||_1) (-nu ||c^-||_1 for a QP step)
        lin = c.copy()
        for i in range(m):
            for j in range(n):
                lin[i] += jac[i, j] * p[j]
        slope = nu * (_violation(lin, meq) - viol)
        for j in range(n):
            slope += g[j] * p[j]
        slope = min(slope, 0.0)
        change = lin - c
        alpha = 1.0
        accepted = False
        for back in range(_BACKTRACKS):
            for j in range(n):
                trial[j] = min(max(x[j] + alpha * p[j], lower[j]), upper[j])
            ft = evaluate(trial, lam_qp, data, order, gt, ht, ct, jt)
            nfev += 1
            finite = _finite(ft, ct)
            phi_t = ft + nu * _violation(ct, meq) if finite else np.inf
            if merit_accepts(phi_t, phi, -slope, alpha, params.armijo, back == 0) and _kept(
                ct, c, alpha * change, meq, params.tol
            ):
                accepted = True
                break
            if back == 0 and finite:  # second-order correction of the full step
                corr = _second_order(ct, jac, meq, lam_qp)
                for j in range(n):
                    trial[j] = min(max(x[j] + p[j] + corr[j], lower[j]), upper[j])
                ft = evaluate(trial, lam_qp, data, order, gt, ht, ct, jt)
                nfev += 1
                phi_t = ft + nu * _violation(ct, meq) if _finite(ft, ct) else np.inf
                if merit_accepts(phi_t, phi, -slope, 1.0, params.armijo, False) and _kept(
                    ct, c, change, meq, params.tol
                ):
                    accepted = True
                    break
            alpha *= 0.5
        if not accepted:
            code = CODE_LINE_SEARCH_FAILED
            break
        lagrangian_gradient(g, jac, lam_qp, lag_old)
        s = trial - x  # the accepted trial was evaluated with its derivatives
        x[:] = trial
        f = ft
        g[:] = gt
        c[:] = ct
        jac[:, :] = jt
        lam[:] = lam_qp
        zl[:] = zl_qp
        zu[:] = zu_qp
        nit += 1
        if params.exact_hessian:
            bmat[:, :] = ht
        else:
            lagrangian_gradient(g, jac, lam, lag_new)
            damped_bfgs(bmat, s, lag_new - lag_old)
    return x, f, lam, zl, zu, code, nit, nfev, kkt, history


def sqp_entry(evaluate: Any) -> Any:
    """The compiled entry ``(data, x0, lam0, lower, upper, meq, params) -> tuple`` of
    :func:`sqp_kernel` for a compiled callback ``evaluate``
    (:func:`~kinopt.optimize.nlp.entry_of`)."""
    return entry_of(sqp_kernel, evaluate)


def sqp(
    problem: ConstrainedProblem, x0: Any, *, options: NLPOptions | None = None,
    multipliers0: Any = None,
) -> NLPResult:
    """Solve ``problem`` from x0 (clipped into the bounds) by the module's method; ``multipliers0``
    (m,) warm-starts the multipliers (default 0)."""
    start = solve_clock()
    opts = options or NLPOptions()
    x, lam = problem.start(x0, multipliers0)
    run = problem.solvers[0] if problem.solvers is not None else sqp_entry(problem.evaluate)
    raw = run(
        problem.data, x, lam, problem.lower, problem.upper, problem.meq,
        opts.params(problem.hessian == "exact"),
    )  # fmt: skip
    return result_of(raw, problem.meq, start)
