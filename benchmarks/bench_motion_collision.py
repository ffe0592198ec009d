"""Minimum-energy motion among obstacles (planar arms), side by side with OMPL.

    python benchmarks/bench_motion_collision.py               # the table of RESULTS.md
    python benchmarks/bench_motion_collision.py --problems 5  # quick

Protocol: a 5-link planar arm (1 m links, capsules of radius 5 cm, margin 5 cm); per
problem, 3 circles (radius 0.3-0.7 m, centres in the ring 1.5-4.5 m around the base), a
start and a goal configuration drawn uniformly and kept when 5 cm clear, the target the
goal's tip position. kinopt: ``kinopt.plan_motion(arm, start, target, stages=16,
scene=scene, collision=bodies, margin=0.05)`` (its defaults: up to 8 starts within 1 s); a
success meets the target to 1e-10 m with every configuration 5 cm clear and every stage
proven collision-free by the swept check. OMPL 2.0 (RRTConnect, then its path simplifier)
plans from the same start to the configuration kinopt's plan ends in (so both reach the
same goal; joint box: 2 pi wider than the two ends), with the same validity test (every
state 5 cm clear, the NumPy check of ``PlanarBodies.clearances``, called from Python) and a
5 s budget; its path is then proven
collision-free by the same swept check. Length: the joint-space length sum ||psi_k -
psi_k-1|| [rad]; energy: kinopt's E = 1/(2s) sum ||phi_i||^2; for OMPL's path the least
energy of any timing over unit time, L^2 / 2 (constant speed along the path).
"""

from __future__ import annotations

import argparse
import itertools
import platform
import sys
import time
from importlib import metadata
from pathlib import Path

import numpy as np

import kinopt
from kinopt.collision import PlanarBodies, Scene
from kinopt.collision.swept import segment_clear

sys.path.insert(0, str(Path(__file__).parent))
from ompl_peer import rrtconnect

MARGIN = 0.05


def problem(rng: np.random.Generator, arm: kinopt.PlanarArm, bodies: PlanarBodies):
    while True:
        obstacles = []
        for _ in range(3):
            r, ang = rng.uniform(1.5, 4.5), rng.uniform(-np.pi, np.pi)
            obstacles.append({"type": "sphere", "center": [r * np.cos(ang), r * np.sin(ang), 0.0],
                              "radius": rng.uniform(0.3, 0.7)})  # fmt: skip
        scene = Scene(obstacles)
        qs = []
        for _ in range(2000):
            q = rng.uniform(-np.pi, np.pi, arm.n)
            if min(bodies.clearances(q, scene).values()) >= MARGIN:
                qs.append(q)
                if len(qs) == 2:
                    return scene, qs[0], arm.fk(qs[1])


def ompl_plan(bodies: PlanarBodies, scene: Scene, start, goal, budget: float):
    # the joints are unlimited: a box 2 pi wider than the two ends
    lower = np.minimum(start, goal) - np.pi
    upper = np.maximum(start, goal) + np.pi

    def valid(q: np.ndarray) -> bool:
        return min(bodies.clearances(q, scene).values()) >= MARGIN

    return rrtconnect(valid, lower, upper, start, goal, budget)


def length(path: np.ndarray) -> float:
    return float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--problems", type=int, default=20)
    args = parser.parse_args()
    arm = kinopt.PlanarArm([1.0] * 5)
    bodies = PlanarBodies(arm, 0.05)
    rng = np.random.default_rng(3)
    rows = []
    statuses: dict[str, int] = {}
    for _ in range(args.problems):
        scene, start, target = problem(rng, arm, bodies)
        t0 = time.perf_counter()
        plan = kinopt.plan_motion(arm, start, target, stages=16, scene=scene, collision=bodies,
                                  margin=MARGIN)  # fmt: skip
        t_kin = time.perf_counter() - t0
        statuses[str(plan.status)] = statuses.get(str(plan.status), 0) + 1
        row = [plan.success, t_kin, length(plan.path), plan.energy, np.nan, np.nan, np.nan,
               np.nan, False]  # fmt: skip
        if plan.success:
            out = ompl_plan(bodies, scene, start, plan.path[-1], 5.0)
            if out is not None:
                found, total, pts = out
                proven = all(segment_clear(bodies, scene, a, b)
                             for a, b in itertools.pairwise(pts))  # fmt: skip
                lo = length(pts)
                row[4:] = [found, total, lo, 0.5 * lo * lo, proven]
        rows.append(row)
    a = np.array(rows, dtype=float)
    ok = a[:, 0] > 0
    both = ok & np.isfinite(a[:, 5])
    print("| planner | problems | success | median time | median length [rad] | median energy |")
    print("|---|---|---|---|---|---|")
    print(f"| kinopt plan_motion (16 stages, defaults) | {len(a)} | {100 * ok.mean():.0f} % | "
          f"{np.median(a[:, 1]) * 1e3:.0f} ms | {np.median(a[ok, 2]):.3f} | "
          f"{np.median(a[ok, 3]):.3f} |")  # fmt: skip
    if both.any():
        print(f"| OMPL RRTConnect + simplify (to kinopt's goal) | {int(ok.sum())} | "
              f"{100 * both.sum() / max(ok.sum(), 1):.0f} % (swept-proven "
              f"{int(a[both, 8].sum())}) | {np.median(a[both, 4]) * 1e3:.0f} ms to a path, "
              f"{np.median(a[both, 5]) * 1e3:.0f} ms simplified | {np.median(a[both, 6]):.3f} | "
              f"{np.median(a[both, 7]):.3f} |")  # fmt: skip
        ratio = a[both, 7] / a[both, 3]
        print(f"\nOMPL energy / kinopt energy on the same problems: median {np.median(ratio):.2f}, "
              f"range {ratio.min():.2f} - {ratio.max():.2f}")  # fmt: skip
    print(f"kinopt statuses: {statuses}")
    print(f"kinopt {kinopt.__version__}, ompl {metadata.version('ompl')}, numpy "
          f"{metadata.version('numpy')}, Python {platform.python_version()}")  # fmt: skip


if __name__ == "__main__":
    main()
