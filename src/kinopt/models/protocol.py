"""What a solver needs of a model, as one small interface: :class:`KinematicModel`.

The IK layer (:mod:`kinopt.ik`) sees models only through this protocol: size, limits, which
joints wrap, a default start, where random starts are drawn, and for each target kind the
data of its compiled residual / Jacobian kernels. A new model kind implements these members
and registers its compiled kernels with :mod:`kinopt.ik.kernels` under ``TargetKind.kernel``;
nothing outside ``models/`` asks which class a model is.
"""

from __future__ import annotations

from typing import Any, NamedTuple, Protocol, runtime_checkable

import numpy as np

from kinopt._validate import FloatArray

__all__ = ["KinematicModel", "TargetKind", "start_box"]


class TargetKind(NamedTuple):
    """One kind of IK target a model accepts.

    Attributes:
        name: "position" or "pose", for messages.
        kernel: the compiled kernel family that solves it (a key of kinopt.ik.kernels).
        m: rows of the residual (2: planar position, 3: spatial position, 6: pose).
        shape: shape of one target as the user gives it ((2,), (3,) or (4, 4)).
        kernel_shape: shape of one target as the kernels take it.
        max_iter, stall_window: the measured default LM iteration policy for this kind: most
            iterations per attempt, and the stall test's window (0: none). For chains an
            attempt that has not halved f in 6 iterations is cut (a restart is cheaper;
            benchmarks/RESULTS.md); for planar arms attempts run to convergence.
        probe_iter: the first attempt (from the caller's q0) is abandoned after this many
            iterations if its residual is still above a fifth of its start (0: never), when
            stored seeds near the target can be tried next (see LMOptions.probe_iter).
    """

    name: str
    kernel: str
    m: int
    shape: tuple[int, ...]
    kernel_shape: tuple[int, ...]
    max_iter: int
    stall_window: int
    probe_iter: int


@runtime_checkable
class KinematicModel(Protocol):
    """The interface every model offers the solvers (PlanarArm, SerialChain, ...)."""

    @property
    def n(self) -> int:
        """Number of joints (the size of q)."""
        ...

    @property
    def lower(self) -> FloatArray:
        """(n,) lower joint limits [rad or m]; -inf where unlimited."""
        ...

    @property
    def upper(self) -> FloatArray:
        """(n,) upper joint limits [rad or m]; +inf where unlimited."""
        ...

    @property
    def wrap(self) -> np.ndarray:
        """(n,) bool: joints that are angles without limits (solutions wrap into [-pi, pi))."""
        ...

    def check_q(self, q: Any, name: str = "q") -> FloatArray:
        """q as a finite (n,) float array, or a KinoptError naming ``name``."""
        ...

    def fk(self, q: Any) -> FloatArray:
        """Tip of the model at q: a (2,) position (planar) or a (4, 4) pose (spatial)."""
        ...

    def jacobian(self, q: Any) -> FloatArray:
        """Tip Jacobian at q, linear rows first: (2, n) planar, (6, n) spatial."""
        ...

    def default_start(self) -> FloatArray:
        """(n,) the start used when the caller gives none (inside the limits)."""
        ...

    def sample_box(self) -> tuple[FloatArray, FloatArray]:
        """(lo, hi): the finite box random starts are drawn from (limits; [-pi, pi] if none)."""
        ...

    def random_configuration(self, rng: np.random.Generator) -> FloatArray:
        """(n,) uniform in :meth:`sample_box`."""
        ...

    def target_kind(self, orientation: str | None) -> TargetKind:
        """The kind of target solved for ``orientation`` ("full" or None), or a KinoptError."""
        ...

    def ik_data(self, kind: TargetKind, orientation_weight: float) -> tuple[Any, ...]:
        """The model's arrays (and options) in the form the kind's compiled kernels take."""
        ...

    def as_kernel_targets(self, targets: Any, kind: TargetKind) -> FloatArray:
        """(N, *kind.kernel_shape) float64 targets from (N, *kind.shape) user targets.

        Checks the shape (a KinoptError naming ``targets`` otherwise); values (finite, rigid)
        are checked by the compiled kernels.
        """
        ...


def start_box(lower: FloatArray, upper: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Where random starts are drawn: [lower, upper] intersected with [-pi, pi] per joint.

    A joint whose limits lie wholly outside [-pi, pi] keeps its limits (both are finite then).
    """
    lo = np.maximum(lower, -np.pi)
    hi = np.minimum(upper, np.pi)
    empty = lo > hi
    return np.where(empty, lower, lo), np.where(empty, upper, hi)
