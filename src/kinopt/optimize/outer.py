"""The outer loop shared by the constrained methods: penalty or augmented Lagrangian for
equalities, optionally with a log barrier for inequalities, around any inner solver.

Each outer iteration k solves the inner problem for the current (mu_k, lambda_k, beta_k),
warm-started from the last solution, measures the violation ||c(x_k)||, and lets the rules
update their weights: the equality rule every time, the barrier only once the violation is
down to beta_k (so each barrier subproblem is solved before beta shrinks). It ends when the
violation is <= tol and the barrier (if any) is done.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from kinopt._validate import FloatArray
from kinopt.optimize.barrier import BarrierRule
from kinopt.optimize.result import OptimizeResult
from kinopt.status import Status

__all__ = ["ConstrainedResult", "EqualityRule", "OuterHistory", "outer_loop"]


class EqualityRule(Protocol):
    """How mu and lambda evolve (PenaltyRule, AugLagRule)."""

    name: str
    mu: float
    lam: FloatArray

    @property
    def exhausted(self) -> bool: ...

    def multipliers(self, c: FloatArray) -> FloatArray: ...

    def update(self, c: FloatArray) -> None: ...


@dataclass(frozen=True)
class OuterHistory:
    """One row per outer iteration: the weights used and what the inner solve reached.

    Attributes:
        mu, beta: (k,) penalty and barrier weights (beta 0 without a barrier).
        violation: (k,) ||c(x)|| after the inner solve; objective: (k,) f(x) there.
        inner_nit: (k,) inner iterations; inner_status: the inner solver's statuses.
        x: (k, n) the inner solutions.
    """

    mu: FloatArray
    beta: FloatArray
    violation: FloatArray
    objective: FloatArray
    inner_nit: np.ndarray
    inner_status: tuple[Status, ...]
    x: FloatArray

    def __len__(self) -> int:
        return int(self.mu.shape[0])


@dataclass(frozen=True)
class ConstrainedResult:
    """Outcome of :func:`outer_loop`.

    Attributes:
        x: (n,) final point; violation: ||c(x)||; multipliers: (m,) estimate of lambda*.
        status: CONVERGED, INFEASIBLE (the rule ran out of mu) or MAX_ITER.
        nit: outer iterations; inner_nit, nfev: totals over the inner solves.
        history: per outer iteration.
    """

    x: FloatArray
    violation: float
    multipliers: FloatArray
    status: Status
    nit: int
    inner_nit: int
    nfev: int
    history: OuterHistory


InnerSolve = Callable[[FloatArray, float, FloatArray, float], OptimizeResult]


def outer_loop(
    inner: InnerSolve,
    constraint: Callable[[FloatArray], FloatArray],
    objective: Callable[[FloatArray], float],
    x0: FloatArray,
    *,
    rule: EqualityRule,
    barrier: BarrierRule | None,
    tol: float,
    max_outer: int,
) -> ConstrainedResult:
    """Run the outer iterations; ``inner(x0, mu, lam, beta)`` minimizes the merit function."""
    x = x0
    rows: list[tuple[float, float, float, float, int]] = []
    statuses: list[Status] = []
    xs: list[FloatArray] = []
    inner_nit = nfev = 0
    status = Status.MAX_ITER
    c = constraint(x)
    for _ in range(max_outer):
        beta = barrier.beta if barrier is not None else 0.0
        res = inner(x, rule.mu, rule.lam, beta)
        x = res.x
        inner_nit += res.nit
        nfev += res.nfev
        c = constraint(x)
        violation = float(np.linalg.norm(c))
        rows.append((rule.mu, beta, violation, objective(x), res.nit))
        statuses.append(res.status)
        xs.append(x.copy())
        if violation <= tol and (barrier is None or barrier.done):
            status = Status.CONVERGED
            break
        if rule.exhausted:
            status = Status.INFEASIBLE
            break
        rule.update(c)
        # Shrink the barrier only once the equality is met to the current barrier level:
        # leaving the barrier subproblem unsolved pins iterates to the limits.
        if barrier is not None and violation <= max(tol, barrier.beta):
            barrier.update()
    table = np.array(rows, dtype=float).reshape(-1, 5)
    history = OuterHistory(
        table[:, 0],
        table[:, 1],
        table[:, 2],
        table[:, 3],
        table[:, 4].astype(np.int64),
        tuple(statuses),
        np.array(xs).reshape(len(xs), -1),
    )
    return ConstrainedResult(
        x,
        float(np.linalg.norm(c)),
        rule.multipliers(c),
        status,
        len(rows),
        inner_nit,
        nfev,
        history,
    )
