"""IK, tracking and motion planning through the constrained solvers (method="sqp" / "ipm",
kinopt.ik.constrained, MotionProblem.constrained): the same answers as the default methods,
limits as bounds, collision distances as inequalities, warm starts, bad input."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import kinopt
from kinopt.collision import PlanarBodies, Scene
from kinopt.collision.chain_rows import chain_clearance_constraints
from kinopt.errors import KinoptError
from kinopt.ik.constrained import CAP_BAND, SMOOTH_MIN
from kinopt.optimize.ipm import ipm
from kinopt.optimize.nlp import kkt_residuals
from kinopt.optimize.sqp import sqp
from kinopt.planning.motion_problem import build_motion

METHODS = ("sqp", "ipm")


@pytest.mark.parametrize("method", METHODS)
def test_planar_ik_reaches_the_target_to_machine_precision(method: str) -> None:
    arm = kinopt.PlanarArm([3, 2, 1, 1])
    solver = kinopt.IKSolver(arm, method=method, time_budget=None, restarts=5)
    res = solver.solve([1.0, 2.0], q0=[0.3] * 4)
    assert res.success and res.position_error < 1e-12
    assert res.method == method
    np.testing.assert_allclose(arm.fk(res.q), [1.0, 2.0], atol=1e-12)
    assert res.history.x.shape == (res.nit + 1, 4)
    out = solver.solve([8.0, 0.0])
    assert out.status is kinopt.Status.UNREACHABLE and not out.success


@pytest.mark.parametrize("method", METHODS)
def test_limits_are_bounds(method: str) -> None:
    """A target that the free arm reaches by bending joint 1 past 1 rad: with the limit the
    solve still succeeds, the joint stays within it (on it, for SQP)."""
    arm = kinopt.PlanarArm([1.0, 1.0, 1.0], lower=-1.0, upper=1.0)
    target = arm.fk([0.2, 1.0, 0.9])
    res = kinopt.IKSolver(arm, method=method, time_budget=None, restarts=20).solve(target)
    assert res.success
    assert ((res.q >= -1.0) & (res.q <= 1.0)).all()


def _planar_scene() -> tuple[kinopt.PlanarArm, Scene, PlanarBodies]:
    arm = kinopt.PlanarArm([0.5] * 8, lower=-2.6, upper=2.6)
    scene = Scene([
        {"type": "sphere", "center": [1.6, 0.4, 0.0], "radius": 0.4},
        {"type": "sphere", "center": [-0.8, 2.0, 0.0], "radius": 0.5},
    ])  # fmt: skip
    return arm, scene, PlanarBodies(arm, 0.05)


@pytest.mark.parametrize("method", METHODS)
def test_planar_ik_among_circles_is_clear(method: str) -> None:
    """Every success is at least the margin clear on the bodies (re-checked with NumPy), as
    often as LM's; the constrained problem's KKT conditions hold at an attempt's end."""
    arm, scene, bodies = _planar_scene()
    rng = np.random.default_rng(5)
    solver = kinopt.IKSolver(arm, method=method, scene=scene, collision=bodies, margin=0.05,
                             time_budget=None, restarts=10)  # fmt: skip
    lm = kinopt.IKSolver(arm, scene=scene, collision=bodies, margin=0.05, time_budget=None,
                         restarts=10)  # fmt: skip
    ok = ok_lm = 0
    for _ in range(12):
        while True:
            q = arm.random_configuration(rng)
            if min(bodies.clearances(q, scene).values()) >= 0.05:
                break
        target = arm.fk(q)
        res = solver.solve(target)
        ok += res.success
        ok_lm += lm.solve(target).success
        if res.success:
            assert min(bodies.clearances(res.q, scene).values()) >= 0.05
            assert res.closest is not None and res.closest[1] >= 0.05
    assert ok >= ok_lm - 1 and ok >= 10
    problem = solver.constrained_problem(target)
    assert problem.m == 8 * 2 + len(bodies.pairs)
    out = (sqp if method == "sqp" else ipm)(problem, solver.solve(target).q)
    _, g, c, jac = problem.derivatives(out.x)
    assert c.min() >= -1e-9 and c.max() <= CAP_BAND / 2 + 1e-9
    kkt = kkt_residuals(out.x, g, c, jac, 0, out.multipliers, out.lower_multipliers,
                        out.upper_multipliers, problem.lower, problem.upper)  # fmt: skip
    assert max(kkt) <= 1e-9


def _suite_problem(index: int, method: str) -> tuple[object, np.ndarray]:
    """Problem ``index`` of the planar family of benchmarks/data/constrained_suite.json (an
    8-link arm among 3 circles, a clear start) and its start."""
    data = Path(__file__).parents[1] / "benchmarks" / "data" / "constrained_suite.json"
    entry = [e for e in json.loads(data.read_text()) if e["family"] == "planar-ik"][index]
    arm = kinopt.PlanarArm([0.5] * 8, lower=-2.6, upper=2.6)
    solver = kinopt.IKSolver(arm, method=method, scene=Scene(entry["obstacles"]),
                             collision=PlanarBodies(arm, 0.05), margin=entry["margin"],
                             table_seeds=0)  # fmt: skip
    return solver.constrained_problem(entry["target"]), np.array(entry["x0"])


def test_saturated_clearances_are_continuously_differentiable() -> None:
    """c = sat(d - m') (kinopt.collision.chain_rows.clearance_inequalities): the Jacobian matches
    central differences at random configurations, many of them inside the saturation band
    where the old cap min(d - m', band) had its kink, and c never exceeds band / 2."""
    problem, _ = _suite_problem(0, "sqp")
    rng = np.random.default_rng(2)
    inside = 0
    for _ in range(40):
        q = rng.uniform(-2.6, 2.6, 8)
        _, _, c, jac = problem.derivatives(q)
        inside += int(((c > 0) & (c < CAP_BAND / 2)).sum())
        assert c.max() <= CAP_BAND / 2 + 1e-15
        h = 1e-6
        fd = np.array([(problem.values(q + h * e)[1] - problem.values(q - h * e)[1]) / (2 * h)
                       for e in np.eye(8)]).T  # fmt: skip
        np.testing.assert_allclose(jac, fd, atol=1e-6)
    assert inside >= 20


def _panda_suite_problem(index: int, method: str, panda) -> tuple[object, np.ndarray]:
    """Problem ``index`` of the suite's Panda family (6-D pose among 10 spheres)."""
    data = Path(__file__).parents[1] / "benchmarks" / "data" / "constrained_suite.json"
    entry = [e for e in json.loads(data.read_text()) if e["family"] == "panda-ik"][index]
    solver = kinopt.IKSolver(panda, method=method, scene=Scene(entry["obstacles"]),
                             margin=entry["margin"], table_seeds=0)  # fmt: skip
    return solver.constrained_problem(np.array(entry["target"])), np.array(entry["x0"])


def test_chain_clearances_are_a_smooth_conservative_minimum(panda) -> None:
    """A chain row's distance is the smooth minimum of its spheres' (SMOOTH_MIN): never
    above the hard minimum, at most k log N below it, its Jacobian the central differences;
    and the interior point converges where, on the hard minimum's kink (two spheres equally
    near an obstacle), its line search stalled for 500 iterations."""
    problem, x0 = _panda_suite_problem(19, "ipm", panda)
    base, coll, band, _ = problem.data
    m = problem.m
    rng = np.random.default_rng(4)
    near = 0
    for _ in range(30):
        q = np.clip(x0 + 0.3 * rng.normal(size=7), panda.lower, panda.upper)
        soft, hard = np.empty(m), np.empty(m)
        chain_clearance_constraints(base[0], base[1], q, coll, band, True, np.empty((m, 7)),
                                    soft, SMOOTH_MIN)  # fmt: skip
        chain_clearance_constraints(base[0], base[1], q, coll, band, True, np.empty((m, 7)),
                                    hard)  # fmt: skip
        assert (soft <= hard + 1e-15).all()
        assert (hard - soft <= SMOOTH_MIN * np.log(100)).all()
        near += int((hard - soft > 1e-6).sum())
        _, _, _, jac = problem.derivatives(q)
        h = 1e-6
        fd = np.array([(problem.values(q + h * e)[1] - problem.values(q - h * e)[1]) / (2 * h)
                       for e in np.eye(7)]).T  # fmt: skip
        np.testing.assert_allclose(jac, fd, atol=1e-7)
    assert near >= 5  # rows where two spheres are within a few k: the smoothing acts
    res = ipm(problem, x0)
    assert res.success and problem.values(res.x)[1].min() >= 0.0


def test_interior_point_keeps_met_inequalities_met_at_every_iterate() -> None:
    """From a clear start every iterate stays clear (s = c_I(x) for the inequalities met at
    the start): with slacks alone, an iterate of this run is inside a circle (c = -0.55)."""
    problem, x0 = _suite_problem(0, "ipm")
    res = ipm(problem, x0)
    for x in res.history.x:
        assert problem.values(x)[1].min() > 0.0
    assert res.success and res.f < 1e-18


def test_sqp_guard_keeps_a_long_step_from_crossing_a_circle() -> None:
    """Without the feasibility guard, SQP's first steps from this start crossed an obstacle
    whose saturated distance had no gradient, and it ended stuck at an infeasible point
    (violation 0.30); with it, the target is reached clear."""
    problem, x0 = _suite_problem(16, "sqp")
    res = sqp(problem, x0)
    assert res.success and res.f < 1e-18
    assert problem.values(res.x)[1].min() >= -1e-12


def test_an_obstacle_between_start_and_target_constrains_the_sqp_path() -> None:
    """The plain least-squares solve from this start ends with its elbow at (0.6, 0.8);
    with a circle there, the constrained solve finds the other elbow."""
    arm = kinopt.PlanarArm([1.0, 1.0])
    scene = Scene([{"type": "sphere", "center": [0.6, 0.8, 0.0], "radius": 0.15}])
    target = [0.0, 1.6]
    plain = kinopt.IKSolver(arm, method="sqp", time_budget=None, restarts=0).solve(
        target, q0=[0.3, 0.2]
    )
    bodies = PlanarBodies(arm, 0.02)
    assert min(bodies.clearances(plain.q, scene).values()) < 0.0
    res = kinopt.IKSolver(arm, method="sqp", scene=scene, collision=bodies, time_budget=None,
                          restarts=20).solve(target, q0=[0.3, 0.2])  # fmt: skip
    assert res.success
    assert min(bodies.clearances(res.q, scene).values()) >= 0.01
    assert arm.joint_positions(res.q)[1, 0] < 0.0  # the other elbow


@pytest.mark.parametrize("method", METHODS)
def test_warm_start_tracking_takes_a_third_of_the_cold_iterations(method: str) -> None:
    """Along a circle of 1 mm steps, a Tracker warm-started with q and the multipliers
    needs at most a third of the iterations of cold solves (from the solver's default
    start): 3 against 9 for the interior point (its damping floor 1e-4 contracts the
    residual by ~3e-4 a step, so 1 mm takes three steps to the 1e-12 m polish level)."""
    arm, scene, bodies = _planar_scene()
    q0 = np.full(8, 0.3)
    while min(bodies.clearances(q0, scene).values()) < 0.05:
        q0 = q0 * 0.9
    center = arm.fk(q0) - [0.05, 0.0]
    targets = kinopt.cartesian_path("circle", center, 0.05, 300)[:40]
    tracker = kinopt.Tracker(arm, q0, method=method, scene=scene, collision=bodies,
                             margin=0.05)  # fmt: skip
    cold = kinopt.IKSolver(arm, method=method, scene=scene, collision=bodies, margin=0.05,
                           time_budget=None, restarts=0, table_seeds=0)  # fmt: skip
    assert tracker.step(targets[0]).success  # the first solve: q0's own target, multipliers
    warm_it = cold_it = 0
    for t in targets[1:]:
        res = tracker.step(t)
        assert res.success
        warm_it += res.nit
        cold_it += cold.solve(t).nit
    assert 3 * warm_it <= cold_it, (warm_it, cold_it)


def test_solve_warm_and_bad_input() -> None:
    arm = kinopt.PlanarArm([1.0, 1.0, 1.0], lower=-2.0, upper=2.0)
    solver = kinopt.IKSolver(arm, method="ipm", time_budget=None, restarts=3)
    res, lam = solver.solve_warm([1.0, 1.0])
    assert res.success and lam.shape == (0,)
    again, _ = solver.solve_warm([1.0, 1.001], res.q, lam)
    assert again.success
    with pytest.raises(KinoptError, match="multipliers"):
        solver.solve_warm([1.0, 1.0], res.q, np.zeros(3))
    with pytest.raises(KinoptError, match="finite"):
        solver.solve([np.nan, 1.0])
    with pytest.raises(KinoptError, match="limits"):
        solver.solve([1.0, 1.0], q0=[3.0, 0.0, 0.0])
    with pytest.raises(KinoptError, match="solve_warm needs"):
        kinopt.IKSolver(arm).solve_warm([1.0, 1.0])
    with pytest.raises(KinoptError, match="method must be one of"):
        kinopt.IKSolver(arm, method="newton")  # type: ignore[arg-type]
    arm2, scene, bodies = _planar_scene()
    coll = kinopt.IKSolver(arm2, method="sqp", scene=scene, collision=bodies, time_budget=None,
                           restarts=0)  # fmt: skip
    inside = np.zeros(8)
    inside[0] = np.arctan2(0.4, 1.6)  # the arm straight through the first circle
    with pytest.raises(KinoptError, match="collision"):
        coll.solve([1.0, 1.0], q0=inside)
    batch = solver.solve_batch([[1.0, 1.0], [9.0, 0.0]])
    assert batch.success.tolist() == [True, False]
    assert batch.statuses[1] is kinopt.Status.UNREACHABLE


@pytest.mark.parametrize("method", METHODS)
def test_plan_motion_matches_the_augmented_lagrangian(method: str) -> None:
    """The seed's example: the same minimum energy as the augmented Lagrangian, the
    constraint met to 1e-10; with limits, inside them."""
    arm = kinopt.PlanarArm([3, 2, 2])
    ref = kinopt.plan_motion(arm, [np.pi / 2] * 3, [2, 1], stages=20, restarts=0)
    plan = kinopt.plan_motion(arm, [np.pi / 2] * 3, [2, 1], stages=20, restarts=0, method=method)
    assert plan.success and plan.method == method
    assert plan.energy == pytest.approx(ref.energy, rel=1e-8)
    assert plan.constraint_violation <= 1e-10
    limited = kinopt.PlanarArm([1.0] * 6, lower=-1.2, upper=1.2)
    plan = kinopt.plan_motion(limited, [0.3] * 6, [2.0, 3.0], stages=10, restarts=0, method=method)
    ref = kinopt.plan_motion(limited, [0.3] * 6, [2.0, 3.0], stages=10, restarts=0)
    assert plan.success and plan.limit_margin >= 0.0
    assert plan.energy == pytest.approx(ref.energy, rel=1e-6)


def test_motion_constrained_form_is_the_same_problem() -> None:
    """waypoints / velocities invert each other; the energy and the tip constraint of the
    constrained form equal the penalty form's at the same plan."""
    arm = kinopt.PlanarArm([1.0] * 4, lower=-2.0, upper=2.0)
    problem = build_motion(arm, [0.2] * 4, [1.5, 2.0], stages=6)
    rng = np.random.default_rng(0)
    phi = rng.normal(size=24) * 0.3
    x = problem.waypoints(phi)
    np.testing.assert_allclose(problem.velocities(x), phi, atol=1e-12)
    cp = problem.constrained()
    f, c = cp.values(x)
    assert f == pytest.approx(problem.energy(phi), rel=1e-12)
    np.testing.assert_allclose(c, problem.constraint(phi), atol=1e-12)
    np.testing.assert_array_equal(cp.lower, np.tile(problem.lower, 6))


def test_plan_motion_among_circles_with_sqp() -> None:
    """Among obstacles the SQP plan (the search of 16 starts, no time budget) is a success the swept
    check proves collision-free (the single solve from phi = 0 is not, as the augmented
    Lagrangian's is not)."""
    arm = kinopt.PlanarArm([1.0] * 4)
    scene = Scene([{"type": "sphere", "center": [2.0, 1.2, 0.0], "radius": 0.4}])
    plan = kinopt.plan_motion(arm, [0.0] * 4, [0.5, 3.0], stages=8, scene=scene, method="sqp",
                              restarts=15, time_budget=None)  # fmt: skip
    assert plan.success, plan.message
    assert plan.closest is not None and plan.closest[1] >= 0.01


@pytest.mark.parametrize("method", METHODS)
def test_panda_pose_among_spheres(method: str, panda) -> None:
    """The Panda's 6-D pose among spheres: successes to 1e-9 m / 1e-9 rad inside the limits
    and at least the margin clear on its URDF collision spheres (re-checked with NumPy);
    without a scene the same callback runs with no constraint rows."""
    scene = Scene([
        {"type": "sphere", "center": [0.45, 0.25, 0.45], "radius": 0.08},
        {"type": "sphere", "center": [0.2, -0.45, 0.6], "radius": 0.1},
    ])  # fmt: skip
    solver = kinopt.IKSolver(panda, method=method, scene=scene, time_budget=None, restarts=10)
    bodies = solver.bodies
    assert bodies is not None
    rng = np.random.default_rng(2)
    ok = 0
    for _ in range(5):
        while True:
            q = panda.random_configuration(rng)
            if min(bodies.clearances(q, scene).values()) >= 0.01:
                break
        res = solver.solve(panda.fk(q))
        if res.success:
            ok += 1
            assert res.position_error <= 1e-9 and res.rotation_error <= 1e-9
            assert ((res.q >= panda.lower) & (res.q <= panda.upper)).all()
            assert min(bodies.clearances(res.q, scene).values()) >= 0.01
    assert ok >= 4
    free = kinopt.IKSolver(panda, method=method, time_budget=None, restarts=10)
    assert free.constrained_problem(panda.fk(q)).m == 0
    assert free.solve(panda.fk(q)).success


@pytest.mark.parametrize("method", METHODS)
def test_the_restart_loop_tells_the_clock_from_the_count(method: str) -> None:
    """A target in reach but not within the limits: with restarts left when the time is
    spent, TIME_BUDGET; with every restart spent (a count), what they found."""
    arm = kinopt.PlanarArm([1.0, 1.0, 1.0], lower=-0.5, upper=0.5)
    timed = kinopt.IKSolver(arm, method=method, time_budget=0.02).solve([0.0, 2.5])
    assert timed.status is kinopt.Status.TIME_BUDGET and "time budget" in timed.message
    counted = kinopt.IKSolver(arm, method=method, time_budget=None, restarts=3).solve([0.0, 2.5])
    assert counted.status is kinopt.Status.LOCAL_MINIMUM and counted.attempts == 4
