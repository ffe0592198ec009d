r"""The whole analytic solve in one compiled call: candidates, check, polish, limits, order.

A chain's data is one flat float64 array (:func:`pack`, layout below): one array crosses
from Python at a call instead of twenty. ``all_solutions_kernel`` checks its input (a
finite rigid target, q0 finite and within the limits: a negative status otherwise, as the other
IK kernels), turns the target into the 6R decomposition's (a 7-joint chain's held joint,
module :mod:`kinopt.analytic.solver`; the inverse for a reversed chain), runs the family's
kernel (:mod:`~kinopt.analytic.three_parallel`, :mod:`~kinopt.analytic.spherical_wrist`),
then for each candidate

1. **check** it by the chain's forward kinematics in product-of-exponentials form
   (:mod:`kinopt.analytic.structure`: the chain's own FK to rounding) with the cosines and
   sines the decomposition found (no trigonometric call), all candidates together joint
   by joint (:func:`_check`): the position error [m] and the angle of
   :math:`R^* R(q)^T` [rad] (from the Frobenius distance);
2. **polish** only where either is above ``CHECK_TOL`` and both below ``REACH`` (a
   least-squares branch of an unreachable target is left as it is): Gauss-Newton steps
   :math:`J_F \Delta q_F = e` over the free joints F (a held joint stays) by Gaussian
   elimination; near a singularity the damped normal equations instead,
   :math:`(J_F^T J_F + \lambda I) \Delta q_F = J_F^T e` with :math:`\lambda` ``DAMPING``
   times the largest diagonal entry (the step stays in the directions that move the tip),
   until both are below ``POLISH_TOL`` (at most ``POLISH_STEPS``);
3. **accept** it when both errors are at most ``ACCURACY``;
4. **limits**: each joint takes the copy :math:`q_i + 2\pi k` inside its limits nearest to
   q0 (a joint without limits: nearest to q0); a joint with no copy inside drops the
   solution;
5. **distinct**: a solution within ``SAME`` of a kept one in every joint is dropped;

and sorts the kept ones by distance to q0. Returns how many it kept, the cost and errors
of the nearest (or of q0 where none is kept) and the status that says why.

Holding an end joint of a 7-joint chain at :math:`\theta` is a change of target for the 6R
chain of the other six: with :math:`E_j(\theta)` joint j's motion (a rotation about its
axis line at q = 0) and M the tip's pose at q = 0, :math:`T(q) = T_6(q)\, M^{-1}
E_7(\theta) M` for the last joint and :math:`T(q) = E_1(\theta)\, T_6(q)` for the first,
so :math:`T_6 = T^* M^{-1} E_7(-\theta) M` or :math:`E_1(-\theta)\, T^*`.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from kinopt._validate import FloatArray
from kinopt.analytic.limits import nearest_copy
from kinopt.analytic.spherical_wrist import spherical_wrist_ik
from kinopt.analytic.three_parallel import CANDIDATE, three_parallel_ik
from kinopt.analytic.vec3 import (
    Angle,
    Mat,
    Vec,
    add,
    angle_of,
    angle_sum,
    cross,
    mat,
    mm,
    mmt,
    mtm,
    mtv,
    mv,
    norm,
    rotate,
    rotation,
    sub,
    transpose,
)  # fmt: skip
from kinopt.ik.driver import BAD_START, BAD_TARGET
from kinopt.models.serial import _rigid_defect, rodrigues_cs
from kinopt.optimize._dense import cholesky_solve
from kinopt.pose import so3_log_sin_cos
from kinopt.status import CODE_CONVERGED, CODE_LIMITS_VIOLATED, CODE_UNREACHABLE

__all__ = [
    "ACCURACY",
    "FAMILY_THREE_PARALLEL",
    "FAMILY_WRIST",
    "MAX_SOLUTIONS",
    "all_solutions_kernel",
    "batch_kernel",
    "pack",
    "search_kernel",
]

FAMILY_THREE_PARALLEL = 0
FAMILY_WRIST = 1
CHECK_TOL = 5e-13  # [m, rad]
POLISH_TOL = 1e-14
POLISH_STEPS = 10
SMALL_TURN = 1e-3  # [rad] a polish step below this turns the cosines and sines by Taylor
REACH = 1e-4  # [m, rad]
DAMPING = 1e-9
ACCURACY = 1e-10
SAME = 1e-7
MAX_SOLUTIONS = 8
LANES = MAX_SOLUTIONS  # candidates :func:`_check` turns together (a row of its block)
# the rows of _check's block before the joints' cosines and sines: 9 of state, then the
# cosines and the sines of the joint being turned (at offsets known when compiling)
TURN_COS, TURN_SIN, ROWS = 9, 10, 11
# Held-joint values at which a failed search asks whether the target is reached outside
# the limits (LIMITS_VIOLATED) or not at all (UNREACHABLE).
CENSUS_VALUES = 4

# The layout of the data array: the chain (n <= 7 joints) for FK and limits, then the 6R
# decomposition, then the held joint's axis line and the tip at q = 0.
N, HELD, FAMILY, POSITION, REVERSED = 0, 1, 2, 3, 4
H, P, RT, LOWER, UPPER = 5, 26, 50, 59, 66  # h (7, 3), p (8, 3), tip rotation, limits (7)
DH, DO, DP, DC0, DS, DPT, DRT = 73, 91, 109, 130, 133, 136, 139  # the 6R decomposition's
HA, HO, MR, MP = 148, 151, 154, 163  # the held joint's axis and point; M's rotation, position
DLO, DHI = 166, 172  # the limits in the 6R decomposition's joint order
SIZE = 178


def pack(
    h: FloatArray, p: FloatArray, rt: FloatArray, lower: FloatArray, upper: FloatArray,
    held: int, family: int, position: int, reversed_: bool, dh: FloatArray, do: FloatArray,
    dp: FloatArray, c0: FloatArray, s: FloatArray, pt: FloatArray, drt: FloatArray,
    axis: FloatArray, point: FloatArray, tip: FloatArray,
) -> FloatArray:  # fmt: skip
    """The data array of the module text (limits: +-inf where a joint has none)."""
    n = h.shape[0]
    g = np.zeros(SIZE)
    g[N], g[HELD], g[FAMILY], g[POSITION], g[REVERSED] = n, held, family, position, reversed_
    g[H : H + 3 * n] = h.ravel()
    g[P : P + 3 * (n + 1)] = p.ravel()
    g[RT : RT + 9] = rt.ravel()
    g[LOWER : LOWER + n], g[UPPER : UPPER + n] = lower, upper
    six = [j for j in range(n) if j != held]
    order = six[::-1] if reversed_ else six
    g[DLO : DLO + 6], g[DHI : DHI + 6] = lower[order], upper[order]
    for at, a in ((DH, dh), (DO, do), (DP, dp), (DC0, c0), (DS, s), (DPT, pt), (DRT, drt),
                  (HA, axis), (HO, point), (MR, tip[:3, :3]), (MP, tip[:3, 3])):  # fmt: skip
        g[at : at + a.size] = a.ravel()
    return g


@njit(cache=True, inline="always")
def _vec(g: FloatArray, at: int) -> Vec:
    return (g[at], g[at + 1], g[at + 2])


@njit(cache=True, inline="always")
def _mat(g: FloatArray, at: int) -> Mat:
    return (g[at], g[at + 1], g[at + 2], g[at + 3], g[at + 4], g[at + 5], g[at + 6],
            g[at + 7], g[at + 8])  # fmt: skip


@njit(cache=True)
def _motion(g: FloatArray, a: Angle) -> tuple[Mat, Vec]:
    """The held joint's motion E(theta) (the angle a): a rotation about its axis line at
    q = 0."""
    r = rotation(_vec(g, HA), a)
    o = _vec(g, HO)
    return r, sub(o, mv(r, o))


@njit(cache=True)
def _six_target(g: FloatArray, r: Mat, t: Vec, a: Angle) -> tuple[Mat, Vec]:
    """The 6R decomposition's target (module text) for the held angle a, inverted for a
    reversed chain."""
    held = int(g[HELD])
    minus = (-a[0], a[1], -a[2])
    if held == 0:  # E1(-theta) T
        e, et = _motion(g, minus)
        r, t = mm(e, r), add(mv(e, t), et)
    elif held > 0:  # T M^-1 E7(-theta) M
        e, et = _motion(g, minus)
        mr, mp = _mat(g, MR), _vec(g, MP)
        # X = M^-1 E M: rotation Mr^T e Mr, position Mr^T (e mp + et - mp)
        xr = mtm(mr, mm(e, mr))
        xp = mtv(mr, sub(add(mv(e, mp), et), mp))
        r, t = mm(r, xr), add(mv(r, xp), t)
    if g[REVERSED] != 0.0:
        return transpose(r), mtv(r, (-t[0], -t[1], -t[2]))
    return r, t


@njit(cache=True)
def _fk(g: FloatArray, lanes: FloatArray, c: int, jac: FloatArray, want: bool) -> tuple[Mat, Vec]:
    """(R_1 ... R_n, the tip's position) of the chain by its POE form for the joint angles
    whose cosines and sines are lane c of ``lanes`` (:func:`_check`; the tip's pose:
    R_1 ... R_n R_T and that position); when ``want``, its spatial Jacobian at the tip
    into the (6, n) ``jac`` too (linear rows first)."""
    n = int(g[N])
    r: Mat = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)
    pos = _vec(g, P)
    for i in range(n):
        h = _vec(g, H + 3 * i)
        if want:  # axis i's direction now, and its point (pos) stored for the cross
            w = mv(r, h)
            jac[3, i], jac[4, i], jac[5, i] = w
            jac[0, i], jac[1, i], jac[2, i] = pos
        cos, sin = lanes[LANES * (ROWS + i) + c], lanes[LANES * (ROWS + n + i) + c]
        r = mm(r, rodrigues_cs(h[0], h[1], h[2], cos, sin))
        pos = add(pos, mv(r, _vec(g, P + 3 * (i + 1))))
    if want:
        for i in range(n):
            w = (jac[3, i], jac[4, i], jac[5, i])
            jac[0, i], jac[1, i], jac[2, i] = cross(w, sub(pos, (jac[0, i], jac[1, i], jac[2, i])))
    return r, pos


@njit(cache=True)
def _residual(
    g: FloatArray, r: Mat, t: Vec, pr: Mat, pp: Vec, e: FloatArray
) -> tuple[float, float]:
    """(position error [m], rotation error [rad]) for target (r, t) of the FK result
    (pr = R_1 ... R_n, pp) of :func:`_fk`; the error vector (position, rotation vector of
    :math:`R^* R(q)^T`) into e (6,)."""
    dp = sub(t, pp)
    d = mmt(r, mm(pr, _mat(g, RT)))
    angle, x, y, z, _, _ = so3_log_sin_cos(d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7], d[8])
    e[0], e[1], e[2], e[3], e[4], e[5] = dp[0], dp[1], dp[2], x, y, z
    return norm(dp), angle


@njit(cache=True)
def _error(
    g: FloatArray, lanes: FloatArray, c: int, r: Mat, t: Vec, jac: FloatArray, want: bool,
    e: FloatArray,
) -> tuple[float, float]:  # fmt: skip
    """:func:`_residual` of the joint angles whose cosines and sines are lane c of
    ``lanes`` (and, when ``want``, the Jacobian into jac)."""
    pr, pp = _fk(g, lanes, c, jac, want)
    return _residual(g, r, t, pr, pp, e)


@njit(cache=True)
def _turn(c: float, s: float, d: float, theta: float) -> tuple[float, float]:
    """(cos, sin) of theta (already moved by d) from those of theta - d: the addition
    formulas (vec3.angle_sum) with :math:`\\cos d = 1 - d^2/2 + d^4/24`,
    :math:`\\sin d = d - d^3/6 + d^5/120` (what they leave out is below 1e-20 for
    |d| <= SMALL_TURN: a polish step, no trigonometric call); the trigonometric functions
    of theta for a larger d."""
    if abs(d) > SMALL_TURN:
        return np.cos(theta), np.sin(theta)
    d2 = d * d
    cd = 1.0 - d2 * (0.5 - d2 / 24.0)
    sd = d * (1.0 - d2 * (1.0 / 6.0 - d2 / 120.0))
    _, cos, sin = angle_sum((theta - d, c, s), (d, cd, sd), 1.0)
    return cos, sin


@njit(cache=True)
def _check(
    g: FloatArray, lanes: FloatArray, first: int, stop: int, r06: Mat, t: Vec,
    ep: FloatArray, er: FloatArray,
) -> None:  # fmt: skip
    """The position error [m] and rotation error [rad] of the candidates in lanes
    [first, stop) for the target (r06 = R^* R_T^T, t) into ep and er, with no
    trigonometric call, all lanes turned together joint by joint (the loop over lanes
    compiles to vector instructions).

    ``lanes`` (flat, LANES entries a row, :func:`_lanes_size`): 9 rows of state, the
    cosines and sines of the joint being turned (TURN_COS, TURN_SIN), then a row of
    cosines for each joint, then a row of sines. The POE form from the tip inward,
    :math:`p_{0T} = p_{01} + R_1 (p_{12} + R_2 (\\cdots + R_n p_{nT}))`, and the first two
    columns of :math:`R_1 \\cdots R_n` the same way (the state rows; the third column is
    their cross product). The rotation error is the angle of :math:`R^* R(q)^T` from the
    Frobenius distance, :math:`\\lVert R^* - R(q) \\rVert_F = 2 \\sqrt{2} \\sin(\\theta / 2)`
    (R_T cancels: it is orthogonal), so the small angles that matter come from entry
    differences, at rounding."""
    n = int(g[N])
    px, py, pz = _vec(g, P + 3 * n)
    # (every lane is turned, [first, stop) read: loops of LANES trips over rows at offsets
    # known when compiling are what LLVM turns into vector instructions; a lane without a
    # candidate holds finite cosines and sines, _solutions sees to it)
    for c in range(LANES):
        lanes[c], lanes[LANES + c], lanes[2 * LANES + c] = px, py, pz
        lanes[3 * LANES + c], lanes[4 * LANES + c], lanes[5 * LANES + c] = 1.0, 0.0, 0.0
        lanes[6 * LANES + c], lanes[7 * LANES + c], lanes[8 * LANES + c] = 0.0, 1.0, 0.0
    for i in range(n - 1, -1, -1):
        hx, hy, hz = _vec(g, H + 3 * i)
        ox, oy, oz = _vec(g, P + 3 * i)
        cos_row, sin_row = LANES * (ROWS + i), LANES * (ROWS + n + i)
        for c in range(LANES):  # (joint i's cosines and sines to the fixed rows)
            lanes[TURN_COS * LANES + c] = lanes[cos_row + c]
            lanes[TURN_SIN * LANES + c] = lanes[sin_row + c]
        for c in range(LANES):
            cc, ss = lanes[TURN_COS * LANES + c], lanes[TURN_SIN * LANES + c]
            for v in range(3):  # (the position, then the two columns)
                b = 3 * LANES * v + c
                xyz = (lanes[b], lanes[b + LANES], lanes[b + 2 * LANES])
                nx, ny, nz = rotate((hx, hy, hz), (0.0, cc, ss), xyz)
                if v == 0:
                    nx, ny, nz = nx + ox, ny + oy, nz + oz
                lanes[b], lanes[b + LANES], lanes[b + 2 * LANES] = nx, ny, nz
    for c in range(first, stop):
        pos = (lanes[c], lanes[LANES + c], lanes[2 * LANES + c])
        u1 = (lanes[3 * LANES + c], lanes[4 * LANES + c], lanes[5 * LANES + c])
        u2 = (lanes[6 * LANES + c], lanes[7 * LANES + c], lanes[8 * LANES + c])
        u3 = cross(u1, u2)
        f = 0.0
        for k in range(3):
            f += (u1[k] - r06[3 * k]) ** 2 + (u2[k] - r06[3 * k + 1]) ** 2
            f += (u3[k] - r06[3 * k + 2]) ** 2
        ep[c] = norm(sub(t, pos))
        er[c] = 2.0 * np.arcsin(min(1.0, np.sqrt(f) / (2.0 * np.sqrt(2.0))))


@njit(cache=True)
def _lanes_size(n: int) -> int:
    """Floats of :func:`_check`'s lanes block for an n-joint chain."""
    return LANES * (ROWS + 2 * n)


@njit(cache=True)
def _solve6(a: FloatArray, b: FloatArray, x: FloatArray) -> bool:
    """x with a x = b (a (6, 6), overwritten, as b) by Gaussian elimination with partial
    pivoting; False where a pivot falls below 1e-10 of the largest entry (near-singular)."""
    big = 0.0
    for i in range(6):
        for j in range(6):
            big = max(big, abs(a[i, j]))
    for k in range(6):
        p = k
        for i in range(k + 1, 6):
            if abs(a[i, k]) > abs(a[p, k]):
                p = i
        if not abs(a[p, k]) > 1e-10 * big:
            return False
        if p != k:
            for j in range(6):
                a[k, j], a[p, j] = a[p, j], a[k, j]
            b[k], b[p] = b[p], b[k]
        for i in range(k + 1, 6):
            f = a[i, k] / a[k, k]
            for j in range(k, 6):
                a[i, j] -= f * a[k, j]
            b[i] -= f * b[k]
    for k in range(5, -1, -1):
        v = b[k]
        for j in range(k + 1, 6):
            v -= a[k, j] * x[j]
        x[k] = v / a[k, k]
    return True


@njit(cache=True)
def _damped(
    jac: FloatArray,
    held: int,
    e: FloatArray,
    square: FloatArray,
    rhs: FloatArray,
    step: FloatArray,
) -> None:
    """step = (J^T J + lambda I)^-1 J^T e over the free joints, lambda = DAMPING times J^T J's
    largest diagonal entry: a step that stays out of the directions that do not move the
    tip (the pseudo-inverse's, to DAMPING), where J itself is near-singular."""
    n = jac.shape[1]
    free = 0
    for a in range(n):
        if a == held:
            continue
        rhs[free] = 0.0
        for i in range(6):
            rhs[free] += jac[i, a] * e[i]
        other = 0
        for b in range(n):
            if b == held:
                continue
            v = 0.0
            for i in range(6):
                v += jac[i, a] * jac[i, b]
            square[free, other] = v
            other += 1
        free += 1
    big = 0.0
    for i in range(6):
        big = max(big, square[i, i])
    for i in range(6):
        square[i, i] += DAMPING * big
    if not cholesky_solve(square, rhs, step):  # (symmetric positive definite)
        step[:] = 0.0


@njit(cache=True)
def _polish(
    g: FloatArray, q: FloatArray, lanes: FloatArray, c: int, r: Mat, r06: Mat, t: Vec,
    jac: FloatArray, e: FloatArray, scratch: FloatArray, ep: FloatArray, er: FloatArray,
) -> None:  # fmt: skip
    """Gauss-Newton steps on the free joints (module text) from q (n,) whose cosines and
    sines are lane c of ``lanes`` (both updated in place, the cosines and sines by
    :func:`_turn`), each step's result verified by :func:`_check` on that lane; the errors
    after in ep[c], er[c]. ``scratch``: 48 floats."""
    n = int(g[N])
    held = int(g[HELD])
    square, rhs, step = scratch[:36].reshape(6, 6), scratch[36:42], scratch[42:48]
    _error(g, lanes, c, r, t, jac, True, e)
    for it in range(POLISH_STEPS):
        k = 0
        for j in range(n):
            if j != held:
                for i in range(6):
                    square[i, k] = jac[i, j]
                k += 1
        rhs[:] = e
        if not _solve6(square, rhs, step):  # (near a singularity: damped normal equations)
            _damped(jac, held, e, square, rhs, step)
        k = 0
        for j in range(n):
            if j != held:
                q[j] += step[k]
                at, bt = LANES * (ROWS + j) + c, LANES * (ROWS + n + j) + c
                lanes[at], lanes[bt] = _turn(lanes[at], lanes[bt], step[k], q[j])
                k += 1
        _check(g, lanes, c, c + 1, r06, t, ep, er)
        if (ep[c] <= POLISH_TOL and er[c] <= POLISH_TOL) or it == POLISH_STEPS - 1:
            break
        _error(g, lanes, c, r, t, jac, True, e)  # (another step: its e and J)


@njit(cache=True)
def _valid(g: FloatArray, target: FloatArray, q0: FloatArray) -> int:
    """0, or the status of bad input (a target not a finite rigid transform; q0 not finite
    or outside the limits)."""
    if _rigid_defect(target) > 1e-9:
        return BAD_TARGET
    for j in range(q0.shape[0]):
        if not (g[LOWER + j] <= q0[j] <= g[UPPER + j]) or not np.isfinite(q0[j]):
            return BAD_START
    return 0


@njit(cache=True)
def _candidates(
    g: FloatArray, r6: Mat, t6: Vec, prune: bool, pairs: FloatArray, cand: FloatArray
) -> int:
    """The family kernel's candidates for the 6R target (r6, t6) into cand (8 CANDIDATE:
    angles, cosines, sines); ``prune``: branches with a joint outside its limits (every
    copy) dropped as they are found; ``pairs`` (24) scratch."""
    dh, do, dp = g[DH : DH + 18], g[DO : DO + 18], g[DP : DP + 21]
    lo, hi = g[DLO : DLO + 6], g[DHI : DHI + 6]
    if g[FAMILY] == FAMILY_THREE_PARALLEL:
        return three_parallel_ik(dh, dp, _mat(g, DRT), r6, t6, int(g[POSITION]), lo, hi, prune,
                                 pairs, cand)  # fmt: skip
    return spherical_wrist_ik(dh, do, _vec(g, DC0), _vec(g, DS), _vec(g, DPT), _mat(g, DRT),
                              int(g[POSITION]), r6, t6, lo, hi, prune, cand)  # fmt: skip


@njit(cache=True)
def _solutions(
    g: FloatArray, r: Mat, t: Vec, q0: FloatArray, held: float, census: bool,
    out: FloatArray, work: FloatArray,
) -> tuple[int, int, float, float]:  # fmt: skip
    """(count, accurate, position error, rotation error of the first) for target (r, t)
    with the held joint at ``held``: the kept solutions sorted into out's first rows
    (module text); when none is kept and ``census``, accurate counts the candidates that
    reach the target outside the limits. ``work``: scratch of _work_size(n) floats."""
    n = int(g[N])
    hj = int(g[HELD])
    cand = work[: CANDIDATE * MAX_SOLUTIONS]
    at = CANDIDATE * MAX_SOLUTIONS
    q, order = work[at : at + n], work[at + n : at + n + MAX_SOLUTIONS]
    at += n + MAX_SOLUTIONS
    eps, ers = work[at : at + MAX_SOLUTIONS], work[at + MAX_SOLUTIONS : at + 2 * MAX_SOLUTIONS]
    # (the check's errors, a lane each)
    cep, cer = work[at + 2 * LANES : at + 3 * LANES], work[at + 3 * LANES : at + 4 * LANES]
    at += 4 * MAX_SOLUTIONS
    e, jac = work[at : at + 6], work[at + 6 : at + 6 + 6 * n].reshape(6, n)
    at += 6 + 6 * n
    lanes = work[at : at + _lanes_size(n)]
    at += _lanes_size(n)
    pairs, scratch = work[at : at + 24], work[at + 24 : at + 72]
    held_angle = angle_of(held)
    r6, t6 = _six_target(g, r, t, held_angle)
    r06 = mmt(r, _mat(g, RT))
    reverse = g[REVERSED] != 0.0
    count = 0
    accurate = 0
    # pass 0: the candidates within the limits (pruned as found), kept; pass 1, when none
    # is kept and census is asked: every candidate, counted where it reaches the target
    # (one call site for each part: Numba's LLVM inlines them all, and code size counts)
    for census_pass in range(2):
        if census_pass and (count or not census):
            break
        m = _candidates(g, r6, t6, not census_pass, pairs, cand)
        if m == 0:
            continue
        k = 0
        for j in range(n):  # (the 6R solutions' cosines and sines, in the chain's order)
            cos_row, sin_row = LANES * (ROWS + j), LANES * (ROWS + n + j)
            col = 5 - k if reverse else k
            for c in range(m):
                if j == hj:
                    lanes[cos_row + c], lanes[sin_row + c] = held_angle[1], held_angle[2]
                else:
                    src = CANDIDATE * c + col
                    lanes[cos_row + c], lanes[sin_row + c] = cand[src + 6], cand[src + 12]
            for c in range(m, LANES):  # (no candidate: turned by _check, not read)
                lanes[cos_row + c], lanes[sin_row + c] = 1.0, 0.0
            if j != hj:
                k += 1
        _check(g, lanes, 0, m, r06, t, cep, cer)
        for c in range(m):
            k = 0
            for j in range(n):  # (the angles, in the chain's order)
                if j == hj:
                    q[j] = held
                else:
                    q[j] = cand[CANDIDATE * c + (5 - k if reverse else k)]
                    k += 1
            within = True
            if not census_pass:  # (each joint's copy in its limits nearest q0's angle)
                for j in range(n):
                    q[j], ok = nearest_copy(q[j], g[LOWER + j], g[UPPER + j], q0[j])
                    within = within and ok
                if not within:
                    continue
            ep, er = cep[c], cer[c]
            if (ep > CHECK_TOL or er > CHECK_TOL) and ep <= REACH and er <= REACH:
                _polish(g, q, lanes, c, r, r06, t, jac, e, scratch, cep, cer)
                ep, er = cep[c], cer[c]
                if not census_pass:
                    for j in range(n):  # (the polish moves a joint by ~1e-12 at most)
                        within = within and g[LOWER + j] - 1e-9 <= q[j] <= g[UPPER + j] + 1e-9
                        q[j] = min(max(q[j], g[LOWER + j]), g[UPPER + j])
            if not (within and ep <= ACCURACY and er <= ACCURACY):
                continue
            if census_pass:
                accurate += 1
                continue
            duplicate = False
            for i in range(count):
                same = True
                for j in range(n):
                    same = same and abs(out[i, j] - q[j]) <= SAME
                if same:
                    duplicate = True
                    break
            if duplicate:
                continue
            dist = 0.0
            for j in range(n):
                out[count, j] = q[j]
                dist += (q[j] - q0[j]) ** 2
            eps[count], ers[count], order[count] = ep, er, dist
            count += 1
    if count == 0:
        return 0, accurate, 0.0, 0.0
    # insertion sort by distance to q0 (at most 8 rows)
    for i in range(1, count):
        j = i
        while j > 0 and order[j - 1] > order[j]:
            order[j - 1], order[j] = order[j], order[j - 1]
            eps[j - 1], eps[j] = eps[j], eps[j - 1]
            ers[j - 1], ers[j] = ers[j], ers[j - 1]
            for col in range(n):
                out[j - 1, col], out[j, col] = out[j, col], out[j - 1, col]
            j -= 1
    return count, count, eps[0], ers[0]


@njit(cache=True)
def _work_size(n: int) -> int:
    """Floats of scratch :func:`_solutions` needs for an n-joint chain."""
    return CANDIDATE * MAX_SOLUTIONS + n + 5 * MAX_SOLUTIONS + 6 + 6 * n + _lanes_size(n) + 72


@njit(cache=True)
def _outcome(
    g: FloatArray, r: Mat, t: Vec, q0: FloatArray, count: int, accurate: int, ep: float,
    er: float, weight: float, work: FloatArray,
) -> tuple[int, float, float, float, int]:  # fmt: skip
    """What the kernels return (all_solutions_kernel's text)."""
    if count:
        code = CODE_CONVERGED
    else:
        n = int(g[N])
        size = _lanes_size(n)
        lanes = work[:size]
        for j in range(n):
            lanes[LANES * (ROWS + j)], lanes[LANES * (ROWS + n + j)] = np.cos(q0[j]), np.sin(q0[j])
        jac = work[size : size + 6 * n].reshape(6, n)
        e = work[size + 6 * n : size + 6 * n + 6]
        ep, er = _error(g, lanes, 0, r, t, jac, False, e)
        code = CODE_LIMITS_VIOLATED if accurate else CODE_UNREACHABLE
    return count, 0.5 * (ep * ep + (weight * er) ** 2), ep, er, code


@njit(cache=True)
def all_solutions_kernel(
    g: FloatArray, target: FloatArray, q0: FloatArray, held: float, weight: float,
    out: FloatArray,
) -> tuple[int, float, float, float, int]:  # fmt: skip
    """(count, cost, position error [m], rotation error [rad], status): every solution
    into the first ``count`` rows of ``out`` (MAX_SOLUTIONS, n), nearest q0 first (module
    text); the cost 0.5 (e_p^2 + (weight e_r)^2) and errors of the first, or of q0 where
    there is none; status converged, LIMITS_VIOLATED where solutions exist only outside
    the limits, UNREACHABLE where none exists, or BAD_TARGET / BAD_START. ``held``: the
    held joint's angle [rad] (a 7-joint chain; ignored for 6). (Scalars out, the array
    given: boxing an array for Python costs about a microsecond.)"""
    status = _valid(g, target, q0)
    if status:
        return 0, 0.0, 0.0, 0.0, status
    r, t = mat(target), (target[0, 3], target[1, 3], target[2, 3])
    work = np.empty(_work_size(int(g[N])))
    # (census asked, as a value known only at run time: a literal True would compile
    # _solutions a second time beside search_kernel's, ~20 s)
    count, accurate, ep, er = _solutions(g, r, t, q0, held, status == 0, out, work)
    return _outcome(g, r, t, q0, count, accurate, ep, er, weight, work)


@njit(cache=True)
def _van_der_corput(k: int) -> float:
    """The k-th point of the base-2 van der Corput sequence in (0, 1): 1/2, 1/4, 3/4,
    1/8, ... (each new point halves the largest gap left)."""
    x, f = 0.0, 0.5
    while k:
        if k & 1:
            x += f
        k >>= 1
        f *= 0.5
    return x


@njit(cache=True)
def search_kernel(
    g: FloatArray, target: FloatArray, q0: FloatArray, steps: int, weight: float,
    out: FloatArray,
) -> tuple[int, float, float, float, int]:  # fmt: skip
    """A 7-joint chain's solutions by a search over its held joint: as
    all_solutions_kernel, with the held joint at q0's value first, then at |steps| values
    across its limits ([-pi, pi] about q0's without): for ``steps`` > 0 coarse to fine (a
    van der Corput sequence: a branch of in-limit solutions spans an interval of the held
    angle, which the halving gaps meet early), for ``steps`` < 0 outward from q0's value
    in steps of range / |steps|, both sides in turn (continuity, for tracking); stops at
    the first value with a solution in the limits. Returns all_solutions_kernel's tuple (the
    solutions hold the held angle they were found at; where none was found, the status
    says what a census at CENSUS_VALUES held values found: an interval of in-limit
    solutions narrower than the grid can be missed, so for a 7-joint chain a failed search
    is not a proof)."""
    status = _valid(g, target, q0)
    if status:
        return 0, 0.0, 0.0, 0.0, status
    hj = int(g[HELD])
    r, t = mat(target), (target[0, 3], target[1, 3], target[2, 3])
    work = np.empty(_work_size(int(g[N])))
    start = q0[hj]
    lo, hi = g[LOWER + hj], g[UPPER + hj]
    if not np.isfinite(lo):
        lo = start - np.pi
    if not np.isfinite(hi):
        hi = start + np.pi
    tries = abs(steps)
    count, any_accurate, ep, er = 0, 0, 0.0, 0.0
    k = 0  # 0: q0's value; 1..tries: the search; then the census (one _solutions call site)
    while k <= tries + CENSUS_VALUES:
        census = k > tries
        if census:  # (why none: the candidates outside the limits, at a few values)
            j = k - tries - 1
            if any_accurate:
                break
            value = start if j == 0 else lo + (hi - lo) * _van_der_corput(j)
        elif k == 0:
            value = start
        elif steps > 0:
            value = lo + (hi - lo) * _van_der_corput(k)  # (coarse to fine across the range)
        else:  # (outward: start + d, start - d, start + 2 d, ...)
            value = start + (hi - lo) / tries * ((k + 1) // 2) * (1.0 if k % 2 else -1.0)
            if not lo <= value <= hi:
                k = k + 1 if abs(value - start) <= hi - lo else tries + 1
                continue
        count, accurate, ep, er = _solutions(g, r, t, q0, value, census, out, work)
        any_accurate += accurate
        if count:
            break
        k += 1
    return _outcome(g, r, t, q0, count, any_accurate, ep, er, weight, work)


@njit(cache=True, nogil=True)
def batch_kernel(
    g: FloatArray, targets: FloatArray, starts: FloatArray, steps: int, weight: float,
    q: FloatArray, position_error: FloatArray, rotation_error: FloatArray,
    status: np.ndarray,
) -> None:  # fmt: skip
    """Row i: the nearest solution for targets[i] from starts[i] (all_solutions_kernel;
    search_kernel with ``steps`` > 0, a 7-joint chain), or the start where there is none,
    with its errors and status. Releases the GIL (callers run slices on threads)."""
    out = np.empty((MAX_SOLUTIONS, int(g[N])))
    for i in range(targets.shape[0]):
        if steps != 0:
            count, _, ep, er, code = search_kernel(g, targets[i], starts[i], steps, weight, out)
        else:
            count, _, ep, er, code = all_solutions_kernel(g, targets[i], starts[i], 0.0, weight,
                                                           out)  # fmt: skip
        q[i] = out[0] if count else starts[i]
        position_error[i], rotation_error[i], status[i] = ep, er, code
