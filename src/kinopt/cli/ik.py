"""``kinopt ik``: solve inverse kinematics for a planar arm or a chain of a URDF."""

from __future__ import annotations

import argparse
import json
from typing import Any

import numpy as np

from kinopt.cli._args import add_scene_options, figure_file, parse_list, scene_options, wrote
from kinopt.errors import KinoptError
from kinopt.ik import IKResult, solve_ik
from kinopt.models.planar import PlanarArm
from kinopt.models.serial import SerialChain
from kinopt.pose import pose

HELP = "solve inverse kinematics (planar arm or URDF chain)"
DESCRIPTION = """\
Find joint angles that put the arm's tip at a target.

  planar arm:  kinopt ik --lengths 3,2,1,1 --target 0,0
  URDF chain:  kinopt ik --urdf panda.urdf --base panda_link0 --tip panda_hand_tcp \\
                   --position 0.4,0.1,0.5 --wxyz 0,1,0,0

Prints the solution and the evidence (errors, iterations); exit code 0 when the target was
reached, 1 when the solve ran but did not reach it, 2 for bad input. Angles accept pi
expressions (pi/2, -3pi/4)."""


def add_parser(sub: Any) -> None:
    """Register the subcommand."""
    p = sub.add_parser(
        "ik", help=HELP, description=DESCRIPTION, formatter_class=argparse.RawTextHelpFormatter
    )
    p.add_argument("--lengths", help="planar arm: link lengths [m], e.g. 3,2,1,1")
    p.add_argument("--target", help="planar arm: target position x,y [m]")
    p.add_argument(
        "--lower", help="planar arm: lower joint limits [rad] (one value or one per joint)"
    )
    p.add_argument(
        "--upper", help="planar arm: upper joint limits [rad] (one value or one per joint)"
    )
    p.add_argument("--urdf", help="URDF file of a spatial robot")
    p.add_argument("--base", help="URDF: base link of the chain")
    p.add_argument("--tip", help="URDF: tip link of the chain")
    p.add_argument("--position", help="URDF: target position x,y,z [m] in the base frame")
    p.add_argument(
        "--wxyz", help="URDF: target orientation quaternion w,x,y,z (else position only)"
    )
    p.add_argument(
        "--q0", help="start angles [rad], e.g. 0.3,0.3,pi/4,0 (default: zeros / mid-limits)"
    )
    p.add_argument(
        "--method",
        choices=("lm", "bfgs", "analytic", "auto"),
        default="lm",
        help="lm, bfgs (optimizers; default lm), analytic (URDF chains whose axes allow it, "
        "pose targets: every solution in closed form, nearest --q0 first), auto (analytic "
        "where it applies, else lm)",
    )
    p.add_argument("--tol", type=float, default=1e-9, help="position tolerance [m] (default 1e-9)")
    p.add_argument("--time-budget", type=float, default=0.005,
                   help="wall-clock budget of the solve [s] (default 0.005)")  # fmt: skip
    p.add_argument(
        "--restarts",
        type=int,
        default=None,
        help="most random restarts (default: as many as --time-budget allows)",
    )
    p.add_argument("--seed", type=int, default=0, help="seed of the random restarts")
    add_scene_options(p)
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.add_argument(
        "--plot", metavar="FILE", type=figure_file, help="save a drawing (.png/.svg/.pdf)"
    )
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run ``kinopt ik``; returns the exit code."""
    options = {
        "method": args.method,
        "tol": args.tol,
        "time_budget": args.time_budget,
        "restarts": args.restarts,
        "seed": args.seed,
    }
    if args.urdf:
        return _urdf(args, options)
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
    avoid = scene_options(args, arm)
    res = solve_ik(arm, target, q0=q0, **options, **avoid)
    show(res, args.json)
    if args.plot:
        from kinopt.viz.planar import plot_arm, save_figure

        fig = plot_arm(arm, res.q, target=target, q0=q0, scene=avoid.get("scene"))
        save_figure(fig, args.plot)
        wrote(args.plot)
    return 0 if res.success else 1


def _urdf(args: argparse.Namespace, options: dict[str, Any]) -> int:
    if not (args.base and args.tip and args.position):
        raise KinoptError("--urdf needs --base LINK, --tip LINK and --position x,y,z")
    chain = SerialChain.from_urdf(args.urdf, base_link=args.base, tip_link=args.tip)
    position = parse_list(args.position, "--position", 3)
    if args.wxyz:
        target: Any = pose(position, wxyz=parse_list(args.wxyz, "--wxyz", 4))
        options["orientation"] = "full"
    else:
        target = position
        options["orientation"] = None
    q0 = parse_list(args.q0, "--q0", chain.n) if args.q0 else None
    avoid = scene_options(args, chain)
    res = solve_ik(chain, target, q0=q0, **options, **avoid)
    show(res, args.json, chain.joint_names)
    if args.plot:
        from kinopt.viz.planar import save_figure
        from kinopt.viz.spatial import plot_chain

        if avoid:
            from kinopt.collision import ChainBodies
            from kinopt.viz.collision import plot_collision

            fig = plot_collision(ChainBodies.for_chain(chain), res.q, avoid["scene"],
                                 target=target)  # fmt: skip
        else:
            fig = plot_chain(chain, res.q, target=target)
        save_figure(fig, args.plot)
        wrote(args.plot)
    return 0 if res.success else 1


def show(res: IKResult, as_json: bool, names: tuple[str, ...] | None = None) -> None:
    """Print an IK result as a table or as JSON."""
    if as_json:
        out = res.to_dict()
        if names is not None:
            out["joint_names"] = list(names)
        print(json.dumps(out, indent=2))
        return
    print(f"status          {res.status}: {res.message}")
    print(f"q               {np.array2string(res.q, precision=6, separator=', ')}")
    print(f"position error  {res.position_error:.3e} m")
    print(f"rotation error  {res.rotation_error:.3e} rad")
    print(f"gradient norm   {res.grad_norm:.3e}")
    print(f"iterations      {res.nit} ({res.nfev} evaluations, {res.attempts} attempt(s))")
    if len(res.solutions) > 1:
        print(f"solutions       {len(res.solutions)}, nearest q0 first:")
        for s in res.solutions:
            print(f"                {np.array2string(s, precision=6, separator=', ')}")
    if res.closest is not None:
        print(f"closest         {res.closest[0]} at {res.closest[1]:.4g} m")
