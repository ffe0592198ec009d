"""Shared test helpers: seeded randomness and finite differences; the budget audit.

``python -m pytest --budget-audit`` runs the suite with every default wall-clock budget of
the library (IK, task stacks, path and motion plans, MPC ticks) set to 1 ns, so that a
search ends after its first attempt and a tick after its first chunk: a test that passes
normally but fails so depends on how fast the machine is (its claim needs restarts or
iterations the default budget only happens to leave it), and must ask for a count instead
(``restarts=..., time_budget=None``). The tests of the default values themselves
(``test_defaults_reach_tracik_protocol_targets_to_machine_precision``,
``test_default_budget_is_a_time_budget``: "the default is 5 ms") fail there by design.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest

# (module, callable) of every default wall-clock budget, for --budget-audit.
BUDGETED = (
    ("kinopt.ik.solver", "IKSolver.__init__"),
    ("kinopt.ik.task_solver", "StackOptions.__init__"),
    ("kinopt.planning.path", "plan_path"),
    ("kinopt.planning.motion", "plan_motion"),
    ("kinopt.control.mpc", "MPC.__init__"),
    ("kinopt.control.mpc_stack", "StackMPC.__init__"),
)


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption("--budget-audit", action="store_true",
                     help="every default wall-clock budget 1 ns (tests/conftest.py)")  # fmt: skip


def pytest_configure(config: pytest.Config) -> None:
    if not config.getoption("--budget-audit"):
        return
    for module, name in BUDGETED:
        target: Any = importlib.import_module(module)
        for part in name.split("."):
            target = getattr(target, part)
        defaults = target.__kwdefaults__
        assert defaults is not None and defaults.get("time_budget") is not None, name
        defaults["time_budget"] = 1e-9


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(20261214)


def central_difference(
    fun: Callable[[np.ndarray], np.ndarray], x: np.ndarray, h: float = 1e-6
) -> np.ndarray:
    """Jacobian of fun at x by central differences: shape fun(x).shape + (n,)."""
    x = np.asarray(x, dtype=float)
    cols = []
    for i in range(x.shape[0]):
        e = np.zeros_like(x)
        e[i] = h
        cols.append((np.asarray(fun(x + e)) - np.asarray(fun(x - e))) / (2.0 * h))
    return np.stack(cols, axis=-1)


@pytest.fixture(scope="session")
def panda():
    """Franka Panda, panda_link0 -> panda_hand_tcp, from example-robot-data."""
    from robots import CHAINS, urdf_path

    from kinopt import SerialChain

    _, base, tip = CHAINS["panda"]
    return SerialChain.from_urdf(urdf_path("panda"), base_link=base, tip_link=tip)


def tracik_problem(chain, count: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """The TRAC-IK protocol: FK poses of random in-limit configurations, random starts."""
    rng = np.random.default_rng(seed)
    targets = np.array([chain.fk(chain.random_configuration(rng)) for _ in range(count)])
    starts = np.array([chain.random_configuration(rng) for _ in range(count)])
    return targets, starts


@pytest.fixture(scope="session")
def panda_robot():
    """The whole Panda (arm and both fingers, the second a mimic joint) as a Robot."""
    from robots import ROBOTS_DIR

    from kinopt import Robot

    return Robot.from_urdf(ROBOTS_DIR / "panda_description/urdf/panda.urdf")


@pytest.fixture(scope="session")
def talos():
    """Talos on a floating base, and its half-sitting configuration from its SRDF."""
    from robots import ROBOTS_DIR

    from kinopt import Robot

    robot = Robot.from_urdf(ROBOTS_DIR / "talos_data/robots/talos_reduced.urdf", floating_base=True)
    srdf = ROBOTS_DIR / "talos_data/srdf/talos.srdf"
    return robot, robot.srdf_configuration(srdf, "half_sitting")


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """The compile-cache tests last: their fresh processes copy the package's cache as the
    rest of the suite left it, so they load what it compiled instead of compiling it again
    (each file stays whole for pytest-xdist's --dist loadfile)."""
    items.sort(key=lambda item: item.nodeid.startswith("tests/test_compile_cache"))
