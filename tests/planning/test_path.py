"""Minimum-energy chain motions among obstacles (kinopt.plan_path): the compiled merit,
its gradient and block solve against NumPy and finite differences, the swept bound and
check against dense sampling, every claimed success re-checked with coal, bad input."""

from __future__ import annotations

import itertools
import json

import numpy as np
import pytest
from coal_oracle import panda_clearance
from conftest import central_difference

import kinopt
from kinopt import KinoptError, Status
from kinopt.collision import ChainBodies, Scene
from kinopt.collision.bodies import chain_reach
from kinopt.collision.swept import (
    _axis_rates,
    _piece_delta,
    _piece_reach,
    chain_path_unproven,
    chain_segment_clear,
    cluster_reach,
)
from kinopt.planning import plan_trajectory
from kinopt.planning.path_solver import (
    block_tridiagonal_solve,
    chain_penalty,
    path_merit,
    planar_penalty,
)
from kinopt.planning.timing import time_parameterize

MARGIN = 0.01


@pytest.fixture(scope="module")
def bodies(panda) -> ChainBodies:
    return ChainBodies.for_chain(panda)


def _clear(bodies: ChainBodies, scene: Scene, q: np.ndarray, margin: float = MARGIN) -> bool:
    return min(bodies.clearances(q, scene).values()) >= margin


@pytest.fixture(scope="module")
def blocked(panda, bodies) -> tuple[Scene, np.ndarray, np.ndarray]:
    """A start and goal 5 cm clear whose straight line drives the hand through a sphere."""
    rng = np.random.default_rng(5)
    while True:
        qa, qb = panda.random_configuration(rng), panda.random_configuration(rng)
        centre = panda.fk(0.5 * (qa + qb))[:3, 3]
        if centre[2] < 0.3 or np.linalg.norm(centre[:2]) < 0.3:
            continue
        scene = Scene([{"type": "sphere", "center": centre.tolist(), "radius": 0.08}])
        if _clear(bodies, scene, qa, 0.05) and _clear(bodies, scene, qb, 0.05):
            return scene, qa, qb


def _problem_args(panda, bodies, scene, qa, qb, s, mu, samples):
    coll = bodies.kernel_data(scene, MARGIN, True)
    sk = np.ascontiguousarray(samples[:, 0].astype(np.int64))
    st = np.ascontiguousarray(samples[:, 1])
    need = np.full(sk.shape[0], MARGIN)  # (each sample's clearance; the hinge adds 3 mm)
    return qa, qb, s, chain_penalty, (*panda.fk_data, coll, 0.003, 0.0), mu, sk, st, need


def _merit(x, args, n, s):
    diag, off = np.empty((s - 1, n, n)), np.empty((s - 2, n, n))
    g = np.empty(x.shape[0])
    f, _ = path_merit(x, *args, diag, off, g)
    return f, g, diag, off


def test_path_merit_gradient_and_energy_hessian(panda, bodies, blocked) -> None:
    """The merit's gradient matches central differences with hinges active; without the
    penalty its block Hessian is the energy's exact one (FD of the gradient)."""
    scene, qa, qb = blocked
    s, n = 6, panda.n
    samples = np.array([(k, t) for k in range(1, s + 1) for t in (0.5, 1.0) if (k, t) != (s, 1.0)])
    x = (qa + np.arange(1, s)[:, None] / s * (qb - qa)).ravel()
    args = _problem_args(panda, bodies, scene, qa, qb, s, 1e3, samples)
    f, g, _, _ = _merit(x, args, n, s)
    energy = 0.5 * s * (np.diff(np.vstack([qa, x.reshape(-1, n), qb]), axis=0) ** 2).sum()
    assert f > energy + 1e-3  # the straight line is in collision: hinges active
    fd = central_difference(lambda v: np.array([_merit(v, args, n, s)[0]]), x, h=1e-7)[0]
    np.testing.assert_allclose(g, fd, rtol=1e-5, atol=1e-5)
    args0 = _problem_args(panda, bodies, scene, qa, qb, s, 0.0, samples)
    _, _, diag, off = _merit(x, args0, n, s)
    dense = np.zeros((x.size, x.size))
    for i in range(s - 1):
        dense[i * n : (i + 1) * n, i * n : (i + 1) * n] = diag[i]
        if i < s - 2:
            dense[i * n : (i + 1) * n, (i + 1) * n : (i + 2) * n] = off[i]
            dense[(i + 1) * n : (i + 2) * n, i * n : (i + 1) * n] = off[i].T
    hess = central_difference(lambda v: _merit(v, args0, n, s)[1], x, h=1e-5)
    np.testing.assert_allclose(dense, hess, atol=1e-6)


def _check_penalty(penalty, pargs, clearance, q: np.ndarray) -> tuple[float, float]:
    """The penalty's gradient against central differences; its GN matrix symmetric PSD."""
    n = q.shape[0]

    def value(v: np.ndarray) -> np.ndarray:
        return np.array([penalty(v, pargs, clearance, np.zeros(n), np.zeros((n, n)))[0]])

    grad, hess = np.zeros(n), np.zeros((n, n))
    v, nearest = penalty(q, pargs, clearance, grad, hess)
    np.testing.assert_allclose(grad, central_difference(value, q, h=1e-7)[0], rtol=1e-5,
                               atol=1e-7)  # fmt: skip
    np.testing.assert_allclose(hess, hess.T, atol=1e-12)
    assert np.linalg.eigvalsh(hess).min() > -1e-9
    return v, nearest


def test_chain_penalty_gradient_and_gauss_newton(panda, bodies, blocked) -> None:
    """v = sum max(0, need - d)^2 over spheres: gradient by central differences; the
    Gauss-Newton matrix 2 sum a a' is symmetric positive semidefinite."""
    scene, qa, qb = blocked
    coll = bodies.kernel_data(scene, MARGIN, True)
    q = 0.5 * (qa + qb)
    v, nearest = _check_penalty(chain_penalty, (*panda.fk_data, coll, 0.0, 0.0), 0.05, q)
    assert v > 0.0 and nearest < 0.0
    assert nearest == pytest.approx(min(bodies.clearances(q, scene).values()), abs=1e-12)


def test_planar_penalty_gradient() -> None:
    """The planar penalty (squared clearance rows) against central differences."""
    arm = kinopt.PlanarArm([1.0, 1.0, 1.0])
    links = kinopt.PlanarBodies(arm, 0.05)
    scene = Scene([{"type": "sphere", "center": [1.2, 0.9, 0.0], "radius": 0.3}])
    coll = links.kernel_data(scene, 0.05, True)
    v, _ = _check_penalty(planar_penalty, (arm.lengths, coll, links.rows(scene, True)), 0.05,
                          np.array([0.4, 0.5, 0.3]))  # fmt: skip
    assert v > 0.0


def test_block_tridiagonal_solve_matches_numpy(rng) -> None:
    nb, n = 9, 7
    blocks = rng.normal(size=(nb * n, nb * n))
    dense = np.zeros((nb * n, nb * n))
    for i in range(nb):  # random blocks on the three block diagonals
        for j in (i - 1, i, i + 1):
            if 0 <= j < nb:
                rows, cols = slice(i * n, (i + 1) * n), slice(j * n, (j + 1) * n)
                dense[rows, cols] = blocks[rows, cols]
    dense = dense @ dense.T  # pentadiagonal in blocks: keep the tridiagonal part, shift it SPD
    mask = np.abs(np.subtract.outer(np.arange(nb * n) // n, np.arange(nb * n) // n)) <= 1
    dense = np.where(mask, dense, 0.0)
    dense += (np.abs(dense).sum(axis=1).max()) * np.eye(nb * n)
    diag = np.array([dense[i * n : (i + 1) * n, i * n : (i + 1) * n] for i in range(nb)])
    off = np.array([dense[i * n : (i + 1) * n, (i + 1) * n : (i + 2) * n] for i in range(nb - 1)])
    rhs = rng.normal(size=nb * n)
    out = np.empty(nb * n)
    assert block_tridiagonal_solve(diag, off, 0.0, rhs, out)
    np.testing.assert_allclose(out, np.linalg.solve(dense, rhs), rtol=1e-10, atol=1e-12)
    assert block_tridiagonal_solve(diag, off, 0.5, rhs, out)
    np.testing.assert_allclose(out, np.linalg.solve(dense + 0.5 * np.eye(nb * n), rhs),
                               rtol=1e-10, atol=1e-12)  # fmt: skip
    assert not block_tridiagonal_solve(-diag, -off, 0.0, rhs, out)


def test_reach_bounds_every_sphere_motion(panda, bodies, rng) -> None:
    """No sphere centre moves farther along a joint segment than sum |dq_j| R_sj."""
    reach = chain_reach(bodies)
    for _ in range(20):
        qa = panda.random_configuration(rng)
        dq = rng.normal(scale=0.3, size=7)
        bound = reach @ np.abs(dq)
        start = bodies.world_spheres(qa)[:, :3]
        for t in np.linspace(0.1, 1.0, 10):  # the chord is at most the path travelled
            moved = np.linalg.norm(bodies.world_spheres(qa + t * dq)[:, :3] - start, axis=1)
            assert (moved <= t * bound + 1e-12).all()


def test_piece_bounds_hold_and_are_tighter_than_the_lever_sums(panda, bodies, rng) -> None:
    """The swept check's per-piece bound of each sphere cluster (its distance from the
    joint axes where the piece starts): no centre of the cluster's spheres moves farther
    over a piece of length t than delta_c(t), which for a stage-sized segment lies well
    below the lever sums' t u_c for most clusters; the longest piece a clearance allows is
    where delta_c reaches it."""
    reach = cluster_reach(bodies)
    coll = bodies.kernel_data(Scene(), 0.0, True)
    order, cspan = coll.order, coll.cluster_span
    member = np.empty(order.shape[0], dtype=np.int64)  # each sphere's cluster
    for c, (a, b) in enumerate(cspan):
        member[order[a:b]] = c
    ratios = []
    for _ in range(20):
        qa = panda.random_configuration(rng)
        dq = rng.normal(scale=0.03, size=7)
        unit, l1 = reach @ np.abs(dq), float(np.abs(dq).sum())
        axis, groups = np.empty(unit.shape[0]), np.empty(len(bodies.links))
        _axis_rates(*panda.fk_data, qa, coll, dq, unit, l1, axis, groups)
        start = bodies.world_spheres(qa)[:, :3]
        for t in np.linspace(0.1, 1.0, 10):
            delta = np.array([_piece_delta(t, a, u, l1) for a, u in zip(axis, unit, strict=True)])
            assert (delta <= t * unit + 1e-15).all()
            moved = np.linalg.norm(bodies.world_spheres(qa + t * dq)[:, :3] - start, axis=1)
            assert (moved <= delta[member] + 1e-12).all()
        moving = unit > 0
        ratios.append(np.median(delta[moving] / unit[moving]))
        for d in (0.0, 0.01, 0.05):
            for a, u in zip(axis[moving][:20], unit[moving][:20], strict=True):
                h = _piece_reach(d, a, u, l1)
                assert _piece_delta(min(h, 1.0), a, u, l1) <= d + 1e-12
                if 0.0 < h < 1.0:
                    assert _piece_delta(h * (1 + 1e-6), a, u, l1) > d
    assert np.median(ratios) < 0.8


def test_swept_check_is_sound_and_refutes_a_crossing(panda, bodies, blocked, rng) -> None:
    """A proven segment is clear at 60 points (NumPy); the blocked straight line is not
    proven; a stationary clear segment is; per-sphere rates in place of the clusters' are
    refused."""
    scene, qa, qb = blocked
    coll = bodies.kernel_data(scene, MARGIN, True)
    reach = cluster_reach(bodies)
    fk = panda.fk_data
    assert not chain_segment_clear(*fk, qa, qb, coll, reach, 12)
    assert chain_segment_clear(*fk, qa, qa, coll, reach, 12)
    with pytest.raises(ValueError, match="one row per sphere cluster"):
        chain_segment_clear(*fk, qa, qb, coll, chain_reach(bodies), 12)  # (per sphere)
    proven = 0
    for _ in range(30):
        a = qa + rng.normal(scale=0.05, size=7)
        b = a + rng.normal(scale=0.2, size=7)
        if chain_segment_clear(*fk, a, b, coll, reach, 12):
            proven += 1
            for t in np.linspace(0.0, 1.0, 60):
                assert min(bodies.clearances(a + t * (b - a), scene).values()) >= 0.0
    assert proven >= 10


def test_a_paths_check_carries_each_segments_end_and_stays_sound(panda, bodies, blocked,
                                                                 rng) -> None:  # fmt: skip
    """chain_path_unproven starts each segment from what the last proved at its end: every
    segment it proves is clear at 40 points (NumPy), it flags the blocked line's segments
    that cross the sphere (and those only where a segment alone is not proven either), and
    a path with one crossing segment in its middle is flagged there, not before."""
    scene, qa, qb = blocked
    coll = bodies.kernel_data(scene, 0.0, True)
    reach = cluster_reach(bodies)
    fk = panda.fk_data
    for _ in range(6):
        path = np.cumsum(np.vstack([qa + rng.normal(scale=0.05, size=7),
                                    rng.normal(scale=0.03, size=(24, 7))]), axis=0)  # fmt: skip
        out = np.zeros(24, dtype=np.bool_)
        chain_path_unproven(*fk, path, coll, reach, 12, False, out)
        for k in np.flatnonzero(~out):
            a, b = path[k], path[k + 1]
            for t in np.linspace(0.0, 1.0, 40):
                assert min(bodies.clearances(a + t * (b - a), scene).values()) >= 0.0
    line = np.array([qa + t * (qb - qa) for t in np.linspace(0.0, 1.0, 17)])
    out = np.zeros(16, dtype=np.bool_)
    assert chain_path_unproven(*fk, line, coll, reach, 12, False, out) >= 1
    alone = [not chain_segment_clear(*fk, a, b, coll, reach, 12)
             for a, b in itertools.pairwise(line)]  # fmt: skip
    assert list(out) == alone
    free = [k for k in range(16) if not alone[k]]
    first_bad = alone.index(True)
    assert free and first_bad > 0
    out[:] = True
    assert chain_path_unproven(*fk, line, coll, reach, 12, True, out) == 1
    assert list(np.flatnonzero(out)) == [first_bad]


def test_plan_around_a_sphere_is_collision_free_for_coal(panda, bodies, blocked) -> None:
    """The straight line collides (coal agrees); the plan goes around: every waypoint the
    margin clear (NumPy), coal >= 0 along every stage, ends exactly at the goal, and costs
    more energy than the blocked line."""
    scene, qa, qb = blocked
    line = [qa + t * (qb - qa) for t in np.linspace(0, 1, 9)]
    assert min(panda_clearance(q, scene.obstacles) for q in line) < 0.0  # would catch it
    plan = kinopt.plan_path(panda, qa, qb, scene=scene, collision=bodies, time_budget=None)
    assert plan.success and plan.status is Status.CONVERGED, plan.message
    assert plan.path.shape == (33, 7) and plan.velocities.shape == (32, 7)
    np.testing.assert_array_equal(plan.path[0], qa)
    np.testing.assert_array_equal(plan.path[-1], qb)
    np.testing.assert_allclose(plan.velocities, 32 * np.diff(plan.path, axis=0))
    for q in plan.path:
        assert _clear(bodies, scene, q)
    for a, b in itertools.pairwise(plan.path):
        for t in (0.0, 0.5):
            assert panda_clearance(a + t * (b - a), scene.obstacles) >= 0.0
    assert plan.energy > 0.5 * float((qb - qa) @ (qb - qa))
    assert plan.limit_margin >= 0.0
    name, dist = plan.closest
    assert dist >= MARGIN and name in plan.message


def test_plan_around_a_mesh_obstacle_is_collision_free_for_coal(panda, bodies, blocked,
                                                                tmp_path) -> None:  # fmt: skip
    """Issue 33: a mesh obstacle (a 16 cm cube as an STL file, where the blocking ball was)
    is planned around; coal, given the same cube as a box, finds every stage clear."""
    import trimesh

    _, qa, qb = blocked
    centre = panda.fk(0.5 * (qa + qb))[:3, 3]
    trimesh.creation.box(extents=[0.16, 0.16, 0.16]).export(tmp_path / "cube.stl")
    scene = Scene([{"type": "mesh", "path": str(tmp_path / "cube.stl"),
                    "center": centre.tolist()}])  # fmt: skip
    cube = [{"type": "box", "center": centre.tolist(), "size": [0.16, 0.16, 0.16]}]
    assert _clear(bodies, scene, qa) and _clear(bodies, scene, qb)
    plan = kinopt.plan_path(panda, qa, qb, scene=scene, collision=bodies, time_budget=None)
    assert plan.success, plan.message
    for a, b in itertools.pairwise(plan.path):
        for t in (0.0, 0.25, 0.5, 0.75):
            assert panda_clearance(a + t * (b - a), cube) >= 0.0


def _grasp_scene(bodies: ChainBodies, q: np.ndarray, gap: float) -> Scene:
    """A 5 cm ball beyond the hand at q (outward from the base), ``gap`` [m] from the
    nearest collision sphere."""
    spheres = bodies.world_spheres(q)[bodies.group == bodies.links.index("panda_hand")]
    hand = spheres[np.argmax(np.linalg.norm(spheres[:, :2], axis=1))]  # (farthest out)
    out = np.array([hand[0], hand[1], 0.0]) / np.linalg.norm(hand[:2])
    lo, hi = 0.0, 0.5
    for _ in range(60):  # bisection on the ball's offset for the exact gap
        mid = 0.5 * (lo + hi)
        scene = Scene([{"type": "sphere", "center": (hand[:3] + mid * out).tolist(),
                        "radius": 0.05}])  # fmt: skip
        lo, hi = (mid, hi) if min(bodies.clearances(q, scene).values()) < gap else (lo, mid)
    return scene


def test_a_goal_closer_than_the_margin_is_a_grasp_the_plan_reaches(panda, bodies, blocked
                                                                    ) -> None:  # fmt: skip
    """Issue 33: the margin is a preference. A goal 3 mm from a ball (margin 1 cm) is
    accepted; the stages next to it ask for half its clearance, climbing back to the margin,
    which every other stage keeps; the clearance of every stage is reported and met; coal
    finds the meshes clear along the way; the message says where the margin was eased."""
    _, _, qb = blocked
    scene = _grasp_scene(bodies, qb, 0.003)
    rng = np.random.default_rng(2)
    qa = panda.random_configuration(rng)
    while not _clear(bodies, scene, qa, 0.05):
        qa = panda.random_configuration(rng)
    assert min(bodies.clearances(qb, scene).values()) == pytest.approx(0.003, abs=1e-6)
    plan = kinopt.plan_path(panda, qa, qb, scene=scene, collision=bodies, time_budget=None)
    assert plan.success, plan.message
    assert "eased to 0.0015 m next to the goal" in plan.message
    m = plan.stage_margin
    assert m.shape == (32,) and m[-1] == pytest.approx(0.0015) and np.all(m[:-3] == MARGIN)
    assert np.all(np.diff(m[-4:]) < 0)  # climbing back to the margin away from the goal
    assert np.all(plan.stage_clearance >= m - 1e-9)
    assert plan.stage_clearance[-1] <= 0.003 + 1e-9  # (the goal itself is 3 mm clear)
    for a, b in itertools.pairwise(plan.path):
        for t in (0.0, 0.5):
            assert panda_clearance(a + t * (b - a), scene.obstacles) >= 0.0
    data = plan.to_dict()
    assert len(data["stage_clearance"]) == 32 and data["stage_margin"][-1] == m[-1]


def test_a_way_narrower_than_the_margin_is_taken_with_the_margin_eased(panda, bodies) -> None:
    """Issue 33: the margin is a preference along the way too. A floor 30 cm below the
    shoulder and a margin of 0.5 m: no stage can keep it (link 1 turns about the vertical at
    a fixed height), so every stage's margin is eased to what its samples reach, the plan
    succeeds, says so, and meets each stage's eased clearance (NumPy's distances)."""
    scene = Scene([{"type": "box", "center": [0.0, 0.0, -0.1], "size": [3.0, 3.0, 0.2]}])
    qa = np.array([-0.6, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8])
    qb = np.array([0.6, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8])
    plan = kinopt.plan_path(panda, qa, qb, scene=scene, collision=bodies, margin=0.5,
                            self_collision=False, stages=8, time_budget=None)  # fmt: skip
    assert plan.success, plan.message
    assert "where the way is narrower than the margin" in plan.message
    assert "between the robot's links" not in plan.message  # (no pairs checked)
    m = plan.stage_margin
    assert np.all(m < 0.5) and np.all(m > 0.0)
    assert np.all(plan.stage_clearance >= m - 1e-9)
    for k, (a, b) in enumerate(itertools.pairwise(plan.path)):
        for t in (0.0, 0.5, 1.0):
            assert min(bodies.clearances(a + t * (b - a), scene, False).values()) >= m[k]


def _pair_distance(bodies: ChainBodies, q: np.ndarray) -> float:
    """The smallest sphere distance [m] between the robot's own links at q."""
    return min(bodies.clearances(q, Scene(), True).values())


def test_the_robots_own_links_keep_the_self_margin(panda, bodies) -> None:
    """Issue 33: the links keep ``self_margin`` from each other (default 0: not touching),
    the obstacles the margin. A goal whose hand folds to 3 mm of link 5: with the default
    nothing is eased and every stage keeps the margin as the margins measure it (the pair's
    distance plus margin - self_margin); the pair stays apart at every sample; with
    self_margin = margin the goal's stages are eased, as for a grasp, and the pair keeps
    each stage's margin (NumPy's distances)."""
    qb = np.array([-0.559, -1.033, -1.201, -1.989, 0.589, 0.015, -1.335])
    lo, hi = 0.015, 0.6
    for _ in range(60):  # bisection on joint 6 for a pair 3 mm apart
        qb[5] = 0.5 * (lo + hi)
        lo, hi = (qb[5], hi) if _pair_distance(bodies, qb) < 0.003 else (lo, qb[5])
    assert _pair_distance(bodies, qb) == pytest.approx(0.003, abs=1e-6)
    qa = np.array([0.3, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8])
    plan = kinopt.plan_path(panda, qa, qb, collision=bodies, time_budget=None)
    assert plan.success, plan.message
    assert "eased" not in plan.message and np.all(plan.stage_margin == MARGIN)
    assert np.all(plan.stage_clearance >= MARGIN)
    assert "0 m between the robot's links" in plan.message
    samples = [a + t * (b - a) for a, b in itertools.pairwise(plan.path) for t in (0, 0.5, 1)]
    assert min(_pair_distance(bodies, q) for q in samples) >= 0.0
    kept = kinopt.plan_path(panda, qa, qb, collision=bodies, self_margin=MARGIN, time_budget=None)
    assert kept.success, kept.message
    assert "eased to 0.0015 m next to the goal" in kept.message
    m = kept.stage_margin
    assert m[-1] == pytest.approx(0.0015) and np.all(m[:-3] == MARGIN)
    for k, (a, b) in enumerate(itertools.pairwise(kept.path)):
        for t in (0.0, 0.5, 1.0):
            assert _pair_distance(bodies, a + t * (b - a)) >= m[k] - 1e-9


def test_a_free_straight_line_is_the_global_minimum(panda, bodies, blocked) -> None:
    scene, qa, _ = blocked
    qb = qa + 0.05
    plan = kinopt.plan_path(panda, qa, qb, scene=scene, collision=bodies, stages=8)
    assert plan.success and "global minimum" in plan.message
    np.testing.assert_allclose(plan.path, qa + np.linspace(0, 1, 9)[:, None] * (qb - qa))
    assert plan.energy == pytest.approx(0.5 * float((qb - qa) @ (qb - qa)))


def test_an_endpoint_a_hair_beyond_a_limit_is_clamped_and_said(panda, bodies, blocked
                                                               ) -> None:  # fmt: skip
    """A request at a limit the URDF rounded (2.7e-6 rad beyond, as MBM's roll joints):
    clamped into the limits, the message says which joint moved and by how much; beyond
    the stated tolerance it is refused, and endpoint_tolerance=0 refuses the hair too."""
    scene, qa, _ = blocked
    qa = qa.copy()
    qa[6] = panda.upper[6] - 0.05
    qb = qa.copy()
    qb[6] = panda.upper[6] + 2.7e-6
    plan = kinopt.plan_path(panda, qa, qb, scene=scene, collision=bodies, stages=4)
    assert plan.success, plan.message
    assert plan.path[-1, 6] == panda.upper[6] and plan.limit_margin >= 0.0
    assert "q_goal clamped into the limits (joint 6 by 2.7e-06)" in plan.message
    with pytest.raises(KinoptError, match=r"q_goal must lie inside the limits \(within 0\)"):
        kinopt.plan_path(panda, qa, qb, scene=scene, collision=bodies, endpoint_tolerance=0)
    qb[6] = panda.upper[6] + 2e-3
    with pytest.raises(KinoptError, match=r"q_goal must lie inside the limits .* joint 6"):
        kinopt.plan_path(panda, qa, qb, scene=scene, collision=bodies)
    with pytest.raises(KinoptError, match="endpoint_tolerance"):
        kinopt.plan_path(panda, qa, qa, scene=scene, collision=bodies, endpoint_tolerance=-1)


def test_continuous_joints_take_the_short_way() -> None:
    """Kinova's joints 0, 3 and 5 are continuous: a goal written near -pi from a start
    near +pi is reached through pi (0.28 rad), not the long way round (6 rad), and the
    straight line to that equivalent is the global minimum (energy sum of squared steps)."""
    from robots import CHAINS, urdf_path

    _, base, tip = CHAINS["kinova"]
    kinova = kinopt.SerialChain.from_urdf(urdf_path("kinova"), base_link=base, tip_link=tip)
    qa = np.array([3.0, 2.0, 1.5, 3.0, 1.5, 3.0])
    qb = np.array([-3.0, 2.1, 1.5, -3.1, 1.5, 3.0 + 4.0 * np.pi])
    plan = kinopt.plan_path(kinova, qa, qb, stages=4, self_collision=False)
    assert plan.success and "global minimum" in plan.message
    short = qb - np.array([-2.0, 0.0, 0.0, -2.0, 0.0, 4.0]) * np.pi
    np.testing.assert_allclose(plan.path[-1], short, atol=1e-12)
    assert plan.energy == pytest.approx(0.5 * float((short - qa) @ (short - qa)))
    assert plan.energy < 0.2  # (the long way: 0.5 (6^2 + 0.1^2 + 6.1^2 + (4 pi)^2) = 115)
    assert "continuous joints take the short way" in plan.message
    assert "joint 0 to 3.28319" in plan.message and "joint 5 to 3" in plan.message
    written = kinopt.plan_path(kinova, qa, short, stages=4, self_collision=False)
    assert "short way" not in written.message
    np.testing.assert_allclose(written.path, plan.path, atol=1e-12)


def test_no_way_round_is_in_collision(panda, bodies, blocked) -> None:
    """One stage has no waypoint to move: the blocked line is reported, with its closest
    link, not claimed."""
    scene, qa, qb = blocked
    plan = kinopt.plan_path(panda, qa, qb, scene=scene, collision=bodies, stages=1, restarts=0)
    assert not plan.success and plan.status is Status.IN_COLLISION
    assert plan.closest is not None and plan.closest[0] in plan.message
    assert plan.to_dict()["status"] == "in_collision"


def test_bad_path_input(panda, bodies, blocked) -> None:
    scene, qa, qb = blocked
    inside = np.array(scene.obstacles[0]["center"])
    hit = None
    rng = np.random.default_rng(0)
    for _ in range(5000):  # a configuration whose hand is inside the sphere
        q = panda.random_configuration(rng)
        if np.linalg.norm(panda.fk(q)[:3, 3] - inside) < 0.05:
            hit = q
            break
    assert hit is not None
    with pytest.raises(KinoptError, match="q_start is in collision"):
        kinopt.plan_path(panda, hit, qb, scene=scene, collision=bodies)
    with pytest.raises(KinoptError, match="q_goal is in collision"):
        kinopt.plan_path(panda, qa, hit, scene=scene, collision=bodies)
    far = qb.copy()
    far[3] = 5.0
    with pytest.raises(KinoptError, match=r"inside the limits \(within 0.001\); joint 3"):
        kinopt.plan_path(panda, qa, far, scene=scene, collision=bodies)
    with pytest.raises(KinoptError, match="q_start"):
        kinopt.plan_path(panda, [np.nan] * 7, qb, scene=scene, collision=bodies)
    with pytest.raises(KinoptError, match="q_goal"):
        kinopt.plan_path(panda, qa, qb[:6], scene=scene, collision=bodies)
    with pytest.raises(KinoptError, match="stages"):
        kinopt.plan_path(panda, qa, qb, stages=0, scene=scene, collision=bodies)
    with pytest.raises(KinoptError, match="margin"):
        kinopt.plan_path(panda, qa, qb, margin=-1.0, scene=scene, collision=bodies)
    with pytest.raises(KinoptError, match="self_margin"):
        kinopt.plan_path(panda, qa, qb, self_margin=-1e-3, scene=scene, collision=bodies)
    with pytest.raises(KinoptError, match=r"self_margin must be at most margin \(0.01 m\)"):
        kinopt.plan_path(panda, qa, qb, self_margin=0.02, scene=scene, collision=bodies)
    with pytest.raises(KinoptError, match=r"scene must be a kinopt\.Scene"):
        kinopt.plan_path(panda, qa, qb, scene=[{"type": "sphere"}], collision=bodies)
    with pytest.raises(KinoptError, match=r"model must be a kinopt\.SerialChain or PlanarArm"):
        kinopt.plan_path(kinopt.Robot, qa, qb)
    with pytest.raises(KinoptError, match="limits need lower <= upper"):
        kinopt.plan_path(panda, qa, qb, limits=(1.0, -1.0), scene=scene, collision=bodies)
    with pytest.raises(KinoptError, match="budget"):
        kinopt.plan_path(panda, qa, qb, time_budget=0.0, scene=scene, collision=bodies)


def test_cli_plans_a_chain_among_obstacles(panda, blocked, tmp_path, capsys) -> None:
    """kinopt plan --urdf ... --goal: JSON, the GIF, exit 0; exit 1 where no plan is found
    (one stage, blocked); exit 2 for bad input."""
    from robots import CHAINS, urdf_path

    from kinopt.cli import main

    scene, qa, qb = blocked
    scene_file = tmp_path / "scene.json"
    scene.save(scene_file)
    _, base, tip = CHAINS["panda"]
    chain = ["--urdf", str(urdf_path("panda")), "--base", base, "--tip", tip,
             "--start", ",".join(map(repr, qa.tolist())), "--scene", str(scene_file)]  # fmt: skip
    goal = ["--goal", ",".join(map(repr, qb.tolist()))]
    gif = tmp_path / "panda.gif"
    plan = [*chain, *goal, "--stages", "8", "--time-budget", "none"]
    assert main(["plan", *plan, "--json", "--animate", str(gif)]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["success"] and out["closest"]["distance"] >= MARGIN
    assert len(out["path"]) == 9 and gif.stat().st_size > 0
    assert main(["plan", *chain, *goal, "--stages", "1", "--restarts", "0"]) == 1
    assert "in_collision" in capsys.readouterr().out
    assert main(["plan", *chain]) == 2
    assert "--goal" in capsys.readouterr().err
    assert main(["plan", *chain, *goal, "--target", "1,1"]) == 2
    assert main(["plan", *chain, "--goal", "0,0,0"]) == 2
    capsys.readouterr()
    assert main(["plan", *chain, *goal, "--self-margin", "0.02"]) == 2
    assert "self_margin must be at most margin (0.01 m)" in capsys.readouterr().err
    ball = scene.obstacles[0]  # the same scene as MoveIt YAML: the same plan
    moveit = tmp_path / "scene.yaml"
    moveit.write_text(
        "world:\n  collision_objects:\n    - id: ball\n      primitives: [{type: sphere, "
        f"dimensions: [{ball['radius']!r}]}}]\n      primitive_poses: [{{position: "
        f"{ball['center']!r}, orientation: [0, 0, 0, 1]}}]\n"
    )
    yaml_chain = [*chain[:-1], str(moveit)]
    argv = ["plan", *yaml_chain, *goal, "--stages", "8", "--time-budget", "none", "--json"]
    assert main(argv) == 0
    again = json.loads(capsys.readouterr().out)
    assert again["path"] == out["path"]


def test_planar_arm_goes_around_a_circle() -> None:
    """plan_path on a planar arm (links as segments): the straight joint motion swings the
    arm through a circle, the plan does not (NumPy at 100 points per stage)."""
    arm = kinopt.PlanarArm([1.0, 1.0], lower=[-3.0, -3.0], upper=[3.0, 3.0])
    scene = Scene([{"type": "sphere", "center": [0.0, 1.5, 0.0], "radius": 0.2}])
    qa, qb = np.array([0.2, 0.4]), np.array([2.5, 0.6])
    links = kinopt.PlanarBodies(arm)
    assert min(links.clearances(0.5 * (qa + qb), scene).values()) < 0.0
    plan = kinopt.plan_path(arm, qa, qb, stages=16, scene=scene, time_budget=None)
    assert plan.success, plan.message
    for a, b in itertools.pairwise(plan.path):
        for t in np.linspace(0.0, 1.0, 100):
            assert min(links.clearances(a + t * (b - a), scene).values()) >= 0.0
    np.testing.assert_array_equal(plan.path[-1], qb)


def _table(top: float) -> list[dict]:
    return [{"type": "box", "center": [0.6, 0.0, top - 0.5], "size": [0.5, 0.8, 1.0]}]


def test_a_grasp_the_spheres_overlap_but_the_meshes_clear_is_planned_on_refitted_spheres(
    panda, bodies
) -> None:
    """Exact geometry where it decides: the fingers 4 mm above a table on their meshes
    (coal), which the default spheres (up to 1 cm beyond the meshes) overlap. plan_path
    fits the fingers' spheres again to within 3 mm, plans on those, says so, and coal
    finds the whole plan clear; a goal the meshes themselves enter is still refused."""
    goal = np.array([0.0, 0.7, 0.0, -1.9, 0.0, 2.6, 0.785])
    bottom = panda_clearance(goal, _table(-1.0)) - 1.0  # the meshes' lowest point over it
    scene = Scene(_table(bottom - 0.004))
    assert panda_clearance(goal, _table(bottom - 0.004)) == pytest.approx(0.004, abs=2e-4)
    assert min(bodies.clearances(goal, scene).values()) < 0.0  # the default fit overlaps
    start = np.array([0.0, 0.0, 0.0, -2.0, 0.0, 2.0, 0.785])
    plan = kinopt.plan_path(panda, start, goal, scene=scene, collision=bodies, time_budget=None)
    assert plan.success, plan.message
    assert "fitted again to within 3 mm" in plan.message and "q_goal" in plan.message
    for a, b in itertools.pairwise(plan.path):
        for t in np.linspace(0.0, 1.0, 20):
            assert panda_clearance(a + t * (b - a), scene.obstacles) >= 0.0
    limits = np.full(7, 2.0)
    traj = plan_trajectory(panda, plan.path, limits, 4.0 * limits, scene=scene, collision=bodies)
    spline = time_parameterize(plan.path, limits, 4.0 * limits)
    assert traj.duration == pytest.approx(spline.duration)  # the spline proven, on the refit
    fine = bodies.refined(["panda_leftfinger", "panda_rightfinger"])
    assert fine is bodies.refined(["panda_rightfinger", "panda_leftfinger"])  # kept
    assert len(fine.radii) > len(bodies.radii) and fine.fitted == bodies.fitted
    inside = Scene(_table(bottom + 0.002))  # the fingers' meshes 2 mm into the table
    with pytest.raises(KinoptError, match="q_goal is in collision"):
        kinopt.plan_path(panda, start, goal, scene=inside, collision=bodies)
