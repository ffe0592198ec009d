"""The outer loop shared by the constrained methods: penalty or augmented Lagrangian for
equalities, optionally with a log barrier for inequalities, around any inner solver.

Each outer iteration k solves the inner problem for the current (mu_k, lambda_k, beta_k),
warm-started from the last solution, measures the violation ||c(x_k)||, and lets the rules
update their weights: the equality rule every time, the barrier only once the violation is
down to beta_k (so each barrier subproblem is solved before beta shrinks). It ends when the
violation is <= tol and the barrier (if any) is done.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from kinopt._jit import solve_clock
from kinopt._validate import FloatArray
from kinopt.optimize.barrier import BarrierRule
from kinopt.optimize.result import OptimizeResult
from kinopt.result import History, Result, steps
from kinopt.status import Status

__all__ = ["ConstrainedResult", "EqualityRule", "outer_loop"]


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
class ConstrainedResult(Result):
    """Outcome of :func:`outer_loop`.

    Attributes:
        x: (n,) final point; violation: ||c(x)||; multipliers: (m,) estimate of lambda*.
        status: CONVERGED, INFEASIBLE (the rule ran out of mu) or MAX_ITER.
        nit: outer iterations; inner_nit, nfev: totals over the inner solves.
        time: seconds the loop spent solving [s] (loading or compiling kernels not counted).
        history: per outer iteration (:class:`~kinopt.result.History`: the objective as f,
            the inner solve's final gradient norm, the violation, the barrier weight beta as
            complementarity, the penalty weight mu as parameter, flag where the inner solve
            did not converge).
    """

    x: FloatArray
    violation: float
    multipliers: FloatArray
    status: Status
    nit: int
    inner_nit: int
    nfev: int
    time: float
    history: History

    @property
    def message(self) -> str:
        """How the loop ended, with the violation reached."""
        return (f"{self.status.description} after {self.nit} outer iterations (violation "
                f"{self.violation:.3g})")  # fmt: skip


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
    start = solve_clock()
    x = x0
    rows: list[tuple[float, float, float, float, float, bool]] = []
    xs: list[FloatArray] = []
    inner_nit = nfev = 0
    status = Status.MAX_ITER
    c = constraint(x)
    # row 0: the start, with the weights the first inner solve uses (no inner solve yet)
    rows.append((objective(x), math.nan, float(np.linalg.norm(c)),
                 barrier.beta if barrier is not None else 0.0, rule.mu, False))  # fmt: skip
    xs.append(np.array(x, dtype=float))
    for _ in range(max_outer):
        beta = barrier.beta if barrier is not None else 0.0
        res = inner(x, rule.mu, rule.lam, beta)
        x = res.x
        inner_nit += res.nit
        nfev += res.nfev
        c = constraint(x)
        violation = float(np.linalg.norm(c))
        rows.append((objective(x), res.grad_norm, violation, beta, rule.mu, not res.success))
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
    table = np.array(rows, dtype=float).reshape(-1, 6)
    xs_all = np.array(xs).reshape(len(xs), -1)
    f, grad_norm, violations, betas, mus, flags = table.T
    history = History(f, grad_norm, violations, betas, steps(xs_all), mus, flags != 0.0, xs_all)
    return ConstrainedResult(
        x,
        float(np.linalg.norm(c)),
        rule.multipliers(c),
        status,
        len(rows) - 1,
        inner_nit,
        nfev,
        solve_clock() - start,
        history,
    )
