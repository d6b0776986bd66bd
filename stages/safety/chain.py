"""The safety chain: one batch of encounters sampled from the encounter model, flown without and with
the ownship's DAA and pilot -> the encounter table (Parquet) -> the batch's metrics -> figures; the
metrics over every batch of a sweep are ``pipeline.studies.safety``'s."""

from __future__ import annotations

import dataclasses
import logging
from pathlib import Path

import numpy as np

from config import experiment
from config.air import models as air_models
from config.resolvers import models as resolver_models
from config.safety import models as safety_models
from config.surveillance import models as surveillance_models
from models import units as u
from models.air.resolution.resolvers import BandsResolver
from reports import io, tables
from stages.deferred import Deferred
from stages.safety import metrics, simulate

PLOT = Deferred("stages.safety.plot", "render")  # matplotlib only when the figures are drawn

log = logging.getLogger("pipeline")


def batch_params(cfg: experiment.Config) -> simulate.BatchParams:
    """The batch's SI parameters: the scenario, its ownship's performance against the pilot's bands
    (``solver.bands``) and the surveillance group (None or perfect: the true states)."""
    sc, sv = cfg.scenario, cfg.surveillance
    p = sc.own_profile
    fixed = {i: v - 1 for i, v in ((0, sc.geographic_domain), (1, sc.airspace_class)) if v is not None}
    return simulate.BatchParams(
        n=int(sc.n_encounters),
        batch=int(sc.batch),
        seed=int(sc.seed),
        duration=int(sc.duration_s),
        alpha=float(sc.dirichlet_alpha),
        conditioning=sc.conditioning,
        fixed=fixed,
        layers=np.asarray(sc.altitude_layers_ft, float) * u.FT,
        pairing=safety_models.pairing_of(sc),
        limits=safety_models.limits_of(sc),
        own_limits=safety_models.own_limits_of(sc, cfg.solver.bands),
        own_profile=None if p is None else simulate.OwnProfile(p.speed_kt * u.KT, p.vs_fpm * u.FPM, p.alt_ft * u.FT),
        intruder_tcas=safety_models.intruder_tcas_of(sc),
        chunk=int(sc.pairing.chunk),
        max_candidates=int(sc.pairing.max_candidates_per_encounter) * int(sc.n_encounters),
        nmac_h=sc.nmac_horizontal_ft * u.FT,
        nmac_v=sc.nmac_vertical_ft * u.FT,
        surveillance=None
        if sv is None or surveillance_models.sensor_of(sv) is None
        else (surveillance_models.sensor_of(sv), surveillance_models.tracker_of(sv)),
    )


def alerter(cfg: experiment.Config):
    """The ownship's alerter against this surveillance's intruders (radar-only: the non-cooperative one)."""
    sv = cfg.surveillance
    return air_models.alerter_of(cfg.detector, None if sv is None else sv.alerter_index)


def run(cfg: experiment.Config, store, run_dir: Path) -> list[Path]:
    sc = cfg.scenario
    resolver = BandsResolver(name=cfg.solver.name, bands=resolver_models.bands_params_of(cfg.solver.bands), start_wcs=1)
    frame, sampling = store.run(
        "simulate",
        simulate.run,
        safety_models.model_path(sc),
        batch_params(cfg),
        resolver,
        safety_models.pilot_of(cfg.solver),
        alerter(cfg),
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
    if cfg.plot.enabled:
        lv = alerter(cfg).levels[cfg.solver.level - 1]
        times = (lv.alerting_time, lv.early_alerting_time)
        pngs = store.run("plot", PLOT, frame, sc.name, title, cfg.plot.dpi, sc.nmac_horizontal_ft, times)
        files += io.write_pngs(run_dir / "figures", pngs)
    return files
