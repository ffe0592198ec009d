"""Generic numerics that know nothing of robots: one algorithm per module.

- :mod:`~kinopt.optimize.linesearch`: strong-Wolfe line search (N&W Alg. 3.5/3.6).
- :mod:`~kinopt.optimize.bfgs`: BFGS on the inverse Hessian.
- :mod:`~kinopt.optimize.lm`: Levenberg-Marquardt with box bounds.

Objectives are Numba-compiled functions ``fun(x, args, g_out) -> f``; residuals
``res(x, args, r_out, jac_out)``. Every minimizer returns an :class:`OptimizeResult`.
"""

from kinopt.optimize.bfgs import BFGSOptions, bfgs, run_bfgs
from kinopt.optimize.linesearch import LineSearchResult, WolfeOptions, line_search
from kinopt.optimize.lm import LMOptions, levenberg_marquardt
from kinopt.optimize.result import OptimizeResult
from kinopt.result import History

__all__ = [
    "BFGSOptions",
    "History",
    "LMOptions",
    "LineSearchResult",
    "OptimizeResult",
    "WolfeOptions",
    "bfgs",
    "levenberg_marquardt",
    "line_search",
    "run_bfgs",
]
