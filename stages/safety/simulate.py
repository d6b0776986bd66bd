"""simulate: one batch of weighted encounters, each flown unmitigated and mitigated, as a table.

The batch's random stream is ``SeedSequence([seed, batch])``: the same seed and batch give the same
encounters, and batches are independent.  Tracks come from ``models.air.encounter_tracks`` (or a
straight ownship profile), pairs from ``models.air.encounter_pairing``; an ownship track that leaves
the altitude scope is drawn again, and so is the placement of a pair that starts too close.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from config.errors import ConfigError
from formats.encounter_model import read_model
from models import units as u
from models.air import encounter_flights as ef
from models.air import encounter_model as em
from models.air import encounter_pairing as ep
from models.air import encounter_tracks as et


@dataclass(frozen=True)
class OwnProfile:
    """A straight ownship at constant airspeed (m/s), vertical rate (m/s) from altitude (m AGL)."""

    speed: float
    vs: float
    alt: float


@dataclass(frozen=True)
class BatchParams:
    n: int
    batch: int
    seed: int
    duration: int  # s
    alpha: float
    pairing: ep.PairingParams
    limits: et.TrackLimits
    own_profile: OwnProfile | None
    alt_scope: tuple  # (min, max) m
    scope_tries: int
    nmac_h: float  # m
    nmac_v: float


def _sampled(model, n, prm: BatchParams, rng) -> et.Tracks:
    bins = em.sample_rates(model, em.sample_initial(model, n, rng, prm.alpha), prm.duration, rng, prm.alpha)
    return et.fly(model, bins, prm.limits, rng)


def _profile(p: OwnProfile, n, steps, rng) -> et.Tracks:
    t = np.arange(steps, dtype=float)
    trk = rng.uniform(0, 2 * np.pi, n)
    gs = np.sqrt(max(p.speed**2 - p.vs**2, 0.0))
    full = lambda v: np.broadcast_to(v, (steps, n)).copy()  # noqa: E731
    return et.Tracks(
        t=t,
        ids=tuple(range(n)),
        x=t[:, None] * gs * np.sin(trk),
        y=t[:, None] * gs * np.cos(trk),
        h=full(p.alt + t[:, None] * p.vs),
        trk=full(trk),
        tas=full(np.full(n, p.speed)),
        vs=full(np.full(n, p.vs)),
    )


FIELDS = ("x", "y", "h", "trk", "tas", "vs")


def _join(parts: list[et.Tracks]) -> et.Tracks:
    cols = {f: np.concatenate([getattr(p, f) for p in parts], axis=1) for f in FIELDS}
    return et.Tracks(t=parts[0].t, ids=tuple(range(cols["x"].shape[1])), **cols)


def _take(tr: et.Tracks, idx) -> et.Tracks:
    return et.Tracks(t=tr.t, ids=tuple(range(len(idx))), **{f: getattr(tr, f)[:, idx] for f in FIELDS})


def _own_tracks(model, prm: BatchParams, rng) -> et.Tracks:
    """``prm.n`` ownship tracks that stay inside the altitude scope shrunk by the largest vertical miss
    distance at both ends (so the intruder, placed at the VMD, starts its encounter inside it too);
    a track leaving it is drawn again, at most ``scope_tries`` times.  The rejection looks at the
    ownship's track alone, never at the miss distances, so the weights stay exact."""
    lo, hi = prm.alt_scope[0] + prm.pairing.max_vmd, prm.alt_scope[1] - prm.pairing.max_vmd
    kept, need = [], prm.n
    for _ in range(prm.scope_tries):
        if prm.own_profile is not None:
            own = _profile(prm.own_profile, need, prm.duration + 1, rng)
        else:
            own = _sampled(model, need, prm, rng)
        ok = np.flatnonzero(((own.h >= lo) & (own.h <= hi)).all(axis=0))
        kept.append(_take(own, ok))
        need -= len(ok)
        if need == 0:
            return _join(kept)
    raise ConfigError(
        f"scenario.scope: {prm.n - need} of {prm.n} ownship tracks inside the altitude scope [{lo / u.FT:g}, "
        f"{hi / u.FT:g}] ft (the scope less the largest VMD) after {prm.scope_tries} draws "
        "(widen it or raise scope.max_tries)"
    )


def encounters(model: em.EncounterModel, prm: BatchParams, rng: np.random.Generator) -> ep.Encounters:
    """``prm.n`` weighted encounters: ownship tracks inside the scope, intruder tracks as drawn."""
    return ep.pair(_own_tracks(model, prm, rng), _sampled(model, prm.n, prm, rng), prm.pairing, rng)


ALERT_OUTCOMES = ("alerted before LoWC", "late (at or after LoWC)", "missed", "alerted, no LoWC", "no alert, no LoWC")


def alert_outcome(o: ef.Outcome) -> tuple[np.ndarray, np.ndarray]:
    """Per encounter the alerting outcome (index into ``ALERT_OUTCOMES``) of a flight and the lead
    time (s) of the alert before the loss of well clear (NaN without both)."""
    alert, lowc = np.isfinite(o.t_alert), o.lowc
    lead = np.where(alert & lowc, o.t_lowc - o.t_alert, np.nan)
    kind = np.select(
        [lowc & alert & (lead > 0), lowc & alert, lowc, alert],
        [0, 1, 2, 3],
        default=4,
    )
    return kind, lead


def run(model_file, prm: BatchParams, resolver, pilot: ef.PilotModel, alerter) -> pd.DataFrame:
    """One row per encounter: its draw (seed, batch, weight, miss distances) and both flights' outcomes."""
    rng = np.random.default_rng(np.random.SeedSequence([prm.seed, prm.batch]))
    model = read_model(model_file)
    enc = encounters(model, prm, rng)
    own0, intr = ef.unmitigated(enc)
    own1 = ef.mitigated(enc, resolver, pilot, prm.limits, alerter)
    t = enc.own.t
    out0 = ef.outcome(own0, intr, t, alerter, pilot.level, prm.nmac_h, prm.nmac_v)
    out1 = ef.outcome(own1, intr, t, alerter, pilot.level, prm.nmac_h, prm.nmac_v)
    kind, lead = alert_outcome(out0)
    k = prm.pairing.tca
    cols = {
        "encounter": prm.batch * prm.n + np.arange(prm.n),
        "batch": np.full(prm.n, prm.batch),
        "seed": np.full(prm.n, prm.seed),
        "weight": enc.weight,
        "hmd_ft": enc.hmd / u.FT,
        "vmd_ft": enc.vmd / u.FT,
        "intruder_heading_deg": np.degrees(enc.psi) % 360,
        "own_alt_tca_ft": enc.own.h[k] / u.FT,
        "own_speed_tca_kt": enc.own.tas[k] / u.KT,
        "intruder_speed_tca_kt": enc.intruder.tas[k] / u.KT,
        "alert_outcome": np.asarray(ALERT_OUTCOMES)[kind],
        "alert_lead_s": lead,
    }
    for tag, o in (("unmitigated", out0), ("mitigated", out1)):
        cols |= {
            f"nmac_{tag}": o.nmac,
            f"lowc_{tag}": o.lowc,
            f"t_alert_{tag}_s": o.t_alert,
            f"t_lowc_{tag}_s": o.t_lowc,
            f"min_h_{tag}_ft": o.min_h / u.FT,
            f"v_at_min_h_{tag}_ft": o.min_v_at_min_h / u.FT,
        }
    return pd.DataFrame(cols)
