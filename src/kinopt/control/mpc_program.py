r"""The compiled program of an :class:`~kinopt.MPC` tick (the formulas: its module text): a
stage's tracking, effort, smoothness and posture terms with their gradient and Hessian
(:func:`mpc_terms`), the terminal braking rows, the stage data of each model kind, the
callbacks the SQP evaluates (:func:`chain_mpc_evaluate`, :func:`planar_mpc_evaluate`) and the
difference operators that turn positions into velocities and accelerations.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray
from kinopt.collision.chain_rows import (
    chain_clearance_constraints,
    chain_collision_among,
    clearance_inequalities,
)
from kinopt.collision.planar_bodies import planar_clearance_constraints, planar_collision_among
from kinopt.ik.constrained import SMOOTH_MIN
from kinopt.models.chain_residual import chain_residual, chain_target_at
from kinopt.models.planar import planar_residual
from kinopt.optimize.nlp import NLPParams
from kinopt.optimize.sqp import sqp_kernel

__all__ = [
    "PROGRAMS",
    "braking_rows",
    "chain_mpc_evaluate",
    "chain_mpc_sqp",
    "chain_stage",
    "difference_offsets",
    "difference_operators",
    "mpc_terms",
    "planar_mpc_evaluate",
    "planar_mpc_sqp",
    "planar_stage",
]


@kernel(inline="always")
def mpc_terms(stage: Any, x: FloatArray, data: Any, order: int, g: FloatArray, h: FloatArray,
               c: FloatArray, jac: FloatArray) -> float:  # fmt: skip
    """f, g, h, c, jac of the plan (module text), ``stage(q, k, stage_data, r, jr, ce, cje,
    cc, cj)`` evaluating stage k's configuration: its m_res cost residuals r (weighted by the
    stage's w_k), me equality rows ce and mc inequality rows cc (>= 0), with their Jacobians;
    data = (stage_data, weights (N,), quad (nv, nv), linear (nv,), constant, rows (nl, nv),
    rhs (nl,), n, m_res, me, mc, brake = (lower, upper, amax, dt, q0)). The rows: each
    stage's equality rows (the SQP's first meq = N me), the linear ones, each stage's
    inequality rows, then the 2 n terminal braking rows."""
    (stage_data, weights, quad, linear, constant, rows, rhs, n, m_res, me, mc,
     brake) = data  # fmt: skip
    nv = x.shape[0]
    stages = nv // n
    nl = rows.shape[0]
    meq = stages * me
    qx = quad @ x
    f = constant + 0.5 * np.dot(x, qx) + np.dot(linear, x)
    for i in range(nl):
        c[meq + i] = np.dot(rows[i], x) - rhs[i]
    if order >= 1:
        for j in range(nv):
            g[j] = qx[j] + linear[j]
        jac[:, :] = 0.0
        jac[meq : meq + nl] = rows
    if order >= 2:
        h[:, :] = quad
    r = np.empty(m_res)
    jr = np.empty((m_res, n))
    ce = np.empty(me)
    cje = np.empty((me, n))
    cc = np.empty(mc)
    cj = np.empty((mc, n))
    for k in range(stages):
        q = x[k * n : (k + 1) * n]
        stage(q, k, stage_data, r, jr, ce, cje, cc, cj)
        w = weights[k]
        off = k * n
        for i in range(m_res):
            f += 0.5 * w * r[i] * r[i]
        row_e = k * me
        row_i = meq + nl + k * mc
        for i in range(me):
            c[row_e + i] = ce[i]
        for i in range(mc):
            c[row_i + i] = cc[i]
        if order >= 1:
            for j in range(n):
                acc = 0.0
                for i in range(m_res):
                    acc += jr[i, j] * r[i]
                g[off + j] += w * acc
            for i in range(me):
                for j in range(n):
                    jac[row_e + i, off + j] = cje[i, j]
            for i in range(mc):
                for j in range(n):
                    jac[row_i + i, off + j] = cj[i, j]
        if order >= 2:
            for a in range(n):
                for b in range(n):
                    acc = 0.0
                    for i in range(m_res):
                        acc += jr[i, a] * jr[i, b]
                    h[off + a, off + b] += w * acc
    braking_rows(x, brake, n, stages, meq + nl + stages * mc, order, c, jac)
    return f


@kernel(inline="always")
def braking_rows(x: FloatArray, brake: Any, n: int, stages: int, row0: int, order: int,
                  c: FloatArray, jac: FloatArray) -> None:  # fmt: skip
    """The terminal braking rows (module text): per joint, u - q_N - max(v_N, 0)^2 / (2 a)
    >= 0 and q_N - l - min(v_N, 0)^2 / (2 a) >= 0, v_N = (q_N - q_{N-1}) / dt (q_0 when
    N = 1); a joint without finite limits gets the met rows 1 >= 0."""
    lower, upper, amax, dt, q0 = brake
    last = (stages - 1) * n
    for j in range(n):
        prev = x[last - n + j] if stages > 1 else q0[j]
        v = (x[last + j] - prev) / dt
        up = max(v, 0.0)
        down = min(v, 0.0)
        c[row0 + j] = upper[j] - x[last + j] - up * up / (2.0 * amax[j])
        c[row0 + n + j] = x[last + j] - lower[j] - down * down / (2.0 * amax[j])
        if not (np.isfinite(lower[j]) and np.isfinite(upper[j])):  # no limit to brake for
            c[row0 + j] = c[row0 + n + j] = 1.0  # (met; its Jacobian rows stay 0)
            continue
        if order >= 1:
            du = up / (amax[j] * dt)  # d(up^2 / 2a) / dq_N; its negative along q_{N-1}
            dd = down / (amax[j] * dt)
            jac[row0 + j, last + j] = -1.0 - du
            jac[row0 + n + j, last + j] = 1.0 - dd
            if stages > 1:
                jac[row0 + j, last - n + j] = du
                jac[row0 + n + j, last - n + j] = dd


@kernel
def planar_stage(
    q: FloatArray, k: int, stage_data: Any, r: FloatArray, jr: FloatArray, ce: FloatArray,
    cje: FloatArray, cc: FloatArray, cj: FloatArray,
) -> None:  # fmt: skip
    """Stage k of a planar arm: the residual toward targets[k], the clearance rows against
    obstacles[k]; stage_data = (base, targets, coll, obstacles, bounds, band); no
    equality rows."""
    base, targets, coll, all_obstacles, all_bounds, band = stage_data
    target, obstacles, bounds = targets[k], all_obstacles[k], all_bounds[k]
    planar_residual(q, (base[0], target), r, jr)
    stage_coll = planar_collision_among(coll, obstacles, bounds)
    count, _ = planar_clearance_constraints(base[0], q, stage_coll, band, True, cj, cc)
    clearance_inequalities(count, cc, cj, band)


@kernel
def chain_stage(
    q: FloatArray, k: int, stage_data: Any, r: FloatArray, jr: FloatArray, ce: FloatArray,
    cje: FloatArray, cc: FloatArray, cj: FloatArray,
) -> None:  # fmt: skip
    """Stage k of a serial chain (as :func:`planar_stage`)."""
    base, targets, coll, all_obstacles, all_bounds, band = stage_data
    target, obstacles, bounds = targets[k], all_obstacles[k], all_bounds[k]
    chain_residual(q, chain_target_at(base, target), r, jr)
    stage_coll = chain_collision_among(coll, obstacles, bounds)  # (this stage's scene)
    count, _ = chain_clearance_constraints(base.frames, base.types, q, stage_coll, band, True,
                                           cj, cc, SMOOTH_MIN)  # fmt: skip
    clearance_inequalities(count, cc, cj, band)


@kernel
def planar_mpc_evaluate(x: FloatArray, lam: FloatArray, data: Any, order: int, g: FloatArray,
                        h: FloatArray, c: FloatArray, jac: FloatArray) -> float:  # fmt: skip
    """The :mod:`kinopt.optimize.nlp` callback of a planar arm's plan (module text)."""
    return mpc_terms(planar_stage, x, data, order, g, h, c, jac)


@kernel
def chain_mpc_evaluate(x: FloatArray, lam: FloatArray, data: Any, order: int, g: FloatArray,
                       h: FloatArray, c: FloatArray, jac: FloatArray) -> float:  # fmt: skip
    """The :mod:`kinopt.optimize.nlp` callback of a serial chain's plan (module text)."""
    return mpc_terms(chain_stage, x, data, order, g, h, c, jac)


@kernel
def planar_mpc_sqp(data: Any, x0: FloatArray, lam0: FloatArray, lower: FloatArray,
                   upper: FloatArray, meq: int, params: NLPParams) -> Any:  # fmt: skip
    return sqp_kernel(planar_mpc_evaluate, data, x0, lam0, lower, upper, meq, params)


@kernel
def chain_mpc_sqp(data: Any, x0: FloatArray, lam0: FloatArray, lower: FloatArray,
                  upper: FloatArray, meq: int, params: NLPParams) -> Any:  # fmt: skip
    return sqp_kernel(chain_mpc_evaluate, data, x0, lam0, lower, upper, meq, params)


# A model kind's callback and compiled SQP.
PROGRAMS = {
    "planar": (planar_mpc_evaluate, planar_mpc_sqp),
    "chain": (chain_mpc_evaluate, chain_mpc_sqp),
}


def difference_operators(n: int, stages: int, dt: float) -> tuple[FloatArray, FloatArray]:
    """(D_v, D_a), (N n, N n): v = D_v x + e_v and a = D_a x + e_a for x = (q_1..q_N) (module
    text; the offsets from q_0, v_0 in :func:`difference_offsets`)."""
    nv = n * stages
    eye = np.eye(n)
    dv = np.zeros((nv, nv))
    da = np.zeros((nv, nv))
    for k in range(stages):
        dv[k * n : (k + 1) * n, k * n : (k + 1) * n] = eye / dt
        if k >= 1:
            dv[k * n : (k + 1) * n, (k - 1) * n : k * n] = -eye / dt
    for k in range(stages):  # a_k = (v_k - v_{k-1}) / dt, v_0 a constant
        da[k * n : (k + 1) * n] = dv[k * n : (k + 1) * n] / dt
        if k >= 1:
            da[k * n : (k + 1) * n] -= dv[(k - 1) * n : k * n] / dt
    return dv, da


def difference_offsets(q0: FloatArray, v0: FloatArray, stages: int, dt: float
                       ) -> tuple[FloatArray, FloatArray]:  # fmt: skip
    """(e_v, e_a) of :func:`difference_operators` for the state (q_0, v_0)."""
    n = q0.shape[0]
    ev = np.zeros(n * stages)
    ea = np.zeros(n * stages)
    ev[:n] = -q0 / dt
    ea[:n] = ev[:n] / dt - v0 / dt
    if stages > 1:
        ea[n : 2 * n] = -ev[:n] / dt
    return ev, ea
