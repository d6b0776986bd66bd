"""A commit of this repository checked out beside it, for a benchmark's baseline measured in the same run.

    with checkout(ROOT, "88c6e1c", folder) as tree: ...   # tree: a git worktree of the commit

The worktree is removed afterwards, whatever the benchmark did (a failed removal leaves it for
``git worktree prune`` and is not an error)."""

from __future__ import annotations

import subprocess
from contextlib import contextmanager
from pathlib import Path


@contextmanager
def checkout(repo: Path, rev: str, folder: Path):
    subprocess.run(
        ["git", "-C", str(repo), "worktree", "add", "-q", "--detach", str(folder), rev], check=True, capture_output=True
    )
    try:
        yield Path(folder)
    finally:
        subprocess.run(["git", "-C", str(repo), "worktree", "remove", "--force", str(folder)], check=False)
