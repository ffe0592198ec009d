"""The one error type kinopt raises for bad input."""

from __future__ import annotations

__all__ = ["KinoptError"]


class KinoptError(ValueError):
    """Bad input: the message names the argument and says what would be valid.

    A ``ValueError`` subclass, so ``except ValueError`` also catches it. Solves that run but
    do not succeed never raise: they return a result whose ``status`` says why.
    """
