"""PlanarArm: forward kinematics, Jacobian, joint positions and input validation."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import central_difference
from hypothesis import given, settings
from hypothesis import strategies as st

import kinopt
from kinopt import KinoptError, PlanarArm


def test_fk_matches_the_seed_formula(rng: np.random.Generator) -> None:
    lengths = np.array([3.0, 2.0, 1.0, 1.0])
    arm = PlanarArm(lengths)
    for _ in range(20):
        q = rng.uniform(-np.pi, np.pi, 4)
        phi = np.cumsum(q)
        expected = np.array([(lengths * np.cos(phi)).sum(), (lengths * np.sin(phi)).sum()])
        np.testing.assert_allclose(arm.fk(q), expected, rtol=0, atol=1e-14)


def test_fk_known_poses() -> None:
    arm = PlanarArm([3, 2, 1, 1])
    np.testing.assert_allclose(arm.fk([0, 0, 0, 0]), [7, 0], atol=1e-15)
    np.testing.assert_allclose(arm.fk([np.pi / 2, 0, 0, 0]), [0, 7], atol=1e-14)
    np.testing.assert_allclose(arm.fk([0, np.pi, 0, 0]), [-1, 0], atol=1e-14)


@pytest.mark.parametrize("n", [1, 2, 4, 9, 30])
def test_jacobian_matches_finite_differences(n: int, rng: np.random.Generator) -> None:
    arm = PlanarArm(rng.uniform(0.2, 2.0, n))
    for _ in range(5):
        q = rng.uniform(-np.pi, np.pi, n)
        np.testing.assert_allclose(arm.jacobian(q), central_difference(arm.fk, q), atol=1e-8)


def test_joint_positions_end_at_the_tip(rng: np.random.Generator) -> None:
    arm = PlanarArm([3, 2, 1, 1])
    q = rng.uniform(-np.pi, np.pi, 4)
    pts = arm.joint_positions(q)
    assert pts.shape == (5, 2)
    np.testing.assert_array_equal(pts[0], [0, 0])
    np.testing.assert_allclose(pts[-1], arm.fk(q), atol=1e-14)
    np.testing.assert_allclose(np.linalg.norm(np.diff(pts, axis=0), axis=1), arm.lengths)


def test_reach_and_inner_radius() -> None:
    assert PlanarArm([3, 2, 1, 1]).reach == 7.0
    assert PlanarArm([3, 2, 1, 1]).min_reach == 0.0
    assert PlanarArm([3, 1, 1]).min_reach == 1.0


@settings(max_examples=50, deadline=None)
@given(
    lengths=st.lists(st.floats(0.01, 10.0), min_size=1, max_size=12),
    data=st.data(),
)
def test_tip_stays_in_the_annulus(lengths: list[float], data: st.DataObject) -> None:
    arm = PlanarArm(lengths)
    q = np.array(data.draw(st.lists(st.floats(-10, 10), min_size=arm.n, max_size=arm.n)))
    r = np.linalg.norm(arm.fk(q))
    assert arm.min_reach - 1e-9 <= r <= arm.reach + 1e-9


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"lengths": [1.0, -1.0]}, "lengths must all be > 0"),
        ({"lengths": [1.0, 0.0]}, "lengths must all be > 0"),
        ({"lengths": [1.0, np.nan]}, "lengths must be finite"),
        ({"lengths": [1.0, np.inf]}, "lengths must be finite"),
        ({"lengths": []}, "at least one"),
        ({"lengths": [[1.0, 2.0]]}, "lengths must have shape"),
        ({"lengths": "abc"}, "lengths must be a sequence of numbers"),
        (
            {"lengths": [1, 1], "lower": [0, 1], "upper": [1, 0]},
            "joint 1 has lower=1.0 > upper=0.0",
        ),
        ({"lengths": [1, 1], "lower": [0, 0, 0]}, r"lower must be a scalar or have shape \(2,\)"),
        ({"lengths": [1, 1], "upper": np.nan}, "upper must not contain NaN"),
    ],
)
def test_bad_arms_raise_a_clear_error(kwargs: dict, match: str) -> None:
    with pytest.raises(KinoptError, match=match):
        PlanarArm(**kwargs)


def test_bad_angles_raise_a_clear_error() -> None:
    arm = PlanarArm([1, 1])
    with pytest.raises(KinoptError, match=r"q must have shape \(2,\)"):
        arm.fk([0.0, 0.0, 0.0])
    with pytest.raises(KinoptError, match="q must be finite"):
        arm.jacobian([0.0, np.nan])
    assert issubclass(KinoptError, ValueError)


def test_limits_and_arrays_are_read_only() -> None:
    arm = kinopt.PlanarArm([1, 1], lower=-1.0, upper=[1.0, 2.0])
    np.testing.assert_array_equal(arm.lower, [-1, -1])
    assert arm.has_limits and arm.within_limits([0.5, 1.5]) and not arm.within_limits([0, 2.5])
    with pytest.raises(ValueError):
        arm.lengths[0] = 5.0
