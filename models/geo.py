"""Map projections.

Two planes are used:

* :class:`PlaneProjection` - the simulation plane.  Lambert Conformal Conic
  (pyproj/PROJ) over a lat/lon box (the thesis: Incheon FIR, lat 30-38.633333,
  lon 124-133.65), standard parallels at 1/6 and 5/6 of the latitude span.
  Waypoints are projected once; aircraft then move in x (east) / y (north), m.
* :class:`TangentPlane` - the local East-North tangent plane DAIDALUS uses
  when it reads lat/lon states (its ``ENUProjection``): an orthographic
  projection of a sphere of radius R = 1852 m * 60 * 180/pi (one arc-minute
  per nautical mile) onto the plane touching it at a reference point.  A
  velocity at a point is projected by flying 10 s along the great circle with
  that initial track and differencing the projected end points, as DAIDALUS
  does, so replayed ``.daa`` files see the states DAIDALUS saw.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pyproj import CRS, Transformer

SPHERE_RADIUS = 1852.0 * 60.0 * 180.0 / np.pi  # m
_VELOCITY_PROBE_S = 10.0


@dataclass(frozen=True)
class Box:
    lat_min: float
    lat_max: float
    lon_min: float
    lon_max: float


class PlaneProjection:
    """lat/lon (deg) <-> LCC plane (m), built once per scenario."""

    def __init__(self, box: Box):
        span = box.lat_max - box.lat_min
        crs = CRS.from_proj4(
            f"+proj=lcc +lat_1={box.lat_min + span / 6.0} +lat_2={box.lat_max - span / 6.0} "
            f"+lat_0={(box.lat_min + box.lat_max) / 2.0} +lon_0={(box.lon_min + box.lon_max) / 2.0} "
            "+ellps=WGS84 +units=m +no_defs"
        )
        self.box = box
        self._fwd = Transformer.from_crs(CRS.from_epsg(4326), crs, always_xy=True)
        self._inv = Transformer.from_crs(crs, CRS.from_epsg(4326), always_xy=True)

    def forward(self, lat, lon):
        x, y = self._fwd.transform(np.asarray(lon, float), np.asarray(lat, float))
        return np.asarray(x), np.asarray(y)

    def inverse(self, x, y):
        lon, lat = self._inv.transform(np.asarray(x, float), np.asarray(y, float))
        return np.asarray(lat), np.asarray(lon)


def _unit_vectors(lat, lon):
    """ECEF unit position vector, east and north unit vectors (rad inputs)."""
    cl, sl = np.cos(lat), np.sin(lat)
    co, so = np.cos(lon), np.sin(lon)
    up = np.stack([cl * co, cl * so, sl], axis=-1)
    east = np.stack([-so, co, np.zeros_like(so)], axis=-1)
    north = np.stack([-sl * co, -sl * so, cl], axis=-1)
    return up, east, north


def great_circle_destination(lat, lon, track, distance):
    """Point reached from (lat, lon) flying ``distance`` m along a great circle
    with initial ``track`` (all angles rad) on the sphere of SPHERE_RADIUS.

    Parameters
    ----------
    lat, lon : float or numpy.ndarray
        The start (rad).
    track : float or numpy.ndarray
        The initial track (rad, clockwise from north).
    distance : float or numpy.ndarray
        The distance flown (m).

    Returns
    -------
    tuple
        (lat, lon) reached (rad).
    """
    d = np.asarray(distance, float) / SPHERE_RADIUS
    lat2 = np.arcsin(np.sin(lat) * np.cos(d) + np.cos(lat) * np.sin(d) * np.cos(track))
    lon2 = lon + np.arctan2(np.sin(track) * np.sin(d) * np.cos(lat), np.cos(d) - np.sin(lat) * np.sin(lat2))
    return lat2, lon2


class TangentPlane:
    """Orthographic East-North plane tangent to the sphere at (lat0, lon0) deg."""

    def __init__(self, lat0_deg: float, lon0_deg: float):
        _, self._east, self._north = _unit_vectors(np.radians(lat0_deg), np.radians(lon0_deg))

    def forward(self, lat_deg, lon_deg):
        up, _, _ = _unit_vectors(np.radians(lat_deg), np.radians(lon_deg))
        return SPHERE_RADIUS * (up @ self._east), SPHERE_RADIUS * (up @ self._north)

    def velocity(self, lat_deg, lon_deg, track_rad, gs):
        """Projected horizontal velocity (m/s) of a ground track at a point."""
        lat, lon = np.radians(lat_deg), np.radians(lon_deg)
        lat2, lon2 = great_circle_destination(lat, lon, track_rad, np.asarray(gs) * _VELOCITY_PROBE_S)
        x1, y1 = self.forward(lat_deg, lon_deg)
        x2, y2 = self.forward(np.degrees(lat2), np.degrees(lon2))
        return (x2 - x1) / _VELOCITY_PROBE_S, (y2 - y1) / _VELOCITY_PROBE_S


def track_and_speed(vx, vy):
    """Track (rad, clockwise from north, [0, 2pi)) and ground speed of (east, north).

    Parameters
    ----------
    vx, vy : float or numpy.ndarray
        East and north velocity (m/s).

    Returns
    -------
    tuple
        The track (rad) and the ground speed (m/s).
    """
    return np.mod(np.arctan2(vx, vy), 2 * np.pi), np.hypot(vx, vy)


def bearing(x0, y0, x1, y1):
    """Plane bearing (rad, clockwise from north) from point 0 to point 1.

    Parameters
    ----------
    x0, y0, x1, y1 : float or numpy.ndarray
        East and north coordinates of the two points (m).

    Returns
    -------
    float or numpy.ndarray
        The bearing in [0, 2 pi) (rad).
    """
    return np.mod(np.arctan2(np.asarray(x1) - x0, np.asarray(y1) - y0), 2 * np.pi)
