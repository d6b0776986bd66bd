"""Independent computations (band snapshots, last times to manoeuvre) over a pool of forked workers.

The work function and its data are inherited by ``fork``: nothing but the
item indices and the results cross process boundaries, and the compiled
kernels are not recompiled.  Results come back in item order, so the output
does not depend on the number of workers.  ``jobs=1`` (or a platform
without ``fork``) runs in process.  A worker that dies (killed, out of memory) does not hang the map
(``multiprocessing.Pool`` waits for it forever): the map runs again in process, with one warning.
"""

from __future__ import annotations

import logging
import multiprocessing as mp
import os
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool

_TASK = None  # the function of the running map, inherited by the forked workers


def available_cpus() -> int:
    """The CPUs this process may run on: its affinity mask (taskset, a cgroup cpuset, a SLURM
    allocation), not the machine's count that numba and ``os.cpu_count`` start from.

    Returns
    -------
    int
        The size of the scheduler's affinity set (Linux), else ``os.cpu_count()``; at least 1.
    """
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):  # not Linux
        return max(1, os.cpu_count() or 1)


def _run(chunk):
    return [_TASK(i) for i in chunk]


def in_background(fn):
    """Start ``fn()`` in a forked process while the caller goes on; returns a function that waits for
    and returns its result (pickled back).  If the child fails, or cannot pickle its result, or the
    platform has no ``fork``, ``fn`` runs again in process when the result is asked for, so its errors
    are raised where they would be without the background.

    Parameters
    ----------
    fn : callable
        A function of no arguments whose result can be pickled.

    Returns
    -------
    callable
        A function of no arguments that waits for ``fn``'s result and returns it.
    """
    if "fork" not in mp.get_all_start_methods():
        return fn
    ctx = mp.get_context("fork")
    recv, send = ctx.Pipe(duplex=False)

    def child():
        try:
            send.send((True, fn()))
        except BaseException:  # noqa: BLE001 - reported by the rerun in the parent
            send.send((False, None))

    proc = ctx.Process(target=child, daemon=True)
    proc.start()
    send.close()

    def result():
        try:
            ok, value = recv.recv()
        except EOFError:  # the child died
            ok, value = False, None
        recv.close()
        proc.join()
        return value if ok else fn()

    return result


def fork_map(fn, n_items: int, jobs: int = 0, min_per_job: int = 50, warm=None) -> list:
    """[fn(0), ..., fn(n_items - 1)]; ``jobs`` 0 = every available CPU.

    ``warm`` (no arguments) runs in the parent before the workers fork, so that what it loads
    (numba kernels from their cache, lazily on first call) is loaded once and inherited, not once
    per worker.

    Parameters
    ----------
    fn : callable
        ``fn(i)`` for each item index; its results are pickled back.
    n_items : int
        How many items.
    jobs : int
        Worker processes (0: every available CPU); fewer when there are less than ``min_per_job``
        items per worker; 1, or a platform without ``fork``, runs in process.
    min_per_job : int
        Items a worker gets at least.
    warm : callable, optional
        Run in the parent before the workers fork.

    Returns
    -------
    list
        ``[fn(0), ..., fn(n_items - 1)]``, in order.
    """
    global _TASK
    jobs = jobs or available_cpus()
    jobs = max(1, min(jobs, n_items // max(1, min_per_job)))
    if jobs == 1 or "fork" not in mp.get_all_start_methods():
        return [fn(i) for i in range(n_items)]
    if warm is not None:
        warm()
    size = -(-n_items // (4 * jobs))  # a few chunks per worker to even out the load
    chunks = [range(a, min(a + size, n_items)) for a in range(0, n_items, size)]
    _TASK = fn
    try:
        with ProcessPoolExecutor(jobs, mp_context=mp.get_context("fork")) as pool:
            parts = list(pool.map(_run, chunks))
    except BrokenProcessPool:  # a worker died (killed, out of memory): the map again, in process
        logging.getLogger("pipeline").warning("a forked worker died; %d items computed again in process", n_items)
        parts = [[fn(i) for i in range(n_items)]]
    finally:
        _TASK = None
    return [r for part in parts for r in part]
