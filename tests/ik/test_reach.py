"""Reachability maps (kinopt.ik.reach)."""

from __future__ import annotations

import numpy as np
import pytest

from kinopt import KinoptError, PlanarArm, SerialChain, reachability_map


def test_planar_map_matches_the_workspace_annulus() -> None:
    arm = PlanarArm([2.0, 1.0])  # annulus 1 <= |p| <= 3
    m = reachability_map(arm, x=(-3.5, 3.5, 15), y=(-3.5, 3.5, 15))
    gx, gy = np.meshgrid(m.x, m.y)
    radius = np.hypot(gx, gy)
    inside = (radius > 1.0 + 1e-9) & (radius < 3.0 - 1e-9)
    outside = (radius < 1.0 - 1e-9) | (radius > 3.0 + 1e-9)
    assert m.success[0][inside].all() and not m.success[0][outside].any()
    assert np.isfinite(m.manipulability[0][inside]).all()
    assert 0.0 < m.reachable_fraction < 1.0


def test_spatial_reach_slice_and_voxels(panda: SerialChain) -> None:
    slice_map = reachability_map(panda, x=(-0.9, 0.9, 7), y=(-0.9, 0.9, 7), z=0.4, restarts=8)
    assert slice_map.success.shape == (1, 7, 7)
    assert slice_map.success[0, 3, 3] or slice_map.success[0, 3, 4]  # near the base: reachable
    assert not slice_map.success[0, 0, 0]  # (-0.9, -0.9, 0.4): 1.3 m away, beyond the reach
    ok = slice_map.success
    assert np.isfinite(slice_map.manipulability[ok]).all()
    assert np.isnan(slice_map.manipulability[~ok]).all()
    voxels = reachability_map(
        panda,
        x=(-0.6, 0.6, 3),
        y=(-0.6, 0.6, 3),
        z=(0.2, 0.6, 2),
        rotation=np.diag([1.0, -1.0, -1.0]),
        restarts=8,
    )
    assert voxels.success.shape == (2, 3, 3) and voxels.z.tolist() == [0.2, 0.6]


def test_map_saves_and_bad_axes_raise(tmp_path) -> None:
    m = reachability_map(PlanarArm([1.0]), x=(-1.0, 1.0, 3), y=(0.0, 0.0, 1))
    m.save(str(tmp_path / "map.npz"))
    assert set(np.load(tmp_path / "map.npz").files) >= {"success", "iterations", "x"}
    with pytest.raises(KinoptError, match=r"must end in \.npz"):
        m.save(str(tmp_path / "map.txt"))
    with pytest.raises(KinoptError, match=r"x must be \(low, high, count\)"):
        reachability_map(PlanarArm([1.0]), x=3, y=(0.0, 1.0, 2))
    with pytest.raises(KinoptError, match="low <= high"):
        reachability_map(PlanarArm([1.0]), x=(1.0, 0.0, 2), y=(0.0, 1.0, 2))
