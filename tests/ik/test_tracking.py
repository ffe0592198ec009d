"""Warm-started tracking (kinopt.ik.tracking)."""

from __future__ import annotations

import numpy as np
import pytest

from kinopt import KinoptError, PlanarArm, SerialChain, Status, Tracker, cartesian_path


def _circle(center: np.ndarray, radius: float, count: int) -> list[np.ndarray]:
    out = []
    for p in cartesian_path("circle", center[:3, 3] - [radius, 0.0, 0.0], radius, count):
        pose = center.copy()
        pose[:3, 3] = p
        out.append(pose)
    return out


def test_tracker_follows_a_circle_continuously(panda: SerialChain) -> None:
    q0 = np.array([0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8])
    path = _circle(panda.fk(q0), 0.1, 200)
    tracker = Tracker(panda, q0, max_step=0.1)
    results = [tracker.step(t) for t in path]
    qs = [r.q for r in results]
    assert tracker.lost == 0 and all(r.attempts == 1 for r in results)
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
    assert res.status in (Status.TARGET_LOST, Status.LOCAL_MINIMUM, Status.TIME_BUDGET)
    np.testing.assert_array_equal(tracker.q, q0)  # stayed put


def test_a_jump_beyond_max_step_is_refused() -> None:
    arm = PlanarArm([1.0, 1.0])
    tracker = Tracker(arm, [0.3, 0.6], max_step=0.1)
    res = tracker.step(arm.fk([2.0, -1.0]))  # reachable, but far from the current q
    assert res.status is Status.TARGET_LOST and not res.success
    assert "max_step" in res.message and tracker.lost == 1
    np.testing.assert_array_equal(tracker.q, [0.3, 0.6])


def test_planar_tracker_doctest_path() -> None:
    arm = PlanarArm([1.0, 1.0])
    tracker = Tracker(arm, [0.3, 0.6])
    for p in cartesian_path("eight", arm.fk([0.3, 0.6]), 0.05, 60):
        assert tracker.step(p).success
    assert tracker.lost == 0


def test_tracker_bad_input(panda: SerialChain) -> None:
    with pytest.raises(KinoptError, match="q0 must lie within"):
        Tracker(panda, np.full(7, 9.0))
    with pytest.raises(KinoptError, match="max_step"):
        Tracker(panda, panda.default_start(), max_step=-1.0)
    with pytest.raises(KinoptError, match="path must be 'circle' or 'eight'"):
        cartesian_path("square", [0.0, 0.0], 1.0, 10)
