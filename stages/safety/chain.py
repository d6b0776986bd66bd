"""The safety chain: one batch of encounters sampled from the encounter model, flown without and with
the ownship's DAA and pilot -> the encounter table (Parquet) -> the batch's metrics -> figures; the
metrics over every batch of a sweep are ``pipeline.studies.safety``'s."""

from __future__ import annotations

import dataclasses
import logging
from pathlib import Path

from config import experiment
from config.air import models as air_models
from config.errors import ConfigError, InputError
from config.resolvers import models as resolver_models
from config.safety import models as safety_models
from config.surveillance import models as surveillance_models
from formats import trajectory_set
from formats.encounter_model import read_model, require_track_labels
from models import units as u
from models.air.resolution.resolvers import BandsResolver
from models.air.safety.trajectory_tracks import usable
from reports import io, tables
from stages.deferred import Deferred
from stages.safety import degas, metrics, simulate

PLOT = Deferred("stages.safety.plot", "render")  # matplotlib only when the figures are drawn

log = logging.getLogger("pipeline")


def batch_params(cfg: experiment.Config) -> simulate.BatchParams:
    """The batch's SI parameters: the scenario, its ownship's performance against the pilot's bands
    (``solver.bands``) and the surveillance group (None or perfect: the true states)."""
    sc, sv = cfg.scenario, cfg.surveillance
    p = sc.own_profile
    intr, own = safety_models.intruder_source(sc), safety_models.own_source(sc)
    return simulate.BatchParams(
        n=int(sc.n_encounters),
        batch=int(sc.batch),
        seed=int(sc.seed),
        duration=int(sc.duration_s),
        alpha=float(sc.dirichlet_alpha),
        conditioning=sc.conditioning,
        intruder=simulate.TrackSource(layers=intr.layers, fixed=intr.fixed),
        own=simulate.TrackSource(layers=own.layers, fixed=own.fixed),
        pairing=safety_models.pairing_of(sc),
        limits=safety_models.limits_of(sc),
        own_limits=safety_models.own_limits_of(sc, cfg.solver.bands),
        own_profile=None if p is None else simulate.OwnProfile(p.speed_kt * u.KT, p.vs_fpm * u.FPM, p.alt_ft * u.FT),
        own_by_duration=bool(sc.ownship.sample_by_duration),
        intruder_tcas=safety_models.intruder_tcas_of(sc),
        chunk=int(sc.pairing.chunk),
        max_candidates=int(sc.pairing.max_candidates_per_encounter) * int(sc.n_encounters),
        nmac_h=sc.nmac_horizontal_ft * u.FT,
        nmac_v=sc.nmac_vertical_ft * u.FT,
        surveillance=None
        if sv is None or surveillance_models.sensor_of(sv) is None
        else (surveillance_models.sensor_of(sv), surveillance_models.tracker_of(sv)),
        altimetry=safety_models.altimetry_of(sc),
    )


def check_models(sc, bands) -> None:
    """What only the model files tell, before the batch writes anything: each aircraft's layers are one
    more than its model's L has bins, and each variable held (``geographic_domain`` G,
    ``airspace_class`` A) is one the model has, a category of it, with no parent that is drawn."""
    aircraft = [
        ("scenario.intruder_model", sc.intruder_model, "scenario.altitude_layers_ft", safety_models.intruder_source(sc))
    ]
    if own_model_file(sc) is not None:
        aircraft.append(
            (
                "scenario.ownship.model",
                sc.ownship.model,
                "scenario.ownship.altitude_layers_ft",
                safety_models.own_source(sc),
            )
        )
    folder = safety_models.own_trajectory_folder(sc)
    if folder is not None:  # every trajectory read and checked against the ownship's speed range
        v = safety_models.ownship_values(sc, bands)
        try:
            meta, trajs = trajectory_set.read_set(folder, (v["min_speed_kt"], v["max_speed_kt"]))
        except InputError as exc:
            raise InputError(f"scenario.ownship.trajectories: {exc}") from None
        lengths = meta.Track_length[usable(meta)]
        if sc.ownship.sample_by_duration and lengths.nunique() == 1:
            raise ConfigError(
                f"scenario.ownship.sample_by_duration: got true; expected false: every usable trajectory of "
                f"{folder} has the same length ({lengths.iloc[0]:g} s), so drawing by length changes nothing"
            )
        steps = int(sc.duration_s) + 1
        if not any(len(t.x) - 1 - steps >= 1 for t, ok in zip(trajs, usable(meta)) if ok):
            raise ConfigError(
                f"scenario.ownship.trajectories: no usable trajectory of {folder} lasts more than {steps} s; "
                f"expected at least one longer than scenario.duration_s={sc.duration_s} + 1"
            )
    fields = {"G": "scenario.geographic_domain", "A": "scenario.airspace_class"}
    for field, name, layers_field, src in aircraft:
        try:
            model = read_model(src.path)
            require_track_labels(src.path, model)
        except InputError as exc:
            raise InputError(f"{field}: {exc}") from None
        bins = model.initial.bins[model.labels.index("L")]
        if len(src.layers) != bins + 1:
            raise ConfigError(
                f"{layers_field}: got {len(src.layers)} edges; expected {bins + 1} for the {bins} layers of {name}"
            )
        for label, k in src.fixed.items():
            if label not in model.labels:
                raise ConfigError(f"{fields[label]}: got {k + 1}; expected null: {name} has no variable {label}")
            i = model.labels.index(label)
            if not k < model.initial.bins[i]:
                raise ConfigError(
                    f"{fields[label]}: got {k + 1}; expected null or a 1-based category 1 to {model.initial.bins[i]} of {name}"
                )
            drawn = [model.labels[p] for p in model.initial.parents[i] if model.labels[p] not in src.fixed]
            if drawn:
                raise ConfigError(
                    f"{fields[label]}: got {k + 1}; expected null: {label} of {name} depends on {', '.join(drawn)}, which are drawn"
                )


def own_model_file(sc):
    """The ownship's model file when it is not the intruders' (None: drawn from the same model, cut from
    trajectories, or a scripted profile)."""
    if sc.own_profile is not None or sc.ownship.model is None or sc.ownship.trajectories is not None:
        return None
    return safety_models.own_source(sc).path


def alerter(cfg: experiment.Config):
    """The ownship's alerter against this surveillance's intruders (radar-only: the non-cooperative one)."""
    sv = cfg.surveillance
    return air_models.alerter_of(cfg.detector, None if sv is None else sv.alerter_index)


def warn_box_beyond_volume(cfg: experiment.Config) -> bool:
    """One warning when the NMAC cylinder reaches beyond the corrective (LoWC) volume: an NMAC is then
    no longer always a LoWC, and P(NMAC | LoWC) is no longer a share of the LoWCs.  True when it does."""
    sc, lv = cfg.scenario, alerter(cfg).levels[cfg.detector.corrective_level - 1]
    if sc.nmac_horizontal_ft * u.FT <= lv.dthr and sc.nmac_vertical_ft * u.FT <= lv.zthr:
        return False
    log.warning(
        "scenario.nmac_horizontal_ft / nmac_vertical_ft (%g ft / %g ft) reach beyond the LoWC volume "
        "(%.0f ft / %.0f ft): an NMAC may then be no loss of well clear",
        sc.nmac_horizontal_ft,
        sc.nmac_vertical_ft,
        lv.dthr / u.FT,
        lv.zthr / u.FT,
    )
    return True


def run(cfg: experiment.Config, store, run_dir: Path) -> list[Path]:
    sc = cfg.scenario
    check_models(sc, cfg.solver.bands)
    warn_box_beyond_volume(cfg)
    folder = safety_models.own_trajectory_folder(sc)
    resolver = BandsResolver(name=cfg.solver.name, bands=resolver_models.bands_params_of(cfg.solver.bands), start_wcs=1)
    frame, sampling = store.run(
        "simulate",
        simulate.run,
        safety_models.intruder_source(sc).path,
        batch_params(cfg),
        resolver,
        safety_models.pilot_of(cfg.solver),
        alerter(cfg),
        own_model_file(sc),
        None if folder is None else trajectory_set.files_of(folder),
    )
    log.info(
        "[simulate] batch %d: %d encounters, %d NMAC unmitigated -> %d mitigated, %d LoWC -> %d",
        sc.batch,
        len(frame),
        frame.nmac_unmitigated.sum(),
        frame.nmac_mitigated.sum(),
        frame.lowc_unmitigated.sum(),
        frame.lowc_mitigated.sum(),
    )
    res = run_dir / "results"
    files = [io.write_parquet(res / "encounters.parquet", frame)]
    files += degas.write(frame, res / "degas")  # DEGAS's three files: its RUN_metrics_code.m reads them
    title = f"{sc.title or sc.name}, batch {sc.batch}"
    seed = int(sc.seed) * 100_003 + int(sc.batch)
    labels = metrics.event_labels(sc.nmac_horizontal_ft, sc.nmac_vertical_ft)
    table = metrics.safety_metrics(frame, sc.n_bootstrap, seed, labels).assign(
        system=safety_models.system_label(
            cfg.solver.name, sc.intruder_equipage.name == "tcas2", getattr(cfg.solver, "responds", True)
        ),
        **safety_models.row_labels(
            dataclasses.asdict(sc), dataclasses.asdict(cfg.solver), dataclasses.asdict(cfg.surveillance)
        ),
    )
    files += tables.write_named(table, run_dir / "tables", "safety_metrics", title)
    files += tables.write_named(sampling, run_dir / "tables", "safety_sampling", title)
    files += tables.write_named(metrics.alerting(frame), run_dir / "tables", "safety_alerting", title)
    files += tables.write_named(metrics.slowc_table(frame), run_dir / "tables", "safety_slowc", title)
    if cfg.plot.enabled:
        lv = alerter(cfg).levels[cfg.solver.level - 1]
        times = (lv.alerting_time, lv.early_alerting_time)
        pngs = store.run(
            "plot", PLOT, frame, sc.name, title, cfg.plot.dpi, sc.nmac_horizontal_ft, times, sc.nmac_vertical_ft
        )
        files += io.write_pngs(run_dir / "figures", pngs)
    return files
