"""A child process that ends with the process that started it (a sweep's workers, the first run's
compile helper): without it, a killed driver's children idled on for minutes."""

from __future__ import annotations

import os
import threading
import time


def exit_with_parent(parent: int) -> None:
    """In a worker process started by ``parent``: exit as soon as ``parent`` is gone (a killed sweep's
    workers used to idle for minutes), checked every second by a daemon thread; once per process, and
    never in ``parent`` itself."""

    if os.getpid() == parent or os.getppid() != parent or getattr(exit_with_parent, "watching", False):
        return

    def watch():
        while True:
            time.sleep(1.0)
            if os.getppid() != parent:
                os._exit(1)

    threading.Thread(target=watch, name="parent-watch", daemon=True).start()
    exit_with_parent.watching = True
