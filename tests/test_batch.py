"""Batched IK, tracking, and the Dask path."""

from __future__ import annotations

import os
import signal
import threading
import time

import numpy as np
import pytest
from robots import CHAINS, urdf_path

from kinopt import KinoptError, PlanarArm, SerialChain, Status, Tracker, solve_ik, solve_ik_batch


@pytest.fixture(scope="module")
def panda() -> SerialChain:
    _, base, tip = CHAINS["panda"]
    return SerialChain.from_urdf(urdf_path("panda"), base_link=base, tip_link=tip)


def _problem(chain: SerialChain, count: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    targets = np.array([chain.fk(chain.random_configuration(rng)) for _ in range(count)])
    starts = np.array([chain.random_configuration(rng) for _ in range(count)])
    return targets, starts


def test_batch_equals_sequential(panda: SerialChain) -> None:
    targets, starts = _problem(panda, 40)
    batch = solve_ik_batch(panda, targets, q0=starts, restarts=20)
    assert batch.success.all() and len(batch) == 40
    for i in range(40):
        one = solve_ik(panda, targets[i], q0=starts[i], method="lm", restarts=20, seed=i)
        assert one.success == batch.success[i] and one.attempts == batch.attempts[i]
        assert one.nit == batch.nit[i]
        # Same kernel, same random stream, IEEE arithmetic: bit-for-bit the same answer.
        np.testing.assert_array_equal(batch.q[i], one.q)


def test_results_do_not_depend_on_chunking(panda: SerialChain) -> None:
    targets, starts = _problem(panda, 30, seed=1)
    whole = solve_ik_batch(panda, targets, q0=starts)
    pieces = solve_ik_batch(panda, targets, q0=starts, chunk_size=7)
    np.testing.assert_array_equal(whole.q, pieces.q)
    np.testing.assert_array_equal(whole.status, pieces.status)


def test_failures_do_not_spoil_the_batch(panda: SerialChain) -> None:
    targets, starts = _problem(panda, 5, seed=2)
    targets[2, :3, 3] = [3.0, 0.0, 0.0]  # far outside the reach
    out = solve_ik_batch(panda, targets, q0=starts, restarts=20)
    assert out.success.tolist() == [True, True, False, True, True]
    assert out.status[2] == "local_minimum" and out.position_error[2] > 1.0


def test_planar_batch_and_position_only(panda: SerialChain) -> None:
    arm = PlanarArm([3, 2, 1, 1])
    out = solve_ik_batch(
        arm, [[0.0, 0.0], [8.0, 0.0], [7.0, 0.0]], q0=[0.3, 0.3, 0.3, 0.3], method="bfgs"
    )
    assert out.success.tolist() == [True, False, True]
    assert out.status.tolist() == ["converged", "unreachable", "converged"]
    p = panda.fk(panda.random_configuration(np.random.default_rng(3)))[:3, 3]
    pos = solve_ik_batch(panda, [p, p], orientation=None)
    assert pos.success.all() and (pos.rotation_error == 0).all()


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"targets": np.zeros((3, 3))}, r"targets must have shape \(N, 4, 4\)"),
        ({"targets": np.full((2, 4, 4), np.nan)}, "target 0 holds NaN"),
        ({"targets": np.tile(np.diag([1.0, 2.0, 1.0, 1.0]), (2, 1, 1))}, "not a rigid"),
        ({"q0": np.zeros((3, 7))}, r"q0 must have shape \(7,\) or \(2, 7\)"),
        ({"q0": np.full(7, 9.0)}, "q0 must lie within the joint limits"),
        ({"method": "gd"}, "method must be one of"),
        ({"chunk_size": 0}, "chunk_size must be an integer >= 1"),
    ],
)
def test_batch_bad_input(panda: SerialChain, kwargs, match) -> None:
    args = {"targets": np.tile(np.eye(4), (2, 1, 1)), **kwargs}
    with pytest.raises(KinoptError, match=match):
        solve_ik_batch(panda, **args)


def _circle(center: np.ndarray, radius: float, count: int) -> list[np.ndarray]:
    t = np.linspace(0, 2 * np.pi, count)
    out = []
    for a in t:
        pose = np.eye(4)
        pose[:3, :3] = center[:3, :3]
        pose[:3, 3] = center[:3, 3] + radius * np.array([np.cos(a) - 1.0, np.sin(a), 0.0])
        out.append(pose)
    return out


def test_tracker_follows_a_circle_continuously(panda: SerialChain) -> None:
    q0 = np.array([0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8])
    path = _circle(panda.fk(q0), 0.1, 200)
    tracker = Tracker(panda, q0, max_step=0.1)
    qs = [tracker.step(t).q for t in path]
    assert tracker.lost == 0
    steps = np.abs(np.diff(np.array(qs), axis=0)).max()
    assert steps < 0.05  # no branch jumps: every joint moves a little per step
    # Back at the start pose (a redundant arm may drift along its self-motion, so q need not
    # return exactly; the drift stays small).
    np.testing.assert_allclose(panda.fk(qs[-1]), panda.fk(q0), atol=1e-9)
    assert np.abs(qs[-1] - q0).max() < 0.3


def test_tracker_reports_a_lost_target(panda: SerialChain) -> None:
    q0 = np.array([0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8])
    tracker = Tracker(panda, q0, max_step=0.05)
    far = panda.fk(np.array([1.5, 0.5, -1.0, -1.0, 1.0, 2.5, -1.0]))
    res = tracker.step(far)
    assert not res.success and tracker.lost == 1
    assert res.status in (Status.TARGET_LOST, Status.LOCAL_MINIMUM)
    np.testing.assert_array_equal(tracker.q, q0)  # stayed put


def test_tracker_bad_input(panda: SerialChain) -> None:
    with pytest.raises(KinoptError, match="q0 must lie within"):
        Tracker(panda, np.full(7, 9.0))
    with pytest.raises(KinoptError, match="max_step"):
        Tracker(panda, np.clip(np.zeros(7), panda.lower, panda.upper), max_step=-1.0)


def test_dask_cluster_equals_local_and_survives_a_killed_worker(panda: SerialChain) -> None:
    distributed = pytest.importorskip("distributed")
    from kinopt.distributed import local_client, solve_ik_distributed

    targets, starts = _problem(panda, 600, seed=4)
    local = solve_ik_batch(panda, targets, q0=starts)
    client = local_client(n_workers=2)
    try:
        assert len(client.scheduler_info()["workers"]) == 2
        remote = solve_ik_distributed(panda, targets, q0=starts, client=client, chunk_size=50)
        for name in ("q", "success", "status", "nit", "attempts"):
            np.testing.assert_array_equal(getattr(remote, name), getattr(local, name))
        # Kill one worker process while its tasks run: the scheduler recomputes them.
        many, many_starts = _problem(panda, 5000, seed=5)
        expected = solve_ik_batch(panda, many, q0=many_starts)
        victim = next(iter(client.run(os.getpid).values()))
        timer = threading.Timer(0.2, os.kill, args=(victim, signal.SIGKILL))
        t0 = time.perf_counter()
        timer.start()
        again = solve_ik_distributed(panda, many, q0=many_starts, client=client, chunk_size=10)
        elapsed = time.perf_counter() - t0
        timer.join()
        assert elapsed > 0.2, "the run ended before the worker was killed: make it longer"
        with pytest.raises(ProcessLookupError):
            os.kill(victim, 0)  # the worker really died during the run
        np.testing.assert_array_equal(again.q, expected.q)
        np.testing.assert_array_equal(again.status, expected.status)
        assert distributed is not None
    finally:
        client.close()
        if client.cluster is not None:
            client.cluster.close()


def test_spatial_reach_slice_and_voxels(panda: SerialChain) -> None:
    from kinopt import reachability_map

    slice_map = reachability_map(panda, x=(-0.9, 0.9, 7), y=(-0.9, 0.9, 7), z=0.4, restarts=8)
    assert slice_map.success.shape == (1, 7, 7)
    assert slice_map.success[0, 3, 3] or slice_map.success[0, 3, 4]  # near the base: reachable
    assert not slice_map.success[0, 0, 0]  # (-0.9, -0.9, 0.4): 1.3 m away, beyond the reach
    ok = slice_map.success
    assert np.isfinite(slice_map.manipulability[ok]).all()
    assert np.isnan(slice_map.manipulability[~ok]).all()
    voxels = reachability_map(
        panda,
        x=(-0.6, 0.6, 3),
        y=(-0.6, 0.6, 3),
        z=(0.2, 0.6, 2),
        rotation=np.diag([1.0, -1.0, -1.0]),
        restarts=8,
    )
    assert voxels.success.shape == (2, 3, 3) and voxels.z.tolist() == [0.2, 0.6]


def test_cli_batch_on_a_local_dask_cluster(panda: SerialChain, tmp_path) -> None:
    from kinopt.cli import main

    targets, _ = _problem(panda, 40, seed=7)
    path = tmp_path / "poses.npy"
    np.save(path, targets)
    out = tmp_path / "out.npz"
    argv = [
        "batch",
        "--urdf",
        str(urdf_path("panda")),
        "--base",
        "panda_link0",
        "--tip",
        "panda_hand_tcp",
        "--targets",
        str(path),
        "--scheduler",
        "local",
        "--out",
        str(out),
        "--restarts",
        "30",
    ]
    assert main(argv) == 0
    data = np.load(out)
    local = solve_ik_batch(panda, targets, restarts=30)
    np.testing.assert_array_equal(data["q"], local.q)
