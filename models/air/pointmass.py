"""Point-mass aircraft dynamics, vectorised over aircraft (thesis ch. 3.3).

Lateral and longitudinal motion are decoupled and linked through bank and
flight-path angle.  One step of length dt:

* turn:  psi_dot = g tan(phi) / V, |phi| <= phi_max, so the track moves
  toward the commanded track by at most g tan(phi_max) / V * dt;
* speed: V moves toward the commanded TAS by at most a_max * dt and stays
  inside the envelope [V_min(h), V_max(h)];
* vertical: the commanded vertical speed is clipped to
  [-max_descent, max_climb]; gamma = asin(vs / V);
* position: x += V cos(gamma) sin(psi) dt (east), y += V cos(gamma) cos(psi) dt
  (north), h += vs dt, using the updated track, speed and vertical speed.

No wind: ground speed equals the horizontal true airspeed.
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

    def velocity(self):
        """(vx east, vy north, vz) in m/s."""
        gs = np.sqrt(np.maximum(self.tas**2 - self.vs**2, 0.0))
        return gs * np.sin(self.trk), gs * np.cos(self.trk), self.vs


@dataclass(frozen=True)
class Limits:
    """Per-aircraft limits as (n,) arrays (SI)."""

    max_bank: np.ndarray
    max_accel: np.ndarray
    max_climb: np.ndarray
    max_descent: np.ndarray


def wrap_pi(a):
    """Angle difference folded into (-pi, pi]."""
    return np.pi - np.mod(np.pi - a, 2.0 * np.pi)


def max_turn_rate(tas, max_bank):
    """Bank-limited turn rate g tan(phi_max) / V (rad/s)."""
    return G0 * np.tan(max_bank) / np.maximum(tas, 1.0)


def step(state: State, trk_cmd, tas_cmd, vs_cmd, limits: Limits, speed_bounds, dt: float) -> State:
    """Advance every aircraft by dt toward its commands within its limits."""
    rate = max_turn_rate(state.tas, limits.max_bank)
    dpsi = np.clip(wrap_pi(trk_cmd - state.trk), -rate * dt, rate * dt)
    trk = np.mod(state.trk + dpsi, 2.0 * np.pi)
    vmin, vmax = speed_bounds
    target = np.clip(tas_cmd, vmin, vmax)
    dv = np.clip(target - state.tas, -limits.max_accel * dt, limits.max_accel * dt)
    tas = state.tas + dv
    vs = np.clip(vs_cmd, -limits.max_descent, limits.max_climb)
    vs = np.clip(vs, -tas, tas)
    gs = np.sqrt(np.maximum(tas**2 - vs**2, 0.0))
    return replace(
        state,
        x=state.x + gs * np.sin(trk) * dt,
        y=state.y + gs * np.cos(trk) * dt,
        h=state.h + vs * dt,
        trk=trk,
        tas=tas,
        vs=vs,
    )
