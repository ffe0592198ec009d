"""``kinopt demo``: replay the seed write-up's whole story and write its figures."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import numpy as np

from kinopt.errors import KinoptError

HELP = "replay the seed's story and write its figures"
DESCRIPTION = """\
Recompute every figure of the seed write-up (IK of the 4-link arm, the convexity
counterexample, the local-minima census, minimum-energy motion planning with and without
joint limits; then, exactly, every solution of a UR5 pose and which one a local solver
reaches from where), print what we found, and write the figures to --out."""


def add_parser(sub: Any) -> None:
    """Register the subcommand."""
    p = sub.add_parser("demo", help=HELP, description=DESCRIPTION)
    p.add_argument(
        "--out", default="kinopt-demo", help="folder for the figures (default kinopt-demo)"
    )
    p.add_argument("--samples", type=int, default=200, help="random starts of the minima census")
    p.add_argument("--plan-restarts", type=int, default=19,
                   help="restarts of the planning search")  # fmt: skip
    p.add_argument(
        "--basin-samples", type=int, default=200, help="random LM starts of the exact census"
    )
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run ``kinopt demo``: the six parts of the story in order, then the figures; returns
    the exit code (1 where a solve the story needs did not succeed)."""
    from kinopt.seed import demo
    from kinopt.warmup import warmup

    out = Path(args.out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise KinoptError(f"--out {args.out!r} cannot be made a folder: {exc.strerror}") from None
    warmup(["analytic-ik", "planar-ik", "motion"])  # (on every core, first run only)
    print("kinopt demo: the seed's story, recomputed\n")
    results = _seed_ik(demo)
    _seed_theta(demo)
    _convexity(demo)
    cen = _census(demo, args.samples)
    plans, limited = _motion(demo, args.plan_restarts)
    ur5, basins = _every_solution(demo, args.basin_samples)
    files = _figures(demo, out, results, cen, plans, limited, ur5, basins)
    print("\nfigures:")
    for f in files:
        print(f"   {f}")
    ok = all(r.success for r in results.values()) and all(p.success for p in plans.values())
    return 0 if ok and limited.success else 1


def _seed_ik(demo: Any) -> dict[str, Any]:
    """1. The seed's IK case by BFGS and LM: their solutions, iterations and errors."""
    print(
        f"1. IK for lengths {list(demo.SEED_LENGTHS)}, target {list(demo.SEED_TARGET)}, "
        f"start q0 = {list(demo.DEMO_Q0)}"
    )
    results = {m: demo.seed_ik(m) for m in ("bfgs", "lm")}
    print(
        f"   {'method':<6} {'solution q [rad]':<44} {'iter':>4} {'nfev':>4} "
        f"{'grad norm':>10} {'pos. error':>10}"
    )
    for m, r in results.items():
        qs = np.array2string(r.q, precision=4, separator=", ")
        print(
            f"   {m:<6} {qs:<44} {r.nit:>4} {r.nfev:>4} {r.grad_norm:>10.2e} "
            f"{r.position_error:>10.2e}"
        )
    return results


def _seed_theta(demo: Any) -> None:
    """2. The seed's printed solution, checked."""
    chk = demo.check_seed_theta()
    print(f"\n2. The seed's printed theta = {list(demo.SEED_THETA)}:")
    print(
        f"   F(theta) = ({chk.tip[0]:.3e}, {chk.tip[1]:.3e}), error {chk.error:.2e} m, "
        f"grad norm {chk.grad_norm:.2e}"
    )
    print(
        f"   -> not a solution to 1e-10, but within rounding of one: the nearest true "
        f"solution is {chk.distance:.1e} rad away"
    )


def _convexity(demo: Any) -> None:
    """3. The seed's non-convexity example and the one it meant."""
    seed_gap, fixed_gap = demo.seed_convexity_gaps()
    print("\n3. Non-convexity, one link l = 1, x = 2 pi, y = 0, alpha = 1/2:")
    print(
        f"   the seed's p = (0, 1): gap {seed_gap:+.3g} (no violation: the seed's d swaps sin "
        "and cos)"
    )
    print(f"   p = (1, 0):            gap {fixed_gap:+.3g} > 0 (the violation the seed meant)")


def _census(demo: Any, samples: int) -> Any:
    """4. The local minima LM reaches from random starts."""
    cen = demo.census(samples)
    print(
        f"\n4. Local-minima census: lengths {list(demo.CENSUS_LENGTHS)}, limits +-3pi/4, "
        f"target {list(demo.CENSUS_TARGET)}, {cen.samples} starts"
    )
    for i in range(len(cen)):
        kind = "global" if cen.is_global[i] else "local"
        print(
            f"   #{i}: q = {np.array2string(cen.q[i], precision=4, separator=', '):<22} "
            f"error {cen.position_error[i]:.4f} m  {cen.count[i]:>4} starts  {kind}"
        )
    return cen


def _motion(demo: Any, restarts: int) -> tuple[dict[str, Any], Any]:
    """5. Minimum-energy motion: both outer loops, the equal-stages theorem, the seed's phi,
    and the plan with limits."""
    print(
        f"\n5. Motion planning: lengths {list(demo.PLAN_LENGTHS)}, start (pi/2, pi/2, pi/2), "
        f"target {list(demo.PLAN_TARGET)}, s = {demo.PLAN_STAGES} stages"
    )
    plans = {m: demo.seed_plan(m) for m in ("auglag", "penalty")}
    single = demo.plan_motion(demo.plan_arm(), demo.PLAN_START, demo.PLAN_TARGET, stages=1)
    for m, p in plans.items():
        v = p.velocities
        spread = float(np.abs(v - v.mean(axis=0)).max() / np.abs(v).max())
        print(
            f"   {m:<8} phi = {np.array2string(v[0], precision=4, separator=', ')}  energy "
            f"{p.energy:.6f}  violation {p.constraint_violation:.1e}  outer {p.nit:>3}  "
            f"inner {p.inner_nit:>4}  stage spread {spread:.1e}"
        )
    diff = float(np.abs(plans["auglag"].velocities - single.velocities[0]).max())
    print(
        f"   all {demo.PLAN_STAGES} stage velocities equal the single-stage solution to "
        f"{diff:.1e} (the seed's equivalence theorem)"
    )
    phi = demo.check_seed_phi(restarts)
    near = np.array2string(phi.nearest, precision=4, separator=", ")
    print(f"   the seed's phi = {list(demo.SEED_PHI)} misses the target by {phi.violation:.4f} m;")
    print(
        f"   the nearest true local minimum is {near} (energy {phi.nearest_energy:.4f}, "
        f"{phi.nearest_distance:.3f} away, reduced curvature {phi.reduced_curvature:.2f} > 0),"
    )
    print(
        f"   but the lowest energy found is {phi.best_energy:.4f}, at "
        f"{np.array2string(phi.best, precision=4, separator=', ')}: "
        f"{phi.nearest_energy / phi.best_energy:.1f}x lower "
        f"({len(phi.distinct_energies)} distinct local minima from {restarts + 1} starts)"
    )
    limited = demo.seed_plan("auglag", limits=True, restarts=restarts)
    print(
        f"   with limits +-3pi/4: {limited.status}, energy {limited.energy:.4f}, "
        f"closest approach to a limit {limited.limit_margin:.1e} rad;\n   {limited.message}"
    )
    return plans, limited


def _every_solution(demo: Any, samples: int) -> tuple[Any, Any]:
    """6. Every solution of a UR5 pose, and which one LM reaches from where."""
    ur5 = demo.ur5_chain()
    basins = demo.exact_census(samples)
    print(
        f"\n6. Every solution at once: a UR5 ({ur5.ik_structure.family}), the pose of "
        f"q = {list(demo.UR5_Q)}"
    )
    print(f"   {len(basins.solutions)} exact solutions by subproblem decomposition; LM (one "
          f"attempt each) from {len(basins.reached)} random starts:")  # fmt: skip
    for i, (q, c) in enumerate(zip(basins.solutions, basins.counts, strict=True)):
        qs = np.array2string(q, precision=3, separator=", ", floatmode="fixed", sign=" ")
        print(f"   #{i}: q = {qs}  {c:>4} starts")
    missed = int((basins.reached < 0).sum())
    print(f"   {missed} starts ended at no solution (a local minimum of the error); every "
          "solution LM found is one of the exact ones")  # fmt: skip
    return ur5, basins


def _figures(demo: Any, out: Path, results: dict[str, Any], cen: Any, plans: dict[str, Any],
             limited: Any, ur5: Any, basins: Any) -> list[Path]:  # fmt: skip
    """The story's figures, written to ``out``; their paths."""
    from kinopt.viz.motion import animate_motion, plot_joint_paths, plot_outer_history
    from kinopt.viz.planar import (
        plot_arm,
        plot_census,
        plot_convergence,
        plot_convexity,
        save_figure,
    )
    from kinopt.viz.spatial import plot_solution_basins

    lims = (-demo.PLAN_LIMIT, demo.PLAN_LIMIT)
    arm = demo.seed_arm()
    return [
        save_figure(
            plot_arm(arm, results["bfgs"].q, target=demo.SEED_TARGET, q0=demo.DEMO_Q0,
                     title="Seed's arm at the BFGS solution"),
            out / "ik_solution.png",
        ),
        save_figure(
            plot_convergence(
                {m: r.history for m, r in results.items()}, title="Seed's IK case: convergence"
            ),
            out / "convergence.png",
        ),
        save_figure(plot_convexity(), out / "convexity.png"),
        save_figure(plot_census(demo.census_arm(), demo.CENSUS_TARGET, cen), out / "census.png"),
        save_figure(
            plot_joint_paths(limited, lims, title="Seed's plan with limits +-3pi/4"),
            out / "plan_joints.png",
        ),
        save_figure(plot_outer_history(plans), out / "plan_outer_loop.png"),
        animate_motion(demo.plan_arm(), limited, demo.PLAN_TARGET, out / "plan_motion.gif"),
        save_figure(plot_solution_basins(ur5, basins), out / "ur5_solutions.png"),
    ]
