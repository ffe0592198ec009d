r"""Non-convexity of the IK objective, shown: the convexity inequality and a minima census.

A function d is convex iff for all x, y and alpha in [0, 1]

.. math:: d(\alpha x + (1-\alpha) y) \le \alpha d(x) + (1-\alpha) d(y).

:func:`convexity_gap` evaluates the left side minus the right side along a segment; a positive
value is a violation. For one link of length l and target p, with F(t) = l (cos t, sin t),

.. math:: d(t) = \tfrac12\big(l^2 - 2 l (p_1 \cos t + p_2 \sin t) + \|p\|^2\big).

The seed writes :math:`p_1 \sin t + p_2 \cos t` instead (sine and cosine swapped relative to its
own F) and so its counterexample, p = (0, 1), x = 2 pi, y = 0, alpha = 1/2, is not one for the
real d: all three points give d = (l^2 + 1)/2 and the gap is 0. The same points with p = (1, 0)
(or the seed's p with the points turned by pi/2) give the gap 2 l > 0 that the seed intended.
The seed's segment does violate convexity at other weights: at alpha = 3/4 the gap is l.

:func:`local_minima` runs many seeded starts without restarts and groups the stationary points
they reach, modulo 2 pi per joint. :func:`solution_basins` does the same for a 6-joint arm
whose every solution is known exactly (:mod:`kinopt.analytic`): which of them a local solver
reaches, from where.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from kinopt._validate import FloatArray, as_int, as_vector
from kinopt.errors import KinoptError
from kinopt.ik import Method, build_ik
from kinopt.models.planar import PlanarArm

__all__ = [
    "MinimaCensus",
    "SolutionBasins",
    "convexity_gap",
    "local_minima",
    "solution_basins",
    "wrap_angles",
]


def wrap_angles(q: Any) -> FloatArray:
    """Angles wrapped into [-pi, pi) [rad], elementwise."""
    return np.mod(np.asarray(q, dtype=np.float64) + np.pi, 2.0 * np.pi) - np.pi


def convexity_gap(arm: PlanarArm, target: Any, x: Any, y: Any, alpha: Any = 0.5) -> FloatArray:
    """d(a x + (1 - a) y) - (a d(x) + (1 - a) d(y)) for each a in ``alpha`` [m^2].

    Args:
        arm, target: define d(q) = 1/2 ||F(q) - target||^2.
        x, y: (n,) end points of the segment [rad].
        alpha: scalar or array of weights in [0, 1].

    Returns:
        Array of the shape of ``alpha``; any entry > 0 proves d is not convex.

    Example:
        >>> import kinopt
        >>> arm = kinopt.PlanarArm([1.0])
        >>> float(convexity_gap(arm, [1, 0], [2 * np.pi], [0.0]))  # 2 l: a violation
        2.0
        >>> abs(float(convexity_gap(arm, [0, 1], [2 * np.pi], [0.0]))) < 1e-12  # the seed's
        True
    """
    problem = build_ik(arm, target)
    xv = arm.check_q(x, "x")
    yv = arm.check_q(y, "y")
    a = np.asarray(alpha, dtype=np.float64)
    if not np.isfinite(a).all() or (a < 0.0).any() or (a > 1.0).any():
        raise KinoptError(f"alpha must lie in [0, 1], got {alpha!r}")
    dx = problem.value(xv)
    dy = problem.value(yv)
    flat = a.reshape(-1)
    gap = np.array(
        [problem.value(w * xv + (1.0 - w) * yv) - (w * dx + (1.0 - w) * dy) for w in flat]
    )
    return gap.reshape(a.shape)


@dataclass(frozen=True)
class MinimaCensus:
    """Distinct stationary points found by :func:`local_minima`, lowest d first.

    Attributes:
        q: (k, n) one representative per distinct point, wrapped into [-pi, pi) [rad].
        value: (k,) d at each [m^2]; position_error: (k,) the matching ||F - p|| [m].
        count: (k,) how many starts ended at each.
        is_global: (k,) value within ``tol`` of the lowest value found.
        samples: starts run; discarded: starts that ended elsewhere than at a stationary
            point.
    """

    q: FloatArray
    value: FloatArray
    position_error: FloatArray
    count: np.ndarray
    is_global: np.ndarray
    samples: int
    discarded: int

    def __len__(self) -> int:
        return int(self.value.shape[0])


def local_minima(
    arm: PlanarArm,
    target: Any,
    *,
    samples: int = 200,
    seed: int = 0,
    method: Method = "bfgs",
    distinct_tol: float = 1e-4,
    grad_tol: float = 1e-8,
) -> MinimaCensus:
    """Census of the local minima of d reached from ``samples`` seeded uniform random starts.

    Each start is solved once (no restarts). Ends whose projected gradient (components that
    push against an active joint limit dropped) has norm <= grad_tol are grouped:
    two are the same point when every wrapped joint angle agrees within distinct_tol [rad].
    For a redundant arm (n > 2) with a reachable target the zero-error solutions form a
    continuum, so most starts give their own point, all global.

    Example:
        >>> import kinopt
        >>> census = local_minima(kinopt.PlanarArm([2, 1]), [1.5, 1.0], samples=40)
        >>> len(census), bool(census.is_global.all())  # elbow up and elbow down
        (2, True)
    """
    samples = as_int(samples, "samples", minimum=1)
    seed = as_int(seed, "seed", minimum=0)
    as_vector(target, "target", 2)
    rng = np.random.default_rng(seed)
    lo = np.maximum(arm.lower, -np.pi)
    hi = np.minimum(arm.upper, np.pi)
    reps: list[FloatArray] = []
    values: list[float] = []
    errors: list[float] = []
    counts: list[int] = []
    discarded = 0
    problem = build_ik(arm, target, method=method, restarts=0, time_budget=None)
    for _ in range(samples):
        res = problem.solve(rng.uniform(lo, hi))
        if _projected_grad_norm(problem.gradient(res.q), res.q, arm) > grad_tol or not np.isfinite(
            res.f
        ):
            discarded += 1
            continue
        qw = wrap_angles(res.q)
        for k, rep in enumerate(reps):
            diff = np.abs(wrap_angles(qw - rep))
            if diff.max() <= distinct_tol:
                counts[k] += 1
                break
        else:
            reps.append(qw)
            values.append(res.f)
            errors.append(res.position_error)
            counts.append(1)
    order = np.argsort(values, kind="stable")
    value = np.asarray(values)[order]
    best = value[0] if value.size else np.inf
    return MinimaCensus(
        np.asarray(reps).reshape(-1, arm.n)[order],
        value,
        np.asarray(errors)[order],
        np.asarray(counts, dtype=np.int64)[order],
        value <= best + max(1e-12, 1e-9 * abs(best)),
        samples,
        discarded,
    )


def _projected_grad_norm(g: FloatArray, q: FloatArray, arm: PlanarArm) -> float:
    """Norm of g without the components that point out of an active joint limit."""
    at_lower = (q <= arm.lower) & (g > 0.0)
    at_upper = (q >= arm.upper) & (g < 0.0)
    return float(np.linalg.norm(np.where(at_lower | at_upper, 0.0, g)))


@dataclass(frozen=True)
class SolutionBasins:
    """Every IK solution of a pose target and which one a local solver reaches from where
    (:func:`solution_basins`).

    Attributes:
        solutions: (k, n) every exact solution (the analytic method), nearest the
            reference configuration first.
        start_points: (m, n) the random starts; reached: (m,) the solution each start's local
            solve ended at (an index into ``solutions``), -1 where it ended without success.
        joints: the two joints (0-based) of the slice map; values: (g,) their angles [rad].
        grid: (g, g) the solution reached from each point of the slice (joint
            ``joints[0]`` at values[row], ``joints[1]`` at values[col], the others at
            solutions[0]'s), -1 where none.
    """

    solutions: FloatArray
    start_points: FloatArray
    reached: np.ndarray
    joints: tuple[int, int]
    values: FloatArray
    grid: np.ndarray

    @property
    def counts(self) -> np.ndarray:
        """(k,) how many random starts reached each solution."""
        return np.bincount(self.reached[self.reached >= 0], minlength=len(self.solutions))


def solution_basins(
    chain: Any,
    target: Any,
    *,
    samples: int = 200,
    seed: int = 0,
    grid: int = 41,
    joints: tuple[int, int] = (1, 2),
    max_iter: int = 200,
) -> SolutionBasins:
    """The seed's census of local minima made exact: every solution of ``target`` (a 4x4
    pose) by subproblem decomposition (``IKSolver(chain, method="analytic")``), then
    single LM solves (no restarts, at most ``max_iter`` iterations: the basins, not the
    iteration budget) from ``samples`` seeded random configurations and from
    each point of a ``grid`` x ``grid`` slice over two joints, each end matched to the
    solution it equals (every joint within 1e-6 rad, modulo 2 pi). A successful end that
    matches none would be a solution the decomposition missed: KinoptError.
    """
    from kinopt.ik import IKSolver

    samples = as_int(samples, "samples", minimum=1)
    seed = as_int(seed, "seed", minimum=0)
    grid = as_int(grid, "grid", minimum=2)
    exact = IKSolver(chain, method="analytic").solve(target)
    if not exact.success:
        raise KinoptError(f"target has no exact solution within the limits ({exact.status})")
    sols = exact.solutions
    if len(set(joints)) != 2 or not all(0 <= j < chain.n for j in joints):
        raise KinoptError(f"joints must be two distinct joints in [0, {chain.n}), got {joints}")
    local = IKSolver(chain, restarts=0, time_budget=None, table_seeds=0, max_iter=max_iter)

    def reach(q0: FloatArray) -> int:
        res = local.solve(target, q0)
        if not res.success:
            return -1
        diff = np.abs(wrap_angles(sols - res.q)).max(axis=1)
        if diff.min() > 1e-6:
            raise KinoptError(f"LM found a solution the decomposition missed: {res.q}")
        return int(diff.argmin())

    rng = np.random.default_rng(seed)
    lo = np.maximum(chain.lower, -np.pi)
    hi = np.minimum(chain.upper, np.pi)
    qs = rng.uniform(lo, hi, size=(samples, chain.n))
    reached = np.array([reach(q) for q in qs], dtype=np.int64)
    values = np.linspace(-np.pi, np.pi, grid)
    cells = np.empty((grid, grid), dtype=np.int64)
    for a, va in enumerate(values):
        for b, vb in enumerate(values):
            q = sols[0].copy()
            q[joints[0]], q[joints[1]] = va, vb
            cells[a, b] = reach(np.clip(q, chain.lower, chain.upper))
    return SolutionBasins(sols, qs, reached, (joints[0], joints[1]), values, cells)
