"""Non-convexity helpers and the seed's counterexample."""

from __future__ import annotations

import numpy as np
import pytest

from kinopt import KinoptError, PlanarArm, convexity_gap, local_minima, wrap_angles
from kinopt.seed.convexity import solution_basins
from kinopt.seed.demo import UR5_Q, census, seed_convexity_gaps, ur5_chain


@pytest.mark.parametrize("length", [0.5, 1.0, 3.0])
def test_seed_counterexample_fails_for_the_true_d_and_the_fixed_one_holds(length: float) -> None:
    seed_gap, fixed_gap = seed_convexity_gaps(length)
    # The seed's points with its target p = (0, 1) all have d = (l^2 + 1) / 2: no violation.
    assert seed_gap == pytest.approx(0.0, abs=1e-12)
    # With p = (1, 0) the midpoint t = pi is the far side: gap = 2 l > 0.
    assert fixed_gap == pytest.approx(2.0 * length)
    # The seed's own segment is still a counterexample at another weight: alpha = 3/4.
    arm = PlanarArm([length])
    gap = convexity_gap(arm, [0.0, 1.0], [2 * np.pi], [0.0], 0.75)
    assert float(gap) == pytest.approx(length)


def test_seed_formula_is_the_true_d_with_sine_and_cosine_swapped() -> None:
    arm, p = PlanarArm([1.3]), np.array([0.4, -0.7])
    t = np.linspace(0, 2 * np.pi, 50)
    true_d = 0.5 * np.array([np.sum((arm.fk([ti]) - p) ** 2) for ti in t])
    seed_d = 0.5 * (1.3**2 - 2 * p[0] * 1.3 * np.sin(t) - 2 * p[1] * 1.3 * np.cos(t) + p @ p)
    fixed = 0.5 * (1.3**2 - 2 * p[0] * 1.3 * np.cos(t) - 2 * p[1] * 1.3 * np.sin(t) + p @ p)
    np.testing.assert_allclose(true_d, fixed, atol=1e-12)
    assert np.abs(true_d - seed_d).max() > 0.1


def test_gap_is_never_positive_on_a_convex_stretch() -> None:
    # Near a minimum d is locally convex: small segments give gap <= 0.
    arm = PlanarArm([1.0])
    gaps = convexity_gap(arm, [1.0, 0.0], [0.1], [-0.1], np.linspace(0, 1, 11))
    assert (gaps <= 1e-15).all()


def test_gap_rejects_bad_alpha() -> None:
    with pytest.raises(KinoptError, match="alpha must lie in"):
        convexity_gap(PlanarArm([1.0]), [1, 0], [0.0], [1.0], 1.5)


def test_two_link_census_finds_elbow_up_and_down() -> None:
    c = local_minima(PlanarArm([2, 1]), [1.5, 1.0], samples=60)
    assert len(c) == 2 and c.is_global.all() and c.count.sum() + c.discarded == 60
    assert np.allclose(np.abs(c.q[:, 1]), np.abs(c.q[0, 1]))  # mirror elbows


def test_census_with_limits_finds_local_minima_that_are_not_global() -> None:
    c = census(120)
    assert len(c) >= 3
    assert c.is_global[0] and not c.is_global[1:].any()
    assert c.position_error[0] < 1e-9 and (c.position_error[1:] > 0.1).all()
    assert (np.diff(c.value) >= 0).all()


def test_wrap_angles() -> None:
    np.testing.assert_allclose(
        wrap_angles([np.pi, -np.pi, 3 * np.pi, 0.5]), [-np.pi, -np.pi, -np.pi, 0.5]
    )


def test_exact_census_every_lm_end_is_one_of_the_analytic_solutions() -> None:
    chain = ur5_chain()
    target = chain.fk(UR5_Q)
    b = solution_basins(chain, target, samples=40, grid=7)
    assert len(b.solutions) == 8  # (a generic UR5 pose: 2 x 2 x 2)
    for q in b.solutions:
        pose = chain.fk(q)
        assert np.linalg.norm(pose[:3, 3] - target[:3, 3]) <= 1e-12
    # every start accounted for: a solution (matched, else solution_basins raises) or none
    assert b.counts.sum() + (b.reached < 0).sum() == 40 and b.counts.sum() > 0
    assert (b.counts > 0).sum() >= 3  # (the random starts reach several solutions)
    assert b.grid.shape == (7, 7) and (b.grid >= -1).all() and (b.grid < 8).all()
    with pytest.raises(KinoptError, match="joints"):
        solution_basins(chain, target, samples=2, grid=2, joints=(1, 1))
    with pytest.raises(KinoptError, match="no exact solution"):
        solution_basins(chain, kinopt_pose_far(), samples=2, grid=2)


def kinopt_pose_far() -> np.ndarray:
    far = np.eye(4)
    far[0, 3] = 5.0  # (beyond a UR5's reach)
    return far
