"""Bands hysteresis: M-of-N per band edge, bands persistence and resolution /
preferred-direction persistence over a time series of band snapshots
(NASA DAIDALUS v2.0.4 ``BandsHysteresis``, ``BandsMofN``, ``ColorValue``;
re-derived from the Java sources, classes named there).

One ``DimensionHysteresis`` per ownship and dimension, updated once per step
in time order; it resets when time goes backwards or more than
``hysteresis`` seconds passed since the previous update.

* **M of N per edge.** The bands are a list of colour points
  ``[left, value, right]``.  Each edge keeps an M-of-N queue of the region
  order (NONE 0, FAR 1, MID 2, NEAR 3, RECOVERY 4) on both sides; the colour
  painted on each side is the highest order held by at least M of the last
  N updates.  A new edge starts from the history of the interval it splits;
  interior edges whose two queues agree are dropped.
* **Bands persistence.** While the ownship's value lies in a conflict band,
  that band (its edges and region) is remembered; for ``persistence``
  seconds after it was (re)entered, a less severe region at the ownship's
  value is painted over by the remembered band.
* **Resolutions.** Raw resolutions are the edges of the first band below
  the corrective region on each side.  A previous resolution on the same
  side is kept while it is still reached through bands below the corrective
  region, and either the persistence time has not run out, the recovery
  factor grew, or it lies within ``delta`` (``persistence_preferred_*``) of
  the raw one.
* **Preferred direction.** The nearer raw resolution; a change of direction
  waits ``persistence`` seconds and needs the two sides to differ by at
  least ``delta``; it never switches to the side of the larger recovery
  factor.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from models.air.bands import colors as bc
from models.air.wellclear.alerting import MofN

WRAP = 1e-9  # rad: a track this close to 0 / 2 pi is on the wrap edge (see index_of)


@dataclass(frozen=True)
class HysteresisParams:
    """Time constants (s), M of N, and the resolution persistence deltas per dimension (SI)."""

    hysteresis: float
    persistence: float
    bands_persistence: bool
    m: int
    n: int
    delta: dict  # dimension -> rad / m/s / m/s / m


def wrap_value(val, mod):
    """``val`` modulo ``mod``; a circular value within ``WRAP`` of the wrap is 0 (see index_of).

    Parameters
    ----------
    val : float
        A value (SI).
    mod : float
        The period (0: not circular).

    Returns
    -------
    float
    """
    val = bc.modulo(val, mod)
    return 0.0 if mod > 0 and (val < WRAP or mod - val < WRAP) else val


def _left_of(a, b, mod):
    """a is to the left of b (modulo mod; an almost equal a is to the left)."""
    if bc.eq(a, b):
        return True
    if mod == 0:
        return bc.less(a, b)
    return bc.less(bc.modulo(b - a, mod), mod / 2)


def raw_resolutions(ranges, idx, val, mod, corrective):
    """(up, low, index up, index low): the edge of the first band below the corrective region on each
    side of the band ``idx`` when that band is a conflict at or above it (DAIDALUS bandsHysteresis,
    adjacent conflict bands walked over); NaN without a conflict, +-inf when the walk runs out.

    Parameters
    ----------
    ranges : list of tuple
        (low, up, region) of the dimension's bands.
    idx : int
        The band holding the ownship's value (:func:`index_of`).
    val : float
        The ownship's value (SI).
    mod : float
        The period (0: not circular).
    corrective : str
        The corrective region.

    Returns
    -------
    tuple
        (up, low, index up, index low).
    """
    n = len(ranges)

    def up_from(i):
        return bc.conflict_band(ranges[i][2]) and bc.CONFLICT_ORDER[ranges[i][2]] >= bc.CONFLICT_ORDER[corrective]

    il = iu = idx
    if not (0 <= idx < n and up_from(idx)):
        return math.nan, math.nan, iu, il
    low = -math.inf
    while il >= 0 and up_from(il):
        il = (n - 1 if (il == 0 and mod > 0) else il - 1) if _left_of(ranges[il][0], val, mod) else -1
        if il == idx:
            il = -1
    if il >= 0 and bc.valid(ranges[il][2]):
        low = 0.0 if (il == n - 1 and mod > 0) else ranges[il][1]
    up = math.inf
    while iu <= n - 1 and up_from(iu):
        iu = (0 if (iu == n - 1 and mod > 0) else iu + 1) if _left_of(val, ranges[iu][1], mod) else n
        if iu == idx:
            iu = n
    if iu <= n - 1 and bc.valid(ranges[iu][2]):
        up = ranges[iu][0]
    return up, low, iu, il


def preferred_up(up, low, val, mod) -> bool:
    """The nearer raw resolution is up / right (DAIDALUS' actual direction).

    Parameters
    ----------
    up, low : float
        The raw resolutions (SI; +-inf or NaN: none).
    val : float
        The ownship's value.
    mod : float
        The period (0: not circular).

    Returns
    -------
    bool
        Up when it is at least as near as low (or low does not exist).
    """
    if not math.isfinite(up):
        return False
    if not math.isfinite(low):
        return True
    d_up, d_down = bc.modulo(up - val, mod), bc.modulo(val - low, mod)
    return d_up <= d_down or bc.eq(d_up, d_down)


def index_of(ranges, val, mod):
    """Index of the band holding ``val`` (DAIDALUS BandsRange.index_of): a resolution band holds its
    closed edges; on an edge between two conflict bands the less severe one; -1 when none.

    A circular value within ``WRAP`` of 0 / 360 deg is on the wrap edge: the
    projected ownship velocity of a northbound track carries ~1e-13 rad of
    noise whose sign decides the band in DAIDALUS too (-eps lands on the 360
    edge, +eps strictly inside the first band); on the edge is the reading
    that does not depend on that noise.

    Parameters
    ----------
    ranges : list of tuple
        (low, up, region) of the dimension's bands.
    val : float
        The ownship's value (SI).
    mod : float
        The period (0: not circular).

    Returns
    -------
    int
        The band's index, -1 when none holds ``val``.
    """
    val = wrap_value(val, mod)
    last = len(ranges) - 1
    for i, (lo, up, reg) in enumerate(ranges):
        inside = (bc.less(lo, val) or bc.eq(lo, val)) and (bc.less(val, up) or bc.eq(val, up))
        if not (inside or (i == last and bc.eq(bc.modulo(up - val, mod), 0.0))):
            continue
        if bc.resolution_band(reg):
            return i
        if bc.eq(val, lo):
            prev = i - 1 if i > 0 else (last if mod > 0 else -1)
            if prev > 0 and bc.valid(reg):
                p = ranges[prev][2]
                return i if (not bc.valid(p) or bc.CONFLICT_ORDER[reg] <= bc.CONFLICT_ORDER[p]) else prev
            return prev
        if bc.less(val, up):
            return i
        nxt = i + 1 if i < last else (0 if mod > 0 else -1)
        if nxt > 0 and bc.valid(reg):
            q = ranges[nxt][2]
            return i if (not bc.valid(q) or bc.CONFLICT_ORDER[reg] <= bc.CONFLICT_ORDER[q]) else nxt
        return nxt
    return -1


class _EdgeMofN:
    def __init__(self, val, left: MofN, right: MofN):
        self.val, self.left, self.right = val, left, right


class DimensionHysteresis:
    """Hysteresis state of one dimension of one ownship's bands."""

    def __init__(self, prm: HysteresisParams, mod: float, delta: float):
        self.prm, self.mod, self.delta = prm, mod, delta
        self.last_time = math.nan
        self._reset()

    def _reset(self):
        self.edges: list[_EdgeMofN] = []
        self.last_time = math.nan
        self.preferred = False
        self.time_of_dir = math.nan
        self.conflict_region = "UNKNOWN"
        self.conflict_low = self.conflict_up = math.nan
        self.time_of_conflict = math.nan
        self.resolution_up = self.resolution_low = math.nan
        self.raw_up = self.raw_low = math.nan
        self.nfactor_up = self.nfactor_low = 0

    # -- M of N on the colour points ------------------------------------
    def _m_of_n(self, points):
        p = self.prm
        if not (p.hysteresis > 0 and 0 < p.m <= p.n):
            return
        if not self.edges:
            self.edges = [
                _EdgeMofN(v, MofN(p.m, p.n, bc.ORDER[lc]), MofN(p.m, p.n, bc.ORDER[rc])) for lc, v, rc in points
            ]
        i = j = 0
        while i < len(self.edges) and j < len(points):
            e = self.edges[i]
            if bc.eq(e.val, points[j][1]):
                points[j][0] = bc.REGION[e.left.update(bc.ORDER[points[j][0]])]
                points[j][2] = bc.REGION[e.right.update(bc.ORDER[points[j][2]])]
                i += 1
                j += 1
            elif bc.less(e.val, points[j][1]):
                c = points[j][0]
                points.insert(j, [c, e.val, c])
            else:
                hist = self.edges[i].left
                self.edges.insert(i, _EdgeMofN(points[j][1], hist.copy(), hist.copy()))
        i = 1
        while i < len(self.edges) - 1:
            if self.edges[i].left.same_as(self.edges[i].right):
                del self.edges[i]
            else:
                i += 1

    # -- bands persistence ----------------------------------------------
    def _persistence(self, points, val, recovery):
        p, t = self.prm, self.last_time
        if p.hysteresis > 0 and p.persistence > 0 and p.bands_persistence:
            if math.isfinite(self.conflict_low) and math.isfinite(self.conflict_up):
                current = bc.region_at(points, val)
                if bc.valid(current) and bc.conflict_band(self.conflict_region):
                    if (
                        not math.isnan(self.time_of_conflict)
                        and bc.ORDER[current] < bc.ORDER[self.conflict_region]
                        and t >= self.time_of_conflict
                        and t - self.time_of_conflict < p.persistence
                    ):
                        bc.insert_with_mod(points, self.conflict_low, self.conflict_up, self.mod, self.conflict_region)
                    elif bc.conflict_band(current) and bc.ORDER[current] > bc.ORDER[self.conflict_region]:
                        self.time_of_conflict = t
            else:
                self.time_of_conflict = t
        ranges = bc.ranges_of(points, recovery)
        idx = index_of(ranges, val, self.mod)
        if not math.isnan(self.time_of_conflict):
            self._remember_conflict(ranges, idx)
        return ranges, idx

    def _remember_conflict(self, ranges, idx):
        n = len(ranges)
        if 0 <= idx < n and bc.conflict_band(ranges[idx][2]):
            self.conflict_region = ranges[idx][2]
            lo, up = ranges[idx][0], ranges[idx][1]
            if self.mod > 0 and idx == 0 and ranges[0][2] == ranges[-1][2]:
                lo = ranges[-1][0]
            elif self.mod > 0 and idx == n - 1 and ranges[0][2] == ranges[idx][2]:
                up = ranges[0][1]
            self.conflict_low, self.conflict_up = lo, up
        else:
            self.time_of_conflict = math.nan
            self.conflict_region = "UNKNOWN"
            self.conflict_low = self.conflict_up = math.nan

    # -- resolutions and preferred direction ----------------------------
    def _below_corrective(self, reg, corrective):
        return bc.valid(reg) and bc.CONFLICT_ORDER[reg] < bc.CONFLICT_ORDER[corrective]

    def _contiguous(self, ranges, corrective, up, i_from, i_to):
        """Every band from i_from to i_to (walking in the preferred direction) below the corrective region."""
        n, i = len(ranges), i_from
        while i != i_to and 0 <= i < n and self._below_corrective(ranges[i][2], corrective):
            i += 1 if up else -1
            if self.mod > 0:
                i %= n
        return 0 <= i < n and self._below_corrective(ranges[i][2], corrective)

    def _resolutions(self, ranges, corrective, nfactor, val, il, iu):
        p, t = self.prm, self.last_time
        if p.hysteresis <= 0 or math.isnan(self.time_of_dir) or t <= self.time_of_dir or self.delta <= 0:
            self.resolution_low, self.resolution_up = self.raw_low, self.raw_up
            self.nfactor_low = self.nfactor_up = nfactor
            self.time_of_dir = math.nan
            return
        keep_up = (
            math.isfinite(self.raw_up)
            and math.isfinite(self.resolution_up)
            and _left_of(val, self.resolution_up, self.mod)
            and (
                t - self.time_of_dir < p.persistence
                or self.nfactor_up < nfactor
                or bc.less(bc.modulo(self.resolution_up - self.raw_up, self.mod), self.delta)
            )
        )
        idx = index_of(ranges, self.resolution_up, self.mod) if keep_up else -1
        if not (0 <= idx < len(ranges) and self._contiguous(ranges, corrective, self.preferred, iu, idx)):
            self.resolution_up, self.nfactor_up = self.raw_up, nfactor
        keep_low = (
            math.isfinite(self.raw_low)
            and math.isfinite(self.resolution_low)
            and _left_of(self.resolution_low, val, self.mod)
            and (
                t - self.time_of_dir < p.persistence
                or self.nfactor_low < nfactor
                or bc.less(bc.modulo(self.raw_low - self.resolution_low, self.mod), self.delta)
            )
        )
        idx = index_of(ranges, self.resolution_low, self.mod) if keep_low else -1
        if not (0 <= idx < len(ranges) and self._contiguous(ranges, corrective, self.preferred, il, idx)):
            self.resolution_low, self.nfactor_low = self.raw_low, nfactor

    def _switch(self, up, nfactor):
        self.preferred, self.time_of_dir = up, self.last_time
        if nfactor <= self.nfactor_low:
            self.resolution_low = self.raw_low
        if nfactor <= self.nfactor_up:
            self.resolution_up = self.raw_up

    def _preferred_direction(self, nfactor, val):
        p, t = self.prm, self.last_time
        up_ok, low_ok = math.isfinite(self.raw_up), math.isfinite(self.raw_low)
        if not up_ok and not low_ok:
            self.time_of_dir, self.preferred = math.nan, False
        elif not up_ok:
            if self.preferred:
                self._switch(False, nfactor)
        elif not low_ok:
            if not self.preferred:
                self._switch(True, nfactor)
        else:
            d_up, d_down = bc.modulo(self.raw_up - val, self.mod), bc.modulo(val - self.raw_low, self.mod)
            actual = preferred_up(self.raw_up, self.raw_low, val, self.mod)
            if p.hysteresis <= 0 or math.isnan(self.time_of_dir) or t < self.time_of_dir or self.delta <= 0:
                self.preferred, self.time_of_dir = actual, t
            elif t - self.time_of_dir < p.persistence or abs(d_up - d_down) < self.delta:
                pass  # persistence keeps the previous direction
            elif (self.preferred and self.nfactor_low > self.nfactor_up) or (
                not self.preferred and self.nfactor_up > self.nfactor_low
            ):
                pass  # never switch towards a larger recovery factor
            elif self.preferred != actual:
                self._switch(actual, nfactor)

    # -- one step ---------------------------------------------------------
    def update(self, t, intervals, val, recovery, nfactor, corrective):
        """Filter one snapshot's [(low, up, region)]; returns (ranges, resolution_up, resolution_low,
        raw_up, raw_low, preferred_up)."""
        if math.isnan(self.last_time) or t <= self.last_time or t - self.last_time > self.prm.hysteresis:
            self._reset()
        self.last_time = t
        val = wrap_value(val, self.mod)
        points = bc.color_points(intervals, self.mod)
        self._m_of_n(points)
        ranges, idx = self._persistence(points, val, recovery)
        self.raw_up, self.raw_low, iu, il = raw_resolutions(ranges, idx, val, self.mod, corrective)
        self._resolutions(ranges, corrective, nfactor, val, il, iu)
        self._preferred_direction(nfactor, val)
        return ranges, self.resolution_up, self.resolution_low, self.raw_up, self.raw_low, self.preferred
