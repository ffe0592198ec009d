"""A griffe extension for the API reference: kinopt's docstrings cross-reference in Sphinx's
roles (``:class:`~kinopt.Scene```, ``:meth:`solve```); this turns each into a Markdown link
that mkdocs-autorefs resolves (the short name shown where the role has ``~``), or into code
where the target is not on a reference page (a private helper, a third-party name)."""

from __future__ import annotations

import re
from collections.abc import Iterator
from typing import Any

import griffe

ROLE = re.compile(r":(?:class|func|meth|mod|attr|data|exc|obj):`(~?)([^`<>]+)`")


def _objects(obj: Any) -> Iterator[Any]:
    """obj and everything defined inside it (aliases, re-exports, left out)."""
    yield obj
    for member in obj.members.values():
        if not member.is_alias:
            yield from _objects(member)


def _documented(module: Any) -> bool:
    """A module the reference renders (docs/api): public, with an ``__all__``, not a
    package's ``__init__`` (whose names are re-exports)."""
    return ("__all__" in module.members and not module.is_init_module
            and not any(part.startswith("_") for part in module.path.split(".")))  # fmt: skip


def _rendered(obj: Any) -> bool:
    """obj has a heading on a reference page: a documented module, a name it exports, or a
    public member with a docstring of such a name (mkdocstrings' defaults)."""
    module = obj if obj.is_module else obj.module
    if not _documented(module):
        return False
    if obj.is_module:
        return True
    names = {str(name) for name in module.exports or ()}
    parts = obj.path[len(module.path) + 1 :].split(".")
    if parts[0] not in names or any(p.startswith("_") for p in parts[1:]):
        return False
    return obj.docstring is not None or (len(parts) == 1 and not obj.is_attribute)


class SphinxRoles(griffe.Extension):
    """Sphinx roles in docstrings -> autorefs links (or code)."""

    def on_package(self, *, pkg: Any, loader: Any, **kwargs: Any) -> None:
        collection = loader.modules_collection

        def target(owner: Any, name: str) -> Any:
            for candidate in (name, f"{pkg.name}.{name}"):
                try:
                    return collection[candidate]
                except (KeyError, ValueError, griffe.AliasResolutionError):
                    pass
            try:
                return collection[owner.resolve(name)]
            except (KeyError, ValueError, griffe.NameResolutionError, griffe.AliasResolutionError):
                return None

        def link(owner: Any, match: re.Match[str]) -> str:
            short, name = match.group(1) == "~", match.group(2).strip()
            shown = name.split(".")[-1] if short else name
            obj = target(owner, name)
            if obj is not None and obj.is_alias:
                try:
                    obj = obj.final_target
                except griffe.AliasResolutionError:
                    obj = None
            if obj is None or not _rendered(obj):
                return f"`{shown}`"
            return f"[`{shown}`][{obj.path}]"

        for obj in _objects(pkg):
            if obj.docstring is not None:
                obj.docstring.value = ROLE.sub(lambda m, o=obj: link(o, m), obj.docstring.value)
