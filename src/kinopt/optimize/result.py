"""The result type every optimizer in :mod:`kinopt.optimize` returns."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray
from kinopt.status import Status

__all__ = ["History", "OptimizeResult", "history_buffer", "record"]

#: Leading scalar columns of a history row: f, grad_norm, step, parameter, flag; x follows.
_SCALARS = 5


def history_buffer(max_iter: int, n: int) -> FloatArray:
    """Empty (max_iter + 1, 5 + n) buffer for a kernel's history (row k: after iteration k)."""
    return np.empty((max_iter + 1, _SCALARS + n))


@kernel
def record(
    history: FloatArray,
    k: int,
    f: float,
    grad_norm: float,
    step: float,
    parameter: float,
    flag: bool,
    x: FloatArray,
) -> None:
    """Write row k of a history buffer: the scalars, then the iterate x."""
    history[k, 0] = f
    history[k, 1] = grad_norm
    history[k, 2] = step
    history[k, 3] = parameter
    history[k, 4] = 1.0 if flag else 0.0
    for i in range(x.shape[0]):
        history[k, _SCALARS + i] = x[i]


@dataclass(frozen=True)
class History:
    """Per-iteration record; row 0 is the start, row k the state after iteration k.

    Attributes:
        f: (nit+1,) objective value.
        grad_norm: (nit+1,) Euclidean norm of the gradient.
        step: (nit+1,) norm of the step s_k = x_{k+1} - x_k taken in iteration k (0 in row 0).
        parameter: (nit+1,) the method's step control: the accepted step length alpha_k for
            BFGS, the damping lambda_k used for the trial step for Levenberg-Marquardt.
        flag: (nit+1,) bool: BFGS skipped its update (s'y not sufficiently positive);
            LM rejected the trial step (no decrease).
        x: (nit+1, n) the iterates x_k.
    """

    f: FloatArray
    grad_norm: FloatArray
    step: FloatArray
    parameter: FloatArray
    flag: np.ndarray
    x: FloatArray

    @classmethod
    def from_buffer(cls, buffer: FloatArray, nit: int) -> History:
        """Wrap the first nit+1 rows of a kernel's history buffer (no copy of the data)."""
        rows = buffer[: nit + 1]
        return cls(
            rows[:, 0], rows[:, 1], rows[:, 2], rows[:, 3], rows[:, 4] != 0.0, rows[:, _SCALARS:]
        )

    def __len__(self) -> int:
        return int(self.f.shape[0])


@dataclass(frozen=True)
class OptimizeResult:
    """Outcome of one unconstrained minimization.

    Attributes:
        x: (n,) final point.
        f: objective at ``x``.
        grad_norm: norm of the gradient at ``x``.
        status: why it stopped; ``message`` says it in words.
        nit: iterations performed; nfev: objective(+gradient) evaluations.
        history: per-iteration record, ``len(history) == nit + 1``.
    """

    x: FloatArray
    f: float
    grad_norm: float
    status: Status
    message: str
    nit: int
    nfev: int
    history: History

    @property
    def success(self) -> bool:
        """True if the method's own convergence test passed."""
        return self.status is Status.CONVERGED
