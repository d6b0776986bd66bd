"""simulate: fast-time simulation of every aircraft of an air scenario.

Waypoints are projected once onto the scenario's LCC plane; all aircraft
then advance on one clock (models.fts).  Returns the trajectories in SI plus
their lat/lon for maps and tables.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from models.air import aircraft, fts, guidance, pointmass
from models import geo
from models import units as u
from config import air, experiment



@dataclass(frozen=True)
class Simulation:
    traj: fts.Trajectories
    lat: np.ndarray  # (T, n) deg
    lon: np.ndarray  # (T, n) deg
    ownship: int  # index of the ownship (first aircraft when none is marked)


def routes_of(sc: air.ScenarioConf, plane: geo.PlaneProjection) -> guidance.Routes:
    n = len(sc.aircraft)
    w = max(len(a.waypoints) for a in sc.aircraft)
    arr = {k: np.full((n, w), np.nan) for k in ("x", "y", "h", "tas")}
    for i, ac in enumerate(sc.aircraft):
        lat = np.array([p.lat_deg for p in ac.waypoints])
        lon = np.array([p.lon_deg for p in ac.waypoints])
        x, y = plane.forward(lat, lon)
        k = len(ac.waypoints)
        arr["x"][i, :k], arr["y"][i, :k] = x, y
        arr["h"][i, :k] = [p.alt_ft * u.FT for p in ac.waypoints]
        arr["tas"][i, :k] = [p.tas_kt * u.KT for p in ac.waypoints]
    count = np.array([len(a.waypoints) for a in sc.aircraft])
    return guidance.Routes(count=count, **arr)


def plane_of(sc: air.ScenarioConf) -> geo.PlaneProjection:
    return geo.PlaneProjection(air.box_of(sc))


def run(sc: air.ScenarioConf, vehicle: air.VehicleConf) -> Simulation:
    plane = plane_of(sc)
    routes = routes_of(sc, plane)
    perf = air.performance_of(vehicle)
    t_max = sc.duration_s if sc.duration_s is not None else sc.max_duration_s
    ids = [a.id for a in sc.aircraft]
    traj = fts.simulate(ids, routes, [perf] * len(ids), sc.dt_s, t_max)
    lat, lon = plane.inverse(traj.x, traj.y)
    owners = [i for i, a in enumerate(sc.aircraft) if a.role == air.Role.ownship]
    return Simulation(traj=traj, lat=lat, lon=lon, ownship=owners[0] if owners else 0)
