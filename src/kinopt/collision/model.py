r"""A robot's collision model: spheres fixed to its links, built from the URDF's collision
geometry, that enclose it; and the link pairs checked for self-collision.

Every sphere is fixed to a link (center in the link frame, radius); together they contain the
link's collision geometry, so a positive distance between spheres proves the geometry apart.
How each URDF geometry becomes spheres, and the worst-case **protrusion** (how far the spheres
reach beyond the geometry) that each link reports:

- **sphere**: itself (protrusion 0);
- **box** (sides a, b, c): a grid of :math:`n_a n_b n_c` equal cells, each in the sphere
  through its corners, :math:`n_i = \lceil a_i / s \rceil` with s the shortest side (so cells
  are near cubes); protrusion :math:`r - \min(\text{cell}) / 2` with r the cells' radius;
- **cylinder** (radius R, length L): :math:`n = \lceil L / R \rceil` spheres on the axis,
  radius :math:`\sqrt{R^2 + (L/2n)^2}`; protrusion that radius minus :math:`\min(R, L/2n)`;
- **mesh**: points on its surface (vertices and random samples; h the farthest any surface
  point lies from them), covered by
  :math:`k = \min(k_{max}, \lceil V_{box} / \text{resolution}^3 \rceil)` spheres (V_box
  the volume of the mesh's bounding box)
  h (so the mesh between samples is covered): the centres are the k-means clusters of the
  mesh's filled voxels (inside the body), each surface point goes to its nearest centre, and
  each sphere's radius is its farthest point's distance plus the covering pad h. Protrusion:
  the farthest point of the spheres' outer surface (sampled) from the mesh surface, an upper
  bound.

Self-collision pairs: all pairs of links with spheres, less those fixed to each other (one
rigid body through fixed joints, as a hand and its fixed finger tips) and those whose rigid
bodies a single joint joins (adjacent), less the SRDF's ``disable_collisions`` pairs when an
SRDF is given; without one, less the pairs in collision at the neutral configuration or in
95 % of 500 seeded random ones (their spheres overlap by design). With an SRDF, a pair it
leaves that overlaps at every one of those configurations is dropped too, with a
:class:`~kinopt.errors.KinoptWarning` that names it (no configuration could clear it).

The model is plain data (:meth:`to_dict`, :meth:`save`, :meth:`load` as JSON) that users can
inspect and edit; :func:`robot_collision_model` caches it per URDF file and options.
"""

from __future__ import annotations

import json
import math
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from kinopt._validate import FloatArray, read_json
from kinopt.errors import KinoptError, KinoptWarning
from kinopt.models.robot import Robot

__all__ = ["CollisionModel", "find_srdf", "resolve_mesh_path", "robot_collision_model"]


@dataclass
class CollisionModel:
    """Spheres on a robot's links, and the link pairs checked for self-collision.

    Attributes:
        links: (S,) link name of each sphere; centers: (S, 3) in the link frame [m];
        radii: (S,) [m]; pairs: link-name pairs checked against each other; protrusion: link
        name -> worst-case distance the link's spheres reach beyond its geometry [m].
    """

    links: list[str]
    centers: FloatArray
    radii: FloatArray
    pairs: list[tuple[str, str]] = field(default_factory=list)
    protrusion: dict[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.centers = np.asarray(self.centers, dtype=np.float64).reshape(-1, 3)
        self.radii = np.asarray(self.radii, dtype=np.float64).reshape(-1)
        if not (len(self.links) == self.centers.shape[0] == self.radii.shape[0]):
            raise KinoptError(
                f"a collision model needs one link, center and radius per sphere; got "
                f"{len(self.links)} links, {self.centers.shape[0]} centers, "
                f"{self.radii.shape[0]} radii"
            )
        if not (np.isfinite(self.centers).all() and np.isfinite(self.radii).all()):
            raise KinoptError("collision sphere centers and radii must be finite")
        if (self.radii <= 0.0).any():
            raise KinoptError("collision sphere radii must be > 0")
        with_spheres = set(self.links)
        for a, b in self.pairs:
            if a not in with_spheres or b not in with_spheres or a == b:
                raise KinoptError(
                    f"self-collision pair ({a!r}, {b!r}) must join two different links "
                    "that have spheres"
                )

    @property
    def max_protrusion(self) -> float:
        """The largest protrusion over all links [m]."""
        return max(self.protrusion.values(), default=0.0)

    def spheres_of(self, link: str) -> tuple[FloatArray, FloatArray]:
        """(centers (k, 3), radii (k,)) of one link's spheres."""
        mask = np.array([name == link for name in self.links], dtype=bool)
        return self.centers[mask], self.radii[mask]

    def world_spheres(self, robot: Robot, q: Any) -> FloatArray:
        """(S, 4) sphere centers in the world [m] and radii at q."""
        poses = robot.frame_poses(q)
        index = np.array([robot.frame_index(name) for name in self.links], dtype=np.int64)
        out = np.empty((len(self.links), 4))
        rot = poses[index, :3, :3]
        out[:, :3] = np.einsum("sij,sj->si", rot, self.centers) + poses[index, :3, 3]
        out[:, 3] = self.radii
        return out

    def check_robot(self, robot: Robot) -> None:
        """KinoptError unless every link of the model is a frame of ``robot``."""
        for name in sorted(set(self.links)):
            robot.frame_index(name)

    def to_dict(self) -> dict[str, Any]:
        return {
            "spheres": [
                {"link": link, "center": c.tolist(), "radius": float(r)}
                for link, c, r in zip(self.links, self.centers, self.radii, strict=True)
            ],
            "pairs": [list(p) for p in self.pairs],
            "protrusion": dict(self.protrusion),
        }

    @classmethod
    def from_dict(cls, data: Any) -> CollisionModel:
        try:
            spheres = data["spheres"]
            return cls(
                links=[str(s["link"]) for s in spheres],
                centers=np.array([s["center"] for s in spheres], dtype=np.float64),
                radii=np.array([s["radius"] for s in spheres], dtype=np.float64),
                pairs=[(str(a), str(b)) for a, b in data.get("pairs", [])],
                protrusion={str(k): float(v) for k, v in data.get("protrusion", {}).items()},
            )
        except (KeyError, TypeError, ValueError) as exc:
            raise KinoptError(
                "a collision model is {'spheres': [{'link', 'center', 'radius'}, ...], "
                f"'pairs': [[a, b], ...], 'protrusion': {{link: m}}}}; {exc!r}"
            ) from None

    def save(self, path: str | Path) -> None:
        """Write the model as JSON."""
        Path(path).write_text(json.dumps(self.to_dict(), indent=1))

    @classmethod
    def load(cls, path: str | Path) -> CollisionModel:
        """Read a model written by :meth:`save`; KinoptError if unreadable or malformed."""
        return cls.from_dict(read_json(path, "collision model"))


# --- building ----------------------------------------------------------------------------------
def resolve_mesh_path(filename: str, urdf_dir: Path) -> Path:
    """The file of a URDF mesh reference: ``package://PKG/REST`` is looked up in the URDF's
    folder and its ancestors (a folder named PKG, or a PKG folder inside one); ``file://``
    and relative paths are taken from the URDF's folder."""
    if filename.startswith("package://"):
        package, _, rest = filename[len("package://") :].partition("/")
        for folder in [urdf_dir, *urdf_dir.parents]:
            for candidate in (folder / rest if folder.name == package else None,
                              folder / package / rest):  # fmt: skip
                if candidate is not None and candidate.is_file():
                    return candidate
        raise KinoptError(f"mesh {filename!r} not found in {urdf_dir} or its parent folders")
    if filename.startswith("file://"):
        filename = filename[len("file://") :]
    path = Path(filename)
    path = path if path.is_absolute() else urdf_dir / path
    if not path.is_file():
        raise KinoptError(f"mesh {filename!r} not found (looked for {path})")
    return path


def _box_spheres(size: FloatArray) -> tuple[FloatArray, FloatArray, float]:
    side = float(np.min(size))
    counts = np.maximum(1, np.ceil(size / side - 1e-9)).astype(int)
    cell = size / counts
    radius = 0.5 * float(np.linalg.norm(cell))
    axes = [(np.arange(n) + 0.5) * c - 0.5 * s for n, c, s in zip(counts, cell, size, strict=True)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    return grid, np.full(grid.shape[0], radius), radius - 0.5 * float(cell.min())


def _cylinder_spheres(radius: float, length: float) -> tuple[FloatArray, FloatArray, float]:
    n = max(1, math.ceil(length / radius - 1e-9))
    half = 0.5 * length / n
    rho = math.hypot(radius, half)
    z = (np.arange(n) + 0.5) * (length / n) - 0.5 * length
    centers = np.column_stack([np.zeros(n), np.zeros(n), z])
    return centers, np.full(n, rho), rho - min(radius, half)


def _mesh_spheres(
    mesh: Any, resolution: float, max_spheres: int
) -> tuple[FloatArray, FloatArray, float]:
    """Spheres enclosing a trimesh (its frame): k-means over surface samples."""
    import trimesh
    from scipy.cluster.vq import kmeans2

    extent = float(np.max(mesh.extents))
    spacing = max(extent / 40.0, 1e-4)
    count = int(min(20_000, max(200, mesh.area / spacing**2)))
    samples, _ = trimesh.sample.sample_surface(mesh, count, seed=0)
    from scipy.spatial import cKDTree

    points = np.vstack([np.asarray(mesh.vertices), samples])
    # the farthest any surface point lies from its nearest sample: the covering pad
    probe, _ = trimesh.sample.sample_surface(mesh, 4000, seed=1)
    tree = cKDTree(points)
    pad = float(tree.query(probe)[0].max())
    k = int(min(max_spheres, max(1, math.ceil(float(np.prod(mesh.extents)) / resolution**3))))
    # centers inside the body (k-means of its filled voxels), so each sphere reaches the
    # surface from within instead of bulging out of one side of it
    try:
        inner = np.asarray(mesh.voxelized(pitch=extent / 30.0).fill().points)
    except Exception:  # a mesh trimesh cannot voxelize: cluster its surface instead
        inner = points
    if inner.shape[0] < k:
        inner = points
    if k == 1:
        centers = inner.mean(axis=0, keepdims=True)
    else:
        centers, _ = kmeans2(inner, k, minit="++", seed=0)
    labels = cKDTree(centers).query(points)[1]
    keep, radii = [], []
    for i in range(centers.shape[0]):
        mine = points[labels == i]
        if mine.shape[0] == 0:
            continue
        keep.append(i)
        radii.append(float(np.linalg.norm(mine - centers[i], axis=1).max()) + pad)
    centers = centers[keep]
    radii_arr = np.array(radii)
    # protrusion: the spheres' outer surface (points inside no other sphere), from the mesh
    golden = np.pi * (3.0 - np.sqrt(5.0))
    m = 200
    t = np.arange(m) + 0.5
    zs = 1.0 - 2.0 * t / m
    unit = np.column_stack(
        [np.sqrt(1 - zs**2) * np.cos(golden * t), np.sqrt(1 - zs**2) * np.sin(golden * t), zs]
    )
    shell = (centers[:, None, :] + radii_arr[:, None, None] * unit[None]).reshape(-1, 3)
    d = np.linalg.norm(shell[:, None, :] - centers[None], axis=2) - radii_arr[None]
    outer = shell[(d < -1e-9).sum(axis=1) == 0]
    if outer.shape[0] == 0:
        outer = shell
    _, distance, _ = trimesh.proximity.closest_point(mesh, outer)
    return centers, radii_arr, float(np.max(distance))


def _transform(t: FloatArray, centers: FloatArray) -> FloatArray:
    return np.asarray(centers @ t[:3, :3].T + t[:3, 3])


def _srdf_disabled(srdf: str | Path) -> set[frozenset[str]]:
    import xml.etree.ElementTree as ET

    try:
        root = ET.parse(srdf).getroot()
    except (OSError, ET.ParseError) as exc:
        raise KinoptError(f"srdf {str(srdf)!r} cannot be read: {exc}") from None
    return {
        frozenset((str(d.get("link1")), str(d.get("link2"))))
        for d in root.iter("disable_collisions")
    }


def build_collision_model(
    urdf: str | Path,
    robot: Robot,
    *,
    srdf: str | Path | None = None,
    resolution: float = 0.05,
    max_spheres: int = 32,
    links: Sequence[str] | None = None,
) -> CollisionModel:
    """The collision model of a URDF file (see the module text).

    resolution: target sphere spacing on meshes [m]; max_spheres: per mesh; links: only
    these links (default: every link with collision geometry).
    """
    import trimesh

    from kinopt.models.urdf import load_urdf

    path = Path(urdf)
    model = load_urdf(path).robot
    wanted = None if links is None else set(links)
    names: list[str] = []
    centers: list[FloatArray] = []
    radii: list[FloatArray] = []
    protrusion: dict[str, float] = {}
    for link in model.links:
        if wanted is not None and link.name not in wanted:
            continue
        for col in link.collisions:
            geo = col.geometry
            origin = np.eye(4) if col.origin is None else np.asarray(col.origin, dtype=float)
            if geo.sphere is not None:
                c, r, p = np.zeros((1, 3)), np.array([float(geo.sphere.radius)]), 0.0
            elif geo.box is not None:
                c, r, p = _box_spheres(np.asarray(geo.box.size, dtype=float))
            elif geo.cylinder is not None:
                c, r, p = _cylinder_spheres(float(geo.cylinder.radius), float(geo.cylinder.length))
            elif geo.mesh is not None:
                file = resolve_mesh_path(geo.mesh.filename, path.parent)
                try:
                    mesh = trimesh.load(file, force="mesh")
                except Exception as exc:  # trimesh raises many types for bad files
                    raise KinoptError(f"mesh {str(file)!r} cannot be read: {exc}") from None
                if geo.mesh.scale is not None:
                    mesh.apply_scale(np.asarray(geo.mesh.scale, dtype=float))
                c, r, p = _mesh_spheres(mesh, resolution, max_spheres)
            else:
                continue
            names.extend([link.name] * len(r))
            centers.append(_transform(origin, c))
            radii.append(r)
            protrusion[link.name] = max(protrusion.get(link.name, 0.0), float(p))
    if not names:
        raise KinoptError(f"{path.name} has no collision geometry for the links asked for")
    disabled = _srdf_disabled(srdf) if srdf is not None else set()
    body = _rigid_bodies([(j.parent, j.child, j.type) for j in model.joints])
    adjacent = {frozenset((body(j.parent), body(j.child))) for j in model.joints}
    present = sorted(set(names), key=names.index)
    pairs = [
        (a, b)
        for i, a in enumerate(present)
        for b in present[i + 1 :]
        if body(a) != body(b)
        and frozenset((body(a), body(b))) not in adjacent
        and frozenset((a, b)) not in disabled
    ]
    out = CollisionModel(names, np.vstack(centers), np.concatenate(radii), pairs, protrusion)
    out.check_robot(robot)
    out.pairs = _sampled_pairs(out, robot, keep_colliding=srdf is not None)
    return out


def _rigid_bodies(joints: Sequence[tuple[str, str, str]]) -> Callable[[str], str]:
    """The rigid body of each link: joints (parent, child, type) whose type is "fixed" weld
    their links into one body, named by one of its links (union-find)."""
    root: dict[str, str] = {}

    def find(link: str) -> str:
        while root.get(link, link) != link:
            link = root[link]
        return link

    for parent, child, kind in joints:
        if kind == "fixed":
            a, b = find(parent), find(child)
            if a != b:
                root[b] = a
    return find


# Pair filtering without an SRDF: samples, and the fraction of them in collision above
# which a pair counts as always touching (its geometry overlaps by design).
PAIR_SAMPLES = 500
ALWAYS_COLLIDING = 0.95


def _sampled_pairs(model: CollisionModel, robot: Robot, *, keep_colliding: bool
                   ) -> list[tuple[str, str]]:  # fmt: skip
    """The model's pairs less those in collision at the robot's neutral configuration or in
    at least 95 % of 500 seeded random configurations (as MoveIt's setup assistant does);
    with ``keep_colliding`` (an SRDF chose the pairs), less only those in collision at all
    of them, each named in a warning."""
    rng = np.random.default_rng(0)
    lo = np.where(np.isfinite(robot.lower), robot.lower, -np.pi)
    hi = np.where(np.isfinite(robot.upper), robot.upper, np.pi)
    configs = [robot.neutral()] + [robot.neutral() for _ in range(PAIR_SAMPLES)]
    offset = 7 if robot.floating_base else 0
    for q in configs[1:]:
        q[offset:] = rng.uniform(lo[offset:], hi[offset:])
    names = np.array(model.links)
    spheres = np.stack([model.world_spheres(robot, q) for q in configs])  # (K, S, 4)
    hits = np.zeros((len(model.pairs), len(configs)), dtype=bool)
    for p, (a, b) in enumerate(model.pairs):  # every configuration at once
        sa, sb = spheres[:, names == a], spheres[:, names == b]
        gap = np.linalg.norm(sa[:, :, None, :3] - sb[:, None, :, :3], axis=3)
        depth = gap - sa[:, :, None, 3] - sb[:, None, :, 3]
        hits[p] = depth.min(axis=(1, 2)) < 0.0
    if not keep_colliding:
        return [
            pair for p, pair in enumerate(model.pairs)
            if not hits[p, 0] and hits[p, 1:].mean() < ALWAYS_COLLIDING
        ]  # fmt: skip
    for always in np.flatnonzero(hits.all(axis=1)):
        a, b = model.pairs[int(always)]
        warnings.warn(
            f"self-collision pair ({a!r}, {b!r}) overlaps in the sphere model at every one of "
            f"{len(configs)} sampled configurations, so no configuration could clear it; "
            "dropped (disable it in the SRDF to silence this)", KinoptWarning, stacklevel=4,
        )  # fmt: skip
    return [pair for p, pair in enumerate(model.pairs) if not hits[p].all()]


def find_srdf(urdf: str | Path) -> Path | None:
    """The SRDF beside a URDF in the ROS package layout (``<pkg>/urdf/<name>.urdf`` ->
    ``<pkg>/srdf/<name>.srdf``, as example-robot-data ships them), or None."""
    path = Path(urdf)
    candidate = path.parent.parent / "srdf" / f"{path.stem}.srdf"
    return candidate if candidate.is_file() else None


_CACHE: dict[tuple[Any, ...], CollisionModel] = {}


def robot_collision_model(
    urdf: str | Path,
    robot: Robot | None = None,
    *,
    srdf: str | Path | None = None,
    resolution: float = 0.05,
    max_spheres: int = 32,
) -> CollisionModel:
    """:func:`build_collision_model`, cached per (URDF file and its modification time, SRDF,
    options) for the process; the robot defaults to ``Robot.from_urdf(urdf)``."""
    path = Path(urdf).resolve()
    try:
        stamp = path.stat().st_mtime_ns
    except OSError as exc:
        raise KinoptError(f"urdf {str(urdf)!r} cannot be read: {exc}") from None
    key = (str(path), stamp, None if srdf is None else str(srdf), resolution, max_spheres)
    if key not in _CACHE:
        rob = Robot.from_urdf(path) if robot is None else robot
        _CACHE[key] = build_collision_model(
            path, rob, srdf=srdf, resolution=resolution, max_spheres=max_spheres
        )
    return _CACHE[key]
