r"""All IK solutions of a 6R chain (or a 7R chain with an end joint held) by subproblem
decomposition, polished and checked.

:class:`AnalyticIK` detects the chain's structure once (:mod:`kinopt.analytic.structure`)
and packs what its family's kernel needs (:mod:`~kinopt.analytic.three_parallel`,
:mod:`~kinopt.analytic.spherical_wrist`; a spherical shoulder through the reversed chain
and the inverse target; a held end joint as a change of target) with the chain's POE form
and limits into one array; :meth:`AnalyticIK.solve` runs the whole solve in one compiled
call (:mod:`kinopt.analytic.kernel`: the candidates, the check and polish on the chain's
FK, the joint limits, duplicates, the order by distance to q0).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from kinopt._validate import FloatArray
from kinopt.analytic.data import pack, settings
from kinopt.analytic.kernel import (
    FAMILY_THREE_PARALLEL,
    FAMILY_WRIST,
    MAX_SOLUTIONS,
    RAW,
    solve_kernel,
)
from kinopt.analytic.spherical_wrist import POSITION_INTERSECTING, POSITION_PARALLEL
from kinopt.analytic.structure import (
    DEFAULT_TOL,
    IKStructure,
    PoeChain,
    classify,
    ik_structure,
    meeting_point,
    poe_chain,
)
from kinopt.analytic.three_parallel import POSITION_GENERAL, POSITION_MEETING
from kinopt.errors import KinoptError
from kinopt.status import BAD_START, BAD_TARGET

__all__ = ["AnalyticIK"]

STATUS = 4  # (the status field of what the kernel returns)
# Held-joint values a 7-joint search tries across the joint's range (beside q0's).
SEARCH_STEPS = 128


def _decomposition(poe: PoeChain, structure: IKStructure, tol: float) -> dict[str, Any]:
    """The 6R decomposition's part of :func:`~kinopt.analytic.data.pack`."""
    reverse = structure.family == "spherical shoulder"
    if reverse:
        poe = poe.reversed()
    zero = np.zeros(3)
    c0 = s = zero
    position = POSITION_GENERAL
    if structure.position == "5-6 meeting":  # (both points at the meeting point: p56 = 0)
        meet = meeting_point(poe, 4, 5, tol)
        assert meet is not None
        o = poe.o.copy()
        o[4] = o[5] = meet
        poe = PoeChain.from_axes(poe.h, o, poe.tip)
        position = POSITION_MEETING
    elif structure.family != "three parallel":
        a, b = meeting_point(poe, 3, 4, tol), meeting_point(poe, 4, 5, tol)
        assert a is not None and b is not None
        c0 = 0.5 * (a + b)
        meet = meeting_point(poe, 0, 1, tol)
        s = zero if meet is None else meet
        position = (POSITION_INTERSECTING if structure.position == "1-2 intersecting"
                    else POSITION_PARALLEL)  # fmt: skip
    family = FAMILY_THREE_PARALLEL if structure.family == "three parallel" else FAMILY_WRIST
    return {"family": family, "position": position, "reversed_": reverse, "dh": poe.h,
            "do": poe.o, "dp": poe.p, "c0": c0, "s": s, "pt": poe.tip[:3, 3],
            "drt": poe.tip[:3, :3]}  # fmt: skip


class AnalyticIK:
    """Every IK solution of a revolute chain with a solvable structure (module text):
    6 joints directly; 7 joints with the first or the last held at a given angle (the
    redundancy parameter). ``structure`` says which decomposition; ``fixed_joint`` which
    joint a 7-joint chain holds (None for 6). ``limits=False``: every solution whatever
    the joint limits (each joint's angle nearest q0's). Raises KinoptError naming what was
    found where no decomposition applies."""

    def __init__(self, chain: Any, tol: float = DEFAULT_TOL, *, limits: bool = True) -> None:
        self.chain = chain
        self.tol = tol
        self.fixed_joint: int | None = None
        poe = None if "prismatic" in chain.kinds else poe_chain(chain)
        structure = ik_structure(chain, tol) if poe is None else classify(poe, tol)
        six = poe
        if chain.n == 7 and poe is not None:
            for j in (6, 0):  # (holding an end joint keeps the other axes' relations)
                held = classify(poe.fixed(j, 0.0), tol)
                if held.solvable:
                    structure, self.fixed_joint, six = held, j, poe.fixed(j, 0.0)
                    break
        self.structure: IKStructure = structure
        if not structure.solvable:
            raise KinoptError(
                f"method='analytic' needs a decomposable chain of 6 revolute joints (or 7, "
                f"one held); {chain.n} joints here: {structure}"
            )
        assert poe is not None and six is not None
        j = -1 if self.fixed_joint is None else self.fixed_joint
        lower, upper = (
            np.asarray(chain.lower, dtype=np.float64),
            np.asarray(chain.upper, dtype=np.float64),
        )
        if not limits:
            lower, upper = np.full(chain.n, -np.inf), np.full(chain.n, np.inf)
        self.data = pack(
            poe.h, poe.p, poe.tip[:3, :3], lower, upper, j, axis=poe.h[max(j, 0)],
            point=poe.o[max(j, 0)], tip=poe.tip, **_decomposition(six, structure, tol),
        )  # fmt: skip
        self.data.setflags(write=False)

    def solve_raw(
        self, target: FloatArray, q0: FloatArray, held: float = 0.0, weight: float = 1.0
    ) -> tuple[FloatArray, tuple[int, float, float, float, int]]:
        """(every solution (count, n), (count, cost, position error, rotation error,
        status)) by the compiled solve (:func:`~kinopt.analytic.kernel.solve_kernel`).
        ``target`` a C-contiguous (4, 4), ``q0`` an (n,) array; ``held`` a 7-joint chain's
        held joint [rad]. (Both passed as writable arrays, copied where they are not: the
        types IKSolver compiles the kernel for, one signature of ~40 s.)"""
        kernel: Any = solve_kernel  # (a Dispatcher: mypy cannot count its arguments)
        g = self.data if held == 0.0 and weight == 1.0 else settings(self.data, 0, weight, held)
        out = np.empty((MAX_SOLUTIONS + 1, self.chain.n))
        t = np.require(target, np.float64, ["C", "W"])
        q = np.require(q0, np.float64, ["C", "W"])
        count = kernel(g, t, q, out)
        raw = out[RAW]
        return out[:count], (count, float(raw[1]), float(raw[2]), float(raw[3]), int(raw[4]))

    def solve(self, target: Any, q0: Any = None, held: float = 0.0) -> FloatArray:
        """(m, n) every in-limit solution for a (4, 4) target, sorted by distance to q0
        (default: the chain's default start); (0, n) where there is none. A 7-joint
        chain's held joint at ``held`` [rad]."""
        t = np.ascontiguousarray(target, dtype=np.float64)
        if t.shape != (4, 4):
            raise KinoptError(f"target must be a 4x4 pose, got shape {t.shape}")
        ref = self.chain.default_start() if q0 is None else self.chain.check_q(q0, "q0")
        ref = np.ascontiguousarray(np.where(np.isfinite(ref), ref, 0.0))
        solutions, raw = self.solve_raw(t, ref, held)
        if raw[STATUS] == BAD_TARGET:
            raise KinoptError("target must be a finite rigid transform (orthonormal rotation)")
        if raw[STATUS] == BAD_START:
            raise KinoptError(f"q0 must lie within the joint limits, got {ref}")
        return solutions
