"""Geometric IK by subproblem decomposition (kinopt.analytic): the product-of-exponentials
form against the chain's FK, the structure found on real robots, and every solution the
decomposition returns checked by FK, the configuration the target came from among them."""

from __future__ import annotations

import pickle
import weakref

import numpy as np
import pytest
from robots import CHAINS, urdf_path
from scipy.spatial.transform import Rotation

import kinopt
from kinopt.analytic import kernel
from kinopt.analytic.solver import AnalyticIK
from kinopt.analytic.structure import PoeChain, ik_structure, poe_chain
from kinopt.ik.driver import Outcome
from kinopt.ik.result import AnalyticResult


def chain_of(name: str) -> kinopt.SerialChain:
    _, base, tip = CHAINS[name]
    return kinopt.SerialChain.from_urdf(urdf_path(name), base_link=base, tip_link=tip)


def lanes_errors(lanes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Every lane's position and rotation errors in the lanes block (kernel._check's rows)."""
    ep, er = kernel.LANES * kernel.EP, kernel.LANES * kernel.ER
    return lanes[ep : ep + kernel.LANES], lanes[er : er + kernel.LANES]


def poe_fk(c: PoeChain, q: np.ndarray) -> np.ndarray:
    """The POE formula of kinopt.analytic.structure, written out."""
    r, p = np.eye(3), c.p[0].copy()
    for i in range(c.h.shape[0]):
        r = r @ Rotation.from_rotvec(c.h[i] * q[i]).as_matrix()
        p += r @ c.p[i + 1]
    out = np.eye(4)
    out[:3, :3], out[:3, 3] = r @ c.tip[:3, :3], p
    return out


@pytest.mark.parametrize("name", ["ur5", "panda", "kinova"])
def test_poe_form_reversal_and_holding_a_joint_match_the_chains_fk(name, rng) -> None:
    chain = chain_of(name)
    poe = poe_chain(chain)
    for _ in range(5):
        q = rng.uniform(-2, 2, size=chain.n)
        np.testing.assert_allclose(poe_fk(poe, q), chain.fk(q), atol=1e-12)
        np.testing.assert_allclose(poe_fk(poe.reversed(), q[::-1]), np.linalg.inv(chain.fk(q)),
                                   atol=1e-12)  # fmt: skip
        j = chain.n - 1
        np.testing.assert_allclose(poe_fk(poe.fixed(j, q[j]), np.delete(q, j)), chain.fk(q),
                                   atol=1e-12)  # fmt: skip


EXPECTED = {  # what a person reading the URDF finds
    "ur5": ("three parallel", "5-6 meeting", None),
    "ur3": ("three parallel", "5-6 meeting", None),
    "ur10": ("three parallel", "5-6 meeting", None),
    "z1": ("three parallel", "5-6 meeting", None),
    "kinova": ("spherical wrist", "1-2 intersecting", None),
    "panda": ("spherical shoulder", "1-2 intersecting", 6),  # (joint 7 held)
    "xarm7": ("spherical shoulder", "1-2 intersecting", 6),  # (a rounded pi/2: within tol)
    "talos_left_arm": ("spherical wrist", "1-2 intersecting", 0),  # (joint 1 held)
    "baxter_left_arm": (None, None, None),  # (offset shoulder and wrist)
    "tiago_torso_arm": (None, None, None),  # (a prismatic torso)
}


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_structure_of_each_robot(name) -> None:
    family, position, held = EXPECTED[name]
    chain = chain_of(name)
    if family is None:
        with pytest.raises(kinopt.KinoptError, match="decomposable"):
            AnalyticIK(chain)
        return
    ik = AnalyticIK(chain)
    assert (ik.structure.family, ik.structure.position, ik.fixed_joint) == (family, position, held)
    if chain.n == 6:
        assert ik_structure(chain).family == chain.ik_structure.family == family


@pytest.mark.parametrize(
    "name", ["ur5", "ur10", "z1", "kinova", "panda", "xarm7", "talos_left_arm"]
)
def test_every_solution_reaches_the_target_and_the_source_is_among_them(name, rng) -> None:
    chain = chain_of(name)
    ik = AnalyticIK(chain)
    lo = np.where(np.isfinite(chain.lower), chain.lower, -np.pi)
    hi = np.where(np.isfinite(chain.upper), chain.upper, np.pi)
    for _ in range(25):
        q = rng.uniform(lo, hi)
        target = chain.fk(q)
        held = 0.0 if ik.fixed_joint is None else q[ik.fixed_joint]
        sols = ik.solve(target, q0=q, held=held)
        assert len(sols) >= 1
        assert np.abs(sols[0] - q).max() <= 1e-6  # sorted by distance to q0: q itself first
        for s in sols:
            pose = chain.fk(s)
            assert np.linalg.norm(pose[:3, 3] - target[:3, 3]) <= 1e-12
            assert kinopt.rotation_angle(pose, target) <= 1e-12
            assert ((s >= chain.lower - 1e-12) & (s <= chain.upper + 1e-12)).all()
        # distinct solutions
        for i in range(len(sols)):
            for j in range(i):
                assert np.abs(sols[i] - sols[j]).max() > 1e-7


def test_ur_closed_form_gives_what_subproblem_6_gives(rng) -> None:
    """A UR arm's axes 5 and 6 meet: q1 and q5 come from two subproblems 4 in closed form;
    the general three-parallel route (subproblem 6 and its quartic) on the same chain finds
    the same solutions."""
    from dataclasses import replace

    from kinopt.analytic.data import pack
    from kinopt.analytic.solver import _decomposition

    chain = chain_of("ur10")
    ik, general = AnalyticIK(chain), AnalyticIK(chain)
    assert ik.structure.position == "5-6 meeting"
    poe = poe_chain(chain)
    general.data = pack(
        poe.h, poe.p, poe.tip[:3, :3], chain.lower, chain.upper, -1, axis=poe.h[0],
        point=poe.o[0], tip=poe.tip,
        **_decomposition(poe, replace(ik.structure, position=None), ik.tol),
    )  # fmt: skip
    general.data.setflags(write=False)  # (as AnalyticIK's: the kernel's one compiled type)
    for _ in range(20):
        q = rng.uniform(-np.pi, np.pi, size=6)
        a, b = ik.solve(chain.fk(q), q0=q), general.solve(chain.fk(q), q0=q)
        assert a.shape == b.shape and a.shape[0] >= 1
        # (modulo 2 pi: a wrist flip puts q6 at q0's +- pi, a tie between two copies)
        assert np.abs(np.angle(np.exp(1j * (a - b)))).max() <= 1e-9


def test_iksolver_analytic_returns_every_solution_nearest_first(rng) -> None:
    chain = chain_of("ur5")
    solver = kinopt.IKSolver(chain, method="analytic")
    q = rng.uniform(-3, 3, size=6)
    res = solver.solve(chain.fk(q), q0=q)
    assert res.success and res.method == "analytic"
    assert np.abs(res.q - q).max() <= 1e-9 and res.position_error <= 1e-12
    assert res.solutions.shape[0] >= 2 and np.array_equal(res.solutions[0], res.q)
    # all_solutions is the same census, exact (the restarts census is not needed)
    same = kinopt.solve_ik(chain, chain.fk(q), q0=q, method="analytic", all_solutions=True)
    np.testing.assert_array_equal(same.solutions, res.solutions)
    far = solver.solve(kinopt.pose([3.0, 0.0, 0.0]), q0=q)  # beyond the UR5's reach
    assert far.status == kinopt.Status.UNREACHABLE and not far.success and far.solutions.size == 0


def test_the_fk_check_measures_both_errors_at_every_scale(rng) -> None:
    """kernel._check (all candidates together, from the cosines and sines, the rotation
    error from the Frobenius distance) against the chain's FK: configurations 1e-13 to
    1 rad from the target's."""
    chain = chain_of("ur5")
    g = AnalyticIK(chain).data
    base = rng.uniform(-3, 3, size=6)
    target = chain.fk(base)
    steps = [1e-13, 1e-10, 1e-7, 4e-5, 1e-3, 1e-2, 0.3, 1.0]
    assert len(steps) == kernel.LANES
    qs = [base + step * rng.normal(size=6) / np.sqrt(6) for step in steps]
    lanes = np.zeros(kernel._lanes_size(6))
    for c, q in enumerate(qs):
        for j in range(6):
            lanes[kernel.LANES * (kernel.ROWS + j) + c] = np.cos(q[j])
            lanes[kernel.LANES * (kernel.ROWS + 6 + j) + c] = np.sin(q[j])
    rt = g[kernel.RT : kernel.RT + 9].reshape(3, 3)
    r06 = tuple((target[:3, :3] @ rt.T).ravel().tolist())
    kernel._check(g, lanes, kernel.LANES, r06, tuple(target[:3, 3].tolist()))
    ep, er = lanes_errors(lanes)
    for c, q in enumerate(qs):
        pose = chain.fk(q)
        angle = kinopt.rotation_angle(pose, target)
        assert ep[c] == pytest.approx(np.linalg.norm(pose[:3, 3] - target[:3, 3]), rel=1e-9,
                                      abs=1e-15)  # fmt: skip
        assert er[c] == pytest.approx(angle, rel=1e-9, abs=1e-15), (steps[c], er[c], angle)


def _lanes_of(qs: list[np.ndarray]) -> np.ndarray:
    """A lanes block with lane c at configuration qs[c] (its angle, cosine and sine rows)."""
    n = qs[0].shape[0]
    lanes = np.zeros(kernel._lanes_size(n))
    for c, q in enumerate(qs):
        for j in range(n):
            lanes[kernel.LANES * (kernel.ROWS + j) + c] = np.cos(q[j])
            lanes[kernel.LANES * (kernel.ROWS + n + j) + c] = np.sin(q[j])
            lanes[kernel._angle_row(n, j) + c] = q[j]
    return lanes


def test_the_polish_jacobians_match_finite_differences_of_the_fk(rng) -> None:
    """kernel._jacobians: each lane's Jacobian in the tip's frame (without the tool's
    rotation R_T) against central differences of the chain's FK, and its error rows
    against R^T (t - p) and, near the target, the rotation vector of R^T R* R_T^T
    (SciPy's)."""
    chain = chain_of("kinova")
    g = AnalyticIK(chain).data
    rt = g[kernel.RT : kernel.RT + 9].reshape(3, 3)
    target = chain.fk(rng.uniform(-3, 3, size=6))
    r06 = target[:3, :3] @ rt.T
    qs = [rng.uniform(-3, 3, size=6) for _ in range(kernel.LANES)]
    lanes = _lanes_of(qs)
    kernel._jacobians(g, lanes, tuple(r06.ravel().tolist()), tuple(target[:3, 3].tolist()))
    h = 1e-6
    for c, q in enumerate(qs):
        pose = chain.fk(q)
        r = pose[:3, :3] @ rt.T  # (R_1 ... R_n)
        for j in range(6):
            dq = np.zeros(6)
            dq[j] = h
            up, down = chain.fk(q + dq), chain.fk(q - dq)
            dp = (up[:3, 3] - down[:3, 3]) / (2 * h)
            dr = (up[:3, :3] - down[:3, :3]) @ rt.T / (2 * h)  # d(R_1 ... R_n)/dq_j
            w = r.T @ dr  # (skew)
            column = np.concatenate([r.T @ dp, [w[2, 1], w[0, 2], w[1, 0]]])
            at = kernel._jacobian_row(6, j) + c
            got = lanes[at : at + 6 * kernel.LANES : kernel.LANES]
            np.testing.assert_allclose(got, column, atol=1e-8)
        at = kernel._error_row(6) + c
        error = lanes[at : at + 6 * kernel.LANES : kernel.LANES]
        np.testing.assert_allclose(error[:3], r.T @ (target[:3, 3] - pose[:3, 3]), atol=1e-14)
    # near the target (where the polish works) the error rows are the rotation vector
    q = rng.uniform(-3, 3, size=6)
    target = chain.fk(q + 1e-3 * rng.normal(size=6))
    r06 = target[:3, :3] @ rt.T
    lanes = _lanes_of([q] * kernel.LANES)
    kernel._jacobians(g, lanes, tuple(r06.ravel().tolist()), tuple(target[:3, 3].tolist()))
    vector = Rotation.from_matrix((chain.fk(q)[:3, :3] @ rt.T).T @ r06).as_rotvec()
    error = lanes[kernel._error_row(6) + 3 * kernel.LANES :: kernel.LANES][:3]
    np.testing.assert_allclose(error, vector, rtol=1e-9, atol=1e-20)


def test_the_polish_takes_every_lane_it_is_given_to_the_target_and_no_other(rng) -> None:
    """kernel._polish on lanes 1e-13 to 1e-5 rad from a target's configuration: the lanes
    of ``need`` end within POLISH_TOL of the target, their ANGLE rows back at the source
    (to rounding) and their cosines and sines those of the angles reached; a lane not in
    ``need`` keeps its rows."""
    chain = chain_of("kinova")
    g = AnalyticIK(chain).data
    rt = g[kernel.RT : kernel.RT + 9].reshape(3, 3)
    source = rng.uniform(-2.5, 2.5, size=6)
    target = chain.fk(source)
    r06, t = tuple((target[:3, :3] @ rt.T).ravel().tolist()), tuple(target[:3, 3].tolist())
    offsets = [d * rng.normal(size=6) for d in (1e-13, 1e-11, 1e-9, 1e-7, 1e-6, 1e-5, 3e-5, 1e-2)]
    lanes = _lanes_of([source + d for d in offsets])
    before = lanes.copy()
    kernel._check(g, lanes, kernel.LANES, r06, t)
    need = 0b0111_1110  # (lane 0 and lane 7 left as they are)
    scratch = np.empty(kernel.POLISH_SCRATCH)
    kernel._polish(g, lanes, kernel.LANES, need, r06, t, scratch)
    ep, er = lanes_errors(lanes)
    for c in range(1, 7):
        assert ep[c] <= kernel.POLISH_TOL and er[c] <= kernel.POLISH_TOL, (c, ep[c], er[c])
        reached = lanes[kernel._angle_row(6, 0) + c : kernel._angle_row(6, 6) : kernel.LANES]
        np.testing.assert_allclose(reached, source, atol=1e-12)
        np.testing.assert_allclose(lanes[kernel.LANES * kernel.ROWS + c :: kernel.LANES][:12],
                                   np.concatenate([np.cos(reached), np.sin(reached)]),
                                   atol=1e-15)  # fmt: skip
        pose = chain.fk(reached)
        assert np.linalg.norm(pose[:3, 3] - target[:3, 3]) <= 1e-14
    for c in (0, 7):
        rows = slice(kernel.LANES * kernel.ROWS + c, kernel._angle_row(6, 6), kernel.LANES)
        np.testing.assert_array_equal(lanes[rows], before[rows])
    assert er[7] > 1e-3  # (its check, not moved)


def test_a_straight_wrist_gets_a_member_of_its_family_of_solutions(rng) -> None:
    """A UR5 with q5 = 0 (axis 6 along axes 2-4): only q2 + q3 + q4 + q6 is fixed, and the
    decomposition's q6 (subproblem 1 on a point on its axis) is degenerate. Every such
    target is solved: from q0 = the source, the source comes back (the family's member at
    q0's q6); from q0 0.1 rad away, an exact member (q6 = q0's where the wrist reaches,
    else the middle of its reach). Nearly straight (q5 = 1e-9, 1e-6; the elbow straight
    too, q3 = 0 or 1e-8, for some): q5 from the sine |h2 x R1^T R06 h6|, q6 from the
    points' parts off the axis, every solution exact to 1e-12."""
    chain = chain_of("ur5")
    solver = kinopt.IKSolver(chain, method="analytic")
    for k in range(48):
        q = rng.uniform(-2.5, 2.5, size=6)
        q[4] = (0.0, 1e-9, 1e-6)[k % 3]
        if k % 4 == 3:
            q[2] = (0.0, 1e-8)[k % 2]
        target = chain.fk(q)
        start = q if k % 2 else q + 0.1
        res = solver.solve(target, q0=start)
        assert res.success, (k, q, res.status)
        if k % 4 == 1:  # (with the elbow straight too, exact neighbours of the source count)
            assert np.abs(res.q - q).max() <= 1e-6
        for s in res.solutions:
            pose = chain.fk(s)
            assert np.linalg.norm(pose[:3, 3] - target[:3, 3]) <= 1e-12
            assert kinopt.rotation_angle(pose, target) <= 1e-12


def test_the_limits_arc_test_keeps_every_angle_with_a_copy_inside(rng) -> None:
    """has_copy decides from an angle's cosine and sine alone (the decomposition's prune):
    it keeps every angle some copy of which lies within the limits (SLACK included: at the
    ends to rounding, ranges a hair short of 2 pi, one-sided and no limits) and drops one
    whose every copy is clear of them."""
    from numba import njit

    from kinopt.analytic.limits import SLACK, has_copy, limit_arcs

    @njit
    def kept(theta: np.ndarray, arcs: np.ndarray) -> np.ndarray:
        out = np.empty(theta.shape[0], dtype=np.bool_)
        for i in range(theta.shape[0]):
            out[i] = has_copy((theta[i], np.cos(theta[i]), np.sin(theta[i])), arcs, 0)
        return out

    two_pi = 2 * np.pi
    ranges = [(-np.inf, np.inf), (-np.inf, 0.3), (-1.0, np.inf), (-np.pi, np.pi),
              (-3.14159265, 3.14159265), (0.0, two_pi - 3e-9), (0.8203, 5.4629),
              (-0.01, 0.01), (2.0, 2.0)]  # fmt: skip
    ranges += [tuple(sorted(rng.uniform(-7, 7, 2))) for _ in range(30)]
    for lo, hi in ranges:
        arcs = limit_arcs(np.array([lo]), np.array([hi])).ravel()
        ends = [v for v in (lo - SLACK, hi + SLACK) if np.isfinite(v)]
        near = [e + np.array([-1e-6, -1e-15, 0.0, 1e-15, 1e-6]) for e in ends]
        theta = np.concatenate([rng.uniform(-4 * np.pi, 4 * np.pi, 4000), *near])
        # the truth from the angle: the k with lo - SLACK <= theta + 2 pi k <= hi + SLACK
        first = np.ceil((lo - SLACK - theta) / two_pi)
        last = np.floor((hi + SLACK - theta) / two_pi)
        inside = first <= last
        gap = np.abs(np.angle(np.exp(1j * (theta[:, None] - np.array(ends or [0.0])))))
        clear = ~inside & (gap.min(axis=1) > 1e-9)
        got = kept(theta, arcs)
        assert got[inside].all(), (lo, hi, theta[inside & ~got])
        assert not got[clear].any(), (lo, hi, theta[clear & got])


def test_a_configuration_on_its_limits_is_found_where_the_urdf_is_rounded(rng) -> None:
    """Kinova's axes meet or are parallel only to ~1e-13, so its decomposition's angles are
    off by a few 1e-12 rad: a target whose source sits on joint limits (its joints 2, 3 and
    5 have them) still gets the source back, exact and within the limits (SLACK, then the
    FK check of the clamped angles)."""
    chain = chain_of("kinova")
    solver = kinopt.IKSolver(chain, method="analytic")
    for k in range(12):
        q = rng.uniform(-2.5, 2.5, size=6)
        bounded = np.flatnonzero(np.isfinite(chain.lower))
        on = bounded[k % len(bounded)]
        q[on] = chain.lower[on] if k % 2 else chain.upper[on]
        q = np.clip(q, chain.lower, chain.upper)
        target = chain.fk(q)
        res = solver.solve(target, q0=q)
        assert res.success, (q, res.status)
        assert np.abs(res.q - q).max() <= 1e-9  # (the source: nearest q0 = q)
        for s in res.solutions:
            assert ((s >= chain.lower) & (s <= chain.upper)).all()
            pose = chain.fk(s)
            assert np.linalg.norm(pose[:3, 3] - target[:3, 3]) <= 1e-12
            assert kinopt.rotation_angle(pose, target) <= 1e-12


def test_the_lean_analytic_result_is_a_whole_ikresult(rng) -> None:
    """IKSolver's hot path makes an AnalyticResult without __init__: every field, the ones
    it reads from the kernel's parts and the ones the base class makes on first use, is
    what an IKResult of the same solve says."""
    chain = chain_of("ur5")
    q = rng.uniform(-3, 3, size=6)
    target = chain.fk(q)
    res = kinopt.IKSolver(chain, method="analytic").solve(target, q0=q)
    assert type(res) is AnalyticResult and isinstance(res, kinopt.IKResult)
    assert res.solutions.shape[0] >= 2 and res.status is kinopt.Status.CONVERGED and res.success
    assert res.method == "analytic" and np.array_equal(res.q, res.solutions[0])
    pose = chain.fk(res.q)  # (the errors and the cost: the kernel's, of q)
    ep = np.linalg.norm(pose[:3, 3] - target[:3, 3])
    assert abs(res.position_error - ep) <= 1e-13 and res.position_error <= 1e-12
    assert abs(res.rotation_error - kinopt.rotation_angle(pose, target)) <= 1e-12
    assert res.f == pytest.approx(0.5 * (res.position_error**2 + res.rotation_error**2), rel=1e-9)
    outcome = Outcome(res.q, res.f, 0.0, res.position_error, res.rotation_error, 0, 1, 1, 0,
                      0, 0.0)  # fmt: skip
    whole = kinopt.IKResult(outcome, res.history, (res.method, res.tol, res.rotation_tol),
                            res.time, res.solutions)  # fmt: skip
    for field in ("q", "solutions", "position_error", "rotation_error", "f", "grad_norm", "nit",
                  "nfev", "attempts", "method", "tol", "rotation_tol", "min_error",
                  "optimizer_status", "status", "success", "closest", "message",
                  "time"):  # fmt: skip
        np.testing.assert_equal(getattr(res, field), getattr(whole, field), err_msg=field)
    assert res.to_dict() == whole.to_dict() and repr(res) == repr(whole)
    assert len(res.history) == 0 and res.history.x.shape == (0, 6) and res.time > 0.0
    lost = res.with_status(kinopt.Status.TARGET_LOST)
    assert not lost.success and np.array_equal(lost.q, res.q)
    back = pickle.loads(pickle.dumps(res))
    np.testing.assert_array_equal(back.solutions, res.solutions)
    assert back.message == res.message
    with pytest.raises(AttributeError):
        res.no_such_field  # noqa: B018


def test_the_analytic_hot_path_is_made_once_and_takes_every_input_form(rng) -> None:
    """IKSolver.solve of the analytic method becomes the instance's own closure on the first
    solve (a bound solve taken before then reaches the same one); targets and starts in any
    form (lists, Fortran order, strided, read-only, float32 starts) give the same solutions
    as C-contiguous float64 arrays; an unreachable target gives q0, its status and its cost
    with the solver's orientation weight; a wrong shape is refused by name."""
    chain = chain_of("ur5")
    solver = kinopt.IKSolver(chain, method="analytic")
    early = solver.solve
    q = rng.uniform(-3, 3, size=6)
    target = chain.fk(q)
    reference = early(target, q0=q)
    hot = solver._hot
    assert hot is not None and solver.solve is hot and reference.success
    assert early(target, q0=q).solutions.tolist() == reference.solutions.tolist()
    assert solver._hot is hot
    read_only = target.copy()
    read_only.setflags(write=False)
    strided = np.repeat(q, 2)[::2]
    forms = [(target.tolist(), q.tolist(), 1e-12), (np.asfortranarray(target), strided, 1e-12),
             (read_only, q.astype(np.float32), 1e-12)]  # fmt: skip
    for t, start, tol in forms:
        got = solver.solve(t, q0=start)
        assert got.success and got.solutions.shape == reference.solutions.shape
        np.testing.assert_allclose(got.solutions, reference.solutions, atol=tol)
    default = solver.solve(target)  # (from the default start: the same solutions, its copies)
    assert default.success and default.solutions.shape == reference.solutions.shape
    for s in default.solutions:
        assert np.linalg.norm(chain.fk(s)[:3, 3] - target[:3, 3]) <= 1e-12
    far = solver.solve(kinopt.pose([3.0, 0.0, 0.0]), q0=q)
    assert far.status == kinopt.Status.UNREACHABLE and np.array_equal(far.q, q)
    for w in (0.5, 2.0):  # (the cost of q0 there, with the solver's orientation weight)
        res = kinopt.IKSolver(chain, method="analytic", orientation_weight=w).solve(
            kinopt.pose([3.0, 0.0, 0.0]), q0=q
        )
        pose = chain.fk(q)
        ep, er = (
            np.linalg.norm(pose[:3, 3] - [3.0, 0.0, 0.0]),
            kinopt.rotation_angle(pose, np.eye(4)),
        )
        assert res.position_error == pytest.approx(ep, rel=1e-12) and er > 0.1
        assert res.rotation_error == pytest.approx(er, rel=1e-9)
        assert res.f == pytest.approx(0.5 * (ep**2 + (w * er) ** 2), rel=1e-9)
    # (shapes the compiled entry gets to see, by their strides, and refuses: the general
    # conversion then names what is wrong)
    for bad in (np.eye(3), target[:3], np.vstack([target, target[:1]]), target.ravel()):
        with pytest.raises(kinopt.KinoptError, match="target"):
            solver.solve(bad)
    for bad_q in (np.zeros(5), np.zeros(7), np.zeros((6, 1))):
        with pytest.raises(kinopt.KinoptError, match="q0"):
            solver.solve(target, q0=bad_q)


def test_every_kinova_solution_is_within_1e_12_m_by_the_chains_own_fk() -> None:
    """Kinova's candidates land up to 1e-12 off (its URDF's axes meet only to 5e-13): the
    kernel's check and SerialChain.fk measure the same error to ~1e-15, so a candidate the
    check put a hair under 1e-12 could be 1.0002e-12 by the chain's FK (these three
    sources, from the benchmark's 10,000, were: the polish bar now leaves a margin)."""
    chain = chain_of("kinova")
    solver = kinopt.IKSolver(chain, method="analytic")
    for q in ([2.3276729850213407, 2.0434096262832853, 1.762062966365372, -0.26453064913910973,
               2.995812419215004, 0.7238676024921342],
              [-2.2443381750101596, 4.942427552435252, 4.579594954850503, -0.6140877491851002,
               3.0954225335426653, -2.949539595392873],
              [-1.0567036359932631, 4.0524185148406735, 1.6174923852697578, 0.13293595786718537,
               3.9998594610819618, 2.7674663996408713]):  # fmt: skip
        target = chain.fk(np.array(q))
        res = solver.solve(target, q0=chain.default_start())
        assert res.success
        for s in res.solutions:
            pose = chain.fk(s)
            assert np.linalg.norm(pose[:3, 3] - target[:3, 3]) <= 1e-12
            assert kinopt.rotation_angle(pose, target) <= 1e-12


def test_the_hot_path_uses_an_output_array_again_only_where_nothing_holds_it(rng) -> None:
    """A result, its q, its solutions or a view of them kept keeps its answer through later
    solves (each holds the output array); a loop that drops each result runs on two arrays,
    taken in turn."""
    chain = chain_of("ur5")
    solver = kinopt.IKSolver(chain, method="analytic")
    targets = [chain.fk(q) for q in rng.uniform(-3, 3, size=(8, 6))]
    first = [solver.solve(t) for t in targets[:4]]
    expect = [r.solutions.copy() for r in first]
    kept_q = solver.solve(targets[4]).q
    q_copy = kept_q.copy()
    kept_rows = solver.solve(targets[5]).solutions[1:]
    rows_copy = kept_rows.copy()
    kept_memory = memoryview(solver.solve(targets[6]).q)
    memory_copy = np.array(kept_memory)
    for t in targets * 3:  # (results dropped at once, then rebound: the arrays used again)
        solver.solve(t)
        res = solver.solve(t)
    for r, e in zip(first, expect, strict=True):
        np.testing.assert_array_equal(r.solutions, e)
    np.testing.assert_array_equal(kept_q, q_copy)
    np.testing.assert_array_equal(kept_rows, rows_copy)
    np.testing.assert_array_equal(np.array(kept_memory), memory_copy)
    arrays = [weakref.ref(solver.solve(t)._out) for t in targets]  # (not held by this test)
    assert all(a() is not None for a in arrays) and len({id(a()) for a in arrays}) == 2
    assert res.success
    held = [solver.solve(t) for t in targets]
    assert len({id(r._out) for r in held}) == len(targets)
    for r, t in zip(held, targets, strict=True):
        assert np.linalg.norm(chain.fk(r.q)[:3, 3] - t[:3, 3]) <= 1e-12


def test_iksolver_auto_falls_back_to_lm_and_analytic_refuses_what_it_cannot_solve() -> None:
    chain = chain_of("ur5")
    auto = kinopt.IKSolver(chain, method="auto")
    res = auto.solve(kinopt.pose([3.0, 0.0, 0.0]))
    assert not res.success and res.nit > 0  # (LM ran: the least-squares answer)
    baxter = chain_of("baxter_left_arm")
    assert kinopt.IKSolver(baxter, method="auto").solve(baxter.fk(baxter.default_start())).success
    with pytest.raises(kinopt.KinoptError, match="decomposable"):
        kinopt.IKSolver(baxter, method="analytic")
    with pytest.raises(kinopt.KinoptError, match="pose targets"):
        kinopt.IKSolver(chain, method="analytic", orientation=None)
    with pytest.raises(kinopt.KinoptError, match="SerialChain"):
        kinopt.IKSolver(kinopt.PlanarArm([1, 1]), method="analytic")
    ball = kinopt.Scene([{"type": "sphere", "center": [2, 2, 2], "radius": 0.1}])
    with pytest.raises(kinopt.KinoptError, match="scene"):
        kinopt.IKSolver(chain, method="analytic", scene=ball)
    solver = kinopt.IKSolver(chain, method="analytic")
    with pytest.raises(kinopt.KinoptError, match="target"):
        solver.solve(np.full((4, 4), np.nan))
    with pytest.raises(kinopt.KinoptError, match="q0 must lie within the joint limits"):
        solver.solve(chain.fk(np.zeros(6)), q0=np.full(6, 7.0))


def test_seven_joints_search_the_held_joint_and_solve_exactly(rng) -> None:
    chain = chain_of("panda")
    solver = kinopt.IKSolver(chain, method="analytic")
    for _ in range(20):
        q = rng.uniform(chain.lower, chain.upper)
        start = rng.uniform(chain.lower, chain.upper)  # (a random seed, as TRAC-IK's protocol)
        res = solver.solve(chain.fk(q), q0=start)
        assert res.success and res.position_error <= 1e-12 and res.rotation_error <= 1e-12
        for s in res.solutions:
            pose = chain.fk(s)
            assert np.linalg.norm(pose[:3, 3] - chain.fk(q)[:3, 3]) <= 1e-12
            assert ((s >= chain.lower) & (s <= chain.upper)).all()
        if res.nit == 0:  # (found by the search: every solution at one held angle)
            assert np.ptp(res.solutions[:, 6]) == 0.0
    # q0's own held angle first: the source configuration comes back when it is q0
    q = rng.uniform(chain.lower, chain.upper)
    assert np.abs(solver.solve(chain.fk(q), q0=q).q - q).max() <= 1e-9
    far = solver.solve(kinopt.pose([2.0, 0.0, 0.5]))  # (out of reach: LM's answer, not a success)
    assert not far.success and far.nit > 0


def test_analytic_batch_matches_solve_and_tracking_follows_the_nearest_solution(rng) -> None:
    for name in ("ur5", "panda"):
        chain = chain_of(name)
        lo = np.where(np.isfinite(chain.lower), chain.lower, -np.pi)
        hi = np.where(np.isfinite(chain.upper), chain.upper, np.pi)
        targets = np.array([chain.fk(rng.uniform(lo, hi)) for _ in range(12)])
        targets[3, 0, 3] = 5.0  # (out of reach)
        solver = kinopt.IKSolver(chain, method="analytic")
        batch = solver.solve_batch(targets)
        for i, t in enumerate(targets):
            one = solver.solve(t)
            assert batch.success[i] == one.success
            np.testing.assert_array_equal(batch.q[i], one.q)
        assert not batch.success[3] and batch.success.sum() == 11
    chain = chain_of("ur5")
    q = np.array([0.3, -1.2, 1.4, -0.6, 1.1, 0.4])
    tracker = kinopt.Tracker(chain, q0=q, method="analytic", max_step=0.05)
    for k in range(1, 40):  # a smooth path in joint space: tracked exactly, no branch jump
        res = tracker.step(chain.fk(q + 0.01 * k * np.sin(np.arange(6) + 1.0)))
        assert res.success and res.position_error <= 1e-12
    np.testing.assert_allclose(tracker.q, q + 0.39 * np.sin(np.arange(6) + 1.0), atol=1e-9)


def test_all_solutions_without_limits_and_bad_input() -> None:
    chain = chain_of("kinova")
    lo = np.where(np.isfinite(chain.lower), chain.lower, -np.pi)
    hi = np.where(np.isfinite(chain.upper), chain.upper, np.pi)
    target = chain.fk(lo + 0.37 * (hi - lo))  # (a generic pose: 8 solutions)
    inside = AnalyticIK(chain).solve(target)
    everywhere = AnalyticIK(chain, limits=False).solve(target)
    assert len(everywhere) == 8 and 1 <= len(inside) <= len(everywhere)
    solver = kinopt.IKSolver(chain, method="analytic")
    skew = target.copy()
    skew[:3, :3] *= 1.01  # (not a rotation)
    with pytest.raises(kinopt.KinoptError, match="rigid transform"):
        solver.solve(skew)
    with pytest.raises(kinopt.KinoptError, match="4x4"):
        solver.solve(np.eye(3))
    with pytest.raises(kinopt.KinoptError, match="held_search"):
        kinopt.IKSolver(chain, method="analytic", held_search="random")
