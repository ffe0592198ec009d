"""One name per concept across the public API: a wall-clock limit is ``time_budget``, a start
count ``restarts`` (the starts after the first; a result's ``attempts`` counts the starts
run), constraint multipliers ``multipliers``; options after the first few arguments are
keyword-only."""

from __future__ import annotations

import dataclasses
import importlib
import inspect
import pkgutil
from collections.abc import Iterator
from typing import Any

import kinopt

RETIRED = {"timeout": "time_budget", "budget": "time_budget", "starts": "restarts",
           "attempts": "restarts", "lam0": "multipliers0"}  # fmt: skip


def _public_callables() -> Iterator[tuple[str, Any]]:
    """Every function, class and method a public module lists in ``__all__``."""
    for info in pkgutil.walk_packages(kinopt.__path__, "kinopt."):
        if "._" in info.name or ".cli" in info.name:
            continue
        module = importlib.import_module(info.name)
        for name in getattr(module, "__all__", []):
            obj = getattr(module, name)
            if inspect.isclass(obj):
                yield f"{info.name}.{name}", obj
                for attr, member in vars(obj).items():
                    if inspect.isfunction(member) and not attr.startswith("_"):
                        yield f"{info.name}.{name}.{attr}", member
            elif inspect.isfunction(obj):
                yield f"{info.name}.{name}", obj


def test_no_public_signature_uses_a_retired_name() -> None:
    found = []
    for where, obj in _public_callables():
        try:
            params = inspect.signature(obj).parameters
        except (TypeError, ValueError):
            continue
        record = inspect.isclass(obj) and issubclass(obj, tuple | kinopt.Result
                                                     | kinopt.BatchResult)  # fmt: skip
        found += [f"{where}({p}): use {RETIRED[p]}" for p in params
                  if p in RETIRED and not (record and p == "attempts")]  # (a count run)
    assert not found, "\n".join(found)


def test_option_records_take_keywords_only() -> None:
    records = [obj for where, obj in _public_callables()
               if inspect.isclass(obj) and obj.__name__.endswith("Options")]  # fmt: skip
    assert len(records) >= 8
    for record in records:
        assert dataclasses.is_dataclass(record)
        assert all(f.kw_only for f in dataclasses.fields(record)), record.__name__
