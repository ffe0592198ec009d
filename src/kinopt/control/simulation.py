r"""Closed-loop simulation of a :class:`~kinopt.MPC` against a kinematic model of the robot,
with scripted targets and obstacles.

The robot integrates each command exactly, :math:`q \leftarrow q + v \Delta t` (a
kinematic model: the commanded joint velocity is the joint velocity). Every tick the
controller sees the state (q, v) and, with ``predict`` (the default), the target's and the
obstacles' next ``horizon`` points of their scripts, one per stage (the prediction a
planner of scripted paths has), or without it the target and the scene of that time held
over the horizon (a controller with no model of their motion); the record keeps,
per tick, the solve time and iterations, the status, the tracking error after the tick (the
position [m] and rotation [rad] errors of the new configuration against the target at
t + dt), the margins to the joint, velocity and acceleration limits (negative: violated)
and, with a scene, the smallest clearance of the new configuration (NumPy re-check of the
bodies against the scene at t + dt).

Scripted targets (:func:`scripted_target`): ``circle`` (radius, speed), ``figure8``
(a lemniscate of Gerono with the same size), ``random_walk`` (seeded: at ``speed``, its
heading turning at a random rate, an Ornstein-Uhlenbeck process of ``TURN_RATE`` and
``TURN_TIME``, pulled back toward the start near ``radius``; a heading drawn afresh each
step would jitter with accelerations no arm follows), ``jump`` (held, then displaced by
``jump`` [m] along x, or by the vector ``jump``, at ``jump_time``).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from kinopt._validate import FloatArray, as_int, as_positive_float, as_vector
from kinopt.collision.scene import Scene
from kinopt.control.mpc import MPC
from kinopt.errors import KinoptError
from kinopt.status import Status

__all__ = ["SCRIPTS", "SimulationRecord", "scripted_target", "simulate"]

SCRIPTS = ("circle", "figure8", "random_walk", "jump")
# The random walk's rate of turn: an Ornstein-Uhlenbeck process with this standard deviation
# [rad/s] and correlation time [s]: a smooth path whose acceleration (speed times the rate)
# stays bounded, not a jitter.
TURN_RATE = 2.0
TURN_TIME = 0.5


def scripted_target(
    kind: str, start: Any, *, radius: float = 0.2, speed: float = 0.5, jump: Any = 0.3,
    jump_time: float = 0.5, seed: int = 0, dt: float = 0.01,
) -> Callable[[float], FloatArray]:  # fmt: skip
    """t [s] -> target: the start target's position moved on the script (module text), its
    orientation (for a (4, 4) pose) held. ``start``: a (2,) point (planar arm), (3,) point
    or (4, 4) pose; radius [m], speed [m/s], jump [m] at jump_time [s] (along x, or a
    displacement vector of the target's dimension); random_walk: seeded, one step per
    ``dt``."""
    if kind not in SCRIPTS:
        raise KinoptError(f"kind must be one of {SCRIPTS}, got {kind!r}")
    base = np.array(start, dtype=np.float64)
    if base.shape not in ((2,), (3,), (4, 4)) or not np.isfinite(base).all():
        raise KinoptError(f"start must be a finite (2,), (3,) or (4, 4) target, got {base.shape}")
    radius = as_positive_float(radius, "radius")
    speed = as_positive_float(speed, "speed")
    point = base[:3, 3] if base.shape == (4, 4) else base
    dim = point.shape[0]
    omega = speed / radius
    if np.ndim(jump) == 0:
        leap = np.zeros(dim)
        leap[0] = float(jump)
    else:
        leap = as_vector(jump, "jump", dim)

    def offset(t: float) -> FloatArray:
        d = np.zeros(dim)
        if kind == "circle":  # starts at the start point, centre radius to -x
            d[0], d[1] = radius * (np.cos(omega * t) - 1.0), radius * np.sin(omega * t)
        elif kind == "figure8":
            d[0], d[1] = radius * np.sin(omega * t), 0.5 * radius * np.sin(2.0 * omega * t)
        elif kind == "jump" and t >= jump_time:
            d[:] = leap
        return d

    walk: list[FloatArray] = [np.zeros(dim)]
    rng = np.random.default_rng(seed)
    # the heading and its rate of turn [rad/s] (an OU process) at the last step walked
    state = {"head": _unit(np.asarray(rng.normal(size=dim))), "rate": np.zeros(dim)}

    def walked(t: float) -> FloatArray:
        k = max(0, round(t / dt))
        while len(walk) <= k:
            rate = state["rate"] * (1.0 - dt / TURN_TIME) + TURN_RATE * np.sqrt(
                2.0 * dt / TURN_TIME
            ) * rng.normal(size=dim)
            head = state["head"]
            pos = walk[-1]
            # toward the start, harder the nearer the edge (inside half the radius: none),
            # turning at up to 10 rad/s there
            reach = float(np.linalg.norm(pos))
            pull = max(0.0, reach / radius - 0.5) * 20.0
            inward = -pos / max(reach, 1e-12)
            head = _unit(head + dt * (rate - (rate @ head) * head + pull * inward))
            nxt = pos + speed * dt * head
            if np.linalg.norm(nxt) > radius:  # (never outside: mirrored as a last resort)
                out = _unit(nxt)
                head = _unit(head - 2.0 * (head @ out) * out)
                nxt = pos + speed * dt * head
            state["rate"], state["head"] = rate, head
            walk.append(nxt)
        return walk[k]

    def target(t: float) -> FloatArray:
        d = walked(t) if kind == "random_walk" else offset(t)
        if base.shape == (4, 4):
            out = base.copy()
            out[:3, 3] += d
            return out
        return base + d

    return target


def _unit(v: FloatArray) -> FloatArray:
    return v / np.linalg.norm(v)


@dataclass(frozen=True)
class SimulationRecord:
    """Per-tick arrays of :func:`simulate` (T ticks; n joints).

    Attributes:
        t: (T,) time at the start of each tick [s]; q, v: (T + 1, n) states (the first the
            initial one) [rad, rad/s]; targets: (T, ...) the target at t + dt.
        solve_time: (T,) seconds per tick; iterations: (T,); status: (T,) Status codes.
        position_error, rotation_error: (T,) after each tick [m, rad] (rotation 0 for
            point targets).
        limit_margin, velocity_margin, acceleration_margin: (T,) the smallest margin to the
            joint limits [rad], velocity limits [rad/s] and acceleration limits [rad/s^2];
            negative: violated.
        clearance: (T,) the smallest body distance after each tick [m] (inf: no scene).
        hard_error: (T,) the largest error of a task stack's hard rows after each tick
            (its hard levels' equality rows, |e|, and its inequality rows, max(e, 0)) [m,
            rad] (0 for a planar arm or a chain).
        margin: the collision margin the controller keeps [m].
    """

    t: FloatArray
    q: FloatArray
    v: FloatArray
    targets: FloatArray
    solve_time: FloatArray
    iterations: np.ndarray
    status: np.ndarray
    position_error: FloatArray
    rotation_error: FloatArray
    limit_margin: FloatArray
    velocity_margin: FloatArray
    acceleration_margin: FloatArray
    clearance: FloatArray
    hard_error: FloatArray
    margin: float

    def summary(self, settle: float = 0.0) -> dict[str, float]:
        """Figures over the ticks from ``settle`` seconds on (tracking RMS; every tick for
        the counts): solve time median / p99 [ms], iterations median, RMS position and
        rotation errors, limit violations, collisions (clearance below 0), margin
        violations (below the margin), safe stops."""
        late = self.t >= settle
        tol = 1e-9
        return {
            "ticks": float(self.t.shape[0]),
            "median_ms": float(np.median(self.solve_time) * 1e3),
            "p99_ms": float(np.percentile(self.solve_time, 99) * 1e3),
            "iterations": float(np.median(self.iterations)),
            "rms_position": float(np.sqrt(np.mean(self.position_error[late] ** 2))),
            "rms_rotation": float(np.sqrt(np.mean(self.rotation_error[late] ** 2))),
            "limit_violations": float(
                np.sum(
                    (self.limit_margin < -tol)
                    | (self.velocity_margin < -tol)
                    | (self.acceleration_margin < -tol)
                )
            ),
            "collisions": float(np.sum(self.clearance < 0.0)),
            "margin_violations": float(np.sum(self.clearance < self.margin - 1e-6)),
            "safe_stops": float(np.sum(self.status == int(Status.SAFE_STOP))),
            "hard_error": float(self.hard_error.max(initial=0.0)),
        }


def simulate(
    mpc: MPC, q0: Any, target: Callable[[float], Any], ticks: int, *,
    scene: Callable[[float], Scene] | Scene | None = None, v0: Any = None,
    predict: bool = True,
) -> SimulationRecord:  # fmt: skip
    """Run ``mpc`` for ``ticks`` ticks from (q0, v0 = 0) toward ``target(t)`` among
    ``scene(t)`` (or a fixed Scene; None: the MPC's own), the target and obstacles
    predicted over the horizon or held (``predict``); module text."""
    ticks = as_int(ticks, "ticks", minimum=1)
    if not callable(target):
        raise KinoptError("target must be a function of time t [s] -> target")
    q = np.array(q0, dtype=np.float64)
    v = np.zeros(mpc.n) if v0 is None else np.array(v0, dtype=np.float64)
    dt, horizon = mpc.dt, mpc.horizon
    scene_at: Callable[[float], Scene | None]
    if scene is None or isinstance(scene, Scene):
        scene_at = lambda t: scene  # noqa: E731
    elif callable(scene):
        scene_at = scene
    else:
        raise KinoptError("scene must be a kinopt.Scene, a function t -> Scene, or None")
    mpc.reset()
    qs, vs = [q.copy()], [v.copy()]
    rec: dict[str, list[Any]] = {k: [] for k in (
        "t", "targets", "time", "it", "status", "pos", "rot", "lim", "vel", "acc", "clear",
        "hard",
    )}  # fmt: skip
    bodies, joints = mpc.bodies, mpc.joint_columns
    for k in range(ticks):
        t = k * dt
        moved = scene_at(t + dt)  # where the obstacles are when the command has run
        if predict:
            preds = _stages([target(t + (i + 1) * dt) for i in range(horizon)])
            world: Any = moved
            if moved is not None and callable(scene):  # the obstacles at each stage
                world = [moved] + [scene_at(t + (i + 1) * dt) for i in range(1, horizon)]
        else:
            preds, world = [target(t)] * horizon, scene_at(t)
        start = time.perf_counter()
        cmd = mpc.step((q, v), preds, world)
        elapsed = time.perf_counter() - start
        v_new = cmd.velocity
        q_new = mpc.integrate(q, v_new)
        goal = target(t + dt)
        pos, rot = mpc.target_errors(q_new, goal)
        rec["t"].append(t)
        rec["targets"].append(goal)
        rec["time"].append(elapsed)
        rec["it"].append(cmd.nit)
        rec["status"].append(int(cmd.status))
        rec["pos"].append(pos)
        rec["rot"].append(rot)
        lower, upper = mpc.model.lower, mpc.model.upper
        rec["lim"].append(float(min((q_new - lower).min(), (upper - q_new).min())))
        rec["vel"].append(float((mpc.velocity_limit[joints] - np.abs(v_new[joints])).min()))
        acc = np.abs(v_new[joints] - v[joints]) / dt
        rec["acc"].append(float((mpc.acceleration_limit[joints] - acc).min()))
        rec["hard"].append(mpc.hard_error(q_new))
        after: Scene = mpc.scene if moved is None else moved
        if bodies is not None:
            d = bodies.clearances(q_new, after)
            rec["clear"].append(float(min(d.values())) if d else np.inf)
        else:
            rec["clear"].append(np.inf)
        q, v = q_new, v_new.copy()
        qs.append(q.copy())
        vs.append(v.copy())
    return SimulationRecord(
        np.array(rec["t"]), np.array(qs), np.array(vs), np.array(rec["targets"]),
        np.array(rec["time"]), np.array(rec["it"]), np.array(rec["status"]),
        np.array(rec["pos"]), np.array(rec["rot"]), np.array(rec["lim"]), np.array(rec["vel"]),
        np.array(rec["acc"]), np.array(rec["clear"]), np.array(rec["hard"]),
        mpc.margin,
    )  # fmt: skip


def _stages(preds: list[Any]) -> Any:
    """The N predicted targets as step takes them: the list, or for a task stack's
    {name: target} dicts one dict of {name: the N targets}."""
    if preds and isinstance(preds[0], dict):
        return {name: [p[name] for p in preds] for name in preds[0]}
    return preds
