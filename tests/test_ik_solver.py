"""IKSolver (kinopt.ik.solver): defaults that succeed, one pipeline, budgets, seeds, polish."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import tracik_problem
from robots import CHAINS, urdf_path

from kinopt import (
    IKSolver,
    KinoptError,
    PlanarArm,
    SerialChain,
    Status,
    pose,
    solve_ik,
    solve_ik_batch,
)
from kinopt._random import mix_values
from kinopt.optimize import BFGSOptions, LMOptions


@pytest.mark.parametrize("name", ["panda", "ur5"])
def test_defaults_reach_tracik_protocol_targets_to_machine_precision(name: str) -> None:
    _, base, tip = CHAINS[name]
    chain = SerialChain.from_urdf(urdf_path(name), base_link=base, tip_link=tip)
    targets, starts = tracik_problem(chain, 150, seed=11)
    default = IKSolver(chain)
    assert default.method == "lm" and default.time_budget == 0.005 and default.restarts is None
    # the defaults but a restart count in place of the clock (a test must not depend on the
    # machine's speed): 20 restarts take well under the 5 ms time_budget here (~40 us each)
    solver = IKSolver(chain, time_budget=None, restarts=20)
    for target, start in zip(targets, starts, strict=True):
        res = solver.solve(target, start)
        assert res.success, res.message
        assert res.position_error < 1e-11 and res.rotation_error < 1e-11
        assert ((res.q >= chain.lower) & (res.q <= chain.upper)).all()


def test_solve_ik_and_solve_ik_batch_are_the_solver_with_the_same_defaults(panda) -> None:
    targets, starts = tracik_problem(panda, 12, seed=12)
    solver = IKSolver(panda, restarts=10, time_budget=None)
    batch = solve_ik_batch(panda, targets, q0=starts, restarts=10, time_budget=None)
    for i in range(len(targets)):
        one = solver.solve(targets[i], starts[i])
        conv = solve_ik(panda, targets[i], q0=starts[i], restarts=10, time_budget=None)
        np.testing.assert_array_equal(one.q, conv.q)
        np.testing.assert_array_equal(one.q, batch.q[i])
        assert one.status == conv.status == batch.status[i]


def test_a_success_is_polished_beyond_a_loose_tolerance(panda) -> None:
    """tol is the acceptance threshold; after success the solve goes on to near 1e-12.
    (A count of restarts, not the default 5 ms, so that a loaded machine cannot end a
    search early.)"""
    targets, starts = tracik_problem(panda, 60, seed=13)
    loose = IKSolver(panda, tol=1e-5, rotation_tol=1e-4, time_budget=None, restarts=200)
    errors = [loose.solve(t, s) for t, s in zip(targets, starts, strict=True)]
    assert all(r.success for r in errors)
    assert max(r.position_error for r in errors) < 1e-11
    assert max(r.rotation_error for r in errors) < 1e-11


def test_the_callers_start_is_tried_first_and_kept_when_it_converges(panda) -> None:
    q = np.array([0.1, -0.4, 0.2, -2.0, 0.1, 1.7, 0.5])
    res = IKSolver(panda).solve(panda.fk(q), q + 0.01)
    assert res.success and res.attempts == 1
    assert np.abs(res.q - q).max() < 0.05  # the nearby solution, not another branch
    assert res.history.x[0] == pytest.approx(q + 0.01)


def test_restart_streams_mix_the_seed_with_the_calls_own_data() -> None:
    base = mix_values(mix_values(np.uint64(0), np.array([1.0, 2.0])), np.zeros(3))
    again = mix_values(mix_values(np.uint64(0), np.array([1.0, 2.0])), np.zeros(3))
    assert base == again  # reproducible
    other_q0 = mix_values(mix_values(np.uint64(0), np.array([1.0, 2.0])), np.full(3, 1e-300))
    other_target = mix_values(mix_values(np.uint64(0), np.array([1.0, 2.0 + 4e-16])), np.zeros(3))
    other_seed = mix_values(mix_values(np.uint64(1), np.array([1.0, 2.0])), np.zeros(3))
    assert len({int(base), int(other_q0), int(other_target), int(other_seed)}) == 4


def test_a_retry_from_another_start_explores_other_restarts(panda) -> None:
    """Two calls that differ only in q0 run different random restarts (table seeds off)."""
    far = pose([5.0, 0.0, 0.0])  # never reached: every attempt runs and the best is kept
    options = {"restarts": 3, "time_budget": None, "table_seeds": 0}
    a = IKSolver(panda, **options).solve(far, panda.default_start())
    b = IKSolver(panda, **options).solve(far, panda.default_start() + 1e-3)
    again = IKSolver(panda, **options).solve(far, panda.default_start())
    np.testing.assert_array_equal(a.q, again.q)
    assert a.attempts == b.attempts == 4
    assert np.abs(a.q - b.q).max() > 1e-3  # a different best attempt


def test_time_budget_ends_the_search_and_the_message_says_so(panda) -> None:
    """A target out of reach with restarts unlimited: only the clock can end the search
    (the test waits for it), and the status and message say it was the clock; with a count
    of restarts, every one spent, the message does not."""
    far = pose([5.0, 0.0, 0.0])
    solver = IKSolver(panda, time_budget=0.02)  # (restarts None: as many as the clock allows)
    res = solver.solve(far)
    assert not res.success and res.status is Status.TIME_BUDGET
    assert res.attempts >= 1 and "time budget ran out" in res.message
    assert "position error" in res.message  # what the best attempt lacks
    counted = IKSolver(panda, time_budget=None, restarts=5).solve(far)  # every restart spent
    assert counted.status is Status.LOCAL_MINIMUM and counted.attempts == 6
    assert "time budget" not in counted.message and "ran out" not in counted.message


def test_the_result_is_lazy_but_complete(panda) -> None:
    res = IKSolver(PlanarArm([1.0, 1.0])).solve([1.0, 1.0], [0.3, 0.2])
    d = res.to_dict()
    assert d["status"] == "converged" and d["method"] == "lm"
    assert len(d["history"]["f"]) == res.nit + 1 == len(res.history)
    assert res.history.x.shape == (res.nit + 1, 2) and d["time"] == res.time > 0.0
    assert "IKResult(status=CONVERGED" in repr(res)
    lost = res.with_status(Status.TARGET_LOST)
    assert not lost.success and lost.q is res.q


def test_bfgs_and_caller_options_are_one_keyword_away(panda) -> None:
    arm = PlanarArm([3, 2, 1, 1])
    res = IKSolver(arm, method="bfgs").solve([0.0, 0.0], [0.3] * 4)
    assert res.method == "bfgs" and res.nit == 9  # the seed's count
    stiff = IKSolver(panda, lm_options=LMOptions(max_iter=3), restarts=0, time_budget=None)
    out = stiff.solve(panda.fk(panda.default_start() + 0.5))
    assert out.nit <= 3 + 10  # the attempt, and at most the polish


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"time_budget": None, "restarts": None}, "give a budget"),
        ({"table_seeds": -1}, "table_seeds must be an integer >= 0"),
        ({"table_size": 0}, "table_size must be an integer >= 1"),
        ({"orientation": "yaw"}, "orientation must be 'full' or None"),
        ({"method": "newton"}, "method must be one of"),
        ({"rotation_tol": -1.0}, "rotation_tol must be a finite number > 0"),
    ],
)
def test_bad_options_raise_a_clear_error(panda, kwargs, match) -> None:
    with pytest.raises(KinoptError, match=match):
        IKSolver(panda, **kwargs)


def test_model_must_implement_the_protocol() -> None:
    with pytest.raises(KinoptError, match="model must be a kinopt model"):
        IKSolver(object())  # type: ignore[arg-type]


def test_without_a_compiled_clock_the_time_budget_becomes_a_count(monkeypatch) -> None:
    import kinopt.ik.solver as solver_module

    monkeypatch.setattr(solver_module, "HAS_CLOCK", False)
    solver = IKSolver(PlanarArm([1.0, 1.0]))
    assert solver._params.restart.max_attempts == solver_module.NO_CLOCK_RESTARTS + 1
    assert IKSolver(PlanarArm([1.0]), restarts=3)._params.restart.max_attempts == 4


def test_an_optimizer_option_the_ik_would_override_is_refused(panda) -> None:
    """gtol / r_target / f_target are the IK's to set (from tol): passing them, or max_iter
    beside options that carry their own, is an error, never silently replaced."""
    with pytest.raises(KinoptError, match=r"lm_options sets gtol=1e-06.*give tol"):
        IKSolver(panda, lm_options=LMOptions(gtol=1e-6))
    with pytest.raises(KinoptError, match=r"bfgs_options sets f_target=0.0"):
        IKSolver(panda, method="bfgs", bfgs_options=BFGSOptions(f_target=0.0))
    with pytest.raises(KinoptError, match="give max_iter, or the max_iter of lm_options"):
        IKSolver(panda, max_iter=5, lm_options=LMOptions(max_iter=3))
    assert IKSolver(panda, lm_options=LMOptions(max_iter=3))._params.lm.max_iter == 3
