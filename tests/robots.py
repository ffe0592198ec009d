"""Real robot models shipped by example-robot-data (a test dependency), with chains to test."""

from __future__ import annotations

from pathlib import Path

from kinopt import robots

ROBOTS_DIR = robots.directory()

# name: (urdf relative path, base link, tip link): kinopt.robots' arms, and more test chains
CHAINS = {
    **{name: (entry.urdf, entry.base_link, entry.tip_link)
       for name, entry in robots.ROBOTS.items() if entry.base_link},
    "talos_left_arm": ("talos_data/robots/talos_reduced.urdf", "torso_2_link", "arm_left_7_link"),
    "baxter_left_arm": ("baxter_description/urdf/baxter.urdf", "torso", "left_hand_link"),
    "tiago_torso_arm": ("tiago_description/robots/tiago.urdf", "base_link", "arm_tool_link"),
}


def urdf_path(name: str) -> Path:
    return ROBOTS_DIR / CHAINS[name][0]


def six_and_seven_joint_chains() -> list[tuple[str, str, str]]:
    """(urdf relative path, base link, tip link) of every 6- and 7-joint serial chain in
    example-robot-data (:func:`kinopt.robots.serial_chains`)."""
    return [(c.urdf, c.base_link, c.tip_link) for c in robots.serial_chains((6, 7))]
