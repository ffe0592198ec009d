"""The README's Python examples run as written, every one; so do the documentation pages'
self-contained ones."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).parents[1]
README = ROOT / "README.md"
PAGES = sorted((ROOT / "docs").glob("*.md"))


def _blocks(path: Path) -> list[str]:
    return re.findall(r"```python\n(.*?)```", path.read_text(), flags=re.S)


README_BLOCKS = _blocks(README)
# A page's blocks run up to the first that needs what a reader supplies (a Dask cluster):
# the later ones continue its session. Robot files come from kinopt.robots, example files
# from kinopt.examples; a block that writes a file writes it in a fresh folder.
NEEDS_READER = re.compile(r"scheduler=")


def _runnable(path: Path) -> list[str]:
    blocks = _blocks(path)
    first = next((i for i, b in enumerate(blocks) if NEEDS_READER.search(b)), len(blocks))
    return blocks[:first]


PAGE_BLOCKS = {p: _runnable(p) for p in PAGES}


def test_the_readme_and_the_pages_have_runnable_examples() -> None:
    assert len(README_BLOCKS) >= 3 and sum(map(len, PAGE_BLOCKS.values())) >= 16
    assert len(README.read_text().splitlines()) <= 250


@pytest.mark.parametrize("block", README_BLOCKS, ids=lambda b: b.splitlines()[3][:40])
def test_readme_example_runs(block: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    exec(compile(block, str(README), "exec"), {})


@pytest.mark.parametrize("page", [p for p in PAGES if PAGE_BLOCKS[p]], ids=lambda p: p.name)
def test_a_pages_examples_run_in_order(page: Path, tmp_path: Path,
                                       monkeypatch: pytest.MonkeyPatch) -> None:  # fmt: skip
    """A page's blocks are one session: later blocks continue the earlier ones'."""
    monkeypatch.chdir(tmp_path)
    session: dict[str, object] = {}
    exec("import numpy as np\nimport kinopt", session)
    for block in PAGE_BLOCKS[page]:
        exec(compile(block, str(page), "exec"), session)
