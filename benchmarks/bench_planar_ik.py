"""Planar IK, side by side: kinopt (BFGS, LM) vs SciPy BFGS vs Robotics Toolbox's C++ ik_LM.

Every solver gets the same targets (FK of seeded random configurations, so all reachable), the
same starts, and one attempt each (no restarts: kinopt's IKSolver with restarts=0, RTB's
slimit=1). Success means position error <= 1e-9 m, checked here on the returned q with
kinopt's own FK.
Times are per solve, each call timed alone, Python call included; we report the median.

    python benchmarks/bench_planar_ik.py [--targets 200] [--sizes 2,4,8,16,32,64]

The [bench] extra installs the peers (roboticstoolbox-python); a missing peer is skipped.
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time
from collections.abc import Callable
from typing import Any

import numpy as np
import scipy
from scipy.optimize import minimize

import kinopt
from kinopt.seed.demo import DEMO_Q0, SEED_LENGTHS, SEED_TARGET

TOL = 1e-9


def scipy_problem(lengths: np.ndarray, target: np.ndarray) -> tuple[Callable, Callable]:
    """d and its analytic gradient in NumPy (the seed's formulas, vectorized)."""

    def fun(q: np.ndarray) -> float:
        phi = np.cumsum(q)
        r = np.array([lengths @ np.cos(phi), lengths @ np.sin(phi)]) - target
        return 0.5 * float(r @ r)

    def jac(q: np.ndarray) -> np.ndarray:
        phi = np.cumsum(q)
        vx, vy = lengths * np.cos(phi), lengths * np.sin(phi)
        sx, sy = np.cumsum(vx[::-1])[::-1], np.cumsum(vy[::-1])[::-1]
        r = np.array([sx[0], sy[0]]) - target
        return -sy * r[0] + sx * r[1]

    return fun, jac


def rtb_solver(lengths: np.ndarray) -> Callable[[np.ndarray, np.ndarray], np.ndarray] | None:
    try:
        import roboticstoolbox as rtb
        import spatialmath as sm
    except ImportError:
        return None
    ets = rtb.ETS()
    for ell in lengths:
        ets = ets * rtb.ET.Rz() * rtb.ET.tx(float(ell))
    mask = np.array([1.0, 1.0, 0.0, 0.0, 0.0, 0.0])

    def solve(target: np.ndarray, q0: np.ndarray) -> np.ndarray:
        pose = sm.SE3(float(target[0]), float(target[1]), 0.0)
        # E = 1/2 e'e < 5e-19 is exactly position error < 1e-9 m, the success test used here.
        sol = ets.ik_LM(pose, q0=q0, ilimit=200, slimit=1, tol=5e-19, mask=mask, joint_limits=False)
        return np.asarray(sol.q, dtype=float)

    return solve


def timed(fn: Callable[[], Any]) -> tuple[float, Any]:
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def run_case(lengths: np.ndarray, targets: np.ndarray, starts: np.ndarray) -> dict[str, dict]:
    arm = kinopt.PlanarArm(lengths)
    # One attempt each (no restarts, no time budget), through the reusable solver.
    bfgs = kinopt.IKSolver(arm, method="bfgs", restarts=0, time_budget=None)
    lm = kinopt.IKSolver(arm, method="lm", restarts=0, time_budget=None)
    n = lengths.shape[0]
    rtb = rtb_solver(lengths)
    solvers: dict[str, Callable[[np.ndarray, np.ndarray], np.ndarray]] = {
        "kinopt bfgs": lambda p, q0: bfgs.solve(p, q0).q,
        "kinopt lm": lambda p, q0: lm.solve(p, q0).q,
    }

    def scipy_bfgs(p: np.ndarray, q0: np.ndarray) -> np.ndarray:
        fun, jac = scipy_problem(lengths, p)
        return minimize(
            fun, q0, jac=jac, method="BFGS", options={"gtol": 1e-10, "maxiter": 200 * n}
        ).x

    solvers["scipy BFGS"] = scipy_bfgs
    if rtb is not None:
        solvers["rtb ik_LM (C++)"] = rtb
    out: dict[str, dict] = {}
    for name, solve in solvers.items():
        solve(targets[0], starts[0])  # warm up (compilation, caches)
        times, ok = [], 0
        for p, q0 in zip(targets, starts, strict=True):
            dt, q = timed(lambda p=p, q0=q0, solve=solve: solve(p, q0))
            times.append(dt)
            ok += bool(np.linalg.norm(arm.fk(q) - p) <= TOL)
        out[name] = {"median_us": 1e6 * statistics.median(times), "success": ok / len(targets)}
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--targets", type=int, default=200)
    parser.add_argument("--sizes", default="2,4,8,16,32,64")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    cases = []
    seed_l = np.array(SEED_LENGTHS)
    cases.append(
        (
            "seed arm, p = 0",
            seed_l,
            np.tile(SEED_TARGET, (args.targets, 1)),
            np.tile(DEMO_Q0, (args.targets, 1)),
        )
    )
    for n in (int(s) for s in args.sizes.split(",")):
        lengths = rng.uniform(0.2, 1.0, n)
        arm = kinopt.PlanarArm(lengths)
        targets = np.array([arm.fk(rng.uniform(-np.pi, np.pi, n)) for _ in range(args.targets)])
        starts = rng.uniform(-np.pi, np.pi, (args.targets, n))
        cases.append((f"n = {n}, random", lengths, targets, starts))
    versions = [
        f"kinopt {kinopt.__version__}",
        f"numpy {np.__version__}",
        f"scipy {scipy.__version__}",
    ]
    try:
        import numba
        import roboticstoolbox

        versions += [
            f"numba {numba.__version__}",
            f"roboticstoolbox-python {roboticstoolbox.__version__}",
        ]
    except ImportError:
        pass
    print(f"# Planar IK benchmark ({args.targets} targets per case, one attempt each)\n")
    print(
        f"- machine: {platform.machine()}, {platform.processor() or 'cpu'}, "
        f"Python {platform.python_version()}; " + ", ".join(versions)
    )
    print(f"- success: position error <= {TOL:g} m on the returned q\n")
    header = None
    for label, lengths, targets, starts in cases:
        res = run_case(lengths, targets, starts)
        names = list(res)
        if header is None:
            header = names
            cols = " | ".join(f"{n} median µs (success)" for n in names)
            print(f"| case | {cols} | SciPy / kinopt bfgs | RTB / kinopt lm |")
            print("|---" * (len(names) + 3) + "|")
        cells = " | ".join(
            f"{res[n]['median_us']:.1f} ({100 * res[n]['success']:.0f}%)" for n in names
        )
        sci = res["scipy BFGS"]["median_us"] / res["kinopt bfgs"]["median_us"]
        rtb = (
            res["rtb ik_LM (C++)"]["median_us"] / res["kinopt lm"]["median_us"]
            if "rtb ik_LM (C++)" in res
            else float("nan")
        )
        print(f"| {label} | {cells} | {sci:.0f}x | {rtb:.1f}x |")


if __name__ == "__main__":
    main()
