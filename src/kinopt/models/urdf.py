"""URDF loading through yourdfpy: pick the joint path between two links of the tree."""

from __future__ import annotations

import io
import logging
import warnings
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from kinopt.errors import KinoptError, KinoptWarning

if TYPE_CHECKING:
    from kinopt.models.serial import SerialChain

__all__ = ["chain_from_urdf", "joint_limits", "load_urdf", "urdf_velocity_limits"]


def load_urdf(source: str | Path) -> Any:
    """Parse a URDF (file path or XML text) with yourdfpy, without meshes; KinoptError if bad."""
    import yourdfpy

    text = str(source)
    is_xml = isinstance(source, str) and text.lstrip().startswith("<")
    if not is_xml and not Path(text).is_file():
        raise KinoptError(
            f"URDF source must be an existing file or URDF XML text, got {text[:80]!r}"
        )
    handle: Any = io.BytesIO(text.encode()) if is_xml else text
    # yourdfpy logs a parse error and retries another way before it fails; its first log
    # line names the real fault, so it goes into the error instead of onto stderr.
    logger = logging.getLogger("yourdfpy")
    said = _Said()
    logger.addHandler(said)
    propagate, logger.propagate = logger.propagate, False
    try:
        return yourdfpy.URDF.load(
            handle,
            build_scene_graph=False,
            load_meshes=False,
            build_collision_scene_graph=False,
            load_collision_meshes=False,
        )
    except Exception as exc:  # yourdfpy/lxml raise many types for malformed input
        why = said.lines[0] if said.lines else f"{type(exc).__name__}: {exc}"
        name = "the URDF text" if is_xml else repr(text)
        raise KinoptError(f"could not parse {name} as URDF: {why}") from exc
    finally:
        logger.removeHandler(said)
        logger.propagate = propagate


class _Said(logging.Handler):
    """Keeps the messages logged to it (yourdfpy's, while a URDF loads)."""

    def __init__(self) -> None:
        super().__init__(logging.WARNING)
        self.lines: list[str] = []

    def emit(self, record: logging.LogRecord) -> None:
        self.lines.append(record.getMessage())


def chain_from_urdf(
    cls: type[SerialChain], source: str | Path, *, base_link: str, tip_link: str
) -> SerialChain:
    """Build ``cls`` from the joints on the path base_link -> tip_link (see SerialChain)."""
    robot = load_urdf(source).robot
    links = [link.name for link in robot.links]
    for name, value in (("base_link", base_link), ("tip_link", tip_link)):
        if value not in links:
            raise KinoptError(
                f"{name} {value!r} is not a link of this URDF; links: {', '.join(links)}"
            )
    parent_joint = {j.child: j for j in robot.joints}
    path = []
    link = tip_link
    while link != base_link:
        joint = parent_joint.get(link)
        if joint is None:
            raise KinoptError(
                f"base_link {base_link!r} is not an ancestor of tip_link {tip_link!r}: the path "
                f"from the tip reaches the root {link!r}; choose links on one branch"
            )
        path.append(joint)
        link = joint.parent
    path.reverse()
    origins, axes, kinds, lower, upper, names = [], [], [], [], [], []
    pending = np.eye(4)
    for joint in path:
        origin = np.eye(4) if joint.origin is None else np.asarray(joint.origin, dtype=float)
        if joint.type == "fixed":
            pending = pending @ origin
            continue
        if joint.type not in ("revolute", "continuous", "prismatic"):
            raise KinoptError(
                f"joint {joint.name!r} has type {joint.type!r}; only revolute, continuous, "
                "prismatic and fixed joints can form a serial chain"
            )
        if joint.mimic is not None:
            raise KinoptError(
                f"joint {joint.name!r} mimics {joint.mimic.joint!r}; mimic joints are not "
                "supported in a chain (choose a tip_link before it)"
            )
        axis = np.array([1.0, 0.0, 0.0]) if joint.axis is None else np.asarray(joint.axis, float)
        origins.append(pending @ origin)
        pending = np.eye(4)
        axes.append(axis)
        kinds.append(joint.type)
        names.append(joint.name)
        lo, hi = joint_limits(joint)
        lower.append(lo)
        upper.append(hi)
    if not kinds:
        raise KinoptError(f"no moving joint between {base_link!r} and {tip_link!r}")
    chain = cls(
        np.array(origins),
        np.array(axes),
        kinds,
        lower=lower,
        upper=upper,
        tip=pending,
        joint_names=names,
        base_link=base_link,
        tip_link=tip_link,
    )
    if not (isinstance(source, str) and source.lstrip().startswith("<")):
        chain.urdf = Path(source)
    return chain


def joint_limits(joint: Any) -> tuple[float, float]:
    """The (lower, upper) position limits of a yourdfpy joint, as the URDF specification
    reads them: +-inf for a continuous joint; for a revolute or prismatic joint, its
    ``<limit>``'s lower and upper, each 0 where it is missing (the specification's default,
    and Pinocchio's), so that such a joint cannot move; a KinoptWarning names it."""
    if joint.type == "continuous":
        return -np.inf, np.inf
    limit = joint.limit
    lo = None if limit is None else limit.lower
    hi = None if limit is None else limit.upper
    if lo is None or hi is None:
        missing = "no <limit>" if limit is None else "a <limit> without " + " and ".join(
            name for name, v in (("lower", lo), ("upper", hi)) if v is None)
        message = (f"joint {joint.name!r} is {joint.type} with {missing}: the URDF "
                   "specification makes a missing limit 0, so it cannot move there (declare "
                   "the joint continuous if it turns freely)")  # fmt: skip
        warnings.warn(message, KinoptWarning, stacklevel=3)
    return float(lo or 0.0), float(hi or 0.0)


def urdf_velocity_limits(urdf: Any, joint_names: Any) -> np.ndarray:
    """The URDF's ``<limit velocity>`` of each named joint [rad/s or m/s]; KinoptError where a
    joint states none (a zero or missing limit)."""
    joints = {j.name: j for j in load_urdf(urdf).robot.joints}
    out = []
    for name in joint_names:
        limit = getattr(joints.get(name), "limit", None)
        v = getattr(limit, "velocity", None)
        if v is None or not v > 0:
            raise KinoptError(f"joint {name!r} states no velocity limit in {urdf}; give "
                              "--max-velocity")  # fmt: skip
        out.append(float(v))
    return np.array(out)
