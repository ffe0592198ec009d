"""The one error type kinopt raises for bad input, and the category of its warnings."""

from __future__ import annotations

__all__ = ["KinoptError", "KinoptWarning"]


class KinoptError(ValueError):
    """Bad input: the message names the argument and says what would be valid.

    A ``ValueError`` subclass, so ``except ValueError`` also catches it. Solves that run but
    do not succeed never raise: they return a result whose ``status`` says why.
    """


class KinoptWarning(UserWarning):
    """Something kinopt changed on its own and says so: input it corrected (a
    self-collision pair that overlaps at every configuration, dropped), never an error."""
