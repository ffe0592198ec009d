"""kinopt.MPC beside the same receding-horizon problem written in CasADi and solved by
IPOPT (to convergence) and by CasADi's SQP with qpOASES (one iteration per tick, the
real-time iteration of acados' kind), on the Panda's 6-D circle without obstacles.

    python benchmarks/bench_mpc_casadi.py --ticks 1000

The problem, for every solver: horizon 10, dt 10 ms, variables q_1..q_10; tracking of the
target's next 10 poses (weights 1, the last 10; position error [m] and 0.5 m/rad times the
rotation error), the seed's energy, smoothness and posture terms with kinopt.MPC's default
weights; joint limits as bounds, velocity and acceleration limits as linear rows (the
Panda's datasheet). Not in the CasADi problem: kinopt's terminal braking rows (a
max(v, 0)^2 term) and collision rows (there is no obstacle here). The rotation error in
CasADi is vee(R_t' R - R' R_t) / 2 (the rotation vector to first order; kinopt uses its
own pose residual): the optima agree to the tracking error, not bit for bit. Each solver
closes its own loop (q <- q + v dt) from the same start; warm starts from the previous
tick's solution shifted by a stage (and its multipliers for IPOPT, with IPOPT's warm-start
options). Time per tick: the solver call from Python (CasADi: the Function call; kinopt:
MPC.step), one core.
"""

from __future__ import annotations

import argparse
import os
import platform
import time
from importlib import metadata

import casadi as ca
import numpy as np
from bench_mpc import ALIM, DT, HORIZON, Q0, VLIM, panda_chain

import kinopt

ORIENTATION_WEIGHT = 0.5


def _rotation(axis: np.ndarray, angle: ca.MX) -> ca.MX:
    """Rodrigues' rotation about a unit axis by a symbolic angle."""
    k = ca.DM([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return ca.DM.eye(3) + ca.sin(angle) * k + (1 - ca.cos(angle)) * (k @ k)


def symbolic_fk(chain: kinopt.SerialChain, q: ca.MX) -> tuple[ca.MX, ca.MX]:
    """(position (3,), rotation (3, 3)) of the chain's tip: O_1 M_1(q_1) ... O_n M_n(q_n) tip."""
    origins, axes, _, tip = chain.kernel_data
    rot, pos = ca.DM.eye(3), ca.DM.zeros(3)
    for k in range(chain.n):
        pos = pos + rot @ ca.DM(origins[k][:3, 3])
        rot = rot @ ca.DM(origins[k][:3, :3]) @ _rotation(axes[k], q[k])
    return pos + rot @ ca.DM(tip[:3, 3]), rot @ ca.DM(tip[:3, :3])


def casadi_problem(chain: kinopt.SerialChain, mpc: kinopt.MPC) -> tuple[dict, dict]:
    """The NLP {x, p, f, g} of the module text and its bounds' builders."""
    n, stages, dt = chain.n, HORIZON, DT
    x = ca.MX.sym("x", n * stages)
    p = ca.MX.sym("p", 2 * n + n + stages * 12)  # q0, v0, posture, targets (position, R)
    q0, v0, rest = p[:n], p[n : 2 * n], p[2 * n : 3 * n]
    qs = [q0] + [x[k * n : (k + 1) * n] for k in range(stages)]
    f, g = 0, []
    v_prev = v0
    for k in range(1, stages + 1):
        base = 3 * n + (k - 1) * 12
        p_t = p[base : base + 3]
        r_t = ca.reshape(p[base + 3 : base + 12], 3, 3)
        pos, rot = symbolic_fk(chain, qs[k])
        skew = (r_t.T @ rot - rot.T @ r_t) / 2
        res = ca.vertcat(pos - p_t, ORIENTATION_WEIGHT * ca.vertcat(skew[2, 1], skew[0, 2],
                                                                  skew[1, 0]))  # fmt: skip
        w = 10.0 if k == stages else 1.0
        v = (qs[k] - qs[k - 1]) / dt
        a = (v - v_prev) / dt
        f += 0.5 * w * ca.sumsqr(res) + 0.5 * dt * (mpc.effort_weight * ca.sumsqr(v)
              + mpc.smoothness_weight * ca.sumsqr(a)
              + mpc.posture_weight * ca.sumsqr(qs[k] - rest))  # fmt: skip
        g += [v, a]
        v_prev = v
    return {"x": x, "p": p, "f": f, "g": ca.vertcat(*g)}, {
        "lbx": np.tile(chain.lower, stages), "ubx": np.tile(chain.upper, stages),
        "lbg": np.concatenate([np.concatenate([-mpc.velocity_limit, -mpc.acceleration_limit])]
                              * stages),
        "ubg": np.concatenate([np.concatenate([mpc.velocity_limit, mpc.acceleration_limit])]
                              * stages),
    }  # fmt: skip


def run_casadi(solver: ca.Function, bounds: dict, target: object, ticks: int,
               chain: kinopt.SerialChain) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """Close the loop with a CasADi solver; (seconds per tick, position errors [m])."""
    n = chain.n
    q, v = Q0.copy(), np.zeros(n)
    x = np.tile(Q0, HORIZON)
    lam_g = np.zeros(2 * n * HORIZON)
    lam_x = np.zeros(n * HORIZON)
    times, errors = [], []
    for k in range(ticks):
        t = k * DT
        poses = [target(t + (i + 1) * DT) for i in range(HORIZON)]  # type: ignore[operator]
        par = np.concatenate([q, v, Q0] + [np.concatenate([m[:3, 3], m[:3, :3].T.ravel()])
                                           for m in poses])  # fmt: skip
        began = time.perf_counter()
        sol = solver(x0=x, p=par, lam_g0=lam_g, lam_x0=lam_x, **bounds)
        times.append(time.perf_counter() - began)
        plan = np.array(sol["x"]).ravel()
        lam_g, lam_x = np.array(sol["lam_g"]).ravel(), np.array(sol["lam_x"]).ravel()
        v_new = (plan[:n] - q) / DT
        q, v = q + v_new * DT, v_new
        errors.append(np.linalg.norm(chain.fk(q)[:3, 3] - poses[0][:3, 3]))
        x = np.concatenate([plan[n:], plan[-n:]])  # shifted, the last stage repeated
        lam_g = np.concatenate([lam_g[2 * n :], lam_g[-2 * n :]])
        lam_x = np.concatenate([lam_x[n:], lam_x[-n:]])
    return np.array(times), np.array(errors)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ticks", type=int, default=1000)
    args = parser.parse_args()
    panda = panda_chain()
    start = panda.fk(Q0)
    target = kinopt.scripted_target("circle", start, radius=0.2, speed=0.5, dt=DT)
    mpc = kinopt.MPC(panda, velocity_limit=VLIM, acceleration_limit=ALIM)
    mpc.step(Q0, start)  # load the compiled kernels
    nlp, bounds = casadi_problem(panda, mpc)
    quiet = {"print_time": False}
    ipopt = ca.nlpsol("ipopt", "ipopt", nlp, {**quiet, "ipopt": {
        "print_level": 0, "sb": "yes", "warm_start_init_point": "yes", "tol": 1e-8,
        "warm_start_bound_push": 1e-9, "warm_start_mult_bound_push": 1e-9, "mu_init": 1e-6,
    }})  # fmt: skip
    rti = ca.nlpsol("sqp", "sqpmethod", nlp, {
        **quiet, "qpsol": "qpoases", "max_iter": 1, "print_header": False,
        "print_iteration": False, "print_status": False, "error_on_fail": False,
        "qpsol_options": {"printLevel": "none", "error_on_fail": False},
    })  # fmt: skip
    print(f"- kinopt {kinopt.__version__}, casadi {metadata.version('casadi')}, numba "
          f"{metadata.version('numba')}; {platform.machine()}, {os.cpu_count()} cores, Python "
          f"{platform.python_version()}\n")  # fmt: skip
    print("| solver | ticks | median [ms] | p99 [ms] | RMS after 0.5 s [mm] |")
    print("|---|---|---|---|---|")
    late = np.arange(args.ticks) * DT >= 0.5
    rec = kinopt.simulate(mpc, Q0, target, args.ticks)
    runs = {"kinopt.MPC (defaults: RTI, 1.5 ms budget)": (rec.solve_time, rec.position_error)}
    for name, solver in (("CasADi sqpmethod + qpOASES, 1 iteration (RTI)", rti),
                         ("CasADi + IPOPT, to convergence", ipopt)):  # fmt: skip
        runs[name] = run_casadi(solver, bounds, target, args.ticks, panda)
    for name, (times, errors) in runs.items():
        print(f"| {name} | {args.ticks} | {1e3 * np.median(times):.2f} | "
              f"{1e3 * np.percentile(times, 99):.2f} | "
              f"{1e3 * np.sqrt(np.mean(errors[late] ** 2)):.2f} |")  # fmt: skip


if __name__ == "__main__":
    main()
