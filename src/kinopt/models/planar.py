r"""Planar n-link arm with revolute joints: forward kinematics and its Jacobian.

Joint angles are *relative*: link :math:`i` points along the absolute angle
:math:`\phi_i = \sum_{j \le i} \vartheta_j`, so the tip is (the seed's formula)

.. math:: F(\vartheta) = \sum_{i=1}^n \ell_i (\cos\phi_i, \sin\phi_i)^T .

Column :math:`i` of the Jacobian is the suffix sum
:math:`\partial F / \partial \vartheta_i = \sum_{k \ge i} \ell_k (-\sin\phi_k, \cos\phi_k)^T`,
the tip's offset from joint :math:`i` turned by +90 degrees. Both cost O(n).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numba import njit

from kinopt._validate import FloatArray, as_bounds, as_vector, first_outside
from kinopt.errors import KinoptError

__all__ = ["PlanarArm", "planar_fk", "planar_jacobian"]


@njit(cache=True)
def planar_fk(lengths: FloatArray, q: FloatArray, out: FloatArray) -> None:
    """Write the tip position F(q) [m] into ``out`` (2,). lengths, q: (n,)."""
    phi = 0.0
    x = 0.0
    y = 0.0
    for i in range(lengths.shape[0]):
        phi += q[i]
        x += lengths[i] * np.cos(phi)
        y += lengths[i] * np.sin(phi)
    out[0] = x
    out[1] = y


@njit(cache=True)
def planar_jacobian(lengths: FloatArray, q: FloatArray, jac: FloatArray) -> None:
    """Write dF/dq [m/rad] into ``jac`` (2, n) and return nothing. O(n) by suffix sums."""
    n = lengths.shape[0]
    phi = 0.0
    for i in range(n):
        phi += q[i]
        jac[0, i] = -lengths[i] * np.sin(phi)
        jac[1, i] = lengths[i] * np.cos(phi)
    for i in range(n - 2, -1, -1):
        jac[0, i] += jac[0, i + 1]
        jac[1, i] += jac[1, i + 1]


class PlanarArm:
    """A planar chain of ``n`` links joined by revolute joints, the first at the origin.

    Args:
        lengths: (n,) link lengths [m], each finite and > 0.
        lower, upper: joint limits [rad], scalars or (n,); ``None`` means unlimited.
            They bound the *relative* angles q_i; lower <= upper is required.

    Example:
        >>> arm = PlanarArm([3, 2, 1, 1])
        >>> arm.fk([0, 0, 0, 0])
        array([7., 0.])
        >>> arm.reach, arm.min_reach
        (7.0, 0.0)
    """

    def __init__(self, lengths: Any, *, lower: Any = None, upper: Any = None) -> None:
        ell = as_vector(lengths, "lengths")
        if ell.shape[0] == 0:
            raise KinoptError("lengths must hold at least one link length, got an empty sequence")
        if not (ell > 0.0).all():
            raise KinoptError(f"lengths must all be > 0 [m], got {ell.tolist()}")
        n = ell.shape[0]
        lo = as_bounds(lower, "lower", n, -np.inf)
        hi = as_bounds(upper, "upper", n, np.inf)
        bad = np.flatnonzero(lo > hi)
        if bad.size:
            i = int(bad[0])
            raise KinoptError(
                f"lower must be <= upper for every joint; joint {i} has "
                f"lower={lo[i]} > upper={hi[i]}"
            )
        for arr in (ell, lo, hi):
            arr.setflags(write=False)
        self._lengths = ell
        self._lower = lo
        self._upper = hi
        self._reach = float(ell.sum())
        self._min_reach = max(0.0, float(2.0 * ell.max()) - self._reach)
        self._has_limits = bool(np.isfinite(lo).any() or np.isfinite(hi).any())

    @property
    def lengths(self) -> FloatArray:
        """(n,) link lengths [m] (read-only)."""
        return self._lengths

    @property
    def lower(self) -> FloatArray:
        """(n,) lower joint limits [rad]; -inf where unlimited (read-only)."""
        return self._lower

    @property
    def upper(self) -> FloatArray:
        """(n,) upper joint limits [rad]; +inf where unlimited (read-only)."""
        return self._upper

    @property
    def n(self) -> int:
        """Number of joints."""
        return int(self._lengths.shape[0])

    @property
    def has_limits(self) -> bool:
        """True if any joint limit is finite."""
        return self._has_limits

    @property
    def reach(self) -> float:
        """Outer radius of the workspace, sum of the lengths [m]."""
        return self._reach

    @property
    def min_reach(self) -> float:
        """Inner radius of the (limit-free) workspace annulus, max(0, 2 max l - sum l) [m]."""
        return self._min_reach

    def check_q(self, q: Any, name: str = "q") -> FloatArray:
        """Return ``q`` as a finite (n,) float array, or raise KinoptError naming ``name``."""
        return as_vector(q, name, self.n)

    def within_limits(self, q: Any, *, tol: float = 0.0) -> bool:
        """True if lower - tol <= q <= upper + tol for every joint."""
        return first_outside(self.check_q(q), self._lower - tol, self._upper + tol) < 0

    def fk(self, q: Any) -> FloatArray:
        """(2,) tip position F(q) [m] for joint angles q: (n,) [rad]."""
        out = np.empty(2)
        planar_fk(self._lengths, self.check_q(q), out)
        return out

    def jacobian(self, q: Any) -> FloatArray:
        """(2, n) Jacobian dF/dq [m/rad] at q: (n,) [rad]."""
        jac = np.empty((2, self.n))
        planar_jacobian(self._lengths, self.check_q(q), jac)
        return jac

    def joint_positions(self, q: Any) -> FloatArray:
        """(n+1, 2) positions [m] of the base, every joint after it, and the tip."""
        phi = np.cumsum(self.check_q(q))
        pts = np.zeros((self.n + 1, 2))
        pts[1:, 0] = np.cumsum(self._lengths * np.cos(phi))
        pts[1:, 1] = np.cumsum(self._lengths * np.sin(phi))
        return pts

    def __repr__(self) -> str:
        return f"PlanarArm(lengths={self._lengths.tolist()})"
