"""``kinopt track``: follow a Cartesian circle or figure eight, warm-started every step."""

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
    wrote,
)

HELP = "follow a Cartesian circle or figure eight, warm-started"
DESCRIPTION = """\
Track a closed path of tip positions (the start orientation held for a URDF chain), each step
solved from the last solution, and report the latency and the errors.

  kinopt track --lengths 3,2,1,1 --path eight --radius 1 --plot tracking.png"""


def add_parser(sub: Any) -> None:
    """Register the subcommand."""
    p = sub.add_parser(
        "track", help=HELP, description=DESCRIPTION, formatter_class=argparse.RawTextHelpFormatter
    )
    add_model_options(p)
    p.add_argument("--path", choices=("circle", "eight"), default="circle")
    p.add_argument("--radius", type=float, default=0.1, help="path size [m]")
    p.add_argument("--steps", type=int, default=500)
    p.add_argument("--q0", help="start configuration (default 0.6 rad each / the chain's middle)")
    p.add_argument("--max-step", type=float, default=None, help="bound on a joint's change [rad]")
    p.add_argument(
        "--plot", metavar="FILE", type=figure_file, help="save the error and joint paths"
    )
    p.add_argument("--save", metavar="FILE", help="save the configurations (.npz) for "
                   "`kinopt view --play` (0.01 s a step)")  # fmt: skip
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run ``kinopt track``; returns the exit code."""
    import time

    from kinopt.ik.tracking import Tracker, cartesian_path

    model = model_from_args(args)
    if is_planar(model):
        q0 = np.array(parse_list(args.q0, "--q0", model.n)) if args.q0 else np.full(model.n, 0.6)
        start = model.fk(q0)
        center = start - np.array([args.radius, 0.0]) if args.path == "circle" else start
        targets: list[Any] = list(cartesian_path(args.path, center, args.radius, args.steps))
    else:
        q0 = np.array(parse_list(args.q0, "--q0", model.n)) if args.q0 else model.default_start()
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
    if args.save:
        from kinopt.formats.runfile import save_run

        save_run(args.save, qs, 0.01, f"tracking a {args.path}")
        wrote(args.save)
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
        wrote(args.plot)
    return 0 if tracker.lost == 0 else 1
