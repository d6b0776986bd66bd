"""Each encounter flown twice: unmitigated, and with the ownship's DAA and a pilot model.

Unmitigated: both aircraft fly their tracks.  Mitigated: the ownship evaluates DO-365 DWC
alerting against the intruder every second (``models.air.wellclear``); ``delay`` seconds after
the first alert at ``level`` or above, the pilot starts to fly the resolution the resolver
proposes (``models.air.resolvers``: for the DAIDALUS bands, the preferred-direction track
resolution) and keeps following the resolution proposed each second while alerted; once the
alert has been below ``level`` for ``clear_s`` the ownship turns back to its track's heading and
flies its track's speed and vertical rate again.  The intruder does not respond.  Flights use
the point-mass dynamics of ``models.air.pointmass`` inside the track limits.

Outcomes per encounter: NMAC (horizontal < ``nmac_h`` and vertical < ``nmac_v`` at some step),
loss of well clear (the corrective volume violated at some step), the first alert time and
whether it came before the loss, for both flights.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from models.air import pointmass, wellclear
from models.air.encounter_pairing import Encounters
from models.air.encounter_tracks import TrackLimits, Tracks


@dataclass(frozen=True)
class PilotModel:
    delay: float  # s from the first alert at `level` to the start of the manoeuvre
    level: int  # alert level that calls for the manoeuvre (2: corrective)
    clear_s: float  # s below `level` before the return to the track
    dimension: str  # the band dimension flown: "hdir" (track)


@dataclass(frozen=True)
class Outcome:
    """Per encounter (n,)."""

    nmac: np.ndarray  # bool
    lowc: np.ndarray  # bool
    t_alert: np.ndarray  # s, first step at the pilot's level (NaN: none)
    t_lowc: np.ndarray  # s, first step in loss of well clear (NaN: none)
    min_h: np.ndarray  # m, smallest horizontal separation
    min_v_at_min_h: np.ndarray  # m, vertical separation there


def _states(tr: Tracks, k) -> np.ndarray:
    gs = np.sqrt(np.maximum(tr.tas[k] ** 2 - tr.vs[k] ** 2, 0.0))
    return np.stack([tr.x[k], tr.y[k], tr.h[k], gs * np.sin(tr.trk[k]), gs * np.cos(tr.trk[k]), tr.vs[k]], axis=-1)


def outcome(own: np.ndarray, intr: np.ndarray, t: np.ndarray, alerter: wellclear.Alerter, level: int,
            nmac_h: float, nmac_v: float) -> Outcome:
    """Outcomes of flights given as states (T, n, 6)."""
    T, n = own.shape[:2]
    s = tuple((own[..., k] - intr[..., k]).ravel() for k in range(3))
    v = tuple((own[..., k] - intr[..., k]).ravel() for k in range(3, 6))
    res = wellclear.evaluate(s, v, alerter)
    alert = (res.alert_level.reshape(T, n) >= level)
    lowc = res.wcv_violation.reshape(T, n)
    dh = np.hypot(own[..., 0] - intr[..., 0], own[..., 1] - intr[..., 1])
    dv = np.abs(own[..., 2] - intr[..., 2])
    nmac = ((dh < nmac_h) & (dv < nmac_v)).any(axis=0)
    k_min = np.argmin(dh, axis=0)
    first = lambda m: np.where(m.any(axis=0), t[np.argmax(m, axis=0)], np.nan)  # noqa: E731
    return Outcome(nmac=nmac, lowc=lowc.any(axis=0), t_alert=first(alert), t_lowc=first(lowc),
                   min_h=dh[k_min, np.arange(n)], min_v_at_min_h=dv[k_min, np.arange(n)])


def unmitigated(enc: Encounters) -> tuple[np.ndarray, np.ndarray]:
    """Both aircraft on their tracks: states (T, n, 6) of the ownship and the intruder."""
    k = np.arange(len(enc.own.t))
    return _states(enc.own, k), _states(enc.intruder, k)


def mitigated(enc: Encounters, resolver, pilot: PilotModel, limits: TrackLimits,
              alerter: wellclear.Alerter) -> np.ndarray:
    """The ownship's states (T, n, 6) flown with the DAA and the pilot model (the intruder's are those
    of :func:`unmitigated`).  ``resolver``: a ``models.air.resolvers.BandsResolver`` (its bands)."""
    from models.air import bands

    solver = bands.BandsSolver(resolver.bands)
    own, intr = unmitigated(enc)
    T, n = own.shape[:2]
    out = own.copy()
    tr = enc.own
    lim = pointmass.Limits(*(np.full(1, x) for x in (limits.max_bank, limits.max_accel, limits.max_climb,
                                                     limits.max_descent)))
    bounds = (np.full(1, limits.v_min), np.full(1, limits.v_max))
    for e in range(n):
        res = wellclear.evaluate(tuple(own[:, e, k] - intr[:, e, k] for k in range(3)),
                                 tuple(own[:, e, k] - intr[:, e, k] for k in range(3, 6)), alerter)
        alerted = np.flatnonzero(res.alert_level >= pilot.level)
        if not alerted.size:
            continue
        k0 = int(alerted[0] + round(pilot.delay))
        if k0 >= T - 1:
            continue
        s = pointmass.State(*(np.array([getattr(tr, f)[k0, e]]) for f in ("x", "y", "h", "trk", "tas", "vs")))
        target, quiet, returning = float(s.trk[0]), 0.0, False
        for k in range(k0, T - 1):
            vx, vy, vz = s.velocity()
            st = np.array([s.x[0], s.y[0], s.h[0], vx[0], vy[0], vz[0]])
            lvl = wellclear.evaluate(tuple(np.array([st[i] - intr[k, e, i]]) for i in range(3)),
                                     tuple(np.array([st[i] - intr[k, e, i]]) for i in range(3, 6)),
                                     alerter).alert_level[0]
            if lvl >= pilot.level:
                quiet, returning = 0.0, False
                b = solver.compute(st, intr[k, e][None, :], [alerter], dims=(pilot.dimension,))[pilot.dimension]
                pick = b.resolution_up if b.preferred_up else b.resolution_low
                if np.isfinite(pick):
                    target = float(pick)
            else:
                quiet += 1.0
                returning = returning or quiet >= pilot.clear_s
            if returning:
                cmd = (tr.trk[k + 1, e], tr.tas[k + 1, e], tr.vs[k + 1, e])
            else:
                cmd = (target, s.tas[0], s.vs[0])  # a track resolution: speed and vertical rate held
            s = pointmass.step(s, np.array([cmd[0]]), np.array([cmd[1]]), np.array([cmd[2]]), lim, bounds, 1.0)
            vx, vy, vz = s.velocity()
            out[k + 1, e] = [s.x[0], s.y[0], s.h[0], vx[0], vy[0], vz[0]]
    return out
