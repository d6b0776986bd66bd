"""Tracks from an encounter model: rates over time flown with the project's point-mass dynamics.

A track starts at the origin at its sampled altitude (layer value, m AGL) and airspeed, on a
heading drawn uniformly in [0, 2 pi) (the uncorrelated model has none).  Each second it commands
the heading ``psi + psi_dot dt``, the airspeed ``v + v_dot dt`` and the vertical speed ``h_dot``
from its current rates (``models.air.encounter_model.sample_rates``; a rate's value is drawn
again, uniformly inside its bin, whenever its bin changes) and flies them with
``models.air.pointmass.step``: turns limited by the bank angle, speed changes by the
acceleration, vertical speed by the climb and descent limits, airspeed kept inside
[``v_min``, ``v_max``] -- all named in :class:`TrackLimits`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from models.air import encounter_model as em
from models.air import pointmass
from models.air.fts import Trajectories as Tracks  # (T, n) SI states; ids: the track numbers


@dataclass(frozen=True)
class TrackLimits:
    """Dynamics of a sampled track, SI."""

    max_bank: float  # rad
    max_accel: float  # m/s^2
    max_climb: float  # m/s
    max_descent: float  # m/s (positive)
    v_min: float  # m/s
    v_max: float  # m/s


RATES = ("vdot", "hdot", "psidot")


def rate_values(model: em.EncounterModel, bins: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """SI values (T, n, variables) of a bin sequence (T, n, variables): drawn inside the bin at the
    start and again whenever the bin changes, held otherwise."""
    out = np.empty(bins.shape, dtype=float)
    out[0] = em.values_of(model, bins[0], rng)
    for k in range(1, len(bins)):
        fresh = em.values_of(model, bins[k], rng)
        out[k] = np.where(bins[k] != bins[k - 1], fresh, out[k - 1])
    return out


def fly(model: em.EncounterModel, bins: np.ndarray, limits: TrackLimits, rng: np.random.Generator) -> Tracks:
    """Fly the bin sequences (T, n, variables) of ``sample_rates`` at 1 s steps."""
    names = list(model.labels)
    iv, il = names.index("v"), names.index("L")
    ia, ih, ip = (names.index(r) for r in RATES)
    vals = rate_values(model, bins, rng)
    steps, n = bins.shape[:2]
    lim = pointmass.Limits(
        max_bank=np.full(n, limits.max_bank),
        max_accel=np.full(n, limits.max_accel),
        max_climb=np.full(n, limits.max_climb),
        max_descent=np.full(n, limits.max_descent),
    )
    bounds = (np.full(n, limits.v_min), np.full(n, limits.v_max))
    s = pointmass.State(
        x=np.zeros(n),
        y=np.zeros(n),
        h=vals[0, :, il].copy(),
        trk=rng.uniform(0, 2 * np.pi, n),
        tas=np.clip(vals[0, :, iv], limits.v_min, limits.v_max),
        vs=np.clip(vals[0, :, ih], -limits.max_descent, limits.max_climb),
    )
    rec = {k: np.empty((steps, n)) for k in ("x", "y", "h", "trk", "tas", "vs")}
    for k in range(steps):
        for name in rec:
            rec[name][k] = getattr(s, name)
        if k + 1 < steps:
            s = pointmass.step(s, s.trk + vals[k, :, ip], s.tas + vals[k, :, ia], vals[k, :, ih], lim, bounds, 1.0)
    return Tracks(t=np.arange(steps, dtype=float), ids=tuple(range(n)), **rec)
