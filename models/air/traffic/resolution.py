"""Resolution for every alerted aircraft of a traffic run: bands track resolution, hold, return to route.

Per aircraft, three modes:

* **nominal** -- straight flight on its route (the line through its entry
  point along its entry velocity);
* **resolving** -- taken when its alert level reaches the corrective level:
  the DAIDALUS track bands of the aircraft against every intruder the grid
  reaches (``models.air.bands.solver``, kinematic, track dimension only) give the
  resolution on the preferred side (policy ``preferred_track``: DAIDALUS'
  preferred direction, the nearer band edge); the aircraft turns to it at
  the bands' turn rate and holds it until its level has stayed below the
  corrective one for ``clear`` seconds;
* **rejoining** -- it steers for the route position ``rejoin_ahead`` seconds
  ahead and is nominal again once within ``rejoined`` of the route line.

A new corrective alert while rejoining starts a new resolution.  No
resolution (saturated bands) leaves the aircraft on its course.  The extra
distance of an episode is the distance flown minus the progress made along
the route over the same time.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from models.air.bands import solver as bands_mod
from models.air.bands.solver import BandsParams

NOMINAL, RESOLVING, REJOINING = 0, 1, 2


@dataclass(frozen=True)
class TrafficResolver:
    bands: BandsParams
    policy: str
    clear: float  # s below the corrective level before the return
    rejoin_ahead: float  # s
    rejoined: float  # m cross-track
    turn_rate: float  # rad/s
    margin: float  # rad beyond the band edge, on the preferred side


class ResolutionState:
    """Modes, commanded headings and route lines of every aircraft slot."""

    def __init__(self, resolver: TrafficResolver, st, t: float):
        self.r = resolver
        self.solver = bands_mod.BandsSolver(resolver.bands)
        n = len(st)
        self.mode = np.zeros(n, dtype=np.int8)
        self.cmd = np.zeros(n)
        self.clear_since = np.full(n, np.nan)
        self.flown = np.zeros(n)
        self.t_start = np.zeros(n)
        self.p_start = np.zeros((n, 2))
        self.p0, self.v0, self.t0 = st[:, :2].copy(), st[:, 3:5].copy(), np.full(n, t)
        self.issued, self.saturated, self.episodes, self.extra = 0, 0, 0, 0.0
        self.seconds = 0.0

    def reset(self, idx, st, t):
        """New flights in these slots: their route is their entry point and velocity."""
        self.extra += self._extra(idx[self.mode[idx] != NOMINAL], st)  # flights leaving while resolving
        self.mode[idx] = NOMINAL
        self.clear_since[idx] = np.nan
        self.flown[idx] = 0.0
        self.p0[idx], self.v0[idx], self.t0[idx] = st[idx, :2], st[idx, 3:5], t

    def _route_point(self, idx, t):
        return self.p0[idx] + self.v0[idx] * (t - self.t0[idx])[:, None]

    def steer(self, st, dt):
        """Turn every non-nominal aircraft toward its commanded heading (speed kept), in place."""
        act = np.flatnonzero(self.mode != NOMINAL)
        if not act.size:
            return
        vx, vy = st[act, 3], st[act, 4]
        speed = np.hypot(vx, vy)
        hdg = np.arctan2(vx, vy)
        err = np.pi - np.mod(np.pi - (self.cmd[act] - hdg), 2 * np.pi)
        hdg = hdg + np.clip(err, -self.r.turn_rate * dt, self.r.turn_rate * dt)
        st[act, 3], st[act, 4] = speed * np.sin(hdg), speed * np.cos(hdg)
        self.flown[act] += speed * dt

    def update(self, t, st, i, j, level, corrective: int, alerter):
        """After a detection step: start, hold, end resolutions; returns nothing, changes st in place."""

        n = len(st)
        worst = np.zeros(n, dtype=np.int64)
        np.maximum.at(worst, i, level)
        np.maximum.at(worst, j, level)
        alerted = worst >= corrective
        # aircraft that need a (new) resolution
        start = np.flatnonzero(alerted & (self.mode != RESOLVING))
        if start.size:
            t0 = time.perf_counter()
            partners = _partners(i, j, start, n)
            for a in start:
                others = partners[a]
                res = self.solver.compute(st[a], st[others], [alerter] * len(others), dims=("hdir",))["hdir"]
                val = res.resolution_up if res.preferred_up else res.resolution_low
                if not math.isfinite(val):
                    self.saturated += 1
                    continue
                if self.mode[a] == NOMINAL:
                    self.episodes += 1
                    self.flown[a] = 0.0
                    self.t_start[a] = t
                    self.p_start[a] = st[a, :2]
                val = val + (self.r.margin if res.preferred_up else -self.r.margin)
                self.mode[a], self.cmd[a], self.clear_since[a] = RESOLVING, val, np.nan
                self.issued += 1
            self.seconds += time.perf_counter() - t0
        # resolving and clear long enough: return
        res_now = self.mode == RESOLVING
        newly_clear = res_now & ~alerted & np.isnan(self.clear_since)
        self.clear_since[newly_clear] = t
        self.clear_since[res_now & alerted] = np.nan
        back = np.flatnonzero(res_now & ~alerted & (t - self.clear_since >= self.r.clear))
        self.mode[back] = REJOINING
        rej = np.flatnonzero(self.mode == REJOINING)
        if rej.size:
            aim = self._route_point(rej, t + self.r.rejoin_ahead) - st[rej, :2]
            self.cmd[rej] = np.arctan2(aim[:, 0], aim[:, 1])
            d = st[rej, :2] - self.p0[rej]
            u = self.v0[rej] / np.maximum(np.hypot(self.v0[rej, 0], self.v0[rej, 1]), 1e-9)[:, None]
            cross = np.abs(d[:, 0] * u[:, 1] - d[:, 1] * u[:, 0])
            done = rej[cross < self.r.rejoined]
            if done.size:
                self.extra += self._extra(done, st)
                st[done, 3:5] = self.v0[done]
                self.mode[done] = NOMINAL

    def _extra(self, idx, st) -> float:
        """Distance flown since the episode started minus the progress along the route (m)."""
        if not len(idx):
            return 0.0
        u = self.v0[idx] / np.maximum(np.hypot(self.v0[idx, 0], self.v0[idx, 1]), 1e-9)[:, None]
        along = np.sum((st[idx, :2] - self.p_start[idx]) * u, axis=1)
        return float(np.sum(self.flown[idx] - along))

    def close(self, t, st):
        """Episodes still open at the end count their extra distance so far."""
        self.extra += self._extra(np.flatnonzero(self.mode != NOMINAL), st)


def _partners(i, j, who, n):
    """Every grid partner of each aircraft in ``who``."""
    mark = np.zeros(n, dtype=bool)
    mark[who] = True
    out = {int(a): [] for a in who}
    for a, b in zip(i[mark[i]], j[mark[i]]):
        out[int(a)].append(int(b))
    for a, b in zip(j[mark[j]], i[mark[j]]):
        out[int(a)].append(int(b))
    return {a: np.array(sorted(v), dtype=int) for a, v in out.items()}
