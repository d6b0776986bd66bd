"""models.fork_pool: results in item order whatever the number of workers; a closure's data is inherited."""

import numpy as np

from models.fork_pool import fork_map


def test_fork_map_returns_every_result_in_item_order():
    data = np.arange(200) ** 2  # reached by the workers through the closure, never pickled
    expected = [int(x) + 1 for x in data]
    assert fork_map(lambda i: int(data[i]) + 1, 200, jobs=1) == expected
    assert fork_map(lambda i: int(data[i]) + 1, 200, jobs=2, min_per_job=1) == expected
    assert fork_map(lambda i: i, 0, jobs=2) == []


def test_in_background_returns_the_childs_result_and_reraises_its_errors_in_process():
    import os

    import pytest

    from models.fork_pool import in_background

    parent = os.getpid()
    assert in_background(os.getpid)() != parent  # computed in the child
    assert in_background(lambda: {"a": np.arange(3).tolist()})() == {"a": [0, 1, 2]}
    unpicklable = in_background(lambda: lambda: os.getpid())()  # a lambda cannot come back: rerun here
    assert unpicklable() == parent

    def fails():
        raise ValueError("bad config")

    with pytest.raises(ValueError, match="bad config"):
        in_background(fails)()


def test_a_worker_that_dies_does_not_hang_the_map():
    """multiprocessing.Pool waited forever for a worker killed mid-map (seen once as a hung test run);
    now the map is computed again in process, with one warning, and gives the same results.  Run in
    a process of its own, so the killed worker's pool is no fork of a test runner's worker."""
    import subprocess
    import sys

    from tests.conftest import ROOT

    code = """
import logging, os, signal, sys
sys.path.insert(0, sys.argv[1])
logging.basicConfig(level=logging.WARNING)
from models.fork_pool import fork_map
parent = os.getpid()
def item(i):
    if os.getpid() != parent and i == 7:
        os.kill(os.getpid(), signal.SIGKILL)  # this worker dies
    return i * 3
print(fork_map(item, 100, jobs=2, min_per_job=1) == [i * 3 for i in range(100)])
"""
    done = subprocess.run([sys.executable, "-c", code, str(ROOT)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0 and done.stdout.strip() == "True", done.stderr[-1500:]
    assert "worker died" in done.stderr
