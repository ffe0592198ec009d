"""``kinopt examples``: copy the example files shipped with kinopt into a folder."""

from __future__ import annotations

import argparse
from typing import Any

HELP = "copy the example scene, task and target files into a folder"
DESCRIPTION = """\
Copy the example files shipped with kinopt (kinopt.examples: a Panda scene, a planar scene,
reachable Panda poses, a Talos task file) into --out, to pass to the other commands:
  kinopt examples --out ex && kinopt solve ex/talos_hands.toml"""


def add_parser(sub: Any) -> None:
    """Register the subcommand."""
    p = sub.add_parser("examples", help=HELP, description=DESCRIPTION,
                       formatter_class=argparse.RawDescriptionHelpFormatter)  # fmt: skip
    p.add_argument("--out", default="kinopt-examples",
                   help="folder to copy into (default kinopt-examples)")  # fmt: skip
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run ``kinopt examples``; returns the exit code."""
    from kinopt import examples
    from kinopt.cli._args import wrote

    for copy in examples.copy_to(args.out):
        wrote(copy)
    return 0
