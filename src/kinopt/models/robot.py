r"""A whole robot: every joint and link frame of a URDF tree, an optional floating base, masses.

Links are kept in topological order (each after its parent). Link k hangs from its parent by
a joint with fixed origin :math:`O_k` and motion :math:`M_k(\theta_k)` (identity for a fixed
joint, a turn about the unit axis :math:`a_k` for a revolute or continuous joint, a slide along
it for a prismatic one), so its world pose is

.. math:: T_k = T_{parent(k)}\, O_k\, M_k(\theta_k), \qquad
    \theta_k = \mu_k\, q_{j(k)} + \beta_k ,

where a mimic joint follows joint :math:`j(k)` with multiplier :math:`\mu_k` and offset
:math:`\beta_k` (1 and 0 otherwise). With a **floating base** the configuration is
:math:`q = (p_b, \text{quaternion } (x, y, z, w), q_{joints})` (n_q = 7 + n) and the tangent
space :math:`v = (v_b, \omega_b, \dot q_{joints})` (n_v = 6 + n), the base's linear and
angular velocity expressed in the base frame (Pinocchio's free-flyer convention): the unit
quaternion has no singularity, and Jacobians are taken with respect to v, not q.

Frame Jacobians are geometric, in world-aligned axes at the frame's origin, linear rows first:
a revolute joint's column is :math:`(z \times (p_f - p_k);\ z)` with :math:`z = R_k a_k`, a
prismatic one's :math:`(z; 0)`, a mimic joint adds :math:`\mu_k` times its column to the
joint it follows, and the base contributes :math:`(R_b,\ -[p_f - p_b]_\times R_b;\ 0,\ R_b)`.
The centre of mass is :math:`c = \sum_i m_i (p_i + R_i c_i) / \sum_i m_i` and its Jacobian
the mass-weighted sum of the link centres' point Jacobians. All of it is compiled; FK of all
frames is one pass.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray, as_vector
from kinopt.errors import KinoptError
from kinopt.models.serial import SerialChain
from kinopt.pose import rodrigues

__all__ = [
    "Robot",
    "RobotData",
    "robot_com",
    "robot_fk",
    "robot_integrate",
    "robot_point_jacobian",
]

FIXED = 0
REVOLUTE = 1
PRISMATIC = 2


class RobotData(NamedTuple):
    """The compiled kernels' record of a :class:`Robot` (arguments of :func:`robot_fk`,
    :func:`robot_point_jacobian` and :func:`robot_com`)."""

    parents: np.ndarray
    origins: FloatArray
    axes: FloatArray
    kinds: np.ndarray
    q_index: np.ndarray
    mimic: FloatArray
    floating: bool
    masses: FloatArray
    centers: FloatArray


@kernel
def _quat_matrix(x: float, y: float, z: float, w: float, out: FloatArray) -> None:
    """Row-major rotation of the unit quaternion (x, y, z, w) into out[0:9]."""
    out[0] = 1.0 - 2.0 * (y * y + z * z)
    out[1] = 2.0 * (x * y - z * w)
    out[2] = 2.0 * (x * z + y * w)
    out[3] = 2.0 * (x * y + z * w)
    out[4] = 1.0 - 2.0 * (x * x + z * z)
    out[5] = 2.0 * (y * z - x * w)
    out[6] = 2.0 * (x * z - y * w)
    out[7] = 2.0 * (y * z + x * w)
    out[8] = 1.0 - 2.0 * (x * x + y * y)


@kernel
def robot_fk(
    parents: np.ndarray,
    origins: FloatArray,
    axes: FloatArray,
    kinds: np.ndarray,
    q_index: np.ndarray,
    mimic: FloatArray,
    floating: bool,
    q: FloatArray,
    poses: FloatArray,
) -> None:
    """World poses of all links into ``poses`` (L, 12): rows (R row-major (9), p (3)).

    parents: (L,) parent link (-1 for the root); origins: (L, 12) joint origins; axes: (L, 3);
    kinds: (L,) FIXED / REVOLUTE / PRISMATIC; q_index: (L,) index of the joint value in the
    joint part of q (-1 if fixed); mimic: (L, 2) multiplier and offset; floating: q starts
    with the base position and quaternion (x, y, z, w).
    """
    base = 7 if floating else 0
    for k in range(parents.shape[0]):
        pk = poses[k]
        par = parents[k]
        if par < 0:
            if floating:
                norm = np.sqrt(q[3] * q[3] + q[4] * q[4] + q[5] * q[5] + q[6] * q[6])
                _quat_matrix(q[3] / norm, q[4] / norm, q[5] / norm, q[6] / norm, pk)
                pk[9], pk[10], pk[11] = q[0], q[1], q[2]
            else:
                for i in range(12):
                    pk[i] = 0.0
                pk[0] = pk[4] = pk[8] = 1.0
            continue
        tp = poses[par]
        o = origins[k]
        # T = T_parent * O
        for i in range(3):
            a0, a1, a2 = tp[3 * i], tp[3 * i + 1], tp[3 * i + 2]
            pk[3 * i] = a0 * o[0] + a1 * o[3] + a2 * o[6]
            pk[3 * i + 1] = a0 * o[1] + a1 * o[4] + a2 * o[7]
            pk[3 * i + 2] = a0 * o[2] + a1 * o[5] + a2 * o[8]
            pk[9 + i] = tp[9 + i] + a0 * o[9] + a1 * o[10] + a2 * o[11]
        kind = kinds[k]
        if kind == FIXED:
            continue
        theta = mimic[k, 0] * q[base + q_index[k]] + mimic[k, 1]
        ax, ay, az = axes[k, 0], axes[k, 1], axes[k, 2]
        if kind == PRISMATIC:
            for i in range(3):
                pk[9 + i] += theta * (pk[3 * i] * ax + pk[3 * i + 1] * ay + pk[3 * i + 2] * az)
            continue
        # R <- R * Rot(a, theta)
        m00, m01, m02, m10, m11, m12, m20, m21, m22 = rodrigues(ax, ay, az, theta)
        for i in range(3):
            a0, a1, a2 = pk[3 * i], pk[3 * i + 1], pk[3 * i + 2]
            pk[3 * i] = a0 * m00 + a1 * m10 + a2 * m20
            pk[3 * i + 1] = a0 * m01 + a1 * m11 + a2 * m21
            pk[3 * i + 2] = a0 * m02 + a1 * m12 + a2 * m22


@kernel
def robot_point_jacobian(
    parents: np.ndarray,
    axes: FloatArray,
    kinds: np.ndarray,
    q_index: np.ndarray,
    mimic: FloatArray,
    floating: bool,
    poses: FloatArray,
    link: int,
    px: float,
    py: float,
    pz: float,
    weight: float,
    jac: FloatArray,
) -> None:
    """Add ``weight`` times the Jacobian (6, n_v) of the world point (px, py, pz) fixed to
    ``link`` into ``jac`` (world-aligned axes, linear rows first), from the link ``poses`` of
    :func:`robot_fk`."""
    base = 6 if floating else 0
    k = link
    while k >= 0:
        pk = poses[k]
        if parents[k] < 0:
            if floating:
                dx, dy, dz = px - pk[9], py - pk[10], pz - pk[11]
                for c in range(3):
                    r0, r1, r2 = pk[c], pk[3 + c], pk[6 + c]  # column c of R_b
                    jac[0, c] += weight * r0
                    jac[1, c] += weight * r1
                    jac[2, c] += weight * r2
                    # -[d]x R_b e_c = R_b e_c x d
                    jac[0, 3 + c] += weight * (r1 * dz - r2 * dy)
                    jac[1, 3 + c] += weight * (r2 * dx - r0 * dz)
                    jac[2, 3 + c] += weight * (r0 * dy - r1 * dx)
                    jac[3, 3 + c] += weight * r0
                    jac[4, 3 + c] += weight * r1
                    jac[5, 3 + c] += weight * r2
            break
        kind = kinds[k]
        if kind != FIXED:
            ax, ay, az = axes[k, 0], axes[k, 1], axes[k, 2]
            zx = pk[0] * ax + pk[1] * ay + pk[2] * az
            zy = pk[3] * ax + pk[4] * ay + pk[5] * az
            zz = pk[6] * ax + pk[7] * ay + pk[8] * az
            col = base + q_index[k]
            w = weight * mimic[k, 0]
            if kind == PRISMATIC:
                jac[0, col] += w * zx
                jac[1, col] += w * zy
                jac[2, col] += w * zz
            else:
                dx, dy, dz = px - pk[9], py - pk[10], pz - pk[11]
                jac[0, col] += w * (zy * dz - zz * dy)
                jac[1, col] += w * (zz * dx - zx * dz)
                jac[2, col] += w * (zx * dy - zy * dx)
                jac[3, col] += w * zx
                jac[4, col] += w * zy
                jac[5, col] += w * zz
        k = parents[k]


@kernel
def robot_com(
    parents: np.ndarray,
    axes: FloatArray,
    kinds: np.ndarray,
    q_index: np.ndarray,
    mimic: FloatArray,
    floating: bool,
    poses: FloatArray,
    masses: FloatArray,
    centers: FloatArray,
    com: FloatArray,
    jac: FloatArray,
    with_jacobian: bool,
) -> None:
    r"""Centre of mass (3,) into ``com`` and, if with_jacobian, its Jacobian into the first
    three rows of ``jac`` (rows 3-5 are left alone). masses: (L,); centers: (L, 3) link
    centres of mass in their link frames.

    One backward pass sums each link's subtree mass :math:`M_k` and first moment
    :math:`S_k = \sum_{i \in sub(k)} m_i c_i`; a revolute joint's column is then
    :math:`z_k \times (S_k - M_k p_k) / M`, a prismatic one's :math:`z_k M_k / M` (times a
    mimic multiplier), and a floating base's :math:`(R_b,\ -[c - p_b]_\times R_b)`: O(L)."""
    n_links = parents.shape[0]
    sub_m = np.zeros(n_links)
    sub_s = np.zeros((n_links, 3))
    total = 0.0
    for k in range(n_links):
        m = masses[k]
        if m > 0.0:
            pk = poses[k]
            c0, c1, c2 = centers[k, 0], centers[k, 1], centers[k, 2]
            sub_m[k] = m
            sub_s[k, 0] = m * (pk[9] + pk[0] * c0 + pk[1] * c1 + pk[2] * c2)
            sub_s[k, 1] = m * (pk[10] + pk[3] * c0 + pk[4] * c1 + pk[5] * c2)
            sub_s[k, 2] = m * (pk[11] + pk[6] * c0 + pk[7] * c1 + pk[8] * c2)
            total += m
    for k in range(n_links - 1, 0, -1):  # children come after their parents
        par = parents[k]
        if par >= 0:
            sub_m[par] += sub_m[k]
            for i in range(3):
                sub_s[par, i] += sub_s[k, i]
    for i in range(3):
        acc = 0.0
        for k in range(n_links):
            if parents[k] < 0:
                acc += sub_s[k, i]
        com[i] = acc / total
    if not with_jacobian:
        return
    nv = jac.shape[1]
    for r in range(3):
        for c in range(nv):
            jac[r, c] = 0.0
    base = 6 if floating else 0
    for k in range(n_links):
        pk = poses[k]
        if parents[k] < 0:
            if floating:
                dx, dy, dz = com[0] - pk[9], com[1] - pk[10], com[2] - pk[11]
                for c in range(3):
                    r0, r1, r2 = pk[c], pk[3 + c], pk[6 + c]
                    jac[0, c] += r0
                    jac[1, c] += r1
                    jac[2, c] += r2
                    jac[0, 3 + c] += r1 * dz - r2 * dy
                    jac[1, 3 + c] += r2 * dx - r0 * dz
                    jac[2, 3 + c] += r0 * dy - r1 * dx
            continue
        if kinds[k] == FIXED or sub_m[k] == 0.0:
            continue
        ax, ay, az = axes[k, 0], axes[k, 1], axes[k, 2]
        zx = pk[0] * ax + pk[1] * ay + pk[2] * az
        zy = pk[3] * ax + pk[4] * ay + pk[5] * az
        zz = pk[6] * ax + pk[7] * ay + pk[8] * az
        col = base + q_index[k]
        w = mimic[k, 0] / total
        if kinds[k] == PRISMATIC:
            jac[0, col] += w * sub_m[k] * zx
            jac[1, col] += w * sub_m[k] * zy
            jac[2, col] += w * sub_m[k] * zz
        else:
            dx = sub_s[k, 0] - sub_m[k] * pk[9]
            dy = sub_s[k, 1] - sub_m[k] * pk[10]
            dz = sub_s[k, 2] - sub_m[k] * pk[11]
            jac[0, col] += w * (zy * dz - zz * dy)
            jac[1, col] += w * (zz * dx - zx * dz)
            jac[2, col] += w * (zx * dy - zy * dx)


@kernel
def robot_integrate(floating: bool, q: FloatArray, v: FloatArray, out: FloatArray) -> None:
    r"""out = q (+) v: joints add; a floating base moves by the body twist v[:6], first order
    in the position (:math:`p \leftarrow p + R_b v_{lin}`) and exactly on the quaternion
    (:math:`q_b \leftarrow q_b \otimes \exp(\omega / 2)`, renormalized)."""
    if not floating:
        for i in range(q.shape[0]):
            out[i] = q[i] + v[i]
        return
    for i in range(6, v.shape[0]):
        out[i + 1] = q[i + 1] + v[i]
    rot = np.empty(9)
    norm = np.sqrt(q[3] * q[3] + q[4] * q[4] + q[5] * q[5] + q[6] * q[6])
    x, y, z, s = q[3] / norm, q[4] / norm, q[5] / norm, q[6] / norm
    _quat_matrix(x, y, z, s, rot)
    for i in range(3):
        out[i] = q[i] + rot[3 * i] * v[0] + rot[3 * i + 1] * v[1] + rot[3 * i + 2] * v[2]
    angle = np.sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5])
    if angle > 0.0:
        k = np.sin(0.5 * angle) / angle
        a, b, c, d = k * v[3], k * v[4], k * v[5], np.cos(0.5 * angle)
    else:
        a, b, c, d = 0.0, 0.0, 0.0, 1.0
    qx = s * a + x * d + y * c - z * b
    qy = s * b - x * c + y * d + z * a
    qz = s * c + x * b - y * a + z * d
    qw = s * d - x * a - y * b - z * c
    norm = np.sqrt(qx * qx + qy * qy + qz * qz + qw * qw)
    out[3], out[4], out[5], out[6] = qx / norm, qy / norm, qz / norm, qw / norm


def _flat(t: FloatArray) -> FloatArray:
    return np.concatenate([t[:3, :3].ravel(), t[:3, 3]])



def _joint_row(joint: Any, index: dict[str, int]) -> tuple[FloatArray, FloatArray, int, int,
                                                           tuple[float, float]]:  # fmt: skip
    """A frame's row of the tree from the URDF joint that makes it (None for the root):
    (flattened origin, unit axis, kind, index of the actuated joint it follows or -1,
    (multiplier, offset) of a mimic, (1, 0) otherwise); ``index`` maps an actuated joint's
    name to its q index."""
    if joint is None:
        return _flat(np.eye(4)), np.zeros(3), FIXED, -1, (1.0, 0.0)
    origin = np.eye(4) if joint.origin is None else np.asarray(joint.origin, float)
    if joint.type == "fixed":
        return _flat(origin), np.zeros(3), FIXED, -1, (1.0, 0.0)
    axis = np.array([1.0, 0.0, 0.0]) if joint.axis is None else np.asarray(joint.axis)
    norm = float(np.linalg.norm(axis))
    if not norm > 1e-12:
        raise KinoptError(f"joint {joint.name!r} has a zero axis")
    kind = PRISMATIC if joint.type == "prismatic" else REVOLUTE
    if joint.mimic is None:
        return _flat(origin), axis / norm, kind, index[joint.name], (1.0, 0.0)
    if joint.mimic.joint not in index:
        raise KinoptError(
            f"joint {joint.name!r} mimics {joint.mimic.joint!r}, which is not an "
            "actuated joint of this URDF"
        )
    factor = (1.0 if joint.mimic.multiplier is None else float(joint.mimic.multiplier),
              0.0 if joint.mimic.offset is None else float(joint.mimic.offset))  # fmt: skip
    return _flat(origin), axis / norm, kind, index[joint.mimic.joint], factor

class Robot:
    """A whole kinematic tree from a URDF: all link frames, an optional floating base, masses.

    Build one with :meth:`from_urdf`. ``q`` has ``nq`` entries and velocities / Jacobian
    columns ``nv`` (with a floating base: q = (position, quaternion x y z w, joints), v =
    (base linear and angular velocity in the base frame, joint velocities)).

    Attributes:
        joint_names: the actuated joints (revolute, continuous, prismatic; mimic joints
            follow others and have no entry), in URDF order; q's joint part follows them.
        frame_names: every link, in topological order.
        lower, upper: (nq,) limits (+-inf for continuous joints and the base).
        masses: (L,) link masses [kg]; mass: their sum. The centre of mass counts every
            link, those fixed to a fixed base included (Pinocchio leaves bodies fixed to the
            world out of its centre of mass).
    """

    def __init__(
        self,
        *,
        frame_names: list[str],
        parents: Any,
        origins: Any,
        axes: Any,
        kinds: Any,
        q_index: Any,
        mimic: Any,
        joint_names: list[str],
        lower: Any,
        upper: Any,
        masses: Any,
        centers: Any,
        floating_base: bool,
        mimic_links: tuple[int, ...] = (),
    ) -> None:
        self.frame_names = tuple(frame_names)
        self.joint_names = tuple(joint_names)
        self.floating_base = bool(floating_base)
        self.urdf: Path | None = None  # the file it was loaded from (from_urdf)
        self._parents = np.asarray(parents, dtype=np.int64)
        self._origins = np.ascontiguousarray(origins, dtype=np.float64).reshape(-1, 12)
        self._axes = np.ascontiguousarray(axes, dtype=np.float64).reshape(-1, 3)
        self._kinds = np.asarray(kinds, dtype=np.int64)
        self._q_index = np.asarray(q_index, dtype=np.int64)
        self._mimic = np.ascontiguousarray(mimic, dtype=np.float64).reshape(-1, 2)
        self.masses = np.asarray(masses, dtype=np.float64)
        self._centers = np.ascontiguousarray(centers, dtype=np.float64).reshape(-1, 3)
        n = len(joint_names)
        base_lo = np.full(7 if floating_base else 0, -np.inf)
        self.lower = np.concatenate([base_lo, np.asarray(lower, dtype=np.float64)])
        self.upper = np.concatenate([-base_lo, np.asarray(upper, dtype=np.float64)])
        self.nq = n + (7 if floating_base else 0)
        self.nv = n + (6 if floating_base else 0)
        self._frame_index = {name: i for i, name in enumerate(self.frame_names)}
        self._mimic_links = frozenset(mimic_links)  # links hung by a mimic joint
        for arr in (self._parents, self._origins, self._axes, self._kinds, self._q_index,
                    self._mimic, self.masses, self._centers, self.lower, self.upper):  # fmt: skip
            arr.setflags(write=False)

    # --- construction -------------------------------------------------------------------
    @classmethod
    def from_urdf(cls, source: str | Path, *, floating_base: bool = False) -> Robot:
        """Load every joint and link of a URDF (a file path or XML text).

        Joints: revolute, continuous, prismatic, fixed, and mimic joints of those kinds
        (following their joint with its multiplier and offset). Planar and floating URDF
        joints are refused (use ``floating_base=True`` for a free root).
        """
        from kinopt.models.urdf import joint_limits, load_urdf

        robot = load_urdf(source).robot
        children: dict[str, list[Any]] = {}
        has_parent = set()
        for j in robot.joints:
            children.setdefault(j.parent, []).append(j)
            has_parent.add(j.child)
        roots = [link.name for link in robot.links if link.name not in has_parent]
        if len(roots) != 1:
            raise KinoptError(f"the URDF must have one root link, found {roots}")
        actuated = [
            j for j in robot.joints if j.type in ("revolute", "continuous", "prismatic") and
            j.mimic is None
        ]  # fmt: skip
        for j in robot.joints:
            if j.type not in ("revolute", "continuous", "prismatic", "fixed"):
                raise KinoptError(
                    f"joint {j.name!r} has type {j.type!r}; supported: revolute, continuous, "
                    "prismatic, fixed (and floating_base=True for a free root)"
                )
        index = {j.name: i for i, j in enumerate(actuated)}
        inertial = {link.name: link.inertial for link in robot.links}
        names: list[str] = []
        parents: list[int] = []
        origins: list[FloatArray] = []
        axes: list[FloatArray] = []
        kinds: list[int] = []
        q_index: list[int] = []
        mimic: list[tuple[float, float]] = []
        masses: list[float] = []
        centers: list[FloatArray] = []
        mimic_links: list[int] = []
        stack: list[tuple[str, Any, int]] = [(roots[0], None, -1)]
        while stack:
            link, joint, parent = stack.pop(0)
            k = len(names)
            names.append(link)
            parents.append(parent)
            ine = inertial.get(link)
            masses.append(float(ine.mass) if ine is not None and ine.mass else 0.0)
            centers.append(
                np.zeros(3) if ine is None or ine.origin is None else np.asarray(ine.origin)[:3, 3]
            )
            origin, axis, kind, qi, factor = _joint_row(joint, index)
            origins.append(origin)
            axes.append(axis)
            kinds.append(kind)
            q_index.append(qi)
            mimic.append(factor)
            if joint is not None and joint.mimic is not None:
                mimic_links.append(k)
            for child in children.get(link, []):
                stack.append((child.child, child, k))
        lower, upper = [], []
        for j in actuated:
            lo, hi = joint_limits(j)
            lower.append(lo)
            upper.append(hi)
        out = cls(
            frame_names=names,
            parents=parents,
            origins=np.array(origins),
            axes=np.array(axes),
            kinds=kinds,
            q_index=q_index,
            mimic=np.array(mimic),
            joint_names=[j.name for j in actuated],
            lower=lower,
            upper=upper,
            masses=masses,
            centers=np.array(centers),
            floating_base=floating_base,
            mimic_links=tuple(mimic_links),
        )
        text = str(source)
        if not (isinstance(source, str) and text.lstrip().startswith("<")):
            out.urdf = Path(text)
        return out

    # --- configuration ------------------------------------------------------------------
    @property
    def mass(self) -> float:
        """Total mass [kg]."""
        return float(self.masses.sum())

    def neutral(self) -> FloatArray:
        """(nq,) zero joints (clipped into the limits) and, with a floating base, the base at
        the origin with the identity quaternion (0, 0, 0, 1)."""
        q = np.clip(np.zeros(self.nq), self.lower, self.upper)
        if self.floating_base:
            q[:7] = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]
        return q

    def srdf_configuration(self, srdf: str | Path, state: str) -> FloatArray:
        """(nq,) configuration of an SRDF ``group_state`` (e.g. Talos's "half_sitting"):
        joints it names take its values, the others stay neutral; a ``root_joint`` entry of
        7 values (x y z qx qy qz qw) sets a floating base."""
        import xml.etree.ElementTree as ET

        try:
            root = ET.parse(srdf).getroot()
        except (OSError, ET.ParseError) as exc:
            raise KinoptError(f"srdf {str(srdf)!r} cannot be read: {exc}") from exc
        states = {g.get("name"): g for g in root.iter("group_state")}
        if state not in states:
            raise KinoptError(
                f"state {state!r} is not in {srdf}; states: {', '.join(map(str, states))}"
            )
        q = self.neutral()
        index = {name: i for i, name in enumerate(self.joint_names)}
        offset = 7 if self.floating_base else 0
        for joint in states[state].iter("joint"):
            values = [float(v) for v in (joint.get("value") or "").split()]
            name = joint.get("name")
            if name in index and len(values) == 1:
                q[offset + index[name]] = values[0]
            elif self.floating_base and len(values) == 7:
                q[:7] = values
        return self.check_q(q)

    def check_q(self, q: Any, name: str = "q") -> FloatArray:
        """q as a finite (nq,) array (a floating base's quaternion must be non-zero)."""
        arr = as_vector(q, name, self.nq)
        if self.floating_base and not np.linalg.norm(arr[3:7]) > 1e-9:
            raise KinoptError(f"{name}[3:7] must be a non-zero quaternion (x, y, z, w)")
        return arr

    def frame_index(self, name: str) -> int:
        """Index of a link frame; a wrong name lists the frames that exist."""
        try:
            return self._frame_index[name]
        except KeyError:
            raise KinoptError(
                f"frame {name!r} is not a link of this robot; frames: {', '.join(self.frame_names)}"
            ) from None

    # --- kinematics ---------------------------------------------------------------------
    def _poses(self, q: FloatArray) -> FloatArray:
        poses = np.empty((len(self.frame_names), 12))
        robot_fk(
            self._parents, self._origins, self._axes, self._kinds, self._q_index, self._mimic,
            self.floating_base, q, poses,
        )  # fmt: skip
        return poses

    def frame_poses(self, q: Any) -> FloatArray:
        """(L, 4, 4) world poses of every link frame, in ``frame_names`` order."""
        flat = self._poses(self.check_q(q))
        out = np.zeros((flat.shape[0], 4, 4))
        out[:, :3, :3] = flat[:, :9].reshape(-1, 3, 3)
        out[:, :3, 3] = flat[:, 9:]
        out[:, 3, 3] = 1.0
        return out

    def frame_pose(self, q: Any, frame: str) -> FloatArray:
        """(4, 4) world pose of one link frame."""
        k = self.frame_index(frame)
        flat = self._poses(self.check_q(q))[k]
        out = np.eye(4)
        out[:3, :3] = flat[:9].reshape(3, 3)
        out[:3, 3] = flat[9:]
        return out

    def frame_jacobian(self, q: Any, frame: str) -> FloatArray:
        """(6, nv) geometric Jacobian of a frame at its origin, world-aligned, linear rows
        first (v = J dq/dt with dq/dt in the tangent space)."""
        k = self.frame_index(frame)
        poses = self._poses(self.check_q(q))
        jac = np.zeros((6, self.nv))
        p = poses[k, 9:]
        robot_point_jacobian(
            self._parents, self._axes, self._kinds, self._q_index, self._mimic,
            self.floating_base, poses, k, p[0], p[1], p[2], 1.0, jac,
        )  # fmt: skip
        return jac

    def _com(self, poses: FloatArray, out: FloatArray, jac: FloatArray, with_jac: bool) -> None:
        robot_com(
            self._parents, self._axes, self._kinds, self._q_index, self._mimic,
            self.floating_base, poses, self.masses, self._centers, out, jac, with_jac,
        )  # fmt: skip

    def com(self, q: Any) -> FloatArray:
        """(3,) centre of mass in the world frame [m]."""
        poses = self._poses(self.check_q(q))
        out = np.empty(3)
        self._com(poses, out, np.empty((6, 0)), False)
        return out

    def com_jacobian(self, q: Any) -> FloatArray:
        """(3, nv) Jacobian of the centre of mass (world frame)."""
        poses = self._poses(self.check_q(q))
        out = np.empty(3)
        jac = np.empty((6, self.nv))
        self._com(poses, out, jac, True)
        return jac[:3].copy()

    def chain(self, base_link: str, tip_link: str) -> SerialChain:
        """The :class:`~kinopt.SerialChain` from ``base_link`` to ``tip_link`` (its fast path
        for single-chain IK), built from the same joint data; its joint values are this
        robot's q entries of ``chain.joint_names``. Mimic joints on the path are refused."""
        base, tip = self.frame_index(base_link), self.frame_index(tip_link)
        path = []
        k = tip
        while k != base:
            if k < 0:
                raise KinoptError(
                    f"base_link {base_link!r} is not an ancestor of tip_link {tip_link!r}; "
                    "choose links on one branch"
                )
            path.append(k)
            k = int(self._parents[k])
        path.reverse()
        origins, axes, kinds, lower, upper, names = [], [], [], [], [], []
        pending = np.eye(4)
        offset = 7 if self.floating_base else 0
        for k in path:
            o = np.eye(4)
            o[:3, :3] = self._origins[k, :9].reshape(3, 3)
            o[:3, 3] = self._origins[k, 9:]
            if self._kinds[k] == FIXED:
                pending = pending @ o
                continue
            j = int(self._q_index[k])
            name = self.joint_names[j]
            if k in self._mimic_links:
                raise KinoptError(
                    f"the path {base_link!r} -> {tip_link!r} holds a mimic joint; mimic joints "
                    "are not supported in a chain (choose a tip_link before it)"
                )
            origins.append(pending @ o)
            pending = np.eye(4)
            axes.append(self._axes[k])
            lo, hi = self.lower[offset + j], self.upper[offset + j]
            kinds.append(
                "prismatic"
                if self._kinds[k] == PRISMATIC
                else "continuous"
                if not (np.isfinite(lo) or np.isfinite(hi))
                else "revolute"
            )
            lower.append(lo)
            upper.append(hi)
            names.append(name)
        if not kinds:
            raise KinoptError(f"no moving joint between {base_link!r} and {tip_link!r}")
        return SerialChain(
            np.array(origins), np.array(axes), kinds, lower=lower, upper=upper, tip=pending,
            joint_names=names, base_link=base_link, tip_link=tip_link,
        )  # fmt: skip

    def integrate(self, q: Any, v: Any) -> FloatArray:
        """q (+) v (:func:`robot_integrate`): joints add; a floating base moves by the body
        twist v[:6] (first order in the position, exact on the quaternion)."""
        qv = self.check_q(q)
        out = np.empty(self.nq)
        robot_integrate(self.floating_base, qv, as_vector(v, "v", self.nv), out)
        return out

    def difference(self, q0: Any, q1: Any) -> FloatArray:
        """(nv,) tangent-space difference q1 (-) q0: joints subtract; for a floating base the
        base position difference in the base frame of q0 and the rotation vector of
        R0^T R1 (so integrate(q0, difference(q0, q1)) = q1 in rotation, and in position to
        first order)."""
        a, b = self.check_q(q0, "q0"), self.check_q(q1, "q1")
        if not self.floating_base:
            return b - a
        from kinopt.pose import so3_log

        out = np.empty(self.nv)
        out[6:] = b[7:] - a[7:]
        r0 = self._poses(a)[0, :9].reshape(3, 3)
        r1 = self._poses(b)[0, :9].reshape(3, 3)
        out[:3] = r0.T @ (b[:3] - a[:3])
        rho = np.empty(3)
        so3_log(np.ascontiguousarray(r0.T @ r1), rho)
        out[3:6] = rho
        return out

    @property
    def data(self) -> RobotData:
        """The record the compiled kernels take."""
        return RobotData(
            self._parents, self._origins, self._axes, self._kinds, self._q_index, self._mimic,
            self.floating_base, self.masses, self._centers,
        )  # fmt: skip

    def path_joints(self, frame: str) -> list[int]:
        """Links on the path from the root to ``frame`` that a joint moves (root first)."""
        k = self.frame_index(frame)
        path = []
        while k >= 0:
            if self._kinds[k] != FIXED:
                path.append(k)
            k = int(self._parents[k])
        return path[::-1]

    def joint_of(self, link: int) -> str:
        """The name of the actuated joint above a moving ``link`` (the followed joint for a
        mimic link)."""
        return self.joint_names[int(self._q_index[link])]

    def is_mimic(self, link: int) -> bool:
        """True if the joint above ``link`` follows another joint."""
        return link in self._mimic_links

    def column(self, link: int) -> int:
        """The tangent-space column (in v) of the joint above a moving ``link``."""
        return int(self._q_index[link]) + (6 if self.floating_base else 0)

    def __repr__(self) -> str:
        base = ", floating base" if self.floating_base else ""
        return f"Robot({len(self.joint_names)} joints, {len(self.frame_names)} frames{base})"
