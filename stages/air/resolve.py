"""resolve: the candidate resolutions at the first alert, each flown in fast time and
stepped further while it still conflicts (thesis ch. 3.3 / 5, SPEC A6).

With ``solver/daidalus_bands`` the candidates are the band resolutions of the
first step at which the ownship's WCS > 0 and a band resolution exists: track
right/left, vertical speed up/down, ground speed down/up and altitude up/down
(each where it exists).  Each is flown from that step with its return at the
nominal CPA; a candidate whose flight still reaches ``conflict_wcs``
after the alert is pushed by ``solver.step`` (1 deg, 100 fpm, 5 kt, 100 ft)
and re-flown, up to ``solver.step.max_steps`` times (all steps are flown in
one vectorised batch).  With ``solver/tcas2`` the candidate is the RA
(vertical speed) the TCAS logic issues at its first RA.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from models import units as u
from models.air import bands, fts, pointmass, resolution, tcas
from stages.air import simulate

# name -> (band dimension, kind, direction, rank key)
CANDIDATES = {
    "track_right": ("hdir", "track", 1, "track_right"),
    "track_left": ("hdir", "track", -1, "track_left"),
    "vs_up": ("vs", "vs", 1, "vs_up"),
    "vs_down": ("vs", "vs", -1, "vs_down"),
    "gs_down": ("hs", "gs", -1, "gs_down"),
    "gs_up": ("hs", "gs", 1, "gs_up"),
    "alt_up": ("alt", "alt", 1, "alt_up"),
    "alt_down": ("alt", "alt", -1, "alt_down"),
}
RANK_KEY = {name: spec[3] for name, spec in CANDIDATES.items()} | {"tcas_ra": "tcas_ra"}
THESIS_TYPE = {"track": "track", "gs": "ground_speed", "vs": "vertical_speed", "alt": "altitude",
               "ra": "vertical_speed"}
DOC_UNIT = {"track": 1 / u.DEG, "gs": 1 / u.KT, "vs": 1 / u.FPM, "alt": 1 / u.FT}


@dataclass(frozen=True)
class Attempt:
    value: float  # documents' units (deg, kt, fpm, ft)
    conflict: bool
    counts: tuple  # steps with WCS 1, 2, 3, 4 after the alert


@dataclass(frozen=True)
class Candidate:
    name: str
    kind: str
    value_si: float
    value: float  # documents' units
    attempts: tuple
    conflict: bool


@dataclass(frozen=True)
class Context:
    """What the recovery search needs to fly more return times."""

    k_alert: int
    t_alert: float
    t_cpa: float
    t_end: float
    intruders: np.ndarray  # (T', m, 6) nominal intruder states from the alert step
    wp: np.ndarray
    pre_counts: tuple = (0, 0, 0, 0)  # nominal ownship steps at WCS 1..4 from the first alert to the manoeuvre


@dataclass(frozen=True)
class Resolve:
    ctx: Context = None
    candidates: tuple = field(default_factory=tuple)
    reason: str = ""


def _counts(w):
    return tuple(int((w == s).sum()) for s in (1, 2, 3, 4))


def context(sim, wcs) -> Context:
    own = sim.ownship
    hits = np.flatnonzero(wcs[:, own] > 0)
    if not hits.size:
        return None
    k = int(hits[0])
    traj = sim.traj
    others = [j for j in range(len(traj.ids)) if j != own]
    worst = min(others, key=lambda j: traj.closest_approach(own, j)[1])
    k_cpa, _ = traj.closest_approach(own, worst)
    states = traj.stacked()
    return Context(k_alert=k, t_alert=float(traj.t[k]), t_cpa=float(traj.t[k_cpa]), t_end=float(traj.t[-1]),
                   intruders=np.array(states[k:, others], order="C"), wp=np.ascontiguousarray(traj.wp[:, own]))


class RAControl:
    """Closed-loop TCAS II RA per candidate: each step the RA logic (models.tcas.RATracker)
    against the nearest intruder; the pilot follows the RA's target vertical speed after its
    delay at its acceleration, and levels off once the RA clears."""

    def __init__(self, table, logic, intruders, t0, dt, n):
        self.trackers = [tcas.RATracker(logic, table) for _ in range(n)]
        self.intr, self.t0, self.dt = intruders, t0, dt

    def __call__(self, i, t, states):
        out = np.zeros(len(states))
        intr = self.intr[min(i, len(self.intr) - 1)]
        for c, (tr, own) in enumerate(zip(self.trackers, states)):
            if not np.isfinite(own).all():
                continue
            alive = np.isfinite(intr).all(axis=1)
            if not alive.any():
                continue
            j = np.flatnonzero(alive)[np.argmin(np.hypot(*(intr[alive, :2] - own[:2]).T))]
            ra = tr.update(t, own, intr[j])
            if ra is None:
                target, delay, acc, since = 0.0, 0.0, tr.logic.accel_initial, np.inf
            else:
                target, delay, acc, since = ra.target_vs, ra.delay, ra.accel, t - ra.issued_at
            out[c] = own[5] if since < delay else own[5] + np.clip(target - own[5], -acc * self.dt, acc * self.dt)
        return out


def fly(sim, plan, perf, ctx: Context, kind, value, t_return, rejoin_ahead, alerter, k_start=None, ra=None):
    """Flights and their WCS (T', K) for candidate arrays, from the alert step.

    ``ra`` = (table, logic) flies candidates of kind ``ra`` with the closed-loop TCAS II RA."""
    plane_routes = simulate.routes_of(plan, simulate.plane_of(plan))
    lim = pointmass.Limits(max_bank=perf.max_bank, max_accel=perf.max_accel, max_climb=perf.max_climb,
                           max_descent=perf.max_descent)
    cand = resolution.Candidates(kind=np.asarray(kind), value=np.asarray(value, float),
                                 t_return=np.asarray(t_return, float))
    k0 = ctx.k_alert if k_start is None else k_start
    dt = float(sim.traj.t[1] - sim.traj.t[0])
    control = RAControl(*ra, ctx.intruders, ctx.t_alert, dt, len(cand.kind)) if ra is not None else None
    flight = resolution.fly(sim.traj, plane_routes, sim.ownship, ctx.wp, k0, cand, lim, fts.envelope(perf),
                            rejoin_ahead, ctx.t_end, vs_control=control)
    return flight, resolution.wcs_of(flight, ctx.intruders[: len(flight.t)], alerter)


def _band_candidates(sim, wcs, ctx, det, solver):
    """(name, kind, direction, start value SI, band step SI) of each existing band resolution at the
    first step from the alert with WCS >= ``solver.start_wcs`` that has one."""
    own_i = sim.ownship
    states = sim.traj.air_relative(sim.traj.stacked())  # under wind: heading / airspeed resolutions
    al = det.alerter
    solver_b = bands.BandsSolver(solver.bands)
    for k in range(ctx.k_alert, len(sim.traj.t)):
        if 0 < wcs[k, own_i] < solver.start_wcs:  # alerted, below the start level: wait
            continue
        st = states[k]
        others = [j for j in range(st.shape[0]) if j != own_i and np.isfinite(st[j]).all()]
        res = solver_b.compute(st[own_i], st[others], [al] * len(others))
        found = []
        for name, (dim, kind, d, _) in CANDIDATES.items():
            r = res[dim]
            val = r.resolution_up if d > 0 else r.resolution_low
            if math.isfinite(val):
                found.append((name, kind, d, val))
        if found:
            return k, found
        if wcs[k, own_i] == 0:
            break
    return None, []


def run(sim, wcs, plan, perf, det, solver, conflict_wcs: int, recovery) -> Resolve:
    """Candidates of the solver (``models.air.resolution.ResolverParams``) at the first alert, each
    stepped while its flight still reaches ``conflict_wcs``; ``det`` a ``DetectorParams``."""
    ctx = context(sim, wcs)
    if ctx is None:
        return Resolve(reason="no alert: the nominal flight keeps well clear")
    al = det.alerter
    if solver.ra is not None:
        k_res, found = _tcas_candidate(sim, ctx, solver)
        if not found:
            return Resolve(ctx=ctx, reason="no TCAS RA before the CPA")
    else:
        k_res, found = _band_candidates(sim, wcs, ctx, det, solver)
        if not found:
            return Resolve(ctx=ctx, reason="no band resolution while alerted")
    # the manoeuvre starts at the step the resolution is taken from, or the pilot delay after it
    dt = float(sim.traj.t[1] - sim.traj.t[0])
    k_man = min(k_res + int(round(solver.pilot_delay / dt)), len(sim.traj.t) - 2)
    ctx = Context(k_alert=k_man, t_alert=float(sim.traj.t[k_man]), t_cpa=ctx.t_cpa, t_end=ctx.t_end,
                  intruders=np.array(ctx.intruders[k_man - ctx.k_alert:], order="C"), wp=ctx.wp,
                  pre_counts=_counts(wcs[ctx.k_alert:k_man, sim.ownship]))
    step, ranges = dict(solver.steps), dict(solver.ranges)
    n = solver.max_steps
    ra = solver.ra
    out = []
    for name, kind, d, v0 in found:
        if kind == "ra":  # the closed-loop RA is flown as issued (the logic strengthens or reverses it)
            flight, w = fly(sim, plan, perf, ctx, [kind], [v0], [ctx.t_cpa], recovery.rejoin_ahead, al, ra=ra)
            after = w[1:, 0]
            conf = bool((after >= conflict_wcs).any())
            out.append(Candidate(name=name, kind=kind, value_si=v0, value=v0 / u.FPM, conflict=conf,
                                 attempts=(Attempt(value=v0 / u.FPM, conflict=conf, counts=_counts(after)),)))
            continue
        j = np.arange(n + 1)
        vals = v0 + d * (j + solver.edge_margin_steps) * step[kind]
        if kind == "track":
            vals = np.mod(vals, 2 * math.pi)
        else:  # stepping stops at the end of the range
            lo, hi = ranges[kind]
            vals = np.unique(np.clip(vals, lo, hi))
            vals = vals if d > 0 else vals[::-1]
            j = np.arange(len(vals))
        flight, w = fly(sim, plan, perf, ctx, [kind] * len(j), vals, [ctx.t_cpa] * len(j),
                        recovery.rejoin_ahead, al)
        after = w[1:]
        conflict = (after >= conflict_wcs).any(axis=0)
        free = np.flatnonzero(~conflict)
        last = int(free[0]) if free.size else len(vals) - 1  # the range may end before max_steps
        attempts = tuple(Attempt(value=float(vals[i] * DOC_UNIT[kind]), conflict=bool(conflict[i]),
                                 counts=_counts(after[:, i])) for i in range(last + 1))
        out.append(Candidate(name=name, kind=kind, value_si=float(vals[last]), value=float(vals[last] * DOC_UNIT[kind]),
                             attempts=attempts, conflict=bool(conflict[last])))
    return Resolve(ctx=ctx, candidates=tuple(out))


def _tcas_candidate(sim, ctx, solver):
    """The first RA of the TCAS logic on the nominal encounter, as a vertical-speed resolution."""
    table, logic = solver.ra
    states = sim.traj.stacked()
    own_i = sim.ownship
    others = [j for j in range(states.shape[1]) if j != own_i]
    tracker = tcas.RATracker(logic, table)
    for k in range(len(sim.traj.t)):
        if sim.traj.t[k] > ctx.t_cpa:
            break
        for j in others:
            if np.isfinite(states[k, j]).all() and np.isfinite(states[k, own_i]).all():
                ra = tracker.update(float(sim.traj.t[k]), states[k, own_i], states[k, j])
                if ra is not None:
                    return k, [("tcas_ra", "ra", int(ra.sense), float(ra.target_vs))]
    return None, []
