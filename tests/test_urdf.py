"""URDF loading (kinopt.models.urdf): chains by link names, limits, kinds, clear errors."""

from __future__ import annotations

import numpy as np
import pytest
from robots import CHAINS, urdf_path

from kinopt import KinoptError, KinoptWarning, Robot, SerialChain


def _chain(name: str) -> SerialChain:
    _, base, tip = CHAINS[name]
    return SerialChain.from_urdf(urdf_path(name), base_link=base, tip_link=tip)


MIMIC_URDF = """<robot name="m">
  <link name="a"/><link name="b"/><link name="c"/>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="j1"/></joint>
</robot>"""


def test_urdf_metadata() -> None:
    chain = _chain("panda")
    assert chain.n == 7 and chain.joint_names[0] == "panda_joint1"
    np.testing.assert_allclose(chain.lower[3], -3.0718)
    kinova = _chain("kinova")
    assert kinova.kinds.count("continuous") == 3
    assert np.isinf(kinova.lower[kinova.continuous]).all()
    tiago = _chain("tiago_torso_arm")
    assert tiago.kinds[0] == "prismatic" and tiago.joint_names[0] == "torso_lift_joint"


def test_urdf_errors_are_clear() -> None:
    path = urdf_path("panda")
    with pytest.raises(KinoptError, match=r"tip_link 'hand' is not a link .*panda_link0"):
        SerialChain.from_urdf(path, base_link="panda_link0", tip_link="hand")
    with pytest.raises(KinoptError, match="is not an ancestor"):
        SerialChain.from_urdf(path, base_link="panda_leftfinger", tip_link="panda_rightfinger")
    with pytest.raises(KinoptError, match="mimic joints are not supported"):
        SerialChain.from_urdf(MIMIC_URDF, base_link="a", tip_link="c")
    assert SerialChain.from_urdf(MIMIC_URDF, base_link="a", tip_link="b").n == 1
    with pytest.raises(KinoptError, match="could not parse the URDF text as URDF"):
        SerialChain.from_urdf("<robot><link name='a'></robot>", base_link="a", tip_link="a")
    with pytest.raises(KinoptError, match="existing file or URDF XML"):
        SerialChain.from_urdf("/no/such/file.urdf", base_link="a", tip_link="b")


def test_a_chain_inside_a_humanoid_is_chosen_by_link_names() -> None:
    arm = _chain("talos_left_arm")
    assert arm.n == 7 and arm.joint_names[0].startswith("arm_left_1")
    assert np.isfinite(arm.lower).all() and (arm.lower < arm.upper).all()


def test_urdf_text_is_accepted_as_well_as_a_path() -> None:
    text = urdf_path("panda").read_text()
    a = SerialChain.from_urdf(text, base_link="panda_link0", tip_link="panda_hand_tcp")
    b = _chain("panda")
    q = np.linspace(-0.5, 0.5, 7)
    np.testing.assert_array_equal(a.fk(q), b.fk(q))


def test_a_file_that_is_not_urdf_is_one_clear_error_and_nothing_else(tmp_path, capfd) -> None:
    """yourdfpy logs the parse error and a retry before it fails: the error names the file
    and the real fault, and nothing else reaches stderr."""
    path = tmp_path / "notes.urdf"
    path.write_text("hello world\n")
    with pytest.raises(KinoptError, match=r"could not parse '.*notes.urdf' as URDF: Start tag"):
        SerialChain.from_urdf(path, base_link="a", tip_link="b")
    assert capfd.readouterr().err == ""


LIMITLESS = """<robot name="r"><link name="a"/><link name="b"/><link name="c"/><link name="d"/>
<joint name="free" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
<joint name="half" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 1 0"/>
  <limit upper="1.5" effort="1" velocity="1"/></joint>
<joint name="spin" type="continuous"><parent link="c"/><child link="d"/><axis xyz="0 0 1"/></joint>
</robot>"""


def test_a_revolute_joint_without_limits_cannot_move_as_the_specification_says() -> None:
    """The URDF specification (and Pinocchio) read a revolute joint's missing limit as 0:
    such a joint has no range, and a warning names it; a continuous joint is unbounded."""
    with pytest.warns(KinoptWarning, match=r"joint 'free' is revolute with no <limit>"):
        chain = SerialChain.from_urdf(LIMITLESS, base_link="a", tip_link="d")
    np.testing.assert_array_equal(chain.lower, [0.0, 0.0, -np.inf])
    np.testing.assert_array_equal(chain.upper, [0.0, 1.5, np.inf])
    with pytest.warns(KinoptWarning, match="a <limit> without lower"):
        robot = Robot.from_urdf(LIMITLESS)
    np.testing.assert_array_equal(robot.lower, chain.lower)
    np.testing.assert_array_equal(robot.upper, chain.upper)
