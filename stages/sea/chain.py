"""The sea chain: the closed loop (radar + PDAF detect, COLREGs resolve, recover, NMPC, every scan and
control step) -> score -> plot; called by the pipeline driver with the stage cache."""

from __future__ import annotations

import dataclasses
import logging
from pathlib import Path

import numpy as np

from config import experiment
from config.sea import checks as sea_checks
from config.sea import models as sea_models
from reports import io, ship_tables
from stages.deferred import Deferred
from stages.sea import score, simulate

PLOT = Deferred("stages.sea.plot", "render")  # matplotlib only when the figures are drawn

log = logging.getLogger("pipeline")


def run(cfg: experiment.Config, store, run_dir: Path) -> list[Path]:
    sc = cfg.scenario
    enc = simulate.encounter_of(sc)
    det = sea_models.radar_of(cfg.detector)
    sim = store.run(
        "simulate",
        simulate.run,
        enc,
        sea_models.usv_of(cfg.vehicle),
        sea_models.nmpc_of(cfg.vehicle, cfg.solver, len(enc.targets)),
        sea_models.avoidance_of(cfg.vehicle, cfg.solver),
        det,
        cfg.seed,
        sea_models.emergency_of(cfg.vehicle, cfg.solver),
        sea_checks.planner_of(cfg.solver),
    )
    fails = int((~sim.solve_ok).sum())
    log.info(
        "[simulate] %d control steps, NMPC median %.1f ms, p95 %.1f ms, %d failed solves (fallback used), "
        "%d trigger events",
        len(sim.t),
        float(np.median(sim.solve_ms)),
        float(np.percentile(sim.solve_ms, 95)),
        fails,
        len(sim.events),
    )
    # wall-clock solve times vary run to run: the stages after simulate get the run without them,
    # so their cache keys (and the manifest) depend on the physics only
    timed, sim = sim, dataclasses.replace(sim, solve_ms=np.zeros(0))
    metrics = store.run("score", score.metrics, sim, sc.name)
    for _, row in metrics.iterrows():
        log.info(
            "[score] %s: min distance %.1f m (safety %.0f m), collision %s, COLREGs %s",
            row.encounter,
            row.min_distance_m,
            row.safety_radius_m,
            row.collision,
            row.colregs_compliant,
        )
    rmse = store.run("score:pdaf_validation", score.pdaf_validation_rmse, det)
    res = run_dir / "results"
    # wall-clock solve times differ between runs: they go to the run log, outside the byte-identity promise
    store.timings["nmpc_solve_ms"] = {
        "median": float(np.median(timed.solve_ms)),
        "p95": float(np.percentile(timed.solve_ms, 95)),
        "max": float(timed.solve_ms.max()),
    }
    files = [
        io.write_csv(res / "ship_encounter_metrics.csv", metrics),
        io.write_csv(res / "pdaf_validation_rmse.csv", rmse),
        io.write_json(
            res / "events.json", {"events": sim.events, "arrived_t": sim.arrived_t, "nmpc_failed_solves": fails}
        ),
    ]
    files += ship_tables.ship_tables(cfg, rmse, run_dir / "tables")
    if cfg.plot.enabled:
        name, title = sc.name, sc.title or sc.name
        if sc.file is not None:
            name, title = f"{sc.name}_case{int(sc.case):02d}", f"{title} {int(sc.case)} ({Path(sc.file).name})"
        pngs = store.run("plot", PLOT, sim, det, name, title, cfg.plot.dpi)
        files += io.write_pngs(run_dir / "figures", pngs)
    return files
