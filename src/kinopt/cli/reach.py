"""``kinopt reach``: a reachability map on a grid of targets."""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np

from kinopt.cli._args import (
    add_model_options,
    figure_file,
    is_planar,
    model_from_args,
    parse_list,
    parse_number,
    wrote,
)
from kinopt.errors import KinoptError

HELP = "reachability map on a grid of targets"
DESCRIPTION = """\
Solve IK on every cell of a grid (a planar arm's plane, or a slice / voxel block of a URDF
chain's workspace, position only) and map whether it was reached, the iterations, or the
manipulability at the solution.

  kinopt reach --lengths 3,2,1,1 --grid 101 --quantity manipulability --plot reach.png"""


def add_parser(sub: Any) -> None:
    """Register the subcommand."""
    p = sub.add_parser(
        "reach", help=HELP, description=DESCRIPTION, formatter_class=argparse.RawTextHelpFormatter
    )
    add_model_options(p)
    p.add_argument("--x", help="x axis low,high,count [m]")
    p.add_argument("--y", help="y axis low,high,count [m]")
    p.add_argument("--z", help="chain: z of the slice [m] (default 0.3), or low,high,count")
    p.add_argument("--grid", type=int, default=101, help="cells per axis without --x/--y")
    p.add_argument(
        "--quantity", choices=("success", "iterations", "manipulability"), default="success"
    )
    p.add_argument("--out", help="write the map arrays (.npz)")
    p.add_argument(
        "--plot", metavar="FILE", type=figure_file, help="save the heatmap (.png/.svg/.pdf)"
    )
    p.set_defaults(func=run)


def _axis_arg(text: str, name: str) -> tuple[float, float, int]:
    lo, hi, count = parse_list(text, name, 3)
    if count != int(count) or count < 1:
        raise KinoptError(f"{name}: the third value is a count >= 1, got {count}")
    return lo, hi, int(count)


def run(args: argparse.Namespace) -> int:
    """Run ``kinopt reach``; returns the exit code."""
    from kinopt.ik.reach import reachability_map

    model = model_from_args(args)
    planar = is_planar(model)
    r = float(np.sum(parse_list(args.lengths, "--lengths"))) if planar else 1.0
    x = _axis_arg(args.x, "--x") if args.x else (-1.1 * r, 1.1 * r, args.grid)
    y = _axis_arg(args.y, "--y") if args.y else (-1.1 * r, 1.1 * r, args.grid)
    z: Any = None
    if not planar:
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
        wrote(args.plot)
    return 0
