"""DEGAS's processing of the DAA alert before the pilot sees it: an M-of-N filter, then a hysteresis
filter (MIT LL degas-core ``MofNFilterBlock.slx`` and ``HysteresisFilterBlock.slx``, wired in that
order by ``DAAEncounterClass.m``), one sample per second (the logic's 1 Hz).

M-of-N, on the alert level r(t) with the previous output m(t - 1) (0 at the start): of the last ``N``
samples (the current one included; 0 before the first), count those equal to r(t); the output moves to
r(t) when it rises (r(t) > m(t - 1)) and the count is at least ``up``, or when it does not rise and the
count is at least ``down``; otherwise it stays m(t - 1).

Hysteresis, on the M-of-N output x(t) with its own previous output y(t - 1): the age a(t) counts the
samples since y last changed (1 at the change, then + 1); a rise or an equal level passes at once, a fall
(y(t - 1) > x(t)) passes only once a(t) >= ``hold``, else y(t - 1) is held.

DEGAS's defaults: N = 4, up = 2, down = 2 (``MofNFilter.m``), hold = 4 s (``HysteresisFilter.m``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class AlertFilter:
    """The two filters' parameters (samples of 1 s)."""

    samples: int = 4  # N: the M-of-N window
    up: int = 2  # samples equal to a higher level that raise the output
    down: int = 2  # samples equal to a lower (or the same) level that move the output there
    hold: int = 4  # samples a level is held before the hysteresis lets it fall


class FilterState:
    """Both filters' memory over ``n`` encounters, stepped once a second by :meth:`step`."""

    def __init__(self, f: AlertFilter, n: int):
        self.f = f
        self.window = np.zeros((f.samples, n), dtype=np.int64)
        self.m = np.zeros(n, dtype=np.int64)  # M-of-N output at t - 1
        self.y = np.zeros(n, dtype=np.int64)  # hysteresis output at t - 1
        self.y2 = np.zeros(n, dtype=np.int64)  # at t - 2 (the change detector's memory)
        self.age = np.zeros(n, dtype=np.int64)

    def step(self, raw: np.ndarray) -> np.ndarray:
        """The filtered level of every encounter for this second's raw alert levels.

        Parameters
        ----------
        raw : numpy.ndarray
            int (n,): the alerter's level now (0 none).

        Returns
        -------
        numpy.ndarray
            int (n,): the level the pilot sees.
        """
        raw = np.asarray(raw, dtype=np.int64)
        self.window = np.roll(self.window, -1, axis=0)
        self.window[-1] = raw
        count = (self.window == raw[None, :]).sum(axis=0)
        rises = raw > self.m
        moves = np.where(rises, count >= self.f.up, count >= self.f.down)
        x = np.where(moves, raw, self.m)
        self.m = x
        self.age = np.where(self.y != self.y2, 1, self.age + 1)
        falls = self.y > x
        y = np.where(falls, np.where(self.age >= self.f.hold, x, self.y), x)
        self.y2, self.y = self.y, y
        return y


def filtered(f: AlertFilter, levels: np.ndarray) -> np.ndarray:
    """The filtered levels (T, n) of a whole series of raw levels (T, n), one second apart.

    Parameters
    ----------
    f : AlertFilter
        The filters' parameters.
    levels : numpy.ndarray
        int (T, n): raw alert levels.

    Returns
    -------
    numpy.ndarray
        int (T, n): what the pilot sees.
    """
    levels = np.asarray(levels)
    state = FilterState(f, levels.shape[1])
    return np.stack([state.step(row) for row in levels])
