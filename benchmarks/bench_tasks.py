"""Task stacks with strict priorities: redundancy on Panda, humanoids (Talos, G1), side by
side with placo and pink.

    python benchmarks/bench_tasks.py                       # the tables of RESULTS.md
    python benchmarks/bench_tasks.py --targets 500 --sets 50 --peer-targets 100   # quick
    python benchmarks/bench_tasks.py --methods-only    # the step methods' table alone

Every figure is measured with kinopt's defaults (``kinopt.TaskSolver(robot, stack)``), on one
core (the compiled solve is single-threaded), checked on the returned q with NumPy.
- Redundancy, Panda, TRAC-IK protocol: FK poses of random in-limit configurations, random
  starts. The primary task (the hand's 6-D pose) alone, and with the joint-limit margin,
  manipulability and posture tasks on a second level. A solve succeeds with the hand within
  1e-5 m and 1e-4 rad (and inside the limits).
- Strict priority: the secondary weights swept over 1e-6 ... 1e6 on the same targets.
- A closed circle tracked for 10 laps with a posture task (and without).
- Humanoids on a floating base: both soles fixed at their poses and the centre of mass over
  the support polygon (level 1), both hands 6-D (level 2), posture (level 3), from the
  half-sitting (Talos) or standing (G1) configuration. Targets: the frames of random in-limit
  configurations whose centre of mass lies over their own support polygon (so every target
  set is feasible); "near" draws them 30 % of the way from the start to a uniform sample of
  the limits. Success: every task within 1e-4 m and 1e-3 rad.
- Step methods (``method="hls"``, the default; ``"sqp"`` and ``"ipm"``: the cascade of QPs,
  each by the active-set QP or by the interior point): the Panda's full stack on the
  redundancy targets, and the humanoids' near sets, the same starts and checks.
- Peers: placo 0.10 and pink 4.4, both on Pinocchio, one QP step per iteration iterated to
  convergence (100 steps at most), with weighted tasks: neither has strict levels below a
  hard constraint (placo's "hard" hand task made its QP infeasible at the joint limits on the
  first target, so the hand is its heaviest "soft" task). Robotics Toolbox's Python IK
  (ik_NR, ik_GN) has no null-space options in the installed version, so it has no row.
"""

from __future__ import annotations

import argparse
import os
import platform
import re
import sys
import tempfile
import time
from collections.abc import Callable
from importlib import metadata
from pathlib import Path

import numpy as np

import kinopt
from kinopt.tasks import (
    ComPolygonTask,
    FrameTask,
    JointLimitTask,
    ManipulabilityTask,
    PostureTask,
    support_polygon,
)

sys.path.insert(0, str(Path(__file__).parents[1] / "tests"))
from robots import ROBOTS_DIR

TCP = "panda_hand_tcp"
POS_TOL, ROT_TOL = 1e-5, 1e-4
HUMANOID_POS, HUMANOID_ROT = 1e-4, 1e-3
SOLE = np.array([[x, y, 0.0] for x in (-0.1, 0.1) for y in (-0.05, 0.05)])
HUMANOIDS = {
    "talos": (
        "talos_data/robots/talos_reduced.urdf",
        ("left_sole_link", "right_sole_link"),
        ("gripper_left_base_link", "gripper_right_base_link"),
    ),
    "g1": (
        "g1_description/urdf/g1_29dof_rev_1_0.urdf",
        ("left_ankle_roll_link", "right_ankle_roll_link"),
        ("left_rubber_hand", "right_rubber_hand"),
    ),
}


def bare_urdf(path: Path) -> str:
    """The URDF without visual and collision elements (the peers' loaders look for meshes)."""
    text = re.sub(r"<(visual|collision)\b.*?</\1>", "", path.read_text(), flags=re.S)
    f = tempfile.NamedTemporaryFile("w", suffix=".urdf", delete=False)
    f.write(text)
    f.close()
    return f.name


def stats(times: list[float]) -> str:
    us = 1e6 * np.asarray(times)
    return f"{np.median(us):.0f} | {np.percentile(us, 99):.0f}"


# --- redundancy ----------------------------------------------------------------------------
def panda_cases(robot: kinopt.Robot, count: int) -> list[tuple[np.ndarray, np.ndarray]]:
    rng = np.random.default_rng(0)

    def random_q() -> np.ndarray:
        q = robot.neutral()
        q[:7] = rng.uniform(robot.lower[:7], robot.upper[:7])
        return q

    return [(robot.frame_pose(random_q(), TCP), random_q()) for _ in range(count)]


def secondary(robot: kinopt.Robot, scale: float = 1.0, manip: float = 0.02, power: int = 3) -> list:
    joints = list(robot.joint_names[:7])
    middle = 0.5 * (robot.lower + robot.upper)
    return [
        JointLimitTask(joints=joints, weight=scale, power=power),
        ManipulabilityTask(TCP, weight=manip * scale),
        PostureTask(middle, joints=joints, weight=0.2 * scale),
    ]


def trade_off(robot: kinopt.Robot, count: int) -> None:
    """Margin against manipulability: the one spare joint serves both."""
    cases = panda_cases(robot, count)
    limits = JointLimitTask(joints=list(robot.joint_names[:7]))
    manip = ManipulabilityTask(TCP)
    primary = kinopt.TaskSolver(robot, [[FrameTask(TCP, np.eye(4), name="hand")]])
    base = [primary.solve({"hand": t}, q0).q for t, q0 in cases]
    m0 = np.median([limits.errors(robot, q)["min_margin"] for q in base])
    w0 = np.median([manip.value(robot, q) for q in base])
    print("| manipulability weight | limit task | median min margin | median manipulability |")
    print("|---|---|---|---|")
    for weight, power in ((0.01, 3), (0.02, 3), (0.03, 3), (0.05, 3), (0.03, 5)):
        solver = kinopt.TaskSolver(
            robot, [[FrameTask(TCP, np.eye(4), name="hand")], secondary(robot, 1.0, weight, power)]
        )
        qs = [solver.solve({"hand": t}, q0).q for t, q0 in cases]
        m = np.median([limits.errors(robot, q)["min_margin"] for q in qs])
        w = np.median([manip.value(robot, q) for q in qs])
        print(f"| {weight} | l{2 * power} | {m / m0:.2f}x | {w / w0:.2f}x |")


def hand_ok(robot: kinopt.Robot, q: np.ndarray, target: np.ndarray) -> bool:
    if not (np.isfinite(q).all() and (q >= robot.lower - 1e-12).all()):
        return False
    if not (q <= robot.upper + 1e-12).all():
        return False
    t = robot.frame_pose(q, TCP)
    return bool(
        np.linalg.norm(t[:3, 3] - target[:3, 3]) <= POS_TOL
        and kinopt.rotation_angle(t, target) <= ROT_TOL
    )


def redundancy(robot: kinopt.Robot, count: int, peer_count: int) -> None:
    cases = panda_cases(robot, count)
    limits = JointLimitTask(joints=list(robot.joint_names[:7]))
    manip = ManipulabilityTask(TCP)
    runs: dict[str, Callable[[np.ndarray, np.ndarray], np.ndarray]] = {}
    primary = kinopt.TaskSolver(robot, [[FrameTask(TCP, np.eye(4), name="hand")]])
    full = kinopt.TaskSolver(robot, [[FrameTask(TCP, np.eye(4), name="hand")], secondary(robot)])
    runs["kinopt, primary only"] = lambda t, q0: primary.solve({"hand": t}, q0).q
    runs["kinopt, + limits, manipulability, posture (level 2)"] = lambda t, q0: (
        full.solve({"hand": t}, q0).q
    )
    runs.update(peer_solvers(robot))
    print("| solver | targets | success | median / p99 time [µs] | median min margin | "
          "median manipulability |")  # fmt: skip
    print("|---|---|---|---|---|---|")
    base_margin = base_manip = 1.0
    for name, solve in runs.items():
        n = count if name.startswith("kinopt") else min(count, peer_count)
        solve(*cases[0])  # load kernels / warm up
        ok, times, margins, manips = 0, [], [], []
        for target, q0 in cases[:n]:
            t0 = time.perf_counter()
            q = solve(target, q0)
            times.append(time.perf_counter() - t0)
            good = hand_ok(robot, q, target)
            ok += good
            if good:
                margins.append(limits.errors(robot, q)["min_margin"])
                manips.append(manip.value(robot, q))
        m1 = float(np.median(margins)) if margins else float("nan")
        m2 = float(np.median(manips)) if manips else float("nan")
        if name == "kinopt, primary only":
            base_margin, base_manip = m1, m2
        print(f"| {name} | {n} | {100 * ok / n:.2f}% | {stats(times)} | {m1:.3f} "
              f"({m1 / base_margin:.2f}x) | {m2:.4f} ({m2 / base_manip:.2f}x) |")  # fmt: skip
    worst = 0.0
    for target, q0 in cases[: min(count, 2000)]:
        q = full.solve({"hand": target}, q0).q
        t = robot.frame_pose(q, TCP)
        worst = max(worst, float(np.linalg.norm(t[:3, 3] - target[:3, 3])))
    print(f"\nLargest primary position error over the first {min(count, 2000)} full-stack "
          f"solves: {worst:.1e} m.")  # fmt: skip


def peer_solvers(robot: kinopt.Robot) -> dict[str, Callable[[np.ndarray, np.ndarray], np.ndarray]]:
    """placo and pink, the hand task alone and with weighted secondaries, each a QP step per
    iteration iterated to convergence (100 steps at most) from the seed (no restarts), on
    the same URDF; they return our q layout."""
    out: dict[str, Callable[[np.ndarray, np.ndarray], np.ndarray]] = {}
    for weight in (0.0, 1e-4):
        try:
            out.update(placo_solver(robot, weight))
        except ImportError:
            pass
    for weight in (0.0, 1e-3):
        try:
            out.update(pink_solver(robot, weight))
        except ImportError:
            pass
    return out


def placo_solver(robot: kinopt.Robot, weight: float) -> dict[str, Callable]:
    import placo

    urdf = bare_urdf(ROBOTS_DIR / "panda_description/urdf/panda.urdf")
    middle = 0.5 * (robot.lower + robot.upper)
    pw = placo.RobotWrapper(urdf)
    solver = placo.KinematicsSolver(pw)
    solver.mask_fbase(True)
    hand = solver.add_frame_task(TCP, np.eye(4))
    hand.configure("hand", "soft", 1.0, 1.0)
    if weight > 0.0:
        joints = solver.add_joints_task()
        joints.set_joints({n: float(middle[i]) for i, n in enumerate(robot.joint_names[:7])})
        joints.configure("posture", "soft", weight)
        man = solver.add_manipulability_task(TCP, "both", 1.0)
        man.configure("manipulability", "soft", 0.1 * weight)
    names = list(robot.joint_names)

    def solve(target: np.ndarray, q0: np.ndarray) -> np.ndarray:
        for i, n in enumerate(names):
            pw.set_joint(n, float(q0[i]))
        pw.update_kinematics()
        hand.T_world_frame = target
        for _ in range(100):
            try:
                solver.solve(True)
            except RuntimeError:  # an infeasible QP: report the start
                return q0
            pw.update_kinematics()
            t = pw.get_T_world_frame(TCP)
            if (
                np.linalg.norm(t[:3, 3] - target[:3, 3]) < 1e-7
                and kinopt.rotation_angle(t, target) < 1e-6
            ):
                break
        return np.array([pw.get_joint(n) for n in names])

    what = "hand only" if weight == 0 else f"hand 1, posture {weight:g}, manip. {weight / 10:g}"
    return {f"placo {metadata.version('placo')} ({what})": solve}


def pink_solver(robot: kinopt.Robot, weight: float) -> dict[str, Callable]:
    import pink
    import pinocchio as pin
    from pink.tasks import FrameTask as PinkFrame
    from pink.tasks import PostureTask as PinkPosture

    urdf = bare_urdf(ROBOTS_DIR / "panda_description/urdf/panda.urdf")
    middle = 0.5 * (robot.lower + robot.upper)
    model = pin.buildModelFromUrdf(urdf)
    data = model.createData()
    ptask = PinkFrame(TCP, position_cost=1.0, orientation_cost=1.0)
    tasks: list = [ptask]
    idx = [model.getJointId(n) - 1 for n in robot.joint_names]  # q index (revolute: 1 each)
    if weight > 0.0:
        posture = PinkPosture(cost=weight)
        q_mid = pin.neutral(model)
        q_mid[idx] = middle[: len(idx)]
        posture.set_target(q_mid)
        tasks.append(posture)

    def solve(target: np.ndarray, q0: np.ndarray) -> np.ndarray:
        qp = pin.neutral(model)
        qp[idx] = q0
        conf = pink.Configuration(model, data, qp)
        ptask.set_target(pin.SE3(target[:3, :3], target[:3, 3]))
        for _ in range(100):
            v = pink.solve_ik(conf, tasks, 1.0, solver="quadprog", damping=1e-8)
            conf.integrate_inplace(v, 1.0)
            if np.linalg.norm(ptask.compute_error(conf)) < 1e-7:
                break
        return np.asarray(conf.q)[idx]

    what = "hand only" if weight == 0 else f"hand 1, posture {weight:g}"
    return {f"pink {metadata.version('pin-pink')} ({what})": solve}


def weight_sweep(robot: kinopt.Robot, count: int) -> None:
    cases = panda_cases(robot, count)
    errors = []
    for scale in (1e-6, 1e-3, 1.0, 1e3, 1e6):
        solver = kinopt.TaskSolver(
            robot, [[FrameTask(TCP, np.eye(4), name="hand")], secondary(robot, scale)]
        )
        row = []
        for target, q0 in cases:
            q = solver.solve({"hand": target}, q0).q
            row.append(np.linalg.norm(robot.frame_pose(q, TCP)[:3, 3] - target[:3, 3]))
        errors.append(row)
    e = np.array(errors)
    change = np.ptp(e, axis=0).max()
    print(f"{count} targets, secondary weights x 1e-6, 1e-3, 1, 1e3, 1e6: largest primary "
          f"error {e.max():.1e} m, largest change between weights {change:.1e} m")  # fmt: skip


def laps(robot: kinopt.Robot) -> None:
    q0 = robot.neutral()
    q0[:7] = [0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.8]
    start = robot.frame_pose(q0, TCP)
    targets = []
    for p in kinopt.cartesian_path("circle", start[:3, 3] - [0.1, 0, 0], 0.1, 200):
        t = start.copy()
        t[:3, 3] = p
        targets.append(t)
    posture = PostureTask(q0, joints=list(robot.joint_names[:7]))
    for name, tracker in (
        ("with a posture task (level 2)", kinopt.Tracker(
            robot, q0, tasks=[[FrameTask(TCP, start, name="hand")], [posture]])),
        ("hand task only", kinopt.Tracker(robot, q0, frame=TCP)),
    ):  # fmt: skip
        ends, times = [], []
        for _ in range(10):
            for t in targets:
                t0 = time.perf_counter()
                res = tracker.step({"hand": t} if name.startswith("with") else t)
                times.append(time.perf_counter() - t0)
                assert res.success
            ends.append(tracker.q.copy())
        drift = max(float(np.abs(e - ends[0]).max()) for e in ends)
        print(f"| {name} | {drift:.1e} rad | {stats(times)} | "
              f"{1.0 / np.mean(times):.0f} Hz |")  # fmt: skip


# --- humanoids -------------------------------------------------------------------------------
def humanoid_start(name: str, robot: kinopt.Robot) -> np.ndarray:
    if name == "talos":
        return robot.srdf_configuration(ROBOTS_DIR / "talos_data/srdf/talos.srdf", "half_sitting")
    q = robot.neutral()
    q[2] = 0.79
    return q


def target_sets(
    robot: kinopt.Robot, start: np.ndarray, feet: tuple, count: int, blend: float, seed: int
) -> tuple[list[np.ndarray], float]:
    """Random in-limit configurations (blend of the way from start to a uniform sample) whose
    centre of mass is over their own support polygon, and the acceptance rate."""
    rng = np.random.default_rng(seed)
    finite = np.isfinite(robot.lower) & np.isfinite(robot.upper)
    out, drawn = [], 0
    while len(out) < count:
        drawn += 1
        q = start.copy()
        q[finite] += blend * (rng.uniform(robot.lower[finite], robot.upper[finite]) - q[finite])
        poly = support_polygon(robot, q, {f: SOLE for f in feet})
        if ComPolygonTask(poly).errors(robot, q)["violation"] == 0.0:
            out.append(q)
    return out, len(out) / drawn


def humanoid_stack(robot, q_t, feet, hands, start) -> list:
    poly = support_polygon(robot, q_t, {f: SOLE for f in feet})
    return [
        [FrameTask(f, robot.frame_pose(q_t, f)) for f in feet] + [ComPolygonTask(poly)],
        [FrameTask(h, robot.frame_pose(q_t, h)) for h in hands],
        [PostureTask(start)],
    ]


def all_met(res: kinopt.TaskResult) -> bool:
    return all(
        e.get("position", 0.0) <= HUMANOID_POS
        and e.get("rotation", 0.0) <= HUMANOID_ROT
        and e.get("violation", 0.0) <= HUMANOID_POS
        for e in res.errors.values()
    )


def humanoids(count: int) -> None:
    print("| robot | targets | sets (accepted) | success | median / p99 time [µs] | "
          "feet, a hand out of reach |")  # fmt: skip
    print("|---|---|---|---|---|---|")
    tracking = []
    for name, (path, feet, hands) in HUMANOIDS.items():
        robot = kinopt.Robot.from_urdf(ROBOTS_DIR / path, floating_base=True)
        start = humanoid_start(name, robot)
        for label, blend in (("near (30 %)", 0.3), ("uniform", 1.0)):
            sets, rate = target_sets(robot, start, feet, count, blend, seed=1)
            ok, times, feet_err = 0, [], 0.0
            solver = None
            for q_t in sets:
                solver = kinopt.TaskSolver(robot, humanoid_stack(robot, q_t, feet, hands, start))
                res = solver.solve(q0=start)
                times.append(res.time)
                ok += all_met(res)
            # the left hand 1.5 m in front of its target: the feet must not move
            kept = met = unmet = 0
            for q_t in sets[: max(1, count // 2)]:
                stack = humanoid_stack(robot, q_t, feet, hands, start)
                far = stack[1][0].target.copy()
                far[:3, 3] += [1.5, 0.0, 0.0]
                stack[1][0] = FrameTask(hands[0], far)
                res = kinopt.TaskSolver(robot, stack).solve(q0=start)
                if 0 in res.infeasible_levels:  # level 1 itself not reached from the start
                    unmet += 1
                    continue
                err = max(res.errors[f"pose:{f}"]["position"] for f in feet)
                feet_err = max(feet_err, err)
                met += 1
                kept += err <= 1e-6
            print(f"| {name} | {label} | {count} ({100 * rate:.0f} %) | {100 * ok / count:.1f}% | "
                  f"{stats(times)} | {kept} of {met} within 1e-6 m (max "
                  f"{feet_err:.1e} m); level 1 unmet in {unmet} |")  # fmt: skip
        tracking.append((name, robot, start, feet, hands))
    print("\nWarm-started tracking: the left hand on a 10 cm circle (200 steps a lap, 2 laps), "
          "feet and centre of mass held, posture below:\n")  # fmt: skip
    print("| robot | median / p99 step [µs] | rate | largest task error |")
    print("|---|---|---|---|")
    for name, robot, start, feet, hands in tracking:
        stack = humanoid_stack(robot, start, feet, hands, start)
        stack[1][0] = FrameTask(hands[0], robot.frame_pose(start, hands[0]), name="hand")
        tracker = kinopt.Tracker(robot, start, tasks=stack, tol=1e-6, rotation_tol=1e-5)
        t0_pose = robot.frame_pose(start, hands[0])
        center = t0_pose[:3, 3] - [0.1, 0.0, 0.0]
        times, worst = [], 0.0
        for _ in range(2):
            for p in kinopt.cartesian_path("circle", center, 0.1, 200):
                t = t0_pose.copy()
                t[:3, 3] = p
                a = time.perf_counter()
                res = tracker.step({"hand": t})
                times.append(time.perf_counter() - a)
                worst = max(worst, res.position_error)
        print(f"| {name} | {stats(times)} | {1.0 / np.mean(times):.0f} Hz | {worst:.1e} m |")


METHODS_TITLE = "Step methods: hierarchical least squares, QP cascade (active set, interior point)"


def step_methods(count: int, sets: int) -> None:
    """The three ways of solving each iteration's linearized hierarchy, side by side."""
    print("| problem | method | solves | success | median / p99 time [µs] | median iterations |")
    print("|---|---|---|---|---|---|")
    panda = kinopt.Robot.from_urdf(ROBOTS_DIR / "panda_description/urdf/panda.urdf")
    cases = panda_cases(panda, count)
    for method in ("hls", "sqp", "ipm"):
        stack = [[FrameTask(TCP, np.eye(4), name="hand")], secondary(panda)]
        solver = kinopt.TaskSolver(panda, stack, method=method)
        solver.solve({"hand": cases[0][0]}, cases[0][1])  # load kernels
        ok, times, its = 0, [], []
        for target, q0 in cases:
            res = solver.solve({"hand": target}, q0)
            times.append(res.time)
            its.append(res.nit)
            ok += hand_ok(panda, res.q, target)
        print(f"| Panda, hand + level 2 | {method} | {count} | {100 * ok / count:.1f}% | "
              f"{stats(times)} | {np.median(its):.0f} |")  # fmt: skip
    for name, (path, feet, hands) in HUMANOIDS.items():
        robot = kinopt.Robot.from_urdf(ROBOTS_DIR / path, floating_base=True)
        start = humanoid_start(name, robot)
        targets, _ = target_sets(robot, start, feet, sets, 0.3, seed=1)
        for method in ("hls", "sqp", "ipm"):
            ok, times, its = 0, [], []
            for i, q_t in enumerate(targets):
                stack = humanoid_stack(robot, q_t, feet, hands, start)
                solver = kinopt.TaskSolver(robot, stack, method=method)
                if i == 0:
                    solver.solve(q0=start)  # load kernels
                res = solver.solve(q0=start)
                times.append(res.time)
                its.append(res.nit)
                ok += all_met(res)
            print(f"| {name}, near (30 %) | {method} | {sets} | {100 * ok / sets:.1f}% | "
                  f"{stats(times)} | {np.median(its):.0f} |")  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--targets", type=int, default=10_000)
    parser.add_argument("--peer-targets", type=int, default=1000)
    parser.add_argument("--sweep-targets", type=int, default=200)
    parser.add_argument("--sets", type=int, default=200)
    parser.add_argument(
        "--methods-only", action="store_true", help="only the step methods' table (hls, sqp, ipm)"
    )
    args = parser.parse_args()
    versions = ", ".join(
        f"{p} {metadata.version(p)}" for p in ("numpy", "numba", "pin", "placo", "pin-pink")
    )
    print(f"- kinopt {kinopt.__version__}; {versions}")
    print(f"- {platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}\n")
    if args.methods_only:
        print(f"### {METHODS_TITLE}\n")
        step_methods(min(args.targets, 1000), min(args.sets, 100))
        return
    panda = kinopt.Robot.from_urdf(ROBOTS_DIR / "panda_description/urdf/panda.urdf")
    print("### Redundancy: Panda, TRAC-IK protocol\n")
    redundancy(panda, args.targets, args.peer_targets)
    print("\n### Margin against manipulability (level 2 weights)\n")
    trade_off(panda, min(args.targets, 1000))
    print("\n### Strict priority\n")
    weight_sweep(panda, args.sweep_targets)
    print("\n### A closed circle, 10 laps (Tracker, warm-started)\n")
    print("| stack | largest difference from lap 1 | median / p99 step [µs] | rate |")
    print("|---|---|---|---|")
    laps(panda)
    print("\n### Humanoids: feet + CoM polygon / hands 6-D / posture\n")
    humanoids(args.sets)
    print(f"\n### {METHODS_TITLE}\n")
    step_methods(min(args.targets, 1000), min(args.sets, 100))


if __name__ == "__main__":
    main()
