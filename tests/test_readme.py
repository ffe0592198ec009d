"""The README's self-contained Python examples run as written."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

README = Path(__file__).parents[1] / "README.md"
BLOCKS = re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.S)
# Blocks that need files or data the reader supplies (a URDF, target arrays, a cluster).
SELF_CONTAINED = [b for b in BLOCKS if not re.search(r"\.urdf|targets|path:|panda|distributed", b)]


def test_the_readme_has_runnable_examples() -> None:
    assert len(SELF_CONTAINED) >= 2


@pytest.mark.parametrize("block", SELF_CONTAINED, ids=lambda b: b.splitlines()[0][:40])
def test_readme_example_runs(block: str) -> None:
    # Later blocks continue the first one's session, which imports numpy and kinopt.
    exec(compile("import numpy as np\nimport kinopt\n" + block, str(README), "exec"), {})
