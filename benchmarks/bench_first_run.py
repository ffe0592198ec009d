"""First run and later runs: does a new process load every kernel from the cache?

    python benchmarks/bench_first_run.py            # --runs 20 (about 10 minutes on 2 cores)
    python benchmarks/bench_first_run.py --cold     # each first command from an empty cache

``--cold`` runs a new user's first commands each on an empty cache of its own: ``kinopt ik``
on the Panda URDF (example-robot-data), the headline plan, ``kinopt demo`` and ``kinopt
warmup`` (every group), and reports their wall times.

On an empty Numba cache of its own (a fresh ``NUMBA_CACHE_DIR``, so the package's cache is
left alone), it runs the README's headline plan with its defaults as a new user's first
command (``kinopt plan --lengths 3,2,2 --start pi/2,pi/2,pi/2 --target 2,1 --stages 20
--limits -3pi/4,3pi/4``), then ``kinopt demo`` cold, then ``--runs`` more processes
alternating the two. For each process it reports the wall time, the exit code, whether
kinopt said on stderr that it was compiling, and the cache's size (files and bytes): after
the first process of each command, nothing may compile and the cache may not grow.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

PLAN = ["plan", "--lengths", "3,2,2", "--start", "pi/2,pi/2,pi/2", "--target", "2,1",
        "--stages", "20", "--limits", "-3pi/4,3pi/4", "--json"]  # fmt: skip
DEMO = ["demo"]
WARMUP = ["warmup"]
KINOPT = str(Path(sys.executable).parent / "kinopt")  # the console script a user runs


def run(command: list[str], env: dict[str, str], cwd: Path) -> dict[str, object]:
    began = time.perf_counter()
    out = subprocess.run([KINOPT, *command], env=env, cwd=cwd,
                         capture_output=True, text=True, check=False)  # fmt: skip
    seconds = time.perf_counter() - began
    cache = Path(env["NUMBA_CACHE_DIR"])
    files = list(cache.rglob("*.nb[ic]"))
    row: dict[str, object] = {
        "command": command[0], "seconds": round(seconds, 2), "rc": out.returncode,
        "compiled": "kinopt: compiling" in out.stderr,
        "cache_files": len(files), "cache_bytes": sum(p.stat().st_size for p in files),
    }  # fmt: skip
    if command[0] == "plan" and out.returncode in (0, 1):
        plan = json.loads(out.stdout)
        row |= {"status": plan["status"], "attempts": plan["attempts"],
                "energy": round(plan["energy"], 6)}  # fmt: skip
    if out.returncode not in (0,):
        row["stderr"] = out.stderr.strip().splitlines()[-1:] if out.stderr else []
    return row


def _panda_ik() -> list[str]:
    from kinopt import robots

    panda = robots.ROBOTS["panda"]
    return ["ik", "--urdf", str(robots.path("panda")), "--base", panda.base_link, "--tip",
            panda.tip_link, "--position", "0.4,0.1,0.5", "--wxyz", "0,1,0,0"]  # fmt: skip


def cold() -> None:
    """Each first command on an empty cache of its own."""
    print("| first command, empty cache | wall [s] | exit | said it compiles |")
    print("|---|---|---|---|")
    for name, command in (("kinopt ik --urdf panda.urdf ...", _panda_ik()),
                          ("kinopt plan (headline)", PLAN), ("kinopt demo", DEMO),
                          ("kinopt warmup (all groups)", WARMUP)):  # fmt: skip
        with tempfile.TemporaryDirectory() as tmp:
            cwd = Path(tmp)
            env = dict(os.environ, NUMBA_CACHE_DIR=str(cwd / "numba-cache"))
            r = run(command, env, cwd)
        print(f"| {name} | {r['seconds']} | {r['rc']} | {'yes' if r['compiled'] else 'no'} |",
              flush=True)  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=20, help="processes after the two cold ones")
    parser.add_argument("--cold", action="store_true", help="only the first commands, each cold")
    args = parser.parse_args()
    if args.cold:
        cold()
        return
    with tempfile.TemporaryDirectory() as tmp:
        cwd = Path(tmp)
        env = dict(os.environ, NUMBA_CACHE_DIR=str(cwd / "numba-cache"))
        rows = [run(PLAN, env, cwd), run(DEMO, env, cwd)]
        for i in range(args.runs):
            rows.append(run(PLAN if i % 2 == 0 else DEMO, env, cwd))
    print("| # | command | wall [s] | exit | compiled | cache files | cache [MB] | plan |")
    print("|---|---|---|---|---|---|---|---|")
    for i, r in enumerate(rows, 1):
        plan = (f"{r['status']}, {r['attempts']} starts, energy {r['energy']}"
                if "status" in r else "")  # fmt: skip
        print(f"| {i} | {r['command']} | {r['seconds']} | {r['rc']} | "
              f"{'yes' if r['compiled'] else 'no'} | {r['cache_files']} | "
              f"{int(r['cache_bytes']) / 1e6:.1f} | {plan} |")  # fmt: skip
    warm = rows[2:]
    for name in ("plan", "demo"):
        times = [float(r["seconds"]) for r in warm if r["command"] == name]  # type: ignore[arg-type]
        if times:
            print(f"warm {name}: median {statistics.median(times):.2f} s, "
                  f"min {min(times):.2f}, max {max(times):.2f} ({len(times)} runs)")
    grew = {r["cache_files"] for r in warm} != {rows[1]["cache_files"]}
    print(f"after the first two processes: compiled in {sum(bool(r['compiled']) for r in warm)}"
          f" of {len(warm)}; cache {'grew' if grew else 'unchanged'}; "
          f"failures {sum(r['rc'] != 0 for r in rows)}")  # fmt: skip


if __name__ == "__main__":
    main()
