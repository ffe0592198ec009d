"""The compiled RRT-Connect with shortcuts (kinopt.planning.sampling) in a planar arm's
two-joint space (a wall with a gap, drawn in configuration space by the arm's obstacles)
and for the Panda among obstacles; arc-length resampling."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

import kinopt
from kinopt.collision import ChainBodies, PlanarBodies, Scene
from kinopt.collision.chain_rows import CLUSTER
from kinopt.collision.swept import chain_nearest, chain_sphere_distances
from kinopt.planning.sampling import (
    CONTACT,
    LANES,
    RESOLUTION,
    chain_edge_free,
    chain_lanes_valid,
    chain_rrt_connect,
    chain_valid,
    planar_rrt_connect,
    resample,
    validity_args,
)

ARM = kinopt.PlanarArm([1.0, 1.0])
# circles that block the straight joint motion from A to B (the arm sweeps through them)
BLOCK = Scene([{"type": "sphere", "center": [0.0, 1.6, 0.0], "radius": 0.3}])
A, B = np.array([0.3, 0.2]), np.array([2.8, -0.2])
LO, HI = np.array([-np.pi, -np.pi]), np.array([np.pi, np.pi])


def _planar(scene: Scene, seed: int, shortcuts: int = 60, max_nodes: int = 4000):
    bodies = PlanarBodies(ARM, 0.05)
    free = bodies.kernel_data(scene, 0.0, False)
    rows = bodies.rows(scene, False)
    vargs = (ARM.lengths, free, np.empty(rows), np.empty((rows, 2)))
    path, ok = planar_rrt_connect(vargs, A, B, LO, HI, 1.5, RESOLUTION, max_nodes, seed,
                                  shortcuts, 0)  # fmt: skip
    return bodies, free, rows, path, ok


def _dense(path: np.ndarray, count: int = 200) -> np.ndarray:
    return np.vstack([a + np.linspace(0, 1, count)[:, None] * (b - a)
                      for a, b in itertools.pairwise(path)])  # fmt: skip


def test_a_path_around_the_obstacle_clear_at_dense_samples() -> None:
    bodies, free, rows, path, ok = _planar(BLOCK, seed=0)
    assert ok
    np.testing.assert_array_equal(path[0], A)
    np.testing.assert_array_equal(path[-1], B)
    line = _dense(np.array([A, B]))
    assert not bodies.clear_mask(line, free, rows).all()  # the straight line is blocked
    # the discrete check spaces its tests at most RESOLUTION apart: between two of them an
    # edge may graze a corner; 20x denser it must still be clear but for such grazes
    dense = bodies.clear_mask(_dense(path, 2000), free, rows)
    assert dense.mean() > 0.999


def test_shortcuts_only_shorten_and_the_stream_is_the_seed() -> None:
    *_, long, ok1 = _planar(BLOCK, seed=3, shortcuts=0)
    *_, short, ok2 = _planar(BLOCK, seed=3)
    *_, again, _ = _planar(BLOCK, seed=3)
    assert ok1 and ok2
    length = [float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum()) for p in (long, short)]
    assert length[1] <= length[0] + 1e-12
    np.testing.assert_array_equal(short, again)  # reproducible


def test_a_free_line_is_returned_as_is_and_a_closed_goal_is_not_found() -> None:
    *_, path, ok = _planar(Scene(), seed=0)
    assert ok and path.shape == (2, 2)
    # a ring of obstacles around the tip's goal position: no configuration near B is clear
    tip = ARM.fk(B)
    ring = Scene([{"type": "sphere", "center": [*tip, 0.0], "radius": 0.2}])
    *_, path, ok = _planar(ring, seed=0, max_nodes=300)
    assert not ok and path.shape == (0, 2)


@pytest.mark.parametrize("seed", [0, 1])
def test_panda_paths_among_obstacles_are_clear(panda, seed) -> None:
    """A sphere on the straight line of two configurations: the path goes round it."""
    bodies = ChainBodies.for_chain(panda)
    rng = np.random.default_rng(seed)
    while True:
        qa, qb = panda.random_configuration(rng), panda.random_configuration(rng)
        mid = panda.fk(0.5 * (qa + qb))[:3, 3]
        scene = Scene([{"type": "sphere", "center": mid.tolist(), "radius": 0.08}])
        free = bodies.kernel_data(scene, 0.0, True)
        rows = bodies.rows(scene, True)
        if bodies.clear_mask(np.array([qa, qb]), free, rows).all():
            break
    vargs = validity_args(bodies, free)
    path, ok = chain_rrt_connect(vargs, qa, qb, panda.lower, panda.upper, 1.5, RESOLUTION,
                                 4000, seed, 60, 0)  # fmt: skip
    assert ok and path.shape[0] >= 3
    assert bodies.clear_mask(path, free, rows).all()
    assert np.all(path >= panda.lower - 1e-12) and np.all(path <= panda.upper + 1e-12)


def test_the_validity_check_agrees_with_the_sphere_distances(panda) -> None:
    """chain_valid (clusters, first-contact exit, squared pair distances) says valid exactly
    where every capped sphere distance of chain_sphere_distances is positive, on random
    Panda configurations among a box, a cylinder and spheres (half of them in contact)."""
    bodies = ChainBodies.for_chain(panda)
    scene = Scene([
        {"type": "box", "center": [0.45, 0.0, 0.3], "size": [0.2, 0.6, 0.04]},
        {"type": "cylinder", "center": [0.0, 0.5, 0.4], "radius": 0.06, "length": 0.5},
        {"type": "sphere", "center": [0.3, -0.3, 0.6], "radius": 0.1},
    ])  # fmt: skip
    rng = np.random.default_rng(4)
    seen = set()
    for self_collision in (True, False):
        free = bodies.kernel_data(scene, 0.0, self_collision)
        vargs = validity_args(bodies, free)
        ds, dp = np.empty(bodies.radii.shape[0]), np.empty(free[4].shape[0])
        gcap, pcap = np.ones(len(bodies.links)), np.ones(free[4].shape[0])
        for _ in range(400):
            q = panda.random_configuration(rng)
            exact = chain_sphere_distances(*panda.fk_data, q, free, gcap, pcap, ds, dp) > CONTACT
            assert chain_valid(q, vargs) == exact
            seen.add(exact)
    assert seen == {True, False}


def test_the_batched_check_and_the_edge_check_agree_with_one_configuration_at_a_time(
    panda,
) -> None:
    """chain_lanes_valid says a batch is valid exactly where chain_valid says so of each of
    its configurations (batches of 1, 5 and LANES, among every obstacle kind and with the
    robot alone, a third of the batches holding a contact); chain_edge_free exactly where
    each configuration of the edge's steps is valid (b itself, a + (i / m)(b - a) for the
    others)."""
    bodies = ChainBodies.for_chain(panda)
    scene = Scene([
        {"type": "box", "center": [0.45, 0.0, 0.3], "size": [0.2, 0.6, 0.04]},
        {"type": "cylinder", "center": [0.0, 0.5, 0.4], "radius": 0.06, "length": 0.5},
        {"type": "sphere", "center": [0.3, -0.3, 0.6], "radius": 0.1},
        {"type": "capsule", "a": [-0.4, -0.2, 0.5], "b": [-0.4, 0.2, 0.7], "radius": 0.05},
        {"type": "halfspace", "normal": [0.0, 0.0, 1.0], "offset": -0.3},
    ])  # fmt: skip
    rng = np.random.default_rng(5)
    seen = set()
    for where, self_collision in ((scene, True), (scene, False), (Scene(), True)):
        free = bodies.kernel_data(where, 0.0, self_collision)
        vargs = validity_args(bodies, free)
        for size in (1, 5, LANES):
            for _ in range(60):
                qs = np.array([panda.random_configuration(rng) for _ in range(size)])
                each = all(chain_valid(q, vargs) for q in qs)
                assert chain_lanes_valid(qs, vargs) == each
                seen.add(each)
        for _ in range(40):
            a = panda.random_configuration(rng)
            b = a + rng.uniform(-0.6, 0.6, 7)
            m = int(np.ceil(np.linalg.norm(b - a) / RESOLUTION))
            steps = [b] + [a + (i / m) * (b - a) for i in range(1, m)]
            each = all(chain_valid(q, vargs) for q in steps)
            assert chain_edge_free(vargs, a, b, RESOLUTION, np.empty(7)) == each
            seen.add(-1 if each else -2)
    assert seen == {True, False, -1, -2}


def test_the_nearest_distances_are_numpys(panda) -> None:
    """chain_nearest (the broad phase, a first pass within 5 cm) gives NumPy's smallest
    sphere distance of each configuration, exactly, and min(cap, it) with a cap."""
    bodies = ChainBodies.for_chain(panda)
    scene = Scene([{"type": "box", "center": [0.45, 0.0, 0.3], "size": [0.2, 0.6, 0.04]},
                   {"type": "sphere", "center": [0.3, -0.3, 0.6], "radius": 0.1}])  # fmt: skip
    coll = bodies.kernel_data(scene, 0.0, True)
    configs = np.array([panda.random_configuration(np.random.default_rng(i)) for i in range(60)])
    expect = np.array([min(bodies.clearances(q, scene).values()) for q in configs])
    for cap in (np.inf, 0.03):
        distance, element = np.empty(60), np.empty(60, dtype=np.int64)
        chain_nearest(*panda.fk_data, configs, coll, cap, 0.0, distance, element)
        np.testing.assert_allclose(distance, np.minimum(expect, cap), rtol=0, atol=1e-12)
    assert (expect < 0.03).any() and (expect > 0.03).any()
    # a credit raises the pairs that do not touch, and an inf one leaves them out
    for credit in (0.01, np.inf):
        lifted = []
        for q in configs:
            d = bodies.clearances(q, scene)
            lifted.append(min(v + credit if "|" in k and v >= 0.0 else v for k, v in d.items()))
        distance, element = np.empty(60), np.empty(60, dtype=np.int64)
        chain_nearest(*panda.fk_data, configs, coll, np.inf, credit, distance, element)
        np.testing.assert_allclose(distance, lifted, rtol=0, atol=1e-12)


def test_the_clusters_partition_each_link_and_hold_their_spheres(panda) -> None:
    bodies = ChainBodies.for_chain(panda)
    coll = bodies.kernel_data(Scene(), 0.0, True)
    spans, centers, radii = coll.group_span, coll.centers, coll.radii
    order, cspan, cbound, gclus = (coll.order, coll.cluster_span, coll.cluster_bounds,
                                   coll.group_clusters)  # fmt: skip
    assert sorted(order.tolist()) == list(range(radii.shape[0]))
    for g, (a, b) in enumerate(spans):
        members = np.concatenate([order[cspan[c, 0] : cspan[c, 1]]
                                  for c in range(gclus[g, 0], gclus[g, 1])])  # fmt: skip
        assert sorted(members.tolist()) == list(range(a, b))
    for c, (a, b) in enumerate(cspan):
        idx = order[a:b]
        assert 1 <= len(idx) <= CLUSTER
        reach = np.linalg.norm(centers[idx] - cbound[c, :3], axis=1) + radii[idx]
        assert reach.max() <= cbound[c, 3] + 1e-12


def test_resample_is_equal_in_arc_length() -> None:
    path = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 2.0]])
    out = resample(path, 6)
    assert out.shape == (7, 2)
    np.testing.assert_array_equal(out[0], path[0])
    np.testing.assert_array_equal(out[-1], path[-1])
    np.testing.assert_allclose(np.linalg.norm(np.diff(out, axis=0), axis=1), 0.5, atol=1e-12)
