"""kinopt.robots: example-robot-data's URDFs by name, and clear errors where they are not."""

from __future__ import annotations

from importlib import metadata

import pytest

import kinopt
from kinopt.errors import KinoptError


def test_every_name_is_an_installed_urdf() -> None:
    for name in kinopt.robots.names():
        assert kinopt.robots.path(name).is_file(), name
        if kinopt.robots.ROBOTS[name].srdf:
            assert kinopt.robots.srdf(name).is_file(), name


def test_an_srdf_is_found_by_name_and_its_states_load() -> None:
    talos = kinopt.Robot.from_urdf(kinopt.robots.path("talos"), floating_base=True)
    q = talos.srdf_configuration(kinopt.robots.srdf("talos"), "half_sitting")
    assert q.shape == (talos.nq,) and q[2] > 1.0  # (the base standing, a metre up)
    with pytest.raises(KinoptError, match=r"no SRDF for 'g1'; robots with one: \['panda'"):
        kinopt.robots.srdf("g1")


def test_an_arm_is_a_chain_and_a_whole_robot_is_refused_as_one() -> None:
    panda = kinopt.robots.chain("panda")
    assert panda.n == 7 and panda.joint_names[0] == "panda_joint1"
    with pytest.raises(KinoptError, match=r"whole robot.*Robot.from_urdf"):
        kinopt.robots.chain("talos")
    assert kinopt.Robot.from_urdf(kinopt.robots.path("g1")).nq > 20


def test_an_unknown_name_lists_the_known_ones() -> None:
    with pytest.raises(KinoptError, match=r"name must be one of \['panda', 'ur3'"):
        kinopt.robots.path("pandas")


def test_without_example_robot_data_the_error_says_what_to_install(monkeypatch) -> None:
    def missing(name: str) -> None:
        raise metadata.PackageNotFoundError(name)

    monkeypatch.setattr(metadata, "files", missing)
    with pytest.raises(KinoptError, match="pip install example-robot-data"):
        kinopt.robots.path("panda")
