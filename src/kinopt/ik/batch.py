"""A batch's plumbing: its starts, the threads that run its chunks (the compiled batch loops
release the GIL), its progress bar, and a :class:`~kinopt.BatchResult` made of single solves.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import numba
import numpy as np

from kinopt._jit import solve_clock
from kinopt._validate import FloatArray
from kinopt.errors import KinoptError
from kinopt.ik.result import BatchResult, IKResult
from kinopt.models.protocol import KinematicModel

__all__ = ["batch_of", "batch_starts", "progress_bar", "run_chunks", "thread_pool"]

# Targets per task of a batch: small enough to balance the threads' load (a target may take
# up to its time_budget), large enough that a task's Python cost (~20 us) is amortized.
_TASK = 32
_pool: ThreadPoolExecutor | None = None


def thread_pool() -> ThreadPoolExecutor:
    """One pool of numba.get_num_threads() threads (NUMBA_NUM_THREADS), made on first use."""
    global _pool
    if _pool is None:
        _pool = ThreadPoolExecutor(max_workers=numba.get_num_threads(), thread_name_prefix="kinopt")
    return _pool


def batch_of(results: list[IKResult], n: int, began: float) -> BatchResult:
    """A BatchResult of single results, for a call that began at ``began`` (solve_clock)."""
    status = np.array([int(r.status) for r in results], dtype=np.int8)
    return BatchResult(
        q=np.array([r.q for r in results]).reshape(-1, n), success=status == 0, status=status,
        position_error=np.array([r.position_error for r in results]),
        rotation_error=np.array([r.rotation_error for r in results]),
        nit=np.array([r.nit for r in results], dtype=np.int64),
        attempts=np.array([r.attempts for r in results], dtype=np.int64),
        time=solve_clock() - began,
    )


def batch_starts(model: KinematicModel, q0: Any, count: int) -> FloatArray:
    """(count, n) starts: the default start, one (n,) start for all, or (count, n) given."""
    n = model.n
    if q0 is None:
        return np.ascontiguousarray(np.tile(model.default_start(), (count, 1)))
    arr = np.asarray(q0, dtype=np.float64)
    if arr.shape == (n,):
        arr = np.tile(arr, (count, 1))
    if arr.shape != (count, n):
        raise KinoptError(f"q0 must have shape ({n},) or ({count}, {n}), got {arr.shape}")
    if not np.isfinite(arr).all():
        raise KinoptError("q0 must be finite (no NaN or inf)")
    return np.ascontiguousarray(arr)


def progress_bar(progress: bool | None, count: int, chunk_size: int, desc: str) -> Any:
    """A tqdm bar over ``count`` targets, or None: ``progress`` True / False, or None: only
    where stderr is a terminal and there is more than one chunk."""
    show = progress if progress is not None else (sys.stderr.isatty() and count > chunk_size)
    if not show:
        return None
    from tqdm import tqdm

    return tqdm(total=count, unit="IK", desc=desc)


def run_chunks(count: int, chunk_size: int, work: Callable[[int, int], None],
               bar: Any = None) -> None:  # fmt: skip
    """``work(lo, hi)`` over [0, count) in chunks of ``chunk_size``, each split into tasks of
    ``_TASK`` targets run on :func:`thread_pool`; the bar advances per chunk."""
    pool = thread_pool()
    for lo in range(0, count, chunk_size):
        hi = min(lo + chunk_size, count)
        for future in [pool.submit(work, a, min(a + _TASK, hi)) for a in range(lo, hi, _TASK)]:
            future.result()
        if bar is not None:
            bar.update(hi - lo)
