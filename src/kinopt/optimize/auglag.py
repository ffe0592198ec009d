r"""Augmented Lagrangian for equality constraints c(x) = 0 (Nocedal & Wright, Alg. 17.4).

The outer loop (:func:`~kinopt.optimize.outer.outer_loop`) minimizes

.. math:: L_A(x; \lambda, \mu) = f(x) + \lambda^T c(x) + \frac{\mu}{2} \|c(x)\|^2

and then updates the multipliers, :math:`\lambda \leftarrow \lambda + \mu c(x)` (N&W eq. 17.39).
Because :math:`\lambda \to \lambda^*`, the constraint is met with a *bounded* :math:`\mu`:
:math:`\mu` grows by ``factor`` only when the violation did not fall below ``eta`` times the
previous one, and never beyond ``mu_max``. The inner problems stay well conditioned, which
is what the quadratic penalty cannot offer.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kinopt._validate import FloatArray
from kinopt.errors import KinoptError

__all__ = ["AugLagOptions", "AugLagRule"]


@dataclass(frozen=True, kw_only=True)
class AugLagOptions:
    """Options of the augmented Lagrangian.

    Attributes:
        mu0: first penalty weight, > 0.
        factor: mu <- factor * mu when the violation did not drop enough, > 1.
        eta: required decrease of the violation per outer iteration, in (0, 1).
        mu_max: cap on mu (> mu0).
    """

    mu0: float = 10.0
    factor: float = 10.0
    eta: float = 0.25
    mu_max: float = 1e8

    def __post_init__(self) -> None:
        if not (self.mu0 > 0.0 and np.isfinite(self.mu0)):
            raise KinoptError(f"mu0 must be a finite number > 0, got {self.mu0!r}")
        if not (self.factor > 1.0 and np.isfinite(self.factor)):
            raise KinoptError(f"auglag factor must be a finite number > 1, got {self.factor!r}")
        if not (0.0 < self.eta < 1.0):
            raise KinoptError(f"eta must be in (0, 1), got {self.eta!r}")
        if not (self.mu_max > self.mu0):
            raise KinoptError(f"mu_max must be > mu0, got {self.mu_max!r}")


class AugLagRule:
    """Equality rule of the augmented Lagrangian: first-order multiplier updates."""

    name = "auglag"

    def __init__(self, options: AugLagOptions, m: int) -> None:
        self.options = options
        self.mu = options.mu0
        self.lam = np.zeros(m)
        self._last = np.inf

    @property
    def exhausted(self) -> bool:
        """Never: the multiplier updates go on with mu capped."""
        return False

    def multipliers(self, c: FloatArray) -> FloatArray:
        """Current estimate lambda + mu c."""
        return self.lam + self.mu * c

    def update(self, c: FloatArray) -> None:
        """lambda <- lambda + mu c; grow mu if ||c|| did not fall below eta times its last value."""
        self.lam = self.lam + self.mu * c
        norm = float(np.linalg.norm(c))
        if norm > self.options.eta * self._last:
            self.mu = min(self.options.factor * self.mu, self.options.mu_max)
        self._last = norm
