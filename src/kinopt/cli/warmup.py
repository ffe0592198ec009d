"""``kinopt warmup``: compile the kernels ahead of their first use, on every core."""

from __future__ import annotations

import argparse
import time
from typing import Any

HELP = "compile the solver kernels ahead, on every core (first run only)"
DESCRIPTION = """\
Compile kinopt's kernels for this machine before their first use, the groups side by side
in separate processes (one per core by default). Every later run loads them from Numba's
on-disk cache; a group already compiled from today's sources is left out (--force: compile
it again). `kinopt demo` warms the groups it needs the same way."""


def add_parser(sub: Any) -> None:
    """Register the subcommand."""
    from kinopt.warmup import GROUPS

    p = sub.add_parser("warmup", help=HELP, description=DESCRIPTION)
    p.add_argument("groups", nargs="*", metavar="GROUP",
                   help=f"groups to compile (default all: {', '.join(GROUPS)})")  # fmt: skip
    p.add_argument("--jobs", type=int, default=None,
                   help="processes at once (default: one per core)")  # fmt: skip
    p.add_argument("--force", action="store_true", help="compile groups already compiled")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run ``kinopt warmup``; returns the exit code."""
    from kinopt.warmup import GROUPS, warmup

    began = time.perf_counter()
    seconds = warmup(args.groups or None, jobs=args.jobs, force=args.force)
    names = args.groups or list(GROUPS)
    ready = [g for g in names if g not in seconds]
    if ready:
        print(f"already compiled: {', '.join(ready)}")
    if seconds:
        print(f"compiled {', '.join(seconds)} in {time.perf_counter() - began:.0f} s")
    return 0
