"""Minimum-energy Panda motions among 20 spheres (kinopt.plan_path), side by side with
OMPL; every kinopt success re-checked with coal on the Panda's real meshes.

    python benchmarks/bench_path.py                    # the table of RESULTS.md
    python benchmarks/bench_path.py --problems 20      # quick

Protocol: per problem, a scene of 20 spheres (radius 5-15 cm, centres uniform in
[-0.8, 0.8]^2 x [0, 1.0] m outside a 0.25 m column around the base: the scenes of
bench_collision.py, drawn again when one touches the static base link), a start and a
goal drawn uniformly inside the limits and kept when
every collision sphere is at least 1 cm clear. kinopt: ``kinopt.plan_path(chain, start,
goal, scene=scene)`` with its defaults (32 stages, margin 1 cm, the URDF's collision spheres
with the SRDF's pairs, up to 12 starts within 1 s), timed on one core. A success has every
waypoint and stage middle as clear of the obstacles as its stage asks (1 cm, or eased
where the way is narrower than that: counted; the links' pairs apart, the default
self_margin 0) and every stage proven collision-free by the swept check; the benchmark
re-checks the waypoints with NumPy, and every configuration at t = 0, 1/4,
1/2, 3/4 of every stage with coal's exact distance between the real collision meshes
and the spheres (counted: any below 0 is a false claim; the smallest is reported beside the
margin less the spheres' protrusion). OMPL 2.0: RRTConnect, then its path simplifier (1 s),
from the same start to the same goal within the joint limits, validity = the same compiled
sphere check (1 cm clear), its own discrete motion check (resolution 1 % of the space, not
a proof), 5 s budget; its simplified path is then put through kinopt's swept check.
Length: joint-space length sum ||psi_k - psi_k-1|| [rad]; energy: kinopt's E = (s/2) sum
||psi_k - psi_k-1||^2; for OMPL's path the least energy of any timing, L^2 / 2.
"""

from __future__ import annotations

import argparse
import itertools
import os
import platform
import sys
import time
from importlib import metadata
from pathlib import Path

import numpy as np

import kinopt
from kinopt.collision import Scene
from kinopt.collision.swept import chain_segment_clear, cluster_reach

sys.path.insert(0, str(Path(__file__).parents[1] / "tests"))
from bench_collision import MARGIN, panda_scene
from coal_oracle import panda_clearance
from ompl_peer import rrtconnect
from robots import CHAINS, urdf_path


def path_scene(bodies, rng) -> Scene:
    """A scene of bench_collision.py, drawn again while an obstacle touches the static base
    (link 0 is never checked: no motion can clear it)."""
    base = bodies.world_spheres(np.zeros(bodies.chain.n))[bodies.frame[bodies.group] < 0]
    while True:
        scene = panda_scene(rng)
        d, _ = scene.distances(base[:, :3], base[:, 3])
        if d.min() >= MARGIN:
            return scene


def clear_pair(chain, bodies, scene, rng) -> tuple[np.ndarray, np.ndarray]:
    coll = bodies.kernel_data(scene, MARGIN, True)
    rows = bodies.rows(scene, True)
    out = []
    while len(out) < 2:
        q = chain.random_configuration(rng)
        if bodies.clear_mask(q[None], coll, rows)[0]:
            out.append(q)
    return out[0], out[1]


def ompl_plan(chain, bodies, scene, start, goal, budget: float):
    coll = bodies.kernel_data(scene, MARGIN, True)
    rows = bodies.rows(scene, True)

    def valid(q: np.ndarray) -> bool:
        return bool(bodies.clear_mask(q[None], coll, rows)[0])

    return rrtconnect(valid, chain.lower, chain.upper, start, goal, budget, resolution=0.01)


def length(path: np.ndarray) -> float:
    return float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum())


def coal_check(path: np.ndarray, obstacles: list[dict]) -> float:
    """Smallest coal distance over t = 0, 1/4, 1/2, 3/4 of every stage and the goal."""
    best = np.inf
    for a, b in itertools.pairwise(path):
        for t in (0.0, 0.25, 0.5, 0.75):
            best = min(best, panda_clearance(a + t * (b - a), obstacles))
    return min(best, panda_clearance(path[-1], obstacles))


def _clear_as_asked(clearances: dict[str, float], margin: float) -> bool:
    """Every link at least ``margin`` from the obstacles, every pair ("a|b") apart."""
    return all(d >= (0.0 if "|" in name else margin - 1e-12) for name, d in clearances.items())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--problems", type=int, default=300)
    parser.add_argument("--no-ompl", action="store_true")
    args = parser.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    _, base, tip = CHAINS["panda"]
    chain = kinopt.SerialChain.from_urdf(urdf_path("panda"), base_link=base, tip_link=tip)
    bodies = kinopt.ChainBodies.for_chain(chain)
    reach = cluster_reach(bodies)
    rng = np.random.default_rng(7)
    warm_scene = panda_scene(np.random.default_rng(99))  # compile outside the timing
    kinopt.plan_path(chain, *clear_pair(chain, bodies, warm_scene, rng), scene=warm_scene)
    rows, statuses = [], {}
    false_claims = eased = 0
    worst_coal = np.inf
    for _ in range(args.problems):
        scene = path_scene(bodies, rng)
        start, goal = clear_pair(chain, bodies, scene, rng)
        t0 = time.perf_counter()
        plan = kinopt.plan_path(chain, start, goal, scene=scene)
        t_kin = time.perf_counter() - t0
        statuses[str(plan.status)] = statuses.get(str(plan.status), 0) + 1
        ok = plan.success
        if ok:  # independent re-checks: NumPy at the waypoints, coal along the stages
            # (each waypoint as clear of the obstacles as the stages beside it ask: the
            # margin, or eased where the way is narrower than it, as the plan reports and
            # its message says; the links' pairs apart: the default self_margin, 0)
            inf = np.array([np.inf])
            need = np.minimum(np.r_[inf, plan.stage_margin], np.r_[plan.stage_margin, inf])
            eased += int((plan.stage_margin < MARGIN).any())
            ok = all(_clear_as_asked(bodies.clearances(q, scene), m)
                     for q, m in zip(plan.path, need, strict=True))  # fmt: skip
            d = coal_check(plan.path, scene.obstacles)
            worst_coal = min(worst_coal, d)
            false_claims += int(d < 0.0)
        row = [ok, t_kin, length(plan.path), plan.energy, plan.attempts,
               np.nan, np.nan, np.nan, np.nan, False]  # fmt: skip
        if not args.no_ompl:
            out = ompl_plan(chain, bodies, scene, start, goal, 5.0)
            if out is not None:
                found, total, pts = out
                coll = bodies.kernel_data(scene, MARGIN, True)
                proven = all(chain_segment_clear(*chain.fk_data, a, b, coll, reach, 12)
                             for a, b in itertools.pairwise(pts))  # fmt: skip
                lo = length(pts)
                row[5:] = [found, total, lo, 0.5 * lo * lo, proven]
        rows.append(row)
    a = np.array(rows, dtype=float)
    ok = a[:, 0] > 0
    print("| planner | problems | collision-free success | median time | p90 time | "
          "median length [rad] | median energy |")  # fmt: skip
    print("|---|---|---|---|---|---|---|")
    print(f"| kinopt plan_path (32 stages, defaults) | {len(a)} | {100 * ok.mean():.1f} % | "
          f"{np.median(a[:, 1]) * 1e3:.1f} ms | {np.percentile(a[:, 1], 90) * 1e3:.1f} ms | "
          f"{np.median(a[ok, 2]):.3f} | {np.median(a[ok, 3]):.3f} |")  # fmt: skip
    both = ok & np.isfinite(a[:, 6])
    if not args.no_ompl:
        found = np.isfinite(a[:, 6])
        print(f"| OMPL RRTConnect + simplify | {len(a)} | {100 * found.mean():.1f} % found "
              f"(swept-proven {int(a[found, 9].sum())}) | {np.median(a[found, 5]) * 1e3:.1f} ms "
              f"to a path, {np.median(a[found, 6]) * 1e3:.0f} ms simplified | "
              f"{np.percentile(a[found, 5], 90) * 1e3:.1f} ms to a path | "
              f"{np.median(a[found, 7]):.3f} | {np.median(a[found, 8]):.3f} |")  # fmt: skip
        print(f"\nkinopt on the {int(found.sum())} problems OMPL solved (known feasible): "
              f"{100 * ok[found].mean():.1f} % collision-free; on the {int((~found).sum())} "
              f"it did not solve in 5 s: {int(ok[~found].sum())} solved")  # fmt: skip
        if both.any():
            ratio = a[both, 8] / a[both, 3]
            print(
                f"\nOMPL energy / kinopt energy on the problems both solved ({int(both.sum())}):"
                f" median {np.median(ratio):.2f}, range {ratio.min():.2f} - {ratio.max():.2f}"
            )
    print(f"kinopt statuses: {statuses}; starts used: median {np.median(a[:, 4]):.0f}, "
          f"max {int(a[:, 4].max())}; margin eased where the way is narrower: {eased} "
          "plans")  # fmt: skip
    print(f"coal on the real meshes: {false_claims} claimed successes colliding; smallest "
          f"distance {worst_coal * 1e3:.1f} mm (margin {MARGIN * 1e3:.0f} mm, sphere protrusion "
          f"{bodies.protrusion * 1e3:.1f} mm)")  # fmt: skip
    print(
        f"kinopt {kinopt.__version__}, ompl {metadata.version('ompl')}, numpy "
        f"{metadata.version('numpy')}, numba {metadata.version('numba')}, Python "
        f"{platform.python_version()}, {platform.processor() or platform.machine()}"
    )


if __name__ == "__main__":
    main()
