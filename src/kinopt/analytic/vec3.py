"""Small fixed-size linear algebra for the analytic kernels on tuples: a vector is a
3-tuple, a rotation a 9-tuple of its entries row by row (as :func:`kinopt.models.serial.
rodrigues` gives it), an angle a 3-tuple :math:`(\\theta, \\cos\\theta, \\sin\\theta)`.
Tuples live in registers, where a NumPy array inside a Numba kernel is a heap allocation
(tens of nanoseconds each, hundreds of them in one solve) and ``@`` on it a BLAS call.

An angle carries its cosine and sine because the subproblems find them algebraically (a
normalized pair, an angle sum) and every later rotation by the angle, the FK check of a
candidate included, needs them: no trigonometric call but the one ``atan2`` that gives
:math:`\\theta` itself, computed from that same pair so the two agree to rounding (and
only where the angle is used: the kernel takes every returned angle from its pair, all
candidates at once, :func:`atan2_unit`).
"""

from __future__ import annotations

import numpy as np

from kinopt._validate import FloatArray
from kinopt.analytic._jit import compiled
from kinopt.pose import rodrigues_cs

__all__ = [
    "Angle", "add", "angle_cs", "angle_of", "angle_sum", "atan2_unit", "axpy", "cross", "dot",
    "mat", "mm", "mmt", "mtm", "mtv", "mv", "norm", "perpendicular", "rotate", "rotation", "row",
    "scale", "sub", "transpose",
]  # fmt: skip

Vec = tuple[float, float, float]
Mat = tuple[float, float, float, float, float, float, float, float, float]
Angle = tuple[float, float, float]  # (theta [rad], cos theta, sin theta)


@compiled(inline="always")
def row(a: FloatArray, i: int) -> Vec:
    """Vector i of a flat array of vectors, entries 3 i to 3 i + 2 (an (m, 3) array row by
    row, flat: a slice of the kernels' data array, no reshape)."""
    return (a[3 * i], a[3 * i + 1], a[3 * i + 2])


@compiled(inline="always")
def mat(a: FloatArray) -> Mat:
    """The top-left 3 x 3 block of an array as a rotation tuple."""
    return (a[0, 0], a[0, 1], a[0, 2], a[1, 0], a[1, 1], a[1, 2], a[2, 0], a[2, 1], a[2, 2])


@compiled
def add(a: Vec, b: Vec) -> Vec:
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


@compiled
def sub(a: Vec, b: Vec) -> Vec:
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


@compiled
def scale(s: float, a: Vec) -> Vec:
    return (s * a[0], s * a[1], s * a[2])


@compiled
def axpy(s: float, a: Vec, b: Vec) -> Vec:
    """s a + b."""
    return (s * a[0] + b[0], s * a[1] + b[1], s * a[2] + b[2])


@compiled
def dot(a: Vec, b: Vec) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@compiled
def cross(a: Vec, b: Vec) -> Vec:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


@compiled
def norm(a: Vec) -> float:
    return float(np.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]))


@compiled
def mv(m: Mat, v: Vec) -> Vec:
    """m v."""
    return (
        m[0] * v[0] + m[1] * v[1] + m[2] * v[2],
        m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
        m[6] * v[0] + m[7] * v[1] + m[8] * v[2],
    )


@compiled
def mtv(m: Mat, v: Vec) -> Vec:
    """m^T v."""
    return (
        m[0] * v[0] + m[3] * v[1] + m[6] * v[2],
        m[1] * v[0] + m[4] * v[1] + m[7] * v[2],
        m[2] * v[0] + m[5] * v[1] + m[8] * v[2],
    )


@compiled
def transpose(m: Mat) -> Mat:
    return (m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8])


@compiled
def mm(a: Mat, b: Mat) -> Mat:
    """a b."""
    return (
        a[0] * b[0] + a[1] * b[3] + a[2] * b[6],
        a[0] * b[1] + a[1] * b[4] + a[2] * b[7],
        a[0] * b[2] + a[1] * b[5] + a[2] * b[8],
        a[3] * b[0] + a[4] * b[3] + a[5] * b[6],
        a[3] * b[1] + a[4] * b[4] + a[5] * b[7],
        a[3] * b[2] + a[4] * b[5] + a[5] * b[8],
        a[6] * b[0] + a[7] * b[3] + a[8] * b[6],
        a[6] * b[1] + a[7] * b[4] + a[8] * b[7],
        a[6] * b[2] + a[7] * b[5] + a[8] * b[8],
    )


@compiled
def mtm(a: Mat, b: Mat) -> Mat:
    """a^T b."""
    return mm(transpose(a), b)


@compiled
def mmt(a: Mat, b: Mat) -> Mat:
    """a b^T."""
    return mm(a, transpose(b))


@compiled
def angle_of(theta: float) -> Angle:
    """The angle theta [rad] with its cosine and sine."""
    return (theta, float(np.cos(theta)), float(np.sin(theta)))


# atan2_unit's constants: the turn by pi/8, and the Taylor coefficients of atan(t) / t
_C8, _S8 = float(np.cos(np.pi / 8)), float(np.sin(np.pi / 8))
_ATAN = tuple((-1.0) ** k / (2 * k + 1) for k in range(11))


@compiled(inline="always")
def atan2_unit(c: float, s: float) -> float:
    """atan2(s, c) in [-pi, pi] for a unit pair (c, s) (to a few 1e-16 rad), inline.

    Arithmetic only (the libm call would spill every live register of the tuple code
    around it), so a loop of them over the candidates compiles to vector instructions
    (the kernel takes every angle it returns from its cosine and sine so). Reduction: by the
    symmetries to :math:`\\varphi = \\operatorname{atan2}(b, a) \\in [0, \\pi/4]`
    (:math:`a = \\max(|c|, |s|)`, :math:`b = \\min`), turned by :math:`-\\pi/8` to
    :math:`(a', b')` at angle :math:`\\varphi - \\pi/8 \\in [-\\pi/8, \\pi/8]`, whose half-angle
    tangent :math:`t = b' / (1 + a')` (a unit pair) has :math:`|t| \\le \\tan(\\pi/16) < 0.199`;
    :math:`\\arctan t = \\sum_{k \\le 10} (-1)^k t^{2k+1} / (2k+1)` leaves out less than
    :math:`0.199^{23} / 23 < 4 \\cdot 10^{-18}`; then :math:`\\varphi = \\pi/8 + 2 \\arctan t`
    and the symmetries undone."""
    a, b = abs(c), abs(s)
    swap = b > a
    if swap:
        a, b = b, a
    a2, b2 = a * _C8 + b * _S8, b * _C8 - a * _S8
    t = b2 / (1.0 + a2)
    z = t * t
    z2 = z * z
    z4 = z2 * z2
    k = _ATAN  # (Estrin's scheme: the powers and the pairs in parallel, a short chain)
    p = ((k[0] + k[1] * z) + z2 * (k[2] + k[3] * z)) + z4 * (
        ((k[4] + k[5] * z) + z2 * (k[6] + k[7] * z)) + z4 * ((k[8] + k[9] * z) + z2 * k[10])
    )
    phi = np.pi / 8 + 2.0 * t * p
    if swap:
        phi = np.pi / 2 - phi
    if c < 0.0:
        phi = np.pi - phi
    return -phi if s < 0.0 else phi


@compiled
def angle_cs(x: float, y: float) -> Angle:
    """The angle of the direction (x, y): atan2(y, x) with (x, y) normalized (0 for
    (0, 0))."""
    r = np.sqrt(x * x + y * y)
    if not r > 0.0:
        return (0.0, 1.0, 0.0)
    c, s = x / r, y / r
    return (atan2_unit(c, s), c, s)


@compiled
def angle_sum(a: Angle, b: Angle, sign: float) -> Angle:
    """a + sign b (sign +-1): the angle sum, its cosine and sine by the addition formulas."""
    sb = sign * b[2]
    return (a[0] + sign * b[0], a[1] * b[1] - a[2] * sb, a[2] * b[1] + a[1] * sb)


@compiled
def rotation(k: Vec, a: Angle) -> Mat:
    """:math:`R(k, \\theta)` (k a unit vector; kinopt.pose.rodrigues_cs) for the angle a."""
    return rodrigues_cs(k[0], k[1], k[2], a[1], a[2])


@compiled
def rotate(k: Vec, a: Angle, p: Vec) -> Vec:
    """:math:`R(k, \\theta)\\, p` by the Rodrigues form (k a unit vector) for the angle a."""
    c, s = a[1], a[2]
    kp = dot(k, p)
    kxp = cross(k, p)
    return (
        kp * k[0] + c * (p[0] - kp * k[0]) + s * kxp[0],
        kp * k[1] + c * (p[1] - kp * k[1]) + s * kxp[1],
        kp * k[2] + c * (p[2] - kp * k[2]) + s * kxp[2],
    )


@compiled
def perpendicular(k: Vec) -> Vec:
    """A unit vector perpendicular to the unit vector k."""
    a = (1.0, 0.0, 0.0) if abs(k[0]) < 0.6 else (0.0, 1.0, 0.0)
    v = axpy(-dot(a, k), k, a)
    return scale(1.0 / norm(v), v)
