"""The documentation site (mkdocs.yml, docs/): every page is in the navigation, every public
module in the API reference, every name ``kinopt`` exports in its index. (CI builds the site
with ``mkdocs build --strict``: a broken link or a docstring it cannot read fails it.)"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import kinopt

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"


def _public_modules() -> list[str]:
    """Modules of src/kinopt with an ``__all__`` (a package's ``__init__`` where it defines
    what it exports, not where it re-exports; the command line, documented in docs/cli.md,
    left out)."""
    out = []
    src = ROOT / "src"
    for path in sorted((src / "kinopt").rglob("*.py")):
        parts = list(path.relative_to(src).with_suffix("").parts)
        init = parts[-1] == "__init__"
        parts = parts[:-1] if init else parts
        if "cli" in parts or any(p.startswith("_") for p in parts):
            continue
        tree = ast.parse(path.read_text())
        exports = [node for node in tree.body if isinstance(node, ast.Assign)
                   and any(getattr(t, "id", "") == "__all__" for t in node.targets)]  # fmt: skip
        defined = {node.name for node in tree.body
                   if isinstance(node, ast.FunctionDef | ast.ClassDef)}  # fmt: skip
        if exports and (not init or defined & set(ast.literal_eval(exports[0].value))):
            out.append(".".join(parts))
    return out


def test_every_public_module_is_in_the_api_reference() -> None:
    documented = set()
    for page in (DOCS / "api").glob("*.md"):
        documented |= set(re.findall(r"^::: (\S+)$", page.read_text(), flags=re.M))
    missing = sorted(set(_public_modules()) - documented)
    assert not missing, f"add to a docs/api page: {missing}"
    assert len(documented) >= 60


def test_the_api_index_lists_every_name_kinopt_exports() -> None:
    index = (DOCS / "api" / "index.md").read_text()
    missing = [name for name in kinopt.__all__ if f"`kinopt.{name}`" not in index]
    assert not missing, missing


def test_every_page_is_in_the_navigation() -> None:
    nav = (ROOT / "mkdocs.yml").read_text()
    pages = [p.relative_to(DOCS).as_posix() for p in DOCS.rglob("*.md")]
    missing = [p for p in pages if p not in nav]
    assert not missing, missing
