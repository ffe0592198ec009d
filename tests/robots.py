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
    """(urdf relative path, base link, tip link) of every serial chain in example-robot-data
    with 6 or 7 movable joints (root link to a leaf link; chains with mimic joints left out),
    one per distinct sequence of joints (leaves hanging off the same last joint give one)."""
    import xml.etree.ElementTree as ET

    found: dict[tuple[str, ...], tuple[str, str, str]] = {}
    for path in sorted(ROBOTS_DIR.glob("**/*.urdf")):
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError:
            continue
        parent: dict[str, tuple[str, str, str, bool]] = {}
        for j in root.findall("joint"):
            child, up = j.find("child"), j.find("parent")
            if child is None or up is None:
                continue
            mimic = j.find("mimic") is not None
            parent[str(child.get("link"))] = (str(up.get("link")), str(j.get("type")),
                                              str(j.get("name")), mimic)  # fmt: skip
        links = [str(link.get("name")) for link in root.findall("link")]
        inner = {up for up, _, _, _ in parent.values()}
        for leaf in links:
            if leaf in inner:
                continue
            names: list[str] = []
            mimic, link = False, leaf
            while link in parent:
                up, kind, name, is_mimic = parent[link]
                if kind in ("revolute", "continuous", "prismatic"):
                    names.append(name)
                mimic, link = mimic or is_mimic, up
            key = (path.stem, *names)
            if len(names) in (6, 7) and not mimic and key not in found:
                found[key] = (str(path.relative_to(ROBOTS_DIR)), link, leaf)
    return list(found.values())
