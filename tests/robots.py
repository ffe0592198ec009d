"""Real robot models shipped by example-robot-data (a test dependency), with chains to test."""

from __future__ import annotations

from importlib import metadata
from pathlib import Path


def _robots_dir() -> Path:
    """The robots/ folder of the installed example-robot-data distribution (no Python module)."""
    for f in metadata.files("example-robot-data") or []:
        if str(f).endswith("panda_description/urdf/panda.urdf"):
            return Path(str(f.locate())).parents[2]
    raise RuntimeError("example-robot-data is installed without its URDF files")


ROBOTS_DIR = _robots_dir()

# name: (urdf relative path, base link, tip link)
CHAINS = {
    "panda": ("panda_description/urdf/panda.urdf", "panda_link0", "panda_hand_tcp"),
    "ur5": ("ur_description/urdf/ur5_robot.urdf", "base_link", "tool0"),
    "ur3": ("ur_description/urdf/ur3_robot.urdf", "base_link", "tool0"),
    "ur10": ("ur_description/urdf/ur10_robot.urdf", "base_link", "tool0"),
    "kinova": (
        "kinova_description/robots/kinova.urdf",
        "j2s6s200_link_base",
        "j2s6s200_end_effector",
    ),
    "xarm7": ("xarm_description/urdf/xarm7.urdf", "link_base", "link_eef"),
    "z1": ("z1_description/urdf/z1.urdf", "link00", "link06"),
    "talos_left_arm": ("talos_data/robots/talos_reduced.urdf", "torso_2_link", "arm_left_7_link"),
    "baxter_left_arm": ("baxter_description/urdf/baxter.urdf", "torso", "left_hand_link"),
    "tiago_torso_arm": ("tiago_description/robots/tiago.urdf", "base_link", "arm_tool_link"),
}


def urdf_path(name: str) -> Path:
    return ROBOTS_DIR / CHAINS[name][0]
