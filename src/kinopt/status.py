"""Why a solve ended: one :class:`Status` member per cause, shared by every layer.

A member is an ``IntEnum``: its integer value is the code the compiled kernels return (Numba
freezes the ``CODE_*`` constants below into the machine code), so a batch's ``status`` array
holds the same codes as a single result's ``status``, and ``batch.status == Status.CONVERGED``
works. ``Status(code)`` turns a code back into its member; ``description`` says the cause in
words.
"""

from __future__ import annotations

from enum import IntEnum

__all__ = ["Status"]

# Integer codes returned by the Numba kernels; they are the values of the members below.
CODE_CONVERGED = 0
CODE_MAX_ITER = 1
CODE_LINE_SEARCH_FAILED = 2
CODE_NON_FINITE = 3
CODE_STALLED = 4
CODE_UNREACHABLE = 5
CODE_LOCAL_MINIMUM = 6
CODE_LIMITS_VIOLATED = 7
CODE_INFEASIBLE = 8
CODE_TARGET_LOST = 9
CODE_IN_COLLISION = 10
CODE_MOTION_IN_COLLISION = 11
CODE_TIME_BUDGET = 12
CODE_SAFE_STOP = 13


# Codes a kernel returns instead of a Status when its input itself is bad. They are never a
# result's status: the Python layer raises a KinoptError that names the argument.
BAD_TARGET = -1  # the target is not finite, or not a rigid transform
BAD_START = -2  # q0 is not finite, or outside the limits
BAD_START_COLLISION = -3  # q0 is in collision (a distance < 0)
BAD_SHAPE = -4  # the target is not (4, 4), or q0 not (n,) (the closed-form kernel)


class Status(IntEnum):
    """Outcome of a solve; ``description`` reads as a message."""

    CONVERGED = CODE_CONVERGED
    MAX_ITER = CODE_MAX_ITER
    LINE_SEARCH_FAILED = CODE_LINE_SEARCH_FAILED
    NON_FINITE = CODE_NON_FINITE
    STALLED = CODE_STALLED
    UNREACHABLE = CODE_UNREACHABLE
    LOCAL_MINIMUM = CODE_LOCAL_MINIMUM
    LIMITS_VIOLATED = CODE_LIMITS_VIOLATED
    INFEASIBLE = CODE_INFEASIBLE
    TARGET_LOST = CODE_TARGET_LOST
    IN_COLLISION = CODE_IN_COLLISION
    MOTION_IN_COLLISION = CODE_MOTION_IN_COLLISION
    TIME_BUDGET = CODE_TIME_BUDGET
    SAFE_STOP = CODE_SAFE_STOP

    @property
    def description(self) -> str:
        """The cause, in words."""
        return _DESCRIPTIONS[self]

    @classmethod
    def from_code(cls, code: int) -> Status:
        """Map a kernel's integer code to its member (the same as ``Status(code)``)."""
        return cls(int(code))

    def __str__(self) -> str:
        return self.name.lower()


_DESCRIPTIONS = {
    Status.CONVERGED: "converged",
    Status.MAX_ITER: "iteration limit reached",
    Status.LINE_SEARCH_FAILED: "line search found no acceptable step",
    Status.NON_FINITE: "objective or gradient became non-finite",
    Status.STALLED: "no further decrease possible in floating point",
    Status.UNREACHABLE: "target is outside the workspace; returned the closest reachable "
    "configuration",
    Status.LOCAL_MINIMUM: "stopped at a stationary point that does not reach the target",
    Status.LIMITS_VIOLATED: "solution violates the joint limits",
    Status.INFEASIBLE: "the constraints could not be met: target unreachable within the limits?",
    Status.TARGET_LOST: "tracking lost the target: no solution within max_step of the last one",
    Status.IN_COLLISION: "no collision-free solution found at the requested margin",
    Status.MOTION_IN_COLLISION: "the solution is collision-free, but the straight joint "
    "motion to it is not proven collision-free (the swept check)",
    Status.TIME_BUDGET: "the time budget ran out before the search was done; returned the "
    "best found",
    Status.SAFE_STOP: "no feasible plan found: decelerating within the limits",
}
