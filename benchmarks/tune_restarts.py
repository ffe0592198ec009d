"""How long to let an LM attempt run before restarting: stall windows and iteration caps.

    python benchmarks/tune_restarts.py [--targets 1500]

For Panda and UR5 (random targets and seeds within the limits, success < 1e-5 m / 1e-4 rad,
500 restarts allowed) it times solve_ik with LMOptions(stall_window=w, stall_ratio=r,
max_iter=cap) for a few (w, r, cap) and prints success, median, mean, p99 and attempts.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

import kinopt
from kinopt.optimize import LMOptions

sys.path.insert(0, str(Path(__file__).parents[1] / "tests"))
from robots import CHAINS, urdf_path

SETTINGS = [
    (0, 0.5, 20),
    (0, 0.5, 30),
    (0, 0.5, 50),
    (0, 0.5, 200),
    (4, 0.5, 30),
    (6, 0.5, 30),
    (8, 0.5, 30),
    (6, 0.25, 30),
]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--targets", type=int, default=1500)
    args = parser.parse_args()
    print(
        "| robot | stall window | stall ratio | max_iter | success % | median µs | mean µs "
        "| p99 µs | attempts |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for name in ("panda", "ur5"):
        _, base, tip = CHAINS[name]
        chain = kinopt.SerialChain.from_urdf(urdf_path(name), base_link=base, tip_link=tip)
        for window, ratio, cap in SETTINGS:
            rng = np.random.default_rng(0)
            lm = LMOptions(stall_window=window, stall_ratio=ratio, max_iter=cap)
            for _ in range(20):  # warm up
                kinopt.solve_ik(
                    chain,
                    chain.fk(chain.random_configuration(rng)),
                    q0=chain.random_configuration(rng),
                    method="lm",
                    lm_options=lm,
                )
            times, ok, attempts = [], 0, []
            for _ in range(args.targets):
                target = chain.fk(chain.random_configuration(rng))
                q0 = chain.random_configuration(rng)
                t0 = time.perf_counter()
                res = kinopt.solve_ik(
                    chain,
                    target,
                    q0=q0,
                    method="lm",
                    restarts=500,
                    tol=1e-5,
                    rotation_tol=1e-4,
                    lm_options=lm,
                )
                times.append(time.perf_counter() - t0)
                ok += res.success
                attempts.append(res.attempts)
            us = 1e6 * np.array(times)
            print(
                f"| {name} | {window} | {ratio} | {cap} | {100 * ok / args.targets:.2f} | "
                f"{np.median(us):.1f} | {us.mean():.1f} | {np.percentile(us, 99):.1f} | "
                f"{np.mean(attempts):.2f} |",
                flush=True,
            )


if __name__ == "__main__":
    main()
