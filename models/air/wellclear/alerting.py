"""Alert hysteresis: M-of-N filtering and persistence (DAIDALUS' alerting logic).

Per intruder, in time order:

* M of N: the last N raw levels are kept (a reset fills the first M slots
  with the current level and the rest with -1, "undefined"); the output is
  the highest level L such that at least M of the N entries are >= L.
* Hysteresis: the memory resets when time goes backwards or more than
  ``hysteresis`` seconds passed since the previous update.
* Persistence: a level raised at time t0 is held against a lower M-of-N
  output until ``persistence`` seconds have passed.
"""

from __future__ import annotations

from collections import deque

import numpy as np


class MofN:
    """DAIDALUS' M-of-N filter: the last N values (alert levels, band region orders); the output is the
    highest value held by at least M of them (the input unfiltered unless 0 < M <= N)."""

    def __init__(self, m: int, n: int, value: int = -1):
        self.m, self.n = m, n
        self.reset(value)

    def copy(self) -> MofN:
        c = MofN.__new__(MofN)
        c.m, c.n, c.max, c.queue = self.m, self.n, self.max, deque(self.queue, maxlen=self.n)
        return c

    def same_as(self, other: MofN) -> bool:
        if self.max != other.max and len(self.queue) != len(other.queue):
            return False
        return list(self.queue) == list(other.queue)

    def reset(self, value: int = -1):
        self.max = value
        self.queue = deque([value if i < self.m else -1 for i in range(self.n)], maxlen=self.n)

    def update(self, value: int) -> int:
        if not (self.n > 0 and 0 < self.m <= self.n):
            return value
        self.max = max(self.max, value)
        self.queue.append(value)
        if self.max < 0:
            return self.max
        counts = [sum(1 for v in self.queue if v >= level) for level in range(self.max + 1)]
        for level in range(self.max, -1, -1):
            if counts[level] >= self.m:
                return level
        return -1


class AlertingHysteresis:
    def __init__(self, hysteresis: float, persistence: float, m: int, n: int):
        self.hysteresis, self.persistence = hysteresis, persistence
        self.mofn = MofN(m, n)
        self._reset(-1)

    def _reset(self, value: int):
        self.mofn.reset(value)
        self.init_time = np.nan
        self.last_time = np.nan
        self.last_alert = -1

    def update(self, level: int, t: float) -> int:
        if np.isnan(self.last_time) or t <= self.last_time or t - self.last_time > self.hysteresis:
            self._reset(level)
        filtered = self.mofn.update(level)
        if level < 0:
            self.last_alert, self.init_time = level, np.nan
        elif (
            not np.isnan(self.init_time)
            and self.last_alert > 0
            and filtered < self.last_alert
            and t >= self.init_time
            and t - self.init_time < self.persistence
        ):
            pass  # persistence holds the previous alert
        else:
            if filtered > 0 and filtered > self.last_alert:
                self.init_time = t
            self.last_alert = max(0, filtered)
        self.last_time = t
        return self.last_alert


def filter_series(levels, times, keys, hysteresis, persistence, m, n, with_early=False):
    """Apply the logic per key (e.g. ownship+intruder) over rows given in time order.

    ``with_early`` also returns, per row, the filtered level when it was
    raised before that row's time (else 0): the level whose early alerting
    time the bands use for their conflict aircraft (DAIDALUS
    DaidalusCore.conflict_aircraft: init time < current time and last value
    equal to the region's level).

    Parameters
    ----------
    levels : array_like
        The raw alert level of each row.
    times : array_like
        Each row's time (s), non-decreasing per key.
    keys : sequence
        The key of each row's state (an ownship and intruder pair).
    hysteresis, persistence : float
        DAIDALUS' alerting hysteresis and persistence times (s).
    m, n : int
        The M-of-N filter (:class:`MofN`): the highest level held by at least m of the last n rows
        (unfiltered unless 0 < m <= n).
    with_early : bool
        Also return the early levels.

    Returns
    -------
    numpy.ndarray or tuple of numpy.ndarray
        The filtered level of each row; with ``with_early`` also the level raised before each
        row's time (0 otherwise).
    """
    out = np.empty(len(levels), dtype=int)
    early = np.zeros(len(levels), dtype=int)
    state: dict = {}
    for i, (lv, t, k) in enumerate(zip(levels, times, keys)):
        if k not in state:
            state[k] = AlertingHysteresis(hysteresis, persistence, m, n)
        h = state[k]
        out[i] = h.update(int(lv), float(t))
        if not np.isnan(h.init_time) and h.init_time < float(t):
            early[i] = out[i]
    return (out, early) if with_early else out
