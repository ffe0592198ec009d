"""Parsing shared by the subcommands: numbers and pi expressions, lists, models, targets."""

from __future__ import annotations

import argparse
import math
import re
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from kinopt._validate import FIGURE_SUFFIXES
from kinopt.errors import KinoptError
from kinopt.models.planar import PlanarArm
from kinopt.models.protocol import KinematicModel
from kinopt.models.serial import SerialChain

_NUMBER = re.compile(
    r"^\s*(?P<sign>[+-])?\s*(?P<coef>\d+(?:\.\d*)?(?:[eE][+-]?\d+)?|\.\d+)?\s*\*?\s*"
    r"(?P<pi>pi)?\s*(?:/\s*(?P<den>\d+(?:\.\d*)?))?\s*$"
)


def parse_number(text: str) -> float:
    """Parse '0.5', '-2', 'pi', 'pi/2', '-3pi/4', '3*pi/4', '1e-3' into a float.

    Raises KinoptError for anything else (no eval is ever done).
    """
    m = _NUMBER.match(text)
    if m is None or (m["coef"] is None and m["pi"] is None):
        raise KinoptError(f"not a number or pi expression: {text!r} (try 1.5, pi/2, -3pi/4)")
    value = float(m["coef"]) if m["coef"] is not None else 1.0
    if m["pi"]:
        value *= math.pi
    if m["den"] is not None:
        den = float(m["den"])
        if den == 0.0:
            raise KinoptError(f"division by zero in {text!r}")
        value /= den
    return -value if m["sign"] == "-" else value


def wrote(path: Any) -> None:
    """Say on stderr where a file was written (stdout may be --json)."""
    print(f"kinopt: wrote {path}", file=sys.stderr)


def figure_file(text: str) -> str:
    """An argparse type: a picture's file name, refused before any solve unless it ends in
    .png, .svg or .pdf."""
    if Path(text).suffix.lower() not in FIGURE_SUFFIXES:
        raise argparse.ArgumentTypeError(f"must end in .png, .svg or .pdf, got {text!r}")
    return text


def gif_file(text: str) -> str:
    """An argparse type: an animation's file name, refused before any solve unless it ends
    in .gif."""
    if Path(text).suffix.lower() != ".gif":
        raise argparse.ArgumentTypeError(f"must end in .gif, got {text!r}")
    return text


def parse_list(text: str, name: str, size: int | None = None) -> list[float]:
    """Parse a comma-separated list of numbers / pi expressions, naming the option on error."""
    try:
        values = [parse_number(part) for part in text.split(",")]
    except KinoptError as exc:
        raise KinoptError(f"{name}: {exc}") from None
    if size is not None and len(values) != size:
        raise KinoptError(
            f"{name} needs {size} comma-separated values, got {len(values)}: {text!r}"
        )
    return values


def add_model_options(p: argparse.ArgumentParser, *, restarts: int | None = 8) -> None:
    """--lengths (a planar arm) or --urdf/--base/--tip (a chain of a URDF), and --restarts."""
    p.add_argument("--lengths", help="planar arm: link lengths [m], e.g. 3,2,1,1")
    p.add_argument("--urdf", help="URDF file of a spatial robot")
    p.add_argument("--base", help="URDF: base link of the chain")
    p.add_argument("--tip", help="URDF: tip link of the chain")
    p.add_argument(
        "--restarts",
        type=int,
        default=restarts,
        help="most random restarts per target"
        + (" (default: as many as --time-budget allows)" if restarts is None else ""),
    )


def model_from_args(args: argparse.Namespace) -> KinematicModel:
    """The planar arm of --lengths or the chain of --urdf/--base/--tip."""
    if args.urdf:
        if not (args.base and args.tip):
            raise KinoptError("--urdf needs --base LINK and --tip LINK")
        return SerialChain.from_urdf(args.urdf, base_link=args.base, tip_link=args.tip)
    if not args.lengths:
        raise KinoptError("give --lengths (planar arm) or --urdf, --base, --tip (spatial chain)")
    return PlanarArm(parse_list(args.lengths, "--lengths"))


def is_planar(model: KinematicModel) -> bool:
    """True for a model whose targets are 2-D positions."""
    return model.target_kind(None).shape == (2,)


def load_targets(path: str) -> np.ndarray:
    """Targets from .npy, .npz (array 'targets') or .csv."""
    p = Path(path)
    if not p.is_file():
        raise KinoptError(f"--targets file not found: {path}")
    try:
        if p.suffix == ".npy":
            return np.asarray(np.load(p, allow_pickle=False), dtype=float)
        if p.suffix == ".npz":
            with np.load(p, allow_pickle=False) as data:
                return np.asarray(data["targets"], dtype=float)
        if p.suffix == ".csv":
            return np.loadtxt(p, delimiter=",", ndmin=2)
    except (ValueError, KeyError, OSError) as exc:
        raise KinoptError(f"could not read --targets {path}: {exc}") from exc
    raise KinoptError(f"--targets must be .npy, .npz (array 'targets') or .csv, got {path}")


# Options whose values may start with '-' (negative numbers, '-3pi/4,3pi/4').
NUMERIC_OPTIONS = (
    "--x",
    "--y",
    "--z",
    "--target",
    "--q0",
    "--start",
    "--goal",
    "--lower",
    "--upper",
    "--limits",
    "--position",
    "--wxyz",
    "--obstacle",
    "--obstacle-velocity",
)


def join_negative_values(argv: Sequence[str]) -> list[str]:
    """Turn ``--limits -3pi/4,3pi/4`` into ``--limits=-3pi/4,3pi/4`` so argparse accepts it."""
    out: list[str] = []
    it = iter(argv)
    for tok in it:
        if tok in NUMERIC_OPTIONS:
            nxt = next(it, None)
            if nxt is None:
                out.append(tok)
            elif nxt.startswith("-") and not nxt.startswith("--"):
                out.append(f"{tok}={nxt}")
            else:
                out.extend((tok, nxt))
        else:
            out.append(tok)
    return out


def add_scene_options(p: argparse.ArgumentParser) -> None:
    """--scene, --margin and --link-radius (collision avoidance)."""
    p.add_argument("--scene", metavar="FILE", help="scene of obstacles to keep clear of (JSON, "
                   "or MoveIt planning-scene YAML)")  # fmt: skip
    p.add_argument("--margin", type=float, default=0.01,
                   help="clearance from the obstacles [m] (default 0.01)")  # fmt: skip
    p.add_argument("--link-radius", type=float, default=0.0,
                   help="planar arm: the links' capsule radius [m] (default 0)")  # fmt: skip


def scene_options(args: argparse.Namespace, model: Any) -> dict[str, Any]:
    """The solver options of --scene (empty without it)."""
    if not args.scene:
        return {}
    from kinopt.collision import PlanarBodies, Scene

    out: dict[str, Any] = {"scene": Scene.load(args.scene), "margin": args.margin}
    if isinstance(model, PlanarArm):
        out["collision"] = PlanarBodies(model, args.link_radius)
    return out
