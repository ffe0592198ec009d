r"""The compiled solve of :func:`~kinopt.planning.path.plan_path` (its module text has the
problem): the penalty merit of a path's waypoints, M(x) = E(x) + mu/2 sum max(0, m' + iota -
d_e)^2, with its gradient and Gauss-Newton Hessian (:func:`chain_penalty`,
:func:`planar_penalty`, :func:`path_merit`), the block-tridiagonal solve of the Gauss-Newton
system (:func:`block_tridiagonal_solve`) and the projected, backtracking Gauss-Newton
iteration on it (:func:`gauss_newton_path`; :func:`chain_path_solve`,
:func:`planar_path_solve` per model kind).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from kinopt._intrinsics import monotonic_ns
from kinopt._jit import kernel
from kinopt._validate import FloatArray
from kinopt.collision.chain_rows import chain_point_row, cluster_far, group_far, place_masked
from kinopt.collision.pairtable import in_mask, pair_cell, pair_masks
from kinopt.collision.planar_bodies import planar_clearance_rows
from kinopt.collision.rows import BUFFER
from kinopt.collision.scene import obstacle_distance
from kinopt.models.serial import frame_point, serial_frames
from kinopt.optimize._dense import cholesky_apply, cholesky_factor

__all__ = [
    "block_tridiagonal_solve",
    "chain_path_solve",
    "chain_penalty",
    "gauss_newton_path",
    "path_merit",
    "planar_path_solve",
    "planar_penalty",
]


@kernel
def chain_penalty(
    q: FloatArray, pargs: Any, clearance: float, grad: FloatArray, hess: FloatArray
) -> tuple[float, float]:
    """v = sum_e max(0, need_e - d_e)^2 over a chain's sphere-obstacle and sphere-pair
    elements at q, pargs = (fk_frames, types, coll, inflate, credit): an obstacle's need is
    clearance + inflate, a pair's max(clearance - credit, BUFFER) + inflate (its links ask
    ``credit`` less, and at least not to touch); adds dv/dq into grad (n,) and the
    Gauss-Newton 2 sum a_e a_e^T (a_e = J_e^T grad d_e) into hess (n, n). Returns (v, the
    smallest distance met [m], a pair's raised by what it asks less: >= clearance + inflate
    where every element was skipped)."""
    fk_frames, types, coll, inflate, credit = pargs
    need = clearance + inflate
    gframe, gspan, moving = coll.group_frame, coll.group_span, coll.moving
    pairs, centers, radii, bounds = coll.pairs, coll.centers, coll.radii, coll.bounds
    obstacles, obounds = coll.obstacles, coll.obstacle_bounds
    order, cspan, cbound, gclus = (coll.order, coll.cluster_span, coll.cluster_bounds,
                                   coll.group_clusters)  # fmt: skip
    ptab, pvals = coll.pair_rows, coll.pair_values
    n = q.shape[0]
    frames = np.empty((n, 12))
    serial_frames(fk_frames, types, q, frames)
    row = np.empty(n)
    v = 0.0
    nearest = np.inf
    for i in range(moving.shape[0]):
        grp = moving[i]
        k = gframe[grp]
        b0, b1, b2 = frame_point(frames, k, bounds[grp])
        for o in range(obstacles.shape[0]):
            if group_far(obstacles, obounds, o, b0, b1, b2, bounds[grp, 3], need):
                continue
            for c in range(gclus[grp, 0], gclus[grp, 1]):
                if cluster_far(obstacles, obounds, o, frames, k, cbound, c, need):
                    continue
                for at in range(cspan[c, 0], cspan[c, 1]):
                    s = order[at]
                    c0, c1, c2 = frame_point(frames, k, centers[s])
                    if group_far(obstacles, obounds, o, c0, c1, c2, radii[s], need):
                        continue  # (farther than need: no hinge)
                    d, g0, g1, g2 = obstacle_distance(obstacles, o, c0, c1, c2)
                    d -= radii[s]
                    nearest = min(nearest, d)
                    h = need - d
                    if h > 0.0:
                        row[:] = 0.0
                        chain_point_row(frames, types, k, c0, c1, c2, g0, g1, g2, 1.0, row)
                        _add_hinge(h, row, grad, hess)
                        v += h * h
    world = np.empty((centers.shape[0], 3))
    placed = np.zeros(gspan.shape[0], dtype=np.bool_)
    pmask = coll.pair_masks
    lift = clearance - max(clearance - credit, BUFFER)  # (what a pair asks less)
    need -= lift
    for t in range(pairs.shape[0]):
        cell = pair_cell(q, ptab, t)
        if cell >= 0 and pvals[cell] >= need:
            continue  # (the pair's table: at least need apart)
        ma, mb = pair_masks(pmask, cell, need)
        ga, gb = pairs[t, 0], pairs[t, 1]
        ka, kb = gframe[ga], gframe[gb]
        a0, a1, a2 = frame_point(frames, ka, bounds[ga])
        b0, b1, b2 = frame_point(frames, kb, bounds[gb])
        lim = bounds[ga, 3] + bounds[gb, 3] + need
        if (a0 - b0) ** 2 + (a1 - b1) ** 2 + (a2 - b2) ** 2 > lim * lim:
            continue
        place_masked(frames, gframe, gspan, centers, ga, ma, world, placed)
        place_masked(frames, gframe, gspan, centers, gb, mb, world, placed)
        for s in range(gspan[ga, 0], gspan[ga, 1]):
            if not in_mask(ma, s - gspan[ga, 0]):
                continue  # (the pair's table: farther than the masks' reach from group b)
            c0, c1, c2 = world[s, 0], world[s, 1], world[s, 2]
            lim = radii[s] + bounds[gb, 3] + need
            if (c0 - b0) ** 2 + (c1 - b1) ** 2 + (c2 - b2) ** 2 > lim * lim:
                continue  # farther than need from all of group b
            for u in range(gspan[gb, 0], gspan[gb, 1]):
                if not in_mask(mb, u - gspan[gb, 0]):
                    continue
                e0, e1, e2 = world[u, 0], world[u, 1], world[u, 2]
                w0, w1, w2 = c0 - e0, c1 - e1, c2 - e2
                sq = w0 * w0 + w1 * w1 + w2 * w2
                lim = radii[s] + radii[u] + need
                if sq >= lim * lim:
                    continue  # (at least need apart)
                norm = np.sqrt(sq)
                d = norm - radii[s] - radii[u]
                nearest = min(nearest, d + lift)
                h = need - d
                if h > 0.0:
                    if norm > 0.0:
                        w0, w1, w2 = w0 / norm, w1 / norm, w2 / norm
                    else:
                        w0, w1, w2 = 0.0, 0.0, 1.0
                    row[:] = 0.0
                    chain_point_row(frames, types, ka, c0, c1, c2, w0, w1, w2, 1.0, row)
                    chain_point_row(frames, types, kb, e0, e1, e2, w0, w1, w2, -1.0, row)
                    _add_hinge(h, row, grad, hess)
                    v += h * h
    return v, nearest


@kernel
def planar_penalty(
    q: FloatArray, pargs: Any, clearance: float, grad: FloatArray, hess: FloatArray
) -> tuple[float, float]:
    """The same for a planar arm from its clearance rows rho (one per link and pair,
    :func:`~kinopt.collision.planar_bodies.planar_clearance_rows`, their coll built for the
    penalty's clearance, the margin's: a planar arm's samples all ask for the margin, so
    ``clearance`` is not read): v = sum rho^2 = sum of the squared hinges, grad += 2 J' rho,
    hess += 2 J' J; pargs = (lengths, coll, rows)."""
    lengths, coll, rows = pargs
    n = q.shape[0]
    r = np.empty(rows)
    jac = np.empty((rows, n))
    nearest = planar_clearance_rows(lengths, q, coll, r, jac)
    v = 0.0
    for i in range(rows):
        if r[i] == 0.0:
            continue
        v += r[i] * r[i]
        for a in range(n):
            grad[a] += 2.0 * r[i] * jac[i, a]
            for b in range(n):
                hess[a, b] += 2.0 * jac[i, a] * jac[i, b]
    return v, nearest


@kernel(inline="always")
def _add_hinge(h: float, a: FloatArray, grad: FloatArray, hess: FloatArray) -> None:
    """The hinge h = need - d (grad d = a) into the gradient (-2 h a) and GN Hessian (2 a a')."""
    n = a.shape[0]
    for i in range(n):
        grad[i] -= 2.0 * h * a[i]
        for j in range(n):
            hess[i, j] += 2.0 * a[i] * a[j]


@kernel(inline="always")
def path_merit(
    x: FloatArray, qa: FloatArray, qb: FloatArray, s: int, penalty: Any, pargs: Any,
    mu: float, sample_k: np.ndarray, sample_t: FloatArray, sample_need: FloatArray,
    diag: FloatArray, off: FloatArray, g: FloatArray,
) -> tuple[float, float]:  # fmt: skip
    """M(x) (module text) with its gradient into g ((s-1) n,) and the blocks of its GN
    Hessian: diag (s-1, n, n), off (s-2, n, n) (block i, i+1); ``penalty(q, pargs,
    clearance, grad, hess)`` is :func:`chain_penalty` or :func:`planar_penalty`, each sample
    asking for its own clearance ``sample_need``. Returns (M, the smallest slack at the
    samples: distance met less the clearance asked [m])."""
    n = qa.shape[0]
    free = s - 1
    diag[:] = 0.0
    off[:] = 0.0
    g[:] = 0.0
    energy = 0.0
    prev = np.empty(n)
    cur = np.empty(n)
    for k in range(1, s + 1):
        _waypoint(x, qa, qb, s, k - 1, prev)
        _waypoint(x, qa, qb, s, k, cur)
        for j in range(n):
            dj = cur[j] - prev[j]
            energy += dj * dj
            if k <= free:  # d/dpsi_k of (s/2) ||psi_k - psi_{k-1}||^2
                g[(k - 1) * n + j] += s * dj
            if k >= 2:
                g[(k - 2) * n + j] -= s * dj
    energy *= 0.5 * s
    for i in range(free):
        for j in range(n):
            diag[i, j, j] += 2.0 * s
            if i + 1 < free:
                off[i, j, j] -= s
    gc = np.empty(n)
    hc = np.empty((n, n))
    c = np.empty(n)
    pen = 0.0
    nearest = np.inf
    half = 0.5 * mu
    for i in range(sample_k.shape[0]):
        k, t = sample_k[i], sample_t[i]
        _waypoint(x, qa, qb, s, k - 1, prev)
        _waypoint(x, qa, qb, s, k, cur)
        for j in range(n):
            c[j] = prev[j] + t * (cur[j] - prev[j])
        gc[:] = 0.0
        hc[:] = 0.0
        v, near = penalty(c, pargs, sample_need[i], gc, hc)
        nearest = min(nearest, near - sample_need[i])
        if v == 0.0:
            continue
        pen += v
        a, b = k - 2, k - 1  # block indices of psi_{k-1}, psi_k (free if 0 <= . < free)
        wa, wb = 1.0 - t, t
        for p in range(n):
            if a >= 0:
                g[a * n + p] += half * wa * gc[p]
            if b < free:
                g[b * n + p] += half * wb * gc[p]
            for r in range(n):
                if a >= 0:
                    diag[a, p, r] += half * wa * wa * hc[p, r]
                if b < free:
                    diag[b, p, r] += half * wb * wb * hc[p, r]
                if a >= 0 and b < free:
                    off[a, p, r] += half * wa * wb * hc[p, r]
    return energy + half * pen, nearest


@kernel(inline="always")
def _waypoint(x: FloatArray, qa: FloatArray, qb: FloatArray, s: int, k: int,
              out: FloatArray) -> None:  # fmt: skip
    """psi_k into out: q_a, the free waypoints of x, q_b."""
    n = qa.shape[0]
    for j in range(n):
        if k == 0:
            out[j] = qa[j]
        elif k == s:
            out[j] = qb[j]
        else:
            out[j] = x[(k - 1) * n + j]


@kernel
def block_tridiagonal_solve(
    diag: FloatArray, off: FloatArray, damping: float, rhs: FloatArray, out: FloatArray
) -> bool:
    """Solve A y = rhs for the symmetric block-tridiagonal A (blocks diag (N, n, n) plus
    ``damping`` I, off (N-1, n, n) above the diagonal) by block L D L': S_0 = D_0,
    W_i = S_i^-1 O_i, S_{i+1} = D_{i+1} - O_i' W_i; z_i = b_i - W_{i-1}' z_{i-1};
    y_i = S_i^-1 z_i - W_i y_{i+1}. False if a pivot block is not positive definite."""
    nb, n = diag.shape[0], diag.shape[1]
    fac = np.empty((nb, n, n))
    w = np.empty((max(nb - 1, 0), n, n))
    col = np.empty(n)
    sol = np.empty(n)
    z = np.empty(nb * n)
    for i in range(nb):
        for p in range(n):
            for r in range(n):
                fac[i, p, r] = diag[i, p, r]
            fac[i, p, p] += damping
        if i > 0:  # S_i = D_i - O_{i-1}' W_{i-1}
            for p in range(n):
                for r in range(n):
                    acc = 0.0
                    for m in range(n):
                        acc += off[i - 1, m, p] * w[i - 1, m, r]
                    fac[i, p, r] -= acc
        if not cholesky_factor(fac[i]):
            return False
        if i + 1 < nb:
            for r in range(n):
                for p in range(n):
                    col[p] = off[i, p, r]
                cholesky_apply(fac[i], col, sol)
                for p in range(n):
                    w[i, p, r] = sol[p]
    for i in range(nb):
        for p in range(n):
            acc = rhs[i * n + p]
            if i > 0:
                for m in range(n):
                    acc -= w[i - 1, m, p] * z[(i - 1) * n + m]
            z[i * n + p] = acc
    for i in range(nb - 1, -1, -1):
        cholesky_apply(fac[i], z[i * n : (i + 1) * n], sol)
        for p in range(n):
            acc = sol[p]
            if i + 1 < nb:
                for m in range(n):
                    acc -= w[i, p, m] * out[(i + 1) * n + m]
            out[i * n + p] = acc
    return True


@kernel
def _fix_bound_variables(
    x: FloatArray, g: FloatArray, lower: FloatArray, upper: FloatArray, diag: FloatArray,
    off: FloatArray, rhs: FloatArray,
) -> None:  # fmt: skip
    """Projected Newton (Bertsekas 1982): a variable on a limit that the gradient pushes
    outward is held (its row and column of the system become the identity's, its step 0),
    so the step of the others is the Newton step of the problem with it fixed."""
    n = lower.shape[0]
    for i in range(x.shape[0]):
        j = i % n
        if not ((x[i] <= lower[j] and g[i] > 0.0) or (x[i] >= upper[j] and g[i] < 0.0)):
            continue
        b = i // n
        for r in range(n):
            diag[b, j, r] = 0.0
            diag[b, r, j] = 0.0
            if b < off.shape[0]:
                off[b, j, r] = 0.0
            if b > 0:
                off[b - 1, r, j] = 0.0
        diag[b, j, j] = 1.0
        rhs[i] = 0.0


@kernel(inline="always")
def gauss_newton_path(
    x: FloatArray, qa: FloatArray, qb: FloatArray, s: int, penalty: Any, pargs: Any,
    mu: float, sample_k: np.ndarray, sample_t: FloatArray, sample_need: FloatArray,
    lower: FloatArray, upper: FloatArray, max_iter: int, rtol: float, budget_ns: int,
) -> tuple[int, int, float, float]:  # fmt: skip
    """Minimize M(x) for one mu in place (module text), until a step lowers M by at most
    rtol (1 + M), or ``budget_ns`` [ns] of the monotonic clock have passed (0: no limit).
    Returns (iterations, merit evaluations, M, smallest sample slack [m]: >= 0 where every
    sample is as clear as it asks)."""
    began = monotonic_ns()
    n = qa.shape[0]
    free = s - 1
    size = free * n
    diag = np.empty((free, n, n))
    off = np.empty((max(free - 1, 0), n, n))
    g = np.empty(size)
    td = np.empty((free, n, n))
    to = np.empty((max(free - 1, 0), n, n))
    tg = np.empty(size)
    step = np.empty(size)
    trial = np.empty(size)
    rhs = np.empty(size)
    f, near = path_merit(x, qa, qb, s, penalty, pargs, mu, sample_k, sample_t, sample_need,
                         diag, off, g)  # fmt: skip
    evals = 1
    ft, nt = f, near
    it = 0
    last = 1.0  # the step length accepted last
    while it < max_iter:
        if budget_ns > 0 and monotonic_ns() - began > budget_ns:
            break
        it += 1
        for i in range(size):
            rhs[i] = -g[i]
        _fix_bound_variables(x, g, lower, upper, diag, off, rhs)
        damping = 1e-9 * s
        while not block_tridiagonal_solve(diag, off, damping, rhs, step):
            damping *= 100.0
        alpha = min(1.0, 2.0 * last)  # (twice the last: a stiff penalty's steps stay short)
        accepted = False
        for _ in range(30):
            slope = 0.0
            moved = 0.0
            for i in range(size):
                j = i % n
                trial[i] = min(max(x[i] + alpha * step[i], lower[j]), upper[j])
                slope += g[i] * (trial[i] - x[i])
                moved = max(moved, abs(trial[i] - x[i]))
            if moved == 0.0:
                break
            if slope >= 0.0:  # the projection turned the step uphill: shorter
                alpha *= 0.5
                continue
            ft, nt = path_merit(trial, qa, qb, s, penalty, pargs, mu, sample_k, sample_t,
                                sample_need, td, to, tg)  # fmt: skip
            evals += 1
            if ft <= f + 1e-4 * slope:
                accepted = True
                break
            # (the minimum of the quadratic through M, its slope and the trial's M)
            alpha *= min(max(-slope / (2.0 * (ft - f - slope)), 0.1), 0.5)
        if not accepted:
            break
        last = alpha
        decrease = f - ft
        x[:] = trial
        diag[:] = td
        off[:] = to
        g[:] = tg
        f, near = ft, nt
        if decrease <= rtol * (1.0 + f) or moved <= 1e-10:
            break
    return it, evals, f, near


@kernel
def chain_path_solve(
    x: FloatArray, qa: FloatArray, qb: FloatArray, s: int, pargs: Any, mu: float,
    sample_k: np.ndarray, sample_t: FloatArray, sample_need: FloatArray, lower: FloatArray,
    upper: FloatArray, max_iter: int, rtol: float, budget_ns: int,
) -> tuple[int, int, float, float]:  # fmt: skip
    """:func:`gauss_newton_path` with :func:`chain_penalty` (a cached entry: no function
    reaches it as an argument, see :mod:`kinopt._jit`)."""
    return gauss_newton_path(x, qa, qb, s, chain_penalty, pargs, mu, sample_k, sample_t,
                             sample_need, lower, upper, max_iter, rtol, budget_ns)  # fmt: skip


@kernel
def planar_path_solve(
    x: FloatArray, qa: FloatArray, qb: FloatArray, s: int, pargs: Any, mu: float,
    sample_k: np.ndarray, sample_t: FloatArray, sample_need: FloatArray, lower: FloatArray,
    upper: FloatArray, max_iter: int, rtol: float, budget_ns: int,
) -> tuple[int, int, float, float]:  # fmt: skip
    """:func:`gauss_newton_path` with :func:`planar_penalty` (the same for a planar arm)."""
    return gauss_newton_path(x, qa, qb, s, planar_penalty, pargs, mu, sample_k, sample_t,
                             sample_need, lower, upper, max_iter, rtol, budget_ns)  # fmt: skip
