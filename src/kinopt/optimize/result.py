"""The result every unconstrained optimizer in :mod:`kinopt.optimize` returns, and the
history buffer its kernels write."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray
from kinopt.result import History, Result
from kinopt.status import Status

__all__ = ["OptimizeResult", "history_buffer", "record"]

#: Leading scalar columns of a history row: f, grad_norm, step, parameter, flag; x follows.
_SCALARS = History.SCALARS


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
class OptimizeResult(Result):
    """Outcome of one unconstrained minimization.

    Attributes:
        x: (n,) final point.
        f: objective at ``x``.
        grad_norm: norm of the gradient at ``x``.
        status: why it stopped; ``message`` says it in words.
        nit: iterations performed; nfev: objective(+gradient) evaluations.
        time: seconds the call spent solving [s] (loading or compiling kernels not counted).
        history: per-iteration record, ``len(history) == nit + 1``.
    """

    x: FloatArray
    f: float
    grad_norm: float
    status: Status
    message: str
    nit: int
    nfev: int
    time: float
    history: History
