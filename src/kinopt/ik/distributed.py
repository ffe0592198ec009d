"""Batched IK on a Dask cluster: the same chunks, the same kernel, the same answers.

The targets are cut into chunks; each chunk is one task running :func:`kinopt.solve_ik_batch`
on a worker with its global index, so every target keeps its own random stream and the
gathered result equals the single-process one exactly. Tasks are pure, so a worker that dies
mid-run has its chunks recomputed elsewhere by the scheduler; nothing is lost.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from kinopt._validate import as_int
from kinopt.errors import KinoptError
from kinopt.ik import BatchResult, IKSolver
from kinopt.ik.batch import batch_starts
from kinopt.models.protocol import KinematicModel

__all__ = ["local_client", "solve_ik_distributed"]


def _chunk(model: Any, targets: np.ndarray, q0: Any, options: dict) -> BatchResult:
    return IKSolver(model, **options).solve_batch(targets, q0, progress=False)


def local_client(n_workers: int = 2, threads_per_worker: int = 1) -> Any:
    """A Dask client on a new local cluster of worker processes (needs dask[distributed])."""
    from distributed import Client, LocalCluster

    cluster = LocalCluster(
        n_workers=n_workers,
        threads_per_worker=threads_per_worker,
        processes=True,
        dashboard_address=None,
    )
    return Client(cluster)


def solve_ik_distributed(
    model: KinematicModel,
    targets: Any,
    *,
    client: Any = None,
    scheduler: str | None = None,
    chunk_size: int = 4096,
    q0: Any = None,
    **options: Any,
) -> BatchResult:
    """:func:`kinopt.solve_ik_batch` split into chunks solved on a Dask cluster.

    Args:
        model, targets, q0, options: as solve_ik_batch (options: method, tol, restarts, ...).
        client: a ``distributed.Client``; or
        scheduler: the address of a running scheduler ("tcp://host:8786"); with neither, a
            local cluster of two worker processes is started for this call and closed after.
        chunk_size: targets per task.
    """
    chunk_size = as_int(chunk_size, "chunk_size", minimum=1)
    # Validate everything here, before any task is sent (errors name the argument).
    solver = IKSolver(model, **options)
    if not np.isfinite(model.as_kernel_targets(targets, solver.kind)).all():
        raise KinoptError("targets must be finite (no NaN or inf)")
    arr = np.asarray(targets, dtype=np.float64)
    starts = None if q0 is None else batch_starts(model, q0, arr.shape[0])
    own = None
    if client is None:
        from distributed import Client

        own = Client(scheduler) if scheduler else local_client()
        client = own
    try:
        # The model travels inside every task (a few kB), not as scattered data: a scattered
        # replica can be dropped by Dask's memory manager, and a worker that died holding the
        # last one would take it (and the recovery of its tasks) with it.
        futures = []
        for lo in range(0, arr.shape[0], chunk_size):
            hi = min(lo + chunk_size, arr.shape[0])
            start = None if starts is None else starts[lo:hi]
            futures.append(
                client.submit(_chunk, model, arr[lo:hi], start, options, pure=True, retries=3)
            )
        parts = client.gather(futures)
    finally:
        if own is not None:
            cluster = own.cluster
            own.close()
            if cluster is not None:
                cluster.close()
    return BatchResult.concatenate(parts)
