"""All IK solutions of 6-joint arms by subproblem decomposition, side by side in one run:
kinopt's ``IKSolver(chain, method="analytic")``, ik-geo (Rust, IK-Geo's authors) and EAIK
(C++), with kinopt's default LM (one solution) beside them.

    python benchmarks/bench_analytic_ik.py --targets 10000

(and the 7-joint arms, --seven: see :func:`seven`)
Protocol (TRAC-IK's): seeded random configurations within the limits (a joint without limits
within [-pi, pi]) give the target poses (kinopt's FK of the URDF chain, tool frame
included); the solvers take each target in turn, each one call timed alone (the Python call
included; the target already in the library's own input form, its answer read after the
clock stops), median and mean over the targets ("interleaved": the solvers in turn on each
target, the checks below between calls; "in a row": each solver over all targets, one call
after another, nothing between). Every returned solution is checked here with
kinopt's FK: a solution is *exact* when within 1e-10 m and 1e-10 rad of the target; the
worst error is over the exact ones; "source found": the configuration the target came from
is among the solutions (modulo 2 pi). The peers get the chain as its product-of-exponentials
form (kinopt.analytic.structure.poe_chain, the URDF's offsets and tool frame exact; the
target's rotation right-multiplied by the tool's inverse rotation, as they take an identity
tool), ik-geo with the points on the wrist axes moved to their meeting point (its spherical-
wrist solvers need p45 = p56 = 0). Solution counts: kinopt's without the joint limits (the
peers do not apply limits) and within them."""

from __future__ import annotations

import argparse
import platform
import sys
import time
from collections.abc import Callable
from importlib import metadata
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

import kinopt
from kinopt.analytic.solver import AnalyticIK
from kinopt.analytic.structure import PoeChain, meeting_point, poe_chain

sys.path.insert(0, str(Path(__file__).parents[1] / "tests"))
from robots import CHAINS, urdf_path

EXACT = 1e-10


def errors(chain: kinopt.SerialChain, q: np.ndarray, target: np.ndarray) -> tuple[float, float]:
    pose = chain.fk(q)
    return float(np.linalg.norm(pose[:3, 3] - target[:3, 3])), kinopt.rotation_angle(pose, target)


def remodel(poe: PoeChain, family: str) -> PoeChain:
    """The POE form with the points of meeting axes at their meeting point (ik-geo's)."""
    o = poe.o.copy()
    if family == "spherical wrist":
        c = meeting_point(poe, 3, 4, 1e-5)
        o[3] = o[4] = o[5] = c
        s = meeting_point(poe, 0, 1, 1e-5)
        if s is not None:
            o[0] = o[1] = s
    return PoeChain.from_axes(poe.h, o, poe.tip)


class Solver(NamedTuple):
    """prepare(target) -> the call's arguments (not timed: each library's own input form);
    call(*arguments) (timed); collect(what call returned) -> list of q (not timed)."""

    prepare: Callable[[np.ndarray], tuple[Any, ...]]
    call: Callable[..., Any]
    collect: Callable[[Any], list[np.ndarray]]


def peers(chain: kinopt.SerialChain, family: str) -> dict[str, Solver]:
    """name -> Solver returning every candidate q (exact or least squares)."""
    out: dict[str, Solver] = {}
    poe = poe_chain(chain)
    rt = poe.tip[:3, :3]
    try:
        import ik_geo

        geo = remodel(poe, family)
        # (UR arms: its three-parallel solver with axes 1-2 and 5-6 intersecting; its general
        # three_parallel returned only least-squares answers here, 0.56-0.75 m off)
        make = ik_geo.Robot.three_parallel_two_intersecting if family == "three parallel" else (
            ik_geo.Robot.spherical_two_intersecting)  # fmt: skip
        robot = make(geo.h.tolist(), geo.p.tolist())
        out[f"ik-geo {metadata.version('ik-geo')}"] = Solver(
            # (it reads the rows as columns; an identity tool: the tool's rotation taken off)
            lambda t: ((t[:3, :3] @ rt.T).T.tolist(), t[:3, 3].tolist()),
            robot.get_ik,
            lambda sols: [np.array(q) for q, _ in sols],
        )
    except ImportError:
        pass
    try:
        from eaik.IK_HP import HPRobot

        eaik = HPRobot(poe.h, poe.p)

        def eaik_target(t: np.ndarray) -> tuple[np.ndarray]:
            pose = t.copy()
            pose[:3, :3] = t[:3, :3] @ rt.T
            return (pose,)

        out[f"EAIK {metadata.version('eaik')} ({eaik.getKinematicFamily()})"] = Solver(
            eaik_target, eaik.IK, lambda sol: [np.asarray(q) for q in sol.Q]
        )
    except ImportError:
        pass
    return out


def in_row(call: Callable[..., Any], inputs: list[tuple[Any, ...]]) -> float:
    """The median [us] of ``call`` over the inputs, one call after another."""
    times = []
    for args in inputs:
        start = time.perf_counter()
        call(*args)
        times.append(time.perf_counter() - start)
    return float(np.median(times)) * 1e6


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--targets", type=int, default=10_000)
    parser.add_argument("--robots", default="ur5,ur10,kinova")
    parser.add_argument("--seven", default="panda,xarm7", help="7-joint robots (from seeds)")
    args = parser.parse_args()
    print(f"- kinopt {kinopt.__version__}; {platform.machine()}, Python "
          f"{platform.python_version()}; {args.targets} targets per robot\n")  # fmt: skip
    print("| robot (structure) | solver | median interleaved [us] | mean interleaved [us] | "
          "median in a row [us] | source found | exact solutions / target (mean) | "
          "worst error [m / rad] |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|")
    rng = np.random.default_rng(7)
    for name in filter(None, args.robots.split(",")):
        _, base, tip = CHAINS[name]
        chain = kinopt.SerialChain.from_urdf(urdf_path(name), base_link=base, tip_link=tip)
        family = str(AnalyticIK(chain).structure.family)
        lo = np.where(np.isfinite(chain.lower), chain.lower, -np.pi)
        hi = np.where(np.isfinite(chain.upper), chain.upper, np.pi)
        qs = rng.uniform(lo, hi, size=(args.targets, chain.n))
        targets = [np.ascontiguousarray(chain.fk(q)) for q in qs]
        q0 = chain.default_start()
        solver = kinopt.IKSolver(chain, method="analytic")
        lm = kinopt.IKSolver(chain)
        solvers: dict[str, Solver] = {
            "kinopt analytic (all, in limits)": Solver(
                lambda t, q=q0: (t, q), solver.solve, lambda res: list(res.solutions)
            ),
        }
        solvers.update(peers(chain, family))
        solvers["kinopt LM, defaults (one)"] = Solver(
            lambda t, q=q0: (t, q), lm.solve, lambda res: [res.q]
        )
        census = AnalyticIK(chain, limits=False)  # (kinopt's count without limits: not timed)
        before = [len(census.solve(t, q0)) for t in targets]
        times: dict[str, list[float]] = {label: [] for label in solvers}
        found = dict.fromkeys(solvers, 0)
        counts: dict[str, list[int]] = {label: [] for label in solvers}
        worst = {label: [0.0, 0.0] for label in solvers}
        for solve in solvers.values():  # (loads the compiled code)
            solve.call(*solve.prepare(targets[0]))
        for q, t in zip(qs, targets, strict=True):
            for label, solve in solvers.items():  # (in turn on each target: same conditions)
                inputs = solve.prepare(t)
                start = time.perf_counter()
                raw = solve.call(*inputs)
                times[label].append(time.perf_counter() - start)
                exact = 0
                for s in solve.collect(raw):
                    ep, er = errors(chain, s, t)
                    if ep <= EXACT and er <= EXACT:
                        exact += 1
                        worst[label] = [max(worst[label][0], ep), max(worst[label][1], er)]
                        if np.abs(np.angle(np.exp(1j * (s - q)))).max() <= 1e-6:
                            found[label] += 1
                counts[label].append(exact)
        in_a_row = {label: in_row(solve.call, [solve.prepare(t) for t in targets])
                    for label, solve in solvers.items()}  # fmt: skip
        for label in solvers:
            mean = f"{np.mean(counts[label]):.2f}"
            if label.startswith("kinopt analytic"):
                mean = f"{np.mean(before):.2f} without limits, {mean} in them"
            print(f"| {name} ({family}) | {label} | {np.median(times[label]) * 1e6:.1f} | "
                  f"{np.mean(times[label]) * 1e6:.1f} | {in_a_row[label]:.1f} | "
                  f"{100 * found[label] / len(qs):.2f}% | "
                  f"{mean} | {worst[label][0]:.1e} / {worst[label][1]:.1e} |")  # fmt: skip

    seven(args.seven.split(",") if args.seven else [], args.targets)


def seven(robots: list[str], count: int) -> None:
    """7-joint arms, TRAC-IK's protocol from random seeds: kinopt's analytic method (the held
    joint searched, LM where the search finds nothing) against kinopt's default LM, each
    target in turn, one solution each."""
    if not robots:
        return
    print(f"\n7-joint arms, {count} targets, each from a random seed within the limits:\n")
    print("| robot | solver | success | median interleaved [us] | mean [us] | p99 [us] | "
          "median in a row [us] | worst error [m / rad] |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|")
    rng = np.random.default_rng(11)
    for name in robots:
        _, base, tip = CHAINS[name]
        chain = kinopt.SerialChain.from_urdf(urdf_path(name), base_link=base, tip_link=tip)
        qs = rng.uniform(chain.lower, chain.upper, size=(count, chain.n))
        seeds = rng.uniform(chain.lower, chain.upper, size=(count, chain.n))
        targets = [np.ascontiguousarray(chain.fk(q)) for q in qs]
        solvers = {
            "kinopt analytic (held joint searched)": kinopt.IKSolver(chain, method="analytic"),
            "kinopt LM, defaults": kinopt.IKSolver(chain),
        }
        for solver in solvers.values():  # (loads the compiled code, LM's fallback too)
            solver.solve(targets[0], seeds[0])
            solver.solve(kinopt.pose([5.0, 0.0, 0.0]), seeds[0])
        times: dict[str, list[float]] = {label: [] for label in solvers}
        wins = dict.fromkeys(solvers, 0)
        worst = {label: [0.0, 0.0] for label in solvers}
        for t, q0 in zip(targets, seeds, strict=True):
            for label, solver in solvers.items():
                start = time.perf_counter()
                res = solver.solve(t, q0)
                times[label].append(time.perf_counter() - start)
                if res.success:
                    wins[label] += 1
                    ep, er = errors(chain, res.q, t)
                    worst[label] = [max(worst[label][0], ep), max(worst[label][1], er)]
        in_a_row = {label: in_row(solver.solve, list(zip(targets, seeds, strict=True)))
                    for label, solver in solvers.items()}  # fmt: skip
        for label in solvers:
            us = np.array(times[label]) * 1e6
            print(f"| {name} | {label} | {100 * wins[label] / count:.2f}% | {np.median(us):.1f} | "
                  f"{us.mean():.1f} | {np.percentile(us, 99):.1f} | {in_a_row[label]:.1f} | "
                  f"{worst[label][0]:.1e} / {worst[label][1]:.1e} |")  # fmt: skip


if __name__ == "__main__":
    main()
