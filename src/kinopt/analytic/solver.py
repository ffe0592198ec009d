r"""All IK solutions of a 6R chain (or a 7R chain with an end joint held) by subproblem
decomposition, polished and checked.

:class:`AnalyticIK` detects the chain's structure once (:mod:`kinopt.analytic.structure`)
and keeps the geometry its family's kernel needs (:mod:`~kinopt.analytic.three_parallel`,
:mod:`~kinopt.analytic.spherical_wrist`; a spherical shoulder through the reversed chain
and the inverse target); :meth:`AnalyticIK.solve` runs the whole solve in one compiled call
(:mod:`kinopt.analytic.kernel`: the candidates, a Gauss-Newton polish on the chain's own
FK, the joint limits, duplicates, the order by distance to q0).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from kinopt._validate import FloatArray
from kinopt.analytic.kernel import FAMILY_THREE_PARALLEL, FAMILY_WRIST, all_solutions_kernel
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

__all__ = ["AnalyticIK"]

# The most solutions a decomposition returns (both families: 2 x 2 x 2 or 4 x 2).
MAX_SOLUTIONS = 8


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
        poe = None if "prismatic" in chain.kinds else poe_chain(chain)
        structure = ik_structure(chain, tol) if poe is None else classify(poe, tol)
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
        self._lower = np.ascontiguousarray(chain.lower, dtype=np.float64)
        self._upper = np.ascontiguousarray(chain.upper, dtype=np.float64)
        self.out = np.zeros((MAX_SOLUTIONS, chain.n))
        self.errors = np.zeros((MAX_SOLUTIONS, 2))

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

    def _geometry(self, held: float) -> tuple[Any, ...]:
        """The kernel's geometry arguments (the held joint's angle decides a 7R's)."""
        if self._six is not None:
            six = self._six
        else:
            assert self.fixed_joint is not None
            six = _Decomposition(self._poe.fixed(self.fixed_joint, held), self.structure, self.tol)
        c = six.poe
        wrist = six.kind == "wrist"
        return (
            FAMILY_WRIST if wrist else FAMILY_THREE_PARALLEL, c.h, c.o, c.p,
            six.c0 if wrist else _ZERO, six.s if wrist else _ZERO, six.pt, six.rt,
            six.position if wrist else 0, six.reversed,
            -1 if self.fixed_joint is None else self.fixed_joint, float(held),
        )  # fmt: skip

    def solve_into(self, target: FloatArray, q0: FloatArray, held: float = 0.0) -> tuple[int, int]:
        """The compiled solve into ``self.out`` / ``self.errors`` (their first rows);
        returns (count, candidates accurate before the limits). ``target`` a C-contiguous
        (4, 4), ``q0`` a finite (n,) array."""
        frames, types = self.chain.fk_data
        args = (*self._geometry(held), frames, types, self._lower, self._upper, target, q0)
        kernel: Any = all_solutions_kernel  # (a Dispatcher: mypy cannot count its arguments)
        count, accurate = kernel(*args, self.out, self.errors)
        return int(count), int(accurate)

    def solve(self, target: Any, q0: Any = None, held: float = 0.0) -> FloatArray:
        """(m, n) every in-limit solution for a (4, 4) target, sorted by distance to q0
        (default: the chain's default start); (0, n) where there is none. A 7-joint
        chain's held joint at ``held`` [rad]."""
        t = np.ascontiguousarray(target, dtype=np.float64)
        if t.shape != (4, 4) or not np.isfinite(t).all():
            raise KinoptError(f"target must be a finite 4x4 pose, got shape {t.shape}")
        ref = self.chain.default_start() if q0 is None else self.chain.check_q(q0, "q0")
        ref = np.where(np.isfinite(ref), ref, 0.0)
        count, _ = self.solve_into(t, ref, held)
        return self.out[:count].copy()


_ZERO = np.zeros(3)
