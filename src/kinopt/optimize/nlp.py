r"""The constrained problem form shared by :mod:`~kinopt.optimize.sqp` and
:mod:`~kinopt.optimize.ipm`:

.. math:: \min_x f(x) \quad\text{s.t.}\quad c_E(x) = 0, \quad c_I(x) \ge 0,
    \quad l \le x \le u,

given as one compiled callback that evaluates everything at a point,

``evaluate(x, lam, data, order, g, h, c, jac) -> f``

- ``x`` (n,); ``data`` any Numba-typed value the callback reads (a tuple of arrays);
- ``c`` (m,) receives :math:`(c_E, c_I)`, the first ``meq`` rows the equalities (always);
- ``order >= 1``: ``g`` (n,) receives :math:`\nabla f` and ``jac`` (m, n) the Jacobian of c;
- ``order >= 2``: ``h`` (n, n) receives an approximation of the Hessian of the Lagrangian
  :math:`\mathcal L = f - \lambda^T c` at the multipliers ``lam`` (m,) (:math:`\lambda_I
  \ge 0`): exact, or Gauss-Newton (:math:`J_r^T J_r` for :math:`f = \tfrac12\|r\|^2`) with
  the constraint curvature left out — the callback says which in its docstring. A problem
  built with ``hessian="bfgs"`` is never asked for h: the solvers keep a damped BFGS
  approximation instead.

The KKT conditions the solvers stop on, with bound multipliers :math:`z_l, z_u \ge 0`:
stationarity :math:`\|\nabla f - J^T\lambda - z_l + z_u\|_\infty`, feasibility
:math:`\max(\|c_E\|_\infty, \|\min(0, c_I)\|_\infty)` (bounds are kept by the iterates) and
complementarity :math:`\max(|\lambda_I c_I|, |z_l (x - l)|, |z_u (u - x)|)`, all three at
most ``tol``, evaluated on the returned point (or, with ``f_target``, a feasible point with
f <= f_target, for objectives bounded below by 0).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal, NamedTuple

import numpy as np
from numba import njit

from kinopt._jit import kernel, solve_clock
from kinopt._validate import FloatArray, as_int, as_positive_float
from kinopt.errors import KinoptError
from kinopt.result import History, Result
from kinopt.status import Status

__all__ = [
    "ConstrainedProblem",
    "NLPOptions",
    "NLPParams",
    "NLPResult",
    "damped_bfgs",
    "entry_of",
    "kkt_residuals",
    "merit_accepts",
    "record_iterate",
]

# history columns before the iterate: f, stationarity, feasibility, complementarity, step
# length (read by History.from_kkt_buffer)
HISTORY_COLUMNS = History.SCALARS
# A predicted merit decrease below TINY max(1, |phi|) is rounding: the full step is taken
# where the merit does not rise beyond that level (both methods; IPOPT's tiny-step rule).
TINY = 1e-14


class NLPParams(NamedTuple):
    """The options as the compiled solvers take them (see :class:`NLPOptions`)."""

    tol: float
    max_iter: int
    armijo: float
    exact_hessian: bool
    mu0: float
    regularization: float
    f_target: float


@dataclass(frozen=True, kw_only=True)
class NLPOptions:
    """Options of :func:`~kinopt.optimize.sqp.sqp` and :func:`~kinopt.optimize.ipm.ipm`.

    Attributes:
        tol: KKT tolerance: stationarity, feasibility and complementarity all <= tol.
        max_iter: most iterations.
        armijo: sufficient-decrease constant of the merit line search, in (0, 0.5).
        mu0: first barrier parameter of the interior point (a warm start passes a small
            one, e.g. 1e-6, so the barrier does not push a good point off its active set).
        regularization: relative floor delta of the Hessian shift H + delta (1 + max |H_ii|) I
            tried first when H is not positive definite (SQP) or has the wrong inertia (IPM).
        f_target: for an objective bounded below by 0 (a least-squares residual): also stop,
            CONVERGED, at a point with f <= f_target and feasibility <= tol (a global
            minimum to within f_target, where the interior point's barrier would otherwise
            keep iterating at the last digits). -inf (default): KKT only.
    """

    tol: float = 1e-9
    max_iter: int = 500
    armijo: float = 1e-4
    mu0: float = 0.1
    regularization: float = 1e-10
    f_target: float = -np.inf

    def __post_init__(self) -> None:
        as_positive_float(self.tol, "tol")
        as_int(self.max_iter, "max_iter", minimum=0)
        if not (0.0 < self.armijo < 0.5):
            raise KinoptError(f"armijo must lie in (0, 0.5), got {self.armijo!r}")
        as_positive_float(self.mu0, "mu0")
        as_positive_float(self.regularization, "regularization")
        if np.isnan(self.f_target):
            raise KinoptError("f_target must be a number (-inf: off)")

    def params(self, exact_hessian: bool) -> NLPParams:
        """The compiled record."""
        return NLPParams(
            float(self.tol), int(self.max_iter), float(self.armijo), bool(exact_hessian),
            float(self.mu0), float(self.regularization), float(self.f_target),
        )  # fmt: skip


@dataclass(frozen=True)
class ConstrainedProblem:
    """min f(x) s.t. c_E(x) = 0, c_I(x) >= 0, lower <= x <= upper (module text).

    Attributes:
        evaluate: the compiled callback of the module text.
        data: what the callback reads (passed through unchanged).
        lower, upper: (n,) bounds (+-inf where none), lower <= upper.
        meq: number of equality rows; m: all constraint rows (meq <= m).
        hessian: "exact" (the callback's h at order 2) or "bfgs" (a damped BFGS
            approximation; the callback is never asked for h).
        solvers: the compiled (SQP, IPM) entry points of ``evaluate``
            (:func:`~kinopt.optimize.sqp.sqp_entry`, :func:`~kinopt.optimize.ipm.ipm_entry`);
            None: made on first use
            (compiled once per process; a library callback passes its cached ones).
    """

    evaluate: Any
    data: Any
    lower: FloatArray
    upper: FloatArray
    meq: int = 0
    m: int = 0
    hessian: Literal["exact", "bfgs"] = "bfgs"
    solvers: tuple[Any, Any] | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        lo = np.ascontiguousarray(self.lower, dtype=np.float64)
        hi = np.ascontiguousarray(self.upper, dtype=np.float64)
        if lo.ndim != 1 or lo.shape != hi.shape:
            raise KinoptError(
                f"lower and upper must be (n,) arrays of one shape, got {lo.shape} and {hi.shape}"
            )
        if np.isnan(lo).any() or np.isnan(hi).any() or (lo > hi).any():
            i = int(np.flatnonzero(~(lo <= hi))[0])
            raise KinoptError(
                f"bounds must satisfy lower <= upper (no NaN); index {i} has [{lo[i]}, {hi[i]}]"
            )
        as_int(self.meq, "meq", minimum=0)
        as_int(self.m, "m", minimum=0)
        if self.meq > self.m:
            raise KinoptError(f"meq must be <= m, got meq={self.meq}, m={self.m}")
        if self.hessian not in ("exact", "bfgs"):
            raise KinoptError(f"hessian must be 'exact' or 'bfgs', got {self.hessian!r}")
        object.__setattr__(self, "lower", lo)
        object.__setattr__(self, "upper", hi)

    @property
    def n(self) -> int:
        """Number of variables."""
        return int(self.lower.shape[0])

    def start(self, x0: Any, multipliers0: Any = None) -> tuple[FloatArray, FloatArray]:
        """x0 (n,) and multipliers0 (m,) checked (finite, the right shapes; default 0)."""
        x = np.ascontiguousarray(x0, dtype=np.float64)
        if x.shape != (self.n,) or not np.isfinite(x).all():
            raise KinoptError(f"x0 must be a finite ({self.n},) array, got shape {x.shape}")
        if multipliers0 is None:
            return x, np.zeros(self.m)
        lam = np.ascontiguousarray(multipliers0, dtype=np.float64)
        if lam.shape != (self.m,) or not np.isfinite(lam).all():
            raise KinoptError(
                f"multipliers0 must be a finite ({self.m},) array, got shape {lam.shape}"
            )
        return x, lam

    def values(self, x: Any) -> tuple[float, FloatArray]:
        """(f(x), c(x)) from Python."""
        n, m = self.n, self.m
        c = np.empty(m)
        f = self.evaluate(
            np.ascontiguousarray(x, dtype=np.float64), np.zeros(m), self.data, 0,
            np.empty(n), np.empty((n, n)), c, np.empty((m, n)),
        )  # fmt: skip
        return float(f), c

    def derivatives(self, x: Any) -> tuple[float, FloatArray, FloatArray, FloatArray]:
        """(f, grad f, c, Jacobian of c) at x from Python."""
        n, m = self.n, self.m
        g, c, jac = np.empty(n), np.empty(m), np.empty((m, n))
        f = self.evaluate(
            np.ascontiguousarray(x, dtype=np.float64), np.zeros(m), self.data, 1, g,
            np.empty((n, n)), c, jac,
        )  # fmt: skip
        return float(f), g, c, jac

    def hessian_at(self, x: Any, lam: Any) -> FloatArray:
        """The callback's Lagrangian Hessian approximation at (x, lam) (order 2)."""
        n, m = self.n, self.m
        h = np.empty((n, n))
        self.evaluate(
            np.ascontiguousarray(x, dtype=np.float64), np.ascontiguousarray(lam, dtype=float),
            self.data, 2, np.empty(n), h, np.empty(m), np.empty((m, n)),
        )  # fmt: skip
        return h


@dataclass(frozen=True)
class NLPResult(Result):
    """Outcome of :func:`~kinopt.optimize.sqp.sqp` or :func:`~kinopt.optimize.ipm.ipm`.

    Attributes:
        x: (n,) the returned point; f: f(x).
        multipliers: (m,) of c (>= 0 for the inequalities); lower_multipliers,
            upper_multipliers: (n,) of the bounds (>= 0).
        status: CONVERGED (KKT residuals <= tol at x), MAX_ITER, INFEASIBLE (the
            linearized constraints and their elastic relaxation had no step, or the
            iterates settled on a point of least violation), LINE_SEARCH_FAILED, NON_FINITE.
        nit: iterations; nfev: callback evaluations.
        time: seconds the call spent solving [s] (loading or compiling kernels not counted).
        kkt: (stationarity, feasibility, complementarity) at x.
        history: per iterate (:class:`~kinopt.result.History`: f, stationarity as
            grad_norm, violation, complementarity, the step length as parameter, x).
        meq: the number of equality rows of ``multipliers``.
    """

    x: FloatArray
    f: float
    multipliers: FloatArray
    lower_multipliers: FloatArray
    upper_multipliers: FloatArray
    status: Status
    nit: int
    nfev: int
    time: float
    kkt: tuple[float, float, float]
    history: History
    meq: int

    @property
    def message(self) -> str:
        """How the solve ended, with the KKT residuals at x."""
        st, fe, co = self.kkt
        return (f"{self.status.description} after {self.nit} iterations (stationarity "
                f"{st:.3g}, feasibility {fe:.3g}, complementarity {co:.3g})")  # fmt: skip

    @property
    def equality_multipliers(self) -> FloatArray:
        """Multipliers of the equalities."""
        return self.multipliers[: self.meq]

    @property
    def inequality_multipliers(self) -> FloatArray:
        """Multipliers of the inequalities (>= 0)."""
        return self.multipliers[self.meq :]


def result_of(raw: Any, meq: int, start: float) -> NLPResult:
    """An :class:`NLPResult` from a compiled solver's tuple, for a call that began at
    ``start`` (:func:`~kinopt._jit.solve_clock`)."""
    x, f, lam, zl, zu, code, nit, nfev, kkt, history = raw
    return NLPResult(
        x, float(f), lam, zl, zu, Status(int(code)), int(nit), int(nfev), solve_clock() - start,
        (float(kkt[0]), float(kkt[1]), float(kkt[2])),
        History.from_kkt_buffer(history[: nit + 1].copy(), int(nit)), meq,
    )  # fmt: skip


@kernel
def kkt_residuals(
    x: FloatArray, g: FloatArray, c: FloatArray, jac: FloatArray, meq: int, lam: FloatArray,
    zl: FloatArray, zu: FloatArray, lower: FloatArray, upper: FloatArray,
) -> tuple[float, float, float]:  # fmt: skip
    """(stationarity, feasibility, complementarity) of the module text."""
    n, m = x.shape[0], c.shape[0]
    station = 0.0
    for j in range(n):
        s = g[j] - zl[j] + zu[j]
        for i in range(m):
            s -= jac[i, j] * lam[i]
        station = max(station, abs(s))
    feas = 0.0
    comp = 0.0
    for i in range(m):
        if i < meq:
            feas = max(feas, abs(c[i]))
        else:
            feas = max(feas, -c[i])
            comp = max(comp, abs(lam[i] * c[i]))
    for j in range(n):
        if np.isfinite(lower[j]):
            comp = max(comp, abs(zl[j] * (x[j] - lower[j])))
        if np.isfinite(upper[j]):
            comp = max(comp, abs(zu[j] * (upper[j] - x[j])))
    return station, feas, comp


@kernel
def lagrangian_gradient(g: FloatArray, jac: FloatArray, lam: FloatArray, out: FloatArray) -> None:
    """out = grad f - J' lam (the bound terms left out)."""
    for j in range(g.shape[0]):
        s = g[j]
        for i in range(lam.shape[0]):
            s -= jac[i, j] * lam[i]
        out[j] = s


@kernel
def damped_bfgs(b: FloatArray, s: FloatArray, y: FloatArray) -> None:
    r"""Powell's damped BFGS update of B (n, n) in place (N&W Procedure 18.2): with
    :math:`r = \theta y + (1 - \theta) B s`, :math:`\theta = 1` if :math:`s^T y \ge 0.2\,
    s^T B s` else :math:`0.8\, s^T B s / (s^T B s - s^T y)`,
    :math:`B \leftarrow B - B s s^T B / s^T B s + r r^T / s^T r`, which stays positive
    definite. B is unchanged for a zero step."""
    n = s.shape[0]
    bs = np.zeros(n)
    for i in range(n):
        acc = 0.0
        for j in range(n):
            acc += b[i, j] * s[j]
        bs[i] = acc
    sbs = 0.0
    sy = 0.0
    for i in range(n):
        sbs += s[i] * bs[i]
        sy += s[i] * y[i]
    if sbs <= 1e-300:
        return
    theta = 1.0 if sy >= 0.2 * sbs else 0.8 * sbs / (sbs - sy)
    r = np.empty(n)
    sr = 0.0
    for i in range(n):
        r[i] = theta * y[i] + (1.0 - theta) * bs[i]
        sr += s[i] * r[i]
    for i in range(n):
        for j in range(n):
            b[i, j] += r[i] * r[j] / sr - bs[i] * bs[j] / sbs


@kernel
def record_iterate(
    x: FloatArray, f: float, g: FloatArray, c: FloatArray, jac: FloatArray, meq: int,
    lam: FloatArray, zl: FloatArray, zu: FloatArray, lower: FloatArray, upper: FloatArray,
    alpha: float, nit: int, params: NLPParams, kkt: FloatArray, history: FloatArray,
) -> bool:  # fmt: skip
    """The KKT residuals of the iterate into ``kkt`` and its history row (f, the residuals,
    the step length, x); True when it meets the stopping test (module text)."""
    st, fe, co = kkt_residuals(x, g, c, jac, meq, lam, zl, zu, lower, upper)
    kkt[0], kkt[1], kkt[2] = st, fe, co
    history[nit, 0] = f
    history[nit, 1] = st
    history[nit, 2] = fe
    history[nit, 3] = co
    history[nit, 4] = alpha
    history[nit, HISTORY_COLUMNS:] = x
    return (st <= params.tol and fe <= params.tol and co <= params.tol) or (
        f <= params.f_target and fe <= params.tol
    )


@kernel(inline="always")
def merit_accepts(phi_t: float, phi: float, predicted: float, alpha: float, armijo: float,
                  full: bool) -> bool:  # fmt: skip
    """The line searches' acceptance of a trial merit phi_t: Armijo's phi_t <= phi - armijo
    alpha predicted (predicted >= 0: the model's decrease of the full step), or, for the full
    step (``full``) whose predicted decrease is rounding (<= TINY max(1, |phi|)), a merit
    that does not rise beyond that level (IPOPT's tiny-step rule)."""
    if phi_t <= phi - armijo * alpha * predicted:
        return True
    rounding = TINY * max(1.0, abs(phi))
    return full and predicted <= rounding and phi_t <= phi + rounding


_entries: dict[tuple[Any, Any], Any] = {}


def entry_of(solver: Any, evaluate: Any) -> Any:
    """The compiled entry ``(data, x0, lam0, lower, upper, meq, params) -> tuple`` of a
    solver kernel (:func:`~kinopt.optimize.sqp.sqp_kernel`,
    :func:`~kinopt.optimize.ipm.ipm_kernel`) for a compiled callback ``evaluate``, made
    once per pair and compiled once per process: it names the callback, which no cache may
    keep. A library callback defines a cached entry of its own at module level instead,
    naming its callback as a global (as :mod:`kinopt.ik.constrained` does)."""
    run = _entries.get((solver, evaluate))
    if run is None:

        @njit
        def run(data: Any, x0: Any, lam0: Any, lower: Any, upper: Any, meq: int,
                params: Any) -> Any:  # fmt: skip
            return solver(evaluate, data, x0, lam0, lower, upper, meq, params)

        _entries[(solver, evaluate)] = run
    return run
