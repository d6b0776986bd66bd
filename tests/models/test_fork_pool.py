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
