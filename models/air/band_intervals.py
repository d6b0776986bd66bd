"""Interval helpers of the bands: runs of green candidates, unions, membership, and the colouring
of a dimension's domain by region (NONE / FAR / MID / NEAR / RECOVERY)."""
from __future__ import annotations

import numpy as np

TOL = 1e-9  # rad / m / m/s: interval edges this close are the same edge


def true_runs(mask):
    """(start, end) of runs of True with at least two elements."""
    m = np.concatenate([[False], np.asarray(mask, dtype=bool), [False]])
    d = np.diff(m.astype(np.int8))
    starts = np.flatnonzero(d == 1)
    ends = np.flatnonzero(d == -1) - 1
    return [(int(a), int(b)) for a, b in zip(starts, ends) if b > a]


def is_empty(mask) -> bool:
    """True when no none interval survives (DAIDALUS drops single-candidate runs)."""
    m = np.asarray(mask, dtype=bool)
    return not (m[1:] & m[:-1]).any()


def union_of(intervals):
    out = []
    for lo, hi in sorted(intervals):
        if out and lo <= out[-1][1] + TOL:
            out[-1] = (out[-1][0], max(out[-1][1], hi))
        else:
            out.append((lo, hi))
    return out


def inside_any(x, intervals):
    return any(lo - TOL <= x <= hi + TOL for lo, hi in intervals)


def color(domain, none_sets, green, recovery_set=None):
    """Tile the domain: outside a region's none set that region's colour, most severe wins.

    ``none_sets`` is a list of (region, intervals) from most to least severe;
    a ``recovery_set`` is painted RECOVERY over every colour.  Returns
    [(low, up, region)] with adjacent equal colours merged.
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
