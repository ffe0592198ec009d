"""Levenberg-Marquardt (kinopt.optimize.lm): known minima, bounds, monotone decrease, options."""

from __future__ import annotations

import numpy as np
import pytest
from testfunctions import rosenbrock_residual

from kinopt import KinoptError, Status
from kinopt.optimize import LMOptions, levenberg_marquardt


def test_lm_solves_rosenbrock_residual() -> None:
    res = levenberg_marquardt(rosenbrock_residual, [-1.2, 1.0], 2)
    assert res.success
    np.testing.assert_allclose(res.x, [1.0, 1.0], atol=1e-12)


def test_lm_keeps_every_iterate_in_the_bounds() -> None:
    lower, upper = np.array([-2.0, -0.5]), np.array([0.5, 2.0])
    res = levenberg_marquardt(rosenbrock_residual, [-1.2, 1.0], 2, lower=lower, upper=upper)
    h = res.history
    assert ((h.x >= lower) & (h.x <= upper)).all()
    # The constrained minimum of the Rosenbrock residual with x0 <= 0.5 lies on that bound.
    assert res.x[0] == pytest.approx(0.5)
    # The projected gradient vanishes at that KKT point (to rounding: LM then stalls).
    assert res.status in (Status.CONVERGED, Status.STALLED)
    assert res.grad_norm < 1e-8
    assert res.x[1] == pytest.approx(0.25)


def test_lm_decreases_f_monotonically() -> None:
    res = levenberg_marquardt(rosenbrock_residual, [-1.2, 1.0], 2)
    assert (np.diff(res.history.f) <= 0).all()


def test_lm_bad_inputs_raise() -> None:
    with pytest.raises(KinoptError, match="x0 must lie within"):
        levenberg_marquardt(rosenbrock_residual, [3.0, 0.0], 2, upper=[1.0, 1.0])
    with pytest.raises(KinoptError, match="m must be an integer"):
        levenberg_marquardt(rosenbrock_residual, [0.0, 0.0], 0)


def test_stall_test_cuts_a_run_that_stopped_improving() -> None:
    # A far start on the Rosenbrock valley floor: f halves slowly, so a window of 2 stops it.
    slow = levenberg_marquardt(
        rosenbrock_residual, [-1.2, 1.0], 2, options=LMOptions(stall_window=2, stall_ratio=0.01)
    )
    assert slow.status is Status.STALLED and slow.nit >= 2
    full = levenberg_marquardt(rosenbrock_residual, [-1.2, 1.0], 2)
    assert full.success and full.nit > slow.nit


@pytest.mark.parametrize(
    "kwargs",
    [
        {"tau": 0.0},
        {"xtol": 1.0},
        {"r_target": np.inf},
        {"max_iter": -1},
        {"stall_window": -1},
        {"stall_ratio": 1.0},
        {"probe_iter": -1},
        {"probe_ratio": 0.0},
    ],
)
def test_bad_options_raise(kwargs) -> None:
    with pytest.raises(KinoptError):
        LMOptions(**kwargs)


def test_options_become_the_kernel_record() -> None:
    p = LMOptions(tau=1e-4, stall_window=6).params
    assert p.tau == 1e-4 and p.stall_window == 6 and p._fields[0] == "gtol"


def test_probe_abandons_a_run_that_has_not_closed_the_gap() -> None:
    start = [-1.2, 1.0]
    first = levenberg_marquardt(rosenbrock_residual, start, 2, options=LMOptions(max_iter=2))
    closed = np.sqrt(first.history.f[2] / first.history.f[0])  # ||r_2|| / ||r_0||
    keep = LMOptions(probe_iter=2, probe_ratio=min(0.99, closed * 1.01))
    cut = LMOptions(probe_iter=2, probe_ratio=max(1e-3, closed * 0.99))
    assert levenberg_marquardt(rosenbrock_residual, start, 2, options=keep).success
    out = levenberg_marquardt(rosenbrock_residual, start, 2, options=cut)
    assert out.status is Status.STALLED and out.nit == 2
