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
    monkeypatch.setattr(cache.config, "CACHE_DIR", "")  # beside the sources
    assert cache.refresh_numba_cache() is True  # no stamp yet: start clean
    assert not stale.exists() and keep.exists()
    stale.write_bytes(b"new")
    assert cache.refresh_numba_cache() is False  # nothing changed: cache kept
    assert stale.exists()
    (pkg / "a.py").write_text("x = 10\n")  # an edit elsewhere in the package
    assert cache.refresh_numba_cache() is True
    assert not stale.exists()


def test_a_numba_cache_dir_is_refreshed_too(tmp_path: Path, monkeypatch) -> None:
    """With NUMBA_CACHE_DIR set, the stale files are the ones Numba keeps there."""
    pkg, store = tmp_path / "pkg", tmp_path / "store"
    pkg.mkdir()
    (pkg / "a.py").write_text("x = 1\n")
    monkeypatch.setattr(cache, "_PACKAGE", pkg)
    monkeypatch.setattr(cache.config, "CACHE_DIR", str(store))
    folder = cache._cache_folders()[0]
    assert folder.parent == store and folder.name.startswith("pkg_")
    assert cache.refresh_numba_cache() is False  # nothing there yet; the stamp is written
    stale = folder / "a.f-1.py311.1.nbc"
    stale.write_bytes(b"old")
    assert cache.refresh_numba_cache() is False and stale.exists()
    (pkg / "a.py").write_text("x = 22\n")
    assert cache.refresh_numba_cache() is True and not stale.exists()


def test_refresh_never_raises(monkeypatch) -> None:
    monkeypatch.setattr(cache, "_PACKAGE", Path("/nonexistent/kinopt"))
    # An unreadable package folder (a read-only or odd install) is not an import error.
    assert cache.refresh_numba_cache() is False
