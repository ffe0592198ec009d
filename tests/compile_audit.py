"""Run every public capability of kinopt once and say which functions Numba compiled.

A program, not a test module: ``tests/test_compile_cache.py`` runs it in fresh processes
(``python tests/compile_audit.py [STEP ...]``) and reads the JSON it prints last on stdout,
``{"steps": {step: [compiled function, ...]}, "seconds": {step: s}}``. A second process
with the same cache must compile nothing: every kernel kinopt ships is loaded from Numba's
on-disk cache. The compiles are seen through Numba's own event API (``numba:compile`` is
triggered for a compilation, never for a cache load), not through kinopt's own accounting,
so the audit does not trust what it audits.

The steps are small (a few starts, short horizons) but reach every compiled path a user can
call: IK of each model kind (planar arm, serial chain, whole robot) and method (lm, bfgs,
sqp, ipm, analytic, auto; among obstacles too), batch, tracking, reach maps, the census,
plan_motion (each method, among obstacles), plan_path (chain and planar) and a plan's
trajectory (TOPP-RA, swept check), task stacks (hls, sqp, ipm), MPC (planar, chain, whole
robot) and simulation, and the viewer's solver.
"""

from __future__ import annotations

import json
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from numba.core import event

sys.path.insert(0, str(Path(__file__).resolve().parent))

_compiled: list[str] = []


class _Compiles(event.Listener):
    """Names every function Numba compiles (``module.qualname``), nested ones included."""

    def on_start(self, ev: event.Event) -> None:
        func = ev.data["dispatcher"].py_func
        _compiled.append(f"{func.__module__}.{func.__qualname__}")

    def on_end(self, ev: event.Event) -> None:
        pass


event.register("numba:compile", _Compiles())

import kinopt  # noqa: E402  (after the listener: imports may compile nothing, but see)
from kinopt.tasks import FrameTask, JointLimitTask, PostureTask  # noqa: E402


def _panda_chain() -> kinopt.SerialChain:
    from robots import CHAINS, urdf_path

    _, base, tip = CHAINS["panda"]
    return kinopt.SerialChain.from_urdf(urdf_path("panda"), base_link=base, tip_link=tip)


def _ur5_chain() -> kinopt.SerialChain:
    from robots import CHAINS, urdf_path

    _, base, tip = CHAINS["ur5"]
    return kinopt.SerialChain.from_urdf(urdf_path("ur5"), base_link=base, tip_link=tip)


def _panda_robot() -> kinopt.Robot:
    from robots import ROBOTS_DIR

    return kinopt.Robot.from_urdf(ROBOTS_DIR / "panda_description/urdf/panda.urdf")


PLANAR_SCENE = [{"type": "sphere", "center": [2.5, 1.5, 0.0], "radius": 0.6}]
PANDA_SCENE = [
    {"type": "sphere", "center": [0.5, 0.25, 0.5], "radius": 0.1},
    {"type": "box", "center": [0.0, 0.55, 0.2], "size": [0.2, 0.1, 0.4]},
    {"type": "halfspace", "normal": [0, 0, 1], "offset": -0.02},
]


def planar_ik() -> None:
    arm = kinopt.PlanarArm([3, 2, 1, 1], lower=-3.0, upper=3.0)
    for method in ("lm", "bfgs", "sqp", "ipm"):
        kinopt.IKSolver(arm, method=method).solve([2.0, 1.0], q0=[0.3] * 4)
    kinopt.solve_ik(arm, [0, 0], q0=[0.3] * 4, method="bfgs")
    kinopt.build_ik(arm, [0, 0]).gradient([0.3] * 4)
    kinopt.IKSolver(arm).solve_batch(np.array([[2.0, 1.0], [1.0, 2.0]]))
    kinopt.Tracker(arm, q0=[0.3] * 4).step([2.0, 1.0])
    kinopt.reachability_map(arm, x=(-3, 3, 3), y=(-3, 3, 3), restarts=1)
    kinopt.local_minima(kinopt.PlanarArm([3, 2, 1, 1]), [0, 0], samples=4)
    kinopt.convexity_gap(kinopt.PlanarArm([1.0]), [0, 1], [2 * np.pi], [0.0])


def planar_ik_among_obstacles() -> None:
    arm = kinopt.PlanarArm([1.0] * 5)
    scene = kinopt.Scene(PLANAR_SCENE)
    links = kinopt.PlanarBodies(arm, 0.05)
    for method in ("lm", "sqp"):
        kinopt.solve_ik(arm, [1.0, 3.0], scene=scene, collision=links, margin=0.05,
                        method=method)  # fmt: skip


def chain_ik() -> None:
    panda, ur5 = _panda_chain(), _ur5_chain()
    target = kinopt.pose([0.4, 0.1, 0.5], wxyz=[0, 1, 0, 0])
    for method in ("lm", "bfgs", "sqp", "ipm", "auto"):
        kinopt.IKSolver(panda, method=method).solve(target)
    kinopt.IKSolver(panda, orientation=None).solve([0.4, 0.1, 0.5])
    kinopt.IKSolver(panda).solve_batch(np.array([target, target]))
    kinopt.Tracker(panda, q0=panda.default_start()).step(target)
    q = np.array([0.3, -1.2, 1.0, 0.4, 0.5, 0.6])
    for method in ("analytic", "auto"):
        solver = kinopt.IKSolver(ur5, method=method)
        solver.solve(ur5.fk(q), q0=q)
        solver.solve_batch(np.array([ur5.fk(q)] * 2))
    kinopt.Tracker(ur5, q0=q, method="analytic").step(ur5.fk(q))
    kinopt.IKSolver(ur5).all_solutions(ur5.fk(q), restarts=1)


def chain_ik_among_obstacles() -> None:
    panda = _panda_chain()
    scene = kinopt.Scene(PANDA_SCENE)
    target = kinopt.pose([0.45, -0.1, 0.35], wxyz=[0, 1, 0, 0])
    for method in ("lm", "sqp"):
        res = kinopt.IKSolver(panda, scene=scene, margin=0.01, method=method).solve(target)
    kinopt.Tracker(panda, res.q, scene=scene).step(target)


def motion() -> None:
    arm = kinopt.PlanarArm([3, 2, 2])
    for method in ("auglag", "penalty", "sqp", "ipm"):
        kinopt.plan_motion(arm, [np.pi / 2] * 3, [2, 1], stages=4, restarts=1, method=method,
                           limits=(-3 * np.pi / 4, 3 * np.pi / 4))  # fmt: skip
    five = kinopt.PlanarArm([1.0] * 5)
    kinopt.plan_motion(five, np.zeros(5), [1.0, 3.0], stages=4, restarts=0,
                       scene=kinopt.Scene(PLANAR_SCENE), collision=kinopt.PlanarBodies(five, 0.05),
                       margin=0.05)  # fmt: skip


def path_planning() -> None:
    panda = _panda_chain()
    scene = kinopt.Scene(PANDA_SCENE)
    solver = kinopt.IKSolver(panda, scene=scene, margin=0.01)
    a = solver.solve(kinopt.pose([0.45, -0.1, 0.35], wxyz=[0, 1, 0, 0])).q
    b = solver.solve(kinopt.pose([0.3, 0.45, 0.6], wxyz=[0, 1, 0, 0])).q
    plan = kinopt.plan_path(panda, a, b, scene=scene, stages=8, restarts=1)
    from kinopt.planning import plan_trajectory

    plan_trajectory(panda, plan.path, 1.0, 4.0, scene=scene)
    from kinopt.planning.sampling import RESOLUTION, chain_rrt_connect, validity_args

    bodies = kinopt.ChainBodies.for_chain(panda)  # (the RRT itself, whether or not it was needed)
    free = bodies.kernel_data(scene, 0.0, True)
    vargs = validity_args(bodies, free)
    chain_rrt_connect(vargs, a, b, panda.lower, panda.upper, 1.5, RESOLUTION, 500, 0, 5, 0)
    arm = kinopt.PlanarArm([1.0] * 5)
    goal = np.array([1.2, 0.0, 0.0, 0.0, 0.0])  # (the straight line sweeps through the disc)
    kinopt.plan_path(arm, np.zeros(5), goal, scene=kinopt.Scene(PLANAR_SCENE), stages=4,
                     restarts=0)  # fmt: skip


def task_stacks() -> None:
    robot = _panda_robot()
    target = kinopt.pose([0.4, 0.1, 0.5], wxyz=[0, 1, 0, 0])
    stack = [[FrameTask("panda_hand_tcp", target, name="hand")],
             [JointLimitTask(joints=robot.joint_names[:7])]]  # fmt: skip
    for method in ("hls", "sqp", "ipm"):
        res = kinopt.solve_tasks(robot, stack, method=method)
    kinopt.TaskSolver(robot, stack).solve({"hand": target}, q0=res.q)
    kinopt.Tracker(robot, res.q, tasks=[[FrameTask("panda_hand_tcp", target, name="hand")],
                                        [PostureTask(res.q)]]).step({"hand": target})  # fmt: skip
    kinopt.TaskSolver(robot, frame="panda_hand_tcp").solve(target)


def mpc() -> None:
    arm = kinopt.PlanarArm([0.5, 0.5, 0.5, 0.5], lower=-2.6, upper=2.6)
    q0 = np.array([0.3, 0.6, 0.6, 0.4])
    planar = kinopt.MPC(arm, horizon=3, dt=0.02, time_budget=None)
    kinopt.simulate(planar, q0, kinopt.scripted_target("circle", arm.fk(q0), dt=0.02), 2)
    panda = _panda_chain()
    chain = kinopt.MPC(panda, horizon=3, dt=0.02, time_budget=None,
                       scene=kinopt.Scene(PANDA_SCENE[:1]))  # fmt: skip
    start = panda.default_start()
    chain.step((start, np.zeros(7)), panda.fk(start))
    robot = _panda_robot()
    q = robot.neutral()
    tasks = [[FrameTask("panda_hand_tcp", robot.frame_pose(q, "panda_hand_tcp"), name="hand")],
             [PostureTask(q)]]  # fmt: skip
    whole = kinopt.StackMPC(robot, tasks=tasks, horizon=2, time_budget=None)
    whole.step((q, np.zeros(robot.nv)), {"hand": robot.frame_pose(q, "panda_hand_tcp")})


def viewer() -> None:
    from kinopt.viewer import Viewer

    Viewer(kinopt.PlanarArm([3, 2, 1, 1]))
    Viewer(_panda_chain())


_ALL = (planar_ik, planar_ik_among_obstacles, chain_ik, chain_ik_among_obstacles, motion,
        path_planning, task_stacks, mpc, viewer)  # fmt: skip
STEPS: dict[str, Callable[[], Any]] = {f.__name__: f for f in _ALL}


def main(names: list[str]) -> dict[str, Any]:
    steps: dict[str, list[str]] = {}
    seconds: dict[str, float] = {}
    for name in names or list(STEPS):
        start = len(_compiled)
        began = time.perf_counter()
        STEPS[name]()
        seconds[name] = time.perf_counter() - began
        steps[name] = sorted(set(_compiled[start:]))
    return {"steps": steps, "seconds": seconds}


if __name__ == "__main__":
    print(json.dumps(main(sys.argv[1:])))
