"""The traffic chain: simulate (every aircraft's DWC on one clock, alerted pairs streamed to Parquet;
with solver=traffic_bands every corrective alert resolved, and the same traffic flown without
resolutions beside it) -> metrics table -> figures; called by the pipeline driver with the stage cache."""

from __future__ import annotations

import dataclasses
import logging
from pathlib import Path

from config import experiment
from config.air import models as air_models
from config.traffic import models as traffic_models
from models import units as u
from reports import io, tables
from stages.deferred import Deferred
from stages.traffic import flights, metrics, simulate

PLOT = Deferred("stages.traffic.plot", "render")  # matplotlib only when the figures are drawn

log = logging.getLogger("pipeline")


def run(cfg: experiment.Config, store, run_dir: Path) -> list[Path]:
    sc = cfg.scenario
    prm = traffic_models.traffic_of(sc, cfg.vehicle)
    if sc.flights is not None:
        prm = dataclasses.replace(
            prm,
            plans=flights.planned(
                sc.flights, cfg.vehicle.max_bank_deg * u.DEG, cfg.vehicle.max_accel_mps2, float(sc.duration_s)
            ),
        )
    alerter = air_models.alerter_of(cfg.detector)
    levels = [lv.name for lv in cfg.detector.alerters[cfg.detector.alerter_index - 1].levels]
    resolver = traffic_models.resolver_of(cfg.solver) if cfg.solver is not None else None
    sim = store.run("simulate", simulate.run, prm, alerter, sc.record_pairs, resolver)
    base = None
    if resolver is not None:  # the same traffic without resolutions, for the side-by-side metrics
        base = store.run("simulate:detection_only", simulate.run, prm, alerter, False, None)
    r = sim.result
    log.info(
        "[simulate] %d aircraft at most at once, %.0f s simulated, %d detection steps, %d flights, %d LoWC and "
        "%d NMAC pair episodes",
        r.airborne_max,
        prm.duration,
        len(r.t),
        r.flights,
        len(r.lowc_durations),
        len(r.nmac_durations),
    )
    store.timings["traffic_seconds"] = {k: round(v, 3) for k, v in r.seconds.items()}
    res = run_dir / "results"
    files = [io.write_csv(res / "traffic_alerts_over_time.csv", metrics.alerts_over_time(sim, levels))]
    if sc.record_pairs:
        files.append(io.atomic_write(res / "alerted_pairs.parquet", lambda p: p.write_bytes(sim.pairs_parquet)))
    files += tables.write_named(
        metrics.table(sim, prm, levels, base),
        run_dir / "tables",
        f"{sc.name}_metrics",
        f"{sc.title or sc.name}: traffic DAA metrics",
    )
    if cfg.plot.enabled:
        pngs = store.run("plot", PLOT, sim, prm, levels, sc.name, sc.title or sc.name, cfg.plot.dpi)
        files += io.write_pngs(run_dir / "figures", pngs)
    return files
