"""Atomic file writes: temp file in the target folder, then rename.

A killed run never leaves a half-written table that looks whole.
"""

from __future__ import annotations

import json
import os
import stat
import tempfile
from pathlib import Path

from config.errors import InputError
from models.fork_pool import fork_map


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def atomic_write(path, write) -> Path:
    """Call ``write(tmp_path)`` and move the result onto ``path`` atomically.  A ``path`` that exists and
    is not a regular file (a device, a FIFO, a socket, a folder, a link) is refused, untouched: the
    rename would replace the node itself."""
    path = Path(path)
    if os.path.lexists(path) and not stat.S_ISREG(os.lstat(path).st_mode):
        raise InputError(
            f"{path}: exists and is not a regular file (a device, FIFO, link or folder); expected a file name to write"
        )
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; outputs get the user's usual mode
    try:
        write(Path(tmp))
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def write_text(path, text: str) -> Path:
    return atomic_write(path, lambda p: p.write_text(text))


def write_csv(path, frame, **kwargs) -> Path:
    return atomic_write(path, lambda p: frame.to_csv(p, index=False, **kwargs))


def write_parquet(path, frame) -> Path:
    """A frame as Parquet (pyarrow, no index); the same frame gives the same bytes."""
    return atomic_write(path, lambda p: frame.to_parquet(p, index=False, engine="pyarrow"))


def write_json(path, obj) -> Path:
    return write_text(path, json.dumps(obj, indent=2, sort_keys=True, default=str) + "\n")


def write_figure(path, fig, dpi: int) -> Path:
    # fixed metadata keeps the PNG bytes identical between runs
    return atomic_write(
        path,
        lambda p: fig.savefig(
            p, dpi=dpi, format="png", metadata={"Software": None}, bbox_inches="tight", pad_inches=0.15
        ),
    )


def save_figure(path, fig, dpi: int) -> Path:
    """Lay out, write atomically and close a matplotlib figure."""
    import matplotlib.pyplot as plt  # lazy: start-up (matplotlib about 0.9 s to import), only this path needs it

    fig.tight_layout()
    try:
        return write_figure(path, fig, dpi)
    finally:
        plt.close(fig)


def render_pngs(draw, *args, dpi: int) -> dict:
    """``draw(*args, folder, dpi)`` into a temporary folder; the PNGs it wrote as bytes by file name
    (so a figure stage can be cached like any other)."""
    with tempfile.TemporaryDirectory() as tmp:
        paths = draw(*args, Path(tmp), dpi)
        return {Path(p).name: Path(p).read_bytes() for p in paths}


def draw_all(tasks) -> dict:
    """``{file name: PNG bytes}`` of ``tasks`` = [(file name, draw(path)), ...], drawn in forked workers
    (``models.fork_pool``; the figures are independent and the bytes do not depend on the worker)."""

    def drawn(i):
        name, draw = tasks[i]
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / name
            draw(path)
            return name, path.read_bytes()

    return dict(fork_map(drawn, len(tasks), min_per_job=2))


def write_pngs(folder, pngs: dict) -> list:
    """Write rendered PNG bytes (``{file name: bytes}``) atomically into ``folder``."""
    return [
        atomic_write(Path(folder) / name, lambda p, d=data: p.write_bytes(d)) for name, data in sorted(pngs.items())
    ]


def writable_dir(path, what: str) -> Path:
    """``path`` as a folder we can write into (made if missing), else a UserError naming ``what``."""
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise InputError(f"{what}: {p} is a file; expected a folder")
    try:
        p.mkdir(parents=True, exist_ok=True)
        tempfile.TemporaryFile(dir=p).close()
    except OSError as exc:
        raise InputError(
            f"{what}: cannot write into {p} ({exc.strerror or type(exc).__name__}); expected a writable folder"
        ) from None
    return p
