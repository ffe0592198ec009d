"""The whole-robot MPC (kinopt.StackMPC(robot, tasks=...)) on Talos and G1: both hands following
moving targets with the feet held and the centre of mass over the support polygon.

    python benchmarks/bench_mpc_humanoid.py                 # the table of RESULTS.md
    python benchmarks/bench_mpc_humanoid.py --ticks 500     # quicker

Protocol: kinopt.simulate (a kinematic model: q <- q (+) v dt on the floating base) from the
half-sitting (Talos) or standing (G1) configuration; the stack of bench_tasks.py's
humanoids: level 1 both soles' 6-D poses and the centre of mass over their support polygon
(hard: equality and inequality constraints at every stage), level 2 both hands' 6-D poses
(the left on a 10 cm circle, the right on a 10 cm figure eight, both at ``--speed`` m/s,
their next N points predicted), level 3 the posture. The controller's defaults (horizon 3,
dt 10 ms, time budget 8 ms: a 100 Hz loop) and a horizon of 5 beside them. Figures:
solve time per tick as simulate measures it (the step call), tracking RMS after 0.5 s (the
worse hand of each tick), the largest hard-row error after any tick (the soles' pose
errors, the centre of mass outside its polygon) [m, rad], joint-limit violations, safe
stops, how far the base moved. Warm against cold: the same states re-planned with no time
budget from the shifted previous plan and from the braking plan (a fresh controller). One
core (the compiled solve is single-threaded).
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import time
from collections.abc import Callable
from importlib import metadata
from pathlib import Path

import numpy as np

import kinopt
from kinopt.tasks import FrameTask

sys.path.insert(0, str(Path(__file__).parent))
from bench_tasks import HUMANOIDS, ROBOTS_DIR, humanoid_stack, humanoid_start


def setup(name: str) -> tuple[kinopt.Robot, np.ndarray, list, tuple[str, str]]:
    path, feet, hands = HUMANOIDS[name]
    robot = kinopt.Robot.from_urdf(ROBOTS_DIR / path, floating_base=True)
    q = humanoid_start(name, robot)
    stack = humanoid_stack(robot, q, feet, hands, q)
    stack[1] = [FrameTask(h, robot.frame_pose(q, h), name=f"hand{i}") for i, h in enumerate(hands)]
    return robot, q, stack, hands


def both_hands(left: Callable, right: Callable) -> Callable[[float], dict]:
    """t -> the two hands' targets, as kinopt.simulate passes them."""
    return lambda t: {"hand0": left(t), "hand1": right(t)}


def predicted(target: Callable[[float], dict], k: int, mpc: kinopt.MPC) -> dict:
    """The targets of tick k's N stages, {hand: N poses}."""
    stages = [target((k + i + 1) * mpc.dt) for i in range(mpc.horizon)]
    return {key: [s[key] for s in stages] for key in stages[0]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ticks", type=int, default=3000)
    parser.add_argument("--speed", type=float, default=0.2)
    args = parser.parse_args()
    print(f"- kinopt {kinopt.__version__}, numpy {metadata.version('numpy')}, numba "
          f"{metadata.version('numba')}; {platform.machine()}, {os.cpu_count()} cores, "
          f"Python {platform.python_version()}\n")  # fmt: skip
    print("| robot (nv) | horizon | ticks | median / p99 / max [ms] | iterations | RMS [mm] | "
          "RMS [mrad] | hard rows, worst [m] | limit violations | safe stops | base moved "
          "[mm] |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    warm_lines = []
    for name in ("talos", "g1"):
        robot, q0, stack, hands = setup(name)
        left = kinopt.scripted_target("circle", robot.frame_pose(q0, hands[0]), radius=0.1,
                                      speed=args.speed)  # fmt: skip
        right = kinopt.scripted_target("figure8", robot.frame_pose(q0, hands[1]), radius=0.1,
                                       speed=args.speed)  # fmt: skip

        target = both_hands(left, right)
        for horizon in (None, 5):
            options = {} if horizon is None else {"horizon": horizon}
            mpc = kinopt.StackMPC(robot, tasks=stack, **options)
            kinopt.simulate(mpc, q0, target, 20)  # load the compiled kernels
            rec = kinopt.simulate(mpc, q0, target, args.ticks)
            s = rec.summary(settle=0.5)
            ms = rec.solve_time * 1e3
            moved = np.linalg.norm(rec.q[:, :3] - q0[:3], axis=1).max()
            print(f"| {name} ({robot.nv}) | {mpc.horizon}{'' if horizon else ' (default)'} | "
                  f"{int(s['ticks'])} | {np.median(ms):.2f} / {np.percentile(ms, 99):.2f} / "
                  f"{ms.max():.2f} | {s['iterations']:.0f} | {s['rms_position'] * 1e3:.3f} | "
                  f"{s['rms_rotation'] * 1e3:.3f} | {s['hard_error']:.1e} | "
                  f"{s['limit_violations']:.0f} | {s['safe_stops']:.0f} | "
                  f"{moved * 1e3:.1f} |")  # fmt: skip
            if horizon is not None:
                continue
            free = kinopt.StackMPC(robot, tasks=stack, time_budget=None)
            warm_it, cold_it, warm_t, cold_t = [], [], [], []
            for k in range(100, min(args.ticks, 1100), 10):
                preds = predicted(target, k, mpc)
                free.reset()
                for j in range(k - 3, k):
                    free.step((rec.q[j], rec.v[j]), predicted(target, j, mpc))
                a = time.perf_counter()
                warm_it.append(free.step((rec.q[k], rec.v[k]), preds).nit)
                warm_t.append(time.perf_counter() - a)
                free.reset()
                a = time.perf_counter()
                cold_it.append(free.step((rec.q[k], rec.v[k]), preds).nit)
                cold_t.append(time.perf_counter() - a)
            warm_lines.append(
                f"- {name}: {len(warm_it)} states, mean iterations {np.mean(warm_it):.2f} warm "
                f"against {np.mean(cold_it):.2f} cold; median tick {np.median(warm_t) * 1e3:.2f} "
                f"against {np.median(cold_t) * 1e3:.2f} ms "
                f"({np.median(cold_t) / np.median(warm_t):.2f}x)"
            )
    print("\nWarm against cold (the default horizon, no time budget):\n")
    print("\n".join(warm_lines))


if __name__ == "__main__":
    main()
