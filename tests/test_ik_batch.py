"""Batched IK (kinopt.ik.solver.IKSolver.solve_batch / solve_ik_batch)."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import tracik_problem

from kinopt import IKSolver, KinoptError, PlanarArm, SerialChain, Status, solve_ik_batch

# A count budget instead of a time budget: the answers then cannot depend on the machine.
COUNT = {"restarts": 20, "time_budget": None}


def test_batch_equals_a_loop_of_solves_bit_for_bit(panda: SerialChain) -> None:
    targets, starts = tracik_problem(panda, 40)
    solver = IKSolver(panda, **COUNT)
    batch = solver.solve_batch(targets, starts)
    assert batch.success.all() and len(batch) == 40
    for i in range(40):
        one = solver.solve(targets[i], starts[i])
        assert one.status == batch.status[i] and one.attempts == batch.attempts[i]
        assert one.nit == batch.nit[i]
        # Same kernel, same random stream, IEEE arithmetic: bit-for-bit the same answer.
        np.testing.assert_array_equal(batch.q[i], one.q)
        assert one.position_error == batch.position_error[i]


def test_results_do_not_depend_on_chunking(panda: SerialChain) -> None:
    targets, starts = tracik_problem(panda, 30, seed=1)
    whole = solve_ik_batch(panda, targets, q0=starts, **COUNT)
    pieces = solve_ik_batch(panda, targets, q0=starts, chunk_size=7, **COUNT)
    np.testing.assert_array_equal(whole.q, pieces.q)
    np.testing.assert_array_equal(whole.status, pieces.status)


def test_failures_do_not_spoil_the_batch(panda: SerialChain) -> None:
    targets, starts = tracik_problem(panda, 5, seed=2)
    targets[2, :3, 3] = [3.0, 0.0, 0.0]  # far outside the reach
    out = solve_ik_batch(panda, targets, q0=starts, **COUNT)
    assert out.success.tolist() == [True, True, False, True, True]
    assert out.status[2] == Status.LOCAL_MINIMUM and out.position_error[2] > 1.0
    assert out.statuses[2] is Status.LOCAL_MINIMUM and out.attempts[2] == 21


def test_default_budget_is_a_time_budget(panda: SerialChain) -> None:
    """With the defaults an unreachable target ends when its 5 ms are spent, not by count."""
    restart = IKSolver(panda)._params.restart
    assert restart.time_budget_ns == 5_000_000 and restart.max_attempts > 10**15
    targets, _ = tracik_problem(panda, 1, seed=3)
    targets[0, :3, 3] = [3.0, 0.0, 0.0]  # (3 m out: no attempt succeeds, however many run)
    out = solve_ik_batch(panda, targets)
    assert not out.success[0]
    assert out.statuses[0] is Status.TIME_BUDGET  # (the clock ended it, not the restarts)


def test_planar_batch_and_position_only(panda: SerialChain) -> None:
    arm = PlanarArm([3, 2, 1, 1])
    out = solve_ik_batch(
        arm, [[0.0, 0.0], [8.0, 0.0], [7.0, 0.0]], q0=[0.3, 0.3, 0.3, 0.3], method="bfgs"
    )
    assert out.success.tolist() == [True, False, True]
    assert out.statuses == [Status.CONVERGED, Status.UNREACHABLE, Status.CONVERGED]
    p = panda.fk(panda.random_configuration(np.random.default_rng(3)))[:3, 3]
    pos = solve_ik_batch(panda, [p, p], orientation=None)
    assert pos.success.all() and (pos.rotation_error == 0).all()


def test_batch_result_shows_itself(panda: SerialChain) -> None:
    arm = PlanarArm([1.0, 1.0])
    out = solve_ik_batch(arm, [[1.0, 1.0], [3.0, 0.0]])
    d = out.to_dict()
    assert d["status"] == ["converged", "unreachable"]
    assert d["status_counts"] == {"converged": 1, "unreachable": 1}
    assert d["success_rate"] == 0.5 and len(d["q"]) == 2


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"targets": np.zeros((3, 3))}, r"targets must have shape \(N, 4, 4\)"),
        ({"targets": np.full((2, 4, 4), np.nan)}, r"targets\[0\] must be finite"),
        ({"targets": np.tile(np.diag([1.0, 2.0, 1.0, 1.0]), (2, 1, 1))}, "rigid transform"),
        ({"targets": "abc"}, "targets must be an array of numbers"),
        ({"q0": np.zeros((3, 7))}, r"q0 must have shape \(7,\) or \(2, 7\)"),
        ({"q0": np.full(7, 9.0)}, r"q0\[0\] must lie within the joint limits"),
        ({"q0": np.full(7, np.nan)}, "q0 must be finite"),
        ({"method": "gd"}, "method must be one of"),
        ({"chunk_size": 0}, "chunk_size must be an integer >= 1"),
    ],
)
def test_batch_bad_input(panda: SerialChain, kwargs, match) -> None:
    args = {"targets": np.tile(np.eye(4), (2, 1, 1)), **kwargs}
    with pytest.raises(KinoptError, match=match):
        solve_ik_batch(panda, **args)
