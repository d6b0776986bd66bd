"""Interval helpers of the bands: runs of green candidates, unions, membership, and the colouring
of a dimension's domain by region (NONE / FAR / MID / NEAR / RECOVERY)."""

from __future__ import annotations

import numba as nb
import numpy as np

TOL = 1e-9  # rad / m / m/s: interval edges this close are the same edge


@nb.njit(cache=True)
def _runs(mask):
    out = np.empty((mask.shape[0] // 2 + 1, 2), dtype=np.int64)
    n, k, size = 0, 0, mask.shape[0]
    while k < size:
        if mask[k]:
            a = k
            while k + 1 < size and mask[k + 1]:
                k += 1
            if k > a:
                out[n, 0], out[n, 1] = a, k
                n += 1
        k += 1
    return out[:n]


def true_runs(mask):
    """(start, end) of runs of True with at least two elements.

    Parameters
    ----------
    mask : array_like
        bool per candidate of a band grid: the candidate is free of conflict.

    Returns
    -------
    list of tuple of int
        The first and last index of each run.
    """
    return [(int(a), int(b)) for a, b in _runs(np.asarray(mask, dtype=np.bool_))]


@nb.njit(cache=True)
def has_pair(mask):
    """Two adjacent True values (a none interval of at least two candidates).

    Parameters
    ----------
    mask : array_like
        bool per candidate of a band grid: the candidate is free of conflict.

    Returns
    -------
    bool
        Some two neighbours are both True.
    """
    for k in range(mask.shape[0] - 1):
        if mask[k] and mask[k + 1]:
            return True
    return False


def is_empty(mask) -> bool:
    """True when no none interval survives (DAIDALUS drops single-candidate runs).

    Parameters
    ----------
    mask : array_like
        bool per candidate of a band grid: the candidate is free of conflict.

    Returns
    -------
    bool
        No two neighbours are both True.
    """
    return not has_pair(np.asarray(mask, dtype=np.bool_))


def union_of(intervals):
    """The union of intervals, those within :data:`TOL` of each other merged.

    Parameters
    ----------
    intervals : iterable of tuple
        (low, up) pairs (the band's unit, SI).

    Returns
    -------
    list of tuple
        Disjoint (low, up) pairs in increasing order.
    """
    out = []
    for lo, hi in sorted(intervals):
        if out and lo <= out[-1][1] + TOL:
            out[-1] = (out[-1][0], max(out[-1][1], hi))
        else:
            out.append((lo, hi))
    return out


def inside_any(x, intervals):
    """Whether ``x`` lies in one of the intervals, their edges widened by :data:`TOL`.

    Parameters
    ----------
    x : float
        A value of the band's dimension (SI).
    intervals : iterable of tuple
        (low, up) pairs.

    Returns
    -------
    bool
        ``x`` is inside (or on the edge of) some interval.
    """
    return any(lo - TOL <= x <= hi + TOL for lo, hi in intervals)


def color(domain, none_sets, green, recovery_set=None):
    """Tile the domain: outside a region's none set that region's colour, most severe wins.

    ``none_sets`` is a list of (region, intervals) from most to least severe;
    a ``recovery_set`` is painted RECOVERY over every colour.  Returns
    [(low, up, region)] with adjacent equal colours merged.

    Parameters
    ----------
    domain : tuple of float
        The dimension's (low, up) range (SI).
    none_sets : list of tuple
        (region, intervals free of that region's conflicts), most severe region first.
    green : list of tuple
        The intervals free of every conflict.
    recovery_set : list of tuple, optional
        The recovery intervals.

    Returns
    -------
    list of tuple
        (low, up, region) tiling the domain.
    """
    lo, hi = domain
    pts = [lo, hi]
    for _, ivs in none_sets + ([("RECOVERY", recovery_set)] if recovery_set else []):
        for a, b in ivs:
            pts.extend([a, b])
    pts = sorted(p for p in set(pts) if lo - TOL <= p <= hi + TOL)
    brk = [pts[0]]
    for p in pts[1:]:
        if p - brk[-1] > TOL:
            brk.append(p)
    out = []
    for a, b in zip(brk[:-1], brk[1:]):
        mid = 0.5 * (a + b)
        reg = green
        for region, ivs in none_sets:
            if not inside_any(mid, ivs):
                reg = region
                break
        if recovery_set and inside_any(mid, recovery_set):
            reg = "RECOVERY"
        if out and out[-1][2] == reg:
            out[-1] = (out[-1][0], b, reg)
        else:
            out.append((a, b, reg))
    return out
