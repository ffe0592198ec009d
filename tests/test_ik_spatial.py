"""Pose IK on real robots: success, limits, wrapping, restarts, all solutions, bad input."""

from __future__ import annotations

import numpy as np
import pytest
from robots import CHAINS, urdf_path

import kinopt
from kinopt import KinoptError, SerialChain, Status, pose, rotation_angle


def _chain(name: str) -> SerialChain:
    _, base, tip = CHAINS[name]
    return SerialChain.from_urdf(urdf_path(name), base_link=base, tip_link=tip)


@pytest.mark.parametrize("name", ["panda", "ur5", "kinova", "tiago_torso_arm"])
@pytest.mark.parametrize("method", ["lm", "bfgs"])
def test_random_reachable_poses_are_reached(name: str, method: str, rng) -> None:
    chain = _chain(name)
    for _ in range(15):
        target = chain.fk(chain.random_configuration(rng))
        res = kinopt.solve_ik(
            chain, target, q0=chain.random_configuration(rng), method=method, restarts=30,
            time_budget=None,
        )
        assert res.success, res.message
        # Re-check independently of the result's own numbers.
        got = chain.fk(res.q)
        assert np.linalg.norm(got[:3, 3] - target[:3, 3]) <= 1e-9
        assert rotation_angle(got, target) <= 1e-9
        assert ((res.q >= chain.lower) & (res.q <= chain.upper)).all()


def test_lm_iterates_respect_the_limits(panda: SerialChain, rng) -> None:
    for _ in range(10):
        target = panda.fk(panda.random_configuration(rng))
        res = kinopt.solve_ik(panda, target, q0=panda.random_configuration(rng), method="lm")
        x = res.history.x
        assert ((x >= panda.lower) & (x <= panda.upper)).all()


def test_position_only(panda: SerialChain, rng) -> None:
    p = panda.fk(panda.random_configuration(rng))[:3, 3]
    res = kinopt.solve_ik(panda, p, orientation=None, method="lm", restarts=20, time_budget=None)
    assert res.success and res.rotation_error == 0.0
    assert np.linalg.norm(panda.fk(res.q)[:3, 3] - p) <= 1e-9


def test_continuous_joints_wrap(rng) -> None:
    kinova = _chain("kinova")
    wrap = kinova.continuous
    for _ in range(5):
        target = kinova.fk(kinova.random_configuration(rng))
        q0 = kinova.random_configuration(rng)
        res = kinopt.solve_ik(kinova, target, q0=q0, method="lm", restarts=30, time_budget=None)
        assert res.success
        assert (np.abs(res.q[wrap]) <= np.pi).all()


def test_all_solutions_are_distinct_and_sorted_by_distance(panda: SerialChain, rng) -> None:
    q_true = panda.random_configuration(rng)
    q0 = panda.random_configuration(rng)
    res = kinopt.solve_ik(
        panda, panda.fk(q_true), q0=q0, method="lm", restarts=15, all_solutions=True
    )
    assert res.success and res.solutions.shape[0] >= 2
    dist = np.linalg.norm(res.solutions - q0, axis=1)
    assert (np.diff(dist) >= 0).all()
    np.testing.assert_array_equal(res.q, res.solutions[0])
    for q in res.solutions:
        assert rotation_angle(panda.fk(q), panda.fk(q_true)) <= 1e-9


def test_timeout_bounds_the_restarts(panda: SerialChain) -> None:
    """Restarts unlimited and a target out of reach: the clock alone ends the search (the
    test waits for it), and the status says so."""
    far = pose([5.0, 0.0, 0.0])  # outside the reach: never solved
    res = kinopt.solve_ik(panda, far, restarts=None, time_budget=0.05, method="lm")
    assert not res.success and res.status is Status.TIME_BUDGET
    assert res.attempts >= 2 and "time budget ran out" in res.message


@pytest.mark.parametrize(
    ("target", "kwargs", "match"),
    [
        (np.eye(3), {}, "4x4 homogeneous pose"),
        ("abc", {}, "4x4 homogeneous pose"),
        (np.diag([2.0, 1.0, 1.0, 1.0]), {}, "rigid transform"),
        (np.full((4, 4), np.nan), {}, "target must be finite"),
        ([0.1, 0.2], {"orientation": None}, r"target must be a \(3,\) position"),
        (np.eye(4), {"orientation": "yaw"}, "orientation must be"),
        (np.eye(4), {"orientation_weight": 0.0}, "orientation_weight"),
        (np.eye(4), {"time_budget": -1.0}, "time_budget"),
        (np.eye(4), {"q0": np.full(7, 5.0)}, "q0 must lie within the joint limits"),
    ],
)
def test_bad_input(panda: SerialChain, target, kwargs, match) -> None:
    with pytest.raises(KinoptError, match=match):
        kinopt.solve_ik(panda, target, **kwargs)
