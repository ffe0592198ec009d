r"""All IK solutions of a 6R chain by subproblem decomposition, polished and checked.

:class:`AnalyticIK` detects the chain's structure once (:mod:`kinopt.analytic.structure`)
and keeps the geometry its solver needs; :meth:`AnalyticIK.solve` then

1. computes every candidate with the family's kernel (:mod:`~kinopt.analytic.three_parallel`,
   :mod:`~kinopt.analytic.spherical_wrist`; a spherical shoulder through the reversed chain
   and the inverse target);
2. polishes each by Gauss-Newton steps on the chain's own FK (the decomposition is solved
   on the chain's axes as found; where the URDF's geometry is off the structure within the
   detection tolerance, or rounding has entered, the steps make the pose exact),
   :math:`\Delta q = J^{+} e` with e the position error [m] and the rotation vector of
   :math:`R^* R(q)^T` [rad];
3. keeps the candidates within ``accuracy`` of the target (a least-squares branch, an
   unreachable target, does not converge), wraps each joint by a multiple of 2 pi into its
   limits where one exists (dropping the solution where none does), removes duplicates and
   sorts by distance to ``q0``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from kinopt._validate import FloatArray
from kinopt.analytic.spherical_wrist import (
    POSITION_INTERSECTING,
    POSITION_PARALLEL,
    spherical_wrist_ik,
)
from kinopt.analytic.structure import (
    DEFAULT_TOL,
    IKStructure,
    PoeChain,
    classify,
    ik_structure,
    meeting_point,
    poe_chain,
)
from kinopt.analytic.three_parallel import three_parallel_ik
from kinopt.errors import KinoptError
from kinopt.pose import so3_log

__all__ = ["AnalyticIK"]

# Polishing: at most this many Gauss-Newton steps, stopping at this error [m and rad].
POLISH_STEPS = 8
POLISH_TOL = 1e-14
# A polished candidate within this of the target is a solution [m and rad].
ACCURACY = 1e-10
# Two solutions closer than this in every joint are one [rad].
SAME = 1e-7


class _Decomposition:
    """A 6R chain in POE form with a solvable structure, ready for its family's kernel."""

    def __init__(self, poe: PoeChain, structure: IKStructure, tol: float) -> None:
        self.reversed = structure.family == "spherical shoulder"
        if self.reversed:
            poe = poe.reversed()
        self.poe = poe
        self.rt = np.ascontiguousarray(poe.tip[:3, :3])
        self.pt = np.ascontiguousarray(poe.tip[:3, 3])
        self.kind = "three parallel" if structure.family == "three parallel" else "wrist"
        if self.kind == "wrist":
            c0, c1 = meeting_point(poe, 3, 4, tol), meeting_point(poe, 4, 5, tol)
            assert c0 is not None and c1 is not None
            self.c0 = 0.5 * (c0 + c1)
            s = meeting_point(poe, 0, 1, tol)
            self.s = np.zeros(3) if s is None else s
            self.position = (POSITION_INTERSECTING if structure.position == "1-2 intersecting"
                             else POSITION_PARALLEL)  # fmt: skip

    def candidates(self, t: FloatArray) -> tuple[FloatArray, np.ndarray]:
        """(q (m, 6), exact (m,)) for a (4, 4) target, in the chain's joint order."""
        if self.reversed:
            inv = np.eye(4)
            inv[:3, :3] = t[:3, :3].T
            inv[:3, 3] = -t[:3, :3].T @ t[:3, 3]
            t = inv
        r, p = np.ascontiguousarray(t[:3, :3]), np.ascontiguousarray(t[:3, 3])
        c = self.poe
        if self.kind == "three parallel":
            q, exact, n = three_parallel_ik(c.h, c.p, self.rt, r, p)
        else:
            q, exact, n = spherical_wrist_ik(c.h, c.o, self.c0, self.s, self.pt, self.rt,
                                             self.position, r, p)  # fmt: skip
        q = q[:n]
        if self.reversed:
            q = q[:, ::-1]
        return np.ascontiguousarray(q), exact[:n]


class AnalyticIK:
    """Every IK solution of a revolute chain with a solvable structure (module text):
    6 joints directly; 7 joints with the first or the last held at a given angle (the
    redundancy parameter). ``structure`` says which decomposition; ``fixed_joint`` which
    joint a 7-joint chain holds (None for 6). Raises KinoptError naming what was found
    where no decomposition applies."""

    def __init__(self, chain: Any, tol: float = DEFAULT_TOL) -> None:
        self.chain = chain
        self.tol = tol
        self.fixed_joint: int | None = None
        structure = ik_structure(chain, tol)
        poe = poe_chain(chain) if "prismatic" not in chain.kinds else None
        if chain.n == 7 and poe is not None:
            for j in (6, 0):  # (holding an end joint keeps the other axes' relations)
                held = classify(poe.fixed(j, 0.0), tol)
                if held.solvable:
                    structure, self.fixed_joint = held, j
                    break
        self.structure: IKStructure = structure
        if not structure.solvable:
            raise KinoptError(
                f"method='analytic' needs a decomposable chain of 6 revolute joints (or 7, "
                f"one held); {chain.n} joints here: {structure}"
            )
        assert poe is not None
        self._poe = poe
        self._six = None if self.fixed_joint is not None else _Decomposition(poe, structure, tol)

    def candidates(self, target: Any, held: float = 0.0) -> tuple[FloatArray, np.ndarray]:
        """(q (m, n), exact (m,)): the decomposition's candidates for a (4, 4) target
        before polishing; a 7-joint chain's held joint at ``held`` [rad]."""
        t = np.asarray(target, dtype=np.float64)
        if self._six is not None:
            return self._six.candidates(t)
        j = self.fixed_joint
        assert j is not None
        six = _Decomposition(self._poe.fixed(j, held), self.structure, self.tol)
        q6, exact = six.candidates(t)
        q = np.insert(q6, j, held, axis=1)
        return q, exact

    def _errors(self, q: FloatArray, target: FloatArray) -> FloatArray:
        pose = self.chain.fk(q)
        e = np.empty(6)
        e[:3] = target[:3, 3] - pose[:3, 3]
        so3_log(np.ascontiguousarray(target[:3, :3] @ pose[:3, :3].T), e[3:])
        return e

    def polish(self, q: FloatArray, target: FloatArray) -> tuple[FloatArray, float, float]:
        """(q, position error [m], rotation error [rad]) after Gauss-Newton steps (a
        7-joint chain's held joint stays held: the steps stay on its branch)."""
        q = q.copy()
        free = np.arange(self.chain.n) != (-1 if self.fixed_joint is None else self.fixed_joint)
        e = self._errors(q, target)
        for _ in range(POLISH_STEPS):
            if max(np.linalg.norm(e[:3]), np.linalg.norm(e[3:])) <= POLISH_TOL:
                break
            q[free] += np.linalg.lstsq(self.chain.jacobian(q)[:, free], e, rcond=None)[0]
            e = self._errors(q, target)
        return q, float(np.linalg.norm(e[:3])), float(np.linalg.norm(e[3:]))

    def solve(self, target: Any, q0: Any = None, held: float = 0.0) -> FloatArray:
        """(m, n) every in-limit solution for a (4, 4) target, sorted by distance to q0
        (default: the chain's default start); (0, n) where there is none. A 7-joint
        chain's held joint starts at ``held`` [rad] (the polish may move it a little)."""
        t = np.asarray(target, dtype=np.float64)
        lo, hi = self.chain.lower, self.chain.upper
        ref = self.chain.default_start() if q0 is None else self.chain.check_q(q0, "q0")
        found: list[FloatArray] = []
        for q in self.candidates(t, held)[0]:
            q, ep, er = self.polish(q, t)
            if ep > ACCURACY or er > ACCURACY:
                continue
            q = _wrap_into(q, lo, hi, ref)
            if q is None:
                continue
            if any(np.abs(q - f).max() <= SAME for f in found):
                continue
            found.append(q)
        found.sort(key=lambda f: float(np.linalg.norm(f - ref)))
        return np.array(found).reshape(-1, self.chain.n)


def _wrap_into(q: FloatArray, lo: FloatArray, hi: FloatArray, ref: FloatArray) -> FloatArray | None:
    """q with each joint shifted by a multiple of 2 pi into [lo, hi] (nearest ref among the
    shifts that fit), or None where a joint has no such shift."""
    out = q.copy()
    for i in range(q.shape[0]):
        k = np.round((ref[i] - q[i]) / (2 * np.pi))  # the shift nearest the reference
        best = None
        for shift in (k, k - 1, k + 1, k - 2, k + 2):
            v = q[i] + 2 * np.pi * shift
            if lo[i] - 1e-12 <= v <= hi[i] + 1e-12 and (
                best is None or abs(v - ref[i]) < abs(best - ref[i])
            ):
                best = v
        if best is None:
            if not (np.isfinite(lo[i]) or np.isfinite(hi[i])):
                best = q[i] + 2 * np.pi * k
            else:
                return None
        out[i] = min(max(best, lo[i]), hi[i])
    return out
