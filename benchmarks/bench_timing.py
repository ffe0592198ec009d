"""Time-optimal parameterization side by side: kinopt.planning.time_parameterize (compiled
TOPP-RA) against the toppra library on the same paths (natural cubic splines through 7-joint
waypoints), the same grid and limits, in one run.

Per path: both durations (kinopt imposes each interval's acceleration limits at both ends,
toppra's default collocation at one, so kinopt's are a little longer and closer to the
continuous limits), the worst velocity / acceleration over the limits on 10 ms samples, and
the wall time of each (toppra's from its spline to its trajectory; kinopt's from the
waypoints to its samples).

    python benchmarks/bench_timing.py [--paths 50]
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time
from importlib import metadata

import numpy as np
import toppra
import toppra.algorithm
import toppra.constraint

import kinopt
from kinopt.planning import time_parameterize


def toppra_run(w: np.ndarray, v: float, a: float, grid: int) -> tuple[float, float, float, float]:
    """(duration s, seconds, worst velocity ratio, worst acceleration ratio)."""
    t0 = time.perf_counter()
    knots = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(w, axis=0), axis=1))])
    path = toppra.SplineInterpolator(knots, w, bc_type="natural")
    n = w.shape[1]
    vel = toppra.constraint.JointVelocityConstraint(np.column_stack([-np.full(n, v),
                                                                      np.full(n, v)]))  # fmt: skip
    acc = toppra.constraint.JointAccelerationConstraint(
        np.column_stack([-np.full(n, a), np.full(n, a)]))  # fmt: skip
    solver = toppra.algorithm.TOPPRA([vel, acc], path, gridpoints=np.linspace(0, knots[-1], grid),
                                     parametrizer="ParametrizeConstAccel")  # fmt: skip
    traj = solver.compute_trajectory(0, 0)
    seconds = time.perf_counter() - t0
    ts = np.arange(0.0, traj.duration, 0.01)
    return (traj.duration, seconds, float(np.abs(traj(ts, 1)).max() / v),
            float(np.abs(traj(ts, 2)).max() / a))  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--paths", type=int, default=50)
    args = ap.parse_args()
    rng = np.random.default_rng(0)
    v, a = 1.5, 4.0
    time_parameterize(np.array([[0.0] * 7, [1.0] * 7]), v, a)  # (loads the kernels)
    rows = []
    for _ in range(args.paths):
        # a smooth 32-stage path, as plan_path returns: a random walk, smoothed
        raw = np.cumsum(rng.normal(scale=0.4, size=(9, 7)), axis=0)
        w = np.array([np.interp(np.linspace(0, 8, 33), np.arange(9), raw[:, j])
                      for j in range(7)]).T  # fmt: skip
        grid = 641  # (kinopt's default for 32 segments: 20 per segment, + 1)
        t0 = time.perf_counter()
        mine = time_parameterize(w, v, a, grid=grid - 1)
        seconds = time.perf_counter() - t0
        rows.append((mine.duration, seconds, *mine.limit_ratios(v, a), *toppra_run(w, v, a, grid)))
    r = np.array(rows)
    print(f"# kinopt {kinopt.__version__}, toppra {metadata.version('toppra')}, Python "
          f"{platform.python_version()}, {platform.machine()}; {args.paths} paths of 32 stages, "
          f"7 joints, v = {v} rad/s, a = {a} rad/s^2, 641 gridpoints\n")  # fmt: skip
    print("| | kinopt | toppra |\n|---|---|---|")
    print(f"| median duration [s] | {statistics.median(r[:, 0]):.3f} | "
          f"{statistics.median(r[:, 4]):.3f} |")
    print(f"| duration ratio kinopt / toppra (median, max) | "
          f"{statistics.median(r[:, 0] / r[:, 4]):.4f}, {np.max(r[:, 0] / r[:, 4]):.4f} | |")
    print(f"| median time [ms] | {1000 * statistics.median(r[:, 1]):.2f} | "
          f"{1000 * statistics.median(r[:, 5]):.2f} |")
    print(f"| worst velocity / limit | {r[:, 2].max():.4f} | {r[:, 6].max():.4f} |")
    print(f"| worst acceleration / limit | {r[:, 3].max():.4f} | {r[:, 7].max():.4f} |")


if __name__ == "__main__":
    main()
