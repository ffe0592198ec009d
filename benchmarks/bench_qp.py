"""The dense QP solver (kinopt.optimize.qp, Goldfarb-Idnani, compiled) beside quadprog (the
same dual method in Fortran) and SciPy's SLSQP, on random strictly convex QPs.

    python benchmarks/bench_qp.py          # the table of RESULTS.md

Protocol: per size (n variables, m inequality constraints, feasible by construction: the
constraints hold with slack at a random point), 200 random problems; each solver's median
time per solve on one core (the compiled solver warmed up first), and the largest
difference of its objective from quadprog's, relative to 1 + |f|.
"""

from __future__ import annotations

import os
import platform
import time
from importlib import metadata

import numpy as np
import quadprog
from scipy.optimize import minimize

from kinopt.optimize.qp import QP_OPTIMAL, no_guess, solve_qp

SIZES = [(7, 14), (30, 60), (100, 150), (224, 300)]


def problem(rng: np.random.Generator, n: int, m: int):
    half = rng.normal(size=(n, n))
    g = half @ half.T + 0.1 * np.eye(n)
    a = 3.0 * rng.normal(size=n)
    c = rng.normal(size=(m, n))
    b = c @ rng.normal(size=n) - rng.uniform(0.0, 1.0, m)
    return g, a, c, b


def timed(fun, *args, repeats: int = 3) -> tuple[float, object]:
    """(best of ``repeats`` wall times [s], the result) of fun(*args)."""
    best, out = np.inf, None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fun(*args)
        best = min(best, time.perf_counter() - t0)
    return best, out


def slsqp(g, a, c, b):
    cons = {"type": "ineq", "fun": lambda x: c @ x - b, "jac": lambda x: c}
    return minimize(lambda x: 0.5 * x @ g @ x + a @ x, np.zeros(a.shape[0]),
                    jac=lambda x: g @ x + a, constraints=[cons], method="SLSQP")  # fmt: skip


def main() -> None:
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    rng = np.random.default_rng(11)
    g, a, c, b = problem(rng, 3, 4)
    solve_qp(g, a, c, b, 0, 1e-12, 100, no_guess())  # compile
    print("| n | m | kinopt qp | quadprog | SLSQP | kinopt / quadprog | max rel. objective gap |")
    print("|---|---|---|---|---|---|---|")
    for n, m in SIZES:
        tk, tq, ts, gaps = [], [], [], []
        count = 200 if n < 100 else 40
        for k in range(count):
            g, a, c, b = problem(rng, n, m)
            t, out = timed(solve_qp, g, a, c, b, 0, 1e-12, 10 * (n + m), no_guess())
            assert out[2] == QP_OPTIMAL
            tk.append(t)
            t, ref = timed(quadprog.solve_qp, g, -a, c.T.copy(), b, 0)
            tq.append(t)
            x = out[0]
            f = 0.5 * x @ g @ x + a @ x
            gaps.append(abs(f - ref[1]) / (1.0 + abs(ref[1])))
            if n <= 30 and k < 20:
                ts.append(timed(slsqp, g, a, c, b, repeats=1)[0])
        ref_time = f"{np.median(ts) * 1e6:.0f} us" if ts else "-"
        print(
            f"| {n} | {m} | {np.median(tk) * 1e6:.1f} us | {np.median(tq) * 1e6:.1f} us | "
            f"{ref_time} | {np.median(tk) / np.median(tq):.2f} | {max(gaps):.1e} |"
        )
    print(
        f"\nkinopt, quadprog {metadata.version('quadprog')}, scipy {metadata.version('scipy')}, "
        f"numba {metadata.version('numba')}, Python {platform.python_version()}, "
        f"{platform.machine()}"
    )


if __name__ == "__main__":
    main()
