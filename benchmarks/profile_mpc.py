"""Where an MPC tick's time goes: the compiled SQP chunk, the re-check of the plan, and the
Python around them, on bench_mpc.py's circle with the sphere predicted.

    python benchmarks/profile_mpc.py --ticks 3000

Each tick's step() is timed as simulate times it; the compiled entry (one SQP chunk: its
evaluations, QP and line search) and MPC._feasible (the re-check) are timed by wrapping
them; the rest is Python (state checks, per-stage targets and obstacles, shifting, the
result). Medians and p99 over the ticks, and the same split over the slowest 1 % of ticks;
the first WARMUP ticks, whose first calls load compiled kernels, are left out.
"""

from __future__ import annotations

import argparse
import time
from typing import Any

import numpy as np
from bench_mpc import DT, Q0, controller, crossing_sphere, panda_chain

import kinopt

WARMUP = 20


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ticks", type=int, default=3000)
    args = parser.parse_args()
    panda = panda_chain()
    start = panda.fk(Q0)
    mpc = controller(panda)
    mpc.step(Q0, start)  # load the compiled kernels
    spent = {"entry": 0.0, "recheck": 0.0}
    entry, feasible = mpc._entry, mpc._feasible

    def timed(name: str, fn: Any) -> Any:
        def call(*a: Any) -> Any:
            began = time.perf_counter()
            out = fn(*a)
            spent[name] += time.perf_counter() - began
            return out

        return call

    mpc._entry = timed("entry", entry)  # type: ignore[method-assign]
    mpc._feasible = timed("recheck", feasible)  # type: ignore[method-assign]
    target = kinopt.scripted_target("circle", start, radius=0.2, speed=0.5, dt=DT, seed=1)
    rows = []
    q, v = Q0.copy(), np.zeros(7)
    for k in range(args.ticks):
        t = k * DT
        preds = [target(t + (i + 1) * DT) for i in range(mpc.horizon)]
        world = [crossing_sphere(t + (i + 1) * DT) for i in range(mpc.horizon)]
        spent["entry"] = spent["recheck"] = 0.0
        began = time.perf_counter()
        cmd = mpc.step((q, v), preds, world)
        total = time.perf_counter() - began
        rows.append((total, spent["entry"], spent["recheck"]))
        v = cmd.velocity
        q = q + v * DT
    a = 1e3 * np.array(rows[WARMUP:])
    split = np.column_stack([a, a[:, 0] - a[:, 1] - a[:, 2]])
    slow = split[a[:, 0] >= np.percentile(a[:, 0], 99)]
    print("| ticks | | tick [ms] | compiled SQP chunk(s) [ms] | re-check [ms] | Python [ms] |")
    print("|---|---|---|---|---|---|")
    for name, values in (("median", np.median(split, axis=0)),
                         ("p99", np.percentile(split, 99, axis=0)),
                         ("slowest 1 %, mean", slow.mean(axis=0))):  # fmt: skip
        cells = " | ".join(f"{x:.2f}" for x in values)
        print(f"| {args.ticks - WARMUP} | {name} | {cells} |")


if __name__ == "__main__":
    main()
