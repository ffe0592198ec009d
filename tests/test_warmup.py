"""kinopt.warmup: the groups compile in worker processes into the cache every later process
loads, a group already compiled is left out, and bad arguments are refused."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from numba.core import config
from test_compile_cache import _private_cache

import kinopt._cache as package_cache
from kinopt.cli import main
from kinopt.errors import KinoptError
from kinopt.warmup import GROUPS, warmup

COMPILES_OF_A_GROUP = textwrap.dedent(
    """
    import json, sys
    from numba.core import event

    compiled = []

    class Compiles(event.Listener):
        def on_start(self, ev):
            compiled.append(ev.data["dispatcher"].py_func.__qualname__)

        def on_end(self, ev):
            pass

    event.register("numba:compile", Compiles())
    from kinopt.warmup import GROUPS

    GROUPS[sys.argv[1]]()
    print(json.dumps(compiled))
    """
)


def _kinopt(args: list[str], env: dict[str, str]) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "kinopt.cli", *args], env=env,
                          capture_output=True, text=True, timeout=1800)  # fmt: skip


def test_a_warmed_group_compiles_nothing_in_a_later_process(tmp_path: Path) -> None:
    env = _private_cache(tmp_path)
    first = _kinopt(["warmup", "planar-ik", "--force", "--jobs", "1"], env)
    assert first.returncode == 0, first.stderr
    assert "compiled planar-ik" in first.stdout
    assert "compiling 1 groups of kernels (planar-ik) in 1 processes" in first.stderr
    assert "planar-ik: ready in" in first.stderr
    again = _kinopt(["warmup", "planar-ik"], env)
    assert again.returncode == 0 and "already compiled: planar-ik" in again.stdout
    assert again.stderr == ""  # nothing to compile, nothing said
    later = subprocess.run([sys.executable, "-c", COMPILES_OF_A_GROUP, "planar-ik"], env=env,
                           capture_output=True, text=True, timeout=600)  # fmt: skip
    assert later.returncode == 0, later.stderr
    assert json.loads(later.stdout.strip().splitlines()[-1]) == []
    assert "compiling" not in later.stderr


def test_a_marker_from_other_sources_is_not_warm(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setattr(config, "CACHE_DIR", str(tmp_path))
    package_cache.mark_warm("motion")
    assert package_cache.is_warm("motion")
    marker = package_cache.warm_marker("motion")
    assert marker is not None and marker.parent.is_relative_to(tmp_path)
    marker.write_text("the stamp of other sources")
    assert not package_cache.is_warm("motion")


@pytest.mark.parametrize(
    ("groups", "jobs", "match"),
    [(["nope"], None, r"groups must be among \['analytic-ik'"), (None, 0, "jobs must be"),
     (None, 1.5, "jobs must be")],
)  # fmt: skip
def test_bad_arguments_are_refused(groups, jobs, match) -> None:
    with pytest.raises(KinoptError, match=match):
        warmup(groups, jobs=jobs, force=True)


def test_the_command_refuses_an_unknown_group(capsys) -> None:
    assert main(["warmup", "nope"]) == 2
    assert "groups must be among" in capsys.readouterr().err
    assert set(GROUPS) == {"analytic-ik", "planar-ik", "chain-ik", "motion"}
