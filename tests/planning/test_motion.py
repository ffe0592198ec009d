"""Motion planning: gradients, the seed's figures, limits by barrier, bad input."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import central_difference

from kinopt import KinoptError, PlanarArm, Status
from kinopt.optimize import BFGSOptions
from kinopt.optimize.auglag import AugLagOptions
from kinopt.optimize.barrier import BarrierOptions, box_barrier, box_step_limit
from kinopt.optimize.penalty import PenaltyOptions
from kinopt.planning.motion import plan_motion
from kinopt.planning.motion_problem import build_motion, motion_step_limit
from kinopt.seed.demo import PLAN_START, PLAN_TARGET, check_seed_phi, plan_arm, seed_plan

LIM = 3 * np.pi / 4


@pytest.mark.parametrize("stages", [1, 3, 7])
@pytest.mark.parametrize("beta", [0.0, 0.05])
def test_merit_gradient_matches_finite_differences(stages: int, beta: float, rng) -> None:
    arm = PlanarArm([3, 2, 2])
    problem = build_motion(arm, [0.3, -0.2, 0.5], [2, 1], stages=stages, limits=(-LIM, LIM))
    for _ in range(3):
        phi = rng.normal(0, 0.3, stages * 3)
        lam = rng.normal(size=2)
        mu = 7.0

        def merit(x, lam=lam, mu=mu):
            return np.array(problem.merit(x, mu, lam, beta))

        fd = central_difference(merit, phi, h=1e-6)
        np.testing.assert_allclose(problem.merit_gradient(phi, mu, lam, beta), fd, atol=2e-6)


def test_barrier_helpers() -> None:
    v, lo, hi = np.array([0.5, -0.2]), np.array([0.0, -1.0]), np.array([1.0, np.inf])
    g = np.empty(2)
    b = box_barrier(v, lo, hi, g)
    assert b == pytest.approx(-(np.log(0.5) + np.log(0.5) + np.log(0.8)))
    np.testing.assert_allclose(g, [-1 / 0.5 + 1 / 0.5, -1 / 0.8])
    assert box_barrier(np.array([1.0, 0.0]), lo, hi, g) == np.inf
    assert box_step_limit(v, np.array([1.0, -1.0]), lo, hi) == pytest.approx(0.5)
    assert box_step_limit(v, np.array([0.0, 1.0]), lo, hi) == np.inf


def test_step_limit_stops_at_the_first_limit_on_the_path() -> None:
    problem = build_motion(PlanarArm([1, 1]), [0.0, 0.0], [1, 1], stages=4, limits=(-1, 1))
    args = problem.args(1.0, np.zeros(2), 0.1)
    p = np.zeros(8)
    p[0] = 4.0  # stage 1, joint 1: psi_1 moves by alpha, psi_2..4 too
    assert motion_step_limit(np.zeros(8), p, args) == pytest.approx(1.0)


@pytest.mark.parametrize("method", ["auglag", "penalty"])
def test_seed_plan_equivalence_theorem(method: str) -> None:
    """s = 20: all stage velocities equal; they equal the single-stage solution."""
    plan = seed_plan(method)
    assert plan.success and plan.constraint_violation <= 1e-10
    single = plan_motion(plan_arm(), PLAN_START, PLAN_TARGET, stages=1, method=method)
    v = plan.velocities
    assert np.abs(v - v.mean(axis=0)).max() <= 1e-10 * np.abs(v).max()
    # Equal to the single-stage solution up to the floor of any line-search minimizer in
    # floating point: x is resolved to about sqrt(2 eps M / h) = sqrt(2e-16 * 1.13 * 20) ~ 7e-8
    # where the merit M ~ 1.13 has curvature h = 1/s along the stages.
    np.testing.assert_allclose(v, np.tile(single.velocities[0], (20, 1)), rtol=0, atol=5e-7)
    np.testing.assert_allclose(plan.path[-1], plan.path[0] + v.mean(axis=0))


def test_equivalence_from_an_asymmetric_start(rng) -> None:
    """The theorem, not the symmetry of the start: random unequal stages converge to equal."""
    arm = plan_arm()
    phi0 = rng.normal(0.0, 0.7, (20, 3))
    plan = plan_motion(arm, PLAN_START, PLAN_TARGET, stages=20, phi0=phi0)
    v = plan.velocities
    assert plan.success
    # From phi = 0 the stages stay equal to rounding (7e-16, by symmetry); from a random
    # start they must be driven together by the optimizer, which gets them to ~2e-10.
    assert np.abs(v - v.mean(axis=0)).max() <= 1e-9 * np.abs(v).max()


def test_seed_phi_is_neither_feasible_nor_the_lowest_energy() -> None:
    chk = check_seed_phi(restarts=19)
    assert chk.violation > 0.02  # F(theta + phi_seed) misses q = (2, 1) by 0.0226 m
    # A genuine strict local minimum lies 0.01 away (4.0450 where the seed prints 4.0550) ...
    assert chk.nearest_distance < 0.02 and chk.reduced_curvature > 0
    np.testing.assert_allclose(chk.nearest, [4.0450, 1.5588, 3.1777], atol=1e-4)
    # ... but it is not the lowest-energy plan: that one has 12.8 times less energy.
    assert chk.best_energy < chk.nearest_energy / 10
    np.testing.assert_allclose(chk.best, [-0.2849, 1.4211, 0.4022], atol=1e-4)
    assert len(chk.distinct_energies) >= 3


def test_limits_keep_every_configuration_inside() -> None:
    plan = seed_plan("auglag", limits=True, restarts=9)
    assert plan.success
    assert plan.limit_margin >= 0.0 and (np.abs(plan.path) <= LIM).all()
    for xs in plan.history.x:  # every outer iterate, not only the last
        path = build_motion(plan_arm(), PLAN_START, PLAN_TARGET, stages=20).path(xs)
        assert (np.abs(path[1:]) < LIM).all()


def test_lower_energy_start_is_reported() -> None:
    plan = seed_plan("auglag", limits=True, restarts=9)
    assert plan.chosen_start != 0 and "start" in plan.message
    finite = plan.start_energies[np.isfinite(plan.start_energies)]
    assert plan.energy == pytest.approx(finite.min())


def test_target_unreachable_within_the_limits_is_infeasible() -> None:
    arm = PlanarArm([1, 1])
    plan = plan_motion(arm, [0.0, 0.0], [-1.9, 0.0], limits=(-0.5, 0.5), max_outer=40,
                       time_budget=None)  # fmt: skip
    assert not plan.success and plan.status in (Status.INFEASIBLE, Status.MAX_ITER)
    assert plan.limit_margin >= 0.0
    assert "best feasible" in plan.message


def test_target_outside_the_workspace_is_unreachable() -> None:
    plan = plan_motion(PlanarArm([1, 1]), [0.0, 0.5], [3.0, 0.0], max_outer=30)
    assert plan.status is Status.UNREACHABLE and not plan.success


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"q_start": [0.0, 3.0, 0.0], "limits": (-LIM, LIM)}, "strictly inside the limits"),
        ({"q_start": [0.0, LIM, 0.0], "limits": (-LIM, LIM)}, "strictly inside the limits"),
        ({"limits": (1.0, -1.0)}, "lower < upper"),
        ({"limits": 3.0}, "limits must be a pair"),
        ({"stages": 0}, "stages must be an integer >= 1"),
        ({"target": [np.nan, 0]}, "target must be finite"),
        ({"q_start": [0.0, 0.0]}, r"q_start must have shape \(3,\)"),
        ({"method": "newton"}, "method must be one of"),
        ({"tol": -1.0}, "tol must be a finite number > 0"),
        ({"time_budget": 0.0}, "time_budget must be a finite number > 0"),
        ({"restarts": -1}, "restarts must be an integer >= 0"),
        ({"phi0": np.full((2, 3), 9.0), "stages": 2, "limits": (-LIM, LIM)}, "phi0 must give"),
    ],
)
def test_bad_input_raises(kwargs: dict, match: str) -> None:
    args = {"q_start": [0.1, 0.2, 0.3], "target": [2.0, 1.0], **kwargs}
    with pytest.raises(KinoptError, match=match):
        plan_motion(plan_arm(), **args)


@pytest.mark.parametrize(
    ("cls", "kwargs"),
    [
        (PenaltyOptions, {"factor": 1.0}),
        (PenaltyOptions, {"mu0": 0.0}),
        (AugLagOptions, {"eta": 1.0}),
        (BarrierOptions, {"factor": 1.5}),
        (BarrierOptions, {"beta_min": 1.0, "beta0": 0.1}),
        (BFGSOptions, {"boundary_fraction": 1.0}),
    ],
)
def test_bad_outer_options_raise(cls, kwargs) -> None:
    with pytest.raises(KinoptError):
        cls(**kwargs)


def test_default_search_finds_the_low_energy_plan_a_local_solve_misses() -> None:
    """Seed arm, +-3pi/4 limits, 20 stages: phi = 0 alone fails; the default search (its
    restarts, without the clock) finds the plan of energy 1.715 through a straight line to an
    IK solution, and reports the search."""
    arm = plan_arm()
    lim = (-LIM, LIM)
    local = plan_motion(arm, PLAN_START, PLAN_TARGET, stages=20, limits=lim, restarts=0)
    assert not local.success and local.attempts == 1
    plan = plan_motion(arm, PLAN_START, PLAN_TARGET, stages=20, limits=lim, time_budget=None)
    assert plan.success and plan.attempts >= 4
    assert plan.energy == pytest.approx(1.7153, abs=1e-3)
    lo, hi = plan.energy_range
    assert lo == pytest.approx(plan.energy) and hi >= lo
    assert "lowest energy of" in plan.message and plan.chosen_start > 0
    assert plan.start_labels[1] == "straight line to an IK solution"
    assert plan.to_dict()["attempts"] == plan.attempts


def test_a_single_local_solve_warns_that_a_better_plan_may_exist() -> None:
    plan = plan_motion(plan_arm(), PLAN_START, PLAN_TARGET, stages=20, restarts=0)
    assert plan.success and "other starts may find a lower energy" in plan.message
    searched = plan_motion(plan_arm(), PLAN_START, PLAN_TARGET, stages=20)
    assert searched.energy <= plan.energy + 1e-9  # the search keeps the best it saw
