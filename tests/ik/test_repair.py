"""The active-set repair of a collision-free IK attempt (kinopt.ik.repair), on a planar arm:
a configuration on the target but inside the margin of a circle slides out of it, keeping
the target; one that cannot be repaired is left as it was."""

from __future__ import annotations

import numpy as np

import kinopt
from kinopt.collision import PlanarBodies, Scene
from kinopt.ik.kernels import planar_repair

MARGIN = 0.01


def _near_miss(gap: float) -> tuple[kinopt.PlanarArm, PlanarBodies, Scene, np.ndarray]:
    """A 4-link arm whose second link's middle passes ``gap`` [m] from a circle."""
    arm = kinopt.PlanarArm([1.0] * 4)
    q = np.array([0.4, 0.5, -0.3, 0.6])
    joints = arm.joint_positions(q)
    middle = 0.5 * (joints[1] + joints[2])
    along = (joints[2] - joints[1]) / np.linalg.norm(joints[2] - joints[1])
    normal = np.array([-along[1], along[0]])
    radius = 0.2
    center = middle + (radius + gap) * normal
    scene = Scene([{"type": "sphere", "center": [*center, 0.0], "radius": radius}])
    return arm, PlanarBodies(arm, 0.0), scene, q


def _args(arm: kinopt.PlanarArm, bodies: PlanarBodies, scene: Scene, target: np.ndarray
          ) -> tuple:  # fmt: skip
    coll = bodies.kernel_data(scene, MARGIN, False)
    return ((arm.lengths, target), coll, bodies.rows(scene, False))


def test_an_attempt_inside_the_margin_slides_out_and_keeps_the_target() -> None:
    arm, bodies, scene, q = _near_miss(0.004)  # (4 mm: inside the 10 mm margin)
    target = arm.fk(q)
    assert min(bodies.clearances(q, scene, False).values()) < MARGIN
    x = q.copy()
    ok = planar_repair(x, _args(arm, bodies, scene, target), arm.lower, arm.upper, 1e-10)
    assert ok
    assert np.linalg.norm(arm.fk(x) - target) <= 1e-10
    assert min(bodies.clearances(x, scene, False).values()) >= MARGIN
    assert np.abs(x - q).max() < 0.5  # (a repair, not a new solution elsewhere)


def test_an_attempt_that_cannot_meet_the_target_is_left_alone() -> None:
    arm, bodies, scene, q = _near_miss(0.004)
    far = np.array([10.0, 0.0])  # (out of reach: no step meets it)
    x = q.copy()
    assert not planar_repair(x, _args(arm, bodies, scene, far), arm.lower, arm.upper, 1e-10)
    np.testing.assert_array_equal(x, q)  # (only a success replaces the attempt)
