"""The receding-horizon controller (kinopt.MPC) on the Panda: a 6-D pose target on a 0.2 m
circle at 0.5 m/s and on a random walk, a 10 cm sphere crossing the workspace, and a 0.3 m
jump; per-tick solve time, tracking, limit margins, clearances; warm against cold starts.

    python benchmarks/bench_mpc.py                  # the tables of RESULTS.md
    python benchmarks/bench_mpc.py --ticks 2000     # quicker

Protocol: kinopt.simulate (a kinematic model: q <- q + v dt), the MPC's defaults (horizon
10, dt 10 ms, time budget 1.5 ms per tick), the Panda's velocity and acceleration limits
(franka's datasheet: 2.175 / 2.61 rad/s, 15 7.5 10 12.5 15 20 20 rad/s^2), margin 1 cm on
the URDF collision spheres; the controller sees the target's next 10 points of its script
and the sphere's (predicted), or the target and sphere of the tick held over the horizon
(held). Tracking RMS after the first 0.5 s; solve time of each tick as simulate measures
it (the step call); one core. Collisions: the spheres' distances (NumPy) below 0, and the
exact distance of the real collision meshes (coal, placed by Pinocchio) after every tick.
Warm against cold: the same states re-planned, with no time budget, from the shifted
previous plan (the controller's own next tick) and from rest (after reset()).
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
from importlib import metadata
from pathlib import Path

import numpy as np

import kinopt

sys.path.insert(0, str(Path(__file__).parents[1] / "tests"))
from coal_oracle import panda_clearance
from robots import CHAINS, urdf_path

DT = kinopt.MPC.__init__.__kwdefaults__["dt"]  # the defaults, measured
HORIZON = kinopt.MPC.__init__.__kwdefaults__["horizon"]
Q0 = np.array([0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.8])
VLIM = [2.175] * 4 + [2.61] * 3
ALIM = [15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0]


def crossing_sphere(t: float) -> kinopt.Scene:
    """A 10 cm sphere crossing the workspace along +y at 0.1 m/s, sweeping back and forth
    every 12 s, past the circling hand."""
    phase = (t % 24.0) / 12.0
    y = -0.6 + 1.2 * (phase if phase <= 1.0 else 2.0 - phase)
    return kinopt.Scene([{"type": "sphere", "center": [0.55, y, 0.25], "radius": 0.1}])


def panda_chain() -> kinopt.SerialChain:
    """The Panda of example-robot-data, base to hand TCP."""
    _, base, tip = CHAINS["panda"]
    return kinopt.SerialChain.from_urdf(urdf_path("panda"), base_link=base, tip_link=tip)


def controller(panda: kinopt.SerialChain, **options: object) -> kinopt.MPC:
    """The benchmark's controller: the MPC's defaults (horizon 10, dt 10 ms, the 1.5 ms time
    budget) but the Panda's limits and the crossing sphere."""
    return kinopt.MPC(panda, velocity_limit=VLIM, acceleration_limit=ALIM,
                      scene=crossing_sphere(0.0), **options)  # type: ignore[arg-type]  # fmt: skip


def row(name: str, s: dict[str, float], mesh: float) -> str:
    return (f"| {name} | {int(s['ticks'])} | {s['median_ms']:.2f} | {s['p99_ms']:.2f} | "
            f"{s['iterations']:.0f} | {1e3 * s['rms_position']:.2f} | {s['rms_rotation']:.4f} | "
            f"{int(s['limit_violations'])} | {int(s['collisions'])} | {1e3 * mesh:.1f} | "
            f"{int(s['safe_stops'])} |")  # fmt: skip


def mesh_clearance(rec: kinopt.SimulationRecord) -> float:
    """The smallest exact distance [m] (coal, the Panda's real collision meshes) over the
    run from the arm after each tick to the sphere where it then is."""
    return min(
        panda_clearance(rec.q[k + 1], crossing_sphere(rec.t[k] + DT).obstacles)
        for k in range(rec.t.shape[0])
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ticks", type=int, default=10_000)
    args = parser.parse_args()
    panda = panda_chain()
    start = panda.fk(Q0)
    print(f"- kinopt {kinopt.__version__}, numpy {metadata.version('numpy')}, numba "
          f"{metadata.version('numba')}, coal {metadata.version('coal')}; "
          f"{platform.machine()}, {os.cpu_count()} cores, Python "
          f"{platform.python_version()}\n")  # fmt: skip
    print(
        "| run | ticks | median [ms] | p99 [ms] | iterations | RMS [mm] | RMS [rad] | limit "
        "violations | collisions (spheres) | closest mesh distance [mm] | safe stops |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    mpc = controller(panda)
    mpc.step(Q0, start)  # load the compiled kernels
    records = {}
    limited: list[str] = []
    for kind in ("circle", "random_walk"):
        target = kinopt.scripted_target(kind, start, radius=0.2, speed=0.5, dt=DT, seed=1)
        for predict in (True, False):
            rec = kinopt.simulate(mpc, Q0, target, args.ticks, scene=crossing_sphere,
                                  predict=predict)  # fmt: skip
            if predict:
                records[kind] = (rec, target)
            seen = "sphere predicted" if predict else "sphere held (not predicted)"
            print(row(f"{kind}, {seen}", rec.summary(settle=0.5), mesh_clearance(rec)))
            off = rec.position_error > 5e-3
            limited.append(f"{kind}, {seen}: {100 * off.mean():.1f} % of the ticks above 5 mm, "
                           f"{100 * (rec.acceleration_margin[off] < 1e-3).mean():.0f} % of them "
                           "at the acceleration limit")  # fmt: skip
    # (0.3 m along +x leaves the Panda's reach with the hand's orientation held; along +y not)
    jump = kinopt.scripted_target("jump", start, jump=[0.0, 0.3, 0.0], jump_time=0.5, dt=DT)
    rec = kinopt.simulate(mpc, Q0, jump, 200, predict=False)  # unforeseen: seen as it happens
    print(row("0.3 m jump along y at 0.5 s, unforeseen (sphere far)", rec.summary(settle=0.0),
              np.inf))  # fmt: skip
    late = rec.t >= 0.5
    back = np.flatnonzero(late & (rec.position_error <= 5e-3))
    settle = [t for t in rec.t[back] if (rec.position_error[(rec.t >= t)] <= 5e-3).all()]
    print("\n" + "\n".join(f"- {line}" for line in limited))
    print(f"\nAfter the 0.3 m jump at 0.5 s: back within 5 mm (and staying) after "
          f"{(settle[0] - 0.5 if settle else float('nan')):.2f} s.")  # fmt: skip
    rec, target = records["circle"]
    free = controller(panda, time_budget=None)  # iterations to convergence, not to the clock
    free.step(Q0, start)
    warm, cold = [], []
    for k in range(100, min(args.ticks, 2100), 10):
        preds = [target((k + i + 1) * DT) for i in range(HORIZON)]
        world = [crossing_sphere((k + i + 1) * DT) for i in range(HORIZON)]
        free.reset()
        for j in range(k - 3, k):
            free.step((rec.q[j], rec.v[j]), [target((j + i + 1) * DT) for i in range(HORIZON)],
                      [crossing_sphere((j + i + 1) * DT) for i in range(HORIZON)])  # fmt: skip
        warm.append(free.step((rec.q[k], rec.v[k]), preds, world).nit)
        free.reset()
        cold.append(free.step((rec.q[k], rec.v[k]), preds, world).nit)
    print(f"Warm against cold (circle, {len(warm)} states, no time budget): mean iterations "
          f"{np.mean(warm):.2f} against {np.mean(cold):.2f} "
          f"({np.mean(cold) / np.mean(warm):.2f}x).")  # fmt: skip


if __name__ == "__main__":
    main()
