"""kinopt's SQP and interior point beside IPOPT (cyipopt), SLSQP and trust-constr on the seeded
suite of benchmarks/constrained_suite.py (100 problems: planar IK among circles, Panda IK
among spheres, multi-stage motions up to 500 variables, a Hock-Schittkowski subset), and
kinopt's own augmented Lagrangian + barrier on the motions.

    python benchmarks/bench_constrained.py               # the tables of RESULTS.md
    python benchmarks/bench_constrained.py --family hs   # one family
    python benchmarks/bench_constrained.py --plan-motion-only   # plan_motion's four methods

Protocol: one local solve per problem and solver from the suite's start (trust-constr only up
to 50 variables: beyond, a solve takes 20 s to many minutes), every solver given
the same callbacks (values, gradients, dense Jacobians, and the same Hessian: exact for the
motions and HS, Gauss-Newton + damping for IK, kinopt.ik.constrained: the barrier methods
(kinopt's interior point, IPOPT, trust-constr) get the interior point's damping floor 1e-4,
SQP and SLSQP SQP's 1e-10 -- the same f, c and minimizers, Hessians that differ by
1e-4 I), tolerance 1e-9 where
the solver has one (IPOPT: tol and constr_viol_tol 1e-9, bound_relax_factor 0 so that its
bounds are not relaxed by 1e-8, max_iter 3000, the exact Hessian; SLSQP: ftol 1e-12, 500
iterations; trust-constr: gtol 1e-9, 1000 iterations; kinopt: its defaults, NLPOptions():
tol 1e-9, 500 iterations).
Wall time of the call as a user makes it (the problem object built beforehand; one core).
Checks on the returned point, by this script with the callback: constraint violation
(max |c_E|, max(-c_I), bounds) and the objective against IPOPT's: a match is
|f - f_ipopt| <= 1e-6 max(1, |f_ipopt|) with violation <= 1e-8; a success beyond that is
another local minimum (lower or higher f than IPOPT's: the robot problems are
non-convex). A false success is a solver claiming success at a point with violation > 1e-8.
"""

from __future__ import annotations

import argparse
import os
import platform
import time
import warnings
from importlib import metadata
from typing import Any

import numpy as np
from constrained_suite import load, problem_of
from scipy.optimize import NonlinearConstraint, minimize

import kinopt
from kinopt.optimize.ipm import ipm
from kinopt.optimize.nlp import ConstrainedProblem, NLPOptions
from kinopt.optimize.sqp import sqp

TOL = 1e-9
# trust-constr takes 20 s to many minutes per motion of 100-500 variables: not run beyond this.
TRUST_CONSTR_MAX_N = 50
SOLVERS = ["kinopt sqp", "kinopt ipm", "ipopt", "slsqp", "trust-constr"]
# Who gets the IK problems with the interior point's damping floor (1e-4; the others: SQP's
# 1e-10): the interior points and trust-constr (itself a barrier method), each of which
# solved more and faster with it (IPOPT on the planar IK: 134 median iterations with 1e-10,
# 12 with 1e-4); SLSQP never calls the Hessian.
IPM_FLOOR = ("kinopt ipm", "ipopt", "trust-constr")


class Callbacks:
    """A problem's callback seen from Python, memoized per point (peers ask for f, g, c, J
    separately)."""

    def __init__(self, p: ConstrainedProblem) -> None:
        self.p = p
        self.key: bytes | None = None
        self.vals: tuple[Any, ...] = ()

    def at(self, x: np.ndarray) -> tuple[Any, ...]:
        x = np.ascontiguousarray(x, dtype=np.float64)
        k = x.tobytes()
        if k != self.key:
            self.key, self.vals = k, self.p.derivatives(x)
        return self.vals

    def f(self, x: np.ndarray) -> float:
        return self.at(x)[0]

    def g(self, x: np.ndarray) -> np.ndarray:
        return self.at(x)[1]

    def c(self, x: np.ndarray) -> np.ndarray:
        return self.at(x)[2]

    def jac(self, x: np.ndarray) -> np.ndarray:
        return self.at(x)[3]

    def hess_f(self, x: np.ndarray) -> np.ndarray:
        return self.p.hessian_at(x, np.zeros(self.p.m))

    def hess_c(self, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        """sum v_i grad^2 c_i (the peers' Lagrangian f + sum v c)."""
        return self.hess_f(x) - self.p.hessian_at(x, v)


def _bounds(p: ConstrainedProblem) -> list[tuple[float | None, float | None]]:
    return [(None if not np.isfinite(lo) else lo, None if not np.isfinite(hi) else hi)
            for lo, hi in zip(p.lower, p.upper, strict=True)]  # fmt: skip


class _Ipopt:
    """cyipopt's problem interface over the callbacks (dense Jacobian and Hessian)."""

    def __init__(self, cb: Callbacks) -> None:
        self.cb = cb
        n = cb.p.n
        self.rows, self.cols = np.tril_indices(n)
        self.iterations = 0

    def intermediate(self, alg_mod: int, iter_count: int, *args: Any) -> bool:
        self.iterations = iter_count
        return True

    def objective(self, x: np.ndarray) -> float:
        return self.cb.f(x)

    def gradient(self, x: np.ndarray) -> np.ndarray:
        return self.cb.g(x)

    def constraints(self, x: np.ndarray) -> np.ndarray:
        return self.cb.c(x)

    def jacobian(self, x: np.ndarray) -> np.ndarray:
        return self.cb.jac(x).ravel()

    def hessianstructure(self) -> tuple[np.ndarray, np.ndarray]:
        return self.rows, self.cols

    def hessian(self, x: np.ndarray, lagrange: np.ndarray, obj_factor: float) -> np.ndarray:
        p = self.cb.p
        if obj_factor > 0.0:  # sigma (H_f + sum (lam / sigma) H_c) = sigma h(x, -lam / sigma)
            h = obj_factor * p.hessian_at(x, -lagrange / obj_factor)
        else:
            h = self.cb.hess_c(x, lagrange)
        return h[self.rows, self.cols]


def run(solver: str, p: ConstrainedProblem, x0: np.ndarray) -> tuple[np.ndarray, int, bool, float]:
    """(x, iterations, claimed success, wall time [s])."""
    if solver.startswith("kinopt"):
        fn = sqp if solver == "kinopt sqp" else ipm
        opts = NLPOptions()  # the defaults: tol 1e-9 (= TOL), 500 iterations
        t0 = time.perf_counter()
        res = fn(p, x0, opts)
        dt = time.perf_counter() - t0
        return res.x, res.nit, res.success, dt
    cb = Callbacks(p)
    meq, m = p.meq, p.m
    if solver == "ipopt":
        import cyipopt

        t0 = time.perf_counter()
        lb = np.where(np.isfinite(p.lower), p.lower, -2e19)
        ub = np.where(np.isfinite(p.upper), p.upper, 2e19)
        cl = np.zeros(m)
        cu = np.concatenate([np.zeros(meq), np.full(m - meq, 2e19)])
        obj = _Ipopt(cb)
        nlp = cyipopt.Problem(n=p.n, m=m, problem_obj=obj, lb=lb, ub=ub, cl=cl, cu=cu)
        nlp.add_option("tol", TOL)
        nlp.add_option("constr_viol_tol", TOL)
        nlp.add_option("bound_relax_factor", 0.0)
        nlp.add_option("max_iter", 3000)
        nlp.add_option("print_level", 0)
        nlp.add_option("sb", "yes")
        x, info = nlp.solve(np.clip(x0, p.lower, p.upper))
        dt = time.perf_counter() - t0
        return x, obj.iterations, info["status"] in (0, 1), dt
    x0 = np.clip(x0, p.lower, p.upper)
    if solver == "slsqp":
        cons = []
        if meq:
            cons.append({"type": "eq", "fun": lambda x: cb.c(x)[:meq],
                         "jac": lambda x: cb.jac(x)[:meq]})  # fmt: skip
        if m > meq:
            cons.append({"type": "ineq", "fun": lambda x: cb.c(x)[meq:],
                         "jac": lambda x: cb.jac(x)[meq:]})  # fmt: skip
        t0 = time.perf_counter()
        res = minimize(cb.f, x0, jac=cb.g, method="SLSQP", bounds=_bounds(p), constraints=cons,
                       options={"ftol": 1e-12, "maxiter": 500})  # fmt: skip
        return res.x, int(res.nit), bool(res.success), time.perf_counter() - t0
    tcons = []
    if m:
        lo = np.zeros(m)
        hi = np.concatenate([np.zeros(meq), np.full(m - meq, np.inf)])
        tcons.append(NonlinearConstraint(cb.c, lo, hi, jac=cb.jac, hess=cb.hess_c))
    t0 = time.perf_counter()
    bounded = np.isfinite(np.r_[p.lower, p.upper]).any()
    res = minimize(cb.f, x0, jac=cb.g, hess=cb.hess_f, method="trust-constr",
                   bounds=_bounds(p) if bounded else None, constraints=tcons,
                   options={"gtol": TOL, "xtol": 1e-14, "maxiter": 1000})  # fmt: skip
    return res.x, int(res.nit), bool(res.success), time.perf_counter() - t0


def violation(p: ConstrainedProblem, x: np.ndarray) -> float:
    """max |c_E|, max(-c_I), bound excess at x."""
    _, c = p.values(x)
    v = max(np.abs(c[: p.meq]).max(initial=0.0), (-c[p.meq :]).max(initial=0.0))
    return float(max(v, (p.lower - x).max(initial=0.0), (x - p.upper).max(initial=0.0)))


def motion_methods(entries: list[dict[str, Any]]) -> list[str]:
    """plan_motion's four methods on the suite's motions (same start phi = 0, one start)."""
    from constrained_suite import _motion_arm

    from kinopt.collision import PlanarBodies, Scene

    arm = _motion_arm()
    rows = []
    for method in ("auglag", "penalty", "sqp", "ipm"):
        times, ok, energy = [], 0, []
        for e in entries:
            scene = Scene(e["obstacles"]) if e["obstacles"] else None
            kw: dict[str, Any] = {"scene": scene, "margin": e["margin"]}
            if scene is not None:
                kw["collision"] = PlanarBodies(arm, 0.05)
            t0 = time.perf_counter()
            plan = kinopt.plan_motion(arm, e["q_start"], e["target"], stages=e["stages"],
                                      method=method, restarts=0, **kw)  # fmt: skip
            times.append(time.perf_counter() - t0)
            ok += plan.success
            energy.append(plan.energy if plan.success else np.nan)
        rows.append((method, ok, np.median(times), np.array(energy)))
    ref = rows[0][3]
    out = ["| plan_motion method | success | median time | energy vs auglag (both met) |",
           "|---|---|---|---|"]  # fmt: skip
    for method, ok, med, en in rows:
        both = np.isfinite(en) & np.isfinite(ref)
        rel = (en[both] - ref[both]) / ref[both]
        lower = int((rel < -1e-6).sum())
        higher = int((rel > 1e-6).sum())
        same = int(both.sum()) - lower - higher
        out.append(f"| {method} | {ok}/{len(entries)} | {med * 1e3:.1f} ms | "
                   f"{same} equal, {lower} lower, {higher} higher |")  # fmt: skip
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--family", default=None)
    parser.add_argument("--verbose", action="store_true", help="one line per solve")
    parser.add_argument(
        "--plan-motion-only",
        action="store_true",
        help="only the plan_motion methods' table (the suite's motions)",
    )
    args = parser.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    warnings.simplefilter("ignore")
    entries = [e for e in load() if args.family in (None, e["family"])]
    if args.plan_motion_only:
        print("\n".join(motion_methods([e for e in entries if e["family"] == "motion"])))
        return
    cache: dict[str, Any] = {}
    # results[solver][family] -> list of (time, nit, claimed, violation, f)
    results: dict[str, dict[str, list[tuple[float, int, bool, float, float]]]] = {
        s: {} for s in SOLVERS
    }
    refs: dict[str, list[float]] = {}
    for i, e in enumerate(entries):
        p, x0 = problem_of(e, cache)
        p_ipm = problem_of(e, cache, "ipm")[0] if e["family"].endswith("-ik") else p
        for solver in SOLVERS:
            if solver == "trust-constr" and p.n > TRUST_CONSTR_MAX_N:
                continue  # minutes per solve: not run (the table says so)
            q = p_ipm if solver in IPM_FLOOR else p
            if i == 0 or e["family"] != entries[i - 1]["family"]:
                run(solver, q, x0)  # warm: imports, compilation
            x, nit, claimed, dt = run(solver, q, x0)
            if args.verbose:
                print(i, e["family"], solver, claimed, nit, f"{dt * 1e3:.2f} ms",
                      f"f={float(p.values(x)[0]):.10e}", flush=True)  # fmt: skip
            f, _ = p.values(x)
            results[solver].setdefault(e["family"], []).append(
                (dt, nit, claimed, violation(p, x), float(f))
            )
        refs.setdefault(e["family"], []).append(results["ipopt"][e["family"]][-1][4])
    families = list(results["ipopt"])
    print("| family (problems) | solver | success | matches IPOPT | other minimum (lower, "
          "higher f) | false successes | median iterations | median time | "
          "IPOPT time / this |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|---|")
    for fam in families:
        ip = results["ipopt"][fam]
        ip_ok = np.array([r[2] and r[3] <= 1e-8 for r in ip])
        f_ref = np.array(refs[fam])
        t_ref = np.array([r[0] for r in ip])
        for solver in SOLVERS:
            rows = results[solver][fam]
            if not rows:
                continue
            k = len(rows)  # trust-constr skips the largest motions, the family's last ones
            t = np.array([r[0] for r in rows])
            claimed = np.array([r[2] for r in rows])
            viol = np.array([r[3] for r in rows])
            fval = np.array([r[4] for r in rows])
            good = claimed & (viol <= 1e-8)
            ref_f, ref_ok = f_ref[:k], ip_ok[:k]
            gap = (fval - ref_f) / np.maximum(1, np.abs(ref_f))
            match = good & ref_ok & (np.abs(gap) <= 1e-6)
            lower = int((good & ref_ok & (gap < -1e-6)).sum())
            higher = int((good & ref_ok & (gap > 1e-6)).sum())
            false = int((claimed & (viol > 1e-8)).sum())
            ratio = np.median(t_ref[:k]) / np.median(t)
            print(f"| {fam} ({k}) | {solver} | {int(good.sum())} | "
                  f"{int(match.sum())}/{int(ref_ok.sum())} | {lower}, {higher} | {false} | "
                  f"{np.median([r[1] for r in rows]):.0f} | {np.median(t) * 1e3:.3g} ms | "
                  f"{ratio:.3g}x |")  # fmt: skip
    robot = [f for f in families if f != "hs"]
    if robot:
        print("\nAll robot problems (planar-ik, panda-ik, motion):")
        t_ip = np.concatenate([[r[0] for r in results["ipopt"][f]] for f in robot])
        for solver in SOLVERS:
            t = np.concatenate([[r[0] for r in results[solver][f]] for f in robot])
            if t.shape != t_ip.shape:
                continue  # trust-constr: not run on the largest motions
            print(f"- {solver}: median {np.median(t) * 1e3:.3g} ms, IPOPT / this "
                  f"{np.median(t_ip) / np.median(t):.3g}x (median of per-problem ratios "
                  f"{np.median(t_ip / t):.3g}x)")  # fmt: skip
    if "motion" in families:
        print()
        print("\n".join(motion_methods([e for e in entries if e["family"] == "motion"])))
    print(
        f"\nkinopt {kinopt.__version__}, cyipopt {metadata.version('cyipopt-wheels')}, "
        f"scipy {metadata.version('scipy')}, numpy {metadata.version('numpy')}, "
        f"numba {metadata.version('numba')}, Python {platform.python_version()}, "
        f"{platform.machine()}, {os.cpu_count()} cores (one used)"
    )


if __name__ == "__main__":
    main()
