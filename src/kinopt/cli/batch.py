"""``kinopt batch``: a file of targets solved in parallel, in process or on a Dask cluster."""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np

from kinopt.cli._args import add_model_options, is_planar, load_targets, model_from_args
from kinopt.errors import KinoptError

HELP = "solve a file of targets in parallel (or on Dask)"
DESCRIPTION = """\
Solve every target of --targets (.npy, .npz with an array 'targets', or .csv rows of 2, 3 or
16 numbers: planar positions, positions, row-major 4x4 poses) on all cores, or on a Dask
cluster with --scheduler, and write the per-target results (.npz or .csv).

  kinopt batch --urdf panda.urdf --base panda_link0 --tip panda_hand_tcp \\
      --targets poses.npy --out results.npz [--scheduler local|tcp://host:8786]"""


def add_parser(sub: Any) -> None:
    """Register the subcommand."""
    p = sub.add_parser(
        "batch", help=HELP, description=DESCRIPTION, formatter_class=argparse.RawTextHelpFormatter
    )
    add_model_options(p, restarts=None)
    p.add_argument("--targets", required=True, help=".npy/.npz/.csv: (N,2), (N,3) or (N,4,4)")
    p.add_argument(
        "--method",
        choices=("lm", "bfgs", "analytic", "auto"),
        default="lm",
        help="as kinopt ik's (analytic: the nearest exact solution per target)",
    )
    p.add_argument("--time-budget", type=float, default=0.005, help="time budget per target [s]")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--scheduler", help="Dask scheduler address, or 'local' for a local cluster")
    p.add_argument("--out", help="results (.npz or .csv)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run ``kinopt batch``; returns the exit code."""
    from kinopt.ik import solve_ik_batch

    model = model_from_args(args)
    targets = load_targets(args.targets)
    options: dict[str, Any] = {
        "method": args.method,
        "restarts": args.restarts,
        "time_budget": args.time_budget,
        "seed": args.seed,
    }
    if not is_planar(model):
        if targets.ndim == 2 and targets.shape[1] == 16:
            targets = targets.reshape(-1, 4, 4)  # CSV rows of row-major 4x4 poses
        options["orientation"] = "full" if targets.ndim == 3 else None
    if args.scheduler:
        from kinopt.ik.distributed import solve_ik_distributed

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
