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
from numba import uint64

from kinopt._jit import kernel
from kinopt._validate import FloatArray, as_target_array, as_vector
from kinopt.errors import KinoptError
from kinopt.models.protocol import TargetKind, start_box
from kinopt.pose import rodrigues

__all__ = [
    "JOINT_PRISMATIC",
    "JOINT_REVOLUTE",
    "LANES",
    "SerialChain",
    "frame_point",
    "lane_at",
    "lane_point",
    "serial_fk",
    "serial_fk_jacobian",
    "serial_frames",
    "serial_frames_lanes",
    "sincos",
]

POSE = TargetKind("pose", "chain", 6, (4, 4), (4, 4), max_iter=30, stall_window=6, probe_iter=3)
POSITION = TargetKind(
    "position", "chain", 3, (3,), (4, 4), max_iter=30, stall_window=6, probe_iter=3
)

JOINT_REVOLUTE = 0
JOINT_PRISMATIC = 1
#: Configurations whose frames :func:`serial_frames_lanes` computes together (one a SIMD lane).
LANES = 16


@kernel(inline="always")
def _compose(
    r00: float,
    r01: float,
    r02: float,
    r10: float,
    r11: float,
    r12: float,
    r20: float,
    r21: float,
    r22: float,
    px: float,
    py: float,
    pz: float,
    t: FloatArray,
) -> tuple[float, float, float, float, float, float, float, float, float, float, float, float]:
    """(R, p) * F for F a frame row (R_F row-major, p_F), in scalars."""
    return (
        r00 * t[0] + r01 * t[3] + r02 * t[6],
        r00 * t[1] + r01 * t[4] + r02 * t[7],
        r00 * t[2] + r01 * t[5] + r02 * t[8],
        r10 * t[0] + r11 * t[3] + r12 * t[6],
        r10 * t[1] + r11 * t[4] + r12 * t[7],
        r10 * t[2] + r11 * t[5] + r12 * t[8],
        r20 * t[0] + r21 * t[3] + r22 * t[6],
        r20 * t[1] + r21 * t[4] + r22 * t[7],
        r20 * t[2] + r21 * t[5] + r22 * t[8],
        px + r00 * t[9] + r01 * t[10] + r02 * t[11],
        py + r10 * t[9] + r11 * t[10] + r12 * t[11],
        pz + r20 * t[9] + r21 * t[10] + r22 * t[11],
    )


@kernel
def serial_fk_jacobian(
    frames: FloatArray,
    types: np.ndarray,
    q: FloatArray,
    pose: FloatArray,
    jac: FloatArray,
    with_jacobian: bool,
) -> None:
    """Tip pose (4, 4) into ``pose`` and, if with_jacobian, the 6 x n Jacobian into ``jac``.

    frames: (n + 1, 12) the chain's z-aligned fixed transforms (:attr:`SerialChain.fk_data`),
    row k = (R_k row-major (9), p_k (3)), the last row the tip: joint k turns about (or slides
    along) the z axis of frame k, so T(q) = F_1 M_z(q_1) ... F_n M_z(q_n) F_tip.
    types: (n,) JOINT_*; q: (n,).
    The rotation and position are kept in scalars and no array is allocated; a turn about z
    changes two columns of R (12 flops), and the joint axis in the base frame is R's third
    column. While walking the chain, column k of ``jac`` holds joint k's origin (rows 0-2)
    and axis (rows 3-5); the linear rows are completed once the tip position is known.
    """
    n = q.shape[0]
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0
    px, py, pz = 0.0, 0.0, 0.0
    for k in range(n + 1):
        r00, r01, r02, r10, r11, r12, r20, r21, r22, px, py, pz = _compose(
            r00, r01, r02, r10, r11, r12, r20, r21, r22, px, py, pz, frames[k]
        )
        if k == n:
            break
        if with_jacobian:
            jac[0, k] = px
            jac[1, k] = py
            jac[2, k] = pz
            jac[3, k] = r02
            jac[4, k] = r12
            jac[5, k] = r22
        if types[k] == JOINT_PRISMATIC:
            px += r02 * q[k]
            py += r12 * q[k]
            pz += r22 * q[k]
            continue
        # R <- R * Rz(q_k): only the first two columns change.
        c = np.cos(q[k])
        s = np.sin(q[k])
        r00, r01 = c * r00 + s * r01, c * r01 - s * r00
        r10, r11 = c * r10 + s * r11, c * r11 - s * r10
        r20, r21 = c * r20 + s * r21, c * r21 - s * r20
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


@kernel
def serial_frames(frames: FloatArray, types: np.ndarray, q: FloatArray, out: FloatArray) -> None:
    """Every joint frame after its motion, into ``out`` (n, 12) (R row-major, p): row k is
    F_1 M_z(q_1) ... F_k M_z(q_k) in the z-aligned form of :func:`serial_fk_jacobian` (its z
    axis is joint k's axis, its origin on that axis)."""
    n = q.shape[0]
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0
    px, py, pz = 0.0, 0.0, 0.0
    for k in range(n):
        r00, r01, r02, r10, r11, r12, r20, r21, r22, px, py, pz = _compose(
            r00, r01, r02, r10, r11, r12, r20, r21, r22, px, py, pz, frames[k]
        )
        if types[k] == JOINT_PRISMATIC:
            px += r02 * q[k]
            py += r12 * q[k]
            pz += r22 * q[k]
        else:
            c = np.cos(q[k])
            s = np.sin(q[k])
            r00, r01 = c * r00 + s * r01, c * r01 - s * r00
            r10, r11 = c * r10 + s * r11, c * r11 - s * r10
            r20, r21 = c * r20 + s * r21, c * r21 - s * r20
        o = out[k]
        o[0], o[1], o[2], o[3], o[4], o[5], o[6], o[7], o[8] = (
            r00,
            r01,
            r02,
            r10,
            r11,
            r12,
            r20,
            r21,
            r22,
        )
        o[9], o[10], o[11] = px, py, pz


# Cody-Waite's pi/2 in three parts (the first two with trailing zero bits, so that q times
# them is exact for |q| < 2^20), 2/pi, and 1.5 * 2^52 (adding and subtracting it rounds a
# float below 2^51 to the nearest integer).
_PIO2_1 = 1.57079632673412561417e00
_PIO2_2 = 6.07710050650619224932e-11
_PIO2_3 = 2.02226624879595063154e-21
_TWO_OVER_PI = 0.63661977236758134308
_ROUND = 6755399441055744.0
_SINCOS_REDUCED = 1.0e5  # [rad] up to which one reduction keeps q far below 2^20


@kernel(inline="always")
def sincos(x: float) -> tuple[float, float]:
    """(sin x, cos x) without a call (so that a loop over it keeps its values in
    registers): x = q pi/2 + r with q = round(2x / pi) and |r| <= pi/4 (Cody-Waite
    reduction), sin r and cos r by their Taylor polynomials to r^15 and r^16 (the next
    terms below 1.3e-17 there), the pair turned by q quarter turns. Within 2.3e-16 of
    NumPy's for |x| <= 1e5 [rad]; beyond, whole turns are taken off first by the same
    constants (within 1e-14 to |x| = 6e6, where x itself is resolved to 1e-9 rad; tested)."""
    if abs(x) > _SINCOS_REDUCED:
        turns = (x * (0.25 * _TWO_OVER_PI) + _ROUND) - _ROUND
        x = ((x - turns * (4.0 * _PIO2_1)) - turns * (4.0 * _PIO2_2)) - turns * (4.0 * _PIO2_3)
    q = (x * _TWO_OVER_PI + _ROUND) - _ROUND
    r = ((x - q * _PIO2_1) - q * _PIO2_2) - q * _PIO2_3
    r2 = r * r
    s = r * (1.0 + r2 * (-1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040 + r2 * (
        1.0 / 362880 + r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800 + r2 * (
            -1.0 / 1307674368000))))))))  # fmt: skip
    c = 1.0 + r2 * (-0.5 + r2 * (1.0 / 24 + r2 * (-1.0 / 720 + r2 * (1.0 / 40320 + r2 * (
        -1.0 / 3628800 + r2 * (1.0 / 479001600 + r2 * (-1.0 / 87178291200 + r2 * (
            1.0 / 20922789888000))))))))  # fmt: skip
    quarter = q - 4.0 * ((q * 0.25 + _ROUND) - _ROUND)  # q mod 4, in -2 .. 2
    if quarter == 1.0:
        return c, -s
    if quarter == -1.0:
        return -c, s
    if quarter == 0.0:
        return s, c
    return -s, -c


@kernel(inline="always")
def lane_at(k: int, e: int, j: int) -> Any:
    """The index (12 k + e) LANES + j of element e (row-major 3x3 rotation, then origin) of
    joint k's frame in lane j, in :func:`serial_frames_lanes`' flat layout. Unsigned: Numba
    then adds no wrap for a negative index, so that LLVM sees an address affine in j, one
    base pointer and constant distances, and runs the loops over the lanes in SIMD (with the
    signed index's wrap, or a (n, 12, lanes) array's runtime strides, they stayed scalar)."""
    return uint64((k * 12 + e) * LANES + j)


@kernel
def serial_frames_lanes(frames: FloatArray, types: np.ndarray, qs: FloatArray,
                        out: FloatArray) -> None:  # fmt: skip
    """:func:`serial_frames` of every row of qs (L, n), L <= LANES, into the flat ``out``
    (n * 12 * LANES,) at :func:`lane_at` (lane j: row j of qs; lanes from L on untouched):
    joint by joint, each step a loop over the lanes (the frame composed, then the joint's
    motion applied in place) with :func:`sincos`."""
    lanes, n = qs.shape
    for k in range(n):
        t = frames[k]
        t0, t1, t2, t3, t4, t5 = t[0], t[1], t[2], t[3], t[4], t[5]
        t6, t7, t8, t9, t10, t11 = t[6], t[7], t[8], t[9], t[10], t[11]
        if k == 0:
            for e in range(12):
                v = t[e]
                for j in range(lanes):
                    out[lane_at(0, e, j)] = v
        else:
            for j in range(lanes):
                r00, r01, r02 = (out[lane_at(k - 1, 0, j)], out[lane_at(k - 1, 1, j)],
                                 out[lane_at(k - 1, 2, j)])
                r10, r11, r12 = (out[lane_at(k - 1, 3, j)], out[lane_at(k - 1, 4, j)],
                                 out[lane_at(k - 1, 5, j)])
                r20, r21, r22 = (out[lane_at(k - 1, 6, j)], out[lane_at(k - 1, 7, j)],
                                 out[lane_at(k - 1, 8, j)])
                out[lane_at(k, 0, j)] = r00 * t0 + r01 * t3 + r02 * t6
                out[lane_at(k, 1, j)] = r00 * t1 + r01 * t4 + r02 * t7
                out[lane_at(k, 2, j)] = r00 * t2 + r01 * t5 + r02 * t8
                out[lane_at(k, 3, j)] = r10 * t0 + r11 * t3 + r12 * t6
                out[lane_at(k, 4, j)] = r10 * t1 + r11 * t4 + r12 * t7
                out[lane_at(k, 5, j)] = r10 * t2 + r11 * t5 + r12 * t8
                out[lane_at(k, 6, j)] = r20 * t0 + r21 * t3 + r22 * t6
                out[lane_at(k, 7, j)] = r20 * t1 + r21 * t4 + r22 * t7
                out[lane_at(k, 8, j)] = r20 * t2 + r21 * t5 + r22 * t8
                out[lane_at(k, 9, j)] = (out[lane_at(k - 1, 9, j)] + r00 * t9 + r01 * t10
                                          + r02 * t11)
                out[lane_at(k, 10, j)] = (out[lane_at(k - 1, 10, j)] + r10 * t9 + r11 * t10
                                          + r12 * t11)
                out[lane_at(k, 11, j)] = (out[lane_at(k - 1, 11, j)] + r20 * t9 + r21 * t10
                                          + r22 * t11)
        if types[k] == JOINT_PRISMATIC:  # (moved along the frame's z axis)
            for j in range(lanes):
                q = qs[uint64(j), uint64(k)]
                for r in range(3):
                    out[lane_at(k, 9 + r, j)] += out[lane_at(k, 3 * r + 2, j)] * q
            continue
        for j in range(lanes):  # (turned about it: R <- R Rz(q), columns 0 and 1)
            s, c = sincos(qs[uint64(j), uint64(k)])
            for r in range(0, 9, 3):
                a0, a1 = out[lane_at(k, r, j)], out[lane_at(k, r + 1, j)]
                out[lane_at(k, r, j)] = c * a0 + s * a1
                out[lane_at(k, r + 1, j)] = c * a1 - s * a0


@kernel(inline="always")
def lane_point(frames: FloatArray, k: int, j: int, p0: float, p1: float,
               p2: float) -> tuple[float, float, float]:  # fmt: skip
    """The world coordinates of the point p fixed to joint frame k in lane j of
    :func:`serial_frames_lanes`' frames (k = -1: the base frame, the point as it is)."""
    if k < 0:
        return p0, p1, p2
    return (frames[lane_at(k, 9, j)] + frames[lane_at(k, 0, j)] * p0
            + frames[lane_at(k, 1, j)] * p1 + frames[lane_at(k, 2, j)] * p2,
            frames[lane_at(k, 10, j)] + frames[lane_at(k, 3, j)] * p0
            + frames[lane_at(k, 4, j)] * p1 + frames[lane_at(k, 5, j)] * p2,
            frames[lane_at(k, 11, j)] + frames[lane_at(k, 6, j)] * p0
            + frames[lane_at(k, 7, j)] * p1 + frames[lane_at(k, 8, j)] * p2)  # fmt: skip


@kernel(inline="always")
def frame_point(frames: FloatArray, k: int, local: FloatArray) -> tuple[float, float, float]:
    """The world coordinates of a point ``local`` (3,) fixed to joint frame k of
    :func:`serial_frames`' ``frames`` (k = -1: the base frame, the point as it is)."""
    if k < 0:
        return local[0], local[1], local[2]
    f = frames[k]
    return (
        f[9] + f[0] * local[0] + f[1] * local[1] + f[2] * local[2],
        f[10] + f[3] * local[0] + f[4] * local[1] + f[5] * local[2],
        f[11] + f[6] * local[0] + f[7] * local[1] + f[8] * local[2],
    )


@kernel
def serial_fk(frames: FloatArray, types: np.ndarray, q: FloatArray, pose: FloatArray) -> None:
    """Tip pose (4, 4) into ``pose`` (see :func:`serial_fk_jacobian`)."""
    serial_fk_jacobian(frames, types, q, pose, np.empty((6, 0)), False)


def z_aligned_frames(origins: FloatArray, axes: FloatArray, tip: FloatArray) -> FloatArray:
    """Re-express a chain so that every joint moves about / along its frame's z axis.

    With A_k a rotation taking e_z to axis a_k, Rot(a_k, q) = A_k Rz(q) A_k^T, so
    O_1 M_1 O_2 M_2 ... O_n M_n T_tip = F_1 Rz(q_1) F_2 ... F_n Rz(q_n) F_tip with
    F_k = A_{k-1}^T O_k A_k (A_0 = I) and F_tip = A_n^T T_tip. For the common axes (+-x,
    +-y, +-z) A_k is a signed permutation, so F_k is exact. Returns the (n + 1, 12) rows
    (R row-major, p) of F_1 .. F_n, F_tip.
    """
    n = axes.shape[0]
    frames = []
    prev = np.eye(4)
    for k in range(n):
        a = np.eye(4)
        a[:3, :3] = z_to(axes[k])
        frames.append(prev.T @ origins[k] @ a)
        prev = a
    frames.append(prev.T @ tip)
    return np.ascontiguousarray([np.concatenate([f[:3, :3].ravel(), f[:3, 3]]) for f in frames])


def z_to(axis: FloatArray) -> FloatArray:
    """A rotation matrix whose third column is the unit ``axis`` (exact for +-e_i)."""
    exact = {
        (0, 0, 1): ((1, 0, 0), (0, 1, 0)),
        (0, 0, -1): ((1, 0, 0), (0, -1, 0)),
        (1, 0, 0): ((0, 1, 0), (0, 0, 1)),
        (-1, 0, 0): ((0, 0, 1), (0, 1, 0)),
        (0, 1, 0): ((0, 0, 1), (1, 0, 0)),
        (0, -1, 0): ((1, 0, 0), (0, 0, 1)),
    }
    key = tuple(int(v) for v in np.round(axis))
    if key in exact and np.abs(axis - np.array(key)).max() == 0.0:
        u, v = (np.array(c, dtype=np.float64) for c in exact[key])
    else:
        helper = np.eye(3)[int(np.argmin(np.abs(axis)))]
        cross = np.cross(helper, axis)
        u = np.asarray(cross / np.linalg.norm(cross), dtype=np.float64)
        v = np.asarray(np.cross(axis, u), dtype=np.float64)
    return np.column_stack([u, v, axis])


@kernel
def rigid_defect(t: FloatArray) -> float:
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


def checked_transform(t: Any, name: str) -> FloatArray:
    arr = np.ascontiguousarray(t, dtype=np.float64)
    if arr.shape != (4, 4):
        raise KinoptError(f"{name} must be a finite 4x4 homogeneous transform, got {arr.shape}")
    if rigid_defect(arr) > 1e-9:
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
            checked_transform(o[i], f"origins[{i}]")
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
        self._tip = np.eye(4) if tip is None else checked_transform(tip, "tip")
        self._frames = z_aligned_frames(self._origins, self._axes, self._tip)
        self._lower, self._upper = lo, hi
        self._names = (
            tuple(joint_names) if joint_names is not None else tuple(f"joint{i}" for i in range(n))
        )
        if len(self._names) != n:
            raise KinoptError(f"joint_names must have {n} entries, got {len(self._names)}")
        self.base_link = base_link
        self.tip_link = tip_link
        # The URDF file the chain was read from (None otherwise): its collision geometry
        # is what kinopt.collision.ChainBodies.for_chain uses.
        self.urdf: Path | None = None
        self._continuous = np.array(
            [
                k != "prismatic" and not (np.isfinite(lo) or np.isfinite(hi))
                for k, lo, hi in zip(self._kinds, self._lower, self._upper, strict=True)
            ],
            dtype=np.bool_,
        )
        self._box = start_box(lo, hi)
        for arr in (
            *self._box,
            self._continuous,
            self._origins,
            self._axes,
            self._types,
            self._tip,
            self._frames,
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
        """(origins, axes, types, tip): the chain as loaded (joint origins, axes in their
        frames); the compiled kernels take :attr:`fk_data`."""
        return self._origins, self._axes, self._types, self._tip

    @property
    def fk_data(self) -> tuple[FloatArray, np.ndarray]:
        """(frames (n + 1, 12), types): the z-aligned form the compiled FK takes (see
        :func:`z_aligned_frames`)."""
        return self._frames, self._types

    # --- kinematics ---------------------------------------------------------------------
    def check_q(self, q: Any, name: str = "q") -> FloatArray:
        """Return ``q`` as a finite (n,) float array, or raise KinoptError naming ``name``."""
        return as_vector(q, name, self.n)

    def fk(self, q: Any) -> FloatArray:
        """(4, 4) pose of the tip in the base frame for q: (n,) [rad or m]."""
        pose = np.empty((4, 4))
        serial_fk(*self.fk_data, self.check_q(q), pose)
        return pose

    def jacobian(self, q: Any) -> FloatArray:
        """(6, n) geometric Jacobian in the base frame; rows 0-2 linear [m/rad], 3-5 angular."""
        pose = np.empty((4, 4))
        jac = np.empty((6, self.n))
        serial_fk_jacobian(*self.fk_data, self.check_q(q), pose, jac, True)
        return jac

    def joint_frames(self, q: Any) -> FloatArray:
        """(n, 4, 4) each joint's frame after its motion, in the base frame (URDF
        convention: O_1 M_1(q_1) ... O_k M_k(q_k)), with NumPy."""
        qv = self.check_q(q)
        out = np.empty((self.n, 4, 4))
        t = np.eye(4)
        for k in range(self.n):
            t = t @ self._origins[k] @ _motion(self._kinds[k], self._axes[k], qv[k])
            out[k] = t
        return out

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

    @property
    def ik_structure(self) -> Any:
        """Which subproblem decomposition solves this chain in closed form
        (:class:`kinopt.analytic.structure.IKStructure`: a spherical wrist or shoulder,
        three parallel axes, or none and why)."""
        from kinopt.analytic.structure import ik_structure

        return ik_structure(self)

    # --- the solver protocol (kinopt.models.protocol.KinematicModel) ----------------------
    @property
    def wrap(self) -> np.ndarray:
        """(n,) bool: the continuous joints, whose solutions are wrapped into [-pi, pi)."""
        return self._continuous

    def default_start(self) -> FloatArray:
        """(n,) the middle of the limits (0 for a joint without both limits)."""
        both = np.isfinite(self._lower) & np.isfinite(self._upper)
        mid = 0.5 * (np.where(both, self._lower, 0.0) + np.where(both, self._upper, 0.0))
        return np.clip(mid, self._lower, self._upper)

    def sample_box(self) -> tuple[FloatArray, FloatArray]:
        """(lo, hi): the limits intersected with [-pi, pi] (the limits where that is empty)."""
        return self._box

    def random_configuration(self, rng: np.random.Generator) -> FloatArray:
        """(n,) uniform in :meth:`sample_box` (the limits; [-pi, pi] for continuous joints)."""
        return rng.uniform(*self._box)

    def target_kind(self, orientation: str | None = "full") -> TargetKind:
        """ "full": a 4x4 pose (6 residual rows); None: a (3,) position (3 rows)."""
        if orientation == "full":
            return POSE
        if orientation is None:
            return POSITION
        raise KinoptError(f"orientation must be 'full' or None, got {orientation!r}")

    def ik_data(self, kind: TargetKind, orientation_weight: float) -> tuple[Any, ...]:
        """(frames, types, orientation weight [m/rad], residual rows m)."""
        return (*self.fk_data, float(orientation_weight), kind.m)

    def as_kernel_targets(self, targets: Any, kind: TargetKind) -> FloatArray:
        """(N, 4, 4) poses from (N, 4, 4) poses or, for a position target, (N, 3) points."""
        if kind.m == 6:
            return as_target_array(targets, (4, 4), "(N, 4, 4) poses")
        points = as_target_array(targets, (3,), "(N, 3) positions")
        poses = np.zeros((points.shape[0], 4, 4))
        poses[:, 0, 0] = poses[:, 1, 1] = poses[:, 2, 2] = poses[:, 3, 3] = 1.0
        poses[:, :3, 3] = points
        return poses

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
