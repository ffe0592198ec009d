"""What an IK solve returns: :class:`IKResult` for one target, :class:`BatchResult` for many.

Both have a fixed schema whatever the outcome, use the same :class:`~kinopt.Status` codes, and
know how to show themselves (``message``, ``to_dict()``). An IKResult is made on every solve,
so it keeps the kernel's :class:`~kinopt.ik.driver.Outcome` as it came and computes its rich
parts (history, message, dictionary) only when asked.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from kinopt._validate import FloatArray
from kinopt.ik.driver import Outcome
from kinopt.result import History, Result, closest_dict, json_ready
from kinopt.status import CODE_CONVERGED, Status

__all__ = ["AnalyticResult", "BatchResult", "IKResult"]

# Status members by code: a tuple lookup costs far less than the Enum's own call.
_STATUS = tuple(sorted(Status, key=int))


class IKResult(Result):
    """Outcome of one IK solve; ``success`` is re-checked on the returned ``q``.

    Attributes:
        q: (n,) joint values [rad or m] of the best attempt.
        success: position_error <= tol, rotation_error <= rotation_tol and q within the limits.
        status: why it ended (:class:`~kinopt.Status`); ``message`` says it in words.
        position_error: ||p(q) - p_target|| [m], recomputed on q.
        rotation_error: geodesic angle between R(q) and the target rotation [rad], recomputed
            on q; 0 for planar arms and position-only targets (no orientation asked for).
        f: 1/2 ||r(q)||^2 of the solved residual; grad_norm: ||grad f(q)||.
        nit, nfev: iterations and evaluations of the returned attempt (its polish included).
        attempts: local solves run (1 + restarts used).
        method: "lm" or "bfgs".
        tol, rotation_tol: the success thresholds [m], [rad]; min_error: lower bound on any
            reachable position error [m] (planar arms; 0 where unknown).
        optimizer_status: how the optimizer itself stopped on the returned attempt.
        solutions: (k, n) distinct successful solutions sorted by distance to q0 (with
            ``all_solutions=True``; otherwise empty).
        closest: with collision avoidance, the closest link (to the scene) or link pair
            ``a|b`` and its distance [m] at q, re-checked with NumPy; None otherwise.
        time: seconds the solve took [s] (loading or compiling kernels not counted).
        history: per iteration of the returned attempt (:class:`~kinopt.result.History`).
    """

    __slots__ = ("_clearance", "_history", "_outcome", "_solutions", "_spec", "_status",
                 "_time")  # fmt: skip

    def __init__(
        self,
        outcome: Outcome,
        history: FloatArray | History,
        spec: tuple[str, float, float],
        time: float,
        solutions: FloatArray | None = None,
        status: Status | None = None,
        clearance: Callable[[FloatArray], dict[str, float]] | None = None,
    ) -> None:
        self._clearance = clearance  # q -> {link or "a|b": distance}, with a scene
        self._outcome = outcome
        self._history = history  # a kernel's raw buffer (read as History when asked), or one
        self._spec = spec  # (method, tol, rotation_tol)
        self._time = time
        self._solutions = solutions
        self._status = _STATUS[outcome.status_code] if status is None else status

    # --- the fields ------------------------------------------------------------------------
    @property
    def outcome(self) -> Outcome:
        """The driver's record of the returned attempt, as the kernel gave it."""
        return self._outcome

    @property
    def q(self) -> FloatArray:
        """(n,) joint values of the best attempt."""
        return self._outcome.q

    @property
    def status(self) -> Status:
        """Why the solve ended."""
        return self._status

    @property
    def success(self) -> bool:
        """True when the status is CONVERGED (re-checked errors within tol, q in the limits)."""
        return self._status is Status.CONVERGED

    @property
    def position_error(self) -> float:
        """||p(q) - p_target|| [m], recomputed on q."""
        return self._outcome.position_error

    @property
    def rotation_error(self) -> float:
        """Geodesic angle to the target rotation [rad] (0 without an orientation target)."""
        return self._outcome.rotation_error

    @property
    def f(self) -> float:
        """1/2 ||r(q)||^2 of the solved residual."""
        return self._outcome.f

    @property
    def grad_norm(self) -> float:
        """||J(q)' r(q)||."""
        return self._outcome.grad_norm

    @property
    def nit(self) -> int:
        """Iterations of the returned attempt (polish included)."""
        return self._outcome.nit

    @property
    def nfev(self) -> int:
        """Residual evaluations of the returned attempt."""
        return self._outcome.nfev

    @property
    def attempts(self) -> int:
        """Local solves run."""
        return self._outcome.attempts

    @property
    def method(self) -> str:
        """ "lm" or "bfgs"."""
        return self._spec[0]

    @property
    def tol(self) -> float:
        """Position threshold of success [m]."""
        return self._spec[1]

    @property
    def rotation_tol(self) -> float:
        """Rotation threshold of success [rad]."""
        return self._spec[2]

    @property
    def min_error(self) -> float:
        """Lower bound on any reachable position error [m] (0 where unknown)."""
        return self._outcome.min_error

    @property
    def optimizer_status(self) -> Status:
        """How the optimizer stopped on the returned attempt."""
        return _STATUS[self._outcome.optimizer_code]

    @property
    def solutions(self) -> FloatArray:
        """(k, n) distinct solutions (``all_solutions=True``), nearest to q0 first."""
        if self._solutions is None:
            return np.empty((0, self.q.shape[0]))
        return self._solutions

    @property
    def time(self) -> float:
        """Seconds the solve took [s] (loading or compiling kernels not counted)."""
        return self._time

    @property
    def history(self) -> History:
        """Per-iteration record of the returned attempt (:class:`~kinopt.result.History`)."""
        h = self._history
        return h if isinstance(h, History) else History.from_buffer(h, self.nit)

    @property
    def closest(self) -> tuple[str, float] | None:
        """(closest link or pair "a|b", its distance [m]) at q, with collision avoidance."""
        if self._clearance is None:
            return None
        d = self._clearance(self.q)
        name = min(d, key=d.__getitem__)
        return name, d[name]

    def with_status(self, status: Status) -> IKResult:
        """The same result with another status (e.g. TARGET_LOST from a tracker)."""
        return IKResult(self._outcome, self._history, self._spec, self._time, self._solutions,
                        status, self._clearance)  # fmt: skip

    # --- how it shows itself ---------------------------------------------------------------
    @property
    def message(self) -> str:
        """What happened, in words a user can act on."""
        err = self.position_error
        status = self._status
        if status is Status.CONVERGED:
            return f"reached the target: position error {err:.3g} m <= tol {self.tol:g} m" + (
                f", rotation error {self.rotation_error:.3g} rad" if self.rotation_error else ""
            )
        if status is Status.IN_COLLISION:
            name, dist = self.closest or ("?", float("nan"))
            return (
                f"no collision-free solution found in {self.attempts} attempt(s): the best "
                f"(position error {err:.3g} m) has {name} at {dist:.4g} m, closer than the "
                "margin; move the target or the obstacles, or allow more restarts"
            )
        if status is Status.TIME_BUDGET:
            met = err <= self.tol and self.rotation_error <= self.rotation_tol
            lacks = [] if met else [f"position error {err:.3g} m, rotation error "
                                    f"{self.rotation_error:.3g} rad (tol {self.tol:g} m, "
                                    f"{self.rotation_tol:g} rad)"]  # fmt: skip
            if self.closest is not None:
                name, dist = self.closest
                lacks.append(f"clearance: {name} at {dist:.4g} m")
            return (
                f"the time budget ran out after {self.attempts} attempt(s), before the "
                "restarts were spent, with no success yet: the best has "
                + ("; ".join(lacks) if lacks else "no fault found on re-check")
                + "; a larger time_budget (or restarts with time_budget=None) may find one"
            )
        if status is Status.MOTION_IN_COLLISION:
            return (
                f"solved (error {err:.3g} m, collision-free), but the straight joint motion "
                "from the tracker's configuration to it is not proven collision-free: the "
                "tracker keeps its configuration"
            )
        if status is Status.TARGET_LOST:
            return (
                f"solved (error {err:.3g} m) but only by a jump larger than the tracker's "
                "max_step: the target is lost; the tracker keeps its configuration"
            )
        if status is Status.LIMITS_VIOLATED:
            return (
                f"best of {self.attempts} attempt(s) ends outside the joint limits (error "
                f"{err:.3g} m); use method='lm', which keeps every iterate inside the limits"
            )
        if status is Status.UNREACHABLE:
            closest = err <= self.min_error + self.tol
            return (
                f"target lies {self.min_error:.6g} m outside the workspace; returned "
                + ("the closest reachable configuration" if closest else "the closest one found")
                + f" (error {err:.6g} m)"
            )
        return (
            f"no attempt of {self.attempts} reached the target: best position error {err:.3g} m, "
            f"rotation error {self.rotation_error:.3g} rad (tol {self.tol:g} m, "
            f"{self.rotation_tol:g} rad; optimizer: {self.optimizer_status.description}); the "
            "target may be unreachable within the joint limits, or a larger budget (time_budget, "
            "restarts) may find it"
        )

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready view (history included)."""
        h = self.history
        return {
            "success": self.success,
            "status": str(self._status),
            "message": self.message,
            "q": self.q.tolist(),
            "position_error": self.position_error,
            "rotation_error": self.rotation_error,
            "f": self.f,
            "grad_norm": self.grad_norm,
            "nit": self.nit,
            "time": self.time,
            "nfev": self.nfev,
            "attempts": self.attempts,
            "method": self.method,
            **({} if (c := self.closest) is None else {"closest": closest_dict(c)}),
            **({"solutions": sols.tolist()} if (sols := self.solutions).size else {}),
            "history": json_ready(h),
        }

    def __repr__(self) -> str:
        return (
            f"IKResult(status={self._status.name}, position_error={self.position_error:.3g}, "
            f"rotation_error={self.rotation_error:.3g}, nit={self.nit}, "
            f"attempts={self.attempts}, q={np.array2string(self.q, precision=4)})"
        )


class AnalyticResult(IKResult):
    """The IKResult of an analytic solve that found solutions (IKSolver's hot path), made
    without ``__init__``: the kernel's output array as it came (the solutions, then its
    RAW row: count, cost, position error, rotation error, status) and the count, with the
    solver's spec and (empty) history. What a caller reads after every solve (``q``, the
    first row; ``solutions``, the first ``count`` rows; ``success``; the errors) comes
    straight from those; the base class's other parts (its
    :class:`~kinopt.ik.driver.Outcome`: iterations, attempts, the message, ``to_dict``)
    are made the first time one is asked for. An object, two array views and an Outcome
    fewer a solve: about 0.5 us of the few microseconds it takes."""

    __slots__ = ("_count", "_out")
    _out: FloatArray
    _count: int

    @property
    def q(self) -> FloatArray:
        """(n,) the solution nearest q0."""
        return self._out[0]

    @property
    def solutions(self) -> FloatArray:
        """(k, n) every solution in the limits, nearest q0 first."""
        return self._out[: self._count]

    @property
    def status(self) -> Status:
        """CONVERGED (this result is made only for a solve that found solutions)."""
        return Status.CONVERGED

    @property
    def success(self) -> bool:
        """True."""
        return True

    @property
    def f(self) -> float:
        """1/2 ||r(q)||^2 at q."""
        return float(self._out[-1, 1])

    @property
    def position_error(self) -> float:
        """||p(q) - p_target|| [m], checked by FK in the kernel."""
        return float(self._out[-1, 2])

    @property
    def rotation_error(self) -> float:
        """Geodesic angle to the target rotation [rad], checked by FK in the kernel."""
        return float(self._out[-1, 3])

    def __getattr__(self, name: str) -> Any:
        """The base class's parts, made on the first access to one of them (Python calls
        this only for an attribute not set)."""
        if name not in ("_outcome", "_solutions", "_status", "_clearance"):
            raise AttributeError(name)
        sols = self._out[: self._count]
        self._outcome = Outcome(
            q=sols[0], f=self.f, grad_norm=0.0, position_error=self.position_error,
            rotation_error=self.rotation_error, nit=0, nfev=1, attempts=1, optimizer_code=0,
            status_code=CODE_CONVERGED, min_error=0.0,
        )
        self._solutions, self._status, self._clearance = sols, Status.CONVERGED, None
        return getattr(self, name)


@dataclass(frozen=True)
class BatchResult:
    """Per-target outcomes of a batch solve, as arrays (row i: target i).

    Attributes:
        q: (N, n) joint values; success: (N,) bool (re-checked as for one solve).
        status: (N,) int8 :class:`~kinopt.Status` codes (compare with ``Status.CONVERGED``;
            ``statuses`` gives the members).
        position_error: (N,) [m]; rotation_error: (N,) [rad] (0 for position-only/planar).
        nit: (N,) iterations of the returned attempt; attempts: (N,) solves run per target.
        time: seconds the batch spent solving [s] (loading or compiling kernels not
            counted; for joined parts, the sum of theirs).
    """

    q: FloatArray
    success: np.ndarray
    status: np.ndarray
    position_error: FloatArray
    rotation_error: FloatArray
    nit: np.ndarray
    attempts: np.ndarray
    time: float

    #: The per-target arrays (every field but ``time``).
    ARRAYS = ("q", "success", "status", "position_error", "rotation_error", "nit", "attempts")

    def __len__(self) -> int:
        return int(self.success.shape[0])

    @property
    def success_rate(self) -> float:
        """Fraction of targets solved."""
        return float(self.success.mean()) if len(self) else 0.0

    @property
    def statuses(self) -> list[Status]:
        """The status of each row as a :class:`~kinopt.Status` member."""
        return [Status(int(c)) for c in self.status]

    @property
    def message(self) -> str:
        """How the batch ended: the share solved and the statuses of the rest."""
        counts = {str(Status(int(c))): int(k)
                  for c, k in zip(*np.unique(self.status, return_counts=True), strict=True)}
        return (f"{int(self.success.sum())} of {len(self)} targets solved in {self.time:.3g} s ("
                + ", ".join(f"{k} {v}" for k, v in counts.items()) + ")")  # fmt: skip

    def as_dict(self) -> dict[str, np.ndarray]:
        """The arrays by name (for ``np.savez`` or a table)."""
        return {k: getattr(self, k) for k in self.ARRAYS}

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready view: a summary and the arrays as lists (statuses by name)."""
        out: dict[str, Any] = {
            "targets": len(self),
            "success_rate": self.success_rate,
            "status_counts": {
                str(Status(int(c))): int(k)
                for c, k in zip(*np.unique(self.status, return_counts=True), strict=True)
            },
            "message": self.message,
            "time": self.time,
        }
        for k in self.ARRAYS:
            out[k] = getattr(self, k).tolist()
        out["status"] = [str(s) for s in self.statuses]
        return out

    @classmethod
    def concatenate(cls, parts: list[BatchResult]) -> BatchResult:
        """Join results of consecutive chunks, in order."""
        arrays = {k: np.concatenate([getattr(p, k) for p in parts]) for k in cls.ARRAYS}
        return cls(**arrays, time=sum(p.time for p in parts))
