"""Robustness sweep of plan_motion with joint limits (the barrier method).

Seeded random instances: n = 2..10 links, limits +-3 pi/4, a start strictly inside them and a
target that is the FK of a random configuration inside them (so reachable within the
limits). Reports the success rate, checks that no outer iterate's path leaves the limits,
and writes every failure to a JSON file that ``tests/planning/test_motion_robustness.py`` replays.

    python benchmarks/robustness_motion.py [--instances 500] [--out FILE.json]
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

import kinopt
from kinopt.planning.motion_problem import build_motion

LIM = 3 * np.pi / 4


def instance(rng: np.random.Generator) -> dict:
    """One random planning instance (lists, JSON-ready)."""
    n = int(rng.integers(2, 11))
    lengths = rng.uniform(0.3, 1.5, n)
    start = rng.uniform(-0.9 * LIM, 0.9 * LIM, n)
    goal = rng.uniform(-LIM, LIM, n)
    target = kinopt.PlanarArm(lengths).fk(goal)
    stages = int(rng.integers(1, 6))
    return {
        "lengths": lengths.tolist(),
        "start": start.tolist(),
        "target": target.tolist(),
        "stages": stages,
    }


def solve(case: dict, method: str = "auglag") -> tuple[kinopt.Status, bool, float]:
    """Plan one case; return (status, every outer iterate inside the limits, seconds)."""
    arm = kinopt.PlanarArm(case["lengths"])
    t0 = time.perf_counter()
    plan = kinopt.plan_motion(
        arm, case["start"], case["target"], stages=case["stages"], limits=(-LIM, LIM), method=method
    )  # type: ignore[arg-type]
    dt = time.perf_counter() - t0
    problem = build_motion(
        arm, case["start"], case["target"], stages=case["stages"], limits=(-LIM, LIM)
    )
    inside = all((np.abs(problem.path(x)[1:]) < LIM).all() for x in plan.history.x)
    return plan.status, inside and plan.limit_margin >= 0.0, dt


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instances", type=int, default=500)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--method", default="auglag", choices=("auglag", "penalty"))
    parser.add_argument("--out", default=None, help="JSON file for the failing cases")
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    cases = [instance(rng) for _ in range(args.instances)]
    failures, leaks, times = [], 0, []
    for case in cases:
        status, inside, dt = solve(case, args.method)
        times.append(dt)
        leaks += not inside
        if status is not kinopt.Status.CONVERGED:
            failures.append({**case, "status": status.name.lower()})
    ok = 1.0 - len(failures) / len(cases)
    print(
        f"{args.method}: {100 * ok:.1f}% of {len(cases)} instances succeeded; "
        f"{leaks} left the limits; median {1e3 * np.median(times):.1f} ms per plan"
    )
    for f in failures:
        print("  failed:", f["status"], "n =", len(f["lengths"]), "stages =", f["stages"])
    if args.out:
        Path(args.out).parent.mkdir(parents=True, exist_ok=True)
        Path(args.out).write_text(json.dumps(failures, indent=1) + "\n")


if __name__ == "__main__":
    main()
