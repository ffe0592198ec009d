r"""Time-optimal parameterization of a joint path under velocity and acceleration limits
(TOPP-RA: Pham & Pham, "A new approach to time-optimal path parameterization based on
reachability analysis", IEEE T-RO 34(3), 2018).

**The path.** Waypoints :math:`w_0 \dots w_m` become a path q(s), s ∈ [0, L], L the summed
joint-space lengths of the segments, s at each waypoint the length so far:

- ``"spline"`` (default): the cubic spline through the waypoints with zero curvature at the
  ends (C², so the robot need not stop at the waypoints); it leaves the straight segments
  between waypoints by at most :attr:`Trajectory.deviation` [rad or m], which is measured
  and reported;
- ``"linear"``: the segments themselves (exactly the path a planner proved free), the robot
  at rest at every waypoint.

**The problem.** On a grid :math:`s_0 < \dots < s_N` (:math:`\Delta_i = s_{i+1} - s_i`),
with :math:`x_i = \dot s_i^2` and a constant :math:`u_i = \ddot s` on each interval, so that
:math:`x_{i+1} = x_i + 2 \Delta_i u_i`, the joint velocity and acceleration are
:math:`\dot q = q'(s) \dot s` and :math:`\ddot q = q'(s) u + q''(s) x`; the limits, imposed
at the gridpoints, are

.. math:: x_i \le \min_j (v_j / |q'_j(s_i)|)^2, \qquad
    -a_j \le q'_j(s_k)\, u_i + q''_j(s_k)\, x_k \le a_j \quad (k = i, i + 1),

the acceleration limits of an interval's both ends with its one u (TOPP-RA's first-order
interpolation, much closer to the continuous limits than collocation at one end).

**The algorithm.** A backward pass computes each gridpoint's controllable set
:math:`K_i = [\underline x_i, \overline x_i]` (the x from which some admissible u reaches
:math:`K_{i+1}`; :math:`K_N = \{0\}`, rest at the end), each bound a two-variable linear
program in (x, u) solved exactly by eliminating u (:func:`x_range`); a forward pass from
:math:`x_0 = 0` takes the largest admissible u that stays controllable. The time of an interval is
:math:`2 \Delta_i / (\sqrt{x_i} + \sqrt{x_{i+1}})`. The parameterization is time-optimal for
the gridded problem; between gridpoints the limits hold to the grid's accuracy, and
:meth:`Trajectory.limit_ratios` measures them on the samples. No jerk limit is imposed.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from scipy.interpolate import CubicSpline

from kinopt._jit import kernel
from kinopt._validate import FloatArray, as_int, as_positive_float, read_json
from kinopt.errors import KinoptError

__all__ = ["Trajectory", "time_parameterize"]

# Gridpoints per path segment (at least GRID_MIN in all), and the sampling step [s].
GRID_PER_SEGMENT = 20
GRID_MIN = 100
DT = 0.01


@dataclass(frozen=True)
class Trajectory:
    """Positions, velocities and accelerations of the joints at sample times.

    Attributes:
        times: (K,) [s], from 0 to ``duration``; positions, velocities, accelerations:
        (K, n) [rad or m, per s, per s²]; duration [s]; deviation: the farthest the path
        between two waypoints leaves the straight segment between them [rad or m] (0 for
        "linear");
        path: "spline" or "linear".
    """

    times: FloatArray
    positions: FloatArray
    velocities: FloatArray
    accelerations: FloatArray
    duration: float
    deviation: float
    path: str

    def limit_ratios(self, max_velocity: Any, max_acceleration: Any) -> tuple[float, float]:
        """The largest |velocity| / limit and |acceleration| / limit over samples and joints
        (1 is at the limit)."""
        n = self.positions.shape[1]
        v, a = _limit(max_velocity, n, "max_velocity"), _limit(max_acceleration, n,
                                                               "max_acceleration")  # fmt: skip
        return (float(np.max(np.abs(self.velocities) / v)),
                float(np.max(np.abs(self.accelerations) / a)))  # fmt: skip

    def to_dict(self) -> dict[str, Any]:
        return {"duration": self.duration, "deviation": self.deviation, "path": self.path,
                "times": self.times.tolist(), "positions": self.positions.tolist(),
                "velocities": self.velocities.tolist(),
                "accelerations": self.accelerations.tolist()}  # fmt: skip

    def save(self, path: str | Path) -> None:
        """Write the trajectory as JSON (the form :meth:`load` and ``kinopt view`` read)."""
        Path(path).write_text(json.dumps(self.to_dict()))

    @classmethod
    def load(cls, path: str | Path) -> Trajectory:
        """Read a trajectory written by :meth:`save`; KinoptError if malformed."""
        data = read_json(path, "trajectory")
        try:
            arrays = {k: np.asarray(data[k], dtype=np.float64)
                      for k in ("times", "positions", "velocities", "accelerations")}  # fmt: skip
            out = cls(**arrays, duration=float(data["duration"]),
                      deviation=float(data.get("deviation", 0.0)),
                      path=str(data.get("path", "spline")))  # fmt: skip
        except (KeyError, TypeError, ValueError) as exc:
            raise KinoptError(f"trajectory {str(path)!r} needs times, positions, velocities, "
                              f"accelerations and duration; {exc!r}") from None  # fmt: skip
        shape = out.positions.shape
        if (out.positions.ndim != 2 or shape[0] != out.times.shape[0]
                or out.velocities.shape != shape or out.accelerations.shape != shape):  # fmt: skip
            raise KinoptError(f"trajectory {str(path)!r}: positions, velocities and "
                              "accelerations must be (K, n), K the number of times")  # fmt: skip
        return out


def time_parameterize(waypoints: Any, max_velocity: Any, max_acceleration: Any, *,
                      path: str = "spline", grid: int | None = None, dt: float = DT,
                      ) -> Trajectory:  # fmt: skip
    """The time-optimal trajectory along the waypoints, at rest at both ends (module text).

    Args:
        waypoints: (m + 1, n) configurations [rad or m], m >= 1 (a plan's ``waypoints``).
        max_velocity, max_acceleration: per joint (n,), or one for all, > 0 [per s, per s²].
        path: "spline" or "linear" (module text).
        grid: gridpoints of the parameterization; None: 20 per segment, at least 100.
        dt: the sampling step of the result [s].

    Returns:
        A :class:`Trajectory` sampled every ``dt`` (and at its end).
    """
    w = np.asarray(waypoints, dtype=np.float64)
    if w.ndim != 2 or w.shape[0] < 2 or w.shape[1] < 1 or not np.isfinite(w).all():
        raise KinoptError(f"waypoints must be a finite (m + 1, n) array with m >= 1; got "
                          f"shape {w.shape}")  # fmt: skip
    n = w.shape[1]
    v = _limit(max_velocity, n, "max_velocity")
    a = _limit(max_acceleration, n, "max_acceleration")
    if path not in ("spline", "linear"):
        raise KinoptError(f"path must be 'spline' or 'linear', got {path!r}")
    dt = as_positive_float(dt, "dt")
    step = np.linalg.norm(np.diff(w, axis=0), axis=1)
    keep = np.concatenate([[True], step > 1e-12])  # repeated waypoints add nothing
    w, step = w[keep], step[keep[1:]]
    if w.shape[0] < 2:  # no motion: at rest
        z = np.zeros((1, n))
        return Trajectory(np.zeros(1), w[:1].copy(), z, z.copy(), 0.0, 0.0, path)
    knots = np.concatenate([[0.0], np.cumsum(step)])
    segments = w.shape[0] - 1
    count = (max(GRID_MIN, GRID_PER_SEGMENT * segments) if grid is None
             else as_int(grid, "grid", minimum=2))  # fmt: skip
    if path == "spline":
        spline = CubicSpline(knots, w, bc_type="natural")
        pieces = [(spline, knots[0], knots[-1], count)]
    else:  # each segment on its own, rest to rest
        pieces = []
        for k in range(segments):
            line = CubicSpline(knots[k : k + 2], w[k : k + 2], bc_type="not-a-knot")
            pieces.append((line, knots[k], knots[k + 1], max(2, count // segments)))
    times_l: list[FloatArray] = []
    pos_l: list[FloatArray] = []
    vel_l: list[FloatArray] = []
    acc_l: list[FloatArray] = []
    offset = 0.0
    for curve, s0, s1, m in pieces:
        s = np.linspace(s0, s1, m + 1)
        d1, d2 = curve(s, 1), curve(s, 2)
        x, u, ok = _topp(np.diff(s), d1, d2, v, a)
        if not ok:
            raise KinoptError("no parameterization meets the limits along this path (the "
                              "controllable set is empty at its start)")  # fmt: skip
        t = np.concatenate([[0.0], np.cumsum(2.0 * np.diff(s) / np.maximum(
            np.sqrt(x[:-1]) + np.sqrt(x[1:]), 1e-300))])  # fmt: skip
        ts = np.append(np.arange(0.0, t[-1], dt), t[-1])
        i = np.clip(np.searchsorted(t, ts, side="right") - 1, 0, m - 1)
        tau = ts - t[i]
        sd0 = np.sqrt(x[i])
        sq = np.minimum(s[i] + sd0 * tau + 0.5 * u[i] * tau**2, s1)
        sdot = np.sqrt(np.maximum(x[i] + 2.0 * u[i] * (sq - s[i]), 0.0))
        q1, q2 = curve(sq, 1), curve(sq, 2)
        first = 1 if times_l else 0  # (a piece starts where the last one ended)
        times_l.append(ts[first:] + offset)
        pos_l.append(curve(sq)[first:])
        vel_l.append((q1 * sdot[:, None])[first:])
        acc_l.append((q1 * u[i][:, None] + q2 * (sdot**2)[:, None])[first:])
        offset += t[-1]
    times = np.concatenate(times_l)
    positions = np.vstack(pos_l)
    deviation = 0.0
    if path == "spline":
        deviation = _deviation(pieces[0][0], knots, w)
    return Trajectory(times, positions, np.vstack(vel_l), np.vstack(acc_l), float(offset),
                      deviation, path)  # fmt: skip


def _limit(value: Any, n: int, name: str) -> FloatArray:
    """A limit per joint (n,) from one number (or a one-element list) or n of them."""
    try:
        arr = np.asarray(value, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError):
        arr = np.full(1, np.nan)
    if arr.shape == (1,):
        arr = np.full(n, arr[0])
    if arr.shape != (n,) or not (np.isfinite(arr).all() and (arr > 0).all()):
        raise KinoptError(f"{name} must be one positive number or {n} of them (one per "
                          f"joint); got {value!r}")  # fmt: skip
    return arr


def _deviation(curve: Any, knots: FloatArray, w: FloatArray, per: int = 50) -> float:
    """The farthest [rad or m] the curve's piece between waypoints k and k + 1 leaves the
    segment w_k -> w_{k+1}, over ``per`` points of each piece (at least the distance from
    the polyline through w)."""
    u = np.linspace(0.0, 1.0, per + 1)[1:-1]
    step = np.diff(knots)
    points = curve(knots[:-1, None] + u[None, :] * step[:, None])  # (m, per - 1, n)
    edge = np.diff(w, axis=0)[:, None, :]
    rel = points - w[:-1, None, :]
    t = np.clip((rel * edge).sum(axis=2) / np.maximum((edge * edge).sum(axis=2), 1e-300),
                0.0, 1.0)  # fmt: skip
    return float(np.sqrt(((rel - t[..., None] * edge) ** 2).sum(axis=2).max(initial=0.0)))


@kernel
def x_range(rows: FloatArray, rhs: FloatArray) -> tuple[float, float, bool]:
    r"""The range [lo, hi] of x over the polygon {(x, u): rows · (x, u) <= rhs}, exactly,
    by Fourier-Motzkin elimination of u: a row with no u bounds x alone; each row bounding
    u from above (b_p > 0) with each bounding it from below (b_r < 0) gives
    :math:`(a_p / b_p - a_r / b_r)\, x \le c_p / b_p - c_r / b_r` (the two bounds on u
    meet), O(m^2) in all; (nan, nan, False) if it is empty (beyond a 1e-9 relative
    tolerance, within which the two ends are taken equal)."""
    lo, hi = -np.inf, np.inf
    m = rows.shape[0]
    for p in range(m):
        ap, bp, cp = rows[p, 0], rows[p, 1], rhs[p]
        if abs(bp) <= 1e-14:
            lo, hi = _bound(ap, cp, lo, hi)
            if lo != lo:
                return np.nan, np.nan, False
            continue
        if bp < 0.0:
            continue
        for r in range(m):
            br = rows[r, 1]
            if br >= -1e-14:
                continue
            lo, hi = _bound(ap / bp - rows[r, 0] / br, cp / bp - rhs[r] / br, lo, hi)
            if lo != lo:
                return np.nan, np.nan, False
    if lo > hi:
        if lo - hi > 1e-9 * (1.0 + abs(hi)):
            return np.nan, np.nan, False
        lo = hi
    return lo, hi, True


@kernel(inline="always")
def _bound(alpha: float, beta: float, lo: float, hi: float) -> tuple[float, float]:
    """[lo, hi] cut by alpha x <= beta (nan, nan where alpha = 0 and beta < 0: empty)."""
    if alpha > 1e-14:
        return lo, min(hi, beta / alpha)
    if alpha < -1e-14:
        return max(lo, beta / alpha), hi
    if beta < -1e-9 * (1.0 + abs(beta)):
        return np.nan, np.nan
    return lo, hi


@kernel
def _topp(delta: FloatArray, d1: FloatArray, d2: FloatArray, vmax: FloatArray,
          amax: FloatArray) -> tuple[FloatArray, FloatArray, bool]:  # fmt: skip
    """TOPP-RA's passes (module text): x (N + 1,) squared path speeds at the gridpoints and
    u (N,) path accelerations; False if no start at rest is controllable."""
    big = 1e12
    steps = delta.shape[0]
    n = d1.shape[1]
    xcap = np.empty(steps + 1)
    for i in range(steps + 1):
        cap = big
        for j in range(n):
            if abs(d1[i, j]) > 1e-12:
                cap = min(cap, (vmax[j] / abs(d1[i, j])) ** 2)
        xcap[i] = cap
    lo = np.zeros(steps + 1)
    hi = np.zeros(steps + 1)  # K_N = {0}: at rest at the end
    rows = np.empty((4 * n + 4, 2))
    rhs = np.empty(4 * n + 4)
    for i in range(steps - 1, -1, -1):
        for j in range(n):  # -a <= q' u + q'' x <= a at s_i, and at s_{i+1} with the same u
            c1, c2 = d1[i + 1, j] + 2.0 * delta[i] * d2[i + 1, j], d2[i + 1, j]
            rows[4 * j, 0], rows[4 * j, 1], rhs[4 * j] = d2[i, j], d1[i, j], amax[j]
            rows[4 * j + 1, 0], rows[4 * j + 1, 1], rhs[4 * j + 1] = -d2[i, j], -d1[i, j], amax[j]
            rows[4 * j + 2, 0], rows[4 * j + 2, 1], rhs[4 * j + 2] = c2, c1, amax[j]
            rows[4 * j + 3, 0], rows[4 * j + 3, 1], rhs[4 * j + 3] = -c2, -c1, amax[j]
        k = 4 * n  # 0 <= x <= cap; lo_{i+1} <= x + 2 delta u <= hi_{i+1}
        rows[k, 0], rows[k, 1], rhs[k] = -1.0, 0.0, 0.0
        rows[k + 1, 0], rows[k + 1, 1], rhs[k + 1] = 1.0, 0.0, xcap[i]
        rows[k + 2, 0], rows[k + 2, 1], rhs[k + 2] = 1.0, 2.0 * delta[i], hi[i + 1]
        rows[k + 3, 0], rows[k + 3, 1], rhs[k + 3] = -1.0, -2.0 * delta[i], -lo[i + 1]
        bottom, top, ok = x_range(rows, rhs)
        if not ok:
            return np.zeros(steps + 1), np.zeros(steps), False
        lo[i], hi[i] = max(bottom, 0.0), max(top, 0.0)
    x = np.zeros(steps + 1)
    u = np.zeros(steps)
    if lo[0] > 1e-12:
        return x, u, False
    for i in range(steps):  # the largest u that keeps x_{i+1} controllable
        xi = x[i]
        umin = (lo[i + 1] - xi) / (2.0 * delta[i])
        umax = (hi[i + 1] - xi) / (2.0 * delta[i])
        for j in range(n):
            c_next = d1[i + 1, j] + 2.0 * delta[i] * d2[i + 1, j]
            for c, r in ((d1[i, j], d2[i, j] * xi), (c_next, d2[i + 1, j] * xi)):
                if abs(c) > 1e-12:
                    ua, ub = (-amax[j] - r) / c, (amax[j] - r) / c
                    umin = max(umin, min(ua, ub))
                    umax = min(umax, max(ua, ub))
        ui = umax if umax >= umin else umin  # (round-off at a set's edge)
        u[i] = ui
        x[i + 1] = min(max(xi + 2.0 * delta[i] * ui, lo[i + 1]), hi[i + 1])
        u[i] = (x[i + 1] - xi) / (2.0 * delta[i])
    return x, u, True
