"""The live viewer's drag latency in a real headless Chromium (kinopt.viewer): from the page
sending a target to the page showing the solved link poses; the first frame after opening.

    python benchmarks/bench_viewer.py               # the table of RESULTS.md
    python benchmarks/bench_viewer.py --steps 50    # quicker

Protocol: Debian's Chromium (headless, software WebGL: SwiftShader), driven by Playwright;
`kinopt.viewer.Viewer` with its defaults on the planar 4-link arm (3, 2, 1, 1) and on the
Panda (visual meshes, base to hand TCP). A real mouse drag of the gizmo's centre handle over
``--steps`` pointer moves along a circle of 60 px: **paced** (each move waits until the page
shows its solve: the latency of every step), and **continuous** (the moves dispatched back
to back, as fast as Chromium takes them: latest-wins keeps the latency bounded, the replaced
targets are counted). Latency per answered target: performance.now() at the page's send to
the end of the synchronous render of the new poses (page clock). Also the server's solve
time and the page's render time per state. First frame: navigation start to the first
drawn frame, in the page's clock. One run; the browser and the server share the machine.

**viser beside it** (``viser_rival.py``; skipped with ``--no-viser`` or without viser): the
same planar arm and Panda, the same meshes and ``IKSolver`` behind viser's own gizmo, a real
mouse drag of one of its arrows, paced; the latency from the pointer move to the end of the
first render showing the tip link moved (page clock), with viser's defaults and with its
shadows and environment map off (what software rendering spends its frames on).
"""

from __future__ import annotations

import argparse
import os
import platform
import shutil
import sys
from importlib import metadata
from pathlib import Path
from typing import Any

import numpy as np

import kinopt
from kinopt.viewer import Viewer

sys.path.insert(0, str(Path(__file__).parents[1] / "tests"))
from robots import CHAINS, urdf_path

CHROMIUM = shutil.which("chromium") or "/usr/lib/chromium/chromium"
ARGS = ["--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader"]
WAIT_MS = 60_000


def stats(values: list[float]) -> str:
    a = np.asarray(values)
    return f"{np.median(a):.1f} / {np.percentile(a, 95):.1f} / {a.max():.1f}"


def drag(page: Any, steps: int, paced: bool) -> dict[str, Any]:
    """A circular drag of the gizmo's centre; the page's figures for it."""
    page.evaluate("kinopt.latencies = []; kinopt.renderMs = []")
    x, y = page.evaluate("kinopt.screenOf(...kinopt.targetPosition())")
    sent0 = page.evaluate("kinopt.sent")
    mouse = page.mouse
    mouse.move(x, y)
    mouse.down()
    for k in range(1, steps + 1):
        a = 2 * np.pi * k / steps
        mouse.move(x + 60 * np.sin(a), y + 60 * (1 - np.cos(a)) / 2)
        if paced:
            page.wait_for_function(
                "kinopt.lastState && kinopt.lastState.id === kinopt.sent", timeout=WAIT_MS
            )
    mouse.up()
    page.wait_for_function(
        "kinopt.lastState && kinopt.lastState.id === kinopt.sent", timeout=WAIT_MS
    )
    out: dict[str, Any] = page.evaluate(
        "({lat: kinopt.latencies, render: kinopt.renderMs, sent: kinopt.sent})"
    )
    out["sent"] -= sent0
    return out


def talos() -> tuple[kinopt.Robot, dict[str, Any]]:
    """Talos on its floating base with bench_tasks.py's humanoid stack, the left hand's
    target dragged."""
    sys.path.insert(0, str(Path(__file__).parent))
    from bench_tasks import HUMANOIDS, ROBOTS_DIR, humanoid_stack, humanoid_start

    path, feet, hands = HUMANOIDS["talos"]
    robot = kinopt.Robot.from_urdf(ROBOTS_DIR / path, floating_base=True)
    q = humanoid_start("talos", robot)
    return robot, {"tasks": humanoid_stack(robot, q, feet, hands[:1], q), "q0": q}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--shots", help="folder for a screenshot of each view")
    parser.add_argument("--no-viser", action="store_true", help="skip viser's side")
    args = parser.parse_args()
    from playwright.sync_api import sync_playwright

    _, base, tip = CHAINS["panda"]
    models: dict[str, Any] = {
        "planar 4-link (3, 2, 1, 1)": (kinopt.PlanarArm([3, 2, 1, 1]), {}),
        "Panda (visual meshes)": (
            kinopt.SerialChain.from_urdf(urdf_path("panda"), base_link=base, tip_link=tip),
            {},
        ),
        "Talos task stack (left hand; feet, CoM, posture)": talos(),
    }
    print(f"- kinopt {kinopt.__version__}, playwright {metadata.version('playwright')}, "
          f"tornado {metadata.version('tornado')}; {platform.machine()}, {os.cpu_count()} "
          f"cores, Python {platform.python_version()}\n")  # fmt: skip
    print("| model | drag | targets sent | answered | latency median / p95 / max [ms] | "
          "solve median [ms] | render median [ms] | first frame [ms] |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|")
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=ARGS)
        print(f"(Chromium {browser.version})\n", file=sys.stderr)
        for name, (model, options) in models.items():
            with Viewer(model, **options) as viewer:
                page = browser.new_page(viewport={"width": 900, "height": 700})
                page.goto(viewer.url)
                page.wait_for_function("window.kinopt && window.kinopt.drawn", timeout=WAIT_MS)
                first = page.evaluate("kinopt.drawnAt")
                for paced in (True, False):
                    before = len(viewer.solve_times)
                    out = drag(page, args.steps, paced)
                    solve = viewer.solve_times[before:]
                    print(f"| {name} | {'paced' if paced else 'continuous'} | {out['sent']} | "
                          f"{len(solve)} | {stats(out['lat'])} | "
                          f"{np.median(solve) * 1e3:.2f} | {np.median(out['render']):.1f} | "
                          f"{first:.0f} |")  # fmt: skip
                if args.shots:
                    Path(args.shots).mkdir(parents=True, exist_ok=True)
                    slug = name.split()[0].lower()
                    page.screenshot(path=str(Path(args.shots) / f"viewer-{slug}.png"))
                page.close()
        if not args.no_viser:
            rival(browser, {k: models[k][0] for k in list(models)[:2]}, args.steps)
        browser.close()


def rival(browser: Any, models: dict[str, Any], steps: int) -> None:
    """viser's paced drags beside ours (module text), printed as a second table."""
    try:
        import viser_rival
    except ImportError:
        print("\n(viser not installed: pip install 'kinopt[bench]')")
        return
    print(f"\nviser {metadata.version('viser')}, the same models, meshes and IKSolver, paced "
          f"drags of {steps} steps:\n")  # fmt: skip
    print("| model | page | steps shown | latency median / p95 / max [ms] | frames per second "
          "| solve median [ms] | render median [ms] | first frame [ms] |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|")
    for name, model in models.items():
        for light, label in ((True, "viser, defaults"), (False, "viser, no shadows or env. map")):
            out = viser_rival.drag(browser, model, steps, light=light)
            print(f"| {name} | {label} | {len(out['lat'])} / {steps} | {stats(out['lat'])} | "
                  f"{out['fps']:.1f} | {np.median(out['solve']) * 1e3:.2f} | "
                  f"{np.median(out['render']):.1f} | {out['first']:.0f} |")  # fmt: skip


if __name__ == "__main__":
    main()
