"""Time parameterization (kinopt.planning.timing, kinopt.planning.execution): TOPP-RA's
durations against the toppra library and against the closed form of a straight line, the
limits, the two path kinds, files, bad input, and a plan's trajectory proven free."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

import kinopt
from kinopt import KinoptError
from kinopt.planning import Trajectory, plan_trajectory, time_parameterize


def _toppra_duration(w, v, a, grid):
    import toppra
    import toppra.algorithm
    import toppra.constraint

    knots = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(w, axis=0), axis=1))])
    path = toppra.SplineInterpolator(knots, w, bc_type="natural")
    n = w.shape[1]
    vel = toppra.constraint.JointVelocityConstraint(
        np.column_stack([-v * np.ones(n), v * np.ones(n)])
    )
    acc = toppra.constraint.JointAccelerationConstraint(
        np.column_stack([-a * np.ones(n), a * np.ones(n)]))  # fmt: skip
    solver = toppra.algorithm.TOPPRA([vel, acc], path, gridpoints=np.linspace(0, knots[-1], grid),
                                     parametrizer="ParametrizeConstAccel")  # fmt: skip
    return solver.compute_trajectory(0, 0).duration


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_durations_match_toppra(seed) -> None:
    """The same problem (natural cubic spline through the waypoints, the same grid) solved by
    the toppra library: durations agree to 0.5 %."""
    rng = np.random.default_rng(seed)
    w = np.cumsum(rng.normal(scale=0.6, size=(5, 7)), axis=0)
    traj = time_parameterize(w, 1.5, 3.0, grid=200)
    peer = _toppra_duration(w, 1.5, 3.0, 201)
    assert traj.duration == pytest.approx(peer, rel=5e-3)


@pytest.mark.parametrize(("length", "v", "a"), [(2.0, 1.0, 2.0), (0.2, 1.0, 2.0)])
def test_a_straight_line_takes_the_bang_coast_bang_time(length, v, a) -> None:
    """One joint over a straight line: accelerate at a, coast at v, brake at a (the time
    L / v + v / a), or, where the line is too short to reach v, 2 sqrt(L / a)."""
    w = np.array([[0.0], [length]])
    expect = length / v + v / a if length >= v * v / a else 2.0 * np.sqrt(length / a)
    traj = time_parameterize(w, v, a, path="linear", grid=2000)
    assert traj.duration == pytest.approx(expect, rel=2e-3)
    assert np.abs(traj.velocities).max() <= v * (1 + 1e-9)


def test_limits_endpoints_and_the_two_path_kinds() -> None:
    w = np.array([[0.0, 0.0, 0.0], [1.0, 0.5, 0.0], [1.5, 1.5, 0.3], [0.0, 2.0, 1.0]])
    v, a = np.array([1.0, 0.8, 1.2]), 2.0
    spline = time_parameterize(w, v, a)
    line = time_parameterize(w, v, a, path="linear")
    for traj in (spline, line):
        np.testing.assert_allclose(traj.positions[[0, -1]], w[[0, -1]], atol=1e-12)
        np.testing.assert_allclose(traj.velocities[[0, -1]], 0.0, atol=1e-9)
        vel, acc = traj.limit_ratios(v, a)
        assert vel <= 1.0 + 2e-3 and acc <= 1.0 + 1e-3  # (imposed at the gridpoints)
        assert np.all(np.diff(traj.times) > 0) and traj.times[-1] == traj.duration
    assert line.deviation == 0.0 and line.duration > spline.duration > 0.0
    assert 0.0 < spline.deviation < 0.5
    # the linear path stops at the waypoints and stays on the segments
    for corner in w[1:-1]:
        k = np.argmin(np.linalg.norm(line.positions - corner, axis=1))
        assert np.linalg.norm(line.positions[k] - corner) < 1e-3
        assert np.linalg.norm(line.velocities[k]) < 0.05
    assert time_parameterize(np.zeros((3, 2)), 1.0, 1.0).duration == 0.0  # no motion


def test_files_and_bad_input(tmp_path) -> None:
    traj = time_parameterize([[0.0, 0.0], [1.0, 1.0]], 1.0, 1.0)
    traj.save(tmp_path / "t.json")
    back = Trajectory.load(tmp_path / "t.json")
    np.testing.assert_array_equal(back.positions, traj.positions)
    assert back.duration == traj.duration
    (tmp_path / "bad.json").write_text('{"times": [0, 1]}')
    with pytest.raises(KinoptError, match="needs times, positions"):
        Trajectory.load(tmp_path / "bad.json")
    with pytest.raises(KinoptError, match="waypoints must be a finite"):
        time_parameterize([[0.0, np.nan], [1.0, 1.0]], 1.0, 1.0)
    with pytest.raises(KinoptError, match="waypoints must be a finite"):
        time_parameterize([[0.0, 1.0]], 1.0, 1.0)
    with pytest.raises(KinoptError, match="max_velocity must be one positive number or 2"):
        time_parameterize([[0.0, 0.0], [1.0, 1.0]], -1.0, 1.0)
    with pytest.raises(KinoptError, match="max_acceleration must be one positive number or 2"):
        time_parameterize([[0.0, 0.0], [1.0, 1.0]], 1.0, [1.0, 2.0, 3.0])
    with pytest.raises(KinoptError, match="path must be 'spline' or 'linear'"):
        time_parameterize([[0.0, 0.0], [1.0, 1.0]], 1.0, 1.0, path="cubic")


def _arm_points(arm, q, count=40):
    """Points along a planar arm's links at q (the joints, and between them)."""
    joints = arm.joint_positions(q)
    t = np.linspace(0.0, 1.0, count)[:, None]
    return np.vstack([a + t * (b - a) for a, b in itertools.pairwise(joints)])


def test_a_spline_that_cuts_into_an_obstacle_is_replaced_by_the_proven_segments() -> None:
    """A planar arm's plan with a corner: the spline cuts it. An obstacle put on the arm where
    the spline strays farthest from the segments, at the point of the arm farthest from
    every configuration of the segments, makes the trajectory follow the segments; without
    it, the spline is kept."""
    arm = kinopt.PlanarArm([1.0, 1.0])
    w = np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 2.0]])
    free = plan_trajectory(arm, w, 1.0, 2.0, scene=kinopt.Scene(), self_collision=False)
    assert free.path == "spline"
    up = np.linspace(0, 2.0, 300)
    seg = np.concatenate([np.column_stack([up, 0 * up]), np.column_stack([0 * up + 2.0, up])])
    q = free.positions
    far = q[np.argmax(np.linalg.norm(q[:, None] - seg[None], axis=2).min(axis=1))]
    swept = np.vstack([_arm_points(arm, s) for s in seg])
    points = _arm_points(arm, far)
    gap = np.array([np.linalg.norm(swept - p, axis=1).min() for p in points])
    where, room = points[np.argmax(gap)], gap.max()
    assert room > 0.05  # a point of the arm there that no configuration of the segments sweeps
    scene = kinopt.Scene([{"type": "sphere", "center": [*where, 0.0], "radius": room / 2}])
    blocked = plan_trajectory(arm, w, 1.0, 2.0, scene=scene, self_collision=False)
    assert blocked.path == "linear" and blocked.deviation == 0.0


def test_cli_plan_saves_a_timed_trajectory(tmp_path, capsys) -> None:
    from kinopt.cli import main
    from kinopt.formats.runfile import load_run

    run = tmp_path / "plan.npz"
    assert main(["plan", "--lengths", "3,2,1,1", "--start", "0.3,0.3,0.3,0.3", "--target", "2,3",
                 "--stages", "5", "--save", str(run), "--max-velocity", "0.5"]) == 0  # fmt: skip
    assert "trajectory" in capsys.readouterr().out
    q, dt = load_run(run, 4)
    with np.load(run) as data:
        qd, qdd = data["qd"], data["qdd"]
    assert dt == 0.01 and q.shape == qd.shape == qdd.shape and q.shape[0] > 10
    assert np.abs(qd).max() <= 0.5 * (1 + 1e-3)
    assert main(["plan", "--lengths", "3,2,1,1", "--start", "0.3,0.3,0.3,0.3", "--target", "2,3",
                 "--save", str(run), "--max-velocity", "0.5,1"]) == 2  # fmt: skip


def test_x_range_is_the_polygons_extent_in_x() -> None:
    """x_range (Fourier-Motzkin) against the polygon's vertices (every two rows' crossing
    that meets all rows), on random bounded polygons, empty ones among them."""
    from kinopt.planning.timing import x_range

    rng = np.random.default_rng(3)
    empty = 0
    for _ in range(300):
        m = int(rng.integers(3, 12))
        rows = rng.normal(size=(m, 2))
        rhs = rng.normal(size=m) + 0.3
        box = np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]])  # |x|, |u| <= 5
        rows, rhs = np.vstack([rows, box]), np.concatenate([rhs, np.full(4, 5.0)])
        vertices = []
        for p, r in itertools.combinations(range(rows.shape[0]), 2):
            a = rows[[p, r]]
            if abs(np.linalg.det(a)) < 1e-12:
                continue
            point = np.linalg.solve(a, rhs[[p, r]])
            if np.all(rows @ point <= rhs + 1e-9):
                vertices.append(point[0])
        lo, hi, ok = x_range(rows, rhs)
        assert ok == bool(vertices)
        if vertices:
            assert lo == pytest.approx(min(vertices), abs=1e-9)
            assert hi == pytest.approx(max(vertices), abs=1e-9)
        else:
            empty += 1
    assert 0 < empty < 300


def test_the_compiled_spline_is_scipys_natural_cubic() -> None:
    """spline_moments and the piece evaluation against scipy's CubicSpline with natural
    ends: second derivatives at the knots, then positions, first and second derivatives at
    random points (and at the knots themselves), to 1e-10."""
    from scipy.interpolate import CubicSpline

    from kinopt.planning.timing import _spline_at, spline_moments

    rng = np.random.default_rng(4)
    w = np.cumsum(rng.normal(scale=0.5, size=(9, 3)), axis=0)
    knots = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(w, axis=0), axis=1))])
    peer = CubicSpline(knots, w, bc_type="natural")
    moments = spline_moments(knots, w)
    assert np.allclose(moments, peer(knots, 2), atol=1e-10)
    q, d1, d2 = np.empty(3), np.empty(3), np.empty(3)
    for s in np.concatenate([rng.uniform(0.0, knots[-1], 50), knots]):
        _spline_at(knots, w, moments, 0, 7, s, q, d1, d2)
        assert np.allclose(q, peer(s), atol=1e-10)
        assert np.allclose(d1, peer(s, 1), atol=1e-10)
        assert np.allclose(d2, peer(s, 2), atol=1e-10)
