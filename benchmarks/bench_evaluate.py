"""The cost of one evaluation of the constrained IK callbacks on the suite of
benchmarks/constrained_suite.py (what an SQP / IPM iteration pays besides its QP or Newton
system), and of the NumPy clearance re-check of a planar arm.

    python benchmarks/bench_evaluate.py

Protocol: every Panda and planar IK problem of the suite at its start; the compiled callback
called 2000 times in a compiled loop (values only, order 0, and with the Gauss-Newton
Hessian, order 2); ``PlanarBodies.clearances`` 200 times from Python. Medians over the
problems; one core.
"""

from __future__ import annotations

import os
import platform
import time
from importlib import metadata
from typing import Any

import numpy as np
from constrained_suite import load, problem_of
from numba import njit

import kinopt
from kinopt.collision import PlanarBodies, Scene

CALLS = 2000


def _loop_of(evaluate: Any) -> Any:
    @njit
    def loop(x: Any, lam: Any, data: Any, order: int, g: Any, h: Any, c: Any, jac: Any,
             k: int) -> float:  # fmt: skip
        total = 0.0
        for _ in range(k):
            total += evaluate(x, lam, data, order, g, h, c, jac)
        return total

    return loop


def evaluation_us(family: str) -> dict[int, float]:
    """Median time [us] of one callback evaluation per order over the family's problems."""
    cache: dict[str, Any] = {}
    times: dict[int, list[float]] = {0: [], 2: []}
    loop = None
    for entry in (e for e in load() if e["family"] == family):
        p, x0 = problem_of(entry, cache)
        loop = loop or _loop_of(p.evaluate)
        n, m = p.n, p.m
        g, h, c, jac = np.empty(n), np.empty((n, n)), np.empty(m), np.empty((m, n))
        for order in times:
            loop(x0, np.zeros(m), p.data, order, g, h, c, jac, 1)  # compile
            t0 = time.perf_counter()
            loop(x0, np.zeros(m), p.data, order, g, h, c, jac, CALLS)
            times[order].append((time.perf_counter() - t0) / CALLS * 1e6)
    return {order: float(np.median(t)) for order, t in times.items()}


def clearances_us() -> float:
    """Median time [us] of PlanarBodies.clearances on the planar family's starts."""
    arm = kinopt.PlanarArm([0.5] * 8, lower=-2.6, upper=2.6)
    bodies = PlanarBodies(arm, 0.05)
    out = []
    for entry in (e for e in load() if e["family"] == "planar-ik"):
        scene = Scene(entry["obstacles"])
        q = np.array(entry["x0"])
        t0 = time.perf_counter()
        for _ in range(200):
            bodies.clearances(q, scene)
        out.append((time.perf_counter() - t0) / 200 * 1e6)
    return float(np.median(out))


def main() -> None:
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    print("| callback | values (order 0) | with the Hessian (order 2) |")
    print("|---|---|---|")
    for family in ("panda-ik", "planar-ik"):
        t = evaluation_us(family)
        print(f"| {family} | {t[0]:.2f} us | {t[2]:.2f} us |")
    print(f"\nPlanarBodies.clearances (8 links, 3 circles, 21 pairs): {clearances_us():.0f} us")
    print(f"\nkinopt {kinopt.__version__}, numpy {metadata.version('numpy')}, numba "
          f"{metadata.version('numba')}, Python {platform.python_version()}, "
          f"{platform.machine()}, one core")  # fmt: skip


if __name__ == "__main__":
    main()
