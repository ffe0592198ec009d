r"""The whole analytic solve in one compiled call: candidates, polish, limits, order.

``all_solutions_kernel`` runs the family's kernel (three parallel axes, or a spherical
wrist, the reversed chain for a spherical shoulder; a 7-joint chain's held joint inserted
at ``held``), then for each candidate

1. **polish**: Gauss-Newton steps on the chain's compiled FK and Jacobian,
   :math:`J_F \Delta q_F = e` over the six free joints F (the held one stays; at a
   singular :math:`J_F` a step damped by 1e-12), e the
   position error [m] and the rotation vector of :math:`R^* R(q)^T` [rad], until both are
   below ``POLISH_TOL`` (at most ``POLISH_STEPS``);
2. **accept** it when both errors are at most ``ACCURACY`` (a least-squares branch, an
   unreachable target, does not get there);
3. **limits**: each joint takes the copy :math:`q_i + 2\pi k` inside its limits nearest to
   q0 (a joint without limits: nearest to q0); a joint with no copy inside drops the
   solution;
4. **distinct**: a solution within ``SAME`` of a kept one in every joint is dropped;

and sorts the kept ones by distance to q0. Returns the count (and how many candidates were
accurate before the limits); the solutions fill the first rows of ``out``; ``errors[i]``
holds solution i's position and rotation errors.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from kinopt._validate import FloatArray
from kinopt.analytic.spherical_wrist import spherical_wrist_ik
from kinopt.analytic.three_parallel import three_parallel_ik
from kinopt.analytic.vec3 import mmt, mv, solve_square
from kinopt.models.serial import serial_fk_jacobian
from kinopt.pose import so3_log

__all__ = ["ACCURACY", "FAMILY_THREE_PARALLEL", "FAMILY_WRIST", "all_solutions_kernel"]

FAMILY_THREE_PARALLEL = 0
FAMILY_WRIST = 1
POLISH_STEPS = 8
POLISH_TOL = 1e-14
ACCURACY = 1e-10
SAME = 1e-7
TWO_PI = 2.0 * np.pi


@njit(cache=True)
def _errors(frames: FloatArray, types: np.ndarray, q: FloatArray, target: FloatArray,
            pose: FloatArray, jac: FloatArray, e: FloatArray) -> None:  # fmt: skip
    """Pose and Jacobian at q into pose, jac; the error rows (position, rotation) into e."""
    serial_fk_jacobian(frames, types, q, pose, jac, True)
    for i in range(3):
        e[i] = target[i, 3] - pose[i, 3]
    so3_log(mmt(target[:3, :3], pose[:3, :3]), e[3:])


@njit(cache=True)
def _nearest_copy(v: float, lo: float, hi: float, ref: float) -> tuple[float, bool]:
    """The copy v + 2 pi k within [lo, hi] nearest ref (any k; unlimited: nearest ref)."""
    k = np.round((ref - v) / TWO_PI)
    best, found = v, False
    for dk in (0.0, -1.0, 1.0, -2.0, 2.0, -3.0, 3.0):
        c = v + TWO_PI * (k + dk)
        if lo - 1e-12 <= c <= hi + 1e-12 and (not found or abs(c - ref) < abs(best - ref)):
            best, found = min(max(c, lo), hi), True
    return best, found


@njit(cache=True)
def all_solutions_kernel(
    family: int, h: FloatArray, o: FloatArray, p: FloatArray, c0: FloatArray, s: FloatArray,
    pt: FloatArray, rt: FloatArray, position: int, reverse: bool, held_joint: int, held: float,
    frames: FloatArray, types: np.ndarray, lower: FloatArray, upper: FloatArray,
    target: FloatArray, q0: FloatArray, out: FloatArray, errors: FloatArray,
) -> tuple[int, int]:  # fmt: skip
    """(count, accurate): the solutions kept (module text) and the candidates that reached
    the target before the limits were applied (0: the target is out of reach); h, o, p,
    c0, s, pt, rt: the 6R decomposition's geometry (the reversed chain's when
    ``reverse``); held_joint: -1 for a 6-joint chain."""
    n = q0.shape[0]
    r = np.ascontiguousarray(target[:3, :3])
    t = np.ascontiguousarray(target[:3, 3])
    if reverse:
        r = np.ascontiguousarray(r.T)
        t = -mv(r, t)
    if family == FAMILY_THREE_PARALLEL:
        cand, _, m = three_parallel_ik(h, p, rt, r, t)
    else:
        cand, _, m = spherical_wrist_ik(h, o, c0, s, pt, rt, position, r, t)
    pose = np.empty((4, 4))
    jac = np.empty((6, n))
    e = np.empty(6)
    q = np.empty(n)
    free = np.array([j for j in range(n) if j != held_joint])
    square = np.empty((6, 6))
    step = np.empty(6)
    order = np.empty(m)
    count = 0
    accurate = 0
    for c in range(m):
        k = 0
        for j in range(n):  # (the 6R solution in the chain's joint order)
            if j == held_joint:
                q[j] = held
            else:
                q[j] = cand[c, 5 - k] if reverse else cand[c, k]
                k += 1
        _errors(frames, types, q, target, pose, jac, e)
        for _ in range(POLISH_STEPS):
            ep = np.sqrt(e[0] ** 2 + e[1] ** 2 + e[2] ** 2)
            er = np.sqrt(e[3] ** 2 + e[4] ** 2 + e[5] ** 2)
            if ep <= POLISH_TOL and er <= POLISH_TOL:
                break
            for i in range(6):
                for j in range(6):
                    square[i, j] = jac[i, free[j]]
            if not solve_square(square, e, step):  # (singular: a damped step instead)
                normal = square.T @ square + 1e-12 * np.eye(6)
                if not solve_square(normal, square.T @ e, step):
                    break
            for i in range(6):
                q[free[i]] += step[i]
            _errors(frames, types, q, target, pose, jac, e)
        ep = np.sqrt(e[0] ** 2 + e[1] ** 2 + e[2] ** 2)
        er = np.sqrt(e[3] ** 2 + e[4] ** 2 + e[5] ** 2)
        if not (ep <= ACCURACY and er <= ACCURACY):
            continue
        accurate += 1
        inside = True
        for j in range(n):
            q[j], ok = _nearest_copy(q[j], lower[j], upper[j], q0[j])
            inside = inside and ok
        if not inside:
            continue
        duplicate = False
        for i in range(count):
            if np.max(np.abs(out[i, :n] - q)) <= SAME:
                duplicate = True
                break
        if duplicate:
            continue
        out[count, :n] = q
        errors[count, 0], errors[count, 1] = ep, er
        order[count] = np.sqrt(np.sum((q - q0) ** 2))
        count += 1
    # insertion sort by distance to q0 (at most 8 rows)
    for i in range(1, count):
        j = i
        while j > 0 and order[j - 1] > order[j]:
            order[j - 1], order[j] = order[j], order[j - 1]
            for col in range(n):
                out[j - 1, col], out[j, col] = out[j, col], out[j - 1, col]
            errors[j - 1, 0], errors[j, 0] = errors[j, 0], errors[j - 1, 0]
            errors[j - 1, 1], errors[j, 1] = errors[j, 1], errors[j - 1, 1]
            j -= 1
    return count, accurate
