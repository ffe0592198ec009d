"""Collision-free IK on chains and planar arms (kinopt.collision.bodies): the clearance rows
against NumPy and finite differences, every claimed success re-checked (coal on the Panda's
real meshes), IN_COLLISION, starts in collision, bad input."""

from __future__ import annotations

import numpy as np
import pytest
from coal_oracle import panda_clearance
from conftest import central_difference

import kinopt
from kinopt import KinoptError, Status
from kinopt.collision import ChainBodies, PlanarBodies, Scene, robot_collision_model
from kinopt.collision.rows import BUFFER

OBSTACLES = [
    {"type": "sphere", "center": [0.5, 0.25, 0.5], "radius": 0.1},
    {"type": "sphere", "center": [0.4, -0.3, 0.3], "radius": 0.12},
    {"type": "box", "center": [0.0, 0.55, 0.2], "size": [0.2, 0.1, 0.4]},
    {"type": "halfspace", "normal": [0, 0, 1], "offset": -0.02},
]
CIRCLES = [
    {"type": "sphere", "center": [2.0, 1.5, 0.0], "radius": 0.5},
    {"type": "sphere", "center": [-1.0, 2.5, 0.0], "radius": 0.6},
    {"type": "capsule", "a": [1.0, -2.5, 0.0], "b": [3.0, -1.0, 0.0], "radius": 0.2},
    {"type": "halfspace", "normal": [0, 1, 0], "offset": -3.5},
]


@pytest.fixture(scope="module")
def bodies(panda) -> ChainBodies:
    return ChainBodies.for_chain(panda)


@pytest.fixture(scope="module")
def solver(panda, bodies) -> kinopt.IKSolver:
    return kinopt.IKSolver(panda, scene=Scene(OBSTACLES), collision=bodies, margin=0.01,
                           restarts=50, time_budget=None)  # fmt: skip


def _rows(solver: kinopt.IKSolver, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The clearance rows of a solve (the residual past the target rows) and their Jacobian."""
    problem = solver.build(np.eye(4) if solver.kind.m == 6 else np.zeros(2))
    r, jac = problem.residual(q)
    return r[solver.kind.m :], jac[solver.kind.m :]


def _check_rows(solver: kinopt.IKSolver, q: np.ndarray) -> int:
    """The rows are zero exactly when the NumPy clearances are m' clear, and their Jacobian
    matches central differences away from the hinge's kink; returns the rows checked."""
    r, jac = _rows(solver, q)
    nearest = min(solver.bodies.clearances(q, solver.scene).values())
    assert (r.max() > 0.0) == (nearest < solver.margin + BUFFER)
    fd = central_difference(lambda v: _rows(solver, v)[0], q, h=1e-7)
    smooth = np.abs(r) > 1e-4
    np.testing.assert_allclose(jac[smooth], fd[smooth], atol=2e-5)
    return int(smooth.sum())


def _free(model, bodies, scene, rng, margin: float) -> np.ndarray:
    while True:
        q = model.random_configuration(rng)
        if min(bodies.clearances(q, scene).values()) >= margin:
            return q


def test_chain_bodies_follow_the_robot(panda, bodies, panda_robot, rng) -> None:
    """Spheres attached to the chain's frames sit where the robot's own model puts them."""
    model = robot_collision_model(panda.urdf, panda_robot)
    for _ in range(3):
        q = panda.random_configuration(rng)
        qr = panda_robot.neutral()
        qr[:7] = q
        expect = model.world_spheres(panda_robot, qr)
        order = np.argsort([bodies.links.index(n) for n in model.links], kind="stable")
        np.testing.assert_allclose(bodies.world_spheres(q), expect[order], atol=1e-12)
    assert bodies.frame[bodies.links.index("panda_link0")] == -1  # static
    assert bodies.frame[bodies.links.index("panda_hand")] == 6  # rides on joint 7


def test_chain_rows_match_numpy_and_finite_differences(panda, solver, rng) -> None:
    checked = sum(_check_rows(solver, panda.random_configuration(rng)) for _ in range(40))
    assert checked > 20


def test_collision_free_ik_is_collision_free_for_coal(panda, solver, bodies, rng) -> None:
    scene = solver.scene
    successes = 0
    for _ in range(25):
        target = panda.fk(_free(panda, bodies, scene, rng, 0.02))
        res = solver.solve(target, q0=_free(panda, bodies, scene, rng, 0.0))
        if res.success:
            successes += 1
            assert res.position_error <= 1e-9 and res.rotation_error <= 1e-9
            assert res.closest is not None and res.closest[1] >= 0.01
            assert min(bodies.clearances(res.q, scene).values()) >= 0.01
            # the spheres enclose the meshes: the real geometry is at least as clear
            assert panda_clearance(res.q, OBSTACLES) >= 0.01 - 1e-9
        else:
            assert res.status in (Status.IN_COLLISION, Status.LOCAL_MINIMUM, Status.TIME_BUDGET)
    assert successes >= 23


def test_a_plain_solve_would_collide(panda, solver, bodies, rng) -> None:
    """The rows are doing the work: without them, solves from the same starts often end in
    an obstacle (so the test above would fail if the rows did nothing)."""
    plain = kinopt.IKSolver(panda)
    scene = solver.scene
    hits = 0
    for _ in range(60):
        target = panda.fk(_free(panda, bodies, scene, rng, 0.02))
        res = plain.solve(target, q0=_free(panda, bodies, scene, rng, 0.0))
        hits += res.success and min(bodies.clearances(res.q, scene).values()) < 0.01
    assert hits >= 2


def test_target_inside_an_obstacle_is_in_collision(panda, solver) -> None:
    target = kinopt.pose([0.5, 0.25, 0.5])  # the first sphere's center
    q0 = solver.solve(kinopt.pose([0.3, 0.0, 0.6])).q
    # every restart spent (a count, not a clock): IN_COLLISION is what they found
    res = kinopt.IKSolver(panda, scene=solver.scene, margin=0.01, time_budget=None,
                          restarts=8).solve(target, q0=q0)  # fmt: skip
    assert res.status is Status.IN_COLLISION and not res.success and res.attempts == 9
    name, dist = res.closest
    assert dist < 0.01 and name.startswith("panda_")
    assert name in res.message and "collision" in res.message
    assert res.to_dict()["closest"]["name"] == name


def test_start_in_collision_raises(panda, solver) -> None:
    q = np.zeros(7)
    q[1], q[3] = 1.5, -0.1  # leaning the arm into the floor
    assert min(solver.bodies.clearances(q, solver.scene).values()) < 0.0
    with pytest.raises(KinoptError, match="q0 is in collision"):
        solver.solve(kinopt.pose([0.3, 0.0, 0.6]), q0=q)
    with pytest.raises(KinoptError, match="q0 is in collision"):
        kinopt.Tracker(panda, q, scene=solver.scene)


def test_tracker_keeps_clear(panda, bodies) -> None:
    """A small sphere put 5 mm outside the elbow's path of a plain tracker: the tracker
    with the scene keeps every step at least the margin clear (by its self-motion)."""
    path = kinopt.cartesian_path("circle", [0.4, 0.0, 0.4], 0.1, 40)
    targets = [kinopt.pose(p, wxyz=[0.0, 1.0, 0.0, 0.0]) for p in path]
    start = kinopt.IKSolver(panda).solve(targets[0], q0=[0, -0.3, 0, -2.2, 0, 2.0, 0.8]).q
    plain = kinopt.Tracker(panda, start, max_step=0.3)
    steps = [plain.step(t).q for t in targets]
    elbow = np.flatnonzero(bodies.group == bodies.links.index("panda_link4"))
    spheres = bodies.world_spheres(steps[20])[elbow]
    c = spheres[np.argmax(np.linalg.norm(spheres[:, :2], axis=1))]  # the outermost one
    out = np.append(c[:2] / np.linalg.norm(c[:2]), 0.0)
    lo, hi = 0.0, 0.3
    for _ in range(50):  # the ball's offset that leaves the plain tracker 5 mm clear at step 20
        mid = 0.5 * (lo + hi)
        scene = Scene([{"type": "sphere", "center": (c[:3] + mid * out).tolist(),
                        "radius": 0.05}])  # fmt: skip
        near = min(bodies.clearances(steps[20], scene, False).values())
        lo, hi = (mid, hi) if near < 0.005 else (lo, mid)
    assert min(bodies.clearances(steps[20], scene, False).values()) < 0.01
    tracker = kinopt.Tracker(panda, start, scene=scene, self_collision=False, max_step=0.3)
    for target in targets:
        res = tracker.step(target)
        assert res.success, res.message
        assert min(bodies.clearances(res.q, scene, False).values()) >= 0.01


def test_planar_rows_match_numpy_and_finite_differences(rng) -> None:
    arm = kinopt.PlanarArm([1.0] * 6)
    scene = Scene(CIRCLES)
    bodies = PlanarBodies(arm, 0.1)
    solver = kinopt.IKSolver(arm, scene=scene, collision=bodies, margin=0.05)
    checked = sum(_check_rows(solver, rng.uniform(-np.pi, np.pi, 6)) for _ in range(60))
    assert checked > 30


def test_planar_self_collision_sign() -> None:
    arm = kinopt.PlanarArm([1.0, 1.0, 1.0, 1.0])
    bodies = PlanarBodies(arm)
    folded = np.array([0.0, 2.5, 2.5, 0.0])  # link 2 crosses link 0, link 3 ends below it
    d = bodies.clearances(folded, Scene(), self_collision=True)
    assert d["link0|link2"] < 0.0 < d["link0|link3"]
    assert d["link0|link3"] == pytest.approx(0.36045213, abs=1e-8)  # link 3's start, (0.48, -0.36)
    solver = kinopt.IKSolver(arm, collision=bodies, margin=0.0)
    r, _jac = _rows(solver, folded)
    assert r[2] == pytest.approx(-d["link0|link2"] + BUFFER)  # the crossing's signed depth
    assert bodies.clearances(np.zeros(4), Scene())["link0|link2"] == pytest.approx(1.0)


def test_planar_ik_among_circles(rng) -> None:
    arm = kinopt.PlanarArm([1.0] * 6)
    scene = Scene(CIRCLES)
    bodies = PlanarBodies(arm, 0.1)
    solver = kinopt.IKSolver(arm, scene=scene, collision=bodies, margin=0.05, restarts=50,
                             time_budget=None)  # fmt: skip
    ok = 0
    for _ in range(40):
        target = arm.fk(_free(arm, bodies, scene, rng, 0.06))
        res = solver.solve(target, q0=_free(arm, bodies, scene, rng, 0.0))
        if res.success:
            ok += 1
            assert min(bodies.clearances(res.q, scene).values()) >= 0.05
    assert ok >= 39
    inside = kinopt.solve_ik(arm, [2.0, 1.5], scene=scene, collision=bodies, margin=0.05,
                             time_budget=None, restarts=20)  # fmt: skip
    assert inside.status is Status.IN_COLLISION


def test_bad_collision_input(panda) -> None:
    arm = kinopt.PlanarArm([1.0, 1.0])
    with pytest.raises(KinoptError, match="scene must be"):
        kinopt.IKSolver(arm, scene=[{"type": "sphere"}])
    with pytest.raises(KinoptError, match="margin"):
        kinopt.IKSolver(arm, scene=Scene(CIRCLES), margin=-1.0)
    with pytest.raises(KinoptError, match="margin"):
        kinopt.IKSolver(arm, scene=Scene(CIRCLES), margin=float("nan"))
    with pytest.raises(KinoptError, match="is a box"):
        kinopt.IKSolver(arm, scene=Scene([OBSTACLES[2]]))
    with pytest.raises(KinoptError, match="off the arm's plane"):
        kinopt.IKSolver(arm, scene=Scene([OBSTACLES[0]]))
    with pytest.raises(KinoptError, match="nothing to avoid"):
        kinopt.IKSolver(arm, scene=Scene())
    with pytest.raises(KinoptError, match="radius"):
        PlanarBodies(arm, -0.1)
    with pytest.raises(KinoptError, match="another model"):
        kinopt.IKSolver(kinopt.PlanarArm([1.0, 1.0]), collision=PlanarBodies(arm))
    chain = kinopt.SerialChain.from_dh([[1.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0]])
    with pytest.raises(KinoptError, match="not read from a URDF"):
        kinopt.IKSolver(chain, scene=Scene(OBSTACLES))


def test_closest_points_and_the_drawing(panda, solver, bodies, tmp_path) -> None:
    from kinopt.viz.collision import plot_collision

    res = solver.solve(kinopt.pose([0.45, -0.1, 0.35], wxyz=[0, 1, 0, 0]))
    name, dist, a, b = bodies.closest_points(res.q, solver.scene)
    assert (name, dist) == pytest.approx(res.closest)
    assert np.linalg.norm(a - b) == pytest.approx(abs(dist), abs=1e-9)  # surface to surface
    fig = plot_collision(bodies, res.q, solver.scene, target=panda.fk(res.q))
    fig.savefig(tmp_path / "panda.png")
    assert (tmp_path / "panda.png").stat().st_size > 10_000
    assert name in fig.axes[0].get_title() or "closest" in fig.axes[0].get_title()


def test_tracker_refuses_a_step_whose_motion_collides() -> None:
    """The solution for a target across the arm is clear, but the straight joint motion to
    it swings the arm through a circle: MOTION_IN_COLLISION, and the tracker stays."""
    arm = kinopt.PlanarArm([1.0, 1.0], lower=[-3.0, -3.0], upper=[3.0, 3.0])
    scene = Scene([{"type": "sphere", "center": [0.0, 1.5, 0.0], "radius": 0.2}])
    tracker = kinopt.Tracker(arm, [0.2, 0.4], scene=scene, margin=0.01)
    res = tracker.step([-1.9, 0.3])
    assert res.status is Status.MOTION_IN_COLLISION and not res.success
    assert min(PlanarBodies(arm).clearances(res.q, scene).values()) >= 0.01  # the end is clear
    assert "not proven collision-free" in res.message
    middle = 0.5 * (res.q + np.array([0.2, 0.4]))
    assert min(PlanarBodies(arm).clearances(middle, scene).values()) < 0.0
    np.testing.assert_array_equal(tracker.q, [0.2, 0.4])
    assert tracker.lost == 1
    assert tracker.step(arm.fk([0.25, 0.45])).success  # a small clear move is taken


def test_a_solution_between_the_margin_and_its_buffer_is_a_success_at_once() -> None:
    """The hinges aim at margin + 0.1 mm; a 6-joint arm's pose has isolated solutions, so an
    IK started at one 10.05 mm clear (margin 1 cm) used to move off it to a compromise and
    report LOCAL_MINIMUM (or search on for another branch). The repair's projection onto
    the target keeps it: CONVERGED at q0, in the first attempt, with the default budget."""
    from robots import CHAINS, urdf_path

    _, base, tip = CHAINS["ur5"]
    ur5 = kinopt.SerialChain.from_urdf(urdf_path("ur5"), base_link=base, tip_link=tip)
    bodies = ChainBodies.for_chain(ur5)
    rng = np.random.default_rng(0)
    checked = 0
    while checked < 4:
        q = np.array([0.0, -1.57, 1.57, -1.57, -1.57, 0.0]) + rng.uniform(-0.8, 0.8, 6)
        center = rng.uniform([-0.6, -0.6, 0.0], [0.6, 0.6, 0.8])
        for _ in range(3):  # move a sphere until the arm is 10.05 mm from it
            scene = Scene([{"type": "sphere", "center": center.tolist(), "radius": 0.05}])
            _, dist, on_robot, on_obstacle = bodies.closest_points(q, scene, False)
            center -= (on_obstacle - on_robot) / np.linalg.norm(on_obstacle - on_robot) * (
                dist - 0.01005
            )
        scene = Scene([{"type": "sphere", "center": center.tolist(), "radius": 0.05}])
        clear = min(bodies.clearances(q, scene, False).values())
        if not 0.01 + 1e-6 <= clear <= 0.01 + BUFFER - 1e-6:
            continue
        checked += 1
        solver = kinopt.IKSolver(ur5, scene=scene, collision=bodies, margin=0.01,
                                 self_collision=False)  # fmt: skip
        res = solver.solve(ur5.fk(q), q0=q)
        assert res.success and res.attempts == 1, res.message
        assert np.abs(res.q - q).max() < 1e-8
        assert res.closest is not None and res.closest[1] >= 0.01


def test_a_search_the_clock_ended_says_time_budget_with_what_it_lacked(panda, solver) -> None:
    """The same blocked target as above, with restarts left when 20 ms are spent: the
    status describes the budget, not the problem."""
    target = kinopt.pose([0.5, 0.25, 0.5])
    q0 = solver.solve(kinopt.pose([0.3, 0.0, 0.6])).q
    timed = kinopt.IKSolver(panda, scene=solver.scene, margin=0.01, time_budget=0.02)
    res = timed.solve(target, q0=q0)
    assert res.status is Status.TIME_BUDGET and not res.success
    assert "time budget ran out" in res.message and "clearance" in res.message


def test_the_target_rows_alone_answer_first_where_their_solution_is_clear(
    panda, solver, bodies, rng
) -> None:
    """A solve with restarts first makes its attempts on the target rows alone
    (kinopt.ik.kernels): from a start near a configuration 3 cm clear, the plain solver's
    first attempt lands m' clear, and the collision solve returns that very q, after that
    one attempt."""
    plain = kinopt.IKSolver(panda)
    checked = 0
    while checked < 5:
        q = _free(panda, bodies, solver.scene, rng, 0.03)
        q0 = np.clip(q + rng.uniform(-0.05, 0.05, q.shape), panda.lower, panda.upper)
        if min(bodies.clearances(q0, solver.scene).values()) < 0.0:
            continue
        ref = plain.solve(panda.fk(q), q0=q0)
        if not (ref.attempts == 1 and
                min(bodies.clearances(ref.q, solver.scene).values()) >= 0.01 + BUFFER):
            continue
        checked += 1
        res = solver.solve(panda.fk(q), q0=q0)
        assert res.success and res.attempts == 1
        np.testing.assert_array_equal(res.q, ref.q)
