"""The package's layout rules, read from the source: no module reads another module's
private attributes or imports its private names (a name a module shares is public); no two
modules import each other, directly or around a loop."""

from __future__ import annotations

import ast
import graphlib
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


def _module_name(path: str) -> str:
    parts = ["kinopt", *Path(path).with_suffix("").parts]
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imports(name: str, tree: ast.Module, is_package: bool) -> set[str]:
    """The kinopt modules ``name`` imports, at the top or inside a function (a lazy import
    is an edge too), except under ``if TYPE_CHECKING:`` (no import at run time)."""
    hidden = {id(n) for node in ast.walk(tree) if isinstance(node, ast.If)
              and "TYPE_CHECKING" in ast.unparse(node.test) for n in ast.walk(node)}  # fmt: skip
    package = name if is_package else name.rpartition(".")[0]
    found: set[str] = set()
    for node in ast.walk(tree):
        if id(node) in hidden:
            continue
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                up = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*up, base] if base else up)
            found.add(base)
            found.update(f"{base}.{a.name}" for a in node.names)
    return found


def test_no_import_cycle() -> None:
    """Modules form a hierarchy: none imports, even lazily, a module that imports it back.
    (A package's __init__ re-exports its modules' names: edges into one are not counted.)"""
    trees = _modules()
    modules = {_module_name(path): (path, tree) for path, tree in trees.items()}
    packages = {_module_name(path) for path in trees if path.endswith("__init__.py")}
    graph = {
        name: {m for m in _imports(name, tree, path.endswith("__init__.py"))
               if m in modules and m not in packages and m != name}
        for name, (path, tree) in modules.items()
    }
    try:
        tuple(graphlib.TopologicalSorter(graph).static_order())
    except graphlib.CycleError as err:
        raise AssertionError(f"import cycle: {' -> '.join(err.args[1])}") from None


def test_no_module_is_over_about_800_lines() -> None:
    """A module holds one algorithm or one front end: none over ~800 lines (820 allowed)."""
    long = {path: len(tree_lines) for path in sorted(SRC.rglob("*.py"))
            if (tree_lines := path.read_text().splitlines()) and len(tree_lines) > 820}  # fmt: skip
    assert not long, long
