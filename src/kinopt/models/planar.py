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

from kinopt._jit import kernel
from kinopt._validate import FloatArray, as_bounds, as_target_array, as_vector, first_outside
from kinopt.errors import KinoptError
from kinopt.models.protocol import TargetKind, start_box

__all__ = [
    "PlanarArm",
    "planar_errors",
    "planar_fk",
    "planar_jacobian",
    "planar_objective",
    "planar_residual",
]

POSITION = TargetKind(
    "position", "planar", 2, (2,), (2,), max_iter=200, stall_window=0, probe_iter=0
)


@kernel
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


@kernel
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


@kernel
def planar_objective(q: FloatArray, args: tuple[FloatArray, FloatArray], g: FloatArray) -> float:
    """d(q) = 1/2 ||F(q) - p||^2 [m^2], gradient J' (F - p) [m^2/rad] into g; O(n), n sin/cos.

    args = (lengths (n,), target p (2,)). With P_i the position of joint i and r = F - p,
    column i of J is (F - P_i) turned by +90 degrees, so g_i = (F - P_i) x r (2-D cross).
    """
    lengths, target = args
    n = q.shape[0]
    prefix_y = np.empty(n)
    phi = 0.0
    x = 0.0
    y = 0.0
    for i in range(n):
        g[i] = x
        prefix_y[i] = y
        phi += q[i]
        x += lengths[i] * np.cos(phi)
        y += lengths[i] * np.sin(phi)
    rx = x - target[0]
    ry = y - target[1]
    tip_cross_r = x * ry - y * rx
    for i in range(n):
        g[i] = tip_cross_r - (g[i] * ry - prefix_y[i] * rx)
    return 0.5 * (rx * rx + ry * ry)


@kernel
def planar_residual(
    q: FloatArray, args: tuple[FloatArray, FloatArray], r: FloatArray, jac: FloatArray
) -> None:
    """r = F(q) - p (2,) [m] and its Jacobian (2, n) [m/rad]; args = (lengths, target)."""
    lengths, target = args
    planar_jacobian(lengths, q, jac)
    # The first column is the whole tip turned by +90 degrees: F = (J[1, 0], -J[0, 0]).
    r[0] = jac[1, 0] - target[0]
    r[1] = -jac[0, 0] - target[1]


@kernel
def planar_errors(r: FloatArray, args: tuple[FloatArray, FloatArray]) -> tuple[float, float]:
    """(||r|| = ||F(q) - p|| [m], 0) from the residual: a planar target has no orientation."""
    return np.sqrt(r[0] * r[0] + r[1] * r[1]), 0.0


@kernel
def planar_min_error(lengths: FloatArray, target: FloatArray) -> float:
    """Distance [m] from the target to the limit-free workspace annulus [min_reach, reach].

    A lower bound on any reachable position error (0 inside); joint limits can only raise it.
    """
    reach = 0.0
    longest = 0.0
    for i in range(lengths.shape[0]):
        reach += lengths[i]
        longest = max(longest, lengths[i])
    dist = np.sqrt(target[0] * target[0] + target[1] * target[1])
    return max(0.0, dist - reach, (2.0 * longest - reach) - dist)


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
        self._no_wrap = np.zeros(n, dtype=np.bool_)
        self._box = start_box(lo, hi)
        frozen: tuple[np.ndarray, ...] = (self._no_wrap, *self._box)
        for arr in frozen:
            arr.setflags(write=False)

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

    # --- the solver protocol (kinopt.models.protocol.KinematicModel) ----------------------
    @property
    def wrap(self) -> np.ndarray:
        """(n,) bool, all False: relative angles are returned as the solver leaves them."""
        return self._no_wrap

    def default_start(self) -> FloatArray:
        """(n,) zeros, clipped into the limits."""
        return np.clip(np.zeros(self.n), self._lower, self._upper)

    def sample_box(self) -> tuple[FloatArray, FloatArray]:
        """(lo, hi): the limits intersected with [-pi, pi] (the limits where that is empty)."""
        return self._box

    def random_configuration(self, rng: np.random.Generator) -> FloatArray:
        """(n,) uniform in :meth:`sample_box`."""
        return rng.uniform(*self._box)

    def target_kind(self, orientation: str | None = None) -> TargetKind:
        """A planar arm has one target kind: a (2,) tip position (orientation is ignored)."""
        return POSITION

    def ik_data(self, kind: TargetKind, orientation_weight: float) -> tuple[FloatArray]:
        """(lengths,): what the planar kernels take."""
        return (self._lengths,)

    def as_kernel_targets(self, targets: Any, kind: TargetKind) -> FloatArray:
        """(N, 2) float64 positions from (N, 2) targets (shape checked here)."""
        return as_target_array(targets, (2,), "(N, 2) positions")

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
