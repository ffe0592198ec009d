r"""The seed table: stored configurations whose tip poses cover the workspace, and a fast
search for the ones nearest a target.

A table holds M configurations sampled uniformly in a model's start box and the feature
vectors of their tip poses (:func:`kinopt.pose.pose_features`: position and weighted
rotation columns, so Euclidean distance tracks pose distance). Restarts of an IK solve start
from the configurations nearest the target, which converge in fewer iterations than random
ones (benchmarks/RESULTS.md).

Searching all M rows costs O(M d) per solve, which at M = 1024 already outweighed what the
better seeds saved; so the rows are grouped around C ~ sqrt(M) centres (a few Lloyd
iterations of k-means, deterministic), and a query scans the centres, then only the members
of the :data:`PROBES` nearest clusters: about (C + PROBES M / C) d operations. The answer is
approximate (a nearer row in another cluster may be missed), which a seed can afford.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable
from typing import Any, NamedTuple

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray
from kinopt.models.protocol import KinematicModel, TargetKind

__all__ = [
    "PROBES",
    "SeedTable",
    "build_seed_table",
    "cached_seed_table",
    "empty_seed_table",
    "nearest_seeds",
]

PROBES = 3
_LLOYD_ITERATIONS = 8


class SeedTable(NamedTuple):
    """Configurations and their pose features, grouped by cluster (rows of a cluster are
    contiguous: cluster c owns rows offsets[c] to offsets[c + 1])."""

    features: FloatArray  # (M, d)
    configs: FloatArray  # (M, n)
    centers: FloatArray  # (C, d)
    offsets: np.ndarray  # (C + 1,) int64


def empty_seed_table(d: int, n: int) -> SeedTable:
    """A table with no rows (restarts are then all random), read-only like a full one (the
    kernels then compile once for both)."""
    table = SeedTable(np.empty((0, d)), np.empty((0, n)), np.empty((0, d)), np.zeros(1, np.int64))
    for arr in table:
        arr.setflags(write=False)
    return table


def build_seed_table(features: FloatArray, configs: FloatArray) -> SeedTable:
    """Cluster the rows (k-means, C = round(sqrt(M)), seeded deterministically by every
    (M / C)-th row) and return them grouped by cluster, read-only."""
    m = features.shape[0]
    c = max(1, round(np.sqrt(m)))
    centers = features[:: max(1, m // c)][:c].copy()
    for _ in range(_LLOYD_ITERATIONS):
        label = _labels(features, centers)
        for j in range(c):
            members = features[label == j]
            if members.shape[0]:
                centers[j] = members.mean(axis=0)
    label = _labels(features, centers)
    order = np.argsort(label, kind="stable")
    offsets = np.searchsorted(label[order], np.arange(c + 1)).astype(np.int64)
    table = SeedTable(
        np.ascontiguousarray(features[order]),
        np.ascontiguousarray(configs[order]),
        np.ascontiguousarray(centers),
        offsets,
    )
    for arr in table:
        arr.setflags(write=False)
    return table


def _labels(features: FloatArray, centers: FloatArray) -> np.ndarray:
    d2 = (features * features).sum(1)[:, None] - 2.0 * features @ centers.T
    return np.argmin(d2 + (centers * centers).sum(1)[None, :], axis=1)


@kernel
def _insert(best: FloatArray, out: np.ndarray, count: int, dist: float, row: int) -> None:
    """Insert (dist, row) into the sorted k-best lists (best ascending), if it belongs."""
    if dist >= best[count - 1]:
        return
    slot = count - 1
    while slot > 0 and best[slot - 1] > dist:
        best[slot] = best[slot - 1]
        out[slot] = out[slot - 1]
        slot -= 1
    best[slot] = dist
    out[slot] = row


@kernel
def _distance(a: FloatArray, b: FloatArray) -> float:
    total = 0.0
    for j in range(b.shape[0]):
        t = a[j] - b[j]
        total += t * t
    return total


@kernel
def nearest_seeds(table: SeedTable, point: FloatArray, k: int, out: np.ndarray) -> int:
    """Rows of ``table`` nearest ``point`` (d,), nearest first, into ``out``; returns how many
    (min(k, rows in the probed clusters)). Approximate: only the PROBES nearest clusters."""
    n_clusters = table.centers.shape[0]
    if n_clusters == 0 or k <= 0:
        return 0
    probes = min(PROBES, n_clusters)
    near = np.empty(probes, dtype=np.int64)
    near_d = np.full(probes, np.inf)
    for c in range(n_clusters):
        _insert(near_d, near, probes, _distance(table.centers[c], point), c)
    count = min(k, out.shape[0])
    best = np.full(count, np.inf)
    found = 0
    for p in range(probes):
        c = near[p]
        for row in range(table.offsets[c], table.offsets[c + 1]):
            _insert(best, out, count, _distance(table.features[row], point), row)
            found += 1
    return min(found, count)


_tables: weakref.WeakKeyDictionary[Any, dict[Any, SeedTable]]
_tables = weakref.WeakKeyDictionary()


def cached_seed_table(
    model: KinematicModel,
    table_features: Callable[..., FloatArray],
    data: tuple[Any, ...],
    kind: TargetKind,
    weight: float,
    size: int,
) -> SeedTable:
    """The seed table of (model, kind, weight, size), made once and kept while the model lives:
    ``size`` configurations drawn uniformly (seed 0) in the model's start box and their pose
    features (``table_features(data, configs, m)``, the model's compiled feature kernel)."""
    per_model = _tables.setdefault(model, {})
    key = (kind, weight, size)
    table = per_model.get(key)
    if table is None:
        rng = np.random.default_rng(0)
        lo, hi = model.sample_box()
        configs = np.ascontiguousarray(rng.uniform(lo, hi, size=(size, model.n)))
        table = per_model[key] = build_seed_table(table_features(data, configs, kind.m), configs)
    return table
