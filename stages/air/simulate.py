"""simulate: fast-time simulation of every aircraft of an air scenario.

Waypoints are projected once onto the scenario's LCC plane; all aircraft
then advance on one clock (models.air.flight.fts).  Returns the trajectories in SI plus
their lat/lon for maps and tables.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from config.errors import InputError
from models import geo
from models.air.flight import aircraft, fts, guidance
from models.air.flight.plan import FlightPlans


@dataclass(frozen=True)
class Simulation:
    traj: fts.Trajectories
    lat: np.ndarray  # (T, n) deg
    lon: np.ndarray  # (T, n) deg
    ownship: int  # index of the ownship (first aircraft when none is marked)


def routes_of(plan: FlightPlans, plane: geo.PlaneProjection) -> guidance.Routes:
    """The routes on the scenario's plane (x, y m; h m; TAS m/s), NaN-padded."""
    x, y = np.full(plan.lat_deg.shape, np.nan), np.full(plan.lat_deg.shape, np.nan)
    for i, k in enumerate(plan.count):
        x[i, :k], y[i, :k] = plane.forward(plan.lat_deg[i, :k], plan.lon_deg[i, :k])
    return guidance.Routes(count=np.asarray(plan.count), x=x, y=y, h=np.array(plan.alt), tas=np.array(plan.tas))


def require_routes_flown(traj: fts.Trajectories, plan: FlightPlans) -> None:
    """An open-ended run (no ``scenario.duration_s``) that reached its time limit with aircraft still
    short of their last waypoint is an error, not a verdict: the encounter may lie beyond the limit."""
    steps = int(np.floor(plan.t_max / plan.dt + 1e-9))
    flying = np.isfinite(traj.x[-1]) if len(traj.t) == steps + 1 else np.zeros(len(plan.ids), bool)
    if flying.any():
        names = ", ".join(np.asarray(plan.ids)[flying][:4])
        raise InputError(
            f"scenario.max_duration_s: got {plan.t_max:g}; {names} still short of the last waypoint "
            "then; expected a limit every route ends within (or scenario.duration_s for a fixed run)"
        )


def plane_of(plan: FlightPlans) -> geo.PlaneProjection:
    return geo.PlaneProjection(plan.box)


def run(plan: FlightPlans, perf: aircraft.Performance) -> Simulation:
    plane = plane_of(plan)
    routes = routes_of(plan, plane)
    ids = list(plan.ids)
    traj = fts.simulate(ids, routes, [perf] * len(ids), plan.dt, plan.t_max, plan.wind)
    if plan.open_ended:
        require_routes_flown(traj, plan)
    lat, lon = plane.inverse(traj.x, traj.y)
    return Simulation(traj=traj, lat=lat, lon=lon, ownship=plan.ownship)
