"""Scale and real time, side by side in one run: batch throughput, tracking, Dask scaling.

    python benchmarks/bench_scale.py [--targets 20000]

1. Throughput (IK/s) on Panda 6-D pose targets (the TRAC-IK protocol's targets and random
   seeds, success < 1e-5 m / 1e-4 rad): kinopt's IKSolver with its defaults, solve_batch on
   all cores and solve one by one, and Robotics Toolbox's C++ ik_LM one by one (the fastest
   peer of the spatial benchmark).
2. Tracking a 10 cm circle with Panda, 2000 steps: kinopt.Tracker (warm-started, iterated to
   1e-9), a differential-IK loop (one damped least-squares step per target, NumPy), and cold
   starts (IKSolver.solve from the mid-limit pose, defaults). Latency median and p99.
3. Dask: the batch on a local cluster of 1 and of 2 worker processes, against in-process.
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

import kinopt

sys.path.insert(0, str(Path(__file__).parent))
sys.path.insert(0, str(Path(__file__).parents[1] / "tests"))
from bench_spatial_ik import check, rtb_solver
from robots import CHAINS, urdf_path


def throughput(chain: kinopt.SerialChain, count: int) -> None:
    rng = np.random.default_rng(0)
    targets = np.array([chain.fk(chain.random_configuration(rng)) for _ in range(count)])
    seeds = np.array([chain.random_configuration(rng) for _ in range(count)])
    solver = kinopt.IKSolver(chain)  # the defaults: LM, 5 ms per target, tol 1e-9
    solver.solve_batch(targets[:64], seeds[:64])  # load kernels
    solver.solve(targets[0], seeds[0])
    runs = []
    for _ in range(5):  # a short run on 2 shared cores is noisy: report the median of 5
        t0 = time.perf_counter()
        batch = solver.solve_batch(targets, seeds)
        runs.append(time.perf_counter() - t0)
    t_batch = float(np.median(runs))
    ok_batch = np.mean([check(chain, q, t) for q, t in zip(batch.q, targets, strict=True)])
    one = min(count, 4000)
    t0 = time.perf_counter()
    qs = [solver.solve(t, s).q for t, s in zip(targets[:one], seeds[:one], strict=True)]
    t_one = time.perf_counter() - t0
    ok_one = np.mean([check(chain, q, t) for q, t in zip(qs, targets[:one], strict=True)])
    rtb = rtb_solver(chain)
    print("| solver | targets | success % | IK/s | vs kinopt batch |")
    print("|---|---|---|---|---|")
    rate_batch = count / t_batch
    print(
        f"| kinopt IKSolver.solve_batch, defaults ({os.cpu_count()} cores; median of 5 runs, range "
        f"{count / max(runs):,.0f}-{count / min(runs):,.0f}) | {count} | {100 * ok_batch:.2f} | "
        f"{rate_batch:,.0f} | 1.0x |"
    )
    print(
        f"| kinopt IKSolver.solve, one by one | {one} | {100 * ok_one:.2f} | {one / t_one:,.0f} | "
        f"{(one / t_one) / rate_batch:.2f}x |"
    )
    if rtb is not None:
        n_rtb = min(count, 2000)
        t0 = time.perf_counter()
        qs = [rtb(t, s) for t, s in zip(targets[:n_rtb], seeds[:n_rtb], strict=True)]
        t_rtb = time.perf_counter() - t0
        ok_rtb = np.mean([check(chain, q, t) for q, t in zip(qs, targets[:n_rtb], strict=True)])
        print(
            f"| RTB ik_LM (C++), one by one | {n_rtb} | {100 * ok_rtb:.2f} | "
            f"{n_rtb / t_rtb:,.0f} | {(n_rtb / t_rtb) / rate_batch:.2f}x |"
        )


def tracking(chain: kinopt.SerialChain, steps: int = 2000) -> None:
    q0 = np.array([0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8])
    pose0 = chain.fk(q0)
    center = pose0[:3, 3] - np.array([0.1, 0.0, 0.0])
    targets = []
    for p in kinopt.cartesian_path("circle", center, 0.1, steps):
        t = pose0.copy()
        t[:3, 3] = p
        targets.append(t)
    rows = []
    kinopt.Tracker(chain, q0, max_step=0.1).step(targets[1])  # load kernels
    tracker = kinopt.Tracker(chain, q0, max_step=0.1)
    lat, err = [], []
    for t in targets:
        t0 = time.perf_counter()
        res = tracker.step(t)
        lat.append(time.perf_counter() - t0)
        err.append(res.position_error)
    rows.append(("kinopt Tracker (warm start, to 1e-9)", lat, err, tracker.lost))
    # Differential IK: one damped least-squares step toward each new target.
    q = q0.copy()
    lat, err = [], []
    for t in targets:
        t0 = time.perf_counter()
        cur = chain.fk(q)
        e = np.concatenate([t[:3, 3] - cur[:3, 3], _rotvec(t[:3, :3] @ cur[:3, :3].T)])
        jac = chain.jacobian(q)
        q = np.clip(
            q + jac.T @ np.linalg.solve(jac @ jac.T + 1e-6 * np.eye(6), e), chain.lower, chain.upper
        )
        lat.append(time.perf_counter() - t0)
        err.append(float(np.linalg.norm(chain.fk(q)[:3, 3] - t[:3, 3])))
    rows.append(("differential IK (1 DLS step per target)", lat, err, 0))
    mid = 0.5 * (chain.lower + chain.upper)
    cold = kinopt.IKSolver(chain)
    cold.solve(targets[0], mid)  # load kernels
    lat, err, lost = [], [], 0
    for t in targets[::10]:
        t0 = time.perf_counter()
        res = cold.solve(t, mid)
        lat.append(time.perf_counter() - t0)
        err.append(res.position_error)
        lost += not res.success
    rows.append(("cold start (IKSolver from mid-limits, every 10th)", lat, err, lost))
    print("| method | steps | median µs | p99 µs | rate (1/mean) | max position error [m] | lost |")
    print("|---|---|---|---|---|---|---|")
    for name, lat_s, err_s, lost_n in rows:
        us = 1e6 * np.array(lat_s)
        print(
            f"| {name} | {len(us)} | {np.median(us):.1f} | {np.percentile(us, 99):.1f} | "
            f"{1e6 / us.mean():,.0f} Hz | {max(err_s):.1e} | {lost_n} |"
        )


def _rotvec(r: np.ndarray) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    return Rotation.from_matrix(r).as_rotvec()


def dask_scaling(chain: kinopt.SerialChain, count: int) -> None:
    try:
        from kinopt.ik.distributed import local_client, solve_ik_distributed
    except ImportError:
        print("dask not installed")
        return
    rng = np.random.default_rng(1)
    targets = np.array([chain.fk(chain.random_configuration(rng)) for _ in range(count)])
    seeds = np.array([chain.random_configuration(rng) for _ in range(count)])
    # A count budget, not a time budget: the answers then cannot depend on the machine.
    opts = {"restarts": 100, "time_budget": None}
    t0 = time.perf_counter()
    local = kinopt.solve_ik_batch(chain, targets, q0=seeds, **opts)
    t_local = time.perf_counter() - t0
    print("| run | workers | wall s | IK/s | equal to in-process |")
    print("|---|---|---|---|---|")
    print(f"| in-process solve_ik_batch | - | {t_local:.2f} | {count / t_local:,.0f} | - |")
    for workers in (1, 2):
        client = local_client(n_workers=workers, threads_per_worker=2 // workers)
        try:
            solve_ik_distributed(chain, targets[:200], q0=seeds[:200], client=client, **opts)
            t0 = time.perf_counter()
            out = solve_ik_distributed(
                chain, targets, q0=seeds, client=client, chunk_size=2000, **opts
            )
            dt = time.perf_counter() - t0
        finally:
            client.close()
            client.cluster.close()
        rows = int((np.abs(out.q - local.q).max(axis=1) > 0).sum())
        same = "yes" if rows == 0 else f"no: {rows} rows differ"
        print(f"| Dask local cluster | {workers} | {dt:.2f} | {count / dt:,.0f} | {same} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--targets", type=int, default=20_000)
    parser.add_argument("--only", choices=("throughput", "tracking", "dask"), default=None)
    args = parser.parse_args()
    _, base, tip = CHAINS["panda"]
    chain = kinopt.SerialChain.from_urdf(urdf_path("panda"), base_link=base, tip_link=tip)
    print(f"- {platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}\n")
    if args.only in (None, "throughput"):
        print("### Batch throughput, Panda 6-D poses\n")
        throughput(chain, args.targets)
    if args.only in (None, "tracking"):
        print("\n### Tracking a 10 cm circle, Panda\n")
        tracking(chain)
    if args.only in (None, "dask"):
        print("\n### Dask scaling\n")
        dask_scaling(chain, args.targets)


if __name__ == "__main__":
    main()
