"""Robot files to start from: the URDFs of example-robot-data, by name.

``pip install example-robot-data`` installs the URDFs and meshes of some forty robots, but no
Python module to find them by (they sit under ``site-packages/cmeel.prefix/share/``). This
module finds them::

    kinopt.robots.path("panda")      # Path of panda.urdf
    kinopt.robots.chain("ur5")       # the SerialChain from base_link to tool0
    kinopt.robots.names()            # the names known here
    kinopt.robots.serial_chains()    # every 6- and 7-joint chain in the whole collection

Each name gives a URDF file and, where it is an arm, the base and tip links of its chain.
"""

from __future__ import annotations

from importlib import metadata
from pathlib import Path
from typing import NamedTuple

from kinopt.errors import KinoptError
from kinopt.models.serial import SerialChain

__all__ = ["ROBOTS", "RobotFile", "chain", "directory", "names", "path", "serial_chains", "srdf"]


class RobotFile(NamedTuple):
    """A URDF of example-robot-data (relative to its ``robots/`` folder), for an arm the
    links its chain runs between (empty for a whole robot), and its SRDF (empty where the
    data has none)."""

    urdf: str
    base_link: str = ""
    tip_link: str = ""
    srdf: str = ""


ROBOTS: dict[str, RobotFile] = {
    "panda": RobotFile("panda_description/urdf/panda.urdf", "panda_link0", "panda_hand_tcp",
                       "panda_description/srdf/panda.srdf"),
    "ur3": RobotFile("ur_description/urdf/ur3_robot.urdf", "base_link", "tool0"),
    "ur5": RobotFile("ur_description/urdf/ur5_robot.urdf", "base_link", "tool0",
                     "ur_description/srdf/ur5.srdf"),
    "ur10": RobotFile("ur_description/urdf/ur10_robot.urdf", "base_link", "tool0"),
    "kinova": RobotFile("kinova_description/robots/kinova.urdf", "j2s6s200_link_base",
                        "j2s6s200_end_effector", "kinova_description/srdf/kinova.srdf"),
    "xarm7": RobotFile("xarm_description/urdf/xarm7.urdf", "link_base", "link_eef",
                       "xarm_description/srdf/xarm7.srdf"),
    "z1": RobotFile("z1_description/urdf/z1.urdf", "link00", "link06",
                    "z1_description/srdf/z1.srdf"),
    "talos": RobotFile("talos_data/robots/talos_reduced.urdf", srdf="talos_data/srdf/talos.srdf"),
    "g1": RobotFile("g1_description/urdf/g1_29dof_rev_1_0.urdf"),
}  # fmt: skip

_INSTALL = "pip install example-robot-data"


def directory() -> Path:
    """The ``robots/`` folder of the installed example-robot-data."""
    try:
        files = metadata.files("example-robot-data") or []
    except metadata.PackageNotFoundError:
        raise KinoptError(f"example-robot-data is not installed ({_INSTALL})") from None
    for f in files:
        if str(f).endswith("panda_description/urdf/panda.urdf"):
            return Path(str(f.locate())).parents[2]
    raise KinoptError(f"example-robot-data is installed without its URDF files ({_INSTALL})")


def names() -> list[str]:
    """The robot names :func:`path` knows."""
    return list(ROBOTS)


def _entry(name: str) -> RobotFile:
    if name not in ROBOTS:
        raise KinoptError(f"name must be one of {names()}, got {name!r}")
    return ROBOTS[name]


def path(name: str) -> Path:
    """The URDF file of robot ``name`` (one of :func:`names`)."""
    return directory() / _entry(name).urdf


def srdf(name: str) -> Path:
    """The SRDF file of robot ``name`` (its named states, its disabled collision pairs)."""
    entry = _entry(name)
    if not entry.srdf:
        with_srdf = [k for k, v in ROBOTS.items() if v.srdf]
        raise KinoptError(f"example-robot-data has no SRDF for {name!r}; robots with one: "
                          f"{with_srdf}")  # fmt: skip
    return directory() / entry.srdf


def chain(name: str) -> SerialChain:
    """The arm ``name``'s :class:`~kinopt.SerialChain`, from its base link to its tip."""
    entry = _entry(name)
    if not entry.base_link:
        raise KinoptError(f"{name!r} is a whole robot, not an arm: load it with "
                          f"kinopt.Robot.from_urdf(kinopt.robots.path({name!r}))")  # fmt: skip
    return SerialChain.from_urdf(path(name), base_link=entry.base_link, tip_link=entry.tip_link)


def serial_chains(joints: tuple[int, ...] = (6, 7)) -> list[RobotFile]:
    """Every serial chain of example-robot-data with a number of movable joints in
    ``joints``: root link to a leaf link of each URDF (chains with mimic joints left out),
    one per distinct sequence of joints (leaves hanging off the same last joint give one),
    as RobotFiles (the URDF relative to :func:`directory`, the base and tip links)."""
    import xml.etree.ElementTree as ET

    root_dir = directory()
    found: dict[tuple[str, ...], RobotFile] = {}
    for file in sorted(root_dir.glob("**/*.urdf")):
        try:
            root = ET.parse(file).getroot()
        except ET.ParseError:
            continue
        parent: dict[str, tuple[str, str, str, bool]] = {}
        for j in root.findall("joint"):
            child, above = j.find("child"), j.find("parent")
            if child is None or above is None:
                continue
            mimic = j.find("mimic") is not None
            parent[str(child.get("link"))] = (str(above.get("link")), str(j.get("type")),
                                              str(j.get("name")), mimic)  # fmt: skip
        inner = {up for up, _, _, _ in parent.values()}
        for leaf in (str(link.get("name")) for link in root.findall("link")):
            if leaf in inner:
                continue
            moving: list[str] = []
            mimic, link = False, leaf
            while link in parent:
                up, kind, name, is_mimic = parent[link]
                if kind in ("revolute", "continuous", "prismatic"):
                    moving.append(name)
                mimic, link = mimic or is_mimic, up
            key = (file.stem, *moving)
            if len(moving) in joints and not mimic and key not in found:
                found[key] = RobotFile(str(file.relative_to(root_dir)), link, leaf)
    return list(found.values())
