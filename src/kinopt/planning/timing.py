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
        times: (K,) [s], from 0 to ``duration``.
        positions, velocities, accelerations: (K, n) [rad or m, per s, per s²].
        duration: [s].
        deviation: the farthest the path between two waypoints leaves the straight segment
            between them [rad or m] (0 for "linear").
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
        moments = spline_moments(knots, w)
        pieces = [(0, segments - 1, count)]
    else:  # each segment on its own, straight (no curvature), rest to rest
        moments = np.zeros_like(w)
        pieces = [(k, k, max(2, count // segments)) for k in range(segments)]
    parts: list[tuple[FloatArray, ...]] = []
    offset = 0.0
    for first, last, m in pieces:
        t, q, qd, qdd, ok = _timed_piece(knots, w, moments, first, last, m, v, a, dt)
        if not ok:
            raise KinoptError("no parameterization meets the limits along this path (the "
                              "controllable set is empty at its start)")  # fmt: skip
        skip = 1 if parts else 0  # (a piece starts where the last one ended)
        parts.append((t[skip:] + offset, q[skip:], qd[skip:], qdd[skip:]))
        offset += t[-1]
    deviation = spline_deviation(knots, w, moments) if path == "spline" else 0.0
    times, pos, vel, acc = (np.concatenate([part[i] for part in parts]) for i in range(4))
    return Trajectory(times, pos, vel, acc, float(offset), deviation, path)


@kernel
def spline_moments(knots: FloatArray, w: FloatArray) -> FloatArray:
    r"""The natural cubic spline through the waypoints w (m + 1, n) at the knots (m + 1,):
    its second derivatives M (m + 1, n) at the knots, M_0 = M_m = 0 and

    .. math:: h_{k-1} M_{k-1} + 2 (h_{k-1} + h_k) M_k + h_k M_{k+1}
        = 6 \Big(\frac{w_{k+1} - w_k}{h_k} - \frac{w_k - w_{k-1}}{h_{k-1}}\Big)

    (h_k the knot steps), solved by the Thomas algorithm (the system is diagonally
    dominant)."""
    m, n = w.shape[0] - 1, w.shape[1]
    out = np.zeros((m + 1, n))
    if m < 2:
        return out
    sup = np.empty(m)  # the super-diagonal after elimination
    rhs = np.empty((m, n))  # the right-hand sides after elimination
    for k in range(1, m):
        h0, h1 = knots[k] - knots[k - 1], knots[k + 1] - knots[k]
        pivot = 2.0 * (h0 + h1) - (h0 * sup[k - 1] if k > 1 else 0.0)
        sup[k] = h1 / pivot
        for j in range(n):
            b = 6.0 * ((w[k + 1, j] - w[k, j]) / h1 - (w[k, j] - w[k - 1, j]) / h0)
            rhs[k, j] = (b - (h0 * rhs[k - 1, j] if k > 1 else 0.0)) / pivot
    for k in range(m - 1, 0, -1):  # (out[m] = 0)
        for j in range(n):
            out[k, j] = rhs[k, j] - sup[k] * out[k + 1, j]
    return out


@kernel(inline="always")
def _spline_at(knots: FloatArray, w: FloatArray, moments: FloatArray, first: int, last: int,
               s: float, q: FloatArray, d1: FloatArray, d2: FloatArray) -> None:  # fmt: skip
    """The cubic with second derivatives ``moments`` at the knots (0: the straight segments)
    at path length s, on the piece of pieces first..last that holds s: q(s), q'(s), q''(s)
    into q, d1, d2 (n,)."""
    k = first
    while k < last and s > knots[k + 1]:
        k += 1
    h = knots[k + 1] - knots[k]
    b = (s - knots[k]) / h
    a = 1.0 - b
    for j in range(w.shape[1]):
        m0, m1 = moments[k, j], moments[k + 1, j]
        q[j] = a * w[k, j] + b * w[k + 1, j] + ((a**3 - a) * m0 + (b**3 - b) * m1) * h * h / 6.0
        d1[j] = (w[k + 1, j] - w[k, j]) / h + ((1.0 - 3.0 * a * a) * m0
                                               + (3.0 * b * b - 1.0) * m1) * h / 6.0  # fmt: skip
        d2[j] = a * m0 + b * m1


@kernel
def _timed_piece(
    knots: FloatArray, w: FloatArray, moments: FloatArray, first: int, last: int, count: int,
    vmax: FloatArray, amax: FloatArray, dt: float,
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, bool]:  # fmt: skip
    """The time-optimal motion at rest at both ends along pieces first..last of the curve
    (:func:`_spline_at`), on ``count`` grid intervals of equal length: times (K,) every dt
    and at the end, positions, velocities, accelerations (K, n); False if no start at rest
    is controllable."""
    n = w.shape[1]
    s0, s1 = knots[first], knots[last + 1]
    grid = np.empty(count + 1)
    d1 = np.empty((count + 1, n))
    d2 = np.empty((count + 1, n))
    q = np.empty(n)
    for i in range(count + 1):
        grid[i] = s1 if i == count else s0 + (s1 - s0) * i / count
        _spline_at(knots, w, moments, first, last, grid[i], q, d1[i], d2[i])
    delta = grid[1:] - grid[:-1]
    x, u, ok = _topp(delta, d1, d2, vmax, amax)
    if not ok:
        z = np.zeros((1, n))
        return np.zeros(1), z, z, z, False
    t = np.empty(count + 1)
    t[0] = 0.0
    for i in range(count):
        t[i + 1] = t[i] + 2.0 * delta[i] / max(np.sqrt(x[i]) + np.sqrt(x[i + 1]), 1e-300)
    samples = int(np.ceil(t[count] / dt)) if t[count] > 0.0 else 0
    if samples > 0 and (samples - 1) * dt >= t[count]:
        samples -= 1  # (the samples k dt < t_end, then t_end itself)
    times = np.empty(samples + 1)
    pos = np.empty((samples + 1, n))
    vel = np.empty((samples + 1, n))
    acc = np.empty((samples + 1, n))
    c1 = np.empty(n)
    c2 = np.empty(n)
    i = 0
    for r in range(samples + 1):
        tr = r * dt if r < samples else t[count]
        while i < count - 1 and t[i + 1] <= tr:
            i += 1
        tau = tr - t[i]
        sq = min(grid[i] + np.sqrt(x[i]) * tau + 0.5 * u[i] * tau * tau, s1)
        sdot = np.sqrt(max(x[i] + 2.0 * u[i] * (sq - grid[i]), 0.0))
        _spline_at(knots, w, moments, first, last, sq, pos[r], c1, c2)
        times[r] = tr
        for j in range(n):
            vel[r, j] = c1[j] * sdot
            acc[r, j] = c1[j] * u[i] + c2[j] * sdot * sdot
    return times, pos, vel, acc, True


@kernel
def spline_deviation(knots: FloatArray, w: FloatArray, moments: FloatArray,
                     per: int = 50) -> float:  # fmt: skip
    """The farthest [rad or m] the curve's piece between waypoints k and k + 1 leaves the
    segment w_k -> w_{k+1}, over ``per`` points of each piece (at least the distance from
    the polyline through w)."""
    m, n = w.shape[0] - 1, w.shape[1]
    q, d1, d2 = np.empty(n), np.empty(n), np.empty(n)
    worst = 0.0
    for k in range(m):
        ee = 0.0
        for j in range(n):
            ee += (w[k + 1, j] - w[k, j]) ** 2
        for p in range(1, per):
            _spline_at(knots, w, moments, k, k, knots[k] + (knots[k + 1] - knots[k]) * p / per,
                       q, d1, d2)  # fmt: skip
            dot = 0.0
            for j in range(n):
                dot += (q[j] - w[k, j]) * (w[k + 1, j] - w[k, j])
            t = min(max(dot / max(ee, 1e-300), 0.0), 1.0)
            sq = 0.0
            for j in range(n):
                sq += (q[j] - w[k, j] - t * (w[k + 1, j] - w[k, j])) ** 2
            worst = max(worst, sq)
    return float(np.sqrt(worst))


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


@kernel
def x_range(rows: FloatArray, rhs: FloatArray) -> tuple[float, float, bool]:
    r"""The range [lo, hi] of x over the polygon {(x, u): rows · (x, u) <= rhs}, exactly,
    by Fourier-Motzkin elimination of u: a row with no u bounds x alone; each row bounding
    u from above (b_p > 0) with each bounding it from below (b_r < 0) gives
    :math:`(a_p / b_p - a_r / b_r)\, x \le c_p / b_p - c_r / b_r` (the two bounds on u
    meet), O(m^2) in all; (nan, nan, False) if it is empty (beyond a 1e-9 relative
    tolerance, within which the two ends are taken equal)."""
    return _x_range(rows, rhs, np.empty((rows.shape[0], 4)))


@kernel(inline="always")
def _x_range(rows: FloatArray, rhs: FloatArray, work: FloatArray) -> tuple[float, float, bool]:
    """:func:`x_range` with a workspace (m, 4): the rows bounding u from above as
    (a_p / b_p, c_p / b_p) in its first two columns, those from below in the last two."""
    lo, hi = -np.inf, np.inf
    up = down = 0
    for p in range(rows.shape[0]):
        a, b, c = rows[p, 0], rows[p, 1], rhs[p]
        if abs(b) <= 1e-14:
            lo, hi = _bound(a, c, lo, hi)
            if lo != lo:
                return np.nan, np.nan, False
        elif b > 0.0:
            work[up, 0], work[up, 1] = a / b, c / b
            up += 1
        else:
            work[down, 2], work[down, 3] = a / b, c / b
            down += 1
    for p in range(up):
        for r in range(down):
            lo, hi = _bound(work[p, 0] - work[r, 2], work[p, 1] - work[r, 3], lo, hi)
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
    work = np.empty((4 * n + 4, 4))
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
        bottom, top, ok = _x_range(rows, rhs, work)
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
