"""The package-wide Numba cache guard."""

from __future__ import annotations

from pathlib import Path

import kinopt._cache as cache


def test_stale_cache_files_are_removed_when_a_source_changes(tmp_path: Path, monkeypatch) -> None:
    pkg = tmp_path / "pkg"
    (pkg / "sub" / "__pycache__").mkdir(parents=True)
    (pkg / "a.py").write_text("x = 1\n")
    (pkg / "sub" / "b.py").write_text("y = 2\n")
    stale = pkg / "sub" / "__pycache__" / "b.f-1.py311.1.nbc"
    stale.write_bytes(b"old")
    keep = pkg / "sub" / "__pycache__" / "b.cpython-311.pyc"
    keep.write_bytes(b"pyc")
    monkeypatch.setattr(cache, "_PACKAGE", pkg)
    monkeypatch.setattr(cache, "_STAMP", pkg / "__pycache__" / "kinopt-sources.stamp")
    assert cache.refresh_numba_cache() is True  # no stamp yet: start clean
    assert not stale.exists() and keep.exists()
    stale.write_bytes(b"new")
    assert cache.refresh_numba_cache() is False  # nothing changed: cache kept
    assert stale.exists()
    (pkg / "a.py").write_text("x = 10\n")  # an edit elsewhere in the package
    assert cache.refresh_numba_cache() is True
    assert not stale.exists()


def test_refresh_never_raises(monkeypatch) -> None:
    monkeypatch.setattr(cache, "_PACKAGE", Path("/nonexistent/kinopt"))
    monkeypatch.setattr(cache, "_STAMP", Path("/nonexistent/kinopt/__pycache__/s"))
    # An unreadable package folder (a read-only or odd install) is not an import error.
    assert cache.refresh_numba_cache() is False
