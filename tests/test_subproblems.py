"""The subproblems of geometric IK (kinopt.analytic): on random instances, every solution
returned satisfies its defining equation to rounding, the angles the instance was built
from are among them, the count matches a brute-force census, and least-squares answers
are the minimizers a dense scan finds."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import fsolve
from scipy.spatial.transform import Rotation

from kinopt.analytic.quartic import real_roots
from kinopt.analytic.sp1 import sp1
from kinopt.analytic.sp2 import sp2
from kinopt.analytic.sp3 import sp3
from kinopt.analytic.sp4 import sp4
from kinopt.analytic.sp6 import sp6

SCAN = np.linspace(-np.pi, np.pi, 20001)


def rot(k: np.ndarray, t: float) -> np.ndarray:
    return Rotation.from_rotvec(k * t).as_matrix()


def unit(rng: np.random.Generator) -> np.ndarray:
    v = rng.normal(size=3)
    return v / np.linalg.norm(v)


def tup(v: np.ndarray) -> tuple[float, float, float]:
    """A vector as the kernels take it (a 3-tuple)."""
    return (float(v[0]), float(v[1]), float(v[2]))


def rows(a: np.ndarray) -> tuple[tuple[float, float, float], ...]:
    return tuple(tup(r) for r in a)


def th(a: tuple[float, float, float]) -> float:
    """A subproblem's angle (theta, cos theta, sin theta): its theta, after checking that
    the cosine and sine it carries are theta's to rounding."""
    assert abs(a[1] - np.cos(a[0])) <= 1e-15 and abs(a[2] - np.sin(a[0])) <= 1e-15
    return a[0]


def same_angle(a: float, b: float, tol: float = 1e-9) -> bool:
    return abs(np.angle(np.exp(1j * (a - b)))) <= tol


def test_sp1_exact_and_least_squares(rng) -> None:
    for _ in range(200):
        k, p1, t = unit(rng), rng.normal(size=3), rng.uniform(-np.pi, np.pi)
        a, residual = sp1(tup(p1), tup(rot(k, t) @ p1), tup(k))
        theta = th(a)
        assert same_angle(theta, t) and residual <= 1e-14 * (1 + np.linalg.norm(p1))
    for _ in range(50):
        k, p1, p2 = unit(rng), rng.normal(size=3), rng.normal(size=3)
        a, residual = sp1(tup(p1), tup(p2), tup(k))
        theta = th(a)
        scan = [np.linalg.norm(rot(k, s) @ p1 - p2) for s in SCAN[::10]]
        assert residual == pytest.approx(np.linalg.norm(rot(k, theta) @ p1 - p2), abs=1e-14)
        assert residual <= min(scan) + 1e-12


def test_sp1_keeps_its_angle_for_points_near_the_axis(rng) -> None:
    """Points 1e-9 to 1e-5 off the axis (as a nearly straight wrist's): the angle to the
    precision their off-axis parts carry (~1e-16 / offset), not lost to a difference of two
    products near 1."""
    for offset in (1e-9, 1e-7, 1e-5):
        for _ in range(20):
            k, x, t = unit(rng), rng.normal(size=3), rng.uniform(-np.pi, np.pi)
            x -= (x @ k) * k
            p1 = k + offset * x / np.linalg.norm(x)
            a, _ = sp1(tup(p1), tup(rot(k, t) @ p1), tup(k))
            assert same_angle(th(a), t, tol=1e-14 / offset), (offset, th(a), t)


def test_sp4_every_solution_and_least_squares(rng) -> None:
    for _ in range(200):
        h, p, k, t = rng.normal(size=3), rng.normal(size=3), unit(rng), rng.uniform(-3, 3)
        d = h @ rot(k, t) @ p
        a1, a2, count, exact = sp4(tup(h), tup(p), tup(k), d)
        t1, t2 = th(a1), th(a2)
        assert exact and count == 2
        for s in (t1, t2):
            assert abs(h @ rot(k, s) @ p - d) <= 1e-12 * (1 + np.linalg.norm(h) * np.linalg.norm(p))
        assert same_angle(t1, t) or same_angle(t2, t)
    for _ in range(50):
        h, p, k = rng.normal(size=3), rng.normal(size=3), unit(rng)
        values = np.array([h @ rot(k, s) @ p for s in SCAN[::10]])
        d = values.max() + 0.5 if rng.random() < 0.5 else values.min() - 0.5
        a1, _, count, exact = sp4(tup(h), tup(p), tup(k), d)
        t1 = th(a1)
        assert not exact and count == 1
        assert abs(h @ rot(k, t1) @ p - d) <= np.abs(values - d).min() + 1e-9
    # no dependence on the angle: p along k and h along k
    k = unit(rng)
    assert sp4(tup(k), tup(2 * k), tup(k), 2.0)[2:] == (1, True)
    assert sp4(tup(k), tup(2 * k), tup(k), 1.0)[2:] == (1, False)


def test_sp3_every_solution(rng) -> None:
    for _ in range(200):
        p1, p2, k, t = rng.normal(size=3), rng.normal(size=3), unit(rng), rng.uniform(-3, 3)
        d = np.linalg.norm(rot(k, t) @ p1 - p2)
        a1, a2, count, exact = sp3(tup(p1), tup(p2), tup(k), d)
        t1, t2 = th(a1), th(a2)
        assert exact and count == 2
        for s in (t1, t2):
            assert abs(np.linalg.norm(rot(k, s) @ p1 - p2) - d) <= 1e-11 * (1 + d)
        assert same_angle(t1, t, 1e-7) or same_angle(t2, t, 1e-7)
    p1, p2, k = rng.normal(size=3), rng.normal(size=3), unit(rng)
    far = np.linalg.norm(p1) + np.linalg.norm(p2) + 1.0  # beyond any distance: least squares
    a1, _, count, exact = sp3(tup(p1), tup(p2), tup(k), far)
    t1 = th(a1)
    scan = [abs(np.linalg.norm(rot(k, s) @ p1 - p2) - far) for s in SCAN[::10]]
    assert not exact and abs(np.linalg.norm(rot(k, t1) @ p1 - p2) - far) <= min(scan) + 1e-9


def test_sp2_every_solution_and_least_squares(rng) -> None:
    for _ in range(200):
        k1, k2, p1 = unit(rng), unit(rng), rng.normal(size=3)
        a, b = rng.uniform(-3, 3, size=2)
        p2 = rot(k2, b).T @ rot(k1, a) @ p1
        *angles, count, exact = sp2(tup(p1), tup(p2), tup(k1), tup(k2))
        t1a, t2a, t1b, t2b = (th(a) for a in angles)
        assert exact and count == 2
        for s1, s2 in ((t1a, t2a), (t1b, t2b)):
            gap = np.linalg.norm(rot(k1, s1) @ p1 - rot(k2, s2) @ p2)
            assert gap <= 1e-11 * (1 + np.linalg.norm(p1))
        assert any(same_angle(s1, a, 1e-7) and same_angle(s2, b, 1e-7)
                   for s1, s2 in ((t1a, t2a), (t1b, t2b)))  # fmt: skip
    # circles that miss: the least-squares pair is no worse than a coarse scan of both angles
    k1, k2 = np.array([0.0, 0.0, 1.0]), np.array([1.0, 0.0, 0.0])
    p1, p2 = np.array([0.1, 0.0, 0.99]), np.array([0.99, 0.1, 0.0])  # (two small caps)
    a1, a2, _, _, count, exact = sp2(tup(p1), tup(p2), tup(k1), tup(k2))
    t1, t2 = th(a1), th(a2)
    assert not exact and count == 1
    grid = SCAN[::200]
    best = min(np.linalg.norm(rot(k1, s) @ p1 - rot(k2, u) @ p2) for s in grid for u in grid)
    assert np.linalg.norm(rot(k1, t1) @ p1 - rot(k2, t2) @ p2) <= best + 1e-3


def _sp6_equations(h, k, p, d1, d2):
    def f(t):
        return [h[0] @ rot(k[0], t[0]) @ p[0] + h[1] @ rot(k[1], t[1]) @ p[1] - d1,
                h[2] @ rot(k[2], t[0]) @ p[2] + h[3] @ rot(k[3], t[1]) @ p[3] - d2]  # fmt: skip

    return f


def test_sp6_finds_every_solution_a_census_finds(rng) -> None:
    for _ in range(10):
        h, p = rng.normal(size=(4, 3)), rng.normal(size=(4, 3))
        k = np.array([unit(rng) for _ in range(4)])
        a, b = rng.uniform(-3, 3, size=2)
        f = _sp6_equations(h, k, p, 0.0, 0.0)
        d1, d2 = np.array(f([a, b]))
        f = _sp6_equations(h, k, p, d1, d2)
        sols, count = sp6(rows(h), rows(k), rows(p), d1, d2)
        assert 1 <= count <= 4
        for t in sols[:count]:
            assert np.abs(f(t)).max() <= 1e-9 * (1 + abs(d1) + abs(d2))
        assert any(same_angle(t[0], a, 1e-7) and same_angle(t[1], b, 1e-7) for t in sols[:count])
        # census: Newton (fsolve) from a 12 x 12 grid of starts
        found: list[np.ndarray] = []
        for s in np.linspace(-np.pi, np.pi, 12, endpoint=False):
            for u in np.linspace(-np.pi, np.pi, 12, endpoint=False):
                t, _, ok, _ = fsolve(f, [s, u], full_output=True, xtol=1e-13)
                if ok == 1 and np.abs(f(t)).max() < 1e-10:
                    if not any(same_angle(t[0], g[0], 1e-6) and same_angle(t[1], g[1], 1e-6)
                               for g in found):  # fmt: skip
                        found.append(t)
        assert len(found) == count


def test_real_roots_of_quartics(rng) -> None:
    for _ in range(200):
        roots = np.sort(rng.uniform(-3, 3, size=4))
        c = np.poly(roots) * rng.uniform(0.5, 2.0)
        got, count = real_roots(tuple(c), 10.0)
        assert count == 4
        np.testing.assert_allclose(np.sort(got), roots, atol=1e-9)
    got, count = real_roots(tuple(np.poly([1.0, 2.0, 1j, -1j]).real), 10.0)  # two real, two complex
    assert count == 2 and np.allclose(np.sort(got[:2]), [1.0, 2.0])
    got, count = real_roots((0.0, 0.0, 1.0, -3.0, 2.0), 10.0)  # a quadratic
    assert count == 2 and np.allclose(np.sort(got[:2]), [1.0, 2.0])
    assert real_roots((0.0, 0.0, 0.0, 0.0, 0.0), 10.0)[1] == 0
    double = tuple(np.poly([1.0, 1.0, 2.0, -1.0]))  # a double root counts once
    got, count = real_roots(double, 10.0)
    assert count == 3 and np.allclose(got[:3], [-1.0, 1.0, 2.0])
    got, count = real_roots(tuple(np.poly([-3.0, -0.5, 0.5, 3.0])), 1.0)  # only those in [-1, 1]
    assert count == 2 and np.allclose(got[:2], [-0.5, 0.5])


def test_angles_carry_their_cosine_and_sine(rng) -> None:
    """The inline atan2 of a unit pair agrees with NumPy's to a few 1e-16 rad (octant
    edges and the axes included), the angle sum with the addition formulas, and a polish
    step's Taylor turn with the trigonometric functions."""
    from kinopt.analytic.kernel import SMALL_TURN, _turn
    from kinopt.analytic.vec3 import angle_cs, angle_of, angle_sum, atan2_unit

    theta = np.concatenate([rng.uniform(-np.pi, np.pi, 20000), np.arange(-16, 17) * np.pi / 16])
    for t in theta:
        c, s = np.cos(t), np.sin(t)
        assert abs(np.angle(np.exp(1j * (atan2_unit(c, s) - np.arctan2(s, c))))) <= 5e-16
    assert atan2_unit(1.0, 0.0) == 0.0 and atan2_unit(-1.0, 0.0) == pytest.approx(np.pi, abs=1e-16)
    assert atan2_unit(0.0, -1.0) == pytest.approx(-np.pi / 2, abs=1e-16)
    x, y = rng.normal(size=2)
    assert th(angle_cs(3 * x, 3 * y)) == pytest.approx(np.arctan2(y, x), abs=5e-16)
    assert angle_cs(0.0, 0.0) == (0.0, 1.0, 0.0)
    a, b = angle_of(1.1), angle_of(-2.7)
    for sign in (1.0, -1.0):
        assert th(angle_sum(a, b, sign)) == pytest.approx(1.1 - sign * 2.7, abs=1e-15)
    for d in (1e-12, -3e-7, 0.9 * SMALL_TURN, 0.3):
        t = 0.4
        c, s = _turn(np.cos(t), np.sin(t), d)
        assert abs(c - np.cos(t + d)) <= 2e-16 and abs(s - np.sin(t + d)) <= 2e-16
