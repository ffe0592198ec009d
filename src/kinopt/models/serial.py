r"""Spatial serial chains: revolute, continuous and prismatic joints; FK and geometric Jacobian.

Joint i has a fixed transform :math:`O_i` from the previous joint's frame (fixed joints before
it merged in), a unit axis :math:`a_i` in its own frame, and a motion
:math:`M_i(q_i) = \mathrm{Rot}(a_i, q_i)` (revolute) or :math:`\mathrm{Trans}(a_i q_i)`
(prismatic). The tip pose in the base frame is

.. math:: T(q) = O_1 M_1(q_1)\, O_2 M_2(q_2) \cdots O_n M_n(q_n)\, T_{tip}.

With :math:`z_i` the axis and :math:`p_i` the origin of joint i in the base frame, the
geometric Jacobian (6 x n, **linear rows first**) has columns
:math:`(z_i \times (p - p_i),\ z_i)` for a revolute joint and :math:`(z_i, 0)` for a
prismatic one, so that :math:`(\dot p, \omega) = J \dot q` with :math:`\omega` the angular
velocity in the base frame. Both cost O(n).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
from numba import njit

from kinopt._validate import FloatArray, as_vector
from kinopt.errors import KinoptError

__all__ = ["JOINT_PRISMATIC", "JOINT_REVOLUTE", "SerialChain", "serial_fk", "serial_fk_jacobian"]

JOINT_REVOLUTE = 0
JOINT_PRISMATIC = 1


@njit(cache=True)
def rodrigues(
    x: float, y: float, z: float, angle: float
) -> tuple[float, float, float, float, float, float, float, float, float]:
    """Entries (row-major) of the rotation by ``angle`` about the unit axis (x, y, z)."""
    c = np.cos(angle)
    s = np.sin(angle)
    v = 1.0 - c
    return (
        c + x * x * v,
        x * y * v - z * s,
        x * z * v + y * s,
        y * x * v + z * s,
        c + y * y * v,
        y * z * v - x * s,
        z * x * v - y * s,
        z * y * v + x * s,
        c + z * z * v,
    )


@njit(cache=True)
def serial_fk_jacobian(
    origins: FloatArray,
    axes: FloatArray,
    types: np.ndarray,
    tip: FloatArray,
    q: FloatArray,
    pose: FloatArray,
    jac: FloatArray,
    with_jacobian: bool,
) -> None:
    """Tip pose (4, 4) into ``pose`` and, if with_jacobian, the 6 x n Jacobian into ``jac``.

    origins: (n, 4, 4); axes: (n, 3) unit; types: (n,) JOINT_*; tip: (4, 4); q: (n,).
    The rotation and position are kept in scalars and no array is allocated: while walking
    the chain, column k of ``jac`` holds joint k's origin (rows 0-2) and axis (rows 3-5) in
    the base frame; the linear rows are completed once the tip position is known.
    """
    n = q.shape[0]
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0
    px, py, pz = 0.0, 0.0, 0.0
    for k in range(n + 1):
        t = origins[k] if k < n else tip
        # (R, p) <- (R, p) * T
        px += r00 * t[0, 3] + r01 * t[1, 3] + r02 * t[2, 3]
        py += r10 * t[0, 3] + r11 * t[1, 3] + r12 * t[2, 3]
        pz += r20 * t[0, 3] + r21 * t[1, 3] + r22 * t[2, 3]
        a00 = r00 * t[0, 0] + r01 * t[1, 0] + r02 * t[2, 0]
        a01 = r00 * t[0, 1] + r01 * t[1, 1] + r02 * t[2, 1]
        a02 = r00 * t[0, 2] + r01 * t[1, 2] + r02 * t[2, 2]
        a10 = r10 * t[0, 0] + r11 * t[1, 0] + r12 * t[2, 0]
        a11 = r10 * t[0, 1] + r11 * t[1, 1] + r12 * t[2, 1]
        a12 = r10 * t[0, 2] + r11 * t[1, 2] + r12 * t[2, 2]
        a20 = r20 * t[0, 0] + r21 * t[1, 0] + r22 * t[2, 0]
        a21 = r20 * t[0, 1] + r21 * t[1, 1] + r22 * t[2, 1]
        a22 = r20 * t[0, 2] + r21 * t[1, 2] + r22 * t[2, 2]
        r00, r01, r02, r10, r11, r12, r20, r21, r22 = a00, a01, a02, a10, a11, a12, a20, a21, a22
        if k == n:
            break
        x, y, z = axes[k, 0], axes[k, 1], axes[k, 2]
        zx = r00 * x + r01 * y + r02 * z
        zy = r10 * x + r11 * y + r12 * z
        zz = r20 * x + r21 * y + r22 * z
        if with_jacobian:
            jac[0, k] = px
            jac[1, k] = py
            jac[2, k] = pz
            jac[3, k] = zx
            jac[4, k] = zy
            jac[5, k] = zz
        if types[k] == JOINT_PRISMATIC:
            px += zx * q[k]
            py += zy * q[k]
            pz += zz * q[k]
            continue
        # R <- R * Rot(axis, q_k)
        m00, m01, m02, m10, m11, m12, m20, m21, m22 = rodrigues(x, y, z, q[k])
        a00 = r00 * m00 + r01 * m10 + r02 * m20
        a01 = r00 * m01 + r01 * m11 + r02 * m21
        a02 = r00 * m02 + r01 * m12 + r02 * m22
        a10 = r10 * m00 + r11 * m10 + r12 * m20
        a11 = r10 * m01 + r11 * m11 + r12 * m21
        a12 = r10 * m02 + r11 * m12 + r12 * m22
        a20 = r20 * m00 + r21 * m10 + r22 * m20
        a21 = r20 * m01 + r21 * m11 + r22 * m21
        a22 = r20 * m02 + r21 * m12 + r22 * m22
        r00, r01, r02, r10, r11, r12, r20, r21, r22 = a00, a01, a02, a10, a11, a12, a20, a21, a22
    pose[0, 0], pose[0, 1], pose[0, 2], pose[0, 3] = r00, r01, r02, px
    pose[1, 0], pose[1, 1], pose[1, 2], pose[1, 3] = r10, r11, r12, py
    pose[2, 0], pose[2, 1], pose[2, 2], pose[2, 3] = r20, r21, r22, pz
    pose[3, 0], pose[3, 1], pose[3, 2], pose[3, 3] = 0.0, 0.0, 0.0, 1.0
    if with_jacobian:
        for k in range(n):
            if types[k] == JOINT_PRISMATIC:
                jac[0, k] = jac[3, k]
                jac[1, k] = jac[4, k]
                jac[2, k] = jac[5, k]
                jac[3, k] = 0.0
                jac[4, k] = 0.0
                jac[5, k] = 0.0
            else:
                dx = px - jac[0, k]
                dy = py - jac[1, k]
                dz = pz - jac[2, k]
                jac[0, k] = jac[4, k] * dz - jac[5, k] * dy
                jac[1, k] = jac[5, k] * dx - jac[3, k] * dz
                jac[2, k] = jac[3, k] * dy - jac[4, k] * dx


@njit(cache=True)
def serial_fk(
    origins: FloatArray,
    axes: FloatArray,
    types: np.ndarray,
    tip: FloatArray,
    q: FloatArray,
    pose: FloatArray,
) -> None:
    """Tip pose (4, 4) into ``pose`` (see :func:`serial_fk_jacobian`)."""
    serial_fk_jacobian(origins, axes, types, tip, q, pose, np.empty((6, 0)), False)


@njit(cache=True)
def _rigid_defect(t: FloatArray) -> float:
    """max |R R' - I|, |last row - (0 0 0 1)| of a 4x4 matrix; inf if non-finite or det <= 0."""
    for i in range(4):
        for j in range(4):
            if not np.isfinite(t[i, j]):
                return np.inf
    worst = abs(t[3, 3] - 1.0)
    for i in range(3):
        worst = max(worst, abs(t[3, i]))
        for j in range(3):
            d = t[i, 0] * t[j, 0] + t[i, 1] * t[j, 1] + t[i, 2] * t[j, 2]
            worst = max(worst, abs(d - (1.0 if i == j else 0.0)))
    det = (
        t[0, 0] * (t[1, 1] * t[2, 2] - t[1, 2] * t[2, 1])
        - t[0, 1] * (t[1, 0] * t[2, 2] - t[1, 2] * t[2, 0])
        + t[0, 2] * (t[1, 0] * t[2, 1] - t[1, 1] * t[2, 0])
    )
    return worst if det > 0.0 else np.inf


def _checked_transform(t: Any, name: str) -> FloatArray:
    arr = np.ascontiguousarray(t, dtype=np.float64)
    if arr.shape != (4, 4):
        raise KinoptError(f"{name} must be a finite 4x4 homogeneous transform, got {arr.shape}")
    if _rigid_defect(arr) > 1e-9:
        what = "rigid transform" if np.isfinite(arr).all() else "finite 4x4 homogeneous transform"
        raise KinoptError(
            f"{name} must be a {what}: orthonormal rotation (det +1), last row 0 0 0 1"
        )
    return arr


@dataclass(frozen=True)
class _Joint:
    name: str
    kind: Literal["revolute", "continuous", "prismatic"]
    origin: FloatArray
    axis: FloatArray
    lower: float
    upper: float


class SerialChain:
    """A serial chain of revolute, continuous and prismatic joints.

    Build one with :meth:`from_urdf` or :meth:`from_dh`, or directly from per-joint data.

    Args:
        origins: (n, 4, 4) fixed transform before each joint [m].
        axes: (n, 3) joint axes in the joint frames (normalized here).
        kinds: n of "revolute", "continuous", "prismatic".
        lower, upper: (n,) limits [rad or m]; +-inf for continuous joints.
        tip: (4, 4) fixed transform from the last joint to the tip (default identity).
        joint_names: n names (default "joint0", ...).
        base_link, tip_link: names of the frames the chain runs between.

    Example:
        >>> import numpy as np
        >>> chain = SerialChain.from_dh([[1.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0]])
        >>> np.round(chain.fk([0.0, np.pi / 2])[:3, 3], 12)
        array([1., 1., 0.])
    """

    def __init__(
        self,
        origins: Any,
        axes: Any,
        kinds: list[str] | tuple[str, ...],
        *,
        lower: Any = None,
        upper: Any = None,
        tip: Any = None,
        joint_names: list[str] | None = None,
        base_link: str = "base",
        tip_link: str = "tip",
    ) -> None:
        o = np.asarray(origins, dtype=np.float64)
        n = len(kinds)
        if o.shape != (n, 4, 4):
            raise KinoptError(f"origins must have shape ({n}, 4, 4), got {o.shape}")
        for i in range(n):
            _checked_transform(o[i], f"origins[{i}]")
        ax = np.asarray(axes, dtype=np.float64)
        if ax.shape != (n, 3) or not np.isfinite(ax).all():
            raise KinoptError(f"axes must be finite with shape ({n}, 3), got {ax.shape}")
        norms = np.linalg.norm(ax, axis=1)
        if n and (norms < 1e-12).any():
            raise KinoptError(f"axes must be non-zero; joint {int(np.argmin(norms))} has axis 0")
        bad = [k for k in kinds if k not in ("revolute", "continuous", "prismatic")]
        if bad:
            raise KinoptError(
                f"joint kinds must be revolute, continuous or prismatic, got {bad[0]!r}"
            )
        lo = np.full(n, -np.inf) if lower is None else np.array(lower, dtype=np.float64)
        hi = np.full(n, np.inf) if upper is None else np.array(upper, dtype=np.float64)
        if lo.shape != (n,) or hi.shape != (n,) or np.isnan(lo).any() or np.isnan(hi).any():
            raise KinoptError(f"lower and upper must have shape ({n},) without NaN")
        for i, k in enumerate(kinds):
            if k == "continuous":
                lo[i], hi[i] = -np.inf, np.inf
        inverted = np.flatnonzero(lo > hi)
        if inverted.size:
            i = int(inverted[0])
            raise KinoptError(f"lower must be <= upper; joint {i} has [{lo[i]}, {hi[i]}]")
        self._origins = np.ascontiguousarray(o)
        self._axes = np.ascontiguousarray(ax / norms[:, None]) if n else ax.reshape(0, 3)
        self._kinds = tuple(kinds)
        self._types = np.array(
            [JOINT_PRISMATIC if k == "prismatic" else JOINT_REVOLUTE for k in kinds], dtype=np.int64
        )
        self._tip = np.eye(4) if tip is None else _checked_transform(tip, "tip")
        self._lower, self._upper = lo, hi
        self._names = (
            tuple(joint_names) if joint_names is not None else tuple(f"joint{i}" for i in range(n))
        )
        if len(self._names) != n:
            raise KinoptError(f"joint_names must have {n} entries, got {len(self._names)}")
        self.base_link = base_link
        self.tip_link = tip_link
        self._continuous = np.array(
            [
                k != "prismatic" and not (np.isfinite(lo) or np.isfinite(hi))
                for k, lo, hi in zip(self._kinds, self._lower, self._upper, strict=True)
            ],
            dtype=np.bool_,
        )
        for arr in (
            self._continuous,
            self._origins,
            self._axes,
            self._types,
            self._tip,
            self._lower,
            self._upper,
        ):
            arr.setflags(write=False)

    # --- construction -------------------------------------------------------------------
    @classmethod
    def from_urdf(cls, source: str | Path, *, base_link: str, tip_link: str) -> SerialChain:
        """Load the chain from ``base_link`` to ``tip_link`` of a URDF (file path or XML text).

        Fixed joints are merged into their neighbours' transforms. The chain is the path from
        tip_link up to base_link in the URDF tree, so an arm inside a humanoid or a mobile
        manipulator is selected by its link names. Mimic joints on the path are refused.
        """
        from kinopt.models.urdf import chain_from_urdf

        return chain_from_urdf(cls, source, base_link=base_link, tip_link=tip_link)

    @classmethod
    def from_dh(
        cls,
        table: Any,
        *,
        convention: Literal["standard", "modified"] = "standard",
        joint_types: str | None = None,
        lower: Any = None,
        upper: Any = None,
    ) -> SerialChain:
        """Build a chain from a Denavit-Hartenberg table, one row (a, alpha, d, theta) per joint.

        standard (Denavit-Hartenberg): T_i = Rz(theta_i + q) Tz(d_i) Tx(a_i) Rx(alpha_i);
        modified (Craig): T_i = Rx(alpha_i) Tx(a_i) Rz(theta_i + q) Tz(d_i), with a_i, alpha_i
        the previous link's (row i). For a prismatic joint ("P" in joint_types, e.g. "RRPRRR")
        q adds to d_i instead. Lengths [m], angles [rad].
        """
        rows = np.asarray(table, dtype=np.float64)
        if rows.ndim != 2 or rows.shape[1] != 4 or not np.isfinite(rows).all():
            raise KinoptError(
                "DH table must be finite with shape (n, 4), rows (a, alpha, d, theta); "
                f"got {rows.shape}"
            )
        n = rows.shape[0]
        types = joint_types or "R" * n
        if len(types) != n or set(types) - {"R", "P"}:
            raise KinoptError(f"joint_types must be {n} letters R or P, got {joint_types!r}")
        if convention not in ("standard", "modified"):
            raise KinoptError(f"convention must be 'standard' or 'modified', got {convention!r}")
        origins = []
        post_prev = np.eye(4)
        for (a, alpha, d, theta), t in zip(rows, types, strict=True):
            if convention == "standard":
                pre = _rz(theta) @ (_tz(d) if t == "P" else np.eye(4))
                post = (np.eye(4) if t == "P" else _tz(d)) @ _tx(a) @ _rx(alpha)
            else:
                pre = _rx(alpha) @ _tx(a) @ _rz(theta) @ (_tz(d) if t == "P" else np.eye(4))
                post = np.eye(4) if t == "P" else _tz(d)
            origins.append(post_prev @ pre)
            post_prev = post
        kinds = ["prismatic" if t == "P" else "revolute" for t in types]
        return cls(
            np.array(origins).reshape(n, 4, 4),
            np.tile([0.0, 0.0, 1.0], (n, 1)),
            kinds,
            lower=lower,
            upper=upper,
            tip=post_prev,
        )

    # --- properties ---------------------------------------------------------------------
    @property
    def n(self) -> int:
        """Number of moving joints."""
        return len(self._kinds)

    @property
    def joint_names(self) -> tuple[str, ...]:
        """Names of the moving joints, base to tip (URDF order along the chain)."""
        return self._names

    @property
    def kinds(self) -> tuple[str, ...]:
        """ "revolute", "continuous" or "prismatic" per joint."""
        return self._kinds

    @property
    def lower(self) -> FloatArray:
        """(n,) lower limits [rad or m]; -inf where unlimited (continuous)."""
        return self._lower

    @property
    def upper(self) -> FloatArray:
        """(n,) upper limits [rad or m]; +inf where unlimited (continuous)."""
        return self._upper

    @property
    def continuous(self) -> np.ndarray:
        """(n,) bool: True for revolute joints without limits (they wrap); read-only."""
        return self._continuous

    @property
    def kernel_data(self) -> tuple[FloatArray, FloatArray, np.ndarray, FloatArray]:
        """(origins, axes, types, tip): the arrays the compiled kernels take."""
        return self._origins, self._axes, self._types, self._tip

    # --- kinematics ---------------------------------------------------------------------
    def check_q(self, q: Any, name: str = "q") -> FloatArray:
        """Return ``q`` as a finite (n,) float array, or raise KinoptError naming ``name``."""
        return as_vector(q, name, self.n)

    def fk(self, q: Any) -> FloatArray:
        """(4, 4) pose of the tip in the base frame for q: (n,) [rad or m]."""
        pose = np.empty((4, 4))
        serial_fk(self._origins, self._axes, self._types, self._tip, self.check_q(q), pose)
        return pose

    def jacobian(self, q: Any) -> FloatArray:
        """(6, n) geometric Jacobian in the base frame; rows 0-2 linear [m/rad], 3-5 angular."""
        pose = np.empty((4, 4))
        jac = np.empty((6, self.n))
        serial_fk_jacobian(
            self._origins, self._axes, self._types, self._tip, self.check_q(q), pose, jac, True
        )
        return jac

    def joint_positions(self, q: Any) -> FloatArray:
        """(n+2, 3) base origin, each joint's origin, and the tip position [m]."""
        qv = self.check_q(q)
        pts = [np.zeros(3)]
        t = np.eye(4)
        for k in range(self.n):
            t = t @ self._origins[k]
            pts.append(t[:3, 3].copy())
            t = t @ _motion(self._kinds[k], self._axes[k], qv[k])
        pts.append((t @ self._tip)[:3, 3])
        return np.array(pts)

    def random_configuration(self, rng: np.random.Generator) -> FloatArray:
        """Uniform q within the limits ([-pi, pi] for continuous joints)."""
        lo = np.where(np.isfinite(self._lower), self._lower, -np.pi)
        hi = np.where(np.isfinite(self._upper), self._upper, np.pi)
        return rng.uniform(lo, hi)

    def __repr__(self) -> str:
        return f"SerialChain({self.n} joints, {self.base_link!r} -> {self.tip_link!r})"


def _motion(kind: str, axis: FloatArray, q: float) -> FloatArray:
    t = np.eye(4)
    if kind == "prismatic":
        t[:3, 3] = axis * q
    else:
        t[:3, :3] = np.array(rodrigues(axis[0], axis[1], axis[2], q)).reshape(3, 3)
    return t


def _rz(t: float) -> FloatArray:
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def _rx(t: float) -> FloatArray:
    c, s = np.cos(t), np.sin(t)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def _tz(d: float) -> FloatArray:
    t = np.eye(4)
    t[2, 3] = d
    return t


def _tx(a: float) -> FloatArray:
    t = np.eye(4)
    t[0, 3] = a
    return t
