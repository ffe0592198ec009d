"""Motion planning, side by side: kinopt (augmented Lagrangian, quadratic penalty) vs SciPy
SLSQP and trust-constr on the same problems, the same starts (phi = 0) and the same tolerance.
kinopt also runs with its default search (phi = 0, then straight lines to IK solutions and
random ones, the lowest-energy plan returned).

    python benchmarks/bench_motion.py [--instances 30]

Cases: the seed's (lengths (3,2,2), start pi/2, target (2,1)) with s = 1 and s = 20, without
and with the +-3pi/4 limits, then random reachable instances (n = 3..6, s = 5, limits).
Reported: median time per plan, success (violation <= 1e-10 m and limits respected, checked
here), median final violation, outer/inner iterations, and the largest condition number of
the inner problems' Hessians (estimated by finite differences; kinopt only, s = 1 cases).
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time
import warnings

import numpy as np
import scipy
from scipy.optimize import LinearConstraint, NonlinearConstraint, minimize

import kinopt
from kinopt.planning.motion_problem import build_motion

LIM = 3 * np.pi / 4
TOL = 1e-10


def scipy_plan(problem, method: str) -> np.ndarray:
    """Same problem for SciPy: energy, equality F(psi_s) = q, linear limits on every psi_k."""
    arm, s, n = problem.arm, problem.stages, problem.arm.n

    def energy(x):
        return 0.5 / s * float(x @ x)

    def energy_grad(x):
        return x / s

    def con(x):
        return problem.constraint(x)

    def con_jac(x):
        jac = arm.jacobian(problem.path(x)[-1]) / s
        return np.tile(jac, (1, s))

    x0 = np.zeros(s * n)
    # psi_k - theta = (1/s) A_k x with A_k summing the first k stages.
    a = np.kron(np.tril(np.ones((s, s))), np.eye(n)) / s
    theta = np.tile(problem.q_start, s)
    constraints: list = []
    if method == "SLSQP":
        constraints.append({"type": "eq", "fun": con, "jac": con_jac})
        if problem.has_limits:
            constraints.append(
                {"type": "ineq", "fun": lambda x: a @ x + theta + LIM, "jac": lambda x: a}
            )
            constraints.append(
                {"type": "ineq", "fun": lambda x: LIM - a @ x - theta, "jac": lambda x: -a}
            )
        res = minimize(
            energy,
            x0,
            jac=energy_grad,
            method="SLSQP",
            constraints=constraints,
            options={"ftol": 1e-14, "maxiter": 500},
        )
    else:
        constraints.append(NonlinearConstraint(con, 0.0, 0.0, jac=con_jac))
        if problem.has_limits:
            constraints.append(LinearConstraint(a, -LIM - theta, LIM - theta))
        res = minimize(
            energy,
            x0,
            jac=energy_grad,
            hess=lambda x: np.eye(s * n) / s,
            method="trust-constr",
            constraints=constraints,
            options={"gtol": 1e-12, "xtol": 1e-14, "maxiter": 3000},
        )
    return res.x


def inner_condition(problem, plan) -> float:
    """Largest cond(Hessian of the merit) over the outer iterations (finite differences)."""
    worst = 0.0
    h = plan.history  # (the penalty weight mu as parameter, the barrier's beta as complementarity)
    for x, mu, beta in zip(h.x, h.parameter, h.complementarity, strict=True):
        lam = np.zeros(2) if plan.method == "penalty" else plan.multipliers
        h = 1e-6
        cols = [
            (
                problem.merit_gradient(x + h * e, mu, lam, beta)
                - problem.merit_gradient(x - h * e, mu, lam, beta)
            )
            / (2 * h)
            for e in np.eye(x.shape[0])
        ]
        hess = np.column_stack(cols)
        worst = max(worst, float(np.linalg.cond(0.5 * (hess + hess.T))))
    return worst


def cases(rng: np.random.Generator, count: int):
    seed = ([3.0, 2.0, 2.0], [np.pi / 2] * 3, [2.0, 1.0])
    for s in (1, 20):
        yield f"seed, s = {s}", [(*seed, s, False)]
        yield f"seed, s = {s}, limits", [(*seed, s, True)]
    rand = []
    for _ in range(count):
        n = int(rng.integers(3, 7))
        lengths = rng.uniform(0.3, 1.5, n)
        goal = rng.uniform(-LIM, LIM, n)
        rand.append(
            (
                lengths.tolist(),
                rng.uniform(-0.9 * LIM, 0.9 * LIM, n).tolist(),
                kinopt.PlanarArm(lengths).fk(goal).tolist(),
                5,
                True,
            )
        )
    yield f"random n = 3..6, s = 5, limits ({count})", rand


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instances", type=int, default=30)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    warnings.simplefilter("ignore")
    for m in ("auglag", "penalty"):  # compile the kernels before any timing
        kinopt.plan_motion(
            kinopt.PlanarArm([1, 1]), [0.1, 0.2], [1.0, 1.0], method=m, limits=(-LIM, LIM)
        )
    print(
        f"- machine: {platform.machine()}, Python {platform.python_version()}; kinopt "
        f"{kinopt.__version__}, numpy {np.__version__}, scipy {scipy.__version__}\n"
    )
    print(
        "| case | solver | median ms | success | median violation [m] | outer / inner it. "
        "| max inner cond. | time / kinopt auglag |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for label, group in cases(rng, args.instances):
        rows = {}
        for solver in (
            "kinopt auglag",
            "kinopt penalty",
            "kinopt auglag, default search",
            "scipy SLSQP",
            "scipy trust-constr",
        ):
            times, ok, viols, its, conds = [], 0, [], [], []
            for lengths, start, target, s, limited in group:
                arm = kinopt.PlanarArm(lengths)
                limits = (-LIM, LIM) if limited else None
                problem = build_motion(arm, start, target, stages=s, limits=limits)
                t0 = time.perf_counter()
                if solver.startswith("kinopt"):
                    # From phi = 0 like the peers (restarts=0), and with the default search.
                    plan = kinopt.plan_motion(
                        arm,
                        start,
                        target,
                        stages=s,
                        limits=limits,
                        method=solver.split()[1].rstrip(","),  # type: ignore[arg-type]
                        restarts=None if "search" in solver else 0,
                    )
                    x = plan.velocities.reshape(-1)
                    its.append(f"{plan.nit} / {plan.inner_nit}")
                    if s == 1:
                        conds.append(inner_condition(problem, plan))
                else:
                    x = scipy_plan(problem, solver.split()[1])
                times.append(time.perf_counter() - t0)
                viol = float(np.linalg.norm(problem.constraint(x)))
                path = problem.path(x)[1:]
                inside = not limited or bool((np.abs(path) <= LIM + 1e-12).all())
                ok += viol <= TOL and inside
                viols.append(viol)
            med = 1e3 * statistics.median(times)
            rows[solver] = med
            it = its[0] if len(its) == 1 else ("-" if not its else "varies")
            cond = f"{max(conds):.1e}" if conds else "-"
            print(
                f"| {label} | {solver} | {med:.2f} | {ok}/{len(group)} | "
                f"{statistics.median(viols):.1e} | {it} | {cond} | "
                f"{med / rows['kinopt auglag']:.1f}x |"
            )


if __name__ == "__main__":
    main()
