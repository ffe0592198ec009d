"""The seed table (kinopt.ik.seeds): clustering, and the approximate nearest-row search."""

from __future__ import annotations

import numpy as np

from kinopt.ik.seeds import build_seed_table, empty_seed_table, nearest_seeds


def test_table_keeps_every_row_grouped_by_cluster(rng) -> None:
    features = rng.normal(size=(400, 5))
    configs = rng.normal(size=(400, 3))
    table = build_seed_table(features, configs)
    assert table.centers.shape == (20, 5) and table.offsets[-1] == 400
    assert (np.diff(table.offsets) >= 0).all()
    # The same rows, each feature still paired with its configuration.
    order = np.lexsort(table.features.T)
    np.testing.assert_array_equal(table.features[order], features[np.lexsort(features.T)])
    pair = {tuple(f): tuple(c) for f, c in zip(features, configs, strict=True)}
    assert all(
        pair[tuple(f)] == tuple(c) for f, c in zip(table.features, table.configs, strict=True)
    )
    again = build_seed_table(features, configs)  # deterministic
    np.testing.assert_array_equal(again.features, table.features)


def test_nearest_seeds_finds_the_nearest_row_almost_always(rng) -> None:
    features = rng.uniform(-1.0, 1.0, size=(1024, 6))
    table = build_seed_table(features, np.zeros((1024, 2)))
    hits = 0
    for _ in range(200):
        point = features[rng.integers(1024)] + rng.normal(scale=0.05, size=6)
        out = np.empty(4, dtype=np.int64)
        count = nearest_seeds(table, point, 4, out)
        assert count == 4
        d = ((table.features[out] - point) ** 2).sum(axis=1)
        assert (np.diff(d) >= 0).all()  # nearest first
        hits += out[0] == int(np.argmin(((table.features - point) ** 2).sum(axis=1)))
    assert hits >= 190  # approximate: it probes only the nearest clusters


def test_an_empty_table_gives_no_seeds() -> None:
    out = np.empty(4, dtype=np.int64)
    assert nearest_seeds(empty_seed_table(3, 2), np.zeros(3), 4, out) == 0
