"""Traffic-scale fast-time simulation: every aircraft is ownship and intruder at once, on one clock.

Traffic (``models.air.traffic.generator``' distributions): N aircraft uniform in a
square that holds one aircraft per ``density_nmi2``; heading U[0, 360) deg,
ground speed U[380, 500] kt clipped into each aircraft's OpenAP envelope,
altitude U[FL300, FL400], a share climbing or descending at 500-2500 fpm
(level again at the FL300 / FL400 limits).  Aircraft fly straight; one that
leaves the square is replaced by a new flight entering at a random point of
the boundary, heading inwards, so the density stays constant.

Every ``detect_every`` seconds: grid candidates (``models.air.wellclear.neighbours``,
the exact reach of the current traffic) -> DO-365 DWC alert level per pair
(``models.air.wellclear.dwc``; the volume is symmetric, so a pair's level is
both aircraft's) -> WCS per aircraft (the highest over its pairs; 4 in a
loss of DAA well clear).  Metrics kept in memory are per-step counts and
per-pair episodes only; the alerted pairs of every detection step are
handed to a ``sink`` (the stage streams them to Parquet), so memory does
not grow with N x T.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace

import numpy as np

from models import units as u
from models.air.flight import guidance, pointmass
from models.air.traffic.resolution import ResolutionState
from models.air.wellclear import dwc as wellclear
from models.air.wellclear import neighbours as nb


@dataclass(frozen=True)
class TrafficParams:
    """SI traffic definition (built by ``config.traffic.models.traffic_of``)."""

    n_aircraft: int
    side: float  # m, square side
    duration: float  # s
    dt: float  # s
    detect_every: float  # s
    seed: int
    climbing_share: float
    speed_range: tuple  # (min, max) m/s
    alt_range: tuple  # (min, max) m
    vs_range: tuple  # (min, max) m/s, magnitude of climbs / descents
    type_names: tuple  # OpenAP types, drawn per flight
    type_speed_limits: tuple  # per type (min, max) TAS m/s at cruise
    nmac: tuple  # (horizontal, vertical) m
    plans: object = None  # PlannedFlights: fly these flight plans instead of the generator's traffic


@dataclass(frozen=True)
class PlannedFlights:
    """Flight plans on a plane (SI), from a flights file (``config.traffic.schema.planned_flights``)."""

    ids: tuple  # the file's flight ids; the outputs number flights 0.. in this order
    types: tuple
    t_start: np.ndarray  # s
    routes: object  # models.air.flight.guidance.Routes
    limits: object  # models.air.flight.pointmass.Limits, per flight
    extent: tuple  # (x min, x max, y min, y max) m


@dataclass
class Episodes:
    """Open pair episodes (flight ids -> start time) and the closed durations."""

    open: dict = field(default_factory=dict)
    durations: list = field(default_factory=list)

    def update(self, keys, t):
        now = set(keys)
        for k in list(self.open):
            if k not in now:
                self.durations.append(t - self.open.pop(k))
        for k in now:
            self.open.setdefault(k, t)

    def close(self, t):
        self.durations.extend(t - t0 for t0 in self.open.values())
        self.open.clear()


@dataclass
class TrafficResult:
    """Per detection step counts and the episode statistics (no per-aircraft history)."""

    t: np.ndarray  # detection times (s)
    alerts_by_level: np.ndarray  # (steps, levels + 1): pairs at level >= 1, 2, ... and in LoWC
    wcs_share: np.ndarray  # (steps, 5): share of aircraft at WCS 0..4
    nmac_pairs: np.ndarray  # (steps,)
    candidates: np.ndarray  # (steps,) grid candidate pairs evaluated
    flight_hours: float
    flights: int
    onsets: dict  # alert level (1-based) -> pair alert onsets at that level or above
    lowc_durations: np.ndarray  # s, one per LoWC pair episode
    nmac_durations: np.ndarray
    min_separation: np.ndarray  # nmi, per alerted pair episode: the smallest horizontal separation seen
    density_hist: np.ndarray  # (bins, bins) aircraft-steps per cell over the square
    density_edges: tuple  # (x edges, y edges) nmi
    seconds: dict  # wall seconds by part: dynamics, grid, dwc, bands (resolutions), output
    resolution: dict = None  # with a resolver: issued, saturated, episodes, extra_nmi
    airborne_max: int = 0  # most aircraft airborne at one detection step


def _draw(rng, n, prm: TrafficParams):
    """Headings, speeds, altitudes, vertical speeds and types of n new flights."""
    hdg = rng.uniform(0, 2 * np.pi, n)
    kind = rng.integers(0, len(prm.type_names), n)
    lo = np.array([prm.type_speed_limits[k][0] for k in kind])
    hi = np.array([prm.type_speed_limits[k][1] for k in kind])
    gs = np.clip(rng.uniform(*prm.speed_range, n), lo, hi)
    z = rng.uniform(*prm.alt_range, n)
    climbing = rng.random(n) < prm.climbing_share
    vs = np.where(climbing, rng.choice([-1.0, 1.0], n) * rng.uniform(*prm.vs_range, n), 0.0)
    return hdg, gs, z, vs, kind


def initial_states(prm: TrafficParams, rng):
    """The generator's traffic at t = 0: every aircraft uniform in the square, its heading, ground
    speed, altitude and vertical speed drawn as :class:`TrafficParams` says.

    Parameters
    ----------
    prm : TrafficParams
        The traffic's size, square and draws (SI).
    rng : numpy.random.Generator
        The random stream.

    Returns
    -------
    tuple of numpy.ndarray
        States (n, 6): x, y, z (m), vx, vy, vz (m/s); and each aircraft's type index (n,).
    """
    n = prm.n_aircraft
    hdg, gs, z, vs, kind = _draw(rng, n, prm)
    x, y = rng.uniform(0, prm.side, n), rng.uniform(0, prm.side, n)
    return np.column_stack([x, y, z, gs * np.sin(hdg), gs * np.cos(hdg), vs]), kind


def _entering(prm: TrafficParams, rng, n):
    """n flights entering at uniform points of the boundary, heading into the square (+-80 deg)."""
    hdg, gs, z, vs, kind = _draw(rng, n, prm)
    side = rng.integers(0, 4, n)
    s = rng.uniform(0, prm.side, n)
    x = np.select([side == 0, side == 1, side == 2], [s, np.full(n, prm.side), s], np.zeros(n))
    y = np.select([side == 0, side == 1, side == 2], [np.zeros(n), s, np.full(n, prm.side)], s)
    inward = np.array([0.0, 1.5 * np.pi, np.pi, 0.5 * np.pi])[side]  # north, west, south, east
    hdg = inward + rng.uniform(-80, 80, n) * u.DEG
    return np.column_stack([x, y, z, gs * np.sin(hdg), gs * np.cos(hdg), vs]), kind


def all_pairs(states, **_):
    """Every pair i < j (the brute-force baseline of the grid).

    Parameters
    ----------
    states : numpy.ndarray
        float (n, 6): the aircraft's states (only their number is read).

    Returns
    -------
    tuple of numpy.ndarray
        The indices (i, j) of every pair with i < j, as ``numpy.triu_indices``.
    """
    return np.triu_indices(len(states), 1)


class GeneratedTraffic:
    """The generator's traffic: N straight flights in the square, a leaving flight replaced at the boundary."""

    def __init__(self, prm: TrafficParams, rng):
        self.prm, self.rng = prm, rng
        self.st, self.kind = initial_states(prm, rng)
        self.ids = np.arange(prm.n_aircraft)
        self.next_id = self.flights = prm.n_aircraft
        self.extent = (0.0, prm.side, 0.0, prm.side)

    def step(self, t, dt, res_state=None):
        st, prm = self.st, self.prm
        st[:, :3] += st[:, 3:] * dt
        if res_state is not None:
            res_state.steer(st, dt)
        zlo, zhi = prm.alt_range
        level_off = ((st[:, 2] >= zhi) & (st[:, 5] > 0)) | ((st[:, 2] <= zlo) & (st[:, 5] < 0))
        st[level_off, 5] = 0.0
        st[:, 2] = np.clip(st[:, 2], zlo, zhi)
        out = (st[:, 0] < 0) | (st[:, 0] > prm.side) | (st[:, 1] < 0) | (st[:, 1] > prm.side)
        if out.any():
            m = int(out.sum())
            st[out], self.kind[out] = _entering(prm, self.rng, m)
            self.ids[out] = np.arange(self.next_id, self.next_id + m)
            if res_state is not None:
                res_state.reset(np.flatnonzero(out), st, t)
            self.next_id += m
            self.flights += m

    def snapshot(self):
        """(states (m, 6) of the airborne aircraft, their flight ids); the array itself, not a copy."""
        return self.st, self.ids


class PlannedTraffic:
    """Flights of a flight-plan table (``PlannedFlights``): each takes off at its start time at its first
    waypoint, flies its route with the fast-time simulator's guidance and point-mass dynamics
    (models.air.flight.guidance / pointmass, every aircraft of one type shares its OpenAP limits) and
    leaves at its last waypoint."""

    def __init__(self, plans):

        self.plans = plans
        r = plans.routes
        n = len(r.count)
        course0 = np.mod(np.arctan2(r.x[:, 1] - r.x[:, 0], r.y[:, 1] - r.y[:, 0]), 2 * np.pi)
        self.state = pointmass.State(
            x=r.x[:, 0].copy(),
            y=r.y[:, 0].copy(),
            h=r.h[:, 0].copy(),
            trk=course0,
            tas=r.tas[:, 0].copy(),
            vs=np.zeros(n),
        )
        self.wp = np.ones(n, dtype=np.int64)
        self.started = np.zeros(n, dtype=bool)
        self.done = np.zeros(n, dtype=bool)
        self.ids = np.arange(n)
        self.flights = 0
        self.extent = plans.extent

    def _activate(self, t):
        new = ~self.started & (self.plans.t_start <= t + 1e-9)
        self.started |= new
        self.flights += int(new.sum())

    def step(self, t, dt, res_state=None):

        act = np.flatnonzero(self.started & ~self.done)
        if act.size:
            r, lim = self.plans.routes, self.plans.limits
            sub_r = guidance.Routes(x=r.x[act], y=r.y[act], h=r.h[act], tas=r.tas[act], count=r.count[act])
            s = self.state
            sub = pointmass.State(x=s.x[act], y=s.y[act], h=s.h[act], trk=s.trk[act], tas=s.tas[act], vs=s.vs[act])
            wp, done = guidance.advance_waypoints(sub, sub_r, self.wp[act], lim.max_bank[act], dt)
            trk, tas, vs = guidance.commands(sub, sub_r, wp)
            sub_lim = pointmass.Limits(
                max_bank=lim.max_bank[act],
                max_accel=lim.max_accel[act],
                max_climb=lim.max_climb[act],
                max_descent=lim.max_descent[act],
            )
            nxt = pointmass.step(sub, trk, tas, vs, sub_lim, (np.zeros(act.size), np.full(act.size, np.inf)), dt)
            fields = {f: getattr(s, f).copy() for f in ("x", "y", "h", "trk", "tas", "vs")}
            for f in fields:
                fields[f][act] = getattr(nxt, f)
            self.state = replace(s, **fields)
            self.wp[act] = wp
            self.done[act[done]] = True
        self._activate(t)

    def snapshot(self):
        act = np.flatnonzero(self.started & ~self.done)
        s = self.state
        gs = np.sqrt(np.maximum(s.tas[act] ** 2 - s.vs[act] ** 2, 0.0))
        st = np.column_stack(
            [s.x[act], s.y[act], s.h[act], gs * np.sin(s.trk[act]), gs * np.cos(s.trk[act]), s.vs[act]]
        )
        return st, self.ids[act]


def run(
    prm: TrafficParams,
    alerter: wellclear.Alerter,
    sink=None,
    progress=None,
    timer=None,
    pair_finder=None,
    resolver=None,
) -> TrafficResult:
    """Fly the traffic for ``prm.duration``; ``sink(t, i_ids, j_ids, level, lowc, hsep, vsep)`` gets the
    alerted pairs of each detection step; ``progress(dt)`` is told the simulated seconds done;
    ``pair_finder`` (default: the grid, ``neighbours.grid_pairs``) gives the candidate pairs;
    ``resolver`` (``models.air.traffic.resolution.TrafficResolver``) resolves every corrective alert.

    Parameters
    ----------
    prm : TrafficParams
        The traffic, its duration and its steps (SI).
    alerter : models.air.wellclear.dwc.Alerter
        The DWC alerter every pair is evaluated with.
    sink : callable, optional
        Receives the alerted pairs of each detection step (ids, alert level, LoWC, separations in m).
    progress : callable, optional
        Receives the simulated seconds of each step.
    timer : callable, optional
        The clock of the phase timings (default ``time.perf_counter``).
    pair_finder : callable, optional
        ``(states, ...) -> (i, j)``: the candidate pairs (default the neighbour grid).
    resolver : TrafficResolver, optional
        Resolves every corrective alert; None: detection only.

    Returns
    -------
    TrafficResult
        Per detection step the pairs alerted at each level and in LoWC, the WCS shares, the NMAC
        pairs and the candidates evaluated; the episode statistics (flight hours, alert onsets, LoWC
        and NMAC durations, smallest separations, the density over the square).
    """

    clock = timer or time.perf_counter
    rng = np.random.default_rng(prm.seed)
    if prm.plans is not None:
        if resolver is not None:
            raise ValueError("resolutions need generated traffic; flight-plan traffic is flown as planned")
        src = PlannedTraffic(prm.plans)
        src._activate(0.0)
    else:
        src = GeneratedTraffic(prm, rng)
    res_state = None
    if resolver is not None:
        res_state = ResolutionState(resolver, src.st, 0.0)
    n_steps = int(round(prm.duration / prm.dt))
    every = max(1, int(round(prm.detect_every / prm.dt)))
    # the grid's pair criterion over the horizon the results need: an alert looks at most
    # wellclear.alert_horizon ahead (55 s under DO-365, against its 180 s lookahead: a reach half as
    # long, a quarter of the area searched); the bands of a resolution see every aircraft the grid
    # reaches within their lookahead
    pre = dict(
        R=max(t.dthr for t in alerter.levels),
        H=max(t.zthr for t in alerter.levels),
        T=alerter.lookahead if resolver is not None else wellclear.alert_horizon(alerter),
        kh=max(t.tthr for t in alerter.levels),
    )
    bins = 40
    x0, x1, y0, y1 = src.extent
    edges_x, edges_y = np.linspace(x0, x1, bins + 1), np.linspace(y0, y1, bins + 1)
    dens = np.zeros((bins, bins))
    rows = {k: [] for k in ("t", "lv", "wcs", "nmac", "cand")}
    lowc_ep, nmac_ep, alert_ep = Episodes(), Episodes(), {lv: Episodes() for lv in range(1, len(alerter.levels) + 1)}
    min_sep: dict = {}
    min_sep_done: list = []
    sec = {"dynamics": 0.0, "grid": 0.0, "dwc": 0.0, "bands": 0.0, "output": 0.0}
    airborne_s, airborne_max = 0.0, 0
    for k in range(n_steps + 1):
        t = k * prm.dt
        if k > 0:
            t0 = clock()
            n_before = len(src.snapshot()[1])
            src.step(t, prm.dt, res_state)
            airborne_s += n_before * prm.dt
            sec["dynamics"] += clock() - t0
            if progress is not None:
                progress(prm.dt)
        if k % every:
            continue
        t0 = clock()
        st, ids = src.snapshot()
        n_air = len(ids)
        i, j = (pair_finder or nb.grid_pairs)(st, **pre)
        t1 = clock()
        d = st[i] - st[j]
        s3, v3 = (d[:, 0], d[:, 1], d[:, 2]), (d[:, 3], d[:, 4], d[:, 5])
        res = wellclear.alerts(s3, v3, alerter)
        lv, lowc = res.alert_level, res.wcv_violation
        hsep, vsep = np.hypot(d[:, 0], d[:, 1]), np.abs(d[:, 2])
        wcs = np.zeros(n_air, dtype=np.int8)
        np.maximum.at(wcs, i, res.wcs.astype(np.int8))
        np.maximum.at(wcs, j, res.wcs.astype(np.int8))
        nmac = (hsep < prm.nmac[0]) & (vsep < prm.nmac[1])
        t2 = clock()
        if res_state is not None:
            res_state.update(t, st, i, j, lv, alerter.corrective_level, alerter)
        t3 = clock()
        alerted = lv > 0
        if sink is not None and alerted.any():
            sink(t, ids[i][alerted], ids[j][alerted], lv[alerted], lowc[alerted], hsep[alerted], vsep[alerted])
        # the episodes need only the pairs with an event: the others, most of the candidates, are never
        # turned into Python tuples (the same pairs in the same order as filtering them all)
        sel = np.flatnonzero(alerted | lowc | nmac)
        pid = list(zip(ids[i[sel]].tolist(), ids[j[sel]].tolist()))
        lv_s, lowc_s, nmac_s, hsep_s, alerted_s = lv[sel], lowc[sel], nmac[sel], hsep[sel], alerted[sel]
        for L, ep in alert_ep.items():
            ep.update([p for p, a in zip(pid, lv_s >= L) if a], t)
        lowc_ep.update([p for p, a in zip(pid, lowc_s) if a], t)
        nmac_ep.update([p for p, a in zip(pid, nmac_s) if a], t)
        for p, h, a in zip(pid, hsep_s, alerted_s):
            if a:
                min_sep[p] = min(min_sep.get(p, math.inf), h)
        for p in [p for p in min_sep if p not in alert_ep[1].open]:
            min_sep_done.append(min_sep.pop(p))
        h2, _, _ = np.histogram2d(st[:, 0], st[:, 1], bins=[edges_x, edges_y])
        dens += h2
        rows["t"].append(t)
        rows["lv"].append([int((lv >= L).sum()) for L in range(1, len(alerter.levels) + 1)] + [int(lowc.sum())])
        rows["wcs"].append(np.bincount(wcs, minlength=5)[:5] / max(n_air, 1))
        rows["nmac"].append(int(nmac.sum()))
        rows["cand"].append(len(i))
        airborne_max = max(airborne_max, n_air)
        sec["grid"] += t1 - t0
        sec["dwc"] += t2 - t1
        sec["bands"] += t3 - t2
        sec["output"] += clock() - t3
    t_end = n_steps * prm.dt
    resolution = None
    if res_state is not None:
        res_state.close(t_end, st)
        resolution = {
            "issued": res_state.issued,
            "saturated": res_state.saturated,
            "episodes": res_state.episodes,
            "extra_nmi": res_state.extra / u.NMI,
        }
    for ep in (lowc_ep, nmac_ep, *alert_ep.values()):
        ep.close(t_end)
    min_sep_done.extend(min_sep.values())
    onsets = {L: len(ep.durations) for L, ep in alert_ep.items()}
    return TrafficResult(
        t=np.array(rows["t"]),
        alerts_by_level=np.array(rows["lv"]),
        wcs_share=np.array(rows["wcs"]),
        nmac_pairs=np.array(rows["nmac"]),
        candidates=np.array(rows["cand"]),
        flight_hours=airborne_s / 3600.0,
        flights=src.flights,
        onsets=onsets,
        lowc_durations=np.array(lowc_ep.durations),
        nmac_durations=np.array(nmac_ep.durations),
        min_separation=np.array(min_sep_done) / u.NMI,
        density_hist=dens,
        density_edges=(edges_x / u.NMI, edges_y / u.NMI),
        seconds=sec,
        resolution=resolution,
        airborne_max=airborne_max,
    )
