"""Keep Numba's on-disk cache consistent with the whole package, not file by file.

Numba keys a cached kernel on its own source file only, but kinopt's kernels inline their
callees (the optimizers into the IK drivers), so editing or upgrading one module can leave
another module's cached machine code stale. At import we compare a stamp of every source
file (name, size, mtime) with the one saved beside the cache; when it differs, kinopt's
cache files are removed and Numba recompiles. Costs well under a millisecond.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent
_STAMP = _PACKAGE / "__pycache__" / "kinopt-sources.stamp"


def _stamp() -> str:
    digest = hashlib.sha256()
    for path in sorted(_PACKAGE.rglob("*.py")):
        st = path.stat()
        digest.update(f"{path.relative_to(_PACKAGE)}:{st.st_size}:{st.st_mtime_ns};".encode())
    return digest.hexdigest()


def refresh_numba_cache() -> bool:
    """Remove kinopt's Numba cache files if any source changed since they were written.

    Returns True if files were removed. Never raises (a read-only install just keeps going).
    """
    try:
        stamp = _stamp()
        if _STAMP.is_file() and _STAMP.read_text() == stamp:
            return False
        removed = False
        for cache in _PACKAGE.rglob("__pycache__"):
            for f in cache.iterdir():
                if f.suffix in (".nbi", ".nbc"):
                    f.unlink(missing_ok=True)
                    removed = True
        _STAMP.parent.mkdir(exist_ok=True)
        tmp = _STAMP.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(stamp)
        tmp.replace(_STAMP)
        return removed
    except OSError:
        return False


refresh_numba_cache()
