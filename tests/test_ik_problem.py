"""build_ik / IKProblem (kinopt.ik.problem): the residual every solver minimizes, checked."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import central_difference
from robots import CHAINS, urdf_path

from kinopt import KinoptError, PlanarArm, SerialChain, build_ik, rotation_angle


def _chain(name: str) -> SerialChain:
    _, base, tip = CHAINS[name]
    return SerialChain.from_urdf(urdf_path(name), base_link=base, tip_link=tip)


@pytest.mark.parametrize("name", ["panda", "ur5", "kinova", "tiago_torso_arm"])
@pytest.mark.parametrize("orientation", ["full", None])
def test_spatial_residual_jacobian_matches_finite_differences(name, orientation, rng) -> None:
    """Position rows and rotation rows w J_l^{-1}(rho) J_w against central differences."""
    chain = _chain(name)
    target = chain.fk(chain.random_configuration(rng))
    if orientation is None:
        target = target[:3, 3]
    problem = build_ik(chain, target, orientation=orientation, orientation_weight=0.7)
    assert problem.m == (6 if orientation else 3)
    for _ in range(4):
        q = chain.random_configuration(rng)
        r, jac = problem.residual(q)
        numeric = central_difference(lambda x, pb=problem: pb.residual(x)[0], q)
        np.testing.assert_allclose(jac, numeric, atol=1e-7)
        fd_grad = central_difference(lambda x, pb=problem: np.array(pb.value(x)), q)
        np.testing.assert_allclose(problem.gradient(q), fd_grad, atol=1e-7)
        np.testing.assert_allclose(problem.gradient(q), jac.T @ r, atol=1e-12)
        assert problem.value(q) == pytest.approx(0.5 * r @ r)
        pos, rot = problem.errors(q)
        tip = chain.fk(q)
        want = problem.target[:3, 3]
        assert pos == pytest.approx(np.linalg.norm(tip[:3, 3] - want), abs=1e-14)
        if orientation:
            assert rot == pytest.approx(rotation_angle(tip, problem.target), abs=1e-12)
        else:
            assert rot == 0.0


def test_planar_problem_knows_its_workspace_gap() -> None:
    arm = PlanarArm([2.0, 1.0])  # annulus 1 <= |p| <= 3
    assert build_ik(arm, [5.0, 0.0]).min_error == pytest.approx(2.0)
    assert build_ik(arm, [0.25, 0.0]).min_error == pytest.approx(0.75)
    problem = build_ik(arm, [2.0, 0.0])
    assert problem.min_error == 0.0 and problem.kind.name == "position"
    assert not problem.wrap.any() and problem.tol == 1e-9


def test_a_problem_solves_itself_with_its_solvers_options() -> None:
    arm = PlanarArm([3, 2, 1, 1])
    problem = build_ik(arm, [0.0, 0.0], method="bfgs")
    res = problem.solve([0.3] * 4)
    assert res.success and res.method == "bfgs" and res.nit == 9
    assert problem.value(res.q) < 1e-24


def test_bad_targets_are_refused(panda) -> None:
    with pytest.raises(KinoptError, match="4x4 homogeneous pose"):
        build_ik(panda, [0.1, 0.2, 0.3])
    with pytest.raises(KinoptError, match="target must be finite"):
        build_ik(panda, np.full((4, 4), np.nan))
    with pytest.raises(KinoptError, match=r"target must be a \(2,\) position"):
        build_ik(PlanarArm([1.0]), [1.0, 2.0, 3.0])
