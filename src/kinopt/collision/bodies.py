r"""Collision bodies fixed to the frames of an IK model, and the clearance rows that the IK
driver appends to the target residual.

Two kinds of body set:

- :class:`ChainBodies`: spheres fixed to the joint frames of a :class:`~kinopt.SerialChain`
  (from a robot's :class:`~kinopt.collision.CollisionModel`: each link's spheres go to the
  last chain joint above it; links no chain joint moves are static), grouped by link, with
  the model's self-collision link pairs;
- :class:`PlanarBodies`: each link of a :class:`~kinopt.PlanarArm` a capsule of one radius
  (the segment from its joint to the next, in the plane z = 0), pairs of links two or more
  apart checked against each other.

**Clearance rows.** With the margin m and :math:`m' = m + b` (a buffer b = 1e-4 m, so that a
solve accepted with rows below its tolerance is at least m clear), the hinge of a body
element e (a sphere, or a link's closest point) against an obstacle o (or another body) is
:math:`h = \max(0,\, m' - d_{eo}(q))`, and each moving link g (and each checked pair) gives
one row

.. math:: \rho_g = \Big(\sum_{e \in g,\, o} h_{eo}^2\Big)^{1/2}, \qquad
    \nabla \rho_g = -\frac{1}{\rho_g} \sum h_{eo}\, \nabla_x d_{eo}^T J_e(q),

(0 and a zero row where nothing is within m'), so that :math:`\sum_g \rho_g^2 = \sum h^2` is
the squared-hinge penalty of every element. The rows are zero exactly on the configurations
at least m' clear, so an IK solution with every row at zero is an exact solution that is
collision-free; LM drives target rows and clearance rows to zero together, and the driver's
restarts try other starts when they cannot both be. J_e is the Jacobian of the element's
point (a sphere center; for a planar capsule its point closest to the obstacle, whose motion
along the link does not change d to first order).

**Broad phase**, in three levels: each link's spheres lie in one bounding sphere, and in
clusters of at most ``CLUSTER`` neighbouring spheres with their own bounding spheres
(:func:`sphere_clusters`); an obstacle farther than m' from a link's bound is skipped
without visiting its clusters, one farther from a cluster's bound without visiting its
spheres (each test the obstacle's exact distance to the bound's center), so the cost grows
with the number of spheres near an obstacle, not with the scene or the model.

Chain scenes are in the chain's base frame; planar scenes use x, y (obstacles in z = 0:
spheres are circles, capsules are planar segments, half-spaces have n_z = 0; boxes are
refused for planar arms).
"""

from __future__ import annotations

import dataclasses
import weakref
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from kinopt._validate import FloatArray, as_vector
from kinopt.collision.chain_rows import (
    ChainCollision,
    bounding_sphere,
    chain_clear_mask,
    sphere_clusters,
)
from kinopt.collision.model import (
    CollisionModel,
    build_collision_model,
    find_srdf,
    robot_collision_model,
)
from kinopt.collision.pairtable import no_tables, pair_tables
from kinopt.collision.planar_bodies import PlanarBodies
from kinopt.collision.rows import BUFFER, EMPTY_ROWS
from kinopt.collision.scene import Scene, obstacle_bounds
from kinopt.errors import KinoptError
from kinopt.models.planar import PlanarArm
from kinopt.models.serial import SerialChain, z_to

if TYPE_CHECKING:
    from kinopt.models.robot import Robot

__all__ = ["ChainBodies", "as_bodies", "chain_reach", "check_q_clear", "clear_endpoints"]

# ChainBodies.refined: the finer fit of a link whose default spheres overlap an obstacle
# that its meshes clear [m] (protrusion, surface sampling).
REFINE_PROTRUSION = 0.003
REFINE_PAD = 0.001
# Each ChainBodies' refitted versions (ChainBodies.refined), kept while it lives.
_REFINED: weakref.WeakKeyDictionary[ChainBodies, dict[Any, ChainBodies]] = (
    weakref.WeakKeyDictionary()
)


@dataclass(frozen=True, eq=False)
class ChainBodies:
    """Spheres fixed to a chain's joint frames, grouped by link (see the module text).

    Attributes:
        chain: the chain.
        links: group names (robot link names).
        frame: (G,) the joint frame each group is fixed to (-1: the base, static).
        centers: (S, 3) in the URDF joint frame of its group (the frame after the joint's
            motion; the base frame for static groups) [m].
        radii: (S,) [m].
        group: (S,) group index of each sphere, in group order.
        pairs: (P, 2) group indices checked for self-collision (pairs of two static groups
            left out).
        protrusion: worst-case reach of the spheres beyond the geometry [m].
        fitted: (URDF, SRDF) whose meshes the spheres were fitted to (:meth:`for_chain`;
            None otherwise): what :meth:`refined` fits again.
    """

    chain: SerialChain
    links: tuple[str, ...]
    frame: np.ndarray
    centers: FloatArray
    radii: FloatArray
    group: np.ndarray
    pairs: np.ndarray
    protrusion: float
    fitted: tuple[Path, Path | None] | None = None

    @classmethod
    def from_model(
        cls, model: CollisionModel, robot: Robot, chain: SerialChain, q: Any = None
    ) -> ChainBodies:
        """Attach a robot's collision model to one of its chains.

        Each link's spheres go to the deepest chain joint on its path to the root; the
        robot's other joints are held at ``q`` (robot configuration; default: its neutral
        configuration), so e.g. a gripper's fingers ride on the last joint, as at q.
        """
        model.check_robot(robot)
        index = {name: k for k, name in enumerate(chain.joint_names)}
        for name in chain.joint_names:
            if name not in robot.joint_names:
                raise KinoptError(f"chain joint {name!r} is not a joint of the robot")
        qr = robot.neutral() if q is None else robot.check_q(q)
        offset = 7 if robot.floating_base else 0
        qc = np.array([qr[offset + robot.joint_names.index(n)] for n in chain.joint_names])
        poses = robot.frame_poses(qr)
        base = poses[robot.frame_index(chain.base_link)]
        joint_frames = chain.joint_frames(qc)
        links = list(dict.fromkeys(model.links))
        frame = np.empty(len(links), dtype=np.int64)
        centers, radii, group = [], [], []
        for g, link in enumerate(links):
            k = -1
            for f in reversed(robot.path_joints(link)):  # the deepest chain joint above it
                if not robot.is_mimic(f) and robot.joint_of(f) in index:
                    k = index[robot.joint_of(f)]
                    break
            frame[g] = k
            owner = base if k < 0 else base @ joint_frames[k]
            c_link, r_link = model.spheres_of(link)
            world = c_link @ poses[robot.frame_index(link), :3, :3].T
            world += poses[robot.frame_index(link), :3, 3]
            centers.append((world - owner[:3, 3]) @ owner[:3, :3])
            radii.append(r_link)
            group += [g] * len(r_link)
        pos = {link: g for g, link in enumerate(links)}
        pairs = [
            (pos[a], pos[b]) for a, b in model.pairs if frame[pos[a]] >= 0 or frame[pos[b]] >= 0
        ]
        return cls(
            chain, tuple(links), frame, np.vstack(centers), np.concatenate(radii),
            np.array(group, dtype=np.int64), np.array(pairs, dtype=np.int64).reshape(-1, 2),
            model.max_protrusion,
        )  # fmt: skip

    @classmethod
    def for_chain(cls, chain: SerialChain, *, srdf: Any = None) -> ChainBodies:
        """The bodies of a chain read from a URDF file (:attr:`SerialChain.urdf`), from its
        cached collision model (:func:`~kinopt.collision.robot_collision_model`); the SRDF
        defaults to the one beside the URDF (:func:`~kinopt.collision.model.find_srdf`)."""
        from kinopt.models.robot import Robot

        if chain.urdf is None:
            raise KinoptError(
                "this chain was not read from a URDF file, so it has no collision geometry; "
                "give collision=ChainBodies.from_model(model, robot, chain)"
            )
        robot = Robot.from_urdf(chain.urdf)
        srdf = find_srdf(chain.urdf) if srdf is None else srdf
        bodies = cls.from_model(robot_collision_model(chain.urdf, robot, srdf=srdf), robot, chain)
        fitted = (Path(chain.urdf), None if srdf is None else Path(srdf))
        return dataclasses.replace(bodies, fitted=fitted)

    def refined(self, links: Sequence[str], protrusion: float = REFINE_PROTRUSION,
                pad: float = REFINE_PAD) -> ChainBodies:
        """The same bodies with these links' spheres fitted again to their meshes, reaching
        at most ``protrusion`` [m] beyond them (default 3 mm, against the 1 cm of the
        default fit; more spheres, fitted once per machine and kept on disk): where the
        default spheres overlap an obstacle that the meshes clear, e.g. a grasp a few
        millimetres from an object. KinoptError for bodies not fitted to a URDF's meshes
        (``fitted`` None)."""
        if self.fitted is None:
            raise KinoptError(
                "these collision bodies were not fitted to a URDF's meshes "
                "(ChainBodies.for_chain), so they cannot be refitted"
            )
        from kinopt.models.robot import Robot

        urdf, srdf = self.fitted
        chosen = tuple(sorted(links))
        key = (chosen, protrusion, pad)
        done = _REFINED.setdefault(self, {})
        if key in done:
            return done[key]
        robot = Robot.from_urdf(urdf)
        base = robot_collision_model(urdf, robot, srdf=srdf)
        fine = build_collision_model(urdf, robot, protrusion=protrusion, pad=pad,
                                     links=list(chosen))  # fmt: skip
        names: list[str] = []
        centers, radii = [], []
        for link in dict.fromkeys(base.links):  # (the groups in the same order)
            c, r = (fine if link in chosen else base).spheres_of(link)
            names += [link] * len(r)
            centers.append(c)
            radii.append(r)
        model = CollisionModel(names, np.vstack(centers), np.concatenate(radii), base.pairs,
                               {**base.protrusion, **fine.protrusion})  # fmt: skip
        out = dataclasses.replace(ChainBodies.from_model(model, robot, self.chain),
                                  fitted=self.fitted)  # fmt: skip
        done[key] = out
        return out

    @property
    def moving(self) -> np.ndarray:
        """Indices of the groups some chain joint moves (the ones checked against a scene)."""
        return np.flatnonzero(self.frame >= 0)

    def rows(self, scene: Scene, self_collision: bool) -> int:
        """How many clearance rows a solve appends: one per moving link (0 if there is
        nothing to check)."""
        if not len(scene) and not (self_collision and len(self.pairs)):
            return 0
        return len(self.moving)

    def kernel_data(self, scene: Scene, margin: float, self_collision: bool) -> ChainCollision:
        """The :class:`~kinopt.collision.chain_rows.ChainCollision` of
        :func:`chain_clearance_rows`: centers re-expressed in the
        chain's z-aligned joint frames, bounding spheres per group."""
        local, spans, bounds = self._local
        row_of = np.full(len(self.links), -1, dtype=np.int64)
        row_of[self.moving] = np.arange(len(self.moving))
        moving = self.moving if len(scene) else np.zeros(0, dtype=np.int64)
        pairs = self.pairs if self_collision else np.zeros((0, 2), dtype=np.int64)
        order, cluster_span, cluster_bounds, group_clusters = self._clusters
        tables = self._pair_tables if self_collision else no_tables()
        return ChainCollision(
            row_of=row_of, group_frame=self.frame, group_span=spans,
            moving=moving.astype(np.int64), pairs=np.ascontiguousarray(pairs),
            centers=np.ascontiguousarray(local), radii=self.radii, bounds=bounds,
            obstacles=np.ascontiguousarray(scene.rows) if len(scene) else EMPTY_ROWS,
            floats=np.array([margin, margin + BUFFER]),
            obstacle_bounds=obstacle_bounds(scene.rows) if len(scene) else np.zeros((0, 4)),
            order=order, cluster_span=cluster_span, cluster_bounds=cluster_bounds,
            group_clusters=group_clusters, pair_rows=tables[0], pair_values=tables[1],
            pair_masks=tables[2],
        )  # fmt: skip

    @cached_property
    def _local(self) -> tuple[FloatArray, np.ndarray, FloatArray]:
        """The centers in the chain's z-aligned joint frames (S, 3), each group's span of
        them (G, 2) and its bounding sphere (G, 4) there."""
        aligned = [z_to(a) for a in self.chain.kernel_data[1]]
        local = np.array([
            c if self.frame[g] < 0 else aligned[self.frame[g]].T @ c
            for c, g in zip(self.centers, self.group, strict=True)
        ])  # fmt: skip
        spans = np.zeros((len(self.links), 2), dtype=np.int64)
        bounds = np.zeros((len(self.links), 4))
        for g in range(len(self.links)):
            idx = np.flatnonzero(self.group == g)
            spans[g] = idx[0], idx[-1] + 1
            bounds[g] = bounding_sphere(local[idx], self.radii[idx])
        return np.ascontiguousarray(local), spans, bounds

    @cached_property
    def _pair_tables(self) -> tuple[FloatArray, FloatArray, np.ndarray]:
        """The lookup tables of :attr:`pairs` (:mod:`~kinopt.collision.pairtable`)."""
        local, spans, bounds = self._local
        return pair_tables(self.chain.fk_data, self.chain.lower, self.chain.upper, local,
                           self.radii, self.frame, spans, bounds, self.pairs,
                           chain_reach(self))  # fmt: skip

    @cached_property
    def _clusters(self) -> tuple[np.ndarray, np.ndarray, FloatArray, np.ndarray]:
        local, spans, _ = self._local
        return sphere_clusters(local, self.radii, spans)

    def clear_mask(self, configs: FloatArray, coll: Any, rows: int) -> np.ndarray:
        """(M,) True where a configuration (M, n) is at least the margin clear (coll: this body
        set's kernel_data)."""
        frames, types = self.chain.fk_data
        return chain_clear_mask(frames, types, np.ascontiguousarray(configs), coll, rows)

    def world_spheres(self, q: Any) -> FloatArray:
        """(S, 4) sphere centers in the base frame [m] and radii at chain configuration q,
        with NumPy (the independent re-check of the compiled rows)."""
        frames = self.chain.joint_frames(q)
        out = np.empty((self.radii.shape[0], 4))
        for s, g in enumerate(self.group):
            k = self.frame[g]
            t = np.eye(4) if k < 0 else frames[k]
            out[s, :3] = t[:3, :3] @ self.centers[s] + t[:3, 3]
        out[:, 3] = self.radii
        return out

    def closest_points(
        self, q: Any, scene: Scene, self_collision: bool = True
    ) -> tuple[str, float, FloatArray, FloatArray]:
        """(name, distance [m], point on the robot, point on the obstacle or other link) of
        the closest pair at q (the points on the spheres' and obstacle's surfaces)."""
        spheres = self.world_spheres(q)
        best: tuple[str, float, FloatArray, FloatArray] = ("", np.inf, np.zeros(3), np.zeros(3))
        if len(scene):
            d, grad = scene.distances(spheres[:, :3], spheres[:, 3])
            for g in self.moving:
                idx = np.flatnonzero(self.group == g)
                s, o = np.unravel_index(np.argmin(d[idx]), d[idx].shape)
                s = idx[s]
                if d[s, o] < best[1]:
                    c, r, n = spheres[s, :3], spheres[s, 3], grad[s, o]
                    best = (self.links[g], float(d[s, o]), c - r * n, c - (r + d[s, o]) * n)
        if self_collision:
            for a, b in self.pairs:
                sa = np.flatnonzero(self.group == a)
                sb = np.flatnonzero(self.group == b)
                ca, cb = spheres[sa, :3], spheres[sb, :3]
                gap = np.linalg.norm(ca[:, None] - cb[None], axis=2)
                gap -= spheres[sa, 3][:, None] + spheres[sb, 3][None]
                i, j = np.unravel_index(np.argmin(gap), gap.shape)
                if gap[i, j] < best[1]:
                    u = ca[i] - cb[j]
                    u = u / max(float(np.linalg.norm(u)), 1e-300)
                    pa = ca[i] - spheres[sa[i], 3] * u
                    pb = cb[j] + spheres[sb[j], 3] * u
                    best = (f"{self.links[a]}|{self.links[b]}", float(gap[i, j]), pa, pb)
        return best

    def clearances(self, q: Any, scene: Scene, self_collision: bool = True) -> dict[str, float]:
        """Smallest sphere distance [m] of each moving link to the scene (key: the link) and
        of each checked pair (key ``a|b``) at q, with NumPy."""
        spheres = self.world_spheres(q)
        out: dict[str, float] = {}
        if len(scene):
            d, _ = scene.distances(spheres[:, :3], spheres[:, 3])
            for g in self.moving:
                out[self.links[g]] = float(d[self.group == g].min())
        if self_collision:
            for a, b in self.pairs:
                sa, sb = spheres[self.group == a], spheres[self.group == b]
                gap = np.linalg.norm(sa[:, None, :3] - sb[None, :, :3], axis=2)
                gap -= sa[:, None, 3] + sb[None, :, 3]
                out[f"{self.links[a]}|{self.links[b]}"] = float(gap.min())
        return out


def as_bodies(model: Any, collision: Any) -> ChainBodies | PlanarBodies:
    """The body set of an IK model: ``collision`` itself, or the model's default (a chain's
    URDF collision model; a planar arm's links as segments)."""
    if collision is not None:
        if not isinstance(collision, ChainBodies | PlanarBodies):
            raise KinoptError(
                "collision must be a kinopt.collision.ChainBodies or PlanarBodies, got "
                f"{type(collision).__name__}"
            )
        owner = collision.chain if isinstance(collision, ChainBodies) else collision.arm
        if owner is not model:
            raise KinoptError("collision was built for another model")
        return collision
    if isinstance(model, PlanarArm):
        return PlanarBodies(model)
    if isinstance(model, SerialChain):
        return ChainBodies.for_chain(model)
    raise KinoptError(f"collision avoidance is for PlanarArm and SerialChain, got {model!r}")


def clear_endpoints(bodies: ChainBodies | PlanarBodies, scene: Scene,
                    configs: Sequence[tuple[str, FloatArray]], self_collision: bool
                    ) -> tuple[ChainBodies | PlanarBodies, str]:  # fmt: skip
    """Exact geometry where it decides: each named configuration must be collision-free;
    where a chain's spheres fitted to its URDF's meshes overlap (an obstacle, or a pair) at
    one, the links involved are fitted again, tighter (:meth:`ChainBodies.refined`), and
    checked on those: (the bodies to plan with, a note saying what was refitted, or "").
    KinoptError (:func:`check_q_clear`) for a configuration that the refined spheres (or
    bodies that cannot be refitted) still find in collision."""
    involved: dict[str, list[str]] = {}
    rows = bodies.rows(scene, self_collision)
    if rows:
        coll = bodies.kernel_data(scene, 0.0, self_collision)
        for name, q in configs:
            if bodies.clear_mask(q[None], coll, rows)[0]:
                continue
            for element, d in bodies.clearances(q, scene, self_collision).items():
                if d < 0.0:
                    for link in element.split("|"):
                        involved.setdefault(link, []).append(name)
    if not involved:
        return bodies, ""
    if isinstance(bodies, ChainBodies) and bodies.fitted is not None:
        bodies = bodies.refined(sorted(involved))
    for name, q in configs:
        check_q_clear(bodies, q, scene, name, self_collision)
    where = ", ".join(f"{link} (at {' and '.join(dict.fromkeys(names))})"
                      for link, names in involved.items())  # fmt: skip
    return bodies, (f"the spheres of {where} fitted again to within {1000 * REFINE_PROTRUSION:g} "
                    "mm of their meshes, which the default fit overlaps there")  # fmt: skip


def check_q_clear(bodies: ChainBodies | PlanarBodies, q: Any, scene: Scene, name: str,
                  self_collision: bool) -> None:  # fmt: skip
    """KinoptError if the configuration q is in collision (a distance < 0), found by the
    compiled rows (the per-link distances, for the message, only where it is)."""
    q = as_vector(q, name)
    rows = bodies.rows(scene, self_collision)
    if not rows or bodies.clear_mask(q[None], bodies.kernel_data(scene, 0.0, self_collision),
                                     rows)[0]:  # fmt: skip
        return
    d = bodies.clearances(q, scene, self_collision)
    if d:
        worst = min(d, key=d.__getitem__)
        if d[worst] < 0.0:
            reach = (f", which reach up to {bodies.protrusion:.3g} m beyond the geometry they "
                     "enclose" if isinstance(bodies, ChainBodies) and bodies.protrusion > 0
                     else "")  # fmt: skip
            raise KinoptError(
                f"{name} is in collision: {worst} overlap by {-d[worst]:.4g} m (on the "
                f"collision bodies{reach}); start from a collision-free configuration"
            )


_REACH: weakref.WeakKeyDictionary[ChainBodies, FloatArray] = weakref.WeakKeyDictionary()


def chain_reach(bodies: ChainBodies) -> FloatArray:
    r"""(S, n) R: sphere s's center moves at most :math:`\sum_j |\dot q_j| R_{sj}` [m/s].

    For a revolute joint j, the speed it gives the center c is at most the distance from c
    to j's axis, at most :math:`\|c - o_j\|`, at most the sum of the fixed offsets between
    joint frames j .. k (k the sphere's frame; a prismatic joint between adds its largest
    extension) and the center's offset in frame k, whatever q is. A prismatic joint moves
    it at speed :math:`|\dot q_j|` (R = 1); joints past k and static spheres: R = 0.
    Computed once per body set (kept while it lives; read-only).
    """
    if bodies in _REACH:
        return _REACH[bodies]
    frames, types = bodies.chain.fk_data
    n = bodies.chain.n
    ext = np.maximum(np.abs(bodies.chain.lower), np.abs(bodies.chain.upper))
    hop = np.linalg.norm(frames[:n, 9:12], axis=1) + np.where(types == 1, ext, 0.0)
    out = np.zeros((bodies.radii.shape[0], n))
    for s, g in enumerate(bodies.group):
        k = int(bodies.frame[g])
        if k < 0:
            continue
        lever = float(np.linalg.norm(bodies.centers[s]))
        for j in range(k, -1, -1):
            out[s, j] = 1.0 if types[j] == 1 else lever
            lever += hop[j]
    out.flags.writeable = False
    _REACH[bodies] = out
    return out
