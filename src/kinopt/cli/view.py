"""``kinopt view``: the live viewer in the browser (drag the target, the robot follows)."""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np

from kinopt.cli._args import add_model_options, model_from_args, parse_list
from kinopt.errors import KinoptError

HELP = "a live 3-D viewer in the browser: drag the target, the robot follows"
DESCRIPTION = """\
Serve a local page (http://127.0.0.1:PORT/ by default; nothing is fetched from the internet)
that draws the robot with its visual meshes and a red target: drag the target's gizmo and
every move is solved by IK, the robot following. Runs until Ctrl-C. Needs tornado and
pycollada (pip install tornado pycollada; the `viewer` extra: pip install 'kinopt[viewer]',
or pip install -e '.[viewer]' in a clone).

  kinopt view --lengths 3,2,1,1
  kinopt view --lengths 3,2,1,1 --scene scene.json --margin 0.05
  kinopt view --urdf panda.urdf --base panda_link0 --tip panda_hand_tcp --port 8080 --open
  kinopt view --tasks humanoid.toml      # a whole robot's stack: drag any frame task's target
  kinopt mpc --lengths 3,2,1,1 --script circle --radius 1 --save run.npz
  kinopt view --lengths 3,2,1,1 --play run.npz   # play a saved run back (a time slider)"""


def add_parser(sub: Any) -> None:
    """Register the subcommand."""
    p = sub.add_parser(
        "view", help=HELP, description=DESCRIPTION, formatter_class=argparse.RawTextHelpFormatter
    )
    add_model_options(p, restarts=None)
    p.add_argument("--tasks", metavar="FILE", help="a task file (as `kinopt solve` reads): a "
                   "whole robot, a target per frame task")  # fmt: skip
    p.add_argument("--q0", help="start configuration (default 0.3 rad each / the chain's start)")
    p.add_argument("--scene", metavar="FILE", help="obstacles (a scene JSON or MoveIt YAML "
                   "file): drawn, and every drag solved clear of them")  # fmt: skip
    p.add_argument("--margin", type=float, default=0.01, help="clearance kept from the scene [m]")
    p.add_argument("--play", metavar="FILE", help="a run to play back behind a time slider (a "
                   ".npz of `kinopt plan`, `track` or `mpc` --save) of the same model")  # fmt: skip
    p.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1)")
    p.add_argument("--port", type=int, default=0, help="port (default: a free one)")
    p.add_argument("--open", action="store_true", help="open the page in the default browser")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run ``kinopt view``; returns the exit code (0 after Ctrl-C)."""
    from kinopt.viewer import Viewer

    options: dict[str, Any] = {} if args.restarts is None else {"restarts": args.restarts}
    if args.tasks:
        from kinopt.formats.taskfile import load_task_file

        for flag, given in (("--lengths", args.lengths), ("--urdf", args.urdf),
                            ("--scene", args.scene), ("--q0", args.q0)):  # fmt: skip
            if given:
                raise KinoptError(f"{flag} does not go with --tasks (the file holds the robot)")
        spec = load_task_file(args.tasks)
        viewer = Viewer(spec.robot, tasks=spec.levels, q0=spec.q0, host=args.host,
                        port=args.port, **{**spec.options, **options})  # fmt: skip
    else:
        model = model_from_args(args)
        q0 = np.array(parse_list(args.q0, "--q0", model.n)) if args.q0 else None
        if args.scene:
            from kinopt import Scene

            options.update(scene=Scene.load(args.scene), margin=args.margin)
        viewer = Viewer(model, q0=q0, host=args.host, port=args.port, **options)
    if args.play:
        from kinopt.formats.runfile import load_run

        qs, dt = load_run(args.play, viewer.q.shape[0])
        viewer.play(qs, dt=dt)
    url = viewer.start()
    print(f"kinopt viewer at {url} (Ctrl-C to stop)", flush=True)
    if args.open:
        import webbrowser

        webbrowser.open(url)
    viewer.serve_forever()
    return 0
