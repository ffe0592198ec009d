"""Why a solve ended: one :class:`Status` member per cause, shared by every layer.

The compiled kernels return small integer codes (the ``CODE_*`` constants below, which Numba
freezes into the machine code); :meth:`Status.from_code` turns them into the Enum.
"""

from __future__ import annotations

from enum import Enum

__all__ = ["Status"]

# Integer codes returned by the Numba kernels. Keep them in step with ``_BY_CODE``.
CODE_CONVERGED = 0
CODE_MAX_ITER = 1
CODE_LINE_SEARCH_FAILED = 2
CODE_NON_FINITE = 3
CODE_STALLED = 4


class Status(Enum):
    """Outcome of a solve; each value reads as a message."""

    CONVERGED = "converged"
    MAX_ITER = "iteration limit reached"
    LINE_SEARCH_FAILED = "line search found no acceptable step"
    NON_FINITE = "objective or gradient became non-finite"
    STALLED = "no further decrease possible in floating point"
    UNREACHABLE = "target is outside the workspace; returned the closest reachable configuration"
    LOCAL_MINIMUM = "stopped at a stationary point that does not reach the target"
    LIMITS_VIOLATED = "solution violates the joint limits"
    INFEASIBLE = "the constraints could not be met: target unreachable within the limits?"
    TARGET_LOST = "tracking lost the target: no solution within max_step of the last one"

    @classmethod
    def from_code(cls, code: int) -> Status:
        """Map a kernel's integer code to its member."""
        return _BY_CODE[int(code)]


_BY_CODE = {
    CODE_CONVERGED: Status.CONVERGED,
    CODE_MAX_ITER: Status.MAX_ITER,
    CODE_LINE_SEARCH_FAILED: Status.LINE_SEARCH_FAILED,
    CODE_NON_FINITE: Status.NON_FINITE,
    CODE_STALLED: Status.STALLED,
}
