"""Collision-free IK among obstacles: Panda among 20 random spheres, a planar 10-link arm
among 10 circles; every claimed success re-checked (coal on the Panda's real meshes).

    python benchmarks/bench_collision.py                     # the tables of RESULTS.md
    python benchmarks/bench_collision.py --targets 1000      # quick

Protocol (kinopt's defaults: ``kinopt.IKSolver(model, scene=scene)``, margin 1 cm; one core,
the compiled solve is single-threaded):

- Panda (panda_link0 -> panda_hand_tcp, its URDF collision meshes as spheres, SRDF pairs):
  ``--scenes`` scenes of 20 spheres, radius 5-15 cm, centres uniform in [-0.8, 0.8]^2 x
  [0, 1.0] m outside a 0.25 m column around the base; per scene, targets are the tool poses
  of uniform in-limit configurations at least the margin clear, starts other such
  configurations (at least 0 clear). Success: pose within 1e-9 m / 1e-9 rad, inside the
  limits, every sphere >= 1 cm clear, re-checked with NumPy; and coal's exact mesh-obstacle
  distance at the returned q is counted (a success coal finds closer than 0 would be a
  false claim). The plain solver (no scene) from the same starts is the reference: how
  many of its successes collide.
- Times: a scene's solves back to back (as IK benchmarks time them; the median and p99),
  and each solve once more right after the re-check of its answer (coal's mesh query and
  NumPy's clearances evict the caches, which costs a solve about as much as it takes warm:
  the time of a solve called amid other work).
- Planar 10-link arm (links 1 m, capsules of radius 0.05 m): scenes of 10 circles, radius
  0.3-0.8 m, centres uniform in the disc of radius 9 m outside 1.5 m of the base; targets and
  starts as above.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from importlib import metadata
from pathlib import Path

import numpy as np

import kinopt
from kinopt.collision import PlanarBodies, Scene

sys.path.insert(0, str(Path(__file__).parents[1] / "tests"))
from coal_oracle import panda_clearance
from robots import CHAINS, urdf_path

MARGIN = 0.01


def panda_scene(rng: np.random.Generator, count: int = 20) -> Scene:
    obstacles = []
    while len(obstacles) < count:
        c = rng.uniform([-0.8, -0.8, 0.0], [0.8, 0.8, 1.0])
        if np.linalg.norm(c[:2]) < 0.25:
            continue
        obstacles.append(
            {"type": "sphere", "center": c.tolist(), "radius": rng.uniform(0.05, 0.15)}
        )
    return Scene(obstacles)


def planar_scene(rng: np.random.Generator, count: int = 10) -> Scene:
    obstacles = []
    while len(obstacles) < count:
        c = rng.uniform(-9.0, 9.0, 2)
        if not 1.5 < np.linalg.norm(c) < 9.0:
            continue
        r = rng.uniform(0.3, 0.8)
        obstacles.append({"type": "sphere", "center": [c[0], c[1], 0.0], "radius": r})
    return Scene(obstacles)


def clear_samples(model, bodies, scene, rng, count: int, margin: float) -> np.ndarray:
    out = []
    while len(out) < count:
        q = model.random_configuration(rng)
        if min(bodies.clearances(q, scene).values()) >= margin:
            out.append(q)
    return np.array(out)


def run(model, make_scene, bodies_of, targets: int, scenes: int, seed: int, coal_check: bool):
    """Per scene: the solves timed back to back (as IK benchmarks time them), the plain
    solver's from the same starts, then every answer re-checked, and each solve timed once
    more right after its re-check (coal's mesh query and NumPy's clearances evict the
    caches: the time of a solve called amid other work)."""
    rng = np.random.default_rng(seed)
    per = targets // scenes
    rows = []
    for _ in range(scenes):
        scene = make_scene(rng)
        solver = kinopt.IKSolver(model, scene=scene, collision=bodies_of(model), margin=MARGIN)
        plain = kinopt.IKSolver(model)
        bodies = solver.bodies
        goals = clear_samples(model, bodies, scene, rng, per, MARGIN)
        starts = clear_samples(model, bodies, scene, rng, per, 0.0)
        poses = [model.fk(q) for q in goals]
        solver.solve(poses[0], q0=starts[0])  # compiled and warm
        plain.solve(poses[0], q0=starts[0])
        found, spent = [], []
        for pose, start in zip(poses, starts, strict=True):
            t0 = time.perf_counter()
            found.append(solver.solve(pose, q0=start))
            spent.append(time.perf_counter() - t0)
        refs, ref_spent = [], []
        for pose, start in zip(poses, starts, strict=True):
            t0 = time.perf_counter()
            refs.append(plain.solve(pose, q0=start))
            ref_spent.append(time.perf_counter() - t0)
        for i, (pose, start, res, ref) in enumerate(zip(poses, starts, found, refs, strict=True)):
            clear = min(bodies.clearances(res.q, scene).values())
            ok = res.success and clear >= MARGIN
            mesh = panda_clearance(res.q, scene.obstacles) if (coal_check and ok) else np.nan
            ref_clear = min(bodies.clearances(ref.q, scene).values())
            ref_hit = ref.success and ref_clear < MARGIN
            t0 = time.perf_counter()
            solver.solve(pose, q0=start)  # (the same answer, after the re-check)
            cold = time.perf_counter() - t0
            rows.append(
                (ok, spent[i] * 1e6, res.attempts, mesh, ref.success, ref_hit,
                 ref_spent[i] * 1e6, res.status.value, cold * 1e6)
            )  # fmt: skip
    return np.array(rows, dtype=float)


def summary(name: str, a: np.ndarray, coal_check: bool) -> dict:
    ok = a[:, 0] > 0
    out = {
        "case": name,
        "targets": int(a.shape[0]),
        "success": float(ok.mean()),
        "median_us": float(np.median(a[:, 1])),
        "p99_us": float(np.percentile(a[:, 1], 99)),
        "after_check_median_us": float(np.median(a[:, 8])),
        "attempts_median": float(np.median(a[:, 2])),
        "plain_success": float(a[:, 4].mean()),
        "plain_colliding": float(a[:, 5].mean()),
        "plain_median_us": float(np.median(a[:, 6])),
        "statuses": {
            str(kinopt.Status(int(k))): int(v)
            for k, v in zip(*np.unique(a[:, 7], return_counts=True), strict=True)
        },
    }
    if coal_check:
        mesh = a[ok, 3]
        out["coal_min_distance"] = float(mesh.min()) if mesh.size else None
        out["coal_colliding"] = int((mesh < 0.0).sum())
        out["coal_below_margin"] = int((mesh < MARGIN - 1e-9).sum())
    return out


def table(results: list[dict]) -> str:
    lines = [
        "| case | targets | collision-free success | median | p99 | median after a re-check | "
        "attempts (median) | "
        "claimed successes coal finds colliding | plain IK: success / of them colliding / median |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in results:
        coal = (
            "-"
            if "coal_colliding" not in r
            else (f"{r['coal_colliding']} (closest {1000 * r['coal_min_distance']:.1f} mm)")
        )
        lines.append(
            f"| {r['case']} | {r['targets']} | {100 * r['success']:.2f} % | "
            f"{r['median_us']:.0f} us | {r['p99_us']:.0f} us | "
            f"{r['after_check_median_us']:.0f} us | {r['attempts_median']:.0f} | "
            f"{coal} | "
            f"{100 * r['plain_success']:.1f} % / {100 * r['plain_colliding']:.1f} % / "
            f"{r['plain_median_us']:.0f} us |"
        )
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--targets", type=int, default=10_000)
    parser.add_argument("--scenes", type=int, default=10)
    parser.add_argument("--out", type=Path, default=None, help="write the results as JSON")
    args = parser.parse_args()
    _, base, tip = CHAINS["panda"]
    panda = kinopt.SerialChain.from_urdf(urdf_path("panda"), base_link=base, tip_link=tip)
    arm = kinopt.PlanarArm([1.0] * 10)
    panda_rows = run(panda, panda_scene, lambda m: None, args.targets, args.scenes, 1, True)
    planar_rows = run(arm, planar_scene, lambda m: PlanarBodies(m, 0.05), args.targets,
                      args.scenes, 2, False)  # fmt: skip
    results = [
        summary("Panda, 20 spheres (r 5-15 cm), margin 1 cm", panda_rows, True),
        summary("planar 10-link, 10 circles, capsules r 5 cm, margin 1 cm", planar_rows, False),
    ]
    print(table(results))
    versions = {p: metadata.version(p) for p in ("numpy", "numba", "coal", "pin")}
    print(f"\nkinopt {kinopt.__version__}, {versions}, Python {platform.python_version()}, "
          f"{platform.machine()} {os.cpu_count()} cores")  # fmt: skip
    for r in results:
        print(r["case"], r["statuses"])
    if args.out is not None:
        args.out.write_text(json.dumps(results, indent=1))


if __name__ == "__main__":
    main()
