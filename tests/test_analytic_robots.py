"""Structure detection on every serial chain of example-robot-data with 6 or 7 joints: the
verdict equals an independent reading of the chain (its axis lines in the world frame at a
random configuration, not the product-of-exponentials form), and where a decomposition is
found its solutions reach targets the chain itself produced, the source among them."""

from __future__ import annotations

import numpy as np
import pytest
from robots import ROBOTS_DIR, six_and_seven_joint_chains

import kinopt
from kinopt.analytic.solver import AnalyticIK
from kinopt.analytic.structure import DEFAULT_TOL

CHAINS = six_and_seven_joint_chains()


def axis_lines(chain: kinopt.SerialChain, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(directions (n, 3), points (n, 3)) of the joint axes at q, in the base frame."""
    frames = chain.joint_frames(q)
    axes = chain.kernel_data[1]
    return np.einsum("kij,kj->ki", frames[:, :3, :3], axes), frames[:, :3, 3]


def meeting(d: np.ndarray, p: np.ndarray, i: int, j: int) -> np.ndarray | None:
    """Where lines i and j meet (within the tolerance), None if they do not (or are parallel)."""
    n = np.cross(d[i], d[j])
    s = np.linalg.norm(n)
    if s <= DEFAULT_TOL or abs((p[j] - p[i]) @ n) / s > DEFAULT_TOL:
        return None
    a, b = np.linalg.lstsq(np.column_stack([d[i], -d[j]]), p[j] - p[i], rcond=None)[0]
    return 0.5 * (p[i] + a * d[i] + p[j] + b * d[j])


def parallel(d: np.ndarray, i: int, j: int) -> bool:
    return bool(np.linalg.norm(np.cross(d[i], d[j])) <= DEFAULT_TOL)


def spherical(d: np.ndarray, p: np.ndarray, i: int) -> bool:
    a, b = meeting(d, p, i, i + 1), meeting(d, p, i + 1, i + 2)
    return a is not None and b is not None and bool(np.linalg.norm(a - b) <= DEFAULT_TOL)


def six_verdict(d: np.ndarray, p: np.ndarray) -> str | None:
    """The family a reader finds in six axis lines (the order kinopt tries them)."""
    if spherical(d, p, 3) and (meeting(d, p, 0, 1) is not None or parallel(d, 1, 2)):
        return "spherical wrist"
    if spherical(d, p, 0) and (meeting(d, p, 5, 4) is not None or parallel(d, 4, 3)):
        return "spherical shoulder"
    if parallel(d, 1, 2) and parallel(d, 2, 3):
        return "three parallel"
    return None


def expected(chain: kinopt.SerialChain, rng: np.random.Generator) -> tuple[str | None, int | None]:
    if "prismatic" in chain.kinds:
        return None, None
    d, p = axis_lines(chain, rng.uniform(-1.0, 1.0, size=chain.n))
    if chain.n == 6:
        return six_verdict(d, p), None
    for held, keep in ((6, slice(0, 6)), (0, slice(1, 7))):
        family = six_verdict(d[keep], p[keep])
        if family is not None:
            return family, held
    return None, None


def test_the_census_covers_the_arms_and_legs_of_example_robot_data() -> None:
    names = {urdf.split("/")[0] for urdf, _, _ in CHAINS}
    for robot in ("ur_description", "kinova_description", "panda_description",
                  "xarm_description", "z1_description", "talos_data", "baxter_description",
                  "romeo_description", "icub_description"):  # fmt: skip
        assert robot in names
    assert len(CHAINS) >= 60


@pytest.mark.parametrize(("urdf", "base", "tip"), CHAINS, ids=[f"{u.split('/')[-1]}:{t}"
                                                             for u, _, t in CHAINS])  # fmt: skip
def test_structure_verdict_and_solutions(urdf: str, base: str, tip: str, rng) -> None:
    chain = kinopt.SerialChain.from_urdf(ROBOTS_DIR / urdf, base_link=base, tip_link=tip)
    family, held = expected(chain, rng)
    if family is None:
        with pytest.raises(kinopt.KinoptError, match="decomposable"):
            AnalyticIK(chain)
        return
    ik = AnalyticIK(chain)
    assert (ik.structure.family, ik.fixed_joint) == (family, held)
    lo = np.where(np.isfinite(chain.lower), chain.lower, -np.pi)
    hi = np.where(np.isfinite(chain.upper), chain.upper, np.pi)
    for _ in range(3):
        q = rng.uniform(lo, hi)
        target = chain.fk(q)
        sols = ik.solve(target, q0=q, held=0.0 if held is None else q[held])
        assert len(sols) >= 1 and np.abs(sols[0] - q).max() <= 1e-6
        for s in sols:
            pose = chain.fk(s)
            assert np.linalg.norm(pose[:3, 3] - target[:3, 3]) <= 1e-12
            assert kinopt.rotation_angle(pose, target) <= 1e-12
