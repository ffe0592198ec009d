"""OMPL as the benchmarks' peer planner: RRTConnect then OMPL's path simplifier, in a real
vector space with a box, a Python state-validity callback and OMPL's discrete motion check."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

import numpy as np

from kinopt.collision import ChainBodies
from kinopt.planning.sampling import chain_valid, validity_args


def sphere_checker(bodies: ChainBodies, coll: tuple[Any, ...]) -> Callable[[np.ndarray], bool]:
    """OMPL's state-validity callback on kinopt's sphere model: the compiled single-
    configuration check kinopt's own RRT-Connect is built on (``chain_valid``: the links
    from the tip, exiting at the first contact), called straight from Python. (The
    benchmarks' earlier callback, ``ChainBodies.clear_mask``, decides the same at margin 0
    but computes every row's clearance: 10.8 against 6.8 µs a call, 2,800 random MBM
    configurations.)"""
    vargs = validity_args(bodies, coll)

    def valid(q: np.ndarray) -> bool:
        return bool(chain_valid(q, vargs))

    return valid


def rrtconnect(valid: Callable[[np.ndarray], bool], lower, upper, start, goal, budget: float,
               resolution: float | None = None):  # fmt: skip
    """(seconds to a path, seconds with simplification (1 s), (k, n) path) or None if none
    is found within ``budget`` [s]. ``resolution``: OMPL's motion-check resolution as a
    fraction of the space's extent (None: OMPL's default, 1 %)."""
    from ompl import base as ob
    from ompl import geometric as og
    from ompl import util as ou

    ou.setLogLevel(ou.LOG_WARN)
    n = len(start)
    space = ob.RealVectorStateSpace(n)
    bounds = ob.RealVectorBounds(n)
    for i in range(n):
        bounds.setLow(i, float(lower[i]))
        bounds.setHigh(i, float(upper[i]))
    space.setBounds(bounds)
    setup = og.SimpleSetup(space)
    buf = np.empty(n)

    def check(state) -> bool:
        for i in range(n):
            buf[i] = state[i]
        return bool(valid(buf))

    setup.setStateValidityChecker(check)
    if resolution is not None:
        setup.getSpaceInformation().setStateValidityCheckingResolution(resolution)
    a, b = space.allocState(), space.allocState()
    for i in range(n):
        a[i], b[i] = float(start[i]), float(goal[i])
    setup.setStartAndGoalStates(a, b)
    setup.setPlanner(og.RRTConnect(setup.getSpaceInformation()))
    t0 = time.perf_counter()
    solved = setup.solve(budget)
    found = time.perf_counter() - t0
    if not solved or not setup.haveExactSolutionPath():
        return None
    setup.simplifySolution(1.0)
    total = time.perf_counter() - t0
    path = setup.getSolutionPath()
    pts = np.array([[path.getState(k)[i] for i in range(n)] for k in range(path.getStateCount())])
    return found, total, pts
