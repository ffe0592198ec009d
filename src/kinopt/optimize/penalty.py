r"""Quadratic penalty for equality constraints c(x) = 0 (Nocedal & Wright, Framework 17.1).

The outer loop (:func:`~kinopt.optimize.outer.outer_loop`) minimizes

.. math:: Q(x; \mu) = f(x) + \frac{\mu}{2} \|c(x)\|^2

for an increasing sequence :math:`\mu_{k+1} = \gamma \mu_k` (the seed: :math:`\gamma = 2`),
warm-starting each inner solve. The constraint is met only as :math:`\mu \to \infty`: the
violation of the minimizer of Q behaves like :math:`\|\lambda^*\| / \mu`, so a violation of
1e-10 needs :math:`\mu \approx 10^{10} \|\lambda^*\|` and the inner Hessians' condition grows
like :math:`\mu` — the ill-conditioning the seed warns of. The multiplier estimate is
:math:`\lambda \approx \mu c(x)` (N&W eq. 17.7), reported but never fed back.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kinopt._validate import FloatArray
from kinopt.errors import KinoptError

__all__ = ["PenaltyOptions", "PenaltyRule"]


@dataclass(frozen=True, kw_only=True)
class PenaltyOptions:
    """Options of the quadratic penalty.

    Attributes:
        mu0: first penalty weight, > 0.
        factor: mu <- factor * mu after each outer iteration, > 1 (the seed: 2).
        mu_max: largest weight tried (> mu0); beyond it the loop stops.
    """

    mu0: float = 1.0
    factor: float = 2.0
    mu_max: float = 1e16

    def __post_init__(self) -> None:
        if not (self.mu0 > 0.0 and np.isfinite(self.mu0)):
            raise KinoptError(f"mu0 must be a finite number > 0, got {self.mu0!r}")
        if not (self.factor > 1.0 and np.isfinite(self.factor)):
            raise KinoptError(f"penalty factor must be a finite number > 1, got {self.factor!r}")
        if not (self.mu_max > self.mu0):
            raise KinoptError(f"mu_max must be > mu0, got {self.mu_max!r}")


class PenaltyRule:
    """Equality rule of the quadratic penalty: lambda stays 0, mu grows geometrically."""

    name = "penalty"

    def __init__(self, options: PenaltyOptions, m: int) -> None:
        self.options = options
        self.mu = options.mu0
        self.lam = np.zeros(m)

    @property
    def exhausted(self) -> bool:
        """True when mu has reached mu_max."""
        return self.mu >= self.options.mu_max

    def multipliers(self, c: FloatArray) -> FloatArray:
        """Estimate lambda = mu c (N&W 17.7)."""
        return self.mu * c

    def update(self, c: FloatArray) -> None:
        """After an inner solve with violation c: mu <- factor * mu."""
        self.mu = min(self.options.factor * self.mu, self.options.mu_max)
