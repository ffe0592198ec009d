"""The closed-form route of :class:`~kinopt.IKSolver` (``method="analytic"`` / ``"auto"``):
which chains take it (:func:`closed_form_solver`) and the hot path that hands a target to the
compiled analytic kernel with nothing in between (:func:`hot_path`)."""

from __future__ import annotations

import sys
from collections.abc import Callable
from time import perf_counter
from typing import Any

import numpy as np

from kinopt._jit import entry_point
from kinopt._validate import FloatArray
from kinopt.analytic.kernel import MAX_SOLUTIONS, solve_kernel
from kinopt.analytic.solver import AnalyticIK
from kinopt.errors import KinoptError
from kinopt.ik.result import AnalyticResult, IKResult
from kinopt.models.protocol import KinematicModel, TargetKind
from kinopt.models.serial import SerialChain

__all__ = ["closed_form_solver", "hot_path"]

# (what the analytic hot path reads, bound once: a global name costs less than an attribute)
_F64 = np.dtype(np.float64)
_POSE_STRIDES = (32, 8)  # (a C-contiguous float64 (4, 4) has them: the kernel checks the shape)
_VECTOR_STRIDES = (8,)
_empty = np.empty
_ndarray = np.ndarray
_new = object.__new__
_refcount = sys.getrefcount
# sys.getrefcount of an output array that nothing outside the hot path holds: its closure
# cell, the local name and the call's own argument (a result or a view adds one: a view
# holds its base)
_FREE = 3


def closed_form_solver(model: KinematicModel, kind: TargetKind, bodies: Any, method: str) -> Any:
    """The :class:`~kinopt.analytic.solver.AnalyticIK` of ``model`` for ``method``
    ("analytic" or "auto"): None for "auto" where the chain's structure, its targets
    (``kind``: poses only) or collision ``bodies`` rule the closed form out; KinoptError for
    "analytic" there."""
    why = ""
    if not isinstance(model, SerialChain):
        why = f"a SerialChain, not a {type(model).__name__}"
    elif kind.m != 6:
        why = "pose targets (orientation='full')"
    elif bodies is not None:
        why = "no scene or collision bodies (it does not avoid obstacles)"
    if not why:
        try:
            return AnalyticIK(model)
        except KinoptError:
            if method == "analytic":
                raise
            return None
    if method == "analytic":
        raise KinoptError(f"method='analytic' needs {why}")
    return None


def hot_path(data: Any, model: KinematicModel, start: FloatArray, spec: Any, history: Any,
         target_of: Callable[[Any], FloatArray], q0_of: Callable[[Any], FloatArray],
         fallback: Callable[..., IKResult]) -> Callable[..., IKResult]:  # fmt: skip
    """An :class:`~kinopt.IKSolver`'s ``solve`` for the analytic method: a closure whose
    names sit in its cells, one Python frame a call (a few microseconds in all); ``data``
    the chain's analytic data, ``start`` its default q0, ``target_of`` / ``q0_of`` the
    solver's general conversions, ``fallback(target, q, q0, out, began)`` its answer where
    the kernel kept no solution. A float64 target and q0
    with C-contiguous strides go to the compiled entry point as they are (it checks
    their shapes and values, not their types: the type and stride checks here are what
    make that safe), anything else through the general conversion; a solution set
    comes back as the lean :class:`~kinopt.ik.result.AnalyticResult`.

    The entry point is taken for writable arrays (the default start and its pose): a
    read-only array is another Numba type than a writable one but the same memory, and
    the kernel only reads the target and q0, so every solver and every caller of the
    kernel shares one compiled signature (of ~40 s).

    The output array of the solve before the last is used again where nothing holds it
    any more (its result and every view of it gone: each holds a reference to it), else
    a new one is made: a loop that keeps each result only until the next (``res =
    solver.solve(t)``) or reads and drops it makes no array a solve (an allocation and
    a free, with their cold memory, ~0.2 us of a UR5 call); a caller that keeps its
    results gets a new array for each, as always.
    """
    kernel: Any = solve_kernel
    out_shape = (MAX_SOLUTIONS + 1, model.n)
    args = (data, np.array(model.fk(start)), np.array(start), _empty(out_shape))
    kernel(*args)  # (compiles, or loads from the cache)
    entry = entry_point(kernel, args)
    last, before = _empty(out_shape), _empty(out_shape)  # (the last two solves' outputs)
    clock = perf_counter  # (compiled already: nothing for solve_clock to leave out)

    def solve(target: Any, q0: Any = None) -> IKResult:
        nonlocal last, before
        began = clock()
        if not (type(target) is _ndarray and target.dtype is _F64
                and target.strides == _POSE_STRIDES):  # fmt: skip
            target = target_of(target)
        q = q0
        if q is None:
            q = start
        elif not (type(q) is _ndarray and q.dtype is _F64 and q.strides == _VECTOR_STRIDES):
            q = q0_of(q0)
        out = before
        if _refcount(out) != _FREE:  # (held: a result, a view of it)
            out = _empty(out_shape)
        before, last = last, out
        count = entry(data, target, q, out)
        if count:  # (solutions: the lean result, the kernel's parts)
            res = _new(AnalyticResult)
            res._out, res._count, res._spec, res._history = out, count, spec, history
            res._time = clock() - began
            return res
        return fallback(target, q, q0, out, began)

    return solve
