"""``kinopt solve``: a task stack from a TOML task file on a whole robot."""

from __future__ import annotations

import argparse
import json
from typing import Any

from kinopt.cli._args import figure_file, wrote

HELP = "solve a stack of tasks with strict priorities (a TOML task file)"
DESCRIPTION = """\
Solve the task stack of a task file (robot, start, levels of tasks; see kinopt.formats.taskfile)
and print each task's achieved error and the levels that could not be met.

  kinopt solve humanoid.toml --plot humanoid.png"""


def add_parser(sub: Any) -> None:
    """Register the subcommand."""
    p = sub.add_parser(
        "solve", help=HELP, description=DESCRIPTION, formatter_class=argparse.RawTextHelpFormatter
    )
    p.add_argument("task_file", metavar="TASKS_FILE", help="TOML task file")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.add_argument(
        "--plot", metavar="FILE", type=figure_file,
        help="save the robot at its solution with targets (.png/.svg/.pdf)",
    )
    p.add_argument(
        "--scene", metavar="FILE",
        help="scene of obstacles (JSON, or MoveIt YAML): a collision task (the robot's URDF "
        "spheres, its SRDF pairs) becomes the first level",
    )  # fmt: skip
    p.add_argument("--margin", type=float, default=0.01,
                   help="clearance of the collision task [m] (default 0.01)")  # fmt: skip
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run ``kinopt solve``; returns the exit code."""
    from kinopt.formats.taskfile import load_task_file
    from kinopt.ik.task_solver import solve_tasks

    spec = load_task_file(args.task_file)
    if args.scene:
        from kinopt.collision import Scene, robot_collision_model
        from kinopt.collision.model import find_srdf
        from kinopt.tasks import CollisionTask

        assert spec.urdf is not None
        srdf = spec.srdf if spec.srdf is not None else find_srdf(spec.urdf)
        model = robot_collision_model(spec.urdf, spec.robot, srdf=srdf)
        avoid = CollisionTask(model, Scene.load(args.scene), margin=args.margin)
        spec.levels.insert(0, [avoid])
    res = solve_tasks(spec.robot, spec.levels, q0=spec.q0, **spec.options)
    if args.json:
        print(json.dumps(res.to_dict(), indent=2))
    else:
        print(f"{res.message} ({res.status}, {res.attempts} attempts, {1e3 * res.time:.2f} ms)")
        for k, level in enumerate(spec.levels):
            for task in level:
                errs = ", ".join(f"{n} {v:.3g}" for n, v in res.errors[task.name].items())
                print(f"  level {k}  {task.name:<40} {errs}")
    if args.plot:
        from kinopt.viz.robot import plot_robot

        tasks = [t for level in spec.levels for t in level]
        fig = plot_robot(spec.robot, res.q, tasks=tasks, errors=res.errors, title=res.message)
        fig.savefig(args.plot, dpi=110)
        wrote(args.plot)
    return 0 if res.success else 1
