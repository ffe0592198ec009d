"""Example files shipped with kinopt, ready to load or to pass to a command.

- ``panda_scene.json``: a sphere, a box and the floor around a Panda (:meth:`kinopt.Scene.load`,
  ``--scene``), as in the documentation's obstacle examples.
- ``planar_scene.json``: a circle of radius 0.6 m in a planar arm's plane.
- ``panda_poses.npy``: (100, 4, 4) reachable Panda tip poses (``kinopt batch --targets``).
- ``talos_hands.toml``: a task file (``kinopt solve``, ``kinopt mpc --tasks``): Talos on both
  feet, its centre of mass over the soles, both hands on targets; it names its robot by
  :mod:`kinopt.robots` (example-robot-data's files).

``kinopt examples --out DIR`` copies them into a folder.
"""

from __future__ import annotations

import shutil
from importlib import resources
from pathlib import Path

from kinopt.errors import KinoptError

__all__ = ["copy_to", "names", "path"]


def names() -> list[str]:
    """The example files, by name."""
    folder = resources.files(__name__)
    return sorted(f.name for f in folder.iterdir() if f.name.endswith((".json", ".npy", ".toml")))


def path(name: str) -> Path:
    """The example file ``name`` (one of :func:`names`)."""
    if name not in names():
        raise KinoptError(f"name must be one of {names()}, got {name!r}")
    return Path(str(resources.files(__name__) / name))


def copy_to(folder: str | Path) -> list[Path]:
    """Copy every example file into ``folder`` (made if missing); returns the copies."""
    out = Path(folder)
    try:
        out.mkdir(parents=True, exist_ok=True)
        return [Path(shutil.copy(path(name), out / name)) for name in names()]
    except OSError as exc:
        raise KinoptError(f"folder {str(out)!r} cannot be written: {exc.strerror}") from None
