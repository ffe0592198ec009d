"""Should ``method="auto"`` be IKSolver's default? LM (the default) and "auto" (closed form
where the chain's axes allow it, LM elsewhere) side by side on every 6- and 7-joint serial
chain of example-robot-data (kinopt.robots.serial_chains), each with its defaults.

    python benchmarks/bench_auto.py --targets 1000

Protocol (TRAC-IK's): seeded random configurations within the limits (a joint without
limits within [-pi, pi]) give the target poses (FK of the chain); each solver solves each
target from the chain's default start, one call timed alone (the Python call included),
after one warm-up solve (compiling and loading excluded). Success: the result's own
``success`` (position and rotation within 1e-9, q within the limits). Per chain: success
rate and median microseconds of each method, and whether "auto" took the closed form
("analytic": the structure allows it; "lm": it falls back to LM). The verdict line says on
how many chains "auto" is at least as successful as LM, and lists the others.
"""

from __future__ import annotations

import argparse
import platform
import time
from importlib import metadata

import numpy as np

import kinopt
from kinopt.errors import KinoptError


def targets_of(chain: kinopt.SerialChain, count: int, seed: int) -> np.ndarray:
    """(count, 4, 4) poses of seeded random in-limit configurations."""
    rng = np.random.default_rng(seed)
    lo = np.where(np.isfinite(chain.lower), chain.lower, -np.pi)
    hi = np.where(np.isfinite(chain.upper), chain.upper, np.pi)
    return np.array([chain.fk(rng.uniform(lo, hi)) for _ in range(count)])


def measure(solver: kinopt.IKSolver, targets: np.ndarray) -> tuple[float, float]:
    """(success rate, median µs) of one call per target."""
    solver.solve(targets[0])  # (compile or load, and the hot path made)
    ok, times = 0, []
    for t in targets:
        start = time.perf_counter()
        res = solver.solve(t)
        times.append(time.perf_counter() - start)
        ok += bool(res.success)
    return ok / len(targets), 1e6 * float(np.median(times))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--targets", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=20261225)
    args = parser.parse_args()
    print(f"kinopt {kinopt.__version__}, numpy {np.__version__}, numba "
          f"{metadata.version('numba')}, example-robot-data "
          f"{metadata.version('example-robot-data')}; {platform.processor() or platform.machine()}"
          f", {args.targets} targets per chain")  # fmt: skip
    print("| chain | joints | auto takes | LM success | LM median µs | auto success | "
          "auto median µs |")
    print("|---|---|---|---|---|---|---|")
    worse: list[str] = []
    rows = 0
    for entry in kinopt.robots.serial_chains((6, 7)):
        name = f"{entry.urdf.split('/')[-1]} {entry.base_link}->{entry.tip_link}"
        try:
            chain = kinopt.SerialChain.from_urdf(kinopt.robots.directory() / entry.urdf,
                                                 base_link=entry.base_link,
                                                 tip_link=entry.tip_link)  # fmt: skip
        except KinoptError as exc:
            print(f"| {name} | - | not loaded: {exc} | | | | |")
            continue
        targets = targets_of(chain, args.targets, args.seed)
        lm = kinopt.IKSolver(chain)
        auto = kinopt.IKSolver(chain, method="auto")
        takes = "analytic" if auto.closed_form else "lm"
        lm_ok, lm_us = measure(lm, targets)
        auto_ok, auto_us = measure(auto, targets)
        rows += 1
        if auto_ok < lm_ok:
            worse.append(f"{name} ({100 * auto_ok:.2f} % against {100 * lm_ok:.2f} %)")
        print(f"| {name} | {chain.n} | {takes} | {100 * lm_ok:.2f} % | {lm_us:.1f} | "
              f"{100 * auto_ok:.2f} % | {auto_us:.1f} |")
    print(f"\nauto at least as successful as LM on {rows - len(worse)} of {rows} chains"
          + (f"; less on: {'; '.join(worse)}" if worse else ""))


if __name__ == "__main__":
    main()
