"""The wait for numba's first compilation, shown.

The compiled kernels (``cache=True``) are built on a machine's first run and loaded from numba's
cache afterwards (a folder per version of the numba sources, ``models/__init__.py``); that first build takes about
26 s for the default job on the 2-core reference machine, a helper process building part of it
(:mod:`pipeline.compile_ahead`; ``bench/first_run.py``).  :func:`install` registers a listener for numba's ``numba:compile`` events: the first
compilation logs one line saying what is happening and that it happens once, and a progress
counter (tqdm on stderr, shown on a terminal only) counts the kernels built with the elapsed time.
"""

from __future__ import annotations

import logging

log = logging.getLogger("pipeline")
_INSTALLED = []


def install() -> None:
    """Register the listener once per process (forked workers inherit it)."""
    if _INSTALLED:
        return
    from numba.core import event  # lazy: start-up (numba about 0.6 s to import), only this path needs it

    class CompileProgress(event.Listener):
        def __init__(self):
            self.depth, self.bar = 0, None

        def on_start(self, ev):
            self.depth += 1
            if self.bar is None:
                from tqdm import tqdm  # lazy: start-up (tqdm about 0.1 s to import), only this path needs it

                log.info(
                    "compiling the numba kernels: the first run on this machine (about 26 s for the default job on 2 cores); "
                    "later runs load them from the cache"
                )
                self.bar = tqdm(desc="compiling numba kernels (once)", unit="kernel", disable=None, leave=False)

        def on_end(self, ev):
            self.depth -= 1
            if self.depth == 0 and self.bar is not None:
                self.bar.update(1)

    listener = CompileProgress()
    event.register("numba:compile", listener)
    _INSTALLED.append(listener)
