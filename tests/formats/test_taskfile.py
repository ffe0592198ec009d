"""Task files (kinopt.formats.taskfile) and ``kinopt solve``: output, exit codes, errors."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from robots import ROBOTS_DIR

from kinopt import KinoptError
from kinopt.cli import main
from kinopt.formats.taskfile import load_task_file

SOLE = "[[0.1, 0.05, 0], [0.1, -0.05, 0], [-0.1, 0.05, 0], [-0.1, -0.05, 0]]"


def _talos_file(tmp_path: Path, hand: str = "[0.45, 0.35, 0.9]", extra: str = "") -> Path:
    text = f"""
urdf = "{ROBOTS_DIR / "talos_data/robots/talos_reduced.urdf"}"
floating_base = true
srdf = "{ROBOTS_DIR / "talos_data/srdf/talos.srdf"}"
q0 = "half_sitting"
{extra}
[options]
tol = 1e-6
rotation_tol = 1e-5

[[levels]]
[[levels.tasks]]
type = "frame"
frame = "left_sole_link"
hold = true
[[levels.tasks]]
type = "frame"
frame = "right_sole_link"
hold = true
[[levels.tasks]]
type = "com_polygon"
margin = 0.02
soles = {{ left_sole_link = {SOLE}, right_sole_link = {SOLE} }}

[[levels]]
[[levels.tasks]]
type = "frame"
frame = "gripper_left_base_link"
position = {hand}
mode = "position"
name = "left hand"

[[levels]]
[[levels.tasks]]
type = "posture"
"""
    path = tmp_path / "talos.toml"
    path.write_text(text)
    return path


def test_a_task_file_loads_its_robot_start_and_levels(tmp_path) -> None:
    spec = load_task_file(_talos_file(tmp_path))
    assert spec.robot.floating_base and spec.q0[2] == pytest.approx(1.01927)
    assert [[t.name for t in level] for level in spec.levels] == [
        ["pose:left_sole_link", "pose:right_sole_link", "com_polygon"],
        ["left hand"],
        ["posture"],
    ]
    assert spec.options == {"tol": 1e-6, "rotation_tol": 1e-5}


def test_solve_prints_each_task_and_plots(tmp_path, capsys) -> None:
    plot = tmp_path / "talos.png"
    assert main(["solve", str(_talos_file(tmp_path)), "--plot", str(plot)]) == 0
    out = capsys.readouterr().out
    assert "all targets met" in out and "level 1  left hand" in out
    assert plot.stat().st_size > 10_000


def test_solve_json_and_an_unreachable_hand_exits_1(tmp_path, capsys) -> None:
    path = _talos_file(tmp_path, hand="[2.5, 0.35, 0.9]")
    assert main(["solve", str(path), "--json"]) == 1
    out = json.loads(capsys.readouterr().out)
    assert out["success"] is False and out["infeasible_levels"] == [1]
    assert out["errors"]["pose:left_sole_link"]["position"] < 1e-6  # the feet stay


@pytest.mark.parametrize(
    ("extra", "replace", "match"),
    [
        ("colour = 1", None, "unknown keys \\['colour'\\]"),
        ("", ('type = "posture"', 'type = "dance"'), "type must be frame, posture"),
        ("", ('frame = "left_sole_link"', 'frame = "left_foot"'), "frames: "),
        ("", ("hold = true", "hold = true\nspeed = 3"), "levels\\[0\\].tasks\\[0\\]: .*speed"),
        ("", ('q0 = "half_sitting"', 'q0 = "dancing"'), "states: "),
        ("", ("margin = 0.02", "margin = -1"), "margin must be"),
        ("", ("tol = 1e-6", "tol = 0"), "tol must be a finite number > 0"),
        ("", ("urdf = ", "# urdf = "), "give robot = <name> \\(kinopt.robots\\) or urdf = <file>"),
    ],
)
def test_bad_task_files_exit_2_naming_the_key(tmp_path, capsys, extra, replace, match) -> None:
    path = _talos_file(tmp_path, extra=extra)
    if replace is not None:
        path.write_text(path.read_text().replace(*replace, 1))
    assert main(["solve", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1
    assert re.search(match, err), err


def test_unreadable_and_malformed_files(tmp_path) -> None:
    with pytest.raises(KinoptError, match="cannot be read"):
        load_task_file(tmp_path / "missing.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("urdf = [")
    with pytest.raises(KinoptError, match="not valid TOML"):
        load_task_file(bad)


def test_solve_with_a_scene_adds_a_collision_level(tmp_path, capsys) -> None:
    panda = tmp_path / "panda.toml"
    panda.write_text(f"""
urdf = "{ROBOTS_DIR / "panda_description/urdf/panda.urdf"}"
q0 = [0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.8, 0.02]

[[levels]]
[[levels.tasks]]
type = "frame"
frame = "panda_hand_tcp"
position = [0.45, 0.0, 0.3]
mode = "position"
name = "hand"
""")
    scene = tmp_path / "scene.json"
    scene.write_text(json.dumps({"obstacles": [
        {"type": "sphere", "center": [0.45, 0.0, 0.12], "radius": 0.1},
        {"type": "halfspace", "normal": [0, 0, 1], "offset": -0.01},
    ]}))  # fmt: skip
    assert main(["solve", str(panda), "--scene", str(scene), "--margin", "0.01", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["success"] and out["errors"]["collision"]["distance"] >= 0.01
    assert out["errors"]["hand"]["position"] < 1e-9
    assert main(["solve", str(panda), "--scene", str(tmp_path / "missing.json")]) == 2


def test_mpc_of_a_task_file_follows_a_hand_with_the_feet_held(tmp_path, capsys) -> None:
    spec = load_task_file(_talos_file(tmp_path))
    hand = spec.robot.frame_pose(spec.q0, "gripper_left_base_link")[:3, 3]
    path = _talos_file(tmp_path, hand=str(hand.tolist()))
    args = ["mpc", "--tasks", str(path), "--follow", "left hand", "--radius", "0.05",
            "--speed", "0.1", "--ticks", "60", "--time-budget", "none", "--json"]  # fmt: skip
    assert main(args) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["safe_stops"] == 0 and out["limit_violations"] == 0
    assert out["hard_error"] <= 1e-6 and out["rms_position"] <= 1e-3


@pytest.mark.parametrize(
    ("flags", "match"),
    [
        (["--follow", "right hand"], "no task named 'right hand'"),
        (["--follow", "posture"], "a frame task must follow"),
        ([], "--tasks needs --follow"),
        (["--follow", "left hand", "--gif", "x.gif"], "--gif does not go with --tasks"),
    ],
)
def test_mpc_of_a_task_file_bad_input_exits_2(tmp_path, capsys, flags, match) -> None:
    assert main(["mpc", "--tasks", str(_talos_file(tmp_path)), *flags]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and re.search(match, err), err


def test_mpc_follow_needs_a_task_file(capsys) -> None:
    assert main(["mpc", "--lengths", "1,1", "--follow", "hand"]) == 2
    assert "--follow needs --tasks" in capsys.readouterr().err


def test_a_binary_task_file_is_refused_by_name(tmp_path: Path) -> None:
    path = tmp_path / "stack.toml"
    path.write_bytes(b"\xff\xfe\x00urdf")
    with pytest.raises(KinoptError, match=r"task file '.*stack.toml' is not a text file"):
        load_task_file(path)
