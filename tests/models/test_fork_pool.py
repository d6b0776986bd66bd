"""models.fork_pool: results in item order whatever the number of workers; a closure's data is inherited."""
import numpy as np

from models.fork_pool import fork_map


def test_fork_map_returns_every_result_in_item_order():
    data = np.arange(200) ** 2  # reached by the workers through the closure, never pickled
    expected = [int(x) + 1 for x in data]
    assert fork_map(lambda i: int(data[i]) + 1, 200, jobs=1) == expected
    assert fork_map(lambda i: int(data[i]) + 1, 200, jobs=2, min_per_job=1) == expected
    assert fork_map(lambda i: i, 0, jobs=2) == []
