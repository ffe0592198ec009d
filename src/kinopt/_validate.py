"""Input checks shared by the public API: each raises :class:`KinoptError` naming the argument."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from kinopt._jit import kernel
from kinopt.errors import KinoptError

FloatArray = NDArray[np.float64]
#: The picture formats kinopt writes (matplotlib's, by the file name's suffix).
FIGURE_SUFFIXES = (".png", ".svg", ".pdf")


@kernel
def all_finite(a: FloatArray) -> bool:
    """True if no entry of the 1-D array is NaN or +-inf (a compiled loop: ~0.2 us)."""
    for i in range(a.shape[0]):
        if not np.isfinite(a[i]):
            return False
    return True


@kernel
def first_outside(q: FloatArray, lower: FloatArray, upper: FloatArray) -> int:
    """Index of the first i with q_i outside [lower_i, upper_i], or -1 if none."""
    for i in range(q.shape[0]):
        if not (lower[i] <= q[i] <= upper[i]):
            return i
    return -1


def as_vector(value: Any, name: str, size: int | None = None) -> FloatArray:
    """Return ``value`` as a finite, contiguous float64 vector of ``size`` entries.

    Raises KinoptError if it is not numeric, not 1-D, of the wrong length, or holds NaN/inf.
    """
    try:
        arr = np.ascontiguousarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise KinoptError(f"{name} must be a sequence of numbers, got {value!r}") from exc
    if arr.ndim != 1 or (size is not None and arr.shape[0] != size):
        want = f"({size},)" if size is not None else "a 1-D sequence"
        raise KinoptError(f"{name} must have shape {want}, got shape {arr.shape}")
    if not all_finite(arr):
        raise KinoptError(f"{name} must be finite (no NaN or inf), got {arr.tolist()}")
    return arr


def as_bounds(value: Any, name: str, size: int, fill: float) -> FloatArray:
    """Return joint-limit bounds: ``None`` means ``fill`` (+-inf), a scalar is broadcast.

    Infinite entries are allowed (an unlimited joint); NaN is not.
    """
    if value is None:
        return np.full(size, fill)
    try:
        arr = np.array(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise KinoptError(f"{name} must be numbers or None, got {value!r}") from exc
    if arr.ndim == 0:
        arr = np.full(size, float(arr))
    if arr.shape != (size,):
        raise KinoptError(f"{name} must be a scalar or have shape ({size},), got shape {arr.shape}")
    if np.isnan(arr).any():
        raise KinoptError(f"{name} must not contain NaN, got {arr.tolist()}")
    return arr


def as_limit_pair(limits: Any, lower: FloatArray, upper: FloatArray, *,
                  strict: bool) -> tuple[FloatArray, FloatArray]:  # fmt: skip
    """``limits`` = (lower, upper), scalars or (n,) arrays (None: the model's ``lower``,
    ``upper``), checked lower < upper (``strict``) or lower <= upper."""
    n = lower.shape[0]
    if limits is None:
        lo, hi = lower.copy(), upper.copy()
    else:
        try:
            lo_in, hi_in = limits
        except (TypeError, ValueError):
            raise KinoptError(f"limits must be a pair (lower, upper), got {limits!r}") from None
        lo = as_bounds(lo_in, "limits lower", n, -np.inf)
        hi = as_bounds(hi_in, "limits upper", n, np.inf)
    bad = np.flatnonzero(lo >= hi if strict else lo > hi)
    if bad.size:
        i = int(bad[0])
        raise KinoptError(
            f"limits need lower {'<' if strict else '<='} upper; joint {i} has [{lo[i]}, {hi[i]}]"
        )
    return lo, hi


def into_limits(q: FloatArray, lower: FloatArray, upper: FloatArray, name: str,
                tolerance: float) -> tuple[FloatArray, str]:  # fmt: skip
    """``q`` clamped into [lower, upper] where it lies at most ``tolerance`` beyond (a URDF
    that rounds pi to 3.14159 against a request at pi), with a note that says what moved
    ("" if nothing did); a ``KinoptError`` that names the joint where it lies further out."""
    below, above = lower - q, q - upper
    beyond = np.maximum(below, above)
    bad = np.flatnonzero(~(beyond <= tolerance))
    if bad.size:
        i = int(bad[0])
        raise KinoptError(
            f"{name} must lie inside the limits (within {tolerance:g}); joint {i} has "
            f"{name}={q[i]} and limits [{lower[i]}, {upper[i]}]"
        )
    moved = np.flatnonzero(beyond > 0.0)
    if not moved.size:
        return q, ""
    clamped = np.clip(q, lower, upper)
    joints = ", ".join(f"joint {int(i)} by {beyond[i]:.3g}" for i in moved)
    return clamped, f"{name} clamped into the limits ({joints})"


def as_int(value: Any, name: str, *, minimum: int) -> int:
    """Return ``value`` as an int >= ``minimum`` (bools are refused)."""
    if type(value) is int and value >= minimum:
        return value
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < minimum:
        raise KinoptError(f"{name} must be an integer >= {minimum}, got {value!r}")
    return int(value)


def as_positive_float(value: Any, name: str) -> float:
    """Return ``value`` as a finite float > 0."""
    if type(value) is float and 0.0 < value < math.inf:
        return value
    try:
        out = float(value)
    except (TypeError, ValueError) as exc:
        raise KinoptError(f"{name} must be a positive number, got {value!r}") from exc
    if not (math.isfinite(out) and out > 0.0):
        raise KinoptError(f"{name} must be a finite number > 0, got {value!r}")
    return out


def as_nonnegative_float(value: Any, name: str, unit: str) -> float:
    """Return ``value`` as a finite float >= 0 (``unit`` is named in the error)."""
    try:
        out = float(value)
    except (TypeError, ValueError):
        out = math.nan
    if not (math.isfinite(out) and out >= 0.0):
        raise KinoptError(f"{name} must be a finite number >= 0 [{unit}], got {value!r}")
    return out


def as_target_array(targets: Any, shape: tuple[int, ...], want: str) -> FloatArray:
    """``targets`` as a C-contiguous float64 array of shape (N, *shape), or a KinoptError."""
    try:
        arr = np.ascontiguousarray(targets, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise KinoptError(
            f"targets must be an array of numbers, got {type(targets).__name__}"
        ) from exc
    if arr.ndim != 1 + len(shape) or arr.shape[1:] != shape:
        raise KinoptError(f"targets must have shape {want}, got {arr.shape}")
    return arr


def read_text(path: str | Path, what: str) -> str:
    """The text of a UTF-8 file, or a KinoptError naming ``what`` and the file (one that
    cannot be read, or is not text)."""
    try:
        return Path(path).read_text(encoding="utf-8")
    except OSError as exc:
        raise KinoptError(f"{what} {str(path)!r} cannot be read: {exc}") from None
    except UnicodeDecodeError as exc:
        raise KinoptError(f"{what} {str(path)!r} is not a text file (UTF-8): byte "
                          f"{exc.start} is {exc.object[exc.start]:#04x}") from None  # fmt: skip


def read_json(path: str | Path, what: str) -> Any:
    """The JSON content of a file, or a KinoptError naming ``what`` and the file."""
    text = read_text(path, what)
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise KinoptError(f"{what} {str(path)!r} is not JSON: {exc}") from None


def read_yaml(path: str | Path, what: str) -> Any:
    """The YAML content of a file, or a KinoptError naming ``what`` and the file."""
    import yaml

    text = read_text(path, what)
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise KinoptError(f"{what} {str(path)!r} is not valid YAML: {exc}") from None
