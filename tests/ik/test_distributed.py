"""Batched IK on a Dask cluster (kinopt.ik.distributed) and the CLI's --scheduler."""

from __future__ import annotations

import os
import signal
import threading
import time

import numpy as np
import pytest
from conftest import tracik_problem
from robots import urdf_path

from kinopt import SerialChain, solve_ik_batch

distributed = pytest.importorskip("distributed")

COUNT = {"restarts": 20, "time_budget": None}


def test_dask_cluster_equals_local_and_survives_a_killed_worker(panda: SerialChain) -> None:
    from kinopt.ik.distributed import local_client, solve_ik_distributed

    targets, starts = tracik_problem(panda, 600, seed=4)
    local = solve_ik_batch(panda, targets, q0=starts, **COUNT)
    client = local_client(n_workers=2)
    try:
        assert len(client.scheduler_info()["workers"]) == 2
        remote = solve_ik_distributed(
            panda, targets, q0=starts, client=client, chunk_size=50, **COUNT
        )
        for name in ("q", "success", "status", "nit", "attempts"):
            np.testing.assert_array_equal(getattr(remote, name), getattr(local, name))
        # Kill one worker process once it holds unfinished tasks of a run: the scheduler
        # must recompute them elsewhere, and the answers must not change.
        many, many_starts = tracik_problem(panda, 3000, seed=5)
        expected = solve_ik_batch(panda, many, q0=many_starts, **COUNT)
        victim, pid = next(iter(client.run(os.getpid).items()))
        out: dict[str, object] = {}

        def run() -> None:
            out["result"] = solve_ik_distributed(
                panda, many, q0=many_starts, client=client, chunk_size=10, **COUNT
            )

        thread = threading.Thread(target=run)
        thread.start()
        deadline = time.monotonic() + 300.0
        while not client.processing(workers=[victim]).get(victim):
            assert thread.is_alive(), "the run ended before the victim held a task"
            assert time.monotonic() < deadline, "the victim never received a task"
            time.sleep(0.001)
        os.kill(pid, signal.SIGKILL)
        thread.join()
        with pytest.raises(ProcessLookupError):
            os.kill(pid, 0)  # the worker really died
        again = out["result"]
        np.testing.assert_array_equal(again.q, expected.q)  # type: ignore[attr-defined]
        np.testing.assert_array_equal(again.status, expected.status)  # type: ignore[attr-defined]
    finally:
        client.close()
        if client.cluster is not None:
            client.cluster.close()


def test_cli_batch_on_a_local_dask_cluster(panda: SerialChain, tmp_path) -> None:
    from kinopt.cli import main

    targets, _ = tracik_problem(panda, 40, seed=7)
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
        "--time-budget",
        "1000",  # (the restarts end every search: a count, not the clock)
    ]
    assert main(argv) == 0
    data = np.load(out)
    local = solve_ik_batch(panda, targets, restarts=30, time_budget=1000.0)
    np.testing.assert_array_equal(data["q"], local.q)
