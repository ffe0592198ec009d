r"""RRT-Connect in joint space (Kuffner & LaValle, ICRA 2000): a collision-free path between
two configurations, the seed that :func:`kinopt.plan_path` optimizes when the straight line
does not lead to a plan.

Two trees grow from the start and the goal. Each round draws a uniform configuration
:math:`q_r` in the limits; the first tree *extends* toward it (its nearest node moves by at
most ``step`` [rad, Euclidean] toward :math:`q_r`, kept if the edge is free), and the other
tree *connects* to the new node (extends toward it until it reaches it or is stopped); the
trees then swap roles. An edge is free when configurations spaced at most ``resolution``
along it all pass ``valid`` (a discrete check, as in OMPL: the optimizer's swept check, not
this one, is what proves a final plan). The path found is shortened by random shortcuts
(two points of it joined by a free straight edge, :func:`shortcut`). The defaults (step
1.5 rad, resolution 0.1 rad) are OMPL's for a 7-joint arm's limits (a range of 20 % and
a resolution of 1 % of the space's extent).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from kinopt._jit import solve_clock
from kinopt._validate import FloatArray

__all__ = ["resample", "rrt_connect", "shortcut"]

Valid = Callable[[FloatArray], np.ndarray]


def _edge_free(valid: Valid, a: FloatArray, b: FloatArray, resolution: float) -> bool:
    """Every configuration at most ``resolution`` apart on a -> b (b included) passes."""
    count = max(1, int(np.ceil(np.linalg.norm(b - a) / resolution)))
    t = np.arange(1, count + 1)[:, None] / count
    return bool(valid(np.ascontiguousarray(a + t * (b - a))).all())


class _Tree:
    """Nodes (growing array) and parent indices."""

    def __init__(self, root: FloatArray, capacity: int) -> None:
        self.nodes = np.empty((capacity, root.shape[0]))
        self.nodes[0] = root
        self.parent = np.full(capacity, -1, dtype=np.int64)
        self.size = 1

    def nearest(self, q: FloatArray) -> int:
        d = self.nodes[: self.size] - q
        return int(np.einsum("ij,ij->i", d, d).argmin())

    def add(self, q: FloatArray, parent: int) -> int:
        self.nodes[self.size] = q
        self.parent[self.size] = parent
        self.size += 1
        return self.size - 1

    def branch(self, i: int) -> list[FloatArray]:
        """Root .. node i."""
        out = []
        while i >= 0:
            out.append(self.nodes[i])
            i = int(self.parent[i])
        return out[::-1]


def _extend(
    tree: _Tree, q: FloatArray, valid: Valid, step: float, resolution: float
) -> tuple[int, bool]:
    """Grow toward q by at most step: (new node or -1 if stopped, whether it reached q)."""
    near = tree.nearest(q)
    base = tree.nodes[near]
    gap = float(np.linalg.norm(q - base))
    reached = gap <= step
    new = q if reached else base + (step / gap) * (q - base)
    if not _edge_free(valid, base, new, resolution):
        return -1, False
    return tree.add(np.array(new), near), reached


def rrt_connect(
    valid: Valid,
    start: FloatArray,
    goal: FloatArray,
    lower: FloatArray,
    upper: FloatArray,
    rng: np.random.Generator,
    *,
    step: float = 1.5,
    resolution: float = 0.1,
    max_nodes: int = 4000,
    deadline: float | None = None,
) -> FloatArray | None:
    """(k, n) a free path start .. goal, or None when the trees hold ``max_nodes`` or the
    ``deadline`` (a :func:`kinopt._jit.solve_clock` value) passes. ``valid(configs (m, n)) -> (m,)
    bool``; start and goal must be valid; lower, upper finite (n,) bounds of the samples."""
    if _edge_free(valid, start, goal, resolution):
        return np.array([start, goal])
    trees = (_Tree(start, max_nodes + 1), _Tree(goal, max_nodes + 1))
    grow, other = trees
    while grow.size + other.size < max_nodes:
        if deadline is not None and solve_clock() > deadline:
            return None
        new, _ = _extend(grow, rng.uniform(lower, upper), valid, step, resolution)
        if new >= 0:
            target = grow.nodes[new]
            while other.size < max_nodes:  # connect the other tree to the new node
                last, reached = _extend(other, target, valid, step, resolution)
                if last < 0:
                    break
                if reached:
                    a = grow.branch(new)
                    b = other.branch(last)
                    path = a + b[::-1][1:]
                    if grow is not trees[0]:
                        path = path[::-1]
                    return np.array(path)
        grow, other = other, grow
    return None


def shortcut(valid: Valid, path: FloatArray, rng: np.random.Generator, *, tries: int = 40,
             resolution: float = 0.1) -> FloatArray:  # fmt: skip
    """Shorten a free path: ``tries`` times, two random points on it (anywhere along its
    edges) are joined by a straight edge when that edge is free."""
    pts = np.array(path, dtype=np.float64)
    for _ in range(tries):
        if pts.shape[0] < 3:
            break
        seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
        cum = np.concatenate([[0.0], np.cumsum(seg)])
        u, v = np.sort(rng.uniform(0.0, cum[-1], 2))
        i = int(np.searchsorted(cum, u, side="right")) - 1
        j = int(np.searchsorted(cum, v, side="right")) - 1
        if i == j or j >= len(seg):
            continue
        pu = pts[i] + (u - cum[i]) / max(seg[i], 1e-300) * (pts[i + 1] - pts[i])
        pv = pts[j] + (v - cum[j]) / max(seg[j], 1e-300) * (pts[j + 1] - pts[j])
        if _edge_free(valid, pu, pv, resolution):
            pts = np.vstack([pts[: i + 1], pu, pv, pts[j + 1 :]])
    return pts


def resample(path: FloatArray, stages: int) -> FloatArray:
    """(stages + 1, n) configurations equally spaced in arc length along the path (the
    least-energy timing of it)."""
    seg = np.linalg.norm(np.diff(path, axis=0), axis=1)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    out = np.empty((stages + 1, path.shape[1]))
    for k, s in enumerate(np.linspace(0.0, cum[-1], stages + 1)):
        i = min(int(np.searchsorted(cum, s, side="right")) - 1, len(seg) - 1)
        t = 0.0 if seg[i] == 0.0 else (s - cum[i]) / seg[i]
        out[k] = path[i] + t * (path[i + 1] - path[i])
    out[0], out[-1] = path[0], path[-1]
    return out
