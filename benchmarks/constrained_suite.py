"""The seeded suite of constrained problems of bench_constrained.py, kept as data
(benchmarks/data/constrained_suite.json), and how each entry becomes a
:class:`kinopt.optimize.nlp.ConstrainedProblem` with its start.

    python benchmarks/constrained_suite.py      # rebuild the JSON (seeded: the same file)

Families (100 problems):

- ``planar-ik`` (40): a planar 8-link arm (links 0.5 m, limits +-2.6 rad, capsules of radius
  5 cm) among 3 circles (radius 0.3-0.6 m, centres 1.2-3.5 m from the base), margin 5 cm:
  min 1/2 |F(q) - p|^2 s.t. limits, one capped clearance per (link, circle) and link pair
  (kinopt.ik.constrained); target: the tip of a random clear configuration, start another.
- ``panda-ik`` (30): the Panda (panda_link0 -> panda_hand_tcp, URDF collision spheres, SRDF
  pairs) among 10 spheres (radius 5-10 cm), margin 1 cm: the 6-D pose residual (weight 0.5),
  limits, clearances; target and start as above.
- ``motion`` (20): a planar 10-link arm (links 0.4 m, limits +-2 rad) from a random start to
  a reachable tip target, minimum energy over s = 5, 10 (5 each, among 2 circles, margin
  2 cm, clearances at every waypoint and stage middle), 20 and 50 stages (5 each, limits
  only; 50 stages = 500 variables); start: the arm at rest (phi = 0).
- ``hs`` (10): the Hock-Schittkowski subset of hock_schittkowski.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

import numpy as np

import kinopt
from kinopt.collision import PlanarBodies, Scene
from kinopt.optimize.nlp import ConstrainedProblem
from kinopt.planning.motion import build_motion

sys.path.insert(0, str(Path(__file__).parents[1] / "tests"))
from hock_schittkowski import HS_PROBLEMS
from robots import CHAINS, urdf_path

DATA = Path(__file__).parent / "data" / "constrained_suite.json"


def _planar_arm() -> kinopt.PlanarArm:
    return kinopt.PlanarArm([0.5] * 8, lower=-2.6, upper=2.6)


def _panda() -> kinopt.SerialChain:
    _, base, tip = CHAINS["panda"]
    return kinopt.SerialChain.from_urdf(urdf_path("panda"), base_link=base, tip_link=tip)


def _motion_arm() -> kinopt.PlanarArm:
    return kinopt.PlanarArm([0.4] * 10, lower=-2.0, upper=2.0)


def _clear(model: Any, bodies: Any, scene: Scene, rng: np.random.Generator, margin: float
           ) -> np.ndarray:  # fmt: skip
    while True:
        q = model.random_configuration(rng)
        if min(bodies.clearances(q, scene).values()) >= margin:
            return q


def _circles(rng: np.random.Generator, count: int, lo: float, hi: float, r0: float, r1: float
             ) -> list[dict[str, Any]]:  # fmt: skip
    out = []
    while len(out) < count:
        c = rng.uniform(-hi, hi, 2)
        if lo < np.linalg.norm(c) < hi:
            out.append({"type": "sphere", "center": [float(c[0]), float(c[1]), 0.0],
                        "radius": float(rng.uniform(r0, r1))})  # fmt: skip
    return out


def build() -> list[dict[str, Any]]:
    """The suite's entries (seeded)."""
    rng = np.random.default_rng(11)
    suite: list[dict[str, Any]] = []
    arm = _planar_arm()
    bodies = PlanarBodies(arm, 0.05)
    while sum(e["family"] == "planar-ik" for e in suite) < 40:
        obstacles = _circles(rng, 3, 1.2, 3.5, 0.3, 0.6)
        scene = Scene(obstacles)
        goal = _clear(arm, bodies, scene, rng, 0.05)
        start = _clear(arm, bodies, scene, rng, 0.05)
        suite.append({"family": "planar-ik", "obstacles": obstacles, "margin": 0.05,
                      "target": arm.fk(goal).tolist(), "x0": start.tolist()})  # fmt: skip
    panda = _panda()
    pbodies = kinopt.IKSolver(panda, scene=Scene(), margin=0.01).bodies  # URDF spheres
    while sum(e["family"] == "panda-ik" for e in suite) < 30:
        obstacles = []
        while len(obstacles) < 10:
            c = rng.uniform([-0.7, -0.7, 0.0], [0.7, 0.7, 1.0])
            if np.linalg.norm(c[:2]) > 0.25:
                obstacles.append({"type": "sphere", "center": c.tolist(),
                                  "radius": float(rng.uniform(0.05, 0.1))})  # fmt: skip
        scene = Scene(obstacles)
        goal = _clear(panda, pbodies, scene, rng, 0.01)
        start = _clear(panda, pbodies, scene, rng, 0.01)
        suite.append({"family": "panda-ik", "obstacles": obstacles, "margin": 0.01,
                      "target": panda.fk(goal).tolist(), "x0": start.tolist()})  # fmt: skip
    marm = _motion_arm()
    mbodies = PlanarBodies(marm, 0.05)
    for stages in (5, 10, 20, 50):
        made = 0
        while made < 5:
            start = rng.uniform(-1.5, 1.5, marm.n)
            goal = rng.uniform(-1.5, 1.5, marm.n)
            obstacles: list[dict[str, Any]] = []
            if stages <= 10:
                obstacles = _circles(rng, 2, 1.0, 3.5, 0.2, 0.4)
                scene = Scene(obstacles)
                d = mbodies.clearances
                if min(d(start, scene).values()) < 0.02 or min(d(goal, scene).values()) < 0.02:
                    continue
            suite.append({"family": "motion", "stages": stages, "obstacles": obstacles,
                          "margin": 0.02, "q_start": start.tolist(),
                          "target": marm.fk(goal).tolist()})  # fmt: skip
            made += 1
    for name in HS_PROBLEMS:
        suite.append({"family": "hs", "name": name})
    return suite


def load() -> list[dict[str, Any]]:
    """The stored suite."""
    return json.loads(DATA.read_text())


def problem_of(
    entry: dict[str, Any], cache: dict[str, Any], method: str = "sqp"
) -> tuple[ConstrainedProblem, np.ndarray]:
    """(problem, start) of one entry; ``cache`` keeps the models between calls; ``method``:
    whose IK Hessian (its damping floor, kinopt.ik.constrained.DAMPING_FLOOR) the IK
    families get."""
    fam = entry["family"]
    if fam == "hs":
        case = HS_PROBLEMS[entry["name"]]
        return case.problem, case.x0.copy()
    if fam == "planar-ik":
        arm = cache.setdefault("planar", _planar_arm())
        solver = kinopt.IKSolver(arm, method=method, scene=Scene(entry["obstacles"]),
                                 collision=PlanarBodies(arm, 0.05), margin=entry["margin"],
                                 table_seeds=0)  # fmt: skip
        return solver.constrained_problem(entry["target"]), np.array(entry["x0"])
    if fam == "panda-ik":
        panda = cache.setdefault("panda", _panda())
        solver = kinopt.IKSolver(panda, method=method, scene=Scene(entry["obstacles"]),
                                 margin=entry["margin"], table_seeds=0)  # fmt: skip
        return solver.constrained_problem(np.array(entry["target"])), np.array(entry["x0"])
    marm = cache.setdefault("motion", _motion_arm())
    scene = Scene(entry["obstacles"]) if entry["obstacles"] else None
    mp = build_motion(marm, entry["q_start"], entry["target"], stages=entry["stages"],
                      scene=scene, collision=PlanarBodies(marm, 0.05) if scene else None,
                      margin=entry["margin"])  # fmt: skip
    cache["motion_problem"] = mp
    return mp.constrained(), mp.waypoints(np.zeros(mp.stages * marm.n))


if __name__ == "__main__":
    DATA.parent.mkdir(exist_ok=True)
    entries = build()
    DATA.write_text(json.dumps(entries, indent=0))
    print(f"{len(entries)} problems -> {DATA}")
