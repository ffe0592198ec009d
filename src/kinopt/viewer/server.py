"""The live viewer: a local web page (three.js, bundled in the package: nothing is fetched
from the internet) that draws the robot and a draggable target; every drag solves IK and
the robot follows.

**Serving.** A tornado server on ``host`` (127.0.0.1 by default) serves the page, the
bundled script and each link's meshes (binary, :mod:`kinopt.viewer.geometry`), and a
WebSocket ``/ws`` over which the page sends targets and receives link poses (the protocol
is written at the top of ``viewer-js/src/main.js``).

**Latest-wins solving.** Solves run on a worker thread, off the event loop. A target that
arrives while a solve runs replaces the one waiting (only the newest waits), so during a
long drag the robot lags the pointer by at most one solve, however fast the drag events
come. Each solve starts from the last good configuration (a warm start); a failed solve
leaves the last good pose shown, with the failure's status. The page draws the new link
poses as soon as they arrive (not at its next animation frame).
"""

from __future__ import annotations

import asyncio
import json
import threading
import time
from importlib import resources
from typing import Any

import numpy as np

from kinopt._validate import FloatArray
from kinopt.errors import KinoptError
from kinopt.ik.reach import ReachMap
from kinopt.ik.solver import IKSolver
from kinopt.ik.task_solver import TaskSolver
from kinopt.models.planar import PlanarArm
from kinopt.models.robot import Robot
from kinopt.tasks.collision import CollisionTask
from kinopt.tasks.frame import FrameTask
from kinopt.viewer.geometry import Drawing, LinkMesh, drawing_of, obstacle_meshes

__all__ = ["VIEWER_NEEDS", "Viewer"]

#: What the viewer needs and how to get it, from an install or from a clone.
VIEWER_NEEDS = (
    "the viewer needs tornado and pycollada: pip install tornado pycollada (the 'viewer' "
    "extra: pip install 'kinopt[viewer]', or pip install -e '.[viewer]' in a clone)"
)

PAGE = """<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>kinopt viewer</title>
<link rel="icon" href="data:,">
<style>html, body { margin: 0; height: 100%; overflow: hidden; font: 13px sans-serif; }
#view { width: 100%; height: 100%; display: block; }
#status { position: absolute; left: 8px; top: 8px; padding: 4px 8px; background: #fffd;
border-radius: 4px; } .failed { color: #b3261e; }
#playback { position: absolute; left: 8px; right: 8px; bottom: 8px; display: none; gap: 8px;
align-items: center; padding: 4px 8px; background: #fffd; border-radius: 4px; }
#time { flex: 1; }
#layers { position: absolute; right: 8px; top: 8px; padding: 4px 8px; background: #fffd;
border-radius: 4px; }</style></head>
<body><canvas id="view"></canvas><div id="status">connecting…</div>
<div id="layers"><label><input type="checkbox" id="show-frames" checked> link frames</label>
<label><input type="checkbox" id="show-spheres" checked> collision spheres</label></div>
<div id="playback"><button id="play">play</button><input id="time" type="range" min="0"
max="0" value="0" step="1"><span id="clock"></span></div>
<script type="module" src="/viewer.js"></script></body></html>
"""


class _LatestWins:
    """A worker thread solving the newest submitted item; a newer one replaces a waiting one."""

    def __init__(self, solve: Any) -> None:
        self._solve = solve
        self._cv = threading.Condition()
        self._pending: Any = None
        self._closed = False
        self.replaced = 0  # submissions dropped for a newer one (never solved)
        self._thread = threading.Thread(target=self._run, name="kinopt-viewer-solver", daemon=True)
        self._thread.start()

    def submit(self, item: Any) -> None:
        with self._cv:
            if self._pending is not None:
                self.replaced += 1
            self._pending = item
            self._cv.notify()

    def close(self) -> None:
        with self._cv:
            self._closed = True
            self._cv.notify()
        self._thread.join()

    def _run(self) -> None:
        while True:
            with self._cv:
                while self._pending is None and not self._closed:
                    self._cv.wait()
                if self._closed:
                    return
                item, self._pending = self._pending, None
            self._solve(item)


class Viewer:
    """A live viewer of a planar arm or a serial chain (module text).

    Args:
        model: a :class:`~kinopt.PlanarArm`, a :class:`~kinopt.SerialChain` loaded from a
            URDF (its visual meshes are drawn), or a :class:`~kinopt.Robot` loaded from a
            URDF with ``tasks``.
        tasks: with a Robot, its task stack (as :class:`~kinopt.TaskSolver`'s): a target
            per frame task, each drag solved by the stack (``**ik_options``: the
            TaskSolver's options).
        scene: a :class:`~kinopt.Scene`: its obstacles are drawn and every drag is solved
            clear of them (the IK's collision avoidance; a chain's collision spheres are
            drawn too). A whole robot's obstacles are its stack's
            :class:`~kinopt.tasks.CollisionTask` scenes (drawn, with the task's spheres).
        q0: the first configuration (default: the model's default start, 0.3 rad per joint
            for a planar arm).
        host, port: where to listen (default 127.0.0.1 and a free port).
        **ik_options: options of the :class:`~kinopt.IKSolver` that solves each drag.

    ``start()`` serves in a background thread and returns the page's URL; ``close()`` stops;
    ``serve_forever()`` blocks (the CLI). ``q`` is the configuration shown (``q0`` the first).
    """

    def __init__(self, model: Any, *, tasks: Any = None, q0: Any = None, scene: Any = None,
                 host: str = "127.0.0.1", port: int = 0, **ik_options: Any) -> None:  # fmt: skip
        try:
            import tornado  # noqa: F401
        except ImportError:
            raise KinoptError(VIEWER_NEEDS) from None
        self.model = model
        self.drawing: Drawing = drawing_of(model)
        self.planar = isinstance(model, PlanarArm)
        self.whole = isinstance(model, Robot)
        if self.whole != (tasks is not None):
            raise KinoptError("give tasks with a Robot (a task stack), and only with a Robot")
        if q0 is None:
            q0 = (np.full(model.n, 0.3) if self.planar
                  else model.neutral() if self.whole else model.default_start())  # fmt: skip
        self.q0: FloatArray = model.check_q(q0, "q0").copy()
        self.q: FloatArray = self.q0.copy()
        if self.whole:
            if scene is not None:
                raise KinoptError("a Robot's obstacles are its stack's CollisionTasks: no scene")
            self.tasks = TaskSolver(model, tasks, **ik_options)
            self.frames = {t.name: t.frame for t in self.tasks.stack.tasks
                           if isinstance(t, FrameTask) and t.relative_to is None}  # fmt: skip
            if not self.frames:
                raise KinoptError("tasks: the stack has no frame task (in the world) to drag")
            stack = self.tasks.stack
            below = [n for n in self.frames if stack.level_of[stack.index(n)] > 0]
            self.active = (below or list(self.frames))[0]  # (the first under the top level)
            # a stack's collision tasks: their obstacles drawn, their spheres drawn per solve
            self._collision = [t for t in stack.tasks if isinstance(t, CollisionTask)]
            world: list[LinkMesh] = []
            notes: list[str] = []
            for task in self._collision:
                meshes, skipped = obstacle_meshes(task.scene)
                world += meshes
                notes += skipped
            self.tasks.solve(None, q0=self.q)  # (loads or compiles the kernels now)
        else:
            if scene is not None:
                ik_options["scene"] = scene
            self.solver = IKSolver(model, **ik_options)
            self.frames = {"tip": ""}
            self.active = "tip"
            world, notes = obstacle_meshes(self.solver.scene) if self.solver.scene else ([], [])
            # one solve now (the first loads or compiles the kernels), not on the first drag
            self.solver.solve(self.target_of(self._tip_pose(self.q).ravel()), q0=self.q)
        self.drawing.notes.extend(notes)
        self._world = world
        self.host, self.port = str(host), int(port)
        self._meshes = [m.to_bytes() for link in self.drawing.meshes for m in link]
        self._meshes += [m.to_bytes() for m in world]
        self._clients: set[Any] = set()
        self._loop: asyncio.AbstractEventLoop | None = None
        self._thread: threading.Thread | None = None
        self._server: Any = None
        self._ready = threading.Event()
        self._worker = _LatestWins(self._solve)
        self._playback: dict[str, Any] | None = None  # (sent to every page that connects)
        self._points: dict[str, Any] | None = None
        self.solve_times: list[float] = []  # seconds per solve (each target solved)

    # --- what the page is sent -------------------------------------------------------------
    def _tip_pose(self, q: FloatArray, name: str = "tip") -> FloatArray:
        """The end effector's world pose (a planar arm's tip at z = 0, unrotated; with a
        stack: the frame of task ``name``)."""
        if self.whole:
            frame: FloatArray = self.model.frame_pose(q, self.frames[name])
            return frame
        if self.planar:
            out = np.eye(4)
            out[:2, 3] = self.model.fk(q)
            return out
        pose: FloatArray = self.drawing.base @ self.model.fk(q)
        return pose

    def _poses(self, q: FloatArray) -> list[list[float]]:
        return [p.ravel().tolist() for p in self.drawing.poses(q)]

    def _spheres(self, q: FloatArray) -> list[list[float]]:
        """The collision spheres (world centres and radii): a chain's solved among a scene, a
        whole robot's of its stack's collision tasks."""
        if self.whole:
            spheres = [t.model.world_spheres(self.model, q) for t in self._collision]
            return np.concatenate(spheres).tolist() if spheres else []
        bodies = self.solver.bodies
        if self.planar or bodies is None or not hasattr(bodies, "world_spheres"):
            return []
        s = bodies.world_spheres(q)
        centers = s[:, :3] @ self.drawing.base[:3, :3].T + self.drawing.base[:3, 3]
        return np.column_stack([centers, s[:, 3]]).tolist()

    def scene_message(self) -> dict[str, Any]:
        """The first message to a page: the links, their meshes' URLs, the target."""
        links, k = [], 0
        for name, meshes in zip(self.drawing.names, self.drawing.meshes, strict=True):
            specs = []
            for m in meshes:
                specs.append(
                    {"url": f"/mesh/{k}.bin", "color": list(m.color), "opacity": m.opacity}
                )
                k += 1
            links.append({"name": name, "meshes": specs})
        world = []
        for m in self._world:
            world.append({"url": f"/mesh/{k}.bin", "color": list(m.color), "opacity": m.opacity})
            k += 1
        return {
            "world": world,
            "spheres": self._spheres(self.q),
            "type": "scene",
            "links": links,
            "poses": self._poses(self.q),
            "targets": [self._target_spec(name) for name in self.frames],
            "status": "drag the red target" + "".join(f" · {n}" for n in self.drawing.notes[:3]),
        }

    def _target_spec(self, name: str) -> dict[str, Any]:
        return {"name": name, "pose": self._target_pose(name).ravel().tolist(),
                "planar": self.planar, "active": name == self.active}  # fmt: skip

    def _target_pose(self, name: str) -> FloatArray:
        """Where target ``name`` is drawn at first: its task's target, or the tip."""
        if self.whole:
            pose: FloatArray = self.tasks.stack.task(name).target  # type: ignore[attr-defined]
            return pose
        return self._tip_pose(self.q)

    # --- playback ---------------------------------------------------------------------------
    def play(self, run: Any, *, dt: float = 0.01) -> None:
        """Show a sequence of configurations with a time slider (and a play button): a
        (T, n) array, or a run that has one (a :class:`~kinopt.MotionPlan`'s ``path``, a
        :class:`~kinopt.SimulationRecord`'s ``q``: a tracking or MPC run); dt [s] per
        configuration (a plan's stages: its index)."""
        qs = getattr(run, "path", getattr(run, "q", run))
        arr = np.asarray(qs, dtype=np.float64)
        n = self.model.nq if self.whole else self.model.n
        if arr.ndim != 2 or arr.shape[1] != n or arr.shape[0] < 1 or not np.isfinite(arr).all():
            raise KinoptError(f"run must hold finite (T, {n}) configurations, got {arr.shape}")
        if not (np.isfinite(dt) and dt > 0):
            raise KinoptError(f"dt must be a positive number of seconds, got {dt!r}")
        frames = [self._poses(q) for q in arr]
        first = next(iter(self.frames))
        tips = [self._tip_pose(q, first)[:3, 3].tolist() for q in arr]
        self._playback = {"type": "playback", "frames": frames, "tips": tips, "dt": float(dt),
                          "spheres": [self._spheres(q) for q in arr]}  # fmt: skip
        self._broadcast(json.dumps(self._playback))

    def show_points(self, points: Any, values: Any = None) -> None:
        """Show a point cloud (a reachability map: (P, 3) or (P, 2) points [m], or a
        :class:`~kinopt.ReachMap`, its reached points), coloured by ``values`` (P,) (a map's
        manipulability) from blue (low) to yellow (high)."""
        if isinstance(points, ReachMap):
            grid = (len(points.z), len(points.y), len(points.x))
            ok = np.asarray(points.success, dtype=bool).reshape(grid)
            zz, yy, xx = np.meshgrid(points.z, points.y, points.x, indexing="ij")
            if values is None:
                values = np.asarray(points.manipulability).reshape(grid)[ok]
            points = np.column_stack([xx[ok], yy[ok], zz[ok]])
        pts = np.asarray(points, dtype=np.float64)
        if pts.ndim != 2 or pts.shape[1] not in (2, 3) or not np.isfinite(pts).all():
            raise KinoptError(f"points must be finite (P, 2) or (P, 3), got {pts.shape}")
        if pts.shape[1] == 2:
            pts = np.column_stack([pts, np.zeros(len(pts))])
        v = np.zeros(len(pts)) if values is None else np.asarray(values, dtype=np.float64)
        if v.shape != (len(pts),):
            raise KinoptError(f"values must have one number per point ({len(pts)})")
        span = float(np.ptp(v)) if len(v) else 0.0
        shade = (v - v.min()) / span if span > 0 else np.zeros(len(v))
        colors = np.column_stack([shade, 0.2 + 0.6 * shade, 1.0 - shade])
        self._points = {"type": "points", "positions": pts.ravel().tolist(),
                        "colors": colors.ravel().tolist()}  # fmt: skip
        self._broadcast(json.dumps(self._points))

    # --- solving ---------------------------------------------------------------------------
    def target_of(self, pose: Any) -> Any:
        """A page's 4x4 pose as the solver's target ((2,) point for a planar arm)."""
        t = np.asarray(pose, dtype=np.float64).reshape(4, 4)
        if not np.isfinite(t).all():
            raise KinoptError("target pose must be finite")
        if self.whole:
            return t
        return t[:2, 3].copy() if self.planar else np.linalg.inv(self.drawing.base) @ t

    def _solve(self, msg: dict[str, Any]) -> None:
        started = time.perf_counter()
        name = str(msg.get("name", "tip"))
        try:
            if name not in self.frames:
                raise KinoptError(f"no target named {name!r}")
            target = self.target_of(msg["pose"])
            res: Any
            if self.whole:
                res = self.tasks.solve({name: target}, q0=self.q)
                error = float(res.errors[name].get("position", 0.0))
            else:
                res = self.solver.solve(target, q0=self.q)
                error = float(res.position_error)
            ok = bool(res.success)
            status = "converged" if ok else f"failed: {res.status.name.lower()}"
            if ok:
                self.q = res.q.copy()
        except KinoptError as exc:
            ok, status, error = False, f"bad target: {exc}", float("nan")
        self.solve_times.append(time.perf_counter() - started)
        reply = {
            "type": "state", "id": msg.get("id"), "t": msg.get("t"), "success": ok,
            "status": status, "error": error if np.isfinite(error) else None,
            "solve_ms": 1e3 * (time.perf_counter() - started), "poses": self._poses(self.q),
            "spheres": self._spheres(self.q),
            "tip": self._tip_pose(self.q, name if name in self.frames else "tip").ravel().tolist(),
            "q": self.q.tolist(),
        }  # fmt: skip
        self._broadcast(json.dumps(reply))

    def _broadcast(self, text: str) -> None:
        loop = self._loop
        if loop is None:
            return
        for client in list(self._clients):
            loop.call_soon_threadsafe(_send, client, text)

    # --- serving ---------------------------------------------------------------------------
    def _application(self) -> Any:
        import tornado.web
        import tornado.websocket

        viewer = self
        script = resources.files("kinopt.viewer").joinpath("static/viewer.js").read_bytes()

        class Page(tornado.web.RequestHandler):
            def get(self) -> None:
                self.set_header("Content-Type", "text/html; charset=utf-8")
                self.write(PAGE)

        class Script(tornado.web.RequestHandler):
            def get(self) -> None:
                self.set_header("Content-Type", "text/javascript; charset=utf-8")
                self.write(script)

        class Mesh(tornado.web.RequestHandler):
            def get(self, k: str) -> None:
                i = int(k)
                if not 0 <= i < len(viewer._meshes):
                    raise tornado.web.HTTPError(404)
                self.set_header("Content-Type", "application/octet-stream")
                self.write(viewer._meshes[i])

        class Socket(tornado.websocket.WebSocketHandler):
            def open(self, *args: Any) -> None:
                viewer._clients.add(self)
                self.write_message(json.dumps(viewer.scene_message()))
                for extra in (viewer._playback, viewer._points):
                    if extra is not None:
                        self.write_message(json.dumps(extra))

            def on_message(self, message: str | bytes) -> None:
                try:
                    msg = json.loads(message)
                except ValueError:
                    return
                if isinstance(msg, dict) and msg.get("type") == "target":
                    viewer._worker.submit(msg)

            def on_close(self) -> None:
                viewer._clients.discard(self)

            def check_origin(self, origin: str) -> bool:  # (the page's own host only)
                return bool(super().check_origin(origin))

        return tornado.web.Application([
            (r"/", Page), (r"/viewer.js", Script), (r"/mesh/(\d+)\.bin", Mesh), (r"/ws", Socket),
        ])  # fmt: skip

    def start(self) -> str:
        """Serve in a background thread; returns the page's URL."""
        if self._thread is not None:
            return self.url
        self._thread = threading.Thread(target=self._serve, name="kinopt-viewer", daemon=True)
        self._thread.start()
        self._ready.wait()
        if self._server is None:
            raise KinoptError(f"cannot listen on {self.host}:{self.port}")
        return self.url

    @property
    def url(self) -> str:
        return f"http://{self.host}:{self.port}/"

    def _serve(self) -> None:
        import tornado.httpserver
        import tornado.netutil

        loop = asyncio.new_event_loop()
        asyncio.set_event_loop(loop)
        try:
            sockets = tornado.netutil.bind_sockets(self.port, self.host)
        except OSError:
            self._ready.set()
            return
        self.port = int(sockets[0].getsockname()[1])
        server = tornado.httpserver.HTTPServer(self._application())
        server.add_sockets(sockets)
        self._server, self._loop = server, loop
        self._ready.set()
        loop.run_forever()
        server.stop()
        loop.run_until_complete(loop.shutdown_asyncgens())
        loop.close()

    def serve_forever(self) -> None:
        """Serve until interrupted (Ctrl-C)."""
        self.start()
        assert self._thread is not None
        try:
            self._thread.join()
        except KeyboardInterrupt:
            pass
        finally:
            self.close()

    def close(self) -> None:
        """Stop serving and the solver thread."""
        self._worker.close()
        if self._loop is not None:
            self._loop.call_soon_threadsafe(self._loop.stop)
        if self._thread is not None:
            self._thread.join()
        self._loop = None
        self._thread = None

    def __enter__(self) -> Viewer:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _send(client: Any, text: str) -> None:
    from tornado.websocket import WebSocketClosedError

    try:
        client.write_message(text)
    except WebSocketClosedError:  # (a page that closed meanwhile)
        pass
