r"""Which subproblem decomposition solves a chain: its product-of-exponentials form and
the intersecting and parallel axes that decide it.

**Product of exponentials.** At q = 0 joint i's axis is the line through :math:`o_i` along
:math:`h_i` (base frame). With :math:`p_{01} = o_1`, :math:`p_{i,i+1} = o_{i+1} - o_i` and
:math:`p_{nT} = p_T - o_n` (:math:`p_T`, :math:`R_T` the tip's pose at q = 0),

.. math:: R_{0T}(q) = R_1 \cdots R_n R_T,\qquad p_{0T}(q) = p_{01} + R_1 (p_{12} + R_2
          (p_{23} + \cdots + R_n\, p_{nT})),\qquad R_i = R(h_i, q_i),

exactly the chain's FK (URDF joint offsets and the tool frame included: they are in the
:math:`o_i`, :math:`h_i` and :math:`(R_T, p_T)`).

**Reversal.** Solving :math:`T(q) = T^*` is solving :math:`T(q)^{-1} = (T^*)^{-1}` for the
chain walked from the tip: axes :math:`h'_j = -R_T^T h_{n+1-j}` through
:math:`o'_j = R_T^T (o_{n+1-j} - p_T)`, tip :math:`(R_T^T, -R_T^T p_T)`, the same angles in
reverse order. A spherical *shoulder* is a spherical wrist of the reversed chain.

**Structure.** For 6 revolute joints (a tolerance ``tol`` [m, and rad for directions]):

- ``"spherical wrist"``: axes 4, 5, 6 meet in one point (a wrist centre that only joints
  1-3 move); joints 1-3 then solve the wrist centre's position, either with axes 1 and 2
  intersecting (subproblem 3 for q3, then 2 for q1, q2) or with axes 2 and 3 parallel
  (subproblem 4 for q1, 3 for q3, 1 for q2); joints 4-6 the orientation (subproblems 2, 1).
- ``"spherical shoulder"``: axes 1, 2, 3 meet in one point: the reversed chain's wrist.
- ``"three parallel"``: axes 2, 3 and 4 parallel: q1 and q5 from subproblem 6 (from two
  subproblems 4 in closed form where axes 5 and 6 meet, ``position`` ``"5-6 meeting"``: UR
  arms), q6 and q2 + q3 + q4 from subproblem 1, q3 from subproblem 3, q2 from subproblem 1.

None of these (or a prismatic joint, or not 6 joints): no decomposition, and the analytic
method refuses the chain with what it found.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from kinopt._validate import FloatArray
from kinopt.errors import KinoptError
from kinopt.pose import rodrigues

__all__ = ["IKStructure", "PoeChain", "classify", "ik_structure", "meeting_point", "poe_chain"]

# Axes closer than this to meeting or to parallel count as such [m; rad]. Loose enough for
# URDFs written with a rounded pi/2 (the xArm's rpy 1.5708: 3.7e-6 rad, 1.1e-6 m off): the
# decomposition then gives seeds that close to the solutions, which LM polishes exactly.
DEFAULT_TOL = 1e-5


@dataclass(frozen=True)
class PoeChain:
    """A chain in product-of-exponentials form (module text): axes ``h`` (n, 3), points
    ``o`` (n, 3) on them, offsets ``p`` (n + 1, 3), the tip's pose at q = 0 ``tip``."""

    h: FloatArray
    o: FloatArray
    p: FloatArray
    tip: FloatArray

    @classmethod
    def from_axes(cls, h: FloatArray, o: FloatArray, tip: FloatArray) -> PoeChain:
        p = np.vstack([o[:1], np.diff(o, axis=0), tip[None, :3, 3] - o[-1:]])
        return cls(h, o, p, tip)

    def reversed(self) -> PoeChain:
        """The chain walked from its tip (module text)."""
        rt, pt = self.tip[:3, :3], self.tip[:3, 3]
        h = -(self.h[::-1] @ rt)
        o = (self.o[::-1] - pt) @ rt
        tip = np.eye(4)
        tip[:3, :3] = rt.T
        tip[:3, 3] = -rt.T @ pt
        return PoeChain.from_axes(np.ascontiguousarray(h), np.ascontiguousarray(o), tip)

    def fixed(self, joint: int, angle: float) -> PoeChain:
        """The chain with joint ``joint`` (0-based) held at ``angle`` [rad]: its rotation
        moves every later axis and the tip, and it leaves the chain."""
        entries: Any = rodrigues  # (a Dispatcher: mypy cannot count its arguments)
        r = np.reshape(np.array(entries(*self.h[joint], float(angle))), (3, 3))
        about = self.o[joint]
        h, o = self.h.copy(), self.o.copy()
        h[joint + 1 :] = h[joint + 1 :] @ r.T
        o[joint + 1 :] = (o[joint + 1 :] - about) @ r.T + about
        tip = self.tip.copy()
        tip[:3, :3] = r @ tip[:3, :3]
        tip[:3, 3] = r @ (tip[:3, 3] - about) + about
        keep = np.arange(self.h.shape[0]) != joint
        return PoeChain.from_axes(h[keep], o[keep], tip)


def poe_chain(chain: object) -> PoeChain:
    """The :class:`PoeChain` of a :class:`~kinopt.SerialChain` (its URDF offsets and tool
    frame exactly as its FK uses them)."""
    frames = chain.joint_frames(np.zeros(chain.n))  # type: ignore[attr-defined]
    _, axes, _, tip = chain.kernel_data  # type: ignore[attr-defined]
    h = np.einsum("kij,kj->ki", frames[:, :3, :3], axes)
    o = np.ascontiguousarray(frames[:, :3, 3])
    return PoeChain.from_axes(np.ascontiguousarray(h), o, frames[-1] @ tip)


@dataclass(frozen=True)
class IKStructure:
    """What :func:`ik_structure` found: ``family`` (``"spherical wrist"``, ``"spherical
    shoulder"``, ``"three parallel"`` or None), ``position`` (how joints 1-3 of a wrist
    solve: ``"1-2 intersecting"`` or ``"2-3 parallel"``; for three parallel axes
    ``"5-6 meeting"`` where q1 and q5 come in closed form, else None), the intersecting
    and parallel consecutive axis pairs (1-based; a consecutive pair's relation holds at
    every configuration), and ``reason`` when no family applies."""

    family: str | None
    position: str | None
    intersecting: tuple[tuple[int, int], ...]
    parallel: tuple[tuple[int, int], ...]
    reason: str = ""

    @property
    def solvable(self) -> bool:
        return self.family is not None

    def __str__(self) -> str:
        pairs = ", ".join([f"{i}x{j}" for i, j in self.intersecting]
                          + [f"{i}||{j}" for i, j in self.parallel])  # fmt: skip
        if self.family is None:
            return f"no subproblem decomposition ({self.reason}; axes: {pairs or 'none'})"
        how = f", joints 1-3 with {self.position}" if self.position else ""
        if self.family == "three parallel" and self.position:
            how = f", axes {self.position}"
        return f"{self.family}{how} (axes: {pairs})"


def _parallel(h: FloatArray, i: int, j: int, tol: float) -> bool:
    return bool(np.linalg.norm(np.cross(h[i], h[j])) <= tol)


def meeting_point(c: PoeChain, i: int, j: int, tol: float) -> FloatArray | None:
    """The point where axes i and j meet (within tol), or None (parallel axes: None
    unless they are the same line, then a point on it)."""
    hi, hj, oi, oj = c.h[i], c.h[j], c.o[i], c.o[j]
    w = np.cross(hi, hj)
    s = float(np.linalg.norm(w))
    if s <= tol:
        return oi.copy() if np.linalg.norm(np.cross(oj - oi, hi)) <= tol else None
    if abs((oj - oi) @ w) / s > tol:
        return None
    # closest points of the two lines: oi + a hi = oj + b hj (least squares)
    a, b = np.linalg.lstsq(np.column_stack([hi, -hj]), oj - oi, rcond=None)[0]
    point: FloatArray = 0.5 * (oi + a * hi + oj + b * hj)
    return point


def _spherical(c: PoeChain, i: int, tol: float) -> bool:
    """Axes i, i + 1, i + 2 meet in one point (at every configuration: the two
    consecutive pairs meet, and in the same point of the middle axis)."""
    a, b = meeting_point(c, i, i + 1, tol), meeting_point(c, i + 1, i + 2, tol)
    if a is None or b is None:
        return False
    if _parallel(c.h, i, i + 1, tol) or _parallel(c.h, i + 1, i + 2, tol):
        return False
    return bool(np.linalg.norm(a - b) <= tol)


def classify(c: PoeChain, tol: float = DEFAULT_TOL) -> IKStructure:
    """The :class:`IKStructure` of a 6-joint revolute chain in POE form."""
    n = c.h.shape[0]
    inter, par = [], []
    for i in range(n - 1):  # (consecutive pairs: their relation holds at every q)
        if _parallel(c.h, i, i + 1, tol):
            par.append((i + 1, i + 2))
        elif meeting_point(c, i, i + 1, tol) is not None:
            inter.append((i + 1, i + 2))
    if n != 6:
        return IKStructure(None, None, tuple(inter), tuple(par), f"{n} joints, not 6")
    if _spherical(c, 3, tol):
        if (1, 2) in inter:
            return IKStructure("spherical wrist", "1-2 intersecting", tuple(inter), tuple(par))
        if (2, 3) in par:
            return IKStructure("spherical wrist", "2-3 parallel", tuple(inter), tuple(par))
    if _spherical(c, 0, tol):
        rev = classify(c.reversed(), tol)
        if rev.family == "spherical wrist":
            return IKStructure("spherical shoulder", rev.position, tuple(inter), tuple(par))
    if (2, 3) in par and (3, 4) in par:
        meeting = "5-6 meeting" if (5, 6) in inter else None
        return IKStructure("three parallel", meeting, tuple(inter), tuple(par))
    reason = "no spherical wrist or shoulder with the other three solvable, no three parallel axes"
    return IKStructure(None, None, tuple(inter), tuple(par), reason)


def ik_structure(chain: object, tol: float = DEFAULT_TOL) -> IKStructure:
    """The :class:`IKStructure` of a :class:`~kinopt.SerialChain` (module text)."""
    kinds = chain.kinds  # type: ignore[attr-defined]
    if "prismatic" in kinds:
        par: tuple[tuple[int, int], ...] = ()
        return IKStructure(None, None, (), par, "a prismatic joint")
    if not np.isfinite(tol) or tol <= 0:
        raise KinoptError(f"tol must be a positive number, got {tol!r}")
    return classify(poe_chain(chain), tol)
