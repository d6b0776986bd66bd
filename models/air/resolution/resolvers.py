"""Resolvers: what proposes the resolution manoeuvres of an air encounter.

A :class:`Resolver` receives the encounter at its first alert (:class:`Encounter`: the nominal
flights, every aircraft's WCS per step, the alert step) and returns a :class:`Proposal`: the
step the resolutions are taken from and the candidate :class:`Manoeuvre` s, each a kind of
``models.air.resolution.flight.KINDS`` with its direction and start value in SI.  A manoeuvre that is
flown open-loop (a track, ground speed, vertical speed or altitude) is then stepped while its
flight still conflicts; one flown closed-loop (``kind == "ra"``) follows the resolver's
``controller`` every step, as issued.  The stages call only this protocol; the DAIDALUS bands
(:class:`BandsResolver`) and TCAS II (:class:`TCASResolver`) are its implementations.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Protocol

import numpy as np

from models.air.bands import solver as bands
from models.air.tcas import logic as tcas

# name -> (band dimension, manoeuvre kind, direction) of the DAIDALUS band resolutions
BAND_RESOLUTIONS = {
    "track_right": ("hdir", "track", 1),
    "track_left": ("hdir", "track", -1),
    "vs_up": ("vs", "vs", 1),
    "vs_down": ("vs", "vs", -1),
    "gs_down": ("hs", "gs", -1),
    "gs_up": ("hs", "gs", 1),
    "alt_up": ("alt", "alt", 1),
    "alt_down": ("alt", "alt", -1),
}


@dataclass(frozen=True)
class Encounter:
    """An air encounter as a resolver sees it, SI units throughout.

    Attributes
    ----------
    t : numpy.ndarray, shape (T,)
        Time of each step, s.
    states : numpy.ndarray, shape (T, n, 6)
        Ground-relative state of every aircraft per step: x, y (m, east / north of the projection
        origin), h (m), vx, vy, vz (m/s).  NaN where an aircraft is not flying.
    air_states : numpy.ndarray, shape (T, n, 6)
        The same relative to the air mass (the velocity is heading / airspeed under wind).
    ownship : int
        Index of the ownship in the aircraft axis.
    wcs : numpy.ndarray, shape (T, n)
        Well-clear state (alert level, 0 = none) of every aircraft per step.
    k_alert : int
        First step at which the ownship's WCS is above 0.
    t_cpa : float
        Time of the nominal closest approach to the worst intruder, s.
    alerter : models.air.wellclear.dwc.Alerter
        The detector's alert levels and their thresholds.
    """

    t: np.ndarray  # (T,) s
    states: np.ndarray  # (T, n, 6) ground-relative x, y, h, vx, vy, vz
    air_states: np.ndarray  # (T, n, 6) the same relative to the air (heading / airspeed under wind)
    ownship: int
    wcs: np.ndarray  # (T, n) well-clear state per step and aircraft
    k_alert: int  # first step with the ownship's WCS > 0
    t_cpa: float  # s, the nominal closest approach to the worst intruder
    alerter: object  # models.air.wellclear.dwc.Alerter of the detector


@dataclass(frozen=True)
class Manoeuvre:
    """One candidate resolution.

    Attributes
    ----------
    name : str
        Its rank key in ``conf/cost`` (``track_right``, ``vs_up``, ``tcas_ra``, ...).
    kind : str
        One of ``models.air.resolution.flight.KINDS``: ``track``, ``gs``, ``vs``, ``alt`` (flown open-loop,
        stepped while the flight still conflicts) or ``ra`` (flown closed-loop by the resolver's
        controller).
    direction : int
        +1 or -1: the side to which stepping pushes the value further.
    value : float
        Start value in SI: track in rad (clockwise from north), ground speed in m/s, vertical
        speed in m/s, altitude in m.
    """

    name: str  # the rank key of conf/cost (track_right, vs_up, tcas_ra, ...)
    kind: str  # one of models.air.resolution.flight.KINDS
    direction: int  # +1 / -1: the side the stepping pushes it further
    value: float  # start value, SI (track rad, gs m/s, vs m/s, alt m)

    @property
    def closed_loop(self) -> bool:
        """Flown by the resolver's controller every step (as issued), not stepped."""
        return self.kind == "ra"


@dataclass(frozen=True)
class Proposal:
    """What a resolver proposes for an encounter.

    Attributes
    ----------
    step : int or None
        Index of the step the resolutions are taken from, in ``[0, T - 2]``; None when there is none.
    manoeuvres : tuple of Manoeuvre
        The candidates (empty when there is none).
    reason : str
        Why there is none (shown in the run's tables).

    Notes
    -----
    The resolve stage checks a plug-in's proposal (``stages.air.resolve.checked_proposal``): a step
    outside the encounter, an unknown kind, a direction other than ±1 or a non-finite value is one
    line naming the resolver and the value.
    """

    step: int | None  # index of the step the resolutions are taken from (None: none)
    manoeuvres: tuple = ()
    reason: str = ""  # why there is none


class Resolver(Protocol):
    """Proposes resolutions for an encounter; a closed-loop one also steers them."""

    name: str

    def propose(self, enc: Encounter) -> Proposal:
        """The resolutions at the first step of the encounter that has any.

        Parameters
        ----------
        enc : Encounter
            The nominal flights from their start, with every aircraft's WCS and the first alert.

        Returns
        -------
        Proposal
            The step and the candidate manoeuvres, or ``Proposal(step=None, reason=...)``.
        """

    def controller(self, intruders: np.ndarray, t0: float, dt: float, n: int) -> Callable | None:
        """The vertical-speed control of closed-loop candidates.

        Parameters
        ----------
        intruders : numpy.ndarray, shape (T', m, 6)
            The intruders' states (as in :class:`Encounter`) from the manoeuvre's start on.
        t0 : float
            Time the candidates start from, s.
        dt : float
            Time step, s.
        n : int
            Number of candidates flown together.

        Returns
        -------
        callable or None
            ``f(i, t, states) -> vz``: at step ``i`` (time ``t``, s) the commanded vertical speed
            (m/s, shape (n,)) of each candidate from its state (shape (n, 6)), as
            ``models.air.resolution.flight.fly`` calls it; None for a resolver whose manoeuvres are all
            open-loop.
        """


@dataclass(frozen=True)
class BandsResolver:
    """DAIDALUS band resolutions (``models.air.bands.solver``): at the first alerted step with WCS >=
    ``start_wcs`` that has a band resolution, each existing resolution of track, ground speed,
    vertical speed and altitude, both sides."""

    name: str
    bands: object  # models.air.bands.solver.BandsParams
    start_wcs: int

    def propose(self, enc: Encounter) -> Proposal:
        own = enc.ownship
        solver = bands.BandsSolver(self.bands)
        for k in range(enc.k_alert, len(enc.t)):
            if 0 < enc.wcs[k, own] < self.start_wcs:  # alerted, below the start level: wait
                continue
            st = enc.air_states[k]
            others = [j for j in range(st.shape[0]) if j != own and np.isfinite(st[j]).all()]
            res = solver.compute(st[own], st[others], [enc.alerter] * len(others))
            found = []
            for name, (dim, kind, d) in BAND_RESOLUTIONS.items():
                val = res[dim].resolution_up if d > 0 else res[dim].resolution_low
                if math.isfinite(val):
                    found.append(Manoeuvre(name, kind, d, float(val)))
            if found:
                return Proposal(step=k, manoeuvres=tuple(found))
            if enc.wcs[k, own] == 0:
                break
        return Proposal(step=None, reason="no band resolution while alerted")

    def controller(self, intruders, t0, dt, n):
        return None


@dataclass(frozen=True)
class TCASResolver:
    """The TCAS II RA (``models.air.tcas.logic``): the first RA the logic issues on the nominal encounter
    before the CPA, flown closed-loop (strengthened, reversed, cleared by the same logic)."""

    name: str
    table: object  # models.air.tcas.logic.TCASTable
    logic: object  # models.air.tcas.logic.RALogic

    def propose(self, enc: Encounter) -> Proposal:
        own = enc.ownship
        others = [j for j in range(enc.states.shape[1]) if j != own]
        tracker = tcas.RATracker(self.logic, self.table)
        for k in range(len(enc.t)):
            if enc.t[k] > enc.t_cpa:
                break
            for j in others:
                if np.isfinite(enc.states[k, j]).all() and np.isfinite(enc.states[k, own]).all():
                    ra = tracker.update(float(enc.t[k]), enc.states[k, own], enc.states[k, j])
                    if ra is not None:
                        return Proposal(
                            step=k, manoeuvres=(Manoeuvre("tcas_ra", "ra", int(ra.sense), float(ra.target_vs)),)
                        )
        return Proposal(step=None, reason="no TCAS RA before the CPA")

    def controller(self, intruders, t0, dt, n):
        return RAControl(self.table, self.logic, intruders, t0, dt, n)


class RAControl:
    """Closed-loop TCAS II RA per candidate: each step the RA logic (models.air.tcas.logic.RATracker)
    against the nearest intruder; the pilot follows the RA's target vertical speed after its
    delay at its acceleration, and levels off once the RA clears."""

    def __init__(self, table, logic, intruders, t0, dt, n):
        self.trackers = [tcas.RATracker(logic, table) for _ in range(n)]
        self.intr, self.t0, self.dt = intruders, t0, dt

    def __call__(self, i, t, states):
        out = np.zeros(len(states))
        intr = self.intr[min(i, len(self.intr) - 1)]
        for c, (tr, own) in enumerate(zip(self.trackers, states)):
            if not np.isfinite(own).all():
                continue
            alive = np.isfinite(intr).all(axis=1)
            if not alive.any():
                continue
            j = np.flatnonzero(alive)[np.argmin(np.hypot(*(intr[alive, :2] - own[:2]).T))]
            ra = tr.update(t, own, intr[j])
            if ra is None:
                target, delay, acc, since = 0.0, 0.0, tr.logic.accel_initial, np.inf
            else:
                target, delay, acc, since = ra.target_vs, ra.delay, ra.accel, t - ra.issued_at
            out[c] = own[5] if since < delay else own[5] + np.clip(target - own[5], -acc * self.dt, acc * self.dt)
        return out
