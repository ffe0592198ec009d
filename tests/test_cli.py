"""The kinopt command: output, exit codes, files."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

import kinopt
from kinopt.cli import main, parse_number
from kinopt.errors import KinoptError


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("1.5", 1.5),
        ("-2", -2.0),
        ("pi", math.pi),
        ("pi/2", math.pi / 2),
        ("-3pi/4", -0.75 * math.pi),
        ("3*pi/4", 0.75 * math.pi),
        ("1e-3", 1e-3),
        (".5", 0.5),
        ("2/4", 0.5),
    ],
)
def test_parse_number(text: str, value: float) -> None:
    assert parse_number(text) == pytest.approx(value)


@pytest.mark.parametrize("text", ["", "abc", "nan", "inf", "pi/0", "__import__('os')", "2pipi"])
def test_parse_number_refuses_garbage(text: str) -> None:
    with pytest.raises(KinoptError):
        parse_number(text)


def test_ik_success_prints_json_and_exits_0(capsys) -> None:
    code = main(
        ["ik", "--lengths", "3,2,1,1", "--target", "0,0", "--q0", "0.3,0.3,0.3,0.3", "--json"]
    )
    out = json.loads(capsys.readouterr().out)
    assert code == 0 and out["success"] and out["status"] == "converged"
    assert out["nit"] == len(out["history"]["f"]) - 1
    assert out["position_error"] < 1e-9


def test_ik_unreachable_exits_1(capsys) -> None:
    code = main(["ik", "--lengths", "1,1", "--target", "3,0"])
    assert code == 1
    assert "unreachable" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("argv", "match"),
    [
        (["ik", "--lengths", "1,-1", "--target", "1,0"], "lengths must all be > 0"),
        (["ik", "--lengths", "1,1", "--target", "1"], "--target needs 2"),
        (["ik", "--lengths", "1,1", "--target", "1,x"], "--target: not a number"),
        (["ik", "--lengths", "1,1", "--target", "1,0", "--q0", "0,0,0"], "--q0 needs 2"),
        (
            ["ik", "--lengths", "1,1", "--target", "1,0", "--lower", "1", "--upper", "0"],
            "lower must be <= upper",
        ),
        (["demo", "--out", "/proc/kinopt-nope"],
         "--out '/proc/kinopt-nope' cannot be made a folder"),
    ],
)
def test_bad_input_exits_2_with_one_line(argv, match, capsys, tmp_path, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert match in err and err.count("\n") == 1


def test_argparse_errors_exit_2(capsys) -> None:
    with pytest.raises(SystemExit) as info:
        main(["ik", "--method", "newton"])
    assert info.value.code == 2
    assert main(["ik", "--lengths", "1,1"]) == 2  # planar needs --target too
    assert "needs --lengths and --target" in capsys.readouterr().err


def test_ik_plot_writes_a_png_and_says_where(tmp_path: Path, capsys) -> None:
    out = tmp_path / "arm.png"
    assert main(["ik", "--lengths", "2,1", "--target", "1,1", "--plot", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert f"kinopt: wrote {out}" in capsys.readouterr().err


@pytest.mark.parametrize(
    ("argv", "match"),
    [
        (["ik", "--lengths", "1,1", "--target", "9,9", "--plot", "out.xyz"],
         "--plot: must end in .png"),
        (["ik", "--lengths", "1,1", "--target", "1,0", "--plot", "out.gif"],
         "--plot: must end in .png"),
        (["plan", "--lengths", "1,1", "--start", "0,0", "--target", "1,0", "--animate", "a.mp4"],
         "--animate: must end in .gif"),
        (["mpc", "--lengths", "1,1", "--gif", "run.png"], "--gif: must end in .gif"),
        (["reach", "--lengths", "1,1", "--plot", "map"], "--plot: must end in .png"),
        (["solve", "stack.toml", "--plot", "robot.jpg"], "--plot: must end in .png"),
        (["track", "--lengths", "1,1", "--plot", "t.txt"], "--plot: must end in .png"),
    ],
)  # fmt: skip
def test_a_picture_name_is_refused_before_any_solve(argv, match, capsys) -> None:
    """The file name's suffix is checked as the arguments are read (exit 2), not after a
    solve that may take seconds (the targets here are never even read)."""
    with pytest.raises(SystemExit) as info:
        main(argv)
    assert info.value.code == 2
    assert match in capsys.readouterr().err


def test_demo_writes_its_figures(tmp_path: Path, capsys) -> None:
    argv = ["demo", "--out", str(tmp_path), "--samples", "60", "--plan-restarts", "9"]
    assert main([*argv, "--basin-samples", "30"]) == 0
    text = capsys.readouterr().out
    for name in (
        "ik_solution.png",
        "convergence.png",
        "convexity.png",
        "census.png",
        "plan_joints.png",
        "plan_outer_loop.png",
        "plan_motion.gif",
        "ur5_solutions.png",
    ):
        assert (tmp_path / name).stat().st_size > 10_000
    assert "bfgs" in text and "nearest true solution" in text and "census" in text
    assert "equivalence theorem" in text and "misses the target" in text
    assert "8 exact solutions" in text and "every solution LM found is one" in text


def test_plan_json_plot_and_animation(tmp_path: Path, capsys) -> None:
    png, gif = tmp_path / "joints.png", tmp_path / "motion.gif"
    argv = [
        "plan",
        "--lengths",
        "3,2,2",
        "--start",
        "pi/2,pi/2,pi/2",
        "--target",
        "2,1",
        "--stages",
        "5",
        "--limits",
        "-3pi/4,3pi/4",
        "--restarts",
        "3",
        "--json",
        "--plot",
        str(png),
        "--animate",
        str(gif),
    ]
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["success"] and len(out["velocities"]) == 5 and len(out["path"]) == 6
    assert out["constraint_violation"] <= 1e-10
    assert png.read_bytes()[:4] == b"\x89PNG" and gif.read_bytes()[:3] == b"GIF"


def test_plan_unreachable_exits_1_and_bad_start_exits_2(capsys) -> None:
    assert main(["plan", "--lengths", "1,1", "--start", "0,0.5", "--target", "3,0"]) == 1
    code = main(
        ["plan", "--lengths", "1,1", "--start", "3,0", "--target", "1,1", "--limits", "-1,1"]
    )
    assert code == 2
    assert "strictly inside the limits" in capsys.readouterr().err


def test_ik_urdf_pose_json_and_plot(tmp_path: Path, capsys) -> None:
    from robots import urdf_path

    png = tmp_path / "panda.png"
    argv = [
        "ik",
        "--urdf",
        str(urdf_path("panda")),
        "--base",
        "panda_link0",
        "--tip",
        "panda_hand_tcp",
        "--position",
        "0.4,0.1,0.5",
        "--wxyz",
        "0,1,0,0",
        "--method",
        "lm",
        "--json",
        "--plot",
        str(png),
    ]
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["success"] and out["rotation_error"] < 1e-9 and len(out["joint_names"]) == 7
    assert png.read_bytes()[:4] == b"\x89PNG"


def test_ik_urdf_analytic_prints_every_solution(tmp_path: Path, capsys) -> None:
    from robots import urdf_path

    argv = ["ik", "--urdf", str(urdf_path("ur5")), "--base", "base_link", "--tip", "tool0",
            "--position", "0.3,0.2,0.4", "--wxyz", "0,1,0,0", "--method", "analytic"]  # fmt: skip
    assert main([*argv, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["success"] and out["method"] == "analytic" and out["position_error"] <= 1e-12
    assert len(out["solutions"]) >= 2 and out["solutions"][0] == out["q"]
    assert main(argv) == 0
    assert f"solutions       {len(out['solutions'])}, nearest q0 first" in capsys.readouterr().out
    # a planar arm has no decomposition to use: bad input, exit 2
    assert main(["ik", "--lengths", "1,1", "--target", "1,1", "--method", "analytic"]) == 2
    assert "SerialChain" in capsys.readouterr().err
    far = [*argv[:-5], "3,0,0", "--wxyz", "0,1,0,0", "--method", "analytic"]
    assert main(far) == 1  # (out of reach: the solve ran, no solution)
    capsys.readouterr()
    chain = kinopt.SerialChain.from_urdf(urdf_path("ur5"), base_link="base_link", tip_link="tool0")
    poses = tmp_path / "poses.npy"
    np.save(poses, np.array([chain.fk(np.full(6, 0.1 * k)) for k in range(1, 5)]))
    batch = ["batch", "--urdf", str(urdf_path("ur5")), "--base", "base_link", "--tip", "tool0",
             "--targets", str(poses), "--method", "analytic"]  # fmt: skip
    assert main(batch) == 0 and "100.00% of 4 targets solved" in capsys.readouterr().out


def test_ik_urdf_bad_link_exits_2(capsys) -> None:
    from robots import urdf_path

    argv = [
        "ik",
        "--urdf",
        str(urdf_path("ur5")),
        "--base",
        "base_link",
        "--tip",
        "nope",
        "--position",
        "0.4,0,0.3",
    ]
    assert main(argv) == 2
    assert "links: base_link" in capsys.readouterr().err
    assert main(["ik", "--target", "1,1"]) == 2


def test_reach_writes_map_and_heatmap(tmp_path: Path, capsys) -> None:
    import numpy as np

    out, png = tmp_path / "map.npz", tmp_path / "map.png"
    argv = [
        "reach",
        "--lengths",
        "1,1",
        "--x",
        "-2.2,2.2,21",
        "--y",
        "-2.2,2.2,21",
        "--quantity",
        "iterations",
        "--out",
        str(out),
        "--plot",
        str(png),
    ]
    assert main(argv) == 0
    data = np.load(out)
    assert data["success"].shape == (1, 21, 21) and data["success"][0, 10, 10]
    assert not data["success"][0, 0, 0]  # the corner (-2.2, -2.2) is beyond the reach 2
    assert png.read_bytes()[:4] == b"\x89PNG"
    assert "cells reached" in capsys.readouterr().out


def test_batch_from_files(tmp_path: Path, capsys) -> None:
    import numpy as np

    targets = tmp_path / "t.npy"
    np.save(targets, np.array([[1.0, 1.0], [0.2, 0.3], [5.0, 0.0]]))
    out = tmp_path / "r.csv"
    assert main(["batch", "--lengths", "1,1", "--targets", str(targets), "--out", str(out)]) == 1
    rows = np.loadtxt(out, delimiter=",", skiprows=1)
    assert rows.shape == (3, 7) and rows[:, 2].tolist() == [1.0, 1.0, 0.0]
    bad = tmp_path / "bad.npy"
    np.save(bad, np.zeros((3, 5)))
    assert main(["batch", "--lengths", "1,1", "--targets", str(bad)]) == 2
    assert main(["batch", "--lengths", "1,1", "--targets", str(tmp_path / "none.npy")]) == 2
    assert "targets" in capsys.readouterr().err


def test_track_circle(tmp_path: Path, capsys) -> None:
    png = tmp_path / "track.png"
    assert (
        main(
            [
                "track",
                "--lengths",
                "3,2,1,1",
                "--radius",
                "0.5",
                "--steps",
                "100",
                "--plot",
                str(png),
            ]
        )
        == 0
    )
    assert "0 lost" in capsys.readouterr().out and png.stat().st_size > 10_000


def test_version_and_help_speak_to_users(capsys) -> None:
    import kinopt

    with pytest.raises(SystemExit) as done:
        main(["--version"])
    assert done.value.code == 0
    assert capsys.readouterr().out.strip() == f"kinopt {kinopt.__version__}"
    with pytest.raises(SystemExit):
        main(["--help"])
    text = capsys.readouterr().out
    assert text.startswith("usage: kinopt")
    assert "inverse kinematics" in text and "exit codes" in text
    for command in ("ik", "plan", "batch", "track", "reach", "demo"):
        assert command in text
    with pytest.raises(SystemExit):
        main(["ik", "--help"])
    assert "Find joint angles" in capsys.readouterr().out


def test_plan_json_reports_the_search(capsys) -> None:
    argv = ["plan", "--lengths", "3,2,2", "--start", "pi/2,pi/2,pi/2", "--target", "2,1"]
    assert main([*argv, "--stages", "4", "--limits", "-3pi/4,3pi/4", "--time-budget", "none",
                 "--json"]) == 0  # fmt: skip
    out = json.loads(capsys.readouterr().out)
    assert out["attempts"] >= 2 and out["energy_range"][0] == pytest.approx(out["energy"])
    assert main([*argv, "--restarts", "0", "--json"]) == 0
    single = json.loads(capsys.readouterr().out)
    assert single["attempts"] == 1 and "other starts may find" in single["message"]


SCENE = {"obstacles": [{"type": "sphere", "center": [2.5, 1.5, 0.0], "radius": 0.6}]}


def test_ik_and_plan_with_a_scene(tmp_path: Path, capsys) -> None:
    scene = tmp_path / "scene.json"
    scene.write_text(json.dumps(SCENE))
    common = ["--lengths", "1,1,1,1,1", "--target", "1,3", "--scene", str(scene),
              "--margin", "0.05", "--link-radius", "0.05"]  # fmt: skip
    assert main(["ik", *common, "--json", "--plot", str(tmp_path / "ik.png")]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["success"] and out["closest"]["distance"] >= 0.05
    assert (tmp_path / "ik.png").stat().st_size > 0
    gif = tmp_path / "plan.gif"
    code = main(["plan", "--start", "0,0,0,0,0", "--stages", "16", "--restarts", "0", *common[2:],
                 "--lengths", "1,1,1,1,1", "--animate", str(gif)])  # fmt: skip
    assert code == 0
    assert "closest" in capsys.readouterr().out and gif.stat().st_size > 0


def test_bad_scene_file_exits_2(tmp_path: Path, capsys) -> None:
    bad = tmp_path / "bad.json"
    bad.write_text('{"obstacles": [{"type": "sphere", "center": [1, 2]}]}')
    code = main(["ik", "--lengths", "1,1", "--target", "1,1", "--scene", str(bad)])
    assert code == 2
    assert "obstacle" in capsys.readouterr().err
    assert main(["ik", "--lengths", "1,1", "--target", "1,1", "--scene", str(tmp_path / "no")]) == 2
