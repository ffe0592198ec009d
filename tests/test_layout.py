"""The package's layout rules, read from the source: no module reads another module's
private attributes or imports its private names (a name a module shares is public)."""

from __future__ import annotations

import ast
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "src" / "kinopt"
# attributes of other libraries' objects read by design (NamedTuple's own API)
ALLOWED = {"_replace", "_fields", "_asdict", "_make"}


def _modules() -> dict[str, ast.Module]:
    return {str(p.relative_to(SRC)): ast.parse(p.read_text()) for p in sorted(SRC.rglob("*.py"))}


def _own_private_names(tree: ast.Module) -> set[str]:
    """Private names a module defines: attributes it assigns, its functions and classes,
    its class-level names."""
    own: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and isinstance(node.ctx, ast.Store):
            own.add(node.attr)
        elif isinstance(node, ast.FunctionDef | ast.ClassDef):
            own.add(node.name)
            if isinstance(node, ast.ClassDef):
                for item in node.body:
                    targets: list[ast.expr] = []
                    if isinstance(item, ast.Assign):
                        targets = item.targets
                    elif isinstance(item, ast.AnnAssign):
                        targets = [item.target]
                    own.update(t.id for t in targets if isinstance(t, ast.Name))
    return {name for name in own if name.startswith("_")}


def test_no_module_reads_another_modules_private_attributes() -> None:
    found = []
    for name, tree in _modules().items():
        own = _own_private_names(tree)
        for node in ast.walk(tree):
            if not (isinstance(node, ast.Attribute) and node.attr.startswith("_")
                    and not node.attr.startswith("__")):  # fmt: skip
                continue
            if isinstance(node.value, ast.Name) and node.value.id in ("self", "cls"):
                continue
            if node.attr in ALLOWED or node.attr in own:
                continue
            found.append(f"{name}:{node.lineno}: {ast.unparse(node)}")
    assert not found, "\n".join(found)


def test_no_module_imports_another_modules_private_names() -> None:
    found = []
    for name, tree in _modules().items():
        for node in ast.walk(tree):
            if not (isinstance(node, ast.ImportFrom) and node.module
                    and node.module.startswith("kinopt")):  # fmt: skip
                continue
            if any(part.startswith("_") for part in node.module.split(".")):
                continue  # (a private module is the package's own plumbing)
            folder = SRC.parent.joinpath(*node.module.split("."))
            found += [f"{name}:{node.lineno}: {a.name} from {node.module}" for a in node.names
                      if a.name.startswith("_") and not a.name.startswith("__")
                      and not (folder / f"{a.name}.py").is_file()]  # fmt: skip
    assert not found, "\n".join(found)
