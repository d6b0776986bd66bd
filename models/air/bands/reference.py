"""The band search in Python, intruder group by intruder group: DAIDALUS' per-region aircraft
(conflict and peripheral), none sets (``compute_none_bands``) and recovery bands
(``compute_recovery_bands``).  :class:`models.air.bands.solver.BandsSolver` runs it for instantaneous
dimensions and, with ``compiled=False``, for every dimension -- the reference the compiled searches
(:mod:`models.air.bands.search`) are tested against, mask for mask."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from models.air.bands import kernels as bk
from models.air.bands.intervals import is_empty
from models.air.bands.params import BandsParams
from models.air.bands.volumes import WCV, Check, Cylinder
from models.air.bands.volumes import row as _volume


@dataclass
class _Aircraft:
    """Intruders contributing to one conflict region's bands."""

    idx: np.ndarray
    T: np.ndarray
    det: WCV  # the region's level volume, one parameter row per intruder (None without intruders)
    known: dict = None  # intruder -> green candidates already computed (peripheral test)
    si: np.ndarray = None  # their positions and velocities (N, 3), set by BandsSolver._none_groups
    vi: np.ndarray = None


class ReferenceSearch:
    """The Python band search of one solver (:class:`BandsParams`), step by step."""

    def __init__(self, prm: BandsParams):
        self.prm = prm
        self._free = {}  # never-close flags of the current step, by (region, axis)

    def new_step(self) -> None:
        """Forget the never-close flags of the previous step."""
        self._free = {}

    def region_aircraft(self, dim, own, intr, alerters, regions, conflict_acs, cand, r, clear=None):
        """Conflict aircraft (horizon: lookahead) plus peripheral ones (horizon: alerting time).

        ``clear`` (intruder -> (volume row, horizon)): intruders whose candidate sweep of this dimension
        found no red candidate for that volume over that horizon (a less severe region's test).  The same
        volume over a horizon no longer can have no red candidate either -- the windows are nested, the
        floats the same --, so the sweep is skipped for them; the dict gains this region's clear ones."""
        idx, T, ths = (list(x) for x in conflict_acs[r])
        vertical = dim.name in ("hdir", "hs")  # the axis this dimension's manoeuvres leave unchanged
        cand = [
            n for n, free in zip(cand, self._never_close(vertical, own, intr, alerters, regions[r], cand)) if not free
        ]
        th_c = [alerters[n].levels[regions[r][n] - 1] for n in cand]
        at = [min(self.prm.lookahead, t.alerting_time) for t in th_c]
        if clear is not None:
            keep = [
                j
                for j, n in enumerate(cand)
                if not (n in clear and clear[n][0] == _volume(th_c[j]) and at[j] <= clear[n][1])
            ]
            cand, th_c, at = [cand[j] for j in keep], [th_c[j] for j in keep], [at[j] for j in keep]
        known = {}
        if cand:
            at = np.array(at)
            sub = np.array(cand)
            green, red = dim.masks(own, intr[sub, :3], intr[sub, 3:], Check(WCV.of(th_c), 0.0, at))
            for j, n in enumerate(cand):
                if red[j]:
                    idx.append(n)
                    T.append(at[j])
                    ths.append(th_c[j])
                    known[n] = green[j]
                elif clear is not None:
                    clear[n] = (_volume(th_c[j]), float(at[j]))
        order = np.argsort(idx, kind="stable")
        return _Aircraft(
            idx=np.array(idx, dtype=int)[order],
            T=np.array(T, dtype=float)[order],
            det=WCV.of([ths[i] for i in order]) if ths else None,
            known=known,
        )

    def _never_close(self, vertical, own, intr, alerters, levels, cand):
        """Intruders that no manoeuvre of this dimension can bring into a loss within the lookahead.

        A track or ground-speed manoeuvre leaves the vertical motion as it is, a vertical-speed or
        altitude manoeuvre the horizontal one; an intruder whose unchanged axis never enters the
        volume over [0, lookahead] (the longest horizon any candidate is tested on, manoeuvre phase
        included) has no red candidate: the full candidate sweep is skipped for it.  Computed once per
        step, axis and set of volumes (``compute`` empties the memo; regions of the same volume share it).
        """
        if not cand:
            return np.zeros(0, dtype=bool)
        det = WCV.of([alerters[n].levels[levels[n] - 1] for n in cand])
        key = (vertical, tuple(cand), det.params.tobytes())
        if key not in self._free:
            sub = np.array(cand)
            self._free[key] = bk.axis_never_close(
                own[:3] - intr[sub, :3], own[3:] - intr[sub, 3:], det.params, self.prm.lookahead, vertical
            )
        return self._free[key]

    def none_mask(self, dim, own, intr, acs: _Aircraft, det=None, rec=None, B=0.0):
        """DAIDALUS compute_none_bands: intersection of every contributing intruder's green candidates."""
        mask, groups = self._none_groups(dim, own, intr, acs, det, rec, B)
        for si, vi, chk in groups:
            mask = dim.green_all(own, si, vi, chk, prior=mask)
        return mask

    def _none_nonempty(self, dim, own, intr, acs: _Aircraft, det=None, rec=None, B=0.0) -> bool:
        """``not is_empty(_none_mask(...))``, the last group's loops stopping at the first none interval."""
        mask, groups = self._none_groups(dim, own, intr, acs, det, rec, B)
        if not groups:
            return not is_empty(mask)
        for si, vi, chk in groups[:-1]:
            mask = dim.green_all(own, si, vi, chk, prior=mask)
        return dim.has_run(own, *groups[-1], prior=mask, run=2)

    def _none_groups(self, dim, own, intr, acs: _Aircraft, det, rec, B):
        """The candidates already known green (peripheral aircraft of the regular test) and the
        groups of intruders whose green candidates are still to be intersected: (si, vi, Check)."""
        mask = np.ones(dim.width(own), dtype=bool)
        if len(acs.idx) == 0:
            return mask, []
        if acs.si is None:
            acs.si, acs.vi = intr[acs.idx, :3], intr[acs.idx, 3:]
        si, vi = acs.si, acs.vi
        late = B > acs.T
        todo = ~late
        if det is None and rec is None and B == 0.0 and acs.known:
            # peripheral aircraft: their regular green candidates are known from the peripheral test
            reuse = np.array([n in acs.known for n in acs.idx])
            for n in acs.idx[reuse]:
                mask &= acs.known[int(n)]
            todo &= ~reuse
        groups = []
        if todo.any():
            d = det if det is not None else acs.det.take(todo)
            groups.append((si[todo], vi[todo], Check(d, B, acs.T[todo], rec)))
        if late.any() and rec is not None:
            groups.append((si[late], vi[late], Check(rec, 0.0, acs.T[late])))
        return mask, groups

    def recovery(self, dim, own, intr, acs: _Aircraft):
        """DAIDALUS compute_recovery_bands; returns (mask, time, nfactor, h, v).  Without a
        recovery the mask is all red (only its none intervals, none, are used)."""
        prm = self.prm
        T = prm.lookahead
        red = np.zeros(dim.width(own), dtype=bool)
        if not self._none_nonempty(dim, own, intr, acs, det=Cylinder(prm.horizontal_nmac, prm.vertical_nmac)):
            return red, -math.inf, 0, -math.inf, -math.inf
        D, H = prm.min_horizontal_recovery, prm.min_vertical_recovery
        nfactor = 0
        factor = 1.0 - prm.ca_factor
        while D > prm.horizontal_nmac or H > prm.vertical_nmac:
            cyl = Cylinder(D, H)
            solid = not self._none_nonempty(dim, own, intr, acs, det=cyl)
            if solid and not prm.ca_bands:
                break
            if not solid:
                red_t, green_t = 0.0, T + 1.0
                pivot = green_t - 1.0
                while green_t - red_t > 0.5:
                    if self._none_nonempty(dim, own, intr, acs, rec=cyl, B=pivot):
                        green_t = pivot
                    else:
                        red_t = pivot
                    pivot = 0.5 * (red_t + green_t)
                rt = min(T, green_t + prm.recovery_stability) if green_t <= T else red_t
                mask = self.none_mask(dim, own, intr, acs, rec=cyl, B=rt)
                if not is_empty(mask):
                    return mask, rt, nfactor, D, H
                if not prm.ca_bands:
                    break
            nfactor += 1
            D = max(prm.horizontal_nmac, D * factor)
            H = max(prm.vertical_nmac, H * factor)
        return red, -math.inf, nfactor, -math.inf, -math.inf
