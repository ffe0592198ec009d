r"""The IK residual of a chain's tip for one target: :math:`r(q) = (p(q) - p_t,\; w \log(R(q)
R_t^T))` (m = 6) or :math:`p(q) - p_t` (m = 3) [m], its exact Jacobian, the objective
:math:`\tfrac12 \|r\|^2` and the errors success is judged by; the target and the chain
travel as a :class:`ChainTarget`."""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from kinopt._jit import kernel
from kinopt._validate import FloatArray
from kinopt.models.serial import serial_fk_jacobian
from kinopt.optimize._dense import half_sq_norm_and_gradient
from kinopt.pose import pose_error_rows

__all__ = [
    "ChainTarget",
    "chain_errors",
    "chain_objective",
    "chain_residual",
    "chain_target",
    "chain_target_at",
]


class ChainTarget(NamedTuple):
    """What a chain's residual kernels take for one target (:func:`chain_target`)."""

    frames: FloatArray  # (n + 1, 12) the chain's z-aligned frames (SerialChain.fk_data)
    types: np.ndarray  # (n,) its joint types
    target: FloatArray  # (4, 4) the target pose
    weight: float  # the orientation weight w [m/rad]
    m: int  # residual rows: 6 for a pose target, 3 for a position
    pose: FloatArray  # (4, 4) work buffer: the tip's pose
    frame_jacobian: FloatArray  # (6, n) work buffer: the tip's Jacobian


@kernel(inline="always")
def chain_target(frames: FloatArray, types: np.ndarray, target: FloatArray, weight: float,
                 m: int) -> ChainTarget:  # fmt: skip
    """The :class:`ChainTarget` of a (4, 4) target, with fresh work buffers."""
    return ChainTarget(frames=frames, types=types, target=target, weight=weight, m=m,
                       pose=np.empty((4, 4)),
                       frame_jacobian=np.empty((6, frames.shape[0] - 1)))  # fmt: skip


@kernel(inline="always")
def chain_target_at(args: ChainTarget, target: FloatArray) -> ChainTarget:
    """``args`` aimed at another (4, 4) target (an MPC stage's): the same chain and buffers."""
    return ChainTarget(frames=args.frames, types=args.types, target=target, weight=args.weight,
                       m=args.m, pose=args.pose, frame_jacobian=args.frame_jacobian)  # fmt: skip


@kernel
def chain_residual(q: FloatArray, args: ChainTarget, r: FloatArray, jac: FloatArray) -> None:
    """Tip pose residual r (m,) and its Jacobian (m, n) (see :func:`kinopt.pose.pose_error_rows`)
    for the target of ``args`` (m = 6 for a pose target, 3 for a position)."""
    full = jac if r.shape[0] == 6 else args.frame_jacobian
    serial_fk_jacobian(args.frames, args.types, q, args.pose, full, True)
    pose_error_rows(args.pose, args.target, args.weight, full, r, jac)


@kernel
def chain_objective(q: FloatArray, args: Any, g: FloatArray) -> float:
    """1/2 ||r(q)||^2 of :func:`chain_residual` (m rows from args), its gradient J' r into g."""
    m = args.m
    r = np.empty(m)
    jac = np.empty((m, q.shape[0]))
    chain_residual(q, args, r, jac)
    return half_sq_norm_and_gradient(r, jac, g)


@kernel
def chain_errors(r: FloatArray, args: Any) -> tuple[float, float]:
    """(position error [m], rotation error [rad]) from the residual r of :func:`chain_residual`.

    ||r[:3]|| is the position error; r[3:] = w rho with ||rho|| the geodesic angle (0 for a
    position target).
    """
    weight = args.weight
    pos = np.sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2])
    if r.shape[0] == 3:
        return pos, 0.0
    return pos, np.sqrt(r[3] * r[3] + r[4] * r[4] + r[5] * r[5]) / weight
