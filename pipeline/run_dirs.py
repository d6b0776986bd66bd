"""Run and sweep folders on disk: the lock a live writer holds (:class:`RunDirLock`) and the
``error.txt`` of a run that a signal stopped (:func:`mark_interrupted`).  Used by the driver, the
sweep tools and the project's sweeper; it imports none of them."""

from __future__ import annotations

import os
from pathlib import Path

from config.errors import UserError


class RunDirLock:
    """``RUN_DIR/.run.lock`` holding the writer's pid: a second run aimed at a dir that a live
    process is writing refuses (one line, exit 2) instead of mixing its files in."""

    def __init__(self, run_dir: Path, name: str = ".run.lock", field: str = "hydra.run.dir"):
        self.path = run_dir / name
        self.field = field

    def __enter__(self):
        self.path.parent.mkdir(parents=True, exist_ok=True)
        for _ in range(2):
            try:
                fd = os.open(self.path, os.O_CREAT | os.O_EXCL | os.O_WRONLY)
            except FileExistsError:
                try:
                    pid = int(self.path.read_text().strip() or 0)
                except (OSError, ValueError):
                    pid = 0
                if pid == os.getpid():  # taken by RunDirGuard before Hydra wrote .hydra/
                    return self
                if pid and _alive(pid):
                    raise UserError(
                        f"{self.field}: {self.path.parent} is being written by process {pid}; "
                        "expected a dir no other run is using"
                    ) from None
                self.path.unlink(missing_ok=True)  # left by a killed run
                continue
            os.write(fd, str(os.getpid()).encode())
            os.close(fd)
            return self
        raise UserError(f"{self.field}: cannot lock {self.path.parent}; expected a dir no other run is using")

    def __exit__(self, *exc):
        self.path.unlink(missing_ok=True)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


INTERRUPTED = "interrupted (SIGINT) before the run finished"  # error.txt of a run dir Ctrl-C stopped


def interrupted_text(signal_name: str = "SIGINT") -> str:
    return INTERRUPTED.replace("SIGINT", signal_name)


def is_interrupted_text(text: str) -> bool:
    return text in (interrupted_text("SIGINT"), interrupted_text("SIGTERM"))


def mark_interrupted(run_dir: Path, signal_name: str = "SIGINT") -> None:
    """``error.txt`` in a run dir that holds no manifest: the run was stopped, not finished; its lock
    goes (the writer, a sweep's worker, is being stopped with the sweep)."""
    try:
        if run_dir.is_dir() and not (run_dir / "manifest.json").is_file():
            if not (run_dir / "error.txt").exists():
                (run_dir / "error.txt").write_text(interrupted_text(signal_name) + "\n")
            (run_dir / ".run.lock").unlink(missing_ok=True)
    except OSError:
        pass
