"""Tracks from an encounter model: sampled rates flown with the project's point-mass dynamics.

A track's initial state is drawn from the model's initial network (``fixed`` variables held, as
MIT LL's pairing tool holds the geographic domain and the airspace class); a draw whose vertical
rate exceeds its airspeed is drawn again (MIT LL's ``UncorEncounterModel.sample``).  The rates'
bins and values over time are ``models.air.safety.encounter_model.sample_rates`` and ``rate_values``
(per-second transitions, resampling inside a bin).  The initial altitude is uniform inside the
altitude layer of ``layers`` (m AGL, one more edge than layers; the pairing tool's ``altLayers``,
whose top layer reaches 18,000 ft where the file's bin edges stop at 12,500 ft).

The track starts at the origin on a heading drawn uniformly in [0, 2 pi) (the model has none).
Each second it commands the heading ``psi + psi_dot dt``, the airspeed ``v + v_dot dt`` and the
vertical speed ``h_dot`` from its current values and flies them with ``models.air.flight.pointmass.step``:
turns limited by the bank angle, speed changes by the acceleration, vertical speed by the climb
and descent limits, airspeed kept inside [``v_min``, ``v_max``] -- all named in
:class:`TrackLimits`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from models.air.flight import pointmass
from models.air.flight.fts import Trajectories as Tracks  # (T, n) SI states; ids: the track numbers
from models.air.safety import encounter_model as em


@dataclass(frozen=True)
class TrackLimits:
    """Dynamics of a sampled track, SI; an ownship's performance adds a turn-rate limit and a
    vertical acceleration (None: the bank alone limits its turns, its vertical speed changes at once)."""

    max_bank: float  # rad
    max_accel: float  # m/s^2
    max_climb: float  # m/s
    max_descent: float  # m/s (positive)
    v_min: float  # m/s
    v_max: float  # m/s
    max_turn_rate: float | None = None  # rad/s
    max_vs_accel: float | None = None  # m/s^2

    def per_aircraft(self, n: int) -> pointmass.Limits:
        """The point-mass limits of ``n`` aircraft flying these dynamics."""
        full = lambda x: None if x is None else np.full(n, x)  # noqa: E731
        return pointmass.Limits(
            max_bank=full(self.max_bank),
            max_accel=full(self.max_accel),
            max_climb=full(self.max_climb),
            max_descent=full(self.max_descent),
            max_turn_rate=full(self.max_turn_rate),
            max_vs_accel=full(self.max_vs_accel),
        )

    def turn_rate_limit(self) -> float:
        """The largest turn rate these dynamics allow at any speed (rad/s): the turn-rate limit, or the
        bank-limited rate at ``v_min`` without one."""
        bank = float(pointmass.max_turn_rate(np.float64(self.v_min), self.max_bank))
        return bank if self.max_turn_rate is None else min(bank, self.max_turn_rate)


@dataclass(frozen=True)
class Sampled:
    """Rates of ``n`` tracks over ``T`` seconds: 0-based bins and SI values (T, n, variables); the
    altitude column of ``values`` holds the initial altitude (m) drawn inside the layer."""

    bins: np.ndarray
    values: np.ndarray
    redrawn: int  # initial draws rejected (vertical rate above the airspeed)


RATES = ("vdot", "hdot", "psidot")


def sample(
    model: em.EncounterModel,
    n: int,
    seconds: int,
    rng: np.random.Generator,
    layers: np.ndarray,
    alpha: float = 0.0,
    fixed: dict | None = None,
    conditioning: str = "current",
) -> Sampled:
    """``n`` tracks' rates for ``seconds`` s after the initial draw.

    An initial draw whose vertical rate exceeds its airspeed is drawn again (counted in
    ``redrawn``); the altitude is drawn uniformly inside the layer of its altitude bin.

    Parameters
    ----------
    model : EncounterModel
        MIT LL's uncorrelated model (:func:`formats.encounter_model.read_model`).
    n : int
        Number of tracks.
    seconds : int
        Duration after the initial draw (s).
    rng : numpy.random.Generator
        The random stream.
    layers : numpy.ndarray
        Altitude layer edges (m), one more than the altitude variable's bins, increasing.
    alpha : float
        Dirichlet prior of :func:`models.air.safety.encounter_model.sample_initial` and ``sample_rates``.
    fixed : dict, optional
        ``{variable index: 0-based bin}`` held for every draw (domain, airspace class).
    conditioning : {"current", "first"}
        The transitions' conditioning (:func:`models.air.safety.encounter_model.sample_rates`).

    Returns
    -------
    Sampled
        Bins and SI values (seconds + 1, n, variables), and the count of redrawn initial states.
    """
    names = list(model.labels)
    iv, ih, il = names.index("v"), names.index("hdot"), names.index("L")
    if len(layers) != model.initial.bins[il] + 1 or np.any(np.diff(layers) <= 0):
        raise ValueError(f"layers: {model.initial.bins[il] + 1} increasing altitude edges expected")
    x0 = em.sample_initial(model, n, rng, alpha, fixed)
    v0 = em.values_of(model, x0, rng)
    redrawn = 0
    for _ in range(1000):
        bad = np.flatnonzero(v0[:, iv] <= np.abs(v0[:, ih]))
        if not bad.size:
            break
        redrawn += bad.size
        x0[bad] = em.sample_initial(model, bad.size, rng, alpha, fixed)
        v0[bad] = em.values_of(model, x0[bad], rng)
    else:
        raise ValueError("the model's initial draws keep a vertical rate above the airspeed")
    bins = em.sample_rates(model, x0, seconds, rng, alpha, conditioning)
    values = em.rate_values(model, bins, rng, v0)
    lay = x0[:, il]
    values[:, :, il] = (layers[lay] + rng.random(n) * (layers[lay + 1] - layers[lay]))[None, :]
    values[:, :, iv] = v0[None, :, iv]
    return Sampled(bins=bins, values=values, redrawn=redrawn)


def fly(model: em.EncounterModel, values: np.ndarray, limits: TrackLimits, rng: np.random.Generator) -> Tracks:
    """Fly the rate values (T, n, variables) of :func:`sample` at 1 s steps: a point-mass aircraft
    (:mod:`models.air.flight.pointmass`) turning, accelerating and climbing at the sampled rates within
    ``limits``, from a random track (uniform on [0, 2 pi)) at the origin.

    Parameters
    ----------
    model : EncounterModel
        The model the values were sampled from (its variable labels).
    values : numpy.ndarray
        float (T, n, variables), SI (``Sampled.values``).
    limits : TrackLimits
        Bank, acceleration, climb / descent and speed limits (SI).
    rng : numpy.random.Generator
        The random stream of the initial tracks.

    Returns
    -------
    Tracks
        States (T, n) at t = 0, 1, ..., T - 1 s: x, y, h (m), track (rad), airspeed, vertical speed (m/s).
    """
    names = list(model.labels)
    iv, il = names.index("v"), names.index("L")
    ia, ih, ip = (names.index(r) for r in RATES)
    steps, n = values.shape[:2]
    lim = limits.per_aircraft(n)
    bounds = (np.full(n, limits.v_min), np.full(n, limits.v_max))
    s = pointmass.State(
        x=np.zeros(n),
        y=np.zeros(n),
        h=values[0, :, il].copy(),
        trk=rng.uniform(0, 2 * np.pi, n),
        tas=np.clip(values[0, :, iv], limits.v_min, limits.v_max),
        vs=np.clip(values[0, :, ih], -limits.max_descent, limits.max_climb),
    )
    rec = {k: np.empty((steps, n)) for k in ("x", "y", "h", "trk", "tas", "vs")}
    for k in range(steps):
        for name in rec:
            rec[name][k] = getattr(s, name)
        if k + 1 < steps:
            v = values[k]
            s = pointmass.step(s, s.trk + v[:, ip], s.tas + v[:, ia], v[:, ih], lim, bounds, 1.0)
    return Tracks(t=np.arange(steps, dtype=float), ids=tuple(range(n)), **rec)
