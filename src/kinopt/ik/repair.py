r"""Active-set Gauss-Newton repair of a collision-free IK attempt.

The collision solves (:mod:`kinopt.ik.kernels`) minimize the target rows and the clearance
hinges together; where a link must slide along an obstacle to reach the target, that
penalty can stop at a compromise (a little of each). From there the repair iterates

.. math:: \min_{\delta} \|J_t \delta + r_t\|^2 \quad\text{s.t.}\quad
    d_i + \nabla d_i^T J_i \delta \ge m' \;(\text{elements within } m' + \text{band}),
    \quad l - q \le \delta \le u - q, \quad \|\delta\|_\infty \le \Delta,

with the clearances a strict priority above the target (:func:`kinopt.optimize.hls.hls_solve`:
an active set of the violated linearized constraints, the target solved in what they leave
free), q <- q + delta, until the target is met and every distance is at least m' (an
exact, collision-free solution) or the iteration budget ends. It only ever replaces an
attempt with a success.

Before it, the attempt is projected onto the target alone (the same steps without the
clearances): the hinges aim at m' = margin + 0.1 mm, so a solution between the margin and
m' (an IK started at a solution 10.05 mm clear, with a 6-joint arm's isolated solutions)
is a compromise for the penalty but a success for the caller, who asked for the margin;
the projection keeps it where every distance is at least the margin.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray
from kinopt.optimize.hls import hls_solve

__all__ = ["REPAIR_BAND", "REPAIR_ITER", "clearance_repair", "no_repair"]

# Elements within m' + REPAIR_BAND [m] become linearized constraints.
REPAIR_BAND = 0.02
REPAIR_ITER = 15
# Trust region of one repair step [rad or m], and the least damping of its levels.
_MAX_STEP = 0.2
_DAMPING = 1e-6
_RANK_TOL = 1e-8


@kernel
def no_repair(
    q: FloatArray, args: Any, lower: FloatArray, upper: FloatArray, accept: float
) -> bool:
    """The repair of a family without constraints: none."""
    return False


@kernel(inline="always")
def clearance_repair(
    target_rows: Any, constraints: Any, targs: Any, cargs: Any, m: int, cap: int,
    q: FloatArray, lower: FloatArray, upper: FloatArray, accept: float, margin: float,
) -> bool:  # fmt: skip
    """Repair q in place (see the module text); True if it now meets the target (residual
    norm <= accept) with every distance >= margin (the constraints ask for m').
    ``target_rows(q, targs, r, jac)`` writes the m target rows; ``constraints(q, cargs,
    band, a, b) -> (count, nearest)`` at most cap linearized constraints a dq <= b."""
    n = q.shape[0]
    rt = np.empty(m)
    jt = np.empty((m, n))
    ac = np.empty((cap, n))
    bc = np.empty(cap)
    dq = np.empty(n)
    lo = np.empty(n)
    hi = np.empty(n)
    # the projection onto the target: Gauss-Newton on the target rows alone, to rounding
    x = q.copy()
    for _ in range(REPAIR_ITER):
        target_rows(x, targs, rt, jt)
        if not _step(x, rt, jt, ac, bc, 0, m, lower, upper, lo, hi, dq):
            break
    target_rows(x, targs, rt, jt)
    if np.sqrt(np.sum(rt * rt)) <= accept:
        if constraints(x, cargs, REPAIR_BAND, ac, bc)[1] >= margin:
            q[:] = x
            return True
    # the repair: the clearances first, the target in what they leave free
    x = q.copy()
    for _ in range(REPAIR_ITER + 1):
        target_rows(x, targs, rt, jt)
        count, nearest = constraints(x, cargs, REPAIR_BAND, ac, bc)
        if np.sqrt(np.sum(rt * rt)) <= accept and nearest >= margin:
            q[:] = x
            return True
        if not _step(x, rt, jt, ac, bc, count, m, lower, upper, lo, hi, dq):
            break
    return False


@kernel(inline="always")
def _step(x: FloatArray, rt: FloatArray, jt: FloatArray, ac: FloatArray, bc: FloatArray,
          count: int, m: int, lower: FloatArray, upper: FloatArray, lo: FloatArray,
          hi: FloatArray, dq: FloatArray) -> bool:  # fmt: skip
    """One step of the hierarchy (count linearized clearances above the m target rows) in
    place on x, inside the limits; False where it is too small to go on."""
    n = x.shape[0]
    rows = count + m
    a = np.empty((rows, n))
    b = np.empty(rows)
    a[:count] = ac[:count]
    b[:count] = bc[:count]
    a[count:] = jt
    for i in range(m):
        b[count + i] = -rt[i]
    level_start = np.array([0, count, rows], dtype=np.int64)
    inequality = np.zeros(rows, dtype=np.bool_)
    inequality[:count] = True
    for j in range(n):
        lo[j] = lower[j] - x[j]
        hi[j] = upper[j] - x[j]
    # (both levels, counted at run time: a literal 2 would compile hls_solve again)
    levels = level_start.shape[0] - 1
    hls_solve(a, b, level_start, inequality, lo, hi, _DAMPING, _RANK_TOL, _MAX_STEP, levels,
              dq)  # fmt: skip
    big = 0.0
    for j in range(n):
        x[j] = min(max(x[j] + dq[j], lower[j]), upper[j])
        big = max(big, abs(dq[j]))
    return bool(np.isfinite(big) and big >= 1e-14)
