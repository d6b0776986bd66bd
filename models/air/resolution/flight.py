"""Fast-time flight of resolution manoeuvres and their return to the route (thesis ch. 3.3, 5).

A batch of ownship candidates is flown at once, vectorised over candidates
(each is one row of the point-mass state): from the alert time each holds a
manoeuvre --

* ``track``: turn (bank-limited) to the resolution track and hold it;
* ``gs``: change ground speed (acceleration-limited) to the value and hold;
* ``vs``: fly the resolution vertical speed (climb/descent-limited);
* ``alt``: climb or descend to the resolution altitude and level off;
* ``ra``: fly the vertical speed a closed-loop controller gives each step
  (a TCAS II RA, with its pilot delays, strengthening and reversal);

the other dimensions keep their alert-time values.  At its return time a
candidate heads for a rejoin waypoint generated on its original route
(the nominal position ``rejoin_ahead_s`` after the return time, at the route's
altitude, so an altitude manoeuvre returns to the pre-manoeuvre altitude) and
then flies the rest of its route with the usual guidance.  The intruders fly
their nominal trajectories, so only the ownship is re-simulated.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from models.air.flight import guidance, pointmass
from models.air.wellclear import dwc as wellclear

KINDS = ("track", "gs", "vs", "alt", "ra")


@dataclass(frozen=True)
class ResolverParams:
    """A resolver in SI (built by ``config.resolvers.models.resolver_of``): what proposes the resolutions
    (``resolver``, a ``models.air.resolution.resolvers.Resolver``: the DAIDALUS bands or the TCAS II RA) and
    how a proposed resolution that still conflicts is stepped."""

    name: str
    kind: str  # the solver config's kind ("daidalus_bands" | "tcas2")
    resolver: object  # models.air.resolution.resolvers.Resolver
    steps: tuple  # ((kind, step SI), ...) for track rad, gs m/s, vs m/s, alt m
    max_steps: int
    ranges: tuple  # ((kind, (low, high) SI), ...) the stepping stays inside, for gs, vs, alt
    pilot_delay: float  # s, the manoeuvre starts this long after the proposal's step
    edge_margin_steps: float  # the first value flown is the proposed value + this many steps beyond it


@dataclass(frozen=True)
class RecoveryParams:
    """The return-time search around the CPA and the rejoin waypoint (docs/models.md A6)."""

    step: float  # s
    max_steps: int
    rejoin_ahead: float  # s, the rejoin waypoint is the route position this long after the return starts
    early: bool  # the search may move the return before the CPA (False: hold at least until the CPA)


@dataclass(frozen=True)
class Candidates:
    """One row per candidate flight (SI)."""

    kind: np.ndarray  # str, one of KINDS
    value: np.ndarray  # track rad / ground speed m/s / vertical speed m/s / altitude m
    t_return: np.ndarray  # s, start of the return (inf: never)


@dataclass(frozen=True)
class Flight:
    t: np.ndarray  # (T,)
    states: np.ndarray  # (T, K, 6) x, y, h, vx, vy, vz; NaN once the route is finished


def _rejoin_routes(nominal, routes: guidance.Routes, own: int, wp_nominal, t_join):
    """Per candidate: rejoin point (nominal state at t_join) followed by the rest of the route."""
    t = nominal.t
    k = np.clip(np.searchsorted(t, t_join), 0, len(t) - 1)
    K = len(t_join)
    w = routes.x.shape[1] + 1
    arr = {f: np.full((K, w), np.nan) for f in ("x", "y", "h", "tas")}
    count = np.zeros(K, dtype=np.int64)
    for c in range(K):
        kc = k[c]
        nxt = int(wp_nominal[kc])
        rest = slice(nxt, int(routes.count[own]))
        n_rest = int(routes.count[own]) - nxt
        arr["x"][c, 0], arr["y"][c, 0] = nominal.x[kc, own], nominal.y[kc, own]
        arr["h"][c, 0], arr["tas"][c, 0] = nominal.h[kc, own], nominal.tas[kc, own]
        for f in arr:
            arr[f][c, 1 : 1 + n_rest] = getattr(routes, f)[own, rest]
        count[c] = 1 + n_rest
    return guidance.Routes(count=count, **arr)


def fly(
    nominal,
    routes: guidance.Routes,
    own: int,
    wp_nominal,
    k_start: int,
    cand: Candidates,
    limits_one: pointmass.Limits,
    speed_bounds,
    rejoin_ahead: float,
    t_end: float,
    vs_control=None,
) -> Flight:
    """Fly every candidate from step ``k_start`` of the nominal run until ``t_end``.

    ``wp_nominal`` is the ownship's active waypoint index per nominal step;
    ``speed_bounds(h)`` gives the envelope TAS limits; ``limits_one`` the
    ownship's limits (broadcast to every candidate).  Candidates of kind
    ``vs_control`` take their vertical speed from ``vs_control(i, t, states)``
    (states (K, 6) at step i) during the manoeuvre -- a closed-loop RA.

    Parameters
    ----------
    nominal : Trajectories
        The run without resolution (every aircraft, SI).
    routes : guidance.Routes
        The routes of the run.
    own : int
        The ownship's index.
    wp_nominal : numpy.ndarray
        int (T,): the ownship's active waypoint per nominal step.
    k_start : int
        The step the manoeuvres start at.
    cand : Candidates
        The candidates: kind, value (rad, m/s or m) and the time of the return (s).
    limits_one : pointmass.Limits
        The ownship's limits, one aircraft.
    speed_bounds : callable
        ``h`` (m) -> (TAS min, TAS max) (m/s).
    rejoin_ahead : float
        How far ahead on the nominal route the return rejoins it (s).
    t_end : float
        Last simulated time (s).
    vs_control : callable, optional
        ``(i, t, states (K, 6)) -> vertical speeds (K,)`` (m/s) that the candidates of kind ``ra``
        fly during the manoeuvre (a closed-loop TCAS II RA); None: every candidate flies its value.

    Returns
    -------
    Flight
        The candidates' states (T, K, 6) from ``k_start`` to ``t_end`` (NaN once a route is finished).
    """
    K = len(cand.kind)
    dt = float(nominal.t[1] - nominal.t[0])
    s0 = {f: np.full(K, getattr(nominal, f)[k_start, own]) for f in ("x", "y", "h", "trk", "tas", "vs")}
    state = pointmass.State(**s0)
    limits = pointmass.Limits(
        *(np.full(K, getattr(limits_one, f)) for f in ("max_bank", "max_accel", "max_climb", "max_descent"))
    )
    t_ret = np.asarray(cand.t_return, dtype=float)
    rj = _rejoin_routes(nominal, routes, own, wp_nominal, np.minimum(t_ret, nominal.t[-1]) + rejoin_ahead)
    wp = np.zeros(K, dtype=np.int64)
    alive = np.ones(K, dtype=bool)
    kind = np.asarray(cand.kind)
    val = np.asarray(cand.value, dtype=float)
    trk0, tas0, vs0 = s0["trk"], s0["tas"], s0["vs"]
    steps = int(round((t_end - nominal.t[k_start]) / dt))
    out = np.full((steps + 1, K, 6), np.nan)

    wind = nominal.wind

    def record(i):
        vx, vy, vz = state.velocity(wind)
        st = np.stack([state.x, state.y, state.h, vx, vy, vz], axis=-1)
        out[i] = np.where(alive[:, None], st, np.nan)

    record(0)
    for i in range(1, steps + 1):
        t = nominal.t[k_start] + i * dt
        back = t > t_ret
        wp_new, done = guidance.advance_waypoints(state, rj, wp, limits.max_bank, dt)
        wp = np.where(back, wp_new, wp)
        alive &= ~(done & back)
        if not alive.any():
            break
        trk_r, tas_r, vs_r = guidance.commands(state, rj, wp, wind)
        gs_cmd = np.where(kind == "gs", val, np.sqrt(np.maximum(tas0**2 - vs0**2, 0.0)))
        vs_hold = np.where(kind == "vs", val, np.where(kind == "alt", (val - state.h) / 10.0, vs0))
        if vs_control is not None:
            vx, vy, vz = state.velocity(wind)
            vs_hold = np.where(
                kind == "ra",
                vs_control(i - 1, t - dt, np.stack([state.x, state.y, state.h, vx, vy, vz], axis=-1)),
                vs_hold,
            )
        trk_m = np.where(kind == "track", val, trk0)
        tas_m = np.sqrt(gs_cmd**2 + vs_hold**2)
        trk_cmd = np.where(back, trk_r, trk_m)
        tas_cmd = np.where(back, tas_r, tas_m)
        vs_cmd = np.where(back, vs_r, vs_hold)
        state = pointmass.step(state, trk_cmd, tas_cmd, vs_cmd, limits, speed_bounds(state.h), dt, wind)
        record(i)
    t = nominal.t[k_start] + np.arange(steps + 1) * dt
    return Flight(t=t, states=out)


def wcs_of(flight: Flight, intruders: np.ndarray, alerter) -> np.ndarray:
    """WCS (T, K) of every candidate against the intruders' states (T, m, 6) at the same steps.

    The highest score over intruders per step; 0 where either aircraft is inactive.

    Parameters
    ----------
    flight : Flight
        The candidates' states (T, K, 6) (m, m/s; NaN: inactive).
    intruders : numpy.ndarray
        float (T, m, 6): the intruders' states at the same steps.
    alerter : models.air.wellclear.dwc.Alerter
        The DWC alerter.

    Returns
    -------
    numpy.ndarray
        int8 (T, K): the thesis' Well Clear Score (0-4) of each candidate at each step.
    """

    own = flight.states[:, :, None, :]  # (T, K, 1, 6)
    intr = intruders[:, None, :, :]  # (T, 1, m, 6)
    d = own - intr
    alive = np.isfinite(d).all(axis=-1)
    d = np.where(alive[..., None], d, 1e9)
    res = wellclear.evaluate(tuple(d[..., c] for c in range(3)), tuple(d[..., c] for c in range(3, 6)), alerter)
    w = np.where(alive, res.wcs, 0)
    return w.max(axis=-1).astype(np.int8)
