"""The result family: every solve in kinopt returns a result of one shape.

Every result has ``status`` (a :class:`~kinopt.Status`), ``success`` (the status is
CONVERGED), ``message`` (how the solve ended, in words a user can act on), ``nit``
(iterations of the method), ``time`` (wall-clock seconds of the call [s]) and ``to_dict()``
(a JSON-ready view); where iterations exist, ``history`` is one :class:`History`. Results are
frozen: a solve's evidence is not edited after the fact. Bad input never becomes a status: it
raises :class:`~kinopt.KinoptError`.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from enum import Enum
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

import numpy as np

from kinopt._validate import FloatArray
from kinopt.status import Status

__all__ = ["History", "PoseResult", "Result", "closest_dict", "json_ready"]


def json_ready(value: Any) -> Any:
    """``value`` as JSON-ready Python: arrays and tuples as lists, a Status by name, a
    non-finite float as None, a dataclass (a History) as a dictionary of its fields."""
    if isinstance(value, Enum):
        return str(value)
    if isinstance(value, np.ndarray):
        return json_ready(value.tolist())
    if isinstance(value, np.generic):
        return json_ready(value.item())
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {str(k): json_ready(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [json_ready(v) for v in value]
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: json_ready(getattr(value, f.name)) for f in dataclasses.fields(value)}
    return value


def closest_dict(closest: tuple[str, float] | None) -> dict[str, Any] | None:
    """A result's ``closest`` (the closest link or pair "a|b", its distance [m]) as the
    dictionary ``{"name": ..., "distance": ...}`` of every ``to_dict`` (None without one)."""
    return None if closest is None else {"name": closest[0], "distance": float(closest[1])}


class Result:
    """What every result shares: ``success`` from ``status``, and ``to_dict()``.

    A subclass has ``status``, ``message``, ``nit`` and ``time`` (fields of a frozen
    dataclass, or properties); ``to_dict`` lists the outcome first, then every
    field (arrays as lists). A subclass whose dictionary needs more (a derived figure) adds
    it to ``super().to_dict()``.
    """

    __slots__ = ()

    if TYPE_CHECKING:  # what a subclass provides, as a field or a property

        @property
        def status(self) -> Status: ...

        @property
        def message(self) -> str: ...

        @property
        def nit(self) -> int: ...

        @property
        def time(self) -> float: ...

    @property
    def success(self) -> bool:
        """True where the status is CONVERGED (the method's own test, re-checked)."""
        return self.status is Status.CONVERGED

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready view: status, success, message, nit, time, then every other field."""
        out: dict[str, Any] = {
            "status": str(self.status),
            "success": self.success,
            "message": self.message,
            "nit": self.nit,
            "time": self.time,
        }
        if dataclasses.is_dataclass(self):
            for f in dataclasses.fields(self):
                if f.name not in out:
                    out[f.name] = json_ready(getattr(self, f.name))
        return out


@runtime_checkable
class PoseResult(Protocol):
    """What a solve for poses returns, for one model or a whole robot's task stack alike
    (:class:`~kinopt.IKResult`, :class:`~kinopt.TaskResult`; what
    :meth:`kinopt.Tracker.step` returns): the :class:`Result` fields, the configuration and
    its errors, the starts run and, with collision avoidance, the closest pair."""

    @property
    def status(self) -> Status: ...

    @property
    def success(self) -> bool: ...

    @property
    def message(self) -> str: ...

    @property
    def nit(self) -> int: ...

    @property
    def time(self) -> float: ...

    @property
    def q(self) -> FloatArray: ...

    @property
    def position_error(self) -> float: ...

    @property
    def rotation_error(self) -> float: ...

    @property
    def attempts(self) -> int: ...

    @property
    def closest(self) -> tuple[str, float] | None: ...

    def to_dict(self) -> dict[str, Any]: ...


@dataclass(frozen=True)
class History:
    """Per-iteration record of a solve; row 0 is the start, row k the state after iteration k.

    One layout for every method (columns a method does not have are 0, or nan where no value
    exists):

    Attributes:
        f: (nit+1,) objective value (1/2 ||r||^2 for least squares; the energy of a motion).
        grad_norm: (nit+1,) stationarity: ||grad f|| without constraints, ||grad L|| of the
            Lagrangian for SQP and the interior point, the inner solve's ||grad|| at its end
            for an outer (penalty) loop.
        violation: (nit+1,) constraint violation ||c(x)|| (0 without constraints).
        complementarity: (nit+1,) the interior point's and SQP's complementarity residual;
            for an outer loop with a barrier, its weight beta (the complementarity
            s_i z_i the barrier aims at); 0 where none.
        step: (nit+1,) ||x_k - x_{k-1}||, the step taken in iteration k (0 in row 0).
        parameter: (nit+1,) the method's step control: the accepted step length alpha_k
            (BFGS, SQP, interior point), the damping lambda_k of the trial step
            (Levenberg-Marquardt), the penalty weight mu (an outer loop).
        flag: (nit+1,) bool: BFGS skipped its update (s'y not sufficiently positive); LM
            rejected the trial step (no decrease); an outer loop's inner solve did not
            converge. False elsewhere.
        x: (nit+1, n) the iterates x_k.
    """

    f: FloatArray
    grad_norm: FloatArray
    violation: FloatArray
    complementarity: FloatArray
    step: FloatArray
    parameter: FloatArray
    flag: np.ndarray
    x: FloatArray

    #: Leading scalar columns of a compiled kernel's history row; the iterate x follows.
    #: Unconstrained kernels write f, grad_norm, step, parameter, flag; the SQP and
    #: interior-point kernels f, stationarity, feasibility, complementarity, alpha.
    SCALARS = 5

    @classmethod
    def from_buffer(cls, buffer: FloatArray, nit: int) -> History:
        """The first nit+1 rows of an unconstrained kernel's buffer (BFGS, LM, the IK)."""
        rows = buffer[: nit + 1]
        zero = np.zeros(rows.shape[0])
        return cls(rows[:, 0], rows[:, 1], zero, zero, rows[:, 2], rows[:, 3],
                   rows[:, 4] != 0.0, rows[:, cls.SCALARS :])  # fmt: skip

    @classmethod
    def from_kkt_buffer(cls, buffer: FloatArray, nit: int) -> History:
        """The first nit+1 rows of an SQP or interior-point kernel's buffer."""
        rows = buffer[: nit + 1]
        x = rows[:, cls.SCALARS :]
        return cls(rows[:, 0], rows[:, 1], rows[:, 2], rows[:, 3], steps(x), rows[:, 4],
                   np.zeros(rows.shape[0], dtype=bool), x)  # fmt: skip

    def __len__(self) -> int:
        return int(self.f.shape[0])


def steps(x: FloatArray) -> FloatArray:
    """(k,) ||x_j - x_{j-1}|| of a (k, n) sequence of iterates (0 for the first)."""
    out = np.zeros(x.shape[0])
    if x.shape[0] > 1:
        out[1:] = np.linalg.norm(np.diff(x, axis=0), axis=1)
    return out
