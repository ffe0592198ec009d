"""Saved runs: the configurations of a motion plan, a tracking run or an MPC run in one file,
which ``kinopt view --play FILE`` plays back behind a time slider.

Format: a NumPy ``.npz`` archive holding

- ``q``: (T, n) float64 configurations, one per time step [rad, or m for a prismatic joint;
  a whole robot's configuration vector with its floating base first];
- ``dt``: a scalar, the time between two configurations [s];
- ``model``: a string saying what the run is of (for people; not checked on loading);
- optionally ``qd`` and ``qdd``: (T, n) velocities and accelerations at the same times (a
  time-parameterized plan's; not read back by :func:`load_run`).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from kinopt._validate import FloatArray
from kinopt.errors import KinoptError

__all__ = ["load_run", "save_run"]


def save_run(path: str | Path, q: Any, dt: float, model: str = "", *,
             velocities: Any = None, accelerations: Any = None) -> None:  # fmt: skip
    """Write configurations ``q`` (T, n) spaced ``dt`` seconds apart to ``path`` (.npz), with
    their velocities and accelerations (T, n) where given."""
    file = Path(path)
    if file.suffix != ".npz":
        raise KinoptError(f"a run file is a .npz archive, got {str(path)!r}")
    qs = np.asarray(q, dtype=np.float64)
    if qs.ndim != 2 or qs.shape[0] < 1 or not np.isfinite(qs).all():
        raise KinoptError(f"q must hold finite (T, n) configurations, got shape {qs.shape}")
    if not (np.isfinite(dt) and dt > 0):
        raise KinoptError(f"dt must be a positive number of seconds, got {dt!r}")
    extra: dict[str, Any] = {}
    for key, value in (("qd", velocities), ("qdd", accelerations)):
        if value is not None:
            arr = np.asarray(value, dtype=np.float64)
            if arr.shape != qs.shape or not np.isfinite(arr).all():
                raise KinoptError(f"{key} must be finite and shaped as q {qs.shape}, got "
                                  f"{arr.shape}")  # fmt: skip
            extra[key] = arr
    np.savez(file, q=qs, dt=np.float64(dt), model=np.str_(model), **extra)


def load_run(path: str | Path, n: int) -> tuple[FloatArray, float]:
    """(q (T, n), dt [s]) of a run file written by :func:`save_run`, checked against a model
    with ``n`` configuration coordinates; a clear error for a missing or malformed file."""
    try:
        data = np.load(Path(path), allow_pickle=False)
    except OSError as exc:
        raise KinoptError(f"run file {str(path)!r} cannot be read: {exc}") from None
    except ValueError:
        data = None
    if not isinstance(data, np.lib.npyio.NpzFile):
        raise KinoptError(f"run file {str(path)!r} is not a .npz archive (kinopt ... --save)")
    with data:
        if "q" not in data.files or "dt" not in data.files:
            raise KinoptError(f"run file {str(path)!r} must hold arrays 'q' and 'dt' "
                              f"(it holds {sorted(data.files)})")  # fmt: skip
        q = np.asarray(data["q"], dtype=np.float64)
        dt = np.asarray(data["dt"], dtype=np.float64)
    if q.ndim != 2 or q.shape[0] < 1 or q.shape[1] != n or not np.isfinite(q).all():
        raise KinoptError(f"run file {str(path)!r}: q must hold finite (T, {n}) configurations "
                          f"for this model, got shape {q.shape}")  # fmt: skip
    if dt.shape != () or not (np.isfinite(dt) and dt > 0):
        raise KinoptError(f"run file {str(path)!r}: dt must be one positive number of seconds")
    return q, float(dt)
