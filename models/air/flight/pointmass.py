"""Point-mass aircraft dynamics, vectorised over aircraft (thesis ch. 3.3).

Lateral and longitudinal motion are decoupled and linked through bank and
flight-path angle.  One step of length dt:

* turn:  psi_dot = g tan(phi) / V, |phi| <= phi_max, so the track moves
  toward the commanded track by at most g tan(phi_max) / V * dt, and by at most
  ``max_turn_rate`` * dt where the aircraft has a turn-rate limit (a UAS flying rate turns);
* speed: V moves toward the commanded TAS by at most a_max * dt and stays
  inside the envelope [V_min(h), V_max(h)];
* vertical: the commanded vertical speed is clipped to
  [-max_descent, max_climb] and, where the aircraft has a vertical acceleration ``max_vs_accel``,
  reached at that rate (vs moves by at most max_vs_accel * dt); without one it is flown at once;
  gamma = asin(vs / V);
* position: x += (V cos(gamma) sin(psi) + w_e) dt (east), y += (V cos(gamma)
  cos(psi) + w_n) dt (north), h += vs dt, using the updated heading, speed and
  vertical speed; (w_e, w_n) is a constant wind, the same for every aircraft.

``trk`` is the heading psi (air-relative): with no wind it is the ground track
and the ground speed equals the horizontal true airspeed.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from models.units import G0


@dataclass(frozen=True)
class State:
    """Aircraft states, each an (n,) array in SI; track in rad from north."""

    x: np.ndarray
    y: np.ndarray
    h: np.ndarray
    trk: np.ndarray
    tas: np.ndarray
    vs: np.ndarray

    def velocity(self, wind=(0.0, 0.0)):
        """Ground velocity (vx east, vy north, vz) in m/s: the air velocity plus the wind."""
        gs = np.sqrt(np.maximum(self.tas**2 - self.vs**2, 0.0))
        return gs * np.sin(self.trk) + wind[0], gs * np.cos(self.trk) + wind[1], self.vs


@dataclass(frozen=True)
class Limits:
    """Per-aircraft limits as (n,) arrays (SI): bank (rad), longitudinal acceleration (m/s^2), climb and
    descent rates (m/s); optionally a turn-rate limit (rad/s) and a vertical acceleration (m/s^2), None
    where the aircraft has none (the bank alone limits its turns; its vertical speed changes at once)."""

    max_bank: np.ndarray
    max_accel: np.ndarray
    max_climb: np.ndarray
    max_descent: np.ndarray
    max_turn_rate: np.ndarray | None = None
    max_vs_accel: np.ndarray | None = None


def wrap_pi(a):
    """Angle difference folded into (-pi, pi].

    Parameters
    ----------
    a : float or numpy.ndarray
        Angle differences (rad).

    Returns
    -------
    float or numpy.ndarray
        ``a`` plus a multiple of 2 pi, in (-pi, pi] (rad).
    """
    return np.pi - np.mod(np.pi - a, 2.0 * np.pi)


def max_turn_rate(tas, max_bank):
    """Bank-limited turn rate g tan(phi_max) / V (rad/s).

    Parameters
    ----------
    tas : float or numpy.ndarray
        True airspeed V (m/s); below 1 m/s it counts as 1 m/s.
    max_bank : float or numpy.ndarray
        Bank limit phi_max (rad).

    Returns
    -------
    float or numpy.ndarray
        The largest turn rate of a coordinated turn at that bank and speed (rad/s).
    """
    return G0 * np.tan(max_bank) / np.maximum(tas, 1.0)


def heading_for_course(course, tas, vs, wind):
    """Heading that makes good ``course`` in a wind (wind triangle, rad):
    psi = chi - asin((w_e cos chi - w_n sin chi) / V_h), V_h the horizontal airspeed; a crosswind
    stronger than V_h is met with a 90 deg crab.

    Parameters
    ----------
    course : float or numpy.ndarray
        The course chi to make good (rad from north).
    tas, vs : float or numpy.ndarray
        True airspeed and vertical speed (m/s): the horizontal airspeed V_h is their difference in
        quadrature.
    wind : tuple of float
        (w_e, w_n), the wind towards east and north (m/s).

    Returns
    -------
    float or numpy.ndarray
        The heading psi (rad from north, in [0, 2 pi)); ``course`` itself without wind.
    """
    if wind[0] == 0.0 and wind[1] == 0.0:
        return course
    vh = np.sqrt(np.maximum(tas**2 - vs**2, 1.0))
    cross = (wind[0] * np.cos(course) - wind[1] * np.sin(course)) / vh
    return np.mod(course - np.arcsin(np.clip(cross, -1.0, 1.0)), 2.0 * np.pi)


def step(state: State, trk_cmd, tas_cmd, vs_cmd, limits: Limits, speed_bounds, dt: float, wind=(0.0, 0.0)) -> State:
    """Advance every aircraft by dt toward its commands (heading, TAS, vertical speed) within its limits.

    Parameters
    ----------
    state : State
        Every aircraft's state (n,) arrays, SI.
    trk_cmd, tas_cmd, vs_cmd : numpy.ndarray
        Commanded heading (rad), true airspeed (m/s) and vertical speed (m/s) per aircraft.
    limits : Limits
        Bank, acceleration, climb and descent limits, and the optional turn-rate limit and vertical
        acceleration (the module docstring's equations).
    speed_bounds : tuple of numpy.ndarray
        (V_min, V_max) per aircraft (m/s): the commanded airspeed is clipped into it.
    dt : float
        Step (s).
    wind : tuple of float
        (w_e, w_n), a constant wind (m/s) added to every ground velocity.

    Returns
    -------
    State
        The states after dt: heading, airspeed and vertical speed moved towards the commands, the
        position advanced with the new velocity plus the wind.
    """
    rate = max_turn_rate(state.tas, limits.max_bank)
    if limits.max_turn_rate is not None:
        rate = np.minimum(rate, limits.max_turn_rate)
    dpsi = np.clip(wrap_pi(trk_cmd - state.trk), -rate * dt, rate * dt)
    trk = np.mod(state.trk + dpsi, 2.0 * np.pi)
    vmin, vmax = speed_bounds
    target = np.clip(tas_cmd, vmin, vmax)
    dv = np.clip(target - state.tas, -limits.max_accel * dt, limits.max_accel * dt)
    tas = state.tas + dv
    vs = np.clip(vs_cmd, -limits.max_descent, limits.max_climb)
    if limits.max_vs_accel is not None:
        vs = state.vs + np.clip(vs - state.vs, -limits.max_vs_accel * dt, limits.max_vs_accel * dt)
    vs = np.clip(vs, -tas, tas)
    gs = np.sqrt(np.maximum(tas**2 - vs**2, 0.0))
    return replace(
        state,
        x=state.x + (gs * np.sin(trk) + wind[0]) * dt,
        y=state.y + (gs * np.cos(trk) + wind[1]) * dt,
        h=state.h + vs * dt,
        trk=trk,
        tas=tas,
        vs=vs,
    )
