"""An air scenario in SI: every aircraft's route and the simulation clock.

Built once from the scenario config (``config.air.models.plan_of``); the stages fly it.
Positions stay geodetic (degrees, as pyproj takes them); altitudes in m, speeds in m/s.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from models.geo import Box


@dataclass(frozen=True)
class FlightPlans:
    ids: tuple  # aircraft ids, in scenario order
    ownship: int  # index of the ownship (the first aircraft when none is marked)
    lat_deg: np.ndarray  # (n, w) waypoint latitudes, NaN-padded to the longest route
    lon_deg: np.ndarray  # (n, w)
    alt: np.ndarray  # (n, w) m
    tas: np.ndarray  # (n, w) m/s
    count: np.ndarray  # (n,) waypoints per route
    box: Box  # projection box (LCC plane)
    dt: float  # s, simulation step
    t_max: float  # s, simulated time limit
    wind: tuple  # (east, north) m/s, constant over the scenario
    open_ended: bool = False  # t_max is a safety limit (fly until every route ends), not a fixed duration
