"""Keep Numba's on-disk cache consistent with the whole package, not file by file.

Numba keys a cached kernel on its own source file only, but a cached kernel holds the
machine code of every kernel it calls (the optimizers inside the IK drivers' entries), so
editing or upgrading one module can leave another module's cached machine code stale. At
import we compare a stamp of every source file (name, size, mtime) with the one saved beside
the cache; when it differs, kinopt's cache files are removed and Numba recompiles. Costs
well under a millisecond. The cache is beside the sources (``__pycache__``), or under
``NUMBA_CACHE_DIR`` where that is set.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

from numba.core import config
from numba.core.caching import _CacheLocator

_PACKAGE = Path(__file__).resolve().parent


def _stamp() -> str:
    digest = hashlib.sha256()
    for path in sorted(_PACKAGE.rglob("*.py")):
        st = path.stat()
        digest.update(f"{path.relative_to(_PACKAGE)}:{st.st_size}:{st.st_mtime_ns};".encode())
    return digest.hexdigest()


def _cache_folders() -> list[Path]:
    """The folders Numba keeps kinopt's cache in: each package folder's ``__pycache__``, or
    their counterparts under ``NUMBA_CACHE_DIR`` (Numba's own naming)."""
    folders = sorted({p.parent for p in _PACKAGE.rglob("*.py")})
    store = getattr(config, "CACHE_DIR", "")  # (NUMBA_CACHE_DIR, read by Numba at import)
    if store:
        return [Path(store) / _CacheLocator.get_suitable_cache_subpath(str(d / "x.py"))
                for d in folders]  # fmt: skip
    return [d / "__pycache__" for d in folders]


def _holds(path: Path, stamp: str) -> bool:
    """True if the file ``path`` holds ``stamp``."""
    return path.is_file() and path.read_text() == stamp


def _write(path: Path, stamp: str) -> None:
    """Write ``stamp`` to ``path`` whole (a temporary file renamed onto it)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(f".{os.getpid()}.tmp")
    tmp.write_text(stamp)
    tmp.replace(path)


def warm_marker(group: str) -> Path | None:
    """The file that says a :mod:`kinopt.warmup` group was compiled from today's sources
    (it holds their stamp), in the package's cache folder; None where there is none."""
    folders = _cache_folders()
    return folders[0] / f"kinopt-warm-{group}.stamp" if folders else None


def is_warm(group: str) -> bool:
    """True if ``group``'s marker holds the stamp of today's sources."""
    try:
        marker = warm_marker(group)
        return marker is not None and _holds(marker, _stamp())
    except OSError:
        return False


def mark_warm(group: str) -> None:
    """Write ``group``'s marker (never raises: a read-only cache just stays unmarked)."""
    try:
        marker = warm_marker(group)
        if marker is not None:
            _write(marker, _stamp())
    except OSError:
        pass


def refresh_numba_cache() -> bool:
    """Remove kinopt's Numba cache files if any source changed since they were written.

    Returns True if files were removed. Never raises (a read-only install just keeps going).
    """
    try:
        stamp = _stamp()
        folders = _cache_folders()
        if not folders:
            return False
        saved = folders[0] / "kinopt-sources.stamp"  # (the package folder's cache)
        if _holds(saved, stamp):
            return False
        removed = False
        for cache in folders:
            if not cache.is_dir():
                continue
            for f in cache.iterdir():
                if f.suffix in (".nbi", ".nbc"):
                    f.unlink(missing_ok=True)
                    removed = True
        _write(saved, stamp)
        return removed
    except OSError:
        return False


refresh_numba_cache()
