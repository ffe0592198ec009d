"""RRT-Connect, shortcuts and arc-length resampling (kinopt.rrt) on a 2-D maze."""

from __future__ import annotations

import itertools

import numpy as np

from kinopt.rrt import resample, rrt_connect, shortcut


def wall(gap: bool):
    """Valid unless inside the wall x in [-0.1, 0.1] (a gap at y in [0.6, 0.9] if gap)."""

    def valid(q: np.ndarray) -> np.ndarray:
        inside = np.abs(q[:, 0]) <= 0.1
        if gap:
            inside &= ~((q[:, 1] >= 0.6) & (q[:, 1] <= 0.9))
        return ~inside

    return valid


def _free_everywhere(valid, path: np.ndarray, depth: float = 0.0) -> bool:
    """Every point of the path valid, or (depth > 0) at most ``depth`` inside the wall's
    corners: a discrete check at resolution h can cut a corner by at most h / 2."""
    pts = np.vstack([a + np.linspace(0, 1, 400)[:, None] * (b - a)
                     for a, b in itertools.pairwise(path)])  # fmt: skip
    if depth == 0.0:
        return bool(valid(pts).all())
    inner = np.abs(pts[:, 0]) <= 0.1 - depth
    inner &= ~((pts[:, 1] >= 0.6 - depth) & (pts[:, 1] <= 0.9 + depth))
    return not inner.any()


LO, HI = np.array([-1.0, -1.0]), np.array([1.0, 1.0])
A, B = np.array([-0.8, -0.5]), np.array([0.8, -0.5])


def test_rrt_connect_finds_the_gap() -> None:
    rng = np.random.default_rng(0)
    valid = wall(True)
    path = rrt_connect(valid, A, B, LO, HI, rng, step=0.3, resolution=0.01)
    assert path is not None
    np.testing.assert_array_equal(path[0], A)
    np.testing.assert_array_equal(path[-1], B)
    assert valid(path).all() and _free_everywhere(valid, path, depth=0.005)
    assert path[:, 1].max() >= 0.6  # it went through the gap
    short = shortcut(valid, path, rng, resolution=0.01)
    assert valid(short).all() and _free_everywhere(valid, short, depth=0.005)
    assert np.linalg.norm(np.diff(short, axis=0), axis=1).sum() <= (
        np.linalg.norm(np.diff(path, axis=0), axis=1).sum() + 1e-12
    )


def test_a_free_line_is_returned_as_is_and_a_wall_stops_it() -> None:
    rng = np.random.default_rng(1)
    line = rrt_connect(wall(True), A, A + 0.05, LO, HI, rng)
    assert line is not None and line.shape == (2, 2)
    assert rrt_connect(wall(False), A, B, LO, HI, rng, step=0.3, resolution=0.01,
                       max_nodes=300) is None  # fmt: skip


def test_resample_is_equal_in_arc_length() -> None:
    path = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 2.0]])
    out = resample(path, 6)
    assert out.shape == (7, 2)
    np.testing.assert_array_equal(out[0], path[0])
    np.testing.assert_array_equal(out[-1], path[-1])
    np.testing.assert_allclose(np.linalg.norm(np.diff(out, axis=0), axis=1), 0.5, atol=1e-12)
