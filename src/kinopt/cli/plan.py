"""``kinopt plan``: a minimum-energy motion of a planar arm to a tip target, or of a URDF
chain between two configurations among obstacles."""

from __future__ import annotations

import argparse
import json
from typing import Any

import numpy as np

from kinopt.cli._args import (
    add_scene_options,
    figure_file,
    gif_file,
    parse_list,
    scene_options,
    wrote,
)
from kinopt.errors import KinoptError
from kinopt.models.planar import PlanarArm
from kinopt.models.serial import SerialChain
from kinopt.planning.motion import MotionPlan, plan_motion
from kinopt.planning.path import plan_path

HELP = "plan a minimum-energy motion (planar arm to a target, URDF chain to a goal)"
DESCRIPTION = """\
Plan the joint motion of least energy 1/(2s) sum |phi_i|^2 from --start that puts the tip
at --target, in --stages piecewise-constant velocity stages, keeping every intermediate
configuration inside --limits. By default several starts are searched and the lowest-energy
plan is returned; --restarts 0 is the pure local solve from phi = 0.

  kinopt plan --lengths 3,2,2 --start pi/2,pi/2,pi/2 --target 2,1 --stages 20 \\
      --limits -3pi/4,3pi/4 --json --plot joints.png --animate motion.gif

A URDF chain (--urdf, --base, --tip) moves from --start to the configuration --goal
(kinopt.plan_path: 32 stages by default, every stage proven collision-free among the
--scene's obstacles, the URDF's collision spheres and SRDF pairs):

  kinopt plan --urdf panda.urdf --base panda_link0 --tip panda_hand_tcp \\
      --start 0,-0.8,0,-2.4,0,1.6,0.8 --goal 1.2,0.4,0,-1.6,0,2.0,0.8 \\
      --scene scene.json --animate panda.gif"""


def add_parser(sub: Any) -> None:
    """Register the subcommand."""
    p = sub.add_parser(
        "plan", help=HELP, description=DESCRIPTION, formatter_class=argparse.RawTextHelpFormatter
    )
    p.add_argument("--lengths", help="planar arm: link lengths [m], e.g. 3,2,2")
    p.add_argument("--urdf", help="URDF file of a spatial robot (with --base, --tip, --goal)")
    p.add_argument("--base", help="URDF: base link of the chain")
    p.add_argument("--tip", help="URDF: tip link of the chain")
    p.add_argument("--start", required=True, help="start angles [rad], e.g. pi/2,pi/2,pi/2")
    p.add_argument("--target", help="planar arm: tip target x,y [m]")
    p.add_argument("--goal", help="URDF chain: goal configuration [rad]")
    p.add_argument(
        "--stages",
        type=int,
        default=None,
        help="piecewise-constant velocity stages (default 1; 32 for a chain)",
    )
    p.add_argument("--limits", help="joint limits lower,upper [rad], e.g. -3pi/4,3pi/4")
    p.add_argument("--method", choices=("auglag", "penalty"), default="auglag")
    p.add_argument(
        "--restarts",
        type=int,
        default=None,
        help="starts to search after the first (default: the planner's search; 0: the local "
        "solve only)",
    )
    p.add_argument("--seed", type=int, default=0, help="seed of the random starts")
    p.add_argument(
        "--time-budget",
        default=None,
        help="wall-clock budget of the search [s], or 'none' (default: 1 s)",
    )
    add_scene_options(p)
    p.add_argument("--self-margin", type=float, default=0.0,
                   help="URDF chain: clearance between the robot's own links [m], at most "
                   "--margin (default 0: not touching)")  # fmt: skip
    p.add_argument("--json", action="store_true", help="print the plan as JSON")
    p.add_argument(
        "--plot", metavar="FILE", type=figure_file, help="save the joint paths (.png/.svg/.pdf)"
    )
    p.add_argument("--save", metavar="FILE", help="save the time-optimal trajectory (.npz) "
                   "for `kinopt view --play`")  # fmt: skip
    p.add_argument("--max-velocity", metavar="V", help="--save: joint velocity limits [rad/s], "
                   "one or per joint (default: the URDF's; planar: 1)")  # fmt: skip
    p.add_argument("--max-acceleration", metavar="A", help="--save: joint acceleration limits "
                   f"[rad/s^2] (default: the velocity limits / {ACCELERATION_TIME} s)")  # fmt: skip
    p.add_argument(
        "--animate", metavar="FILE.gif", type=gif_file, help="save an animation of the motion"
    )
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run ``kinopt plan``; returns the exit code."""
    if args.urdf:
        return _run_chain(args)
    if not (args.lengths and args.target):
        raise KinoptError("give --lengths and --target (planar arm) or --urdf, --base, --tip "
                          "and --goal (URDF chain)")  # fmt: skip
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
        stages=args.stages or 1,
        limits=limits,
        method=args.method,
        restarts=args.restarts,
        seed=args.seed,
        **_time_budget(args),
        **(avoid := scene_options(args, arm)),
    )
    _report(args, plan)
    _save(args, plan, arm, f"planar arm {args.lengths}", avoid)
    if args.plot:
        from kinopt.viz.motion import plot_joint_paths
        from kinopt.viz.planar import save_figure

        save_figure(plot_joint_paths(plan, limits), args.plot)
        wrote(args.plot)
    if args.animate:
        from kinopt.viz.motion import animate_motion

        animate_motion(arm, plan, target, args.animate, scene=avoid.get("scene"))
        wrote(args.animate)
    return 0 if plan.success else 1


def _time_budget(args: argparse.Namespace) -> dict[str, Any]:
    """{"time_budget": ...} of --time-budget (empty without it)."""
    if args.time_budget is None:
        return {}
    if args.time_budget.strip().lower() == "none":
        return {"time_budget": None}
    return {"time_budget": parse_list(args.time_budget, "--time-budget", 1)[0]}


# Without --max-acceleration, each joint may reach its velocity limit in this time [s].
ACCELERATION_TIME = 0.25
# A planar arm's velocity limit without --max-velocity [rad/s].
PLANAR_VELOCITY = 1.0


def _save(args: argparse.Namespace, plan: MotionPlan, model: Any, label: str,
          avoid: dict[str, Any]) -> None:  # fmt: skip
    """--save: the plan as a time-optimal trajectory within the velocity and acceleration
    limits, proven collision-free (kinopt.planning.plan_trajectory), written as a run file
    (kinopt.formats.runfile) sampled every DT, with its velocities and accelerations."""
    if not args.save:
        return
    from kinopt.formats.runfile import save_run
    from kinopt.models.urdf import urdf_velocity_limits
    from kinopt.planning import plan_trajectory
    from kinopt.planning.timing import DT

    if args.max_velocity:
        velocity = np.array(parse_list(args.max_velocity, "--max-velocity"))
    elif args.urdf:
        velocity = urdf_velocity_limits(args.urdf, model.joint_names)
    else:
        velocity = np.full(model.n, PLANAR_VELOCITY)
    accel = (np.array(parse_list(args.max_acceleration, "--max-acceleration"))
             if args.max_acceleration else velocity / ACCELERATION_TIME)  # fmt: skip
    checks = {k: avoid[k] for k in ("scene", "collision", "self_collision") if k in avoid}
    traj = plan_trajectory(model, plan.path, velocity, accel, **checks)
    save_run(args.save, traj.positions, DT, label, velocities=traj.velocities,
             accelerations=traj.accelerations)  # fmt: skip
    print(f"trajectory      {traj.duration:.3f} s ({traj.path} path, "
          f"{traj.positions.shape[0]} samples every {DT} s) written to {args.save}")


def _report(args: argparse.Namespace, plan: MotionPlan) -> None:
    if args.json:
        print(json.dumps(plan.to_dict(), indent=2))
        return
    print(f"status          {plan.status}: {plan.message}")
    print(f"velocity (1st)  {np.array2string(plan.velocities[0], precision=6, separator=', ')}")
    print(f"final q [rad]   {np.array2string(plan.path[-1], precision=6, separator=', ')}")
    print(f"energy          {plan.energy:.6g}")
    print(f"violation       {plan.constraint_violation:.3e}")
    print(f"iterations      {plan.nit} outer, {plan.inner_nit} inner")
    if plan.closest is not None:
        print(f"closest         {plan.closest[0]} at {plan.closest[1]:.4g} m")


def _run_chain(args: argparse.Namespace) -> int:
    """A URDF chain from --start to --goal (kinopt.plan_path)."""
    if not (args.base and args.tip and args.goal):
        raise KinoptError("--urdf needs --base LINK, --tip LINK and --goal q1,...,qn")
    if args.target or args.lengths or args.limits:
        raise KinoptError("--target, --lengths and --limits are for planar arms, not --urdf")
    chain = SerialChain.from_urdf(args.urdf, base_link=args.base, tip_link=args.tip)
    avoid = scene_options(args, chain)
    plan = plan_path(
        chain,
        parse_list(args.start, "--start", chain.n),
        parse_list(args.goal, "--goal", chain.n),
        stages=args.stages or 32,
        seed=args.seed,
        **_time_budget(args),
        **({} if args.restarts is None else {"restarts": args.restarts}),
        self_margin=args.self_margin,
        **avoid,
    )
    _report(args, plan)
    _save(args, plan, chain, f"{args.urdf} {args.base} -> {args.tip}", avoid)
    if args.plot:
        from kinopt.viz.motion import plot_joint_paths
        from kinopt.viz.planar import save_figure

        save_figure(plot_joint_paths(plan, (chain.lower, chain.upper)), args.plot)
        wrote(args.plot)
    if args.animate:
        from kinopt.collision import ChainBodies, Scene
        from kinopt.viz.collision import animate_path

        animate_path(ChainBodies.for_chain(chain), plan.path, avoid.get("scene", Scene()),
                     args.animate)  # fmt: skip
        wrote(args.animate)
    return 0 if plan.success else 1
