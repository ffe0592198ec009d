"""``kinopt mpc``: run the receding-horizon controller against a kinematic model of the robot."""

from __future__ import annotations

import argparse
import json
from typing import Any

import numpy as np

from kinopt.cli._args import (
    add_model_options,
    figure_file,
    gif_file,
    is_planar,
    model_from_args,
    parse_list,
    wrote,
)
from kinopt.errors import KinoptError

HELP = "model predictive control: follow a scripted target among a moving obstacle"
DESCRIPTION = """\
Every tick, plan `--horizon` stages of `--dt` seconds from the current state toward the
target's next points (circle, figure8, random_walk or jump, starting at the start pose),
within the joint, velocity and acceleration limits and clear of an optional sphere moving at
constant velocity; apply the first stage, repeat for `--ticks` ticks. Prints the figures
(solve time, tracking RMS, violations); --plot and --gif draw them. Exit 1 if a limit was
violated, the robot touched the obstacle or the controller had to stop safely.

  kinopt mpc --lengths 0.5,0.5,0.5,0.5 --script figure8 --radius 0.2 --speed 0.3 --gif run.gif
  kinopt mpc --urdf panda.urdf --base panda_link0 --tip panda_hand_tcp --dt 0.01 \\
      --obstacle 0.5,-0.6,0.2,0.1 --obstacle-velocity 0,0.3,0 --plot mpc.png

A whole robot: --tasks FILE (a task file, as `kinopt solve` reads: the robot, its start and
its stack; the first level held as constraints, the others tracked) and --follow NAME for
each frame task whose target moves on the script (from where the file puts it); exit 1
also if a hard row (a sole) was missed by more than the MPC's hard_tol.

  kinopt mpc --tasks humanoid.toml --follow "left hand" --script circle --radius 0.1 \\
      --speed 0.2 --plot humanoid-mpc.png"""


def add_parser(sub: Any) -> None:
    """Register the subcommand."""
    p = sub.add_parser(
        "mpc", help=HELP, description=DESCRIPTION, formatter_class=argparse.RawTextHelpFormatter
    )
    add_model_options(p)
    p.add_argument("--tasks", metavar="FILE", help="a task file: a whole robot's stack")
    p.add_argument("--follow", action="append", metavar="TASK",
                   help="--tasks: a frame task whose target follows the script")  # fmt: skip
    p.add_argument("--script", choices=("circle", "figure8", "random_walk", "jump"),
                   default="circle")  # fmt: skip
    p.add_argument("--radius", type=float, default=0.2, help="script size [m] (default 0.2)")
    p.add_argument("--speed", type=float, default=0.5, help="target speed [m/s] (default 0.5)")
    p.add_argument("--jump", type=float, default=0.3, help="jump along x [m] (default 0.3)")
    p.add_argument("--horizon", type=int, help="stages (default: the MPC's, 10; 3 with --tasks)")
    p.add_argument("--dt", type=float, default=0.01, help="tick [s] (default 0.01)")
    p.add_argument("--ticks", type=int, default=500)
    p.add_argument("--q0", help="start configuration (default 0.6 rad each / the chain's start)")
    p.add_argument("--velocity-limit", default="2", help="rad/s: one value or one per joint")
    p.add_argument("--acceleration-limit", default="20", help="rad/s^2: one or one per joint")
    p.add_argument("--obstacle", help="a moving sphere x,y,z,radius [m] (z = 0 for a planar arm)")
    p.add_argument("--obstacle-velocity", default="0,0,0", help="its velocity [m/s]")
    p.add_argument("--margin", type=float, default=0.01, help="clearance kept [m]")
    p.add_argument("--time-budget", help="seconds per tick, or 'none' (default: the MPC's, "
                   "1.5 ms)")  # fmt: skip
    p.add_argument(
        "--plot", metavar="FILE", type=figure_file, help="save the per-tick figures (PNG)"
    )
    p.add_argument(
        "--gif", metavar="FILE", type=gif_file, help="save an animation (GIF, every 5th tick)"
    )
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.add_argument("--save", metavar="FILE", help="save the run's configurations (.npz) for "
                   "`kinopt view --play`")  # fmt: skip
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run ``kinopt mpc``; returns the exit code."""
    from kinopt import MPC, Scene, scripted_target, simulate

    if args.tasks:
        return _run_stack(args)
    if args.follow:
        raise KinoptError("--follow needs --tasks FILE (the stack whose tasks follow)")
    model = model_from_args(args)
    n = model.n
    if is_planar(model):
        q0 = np.array(parse_list(args.q0, "--q0", n)) if args.q0 else np.full(n, 0.6)
    else:
        q0 = np.array(parse_list(args.q0, "--q0", n)) if args.q0 else model.default_start()
    vlim = _per_joint(args.velocity_limit, "--velocity-limit", n)
    alim = _per_joint(args.acceleration_limit, "--acceleration-limit", n)
    scene_at = None
    if args.obstacle:
        x, y, z, r = parse_list(args.obstacle, "--obstacle", 4)
        vel = np.array(parse_list(args.obstacle_velocity, "--obstacle-velocity", 3))
        start = np.array([x, y, z])

        def scene_at(t: float) -> Scene:
            return Scene([{"type": "sphere", "center": list(start + vel * t), "radius": r}])

    mpc = MPC(model, dt=args.dt, velocity_limit=vlim, acceleration_limit=alim,
              margin=args.margin, scene=None if scene_at is None else scene_at(0.0),
              **_options(args))  # fmt: skip
    target = scripted_target(args.script, model.fk(q0), radius=args.radius, speed=args.speed,
                             jump=args.jump, dt=args.dt)  # fmt: skip
    mpc.step(q0, target(args.dt))  # load the compiled kernels before timing
    rec = simulate(mpc, q0, target, args.ticks, scene=scene_at)
    summary = _report(args, rec, mpc.horizon)
    if args.gif:
        from kinopt.viz.mpc import animate_simulation

        animate_simulation(model, rec, args.gif, scene=scene_at, bodies=mpc.bodies)
        wrote(args.gif)
    bad = summary["limit_violations"] + summary["collisions"] + summary["safe_stops"]
    return 0 if bad == 0 else 1


def _options(args: argparse.Namespace) -> dict[str, Any]:
    """--horizon and --time-budget where given (else the MPC's defaults)."""
    out: dict[str, Any] = {}
    if args.horizon is not None:
        out["horizon"] = args.horizon
    if args.time_budget is not None:
        out["time_budget"] = (
            None if args.time_budget.lower() == "none"
            else parse_list(args.time_budget, "--time-budget", 1)[0]
        )  # fmt: skip
    return out


def _report(args: argparse.Namespace, rec: Any, horizon: int) -> dict[str, float]:
    """Print the summary (or its JSON) and draw --plot; returns the summary."""
    summary: dict[str, float] = rec.summary(settle=min(0.5, 0.25 * args.ticks * args.dt))
    if args.json:
        print(json.dumps(summary))
    else:
        print(
            f"{int(summary['ticks'])} ticks of {args.dt * 1e3:g} ms, horizon {horizon}: "
            f"solve median {summary['median_ms']:.2f} ms, p99 {summary['p99_ms']:.2f} ms, "
            f"{summary['iterations']:.0f} iterations; tracking RMS "
            f"{summary['rms_position'] * 1e3:.3g} mm, {summary['rms_rotation']:.3g} rad; "
            f"{int(summary['limit_violations'])} limit violations, "
            f"{int(summary['collisions'])} collisions, {int(summary['safe_stops'])} safe stops"
            f"; hard rows within {summary['hard_error']:.1e}"
        )
    if args.save:
        from kinopt.formats.runfile import save_run

        save_run(args.save, rec.q, args.dt, f"MPC, {args.script}")
        wrote(args.save)
    if args.plot:
        from kinopt.viz.mpc import plot_simulation
        from kinopt.viz.planar import save_figure

        save_figure(plot_simulation(rec, title=f"MPC, {args.script}"), args.plot)
        wrote(args.plot)
    return summary


def _run_stack(args: argparse.Namespace) -> int:
    """``kinopt mpc --tasks FILE --follow TASK``: a whole robot's stack (module text)."""
    from kinopt import StackMPC, scripted_target, simulate
    from kinopt.formats.taskfile import load_task_file
    from kinopt.tasks import FrameTask

    for flag, given in (("--lengths", args.lengths), ("--urdf", args.urdf),
                        ("--obstacle", args.obstacle), ("--gif", args.gif)):  # fmt: skip
        if given:
            raise KinoptError(f"{flag} does not go with --tasks (the task file holds the robot; "
                              "--gif draws planar arms and chains)")  # fmt: skip
    if not args.follow:
        raise KinoptError("--tasks needs --follow TASK: a frame task of the file to move")
    spec = load_task_file(args.tasks)
    nv = spec.robot.nv
    mpc = StackMPC(spec.robot, tasks=spec.levels, dt=args.dt,
              velocity_limit=_per_joint(args.velocity_limit, "--velocity-limit", nv),
              acceleration_limit=_per_joint(args.acceleration_limit, "--acceleration-limit", nv),
              **_options(args))  # fmt: skip
    scripts = {}
    for name in args.follow:
        task = mpc.stack.task(name)
        if not isinstance(task, FrameTask):
            raise KinoptError(f"--follow {name!r}: a frame task must follow, not {task!r}")
        scripts[name] = scripted_target(args.script, task.target.copy(), radius=args.radius,
                                        speed=args.speed, jump=args.jump, dt=args.dt)  # fmt: skip

    def target(t: float) -> dict[str, Any]:
        return {name: script(t) for name, script in scripts.items()}

    simulate(mpc, spec.q0, target, 2)  # load the compiled kernels before timing
    rec = simulate(mpc, spec.q0, target, args.ticks)
    summary = _report(args, rec, mpc.horizon)
    bad = summary["limit_violations"] + summary["safe_stops"]
    return 0 if bad == 0 and summary["hard_error"] <= mpc.hard_tol else 1


def _per_joint(text: str, name: str, n: int) -> Any:
    values = parse_list(text, name)
    if len(values) not in (1, n):
        raise KinoptError(f"{name} must have 1 or {n} values, got {len(values)}")
    return values[0] if len(values) == 1 else np.array(values)
