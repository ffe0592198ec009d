"""The receding-horizon controller (kinopt.control.mpc) and its simulation loop
(kinopt.control.simulation): constraints never violated over seeded runs, tracking, warm
starts, the time budget, the safe stop, bad input."""

from __future__ import annotations

import numpy as np
import pytest

import kinopt
from kinopt import KinoptError, Status
from kinopt.control.mpc import MPC
from kinopt.control.mpc_program import difference_offsets, difference_operators

DT = 0.02
Q0 = np.array([0.3, 0.6, 0.6, 0.4])  # tip 1.65 m out: every script stays within reach


@pytest.fixture(scope="module")
def arm() -> kinopt.PlanarArm:
    return kinopt.PlanarArm([0.5] * 4, lower=-2.6, upper=2.6)


# The tip circles (radius 0.2 m, 0.3 m/s, from fk(Q0)) and is at its top at 5.24 s (the
# second lap), when this circle (radius 0.12 m, 0.25 m/s along -x) is right above it, its
# edge 3 cm below the top (the links are segments): the tip must dip 4 cm with the margin.
TOP = np.array([0.6622 - 0.2, 1.5113 + 0.2])
T_TOP = (np.pi / 2 + 2 * np.pi) / 1.5


def _passing_circle(t: float) -> kinopt.Scene:
    x = TOP[0] + 0.25 * (T_TOP - t)
    return kinopt.Scene([{"type": "sphere", "center": [x, TOP[1] + 0.12 - 0.03, 0.0],
                          "radius": 0.12}])  # fmt: skip


def test_difference_operators_are_the_velocities_and_accelerations() -> None:
    rng = np.random.default_rng(0)
    n, stages = 3, 4
    q0, v0 = rng.normal(size=n), rng.normal(size=n)
    x = rng.normal(size=n * stages)
    dv, da = difference_operators(n, stages, DT)
    ev, ea = difference_offsets(q0, v0, stages, DT)
    qs = np.vstack([q0, x.reshape(stages, n)])
    v = np.diff(qs, axis=0) / DT
    a = np.diff(np.vstack([v0, v]), axis=0) / DT
    np.testing.assert_allclose(dv @ x + ev, v.ravel(), atol=1e-9)
    np.testing.assert_allclose(da @ x + ea, a.ravel(), atol=1e-6)


def test_the_plan_callback_matches_finite_differences(arm) -> None:
    """f's gradient and every constraint row's Jacobian (velocity, acceleration, clearance,
    terminal braking) against central differences, at moving random plans; every row is
    written (none left as uninitialized memory). The obstacle is predicted per stage: each
    stage's clearance rows are the IK's rows against its own scene."""
    mpc = MPC(arm, horizon=4, dt=DT, scene=_passing_circle(T_TOP))
    rng = np.random.default_rng(5)
    q0, v0 = Q0, rng.uniform(-1, 1, 4)
    scenes = [_passing_circle(T_TOP + 0.3 * k) for k in range(1, 5)]
    mpc._stage_scenes(scenes)
    data = mpc._data(q0, v0, mpc._targets(arm.fk(Q0) + 0.05))
    x = np.tile(Q0, 4) + rng.uniform(-0.1, 0.1, 16)
    c = np.empty(mpc.rows)
    mpc._evaluate(x, np.zeros(mpc.rows), data, 0, np.empty(16), np.empty((16, 16)), c,
                  np.empty((mpc.rows, 16)))  # fmt: skip
    lin, mc = mpc._rows.shape[0], mpc._mc
    for k, scene in enumerate(scenes):
        one = MPC(arm, horizon=1, dt=DT, scene=scene)
        d1 = one._data(q0, v0, one._targets(arm.fk(Q0) + 0.05))
        c1 = np.empty(one.rows)
        one._evaluate(x[4 * k : 4 * k + 4], np.zeros(one.rows), d1, 0, np.empty(4),
                      np.empty((4, 4)), c1, np.empty((one.rows, 4)))  # fmt: skip
        np.testing.assert_array_equal(c[lin + k * mc : lin + (k + 1) * mc], c1[16 : 16 + mc])
    nv, m = 16, mpc.rows
    for _ in range(5):
        x = np.tile(Q0, 4) + rng.uniform(-0.1, 0.1, nv)
        g, c, jac = np.empty(nv), np.full(m, np.nan), np.full((m, nv), np.nan)
        f = mpc._evaluate(x, np.zeros(m), data, 1, g, np.empty((nv, nv)), c, jac)
        assert np.isfinite(c).all() and np.isfinite(jac).all()
        h = 1e-7
        fd_g, fd_j = np.empty(nv), np.empty((m, nv))
        for j in range(nv):
            e = np.zeros(nv)
            e[j] = h
            cp, cm = np.empty(m), np.empty(m)
            fp = mpc._evaluate(x + e, np.zeros(m), data, 0, g.copy(), np.empty((nv, nv)), cp,
                               np.empty((m, nv)))  # fmt: skip
            fm = mpc._evaluate(x - e, np.zeros(m), data, 0, g.copy(), np.empty((nv, nv)), cm,
                               np.empty((m, nv)))  # fmt: skip
            fd_g[j] = (fp - fm) / (2 * h)
            fd_j[:, j] = (cp - cm) / (2 * h)
        np.testing.assert_allclose(g, fd_g, rtol=1e-5, atol=1e-6)
        np.testing.assert_allclose(jac, fd_j, rtol=1e-5, atol=1e-4)
        assert np.isfinite(f)


@pytest.mark.parametrize("kind", ["circle", "figure8", "random_walk", "jump"])
def test_a_seeded_run_keeps_every_limit_and_tracks(arm, kind: str) -> None:
    """300 ticks: no limit, velocity or acceleration violation, no safe stop, and the target
    tracked: within 1 mm RMS after the first second on the smooth scripts; the jump's 0.15 m
    step reached (within 1 mm) within 0.5 s; the plans converged."""
    mpc = MPC(arm, horizon=10, dt=DT, velocity_limit=3.0, acceleration_limit=30.0,
              time_budget=None)  # fmt: skip
    target = kinopt.scripted_target(kind, arm.fk(Q0), radius=0.2, speed=0.3, jump=0.15,
                                    jump_time=1.0, dt=DT, seed=3)  # fmt: skip
    rec = kinopt.simulate(mpc, Q0, target, 300)
    s = rec.summary(settle=1.0)
    assert s["limit_violations"] == 0 and s["safe_stops"] == 0
    # the plans solved (a failed solve, say a non-finite row, leaves MAX_ITER on every tick;
    # the jump's first tick may run out of iterations with a feasible command)
    assert (rec.status == int(Status.CONVERGED)).mean() >= 0.99
    if kind == "jump":
        after = rec.t >= 1.5
        assert rec.position_error[after].max() <= 1e-3
    else:
        assert s["rms_position"] <= 1e-3


def test_a_passing_obstacle_is_avoided_within_every_limit(arm) -> None:
    """A circle passing over the tracked circle: the clearance constraint becomes active
    (the tip dips: the smallest clearance is within 5 mm of the margin), no collision, no
    limit violation, no safe stop, and the margin kept: the plan sees the obstacle where it
    will be at each stage. Held where it is now (no prediction), the margin is kept only up
    to what the obstacle moves in one tick."""
    mpc = MPC(arm, horizon=10, dt=DT, scene=_passing_circle(0.0), margin=0.01,
              velocity_limit=3.0, acceleration_limit=30.0, time_budget=None)  # fmt: skip
    target = kinopt.scripted_target("circle", arm.fk(Q0), radius=0.2, speed=0.3, dt=DT)
    rec = kinopt.simulate(mpc, Q0, target, 350, scene=_passing_circle)
    s = rec.summary()
    assert s["limit_violations"] == 0 and s["collisions"] == 0 and s["safe_stops"] == 0
    assert s["margin_violations"] == 0
    assert rec.clearance.min() <= 0.015
    held = kinopt.simulate(mpc, Q0, target, 350, scene=_passing_circle, predict=False)
    assert held.summary()["collisions"] == 0
    assert held.clearance.min() >= 0.01 - 0.25 * DT


def test_warm_starts_take_fewer_iterations_than_cold_ones(arm) -> None:
    """The same states re-planned from the shifted previous plan (warm) and from rest
    (reset: cold)."""
    target = kinopt.scripted_target("circle", arm.fk(Q0), radius=0.2, speed=0.3, dt=DT)
    mpc = MPC(arm, horizon=10, dt=DT, time_budget=None)
    rec = kinopt.simulate(mpc, Q0, target, 60)
    warm, cold = [], []
    for k in range(20, 60, 10):
        preds = [target((k + i + 1) * DT) for i in range(10)]
        mpc.reset()
        for j in range(k - 3, k):
            mpc.step((rec.q[j], rec.v[j]), [target((j + i + 1) * DT) for i in range(10)])
        warm.append(mpc.step((rec.q[k], rec.v[k]), preds).nit)
        mpc.reset()
        cold.append(mpc.step((rec.q[k], rec.v[k]), preds).nit)
    assert np.mean(warm) < np.mean(cold)


def test_a_spent_time_budget_returns_a_feasible_command(arm) -> None:
    """A budget shorter than any chunk: TIME_BUDGET (or CONVERGED in the first chunk), the
    command within every limit."""
    mpc = MPC(arm, horizon=10, dt=DT, time_budget=1e-12)
    v0 = np.zeros(4)
    cmd = mpc.step((Q0, v0), [1.0, 1.2])
    assert cmd.status in (Status.TIME_BUDGET, Status.CONVERGED)
    assert cmd.feasible
    assert (np.abs(cmd.velocity) <= mpc.velocity_limit).all()
    assert (np.abs(cmd.velocity - v0) <= mpc.acceleration_limit * DT + 1e-9).all()


def test_an_impossible_scene_triggers_the_safe_stop(arm) -> None:
    """A circle dropped onto the moving arm: no command keeps the margin, so the controller
    decelerates within its acceleration limit and says so; the next position stays inside
    the joint limits."""
    far = kinopt.Scene([{"type": "sphere", "center": [5.0, 5.0, 0.0], "radius": 0.1}])
    mpc = MPC(arm, horizon=10, dt=DT, scene=far, acceleration_limit=10.0)
    v0 = np.array([1.0, -0.5, 0.2, 0.0])
    elbow = kinopt.PlanarArm([0.5, 0.5]).fk(Q0[:2])  # the end of the arm's second link
    onto = kinopt.Scene([{"type": "sphere", "center": [*elbow, 0.0], "radius": 0.3}])
    cmd = mpc.step((Q0, v0), arm.fk(Q0), onto)
    assert cmd.status == Status.SAFE_STOP and not cmd.success
    assert (np.abs(cmd.velocity) <= np.abs(v0) + 1e-12).all()
    assert (np.abs(cmd.velocity - v0) <= 10.0 * DT + 1e-12).all()
    q1 = Q0 + cmd.velocity * DT
    assert (q1 >= arm.lower).all() and (q1 <= arm.upper).all()


def test_panda_tracks_a_circle_among_a_crossing_sphere(panda) -> None:
    """A 6-D pose on a 0.2 m circle at 0.5 m/s with a 10 cm sphere crossing: every limit and
    the margin kept, the pose tracked within 5 mm and 0.02 rad RMS after the first 0.5 s."""
    q0 = np.array([0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.8])
    dt = 0.01

    def sphere(t: float) -> kinopt.Scene:
        return kinopt.Scene([{"type": "sphere", "center": [0.5, -0.6 + 0.3 * t, 0.2],
                              "radius": 0.1}])  # fmt: skip

    mpc = MPC(panda, horizon=10, dt=dt, scene=sphere(0.0), time_budget=None,
              velocity_limit=[2.175] * 4 + [2.61] * 3,
              acceleration_limit=[15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0])  # fmt: skip
    target = kinopt.scripted_target("circle", panda.fk(q0), radius=0.2, speed=0.5, dt=dt)
    rec = kinopt.simulate(mpc, q0, target, 150, scene=sphere)
    s = rec.summary(settle=0.5)
    assert s["limit_violations"] == 0 and s["margin_violations"] == 0 and s["safe_stops"] == 0
    assert s["rms_position"] <= 5e-3 and s["rms_rotation"] <= 0.02


def test_scripts_are_smooth_and_jumps_go_where_told() -> None:
    """The random walk keeps its speed and radius with a bounded acceleration (its heading
    turns at a random rate: p99 below 10 m/s^2 at 0.5 m/s, where a heading drawn afresh
    each step gives about 2 speed / dt = 100); a jump moves by its vector at its time."""
    walk = kinopt.scripted_target("random_walk", np.eye(4), radius=0.2, speed=0.5, dt=0.01,
                                  seed=1)  # fmt: skip
    p = np.array([walk(0.01 * k)[:3, 3] for k in range(3000)])
    v = np.diff(p, axis=0) / 0.01
    a = np.diff(v, axis=0) / 0.01
    assert np.linalg.norm(p, axis=1).max() <= 0.2 + 1e-12
    np.testing.assert_allclose(np.linalg.norm(v, axis=1), 0.5, rtol=1e-9)
    assert np.percentile(np.linalg.norm(a, axis=1), 99) < 10.0
    leap = kinopt.scripted_target("jump", [1.0, 1.0], jump=[0.0, -0.3], jump_time=0.5)
    np.testing.assert_array_equal(leap(0.49), [1.0, 1.0])
    np.testing.assert_allclose(leap(0.5), [1.0, 0.7])
    with pytest.raises(KinoptError, match="jump"):
        kinopt.scripted_target("jump", [1.0, 1.0], jump=[0.0, 0.1, 0.2])


def test_bad_input_gets_clear_errors(arm) -> None:
    with pytest.raises(KinoptError, match="horizon"):
        MPC(arm, horizon=0)
    with pytest.raises(KinoptError, match="dt"):
        MPC(arm, dt=0.0)
    with pytest.raises(KinoptError, match="velocity_limit"):
        MPC(arm, velocity_limit=[1.0, 2.0])
    with pytest.raises(KinoptError, match="acceleration_limit"):
        MPC(arm, acceleration_limit=-1.0)
    with pytest.raises(KinoptError, match="effort_weight"):
        MPC(arm, effort_weight=0.0)
    with pytest.raises(KinoptError, match="posture_weight"):
        MPC(arm, posture_weight=-1.0)
    with pytest.raises(KinoptError, match="posture"):
        MPC(arm, posture=[0.0, 1.0])
    mpc = MPC(arm, horizon=3, dt=DT)
    with pytest.raises(KinoptError, match="state q"):
        mpc.step(np.array([np.nan, 0.0, 0.0, 0.0]), [1.0, 1.0])
    with pytest.raises(KinoptError, match="state v"):
        mpc.step((Q0, np.zeros(3)), [1.0, 1.0])
    with pytest.raises(KinoptError, match="within the joint limits"):
        mpc.step(np.full(4, 3.0), [1.0, 1.0])
    with pytest.raises(KinoptError, match="target"):
        mpc.step(Q0, [[1.0, 1.0]] * 2)
    with pytest.raises(KinoptError, match="finite"):
        mpc.step(Q0, [np.inf, 1.0])
    with pytest.raises(KinoptError, match=r"collision bodies|scene"):
        mpc.step(
            Q0, [1.0, 1.0], kinopt.Scene([{"type": "sphere", "center": [1, 1, 0], "radius": 0.1}])
        )
    seen = MPC(arm, horizon=3, dt=DT, scene=_passing_circle(0.0))
    with pytest.raises(KinoptError, match="horizon=3"):
        seen.step(Q0, [1.0, 1.0], [_passing_circle(0.0)] * 2)
    with pytest.raises(KinoptError, match="same obstacles"):
        seen.step(Q0, [1.0, 1.0], [kinopt.Scene()] * 3)
    with pytest.raises(KinoptError, match="kind"):
        kinopt.scripted_target("spiral", [1.0, 1.0])
    with pytest.raises(KinoptError, match="ticks"):
        kinopt.simulate(mpc, Q0, lambda t: [1.0, 1.0], 0)


def test_cli_runs_plots_and_animates(tmp_path, capsys) -> None:
    """``kinopt mpc``: exit 0 with its figures and pictures; 1 when the controller had to stop
    safely (a sphere dropped on the arm); 2 for bad input."""
    import json

    from kinopt.cli import main

    png, gif = tmp_path / "mpc.png", tmp_path / "mpc.gif"
    common = ["mpc", "--lengths", "0.5,0.5,0.5,0.5", "--q0", "0.3,0.6,0.6,0.4", "--dt", "0.02",
              "--speed", "0.3", "--ticks", "40", "--time-budget", "none"]  # fmt: skip
    assert main([*common, "--obstacle", "1.2,1.9,0,0.1", "--obstacle-velocity", "-0.2,0,0",
                 "--plot", str(png), "--gif", str(gif), "--json"]) == 0  # fmt: skip
    summary = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert summary["ticks"] == 40 and summary["limit_violations"] == 0
    assert summary["iterations"] >= 1  # the plans are solved (the arm has no joint limits)
    assert png.stat().st_size > 10_000 and gif.stat().st_size > 10_000
    elbow = kinopt.PlanarArm([0.5, 0.5]).fk(np.array([0.3, 0.6]))
    assert main([*common, "--obstacle", f"{elbow[0]},{elbow[1]},0,0.3"]) == 1
    assert "safe stops" in capsys.readouterr().out
    assert main([*common, "--horizon", "0"]) == 2
    assert main([*common, "--velocity-limit", "1,2"]) == 2
