"""kinopt's SQP and interior point beside IPOPT (cyipopt), SLSQP and trust-constr on the
Hock-Schittkowski subset of kinopt.optimize.hock_schittkowski.

    python benchmarks/bench_constrained.py

Protocol: every solver gets the same analytic gradients and constraint Jacobians (no
Hessians: kinopt's methods use damped BFGS, IPOPT its limited-memory quasi-Newton, SLSQP
BFGS, trust-constr BFGS), the standard start, tolerance 1e-9 where the solver has one; the
objective error |f - f*| / (1 + |f*|) against the published optimum, the iterations, and the
best of 5 wall times per solve (one core).
"""

from __future__ import annotations

import os
import platform
import time
import warnings
from importlib import metadata

import numpy as np
from scipy.optimize import BFGS, minimize

from kinopt.optimize.hock_schittkowski import HS_PROBLEMS
from kinopt.optimize.ipm import ipm
from kinopt.optimize.sqp import sqp


def scipy_constraints(p, kind: str):
    out = []
    if p.eq is not None:
        out.append({"type": "eq", "fun": p.eq, "jac": p.eq_jac})
    if p.ineq is not None:
        out.append({"type": "ineq", "fun": p.ineq, "jac": p.ineq_jac})
    if kind == "trust-constr":
        from scipy.optimize import NonlinearConstraint

        out = []
        if p.eq is not None:
            out.append(NonlinearConstraint(p.eq, 0.0, 0.0, jac=p.eq_jac, hess=BFGS()))
        if p.ineq is not None:
            out.append(NonlinearConstraint(p.ineq, 0.0, np.inf, jac=p.ineq_jac, hess=BFGS()))
    return out


def bounds(p):
    return [(None if not np.isfinite(lo) else lo, None if not np.isfinite(hi) else hi)
            for lo, hi in zip(p.lower, p.upper, strict=True)]  # fmt: skip


def run(name: str, solver: str, case):
    p = case.make()
    x0 = case.x0.copy()
    if solver == "kinopt sqp":
        res = sqp(p, x0)
        return res.x, res.nit, res.success
    if solver == "kinopt ipm":
        res = ipm(p, x0)
        return res.x, res.nit, res.success
    if solver == "ipopt":
        from cyipopt import minimize_ipopt

        res = minimize_ipopt(
            p.f,
            x0,
            jac=p.grad,
            constraints=scipy_constraints(p, "slsqp"),
            bounds=bounds(p),
            options={"tol": 1e-9, "print_level": 0},
        )
        return res.x, res.nit, bool(res.success)
    x0 = np.clip(x0, p.lower, p.upper)
    if solver == "slsqp":
        res = minimize(
            p.f,
            x0,
            jac=p.grad,
            method="SLSQP",
            bounds=bounds(p),
            constraints=scipy_constraints(p, "slsqp"),
            options={"ftol": 1e-12, "maxiter": 500},
        )
        return res.x, res.nit, bool(res.success)
    res = minimize(
        p.f,
        x0,
        jac=p.grad,
        hess=BFGS(),
        method="trust-constr",
        bounds=bounds(p),
        constraints=scipy_constraints(p, "trust-constr"),
        options={"gtol": 1e-9, "xtol": 1e-12, "maxiter": 3000},
    )
    return res.x, res.nit, bool(res.success)


SOLVERS = ["kinopt sqp", "kinopt ipm", "ipopt", "slsqp", "trust-constr"]


def main() -> None:
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    warnings.simplefilter("ignore")
    print("| problem | " + " | ".join(SOLVERS) + " |")
    print("|---|" + "---|" * len(SOLVERS))
    for name, case in HS_PROBLEMS.items():
        cells = []
        for solver in SOLVERS:
            run(name, solver, case)  # warm (imports, compilation)
            best = np.inf
            for _ in range(5):
                t0 = time.perf_counter()
                x, nit, ok = run(name, solver, case)
                best = min(best, time.perf_counter() - t0)
            p = case.make()
            err = abs(p.f(x) - case.f_star) / (1.0 + abs(case.f_star))
            cells.append(f"{err:.0e}, {nit} it, {best * 1e3:.2f} ms" + ("" if ok else " (failed)"))
        print(f"| {name} | " + " | ".join(cells) + " |")
    print(
        f"\ncyipopt {metadata.version('cyipopt-wheels')}, scipy {metadata.version('scipy')}, "
        f"numpy {metadata.version('numpy')}, Python {platform.python_version()}, "
        f"{platform.machine()}"
    )


if __name__ == "__main__":
    main()
