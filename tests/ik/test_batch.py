"""A batch's plumbing (kinopt.ik.batch): its starts, its chunks and their thread tasks."""

from __future__ import annotations

import threading

import numpy as np
import pytest

import kinopt
from kinopt.errors import KinoptError
from kinopt.ik.batch import batch_starts, progress_bar, run_chunks


def test_starts_are_the_default_one_for_all_or_one_each() -> None:
    arm = kinopt.PlanarArm([1.0, 1.0, 1.0])
    np.testing.assert_array_equal(batch_starts(arm, None, 4), np.zeros((4, 3)))
    np.testing.assert_array_equal(batch_starts(arm, [0.1, 0.2, 0.3], 2),
                                  [[0.1, 0.2, 0.3], [0.1, 0.2, 0.3]])  # fmt: skip
    each = np.arange(6.0).reshape(2, 3)
    np.testing.assert_array_equal(batch_starts(arm, each, 2), each)
    with pytest.raises(KinoptError, match=r"q0 must have shape \(3,\) or \(2, 3\), got \(4,\)"):
        batch_starts(arm, [0.0] * 4, 2)
    with pytest.raises(KinoptError, match="q0 must be finite"):
        batch_starts(arm, [0.0, np.nan, 0.0], 2)


class _Bar:
    def __init__(self) -> None:
        self.steps: list[int] = []

    def update(self, n: int) -> None:
        self.steps.append(n)


@pytest.mark.parametrize(("count", "chunk"), [(0, 8), (1, 8), (100, 8), (100, 1000), (70, 33)])
def test_every_target_is_worked_once_and_the_bar_moves_per_chunk(count: int, chunk: int) -> None:
    seen = np.zeros(count, dtype=np.int64)
    lock = threading.Lock()

    def work(lo: int, hi: int) -> None:
        assert 0 <= lo < hi <= count and hi - lo <= 32  # (tasks of at most 32 targets)
        with lock:
            seen[lo:hi] += 1

    bar = _Bar()
    run_chunks(count, chunk, work, bar)
    assert (seen == 1).all()
    assert sum(bar.steps) == count and all(s <= chunk for s in bar.steps)


def test_no_bar_unless_asked_or_on_a_terminal_with_chunks() -> None:
    assert progress_bar(False, 10**6, 8, "x") is None
    assert progress_bar(None, 10, 8192, "x") is None  # (one chunk: nothing to show)
