"""DAIDALUS-style manoeuvre guidance bands for one ownship against N intruders.

For each dimension -- track (hdir), ground speed (hs), vertical speed (vs),
altitude (alt) -- the candidate values own + k*step (absolute min + j*step for
altitude) are tested by flying the ownship manoeuvre that reaches them and
projecting every intruder at constant velocity (NASA DAIDALUS v2.0.4,
``DaidalusIntegerBands``/``DaidalusRealBands``, re-derived here):

* kinematic candidate k: the manoeuvre is flown for t_k = k*step/rate (turn
  rate, horizontal or vertical acceleration; altitude: a level-out at the
  vertical rate); candidate k is *green* for an intruder when no loss of the
  region's volume is predicted from the manoeuvre point t_k on (linear
  projection over [max(B, t_k), T]) and no loss occurs *during* the manoeuvre
  up to k (the first loss along the path closes the rest of that side);
* instantaneous: the new value is applied at t = 0.

Regions are computed from the most severe (NEAR, then MID): a region's
*none set* is the intersection over the intruders that alert at that level
(loss predicted before the alerting time, horizon = early alerting time) and
the *peripheral* intruders (no conflict on the current path within the
alerting time, but some manoeuvre of this dimension gives one).  When the
none set of a region at least as severe as the corrective one is empty,
recovery bands are searched: the earliest time B (bisection to 0.5 s) after
which the regular volume can be kept while staying outside a recovery
cylinder (0.66 nmi / 450 ft, shrunk by (1 - ca_factor) per step down to the
NMAC cylinder 500 ft / 100 ft) until B; bands then carry the RECOVERY colour.

Resolutions are the none-set edges next to the current value in each
direction (NaN without conflict, +-inf when none exists within range);
the preferred direction is the nearer one.  The arrays are vectorised over
candidates x intruders; no Python loop runs over band steps.  For a kinematic
dimension each search -- the regions' none sets, the recovery bands, the last
time to manoeuvre -- is one compiled call (models.air.bands.search,
models.air.bands.last_time); the same searches in Python, group by group, are kept
as the reference (``BandsSolver(prm, compiled=False)``) and for instantaneous
dimensions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from models.air.bands import hysteresis as band_hysteresis
from models.air.bands import kernels as bk
from models.air.bands import maneuver_time
from models.air.bands.altitude import AltBands
from models.air.bands.colors import CONFLICT_ORDER
from models.air.bands.dimensions import DirBands, HsBands, VsBands
from models.air.bands.intervals import color, is_empty
from models.air.bands.params import BandsParams as BandsParams
from models.air.bands.reference import ReferenceSearch
from models.air.bands.volumes import WCV as WCV
from models.air.bands.volumes import Check as Check
from models.air.bands.volumes import Cylinder as Cylinder
from models.air.bands.volumes import row as _volume
from models.air.wellclear import dwc as wellclear
from models.air.wellclear.sum import ROW

CONFLICT_REGIONS = ("NEAR", "MID", "FAR")  # DAIDALUS conflict-region index 0, 1, 2
DIMENSIONS = ("hdir", "hs", "vs", "alt")


def dimensions(prm: BandsParams) -> dict:
    """The four band dimensions by name (:data:`DIMENSIONS`).

    Parameters
    ----------
    prm : BandsParams
        The bands' ranges, steps and kinematics (SI).

    Returns
    -------
    dict
        ``hdir``, ``hs``, ``vs`` and ``alt`` -> their dimension objects.
    """
    return {"hdir": DirBands(prm), "hs": HsBands(prm), "vs": VsBands(prm), "alt": AltBands(prm)}


# this module's own public names (the API reference lists them once, here); the names imported
# "as themselves" above are re-exports for ``from models.air.bands.solver import BandsParams``
__all__ = ["BandsSolver", "DIMENSIONS", "DimensionBands"]


# --------------------------------------------------------------------------
# the band computation


@dataclass
class DimensionBands:
    dimension: str
    intervals: list  # [(low, up, region)] SI (rad, m/s, m)
    own_value: float
    own_region: str
    preferred_up: bool
    resolution_up: float  # NaN: no conflict; +inf: none in that direction
    resolution_low: float
    recovery_time: float = float("nan")  # s; NaN not computed, -inf saturated
    recovery_nfactor: int = -1
    recovery_h: float = float("nan")
    recovery_v: float = float("nan")
    raw_up: float = float("nan")  # the resolutions before hysteresis (equal without it)
    raw_low: float = float("nan")
    recovery: bool = False  # the bands carry the RECOVERY colour

    @property
    def recovery_computed(self) -> bool:
        return not math.isnan(self.recovery_time)


def _level_for_region(alerter: wellclear.Alerter, region: str) -> int:
    for k, lv in enumerate(alerter.levels, start=1):
        if lv.region == region:
            return k
    return 0


class BandsSolver:
    """Bands of one ownship against intruders, all four dimensions."""

    def __init__(self, prm: BandsParams, compiled: bool = True):
        """``compiled``: the searches of kinematic dimensions -- every region's none set, the recovery
        bands, the last time to manoeuvre -- run compiled, one call each (models.air.bands.search,
        models.air.bands.last_time); False runs them group by group and pivot by pivot in Python, the
        reference the compiled searches are tested against (instantaneous dimensions always)."""
        self.prm = prm
        self.compiled = compiled
        self.dims = dimensions(prm)
        self.reference = ReferenceSearch(prm)  # the search in Python: instantaneous dimensions, compiled=False

    def compute(self, own, intr, alerters, dims=DIMENSIONS, early_levels=None) -> dict:
        """``own`` (6,), ``intr`` (N, 6) SI ENU; ``alerters`` one per intruder.

        ``early_levels`` (per intruder, with alert hysteresis): the alert level
        that was already raised before this step; a region of that level
        collects its conflict aircraft over the level's early alerting time
        (DAIDALUS DaidalusCore.conflict_aircraft).
        """
        own = np.asarray(own, dtype=float)
        intr = np.asarray(intr, dtype=float).reshape(-1, 6)
        prm = self.prm
        self.reference.new_step()
        for d in self.dims.values():
            d.clear()
        regions = {r: [_level_for_region(a, r) for a in alerters] for r in CONFLICT_REGIONS}
        tiov_low, conflict_acs, early = {}, {}, {}
        for r in CONFLICT_REGIONS:
            idx, T, ths, cands = [], [], [], []
            tiov_low[r] = math.inf
            for n, (a, lv) in enumerate(zip(alerters, regions[r])):
                if lv == 0:
                    continue
                th = a.levels[lv - 1]
                t_in, conf = _conflict(own, intr[n], th, prm.lookahead)
                if conf:
                    tiov_low[r] = min(tiov_low[r], t_in)
                horizon = (
                    th.early_alerting_time if early_levels is not None and early_levels[n] == lv else th.alerting_time
                )
                if conf and t_in < min(prm.lookahead, horizon):
                    idx.append(n)
                    T.append(prm.lookahead)
                    ths.append(th)
                else:
                    cands.append(n)
            conflict_acs[r] = (idx, T, ths)
            early[r] = cands
        if self.compiled and not all(self.dims[d].instantaneous() for d in dims):
            self._inputs = _region_inputs(own, intr, alerters, regions, conflict_acs, early, prm.lookahead)
        return {
            name: self._dimension(self.dims[name], own, intr, alerters, regions, conflict_acs, early, tiov_low)
            for name in dims
        }

    def warm_up(self, alerter) -> None:
        """Bands (with recovery) and last times to manoeuvre of two canned head-on encounters: every
        compiled kernel the band search calls is loaded (before forking workers, models.fork_pool)."""
        own = np.array([0.0, 0.0, 3000.0, 0.0, 128.0, 0.0])
        for gap in (1500.0, 20000.0):  # in violation (recovery bands); closing from afar (last times)
            intr = np.array([0.0, gap, 3000.0, 0.0, -128.0, 0.0])
            self.compute(own, intr[None], [alerter])
            self.last_time_to_maneuver(own, intr, alerter)

    def last_time_to_maneuver(self, own, intr, alerter, dims=DIMENSIONS) -> dict:
        """Latest time (s) from now to start a manoeuvre of each dimension that still avoids the
        corrective volume of one intruder (DAIDALUS last_time_to_maneuver): bisection to 0.5 s
        on t in [0, time in], red when the pair, projected to t, is in violation or has no green
        candidate.  +inf without a corrective conflict, -inf when it is already too late."""
        own = np.asarray(own, dtype=float)
        intr = np.asarray(intr, dtype=float)
        th = alerter.corrective
        t_in, conf = _conflict(own, intr, th, self.prm.lookahead)
        if not conf:
            return {d: math.inf for d in dims}
        if t_in == 0.0:
            return {d: -math.inf for d in dims}
        det = WCV.of([th])
        return {
            name: maneuver_time.last_time(self.prm, self.dims[name], own, intr, det, t_in, self.compiled)
            for name in dims
        }

    # ------------------------------------------------------------------
    def _dimension(self, dim, own, intr, alerters, regions, conflict_acs, early, tiov_low) -> DimensionBands:
        prm = self.prm
        val = dim.own_value(own)
        if not dim.valid(own):
            lo, hi = dim.domain(own)
            return DimensionBands(dim.name, [(lo, hi, "UNKNOWN")], val, "UNKNOWN", False, math.nan, math.nan)
        active = [r for r in CONFLICT_REGIONS if any(regions[r])]
        corrective = prm.corrective_region
        corr_i = CONFLICT_REGIONS.index(corrective)
        if self.compiled and not dim.instantaneous():  # models.air.bands.search
            si, vi, inputs, swept = self._inputs
            if swept[0 if dim.name in ("hdir", "hs") else 1]:
                masks, count, ac_n, ac_T, ac_p = dim.regular(own, si, vi, inputs)
            else:  # no conflict aircraft, no candidate that can come close: every candidate is green
                masks, count = np.ones((3, dim.width(own)), dtype=bool), np.zeros(3, dtype=int)
                ac_n, ac_T, ac_p = np.zeros((3, 0), dtype=int), np.zeros((3, 0)), np.zeros((3, 0, ROW))
            none_of = lambda i, r: masks[i]  # noqa: E731
            recover = lambda: dim.recovery(own, *_contributing(si, vi, count, ac_n, ac_T, ac_p, corr_i))  # noqa: E731
        else:
            clear = {}  # least severe region first: its clear intruders need no sweep in a nested region
            acs = {
                r: self.reference.region_aircraft(dim, own, intr, alerters, regions, conflict_acs, early[r], r, clear)
                for r in reversed(active)
            }
            none_of = lambda i, r: self.reference.none_mask(dim, own, intr, acs[r])  # noqa: E731
            recover = lambda: self.reference.recovery(dim, own, intr, acs[corrective])  # noqa: E731
        none = {}
        recovery = False
        rec_info = (math.nan, -1, math.nan, math.nan)
        last = None
        for i, r in enumerate(CONFLICT_REGIONS):
            if r not in active:
                continue
            last = r
            none[r] = none_of(i, r)
            if prm.recovery[dim.index_of_recovery]:
                if is_empty(none[r]) and i <= corr_i and corrective in active:
                    mask, rt, nf, h, v = recover()
                    none[corrective] = mask
                    rec_info = (rt, nf, h, v)
                    recovery, last = True, corrective
                    break
                if dim.instantaneous() and r == corrective and tiov_low.get(r, math.inf) == 0.0:
                    rec_info = (0.0, 0, prm.min_horizontal_recovery, prm.min_vertical_recovery)
                    recovery = True
                    break
            if is_empty(none[r]):
                break
        none_iv = {r: dim.none_intervals(own, m) for r, m in none.items()}
        layers = []
        if last is not None:
            for r in CONFLICT_REGIONS[: CONFLICT_REGIONS.index(last) + 1]:
                if r in none_iv:
                    layers.append((r, none_iv[r]))
                    if not none_iv[r]:
                        break
        intervals = color(dim.domain(own), layers, "NONE", none_iv[last] if recovery else None)
        at = band_hysteresis.wrap_value(val, dim.mod)
        k = band_hysteresis.index_of(intervals, at, dim.mod)
        up, low, _, _ = band_hysteresis.raw_resolutions(intervals, k, at, dim.mod, corrective)
        return DimensionBands(
            dimension=dim.name,
            intervals=intervals,
            own_value=val,
            own_region=_region_of(intervals, val, dim.mod),
            preferred_up=band_hysteresis.preferred_up(up, low, at, dim.mod),
            resolution_up=up,
            resolution_low=low,
            recovery_time=rec_info[0],
            recovery_nfactor=rec_info[1],
            recovery_h=rec_info[2],
            recovery_v=rec_info[3],
            raw_up=up,
            raw_low=low,
            recovery=recovery,
        )

    def with_hysteresis(self, res: dict, states: dict, t: float) -> dict:
        """Each dimension's bands filtered by its hysteresis state (models.air.bands.hysteresis), in place."""
        for name, b in res.items():
            if b.own_region == "UNKNOWN":
                continue
            mod = self.dims[name].mod
            nf = b.recovery_nfactor  # -1 without recovery bands (DaidalusRealBands.recovery_nfactor_)
            ranges, up, low, raw_up, raw_low, pref = states[name].update(
                t, b.intervals, b.own_value, b.recovery, nf, self.prm.corrective_region
            )
            b.intervals, b.resolution_up, b.resolution_low, b.raw_up, b.raw_low, b.preferred_up = (
                ranges,
                up,
                low,
                raw_up,
                raw_low,
                pref,
            )
            b.own_region = _region_of(ranges, b.own_value, mod)
        return res


def _region_inputs(own, intr, alerters, regions, conflict_acs, early, lookahead):
    """The intruders (si, vi (N, 3)) and every region's conflict aircraft and candidates for
    models.air.bands.search.regular, flattened in region order NEAR, MID, FAR: (active, conf_off,
    conf_idx, conf_p, cand_off, cand_idx, cand_p, cand_at, cand_free); the same for every dimension; and
    whether a dimension leaving the vertical / the horizontal motion unchanged has anything to sweep."""
    conf_idx, conf_p, cand_idx, cand_p, cand_at = [], [], [], [], []
    conf_off, cand_off = [0], [0]
    for r in CONFLICT_REGIONS:
        idx, _, ths = conflict_acs[r]
        conf_idx += idx
        conf_p += [_volume(t) for t in ths]
        conf_off.append(len(conf_idx))
        for n in early[r]:
            th = alerters[n].levels[regions[r][n] - 1]
            cand_idx.append(n)
            cand_p.append(_volume(th))
            cand_at.append(min(lookahead, th.alerting_time))
        cand_off.append(len(cand_idx))
    cand_idx = np.array(cand_idx, dtype=np.int64)
    cand_p = np.array(cand_p, dtype=float).reshape(-1, ROW)
    free = np.zeros((len(cand_idx), 2), dtype=np.bool_)
    if len(cand_idx):
        s, v = own[:3] - intr[cand_idx, :3], own[3:] - intr[cand_idx, 3:]
        free[:, 0] = bk.axis_never_close(s, v, cand_p, lookahead, True)
        free[:, 1] = bk.axis_never_close(s, v, cand_p, lookahead, False)
    active = np.array([any(regions[r]) for r in CONFLICT_REGIONS], dtype=np.bool_)
    inputs = (
        active,
        np.array(conf_off, dtype=np.int64),
        np.array(conf_idx, dtype=np.int64),
        np.array(conf_p, dtype=float).reshape(-1, ROW),
        np.array(cand_off, dtype=np.int64),
        cand_idx,
        cand_p,
        np.array(cand_at, dtype=float),
        free,
    )
    on = np.repeat(active, np.diff(cand_off))  # the candidates of active regions
    swept = [bool(len(conf_idx)) or bool((on & ~free[:, axis]).any()) for axis in (0, 1)]
    return np.ascontiguousarray(intr[:, :3]), np.ascontiguousarray(intr[:, 3:]), inputs, swept


def _contributing(si, vi, count, ac_n, ac_T, ac_p, r):
    """Region r's contributing aircraft of models.air.bands.search.regular in intruder order:
    (si, vi, volume rows, horizons)."""
    c = count[r]
    order = np.argsort(ac_n[r, :c], kind="stable")
    idx = ac_n[r, :c][order]
    return si[idx], vi[idx], np.ascontiguousarray(ac_p[r, :c][order]), ac_T[r, :c][order]


def _conflict(own, intr, th, lookahead):
    """(time_in, conflict) of one pair over [0, lookahead]."""
    d = own - intr
    return bk.loss_start(d[0], d[1], d[2], d[3], d[4], d[5], np.array(_volume(th)), lookahead)


def _region_of(intervals, val, mod) -> str:
    """Region at the current value; on a shared edge the least severe band (DAIDALUS region_of)."""
    if mod:
        val = val % mod
    best = None
    for lo, hi, reg in intervals:
        if lo - 1e-9 <= val <= hi + 1e-9 or (mod and lo - 1e-9 <= val + mod <= hi + 1e-9):
            if best is None or CONFLICT_ORDER[reg] < CONFLICT_ORDER[best]:
                best = reg
    return best or "UNKNOWN"
