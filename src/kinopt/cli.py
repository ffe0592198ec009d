"""Command line: ``kinopt ik``, ``kinopt plan`` and ``kinopt demo``. The only module that prints.

Exit codes: 0 success, 1 a solve that ran but did not succeed, 2 bad input.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from kinopt.errors import KinoptError
from kinopt.ik import IKResult, solve_ik
from kinopt.models.planar import PlanarArm
from kinopt.models.serial import SerialChain
from kinopt.motion import MotionPlan, plan_motion
from kinopt.pose import pose

_NUMBER = re.compile(
    r"^\s*(?P<sign>[+-])?\s*(?P<coef>\d+(?:\.\d*)?(?:[eE][+-]?\d+)?|\.\d+)?\s*\*?\s*"
    r"(?P<pi>pi)?\s*(?:/\s*(?P<den>\d+(?:\.\d*)?))?\s*$"
)


def parse_number(text: str) -> float:
    """Parse '0.5', '-2', 'pi', 'pi/2', '-3pi/4', '3*pi/4', '1e-3' into a float.

    Raises KinoptError for anything else (no eval is ever done).
    """
    m = _NUMBER.match(text)
    if m is None or (m["coef"] is None and m["pi"] is None):
        raise KinoptError(f"not a number or pi expression: {text!r} (try 1.5, pi/2, -3pi/4)")
    value = float(m["coef"]) if m["coef"] is not None else 1.0
    if m["pi"]:
        value *= math.pi
    if m["den"] is not None:
        den = float(m["den"])
        if den == 0.0:
            raise KinoptError(f"division by zero in {text!r}")
        value /= den
    return -value if m["sign"] == "-" else value


def parse_list(text: str, name: str, size: int | None = None) -> list[float]:
    """Parse a comma-separated list of numbers / pi expressions, naming the option on error."""
    try:
        values = [parse_number(part) for part in text.split(",")]
    except KinoptError as exc:
        raise KinoptError(f"{name}: {exc}") from None
    if size is not None and len(values) != size:
        raise KinoptError(
            f"{name} needs {size} comma-separated values, got {len(values)}: {text!r}"
        )
    return values


def result_to_dict(res: IKResult) -> dict[str, Any]:
    """JSON-ready view of an IK result (history included)."""
    h = res.history
    return {
        "success": res.success,
        "status": res.status.name.lower(),
        "message": res.message,
        "q": res.q.tolist(),
        "position_error": res.position_error,
        "rotation_error": res.rotation_error,
        "f": res.f,
        "grad_norm": res.grad_norm,
        "nit": res.nit,
        "nfev": res.nfev,
        "attempts": res.attempts,
        "method": res.method,
        "history": {
            "f": h.f.tolist(),
            "grad_norm": h.grad_norm.tolist(),
            "step": h.step.tolist(),
        },
    }


def _cmd_ik(args: argparse.Namespace) -> int:
    if args.urdf:
        return _cmd_ik_urdf(args)
    if not (args.lengths and args.target):
        raise KinoptError(
            "kinopt ik needs --lengths and --target (planar) or --urdf, --base, "
            "--tip and --position (URDF)"
        )
    lengths = parse_list(args.lengths, "--lengths")
    lower = parse_list(args.lower, "--lower") if args.lower else None
    upper = parse_list(args.upper, "--upper") if args.upper else None
    arm = PlanarArm(
        lengths,
        lower=lower[0] if lower is not None and len(lower) == 1 else lower,
        upper=upper[0] if upper is not None and len(upper) == 1 else upper,
    )
    target = parse_list(args.target, "--target", 2)
    q0 = parse_list(args.q0, "--q0", arm.n) if args.q0 else None
    res = solve_ik(
        arm, target, q0=q0, method=args.method, tol=args.tol, restarts=args.restarts, seed=args.seed
    )
    _print_ik(res, args.json)
    if args.plot:
        from kinopt.viz.planar import plot_arm, save_figure

        save_figure(plot_arm(arm, res.q, target=target, q0=q0), args.plot)
    return 0 if res.success else 1


def _cmd_ik_urdf(args: argparse.Namespace) -> int:
    if not (args.base and args.tip and args.position):
        raise KinoptError("--urdf needs --base LINK, --tip LINK and --position x,y,z")
    chain = SerialChain.from_urdf(args.urdf, base_link=args.base, tip_link=args.tip)
    position = parse_list(args.position, "--position", 3)
    if args.wxyz:
        target: Any = pose(position, wxyz=parse_list(args.wxyz, "--wxyz", 4))
        orientation: str | None = "full"
    else:
        target, orientation = position, None
    q0 = parse_list(args.q0, "--q0", chain.n) if args.q0 else None
    res = solve_ik(
        chain,
        target,
        q0=q0,
        method=args.method,
        orientation=orientation,  # type: ignore[arg-type]
        tol=args.tol,
        restarts=args.restarts,
        seed=args.seed,
    )
    _print_ik(res, args.json, chain.joint_names)
    if args.plot:
        from kinopt.viz.planar import save_figure
        from kinopt.viz.spatial import plot_chain

        save_figure(plot_chain(chain, res.q, target=target), args.plot)
    return 0 if res.success else 1


def _print_ik(res: IKResult, as_json: bool, names: tuple[str, ...] | None = None) -> None:
    if as_json:
        out = result_to_dict(res)
        if names is not None:
            out["joint_names"] = list(names)
        print(json.dumps(out, indent=2))
        return
    print(f"status          {res.status.name.lower()}: {res.message}")
    print(f"q               {np.array2string(res.q, precision=6, separator=', ')}")
    print(f"position error  {res.position_error:.3e} m")
    print(f"rotation error  {res.rotation_error:.3e} rad")
    print(f"gradient norm   {res.grad_norm:.3e}")
    print(f"iterations      {res.nit} ({res.nfev} evaluations, {res.attempts} attempt(s))")


def _cmd_demo(args: argparse.Namespace) -> int:
    from kinopt import demo
    from kinopt.viz.motion import animate_motion, plot_joint_paths, plot_outer_history
    from kinopt.viz.planar import (
        plot_arm,
        plot_census,
        plot_convergence,
        plot_convexity,
        save_figure,
    )

    out = Path(args.out)
    arm = demo.seed_arm()
    print("kinopt demo: the seed's story, recomputed\n")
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
    seed_gap, fixed_gap = demo.seed_convexity_gaps()
    print("\n3. Non-convexity, one link l = 1, x = 2 pi, y = 0, alpha = 1/2:")
    print(
        f"   the seed's p = (0, 1): gap {seed_gap:+.3g} (no violation: the seed's d swaps sin "
        "and cos)"
    )
    print(f"   p = (1, 0):            gap {fixed_gap:+.3g} > 0 (the violation the seed meant)")
    cen = demo.census(args.starts)
    print(
        f"\n4. Local-minima census: lengths {list(demo.CENSUS_LENGTHS)}, limits +-3pi/4, "
        f"target {list(demo.CENSUS_TARGET)}, {cen.starts} starts"
    )
    for i in range(len(cen)):
        kind = "global" if cen.is_global[i] else "local"
        print(
            f"   #{i}: q = {np.array2string(cen.q[i], precision=4, separator=', '):<22} "
            f"error {cen.position_error[i]:.4f} m  {cen.count[i]:>4} starts  {kind}"
        )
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
    phi = demo.check_seed_phi(args.plan_starts)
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
        f"({len(phi.distinct_energies)} distinct local minima from {args.plan_starts} starts)"
    )
    limited = demo.seed_plan("auglag", limits=True, starts=args.plan_starts)
    print(
        f"   with limits +-3pi/4: {limited.status.name.lower()}, energy {limited.energy:.4f}, "
        f"closest approach to a limit {limited.limit_margin:.1e} rad;\n   {limited.message}"
    )
    lims = (-demo.PLAN_LIMIT, demo.PLAN_LIMIT)
    files = [
        save_figure(
            plot_arm(
                arm,
                results["bfgs"].q,
                target=demo.SEED_TARGET,
                q0=demo.DEMO_Q0,
                title="Seed's arm at the BFGS solution",
            ),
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
    ]
    print("\nfigures:")
    for f in files:
        print(f"   {f}")
    ok = all(r.success for r in results.values()) and all(p.success for p in plans.values())
    return 0 if ok and limited.success else 1


def plan_to_dict(plan: MotionPlan) -> dict[str, Any]:
    """JSON-ready view of a motion plan (outer history included)."""
    h = plan.history
    return {
        "success": plan.success,
        "status": plan.status.name.lower(),
        "message": plan.message,
        "velocities": plan.velocities.tolist(),
        "path": plan.path.tolist(),
        "energy": plan.energy,
        "constraint_violation": plan.constraint_violation,
        "limit_margin": plan.limit_margin if np.isfinite(plan.limit_margin) else None,
        "outer_iterations": plan.nit,
        "inner_iterations": plan.inner_nit,
        "method": plan.method,
        "start_energies": [e if np.isfinite(e) else None for e in plan.start_energies],
        "chosen_start": plan.chosen_start,
        "history": {
            "mu": h.mu.tolist(),
            "beta": h.beta.tolist(),
            "violation": h.violation.tolist(),
            "inner_nit": h.inner_nit.tolist(),
        },
    }


def _cmd_plan(args: argparse.Namespace) -> int:
    arm = PlanarArm(parse_list(args.lengths, "--lengths"))
    start = parse_list(args.start, "--start", arm.n)
    target = parse_list(args.target, "--target", 2)
    limits = None
    if args.limits:
        lo, hi = parse_list(args.limits, "--limits", 2)
        limits = (lo, hi)
    plan = plan_motion(
        arm,
        start,
        target,
        stages=args.stages,
        limits=limits,
        method=args.method,
        starts=args.starts,
        seed=args.seed,
    )
    if args.json:
        print(json.dumps(plan_to_dict(plan), indent=2))
    else:
        print(f"status          {plan.status.name.lower()}: {plan.message}")
        print(f"velocity (1st)  {np.array2string(plan.velocities[0], precision=6, separator=', ')}")
        print(f"final q [rad]   {np.array2string(plan.path[-1], precision=6, separator=', ')}")
        print(f"energy          {plan.energy:.6g}")
        print(f"violation       {plan.constraint_violation:.3e} m")
        print(f"iterations      {plan.nit} outer, {plan.inner_nit} inner")
    if args.plot:
        from kinopt.viz.motion import plot_joint_paths
        from kinopt.viz.planar import save_figure

        save_figure(plot_joint_paths(plan, limits), args.plot)
    if args.animate:
        from kinopt.viz.motion import animate_motion

        animate_motion(arm, plan, target, args.animate)
    return 0 if plan.success else 1


def _model_from_args(args: argparse.Namespace) -> PlanarArm | SerialChain:
    if args.urdf:
        if not (args.base and args.tip):
            raise KinoptError("--urdf needs --base LINK and --tip LINK")
        return SerialChain.from_urdf(args.urdf, base_link=args.base, tip_link=args.tip)
    if not args.lengths:
        raise KinoptError("give --lengths (planar arm) or --urdf, --base, --tip (spatial chain)")
    return PlanarArm(parse_list(args.lengths, "--lengths"))


def _axis_arg(text: str, name: str) -> tuple[float, float, int]:
    lo, hi, count = parse_list(text, name, 3)
    if count != int(count) or count < 1:
        raise KinoptError(f"{name}: the third value is a count >= 1, got {count}")
    return lo, hi, int(count)


def _cmd_reach(args: argparse.Namespace) -> int:
    from kinopt.reach import reachability_map

    model = _model_from_args(args)
    r = model.reach if isinstance(model, PlanarArm) else 1.0
    x = _axis_arg(args.x, "--x") if args.x else (-1.1 * r, 1.1 * r, args.grid)
    y = _axis_arg(args.y, "--y") if args.y else (-1.1 * r, 1.1 * r, args.grid)
    z: Any = None
    if isinstance(model, SerialChain):
        z = _axis_arg(args.z, "--z") if args.z and "," in args.z else parse_number(args.z or "0.3")
    m = reachability_map(model, x=x, y=y, z=z, restarts=args.restarts)
    print(f"{100 * m.reachable_fraction:.2f}% of {m.success.size} cells reached")
    if args.out:
        m.save(args.out)
        print(f"map written to {args.out}")
    if args.plot:
        from kinopt.viz.maps import plot_reach_map
        from kinopt.viz.planar import save_figure

        save_figure(plot_reach_map(m, args.quantity), args.plot)
    return 0


def _load_targets(path: str) -> np.ndarray:
    p = Path(path)
    if not p.is_file():
        raise KinoptError(f"--targets file not found: {path}")
    try:
        if p.suffix == ".npy":
            return np.asarray(np.load(p, allow_pickle=False), dtype=float)
        if p.suffix == ".npz":
            with np.load(p, allow_pickle=False) as data:
                return np.asarray(data["targets"], dtype=float)
        if p.suffix == ".csv":
            return np.loadtxt(p, delimiter=",", ndmin=2)
    except (ValueError, KeyError, OSError) as exc:
        raise KinoptError(f"could not read --targets {path}: {exc}") from exc
    raise KinoptError(f"--targets must be .npy, .npz (array 'targets') or .csv, got {path}")


def _cmd_batch(args: argparse.Namespace) -> int:
    from kinopt.batch import solve_ik_batch

    model = _model_from_args(args)
    targets = _load_targets(args.targets)
    orientation = None
    if isinstance(model, SerialChain) and targets.ndim == 2 and targets.shape[1] == 16:
        targets = targets.reshape(-1, 4, 4)  # CSV rows of row-major 4x4 poses
    if isinstance(model, SerialChain) and targets.ndim == 3:
        orientation = "full"
    options: dict[str, Any] = {"method": args.method, "restarts": args.restarts, "seed": args.seed}
    if isinstance(model, SerialChain):
        options["orientation"] = orientation
    if args.scheduler:
        from kinopt.distributed import solve_ik_distributed

        sched = None if args.scheduler == "local" else args.scheduler
        out = solve_ik_distributed(model, targets, scheduler=sched, **options)
    else:
        out = solve_ik_batch(model, targets, **options)
    print(f"{100 * out.success_rate:.2f}% of {len(out)} targets solved")
    if args.out:
        if args.out.endswith(".npz"):
            np.savez_compressed(args.out, **out.as_dict())  # type: ignore[arg-type]
        elif args.out.endswith(".csv"):
            cols = [
                out.q,
                out.success[:, None],
                out.position_error[:, None],
                out.rotation_error[:, None],
                out.nit[:, None],
                out.attempts[:, None],
            ]
            header = ",".join(
                [f"q{j}" for j in range(out.q.shape[1])]
                + ["success", "position_error", "rotation_error", "nit", "attempts"]
            )
            np.savetxt(args.out, np.column_stack(cols), delimiter=",", header=header, comments="")
        else:
            raise KinoptError(f"--out must end in .npz or .csv, got {args.out}")
        print(f"results written to {args.out}")
    return 0 if out.success.all() else 1


def _cmd_track(args: argparse.Namespace) -> int:
    import time

    from kinopt.tracking import Tracker, cartesian_path

    model = _model_from_args(args)
    if isinstance(model, PlanarArm):
        q0 = np.array(parse_list(args.q0, "--q0", model.n)) if args.q0 else np.full(model.n, 0.6)
        start = model.fk(q0)
        center = start - np.array([args.radius, 0.0]) if args.path == "circle" else start
        targets: list[Any] = list(cartesian_path(args.path, center, args.radius, args.steps))
    else:
        q0 = (
            np.array(parse_list(args.q0, "--q0", model.n))
            if args.q0
            else np.clip(np.zeros(model.n), model.lower, model.upper)
        )
        pose0 = model.fk(q0)
        center = pose0[:3, 3] - (np.array([args.radius, 0, 0]) if args.path == "circle" else 0)
        targets = []
        for p in cartesian_path(args.path, center, args.radius, args.steps):
            t = pose0.copy()
            t[:3, 3] = p
            targets.append(t)
    Tracker(model, q0).step(targets[0])  # load the compiled kernels before timing
    tracker = Tracker(model, q0, max_step=args.max_step)
    errors, qs, times = [], [], []
    for target in targets:
        t0 = time.perf_counter()
        res = tracker.step(target)
        times.append(time.perf_counter() - t0)
        errors.append(res.position_error)
        qs.append(tracker.q.copy())
    us = 1e6 * np.array(times)
    print(
        f"{len(targets)} steps, {tracker.lost} lost; latency median {np.median(us):.1f} us, "
        f"p99 {np.percentile(us, 99):.1f} us ({1e6 / us.mean():.0f} Hz); max error "
        f"{max(errors):.2e} m"
    )
    if args.plot:
        from kinopt.viz.maps import plot_tracking
        from kinopt.viz.planar import save_figure

        save_figure(
            plot_tracking(
                np.arange(len(errors)),
                errors,
                qs,
                title=f"Tracking a {args.path}, {tracker.lost} steps lost",
            ),
            args.plot,
        )
    return 0 if tracker.lost == 0 else 1


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``kinopt`` command."""
    parser = argparse.ArgumentParser(prog="kinopt", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)

    ik = sub.add_parser("ik", help="solve inverse kinematics (planar arm or URDF chain)")
    ik.add_argument("--lengths", help="planar: link lengths [m], e.g. 3,2,1,1")
    ik.add_argument("--target", help="planar: target position x,y [m]")
    ik.add_argument("--urdf", help="URDF file of a spatial robot")
    ik.add_argument("--base", help="URDF: base link of the chain")
    ik.add_argument("--tip", help="URDF: tip link of the chain")
    ik.add_argument("--position", help="URDF: target position x,y,z [m] in the base frame")
    ik.add_argument(
        "--wxyz", help="URDF: target orientation quaternion w,x,y,z (else position only)"
    )
    ik.add_argument("--q0", help="start angles [rad], e.g. 0.3,0.3,pi/4,0")
    ik.add_argument("--lower", help="lower joint limits [rad] (one value or one per joint)")
    ik.add_argument("--upper", help="upper joint limits [rad] (one value or one per joint)")
    ik.add_argument("--method", choices=("bfgs", "lm"), default="bfgs")
    ik.add_argument("--tol", type=float, default=1e-9, help="position tolerance [m]")
    ik.add_argument("--restarts", type=int, default=8, help="random restarts on failure")
    ik.add_argument("--seed", type=int, default=0, help="seed of the restarts")
    ik.add_argument("--json", action="store_true", help="print the result as JSON")
    ik.add_argument("--plot", metavar="FILE", help="save a drawing (.png/.svg/.pdf)")
    ik.set_defaults(func=_cmd_ik)

    pl = sub.add_parser("plan", help="plan a minimum-energy motion for a planar arm")
    pl.add_argument("--lengths", required=True, help="link lengths [m], e.g. 3,2,2")
    pl.add_argument("--start", required=True, help="start angles [rad], e.g. pi/2,pi/2,pi/2")
    pl.add_argument("--target", required=True, help="tip target x,y [m]")
    pl.add_argument("--stages", type=int, default=1, help="piecewise-constant velocity stages")
    pl.add_argument("--limits", help="joint limits lower,upper [rad], e.g. -3pi/4,3pi/4")
    pl.add_argument("--method", choices=("auglag", "penalty"), default="auglag")
    pl.add_argument("--starts", type=int, default=1, help="starts (more: seeded random ones)")
    pl.add_argument("--seed", type=int, default=0, help="seed of the random starts")
    pl.add_argument("--json", action="store_true", help="print the plan as JSON")
    pl.add_argument("--plot", metavar="FILE", help="save the joint paths (.png/.svg/.pdf)")
    pl.add_argument("--animate", metavar="FILE.gif", help="save an animation of the motion")
    pl.set_defaults(func=_cmd_plan)

    def model_options(p: argparse.ArgumentParser) -> None:
        p.add_argument("--lengths", help="planar: link lengths [m]")
        p.add_argument("--urdf", help="URDF file of a spatial robot")
        p.add_argument("--base", help="URDF: base link")
        p.add_argument("--tip", help="URDF: tip link")
        p.add_argument("--restarts", type=int, default=8, help="random restarts per target")

    rc = sub.add_parser("reach", help="reachability map on a grid of targets")
    model_options(rc)
    rc.add_argument("--x", help="x axis low,high,count [m]")
    rc.add_argument("--y", help="y axis low,high,count [m]")
    rc.add_argument("--z", help="chain: z of the slice [m], or low,high,count for voxels")
    rc.add_argument("--grid", type=int, default=101, help="cells per axis without --x/--y")
    rc.add_argument(
        "--quantity", choices=("success", "iterations", "manipulability"), default="success"
    )
    rc.add_argument("--out", help="write the map arrays (.npz)")
    rc.add_argument("--plot", metavar="FILE", help="save the heatmap (.png/.svg/.pdf)")
    rc.set_defaults(func=_cmd_reach)

    bt = sub.add_parser("batch", help="solve a file of targets in parallel (or on Dask)")
    model_options(bt)
    bt.add_argument("--targets", required=True, help=".npy/.npz/.csv: (N,2), (N,3) or (N,4,4)")
    bt.add_argument("--method", choices=("bfgs", "lm"), default="lm")
    bt.add_argument("--seed", type=int, default=0)
    bt.add_argument("--scheduler", help="Dask scheduler address, or 'local' for a local cluster")
    bt.add_argument("--out", help="results (.npz or .csv)")
    bt.set_defaults(func=_cmd_batch)

    tk = sub.add_parser("track", help="follow a Cartesian circle or figure eight, warm-started")
    model_options(tk)
    tk.add_argument("--path", choices=("circle", "eight"), default="circle")
    tk.add_argument("--radius", type=float, default=0.1, help="path size [m]")
    tk.add_argument("--steps", type=int, default=500)
    tk.add_argument("--q0", help="start configuration (default 0.6 rad each / 0 clipped)")
    tk.add_argument("--max-step", type=float, default=None, help="bound on a joint's change")
    tk.add_argument("--plot", metavar="FILE", help="save the error and joint paths")
    tk.set_defaults(func=_cmd_track)

    dm = sub.add_parser("demo", help="replay the seed's story and write its figures")
    dm.add_argument("--out", default="kinopt-demo", help="folder for the figures")
    dm.add_argument("--starts", type=int, default=200, help="starts of the minima census")
    dm.add_argument("--plan-starts", type=int, default=20, help="starts of the planning search")
    dm.set_defaults(func=_cmd_demo)
    return parser


# Options whose values may start with '-' (negative numbers, '-3pi/4,3pi/4').
_NUMERIC_OPTIONS = (
    "--x",
    "--y",
    "--z",
    "--target",
    "--q0",
    "--start",
    "--lower",
    "--upper",
    "--limits",
    "--position",
    "--wxyz",
)


def _join_negative_values(argv: Sequence[str]) -> list[str]:
    """Turn ``--limits -3pi/4,3pi/4`` into ``--limits=-3pi/4,3pi/4`` so argparse accepts it."""
    out: list[str] = []
    it = iter(argv)
    for tok in it:
        if tok in _NUMERIC_OPTIONS:
            nxt = next(it, None)
            if nxt is None:
                out.append(tok)
            elif nxt.startswith("-") and not nxt.startswith("--"):
                out.append(f"{tok}={nxt}")
            else:
                out.extend((tok, nxt))
        else:
            out.append(tok)
    return out


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``kinopt`` command; returns the exit code."""
    parser = build_parser()
    args = parser.parse_args(_join_negative_values(sys.argv[1:] if argv is None else argv))
    try:
        code: int = args.func(args)
    except KinoptError as exc:
        print(f"kinopt: error: {exc}", file=sys.stderr)
        return 2
    return code


if __name__ == "__main__":
    sys.exit(main())
