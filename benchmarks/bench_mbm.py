"""MotionBenchMaker's Panda problems with kinopt's defaults, beside OMPL's RRT-Connect.

For every problem (MoveIt scene and request, as VAMP ships them): kinopt's compiled
RRT-Connect alone (the time to a collision-free path, contact-free on the sphere model with
a discrete check, as OMPL's; then with its shortcuts, as OMPL's simplifier), then
kinopt.plan_path with its defaults (the Panda's fitted spheres, margin 1 cm as a
preference, budget 1 s), then the plan's time-optimal trajectory
(kinopt.planning.plan_trajectory: the URDF's velocity limits, each joint at full speed in
0.25 s). Every success is judged by coal on the URDF's collision
meshes at 50 points per stage (and on the trajectory's samples). Where the ``ompl`` wheel is
installed, OMPL's RRT-Connect with its simplifier runs on the same problems with the same
collision checker (the sphere model, contact-free), and the simplified path it returns is
judged by coal the same way. Per scene family: success, median and 95th-percentile times.

    python benchmarks/bench_mbm.py /work/shared/mbm/panda [--per-family 10] [--ompl-matched]

OMPL checks a motion at its default resolution (1 % of the joint space's extent: 0.13 rad
on the Panda, kinopt 0.05 rad); ``--ompl-matched`` runs it a second time at kinopt's.

Times are kinopt's solve clock (perf_counter less compilation), one process, one core.
"""

from __future__ import annotations

import argparse
import itertools
import platform
from collections import defaultdict
from pathlib import Path

import numpy as np
from mbm import MeshOracle, problems

import kinopt
from kinopt._jit import solve_clock
from kinopt.collision import ChainBodies, Scene
from kinopt.errors import KinoptError
from kinopt.models.urdf import urdf_velocity_limits
from kinopt.planning import plan_trajectory
from kinopt.planning.sampling import (
    MAX_NODES,
    RESOLUTION,
    SHORTCUTS,
    STEP,
    chain_rrt_connect,
    validity_args,
)


def path_clearance(oracle: MeshOracle, path: np.ndarray, obstacles: list) -> float:
    """The least clearance [m] coal finds along a path, at 50 points per segment."""
    return min(oracle.clearance(a + t * (b - a), obstacles) for a, b in itertools.pairwise(path)
               for t in np.linspace(0.0, 1.0, 50, endpoint=False))  # fmt: skip


def pct(values: list[float], q: float) -> float:
    return float(np.percentile(values, q)) if values else float("nan")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("folder", type=Path)
    ap.add_argument("--per-family", type=int, default=None, help="problems per family")
    ap.add_argument("--no-ompl", action="store_true")
    ap.add_argument("--ompl-matched", action="store_true",
                    help="also run OMPL with its motion check every RESOLUTION rad, as "
                    "kinopt's (its default checks every 1 %% of the space's extent)")  # fmt: skip
    ap.add_argument("--only", default="", help="comma-separated family/scene names, e.g. "
                    "cage/scene0018 (default: every problem)")  # fmt: skip
    args = ap.parse_args()
    urdf, srdf = args.folder / "panda.urdf", args.folder / "panda.srdf"
    chain = kinopt.SerialChain.from_urdf(urdf, base_link="panda_link0", tip_link="panda_hand")
    bodies = ChainBodies.for_chain(chain, srdf=srdf)
    velocity = urdf_velocity_limits(urdf, chain.joint_names)
    oracle = MeshOracle(urdf)
    try:
        if args.no_ompl:
            raise ImportError
        from ompl_peer import rrtconnect, sphere_checker
    except ImportError:
        rrtconnect = None
    # OMPL's runs: its default motion-check resolution, and (--ompl-matched) kinopt's
    # RESOLUTION as the fraction of the joint space's extent OMPL takes
    extent = float(np.linalg.norm(chain.upper - chain.lower))
    ompl_runs: list[tuple[str, float | None]] = [("ompl", None)]
    if args.ompl_matched:
        ompl_runs.append(("matched", RESOLUTION / extent))
    rows: dict[str, list[dict[str, float]]] = defaultdict(list)
    warm = False
    for family, name, obstacles, start, goal in problems(args.folder, chain.joint_names,
                                                         args.per_family):  # fmt: skip
        if args.only and f"{family}/{name}" not in args.only.split(","):
            continue
        scene = Scene(obstacles)
        row: dict[str, float] = {}
        # the compiled RRT-Connect alone (contact-free on the sphere model, a discrete check
        # every 0.05 rad as OMPL's): the time to a collision-free path, beside OMPL's
        free = bodies.kernel_data(scene, 0.0, True)
        vargs = validity_args(bodies, free)
        t0 = solve_clock()  # (the same seed: the same path found, then shortened)
        chain_rrt_connect(vargs, start, goal, chain.lower, chain.upper, STEP, RESOLUTION,
                          MAX_NODES, 0, 0, 0)  # fmt: skip
        row["found_s"] = solve_clock() - t0
        t0 = solve_clock()
        found, ok = chain_rrt_connect(vargs, start, goal, chain.lower, chain.upper, STEP,
                                      RESOLUTION, MAX_NODES, 0, SHORTCUTS, 0)  # fmt: skip
        row["rrt_s"] = solve_clock() - t0
        row["rrt_ok"] = float(ok)
        if ok:
            row["rrt_coal"] = path_clearance(oracle, found, obstacles)
        # the meshes' verdict on the endpoints (every MBM problem's are collision-free)
        row["ends_coal"] = min(oracle.clearance(start, obstacles),
                               oracle.clearance(goal, obstacles))  # fmt: skip
        try:
            if not warm:  # a first solve loads the kernels (not timed)
                kinopt.plan_path(chain, start, goal, scene=scene, collision=bodies)
                warm = True
            t0 = solve_clock()
            plan: kinopt.MotionPlan | None = kinopt.plan_path(chain, start, goal, scene=scene,
                                                              collision=bodies)  # fmt: skip
            t1 = solve_clock()
            outcome = "ok" if plan.success else str(plan.status)
        except KinoptError as refused:  # (an endpoint refused as in collision)
            plan, t1, outcome = None, solve_clock(), f"refused: {refused}"
        row["refused"] = float(plan is None)
        row["ok"] = float(plan is not None and plan.success)
        row["plan_s"] = t1 - t0
        if plan is not None and plan.success:
            traj = plan_trajectory(chain, plan.path, velocity, velocity / 0.25, scene=scene,
                                   collision=bodies)  # fmt: skip
            row["traj_s"] = solve_clock() - t0
            row["duration"] = traj.duration
            row["energy"] = plan.energy
            worst = path_clearance(oracle, plan.path, obstacles)
            for q in traj.positions[:: max(1, len(traj.positions) // 100)]:
                worst = min(worst, oracle.clearance(q, obstacles))
            row["coal"] = worst
        if rrtconnect is not None:
            valid = sphere_checker(bodies, free)
            for key, resolution in ompl_runs:
                found = rrtconnect(valid, chain.lower, chain.upper, start, goal, 10.0,
                                   resolution=resolution)  # fmt: skip
                row[f"{key}_ok"] = float(found is not None)
                if found is not None:
                    row[f"{key}_s"], row[f"{key}_simplified_s"] = found[0], found[1]
                    row[f"{key}_coal"] = path_clearance(oracle, found[2], obstacles)
        rows[family].append(row)
        judged = f", coal {1000 * row['coal']:.2f} mm" if "coal" in row else ""
        print(f"{family} {name}: kinopt {outcome} {1000 * row['plan_s']:.1f} ms{judged}",
              flush=True)  # fmt: skip
    print(f"\n# kinopt {kinopt.__version__}, Python {platform.python_version()}, "
          f"{platform.machine()}, one process\n")  # fmt: skip
    head = ("| family | RRT-Connect solved | path found median / p95 ms | + shortcuts median / "
            "p95 ms | RRT paths coal finds "
            "colliding | plan_path solved | plan median / p95 ms | + trajectory median / p95 ms "
            "| coal-colliding plans | refused endpoints (mesh-free) | duration median s |"
            )  # fmt: skip
    if rrtconnect is not None:
        head += (" OMPL solved | OMPL paths coal finds colliding | OMPL median / p95 ms | "
                 "OMPL simplified median ms |")  # fmt: skip
        if args.ompl_matched:
            head += (f" OMPL at {RESOLUTION:g} rad solved | coal-colliding | median / p95 "
                     "ms | simplified median ms |")  # fmt: skip
    print(head)
    print("|" + "---|" * (head.count("|") - 1))
    everything: list[dict[str, float]] = []
    for family in [*sorted(rows), "all"]:
        mine = everything if family == "all" else rows[family]
        if family != "all":
            everything += mine
        ok = [r for r in mine if r["ok"]]
        plan_ms = [1000 * r["plan_s"] for r in ok]
        traj_ms = [1000 * r["traj_s"] for r in ok]
        bad = sum(r["coal"] < 0.0 for r in ok)
        durations = [r["duration"] for r in ok]
        refused = sum(r["refused"] > 0 for r in mine)
        free_ends = sum(r["refused"] > 0 and r["ends_coal"] >= 0.0 for r in mine)
        rrt = [r for r in mine if r["rrt_ok"]]
        rrt_ms = [1000 * r["rrt_s"] for r in rrt]
        found_ms = [1000 * r["found_s"] for r in rrt]
        line = (f"| {family} | {len(rrt)} / {len(mine)} | {pct(found_ms, 50):.2f} / "
                f"{pct(found_ms, 95):.2f} | {pct(rrt_ms, 50):.2f} / {pct(rrt_ms, 95):.2f} | "
                f"{sum(r['rrt_coal'] < 0 for r in rrt)} ")
        line += (f"| {len(ok)} / {len(mine)} | {pct(plan_ms, 50):.1f} / "
                f"{pct(plan_ms, 95):.1f} | {pct(traj_ms, 50):.1f} / {pct(traj_ms, 95):.1f} | "
                f"{bad} | {refused} ({free_ends}) | {pct(durations, 50):.2f} |")  # fmt: skip
        if rrtconnect is not None:
            for key, _ in ompl_runs:
                found = [r for r in mine if r.get(f"{key}_ok")]
                o_ms = [1000 * r[f"{key}_s"] for r in found]
                s_ms = [1000 * r[f"{key}_simplified_s"] for r in found]
                hits = sum(r[f"{key}_coal"] < 0.0 for r in found)
                line += (f" {len(found)} / {len(mine)} | {hits} | {pct(o_ms, 50):.1f} / "
                         f"{pct(o_ms, 95):.1f} | {pct(s_ms, 50):.1f} |")  # fmt: skip
        print(line)


if __name__ == "__main__":
    main()
