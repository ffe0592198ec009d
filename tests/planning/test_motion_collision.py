"""Minimum-energy motion among obstacles (planar arms): the merit's clearance terms against
finite differences, the swept check, plans that stay clear between their configurations."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from conftest import central_difference

import kinopt
from kinopt import KinoptError, Status
from kinopt.collision import PlanarBodies, Scene
from kinopt.collision.swept import planar_displacement, segment_clear

ARM = kinopt.PlanarArm([1.0] * 5)
BODIES = PlanarBodies(ARM, 0.05)
SCENE = Scene([{"type": "sphere", "center": [2.5, 1.5, 0.0], "radius": 0.6}])
TARGET = [1.0, 3.0]


def _dense_clearance(path: np.ndarray) -> float:
    """The smallest distance over 200 points of every stage (a check the planner never saw)."""
    ts = np.linspace(0.0, 1.0, 201)
    return min(
        min(BODIES.clearances(a + t * (b - a), SCENE).values())
        for a, b in itertools.pairwise(path)
        for t in ts
    )


def test_displacement_bound_holds(rng) -> None:
    for _ in range(20):
        qa, qb = rng.uniform(-1, 1, 5), rng.uniform(-1, 1, 5)
        bound = planar_displacement(BODIES, qb - qa)
        moved = np.zeros(5)
        for t in np.linspace(0.0, 1.0, 51):
            pa, pt = ARM.joint_positions(qa), ARM.joint_positions(qa + t * (qb - qa))
            moved = np.maximum(moved, np.linalg.norm(pt - pa, axis=1)[1:])  # link ends
        assert (moved <= bound + 1e-12).all()


def test_swept_check() -> None:
    far = Scene([{"type": "sphere", "center": [0.0, -4.0, 0.0], "radius": 0.5}])
    assert segment_clear(BODIES, far, np.zeros(5), np.full(5, 0.2))
    # both ends clear of the circle, the sweep between them through it
    wall = Scene([{"type": "sphere", "center": [3.0, 1.5, 0.0], "radius": 0.3}])
    qa, qb = np.zeros(5), np.array([1.0, 0.0, 0.0, 0.0, 0.0])
    assert min(BODIES.clearances(qa, wall).values()) > 0.0
    assert min(BODIES.clearances(qb, wall).values()) > 0.0
    assert not segment_clear(BODIES, wall, qa, qb)


def test_merit_gradient_with_clearance_terms(rng) -> None:
    problem = kinopt.build_motion(
        ARM, np.zeros(5), TARGET, stages=4, scene=SCENE, collision=BODIES, margin=0.05
    )
    lam = rng.uniform(0.0, 1.0, problem.constraints)
    checked = 0
    while checked < 4:
        phi = rng.uniform(-3.0, 3.0, 20)
        if problem.constraint(phi)[2:].max() == 0.0:
            continue  # no hinge active: nothing of the clearance terms to check
        checked += 1
        fd = central_difference(lambda x: problem.merit(x, 10.0, lam), phi, h=1e-7)
        np.testing.assert_allclose(problem.merit_gradient(phi, 10.0, lam), fd, atol=2e-4)


def test_plan_among_obstacles_is_clear_between_configurations() -> None:
    free = kinopt.plan_motion(ARM, np.zeros(5), TARGET, stages=16, restarts=0)
    assert free.success and _dense_clearance(free.path) < 0.0  # the plain plan collides
    plan = kinopt.plan_motion(
        ARM, np.zeros(5), TARGET, stages=16, restarts=0, scene=SCENE, collision=BODIES,
        margin=0.05,
    )  # fmt: skip
    assert plan.success, plan.message
    assert plan.constraint_violation <= 1e-10
    assert all(min(BODIES.clearances(q, SCENE).values()) >= 0.05 for q in plan.path[1:])
    assert _dense_clearance(plan.path) >= 0.0
    assert plan.closest is not None and plan.closest[1] >= 0.05
    assert "collision-free" in plan.message and plan.energy > free.energy


def test_plan_input_errors() -> None:
    with pytest.raises(KinoptError, match="q_start is in collision"):
        kinopt.plan_motion(ARM, [0.55, 0.0, 0.0, 0.0, 0.0], TARGET, scene=SCENE)
    with pytest.raises(KinoptError, match="scene must be"):
        kinopt.plan_motion(ARM, np.zeros(5), TARGET, scene=[1, 2])
    with pytest.raises(KinoptError, match="margin"):
        kinopt.plan_motion(ARM, np.zeros(5), TARGET, scene=SCENE, margin=-0.1)


def test_target_inside_an_obstacle_is_in_collision() -> None:
    plan = kinopt.plan_motion(
        ARM, np.zeros(5), [2.5, 1.5], stages=4, restarts=0, scene=SCENE, margin=0.05,
        max_outer=30,
    )  # fmt: skip
    assert not plan.success
    assert plan.status in (Status.IN_COLLISION, Status.INFEASIBLE, Status.MAX_ITER)
