"""The ``kinopt`` command: one module per subcommand; the only place that prints.

Exit codes: 0 success, 1 a solve that ran but did not succeed, 2 bad input (one line on
stderr).
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from kinopt.cli import batch, demo, examples, ik, mpc, plan, reach, solve, track, view, warmup
from kinopt.cli._args import join_negative_values, parse_list, parse_number
from kinopt.errors import KinoptError

__all__ = ["build_parser", "main", "parse_list", "parse_number"]

DESCRIPTION = """\
kinopt: robot-arm inverse kinematics and motion planning as non-convex optimization.

Solve IK for planar arms and URDF chains (ik, batch, track, reach), task stacks with strict
priorities on whole robots (solve), plan minimum-energy motions (plan) and run a receding-
horizon controller against a moving target (mpc), pose robots in a live browser viewer
(view); `kinopt demo` replays the seed write-up and writes its figures; `kinopt warmup`
compiles the kernels ahead, on every core; `kinopt examples` copies example scene, task and
target files into a folder. Each command has --help; --json prints
machine-readable results."""

EPILOG = """\
examples:
  kinopt ik --lengths 3,2,1,1 --target 0,0 --json
  kinopt ik --urdf panda.urdf --base panda_link0 --tip panda_hand_tcp \
      --position 0.4,0.1,0.5 --wxyz 0,1,0,0
  kinopt plan --lengths 3,2,2 --start pi/2,pi/2,pi/2 --target 2,1 --stages 20 --limits -3pi/4,3pi/4
  kinopt examples --out ex && kinopt solve ex/talos_hands.toml --plot talos.png
  kinopt mpc --lengths 0.5,0.5,0.5,0.5 --script figure8 --speed 0.3 --gif mpc.gif
  kinopt view --urdf panda.urdf --base panda_link0 --tip panda_hand_tcp
  kinopt demo --out kinopt-demo

exit codes: 0 success, 1 the solve ran but did not succeed, 2 bad input."""


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``kinopt`` command."""
    from kinopt import __version__

    parser = argparse.ArgumentParser(
        prog="kinopt",
        description=DESCRIPTION,
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--version", action="version", version=f"kinopt {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for module in (ik, plan, batch, track, reach, solve, mpc, view, demo, warmup, examples):
        module.add_parser(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``kinopt`` command; returns the exit code."""
    parser = build_parser()
    args = parser.parse_args(join_negative_values(sys.argv[1:] if argv is None else argv))
    try:
        code: int = args.func(args)
    except KinoptError as exc:
        print(f"kinopt: error: {exc}", file=sys.stderr)
        return 2
    return code


if __name__ == "__main__":
    sys.exit(main())
