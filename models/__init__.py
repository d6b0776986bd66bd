"""Domain mathematics: SI units, numpy arrays, no configuration framework.

Importing the package points numba's on-disk cache (``cache=True`` kernels) at a folder named by the
SHA-256 of every module here that uses numba: numba checks only the timestamp of the file that
defines a kernel, so a kernel that calls one of another module would otherwise be loaded compiled
from that module's old source.  ``$NUMBA_CACHE_DIR`` set by the user wins; the folder lives under
``$XDG_CACHE_HOME`` (``~/.cache``) ``/daa-workbench/numba/``, which keeps the four newest versions.
"""

from __future__ import annotations

import hashlib
import os
import shutil
from pathlib import Path

KEEP = 4  # kernel-cache versions kept per user


def numba_sources_digest(root: Path) -> str:
    """The SHA-256 (16 hex digits) of the paths and bytes of every ``.py`` under ``root`` that uses numba.

    Parameters
    ----------
    root : pathlib.Path
        The folder whose sources name the kernel cache's version.

    Returns
    -------
    str
        16 hex digits; another source of any numba module gives another folder.
    """
    h = hashlib.sha256()
    for p in sorted(root.rglob("*.py")):
        text = p.read_bytes()
        if b"numba" in text:
            h.update(str(p.relative_to(root)).encode() + b"\0" + text)
    return h.hexdigest()[:16]


def _use_versioned_numba_cache() -> None:
    if "NUMBA_CACHE_DIR" in os.environ:
        return
    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "daa-workbench" / "numba"
    folder = base / numba_sources_digest(Path(__file__).resolve().parent)
    try:
        fresh = not folder.is_dir()
        folder.mkdir(parents=True, exist_ok=True)
        if fresh:  # a new version: the oldest beyond KEEP go
            versions = sorted((p for p in base.iterdir() if p.is_dir()), key=lambda p: p.stat().st_mtime, reverse=True)
            for old in versions[KEEP:]:
                shutil.rmtree(old, ignore_errors=True)
    except OSError:  # an unwritable home: numba's own __pycache__ placement
        return
    os.environ["NUMBA_CACHE_DIR"] = str(folder)


_use_versioned_numba_cache()
