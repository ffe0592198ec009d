"""solve_ik on planar arms: the seed's case, hard cases, properties and bad input."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import central_difference
from hypothesis import given, settings
from hypothesis import strategies as st

import kinopt
from kinopt import KinoptError, PlanarArm, Status, build_ik, solve_ik
from kinopt.optimize import BFGSOptions, WolfeOptions
from kinopt.seed.demo import DEMO_Q0, SEED_LENGTHS, SEED_TARGET, check_seed_theta, seed_ik

METHODS = ["bfgs", "lm"]


def test_objective_gradient_matches_finite_differences(rng) -> None:
    for n in (1, 2, 4, 7, 20):
        arm = PlanarArm(rng.uniform(0.3, 2.0, n))
        problem = build_ik(arm, rng.uniform(-2, 2, 2))
        for _ in range(5):
            q = rng.uniform(-np.pi, np.pi, n)
            fd = central_difference(lambda x, pb=problem: np.array(pb.value(x)), q)
            np.testing.assert_allclose(problem.gradient(q), fd, atol=1e-7)
            r, jac = problem.residual(q)
            np.testing.assert_allclose(r, arm.fk(q) - problem.target, atol=1e-14)
            np.testing.assert_allclose(jac, arm.jacobian(q), atol=1e-14)
            np.testing.assert_allclose(problem.gradient(q), jac.T @ r, atol=1e-12)


def test_seed_case_reaches_machine_precision_in_few_iterations() -> None:
    """The seed: BFGS, lengths (3,2,1,1), target 0, ~9 iterations to grad norm ~1e-10."""
    res = seed_ik("bfgs")
    assert res.success and res.status is Status.CONVERGED
    assert res.grad_norm <= 1e-10
    assert res.position_error <= 1e-9
    assert res.nit <= 12  # the seed reports 9; kinopt takes 9 from DEMO_Q0
    # The decrease is superlinear: the last gradient norms fall by large factors.
    g = res.history.grad_norm
    assert g[-1] < 1e-3 * g[-3]


def test_seed_case_with_lm() -> None:
    res = seed_ik("lm")
    assert res.success and res.grad_norm <= 1e-10 and res.nit <= 12


def test_seed_theta_is_a_rounded_solution_not_an_exact_one() -> None:
    chk = check_seed_theta()
    # F(theta_seed) misses the origin by ~1e-4 m: far from the 1e-10 the seed's gradient
    # norm suggests, but a true solution lies within the 4-decimal rounding (5e-5 per joint).
    assert 5e-5 < chk.error < 2e-4
    assert chk.grad_norm > 1e-5
    assert chk.distance < 4 * 5e-5
    arm = PlanarArm(SEED_LENGTHS)
    assert np.linalg.norm(arm.fk(chk.nearest) - np.asarray(SEED_TARGET)) < 1e-12


def test_bfgs_keeps_the_first_joint_fixed_when_the_target_is_the_base() -> None:
    """d is invariant to q_1 for p = 0 (turning the whole arm), so its gradient is 0 there."""
    res = seed_ik("bfgs")
    assert abs(res.q[0] - DEMO_Q0[0]) < 1e-14  # unchanged up to rounding


@pytest.mark.parametrize("method", METHODS)
def test_start_at_a_stationary_point_is_escaped(method: str) -> None:
    # q = 0 stretches the arm along x: the gradient vanishes for any target on the x axis.
    arm = PlanarArm([3, 2, 1, 1])
    problem = build_ik(arm, [2.0, 0.0])
    assert np.linalg.norm(problem.gradient(np.zeros(4))) == 0.0
    res = solve_ik(arm, [2.0, 0.0], q0=np.zeros(4), method=method, restarts=20, time_budget=None)
    assert res.success and res.attempts > 1
    stuck = solve_ik(arm, [2.0, 0.0], q0=np.zeros(4), method=method, restarts=0)
    assert not stuck.success and stuck.status is Status.LOCAL_MINIMUM
    assert "restarts" in stuck.message


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize(
    ("target", "closest_error"), [((8.0, 0.0), 1.0), ((0.0, -10.0), 3.0), ((3.0, 4.0), 0.0)]
)
def test_targets_outside_the_reach(method: str, target, closest_error: float) -> None:
    arm = PlanarArm([2, 1, 1])  # reach 4: (3, 4) is at distance 5
    closest_error = np.hypot(*target) - 4.0
    res = solve_ik(arm, target, q0=[0.1, 0.2, 0.3], method=method)
    assert not res.success and res.status is Status.UNREACHABLE
    assert res.position_error == pytest.approx(closest_error, abs=1e-9)
    assert "closest reachable configuration" in res.message
    assert res.min_error == pytest.approx(closest_error)


@pytest.mark.parametrize("method", METHODS)
def test_target_inside_the_inner_hole_is_unreachable(method: str) -> None:
    arm = PlanarArm([3, 1, 1])  # inner radius 1
    res = solve_ik(arm, [0.2, 0.1], method=method, q0=[0.1, 0.1, 0.1])
    assert res.status is Status.UNREACHABLE
    assert res.position_error == pytest.approx(1.0 - np.hypot(0.2, 0.1), abs=1e-9)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("angle", [0.0, 1.0, -2.5, np.pi / 2])
def test_target_on_the_workspace_boundary(method: str, angle: float) -> None:
    arm = PlanarArm([3, 2, 1, 1])
    target = 7.0 * np.array([np.cos(angle), np.sin(angle)])
    res = solve_ik(arm, target, q0=[0.3, 0.2, -0.1, 0.4], method=method)
    assert res.success, res.message
    assert res.position_error <= 1e-9


@pytest.mark.parametrize("method", METHODS)
def test_target_at_the_base(method: str) -> None:
    res = solve_ik(PlanarArm([1, 1]), [0.0, 0.0], q0=[0.2, 0.5], method=method)
    assert res.success
    assert abs(abs(kinopt.wrap_angles(res.q[1])) - np.pi) < 1e-6  # folded back on itself


def test_lm_respects_joint_limits_at_every_iterate() -> None:
    lim = 3 * np.pi / 4
    arm = PlanarArm([1, 1, 1], lower=-lim, upper=lim)
    for target in ([1.5, 1.2], [-2.0, 0.3], [0.5, -2.2]):
        res = solve_ik(arm, target, q0=[0, 0.1, 0.1], method="lm", restarts=20, time_budget=None)
        assert arm.within_limits(res.q)
        assert ((res.history.x >= -lim) & (res.history.x <= lim)).all()
        assert res.success, res.message


def test_bfgs_result_outside_the_limits_is_never_a_success() -> None:
    arm = PlanarArm([1, 1], lower=-0.1, upper=0.1)  # a nearly rigid arm
    res = solve_ik(arm, [0.0, 1.5], q0=[0.0, 0.0], method="bfgs", restarts=3, time_budget=None)
    assert not res.success
    assert res.status in (Status.LIMITS_VIOLATED, Status.LOCAL_MINIMUM)
    if res.status is Status.LIMITS_VIOLATED:
        assert "method='lm'" in res.message


def test_angles_are_wrapped_into_the_limits_when_a_copy_fits() -> None:
    arm = PlanarArm([1.0], lower=-np.pi, upper=np.pi)
    res = solve_ik(arm, [np.cos(3.0), np.sin(3.0)], q0=[2.9])
    assert res.success and -np.pi <= res.q[0] <= np.pi


def test_restarts_are_reproducible_with_a_seed() -> None:
    arm = PlanarArm([3, 2, 1, 1])
    a = solve_ik(arm, [2.0, 0.0], q0=np.zeros(4), seed=7)
    b = solve_ik(arm, [2.0, 0.0], q0=np.zeros(4), seed=7)
    np.testing.assert_array_equal(a.q, b.q)


def test_caller_options_are_used() -> None:
    arm = PlanarArm([3, 2, 1, 1])
    opts = BFGSOptions(max_iter=2, line_search=WolfeOptions(c1=1e-4, c2=0.9))
    res = solve_ik(arm, [1.0, 1.0], q0=[0.3] * 4, method="bfgs", bfgs_options=opts, restarts=0)
    assert res.nit <= 2 and not res.success and res.optimizer_status is Status.MAX_ITER


@settings(max_examples=60, deadline=None)
@given(
    n=st.integers(2, 30),
    seed=st.integers(0, 2**32 - 1),
    method=st.sampled_from(METHODS),
)
def test_random_reachable_targets_are_reached(n: int, seed: int, method: str) -> None:
    rng = np.random.default_rng(seed)
    arm = PlanarArm(rng.uniform(0.1, 1.0, n))
    target = arm.fk(rng.uniform(-np.pi, np.pi, n))  # reachable by construction
    res = solve_ik(arm, target, q0=rng.uniform(-np.pi, np.pi, n), method=method)
    assert res.success, res.message
    assert np.linalg.norm(arm.fk(res.q) - target) <= 1e-9


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"target": [0.0, np.nan]}, "target must be finite"),
        ({"target": [0.0, np.inf]}, "target must be finite"),
        ({"target": [0.0, 0.0, 0.0]}, r"target must be a \(2,\) position"),
        ({"target": "here"}, r"target must be a \(2,\) position"),
        ({"q0": [0.0, 0.0]}, r"q0 must have shape \(4,\)"),
        ({"q0": [0.0, np.nan, 0, 0]}, "q0 must be finite"),
        ({"method": "newton"}, "method must be one of"),
        ({"tol": 0.0}, "tol must be a finite number > 0"),
        ({"tol": np.nan}, "tol must be a finite number > 0"),
        ({"max_iter": -1}, "max_iter must be an integer >= 0"),
        ({"restarts": 1.5}, "restarts must be an integer >= 0"),
        ({"seed": -3}, "seed must be an integer >= 0"),
        ({"time_budget": None}, "give a budget"),
        ({"time_budget": 0.0}, "time_budget must be a finite number > 0"),
    ],
)
def test_bad_input_raises_a_clear_error(kwargs: dict, match: str) -> None:
    args = {"target": [1.0, 1.0], **kwargs}
    with pytest.raises(KinoptError, match=match):
        solve_ik(PlanarArm([3, 2, 1, 1]), **args)


def test_start_outside_the_limits_is_refused() -> None:
    arm = PlanarArm([1, 1], lower=-1, upper=1)
    with pytest.raises(KinoptError, match=r"joint 1 has q0=1.5 outside \[-1.0, 1.0\]"):
        solve_ik(arm, [1.0, 0.5], q0=[0.0, 1.5])


def test_model_must_be_an_arm() -> None:
    with pytest.raises(KinoptError, match=r"model must be a kinopt model"):
        solve_ik([3, 2, 1], [1.0, 1.0])  # type: ignore[arg-type]


def test_result_schema_is_fixed() -> None:
    ok = solve_ik(PlanarArm([1, 1]), [1.0, 1.0])
    bad = solve_ik(PlanarArm([1, 1]), [5.0, 0.0])
    for res in (ok, bad):
        assert res.q.shape == (2,)
        assert len(res.history) == res.nit + 1
        assert res.history.x.shape == (res.nit + 1, 2)
        assert isinstance(res.message, str) and res.message
