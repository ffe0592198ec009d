r"""Minimum-energy joint-space motion of a serial chain (or a planar arm) among obstacles,
between two configurations (the seed's motion problem with a fixed end, for URDF robots).

The path is :math:`s` stages of constant joint velocity through :math:`\psi_0 = q_a,
\psi_1, \dots, \psi_{s-1}, \psi_s = q_b`; the variables are the free waypoints
:math:`x = (\psi_1, \dots, \psi_{s-1})` and the problem is

.. math:: \min_x E = \frac{s}{2} \sum_{k=1}^{s} \|\psi_k - \psi_{k-1}\|^2
    \quad\text{s.t.}\quad d_e(\psi(k, t)) \ge m' \;\; \forall (k, t) \in \mathcal S,\ e,
    \qquad l \le \psi_k \le u,

the seed's energy :math:`\frac{1}{2s}\sum \|\varphi_k\|^2` with :math:`\varphi_k = s(\psi_k -
\psi_{k-1})`, d_e the distance of each collision sphere to each obstacle (and of each
self-collision sphere pair; for a planar arm, of each link capsule), at the samples
:math:`\psi(k, t) = \psi_{k-1} + t(\psi_k - \psi_{k-1})` of :math:`\mathcal S` (every
waypoint and every stage's middle, more where the swept check asks), and m' = margin +
0.1 mm for an obstacle; for a pair of the chain's own links m' less (margin -
self_margin), at least 0.1 mm (self_margin defaults to 0: links that do not touch, on
spheres that enclose their meshes; MoveIt pads links by 0 by default). Without obstacles
the straight line is the global minimum; it is tried first and returned when it is proven
free.

**The margin is a preference** (:func:`stage_margins`): a start or goal closer to an
obstacle than the margin (or with links closer than self_margin) but not in collision — a
grasp — is accepted; the stage next to it asks for half its clearance and the next two
climb back to the margin. Where the way itself is narrower than the margin (a chain's
stage whose samples the stiff penalty, from ``MU_EASE`` on, leaves short of it), that
stage's margin is eased to what its samples reach, less the penalty's inflation (at most
to half of it), and the solve goes on; every other stage keeps the margin. The plan
reports the clearance each stage asked for (``stage_margin``) and reached
(``stage_clearance``); its message says where and why it eased.

**Solver** (compiled): a quadratic penalty on the hinges, with the clearance asked for
inflated by ``INFLATE`` so that the penalty's compromise still lands at least m' clear,

.. math:: M(x) = E(x) + \frac{\mu}{2} \sum_{(k,t) \in \mathcal S} \sum_e
    \max(0,\, m' + \iota - d_e)^2,

minimized by Gauss-Newton: the energy's Hessian and the hinges' :math:`2 a_e a_e^T`
(:math:`a_e = J_e^T \nabla d_e`) make a block-tridiagonal system (a sample couples only the
two waypoints of its stage), solved by block :math:`L D L^T` in :math:`O(s n^3)`; a
backtracking Armijo line search on M from twice the step length accepted last (at most
1), each trial projected onto the limits, a rejected step shortened to the minimum of the
quadratic through M, its slope and the trial's M (by a factor in [0.1, 0.5]). :math:`\mu`
grows tenfold (from ``MU_START``) until every sample is m' clear. Every stage is then put
through the swept check (:func:`kinopt.collision.swept.chain_segment_clear`); a stage not
proven free gets twice the samples and is solved again.

**Starts, feasibility first.** A straight line that already clears its samples is solved
first (without obstacles in the way it is the global minimum). Otherwise the first start is
a collision-free path from the compiled RRT-Connect (:mod:`kinopt.planning.sampling`,
milliseconds), shortened and resampled to s equal stages, optimized the same way (with the
stiff weight ``MU_CLEAR_START`` from the first step where it clears its samples), as Tesseract
seeds TrajOpt with OMPL; the straight line comes next, then more RRT-Connect paths (or
lines through a random clear configuration where none is found). The search stops at the
first ``best_of`` successes and returns the lowest energy.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
from typing import Any

import numpy as np

from kinopt._jit import solve_clock
from kinopt._validate import (
    FloatArray,
    as_int,
    as_limit_pair,
    as_nonnegative_float,
    as_positive_float,
    into_limits,
)
from kinopt.collision.bodies import ChainBodies, as_bodies, clear_endpoints
from kinopt.collision.planar_bodies import PlanarBodies
from kinopt.collision.rows import BUFFER
from kinopt.collision.scene import Scene
from kinopt.collision.swept import SweptCheck, chain_nearest
from kinopt.errors import KinoptError
from kinopt.models.planar import PlanarArm
from kinopt.models.serial import SerialChain
from kinopt.planning.motion import MotionPlan
from kinopt.planning.path_solver import chain_path_solve, planar_path_solve
from kinopt.planning.sampling import (
    MAX_NODES,
    RESOLUTION,
    SHORTCUTS,
    STEP,
    chain_rrt_connect,
    planar_rrt_connect,
    resample,
    validity_args,
)
from kinopt.result import History
from kinopt.status import Status

__all__ = ["plan_path"]

# Clearance [m] the penalty asks for beyond m' (see the module text).
INFLATE = 2e-3
# First penalty weight [rad^2 / m^2], and the last one tried.
MU_START = 1e3
MU_LAST = 1e6
# From this penalty weight on, a chain's stage whose samples stay short of its margin has
# the margin eased to what they reach (_PathSearch.ease_narrow).
MU_EASE = 1e5
# First penalty weight from a start that is already clear at every sample.
MU_CLEAR_START = 1e5
# Gauss-Newton iterations per penalty weight, and the relative decrease that ends them
# (3e-4: on 42 MotionBenchMaker problems 0.6 % less energy in all than 1e-5, with 0.6x the
# merit evaluations; 1e-8 had needed 1.4x those of 1e-5 for the same energies to 0.5 %; a
# weight's solve is a step of the continuation, not the answer).
GN_ITER = 60
GN_RTOL = 3e-4
# Rounds of extra samples for stages the swept check cannot prove.
DENSIFY_ROUNDS = 3
# The default search: at most this many restarts after the first start, within this
# wall-clock budget [s].
PATH_RESTARTS = 11
PATH_BUDGET = 1.0
# The share of the budget the first start (the straight line) may use.
FIRST_SHARE = 0.3
# How far [rad or m] a start or goal may lie beyond a limit and be clamped into it (URDFs
# round pi to 3.14159 while requests hold roll joints at +-pi: 2.7e-6 rad beyond).
ENDPOINT_TOLERANCE = 1e-3
# Next to an endpoint closer than the margin: its stage asks for EASE x the endpoint's
# clearance, and the EASE_STAGES after it climb back to the margin.
EASE = 0.5
EASE_STAGES = 2
# Random change [rad] of the waypoints when a penalty weight leaves the path stuck.
SHAKE = 0.02
# Restart k puts its via configuration min(1, k / VIA_SPREAD) of the way to a random one.
VIA_SPREAD = 6


def plan_path(
    model: SerialChain | PlanarArm,
    q_start: Any,
    q_goal: Any,
    *,
    stages: int = 32,
    scene: Scene | None = None,
    collision: ChainBodies | PlanarBodies | None = None,
    margin: float = 0.01,
    self_collision: bool = True,
    self_margin: float = 0.0,
    limits: Any = None,
    restarts: int = PATH_RESTARTS,
    best_of: int = 1,
    time_budget: float | None = PATH_BUDGET,
    seed: int = 0,
    endpoint_tolerance: float = ENDPOINT_TOLERANCE,
) -> MotionPlan:
    """Plan the minimum-energy motion of a chain (or a planar arm) from ``q_start`` to
    ``q_goal`` that keeps ``margin`` [m] from the scene's obstacles and, with
    ``self_collision``, ``self_margin`` between the model's own links, see the module text.

    Args:
        model: a serial chain, or a planar arm; q_start, q_goal: (n,) configurations [rad
            or m], inside the limits (or at most ``endpoint_tolerance`` beyond, clamped into
            them: the message says so) and not in collision (where a chain's spheres fitted
            to its meshes overlap at one, the links involved are fitted again to within 3 mm
            and the plan uses those: :func:`~kinopt.collision.bodies.clear_endpoints`). A
            continuous joint's goal is reached the short way: the path ends at the goal's
            angle plus the multiple of 2 pi nearest the start (the message names the joints
            it moved).
        stages: s >= 1 stages of constant velocity (s + 1 waypoints).
        scene, collision, margin, self_collision: as for :class:`kinopt.IKSolver` (the
            bodies default to the chain's URDF collision spheres, a planar arm's segments);
            for a chain the margin is eased next to an endpoint closer than it and where
            the way is narrower than it (module text); a planar arm keeps it on every stage.
        self_margin: the clearance [m] a chain's own links keep from each other, 0 <=
            self_margin <= margin (0: not touching, on spheres that enclose the link meshes,
            as MoveIt pads links by 0 by default; a pair closer at an endpoint eases its
            stages as the margin does); a planar arm's links keep the margin.
        limits: (lower, upper) on every waypoint, scalars or (n,); None: the model's.
        restarts: the most starts the search solves after the first (module text: the
            straight line where it clears its samples, RRT-Connect paths seeded by
            ``seed``, lines through a random clear configuration); it stops at the first
            ``best_of`` successes and returns the lowest-energy one.
        time_budget: wall-clock budget [s] of the search (the straight line's solve may
            use FIRST_SHARE of it, the seeded starts the rest; read between Gauss-Newton
            steps and between RRT-Connect's extensions; time spent loading or compiling
            kernels is not counted); None: no limit.
        seed: seed of the random starts.
        endpoint_tolerance: how far [rad or m] q_start and q_goal may lie beyond a limit
            (ENDPOINT_TOLERANCE, 1e-3; 0 refuses any).

    Returns:
        A :class:`~kinopt.MotionPlan` (``velocities`` phi_k = s (psi_k - psi_{k-1})), a
        success only if every waypoint and stage middle is as clear as its stage asks
        (``stage_margin``: the margin, or eased as above) and every stage is proven
        collision-free by the swept check; otherwise TIME_BUDGET where the budget
        cut the search short, else IN_COLLISION, with the closest link or pair.
    """
    began = solve_clock()
    if not isinstance(model, SerialChain | PlanarArm):
        raise KinoptError(
            f"model must be a kinopt.SerialChain or PlanarArm, got {type(model).__name__}"
        )
    qa = model.check_q(q_start, "q_start")
    qb = model.check_q(q_goal, "q_goal")
    s = as_int(stages, "stages", minimum=1)
    lo, hi = as_limit_pair(limits, model.lower, model.upper, strict=False)
    reach = as_nonnegative_float(endpoint_tolerance, "endpoint_tolerance", "rad or m")
    qa, start_note = into_limits(qa, lo, hi, "q_start", reach)
    qb, goal_note = into_limits(qb, lo, hi, "q_goal", reach)
    qb, turn_note = _short_way(model, qa, qb, lo, hi)
    notes = [note for note in (start_note, goal_note, turn_note) if note]
    if scene is not None and not isinstance(scene, Scene):
        raise KinoptError(f"scene must be a kinopt.Scene, got {type(scene).__name__}")
    scene = Scene() if scene is None else scene
    m = as_nonnegative_float(margin, "margin", "m")
    m_self = as_nonnegative_float(self_margin, "self_margin", "m")
    if m_self > m:
        raise KinoptError(f"self_margin must be at most margin ({m:g} m), got {m_self:g}")
    count = 1 + as_int(restarts, "restarts", minimum=0)
    best_of = as_int(best_of, "best_of", minimum=1)
    if time_budget is not None:
        time_budget = as_positive_float(time_budget, "time_budget")
    seed = as_int(seed, "seed", minimum=0)
    bodies = as_bodies(model, collision)
    if isinstance(bodies, PlanarBodies):
        bodies.check_scene(scene)
    bodies, refit = clear_endpoints(bodies, scene, [("q_start", qa), ("q_goal", qb)],
                                    self_collision)  # fmt: skip
    if refit:
        notes.append(refit)
    search = _PathSearch(bodies, scene, m, self_collision, m_self, qa, qb, s, lo, hi)
    deadline = None if time_budget is None else solve_clock() + time_budget
    rng = np.random.default_rng(seed)
    tried: list[_Attempt] = []
    labels: list[str] = []
    # feasibility first: a straight line that already clears its samples is solved first;
    # one that does not comes after the first RRT-Connect path (found in milliseconds)
    line_first = search.clear_at_samples(search.line(), search.base_samples(),
                                         search.stage_margin)  # fmt: skip
    line_at = 0 if line_first else 1
    for index in range(count):
        if index and deadline is not None and solve_clock() > deadline:
            break  # (the plan says the budget was spent after `index` starts)
        seeded = None if index == line_at else search.sampled(rng, deadline)
        if index == line_at or (index == 0 and seeded is None):
            label, x0 = "straight line", search.line()
            line_at = index
        elif seeded is not None:
            label, x0 = "RRT-Connect path", seeded
        else:
            label, x0 = "lines through a random clear configuration", search.via(rng, index)
        # the straight line may use FIRST_SHARE of the budget, the rest is the seeds'
        stop = deadline
        if index == line_at and time_budget is not None:
            stop = solve_clock() + FIRST_SHARE * time_budget
        tried.append(search.solve(x0, straight=index == line_at, rng=rng, deadline=stop))
        labels.append(label)
        if sum(a.ok for a in tried) >= best_of:
            break
    plan = search.plan(tried, labels, count, began)
    if notes:
        plan = dataclasses.replace(plan, message=f"{plan.message}; {'; '.join(notes)}")
    return plan


def _short_way(model: SerialChain | PlanarArm, qa: FloatArray, qb: FloatArray,
               lo: FloatArray, hi: FloatArray) -> tuple[FloatArray, str]:  # fmt: skip
    """``qb`` with each continuous joint's angle moved by the multiple of 2 pi that brings
    it nearest ``qa`` (where the limits allow it), and a note naming the joints moved.
    The energy is a sum over joints of squared steps, so this is the goal's equivalent of
    least energy: without obstacles its straight line is the global minimum."""
    out = qb.copy()
    for j in np.flatnonzero(model.wrap):
        # (the goal itself is inside the limits: the nearest equivalent there replaces it)
        turn = np.round((qb[j] - qa[j]) / (2.0 * np.pi))
        for k in (turn - 1.0, turn, turn + 1.0):
            near = qb[j] - 2.0 * np.pi * k
            if lo[j] <= near <= hi[j] and abs(near - qa[j]) < abs(out[j] - qa[j]):
                out[j] = near
    moved = np.flatnonzero(out != qb)
    if not moved.size:
        return qb, ""
    joints = ", ".join(f"joint {int(i)} to {out[i]:.6g}" for i in moved)
    return out, f"continuous joints take the short way to the goal's angle ({joints})"


class _Attempt:
    """One start's outcome: free waypoints x, whether it is a proven success, the rounds,
    whether the budget stopped it, and the clearance each stage asked for."""

    def __init__(self, x: FloatArray, ok: bool, rounds: list[tuple[float, float, int, float]],
                 nit: int, nfev: int, margins: FloatArray,
                 timed_out: bool = False) -> None:  # fmt: skip
        self.x, self.ok, self.rounds, self.nit, self.nfev = x, ok, rounds, nit, nfev
        self.margins, self.timed_out = margins, timed_out


# A chain's smallest distance at each configuration and its element (_PathSearch.nearest).
_Nearest = tuple[FloatArray, np.ndarray]


class _PathSearch:
    """The problem's compiled data, and the solve of one start (module text)."""

    def __init__(self, bodies: ChainBodies | PlanarBodies, scene: Scene, margin: float,
                 self_collision: bool, self_margin: float, qa: FloatArray, qb: FloatArray,
                 s: int, lo: FloatArray, hi: FloatArray) -> None:  # fmt: skip
        self.bodies, self.scene, self.margin = bodies, scene, margin
        self.self_collision, self.self_margin = self_collision, self_margin
        # (a chain's pairs ask `credit` less than the obstacles: chain_nearest, chain_penalty)
        pairs = isinstance(bodies, ChainBodies) and self_collision and len(bodies.pairs) > 0
        self.credit = margin - self_margin if pairs else 0.0
        self.qa, self.qb, self.s, self.lo, self.hi = qa, qb, s, lo, hi
        self.n = qa.shape[0]
        self.rows = bodies.rows(scene, self_collision)
        self._coll: dict[float, tuple[Any, ...]] = {}
        self.coll = self.coll_at(margin)
        # (the swept check proves contact-freeness; the samples hold the margins)
        self.swept = SweptCheck(bodies, scene, self_collision)
        self.stage_margin = np.full(s, margin)
        self.path_solve: Any  # one penalty weight's Gauss-Newton solve
        if isinstance(bodies, ChainBodies):
            ends, _ = self.nearest(np.array([qa, qb])) if self.rows else (np.full(2, np.inf), 0)
            self.stage_margin = stage_margins(margin, s, ends[0], ends[1])
            self.path_solve = chain_path_solve
            self.pargs: tuple[Any, ...] = (*bodies.chain.fk_data, self.coll, INFLATE,
                                           self.credit)
        else:  # rows asking for the penalty's clearance
            inflated = bodies.kernel_data(scene, margin + INFLATE, self_collision)
            self.path_solve = planar_path_solve
            self.pargs = (bodies.arm.lengths, inflated, max(self.rows, 1))

    def coll_at(self, margin: float) -> Any:
        """The bodies' kernel data for one margin (kept: a few margins per search)."""
        if margin not in self._coll:
            self._coll[margin] = self.bodies.kernel_data(self.scene, margin, self.self_collision)
        return self._coll[margin]

    def sample_margins(self, samples: FloatArray, margins: FloatArray) -> FloatArray:
        """The clearance each sample (k, t) asks for: its stage's margin (a waypoint ending
        stage k: the smaller of stages k and k + 1)."""
        k = samples[:, 0].astype(np.int64)
        out = margins[k - 1].copy()
        inner = (samples[:, 1] == 1.0) & (k < self.s)
        out[inner] = np.minimum(out[inner], margins[k[inner]])
        return out

    def ease_narrow(self, x: FloatArray, samples: FloatArray, margins: FloatArray) -> bool:
        """Where the stiff penalty leaves a stage's samples short of its margin (the way is
        narrower there), ease that stage's margin to what its samples reach, c (a waypoint
        counts for both its stages), less the penalty's inflation, and at most to EASE c,
        in place; False (nothing eased) if a short stage reaches no clearance or the model
        is a planar arm (its margin holds)."""
        if not isinstance(self.bodies, ChainBodies) or self.rows == 0:
            return False
        reached, _ = self.nearest(_sample_configs(self.path(x), samples),
                                  self.margin + 2.0 * BUFFER)  # fmt: skip
        k = samples[:, 0].astype(np.int64) - 1
        per_stage = np.full(self.s, np.inf)
        np.minimum.at(per_stage, k, reached)
        ends = (samples[:, 1] == 1.0) & (k + 1 < self.s)
        np.minimum.at(per_stage, k[ends] + 1, reached[ends])
        short = per_stage < margins + BUFFER
        if not short.any() or (per_stage[short] <= 2.0 * BUFFER).any():
            return False
        reach = per_stage[short] - BUFFER
        margins[short] = np.minimum(margins[short],
                                    np.maximum(EASE * reach, reach - INFLATE - BUFFER))  # fmt: skip
        return True

    def line(self) -> FloatArray:
        t = np.arange(1, self.s)[:, None] / self.s
        return np.ascontiguousarray((self.qa + t * (self.qb - self.qa)).ravel())

    def via(self, rng: np.random.Generator, index: int) -> FloatArray:
        """Lines q_a -> v -> q_b (v at the middle stage), v collision-free: the middle of
        q_a, q_b moved a fraction min(1, index / VIA_SPREAD) of the way to a uniform
        random configuration (near detours first, anywhere later)."""
        lo = np.where(np.isfinite(self.lo), self.lo, -np.pi)
        hi = np.where(np.isfinite(self.hi), self.hi, np.pi)
        mid = 0.5 * (self.qa + self.qb)
        frac = min(1.0, index / VIA_SPREAD)
        for _ in range(200):
            v = mid + frac * (rng.uniform(lo, hi) - mid)
            if self.rows == 0 or self.bodies.clear_mask(v[None], self.coll, self.rows)[0]:
                break
        half = max(self.s // 2, 1)
        out = np.empty((self.s + 1, self.n))
        for k in range(self.s + 1):
            if k <= half:
                out[k] = self.qa + (k / half) * (v - self.qa)
            else:
                out[k] = v + ((k - half) / (self.s - half)) * (self.qb - v)
        return np.ascontiguousarray(out[1:-1].ravel())

    def sampled(self, rng: np.random.Generator, deadline: float | None) -> FloatArray | None:
        """The free waypoints of a compiled RRT-Connect path (shortcut, resampled to s
        stages of equal length; contact-free, the optimization then asks for the margin),
        or None if it finds none within MAX_NODES or before the ``deadline`` (solve clock)
        (:mod:`kinopt.planning.sampling`)."""
        if self.rows == 0:
            return None
        lo = np.where(np.isfinite(self.lo), self.lo, self.qa - np.pi)
        hi = np.where(np.isfinite(self.hi), self.hi, self.qa + np.pi)
        free = self.coll_at(0.0)
        seed = int(rng.integers(0, 2**63))
        b = self.bodies
        if isinstance(b, ChainBodies):
            vargs = validity_args(b, free)
            connect = chain_rrt_connect
        else:
            vargs = (b.arm.lengths, free, np.empty(self.rows), np.empty((self.rows, self.n)))
            connect = planar_rrt_connect
        left = 0 if deadline is None else max(1, int(1e9 * (deadline - solve_clock())))
        found, ok = connect(vargs, self.qa, self.qb, lo, hi, STEP, RESOLUTION, MAX_NODES, seed,
                            SHORTCUTS, left)  # fmt: skip
        if not ok:
            return None
        path = resample(found, self.s)
        return np.ascontiguousarray(path[1:-1].ravel())

    def base_samples(self) -> FloatArray:
        """Every waypoint and stage middle (the goal excluded): the samples a solve starts with."""
        return np.array([(k, t) for k in range(1, self.s + 1) for t in (0.5, 1.0)
                         if not (k == self.s and t == 1.0)])  # fmt: skip

    def path(self, x: FloatArray) -> FloatArray:
        return np.vstack([self.qa, x.reshape(-1, self.n), self.qb])

    def unproven(self, x: FloatArray) -> list[int]:
        """Stages (1-based) the swept check cannot prove free."""
        if self.rows == 0:
            return []
        return [k + 1 for k in self.swept.unproven(self.path(x))]

    def clear_at_samples(self, x: FloatArray, samples: FloatArray, stage: FloatArray) -> bool:
        """Every sample at least as clear as its stage asks (:meth:`sample_margins`)."""
        if self.rows == 0:
            return True
        configs = _sample_configs(self.path(x), samples)
        margins = self.sample_margins(samples, stage)
        if isinstance(self.bodies, ChainBodies):
            return bool((self.nearest(configs, self.margin + BUFFER)[0] >= margins).all())
        return all(
            bool(self.bodies.clear_mask(configs[margins == m], self.coll_at(float(m)),
                                        self.rows).all())
            for m in np.unique(margins)
        )  # fmt: skip

    def solve(self, x0: FloatArray, *, straight: bool, rng: np.random.Generator,
              deadline: float | None) -> _Attempt:  # fmt: skip
        """The penalty continuation from x0, then the swept check and densification (module
        text); a weight that leaves the closest sample where it was (a stationary point of
        the penalty, e.g. an obstacle straight out along a link's only axis) shakes the
        waypoints by ``SHAKE`` [rad] before the next."""
        x = x0.copy()
        samples = self.base_samples()
        margins = self.stage_margin.copy()
        rounds: list[tuple[float, float, int, float]] = []
        nit = nfev = 0
        clear = self.clear_at_samples(x, samples, margins)
        if straight and clear and not self.unproven(x):
            return _Attempt(x, True, rounds, 0, 0, margins)
        if self.s == 1:
            return _Attempt(x, False, rounds, 0, 0, margins)
        # a start already clear at the samples keeps a stiff penalty from the first step
        mu = MU_CLEAR_START if clear else MU_START
        eased_at = 0.0
        for _ in range(DENSIFY_ROUNDS + 1):
            sk = np.ascontiguousarray(samples[:, 0].astype(np.int64))
            st = np.ascontiguousarray(samples[:, 1])
            sn = np.ascontiguousarray(self.sample_margins(samples, margins) + BUFFER)
            before = -np.inf
            while True:
                if deadline is not None and solve_clock() > deadline:
                    return _Attempt(x, False, rounds, nit, nfev, margins, timed_out=True)
                left = 0 if deadline is None else max(1, int(1e9 * (deadline - solve_clock())))
                it, ev, f, near = self.path_solve(
                    x, self.qa, self.qb, self.s, self.pargs, mu, sk, st, sn,
                    self.lo, self.hi, GN_ITER, GN_RTOL, left,
                )  # fmt: skip
                nit += it
                nfev += ev
                rounds.append((mu, f, it, near))
                if near >= 0.0:  # (near: the smallest slack)
                    break
                if mu >= MU_EASE and mu != eased_at and self.ease_narrow(x, samples, margins):
                    eased_at = mu  # (once per weight)
                    sn = np.ascontiguousarray(self.sample_margins(samples, margins) + BUFFER)
                    continue  # (the same weight, the eased margins)
                if mu >= MU_LAST:
                    break
                if near <= before + 1e-6:
                    x += rng.normal(scale=SHAKE, size=x.shape)
                    np.clip(x.reshape(-1, self.n), self.lo, self.hi, out=x.reshape(-1, self.n))
                before = near
                mu *= 10.0
            # (a last slack >= 0 says every sample is as clear as it asks: no second look)
            if rounds[-1][3] < 0.0 and not self.clear_at_samples(x, samples, margins):
                return _Attempt(x, False, rounds, nit, nfev, margins)
            bad = self.unproven(x)
            if not bad:
                return _Attempt(x, True, rounds, nit, nfev, margins)
            samples = _densify(samples, bad)
            mu = max(MU_START, mu / 100.0)  # room to move for the new samples
        return _Attempt(x, False, rounds, nit, nfev, margins)

    def plan(self, tried: list[_Attempt], labels: list[str], count: int, began: float
             ) -> MotionPlan:  # fmt: skip
        """The lowest-energy success of ``tried`` (of the ``count`` starts the search may
        solve), else the failure that came closest to clearing."""
        s = self.s
        energies = np.array([self.energy(a.x) if a.ok else np.nan for a in tried])
        ok_idx = [i for i, a in enumerate(tried) if a.ok]
        if ok_idx:
            best = min(ok_idx, key=lambda i: energies[i])
        else:  # the failure that came closest to clearing
            near = [self.closest(self.path(a.x)) for a in tried]
            best = max(range(len(tried)), key=lambda i: near[i][2])
        att = tried[best]
        path = self.path(att.x)
        # (a chain's distances at the waypoints, once: the closest element and the stages')
        found = self.nearest(path) if isinstance(self.bodies, ChainBodies) and self.rows else None
        name, distance, credited = self.closest(path, found)
        closest = (name, distance)
        velocities = s * np.diff(path, axis=0)
        gaps = np.concatenate([(path - self.lo).ravel(), (self.hi - path).ravel()])
        limit_margin = float(gaps.min())
        eased = self.eased(att.margins)
        margins = f"margin {self.margin:g} m" + (
            f", {self.self_margin:g} m between its links" if self.credit else "")
        if att.ok:
            status = Status.CONVERGED
            message = (
                f"collision-free: every waypoint and stage middle at least {self.margin:g} m "
                f"clear{eased}" + (f" ({self.self_margin:g} m between the robot's links)"
                                   if self.credit else "")
                + f" (closest: {closest[0]} at {closest[1]:.4g} m), every stage "
                f"proven by the swept check; energy {energies[best]:.6g}"
                + (f", from start {best} ({labels[best]})" if labels[best] != "straight line"
                   else ", the straight line")
                + (" (the global minimum)" if not att.rounds else "")
            )
        elif len(tried) < count or any(a.timed_out for a in tried):
            status = Status.TIME_BUDGET
            cut = sum(a.timed_out for a in tried)
            message = (
                f"budget spent after {len(tried)} of {count} starts"
                + (f" ({cut} stopped by it)" if cut else "")
                + f", no collision-free plan found yet: the best comes {closest[1]:.4g} m "
                f"close ({closest[0]}; {margins}); a larger time_budget may find one"
            )
        else:
            status = Status.IN_COLLISION
            message = (
                f"no collision-free plan found in {len(tried)} starts: the best comes "
                f"{closest[1]:.4g} m close ({closest[0]}; {margins}) or has a "
                "stage the swept check cannot prove; more stages or restarts may find a way"
            )
        rounds = att.rounds or [(0.0, self.energy(att.x), 0, credited - self.margin - BUFFER)]
        k = len(rounds)  # (one row a penalty round; the rounds' iterates are not kept)
        history = History(
            f=np.array([r[1] for r in rounds]), grad_norm=np.full(k, np.nan),
            violation=np.array([max(0.0, -r[3]) for r in rounds]), complementarity=np.zeros(k),
            step=np.zeros(k), parameter=np.array([r[0] for r in rounds]),
            flag=np.zeros(k, dtype=bool), x=np.tile(att.x, (k, 1)),
        )
        return MotionPlan(
            velocities=velocities, path=path, energy=self.energy(att.x),
            constraint_violation=float(np.linalg.norm(path[-1] - self.qb)),
            limit_margin=limit_margin, status=status, message=message, nit=k, inner_nit=att.nit,
            nfev=att.nfev, time=solve_clock() - began, history=history,
            multipliers=np.zeros(0), start_energies=energies, chosen_start=best,
            start_labels=tuple(labels), method="penalty-gauss-newton", closest=closest,
            stage_clearance=self.stage_clearances(path, found), stage_margin=att.margins.copy(),
        )

    def eased(self, margins: FloatArray) -> str:
        """Where the margin was eased (next to an endpoint closer than it; where the way is
        narrower than it), say so."""
        parts = []
        half = self.s // 2
        for name, k, side in (("start", 0, self.stage_margin[:half]),
                              ("goal", self.s - 1, self.stage_margin[half:])):  # fmt: skip
            m = float(self.stage_margin[k])
            if m < self.margin:
                eased = int(np.sum(side < self.margin))
                parts.append(f"{m:.3g} m next to the {name}, which lies closer than the "
                             f"margin, over {eased} stage{'s' if eased > 1 else ''}")  # fmt: skip
        narrow = margins < self.stage_margin
        if narrow.any():
            stages = ", ".join(str(int(k) + 1) for k in np.flatnonzero(narrow))
            parts.append(f"as little as {margins[narrow].min():.3g} m on stage"
                         f"{'s' if narrow.sum() > 1 else ''} {stages}, where the way is "
                         "narrower than the margin")  # fmt: skip
        return f" (eased to {' and '.join(parts)})" if parts else ""

    def stage_clearances(self, path: FloatArray, found: _Nearest | None = None) -> FloatArray:
        """The smallest clearance at each stage's ends and middle [m], as the margins
        measure it (:meth:`nearest`; ``found``: a chain's at the waypoints, where known)."""
        if self.rows == 0:
            return np.full(self.s, np.inf)
        mids = 0.5 * (path[:-1] + path[1:])
        if isinstance(self.bodies, ChainBodies):
            ends, _ = self.nearest(path) if found is None else found
            middles, _ = self.nearest(mids)
        else:
            ends = np.array([self.closest(q[None])[1] for q in path])
            middles = np.array([self.closest(q[None])[1] for q in mids])
        return np.minimum(np.minimum(ends[:-1], ends[1:]), middles)

    def energy(self, x: FloatArray) -> float:
        """E = (s/2) sum ||psi_k - psi_{k-1}||^2 [rad^2]."""
        return float(0.5 * self.s * (np.diff(self.path(x), axis=0) ** 2).sum())

    def nearest(self, configs: FloatArray, cap: float = np.inf) -> _Nearest:
        """A chain's smallest clearance [m] at each configuration (up to ``cap``), and its
        element (:func:`~kinopt.collision.swept.chain_nearest`), as the margins measure
        it: a distance to an obstacle, or between its own links plus margin - self_margin
        (where they do not touch)."""
        assert isinstance(self.bodies, ChainBodies)
        distance = np.empty(configs.shape[0])
        element = np.empty(configs.shape[0], dtype=np.int64)
        chain_nearest(*self.bodies.chain.fk_data, np.ascontiguousarray(configs), self.coll,
                      cap, self.credit, distance, element)  # fmt: skip
        return distance, element

    def closest(self, path: FloatArray,
                found: _Nearest | None = None) -> tuple[str, float, float]:  # fmt: skip
        """The link (or pair "a|b") nearest its margin over the waypoints, its distance [m]
        and its clearance as the margins measure it (:meth:`nearest`; ``found``: a chain's
        at the waypoints, where known)."""
        b = self.bodies
        best = ("", math.inf)
        if isinstance(b, PlanarBodies):
            for q in path:
                d = b.clearances(q, self.scene, self.self_collision)
                if d and min(d.values()) < best[1]:
                    best = min(d.items(), key=lambda item: item[1])
            return (*best, best[1])
        distance, element = self.nearest(path) if found is None else found
        i = int(np.argmin(distance))
        if not np.isfinite(distance[i]):
            return (*best, math.inf)
        e, credited = int(element[i]), float(distance[i])
        if e >= 0:
            return b.links[b.group[e]], credited, credited
        ga, gb = self.coll.pairs[-1 - e]
        raw = credited - self.credit if credited >= self.credit else credited
        return f"{b.links[ga]}|{b.links[gb]}", raw, credited


def stage_margins(margin: float, s: int, start: float, goal: float) -> FloatArray:
    """The clearance each of s stages asks for [m]: the margin, eased next to an endpoint
    that lies closer than it (a grasp): such an endpoint's first stage asks for
    EASE x its clearance, and the next EASE_STAGES stages climb back to the margin in equal
    steps. A start or goal closer than the margin is accepted (if not in collision); the
    path keeps the margin everywhere else."""
    out = np.full(s, margin)
    for clearance, order in ((start, np.arange(s)), (goal, np.arange(s)[::-1])):
        if not clearance < margin + BUFFER:
            continue
        low = EASE * max(clearance, 0.0)
        for j in range(min(EASE_STAGES + 1, s)):
            k = order[j]
            out[k] = min(out[k], low + (margin - low) * j / (EASE_STAGES + 1))
    return out


def _sample_configs(path: FloatArray, samples: FloatArray) -> FloatArray:
    k = samples[:, 0].astype(np.int64)
    t = samples[:, 1][:, None]
    return np.ascontiguousarray(path[k - 1] + t * (path[k] - path[k - 1]))


def _densify(samples: FloatArray, stages: list[int]) -> FloatArray:
    """Twice the samples on each of ``stages``: a new one between each two of its own."""
    extra = []
    for k in stages:
        ts = np.unique(np.concatenate([[0.0], samples[samples[:, 0] == k, 1], [1.0]]))
        extra += [(k, 0.5 * (a + b)) for a, b in itertools.pairwise(ts)]
    out = np.vstack([samples, np.array(extra)])
    return out[np.lexsort((out[:, 1], out[:, 0]))]
