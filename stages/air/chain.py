"""The air chain: simulate -> detect -> bands -> [resolve -> recover -> score] -> plot.

``run`` is called by the pipeline driver with the validated config, the stage
cache (``store.run(name, func, *args)``) and the run dir; it returns the files
it wrote.  The config becomes SI parameter objects once, here (``config.air.schema``,
``config.resolvers.schema``); every stage call goes through the cache and receives
only those objects and arrays it uses.
"""

from __future__ import annotations

import dataclasses
import logging
from pathlib import Path

from config import experiment
from config.air import models as air_models
from config.air import schema as air
from config.resolvers import models as resolver_models
from config.surveillance import models as surveillance_models
from reports import bands_table, io, results, thesis_tables
from stages.air import bands as abands
from stages.air import detect, simulate
from stages.air import recover as arecover
from stages.air import resolve as aresolve
from stages.air import score as ascore
from stages.deferred import Deferred

PLOT = Deferred("stages.air.plot", "render")  # matplotlib only when the figures are drawn

log = logging.getLogger("pipeline")


def run(cfg: experiment.Config, store, run_dir: Path) -> list[Path]:
    plan, perf = air_models.plan_of(cfg.scenario), air_models.performance_of(cfg.vehicle)
    det_params = air_models.detector_of(cfg.detector)
    sv = cfg.surveillance
    sensing = None
    if sv is not None and surveillance_models.sensor_of(sv) is not None:
        sensing = (surveillance_models.sensor_of(sv), surveillance_models.tracker_of(sv))
        if sv.alerter_index is not None:  # the alerter of this sensor's intruders (radar-only: non-cooperative)
            det_params = dataclasses.replace(
                det_params,
                alerter=air_models.alerter_of(cfg.detector, sv.alerter_index),
                alerter_index=sv.alerter_index,
            )
    sim = store.run("simulate", simulate.run, plan, perf)
    log.info("[simulate] %d aircraft, %d steps of %.1f s", len(sim.traj.ids), len(sim.traj.t), cfg.scenario.dt_s)
    det = store.run("detect", detect.run, sim, det_params, sensing, int(cfg.seed))
    log.info(
        "[detect] %s: %d pair-steps evaluated, max WCS %d",
        cfg.detector.name,
        det.n_candidates,
        int(det.wcs.max()) if det.wcs.size else 0,
    )
    files = results.write(run_dir, sim, det)
    snap = None
    if cfg.detector.kind == air.DetectorKind.dwc:
        snap = store.run(
            "bands",
            abands.run,
            sim,
            det.wcs,
            det_params,
            resolver_models.bands_params_of(experiment.bands_of(cfg)),
            cfg.plot.bands_time_s,
        )
        if snap is not None:
            files += [
                io.write_text(run_dir / "results" / "bands.csv", bands_table.to_csv_text(snap.bands)),
                io.write_text(run_dir / "results" / "resolutions.csv", bands_table.to_csv_text(snap.resolutions)),
            ]
            log.info("[bands] ownship at t = %.0f s: %d intervals over 4 dimensions", snap.time_s, len(snap.bands))
    files += thesis_tables.config_tables(cfg, run_dir / "tables")
    outcome = None
    if cfg.solver is not None:
        outcome = _resolve(cfg, store, sim, det, run_dir, plan, perf, det_params)
        files += outcome["files"]
    if cfg.plot.enabled:
        title = cfg.scenario.title or cfg.scenario.name
        figs = {k: v for k, v in (outcome or {}).items() if k != "files"}
        pngs = store.run(
            "plot",
            PLOT,
            sim,
            det,
            snap,
            figs,
            cfg.scenario.name,
            title,
            cfg.plot.dpi,
            getattr(det_params, "thesis_cell", None),
        )
        files += io.write_pngs(run_dir / "figures", pngs)
    return files


def _resolve(cfg: experiment.Config, store, sim, det, run_dir: Path, plan, perf, det_params) -> dict:
    """resolve -> recover -> score for an air run with a solver; the cost tables."""
    sc = cfg.scenario
    conflict_wcs = cfg.cost.conflict_wcs  # the one cost value the flights depend on
    solver = resolver_models.resolver_of(cfg.solver, experiment.bands_of(cfg))
    recovery = resolver_models.recovery_of(cfg.recover)
    resolved = store.run("resolve", aresolve.run, sim, det.wcs, plan, perf, det_params, solver, conflict_wcs, recovery)
    if not resolved.candidates:
        log.info("[resolve] %s", resolved.reason)
        return {"files": [], "recovered": (), "resolved": resolved, "costs": None}
    log.info(
        "[resolve] %d candidates from t = %.0f s (CPA at %.0f s): %s",
        len(resolved.candidates),
        resolved.ctx.t_alert,
        resolved.ctx.t_cpa,
        ", ".join(f"{c.name} {c.value:.1f}{' (conflict)' if c.conflict else ''}" for c in resolved.candidates),
    )
    recovered = store.run(
        "recover", arecover.run, sim, resolved, plan, perf, det_params, conflict_wcs, recovery, solver
    )
    label = sc.tables.label if sc.tables is not None else None
    costs = store.run("score", ascore.run, recovered, resolved, label, cfg.cost)
    chosen = costs[costs.chosen].iloc[0]
    log.info(
        "[score] chosen %s (cost %.4g, return at CPA %+.0f s)", chosen.resolution, chosen.cost, chosen.return_offset_s
    )
    files = thesis_tables.resolution_tables(costs, recovered, sc, cfg.solver, run_dir / "tables")
    summary = costs.assign(
        case=sc.name, solver=cfg.solver.name, t_alert_s=resolved.ctx.t_alert, t_cpa_s=resolved.ctx.t_cpa
    )
    files.append(io.write_csv(run_dir / "results" / "resolution_summary.csv", summary))
    windows = store.run("score:variants", ascore.variants, recovered, resolved, label, cfg.cost)
    files.append(io.write_csv(run_dir / "results" / "cost_variants.csv", windows))
    return {
        "files": files,
        "recovered": recovered,
        "resolved": resolved,
        "costs": costs,
        "offsets": _offset_wcs(cfg, store, sim, resolved, recovered, costs, plan, perf, det_params, solver, recovery),
    }


def _offset_wcs(cfg, store, sim, resolved, recovered, costs, plan, perf, det_params, solver, recovery):
    """The chosen resolution's WCS with its return at CPA, CPA-5 s and CPA-10 s (thesis Figs. 37-38)."""
    name = costs[costs.chosen].resolution.iloc[0]
    rec = next(r for r in recovered if r.name == name)
    offsets = [0.0, -cfg.recover.step_s, -2 * cfg.recover.step_s]
    t, w = store.run(
        "recover:offsets",
        arecover.offset_flights,
        sim,
        resolved,
        rec,
        plan,
        perf,
        det_params,
        recovery,
        offsets,
        solver,
    )
    return {"name": name, "offsets": offsets, "t": t, "wcs": w}
