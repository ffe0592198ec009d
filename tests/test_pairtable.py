"""Self-collision lookup tables (kinopt.collision.pairtable): the bound never exceeds a
pair's distance and lies within twice its slack of it; the masks hold every sphere within
their reach of the other group; every check that reads the tables gives what it gives
without them; off the grid there is no bound; tables are kept on disk."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from kinopt.collision import ChainBodies, Scene, pairtable
from kinopt.collision.bodies import chain_reach
from kinopt.collision.chain_rows import (
    ChainCollision,
    chain_clearance_constraints,
    chain_clearance_rows,
)
from kinopt.collision.pairtable import (
    ALL,
    CAP,
    MASK_REACH,
    in_mask,
    pair_bound,
    pair_cell,
    pair_masks,
    pair_segment_bound,
    pair_tables,
)
from kinopt.collision.swept import chain_nearest
from kinopt.planning.path_solver import chain_penalty
from kinopt.planning.sampling import chain_valid, validity_args


@pytest.fixture(scope="module")
def bodies(panda) -> ChainBodies:
    return ChainBodies.for_chain(panda)


def _exact(bodies: ChainBodies, q: np.ndarray, a: int, b: int) -> float:
    w = bodies.world_spheres(q)
    sa, sb = w[bodies.group == a], w[bodies.group == b]
    d = np.linalg.norm(sa[:, None, :3] - sb[None, :, :3], axis=2) - sa[:, None, 3] - sb[None, :, 3]
    return float(d.min())


def test_the_wrist_pairs_get_tables_whose_bounds_hold(panda, bodies, rng) -> None:
    """On the Panda the pairs with one or two joints between their frames (link5 against
    the fingers: q6 and q7) get tables, the others none; at random configurations each
    bound is at most the pair's exact sphere distance, and within twice the table's slack
    of it (below CAP)."""
    ptab, pvals = bodies.kernel_data(Scene(), 0.0, True)[15:17]
    tabled = np.flatnonzero(ptab[:, 0] > 0)
    between = np.abs(np.diff(bodies.frame[bodies.pairs], axis=1)).ravel()
    np.testing.assert_array_equal(tabled, np.flatnonzero((between >= 1) & (between <= 2)))
    names = {(bodies.links[a], bodies.links[b]) for a, b in bodies.pairs[tabled]}
    assert ("panda_link5", "panda_leftfinger") in names
    assert (ptab[tabled, 10] <= pairtable.MOST_SLACK).all()
    pairs = []
    for q in (panda.random_configuration(rng) for _ in range(300)):
        for t in tabled:
            a, b = bodies.pairs[t]
            d, bound = _exact(bodies, q, a, b), pair_bound(q, ptab, pvals, t)
            assert bound <= d + 1e-12
            if d < CAP - 0.02:
                assert d - bound <= 2.0 * ptab[t, 10] + 1e-12
                pairs.append((d, bound))
    d, bound = np.array(pairs).T
    assert len(d) > 100 and np.ptp(d) > 0.05  # (the bound follows the distance)


@pytest.mark.parametrize("swapped", [False, True])
def test_the_masks_hold_every_sphere_within_their_reach(panda, bodies, rng, swapped) -> None:
    """At random configurations, every sphere of a tabled pair that lies within MASK_REACH
    of a sphere of the other group is in its group's mask (also with each pair written
    the other way round: the masks follow the pair's order), and the masks leave most of
    link5's spheres out (what they are for); a reach at or beyond MASK_REACH, or no cell,
    gets no mask."""
    if swapped:
        bodies = dataclasses.replace(bodies, pairs=np.ascontiguousarray(bodies.pairs[:, ::-1]))
    ptab, pvals, pmask = bodies.kernel_data(Scene(), 0.0, True)[15:18]
    tabled = np.flatnonzero(ptab[:, 0] > 0)
    kept, total = 0, 0
    for q in (panda.random_configuration(rng) for _ in range(200)):
        w = bodies.world_spheres(q)
        for t in tabled:
            a, b = bodies.pairs[t]
            sa, sb = w[bodies.group == a], w[bodies.group == b]
            d = (np.linalg.norm(sa[:, None, :3] - sb[None, :, :3], axis=2)
                 - sa[:, None, 3] - sb[None, :, 3])  # fmt: skip
            cell = pair_cell(q, ptab, t)
            assert cell >= 0 and pvals[cell] == pair_bound(q, ptab, pvals, t)
            ma, mb = pair_masks(pmask, cell, 0.5 * MASK_REACH)
            for i in np.flatnonzero(d.min(axis=1) < MASK_REACH):
                assert in_mask(ma, int(i))
            for u in np.flatnonzero(d.min(axis=0) < MASK_REACH):
                assert in_mask(mb, int(u))
            link5 = sa if bodies.links[a] == "panda_link5" else sb
            kept += sum(in_mask(ma if link5 is sa else mb, i) for i in range(len(link5)))
            total += len(link5)
            assert pair_masks(pmask, cell, MASK_REACH) == (ALL, ALL)
            assert pair_masks(pmask, -1, 0.0) == (ALL, ALL)
    assert kept < 0.25 * total


def test_no_bound_off_the_grid_or_without_a_table(panda, bodies) -> None:
    ptab, pvals = bodies.kernel_data(Scene(), 0.0, True)[15:17]
    t = int(np.flatnonzero(ptab[:, 0] > 0)[0])
    q = 0.5 * (panda.lower + panda.upper)
    assert np.isfinite(pair_bound(q, ptab, pvals, t))
    j = int(ptab[t, 1])
    for value in (panda.upper[j] + 0.1, np.nan):
        beyond = q.copy()
        beyond[j] = value
        assert pair_bound(beyond, ptab, pvals, t) == -np.inf
    none = int(np.flatnonzero(ptab[:, 0] == 0)[0])
    assert pair_bound(q, ptab, pvals, none) == -np.inf


def test_a_segments_bound_holds_all_along_it(panda, bodies, rng) -> None:
    """Along random straight segments (short, long, along one table joint only), the
    segment's bound is at most the pair's exact distance at 200 points of it and at most
    each point's own bound; a segment leaving the grid has none, one of no length the
    point's."""
    ptab, pvals = bodies.kernel_data(Scene(), 0.0, True)[15:17]
    tabled = np.flatnonzero(ptab[:, 0] > 0)
    finite = 0
    for scale in (0.02, 0.3, 1.0):
        for _ in range(15):
            qa = panda.random_configuration(rng)
            qb = np.clip(qa + rng.normal(scale=scale, size=panda.n), panda.lower, panda.upper)
            if scale == 1.0:
                qb[int(ptab[tabled[0], 1])] = qa[int(ptab[tabled[0], 1])]  # (one joint moves)
            for t in tabled:
                a, b = bodies.pairs[t]
                bound = pair_segment_bound(qa, qb, ptab, pvals, t)
                finite += np.isfinite(bound)
                for u in np.linspace(0.0, 1.0, 200):
                    q = qa + u * (qb - qa)
                    assert bound <= _exact(bodies, q, a, b) + 1e-12
                    assert bound <= pair_bound(q, ptab, pvals, t)
    assert finite > 60
    t = int(tabled[0])
    j = int(ptab[t, 1])
    q = 0.5 * (panda.lower + panda.upper)
    beyond = q.copy()
    beyond[j] = panda.upper[j] + 0.1
    assert pair_segment_bound(q, beyond, ptab, pvals, t) == -np.inf
    assert pair_segment_bound(q, q, ptab, pvals, t) == pair_bound(q, ptab, pvals, t)


def _without_tables(coll: ChainCollision) -> ChainCollision:
    return coll._replace(pair_rows=np.zeros_like(coll.pair_rows))


@pytest.mark.parametrize("swapped", [False, True])
def test_every_check_reads_the_same_with_and_without_tables(panda, bodies, rng,
                                                            swapped) -> None:  # fmt: skip
    """The RRT's validity check, the IK's clearance rows and linearized constraints (fixed
    and not, hard and smooth), the planner's penalty and the nearest distances give
    identical answers with the tables and their masks and without them (they only skip
    pairs and spheres that cannot matter), also with each pair written the other way
    round."""
    if swapped:
        bodies = dataclasses.replace(bodies, pairs=np.ascontiguousarray(bodies.pairs[:, ::-1]))
    scene = Scene([{"type": "box", "center": [0.45, 0.0, 0.35], "size": [0.1, 0.6, 0.02]}])
    configs = np.array([panda.random_configuration(rng) for _ in range(400)])
    free = bodies.kernel_data(scene, 0.0, True)
    apart = 0
    for q in configs:
        ok = chain_valid(q, validity_args(bodies, free))
        assert ok == chain_valid(q, validity_args(bodies, _without_tables(free)))
        apart += ok
    assert 0 < apart < len(configs)
    coll = bodies.kernel_data(scene, 0.01, True)
    rows = bodies.rows(scene, True)
    for q in configs[:100]:
        out = []
        for data in (coll, _without_tables(coll)):
            r, jac = np.empty(rows), np.empty((rows, panda.n))
            near = chain_clearance_rows(*panda.fk_data, q, data, r, jac)
            grad, hess = np.zeros(panda.n), np.zeros((panda.n, panda.n))
            v, pnear = chain_penalty(q, (*panda.fk_data, data, 0.002, 0.0), 0.01, grad, hess)
            got = [min(near, data[9][1]), r, jac, v, grad, hess, min(pnear, 0.012)]
            cap = data[3].shape[0] * data[8].shape[0] + data[4].shape[0]
            for fixed, soft in ((True, 0.0), (True, 0.002), (False, 0.0)):
                a, b = np.zeros((cap, panda.n)), np.zeros(cap)
                count, cnear = chain_clearance_constraints(*panda.fk_data, q, data, 0.02,
                                                           fixed, a, b, soft)  # fmt: skip
                got += [count, a[:count], b[:count], min(cnear, data[9][1])]
            out.append(got)
        for x, y in zip(*out, strict=True):
            np.testing.assert_array_equal(x, y)
    for cap in (np.inf, 0.05, 0.01):  # (0.01: within the masks' reach)
        got = []
        for data in (coll, _without_tables(coll)):
            distance, element = np.empty(len(configs)), np.empty(len(configs), dtype=np.int64)
            chain_nearest(*panda.fk_data, configs, data, cap, 0.0, distance, element)
            got.append(distance)
        np.testing.assert_array_equal(*got)


def test_tables_are_kept_on_disk(panda, bodies, tmp_path, monkeypatch) -> None:
    """A second build reads the first one's tables from the cache folder (tabulating is
    then never called)."""
    monkeypatch.setenv("KINOPT_CACHE_DIR", str(tmp_path))
    local, spans, bounds = bodies._local
    args = (panda.fk_data, panda.lower, panda.upper, local, bodies.radii, bodies.frame, spans,
            bounds, bodies.pairs, chain_reach(bodies))  # fmt: skip
    rows, values, masks = pair_tables(*args)
    assert list((tmp_path / "pairs").glob("*.npz"))

    def refuse(*_: object) -> None:
        raise AssertionError("tabulated again")

    monkeypatch.setattr(pairtable, "_tabulate", refuse)
    again_rows, again_values, again_masks = pair_tables(*args)
    np.testing.assert_array_equal(rows, again_rows)
    np.testing.assert_array_equal(values, again_values)
    np.testing.assert_array_equal(masks, again_masks)
