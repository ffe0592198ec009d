"""Compile kinopt's kernels ahead of their first use, on every core: ``kinopt warmup``.

Numba compiles a kernel the first time a process calls it and keeps the machine code in its
on-disk cache (:mod:`kinopt._jit`), so only the first run on a machine pays for compiling.
That first run compiles on one core. :func:`warmup` splits the work into groups of kernels
(:data:`GROUPS`), each exercised by a tiny problem of the same types as a real call, and
compiles the groups in separate processes, as many at once as there are cores; every later
process, the calling one included, loads what they wrote. A group that is already compiled
only loads (a second or two).

The groups use models built in code (planar arms, a UR5 from its DH table), no robot files:
the kernels depend on the models' types, never on their values, so a chain loaded from a
URDF runs the same machine code as the DH chain here.
"""

from __future__ import annotations

import multiprocessing
import os
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed

import numpy as np

from kinopt._cache import is_warm, mark_warm
from kinopt._jit import say
from kinopt.errors import KinoptError

__all__ = ["GROUPS", "warmup"]


def _planar_ik() -> None:
    from kinopt import IKSolver, PlanarArm, solve_ik
    from kinopt.seed import demo

    arm = PlanarArm([3.0, 2.0, 1.0, 1.0], lower=-3.0, upper=3.0)
    for method in ("lm", "bfgs"):
        IKSolver(arm, method=method).solve([2.0, 1.0], q0=[0.3] * 4)
        solve_ik(demo.seed_arm(), demo.SEED_TARGET, q0=demo.DEMO_Q0, method=method,
                 restarts=0, time_budget=None)  # fmt: skip
    IKSolver(arm).solve_batch(np.array([[2.0, 1.0], [1.0, 2.0]]))
    demo.census(samples=4)


def _chain_ik() -> None:
    from kinopt import IKSolver, pose
    from kinopt.seed import demo

    chain = demo.ur5_chain()
    target = pose([0.3, 0.2, 0.4], wxyz=[0.0, 1.0, 0.0, 0.0])
    for method in ("lm", "bfgs"):
        IKSolver(chain, method=method).solve(target)
    IKSolver(chain, orientation=None).solve([0.3, 0.2, 0.4])
    IKSolver(chain).solve_batch(np.array([target, target]))


def _analytic_ik() -> None:
    from kinopt import IKSolver
    from kinopt.seed import demo

    chain = demo.ur5_chain()
    target = chain.fk(np.array(demo.UR5_Q))
    for method in ("analytic", "auto"):
        IKSolver(chain, method=method).solve(target)
    demo.exact_census(samples=2, grid=3)


def _motion() -> None:
    from kinopt.seed import demo

    for method in ("auglag", "penalty"):
        demo.seed_plan(method)
    demo.seed_plan("auglag", limits=True)


#: The groups of kernels :func:`warmup` compiles, each a function that calls them once
#: (the longest first, so that the processes end together).
GROUPS: dict[str, Callable[[], None]] = {
    "analytic-ik": _analytic_ik,
    "planar-ik": _planar_ik,
    "chain-ik": _chain_ik,
    "motion": _motion,
}


def _quiet_worker() -> None:
    """A worker process says nothing of its own compiling (the caller reports it)."""
    from kinopt import _jit

    _jit.quiet_compiling()


def _run(name: str) -> float:
    began = time.perf_counter()
    GROUPS[name]()
    mark_warm(name)
    return time.perf_counter() - began


def warmup(
    groups: Sequence[str] | None = None,
    *,
    jobs: int | None = None,
    force: bool = False,
    verbose: bool = True,
) -> dict[str, float]:
    """Compile the kernels of ``groups`` (default: all of :data:`GROUPS`) in ``jobs``
    processes at once (default: one per core); returns each group's seconds.

    A group compiled from today's sources before (a marker beside Numba's cache says so) is
    left out unless ``force``. With ``verbose``, one line on stderr when it starts and one
    per group as it ends.
    """
    names = list(GROUPS) if groups is None else list(groups)
    unknown = [g for g in names if g not in GROUPS]
    if unknown:
        raise KinoptError(f"groups must be among {list(GROUPS)}, got {unknown}")
    if not force:
        names = [g for g in names if not is_warm(g)]
    if not names:
        return {}
    cores = os.cpu_count() or 1
    if jobs is None:
        jobs = cores
    if isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1:
        raise KinoptError(f"jobs must be a whole number >= 1, got {jobs!r}")
    jobs = min(jobs, max(1, len(names)))
    if verbose:
        say(f"compiling {len(names)} groups of kernels ({', '.join(names)}) in {jobs} "
            f"processes (first run only; later runs load them from Numba's cache)")  # fmt: skip
    seconds: dict[str, float] = {}
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(jobs, mp_context=context, initializer=_quiet_worker) as pool:
        futures = {pool.submit(_run, name): name for name in names}
        for done in as_completed(futures):
            name = futures[done]
            seconds[name] = done.result()
            if verbose:
                say(f"  {name}: ready in {seconds[name]:.1f} s")
    return seconds
