r"""Sphere sets fitted to a link's solids: the whole surface enclosed, and no sphere reaching
more than a stated **protrusion** δ beyond the solids.

The fit is a covering problem, solved greedily and then tightened:

1. **Surface samples** s with a pad h: every point of a solid's surface lies within h of a
   sample. A mesh's triangles are subdivided until every edge is at most e, and its vertices
   are the samples (h = e/√3: no point of a triangle with edges ≤ e is farther than that from
   its nearest corner); a cylinder's side and caps are sampled on grids whose cells have a
   diagonal ≤ 2h.
2. **Candidates**: interior points c (points of the solid's medial axis found by shrinking
   balls, and points just inside the surface along its inward normals), each with its depth
   d(c), the exact distance to the solid's surface (to the nearest triangle, plane or side).
   The candidate sphere has radius r = d(c) + δ. Since the ball of radius d(c)
   about c lies in the solid, every point of the sphere lies within r − d(c) = δ of the
   solid: **protrusion ≤ r − d(c)**, a bound, not a sample.
3. A sample s is **covered** by a sphere when |s − c| ≤ r − h, so its whole h-neighbourhood
   is inside the sphere; covering every sample encloses the whole surface.
4. **Greedy set cover** (lazy: a candidate's gain only falls as samples get covered): take
   the candidate that covers the most uncovered samples, until all are covered. A sample no
   candidate can cover (a sliver thinner than the pad) gets a sphere of radius 2h about
   itself (protrusion ≤ 2h).
5. **Tighten**: each sphere, the last chosen first, shrinks to the farthest sample that only it
   covers (plus h), and goes if there is none.

The reported protrusion of a link is the largest r − d(c) of its spheres. A mesh that is not
watertight after merging duplicate vertices is split into bodies: watertight bodies are solids
themselves, other bodies are replaced by their convex hull (their protrusion is then measured
from the hull), and bodies too flat for a hull are only covered.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.spatial import cKDTree

from kinopt._validate import FloatArray

__all__ = ["Solid", "box_solid", "cylinder_solid", "fit_spheres", "mesh_solids"]

BoolArray = np.ndarray[Any, np.dtype[np.bool_]]


@dataclass
class Solid:
    """One solid of a link (link frame): its surface samples and how deep a point lies in it.

    points: (P, 3) surface samples [m] and normals: (P, 3) outward unit normals at them, in
    the solid's own frame; pad: every surface point lies within pad of a sample [m]; kind:
    "mesh" (a watertight trimesh; depth from the samples), "hull" (planes n·x ≤ offset, rows
    [n, offset]), "cylinder" (radius, half length, about z) or "cover" (no interior: the
    samples are only to be enclosed); frame: the solid's pose in the link (4, 4).
    """

    points: FloatArray
    normals: FloatArray
    pad: float
    kind: str
    mesh: Any = None
    planes: FloatArray | None = None
    radius: float = 0.0
    half_length: float = 0.0
    frame: FloatArray | None = None

    def placed(self, frame: FloatArray) -> Solid:
        """This solid at pose ``frame`` (4, 4) in the link, after its own frame."""
        mine = np.eye(4) if self.frame is None else self.frame
        pose = np.asarray(frame, dtype=np.float64) @ mine
        return Solid(self.points, self.normals, self.pad, self.kind, self.mesh, self.planes,
                     self.radius, self.half_length, pose)  # fmt: skip

    def _pose(self) -> tuple[FloatArray, FloatArray]:
        f = np.eye(4) if self.frame is None else self.frame
        return f[:3, :3], f[:3, 3]

    def link_points(self) -> FloatArray:
        """The surface samples in the link frame (P, 3)."""
        rot, t = self._pose()
        return np.asarray(self.points @ rot.T + t)

    def depth(self, x_link: FloatArray) -> FloatArray:
        """A lower bound on the distance [m] from each point of x_link (N, 3, link frame) to
        the surface, for points inside the solid; -inf outside (or for a "cover" solid)."""
        rot, t = self._pose()
        x = (x_link - t) @ rot
        out = np.full(x.shape[0], -np.inf)
        if self.kind == "hull" and self.planes is not None:
            gap = self.planes[:, 3][None] - x @ self.planes[:, :3].T
            d = gap.min(axis=1)
            out = np.where(d > 0.0, d, -np.inf)
        elif self.kind == "cylinder":
            d = np.minimum(self.radius - np.hypot(x[:, 0], x[:, 1]),
                           self.half_length - np.abs(x[:, 2]))  # fmt: skip
            out = np.where(d > 0.0, d, -np.inf)
        elif self.kind == "mesh":
            import trimesh

            inside = np.asarray(self.mesh.contains(x), dtype=bool)
            if inside.any():  # the exact distance to the nearest triangle
                d = trimesh.proximity.closest_point(self.mesh, x[inside])[1]
                out[np.flatnonzero(inside)] = np.where(d > 0.0, d, -np.inf)
        return out

    def candidates(self, protrusion: float) -> FloatArray:
        """Interior points to try as sphere centres (link frame): the centres of the largest
        balls inside the solid touching its surface at samples about δ/2 apart (points of
        its medial axis, found by shrinking balls), and points just inside the surface."""
        if self.kind == "cover":
            return np.empty((0, 3))
        spread = _spread(self.points, 0.5 * protrusion)
        medial = _medial_centres(self.points, self.normals, spread)
        inward = self.points[spread] - 0.25 * protrusion * self.normals[spread]
        rot, t = self._pose()
        return np.asarray(np.vstack([medial, inward]) @ rot.T + t)


def _medial_centres(points: FloatArray, normals: FloatArray,
                    at: np.ndarray[Any, np.dtype[np.intp]]) -> FloatArray:  # fmt: skip
    """For each sample s = points[i], i in ``at``, with outward normal n: the centre
    s − r n of the largest ball tangent to the surface at s that holds no sample (the
    shrinking-ball iteration: a sample p inside the ball shrinks it to the ball through s and
    p, r = |s − p|² / (2 n·(s − p)))."""
    tree = _tree(points)
    s, n = points[at], normals[at]
    r = np.full(at.shape[0], 0.5 * float(np.max(np.ptp(points, axis=0))))
    for _ in range(40):
        d, j = tree.query(s - r[:, None] * n, eps=0.1)  # (a candidate need not be exact)
        v = s - points[j]
        nv = np.einsum("ij,ij->i", n, v)
        shrink = (d < r * (1.0 - 1e-9)) & (j != at) & (nv > 1e-12)
        if not shrink.any():
            break
        r[shrink] = np.einsum("ij,ij->i", v[shrink], v[shrink]) / (2.0 * nv[shrink])
    return np.asarray(s - r[:, None] * n)


def _tree(points: FloatArray) -> cKDTree:
    """A k-d tree of surface samples. Unbalanced, uncompacted nodes: a query point on a medial
    axis is nearly equidistant from many samples, where the default tree is ~5x slower."""
    return cKDTree(points, balanced_tree=False, compact_nodes=False)


def _spread(points: FloatArray, spacing: float) -> np.ndarray[Any, np.dtype[np.intp]]:
    """Indices of points about ``spacing`` apart (one per grid cell of that size)."""
    cells = np.floor(points / spacing).astype(np.int64)
    _, first = np.unique(cells, axis=0, return_index=True)
    return np.sort(first)


def _subdivided(mesh: Any, edge: float) -> tuple[FloatArray, FloatArray]:
    """The vertices of a mesh subdivided until every edge is ≤ edge (trimesh's
    ``subdivide_to_size``), with outward normals."""
    import trimesh

    vertices, faces = trimesh.remesh.subdivide_to_size(mesh.vertices, mesh.faces, edge,
                                                      max_iter=20)  # fmt: skip
    fine = trimesh.Trimesh(vertices, faces, process=False)
    return np.asarray(fine.vertices, dtype=np.float64), np.asarray(fine.vertex_normals)


def mesh_solids(mesh: Any, pad: float) -> list[Solid]:
    """The solids of a trimesh (see the module text); surface samples with the given pad."""
    mesh = mesh.copy()
    mesh.merge_vertices(merge_tex=True, merge_norm=True)
    edge = pad * math.sqrt(3.0)
    bodies = [mesh] if mesh.is_watertight else mesh.split(only_watertight=False)
    out: list[Solid] = []
    for body in bodies:
        points, normals = _subdivided(body, edge)
        if body.is_watertight and body.volume > 0.0:
            out.append(Solid(points, normals, pad, "mesh", mesh=body))
            continue
        try:
            hull = body.convex_hull
            planes = np.column_stack([hull.face_normals,
                                      np.einsum("ij,ij->i", hull.face_normals,
                                                hull.triangles[:, 0])])  # fmt: skip
            if hull.volume <= 0.0:
                raise ValueError("flat")
        except Exception:  # too few or coplanar points: no interior to centre spheres in
            out.append(Solid(points, normals, pad, "cover"))
            continue
        hull_points, hull_normals = _subdivided(hull, edge)
        out.append(Solid(np.vstack([points, hull_points]), np.vstack([normals, hull_normals]),
                         pad, "hull", planes=planes))  # fmt: skip
    return out


def box_solid(size: FloatArray, pad: float) -> Solid:
    """A box of the given sides centred at the origin (its faces sampled as a mesh)."""
    import trimesh

    box = trimesh.creation.box(extents=np.asarray(size, dtype=np.float64))
    points, normals = _subdivided(box, pad * math.sqrt(3.0))
    half = 0.5 * np.asarray(size, dtype=np.float64)
    planes = np.array([[*(s * np.eye(3)[i]), half[i]] for i in range(3) for s in (1.0, -1.0)])
    return Solid(points, normals, pad, "hull", planes=planes)


def cylinder_solid(radius: float, length: float, pad: float) -> Solid:
    """A cylinder about z centred at the origin, its side and caps sampled on grids whose
    cells have a diagonal ≤ 2·pad (so every surface point is within pad of a sample)."""
    step = pad * math.sqrt(2.0)  # the grid spacing along both directions of a cell
    n_phi = max(8, math.ceil(2.0 * math.pi * radius / step))
    n_z = max(1, math.ceil(length / step))
    phi = np.arange(n_phi) * (2.0 * math.pi / n_phi)
    z = np.linspace(-0.5 * length, 0.5 * length, n_z + 1)
    pp, zz = np.meshgrid(phi, z, indexing="ij")
    side = np.column_stack([radius * np.cos(pp.ravel()), radius * np.sin(pp.ravel()), zz.ravel()])
    side_n = np.column_stack([np.cos(pp.ravel()), np.sin(pp.ravel()), np.zeros(pp.size)])
    rings = np.linspace(0.0, radius, max(1, math.ceil(radius / step)) + 1)
    cap = np.vstack([
        np.column_stack([rho * np.cos(a), rho * np.sin(a), np.zeros_like(a)])
        for rho in rings
        for a in [np.arange(m) * (2.0 * math.pi / m)
                  for m in [max(1, math.ceil(2.0 * math.pi * rho / step))]]
    ])  # fmt: skip
    caps, caps_n = [], []
    for sign in (1.0, -1.0):
        c = cap.copy()
        c[:, 2] = sign * 0.5 * length
        caps.append(c)
        caps_n.append(np.tile([0.0, 0.0, sign], (c.shape[0], 1)))
    return Solid(np.vstack([side, *caps]), np.vstack([side_n, *caps_n]), pad, "cylinder",
                 radius=radius, half_length=0.5 * length)  # fmt: skip


def fit_spheres(solids: list[Solid], protrusion: float
                ) -> tuple[FloatArray, FloatArray, float]:  # fmt: skip
    """Spheres (centres (k, 3), radii (k,)) enclosing every solid's surface, each reaching at
    most ``protrusion`` [m] beyond the solids; and the bound on their protrusion actually
    reached (max r − d(c), ≤ protrusion)."""
    points = np.vstack([s.link_points() for s in solids])
    pad = max(s.pad for s in solids)
    centers_l, depths_l = [], []
    for s in solids:
        cand = s.candidates(protrusion)
        if cand.shape[0] == 0:
            continue
        d = s.depth(cand)
        keep = np.isfinite(d)
        centers_l.append(cand[keep])
        depths_l.append(d[keep])
    cand = np.vstack(centers_l) if centers_l else np.empty((0, 3))
    depth = np.concatenate(depths_l) if depths_l else np.empty(0)
    radius = depth + protrusion
    reach = radius - pad  # covers the samples within this distance
    # greedy over a thinned set of samples (one per pad-sized cell) first, then over the
    # samples that set missed: the same cover as over all samples, for a fraction of the work
    uncovered = np.zeros(points.shape[0], dtype=bool)
    uncovered[_spread(points, pad)] = True
    chosen = _greedy_cover(points, uncovered, cand, reach)
    uncovered = np.ones(points.shape[0], dtype=bool)
    tree = _tree(points)
    for i in chosen:
        uncovered[tree.query_ball_point(cand[i], reach[i])] = False
    chosen += _greedy_cover(points, uncovered, cand, reach)
    centers = [cand[i] for i in chosen]
    radii = [float(radius[i]) for i in chosen]
    bounds = [float(radius[i] - depth[i]) for i in chosen]
    for p in np.flatnonzero(uncovered):  # slivers: a small sphere about the sample itself
        centers.append(points[p])
        radii.append(2.0 * pad)
        bounds.append(2.0 * pad)
    c_arr, r_arr, b_arr = _tighten(points, pad, np.array(centers).reshape(-1, 3),
                                   np.array(radii), np.array(bounds))  # fmt: skip
    return c_arr, r_arr, float(b_arr.max()) if b_arr.size else 0.0


def _greedy_cover(points: FloatArray, uncovered: BoolArray, cand: FloatArray, reach: FloatArray
                  ) -> list[int]:  # fmt: skip
    """Candidates (indices) chosen greedily, each covering the most of the still uncovered
    points (those within its reach), until no candidate covers one more. Lazy: a gain only
    falls, so a candidate whose recomputed gain still tops the queue is the best."""
    todo = np.flatnonzero(uncovered)
    if cand.shape[0] == 0 or todo.size == 0:
        return []
    tree = _tree(points[todo])
    left = np.ones(todo.size, dtype=bool)
    gains = tree.query_ball_point(cand, np.maximum(reach, 0.0), return_length=True)
    heap = [(-int(g), i) for i, g in enumerate(gains) if g > 0]
    heapq.heapify(heap)
    chosen: list[int] = []
    while heap and left.any():
        _, i = heapq.heappop(heap)
        idx = np.asarray(tree.query_ball_point(cand[i], reach[i]), dtype=np.intp)
        gain = int(left[idx].sum()) if idx.size else 0
        if gain == 0:
            continue
        if heap and gain < -heap[0][0]:  # another may now gain more: look again later
            heapq.heappush(heap, (-gain, i))
            continue
        chosen.append(i)
        left[idx] = False
    uncovered[todo[~left]] = False
    return chosen


def _tighten(points: FloatArray, pad: float, centers: FloatArray, radii: FloatArray,
             bounds: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:  # fmt: skip
    """Shrink each sphere (last first) to the farthest sample only it covers (+ pad); drop
    those that cover none. A smaller radius lowers its protrusion bound by as much."""
    tree = _tree(points)
    members, dists = [], []  # each sphere's covered samples and their distances
    for c, r in zip(centers, radii, strict=True):
        near = np.asarray(tree.query_ball_point(c, r - pad + 1e-9), dtype=np.intp)
        d = np.linalg.norm(points[near] - c, axis=1)
        keep = d <= r - pad + 1e-12
        members.append(near[keep])
        dists.append(d[keep])
    count = np.zeros(points.shape[0], dtype=np.int64)
    for m in members:
        count[m] += 1
    alive = np.ones(len(radii), dtype=bool)
    for i in reversed(range(len(radii))):
        m, d = members[i], dists[i]
        only = count[m] == 1
        if not only.any():
            alive[i] = False
            count[m] -= 1
            continue
        new = float(d[only].max()) + pad
        bounds[i] -= radii[i] - new
        radii[i] = new
        count[m[d > new - pad + 1e-12]] -= 1
    return centers[alive], radii[alive], bounds[alive]
