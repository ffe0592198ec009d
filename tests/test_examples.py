"""kinopt.examples: every shipped example file loads and does what its description says;
``kinopt examples`` copies them; a task file may name its robot through kinopt.robots."""

from __future__ import annotations

import numpy as np
import pytest

import kinopt
from kinopt import examples
from kinopt.cli import main
from kinopt.errors import KinoptError
from kinopt.formats.taskfile import load_task_file


def test_the_scenes_and_the_poses_load() -> None:
    assert examples.names() == ["panda_poses.npy", "panda_scene.json", "planar_scene.json",
                                "talos_hands.toml"]  # fmt: skip
    assert len(kinopt.Scene.load(examples.path("panda_scene.json"))) == 3
    assert len(kinopt.Scene.load(examples.path("planar_scene.json"))) == 1
    poses = np.load(examples.path("panda_poses.npy"))
    assert poses.shape == (100, 4, 4) and np.isfinite(poses).all()
    panda = kinopt.robots.chain("panda")
    batch = kinopt.IKSolver(panda, time_budget=None, restarts=20).solve_batch(poses[:10])
    assert batch.success.all()  # (reachable: FK of random configurations)
    with pytest.raises(KinoptError, match=r"name must be one of \['panda_poses.npy'"):
        examples.path("scene.json")


def test_the_task_file_names_its_robot_and_solves() -> None:
    spec = load_task_file(examples.path("talos_hands.toml"))
    assert spec.robot.nq == 39 and spec.urdf == kinopt.robots.path("talos")
    assert spec.srdf == kinopt.robots.srdf("talos") and spec.q0[2] > 1.0  # half_sitting
    res = kinopt.solve_tasks(spec.robot, spec.levels, q0=spec.q0, **spec.options)
    assert res.success and res.errors["left hand"]["position"] <= 1e-6


def test_a_task_file_gives_a_robot_or_a_urdf(tmp_path) -> None:
    text = examples.path("talos_hands.toml").read_text()
    both = tmp_path / "both.toml"
    both.write_text('urdf = "talos_reduced.urdf"\n' + text)
    with pytest.raises(KinoptError, match=r"robot = <name> .* or urdf = <file>, one of the two"):
        load_task_file(both)
    unknown = tmp_path / "unknown.toml"
    unknown.write_text(text.replace('robot = "talos"', 'robot = "atlas"'))
    with pytest.raises(KinoptError, match=r"name must be one of \['panda'"):
        load_task_file(unknown)


def test_the_command_copies_them(tmp_path, capsys) -> None:
    assert main(["examples", "--out", str(tmp_path / "ex")]) == 0
    assert sorted(p.name for p in (tmp_path / "ex").iterdir()) == examples.names()
    assert capsys.readouterr().err.count("kinopt: wrote") == 4
    blocked = tmp_path / "file"
    blocked.write_text("")
    assert main(["examples", "--out", str(blocked / "sub")]) == 2
    assert "cannot be written" in capsys.readouterr().err
