"""Collision sphere sets of the Panda side by side: kinopt's fit, VAMP's spherized URDF and
(optionally) a cuRobo sphere file, judged against the URDF's collision meshes.

Per set and link: sphere count; protrusion (sampled: the farthest of 20,000 points on the
spheres' surfaces from the link's mesh solid) and the share of the mesh's vertices and surface
samples the spheres enclose. Then on MotionBenchMaker's 700 Panda problems (VAMP's copy): for
every start and goal, the exact clearance of the meshes from the scene's obstacles (coal, as
placed by Pinocchio), and which sets call it free (every sphere clear of every obstacle) and
which in collision. A set that encloses the meshes never calls a colliding configuration free;
a tight one refuses few of the free ones.

    python benchmarks/bench_spheres.py /work/shared/mbm/panda [--curobo franka_mesh.yml]

The folder holds panda.urdf, panda.srdf, meshes/, panda_spherized.urdf and problems.tar.bz2.
Needs the [test] extra (pinocchio and coal).
"""

from __future__ import annotations

import argparse
import platform
import time
from pathlib import Path
from typing import Any

import numpy as np
import trimesh
import yourdfpy
from mbm import MeshOracle, problems

import kinopt
from kinopt.collision import (
    CollisionModel,
    Scene,
    curobo_sphere_model,
    resolve_mesh_path,
    robot_collision_model,
    spherized_urdf_model,
)


def link_meshes(urdf: Path) -> dict[str, Any]:
    """Each link's collision mesh in its link frame (one trimesh per link)."""
    robot = yourdfpy.URDF.load(str(urdf), build_scene_graph=False, load_meshes=False)
    out = {}
    for link in robot.robot.links:
        parts = []
        for col in link.collisions:
            if col.geometry.mesh is None:
                continue
            m = trimesh.load(resolve_mesh_path(col.geometry.mesh.filename, urdf.parent),
                             force="mesh")  # fmt: skip
            m.apply_transform(np.eye(4) if col.origin is None else col.origin)
            parts.append(m)
        if parts:
            out[link.name] = trimesh.util.concatenate(parts)
    return out


def solids(mesh: Any) -> list[Any]:
    """Bodies whose signed distance is right: watertight bodies, else their convex hulls."""
    mesh = mesh.copy()
    mesh.merge_vertices(merge_tex=True, merge_norm=True)
    return [b if b.is_watertight else b.convex_hull
            for b in mesh.split(only_watertight=False) if len(b.vertices) >= 4]  # fmt: skip


def fit_report(model: CollisionModel, meshes: dict[str, Any], rng: np.random.Generator
               ) -> dict[str, tuple[int, float, float]]:  # fmt: skip
    """link -> (spheres, sampled protrusion [m], share of mesh points enclosed)."""
    out = {}
    for link, mesh in meshes.items():
        centers, radii = model.spheres_of(link)
        if radii.size == 0:
            out[link] = (0, float("nan"), 0.0)
            continue
        samples, _ = trimesh.sample.sample_surface(mesh, 20_000, seed=7)
        pts = np.vstack([mesh.vertices, samples])
        inside = (np.linalg.norm(pts[:, None] - centers[None], axis=2) <= radii[None]).any(1)
        dirs = rng.normal(size=(20_000, 3))
        dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
        k = rng.integers(0, radii.size, 20_000)
        shell = centers[k] + radii[k, None] * dirs
        outside = np.min([np.maximum(-trimesh.proximity.signed_distance(s, shell), 0.0)
                          for s in solids(mesh)], axis=0)  # fmt: skip
        out[link] = (int(radii.size), float(outside.max()), float(inside.mean()))
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("folder", type=Path)
    ap.add_argument("--curobo", type=Path, help="a cuRobo sphere YAML for the Panda")
    args = ap.parse_args()
    urdf, srdf = args.folder / "panda.urdf", args.folder / "panda.srdf"
    robot = kinopt.Robot.from_urdf(urdf)
    t = time.perf_counter()
    sets = {"kinopt": robot_collision_model(urdf, robot, srdf=srdf)}
    built = time.perf_counter() - t
    sets["VAMP"] = spherized_urdf_model(args.folder / "panda_spherized.urdf", robot, srdf=srdf)
    if args.curobo:
        sets["cuRobo"] = curobo_sphere_model(args.curobo, robot, srdf=srdf)
    print(f"# kinopt {kinopt.__version__}, Python {platform.python_version()}, "
          f"{platform.processor() or platform.machine()}; kinopt's model built in {built:.1f} s "
          "(fitted, or read from the sphere cache)")  # fmt: skip
    meshes = link_meshes(urdf)
    rng = np.random.default_rng(0)
    reports = {name: fit_report(m, meshes, rng) for name, m in sets.items()}
    print("\n## Fit to the collision meshes: spheres / protrusion mm / enclosed %\n")
    print("| link | " + " | ".join(sets) + " |")
    print("|---|" + "---|" * len(sets))
    for link in meshes:
        cells = [f"{r[link][0]} / {1000 * r[link][1]:.1f} / {100 * r[link][2]:.1f}"
                 for r in reports.values()]  # fmt: skip
        print(f"| {link} | " + " | ".join(cells) + " |")
    totals = [f"{len(m.radii)} / {1000 * max(v[1] for v in r.values()):.1f} / "
              f"{100 * min(v[2] for v in r.values()):.1f}"
              for m, r in zip(sets.values(), reports.values(), strict=True)]  # fmt: skip
    print("| **all** (worst link) | " + " | ".join(totals) + " |")

    oracle = MeshOracle(urdf)
    rows = []
    for family, _, obstacles, start, goal in problems(args.folder, robot.joint_names):
        scene = Scene(obstacles)
        for q in (start, goal):
            exact = oracle.clearance(q, obstacles)
            free = {}
            for name, m in sets.items():
                s = m.world_spheres(robot, q)
                free[name] = bool(scene.distances(s[:, :3], s[:, 3])[0].min() > 0.0)
            rows.append((family, exact, free))
    print(f"\n## MotionBenchMaker starts and goals ({len(rows)}): called free by each set\n")
    print("| family | meshes free (coal) | " + " | ".join(f"{n}: free of those" for n in sets)
          + " | " + " | ".join(f"{n}: free of colliding" for n in sets) + " |")  # fmt: skip
    print("|---|---|" + "---|" * (2 * len(sets)))
    for family in [*sorted({r[0] for r in rows}), "all"]:
        mine = [r for r in rows if family in ("all", r[0])]
        ok = [r for r in mine if r[1] > 0.0]
        bad = [r for r in mine if r[1] <= 0.0]
        cells = [f"{sum(r[2][n] for r in ok)} / {len(ok)}" for n in sets]
        cells += [f"{sum(r[2][n] for r in bad)} / {len(bad)}" for n in sets]
        print(f"| {family} | {len(ok)} / {len(mine)} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
