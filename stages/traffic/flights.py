"""flights: a flight-plan table (formats.flights) on an LCC plane over its waypoints, in SI, for
models.air.traffic.sim.PlannedTraffic; every type must be an OpenAP type."""

from __future__ import annotations

import numpy as np

from config.errors import UserError
from formats.flights import read_flights
from models import units as u
from models.air.flight import guidance, pointmass
from models.air.flight.aircraft import available_types, from_openap
from models.air.traffic.sim import PlannedFlights
from models.geo import Box, PlaneProjection


def planned(path, max_bank: float, max_accel: float, duration: float) -> PlannedFlights:
    """``max_bank`` (rad) and ``max_accel`` (m/s^2): the turn and speed-change limits of every flight;
    ``duration`` (s): the run's clock, within which every flight must start."""
    table = read_flights(path)
    known = available_types()
    for fid, t in zip(table.ids, table.types):
        if t not in known:
            raise UserError(f"scenario.flights: got {fid}: {t}; expected an OpenAP aircraft type in the type column")
    late = np.flatnonzero(table.t_start >= duration)
    if late.size:
        f = int(late[0])
        raise UserError(
            f"scenario.flights: flight {table.ids[f]} t_start_s: got {table.t_start[f]:g}; expected a start "
            f"within the run (scenario.duration_s = {duration:g} s)"
        )
    pad = 0.5  # deg around the waypoints: the projection box
    box = Box(
        lat_min=float(np.nanmin(table.lat)) - pad,
        lat_max=float(np.nanmax(table.lat)) + pad,
        lon_min=float(np.nanmin(table.lon)) - pad,
        lon_max=float(np.nanmax(table.lon)) + pad,
    )
    plane = PlaneProjection(box)
    x, y = np.full(table.lat.shape, np.nan), np.full(table.lat.shape, np.nan)
    for i, k in enumerate(table.count):
        x[i, :k], y[i, :k] = plane.forward(table.lat[i, :k], table.lon[i, :k])
    routes = guidance.Routes(x=x, y=y, h=table.alt_ft * u.FT, tas=table.tas_kt * u.KT, count=table.count)
    perf = {t: from_openap(t, max_bank=max_bank, max_accel=max_accel) for t in set(table.types)}
    for f, t in enumerate(table.types):  # airspeeds the type can fly, as for an air scenario's waypoints
        k = table.count[f]
        lo, hi = (np.asarray(v, float) for v in perf[t].speed_limits(np.maximum(table.alt_ft[f, :k], 0.0) * u.FT))
        tas = table.tas_kt[f, :k] * u.KT
        bad = np.flatnonzero((tas < 0.5 * lo) | (tas > 1.2 * hi))
        if bad.size:
            j = int(bad[0])
            raise UserError(
                f"scenario.flights: flight {table.ids[f]} waypoint {j + 1} tas_kt: got "
                f"{table.tas_kt[f, j]:g}; expected a true airspeed the {t} can fly at "
                f"{table.alt_ft[f, j]:g} ft ({0.5 * lo[j] / u.KT:.0f}-{1.2 * hi[j] / u.KT:.0f} kt: half "
                "the minimum to 1.2 x the maximum)"
            )
    pick = lambda f: np.array([getattr(perf[t], f) for t in table.types])  # noqa: E731
    limits = pointmass.Limits(
        max_bank=pick("max_bank"),
        max_accel=pick("max_accel"),
        max_climb=pick("max_climb"),
        max_descent=pick("max_descent"),
    )
    extent = (float(np.nanmin(x)), float(np.nanmax(x)), float(np.nanmin(y)), float(np.nanmax(y)))
    return PlannedFlights(
        ids=table.ids, types=table.types, t_start=table.t_start, routes=routes, limits=limits, extent=extent
    )
