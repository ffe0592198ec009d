"""Compiled test problems with known minima, for the optimizers' tests and examples.

Each objective has the signature ``fun(x, args, g_out) -> f`` that the minimizers take; each
residual the signature ``res(x, args, r_out, jac_out) -> None`` of
:func:`kinopt.optimize.lm.levenberg_marquardt`.
"""

from __future__ import annotations

from typing import Any

from kinopt._jit import kernel
from kinopt._validate import FloatArray

__all__ = ["booth", "quadratic", "rosenbrock", "rosenbrock_residual"]


@kernel
def rosenbrock(x: FloatArray, args: Any, g: FloatArray) -> float:
    """Extended Rosenbrock sum_i 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2; minimum 0 at x = 1."""
    n = x.shape[0]
    f = 0.0
    g[:] = 0.0
    for i in range(n - 1):
        a = x[i + 1] - x[i] * x[i]
        b = 1.0 - x[i]
        f += 100.0 * a * a + b * b
        g[i] += -400.0 * x[i] * a - 2.0 * b
        g[i + 1] += 200.0 * a
    return f


@kernel
def quadratic(x: FloatArray, args: Any, g: FloatArray) -> float:
    """0.5 (x - c)' A (x - c) with args = (A, c), A SPD; minimum 0 at x = c."""
    a, c = args
    n = x.shape[0]
    f = 0.0
    for i in range(n):
        t = 0.0
        for j in range(n):
            t += a[i, j] * (x[j] - c[j])
        g[i] = t
        f += 0.5 * (x[i] - c[i]) * t
    return f


@kernel
def booth(x: FloatArray, args: Any, g: FloatArray) -> float:
    """Booth (x + 2y - 7)^2 + (2x + y - 5)^2; minimum 0 at (1, 3)."""
    u = x[0] + 2.0 * x[1] - 7.0
    v = 2.0 * x[0] + x[1] - 5.0
    g[0] = 2.0 * u + 4.0 * v
    g[1] = 4.0 * u + 2.0 * v
    return u * u + v * v


@kernel
def rosenbrock_residual(x: FloatArray, args: Any, r: FloatArray, jac: FloatArray) -> None:
    """Residuals r = (10 (x1 - x0^2), 1 - x0) of the 2-D Rosenbrock; root at (1, 1)."""
    r[0] = 10.0 * (x[1] - x[0] * x[0])
    r[1] = 1.0 - x[0]
    jac[0, 0] = -20.0 * x[0]
    jac[0, 1] = 10.0
    jac[1, 0] = -1.0
    jac[1, 1] = 0.0
