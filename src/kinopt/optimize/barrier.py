r"""Logarithmic barrier for box constraints lower <= v <= upper, and its schedule.

For values v (any vector the problem maps its variables to) the barrier term is

.. math:: B(v) = -\sum_j \big[\log(v_j - l_j) + \log(u_j - v_j)\big],
    \qquad \frac{\partial B}{\partial v_j} = -\frac{1}{v_j - l_j} + \frac{1}{u_j - v_j},

finite only strictly inside the box (infinite bounds contribute nothing). A problem adds
:math:`\beta B` to its objective and lets :class:`BarrierRule` drive
:math:`\beta \to 0`; :func:`box_step_limit` gives the largest step that stays inside, which
the line search uses as its cap so no iterate ever leaves the box.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray
from kinopt.errors import KinoptError

__all__ = ["BarrierOptions", "BarrierRule", "box_barrier", "box_step_limit"]


@kernel
def box_barrier(v: FloatArray, lower: FloatArray, upper: FloatArray, grad: FloatArray) -> float:
    """B(v) (inf outside the open box) and dB/dv into ``grad``; v, lower, upper: (k,)."""
    total = 0.0
    for j in range(v.shape[0]):
        grad[j] = 0.0
        if np.isfinite(lower[j]):
            gap = v[j] - lower[j]
            if not (gap > 0.0):
                return np.inf
            total -= np.log(gap)
            grad[j] -= 1.0 / gap
        if np.isfinite(upper[j]):
            gap = upper[j] - v[j]
            if not (gap > 0.0):
                return np.inf
            total -= np.log(gap)
            grad[j] += 1.0 / gap
    return total


@kernel
def box_step_limit(v: FloatArray, dv: FloatArray, lower: FloatArray, upper: FloatArray) -> float:
    """Largest alpha >= 0 with lower <= v + alpha dv <= upper (inf if no bound is met)."""
    alpha = np.inf
    for j in range(v.shape[0]):
        if dv[j] > 0.0 and np.isfinite(upper[j]):
            alpha = min(alpha, (upper[j] - v[j]) / dv[j])
        elif dv[j] < 0.0 and np.isfinite(lower[j]):
            alpha = min(alpha, (lower[j] - v[j]) / dv[j])
    return max(alpha, 0.0)


@dataclass(frozen=True, kw_only=True)
class BarrierOptions:
    """Schedule of the barrier weight beta.

    Attributes:
        beta0: first weight, > 0.
        factor: beta <- factor * beta after each outer iteration, in (0, 1).
        beta_min: the barrier is done once beta <= beta_min (> 0); the solution is then within
            about beta_min * (number of finite bounds) of the constrained optimum's objective.
    """

    beta0: float = 1e-2
    factor: float = 0.1
    beta_min: float = 1e-12

    def __post_init__(self) -> None:
        if not (self.beta0 > 0.0 and np.isfinite(self.beta0)):
            raise KinoptError(f"beta0 must be a finite number > 0, got {self.beta0!r}")
        if not (0.0 < self.factor < 1.0):
            raise KinoptError(f"barrier factor must be in (0, 1), got {self.factor!r}")
        if not (0.0 < self.beta_min <= self.beta0):
            raise KinoptError(f"beta_min must be in (0, beta0], got {self.beta_min!r}")


class BarrierRule:
    """beta_{k+1} = factor * beta_k, floored at beta_min; done when beta <= beta_min."""

    def __init__(self, options: BarrierOptions) -> None:
        self.options = options
        self.beta = options.beta0

    @property
    def done(self) -> bool:
        """True once beta has reached beta_min."""
        return self.beta <= self.options.beta_min * (1.0 + 1e-12)

    def update(self) -> None:
        """Shrink beta for the next outer iteration."""
        self.beta = max(self.options.factor * self.beta, self.options.beta_min)
