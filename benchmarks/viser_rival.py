"""viser beside kinopt's viewer page (bench_viewer.py): the same model, meshes and IKSolver
behind viser's own transform-control gizmo, dragged with a real mouse in the same Chromium.

The server side is what a viser user writes: a frame per link holding the link's meshes
(the meshes kinopt's viewer draws, so both pages draw the same triangles), transform
controls at the tip, and an ``on_update`` callback that solves IK warm from the last pose
and sets every link frame's pose inside ``server.atomic()``.

The page is instrumented without touching viser's code: three.js announces every
``WebGLRenderer`` and ``Scene`` it creates to a ``__THREE_DEVTOOLS__`` event target when
one exists, so an init script defines one, wraps each renderer's ``render`` and, after each
render, compares the tip link's world matrix with the last one drawn. Latency per drag
step: from the pointer move (its event time, page clock) to the end of the first render
showing the tip link moved; each step waits for it (paced), like kinopt's paced drag.
"""

from __future__ import annotations

import contextlib
import io
import socket
import time
from typing import Any

import numpy as np

from kinopt import IKSolver, PlanarArm
from kinopt.viewer.geometry import drawing_of

WAIT_MS = 60_000

INIT = """
(() => {
  const probe = {renders: 0, changes: [], moves: [], last: null, tip: null, drawnAt: null,
                 scene: null, camera: null, canvas: null, signature: null, renderMs: []};
  window.viserProbe = probe;
  window.addEventListener("pointermove", (e) => { probe.moves.push(e.timeStamp); }, true);
  function findTip(scene) {
    const [count, x, y, z] = probe.signature;
    let hit = null;
    scene.traverse((o) => {
      const p = o.isMesh && o.geometry && o.geometry.attributes.position;
      if (!hit && p && p.count === count && Math.abs(p.getX(0) - x) < 1e-6
          && Math.abs(p.getY(0) - y) < 1e-6 && Math.abs(p.getZ(0) - z) < 1e-6) hit = o;
    });
    return hit;
  }
  function afterRender(renderer, scene, camera) {
    probe.renders += 1;
    if (probe.signature === null) return;
    if (probe.tip === null) {
      probe.tip = findTip(scene);
      if (probe.tip === null) return;
      probe.scene = scene; probe.camera = camera; probe.canvas = renderer.domElement;
      probe.drawnAt = performance.now();
    }
    if (scene !== probe.scene) return;
    probe.camera = camera;
    const key = probe.tip.matrixWorld.elements.join(",");
    if (probe.last !== null && key !== probe.last) probe.changes.push(performance.now());
    probe.last = key;
  }
  const hook = new EventTarget();
  hook.addEventListener("observe", (e) => {
    const r = e.detail;
    if (!r || !r.isWebGLRenderer || r.__probed) return;
    r.__probed = true;
    const render = r.render.bind(r);
    r.render = (scene, camera) => {
      const began = performance.now();
      render(scene, camera);
      if (scene === probe.scene) probe.renderMs.push(performance.now() - began);
      afterRender(r, scene, camera);
    };
  });
  window.__THREE_DEVTOOLS__ = hook;
  // The screen points [CSS px] of the gizmo's three arrows: shaft centre and head.
  probe.arrows = () => {
    const out = [];
    const screen = (o) => {
      const v = o.getWorldPosition(probe.tip.position.clone()).project(probe.camera);
      const r = probe.canvas.getBoundingClientRect();
      return [r.left + (v.x + 1) / 2 * r.width, r.top + (1 - v.y) / 2 * r.height];
    };
    probe.scene.traverse((o) => {
      if (o.isMesh && o.geometry.type === "CylinderGeometry" && o.parent) {
        const head = o.parent.children.find((c) => c.isMesh && c.geometry.type === "ConeGeometry");
        if (head) out.push([screen(o), screen(head)]);
      }
    });
    return out;
  };
})();
"""


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


class ViserView:
    """A viser server showing ``model`` (a PlanarArm or a URDF SerialChain) with a gizmo at
    the tip whose drags are solved by an :class:`IKSolver` with its defaults."""

    def __init__(self, model: Any, *, light: bool = True) -> None:
        import viser
        from viser.transforms import SO3

        self._so3 = SO3
        self.model = model
        self.planar = isinstance(model, PlanarArm)
        self.drawing = drawing_of(model)
        self.solver = IKSolver(model)
        self.q = np.full(model.n, 0.3) if self.planar else model.default_start()
        self.port = _free_port()
        with contextlib.redirect_stdout(io.StringIO()):  # (its banner)
            self.server = viser.ViserServer(host="127.0.0.1", port=self.port, verbose=False)
        if not light:  # (what software rendering spends its frames on)
            self.server.scene.configure_default_lights(cast_shadow=False)
            self.server.scene.configure_environment_map(None)
        self.frames = []
        for i, meshes in enumerate(self.drawing.meshes):
            frame = self.server.scene.add_frame(f"/robot/link{i}", show_axes=False)
            for j, m in enumerate(meshes):
                self.server.scene.add_mesh_simple(
                    f"/robot/link{i}/mesh{j}", m.vertices.astype(np.float32),
                    m.faces.astype(np.uint32), color=m.color,
                )  # fmt: skip
            self.frames.append(frame)
        self._pose_links(self.q)
        tip = self._tip(self.q)
        size = self.model.reach if self.planar else 1.0
        self.gizmo = self.server.scene.add_transform_controls(
            "/target", scale=0.25 * size, position=tuple(tip[:3, 3]),
            wxyz=tuple(SO3.from_matrix(tip[:3, :3]).wxyz),
        )  # fmt: skip
        self.solve_times: list[float] = []
        self.failures = 0  # drags whose solve failed (the pose shown does not change)
        self.gizmo.on_update(self._on_update)
        self.server.on_client_connect(self._frame_view)
        # one solve now (the first loads the compiled kernels), as kinopt's Viewer does
        self.solver.solve(self._target(tip), q0=self.q)
        last = self.drawing.meshes[-1][0].vertices.astype(np.float32)
        self.signature = [len(last), *map(float, last[0])]

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}/"

    def _tip(self, q: np.ndarray) -> np.ndarray:
        if self.planar:
            out = np.eye(4)
            out[:2, 3] = self.model.fk(q)
            return out
        pose: np.ndarray = self.drawing.base @ self.model.fk(q)
        return pose

    def _target(self, pose: np.ndarray) -> Any:
        return pose[:2, 3].copy() if self.planar else np.linalg.inv(self.drawing.base) @ pose

    def _pose_links(self, q: np.ndarray) -> None:
        with self.server.atomic():
            for frame, pose in zip(self.frames, self.drawing.poses(q), strict=True):
                frame.position = tuple(pose[:3, 3])
                frame.wxyz = tuple(self._so3.from_matrix(pose[:3, :3]).wxyz)

    def _frame_view(self, client: Any) -> None:
        """The view kinopt's page starts with (from (0.45, -0.95, 0.7) robot diagonals away,
        a plane from above), aimed at the tip so that viser's control panel (top right) does
        not cover the gizmo."""
        poses = self.drawing.poses(self.q)
        points = np.vstack([m.vertices @ p[:3, :3].T + p[:3, 3]
                            for p, ms in zip(poses, self.drawing.meshes, strict=True)
                            for m in ms])  # fmt: skip
        size = float(np.linalg.norm(np.ptp(points, axis=0))) or 1.0
        tip = self._tip(self.q)[:3, 3]
        view = np.array([0.0, -0.35, 1.1] if self.planar else [0.45, -0.95, 0.7])
        client.camera.position = tuple(tip + size * view)
        client.camera.look_at = tuple(tip)

    def _on_update(self, event: Any) -> None:
        started = time.perf_counter()
        pose = np.eye(4)
        pose[:3, :3] = self._so3(np.asarray(self.gizmo.wxyz)).as_matrix()
        pose[:3, 3] = self.gizmo.position
        res = self.solver.solve(self._target(pose), q0=self.q)
        self.solve_times.append(time.perf_counter() - started)
        if res.success:
            self.q = res.q.copy()
            self._pose_links(self.q)
        else:
            self.failures += 1

    def close(self) -> None:
        with contextlib.redirect_stdout(io.StringIO()):
            self.server.stop()


def drag(browser: Any, model: Any, steps: int, *, light: bool = True,
         shot: str | None = None) -> dict[str, Any]:  # fmt: skip
    """Open ``model`` in viser, drag its gizmo's longest-on-screen arrow 40 px against its
    direction and back (inward on the planar arm, whose tip starts near its reach) over
    ``steps`` paced pointer moves; the page's latencies [ms], first frame [ms], the render
    count and the server's solve times [s]."""
    view = ViserView(model, light=light)
    page = browser.new_page(viewport={"width": 900, "height": 700})
    try:
        page.add_init_script(INIT)
        page.add_init_script(f"window.viserProbe.signature = {view.signature};")
        page.goto(view.url)
        page.wait_for_function("viserProbe.drawnAt !== null", timeout=WAIT_MS)
        page.wait_for_function("viserProbe.arrows().length === 3", timeout=WAIT_MS)
        first = float(page.evaluate("viserProbe.drawnAt"))
        arrows = page.evaluate("viserProbe.arrows()")
        if shot:
            page.screenshot(path=shot)
        (x, y), head = max(arrows, key=lambda a: np.hypot(a[1][0] - a[0][0], a[1][1] - a[0][1]))
        d = np.array(head) - np.array([x, y])
        d /= np.linalg.norm(d)
        renders0 = page.evaluate("viserProbe.renders")
        t0 = time.perf_counter()
        page.mouse.move(x, y)
        page.mouse.down()
        latencies, missed = [], 0
        for k in range(1, steps + 1):
            shown = page.evaluate("viserProbe.changes.length")
            s = -40.0 * (1 - np.cos(2 * np.pi * k / steps)) / 2  # (out and back, against the arrow)
            page.mouse.move(x + s * d[0], y + s * d[1])
            try:
                page.wait_for_function(f"viserProbe.changes.length > {shown}", timeout=5000)
            except Exception:  # (no visible change: counted, not timed)
                missed += 1
                continue
            moved, change = page.evaluate(f"[viserProbe.moves.at(-1), viserProbe.changes[{shown}]]")
            latencies.append(change - moved)
        page.mouse.up()
        seconds = time.perf_counter() - t0
        renders = page.evaluate("viserProbe.renders") - renders0
        render_ms = page.evaluate("viserProbe.renderMs")
        return {"lat": latencies, "missed": missed, "first": first, "fps": renders / seconds,
                "solve": list(view.solve_times), "render": render_ms,
                "failures": view.failures}  # fmt: skip
    finally:
        page.close()
        view.close()
