"""The first ``plan_path`` call in a fresh process, with the compiled kernels and the fitted
spheres already cached (the issue's aim: at most 1 s).

    python benchmarks/bench_first_plan.py /work/shared/mbm/panda [--runs 5]

Each run is a new Python process that imports kinopt, reads MBM's Panda and its first
problem of each family, and times its first ``kinopt.plan_path`` call (wall clock, the
kernels' loading included), then the second call on the same problem. A first process
warms the caches and is not counted.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
from pathlib import Path

CHILD = r"""
import json, sys, time
sys.path.insert(0, {bench!r})
from pathlib import Path
import kinopt
from kinopt.collision import ChainBodies, Scene
from mbm import problems
folder = Path({folder!r})
chain = kinopt.SerialChain.from_urdf(folder / "panda.urdf", base_link="panda_link0",
                                     tip_link="panda_hand")
bodies = ChainBodies.for_chain(chain, srdf=folder / "panda.srdf")
family, name, obstacles, start, goal = next(iter(problems(folder, chain.joint_names, 1)))
scene = Scene(obstacles)
times = []
for _ in range(2):
    t = time.perf_counter()
    plan = kinopt.plan_path(chain, start, goal, scene=scene, collision=bodies)
    times.append(time.perf_counter() - t)
print(json.dumps({{"first": times[0], "second": times[1], "ok": plan.success}}))
"""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("folder", type=Path)
    ap.add_argument("--runs", type=int, default=5)
    args = ap.parse_args()
    code = CHILD.format(bench=str(Path(__file__).parent), folder=str(args.folder.resolve()))
    rows = []
    for k in range(args.runs + 1):
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                             check=True)  # fmt: skip
        row = json.loads(out.stdout.strip().splitlines()[-1])
        print(f"{'warm-up' if k == 0 else f'run {k}'}: first {row['first']:.3f} s, second "
              f"{row['second']:.3f} s, success {row['ok']}", flush=True)  # fmt: skip
        if k:
            rows.append(row)
    first = [r["first"] for r in rows]
    print(f"\nfirst plan_path in a fresh process: median {statistics.median(first):.3f} s, "
          f"max {max(first):.3f} s ({len(rows)} processes); second call median "
          f"{statistics.median(r['second'] for r in rows):.3f} s")  # fmt: skip


if __name__ == "__main__":
    main()
