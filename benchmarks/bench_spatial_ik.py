"""Spatial pose IK, the TRAC-IK protocol, side by side in one run.

Seeded random configurations within the limits give the target poses (their FK); every
solver starts from the same seed (a random configuration within the limits, or the mid-limit
pose with --seed-mode mid), gets a 5 ms budget, and succeeds when its answer is within
1e-5 m and 1e-4 rad of the target with the limits respected, checked here with kinopt's FK
(which equals Pinocchio's to 1e-12, tests/test_serial.py).

    python benchmarks/bench_spatial_ik.py --robot panda --targets 10000
    python benchmarks/bench_spatial_ik.py --robot ur5 --targets 10000

kinopt runs with its defaults (IKSolver(chain): LM, 5 ms, tol 1e-9 m and 1e-9 rad, stricter
than the check); --overhead prints only the breakdown of the Python cost of a solve.

Peers ([bench] extra): TRAC-IK (pytracik, C++), Robotics Toolbox's C++ ik_LM, Pinocchio
(a damped-least-squares loop written in Python over its C++ kinematics, as in its docs), ikpy.
The slow Python peers run on the first --slow-targets targets only.
"""

from __future__ import annotations

import argparse
import platform
import sys
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

import kinopt

sys.path.insert(0, str(Path(__file__).parents[1] / "tests"))
from robots import CHAINS, urdf_path

POS_TOL, ROT_TOL, BUDGET = 1e-5, 1e-4, 0.005


def check(chain: kinopt.SerialChain, q: np.ndarray | None, target: np.ndarray) -> bool:
    if q is None or not np.isfinite(q).all():
        return False
    q = np.asarray(q, dtype=float)
    if ((q < chain.lower - 1e-12) | (q > chain.upper + 1e-12)).any():
        return False
    t = chain.fk(q)
    return bool(
        np.linalg.norm(t[:3, 3] - target[:3, 3]) < POS_TOL
        and kinopt.rotation_angle(t, target) < ROT_TOL
    )


def kinopt_solver(chain: kinopt.SerialChain, method: str) -> Callable:
    """IKSolver with its defaults (5 ms budget, tol 1e-9 m / 1e-9 rad, stricter than the
    protocol's check), only the method chosen."""
    solver = kinopt.IKSolver(chain, method=method)  # type: ignore[arg-type]

    def solve(target: np.ndarray, seed: np.ndarray) -> np.ndarray:
        return solver.solve(target, seed).q

    return solve


def kinopt_one_call(chain: kinopt.SerialChain) -> Callable:
    """The one-call convenience solve_ik with its defaults (builds a solver per call)."""

    def solve(target: np.ndarray, seed: np.ndarray) -> np.ndarray:
        return kinopt.solve_ik(chain, target, q0=seed).q

    return solve


def overhead(chain: kinopt.SerialChain, count: int = 2000) -> None:
    """Python cost of IKSolver.solve above its kernel, at a start that is already a solution
    (no iteration), broken down by step. Medians of ``count`` calls each, in microseconds."""
    from kinopt.ik.driver import Outcome
    from kinopt.ik.result import IKResult

    rng = np.random.default_rng(1)
    qs = [chain.random_configuration(rng) for _ in range(count)]
    targets = [chain.fk(q) for q in qs]
    solver = kinopt.IKSolver(chain)
    solver.solve(targets[0], qs[0])
    s = solver
    hist = np.empty((s._rows, 5 + chain.n))
    raw = s._entry(s._data, targets[0], qs[0], s._bounds, s._thresholds, s._params, s._table, hist)
    outcome = tuple.__new__(Outcome, raw)

    def median_us(fn: Callable[[int], object]) -> float:
        times = []
        for i in range(count):
            t0 = time.perf_counter()
            fn(i)
            times.append(time.perf_counter() - t0)
        return 1e6 * float(np.median(times))

    steps = {
        "whole solver.solve (0 iterations)": lambda i: s.solve(targets[i], qs[i]),
        "compiled kernel alone (entry point)": lambda i: s._entry(
            s._data, targets[i], qs[i], s._bounds, s._thresholds, s._params, s._table, hist
        ),
        "target check and conversion": lambda i: s.kernel_target(targets[i]),
        "q0 check and conversion": lambda i: s._q0(qs[i]),
        "history buffer": lambda i: np.empty((s._rows, 5 + chain.n)),
        "result wrapping (Outcome + IKResult)": lambda i: IKResult(
            tuple.__new__(Outcome, raw), hist, s._spec, 0.0
        ),
    }
    print("| step | median µs |")
    print("|---|---|")
    measured = {name: median_us(fn) for name, fn in steps.items()}
    for name, us in measured.items():
        print(f"| {name} | {us:.2f} |")
    above = (
        measured["whole solver.solve (0 iterations)"]
        - measured["compiled kernel alone (entry point)"]
    )
    print(f"| **Python above the kernel** | **{above:.2f}** |")
    assert outcome.status_code == 0


def tracik_solver(name: str, chain: kinopt.SerialChain) -> Callable | None:
    try:
        from trac_ik import TracIK
    except ImportError:
        return None
    _, base, tip = CHAINS[name]
    solver = TracIK(
        base, tip, str(urdf_path(name)), timeout=BUDGET, epsilon=POS_TOL, solver_type="Speed"
    )
    # pytracik 0.0.3 reads these URDFs' limits as 0 (KDL parsing); give it the real ones.
    big = 2 * np.pi
    solver.joint_limits = (
        np.maximum(chain.lower, -big).tolist(),
        np.minimum(chain.upper, big).tolist(),
    )

    def solve(target: np.ndarray, seed: np.ndarray) -> np.ndarray | None:
        return solver.ik(target[:3, 3], target[:3, :3], seed)

    return solve


def rtb_solver(chain: kinopt.SerialChain) -> Callable | None:
    try:
        import roboticstoolbox as rtb
        import spatialmath as sm
    except ImportError:
        return None
    ets = rtb.ETS()
    origins, axes, types, tip = chain.kernel_data
    for k in range(chain.n):
        ets = ets * rtb.ET.SE3(sm.SE3(origins[k], check=False))
        axis = np.round(axes[k], 12)
        i = int(np.argmax(np.abs(axis)))
        if np.count_nonzero(axis) != 1 or types[k] != 0:
            return None  # RTB's ETS joints are axis-aligned revolute here
        make = (rtb.ET.Rx, rtb.ET.Ry, rtb.ET.Rz)[i]
        ets = ets * make(flip=bool(axis[i] < 0), qlim=[chain.lower[k], chain.upper[k]])
    ets = ets * rtb.ET.SE3(sm.SE3(tip, check=False))

    def solve(target: np.ndarray, seed: np.ndarray) -> np.ndarray | None:
        # E = 1/2 e'e < 5e-11 keeps |e| < 1e-5; slimit restarts from random seeds.
        sol = ets.ik_LM(target, q0=seed, ilimit=30, slimit=100, tol=5e-11, joint_limits=True)
        return np.asarray(sol.q) if sol.success else None

    return solve


def pinocchio_solver(name: str, chain: kinopt.SerialChain) -> Callable | None:
    try:
        import pinocchio as pin
    except ImportError:
        return None
    model = pin.buildModelFromUrdf(str(urdf_path(name)))
    data = model.createData()
    _, base, tip = CHAINS[name]
    base_id, tip_id = model.getFrameId(base), model.getFrameId(tip)
    idx = [model.joints[model.getJointId(j)].idx_q for j in chain.joint_names]
    vidx = [model.joints[model.getJointId(j)].idx_v for j in chain.joint_names]

    def solve(target: np.ndarray, seed: np.ndarray) -> np.ndarray | None:
        """The damped least-squares (CLIK) loop of Pinocchio's documentation, with clamping."""
        q = seed.copy()
        qp = pin.neutral(model)
        t_end = time.perf_counter() + BUDGET
        for _ in range(1000):
            qp[idx] = q
            pin.forwardKinematics(model, data, qp)
            pin.updateFramePlacements(model, data)
            o_base = data.oMf[base_id]
            o_goal = o_base * pin.SE3(target[:3, :3], target[:3, 3])
            err = pin.log6(data.oMf[tip_id].actInv(o_goal)).vector
            if np.linalg.norm(err[:3]) < POS_TOL and np.linalg.norm(err[3:]) < ROT_TOL:
                return q
            jac = pin.computeFrameJacobian(model, data, qp, tip_id, pin.LOCAL)[:, vidx]
            jac = -pin.Jlog6(data.oMf[tip_id].actInv(o_goal)) @ jac
            step = -jac.T @ np.linalg.solve(jac @ jac.T + 1e-12 * np.eye(6), err)
            q = np.clip(q + 0.5 * step, chain.lower, chain.upper)
            if time.perf_counter() > t_end:
                break
        return None

    return solve


def ikpy_solver(chain: kinopt.SerialChain) -> Callable | None:
    try:
        from ikpy.chain import Chain
        from ikpy.link import OriginLink, URDFLink
        from scipy.spatial.transform import Rotation
    except ImportError:
        return None
    origins, axes, _types, tip = chain.kernel_data
    links = [OriginLink()]
    for k in range(chain.n):
        rpy = Rotation.from_matrix(origins[k][:3, :3]).as_euler("xyz")
        links.append(
            URDFLink(
                name=chain.joint_names[k],
                origin_translation=origins[k][:3, 3],
                origin_orientation=rpy,
                rotation=axes[k],
                bounds=(chain.lower[k], chain.upper[k]),
            )
        )
    links.append(
        URDFLink(
            name="tip",
            origin_translation=tip[:3, 3],
            origin_orientation=Rotation.from_matrix(tip[:3, :3]).as_euler("xyz"),
            joint_type="fixed",
        )
    )
    ik_chain = Chain(links, active_links_mask=[False] + [True] * chain.n + [False])

    def solve(target: np.ndarray, seed: np.ndarray) -> np.ndarray:
        full = ik_chain.inverse_kinematics_frame(
            target, initial_position=[0.0, *seed, 0.0], orientation_mode="all"
        )
        return np.asarray(full[1:-1])

    return solve


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robot", default="panda", choices=sorted(CHAINS))
    parser.add_argument("--targets", type=int, default=10_000)
    parser.add_argument("--slow-targets", type=int, default=300)
    parser.add_argument("--seed-mode", default="random", choices=("random", "mid"))
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--overhead", action="store_true", help="only the overhead breakdown")
    args = parser.parse_args()
    _, base, tip = CHAINS[args.robot]
    chain = kinopt.SerialChain.from_urdf(urdf_path(args.robot), base_link=base, tip_link=tip)
    if args.overhead:
        print(f"# {args.robot}: Python cost of IKSolver.solve above its kernel\n")
        overhead(chain)
        return
    rng = np.random.default_rng(args.seed)
    targets = [chain.fk(chain.random_configuration(rng)) for _ in range(args.targets)]
    mid = 0.5 * (
        np.where(np.isfinite(chain.lower), chain.lower, 0.0)
        + np.where(np.isfinite(chain.upper), chain.upper, 0.0)
    )
    seeds = [
        chain.random_configuration(rng) if args.seed_mode == "random" else mid.copy()
        for _ in range(args.targets)
    ]
    # Each solver is built just before its own row: building Pinocchio's model in the process
    # was seen to slow every later kinopt solve by ~15% (RESULTS.md), so kinopt goes first.
    solvers: dict[str, tuple[Callable[[], Callable | None], int]] = {
        "kinopt IKSolver lm (defaults)": (lambda: kinopt_solver(chain, "lm"), args.targets),
        "kinopt IKSolver bfgs": (lambda: kinopt_solver(chain, "bfgs"), args.targets),
        "kinopt solve_ik (one call, defaults)": (lambda: kinopt_one_call(chain), 2000),
        "TRAC-IK (C++)": (lambda: tracik_solver(args.robot, chain), args.targets),
        "RTB ik_LM (C++)": (lambda: rtb_solver(chain), args.targets),
        "Pinocchio DLS loop": (lambda: pinocchio_solver(args.robot, chain), args.slow_targets),
        "ikpy": (lambda: ikpy_solver(chain), args.slow_targets),
    }
    print(f"# {args.robot}: Python cost of IKSolver.solve above its kernel\n")
    overhead(chain)
    print()
    print(f"# {args.robot} ({base} -> {tip}), {args.seed_mode} seeds, budget {1e3 * BUDGET:g} ms\n")
    print(f"- {platform.machine()}, Python {platform.python_version()}, one thread\n")
    print("| solver | targets | success % | median µs | mean µs | p95 µs | p99 µs |")
    print("|---|---|---|---|---|---|---|")
    for name, (make, count) in solvers.items():
        solve = make()
        if solve is None:
            print(f"| {name} | - | not available | | | | |")
            continue
        count = min(count, args.targets)
        for target, seed in zip(targets[-20:], seeds[-20:], strict=True):
            solve(target, seed)  # warm up: compile/cache-load every path before timing
        times, ok = [], 0
        for target, seed in zip(targets[:count], seeds[:count], strict=True):
            t0 = time.perf_counter()
            q = solve(target, seed)
            times.append(time.perf_counter() - t0)
            ok += check(chain, q, target)
        us = 1e6 * np.array(times)
        print(
            f"| {name} | {count} | {100 * ok / count:.2f} | {np.median(us):.1f} | "
            f"{us.mean():.1f} | {np.percentile(us, 95):.1f} | {np.percentile(us, 99):.1f} |"
        )


if __name__ == "__main__":
    main()
