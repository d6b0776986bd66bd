"""Band dimensions -- track, ground speed, vertical speed (altitude: :mod:`models.air.bands.altitude`):
each one's candidate grid around the ownship value, the manoeuvre that reaches a candidate, and its
green mask (intruders x candidates) from the compiled loops."""

from __future__ import annotations

import math

import numpy as np

from models.air.bands import loops as bl
from models.air.bands import maneuvers
from models.air.bands import search as band_search
from models.air.bands.intervals import TOL, is_empty, true_runs, union_of
from models.air.bands.params import BandsParams
from models.air.bands.volumes import Check

TWO_PI = 2.0 * math.pi


class Dimension:
    """Common grid logic for the relative dimensions (hdir, hs, vs)."""

    name = ""
    mod = 0.0
    index_of_recovery = 0

    def __init__(self, prm: BandsParams):
        self.prm = prm

    # grid -----------------------------------------------------------------
    def own_value(self, own) -> float:
        raise NotImplementedError

    def value_range(self, own):
        raise NotImplementedError

    def step(self) -> float:
        raise NotImplementedError

    def instantaneous(self) -> bool:
        raise NotImplementedError

    def max_steps(self, own):
        """(max steps down/left, max steps up/right) as DAIDALUS maxdown/maxup (once per ownship state)."""
        return self._memo(own, "steps", lambda: self._max_steps(own))

    def _max_steps(self, own):
        val = self.own_value(own)
        lo, hi = self.value_range(own)
        st = self.step()
        if self.mod:
            rel_lo, rel_hi = self.prm.left_hdir, self.prm.right_hdir
            if abs(((lo - hi) + math.pi) % TWO_PI - math.pi) < 1e-9:
                rel_lo = rel_hi = math.pi
        else:
            rel_lo, rel_hi = val - lo, hi - val
        out = []
        for rel in (rel_lo, rel_hi):
            n = int(math.ceil(rel / st - 1e-12))
            if self.mod and n * st > self.mod / 2.0 + 1e-9:
                n -= 1
            out.append(max(n, 0))
        return tuple(out)

    def valid(self, own) -> bool:
        val = self.own_value(own)
        lo, hi = self.value_range(own)
        return bool(self.mod) or (lo - 1e-9 <= val <= hi + 1e-9)

    # trajectories ---------------------------------------------------------
    def rate(self) -> float:
        raise NotImplementedError

    def trajectory(self, own, t, d):
        raise NotImplementedError

    def instant_velocity(self, own, delta):
        raise NotImplementedError

    # masks ------------------------------------------------------------------
    def masks(self, own, si, vi, chk: Check):
        """Green candidates (N, n_left + n_right + 1) in signed step order, and red_exists (N,).

        red_exists is DAIDALUS ``any_red``: some candidate of either side predicts a loss.
        """
        maxl, maxr = self.max_steps(own)
        (left, red_l), (right, red_r) = (
            self._side(own, si, vi, chk, d, mx, False) for d, mx in ((-1, maxl), (1, maxr))
        )
        return np.concatenate([left[:, :0:-1], right], axis=1), red_l | red_r

    def width(self, own) -> int:
        """Number of candidates (both sides and the current value)."""
        return sum(self.max_steps(own)) + 1

    def green_all(self, own, si, vi, chk: Check, prior=None, run=0):
        """Candidates green for every intruder and in ``prior`` (default: all),
        ``prior & masks(...)[0].all(axis=0)``: the compiled loops skip candidates outside ``prior``
        and stop testing one at its first red intruder.  ``run`` > 0: a side stops at ``run``
        consecutive green candidates (then only :meth:`has_run` may read the result)."""
        maxl, maxr = self.max_steps(own)
        if prior is None:
            prior = np.ones(maxl + maxr + 1, dtype=np.bool_)
        left = self._side(own, si, vi, chk, -1, maxl, True, np.ascontiguousarray(prior[maxl::-1]), run)
        right = self._side(own, si, vi, chk, 1, maxr, True, np.ascontiguousarray(prior[maxl:]), run)
        return np.concatenate([left[:0:-1], right])

    def has_run(self, own, si, vi, chk: Check, prior=None, run=2) -> bool:
        """Some ``run`` consecutive candidates are green for every intruder and in ``prior``
        (run 2: the none set is not empty; run 1: some candidate is green), stopping at the first."""
        maxl, maxr = self.max_steps(own)
        if prior is None:
            prior = np.ones(maxl + maxr + 1, dtype=np.bool_)
        left = self._side(own, si, vi, chk, -1, maxl, True, np.ascontiguousarray(prior[maxl::-1]), run)
        if has_run(left, run):
            return True
        right = self._side(own, si, vi, chk, 1, maxr, True, np.ascontiguousarray(prior[maxl:]), run)
        # no early exit in the left side: its mask is whole, and a run may span both sides
        return has_run(np.concatenate([left[:0:-1], right]), run)

    def any_green(self, own, si, vi, chk: Check) -> bool:
        """Some candidate is green for every intruder (``green_all(...).any()``, stopping at the first)."""
        return self.has_run(own, si, vi, chk, run=1)

    def _side(self, own, si, vi, chk: Check, d, mx, combined, prior=None, run=0):
        test = green_test(chk, self.prm.lookahead)
        if self.instantaneous():
            k = np.arange(mx + 1)
            vel = np.ascontiguousarray(self.instant_velocity(own, d * k * self.step()))
            pos = np.ascontiguousarray(np.broadcast_to(np.asarray(own[:3], dtype=float), vel.shape))
            return (
                bl.instant_side_all(pos, vel, si, vi, test, prior, run)
                if combined
                else bl.instant_side(pos, vel, si, vi, test)
            )
        side = self._memo(own, ("side", d, mx), lambda: self._side_geometry(own, d, mx))
        return (
            bl.kinematic_side_all(side, si, vi, test, prior, run) if combined else bl.kinematic_side(side, si, vi, test)
        )

    def _memo(self, own, key, make):
        """Ownship-only geometry, computed once per ownship state (cleared by BandsSolver.compute)."""
        cache = self.__dict__.setdefault("_cache", {})
        full = (np.asarray(own, dtype=float).tobytes(), key)
        if full not in cache:
            cache[full] = make()
        return cache[full]

    def clear(self):
        self.__dict__["_cache"] = {}

    # compiled searches (kinematic only) ------------------------------------------
    def search_geometry(self, own):
        """(is altitude, side samples, level-out samples) for models.air.bands.search: both sides'
        manoeuvre samples (left, right) here."""
        maxl, maxr = self.max_steps(own)
        left = self._memo(own, ("side", -1, maxl), lambda: self._side_geometry(own, -1, maxl))
        right = self._memo(own, ("side", 1, maxr), lambda: self._side_geometry(own, 1, maxr))
        return False, (left, right), NO_ALT

    def regular(self, own, si, vi, inputs):
        """Every region's none set and contributing aircraft (models.air.bands.search.regular) of the
        intruders (si, vi (N, 3)) and the region inputs of one step (``bands._region_inputs``)."""
        alt, rel, altg = self.search_geometry(own)
        return band_search.regular(
            alt, rel, altg, self.width(own), si, vi, self.name in ("hdir", "hs"), float(self.prm.lookahead), *inputs
        )

    def recovery(self, own, si, vi, params, T):
        """Recovery of the contributing intruders (models.air.bands.search.recovery):
        (none mask, time, n factor, D, H)."""
        p = self.prm
        nmac = np.array([[p.horizontal_nmac, p.vertical_nmac]], dtype=float)
        rec = np.array([[p.min_horizontal_recovery, p.min_vertical_recovery]], dtype=float)
        mask, rt, nf, h, v = band_search.recovery(
            *self.search_geometry(own),
            self.width(own),
            si,
            vi,
            params,
            T,
            nmac,
            rec,
            float(p.ca_factor),
            bool(p.ca_bands),
            float(p.recovery_stability),
            float(p.lookahead),
        )
        return mask, float(rt), int(nf), float(h), float(v)

    def _side_geometry(self, own, d, mx) -> bl.Side:
        """Samples of side d (mx steps): candidate k flown for t_k = k * step / rate."""
        ts = self.step() / self.rate()
        t = np.arange(mx + 1) * ts
        pos, vel = self.trajectory(own, t, d)
        return bl.Side(pos - t[:, None] * vel, vel, t, ts)

    # values -------------------------------------------------------------------
    def none_intervals(self, own, mask):
        """Closed value intervals of the green runs (>= 2 candidates) of a combined mask."""
        maxl, _ = self.max_steps(own)
        val, st = self.own_value(own), self.step()
        runs = true_runs(mask)
        lo, hi = self.value_range(own)
        out = []
        for a, b in runs:
            lb, ub = val + (a - maxl) * st, val + (b - maxl) * st
            out.extend(self._clip(lb, ub, lo, hi))
        return union_of(out)

    def _clip(self, lb, ub, lo, hi):
        if self.mod:
            if ub - lb >= TWO_PI - 1e-9:
                return [(0.0, TWO_PI)]
            lb, ub = lb % TWO_PI, ub % TWO_PI
            if abs(lb - ub) < TOL:
                return []
            return [(lb, ub)] if lb < ub else [(0.0, ub), (lb, TWO_PI)]
        lb, ub = max(lo, lb), min(hi, ub)
        return [(lb, ub)] if ub - lb > TOL else []

    def domain(self, own):
        return (0.0, TWO_PI) if self.mod else self.value_range(own)


class DirBands(Dimension):
    name, mod, index_of_recovery = "hdir", TWO_PI, 0

    def own_value(self, own):
        return maneuvers.track_of(own)

    def value_range(self, own):
        val = self.own_value(own)
        return (val - self.prm.left_hdir) % TWO_PI, (val + self.prm.right_hdir) % TWO_PI

    def step(self):
        return self.prm.hdir_step

    def instantaneous(self):
        return self.prm.turn_rate == 0.0

    def rate(self):
        return self.prm.turn_rate

    def trajectory(self, own, t, d):
        return maneuvers.turn(own, t, self.prm.turn_rate, d)

    def instant_velocity(self, own, delta):
        gs = math.hypot(own[3], own[4])
        trk = self.own_value(own) + delta
        return np.stack([gs * np.sin(trk), gs * np.cos(trk), np.full_like(trk, own[5])], axis=-1)


class HsBands(Dimension):
    name, index_of_recovery = "hs", 1

    def own_value(self, own):
        return math.hypot(own[3], own[4])

    def value_range(self, own):
        return self.prm.hs_min, self.prm.hs_max

    def step(self):
        return self.prm.hs_step

    def instantaneous(self):
        return self.prm.horizontal_accel == 0.0

    def rate(self):
        return self.prm.horizontal_accel

    def trajectory(self, own, t, d):
        return maneuvers.gs_accel(own, t, self.prm.horizontal_accel, d)

    def instant_velocity(self, own, delta):
        trk = maneuvers.track_of(own)
        gs = self.own_value(own) + delta
        return np.stack([gs * math.sin(trk), gs * math.cos(trk), np.full_like(gs, own[5])], axis=-1)


class VsBands(Dimension):
    name, index_of_recovery = "vs", 2

    def own_value(self, own):
        return float(own[5])

    def value_range(self, own):
        return self.prm.vs_min, self.prm.vs_max

    def step(self):
        return self.prm.vs_step

    def instantaneous(self):
        return self.prm.vertical_accel == 0.0

    def rate(self):
        return self.prm.vertical_accel

    def trajectory(self, own, t, d):
        return maneuvers.vs_accel(own, t, self.prm.vertical_accel, d)

    def instant_velocity(self, own, delta):
        delta = np.asarray(delta, dtype=float)
        return np.stack([np.full_like(delta, own[3]), np.full_like(delta, own[4]), own[5] + delta], axis=-1)


# the geometry the recovery bisection does not use (the other kind of dimension's), with its types
NO_REL = (bl.Side(np.zeros((1, 3)), np.zeros((1, 3)), np.zeros(1), 1.0),) * 2
NO_ALT = bl.LevelOut(
    np.zeros((1, 1)),
    np.zeros((1, 1), dtype=np.bool_),
    np.zeros((1, 1, 3)),
    np.zeros((1, 1, 3)),
    np.zeros((1, 1, 3))[:, 0, :],
    np.zeros((1, 1, 3))[:, 0, :],
    np.zeros(1),
    np.zeros(1),
    np.zeros(1),
    np.zeros(1, dtype=np.bool_),
    np.zeros(1, dtype=np.int64),
    np.zeros((1, 3)),
    np.zeros((1, 3)),
)


def has_run(mask, run) -> bool:
    """``run`` consecutive True values in ``mask`` (run 1: any; run 2: a none interval, band_intervals.is_empty).

    Parameters
    ----------
    mask : numpy.ndarray
        bool per candidate.
    run : int
        1 or 2.

    Returns
    -------
    bool
    """
    return bool(mask.any()) if run == 1 else not is_empty(mask)


def green_test(chk: Check, lookahead: float) -> bl.GreenTest:
    """The compiled loops' test of a check: its detector kind and parameter rows, window and
    recovery volume (kind 1 cylinder; none: has_rec False).

    Parameters
    ----------
    chk : Check
        The check: its detector, window [B, T] and recovery volume.
    lookahead : float
        The lookahead (s).

    Returns
    -------
    GreenTest
        The compiled loops' description of the test.
    """
    rec = chk.rec
    return bl.GreenTest(
        chk.det.kind,
        chk.det.params,
        float(chk.B),
        np.asarray(chk.T, dtype=float),
        rec.kind if rec is not None else 1,
        rec.params if rec is not None else np.zeros((1, 2)),
        rec is not None,
        float(lookahead),
        bool(chk.los_step),
    )
