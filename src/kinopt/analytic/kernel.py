r"""The whole analytic solve in one compiled call: candidates, check, polish, limits, order.

A chain's data is one flat float64 array (:mod:`kinopt.analytic.data`:
:func:`~kinopt.analytic.data.pack`; a solver's settings in it too,
:func:`~kinopt.analytic.data.settings`): one array crosses from Python at a call instead of
twenty. :func:`solve_kernel` checks its input (a (4, 4) finite rigid target, an (n,) q0
finite and within the limits: a negative status otherwise, as the other IK kernels),
turns the target into the 6R decomposition's (a 7-joint chain's held joint, module
:mod:`kinopt.analytic.solver`; the inverse for a reversed chain), runs the family's kernel
(:mod:`~kinopt.analytic.three_parallel`, :mod:`~kinopt.analytic.spherical_wrist`), then
for each candidate

1. **check** it by the chain's forward kinematics in product-of-exponentials form
   (:mod:`kinopt.analytic.structure`: the chain's own FK to rounding) with the cosines and
   sines the decomposition found (no trigonometric call), all candidates together joint
   by joint (:func:`_check`): the position error [m] and the angle of
   :math:`R^* R(q)^T` [rad] (from the Frobenius distance);
2. **polish** only where either is above ``CHECK_TOL`` and both below ``REACH`` (a
   least-squares branch of an unreachable target is left as it is), all such candidates
   at once (:func:`_polish`): Gauss-Newton steps :math:`J_F \Delta q_F = e` over the free
   joints F (a held joint stays) in the tip's frame, every lane's Jacobian and error from
   one inward pass as the check's (:func:`_jacobians`), each lane's step by Gaussian
   elimination; near a singularity the damped normal equations instead,
   :math:`(J_F^T J_F + \lambda I) \Delta q_F = J_F^T e` with :math:`\lambda` ``DAMPING``
   times the largest diagonal entry (the step stays in the directions that move the tip),
   then the check again, until both errors are below ``POLISH_TOL`` (at most
   ``POLISH_STEPS``; one step for the rounded geometry of a URDF a little over 1e-12 off);
3. **accept** it when both errors are at most ``ACCURACY``;
4. **limits**: each joint takes the copy :math:`q_i + 2\pi k` inside its limits nearest to
   q0 (a joint without limits: nearest to q0); a joint with no copy inside drops the
   solution;
5. **distinct**: a solution within ``SAME`` of a kept one in every joint is dropped;

and sorts the kept ones by distance to q0. Returns how many it kept, the cost and errors
of the nearest (or of q0 where none is kept) and the status that says why.

The lanes block (``LANES`` = 8 floats a row, one candidate a lane, :func:`_lanes_size`):
rows 0-8 the state of the inward FK pass (the position, two columns of the rotation),
TURN_COS and TURN_SIN the cosines and sines of the joint being turned, JCOL a Jacobian
column (rows at offsets known when compiling: the loops over lanes that read and write
only those compile to vector instructions), EP and ER the check's position and rotation
errors, PICK and ORDER the kept lanes nearest q0 first and their squared distances, DIST
every lane's squared distance to q0, then from ROWS a cosine row for each joint, a sine
row for each, an ANGLE row for each (the candidates' angles, moved by the polish), six
JACOBIAN rows for each and the six ERROR rows (:func:`_jacobians`).

Holding an end joint of a 7-joint chain at :math:`\theta` is a change of target for the 6R
chain of the other six: with :math:`E_j(\theta)` joint j's motion (a rotation about its
axis line at q = 0) and M the tip's pose at q = 0, :math:`T(q) = T_6(q)\, M^{-1}
E_7(\theta) M` for the last joint and :math:`T(q) = E_1(\theta)\, T_6(q)` for the first,
so :math:`T_6 = T^* M^{-1} E_7(-\theta) M` or :math:`E_1(-\theta)\, T^*`.

The functions of :mod:`kinopt.analytic` compile with NumPy's error model
(:func:`kinopt.analytic._jit.compiled`): a division by zero gives an inf or a nan, which
the FK check rejects.
"""

from __future__ import annotations

import numpy as np

from kinopt._validate import FloatArray
from kinopt.analytic._jit import compiled
from kinopt.analytic.data import (
    DARC,
    DC0,
    DH,
    DO,
    DP,
    DPT,
    DRT,
    DS,
    FAMILY,
    HA,
    HELD,
    HELD_AT,
    HO,
    LOWER,
    MP,
    MR,
    POSITION,
    REVERSED,
    RT,
    STEPS,
    UPPER,
    WEIGHT,
    H,
    Layout,
    N,
    P,
)
from kinopt.analytic.limits import SLACK, nearest_copy
from kinopt.analytic.spherical_wrist import spherical_wrist_ik
from kinopt.analytic.three_parallel import CANDIDATE, SCRATCH, three_parallel_ik
from kinopt.analytic.vec3 import (
    Angle,
    Mat,
    Vec,
    add,
    angle_of,
    angle_sum,
    atan2_unit,
    cross,
    dot,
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
from kinopt.models.serial import rigid_defect
from kinopt.optimize._dense import cholesky_solve
from kinopt.status import (
    BAD_SHAPE,
    BAD_START,
    BAD_TARGET,
    CODE_CONVERGED,
    CODE_LIMITS_VIOLATED,
    CODE_UNREACHABLE,
)

__all__ = [
    "ACCURACY",
    "FAMILY_THREE_PARALLEL",
    "FAMILY_WRIST",
    "MAX_SOLUTIONS",
    "RAW",
    "batch_kernel",
    "solve_kernel",
]

FAMILY_THREE_PARALLEL = 0
FAMILY_WRIST = 1
# [m, rad] a candidate this close is returned as the decomposition found it (UR arms': ~1e-15;
# a URDF whose axes meet or are parallel only to ~1e-13, as Kinova's, gives 3e-13 to 1e-12:
# a polish step for all of them would cost more than the whole rest of the solve): 1e-12
# (the bound kinopt promises) less a margin for the rounding by which another FK, such as
# the chain's own, may measure the same error (~1e-15: a bar of exactly 1e-12 let 1.0002e-12
# by SerialChain.fk through)
CHECK_TOL = 0.99e-12
POLISH_TOL = 1e-14
POLISH_STEPS = 10
SMALL_TURN = 1e-3  # [rad] a polish step below this turns the cosines and sines by Taylor
REACH = 1e-4  # [m, rad]
DAMPING = 1e-9
ACCURACY = 1e-10
SAME = 1e-7
POLISH_SCRATCH = 90  # floats of _polish's scratch
MAX_SOLUTIONS = 8
LANES = MAX_SOLUTIONS  # candidates :func:`_check` turns together (a row of its block)


# The rows of the lanes block before the joints' (module text).
_rows = Layout()
_rows.take(9)  # the inward FK pass's state: the position, two columns of the rotation
TURN_COS = _rows.take(1)  # the cosines of the joint being turned
TURN_SIN = _rows.take(1)  # and its sines
JCOL = _rows.take(6)  # a Jacobian column (rows at offsets known when compiling)
EP = _rows.take(1)  # the check's position error
ER = _rows.take(1)  # and rotation error
PICK = _rows.take(1)  # the kept lanes, nearest q0 first
ORDER = _rows.take(1)  # their squared distances
DIST = _rows.take(1)  # every lane's squared distance to q0
ROWS = _rows.end
# Held-joint values at which a failed search asks whether the target is reached outside
# the limits (LIMITS_VIOLATED) or not at all (UNREACHABLE).
CENSUS_VALUES = 4

# out's last row (RAW): count, cost, position error, rotation error, status (solve_kernel)
RAW = MAX_SOLUTIONS


@compiled(inline="always")
def _vec(g: FloatArray, at: int) -> Vec:
    return (g[at], g[at + 1], g[at + 2])


@compiled(inline="always")
def _mat(g: FloatArray, at: int) -> Mat:
    return (g[at], g[at + 1], g[at + 2], g[at + 3], g[at + 4], g[at + 5], g[at + 6],
            g[at + 7], g[at + 8])  # fmt: skip


@compiled
def _motion(g: FloatArray, a: Angle) -> tuple[Mat, Vec]:
    """The held joint's motion E(theta) (the angle a): a rotation about its axis line at
    q = 0."""
    r = rotation(_vec(g, HA), a)
    o = _vec(g, HO)
    return r, sub(o, mv(r, o))


@compiled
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


@compiled
def _turn(c: float, s: float, d: float) -> tuple[float, float]:
    """(cos, sin) of an angle moved by d from its (c, s): the addition formulas
    (vec3.angle_sum) with :math:`\\cos d = 1 - d^2/2 + d^4/24`,
    :math:`\\sin d = d - d^3/6 + d^5/120` (what they leave out is below 1e-20 for
    |d| <= SMALL_TURN: a polish step, no trigonometric call), or with the trigonometric
    functions of a larger d."""
    if abs(d) > SMALL_TURN:
        cd, sd = np.cos(d), np.sin(d)
    else:
        d2 = d * d
        cd = 1.0 - d2 * (0.5 - d2 / 24.0)
        sd = d * (1.0 - d2 * (1.0 / 6.0 - d2 / 120.0))
    _, cos, sin = angle_sum((0.0, c, s), (d, cd, sd), 1.0)
    return cos, sin


@compiled(inline="always")
def _start_lanes(g: FloatArray, lanes: FloatArray) -> None:
    """The state rows of every lane at the tip: :math:`p_{nT}` and the columns e1, e2."""
    px, py, pz = _vec(g, P + 3 * int(g[N]))
    for c in range(LANES):
        lanes[c], lanes[LANES + c], lanes[2 * LANES + c] = px, py, pz
        lanes[3 * LANES + c], lanes[4 * LANES + c], lanes[5 * LANES + c] = 1.0, 0.0, 0.0
        lanes[6 * LANES + c], lanes[7 * LANES + c], lanes[8 * LANES + c] = 0.0, 1.0, 0.0


@compiled(inline="always")
def _turn_lanes(g: FloatArray, lanes: FloatArray, i: int) -> None:
    """Every lane's state turned by joint i and moved by its offset: position
    :math:`p_i + R_i\\, s`, columns :math:`R_i c_1`, :math:`R_i c_2` (loops of LANES trips
    over rows at offsets known when compiling: what LLVM turns into vector instructions;
    a lane without a candidate holds finite cosines and sines, _solutions sees to it)."""
    n = int(g[N])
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


@compiled(inline="always")
def _lane_state(lanes: FloatArray, c: int) -> tuple[Vec, Vec, Vec, Vec]:
    """Lane c's state: the position and the three columns (the third: c1 x c2)."""
    pos = (lanes[c], lanes[LANES + c], lanes[2 * LANES + c])
    u1 = (lanes[3 * LANES + c], lanes[4 * LANES + c], lanes[5 * LANES + c])
    u2 = (lanes[6 * LANES + c], lanes[7 * LANES + c], lanes[8 * LANES + c])
    return pos, u1, u2, cross(u1, u2)


@compiled
def _check(
    g: FloatArray, lanes: FloatArray, stop: int, r06: Mat, t: Vec
) -> None:  # fmt: skip
    """The position error [m] and rotation error [rad] of the candidates in lanes
    [0, stop) for the target (r06 = R^* R_T^T, t) into the rows EP and ER, with no
    trigonometric call, all lanes turned together joint by joint (:func:`_turn_lanes`).

    ``lanes`` (flat, LANES entries a row, :func:`_lanes_size`): the rows of the module
    text. The POE form from the tip inward, :math:`p_{0T} = p_{01} + R_1 (p_{12} + R_2
    (\\cdots + R_n p_{nT}))`, and the first two columns of :math:`R_1 \\cdots R_n` the
    same way (the state rows; the third column is their cross product). The rotation
    error is the angle of :math:`R^* R(q)^T` from the Frobenius distance,
    :math:`\\lVert R^* - R(q) \\rVert_F = 2 \\sqrt{2} \\sin(\\theta / 2)` (R_T cancels: it is
    orthogonal), so the small angles that matter come from entry differences, at
    rounding."""
    _start_lanes(g, lanes)
    for i in range(int(g[N]) - 1, -1, -1):
        _turn_lanes(g, lanes, i)
    for c in range(stop):
        pos, u1, u2, u3 = _lane_state(lanes, c)
        f = 0.0
        for k in range(3):
            f += (u1[k] - r06[3 * k]) ** 2 + (u2[k] - r06[3 * k + 1]) ** 2
            f += (u3[k] - r06[3 * k + 2]) ** 2
        lanes[EP * LANES + c] = norm(sub(t, pos))
        x = min(1.0, np.sqrt(f) * (0.25 * np.sqrt(2.0)))  # sin(theta / 2)
        if x < 1e-3:  # (arcsin's series: what it leaves out is below 5e-20 of it)
            er = 2.0 * x * (1.0 + x * x * (1.0 / 6.0 + x * x * (3.0 / 40.0)))
        else:
            er = 2.0 * np.arcsin(x)
        lanes[ER * LANES + c] = er


@compiled(inline="always")
def _errors(lanes: FloatArray, c: int) -> tuple[float, float]:
    """Lane c's position error [m] and rotation error [rad] (rows EP, ER: :func:`_check`)."""
    return lanes[EP * LANES + c], lanes[ER * LANES + c]


@compiled
def _jacobians(g: FloatArray, lanes: FloatArray, r06: Mat, t: Vec) -> None:
    """Every lane's Jacobian and error in the tip's frame (without R_T), for a
    Gauss-Newton step :math:`J_b \\Delta q = e_b` (:func:`_polish`), into the JACOBIAN
    rows (6 a joint: linear, then angular) and the ERROR rows (6).

    With :math:`Q_{>i} = R_{i+1} \\cdots R_n` (the state's columns before joint i turns
    them) and s the state's position then (the tip from :math:`o_i`, joints up to i at
    zero), joint i's column in the world is :math:`Q_{\\le i} [h_i \\times s; h_i]`, so in
    the tip's frame (:math:`R(q)^T = Q_{>i}^T Q_{\\le i}^T`)
    :math:`J_{b,i} = [Q_{>i}^T (h_i \\times s); Q_{>i}^T h_i]`,
    :math:`Q^T x = (c_1 \\cdot x, c_2 \\cdot x, c_3 \\cdot x)`. The errors:
    :math:`R^T (t - p)` and the rotation vector of :math:`B = R^T R^* R_T^T`,
    :math:`\\operatorname{vee}(B - B^T)/2` (its length :math:`\\sin\\theta`) times
    :math:`\\theta / \\sin\\theta \\approx 1 + \\sin^2\\theta / 6` (to 1e-17 below REACH)."""
    n = int(g[N])
    _start_lanes(g, lanes)
    for i in range(n - 1, -1, -1):
        h = _vec(g, H + 3 * i)
        for c in range(LANES):
            s, u1, u2, u3 = _lane_state(lanes, c)
            m = cross(h, s)
            lanes[JCOL * LANES + c], lanes[(JCOL + 1) * LANES + c] = dot(u1, m), dot(u2, m)
            lanes[(JCOL + 2) * LANES + c], lanes[(JCOL + 3) * LANES + c] = dot(u3, m), dot(u1, h)
            lanes[(JCOL + 4) * LANES + c], lanes[(JCOL + 5) * LANES + c] = dot(u2, h), dot(u3, h)
        at = _jacobian_row(n, i)
        for k in range(6 * LANES):  # (the fixed rows to joint i's)
            lanes[at + k] = lanes[JCOL * LANES + k]
        _turn_lanes(g, lanes, i)
    at = _error_row(n)
    for c in range(LANES):
        pos, u1, u2, u3 = _lane_state(lanes, c)
        d = sub(t, pos)
        c1, c2, c3 = (r06[0], r06[3], r06[6]), (r06[1], r06[4], r06[7]), (r06[2], r06[5], r06[8])
        x = 0.5 * (dot(u3, c2) - dot(u2, c3))
        y = 0.5 * (dot(u1, c3) - dot(u3, c1))
        z = 0.5 * (dot(u2, c1) - dot(u1, c2))
        f = 1.0 + (x * x + y * y + z * z) / 6.0
        for k, v in enumerate((dot(u1, d), dot(u2, d), dot(u3, d), f * x, f * y, f * z)):
            lanes[at + k * LANES + c] = v


@compiled
def _lanes_size(n: int) -> int:
    """Floats of the lanes block for an n-joint chain (module text)."""
    return LANES * (ROWS + 9 * n + 6)


@compiled(inline="always")
def _angle_row(n: int, j: int) -> int:
    """Where joint j's ANGLE row starts in the lanes block (module text)."""
    return LANES * (ROWS + 2 * n + j)


@compiled(inline="always")
def _jacobian_row(n: int, j: int) -> int:
    """Where joint j's six JACOBIAN rows start in the lanes block (module text)."""
    return LANES * (ROWS + 3 * n + 6 * j)


@compiled(inline="always")
def _error_row(n: int) -> int:
    """Where the six ERROR rows start in the lanes block (module text)."""
    return LANES * (ROWS + 9 * n)


@compiled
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


@compiled
def _damped(
    jac: FloatArray, e: FloatArray, square: FloatArray, rhs: FloatArray, step: FloatArray
) -> None:
    """step = (J^T J + lambda I)^-1 J^T e (J (6, 6): the free joints' columns), lambda =
    DAMPING times J^T J's largest diagonal entry: a step that stays out of the directions
    that do not move the tip (the pseudo-inverse's, to DAMPING), where J itself is
    near-singular."""
    for a in range(6):
        rhs[a] = 0.0
        for i in range(6):
            rhs[a] += jac[i, a] * e[i]
        for b in range(6):
            v = 0.0
            for i in range(6):
                v += jac[i, a] * jac[i, b]
            square[a, b] = v
    big = 0.0
    for i in range(6):
        big = max(big, square[i, i])
    for i in range(6):
        square[i, i] += DAMPING * big
    if not cholesky_solve(square, rhs, step):  # (symmetric positive definite)
        step[:] = 0.0


@compiled
def _polish(
    g: FloatArray, lanes: FloatArray, m: int, need: int, r06: Mat, t: Vec,
    scratch: FloatArray,
) -> None:  # fmt: skip
    """Gauss-Newton steps (module text) for the candidates in the lanes of ``need`` (a bit
    a lane, of [0, m)), all of them at once: their Jacobians and errors by
    :func:`_jacobians`, each lane's step by elimination (:func:`_solve6`; the damped normal
    equations near a singularity), its cosine and sine rows turned by the step
    (:func:`_turn`) and its ANGLE rows moved by it, then :func:`_check` of every
    lane for the errors after (rows EP, ER), until each lane is within POLISH_TOL (at most
    POLISH_STEPS). ``scratch``: POLISH_SCRATCH floats."""
    n = int(g[N])
    held = int(g[HELD])
    square, rhs, step = scratch[:36].reshape(6, 6), scratch[36:42], scratch[42:48]
    jac, e = scratch[48:84].reshape(6, 6), scratch[84:90]
    steps = 0
    while need and steps < POLISH_STEPS:
        steps += 1
        _jacobians(g, lanes, r06, t)
        for c in range(m):
            if not need >> c & 1:
                continue
            k = 0
            for j in range(n):
                if j != held:
                    at = _jacobian_row(n, j) + c
                    for i in range(6):
                        jac[i, k] = square[i, k] = lanes[at + LANES * i]
                    k += 1
            for i in range(6):
                e[i] = rhs[i] = lanes[_error_row(n) + LANES * i + c]
            if not _solve6(square, rhs, step):  # (near a singularity: damped normal equations)
                _damped(jac, e, square, rhs, step)
            k = 0
            for j in range(n):
                if j != held:
                    at, bt, qt = (LANES * (ROWS + j) + c, LANES * (ROWS + n + j) + c,
                                  _angle_row(n, j) + c)  # fmt: skip
                    lanes[qt] += step[k]
                    lanes[at], lanes[bt] = _turn(lanes[at], lanes[bt], step[k])
                    k += 1
        _check(g, lanes, m, r06, t)
        for c in range(m):
            ep, er = _errors(lanes, c)
            if ep <= POLISH_TOL and er <= POLISH_TOL:
                need &= ~(1 << c)


@compiled
def _valid(g: FloatArray, target: FloatArray, q0: FloatArray) -> int:
    """0, or the status of bad input (a target not a finite rigid transform; q0 not finite
    or outside the limits)."""
    if rigid_defect(target) > 1e-9:
        return BAD_TARGET
    for j in range(q0.shape[0]):
        if not (g[LOWER + j] <= q0[j] <= g[UPPER + j]) or not np.isfinite(q0[j]):
            return BAD_START
    return 0


@compiled
def _candidates(
    g: FloatArray, r6: Mat, t6: Vec, prune: bool, hint: float, pairs: FloatArray,
    cand: FloatArray,
) -> int:  # fmt: skip
    """The family kernel's candidates for the 6R target (r6, t6) into cand (8 CANDIDATE:
    cosines, sines); ``prune``: branches with a joint outside its limits (every
    copy) dropped as they are found; ``pairs`` (three_parallel.SCRATCH) scratch."""
    dh, do, dp = g[DH : DH + 18], g[DO : DO + 18], g[DP : DP + 21]
    arcs = g[DARC : DARC + 18]
    if g[FAMILY] == FAMILY_THREE_PARALLEL:
        return three_parallel_ik(dh, dp, _mat(g, DRT), r6, t6, int(g[POSITION]), arcs, prune,
                                 hint, pairs, cand)  # fmt: skip
    return spherical_wrist_ik(dh, do, _vec(g, DC0), _vec(g, DS), _vec(g, DPT), _mat(g, DRT),
                              int(g[POSITION]), r6, t6, arcs, prune, pairs, cand)  # fmt: skip


@compiled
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
    lanes = work[at : at + _lanes_size(n)]
    at += _lanes_size(n)
    pairs, scratch = work[at : at + SCRATCH], work[at + SCRATCH : at + SCRATCH + POLISH_SCRATCH]
    held_angle = angle_of(held)
    r6, t6 = _six_target(g, r, t, held_angle)
    r06 = mmt(r, _mat(g, RT))
    reverse = g[REVERSED] != 0.0
    hint, k = 0.0, 0  # (q0's angle of the 6R chain's last joint: a straight wrist's q6)
    for j in range(n):
        if j != hj:
            if (5 - k if reverse else k) == 5:
                hint = q0[j]
            k += 1
    count = 0
    accurate = 0
    # pass 0: the candidates within the limits (pruned as found), kept; pass 1, when none
    # is kept and census is asked: every candidate, counted where it reaches the target
    # (one call site for each part: Numba's LLVM inlines them all, and code size counts)
    for census_pass in range(2):
        if census_pass and (count or not census):
            break
        m = _candidates(g, r6, t6, not census_pass, hint, pairs, cand)
        if m == 0:
            continue
        k = 0
        inside = (1 << m) - 1  # (a bit a lane: each joint has a copy within its limits)
        for j in range(n):  # (the 6R solutions' cosines and sines in the chain's order, their
            # angles by atan2; outside the census, each angle's copy in its limits nearest
            # q0's, clamped onto a limit it lies within SLACK outside of, its cosine and sine
            # turned with it)
            cos_row, sin_row = LANES * (ROWS + j), LANES * (ROWS + n + j)
            angle_row = _angle_row(n, j)
            col = 5 - k if reverse else k
            if j == hj:
                for c in range(LANES):
                    lanes[angle_row + c], lanes[cos_row + c], lanes[sin_row + c] = held_angle
                continue
            cos_at, sin_at = TURN_COS * LANES, TURN_SIN * LANES
            for c in range(m):
                src = CANDIDATE * c + col
                lanes[cos_at + c], lanes[sin_at + c] = cand[src], cand[src + 6]
            for c in range(m, LANES):  # (no candidate: turned by _check, not read)
                lanes[cos_at + c], lanes[sin_at + c] = 1.0, 0.0
            for c in range(LANES):  # (every lane's angle at once, rows at offsets known
                # when compiling, a trip count too: vector instructions)
                lanes[JCOL * LANES + c] = atan2_unit(lanes[cos_at + c], lanes[sin_at + c])
            for c in range(LANES):
                lanes[angle_row + c] = lanes[JCOL * LANES + c]
                lanes[cos_row + c], lanes[sin_row + c] = lanes[cos_at + c], lanes[sin_at + c]
            k += 1
            if census_pass:
                continue
            for c in range(m):
                v, clamp, ok = nearest_copy(lanes[angle_row + c], g[LOWER + j], g[UPPER + j],
                                            q0[j])  # fmt: skip
                if not ok:
                    inside &= ~(1 << c)
                elif clamp != 0.0:
                    lanes[cos_row + c], lanes[sin_row + c] = _turn(
                        lanes[cos_row + c], lanes[sin_row + c], clamp
                    )
                lanes[angle_row + c] = v
        _check(g, lanes, m, r06, t)
        polished = 0
        for c in range(m):
            ep, er = _errors(lanes, c)
            if inside >> c & 1 and max(ep, er) > CHECK_TOL and ep <= REACH and er <= REACH:
                polished |= 1 << c
        if polished:
            _polish(g, lanes, m, polished, r06, t, scratch)
            if not census_pass:  # (a polished angle past a limit: onto it, checked again, and
                # kept only where that leaves it exact: else the exact solution is outside)
                clamped = 0
                for c in range(m):
                    if not polished >> c & 1:
                        continue
                    for j in range(n):
                        if j == hj:
                            continue
                        at, lo, hi = _angle_row(n, j) + c, g[LOWER + j], g[UPPER + j]
                        v = min(max(lanes[at], lo), hi)
                        if v == lanes[at]:
                            continue
                        if not lo - SLACK <= lanes[at] <= hi + SLACK:
                            inside &= ~(1 << c)
                            continue
                        cos_at, sin_at = LANES * (ROWS + j) + c, LANES * (ROWS + n + j) + c
                        lanes[cos_at], lanes[sin_at] = _turn(lanes[cos_at], lanes[sin_at],
                                                             v - lanes[at])  # fmt: skip
                        lanes[at] = v
                        clamped |= 1 << c
                if clamped:
                    _check(g, lanes, m, r06, t)
                    for c in range(m):
                        if clamped >> c & 1 and max(_errors(lanes, c)) > CHECK_TOL:
                            inside &= ~(1 << c)
        for c in range(LANES):  # (every lane's squared distance to q0: vector instructions)
            lanes[DIST * LANES + c] = 0.0
        for j in range(n):
            at, ref = _angle_row(n, j), q0[j]
            for c in range(LANES):
                lanes[DIST * LANES + c] += (lanes[at + c] - ref) ** 2
        for c in range(m):
            ep, er = _errors(lanes, c)
            if not (inside >> c & 1 and ep <= ACCURACY and er <= ACCURACY):
                continue
            if census_pass:
                accurate += 1
                continue
            duplicate = False
            for i in range(count):  # (a kept lane within SAME in every joint)
                d = int(lanes[PICK * LANES + i])
                duplicate = True
                for j in range(n):
                    at = _angle_row(n, j)
                    if abs(lanes[at + d] - lanes[at + c]) > SAME:
                        duplicate = False
                        break
                if duplicate:
                    break
            if duplicate:
                continue
            dist = lanes[DIST * LANES + c]
            i = count  # (into its place among the kept lanes, nearest q0 first)
            while i > 0 and lanes[ORDER * LANES + i - 1] > dist:
                lanes[ORDER * LANES + i] = lanes[ORDER * LANES + i - 1]
                lanes[PICK * LANES + i] = lanes[PICK * LANES + i - 1]
                i -= 1
            lanes[ORDER * LANES + i], lanes[PICK * LANES + i] = dist, c
            count += 1
    if count == 0:
        return 0, accurate, 0.0, 0.0
    for i in range(count):
        c = int(lanes[PICK * LANES + i])
        for j in range(n):
            out[i, j] = lanes[_angle_row(n, j) + c]
    ep, er = _errors(lanes, int(lanes[PICK * LANES]))
    return count, count, ep, er


@compiled
def _work_size(n: int) -> int:
    """Floats of scratch :func:`_solutions` needs for an n-joint chain."""
    return CANDIDATE * MAX_SOLUTIONS + _lanes_size(n) + SCRATCH + POLISH_SCRATCH


@compiled
def _report(
    g: FloatArray, r: Mat, t: Vec, q0: FloatArray, count: int, accurate: int, ep: float,
    er: float, work: FloatArray, out: FloatArray,
) -> int:  # fmt: skip
    """out's RAW row (solve_kernel's text); returns count."""
    if count:
        code = CODE_CONVERGED
    else:
        n = int(g[N])
        size = _lanes_size(n)
        lanes = work[:size]
        for j in range(n):  # (q0 in every lane)
            cos, sin = np.cos(q0[j]), np.sin(q0[j])
            for c in range(LANES):
                lanes[LANES * (ROWS + j) + c], lanes[LANES * (ROWS + n + j) + c] = cos, sin
        _check(g, lanes, 1, mmt(r, _mat(g, RT)), t)
        ep, er = _errors(lanes, 0)
        code = CODE_LIMITS_VIOLATED if accurate else CODE_UNREACHABLE
    out[RAW, 0], out[RAW, 1] = count, 0.5 * (ep * ep + (g[WEIGHT] * er) ** 2)
    out[RAW, 2], out[RAW, 3], out[RAW, 4] = ep, er, code
    return count


@compiled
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


@compiled
def solve_kernel(g: FloatArray, target: FloatArray, q0: FloatArray, out: FloatArray) -> int:
    """The number of solutions for ``target`` (4, 4) from ``q0`` (n,) put into the first
    rows of ``out`` (MAX_SOLUTIONS + 1, n), nearest q0 first (module text), with the
    settings in g (:func:`settings`); out's RAW row: (count, cost 0.5 (e_p^2 + (weight
    e_r)^2), position error [m], rotation error [rad], status) of the first solution, or of
    q0 where there is none: status converged, LIMITS_VIOLATED where solutions exist only
    outside the limits, UNREACHABLE where none exists, or BAD_TARGET, BAD_START,
    BAD_SHAPE. (An int out and the array given: boxing a tuple or an array for Python
    costs more than the call.)

    Without a search (g[STEPS] = 0) the held joint of a 7-joint chain is at g[HELD_AT].
    With one, a 7-joint chain's held joint takes q0's value first, then ``|steps|``
    values across its limits ([-pi, pi] about q0's without): for ``steps`` > 0 coarse to
    fine (a van der Corput sequence: a branch of in-limit solutions spans an interval of
    the held angle, which the halving gaps meet early), for ``steps`` < 0 outward from
    q0's value in steps of range / |steps|, both sides in turn (continuity, for
    tracking), and stops at the first value with a solution in the limits (the
    solutions hold the held angle they were found at). Where none was found, the status
    says what a census at CENSUS_VALUES held values found: an interval of in-limit
    solutions narrower than the grid can be missed, so for a 7-joint chain a failed
    search is not a proof."""
    n = int(g[N])
    if out.shape[0] != RAW + 1 or out.shape[1] != n:  # (the callers' own array: nothing to say)
        return 0
    status = BAD_SHAPE
    if target.shape[0] == 4 and target.shape[1] == 4 and q0.shape[0] == n:
        status = _valid(g, target, q0)
    if status:
        out[RAW, 0], out[RAW, 1], out[RAW, 2], out[RAW, 3], out[RAW, 4] = 0, 0, 0, 0, status
        return 0
    r, t = mat(target), (target[0, 3], target[1, 3], target[2, 3])
    work = np.empty(_work_size(n))
    hj, steps = int(g[HELD]), int(g[STEPS])
    tries = abs(steps)
    start, lo, hi = g[HELD_AT], 0.0, 0.0
    if tries:
        start, lo, hi = q0[hj], g[LOWER + hj], g[UPPER + hj]
        if not np.isfinite(lo):
            lo = start - np.pi
        if not np.isfinite(hi):
            hi = start + np.pi
    count, any_accurate, ep, er = 0, 0, 0.0, 0.0
    k = 0  # 0: the first value; 1..tries: the search; then the census (one _solutions call)
    while k <= tries + CENSUS_VALUES:
        census = k > tries or tries == 0  # (no search: the census in the one call)
        if k > tries:  # (why none: the candidates outside the limits, at a few values)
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
        if count or tries == 0:
            break
        k += 1
    return _report(g, r, t, q0, count, any_accurate, ep, er, work, out)


@compiled(nogil=True)
def batch_kernel(
    g: FloatArray, targets: FloatArray, starts: FloatArray, q: FloatArray,
    position_error: FloatArray, rotation_error: FloatArray, status: np.ndarray,
) -> None:  # fmt: skip
    """Row i: the nearest solution for targets[i] from starts[i] (:func:`solve_kernel`, the
    settings in g), or the start where there is none, with its errors and status.
    Releases the GIL (callers run slices on threads)."""
    out = np.empty((RAW + 1, int(g[N])))
    for i in range(targets.shape[0]):
        count = solve_kernel(g, targets[i], starts[i], out)
        q[i] = out[0] if count else starts[i]
        position_error[i], rotation_error[i], status[i] = out[RAW, 2], out[RAW, 3], out[RAW, 4]
