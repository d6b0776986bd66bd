"""Waypoint-following guidance with fly-by turns, vectorised over aircraft.

Each aircraft flies its route toward the active waypoint k:

* commanded track: the plane bearing to waypoint k;
* commanded TAS: the TAS listed at waypoint k;
* commanded vertical speed: (h_k - h) / t_go with t_go = d_k / V, i.e. a
  steady path that reaches the waypoint altitude at the waypoint (clipped to
  the climb/descent limits by the dynamics).

Fly-by switching: the active waypoint advances when the remaining distance
falls below the turn anticipation distance d = R tan(|dchi|/2), with turn
radius R = V^2 / (g tan phi_max) and dchi the course change at the
waypoint, or below one step's travel (V dt), or once the waypoint lies behind
the aircraft along the leg.  Reaching the last waypoint ends the flight.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from models.air.flight.pointmass import State, heading_for_course, wrap_pi
from models.units import G0


@dataclass(frozen=True)
class Routes:
    """Padded waypoint arrays (n, w) in SI plane coordinates."""

    x: np.ndarray
    y: np.ndarray
    h: np.ndarray
    tas: np.ndarray
    count: np.ndarray  # (n,) number of waypoints per aircraft

    def leg_course(self, k):
        """Course (rad) of the leg ending at waypoint k (k >= 1) for every aircraft."""
        n = np.arange(len(self.count))
        km = np.maximum(k - 1, 0)
        return np.arctan2(self.x[n, k] - self.x[n, km], self.y[n, k] - self.y[n, km])


def advance_waypoints(state: State, routes: Routes, active_wp, max_bank, dt):
    """The active waypoint after fly-by switching, and whether each aircraft has finished its route.

    A waypoint is passed when the aircraft is within the turn anticipation distance of it (the
    fly-by turn radius V^2 / (g tan(phi_max)) times tan(turn / 2)), within one step's travel, or
    behind it along the leg; at most two switches per step, for short legs.

    Parameters
    ----------
    state : State
        Every aircraft's state (n,) arrays, SI.
    routes : Routes
        The routes' waypoints (x, y in m, the ENU frame of the plan).
    active_wp : numpy.ndarray
        int (n,): each aircraft's active waypoint index.
    max_bank : numpy.ndarray
        Bank limit per aircraft (rad), for the turn radius.
    dt : float
        Step (s).

    Returns
    -------
    tuple of numpy.ndarray
        The new active waypoint indices (n,) and a done flag (n,): the last waypoint reached.
    """
    n = np.arange(len(routes.count))
    k = active_wp.copy()
    for _ in range(2):  # at most two switches per step on short legs
        last = k >= routes.count - 1
        dx = routes.x[n, k] - state.x
        dy = routes.y[n, k] - state.y
        dist = np.hypot(dx, dy)
        course = routes.leg_course(k)
        behind = (dx * np.sin(course) + dy * np.cos(course)) < 0
        knext = np.minimum(k + 1, routes.count - 1)
        next_course = np.arctan2(routes.x[n, knext] - routes.x[n, k], routes.y[n, knext] - routes.y[n, k])
        turn = np.abs(wrap_pi(next_course - course))
        radius = state.tas**2 / (G0 * np.tan(max_bank))
        anticipation = np.where(last, 0.0, radius * np.tan(np.minimum(turn, 0.99 * np.pi) / 2.0))
        reached = (dist <= np.maximum(anticipation, state.tas * dt)) | behind
        k = np.where(reached & ~last, k + 1, k)
        done = reached & last
    return k, done


def commands(state: State, routes: Routes, active_wp, wind=(0.0, 0.0)):
    """Commanded heading (rad), TAS (m/s) and vertical speed (m/s) per aircraft.

    The course to the active waypoint is made good in the wind (heading from the
    wind triangle); the time to go uses the TAS plus the wind along that course.

    Parameters
    ----------
    state : State
        Every aircraft's state (n,) arrays, SI.
    routes : Routes
        The routes' waypoints: position (m), altitude (m) and the TAS (m/s) to fly towards each.
    active_wp : numpy.ndarray
        int (n,): each aircraft's active waypoint index.
    wind : tuple of float
        (w_e, w_n), the wind (m/s).

    Returns
    -------
    tuple of numpy.ndarray
        The heading (rad from north), the waypoint's TAS (m/s) and the vertical speed that reaches
        the waypoint's altitude in the time to go (m/s), each (n,).
    """
    n = np.arange(len(routes.count))
    dx = routes.x[n, active_wp] - state.x
    dy = routes.y[n, active_wp] - state.y
    course = np.mod(np.arctan2(dx, dy), 2.0 * np.pi)
    hdg_cmd = heading_for_course(course, state.tas, state.vs, wind)
    tail = wind[0] * np.sin(course) + wind[1] * np.cos(course)  # the wind's component along the course
    t_go = np.hypot(dx, dy) / np.maximum(state.tas + tail, 1.0)
    vs_cmd = (routes.h[n, active_wp] - state.h) / np.maximum(t_go, 1.0)
    return hdg_cmd, routes.tas[n, active_wp], vs_cmd
