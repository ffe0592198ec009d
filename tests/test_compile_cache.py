"""Compiled once per machine: a second process loads every kernel from Numba's cache, the
cache does not grow from process to process, a cache that cannot be read or written never
stops a run, and budgets do not count compiling (kinopt._jit).

The subprocess tests run on a private copy of the package's cache (``NUMBA_CACHE_DIR``), so
the test suite's other workers, which write the package's own cache at the same time, can
neither race with them nor hide a miss.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from numba import types
from numba.core import config, event

import kinopt
import kinopt._cache as package_cache
from kinopt._jit import compile_seconds, holds_function, kernel, solve_clock

TESTS = Path(__file__).resolve().parent


def _private_cache(tmp: Path) -> dict[str, str]:
    """An environment whose Numba cache is a copy of the package's cache files as they
    are now (each file whole: Numba writes them by renaming), in ``tmp``."""
    sources = package_cache._cache_folders()  # (the in-tree ones: CACHE_DIR unset)
    config.CACHE_DIR = str(tmp)  # (the fixture puts it back)
    targets = package_cache._cache_folders()  # their counterparts under NUMBA_CACHE_DIR
    config.CACHE_DIR = ""
    for folder, target in zip(sources, targets, strict=True):
        if not folder.is_dir():
            continue
        target.mkdir(parents=True, exist_ok=True)
        for f in folder.iterdir():
            if f.suffix in (".nbi", ".nbc", ".stamp"):
                shutil.copy2(f, target / f.name)
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp), PYTHONUNBUFFERED="1")
    env.pop("NUMBA_DISABLE_JIT", None)
    return env


def _run(args: list[str], env: dict[str, str]) -> subprocess.CompletedProcess[str]:
    out = subprocess.run([sys.executable, *args], env=env, capture_output=True, text=True,
                         cwd=TESTS, check=False)  # fmt: skip
    assert out.returncode == 0, out.stderr[-3000:]
    return out


def _audit(env: dict[str, str]) -> dict[str, Any]:
    out = _run([str(TESTS / "compile_audit.py")], env)
    report: dict[str, Any] = json.loads(out.stdout.strip().splitlines()[-1])
    report["stderr"] = out.stderr
    return report


def _files(root: Path) -> dict[str, int]:
    return {str(p.relative_to(root)): p.stat().st_size for p in root.rglob("*.nb[ic]")}


@pytest.fixture(autouse=True)
def _package_cache_in_tree(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(config, "CACHE_DIR", "")  # _private_cache reads the in-tree folders


def test_a_second_process_compiles_nothing_for_any_capability(tmp_path: Path) -> None:
    """Every public capability (tests/compile_audit.py: IK of each model kind and method,
    batch, tracking, reach, plan_motion, plan_path, task stacks, MPC, the viewer's solver)
    run in a fresh process, then in a second one with the same cache: the second compiles
    nothing (Numba's compile events) and writes no cache file."""
    env = _private_cache(tmp_path)
    _audit(env)  # loads what the suite compiled already, compiles and saves the rest
    before = _files(tmp_path)
    second = _audit(env)
    compiled = {step: names for step, names in second["steps"].items() if names}
    assert compiled == {}, f"compiled again in a second process: {compiled}"
    assert _files(tmp_path) == before
    assert "compiling" not in second["stderr"]


PLANNERS = textwrap.dedent(
    """
    import numpy as np

    import kinopt

    arm = kinopt.PlanarArm([3, 2, 2])
    plan = kinopt.plan_motion(arm, [np.pi / 2] * 3, [2, 1], stages=4, restarts=1, time_budget=None,
                              limits=(-3 * np.pi / 4, 3 * np.pi / 4))
    assert plan.success, plan.message
    five = kinopt.PlanarArm([1.0] * 5)
    scene = kinopt.Scene([{"type": "sphere", "center": [2.5, 1.5, 0.0], "radius": 0.6}])
    kinopt.plan_path(five, np.zeros(5), np.array([1.2, 0, 0, 0, 0]), scene=scene, stages=4,
                     restarts=0)
    """
)

CALLERS_FUNCTIONS = textwrap.dedent(
    """
    import numpy as np
    from numba import njit

    from kinopt.optimize.bfgs import bfgs
    from kinopt.optimize.linesearch import line_search
    from kinopt.optimize.lm import levenberg_marquardt

    @njit
    def quad(x, args, g):  # a caller's own objective: compiled in every process, never cached
        g[:] = 2.0 * (x - 1.0)
        return float(((x - 1.0) ** 2).sum())

    @njit
    def residual(x, args, r, jac):
        r[:] = x - 1.0
        jac[:, :] = np.eye(x.shape[0])

    assert bfgs(quad, np.zeros(2)).success
    assert line_search(quad, np.zeros(2), np.ones(2)).success
    assert levenberg_marquardt(residual, np.zeros(2), 2).success
    """
)


def _processes_leave_the_cache_unchanged(script_text: str, count: int, tmp_path: Path) -> None:
    """``count`` processes of a script on a private cache: after the first, none compiles a
    cached kernel or adds or changes a cache file."""
    cache = tmp_path / "cache"
    env = _private_cache(cache)
    script = tmp_path / "script.py"
    script.write_text(script_text)
    _run([str(script)], env)
    first = _files(cache)
    for _ in range(count - 1):
        out = _run([str(script)], env)
        assert "compiling" not in out.stderr
    assert _files(cache) == first


def test_the_cache_does_not_grow_over_ten_processes(tmp_path: Path) -> None:
    """The crash of issue 32: each process that passed a function to a cached kernel (the
    planners passed their merit functions) added a ~428 kB file and an index entry, until
    Numba failed to write the index. Ten processes of plan_motion and plan_path: after the
    first, no cache file appears or changes."""
    _processes_leave_the_cache_unchanged(PLANNERS, 10, tmp_path)


def test_a_callers_function_adds_nothing_to_the_cache(tmp_path: Path) -> None:
    """The generic optimizers called with a caller's own compiled function compile it in
    every process (a dispatcher's type differs from process to process) and keep none of
    it: a second process adds no file and says nothing of compiling kinopt's kernels."""
    _processes_leave_the_cache_unchanged(CALLERS_FUNCTIONS, 2, tmp_path)


UNREADABLE = textwrap.dedent(
    """
    import numpy as np
    import kinopt

    arm = kinopt.PlanarArm([3, 2, 1, 1])
    assert np.allclose(arm.fk(np.zeros(4)), [7.0, 0.0])
    assert arm.jacobian(np.zeros(4)).shape == (2, 4)
    """
)


def test_an_unreadable_cache_is_reported_in_one_line_and_the_run_goes_on(tmp_path: Path) -> None:
    """Every index of the cache overwritten with garbage: the run says so on stderr (one line
    for each kernel it needed), compiles, succeeds, and leaves readable indexes behind, so
    the next run loads them quietly."""
    cache = tmp_path / "cache"
    env = _private_cache(cache)
    script = tmp_path / "solve.py"
    script.write_text(UNREADABLE)
    _run([str(script)], env)  # what this script needs is in the private cache now
    for index in cache.rglob("*.nbi"):
        index.write_bytes(b"\x80\x04not a pickle")
    out = _run([str(script)], env)
    lines = [line for line in out.stderr.splitlines() if "could not be read" in line]
    assert lines, out.stderr
    assert "kinopt: compiling solver kernels for this machine" in out.stderr  # (a cold run)
    assert all(line.startswith("kinopt: the compiled-kernel cache of ") for line in lines)
    again = _run([str(script)], env)
    assert "could not be read" not in again.stderr and "compiling" not in again.stderr


def test_an_unwritable_cache_is_reported_once_and_the_run_goes_on(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """What crashed `kinopt plan` and `kinopt demo`: Numba's index save raising
    (``ReferenceError: underlying object has vanished``). The kernel still runs."""
    from numba.core.caching import IndexDataCacheFile

    def vanished(self: Any, key: Any, data: Any) -> None:
        raise ReferenceError("underlying object has vanished")

    monkeypatch.setattr(config, "CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(IndexDataCacheFile, "save", vanished)

    @kernel
    def twice(x: float) -> float:
        return 2.0 * x

    @kernel
    def thrice(x: float) -> float:
        return 3.0 * x

    assert twice(2.0) == 4.0 and thrice(2.0) == 6.0
    err = capsys.readouterr().err
    assert err.count("could not be written (ReferenceError: underlying object has vanished)") == 1


@pytest.mark.filterwarnings("ignore::numba.core.errors.NumbaExperimentalFeatureWarning")
def test_a_signature_that_holds_a_function_is_never_cached(tmp_path: Path, monkeypatch) -> None:
    """A dispatcher's type carries its address, so such a key never matches again: kept, it
    would add an index entry per process. A plain signature is cached as usual."""
    monkeypatch.setattr(config, "CACHE_DIR", str(tmp_path))

    @kernel
    def call(f: Any, x: float) -> float:
        return f(x)

    @kernel
    def call_in_tuple(fs: Any, x: float) -> float:
        return fs[0](x)

    @kernel
    def square(x: float) -> float:
        return x * x

    assert call(square, 3.0) == 9.0 and call_in_tuple((square,), 2.0) == 4.0
    assert square(2.0) == 4.0
    saved = [p.name.split("-")[0].rsplit(".", 1)[-1] for p in tmp_path.rglob("*.nbi")]
    assert saved == ["square"]
    dispatcher_type = types.Dispatcher(square)
    assert holds_function((types.float64, dispatcher_type))
    assert holds_function((types.Tuple((types.float64, types.UniTuple(dispatcher_type, 2))),))
    assert not holds_function((types.float64, types.Array(types.float64, 1, "C")))


def test_the_solve_clock_stands_still_while_a_kernel_compiles(tmp_path: Path, monkeypatch
                                                              ) -> None:  # fmt: skip
    """Read twice inside Numba's compile of a new kernel, solve_clock gives the same value,
    while compile_seconds grows by the compile's duration: a budget read with it is not
    spent by compiling."""
    monkeypatch.setattr(config, "CACHE_DIR", str(tmp_path))
    reads: list[tuple[float, float]] = []

    class Reader(event.Listener):
        def on_start(self, ev: event.Event) -> None:
            reads.append((solve_clock(), compile_seconds()))

        def on_end(self, ev: event.Event) -> None:
            reads.append((solve_clock(), compile_seconds()))

    @kernel
    def work(x: np.ndarray) -> float:
        total = 0.0
        for i in range(x.shape[0]):
            total += np.sin(x[i]) * np.cos(x[i])
        return total

    with event.install_listener("numba:compile", Reader()):
        work(np.ones(3))
    (clock0, spent0), (clock1, spent1) = reads[0], reads[-1]
    assert spent1 > spent0
    assert abs(clock1 - clock0) < 1e-6


def test_a_search_stopped_by_its_budget_says_so() -> None:
    """The README's plan with a budget every solve outlasts: one start runs (its first
    start, phi = 0, does not meet the constraint within the limits), and the status is
    TIME_BUDGET ("budget spent after 1 of 8 starts"), not "the target may be unreachable"."""
    arm = kinopt.PlanarArm([3, 2, 2])
    plan = kinopt.plan_motion(arm, [np.pi / 2] * 3, [2, 1], stages=20, time_budget=1e-12,
                              limits=(-3 * np.pi / 4, 3 * np.pi / 4))  # fmt: skip
    assert plan.attempts == 1 and not plan.success
    assert plan.status is kinopt.Status.TIME_BUDGET
    assert plan.message.startswith("budget spent after 1 of 8 starts")
    assert "unreachable" not in plan.message
    full = kinopt.plan_motion(arm, [np.pi / 2] * 3, [2, 1], stages=20, time_budget=None,
                              limits=(-3 * np.pi / 4, 3 * np.pi / 4))  # fmt: skip
    assert full.success and full.attempts == 8
