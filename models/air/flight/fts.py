"""Fast-time simulation on one shared clock (thesis ch. 3.3, Fig. 25).

At every step every aircraft moves (guidance -> point-mass dynamics), then
the joint state is recorded for detection.  Aircraft start at their first
waypoint at t = 0, heading for the second; an aircraft that reaches its last
waypoint leaves the simulation (its later states are NaN).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from models.air.flight import guidance, pointmass
from models.air.flight.aircraft import Performance


@dataclass(frozen=True)
class Trajectories:
    """Recorded states, arrays of shape (T, n) in SI (NaN when inactive)."""

    t: np.ndarray  # (T,)
    ids: tuple[str, ...]
    x: np.ndarray
    y: np.ndarray
    h: np.ndarray
    trk: np.ndarray
    tas: np.ndarray
    vs: np.ndarray
    wp: np.ndarray = None  # (T, n) active waypoint index after each step
    wind: tuple = (0.0, 0.0)  # (east, north) m/s, constant; trk is then the heading

    @property
    def active(self):
        return np.isfinite(self.x)

    def velocity(self):
        """Ground velocity (vx east, vy north, vz): the air velocity (heading trk, TAS) plus the wind."""
        gs = np.sqrt(np.maximum(self.tas**2 - self.vs**2, 0.0))
        return gs * np.sin(self.trk) + self.wind[0], gs * np.cos(self.trk) + self.wind[1], self.vs

    def air_relative(self, states):
        """States (..., 6) with the wind taken out of the velocities: the air frame, where track and
        ground speed read as heading and airspeed (DAIDALUS' bands under wind)."""
        out = np.array(states, dtype=float, copy=True)
        out[..., 3] -= self.wind[0]
        out[..., 4] -= self.wind[1]
        return out

    def closest_approach(self, i, j):
        """(step, range m) of the smallest simulated horizontal separation of i and j."""
        d = np.hypot(self.x[:, i] - self.x[:, j], self.y[:, i] - self.y[:, j])
        if not np.isfinite(d).any():
            return None, np.nan
        k = int(np.nanargmin(d))
        return k, float(d[k])

    def stacked(self):
        """(T, n, 6) array of x, y, h, vx, vy, vz."""
        vx, vy, vz = self.velocity()
        return np.stack([self.x, self.y, self.h, vx, vy, vz], axis=-1)


def simulate(
    ids, routes: guidance.Routes, perf: list[Performance], dt: float, t_max: float, wind=(0.0, 0.0)
) -> Trajectories:
    """Fly every route from its first waypoint until all have finished or t_max, in a constant wind
    (east, north m/s) that drifts every aircraft; headings hold the course to the next waypoint.

    Parameters
    ----------
    ids : sequence of str
        The aircraft's names, in the order of ``routes`` and ``perf``.
    routes : guidance.Routes
        Each aircraft's waypoints (m, m/s).
    perf : list of Performance
        Each aircraft's envelope (SI): bank, acceleration, climb / descent and speed limits.
    dt : float
        Step of the shared clock (s).
    t_max : float
        Longest simulated time (s).
    wind : tuple of float
        (w_e, w_n), a constant wind (m/s).

    Returns
    -------
    Trajectories
        States (T, n) at t = 0, dt, ... until the last aircraft finished (or t_max): position (m),
        heading (rad), airspeed and vertical speed (m/s).
    """
    n = len(ids)
    idx = np.arange(n)
    limits = pointmass.Limits(
        max_bank=np.array([p.max_bank for p in perf]),
        max_accel=np.array([p.max_accel for p in perf]),
        max_climb=np.array([p.max_climb for p in perf]),
        max_descent=np.array([p.max_descent for p in perf]),
    )
    course0 = np.mod(np.arctan2(routes.x[idx, 1] - routes.x[idx, 0], routes.y[idx, 1] - routes.y[idx, 0]), 2 * np.pi)
    trk0 = pointmass.heading_for_course(course0, routes.tas[:, 0], np.zeros(n), wind)
    state = pointmass.State(
        x=routes.x[:, 0].copy(),
        y=routes.y[:, 0].copy(),
        h=routes.h[:, 0].copy(),
        trk=trk0,
        tas=routes.tas[:, 0].copy(),
        vs=np.zeros(n),
    )
    groups = [(_speed_table(p), np.array([q == p for q in perf])) for p in dict.fromkeys(perf)]
    wp = np.ones(n, dtype=np.int64)
    alive = np.ones(n, dtype=bool)
    steps = int(np.floor(t_max / dt + 1e-9))
    rec = {k: np.full((steps + 1, n), np.nan) for k in ("x", "y", "h", "trk", "tas", "vs")}
    wps = np.zeros((steps + 1, n), dtype=np.int64)

    def record(i):
        for k in rec:
            rec[k][i] = np.where(alive, getattr(state, k), np.nan)
        wps[i] = wp

    record(0)
    last = 0
    for i in range(1, steps + 1):
        wp, done = guidance.advance_waypoints(state, routes, wp, limits.max_bank, dt)
        alive &= ~done
        if not alive.any():
            break
        trk_cmd, tas_cmd, vs_cmd = guidance.commands(state, routes, wp, wind)
        bounds = _speed_bounds(groups, state.h)
        state = pointmass.step(state, trk_cmd, tas_cmd, vs_cmd, limits, bounds, dt, wind)
        record(i)
        last = i
    t = np.arange(last + 1) * dt
    return Trajectories(
        t=t,
        ids=tuple(ids),
        wp=wps[: last + 1],
        wind=(float(wind[0]), float(wind[1])),
        **{k: v[: last + 1] for k, v in rec.items()},
    )


def envelope(perf: Performance):
    """The speed envelope of one aircraft type as a function of altitude.

    Parameters
    ----------
    perf : Performance
        The type's envelope (OpenAP's CAS / Mach limits converted to TAS, SI).

    Returns
    -------
    callable
        ``h`` (array of altitudes, m) -> (TAS min, TAS max) arrays (m/s).
    """
    table = _speed_table(perf)
    return lambda h: _speed_bounds([(table, np.ones(len(h), dtype=bool))], h)


_TABLE_H = np.arange(-1000.0, 20000.0, 10.0)  # m


def _speed_table(perf: Performance):
    """Envelope speed limits tabulated every 10 m of altitude (interpolated per step)."""
    lo, hi = perf.speed_limits(_TABLE_H)
    return np.asarray(lo, float), np.asarray(hi, float)


def _speed_bounds(groups, h):
    """Envelope speed limits per aircraft, one interpolation per distinct aircraft type."""
    lo = np.empty(len(h))
    hi = np.empty(len(h))
    for (tab_lo, tab_hi), mask in groups:
        lo[mask] = np.interp(h[mask], _TABLE_H, tab_lo)
        hi[mask] = np.interp(h[mask], _TABLE_H, tab_hi)
    return lo, hi
