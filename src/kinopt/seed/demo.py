"""The seed's story, replayed: each step computes its numbers; ``kinopt demo`` shows them.

Kept apart from the CLI so tests can check the very numbers the demo reports.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kinopt._validate import FloatArray
from kinopt.ik import IKResult, solve_ik
from kinopt.models.planar import PlanarArm
from kinopt.models.serial import SerialChain
from kinopt.planning.motion import MotionPlan, plan_motion, solve_plan_from
from kinopt.planning.motion_problem import build_motion
from kinopt.seed.convexity import (
    MinimaCensus,
    SolutionBasins,
    convexity_gap,
    local_minima,
    solution_basins,
)

#: The seed's 4-link arm and target, and the start the demo documents.
SEED_LENGTHS = (3.0, 2.0, 1.0, 1.0)
SEED_TARGET = (0.0, 0.0)
DEMO_Q0 = (0.3, 0.3, 0.3, 0.3)
#: The solution the seed prints (to 4 decimals).
SEED_THETA = (1.5342, 3.7950, 4.5470, 0.7437)

#: The exact census: a UR5 (standard DH, joints within +-2 pi, as the real arm's) and the
#: pose of UR5_Q.
UR5_DH = (
    (0.0, np.pi / 2, 0.089159, 0.0),
    (-0.425, 0.0, 0.0, 0.0),
    (-0.39225, 0.0, 0.0, 0.0),
    (0.0, np.pi / 2, 0.10915, 0.0),
    (0.0, -np.pi / 2, 0.09465, 0.0),
    (0.0, 0.0, 0.0823, 0.0),
)
UR5_Q = (0.4, -1.1, 1.3, -0.8, 1.2, 0.3)

#: Census case: a 2-link arm with the seed's +-3 pi/4 limits and a target behind it.
CENSUS_LENGTHS = (1.0, 1.0)
CENSUS_LIMIT = 3.0 * np.pi / 4.0
CENSUS_TARGET = (-1.5, 0.2)


@dataclass(frozen=True)
class SeedThetaCheck:
    """What the seed's printed theta really gives.

    Attributes:
        theta: the seed's (4,) angles [rad]; tip: F(theta) [m]; error: ||F(theta) - p|| [m].
        grad_norm: ||grad d(theta)|| [m^2/rad] (the seed reports ~1e-10 at its solution).
        nearest: a true solution reached by LM from theta; distance: ||nearest - theta|| [rad].
    """

    theta: FloatArray
    tip: FloatArray
    error: float
    grad_norm: float
    nearest: FloatArray
    distance: float


def seed_arm() -> PlanarArm:
    """The seed's arm, lengths (3, 2, 1, 1)."""
    return PlanarArm(SEED_LENGTHS)


def seed_ik(method: str = "bfgs") -> IKResult:
    """The seed's IK case from the documented start, restarts off."""
    return solve_ik(seed_arm(), SEED_TARGET, q0=DEMO_Q0, method=method, restarts=0,
                    time_budget=None)  # fmt: skip


def check_seed_theta() -> SeedThetaCheck:
    """Evaluate F at the seed's printed theta and find the nearest true solution."""
    arm = seed_arm()
    theta = np.array(SEED_THETA)
    tip = arm.fk(theta)
    jac = arm.jacobian(theta)
    grad = jac.T @ (tip - np.asarray(SEED_TARGET))
    near = solve_ik(arm, SEED_TARGET, q0=theta, method="lm", restarts=0, time_budget=None)
    return SeedThetaCheck(
        theta,
        tip,
        float(np.linalg.norm(tip)),
        float(np.linalg.norm(grad)),
        near.q,
        float(np.linalg.norm(near.q - theta)),
    )


def seed_convexity_gaps(length: float = 1.0) -> tuple[float, float]:
    """Convexity gap at the seed's points (x = 2 pi, y = 0, alpha = 1/2) for the true d.

    Returns (gap with the seed's p = (0, 1), gap with p = (1, 0)): 0 and 2 l.
    """
    arm = PlanarArm([length])
    seed_gap = float(convexity_gap(arm, (0.0, 1.0), [2.0 * np.pi], [0.0], 0.5))
    fixed_gap = float(convexity_gap(arm, (1.0, 0.0), [2.0 * np.pi], [0.0], 0.5))
    return seed_gap, fixed_gap


def census_arm() -> PlanarArm:
    """Two unit links limited to +-3 pi/4, the census example."""
    return PlanarArm(CENSUS_LENGTHS, lower=-CENSUS_LIMIT, upper=CENSUS_LIMIT)


def census(samples: int = 200) -> MinimaCensus:
    """Distinct minima of d for the census example (LM keeps the starts inside the limits)."""
    return local_minima(census_arm(), CENSUS_TARGET, samples=samples, method="lm")


def ur5_chain() -> SerialChain:
    """The UR5 of the exact census (its DH table, every joint within +-2 pi)."""
    return SerialChain.from_dh(UR5_DH, lower=[-2 * np.pi] * 6, upper=[2 * np.pi] * 6)


def exact_census(samples: int = 200, grid: int = 41) -> SolutionBasins:
    """Every solution of the UR5 pose and which one LM reaches from where."""
    chain = ur5_chain()
    return solution_basins(chain, chain.fk(UR5_Q), samples=samples, grid=grid)


#: The seed's motion-planning case and its reported stage velocity.
PLAN_LENGTHS = (3.0, 2.0, 2.0)
PLAN_START = (np.pi / 2, np.pi / 2, np.pi / 2)
PLAN_TARGET = (2.0, 1.0)
PLAN_STAGES = 20
SEED_PHI = (4.0550, 1.5588, 3.1778)
PLAN_LIMIT = 3.0 * np.pi / 4.0


@dataclass(frozen=True)
class SeedPhiCheck:
    """What the seed's reported velocity really is.

    Attributes:
        violation: ||F(theta + phi_seed) - q|| [m] (the seed claims the constraint holds).
        energy: 1/2 ||phi_seed||^2.
        nearest: the constrained stationary point the planner reaches from phi_seed;
            nearest_energy, nearest_distance: its energy and ||nearest - phi_seed||.
        reduced_curvature: smallest eigenvalue of the Lagrangian's Hessian on the constraint's
            tangent space at ``nearest`` (> 0: a strict local minimum).
        best: the lowest-energy velocity found by multi-start; best_energy: its energy.
        distinct_energies: the distinct local-minimum energies the starts found.
    """

    violation: float
    energy: float
    nearest: FloatArray
    nearest_energy: float
    nearest_distance: float
    reduced_curvature: float
    best: FloatArray
    best_energy: float
    distinct_energies: FloatArray


def plan_arm() -> PlanarArm:
    """The seed's 3-link planning arm, lengths (3, 2, 2)."""
    return PlanarArm(PLAN_LENGTHS)


def seed_plan(method: str = "auglag", limits: bool = False, restarts: int = 0) -> MotionPlan:
    """The seed's planning case: s = 20 stages, optionally with the +-3 pi/4 limits."""
    return plan_motion(
        plan_arm(),
        PLAN_START,
        PLAN_TARGET,
        stages=PLAN_STAGES,
        method=method,  # type: ignore[arg-type]
        limits=(-PLAN_LIMIT, PLAN_LIMIT) if limits else None,
        restarts=restarts,
        time_budget=None,  # the demo's story must not depend on the machine's speed
    )


def _reduced_curvature(arm: PlanarArm, theta: FloatArray, phi: FloatArray) -> float:
    """Smallest curvature of L = 1/2|phi|^2 + lam'(F(theta+phi) - q) along null(J)."""
    jac = arm.jacobian(theta + phi)
    lam = np.linalg.lstsq(-jac.T, phi, rcond=None)[0]

    def grad_l(x: FloatArray) -> FloatArray:
        return x + arm.jacobian(theta + x).T @ lam

    h = 1e-6
    hess = np.column_stack(
        [(grad_l(phi + h * e) - grad_l(phi - h * e)) / (2 * h) for e in np.eye(arm.n)]
    )
    null = np.linalg.svd(jac)[2][jac.shape[0] :].T
    return float(np.linalg.eigvalsh(null.T @ (0.5 * (hess + hess.T)) @ null).min())


def check_seed_phi(restarts: int = 49) -> SeedPhiCheck:
    """Check the seed's phi: constraint, stationarity, local minimality, global optimality."""
    arm = plan_arm()
    theta = np.array(PLAN_START)
    phi = np.array(SEED_PHI)
    violation = float(np.linalg.norm(arm.fk(theta + phi) - np.asarray(PLAN_TARGET)))
    # Polish from the seed's phi: a single-stage plan started there.
    problem = build_motion(arm, theta, PLAN_TARGET)
    near = solve_plan_from(problem, phi)
    best = plan_motion(arm, theta, PLAN_TARGET, restarts=restarts, time_budget=None)
    found = best.start_energies[np.isfinite(best.start_energies)]
    distinct = np.unique(np.round(found, 6))
    return SeedPhiCheck(
        violation,
        float(0.5 * phi @ phi),
        near,
        float(0.5 * near @ near),
        float(np.linalg.norm(near - phi)),
        _reduced_curvature(arm, theta, near),
        best.velocities[0],
        best.energy,
        distinct,
    )
