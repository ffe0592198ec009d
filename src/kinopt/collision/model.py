r"""A robot's collision model: spheres fixed to its links, built from the URDF's collision
geometry, that enclose it; and the link pairs checked for self-collision.

Every sphere is fixed to a link (center in the link frame, radius); together they contain the
link's collision geometry, so a positive distance between spheres proves the geometry apart.
Each link's URDF collision geometry becomes spheres as follows:

- a **sphere** is itself (protrusion 0);
- **boxes, cylinders and meshes** are solids to which one sphere set per link is fitted
  (:mod:`kinopt.collision.spherefit`): every point of their surfaces enclosed, and no sphere
  reaching more than ``protrusion`` (default 1 cm) beyond them. The **protrusion** each link
  reports is the bound its spheres reach, r − d(c) at most (r a radius, d(c) the exact depth
  of its centre in the solid), not a sample.

Fits take seconds per link, so each link's is kept on disk (:func:`sphere_cache_dir`, keyed
on its geometry, the options and the fitter's source): once per machine.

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

import hashlib
import json
import math
import os
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np

from kinopt._jit import say
from kinopt._validate import FloatArray, as_positive_float, read_json, read_yaml
from kinopt.collision import spherefit
from kinopt.collision.spherefit import Solid, box_solid, cylinder_solid, fit_spheres, mesh_solids
from kinopt.errors import KinoptError, KinoptWarning
from kinopt.models.robot import Robot

__all__ = [
    "CollisionModel",
    "curobo_sphere_model",
    "find_srdf",
    "resolve_mesh_path",
    "robot_collision_model",
    "spherized_urdf_model",
]


@dataclass
class CollisionModel:
    """Spheres on a robot's links, and the link pairs checked for self-collision.

    Attributes:
        links: (S,) link name of each sphere.
        centers: (S, 3) in the link frame [m].
        radii: (S,) [m].
        pairs: link-name pairs checked against each other.
        protrusion: link name -> worst-case distance the link's spheres reach beyond its
            geometry [m].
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
DEFAULT_PROTRUSION = 0.01  # the most a sphere reaches beyond its link's geometry [m]
DEFAULT_PAD = 0.002  # surface sampling: every surface point within this of a sample [m]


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


def sphere_cache_dir() -> Path:
    """Where fitted sphere sets are kept between processes: ``$KINOPT_CACHE_DIR/spheres``, else
    ``$XDG_CACHE_HOME/kinopt/spheres``, else ``~/.cache/kinopt/spheres``."""
    root = os.environ.get("KINOPT_CACHE_DIR")
    if root:
        return Path(root) / "spheres"
    xdg = os.environ.get("XDG_CACHE_HOME")
    return (Path(xdg) if xdg else Path.home() / ".cache") / "kinopt" / "spheres"


# The fitter's own source is part of every key: a changed fit never reads an old one.
_FIT_SOURCE = hashlib.sha256(Path(spherefit.__file__).read_bytes()).hexdigest()


# A link's shape to fit: a description (for the cache key) and how to make its solids.
Shape = tuple[str, Callable[[], list[Solid]]]


def _link_geometry(link: Any, urdf_dir: Path, pad: float
                   ) -> tuple[list[FloatArray], list[float], list[Shape]]:  # fmt: skip
    """A URDF link's collision spheres (kept as they are) and its other shapes."""
    exact_c: list[FloatArray] = []
    exact_r: list[float] = []
    shapes: list[Shape] = []
    for col in link.collisions:
        geo = col.geometry
        origin = np.eye(4) if col.origin is None else np.asarray(col.origin, dtype=float)
        at = f"at {origin.round(12).tolist()}"
        if geo.sphere is not None:  # itself: protrusion 0
            exact_c.append(origin[:3, 3].copy())
            exact_r.append(float(geo.sphere.radius))
        elif geo.box is not None:
            size = np.asarray(geo.box.size, dtype=float)
            shapes.append((f"box {size.tolist()} {at}", partial(_box, size, pad, origin)))
        elif geo.cylinder is not None:
            rc, lc = float(geo.cylinder.radius), float(geo.cylinder.length)
            shapes.append((f"cylinder {rc!r} {lc!r} {at}", partial(_cylinder, rc, lc, pad, origin)))
        elif geo.mesh is not None:
            file = resolve_mesh_path(geo.mesh.filename, urdf_dir)
            scale = None if geo.mesh.scale is None else np.asarray(geo.mesh.scale, dtype=float)
            try:
                digest = hashlib.sha256(file.read_bytes()).hexdigest()
            except OSError as exc:
                raise KinoptError(f"mesh {str(file)!r} cannot be read: {exc}") from None
            shapes.append((f"mesh {digest} {None if scale is None else scale.tolist()} {at}",
                           partial(_mesh, file, scale, pad, origin)))  # fmt: skip
    return exact_c, exact_r, shapes


def _box(size: FloatArray, pad: float, origin: FloatArray) -> list[Solid]:
    return [box_solid(size, pad).placed(origin)]


def _cylinder(radius: float, length: float, pad: float, origin: FloatArray) -> list[Solid]:
    return [cylinder_solid(radius, length, pad).placed(origin)]


def _mesh(file: Path, scale: FloatArray | None, pad: float, origin: FloatArray) -> list[Solid]:
    return [s.placed(origin) for s in mesh_solids(_read_mesh(file, scale), pad)]


def _read_mesh(file: Path, scale: FloatArray | None) -> Any:
    """A mesh file as one trimesh, scaled; KinoptError if unreadable or empty."""
    import trimesh

    try:
        mesh = trimesh.load(file, force="mesh")
    except Exception as exc:  # trimesh raises many types for bad files
        raise KinoptError(f"mesh {str(file)!r} cannot be read: {exc}") from None
    if len(getattr(mesh, "faces", ())) == 0:
        raise KinoptError(f"mesh {str(file)!r} has no triangles")
    if scale is not None:
        mesh.apply_scale(scale)
    return mesh


class _SphereCache:
    """Fitted sphere sets on disk, one JSON file per link geometry and options (a fit of a
    Panda link takes seconds: once per machine). Unreadable entries are fitted again; an
    unwritable folder is said once on stderr and the fits stay in memory."""

    def __init__(self, what: str) -> None:
        self.what = what  # (what is fitted, for the message: "panda.urdf's links")
        self.folder = sphere_cache_dir()

    @staticmethod
    def key(shapes: list[Shape], protrusion: float, pad: float) -> str:
        """A digest of the shapes' descriptions, the options and the fitter's source."""
        text = ";".join([_FIT_SOURCE, repr(protrusion), repr(pad), *(d for d, _ in shapes)])
        return hashlib.sha256(text.encode()).hexdigest()[:32]

    def get(self, key: str) -> tuple[FloatArray, FloatArray, float] | None:
        try:
            data = json.loads((self.folder / f"{key}.json").read_text())
            centers = np.array(data["centers"], dtype=np.float64).reshape(-1, 3)
            return centers, np.array(data["radii"], dtype=np.float64), float(data["protrusion"])
        except (OSError, ValueError, KeyError, TypeError):
            return None

    def put(self, key: str, fit: tuple[FloatArray, FloatArray, float]) -> None:
        c, r, p = fit
        text = json.dumps({"centers": c.tolist(), "radii": r.tolist(), "protrusion": p})
        try:
            self.folder.mkdir(parents=True, exist_ok=True)
            tmp = self.folder / f"{key}.{os.getpid()}.tmp"
            tmp.write_text(text)
            tmp.replace(self.folder / f"{key}.json")
        except OSError as exc:
            say(f"fitted collision spheres cannot be kept in {self.folder} ({exc}); the next "
                "process fits them again", once=f"spheres {self.folder}")  # fmt: skip


def _fitted(shapes: list[Shape], protrusion: float, pad: float, cache: _SphereCache
            ) -> tuple[FloatArray, FloatArray, float]:  # fmt: skip
    """A link's fitted spheres, from the disk cache or fitted now (said on stderr)."""
    key = cache.key(shapes, protrusion, pad)
    hit = cache.get(key)
    if hit is not None:
        return hit
    say(f"fitting collision spheres to {cache.what} (once per machine: kept in "
        f"{cache.folder})", once=f"fit {cache.what}")  # fmt: skip
    fit = fit_spheres([s for _, make in shapes for s in make()], protrusion)
    cache.put(key, fit)
    return fit


# A scene's mesh obstacle is enclosed by spheres reaching at most this far beyond it [m],
# fitted with this pad (every surface point within it of a sample) [m].
MESH_PROTRUSION = 0.005
MESH_PAD = 0.002
# The most spheres a mesh obstacle may become.
MESH_SPHERES = 5000


def mesh_obstacle_spheres(ob: dict[str, Any], where: str) -> tuple[FloatArray, FloatArray]:
    """The spheres (centres (k, 3) in the mesh's own frame, radii (k,)) [m] that enclose a
    scene's mesh obstacle (:class:`~kinopt.Scene`, ``{"type": "mesh", "path": FILE}`` or
    ``"vertices"`` and ``"faces"``, optional ``"scale"`` and ``"protrusion"``): every point
    of its surface inside them, none reaching more than the protrusion (MESH_PROTRUSION)
    beyond it (the robot's fitter, :mod:`~kinopt.collision.spherefit`; kept on disk once
    per machine). KinoptError naming ``where`` for a missing or unreadable mesh."""
    import trimesh

    protrusion = as_positive_float(ob.get("protrusion", MESH_PROTRUSION), f"{where}.protrusion")
    scale = None
    if ob.get("scale") is not None:
        try:
            scale = np.broadcast_to(np.asarray(ob["scale"], dtype=np.float64), (3,)).copy()
        except (TypeError, ValueError):
            scale = np.full(3, np.nan)
        if not (np.isfinite(scale).all() and (scale > 0).all()):
            raise KinoptError(f"{where}.scale must be one positive number or three, got "
                              f"{ob['scale']!r}")  # fmt: skip
    shown = None if scale is None else scale.tolist()
    if "path" in ob:
        file = Path(str(ob["path"]))
        if not file.is_file():
            raise KinoptError(f"{where}.path {str(file)!r} is not a file")
        digest = hashlib.sha256(file.read_bytes()).hexdigest()
        mesh = _read_mesh(file, scale)
    elif "vertices" in ob and "faces" in ob:
        try:
            v = np.asarray(ob["vertices"], dtype=np.float64)
            f = np.asarray(ob["faces"], dtype=np.int64)
        except (TypeError, ValueError):
            v, f = np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64)
        if (v.ndim != 2 or v.shape[1] != 3 or not np.isfinite(v).all() or f.ndim != 2
                or f.shape[1] != 3 or f.shape[0] == 0 or f.min() < 0
                or f.max() >= v.shape[0]):  # fmt: skip
            raise KinoptError(f"{where} needs finite vertices (k, 3) and faces (m, 3) of "
                              "vertex indices in range")  # fmt: skip
        digest = hashlib.sha256(v.tobytes() + f.tobytes()).hexdigest()
        mesh = trimesh.Trimesh(v, f, process=False)
        if scale is not None:
            mesh.apply_scale(scale)
    else:
        raise KinoptError(f"{where} (mesh) needs a 'path', or 'vertices' and 'faces'")
    shape: Shape = (f"obstacle mesh {digest} {shown}",
                    partial(mesh_solids, mesh, MESH_PAD))  # fmt: skip
    centers, radii, _ = _fitted([shape], protrusion, MESH_PAD,
                                _SphereCache("the scene's mesh obstacles"))  # fmt: skip
    if radii.shape[0] > MESH_SPHERES:
        raise KinoptError(f"{where} needs {radii.shape[0]} spheres (more than {MESH_SPHERES}: "
                          "it is large, or flat or thin, for the 2 mm sampling); give it as "
                          "boxes, or a point cloud")  # fmt: skip
    return centers, radii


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
    protrusion: float = DEFAULT_PROTRUSION,
    pad: float = DEFAULT_PAD,
    links: Sequence[str] | None = None,
) -> CollisionModel:
    """The collision model of a URDF file (see the module text).

    protrusion: the most any sphere may reach beyond the link's collision geometry [m];
    pad: the surface sampling (every surface point within pad of a sample) [m], < protrusion/2;
    links: only these links (default: every link with collision geometry).
    """
    protrusion = as_positive_float(protrusion, "protrusion")
    pad = as_positive_float(pad, "pad")
    if not pad < 0.5 * protrusion:
        raise KinoptError(f"pad must be < protrusion / 2 = {0.5 * protrusion:g} m; got {pad:g}")
    from kinopt.models.urdf import load_urdf

    path = Path(urdf)
    model = load_urdf(path).robot
    cache = _SphereCache(f"{path.name}'s links")
    wanted = None if links is None else set(links)
    names: list[str] = []
    centers: list[FloatArray] = []
    radii: list[FloatArray] = []
    protrusion_of: dict[str, float] = {}
    for link in model.links:
        if wanted is not None and link.name not in wanted:
            continue
        exact_c, exact_r, shapes = _link_geometry(link, path.parent, pad)
        if not shapes and not exact_r:
            continue
        c, r, p = _fitted(shapes, protrusion, pad, cache) if shapes else (
            np.empty((0, 3)), np.empty(0), 0.0)  # fmt: skip
        c = np.vstack([np.array(exact_c).reshape(-1, 3), c])
        r = np.concatenate([np.array(exact_r), r])
        names.extend([link.name] * len(r))
        centers.append(c)
        radii.append(r)
        protrusion_of[link.name] = float(p)
    if not names:
        raise KinoptError(f"{path.name} has no collision geometry for the links asked for")
    return _with_pairs(names, np.vstack(centers), np.concatenate(radii), protrusion_of, model,
                       robot, srdf)  # fmt: skip


def _with_pairs(names: list[str], centers: FloatArray, radii: FloatArray,
                protrusion: dict[str, float], urdf_model: Any, robot: Robot,
                srdf: str | Path | None) -> CollisionModel:  # fmt: skip
    """The model of these spheres with its self-collision pairs (see the module text)."""
    disabled = _srdf_disabled(srdf) if srdf is not None else set()
    body = _rigid_bodies([(j.parent, j.child, j.type) for j in urdf_model.joints])
    adjacent = {frozenset((body(j.parent), body(j.child))) for j in urdf_model.joints}
    present = sorted(set(names), key=names.index)
    pairs = [
        (a, b)
        for i, a in enumerate(present)
        for b in present[i + 1 :]
        if body(a) != body(b)
        and frozenset((body(a), body(b))) not in adjacent
        and frozenset((a, b)) not in disabled
    ]
    out = CollisionModel(names, centers, radii, pairs, protrusion)
    out.check_robot(robot)
    out.pairs = _sampled_pairs(out, robot, keep_colliding=srdf is not None)
    return out


def spherized_urdf_model(spheres_urdf: str | Path, robot: Robot, *,
                         srdf: str | Path | None = None) -> CollisionModel:  # fmt: skip
    """A sphere set kept in a URDF whose collision geometry is spheres (a "spherized" URDF,
    as VAMP ships its robots' models), for a robot with the same links. Spheres are taken as
    they are; a link with another kind of collision geometry is refused. Protrusion is not
    known (the file holds no meshes): the model's ``protrusion`` is empty."""
    from kinopt.models.urdf import load_urdf

    path = Path(spheres_urdf)
    model = load_urdf(path).robot
    names: list[str] = []
    centers: list[FloatArray] = []
    radii: list[float] = []
    for link in model.links:
        for col in link.collisions:
            if col.geometry.sphere is None:
                raise KinoptError(
                    f"{path.name}: link {link.name!r} has collision geometry that is not a "
                    "sphere (a spherized URDF holds spheres)"
                )
            origin = np.eye(4) if col.origin is None else np.asarray(col.origin, dtype=float)
            names.append(link.name)
            centers.append(origin[:3, 3])
            radii.append(float(col.geometry.sphere.radius))
    if not names:
        raise KinoptError(f"{path.name} has no collision spheres")
    return _with_pairs(names, np.array(centers), np.array(radii), {}, model, robot, srdf)


def curobo_sphere_model(spheres_yaml: str | Path, robot: Robot, *,
                        srdf: str | Path | None = None) -> CollisionModel:  # fmt: skip
    """A sphere set in cuRobo's YAML (``collision_spheres: {link: [{center: [x, y, z],
    radius: r}, ...]}``, at the top or under ``robot_cfg.kinematics``) for a robot loaded from
    a URDF (its links and joints decide the pairs). Protrusion is not known: empty."""
    if robot.urdf is None:
        raise KinoptError("curobo_sphere_model needs a robot loaded from a URDF (Robot."
                          "from_urdf): its joints decide the self-collision pairs")  # fmt: skip
    path = Path(spheres_yaml)
    data = read_yaml(path, "sphere file")
    if isinstance(data, dict) and "robot_cfg" in data:
        data = (data.get("robot_cfg") or {}).get("kinematics") or {}
    table = data.get("collision_spheres") if isinstance(data, dict) else None
    if not isinstance(table, dict) or not table:
        raise KinoptError(f"{path.name}: expected 'collision_spheres: {{link: [{{center: "
                          "[x, y, z], radius: r}, ...]}}' (cuRobo's sphere file)")  # fmt: skip
    names: list[str] = []
    centers: list[FloatArray] = []
    radii: list[float] = []
    for link, spheres in table.items():
        for k, sphere in enumerate(spheres or []):
            try:
                center = np.asarray(sphere["center"], dtype=np.float64).reshape(3)
                radius = float(sphere["radius"])
            except (KeyError, TypeError, ValueError):
                raise KinoptError(f"{path.name}: sphere {k} of link {link!r} needs 'center' "
                                  "[x, y, z] and 'radius'") from None  # fmt: skip
            if not (np.isfinite(center).all() and math.isfinite(radius) and radius > 0.0):
                raise KinoptError(f"{path.name}: sphere {k} of link {link!r} needs a finite "
                                  f"center and a radius > 0; got {radius!r}")  # fmt: skip
            names.append(str(link))
            centers.append(center)
            radii.append(radius)
    from kinopt.models.urdf import load_urdf

    model = load_urdf(robot.urdf).robot
    return _with_pairs(names, np.array(centers), np.array(radii), {}, model, robot, srdf)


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
    index = np.array([robot.frame_index(name) for name in model.links], dtype=np.int64)
    poses = np.stack([robot.frame_poses(q)[index] for q in configs])  # (K, S, 4, 4)
    spheres = np.empty((len(configs), len(model.links), 4))  # (K, S, 4): world centre, radius
    spheres[..., :3] = np.einsum("ksij,sj->ksi", poses[..., :3, :3], model.centers)
    spheres[..., :3] += poses[..., :3, 3]
    spheres[..., 3] = model.radii
    hits = np.zeros((len(model.pairs), len(configs)), dtype=bool)
    bound = {}  # each link's bounding sphere at every configuration: (K, 3) centre, radius
    for link in set(names):
        mine = spheres[:, names == link]
        mid = mine[:, :, :3].mean(axis=1)
        reach = np.linalg.norm(mine[:, :, :3] - mid[:, None], axis=2) + mine[:, :, 3]
        bound[link] = (mid, reach.max(axis=1))
    for p, (a, b) in enumerate(model.pairs):  # every configuration at once
        near = np.flatnonzero(np.linalg.norm(bound[a][0] - bound[b][0], axis=1)
                              < bound[a][1] + bound[b][1])  # fmt: skip
        sa, sb = spheres[near][:, names == a], spheres[near][:, names == b]
        gap = np.linalg.norm(sa[:, :, None, :3] - sb[:, None, :, :3], axis=3)
        depth = gap - sa[:, :, None, 3] - sb[:, None, :, 3]
        hits[p, near] = depth.min(axis=(1, 2)) < 0.0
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
    protrusion: float = DEFAULT_PROTRUSION,
    pad: float = DEFAULT_PAD,
) -> CollisionModel:
    """:func:`build_collision_model`, cached per (URDF file and its modification time, SRDF,
    options) for the process (each link's fitted spheres are kept on disk too, in
    :func:`sphere_cache_dir`); the robot defaults to ``Robot.from_urdf(urdf)``."""
    path = Path(urdf).resolve()
    try:
        stamp = path.stat().st_mtime_ns
    except OSError as exc:
        raise KinoptError(f"urdf {str(urdf)!r} cannot be read: {exc}") from None
    key = (str(path), stamp, None if srdf is None else str(srdf), protrusion, pad)
    if key not in _CACHE:
        rob = Robot.from_urdf(path) if robot is None else robot
        _CACHE[key] = build_collision_model(path, rob, srdf=srdf, protrusion=protrusion, pad=pad)
    return _CACHE[key]
