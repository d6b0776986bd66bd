"""simulate: one batch of weighted encounters, each flown unmitigated and mitigated, as a table.

The batch's random stream is ``SeedSequence([seed, batch])``: the same seed and batch give the same
encounters, and batches are independent.  Tracks come from ``models.air.safety.tracks`` (or a
straight ownship profile), pairs from ``models.air.safety.pairing``; a candidate pair is dropped for
nothing but what MIT LL's pairing tool rejects (a track below ground, a VMD outside the window or
not kept by its acceptance, a pair starting too close), and every rejection is counted.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from config.errors import ConfigError
from formats import trajectory_set
from formats.encounter_model import read_model
from models import units as u
from models.air.safety import encounter_model as em
from models.air.safety import flights as ef
from models.air.safety import outcomes, trajectory_tracks
from models.air.safety import pairing as ep
from models.air.safety import tracks as et
from models.air.surveillance import altimetry, tracking


@dataclass(frozen=True)
class OwnProfile:
    """A straight ownship at constant airspeed (m/s), vertical rate (m/s) from altitude (m AGL)."""

    speed: float
    vs: float
    alt: float


@dataclass(frozen=True)
class TrackSource:
    """How one aircraft's tracks are drawn from its model: the AGL edges (m) of the model's altitude
    layers (initial altitude uniform inside) and the initial variables held (label -> 0-based bin)."""

    layers: np.ndarray
    fixed: dict


@dataclass(frozen=True)
class BatchParams:
    n: int
    batch: int
    seed: int
    duration: int  # s
    alpha: float
    conditioning: str  # "current" (the network's definition) or "first" (MIT's fast path)
    intruder: TrackSource
    own: TrackSource  # the ownship's (unused with own_profile)
    pairing: ep.PairingParams
    limits: et.TrackLimits  # the intruders' dynamics
    own_limits: et.TrackLimits  # the ownship's: its sampled track and its manoeuvres
    own_profile: OwnProfile | None
    own_by_duration: bool  # trajectories drawn in proportion to their length (with a trajectory set)
    intruder_tcas: object  # models.air.tcas.intruder_response.IntruderTCAS, or None: the intruder on its track
    chunk: int  # candidate pairs drawn at a time
    max_candidates: int  # candidate pairs at most before the batch is an error
    nmac_h: float  # m
    nmac_v: float
    surveillance: tuple | None = (
        None  # (models.air.surveillance.sensors.Sensor, models.air.surveillance.tracking.Tracker); None: perfect
    )
    altimetry: tuple | None = None  # (AltimetryTable, own good, intruder good): P(NMAC) under altimetry error


def p_nmac_altimetry(prm: BatchParams, o: outcomes.Outcome, own: np.ndarray, intr: np.ndarray, t: np.ndarray):
    """Each encounter's P(NMAC) under altimetry error (:func:`models.air.surveillance.altimetry.p_nmac`)
    at its smallest horizontal separation, in the layer of the two aircraft's mean altitude then."""
    table, own_good, intr_good = prm.altimetry
    k = np.searchsorted(t, o.t_min_h)
    cols = np.arange(own.shape[1])
    alt = 0.5 * (own[k, cols, 2] + intr[k, cols, 2])
    return altimetry.p_nmac(table, o.min_h, o.min_v_at_min_h, alt, prm.nmac_h, prm.nmac_v, own_good, intr_good)


def _sampled(model, src: TrackSource, n, prm: BatchParams, rng, limits) -> tuple[et.Tracks, np.ndarray, int]:
    fixed = {model.labels.index(label): k for label, k in src.fixed.items()}  # checked: chain.check_models
    s = et.sample(model, n, prm.duration, rng, src.layers, prm.alpha, fixed, prm.conditioning)
    layer = s.bins[0, :, list(model.labels).index("L")] + 1
    return et.fly(model, s.values, limits, rng), layer, s.redrawn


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


@dataclass(frozen=True)
class Batch:
    enc: ep.Encounters
    own_layer: np.ndarray  # (n,) 1-based altitude layer of each aircraft's initial draw
    intruder_layer: np.ndarray
    rejections: ep.Rejections
    redrawn: int  # initial draws with a vertical rate above the airspeed, drawn again


def encounters(
    model: em.EncounterModel,
    prm: BatchParams,
    rng: np.random.Generator,
    own_model: em.EncounterModel | None = None,
    own_set: tuple | None = None,
) -> Batch:
    """``prm.n`` encounters: candidate pairs of independent tracks (the ownship's from ``own_model``,
    default the intruders' ``model``, or cut from the trajectory set ``own_set`` = (metadata,
    trajectories)), ``prm.chunk`` at a time, placed and kept as ``models.air.safety.pairing.pair``
    decides, until ``prm.n`` are kept (the first ones)."""
    own_model = model if own_model is None else own_model
    parts, own_l, intr_l, rej, redrawn, kept = [], [], [], ep.Rejections(), 0, 0
    while kept < prm.n:
        if rej.candidates >= prm.max_candidates:
            raise ConfigError(
                f"scenario.pairing: {kept} of {prm.n} encounters kept after {rej.candidates} candidate pairs "
                f"(rejected: {rej.vmd} by the VMD, {rej.flux} by the flux, {rej.start_separation} by the start "
                f"separation, {rej.below_ground} below ground); expected a pairing that keeps some "
                "(raise scenario.pairing.max_candidates or widen the VMD)"
            )
        m = prm.chunk
        if own_set is not None:
            own = trajectory_tracks.segments(*own_set, m, prm.duration + 1, rng, prm.own_by_duration)
            lay = prm.own.layers
            ol = np.clip(np.searchsorted(lay, own.h[0], side="right"), 1, len(lay) - 1)
            r0 = 0
        elif prm.own_profile is not None:
            own = _profile(prm.own_profile, m, prm.duration + 1, rng)
            lay = prm.own.layers
            ol = np.full(m, int(np.clip(np.searchsorted(lay, prm.own_profile.alt, side="right"), 1, len(lay) - 1)))
            r0 = 0
        else:
            own, ol, r0 = _sampled(own_model, prm.own, m, prm, rng, prm.own_limits)
        intr, il, r1 = _sampled(model, prm.intruder, m, prm, rng, prm.limits)
        enc, idx, r = ep.pair(own, intr, prm.pairing, rng)
        rej.add(r)
        redrawn += r0 + r1
        parts.append(enc)
        own_l.append(ol[idx])
        intr_l.append(il[idx])
        kept += len(idx)
    return Batch(
        enc=ep.subset(ep.join(parts), np.arange(prm.n)),
        own_layer=np.concatenate(own_l)[: prm.n],
        intruder_layer=np.concatenate(intr_l)[: prm.n],
        rejections=rej,
        redrawn=redrawn,
    )


ALERT_OUTCOMES = ("timely", "early", "late or none", "unnecessary", "no alert, no LoWC")


def alert_outcome(
    o: outcomes.Outcome, alerting_time: float, early_alerting_time: float
) -> tuple[np.ndarray, np.ndarray]:
    """Per encounter the alerting outcome (index into ``ALERT_OUTCOMES``) of a flight against DO-365's
    alerting times of the pilot's level, and the alert lead time (s) before the loss of well clear
    (NaN without both): *timely* at least ``alerting_time`` and at most ``early_alerting_time``
    before the LoWC, *early* more than ``early_alerting_time`` before, *late or none* less than
    ``alerting_time`` before it or no alert before it, *unnecessary* an alert without a LoWC."""
    alert, lowc = np.isfinite(o.t_alert), o.lowc
    lead = np.where(alert & lowc, o.t_lowc - o.t_alert, np.nan)
    kind = np.select(
        [lowc & (lead > early_alerting_time), lowc & (lead >= alerting_time), lowc, alert],
        [1, 0, 2, 3],
        default=4,
    )
    return kind, lead


def draw_columns(b: Batch, k: int) -> dict:
    """The encounter table's columns of the draw itself (weight, miss distances, relative heading and
    speed, layers, states at the TCA step ``k``), in the file's units."""
    enc = b.enc
    turns, vertical = outcomes.manoeuvres_before(enc.intruder, k)
    return {
        "weight": enc.weight,
        "intruder_turn_before_tca": turns,  # getNominalManeuvers.m: a turn starts or stops before TCA
        "intruder_vertical_before_tca": vertical,
        "hmd_ft": enc.hmd / u.FT,
        "vmd_ft": enc.vmd / u.FT,
        "intruder_heading_deg": np.degrees(enc.psi) % 360,
        "rel_speed_tca_kt": enc.rel_speed / u.KT,
        "own_layer": b.own_layer,
        "intruder_layer": b.intruder_layer,
        "own_alt_tca_ft": enc.own.h[k] / u.FT,
        "intruder_alt_tca_ft": enc.intruder.h[k] / u.FT,
        "own_speed_tca_kt": enc.own.tas[k] / u.KT,
        "intruder_speed_tca_kt": enc.intruder.tas[k] / u.KT,
    }


def track_columns(view, t_alert: np.ndarray, n: int) -> dict:
    """Per encounter: the first declaration of the intruder's track and its errors at the first
    (unmitigated) alert at the pilot's level -- horizontal and vertical position, horizontal and vertical
    velocity, in ft, kt and fpm (NaN without an alert; 0 with perfect surveillance)."""
    if view is None:
        zero = np.where(np.isfinite(t_alert), 0.0, np.nan)
        return {"t_declared_s": np.zeros(n), **{c: zero for c in TRACK_ERROR_COLUMNS}}
    k = np.where(np.isfinite(t_alert), t_alert, 0).astype(int)
    e = view.err[k, np.arange(n)]
    vals = (
        np.hypot(e[:, 0], e[:, 1]) / u.FT,
        np.abs(e[:, 2]) / u.FT,
        np.hypot(e[:, 3], e[:, 4]) / u.KT,
        np.abs(e[:, 5]) / u.FPM,
    )
    return {
        "t_declared_s": view.t_declared,
        **{c: np.where(np.isfinite(t_alert), x, np.nan) for c, x in zip(TRACK_ERROR_COLUMNS, vals)},
    }


TRACK_ERROR_COLUMNS = ("track_err_h_ft", "track_err_v_ft", "track_err_hvel_kt", "track_err_vz_fpm")


def run(
    model_file, prm: BatchParams, resolver, pilot, alerter, own_model_file=None, own_trajectories=None
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """One row per encounter (its draw: seed, batch, weight, miss distances, layers; both flights'
    outcomes) and the batch's sampling table (candidates and why the rejected ones were).  The
    intruders are drawn from ``model_file``, the ownship from ``own_model_file`` (None: the same) or
    cut from the trajectory set whose files are ``own_trajectories`` (its ``metadata.csv`` first)."""
    rng = np.random.default_rng(np.random.SeedSequence([prm.seed, prm.batch]))
    model = read_model(model_file)
    own_model = None if own_model_file is None else read_model(own_model_file)
    own_set = None if own_trajectories is None else trajectory_set.read_set(Path(own_trajectories[0]).parent)
    b = encounters(model, prm, rng, own_model, own_set)
    enc = b.enc
    own0, intr = ef.unmitigated(enc)
    view = None
    if prm.surveillance is not None:  # its own random stream: the same encounters under every sensor
        srng = np.random.default_rng(np.random.SeedSequence([prm.seed, prm.batch, 1]))
        view = tracking.view(*prm.surveillance, own0, intr, 1.0, srng)
    own1, intr1, first_ra, first_man = ef.fly_mitigated(
        enc, resolver, pilot, prm.limits, alerter, rng, prm.intruder_tcas, view, prm.own_limits
    )
    t = enc.own.t
    out0 = outcomes.outcome(own0, intr, t, alerter, pilot.level, prm.nmac_h, prm.nmac_v, view)
    out1 = outcomes.outcome(own1, intr1, t, alerter, pilot.level, prm.nmac_h, prm.nmac_v, view)
    lv = alerter.levels[pilot.level - 1]
    kind, lead = alert_outcome(out0, lv.alerting_time, lv.early_alerting_time)
    cols = {
        "encounter": prm.batch * prm.n + np.arange(prm.n),
        "batch": np.full(prm.n, prm.batch),
        "seed": np.full(prm.n, prm.seed),
        **draw_columns(b, prm.pairing.tca),
        "alert_outcome": np.asarray(ALERT_OUTCOMES)[kind],
        "alert_lead_s": lead,
        "t_intruder_ra_s": first_ra,  # the equipped intruder's first RA in the mitigated flight (NaN: none)
        **track_columns(view, out0.t_alert, prm.n),
        "first_manoeuvre": np.asarray(ef.MANOEUVRES)[first_man],
        "t_first_departure_s": outcomes.first_departure(own0, own1, t),  # the first manoeuvre's first effect
        **{f"own_{k}_mitigated_{unit}": v for (k, unit), v in outcomes.flown_extremes(own1, t).items()},
    }
    corrective = alerter.levels[pilot.level - 1]
    for tag, o, own_f, intr_f in (("unmitigated", out0, own0, intr), ("mitigated", out1, own1, intr1)):
        cols[f"slowc_{tag}"] = outcomes.slowc(own_f, intr_f, corrective).max(axis=0)  # the worst step
        cols |= {
            f"nmac_{tag}": o.nmac,
            f"lowc_{tag}": o.lowc,
            f"t_alert_{tag}_s": o.t_alert,
            f"t_lowc_{tag}_s": o.t_lowc,
            f"min_h_{tag}_ft": o.min_h / u.FT,
            f"v_at_min_h_{tag}_ft": o.min_v_at_min_h / u.FT,
            f"t_min_h_{tag}_s": o.t_min_h,
            f"lowc_duration_{tag}_s": o.lowc_s,
        }
        if prm.altimetry is not None:
            cols[f"p_nmac_altimetry_{tag}"] = p_nmac_altimetry(prm, o, own_f, intr_f, t)
    r = b.rejections
    sampling = pd.DataFrame(
        [
            {"stage": "candidate pairs", "count": r.candidates, "share_of_candidates": 1.0},
            *(
                {"stage": f"rejected: {what}", "count": c, "share_of_candidates": c / r.candidates}
                for what, c in (
                    ("a track below 0 ft AGL", r.below_ground),
                    ("VMD outside the window or not kept by its acceptance", r.vmd),
                    ("not kept by the flux (nominal proposal)", r.flux),
                    ("closer at the start than the minimum separation", r.start_separation),
                    *(
                        [("actual HMD / VMD miss the drawn ones (reject_placement_miss)", r.placement_miss)]
                        if prm.pairing.reject_placement_miss
                        else []
                    ),
                )
            ),
            {
                "stage": "kept (beyond the batch size: unused)",
                "count": r.candidates - r.below_ground - r.vmd - r.flux - r.start_separation - r.placement_miss,
                "share_of_candidates": (
                    r.candidates - r.below_ground - r.vmd - r.flux - r.start_separation - r.placement_miss
                )
                / r.candidates,
            },
            {
                "stage": "initial draws redrawn: vertical rate above the airspeed",
                "count": b.redrawn,
                "share_of_candidates": float("nan"),
            },
        ]
    )
    return pd.DataFrame(cols), sampling
