"""The live viewer (kinopt.viewer) end to end in a real headless Chromium, driven by
Playwright: the page draws, a mouse drag of the gizmo moves the robot onto the dropped
target, nothing is requested from any host but 127.0.0.1, no console errors.

Chromium comes from Debian (``apt-get install -y chromium``; ``bash .ci/run`` installs it),
launched by path, so Playwright downloads nothing. Where it is missing these tests skip with
that hint, except under CI (``CI`` set), where a missing browser fails them.
"""

from __future__ import annotations

import io
import os
import shutil
from collections.abc import Iterator
from pathlib import Path
from typing import Any
from urllib.parse import urlparse

import numpy as np
import pytest
from robots import CHAINS, urdf_path

import kinopt
from kinopt.tasks import FrameTask
from kinopt.viewer import Viewer

CHROMIUM = shutil.which("chromium") or "/usr/lib/chromium/chromium"
# Software WebGL (SwiftShader); --disable-software-rasterizer would turn WebGL off.
CHROMIUM_ARGS = ["--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader"]
WAIT_MS = 600_000  # the longest wait for an event (a loaded machine), never a sleep


@pytest.fixture(scope="module")
def browser() -> Iterator[Any]:
    if not Path(CHROMIUM).exists():
        if os.environ.get("CI"):
            pytest.fail(f"Chromium is missing ({CHROMIUM}): apt-get install -y chromium")
        pytest.skip("Chromium is missing: apt-get install -y chromium (bash .ci/run does)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS)
        yield b
        b.close()


class Page:
    """A page on a viewer, with its requests to other hosts and its console errors."""

    def __init__(self, browser: Any, viewer: Viewer) -> None:
        self.foreign: list[str] = []
        self.errors: list[str] = []
        self.page = browser.new_page(viewport={"width": 900, "height": 700})
        self.page.route("**/*", self._guard)
        self.page.on("console", lambda m: self.errors.append(m.text) if m.type == "error" else None)
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.goto(viewer.url)
        self.page.wait_for_function("window.kinopt && window.kinopt.drawn", timeout=WAIT_MS)

    def _guard(self, route: Any) -> None:
        if urlparse(route.request.url).hostname != "127.0.0.1":
            self.foreign.append(route.request.url)
            route.abort()
        else:
            route.continue_()

    def eval(self, script: str, *args: Any) -> Any:
        return self.page.evaluate(script, *args)

    def drag_target(self, shift: np.ndarray, steps: int = 20) -> None:
        """Drag the target's gizmo by its centre handle by about ``shift`` [m] (the screen
        displacement of that shift: the handle moves in the view plane), then wait until
        the page shows the solve of the last position sent."""
        p = np.array(self.eval("kinopt.targetPosition()"))
        x, y = self.eval("([x, y, z]) => kinopt.screenOf(x, y, z)", p.tolist())
        x1, y1 = self.eval("([x, y, z]) => kinopt.screenOf(x, y, z)", (p + shift).tolist())
        dx, dy = x1 - x, y1 - y
        mouse = self.page.mouse
        mouse.move(x, y)
        mouse.down()
        for k in range(1, steps + 1):
            mouse.move(x + dx * k / steps, y + dy * k / steps)
        mouse.up()
        self.page.wait_for_function(
            "kinopt.sent > 0 && kinopt.lastState && kinopt.lastState.id === kinopt.sent",
            timeout=WAIT_MS,
        )

    def canvas_pixels(self) -> np.ndarray:
        import matplotlib.image

        png = self.page.locator("#view").screenshot()
        return np.asarray(matplotlib.image.imread(io.BytesIO(png), format="png"))


def _check_view(browser: Any, viewer: Viewer, name: str, tmp_path: Path, planar: bool,
                shift: np.ndarray) -> None:  # fmt: skip
    with viewer:
        page = Page(browser, viewer)
        pixels = page.canvas_pixels()[..., :3]
        background = pixels[0, 0]
        drawn = np.abs(pixels - background).sum(axis=-1) > 0.05
        assert drawn.mean() > 0.01  # the robot, the target, the grid: not a blank canvas
        assert page.eval("kinopt.lastState === null")  # nothing solved before the drag
        links = len(viewer.drawing.names)
        assert page.eval("[kinopt.linkFrames, kinopt.framesShown]") == [links, links]
        page.page.locator("#show-frames").click()  # the link frames' toggle
        assert page.eval("kinopt.framesShown") == 0
        page.page.locator("#show-frames").click()
        assert page.eval("kinopt.framesShown") == links
        page.drag_target(shift)
        state = page.eval("kinopt.lastState")
        assert state["success"], state["status"]
        target = np.array(page.eval("kinopt.targetPosition()"))
        tip = np.array(state["tip"]).reshape(4, 4)[:3, 3]
        if planar:  # the target moves in the arm's plane
            assert np.linalg.norm(tip[:2] - target[:2]) <= 1e-3
        else:
            assert np.linalg.norm(tip - target) <= 1e-3
        # the robot followed: the configuration moved off its start
        assert np.abs(np.array(state["q"]) - viewer.q0).max() > 1e-3
        shot = tmp_path / f"viewer-{name}.png"
        page.page.screenshot(path=str(shot))
        assert shot.stat().st_size > 10_000
        assert page.foreign == []
        assert page.errors == []
        page.page.close()


def test_planar_arm_view_follows_a_drag(browser, tmp_path) -> None:
    viewer = Viewer(kinopt.PlanarArm([3, 2, 1, 1]))
    _check_view(browser, viewer, "planar", tmp_path, True, np.array([-0.8, 0.5, 0.0]))


def test_panda_view_follows_a_drag(browser, tmp_path) -> None:
    _, base, tip = CHAINS["panda"]
    chain = kinopt.SerialChain.from_urdf(urdf_path("panda"), base_link=base, tip_link=tip)
    viewer = Viewer(chain)
    assert len(viewer.drawing.names) == 11 and viewer.drawing.notes == []
    _check_view(browser, viewer, "panda", tmp_path, False, np.array([0.0, 0.08, 0.05]))


def test_panda_among_an_obstacle_draws_it_and_its_collision_spheres(browser, tmp_path) -> None:
    _, base, tip = CHAINS["panda"]
    chain = kinopt.SerialChain.from_urdf(urdf_path("panda"), base_link=base, tip_link=tip)
    ball = kinopt.Scene([{"type": "sphere", "center": [0.3, -0.45, 0.4], "radius": 0.1}])
    viewer = Viewer(chain, scene=ball, margin=0.01)
    with viewer:
        page = Page(browser, viewer)
        assert page.eval("kinopt.worldMeshes") == 1
        assert page.eval("kinopt.spheres") == viewer.solver.bodies.radii.shape[0] > 10
        page.drag_target(np.array([0.0, 0.06, 0.04]))
        state = page.eval("kinopt.lastState")
        assert state["success"], state["status"]
        tip_at = np.array(state["tip"]).reshape(4, 4)[:3, 3]
        assert np.linalg.norm(tip_at - np.array(page.eval("kinopt.targetPosition()"))) <= 1e-3
        clear = viewer.solver.bodies.clearances(np.array(state["q"]), ball)
        assert min(clear.values()) >= 0.01 - 1e-6  # the drawn solve keeps the margin
        page.page.screenshot(path=str(tmp_path / "viewer-panda-scene.png"))
        assert page.foreign == [] and page.errors == []


def test_whole_robot_stack_with_a_collision_task_draws_its_spheres_and_obstacle(
    browser, panda_robot
) -> None:
    from robots import ROBOTS_DIR

    from kinopt.collision import robot_collision_model
    from kinopt.tasks import CollisionTask

    srdf = ROBOTS_DIR / "panda_description/srdf/panda.srdf"
    model = robot_collision_model(panda_robot.urdf, panda_robot, srdf=srdf)
    ball = kinopt.Scene([{"type": "sphere", "center": [0.35, -0.35, 0.45], "radius": 0.08}])
    q = panda_robot.neutral()
    q[:7] = [0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.8]
    hand = "panda_hand_tcp"
    stack = [
        [CollisionTask(model, ball, margin=0.01)],
        [FrameTask(hand, panda_robot.frame_pose(q, hand), mode="position", name="hand")],
    ]
    with Viewer(panda_robot, tasks=stack, q0=q) as viewer:
        page = Page(browser, viewer)
        assert page.eval("kinopt.worldMeshes") == 1
        assert page.eval("[kinopt.spheres, kinopt.spheresShown]") == [len(model.links)] * 2
        page.page.locator("#show-spheres").click()
        assert page.eval("kinopt.spheresShown") == 0
        page.drag_target(np.array([0.0, -0.08, 0.0]))
        state = page.eval("kinopt.lastState")
        assert state["success"], state["status"]
        q_shown = np.array(state["q"])
        target = np.array(page.eval("kinopt.targetPosition('hand')"))
        assert np.linalg.norm(panda_robot.frame_pose(q_shown, hand)[:3, 3] - target) <= 1e-3
        # the spheres drawn are the model's at the solved q, clear of the ball by the margin
        spheres = np.array(state["spheres"])
        np.testing.assert_allclose(spheres, model.world_spheres(panda_robot, q_shown), atol=1e-12)
        gap = np.linalg.norm(spheres[:, :3] - [0.35, -0.35, 0.45], axis=1) - spheres[:, 3] - 0.08
        assert gap.min() >= 0.01 - 1e-6
        assert page.foreign == [] and page.errors == []


def test_humanoid_task_stack_view_follows_a_hand_drag_with_the_feet_held(browser) -> None:
    from robots import ROBOTS_DIR

    from kinopt.tasks import ComPolygonTask, PostureTask, support_polygon

    talos = kinopt.Robot.from_urdf(ROBOTS_DIR / "talos_data/robots/talos_reduced.urdf",
                                   floating_base=True)  # fmt: skip
    q = talos.srdf_configuration(ROBOTS_DIR / "talos_data/srdf/talos.srdf", "half_sitting")
    feet = ("left_sole_link", "right_sole_link")
    sole = [[x, y, 0.0] for x in (-0.1, 0.1) for y in (-0.05, 0.05)]
    hand = "gripper_left_base_link"
    stack = [
        [FrameTask(f, talos.frame_pose(q, f)) for f in feet]
        + [ComPolygonTask(support_polygon(talos, q, {f: sole for f in feet}))],
        [FrameTask(hand, talos.frame_pose(q, hand), mode="position", name="hand")],
        [PostureTask(q)],
    ]
    with Viewer(talos, tasks=stack, q0=q) as viewer:
        assert viewer.active == "hand" and len(viewer.frames) == 3
        page = Page(browser, viewer)
        assert page.eval("kinopt.targetPosition()") == pytest.approx(
            talos.frame_pose(q, hand)[:3, 3].tolist()
        )
        page.drag_target(np.array([0.05, 0.05, 0.05]))
        state = page.eval("kinopt.lastState")
        assert state["success"], state["status"]
        target = np.array(page.eval("kinopt.targetPosition('hand')"))
        q_shown = np.array(state["q"])
        assert np.linalg.norm(talos.frame_pose(q_shown, hand)[:3, 3] - target) <= 1e-3
        for f in feet:
            np.testing.assert_allclose(talos.frame_pose(q_shown, f), talos.frame_pose(q, f),
                                       atol=1e-6)  # fmt: skip
        assert page.foreign == [] and page.errors == []


def test_playback_of_a_plan_and_a_reach_map_point_cloud(browser) -> None:
    arm = kinopt.PlanarArm([3, 2, 1, 1])
    plan = kinopt.plan_motion(arm, [0.3, 0.3, 0.3, 0.3], [2.0, 3.0], stages=10)
    reach = kinopt.reachability_map(arm, x=(-7, 7, 15), y=(-7, 7, 15))
    with Viewer(arm) as viewer:
        viewer.play(plan)  # before the page opens: sent when it connects
        viewer.show_points(reach)
        page = Page(browser, viewer)
        page.page.wait_for_function("kinopt.frame === 0 && kinopt.points > 0", timeout=WAIT_MS)
        assert page.eval("kinopt.points") == int(reach.success.sum())
        last = plan.path.shape[0] - 1
        page.page.locator("#time").fill(str(last))  # the slider to the plan's end
        page.page.wait_for_function(f"kinopt.frame === {last}", timeout=WAIT_MS)
        expected = viewer.drawing.poses(plan.path[-1])
        for i in range(arm.n):
            shown = np.array(page.eval(f"kinopt.linkPose({i})")).reshape(4, 4)
            np.testing.assert_allclose(shown, expected[i], atol=1e-6)
        assert "t = " in page.page.locator("#clock").inner_text()
        assert page.foreign == [] and page.errors == []
    with pytest.raises(kinopt.KinoptError, match="configurations"):
        viewer.play(np.zeros((3, 2)))
    with pytest.raises(kinopt.KinoptError, match="points"):
        viewer.show_points(np.zeros((3, 4)))


def test_latest_wins_solves_the_newest_waiting_target_only() -> None:
    from threading import Event

    from kinopt.viewer.server import _LatestWins

    started, release, done = Event(), Event(), Event()
    solved: list[int] = []

    def solve(item: int) -> None:
        if item == 0:
            started.set()
            release.wait()
        solved.append(item)
        if item == 5:
            done.set()

    worker = _LatestWins(solve)
    worker.submit(0)
    started.wait()  # the first solve runs; five more targets arrive meanwhile
    for item in range(1, 6):
        worker.submit(item)
    release.set()
    done.wait()
    worker.close()
    assert solved == [0, 5] and worker.replaced == 4


def test_viewer_bad_input() -> None:
    with pytest.raises(kinopt.KinoptError, match="a PlanarArm, a SerialChain or a Robot"):
        Viewer("panda")
    dh = kinopt.SerialChain.from_dh([[0.0, 0.3, 0.0, 0.0]])
    with pytest.raises(kinopt.KinoptError, match="loaded from a URDF"):
        Viewer(dh)
    viewer = Viewer(kinopt.PlanarArm([1, 1]))
    with pytest.raises(kinopt.KinoptError, match="finite"):
        viewer.target_of(np.full(16, np.nan))
    with pytest.raises(kinopt.KinoptError, match="q0"):
        Viewer(kinopt.PlanarArm([1, 1]), q0=[0.0])


def test_view_cli_bad_input_exits_2(capsys) -> None:
    from kinopt.cli import main

    assert main(["view"]) == 2
    assert "--lengths" in capsys.readouterr().err
    assert main(["view", "--lengths", "1,1", "--q0", "0.1"]) == 2
    assert "--q0" in capsys.readouterr().err
    assert main(["view", "--tasks", "missing.toml"]) == 2
    assert "cannot be read" in capsys.readouterr().err
    assert main(["view", "--tasks", "x.toml", "--lengths", "1,1"]) == 2
    assert "--lengths does not go with --tasks" in capsys.readouterr().err
    assert main(["view", "--lengths", "1,1", "--play", "missing.npz"]) == 2
    assert "cannot be read" in capsys.readouterr().err


def test_view_cli_serves_the_page_and_plays_a_saved_run_until_stopped(tmp_path) -> None:
    """``kinopt mpc ... --save run.npz`` then ``kinopt view --lengths 3,2,1,1 --play
    run.npz``: it prints its URL, serves the page and the script, sends a connecting page the
    run's frames, and stops on SIGINT (Ctrl-C) with exit code 0."""
    import asyncio
    import json
    import signal
    import subprocess
    import sys
    import urllib.request
    from concurrent.futures import ThreadPoolExecutor

    from tornado.websocket import websocket_connect

    from kinopt.cli import main

    run = tmp_path / "run.npz"
    assert main(["mpc", "--lengths", "3,2,1,1", "--ticks", "30", "--save", str(run)]) == 0
    assert main(["view", "--lengths", "3,2", "--play", str(run)]) == 2  # (another model)

    def interruptible() -> None:  # (a pytest-xdist worker ignores SIGINT; its child would too)
        signal.signal(signal.SIGINT, signal.SIG_DFL)

    proc = subprocess.Popen(
        [sys.executable, "-c", "from kinopt.cli import main; raise SystemExit(main())",
         "view", "--lengths", "3,2,1,1", "--play", str(run)],
        stdout=subprocess.PIPE, text=True, preexec_fn=interruptible,
    )  # fmt: skip
    try:
        assert proc.stdout is not None
        line = proc.stdout.readline()  # (waits for the server to listen)
        url = line.split()[3]
        assert line.startswith("kinopt viewer at http://127.0.0.1:"), line
        page = urllib.request.urlopen(url).read().decode()
        assert '<script type="module" src="/viewer.js">' in page
        assert len(urllib.request.urlopen(url + "viewer.js").read()) > 100_000

        async def first_messages() -> list[dict[str, Any]]:
            ws = await websocket_connect(url.replace("http", "ws") + "ws")
            out = [json.loads(await ws.read_message()) for _ in range(2)]
            ws.close()
            return out

        with ThreadPoolExecutor(1) as pool:  # (an event loop of its own, off this thread's)
            scene, playback = pool.submit(asyncio.run, first_messages()).result()
        assert scene["type"] == "scene" and playback["type"] == "playback"
        assert len(playback["frames"]) == 31 and playback["dt"] == 0.01  # (31 states)
    finally:
        proc.send_signal(signal.SIGINT)
        try:
            code = proc.wait(timeout=600)  # (a guard against a hang, not a condition)
        finally:
            proc.kill()
    assert code == 0
